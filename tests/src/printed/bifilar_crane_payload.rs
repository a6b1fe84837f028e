//! Printed equations of A. Cibicik, T. A. Myhre and O. Egeland, "Modeling
//! and Control of a Bifilar Crane Payload": a slender-rod payload hanging
//! from a cart on a cable run through a sheave block, with
//! q = [phi, psi, vartheta, x, y, z, alpha] (eq. 6; `vartheta` is written
//! `theta` in argument names here).
//!
//! Transcribed as printed:
//! - eqs. (1)-(3), (21), (27), (28): rotation matrices and the matrices P,
//!   B (= B_bar x3), B_r, H,
//! - eqs. (24), (30), (32): L, N and the mass matrices M1, M2, M = M1 + M2
//!   (eq. 37), with the kinetic-energy simplification p~m^2 = [0, 0, -h0]
//!   of eqs. (18)-(19),
//! - eq. (38): the matrix C, built from the derivatives of M,
//! - eqs. (9)-(17), (33)-(35): the cable geometry and the potential energy,
//! - eq. (39): G = (dV/dq)^T, split as in eq. (44) into G_u (first three
//!   entries) and G_a (last four); eq. (45): the printed constant G_a.
//!
//! The paper gives no closed form of M, C or G_u: M is its integrals (30)
//! and (32) of the matrices (21)-(28), C is the sum (38) over derivatives of
//! M, and G_u is (39) applied to (33). Derivatives are taken exactly, to
//! rounding, with forward-mode dual numbers; the integrands of (30) and (32)
//! are polynomials of degree 2 in x3 (x1), so Simpson's rule integrates them
//! exactly. The rods' masses are uniformly distributed along their length
//! (Section II-B), so rho_p a_p = m1 / l_p and rho_c a_c = m2 / l_c.
//!
//! Nothing here is corrected (see docs/errata.md).
//! Frame 0: z vertical and up (eq. 33 gives the height as e3 of the
//! position). Argument order everywhere: `q = [phi, psi, vartheta, x, y, z,
//! alpha]`, `qd` the same order of velocities.
#![allow(non_snake_case)]

use std::ops::{Add, Mul, Neg, Sub};

/// Parameters as named in the paper (Table I) plus g (not given).
pub struct Params {
    /// distance h_0 from the cart point B to the payload CoG at rest (m)
    pub h0: f64,
    /// half the sheave distance b (DF = 2b, Fig. 3(a), Fig. 5) (m)
    pub b: f64,
    /// distance c = BA = BC from the cart point B to each cable point on the
    /// cart (Fig. 3(a), the cosine rule (11)) (m)
    pub c: f64,
    /// payload mass m_1 (kg)
    pub m1: f64,
    /// cart mass m_2 (kg)
    pub m2: f64,
    /// payload (slender rod) length l_p (m)
    pub l_p: f64,
    /// cart (slender rod) length l_c (m)
    pub l_c: f64,
    /// acceleration due to gravity g (m/s^2) (no value in the paper)
    pub g: f64,
}

impl Params {
    /// Table I (Case I): h0 = 10 m, b = 0.25 m, c = 1.0 m, m1 = 10 t,
    /// m2 = 1.0 t, l_p = 2.0 m, l_c = 2.0 m; g = 9.81 m/s^2.
    pub fn table1() -> Self {
        Params {
            h0: 10.0,
            b: 0.25,
            c: 1.0,
            m1: 10_000.0,
            m2: 1_000.0,
            l_p: 2.0,
            l_c: 2.0,
            g: 9.81,
        }
    }

    /// Table II (Case II): as Table I but l_p = 6.0 m.
    pub fn table2() -> Self {
        Params {
            l_p: 6.0,
            ..Self::table1()
        }
    }

    /// Case II with the larger cable distance (Fig. 9): Table II with
    /// b = 2.5 m and c = 5.0 m.
    pub fn fig9() -> Self {
        Params {
            b: 2.5,
            c: 5.0,
            ..Self::table2()
        }
    }
}

// ---------------------------------------------------------------------------
// Numbers: f64, and dual numbers for exact first derivatives
// ---------------------------------------------------------------------------

/// The arithmetic the printed formulas need.
pub trait Num:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Neg<Output = Self>
{
    /// A constant.
    fn cst(v: f64) -> Self;
    /// Sine.
    fn sin(self) -> Self;
    /// Cosine.
    fn cos(self) -> Self;
    /// Square root.
    fn sqrt(self) -> Self;
}

