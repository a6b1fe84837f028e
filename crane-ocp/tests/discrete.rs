//! The RK4 step Jacobians of every model against central finite differences of the step,
//! the step itself computed by the integrator, not by the code under test.

use crane_models::LagrangianModel;
use crane_ocp::discrete::rk4_step_jacobians;
use crane_sim::integrate::{State, rk4_step};
use crane_tests::sampling::{Uniform, coordinate_at};
use nalgebra::{DMatrix, DVector, SVector};

fn check<M: LagrangianModel<N>, const N: usize>() {
    let params = M::default_params();
    let m = M::INPUTS.len();
    let mut rng = Uniform(0x2545_f491_4f6c_dd1d);
    let mut next = move || rng.draw();
    let h = 0.01;
    for _ in 0..5 {
        let x = State::new(
            SVector::from_fn(|i, _| coordinate_at(&M::COORDINATES[i], next())),
            SVector::from_fn(|_, _| next() - 0.5),
        );
        let u = DVector::from_fn(m, |_, _| 20.0 * (next() - 0.5));
        let step = |x: &State<N>, u: &DVector<f64>| -> DVector<f64> {
            let mut f = |_: f64, y: &State<N>| {
                M::forward_dynamics_from_inputs(&params, &y.q, &y.qd, u.as_slice())
                    .map(|qdd| State::new(y.qd, qdd))
            };
            let y = rk4_step(&mut f, 0.0, x, h).expect("a step inside the domain");
            DVector::from_iterator(2 * N, y.q.iter().chain(y.qd.iter()).copied())
        };
        let ours = rk4_step_jacobians::<M, N>(&params, &x, &u, h).expect("inside the domain");
        let reference = step(&x, &u);
        let next_state: Vec<f64> = ours
            .next
            .q
            .iter()
            .chain(ours.next.qd.iter())
            .copied()
            .collect();
        for (a, b) in next_state.iter().zip(reference.iter()) {
            assert!(
                (a - b).abs() <= 1e-12 * (1.0 + b.abs()),
                "{}: step {a} vs {b}",
                M::ID
            );
        }
        let mut by_state = DMatrix::zeros(2 * N, 2 * N);
        for j in 0..2 * N {
            let e = 1e-6;
            let shifted = |s: f64| {
                let mut y = x;
                if j < N {
                    y.q[j] += s
                } else {
                    y.qd[j - N] += s
                }
                step(&y, &u)
            };
            by_state.set_column(j, &((shifted(e) - shifted(-e)) / (2.0 * e)));
        }
        let mut by_input = DMatrix::zeros(2 * N, m);
        for j in 0..m {
            let e = 1e-4;
            let shifted = |s: f64| {
                let mut v = u.clone();
                v[j] += s;
                step(&x, &v)
            };
            by_input.set_column(j, &((shifted(e) - shifted(-e)) / (2.0 * e)));
        }
        // central differences err by O(e²) times the third derivative, and by rounding
        // 1e-16 |x| / e: both below 1e-6 of the entries' scale here
        for (what, a, b) in [
            ("∂x⁺/∂x", &ours.by_state, &by_state),
            ("∂x⁺/∂u", &ours.by_input, &by_input),
        ] {
            let scale = b.amax().max(1e-3);
            let error = (a - b).amax();
            assert!(
                error <= 1e-6 * scale,
                "{}: {what} differs by {error} (scale {scale})",
                M::ID
            );
        }
    }
}

macro_rules! check_model {
    ($module:ident, $model:ident, $n:literal) => {
        check::<crane_models::generated::$module::$model, $n>();
    };
}

#[test]
fn rk4_step_jacobians_of_every_model_agree_with_finite_differences_of_the_step() {
    crane_models::for_each_model!(check_model);
}
