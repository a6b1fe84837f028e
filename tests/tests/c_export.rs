//! The C export against the generated Rust. Every model in `models/` is exported as C,
//! compiled by gcc with `-std=c99 -Wall -Wextra -Wpedantic -Werror` at `-O0`, `-O3` and
//! `-O3 -ffast-math`, loaded as a shared library, and every function of the table (and
//! `forward_dynamics`) is called at random states beside its Rust twin:
//!
//! - built without fast-math, the C computes the same program in the same order, so every
//!   entry must be the Rust's to the last bit (±0 aside);
//! - built with fast-math, which reorders sums, within 1e-9 of the largest entry of the
//!   quantity (1e-6 for what is solved with M);
//! - at states where the Rust refuses to solve for q̈ (a NaN coordinate, overflowing
//!   velocities, infinite forces, a mass that is not positive), the C returns the code
//!   of the same error, read from the header's `#define`s. With fast-math, which lets the
//!   compiler assume every value finite, only the mass that is not positive is tried.

use build_tools::functions::{Argument, FUNCTIONS, Kind, Quantity, Shape};
use crane_models::runtime::{LagrangianModel, ModelError, ModelVisitor};
use crane_tests::c_side::{Library, Returns, export_all};
use crane_tests::sampling::Uniform;
use crane_tests::twins::{State, generated as rust};
use std::collections::BTreeMap;
use std::path::PathBuf;

/// Random states per model and build.
const STATES: usize = 40;
/// Relative tolerance of the fast-math build, of the largest entry of a quantity.
const FAST_MATH: f64 = 1e-9;
/// The same for what is solved with M, where reordering meets M's condition number.
const FAST_MATH_SOLVED: f64 = 1e-6;

/// The return codes the header defines, by name.
fn return_codes(header: &str) -> BTreeMap<String, i32> {
    header
        .lines()
        .filter_map(|l| l.strip_prefix("#define CRANE_"))
        .filter_map(|l| {
            let (name, value) = l.split_once(' ')?;
            Some((format!("CRANE_{name}"), value.trim().parse().ok()?))
        })
        .collect()
}

/// The C return code the header names for a Rust error.
fn code_name(error: &ModelError) -> &'static str {
    match error {
        ModelError::MassMatrixNotPositiveDefinite => "CRANE_MASS_MATRIX_NOT_POSITIVE_DEFINITE",
        ModelError::NotFinite { quantity } => match *quantity {
            "C q̇" => "CRANE_NOT_FINITE_CORIOLIS_FORCE",
            "G" => "CRANE_NOT_FINITE_GRAVITY",
            "τ" => "CRANE_NOT_FINITE_FORCES",
            "τ − C q̇ − G" => "CRANE_NOT_FINITE_RIGHT_HAND_SIDE",
            "q̈" => "CRANE_NOT_FINITE_ACCELERATION",
            "∂q̈/∂q" => "CRANE_NOT_FINITE_BY_COORDINATES",
            "∂q̈/∂q̇" => "CRANE_NOT_FINITE_BY_VELOCITIES",
            other => panic!("no C code for NotFinite {{ {other} }}"),
        },
        other => panic!("no C code for {other:?}"),
    }
}

/// Sizes of the outputs of a function, and what it returns.
fn c_outputs(
    function: &str,
    outputs: &[Quantity],
    kind: Kind,
    (n, m, k): (usize, usize, usize),
) -> (Vec<usize>, &'static str) {
    if kind == Kind::ForwardDynamicsDerivatives {
        return (vec![n, n * n, n * n, n * n], "int");
    }
    if function == "forward_dynamics" {
        return (vec![n], "int");
    }
    if let [q] = outputs
        && q.shape() == Shape::Scalar
    {
        return (Vec::new(), "double");
    }
    let sizes = outputs
        .iter()
        .map(|q| match q.shape() {
            Shape::Scalar => panic!("{function}: a scalar among several outputs"),
            Shape::Vector => n,
            Shape::InputColumns => n * m,
            Shape::Square | Shape::Symmetric => n * n,
            Shape::Points => 3 * k,
        })
        .collect();
    (sizes, "void")
}

