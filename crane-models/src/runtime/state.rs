//! The state x = (q, q̇) of a model, shared by the integrators and the discrete-time view
//! of optimal control.

use nalgebra::SVector;

/// The state x = (q, q̇) of a mechanical system with `N` coordinates; also its time derivative
/// ẋ = (q̇, q̈), which has the same shape.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State<const N: usize> {
    /// Coordinates q (or, as a derivative, velocities).
    pub q: SVector<f64, N>,
    /// Velocities q̇ (or, as a derivative, accelerations).
    pub qd: SVector<f64, N>,
}

impl<const N: usize> State<N> {
    /// The state (q, q̇).
    pub fn new(q: SVector<f64, N>, qd: SVector<f64, N>) -> Self {
        State { q, qd }
    }

    /// self + h · k.
    #[inline(always)]
    pub fn add_scaled(&self, h: f64, k: &State<N>) -> State<N> {
        State {
            q: self.q + k.q * h,
            qd: self.qd + k.qd * h,
        }
    }

    /// self + Σ hᵢ kᵢ, one pass over the components (a zero hᵢ skips its term).
    #[inline(always)]
    pub fn combine<const K: usize>(&self, terms: [(f64, &State<N>); K]) -> State<N> {
        let mut out = *self;
        for (h, k) in terms {
            if h != 0.0 {
                out.q.axpy(h, &k.q, 1.0);
                out.qd.axpy(h, &k.qd, 1.0);
            }
        }
        out
    }

    /// q then q̇, component by component.
    pub fn components(&self) -> impl Iterator<Item = f64> + '_ {
        self.q.iter().chain(self.qd.iter()).copied()
    }

    /// Whether no component is NaN or infinite.
    pub fn all_finite(&self) -> bool {
        self.components().all(f64::is_finite)
    }
}
