//! The closed loop: in, a model (by type), a [`Setup`] and a [`Controller`]; out, a
//! [`Trajectory`] sampled on the output grid, with how the run ended.
//!
//! The plant is ẋ = (q̇, q̈), q̈ from the generated forward dynamics under τ = B u + disturbances.
//! A continuous law is evaluated at every stage; a sampled law every `sample_time` s and held in
//! between, and the integration stops at each sample instant and disturbance edge so no step
//! straddles a jump of τ.

use crate::controller::{Controller, SolverReport};
use crate::integrate::{
    DormandPrince, IntegrationError, State, Statistics, Step, Tolerances, rk4_step,
};
use crane_models::runtime::{Interval, ModelVisitor};
use crane_models::{LagrangianModel, Model, ModelError};
use nalgebra::SVector;
use std::fmt;

/// Which integrator, with its settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Integrator {
    /// Adaptive Dormand–Prince 5(4) with dense output.
    DormandPrince(Tolerances),
    /// Classic Runge–Kutta 4 with a fixed step (s).
    RungeKutta4 {
        /// Step size, s.
        step: f64,
    },
}

/// What leaving a coordinate's domain does to a run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum OnDomainExit {
    /// End the run with [`SimulationError::LeftDomain`], keeping the trajectory so far.
    #[default]
    Stop,
    /// Go on, listing each exit in [`Trajectory::exits`].
    Report,
}

/// A constant generalized force on one coordinate during a time window.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Disturbance {
    /// Index of the coordinate it acts on.
    pub coordinate: usize,
    /// Start of the window, s.
    pub start: f64,
    /// End of the window, s.
    pub end: f64,
    /// The force (N or N m).
    pub value: f64,
}

/// Measurement noise on q as the law sees it: one normal draw per sample and noisy coordinate.
#[derive(Clone, Debug, PartialEq)]
pub struct Noise {
    /// Standard deviation per coordinate (0: no noise).
    pub std: Vec<f64>,
    /// Seed of the sequence ([`NoiseSequence`]).
    pub seed: u64,
}

/// Everything about a run except the model and the law.
#[derive(Clone, Debug, PartialEq)]
pub struct Setup {
    /// The plant's parameters, in model order.
    pub params: Vec<f64>,
    /// Initial coordinates.
    pub q0: Vec<f64>,
    /// Initial velocities.
    pub qd0: Vec<f64>,
    /// Length of the run, s.
    pub duration: f64,
    /// The integrator.
    pub integrator: Integrator,
    /// Spacing of the output grid, s.
    pub output_step: f64,
    /// `Some(T)`: the law is sampled every T s and held; `None`: evaluated continuously.
    pub sample_time: Option<f64>,
    /// Actuators the plant has beyond the model's inputs: a unit generalized force on each of
    /// these coordinates (a paper that adds a torque the model leaves free). The plant's inputs
    /// are the model's, then these, and τ = τ_model(q, q̇, u_model) + Σ e_i u_i.
    pub actuators: Vec<usize>,
    /// Per plant input: |u| is clipped to this.
    pub saturation: Vec<Option<f64>>,
    /// Generalized-force disturbances.
    pub disturbances: Vec<Disturbance>,
    /// Measurement noise (sampled laws only).
    pub noise: Option<Noise>,
    /// What leaving a domain does.
    pub on_domain_exit: OnDomainExit,
    /// The most right-hand-side evaluations the run may take: a stiff or unstable run ends
    /// there, with what it computed, instead of running for hours.
    pub max_evaluations: usize,
}

/// The default of [`Setup::max_evaluations`]: some seconds of work for the largest model, far
/// beyond what any of the papers' runs needs.
pub const DEFAULT_MAX_EVALUATIONS: usize = 20_000_000;

/// Why a run ended early.
#[derive(Clone, Debug, PartialEq)]
pub enum SimulationError {
    /// A coordinate left its domain.
    LeftDomain(DomainExit),
    /// The dynamics failed (M not positive definite, a result not finite).
    Dynamics {
        /// When.
        t: f64,
        /// What failed.
        error: ModelError,
    },
    /// The adaptive step size collapsed: the solution is (nearly) singular there.
    StepSizeTooSmall {
        /// When.
        t: f64,
    },
    /// The state stopped being finite.
    NotFinite {
        /// When.
        t: f64,
    },
    /// The run took [`Setup::max_evaluations`] evaluations of the dynamics before its end.
    WorkLimit {
        /// When.
        t: f64,
        /// The limit.
        evaluations: usize,
    },
    /// The law gave no finite input.
    Law {
        /// When.
        t: f64,
        /// Why, as the law says.
        why: String,
    },
    /// The setup does not fit the model (lengths) or itself (steps).
    Setup(String),
}

