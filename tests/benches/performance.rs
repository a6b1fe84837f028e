//! The side-by-side benchmark, one command: `cargo bench -p crane-tests --bench performance`.
//!
//! Per model, in one run on this machine: the Rust pipeline's derivation + simplification +
//! emission time against CasADi's and SymPy's derivations of the same model files
//! (`build-tools/casadi/bench.py`, run from here when Python with casadi and sympy is
//! installed); the operation count of the generated M + C + G against CasADi's instruction
//! count and SymPy's simplified + CSE'd count; and the evaluation time per call of the
//! generated `mass_coriolis_gravity` against CasADi's generated C code (compiled here with
//! `gcc -O3` and called through the same harness) and against the floor of computing the
//! sin/cos of every angle coordinate once. The same derivation and evaluation figures for
//! symplex, from the models written against its API in `tests/symplex-side` (built and run
//! from here, its code compiled with rustc and loaded like CasADi's). Writes
//! `docs/performance.md` with `-- --write`.

use build_tools::generate::model_files;
use build_tools::generate_model;
use crane_models::LagrangianModel;
use crane_models::runtime::MassCoriolisGravity;
use crane_tests::bench::{CasadiFunction, compile_and_load, load_casadi};
use crane_tests::sampling::{coordinate_at, parameter_at, rate_at};
use crane_tests::workspace_root;
use nalgebra::SVector;
use serde_json::Value;
use std::collections::BTreeMap;
use std::hint::black_box;
use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

const STATES: usize = 256;
const ROUNDS: usize = 301;

/// Median of `runs` timings of `f`.
fn median(runs: usize, mut f: impl FnMut()) -> Duration {
    let mut times: Vec<Duration> = (0..runs)
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed()
        })
        .collect();
    times.sort();
    times[runs / 2]
}

fn per_call(d: Duration) -> f64 {
    d.as_nanos() as f64 / STATES as f64
}

/// Deterministic varying states inside the model's domain, and the default parameters.
struct Inputs {
    q: Vec<Vec<f64>>,
    qd: Vec<Vec<f64>>,
    params: Vec<f64>,
}

fn inputs<M: LagrangianModel<N>, const N: usize>() -> Inputs {
    let mut x = 0x2545f4914f6cdd1du64;
    let mut next = move || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut q = Vec::new();
    let mut qd = Vec::new();
    for _ in 0..STATES {
        q.push(
            (0..N)
                .map(|i| coordinate_at(&M::COORDINATES[i], next()))
                .collect(),
        );
        qd.push((0..N).map(|_| rate_at(next())).collect());
    }
    let params = M::PARAMETERS.iter().map(|p| parameter_at(p, 0.5)).collect();
    Inputs { q, qd, params }
}

struct Evaluation {
    n: usize,
    inputs: Inputs,
    /// One round of the generated `mass_coriolis_gravity` over all states.
    round: Box<dyn Fn()>,
    generated_ns: f64,
    trig_floor_ns: f64,
}

fn evaluate<M: LagrangianModel<N> + 'static, const N: usize>() -> (String, Evaluation)
where
    M::Params<f64>: 'static,
{
    let inputs = inputs::<M, N>();
    let p = M::params_from_slice(&inputs.params).unwrap();
    let states: Vec<(SVector<f64, N>, SVector<f64, N>)> = inputs
        .q
        .iter()
        .zip(&inputs.qd)
        .map(|(q, qd)| {
            (
                SVector::from_column_slice(q),
                SVector::from_column_slice(qd),
            )
        })
        .collect();
    let round = move || {
        for (q, qd) in &states {
            black_box(M::mass_coriolis_gravity(&p, black_box(q), black_box(qd)));
        }
    };
    let generated = median(ROUNDS, &round);
    let angles: Vec<usize> = (0..N)
        .filter(|&i| M::COORDINATES[i].unit == "rad")
        .collect();
    let qs: Vec<SVector<f64, N>> = inputs
        .q
        .iter()
        .map(|q| SVector::from_column_slice(q))
        .collect();
    let floor = median(ROUNDS, || {
        for q in &qs {
            let q = black_box(q);
            for &i in &angles {
                black_box(q[i].sin_cos());
            }
        }
    });
    let e = Evaluation {
        n: N,
        inputs,
        round: Box::new(round),
        generated_ns: per_call(generated),
        trig_floor_ns: per_call(floor),
    };
    (M::ID.to_owned(), e)
}

