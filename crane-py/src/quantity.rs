//! What the package evaluates, as a table: in, a [`Quantity`] and one state's arguments; out,
//! its results written row-major (NumPy's order) into a slice, or the model's error.
//!
//! One generic function per model ([`evaluate`]) serves every quantity, so a quantity added
//! here is one row of [`Quantity::ALL`] and one arm of the match.

use crane_models::runtime::{LagrangianModel, ModelError, require_finite};
use nalgebra::{DMatrix, SMatrix, SVector};

/// An argument of a quantity, per state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Argument {
    /// q, n values.
    Coordinates,
    /// q̇, n values.
    Velocities,
    /// q̈, n values.
    Accelerations,
    /// u, one value per input.
    Inputs,
    /// τ, n generalized forces.
    Forces,
}

impl Argument {
    /// The Python keyword.
    pub fn name(self) -> &'static str {
        match self {
            Argument::Coordinates => "q",
            Argument::Velocities => "qd",
            Argument::Accelerations => "qdd",
            Argument::Inputs => "u",
            Argument::Forces => "tau",
        }
    }

    /// Values per state for a model of `n` coordinates and `m` inputs.
    pub fn length(self, n: usize, m: usize) -> usize {
        match self {
            Argument::Inputs => m,
            _ => n,
        }
    }
}

/// The shape of one result per state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// A number.
    Scalar,
    /// n values.
    Vector,
    /// n × n.
    Square,
    /// n × m.
    ByInputs,
    /// 2n × 2n.
    StateSquare,
    /// 2n × m.
    StateByInputs,
}

impl Shape {
    /// The dimensions, for n coordinates and m inputs.
    pub fn dimensions(self, n: usize, m: usize) -> Vec<usize> {
        match self {
            Shape::Scalar => vec![],
            Shape::Vector => vec![n],
            Shape::Square => vec![n, n],
            Shape::ByInputs => vec![n, m],
            Shape::StateSquare => vec![2 * n, 2 * n],
            Shape::StateByInputs => vec![2 * n, m],
        }
    }

    /// The number of values.
    pub fn size(self, n: usize, m: usize) -> usize {
        self.dimensions(n, m).iter().product()
    }
}

/// A quantity of the equations of motion.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// M(q).
    MassMatrix,
    /// C(q, q̇), Christoffel form.
    CoriolisMatrix,
    /// G(q).
    GravityVector,
    /// M, C and G in one pass, sharing their subexpressions.
    MassCoriolisGravity,
    /// Ṁ(q, q̇).
    MassMatrixDot,
    /// T(q, q̇).
    KineticEnergy,
    /// V(q).
    PotentialEnergy,
    /// B(q).
    InputMatrix,
    /// τ(q, q̇, u) = B u + Q − ∂D/∂q̇.
    GeneralizedForces,
    /// M q̈ + C q̇ + G.
    InverseDynamics,
    /// It with ∂/∂q and ∂/∂q̇.
    InverseDynamicsDerivatives,
    /// q̈ = M⁻¹(τ − C q̇ − G).
    ForwardDynamics,
    /// q̈ under the inputs u.
    ForwardDynamicsFromInputs,
    /// q̈ with ∂q̈/∂q, ∂q̈/∂q̇ and ∂q̈/∂τ = M⁻¹.
    ForwardDynamicsDerivatives,
    /// A = ∂f/∂x and B = ∂f/∂u of ẋ = f(x, u), x = (q, q̇).
    Linearization,
}

use Argument::*;

impl Quantity {
    /// The arguments, in the order Python passes them.
    pub fn arguments(self) -> &'static [Argument] {
        match self {
            Quantity::MassMatrix
            | Quantity::GravityVector
            | Quantity::PotentialEnergy
            | Quantity::InputMatrix => &[Coordinates],
            Quantity::CoriolisMatrix
            | Quantity::MassCoriolisGravity
            | Quantity::MassMatrixDot
            | Quantity::KineticEnergy => &[Coordinates, Velocities],
            Quantity::GeneralizedForces
            | Quantity::ForwardDynamicsFromInputs
            | Quantity::Linearization => &[Coordinates, Velocities, Inputs],
            Quantity::InverseDynamics | Quantity::InverseDynamicsDerivatives => {
                &[Coordinates, Velocities, Accelerations]
            }
            Quantity::ForwardDynamics | Quantity::ForwardDynamicsDerivatives => {
                &[Coordinates, Velocities, Forces]
            }
        }
    }

    /// The results, in the order Python returns them, with the names the CLI gives them.
    pub fn results(self) -> &'static [(&'static str, Shape)] {
        match self {
            Quantity::MassMatrix => &[("M", Shape::Square)],
            Quantity::CoriolisMatrix => &[("C", Shape::Square)],
            Quantity::GravityVector => &[("G", Shape::Vector)],
            Quantity::MassCoriolisGravity => &[
                ("M", Shape::Square),
                ("C", Shape::Square),
                ("G", Shape::Vector),
            ],
            Quantity::MassMatrixDot => &[("Mdot", Shape::Square)],
            Quantity::KineticEnergy => &[("T", Shape::Scalar)],
            Quantity::PotentialEnergy => &[("V", Shape::Scalar)],
            Quantity::InputMatrix => &[("B", Shape::ByInputs)],
            Quantity::GeneralizedForces => &[("tau", Shape::Vector)],
            Quantity::InverseDynamics => &[("inverse dynamics", Shape::Vector)],
            Quantity::InverseDynamicsDerivatives => &[
                ("inverse dynamics", Shape::Vector),
                ("its derivative by q", Shape::Square),
                ("its derivative by qd", Shape::Square),
            ],
            Quantity::ForwardDynamics | Quantity::ForwardDynamicsFromInputs => {
                &[("qdd", Shape::Vector)]
            }
            Quantity::ForwardDynamicsDerivatives => &[
                ("qdd", Shape::Vector),
                ("its derivative by q", Shape::Square),
                ("its derivative by qd", Shape::Square),
                ("its derivative by tau", Shape::Square),
            ],
            Quantity::Linearization => &[("A", Shape::StateSquare), ("B", Shape::StateByInputs)],
        }
    }
}

