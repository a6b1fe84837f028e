//! `crane`: the generated models from the command line.
//!
//! - `crane list` prints the model ids, one a line;
//! - `crane show MODEL` describes a model: title, source, coordinates and parameters, as text or
//!   (`--json`) as one JSON object;
//! - `crane eval MODEL --q ...` prints M, C, G, Ṁ, T and V at one state as JSON;
//! - `crane linearize MODEL ...` prints A, B and the controllability rank of the linearisation
//!   about an equilibrium as JSON;
//! - `crane simulate SCENARIO [--out DIR]` runs a scenario file and writes its trajectory (CSV),
//!   summary (JSON) and plots (SVG);
//! - `crane laws` lists the control laws scenarios can name.
//!
//! An error (a malformed or repeated argument, a state outside the domain, a result that is not
//! finite) goes to stderr with exit status 2; `--help` and `help` exit 0.

use clap::{Args, Parser, Subcommand};
use crane_models::Model;
use crane_models::generated::MODELS;
use crane_models::runtime::{CoordinateInfo, Interval, ParameterInfo};
use nalgebra::{DMatrix, DVector};
use serde_json::{Map, Value, json};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "crane",
    version,
    about = "Evaluate, linearise, describe and simulate the generated Euler–Lagrange crane models",
    long_about = "Evaluate, linearise, describe and simulate the generated Euler–Lagrange crane models.\n\n\
        Each model obeys M(q) q̈ + C(q, q̇) q̇ + G(q) = τ; its parameters default to the values \
        of its source (see `crane show MODEL`). Results are JSON on stdout; errors go to stderr \
        with exit status 2.",
    after_help = "Value lists are comma-separated and may start with a minus sign: \
        --q -0.1,-0.2,0.3,-0.4"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Print the id of every model, one a line
    List,
    /// Describe a model: title, id, type, source, coordinates and parameters
    Show(ShowArgs),
    /// Print M, C, G, Mdot (row-major), T and V at one state as JSON
    #[command(
        long_about = "Print M, C, G, Mdot (row-major), T and V at one state (q, q̇) as one \
            JSON object, with the coordinates, the state and the parameters used. A state \
            outside a coordinate's domain, a wrong number of values or a result that is not \
            finite (an overflow) is an error."
    )]
    Eval(EvalArgs),
    /// Print A, B and the controllability rank of a linearisation as JSON
    #[command(
        long_about = "Print A = ∂f/∂x and B = ∂f/∂u of ẋ = f(x, u), x = [q; q̇], u the model's \
            inputs (M q̈ = B(q) u + Q(q, q̇) − ∂D/∂q̇ − C q̇ − G), with the controllability rank \
            and the point used, as one JSON object. Without --qd the point is an equilibrium \
            (q̇ = 0): by default q is at rest (0, or inside the coordinate's domain) and u is \
            the least-squares solution of B(q) u = G(q) − Q(q, 0) (B need not be square); a \
            point no inputs can hold is refused, naming the coordinates left unbalanced. With \
            --qd the linearisation is about that state, moving or not, and q̈ there is printed \
            as `acceleration`."
    )]
    Linearize(LinearizeArgs),
    /// Run a scenario file: trajectory as CSV, summary as JSON, plots as SVG
    #[command(
        long_about = "Run a scenario file (see docs/scenarios.md): integrate the model under \
            the scenario's law and write DIR/NAME.csv (t, q, q̇, u on the output grid), \
            DIR/NAME.json (how the run ended, final state, peaks, settling times, energies and \
            each of the paper's claims with our value) and DIR/NAME.svg (the coordinates, \
            swing angles and inputs against time). Progress goes to stderr on a terminal. A run \
            that ends early (a coordinate leaving its domain, M not positive definite) still \
            writes what it computed, then exits with status 1."
    )]
    Simulate(SimulateArgs),
    /// List the control laws: name, model, gains and source
    Laws,
}

#[derive(Args)]
struct SimulateArgs {
    /// Scenario files, e.g. scenarios/overhead_crane_3d_laus_fig4.toml
    #[arg(value_name = "SCENARIO", required = true)]
    scenarios: Vec<std::path::PathBuf>,
    /// Directory for the CSV, JSON and SVG files
    #[arg(long, value_name = "DIR", default_value = "target/simulations")]
    out: std::path::PathBuf,
    /// Also write one markdown document with a section per scenario: its plot and its claims
    #[arg(long, value_name = "FILE")]
    markdown: Option<std::path::PathBuf>,
}

