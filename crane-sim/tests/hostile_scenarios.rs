//! Scenario files are user input: whatever a file says, reading it gives a scenario or a
//! diagnostic, and running what was read ends, or stops with an error, in bounded work, never
//! a panic. Deterministic mutations of every shipped scenario file, many of them hostile
//! (huge, tiny, non-finite and negative numbers, destabilising gains, long runs, broken
//! syntax, unknown names, deep nesting).

use crane_sim::scenario::parse_scenario;
use crane_tests::sampling::{Uniform, mutate};

const INSERTS: &[&str] = &[
    "1e308",
    "-1e308",
    "1e-320",
    "nan",
    "inf",
    "-inf",
    "-0.0",
    "0",
    "1e400",
    "[[[[[[[[[[",
    "\"\u{202e}\"",
    "{}",
    "[]",
    "9223372036854775807",
    "-1",
    "\"x\"",
    "=",
    "\n[claims]\n",
    "\n[[claims]]\n",
    "theta",
    "u.x",
    "x_dot",
    "\n[controller]\n",
    "\"",
    "#",
    "\\",
    "\u{0}",
    "-50",
    "1e6",
    "\nmax_evaluations = 1\n",
    "\non_domain_exit = \"report\"\n",
    "\n[target]\nq = { x = 1e300 }\n",
    "\n[[disturbance]]\ncoordinate = \"x\"\nstart = 0\nend = 1e300\nvalue = 1e300\n",
];

/// Every shipped scenario file, whatever is in `scenarios/`.
fn shipped() -> Vec<String> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    files
        .iter()
        .map(|p| std::fs::read_to_string(p).unwrap())
        .collect()
}

/// Runs what was read on a small work budget, so that a run the mutation made stiff or
/// unstable must end by the limit, not hang.
fn run_bounded(scenario: &crane_sim::scenario::Scenario) {
    let mut setup = scenario.setup.clone();
    setup.max_evaluations = setup.max_evaluations.min(2_000);
    let mut scenario = scenario.clone();
    // a receding-horizon law solves a program at every sample: a few samples of a few
    // iterations each, on a horizon a file may make as long as its limits allow, are enough
    // to see that it ends
    if let Some(problem) = scenario
        .controller
        .as_mut()
        .and_then(|c| c.predictive.as_mut())
        .map(|p| &mut p.problem)
    {
        if problem.horizon.intervals * problem.horizon.substeps > 4_000 {
            return;
        }
        problem.solver.max_iterations = problem.solver.max_iterations.min(2);
        setup.max_evaluations = setup.max_evaluations.min(200);
    }
    let Ok(mut controller) = scenario.law() else {
        return;
    };
    let _ = crane_sim::simulate::simulate(
        scenario.model.id(),
        &setup,
        controller.as_mut(),
        &mut |_| {},
    );
}

#[test]
fn mutated_scenario_files_are_read_or_refused_never_a_panic() {
    let mut rng = Uniform(0x853c_49e6_748f_ea9b);
    let (mut accepted, mut refused) = (0, 0);
    let bases = shipped();
    assert!(!bases.is_empty());
    for case in 0..3000 {
        let base = &bases[case % bases.len()];
        let text = mutate(&mut rng, base, INSERTS);
        let outcome =
            std::panic::catch_unwind(|| match parse_scenario("scenarios/mutated.toml", &text) {
                Ok(scenario) => {
                    run_bounded(&scenario);
                    true
                }
                Err(_) => false,
            });
        match outcome {
            Ok(true) => accepted += 1,
            Ok(false) => refused += 1,
            Err(_) => panic!("case {case} panicked on:\n{text}"),
        }
    }
    // the mutations must exercise both outcomes, or the test says nothing
    assert!(
        accepted > 100 && refused > 100,
        "{accepted} accepted, {refused} refused"
    );
}

#[test]
fn a_fast_oscillation_ends_at_the_work_limit_not_after_hours() {
    // g = 1e8 makes the pendulum swing at 10⁴ rad/s: five seconds of it at rtol 1e-9 take
    // millions of steps; the run must end at its limit with what it computed
    let text = r#"title = "a pendulum in a huge gravity field"
model = "simple_pendulum"

[source]
paper = "none"
section = "none"
figure = "none"

[parameters]
g = 1e8

[initial]
q = { theta = 1.0 }

[simulation]
duration = 5.0
integrator = "dopri5"
rtol = 1e-9
atol = 1e-11
output_step = 0.01
max_evaluations = 100000
"#;
    let scenario = parse_scenario("scenarios/fast.toml", text).unwrap();
    let mut controller = scenario.law().unwrap();
    let trajectory = crane_sim::simulate::simulate(
        scenario.model.id(),
        &scenario.setup,
        controller.as_mut(),
        &mut |_| {},
    )
    .unwrap();
    assert!(
        matches!(
            trajectory.ending,
            Err(crane_sim::simulate::SimulationError::WorkLimit {
                evaluations: 100_000,
                ..
            })
        ),
        "{:?} after {:?}",
        trajectory.ending,
        trajectory.statistics
    );
    assert!(trajectory.statistics.evaluations <= 100_001);
    assert!(
        !trajectory.t.is_empty(),
        "the samples up to the limit are kept"
    );
}
