//! `crane linearize MODEL [--q ...] [--qd ...] [--u ...] [--param ...]`: A = ∂f/∂x and
//! B = ∂f/∂u of ẋ = f(x, u) about an equilibrium or any state, with the controllability
//! rank, as one JSON object.

use crate::Error;
use crate::args::{InputValues, ParamArgs, Values, parse_inputs, parse_model, parse_values};
use crate::output::{
    coordinate_names, input_names, matrix_json, params_json, print_json, require_finite,
};
use crane_models::Model;
use crane_models::equilibrium::{
    equilibrium_inputs, find_equilibrium, holding_inputs, rest_configuration,
};
use nalgebra::DVector;
use serde_json::json;

/// The long help of `crane linearize`.
pub const ABOUT: &str = "Print A = ∂f/∂x and B = ∂f/∂u of ẋ = f(x, u), x = [q; q̇], u the \
    model's inputs (M q̈ = B(q) u + Q(q, q̇) − ∂D/∂q̇ − C q̇ − G), with the controllability rank \
    and the point used, as one JSON object. Without --qd the point is an equilibrium \
    (q̇ = 0). With neither --q nor --u it is found: the rest configuration (each coordinate \
    0, or inside its domain) with the least-squares inputs that hold it, or, where no inputs \
    can hold it (a payload in a steady wind), the nearby equilibrium in which the coordinates \
    no input drives deflect. With --q, u holds that q (B u = G − Q(q, 0) by least squares) and \
    a q no inputs can hold is refused, naming the coordinates left unbalanced; with --u, that \
    u is used and must hold q. With --qd the linearisation is about that state, moving or not, \
    and q̈ there is printed as `acceleration`.";

/// Arguments of `crane linearize`.
#[derive(clap::Args)]
pub struct Args {
    /// Model id, as printed by `crane list`
    #[arg(value_name = "MODEL", value_parser = parse_model)]
    model: &'static dyn Model,
    /// Coordinates q of the equilibrium, one per coordinate [default: found near rest]
    #[arg(long = "q", value_name = "V1,V2,...", allow_hyphen_values = true, value_parser = parse_values)]
    q: Option<Values>,
    /// Generalized velocities q̇ of a moving point to linearise about [default: an equilibrium]
    #[arg(long = "qd", value_name = "V1,V2,...", allow_hyphen_values = true, value_parser = parse_values)]
    qd: Option<Values>,
    /// Inputs u, in `crane show` order (`V1,V2,...`) or by name (`NAME=V,...`, the rest 0)
    /// [default: the least-squares inputs holding q against gravity and the applied forces]
    #[arg(long = "u", value_name = "V1,... | NAME=V,...", allow_hyphen_values = true, value_parser = parse_inputs)]
    u: Option<InputValues>,
    #[command(flatten)]
    params: ParamArgs,
}

/// Prints the linearisation.
pub fn run(a: &Args) -> Result<(), Error> {
    let model = a.model;
    let params = a.params.values(model)?;
    let given_u = a.u.as_ref().map(|u| u.resolve(model)).transpose()?;
    let moving = a.qd.is_some();
    // M and G where the search starts: neither can be found from an M or G that overflows
    let start =
        a.q.as_ref()
            .map_or_else(|| rest_configuration(model), |v| v.0.clone());
    let at_rest = model
        .evaluate(&params, &start, &vec![0.0; start.len()])
        .map_err(|e| e.to_string())?;
    require_finite(&[
        ("M", at_rest.mass_matrix.as_slice()),
        ("G", at_rest.gravity_vector.as_slice()),
    ])?;
    let qd =
        a.qd.as_ref()
            .map_or_else(|| vec![0.0; start.len()], |v| v.0.clone());
    let (q, u) = match (a.q.is_some(), given_u) {
        (_, Some(u)) => (start, u),
        // about a moving state: the inputs that best hold it, whatever they leave over
        (_, None) if moving => {
            let held = holding_inputs(model, &params, &start, &qd).map_err(|e| e.to_string())?;
            (start, held.inputs)
        }
        (true, None) => {
            let u = equilibrium_inputs(model, &params, &start).map_err(|e| {
                format!("{e}; choose q with the undriven coordinates where they rest, or give --u")
            })?;
            (start, u)
        }
        (false, None) => {
            let e = find_equilibrium(model, &params, &start)
                .map_err(|e| format!("{e}; give --q and --u"))?;
            (e.q, e.u)
        }
    };
    let lin = model
        .linearize(&params, &q, &qd, &u)
        .map_err(|e| e.to_string())?;
    require_finite(&[
        ("A", lin.a.as_slice()),
        ("B", lin.b.as_slice()),
        ("q̈", lin.acceleration.as_slice()),
    ])?;
    if !moving {
        let g = model
            .gravity_vector(&params, &q)
            .map_err(|e| e.to_string())?;
        let input = model.input_matrix(&params, &q).map_err(|e| e.to_string())?;
        let pushed = (&input * DVector::from_column_slice(&u)).amax();
        let scale = 1.0 + g.iter().fold(0.0_f64, |m, v| m.max(v.abs())) + pushed;
        if lin.acceleration.amax() > 1e-9 * scale {
            return Err(Error::usage(format!(
                "(q, u) is not an equilibrium: q̈ = {:?}; leave out --u to have the inputs that hold q, or give --qd to linearise about a moving state",
                lin.acceleration.as_slice()
            )));
        }
    }
    let point = json!({ "q": &q, "qd": &qd, "u": &u });
    // the point is an equilibrium exactly when no --qd was given: it was checked above
    let label = if moving { "point" } else { "equilibrium" };
    let out = json!({
        "model": model.id(),
        "coordinates": coordinate_names(model),
        "state": "x = [q; qd]",
        "inputs": input_names(model),
        label: point,
        "acceleration": lin.acceleration.as_slice(),
        "params": params_json(model, &params),
        "A": matrix_json(&lin.a),
        "B": matrix_json(&lin.b),
        "controllability_rank": lin.controllability_rank(),
        "state_dimension": 2 * q.len(),
    });
    Ok(print_json(&out)?)
}
