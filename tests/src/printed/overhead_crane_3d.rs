//! Printed equations of Laus, Moreno, de Pieri and Castelan, "Passivity based
//! control of a 3D overhead crane": the 3D overhead crane with
//! q = [x, y, alpha, beta] (trolley x, bridge y, cable angles alpha and beta).
//!
//! Transcribed as printed:
//! - eqs. (2)-(6): kinetic energy T = T1 + T2 + T3 + T4,
//! - eq. (7): potential energy U,
//! - eqs. (16), (17), (18): M(q), C(q, q'), G(q) of eq. (15)
//!   tau = M(q) q'' + C(q, q') q' + G(q), with tau = [F_x, F_y, 0, 0] (eq. 9),
//! - eq. (38) and the lines after it: p11, p12, p22 and w1, w2 of eq. (37)
//!   r'' = (P F + W) / det(M(q)), r = [x, y] (eq. 31), F = [F_x, F_y] (eq. 35).
//!
//! Nothing here is corrected: where the printed text is wrong the function
//! returns what is printed and its doc says so (see
//! docs/errata.md). Only evident text-conversion noise is
//! read through, and each such place is named in a comment.
//!
//! Argument order everywhere: `q = [x, y, alpha, beta]`,
//! `qd = [x', y', alpha', beta']`.

/// Parameters as named in the paper (Table 1).
#[allow(non_snake_case)]
pub struct Params {
    /// cable length R (m)
    pub R: f64,
    /// trolley mass m_t (kg)
    pub m_t: f64,
    /// bridge mass m_b (kg)
    pub m_b: f64,
    /// payload mass m_p (kg)
    pub m_p: f64,
    /// payload moment of inertia I_p (kg m^2)
    pub I_p: f64,
    /// acceleration due to gravity g (m/s^2)
    pub g: f64,
}

impl Params {
    /// The plant values of Table 1: R = 2.5 m, m_b = 190 kg, m_t = 23 kg,
    /// m_p = 160 kg, I_p = 1.5 kg m^2, g = 9.81 m/s^2.
    pub fn table1() -> Self {
        Params {
            R: 2.5,
            m_t: 23.0,
            m_b: 190.0,
            m_p: 160.0,
            I_p: 1.5,
            g: 9.81,
        }
    }
}

/// Eqs. (3)-(6), the four terms of eq. (2), as `[T1, T2, T3, T4]`.
///
/// - (3) T1 = m_b/2 y'^2
/// - (4) T2 = m_t/2 (x'^2 + y'^2)
/// - (5) T3 = m_p/2 (alpha'^2 R^2 cos^2 beta + 2 cos alpha alpha' R x' cos beta
///   + beta'^2 R^2 - 2 sin alpha sin beta beta' R x' + 2 beta' R y' cos beta
///   + x'^2 + y'^2)
/// - (6) T4 = I_p/2 alpha'^2 + I_p/2 beta'^2
///
/// Conversion noise read through: in (5) the prefactor appears as "\pi s_p"
/// (read m_p; the text also repeats (5) a second time with I_p in front,
/// which is a duplicate and is ignored), and three of the beta' in (5) have
/// lost their dots ("beta^2 R^2", "beta R x'", "beta R y'"; read beta'). In
/// (6) "1p" is I_p. The label of (4) appears as "\mathcal{I}_2" (read T2).
pub fn kinetic_energy_terms(p: &Params, q: &[f64; 4], qd: &[f64; 4]) -> [f64; 4] {
    let (r, m_t, m_b, m_p, i_p) = (p.R, p.m_t, p.m_b, p.m_p, p.I_p);
    let (alpha, beta) = (q[2], q[3]);
    let (xd, yd, ad, bd) = (qd[0], qd[1], qd[2], qd[3]);
    let (sa, ca, sb, cb) = (alpha.sin(), alpha.cos(), beta.sin(), beta.cos());

    // (3)
    let t1 = m_b / 2.0 * yd * yd;
    // (4)
    let t2 = m_t / 2.0 * (xd * xd + yd * yd);
    // (5)
    let t3 = m_p / 2.0
        * (ad * ad * r * r * cb * cb + 2.0 * ca * ad * r * xd * cb + bd * bd * r * r
            - 2.0 * sa * sb * bd * r * xd
            + 2.0 * bd * r * yd * cb
            + xd * xd
            + yd * yd);
    // (6)
    let t4 = i_p / 2.0 * ad * ad + i_p / 2.0 * bd * bd;
    [t1, t2, t3, t4]
}

