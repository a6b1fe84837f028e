//! Simulation speed, as ratios measured in one run: `cargo bench -p crane-sim --bench simulation`
//! (`-- --write` puts the tables into the "Simulation" section of `docs/performance.md`).
//!
//! - every scenario but those under NMPC (the `nmpc` benchmark of `crane-ocp` times those):
//!   simulated seconds per wall-clock second, and our wall time over CasADi's
//!   for the same scenario (CVODES on its SX function, same tolerances, integrators built
//!   before timing; `build-tools/casadi/simulate.py --time`), medians of repeated runs;
//! - every model: one RK4 step over the four forward-dynamics calls it makes, in alternating
//!   rounds over the same states.

use crane_models::LagrangianModel;
use crane_sim::integrate::{State, rk4_step};
use crane_sim::scenario::{Scenario, read_scenario};
use crane_tests::bench::replace_section;
use crane_tests::workspace_root;
use nalgebra::SVector;
use std::hint::black_box;
use std::path::PathBuf;
use std::process::Command;
use std::time::Instant;

const REPEATS: usize = 7;

fn median(mut values: Vec<f64>) -> f64 {
    values.sort_by(f64::total_cmp);
    values[values.len() / 2]
}

fn ours(scenario: &Scenario) -> f64 {
    let runs = (0..REPEATS)
        .map(|_| {
            let mut controller = scenario
                .law()
                .expect("a scenario that reads builds its law");
            let start = Instant::now();
            let trajectory = crane_sim::simulate::simulate(
                scenario.model.id(),
                &scenario.setup,
                controller.as_mut(),
                &mut |_| {},
            );
            let elapsed = start.elapsed().as_secs_f64();
            black_box(trajectory);
            elapsed
        })
        .collect();
    median(runs)
}

fn casadi(paths: &[PathBuf]) -> Option<serde_json::Value> {
    let output = Command::new("python3")
        .arg(workspace_root().join("build-tools/casadi/simulate.py"))
        .args(["--time", &REPEATS.to_string()])
        .args(paths)
        .output()
        .ok()?;
    if !output.status.success() {
        eprintln!(
            "CasADi side failed: {}",
            String::from_utf8_lossy(&output.stderr)
        );
        return None;
    }
    serde_json::from_slice(&output.stdout).ok()
}

/// Nanoseconds per RK4 step and per four forward-dynamics calls, alternating.
fn rk4_overhead<M: LagrangianModel<N>, const N: usize>() -> (f64, f64) {
    let params = M::default_params();
    let states: Vec<State<N>> = (0..64)
        .map(|k| {
            let s = k as f64 / 64.0;
            State::new(
                SVector::from_fn(|i, _| {
                    0.05 * (s + i as f64).sin()
                        + if M::COORDINATES[i].domain.lower.is_some() {
                            1.0
                        } else {
                            0.0
                        }
                }),
                SVector::from_fn(|i, _| 0.1 * (2.0 * s + i as f64).cos()),
            )
        })
        .collect();
    let tau = SVector::<f64, N>::from_fn(|i, _| 0.5 * i as f64);
    let h = 1e-3;
    // the four states each step evaluates, recorded once, so the calls timed alone are the
    // very calls the step makes
    let mut stages: Vec<State<N>> = Vec::new();
    for x in &states {
        let mut f = |_: f64, y: &State<N>| {
            stages.push(*y);
            M::forward_dynamics(&params, &y.q, &y.qd, &tau).map(|a| State::new(y.qd, a))
        };
        rk4_step(&mut f, 0.0, x, h).expect("a step inside the domain");
    }
    let (mut step_times, mut call_times) = (Vec::new(), Vec::new());
    for _ in 0..201 {
        let start = Instant::now();
        for x in &states {
            let mut f = |_: f64, y: &State<N>| {
                M::forward_dynamics(&params, &y.q, &y.qd, &tau).map(|a| State::new(y.qd, a))
            };
            let _ = black_box(rk4_step(&mut f, 0.0, black_box(x), h));
        }
        step_times.push(start.elapsed().as_nanos() as f64 / states.len() as f64);
        let start = Instant::now();
        for y in &stages {
            let _ = black_box(M::forward_dynamics(
                &params,
                black_box(&y.q),
                black_box(&y.qd),
                &tau,
            ));
        }
        call_times.push(start.elapsed().as_nanos() as f64 / states.len() as f64);
    }
    (median(step_times), median(call_times))
}