/// The C function `name` at `state`, its outputs as [`rust`] gives them.
fn c(
    library: &Library,
    params: &mut [f64],
    name: &str,
    arguments: &[Argument],
    outputs: (Vec<usize>, &'static str),
    state: &State,
    codes: &BTreeMap<String, i32>,
) -> Result<Vec<Vec<f64>>, i32> {
    let mut inputs: Vec<Vec<f64>> = arguments
        .iter()
        .map(|a| match a {
            Argument::Coordinates => state.q.clone(),
            Argument::Velocities => state.qd.clone(),
            Argument::Accelerations => state.qdd.clone(),
            // a model without inputs still gets a valid pointer
            Argument::Inputs => state.u.iter().copied().chain([0.0]).collect(),
            Argument::Forces => state.tau.clone(),
        })
        .collect();
    let (sizes, returns) = outputs;
    let mut buffers: Vec<Vec<f64>> = sizes.iter().map(|&s| vec![f64::NAN; s.max(1)]).collect();
    let mut pointers = vec![params.as_mut_ptr()];
    pointers.extend(inputs.iter_mut().map(|v| v.as_mut_ptr()));
    pointers.extend(buffers.iter_mut().map(|v| v.as_mut_ptr()));
    match library.call(name, &pointers, returns) {
        Returns::Double(x) => Ok(vec![vec![x]]),
        Returns::Code(0) => Ok(buffers
            .into_iter()
            .zip(&sizes)
            .map(|(b, &s)| b[..s].to_vec())
            .collect()),
        Returns::Code(code) => {
            assert_eq!(codes.get("CRANE_OK"), Some(&0), "CRANE_OK is 0");
            Err(code)
        }
        Returns::Nothing => Ok(buffers
            .into_iter()
            .zip(&sizes)
            .map(|(b, &s)| b[..s].to_vec())
            .collect()),
    }
}

/// The functions called: the table's rows and `forward_dynamics`.
fn functions() -> Vec<(&'static str, &'static [Argument], &'static [Quantity], Kind)> {
    let mut all: Vec<_> = FUNCTIONS
        .iter()
        .map(|f| (f.name, f.arguments, f.outputs, f.kind))
        .collect();
    all.push((
        "forward_dynamics",
        &[
            Argument::Coordinates,
            Argument::Velocities,
            Argument::Forces,
        ],
        &[],
        Kind::Evaluation,
    ));
    all
}

/// How a build is compared with the Rust.
#[derive(Clone, Copy, PartialEq)]
enum Agreement {
    /// Bit for bit, ±0 aside.
    Exact,
    /// Within a tolerance of the largest entry.
    Reordered,
}

struct Visit<'a> {
    library: &'a Library,
    codes: &'a BTreeMap<String, i32>,
    agreement: Agreement,
    seed: u64,
}

impl ModelVisitor for Visit<'_> {
    /// The disagreements, and the errors both sides agreed on.
    type Output = (Vec<String>, Vec<&'static str>);

    fn visit<M: LagrangianModel<N> + 'static, const N: usize>(self) -> Self::Output {
        let mut failures = Vec::new();
        let mut agreed = Vec::new();
        let mut rng = Uniform(self.seed);
        let m = M::INPUTS.len();
        let codes = self.codes;
        for k in 0..STATES + BAD_STATES {
            let mut state = State::random::<M, N>(&mut rng);
            if k >= STATES {
                // -ffast-math assumes every value finite, so only a mass that is not
                // positive can be refused there
                if self.agreement == Agreement::Reordered && (k - STATES) % 4 != 3 {
                    continue;
                }
                spoil(&mut state, k - STATES, &mut rng);
            }
            let mut params = self.library.params(&state.values);
            for (name, arguments, outputs, kind) in functions() {
                let expected = rust::<M, N>(name, &state);
                let sizes = c_outputs(name, outputs, kind, (N, m, M::VISUAL.points.len()));
                let solved = kind == Kind::ForwardDynamicsDerivatives || name == "forward_dynamics";
                let got = c(
                    self.library,
                    &mut params,
                    name,
                    arguments,
                    sizes,
                    &state,
                    codes,
                );
                let at = format!("{} {name} at state {k}", self.library.id);
                match (expected, got) {
                    (Ok(expected), Ok(got)) if k < STATES || solved => {
                        compare(&at, &expected, &got, self.agreement, solved, &mut failures)
                    }
                    // a spoiled state says nothing of functions that do not solve
                    (Ok(_), Ok(_)) => {}
                    (Err(e), Err(code)) => {
                        let want = codes.get(code_name(&e)).copied();
                        if want == Some(code) {
                            agreed.push(code_name(&e));
                        } else {
                            failures.push(format!("{at}: Rust says {e:?}, C returns {code} (expected {want:?})"));
                        }
                    }
                    (Err(e), Ok(got)) => failures.push(format!("{at}: Rust says {e:?}, C returns CRANE_OK with {got:?} at q = {:?}, qd = {:?}, tau = {:?}", state.q, state.qd, state.tau)),
                    (Ok(_), Err(code)) => failures.push(format!("{at}: Rust solves, C returns {code}")),
                }
            }
        }
        (failures, agreed)
    }
}

