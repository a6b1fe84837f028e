//! A sweep's table in the forms people read: in, a [`Table`] and its [`Sweep`]; out, CSV text,
//! the statistics of every column, the JSON that describes the table, and a markdown section
//! (what varied, and how each result spread over the runs). Parquet, a binary form, is written
//! by the `crane sweep` command.

use super::plan;
use super::read::Sweep;
use super::record::{Cell, CellKind};
use super::run::Table;
use std::ops::Range;

/// The CSV text of `table`: a header of column names, one line per run; an empty field where
/// a run gives no value. Numbers are written so that they read back to the same f64.
pub fn csv(table: &Table) -> Result<String, String> {
    let mut writer = csv::Writer::from_writer(Vec::new());
    let fail = |e: csv::Error| format!("cannot write the sweep's CSV: {e}");
    writer
        .write_record(table.columns.iter().map(|c| c.name.as_str()))
        .map_err(fail)?;
    for row in &table.rows {
        writer
            .write_record(row.iter().map(cell_text))
            .map_err(fail)?;
    }
    let bytes = writer
        .into_inner()
        .map_err(|e| format!("cannot write the sweep's CSV: {e}"))?;
    String::from_utf8(bytes).map_err(|e| format!("the sweep's CSV is not UTF-8: {e}"))
}

fn cell_text(cell: &Cell) -> String {
    match cell {
        Cell::Integer(Some(v)) => v.to_string(),
        // Debug, not Display: the shortest text that reads back exactly, with an exponent
        // for very large and very small numbers
        Cell::Number(Some(v)) => format!("{v:?}"),
        Cell::Flag(Some(v)) => v.to_string(),
        Cell::Text(Some(v)) => v.clone(),
        _ => String::new(),
    }
}

/// How one column's values spread over the runs.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
#[serde(untagged)]
pub enum Statistics {
    /// Of a column of numbers: over the runs that give a value.
    Numbers {
        /// Runs with a value.
        count: usize,
        /// Smallest.
        min: Option<f64>,
        /// 5th percentile (linear interpolation between order statistics, as numpy's default).
        p05: Option<f64>,
        /// Median.
        median: Option<f64>,
        /// 95th percentile.
        p95: Option<f64>,
        /// Largest.
        max: Option<f64>,
        /// Mean.
        mean: Option<f64>,
    },
    /// Of a column of flags.
    Flags {
        /// Runs with a value.
        count: usize,
        /// Runs where it is true.
        true_count: usize,
    },
    /// Of a column of text.
    Texts {
        /// Runs with text.
        count: usize,
    },
}

/// The value at quantile `q` of the sorted `values`, interpolated linearly between order
/// statistics.
fn quantile(sorted: &[f64], q: f64) -> Option<f64> {
    let last = sorted.len().checked_sub(1)?;
    let position = q * last as f64;
    let below = position.floor() as usize;
    let above = (below + 1).min(last);
    let share = position - below as f64;
    Some(sorted[below] + (sorted[above] - sorted[below]) * share)
}

/// The statistics of column `k` of `table`.
pub fn statistics(table: &Table, k: usize) -> Statistics {
    let cells = table.rows.iter().map(|row| &row[k]);
    match table.columns[k].kind {
        CellKind::Number | CellKind::Integer => {
            let mut values: Vec<f64> = cells
                .filter_map(|c| match c {
                    Cell::Number(v) => *v,
                    Cell::Integer(v) => v.map(|v| v as f64),
                    _ => None,
                })
                .collect();
            values.sort_by(f64::total_cmp);
            let mean =
                (!values.is_empty()).then(|| values.iter().sum::<f64>() / values.len() as f64);
            Statistics::Numbers {
                count: values.len(),
                min: values.first().copied(),
                p05: quantile(&values, 0.05),
                median: quantile(&values, 0.5),
                p95: quantile(&values, 0.95),
                max: values.last().copied(),
                mean,
            }
        }
        CellKind::Flag => {
            let flags: Vec<bool> = cells
                .filter_map(|c| match c {
                    Cell::Flag(v) => *v,
                    _ => None,
                })
                .collect();
            Statistics::Flags {
                count: flags.len(),
                true_count: flags.iter().filter(|&&f| f).count(),
            }
        }
        CellKind::Text => Statistics::Texts {
            count: cells.filter(|c| matches!(c, Cell::Text(Some(_)))).count(),
        },
    }
}

