//! What the generated functions with more than one output return: named fields, so a caller
//! cannot mistake C for Ṁ or ∂/∂q for ∂/∂q̇ by the position of a tuple element.

use nalgebra::{SMatrix, SVector};

/// M, C and G at one state, computed in one pass that shares every sin, cos and
/// subexpression.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MassCoriolisGravity<Real, const N: usize> {
    /// M(q).
    pub mass_matrix: SMatrix<Real, N, N>,
    /// C(q, q̇), Christoffel form.
    pub coriolis_matrix: SMatrix<Real, N, N>,
    /// G(q).
    pub gravity_vector: SVector<Real, N>,
}

/// M, C q̇ and G at one state, in one pass, without forming C: what forward dynamics needs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MassCoriolisForceGravity<Real, const N: usize> {
    /// M(q).
    pub mass_matrix: SMatrix<Real, N, N>,
    /// C(q, q̇) q̇.
    pub coriolis_force: SVector<Real, N>,
    /// G(q).
    pub gravity_vector: SVector<Real, N>,
}

/// The Jacobians of a vector function of the state (the inverse dynamics, or the
/// generalized forces) by q and by q̇: row i is the derivative of entry i.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StateJacobians<Real, const N: usize> {
    /// ∂/∂q.
    pub by_coordinates: SMatrix<Real, N, N>,
    /// ∂/∂q̇.
    pub by_velocities: SMatrix<Real, N, N>,
}
