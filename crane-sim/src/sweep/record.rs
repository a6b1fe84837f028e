//! What a sweep keeps of each run: in, the base file's shape (its coordinates, inputs and
//! claims) and a run's summary, or why the run could not be made; out, the run's row, one
//! [`Cell`] per [`Column`]. The columns come from the shape alone, so every row of a sweep,
//! however its run ended, has the same columns of the same kinds.

use super::base::Instance;
use super::read::Sweep;
use crate::metrics::Summary;

/// The kind of a column's values.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum CellKind {
    /// A whole number (a count or an index).
    Integer,
    /// A real number.
    Number,
    /// True or false.
    Flag,
    /// Text.
    Text,
}

/// One value of a row; `None` where the run gives none (it ended before, or never settled).
#[derive(Clone, Debug, PartialEq)]
pub enum Cell {
    /// A whole number.
    Integer(Option<i64>),
    /// A real number, finite where present.
    Number(Option<f64>),
    /// True or false.
    Flag(Option<bool>),
    /// Text.
    Text(Option<String>),
}

impl Cell {
    fn empty(kind: CellKind) -> Cell {
        match kind {
            CellKind::Integer => Cell::Integer(None),
            CellKind::Number => Cell::Number(None),
            CellKind::Flag => Cell::Flag(None),
            CellKind::Text => Cell::Text(None),
        }
    }
}

/// A column of a sweep's table.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Column {
    /// Its name, e.g. `parameters.m`, `alpha.settling_time`, `claim3.holds`.
    pub name: String,
    /// The kind of its values.
    pub kind: CellKind,
    /// What it holds, with its unit.
    pub doc: String,
}

/// How a run ended, as its row records it.
pub enum Outcome {
    /// A scenario ran (to its end or not: the summary says).
    Simulated(Box<Summary>),
    /// A problem was solved (converged or not).
    Optimized(Box<OptimumSummary>),
    /// The run could not be made: its values make the base file unreadable, or its law or
    /// problem could not be built.
    Refused(String),
}

/// What a sweep keeps of an optimal-control solve.
#[derive(Clone, Debug, PartialEq)]
pub struct OptimumSummary {
    /// Whether the solver met its tolerance.
    pub converged: bool,
    /// How it ended.
    pub status: String,
    /// The cost J.
    pub cost: f64,
    /// The final time, s.
    pub duration: f64,
    /// SQP iterations.
    pub iterations: usize,
    /// The KKT residuals: stationarity, equality, bounds.
    pub kkt: [f64; 3],
    /// Per coordinate, the largest |q| over the solution's nodes and q at the end.
    pub coordinates: Vec<(f64, f64)>,
    /// Per input, the largest |u|.
    pub inputs: Vec<f64>,
}

type Getter = Box<dyn Fn(&Outcome) -> Option<Cell> + Send + Sync>;

/// A column and how a run's outcome fills it (`None` from the getter: an empty cell).
struct Field {
    column: Column,
    get: Getter,
}

fn field(
    name: String,
    kind: CellKind,
    doc: String,
    get: impl Fn(&Outcome) -> Option<Cell> + Send + Sync + 'static,
) -> Field {
    Field {
        column: Column { name, kind, doc },
        get: Box::new(get),
    }
}

fn summary(outcome: &Outcome) -> Option<&Summary> {
    match outcome {
        Outcome::Simulated(s) => Some(s),
        _ => None,
    }
}

fn optimum(outcome: &Outcome) -> Option<&OptimumSummary> {
    match outcome {
        Outcome::Optimized(s) => Some(s),
        _ => None,
    }
}

/// The columns of a sweep over `plain` (the base file as read) and how each run fills them.
pub struct Recorder {
    fields: Vec<Field>,
    leading: Vec<Column>,
}

impl Recorder {
    /// The recorder of `sweep`, whose base file reads as `plain`.
    pub fn new(sweep: &Sweep, plain: &Instance) -> Recorder {
        let mut leading = vec![Column {
            name: "run".to_owned(),
            kind: CellKind::Integer,
            doc: "the run's index in the whole sweep, from 0".to_owned(),
        }];
        leading.extend(sweep.variables.iter().map(|v| Column {
            name: v.path.to_string(),
            kind: CellKind::Number,
            doc: format!("drawn: {}", v.description),
        }));
        let mut fields = vec![
            field(
                "completed".into(),
                CellKind::Flag,
                match plain {
                    Instance::Scenario(_) => "whether the run reached its end time",
                    Instance::Problem(_) => "whether the solver met its tolerance",
                }
                .into(),
                |o| {
                    Some(Cell::Flag(Some(match o {
                        Outcome::Simulated(s) => s.completed,
                        Outcome::Optimized(s) => s.converged,
                        Outcome::Refused(_) => false,
                    })))
                },
            ),
            field(
                "error".into(),
                CellKind::Text,
                "why the run ended early, or could not be made; empty when it completed".into(),
                |o| {
                    Some(Cell::Text(match o {
                        Outcome::Simulated(s) => s.error.clone(),
                        Outcome::Optimized(s) => (!s.converged).then(|| s.status.clone()),
                        Outcome::Refused(why) => Some(why.clone()),
                    }))
                },
            ),
        ];
        match plain {
            Instance::Scenario(scenario) => scenario_fields(scenario, &mut fields),
            Instance::Problem(problem) => problem_fields(problem, &mut fields),
        }
        Recorder { fields, leading }
    }

    /// Every column, in order: the run, the variables, then what the runs give.
    pub fn columns(&self) -> Vec<Column> {
        self.leading
            .iter()
            .cloned()
            .chain(self.fields.iter().map(|f| f.column.clone()))
            .collect()
    }

