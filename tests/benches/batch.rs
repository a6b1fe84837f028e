//! Several states per call over SIMD lanes, and `f32`, per model, as ratios measured in
//! one run: `cargo bench -p crane-tests --bench batch`.
//!
//! - (M, C, G) for four states in one call over [`Lanes`], on states already in lanes,
//!   against four scalar calls;
//! - the same through [`Batch::mass_coriolis_gravity`], which also packs the states into
//!   lanes and the results out of them;
//! - [`Batch::forward_dynamics`] (packing, a Cholesky factor per lane, the per-lane checks)
//!   against four scalar `forward_dynamics` calls;
//! - [`Batch::forward_dynamics_derivatives`] against four scalar
//!   `forward_dynamics_derivatives` calls;
//! - scalar `forward_dynamics` in `f32` against `f64`.
//!
//! Each pair is timed in alternating rounds over the same varying states, medians per state.
//! `-- --write` puts the table into the "Batches and precision" section of
//! `docs/performance.md` for the instruction set it was compiled for: the default target
//! (SSE2) or, with `RUSTFLAGS="-C target-cpu=native"` on a machine that has it, AVX2.

use crane_models::LagrangianModel;
use crane_models::batch::{Batch, LANES, Lanes, Terms};
use crane_tests::bench::{alternate, replace_section};
use crane_tests::sampling::{Uniform, coordinate_at, parameter_at, rate_at};
use nalgebra::SVector;
use std::hint::black_box;
use std::path::Path;
use std::sync::Mutex;

const STATES: usize = 128;
const ROUNDS: usize = 201;

/// The table's rows, in model order.
static ROWS: Mutex<String> = Mutex::new(String::new());

/// `states` in chunks of [`LANES`], one state per lane.
fn in_lanes<const N: usize>(states: &[SVector<f64, N>]) -> Vec<SVector<Lanes, N>> {
    states
        .chunks(LANES)
        .map(|chunk| {
            SVector::from_fn(|i, _| Lanes::from(std::array::from_fn(|lane| chunk[lane][i])))
        })
        .collect()
}

fn row<M: LagrangianModel<N>, const N: usize>(id: &str) {
    let values: Vec<f64> = M::PARAMETERS
        .iter()
        .map(|info| parameter_at(info, 0.5))
        .collect();
    let p = M::params_from_slice(&values).expect("one value per parameter");
    let narrow: Vec<f32> = values.iter().map(|&v| v as f32).collect();
    let p32 = M::params_from_slice(&narrow).expect("one value per parameter");
    let batch = Batch::<M, N>::new(&p);
    let mut r = Uniform(0x9e3779b97f4a7c15);
    let mut draw = |f: &dyn Fn(usize, f64) -> f64| -> Vec<SVector<f64, N>> {
        (0..STATES)
            .map(|_| SVector::from_fn(|i, _| f(i, r.draw())))
            .collect()
    };
    let q = draw(&|i, u| coordinate_at(&M::COORDINATES[i], u));
    let qd = draw(&|_, u| rate_at(u));
    let tau = draw(&|_, u| 10.0 * rate_at(u));
    let (q32, qd32, tau32): (Vec<_>, Vec<_>, Vec<_>) = (
        q.iter().map(|x| x.cast::<f32>()).collect(),
        qd.iter().map(|x| x.cast::<f32>()).collect(),
        tau.iter().map(|x| x.cast::<f32>()).collect(),
    );
    let (q_lanes, qd_lanes) = (in_lanes(&q), in_lanes(&qd));

    let scalar_terms = || {
        for k in 0..STATES {
            black_box(M::mass_coriolis_gravity(&p, &q[k], &qd[k]));
        }
    };
    let lane_terms = || {
        for k in 0..STATES / LANES {
            black_box(M::mass_coriolis_gravity(
                batch.lane_params(),
                &q_lanes[k],
                &qd_lanes[k],
            ));
        }
    };
    let (lanes, scalar) = alternate(ROUNDS, STATES, lane_terms, scalar_terms);

    let mut terms = vec![Terms::<N>::default(); STATES];
    let packed_terms = || {
        batch
            .mass_coriolis_gravity(&q, &qd, black_box(&mut terms))
            .expect("equal lengths");
    };
    let (packed, scalar_again) = alternate(ROUNDS, STATES, packed_terms, scalar_terms);

    let mut qdd = vec![Ok(SVector::zeros()); STATES];
    let batch_forward = || {
        batch
            .forward_dynamics(&q, &qd, &tau, black_box(&mut qdd))
            .expect("equal lengths");
    };
    let scalar_forward = || {
        for k in 0..STATES {
            black_box(M::forward_dynamics(&p, &q[k], &qd[k], &tau[k]).ok());
        }
    };
    let (forward_lanes, forward_scalar) = alternate(ROUNDS, STATES, batch_forward, scalar_forward);

    let mut derivatives =
        vec![Err(crane_models::ModelError::MassMatrixNotPositiveDefinite); STATES];
    let batch_derivatives = || {
        batch
            .forward_dynamics_derivatives(&q, &qd, &tau, black_box(&mut derivatives))
            .expect("equal lengths");
    };
    let scalar_derivatives = || {
        for k in 0..STATES {
            black_box(M::forward_dynamics_derivatives(&p, &q[k], &qd[k], &tau[k]).ok());
        }
    };
    let (derivatives_lanes, derivatives_scalar) =
        alternate(ROUNDS, STATES, batch_derivatives, scalar_derivatives);

    let single = || {
        for k in 0..STATES {
            black_box(M::forward_dynamics(&p32, &q32[k], &qd32[k], &tau32[k]).ok());
        }
    };
    let (forward32, forward64) = alternate(ROUNDS, STATES, single, scalar_forward);

    let line = format!(
        "| {id} | {:.1} | {:.1} | {:.2} | {:.1} | {:.2} | {:.1} | {:.1} | {:.2} | {:.1} | {:.1} | {:.2} | {forward32:.1} | {forward64:.1} | {:.2} |",
        4.0 * lanes,
        4.0 * scalar,
        lanes / scalar,
        4.0 * packed,
        packed / scalar_again,
        4.0 * forward_lanes,
        4.0 * forward_scalar,
        forward_lanes / forward_scalar,
        4.0 * derivatives_lanes,
        4.0 * derivatives_scalar,
        derivatives_lanes / derivatives_scalar,
        forward32 / forward64,
    );
    println!("{line}");
    let mut rows = ROWS.lock().expect("rows");
    rows.push_str(&line);
    rows.push('\n');
}