/// Eq. (2): T = T1 + T2 + T3 + T4, with T1..T4 from eqs. (3)-(6) (see
/// [`kinetic_energy_terms`], which also lists the conversion noise read
/// through: "\pi s_p" is m_p, "1p" is I_p, undotted beta in (5) is beta').
pub fn kinetic_energy(p: &Params, q: &[f64; 4], qd: &[f64; 4]) -> f64 {
    kinetic_energy_terms(p, q, qd).iter().sum()
}

/// Eq. (7): U = R g m_p (1 - cos alpha cos beta).
pub fn potential_energy(p: &Params, q: &[f64; 4]) -> f64 {
    let (alpha, beta) = (q[2], q[3]);
    p.R * p.g * p.m_p * (1.0 - alpha.cos() * beta.cos())
}

/// Eq. (16): the mass matrix M(q).
///
/// ```text
/// ( m_t + m_p             0                  R m_p cos a cos b       -R m_p sin a sin b )
/// ( 0                     m_t + m_p + m_b    0                        R m_p cos b       )
/// ( R m_p cos a cos b     0                  m_p R^2 cos^2 b + I_p    0                 )
/// ( -R m_p sin a sin b    R m_p cos b        0                        m_p R^2 + I_p     )
/// ```
pub fn mass_matrix(p: &Params, q: &[f64; 4]) -> [[f64; 4]; 4] {
    let (r, m_t, m_b, m_p, i_p) = (p.R, p.m_t, p.m_b, p.m_p, p.I_p);
    let (alpha, beta) = (q[2], q[3]);
    let (sa, ca, sb, cb) = (alpha.sin(), alpha.cos(), beta.sin(), beta.cos());
    [
        [m_t + m_p, 0.0, r * m_p * ca * cb, -r * m_p * sa * sb],
        [0.0, m_t + m_p + m_b, 0.0, r * m_p * cb],
        [r * m_p * ca * cb, 0.0, m_p * r * r * cb * cb + i_p, 0.0],
        [-r * m_p * sa * sb, r * m_p * cb, 0.0, m_p * r * r + i_p],
    ]
}

/// Eq. (17): the matrix C(q, q') (a = alpha, b = beta).
///
/// ```text
/// ( 0  0  -R m_p cos b sin a a' - R m_p cos a sin b b'   -R m_p cos a sin b a' - R m_p cos b sin a b' )
/// ( 0  0   0                                             -R m_p sin b b'                               )
/// ( 0  0  -R^2 m_p cos b sin b b'                        -R^2 m_p cos b sin b a'                       )
/// ( 0  0   R^2 m_p cos b sin b a'                         0                                            )
/// ```
pub fn coriolis_matrix(p: &Params, q: &[f64; 4], qd: &[f64; 4]) -> [[f64; 4]; 4] {
    let (r, m_p) = (p.R, p.m_p);
    let (alpha, beta) = (q[2], q[3]);
    let (ad, bd) = (qd[2], qd[3]);
    let (sa, ca, sb, cb) = (alpha.sin(), alpha.cos(), beta.sin(), beta.cos());
    [
        [
            0.0,
            0.0,
            -r * m_p * cb * sa * ad - r * m_p * ca * sb * bd,
            -r * m_p * ca * sb * ad - r * m_p * cb * sa * bd,
        ],
        [0.0, 0.0, 0.0, -r * m_p * sb * bd],
        [
            0.0,
            0.0,
            -r * r * m_p * cb * sb * bd,
            -r * r * m_p * cb * sb * ad,
        ],
        [0.0, 0.0, r * r * m_p * cb * sb * ad, 0.0],
    ]
}

/// Eq. (18): G(q) = [0, 0, R g m_p sin alpha cos beta, R g m_p cos alpha sin beta].
pub fn gravity_vector(p: &Params, q: &[f64; 4]) -> [f64; 4] {
    let (alpha, beta) = (q[2], q[3]);
    let k = p.R * p.g * p.m_p;
    [
        0.0,
        0.0,
        k * alpha.sin() * beta.cos(),
        k * alpha.cos() * beta.sin(),
    ]
}

/// det(M(q)) as used in eqs. (37), (42)-(45): the paper prints no closed
/// form, it is the determinant of the 4x4 matrix of eq. (16). Computed here
/// from [`mass_matrix`] by cofactor expansion.
pub fn det_mass_matrix(p: &Params, q: &[f64; 4]) -> f64 {
    det4(&mass_matrix(p, q))
}

