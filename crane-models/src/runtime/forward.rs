//! Forward dynamics from M, C q̇ and G: q̈ = M⁻¹(τ − C q̇ − G), an error naming what is not
//! finite instead of NaN.
use super::error::ModelError;
use super::ldlt::{StructuredLdlt, all_finite};
use nalgebra::{RealField, SMatrix, SVector};
/// q̈ = M⁻¹(τ − C q̇ − G) from M, C q̇ and G, refusing what is not finite by name; `solve`
/// is M⁻¹ applied to a vector, `None` where M is not positive definite.
pub(crate) fn accelerations<Real: RealField + Copy, const N: usize>(
    m: &SMatrix<Real, N, N>,
    coriolis: &SVector<Real, N>,
    g: &SVector<Real, N>,
    tau: &SVector<Real, N>,
    solve: impl FnOnce(&SVector<Real, N>) -> Option<SVector<Real, N>>,
) -> Result<SVector<Real, N>, ModelError> {
    if !all_finite(m) {
        return Err(ModelError::MassMatrixNotPositiveDefinite);
    }
    for (quantity, value) in [("C q̇", coriolis), ("G", g), ("τ", tau)] {
        if !all_finite(value) {
            return Err(ModelError::NotFinite { quantity });
        }
    }
    let rhs = tau - coriolis - g;
    if !all_finite(&rhs) {
        return Err(ModelError::NotFinite {
            quantity: "τ − C q̇ − G",
        });
    }
    let qdd = solve(&rhs).ok_or(ModelError::MassMatrixNotPositiveDefinite)?;
    if all_finite(&qdd) {
        Ok(qdd)
    } else {
        Err(ModelError::NotFinite { quantity: "q̈" })
    }
}

/// q̈ = M⁻¹(τ − C q̇ − G) with M's factor, for generated forward dynamics that goes on to
/// its derivatives: the errors of [`super::LagrangianModel::forward_dynamics`].
#[inline(always)]
#[allow(clippy::type_complexity)]
pub fn solve_accelerations<Real: RealField + Copy, const N: usize>(
    m: &SMatrix<Real, N, N>,
    coriolis: &SVector<Real, N>,
    g: &SVector<Real, N>,
    tau: &SVector<Real, N>,
    pattern: &[[bool; N]; N],
) -> Result<(SVector<Real, N>, StructuredLdlt<Real, N>), ModelError> {
    // one factorisation serves q̈ and the matrix right-hand sides of its derivatives
    let factor = StructuredLdlt::new(m, pattern);
    let solve = |rhs: &SVector<Real, N>| factor.as_ref().map(|l| l.solve(rhs));
    let acceleration = accelerations(m, coriolis, g, tau, solve)?;
    let factor = factor.ok_or(ModelError::MassMatrixNotPositiveDefinite)?;
    Ok((acceleration, factor))
}

/// x with M x = b for a symmetric positive definite M, by a Cholesky factorisation that
/// computes only the entries of the factor `pattern` allows (M's structure with its
/// fill-in): `None` when a pivot is not positive. Written out here because the factor's
/// zeros are known per model and N is fixed, which a general factorisation cannot use.
#[inline(always)]
pub fn solve_positive_definite<Real: RealField + Copy, const N: usize>(
    m: &SMatrix<Real, N, N>,
    b: &SVector<Real, N>,
    pattern: &[[bool; N]; N],
) -> Option<SVector<Real, N>> {
    StructuredLdlt::new(m, pattern).map(|factor| factor.solve(b))
}
