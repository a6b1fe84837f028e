//! NMPC steps, ours against CasADi's on the same receding-horizon loop built from the same
//! files, measured in one run: `cargo bench -p crane-ocp --bench nmpc`, and with `-- --write`
//! into the "NMPC steps" section of `docs/performance.md`. The Python side is
//! `build-tools/casadi/optimize.py --nmpc-timing`, run by this benchmark.
//!
//! The loop (the same on both sides): the `[controller.nmpc]` problem of a scenario, its
//! horizon cut into N intervals (each of ⌈N_file · substeps_file / N⌉ RK4 steps, none longer
//! than the file's), from the scenario's initial state; the plant is the program's own
//! discretisation, x_{k+1} = F(x_k, u_0), so that both sides solve the same sequence of
//! problems; the first sample starts from the problem's initial guess and is solved to the
//! tolerance, every later one from the shifted plan. The times are those of the later samples.

use crane_ocp::predictive::RecedingHorizon;
use crane_ocp::problem::{Iterations, Predictive};
use crane_ocp::transcription::dynamics;
use crane_sim::scenario::read_scenario;
use crane_tests::bench::replace_section;
use std::path::{Path, PathBuf};
use std::process::Command;

const HEADING: &str = "## NMPC steps";
/// Samples per loop; the first (cold) is not timed.
const SAMPLES: usize = 21;
/// The loops: scenario file, intervals N, iterations per sample.
const LOOPS: &[(&str, usize, Iterations)] = &[
    ("overhead_crane_3d_laus_nmpc", 20, Iterations::Converge),
    ("overhead_crane_3d_laus_nmpc", 50, Iterations::Converge),
    ("knuckle_boom_crane_nmpc_nominal", 20, Iterations::Converge),
    ("knuckle_boom_crane_nmpc_nominal", 50, Iterations::Converge),
    ("overhead_crane_3d_laus_nmpc", 20, Iterations::RealTime),
    ("overhead_crane_3d_laus_nmpc", 50, Iterations::RealTime),
    ("knuckle_boom_crane_nmpc_nominal", 20, Iterations::RealTime),
    ("knuckle_boom_crane_nmpc_nominal", 40, Iterations::RealTime),
    ("knuckle_boom_crane_nmpc_nominal", 50, Iterations::RealTime),
];

/// Median and worst of a loop's warm samples, s, and its iterations.
struct Times {
    median: f64,
    worst: f64,
    iterations: usize,
    converged: usize,
}

/// RK4 steps per interval for N intervals: no longer than the file's own RK4 step, which
/// its author chose to resolve the swing.
fn substeps_for(horizon: crane_ocp::problem::Horizon, intervals: usize) -> usize {
    (horizon.intervals * horizon.substeps).div_ceil(intervals)
}

fn mode(iterations: Iterations) -> &'static str {
    match iterations {
        Iterations::Converge => "converge",
        Iterations::RealTime => "real-time",
    }
}

fn ours(path: &Path, intervals: usize, iterations: Iterations) -> Times {
    let scenario = read_scenario(path).unwrap_or_else(|e| panic!("{e}"));
    let spec = scenario.controller.as_ref().expect("a law");
    let mut problem = spec.predictive.clone().expect("law nmpc").problem;
    problem.horizon.substeps = substeps_for(problem.horizon, intervals);
    problem.horizon.intervals = intervals;
    let h = problem.horizon.interval();
    let substeps = problem.horizon.substeps;
    let plant = dynamics(problem.model.id(), &problem.parameters).expect("a generated model");
    let mut x: Vec<f64> = scenario
        .setup
        .q0
        .iter()
        .chain(&scenario.setup.qd0)
        .copied()
        .collect();
    let mut controller = RecedingHorizon::new(Predictive {
        problem,
        iterations,
    });
    let mut u = vec![0.0; controller.inputs()];
    for k in 0..SAMPLES {
        controller.control(&x, &mut u).unwrap_or_else(|e| {
            panic!(
                "{} at N = {intervals}, sample {k}: {e}; x = {x:?}; {:?}",
                path.display(),
                controller.steps()
            )
        });
        let step = plant
            .interval(&x, &u, h, substeps)
            .unwrap_or_else(|e| panic!("{e}"));
        x = step.next.iter().copied().collect();
    }
    let steps = &controller.steps()[1..];
    let mut times: Vec<f64> = steps.iter().map(|s| s.seconds).collect();
    times.sort_by(f64::total_cmp);
    Times {
        median: times[times.len() / 2],
        worst: times[times.len() - 1],
        iterations: steps.iter().map(|s| s.iterations).sum(),
        converged: steps
            .iter()
            .filter(|s| s.status == crane_ocp::sqp::Status::Converged)
            .count(),
    }
}