impl Num for f64 {
    fn cst(v: f64) -> Self {
        v
    }
    fn sin(self) -> Self {
        f64::sin(self)
    }
    fn cos(self) -> Self {
        f64::cos(self)
    }
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
}

/// A dual number v + d eps with eps^2 = 0.
#[derive(Clone, Copy, Debug)]
pub struct Dual {
    /// value
    pub v: f64,
    /// derivative (coefficient of eps)
    pub d: f64,
}

impl Add for Dual {
    type Output = Dual;
    fn add(self, o: Dual) -> Dual {
        Dual {
            v: self.v + o.v,
            d: self.d + o.d,
        }
    }
}

impl Sub for Dual {
    type Output = Dual;
    fn sub(self, o: Dual) -> Dual {
        Dual {
            v: self.v - o.v,
            d: self.d - o.d,
        }
    }
}

impl Mul for Dual {
    type Output = Dual;
    fn mul(self, o: Dual) -> Dual {
        Dual {
            v: self.v * o.v,
            d: self.d * o.v + self.v * o.d,
        }
    }
}

impl Neg for Dual {
    type Output = Dual;
    fn neg(self) -> Dual {
        Dual {
            v: -self.v,
            d: -self.d,
        }
    }
}

impl Num for Dual {
    fn cst(v: f64) -> Self {
        Dual { v, d: 0.0 }
    }
    fn sin(self) -> Self {
        Dual {
            v: self.v.sin(),
            d: self.d * self.v.cos(),
        }
    }
    fn cos(self) -> Self {
        Dual {
            v: self.v.cos(),
            d: -self.d * self.v.sin(),
        }
    }
    fn sqrt(self) -> Self {
        let r = self.v.sqrt();
        Dual {
            v: r,
            d: self.d / (2.0 * r),
        }
    }
}

type M3<T> = [[T; 3]; 3];
type V3<T> = [T; 3];

fn zero<T: Num>() -> T {
    T::cst(0.0)
}

fn mm<T: Num>(a: &M3<T>, b: &M3<T>) -> M3<T> {
    let mut r = [[zero::<T>(); 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
        }
    }
    r
}

fn mv<T: Num>(a: &M3<T>, v: &V3<T>) -> V3<T> {
    [
        a[0][0] * v[0] + a[0][1] * v[1] + a[0][2] * v[2],
        a[1][0] * v[0] + a[1][1] * v[1] + a[1][2] * v[2],
        a[2][0] * v[0] + a[2][1] * v[1] + a[2][2] * v[2],
    ]
}

fn col<T: Num>(a: &M3<T>, j: usize) -> V3<T> {
    [a[0][j], a[1][j], a[2][j]]
}

/// Elementary rotations R_x, R_y, R_z (right-handed) and their derivatives
/// with respect to the angle.
fn rx<T: Num>(t: T) -> M3<T> {
    let (s, c, o, l) = (t.sin(), t.cos(), zero::<T>(), T::cst(1.0));
    [[l, o, o], [o, c, -s], [o, s, c]]
}
fn ry<T: Num>(t: T) -> M3<T> {
    let (s, c, o, l) = (t.sin(), t.cos(), zero::<T>(), T::cst(1.0));
    [[c, o, s], [o, l, o], [-s, o, c]]
}
fn rz<T: Num>(t: T) -> M3<T> {
    let (s, c, o, l) = (t.sin(), t.cos(), zero::<T>(), T::cst(1.0));
    [[c, -s, o], [s, c, o], [o, o, l]]
}
fn drx<T: Num>(t: T) -> M3<T> {
    let (s, c, o) = (t.sin(), t.cos(), zero::<T>());
    [[o, o, o], [o, -s, -c], [o, c, -s]]
}
fn dry<T: Num>(t: T) -> M3<T> {
    let (s, c, o) = (t.sin(), t.cos(), zero::<T>());
    [[-s, o, c], [o, o, o], [-c, o, -s]]
}
fn drz<T: Num>(t: T) -> M3<T> {
    let (s, c, o) = (t.sin(), t.cos(), zero::<T>());
    [[-s, -c, o], [c, -s, o], [o, o, o]]
}

// ---------------------------------------------------------------------------
// Kinetic energy: eqs. (1)-(3), (18)-(32)
// ---------------------------------------------------------------------------