/// Eq. (38) and the lines after it: P = [[p11, p12], [p12, p22]] (p21 = p12).
///
/// ```text
/// p11 = (m_p R^2 cos^2 b + I_p) (m_p (m_p sin^2 b + m_t + m_b) R^2 + I_p (m_t + m_p + m_b))
/// p12 = -R^2 m_p^2 cos b sin a sin b (m_p R^2 cos^2 b + I_p)
/// p21 = p12
/// p22 = I_p^2 (m_t + m_p) + R^4 m_p^3 cos^4 b sin^2 a + I_p R^2 m_p^2 cos^2 a
///       + I_p R^2 m_t m_p + R^2 m_p cos^2 b (m_t m_p R^2 + I_p (2 m_p sin^2 a + m_t))
/// ```
///
/// Conversion noise read through: p22 ends in one closing parenthesis too
/// many; the only meaningful reading is the one above.
pub fn p_matrix(p: &Params, q: &[f64; 4]) -> [[f64; 2]; 2] {
    let (r, m_t, m_b, m_p, i_p) = (p.R, p.m_t, p.m_b, p.m_p, p.I_p);
    let (alpha, beta) = (q[2], q[3]);
    let (sa, ca, sb, cb) = (alpha.sin(), alpha.cos(), beta.sin(), beta.cos());
    let r2 = r * r;

    let p11 = (m_p * r2 * cb * cb + i_p)
        * (m_p * (m_p * sb * sb + m_t + m_b) * r2 + i_p * (m_t + m_p + m_b));
    let p12 = -r2 * m_p * m_p * cb * sa * sb * (m_p * r2 * cb * cb + i_p);
    let p22 = i_p * i_p * (m_t + m_p)
        + r2 * r2 * m_p.powi(3) * cb.powi(4) * sa * sa
        + i_p * r2 * m_p * m_p * ca * ca
        + i_p * r2 * m_t * m_p
        + r2 * m_p * cb * cb * (m_t * m_p * r2 + i_p * (2.0 * m_p * sa * sa + m_t));
    [[p11, p12], [p12, p22]]
}

