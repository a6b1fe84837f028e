//! `crane_lagrange._native`: the generated crane models as a Python extension module. In,
//! NumPy arrays of states; out, NumPy arrays of M, C, G, their derivatives and the dynamics,
//! computed by the same monomorphised Rust the `crane` CLI runs, over all cores, with the
//! Python lock released.
//!
//! - [`description`]: what a model is (coordinates, parameters, inputs), for either kind;
//! - [`quantity`]: the table of what can be evaluated, and one state's evaluation;
//! - [`engine`]: a model bound to its parameters, over a batch of states;
//! - [`tapes`]: a model file run through the pipeline in-process, its functions as tapes
//!   evaluated without a compiler (`Model.from_file`);
//! - [`model`]: the `Model` class, its argument checks and the arrays it returns;
//! - [`runs`]: scenario runs and optimal-control problems, as `crane simulate` and
//!   `crane optimize` run them;
//! - [`sweeps`]: sweeps of scenario runs, as `crane sweep` runs them.

mod description;
mod engine;
mod model;
mod quantity;
mod runs;
mod sweeps;
mod tapes;

use pyo3::prelude::*;

/// The id of every model, in order.
#[pyfunction]
fn models() -> Vec<&'static str> {
    crane_models::generated::MODELS
        .iter()
        .map(|m| m.id())
        .collect()
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<model::Model>()?;
    m.add("CraneError", m.py().get_type::<model::CraneError>())?;
    m.add_function(wrap_pyfunction!(models, m)?)?;
    m.add_function(wrap_pyfunction!(runs::simulate, m)?)?;
    m.add_function(wrap_pyfunction!(runs::optimize, m)?)?;
    m.add_function(wrap_pyfunction!(sweeps::sweep, m)?)?;
    m.add_function(wrap_pyfunction!(sweeps::sweep_runs, m)?)?;
    Ok(())
}
