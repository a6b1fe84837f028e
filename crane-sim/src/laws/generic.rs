//! Laws for any model with inputs, built from the model's own equations alone: an LQR on its
//! linearisation at the target, PD with its own gravity and force compensation, and NMPC over
//! its RK4-discretised dynamics (`crane-ocp`). A crane added by its Lagrangian can be
//! controlled with these and no Rust.

use crate::controller::{Controller, Design, Gains, Law, LyapunovClaim, Models, SolverReport};
use crate::riccati::lqr;
use crane_models::Model;
use crane_models::equilibrium::{find_equilibrium, holding_inputs};
use crane_ocp::RecedingHorizon;
use nalgebra::{DMatrix, DVector};

/// The laws.
pub const LAWS: &[Law] = &[
    Law {
        name: "lqr",
        models: Models::Any,
        gains: Gains::PerModel {
            names: lqr_weights,
            pattern: "q_<coordinate>, q_<coordinate>_dot, r_<input> (diagonals of Q and R)",
        },
        source: "the model's own linearisation at its equilibrium nearest the target",
        doc: "u = u* − K (x − x*), K = R⁻¹BᵀP with P the stabilising solution of the Riccati equation of (A, B) at (x*, u*)",
        lyapunov: LyapunovClaim::None,
        build: build_lqr,
    },
    Law {
        name: "pd",
        models: Models::Any,
        gains: Gains::PerModel {
            names: pd_gains,
            pattern: "k_p_<coordinate>, k_d_<coordinate> for every coordinate an input drives",
        },
        source: "PD with the model's own gravity and force compensation",
        doc: "u = u_hold(q) + K_p (q* − q) − K_d q̇ on the coordinates the inputs drive, u_hold(q) holding q at rest against G and the model's forces",
        lyapunov: LyapunovClaim::None,
        build: build_pd,
    },
    Law {
        name: "nmpc",
        models: Models::Any,
        gains: Gains::Predictive,
        source: "receding-horizon optimal control over the model's RK4-discretised dynamics (docs/optimal-control.md)",
        doc: "at every sample, the optimal-control problem of [controller.nmpc] from the measured state; the first input of its plan is applied",
        lyapunov: LyapunovClaim::None,
        build: build_nmpc,
    },
];

fn coordinate_names(model: &dyn Model) -> impl Iterator<Item = &'static str> {
    model.coordinates().iter().map(|c| c.name)
}

fn lqr_weights(model: &dyn Model) -> Vec<String> {
    coordinate_names(model)
        .map(|c| format!("q_{c}"))
        .chain(coordinate_names(model).map(|c| format!("q_{c}_dot")))
        .chain(model.inputs().iter().map(|i| format!("r_{}", i.name)))
        .collect()
}

/// The coordinate each input drives alone, in input order; `None` when one does not.
fn driven(model: &dyn Model) -> Option<Vec<usize>> {
    model.inputs().iter().map(|i| i.acts_on).collect()
}

fn pd_gains(model: &dyn Model) -> Vec<String> {
    let driven = driven(model).unwrap_or_default();
    let names = model.coordinates();
    let proportional = driven.iter().map(|&i| format!("k_p_{}", names[i].name));
    let derivative = driven.iter().map(|&i| format!("k_d_{}", names[i].name));
    proportional.chain(derivative).collect()
}

/// State feedback about an equilibrium: u = u* − K (x − x*), x = (q, q̇); the LQR laws' controller.
pub(crate) struct Regulator {
    equilibrium: DVector<f64>,
    input: DVector<f64>,
    gain: DMatrix<f64>,
}

impl Regulator {
    /// The regulator about the rest at `q` held by `input`, with the gain K (m × 2n).
    pub(crate) fn new(q: &[f64], input: DVector<f64>, gain: DMatrix<f64>) -> Regulator {
        let mut equilibrium = DVector::zeros(2 * q.len());
        equilibrium.rows_mut(0, q.len()).copy_from_slice(q);
        Regulator {
            equilibrium,
            input,
            gain,
        }
    }
}

