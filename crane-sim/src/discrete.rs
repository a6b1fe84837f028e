//! The model as a discrete-time system for multiple shooting: in, a model, parameters, a state
//! x_k = (q, q̇), an input u_k held over the step and a step size h; out, the classic RK4 step
//! x_{k+1} and its Jacobians ∂x_{k+1}/∂x_k and ∂x_{k+1}/∂u_k, exact for the RK4 map.
//!
//! Each stage's Jacobians come from the generated derivatives of the inverse dynamics
//! ([`LagrangianModel::forward_dynamics_derivatives`]), so the step costs four of those and no
//! finite differences.

use crate::integrate::State;
use crane_models::{LagrangianModel, ModelError};
use nalgebra::{DMatrix, DVector};

/// One RK4 step and its Jacobians.
#[derive(Clone, Debug, PartialEq)]
pub struct StepJacobians<const N: usize> {
    /// x_{k+1}.
    pub next: State<N>,
    /// ∂x_{k+1}/∂x_k, 2N × 2N, x = [q; q̇].
    pub by_state: DMatrix<f64>,
    /// ∂x_{k+1}/∂u_k, 2N × m, u the model's inputs.
    pub by_input: DMatrix<f64>,
}

/// ẋ = f(x, u) at one stage with A = ∂f/∂x and Bu = ∂f/∂u.
fn stage<M: LagrangianModel<N>, const N: usize>(
    params: &M::Params<f64>,
    x: &State<N>,
    u: &[f64],
) -> Result<(State<N>, DMatrix<f64>, DMatrix<f64>), ModelError> {
    // τ(q, q̇, u) moves with the stage's state: friction, drag and B(q) are re-evaluated there
    let forces = M::generalized_forces_with_derivatives(params, &x.q, &x.qd, u)?;
    let d = M::forward_dynamics_derivatives(params, &x.q, &x.qd, &forces.forces)?;
    let (a, b) = d.state_space(&forces);
    Ok((State::new(x.qd, d.acceleration), a, b))
}

/// The RK4 step of `M` from `x` under `u` (held) over `h`, with its Jacobians.
pub fn rk4_step_jacobians<M: LagrangianModel<N>, const N: usize>(
    params: &M::Params<f64>,
    x: &State<N>,
    u: &DVector<f64>,
    h: f64,
) -> Result<StepJacobians<N>, ModelError> {
    let u = u.as_slice();
    let identity = DMatrix::<f64>::identity(2 * N, 2 * N);
    // stage i is evaluated at x + c_i h k_{i-1}; its state Jacobian chains through that point
    let (k1, a1, b1) = stage::<M, N>(params, x, u)?;
    let dk1_dx = a1;
    let dk1_du = b1;
    let (k2, a2, b2) = stage::<M, N>(params, &x.add_scaled(0.5 * h, &k1), u)?;
    let dk2_dx = &a2 * (&identity + &dk1_dx * (0.5 * h));
    let dk2_du = &a2 * &dk1_du * (0.5 * h) + b2;
    let (k3, a3, b3) = stage::<M, N>(params, &x.add_scaled(0.5 * h, &k2), u)?;
    let dk3_dx = &a3 * (&identity + &dk2_dx * (0.5 * h));
    let dk3_du = &a3 * &dk2_du * (0.5 * h) + b3;
    let (k4, a4, b4) = stage::<M, N>(params, &x.add_scaled(h, &k3), u)?;
    let dk4_dx = &a4 * (&identity + &dk3_dx * h);
    let dk4_du = &a4 * &dk3_du * h + b4;
    let next = x
        .add_scaled(h / 6.0, &k1)
        .add_scaled(h / 3.0, &k2)
        .add_scaled(h / 3.0, &k3)
        .add_scaled(h / 6.0, &k4);
    let by_state = identity + (dk1_dx + (dk2_dx + dk3_dx) * 2.0 + dk4_dx) * (h / 6.0);
    let by_input = (dk1_du + (dk2_du + dk3_du) * 2.0 + dk4_du) * (h / 6.0);
    Ok(StepJacobians {
        next,
        by_state,
        by_input,
    })
}
