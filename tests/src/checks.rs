//! Structural checks of a generated model at one state, each against a reference that
//! does not use the derivation: dual numbers through the generated T and V (which are
//! the model file's energies, not derived quantities), finite differences, and linear
//! algebra identities.

use crane_models::LagrangianModel;
use crane_models::runtime::{MassCoriolisForceGravity, MassCoriolisGravity, StateJacobians};
use nalgebra::{SMatrix, SVector};
use num_dual::{Dual64, HyperDual64};

/// A state: parameters in declaration order, q, q̇ and a q̈ to test the equations with.
#[derive(Clone, Debug)]
pub struct State<const N: usize> {
    /// Parameter values.
    pub params: Vec<f64>,
    /// Coordinates.
    pub q: SVector<f64, N>,
    /// Velocities.
    pub qd: SVector<f64, N>,
    /// Accelerations.
    pub qdd: SVector<f64, N>,
}

fn params<M: LagrangianModel<N>, const N: usize, R: nalgebra::RealField + Copy>(
    values: &[f64],
    lift: impl Fn(f64) -> R,
) -> M::Params<R> {
    let lifted: Vec<R> = values.iter().map(|&v| lift(v)).collect();
    M::params_from_slice(&lifted).expect("one value per parameter")
}

/// Largest absolute entry, at least 1, as the scale for relative comparisons.
pub fn scale<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> f64 {
    m.iter().fold(FLOOR, |a, x| a.max(x.abs()))
}

/// The absolute floor of every tolerance: model quantities are in SI units of order one,
/// so below magnitude 1 a tolerance is absolute (rounding in a cancellation lives at the
/// scale of the terms that cancel, not of their small result).
pub const FLOOR: f64 = 1.0;

/// What a relative tolerance is relative to (never less than [`FLOOR`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Scale {
    /// The largest magnitude among the entries of both sides, so near-zero entries are
    /// compared at the scale of their matrix.
    Largest,
    /// The largest magnitude among the reference's entries only.
    Reference,
    /// A size the caller states, taken as given (not its absolute value), e.g. the size
    /// of the terms that cancel when the reference is zero.
    Of(f64),
}

/// Values compared entry by entry, each with a name for messages (`[2]`, `[(0, 1)]`, or
/// nothing for a scalar).
pub trait Entries {
    /// The entries with their names, row by row.
    fn entries(&self) -> Vec<(String, f64)>;
}

impl Entries for f64 {
    fn entries(&self) -> Vec<(String, f64)> {
        vec![(String::new(), *self)]
    }
}

impl Entries for [f64] {
    fn entries(&self) -> Vec<(String, f64)> {
        self.iter()
            .enumerate()
            .map(|(i, &x)| (format!("[{i}]"), x))
            .collect()
    }
}

impl Entries for Vec<f64> {
    fn entries(&self) -> Vec<(String, f64)> {
        self.as_slice().entries()
    }
}

impl<const N: usize> Entries for [f64; N] {
    fn entries(&self) -> Vec<(String, f64)> {
        self.as_slice().entries()
    }
}

impl<R: nalgebra::Dim, C: nalgebra::Dim, S: nalgebra::RawStorage<f64, R, C>> Entries
    for nalgebra::Matrix<f64, R, C, S>
{
    fn entries(&self) -> Vec<(String, f64)> {
        let (rows, cols) = self.shape();
        (0..rows)
            .flat_map(|r| (0..cols).map(move |c| (r, c)))
            .map(|(r, c)| {
                let name = match (rows, cols) {
                    (1, 1) => String::new(),
                    (_, 1) => format!("[{r}]"),
                    _ => format!("[({r}, {c})]"),
                };
                (name, self[(r, c)])
            })
            .collect()
    }
}