fn build_lqr(design: &Design) -> Result<Box<dyn Controller>, String> {
    design.require_model_inputs()?;
    let model = design.model;
    let n = model.coordinates().len();
    let m = model.inputs().len();
    // the target's coordinates that no input drives settle where the forces put them (a
    // payload deflected by a steady wind): that rest is the equilibrium to regulate about
    let rest = find_equilibrium(model, design.params, design.target).map_err(|e| e.to_string())?;
    let linear = model
        .linearize(design.params, &rest.q, &vec![0.0; n], &rest.u)
        .map_err(|e| e.to_string())?;
    let names = lqr_weights(model);
    let weight = |i: usize| design.gain(&names[i]);
    for (i, name) in names.iter().enumerate() {
        if weight(i) < 0.0 {
            return Err(format!(
                "the weight {name} is negative: Q and R must be ≥ 0 and R > 0"
            ));
        }
    }
    let q = DMatrix::from_diagonal(&DVector::from_fn(2 * n, |i, _| weight(i)));
    let r = DMatrix::from_diagonal(&DVector::from_fn(m, |j, _| weight(2 * n + j)));
    let solution = lqr(&linear.a, &linear.b, &q, &r)?;
    Ok(Box::new(Regulator::new(
        &rest.q,
        DVector::from_vec(rest.u),
        solution.k,
    )))
}

impl Controller for Regulator {
    fn inputs(&mut self, _t: f64, q: &[f64], qd: &[f64], u: &mut [f64]) {
        let x = DVector::from_iterator(q.len() + qd.len(), q.iter().chain(qd).copied());
        let command = &self.input - &self.gain * (x - &self.equilibrium);
        u.copy_from_slice(command.as_slice());
    }
}

struct Pd {
    model: &'static dyn Model,
    params: Vec<f64>,
    target: Vec<f64>,
    driven: Vec<usize>,
    k_p: Vec<f64>,
    k_d: Vec<f64>,
}

fn build_pd(design: &Design) -> Result<Box<dyn Controller>, String> {
    design.require_model_inputs()?;
    let model = design.model;
    let Some(driven) = driven(model) else {
        let other: Vec<&str> = model
            .inputs()
            .iter()
            .filter(|i| i.acts_on.is_none())
            .map(|i| i.name)
            .collect();
        return Err(format!(
            "PD acts on the coordinates the inputs drive, and {} of `{}` does not drive one coordinate alone with unit gain",
            other.join(", "),
            model.id()
        ));
    };
    let names = model.coordinates();
    let gain = |prefix: &str, i: usize| design.gain(&format!("{prefix}_{}", names[i].name));
    Ok(Box::new(Pd {
        model,
        params: design.params.to_vec(),
        target: design.target.to_vec(),
        k_p: driven.iter().map(|&i| gain("k_p", i)).collect(),
        k_d: driven.iter().map(|&i| gain("k_d", i)).collect(),
        driven,
    }))
}

impl Controller for Pd {
    fn inputs(&mut self, _t: f64, q: &[f64], qd: &[f64], u: &mut [f64]) {
        let rest = vec![0.0; q.len()];
        let Ok(held) = holding_inputs(self.model, &self.params, q, &rest) else {
            u.fill(f64::NAN);
            return;
        };
        for (j, &i) in self.driven.iter().enumerate() {
            u[j] = held.inputs[j] + self.k_p[j] * (self.target[i] - q[i]) - self.k_d[j] * qd[i];
        }
    }
}

struct Nmpc {
    horizon: RecedingHorizon,
    state: Vec<f64>,
    failure: Option<String>,
}

fn build_nmpc(design: &Design) -> Result<Box<dyn Controller>, String> {
    design.require_model_inputs()?;
    let predictive = design
        .predictive
        .ok_or("the law needs its problem in [controller.nmpc]")?;
    Ok(Box::new(Nmpc {
        horizon: RecedingHorizon::new(predictive.clone()),
        state: Vec::new(),
        failure: None,
    }))
}

impl Controller for Nmpc {
    fn inputs(&mut self, _t: f64, q: &[f64], qd: &[f64], u: &mut [f64]) {
        self.state.clear();
        self.state.extend_from_slice(q);
        self.state.extend_from_slice(qd);
        if let Err(why) = self.horizon.control(&self.state, u) {
            self.failure = Some(format!(
                "the receding-horizon problem cannot be solved: {why}"
            ));
            u.fill(f64::NAN);
        }
    }

    fn failure(&self) -> Option<String> {
        self.failure.clone()
    }

    fn solver_report(&self) -> Option<SolverReport> {
        SolverReport::of(self.horizon.steps())
    }
}
