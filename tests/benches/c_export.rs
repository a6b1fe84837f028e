//! The C export against the generated Rust, per call, as ratios measured in one run:
//! `cargo bench -p crane-tests --bench c_export` (`-- --write` puts the table into the
//! "C export" section of `docs/performance.md`).
//!
//! Every model's C is compiled with `gcc -O3` (the Rust is built at `opt-level = 3`, both
//! for the baseline x86-64, neither with `-march=native`) and called through function
//! pointers; the Rust is called through `black_box`ed arguments so neither side is folded
//! into the loop. Before timing, each C function is checked against its Rust twin at every
//! sampled state (bit for bit: `tests/c_export.rs` holds the full check). Medians per call
//! over alternating rounds, for `mass_coriolis_gravity`, `forward_dynamics` and
//! `forward_dynamics_derivatives`.

use crane_models::runtime::{LagrangianModel, ModelVisitor};
use crane_tests::bench::{alternate, compile_and_load, replace_section};
use crane_tests::c_side::{Library, export_all};
use crane_tests::sampling::{Uniform, coordinate_at, rate_at};
use crane_tests::workspace_root;
use nalgebra::SVector;
use std::ffi::{CString, c_char, c_void};
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::process::Command;

const STATES: usize = 64;
const ROUNDS: usize = 201;

type MassCoriolisGravity =
    unsafe extern "C" fn(*const f64, *const f64, *const f64, *mut f64, *mut f64, *mut f64);
type ForwardDynamics =
    unsafe extern "C" fn(*const f64, *const f64, *const f64, *const f64, *mut f64) -> i32;
type ForwardDynamicsDerivatives = unsafe extern "C" fn(
    *const f64,
    *const f64,
    *const f64,
    *const f64,
    *mut f64,
    *mut f64,
    *mut f64,
    *mut f64,
) -> i32;

/// One row of the table: a model, a function, Rust and C nanoseconds per call.
struct Row {
    model: String,
    function: &'static str,
    rust: f64,
    c: f64,
}

struct Bench<'a> {
    library: &'a Library,
}

impl ModelVisitor for Bench<'_> {
    type Output = Vec<Row>;

    fn visit<M: LagrangianModel<N> + 'static, const N: usize>(self) -> Vec<Row> {
        let values: Vec<f64> = M::PARAMETERS.iter().map(|p| p.default).collect();
        let p = M::params_from_slice(&values).expect("parameter count");
        let c_params = self.library.params(&values);
        let mut rng = Uniform(0x2545_f491_4f6c_dd1d);
        let states: Vec<[SVector<f64, N>; 3]> = (0..STATES)
            .map(|_| {
                let q = SVector::from_iterator(
                    M::COORDINATES.iter().map(|c| coordinate_at(c, rng.draw())),
                );
                let qd = SVector::from_iterator((0..N).map(|_| rate_at(rng.draw())));
                let tau = SVector::from_iterator((0..N).map(|_| 10.0 * rate_at(rng.draw())));
                [q, qd, tau]
            })
            .collect();
        // SAFETY: the signatures are the header's.
        let (mcg, fd, fdd) = unsafe {
            (
                self.library
                    .function::<MassCoriolisGravity>("mass_coriolis_gravity"),
                self.library.function::<ForwardDynamics>("forward_dynamics"),
                self.library
                    .function::<ForwardDynamicsDerivatives>("forward_dynamics_derivatives"),
            )
        };
        let (mut out_a, mut out_b, mut out_c, mut out_d) = (
            vec![0.0; N * N],
            vec![0.0; N * N],
            vec![0.0; N * N],
            vec![0.0; N * N],
        );
        // the same q̈ on both sides before anything is timed
        for [q, qd, tau] in &states {
            let rust = M::forward_dynamics_derivatives(&p, q, qd, tau);
            // SAFETY: buffers of the header's sizes.
            let code = unsafe {
                fdd(
                    c_params.as_ptr(),
                    q.as_ptr(),
                    qd.as_ptr(),
                    tau.as_ptr(),
                    out_a.as_mut_ptr(),
                    out_b.as_mut_ptr(),
                    out_c.as_mut_ptr(),
                    out_d.as_mut_ptr(),
                )
            };
            match rust {
                Ok(r) => {
                    assert_eq!(code, 0, "{}: C refuses a state Rust solves", M::ID);
                    assert_eq!(r.acceleration.as_slice(), &out_a[..N], "{}: q̈", M::ID);
                }
                Err(e) => assert_ne!(code, 0, "{}: C solves where Rust says {e}", M::ID),
            }
        }
        let mut rows = Vec::new();
        let mut time = |function: &'static str, rust: &mut dyn FnMut(), c: &mut dyn FnMut()| {
            let (rust, c) = alternate(ROUNDS, STATES, rust, c);
            rows.push(Row {
                model: M::ID.to_owned(),
                function,
                rust,
                c,
            });
        };
        time(
            "mass_coriolis_gravity",
            &mut || {
                for [q, qd, _] in &states {
                    black_box(M::mass_coriolis_gravity(&p, black_box(q), black_box(qd)));
                }
            },
            &mut || {
                for [q, qd, _] in &states {
                    // SAFETY: buffers of the header's sizes.
                    unsafe {
                        mcg(
                            c_params.as_ptr(),
                            black_box(q.as_ptr()),
                            black_box(qd.as_ptr()),
                            out_a.as_mut_ptr(),
                            out_b.as_mut_ptr(),
                            out_c.as_mut_ptr(),
                        )
                    };
                    black_box(&out_a);
                }
            },
        );
        time(
            "forward_dynamics",
            &mut || {
                for [q, qd, tau] in &states {
                    let _ = black_box(M::forward_dynamics(
                        &p,
                        black_box(q),
                        black_box(qd),
                        black_box(tau),
                    ));
                }
            },
            &mut || {
                for [q, qd, tau] in &states {
                    // SAFETY: buffers of the header's sizes.
                    black_box(unsafe {
                        fd(
                            c_params.as_ptr(),
                            black_box(q.as_ptr()),
                            black_box(qd.as_ptr()),
                            black_box(tau.as_ptr()),
                            out_a.as_mut_ptr(),
                        )
                    });
                }
            },
        );
        time(
            "forward_dynamics_derivatives",
            &mut || {
                for [q, qd, tau] in &states {
                    // with M⁻¹ formed, as the C's `by_forces` is
                    let r = M::forward_dynamics_derivatives(
                        &p,
                        black_box(q),
                        black_box(qd),
                        black_box(tau),
                    );
                    let _ = black_box(r.map(|r| (r.by_forces(), r)));
                }
            },
            &mut || {
                for [q, qd, tau] in &states {
                    // SAFETY: buffers of the header's sizes.
                    black_box(unsafe {
                        fdd(
                            c_params.as_ptr(),
                            black_box(q.as_ptr()),
                            black_box(qd.as_ptr()),
                            black_box(tau.as_ptr()),
                            out_a.as_mut_ptr(),
                            out_b.as_mut_ptr(),
                            out_c.as_mut_ptr(),
                            out_d.as_mut_ptr(),
                        )
                    });
                }
            },
        );
        rows
    }
}

