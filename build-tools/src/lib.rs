//! The crane-lagrange pipeline: model file → Euler–Lagrange M, C, G → Rust source.
//!
//! ```text
//! parse ──▶ expand ──▶ derive ──▶ simplify ──▶ emit
//! ```
//!
//! - [`parse`]: TOML text → validated model with parsed expressions;
//! - [`expand`]: model → scalar T(q, q̇) and V(q) in normal form ([`symbolic`]);
//! - [`derive`](mod@derive): T, V → M, C (Christoffel), G, Ṁ;
//! - [`simplify`]: polynomials → factored straight-line program with shared subexpressions;
//! - [`emit`]: program → formatted Rust (or C, or an FMU);
//! - [`tape`]: program → register instructions run at run time, the emit stage's
//!   alternative for a model evaluated without a compiler.
//!
//! [`generate`] runs them all.

pub mod builtins;
pub mod derive;
pub mod diagnostic;
pub mod emit;
pub mod expand;
pub mod functions;
pub mod generate;
pub mod names;
pub mod parse;
pub mod simplify;
pub mod symbolic;
pub mod tape;

pub use diagnostic::Diagnostic;
pub use generate::{Generated, generate_all, generate_model};
