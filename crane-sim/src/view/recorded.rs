//! A run already on disk, for `crane view`: in, the JSON summary `crane simulate` wrote and
//! the CSV beside it; out, the scenario (read again from the file the summary names), the
//! trajectory and the outcome a page shows, or a message naming the file (and line) that is
//! wrong.

use super::{ClaimRow, Outcome};
use crate::scenario::{Scenario, read_scenario};
use crate::simulate::Trajectory;
use std::path::{Path, PathBuf};

/// The largest summary read: its claims and counts are a few kilobytes.
const MAX_SUMMARY_BYTES: u64 = 16 << 20;
/// The largest trajectory read: 10⁶ samples of a 7-coordinate crane at 20 digits per value.
const MAX_TRAJECTORY_BYTES: u64 = 1 << 30;

/// A run read back from its files.
pub struct Recorded {
    /// The scenario the run was made from.
    pub scenario: Scenario,
    /// Its trajectory: times, q, q̇ and u of every sample (nothing else is recorded).
    pub trajectory: Trajectory,
    /// Its law, ending and claims, as the summary records them.
    pub outcome: Outcome,
}

/// Reads the run whose summary is `summary` (`NAME.json`) and whose trajectory is the
/// `NAME.csv` beside it.
pub fn read_run(summary: &Path) -> Result<Recorded, String> {
    let shown = summary.display();
    let text = read_regular(
        summary,
        MAX_SUMMARY_BYTES,
        "run summary (NAME.json of crane simulate)",
    )?;
    let value: serde_json::Value = serde_json::from_str(&text)
        .map_err(|e| format!("{shown}: not a run summary of crane simulate: {e}"))?;
    let field = |key: &str| {
        value[key]
            .as_str()
            .ok_or_else(|| format!("{shown}: not a run summary of crane simulate: no `{key}`"))
    };
    let scenario_path = PathBuf::from(field("scenario")?);
    let scenario = read_scenario(&scenario_path).map_err(|e| {
        format!("{shown}: the run's scenario {} cannot be read (run crane view where the run was made): {e}", scenario_path.display())
    })?;
    let model = field("model")?;
    if scenario.model.id() != model {
        return Err(format!(
            "{shown}: the run is of model `{model}`, but {} is now of `{}`; run it again",
            scenario_path.display(),
            scenario.model.id()
        ));
    }
    let outcome = outcome(&value).map_err(|why| format!("{shown}: {why}"))?;
    let csv_path = summary.with_extension("csv");
    let csv = read_regular(
        &csv_path,
        MAX_TRAJECTORY_BYTES,
        "trajectory (NAME.csv of crane simulate)",
    )?;
    let trajectory =
        trajectory(&scenario, &csv).map_err(|why| format!("{}:{why}", csv_path.display()))?;
    Ok(Recorded {
        scenario,
        trajectory,
        outcome,
    })
}

/// The law, ending and claims of a summary.
fn outcome(value: &serde_json::Value) -> Result<Outcome, String> {
    let claims = value["claims"]
        .as_array()
        .ok_or("not a run summary of crane simulate: no `claims`")?;
    let claims = claims
        .iter()
        .map(|c| {
            let text = |key: &str| c[key].as_str().unwrap_or_default().to_owned();
            ClaimRow {
                text: text("text"),
                place: text("where"),
                paper: c["paper"].as_f64().unwrap_or(f64::NAN),
                ours: c["ours"].as_f64(),
                holds: c["holds"].as_bool().unwrap_or(false),
                expected: text("expected"),
            }
        })
        .collect();
    let ended_early = match value["completed"].as_bool() {
        Some(true) => None,
        Some(false) => Some(
            value["error"]
                .as_str()
                .unwrap_or("for a reason not recorded")
                .to_owned(),
        ),
        None => return Err("not a run summary of crane simulate: no `completed`".to_owned()),
    };
    Ok(Outcome {
        law: value["law"].as_str().map(str::to_owned),
        ended_early,
        claims,
    })
}

/// The samples of a trajectory CSV with the header `crane simulate` writes for `scenario`; an
/// error starts with the line (after the file's name and a colon).
fn trajectory(scenario: &Scenario, text: &str) -> Result<Trajectory, String> {
    let header = crate::report::csv_header(scenario);
    let mut lines = text.lines();
    let first = lines.next().unwrap_or_default();
    if first.split(',').ne(header.iter().map(String::as_str)) {
        return Err(format!(
            "1: the header is not the one of {} (`{}`); the scenario changed since the run, run it again",
            scenario.path,
            header.join(",")
        ));
    }
    let n = scenario.model.coordinates().len();
    let mut trajectory = Trajectory::empty();
    for (k, line) in lines.enumerate() {
        let number = k + 2;
        let cells: Vec<&str> = line.split(',').collect();
        if cells.len() != header.len() {
            return Err(format!(
                "{number}: {} values where the header has {}",
                cells.len(),
                header.len()
            ));
        }
        let values = cells
            .iter()
            .zip(&header)
            .map(|(cell, name)| {
                cell.parse::<f64>()
                    .ok()
                    .filter(|v| v.is_finite())
                    .ok_or_else(|| format!("{number}: `{name}` is `{cell}`, not a finite number"))
            })
            .collect::<Result<Vec<f64>, String>>()?;
        if trajectory.t.last().is_some_and(|&t| values[0] <= t) {
            return Err(format!(
                "{number}: t = {} does not follow the sample before",
                values[0]
            ));
        }
        trajectory.t.push(values[0]);
        trajectory.q.push(values[1..=n].to_vec());
        trajectory.qd.push(values[n + 1..=2 * n].to_vec());
        trajectory.u.push(values[2 * n + 1..].to_vec());
    }
    if trajectory.t.is_empty() {
        return Err("2: no samples".to_owned());
    }
    Ok(trajectory)
}

/// The text of the regular file `path` (a `what`) of at most `most` bytes.
fn read_regular(path: &Path, most: u64, what: &str) -> Result<String, String> {
    crane_diagnostics::fields::read_bounded(
        path,
        most,
        &format!("crane view reads a {what}"),
        &format!("more than a {what} holds"),
    )
}
