//! The pipeline never panics, never hangs and never emits broken Rust, on arbitrary
//! text, on mutated model files and on generated model files that put hostile
//! expressions and text into a small valid model.
//!
//! Every input runs through [`check`]: `generate_model` in a thread of its own with a
//! 2 MiB stack (the default for spawned threads), so the stack it gets does not depend
//! on how the tests are run. The properties, for every input:
//!
//! - it does not panic, and returns within [`LIMIT`], measured per input;
//! - when it returns `Ok`, the source parses as a Rust file (`syn::parse_file`), has no
//!   control character but `\n`, no bidirectional-text control, and every float literal
//!   in it is finite;
//! - when the generated model file carries a reference for its energies (most generated
//!   expressions do: their values are known), the emitted `V`, `G`, `T` and `M[0][0]`,
//!   run by a small interpreter of the emitted code, equal the reference at a point, so
//!   an overflow that wraps silently shows up too.
//!
//! A stack overflow aborts the process it happens in, and a hang cannot be stopped
//! inside it, so every fuzzing test runs its cases in a child process (proptest's
//! `fork`): an abort fails that test with the input that caused it, and after a hang
//! the child exits so the runaway computation dies with it. The listed inputs of
//! [`the_listed_inputs`] each get a child process of their own for the same reason.

use build_tools::generate_model;
use crane_tests::checks::{Scale, close};
use crane_tests::workspace_root;
use num_dual::{Dual64, DualNum};
use proptest::prelude::*;
use proptest::test_runner::{TestCaseError, TestRunner};
use std::collections::BTreeMap;
use std::fmt;
use std::path::PathBuf;
use std::sync::LazyLock;
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// Longest any one input may take.
const LIMIT: Duration = Duration::from_secs(10);

/// Stack of the thread each input runs in: the default of spawned threads, stated so
/// that `RUST_MIN_STACK` does not change it.
const STACK: usize = 2 << 20;

/// The configuration of every fuzzing test: `cases` inputs, each case in a child
/// process, a generous time-out in the parent on top of the per-input [`LIMIT`], and a
/// bounded shrink (a shrink step that hangs costs [`LIMIT`]).
fn config(cases: u32) -> ProptestConfig {
    // CI draws the same inputs on every run, so what lands is what was seen to pass there;
    // elsewhere every run explores new ones
    let rng_seed = if std::env::var_os("CI").is_some() {
        proptest::test_runner::RngSeed::Fixed(20_261_215)
    } else {
        proptest::test_runner::RngSeed::Random
    };
    ProptestConfig {
        cases,
        rng_seed,
        fork: true,
        timeout: 3 * LIMIT.as_millis() as u32,
        failure_persistence: None,
        max_shrink_iters: 256,
        max_shrink_time: 60_000,
        ..ProptestConfig::default()
    }
}

// ---------------------------------------------------------------- running one input

/// One input: the model file's text, a short description for messages, and, when it
/// is known, what its energies evaluate to.
#[derive(Clone)]
struct Case {
    label: String,
    text: String,
    reference: Option<Reference>,
}

impl fmt::Debug for Case {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // thousands of terms would bury the message: the description, then the text cut
        // short
        const SHOWN: usize = 1500;
        let chars = self.text.chars().count();
        if chars <= SHOWN {
            write!(f, "{}:\n{}", self.label, self.text)
        } else {
            let head: String = self.text.chars().take(SHOWN).collect();
            write!(
                f,
                "{}:\n{head}\n... ({} more characters)",
                self.label,
                chars - SHOWN
            )
        }
    }
}

/// Whether this process is a child that runs cases for a parent (proptest's fork, or
/// [`the_listed_inputs`]): then a hang ends the process, which takes the runaway thread
/// with it, and the parent reports the input.
fn in_child_process() -> bool {
    std::env::var_os(FORK_FILE).is_some() || std::env::var_os(LISTED_INPUT).is_some()
}

/// Set by proptest in a forked child: the file it reports its cases to.
const FORK_FILE: &str = "_PROPTEST_FORKFILE";