/// One state's results, written in order, each into its own slot.
struct Slots<'a, 'b> {
    slots: &'a mut [&'b mut [f64]],
    next: usize,
}

impl Slots<'_, '_> {
    fn take(&mut self) -> &mut [f64] {
        self.next += 1;
        self.slots[self.next - 1]
    }

    /// An R × C matrix, row by row (NumPy's order; nalgebra's is by column).
    fn matrix<const R: usize, const C: usize>(&mut self, matrix: &SMatrix<f64, R, C>) {
        let slot = self.take();
        for i in 0..R {
            for j in 0..C {
                slot[i * C + j] = matrix[(i, j)];
            }
        }
    }

    fn dynamic(&mut self, matrix: &DMatrix<f64>) {
        let columns = matrix.ncols();
        let slot = self.take();
        for i in 0..matrix.nrows() {
            for j in 0..columns {
                slot[i * columns + j] = matrix[(i, j)];
            }
        }
    }

    fn vector<const R: usize>(&mut self, vector: &SVector<f64, R>) {
        self.take().copy_from_slice(vector.as_slice());
    }

    fn scalar(&mut self, value: f64) {
        self.take()[0] = value;
    }
}

/// `quantity` of model `M` at one state: `arguments` holds one slice per
/// [`Quantity::arguments`], each of its length; `slots` one slice per result of
/// [`Quantity::results`], each of its size. An error when a coordinate is outside its domain,
/// M is not positive definite, or a result is not finite (with the CLI's words).
pub fn evaluate<M: LagrangianModel<N>, const N: usize>(
    params: &M::Params<f64>,
    quantity: Quantity,
    arguments: &[&[f64]],
    slots: &mut [&mut [f64]],
) -> Result<(), String> {
    let vector = |i: usize| SVector::<f64, N>::from_column_slice(arguments[i]);
    let q = vector(0);
    M::check_domain(&q).map_err(|e| e.to_string())?;
    let model = |e: ModelError| e.to_string();
    let mut out = Slots { slots, next: 0 };
    match quantity {
        Quantity::MassMatrix => out.matrix(&M::mass_matrix(params, &q)),
        Quantity::CoriolisMatrix => out.matrix(&M::coriolis_matrix(params, &q, &vector(1))),
        Quantity::GravityVector => out.vector(&M::gravity_vector(params, &q)),
        Quantity::MassCoriolisGravity => {
            let terms = M::mass_coriolis_gravity(params, &q, &vector(1));
            out.matrix(&terms.mass_matrix);
            out.matrix(&terms.coriolis_matrix);
            out.vector(&terms.gravity_vector);
        }
        Quantity::MassMatrixDot => out.matrix(&M::mass_matrix_dot(params, &q, &vector(1))),
        Quantity::KineticEnergy => out.scalar(M::kinetic_energy(params, &q, &vector(1))),
        Quantity::PotentialEnergy => out.scalar(M::potential_energy(params, &q)),
        Quantity::InputMatrix => out.dynamic(&M::input_matrix(params, &q)),
        Quantity::GeneralizedForces => {
            out.vector(&M::generalized_forces(params, &q, &vector(1), arguments[2]).map_err(model)?)
        }
        Quantity::InverseDynamics => {
            out.vector(&M::inverse_dynamics(params, &q, &vector(1), &vector(2)))
        }
        Quantity::InverseDynamicsDerivatives => {
            let (qd, qdd) = (vector(1), vector(2));
            out.vector(&M::inverse_dynamics(params, &q, &qd, &qdd));
            let d = M::inverse_dynamics_derivatives(params, &q, &qd, &qdd);
            out.matrix(&d.by_coordinates);
            out.matrix(&d.by_velocities);
        }
        Quantity::ForwardDynamics => {
            out.vector(&M::forward_dynamics(params, &q, &vector(1), &vector(2)).map_err(model)?)
        }
        Quantity::ForwardDynamicsFromInputs => out.vector(
            &M::forward_dynamics_from_inputs(params, &q, &vector(1), arguments[2])
                .map_err(model)?,
        ),
        Quantity::ForwardDynamicsDerivatives => {
            let d = M::forward_dynamics_derivatives(params, &q, &vector(1), &vector(2))
                .map_err(model)?;
            out.vector(&d.acceleration);
            out.matrix(&d.by_coordinates);
            out.matrix(&d.by_velocities);
            out.matrix(&d.by_forces());
        }
        Quantity::Linearization => {
            let u = nalgebra::DVector::from_column_slice(arguments[2]);
            let l = M::linearize(params, &q, &vector(1), &u).map_err(model)?;
            out.dynamic(&l.a);
            out.dynamic(&l.b);
        }
    }
    finite_results(quantity, slots)
}

/// Ok when every result of `quantity` in `slots` is finite, else the CLI's message naming
/// those that are not.
pub fn finite_results(quantity: Quantity, slots: &[&mut [f64]]) -> Result<(), String> {
    if slots.iter().all(|slot| slot.iter().all(|v| v.is_finite())) {
        return Ok(());
    }
    // every result by the name the CLI gives it, so a NaN is reported as `crane eval` does
    let named: Vec<(&str, &[f64])> = quantity
        .results()
        .iter()
        .zip(slots.iter())
        .map(|((name, _), slot)| (*name, &**slot))
        .collect();
    require_finite(&named)
}