impl fmt::Display for SimulationError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimulationError::LeftDomain(exit) => write!(f, "{exit}"),
            SimulationError::Dynamics { t, error } => write!(f, "at t = {t:.6} s: {error}"),
            SimulationError::StepSizeTooSmall { t } => write!(
                f,
                "at t = {t:.6} s: the step size fell below what f64 resolves (a singular solution)"
            ),
            SimulationError::NotFinite { t } => {
                write!(f, "at t = {t:.6} s: the state is not finite")
            }
            SimulationError::WorkLimit { t, evaluations } => write!(
                f,
                "at t = {t:.6} s: the integrator used its {evaluations} evaluations of the dynamics (simulation.max_evaluations); the run is stiff or unstable there, or needs a larger limit"
            ),
            SimulationError::Law { t, why } => write!(f, "at t = {t:.6} s: {why}"),
            SimulationError::Setup(why) => write!(f, "{why}"),
        }
    }
}

impl std::error::Error for SimulationError {}

/// A coordinate leaving its domain: when, which, and where it was.
#[derive(Clone, Debug, PartialEq)]
pub struct DomainExit {
    /// Time of the crossing (to 1e-12 s for Dormand–Prince, the step's end for RK4).
    pub t: f64,
    /// The coordinate.
    pub coordinate: &'static str,
    /// Its value just past the crossing.
    pub value: f64,
    /// Its domain, as the model file writes it.
    pub domain: &'static str,
}

impl fmt::Display for DomainExit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "at t = {:.6} s: {} = {} left its domain {}",
            self.t, self.coordinate, self.value, self.domain
        )
    }
}

/// A run sampled on the output grid.
#[derive(Clone, Debug, PartialEq)]
pub struct Trajectory {
    /// Sample times, s.
    pub t: Vec<f64>,
    /// q at each sample.
    pub q: Vec<Vec<f64>>,
    /// q̇ at each sample.
    pub qd: Vec<Vec<f64>>,
    /// u applied at each sample (after saturation).
    pub u: Vec<Vec<f64>>,
    /// The plant's generalized forces at each sample, without disturbances: τ(q, q̇, u) of
    /// the model under its inputs, plus the extra actuators (NaN where it cannot be
    /// evaluated).
    pub forces: Vec<Vec<f64>>,
    /// T + V of the plant at each sample.
    pub energy: Vec<f64>,
    /// T of the plant at each sample.
    pub kinetic: Vec<f64>,
    /// The law's Lyapunov function at each sample (true state), where it has one.
    pub lyapunov: Option<Vec<f64>>,
    /// Domain exits, in [`OnDomainExit::Report`] mode.
    pub exits: Vec<DomainExit>,
    /// `Err` when the run ended early; the samples up to then are kept.
    pub ending: Result<(), SimulationError>,
    /// Work done.
    pub statistics: Statistics,
    /// What the law's solves did, for a law that solves a problem at every sample.
    pub solver: Option<SolverReport>,
}

impl Trajectory {
    /// No samples yet, a run that has not ended early.
    pub fn empty() -> Trajectory {
        Trajectory {
            t: Vec::new(),
            q: Vec::new(),
            qd: Vec::new(),
            u: Vec::new(),
            forces: Vec::new(),
            energy: Vec::new(),
            kinetic: Vec::new(),
            lyapunov: None,
            exits: Vec::new(),
            ending: Ok(()),
            statistics: Statistics::default(),
            solver: None,
        }
    }
}

/// The noise sequence of scenario files: splitmix64, two outputs per Box–Muller normal, so Rust
/// and the independent Python side draw the same numbers.
#[derive(Clone, Debug)]
pub struct NoiseSequence(u64);

impl NoiseSequence {
    /// The sequence seeded with `seed`.
    pub fn new(seed: u64) -> Self {
        NoiseSequence(seed)
    }

