//! The closed loop against known answers: energy conservation of every model in open loop,
//! the integrators' orders on a model, domain exits, sampling instants, disturbances and the
//! noise sequence.

use crane_models::Model;
use crane_models::generated::MODELS;
use crane_models::runtime::{ForceEvaluation, Interval};
use crane_sim::controller::Controller;
use crane_sim::integrate::Tolerances;
use crane_sim::laws::OpenLoop;
use crane_sim::simulate::{
    Disturbance, Integrator, NoiseSequence, OnDomainExit, Setup, SimulationError, Trajectory,
    simulate,
};

fn setup(
    model: &dyn Model,
    q0: Vec<f64>,
    qd0: Vec<f64>,
    duration: f64,
    integrator: Integrator,
) -> Setup {
    let inputs = model.inputs().len();
    Setup {
        params: model.parameters().iter().map(|p| p.default).collect(),
        q0,
        qd0,
        duration,
        integrator,
        output_step: 0.01,
        sample_time: None,
        saturation: vec![None; inputs],
        actuators: Vec::new(),
        disturbances: Vec::new(),
        noise: None,
        on_domain_exit: OnDomainExit::Stop,
        max_evaluations: crane_sim::simulate::DEFAULT_MAX_EVALUATIONS,
    }
}

fn dopri(rtol: f64) -> Integrator {
    Integrator::DormandPrince(Tolerances {
        rtol,
        atol: rtol * 1e-2,
    })
}

fn run(model: &dyn Model, setup: &Setup, controller: &mut dyn Controller) -> Trajectory {
    simulate(model.id(), setup, controller, &mut |_| {}).expect("a registered model")
}

fn model(id: &str) -> &'static dyn Model {
    MODELS
        .iter()
        .copied()
        .find(|m| m.id() == id)
        .expect("model exists")
}

/// A start inside every domain, moving: a fifth of the way to a bound, or 0.2 where unbounded.
fn moving_start(model: &dyn Model) -> (Vec<f64>, Vec<f64>) {
    let inside = |d: &Interval| match (d.lower, d.upper) {
        (Some(lo), Some(hi)) => lo + 0.55 * (hi - lo),
        (Some(lo), None) => lo + 1.0,
        (None, Some(hi)) => hi - 1.0,
        (None, None) => 0.2,
    };
    let q0: Vec<f64> = model
        .coordinates()
        .iter()
        .map(|c| 0.1 * inside(&c.domain))
        .collect();
    // positions the domains need (a rope length > 0) come from the bound, scaled angles stay small
    let q0: Vec<f64> = model
        .coordinates()
        .iter()
        .zip(q0)
        .map(|(c, v)| {
            if c.domain.contains(v) {
                v
            } else {
                inside(&c.domain)
            }
        })
        .collect();
    let qd0 = (0..q0.len()).map(|i| 0.02 * (i as f64 + 1.0)).collect();
    (q0, qd0)
}

/// Whether the model's own forces vanish with its inputs at rest (no friction, drag,
/// dissipation or input-free terms of an input map such as eq. (1) of the double pendulum),
/// at its moving start: then T + V is conserved in open loop. The other models' conservative
/// dynamics is checked by the structure tests' energy balance, which applies τ directly.
fn conservative(model: &dyn Model) -> bool {
    forces_at_start(model)
        .generalized_forces
        .iter()
        .all(|t| *t == 0.0)
}

/// The model's own forces at its moving start, with the default parameters and the inputs
/// at rest.
fn forces_at_start(model: &dyn Model) -> ForceEvaluation {
    let (q0, qd0) = moving_start(model);
    let params: Vec<f64> = model.parameters().iter().map(|p| p.default).collect();
    let u = vec![0.0; model.inputs().len()];
    model
        .evaluate_forces(&params, &q0, &qd0, &u)
        .expect("the start is inside the domain")
}

#[test]
fn open_loop_energy_is_conserved_by_every_model_within_the_integrators_tolerance() {
    for &model in MODELS.iter().filter(|m| conservative(**m)) {
        let (q0, qd0) = moving_start(model);
        let drift = |rtol: f64| {
            // unforced, the actuated coordinates fall or drift: a domain exit is reported, not
            // fatal, since energy is conserved whatever the model's validity range
            let mut s = setup(model, q0.clone(), qd0.clone(), 10.0, dopri(rtol));
            s.on_domain_exit = OnDomainExit::Report;
            let trajectory = run(model, &s, &mut OpenLoop);
            assert!(
                trajectory.ending.is_ok(),
                "{}: {:?}",
                model.id(),
                trajectory.ending
            );
            let e0 = trajectory.energy[0];
            let worst = trajectory
                .energy
                .iter()
                .map(|e| (e - e0).abs())
                .fold(0.0, f64::max);
            // the energy's scale: the largest kinetic energy plus the potential's swing
            let (mut kinetic, mut low, mut high) = (0.0f64, f64::INFINITY, f64::NEG_INFINITY);
            for (e, t) in trajectory.energy.iter().zip(&trajectory.kinetic) {
                kinetic = kinetic.max(*t);
                low = low.min(e - t);
                high = high.max(e - t);
            }
            let scale = kinetic + (high - low);
            worst / scale
        };
        let loose = drift(1e-7);
        let tight = drift(1e-10);
        // local errors of size rtol over a few thousand steps: the relative drift stays
        // within 1000·rtol, and tightening the tolerance shrinks it (the integrator converges)
        assert!(
            tight < 1e-7,
            "{}: relative drift {tight} at rtol 1e-10",
            model.id()
        );
        assert!(
            loose < 1e-4,
            "{}: relative drift {loose} at rtol 1e-7",
            model.id()
        );
        assert!(
            tight < loose || loose < 1e-12,
            "{}: drift {tight} at 1e-10 is not below {loose} at 1e-7",
            model.id()
        );
    }
}

