//! The structured, square-root-free factorisation M = L D Lᵀ of the mass matrix: only the
//! entries of L that M's structure (with its fill-in, found by the generator) allows, per
//! state or per SIMD lane.
use super::codegen::zeros;
use nalgebra::{RealField, SMatrix, SVector, SimdRealField};
/// The Cholesky factorisation M = L D Lᵀ of a symmetric positive definite M with a known
/// structure, computed once and applied to any number of right-hand sides. Generic over
/// SIMD lanes too: [`Self::factor`] factors one M per lane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StructuredLdlt<Real: SimdRealField + Copy, const N: usize> {
    /// U = Lᵀ above its unit diagonal, so the sums over k run down contiguous columns.
    pub(crate) u: SMatrix<Real, N, N>,
    /// 1 / d_j for the diagonal D, so each pivot costs one division.
    pub(crate) inverse_diagonal: SVector<Real, N>,
}

impl<Real: RealField + Copy, const N: usize> StructuredLdlt<Real, N> {
    /// Factors `m`, computing only the entries `pattern` allows; `None` when a pivot is not
    /// positive (or NaN).
    #[inline(always)]
    pub fn new(m: &SMatrix<Real, N, N>, pattern: &[[bool; N]; N]) -> Option<Self> {
        let (factor, positive) = Self::factor(m, pattern);
        positive.then_some(factor)
    }
}

impl<Real: SimdRealField + Copy, const N: usize> StructuredLdlt<Real, N> {
    /// Factors `m` in every lane, computing only the entries `pattern` allows, with a mask of
    /// the lanes whose pivots were all positive (NaN is not). A failed lane goes on with
    /// pivot 1, so the other lanes are unaffected and nothing traps; its factor means nothing.
    ///
    /// The factor is square-root free, M = L D Lᵀ with L unit lower triangular: the pivots
    /// form a chain in which each waits for the one before, and a square root on that chain
    /// costs as much again as the division.
    #[inline(always)]
    pub fn factor(m: &SMatrix<Real, N, N>, pattern: &[[bool; N]; N]) -> (Self, Real::SimdBool) {
        // entries outside the pattern stay exactly zero and are never summed over
        let mut u = zeros::<Real, N, N>();
        let mut inverse_diagonal = zeros::<Real, N, 1>();
        let zero = Real::zero();
        let one = Real::one();
        let mut positive = one.simd_gt(zero);
        let mut pivots = zeros::<Real, N, 1>();
        for j in 0..N {
            let mut pivot = m[(j, j)];
            for k in 0..j {
                pivot -= u[(k, j)] * u[(k, j)] * pivots[k];
            }
            // NaN compares false, so it is refused with every pivot that is not positive
            let this = pivot.simd_gt(zero);
            positive = positive & this;
            let pivot = pivot.select(this, one);
            pivots[j] = pivot;
            let inverse = one / pivot;
            inverse_diagonal[j] = inverse;
            for i in j + 1..N {
                if !pattern[i][j] {
                    continue;
                }
                let mut s = m[(i, j)];
                for k in 0..j {
                    s -= u[(k, i)] * u[(k, j)] * pivots[k];
                }
                u[(j, i)] = s * inverse;
            }
        }
        (
            StructuredLdlt {
                u,
                inverse_diagonal,
            },
            positive,
        )
    }

    /// x with M x = b.
    #[inline(always)]
    pub fn solve(&self, b: &SVector<Real, N>) -> SVector<Real, N> {
        let (u, inverse_diagonal) = (&self.u, &self.inverse_diagonal);
        // L y = b, D z = y, then Lᵀ x = z
        let mut x = *b;
        for i in 0..N {
            for k in 0..i {
                let t = u[(k, i)] * x[k];
                x[i] -= t;
            }
        }
        for i in 0..N {
            x[i] *= inverse_diagonal[i];
        }
        for i in (0..N).rev() {
            for k in i + 1..N {
                let t = u[(i, k)] * x[k];
                x[i] -= t;
            }
        }
        x
    }

    /// X with M X = B, column by column. A column of zeros stays zero without a solve:
    /// the derivatives of the inverse dynamics by a cyclic coordinate (a trolley's position)
    /// or by its velocity are such columns, often half of them.
    #[inline(always)]
    pub fn solve_matrix<const C: usize>(&self, b: &SMatrix<Real, N, C>) -> SMatrix<Real, N, C> {
        let (u, inverse_diagonal) = (&self.u, &self.inverse_diagonal);
        let mut x = *b;
        let zero = Real::zero();
        for c in 0..C {
            if (0..N).all(|i| x[(i, c)] == zero) {
                continue;
            }
            for i in 0..N {
                for k in 0..i {
                    let t = u[(k, i)] * x[(k, c)];
                    x[(i, c)] -= t;
                }
            }
            for i in 0..N {
                x[(i, c)] *= inverse_diagonal[i];
            }
            for i in (0..N).rev() {
                for k in i + 1..N {
                    let t = u[(i, k)] * x[(k, c)];
                    x[(i, c)] -= t;
                }
            }
        }
        x
    }
}

/// Whether every entry is finite (neither infinite nor NaN).
pub(crate) fn all_finite<Real: RealField + Copy, const R: usize, const C: usize>(
    value: &SMatrix<Real, R, C>,
) -> bool {
    value.iter().all(|x| x.is_finite())
}
