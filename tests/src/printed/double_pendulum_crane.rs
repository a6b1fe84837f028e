//! Printed equations of R. Vrabel, "Feedback stabilization of double pendulum:
//! application to the crane systems with time-varying rope length" (2018):
//! the double-pendulum overhead crane with q = [z, l1, theta1, theta2]
//! (trolley position, hoisting rope length, hook angle, payload angle).
//!
//! Transcribed as printed:
//! - Section 2, the equations of motion (L_z), (L_l1), (L_theta1),
//!   (L_theta2), each as its residual `lhs - rhs`, with the inputs
//!   `f = [F_z, F_l1, F_theta1, F_theta2]`,
//! - Section 4, eq. (1) (the hoisting force F_l1 with its Theta_l1), the
//!   limit of F_l1 in Remark 4.1, the Jacobians G_x(0, 0) and G_u(0, 0) and
//!   the rank of the Kalman matrix,
//! - Section 5, the Jacobians G^_x(0, 0) and G^_u(0, 0) and the rank of the
//!   Kalman matrix.
//!
//! The closed forms Delta, G_5..G_8 and G^_5..G^_8 are not transcribed.
//!
//! State x = [x1..x8] = [z, l1, theta1, theta2, z', l1', theta1', theta2'];
//! inputs u = [u1, u2, u3] (Section 4) and u = [u1, u2, u3, u4] (Section 5),
//! with u1 = F_z, u3 = F_theta1, u4 = F_theta2 and F_l1 given by eq. (1).
//! The equilibrium x = 0 has l1 = 0 (hook at the trolley).
//!
//! Nothing here is corrected (see docs/errata.md).
//! The transcribed equations needed no reading through of conversion noise.
//!
//! Argument order everywhere: `q = [z, l1, theta1, theta2]`,
//! `qd = [z', l1', theta1', theta2']`, `qdd = [z'', l1'', theta1'', theta2'']`.
#![allow(non_snake_case)]

/// Parameters as named in the paper (Section 4 data, also used in Section 5).
pub struct Params {
    /// trolley mass M (10^3 kg)
    pub M: f64,
    /// hook mass m_h (10^3 kg)
    pub m_h: f64,
    /// payload mass m_p (10^3 kg)
    pub m_p: f64,
    /// hook moment of inertia about its centre of mass I_h (10^3 kg m^2)
    pub I_h: f64,
    /// payload moment of inertia about its centre of mass I_p (10^3 kg m^2)
    pub I_p: f64,
    /// rope length between hook and payload l_2 (m)
    pub l2: f64,
    /// gravitational acceleration g (m s^-2)
    pub g: f64,
}

impl Params {
    /// The data of Section 4: M = 0.2, m_p = 10, m_h = 0.1 [x 10^3 kg],
    /// I_p = 4, I_h = 0.05 [x 10^3 kg m^2], g = 9.81 m s^-2, l_2 = 2 m,
    /// in the paper's units (masses in 10^3 kg).
    pub fn section4() -> Self {
        Params {
            M: 0.2,
            m_h: 0.1,
            m_p: 10.0,
            I_h: 0.05,
            I_p: 4.0,
            l2: 2.0,
            g: 9.81,
        }
    }

    /// Sigma_m = M + m_h + m_p (defined after G_u(0, 0) in Section 4).
    pub fn sigma_m(&self) -> f64 {
        self.M + self.m_h + self.m_p
    }
}

