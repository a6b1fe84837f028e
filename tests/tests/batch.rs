//! The generated code at other scalars, for every model (through `for_each_model!`):
//! four states per call over SIMD lanes against one state per call, lane by lane, with
//! failing lanes among good ones; and `f32` against `f64`.

use crane_models::LagrangianModel;
use crane_models::batch::{Batch, Terms};
use crane_models::runtime::MassCoriolisGravity;
use crane_models::runtime::ModelError;
use crane_tests::checks::{Scale, close};
use crane_tests::sampling::{Uniform, coordinate_at, parameter_at, rate_at};
use nalgebra::SVector;

/// Random parameters and `count` random states (q, q̇, τ) inside the model's domain.
#[allow(clippy::type_complexity)]
fn sample<M: LagrangianModel<N>, const N: usize>(
    seed: u64,
    count: usize,
) -> (
    Vec<f64>,
    Vec<SVector<f64, N>>,
    Vec<SVector<f64, N>>,
    Vec<SVector<f64, N>>,
) {
    let mut r = Uniform(seed);
    let params = M::PARAMETERS
        .iter()
        .map(|p| parameter_at(p, r.draw()))
        .collect();
    let mut q = Vec::new();
    let mut qd = Vec::new();
    let mut tau = Vec::new();
    for _ in 0..count {
        q.push(SVector::from_fn(|i, _| {
            coordinate_at(&M::COORDINATES[i], r.draw())
        }));
        qd.push(SVector::from_fn(|_, _| rate_at(r.draw())));
        tau.push(SVector::from_fn(|_, _| 10.0 * rate_at(r.draw())));
    }
    (params, q, qd, tau)
}

/// Lane results are those of single calls: SIMD sin and cos differ from the scalar ones
/// by a few ulps, which the arithmetic after them may amplify a little.
const LANE_TOLERANCE: f64 = 1e-12;

fn batch_equals_single_calls<M: LagrangianModel<N>, const N: usize>() {
    // 11 states: two full chunks and a short one
    let (values, q, qd, tau) = sample::<M, N>(0x5eed_0001 + N as u64, 11);
    let params = M::params_from_slice(&values).unwrap();
    let batch = Batch::<M, N>::new(&params);

    let mut terms = vec![Terms::default(); q.len()];
    batch.mass_coriolis_gravity(&q, &qd, &mut terms).unwrap();
    for (i, t) in terms.iter().enumerate() {
        let MassCoriolisGravity {
            mass_matrix: m,
            coriolis_matrix: c,
            gravity_vector: g,
        } = M::mass_coriolis_gravity(&params, &q[i], &qd[i]);
        let what = |name: &str| format!("{} state {i}: {name}", M::ID);
        close(
            &what("M"),
            &t.mass_matrix,
            &m,
            LANE_TOLERANCE,
            Scale::Largest,
        )
        .unwrap();
        close(
            &what("C"),
            &t.coriolis_matrix,
            &c,
            LANE_TOLERANCE,
            Scale::Largest,
        )
        .unwrap();
        close(
            &what("G"),
            &t.gravity_vector,
            &g,
            LANE_TOLERANCE,
            Scale::Largest,
        )
        .unwrap();
    }

    let mut qdd = vec![Ok(SVector::zeros()); q.len()];
    batch.forward_dynamics(&q, &qd, &tau, &mut qdd).unwrap();
    for (i, result) in qdd.iter().enumerate() {
        let single = M::forward_dynamics(&params, &q[i], &qd[i], &tau[i]).unwrap();
        let ours = result.as_ref().unwrap();
        close(
            &format!("{} state {i}: q̈", M::ID),
            ours,
            &single,
            LANE_TOLERANCE,
            Scale::Largest,
        )
        .unwrap();
    }
}

/// Derivatives over lanes against single calls. The lanes take ∂ID from its own generated
/// function and the single call from the one pass, so they agree to rounding, amplified by
/// M's conditioning in the solves.
fn batch_derivatives_equal_single_calls<M: LagrangianModel<N>, const N: usize>() {
    let (values, mut q, qd, tau) = sample::<M, N>(0x5eed_0005 + N as u64, 7);
    let params = M::params_from_slice(&values).unwrap();
    q[5] = SVector::repeat(f64::NAN);
    let mut out = vec![Err(ModelError::MassMatrixNotPositiveDefinite); q.len()];
    Batch::<M, N>::new(&params)
        .forward_dynamics_derivatives(&q, &qd, &tau, &mut out)
        .unwrap();
    for (i, result) in out.iter().enumerate() {
        let single = M::forward_dynamics_derivatives(&params, &q[i], &qd[i], &tau[i]);
        let (ours, reference) = match (result, &single) {
            (Ok(ours), Ok(reference)) => (ours, reference),
            _ => {
                assert_eq!(
                    result.as_ref().err(),
                    single.as_ref().err(),
                    "{} state {i}",
                    M::ID
                );
                assert!(
                    i == 5,
                    "{} state {i} failed: {:?}",
                    M::ID,
                    result.as_ref().err()
                );
                continue;
            }
        };
        let what = |name: &str| format!("{} state {i}: {name}", M::ID);
        close(
            &what("q̈"),
            &ours.acceleration,
            &reference.acceleration,
            1e-11,
            Scale::Largest,
        )
        .unwrap();
        close(
            &what("∂q̈/∂q"),
            &ours.by_coordinates,
            &reference.by_coordinates,
            1e-9,
            Scale::Largest,
        )
        .unwrap();
        close(
            &what("∂q̈/∂q̇"),
            &ours.by_velocities,
            &reference.by_velocities,
            1e-9,
            Scale::Largest,
        )
        .unwrap();
        close(
            &what("∂q̈/∂τ"),
            &ours.by_forces(),
            &reference.by_forces(),
            1e-11,
            Scale::Largest,
        )
        .unwrap();
    }
    assert!(out[5].is_err(), "{} state 5 should fail", M::ID);
}

