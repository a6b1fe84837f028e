//! The control-law interface: in, the time and the measured state; out, the plant's inputs
//! (the model's, then any extra actuators); and what a law is declared and built with.
//!
//! This module depends on no other of the crate: the laws (`laws`, one module per paper,
//! with the registry that finds them by name) are written against it, and the scenario
//! reader resolves a file's law through that registry into a [`ControllerSpec`].

use crane_models::Model;

/// A control law: the plant's inputs u (the model's inputs, then any extra actuators) from the time and
/// the measured q and q̇. The target, the gains and the parameters the law believes are fixed
/// when it is built.
pub trait Controller {
    /// Writes u for time `t` and the measured state into `u`.
    fn inputs(&mut self, t: f64, q: &[f64], qd: &[f64], u: &mut [f64]);

    /// The paper's energy or Lyapunov function of the closed loop at a state, where it gives
    /// one: what its stability proof shows never increases.
    fn lyapunov(&self, _q: &[f64], _qd: &[f64]) -> Option<f64> {
        None
    }
}

/// What a law is built from.
pub struct Design<'a> {
    /// The model the law controls.
    pub model: &'static dyn Model,
    /// The parameter values the law believes (the plant's, unless a scenario says otherwise).
    pub params: &'a [f64],
    /// The set point, one value per coordinate.
    pub target: &'a [f64],
    /// The gains, in the order the law declares them.
    pub gains: &'a [f64],
    /// Actuators the plant has beyond the model's inputs (unit forces on these coordinates),
    /// whose inputs come after the model's.
    pub actuators: &'a [usize],
    /// The law's declaration, for looking gains up by name.
    pub law: &'static Law,
}

impl Design<'_> {
    /// The gain named `name`. Every law asks only for gains it declares; the scenario reader
    /// checks that a scenario gives exactly those, so a miss here is a bug in the law, caught
    /// by the test that builds every law.
    pub fn gain(&self, name: &str) -> f64 {
        let index = self.law.gains.iter().position(|g| *g == name);
        match index {
            Some(i) => self.gains[i],
            None => panic!("law `{}` reads the undeclared gain `{name}`", self.law.name),
        }
    }

    /// The believed value of the parameter `name`, which the model must have.
    pub fn param(&self, name: &str) -> f64 {
        let index = self.model.parameters().iter().position(|p| p.name == name);
        match index {
            Some(i) => self.params[i],
            None => panic!(
                "law `{}` reads `{name}`, not a parameter of `{}`",
                self.law.name,
                self.model.id()
            ),
        }
    }

    /// Refuses a plant with actuators beyond the model's inputs: the law was written for
    /// those alone.
    pub fn require_model_inputs(&self) -> Result<(), String> {
        if self.actuators.is_empty() {
            Ok(())
        } else {
            Err(format!(
                "the law drives the model's inputs ({}), not also actuators on {}",
                self.model
                    .inputs()
                    .iter()
                    .map(|i| i.name)
                    .collect::<Vec<_>>()
                    .join(", "),
                names(self.model, self.actuators)
            ))
        }
    }

    /// The target of the coordinate `name`, which the model must have.
    pub fn target_of(&self, name: &str) -> f64 {
        self.target[coordinate_index(self.model, name, self.law.name)]
    }
}

/// The position of coordinate `name` in `model`; a law naming a coordinate its model lacks is a
/// bug in the law.
pub fn coordinate_index(model: &dyn Model, name: &str, law: &str) -> usize {
    match model.coordinates().iter().position(|c| c.name == name) {
        Some(i) => i,
        None => panic!(
            "law `{law}` names `{name}`, not a coordinate of `{}`",
            model.id()
        ),
    }
}

/// The names of coordinates `indices` of `model`, comma-separated.
pub fn names(model: &dyn Model, indices: &[usize]) -> String {
    let all = model.coordinates();
    indices
        .iter()
        .map(|&i| all[i].name)
        .collect::<Vec<_>>()
        .join(", ")
}

/// The law of a scenario, resolved.
#[derive(Clone)]
pub struct ControllerSpec {
    /// The law.
    pub law: &'static Law,
    /// Its gains, in the law's order.
    pub gains: Vec<f64>,
    /// The parameters the law believes, in model order.
    pub believed: Vec<f64>,
}

/// A control law as the registry lists it.
pub struct Law {
    /// The name scenario files use.
    pub name: &'static str,
    /// The ids of the models it controls.
    pub models: &'static [&'static str],
    /// The gains it needs, by the paper's names.
    pub gains: &'static [&'static str],
    /// Paper and equations.
    pub source: &'static str,
    /// One line on what it does.
    pub doc: &'static str,
    /// What the paper claims of its [`Controller::lyapunov`] function along the closed loop.
    pub lyapunov: LyapunovClaim,
    /// Builds the law; an error says why the design failed (e.g. no stabilising LQR gain).
    pub build: fn(&Design) -> Result<Box<dyn Controller>, String>,
}

/// The paper's claim about a law's energy or Lyapunov function, which the tests check.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LyapunovClaim {
    /// It never increases along the closed loop, and the derivation bears that out.
    NonIncreasing,
    /// The paper claims it never increases, but for the law as printed it does
    /// (docs/errata.md): the tests assert that it increases somewhere.
    Refuted,
    /// The law has no such function.
    None,
}