/// Eq. (L_z), residual lhs - F_z:
///
/// ```text
/// M z'' + m_h z'' + m_p z'' + m_h sin(th1) l1'' + m_p sin(th1) l1''
///   - m_h sin(th1) l1 th1'^2 - m_p sin(th1) l1 th1'^2
///   + m_h cos(th1) l1 th1'' + m_p cos(th1) l1 th1''
///   + 2 m_h cos(th1) l1' th1' + 2 m_p cos(th1) l1' th1'
///   - l2 m_p sin(th2) th2'^2 + l2 m_p cos(th2) th2'' = F_z
/// ```
pub fn eq_lz_residual(
    p: &Params,
    q: &[f64; 4],
    qd: &[f64; 4],
    qdd: &[f64; 4],
    f: &[f64; 4],
) -> f64 {
    let (M, m_h, m_p, l2) = (p.M, p.m_h, p.m_p, p.l2);
    let (l1, th1, th2) = (q[1], q[2], q[3]);
    let (l1d, th1d, th2d) = (qd[1], qd[2], qd[3]);
    let (zdd, l1dd, th1dd, th2dd) = (qdd[0], qdd[1], qdd[2], qdd[3]);
    let (s1, c1, s2, c2) = (th1.sin(), th1.cos(), th2.sin(), th2.cos());
    let lhs = M * zdd + m_h * zdd + m_p * zdd + m_h * s1 * l1dd + m_p * s1 * l1dd
        - m_h * s1 * l1 * th1d * th1d
        - m_p * s1 * l1 * th1d * th1d
        + m_h * c1 * l1 * th1dd
        + m_p * c1 * l1 * th1dd
        + 2.0 * m_h * c1 * l1d * th1d
        + 2.0 * m_p * c1 * l1d * th1d
        - l2 * m_p * s2 * th2d * th2d
        + l2 * m_p * c2 * th2dd;
    lhs - f[0]
}

/// Eq. (L_l1), residual lhs - F_l1:
///
/// ```text
/// m_h l1'' + m_p l1'' + m_h sin(th1) z'' + m_p sin(th1) z''
///   - g m_h cos(th1) - g m_p cos(th1) - m_h l1 th1'^2 - m_p l1 th1'^2
///   - l2 m_p cos(th1 - th2) th2'^2 + l2 m_p sin(th1 - th2) th2'' = F_l1
/// ```
pub fn eq_ll1_residual(
    p: &Params,
    q: &[f64; 4],
    qd: &[f64; 4],
    qdd: &[f64; 4],
    f: &[f64; 4],
) -> f64 {
    let (m_h, m_p, l2, g) = (p.m_h, p.m_p, p.l2, p.g);
    let (l1, th1, th2) = (q[1], q[2], q[3]);
    let (th1d, th2d) = (qd[2], qd[3]);
    let (zdd, l1dd, th2dd) = (qdd[0], qdd[1], qdd[3]);
    let (s1, c1) = (th1.sin(), th1.cos());
    let lhs = m_h * l1dd + m_p * l1dd + m_h * s1 * zdd + m_p * s1 * zdd
        - g * m_h * c1
        - g * m_p * c1
        - m_h * l1 * th1d * th1d
        - m_p * l1 * th1d * th1d
        - l2 * m_p * (th1 - th2).cos() * th2d * th2d
        + l2 * m_p * (th1 - th2).sin() * th2dd;
    lhs - f[1]
}

/// Eq. (L_theta1), residual lhs - F_theta1:
///
/// ```text
/// I_h th1'' + m_h l1^2 th1'' + m_p l1^2 th1'' + m_h cos(th1) l1 z'' + m_p cos(th1) l1 z''
///   + 2 m_h l1 l1' th1' + 2 m_p l1 l1' th1' + g m_h sin(th1) l1 + g m_p sin(th1) l1
///   + l2 m_p l1 sin(th1 - th2) th2'^2 + l2 m_p l1 cos(th1 - th2) th2'' = F_theta1
/// ```
pub fn eq_ltheta1_residual(
    p: &Params,
    q: &[f64; 4],
    qd: &[f64; 4],
    qdd: &[f64; 4],
    f: &[f64; 4],
) -> f64 {
    let (m_h, m_p, I_h, l2, g) = (p.m_h, p.m_p, p.I_h, p.l2, p.g);
    let (l1, th1, th2) = (q[1], q[2], q[3]);
    let (l1d, th1d, th2d) = (qd[1], qd[2], qd[3]);
    let (zdd, th1dd, th2dd) = (qdd[0], qdd[2], qdd[3]);
    let (s1, c1) = (th1.sin(), th1.cos());
    let lhs = I_h * th1dd
        + m_h * l1 * l1 * th1dd
        + m_p * l1 * l1 * th1dd
        + m_h * c1 * l1 * zdd
        + m_p * c1 * l1 * zdd
        + 2.0 * m_h * l1 * l1d * th1d
        + 2.0 * m_p * l1 * l1d * th1d
        + g * m_h * s1 * l1
        + g * m_p * s1 * l1
        + l2 * m_p * l1 * (th1 - th2).sin() * th2d * th2d
        + l2 * m_p * l1 * (th1 - th2).cos() * th2dd;
    lhs - f[2]
}