#[derive(Args)]
struct ShowArgs {
    /// Model id, as printed by `crane list`
    #[arg(value_name = "MODEL", value_parser = parse_model)]
    model: &'static dyn Model,
    /// Print one JSON object instead of aligned text
    #[arg(long)]
    json: bool,
}

#[derive(Args)]
struct EvalArgs {
    /// Model id, as printed by `crane list`
    #[arg(value_name = "MODEL", value_parser = parse_model)]
    model: &'static dyn Model,
    /// Generalized coordinates q, one value per coordinate in `crane show` order
    #[arg(
        long = "q",
        value_name = "V1,V2,...",
        allow_hyphen_values = true,
        value_parser = parse_values,
    )]
    q: Values,
    /// Generalized velocities q̇, one per coordinate [default: all 0]
    #[arg(
        long = "qd",
        value_name = "V1,V2,...",
        allow_hyphen_values = true,
        value_parser = parse_values,
    )]
    qd: Option<Values>,
    /// Inputs u, in `crane show` order (`V1,V2,...`) or by name (`NAME=V,...`, the rest 0)
    /// [default: all 0]
    #[arg(
        long = "u",
        value_name = "V1,... | NAME=V,...",
        allow_hyphen_values = true,
        value_parser = parse_inputs,
    )]
    u: Option<InputValues>,
    #[command(flatten)]
    params: ParamArgs,
}

#[derive(Args)]
struct LinearizeArgs {
    /// Model id, as printed by `crane list`
    #[arg(value_name = "MODEL", value_parser = parse_model)]
    model: &'static dyn Model,
    /// Coordinates q of the equilibrium, one per coordinate [default: at rest]
    #[arg(
        long = "q",
        value_name = "V1,V2,...",
        allow_hyphen_values = true,
        value_parser = parse_values,
    )]
    q: Option<Values>,
    /// Generalized velocities q̇ of a moving point to linearise about [default: an equilibrium]
    #[arg(
        long = "qd",
        value_name = "V1,V2,...",
        allow_hyphen_values = true,
        value_parser = parse_values,
    )]
    qd: Option<Values>,
    /// Inputs u, in `crane show` order (`V1,V2,...`) or by name (`NAME=V,...`, the rest 0)
    /// [default: the least-squares inputs holding q against gravity and the applied forces]
    #[arg(
        long = "u",
        value_name = "V1,... | NAME=V,...",
        allow_hyphen_values = true,
        value_parser = parse_inputs,
    )]
    u: Option<InputValues>,
    #[command(flatten)]
    params: ParamArgs,
}

#[derive(Args)]
struct ParamArgs {
    /// Override one parameter's default (names and defaults: `crane show MODEL`); repeat for
    /// other parameters
    #[arg(long = "param", value_name = "NAME=VALUE", value_parser = parse_param)]
    param: Vec<ParamOverride>,
}

/// A comma-separated list of finite numbers. A type of its own so that clap takes the flag once
/// (a `Vec` would make it repeatable).
#[derive(Clone)]
struct Values(Vec<f64>);

/// `--u`: inputs by position or by name, checked against the model once it is known.
#[derive(Clone)]
enum InputValues {
    Positional(Vec<f64>),
    Named(Vec<(String, f64)>),
}

impl InputValues {
    /// One value per input of `model`, in order.
    fn resolve(&self, model: &dyn Model) -> Result<Vec<f64>, String> {
        let inputs = model.inputs();
        let names: Vec<&str> = inputs.iter().map(|i| i.name).collect();
        match self {
            InputValues::Positional(values) if values.len() == inputs.len() => Ok(values.clone()),
            InputValues::Positional(values) => Err(format!(
                "--u has {} values; `{}` has {} inputs ({})",
                values.len(),
                model.id(),
                inputs.len(),
                names.join(", ")
            )),
            InputValues::Named(pairs) => {
                let mut u = vec![0.0; inputs.len()];
                let mut given = vec![false; inputs.len()];
                for (name, value) in pairs {
                    let Some(k) = names.iter().position(|n| n == name) else {
                        return Err(format!(
                            "`{name}` is not an input of `{}`; its inputs are: {}",
                            model.id(),
                            names.join(", ")
                        ));
                    };
                    if given[k] {
                        return Err(format!("input `{name}` is given twice"));
                    }
                    given[k] = true;
                    u[k] = *value;
                }
                Ok(u)
            }
        }
    }
}

