//! The generated models against Pinocchio, as ratios measured in one run:
//! `cargo bench -p crane-tests --bench pinocchio` (`-- --write` puts the table into the
//! "Pinocchio" section of `docs/performance.md`).
//!
//! `tests/pinocchio-side/cranes.cpp` builds Pinocchio models of three cranes; this benchmark
//! compiles it header-only with g++ against the headers of the `pin` wheel and Debian's Eigen
//! (and says why it skips it when either is missing), loads it, checks at every sampled
//! state that Pinocchio and the generated code agree to [`TOLERANCE`] (M, C, G, q̈ from aba,
//! ∂q̈/∂(q, q̇), ∂ID/∂(q, q̇)), and only then times, in alternating rounds, medians per call:
//! `mass_coriolis_gravity` against crba + computeCoriolisMatrix + computeGeneralizedGravity,
//! `forward_dynamics` against aba, `forward_dynamics_derivatives` against
//! computeABADerivatives and `inverse_dynamics_derivatives` against computeRNEADerivatives.
//!
//! Pinocchio's coordinates q_p = f(q) are not the model files' (its joints are relative and
//! axis-aligned, the knuckle crane's rope hangs from the jib through cardan angles); both
//! sides are compared through f, its Jacobian J and its second derivatives, and each side is
//! timed in its own coordinates, so the change of coordinates is in neither time.

use crane_models::LagrangianModel;
use crane_models::generated::double_pendulum_crane::DoublePendulumCrane;
use crane_models::generated::knuckle_boom_crane::KnuckleBoomCrane;
use crane_models::generated::overhead_crane_3d::OverheadCrane3d;
use crane_models::runtime::{MassCoriolisGravity, StateJacobians};
use crane_tests::bench::{alternate as alternate_rounds, replace_section};
use crane_tests::sampling::{coordinate_at, rate_at};
use crane_tests::workspace_root;
use nalgebra::{SMatrix, SVector};
use num_dual::{Dual2, Dual64, DualNum};
use std::ffi::{CStr, c_char, c_void};
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

const STATES: usize = 64;
const ROUNDS: usize = 201;
/// Largest relative difference allowed, entry by entry, against the largest entry of the
/// quantity at that state.
const TOLERANCE: f64 = 1e-12;

const SOURCE: &str = "tests/pinocchio-side/cranes.cpp";
const OPTIMISATION: [&str; 3] = ["-O3", "-march=native", "-DNDEBUG"];
/// What Pinocchio's CMake target `pinocchio::pinocchio_headers` asks of its users.
const PINOCCHIO_DEFINES: [&str; 4] = [
    "-DBOOST_MPL_LIMIT_LIST_SIZE=30",
    "-DBOOST_MPL_LIMIT_VECTOR_SIZE=30",
    "-DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS",
    "-DBOOST_FUSION_INVOKE_MAX_ARITY=12",
];

type Vector<const N: usize> = SVector<f64, N>;
type Matrix<const N: usize> = SMatrix<f64, N, N>;

/// A model of the workspace with its Pinocchio counterpart.
trait Counterpart<const N: usize>: LagrangianModel<N> {
    /// Its number in `crane_pin_new`.
    const WHICH: i32;
    /// Pinocchio's coordinates from the model file's, generic so that dual numbers give its
    /// derivatives.
    fn to_pinocchio<D: DualNum<Primitive = f64> + Copy>(q: &[D; N]) -> [D; N];
}

impl Counterpart<4> for OverheadCrane3d {
    const WHICH: i32 = 0;
    fn to_pinocchio<D: DualNum<Primitive = f64> + Copy>(q: &[D; 4]) -> [D; 4] {
        let [x, y, alpha, beta] = *q;
        [y, x, -alpha, beta]
    }
}

impl Counterpart<4> for DoublePendulumCrane {
    const WHICH: i32 = 1;
    fn to_pinocchio<D: DualNum<Primitive = f64> + Copy>(q: &[D; 4]) -> [D; 4] {
        let [z, l1, theta1, theta2] = *q;
        [z, theta1, -l1, theta2 - theta1]
    }
}

