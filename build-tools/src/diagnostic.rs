//! Errors about a model file: the workspace's one [`Diagnostic`] type, from
//! `crane-diagnostics`, shared with the scenario reader.

pub use crane_diagnostics::{Diagnostic, Span, closest};
