//! The symplex column of the performance benchmark (`cargo bench -p crane-tests --bench
//! performance` runs this): for every crane model, builds T and V with symplex
//! (`models.rs`), derives M, C, G with `symplex::dynamics::manipulator_equation`, and emits
//! Rust with symplex's own code generator, raw and after `simplify()` on every entry, timing
//! each. Writes per model `<id>.rs` (the simplified code, behind a C-ABI entry point the
//! benchmark loads) and a summary `symplex.json` into `--out DIR`.
//!
//! `symplex-side --out DIR [--only ID]`.

mod models;

use std::time::{Duration, Instant};
use symplex::dynamics::manipulator_equation;
use symplex::prelude::*;

/// Median over a few runs when one run is quick, the single time when it is not.
fn timed<T>(mut f: impl FnMut() -> T) -> (Duration, T) {
    let start = Instant::now();
    let first = f();
    let once = start.elapsed();
    if once > Duration::from_millis(500) {
        return (once, first);
    }
    let mut times: Vec<Duration> = (0..5)
        .map(|_| {
            let start = Instant::now();
            std::hint::black_box(f());
            start.elapsed()
        })
        .collect();
    times.sort();
    (times[2], first)
}

/// `[M | C | G]`, n × (2n + 1), and the names of the function's arguments in order.
fn derive(build: models::Builder, simplify: bool) -> (Matrix, Vec<String>, usize) {
    let ctx = Context::new();
    let spec = build(&ctx);
    let q: Vec<&Ex> = spec.q.iter().collect();
    let qd: Vec<&Ex> = spec.qd.iter().collect();
    let eq = manipulator_equation(&spec.kinetic, &spec.potential, &q, &qd)
        .expect("T is quadratic in the velocities");
    let n = q.len();
    let entry = |e: &Ex| if simplify { e.simplify() } else { e.clone() };
    let rows = (0..n)
        .map(|i| {
            (0..n)
                .map(|j| entry(eq.mass.get(i, j)))
                .chain((0..n).map(|j| entry(eq.coriolis.get(i, j))))
                .chain(std::iter::once(entry(&eq.gravity[i])))
                .collect()
        })
        .collect();
    let names = spec
        .q
        .iter()
        .chain(&spec.qd)
        .chain(&spec.params)
        .map(|e| e.to_string())
        .collect();
    (Matrix::new(rows).expect("a non-empty matrix"), names, n)
}

fn generate(build: models::Builder, simplify: bool) -> (String, Vec<String>, usize) {
    let (mcg, names, n) = derive(build, simplify);
    let args: Vec<&str> = names.iter().map(String::as_str).collect();
    let code = mcg.to_rust_fn("mcg", &args).expect("symplex emits Rust");
    (code, names, n)
}

/// The generated function behind `symplex_mcg(q, qd, params, out)`, `out` row-major `[M | C | G]`.
fn library(code: &str, names: &[String], n: usize) -> String {
    let params = names.len() - 2 * n;
    let args: Vec<String> = (0..n)
        .map(|i| format!("q[{i}]"))
        .chain((0..n).map(|i| format!("qd[{i}]")))
        .chain((0..params).map(|i| format!("p[{i}]")))
        .collect();
    format!(
        "#![allow(non_snake_case, unused_parens, unused_variables, clippy::all)]\n\n{code}\n\n\
         /// # Safety\n/// `q`, `qd` hold {n} values, `p` {params}, `out` room for {out}.\n\
         #[unsafe(no_mangle)]\n\
         pub unsafe extern \"C\" fn symplex_mcg(q: *const f64, qd: *const f64, p: *const f64, out: *mut f64) {{\n\
         \x20   let (q, qd, p) = unsafe {{ (std::slice::from_raw_parts(q, {n}), std::slice::from_raw_parts(qd, {n}), std::slice::from_raw_parts(p, {params})) }};\n\
         \x20   let r = mcg({});\n\
         \x20   unsafe {{ std::ptr::copy_nonoverlapping(r.as_ptr(), out, r.len()) }};\n\
         }}\n",
        args.join(", "),
        out = n * (2 * n + 1),
    )
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let value = |flag: &str| {
        args.iter()
            .position(|a| a == flag)
            .and_then(|i| args.get(i + 1))
            .cloned()
    };
    let out = std::path::PathBuf::from(value("--out").unwrap_or_else(|| ".".to_owned()));
    let only = value("--only");
    std::fs::create_dir_all(&out).expect("the output directory can be made");
    let mut models = serde_json::Map::new();
    for (id, build) in models::ALL {
        if only.as_deref().is_some_and(|o| o != id) {
            continue;
        }
        let (raw, _) = timed(|| generate(build, false));
        let (simplified, (code, names, n)) = timed(|| generate(build, true));
        eprintln!(
            "{id}: raw {:.1} ms, with simplify {:.1} ms",
            raw.as_secs_f64() * 1e3,
            simplified.as_secs_f64() * 1e3
        );
        std::fs::write(out.join(format!("{id}.rs")), library(&code, &names, n))
            .expect("the generated code can be written");
        models.insert(
            id.to_owned(),
            serde_json::json!({
                "derive_seconds_raw": raw.as_secs_f64(),
                "derive_seconds_simplify": simplified.as_secs_f64(),
                "lines": code.lines().count(),
            }),
        );
    }
    let summary = serde_json::json!({ "symplex_version": "0.57.0", "models": models });
    let json = serde_json::to_string_pretty(&summary).expect("plain values serialise") + "\n";
    std::fs::write(out.join("symplex.json"), json).expect("the summary can be written");
}
