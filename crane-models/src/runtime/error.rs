//! Why a state or an evaluation was refused.
use std::fmt;
/// Why a state or an evaluation was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum ModelError {
    /// A coordinate is outside its domain (or not finite).
    OutsideDomain {
        /// Coordinate name.
        coordinate: &'static str,
        /// Its value.
        value: f64,
        /// The domain as written.
        domain: &'static str,
    },
    /// M(q) is not positive definite (its Cholesky factorisation fails) or not finite at
    /// this state, so q̈ is undefined.
    MassMatrixNotPositiveDefinite,
    /// A quantity other than M is infinite or NaN at this state, typically an overflow from
    /// huge velocities, parameters or forces, so q̈ is undefined.
    NotFinite {
        /// The quantity, as written in the equations: `"C q̇"`, `"G"`, `"τ"`, `"τ − C q̇ − G"`
        /// (each term finite, their sum not) or `"q̈"` (the solve with M overflows).
        quantity: &'static str,
    },
    /// A slice had the wrong length.
    WrongLength {
        /// What was given.
        what: &'static str,
        /// Expected length.
        expected: usize,
        /// Given length.
        found: usize,
    },
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::OutsideDomain {
                coordinate,
                value,
                domain,
            } => {
                write!(
                    f,
                    "coordinate `{coordinate}` = {value} is outside its domain `{domain}`"
                )
            }
            ModelError::MassMatrixNotPositiveDefinite => {
                write!(f, "the mass matrix is not positive definite at this state")
            }
            ModelError::NotFinite { quantity } => {
                write!(
                    f,
                    "{quantity} is not finite (overflow or NaN) at this state"
                )
            }
            ModelError::WrongLength {
                what,
                expected,
                found,
            } => {
                write!(f, "expected {expected} values for {what}, found {found}")
            }
        }
    }
}

impl std::error::Error for ModelError {}