/// The one closeness rule of the tests: every entry of `ours` is within `tol` of the
/// same entry of `reference`, relative to `scale` with the absolute floor [`FLOOR`]:
///
/// |ours − reference| ≤ tol · max(s, FLOOR), s given by [`Scale`].
///
/// A NaN anywhere fails. The error names `what` and the worst entry with both values and
/// their difference, and shows both sides in full when they are small.
pub fn close<A: Entries + ?Sized, B: Entries + ?Sized>(
    what: &str,
    ours: &A,
    reference: &B,
    tol: f64,
    scale: Scale,
) -> Result<(), String> {
    let (a, b) = (ours.entries(), reference.entries());
    if a.len() != b.len() {
        return Err(format!(
            "{what}: {} values, the reference has {}",
            a.len(),
            b.len()
        ));
    }
    let largest = |v: &[(String, f64)]| v.iter().fold(0.0f64, |m, (_, x)| m.max(x.abs()));
    let s = match scale {
        Scale::Largest => largest(&a).max(largest(&b)),
        Scale::Reference => largest(&b),
        Scale::Of(s) => s,
    }
    .max(FLOOR);
    let bound = tol * s;
    let mut worst: Option<(usize, f64)> = None;
    let mut failing = 0;
    for (k, ((_, x), (_, y))) in a.iter().zip(&b).enumerate() {
        let err = (x - y).abs();
        if err.is_nan() || err > bound {
            failing += 1;
            if worst.is_none_or(|(_, e)| err > e || err.is_nan()) {
                worst = Some((k, err));
            }
        }
    }
    let Some((k, err)) = worst else {
        return Ok(());
    };
    let (name, x) = &a[k];
    let y = b[k].1;
    let mut message = format!("{what}{name}: {x:e} vs {y:e}, differ by {err:e} > {tol:e} · {s:e}");
    if failing > 1 {
        message.push_str(&format!(" ({failing} of {} entries differ)", a.len()));
    }
    if a.len() > 1 && a.len() <= 64 {
        let show = |v: &[(String, f64)]| {
            v.iter()
                .map(|(n, x)| format!("{n} {x:e}"))
                .collect::<Vec<_>>()
                .join(", ")
        };
        message.push_str(&format!(
            "\n      ours: {}\n reference: {}",
            show(&a),
            show(&b)
        ));
    }
    Err(message)
}

/// Panics with the message of a failed check, for tests that assert instead of
/// collecting failures.
pub trait Check {
    /// Panics on `Err`.
    fn check(self);
}

impl Check for Result<(), String> {
    #[track_caller]
    fn check(self) {
        if let Err(message) = self {
            panic!("{message}");
        }
    }
}

/// M is symmetric and positive definite.
pub fn mass_matrix_spd<M: LagrangianModel<N>, const N: usize>(s: &State<N>) -> Result<(), String> {
    let p = params::<M, N, f64>(&s.params, |v| v);
    let m = M::mass_matrix(&p, &s.q);
    close("M - Mᵀ", &m, &m.transpose(), 0.0, Scale::Largest)?;
    let eigen = nalgebra::DMatrix::from_column_slice(N, N, m.as_slice()).symmetric_eigenvalues();
    let min = eigen.min();
    if min > 1e-12 * scale(&m) {
        Ok(())
    } else {
        Err(format!(
            "M is not positive definite: smallest eigenvalue {min:e} at q = {}",
            s.q
        ))
    }
}

/// Ṁ − 2C is skew-symmetric, entry by entry, and q̇ᵀ(Ṁ − 2C)q̇ = 0.
pub fn skew_symmetry<M: LagrangianModel<N>, const N: usize>(s: &State<N>) -> Result<(), String> {
    let p = params::<M, N, f64>(&s.params, |v| v);
    let mdot = M::mass_matrix_dot(&p, &s.q, &s.qd);
    let c = M::coriolis_matrix(&p, &s.q, &s.qd);
    let n = mdot - c * 2.0;
    let size = scale(&mdot).max(scale(&c));
    close(
        "(Ṁ − 2C) + (Ṁ − 2C)ᵀ",
        &(n + n.transpose()),
        &SMatrix::<f64, N, N>::zeros(),
        1e-12,
        Scale::Of(size),
    )?;
    close(
        "q̇ᵀ(Ṁ − 2C)q̇",
        &s.qd.dot(&(n * s.qd)),
        &0.0,
        1e-12,
        Scale::Of(scale(&n) * s.qd.norm_squared().max(1.0)),
    )
}

/// Ṁ equals the derivative of M along q̇, computed with dual numbers through M(q).
pub fn mass_matrix_dot_is_derivative<M: LagrangianModel<N>, const N: usize>(
    s: &State<N>,
) -> Result<(), String> {
    let p = params::<M, N, f64>(&s.params, |v| v);
    let pd = params::<M, N, Dual64>(&s.params, Dual64::from);
    let q = SVector::<Dual64, N>::from_fn(|i, _| Dual64::new(s.q[i], s.qd[i]));
    let reference = M::mass_matrix(&pd, &q).map(|x| x.eps);
    close(
        "Ṁ vs dual-number dM/dt",
        &M::mass_matrix_dot(&p, &s.q, &s.qd),
        &reference,
        1e-12,
        Scale::Largest,
    )
}

/// G equals a central finite-difference gradient of V.
pub fn gravity_is_gradient<M: LagrangianModel<N>, const N: usize>(
    s: &State<N>,
) -> Result<(), String> {
    let p = params::<M, N, f64>(&s.params, |v| v);
    let mut reference = SVector::<f64, N>::zeros();
    for i in 0..N {
        let h = 1e-6 * s.q[i].abs().max(1.0);
        let (mut plus, mut minus) = (s.q, s.q);
        plus[i] += h;
        minus[i] -= h;
        reference[i] =
            (M::potential_energy(&p, &plus) - M::potential_energy(&p, &minus)) / (2.0 * h);
    }
    close(
        "G vs finite-difference ∂V/∂q",
        &M::gravity_vector(&p, &s.q),
        &reference,
        1e-6,
        Scale::Largest,
    )
}

