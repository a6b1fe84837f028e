//! The trait every generated model implements, [`LagrangianModel`], with the functions the
//! runtime builds on the generated ones (forward dynamics, its derivatives, linearisation).
use super::derivatives::{ForceDerivatives, ForwardDynamicsDerivatives};
use super::error::ModelError;
use super::forward::{accelerations, solve_positive_definite};
use super::info::{CoordinateInfo, InputInfo, ParameterInfo};
use super::linearization::Linearization;
use super::results::{MassCoriolisForceGravity, MassCoriolisGravity, StateJacobians};
use nalgebra::{DMatrix, DVector, RealField, SMatrix, SVector, SimdRealField};
use std::fmt;
/// A Lagrangian model with `N` generalized coordinates:
/// `M(q) q̈ + C(q, q̇) q̇ + G(q) = τ`, with C in Christoffel form (Ṁ − 2C skew-symmetric).
///
/// Every function is generic over the scalar, so `f32`, `f64`, dual numbers and SIMD lanes
/// ([`crate::batch`]) work; forward dynamics and what needs a comparison, over `RealField`.
pub trait LagrangianModel<const N: usize> {
    /// The parameter struct, generic over the scalar.
    type Params<Real: SimdRealField + Copy>: Clone + fmt::Debug + Send + Sync;

    /// Model id: the model file's stem.
    const ID: &'static str;
    /// Rust type name.
    const NAME: &'static str;
    /// One-line title.
    const TITLE: &'static str;
    /// Paper and equations the model follows.
    const SOURCE: &'static str;
    /// The coordinates, in order (`N` of them).
    const COORDINATES: &'static [CoordinateInfo];
    /// The parameters, in order.
    const PARAMETERS: &'static [ParameterInfo];
    /// The inputs u, in order.
    const INPUTS: &'static [InputInfo];
    /// Which entries of the Cholesky factor of M can be nonzero (`[i][j]`, symmetric): the
    /// structure of M with its fill-in, known when the model is generated.
    const CHOLESKY_PATTERN: [[bool; N]; N];
    /// What a view of the model draws (`[visual]` in the model file): the points of
    /// [`Self::visual_positions`], the links between them and the bodies at them.
    const VISUAL: super::visual::Scene;

    /// Parameters from a slice of their values in [`Self::PARAMETERS`] order; `None` on a
    /// length mismatch. (The generated `ParameterValues` is the same values by name, and
    /// `Params::new` builds the parameters from it.)
    fn params_from_slice<Real: SimdRealField + Copy>(values: &[Real])
    -> Option<Self::Params<Real>>;
    /// The parameters' values in [`Self::PARAMETERS`] order: the inverse of
    /// [`Self::params_from_slice`].
    fn params_to_vec<Real: SimdRealField + Copy>(params: &Self::Params<Real>) -> Vec<Real>;

