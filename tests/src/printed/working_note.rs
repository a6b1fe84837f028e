//! Printed equations of O. Egeland, "Crane-Load Dynamics and Control",
//! working note, NTNU, 9 November 2018.
//!
//! Equations of motion, each as its residual `lhs - rhs` (zero on the true
//! motion if the printed equation is right):
//! - 2.2 simple pendulum: (2), (10)
//! - 2.3 pendulum with moving attachment point: (18), (19)
//! - 2.8 pendulum with varying rope length: (57), (58)
//! - 3.1 spherical pendulum with Euler angles: (73), (74), (75), (76)
//! - 3.2 spherical pendulum with moving point of attachment: (109)-(110),
//!   (111)-(112), (113), (114)-(115)
//!
//! Energies as printed: 2.2 (4)-(5), 2.3 (13) and its U, 2.8 (52) and its U,
//! 3.1 (64)-(65), (66), its U and the Lagrangian (67), 3.2 (81)-(84), its U
//! and the Lagrangian (85)-(89).
//!
//! Frame: z points vertically upwards. Symbols are the note's: m load mass,
//! L rope length, g gravity, theta pendulum angle about the y axis, phi_x and
//! phi_y the Euler angles of section 3, (x0, y0, z0) the attachment point.
//! A suffix `_d` is one time derivative, `_dd` two.
//!
//! Nothing is corrected: where the printed text is wrong the function returns
//! what is printed and its doc says so (see docs/errata.md).
#![allow(non_snake_case)]

// ---------------------------------------------------------------------------
// 2.2 Lagrange formulation of simple pendulum
// ---------------------------------------------------------------------------

/// Section 2.1, eq. (2): theta'' + (g/L) sin theta = 0. Residual
/// theta'' + (g/L) sin theta.
pub fn eq2_residual(L: f64, g: f64, theta: f64, theta_dd: f64) -> f64 {
    theta_dd + g / L * theta.sin()
}

/// Section 2.2, eq. (10): m L^2 theta'' + m g L sin theta = 0. Residual
/// m L^2 theta'' + m g L sin theta.
pub fn eq10_residual(m: f64, L: f64, g: f64, theta: f64, theta_dd: f64) -> f64 {
    m * L * L * theta_dd + m * g * L * theta.sin()
}

/// Section 2.2, eq. (4): K = 1/2 m (x'^2 + z'^2) = 1/2 m L^2 theta'^2
/// (the right-hand form).
pub fn kinetic_energy_eq4(m: f64, L: f64, theta_d: f64) -> f64 {
    0.5 * m * L * L * theta_d * theta_d
}

/// Section 2.2, eq. (5): U = m g (L + z) = m g L (1 - cos theta)
/// (the right-hand form).
pub fn potential_energy_eq5(m: f64, g: f64, L: f64, theta: f64) -> f64 {
    m * g * L * (1.0 - theta.cos())
}

// ---------------------------------------------------------------------------
// 2.3 Pendulum with moving attachment point
// ---------------------------------------------------------------------------

/// Section 2.3, eq. (18): m L^2 theta'' - m L x0'' cos theta + m g L sin theta = 0.
/// Residual is the left-hand side.
pub fn eq18_residual(m: f64, L: f64, g: f64, theta: f64, theta_dd: f64, x0_dd: f64) -> f64 {
    m * L * L * theta_dd - m * L * x0_dd * theta.cos() + m * g * L * theta.sin()
}

/// Section 2.3, eq. (19): theta'' + omega0^2 sin theta = (1/L) x0'' cos theta,
/// with omega0^2 = g/L from eq. (3). Residual
/// theta'' + (g/L) sin theta - (1/L) x0'' cos theta.
pub fn eq19_residual(L: f64, g: f64, theta: f64, theta_dd: f64, x0_dd: f64) -> f64 {
    let omega0_sq = g / L;
    theta_dd + omega0_sq * theta.sin() - 1.0 / L * x0_dd * theta.cos()
}

