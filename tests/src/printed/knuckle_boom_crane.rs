//! Printed equations of M. Ambrosino and E. Garone, "Modelling and Control of a
//! Knuckle Boom Crane" (preprint accepted to the International Journal of
//! Control, 2021), section 2 and Appendix A: the knuckle boom crane with
//! q = [alpha, beta, gamma, d, theta1, theta2] (slew, boom luff, jib luff, rope
//! length, tangential and radial payload swing).
//!
//! Transcribed as printed:
//! - eq. (2): kinetic energy T,
//! - eq. (3): potential energy U,
//! - the auxiliary variables A1..A5 after Table 1,
//! - eqs. (5)-(10): the equations of motion, each as its residual lhs - rhs,
//!   with rhs = zeta = [u1, u2, u3, u4, 0, 0] (eq. 4),
//! - eqs. (12)-(14) with Appendix A: the entries m_ij, c_ij, g_i of
//!   M(q) q'' + C(q, q') q' + g(q) = [I; 0] u (eq. 11).
//!
//! Nothing here is corrected. Where the printed text is wrong, the function
//! returns what is printed (see docs/errata.md). Only
//! evident text-conversion noise is read through: symbols that mean nothing as
//! printed, such as a double dot over a sine or cosine, or `A_d`. Each such
//! place is named in a comment. Terms that make sense as printed (even if
//! dimensionally wrong) are kept as printed.
//!
//! Two conventions of the printed text are read as they are meant:
//! - A display line that ends in `-` and a next line that starts with `-` is
//!   one minus (and `+` / `+` is one plus). The operator is repeated at the
//!   line break.
//! - `S_x` is sin(x), `C_x` is cos(x), `S_{2x}` is sin(2x), `S_{beta-gamma}`
//!   is sin(beta - gamma), and `C_{beta-gamma}` is cos(beta - gamma).
//!
//! Argument order everywhere: `q = [alpha, beta, gamma, d, theta1, theta2]`,
//! `qd` its time derivative, `qdd` the second derivative, and
//! `u = [u1, u2, u3, u4]`.
//!
//! Every expression is plain arithmetic on the locals that `Locals` defines,
//! so the expressions can also be read by a symbolic tool.

/// Parameters as named in the paper's equations (Table 1 writes them in lower
/// case: m_b, m_j, l_b, l_j, I_b, I_j).
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug)]
pub struct Params {
    /// boom mass m_B (kg)
    pub m_B: f64,
    /// jib mass m_J (kg)
    pub m_J: f64,
    /// payload mass m (kg)
    pub m: f64,
    /// boom length l_B (m)
    pub l_B: f64,
    /// jib length l_J (m)
    pub l_J: f64,
    /// tower moment of inertia I_tot (kg m^2)
    pub I_tot: f64,
    /// boom moment of inertia I_B (kg m^2)
    pub I_B: f64,
    /// jib moment of inertia I_J (kg m^2)
    pub I_J: f64,
    /// acceleration due to gravity g (m/s^2)
    pub g: f64,
}

impl Params {
    /// Table 2: m_b = 300 kg, m_j = 250 kg, m = 100 kg, l_b = 2 m,
    /// l_j = 2.3 m.
    ///
    /// Table 2 gives no inertias and no g. These are the assumed values of
    /// models/knuckle_boom_crane.toml: I_tot = 250 kg m^2 (the value in
    /// the authors' released simulator), I_B = m_B l_B^2 / 12 = 100 kg m^2,
    /// I_J = m_J l_J^2 / 12 = 110.21 kg m^2 (uniform slender beams), and
    /// g = 9.81 m/s^2.
    pub fn table2() -> Self {
        Params {
            m_B: 300.0,
            m_J: 250.0,
            m: 100.0,
            l_B: 2.0,
            l_J: 2.3,
            I_tot: 250.0,
            I_B: 100.0,
            I_J: 110.21,
            g: 9.81,
        }
    }
}

/// The auxiliary variables A1..A5 defined after Table 1.
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug)]
pub struct Aux {
    pub A1: f64,
    pub A2: f64,
    pub A3: f64,
    pub A4: f64,
    pub A5: f64,
}

/// The auxiliary variables as printed after Table 1:
///
/// ```text
/// A1 = l_B^2 m + (l_B^2 m_B)/4 + l_B^2 m_J
/// A2 = l_J^2 m + (l_J^2 m_J)/4
/// A3 = 2 l_B l_J m + l_B l_J m_J
/// A4 = 2 l_B m
/// A5 = 2 l_J m
/// ```
///
/// Known to disagree (see the errata draft): Appendix A and eqs. (5)-(10)
/// use A4 and A5 as if A4 = l_B m and A5 = l_J m. This function keeps the
/// printed factor 2.
pub fn aux(p: &Params) -> Aux {
    aux_printed(p)
}

/// A1..A5 with A4 = l_B m and A5 = l_J m: how Appendix A and (5)-(10) use them (errata K1).
pub fn aux_as_used(p: &Params) -> Aux {
    Aux {
        A4: p.l_B * p.m,
        A5: p.l_J * p.m,
        ..aux_printed(p)
    }
}

fn aux_printed(p: &Params) -> Aux {
    let (m, m_b, m_j, l_b, l_j) = (p.m, p.m_B, p.m_J, p.l_B, p.l_J);
    let a1 = l_b * l_b * m + (l_b * l_b * m_b) / 4.0 + l_b * l_b * m_j;
    let a2 = l_j * l_j * m + (l_j * l_j * m_j) / 4.0;
    let a3 = 2.0 * l_b * l_j * m + l_b * l_j * m_j;
    let a4 = 2.0 * l_b * m;
    let a5 = 2.0 * l_j * m;
    Aux {
        A1: a1,
        A2: a2,
        A3: a3,
        A4: a4,
        A5: a5,
    }
}

/// Sines and cosines of the coordinates, written as the paper abbreviates them.
struct Trig {
    sa: f64,
    ca: f64,
    sb: f64,
    cb: f64,
    sg: f64,
    cg: f64,
    s1: f64,
    c1: f64,
    s2: f64,
    c2: f64,
    /// S_{2 beta}
    s2b: f64,
    /// S_{2 gamma}
    s2g: f64,
    /// S_{beta - gamma}
    sbmg: f64,
    /// C_{beta - gamma}
    cbmg: f64,
    /// S_{2 theta2}
    s2t2: f64,
}

fn trig(q: &[f64; 6]) -> Trig {
    let (alpha, beta, gamma, theta1, theta2) = (q[0], q[1], q[2], q[4], q[5]);
    Trig {
        sa: alpha.sin(),
        ca: alpha.cos(),
        sb: beta.sin(),
        cb: beta.cos(),
        sg: gamma.sin(),
        cg: gamma.cos(),
        s1: theta1.sin(),
        c1: theta1.cos(),
        s2: theta2.sin(),
        c2: theta2.cos(),
        s2b: (2.0 * beta).sin(),
        s2g: (2.0 * gamma).sin(),
        sbmg: (beta - gamma).sin(),
        cbmg: (beta - gamma).cos(),
        s2t2: (2.0 * theta2).sin(),
    }
}

