//! What is generated for every model: one table of functions, read by the simplify stage
//! (which quantities each function's program computes) and by the emit stage (its
//! signature, its locals and how it returns). Adding a function of existing quantities is
//! one row of [`FUNCTIONS`].

/// An argument of a generated function after `params`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Argument {
    /// `q`, the coordinates.
    Coordinates,
    /// `qd`, the velocities.
    Velocities,
    /// `qdd`, the accelerations.
    Accelerations,
    /// `u`, the inputs (a slice whose length is checked).
    Inputs,
    /// `tau`, the generalized forces.
    Forces,
}

/// How a generated function gets from its arguments to its outputs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Straight-line code from the arguments to the outputs.
    Evaluation,
    /// Forward dynamics with its derivatives in one pass: the first three outputs are M,
    /// C q̇ and G; q̈ is solved from them and τ by the runtime, and the remaining outputs
    /// (∂ID/∂q, ∂ID/∂q̇) are computed at that q̈, sharing every sin, cos and subexpression
    /// with the first three.
    ForwardDynamicsDerivatives,
}

/// The shape of a derived quantity.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// A scalar.
    Scalar,
    /// An N-vector.
    Vector,
    /// An N × N matrix.
    Square,
    /// A symmetric N × N matrix: only the upper triangle is computed.
    Symmetric,
    /// N × m, one column per input.
    InputColumns,
    /// 3 × K, one column per point of the view (`[visual]`).
    Points,
}

/// Which energy a quantity is derived from, for diagnostics about it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Energy {
    /// T.
    Kinetic,
    /// V.
    Potential,
    /// D and the applied forces.
    Applied,
    /// The points of the view.
    Visual,
}

/// A quantity the derive stage produces.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// M(q).
    MassMatrix,
    /// C(q, q̇), Christoffel form.
    CoriolisMatrix,
    /// C(q, q̇) q̇, the Coriolis and centrifugal forces, without forming C.
    CoriolisForce,
    /// G(q) = ∂V/∂q.
    GravityVector,
    /// Ṁ(q, q̇).
    MassMatrixDot,
    /// ∂G/∂q.
    GravityJacobian,
    /// T(q, q̇).
    KineticEnergy,
    /// V(q).
    PotentialEnergy,
    /// τ = ID(q, q̇, q̈) = M q̈ + C q̇ + G, the inverse dynamics.
    InverseDynamics,
    /// ∂ID/∂q.
    InverseDynamicsByCoordinates,
    /// ∂ID/∂q̇.
    InverseDynamicsByVelocities,
    /// B(q) = ∂τ/∂u.
    InputMatrix,
    /// τ(q, q̇, u) = B u + Q − ∂D/∂q̇.
    GeneralizedForces,
    /// ∂τ/∂q.
    GeneralizedForcesByCoordinates,
    /// ∂τ/∂q̇.
    GeneralizedForcesByVelocities,
    /// The Rayleigh dissipation function D(q, q̇).
    Dissipation,
    /// R(q) = ∂²D/∂q̇².
    DampingMatrix,
    /// The positions of the view's points, one column per point.
    VisualPositions,
}

impl Quantity {
    /// Its shape.
    pub fn shape(self) -> Shape {
        match self {
            Quantity::MassMatrix
            | Quantity::MassMatrixDot
            | Quantity::GravityJacobian
            | Quantity::DampingMatrix => Shape::Symmetric,
            Quantity::CoriolisMatrix
            | Quantity::InverseDynamicsByCoordinates
            | Quantity::InverseDynamicsByVelocities
            | Quantity::GeneralizedForcesByCoordinates
            | Quantity::GeneralizedForcesByVelocities => Shape::Square,
            Quantity::GravityVector
            | Quantity::CoriolisForce
            | Quantity::InverseDynamics
            | Quantity::GeneralizedForces => Shape::Vector,
            Quantity::KineticEnergy | Quantity::PotentialEnergy | Quantity::Dissipation => {
                Shape::Scalar
            }
            Quantity::InputMatrix => Shape::InputColumns,
            Quantity::VisualPositions => Shape::Points,
        }
    }