/// Section 2.3, eq. (13):
/// K = 1/2 m L^2 theta'^2 - m L x0' theta' cos theta + 1/2 m x0'^2.
pub fn kinetic_energy_eq13(m: f64, L: f64, theta: f64, theta_d: f64, x0_d: f64) -> f64 {
    0.5 * m * L * L * theta_d * theta_d - m * L * x0_d * theta_d * theta.cos()
        + 0.5 * m * x0_d * x0_d
}

/// Section 2.3, the potential energy printed after eq. (13):
/// U = m g L (1 - cos theta).
pub fn potential_energy_sec2_3(m: f64, g: f64, L: f64, theta: f64) -> f64 {
    m * g * L * (1.0 - theta.cos())
}

// ---------------------------------------------------------------------------
// 2.8 Pendulum with varying rope length
// ---------------------------------------------------------------------------

/// State of section 2.8: the attachment point moves along x and the rope
/// length L varies.
#[derive(Clone, Copy, Debug)]
pub struct VaryingRope {
    pub theta: f64,
    pub theta_d: f64,
    pub theta_dd: f64,
    /// rope length L
    pub L: f64,
    /// L'
    pub L_d: f64,
    pub x0_d: f64,
    pub x0_dd: f64,
}

/// Section 2.8, eq. (57):
/// m L^2 theta'' - m L x0'' cos theta + 2 m L L' theta' + m g L sin theta = 0.
/// Residual is the left-hand side.
pub fn eq57_residual(m: f64, g: f64, s: &VaryingRope) -> f64 {
    let L = s.L;
    m * L * L * s.theta_dd - m * L * s.x0_dd * s.theta.cos()
        + 2.0 * m * L * s.L_d * s.theta_d
        + m * g * L * s.theta.sin()
}

/// Section 2.8, eq. (58):
/// theta'' - (1/L) x0'' cos theta + (g/L) sin theta = -(2/L) L' theta'.
/// Residual theta'' - (1/L) x0'' cos theta + (g/L) sin theta + (2/L) L' theta'.
pub fn eq58_residual(g: f64, s: &VaryingRope) -> f64 {
    let L = s.L;
    s.theta_dd - 1.0 / L * s.x0_dd * s.theta.cos()
        + g / L * s.theta.sin()
        + 2.0 / L * s.L_d * s.theta_d
}

/// Section 2.8, eq. (52):
/// K = 1/2 m L^2 theta'^2 - m L x0' theta' cos theta - m x0' L' sin theta
///     + 1/2 m x0'^2 + 1/2 m L'^2.
pub fn kinetic_energy_eq52(m: f64, s: &VaryingRope) -> f64 {
    let (L, Ld) = (s.L, s.L_d);
    0.5 * m * L * L * s.theta_d * s.theta_d
        - m * L * s.x0_d * s.theta_d * s.theta.cos()
        - m * s.x0_d * Ld * s.theta.sin()
        + 0.5 * m * s.x0_d * s.x0_d
        + 0.5 * m * Ld * Ld
}

/// Section 2.8, the potential energy printed after eq. (52):
/// U = m g L (1 - cos theta).
///
/// As printed, with the varying L. This is not the load's potential energy
/// m g z = -m g L cos theta (plus a constant): it differs by m g L(t). The
/// theta equation (57) is unaffected, but as an energy, or with L as a
/// generalized coordinate, it is wrong (see the errata draft).
pub fn potential_energy_sec2_8(m: f64, g: f64, s: &VaryingRope) -> f64 {
    m * g * s.L * (1.0 - s.theta.cos())
}

// ---------------------------------------------------------------------------
// 3.1 Simple spherical pendulum model with Euler angles
// ---------------------------------------------------------------------------

/// Euler-angle state of section 3.1 (rotation phi_x about x, then phi_y about
/// the resulting y axis).
#[derive(Clone, Copy, Debug)]
pub struct Spherical {
    pub phi_x: f64,
    pub phi_y: f64,
    pub phi_x_d: f64,
    pub phi_y_d: f64,
    pub phi_x_dd: f64,
    pub phi_y_dd: f64,
}