/// Eq. (2): the kinetic energy T, as printed (a = alpha, b = beta,
/// g = gamma, t1 = theta1, t2 = theta2; `'` is d/dt):
///
/// ```text
/// T = 1/8 (m_B ((l_B Cb Sa a' + l_B Ca Sb b')^2 + (l_B Ca Cb a' - l_B Sa Sb b')^2
///              + l_B^2 Cb^2 b'^2))
///   + 1/2 (m_J ((l_B Cb Sa a' + l_B Ca Sb b' + 1/2 (l_J Cg Sa a') + 1/2 (l_J Ca Sg g'))^2
///              + (l_B Ca Cb a' + 1/2 (l_J Ca Cg a') - l_B Sa Sb b' - 1/2 (l_J Sa Sg g'))^2
///              + (l_B Cb b' + 1/2 (l_J Cg g'))^2))
///   + 1/2 (m ((Ct2 Sa St1 d' - Ca St2 d' + l_B Cb Sa a' + l_B Ca Sb b' + l_J Cg Sa a'
///              + l_J Ca Sg g' - Ca Ct2 t2' d + Sa St2 a' d + Ca Ct2 St1 a' d
///              + Ct1 Ct2 Sa t1' d - Sa St1 St2 t2' d)^2
///            + (l_B Cb b' - Ct1 Ct2 d' + l_J Cg g' + Ct2 St1 t1' d + Ct1 St2 t2' d)^2
///            + (Sa St2 g' + l_B Ca Cb a' + l_J Ca Cg a' - l_B Sa Sb b' - l_J Sa Sg g'
///              + Ca St2 a' d + Ct2 Sa t2' d + Ca Ct2 St1 d' + Ca Ct1 Ct2 t1' d
///              - Ct2 Sa St1 a' d - Ca St1 St2 t2' d)^2))
///   + 1/2 I_tot a'^2 + 1/2 I_B b'^2 + 1/2 I_J g'^2
/// ```
///
/// Known to disagree (see the errata draft): the first term of the third
/// payload bracket is printed `S_alpha S_theta2 gamma'` (rad/s among m/s
/// terms). The payload position gives `S_alpha S_theta2 d'`. It is kept as
/// printed.
pub fn kinetic_energy(p: &Params, q: &[f64; 6], qd: &[f64; 6]) -> f64 {
    let (m, m_b, m_j, l_b, l_j) = (p.m, p.m_B, p.m_J, p.l_B, p.l_J);
    let (i_tot, i_b, i_j) = (p.I_tot, p.I_B, p.I_J);
    let d = q[3];
    let (ad, bd, gd, dd, t1d, t2d) = (qd[0], qd[1], qd[2], qd[3], qd[4], qd[5]);
    let Trig {
        sa,
        ca,
        sb,
        cb,
        sg,
        cg,
        s1,
        c1,
        s2,
        c2,
        ..
    } = trig(q);

    // boom
    let tb1 = l_b * cb * sa * ad + l_b * ca * sb * bd;
    let tb2 = l_b * ca * cb * ad - l_b * sa * sb * bd;
    let t_boom = 1.0 / 8.0 * (m_b * (tb1 * tb1 + tb2 * tb2 + l_b * l_b * cb * cb * bd * bd));

    // jib
    let tj1 = l_b * cb * sa * ad
        + l_b * ca * sb * bd
        + 1.0 / 2.0 * (l_j * cg * sa * ad)
        + 1.0 / 2.0 * (l_j * ca * sg * gd);
    let tj2 = l_b * ca * cb * ad + 1.0 / 2.0 * (l_j * ca * cg * ad)
        - l_b * sa * sb * bd
        - 1.0 / 2.0 * (l_j * sa * sg * gd);
    let tj3 = l_b * cb * bd + 1.0 / 2.0 * (l_j * cg * gd);
    let t_jib = 1.0 / 2.0 * (m_j * (tj1 * tj1 + tj2 * tj2 + tj3 * tj3));

    // payload
    let tp1 = c2 * sa * s1 * dd - ca * s2 * dd
        + l_b * cb * sa * ad
        + l_b * ca * sb * bd
        + l_j * cg * sa * ad
        + l_j * ca * sg * gd
        - ca * c2 * t2d * d
        + sa * s2 * ad * d
        + ca * c2 * s1 * ad * d
        + c1 * c2 * sa * t1d * d
        - sa * s1 * s2 * t2d * d;
    let tp2 = l_b * cb * bd - c1 * c2 * dd + l_j * cg * gd + c2 * s1 * t1d * d + c1 * s2 * t2d * d;
    // printed "S_alpha S_theta2 gamma'" (first term)
    let tp3 = sa * s2 * gd + l_b * ca * cb * ad + l_j * ca * cg * ad
        - l_b * sa * sb * bd
        - l_j * sa * sg * gd
        + ca * s2 * ad * d
        + c2 * sa * t2d * d
        + ca * c2 * s1 * dd
        + ca * c1 * c2 * t1d * d
        - c2 * sa * s1 * ad * d
        - ca * s1 * s2 * t2d * d;
    let t_payload = 1.0 / 2.0 * (m * (tp1 * tp1 + tp2 * tp2 + tp3 * tp3));

    let t_rot = 1.0 / 2.0 * i_tot * ad * ad + 1.0 / 2.0 * i_b * bd * bd + 1.0 / 2.0 * i_j * gd * gd;

    t_boom + t_jib + t_payload + t_rot
}

/// Eq. (3): the potential energy, as printed:
///
/// ```text
/// U = g m (l_B S_beta + l_J S_gamma - C_theta1 C_theta2 d)
///   + g m_J (l_B S_beta + 1/2 l_J S_gamma) + 1/2 g l_B m_B S_beta
/// ```
pub fn potential_energy(p: &Params, q: &[f64; 6]) -> f64 {
    let (m, m_b, m_j, l_b, l_j, g) = (p.m, p.m_B, p.m_J, p.l_B, p.l_J, p.g);
    let d = q[3];
    let Trig { sb, sg, c1, c2, .. } = trig(q);
    g * m * (l_b * sb + l_j * sg - c1 * c2 * d)
        + g * m_j * (l_b * sb + 1.0 / 2.0 * l_j * sg)
        + 1.0 / 2.0 * g * l_b * m_b * sb
}

/// Eq. (12) with the m_ij of Appendix A, as printed, with A1..A5 from [`aux`]
/// (b = beta, g = gamma, t1 = theta1, t2 = theta2):
///
/// ```text
/// m11 = I_tot + d^2 m + A1 Cb^2 + A2 Cg^2 + A3 Cb Cg + 2 A4 d Cb St2 + 2 A5 d Cg St2
///       - d^2 m Ct1^2 Ct2^2
/// m22 = A1 + I_B,  m33 = A2 + I_J,  m44 = m,  m55 = d m Ct2^2,  m66 = d m
/// m12 = m21 = A4 d Ct2 Sb St1,  m13 = m31 = A5 d Ct2 Sg St1
/// m14 = m41 = Ct2 St1 (A4 Cb + A5 Cg)
/// m15 = m51 = d Ct1 Ct2 (A4 Cb + A5 Cg + d m St2)
/// m16 = m61 = -d St1 (d m + A4 Cb St2 + A5 Cg St2)
/// m23 = m32 = 1/2 (A3 C_{b-g})
/// m24 = m42 = -A4 (Sb St2 + Cb Ct1 Ct2)
/// m25 = m52 = A4 d Cb Ct2 St1,  m26 = m62 = -A4 d (Ct2 Sb - Cb Ct1 St2)
/// m34 = m43 = -A5 (Sg St2 + Cg Ct1 Ct2)
/// m35 = m53 = A5 d Cg Ct2 St1,  m36 = m63 = -A5 d (Ct2 Sg - Cg Ct1 St2)
/// m45 = m54 = m46 = m64 = m56 = m65 = 0   (the zeros of eq. 12)
/// ```
///
/// Every entry of (12) is either printed or one of its zeros. The lower
/// triangle follows from the `m_ij = m_ji` that Appendix A prints.
///
/// Known to disagree (see the errata draft): m55 and m66 are printed with
/// d where the derivation gives d^2, and A4, A5 are used as l_B m, l_J m
/// (see [`aux`]).
pub fn mass_matrix(p: &Params, q: &[f64; 6]) -> [[f64; 6]; 6] {
    mass_matrix_with(p, &aux(p), q)
}