/// T = ½ q̇ᵀ M q̇.
pub fn kinetic_energy_is_quadratic_form<M: LagrangianModel<N>, const N: usize>(
    s: &State<N>,
) -> Result<(), String> {
    let p = params::<M, N, f64>(&s.params, |v| v);
    let t = M::kinetic_energy(&p, &s.q, &s.qd);
    let form = 0.5 * s.qd.dot(&(M::mass_matrix(&p, &s.q) * s.qd));
    close("T vs ½ q̇ᵀMq̇", &t, &form, 1e-12, Scale::Largest)
}

/// M q̈ + C q̇ + G equals d/dt ∂L/∂q̇ − ∂L/∂q, the latter computed with hyper-dual numbers
/// through the generated T and V along the path q + q̇t + ½q̈t².
pub fn euler_lagrange_residual<M: LagrangianModel<N>, const N: usize>(
    s: &State<N>,
) -> Result<(), String> {
    let p = params::<M, N, f64>(&s.params, |v| v);
    let ph = params::<M, N, HyperDual64>(&s.params, HyperDual64::from);
    let pd = params::<M, N, Dual64>(&s.params, Dual64::from);
    let mut reference = SVector::<f64, N>::zeros();
    for i in 0..N {
        // ε1 probes ∂/∂q̇_i, ε2 is time: q(ε2) = q + q̇ ε2, q̇(ε2) = q̇ + q̈ ε2.
        let q =
            SVector::<HyperDual64, N>::from_fn(|k, _| HyperDual64::new(s.q[k], 0.0, s.qd[k], 0.0));
        let qd = SVector::<HyperDual64, N>::from_fn(|k, _| {
            HyperDual64::new(s.qd[k], if k == i { 1.0 } else { 0.0 }, s.qdd[k], 0.0)
        });
        let d_dt_dl_dqd = M::kinetic_energy(&ph, &q, &qd).eps1eps2;
        let qi = SVector::<Dual64, N>::from_fn(|k, _| {
            Dual64::new(s.q[k], if k == i { 1.0 } else { 0.0 })
        });
        let qdi = s.qd.map(Dual64::from);
        let dl_dq = M::kinetic_energy(&pd, &qi, &qdi).eps - M::potential_energy(&pd, &qi).eps;
        reference[i] = d_dt_dl_dqd - dl_dq;
    }
    let lhs = M::mass_matrix(&p, &s.q) * s.qdd
        + M::coriolis_matrix(&p, &s.q, &s.qd) * s.qd
        + M::gravity_vector(&p, &s.q);
    close(
        "M q̈ + C q̇ + G vs d/dt ∂L/∂q̇ − ∂L/∂q",
        &lhs,
        &reference,
        1e-10,
        Scale::Largest,
    )
}

/// One classical Runge–Kutta step of ẋ = [q̇; q̈(q, q̇, τ)] with work W = ∫ q̇ᵀτ dt as an extra state.
fn rk4_step<M: LagrangianModel<N>, const N: usize>(
    p: &M::Params<f64>,
    q: &SVector<f64, N>,
    qd: &SVector<f64, N>,
    tau: &SVector<f64, N>,
    h: f64,
) -> Result<(SVector<f64, N>, SVector<f64, N>, f64), String> {
    let f = |q: &SVector<f64, N>,
             qd: &SVector<f64, N>|
     -> Result<(SVector<f64, N>, SVector<f64, N>, f64), String> {
        let qdd = M::forward_dynamics(p, q, qd, tau).map_err(|e| e.to_string())?;
        Ok((*qd, qdd, qd.dot(tau)))
    };
    let (k1q, k1v, k1w) = f(q, qd)?;
    let (k2q, k2v, k2w) = f(&(q + k1q * (h / 2.0)), &(qd + k1v * (h / 2.0)))?;
    let (k3q, k3v, k3w) = f(&(q + k2q * (h / 2.0)), &(qd + k2v * (h / 2.0)))?;
    let (k4q, k4v, k4w) = f(&(q + k3q * h), &(qd + k3v * h))?;
    Ok((
        q + (k1q + k2q * 2.0 + k3q * 2.0 + k4q) * (h / 6.0),
        qd + (k1v + k2v * 2.0 + k3v * 2.0 + k4v) * (h / 6.0),
        (k1w + 2.0 * k2w + 2.0 * k3w + k4w) * (h / 6.0),
    ))
}

