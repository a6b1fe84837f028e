//! The file a sweep varies: in, a scenario or optimal-control problem file and values to set at
//! dotted paths of its TOML; out, the checked [`Instance`] that file would read as with those
//! values, or the reason it is refused. Every run of a sweep is read by the scenario's (or the
//! problem's) own reader, so a drawn value is checked as if a user had written it there.

use crate::scenario::{MAX_SCENARIO_BYTES, Scenario, parse_scenario};
use crane_ocp::problem::Problem;
use std::path::Path;

/// What kind of file a sweep varies.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A scenario (docs/scenarios.md), run as `crane simulate` runs it.
    Scenario,
    /// An optimal-control problem (docs/optimal-control.md), solved as `crane optimize` solves it.
    Problem,
}

impl Kind {
    /// The key that names such a file in a sweep file, and the word for it in messages.
    pub fn key(self) -> &'static str {
        match self {
            Kind::Scenario => "scenario",
            Kind::Problem => "problem",
        }
    }
}

/// A scenario or a problem, checked.
pub enum Instance {
    /// A scenario.
    Scenario(Box<Scenario>),
    /// An optimal-control problem.
    Problem(Box<Problem>),
}

impl Instance {
    /// The model's parameter values as the file sets them (defaults where it does not).
    pub fn parameters(&self) -> &[f64] {
        match self {
            Instance::Scenario(s) => &s.setup.params,
            Instance::Problem(p) => &p.parameters,
        }
    }

    /// The model.
    pub fn model(&self) -> &'static dyn crane_models::Model {
        match self {
            Instance::Scenario(s) => s.model,
            Instance::Problem(p) => p.model,
        }
    }
}

/// A dotted path into the TOML of the base file, e.g. `parameters.m` or `initial.q.theta1`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct KeyPath(Vec<String>);

impl KeyPath {
    /// The path `text`, split at its dots; `None` when a part is empty.
    pub fn parse(text: &str) -> Option<KeyPath> {
        let parts: Vec<String> = text.split('.').map(str::to_owned).collect();
        parts
            .iter()
            .all(|p| !p.trim().is_empty() && p.trim() == p)
            .then_some(KeyPath(parts))
    }

    /// The parts.
    pub fn parts(&self) -> &[String] {
        &self.0
    }
}

impl std::fmt::Display for KeyPath {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0.join("."))
    }
}

/// The file a sweep varies, as a TOML table, with the sweep's fixed settings applied.
#[derive(Clone, Debug)]
pub struct BaseFile {
    /// Scenario or problem.
    pub kind: Kind,
    /// The file as the sweep's messages show it.
    pub path: String,
    /// Its contents.
    pub table: toml::Table,
}

impl BaseFile {
    /// Reads the file at `path` of kind `kind`: a regular file of bounded size that reads as
    /// that kind of file unchanged (its own diagnostic, at its own line and column, if not).
    pub fn read(kind: Kind, path: &Path) -> Result<BaseFile, String> {
        let (most, doc) = match kind {
            Kind::Scenario => (MAX_SCENARIO_BYTES, "docs/scenarios.md"),
            Kind::Problem => (
                crane_ocp::problem::MAX_PROBLEM_BYTES,
                "docs/optimal-control.md",
            ),
        };
        let text = crane_diagnostics::fields::read_input(path, most, kind.key(), doc)?;
        let shown = path.display().to_string();
        match kind {
            Kind::Scenario => parse_scenario(&shown, &text).map(drop),
            Kind::Problem => crane_ocp::parse_problem(&shown, &text).map(drop),
        }
        .map_err(|d| d.to_string())?;
        let table = text
            .parse::<toml::Table>()
            .map_err(|e| format!("{shown}: {e}"))?;
        Ok(BaseFile {
            kind,
            path: shown,
            table,
        })
    }

    /// The number at `path`, if the file holds one there.
    pub fn number_at(&self, path: &KeyPath) -> Option<f64> {
        let (last, parents) = path.parts().split_last()?;
        let mut table = &self.table;
        for key in parents {
            table = table.get(key)?.as_table()?;
        }
        match table.get(last)? {
            toml::Value::Float(v) => Some(*v),
            toml::Value::Integer(v) => Some(*v as f64),
            _ => None,
        }
    }

    /// The file with `value` at `path`: the tables on the way are made where missing, and
    /// only a number or nothing may be replaced.
    pub fn set(&mut self, path: &KeyPath, value: f64) -> Result<(), String> {
        let (last, parents) = path
            .parts()
            .split_last()
            .ok_or_else(|| "an empty path".to_owned())?;
        let mut table = &mut self.table;
        for (depth, key) in parents.iter().enumerate() {
            let entry = table
                .entry(key.clone())
                .or_insert_with(|| toml::Value::Table(toml::Table::new()));
            table = entry.as_table_mut().ok_or_else(|| {
                format!(
                    "`{}` in {} is not a table, so it has no `{}`",
                    path.parts()[..=depth].join("."),
                    self.path,
                    path.parts()[depth + 1]
                )
            })?;
        }
        match table.get(last) {
            None | Some(toml::Value::Float(_)) | Some(toml::Value::Integer(_)) => {
                table.insert(last.clone(), toml::Value::Float(value));
                Ok(())
            }
            Some(other) => Err(format!(
                "`{path}` in {} holds {} {other}, not a number",
                self.path,
                other.type_str()
            )),
        }
    }

    /// The file with each of `values` set at its path, read as its kind of file reads it;
    /// the reader's message (without the position, which is in no file) when refused.
    pub fn instantiate(&self, values: &[(&KeyPath, f64)]) -> Result<Instance, String> {
        let mut file = self.clone();
        for (path, value) in values {
            file.set(path, *value)?;
        }
        let text = toml::to_string(&file.table)
            .map_err(|e| format!("{}: cannot be written back as TOML: {e}", self.path))?;
        match self.kind {
            Kind::Scenario => parse_scenario(&self.path, &text)
                .map(|s| Instance::Scenario(Box::new(s)))
                .map_err(|d| d.message),
            Kind::Problem => crane_ocp::parse_problem(&self.path, &text)
                .map(|p| Instance::Problem(Box::new(p)))
                .map_err(|d| d.message),
        }
    }
}