/// States spoiled in one of the ways the Rust refuses, in turn.
const BAD_STATES: usize = 8;

fn spoil(state: &mut State, k: usize, rng: &mut Uniform) {
    let i = rng.below(state.q.len());
    match k % 4 {
        0 => state.q[i] = f64::NAN,
        1 => state.qd.iter_mut().for_each(|v| *v *= 1e200),
        2 => state.tau[i] = f64::INFINITY,
        _ => state.values.iter_mut().for_each(|v| *v = -*v),
    }
}

/// Appends to `failures` every entry of `got` that does not agree with `expected`.
fn compare(
    at: &str,
    expected: &[Vec<f64>],
    got: &[Vec<f64>],
    agreement: Agreement,
    solved: bool,
    failures: &mut Vec<String>,
) {
    if expected.len() != got.len() {
        failures.push(format!(
            "{at}: {} outputs, C gives {}",
            expected.len(),
            got.len()
        ));
        return;
    }
    for (o, (e, g)) in expected.iter().zip(got).enumerate() {
        if e.len() != g.len() {
            failures.push(format!(
                "{at}: output {o} has {} entries, C {}",
                e.len(),
                g.len()
            ));
            continue;
        }
        let scale = e.iter().fold(1.0f64, |s, x| s.max(x.abs()));
        let tolerance = match (agreement, solved) {
            (Agreement::Exact, _) => 0.0,
            (Agreement::Reordered, false) => FAST_MATH * scale,
            (Agreement::Reordered, true) => FAST_MATH_SOLVED * scale,
        };
        for (j, (x, y)) in e.iter().zip(g).enumerate() {
            let same = x == y || (x.is_nan() && y.is_nan()) || (x - y).abs() <= tolerance;
            if !same {
                failures.push(format!("{at}: output {o} entry {j}: Rust {x:e}, C {y:e}"));
            }
        }
    }
}

/// Runs every model's C built with `flags` against the Rust.
fn agree(name: &str, flags: &[&str], agreement: Agreement) {
    let mut failures = Vec::new();
    let mut agreed = std::collections::BTreeSet::new();
    let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("c_export_{name}"));
    for (seed, (id, dir)) in export_all(&out).into_iter().enumerate() {
        let library = Library::compile(&id, &dir, name, flags);
        let header = std::fs::read_to_string(dir.join(format!("{id}.h"))).expect("header");
        let codes = return_codes(&header);
        let visit = Visit {
            library: &library,
            codes: &codes,
            agreement,
            seed: 0x9e37_79b9_7f4a_7c15 ^ (seed as u64 + 1),
        };
        match crane_models::generated::visit(&id, visit) {
            Some((f, a)) => {
                failures.extend(f);
                agreed.extend(a);
            }
            None => failures.push(format!(
                "{id}: exported, but no generated Rust model has this id"
            )),
        }
    }
    // the spoiled states reach the errors of each stage of the solve
    let reached: &[&str] = match agreement {
        Agreement::Exact => &[
            "CRANE_MASS_MATRIX_NOT_POSITIVE_DEFINITE",
            "CRANE_NOT_FINITE_CORIOLIS_FORCE",
            "CRANE_NOT_FINITE_FORCES",
        ],
        Agreement::Reordered => &["CRANE_MASS_MATRIX_NOT_POSITIVE_DEFINITE"],
    };
    for code in reached {
        assert!(
            agreed.contains(code),
            "no spoiled state made both sides return {code}: {agreed:?}"
        );
    }
    let shown: Vec<&String> = failures.iter().take(30).collect();
    assert!(
        failures.is_empty(),
        "{} disagreements between C ({flags:?}) and Rust, first ones:\n{shown:#?}",
        failures.len()
    );
}

#[test]
fn c_at_o3_is_the_rust_to_the_last_bit() {
    agree("o3", &["-O3"], Agreement::Exact);
}

#[test]
fn c_at_o0_is_the_rust_to_the_last_bit() {
    agree("o0", &["-O0"], Agreement::Exact);
}

#[test]
fn c_with_fast_math_agrees_within_rounding() {
    agree("fast", &["-O3", "-ffast-math"], Agreement::Reordered);
}
