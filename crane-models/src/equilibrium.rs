//! Equilibria of a model at rest: in, a model, its parameters and a configuration q; out,
//! the inputs u that hold q still, or a nearby (q, u) where the model rests when q cannot
//! be held as given (a payload deflected by a steady wind).
//!
//! At rest (q̇ = 0) the equations of motion reduce to B(q) u + τ(q, 0, 0) − G(q) = 0, with
//! τ(q, 0, 0) the applied forces without inputs. B need not be square, so the inputs are
//! the least-squares solution; the coordinates they cannot balance are named.

use crate::runtime::{Interval, Model, ModelError};
use nalgebra::{DMatrix, DVector};
use std::fmt;

/// Where a coordinate rests by default: 0 when the domain allows it, else inside the domain.
pub fn rest_position(domain: &Interval) -> f64 {
    if domain.contains(0.0) {
        return 0.0;
    }
    match (domain.lower, domain.upper) {
        (Some(lo), Some(hi)) => 0.5 * (lo + hi),
        (Some(lo), None) => lo + 1.0,
        (None, Some(hi)) => hi - 1.0,
        (None, None) => 0.0,
    }
}

/// Every coordinate of `model` at its [`rest_position`].
pub fn rest_configuration(model: &dyn Model) -> Vec<f64> {
    model
        .coordinates()
        .iter()
        .map(|c| rest_position(&c.domain))
        .collect()
}

/// The inputs that best hold (q, q̇): B u = G + C q̇ − τ(q, q̇, 0) by least squares.
#[derive(Clone, Debug, PartialEq)]
pub struct HoldingInputs {
    /// The inputs, one per input of the model.
    pub inputs: Vec<f64>,
    /// B u − (G + C q̇ − τ(q, q̇, 0)): the generalized force left on each coordinate.
    pub residual: Vec<f64>,
    /// The coordinates whose residual exceeds the tolerance, by index.
    pub unheld: Vec<usize>,
}

/// Why no equilibrium could be had.
#[derive(Clone, Debug, PartialEq)]
pub enum EquilibriumError {
    /// The model refused a state (outside its domain, not finite, M not positive definite).
    Model(ModelError),
    /// No inputs hold the given q: the least-squares ones leave a force on these
    /// coordinates.
    NotHeld {
        /// The coordinates left unbalanced, by name.
        coordinates: Vec<&'static str>,
        /// The force left on each of them.
        forces: Vec<f64>,
    },
    /// The search for a nearby equilibrium did not converge.
    NotFound {
        /// The largest |q̈| reached.
        acceleration: f64,
        /// Newton iterations taken.
        iterations: usize,
    },
}

impl From<ModelError> for EquilibriumError {
    fn from(e: ModelError) -> Self {
        EquilibriumError::Model(e)
    }
}

impl fmt::Display for EquilibriumError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            EquilibriumError::Model(e) => write!(f, "{e}"),
            EquilibriumError::NotHeld {
                coordinates,
                forces,
            } => write!(
                f,
                "(q, u) is not an equilibrium: no inputs hold q, the best (least-squares) ones leave a force of {forces:?} on {}",
                coordinates.join(", ")
            ),
            EquilibriumError::NotFound {
                acceleration,
                iterations,
            } => write!(
                f,
                "no equilibrium found near the rest configuration: after {iterations} Newton steps |q̈| is still {acceleration:.3e}"
            ),
        }
    }
}

impl std::error::Error for EquilibriumError {}

/// The least-squares inputs holding (q, q̇), with what they leave unbalanced; no inputs (an
/// empty B) hold nothing, and every coordinate with a force on it is unheld.
pub fn holding_inputs(
    model: &dyn Model,
    params: &[f64],
    q: &[f64],
    qd: &[f64],
) -> Result<HoldingInputs, ModelError> {
    let input = model.input_matrix(params, q)?;
    let m = input.ncols();
    let unforced = model.generalized_forces(params, q, qd, &vec![0.0; m])?;
    let state = model.evaluate(params, q, qd)?;
    let needed = &state.gravity_vector + &state.coriolis_matrix * DVector::from_column_slice(qd)
        - DVector::from_column_slice(&unforced);
    let u = if m == 0 {
        DVector::zeros(0)
    } else {
        least_squares(&input, &needed)
    };
    let residual = &input * &u - &needed;
    let tolerance = 1e-9 * (1.0 + needed.amax());
    let unheld = (0..q.len())
        // a NaN residual is unheld too
        .filter(|&i| residual[i].is_nan() || residual[i].abs() > tolerance)
        .collect();
    Ok(HoldingInputs {
        inputs: u.iter().copied().collect(),
        residual: residual.iter().copied().collect(),
        unheld,
    })
}