fn parse_inputs(text: &str) -> Result<InputValues, String> {
    if !text.contains('=') {
        return parse_values(text).map(|v| InputValues::Positional(v.0));
    }
    text.split(',')
        .map(|pair| {
            let (name, value) = pair
                .split_once('=')
                .ok_or_else(|| format!("`{pair}`: give every input as NAME=VALUE, or none"))?;
            Ok((name.trim().to_owned(), parse_number(value)?))
        })
        .collect::<Result<_, String>>()
        .map(InputValues::Named)
}

/// One `--param NAME=VALUE`, checked against the model once the model is known.
#[derive(Clone)]
struct ParamOverride {
    name: String,
    value: f64,
}

fn main() -> ExitCode {
    let result = match Cli::parse().command {
        Command::List => list(),
        Command::Show(a) => show(&a),
        Command::Eval(a) => eval(&a),
        Command::Linearize(a) => linearize(&a),
        Command::Simulate(a) => return simulate(&a),
        Command::Laws => laws(),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::from(2)
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Argument values

fn parse_model(id: &str) -> Result<&'static dyn Model, String> {
    MODELS
        .iter()
        .copied()
        .find(|m| m.id() == id)
        .ok_or_else(|| {
            let ids: Vec<&str> = MODELS.iter().map(|m| m.id()).collect();
            format!("unknown model `{id}`; models: {}", ids.join(", "))
        })
}

fn parse_values(text: &str) -> Result<Values, String> {
    text.split(',')
        .map(parse_number)
        .collect::<Result<_, _>>()
        .map(Values)
}

fn parse_number(text: &str) -> Result<f64, String> {
    let text = text.trim();
    text.parse::<f64>()
        .ok()
        .filter(|x| x.is_finite())
        .ok_or_else(|| format!("`{text}` is not a finite number"))
}

fn parse_param(text: &str) -> Result<ParamOverride, String> {
    let (name, value) = text
        .split_once('=')
        .ok_or_else(|| format!("takes NAME=VALUE, found `{text}`"))?;
    let name = name.trim();
    if value.contains(',') {
        return Err(format!("{name} takes one number"));
    }
    Ok(ParamOverride {
        name: name.to_owned(),
        value: parse_number(value)?,
    })
}

/// The model's parameter values: its defaults with the `--param` overrides, each name at most
/// once.
fn parameter_values(model: &dyn Model, overrides: &[ParamOverride]) -> Result<Vec<f64>, String> {
    let infos = model.parameters();
    let mut values: Vec<f64> = infos.iter().map(|p| p.default).collect();
    let mut given = vec![false; infos.len()];
    for o in overrides {
        let index = infos.iter().position(|p| p.name == o.name).ok_or_else(|| {
            let names: Vec<&str> = infos.iter().map(|p| p.name).collect();
            format!(
                "`{}` has no parameter `{}`; parameters: {}",
                model.id(),
                o.name,
                names.join(", ")
            )
        })?;
        if std::mem::replace(&mut given[index], true) {
            return Err(format!("--param {} is given more than once", o.name));
        }
        values[index] = o.value;
    }
    Ok(values)
}

// ---------------------------------------------------------------------------------------------
// Commands

fn list() -> Result<(), String> {
    let ids: Vec<&str> = MODELS.iter().map(|m| m.id()).collect();
    print_text(&(ids.join("\n") + "\n"))
}

fn show(a: &ShowArgs) -> Result<(), String> {
    if a.json {
        print_json(&describe_json(a.model))
    } else {
        print_text(&describe_text(a.model))
    }
}

fn eval(a: &EvalArgs) -> Result<(), String> {
    let model = a.model;
    let params = parameter_values(model, &a.params.param)?;
    let q = &a.q.0;
    let qd =
        a.qd.as_ref()
            .map_or_else(|| vec![0.0; q.len()], |v| v.0.clone());
    let e = model.evaluate(&params, q, &qd).map_err(|e| e.to_string())?;
    let u = match &a.u {
        Some(u) => u.resolve(model)?,
        None => vec![0.0; model.inputs().len()],
    };
    let input = model.input_matrix(&params, q).map_err(|e| e.to_string())?;
    let tau = model
        .generalized_forces(&params, q, &qd, &u)
        .map_err(|e| e.to_string())?;
    require_finite(&[
        ("B", input.as_slice()),
        ("tau", &tau),
        ("M", e.mass_matrix.as_slice()),
        ("C", e.coriolis_matrix.as_slice()),
        ("G", e.gravity_vector.as_slice()),
        ("Mdot", e.mass_matrix_dot.as_slice()),
        ("T", std::slice::from_ref(&e.kinetic_energy)),
        ("V", std::slice::from_ref(&e.potential_energy)),
    ])?;
    let out = json!({
        "model": model.id(),
        "coordinates": coordinate_names(model),
        "q": q,
        "qd": qd,
        "params": params_json(model, &params),
        "M": matrix_json(&e.mass_matrix),
        "C": matrix_json(&e.coriolis_matrix),
        "G": e.gravity_vector.as_slice(),
        "Mdot": matrix_json(&e.mass_matrix_dot),
        "T": e.kinetic_energy,
        "V": e.potential_energy,
        "inputs": input_names(model),
        "u": u,
        "B": matrix_json(&input),
        "tau": tau,
    });
    print_json(&out)
}

fn input_names(model: &dyn Model) -> Vec<&'static str> {
    model.inputs().iter().map(|i| i.name).collect()
}

