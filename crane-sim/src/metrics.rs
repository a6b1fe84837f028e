//! What a run shows: in, a [`Trajectory`] and its scenario; out, the values of the paper's
//! claims and a summary (final state, peak swing, settling times, peak inputs, energies).

use crate::scenario::{Claim, Compare, Metric, Scenario, Signal};
use crate::simulate::{Trajectory, plant_input_names};
use indexmap::IndexMap;
use serde::Serialize;

/// The samples of one signal.
pub fn signal(trajectory: &Trajectory, signal: Signal) -> Vec<f64> {
    let rows = match signal {
        Signal::Coordinate(_) => &trajectory.q,
        Signal::Velocity(_) => &trajectory.qd,
        Signal::Input(_) => &trajectory.u,
        Signal::Force(_) => &trajectory.forces,
    };
    let (Signal::Coordinate(i) | Signal::Velocity(i) | Signal::Input(i) | Signal::Force(i)) =
        signal;
    rows.iter().map(|row| row[i]).collect()
}

/// The first time from which |value − reference| ≤ band to the end of the run; `None` if the
/// last sample is outside the band.
pub fn settling_time(t: &[f64], values: &[f64], reference: f64, band: f64) -> Option<f64> {
    let outside = values.iter().rposition(|v| (v - reference).abs() > band);
    match outside {
        None => t.first().copied(),
        Some(i) if i + 1 < t.len() => Some(t[i + 1]),
        Some(_) => None,
    }
}

/// The value of `metric` for a signal; `None` when the run is too short to say (no sample
/// after `after`, or never settles).
pub fn evaluate(t: &[f64], values: &[f64], metric: Metric, reference: f64) -> Option<f64> {
    let after = |from: f64| {
        values
            .iter()
            .zip(t)
            .filter(move |(_, time)| **time >= from)
            .map(|(v, _)| *v)
    };
    let largest = |it: &mut dyn Iterator<Item = f64>| {
        it.fold(None, |m: Option<f64>, v| Some(m.map_or(v, |m| m.max(v))))
    };
    match metric {
        Metric::Final => values.last().copied(),
        Metric::MaxAbs => largest(&mut values.iter().map(|v| v.abs())),
        Metric::MaxAbsAfter(from) => largest(&mut after(from).map(f64::abs)),
        Metric::Max => largest(&mut values.iter().copied()),
        Metric::Min => largest(&mut values.iter().map(|v| -v)).map(|v| -v),
        Metric::SettlingTime(band) => settling_time(t, values, reference, band),
        Metric::RmsAfter(from) => {
            let (sum, count) = after(from).fold((0.0, 0usize), |(s, c), v| (s + v * v, c + 1));
            (count > 0).then(|| (sum / count as f64).sqrt())
        }
    }
}

/// A claim's value on a run.
pub fn claim_value(scenario: &Scenario, trajectory: &Trajectory, claim: &Claim) -> Option<f64> {
    let reference = match claim.signal {
        Signal::Coordinate(i) => scenario.target[i],
        Signal::Velocity(_) | Signal::Input(_) | Signal::Force(_) => 0.0,
    };
    evaluate(
        &trajectory.t,
        &signal(trajectory, claim.signal),
        claim.metric,
        reference,
    )
}

/// Whether our value satisfies the claim's comparison with the paper's.
pub fn comparison_holds(claim: &Claim, ours: f64) -> bool {
    match claim.compare {
        Compare::Within => (ours - claim.paper).abs() <= claim.tolerance,
        Compare::AtMost => ours <= claim.paper + claim.tolerance,
        Compare::AtLeast => ours >= claim.paper - claim.tolerance,
    }
}

/// The band a coordinate is said to have settled in: 2 % of its move, or 0.01 (in its unit)
/// where it does not move.
pub fn settling_band(scenario: &Scenario, coordinate: usize) -> f64 {
    let travel = (scenario.target[coordinate] - scenario.setup.q0[coordinate]).abs();
    if travel > 0.0 { 0.02 * travel } else { 0.01 }
}