const HEADER: &str = "| model | (M, C, G), 4 states in lanes (ns) | 4 scalar calls (ns) | ratio | through `Batch`, packing included (ns) | ratio | `Batch::forward_dynamics`, 4 states (ns) | 4 scalar calls (ns) | ratio | `Batch::forward_dynamics_derivatives`, 4 states (ns) | 4 scalar calls (ns) | ratio | forward_dynamics f32 (ns) | f64 (ns) | ratio |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|";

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
    let features: Vec<&str> = ["sse2", "avx", "avx2", "fma"]
        .into_iter()
        .filter(|f| match *f {
            "sse2" => cfg!(target_feature = "sse2"),
            "avx" => cfg!(target_feature = "avx"),
            "avx2" => cfg!(target_feature = "avx2"),
            _ => cfg!(target_feature = "fma"),
        })
        .collect();
    let flags = std::env::var("RUSTFLAGS").unwrap_or_default();
    // one section per instruction set, so a run with `-C target-cpu=native` keeps the default's
    let heading = if cfg!(target_feature = "avx2") {
        "## Batches and precision, with AVX2"
    } else {
        "## Batches and precision, default target"
    };
    println!("compiled with target features {features:?}, RUSTFLAGS {flags:?}");
    println!("{HEADER}");
    crane_models::for_each_model!(bench_row);
    if std::env::args().any(|a| a == "--write") {
        let section = format!(
            "{heading}\n\nProduced by `cargo bench -p crane-tests --bench batch -- --write` (one run), \
             compiled with the target features {features:?} and RUSTFLAGS {flags:?}. Nanoseconds \
             per four states, medians of {ROUNDS} alternating rounds over {STATES} varying states. \
             Lanes are `simba`'s `WideF64x4` (`wide`'s `f64x4`): with AVX one register, without it \
             two SSE2 halves. Each ratio compares the two columns before it; the last compares \
             scalar `f32` with `f64`.\n\n{HEADER}\n{}",
            ROWS.lock().expect("rows")
        );
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/performance.md");
        let previous = std::fs::read_to_string(&path).unwrap_or_default();
        std::fs::write(&path, replace_section(&previous, heading, &section))
            .expect("write docs/performance.md");
        println!("wrote docs/performance.md");
    }
}