/// The file that says a case of the run of `test` by process `parent` hung. Shrinking
/// a hang costs [`LIMIT`] a step, so once one hangs the run stops shrinking: every
/// later case passes, and the one reported is the last that failed. [`fuzz`] removes
/// it before and after its run.
fn hang_marker(parent: u32, test: &str) -> PathBuf {
    let test = test.replace("::", "-");
    std::env::temp_dir().join(format!("crane-robustness-{parent}-{test}.hung"))
}

/// In a forked child of the [`fuzz`] run of `test`, the hang marker of that run.
fn own_hang_marker(test: Option<&str>) -> Option<PathBuf> {
    std::env::var_os(FORK_FILE)?;
    Some(hang_marker(std::os::unix::process::parent_id(), test?))
}

/// Runs `generate_model` on the case in a thread with a [`STACK`] stack and checks
/// every property.
fn check(case: &Case) -> Result<(), String> {
    check_in(None, case)
}

/// [`check`] as a case of the fuzzing test `test`.
fn check_in(test: Option<&str>, case: &Case) -> Result<(), String> {
    if own_hang_marker(test).is_some_and(|m| m.exists()) {
        return Ok(());
    }
    let text = case.text.clone();
    let (send, receive) = mpsc::channel();
    let start = Instant::now();
    std::thread::Builder::new()
        .name("generate_model".into())
        .stack_size(STACK)
        .spawn(move || {
            let result = std::panic::catch_unwind(|| {
                generate_model("models/fuzzed.toml", &text).map(|g| g.source)
            });
            let _ = send.send((result, start.elapsed()));
        })
        .map_err(|e| format!("cannot start a thread: {e}"))?;
    let (result, elapsed) = match receive.recv_timeout(LIMIT) {
        Ok(done) => done,
        Err(_) => {
            let message = format!("{}: no result after {LIMIT:?} (a hang)", case.label);
            if in_child_process() {
                // the thread cannot be stopped; the process can
                eprintln!("{message}\n{case:?}");
                if let Some(marker) = own_hang_marker(test) {
                    let _ = std::fs::write(marker, &case.label);
                }
                std::process::exit(3);
            }
            return Err(message);
        }
    };
    let outcome = match result {
        Ok(outcome) => outcome,
        Err(payload) => {
            let message = payload
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| payload.downcast_ref::<&str>().map(|s| (*s).to_owned()))
                .unwrap_or_else(|| "a panic without a message".to_owned());
            return Err(format!("{}: panicked: {message}", case.label));
        }
    };
    if elapsed > LIMIT {
        return Err(format!(
            "{}: took {elapsed:?}, more than {LIMIT:?}",
            case.label
        ));
    }
    let Ok(source) = outcome else {
        // a diagnostic is a fine answer to a bad model
        return Ok(());
    };
    let file = clean_rust(&source).map_err(|e| format!("{}: {e}", case.label))?;
    if let Some(reference) = &case.reference {
        reference
            .matches(&file)
            .map_err(|e| format!("{}: accepted, but {e}", case.label))?;
    }
    Ok(())
}

/// Runs `cases` cases of `strategy` through [`check`] as the test `name`
/// (`module::function`), each in a forked child (see the module docs).
fn fuzz(name: &'static str, cases: u32, strategy: impl Strategy<Value = Case>) {
    let marker = hang_marker(std::process::id(), name);
    let _ = std::fs::remove_file(&marker);
    let mut runner = TestRunner::new(ProptestConfig {
        test_name: Some(name),
        source_file: Some(file!()),
        ..config(cases)
    });
    let result = runner.run(&strategy, |case| {
        check_in(Some(name), &case).map_err(TestCaseError::fail)
    });
    let _ = std::fs::remove_file(&marker);
    if let Err(e) = result {
        panic!("{e}\n{runner}");
    }
}

