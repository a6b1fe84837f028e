//! What the commands print: in, results of the models; out, JSON or text on stdout, with a
//! closed pipe not an error and a value that is not finite refused with its reason.

use crane_models::Model;
use nalgebra::DMatrix;
use serde_json::{Map, Value, json};

/// The coordinate names of `model`, in order.
pub fn coordinate_names(model: &dyn Model) -> Vec<&'static str> {
    model.coordinates().iter().map(|c| c.name).collect()
}

/// The input names of `model`, in order.
pub fn input_names(model: &dyn Model) -> Vec<&'static str> {
    model.inputs().iter().map(|i| i.name).collect()
}

/// The parameters used, by name.
pub fn params_json(model: &dyn Model, values: &[f64]) -> Map<String, Value> {
    model
        .parameters()
        .iter()
        .zip(values)
        .map(|(info, v)| (info.name.to_owned(), json!(v)))
        .collect()
}

/// A matrix as a list of rows.
pub fn matrix_json(m: &DMatrix<f64>) -> Value {
    // + 0.0 turns -0.0 into 0.0, which reads better and compares equal anyway
    Value::Array(
        (0..m.nrows())
            .map(|r| json!((0..m.ncols()).map(|c| m[(r, c)] + 0.0).collect::<Vec<_>>()))
            .collect(),
    )
}

/// Prints one JSON value and a newline.
pub fn print_json(value: &Value) -> Result<(), String> {
    print_text(&format!("{value}\n"))
}

/// Writes to stdout; a closed pipe (`crane ... | head`) is not an error.
pub fn print_text(text: &str) -> Result<(), String> {
    use std::io::Write;
    match std::io::stdout().lock().write_all(text.as_bytes()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
            Err(format!("cannot write the output: {e}"))
        }
        _ => Ok(()),
    }
}

/// Refuses results with an infinite or NaN entry, naming every such quantity and why: JSON
/// has no such numbers, and neither an overflow nor an undefined value is an answer.
pub fn require_finite(quantities: &[(&str, &[f64])]) -> Result<(), String> {
    let bad: Vec<&str> = quantities
        .iter()
        .filter(|(_, values)| values.iter().any(|x| !x.is_finite()))
        .map(|(name, _)| *name)
        .collect();
    if bad.is_empty() {
        return Ok(());
    }
    let overflow = quantities
        .iter()
        .any(|(_, values)| values.iter().any(|x| x.is_infinite()));
    // NaN beside an infinity is most often that infinity times zero
    let why = if overflow {
        "they overflow f64: the state or parameters given are too large for this model"
    } else {
        "they are undefined (NaN): an expression of the model has no value here, such as a division by zero or the square root of a negative number; try another state or other parameters"
    };
    let verb = if bad.len() == 1 { "is" } else { "are" };
    Err(format!(
        "{} {verb} not finite at this state; {why}",
        listed(&bad)
    ))
}

fn listed(names: &[&str]) -> String {
    match names {
        [] => String::new(),
        [one] => (*one).to_owned(),
        [first @ .., last] => format!("{} and {last}", first.join(", ")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn non_finite_results_are_refused_with_what_is_wrong() {
        assert!(require_finite(&[("T", &[1.0])]).is_ok());
        let overflow = require_finite(&[("T", &[f64::INFINITY]), ("V", &[1.0])]).unwrap_err();
        assert!(
            overflow.starts_with("T is not finite at this state; they overflow"),
            "{overflow}"
        );
        let nan = require_finite(&[("B", &[f64::NAN]), ("tau", &[f64::NAN])]).unwrap_err();
        assert!(
            nan.starts_with("B and tau are not finite at this state; they are undefined (NaN)"),
            "{nan}"
        );
    }
}
