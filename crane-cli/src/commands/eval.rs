//! `crane eval MODEL --q ... [--qd ...] [--u ...] [--param ...]`: every quantity of the
//! equations of motion at one state and input, as one JSON object.

use crate::Error;
use crate::args::{InputValues, ParamArgs, Values, parse_inputs, parse_model, parse_values};
use crate::output::{
    coordinate_names, input_names, matrix_json, params_json, print_json, require_finite,
};
use crane_models::Model;
use serde_json::json;

/// The long help of `crane eval`.
pub const ABOUT: &str = "Print, at one state (q, q̇) and input u, as one JSON object: M, C, \
    G and Mdot (row-major lists of rows), T and V; the inputs' names (`inputs`), u, B (N rows \
    of one entry per input) and tau = B u + Q(q, q̇) − ∂D/∂q̇; and qdd, the accelerations \
    M⁻¹(tau − C q̇ − G) the model has there; with the coordinates and the parameters used. \
    A state outside a coordinate's domain, a wrong number of values, an M that is not \
    positive definite or a result that is not finite is an error.";

/// Arguments of `crane eval`.
#[derive(clap::Args)]
pub struct Args {
    /// Model id, as printed by `crane list`
    #[arg(value_name = "MODEL", value_parser = parse_model)]
    model: &'static dyn Model,
    /// Generalized coordinates q, one value per coordinate in `crane show` order
    #[arg(long = "q", value_name = "V1,V2,...", allow_hyphen_values = true, value_parser = parse_values)]
    q: Values,
    /// Generalized velocities q̇, one per coordinate [default: all 0]
    #[arg(long = "qd", value_name = "V1,V2,...", allow_hyphen_values = true, value_parser = parse_values)]
    qd: Option<Values>,
    /// Inputs u, in `crane show` order (`V1,V2,...`) or by name (`NAME=V,...`, the rest 0)
    /// [default: all 0]
    #[arg(long = "u", value_name = "V1,... | NAME=V,...", allow_hyphen_values = true, value_parser = parse_inputs)]
    u: Option<InputValues>,
    #[command(flatten)]
    params: ParamArgs,
}

/// Prints the evaluation.
pub fn run(a: &Args) -> Result<(), Error> {
    let model = a.model;
    let params = a.params.values(model)?;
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
        ("M", e.mass_matrix.as_slice()),
        ("C", e.coriolis_matrix.as_slice()),
        ("G", e.gravity_vector.as_slice()),
        ("Mdot", e.mass_matrix_dot.as_slice()),
        ("T", std::slice::from_ref(&e.kinetic_energy)),
        ("V", std::slice::from_ref(&e.potential_energy)),
        ("B", input.as_slice()),
        ("tau", &tau),
    ])?;
    let qdd = model
        .forward_dynamics(&params, q, &qd, &tau)
        .map_err(|e| format!("qdd: {e}"))?;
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
        "qdd": qdd,
    });
    Ok(print_json(&out)?)
}