    /// The next splitmix64 output.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// The next standard normal.
    pub fn next_normal(&mut self) -> f64 {
        let scale = 1.0 / (1u64 << 53) as f64;
        let u1 = ((self.next_u64() >> 11) + 1) as f64 * scale;
        let u2 = (self.next_u64() >> 11) as f64 * scale;
        (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
    }
}

/// Runs `setup` under `controller` on the model with id `model`, telling `progress` the
/// simulated time after every step; `None` for an unknown id.
pub fn simulate(
    model: &str,
    setup: &Setup,
    controller: &mut dyn Controller,
    progress: &mut dyn FnMut(f64),
) -> Option<Trajectory> {
    crane_models::generated::visit(
        model,
        Run {
            setup,
            controller,
            progress,
        },
    )
}

struct Run<'a> {
    setup: &'a Setup,
    controller: &'a mut dyn Controller,
    progress: &'a mut dyn FnMut(f64),
}

impl ModelVisitor for Run<'_> {
    type Output = Trajectory;
    fn visit<M: LagrangianModel<N> + 'static, const N: usize>(self) -> Trajectory {
        simulate_model::<M, N>(self.setup, self.controller, self.progress)
    }
}

/// Why the integration loop stopped, inside this module.
enum Stop {
    Dynamics(f64, ModelError),
    Left(DomainExit),
    WorkLimit(f64),
}

/// Samples waiting for their input: the state is known, u and the energies come after the
/// segment, when the law is free to be called.
struct Pending<const N: usize> {
    samples: Vec<(f64, State<N>)>,
    next_output: usize,
}

/// Runs `setup` under `controller` on the model `M`, telling `progress` the simulated time
/// after every step.
pub fn simulate_model<M: LagrangianModel<N>, const N: usize>(
    setup: &Setup,
    controller: &mut dyn Controller,
    progress: &mut dyn FnMut(f64),
) -> Trajectory {
    let mut trajectory = Trajectory::empty();
    match Loop::<M, N>::new(setup, progress) {
        Ok(mut run) => {
            let ending = run.run(controller, &mut trajectory);
            trajectory.ending = ending;
            trajectory.statistics = run.statistics;
            trajectory.exits = std::mem::take(&mut run.exits);
            trajectory.solver = controller.solver_report();
        }
        Err(why) => trajectory.ending = Err(SimulationError::Setup(why)),
    }
    trajectory
}

/// The plant's generalized forces without disturbances: the model's τ(q, q̇, u) under its own
/// inputs (B(q) u, applied forces, dissipation) plus a unit force per extra actuator.
pub fn plant_forces<M: LagrangianModel<N>, const N: usize>(
    params: &M::Params<f64>,
    x: &State<N>,
    model_inputs: &[f64],
    actuators: &[usize],
    actuator_inputs: &[f64],
) -> Result<SVector<f64, N>, ModelError> {
    let mut tau = M::generalized_forces(params, &x.q, &x.qd, model_inputs)?;
    for (&i, &value) in actuators.iter().zip(actuator_inputs) {
        tau[i] += value;
    }
    Ok(tau)
}

/// The names of the plant's inputs: the model's, then the coordinates of the extra actuators.
pub fn plant_input_names(model: &dyn Model, actuators: &[usize]) -> Vec<&'static str> {
    model
        .inputs()
        .iter()
        .map(|i| i.name)
        .chain(actuators.iter().map(|&i| model.coordinates()[i].name))
        .collect()
}

/// Which coordinates the plant drives alone: those of the model's inputs that act on one
/// coordinate with unit gain, and the extra actuators.
pub fn plant_actuated(model: &dyn Model, actuators: &[usize]) -> Vec<bool> {
    let mut actuated = vec![false; model.coordinates().len()];
    for i in model
        .inputs()
        .iter()
        .filter_map(|i| i.acts_on)
        .chain(actuators.iter().copied())
    {
        actuated[i] = true;
    }
    actuated
}

struct Loop<'a, M: LagrangianModel<N>, const N: usize> {
    setup: &'a Setup,
    progress: &'a mut dyn FnMut(f64),
    params: M::Params<f64>,
    actuated: Vec<usize>,
    statistics: Statistics,
    /// Right-hand-side evaluations so far, held to [`Setup::max_evaluations`].
    evaluations: usize,
    outside: [bool; N],
    exits: Vec<DomainExit>,
}

