//! Scenario runs and optimal-control problems: in, a file's path, or a table (as JSON text)
//! read as that file would be; out, the trajectory as NumPy arrays and the summary as JSON
//! text, what `crane simulate` and `crane optimize` write.
//!
//! The work runs with the Python lock released. A run that ends early is not an error: its
//! trajectory up to then is returned and its summary says why, as the CLI writes it.

use crate::model::CraneError;
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

fn error(message: impl Into<String>) -> PyErr {
    CraneError::new_err(message.into())
}

/// The TOML text of a table given as JSON text, for the readers of scenario and problem files.
pub(crate) fn toml_text(json: &str, what: &str) -> PyResult<String> {
    let value: serde_json::Value =
        serde_json::from_str(json).map_err(|e| error(format!("the {what} is not a table: {e}")))?;
    if !value.is_object() {
        return Err(error(format!(
            "the {what} must be a table (a dict), not {value}"
        )));
    }
    toml::to_string(&value).map_err(|e| error(format!("the {what} cannot be written as TOML: {e}")))
}

fn rows<'py>(
    py: Python<'py>,
    rows: &[Vec<f64>],
    columns: usize,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let flat: Vec<f64> = rows.iter().flatten().copied().collect();
    let array = Array2::from_shape_vec((rows.len(), columns), flat)
        .map_err(|e| error(format!("internal shape error: {e}")))?;
    Ok(array.into_pyarray(py))
}

/// `source` is a path when `table` is None, else the name shown in diagnostics of the table
/// `table` (JSON text). Returns (arrays by name, the summary's JSON text).
#[pyfunction]
#[pyo3(signature = (source, table = None))]
pub fn simulate<'py>(
    py: Python<'py>,
    source: &str,
    table: Option<&str>,
) -> PyResult<(Bound<'py, PyDict>, String)> {
    let scenario = match table {
        None => crane_sim::scenario::read_scenario(std::path::Path::new(source)).map_err(error)?,
        Some(json) => crane_sim::scenario::parse_scenario(source, &toml_text(json, "scenario")?)
            .map_err(|d| error(d.to_string()))?,
    };
    let (trajectory, summary) = py
        .detach(|| -> Result<_, String> {
            let mut controller = scenario
                .law()
                .map_err(|why| format!("{}: {why}", scenario.path))?;
            let trajectory = crane_sim::simulate::simulate(
                scenario.model.id(),
                &scenario.setup,
                controller.as_mut(),
                &mut |_| {},
            )
            .ok_or_else(|| format!("no model `{}`", scenario.model.id()))?;
            let summary = crane_sim::metrics::summary(&scenario, &trajectory);
            let json = serde_json::to_string(&summary).map_err(|e| e.to_string())?;
            Ok((trajectory, json))
        })
        .map_err(error)?;
    let n = scenario.model.coordinates().len();
    let m = trajectory.u.first().map_or(0, Vec::len);
    let out = PyDict::new(py);
    out.set_item("t", PyArray1::from_slice(py, &trajectory.t))?;
    out.set_item("q", rows(py, &trajectory.q, n)?)?;
    out.set_item("qd", rows(py, &trajectory.qd, n)?)?;
    out.set_item("u", rows(py, &trajectory.u, m)?)?;
    out.set_item("forces", rows(py, &trajectory.forces, n)?)?;
    out.set_item("energy", PyArray1::from_slice(py, &trajectory.energy))?;
    out.set_item(
        "kinetic_energy",
        PyArray1::from_slice(py, &trajectory.kinetic),
    )?;
    Ok((out, summary))
}

/// As [`simulate`], for an optimal-control problem: (the optimum's arrays, its summary).
#[pyfunction]
#[pyo3(signature = (source, table = None))]
pub fn optimize<'py>(
    py: Python<'py>,
    source: &str,
    table: Option<&str>,
) -> PyResult<(Bound<'py, PyDict>, String)> {
    let problem = match table {
        None => crane_ocp::read_problem(std::path::Path::new(source)).map_err(error)?,
        Some(json) => crane_ocp::parse_problem(source, &toml_text(json, "problem")?)
            .map_err(|d| error(d.to_string()))?,
    };
    let solution = py.detach(|| crane_ocp::optimize(&problem)).map_err(error)?;
    let outcome = &solution.outcome;
    let summary = serde_json::json!({
        "problem": problem.path,
        "model": problem.model.id(),
        "status": format!("{:?}", outcome.status),
        "converged": solution.converged(),
        "cost": outcome.cost,
        "duration": solution.t.last(),
        "iterations": outcome.iterations,
        "qp_iterations": outcome.qp_iterations,
        "seconds": outcome.seconds,
        "kkt": outcome.kkt,
    });
    let n = problem.model.coordinates().len();
    let m = problem.model.inputs().len();
    let out = PyDict::new(py);
    out.set_item("t", PyArray1::from_slice(py, &solution.t))?;
    out.set_item("q", rows(py, &solution.q, n)?)?;
    out.set_item("qd", rows(py, &solution.qd, n)?)?;
    out.set_item("u", rows(py, &solution.u, m)?)?;
    Ok((out, summary.to_string()))
}