/// Eq. (38) and the lines after it: W = [w1, w2], as printed (a = alpha,
/// b = beta).
///
/// ```text
/// w1 = R^5 m_p^3 (m_t + m_b) sin a cos^3 b sin^2 b a'^2
///    + I_p R^3 m_p^2 (m_t + m_b) sin a cos b sin^2 b a'^2
///    - R^3 m_p^2 (m_p (m_t + m_b) R^2 + I_p (m_t + m_p + m_b)) sin a cos^3 b (a'^2 + b'^2)
///    - I_p R m_p (m_p (m_t + m_b) R^2 + I_p (m_t + m_p + m_b))
///          (sin a cos b (a'^2 + b'^2) + 2 cos a sin b a' b')
///    + I_p R^2 m_p^2 g (m_t + m_b + m_b) sin a cos a (sin^2 b - cos^2 b)
///    - R^4 m_p^3 g (m_t + m_b) sin a cos a cos^4 b
///    - 2 I_p R^3 m_p^3 cos a sin^3 b a' b'
///
/// w2 = sin b [ I_p R^3 m_p^3 ((cos a cos b a' + sin a sin b b')^2 - b'^2 - 2 (cos a cos b a')^2)
///            - I_p R^3 m_p^2 m_t cos^2 b (a'^2 + b'^2)
///            - R^5 m_t m_p^3 cos^2 b (cos^2 b a'^2 + b'^2)
///            - I_p R^3 m_p^2 m_t cos^2 b (a'^2 + b'^2)
///            - R^5 m_t m_p^3 g cos a cos^3 b
///            - I_p R^3 m_p^2 (m_t + m_p) cos a cos b
///            - R^4 m_t m_p^3 g cos a cos^3 b
///            - I_p R m_p (m_t m_p R^2 + I_p (m_t + m_p)) b'^2 ]
/// ```
///
/// Known to disagree with eq. (19) (see the errata draft): both w1 and w2
/// have the opposite overall sign to the W that makes eq. (37) true; in w1
/// "(m_t + m_b + m_b)" should be (m_t + m_p + m_b); in w2 the term
/// -I_p R^3 m_p^2 m_t cos^2 b (a'^2 + b'^2) appears twice, the term
/// -R^5 m_t m_p^3 g cos a cos^3 b should not be there, and
/// -I_p R^3 m_p^2 (m_t + m_p) cos a cos b should be
/// -I_p R^2 m_p^2 g (m_t + m_p) cos a cos b. All of that is kept here.
pub fn w_vector(p: &Params, q: &[f64; 4], qd: &[f64; 4]) -> [f64; 2] {
    let (r, m_t, m_b, m_p, i_p, g) = (p.R, p.m_t, p.m_b, p.m_p, p.I_p, p.g);
    let (alpha, beta) = (q[2], q[3]);
    let (ad, bd) = (qd[2], qd[3]);
    let (sa, ca, sb, cb) = (alpha.sin(), alpha.cos(), beta.sin(), beta.cos());
    let (r2, r3, r4, r5) = (r * r, r.powi(3), r.powi(4), r.powi(5));
    let (mp2, mp3) = (m_p * m_p, m_p.powi(3));
    let (ad2, bd2) = (ad * ad, bd * bd);

    let w1 = r5 * mp3 * (m_t + m_b) * sa * cb.powi(3) * sb * sb * ad2
        + i_p * r3 * mp2 * (m_t + m_b) * sa * cb * sb * sb * ad2
        - r3 * mp2 * (m_p * (m_t + m_b) * r2 + i_p * (m_t + m_p + m_b))
            * sa
            * cb.powi(3)
            * (ad2 + bd2)
        - i_p * r * m_p * (m_p * (m_t + m_b) * r2 + i_p * (m_t + m_p + m_b))
            * (sa * cb * (ad2 + bd2) + 2.0 * ca * sb * ad * bd)
        // printed "(m_t + m_b + m_b)"
        + i_p * r2 * mp2 * g * (m_t + m_b + m_b) * sa * ca * (sb * sb - cb * cb)
        - r4 * mp3 * g * (m_t + m_b) * sa * ca * cb.powi(4)
        - 2.0 * i_p * r3 * mp3 * ca * sb.powi(3) * ad * bd;

    let w2 = sb
        * (i_p * r3 * mp3
            * ((ca * cb * ad + sa * sb * bd).powi(2) - bd2 - 2.0 * (ca * cb * ad).powi(2))
            - i_p * r3 * mp2 * m_t * cb * cb * (ad2 + bd2)
            - r5 * m_t * mp3 * cb * cb * (cb * cb * ad2 + bd2)
            // printed a second time
            - i_p * r3 * mp2 * m_t * cb * cb * (ad2 + bd2)
            - r5 * m_t * mp3 * g * ca * cb.powi(3)
            // printed with R^3 and without g
            - i_p * r3 * mp2 * (m_t + m_p) * ca * cb
            - r4 * m_t * mp3 * g * ca * cb.powi(3)
            - i_p * r * m_p * (m_t * m_p * r2 + i_p * (m_t + m_p)) * bd2);

    [w1, w2]
}

/// Eq. (37): r'' = (P F + W) / det(M(q)) with P from [`p_matrix`], W from
/// [`w_vector`] (both as printed) and det(M) from [`det_mass_matrix`];
/// `f = [F_x, F_y]`. Returns the printed [x'', y''].
pub fn eq37_r_ddot(p: &Params, q: &[f64; 4], qd: &[f64; 4], f: &[f64; 2]) -> [f64; 2] {
    let pm = p_matrix(p, q);
    let w = w_vector(p, q, qd);
    let det = det_mass_matrix(p, q);
    [
        (pm[0][0] * f[0] + pm[0][1] * f[1] + w[0]) / det,
        (pm[1][0] * f[0] + pm[1][1] * f[1] + w[1]) / det,
    ]
}

/// Determinant of a 4x4 matrix by expansion along the first row.
fn det4(a: &[[f64; 4]; 4]) -> f64 {
    let det3 = |rows: [usize; 3], cols: [usize; 3]| -> f64 {
        let m = |i: usize, j: usize| a[rows[i]][cols[j]];
        m(0, 0) * (m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1))
            - m(0, 1) * (m(1, 0) * m(2, 2) - m(1, 2) * m(2, 0))
            + m(0, 2) * (m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0))
    };
    let rows = [1, 2, 3];
    a[0][0] * det3(rows, [1, 2, 3]) - a[0][1] * det3(rows, [0, 2, 3])
        + a[0][2] * det3(rows, [0, 1, 3])
        - a[0][3] * det3(rows, [0, 1, 2])
}