/// Along a simulated trajectory under constant τ on the actuated coordinates,
/// E(t) − E(0) equals the work ∫ q̇ᵀτ dt (with τ = 0 on the others, and E conserved when
/// τ = 0) to integrator accuracy: the mismatch is either below 1e-6 relative, or shrinks
/// like RK4's error (at least 8× when the step is halved), which wrong dynamics cannot do.
pub fn energy_balance<M: LagrangianModel<N>, const N: usize>(
    s: &State<N>,
    tau: &SVector<f64, N>,
) -> Result<(), String> {
    let p = params::<M, N, f64>(&s.params, |v| v);
    let tau = SVector::<f64, N>::from_fn(|i, _| {
        if M::COORDINATES[i].actuated {
            tau[i]
        } else {
            0.0
        }
    });
    let energy = |q: &SVector<f64, N>, qd: &SVector<f64, N>| {
        M::kinetic_energy(&p, q, qd) + M::potential_energy(&p, q)
    };
    let e0 = energy(&s.q, &s.qd);
    // stop where the state leaves the sampled interior: near a domain edge (a rope reeled
    // in to nothing) the motion gets too fast for a fixed step
    let inside = |q: &SVector<f64, N>| {
        (0..N).all(|i| {
            let info = &M::COORDINATES[i];
            let (lo, hi) = crate::sampling::coordinate_range(info);
            (info.domain.lower.is_none() && info.domain.upper.is_none())
                || (lo..=hi).contains(&q[i])
        })
    };
    // (mismatch, size, steps taken) after at most `steps` steps of size h
    let run = |h: f64, steps: usize| -> Result<(f64, f64, usize), String> {
        let (mut q, mut qd, mut work) = (s.q, s.qd, 0.0);
        let mut taken = 0;
        while taken < steps {
            let (nq, nqd, dw) = rk4_step::<M, N>(&p, &q, &qd, &tau, h)?;
            if !inside(&nq) {
                break;
            }
            (q, qd, work, taken) = (nq, nqd, work + dw, taken + 1);
        }
        let size = e0.abs() + work.abs() + M::kinetic_energy(&p, &q, &qd).abs() + 1.0;
        Ok((energy(&q, &qd) - e0 - work, size, taken))
    };
    let (fine, size, taken) = run(5e-4, 400)?;
    if close("E(t) − E(0) − W", &fine, &0.0, 1e-6, Scale::Of(size)).is_ok() {
        return Ok(());
    }
    let (coarse, _, _) = run(1e-3, taken / 2)?;
    let (fine, _, _) = run(5e-4, 2 * (taken / 2))?;
    if fine.abs() * 8.0 <= coarse.abs() {
        Ok(())
    } else {
        Err(format!(
            "energy balance off by {fine:e} with step 5e-4 and {coarse:e} with 1e-3 (E0 = {e0:e}): not integrator error"
        ))
    }
}

/// ∂G/∂q equals a central finite-difference Jacobian of G.
pub fn gravity_jacobian_is_derivative<M: LagrangianModel<N>, const N: usize>(
    s: &State<N>,
) -> Result<(), String> {
    let p = params::<M, N, f64>(&s.params, |v| v);
    let mut reference = SMatrix::<f64, N, N>::zeros();
    for k in 0..N {
        let h = 1e-6 * s.q[k].abs().max(1.0);
        let (mut plus, mut minus) = (s.q, s.q);
        plus[k] += h;
        minus[k] -= h;
        let column = (M::gravity_vector(&p, &plus) - M::gravity_vector(&p, &minus)) / (2.0 * h);
        reference.set_column(k, &column);
    }
    close(
        "∂G/∂q vs finite differences",
        &M::gravity_jacobian(&p, &s.q),
        &reference,
        1e-6,
        Scale::Largest,
    )
}

