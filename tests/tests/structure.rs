//! Property tests over random states inside each model's domain and random positive
//! parameters, for every generated model (new models are picked up through
//! `for_each_model!`).

use crane_models::LagrangianModel;
use crane_tests::checks::{self, State};
use crane_tests::sampling::{coordinate_at, parameter_at, rate_at};
use nalgebra::SVector;
use proptest::prelude::*;

/// Uniform numbers in [0, 1] for `n` coordinates (q, q̇, q̈, τ) and `k` parameters.
fn unit_samples(n: usize, k: usize) -> impl Strategy<Value = (Vec<f64>, Vec<f64>)> {
    (
        proptest::collection::vec(0.0..=1.0f64, 4 * n),
        proptest::collection::vec(0.0..=1.0f64, k),
    )
}

fn state<M: LagrangianModel<N>, const N: usize>(
    u: &[f64],
    v: &[f64],
) -> (State<N>, SVector<f64, N>) {
    let coords = M::COORDINATES;
    let state = State {
        params: M::PARAMETERS
            .iter()
            .zip(v)
            .map(|(p, &x)| parameter_at(p, x))
            .collect(),
        q: SVector::from_fn(|i, _| coordinate_at(&coords[i], u[i])),
        qd: SVector::from_fn(|i, _| rate_at(u[N + i])),
        qdd: SVector::from_fn(|i, _| rate_at(u[2 * N + i])),
    };
    let tau = SVector::from_fn(|i, _| 10.0 * rate_at(u[3 * N + i]));
    (state, tau)
}

macro_rules! structure_tests {
    ($module:ident, $model:ident, $n:literal) => {
        mod $module {
            use super::*;
            use crane_models::generated::$module::$model as Model;

            proptest! {
                #![proptest_config(ProptestConfig { cases: 64, failure_persistence: None, ..ProptestConfig::default() })]

                #[test]
                fn structure((u, v) in unit_samples($n, Model::PARAMETERS.len())) {
                    let (s, _) = state::<Model, $n>(&u, &v);
                    let checks: [(&str, fn(&State<$n>) -> Result<(), String>); 11] = [
                        ("M symmetric positive definite", checks::mass_matrix_spd::<Model, $n>),
                        ("Ṁ − 2C skew-symmetric", checks::skew_symmetry::<Model, $n>),
                        ("Ṁ = dM/dt", checks::mass_matrix_dot_is_derivative::<Model, $n>),
                        ("G = ∂V/∂q", checks::gravity_is_gradient::<Model, $n>),
                        ("T = ½ q̇ᵀMq̇", checks::kinetic_energy_is_quadratic_form::<Model, $n>),
                        ("Euler–Lagrange residual", checks::euler_lagrange_residual::<Model, $n>),
                        ("∂G/∂q", checks::gravity_jacobian_is_derivative::<Model, $n>),
                        ("one-pass (M, C, G)", checks::one_pass_equals_separate::<Model, $n>),
                        ("∂ID/∂(q, q̇)", checks::inverse_dynamics_derivatives_are_derivatives::<Model, $n>),
                        ("Cholesky pattern", checks::cholesky_pattern_covers_the_factor::<Model, $n>),
                        ("one-pass ∂q̈", checks::fused_forward_dynamics_derivatives::<Model, $n>),
                    ];
                    for (name, check) in checks {
                        let result = check(&s);
                        prop_assert!(result.is_ok(), "{}: {}\nstate: {:?}", name, result.unwrap_err(), s);
                    }
                }
            }

            proptest! {
                #![proptest_config(ProptestConfig { cases: 8, failure_persistence: None, ..ProptestConfig::default() })]

                #[test]
                fn energy_balance((u, v) in unit_samples($n, Model::PARAMETERS.len())) {
                    let (s, tau) = state::<Model, $n>(&u, &v);
                    let unforced = checks::energy_balance::<Model, $n>(&s, &SVector::zeros());
                    prop_assert!(unforced.is_ok(), "τ = 0: {}", unforced.unwrap_err());
                    let forced = checks::energy_balance::<Model, $n>(&s, &tau);
                    prop_assert!(forced.is_ok(), "τ = {}: {}", tau, forced.unwrap_err());
                }
            }

            proptest! {
                #![proptest_config(ProptestConfig { cases: 16, failure_persistence: None, ..ProptestConfig::default() })]

                #[test]
                fn linearization((u, v) in unit_samples($n, Model::PARAMETERS.len())) {
                    let (s, tau) = state::<Model, $n>(&u, &v);
                    let inputs = Model::INPUTS.len();
                    let input = nalgebra::DVector::from_iterator(inputs, tau.iter().copied().take(inputs));
                    let result = checks::linearization_is_derivative::<Model, $n>(&s, &input);
                    prop_assert!(result.is_ok(), "{}", result.unwrap_err());
                }
            }

            proptest! {
                #![proptest_config(ProptestConfig { cases: 32, failure_persistence: None, ..ProptestConfig::default() })]

                #[test]
                fn power_balance((u, v) in unit_samples($n, Model::PARAMETERS.len()), inputs in proptest::collection::vec(-10.0..=10.0f64, Model::INPUTS.len())) {
                    let (s, _) = state::<Model, $n>(&u, &v);
                    let result = checks::power_balance::<Model, $n>(&s, &inputs);
                    prop_assert!(result.is_ok(), "u = {:?}: {}\nstate: {:?}", inputs, result.unwrap_err(), s);
                }
            }

            #[test]
            fn forward_dynamics_solves_the_equations() {
                let p = Model::default_params();
                let coords = Model::COORDINATES;
                let q = SVector::<f64, $n>::from_fn(|i, _| coordinate_at(&coords[i], 0.3 + 0.05 * i as f64));
                let qd = SVector::<f64, $n>::from_fn(|i, _| 0.2 - 0.1 * i as f64);
                let tau = SVector::<f64, $n>::from_fn(|i, _| i as f64 - 1.0);
                let qdd = Model::forward_dynamics(&p, &q, &qd, &tau).unwrap();
                let residual = Model::mass_matrix(&p, &q) * qdd + Model::coriolis_matrix(&p, &q, &qd) * qd
                    + Model::gravity_vector(&p, &q) - tau;
                assert!(residual.norm() <= 1e-9 * (1.0 + tau.norm() + Model::gravity_vector(&p, &q).norm()), "{residual}");
            }
        }
    };
}

crane_models::for_each_model!(structure_tests);