    /// Mass matrix M(q), symmetric positive definite inside the domain.
    fn mass_matrix<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
    ) -> SMatrix<Real, N, N>;
    /// Coriolis/centrifugal matrix C(q, q̇) from Christoffel symbols of the first kind.
    fn coriolis_matrix<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
        qd: &SVector<Real, N>,
    ) -> SMatrix<Real, N, N>;
    /// Gravity vector G(q) = ∂V/∂q.
    fn gravity_vector<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
    ) -> SVector<Real, N>;
    /// Ṁ(q, q̇) = Σ_k ∂M/∂q_k q̇_k.
    fn mass_matrix_dot<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
        qd: &SVector<Real, N>,
    ) -> SMatrix<Real, N, N>;
    /// (M, C, G) in one pass that shares every sin, cos and subexpression: what
    /// simulation needs per step.
    fn mass_coriolis_gravity<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
        qd: &SVector<Real, N>,
    ) -> MassCoriolisGravity<Real, N>;
    /// (M, C q̇, G) in one pass: what forward dynamics needs, without forming C.
    fn mass_coriolis_force_gravity<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
        qd: &SVector<Real, N>,
    ) -> MassCoriolisForceGravity<Real, N>;
    /// ∂G/∂q = ∂²V/∂q² (symmetric), for linearisation.
    fn gravity_jacobian<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
    ) -> SMatrix<Real, N, N>;
    /// Kinetic energy T(q, q̇).
    fn kinetic_energy<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
        qd: &SVector<Real, N>,
    ) -> Real;
    /// Potential energy V(q).
    fn potential_energy<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
    ) -> Real;
    /// Inverse dynamics τ = ID(q, q̇, q̈) = M(q) q̈ + C(q, q̇) q̇ + G(q).
    fn inverse_dynamics<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
        qd: &SVector<Real, N>,
        qdd: &SVector<Real, N>,
    ) -> SVector<Real, N>;
    /// (∂ID/∂q, ∂ID/∂q̇) at any state, in one pass; row i is the derivative of τ_i.
    fn inverse_dynamics_derivatives<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
        qd: &SVector<Real, N>,
        qdd: &SVector<Real, N>,
    ) -> StateJacobians<Real, N>;

    /// B(q) = ∂τ/∂u (N × number of inputs): how the inputs enter the generalized forces.
    fn input_matrix<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
    ) -> DMatrix<Real>;
    /// τ(q, q̇, u) = B(q) u + Q(q, q̇) − ∂D/∂q̇: every generalized force but C q̇ and G (the
    /// inputs, the applied forces and dissipation); an error when u has not one value per input.
    fn generalized_forces<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
        qd: &SVector<Real, N>,
        u: &[Real],
    ) -> Result<SVector<Real, N>, ModelError>;
    /// (∂τ/∂q, ∂τ/∂q̇) of [`Self::generalized_forces`] in one pass.
    fn generalized_forces_derivatives<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
        qd: &SVector<Real, N>,
        u: &[Real],
    ) -> Result<StateJacobians<Real, N>, ModelError>;
    /// The Rayleigh dissipation function D(q, q̇) (zero for a model without one).
    fn dissipation<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
        qd: &SVector<Real, N>,
    ) -> Real;
    /// R(q) = ∂²D/∂q̇², symmetric positive semidefinite: D = ½ q̇ᵀ R q̇.
    fn damping_matrix<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
    ) -> SMatrix<Real, N, N>;

    /// The positions of the view's points ([`Self::VISUAL`]) at `q`: 3 × points, one
    /// column per point, in the model's frame.
    fn visual_positions<Real: SimdRealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
    ) -> DMatrix<Real>;

    /// The parameters with the source's values.
    fn default_params() -> Self::Params<f64> {
        let values: Vec<f64> = Self::PARAMETERS.iter().map(|p| p.default).collect();
        Self::params_from_slice(&values).expect("one default per parameter")
    }

    /// Coordinate names, in order.
    fn coordinate_names() -> [&'static str; N] {
        std::array::from_fn(|i| Self::COORDINATES[i].name)
    }

    /// Input names, in order.
    fn input_names() -> Vec<&'static str> {
        Self::INPUTS.iter().map(|i| i.name).collect()
    }

    /// Forward dynamics under the inputs: M q̈ = B(q) u + Q(q, q̇) − ∂D/∂q̇ − C q̇ − G.
    fn forward_dynamics_from_inputs<Real: RealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
        qd: &SVector<Real, N>,
        u: &[Real],
    ) -> Result<SVector<Real, N>, ModelError> {
        let tau = Self::generalized_forces(params, q, qd, u)?;
        Self::forward_dynamics(params, q, qd, &tau)
    }

    /// Checks that every coordinate of `q` is inside its domain.
    fn check_domain(q: &SVector<f64, N>) -> Result<(), ModelError> {
        for (info, &value) in Self::COORDINATES.iter().zip(q.iter()) {
            if !info.domain.contains(value) {
                return Err(ModelError::OutsideDomain {
                    coordinate: info.name,
                    value,
                    domain: if info.domain.text.is_empty() {
                        "finite"
                    } else {
                        info.domain.text
                    },
                });
            }
        }
        Ok(())
    }

    /// q̈ and its derivatives at any state: ∂q̈/∂q = −M⁻¹ ∂ID/∂q and ∂q̈/∂q̇ = −M⁻¹ ∂ID/∂q̇,
    /// both at the acceleration q̈ itself, and ∂q̈/∂τ = M⁻¹ as M's factor. Generated as one
    /// pass: (M, C q̇, G), the solve for q̈ ([`super::solve_accelerations`]), then the derivatives of
    /// the inverse dynamics at that q̈, sharing every sin, cos and subexpression.
    fn forward_dynamics_derivatives<Real: RealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
        qd: &SVector<Real, N>,
        tau: &SVector<Real, N>,
    ) -> Result<ForwardDynamicsDerivatives<Real, N>, ModelError>;

    /// The generalized forces at (q, q̇, u) with their derivatives by q, q̇ and u.
    fn generalized_forces_with_derivatives(
        params: &Self::Params<f64>,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        u: &[f64],
    ) -> Result<ForceDerivatives<N>, ModelError> {
        let forces = Self::generalized_forces(params, q, qd, u)?;
        let StateJacobians {
            by_coordinates,
            by_velocities,
        } = Self::generalized_forces_derivatives(params, q, qd, u)?;
        Ok(ForceDerivatives {
            forces,
            by_coordinates,
            by_velocities,
            by_inputs: Self::input_matrix(params, q),
        })
    }

    /// A = ∂f/∂x and B = ∂f/∂u of ẋ = f(x, u) = [q̇; q̈(q, q̇, τ(q, q̇, u))] at any
    /// (q, q̇, u), exactly, from [`Self::forward_dynamics_derivatives`] and the derivatives
    /// of the generalized forces.
    fn linearize(
        params: &Self::Params<f64>,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        u: &DVector<f64>,
    ) -> Result<Linearization, ModelError> {
        let forces = Self::generalized_forces_with_derivatives(params, q, qd, u.as_slice())?;
        let d = Self::forward_dynamics_derivatives(params, q, qd, &forces.forces)?;
        let (a, b) = d.state_space(&forces);
        Ok(Linearization {
            a,
            b,
            acceleration: DVector::from_iterator(N, d.acceleration.iter().copied()),
        })
    }

    /// Forward dynamics q̈ = M⁻¹(τ − C q̇ − G), solved by Cholesky; an error, not NaN:
    /// [`ModelError::MassMatrixNotPositiveDefinite`] when M is not finite or not positive
    /// definite, [`ModelError::NotFinite`] naming C q̇, G, τ or q̈ when one of them overflows.
    fn forward_dynamics<Real: RealField + Copy>(
        params: &Self::Params<Real>,
        q: &SVector<Real, N>,
        qd: &SVector<Real, N>,
        tau: &SVector<Real, N>,
    ) -> Result<SVector<Real, N>, ModelError> {
        let MassCoriolisForceGravity {
            mass_matrix: m,
            coriolis_force: coriolis,
            gravity_vector: g,
        } = Self::mass_coriolis_force_gravity(params, q, qd);
        let solve =
            |rhs: &SVector<Real, N>| solve_positive_definite(&m, rhs, &Self::CHOLESKY_PATTERN);
        accelerations(&m, &coriolis, &g, tau, solve)
    }
}