/// The matrices of eqs. (21), (27) at the payload rotation theta =
/// [phi, psi, vartheta] and cart angle alpha: `(P, B_bar, B_r, R_r,
/// R_theta, p~m^1)`, with
/// - eq. (1) R_r = R_z(alpha), eq. (3) R_theta = R_y(psi) R_x(phi) R_z(vartheta),
/// - eq. (19) p~m^1 = R_2^1 p~m^2, R_2^1 = R_y(psi) R_x(phi) (eq. 2),
///   p~m^2 = [0, 0, -h0] (eq. 18),
/// - eq. (21) P = d p~m^1 / d theta, B_r = d R_r / d alpha,
/// - eq. (27) B_bar = [dR_theta^<1>/dphi, dR_theta^<1>/dpsi, dR_theta^<1>/dvartheta].
#[allow(clippy::type_complexity)]
fn kinematics<T: Num>(p: &Params, q: &[T; 7]) -> (M3<T>, M3<T>, M3<T>, M3<T>, M3<T>, V3<T>) {
    let (phi, psi, vth, alpha) = (q[0], q[1], q[2], q[6]);
    let pm2 = [zero::<T>(), zero::<T>(), T::cst(-p.h0)];
    let r21 = mm(&ry(psi), &rx(phi));
    let r_theta = mm(&r21, &rz(vth));
    let pm1 = mv(&r21, &pm2);
    let dpm_dphi = mv(&mm(&ry(psi), &drx(phi)), &pm2);
    let dpm_dpsi = mv(&mm(&dry(psi), &rx(phi)), &pm2);
    let mut P = [[zero::<T>(); 3]; 3];
    let db1_dphi = col(&mm(&mm(&ry(psi), &drx(phi)), &rz(vth)), 0);
    let db1_dpsi = col(&mm(&mm(&dry(psi), &rx(phi)), &rz(vth)), 0);
    let db1_dvth = col(&mm(&r21, &drz(vth)), 0);
    let mut B_bar = [[zero::<T>(); 3]; 3];
    for i in 0..3 {
        P[i][0] = dpm_dphi[i];
        P[i][1] = dpm_dpsi[i];
        // P[i][2] = d p~m^1 / d vartheta = 0
        B_bar[i][0] = db1_dphi[i];
        B_bar[i][1] = db1_dpsi[i];
        B_bar[i][2] = db1_dvth[i];
    }
    (P, B_bar, drz(alpha), rz(alpha), r_theta, pm1)
}

/// The 3 x 7 Jacobian [L I N] of eq. (23) at the payload point x3, with
/// eq. (24) L = R_r (P + B_bar x3), N = B_r (p~m^1 + R_theta^<1> x3).
fn payload_jacobian<T: Num>(p: &Params, q: &[T; 7], x3: f64) -> [[T; 7]; 3] {
    let (P, B_bar, B_r, R_r, r_theta, pm1) = kinematics(p, q);
    let x3 = T::cst(x3);
    let mut pb = [[zero::<T>(); 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            pb[i][j] = P[i][j] + B_bar[i][j] * x3;
        }
    }
    let L = mm(&R_r, &pb);
    let r1 = col(&r_theta, 0);
    let N = mv(
        &B_r,
        &[
            pm1[0] + r1[0] * x3,
            pm1[1] + r1[1] * x3,
            pm1[2] + r1[2] * x3,
        ],
    );
    let mut j = [[zero::<T>(); 7]; 3];
    for i in 0..3 {
        for k in 0..3 {
            j[i][k] = L[i][k];
        }
        j[i][3 + i] = T::cst(1.0);
        j[i][6] = N[i];
    }
    j
}

/// The 3 x 7 Jacobian [0 I H] of eq. (25) at the cart point x1, with
/// eq. (28) H = B_r^<1> x1.
fn cart_jacobian<T: Num>(q: &[T; 7], x1: f64) -> [[T; 7]; 3] {
    let B_r = drz(q[6]);
    let mut j = [[zero::<T>(); 7]; 3];
    for i in 0..3 {
        j[i][3 + i] = T::cst(1.0);
        j[i][6] = B_r[i][0] * T::cst(x1);
    }
    j
}

/// J^T J, the integrand of eqs. (30) and (32).
fn jtj<T: Num>(j: &[[T; 7]; 3]) -> [[T; 7]; 7] {
    let mut r = [[zero::<T>(); 7]; 7];
    for a in 0..7 {
        for b in 0..7 {
            r[a][b] = j[0][a] * j[0][b] + j[1][a] * j[1][b] + j[2][a] * j[2][b];
        }
    }
    r
}

