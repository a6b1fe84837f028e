//! What a run shows: in, a [`Trajectory`] and its scenario; out, the values of the paper's
//! claims and a summary (final state, peak swing, settling times, peak inputs, energies).

use crate::scenario::{Claim, Compare, Metric, Scenario, Signal};
use crate::simulate::{Trajectory, plant_input_names};
use serde_json::{Map, Value, json};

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

/// The summary of a run as JSON: how it ended, the final state, per coordinate its peak and its
/// settling time, per input its peak, the energy and the law's Lyapunov function at start and
/// end, and each claim with our value and its verdict.
pub fn summary(scenario: &Scenario, trajectory: &Trajectory) -> Value {
    let model = scenario.model;
    let mut coordinates = Map::new();
    for (i, info) in model.coordinates().iter().enumerate() {
        let values = signal(trajectory, Signal::Coordinate(i));
        let band = settling_band(scenario, i);
        let settling = settling_time(&trajectory.t, &values, scenario.target[i], band);
        coordinates.insert(
            info.name.to_owned(),
            json!({
                "unit": info.unit,
                "final": values.last(),
                "final_velocity": trajectory.qd.last().map(|qd| qd[i]),
                "target": scenario.target[i],
                "peak_abs": evaluate(&trajectory.t, &values, Metric::MaxAbs, 0.0),
                "settling_band": band,
                "settling_time": settling,
            }),
        );
    }
    let mut inputs = Map::new();
    for (i, name) in plant_input_names(model, &scenario.setup.actuators)
        .iter()
        .enumerate()
    {
        let values = signal(trajectory, Signal::Input(i));
        inputs.insert(
            format!("u.{name}"),
            json!({
                "peak_abs": evaluate(&trajectory.t, &values, Metric::MaxAbs, 0.0),
                "final": values.last(),
            }),
        );
    }
    let claims: Vec<Value> = scenario
        .claims
        .iter()
        .map(|claim| {
            let ours = claim_value(scenario, trajectory, claim);
            let holds = ours.is_some_and(|v| comparison_holds(claim, v));
            json!({
                "text": claim.text,
                "where": claim.place,
                "signal": claim.signal_name,
                "paper": claim.paper,
                "ours": ours,
                "tolerance": claim.tolerance,
                "holds": holds,
                "expected": if claim.agrees { "agrees" } else { "disagrees" },
            })
        })
        .collect();
    json!({
        "scenario": scenario.path,
        "model": model.id(),
        "law": scenario.controller.as_ref().map(|c| c.law.name),
        "completed": trajectory.ending.is_ok(),
        "error": trajectory.ending.as_ref().err().map(|e| e.to_string()),
        "end_time": trajectory.t.last(),
        "coordinates": coordinates,
        "inputs": inputs,
        "energy": {"start": trajectory.energy.first(), "end": trajectory.energy.last()},
        "lyapunov": trajectory.lyapunov.as_ref().map(|v| json!({"start": v.first(), "end": v.last()})),
        "domain_exits": trajectory.exits.iter().map(|e| json!({"t": e.t, "coordinate": e.coordinate, "value": e.value, "domain": e.domain})).collect::<Vec<_>>(),
        "steps": {"accepted": trajectory.statistics.accepted, "rejected": trajectory.statistics.rejected, "evaluations": trajectory.statistics.evaluations},
        "claims": claims,
    })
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