/// Section 3.1, eq. (73):
/// m L^2 phi_x'' cos^2 phi_y - 2 m L^2 phi_x' phi_y' sin phi_y cos phi_y
///     = -m g L sin phi_x cos phi_y.
pub fn eq73_residual(m: f64, L: f64, g: f64, s: &Spherical) -> f64 {
    let (sx, sy, cy) = (s.phi_x.sin(), s.phi_y.sin(), s.phi_y.cos());
    let lhs = m * L * L * s.phi_x_dd * cy * cy - 2.0 * m * L * L * s.phi_x_d * s.phi_y_d * sy * cy;
    let rhs = -m * g * L * sx * cy;
    lhs - rhs
}

/// Section 3.1, eq. (74):
/// m L^2 phi_y'' + m L^2 phi_x'^2 sin phi_y cos phi_y = -m g L cos phi_x sin phi_y.
pub fn eq74_residual(m: f64, L: f64, g: f64, s: &Spherical) -> f64 {
    let (cx, sy, cy) = (s.phi_x.cos(), s.phi_y.sin(), s.phi_y.cos());
    let lhs = m * L * L * s.phi_y_dd + m * L * L * s.phi_x_d * s.phi_x_d * sy * cy;
    let rhs = -m * g * L * cx * sy;
    lhs - rhs
}

/// Section 3.1, eq. (75):
/// phi_x'' cos phi_y + (g/L) sin phi_x = 2 phi_x' phi_y' sin phi_y.
pub fn eq75_residual(L: f64, g: f64, s: &Spherical) -> f64 {
    let (sx, sy, cy) = (s.phi_x.sin(), s.phi_y.sin(), s.phi_y.cos());
    let lhs = s.phi_x_dd * cy + g / L * sx;
    let rhs = 2.0 * s.phi_x_d * s.phi_y_d * sy;
    lhs - rhs
}

/// Section 3.1, eq. (76):
/// phi_y'' + (g/L) cos phi_x sin phi_y = -phi_x'^2 sin phi_y cos phi_y.
pub fn eq76_residual(L: f64, g: f64, s: &Spherical) -> f64 {
    let (cx, sy, cy) = (s.phi_x.cos(), s.phi_y.sin(), s.phi_y.cos());
    let lhs = s.phi_y_dd + g / L * cx * sy;
    let rhs = -s.phi_x_d * s.phi_x_d * sy * cy;
    lhs - rhs
}

/// Section 3.1, eqs. (64)-(65), the unsimplified form:
/// 2K/(m L^2) = phi_y'^2 cos^2 phi_y + phi_x'^2 (sin^2 phi_x + cos^2 phi_x) cos^2 phi_y
///            + phi_y'^2 (sin^2 phi_x + cos^2 phi_x) sin^2 phi_y
///            - 2 phi_x' phi_y' (cos phi_x sin phi_x cos phi_y sin phi_y)
///            + 2 phi_x' phi_y' (cos phi_x sin phi_x cos phi_y sin phi_y).
/// Returns K. Only `phi_x`, `phi_y` and the first derivatives are used.
pub fn kinetic_energy_eq64_65(m: f64, L: f64, s: &Spherical) -> f64 {
    let (sx, cx, sy, cy) = (s.phi_x.sin(), s.phi_x.cos(), s.phi_y.sin(), s.phi_y.cos());
    let (wx, wy) = (s.phi_x_d, s.phi_y_d);
    let two_k_over_ml2 = wy * wy * cy * cy
        + wx * wx * (sx * sx + cx * cx) * cy * cy
        + wy * wy * (sx * sx + cx * cx) * sy * sy
        - 2.0 * wx * wy * (cx * sx * cy * sy)
        + 2.0 * wx * wy * (cx * sx * cy * sy);
    0.5 * m * L * L * two_k_over_ml2
}