/// CasADi's generated `mcg_<id>` in `dir`, compiled with gcc -O3 and loaded.
fn load_mcg(dir: &Path, id: &str) -> Result<CasadiFunction, String> {
    load_casadi(
        &dir.join(format!("{id}.c")),
        &dir.join(format!("{id}.so")),
        &format!("mcg_{id}"),
    )
}

/// CasADi's M, C, G (column-major, dense) at each state, and the median times per call of
/// the generated code and of CasADi's, measured in alternating rounds so that drift in the
/// machine's speed affects both alike.
fn time_casadi(f: &CasadiFunction, e: &Evaluation) -> (f64, f64, Vec<Vec<f64>>) {
    let n = e.n;
    let [sz_arg, sz_res, sz_iw, sz_w] = f.sizes.map(|s| s.max(3) as usize);
    let mut iw = vec![0i64; sz_iw];
    let mut w = vec![0f64; sz_w];
    let mut m = vec![0f64; n * n];
    let mut c = vec![0f64; n * n];
    let mut g = vec![0f64; n];
    let mut outputs = Vec::new();
    let call = |q: &[f64],
                qd: &[f64],
                iw: &mut [i64],
                w: &mut [f64],
                m: &mut [f64],
                c: &mut [f64],
                g: &mut [f64]| {
        let mut arg: Vec<*const f64> = vec![std::ptr::null(); sz_arg];
        arg[..3].copy_from_slice(&[q.as_ptr(), qd.as_ptr(), e.inputs.params.as_ptr()]);
        let mut res: Vec<*mut f64> = vec![std::ptr::null_mut(); sz_res];
        res[..3].copy_from_slice(&[m.as_mut_ptr(), c.as_mut_ptr(), g.as_mut_ptr()]);
        // SAFETY: every pointer refers to a live buffer of the size CasADi reported.
        unsafe {
            (f.eval)(
                arg.as_ptr(),
                res.as_ptr(),
                iw.as_mut_ptr(),
                w.as_mut_ptr(),
                0,
            )
        };
    };
    for (q, qd) in e.inputs.q.iter().zip(&e.inputs.qd) {
        call(q, qd, &mut iw, &mut w, &mut m, &mut c, &mut g);
        outputs.push([m.clone(), c.clone(), g.clone()].concat());
    }
    let (ours, theirs) = alternate(e, || {
        for (q, qd) in e.inputs.q.iter().zip(&e.inputs.qd) {
            call(
                black_box(q),
                black_box(qd),
                &mut iw,
                &mut w,
                &mut m,
                &mut c,
                &mut g,
            );
            black_box(&m);
        }
    });
    (ours, theirs, outputs)
}

/// Median times per call of the generated code and of `theirs` (one round over all
/// states), measured in alternating rounds so that drift in the machine's speed affects
/// both alike.
fn alternate(e: &Evaluation, mut theirs: impl FnMut()) -> (f64, f64) {
    let mut ours_times = Vec::with_capacity(ROUNDS);
    let mut their_times = Vec::with_capacity(ROUNDS);
    for _ in 0..ROUNDS {
        let start = Instant::now();
        (e.round)();
        ours_times.push(start.elapsed());
        let start = Instant::now();
        theirs();
        their_times.push(start.elapsed());
    }
    ours_times.sort();
    their_times.sort();
    (
        per_call(ours_times[ROUNDS / 2]),
        per_call(their_times[ROUNDS / 2]),
    )
}

/// symplex's generated `mcg` behind `symplex_mcg(q, qd, params, out)` (see
/// `tests/symplex-side`), compiled here with rustc -O and loaded.
struct SymplexFunction {
    _library: libloading::Library,
    eval: unsafe extern "C" fn(*const f64, *const f64, *const f64, *mut f64),
}

fn load_symplex(dir: &Path, id: &str) -> Result<SymplexFunction, String> {
    let so = dir.join(format!("lib{id}.so"));
    let mut rustc = Command::new("rustc");
    rustc
        .args([
            "--edition",
            "2024",
            "--crate-type",
            "cdylib",
            "-C",
            "opt-level=3",
        ])
        .arg("--crate-name")
        .arg(format!("symplex_{id}"))
        .arg("-o")
        .arg(&so)
        .arg(dir.join(format!("{id}.rs")));
    let library = compile_and_load(rustc, &so)?;
    // SAFETY: the library is the wrapper `tests/symplex-side` writes, with this signature.
    unsafe {
        let eval = *library
            .get::<unsafe extern "C" fn(*const f64, *const f64, *const f64, *mut f64)>(
                b"symplex_mcg",
            )
            .map_err(|e| e.to_string())?;
        Ok(SymplexFunction {
            _library: library,
            eval,
        })
    }
}