/// Whether the model has a Rayleigh dissipation function.
fn dissipative(model: &dyn Model) -> bool {
    forces_at_start(model).damping_matrix.amax() > 0.0
}

/// With the wind at rest, friction, damping and drag only take energy out: in open loop
/// T + V never rises (beyond the integrator's tolerance) and falls by a clear amount,
/// for every model with dissipation.
#[test]
fn open_loop_energy_only_falls_under_the_models_own_dissipation() {
    let mut checked = 0;
    for &model in MODELS.iter().filter(|m| dissipative(**m)) {
        let (q0, qd0) = moving_start(model);
        let mut s = setup(
            model,
            q0,
            qd0.iter().map(|v| 20.0 * v).collect(),
            5.0,
            dopri(1e-10),
        );
        // a wind would do work on the load; without it every force dissipates
        for (value, p) in s.params.iter_mut().zip(model.parameters()) {
            if p.name.starts_with("w_") {
                *value = 0.0;
            }
        }
        s.on_domain_exit = OnDomainExit::Report;
        let trajectory = run(model, &s, &mut OpenLoop);
        assert!(
            trajectory.ending.is_ok(),
            "{}: {:?}",
            model.id(),
            trajectory.ending
        );
        let energy = &trajectory.energy;
        let scale = energy[0].abs() + trajectory.kinetic[0] + 1.0;
        for pair in energy.windows(2) {
            assert!(
                pair[1] <= pair[0] + 1e-8 * scale,
                "{}: T + V rose from {} to {}",
                model.id(),
                pair[0],
                pair[1]
            );
        }
        let last = energy[energy.len() - 1];
        assert!(
            energy[0] - last > 0.1 * trajectory.kinetic[0],
            "{}: T + V fell only from {} to {last}",
            model.id(),
            energy[0]
        );
        checked += 1;
    }
    assert!(
        checked > 0,
        "no model dissipates: the test would check nothing"
    );
}

#[test]
fn rk4_on_a_model_is_fourth_order_and_dormand_prince_agrees_with_it() {
    let pendulum = model("pendulum_moving_attachment");
    let q0 = vec![0.0, 0.8];
    let qd0 = vec![0.3, 0.0];
    let reference = run(
        pendulum,
        &setup(pendulum, q0.clone(), qd0.clone(), 4.0, dopri(1e-13)),
        &mut OpenLoop,
    );
    let end = |t: &Trajectory| t.q.last().unwrap().clone();
    let error = |step: f64| {
        let mut s = setup(
            pendulum,
            q0.clone(),
            qd0.clone(),
            4.0,
            Integrator::RungeKutta4 { step },
        );
        s.output_step = 0.04;
        let t = run(pendulum, &s, &mut OpenLoop);
        assert_eq!(t.t.len(), 101);
        end(&t)
            .iter()
            .zip(end(&reference))
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max)
    };
    let (coarse, fine) = (error(0.01), error(0.005));
    let ratio = coarse / fine;
    assert!(
        (13.0..19.0).contains(&ratio),
        "RK4 error ratio {ratio} ({coarse}, {fine})"
    );
}

#[test]
fn leaving_a_domain_ends_the_run_at_the_crossing_and_keeps_the_trajectory() {
    // the simple pendulum's domain is |θ| < π: started fast enough it goes over the top
    let pendulum = model("simple_pendulum");
    let s = setup(pendulum, vec![0.0], vec![8.0], 10.0, dopri(1e-10));
    let trajectory = run(pendulum, &s, &mut OpenLoop);
    let Err(SimulationError::LeftDomain(exit)) = &trajectory.ending else {
        panic!("{:?}", trajectory.ending)
    };
    assert_eq!(exit.coordinate, "theta");
    assert!(
        (exit.value - std::f64::consts::PI).abs() < 1e-6,
        "{}",
        exit.value
    );
    let last = *trajectory.t.last().unwrap();
    assert!(
        last <= exit.t && exit.t - last < 0.01 + 1e-12,
        "{last} vs {}",
        exit.t
    );
    assert!(
        trajectory
            .q
            .iter()
            .all(|q| q[0].abs() < std::f64::consts::PI)
    );
    // energy conservation fixes the exit time: θ̇² = θ̇0² − 2 (g/L)(1 − cos θ), so
    // t = ∫ dθ / θ̇ from 0 to π (midpoint rule on a fine grid as the independent answer)
    let (g, l) = (s.params[2], s.params[1]);
    let names: Vec<&str> = pendulum.parameters().iter().map(|p| p.name).collect();
    assert_eq!(names, ["m", "L", "g"]);
    let n = 200_000;
    let expected: f64 = (0..n)
        .map(|k| {
            let theta = (k as f64 + 0.5) * std::f64::consts::PI / n as f64;
            let speed = (64.0 - 2.0 * g / l * (1.0 - theta.cos())).sqrt();
            std::f64::consts::PI / n as f64 / speed
        })
        .sum();
    assert!(
        (exit.t - expected).abs() < 1e-6,
        "exit at {} vs {expected}",
        exit.t
    );
}

