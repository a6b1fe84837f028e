//! The control-law interface: in, the time and the measured state; out, the plant's inputs
//! (the model's, then any extra actuators); and what a law is declared and built with.
//!
//! This module depends on no other of the crate (only on the problem type of `crane-ocp`): the laws (`laws`, one module per paper,
//! with the registry that finds them by name) are written against it, and the scenario
//! reader resolves a file's law through that registry into a [`ControllerSpec`].

use crane_models::Model;
use crane_ocp::Predictive;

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

    /// Why the last call gave no input (non-finite entries), where the law knows.
    fn failure(&self) -> Option<String> {
        None
    }

    /// For a law that solves a problem at every sample: what the solves did.
    fn solver_report(&self) -> Option<SolverReport> {
        None
    }
}

/// What a law's solves at its samples did over a run.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct SolverReport {
    /// The samples solved.
    pub samples: usize,
    /// Samples whose solve stopped at its iteration limit short of its tolerance (with the
    /// real-time iteration, every sample not already at a KKT point).
    pub iteration_limit: usize,
    /// Samples where no step decreased the merit function (the plan kept is the last iterate).
    pub line_search_failed: usize,
    /// Samples whose QP had no solution, e.g. a measured state from which the state bounds
    /// cannot be met at the next node; the shifted plan's input is applied.
    pub qp_failed: usize,
    /// SQP iterations per sample: the median and the most.
    pub median_iterations: f64,
    /// The most SQP iterations of one sample.
    pub max_iterations: usize,
    /// Wall-clock time per sample, s: the median.
    pub median_seconds: f64,
    /// The longest sample, s.
    pub max_seconds: f64,
}

impl SolverReport {
    /// The report of `steps`; `None` before the first.
    pub fn of(steps: &[crane_ocp::predictive::Step]) -> Option<SolverReport> {
        if steps.is_empty() {
            return None;
        }
        use crane_ocp::sqp::Status;
        let count =
            |which: &dyn Fn(&Status) -> bool| steps.iter().filter(|s| which(&s.status)).count();
        let median = |mut v: Vec<f64>| {
            v.sort_by(f64::total_cmp);
            let k = v.len();
            if k % 2 == 1 {
                v[k / 2]
            } else {
                0.5 * (v[k / 2 - 1] + v[k / 2])
            }
        };
        Some(SolverReport {
            samples: steps.len(),
            iteration_limit: count(&|s| matches!(s, Status::MaxIterations)),
            line_search_failed: count(&|s| matches!(s, Status::LineSearchFailed)),
            qp_failed: count(&|s| matches!(s, Status::QpFailed(_))),
            median_iterations: median(steps.iter().map(|s| s.iterations as f64).collect()),
            max_iterations: steps.iter().map(|s| s.iterations).max().unwrap_or(0),
            median_seconds: median(steps.iter().map(|s| s.seconds).collect()),
            max_seconds: steps.iter().map(|s| s.seconds).fold(0.0, f64::max),
        })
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
    /// The gains, in the order of `gain_names`.
    pub gains: &'a [f64],
    /// The names of the gains, as the law declares them for this model.
    pub gain_names: &'a [String],
    /// Actuators the plant has beyond the model's inputs (unit forces on these coordinates),
    /// whose inputs come after the model's.
    pub actuators: &'a [usize],
    /// The law's declaration.
    pub law: &'static Law,
    /// The receding-horizon problem of `[controller.nmpc]`, for a law that takes one.
    pub predictive: Option<&'a Predictive>,
}

impl Design<'_> {
    /// The gain named `name`. Every law asks only for gains it declares; the scenario reader
    /// checks that a scenario gives exactly those, so a miss here is a bug in the law, caught
    /// by the test that builds every law.
    pub fn gain(&self, name: &str) -> f64 {
        let index = self.gain_names.iter().position(|g| g == name);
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
    /// Its gains, in the order of `gain_names`.
    pub gains: Vec<f64>,
    /// The names of its gains for the scenario's model.
    pub gain_names: Vec<String>,
    /// The parameters the law believes, in model order.
    pub believed: Vec<f64>,
    /// `[controller.nmpc]`, for a law that takes it.
    pub predictive: Option<Predictive>,
}

/// The models a law controls.
#[derive(Clone, Copy, Debug)]
pub enum Models {
    /// The models of its paper, by id.
    Only(&'static [&'static str]),
    /// Every model with inputs: the law uses nothing but the model's own equations.
    Any,
}

impl Models {
    /// Whether the law controls `model`.
    pub fn includes(&self, model: &dyn Model) -> bool {
        match self {
            Models::Only(ids) => ids.contains(&model.id()),
            Models::Any => !model.inputs().is_empty(),
        }
    }

    /// The models as `crane laws` shows them.
    pub fn describe(&self) -> String {
        match self {
            Models::Only(ids) => ids.join(", "),
            Models::Any => "any model with inputs".to_owned(),
        }
    }
}

/// What a law is tuned with.
#[derive(Clone, Copy)]
pub enum Gains {
    /// Scalar gains by the paper's names, the same for every model.
    Named(&'static [&'static str]),
    /// Scalar gains whose names follow the model's coordinates and inputs.
    PerModel {
        /// The names for a model, in the law's order.
        names: fn(&dyn Model) -> Vec<String>,
        /// The pattern, as `crane laws` shows it.
        pattern: &'static str,
    },
    /// No scalar gains: a receding-horizon problem in `[controller.nmpc]`.
    Predictive,
}

impl Gains {
    /// The gains' names for `model`, in the law's order.
    pub fn names(&self, model: &dyn Model) -> Vec<String> {
        match self {
            Gains::Named(names) => names.iter().map(|n| (*n).to_owned()).collect(),
            Gains::PerModel { names, .. } => names(model),
            Gains::Predictive => Vec::new(),
        }
    }

    /// The gains as `crane laws` shows them.
    pub fn describe(&self) -> String {
        match self {
            Gains::Named(names) => names.join(", "),
            Gains::PerModel { pattern, .. } => (*pattern).to_owned(),
            Gains::Predictive => "none: the problem of [controller.nmpc]".to_owned(),
        }
    }
}

/// A control law as the registry lists it.
pub struct Law {
    /// The name scenario files use.
    pub name: &'static str,
    /// The models it controls.
    pub models: Models,
    /// What it is tuned with.
    pub gains: Gains,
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
