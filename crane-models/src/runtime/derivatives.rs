//! Forward dynamics with its derivatives by q, q̇ and τ, from the generated inverse-dynamics
//! derivatives and one factor of M; and the derivatives of the generalized forces.
use super::error::ModelError;
use super::ldlt::{StructuredLdlt, all_finite};
use nalgebra::{DMatrix, RealField, SMatrix, SVector};
/// q̈ = M⁻¹(τ − C q̇ − G) at one state, with its derivatives by q, q̇ and τ.
#[derive(Clone, Debug, PartialEq)]
pub struct ForwardDynamicsDerivatives<Real: RealField + Copy, const N: usize> {
    /// q̈.
    pub acceleration: SVector<Real, N>,
    /// ∂q̈/∂q.
    pub by_coordinates: SMatrix<Real, N, N>,
    /// ∂q̈/∂q̇.
    pub by_velocities: SMatrix<Real, N, N>,
    /// M's factor: ∂q̈/∂τ = M⁻¹ is applied with it ([`Self::response`]) rather than formed,
    /// since most uses need it on fewer than N columns.
    pub mass_factor: StructuredLdlt<Real, N>,
}

impl<Real: RealField + Copy, const N: usize> ForwardDynamicsDerivatives<Real, N> {
    /// From q̈, M's factor and the derivatives of the inverse dynamics at that q̈:
    /// ∂q̈/∂q = −M⁻¹ ∂ID/∂q, ∂q̈/∂q̇ = −M⁻¹ ∂ID/∂q̇; an error naming the one that is not finite.
    pub fn from_inverse_dynamics_derivatives(
        acceleration: SVector<Real, N>,
        mass_factor: StructuredLdlt<Real, N>,
        by_q: &SMatrix<Real, N, N>,
        by_qd: &SMatrix<Real, N, N>,
    ) -> Result<Self, ModelError> {
        let by_coordinates = -mass_factor.solve_matrix(by_q);
        let by_velocities = -mass_factor.solve_matrix(by_qd);
        for (quantity, value) in [("∂q̈/∂q", &by_coordinates), ("∂q̈/∂q̇", &by_velocities)]
        {
            if !all_finite(value) {
                return Err(ModelError::NotFinite { quantity });
            }
        }
        Ok(ForwardDynamicsDerivatives {
            acceleration,
            by_coordinates,
            by_velocities,
            mass_factor,
        })
    }

    /// (∂q̈/∂τ) X = M⁻¹ X.
    pub fn response<const C: usize>(&self, x: &SMatrix<Real, N, C>) -> SMatrix<Real, N, C> {
        self.mass_factor.solve_matrix(x)
    }

    /// ∂q̈/∂τ = M⁻¹, formed.
    pub fn by_forces(&self) -> SMatrix<Real, N, N> {
        self.response(&SMatrix::<Real, N, N>::identity())
    }
}

/// τ(q, q̇, u) at one state with its derivatives.
#[derive(Clone, Debug, PartialEq)]
pub struct ForceDerivatives<const N: usize> {
    /// τ.
    pub forces: SVector<f64, N>,
    /// ∂τ/∂q.
    pub by_coordinates: SMatrix<f64, N, N>,
    /// ∂τ/∂q̇.
    pub by_velocities: SMatrix<f64, N, N>,
    /// ∂τ/∂u = B(q), N × m.
    pub by_inputs: DMatrix<f64>,
}

impl<const N: usize> ForwardDynamicsDerivatives<f64, N> {
    /// A = ∂f/∂x (2N × 2N) and B = ∂f/∂u (2N × m) of ẋ = f(x, u) = [q̇; q̈], x = [q; q̇],
    /// with q̈ also moved by τ(q, q̇, u) through its derivatives `forces`.
    pub fn state_space(&self, forces: &ForceDerivatives<N>) -> (DMatrix<f64>, DMatrix<f64>) {
        let by_coordinates = self.by_coordinates + self.response(&forces.by_coordinates);
        let by_velocities = self.by_velocities + self.response(&forces.by_velocities);
        let mut a = DMatrix::zeros(2 * N, 2 * N);
        for i in 0..N {
            a[(i, N + i)] = 1.0;
            for k in 0..N {
                a[(N + i, k)] = by_coordinates[(i, k)];
                a[(N + i, N + k)] = by_velocities[(i, k)];
            }
        }
        let input = &forces.by_inputs;
        let mut b = DMatrix::zeros(2 * N, input.ncols());
        for (j, column) in input.column_iter().enumerate() {
            let response = self
                .mass_factor
                .solve(&SVector::from_iterator(column.iter().copied()));
            b.view_mut((N, j), (N, 1)).copy_from(&response);
        }
        (a, b)
    }
}
