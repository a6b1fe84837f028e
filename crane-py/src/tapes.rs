//! A model file evaluated at run time: in, a [`TapeModel`] (the file run through the pipeline
//! in-process) with its parameters bound, and one state's arguments; out, each [`Quantity`] as
//! the compiled [`crate::quantity::evaluate`] gives it, with the same errors. Every quantity
//! comes from the tapes of the table's functions; q̈ is solved from M, C q̇, G and τ by
//! nalgebra's Cholesky factorisation, and its derivatives from the inverse dynamics'.

use crate::engine::StateEvaluator;
use crate::quantity::{Quantity, finite_results};
use build_tools::tape::{Arguments, TapeModel};
use crane_models::runtime::ModelError;
use nalgebra::{DMatrix, DVector};
use std::sync::Arc;

/// A model file's tapes with its parameters bound.
pub struct TapeEngine {
    model: Arc<TapeModel>,
    params: Vec<f64>,
    hoisted: Vec<f64>,
    n: usize,
    m: usize,
}

impl TapeEngine {
    /// The model with `params`, one per base parameter, in file order.
    pub fn new(model: Arc<TapeModel>, params: Vec<f64>) -> TapeEngine {
        let hoisted = model.hoisted(&params);
        let n = model.model.coordinates.len();
        let m = model.model.input_names().len();
        TapeEngine {
            model,
            params,
            hoisted,
            n,
            m,
        }
    }

    /// The outputs of the function `name` at (q, q̇, q̈, u), each row-major.
    fn call(&self, name: &str, state: &State, registers: &mut Vec<f64>) -> Vec<Vec<f64>> {
        let tape = self
            .model
            .function(name)
            .expect("the table's functions are taped");
        registers.resize(tape.registers(), 0.0);
        let mut outputs: Vec<Vec<f64>> = tape.sizes().iter().map(|&s| vec![0.0; s]).collect();
        let mut slices: Vec<&mut [f64]> = outputs.iter_mut().map(|o| &mut o[..]).collect();
        let arguments = Arguments {
            q: state.q,
            qd: state.qd,
            qdd: state.qdd,
            u: state.u,
            params: &self.params,
            hoisted: &self.hoisted,
        };
        tape.run(&arguments, registers, &mut slices);
        outputs
    }

    fn square(&self, values: &[f64]) -> DMatrix<f64> {
        DMatrix::from_row_slice(self.n, values.len() / self.n.max(1), values)
    }

    /// q̈ = M⁻¹(τ − C q̇ − G) and M's factor, with the errors of the compiled forward dynamics.
    fn accelerations(
        &self,
        state: &State,
        tau: &[f64],
        registers: &mut Vec<f64>,
    ) -> Result<(DVector<f64>, nalgebra::Cholesky<f64, nalgebra::Dyn>), String> {
        let [m, coriolis, g] =
            <[Vec<f64>; 3]>::try_from(self.call("mass_coriolis_force_gravity", state, registers))
                .expect("M, C q̇ and G");
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        if !finite(&m) {
            return Err(ModelError::MassMatrixNotPositiveDefinite.to_string());
        }
        for (quantity, value) in [("C q̇", &coriolis[..]), ("G", &g), ("τ", tau)] {
            if !finite(value) {
                return Err(ModelError::NotFinite { quantity }.to_string());
            }
        }
        let rhs = DVector::from_iterator(self.n, (0..self.n).map(|i| tau[i] - coriolis[i] - g[i]));
        if !finite(rhs.as_slice()) {
            return Err(ModelError::NotFinite {
                quantity: "τ − C q̇ − G",
            }
            .to_string());
        }
        let factor = self
            .square(&m)
            .cholesky()
            .ok_or_else(|| ModelError::MassMatrixNotPositiveDefinite.to_string())?;
        let qdd = factor.solve(&rhs);
        if !finite(qdd.as_slice()) {
            return Err(ModelError::NotFinite { quantity: "q̈" }.to_string());
        }
        Ok((qdd, factor))
    }

    /// (q̈, ∂q̈/∂q, ∂q̈/∂q̇, M's factor) under τ: the derivatives are −M⁻¹ ∂ID/∂q and
    /// −M⁻¹ ∂ID/∂q̇, both at q̈ itself.
    #[allow(clippy::type_complexity)]
    fn forward_derivatives(
        &self,
        state: &State,
        tau: &[f64],
        registers: &mut Vec<f64>,
    ) -> Result<
        (
            DVector<f64>,
            DMatrix<f64>,
            DMatrix<f64>,
            nalgebra::Cholesky<f64, nalgebra::Dyn>,
        ),
        String,
    > {
        let (qdd, factor) = self.accelerations(state, tau, registers)?;
        let at = State {
            qdd: qdd.as_slice(),
            ..*state
        };
        let [by_q, by_qd] =
            <[Vec<f64>; 2]>::try_from(self.call("inverse_dynamics_derivatives", &at, registers))
                .expect("∂ID/∂q and ∂ID/∂q̇");
        let by_coordinates = -factor.solve(&self.square(&by_q));
        let by_velocities = -factor.solve(&self.square(&by_qd));
        for (quantity, value) in [("∂q̈/∂q", &by_coordinates), ("∂q̈/∂q̇", &by_velocities)]
        {
            if !value.iter().all(|x| x.is_finite()) {
                return Err(ModelError::NotFinite { quantity }.to_string());
            }
        }
        Ok((qdd, by_coordinates, by_velocities, factor))
    }
}

/// One state's arguments, as the tapes read them.
#[derive(Clone, Copy)]
struct State<'a> {
    q: &'a [f64],
    qd: &'a [f64],
    qdd: &'a [f64],
    u: &'a [f64],
}

