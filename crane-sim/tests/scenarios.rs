//! Every scenario file in `scenarios/`: it reads, runs to its end, each of the paper's claims
//! has the verdict the file records, that verdict survives a 100× looser and a 100× tighter
//! tolerance, the law's Lyapunov function behaves as the paper claims, and the trajectory
//! agrees with the independent CasADi integration in `tests/fixtures/trajectories/`.

mod common;

use common::{fastest_lyapunov_rate, root, rtol, run, scaled, scenarios};
use crane_sim::controller::LyapunovClaim;
use crane_sim::metrics::{claim_value, comparison_holds};
use crane_sim::scenario::parse_scenario;
use std::path::PathBuf;

#[test]
fn every_scenario_runs_and_every_claim_has_its_recorded_verdict_at_three_tolerances() {
    let mut failures = Vec::new();
    let mut claims = 0;
    for scenario in scenarios() {
        for factor in [1.0, 100.0, 0.01] {
            let trajectory = run(&scenario, scaled(scenario.setup.integrator, factor));
            if let Err(e) = &trajectory.ending {
                failures.push(format!(
                    "{} (tolerance ×{factor}): ended early {e}",
                    scenario.path
                ));
                continue;
            }
            for claim in &scenario.claims {
                claims += 1;
                let ours = claim_value(&scenario, &trajectory, claim);
                let holds = ours.is_some_and(|v| comparison_holds(claim, v));
                if holds != claim.agrees {
                    failures.push(format!(
                        "{}:{} (tolerance ×{factor}): \"{}\": paper {}, ours {ours:?}, recorded {}",
                        scenario.path,
                        claim.line,
                        claim.text,
                        claim.paper,
                        if claim.agrees { "agrees" } else { "disagrees" }
                    ));
                }
            }
        }
    }
    assert!(claims > 0);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn each_laws_lyapunov_function_behaves_as_the_paper_claims() {
    let mut checked = 0;
    for scenario in scenarios() {
        let Some(spec) = &scenario.controller else {
            continue;
        };
        let claim = spec.law.lyapunov;
        let trajectory = run(&scenario, scenario.setup.integrator);
        let values = trajectory.lyapunov.as_deref().unwrap_or(&[]);
        if claim == LyapunovClaim::None {
            assert!(
                values.is_empty(),
                "{}: a law without a Lyapunov function returned one",
                scenario.path
            );
            continue;
        }
        assert_eq!(values.len(), trajectory.t.len(), "{}", scenario.path);
        // pointwise, at every sample of the run: V̇ ≤ 0 up to the difference quotient's rounding
        // (1e-16 V / 1e-6 s, far below the bound used here)
        let bound = 1e-6 * values[0].abs().max(1.0);
        let fastest_rise = fastest_lyapunov_rate(&scenario, &trajectory);
        // along the run: the integrator's local errors are about rtol relative to the state, so
        // V can wobble by a few hundred times rtol·V(0) in all without the law being at fault
        let slack = 1e3 * rtol(scenario.setup.integrator) * values[0].abs().max(1.0);
        let rise: f64 = values.windows(2).map(|w| (w[1] - w[0]).max(0.0)).sum();
        // the proofs assume the law knows the plant and nothing else pushes it: where a
        // scenario breaks that on purpose (a wrong payload mass, a gust, noisy measurements),
        // the pointwise claim is about another system
        let believed_right = spec.believed == scenario.setup.params;
        let undisturbed = scenario.setup.disturbances.is_empty() && scenario.setup.noise.is_none();
        match claim {
            LyapunovClaim::NonIncreasing if !believed_right => assert!(
                fastest_rise > 10.0 * bound,
                "{}: with parameters the law does not know, V̇ stays below {fastest_rise}",
                scenario.path
            ),
            LyapunovClaim::NonIncreasing => {
                assert!(
                    fastest_rise <= bound,
                    "{}: V̇ reaches {fastest_rise} > {bound}",
                    scenario.path
                );
                assert!(
                    !undisturbed || rise <= slack,
                    "{}: V rises by {rise} in all (allowed {slack})",
                    scenario.path
                );
            }
            // ten times the bound is still a million times the difference quotient's rounding
            LyapunovClaim::Refuted => assert!(
                fastest_rise > 10.0 * bound,
                "{}: V̇ stays below {fastest_rise}: the refutation does not hold here",
                scenario.path
            ),
            LyapunovClaim::None => unreachable!(),
        }
        checked += 1;
    }
    assert!(checked > 0);
}

#[derive(serde::Deserialize)]
struct Fixture {
    t: Vec<f64>,
    q: Vec<Vec<f64>>,
    qd: Vec<Vec<f64>>,
    u: Vec<Vec<f64>>,
    rtol: f64,
}

#[test]
fn trajectories_agree_with_the_independent_casadi_integration() {
    let dir = root().join("tests/fixtures/trajectories");
    let mut compared = 0;
    let mut failures = Vec::new();
    for scenario in scenarios() {
        let path = dir.join(format!("{}.json", scenario.name));
        let text = std::fs::read_to_string(&path).unwrap_or_else(|e| {
            panic!(
                "{}: {e}; run build-tools/casadi/simulate.py",
                path.display()
            )
        });
        let fixture: Fixture = serde_json::from_str(&text).unwrap();
        let trajectory = run(&scenario, scenario.setup.integrator);
        // both sides hold their local errors to their rtol; the global error of either grows
        // with the run's length and the closed loop's sensitivity, bounded here by 10⁴ rtol
        // in the units of each coordinate (plus the same relative to its size)
        let tolerance = 1e4 * rtol(scenario.setup.integrator).max(fixture.rtol);
        let mut worst = (0.0f64, 0.0, "");
        for (k, t) in fixture.t.iter().enumerate() {
            let Some(j) = trajectory.t.iter().position(|s| (s - t).abs() < 1e-9) else {
                continue;
            };
            for (i, info) in scenario.model.coordinates().iter().enumerate() {
                for (ours, theirs) in [
                    (trajectory.q[j][i], fixture.q[k][i]),
                    (trajectory.qd[j][i], fixture.qd[k][i]),
                ] {
                    let error = (ours - theirs).abs() / (1.0 + theirs.abs());
                    if error > worst.0 {
                        worst = (error, *t, info.name);
                    }
                }
            }
        }
        if worst.0 > tolerance {
            failures.push(format!(
                "{}: differs from CasADi by {:.3e} (allowed {tolerance:.1e}) in {} at t = {}",
                scenario.path, worst.0, worst.2, worst.1
            ));
        }
        // the inputs applied at each sample (after saturation; a sampled law's new input at
        // its sample instants), relative to the largest of each input over the run: a law's
        // gains magnify the states' differences, so the inputs are judged on their own scale
        let inputs = fixture.u.first().map_or(0, Vec::len);
        let mut worst_input = (0.0f64, 0.0, 0);
        for j in 0..inputs {
            let scale = 1.0 + fixture.u.iter().map(|u| u[j].abs()).fold(0.0, f64::max);
            for (k, t) in fixture.t.iter().enumerate() {
                let Some(i) = trajectory.t.iter().position(|s| (s - t).abs() < 1e-9) else {
                    continue;
                };
                let error = (trajectory.u[i][j] - fixture.u[k][j]).abs() / scale;
                if error > worst_input.0 {
                    worst_input = (error, *t, j);
                }
            }
        }
        if worst_input.0 > tolerance {
            failures.push(format!(
                "{}: input {} differs from CasADi's by {:.3e} of its largest value (allowed {tolerance:.1e}) at t = {}",
                scenario.path, worst_input.2, worst_input.0, worst_input.1
            ));
        }
        compared += 1;
    }
    assert!(compared > 0);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn every_law_is_used_by_a_scenario() {
    let used: Vec<&str> = scenarios()
        .iter()
        .filter_map(|s| s.controller.as_ref().map(|c| c.law.name))
        .collect();
    for law in crane_sim::laws::all() {
        assert!(
            used.contains(&law.name),
            "law `{}` has no scenario",
            law.name
        );
    }
}

#[test]
fn bad_scenario_files_get_their_recorded_diagnostics() {
    // each tests/bad-scenarios/<name>.toml sits next to <name>.txt, the diagnostic it must give;
    // UPDATE_SNAPSHOTS=1 rewrites them
    let dir = root().join("crane-sim/tests/bad-scenarios");
    let update = std::env::var_os("UPDATE_SNAPSHOTS").is_some();
    let mut checked = 0;
    let mut entries: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    entries.sort();
    for path in entries
        .iter()
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
    {
        let text = std::fs::read_to_string(path).unwrap();
        let shown = format!(
            "bad-scenarios/{}",
            path.file_name().unwrap().to_string_lossy()
        );
        let message = match parse_scenario(&shown, &text) {
            Ok(_) => panic!("{shown} was accepted"),
            Err(d) => d.to_string() + "\n",
        };
        let snapshot = path.with_extension("txt");
        if update {
            std::fs::write(&snapshot, &message).unwrap();
        }
        let expected = std::fs::read_to_string(&snapshot).unwrap_or_default();
        assert_eq!(message, expected, "{shown}");
        checked += 1;
    }
    assert!(checked >= 10, "{checked}");
}

#[test]
fn the_simulations_document_is_current() {
    // docs/simulations.md is written by `crane simulate scenarios/*.toml --out docs/simulations
    // --markdown docs/simulations.md`; its tables must be what the scenarios give now
    let sections: Vec<String> = scenarios()
        .iter()
        .map(|scenario| {
            let trajectory = run(scenario, scenario.setup.integrator);
            let image = format!("simulations/{}.svg", scenario.name);
            crane_sim::report::markdown_section(scenario, &trajectory, &image)
        })
        .collect();
    let expected = crane_sim::report::markdown_document(&sections);
    let path = root().join("docs/simulations.md");
    let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        on_disk == expected,
        "docs/simulations.md is stale: run cargo run --release --bin crane -- simulate scenarios/*.toml --out docs/simulations --markdown docs/simulations.md --html"
    );
}