/// symplex's M, C, G at each state (column-major, as CasADi's) and the times per call.
fn time_symplex(f: &SymplexFunction, e: &Evaluation) -> (f64, f64, Vec<Vec<f64>>) {
    let n = e.n;
    let width = 2 * n + 1;
    let mut out = vec![0f64; n * width];
    let call = |q: &[f64], qd: &[f64], out: &mut [f64]| {
        // SAFETY: q and qd hold n values, params every parameter, out n (2n + 1).
        unsafe {
            (f.eval)(
                q.as_ptr(),
                qd.as_ptr(),
                e.inputs.params.as_ptr(),
                out.as_mut_ptr(),
            )
        }
    };
    let mut outputs = Vec::new();
    for (q, qd) in e.inputs.q.iter().zip(&e.inputs.qd) {
        call(q, qd, &mut out);
        // row-major [M | C | G] to column-major M, C, then G
        let column_major =
            |offset: usize| (0..n).flat_map(move |j| (0..n).map(move |i| i * width + offset + j));
        let mut v: Vec<f64> = column_major(0).map(|k| out[k]).collect();
        v.extend(column_major(n).map(|k| out[k]));
        v.extend((0..n).map(|i| out[i * width + 2 * n]));
        outputs.push(v);
    }
    let (ours, theirs) = alternate(e, || {
        for (q, qd) in e.inputs.q.iter().zip(&e.inputs.qd) {
            call(black_box(q), black_box(qd), &mut out);
            black_box(&out);
        }
    });
    (ours, theirs, outputs)
}

/// The JSON summary `json` that `side` writes: read back as it is with `reuse`, else made
/// anew by running `side`. `None` (with the reason printed) when the side does not run,
/// e.g. when Python, casadi or sympy is missing.
fn side_summary(reuse: bool, json: &Path, mut side: Command, what: &str) -> Option<Value> {
    if !(reuse && json.exists()) {
        match side.current_dir(workspace_root()).status() {
            Ok(s) if s.success() => {}
            other => {
                eprintln!("the {what} did not run ({other:?}); its columns stay empty");
                return None;
            }
        }
    }
    serde_json::from_str(&std::fs::read_to_string(json).ok()?).ok()
}

/// `build-tools/casadi/bench.py`: CasADi's and SymPy's figures and CasADi's C code.
fn python_side(out: &Path) -> Command {
    let mut python = Command::new("python3");
    python
        .arg(workspace_root().join("build-tools/casadi/bench.py"))
        .arg("--out")
        .arg(out);
    python
}

/// `tests/symplex-side`, built and run: symplex's figures and generated code.
fn symplex_side(out: &Path) -> Command {
    let mut cargo = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned()));
    cargo
        .args(["run", "--release", "-q", "--manifest-path"])
        .arg(workspace_root().join("tests/symplex-side/Cargo.toml"))
        .arg("--target-dir")
        .arg(workspace_root().join("target/symplex-side"))
        .arg("--")
        .arg("--out")
        .arg(out);
    cargo
}

fn machine() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .map(|l| l.split(':').nth(1).unwrap_or("").trim().to_owned())
        })
        .unwrap_or_else(|| "unknown CPU".to_owned());
    let cores = std::thread::available_parallelism().map_or(0, |n| n.get());
    let version = |cmd: &str, arg: &str| {
        Command::new(cmd)
            .arg(arg)
            .output()
            .ok()
            .and_then(|o| String::from_utf8(o.stdout).ok())
            .and_then(|s| s.lines().next().map(str::to_owned))
            .unwrap_or_else(|| format!("{cmd}: not found"))
    };
    format!(
        "{cpu}, {cores} cores; {}; {}",
        version("rustc", "--version"),
        version("gcc", "--version")
    )
}

