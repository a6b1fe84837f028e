//! Forward dynamics and its derivatives, per model, as ratios measured in one run:
//! `cargo bench -p crane-tests --bench dynamics`.
//!
//! - what forward dynamics needs of the model, (M, C q̇, G), from the generated one-pass
//!   `mass_coriolis_force_gravity` against the full (M, C, G) and a C·q̇ product;
//!   - `forward_dynamics` (that, its finiteness checks and the Cholesky solve that skips M's
//!     structural zeros) against the same checks around (M, C, G), C·q̇ and nalgebra's
//!     general Cholesky, which is how forward dynamics was computed before;
//! - ∂q̈/∂(q, q̇) from `forward_dynamics_derivatives` (one generated pass: (M, C q̇, G), the
//!   solve for q̈, then the derivatives of the inverse dynamics at it, sharing every sin, cos
//!   and subexpression) against forward-mode dual numbers through
//!   `forward_dynamics` (2N evaluations, the generic way to get the same Jacobians), and
//!   against CasADi's generated C for q̈ and its Jacobian (`build-tools/casadi/dynamics_c.py`:
//!   its own derivation of the same model file, `solve` and `jacobian` on SX with CSE,
//!   compiled with gcc -O3), checked to agree before it is timed.
//!
//! Each pair is timed in alternating rounds over the same varying states, medians per call.
//! `-- --write` puts the table into the "Forward dynamics and derivatives" section of
//! `docs/performance.md`.

use build_tools::generate::model_files;
use crane_models::LagrangianModel;
use crane_models::runtime::MassCoriolisGravity;
use crane_tests::bench::{
    CasadiFunction, alternate as alternate_rounds, load_casadi, replace_section,
};
use crane_tests::sampling::{coordinate_at, parameter_at, rate_at};
use crane_tests::workspace_root;
use nalgebra::SVector;
use num_dual::Dual64;
use serde_json::Value;
use std::hint::black_box;
use std::path::Path;
use std::process::Command;
use std::sync::Mutex;

const STATES: usize = 128;
const ROUNDS: usize = 201;

/// Deterministic varying states inside the domain, with their forces.
struct States<const N: usize> {
    q: Vec<SVector<f64, N>>,
    qd: Vec<SVector<f64, N>>,
    tau: Vec<SVector<f64, N>>,
}

fn states<M: LagrangianModel<N>, const N: usize>() -> States<N> {
    let mut x = 0x9e3779b97f4a7c15u64;
    let mut next = move || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut s = States {
        q: Vec::new(),
        qd: Vec::new(),
        tau: Vec::new(),
    };
    for _ in 0..STATES {
        s.q.push(SVector::from_fn(|i, _| {
            coordinate_at(&M::COORDINATES[i], next())
        }));
        s.qd.push(SVector::from_fn(|_, _| rate_at(next())));
        s.tau.push(SVector::from_fn(|_, _| 10.0 * rate_at(next())));
    }
    s
}

/// Median nanoseconds per call of `ours` and `theirs`, in alternating rounds.
fn alternate(ours: impl FnMut(), theirs: impl FnMut()) -> (f64, f64) {
    alternate_rounds(ROUNDS, STATES, ours, theirs)
}

/// The table's rows, in model order.
static ROWS: Mutex<String> = Mutex::new(String::new());

/// CasADi's q̈ and ∂q̈/∂(q, q̇) at every state, as ours lays them out, and the largest
/// relative difference from ours.
fn casadi_agreement<M: LagrangianModel<N>, const N: usize>(
    f: &CasadiFunction,
    p: &M::Params<f64>,
    s: &States<N>,
) -> Result<f64, String> {
    let params = M::params_to_vec(p);
    let (mut iw, mut w) = f.work();
    let mut worst = 0.0f64;
    for k in 0..STATES {
        let mut qdd = vec![0.0; N];
        let mut jacobian = vec![0.0; 2 * N * N];
        f.call(
            &[
                s.q[k].as_slice(),
                s.qd[k].as_slice(),
                s.tau[k].as_slice(),
                &params,
            ],
            &mut [&mut qdd, &mut jacobian],
            &mut iw,
            &mut w,
        )?;
        let ours = M::forward_dynamics_derivatives(p, &s.q[k], &s.qd[k], &s.tau[k])
            .map_err(|e| e.to_string())?;
        // both column-major: ∂q̈/∂q, then ∂q̈/∂q̇
        let mine: Vec<f64> = ours
            .acceleration
            .iter()
            .chain(ours.by_coordinates.iter())
            .chain(ours.by_velocities.iter())
            .copied()
            .collect();
        let theirs: Vec<f64> = qdd.iter().chain(&jacobian).copied().collect();
        let scale = theirs.iter().fold(1.0f64, |a, x| a.max(x.abs()));
        for (a, b) in mine.iter().zip(&theirs) {
            worst = worst.max((a - b).abs() / scale);
        }
    }
    Ok(worst)
}

