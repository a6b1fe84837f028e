//! Forward dynamics and its derivatives, per model, as ratios measured in one run:
//! `cargo bench -p crane-tests --bench dynamics`.
//!
//! - what forward dynamics needs of the model, (M, C q̇, G), from the generated one-pass
//!   `mass_coriolis_force_gravity` against the full (M, C, G) and a C·q̇ product;
//!   - `forward_dynamics` (that, its finiteness checks and the Cholesky solve that skips M's
//!     structural zeros) against the same checks around (M, C, G), C·q̇ and nalgebra's
//!     general Cholesky, which is how forward dynamics was computed before;
//! - ∂q̈/∂(q, q̇) from the generated derivatives of the inverse dynamics
//!   (`forward_dynamics_derivatives`) against forward-mode dual numbers through
//!   `forward_dynamics` (2N evaluations, the generic way to get the same Jacobians).
//!
//! Each pair is timed in alternating rounds over the same varying states, medians per call.

use crane_models::LagrangianModel;
use crane_tests::sampling::{coordinate_at, parameter_at, rate_at};
use nalgebra::SVector;
use num_dual::Dual64;
use std::hint::black_box;
use std::time::{Duration, Instant};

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
fn alternate(mut ours: impl FnMut(), mut theirs: impl FnMut()) -> (f64, f64) {
    let (mut a, mut b): (Vec<Duration>, Vec<Duration>) = (Vec::new(), Vec::new());
    for _ in 0..ROUNDS {
        let start = Instant::now();
        ours();
        a.push(start.elapsed());
        let start = Instant::now();
        theirs();
        b.push(start.elapsed());
    }
    a.sort();
    b.sort();
    let per_call = |d: Duration| d.as_nanos() as f64 / STATES as f64;
    (per_call(a[ROUNDS / 2]), per_call(b[ROUNDS / 2]))
}

fn row<M: LagrangianModel<N>, const N: usize>(id: &str) {
    let p = M::params_from_values(
        &M::PARAMETERS
            .iter()
            .map(|info| parameter_at(info, 0.5))
            .collect::<Vec<_>>(),
    )
    .expect("one value per parameter");
    let pd = M::params_from_values(
        &M::params_values(&p)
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
            let (m, c, g) = M::mass_coriolis_gravity(&p, &s.q[k], &s.qd[k]);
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
    println!(
        "| {id} | {force:.1} | {full:.1} | {:.2} | {fd:.1} | {fd_general:.1} | {:.2} | {d:.1} | {d_dual:.1} | {:.2} |",
        force / full,
        fd / fd_general,
        d / d_dual
    );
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
    let (m, c, g) = M::mass_coriolis_gravity(p, q, qd);
    let coriolis = c * qd;
    if !finite(m.as_slice()) || !finite(coriolis.as_slice()) || !finite(g.as_slice()) {
        return None;
    }
    let rhs = tau - coriolis - g;
    let qdd = nalgebra::Cholesky::new(m)?.solve(&rhs);
    finite(qdd.as_slice()).then_some(qdd)
}

macro_rules! bench_row {
    ($module:ident, $model:ident, $n:literal) => {
        row::<crane_models::generated::$module::$model, $n>(stringify!($module));
    };
}

fn main() {
    // `cargo test --benches` runs this with `--test`-like arguments; measure only on `cargo bench`
    if !std::env::args().any(|a| a == "--bench") {
        return;
    }
    println!(
        "| model | (M, C q̇, G) (ns) | (M, C, G), C·q̇ (ns) | ratio | forward_dynamics (ns) | general Cholesky (ns) | ratio | ∂q̈/∂(q, q̇) generated (ns) | by dual numbers (ns) | ratio |"
    );
    println!("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    crane_models::for_each_model!(bench_row);
}