fn linearize(a: &LinearizeArgs) -> Result<(), String> {
    let model = a.model;
    let params = parameter_values(model, &a.params.param)?;
    let q = a.q.as_ref().map_or_else(
        || {
            model
                .coordinates()
                .iter()
                .map(|c| rest_position(&c.domain))
                .collect()
        },
        |v| v.0.clone(),
    );
    // M and G at rest: M must be finite for the linearisation to mean anything, and the default
    // inputs hold the actuated coordinates against gravity, u = B_inᵀ G(q).
    let at_rest = model
        .evaluate(&params, &q, &vec![0.0; q.len()])
        .map_err(|e| e.to_string())?;
    require_finite(&[
        ("M", at_rest.mass_matrix.as_slice()),
        ("G", at_rest.gravity_vector.as_slice()),
    ])?;
    let g = at_rest.gravity_vector;
    let input = model.input_matrix(&params, &q).map_err(|e| e.to_string())?;
    let qd =
        a.qd.as_ref()
            .map_or_else(|| vec![0.0; q.len()], |v| v.0.clone());
    let u = match &a.u {
        Some(u) => u.resolve(model)?,
        None => equilibrium_inputs(model, &params, &q, &qd, &input, &g)?,
    };
    let lin = model
        .linearize(&params, &q, &qd, &u)
        .map_err(|e| e.to_string())?;
    require_finite(&[
        ("A", lin.a.as_slice()),
        ("B", lin.b.as_slice()),
        ("q̈", lin.acceleration.as_slice()),
    ])?;
    let scale = 1.0 + g.amax() + (&input * DVector::from_column_slice(&u)).amax();
    if a.qd.is_none() && lin.acceleration.amax() > 1e-9 * scale {
        return Err(format!(
            "(q, u) is not an equilibrium: q̈ = {:?}; choose q with the unactuated coordinates at rest, or give --u",
            lin.acceleration.as_slice()
        ));
    }
    let inputs = input_names(model);
    let point = json!({ "q": &q, "qd": &qd, "u": &u });
    // the point is an equilibrium exactly when no --qd was given: it was checked above
    let label = if a.qd.is_none() {
        "equilibrium"
    } else {
        "point"
    };
    let out = json!({
        "model": model.id(),
        "coordinates": coordinate_names(model),
        "state": "x = [q; qd]",
        "inputs": inputs,
        label: point,
        "acceleration": lin.acceleration.as_slice(),
        "params": params_json(model, &params),
        "A": matrix_json(&lin.a),
        "B": matrix_json(&lin.b),
        "controllability_rank": lin.controllability_rank(),
        "state_dimension": 2 * q.len(),
    });
    print_json(&out)
}