/// `fmi2CallbackFunctions`, for an FMU instantiated without a logger.
#[repr(C)]
struct Callbacks {
    logger: *const c_void,
    allocate: unsafe extern "C" fn(usize, usize) -> *mut c_void,
    free: unsafe extern "C" fn(*mut c_void),
    step_finished: *const c_void,
    environment: *mut c_void,
}

unsafe extern "C" {
    fn calloc(count: usize, size: usize) -> *mut c_void;
    fn free(pointer: *mut c_void);
}

type Instantiate = unsafe extern "C" fn(
    *const c_char,
    i32,
    *const c_char,
    *const c_char,
    *const Callbacks,
    i32,
    i32,
) -> *mut c_void;
type States = unsafe extern "C" fn(*mut c_void, *const f64, usize) -> i32;
type Derivatives = unsafe extern "C" fn(*mut c_void, *mut f64, usize) -> i32;

/// A model's FMU (model exchange) built from the sources `crane fmu` packs, with gcc -O3.
struct Fmu {
    _library: libloading::Library,
    instance: *mut c_void,
    set_states: States,
    derivatives: Derivatives,
}

impl Fmu {
    fn new(model_file: &Path, dir: &Path) -> Self {
        let text = std::fs::read_to_string(model_file).expect("model file");
        let (id, files) =
            build_tools::generate::generate_fmu("models/m.toml", &text).expect("exports");
        for (name, contents) in &files {
            let file = dir.join(name);
            std::fs::create_dir_all(file.parent().expect("a folder")).expect("folder");
            std::fs::write(&file, contents).expect("write");
        }
        let guid = files[0]
            .1
            .split("guid=\"")
            .nth(1)
            .and_then(|rest| rest.split('"').next())
            .expect("a GUID")
            .to_owned();
        let so = dir.join("libfmu.so");
        let mut gcc = Command::new("gcc");
        gcc.args(["-std=c99", "-O3", "-fPIC", "-shared", "-o"])
            .arg(&so)
            .arg(dir.join(format!("sources/{id}.c")))
            .arg(dir.join("sources/fmu.c"))
            .arg("-lm");
        let library = compile_and_load(gcc, &so).expect("the FMU builds");
        let callbacks = Box::leak(Box::new(Callbacks {
            logger: std::ptr::null(),
            allocate: calloc,
            free,
            step_finished: std::ptr::null(),
            environment: std::ptr::null_mut(),
        }));
        let name = CString::new("bench").expect("no NUL");
        let guid = CString::new(guid).expect("no NUL");
        // SAFETY: the FMI 2.0 signatures, as the FMU's headers declare them.
        unsafe {
            let instantiate = *library
                .get::<Instantiate>(b"fmi2Instantiate")
                .expect("symbol");
            let set_states = *library
                .get::<States>(b"fmi2SetContinuousStates")
                .expect("symbol");
            let derivatives = *library
                .get::<Derivatives>(b"fmi2GetDerivatives")
                .expect("symbol");
            let instance = instantiate(
                name.as_ptr(),
                0,
                guid.as_ptr(),
                std::ptr::null(),
                callbacks,
                0,
                0,
            );
            assert!(!instance.is_null(), "{id}: fmi2Instantiate refuses");
            Fmu {
                _library: library,
                instance,
                set_states,
                derivatives,
            }
        }
    }
}