/// What the JSON beside a sweep's table says: the sweep, which of its runs the table holds
/// (`runs`), and every column with its kind, meaning and statistics.
pub fn description(sweep: &Sweep, runs: Range<usize>, table: &Table) -> serde_json::Value {
    let total = plan::run_count(sweep);
    let columns: Vec<serde_json::Value> = table
        .columns
        .iter()
        .enumerate()
        .map(|(k, c)| {
            serde_json::json!({
                "name": c.name,
                "kind": c.kind,
                "doc": c.doc,
                "statistics": statistics(table, k),
            })
        })
        .collect();
    serde_json::json!({
        "sweep": sweep.path,
        "title": sweep.title,
        sweep.base.kind.key(): sweep.base.path,
        "seed": sweep.seed,
        "draws": sweep.draws,
        "set": sweep.fixed.iter().map(|(p, v)| (p.to_string(), *v)).collect::<indexmap::IndexMap<_, _>>(),
        "vary": sweep.variables.iter().map(|v| (v.path.to_string(), v.description.clone())).collect::<indexmap::IndexMap<_, _>>(),
        "runs_in_sweep": total,
        "first_run": runs.start,
        "runs": runs.len(),
        "columns": columns,
    })
}

/// `v` to four significant digits, as a table shows it.
fn short(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let magnitude = v.abs().log10().floor() as i32;
    if !(-3..6).contains(&magnitude) {
        return format!("{v:.3e}");
    }
    let decimals = (3 - magnitude).max(0) as usize;
    format!("{v:.decimals$}")
}

fn optional(v: Option<f64>) -> String {
    v.map_or_else(|| "–".to_owned(), short)
}

/// The markdown section of a sweep: its question, what varied, and how each result spread.
pub fn markdown_section(sweep: &Sweep, table: &Table) -> String {
    let runs = table.rows.len();
    let mut out = format!("## {}\n\n", sweep.title);
    out += &format!(
        "`{}`: {runs} runs of `{}` (seed {}, {} draw{} per grid point).\n\n",
        sweep.path,
        sweep.base.path,
        sweep.seed,
        sweep.draws,
        if sweep.draws == 1 { "" } else { "s" }
    );
    if !sweep.fixed.is_empty() {
        let fixed: Vec<String> = sweep
            .fixed
            .iter()
            .map(|(p, v)| format!("`{p}` = {v}"))
            .collect();
        out += &format!("Set in every run: {}.\n\n", fixed.join(", "));
    }
    out += "| varies | how |\n|---|---|\n";
    for v in &sweep.variables {
        out += &format!("| `{}` | {} |\n", v.path, v.description);
    }
    out += "\n| result | runs with a value | min | 5 % | median | 95 % | max |\n|---|---:|---:|---:|---:|---:|---:|\n";
    let mut flags = String::new();
    for (k, column) in table.columns.iter().enumerate().skip(1) {
        match statistics(table, k) {
            Statistics::Numbers {
                count,
                min,
                p05,
                median,
                p95,
                max,
                ..
            } => {
                out += &format!(
                    "| `{}` | {count} | {} | {} | {} | {} | {} |\n",
                    column.name,
                    optional(min),
                    optional(p05),
                    optional(median),
                    optional(p95),
                    optional(max)
                );
            }
            Statistics::Flags { count, true_count } => {
                let share = if count == 0 {
                    0.0
                } else {
                    100.0 * true_count as f64 / count as f64
                };
                flags += &format!(
                    "| `{}` | {true_count} of {count} ({share:.1} %) | {} |\n",
                    column.name,
                    column.doc.replace('|', "\\|")
                );
            }
            Statistics::Texts { count } => {
                flags += &format!(
                    "| `{}` | {count} of {runs} | runs that ended early or could not be made |\n",
                    column.name
                );
            }
        }
    }
    out += "\n| result | true in | what |\n|---|---:|---|\n";
    out += &flags;
    out
}

/// A markdown document of sweep sections, with a header saying how it is written.
pub fn markdown_document(sections: &[String], command: &str) -> String {
    format!(
        "# Sweeps\n\n<!-- Written by `{command}`; do not edit by hand. -->\n\nEach section is one sweep file: what varied over its runs, and how each result of \
         the runs spread (percentiles over the runs that give a value; `–` where none does). \
         The format of sweep files is in [sweeps.md](sweeps.md).\n\n{}",
        sections.join("\n")
    )
}