fn put(slot: &mut [f64], values: &[f64]) {
    slot.copy_from_slice(values);
}

/// A matrix into a slot, row-major (NumPy's order; nalgebra's is by column).
fn put_matrix(slot: &mut [f64], matrix: &DMatrix<f64>) {
    let columns = matrix.ncols();
    for i in 0..matrix.nrows() {
        for j in 0..columns {
            slot[i * columns + j] = matrix[(i, j)];
        }
    }
}

impl StateEvaluator for TapeEngine {
    type Scratch = Vec<f64>;

    fn dimensions(&self) -> (usize, usize) {
        (self.n, self.m)
    }

    fn evaluate(
        &self,
        quantity: Quantity,
        arguments: &[&[f64]],
        slots: &mut [&mut [f64]],
        registers: &mut Vec<f64>,
    ) -> Result<(), String> {
        let q = arguments[0];
        for (c, &value) in self.model.model.coordinates.iter().zip(q) {
            if !c.domain.contains(value) {
                let domain = if c.domain.text.is_empty() {
                    "finite"
                } else {
                    &c.domain.text
                };
                return Err(format!(
                    "coordinate `{}` = {value} is outside its domain `{domain}`",
                    c.name.text
                ));
            }
        }
        let zeros = vec![0.0; self.n];
        let mut state = State {
            q,
            qd: &zeros,
            qdd: &zeros,
            u: &[],
        };
        let mut call = |name: &str, state: &State, slots: &mut [&mut [f64]]| {
            for (slot, values) in slots.iter_mut().zip(self.call(name, state, registers)) {
                put(slot, &values);
            }
        };
        match quantity {
            Quantity::MassMatrix => call("mass_matrix", &state, slots),
            Quantity::GravityVector => call("gravity_vector", &state, slots),
            Quantity::PotentialEnergy => call("potential_energy", &state, slots),
            Quantity::InputMatrix => call("input_matrix", &state, slots),
            Quantity::CoriolisMatrix
            | Quantity::MassCoriolisGravity
            | Quantity::MassMatrixDot
            | Quantity::KineticEnergy => {
                state.qd = arguments[1];
                let name = match quantity {
                    Quantity::CoriolisMatrix => "coriolis_matrix",
                    Quantity::MassCoriolisGravity => "mass_coriolis_gravity",
                    Quantity::MassMatrixDot => "mass_matrix_dot",
                    _ => "kinetic_energy",
                };
                call(name, &state, slots);
            }
            Quantity::GeneralizedForces => {
                state.qd = arguments[1];
                state.u = arguments[2];
                call("generalized_forces", &state, slots);
            }
            Quantity::InverseDynamics => {
                state.qd = arguments[1];
                state.qdd = arguments[2];
                call("inverse_dynamics", &state, slots);
            }
            Quantity::InverseDynamicsDerivatives => {
                state.qd = arguments[1];
                state.qdd = arguments[2];
                let (first, rest) = slots.split_at_mut(1);
                call("inverse_dynamics", &state, first);
                call("inverse_dynamics_derivatives", &state, rest);
            }
            Quantity::ForwardDynamics => {
                state.qd = arguments[1];
                let (qdd, _) = self.accelerations(&state, arguments[2], registers)?;
                put(slots[0], qdd.as_slice());
            }
            Quantity::ForwardDynamicsFromInputs => {
                state.qd = arguments[1];
                state.u = arguments[2];
                let [tau] =
                    <[Vec<f64>; 1]>::try_from(self.call("generalized_forces", &state, registers))
                        .expect("τ");
                let (qdd, _) = self.accelerations(&state, &tau, registers)?;
                put(slots[0], qdd.as_slice());
            }
            Quantity::ForwardDynamicsDerivatives => {
                state.qd = arguments[1];
                let (qdd, by_q, by_qd, factor) =
                    self.forward_derivatives(&state, arguments[2], registers)?;
                put(slots[0], qdd.as_slice());
                put_matrix(slots[1], &by_q);
                put_matrix(slots[2], &by_qd);
                put_matrix(slots[3], &factor.inverse());
            }
            Quantity::Linearization => {
                state.qd = arguments[1];
                state.u = arguments[2];
                let [tau] =
                    <[Vec<f64>; 1]>::try_from(self.call("generalized_forces", &state, registers))
                        .expect("τ");
                let [tau_by_q, tau_by_qd] = <[Vec<f64>; 2]>::try_from(self.call(
                    "generalized_forces_derivatives",
                    &state,
                    registers,
                ))
                .expect("∂τ/∂q and ∂τ/∂q̇");
                let [input] =
                    <[Vec<f64>; 1]>::try_from(self.call("input_matrix", &state, registers))
                        .expect("B");
                let (_, by_q, by_qd, factor) = self.forward_derivatives(&state, &tau, registers)?;
                let n = self.n;
                let lower_left = by_q + factor.solve(&self.square(&tau_by_q));
                let lower_right = by_qd + factor.solve(&self.square(&tau_by_qd));
                let response = factor.solve(&DMatrix::from_row_slice(n, self.m, &input));
                let mut a = DMatrix::zeros(2 * n, 2 * n);
                for i in 0..n {
                    a[(i, n + i)] = 1.0;
                }
                a.view_mut((n, 0), (n, n)).copy_from(&lower_left);
                a.view_mut((n, n), (n, n)).copy_from(&lower_right);
                let mut b = DMatrix::zeros(2 * n, self.m);
                b.view_mut((n, 0), (n, self.m)).copy_from(&response);
                put_matrix(slots[0], &a);
                put_matrix(slots[1], &b);
            }
        }
        finite_results(quantity, slots)
    }
}