/// [`mass_matrix`] with the auxiliary variables `a` in place of the printed ones (for readings such as K1).
pub fn mass_matrix_with(p: &Params, a: &Aux, q: &[f64; 6]) -> [[f64; 6]; 6] {
    let Aux {
        A1: a1,
        A2: a2,
        A3: a3,
        A4: a4,
        A5: a5,
    } = *a;
    let (m, i_tot, i_b, i_j) = (p.m, p.I_tot, p.I_B, p.I_J);
    let d = q[3];
    let Trig {
        sb,
        cb,
        sg,
        cg,
        s1,
        c1,
        s2,
        c2,
        cbmg,
        ..
    } = trig(q);

    let m11 = i_tot
        + d * d * m
        + a1 * cb * cb
        + a2 * cg * cg
        + a3 * cb * cg
        + 2.0 * a4 * d * cb * s2
        + 2.0 * a5 * d * cg * s2
        - d * d * m * c1 * c1 * c2 * c2;
    let m22 = a1 + i_b;
    let m33 = a2 + i_j;
    let m44 = m;
    let m55 = d * m * c2 * c2;
    let m66 = d * m;
    let m12 = a4 * d * c2 * sb * s1;
    let m13 = a5 * d * c2 * sg * s1;
    let m14 = c2 * s1 * (a4 * cb + a5 * cg);
    let m15 = d * c1 * c2 * (a4 * cb + a5 * cg + d * m * s2);
    let m16 = -d * s1 * (d * m + a4 * cb * s2 + a5 * cg * s2);
    let m23 = 1.0 / 2.0 * (a3 * cbmg);
    let m24 = -a4 * (sb * s2 + cb * c1 * c2);
    let m25 = a4 * d * cb * c2 * s1;
    let m26 = -a4 * d * (c2 * sb - cb * c1 * s2);
    let m34 = -a5 * (sg * s2 + cg * c1 * c2);
    let m35 = a5 * d * cg * c2 * s1;
    let m36 = -a5 * d * (c2 * sg - cg * c1 * s2);

    [
        [m11, m12, m13, m14, m15, m16],
        [m12, m22, m23, m24, m25, m26],
        [m13, m23, m33, m34, m35, m36],
        [m14, m24, m34, m44, 0.0, 0.0],
        [m15, m25, m35, 0.0, m55, 0.0],
        [m16, m26, m36, 0.0, 0.0, m66],
    ]
}

/// Eq. (13) with the c_ij of Appendix A, as printed, with A1..A5 from [`aux`].
/// c44 = 0 is the zero of eq. (13). Every other entry is printed in
/// Appendix A. The code below follows the printed text term by term. The
/// appendix is not a Christoffel factorization: its C q' can be right while
/// single entries differ from the Christoffel C.
///
/// Conversion noise read through: in c12 the second term is printed
/// `A_d beta' C_beta C_theta2 S_theta1`, read as A4 d beta' ... (A_d is not
/// a symbol of the paper).
///
/// Kept as printed, though the derivation disagrees (see the errata draft):
/// - row 2: S_beta where C q' needs S_theta1. This covers the repeated
///   `S_beta S_beta` in c22, c24, c25 and c26, `A4 d alpha' C_beta C_theta2
///   S_beta` in c22, `A4 theta1' C_beta C_theta2 S_beta` in c24,
///   `A4 d' C_beta C_theta2 S_beta` and `A4 d theta2' C_beta S_beta S_theta2`
///   in c25, and `A4 d theta1' C_beta S_beta S_theta2` in c26,
/// - an extra d: `A4 d beta'` in c16 (its A5 twin has none), `A5 d d'` in
///   c35, and `A4 d d'`, `A5 d d'` in c61, c62 and c63,
/// - missing terms: c55 has no 2 d d' m C_theta2^2 - 2 d^2 theta2' m
///   C_theta2 S_theta2, c65 has no d^2 theta1' m C_theta2 S_theta2, and c66
///   has no 2 d d' m,
/// - the use of A4 and A5 as l_B m and l_J m,
/// - Property 1 (1/2 M' - C skew-symmetric) does not hold for this C: the
///   diagonal entry 1/2 m22' - c22 = -c22 is not zero.
pub fn coriolis_matrix(p: &Params, q: &[f64; 6], qd: &[f64; 6]) -> [[f64; 6]; 6] {
    coriolis_matrix_with(p, &aux(p), q, qd)
}

