//! `crane list` prints the model ids; `crane eval MODEL ...` prints M, C, G, Ṁ, T and V at one
//! state as JSON; `crane linearize MODEL ...` prints A, B and the controllability rank of the
//! linearisation about an equilibrium.

use crane_models::Model;
use crane_models::generated::MODELS;
use nalgebra::{DMatrix, DVector};
use serde_json::{Map, Value, json};
use std::process::ExitCode;

const USAGE: &str = "usage:
  crane list
  crane eval MODEL --q v1,v2,... [--qd v1,v2,...] [--param name=value ...]
  crane linearize MODEL [--q v1,v2,...] [--u v1,...] [--param name=value ...]";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("list") if args.len() == 1 => {
            for m in MODELS {
                println!("{}", m.id());
            }
            Ok(())
        }
        Some("eval") => parse(&args[1..], &["--q", "--qd", "--param"]).and_then(|a| eval(&a)),
        Some("linearize") => {
            parse(&args[1..], &["--q", "--u", "--param"]).and_then(|a| linearize(&a))
        }
        _ => Err(USAGE.to_owned()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::from(2)
        }
    }
}

fn find_model(id: &str) -> Result<&'static dyn Model, String> {
    MODELS
        .iter()
        .copied()
        .find(|m| m.id() == id)
        .ok_or_else(|| {
            let ids: Vec<&str> = MODELS.iter().map(|m| m.id()).collect();
            format!("unknown model `{id}`; models: {}", ids.join(", "))
        })
}

/// Parsed arguments. Values are taken verbatim after their flag, so negative numbers
/// (`--q -0.3,1e-3`) need no quoting.
struct Args {
    model: &'static dyn Model,
    q: Option<Vec<f64>>,
    qd: Option<Vec<f64>>,
    u: Option<Vec<f64>>,
    params: Vec<f64>,
}

fn parse_list(flag: &str, text: &str) -> Result<Vec<f64>, String> {
    text.split(',')
        .map(|v| {
            let v = v.trim();
            v.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| format!("{flag}: `{v}` is not a finite number"))
        })
        .collect()
}

fn parse(args: &[String], allowed: &[&str]) -> Result<Args, String> {
    let (id, rest) = args
        .split_first()
        .ok_or_else(|| format!("a model id is missing\n{USAGE}"))?;
    let model = find_model(id)?;
    let mut parsed = Args {
        model,
        q: None,
        qd: None,
        u: None,
        params: model.parameters().iter().map(|p| p.default).collect(),
    };
    let mut i = 0;
    while i < rest.len() {
        let flag = rest[i].as_str();
        if !allowed.contains(&flag) {
            return Err(format!("unknown option `{flag}`\n{USAGE}"));
        }
        let value = rest
            .get(i + 1)
            .ok_or_else(|| format!("{flag} needs a value"))?;
        match flag {
            "--q" => parsed.q = Some(parse_list(flag, value)?),
            "--qd" => parsed.qd = Some(parse_list(flag, value)?),
            "--u" => parsed.u = Some(parse_list(flag, value)?),
            _ => {
                let (name, v) = value
                    .split_once('=')
                    .ok_or_else(|| format!("--param takes name=value, found `{value}`"))?;
                let index = model
                    .parameters()
                    .iter()
                    .position(|p| p.name == name.trim())
                    .ok_or_else(|| {
                        let names: Vec<&str> = model.parameters().iter().map(|p| p.name).collect();
                        format!(
                            "`{}` has no parameter `{name}`; parameters: {}",
                            model.id(),
                            names.join(", ")
                        )
                    })?;
                match parse_list(flag, v)?.as_slice() {
                    [x] => parsed.params[index] = *x,
                    _ => return Err(format!("--param {name} takes one number")),
                }
            }
        }
        i += 2;
    }
    Ok(parsed)
}

fn matrix_json(m: &DMatrix<f64>) -> Value {
    // + 0.0 turns -0.0 into 0.0, which reads better and compares equal anyway
    Value::Array(
        (0..m.nrows())
            .map(|r| json!((0..m.ncols()).map(|c| m[(r, c)] + 0.0).collect::<Vec<_>>()))
            .collect(),
    )
}

fn params_json(a: &Args) -> Map<String, Value> {
    a.model
        .parameters()
        .iter()
        .zip(&a.params)
        .map(|(info, v)| (info.name.to_owned(), json!(v)))
        .collect()
}

fn coordinates(model: &dyn Model) -> Vec<&'static str> {
    model.coordinates().iter().map(|c| c.name).collect()
}

fn eval(a: &Args) -> Result<(), String> {
    let q = a.q.clone().ok_or("eval needs --q")?;
    let qd = a.qd.clone().unwrap_or_else(|| vec![0.0; q.len()]);
    let e = a
        .model
        .evaluate(&a.params, &q, &qd)
        .map_err(|e| e.to_string())?;
    let out = json!({
        "model": a.model.id(),
        "coordinates": coordinates(a.model),
        "q": q,
        "qd": qd,
        "params": params_json(a),
        "M": matrix_json(&e.mass_matrix),
        "C": matrix_json(&e.coriolis_matrix),
        "G": e.gravity_vector.iter().copied().collect::<Vec<_>>(),
        "Mdot": matrix_json(&e.mass_matrix_dot),
        "T": e.kinetic_energy,
        "V": e.potential_energy,
    });
    print_json(&out)
}

/// Prints one JSON document; a closed pipe (`crane ... | head`) is not an error.
fn print_json(value: &Value) -> Result<(), String> {
    use std::io::Write;
    match writeln!(std::io::stdout().lock(), "{value}") {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
            Err(format!("cannot write the output: {e}"))
        }
        _ => Ok(()),
    }
}

/// Where a coordinate rests by default: 0 when the domain allows it, else inside the domain.
fn rest_position(domain: &crane_models::runtime::Interval) -> f64 {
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

fn linearize(a: &Args) -> Result<(), String> {
    let model = a.model;
    let q = a.q.clone().unwrap_or_else(|| {
        model
            .coordinates()
            .iter()
            .map(|c| rest_position(&c.domain))
            .collect()
    });
    let input = model.input_matrix();
    // Default inputs hold the actuated coordinates against gravity: u = B_inᵀ G(q).
    let g = DVector::from_vec(
        model
            .gravity_vector(&a.params, &q)
            .map_err(|e| e.to_string())?,
    );
    let u =
        a.u.clone()
            .unwrap_or_else(|| (input.transpose() * &g).iter().copied().collect());
    let lin = model
        .linearize(&a.params, &q, &u)
        .map_err(|e| e.to_string())?;
    let scale = 1.0 + g.amax() + (&input * DVector::from_column_slice(&u)).amax();
    if lin.acceleration.amax() > 1e-9 * scale {
        return Err(format!(
            "(q, u) is not an equilibrium: q̈ = {:?}; choose q with the unactuated coordinates at rest, or give --u",
            lin.acceleration.as_slice()
        ));
    }
    let inputs: Vec<&str> = model
        .coordinates()
        .iter()
        .filter(|c| c.actuated)
        .map(|c| c.name)
        .collect();
    let out = json!({
        "model": model.id(),
        "coordinates": coordinates(model),
        "state": "x = [q; qd]",
        "inputs": inputs,
        "equilibrium": { "q": q, "qd": vec![0.0; q.len()], "u": u },
        "params": params_json(a),
        "A": matrix_json(&lin.a),
        "B": matrix_json(&lin.b),
        "controllability_rank": lin.controllability_rank(),
        "state_dimension": 2 * q.len(),
    });
    print_json(&out)
}