/// A `#[test]` that runs [`fuzz`] under its own name.
macro_rules! fuzz_test {
    ($(#[$attr:meta])* $name:ident, $cases:expr, $strategy:expr $(,)?) => {
        $(#[$attr])*
        #[test]
        fn $name() {
            fuzz(concat!(module_path!(), "::", stringify!($name)), $cases, $strategy);
        }
    };
}

mod generated;
mod models;
mod output;

use generated::*;
use models::*;
use output::*;

// ---------------------------------------------------------------- the fuzzing tests
//
// A failure reads "Test failed: <label>: <what>" with the minimal input below it; an
// abort reads "failed in other process", with the child's "has overflowed its stack"
// above it.

fuzz_test!(
    arbitrary_text,
    400,
    "\\PC{0,400}".prop_map(|text| Case {
        label: "arbitrary text".into(),
        text,
        reference: None,
    }),
);

fuzz_test!(
    mutated_model_files,
    400,
    (model_file(), proptest::collection::vec(mutation(), 1..6)).prop_map(
        |((name, text), mutations)| Case {
            label: format!("{name} after {mutations:?}"),
            text: apply(&text, &mutations),
            reference: None,
        }
    ),
);

fuzz_test!(
    constants_without_a_finite_f64,
    150,
    model_with(huge_constant(), "huge or tiny constants"),
);

fuzz_test!(
    exponents_past_i32,
    150,
    model_with(
        prop_oneof![3 => power_tower(), 1 => root_tower()],
        "power towers"
    ),
);

fuzz_test!(
    text_with_control_and_bidi_characters,
    150,
    hostile_text_model(),
);

fuzz_test!(odd_energies, 150, model_with(odd_energy(), "odd energies"),);

fuzz_test!(
    long_sums_products_and_chains,
    40,
    model_with(
        prop_oneof![long_flat(), index_chain(), unary_chain()],
        "long chains"
    ),
);

fuzz_test!(mutated_generated_models, 40, mutated_generated_model());

fuzz_test!(
    // the pipeline takes seconds to refuse a long chain of rotations
    let_chains_rotations_and_powers_of_sums,
    24,
    let_chain_model(),
);

// ---------------------------------------------------------------- the listed inputs

/// Environment variable that makes [`the_listed_inputs`] run one input, in a child.
const LISTED_INPUT: &str = "CRANE_ROBUSTNESS_LISTED_INPUT";

/// The failures these tests were written to find, each as a model file: an input per
/// kind, so each kind has a test that names it.
fn listed_inputs() -> Vec<(&'static str, Case)> {
    let potential = |label: &'static str, text: &str| {
        let mut s = Skeleton::new();
        s.insert(&Piece::raw(text), Place::PotentialTerm);
        (label, case(label, &s))
    };
    let known = |label: &'static str, e: E, place: Place| {
        let mut s = Skeleton::new();
        s.insert(&Piece::known(e), place);
        (label, case(label, &s))
    };
    let flat = |label: &'static str, text: String, value: E| {
        let mut s = Skeleton::new();
        s.insert(
            &Piece {
                text,
                value: Some(value),
                velocities: false,
            },
            Place::PotentialTerm,
        );
        (label, case(label, &s))
    };
    let mut tower = E::X;
    for _ in 0..5 {
        tower = E::Pow(Box::new(tower), 64);
    }
    let tower6 = E::Pow(Box::new(tower.clone()), 64);
    let n = 5000;
    let mut squares = Skeleton::new();
    for i in 1..=24 {
        let previous = if i == 1 {
            "x".to_owned()
        } else {
            format!("a{}", i - 1)
        };
        squares
            .lets
            .push((format!("a{i}"), format!("({previous}+1)^2")));
    }
    let mut rotations = Skeleton::new();
    rotations.lets.push((
        "rot".into(),
        format!("{}*[1, 0, 0]", ["Rx(x)*Ry(y)*Rz(x)"; 12].join("*")),
    ));
    rotations.insert(&Piece::kinetic("m/2*norm2(dt(rot))"), Place::KineticTerm);
    let mut power_in_t = Skeleton::new();
    power_in_t.insert(
        &Piece::raw("(x + y + m + k + sin(x) + cos(y) + sin(y))^64"),
        Place::KineticCoefficient,
    );
    let text = |label: &'static str, slot: Slot, value: &str| {
        let mut s = Skeleton::new();
        s.texts.insert(format!("{slot:?}"), value.to_owned());
        (label, case(label, &s))
    };
    let whole_kinetic = |label: &'static str, t: &str| {
        let mut s = Skeleton::new();
        s.insert(&Piece::kinetic(t), Place::WholeKinetic);
        (label, case(label, &s))
    };
    vec![
        potential("V + 1e300*1e300", "1e300*1e300"),
        potential("V + 1e-300*1e-300*x", "1e-300*1e-300*x"),
        potential("V + (1e200)^5", "(1e200)^5"),
        known(
            "V + 1e300*1e300*x^2 (G = 2e600 x)",
            E::Product(vec![
                E::Const("1e300*1e300".into(), f64::INFINITY),
                E::Pow(Box::new(E::X), 2),
            ]),
            Place::PotentialTerm,
        ),
        potential(
            "V + 17976931348623157e292*x^2 (G overflows only)",
            "17976931348623157e292*x^2",
        ),
        known(
            "V + ((((x^64)^64)^64)^64)^64",
            tower.clone(),
            Place::PotentialTerm,
        ),
        known(
            "V + (((((x^64)^64)^64)^64)^64)^64",
            tower6,
            Place::PotentialTerm,
        ),
        known(
            "V + x^(2^30)*x^(2^30)",
            E::Product(vec![tower.clone(), tower.clone()]),
            Place::PotentialTerm,
        ),
        known(
            "T + ((((x^64)^64)^64)^64)^64*dot(x)^2",
            tower,
            Place::KineticCoefficient,
        ),
        flat(
            "V + x + x + ... (5000 terms)",
            vec!["x"; n].join(" + "),
            E::Product(vec![E::num(n as i64), E::X]),
        ),
        flat(
            "V + x*x*...*x (5000 factors)",
            vec!["x"; n].join("*"),
            E::Pow(Box::new(E::X), n as i64),
        ),
        flat(
            "V + 1 - x - x - ... (5000 terms)",
            format!("1 - {}", vec!["x"; n].join(" - ")),
            E::Sum(vec![
                (false, E::num(1)),
                (true, E::Product(vec![E::num(n as i64), E::X])),
            ]),
        ),
        flat(
            "V + v[0] + v[0] + ... (5000 terms)",
            vec!["v[0]"; n].join(" + "),
            E::Product(vec![E::num(n as i64), E::X]),
        ),
        potential(
            "V + v[0][0]...[0] (5000 indices)",
            &format!("v{}", "[0]".repeat(n)),
        ),
        potential(
            "V + [[1,2,3],[1,2,3],[1,2,3]][0][1][0]... (5000 indices)",
            &format!(
                "[[1, 2, 3], [1, 2, 3], [1, 2, 3]]{}",
                "[0][1]".repeat(n / 2)
            ),
        ),
        potential(
            "V + ---...-x (5000 minuses)",
            &format!("{}x", "-".repeat(n)),
        ),
        (
            "24 unused squaring lets",
            case("24 unused squaring lets", &squares),
        ),
        (
            "T with (Rx(x)*Ry(y)*Rz(x)) 12 times",
            case("T with (Rx(x)*Ry(y)*Rz(x)) 12 times", &rotations),
        ),
        (
            "T + (x + y + m + k + sin(x) + cos(y) + sin(y))^64*dot(x)^2",
            case(
                "T + (x + y + m + k + sin(x) + cos(y) + sin(y))^64*dot(x)^2",
                &power_in_t,
            ),
        ),
        text("title with \\r", Slot::Title, "\"a\\rb\""),
        text("source with U+202E", Slot::Source, "\"a\u{202E}b\""),
        text(
            "doc with U+2066 (escaped)",
            Slot::CoordinateDoc,
            "\"a\\u2066b\"",
        ),
        text("unit with \\r", Slot::CoordinateUnit, "\"m\\r\""),
        text(
            "parameter doc with U+202E (escaped)",
            Slot::ParameterDoc,
            "\"a\\u202Eb\"",
        ),
        whole_kinetic("T = m*dot(x)^4/dot(y)^2", "m*dot(x)^4/dot(y)^2"),
        whole_kinetic("T = 0", "0"),
        potential("V + sqrt(-1)*x", "sqrt(-1)*x"),
        // found by the reference check: emitted as `1 / sin_x * sin_x`
        known(
            "V + 1/sin(x)^2",
            E::Alias(
                "1/sin(x)^2".into(),
                Box::new(E::Pow(Box::new(E::Sin(Box::new(E::X))), -2)),
            ),
            Place::PotentialTerm,
        ),
    ]
}