fn main() {
    let write = std::env::args().any(|a| a == "--write");
    let out = workspace_root().join("target/bench-python");
    std::fs::create_dir_all(&out).unwrap();
    // `-- --reuse` keeps the last Python and symplex runs (SymPy's simplify takes minutes)
    let reuse = std::env::args().any(|a| a == "--reuse");
    let python = side_summary(
        reuse,
        &out.join("python.json"),
        python_side(&out),
        "Python side (CasADi, SymPy)",
    );
    let symplex_out = workspace_root().join("target/bench-symplex");
    std::fs::create_dir_all(&symplex_out).unwrap();
    let symplex = side_summary(
        reuse,
        &symplex_out.join("symplex.json"),
        symplex_side(&symplex_out),
        "symplex side",
    );
    let symplex_models = symplex
        .as_ref()
        .and_then(|p| p.get("models"))
        .cloned()
        .unwrap_or(Value::Null);
    let py_models = python
        .as_ref()
        .and_then(|p| p.get("models"))
        .cloned()
        .unwrap_or(Value::Null);

    let mut evaluations: BTreeMap<String, Evaluation> = BTreeMap::new();
    macro_rules! measure {
        ($module:ident, $model:ident, $n:literal) => {
            let (id, e) = evaluate::<crane_models::generated::$module::$model, $n>();
            evaluations.insert(id, e);
        };
    }
    crane_models::for_each_model!(measure);

    let mut rows = Vec::new();
    let mut symplex_rows = Vec::new();
    let mut symplex_total = (0.0, 0.0);
    let (mut ours_total, mut casadi_total, mut sympy_total) = (0.0, 0.0, 0.0);
    let mut sympy_complete = true;
    for file in model_files(&workspace_root().join("models")).unwrap() {
        let shown = format!("models/{}", file.file_name().unwrap().to_str().unwrap());
        let text = std::fs::read_to_string(&file).unwrap();
        let generated = generate_model(&shown, &text).expect("model generates");
        let id = generated.model.id.clone();
        let derive = median(11, || {
            black_box(generate_model(&shown, &text).unwrap());
        })
        .as_secs_f64();
        ours_total += derive;
        let e = &evaluations[&id];
        let py = py_models.get(&id);
        let num = |path: &[&str]| {
            let mut v = py?;
            for k in path {
                v = v.get(k)?;
            }
            v.as_f64()
        };
        let casadi_derive = num(&["casadi", "derive_seconds"]);
        let casadi_ops = num(&["casadi", "nontrivial_ops"]);
        let sympy_raw = num(&["sympy", "derive_seconds_raw"]);
        let sympy_simplify = num(&["sympy", "derive_seconds_simplify"]);
        let sympy_ops = num(&["sympy", "ops_simplify_cse"]);
        casadi_total += casadi_derive.unwrap_or(0.0);
        match sympy_simplify {
            Some(s) => sympy_total += s,
            None => sympy_complete = false,
        }
        let (ours_ns, casadi_ns, agreement) =
            side_by_side(&id, e, py.map(|_| load_mcg(&out, &id)), time_casadi);
        let sx = symplex_models.get(&id);
        let sx_num = |key: &str| sx.and_then(|v| v.get(key)).and_then(Value::as_f64);
        let sx_raw = sx_num("derive_seconds_raw");
        let sx_simplify = sx_num("derive_seconds_simplify");
        symplex_total.0 += sx_raw.unwrap_or(0.0);
        symplex_total.1 += sx_simplify.unwrap_or(0.0);
        let (ours_vs_sx, sx_ns, sx_agreement) = side_by_side(
            &id,
            e,
            sx.map(|_| load_symplex(&symplex_out, &id)),
            time_symplex,
        );
        let o = generated.mcg_ops;
        let fmt =
            |v: Option<f64>, digits: usize| v.map_or("–".to_owned(), |v| format!("{v:.digits$}"));
        let ratio =
            |a: f64, b: Option<f64>| b.map_or("–".to_owned(), |b| format!("{:.2}", a / b));
        rows.push(format!(
            "| {id} | {:.1} | {} | {} | {} | {} | {} ({}+, {}×, {}÷, {} trig, {} √) | {} | {} | {:.1} | {} | {} | {:.1} | {} |",
            derive * 1e3,
            fmt(casadi_derive.map(|s| s * 1e3), 1),
            fmt(sympy_raw.map(|s| s * 1e3), 0),
            fmt(sympy_simplify, 1),
            generated.source.lines().count(),
            o.total(),
            o.additions,
            o.multiplications,
            o.divisions,
            o.trig,
            o.roots,
            fmt(casadi_ops, 0),
            fmt(sympy_ops, 0),
            ours_ns,
            fmt(casadi_ns, 1),
            ratio(ours_ns, casadi_ns),
            e.trig_floor_ns,
            agreement.map_or("–".to_owned(), |d| format!("{d:.0e}")),
        ));
        symplex_rows.push(format!(
            "| {id} | {:.1} | {} | {} | {} | {} | {:.1} | {} | {} | {} |",
            derive * 1e3,
            fmt(sx_raw.map(|s| s * 1e3), 1),
            fmt(sx_simplify.map(|s| s * 1e3), 1),
            generated.source.lines().count(),
            sx.and_then(|v| v.get("lines"))
                .map_or("–".to_owned(), |l| l.to_string()),
            ours_vs_sx,
            fmt(sx_ns, 1),
            ratio(ours_vs_sx, sx_ns),
            sx_agreement.map_or("–".to_owned(), |d| format!("{d:.0e}")),
        ));
    }
    let mut report = String::new();
    report.push_str("# Performance\n\n");
    report.push_str("Produced by `cargo bench -p crane-tests --bench performance -- --write` (one run; the Python side,\n`build-tools/casadi/bench.py`, is run by it). Machine: ");
    report.push_str(&machine());
    if let Some(p) = &python {
        report.push_str(&format!(
            "; CasADi {}, SymPy {}",
            p.get("casadi_version")
                .and_then(Value::as_str)
                .unwrap_or("?"),
            p.get("sympy_version")
                .and_then(Value::as_str)
                .unwrap_or("?")
        ));
    }
    report.push_str(".\n\n");
    report.push_str("Columns: derivation = parse + expand + derive + simplify + emit of one model file (median of 11) against\nCasADi's derivation of M, C, G and SymPy's, raw and with `simplify` on every entry; ops = arithmetic operations\nof the generated M + C + G (one pass, `mass_coriolis_gravity`) against CasADi's non-trivial instructions and\nSymPy's `count_ops` after `simplify` + `cse`; eval = nanoseconds per call, median over ");
    report.push_str(&format!("{ROUNDS} rounds of {STATES} varying states,\nagainst CasADi's generated C (gcc -O3, same harness, rounds alternating with ours) and against computing the
sin/cos of each angle once;\nagreement = largest relative difference between the two evaluations.\n\n"));
    report.push_str("| model | derive ours (ms) | CasADi (ms) | SymPy raw (ms) | SymPy simplify (s) | lines | ops ours | ops CasADi | ops SymPy | eval ours (ns) | CasADi (ns) | ours / CasADi | sin/cos floor (ns) | agreement |\n");
    report.push_str("|---|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|\n");
    for r in &rows {
        report.push_str(r);
        report.push('\n');
    }
    report.push_str(&format!(
        "\nAll models: our derivation {:.1} ms; CasADi's {:.1} ms; SymPy with simplify {}.\n",
        ours_total * 1e3,
        casadi_total * 1e3,
        if sympy_complete {
            format!("{sympy_total:.1} s ({:.0}× ours)", sympy_total / ours_total)
        } else {
            "not complete (a model timed out)".to_owned()
        }
    ));
    report.push_str(&format!(
        "\n## symplex\n\nThe same models written against symplex {}'s API as its user would (positions of the bodies,\n\
         `total_time_derivative`, `dynamics::manipulator_equation`, then its `Matrix::to_rust_fn` on `[M | C | G]`;\n\
         `tests/symplex-side`, built and run by this benchmark). Derivation = building T and V + M, C, G + code\n\
         generation, raw and with `simplify()` on every entry (median of 5, or one run when it takes over 0.5 s);\n\
         eval = its generated code after `simplify()`, compiled with rustc -C opt-level=3 and called through the\n\
         same harness, rounds alternating with ours; agreement as above. Lines of symplex's code count its\n\
         function only; ours count the whole generated module (docs, parameters, every method).\n\n",
        symplex
            .as_ref()
            .and_then(|s| s.get("symplex_version"))
            .and_then(Value::as_str)
            .unwrap_or("?")
    ));
    report.push_str("| model | derive ours (ms) | symplex raw (ms) | symplex simplify (ms) | lines ours | lines symplex | eval ours (ns) | symplex (ns) | ours / symplex | agreement |\n");
    report.push_str("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for r in &symplex_rows {
        report.push_str(r);
        report.push('\n');
    }
    report.push_str(&format!(
        "\nAll models: our derivation {:.1} ms; symplex's {:.1} ms raw, {:.1} ms with simplify.\n",
        ours_total * 1e3,
        symplex_total.0 * 1e3,
        symplex_total.1 * 1e3
    ));
    report.push_str(&compile_times());
    println!("{report}");
    if write {
        // the Pinocchio, dynamics and simulation benchmarks own the sections from the first
        // of their headings on
        let path = workspace_root().join("docs/performance.md");
        let previous = std::fs::read_to_string(&path).unwrap_or_default();
        if let Some(at) = [PINOCCHIO_HEADING, DYNAMICS_HEADING, SIMULATION_HEADING]
            .iter()
            .filter_map(|heading| previous.find(heading))
            .min()
        {
            report.push('\n');
            report.push_str(&previous[at..]);
        }
        std::fs::write(&path, &report).unwrap();
        println!("wrote docs/performance.md");
    }
}

/// Where `cargo bench -p crane-sim --bench simulation -- --write` writes its section.
const SIMULATION_HEADING: &str = "\n## Simulation\n";

/// Where `cargo bench -p crane-tests --bench pinocchio -- --write` writes its section.
const PINOCCHIO_HEADING: &str = "\n## Pinocchio\n";

/// Where `cargo bench -p crane-tests --bench dynamics -- --write` writes its section.
const DYNAMICS_HEADING: &str = "\n## Forward dynamics and derivatives\n";

/// Our time per call, theirs and the largest difference between the two, for another
/// implementation of the model's M + C + G when it was built and loaded; ours alone otherwise.
fn side_by_side<F>(
    id: &str,
    e: &Evaluation,
    loaded: Option<Result<F, String>>,
    time: impl Fn(&F, &Evaluation) -> (f64, f64, Vec<Vec<f64>>),
) -> (f64, Option<f64>, Option<f64>) {
    match loaded {
        Some(Ok(f)) => {
            let (ours, theirs, outputs) = time(&f, e);
            (ours, Some(theirs), Some(max_difference(id, e, &outputs)))
        }
        Some(Err(m)) => {
            eprintln!("{id}: {m}");
            (e.generated_ns, None, None)
        }
        None => (e.generated_ns, None, None),
    }
}

/// Largest relative difference between the generated (M, C, G) and CasADi's, over states.
fn max_difference(id: &str, e: &Evaluation, casadi: &[Vec<f64>]) -> f64 {
    let mut worst = 0.0f64;
    macro_rules! compare {
        ($module:ident, $model:ident, $n:literal) => {
            if id == stringify!($module) {
                type M = crane_models::generated::$module::$model;
                let p = <M as LagrangianModel<$n>>::params_from_slice(&e.inputs.params).unwrap();
                for ((q, qd), theirs) in e.inputs.q.iter().zip(&e.inputs.qd).zip(casadi) {
                    let MassCoriolisGravity {
                        mass_matrix: m,
                        coriolis_matrix: c,
                        gravity_vector: g,
                    } = <M as LagrangianModel<$n>>::mass_coriolis_gravity(
                        &p,
                        &SVector::from_column_slice(q),
                        &SVector::from_column_slice(qd),
                    );
                    // CasADi's dense outputs are column-major, as nalgebra's storage
                    let ours: Vec<f64> =
                        m.iter().chain(c.iter()).chain(g.iter()).copied().collect();
                    let scale = theirs.iter().fold(1.0f64, |a, x| a.max(x.abs()));
                    for (a, b) in ours.iter().zip(theirs) {
                        worst = worst.max((a - b).abs() / scale);
                    }
                }
            }
        };
    }
    crane_models::for_each_model!(compare);
    worst
}

/// Compile time of `crane-models` alone (its dependencies already built), debug and release,
/// in a target directory of its own so the numbers do not depend on what was built before.
fn compile_times() -> String {
    let target = workspace_root().join("target/bench-compile");
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned());
    let build = |release: bool| -> Option<f64> {
        let mut cmd = Command::new(&cargo);
        cmd.args(["build", "-q", "-p", "crane-models", "--lib"])
            .arg("--target-dir")
            .arg(&target)
            .current_dir(workspace_root());
        if release {
            cmd.arg("--release");
        }
        cmd.status().ok().filter(|s| s.success())?;
        // touch the crate so only it is rebuilt
        let lib = workspace_root().join("crane-models/src/lib.rs");
        let text = std::fs::read(&lib).ok()?;
        std::fs::write(&lib, &text).ok()?;
        let start = Instant::now();
        cmd.status().ok().filter(|s| s.success())?;
        Some(start.elapsed().as_secs_f64())
    };
    let fmt = |v: Option<f64>| v.map_or("–".to_owned(), |s| format!("{s:.1} s"));
    format!(
        "\nCompile time of `crane-models` (all {} generated models, dependencies already built): debug {}, release {}.\n",
        crane_models::generated::MODELS.len(),
        fmt(build(false)),
        fmt(build(true))
    )
}
