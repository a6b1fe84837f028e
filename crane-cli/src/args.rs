//! Argument values shared by the commands: in, the text of a flag; out, a checked value or a
//! message naming the flag's problem. Values that depend on the model (parameter names,
//! the number of inputs) are resolved once the model is known.

use crane_models::Model;
use crane_models::generated::MODELS;

/// A model id, as printed by `crane list`.
pub fn parse_model(id: &str) -> Result<&'static dyn Model, String> {
    MODELS
        .iter()
        .copied()
        .find(|m| m.id() == id)
        .ok_or_else(|| {
            let ids: Vec<&str> = MODELS.iter().map(|m| m.id()).collect();
            format!("unknown model `{id}`; models: {}", ids.join(", "))
        })
}

/// A comma-separated list of finite numbers. A type of its own so that clap takes the flag
/// once (a `Vec` would make it repeatable).
#[derive(Clone, Debug)]
pub struct Values(pub Vec<f64>);

/// Parses `V1,V2,...`.
pub fn parse_values(text: &str) -> Result<Values, String> {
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

/// `--u`: inputs by position or by name, checked against the model once it is known.
#[derive(Clone, Debug)]
pub enum InputValues {
    /// `V1,V2,...`, in `crane show` order.
    Positional(Vec<f64>),
    /// `NAME=V,...`, the rest 0.
    Named(Vec<(String, f64)>),
}

impl InputValues {
    /// One value per input of `model`, in order.
    pub fn resolve(&self, model: &dyn Model) -> Result<Vec<f64>, String> {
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

/// Parses `V1,V2,...` or `NAME=V,...`.
pub fn parse_inputs(text: &str) -> Result<InputValues, String> {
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
#[derive(Clone, Debug)]
pub struct ParamOverride {
    name: String,
    value: f64,
}

/// Parses `NAME=VALUE`.
pub fn parse_param(text: &str) -> Result<ParamOverride, String> {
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

/// `--param`, repeatable, once per parameter name.
#[derive(clap::Args, Clone, Debug)]
pub struct ParamArgs {
    /// Override one parameter's default (names and defaults: `crane show MODEL`); repeat for
    /// other parameters
    #[arg(long = "param", value_name = "NAME=VALUE", value_parser = parse_param)]
    pub param: Vec<ParamOverride>,
}

impl ParamArgs {
    /// The model's parameter values: its defaults with the overrides, each name at most once.
    pub fn values(&self, model: &dyn Model) -> Result<Vec<f64>, String> {
        let infos = model.parameters();
        let mut values: Vec<f64> = infos.iter().map(|p| p.default).collect();
        let mut given = vec![false; infos.len()];
        for o in &self.param {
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
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_must_be_finite_and_inputs_named_or_positional() {
        assert!(parse_values("1,-2.5,3e-3").is_ok());
        assert!(parse_values("1,nan").is_err());
        assert!(parse_values("inf").is_err());
        assert!(matches!(
            parse_inputs("1,2"),
            Ok(InputValues::Positional(_))
        ));
        assert!(matches!(parse_inputs("F_x=1"), Ok(InputValues::Named(_))));
        assert!(parse_inputs("F_x=1,2").is_err());
        assert!(parse_param("m=1,2").is_err());
        assert!(parse_param("m").is_err());
    }
}