/// The inputs that best hold (q, q̇) still, B u = G + C q̇ − τ(q, q̇, 0), by least squares
/// (B need not be square); an error naming the coordinates they cannot hold.
fn equilibrium_inputs(
    model: &dyn Model,
    params: &[f64],
    q: &[f64],
    qd: &[f64],
    input: &DMatrix<f64>,
    gravity: &DVector<f64>,
) -> Result<Vec<f64>, String> {
    let m = input.ncols();
    // without inputs there is nothing to solve; the caller's q̈ check says whether q holds
    if m == 0 {
        return Ok(Vec::new());
    }
    let unforced = model
        .generalized_forces(params, q, qd, &vec![0.0; m])
        .map_err(|e| e.to_string())?;
    let moving = model.evaluate(params, q, qd).map_err(|e| e.to_string())?;
    let needed = gravity + &moving.coriolis_matrix * DVector::from_column_slice(qd)
        - DVector::from_column_slice(&unforced);
    let svd = input.clone().svd(true, true);
    let u = svd
        .solve(
            &needed,
            1e-12 * svd.singular_values.max().max(f64::MIN_POSITIVE),
        )
        .map_err(|e| e.to_owned())?;
    let residual = input * &u - &needed;
    let tolerance = 1e-9 * (1.0 + needed.amax());
    let unheld: Vec<usize> = (0..q.len())
        .filter(|&i| residual[i].abs() > tolerance)
        .collect();
    if qd.iter().all(|v| *v == 0.0) && !unheld.is_empty() {
        let forces: Vec<f64> = unheld.iter().map(|&i| residual[i]).collect();
        let names: Vec<&str> = unheld
            .iter()
            .map(|&i| model.coordinates()[i].name)
            .collect();
        return Err(format!(
            "(q, u) is not an equilibrium: no inputs hold q, the best (least-squares) ones \
             leave a force of {forces:?} on {}; choose q with the unactuated coordinates at rest, \
             or give --u",
            names.join(", ")
        ));
    }
    Ok(u.iter().copied().collect())
}

/// Where a coordinate rests by default: 0 when the domain allows it, else inside the domain.
fn rest_position(domain: &Interval) -> f64 {
    if domain.contains(0.0) {
        return 0.0;
    }
    match (domain.lower, domain.upper) {
        (Some(lo), Some(hi)) => 0.5 * (lo + hi),
        (Some(lo), None) => lo + 1.0,
        (None, Some(hi)) => hi - 1.0,
        (None, None) => 0.0,
    }
}

/// Refuses results with an infinite or NaN entry, naming every such quantity: JSON has no such
/// numbers, and an overflow is not an answer.
fn require_finite(quantities: &[(&str, &[f64])]) -> Result<(), String> {
    let bad: Vec<&str> = quantities
        .iter()
        .filter(|(_, values)| values.iter().any(|x| !x.is_finite()))
        .map(|(name, _)| *name)
        .collect();
    match bad.as_slice() {
        [] => Ok(()),
        [one] => Err(format!(
            "{one} is not finite (overflow or NaN) at this state; use smaller values"
        )),
        [first @ .., last] => Err(format!(
            "{} and {last} are not finite (overflow or NaN) at this state; use smaller values",
            first.join(", ")
        )),
    }
}

// ---------------------------------------------------------------------------------------------
// `crane show`

/// The domain as written in the model file, or "unbounded".
fn domain_text(domain: &Interval) -> &'static str {
    if domain.text.is_empty() {
        "unbounded"
    } else {
        domain.text
    }
}

fn describe_text(model: &dyn Model) -> String {
    let header = table(&[
        vec!["id", model.id()],
        vec!["type", model.name()],
        vec!["source", model.source()],
    ]);
    let mut coordinates = vec![vec!["name", "unit", "domain", "actuated", "doc"]];
    coordinates.extend(model.coordinates().iter().map(|c| {
        vec![
            c.name,
            unit_text(c.unit),
            domain_text(&c.domain),
            if c.actuated { "yes" } else { "no" },
            c.doc,
        ]
    }));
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
    format!(
        "{}\n\n{header}\ncoordinates\n{}\nparameters\n{}",
        model.title(),
        indent(&table(&coordinates)),
        indent(&table(&parameters)),
    )
}

fn unit_text(unit: &str) -> &str {
    if unit.is_empty() { "-" } else { unit }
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
            if c + 1 < row.len() {
                let pad = widths[c] - cell.chars().count();
                line.push_str(cell);
                line.push_str(&" ".repeat(pad + 2));
            } else {
                line.push_str(cell);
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

fn describe_json(model: &dyn Model) -> Value {
    json!({
        "id": model.id(),
        "title": model.title(),
        "type": model.name(),
        "source": model.source(),
        "coordinates": model.coordinates().iter().map(coordinate_json).collect::<Vec<_>>(),
        "parameters": model.parameters().iter().map(parameter_json).collect::<Vec<_>>(),
    })
}

/// A coordinate; its domain is `null` when unbounded.
fn coordinate_json(c: &CoordinateInfo) -> Value {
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
        "actuated": c.actuated,
        "doc": c.doc,
    })
}

fn parameter_json(p: &ParameterInfo) -> Value {
    json!({ "name": p.name, "unit": p.unit, "default": p.default, "doc": p.doc })
}