impl Counterpart<6> for KnuckleBoomCrane {
    const WHICH: i32 = 2;
    fn to_pinocchio<D: DualNum<Primitive = f64> + Copy>(q: &[D; 6]) -> [D; 6] {
        let [alpha, beta, gamma, d, theta1, theta2] = *q;
        // the rope's direction in the jib's frame, Ry(gamma) Rx(theta1) Ry(-theta2) [0, 0, -1],
        // written as Ry(-phi2) Rx(phi1) [0, 0, -1] = [sin phi2 cos phi1, sin phi1, -cos phi2 cos phi1]
        let (s1, c1) = theta1.sin_cos();
        let (s2, c2) = theta2.sin_cos();
        let (sg, cg) = gamma.sin_cos();
        let (ux, uy, uz) = (s2, s1 * c2, -(c1 * c2));
        let (vx, vz) = (cg * ux + sg * uz, cg * uz - sg * ux);
        let phi1 = uy.asin();
        let phi2 = vx.atan2(-vz);
        [alpha, -beta, beta - gamma, -phi2, phi1, -d]
    }
}

/// q_p = f(q) at one state with what the chain rule needs of f.
struct Change<const N: usize> {
    /// f(q).
    q: Vector<N>,
    /// J q̇.
    v: Vector<N>,
    /// J a + J̇ q̇ for the acceleration a it was made with.
    a: Vector<N>,
    /// J = ∂f/∂q.
    j: Matrix<N>,
    /// J̇ = Σ_k ∂J/∂q_k q̇_k, which is also ∂(J q̇)/∂q and half of ∂(J̇ q̇)/∂q̇.
    j_dot: Matrix<N>,
    /// J̇ q̇.
    bias: Vector<N>,
    /// ∂(J a + J̇ q̇)/∂q.
    a_by_q: Matrix<N>,
    /// ∂²f_i/∂q², one matrix per i.
    hessians: [Matrix<N>; N],
}

impl<const N: usize> Change<N> {
    fn new<P: Counterpart<N>>(q: &Vector<N>, qd: &Vector<N>, a: &Vector<N>) -> Self {
        let mut c = Change {
            q: Vector::zeros(),
            v: Vector::zeros(),
            a: Vector::zeros(),
            j: Matrix::zeros(),
            j_dot: Matrix::zeros(),
            bias: Vector::zeros(),
            a_by_q: Matrix::zeros(),
            hessians: [Matrix::zeros(); N],
        };
        let unit = |k: usize, j: usize| if k == j { 1.0 } else { 0.0 };
        // along the path q + t q̇ + t²/2 a, whose first and second derivatives in t are J q̇
        // and J a + J̇ q̇, with the inner dual number carrying ∂/∂q_j
        for j in 0..N {
            let x: [Dual2<Dual64>; N] = std::array::from_fn(|k| {
                Dual2::new(
                    Dual64::new(q[k], unit(k, j)),
                    Dual64::from(qd[k]),
                    Dual64::from(a[k]),
                )
            });
            for (i, r) in P::to_pinocchio(&x).iter().enumerate() {
                c.q[i] = r.re.re;
                c.j[(i, j)] = r.re.eps;
                c.v[i] = r.v1.re;
                c.j_dot[(i, j)] = r.v1.eps;
                c.a[i] = r.v2.re;
                c.a_by_q[(i, j)] = r.v2.eps;
            }
        }
        for j in 0..N {
            for k in 0..N {
                let x: [Dual2<Dual64>; N] = std::array::from_fn(|l| {
                    Dual2::new(
                        Dual64::new(q[l], unit(l, j)),
                        Dual64::from(unit(l, k)),
                        Dual64::from(0.0),
                    )
                });
                for (i, r) in P::to_pinocchio(&x).iter().enumerate() {
                    c.hessians[i][(j, k)] = r.v1.eps;
                }
            }
        }
        c.bias = c.j_dot * qd;
        c
    }

    /// ∂(Jᵀ x)/∂q at fixed x.
    fn transpose_times_by_q(&self, x: &Vector<N>) -> Matrix<N> {
        self.hessians
            .iter()
            .zip(x.iter())
            .fold(Matrix::zeros(), |sum, (h, xi)| sum + h * *xi)
    }