/// Section 3.1, eq. (66): 2K/(m L^2) = phi_x'^2 cos^2 phi_y + phi_y'^2, so
/// K = 1/2 m L^2 (phi_x'^2 cos^2 phi_y + phi_y'^2).
pub fn kinetic_energy_eq66(m: f64, L: f64, s: &Spherical) -> f64 {
    let cy = s.phi_y.cos();
    0.5 * m * L * L * (s.phi_x_d * s.phi_x_d * cy * cy + s.phi_y_d * s.phi_y_d)
}

/// Section 3.1, the potential energy printed before eq. (67):
/// U = -m g L (cos phi_x cos phi_y - 1).
pub fn potential_energy_sec3_1(m: f64, g: f64, L: f64, s: &Spherical) -> f64 {
    -m * g * L * (s.phi_x.cos() * s.phi_y.cos() - 1.0)
}

/// Section 3.1, eq. (67):
/// Lagrangian = 1/2 m L^2 (phi_x'^2 cos^2 phi_y + phi_y'^2) + m g L (cos phi_x cos phi_y - 1).
pub fn lagrangian_eq67(m: f64, L: f64, g: f64, s: &Spherical) -> f64 {
    let cy = s.phi_y.cos();
    0.5 * m * L * L * (s.phi_x_d * s.phi_x_d * cy * cy + s.phi_y_d * s.phi_y_d)
        + m * g * L * (s.phi_x.cos() * cy - 1.0)
}

// ---------------------------------------------------------------------------
// 3.2 Spherical pendulum model with moving point of attachment
// ---------------------------------------------------------------------------

/// State of section 3.2: Euler angles plus the motion of the attachment
/// point (x0, y0, z0). The positions x0, y0, z0 themselves do not enter any
/// printed equation.
#[derive(Clone, Copy, Debug)]
pub struct SphericalMovingAttachment {
    pub phi_x: f64,
    pub phi_y: f64,
    pub phi_x_d: f64,
    pub phi_y_d: f64,
    pub phi_x_dd: f64,
    pub phi_y_dd: f64,
    pub x0_d: f64,
    pub y0_d: f64,
    pub z0_d: f64,
    pub x0_dd: f64,
    pub y0_dd: f64,
    pub z0_dd: f64,
}

/// Section 3.2, eqs. (109)-(110):
/// m L^2 phi_x'' cos^2 phi_y = -m L y0'' cos phi_x cos phi_y - m L z0'' sin phi_x cos phi_y
///                           + 2 m L^2 phi_x' phi_y' sin phi_y cos phi_y
///                           - m g L sin phi_x cos phi_y.
pub fn eq109_110_residual(m: f64, L: f64, g: f64, s: &SphericalMovingAttachment) -> f64 {
    let (sx, cx, sy, cy) = (s.phi_x.sin(), s.phi_x.cos(), s.phi_y.sin(), s.phi_y.cos());
    let lhs = m * L * L * s.phi_x_dd * cy * cy;
    let rhs = -m * L * s.y0_dd * cx * cy - m * L * s.z0_dd * sx * cy
        + 2.0 * m * L * L * s.phi_x_d * s.phi_y_d * sy * cy
        - m * g * L * sx * cy;
    lhs - rhs
}

/// Section 3.2, eqs. (111)-(112):
/// m L^2 phi_y'' = m L x0'' cos phi_y + m L y0'' sin phi_x sin phi_y
///               - m L z0'' cos phi_x sin phi_y
///               - m L^2 phi_x'^2 sin phi_y cos phi_y - m g L cos phi_x sin phi_y.
pub fn eq111_112_residual(m: f64, L: f64, g: f64, s: &SphericalMovingAttachment) -> f64 {
    let (sx, cx, sy, cy) = (s.phi_x.sin(), s.phi_x.cos(), s.phi_y.sin(), s.phi_y.cos());
    let lhs = m * L * L * s.phi_y_dd;
    let rhs = m * L * s.x0_dd * cy + m * L * s.y0_dd * sx * sy
        - m * L * s.z0_dd * cx * sy
        - m * L * L * s.phi_x_d * s.phi_x_d * sy * cy
        - m * g * L * cx * sy;
    lhs - rhs
}