/// A and B of the linearisation at (q, q̇, u) equal the derivative of the forward dynamics
/// in x = [q; q̇] and u, taken with dual numbers through the generated M, C, G, τ(q, q̇, u)
/// and the Cholesky solve (so it shares nothing with the linearisation's own formula, which
/// uses the symbolic derivatives of ID and τ).
pub fn linearization_is_derivative<M: LagrangianModel<N>, const N: usize>(
    s: &State<N>,
    u: &nalgebra::DVector<f64>,
) -> Result<(), String> {
    use nalgebra::DVector;
    let p = params::<M, N, f64>(&s.params, |v| v);
    let pd = params::<M, N, Dual64>(&s.params, Dual64::from);
    let lin = M::linearize(&p, &s.q, &s.qd, u).map_err(|e| e.to_string())?;
    // f(x0 + ε dx, u0 + ε du): the ε part is A dx + B du.
    let directional = |dx: &DVector<f64>, du: &DVector<f64>| -> Result<DVector<f64>, String> {
        let q = SVector::<Dual64, N>::from_fn(|i, _| Dual64::new(s.q[i], dx[i]));
        let qd = SVector::<Dual64, N>::from_fn(|i, _| Dual64::new(s.qd[i], dx[N + i]));
        let inputs: Vec<Dual64> = (0..u.len()).map(|c| Dual64::new(u[c], du[c])).collect();
        let qdd =
            M::forward_dynamics_from_inputs(&pd, &q, &qd, &inputs).map_err(|e| e.to_string())?;
        Ok(DVector::from_iterator(
            2 * N,
            qd.iter().chain(qdd.iter()).map(|x| x.eps),
        ))
    };
    // num-dual's tanh is sinh/cosh, NaN beyond |x| ≈ 710 (a saturated Coulomb friction):
    // such a column is taken by central differences instead, at a looser tolerance
    let difference = |dx: &DVector<f64>, du: &DVector<f64>| -> Result<DVector<f64>, String> {
        let h = 1e-6;
        let at = |sign: f64| -> Result<DVector<f64>, String> {
            let q = SVector::<f64, N>::from_fn(|i, _| s.q[i] + sign * h * dx[i]);
            let qd = SVector::<f64, N>::from_fn(|i, _| s.qd[i] + sign * h * dx[N + i]);
            let inputs: Vec<f64> = (0..u.len()).map(|c| u[c] + sign * h * du[c]).collect();
            let qdd =
                M::forward_dynamics_from_inputs(&p, &q, &qd, &inputs).map_err(|e| e.to_string())?;
            Ok(DVector::from_iterator(
                2 * N,
                qd.iter().chain(qdd.iter()).copied(),
            ))
        };
        Ok((at(1.0)? - at(-1.0)?) / (2.0 * h))
    };
    let unit = |n: usize, k: usize| DVector::from_fn(n, |i, _| if i == k { 1.0 } else { 0.0 });
    let size = scale(&SMatrix::<f64, 1, 1>::new(lin.a.amax().max(lin.b.amax())));
    let compare = |what: &str, ours: DVector<f64>, dx: DVector<f64>, du: DVector<f64>| {
        let dual = directional(&dx, &du)?;
        if dual.iter().all(|x| x.is_finite()) {
            close(
                &format!("{what} vs dual numbers"),
                &ours,
                &dual,
                1e-10,
                Scale::Of(size),
            )
        } else {
            let reference = difference(&dx, &du)?;
            close(
                &format!("{what} vs central differences"),
                &ours,
                &reference,
                1e-5,
                Scale::Of(size),
            )
        }
    };
    for k in 0..2 * N {
        let column = lin.a.column(k).into_owned();
        compare(
            &format!("A column {k}"),
            column,
            unit(2 * N, k),
            DVector::zeros(u.len()),
        )?;
    }
    for k in 0..u.len() {
        let column = lin.b.column(k).into_owned();
        compare(
            &format!("B column {k}"),
            column,
            DVector::zeros(2 * N),
            unit(u.len(), k),
        )?;
    }
    Ok(())
}

/// The one-pass (M, C, G) equals the three separate functions.
pub fn one_pass_equals_separate<M: LagrangianModel<N>, const N: usize>(
    s: &State<N>,
) -> Result<(), String> {
    let p = params::<M, N, f64>(&s.params, |v| v);
    let MassCoriolisGravity {
        mass_matrix: m,
        coriolis_matrix: c,
        gravity_vector: g,
    } = M::mass_coriolis_gravity(&p, &s.q, &s.qd);
    close(
        "one-pass M",
        &m,
        &M::mass_matrix(&p, &s.q),
        1e-14,
        Scale::Largest,
    )?;
    close(
        "one-pass C",
        &c,
        &M::coriolis_matrix(&p, &s.q, &s.qd),
        1e-14,
        Scale::Largest,
    )?;
    close(
        "one-pass G",
        &g,
        &M::gravity_vector(&p, &s.q),
        1e-14,
        Scale::Largest,
    )?;
    let MassCoriolisForceGravity {
        mass_matrix: m2,
        coriolis_force,
        gravity_vector: g2,
    } = M::mass_coriolis_force_gravity(&p, &s.q, &s.qd);
    close("M of (M, C q̇, G)", &m2, &m, 1e-14, Scale::Largest)?;
    close("G of (M, C q̇, G)", &g2, &g, 1e-14, Scale::Largest)?;
    let terms = (c.abs() * s.qd.abs()).amax();
    close(
        "C q̇ of (M, C q̇, G)",
        &coriolis_force,
        &(c * s.qd),
        1e-13,
        Scale::Of(terms.max(FLOOR)),
    )
}