/// CasADi's q̈ and Jacobian at every state, timed in rounds alternating with ours.
fn time_casadi<M: LagrangianModel<N>, const N: usize>(
    f: &CasadiFunction,
    p: &M::Params<f64>,
    s: &States<N>,
) -> (f64, f64) {
    let params = M::params_to_vec(p);
    let (mut iw, mut w) = f.work();
    let mut qdd = vec![0.0; N];
    let mut jacobian = vec![0.0; 2 * N * N];
    let ours = || {
        for k in 0..STATES {
            black_box(M::forward_dynamics_derivatives(p, &s.q[k], &s.qd[k], &s.tau[k]).ok());
        }
    };
    let theirs = || {
        for k in 0..STATES {
            let inputs = [
                s.q[k].as_slice(),
                s.qd[k].as_slice(),
                s.tau[k].as_slice(),
                &params,
            ];
            black_box(
                f.call(&inputs, &mut [&mut qdd, &mut jacobian], &mut iw, &mut w)
                    .ok(),
            );
        }
    };
    alternate(ours, theirs)
}

fn row<M: LagrangianModel<N>, const N: usize>(id: &str, casadi: Option<&Path>) {
    let p = M::params_from_slice(
        &M::PARAMETERS
            .iter()
            .map(|info| parameter_at(info, 0.5))
            .collect::<Vec<_>>(),
    )
    .expect("one value per parameter");
    let pd = M::params_from_slice(
        &M::params_to_vec(&p)
            .into_iter()
            .map(Dual64::from)
            .collect::<Vec<_>>(),
    )
    .expect("one value per parameter");
    let s = states::<M, N>();
    let coriolis_force = || {
        for k in 0..STATES {
            black_box(M::mass_coriolis_force_gravity(&p, &s.q[k], &s.qd[k]));
        }
    };
    let through_full_coriolis = || {
        for k in 0..STATES {
            let MassCoriolisGravity {
                mass_matrix: m,
                coriolis_matrix: c,
                gravity_vector: g,
            } = M::mass_coriolis_gravity(&p, &s.q[k], &s.qd[k]);
            black_box((m, c * s.qd[k], g));
        }
    };
    let (force, full) = alternate(coriolis_force, through_full_coriolis);
    let forward = || {
        for k in 0..STATES {
            black_box(M::forward_dynamics(&p, &s.q[k], &s.qd[k], &s.tau[k]).ok());
        }
    };
    let general = || {
        for k in 0..STATES {
            black_box(general_forward_dynamics::<M, N>(
                &p, &s.q[k], &s.qd[k], &s.tau[k],
            ));
        }
    };
    let (fd, fd_general) = alternate(forward, general);
    let analytic = || {
        for k in 0..STATES {
            black_box(M::forward_dynamics_derivatives(&p, &s.q[k], &s.qd[k], &s.tau[k]).ok());
        }
    };
    let dual = || {
        for k in 0..STATES {
            let tau = s.tau[k].map(Dual64::from);
            for j in 0..2 * N {
                let seed = |x: &SVector<f64, N>, offset: usize| {
                    SVector::<Dual64, N>::from_fn(|i, _| {
                        Dual64::new(x[i], if i + offset == j { 1.0 } else { 0.0 })
                    })
                };
                let (q, qd) = (seed(&s.q[k], 0), seed(&s.qd[k], N));
                black_box(M::forward_dynamics(&pd, &q, &qd, &tau).ok());
            }
        }
    };
    let (d, d_dual) = alternate(analytic, dual);
    let loaded = casadi.map(|dir| {
        load_casadi(
            &dir.join(format!("fdj_{id}.c")),
            &dir.join(format!("fdj_{id}.so")),
            &format!("fdj_{id}"),
        )
    });
    let versus_casadi = match loaded {
        Some(Ok(f)) => match casadi_agreement::<M, N>(&f, &p, &s) {
            // the two solve M differently (Cholesky against CasADi's symbolic QR), so they
            // differ by rounding amplified by M's conditioning (about 6e3 for the bifilar
            // payload's 10 t on a 1 t cart) and by the Jacobian's own size; beyond 1e-8
            // they are not the same Jacobian
            Ok(agreement) if agreement <= 1e-8 => {
                let (ours, theirs) = time_casadi::<M, N>(&f, &p, &s);
                format!(
                    "{ours:.1} | {theirs:.1} | {:.3} | {agreement:.0e}",
                    ours / theirs
                )
            }
            Ok(agreement) => format!("– | – | – | differs by {agreement:.1e}, not timed"),
            Err(why) => format!("– | – | – | {why}"),
        },
        Some(Err(why)) => format!("– | – | – | {why}"),
        None => "– | – | – | CasADi not run".to_owned(),
    };
    let line = format!(
        "| {id} | {force:.1} | {full:.1} | {:.2} | {fd:.1} | {fd_general:.1} | {:.2} | {d:.1} | {d_dual:.1} | {:.2} | {versus_casadi} |",
        force / full,
        fd / fd_general,
        d / d_dual
    );
    println!("{line}");
    let mut rows = ROWS.lock().expect("rows");
    rows.push_str(&line);
    rows.push('\n');
}

