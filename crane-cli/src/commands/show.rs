//! `crane show MODEL [--json]`: a model's title, id, type and source, its coordinates (with
//! the inputs that drive each), its inputs and its parameters, as aligned text or one JSON
//! object.

use crate::Error;
use crate::args::parse_model;
use crate::output::{print_json, print_text};
use crane_models::Model;
use crane_models::equilibrium::rest_configuration;
use crane_models::runtime::{CoordinateInfo, InputInfo, Interval, ParameterInfo};
use serde_json::{Value, json};

/// Arguments of `crane show`.
#[derive(clap::Args)]
pub struct Args {
    /// Model id, as printed by `crane list`
    #[arg(value_name = "MODEL", value_parser = parse_model)]
    model: &'static dyn Model,
    /// Print one JSON object instead of aligned text
    #[arg(long)]
    json: bool,
}

/// Prints the description.
pub fn run(a: &Args) -> Result<(), Error> {
    let description = Description::of(a.model);
    Ok(if a.json {
        print_json(&description.json())
    } else {
        print_text(&description.text())
    }?)
}

/// What `show` tells of a model.
struct Description {
    model: &'static dyn Model,
    /// For each coordinate, the inputs that act on it (a nonzero entry of its row of B at
    /// the rest configuration with the default parameters).
    driven_by: Vec<Vec<&'static str>>,
}

impl Description {
    fn of(model: &'static dyn Model) -> Description {
        let params: Vec<f64> = model.parameters().iter().map(|p| p.default).collect();
        let inputs = model.inputs();
        let input = model.input_matrix(&params, &rest_configuration(model)).ok();
        let driven_by = (0..model.coordinates().len())
            .map(|i| {
                inputs
                    .iter()
                    .enumerate()
                    .filter(|(k, info)| match &input {
                        Some(b) => b[(i, *k)] != 0.0,
                        None => info.acts_on == Some(i),
                    })
                    .map(|(_, info)| info.name)
                    .collect()
            })
            .collect();
        Description { model, driven_by }
    }

    fn text(&self) -> String {
        let model = self.model;
        let header = table(&[
            vec!["id", model.id()],
            vec!["type", model.name()],
            vec!["source", model.source()],
        ]);
        let driven: Vec<String> = self
            .driven_by
            .iter()
            .map(|names| {
                if names.is_empty() {
                    "-".to_owned()
                } else {
                    names.join(", ")
                }
            })
            .collect();
        let mut coordinates = vec![vec!["name", "unit", "domain", "driven by", "doc"]];
        coordinates.extend(model.coordinates().iter().zip(&driven).map(|(c, d)| {
            vec![
                c.name,
                unit_text(c.unit),
                domain_text(&c.domain),
                d.as_str(),
                c.doc,
            ]
        }));
        let bounds: Vec<[String; 2]> = model
            .inputs()
            .iter()
            .map(|i| [bound_text(i.min), bound_text(i.max)])
            .collect();
        let mut inputs = vec![vec!["name", "unit", "min", "max", "doc"]];
        inputs.extend(
            model.inputs().iter().zip(&bounds).map(|(i, [lo, hi])| {
                vec![i.name, unit_text(i.unit), lo.as_str(), hi.as_str(), i.doc]
            }),
        );
        let defaults: Vec<String> = model
            .parameters()
            .iter()
            .map(|p| p.default.to_string())
            .collect();
        let mut parameters = vec![vec!["name", "unit", "default", "doc"]];
        parameters.extend(
            model
                .parameters()
                .iter()
                .zip(&defaults)
                .map(|(p, default)| vec![p.name, unit_text(p.unit), default.as_str(), p.doc]),
        );
        let inputs = if model.inputs().is_empty() {
            "  none\n".to_owned()
        } else {
            indent(&table(&inputs))
        };
        format!(
            "{}\n\n{header}\ncoordinates\n{}\ninputs (the order of --u)\n{inputs}\nparameters\n{}",
            model.title(),
            indent(&table(&coordinates)),
            indent(&table(&parameters)),
        )
    }

    fn json(&self) -> Value {
        let model = self.model;
        json!({
            "id": model.id(),
            "title": model.title(),
            "type": model.name(),
            "source": model.source(),
            "coordinates": model
                .coordinates()
                .iter()
                .zip(&self.driven_by)
                .map(|(c, d)| coordinate_json(c, d))
                .collect::<Vec<_>>(),
            "inputs": model.inputs().iter().map(input_json).collect::<Vec<_>>(),
            "parameters": model.parameters().iter().map(parameter_json).collect::<Vec<_>>(),
        })
    }
}

/// The domain as written in the model file, or "unbounded".
fn domain_text(domain: &Interval) -> &'static str {
    if domain.text.is_empty() {
        "unbounded"
    } else {
        domain.text
    }
}

fn unit_text(unit: &str) -> &str {
    if unit.is_empty() { "-" } else { unit }
}

fn bound_text(bound: Option<f64>) -> String {
    bound.map_or_else(|| "-".to_owned(), |b| b.to_string())
}

/// Rows as text, each column padded to its widest cell, the last one not padded.
fn table(rows: &[Vec<&str>]) -> String {
    let columns = rows.iter().map(Vec::len).max().unwrap_or(0);
    let widths: Vec<usize> = (0..columns)
        .map(|c| {
            rows.iter()
                .filter_map(|r| r.get(c))
                .map(|cell| cell.chars().count())
                .max()
                .unwrap_or(0)
        })
        .collect();
    let mut out = String::new();
    for row in rows {
        let mut line = String::new();
        for (c, cell) in row.iter().enumerate() {
            line.push_str(cell);
            if c + 1 < row.len() {
                line.push_str(&" ".repeat(widths[c] - cell.chars().count() + 2));
            }
        }
        out.push_str(line.trim_end());
        out.push('\n');
    }
    out
}

fn indent(text: &str) -> String {
    text.lines().map(|l| format!("  {l}\n")).collect()
}

/// A coordinate; its domain is `null` when unbounded. `actuated` says whether any input
/// acts on it, `driven_by` which.
fn coordinate_json(c: &CoordinateInfo, driven_by: &[&str]) -> Value {
    let d = &c.domain;
    let domain = if d.text.is_empty() && d.lower.is_none() && d.upper.is_none() {
        Value::Null
    } else {
        json!({
            "text": d.text,
            "lower": d.lower,
            "lower_inclusive": d.lower_inclusive,
            "upper": d.upper,
            "upper_inclusive": d.upper_inclusive,
        })
    };
    json!({
        "name": c.name,
        "unit": c.unit,
        "domain": domain,
        "actuated": !driven_by.is_empty(),
        "driven_by": driven_by,
        "doc": c.doc,
    })
}

fn input_json(i: &InputInfo) -> Value {
    json!({ "name": i.name, "unit": i.unit, "min": i.min, "max": i.max, "doc": i.doc })
}

fn parameter_json(p: &ParameterInfo) -> Value {
    json!({ "name": p.name, "unit": p.unit, "default": p.default, "doc": p.doc })
}