    /// (∂ID/∂q, ∂ID/∂q̇) of ID(q, q̇, a) = Jᵀ ID_p(f(q), J q̇, J a + J̇ q̇) at the acceleration
    /// this change was made with, from ID_p, its derivatives and M_p there.
    fn inverse_dynamics_derivatives(
        &self,
        id: &Vector<N>,
        by_q: &Matrix<N>,
        by_v: &Matrix<N>,
        mass: &Matrix<N>,
    ) -> (Matrix<N>, Matrix<N>) {
        let jt = self.j.transpose();
        let dq = self.transpose_times_by_q(id)
            + jt * (by_q * self.j + by_v * self.j_dot + mass * self.a_by_q);
        let dqd = jt * (by_v * self.j + mass * self.j_dot * 2.0);
        (dq, dqd)
    }
}

/// `tests/pinocchio-side`, built and loaded.
struct Side {
    _library: libloading::Library,
    new: unsafe extern "C" fn(i32, *const f64) -> *mut c_void,
    free: unsafe extern "C" fn(*mut c_void),
    parameters: unsafe extern "C" fn(i32) -> *const c_char,
    nv: unsafe extern "C" fn(*const c_void) -> i32,
    mcg: unsafe extern "C" fn(*mut c_void, *const f64, *const f64, *mut f64, *mut f64, *mut f64),
    rnea: unsafe extern "C" fn(*mut c_void, *const f64, *const f64, *const f64, *mut f64),
    aba: unsafe extern "C" fn(*mut c_void, *const f64, *const f64, *const f64, *mut f64),
    #[allow(clippy::type_complexity)]
    aba_derivatives: unsafe extern "C" fn(
        *mut c_void,
        *const f64,
        *const f64,
        *const f64,
        *mut f64,
        *mut f64,
        *mut f64,
    ),
    #[allow(clippy::type_complexity)]
    rnea_derivatives:
        unsafe extern "C" fn(*mut c_void, *const f64, *const f64, *const f64, *mut f64, *mut f64),
}

impl Side {
    fn load(so: &Path) -> Result<Side, String> {
        // SAFETY: the library is cranes.cpp, built just before, and every symbol is used with
        // the signature it is defined with there.
        unsafe {
            let library = libloading::Library::new(so).map_err(|e| e.to_string())?;
            macro_rules! symbol {
                ($name:literal) => {
                    *library.get($name).map_err(|e| e.to_string())?
                };
            }
            Ok(Side {
                new: symbol!(b"crane_pin_new"),
                free: symbol!(b"crane_pin_free"),
                parameters: symbol!(b"crane_pin_parameters"),
                nv: symbol!(b"crane_pin_nv"),
                mcg: symbol!(b"crane_pin_mass_coriolis_gravity"),
                rnea: symbol!(b"crane_pin_rnea"),
                aba: symbol!(b"crane_pin_aba"),
                aba_derivatives: symbol!(b"crane_pin_aba_derivatives"),
                rnea_derivatives: symbol!(b"crane_pin_rnea_derivatives"),
                _library: library,
            })
        }
    }
}

/// One Pinocchio model with its data, N degrees of freedom.
struct Crane<'a, const N: usize> {
    side: &'a Side,
    handle: *mut c_void,
}

impl<const N: usize> Drop for Crane<'_, N> {
    fn drop(&mut self) {
        // SAFETY: the handle came from crane_pin_new and is freed once.
        unsafe { (self.side.free)(self.handle) }
    }
}

impl<'a, const N: usize> Crane<'a, N> {
    /// Pinocchio's model of `P` with the parameters `values`, after checking that the model
    /// file's parameters are still the ones cranes.cpp reads, in its order.
    fn new<P: Counterpart<N>>(side: &'a Side, values: &[f64]) -> Result<Self, String> {
        let names: Vec<&str> = P::PARAMETERS.iter().map(|p| p.name).collect();
        // SAFETY: crane_pin_parameters returns a static string or null.
        let expected = unsafe {
            let p = (side.parameters)(P::WHICH);
            if p.is_null() {
                return Err(format!("cranes.cpp has no model {}", P::WHICH));
            }
            CStr::from_ptr(p).to_string_lossy().into_owned()
        };
        if expected != names.join(",") {
            return Err(format!(
                "{} has parameters {}, cranes.cpp reads {expected}",
                P::ID,
                names.join(",")
            ));
        }
        // SAFETY: `values` holds one value per parameter, as just checked.
        let handle = unsafe { (side.new)(P::WHICH, values.as_ptr()) };
        if handle.is_null() {
            return Err("crane_pin_new failed".to_owned());
        }
        let crane = Crane { side, handle };
        // SAFETY: a live handle.
        let nv = unsafe { (side.nv)(handle) };
        if nv as usize != N {
            return Err(format!(
                "Pinocchio's {} has {nv} velocities, not {N}",
                P::ID
            ));
        }
        Ok(crane)
    }