/// Eq. (L_theta2), residual lhs - F_theta2 (F_theta2 = 0 in Section 4):
///
/// ```text
/// I_p th2'' + l2^2 m_p th2'' + l2 m_p sin(th1 - th2) l1'' + l2 m_p cos(th2) z''
///   + g l2 m_p sin(th2) - l2 m_p l1 sin(th1 - th2) th1'^2
///   + l2 m_p l1 cos(th1 - th2) th1'' + 2 l2 m_p cos(th1 - th2) l1' th1' = F_theta2
/// ```
pub fn eq_ltheta2_residual(
    p: &Params,
    q: &[f64; 4],
    qd: &[f64; 4],
    qdd: &[f64; 4],
    f: &[f64; 4],
) -> f64 {
    let (m_p, I_p, l2, g) = (p.m_p, p.I_p, p.l2, p.g);
    let (l1, th1, th2) = (q[1], q[2], q[3]);
    let (l1d, th1d) = (qd[1], qd[2]);
    let (zdd, l1dd, th1dd, th2dd) = (qdd[0], qdd[1], qdd[2], qdd[3]);
    let lhs = I_p * th2dd
        + l2 * l2 * m_p * th2dd
        + l2 * m_p * (th1 - th2).sin() * l1dd
        + l2 * m_p * th2.cos() * zdd
        + g * l2 * m_p * th2.sin()
        - l2 * m_p * l1 * (th1 - th2).sin() * th1d * th1d
        + l2 * m_p * l1 * (th1 - th2).cos() * th1dd
        + 2.0 * l2 * m_p * (th1 - th2).cos() * l1d * th1d;
    lhs - f[3]
}

/// The four residuals `[(L_z), (L_l1), (L_theta1), (L_theta2)]`.
pub fn residuals(
    p: &Params,
    q: &[f64; 4],
    qd: &[f64; 4],
    qdd: &[f64; 4],
    f: &[f64; 4],
) -> [f64; 4] {
    [
        eq_lz_residual(p, q, qd, qdd, f),
        eq_ll1_residual(p, q, qd, qdd, f),
        eq_ltheta1_residual(p, q, qd, qdd, f),
        eq_ltheta2_residual(p, q, qd, qdd, f),
    ]
}

/// Theta_l1 of eq. (1), with x4 = theta2:
///
/// ```text
/// Theta_l1 = I_h (2 I_p m_h + 2 I_p m_p + 2 I_p M + l2^2 m_p^2 + 2 l2^2 m_h m_p
///                 - l2^2 m_p^2 cos(2 x4) + 2 M l2^2 m_p)
/// ```
pub fn theta_l1(p: &Params, x: &[f64; 8]) -> f64 {
    let (M, m_h, m_p, I_h, I_p, l2) = (p.M, p.m_h, p.m_p, p.I_h, p.I_p, p.l2);
    let x4 = x[3];
    let l22 = l2 * l2;
    I_h * (2.0 * I_p * m_h
        + 2.0 * I_p * m_p
        + 2.0 * I_p * M
        + l22 * m_p * m_p
        + 2.0 * l22 * m_h * m_p
        - l22 * m_p * m_p * (2.0 * x4).cos()
        + 2.0 * M * l22 * m_p)
}