/// The one-pass forward dynamics with derivatives against the functions it fuses, each
/// generated on its own: with τ = ID(q, q̇, q̈) from the generated inverse dynamics, it
/// returns that q̈, and ∂q̈/∂q, ∂q̈/∂q̇ are −M⁻¹ ∂ID/∂q, −M⁻¹ ∂ID/∂q̇ from the separate
/// derivatives and nalgebra's general Cholesky. Tolerances allow for M's conditioning.
pub fn fused_forward_dynamics_derivatives<M: LagrangianModel<N>, const N: usize>(
    s: &State<N>,
) -> Result<(), String> {
    let p = params::<M, N, f64>(&s.params, |v| v);
    let tau = M::inverse_dynamics(&p, &s.q, &s.qd, &s.qdd);
    let fused = M::forward_dynamics_derivatives(&p, &s.q, &s.qd, &tau)
        .map_err(|e| format!("forward_dynamics_derivatives: {e}"))?;
    let m = M::mass_matrix(&p, &s.q);
    let inverse = nalgebra::Cholesky::new(m)
        .ok_or("M is not positive definite")?
        .inverse();
    let conditioning = m.amax() * inverse.amax();
    let tol = 1e-14 * conditioning.max(1.0);
    close(
        "q̈ of the one pass",
        &fused.acceleration,
        &s.qdd,
        tol,
        Scale::Largest,
    )?;
    let StateJacobians {
        by_coordinates: by_q,
        by_velocities: by_qd,
    } = M::inverse_dynamics_derivatives(&p, &s.q, &s.qd, &s.qdd);
    close(
        "∂q̈/∂q of the one pass",
        &fused.by_coordinates,
        &(-inverse * by_q),
        tol,
        Scale::Largest,
    )?;
    close(
        "∂q̈/∂q̇ of the one pass",
        &fused.by_velocities,
        &(-inverse * by_qd),
        tol,
        Scale::Largest,
    )?;
    close(
        "∂q̈/∂τ of the one pass",
        &fused.by_forces(),
        &inverse,
        tol,
        Scale::Largest,
    )
}

/// The Cholesky pattern the generator derived covers the factor: wherever it says zero,
/// a general factorisation of M finds zero too.
pub fn cholesky_pattern_covers_the_factor<M: LagrangianModel<N>, const N: usize>(
    s: &State<N>,
) -> Result<(), String> {
    let p = params::<M, N, f64>(&s.params, |v| v);
    let m = M::mass_matrix(&p, &s.q);
    let l = nalgebra::Cholesky::new(m)
        .ok_or("M is not positive definite")?
        .unpack();
    let size = scale(&l);
    for i in 0..N {
        for j in 0..=i {
            if !M::CHOLESKY_PATTERN[i][j] && l[(i, j)].abs() > 1e-14 * size {
                return Err(format!(
                    "L[({i}, {j})] = {} where the pattern says it is zero",
                    l[(i, j)]
                ));
            }
            if M::CHOLESKY_PATTERN[i][j] != M::CHOLESKY_PATTERN[j][i] {
                return Err(format!("the pattern is not symmetric at ({i}, {j})"));
            }
        }
    }
    Ok(())
}

/// The generated inverse dynamics is M q̈ + C q̇ + G, and its generated derivatives by q and
/// q̇ are those of M q̈ + C q̇ + G evaluated in dual numbers through the generated M, C, G.
pub fn inverse_dynamics_derivatives_are_derivatives<M: LagrangianModel<N>, const N: usize>(
    s: &State<N>,
) -> Result<(), String> {
    let p = params::<M, N, f64>(&s.params, |v| v);
    let pd = params::<M, N, Dual64>(&s.params, Dual64::from);
    let MassCoriolisGravity {
        mass_matrix: m,
        coriolis_matrix: c,
        gravity_vector: g,
    } = M::mass_coriolis_gravity(&p, &s.q, &s.qd);
    let tau = M::inverse_dynamics(&p, &s.q, &s.qd, &s.qdd);
    let terms = (m * s.qdd).abs() + (c * s.qd).abs() + g.abs();
    close(
        "ID = M q̈ + C q̇ + G",
        &tau,
        &(m * s.qdd + c * s.qd + g),
        1e-12,
        Scale::Of(terms.amax().max(FLOOR)),
    )?;
    let qdd = s.qdd.map(Dual64::from);
    let (mut by_q, mut by_qd) = (SMatrix::<f64, N, N>::zeros(), SMatrix::<f64, N, N>::zeros());
    for k in 0..N {
        let seed = |x: &SVector<f64, N>, on: bool| {
            SVector::<Dual64, N>::from_fn(|i, _| {
                Dual64::new(x[i], if on && i == k { 1.0 } else { 0.0 })
            })
        };
        for (by, (q, qd)) in [
            (&mut by_q, (seed(&s.q, true), seed(&s.qd, false))),
            (&mut by_qd, (seed(&s.q, false), seed(&s.qd, true))),
        ] {
            let MassCoriolisGravity {
                mass_matrix: m,
                coriolis_matrix: c,
                gravity_vector: g,
            } = M::mass_coriolis_gravity(&pd, &q, &qd);
            let tau = m * qdd + c * qd + g;
            by.set_column(k, &tau.map(|x| x.eps));
        }
    }
    let StateJacobians {
        by_coordinates: dq,
        by_velocities: dqd,
    } = M::inverse_dynamics_derivatives(&p, &s.q, &s.qd, &s.qdd);
    close("∂ID/∂q vs dual numbers", &dq, &by_q, 1e-10, Scale::Largest)?;
    close(
        "∂ID/∂q̇ vs dual numbers",
        &dqd,
        &by_qd,
        1e-10,
        Scale::Largest,
    )
}

