//! Trajectory optimisation of every shipped problem, ours against CasADi's IPOPT and
//! sqpmethod on the same program built from the same model file, measured in one run:
//! `cargo bench -p crane-ocp --bench optimize`, and with `-- --write` into the "Optimal
//! control" section of `docs/performance.md`. The Python side is
//! `build-tools/casadi/optimize.py --timing --sqpmethod`, run by this benchmark.

use crane_tests::bench::replace_section;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

const HEADING: &str = "## Optimal control";
const RUNS: usize = 5;

struct Ours {
    median: f64,
    worst: f64,
    iterations: usize,
    cost: f64,
    converged: bool,
}

fn ours(path: &Path) -> Ours {
    let problem = crane_ocp::read_problem(path).unwrap_or_else(|e| panic!("{e}"));
    let mut times = Vec::new();
    let mut last = None;
    for _ in 0..RUNS {
        let start = Instant::now();
        let solution = crane_ocp::optimize(&problem).unwrap_or_else(|e| panic!("{e}"));
        times.push(start.elapsed().as_secs_f64());
        last = Some(solution);
    }
    times.sort_by(f64::total_cmp);
    let solution = last.expect("at least one run");
    Ours {
        median: times[RUNS / 2],
        worst: times[RUNS - 1],
        iterations: solution.outcome.iterations,
        cost: solution.cost(),
        converged: solution.converged(),
    }
}

fn casadi(root: &Path, paths: &[PathBuf]) -> Option<serde_json::Value> {
    let output = Command::new("python3")
        .arg(root.join("build-tools/casadi/optimize.py"))
        .arg("--timing")
        .arg("--sqpmethod")
        .args(paths)
        .output()
        .map_err(|e| eprintln!("python3: {e}"))
        .ok()?;
    if !output.status.success() {
        eprintln!("{}", String::from_utf8_lossy(&output.stderr));
        return None;
    }
    serde_json::from_slice(&output.stdout).ok()
}

fn main() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut paths: Vec<PathBuf> = std::fs::read_dir(root.join("ocp"))
        .expect("ocp/")
        .map(|e| e.expect("an entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    paths.sort();
    let theirs = casadi(&root, &paths);
    let mut report = format!(
        "{HEADING}\n\nProduced by `cargo bench -p crane-ocp --bench optimize -- --write` (one run; the \
         CasADi side, `build-tools/casadi/optimize.py --timing --sqpmethod`, is run by it). Each \
         problem is solved from the same initial guess by our SQP (Gauss–Newton Hessian, Clarabel \
         QPs; median and worst of {RUNS} solves) and, once, by CasADi's IPOPT (exact Hessian, \
         MUMPS) and sqpmethod (exact Hessian, qrqp QPs); times are each solver's wall time. A cost \
         that differs is a different local optimum (docs/optimal-control.md).\n\n\
         | problem | ours: s (worst) | iterations | cost | IPOPT: s | iterations | cost | ours / IPOPT | sqpmethod: s | cost | ours / sqpmethod |\n\
         |---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n"
    );
    for path in &paths {
        let stem = path
            .file_stem()
            .expect("a stem")
            .to_string_lossy()
            .into_owned();
        let o = ours(path);
        let entry = theirs.as_ref().map(|t| &t[&stem]);
        let field = |solver: &str, key: &str| entry.and_then(|e| e[solver][key].as_f64());
        let cell =
            |v: Option<f64>, digits: usize| v.map_or("–".to_owned(), |v| format!("{v:.digits$}"));
        let ratio = |s: Option<f64>, ok: bool| match s {
            Some(s) if ok => format!("{:.3}", o.median / s),
            _ => "–".to_owned(),
        };
        let solved = |solver: &str| entry.is_some_and(|e| e[solver]["success"] == true);
        let _ = writeln_row(
            &mut report,
            &[
                format!("`{stem}`"),
                format!(
                    "{:.3} ({:.3}){}",
                    o.median,
                    o.worst,
                    if o.converged { "" } else { " not converged" }
                ),
                o.iterations.to_string(),
                format!("{:.9}", o.cost),
                cell(field("ipopt", "seconds"), 3),
                cell(field("ipopt", "iterations"), 0),
                cell(field("ipopt", "cost"), 9),
                ratio(field("ipopt", "seconds"), solved("ipopt")),
                if solved("sqpmethod") {
                    cell(field("sqpmethod", "seconds"), 3)
                } else {
                    "failed".to_owned()
                },
                if solved("sqpmethod") {
                    cell(field("sqpmethod", "cost"), 9)
                } else {
                    "–".to_owned()
                },
                ratio(field("sqpmethod", "seconds"), solved("sqpmethod")),
            ],
        );
    }
    print!("{report}");
    if std::env::args().any(|a| a == "--write") {
        let file = root.join("docs/performance.md");
        let previous = std::fs::read_to_string(&file).unwrap_or_default();
        std::fs::write(&file, replace_section(&previous, HEADING, &report)).expect("writes");
        eprintln!("wrote {}", file.display());
    }
}

fn writeln_row(out: &mut String, cells: &[String]) -> std::fmt::Result {
    use std::fmt::Write;
    writeln!(out, "| {} |", cells.join(" | "))
}