/// [`coriolis_matrix`] with the auxiliary variables `a` in place of the printed ones (for readings such as K1).
pub fn coriolis_matrix_with(p: &Params, a: &Aux, q: &[f64; 6], qd: &[f64; 6]) -> [[f64; 6]; 6] {
    let Aux {
        A1: a1,
        A2: a2,
        A3: a3,
        A4: a4,
        A5: a5,
    } = *a;
    let m = p.m;
    let d = q[3];
    let (ad, bd, gd, dd, t1d, t2d) = (qd[0], qd[1], qd[2], qd[3], qd[4], qd[5]);
    let Trig {
        sb,
        cb,
        sg,
        cg,
        s1,
        c1,
        s2,
        c2,
        s2b,
        s2g,
        sbmg,
        ..
    } = trig(q);

    // row 1
    let c11 = 2.0 * d * dd * m - a2 * gd * s2g - a1 * bd * s2b
        + 2.0 * a4 * dd * cb * s2
        + 2.0 * a5 * dd * cg * s2
        - a3 * bd * cg * sb
        - a3 * gd * cb * sg
        - 2.0 * d * dd * m * c1 * c1 * c2 * c2
        + 2.0 * a4 * d * t2d * cb * c2
        + 2.0 * a5 * d * t2d * cg * c2
        - 2.0 * a4 * d * bd * sb * s2
        - 2.0 * a5 * d * gd * sg * s2
        + 2.0 * d * d * t1d * m * c1 * c2 * c2 * s1
        + 2.0 * d * d * t2d * m * c1 * c1 * c2 * s2;
    // second term printed "A_d beta' ...", read as A4 d beta'
    let c12 = a4 * dd * c2 * sb * s1 + a4 * d * bd * cb * c2 * s1 + a4 * d * t1d * c1 * c2 * sb
        - a4 * d * t2d * sb * s1 * s2;
    let c13 = a5 * dd * c2 * sg * s1 + a5 * d * gd * cg * c2 * s1 + a5 * d * t1d * c1 * c2 * sg
        - a5 * d * t2d * sg * s1 * s2;
    let c14 = t1d * c1 * c2 * (a4 * cb + a5 * cg)
        - c2 * s1 * (a4 * bd * sb + a5 * gd * sg)
        - t2d * s1 * s2 * (a4 * cb + a5 * cg);
    let c15 = d * c1 * c2 * (dd * m * s2 - a4 * bd * sb - a5 * gd * sg + d * t2d * m * c2)
        + dd * c1 * c2 * (a4 * cb + a5 * cg + d * m * s2)
        - d * t1d * c2 * s1 * (a4 * cb + a5 * cg + d * m * s2)
        - d * t2d * c1 * s2 * (a4 * cb + a5 * cg + d * m * s2);
    let c16 = -d
        * s1
        * (dd * m + a4 * t2d * cb * c2 + a5 * t2d * cg * c2
            - a4 * d * bd * sb * s2
            - a5 * gd * sg * s2)
        - dd * s1 * (d * m + a4 * cb * s2 + a5 * cg * s2)
        - d * t1d * c1 * (d * m + a4 * cb * s2 + a5 * cg * s2);

    // row 2
    let c21 = 1.0 / 2.0 * (ad * sb * (2.0 * a1 * cb + a3 * cg + 2.0 * a4 * d * s2))
        + 1.0 / 2.0 * (3.0 * a4 * dd * c2 * sb * s1)
        + 1.0 / 2.0 * (a4 * d * bd * cb * c2 * s1)
        + 1.0 / 2.0 * (3.0 * a4 * d * t1d * c1 * c2 * sb)
        - 1.0 / 2.0 * (3.0 * a4 * d * t2d * sb * s1 * s2);
    // fourth term printed "... C_theta2 S_beta", last factor printed "S_beta S_beta"
    let c22 = 1.0 / 4.0 * (a3 * gd * sbmg)
        + 1.0 / 2.0 * (a4 * dd * (cb * s2 - c1 * c2 * sb))
        + 1.0 / 2.0 * (a4 * d * t2d * (cb * c2 + c1 * sb * s2))
        - 1.0 / 2.0 * (a4 * d * ad * cb * c2 * sb)
        + 1.0 / 2.0 * (a4 * d * t1d * c2 * sb * sb);
    let c23 = -1.0 / 4.0 * (a3 * sbmg) * (bd - 2.0 * gd);
    // "... C_beta C_theta2 S_beta" in the fourth term and "S_beta S_beta" in the last, as printed
    let c24 =
        1.0 / 2.0 * (a4 * bd * c1 * c2 * sb) - a4 * t2d * c2 * sb - 1.0 / 2.0 * (a4 * bd * cb * s2)
            + a4 * t1d * cb * c2 * sb
            + a4 * t2d * cb * c1 * s2
            + 1.0 / 2.0 * (a4 * ad * c2 * sb * sb);
    // S_beta where the derivation has S_theta1 in the first, fourth and fifth terms, as printed
    let c25 = a4 * dd * cb * c2 * sb
        + 1.0 / 2.0 * (a4 * d * ad * c1 * c2 * sb)
        + a4 * d * t1d * cb * c1 * c2
        - 1.0 / 2.0 * (a4 * d * bd * c2 * sb * sb)
        - a4 * d * t2d * cb * sb * s2;
    // "C_beta S_beta S_theta2" and "S_beta S_beta S_theta2", as printed
    let c26 = a4 * d * t2d * sb * s2 - 1.0 / 2.0 * (a4 * d * bd * cb * c2) - a4 * dd * c2 * sb
        + a4 * dd * cb * c1 * s2
        - 1.0 / 2.0 * (a4 * d * bd * c1 * sb * s2)
        - a4 * d * t1d * cb * sb * s2
        - 1.0 / 2.0 * (a4 * d * ad * sb * sb * s2)
        + a4 * d * t2d * cb * c1 * c2;

    // row 3
    let c31 = 1.0 / 2.0 * (ad * sg * (2.0 * a2 * cg + a3 * cb + 2.0 * a5 * d * s2))
        + 1.0 / 2.0 * (3.0 * a5 * dd * c2 * sg * s1)
        + 1.0 / 2.0 * (a5 * d * gd * cg * c2 * s1)
        + 1.0 / 2.0 * (3.0 * a5 * d * t1d * c1 * c2 * sg)
        - 1.0 / 2.0 * (3.0 * a5 * d * t2d * sg * s1 * s2);
    let c32 = -1.0 / 4.0 * (a3 * sbmg) * (2.0 * bd - gd);
    let c33 = 1.0 / 2.0 * (a5 * dd * (cg * s2 - c1 * c2 * sg)) - 1.0 / 4.0 * (a3 * bd * sbmg)
        + 1.0 / 2.0 * (a5 * d * t2d * (cg * c2 + c1 * sg * s2))
        - 1.0 / 2.0 * (a5 * d * ad * cg * c2 * s1)
        + 1.0 / 2.0 * (a5 * d * t1d * c2 * sg * s1);
    let c34 =
        1.0 / 2.0 * (a5 * gd * c1 * c2 * sg) - a5 * t2d * c2 * sg - 1.0 / 2.0 * (a5 * gd * cg * s2)
            + a5 * t1d * cg * c2 * s1
            + a5 * t2d * cg * c1 * s2
            + 1.0 / 2.0 * (a5 * ad * c2 * sg * s1);
    // first term printed "A_5 d d' ..."
    let c35 = a5 * d * dd * cg * c2 * s1 + 1.0 / 2.0 * (a5 * d * ad * c1 * c2 * sg)
        - 1.0 / 2.0 * (a5 * d * gd * c2 * sg * s1)
        - a5 * d * t2d * cg * s1 * s2
        + a5 * d * t1d * cg * c1 * c2;
    let c36 = a5 * d * t2d * sg * s2 - 1.0 / 2.0 * (a5 * d * gd * cg * c2) - a5 * dd * c2 * sg
        + a5 * dd * cg * c1 * s2
        - 1.0 / 2.0 * (a5 * d * gd * c1 * sg * s2)
        - a5 * d * t1d * cg * s1 * s2
        - 1.0 / 2.0 * (a5 * d * ad * sg * s1 * s2)
        + a5 * d * t2d * cg * c1 * c2;

    // row 4
    let c41 = d * t2d * m * s1 - d * ad * m - a4 * ad * cb * s2 - a5 * ad * cg * s2
        + d * ad * m * c1 * c1 * c2 * c2
        + 1.0 / 2.0 * (a4 * t1d * cb * c1 * c2)
        + 1.0 / 2.0 * (a5 * t1d * cg * c1 * c2)
        - 1.0 / 2.0 * (3.0 * a4 * bd * c2 * sb * s1)
        - 1.0 / 2.0 * (a4 * t2d * cb * s1 * s2)
        - 1.0 / 2.0 * (3.0 * a5 * gd * c2 * sg * s1)
        - 1.0 / 2.0 * (a5 * t2d * cg * s1 * s2)
        - d * t1d * m * c1 * c2 * s2;
    let c42 = a4 * bd * c1 * c2 * sb - (a4 * t2d * c2 * sb) / 2.0 - a4 * bd * cb * s2
        + 1.0 / 2.0 * (a4 * t1d * cb * c2 * s1)
        + 1.0 / 2.0 * (a4 * t2d * cb * c1 * s2)
        - 1.0 / 2.0 * (a4 * ad * c2 * sb * s1);
    let c43 = a5 * gd * c1 * c2 * sg - 1.0 / 2.0 * (a5 * t2d * c2 * sg) - a5 * gd * cg * s2
        + 1.0 / 2.0 * (a5 * t1d * cg * c2 * s1)
        + 1.0 / 2.0 * (a5 * t2d * cg * c1 * s2)
        - 1.0 / 2.0 * (a5 * ad * c2 * sg * s1);
    let c44 = 0.0;
    let c45 = d * t1d * m * (s2 * s2 - 1.0)
        - 1.0 / 2.0 * (ad * c1 * c2 * (a4 * cb + a5 * cg + 2.0 * d * m * s2))
        - 1.0 / 2.0 * (a4 * bd * cb * c2 * s1)
        - 1.0 / 2.0 * (a5 * gd * cg * c2 * s1);
    let c46 = 1.0 / 2.0 * (a4 * bd * (c2 * sb - cb * c1 * s2))
        + 1.0 / 2.0 * (a5 * gd * (c2 * sg - cg * c1 * s2))
        - d * t2d * m
        + 1.0 / 2.0 * (ad * s1 * (2.0 * d * m + a4 * cb * s2 + a5 * cg * s2));

    // row 5
    let c51 = 2.0 * d * d * t2d * m * c1 * c2 * c2 - 1.0 / 2.0 * (d * d * t2d * m * c1)
        + 1.0 / 2.0 * (a4 * dd * cb * c1 * c2)
        + 1.0 / 2.0 * (a5 * dd * cg * c1 * c2)
        - 1.0 / 2.0 * (3.0 * a4 * d * bd * c1 * c2 * sb)
        - 1.0 / 2.0 * (a4 * d * t1d * cb * c2 * s1)
        - 1.0 / 2.0 * (a4 * d * t2d * cb * c1 * s2)
        - 1.0 / 2.0 * (3.0 * a5 * d * gd * c1 * c2 * sg)
        - 1.0 / 2.0 * (a5 * d * t1d * cg * c2 * s1)
        - 1.0 / 2.0 * (a5 * d * t2d * cg * c1 * s2)
        + 2.0 * d * dd * m * c1 * c2 * s2
        - 1.0 / 2.0 * (d * d * t1d * m * c2 * s1 * s2)
        - d * d * ad * m * c1 * c2 * c2 * s1;
    let c52 = 1.0 / 2.0 * (a4 * dd * cb * c2 * s1)
        - 1.0 / 2.0 * (a4 * d * ad * c1 * c2 * sb)
        - a4 * d * bd * c2 * sb * s1
        - 1.0 / 2.0 * (a4 * d * t2d * cb * s1 * s2)
        + 1.0 / 2.0 * (a4 * d * t1d * cb * c1 * c2);
    let c53 = 1.0 / 2.0 * (a5 * dd * cg * c2 * s1)
        - 1.0 / 2.0 * (a5 * d * ad * c1 * c2 * sg)
        - a5 * d * gd * c2 * sg * s1
        - 1.0 / 2.0 * (a5 * d * t2d * cg * s1 * s2)
        + 1.0 / 2.0 * (a5 * d * t1d * cg * c1 * c2);
    let c54 = -1.0 / 2.0 * (ad * c1 * c2 * (a4 * cb + a5 * cg))
        - 1.0 / 2.0 * (a4 * bd * cb * c2 * s1)
        - 1.0 / 2.0 * (a5 * gd * cg * c2 * s1);
    let c55 = 1.0 / 2.0 * (d * ad * c2 * s1 * (a4 * cb + a5 * cg + d * m * s2))
        - 1.0 / 2.0 * (a4 * d * bd * cb * c1 * c2)
        - 1.0 / 2.0 * (a5 * d * gd * cg * c1 * c2);
    let c56 = 1.0 / 2.0 * (d * ad * c1 * (d * m + a4 * cb * s2 + a5 * cg * s2))
        + 1.0 / 2.0 * (a4 * d * bd * cb * s1 * s2)
        + 1.0 / 2.0 * (a5 * d * gd * cg * s1 * s2);

    // row 6
    let c61 = 1.0 / 2.0 * (3.0 * a4 * d * bd * sb * s1 * s2)
        - 1.0 / 2.0 * (d * d * t1d * m * c1)
        - d * d * t1d * m * c1 * c2 * c2
        - a4 * d * ad * cb * c2
        - a5 * d * ad * cg * c2
        - 1.0 / 2.0 * (a4 * d * dd * cb * s1 * s2)
        - 1.0 / 2.0 * (a5 * d * dd * cg * s1 * s2)
        - 1.0 / 2.0 * (a4 * d * t1d * cb * c1 * s2)
        - 1.0 / 2.0 * (a4 * d * t2d * cb * c2 * s1)
        - 1.0 / 2.0 * (a5 * d * t1d * cg * c1 * s2)
        - 1.0 / 2.0 * (a5 * d * t2d * cg * c2 * s1)
        - 2.0 * d * dd * m * s1
        + 1.0 / 2.0 * (3.0 * a5 * d * gd * sg * s1 * s2)
        - d * d * ad * m * c1 * c1 * c2 * s2;
    let c62 = 1.0 / 2.0 * (a4 * d * t2d * sb * s2)
        - a4 * d * bd * cb * c2
        - 1.0 / 2.0 * (a4 * d * dd * c2 * sb)
        + 1.0 / 2.0 * (a4 * d * dd * cb * c1 * s2)
        - a4 * d * bd * c1 * sb * s2
        - 1.0 / 2.0 * (a4 * d * t1d * cb * s1 * s2)
        + 1.0 / 2.0 * (a4 * d * ad * sb * s1 * s2)
        + 1.0 / 2.0 * (a4 * d * t2d * cb * c1 * c2);
    let c63 = 1.0 / 2.0 * (a5 * d * t2d * sg * s2)
        - a5 * d * gd * cg * c2
        - 1.0 / 2.0 * (a5 * d * dd * c2 * sg)
        + 1.0 / 2.0 * (a5 * d * dd * cg * c1 * s2)
        - a5 * d * gd * c1 * sg * s2
        - 1.0 / 2.0 * (a5 * d * t1d * cg * s1 * s2)
        + 1.0 / 2.0 * (a5 * d * ad * sg * s1 * s2)
        + 1.0 / 2.0 * (a5 * d * t2d * cg * c1 * c2);
    let c64 = 1.0 / 2.0 * (a4 * bd * (c2 * sb - cb * c1 * s2))
        + 1.0 / 2.0 * (a5 * gd * (c2 * sg - cg * c1 * s2))
        + 1.0 / 2.0 * (ad * s1 * s2 * (a4 * cb + a5 * cg));
    let c65 = 1.0 / 2.0 * (d * d * ad * m * c1) - d * d * ad * m * c1 * c2 * c2
        + 1.0 / 2.0 * (a4 * d * ad * cb * c1 * s2)
        + 1.0 / 2.0 * (a5 * d * ad * cg * c1 * s2)
        + 1.0 / 2.0 * (a4 * d * bd * cb * s1 * s2)
        + 1.0 / 2.0 * (a5 * d * gd * cg * s1 * s2);
    let c66 = 1.0 / 2.0 * (d * ad * c2 * s1 * (a4 * cb + a5 * cg))
        - 1.0 / 2.0 * (a5 * d * gd * (sg * s2 + cg * c1 * c2))
        - 1.0 / 2.0 * (a4 * d * bd * (sb * s2 + cb * c1 * c2));

    [
        [c11, c12, c13, c14, c15, c16],
        [c21, c22, c23, c24, c25, c26],
        [c31, c32, c33, c34, c35, c36],
        [c41, c42, c43, c44, c45, c46],
        [c51, c52, c53, c54, c55, c56],
        [c61, c62, c63, c64, c65, c66],
    ]
}

