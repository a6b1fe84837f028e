//! `crane list` prints the model ids; `crane eval MODEL --q ... --qd ... [--param name=value ...]`
//! prints M, C, G, Ṁ, T and V at one state as JSON.

use crane_models::Model;
use crane_models::generated::MODELS;
use serde_json::{Map, Value, json};
use std::process::ExitCode;

const USAGE: &str = "usage:
  crane list
  crane eval MODEL --q v1,v2,... --qd v1,v2,... [--param name=value ...]";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("list") if args.len() == 1 => {
            for m in MODELS {
                println!("{}", m.id());
            }
            Ok(())
        }
        Some("eval") => eval(&args[1..]),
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

/// Parsed `eval` arguments. Values are taken verbatim after their flag, so negative
/// numbers (`--q -0.3,1e-3`) need no quoting.
struct EvalArgs {
    model: &'static dyn Model,
    q: Vec<f64>,
    qd: Vec<f64>,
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

fn parse_eval(args: &[String]) -> Result<EvalArgs, String> {
    let (id, rest) = args.split_first().ok_or("eval needs a model id")?;
    let model = find_model(id)?;
    let mut params: Vec<f64> = model.parameters().iter().map(|p| p.default).collect();
    let (mut q, mut qd) = (None, None);
    let mut i = 0;
    while i < rest.len() {
        let flag = rest[i].as_str();
        let value = rest
            .get(i + 1)
            .ok_or_else(|| format!("{flag} needs a value"))?;
        match flag {
            "--q" => q = Some(parse_list("--q", value)?),
            "--qd" => qd = Some(parse_list("--qd", value)?),
            "--param" => {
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
                params[index] = parse_list("--param", v)?
                    .into_iter()
                    .next()
                    .filter(|_| !v.contains(','))
                    .ok_or_else(|| format!("--param {name} takes one number"))?;
            }
            _ => return Err(format!("unknown option `{flag}`\n{USAGE}")),
        }
        i += 2;
    }
    let n = model.coordinates().len();
    let q = q.ok_or("eval needs --q")?;
    let qd = qd.unwrap_or_else(|| vec![0.0; n]);
    Ok(EvalArgs {
        model,
        q,
        qd,
        params,
    })
}

fn matrix_json(m: &nalgebra::DMatrix<f64>) -> Value {
    Value::Array(
        (0..m.nrows())
            .map(|r| json!((0..m.ncols()).map(|c| m[(r, c)]).collect::<Vec<_>>()))
            .collect(),
    )
}

fn eval(args: &[String]) -> Result<(), String> {
    let a = parse_eval(args)?;
    let e = a
        .model
        .evaluate(&a.params, &a.q, &a.qd)
        .map_err(|e| e.to_string())?;
    let mut params = Map::new();
    for (info, v) in a.model.parameters().iter().zip(&a.params) {
        params.insert(info.name.to_owned(), json!(v));
    }
    let out = json!({
        "model": a.model.id(),
        "coordinates": a.model.coordinates().iter().map(|c| c.name).collect::<Vec<_>>(),
        "q": a.q,
        "qd": a.qd,
        "params": params,
        "M": matrix_json(&e.mass_matrix),
        "C": matrix_json(&e.coriolis_matrix),
        "G": e.gravity_vector.iter().copied().collect::<Vec<_>>(),
        "Mdot": matrix_json(&e.mass_matrix_dot),
        "T": e.kinetic_energy,
        "V": e.potential_energy,
    });
    println!("{out}");
    Ok(())
}
