//! Simulation of the generated crane models, closed by the papers' controllers.
//!
//! A scenario flows through these stages, each a module:
//!
//! - [`scenario`]: a scenario file (TOML) in, a checked [`scenario::Scenario`] out, or a
//!   diagnostic naming file, line and column;
//! - [`simulate`]: a model, a [`simulate::Setup`] and a [`controller::Controller`] in, a
//!   [`simulate::Trajectory`] out, integrated by [`integrate`];
//! - [`metrics`]: a trajectory in, the summary and the values of the paper's claims out;
//! - [`report`]: a trajectory and its summary in, CSV, JSON and SVG plots out;
//! - [`view`]: the same in, one self-contained HTML page out: the crane in 3D, played back
//!   with its plots and claims.
//!
//! [`sweep`] runs a scenario many times over drawn or gridded values, one row per run.
//!
//! The control laws of the papers are in [`laws`], one module per paper, behind the one
//! [`controller::Controller`] trait; [`riccati`] solves the Riccati equation of the LQR designs.

pub mod controller;
pub mod integrate;
pub mod laws;
pub mod metrics;
pub mod report;
pub mod riccati;
pub mod scenario;
pub mod simulate;
pub mod sweep;
pub mod view;
