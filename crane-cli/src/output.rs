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

pub use crane_models::runtime::require_finite;

/// A progress bar of `length` steps on stderr, drawn only on a terminal (so pipes and CI logs
/// stay clean), in the style `template` of indicatif, named `prefix`.
pub fn progress_bar(length: u64, template: &str, prefix: &str) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new(length);
    bar.set_style(
        indicatif::ProgressStyle::with_template(template)
            .map(|s| s.progress_chars("=> "))
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    bar.set_prefix(prefix.to_owned());
    bar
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
