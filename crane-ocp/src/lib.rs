//! Optimal control of the generated models.
//!
//! A problem flows through four stages, each a module:
//!
//! - [`problem`]: a problem file (TOML) in, a checked [`problem::Problem`] out, or a
//!   diagnostic naming file, line and column;
//! - [`transcription`]: a problem in, the multiple-shooting program [`transcription::Nlp`] out,
//!   its intervals stepped by [`discrete`];
//! - [`sqp`]: a program in, a KKT point with its residuals out, each QP solved by Clarabel;
//! - [`solution`]: a program and that point in, the trajectory on the time grid out;
//! - [`predictive`]: a problem and each sample's measured state in, the first input of the
//!   plan out (receding-horizon control, warm-started by the shifted plan).

pub mod discrete;
pub mod predictive;
pub mod problem;
pub mod solution;
pub mod sqp;
pub mod transcription;

pub use predictive::RecedingHorizon;
pub use problem::{Predictive, Problem, parse_problem, read_predictive, read_problem};
pub use solution::{Solution, optimize};
