//! What only generated code calls: literals, zero matrices and the functions of the model
//! language that are not methods of `SimdRealField`. Hidden from the documentation, kept
//! public because `crane_derive::model!` expands generated code in other crates.
use nalgebra::{SMatrix, SimdRealField};
#[doc(hidden)]
/// An `f64` constant as the scalar type (exact for `f64`, the real part for duals).
#[inline(always)]
pub fn lit<Real: SimdRealField>(value: f64) -> Real {
    nalgebra::convert(value)
}

/// √max(x, 0): the value of the model language's `norm` and of `sqrt` of a sum of squares,
/// which rounding can leave slightly below zero.
#[doc(hidden)]
#[inline(always)]
pub fn root_of_squares<Real: SimdRealField + Copy>(x: Real) -> Real {
    x.simd_max(Real::zero()).simd_sqrt()
}

/// 1/√x for x > 0 and 0 otherwise: the derivative factor of [`root_of_squares`], so that
/// the derivative of a norm is the subgradient 0 where the vector vanishes instead of NaN.
#[doc(hidden)]
#[inline(always)]
pub fn reciprocal_root_of_squares<Real: SimdRealField + Copy>(x: Real) -> Real {
    let positive = x.simd_gt(Real::zero());
    // the reciprocal of a lane that is not positive is discarded, whatever it is
    let safe = x.select(positive, Real::one());
    (Real::one() / safe.simd_sqrt()).select(positive, Real::zero())
}

/// A matrix of zeros, built as an array: nalgebra's `zeros()` fills through an iterator,
/// which the compiler reduces to plain stores for `f64` but not for SIMD lanes, where it
/// costs a stack round trip per entry.
#[doc(hidden)]
#[inline(always)]
pub fn zeros<Real: SimdRealField + Copy, const R: usize, const C: usize>() -> SMatrix<Real, R, C> {
    SMatrix::from_data(nalgebra::ArrayStorage([[Real::zero(); R]; C]))
}