/// Eq. (1): the hoisting force F_l1 as a function of the state and of the
/// new input u2 (x3 = theta1, x4 = theta2):
///
/// ```text
/// F_l1 = -1/Theta_l1 [ 2 I_h I_p g m_h^2 cos(x3) - u2 + 2 I_h I_p g m_p^2 cos(x3)
///          + I_h M g l2^2 m_p^2 cos(x3 - 2 x4) + 4 I_h I_p g m_h m_p cos(x3)
///          + I_h M g l2^2 m_p^2 cos(x3) + 2 I_h I_p M g m_h cos(x3)
///          + 2 I_h I_p M g m_p cos(x3) + 2 I_h g l2^2 m_h m_p^2 cos(x3)
///          + 2 I_h g l2^2 m_h^2 m_p cos(x3) + 2 I_h M g l2^2 m_h m_p cos(x3) ]
/// ```
pub fn f_l1_eq1(p: &Params, x: &[f64; 8], u2: f64) -> f64 {
    let (M, m_h, m_p, I_h, I_p, l2, g) = (p.M, p.m_h, p.m_p, p.I_h, p.I_p, p.l2, p.g);
    let (x3, x4) = (x[2], x[3]);
    let l22 = l2 * l2;
    let c3 = x3.cos();
    let bracket = 2.0 * I_h * I_p * g * m_h * m_h * c3 - u2
        + 2.0 * I_h * I_p * g * m_p * m_p * c3
        + I_h * M * g * l22 * m_p * m_p * (x3 - 2.0 * x4).cos()
        + 4.0 * I_h * I_p * g * m_h * m_p * c3
        + I_h * M * g * l22 * m_p * m_p * c3
        + 2.0 * I_h * I_p * M * g * m_h * c3
        + 2.0 * I_h * I_p * M * g * m_p * c3
        + 2.0 * I_h * g * l22 * m_h * m_p * m_p * c3
        + 2.0 * I_h * g * l22 * m_h * m_h * m_p * c3
        + 2.0 * I_h * M * g * l22 * m_h * m_p * c3;
    -bracket / theta_l1(p, x)
}

/// Remark 4.1: the limit of F_l1 for x = 0, u2 = 0, first as the printed
/// quotient
///
/// ```text
/// -g (2 I_p (m_h + m_p)(M + m_h + m_p) + 2 l2^2 m_p (M + m_h)(m_h + m_p))
///   / (2 I_p (M + m_h + m_p) + 2 l2^2 m_p (M + m_h))
/// ```
///
/// and then as the printed simplification -g (m_h + m_p); returns both.
pub fn f_l1_limit_remark41(p: &Params) -> [f64; 2] {
    let (M, m_h, m_p, I_p, l2, g) = (p.M, p.m_h, p.m_p, p.I_p, p.l2, p.g);
    let l22 = l2 * l2;
    let quotient = -g
        * (2.0 * I_p * (m_h + m_p) * (M + m_h + m_p) + 2.0 * l22 * m_p * (M + m_h) * (m_h + m_p))
        / (2.0 * I_p * (M + m_h + m_p) + 2.0 * l22 * m_p * (M + m_h));
    [quotient, -g * (m_h + m_p)]
}

/// The denominator I_p Sigma_m + l2^2 m_h m_p + M l2^2 m_p shared by the
/// entries of G_x(0, 0), G_u(0, 0) (Section 4) and G^_x, G^_u (Section 5).
fn den(p: &Params) -> f64 {
    p.I_p * p.sigma_m() + p.l2 * p.l2 * p.m_h * p.m_p + p.M * p.l2 * p.l2 * p.m_p
}