/// rho a times the integral over [-l/2, l/2] of a matrix that is a
/// polynomial of degree 2 in the integration variable (Simpson's rule,
/// exact for it).
fn integrate_rod<T: Num>(rho_a: f64, l: f64, f: impl Fn(f64) -> [[T; 7]; 7]) -> [[T; 7]; 7] {
    let (fa, fm, fb) = (f(-0.5 * l), f(0.0), f(0.5 * l));
    let w = T::cst(rho_a * l / 6.0);
    let mut r = [[zero::<T>(); 7]; 7];
    for a in 0..7 {
        for b in 0..7 {
            r[a][b] = w * (fa[a][b] + T::cst(4.0) * fm[a][b] + fb[a][b]);
        }
    }
    r
}

/// Eq. (30): M1 = rho_p a_p int_{-l_p/2}^{l_p/2} [[L^T L, L^T, L^T N], [L, I, N],
/// [N^T L, N^T, N^T N]] dx3, rho_p a_p = m1 / l_p.
fn m1_generic<T: Num>(p: &Params, q: &[T; 7]) -> [[T; 7]; 7] {
    integrate_rod(p.m1 / p.l_p, p.l_p, |x3| jtj(&payload_jacobian(p, q, x3)))
}

/// Eq. (32): M2 = rho_c a_c int_{-l_c/2}^{l_c/2} [[0, 0, 0], [0, I, H], [0, H^T, H^T H]] dx1,
/// rho_c a_c = m2 / l_c.
fn m2_generic<T: Num>(p: &Params, q: &[T; 7]) -> [[T; 7]; 7] {
    integrate_rod(p.m2 / p.l_c, p.l_c, |x1| jtj(&cart_jacobian(q, x1)))
}

fn mass_matrix_generic<T: Num>(p: &Params, q: &[T; 7]) -> [[T; 7]; 7] {
    let (a, b) = (m1_generic(p, q), m2_generic(p, q));
    let mut r = [[zero::<T>(); 7]; 7];
    for i in 0..7 {
        for j in 0..7 {
            r[i][j] = a[i][j] + b[i][j];
        }
    }
    r
}

/// Eq. (37): M(q) = M1 + M2 (eqs. 30, 32).
pub fn mass_matrix(p: &Params, q: &[f64; 7]) -> [[f64; 7]; 7] {
    mass_matrix_generic(p, q)
}

/// Eq. (30) alone: M1(q), the payload's part of M.
pub fn mass_matrix_payload(p: &Params, q: &[f64; 7]) -> [[f64; 7]; 7] {
    m1_generic(p, q)
}

/// Eq. (32) alone: M2(q), the cart's part of M.
pub fn mass_matrix_cart(p: &Params, q: &[f64; 7]) -> [[f64; 7]; 7] {
    m2_generic(p, q)
}

fn seeded(q: &[f64; 7], k: usize) -> [Dual; 7] {
    let mut d = [Dual { v: 0.0, d: 0.0 }; 7];
    for i in 0..7 {
        d[i] = Dual {
            v: q[i],
            d: if i == k { 1.0 } else { 0.0 },
        };
    }
    d
}

/// dM/dq_k of eq. (37) (by dual numbers).
pub fn mass_matrix_partial(p: &Params, q: &[f64; 7], k: usize) -> [[f64; 7]; 7] {
    let m = mass_matrix_generic(p, &seeded(q, k));
    let mut r = [[0.0; 7]; 7];
    for i in 0..7 {
        for j in 0..7 {
            r[i][j] = m[i][j].d;
        }
    }
    r
}

/// M' = sum_k dM/dq_k q_k' (the first sum of eq. 38).
pub fn mass_matrix_dot(p: &Params, q: &[f64; 7], qd: &[f64; 7]) -> [[f64; 7]; 7] {
    let mut r = [[0.0; 7]; 7];
    for (k, &qd_k) in qd.iter().enumerate() {
        let dm = mass_matrix_partial(p, q, k);
        for i in 0..7 {
            for j in 0..7 {
                r[i][j] += dm[i][j] * qd_k;
            }
        }
    }
    r
}

/// Eq. (38), as printed:
///
/// ```text
/// C_ij = sum_k dM_ij/dq_k q_k' - 1/2 dM_kj/dq_i q_k'
/// ```
///
/// (the sum over k taken over both terms), with M from eq. (37).
pub fn coriolis_matrix_eq38(p: &Params, q: &[f64; 7], qd: &[f64; 7]) -> [[f64; 7]; 7] {
    let dm: Vec<[[f64; 7]; 7]> = (0..7).map(|k| mass_matrix_partial(p, q, k)).collect();
    let mut c = [[0.0; 7]; 7];
    for i in 0..7 {
        for j in 0..7 {
            let mut s = 0.0;
            for k in 0..7 {
                s += dm[k][i][j] * qd[k] - 0.5 * dm[i][k][j] * qd[k];
            }
            c[i][j] = s;
        }
    }
    c
}