/// Each listed input in a child process of its own, so that one that aborts or hangs
/// fails this test with its name and the others still run.
#[test]
fn the_listed_inputs() {
    let inputs = listed_inputs();
    if let Some(index) = std::env::var_os(LISTED_INPUT) {
        let index: usize = index
            .to_str()
            .and_then(|s| s.parse().ok())
            .expect("an index");
        let (_, case) = &inputs[index];
        if let Err(e) = check(case) {
            panic!("{e}");
        }
        return;
    }
    let exe = std::env::current_exe().expect("the test binary");
    let mut failures = Vec::new();
    for (index, (label, _)) in inputs.iter().enumerate() {
        let mut child = std::process::Command::new(&exe)
            .args([
                "the_listed_inputs",
                "--exact",
                "--nocapture",
                "--test-threads=1",
            ])
            .env(LISTED_INPUT, index.to_string())
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .expect("the test binary runs");
        // read as it comes, so a child that writes much does not block on a full pipe
        let mut pipe = child.stderr.take().expect("a pipe");
        let reader = std::thread::spawn(move || {
            let mut text = String::new();
            let _ = std::io::Read::read_to_string(&mut pipe, &mut text);
            text
        });
        let start = Instant::now();
        let status = loop {
            if let Some(status) = child.try_wait().expect("waiting for the child") {
                break Some(status);
            }
            if start.elapsed() > 2 * LIMIT {
                let _ = child.kill();
                let _ = child.wait();
                break None;
            }
            std::thread::sleep(Duration::from_millis(20));
        };
        let stderr = reader.join().unwrap_or_default();
        let what = match status {
            Some(s) if s.success() => continue,
            Some(s) => {
                let detail = stderr
                    .lines()
                    .take_while(|l| !l.starts_with("stack backtrace:"))
                    .filter(|l| !l.trim().is_empty() && !l.starts_with("note:"))
                    .take(4)
                    .collect::<Vec<_>>()
                    .join(" | ");
                format!("{s}: {detail}")
            }
            None => format!("killed after {:?}", 2 * LIMIT),
        };
        failures.push(format!("{label}: {what}"));
    }
    assert!(
        failures.is_empty(),
        "{} of {} listed inputs fail:\n{}",
        failures.len(),
        inputs.len(),
        failures.join("\n")
    );
}

#[test]
fn the_argument_check_sees_a_function_reading_what_it_does_not_take() {
    // what a V with `dt(x)^2` in it generated before velocities were decided on the
    // expanded value: a potential energy that reads the velocities
    let bad = syn::parse_file(
        "impl M { fn potential_energy(params: &P, q: &Q) -> R { let x_dot = qd[0]; x_dot * q[0] } }",
    )
    .unwrap();
    assert!(
        reads_only_its_arguments(&bad)
            .unwrap_err()
            .contains("reads `qd`")
    );
    let good = syn::parse_file(
        "impl M { fn kinetic_energy(params: &P, q: &Q, qd: &Q) -> R { let (a, mut tau) = (qd[0], q[0]); a * tau } }",
    )
    .unwrap();
    assert!(reads_only_its_arguments(&good).is_ok());
}