/// The power balance, pointwise: with q̈ from the generated forward dynamics under the
/// inputs, d/dt(T + V) (dual numbers through the generated T and V along (q̇, q̈)) equals
/// q̇ᵀ(B u + Q) − q̇ᵀ ∂D/∂q̇, where B u + Q is τ(q, q̇, u) + ∂D/∂q̇ and ∂D/∂q̇ is taken with
/// dual numbers through the generated D. Also: D = ½ q̇ᵀ R q̇ ≥ 0 with R symmetric
/// positive semidefinite, q̇ᵀ ∂D/∂q̇ = 2D (Euler, D quadratic), τ affine in u with B(q) its
/// slope, and ∂τ/∂(q, q̇) equal to dual-number derivatives of the generated τ.
pub fn power_balance<M: LagrangianModel<N>, const N: usize>(
    s: &State<N>,
    u: &[f64],
) -> Result<(), String> {
    use nalgebra::DVector;
    let p = params::<M, N, f64>(&s.params, |v| v);
    let pd = params::<M, N, Dual64>(&s.params, Dual64::from);
    let tau = M::generalized_forces(&p, &s.q, &s.qd, u).map_err(|e| e.to_string())?;
    let qdd = M::forward_dynamics_from_inputs(&p, &s.q, &s.qd, u).map_err(|e| e.to_string())?;
    // d/dt along the motion: q(ε) = q + q̇ ε, q̇(ε) = q̇ + q̈ ε
    let q = SVector::<Dual64, N>::from_fn(|i, _| Dual64::new(s.q[i], s.qd[i]));
    let qd = SVector::<Dual64, N>::from_fn(|i, _| Dual64::new(s.qd[i], qdd[i]));
    let power = (M::kinetic_energy(&pd, &q, &qd) + M::potential_energy(&pd, &q)).eps;
    let mut dissipation_gradient = SVector::<f64, N>::zeros();
    for k in 0..N {
        let qd = SVector::<Dual64, N>::from_fn(|i, _| {
            Dual64::new(s.qd[i], if i == k { 1.0 } else { 0.0 })
        });
        dissipation_gradient[k] = M::dissipation(&pd, &s.q.map(Dual64::from), &qd).eps;
    }
    let applied = tau + dissipation_gradient;
    let supplied = s.qd.dot(&applied) - s.qd.dot(&dissipation_gradient);
    let size = 1.0
        + M::kinetic_energy(&p, &s.q, &s.qd).abs()
        + (s.qd.abs().dot(&applied.abs()))
        + s.qd.abs().dot(&(M::mass_matrix(&p, &s.q) * qdd).abs());
    close(
        "d/dt(T + V) vs q̇ᵀ(B u + Q) − q̇ᵀ ∂D/∂q̇",
        &power,
        &supplied,
        1e-9,
        Scale::Of(size),
    )?;
    let d = M::dissipation(&p, &s.q, &s.qd);
    let damping = M::damping_matrix(&p, &s.q);
    close(
        "D = ½ q̇ᵀ R q̇",
        &d,
        &(0.5 * s.qd.dot(&(damping * s.qd))),
        1e-10,
        Scale::Largest,
    )?;
    close(
        "q̇ᵀ ∂D/∂q̇ = 2D",
        &s.qd.dot(&dissipation_gradient),
        &(2.0 * d),
        1e-10,
        Scale::Largest,
    )?;
    close(
        "R symmetric",
        &damping,
        &damping.transpose(),
        1e-12,
        Scale::Largest,
    )?;
    let dynamic = nalgebra::DMatrix::from_iterator(N, N, damping.iter().copied());
    let smallest = dynamic.symmetric_eigenvalues().min();
    if smallest < -1e-9 * scale(&damping) || d < -1e-12 * (1.0 + d.abs()) {
        return Err(format!(
            "D = {d:e} with R's smallest eigenvalue {smallest:e}: D must be positive semidefinite"
        ));
    }
    // affine in u: τ(u) = τ(0) + B u
    let input = M::input_matrix(&p, &s.q);
    let zero = vec![0.0; u.len()];
    let at_rest = M::generalized_forces(&p, &s.q, &s.qd, &zero).map_err(|e| e.to_string())?;
    let slope = &input * DVector::from_column_slice(u);
    let slope = SVector::<f64, N>::from_iterator(slope.iter().copied());
    close(
        "τ(u) = τ(0) + B u",
        &tau,
        &(at_rest + slope),
        1e-10,
        Scale::Largest,
    )?;
    // ∂τ/∂(q, q̇) by dual numbers through the generated τ; a column where num-dual's tanh
    // (sinh/cosh) overflows is taken by central differences at a looser tolerance
    let ud: Vec<Dual64> = u.iter().map(|&x| Dual64::from(x)).collect();
    let StateJacobians {
        by_coordinates: dq,
        by_velocities: dqd,
    } = M::generalized_forces_derivatives(&p, &s.q, &s.qd, u).map_err(|e| e.to_string())?;
    let size = scale(&dq).max(scale(&dqd));
    for k in 0..N {
        for (what, ours, by_q) in [("∂τ/∂q", &dq, true), ("∂τ/∂q̇", &dqd, false)] {
            let seed = |x: &SVector<f64, N>, on: bool| {
                SVector::<Dual64, N>::from_fn(|i, _| {
                    Dual64::new(x[i], if on && i == k { 1.0 } else { 0.0 })
                })
            };
            let (q, qd) = (seed(&s.q, by_q), seed(&s.qd, !by_q));
            let dual = M::generalized_forces(&pd, &q, &qd, &ud)
                .map_err(|e| e.to_string())?
                .map(|x| x.eps);
            let column = ours.column(k).into_owned();
            if dual.iter().all(|x| x.is_finite()) {
                close(
                    &format!("{what} column {k} vs dual numbers"),
                    &column,
                    &dual,
                    1e-10,
                    Scale::Of(size),
                )?;
                continue;
            }
            let h = 1e-6;
            let shifted = |sign: f64| {
                let (mut q, mut qd) = (s.q, s.qd);
                if by_q {
                    q[k] += sign * h
                } else {
                    qd[k] += sign * h
                }
                M::generalized_forces(&p, &q, &qd, u).map_err(|e| e.to_string())
            };
            let reference = (shifted(1.0)? - shifted(-1.0)?) / (2.0 * h);
            close(
                &format!("{what} column {k} vs central differences"),
                &column,
                &reference,
                1e-5,
                Scale::Of(size),
            )?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DMatrix, Vector2};

    #[test]
    fn tolerance_is_relative_above_the_floor_and_absolute_below() {
        assert!(close("big", &1000.0, &1000.5, 1e-3, Scale::Largest).is_ok());
        assert!(close("big", &1000.0, &1002.0, 1e-3, Scale::Largest).is_err());
        assert!(close("small", &1e-6, &5e-4, 1e-3, Scale::Largest).is_ok());
        assert!(close("small", &0.0, &2e-3, 1e-3, Scale::Largest).is_err());
    }

    #[test]
    fn scales() {
        let ours = Vector2::new(100.0, 0.0);
        let reference = Vector2::new(100.0, 0.5);
        assert!(close("v", &ours, &reference, 1e-2, Scale::Largest).is_ok());
        let small = Vector2::new(1.0, 0.5);
        assert!(close("v", &ours, &small, 1e-2, Scale::Reference).is_err());
        assert!(close("v", &small, &ours, 1e-2, Scale::Reference).is_err());
        assert!(close("v", &0.0, &0.5, 1e-2, Scale::Of(100.0)).is_ok());
        // a stated size below the floor, or negative, is the floor
        assert!(close("v", &0.0, &0.5, 1e-2, Scale::Of(-100.0)).is_err());
    }

    #[test]
    fn nan_and_shape_mismatch_fail() {
        assert!(close("nan", &f64::NAN, &f64::NAN, 1.0, Scale::Largest).is_err());
        assert!(close("nan", &1.0, &f64::NAN, 1.0, Scale::Of(1e300)).is_err());
        assert!(close("len", &[1.0, 2.0][..], &[1.0][..], 1.0, Scale::Largest).is_err());
    }

    #[test]
    fn message_names_the_worst_entry_and_both_values() {
        let a = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 3.0, 4.0]);
        let b = DMatrix::from_row_slice(2, 2, &[1.0, 2.5, 3.0, 9.0]);
        let message = close("M", &a, &b, 1e-6, Scale::Largest).unwrap_err();
        assert!(message.starts_with("M[(1, 1)]: 4e0 vs 9e0"), "{message}");
        assert!(message.contains("2 of 4 entries"), "{message}");
        let message = close("G", &[0.0, 1.0][..], &[0.0, 2.0][..], 0.0, Scale::Largest);
        assert!(message.unwrap_err().starts_with("G[1]: "));
    }
}