fn casadi(root: &Path) -> Option<serde_json::Value> {
    let mut command = Command::new("python3");
    command
        .arg(root.join("build-tools/casadi/optimize.py"))
        .arg("--nmpc-timing")
        .arg(SAMPLES.to_string());
    for (name, intervals, iterations) in LOOPS {
        command.arg(format!(
            "{}:{intervals}:{}",
            root.join("scenarios")
                .join(format!("{name}.toml"))
                .display(),
            mode(*iterations)
        ));
    }
    let output = command
        .output()
        .map_err(|e| eprintln!("python3: {e}"))
        .ok()?;
    if !output.status.success() {
        eprintln!("{}", String::from_utf8_lossy(&output.stderr));
        return None;
    }
    serde_json::from_slice(&output.stdout).ok()
}

fn ms(seconds: f64) -> String {
    format!("{:.3}", seconds * 1e3)
}

fn main() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    // `-- KEY` runs the loops whose `scenario:N:iterations` contains KEY, ours alone (for a
    // profiler)
    let filter: Option<String> = std::env::args().skip(1).find(|a| !a.starts_with("--"));
    let theirs = if filter.is_some() {
        None
    } else {
        casadi(&root)
    };
    let mut report = format!(
        "{HEADING}\n\nProduced by `cargo bench -p crane-ocp --bench nmpc -- --write` (one run; the \
         CasADi side, `build-tools/casadi/optimize.py --nmpc-timing`, is run by it). The \
         `[controller.nmpc]` problem of a scenario with its horizon cut into N intervals (RK4 \
         steps no longer than the file's), run from the scenario's start as a receding-horizon \
         loop of {SAMPLES} samples whose plant is the program's own discretisation, so that both \
         sides solve the same problems; the first sample, solved to the tolerance from the \
         problem's guess, is not timed. \"converge\": each sample \
         solved to the file's tolerance (ours: Gauss–Newton SQP with Clarabel QPs; CasADi: IPOPT \
         warm-started, and sqpmethod with qrqp); \"real-time\": one SQP iteration per sample (ours \
         and sqpmethod with max_iter = 1). Times in ms per sample, median (worst).\n\n\
         | problem | N | iterations | ours: ms | ours: SQP iterations in all (samples converged) | sqpmethod: ms | ours / sqpmethod | IPOPT: ms | ours / IPOPT |\n\
         |---|---:|---|---:|---:|---:|---:|---:|---:|\n"
    );
    for (name, intervals, iterations) in LOOPS {
        let key = format!("{name}:{intervals}:{}", mode(*iterations));
        if filter.as_ref().is_some_and(|f| !key.contains(f.as_str())) {
            continue;
        }
        let path = root.join("scenarios").join(format!("{name}.toml"));
        let ours = ours(&path, *intervals, *iterations);
        let side = |solver: &str| {
            theirs
                .as_ref()
                .and_then(|t| t.get(&key))
                .and_then(|t| t.get(solver))
                .and_then(|t| Some((t.get("median")?.as_f64()?, t.get("worst")?.as_f64()?)))
        };
        let cell = |t: Option<(f64, f64)>| {
            t.map_or("–".to_owned(), |(m, w)| format!("{} ({})", ms(m), ms(w)))
        };
        let ratio = |t: Option<(f64, f64)>| {
            t.map_or("–".to_owned(), |(m, w)| {
                format!("{:.3} ({:.3})", ours.median / m, ours.worst / w)
            })
        };
        let sqp = side("sqpmethod");
        let ipopt = side("ipopt");
        report.push_str(&format!(
            "| {name} | {intervals} | {} | {} ({}) | {} ({}/{}) | {} | {} | {} | {} |\n",
            mode(*iterations),
            ms(ours.median),
            ms(ours.worst),
            ours.iterations,
            ours.converged,
            SAMPLES - 1,
            cell(sqp),
            ratio(sqp),
            cell(ipopt),
            ratio(ipopt),
        ));
    }
    report.push_str(
        "\nRatios are ours over theirs for the median and, in brackets, the worst sample. \
         IPOPT has no single-iteration mode, so the real-time rows compare with sqpmethod only.\n",
    );
    print!("{report}");
    if std::env::args().any(|a| a == "--write") {
        let path = root.join("docs/performance.md");
        let text = std::fs::read_to_string(&path).expect("docs/performance.md");
        std::fs::write(&path, replace_section(&text, HEADING, &report)).expect("written");
    }
}
