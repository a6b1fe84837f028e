//! The run-time evaluator against the generated Rust: every model file of `models/` is run
//! through the pipeline in-process into tapes ([`build_tools::tape`]), and every function of
//! the table is run at random states beside the compiled function it stands for. Both
//! evaluate the same program, so they agree to rounding: each entry within 1e-12 of the
//! quantity's largest (the compiled code multiplies small powers out and pairs sin with cos,
//! the tape calls powi, sin and cos).

use build_tools::functions::{FUNCTIONS, Kind};
use build_tools::tape::{Arguments, TapeModel};
use crane_models::runtime::{LagrangianModel, ModelVisitor};
use crane_tests::sampling::Uniform;
use crane_tests::twins::{State, generated};

const STATES: usize = 30;
const TOLERANCE: f64 = 1e-12;

struct Visit<'a> {
    tape: &'a TapeModel,
    seed: u64,
}

impl ModelVisitor for Visit<'_> {
    type Output = (Vec<String>, usize);

    fn visit<M: LagrangianModel<N> + 'static, const N: usize>(self) -> Self::Output {
        let mut failures = Vec::new();
        let mut compared = 0;
        let mut rng = Uniform(self.seed);
        for k in 0..STATES {
            let state = State::random::<M, N>(&mut rng);
            let hoisted = self.tape.hoisted(&state.values);
            let arguments = Arguments {
                q: &state.q,
                qd: &state.qd,
                qdd: &state.qdd,
                u: &state.u,
                params: &state.values,
                hoisted: &hoisted,
            };
            for function in FUNCTIONS {
                let tape = self
                    .tape
                    .function(function.name)
                    .expect("a tape per function");
                let mut registers = vec![0.0; tape.registers()];
                let mut outputs: Vec<Vec<f64>> =
                    tape.sizes().iter().map(|&s| vec![f64::NAN; s]).collect();
                let mut slices: Vec<&mut [f64]> = outputs.iter_mut().map(|o| &mut o[..]).collect();
                tape.run(&arguments, &mut registers, &mut slices);
                // the forward-dynamics program holds M, C q̇, G and the inverse dynamics'
                // derivatives at the accelerations it is given
                let expected = match function.kind {
                    Kind::Evaluation => generated::<M, N>(function.name, &state),
                    Kind::ForwardDynamicsDerivatives => generated::<M, N>(
                        "mass_coriolis_force_gravity",
                        &state,
                    )
                    .and_then(|mut first| {
                        first.extend(generated::<M, N>("inverse_dynamics_derivatives", &state)?);
                        Ok(first)
                    }),
                };
                let Ok(expected) = expected else {
                    failures.push(format!(
                        "{} at state {k}: the compiled model refuses",
                        function.name
                    ));
                    continue;
                };
                assert_eq!(expected.len(), outputs.len(), "{}", function.name);
                for (o, (want, got)) in expected.iter().zip(&outputs).enumerate() {
                    let scale = want.iter().fold(1.0f64, |s, v| s.max(v.abs()));
                    for (i, (w, g)) in want.iter().zip(got).enumerate() {
                        compared += 1;
                        if (w - g).abs() > TOLERANCE * scale {
                            failures.push(format!(
                                "{} output {o} entry {i} at state {k}: compiled {w:e}, tape {g:e}",
                                function.name
                            ));
                        }
                    }
                }
            }
        }
        (failures, compared)
    }
}

#[test]
fn every_model_file_evaluated_at_run_time_is_the_compiled_model() {
    let dir = crane_tests::workspace_root().join("models");
    let files = build_tools::generate::model_files(&dir).expect("models/ lists");
    assert!(!files.is_empty());
    let mut failures = Vec::new();
    for (seed, path) in files.iter().enumerate() {
        let id = path
            .file_stem()
            .and_then(|s| s.to_str())
            .expect("a UTF-8 stem");
        let tape = TapeModel::from_file(path).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(tape.model.id, id);
        let (found, compared) = crane_models::generated::visit(
            id,
            Visit {
                tape: &tape,
                seed: 7 + seed as u64,
            },
        )
        .unwrap_or_else(|| panic!("no compiled model `{id}`"));
        assert!(
            compared >= STATES * FUNCTIONS.len(),
            "{id}: {compared} entries compared"
        );
        failures.extend(found);
    }
    let shown: Vec<&String> = failures.iter().take(20).collect();
    assert!(
        failures.is_empty(),
        "{} disagreements, the first:\n{shown:#?}",
        failures.len()
    );
}

#[test]
fn a_bad_model_file_gets_the_generators_diagnostic() {
    let path = crane_tests::workspace_root().join("models/simple_pendulum.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let broken = text.replacen("[energy]", "[energy]\nbogus = 1", 1);
    let from_tape = TapeModel::new("my_crane.toml", &broken)
        .map(drop)
        .unwrap_err();
    let from_generator = build_tools::generate_model("my_crane.toml", &broken)
        .map(drop)
        .unwrap_err();
    assert_eq!(from_tape, from_generator);
    assert!(
        from_tape.to_string().starts_with("my_crane.toml:"),
        "{from_tape}"
    );
}