/// Eq. (14) with the g_i of Appendix A, as printed: g = [0, g2, ..., g6] with
///
/// ```text
/// g2 = 1/2 g l_B cos(beta) (2 m + m_B + 2 m_J),  g3 = 1/2 g l_J cos(gamma) (2 m + m_J)
/// g4 = -g m cos(theta1) cos(theta2),  g5 = g m d cos(theta2) sin(theta1)
/// g6 = g m d cos(theta1) sin(theta2)
/// ```
///
/// Conversion noise read through: g4 is printed `-gmc cos theta1 cos theta2`.
/// The stray `c` is not a symbol of the paper.
pub fn gravity_vector(p: &Params, q: &[f64; 6]) -> [f64; 6] {
    let (m, m_b, m_j, l_b, l_j, g) = (p.m, p.m_B, p.m_J, p.l_B, p.l_J, p.g);
    let d = q[3];
    let Trig {
        cb,
        cg,
        s1,
        c1,
        s2,
        c2,
        ..
    } = trig(q);
    let g2 = 1.0 / 2.0 * g * l_b * cb * (2.0 * m + m_b + 2.0 * m_j);
    let g3 = 1.0 / 2.0 * g * l_j * cg * (2.0 * m + m_j);
    // printed "-gmc cos theta1 cos theta2"
    let g4 = -g * m * c1 * c2;
    let g5 = g * m * d * c2 * s1;
    let g6 = g * m * d * c1 * s2;
    [0.0, g2, g3, g4, g5, g6]
}

