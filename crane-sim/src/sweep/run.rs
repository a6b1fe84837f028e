//! Running a sweep: in, a [`Sweep`] and the runs to make (a
//! [`Shard`](super::plan::Shard)'s, or any range); out, their rows, in run order, made on a
//! pool of worker threads. Each run reads its base file with its values, runs it as
//! `crane simulate` (or `crane optimize`) would, and keeps its row: its trajectory is dropped
//! as soon as it is measured, so a sweep's memory is its table.

use super::base::Instance;
use super::plan;
use super::read::Sweep;
use super::record::{Cell, Column, OptimumSummary, Outcome, Recorder};
use rayon::prelude::*;
use std::ops::Range;

/// The rows of a part of a sweep, and the columns they fill.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    /// The columns, in order.
    pub columns: Vec<Column>,
    /// One row per run, in run order, one cell per column.
    pub rows: Vec<Vec<Cell>>,
}

/// Runs `runs` of `sweep` on `jobs` threads (all cores when `None`), calling `done` after each
/// run from whichever thread made it. Errs only when the sweep cannot run at all (its base file
/// no longer reads, or the range lies outside the sweep); a run that fails is a row saying why.
pub fn run(
    sweep: &Sweep,
    runs: Range<usize>,
    jobs: Option<usize>,
    done: &(dyn Fn() + Sync),
) -> Result<Table, String> {
    let total = plan::run_count(sweep);
    if runs.start > runs.end || runs.end > total {
        return Err(format!(
            "runs {}..{} lie outside the sweep's {total} runs",
            runs.start, runs.end
        ));
    }
    let plain = sweep.base.instantiate(&[])?;
    let recorder = Recorder::new(sweep, &plain);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.unwrap_or(0))
        .build()
        .map_err(|e| format!("cannot start the sweep's threads: {e}"))?;
    let rows = pool.install(|| {
        runs.into_par_iter()
            .map(|run| {
                let values = plan::values(sweep, run);
                let outcome = make(sweep, &values);
                done();
                recorder.row(run, &values, &outcome)
            })
            .collect()
    });
    Ok(Table {
        columns: recorder.columns(),
        rows,
    })
}

/// One run with `values` at the variables' paths.
fn make(sweep: &Sweep, values: &[f64]) -> Outcome {
    let assignments: Vec<_> = sweep
        .variables
        .iter()
        .map(|v| &v.path)
        .zip(values.iter().copied())
        .collect();
    match sweep.base.instantiate(&assignments) {
        Err(why) => Outcome::Refused(why),
        Ok(Instance::Scenario(scenario)) => simulate(&scenario),
        Ok(Instance::Problem(problem)) => optimize(&problem),
    }
}

fn simulate(scenario: &crate::scenario::Scenario) -> Outcome {
    let mut controller = match scenario.law() {
        Ok(c) => c,
        Err(why) => return Outcome::Refused(why),
    };
    let Some(trajectory) = crate::simulate::simulate(
        scenario.model.id(),
        &scenario.setup,
        controller.as_mut(),
        &mut |_| {},
    ) else {
        return Outcome::Refused(format!("no model `{}`", scenario.model.id()));
    };
    Outcome::Simulated(Box::new(crate::metrics::summary(scenario, &trajectory)))
}

fn optimize(problem: &crane_ocp::problem::Problem) -> Outcome {
    let solution = match crane_ocp::optimize(problem) {
        Ok(s) => s,
        Err(why) => return Outcome::Refused(why),
    };
    let peak =
        |values: &[Vec<f64>], i: usize| values.iter().map(|v| v[i].abs()).fold(0.0, f64::max);
    let n = problem.model.coordinates().len();
    let kkt = solution.kkt();
    Outcome::Optimized(Box::new(OptimumSummary {
        converged: solution.converged(),
        status: format!("{:?}", solution.outcome.status),
        cost: solution.cost(),
        duration: solution.t.last().copied().unwrap_or(0.0),
        iterations: solution.outcome.iterations,
        kkt: [kkt.stationarity, kkt.equality, kkt.bounds],
        coordinates: (0..n)
            .map(|i| {
                (
                    peak(&solution.q, i),
                    solution.q.last().map_or(0.0, |q| q[i]),
                )
            })
            .collect(),
        inputs: (0..problem.model.inputs().len())
            .map(|j| peak(&solution.u, j))
            .collect(),
    }))
}