/// Section 3.2, eq. (113):
/// phi_x'' cos phi_y + (g/L) sin phi_x
///     = 2 phi_x' phi_y' sin phi_y - (1/L) y0'' cos phi_x - (1/L) z0'' sin phi_x.
pub fn eq113_residual(L: f64, g: f64, s: &SphericalMovingAttachment) -> f64 {
    let (sx, cx, sy, cy) = (s.phi_x.sin(), s.phi_x.cos(), s.phi_y.sin(), s.phi_y.cos());
    let lhs = s.phi_x_dd * cy + g / L * sx;
    let rhs = 2.0 * s.phi_x_d * s.phi_y_d * sy - 1.0 / L * s.y0_dd * cx - 1.0 / L * s.z0_dd * sx;
    lhs - rhs
}

/// Section 3.2, eqs. (114)-(115):
/// phi_y'' + (g/L) cos phi_x sin phi_y = -phi_x'^2 sin phi_y cos phi_y
///     + (1/L) x0'' cos phi_y + (1/L) y0'' sin phi_x sin phi_y - (1/L) z0'' cos phi_x sin phi_y.
pub fn eq114_115_residual(L: f64, g: f64, s: &SphericalMovingAttachment) -> f64 {
    let (sx, cx, sy, cy) = (s.phi_x.sin(), s.phi_x.cos(), s.phi_y.sin(), s.phi_y.cos());
    let lhs = s.phi_y_dd + g / L * cx * sy;
    let rhs =
        -s.phi_x_d * s.phi_x_d * sy * cy + 1.0 / L * s.x0_dd * cy + 1.0 / L * s.y0_dd * sx * sy
            - 1.0 / L * s.z0_dd * cx * sy;
    lhs - rhs
}

/// Section 3.2, eqs. (81)-(84):
/// K = 1/2 m L^2 (phi_x'^2 cos^2 phi_y + phi_y'^2) + 1/2 m (x0'^2 + y0'^2 + z0'^2)
///   - m L x0' phi_y' cos phi_y
///   + m L y0' (phi_x' cos phi_x cos phi_y - phi_y' sin phi_x sin phi_y)
///   + m L z0' (phi_x' sin phi_x cos phi_y + phi_y' cos phi_x sin phi_y).
pub fn kinetic_energy_eq81_84(m: f64, L: f64, s: &SphericalMovingAttachment) -> f64 {
    let (sx, cx, sy, cy) = (s.phi_x.sin(), s.phi_x.cos(), s.phi_y.sin(), s.phi_y.cos());
    let (wx, wy) = (s.phi_x_d, s.phi_y_d);
    0.5 * m * L * L * (wx * wx * cy * cy + wy * wy)
        + 0.5 * m * (s.x0_d * s.x0_d + s.y0_d * s.y0_d + s.z0_d * s.z0_d)
        - m * L * s.x0_d * wy * cy
        + m * L * s.y0_d * (wx * cx * cy - wy * sx * sy)
        + m * L * s.z0_d * (wx * sx * cy + wy * cx * sy)
}

/// Section 3.2, the potential energy printed after eq. (84):
/// U = -m g L (cos phi_x cos phi_y - 1).
///
/// As printed: it has no m g z0 term although z0 moves (z0'' enters
/// (109)-(115)). The equations of motion are unaffected when z0 is a given
/// function of time, but it is not the load's potential energy (see the
/// errata draft).
pub fn potential_energy_sec3_2(m: f64, g: f64, L: f64, s: &SphericalMovingAttachment) -> f64 {
    -m * g * L * (s.phi_x.cos() * s.phi_y.cos() - 1.0)
}

/// Section 3.2, eqs. (85)-(89): the Lagrangian, (81)-(84) plus
/// m g L (cos phi_x cos phi_y - 1). Conversion noise read through: (89)
/// reads "m q L", which is m g L.
pub fn lagrangian_eq85_89(m: f64, L: f64, g: f64, s: &SphericalMovingAttachment) -> f64 {
    kinetic_energy_eq81_84(m, L, s) + m * g * L * (s.phi_x.cos() * s.phi_y.cos() - 1.0)
}