#[test]
fn a_reported_domain_exit_lets_the_run_go_on() {
    let pendulum = model("simple_pendulum");
    let mut s = setup(pendulum, vec![0.0], vec![8.0], 3.0, dopri(1e-10));
    s.on_domain_exit = OnDomainExit::Report;
    let trajectory = run(pendulum, &s, &mut OpenLoop);
    assert!(trajectory.ending.is_ok());
    assert!(!trajectory.exits.is_empty());
    assert_eq!(*trajectory.t.last().unwrap(), 3.0);
}

/// A law that records when it is called and returns a constant force.
struct Recorder {
    calls: Vec<f64>,
}

impl Controller for Recorder {
    fn inputs(&mut self, t: f64, _q: &[f64], _qd: &[f64], u: &mut [f64]) {
        self.calls.push(t);
        u.fill(1.0);
    }
}

#[test]
fn a_sampled_law_is_called_exactly_at_its_sample_instants() {
    let crane = model("pendulum_moving_attachment");
    for integrator in [dopri(1e-9), Integrator::RungeKutta4 { step: 0.005 }] {
        let mut s = setup(crane, vec![0.0, 0.1], vec![0.0, 0.0], 1.0, integrator);
        s.sample_time = Some(0.05);
        let mut recorder = Recorder { calls: Vec::new() };
        let trajectory = run(crane, &s, &mut recorder);
        assert!(trajectory.ending.is_ok());
        assert_eq!(recorder.calls.len(), 20, "{:?}", recorder.calls);
        for (k, t) in recorder.calls.iter().enumerate() {
            assert!((t - 0.05 * k as f64).abs() < 1e-12, "call {k} at {t}");
        }
    }
}

#[test]
fn a_short_force_pulse_gives_the_impulse_over_the_inertia() {
    // the attachment point of the pendulum crane, at rest: a pulse F on x0 for δ s gives
    // momentum F δ to the whole crane (the rope force is internal); the load hangs at
    // x0 − L sin θ, so (m0 + m) ẋ0 − m L cos θ θ̇ = F δ right after it
    let crane = model("pendulum_moving_attachment");
    let mut s = setup(crane, vec![0.0, 0.0], vec![0.0, 0.0], 0.2, dopri(1e-11));
    let (force, start, end) = (50.0, 0.05, 0.06);
    s.disturbances = vec![Disturbance {
        coordinate: 0,
        start,
        end,
        value: force,
    }];
    let trajectory = run(crane, &s, &mut OpenLoop);
    let names: Vec<&str> = crane.parameters().iter().map(|p| p.name).collect();
    assert_eq!(names, ["m0", "m", "L", "g"]);
    let (m0, m, l) = (s.params[0], s.params[1], s.params[2]);
    let k = trajectory
        .t
        .iter()
        .position(|t| (t - 0.1).abs() < 1e-9)
        .unwrap();
    let (q, qd) = (&trajectory.q[k], &trajectory.qd[k]);
    let momentum = (m0 + m) * qd[0] - m * l * q[1].cos() * qd[1];
    assert!(
        (momentum - force * (end - start)).abs() < 1e-8,
        "{momentum}"
    );
    // and nothing moved before the pulse
    assert!(trajectory.qd[..5].iter().all(|v| v[0] == 0.0));
}

#[test]
fn the_noise_sequence_is_splitmix64() {
    // the reference outputs of splitmix64 (Vigna's splitmix64.c) for the seed 1234567
    let mut sequence = NoiseSequence::new(1_234_567);
    let expected = [
        6457827717110365317u64,
        3203168211198807973,
        9817491932198370423,
    ];
    for value in expected {
        assert_eq!(sequence.next_u64(), value);
    }
    // and the normals have mean 0 and variance 1
    let mut sequence = NoiseSequence::new(7);
    let draws: Vec<f64> = (0..200_000).map(|_| sequence.next_normal()).collect();
    let mean = draws.iter().sum::<f64>() / draws.len() as f64;
    let variance = draws.iter().map(|d| (d - mean).powi(2)).sum::<f64>() / draws.len() as f64;
    assert!(
        mean.abs() < 0.01 && (variance - 1.0).abs() < 0.01,
        "{mean} {variance}"
    );
}