// ---------------------------------------------------------------------------------------------
// Output

fn coordinate_names(model: &dyn Model) -> Vec<&'static str> {
    model.coordinates().iter().map(|c| c.name).collect()
}

fn params_json(model: &dyn Model, values: &[f64]) -> Map<String, Value> {
    model
        .parameters()
        .iter()
        .zip(values)
        .map(|(info, v)| (info.name.to_owned(), json!(v)))
        .collect()
}

fn matrix_json(m: &DMatrix<f64>) -> Value {
    // + 0.0 turns -0.0 into 0.0, which reads better and compares equal anyway
    Value::Array(
        (0..m.nrows())
            .map(|r| json!((0..m.ncols()).map(|c| m[(r, c)] + 0.0).collect::<Vec<_>>()))
            .collect(),
    )
}

fn print_json(value: &Value) -> Result<(), String> {
    print_text(&format!("{value}\n"))
}

/// Writes to stdout; a closed pipe (`crane ... | head`) is not an error.
fn print_text(text: &str) -> Result<(), String> {
    use std::io::Write;
    match std::io::stdout().lock().write_all(text.as_bytes()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
            Err(format!("cannot write the output: {e}"))
        }
        _ => Ok(()),
    }
}

fn laws() -> Result<(), String> {
    for law in crane_sim::laws::all() {
        println!("{}  ({})", law.name, law.models.join(", "));
        println!("    {}", law.doc);
        println!("    gains: {}", law.gains.join(", "));
        println!("    source: {}", law.source);
    }
    Ok(())
}

/// Exit status 0 when every run completed, 1 when one ended early (its files still written),
/// 2 on a bad scenario or an output error.
fn simulate(args: &SimulateArgs) -> ExitCode {
    let mut sections = Vec::new();
    let mut status = ExitCode::SUCCESS;
    for path in &args.scenarios {
        match simulate_one(path, &args.out) {
            Ok((section, completed)) => {
                sections.push(section);
                if !completed {
                    status = ExitCode::from(1);
                }
            }
            Err(message) => {
                eprintln!("{message}");
                return ExitCode::from(2);
            }
        }
    }
    if let Some(file) = &args.markdown {
        let text = crane_sim::report::markdown_document(&sections);
        if let Err(e) = std::fs::write(file, text) {
            eprintln!("error: {}: {e}", file.display());
            return ExitCode::from(2);
        }
        println!("{}", file.display());
    }
    status
}

/// Runs one scenario, writes its files into `out`; the markdown section (its image relative to
/// the markdown document, which sits beside `out`) and whether it completed.
fn simulate_one(path: &std::path::Path, out: &std::path::Path) -> Result<(String, bool), String> {
    use std::io::{IsTerminal, Write};
    let scenario = crane_sim::scenario::read_scenario(path)?;
    let mut controller = scenario
        .law()
        .map_err(|why| format!("error: {}: {why}", scenario.path))?;
    let terminal = std::io::stderr().is_terminal();
    let duration = scenario.setup.duration;
    let started = std::time::Instant::now();
    let mut last = started;
    let mut progress = |t: f64| {
        if terminal && last.elapsed().as_millis() >= 100 {
            last = std::time::Instant::now();
            eprint!("\r{}: t = {t:.2} of {duration} s", scenario.name);
            let _ = std::io::stderr().flush();
        }
    };
    let trajectory = crane_sim::simulate::simulate(
        scenario.model.id(),
        &scenario.setup,
        controller.as_mut(),
        &mut progress,
    )
    .ok_or_else(|| format!("error: no model `{}`", scenario.model.id()))?;
    if terminal && started.elapsed().as_millis() >= 100 {
        eprint!("\r\x1b[K");
    }
    let summary = crane_sim::metrics::summary(&scenario, &trajectory);
    for file in crane_sim::report::write_all(out, &scenario, &trajectory, &summary)
        .map_err(|why| format!("error: {why}"))?
    {
        println!("{}", file.display());
    }
    if let Err(error) = &trajectory.ending {
        eprintln!("error: {}: the run ended early {error}", scenario.path);
    }
    let folder = out
        .file_name()
        .map_or(String::new(), |f| f.to_string_lossy().into_owned());
    let image = format!("{folder}/{}.svg", scenario.name);
    let section = crane_sim::report::markdown_section(&scenario, &trajectory, &image);
    Ok((section, trajectory.ending.is_ok()))
}