    /// The local that holds it in generated code (listed in [`crate::names::GENERATED`]).
    pub fn local(self) -> &'static str {
        match self {
            Quantity::MassMatrix => "mass",
            Quantity::CoriolisMatrix => "coriolis",
            Quantity::CoriolisForce => "coriolis_force",
            Quantity::GravityVector => "gravity",
            Quantity::MassMatrixDot => "mass_dot",
            Quantity::GravityJacobian => "stiffness",
            Quantity::InverseDynamics => "tau",
            Quantity::InverseDynamicsByCoordinates => "dtau_dq",
            Quantity::InverseDynamicsByVelocities => "dtau_dqd",
            Quantity::InputMatrix => "input",
            Quantity::GeneralizedForces => "forces",
            Quantity::GeneralizedForcesByCoordinates => "dforces_dq",
            Quantity::GeneralizedForcesByVelocities => "dforces_dqd",
            Quantity::DampingMatrix => "damping",
            Quantity::VisualPositions => "points",
            // scalars are returned as expressions, never bound
            Quantity::KineticEnergy | Quantity::PotentialEnergy | Quantity::Dissipation => "",
        }
    }

    /// The energy it comes from.
    pub(crate) fn energy(self) -> Energy {
        match self {
            Quantity::GravityVector | Quantity::GravityJacobian | Quantity::PotentialEnergy => {
                Energy::Potential
            }
            Quantity::InputMatrix
            | Quantity::GeneralizedForces
            | Quantity::GeneralizedForcesByCoordinates
            | Quantity::GeneralizedForcesByVelocities
            | Quantity::Dissipation
            | Quantity::DampingMatrix => Energy::Applied,
            Quantity::VisualPositions => Energy::Visual,
            _ => Energy::Kinetic,
        }
    }

    /// How diagnostics name it.
    pub(crate) fn symbol(self) -> &'static str {
        match self {
            Quantity::MassMatrix => "M",
            Quantity::CoriolisMatrix => "C",
            Quantity::CoriolisForce => "C q̇",
            Quantity::GravityVector => "G",
            Quantity::MassMatrixDot => "Ṁ",
            Quantity::GravityJacobian => "∂G/∂q",
            Quantity::KineticEnergy => "T",
            Quantity::PotentialEnergy => "V",
            Quantity::InverseDynamics => "ID",
            Quantity::InverseDynamicsByCoordinates => "∂ID/∂q",
            Quantity::InverseDynamicsByVelocities => "∂ID/∂q̇",
            Quantity::InputMatrix => "B",
            Quantity::GeneralizedForces => "τ",
            Quantity::GeneralizedForcesByCoordinates => "∂τ/∂q",
            Quantity::GeneralizedForcesByVelocities => "∂τ/∂q̇",
            Quantity::Dissipation => "D",
            Quantity::DampingMatrix => "R",
            Quantity::VisualPositions => "a point of the view",
        }
    }
}

/// A generated function: `fn name(params, arguments...) -> outputs`.
#[derive(Clone, Copy, Debug)]
pub struct Function {
    /// Its name, as in `crane_models::LagrangianModel`.
    pub name: &'static str,
    /// Its arguments after `params`.
    pub arguments: &'static [Argument],
    /// What it returns: one quantity, or a tuple of several computed in one pass.
    pub outputs: &'static [Quantity],
    /// How its body is built.
    pub kind: Kind,
}

use Argument::{
    Accelerations as Qdd, Coordinates as Q, Forces as Tau, Inputs as U, Velocities as Qd,
};