impl<'a, M: LagrangianModel<N>, const N: usize> Loop<'a, M, N> {
    fn new(setup: &'a Setup, progress: &'a mut dyn FnMut(f64)) -> Result<Self, String> {
        let params = M::params_from_slice(&setup.params).ok_or_else(|| {
            format!(
                "{} parameters given, `{}` has {}",
                setup.params.len(),
                M::ID,
                M::PARAMETERS.len()
            )
        })?;
        for (what, v) in [("q0", &setup.q0), ("qd0", &setup.qd0)] {
            if v.len() != N {
                return Err(format!(
                    "{what} has {} values, `{}` has {N} coordinates",
                    v.len(),
                    M::ID
                ));
            }
        }
        let actuated = setup.actuators.clone();
        let mut seen = [false; N];
        for input in M::INPUTS {
            if let Some(i) = input.acts_on {
                seen[i] = true;
            }
        }
        for &i in &actuated {
            if i >= N || std::mem::replace(&mut seen[i], true) {
                return Err(format!(
                    "actuators {actuated:?} must name distinct coordinates of `{}` that no model input drives alone",
                    M::ID
                ));
            }
        }
        let inputs = M::INPUTS.len() + actuated.len();
        if setup.saturation.len() != inputs {
            return Err(format!(
                "saturation has {} entries, {inputs} inputs",
                setup.saturation.len(),
            ));
        }
        let positive = |x: f64| x.is_finite() && x > 0.0;
        if !positive(setup.duration) || !positive(setup.output_step) {
            return Err("duration and output_step must be positive".to_owned());
        }
        if !is_multiple(setup.duration, setup.output_step) {
            return Err(
                "duration must be a whole number of output steps, so the output grid ends where the run does"
                    .to_owned(),
            );
        }
        if setup.sample_time.is_some_and(|ts| !positive(ts)) {
            return Err("sample_time must be positive".to_owned());
        }
        if let Integrator::RungeKutta4 { step } = setup.integrator {
            if !positive(step) || !is_multiple(setup.output_step, step) {
                return Err("the RK4 step must be positive and divide output_step".to_owned());
            }
            if setup.sample_time.is_some_and(|ts| !is_multiple(ts, step)) {
                return Err("the RK4 step must divide sample_time".to_owned());
            }
        }
        Ok(Loop {
            setup,
            progress,
            params,
            actuated,
            statistics: Statistics::default(),
            evaluations: 0,
            outside: [false; N],
            exits: Vec::new(),
        })
    }

