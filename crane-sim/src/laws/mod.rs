//! The control laws: those for any model (`generic`) and the papers', one module per paper, each a list of [`Law`]s behind the one
//! [`Controller`] trait, and the registry that finds and builds them: in, a law's name or a
//! [`ControllerSpec`]; out, the law. Depends on `controller` (and `riccati`) alone.

use crate::controller::{Controller, ControllerSpec, Design, Law};
use crane_models::Model;

pub mod ambrosino_garone;
pub mod cibicik;
pub mod egeland;
pub mod generic;
pub mod laus;
pub mod vrabel;

/// Every paper's laws, and the laws for any model.
const PAPERS: &[&[Law]] = &[
    generic::LAWS,
    ambrosino_garone::LAWS,
    cibicik::LAWS,
    egeland::LAWS,
    laus::LAWS,
    vrabel::LAWS,
];

/// Every law, paper by paper.
pub fn all() -> impl Iterator<Item = &'static Law> {
    PAPERS.iter().flat_map(|laws| laws.iter())
}

/// The law named `name`.
pub fn find(name: &str) -> Option<&'static Law> {
    all().find(|law| law.name == name)
}

/// The law of `spec` built for `model`, `target` and the plant's extra actuators (beyond the
/// model's inputs).
pub fn build(
    spec: &ControllerSpec,
    model: &'static dyn Model,
    target: &[f64],
    actuators: &[usize],
) -> Result<Box<dyn Controller>, String> {
    let design = Design {
        model,
        params: &spec.believed,
        target,
        gains: &spec.gains,
        gain_names: &spec.gain_names,
        actuators,
        law: spec.law,
        predictive: spec.predictive.as_ref(),
    };
    (spec.law.build)(&design)
}

/// No law: u = 0, for open-loop runs.
pub struct OpenLoop;

impl Controller for OpenLoop {
    fn inputs(&mut self, _t: f64, _q: &[f64], _qd: &[f64], u: &mut [f64]) {
        u.fill(0.0);
    }
}