    fn mass_coriolis_gravity(
        &self,
        q: &Vector<N>,
        v: &Vector<N>,
    ) -> (Matrix<N>, Matrix<N>, Vector<N>) {
        let (mut m, mut c, mut g) = (
            Matrix::<N>::zeros(),
            Matrix::<N>::zeros(),
            Vector::<N>::zeros(),
        );
        // SAFETY: every buffer holds N or N × N values, column-major as Eigen's.
        unsafe {
            (self.side.mcg)(
                self.handle,
                q.as_ptr(),
                v.as_ptr(),
                m.as_mut_ptr(),
                c.as_mut_ptr(),
                g.as_mut_ptr(),
            )
        };
        (m, c, g)
    }

    fn rnea(&self, q: &Vector<N>, v: &Vector<N>, a: &Vector<N>) -> Vector<N> {
        let mut tau = Vector::<N>::zeros();
        // SAFETY: as above.
        unsafe {
            (self.side.rnea)(
                self.handle,
                q.as_ptr(),
                v.as_ptr(),
                a.as_ptr(),
                tau.as_mut_ptr(),
            )
        };
        tau
    }

    fn aba(&self, q: &Vector<N>, v: &Vector<N>, tau: &Vector<N>) -> Vector<N> {
        let mut ddq = Vector::<N>::zeros();
        // SAFETY: as above.
        unsafe {
            (self.side.aba)(
                self.handle,
                q.as_ptr(),
                v.as_ptr(),
                tau.as_ptr(),
                ddq.as_mut_ptr(),
            )
        };
        ddq
    }

    fn aba_derivatives(
        &self,
        q: &Vector<N>,
        v: &Vector<N>,
        tau: &Vector<N>,
    ) -> (Vector<N>, Matrix<N>, Matrix<N>) {
        let (mut ddq, mut by_q, mut by_v) = (
            Vector::<N>::zeros(),
            Matrix::<N>::zeros(),
            Matrix::<N>::zeros(),
        );
        // SAFETY: as above.
        unsafe {
            (self.side.aba_derivatives)(
                self.handle,
                q.as_ptr(),
                v.as_ptr(),
                tau.as_ptr(),
                ddq.as_mut_ptr(),
                by_q.as_mut_ptr(),
                by_v.as_mut_ptr(),
            )
        };
        (ddq, by_q, by_v)
    }

    fn rnea_derivatives(
        &self,
        q: &Vector<N>,
        v: &Vector<N>,
        a: &Vector<N>,
    ) -> (Matrix<N>, Matrix<N>) {
        let (mut by_q, mut by_v) = (Matrix::<N>::zeros(), Matrix::<N>::zeros());
        // SAFETY: as above.
        unsafe {
            (self.side.rnea_derivatives)(
                self.handle,
                q.as_ptr(),
                v.as_ptr(),
                a.as_ptr(),
                by_q.as_mut_ptr(),
                by_v.as_mut_ptr(),
            )
        };
        (by_q, by_v)
    }
}

/// Deterministic varying states inside the domain, drawn as `tests/benches/dynamics.rs`
/// draws them (the same q, q̇ and τ), with accelerations for the inverse dynamics from a
/// second stream so that the first three stay those of dynamics.rs.
struct States<const N: usize> {
    q: Vec<Vector<N>>,
    qd: Vec<Vector<N>>,
    tau: Vec<Vector<N>>,
    qdd: Vec<Vector<N>>,
}