/// The inputs holding q at rest, or an error naming the coordinates no inputs can hold.
pub fn equilibrium_inputs(
    model: &dyn Model,
    params: &[f64],
    q: &[f64],
) -> Result<Vec<f64>, EquilibriumError> {
    let held = holding_inputs(model, params, q, &vec![0.0; q.len()])?;
    if held.unheld.is_empty() {
        return Ok(held.inputs);
    }
    Err(not_held(model, &held))
}

fn not_held(model: &dyn Model, held: &HoldingInputs) -> EquilibriumError {
    EquilibriumError::NotHeld {
        coordinates: held
            .unheld
            .iter()
            .map(|&i| model.coordinates()[i].name)
            .collect(),
        forces: held.unheld.iter().map(|&i| held.residual[i]).collect(),
    }
}

/// A configuration and the inputs that hold it at rest.
#[derive(Clone, Debug, PartialEq)]
pub struct Equilibrium {
    /// The configuration.
    pub q: Vec<f64>,
    /// The inputs.
    pub u: Vec<f64>,
}

/// Most Newton steps of [`find_equilibrium`].
const MAX_NEWTON_STEPS: usize = 100;

/// An equilibrium near `start`: `start` itself with its holding inputs when they hold it;
/// otherwise the coordinates no input drives (a zero row of B) move, by Gauss–Newton on
/// q̈(q, 0, u) = 0 in those coordinates and the inputs, with a step halved until |q̈|
/// decreases and q stays in the domain. This is the deflected rest of a payload in a
/// steady wind or on a spring, where the payload cannot hang plumb.
pub fn find_equilibrium(
    model: &dyn Model,
    params: &[f64],
    start: &[f64],
) -> Result<Equilibrium, EquilibriumError> {
    let n = start.len();
    let rest = vec![0.0; n];
    let held = holding_inputs(model, params, start, &rest)?;
    if held.unheld.is_empty() {
        return Ok(Equilibrium {
            q: start.to_vec(),
            u: held.inputs,
        });
    }
    let input = model.input_matrix(params, start)?;
    let free: Vec<usize> = (0..n)
        .filter(|&i| input.row(i).iter().all(|b| *b == 0.0))
        .collect();
    if free.is_empty() {
        return Err(not_held(model, &held));
    }
    let gravity = model.gravity_vector(params, start)?;
    let scale = 1.0 + gravity.iter().fold(0.0_f64, |a, g| a.max(g.abs()));
    let tolerance = 1e-12 * scale;
    let (mut q, mut u) = (start.to_vec(), held.inputs);
    let acceleration = |q: &[f64], u: &[f64]| -> Result<(DVector<f64>, DMatrix<f64>), ModelError> {
        let lin = model.linearize(params, q, &rest, u)?;
        let m = u.len();
        // ∂q̈/∂(q_free, u): the lower half of A in the free columns, then of B
        let jacobian = DMatrix::from_fn(n, free.len() + m, |i, j| match free.get(j) {
            Some(&k) => lin.a[(n + i, k)],
            None => lin.b[(n + i, j - free.len())],
        });
        Ok((lin.acceleration, jacobian))
    };
    let (mut qdd, mut jacobian) = acceleration(&q, &u)?;
    for iteration in 0..MAX_NEWTON_STEPS {
        if qdd.amax() <= tolerance {
            return Ok(Equilibrium { q, u });
        }
        let step = least_squares(&jacobian, &(-&qdd));
        let mut length = 1.0;
        let improved = loop {
            let mut trial_q = q.clone();
            for (j, &k) in free.iter().enumerate() {
                trial_q[k] += length * step[j];
            }
            let trial_u: Vec<f64> = u
                .iter()
                .enumerate()
                .map(|(k, v)| v + length * step[free.len() + k])
                .collect();
            if let Ok((trial_qdd, trial_jacobian)) = acceleration(&trial_q, &trial_u)
                && trial_qdd.norm() < qdd.norm()
            {
                break Some((trial_q, trial_u, trial_qdd, trial_jacobian));
            }
            length *= 0.5;
            if length < 1e-10 {
                break None;
            }
        };
        match improved {
            Some((next_q, next_u, next_qdd, next_jacobian)) => {
                (q, u, qdd, jacobian) = (next_q, next_u, next_qdd, next_jacobian);
            }
            None => {
                return Err(EquilibriumError::NotFound {
                    acceleration: qdd.amax(),
                    iterations: iteration,
                });
            }
        }
    }
    if qdd.amax() <= tolerance {
        return Ok(Equilibrium { q, u });
    }
    Err(EquilibriumError::NotFound {
        acceleration: qdd.amax(),
        iterations: MAX_NEWTON_STEPS,
    })
}

