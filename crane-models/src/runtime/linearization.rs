//! The linearisation ẋ = A x + B u of a model at one state, and its controllability.
use nalgebra::{DMatrix, DVector};
/// The linearisation of ẋ = f(x, u), x = [q; q̇], at one state.
#[derive(Clone, Debug, PartialEq)]
pub struct Linearization {
    /// A = ∂f/∂x (2N × 2N).
    pub a: DMatrix<f64>,
    /// B = ∂f/∂u (2N × number of inputs).
    pub b: DMatrix<f64>,
    /// q̈ at the point; zero (to rounding) at an equilibrium with q̇ = 0.
    pub acceleration: DVector<f64>,
}

impl Linearization {
    /// Rank of the controllability matrix [B, AB, …, A^(2N−1) B], by SVD with a tolerance
    /// relative to its largest singular value; 0 when A or B is not finite.
    ///
    /// Each block is normalised before the next is formed from it, and A is first scaled
    /// by a power of two (exact, and no change of any block's direction), so no power of A
    /// can overflow however large its entries are.
    pub fn controllability_rank(&self) -> usize {
        let finite = |m: &DMatrix<f64>| m.iter().all(|x| x.is_finite());
        if !finite(&self.a) || !finite(&self.b) {
            return 0;
        }
        let largest = self.a.amax();
        let a = if largest > 0.0 {
            &self.a * 2f64.powi(-(largest.log2().floor() as i32))
        } else {
            self.a.clone()
        };
        let n = a.nrows();
        let mut blocks = Vec::with_capacity(n);
        let mut block = self.b.clone();
        for _ in 0..n {
            // each block is scaled to unit norm so fast and slow modes weigh alike
            let norm = block.norm();
            if norm > 0.0 {
                block /= norm;
            }
            let next = &a * &block;
            blocks.push(block);
            block = next;
        }
        let columns: Vec<_> = blocks
            .iter()
            .flat_map(|b| b.column_iter().map(|c| c.into_owned()))
            .collect();
        if columns.is_empty() {
            return 0;
        }
        let controllability = DMatrix::from_columns(&columns);
        let svd = controllability.svd(false, false);
        let largest = svd.singular_values.max();
        svd.singular_values
            .iter()
            .filter(|&&s| s > 1e-9 * largest)
            .count()
    }
}