    /// The instants where τ may jump: sample instants and disturbance edges, then the end.
    fn segment_ends(&self) -> Vec<f64> {
        let duration = self.setup.duration;
        let mut ends: Vec<f64> = Vec::new();
        if let Some(ts) = self.setup.sample_time {
            let count = (duration / ts - GRID_TOLERANCE).floor() as usize;
            ends.extend((1..=count).map(|k| k as f64 * ts));
        }
        for d in &self.setup.disturbances {
            ends.extend(
                [d.start, d.end]
                    .into_iter()
                    .filter(|&t| t > 0.0 && t < duration),
            );
        }
        ends.push(duration);
        ends.sort_by(f64::total_cmp);
        ends.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * duration.max(1.0));
        ends
    }

    fn disturbance_at(&self, t: f64) -> SVector<f64, N> {
        let mut tau = SVector::zeros();
        for d in &self.setup.disturbances {
            if d.start <= t && t < d.end {
                tau[d.coordinate] += d.value;
            }
        }
        tau
    }

    fn saturate(&self, u: &mut [f64]) {
        for (value, limit) in u.iter_mut().zip(&self.setup.saturation) {
            if let Some(limit) = limit {
                *value = value.clamp(-limit, *limit);
            }
        }
    }

    fn run(
        &mut self,
        controller: &mut dyn Controller,
        trajectory: &mut Trajectory,
    ) -> Result<(), SimulationError> {
        let setup = self.setup;
        let m = M::INPUTS.len() + self.actuated.len();
        let mut x = State::new(
            SVector::from_column_slice(&setup.q0),
            SVector::from_column_slice(&setup.qd0),
        );
        if let Some(exit) = self.first_outside(&x, 0.0) {
            return Err(SimulationError::LeftDomain(exit));
        }
        let mut noise = setup.noise.as_ref().map(|n| NoiseSequence::new(n.seed));
        let mut held = vec![0.0; m];
        let mut pending = Pending {
            samples: vec![(0.0, x)],
            next_output: 1,
        };
        let mut dormand_prince = match setup.integrator {
            Integrator::DormandPrince(tolerances) => Some(DormandPrince::new(tolerances)),
            Integrator::RungeKutta4 { .. } => None,
        };
        let mut t = 0.0;
        let mut result = Ok(());
        for end in self.segment_ends() {
            // the samples before this segment took the input held over the last one; one at
            // its start waits for the input that starts there
            self.flush(&mut pending, controller, &held, trajectory, Some(t));
            if setup.sample_time.is_some() {
                let mut measured = x.q;
                if let (Some(sequence), Some(spec)) = (noise.as_mut(), setup.noise.as_ref()) {
                    for (value, &std) in measured.iter_mut().zip(&spec.std) {
                        if std > 0.0 {
                            *value += std * sequence.next_normal();
                        }
                    }
                }
                controller.inputs(t, measured.as_slice(), x.qd.as_slice(), &mut held);
                if held.iter().any(|v| !v.is_finite()) {
                    let why = controller
                        .failure()
                        .unwrap_or_else(|| format!("the law gave a non-finite input {held:?}"));
                    result = Err(SimulationError::Law { t, why });
                    break;
                }
                self.saturate(&mut held);
            }
            let disturbance = self.disturbance_at(0.5 * (t + end));
            let outcome = self.segment(
                controller,
                &held,
                disturbance,
                t,
                x,
                end,
                &mut pending,
                &mut dormand_prince,
            );
            match outcome {
                Ok(next) => {
                    x = next;
                    t = end;
                }
                Err(error) => {
                    result = Err(error);
                    break;
                }
            }
        }
        self.flush(&mut pending, controller, &held, trajectory, None);
        if let Some(dp) = &dormand_prince {
            self.statistics = dp.statistics;
        }
        result
    }

    /// Turns the pending samples before `before` (all of them for `None`) into trajectory rows
    /// under the input `held`; a sample at `before` itself waits for the input that starts
    /// there.
    fn flush(
        &self,
        pending: &mut Pending<N>,
        controller: &mut dyn Controller,
        held: &[f64],
        trajectory: &mut Trajectory,
        before: Option<f64>,
    ) {
        let ready = match before {
            None => pending.samples.len(),
            Some(t) => {
                let at = t - GRID_TOLERANCE * t.abs().max(1.0);
                pending.samples.iter().take_while(|(s, _)| *s < at).count()
            }
        };
        let continuous = self.setup.sample_time.is_none();
        for (t, x) in pending.samples.drain(..ready) {
            let mut u = held.to_vec();
            if continuous {
                controller.inputs(t, x.q.as_slice(), x.qd.as_slice(), &mut u);
                self.saturate(&mut u);
            }
            let kinetic = M::kinetic_energy(&self.params, &x.q, &x.qd);
            let energy = kinetic + M::potential_energy(&self.params, &x.q);
            let m = M::INPUTS.len();
            let forces = plant_forces::<M, N>(&self.params, &x, &u[..m], &self.actuated, &u[m..])
                .map_or_else(|_| vec![f64::NAN; N], |tau| tau.as_slice().to_vec());
            if let Some(v) = controller.lyapunov(x.q.as_slice(), x.qd.as_slice()) {
                trajectory.lyapunov.get_or_insert_with(Vec::new).push(v);
            }
            trajectory.t.push(t);
            trajectory.q.push(x.q.as_slice().to_vec());
            trajectory.qd.push(x.qd.as_slice().to_vec());
            trajectory.u.push(u);
            trajectory.forces.push(forces);
            trajectory.energy.push(energy);
            trajectory.kinetic.push(kinetic);
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn segment(
        &mut self,
        controller: &mut dyn Controller,
        held: &[f64],
        disturbance: SVector<f64, N>,
        t0: f64,
        x0: State<N>,
        end: f64,
        pending: &mut Pending<N>,
        dormand_prince: &mut Option<DormandPrince>,
    ) -> Result<State<N>, SimulationError> {
        let continuous = self.setup.sample_time.is_none();
        let params = self.params.clone();
        let actuated = self.actuated.clone();
        let saturation = self.setup.saturation.clone();
        let mut u = held.to_vec();
        let model_inputs = M::INPUTS.len();
        let max_evaluations = self.setup.max_evaluations;
        let evaluations = std::cell::Cell::new(self.evaluations);
        let mut f = |t: f64, x: &State<N>| -> Result<State<N>, Stop> {
            evaluations.set(evaluations.get() + 1);
            if evaluations.get() > max_evaluations {
                return Err(Stop::WorkLimit(t));
            }
            if continuous {
                controller.inputs(t, x.q.as_slice(), x.qd.as_slice(), &mut u);
                for (value, limit) in u.iter_mut().zip(&saturation) {
                    if let Some(limit) = limit {
                        *value = value.clamp(-limit, *limit);
                    }
                }
            }
            let tau = plant_forces::<M, N>(
                &params,
                x,
                &u[..model_inputs],
                &actuated,
                &u[model_inputs..],
            )
            .map_err(|error| Stop::Dynamics(t, error))?
                + disturbance;
            let qdd = M::forward_dynamics(&params, &x.q, &x.qd, &tau)
                .map_err(|error| Stop::Dynamics(t, error))?;
            Ok(State::new(x.qd, qdd))
        };
        let output_step = self.setup.output_step;
        let duration = self.setup.duration;
        let outcome = match dormand_prince {
            Some(solver) => {
                let mut on_step =
                    |step: &Step<N>| self.accept(step, pending, output_step, duration);
                solver.integrate(&mut f, t0, x0, end, &mut on_step)
            }
            None => {
                let Integrator::RungeKutta4 { step: h } = self.setup.integrator else {
                    unreachable!("no Dormand–Prince solver means RK4")
                };
                let mut t = t0;
                let mut x = x0;
                let mut outcome = Ok(x0);
                while t < end - 1e-12 * end.max(1.0) {
                    // steps on the global grid k h, shortened only where a segment ends off it
                    let grid_next = ((t / h + GRID_TOLERANCE).floor() + 1.0) * h;
                    let next = if grid_next > end - 1e-12 * end.max(1.0) {
                        end
                    } else {
                        grid_next
                    };
                    match rk4_step(&mut f, t, &x, next - t) {
                        Ok(y) => {
                            self.statistics.accepted += 1;
                            self.statistics.evaluations += 4;
                            if let Err(stop) = self.accept_rk4(next, &y, pending, output_step) {
                                outcome = Err(IntegrationError::RightHandSide {
                                    t: next,
                                    error: stop,
                                });
                                break;
                            }
                            t = next;
                            x = y;
                            outcome = Ok(x);
                        }
                        Err(error) => {
                            outcome = Err(error);
                            break;
                        }
                    }
                }
                outcome
            }
        };
        self.evaluations = evaluations.get();
        outcome.map_err(|error| match error {
            IntegrationError::RightHandSide {
                error: Stop::Dynamics(t, error),
                ..
            } => SimulationError::Dynamics { t, error },
            IntegrationError::RightHandSide {
                error: Stop::WorkLimit(t),
                ..
            } => SimulationError::WorkLimit {
                t,
                evaluations: max_evaluations,
            },
            IntegrationError::RightHandSide {
                error: Stop::Left(exit),
                ..
            } => SimulationError::LeftDomain(exit),
            IntegrationError::StepSizeTooSmall { t, .. } => SimulationError::StepSizeTooSmall { t },
            IntegrationError::NotFinite { t } => SimulationError::NotFinite { t },
        })
    }

    /// An accepted Dormand–Prince step: its output samples from the dense output, and the
    /// domain check with the crossing located by bisection.
    fn accept(
        &mut self,
        step: &Step<N>,
        pending: &mut Pending<N>,
        output_step: f64,
        duration: f64,
    ) -> Result<(), Stop> {
        let step_end = step.t + step.h;
        (self.progress)(step_end);
        let mut stop_at = None;
        for (i, info) in M::COORDINATES.iter().enumerate() {
            let out = !info.domain.contains(step.end.q[i]);
            if out && !self.outside[i] {
                let t = crossing(step, i, &info.domain);
                let exit = DomainExit {
                    t,
                    coordinate: info.name,
                    value: step.at(t).q[i],
                    domain: domain_text(&info.domain),
                };
                match self.setup.on_domain_exit {
                    OnDomainExit::Stop => {
                        if stop_at.as_ref().is_none_or(|e: &DomainExit| t < e.t) {
                            stop_at = Some(exit);
                        }
                    }
                    OnDomainExit::Report => self.exits.push(exit),
                }
            }
            if self.setup.on_domain_exit == OnDomainExit::Report {
                self.outside[i] = out;
            }
        }
        let limit = stop_at.as_ref().map_or(step_end, |e| e.t);
        loop {
            let t = pending.next_output as f64 * output_step;
            if t > limit + GRID_TOLERANCE * output_step
                || t > duration + GRID_TOLERANCE * output_step
            {
                break;
            }
            let x = if (t - step_end).abs() <= GRID_TOLERANCE * output_step {
                step.end
            } else {
                step.at(t)
            };
            pending.samples.push((t.min(duration), x));
            pending.next_output += 1;
        }
        match stop_at {
            Some(exit) => Err(Stop::Left(exit)),
            None => Ok(()),
        }
    }

    /// An RK4 step ending at `t`: its output sample when `t` is on the grid, and the domain
    /// check at its end.
    fn accept_rk4(
        &mut self,
        t: f64,
        x: &State<N>,
        pending: &mut Pending<N>,
        output_step: f64,
    ) -> Result<(), Stop> {
        (self.progress)(t);
        let grid = pending.next_output as f64 * output_step;
        if (grid - t).abs() <= GRID_TOLERANCE * output_step {
            pending.samples.push((grid, *x));
            pending.next_output += 1;
        }
        match self.setup.on_domain_exit {
            OnDomainExit::Stop => match self.first_outside(x, t) {
                Some(exit) => Err(Stop::Left(exit)),
                None => Ok(()),
            },
            OnDomainExit::Report => {
                for (i, info) in M::COORDINATES.iter().enumerate() {
                    let out = !info.domain.contains(x.q[i]);
                    if out && !self.outside[i] {
                        self.exits.push(DomainExit {
                            t,
                            coordinate: info.name,
                            value: x.q[i],
                            domain: domain_text(&info.domain),
                        });
                    }
                    self.outside[i] = out;
                }
                Ok(())
            }
        }
    }

    fn first_outside(&self, x: &State<N>, t: f64) -> Option<DomainExit> {
        M::COORDINATES.iter().enumerate().find_map(|(i, info)| {
            (!info.domain.contains(x.q[i])).then(|| DomainExit {
                t,
                coordinate: info.name,
                value: x.q[i],
                domain: domain_text(&info.domain),
            })
        })
    }
}

/// How far, relative to their ratio, a value may be from a whole number of steps and still
/// count as one: far above the rounding of decimal steps such as 0.01, far below any step a
/// file would mean.
pub const GRID_TOLERANCE: f64 = 1e-9;

/// Whether `value` is a whole number (at least one) of `step`s, to [`GRID_TOLERANCE`]: what
/// the scenario reader and the simulation both ask of the output grid, the RK4 step and the
/// sample time.
pub fn is_multiple(value: f64, step: f64) -> bool {
    let ratio = value / step;
    ratio.round() >= 1.0 && (ratio - ratio.round()).abs() <= GRID_TOLERANCE * ratio.max(1.0)
}

fn domain_text(domain: &Interval) -> &'static str {
    if domain.text.is_empty() {
        "finite"
    } else {
        domain.text
    }
}

/// The first time in the step where coordinate `i` is outside `domain`, to 1e-12 of the step.
fn crossing<const N: usize>(step: &Step<N>, i: usize, domain: &Interval) -> f64 {
    let (mut inside, mut outside) = (step.t, step.t + step.h);
    for _ in 0..60 {
        let mid = 0.5 * (inside + outside);
        if domain.contains(step.at(mid).q[i]) {
            inside = mid;
        } else {
            outside = mid;
        }
        if outside - inside <= 1e-12 * step.h {
            break;
        }
    }
    outside
}