/// What a run did, as `crane simulate` writes it to NAME.json: a typed record, so a field
/// cannot be misspelt or change type between runs.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Summary {
    /// The scenario file as given.
    pub scenario: String,
    /// The model id.
    pub model: &'static str,
    /// The law's name; `None` for an open-loop run.
    pub law: Option<&'static str>,
    /// Whether the run reached its end.
    pub completed: bool,
    /// Why it ended early.
    pub error: Option<String>,
    /// The last sample's time, s.
    pub end_time: Option<f64>,
    /// Per coordinate, by name.
    pub coordinates: IndexMap<&'static str, CoordinateSummary>,
    /// Per plant input, as `u.<name>`.
    pub inputs: IndexMap<String, InputSummary>,
    /// T + V at the start and the end.
    pub energy: StartEnd,
    /// The law's Lyapunov function at the start and the end, where it has one.
    pub lyapunov: Option<StartEnd>,
    /// Every exit from a domain (with `on_domain_exit = "report"`).
    pub domain_exits: Vec<DomainExitSummary>,
    /// The integrator's work.
    pub steps: Steps,
    /// What the law's solves did, for a law that solves a problem at every sample (NMPC).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub solver: Option<crate::controller::SolverReport>,
    /// Every claim of the paper, with our value.
    pub claims: Vec<ClaimSummary>,
}

/// One coordinate over the run.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CoordinateSummary {
    /// Its unit.
    pub unit: &'static str,
    /// Its value at the end.
    #[serde(rename = "final")]
    pub last: Option<f64>,
    /// Its velocity at the end.
    pub final_velocity: Option<f64>,
    /// Its set point.
    pub target: f64,
    /// The largest |value|.
    pub peak_abs: Option<f64>,
    /// The band of its settling time.
    pub settling_band: f64,
    /// When it last entered the band around the target, s.
    pub settling_time: Option<f64>,
}

/// One plant input over the run.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct InputSummary {
    /// The largest |u|.
    pub peak_abs: Option<f64>,
    /// u at the end.
    #[serde(rename = "final")]
    pub last: Option<f64>,
}

/// A quantity at the start and at the end of the run.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StartEnd {
    /// At the first sample.
    pub start: Option<f64>,
    /// At the last sample.
    pub end: Option<f64>,
}

/// A coordinate leaving its domain.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DomainExitSummary {
    /// When, s.
    pub t: f64,
    /// Which coordinate.
    pub coordinate: &'static str,
    /// Its value there.
    pub value: f64,
    /// The domain as written.
    pub domain: &'static str,
}

/// The integrator's work.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Steps {
    /// Accepted steps.
    pub accepted: usize,
    /// Rejected steps.
    pub rejected: usize,
    /// Evaluations of the dynamics.
    pub evaluations: usize,
}

/// A claim of the paper and our value.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ClaimSummary {
    /// The claim in words.
    pub text: String,
    /// Where the paper makes it.
    #[serde(rename = "where")]
    pub place: String,
    /// The signal it is about.
    pub signal: String,
    /// The paper's value.
    pub paper: f64,
    /// Ours; `None` where the run gives none (it ended before the claim's window).
    pub ours: Option<f64>,
    /// The tolerance of the comparison.
    pub tolerance: f64,
    /// Whether the comparison holds.
    pub holds: bool,
    /// What the scenario file records: `agrees` or `disagrees`.
    pub expected: &'static str,
}

