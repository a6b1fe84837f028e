//! Sweeps: in, a sweep file's path, or a table (as JSON text) read as that file would be, and
//! the runs to make; out, the table's columns as Python lists (None where a run gives no value)
//! with each column's name, kind and meaning, the JSON text `crane sweep` writes beside its
//! table, and the markdown section of the runs. The runs go on all cores (or `jobs` threads)
//! with the Python lock released.

use crate::model::CraneError;
use crane_sim::sweep::plan::{self, Shard};
use crane_sim::sweep::read::Sweep;
use crane_sim::sweep::record::Cell;
use pyo3::prelude::*;
use pyo3::types::PyList;

fn error(message: impl Into<String>) -> PyErr {
    CraneError::new_err(message.into())
}

fn read(source: &str, table: Option<&str>) -> PyResult<Sweep> {
    match table {
        None => crane_sim::sweep::read::read_sweep(std::path::Path::new(source)).map_err(error),
        Some(json) => {
            crane_sim::sweep::read::parse_sweep(source, &crate::runs::toml_text(json, "sweep")?)
                .map_err(|d| error(d.to_string()))
        }
    }
}

/// The number of runs of the sweep at `source` (or in `table`).
#[pyfunction]
#[pyo3(signature = (source, table = None))]
pub fn sweep_runs(source: &str, table: Option<&str>) -> PyResult<usize> {
    Ok(plan::run_count(&read(source, table)?))
}

/// The columns (name, kind, doc, values) of runs `start..end` of the sweep (or of part
/// `shard` = (i, n)), its description's JSON text and its markdown section.
#[pyfunction]
#[pyo3(signature = (source, table = None, start = None, end = None, shard = None, jobs = None))]
#[allow(clippy::type_complexity)]
pub fn sweep<'py>(
    py: Python<'py>,
    source: &str,
    table: Option<&str>,
    start: Option<usize>,
    end: Option<usize>,
    shard: Option<(usize, usize)>,
    jobs: Option<usize>,
) -> PyResult<(
    Vec<(String, String, String, Bound<'py, PyList>)>,
    String,
    String,
)> {
    let sweep = read(source, table)?;
    if jobs == Some(0) {
        return Err(error("jobs must be 1 or more (None: one per core)"));
    }
    let total = plan::run_count(&sweep);
    let runs = match shard {
        Some((i, n)) => Shard::new(i, n).map_err(error)?.runs(total),
        None => start.unwrap_or(0)..end.unwrap_or(total),
    };
    let result = py
        .detach(|| crane_sim::sweep::run::run(&sweep, runs.clone(), jobs, &|| {}))
        .map_err(error)?;
    let description = crane_sim::sweep::report::description(&sweep, runs, &result);
    let markdown = crane_sim::sweep::report::markdown_section(&sweep, &result);
    let mut columns = Vec::with_capacity(result.columns.len());
    for (k, column) in result.columns.iter().enumerate() {
        let values = PyList::empty(py);
        for row in &result.rows {
            match &row[k] {
                Cell::Integer(v) => values.append(*v)?,
                Cell::Number(v) => values.append(*v)?,
                Cell::Flag(v) => values.append(*v)?,
                Cell::Text(v) => values.append(v.as_deref())?,
            }
        }
        let kind = serde_json::to_value(column.kind)
            .ok()
            .and_then(|v| v.as_str().map(str::to_owned))
            .unwrap_or_default();
        columns.push((column.name.clone(), kind, column.doc.clone(), values));
    }
    Ok((columns, description.to_string(), markdown))
}