/// Every generated function, in the order the generated file defines them.
pub const FUNCTIONS: &[Function] = &[
    function("mass_matrix", &[Q], &[Quantity::MassMatrix]),
    function("coriolis_matrix", &[Q, Qd], &[Quantity::CoriolisMatrix]),
    function("gravity_vector", &[Q], &[Quantity::GravityVector]),
    function("mass_matrix_dot", &[Q, Qd], &[Quantity::MassMatrixDot]),
    function(
        "mass_coriolis_gravity",
        &[Q, Qd],
        &[
            Quantity::MassMatrix,
            Quantity::CoriolisMatrix,
            Quantity::GravityVector,
        ],
    ),
    function(
        "mass_coriolis_force_gravity",
        &[Q, Qd],
        &[
            Quantity::MassMatrix,
            Quantity::CoriolisForce,
            Quantity::GravityVector,
        ],
    ),
    function("gravity_jacobian", &[Q], &[Quantity::GravityJacobian]),
    function("kinetic_energy", &[Q, Qd], &[Quantity::KineticEnergy]),
    function("potential_energy", &[Q], &[Quantity::PotentialEnergy]),
    function(
        "inverse_dynamics",
        &[Q, Qd, Qdd],
        &[Quantity::InverseDynamics],
    ),
    function(
        "inverse_dynamics_derivatives",
        &[Q, Qd, Qdd],
        &[
            Quantity::InverseDynamicsByCoordinates,
            Quantity::InverseDynamicsByVelocities,
        ],
    ),
    function("input_matrix", &[Q], &[Quantity::InputMatrix]),
    function(
        "generalized_forces",
        &[Q, Qd, U],
        &[Quantity::GeneralizedForces],
    ),
    function(
        "generalized_forces_derivatives",
        &[Q, Qd, U],
        &[
            Quantity::GeneralizedForcesByCoordinates,
            Quantity::GeneralizedForcesByVelocities,
        ],
    ),
    function("dissipation", &[Q, Qd], &[Quantity::Dissipation]),
    function("damping_matrix", &[Q], &[Quantity::DampingMatrix]),
    Function {
        name: "forward_dynamics_derivatives",
        arguments: &[Q, Qd, Tau],
        outputs: &[
            Quantity::MassMatrix,
            Quantity::CoriolisForce,
            Quantity::GravityVector,
            Quantity::InverseDynamicsByCoordinates,
            Quantity::InverseDynamicsByVelocities,
        ],
        kind: Kind::ForwardDynamicsDerivatives,
    },
    function("visual_positions", &[Q], &[Quantity::VisualPositions]),
];

/// The runtime struct a function with several outputs returns, and its fields in the
/// order of the outputs (see `crane_models::runtime::results`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ResultStruct {
    /// The struct's name.
    pub name: &'static str,
    /// One field per output.
    pub fields: &'static [&'static str],
}

impl Function {
    /// What the function returns when it has several outputs; `None` for one output (it
    /// returns that quantity's type) and for forward dynamics with its derivatives, whose
    /// result the runtime builds.
    pub fn result_struct(&self) -> Option<ResultStruct> {
        use Quantity as Q;
        let fields: &'static [&'static str] = match self.outputs {
            [Q::MassMatrix, Q::CoriolisMatrix, Q::GravityVector] => {
                return Some(ResultStruct {
                    name: "MassCoriolisGravity",
                    fields: &["mass_matrix", "coriolis_matrix", "gravity_vector"],
                });
            }
            [Q::MassMatrix, Q::CoriolisForce, Q::GravityVector]
                if self.kind == Kind::Evaluation =>
            {
                return Some(ResultStruct {
                    name: "MassCoriolisForceGravity",
                    fields: &["mass_matrix", "coriolis_force", "gravity_vector"],
                });
            }
            [
                Q::InverseDynamicsByCoordinates,
                Q::InverseDynamicsByVelocities,
            ]
            | [
                Q::GeneralizedForcesByCoordinates,
                Q::GeneralizedForcesByVelocities,
            ] => &["by_coordinates", "by_velocities"],
            _ => return None,
        };
        Some(ResultStruct {
            name: "StateJacobians",
            fields,
        })
    }
}

const fn function(
    name: &'static str,
    arguments: &'static [Argument],
    outputs: &'static [Quantity],
) -> Function {
    Function {
        name,
        arguments,
        outputs,
        kind: Kind::Evaluation,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every function with several outputs returns a named struct, never a tuple.
    #[test]
    fn several_outputs_come_in_a_named_struct() {
        for f in FUNCTIONS.iter().filter(|f| f.kind == Kind::Evaluation) {
            match f.result_struct() {
                Some(r) => assert_eq!(r.fields.len(), f.outputs.len(), "{}", f.name),
                None => assert_eq!(f.outputs.len(), 1, "{} returns a tuple", f.name),
            }
        }
    }
}