/// Forward dynamics as it was computed before the C q̇ path and the structured solve: the
/// same finiteness checks around the full (M, C, G), a C·q̇ product and nalgebra's Cholesky.
fn general_forward_dynamics<M: LagrangianModel<N>, const N: usize>(
    p: &M::Params<f64>,
    q: &SVector<f64, N>,
    qd: &SVector<f64, N>,
    tau: &SVector<f64, N>,
) -> Option<SVector<f64, N>> {
    let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
    let MassCoriolisGravity {
        mass_matrix: m,
        coriolis_matrix: c,
        gravity_vector: g,
    } = M::mass_coriolis_gravity(p, q, qd);
    let coriolis = c * qd;
    if !finite(m.as_slice()) || !finite(coriolis.as_slice()) || !finite(g.as_slice()) {
        return None;
    }
    let rhs = tau - coriolis - g;
    let qdd = nalgebra::Cholesky::new(m)?.solve(&rhs);
    finite(qdd.as_slice()).then_some(qdd)
}

/// Generates CasADi's C for every model into `dir`; `None` (with the reason printed) when
/// Python with CasADi is not there.
fn generate_casadi(dir: &Path) -> Option<Value> {
    let models = model_files(&workspace_root().join("models")).ok()?;
    let output = Command::new("python3")
        .arg(workspace_root().join("build-tools/casadi/dynamics_c.py"))
        .arg("--out")
        .arg(dir)
        .args(&models)
        .output();
    match output {
        Ok(out) if out.status.success() => serde_json::from_slice(&out.stdout).ok(),
        Ok(out) => {
            eprintln!(
                "CasADi side skipped: {}",
                String::from_utf8_lossy(&out.stderr).trim()
            );
            None
        }
        Err(e) => {
            eprintln!("CasADi side skipped: python3: {e}");
            None
        }
    }
}

const HEADING: &str = "## Forward dynamics and derivatives";

const HEADER: &str = "| model | (M, C q̇, G) (ns) | (M, C, G), C·q̇ (ns) | ratio | forward_dynamics (ns) | general Cholesky (ns) | ratio | ∂q̈/∂(q, q̇) generated (ns) | by dual numbers (ns) | ratio | generated, against CasADi (ns) | CasADi's generated C (ns) | ratio | agreement |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|";

macro_rules! bench_row {
    ($module:ident, $model:ident, $n:literal) => {
        let dir = workspace_root().join("target/bench-dynamics");
        let casadi = CASADI.lock().expect("casadi").then_some(dir.as_path());
        row::<crane_models::generated::$module::$model, $n>(stringify!($module), casadi);
    };
}

/// Whether CasADi's C was generated for this run.
static CASADI: Mutex<bool> = Mutex::new(false);

fn main() {
    // `cargo test --benches` runs this with `--test`-like arguments; measure only on `cargo bench`
    if !std::env::args().any(|a| a == "--bench") {
        return;
    }
    let dir = workspace_root().join("target/bench-dynamics");
    std::fs::create_dir_all(&dir).expect("target/bench-dynamics");
    *CASADI.lock().expect("casadi") = generate_casadi(&dir).is_some();
    println!("{HEADER}");
    crane_models::for_each_model!(bench_row);
    if std::env::args().any(|a| a == "--write") {
        let section = format!(
            "{HEADING}\n\nProduced by `cargo bench -p crane-tests --bench dynamics -- --write` (one run). \
             Nanoseconds per call, medians of {ROUNDS} alternating rounds over {STATES} varying states \
             with the same τ. The first three pairs compare the generated code with itself built the \
             general way (the full C and nalgebra's Cholesky; dual numbers through forward dynamics). \
             The last compares ∂q̈/∂(q, q̇) with CasADi's generated C for q̈ and its Jacobian \
             (`build-tools/casadi/dynamics_c.py`: its own derivation of the model file, `solve` and \
             `jacobian` on SX with CSE, gcc -O3), after checking at every state that the two agree \
             (agreement: largest difference relative to the largest entry).\n\n{HEADER}\n{}",
            ROWS.lock().expect("rows")
        );
        let path = workspace_root().join("docs/performance.md");
        let previous = std::fs::read_to_string(&path).unwrap_or_default();
        std::fs::write(&path, replace_section(&previous, HEADING, &section))
            .expect("write docs/performance.md");
        println!("wrote docs/performance.md");
    }
}
