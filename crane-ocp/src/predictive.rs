//! Receding-horizon control: in, a [`Predictive`] problem and, at every sample, the measured
//! state; out, the first input of the plan over the horizon from that state.
//!
//! The plan of one sample, shifted by one interval, starts the next: the nodes move forward
//! and the last input and state are repeated. With [`Iterations::RealTime`] each sample runs a
//! single SQP iteration from there (one QP, the real-time iteration), after a first sample
//! solved to the tolerance; with
//! [`Iterations::Converge`] the SQP runs to its tolerance. This module sits above `sqp` and
//! `transcription` and is used by a simulator's control law.

use crate::problem::{Iterations, Predictive};
use crate::sqp::{self, Options, Status};
use crate::transcription::Nlp;

/// What one sample's solve did.
#[derive(Clone, Debug, PartialEq)]
pub struct Step {
    /// SQP iterations.
    pub iterations: usize,
    /// How the solver stopped.
    pub status: Status,
    /// Wall-clock time of the solve, s.
    pub seconds: f64,
    /// The plan's cost.
    pub cost: f64,
}

/// A receding-horizon controller over one problem.
pub struct RecedingHorizon {
    predictive: Predictive,
    /// The program, built at the first sample (whose state seeds the first guess).
    nlp: Option<Nlp>,
    /// The last plan, w = [x0, u0, …, x_N].
    plan: Vec<f64>,
    /// Every sample's solve, in order.
    steps: Vec<Step>,
}

impl RecedingHorizon {
    /// A controller for `predictive`; nothing is solved until the first sample.
    pub fn new(predictive: Predictive) -> RecedingHorizon {
        RecedingHorizon {
            predictive,
            nlp: None,
            plan: Vec::new(),
            steps: Vec::new(),
        }
    }

    /// The interval of the plan, s: the controller's sample time.
    pub fn interval(&self) -> f64 {
        self.predictive.problem.horizon.interval()
    }

    /// The number of inputs the controller gives.
    pub fn inputs(&self) -> usize {
        self.predictive.problem.model.inputs().len()
    }

    /// The solves so far.
    pub fn steps(&self) -> &[Step] {
        &self.steps
    }

    /// The first input of the plan from the measured state `x` = (q, q̇) into `u`; an error
    /// when the model cannot be evaluated along the plan (the solver cannot even start). A
    /// solve that stops short of its tolerance still gives an input within the bounds: the
    /// QP keeps every iterate's inputs inside them.
    pub fn control(&mut self, x: &[f64], u: &mut [f64]) -> Result<(), String> {
        let settings = self.predictive.problem.solver;
        let converged = Options {
            max_iterations: settings.max_iterations,
            tolerance: settings.tolerance,
            hessian: settings.hessian,
        };
        // a real-time iteration refines a plan that was once converged: the first sample, and
        // one that starts afresh, solve to the tolerance
        let options = match self.predictive.iterations {
            Iterations::RealTime => Options {
                max_iterations: 1,
                ..converged
            },
            Iterations::Converge => converged,
        };
        let warm = match &mut self.nlp {
            Some(nlp) => {
                nlp.set_initial(x);
                shift(&mut self.plan, nlp);
                // the start node is pinned by an equality: begin the plan there
                self.plan[nlp.layout.state(0)].copy_from_slice(x);
                sqp::solve(nlp, &self.plan, options).ok()
            }
            None => None,
        };
        // no plan yet, or one the model cannot be evaluated along (a node outside where M is
        // positive definite): start afresh from the problem's guess from this state
        let outcome = match warm {
            Some(outcome) => outcome,
            None => {
                let mut problem = self.predictive.problem.clone();
                problem.initial = x.to_vec();
                let nlp = self.nlp.insert(Nlp::new(&problem)?);
                sqp::solve(nlp, nlp.initial_guess(), converged).map_err(|e| e.to_string())?
            }
        };
        let nlp = self.nlp.as_ref().expect("built above");
        u.copy_from_slice(&outcome.w[nlp.layout.input(0)]);
        self.steps.push(Step {
            iterations: outcome.iterations,
            status: outcome.status,
            seconds: outcome.seconds,
            cost: outcome.cost,
        });
        self.plan = outcome.w;
        Ok(())
    }
}

/// Moves every node of `plan` one interval forward. The tail the move leaves in place is the
/// old u_{N−1} and x_N, so the last input and state repeat.
fn shift(plan: &mut [f64], nlp: &Nlp) {
    plan.copy_within(nlp.layout.stride().., 0);
}