/// Eq. (5), the alpha equation, as printed. Returns lhs - u1.
///
/// Conversion noise read through: the terms printed `A_4 d \ddot{C}_beta
/// C_theta2 S_theta1` and `A_5 d \ddot{C}_gamma C_theta2 S_theta1` (a double
/// dot over a cosine) are read as A4 d'' C_beta C_theta2 S_theta1 and
/// A5 d'' C_gamma C_theta2 S_theta1.
///
/// Kept as printed, though the derivation disagrees (see the errata draft):
/// - the four terms written with `\dot{d}\dot{d}` (d'^2),
/// - `2 A4 d alpha' C_beta S_theta2` and `2 A5 d alpha' C_gamma S_theta2`,
/// - `-2 A4 d theta2'' ...` and `-2 A5 d theta2'' ...`,
/// - `A4 d theta1' C_beta C_theta1 C_theta2` and the three like it,
/// - the use of A4 and A5 as l_B m and l_J m.
pub fn eq5_residual(p: &Params, q: &[f64; 6], qd: &[f64; 6], qdd: &[f64; 6], u: &[f64; 4]) -> f64 {
    eq5_residual_with(p, &aux(p), q, qd, qdd, u)
}

/// [`eq5_residual`] with the auxiliary variables `a` in place of the printed ones (for readings such as K1).
pub fn eq5_residual_with(
    p: &Params,
    a: &Aux,
    q: &[f64; 6],
    qd: &[f64; 6],
    qdd: &[f64; 6],
    u: &[f64; 4],
) -> f64 {
    let Aux {
        A1: a1,
        A2: a2,
        A3: a3,
        A4: a4,
        A5: a5,
    } = *a;
    let (m, i_tot) = (p.m, p.I_tot);
    let d = q[3];
    let (ad, bd, gd, dd, t1d, t2d) = (qd[0], qd[1], qd[2], qd[3], qd[4], qd[5]);
    let (add, bdd, gdd, ddd, t1dd, t2dd) = (qdd[0], qdd[1], qdd[2], qdd[3], qdd[4], qdd[5]);
    let Trig {
        sb,
        cb,
        sg,
        cg,
        s1,
        c1,
        s2,
        c2,
        s2b,
        s2g,
        ..
    } = trig(q);

    let lhs5 = i_tot * add + a1 * add * cb * cb + a2 * add * cg * cg + d * d * add * m
        + 2.0 * d * d * ad * t1d * m * c1 * c2 * c2 * s1
        + 2.0 * d * d * ad * t2d * m * c1 * c1 * c2 * s2
        // line 2
        - a1 * ad * bd * s2b
        - a2 * ad * gd * s2g
        + a3 * add * cb * cg
        - d * d * t2dd * m * s1
        // line 3; "2 \dot{d}\dot{d} \dot{alpha} m" as printed
        + 2.0 * dd * dd * ad * m
        + 2.0 * a4 * d * add * cb * s2
        + 2.0 * a5 * d * add * cg * s2
        + 2.0 * a4 * d * ad * cb * s2
        // line 4
        + 2.0 * a5 * d * ad * cg * s2
        - a3 * ad * bd * cg * sb
        - a3 * ad * gd * cb * sg
        - 2.0 * d * d * t1d * t2d * m * c1
        // line 5; "A_4 d \ddot{C}_beta" and "A_5 d \ddot{C}_gamma" read as A4 d'' C_beta, A5 d'' C_gamma
        - d * d * add * m * c1 * c1 * c2 * c2
        + a4 * ddd * cb * c2 * s1
        + a5 * ddd * cg * c2 * s1
        - 2.0 * dd * dd * t2d * m * s1
        // line 6
        + a4 * d * bdd * c2 * sb * s1
        - a4 * d * t2dd * cb * s1 * s2
        + a5 * d * gdd * c2 * sg * s1
        - a5 * d * t2dd * cg * s1 * s2
        // line 7
        - 2.0 * a4 * d * t2dd * cb * s1 * s2
        - 2.0 * a5 * d * t2dd * cg * s1 * s2
        + a4 * d * bd * bd * cb * c2 * s1
        - a4 * d * t1d * t1d * cb * c2 * s1
        // line 8
        - a4 * d * t2d * t2d * cb * c2 * s1
        + a5 * d * gd * gd * cg * c2 * s1
        - a5 * d * t1d * t1d * cg * c2 * s1
        - a5 * d * t2d * t2d * cg * c2 * s1
        // line 9
        - 2.0 * dd * dd * ad * m * c1 * c1 * c2 * c2
        + 2.0 * d * d * t1d * t2d * m * c1 * c2 * c2
        + 2.0 * a4 * d * ad * t2d * cb * c2
        + 2.0 * a5 * d * ad * t2d * cg * c2
        // line 10
        + d * d * t1dd * m * c1 * c2 * s2
        - 2.0 * a4 * d * ad * bd * sb * s2
        - 2.0 * a5 * d * ad * gd * sg * s2
        + a4 * d * t1d * cb * c1 * c2
        // line 11
        + a5 * d * t1d * cg * c1 * c2
        + 2.0 * a4 * d * t1d * cb * c1 * c2
        + 2.0 * a5 * d * t1d * cg * c1 * c2
        - d * d * t1d * t1d * m * c2 * s1 * s2
        // line 12
        - 2.0 * a4 * d * t1d * t2d * cb * c1 * s2
        - 2.0 * a5 * d * t1d * t2d * cg * c1 * s2
        + 2.0 * dd * dd * t1d * m * c1 * c2 * s2;
    lhs5 - u[0]
}

/// Eq. (6), the beta equation, as printed. Returns lhs - u2.
///
/// Conversion noise read through: `A_4 d \ddot{S}_beta S_theta2` and
/// `A_4 d \ddot{C}_beta C_theta1 C_theta2` (a double dot over a sine or
/// cosine) are read as A4 d'' S_beta S_theta2 and A4 d'' C_beta C_theta1
/// C_theta2.
///
/// Kept as printed, though the derivation disagrees (see the errata draft):
/// `2 A4 d alpha' C_theta2 S_beta S_theta1`, `2 A4 d theta1' C_beta C_theta2
/// S_theta1`, `- 2 A4 d theta2' C_theta2 S_beta` and `2 A4 d theta2' C_beta
/// C_theta1 S_theta2` (the derivation has d' in place of d), and
/// `A4 d theta1' C_beta C_theta2 S_theta1` and `A4 d theta2' C_beta
/// C_theta1 S_theta2` (the derivation has theta1'', theta2''). A4 is used as
/// l_B m. The gravity terms are right.
pub fn eq6_residual(p: &Params, q: &[f64; 6], qd: &[f64; 6], qdd: &[f64; 6], u: &[f64; 4]) -> f64 {
    eq6_residual_with(p, &aux(p), q, qd, qdd, u)
}

