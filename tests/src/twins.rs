//! The generated Rust functions of a model called by name, for tests that hold another
//! evaluation of the same programs (the C export, the run-time tape) to them: a random state
//! and what each function of the table returns there, row-major (the view's points one
//! after another).

use crate::sampling::{Uniform, coordinate_at, parameter_at, rate_at};
use crane_models::runtime::{LagrangianModel, ModelError};
use nalgebra::{DMatrix, SMatrix, SVector};

/// One state and the parameter values it is evaluated with.
pub struct State {
    pub values: Vec<f64>,
    pub q: Vec<f64>,
    pub qd: Vec<f64>,
    pub qdd: Vec<f64>,
    pub u: Vec<f64>,
    pub tau: Vec<f64>,
}

impl State {
    /// A random state of model `M` inside its domain, with parameters scaled from their
    /// defaults: velocities, accelerations and inputs of order one, forces of order ten.
    pub fn random<M: LagrangianModel<N>, const N: usize>(rng: &mut Uniform) -> State {
        let m = M::INPUTS.len();
        State {
            values: M::PARAMETERS
                .iter()
                .map(|p| parameter_at(p, rng.draw()))
                .collect(),
            q: M::COORDINATES
                .iter()
                .map(|c| coordinate_at(c, rng.draw()))
                .collect(),
            qd: (0..N).map(|_| rate_at(rng.draw())).collect(),
            qdd: (0..N).map(|_| rate_at(rng.draw())).collect(),
            u: (0..m).map(|_| rate_at(rng.draw())).collect(),
            tau: (0..N).map(|_| 10.0 * rate_at(rng.draw())).collect(),
        }
    }
}

/// The outputs of a function as the C writes them: row-major, in the order of its
/// arguments; `Err` where the function refuses the state.
pub type Outputs = Result<Vec<Vec<f64>>, ModelError>;

pub fn rows<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> Vec<f64> {
    m.transpose().iter().copied().collect()
}

pub fn dynamic_rows(m: &DMatrix<f64>) -> Vec<f64> {
    m.transpose().iter().copied().collect()
}

/// The generated Rust function `name` of model `M` at `state`, its outputs row-major in
/// the order it returns them (and `forward_dynamics`, beside the table's functions).
pub fn generated<M: LagrangianModel<N>, const N: usize>(name: &str, state: &State) -> Outputs {
    let p = M::params_from_slice(&state.values).expect("parameter count");
    let v = |x: &[f64]| SVector::<f64, N>::from_column_slice(x);
    let (q, qd, qdd, tau) = (v(&state.q), v(&state.qd), v(&state.qdd), v(&state.tau));
    let u = &state.u;
    Ok(match name {
        "mass_matrix" => vec![rows(&M::mass_matrix(&p, &q))],
        "coriolis_matrix" => vec![rows(&M::coriolis_matrix(&p, &q, &qd))],
        "gravity_vector" => vec![M::gravity_vector(&p, &q).as_slice().to_vec()],
        "mass_matrix_dot" => vec![rows(&M::mass_matrix_dot(&p, &q, &qd))],
        "mass_coriolis_gravity" => {
            let r = M::mass_coriolis_gravity(&p, &q, &qd);
            vec![
                rows(&r.mass_matrix),
                rows(&r.coriolis_matrix),
                r.gravity_vector.as_slice().to_vec(),
            ]
        }
        "mass_coriolis_force_gravity" => {
            let r = M::mass_coriolis_force_gravity(&p, &q, &qd);
            vec![
                rows(&r.mass_matrix),
                r.coriolis_force.as_slice().to_vec(),
                r.gravity_vector.as_slice().to_vec(),
            ]
        }
        "gravity_jacobian" => vec![rows(&M::gravity_jacobian(&p, &q))],
        "kinetic_energy" => vec![vec![M::kinetic_energy(&p, &q, &qd)]],
        "potential_energy" => vec![vec![M::potential_energy(&p, &q)]],
        "inverse_dynamics" => vec![M::inverse_dynamics(&p, &q, &qd, &qdd).as_slice().to_vec()],
        "inverse_dynamics_derivatives" => {
            let r = M::inverse_dynamics_derivatives(&p, &q, &qd, &qdd);
            vec![rows(&r.by_coordinates), rows(&r.by_velocities)]
        }
        "input_matrix" => vec![dynamic_rows(&M::input_matrix(&p, &q))],
        "generalized_forces" => {
            vec![M::generalized_forces(&p, &q, &qd, u)?.as_slice().to_vec()]
        }
        "generalized_forces_derivatives" => {
            let r = M::generalized_forces_derivatives(&p, &q, &qd, u)?;
            vec![rows(&r.by_coordinates), rows(&r.by_velocities)]
        }
        "dissipation" => vec![vec![M::dissipation(&p, &q, &qd)]],
        "damping_matrix" => vec![rows(&M::damping_matrix(&p, &q))],
        // one point after another, as the C's points[k][3] and the tape's outputs
        "visual_positions" => vec![M::visual_positions(&p, &q).as_slice().to_vec()],
        "forward_dynamics_derivatives" => {
            let r = M::forward_dynamics_derivatives(&p, &q, &qd, &tau)?;
            vec![
                r.acceleration.as_slice().to_vec(),
                rows(&r.by_coordinates),
                rows(&r.by_velocities),
                rows(&r.by_forces()),
            ]
        }
        "forward_dynamics" => vec![M::forward_dynamics(&p, &q, &qd, &tau)?.as_slice().to_vec()],
        other => panic!("this test does not know the function `{other}` yet: add it here"),
    })
}