struct FmuBench<'a> {
    fmu: &'a Fmu,
}

impl ModelVisitor for FmuBench<'_> {
    type Output = Row;

    fn visit<M: LagrangianModel<N> + 'static, const N: usize>(self) -> Row {
        let p = M::default_params();
        let zeros = vec![0.0; M::INPUTS.len()];
        let mut rng = Uniform(0x2545_f491_4f6c_dd1d);
        let states: Vec<Vec<f64>> = (0..STATES)
            .map(|_| {
                let mut x: Vec<f64> = M::COORDINATES
                    .iter()
                    .map(|c| coordinate_at(c, rng.draw()))
                    .collect();
                x.extend((0..N).map(|_| rate_at(rng.draw())));
                x
            })
            .collect();
        let rust = |x: &[f64]| {
            let q = SVector::<f64, N>::from_column_slice(&x[..N]);
            let qd = SVector::<f64, N>::from_column_slice(&x[N..]);
            let tau = M::generalized_forces(&p, &q, &qd, &zeros).expect("inputs");
            M::forward_dynamics(&p, &q, &qd, &tau)
        };
        let mut xdot = vec![0.0; 2 * N];
        let fmu = self.fmu;
        let c = |x: &[f64], xdot: &mut [f64]| {
            // SAFETY: buffers of the FMU's 2N states.
            unsafe {
                (fmu.set_states)(fmu.instance, x.as_ptr(), 2 * N)
                    | (fmu.derivatives)(fmu.instance, xdot.as_mut_ptr(), 2 * N)
            }
        };
        for x in &states {
            let status = c(x, &mut xdot);
            match rust(x) {
                Ok(qdd) => {
                    assert_eq!(status, 0, "{}: the FMU refuses a state Rust solves", M::ID);
                    assert_eq!(&xdot[N..], qdd.as_slice(), "{}: q̈ of the FMU", M::ID);
                }
                Err(e) => assert_ne!(status, 0, "{}: the FMU solves where Rust says {e}", M::ID),
            }
        }
        let (rust, c) = alternate(
            ROUNDS,
            STATES,
            || {
                for x in &states {
                    let _ = black_box(rust(black_box(x)));
                }
            },
            || {
                for x in &states {
                    black_box(c(black_box(x), &mut xdot));
                }
            },
        );
        Row {
            model: M::ID.to_owned(),
            function: "FMU: fmi2SetContinuousStates + fmi2GetDerivatives",
            rust,
            c,
        }
    }
}

fn main() {
    let write = std::env::args().any(|a| a == "--write");
    let out = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/bench-c-export");
    let mut rows = Vec::new();
    for (id, dir) in export_all(&out) {
        let library = Library::compile(&id, &dir, "o3", &["-O3"]);
        match crane_models::generated::visit(&id, Bench { library: &library }) {
            Some(r) => rows.extend(r),
            None => panic!("{id}: exported, but no generated Rust model has this id"),
        }
        let fmu = Fmu::new(
            &workspace_root().join(format!("models/{id}.toml")),
            &dir.join("fmu"),
        );
        rows.extend(crane_models::generated::visit(&id, FmuBench { fmu: &fmu }));
    }
    let mut table = String::from(
        "## C export\n\n\
         `cargo bench -p crane-tests --bench c_export -- --write`: each model's C from \
         `build-tools export c` (gcc -O3) against the generated Rust (opt-level 3), per call, \
         median of alternating rounds over 64 states, after checking both give the same q̈ to the bit. \
         The ratio is C / Rust; the target for forward dynamics and its derivatives is ≤ 1.2 \
         (the Rust's derivatives timed with M⁻¹ formed by `by_forces()`, which the C returns). \
         The FMU row is the model-exchange right-hand side (τ under the inputs, then q̈) of the \
         FMU `crane fmu` writes, built from its sources with gcc -O3 and called through its \
         FMI 2.0 functions, against the Rust `generalized_forces` and `forward_dynamics`; \
         the target is ≤ 2.\n\n\
         | model | function | Rust (ns) | C (ns) | C / Rust |\n|---|---|---:|---:|---:|\n",
    );
    for r in &rows {
        table.push_str(&format!(
            "| {} | `{}` | {:.0} | {:.0} | {:.2} |\n",
            r.model,
            r.function,
            r.rust,
            r.c,
            r.c / r.rust
        ));
    }
    print!("{table}");
    if write {
        let path = workspace_root().join("docs/performance.md");
        let document = std::fs::read_to_string(&path).expect("docs/performance.md");
        std::fs::write(&path, replace_section(&document, "## C export", &table))
            .expect("write docs/performance.md");
        println!("wrote the C export section of {}", path.display());
    }
}
