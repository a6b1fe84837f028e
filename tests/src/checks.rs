//! Structural checks of a generated model at one state, each against a reference that
//! does not use the derivation: dual numbers through the generated T and V (which are
//! the model file's energies, not derived quantities), finite differences, and linear
//! algebra identities.

use crane_models::LagrangianModel;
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
    M::params_from_values(&lifted).expect("one value per parameter")
}

/// Largest absolute entry, at least 1, as the scale for relative comparisons.
pub fn scale<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> f64 {
    m.iter().fold(1.0f64, |a, x| a.max(x.abs()))
}

/// Fails with a message naming `what` when `a` and `b` differ by more than `tol` relative.
pub fn close<const R: usize, const C: usize>(
    what: &str,
    a: &SMatrix<f64, R, C>,
    b: &SMatrix<f64, R, C>,
    tol: f64,
) -> Result<(), String> {
    close_at_scale(what, a, b, tol, scale(a).max(scale(b)))
}

/// Like [`close`], relative to a given scale (for comparisons with zero).
pub fn close_at_scale<const R: usize, const C: usize>(
    what: &str,
    a: &SMatrix<f64, R, C>,
    b: &SMatrix<f64, R, C>,
    tol: f64,
    s: f64,
) -> Result<(), String> {
    let err = (a - b).abs().max();
    if err <= tol * s {
        Ok(())
    } else {
        Err(format!(
            "{what}: differs by {err:e} (scale {s:e}, tol {tol:e})\n left: {a}\n right: {b}"
        ))
    }
}

/// M is symmetric and positive definite.
pub fn mass_matrix_spd<M: LagrangianModel<N>, const N: usize>(s: &State<N>) -> Result<(), String> {
    let p = params::<M, N, f64>(&s.params, |v| v);
    let m = M::mass_matrix(&p, &s.q);
    close("M - Mᵀ", &m, &m.transpose(), 0.0)?;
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
    close_at_scale(
        "(Ṁ − 2C) + (Ṁ − 2C)ᵀ",
        &(n + n.transpose()),
        &SMatrix::zeros(),
        1e-12,
        size,
    )?;
    let quadratic = s.qd.dot(&(n * s.qd));
    let tol = 1e-12 * scale(&n) * s.qd.norm_squared().max(1.0);
    if quadratic.abs() <= tol {
        Ok(())
    } else {
        Err(format!("q̇ᵀ(Ṁ − 2C)q̇ = {quadratic:e}"))
    }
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
    )
}

/// T = ½ q̇ᵀ M q̇.
pub fn kinetic_energy_is_quadratic_form<M: LagrangianModel<N>, const N: usize>(
    s: &State<N>,
) -> Result<(), String> {
    let p = params::<M, N, f64>(&s.params, |v| v);
    let t = M::kinetic_energy(&p, &s.q, &s.qd);
    let form = 0.5 * s.qd.dot(&(M::mass_matrix(&p, &s.q) * s.qd));
    close(
        "T vs ½ q̇ᵀMq̇",
        &SMatrix::<f64, 1, 1>::new(t),
        &SMatrix::<f64, 1, 1>::new(form),
        1e-12,
    )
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
    if fine.abs() <= 1e-6 * size {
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
    )
}

/// A and B of the linearisation at (q, q̇ = 0, u) equal the derivative of the forward
/// dynamics in x = [q; q̇] and u, taken with dual numbers through the generated M, C, G and
/// the Cholesky solve (so it shares nothing with the linearisation's own formula).
pub fn linearization_is_derivative<M: LagrangianModel<N>, const N: usize>(
    s: &State<N>,
    u: &nalgebra::DVector<f64>,
) -> Result<(), String> {
    use nalgebra::{DMatrix, DVector};
    let p = params::<M, N, f64>(&s.params, |v| v);
    let pd = params::<M, N, Dual64>(&s.params, Dual64::from);
    let input = M::input_matrix();
    let lin = M::linearize(&p, &s.q, u).map_err(|e| e.to_string())?;
    // f(x0 + ε dx, u0 + ε du): the ε part is A dx + B du.
    let directional = |dx: &DVector<f64>, du: &DVector<f64>| -> Result<DVector<f64>, String> {
        let q = SVector::<Dual64, N>::from_fn(|i, _| Dual64::new(s.q[i], dx[i]));
        let qd = SVector::<Dual64, N>::from_fn(|i, _| Dual64::new(0.0, dx[N + i]));
        let tau = SVector::<Dual64, N>::from_fn(|i, _| {
            (0..u.len()).fold(Dual64::from(0.0), |acc, c| {
                acc + Dual64::new(u[c], du[c]) * input[(i, c)]
            })
        });
        let qdd = M::forward_dynamics(&pd, &q, &qd, &tau).map_err(|e| e.to_string())?;
        Ok(DVector::from_iterator(
            2 * N,
            qd.iter().chain(qdd.iter()).map(|x| x.eps),
        ))
    };
    let unit = |n: usize, k: usize| DVector::from_fn(n, |i, _| if i == k { 1.0 } else { 0.0 });
    let mut a = DMatrix::zeros(2 * N, 2 * N);
    for k in 0..2 * N {
        a.set_column(k, &directional(&unit(2 * N, k), &DVector::zeros(u.len()))?);
    }
    let mut b = DMatrix::zeros(2 * N, u.len());
    for k in 0..u.len() {
        b.set_column(k, &directional(&DVector::zeros(2 * N), &unit(u.len(), k))?);
    }
    let check = |what: &str, ours: &DMatrix<f64>, reference: &DMatrix<f64>| {
        let scale = ours
            .iter()
            .chain(reference.iter())
            .fold(1.0f64, |m, x| m.max(x.abs()));
        let err = (ours - reference).amax();
        if err <= 1e-10 * scale {
            Ok(())
        } else {
            Err(format!(
                "{what} vs dual numbers: differs by {err:e}\n ours: {ours}\n dual: {reference}"
            ))
        }
    };
    check("A", &lin.a, &a)?;
    check("B", &lin.b, &b)
}

/// The one-pass (M, C, G) equals the three separate functions.
pub fn one_pass_equals_separate<M: LagrangianModel<N>, const N: usize>(
    s: &State<N>,
) -> Result<(), String> {
    let p = params::<M, N, f64>(&s.params, |v| v);
    let (m, c, g) = M::mass_coriolis_gravity(&p, &s.q, &s.qd);
    close("one-pass M", &m, &M::mass_matrix(&p, &s.q), 1e-14)?;
    close(
        "one-pass C",
        &c,
        &M::coriolis_matrix(&p, &s.q, &s.qd),
        1e-14,
    )?;
    close("one-pass G", &g, &M::gravity_vector(&p, &s.q), 1e-14)
}