/// [`eq6_residual`] with the auxiliary variables `a` in place of the printed ones (for readings such as K1).
pub fn eq6_residual_with(
    p: &Params,
    a: &Aux,
    q: &[f64; 6],
    qd: &[f64; 6],
    qdd: &[f64; 6],
    u: &[f64; 4],
) -> f64 {
    let Aux {
        A1: a1,
        A3: a3,
        A4: a4,
        ..
    } = *a;
    let (m, m_b, m_j, l_b, i_b, g) = (p.m, p.m_B, p.m_J, p.l_B, p.I_B, p.g);
    let d = q[3];
    let (ad, _bd, gd, _dd, t1d, t2d) = (qd[0], qd[1], qd[2], qd[3], qd[4], qd[5]);
    let (add, bdd, gdd, ddd, _t1dd, t2dd) = (qdd[0], qdd[1], qdd[2], qdd[3], qdd[4], qdd[5]);
    let Trig {
        sb,
        cb,
        sg,
        cg,
        s1,
        c1,
        s2,
        c2,
        s2b,
        ..
    } = trig(q);

    let lhs6 = a1 * bdd + i_b * bdd + (a1 * ad * ad * s2b) / 2.0 + (a3 * ad * ad * cg * sb) / 2.0
        - (a3 * gd * gd * cb * sg) / 2.0
        + (a3 * gd * gd * cg * sb) / 2.0
        // line 2
        + g * l_b * m * cb
        + (g * l_b * m_b * cb) / 2.0
        + g * l_b * m_j * cb
        // line 3; "A_4 d \ddot{S}_beta" read as A4 d'' S_beta
        + (a3 * gdd * cb * cg) / 2.0
        - a4 * ddd * sb * s2
        + (a3 * gdd * sb * sg) / 2.0
        - a4 * d * t2dd * c2 * sb
        // line 4; "A_4 d \ddot{C}_beta" read as A4 d'' C_beta
        - 2.0 * a4 * d * t2d * c2 * sb
        - a4 * ddd * cb * c1 * c2
        + a4 * d * ad * ad * sb * s2
        + a4 * d * t2d * t2d * sb * s2
        // line 5
        + a4 * d * t1d * cb * c2 * s1
        + a4 * d * t2d * cb * c1 * s2
        // line 6
        + 2.0 * a4 * d * t1d * cb * c2 * s1
        + 2.0 * a4 * d * t2d * cb * c1 * s2
        + a4 * d * add * c2 * sb * s1
        // line 7
        + 2.0 * a4 * d * ad * c2 * sb * s1
        + a4 * d * t1d * t1d * cb * c1 * c2
        + a4 * d * t2d * t2d * cb * c1 * c2
        // line 8
        + 2.0 * a4 * d * ad * t1d * c1 * c2 * sb
        - 2.0 * a4 * d * t1d * t2d * cb * s1 * s2
        - 2.0 * a4 * d * ad * t2d * sb * s1 * s2;
    lhs6 - u[1]
}

/// Eq. (7), the gamma equation, as printed. Returns lhs - u3.
///
/// Conversion noise read through: `A_5 d \ddot{S}_gamma S_theta2` and
/// `A_5 d \ddot{C}_gamma C_theta1 C_theta2` are read as A5 d'' S_gamma
/// S_theta2 and A5 d'' C_gamma C_theta1 C_theta2.
///
/// Kept as printed, though the derivation disagrees (see the errata draft):
/// `2 A5 d alpha' C_theta2 S_gamma S_theta1`, `- 2 A5 d theta2' C_theta2
/// S_gamma`, `2 A5 d theta1' C_gamma C_theta2 S_theta1` and `2 A5 d theta2'
/// C_gamma C_theta1 S_theta2` (the derivation has d' in place of d), and
/// `- A5 d theta2' C_theta2 S_gamma`, `A5 d theta1' C_gamma C_theta2
/// S_theta1` and `A5 d theta2' C_gamma C_theta1 S_theta2` (the derivation
/// has theta1'', theta2''). A5 is used as l_J m. The gravity terms are right.
pub fn eq7_residual(p: &Params, q: &[f64; 6], qd: &[f64; 6], qdd: &[f64; 6], u: &[f64; 4]) -> f64 {
    eq7_residual_with(p, &aux(p), q, qd, qdd, u)
}

/// [`eq7_residual`] with the auxiliary variables `a` in place of the printed ones (for readings such as K1).
pub fn eq7_residual_with(
    p: &Params,
    a: &Aux,
    q: &[f64; 6],
    qd: &[f64; 6],
    qdd: &[f64; 6],
    u: &[f64; 4],
) -> f64 {
    let Aux {
        A2: a2,
        A3: a3,
        A5: a5,
        ..
    } = *a;
    let (m, m_j, l_j, i_j, g) = (p.m, p.m_J, p.l_J, p.I_J, p.g);
    let d = q[3];
    let (ad, bd, _gd, _dd, t1d, t2d) = (qd[0], qd[1], qd[2], qd[3], qd[4], qd[5]);
    let (add, bdd, gdd, ddd, _t1dd, _t2dd) = (qdd[0], qdd[1], qdd[2], qdd[3], qdd[4], qdd[5]);
    let Trig {
        sb,
        cb,
        sg,
        cg,
        s1,
        c1,
        s2,
        c2,
        s2g,
        ..
    } = trig(q);

    let lhs7 = a2 * gdd + i_j * gdd + (a2 * ad * ad * s2g) / 2.0 + (a3 * ad * ad * cb * sg) / 2.0
        + (a3 * bd * bd * cb * sg) / 2.0
        // line 2
        - (a3 * bd * bd * cg * sb) / 2.0
        + g * l_j * m * cg
        + (g * l_j * m_j * cg) / 2.0
        + (a3 * bdd * cb * cg) / 2.0
        // line 3; "A_5 d \ddot{S}_gamma" and "A_5 d \ddot{C}_gamma" read as A5 d'' S_gamma, A5 d'' C_gamma
        - a5 * ddd * sg * s2
        + (a3 * bdd * sb * sg) / 2.0
        - a5 * d * t2d * c2 * sg
        - 2.0 * a5 * d * t2d * c2 * sg
        - a5 * ddd * cg * c1 * c2
        // line 4
        + a5 * d * ad * ad * sg * s2
        + a5 * d * t2d * t2d * sg * s2
        + a5 * d * t1d * cg * c2 * s1
        + a5 * d * t2d * cg * c1 * s2
        // line 5
        + 2.0 * a5 * d * t1d * cg * c2 * s1
        + 2.0 * a5 * d * t2d * cg * c1 * s2
        + a5 * d * add * c2 * sg * s1
        + 2.0 * a5 * d * ad * c2 * sg * s1
        // line 6
        + a5 * d * t1d * t1d * cg * c1 * c2
        + a5 * d * t2d * t2d * cg * c1 * c2
        + 2.0 * a5 * d * ad * t1d * c1 * c2 * sg
        // line 7
        - 2.0 * a5 * d * t1d * t2d * cg * s1 * s2
        - 2.0 * a5 * d * ad * t2d * sg * s1 * s2;
    lhs7 - u[2]
}

/// Eq. (8), the d equation, as printed. Returns lhs - u4.
///
/// Conversion noise read through: the first term is printed `\ddot{m}`. The
/// payload mass is constant, so that is meaningless, and it is read as
/// m d'' (m44 = m).
///
/// Once A4 and A5 are read as l_B m and l_J m (see [`aux`]), this equation
/// agrees with the derivation.
pub fn eq8_residual(p: &Params, q: &[f64; 6], qd: &[f64; 6], qdd: &[f64; 6], u: &[f64; 4]) -> f64 {
    eq8_residual_with(p, &aux(p), q, qd, qdd, u)
}

