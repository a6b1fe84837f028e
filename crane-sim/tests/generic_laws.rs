//! The laws for any model, against what is known of them without their code: the generic LQR
//! against the knuckle crane's LQR written from the paper; PD and NMPC at an equilibrium
//! against the model's own gravity; NMPC's closed loop from random starts near its target
//! (it arrives, every applied input within its bounds, every sample's solve converged).

mod common;

use common::{root, run};
use crane_sim::scenario::parse_scenario;
use proptest::prelude::*;

fn scenario_text(name: &str) -> String {
    std::fs::read_to_string(root().join("scenarios").join(name)).unwrap()
}

/// The scenario `name` with its `[initial]` q replaced and its run cut to `duration` s.
fn variant(name: &str, initial_q: &str, duration: f64) -> crane_sim::scenario::Scenario {
    let text = scenario_text(name);
    let start = text.find("\n[initial]").unwrap();
    let end = text[start + 1..].find("\n[").unwrap() + start + 1;
    let mut text = format!(
        "{}\n[initial]\nq = {{ {initial_q} }}\n{}",
        &text[..start],
        &text[end..]
    );
    let d = text.find("\nduration = ").unwrap();
    let line_end = text[d + 1..].find('\n').unwrap() + d + 1;
    text.replace_range(d + 1..line_end, &format!("duration = {duration}"));
    parse_scenario(name, &text).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn the_generic_lqr_is_the_knuckle_cranes_lqr_written_from_the_paper() {
    let paper = parse_scenario(
        "knuckle_boom_crane_lqr_nominal.toml",
        &scenario_text("knuckle_boom_crane_lqr_nominal.toml"),
    )
    .unwrap();
    let generic_text = scenario_text("knuckle_boom_crane_lqr_nominal.toml")
        .replace("law = \"ambrosino_garone_lqr\"", "law = \"lqr\"")
        .replace("r_alpha", "r_u1")
        .replace("r_beta", "r_u2")
        .replace("r_gamma", "r_u3")
        .replace("r_d =", "r_u4 =");
    let generic = parse_scenario("generic", &generic_text).unwrap_or_else(|e| panic!("{e}"));
    let mut a = paper.law().unwrap();
    let mut b = generic.law().unwrap();
    // the paper's law regulates about the plumb target: the generic one finds the same rest
    let mut rng = crane_tests::sampling::Uniform(7);
    for _ in 0..20 {
        let q: Vec<f64> = paper
            .target
            .iter()
            .map(|t| t + 0.2 * (rng.draw() - 0.5))
            .collect();
        let qd: Vec<f64> = (0..6).map(|_| 0.2 * (rng.draw() - 0.5)).collect();
        let (mut ua, mut ub) = ([0.0; 4], [0.0; 4]);
        a.inputs(0.0, &q, &qd, &mut ua);
        b.inputs(0.0, &q, &qd, &mut ub);
        for j in 0..4 {
            assert!(
                (ua[j] - ub[j]).abs() <= 1e-6 * ua[j].abs().max(1.0),
                "{ua:?} vs {ub:?}"
            );
        }
    }
}

#[test]
fn pd_and_nmpc_hold_an_equilibrium_with_the_models_own_gravity() {
    // at the knuckle crane's target at rest the only inputs that hold it are G's actuated rows
    for name in [
        "knuckle_boom_crane_nmpc_nominal.toml",
        "knuckle_boom_crane_lqr_nominal.toml",
    ] {
        let mut text = scenario_text(name);
        if name.contains("lqr") {
            let start = text.find("[controller]").unwrap();
            let end = text[start..].find("\n[simulation]").unwrap() + start;
            text.replace_range(
                start..end,
                "[controller]\nlaw = \"pd\"\ngains = { k_p_alpha = 1e3, k_p_beta = 1e4, k_p_gamma = 1e4, k_p_d = 1e3, k_d_alpha = 1e2, k_d_beta = 1e3, k_d_gamma = 1e3, k_d_d = 1e2 }\n",
            );
        }
        let scenario = parse_scenario(name, &text).unwrap_or_else(|e| panic!("{e}"));
        let model = scenario.model;
        let q = scenario.target.clone();
        let gravity = model
            .gravity_vector(&scenario.controller.as_ref().unwrap().believed, &q)
            .unwrap();
        let mut law = scenario.law().unwrap();
        let mut u = [0.0; 4];
        law.inputs(0.0, &q, &[0.0; 6], &mut u);
        for j in 0..4 {
            assert!(
                (u[j] - gravity[j]).abs() <= 1e-6 * gravity[j].abs().max(1.0),
                "{name}: u = {u:?}, G = {gravity:?}"
            );
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 4, ..ProptestConfig::default() })]

    #[test]
    fn nmpc_brings_the_tower_crane_to_its_target_from_nearby_starts(
        phi in 0.7..1.3f64,
        r in 20.0..30.0f64,
        theta_1 in -0.05..0.05f64,
        theta_2 in -0.05..0.05f64,
    ) {
        let initial = format!("phi = {phi}, r = {r}, theta_1 = {theta_1}, theta_2 = {theta_2}");
        let scenario = variant("tower_crane_drag_nmpc.toml", &initial, 20.0);
        let trajectory = run(&scenario, scenario.setup.integrator);
        prop_assert!(trajectory.ending.is_ok(), "{:?}", trajectory.ending);
        let last = trajectory.q.last().unwrap();
        prop_assert!((last[0] - 1.0).abs() < 2e-3, "phi ends at {}", last[0]);
        prop_assert!((last[1] - 25.0).abs() < 2e-2, "r ends at {}", last[1]);
        for u in &trajectory.u {
            prop_assert!(u[0].abs() <= 2.0e5 && u[1].abs() <= 5000.0, "{u:?}");
        }
        let report = trajectory.solver.unwrap();
        prop_assert_eq!(report.qp_failed + report.line_search_failed, 0, "{:?}", report);
    }
}

#[test]
fn the_real_time_iteration_follows_the_converged_nmpc() {
    // one SQP iteration per sample, warm-started by the shifted plan, tracks the converged
    // controller closely once the first samples have converged it
    let converged = variant("tower_crane_drag_nmpc.toml", "phi = 0.9, r = 24.0", 10.0);
    let text = scenario_text("tower_crane_drag_nmpc.toml").replace(
        "horizon = { duration = 10.0, intervals = 40 }",
        "horizon = { duration = 10.0, intervals = 40 }\niterations = \"real-time\"",
    );
    let start = text.find("\n[initial]").unwrap();
    let end = text[start + 1..].find("\n[").unwrap() + start + 1;
    let text = format!(
        "{}\n[initial]\nq = {{ phi = 0.9, r = 24.0 }}\n{}",
        &text[..start],
        &text[end..]
    )
    .replace("duration = 40.0", "duration = 10.0");
    let real_time = parse_scenario("real-time", &text).unwrap_or_else(|e| panic!("{e}"));
    let a = run(&converged, converged.setup.integrator);
    let b = run(&real_time, real_time.setup.integrator);
    let report = b.solver.unwrap();
    // the first sample is solved to the tolerance; every later one is a single iteration
    assert_eq!(report.median_iterations, 1.0, "{report:?}");
    let last = (a.q.last().unwrap(), b.q.last().unwrap());
    assert!((last.0[0] - last.1[0]).abs() < 1e-2, "{last:?}");
    assert!((last.0[1] - last.1[1]).abs() < 5e-2, "{last:?}");
}