    /// The row of run `run`, which took `values`, ending in `outcome`.
    pub fn row(&self, run: usize, values: &[f64], outcome: &Outcome) -> Vec<Cell> {
        let mut row = vec![Cell::Integer(Some(run as i64))];
        row.extend(values.iter().map(|&v| Cell::Number(Some(v))));
        row.extend(self.fields.iter().map(|f| {
            (f.get)(outcome)
                .map(finite)
                .unwrap_or_else(|| Cell::empty(f.column.kind))
        }));
        row
    }
}

/// A cell with a non-finite number emptied: a sweep's table never passes NaN off as a value.
fn finite(cell: Cell) -> Cell {
    match cell {
        Cell::Number(Some(v)) if !v.is_finite() => Cell::Number(None),
        other => other,
    }
}

fn scenario_fields(scenario: &crate::scenario::Scenario, fields: &mut Vec<Field>) {
    fields.push(field(
        "end_time".into(),
        CellKind::Number,
        "the last sample's time, s".into(),
        |o| Some(Cell::Number(summary(o)?.end_time)),
    ));
    for info in scenario.model.coordinates() {
        let (name, unit) = (info.name, info.unit);
        let at = move |o: &Outcome| summary(o)?.coordinates.get(name).cloned();
        fields.push(field(
            format!("{name}.final"),
            CellKind::Number,
            format!("{name} at the end, {unit}"),
            move |o| Some(Cell::Number(at(o)?.last)),
        ));
        fields.push(field(
            format!("{name}.peak_abs"),
            CellKind::Number,
            format!("the largest |{name}|, {unit}"),
            move |o| Some(Cell::Number(at(o)?.peak_abs)),
        ));
        fields.push(field(
            format!("{name}.settling_time"),
            CellKind::Number,
            format!("when {name} last entered its settling band around the target, s; empty when it never did"),
            move |o| Some(Cell::Number(at(o)?.settling_time)),
        ));
    }
    for name in crate::simulate::plant_input_names(scenario.model, &scenario.setup.actuators) {
        let key = format!("u.{name}");
        let getter_key = key.clone();
        fields.push(field(
            format!("{key}.peak_abs"),
            CellKind::Number,
            format!("the largest |{key}|"),
            move |o| Some(Cell::Number(summary(o)?.inputs.get(&getter_key)?.peak_abs)),
        ));
    }
    if scenario.claims.is_empty() {
        return;
    }
    fields.push(field(
        "claims_held".into(),
        CellKind::Integer,
        format!(
            "how many of the scenario's {} claims hold",
            scenario.claims.len()
        ),
        |o| {
            let held = summary(o)?.claims.iter().filter(|c| c.holds).count();
            Some(Cell::Integer(Some(held as i64)))
        },
    ));
    for (k, claim) in scenario.claims.iter().enumerate() {
        let about = format!(
            "\"{}\" ({}, signal {})",
            claim.text, claim.place, claim.signal_name
        );
        fields.push(field(
            format!("claim{}.ours", k + 1),
            CellKind::Number,
            format!("our value for the claim {about}"),
            move |o| Some(Cell::Number(summary(o)?.claims.get(k)?.ours)),
        ));
        fields.push(field(
            format!("claim{}.holds", k + 1),
            CellKind::Flag,
            format!("whether the claim {about} holds"),
            move |o| Some(Cell::Flag(Some(summary(o)?.claims.get(k)?.holds))),
        ));
    }
}

fn problem_fields(problem: &crane_ocp::problem::Problem, fields: &mut Vec<Field>) {
    fields.push(field(
        "cost".into(),
        CellKind::Number,
        "the cost J at the solution".into(),
        |o| Some(Cell::Number(Some(optimum(o)?.cost))),
    ));
    fields.push(field(
        "duration".into(),
        CellKind::Number,
        "the final time, s".into(),
        |o| Some(Cell::Number(Some(optimum(o)?.duration))),
    ));
    fields.push(field(
        "iterations".into(),
        CellKind::Integer,
        "SQP iterations".into(),
        |o| Some(Cell::Integer(Some(optimum(o)?.iterations as i64))),
    ));
    for (k, name) in ["stationarity", "equality", "bounds"]
        .into_iter()
        .enumerate()
    {
        fields.push(field(
            format!("kkt.{name}"),
            CellKind::Number,
            format!("the KKT residual of {name} (∞-norm)"),
            move |o| Some(Cell::Number(Some(optimum(o)?.kkt[k]))),
        ));
    }
    for (i, info) in problem.model.coordinates().iter().enumerate() {
        let (name, unit) = (info.name, info.unit);
        fields.push(field(
            format!("{name}.final"),
            CellKind::Number,
            format!("{name} at the final time, {unit}"),
            move |o| Some(Cell::Number(Some(optimum(o)?.coordinates.get(i)?.1))),
        ));
        fields.push(field(
            format!("{name}.peak_abs"),
            CellKind::Number,
            format!("the largest |{name}| over the nodes, {unit}"),
            move |o| Some(Cell::Number(Some(optimum(o)?.coordinates.get(i)?.0))),
        ));
    }
    for (j, info) in problem.model.inputs().iter().enumerate() {
        let name = info.name;
        fields.push(field(
            format!("u.{name}.peak_abs"),
            CellKind::Number,
            format!("the largest |u.{name}| over the intervals"),
            move |o| Some(Cell::Number(Some(*optimum(o)?.inputs.get(j)?))),
        ));
    }
}