/// [`eq8_residual`] with the auxiliary variables `a` in place of the printed ones (for readings such as K1).
pub fn eq8_residual_with(
    p: &Params,
    a: &Aux,
    q: &[f64; 6],
    qd: &[f64; 6],
    qdd: &[f64; 6],
    u: &[f64; 4],
) -> f64 {
    let Aux { A4: a4, A5: a5, .. } = *a;
    let (m, g) = (p.m, p.g);
    let d = q[3];
    let (ad, bd, gd, _dd, t1d, t2d) = (qd[0], qd[1], qd[2], qd[3], qd[4], qd[5]);
    let (add, bdd, gdd, ddd, _t1dd, _t2dd) = (qdd[0], qdd[1], qdd[2], qdd[3], qdd[4], qdd[5]);
    let Trig {
        sb,
        cb,
        sg,
        cg,
        s1,
        c1,
        s2,
        c2,
        ..
    } = trig(q);

    // "\ddot{m}" read as m d''
    let lhs8 = m * ddd - d * ad * ad * m - d * t2d * t2d * m - a4 * ad * ad * cb * s2
        - a4 * bd * bd * cb * s2
        - a5 * ad * ad * cg * s2
        // line 2
        - a5 * gd * gd * cg * s2
        - d * t1d * t1d * m * c2 * c2
        - a4 * bdd * sb * s2
        - a5 * gdd * sg * s2
        // line 3
        - g * m * c1 * c2
        + d * ad * ad * m * c1 * c1 * c2 * c2
        - a4 * bdd * cb * c1 * c2
        - a5 * gdd * cg * c1 * c2
        // line 4
        + a4 * add * cb * c2 * s1
        + a5 * add * cg * c2 * s1
        + 2.0 * d * ad * t2d * m * s1
        + a4 * bd * bd * c1 * c2 * sb
        // line 5
        + a5 * gd * gd * c1 * c2 * sg
        - 2.0 * a4 * ad * bd * c2 * sb * s1
        - 2.0 * a5 * ad * gd * c2 * sg * s1
        - 2.0 * d * ad * t1d * m * c1 * c2 * s2;
    lhs8 - u[3]
}

/// Eq. (9), the theta1 equation, as printed: d C_theta2 (...) = 0. Returns
/// the lhs. `u` is not used: the right-hand side is zeta5 = 0.
///
/// Kept as printed, though the derivation disagrees (see the errata draft):
/// `d theta1' m C_theta2 + 2 d theta1' m C_theta2` (the derivation has
/// d theta1'' m C_theta2 + 2 d' theta1' m C_theta2),
/// `2 d alpha' m C_theta1 S_theta2` (the derivation has 2 d' alpha' ...),
/// and the use of A4, A5 as l_B m, l_J m.
pub fn eq9_residual(p: &Params, q: &[f64; 6], qd: &[f64; 6], qdd: &[f64; 6], _u: &[f64; 4]) -> f64 {
    eq9_residual_with(p, &aux(p), q, qd, qdd, _u)
}

/// [`eq9_residual`] with the auxiliary variables `a` in place of the printed ones (for readings such as K1).
pub fn eq9_residual_with(
    p: &Params,
    a: &Aux,
    q: &[f64; 6],
    qd: &[f64; 6],
    qdd: &[f64; 6],
    _u: &[f64; 4],
) -> f64 {
    let Aux { A4: a4, A5: a5, .. } = *a;
    let (m, g) = (p.m, p.g);
    let d = q[3];
    let (ad, bd, gd, _dd, t1d, t2d) = (qd[0], qd[1], qd[2], qd[3], qd[4], qd[5]);
    let (add, bdd, gdd, _ddd, _t1dd, _t2dd) = (qdd[0], qdd[1], qdd[2], qdd[3], qdd[4], qdd[5]);
    let Trig {
        sb,
        cb,
        sg,
        cg,
        s1,
        c1,
        s2,
        c2,
        ..
    } = trig(q);

    let lhs9 = d
        * c2
        * (g * m * s1 - a4 * bd * bd * sb * s1 - a5 * gd * gd * sg * s1 + d * t1d * m * c2
            + 2.0 * d * t1d * m * c2
            // line 2
            + a4 * add * cb * c1
            + a5 * add * cg * c1
            + a4 * bdd * cb * s1
            + a5 * gdd * cg * s1
            - 2.0 * a4 * ad * bd * c1 * sb
            // line 3
            - 2.0 * a5 * ad * gd * c1 * sg
            + d * add * m * c1 * s2
            + 2.0 * d * ad * m * c1 * s2
            - 2.0 * d * t1d * t2d * m * s2
            // line 4
            - d * ad * ad * m * c1 * c2 * s1
            + 2.0 * d * ad * t2d * m * c1 * c2);
    // right-hand side zeta5 = 0
    let rhs9 = 0.0;
    lhs9 - rhs9
}

/// Eq. (10), the theta2 equation, as printed: -d (...) = 0. Returns the lhs.
/// `u` is not used: the right-hand side is zeta6 = 0.
///
/// Kept as printed, though the derivation disagrees (see the errata draft):
/// `- 2 d theta2' m` (the derivation has -2 d' theta2' m),
/// `2 d alpha' m S_theta1` (the derivation has 2 d' alpha' m S_theta1), and
/// the use of A4, A5 as l_B m, l_J m.
pub fn eq10_residual(
    p: &Params,
    q: &[f64; 6],
    qd: &[f64; 6],
    qdd: &[f64; 6],
    _u: &[f64; 4],
) -> f64 {
    eq10_residual_with(p, &aux(p), q, qd, qdd, _u)
}

/// [`eq10_residual`] with the auxiliary variables `a` in place of the printed ones (for readings such as K1).
pub fn eq10_residual_with(
    p: &Params,
    a: &Aux,
    q: &[f64; 6],
    qd: &[f64; 6],
    qdd: &[f64; 6],
    _u: &[f64; 4],
) -> f64 {
    let Aux { A4: a4, A5: a5, .. } = *a;
    let (m, g) = (p.m, p.g);
    let d = q[3];
    let (ad, bd, gd, _dd, t1d, t2d) = (qd[0], qd[1], qd[2], qd[3], qd[4], qd[5]);
    let (add, bdd, gdd, _ddd, _t1dd, t2dd) = (qdd[0], qdd[1], qdd[2], qdd[3], qdd[4], qdd[5]);
    let Trig {
        sb,
        cb,
        sg,
        cg,
        s1,
        c1,
        s2,
        c2,
        s2t2,
        ..
    } = trig(q);

    let lhs10 = -d
        * (a4 * ad * ad * cb * c2 - 2.0 * d * t2d * m - d * t2dd * m + a4 * bd * bd * cb * c2
            + a5 * ad * ad * cg * c2
            // line 2
            + a5 * gd * gd * cg * c2
            - (d * t1d * t1d * m * s2t2) / 2.0
            + d * add * m * s1
            + 2.0 * d * ad * m * s1
            + a4 * bdd * c2 * sb
            // line 3
            + a5 * gdd * c2 * sg
            - g * m * c1 * s2
            + a4 * bd * bd * c1 * sb * s2
            + a5 * gd * gd * c1 * sg * s2
            // line 4
            - a4 * bdd * cb * c1 * s2
            - a5 * gdd * cg * c1 * s2
            + a4 * add * cb * s1 * s2
            + a5 * add * cg * s1 * s2
            // line 5
            + 2.0 * d * ad * t1d * m * c1 * c2 * c2
            - 2.0 * a4 * ad * bd * sb * s1 * s2
            - 2.0 * a5 * ad * gd * sg * s1 * s2
            + d * ad * ad * m * c1 * c1 * c2 * s2);
    // right-hand side zeta6 = 0
    let rhs10 = 0.0;
    lhs10 - rhs10
}