/// Bad lanes among good ones: each gets the error a single call gives, by name, and the
/// good lanes of the same chunk are untouched.
fn failing_lanes_fail_alone<M: LagrangianModel<N>, const N: usize>() {
    let (values, mut q, mut qd, mut tau) = sample::<M, N>(0x5eed_0002 + N as u64, 8);
    let params = M::params_from_slice(&values).unwrap();
    q[1] = SVector::repeat(f64::NAN);
    qd[2] = SVector::repeat(1e200);
    tau[5][N - 1] = f64::INFINITY;
    let mut qdd = vec![Ok(SVector::zeros()); q.len()];
    Batch::<M, N>::new(&params)
        .forward_dynamics(&q, &qd, &tau, &mut qdd)
        .unwrap();
    for (i, result) in qdd.iter().enumerate() {
        let single = M::forward_dynamics(&params, &q[i], &qd[i], &tau[i]);
        match (result, &single) {
            (Ok(ours), Ok(reference)) => close(
                &format!("{} state {i}: q̈", M::ID),
                ours,
                reference,
                LANE_TOLERANCE,
                Scale::Largest,
            )
            .unwrap(),
            _ => assert_eq!(result, &single, "{} state {i}", M::ID),
        }
    }
    for i in [1, 5] {
        assert!(
            qdd[i].is_err(),
            "{} state {i} should fail: {:?}",
            M::ID,
            qdd[i]
        );
    }
    for i in [0, 3, 4, 6, 7] {
        assert!(qdd[i].is_ok(), "{} state {i}: {:?}", M::ID, qdd[i]);
    }
}

fn slices_of_different_lengths_are_refused<M: LagrangianModel<N>, const N: usize>() {
    let (values, q, qd, tau) = sample::<M, N>(0x5eed_0003, 5);
    let params = M::params_from_slice(&values).unwrap();
    let batch = Batch::<M, N>::new(&params);
    let mut out = vec![Ok(SVector::zeros()); 5];
    assert_eq!(
        batch.forward_dynamics(&q, &qd[..4], &tau, &mut out),
        Err(ModelError::WrongLength {
            what: "qd",
            expected: 5,
            found: 4
        })
    );
    let mut terms = vec![Terms::default(); 3];
    assert_eq!(
        batch.mass_coriolis_gravity(&q, &qd, &mut terms),
        Err(ModelError::WrongLength {
            what: "out",
            expected: 5,
            found: 3
        })
    );
}

/// `f32` has 24 bits: the results agree with `f64` to a few thousandths of their size,
/// the headroom a condition number of M in the hundreds needs for q̈.
fn single_precision_follows_double<M: LagrangianModel<N>, const N: usize>() {
    let (values, q, qd, tau) = sample::<M, N>(0x5eed_0004 + N as u64, 6);
    let params = M::params_from_slice(&values).unwrap();
    let narrow = |v: &[f64]| v.iter().map(|&x| x as f32).collect::<Vec<f32>>();
    let params32 = M::params_from_slice(&narrow(&values)).unwrap();
    for i in 0..q.len() {
        let (q32, qd32, tau32) = (
            q[i].cast::<f32>(),
            qd[i].cast::<f32>(),
            tau[i].cast::<f32>(),
        );
        let MassCoriolisGravity {
            mass_matrix: m,
            coriolis_matrix: c,
            gravity_vector: g,
        } = M::mass_coriolis_gravity(&params, &q[i], &qd[i]);
        let MassCoriolisGravity {
            mass_matrix: m32,
            coriolis_matrix: c32,
            gravity_vector: g32,
        } = M::mass_coriolis_gravity(&params32, &q32, &qd32);
        let what = |name: &str| format!("{} state {i}: {name} in f32", M::ID);
        close(&what("M"), &m32.cast::<f64>(), &m, 1e-5, Scale::Largest).unwrap();
        close(&what("C"), &c32.cast::<f64>(), &c, 1e-5, Scale::Largest).unwrap();
        close(&what("G"), &g32.cast::<f64>(), &g, 1e-5, Scale::Largest).unwrap();
        let qdd = M::forward_dynamics(&params, &q[i], &qd[i], &tau[i]).unwrap();
        let qdd32 = M::forward_dynamics(&params32, &q32, &qd32, &tau32).unwrap();
        close(&what("q̈"), &qdd32.cast::<f64>(), &qdd, 2e-3, Scale::Largest).unwrap();
    }
}

macro_rules! scalar_tests {
    ($module:ident, $model:ident, $n:literal) => {
        mod $module {
            use crane_models::generated::$module::$model as Model;

            #[test]
            fn batch_equals_single_calls() {
                super::batch_equals_single_calls::<Model, $n>();
            }

            #[test]
            fn batch_derivatives_equal_single_calls() {
                super::batch_derivatives_equal_single_calls::<Model, $n>();
            }

            #[test]
            fn failing_lanes_fail_alone() {
                super::failing_lanes_fail_alone::<Model, $n>();
            }

            #[test]
            fn slices_of_different_lengths_are_refused() {
                super::slices_of_different_lengths_are_refused::<Model, $n>();
            }

            #[test]
            fn single_precision_follows_double() {
                super::single_precision_follows_double::<Model, $n>();
            }
        }
    };
}

crane_models::for_each_model!(scalar_tests);