/// Section 4: A = G_x(0, 0), 8 x 8, as printed. The nonzero entries are the
/// identity block (rows 1-4, columns 5-8) and
///
/// ```text
/// (5, 4) =  g l2^2 m_p^2   / (I_p Sigma_m + l2^2 m_h m_p + M l2^2 m_p)
/// (8, 4) = -g l2 m_p Sigma_m / (I_p Sigma_m + l2^2 m_h m_p + M l2^2 m_p)
/// ```
///
/// (1-based (row, column) as in the paper).
pub fn gx_section4(p: &Params) -> [[f64; 8]; 8] {
    let mut a = [[0.0; 8]; 8];
    for i in 0..4 {
        a[i][i + 4] = 1.0;
    }
    let d = den(p);
    a[4][3] = p.g * p.l2 * p.l2 * p.m_p * p.m_p / d;
    a[7][3] = -p.g * p.l2 * p.m_p * p.sigma_m() / d;
    a
}

/// Section 4: B = G_u(0, 0), 8 x 3 (u = [u1, u2, u3]), as printed. The
/// nonzero entries (1-based) are
///
/// ```text
/// (5, 1) = (m_p l2^2 + I_p) / D
/// (6, 2) = 1 / (2 I_h (m_h + m_p) D)
/// (7, 3) = 1 / I_h
/// (8, 1) = -l2 m_p / D
/// ```
///
/// with D = I_p Sigma_m + l2^2 m_h m_p + M l2^2 m_p.
pub fn gu_section4(p: &Params) -> [[f64; 3]; 8] {
    let mut b = [[0.0; 3]; 8];
    let d = den(p);
    b[4][0] = (p.m_p * p.l2 * p.l2 + p.I_p) / d;
    b[5][1] = 1.0 / (2.0 * p.I_h * (p.m_h + p.m_p) * d);
    b[6][2] = 1.0 / p.I_h;
    b[7][0] = -p.l2 * p.m_p / d;
    b
}

/// Section 4: rank(B, AB, A^2 B, ..., A^7 B) as printed.
pub const RANK_SECTION4: usize = 8;

/// Section 5: A^ = G^_x(0, 0), 8 x 8, as printed; the same matrix as
/// [`gx_section4`]:
///
/// ```text
/// (5, 4) =  g l2^2 m_p^2   / (I_p Sigma_m + l2^2 m_h m_p + M l2^2 m_p)
/// (8, 4) = -g l2 m_p Sigma_m / (I_p Sigma_m + l2^2 m_h m_p + M l2^2 m_p)
/// ```
pub fn gx_section5(p: &Params) -> [[f64; 8]; 8] {
    let mut a = [[0.0; 8]; 8];
    for i in 0..4 {
        a[i][i + 4] = 1.0;
    }
    let d = den(p);
    a[4][3] = p.g * p.l2 * p.l2 * p.m_p * p.m_p / d;
    a[7][3] = -p.g * p.l2 * p.m_p * p.sigma_m() / d;
    a
}

/// Section 5: B^ = G^_u(0, 0), 8 x 4 (u = [u1, u2, u3, u4]), as printed.
/// The nonzero entries (1-based) are
///
/// ```text
/// (5, 1) = (m_p l2^2 + I_p) / D      (5, 4) = -l2 m_p / D
/// (6, 2) = 1 / (2 I_h (m_h + m_p) D)
/// (7, 3) = 1 / I_h
/// (8, 1) = -l2 m_p / D               (8, 4) = Sigma_m / D
/// ```
///
/// with D = I_p Sigma_m + l2^2 m_h m_p + M l2^2 m_p.
pub fn gu_section5(p: &Params) -> [[f64; 4]; 8] {
    let mut b = [[0.0; 4]; 8];
    let d = den(p);
    b[4][0] = (p.m_p * p.l2 * p.l2 + p.I_p) / d;
    b[4][3] = -p.l2 * p.m_p / d;
    b[5][1] = 1.0 / (2.0 * p.I_h * (p.m_h + p.m_p) * d);
    b[6][2] = 1.0 / p.I_h;
    b[7][0] = -p.l2 * p.m_p / d;
    b[7][3] = p.sigma_m() / d;
    b
}

/// Section 5: rank(B^, A^ B^, ..., A^7 B^) as printed.
pub const RANK_SECTION5: usize = 8;
