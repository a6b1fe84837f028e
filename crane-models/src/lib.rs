//! Generated Euler–Lagrange models of cranes, and the runtime around them.
//!
//! Every model in `models/` becomes a module in [`generated`] implementing
//! [`runtime::LagrangianModel`]; [`generated::MODELS`] lists them all behind the
//! object-safe [`runtime::Model`].
//!
//! The files in `src/generated/` are written by `cargo run --release -p build-tools -- generate`
//! and must not be edited by hand.

// Generated code names the runtime as `::crane_models::runtime`, the same inside this crate
// and in crates that expand `crane_derive::model!`.
extern crate self as crane_models;

pub mod batch;
pub mod equilibrium;
#[rustfmt::skip] // generated files are formatted by the generator, byte for byte
pub mod generated;
pub mod runtime;

pub use runtime::{LagrangianModel, Model, ModelError, ModelVisitor};
