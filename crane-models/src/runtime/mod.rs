//! The runtime every generated model plugs into, one concern per file: the trait
//! ([`LagrangianModel`]), its metadata, its errors, forward dynamics and its derivatives,
//! the structured LDLᵀ factor of M, linearisation, the state x = (q, q̇), and the type-erased view ([`Model`]);
//! `codegen` holds what only generated code calls; [`visual`] what a view of a model draws.

mod codegen;
mod derivatives;
mod erased;
mod error;
mod forward;
mod info;
mod ldlt;
mod linearization;
mod model;
mod results;
mod state;
pub mod visual;

pub use codegen::{lit, reciprocal_root_of_squares, root_of_squares, zeros};
pub use derivatives::{ForceDerivatives, ForwardDynamicsDerivatives};
pub use erased::{Erased, Evaluation, ForceEvaluation, Model, ModelVisitor};
pub use error::{ModelError, require_finite};
#[doc(hidden)]
pub use forward::solve_accelerations;
pub use forward::solve_positive_definite;
pub use info::{CoordinateInfo, InputInfo, Interval, ParameterInfo};
pub use ldlt::StructuredLdlt;
pub use linearization::Linearization;
pub use model::LagrangianModel;
pub use results::{MassCoriolisForceGravity, MassCoriolisGravity, StateJacobians};
pub use state::State;

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{SMatrix, SVector};

    /// A banded SPD matrix with the pattern of its factor, against nalgebra's Cholesky.
    #[test]
    fn the_structured_solve_agrees_with_a_general_one() {
        let m = SMatrix::<f64, 5, 5>::from_fn(|i, j| match i.abs_diff(j) {
            0 => 4.0 + i as f64,
            1 => -1.0 + 0.1 * (i + j) as f64,
            _ => 0.0,
        });
        let b = SVector::<f64, 5>::from_fn(|i, _| 1.0 - 0.3 * i as f64);
        // a tridiagonal matrix factors without fill-in
        let pattern: [[bool; 5]; 5] =
            std::array::from_fn(|i| std::array::from_fn(|j| i.abs_diff(j) <= 1));
        let ours = solve_positive_definite(&m, &b, &pattern).unwrap();
        let general = nalgebra::Cholesky::new(m).unwrap().solve(&b);
        assert!((ours - general).amax() < 1e-14, "{ours} vs {general}");
        assert!((m * ours - b).amax() < 1e-14);
        // a full pattern gives the same answer
        let full = [[true; 5]; 5];
        assert!((solve_positive_definite(&m, &b, &full).unwrap() - general).amax() < 1e-14);
        // one factor solves a matrix right-hand side column by column: M⁻¹ M = I
        let factor = StructuredLdlt::new(&m, &pattern).unwrap();
        let identity = factor.solve_matrix(&m);
        assert!(
            (identity - SMatrix::<f64, 5, 5>::identity()).amax() < 1e-13,
            "{identity}"
        );
    }

    #[test]
    fn the_structured_solve_refuses_what_is_not_positive_definite() {
        let full = [[true; 2]; 2];
        let b = SVector::<f64, 2>::from([1.0, 1.0]);
        let indefinite = SMatrix::<f64, 2, 2>::new(1.0, 2.0, 2.0, 1.0);
        assert!(solve_positive_definite(&indefinite, &b, &full).is_none());
        let singular = SMatrix::<f64, 2, 2>::new(1.0, 1.0, 1.0, 1.0);
        assert!(solve_positive_definite(&singular, &b, &full).is_none());
        let nan = SMatrix::<f64, 2, 2>::new(f64::NAN, 0.0, 0.0, 1.0);
        assert!(solve_positive_definite(&nan, &b, &full).is_none());
    }
}