/// The minimum-norm least-squares solution of A x = b, by SVD with a relative cutoff.
fn least_squares(a: &DMatrix<f64>, b: &DVector<f64>) -> DVector<f64> {
    let svd = a.clone().svd(true, true);
    let cutoff = 1e-12 * svd.singular_values.max().max(f64::MIN_POSITIVE);
    // both factors were asked for, so the solve cannot fail; a zero vector is the fallback
    svd.solve(b, cutoff)
        .unwrap_or_else(|_| DVector::zeros(a.ncols()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::generated::MODELS;

    fn model(id: &str) -> &'static dyn Model {
        MODELS.iter().copied().find(|m| m.id() == id).unwrap()
    }

    fn defaults(model: &dyn Model) -> Vec<f64> {
        model.parameters().iter().map(|p| p.default).collect()
    }

    #[test]
    fn a_crane_without_wind_rests_plumb_with_the_inputs_holding_its_weight() {
        let m = model("overhead_crane_3d");
        let q = rest_configuration(m);
        let u = equilibrium_inputs(m, &defaults(m), &q).unwrap();
        assert!(u.iter().all(|v| v.abs() < 1e-9), "{u:?}");
    }

    #[test]
    fn a_payload_in_a_steady_wind_rests_deflected_by_the_balance_of_drag_and_weight() {
        let m = model("overhead_crane_winch");
        let mut params = defaults(m);
        let index = |name: &str| m.parameters().iter().position(|p| p.name == name).unwrap();
        params[index("w_x")] = 3.0;
        let start = rest_configuration(m);
        assert!(matches!(
            equilibrium_inputs(m, &params, &start),
            Err(EquilibriumError::NotHeld { .. })
        ));
        let e = find_equilibrium(m, &params, &start).unwrap();
        // the payload at rest feels the drag of the wind alone, k_d w² along x, and its
        // weight: the rope lines up with their sum, tan α = k_d w² / (m_p g)
        let (k_d, m_p, g, w) = (
            params[index("k_d")],
            params[index("m_p")],
            params[index("g")],
            params[index("w_x")],
        );
        let alpha = m
            .coordinates()
            .iter()
            .position(|c| c.name == "alpha")
            .unwrap();
        let expected = (k_d * w * w / (m_p * g)).atan();
        assert!(
            (e.q[alpha] - expected).abs() < 1e-9,
            "{} {expected}",
            e.q[alpha]
        );
        // the trolley drive holds the horizontal pull, the winch the rope tension r_d |F|
        let drag = k_d * w * w;
        assert!((e.u[0] + drag).abs() < 1e-9, "{:?}", e.u);
        let tension = (drag * drag + (m_p * g).powi(2)).sqrt();
        assert!(
            (e.u[2] - params[index("r_d")] * tension).abs() < 1e-9,
            "{:?}",
            e.u
        );
    }

    #[test]
    fn quadratic_drag_written_with_norm_has_a_deflected_equilibrium_that_linearises() {
        // models/tower_crane_drag.toml: drag -c_d |v_rel| v_rel, zero relative speed
        // nowhere at rest in the wind, but its derivative must exist there too
        let m = model("tower_crane_drag");
        let params = defaults(m);
        let index = |name: &str| m.parameters().iter().position(|p| p.name == name).unwrap();
        let (c_d, m_p, g, w) = (
            params[index("c_d")],
            params[index("m_p")],
            params[index("g")],
            params[index("w_x")],
        );
        let e = find_equilibrium(m, &params, &rest_configuration(m)).unwrap();
        // with the jib along the wind, the drag c_d w² pulls the payload outwards
        let theta_1 = m
            .coordinates()
            .iter()
            .position(|c| c.name == "theta_1")
            .unwrap();
        let expected = (c_d * w * w / (m_p * g)).atan();
        assert!((e.q[theta_1] - expected).abs() < 1e-12, "{:?}", e.q);
        assert!(
            (e.u[1] + c_d * w * w).abs() < 1e-9,
            "the trolley holds the drag: {:?}",
            e.u
        );
        assert!(e.u[0].abs() < 1e-9, "no torque about the mast: {:?}", e.u);
        let rest = vec![0.0; e.q.len()];
        let lin = m.linearize(&params, &e.q, &rest, &e.u).unwrap();
        assert!(lin.a.iter().chain(lin.b.iter()).all(|x| x.is_finite()));
        assert_eq!(lin.controllability_rank(), 2 * e.q.len());
    }
}