/// Eqs. (29), (31), (35): T = 1/2 q'^T (M1 + M2) q'.
pub fn kinetic_energy(p: &Params, q: &[f64; 7], qd: &[f64; 7]) -> f64 {
    let m = mass_matrix(p, q);
    let mut t = 0.0;
    for i in 0..7 {
        for j in 0..7 {
            t += 0.5 * qd[i] * m[i][j] * qd[j];
        }
    }
    t
}

// ---------------------------------------------------------------------------
// Potential energy: eqs. (9)-(17), (33)-(35); G: eqs. (39), (44), (45)
// ---------------------------------------------------------------------------

/// Eqs. (9)-(15): h = 0.5 (h1 + h2) for psi and vartheta, with
///
/// ```text
/// (9)  a = sqrt(h0^2 + b^2)
/// (10) beta = arctan(h0 / b)
/// (11) l1^2 = a^2 + c^2 - 2 a c cos(beta - psi),  l2^2 = a^2 + c^2 - 2 a c cos(beta + psi)
/// (12) c_p = cos(psi) c
/// (13) d^2 = b^2 + c_p^2 - 2 b c_p cos(vartheta)
/// (14) h1 = sqrt(l1^2 - d^2),  h2 = sqrt(l2^2 - d^2)
/// (15) h = 0.5 (h1 + h2)
/// ```
fn cable_height<T: Num>(p: &Params, psi: T, vth: T) -> T {
    let a = (p.h0 * p.h0 + p.b * p.b).sqrt();
    let beta = (p.h0 / p.b).atan();
    let (a_, b_, c_) = (T::cst(a), T::cst(p.b), T::cst(p.c));
    let two = T::cst(2.0);
    let l1_sq = a_ * a_ + c_ * c_ - two * a_ * c_ * (T::cst(beta) - psi).cos();
    let l2_sq = a_ * a_ + c_ * c_ - two * a_ * c_ * (T::cst(beta) + psi).cos();
    let c_p = psi.cos() * c_;
    let d_sq = b_ * b_ + c_p * c_p - two * b_ * c_p * vth.cos();
    let h1 = (l1_sq - d_sq).sqrt();
    let h2 = (l2_sq - d_sq).sqrt();
    T::cst(0.5) * (h1 + h2)
}

/// Eq. (15): h(psi, vartheta), the distance from B to the payload CoG.
pub fn h(p: &Params, psi: f64, vartheta: f64) -> f64 {
    cable_height(p, psi, vartheta)
}

/// Eqs. (33)-(35): V = m1 g e3 (r + R_r p_m^1) + m2 g e3 r, with eqs.
/// (16)-(17) p_m^1 = R_2^1 [0, 0, -h]^T (conversion noise read through: (16)
/// appears as "[0 0 -h]^1").
fn potential_generic<T: Num>(p: &Params, q: &[T; 7]) -> T {
    let (phi, psi, vth, z, alpha) = (q[0], q[1], q[2], q[5], q[6]);
    let h = cable_height(p, psi, vth);
    let pm2 = [zero::<T>(), zero::<T>(), -h];
    let pm1 = mv(&mm(&ry(psi), &rx(phi)), &pm2);
    let rp = mv(&rz(alpha), &pm1);
    T::cst(p.m1 * p.g) * (z + rp[2]) + T::cst(p.m2 * p.g) * z
}

/// Eqs. (33)-(35): the potential energy V(q).
pub fn potential_energy(p: &Params, q: &[f64; 7]) -> f64 {
    potential_generic(p, q)
}

/// Eq. (39): G(q) = (dV/dq)^T with V from eqs. (33)-(35) (by dual numbers).
/// Entries 0..3 are G_u and 3..7 are G_a (eq. 44).
pub fn gravity_vector(p: &Params, q: &[f64; 7]) -> [f64; 7] {
    let mut g = [0.0; 7];
    for (k, g_k) in g.iter_mut().enumerate() {
        *g_k = potential_generic(p, &seeded(q, k)).d;
    }
    g
}

/// Eq. (44): G_u(q_u), the first three entries of eq. (39); the paper
/// states G_u(0) = 0.
pub fn g_u(p: &Params, q: &[f64; 7]) -> [f64; 3] {
    let g = gravity_vector(p, q);
    [g[0], g[1], g[2]]
}

/// Eq. (45), as printed: G_a = [0, 0, g (m1 + m2), 0]^T (constant).
pub fn g_a_eq45(p: &Params) -> [f64; 4] {
    [0.0, 0.0, p.g * (p.m1 + p.m2), 0.0]
}