/// Rows of the RK4 table, filled by `overhead!` for each model (a macro that `for_each_model!`
/// calls cannot name a local of `main`).
static ROWS: std::sync::Mutex<String> = std::sync::Mutex::new(String::new());

macro_rules! overhead {
    ($module:ident, $model:ident, $n:literal) => {{
        let (step, calls) = rk4_overhead::<crane_models::generated::$module::$model, $n>();
        let row = format!(
            "| {} | {step:.0} | {calls:.0} | {:.2} |\n",
            stringify!($module),
            step / calls
        );
        ROWS.lock().expect("rows").push_str(&row);
    }};
}

/// The heading of the section this benchmark owns in `docs/performance.md`.
const SECTION_HEADING: &str = "\n## Simulation\n";

fn main() {
    let write = std::env::args().any(|a| a == "--write");
    let mut paths: Vec<PathBuf> = std::fs::read_dir(workspace_root().join("scenarios"))
        .expect("scenarios/")
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        // a run under NMPC is timed by its optimiser, not its integrator: `crane-ocp`'s `nmpc`
        // benchmark measures that, against CasADi's solvers
        .filter(|p| {
            read_scenario(p).map_or(true, |s| {
                s.controller.as_ref().is_none_or(|c| c.predictive.is_none())
            })
        })
        .collect();
    paths.sort();
    let reference = casadi(&paths);
    let mut report = String::from(SECTION_HEADING.trim_start());
    report.push_str(&format!(
        "\nProduced by `cargo bench -p crane-sim --bench simulation -- --write` (one run). Per scenario: \
         the wall time of one run (median of {REPEATS}), simulated seconds per wall-clock second, and \
         CasADi integrating the same scenario file (`build-tools/casadi/simulate.py --time`: CVODES on \
         its SX function, the scenario's tolerances, integrators built before timing). Per model: one \
         RK4 step against the four forward-dynamics calls it makes, at the same states, in \
         nanoseconds, medians of 201 alternating rounds over 64 states.\n\n"
    ));
    report.push_str(
        "| scenario | simulated s | ours (ms) | × real time | CasADi (ms) | ours / CasADi |\n",
    );
    report.push_str("|---|---:|---:|---:|---:|---:|\n");
    for path in &paths {
        let scenario = read_scenario(path).expect("scenario");
        let wall = ours(&scenario);
        let theirs = reference.as_ref().and_then(|r| r[&scenario.name].as_f64());
        let (casadi_ms, ratio) = match theirs {
            Some(t) => (format!("{:.1}", t * 1e3), format!("{:.3}", wall / t)),
            None => ("–".to_owned(), "–".to_owned()),
        };
        report.push_str(&format!(
            "| {} | {} | {:.2} | {:.0} | {casadi_ms} | {ratio} |\n",
            scenario.name,
            scenario.setup.duration,
            wall * 1e3,
            scenario.setup.duration / wall
        ));
    }
    report.push_str("\n| model | RK4 step (ns) | 4 × forward_dynamics (ns) | ratio |\n");
    report.push_str("|---|---:|---:|---:|\n");
    crane_models::for_each_model!(overhead);
    report.push_str(&ROWS.lock().expect("rows"));
    print!("{report}");
    if write {
        let path = workspace_root().join("docs/performance.md");
        let previous = std::fs::read_to_string(&path).expect("docs/performance.md");
        let heading = SECTION_HEADING.trim();
        std::fs::write(&path, replace_section(&previous, heading, &report))
            .expect("write docs/performance.md");
        println!("wrote docs/performance.md");
    }
}
