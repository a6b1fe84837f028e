//! What the scenario tests share: reading every scenario, building its law, running it, and
//! the Lyapunov function's rate along the closed loop.
#![allow(dead_code)] // each test file uses its own part

use crane_sim::controller::Controller;
use crane_sim::integrate::Tolerances;
use crane_sim::scenario::{Scenario, parse_scenario};
use crane_sim::simulate::{Integrator, Trajectory, simulate};
use std::path::PathBuf;

/// The workspace root, as the workspace's tests crate finds it.
pub use crane_tests::workspace_root as root;

pub fn scenarios() -> Vec<Scenario> {
    let mut paths: Vec<PathBuf> = std::fs::read_dir(root().join("scenarios"))
        .expect("scenarios/")
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    paths.sort();
    assert!(!paths.is_empty());
    // shown as the repository names them, as the command line and the docs do
    paths
        .iter()
        .map(|p| {
            let shown = format!("scenarios/{}", p.file_name().unwrap().to_string_lossy());
            let text = std::fs::read_to_string(p).unwrap();
            parse_scenario(&shown, &text).unwrap_or_else(|e| panic!("{e}"))
        })
        .collect()
}

pub fn law(scenario: &Scenario) -> Box<dyn Controller> {
    scenario
        .law()
        .unwrap_or_else(|e| panic!("{}: {e}", scenario.path))
}

pub fn run(scenario: &Scenario, integrator: Integrator) -> Trajectory {
    let mut setup = scenario.setup.clone();
    setup.integrator = integrator;
    let mut controller = law(scenario);
    simulate(
        scenario.model.id(),
        &setup,
        controller.as_mut(),
        &mut |_| {},
    )
    .expect("registered model")
}

pub fn scaled(integrator: Integrator, factor: f64) -> Integrator {
    match integrator {
        Integrator::DormandPrince(t) => Integrator::DormandPrince(Tolerances {
            rtol: t.rtol * factor,
            atol: t.atol * factor,
        }),
        Integrator::RungeKutta4 { step } => Integrator::RungeKutta4 { step },
    }
}

pub fn rtol(integrator: Integrator) -> f64 {
    match integrator {
        Integrator::DormandPrince(t) => t.rtol,
        // RK4 at the steps scenarios use is accurate to about h⁴ per unit time
        Integrator::RungeKutta4 { step } => step.powi(4),
    }
}

/// dV/dt along the closed loop at a state: V's central difference along ẋ = (q̇, q̈), q̈ from the
/// plant's forward dynamics under the law's input. Independent of the integrator.
pub fn lyapunov_rate(
    scenario: &Scenario,
    controller: &mut dyn Controller,
    q: &[f64],
    qd: &[f64],
) -> f64 {
    let model = scenario.model;
    let actuators = &scenario.setup.actuators;
    let m = model.inputs().len();
    let mut u = vec![0.0; m + actuators.len()];
    controller.inputs(0.0, q, qd, &mut u);
    let mut tau = model
        .generalized_forces(&scenario.setup.params, q, qd, &u[..m])
        .unwrap_or_else(|e| panic!("{}: {e}", scenario.path));
    for (&i, value) in actuators.iter().zip(&u[m..]) {
        tau[i] += value;
    }
    let qdd = model
        .forward_dynamics(&scenario.setup.params, q, qd, &tau)
        .unwrap_or_else(|e| panic!("{}: {e}", scenario.path));
    let epsilon = 1e-6;
    let at = |s: f64| {
        let q: Vec<f64> = q.iter().zip(qd).map(|(q, v)| q + s * v).collect();
        let qd: Vec<f64> = qd.iter().zip(&qdd).map(|(v, a)| v + s * a).collect();
        controller
            .lyapunov(&q, &qd)
            .expect("the law has a Lyapunov function")
    };
    (at(epsilon) - at(-epsilon)) / (2.0 * epsilon)
}

/// The largest dV/dt over the samples of a run, each from [`lyapunov_rate`].
pub fn fastest_lyapunov_rate(scenario: &Scenario, trajectory: &Trajectory) -> f64 {
    let mut controller = law(scenario);
    trajectory
        .q
        .iter()
        .zip(&trajectory.qd)
        .map(|(q, qd)| lyapunov_rate(scenario, controller.as_mut(), q, qd))
        .fold(f64::NEG_INFINITY, f64::max)
}