fn xorshift(seed: u64) -> impl FnMut() -> f64 {
    let mut x = seed;
    move || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn states<M: LagrangianModel<N>, const N: usize>() -> States<N> {
    let mut next = xorshift(0x9e3779b97f4a7c15);
    let mut accelerations = xorshift(0x2545f4914f6cdd1d);
    let mut s = States {
        q: Vec::new(),
        qd: Vec::new(),
        tau: Vec::new(),
        qdd: Vec::new(),
    };
    for _ in 0..STATES {
        s.q.push(Vector::from_fn(|i, _| {
            coordinate_at(&M::COORDINATES[i], next())
        }));
        s.qd.push(Vector::from_fn(|_, _| rate_at(next())));
        s.tau.push(Vector::from_fn(|_, _| 10.0 * rate_at(next())));
        s.qdd.push(Vector::from_fn(|_, _| rate_at(accelerations())));
    }
    s
}

/// x with a x = b, for the Jacobian of the change of coordinates (invertible inside the
/// domain); through a dynamic matrix because nalgebra's LU of a generic fixed size needs
/// bounds a const generic cannot give.
fn solve<const N: usize>(a: &Matrix<N>, b: &Vector<N>) -> Vector<N> {
    let x = nalgebra::DMatrix::from_column_slice(N, N, a.as_slice())
        .lu()
        .solve(&nalgebra::DVector::from_column_slice(b.as_slice()))
        .expect("the change of coordinates is invertible inside the domain");
    Vector::from_column_slice(x.as_slice())
}

/// The largest difference of one quantity over the states, relative to the largest entry
/// of the quantity at its state.
#[derive(Clone, Debug)]
struct Worst {
    quantity: &'static str,
    relative: f64,
    state: usize,
    entry: (usize, usize),
    ours: f64,
    theirs: f64,
}

impl Worst {
    fn new(quantity: &'static str) -> Self {
        Worst {
            quantity,
            relative: 0.0,
            state: 0,
            entry: (0, 0),
            ours: 0.0,
            theirs: 0.0,
        }
    }

    fn update<const R: usize, const C: usize>(
        &mut self,
        state: usize,
        ours: &SMatrix<f64, R, C>,
        theirs: &SMatrix<f64, R, C>,
    ) {
        let scale = ours.amax().max(theirs.amax()).max(f64::MIN_POSITIVE);
        for i in 0..R {
            for j in 0..C {
                let (a, b) = (ours[(i, j)], theirs[(i, j)]);
                let relative = match (a - b).abs() / scale {
                    _ if a == b => 0.0,
                    // NaN on either side is the worst of all
                    r if r.is_nan() => f64::INFINITY,
                    r => r,
                };
                if relative > self.relative {
                    *self = Worst {
                        quantity: self.quantity,
                        relative,
                        state,
                        entry: (i, j),
                        ours: a,
                        theirs: b,
                    };
                }
            }
        }
    }
}

/// The largest relative difference of every compared quantity, over all states.
fn verify<P: Counterpart<N>, const N: usize>(
    crane: &Crane<N>,
    params: &P::Params<f64>,
    s: &States<N>,
) -> Vec<Worst> {
    let names = [
        "M",
        "C",
        "G",
        "q̈ (aba)",
        "q̈ (computeABADerivatives)",
        "∂q̈/∂q",
        "∂q̈/∂q̇",
        "∂ID/∂q",
        "∂ID/∂q̇",
    ];
    let mut worst: Vec<Worst> = names.iter().map(|n| Worst::new(n)).collect();
    for k in 0..STATES {
        let (q, qd, tau, qdd) = (&s.q[k], &s.qd[k], &s.tau[k], &s.qdd[k]);
        let change = Change::new::<P>(q, qd, qdd);
        let (j, jt) = (change.j, change.j.transpose());
        let (mp, cp, gp) = crane.mass_coriolis_gravity(&change.q, &change.v);
        let mass = jt * mp * j;
        let MassCoriolisGravity {
            mass_matrix: m,
            coriolis_matrix: c,
            gravity_vector: g,
        } = P::mass_coriolis_gravity(params, q, qd);
        worst[0].update(k, &m, &mass);
        // Christoffel symbols of the first kind pick up M_p times the second derivatives
        // of f under a change of coordinates
        worst[1].update(k, &c, &(jt * cp * j + jt * mp * change.j_dot));
        worst[2].update(k, &g, &(jt * gp));

        // power is invariant, so τ = Jᵀ τ_p, and q̈_p = J q̈ + J̇ q̇
        let tau_p = solve(&jt, tau);
        let from_pinocchio = |ddq_p: &Vector<N>| solve(&j, &(ddq_p - change.bias));
        let ours = P::forward_dynamics(params, q, qd, tau).expect("inside the domain");
        let ddq = from_pinocchio(&crane.aba(&change.q, &change.v, &tau_p));
        worst[3].update(k, &ours, &ddq);

        // Pinocchio's ∂q̈_p/∂(q_p, v_p) = −M_p⁻¹ ∂ID_p/∂(q_p, v_p) at a_p = q̈_p; back to
        // ∂ID_p, through the change to ∂ID, and to ∂q̈ = −M⁻¹ ∂ID in the model's coordinates
        let (ddq_p, by_q_p, by_v_p) = crane.aba_derivatives(&change.q, &change.v, &tau_p);
        let ddq = from_pinocchio(&ddq_p);
        let at_ddq = Change::new::<P>(q, qd, &ddq);
        let (id_q, id_v) =
            at_ddq.inverse_dynamics_derivatives(&tau_p, &(-mp * by_q_p), &(-mp * by_v_p), &mp);
        let cholesky = mass.cholesky().expect("M positive definite");
        let d = P::forward_dynamics_derivatives(params, q, qd, tau).expect("inside the domain");
        worst[4].update(k, &d.acceleration, &ddq);
        worst[5].update(k, &d.by_coordinates, &-cholesky.solve(&id_q));
        worst[6].update(k, &d.by_velocities, &-cholesky.solve(&id_v));

        let (by_q_p, by_v_p) = crane.rnea_derivatives(&change.q, &change.v, &change.a);
        let id_p = crane.rnea(&change.q, &change.v, &change.a);
        let (id_q, id_v) = change.inverse_dynamics_derivatives(&id_p, &by_q_p, &by_v_p, &mp);
        let StateJacobians {
            by_coordinates: ours_q,
            by_velocities: ours_v,
        } = P::inverse_dynamics_derivatives(params, q, qd, qdd);
        worst[7].update(k, &ours_q, &id_q);
        worst[8].update(k, &ours_v, &id_v);
    }
    worst
}

/// Median nanoseconds per call of `ours` and `theirs` (each one round over all states),
/// in alternating rounds.
fn alternate(ours: impl FnMut(), theirs: impl FnMut()) -> (f64, f64) {
    alternate_rounds(ROUNDS, STATES, ours, theirs)
}

/// One row of the table, or why there is none.
fn row<P: Counterpart<N>, const N: usize>(side: &Side) -> Result<String, String> {
    let params = P::default_params();
    let crane = Crane::<N>::new::<P>(side, &P::params_to_vec(&params))?;
    let s = states::<P, N>();
    let worst = verify::<P, N>(&crane, &params, &s);
    for w in &worst {
        println!(
            "{}: {} agrees to {:.1e} (worst at state {}, entry {:?}: ours {:e}, Pinocchio {:e})",
            P::ID,
            w.quantity,
            w.relative,
            w.state,
            w.entry,
            w.ours,
            w.theirs
        );
    }
    let overall = worst
        .iter()
        .max_by(|a, b| a.relative.total_cmp(&b.relative))
        .expect("quantities");
    if overall.relative > TOLERANCE {
        return Err(format!(
            "{} disagrees with Pinocchio beyond {TOLERANCE:e}, not timed: {} at state {}, entry {:?}: ours {:e}, Pinocchio {:e} (relative {:.1e})",
            P::ID,
            overall.quantity,
            overall.state,
            overall.entry,
            overall.ours,
            overall.theirs,
            overall.relative
        ));
    }

    // Pinocchio's inputs, made before timing
    let changes: Vec<Change<N>> = (0..STATES)
        .map(|k| Change::new::<P>(&s.q[k], &s.qd[k], &s.qdd[k]))
        .collect();
    let tau_p: Vec<Vector<N>> = (0..STATES)
        .map(|k| solve(&changes[k].j.transpose(), &s.tau[k]))
        .collect();
    let (p, c) = (&params, &crane);
    let mcg = alternate(
        || {
            for k in 0..STATES {
                black_box(P::mass_coriolis_gravity(
                    p,
                    black_box(&s.q[k]),
                    black_box(&s.qd[k]),
                ));
            }
        },
        || {
            for ch in &changes {
                black_box(c.mass_coriolis_gravity(black_box(&ch.q), black_box(&ch.v)));
            }
        },
    );
    let fd = alternate(
        || {
            for k in 0..STATES {
                black_box(
                    P::forward_dynamics(
                        p,
                        black_box(&s.q[k]),
                        black_box(&s.qd[k]),
                        black_box(&s.tau[k]),
                    )
                    .ok(),
                );
            }
        },
        || {
            for (ch, tau) in changes.iter().zip(&tau_p) {
                black_box(c.aba(black_box(&ch.q), black_box(&ch.v), black_box(tau)));
            }
        },
    );
    let fd_derivatives = alternate(
        || {
            for k in 0..STATES {
                black_box(
                    P::forward_dynamics_derivatives(
                        p,
                        black_box(&s.q[k]),
                        black_box(&s.qd[k]),
                        black_box(&s.tau[k]),
                    )
                    .ok(),
                );
            }
        },
        || {
            for (ch, tau) in changes.iter().zip(&tau_p) {
                black_box(c.aba_derivatives(black_box(&ch.q), black_box(&ch.v), black_box(tau)));
            }
        },
    );
    let id_derivatives = alternate(
        || {
            for k in 0..STATES {
                black_box(P::inverse_dynamics_derivatives(
                    p,
                    black_box(&s.q[k]),
                    black_box(&s.qd[k]),
                    black_box(&s.qdd[k]),
                ));
            }
        },
        || {
            for ch in &changes {
                black_box(c.rnea_derivatives(black_box(&ch.q), black_box(&ch.v), black_box(&ch.a)));
            }
        },
    );
    let cell =
        |(ours, theirs): (f64, f64)| format!("{ours:.1} | {theirs:.1} | {:.2}", ours / theirs);
    Ok(format!(
        "| {} | {} | {} | {} | {} | {:.0e} |",
        P::ID,
        cell(mcg),
        cell(fd),
        cell(fd_derivatives),
        cell(id_derivatives),
        overall.relative
    ))
}

/// Where the `pin` wheel put Pinocchio (its `cmeel.prefix`), and Pinocchio's version.
fn pinocchio_prefix() -> Result<(PathBuf, String), String> {
    // the wheel `pin` depends on `libpinocchio`, which holds the headers and libraries
    let script = r#"
import importlib.metadata as m, sys
for name in ("libpinocchio", "pin"):
    try:
        d = m.distribution(name)
    except m.PackageNotFoundError:
        continue
    prefix = d.locate_file("cmeel.prefix")
    if (prefix / "include" / "pinocchio" / "config.hpp").exists():
        print(prefix)
        print(d.version)
        sys.exit(0)
sys.exit(1)
"#;
    let out = Command::new("python3")
        .args(["-c", script])
        .output()
        .map_err(|e| format!("python3 did not run ({e}), so the `pin` wheel cannot be found"))?;
    let text = String::from_utf8_lossy(&out.stdout);
    let mut lines = text.lines();
    match (out.status.success(), lines.next(), lines.next()) {
        (true, Some(prefix), Some(version)) => Ok((PathBuf::from(prefix), version.to_owned())),
        _ => Err("Pinocchio's headers were not found: install the wheel with `python3 -m pip install pin`".to_owned()),
    }
}

fn eigen_include() -> Result<PathBuf, String> {
    let dir = PathBuf::from(
        std::env::var("EIGEN3_INCLUDE_DIR").unwrap_or_else(|_| "/usr/include/eigen3".to_owned()),
    );
    if dir.join("Eigen/Core").exists() {
        Ok(dir)
    } else {
        Err(format!(
            "Eigen's headers were not found in {} (the `pin` wheel does not ship them): install Debian's libeigen3-dev or set EIGEN3_INCLUDE_DIR",
            dir.display()
        ))
    }
}

/// Builds tests/pinocchio-side into target/pinocchio-side unless the library there was built
/// from the same source with the same command; the library, Pinocchio's version and the
/// flags it was compiled with.
fn build() -> Result<(PathBuf, String, String), String> {
    let (prefix, version) = pinocchio_prefix()?;
    let eigen = eigen_include()?;
    let source = workspace_root().join(SOURCE);
    let out = workspace_root().join("target/pinocchio-side");
    std::fs::create_dir_all(&out).map_err(|e| e.to_string())?;
    let so = out.join("libcrane_pinocchio.so");
    let lib = prefix.join("lib");
    let mut args: Vec<String> = vec!["-std=c++17".to_owned()];
    args.extend(OPTIMISATION.iter().map(|s| s.to_string()));
    args.extend(PINOCCHIO_DEFINES.iter().map(|s| s.to_string()));
    args.push(format!("-I{}", prefix.join("include").display()));
    args.push(format!("-I{}", eigen.display()));
    args.push("-w".to_owned());
    args.extend(["-shared".to_owned(), "-fPIC".to_owned()]);
    args.push(format!("-Wl,-rpath,{}", lib.display()));
    args.push("-o".to_owned());
    args.push(so.display().to_string());
    args.push(source.display().to_string());
    let text = std::fs::read_to_string(&source).map_err(|e| format!("{SOURCE}: {e}"))?;
    let stamp = out.join("stamp");
    let wanted = format!("g++ {}\n{text}", args.join(" "));
    let flags = format!("g++ -std=c++17 {} (header-only)", OPTIMISATION.join(" "));
    if so.exists() && std::fs::read_to_string(&stamp).ok().as_deref() == Some(wanted.as_str()) {
        return Ok((so, version, flags));
    }
    eprintln!("building {SOURCE} against Pinocchio {version} (header-only, this takes minutes)");
    let start = Instant::now();
    let status = Command::new("g++")
        .args(&args)
        .status()
        .map_err(|e| format!("g++ did not run: {e}"))?;
    if !status.success() {
        return Err(format!("g++ failed to build {SOURCE}"));
    }
    eprintln!("built in {:.0} s", start.elapsed().as_secs_f64());
    std::fs::write(&stamp, wanted).map_err(|e| e.to_string())?;
    Ok((so, version, flags))
}

/// The heading of the section this benchmark owns in `docs/performance.md`.
const HEADING: &str = "## Pinocchio";

fn main() {
    // `cargo test --benches` runs this with `--test`-like arguments; measure only on `cargo bench`
    if !std::env::args().any(|a| a == "--bench") {
        return;
    }
    let write = std::env::args().any(|a| a == "--write");
    let (so, version, flags) = match build() {
        Ok(built) => built,
        Err(why) => {
            println!("skipping the Pinocchio benchmark: {why}");
            return;
        }
    };
    let side = match Side::load(&so) {
        Ok(side) => side,
        Err(why) => {
            println!(
                "skipping the Pinocchio benchmark: {} did not load: {why}",
                so.display()
            );
            return;
        }
    };
    let mut rows = Vec::new();
    let mut refused = Vec::new();
    for result in [
        row::<OverheadCrane3d, 4>(&side),
        row::<DoublePendulumCrane, 4>(&side),
        row::<KnuckleBoomCrane, 6>(&side),
    ] {
        match result {
            Ok(r) => rows.push(r),
            Err(why) => {
                eprintln!("{why}");
                refused.push(why);
            }
        }
    }
    let mut report = String::from(HEADING);
    report.push_str(&format!(
        "\n\nProduced by `cargo bench -p crane-tests --bench pinocchio -- --write` (one run). Pinocchio {version} \
         from the `pin` wheel, `tests/pinocchio-side/cranes.cpp` compiled with `{flags}` against Debian's \
         Eigen; ours with the release profile (no `-C target-cpu=native`). Nanoseconds per call, medians of {ROUNDS} alternating rounds \
         over {STATES} varying states inside the domain, the models' default parameters; each side in its own \
         coordinates (Pinocchio's are relative, axis-aligned joints; the change of coordinates is timed on \
         neither side). Before timing, every state is checked: M, C, G, q̈ from aba under the same τ, \
         ∂q̈/∂(q, q̇) and ∂ID/∂(q, q̇), mapped through the change of coordinates, agree to {TOLERANCE:e} \
         relative to the largest entry; agreement = the largest such difference.\n\n"
    ));
    report.push_str("| model | M, C, G ours (ns) | crba + computeCoriolisMatrix + computeGeneralizedGravity (ns) | ratio | forward_dynamics (ns) | aba (ns) | ratio | forward_dynamics_derivatives (ns) | computeABADerivatives (ns) | ratio | inverse_dynamics_derivatives (ns) | computeRNEADerivatives (ns) | ratio | agreement |\n");
    report.push_str("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for r in &rows {
        report.push_str(r);
        report.push('\n');
    }
    for why in &refused {
        report.push_str(&format!("\n{why}\n"));
    }
    println!("\n{report}");
    if write {
        let path = workspace_root().join("docs/performance.md");
        let previous = std::fs::read_to_string(&path).expect("docs/performance.md");
        std::fs::write(&path, replace_section(&previous, HEADING, &report))
            .expect("write docs/performance.md");
        println!("wrote docs/performance.md");
    }
}