/// The summary of a run.
pub fn summary(scenario: &Scenario, trajectory: &Trajectory) -> Summary {
    let model = scenario.model;
    let coordinates = model
        .coordinates()
        .iter()
        .enumerate()
        .map(|(i, info)| {
            let values = signal(trajectory, Signal::Coordinate(i));
            let band = settling_band(scenario, i);
            let summary = CoordinateSummary {
                unit: info.unit,
                last: values.last().copied(),
                final_velocity: trajectory.qd.last().map(|qd| qd[i]),
                target: scenario.target[i],
                peak_abs: evaluate(&trajectory.t, &values, Metric::MaxAbs, 0.0),
                settling_band: band,
                settling_time: settling_time(&trajectory.t, &values, scenario.target[i], band),
            };
            (info.name, summary)
        })
        .collect();
    let inputs = plant_input_names(model, &scenario.setup.actuators)
        .iter()
        .enumerate()
        .map(|(i, name)| {
            let values = signal(trajectory, Signal::Input(i));
            let summary = InputSummary {
                peak_abs: evaluate(&trajectory.t, &values, Metric::MaxAbs, 0.0),
                last: values.last().copied(),
            };
            (format!("u.{name}"), summary)
        })
        .collect();
    let claims = scenario
        .claims
        .iter()
        .map(|claim| {
            let ours = claim_value(scenario, trajectory, claim);
            ClaimSummary {
                text: claim.text.clone(),
                place: claim.place.clone(),
                signal: claim.signal_name.clone(),
                paper: claim.paper,
                ours,
                tolerance: claim.tolerance,
                holds: ours.is_some_and(|v| comparison_holds(claim, v)),
                expected: if claim.agrees { "agrees" } else { "disagrees" },
            }
        })
        .collect();
    let start_end = |v: &[f64]| StartEnd {
        start: v.first().copied(),
        end: v.last().copied(),
    };
    Summary {
        scenario: scenario.path.clone(),
        model: model.id(),
        law: scenario.controller.as_ref().map(|c| c.law.name),
        completed: trajectory.ending.is_ok(),
        error: trajectory.ending.as_ref().err().map(|e| e.to_string()),
        end_time: trajectory.t.last().copied(),
        coordinates,
        inputs,
        energy: start_end(&trajectory.energy),
        lyapunov: trajectory.lyapunov.as_deref().map(start_end),
        solver: trajectory.solver.clone(),
        domain_exits: trajectory
            .exits
            .iter()
            .map(|e| DomainExitSummary {
                t: e.t,
                coordinate: e.coordinate,
                value: e.value,
                domain: e.domain,
            })
            .collect(),
        steps: Steps {
            accepted: trajectory.statistics.accepted,
            rejected: trajectory.statistics.rejected,
            evaluations: trajectory.statistics.evaluations,
        },
        claims,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn settling_time_is_the_last_entry_into_the_band() {
        let t = [0.0, 1.0, 2.0, 3.0, 4.0];
        let v = [1.0, 0.05, 0.2, 0.01, 0.0];
        assert_eq!(settling_time(&t, &v, 0.0, 0.1), Some(3.0));
        assert_eq!(settling_time(&t, &v, 0.0, 2.0), Some(0.0));
        assert_eq!(
            settling_time(&t, &[1.0, 1.0, 1.0, 1.0, 1.0], 0.0, 0.1),
            None
        );
    }

    #[test]
    fn metrics_on_a_known_signal() {
        let t: Vec<f64> = (0..=100).map(|k| k as f64 * 0.01).collect();
        let v: Vec<f64> = t
            .iter()
            .map(|t| (std::f64::consts::TAU * t).sin())
            .collect();
        let at = |m| evaluate(&t, &v, m, 0.0).unwrap();
        assert!((at(Metric::MaxAbs) - 1.0).abs() < 1e-12);
        assert!((at(Metric::Min) + 1.0).abs() < 1e-12);
        assert!(at(Metric::Final).abs() < 1e-12);
        // the rms of a sine over whole periods is 1/√2, sampled with both ends included
        assert!((at(Metric::RmsAfter(0.0)) - 0.5f64.sqrt()).abs() < 0.01);
        assert!((at(Metric::MaxAbsAfter(0.5)) - 1.0).abs() < 1e-12);
    }
}
