// @generated from models/bifilar_crane_payload.toml by `cargo run --release -p build-tools -- generate`.
// Do not edit: change the model file and regenerate. `cargo run --release -p build-tools -- check` fails while this file is stale.

//! Bifilar crane payload (sway and skew) on a translating and rotating cart.
//!
//! Source: Cibicik, Myhre, Egeland: Modeling and Control of a Bifilar Crane Payload, eqs. (1)-(19), (27)-(35), Table I.
//!
//! Generated from `models/bifilar_crane_payload.toml`.
//!
//! # Equations of motion
//!
//! M(q) q̈ + C(q, q̇) q̇ + G(q) = τ(q, q̇, u) with q = (phi, psi, theta, x, y, z, alpha), as derived, before factoring (`x_dot` is the velocity of `x`; entries not listed are zero).
//!
//! M, the mass matrix (symmetric: its upper triangle):
//!
//! ```text
//! M[0][0] = h0^2*m1 + 1/12*m1*l_p^2 - 1/12*m1*l_p^2*cos(theta)^2
//! M[0][1] = -1/12*m1*l_p^2*cos(phi)*sin(theta)*cos(theta)
//! M[0][3] = -h0*m1*sin(alpha)*cos(phi) + h0*m1*cos(alpha)*sin(psi)*sin(phi)
//! M[0][4] = h0*m1*sin(alpha)*sin(psi)*sin(phi) + h0*m1*cos(alpha)*cos(phi)
//! M[0][5] = h0*m1*cos(psi)*sin(phi)
//! M[0][6] = -h0^2*m1*sin(psi) - 1/12*m1*l_p^2*sin(psi) + 1/12*m1*l_p^2*sin(psi)*cos(theta)^2
//!           - 1/12*m1*l_p^2*cos(psi)*sin(phi)*sin(theta)*cos(theta)
//! M[1][1] = h0^2*m1*cos(phi)^2 + 1/12*m1*l_p^2 - 1/12*m1*l_p^2*cos(phi)^2
//!           + 1/12*m1*l_p^2*cos(phi)^2*cos(theta)^2
//! M[1][2] = -1/12*m1*l_p^2*sin(phi)
//! M[1][3] = -h0*m1*cos(alpha)*cos(psi)*cos(phi)
//! M[1][4] = -h0*m1*sin(alpha)*cos(psi)*cos(phi)
//! M[1][5] = h0*m1*sin(psi)*cos(phi)
//! M[1][6] = h0^2*m1*cos(psi)*sin(phi)*cos(phi)
//!           + 1/12*m1*l_p^2*sin(psi)*cos(phi)*sin(theta)*cos(theta)
//!           - 1/12*m1*l_p^2*cos(psi)*sin(phi)*cos(phi)
//!           + 1/12*m1*l_p^2*cos(psi)*sin(phi)*cos(phi)*cos(theta)^2
//! M[2][2] = 1/12*m1*l_p^2
//! M[2][6] = 1/12*m1*l_p^2*cos(psi)*cos(phi)
//! M[3][3] = m1 + m2
//! M[3][6] = h0*m1*sin(alpha)*sin(psi)*cos(phi) - h0*m1*cos(alpha)*sin(phi)
//! M[4][4] = m1 + m2
//! M[4][6] = -h0*m1*sin(alpha)*sin(phi) - h0*m1*cos(alpha)*sin(psi)*cos(phi)
//! M[5][5] = m1 + m2
//! M[6][6] = h0^2*m1 - h0^2*m1*cos(psi)^2*cos(phi)^2 + 1/12*m1*l_p^2
//!           + 1/6*m1*l_p^2*sin(psi)*cos(psi)*sin(phi)*sin(theta)*cos(theta)
//!           - 1/12*m1*l_p^2*cos(psi)^2 + 1/12*m1*l_p^2*cos(psi)^2*cos(phi)^2
//!           - 1/12*m1*l_p^2*cos(psi)^2*cos(phi)^2*cos(theta)^2
//!           + 1/6*m1*l_p^2*cos(psi)^2*cos(theta)^2 - 1/12*m1*l_p^2*cos(theta)^2 + 1/12*m2*l_c^2
//! ```
//!
//! C q̇, the Coriolis and centrifugal forces (C from Christoffel symbols):
//!
//! ```text
//! Cqd[0] = 1/6*phi_dot*theta_dot*m1*l_p^2*sin(theta)*cos(theta)
//!          + 1/6*psi_dot*theta_dot*m1*l_p^2*cos(phi)
//!          - 1/6*psi_dot*theta_dot*m1*l_p^2*cos(phi)*cos(theta)^2
//!          - 2*psi_dot*alpha_dot*h0^2*m1*cos(psi)*cos(phi)^2
//!          + 1/6*psi_dot*alpha_dot*m1*l_p^2*sin(psi)*sin(phi)*sin(theta)*cos(theta)
//!          - 1/6*psi_dot*alpha_dot*m1*l_p^2*cos(psi)
//!          + 1/6*psi_dot*alpha_dot*m1*l_p^2*cos(psi)*cos(phi)^2
//!          - 1/6*psi_dot*alpha_dot*m1*l_p^2*cos(psi)*cos(phi)^2*cos(theta)^2
//!          + 1/6*psi_dot*alpha_dot*m1*l_p^2*cos(psi)*cos(theta)^2
//!          + psi_dot^2*h0^2*m1*sin(phi)*cos(phi) - 1/12*psi_dot^2*m1*l_p^2*sin(phi)*cos(phi)
//!          + 1/12*psi_dot^2*m1*l_p^2*sin(phi)*cos(phi)*cos(theta)^2
//!          - 1/6*theta_dot*alpha_dot*m1*l_p^2*sin(psi)*sin(theta)*cos(theta)
//!          + 1/6*theta_dot*alpha_dot*m1*l_p^2*cos(psi)*sin(phi)
//!          - 1/6*theta_dot*alpha_dot*m1*l_p^2*cos(psi)*sin(phi)*cos(theta)^2
//!          - alpha_dot^2*h0^2*m1*cos(psi)^2*sin(phi)*cos(phi)
//!          - 1/12*alpha_dot^2*m1*l_p^2*sin(psi)*cos(psi)*cos(phi)*sin(theta)*cos(theta)
//!          + 1/12*alpha_dot^2*m1*l_p^2*cos(psi)^2*sin(phi)*cos(phi)
//!          - 1/12*alpha_dot^2*m1*l_p^2*cos(psi)^2*sin(phi)*cos(phi)*cos(theta)^2
//! Cqd[1] = -2*phi_dot*psi_dot*h0^2*m1*sin(phi)*cos(phi)
//!          + 1/6*phi_dot*psi_dot*m1*l_p^2*sin(phi)*cos(phi)
//!          - 1/6*phi_dot*psi_dot*m1*l_p^2*sin(phi)*cos(phi)*cos(theta)^2
//!          - 1/6*phi_dot*theta_dot*m1*l_p^2*cos(phi)*cos(theta)^2
//!          + 2*phi_dot*alpha_dot*h0^2*m1*cos(psi)*cos(phi)^2
//!          - 1/6*phi_dot*alpha_dot*m1*l_p^2*sin(psi)*sin(phi)*sin(theta)*cos(theta)
//!          + 1/6*phi_dot*alpha_dot*m1*l_p^2*cos(psi)
//!          - 1/6*phi_dot*alpha_dot*m1*l_p^2*cos(psi)*cos(phi)^2
//!          + 1/6*phi_dot*alpha_dot*m1*l_p^2*cos(psi)*cos(phi)^2*cos(theta)^2
//!          - 1/6*phi_dot*alpha_dot*m1*l_p^2*cos(psi)*cos(theta)^2
//!          + 1/12*phi_dot^2*m1*l_p^2*sin(phi)*sin(theta)*cos(theta)
//!          - 1/6*psi_dot*theta_dot*m1*l_p^2*cos(phi)^2*sin(theta)*cos(theta)
//!          + 1/6*theta_dot*alpha_dot*m1*l_p^2*sin(psi)*cos(phi)*cos(theta)^2
//!          - 1/6*theta_dot*alpha_dot*m1*l_p^2*cos(psi)*sin(phi)*cos(phi)*sin(theta)*cos(theta)
//!          - alpha_dot^2*h0^2*m1*sin(psi)*cos(psi)*cos(phi)^2
//!          - 1/12*alpha_dot^2*m1*l_p^2*sin(psi)*cos(psi)
//!          + 1/12*alpha_dot^2*m1*l_p^2*sin(psi)*cos(psi)*cos(phi)^2
//!          - 1/12*alpha_dot^2*m1*l_p^2*sin(psi)*cos(psi)*cos(phi)^2*cos(theta)^2
//!          + 1/6*alpha_dot^2*m1*l_p^2*sin(psi)*cos(psi)*cos(theta)^2
//!          - 1/6*alpha_dot^2*m1*l_p^2*cos(psi)^2*sin(phi)*sin(theta)*cos(theta)
//!          + 1/12*alpha_dot^2*m1*l_p^2*sin(phi)*sin(theta)*cos(theta)
//! Cqd[2] = -1/6*phi_dot*psi_dot*m1*l_p^2*cos(phi)
//!          + 1/6*phi_dot*psi_dot*m1*l_p^2*cos(phi)*cos(theta)^2
//!          + 1/6*phi_dot*alpha_dot*m1*l_p^2*sin(psi)*sin(theta)*cos(theta)
//!          - 1/6*phi_dot*alpha_dot*m1*l_p^2*cos(psi)*sin(phi)
//!          + 1/6*phi_dot*alpha_dot*m1*l_p^2*cos(psi)*sin(phi)*cos(theta)^2
//!          - 1/12*phi_dot^2*m1*l_p^2*sin(theta)*cos(theta)
//!          - 1/6*psi_dot*alpha_dot*m1*l_p^2*sin(psi)*cos(phi)*cos(theta)^2
//!          + 1/6*psi_dot*alpha_dot*m1*l_p^2*cos(psi)*sin(phi)*cos(phi)*sin(theta)*cos(theta)
//!          + 1/12*psi_dot^2*m1*l_p^2*cos(phi)^2*sin(theta)*cos(theta)
//!          + 1/12*alpha_dot^2*m1*l_p^2*sin(psi)*cos(psi)*sin(phi)
//!          - 1/6*alpha_dot^2*m1*l_p^2*sin(psi)*cos(psi)*sin(phi)*cos(theta)^2
//!          - 1/12*alpha_dot^2*m1*l_p^2*cos(psi)^2*cos(phi)^2*sin(theta)*cos(theta)
//!          + 1/6*alpha_dot^2*m1*l_p^2*cos(psi)^2*sin(theta)*cos(theta)
//!          - 1/12*alpha_dot^2*m1*l_p^2*sin(theta)*cos(theta)
//! Cqd[3] = 2*phi_dot*psi_dot*h0*m1*cos(alpha)*cos(psi)*sin(phi)
//!          - 2*phi_dot*alpha_dot*h0*m1*sin(alpha)*sin(psi)*sin(phi)
//!          - 2*phi_dot*alpha_dot*h0*m1*cos(alpha)*cos(phi) + phi_dot^2*h0*m1*sin(alpha)*sin(phi)
//!          + phi_dot^2*h0*m1*cos(alpha)*sin(psi)*cos(phi)
//!          + 2*psi_dot*alpha_dot*h0*m1*sin(alpha)*cos(psi)*cos(phi)
//!          + psi_dot^2*h0*m1*cos(alpha)*sin(psi)*cos(phi) + alpha_dot^2*h0*m1*sin(alpha)*sin(phi)
//!          + alpha_dot^2*h0*m1*cos(alpha)*sin(psi)*cos(phi)
//! Cqd[4] = 2*phi_dot*psi_dot*h0*m1*sin(alpha)*cos(psi)*sin(phi)
//!          - 2*phi_dot*alpha_dot*h0*m1*sin(alpha)*cos(phi)
//!          + 2*phi_dot*alpha_dot*h0*m1*cos(alpha)*sin(psi)*sin(phi)
//!          + phi_dot^2*h0*m1*sin(alpha)*sin(psi)*cos(phi) - phi_dot^2*h0*m1*cos(alpha)*sin(phi)
//!          - 2*psi_dot*alpha_dot*h0*m1*cos(alpha)*cos(psi)*cos(phi)
//!          + psi_dot^2*h0*m1*sin(alpha)*sin(psi)*cos(phi)
//!          + alpha_dot^2*h0*m1*sin(alpha)*sin(psi)*cos(phi)
//!          - alpha_dot^2*h0*m1*cos(alpha)*sin(phi)
//! Cqd[5] = -2*phi_dot*psi_dot*h0*m1*sin(psi)*sin(phi) + phi_dot^2*h0*m1*cos(psi)*cos(phi)
//!          + psi_dot^2*h0*m1*cos(psi)*cos(phi)
//! Cqd[6] = -2*phi_dot*psi_dot*h0^2*m1*cos(psi) + 2*phi_dot*psi_dot*h0^2*m1*cos(psi)*cos(phi)^2
//!          - 1/6*phi_dot*psi_dot*m1*l_p^2*cos(psi)*cos(phi)^2
//!          + 1/6*phi_dot*psi_dot*m1*l_p^2*cos(psi)*cos(phi)^2*cos(theta)^2
//!          - 1/6*phi_dot*theta_dot*m1*l_p^2*sin(psi)*sin(theta)*cos(theta)
//!          - 1/6*phi_dot*theta_dot*m1*l_p^2*cos(psi)*sin(phi)*cos(theta)^2
//!          + 2*phi_dot*alpha_dot*h0^2*m1*cos(psi)^2*sin(phi)*cos(phi)
//!          + 1/6*phi_dot*alpha_dot*m1*l_p^2*sin(psi)*cos(psi)*cos(phi)*sin(theta)*cos(theta)
//!          - 1/6*phi_dot*alpha_dot*m1*l_p^2*cos(psi)^2*sin(phi)*cos(phi)
//!          + 1/6*phi_dot*alpha_dot*m1*l_p^2*cos(psi)^2*sin(phi)*cos(phi)*cos(theta)^2
//!          - 1/12*phi_dot^2*m1*l_p^2*cos(psi)*cos(phi)*sin(theta)*cos(theta)
//!          - 1/6*psi_dot*theta_dot*m1*l_p^2*sin(psi)*cos(phi)
//!          + 1/6*psi_dot*theta_dot*m1*l_p^2*sin(psi)*cos(phi)*cos(theta)^2
//!          - 1/6*psi_dot*theta_dot*m1*l_p^2*cos(psi)*sin(phi)*cos(phi)*sin(theta)*cos(theta)
//!          + 2*psi_dot*alpha_dot*h0^2*m1*sin(psi)*cos(psi)*cos(phi)^2
//!          + 1/6*psi_dot*alpha_dot*m1*l_p^2*sin(psi)*cos(psi)
//!          - 1/6*psi_dot*alpha_dot*m1*l_p^2*sin(psi)*cos(psi)*cos(phi)^2
//!          + 1/6*psi_dot*alpha_dot*m1*l_p^2*sin(psi)*cos(psi)*cos(phi)^2*cos(theta)^2
//!          - 1/3*psi_dot*alpha_dot*m1*l_p^2*sin(psi)*cos(psi)*cos(theta)^2
//!          + 1/3*psi_dot*alpha_dot*m1*l_p^2*cos(psi)^2*sin(phi)*sin(theta)*cos(theta)
//!          - 1/6*psi_dot*alpha_dot*m1*l_p^2*sin(phi)*sin(theta)*cos(theta)
//!          - psi_dot^2*h0^2*m1*sin(psi)*sin(phi)*cos(phi)
//!          + 1/12*psi_dot^2*m1*l_p^2*sin(psi)*sin(phi)*cos(phi)
//!          - 1/12*psi_dot^2*m1*l_p^2*sin(psi)*sin(phi)*cos(phi)*cos(theta)^2
//!          + 1/12*psi_dot^2*m1*l_p^2*cos(psi)*cos(phi)*sin(theta)*cos(theta)
//!          - 1/6*theta_dot*alpha_dot*m1*l_p^2*sin(psi)*cos(psi)*sin(phi)
//!          + 1/3*theta_dot*alpha_dot*m1*l_p^2*sin(psi)*cos(psi)*sin(phi)*cos(theta)^2
//!          + 1/6*theta_dot*alpha_dot*m1*l_p^2*cos(psi)^2*cos(phi)^2*sin(theta)*cos(theta)
//!          - 1/3*theta_dot*alpha_dot*m1*l_p^2*cos(psi)^2*sin(theta)*cos(theta)
//!          + 1/6*theta_dot*alpha_dot*m1*l_p^2*sin(theta)*cos(theta)
//! ```
//!
//! G = ∂V/∂q, the gravity vector:
//!
//! ```text
//! G[0] = 1/2*m1*g*cos(psi)*sin(phi)*(2*b*c*cos(psi)*cos(theta) - b^2 - 2*c*a*cbeta*cos(psi)
//!        - 2*c*a*sbeta*sin(psi) + c^2 - c^2*cos(psi)^2 + a^2)^(1/2)
//!        + 1/2*m1*g*cos(psi)*sin(phi)*(2*b*c*cos(psi)*cos(theta) - b^2 - 2*c*a*cbeta*cos(psi)
//!        + 2*c*a*sbeta*sin(psi) + c^2 - c^2*cos(psi)^2 + a^2)^(1/2)
//! G[1] = 1/2*b*c*m1*g*sin(psi)*cos(psi)*cos(phi)*cos(theta)*(2*b*c*cos(psi)*cos(theta) - b^2
//!        - 2*c*a*cbeta*cos(psi) - 2*c*a*sbeta*sin(psi) + c^2 - c^2*cos(psi)^2 + a^2)^(1/2)^-1
//!        + 1/2*b*c*m1*g*sin(psi)*cos(psi)*cos(phi)*cos(theta)*(2*b*c*cos(psi)*cos(theta) - b^2
//!        - 2*c*a*cbeta*cos(psi) + 2*c*a*sbeta*sin(psi) + c^2 - c^2*cos(psi)^2 + a^2)^(1/2)^-1
//!        - 1/2*c*m1*g*a*cbeta*sin(psi)*cos(psi)*cos(phi)*(2*b*c*cos(psi)*cos(theta) - b^2
//!        - 2*c*a*cbeta*cos(psi) - 2*c*a*sbeta*sin(psi) + c^2 - c^2*cos(psi)^2 + a^2)^(1/2)^-1
//!        - 1/2*c*m1*g*a*cbeta*sin(psi)*cos(psi)*cos(phi)*(2*b*c*cos(psi)*cos(theta) - b^2
//!        - 2*c*a*cbeta*cos(psi) + 2*c*a*sbeta*sin(psi) + c^2 - c^2*cos(psi)^2 + a^2)^(1/2)^-1
//!        + 1/2*c*m1*g*a*sbeta*cos(psi)^2*cos(phi)*(2*b*c*cos(psi)*cos(theta) - b^2
//!        - 2*c*a*cbeta*cos(psi) - 2*c*a*sbeta*sin(psi) + c^2 - c^2*cos(psi)^2 + a^2)^(1/2)^-1
//!        - 1/2*c*m1*g*a*sbeta*cos(psi)^2*cos(phi)*(2*b*c*cos(psi)*cos(theta) - b^2
//!        - 2*c*a*cbeta*cos(psi) + 2*c*a*sbeta*sin(psi) + c^2 - c^2*cos(psi)^2 + a^2)^(1/2)^-1
//!        - 1/2*c^2*m1*g*sin(psi)*cos(psi)^2*cos(phi)*(2*b*c*cos(psi)*cos(theta) - b^2
//!        - 2*c*a*cbeta*cos(psi) - 2*c*a*sbeta*sin(psi) + c^2 - c^2*cos(psi)^2 + a^2)^(1/2)^-1
//!        - 1/2*c^2*m1*g*sin(psi)*cos(psi)^2*cos(phi)*(2*b*c*cos(psi)*cos(theta) - b^2
//!        - 2*c*a*cbeta*cos(psi) + 2*c*a*sbeta*sin(psi) + c^2 - c^2*cos(psi)^2 + a^2)^(1/2)^-1
//!        + 1/2*m1*g*sin(psi)*cos(phi)*(2*b*c*cos(psi)*cos(theta) - b^2 - 2*c*a*cbeta*cos(psi)
//!        - 2*c*a*sbeta*sin(psi) + c^2 - c^2*cos(psi)^2 + a^2)^(1/2)
//!        + 1/2*m1*g*sin(psi)*cos(phi)*(2*b*c*cos(psi)*cos(theta) - b^2 - 2*c*a*cbeta*cos(psi)
//!        + 2*c*a*sbeta*sin(psi) + c^2 - c^2*cos(psi)^2 + a^2)^(1/2)
//! G[2] = 1/2*b*c*m1*g*cos(psi)^2*cos(phi)*sin(theta)*(2*b*c*cos(psi)*cos(theta) - b^2
//!        - 2*c*a*cbeta*cos(psi) - 2*c*a*sbeta*sin(psi) + c^2 - c^2*cos(psi)^2 + a^2)^(1/2)^-1
//!        + 1/2*b*c*m1*g*cos(psi)^2*cos(phi)*sin(theta)*(2*b*c*cos(psi)*cos(theta) - b^2
//!        - 2*c*a*cbeta*cos(psi) + 2*c*a*sbeta*sin(psi) + c^2 - c^2*cos(psi)^2 + a^2)^(1/2)^-1
//! G[5] = m1*g + m2*g
//! ```
//!
//! B, the input map (row: coordinate, column: input):
//!
//! ```text
//! B[3][0] = 1
//! B[4][1] = 1
//! B[5][2] = 1
//! B[6][3] = 1
//! ```
//!
//! τ = B u + Q − ∂D/∂q̇, the generalized forces:
//!
//! ```text
//! tau[3] = tau_1
//! tau[4] = tau_2
//! tau[5] = tau_3
//! tau[6] = tau_4
//! ```

#![allow(non_snake_case, clippy::all)]

use ::crane_models::runtime::{
    lit, CoordinateInfo, ForwardDynamicsDerivatives, InputInfo, Interval,
    LagrangianModel, ModelError, ParameterInfo, zeros,
};
use nalgebra::{DMatrix, RealField, SMatrix, SVector, SimdRealField};

/// Parameter values, with the source's values as defaults.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParameterValues<Real> {
    /// distance from the cart point B to the payload CoG E at rest (Table I) (unit: m).
    pub h0: Real,
    /// half the distance DF = 2b between the cable points on the sheaves, Fig. 3(a), Fig. 5 (Table I) (unit: m).
    pub b: Real,
    /// distance BA = BC from the cart point B to each cable point on the cart, Fig. 3(a) and eq. (11) (Table I) (unit: m).
    pub c: Real,
    /// payload mass, 10 t (Table I) (unit: kg).
    pub m1: Real,
    /// cart mass, 1.0 t (Table I) (unit: kg).
    pub m2: Real,
    /// payload (slender rod) length (Table I; 6.0 in Table II) (unit: m).
    pub l_p: Real,
    /// cart (slender rod) length (Table I) (unit: m).
    pub l_c: Real,
    /// acceleration due to gravity (not given in the paper) (unit: m/s^2).
    pub g: Real,
}

/// The parameters as the functions take them: their values, read through `Deref`
/// (`params.m`) and never written, and what the functions compute from them alone,
/// computed once by [`Params::new`]. Changing a value means building `Params` again,
/// so nothing computed from the values can go stale.
///
/// Derived parameters, computed with the rest:
///
/// - `a = sqrt(h0^2 + b^2)`
/// - `cbeta = b/a`
/// - `sbeta = h0/a`
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params<Real> {
    values: ParameterValues<Real>,
    /// `p0 = 12*h0^2`
    p0: Real,
    /// `p1 = l_p^2`
    p1: Real,
    /// `p2 = m1/12`
    p2: Real,
    /// `p3 = l_p^2*m1/12`
    p3: Real,
    /// `p4 = h0*m1`
    p4: Real,
    /// `p5 = m1 + m2`
    p5: Real,
    /// `p6 = m2*l_c^2`
    p6: Real,
    /// `p7 = 12*h0^2`
    p7: Real,
    /// `a = a`
    a: Real,
    /// `cbeta = cbeta`
    cbeta: Real,
    /// `sbeta = sbeta`
    sbeta: Real,
    /// `p8 = 2*a`
    p8: Real,
    /// `p9 = b^2 - a^2`
    p9: Real,
    /// `p10 = m1*g/2`
    p10: Real,
    /// `p11 = (m1 + m2)*g`
    p11: Real,
    /// `p12 = m1/6`
    p12: Real,
    /// `p13 = a*cbeta`
    p13: Real,
    /// `p14 = a*sbeta`
    p14: Real,
    /// `p15 = b*c`
    p15: Real,
    /// `p16 = sbeta^2`
    p16: Real,
    /// `p17 = 12*h0`
    p17: Real,
    /// `p18 = l_c^2`
    p18: Real,
    /// `p19 = h0^2`
    p19: Real,
    /// `p20 = 6*g`
    p20: Real,
    /// `p21 = 6*c*g`
    p21: Real,
    /// `p22 = 6*h0`
    p22: Real,
    /// `p23 = 6*b*c*g`
    p23: Real,
    /// `p24 = l_p^2*m1/6`
    p24: Real,
    /// `p25 = 2*h0*m1`
    p25: Real,
    /// `p26 = 3*g`
    p26: Real,
}

impl<Real: SimdRealField + Copy> Params<Real> {
    /// The parameters from their values, with everything computed from them alone.
    pub fn new(values: ParameterValues<Real>) -> Self {
        let h0 = values.h0;
        let b = values.b;
        let c = values.c;
        let m1 = values.m1;
        let m2 = values.m2;
        let l_p = values.l_p;
        let l_c = values.l_c;
        let g = values.g;
        let t0 = h0 * h0;
        let t1 = l_p * l_p;
        let t2 = m1 * lit::<Real>(0.08333333333333333);
        let t3 = h0 * m1;
        let t4 = m1 + m2;
        let t5 = l_c * l_c;
        let t6 = h0 * lit::<Real>(12.0);
        let t7 = b * b;
        let a = (t0 + t7).simd_sqrt();
        let t8 = lit::<Real>(1.0) / a;
        let cbeta = b * t8;
        let sbeta = h0 * t8;
        let t9 = m1 * lit::<Real>(0.16666666666666666);
        let t10 = b * c;
        let t11 = g * lit::<Real>(6.0);
        Params {
            values,
            p0: t0 * lit::<Real>(12.0),
            p1: t1,
            p2: t2,
            p3: t1 * t2,
            p4: t3,
            p5: t4,
            p6: m2 * t5,
            p7: h0 * t6,
            a,
            cbeta,
            sbeta,
            p8: a * lit::<Real>(2.0),
            p9: t7 - a * a,
            p10: lit::<Real>(0.5) * m1 * g,
            p11: t4 * g,
            p12: t9,
            p13: a * cbeta,
            p14: a * sbeta,
            p15: t10,
            p16: sbeta * sbeta,
            p17: t6,
            p18: t5,
            p19: t0,
            p20: t11,
            p21: c * t11,
            p22: h0 * lit::<Real>(6.0),
            p23: t10 * t11,
            p24: t1 * t9,
            p25: t3 * lit::<Real>(2.0),
            p26: g * lit::<Real>(3.0),
        }
    }

    /// The values.
    pub fn values(&self) -> &ParameterValues<Real> {
        &self.values
    }
}

impl<Real> ::core::ops::Deref for Params<Real> {
    type Target = ParameterValues<Real>;
    fn deref(&self) -> &ParameterValues<Real> {
        &self.values
    }
}

/// Bifilar crane payload (sway and skew) on a translating and rotating cart (`models/bifilar_crane_payload.toml`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BifilarCranePayload;

impl LagrangianModel<7> for BifilarCranePayload {
    type Params<Real: SimdRealField + Copy> = Params<Real>;
    const ID: &'static str = "bifilar_crane_payload";
    const NAME: &'static str = "BifilarCranePayload";
    const TITLE: &'static str = "Bifilar crane payload (sway and skew) on a translating and rotating cart";
    const SOURCE: &'static str = "Cibicik, Myhre, Egeland: Modeling and Control of a Bifilar Crane Payload, eqs. (1)-(19), (27)-(35), Table I";
    const COORDINATES: &'static [CoordinateInfo] = &[
        CoordinateInfo {
            name: "phi",
            unit: "rad",
            doc: "payload sway angle phi about the x2 axis (D_theta: |phi| <= pi/6)",
            actuated: false,
            domain: Interval {
                lower: Some(-0.5235987755982988),
                upper: Some(0.5235987755982988),
                lower_inclusive: true,
                upper_inclusive: true,
                text: "abs(phi) <= pi/6",
            },
        },
        CoordinateInfo {
            name: "psi",
            unit: "rad",
            doc: "payload sway angle psi about the y1 axis (D_theta: |psi| <= pi/6)",
            actuated: false,
            domain: Interval {
                lower: Some(-0.5235987755982988),
                upper: Some(0.5235987755982988),
                lower_inclusive: true,
                upper_inclusive: true,
                text: "abs(psi) <= pi/6",
            },
        },
        CoordinateInfo {
            name: "theta",
            unit: "rad",
            doc: "payload skew angle (the paper's vartheta) about the z2 axis (D_theta: |vartheta| <= pi/2)",
            actuated: false,
            domain: Interval {
                lower: Some(-1.5707963267948966),
                upper: Some(1.5707963267948966),
                lower_inclusive: true,
                upper_inclusive: true,
                text: "abs(theta) <= pi/2",
            },
        },
        CoordinateInfo {
            name: "x",
            unit: "m",
            doc: "cart CoG position x (input tau_1)",
            actuated: false,
            domain: Interval {
                lower: None,
                upper: None,
                lower_inclusive: false,
                upper_inclusive: false,
                text: "",
            },
        },
        CoordinateInfo {
            name: "y",
            unit: "m",
            doc: "cart CoG position y (input tau_2)",
            actuated: false,
            domain: Interval {
                lower: None,
                upper: None,
                lower_inclusive: false,
                upper_inclusive: false,
                text: "",
            },
        },
        CoordinateInfo {
            name: "z",
            unit: "m",
            doc: "cart CoG position z, vertical and up (input tau_3)",
            actuated: false,
            domain: Interval {
                lower: None,
                upper: None,
                lower_inclusive: false,
                upper_inclusive: false,
                text: "",
            },
        },
        CoordinateInfo {
            name: "alpha",
            unit: "rad",
            doc: "cart rotation about the z axis (input tau_4)",
            actuated: false,
            domain: Interval {
                lower: None,
                upper: None,
                lower_inclusive: false,
                upper_inclusive: false,
                text: "",
            },
        },
    ];
    const PARAMETERS: &'static [ParameterInfo] = &[
        ParameterInfo {
            name: "h0",
            unit: "m",
            doc: "distance from the cart point B to the payload CoG E at rest (Table I)",
            default: 10.0,
        },
        ParameterInfo {
            name: "b",
            unit: "m",
            doc: "half the distance DF = 2b between the cable points on the sheaves, Fig. 3(a), Fig. 5 (Table I)",
            default: 0.25,
        },
        ParameterInfo {
            name: "c",
            unit: "m",
            doc: "distance BA = BC from the cart point B to each cable point on the cart, Fig. 3(a) and eq. (11) (Table I)",
            default: 1.0,
        },
        ParameterInfo {
            name: "m1",
            unit: "kg",
            doc: "payload mass, 10 t (Table I)",
            default: 10000.0,
        },
        ParameterInfo {
            name: "m2",
            unit: "kg",
            doc: "cart mass, 1.0 t (Table I)",
            default: 1000.0,
        },
        ParameterInfo {
            name: "l_p",
            unit: "m",
            doc: "payload (slender rod) length (Table I; 6.0 in Table II)",
            default: 2.0,
        },
        ParameterInfo {
            name: "l_c",
            unit: "m",
            doc: "cart (slender rod) length (Table I)",
            default: 2.0,
        },
        ParameterInfo {
            name: "g",
            unit: "m/s^2",
            doc: "acceleration due to gravity (not given in the paper)",
            default: 9.81,
        },
    ];
    const INPUTS: &'static [InputInfo] = &[
        InputInfo {
            name: "tau_1",
            unit: "N",
            doc: "force on the cart along x",
            min: None,
            max: None,
            acts_on: Some(3),
        },
        InputInfo {
            name: "tau_2",
            unit: "N",
            doc: "force on the cart along y",
            min: None,
            max: None,
            acts_on: Some(4),
        },
        InputInfo {
            name: "tau_3",
            unit: "N",
            doc: "force on the cart along z",
            min: None,
            max: None,
            acts_on: Some(5),
        },
        InputInfo {
            name: "tau_4",
            unit: "N m",
            doc: "torque on the cart about z",
            min: None,
            max: None,
            acts_on: Some(6),
        },
    ];
    const CHOLESKY_PATTERN: [[bool; 7]; 7] = [
        [true, true, false, true, true, true, true],
        [true, true, true, true, true, true, true],
        [false, true, true, true, true, true, true],
        [true, true, true, true, true, true, true],
        [true, true, true, true, true, true, true],
        [true, true, true, true, true, true, true],
        [true, true, true, true, true, true, true],
    ];
    fn params_from_slice<Real: SimdRealField + Copy>(
        values: &[Real],
    ) -> Option<Params<Real>> {
        if values.len() != 8 {
            return None;
        }
        Some(
            Params::new(ParameterValues {
                h0: values[0],
                b: values[1],
                c: values[2],
                m1: values[3],
                m2: values[4],
                l_p: values[5],
                l_c: values[6],
                g: values[7],
            }),
        )
    }

    fn params_to_vec<Real: SimdRealField + Copy>(params: &Params<Real>) -> Vec<Real> {
        vec![
            params.h0, params.b, params.c, params.m1, params.m2, params.l_p, params.l_c,
            params.g
        ]
    }

    fn mass_matrix<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 7>,
    ) -> SMatrix<Real, 7, 7> {
        let phi = q[0];
        let psi = q[1];
        let theta = q[2];
        let alpha = q[6];
        let m1 = params.m1;
        let l_p = params.l_p;
        let p0 = params.p0;
        let p1 = params.p1;
        let p2 = params.p2;
        let p3 = params.p3;
        let p4 = params.p4;
        let p5 = params.p5;
        let p6 = params.p6;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t0 = sin_theta * sin_theta;
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let t1 = sin_theta * cos_theta;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let t2 = sin_psi * sin_phi;
        let t3 = sin_phi * cos_psi;
        let t4 = l_p * sin_theta * l_p;
        let t5 = cos_phi * cos_phi;
        let t6 = cos_phi * cos_psi;
        let t7 = p4 * t6;
        let t8 = cos_phi * sin_psi;
        let mut mass = zeros::<Real, 7, 7>();
        mass[(0, 0)] = (p0 + p1 * t0) * p2;
        mass[(0, 1)] = -cos_phi * p3 * t1;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 3)] = -(cos_phi * sin_alpha - cos_alpha * t2) * p4;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = p4 * (sin_alpha * t2 + cos_phi * cos_alpha);
        mass[(4, 0)] = mass[(0, 4)];
        mass[(0, 5)] = p4 * t3;
        mass[(5, 0)] = mass[(0, 5)];
        mass[(0, 6)] = -p2
            * ((sin_theta * sin_psi + cos_theta * t3) * t4 + p0 * sin_psi);
        mass[(6, 0)] = mass[(0, 6)];
        mass[(1, 1)] = p2 * (l_p * l_p * (lit::<Real>(1.0) - t0 * t5) + p0 * t5);
        mass[(1, 2)] = -p3 * sin_phi;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -cos_alpha * t7;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = -sin_alpha * t7;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(1, 5)] = p4 * t8;
        mass[(5, 1)] = mass[(1, 5)];
        mass[(1, 6)] = p2 * cos_phi
            * (t4 * (cos_theta * sin_psi - sin_theta * t3) + p0 * t3);
        mass[(6, 1)] = mass[(1, 6)];
        mass[(2, 2)] = p3;
        mass[(2, 6)] = p3 * t6;
        mass[(6, 2)] = mass[(2, 6)];
        mass[(3, 3)] = p5;
        mass[(3, 6)] = p4 * (sin_alpha * t8 - cos_alpha * sin_phi);
        mass[(6, 3)] = mass[(3, 6)];
        mass[(4, 4)] = p5;
        mass[(4, 6)] = -p4 * (sin_alpha * sin_phi + cos_alpha * t8);
        mass[(6, 4)] = mass[(4, 6)];
        mass[(5, 5)] = p5;
        mass[(6, 6)] = lit::<Real>(0.08333333333333333)
            * (m1
                * (l_p * l_p
                    * (t0
                        + cos_psi
                            * (cos_psi
                                * (lit::<Real>(1.0)
                                    + sin_theta * sin_theta * (t5 - lit::<Real>(2.0)))
                                + t1 * t2 * lit::<Real>(2.0)))
                    + p0 * (lit::<Real>(1.0) - t5 * cos_psi * cos_psi)) + p6);
        mass
    }

    fn coriolis_matrix<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 7>,
        qd: &SVector<Real, 7>,
    ) -> SMatrix<Real, 7, 7> {
        let phi = q[0];
        let psi = q[1];
        let theta = q[2];
        let alpha = q[6];
        let phi_dot = qd[0];
        let psi_dot = qd[1];
        let theta_dot = qd[2];
        let alpha_dot = qd[6];
        let l_p = params.l_p;
        let p0 = params.p0;
        let p1 = params.p1;
        let p2 = params.p2;
        let p3 = params.p3;
        let p4 = params.p4;
        let p7 = params.p7;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t0 = sin_theta * p3;
        let t1 = cos_theta * t0;
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let t2 = theta_dot * cos_phi;
        let t3 = sin_theta * sin_theta;
        let t4 = p3 * t3;
        let t5 = t3 * p1;
        let t6 = (p0 - t5) * sin_phi;
        let t7 = cos_phi * psi_dot;
        let t8 = p2 * t7;
        let t9 = sin_phi * sin_phi;
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let t10 = sin_phi * sin_psi;
        let t11 = cos_theta * sin_theta;
        let t12 = p2
            * (((lit::<Real>(1.0) - t9) * p7 + t5 * t9) * cos_psi - p1 * t10 * t11);
        let t13 = t6 * t8 - alpha_dot * t12;
        let t14 = t1 * phi_dot + t4 * t7;
        let t15 = sin_phi * cos_psi;
        let t16 = cos_theta * sin_psi - sin_theta * t15;
        let t17 = t0 * t16;
        let t18 = alpha_dot * t17;
        let t19 = cos_phi * alpha_dot;
        let t20 = l_p * sin_theta * l_p;
        let t21 = p2 * cos_psi;
        let t22 = (t16 * t20 + p0 * t15) * t21;
        let t23 = t19 * t22;
        let t24 = p3 * cos_theta * cos_theta;
        let t25 = cos_phi * phi_dot;
        let t26 = cos_phi * cos_phi;
        let t27 = t1 * t26;
        let t28 = cos_theta * p3;
        let t29 = t16 * t28;
        let t30 = psi_dot * t27 - t19 * t29;
        let t31 = sin_theta * (t26 - lit::<Real>(2.0));
        let t32 = p2
            * (p0 * cos_psi * sin_psi * t26
                - l_p * l_p
                    * (cos_psi
                        * (sin_psi * (lit::<Real>(1.0) + sin_theta * t31)
                            - t11 * t15 * lit::<Real>(2.0)) + sin_phi * t11));
        let t33 = alpha_dot * t32;
        let t34 = p3
            * (cos_psi
                * (t10
                    - cos_theta * (cos_psi * t31 + cos_theta * t10 * lit::<Real>(2.0)))
                - t11);
        let t35 = alpha_dot * t34;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let t36 = cos_phi * sin_psi;
        let t37 = sin_phi * sin_alpha + cos_alpha * t36;
        let t38 = phi_dot * p4;
        let t39 = cos_psi * p4;
        let t40 = sin_phi * t39;
        let t41 = psi_dot * t40;
        let t42 = t10 * sin_alpha + cos_phi * cos_alpha;
        let t43 = alpha_dot * p4;
        let t44 = phi_dot * t40;
        let t45 = sin_psi * p4;
        let t46 = t7 * cos_alpha;
        let t47 = t19 * t39;
        let t48 = t7 * sin_alpha;
        let t49 = sin_alpha * t36 - sin_phi * cos_alpha;
        let t50 = cos_phi * sin_alpha - t10 * cos_alpha;
        let t51 = t21 * (t9 * p7 + t5 * t26);
        let t52 = sin_theta * sin_psi + cos_theta * t15;
        let t53 = t28 * t52;
        let t54 = t0 * t52;
        let mut coriolis = zeros::<Real, 7, 7>();
        coriolis[(0, 0)] = theta_dot * t1;
        coriolis[(0, 1)] = t2 * t4 + t13;
        coriolis[(0, 2)] = t14 - t18;
        coriolis[(0, 6)] = -(psi_dot * t12 + theta_dot * t17 + t23);
        coriolis[(1, 0)] = t1 * sin_phi * phi_dot - t13 - t2 * t24;
        coriolis[(1, 1)] = -(t6 * p2 * t25 + theta_dot * t27);
        coriolis[(1, 2)] = -t24 * t25 - t30;
        coriolis[(1, 6)] = t12 * phi_dot + t2 * t29 - t33;
        coriolis[(2, 0)] = t18 - t14;
        coriolis[(2, 1)] = t30 - t4 * t25;
        coriolis[(2, 6)] = phi_dot * t17 + t35 - t7 * t29;
        coriolis[(3, 0)] = t37 * t38 + cos_alpha * t41 - t42 * t43;
        coriolis[(3, 1)] = cos_alpha * t44 + t45 * t46 + sin_alpha * t47;
        coriolis[(3, 6)] = t39 * t48 + t37 * t43 - t38 * t42;
        coriolis[(4, 0)] = t38 * t49 + sin_alpha * t41 - t43 * t50;
        coriolis[(4, 1)] = sin_alpha * t44 + t45 * t48 - cos_alpha * t47;
        coriolis[(4, 6)] = t43 * t49 - t38 * t50 - t39 * t46;
        coriolis[(5, 0)] = t25 * t39 - psi_dot * t10 * p4;
        coriolis[(5, 1)] = t7 * t39 - t10 * t38;
        coriolis[(6, 0)] = t23 - t1 * cos_psi * t25 - psi_dot * t51 - theta_dot * t53;
        coriolis[(6, 1)] = t33 - phi_dot * t51
            - t8 * (p0 * t10 - t20 * (sin_theta * t10 + cos_theta * cos_psi)) - t2 * t54;
        coriolis[(6, 2)] = -(t35 + phi_dot * t53 + t7 * t54);
        coriolis[(6, 6)] = t22 * t25 + psi_dot * t32 - theta_dot * t34;
        coriolis
    }

    fn gravity_vector<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 7>,
    ) -> SVector<Real, 7> {
        let phi = q[0];
        let psi = q[1];
        let theta = q[2];
        let b = params.b;
        let c = params.c;
        let a = params.a;
        let cbeta = params.cbeta;
        let sbeta = params.sbeta;
        let p8 = params.p8;
        let p9 = params.p9;
        let p10 = params.p10;
        let p11 = params.p11;
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t0 = b * cos_theta;
        let t1 = cos_psi * lit::<Real>(2.0) * t0 + c * sin_psi * sin_psi;
        let t2 = cos_psi * cbeta;
        let t3 = sin_psi * sbeta;
        let t4 = (c * (t1 - (t2 + t3) * p8) - p9).simd_sqrt();
        let t5 = (c * (t1 - p8 * (t2 - t3)) - p9).simd_sqrt();
        let t6 = t4 + t5;
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let t7 = cos_psi * c;
        let t8 = lit::<Real>(1.0) / t4;
        let t9 = lit::<Real>(1.0) / t5;
        let t10 = t8 + t9;
        let t11 = p10 * cos_phi;
        let mut gravity = zeros::<Real, 7, 1>();
        gravity[0] = cos_psi * t6 * sin_phi * p10;
        gravity[1] = (t7
            * (sin_psi * (t0 * t10 - t7 * t10 - cbeta * t10 * a)
                + cos_psi * sbeta * a * (t8 - t9)) + sin_psi * t6) * t11;
        gravity[2] = c * b * t10 * t11 * cos_psi * cos_psi * sin_theta;
        gravity[5] = p11;
        gravity
    }

    fn mass_matrix_dot<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 7>,
        qd: &SVector<Real, 7>,
    ) -> SMatrix<Real, 7, 7> {
        let phi = q[0];
        let psi = q[1];
        let theta = q[2];
        let alpha = q[6];
        let phi_dot = qd[0];
        let psi_dot = qd[1];
        let theta_dot = qd[2];
        let alpha_dot = qd[6];
        let l_p = params.l_p;
        let p0 = params.p0;
        let p1 = params.p1;
        let p2 = params.p2;
        let p3 = params.p3;
        let p4 = params.p4;
        let p12 = params.p12;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t0 = sin_theta * cos_theta;
        let t1 = p1 * t0;
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let t2 = theta_dot * cos_phi;
        let t3 = phi_dot * sin_phi;
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let t4 = phi_dot * sin_psi - alpha_dot;
        let t5 = sin_phi * psi_dot;
        let t6 = cos_phi * t4 + cos_psi * t5;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let t7 = phi_dot - sin_psi * alpha_dot;
        let t8 = sin_phi * t7;
        let t9 = cos_phi * phi_dot;
        let t10 = theta_dot * sin_phi;
        let t11 = lit::<Real>(2.0) * t10;
        let t12 = psi_dot - t11;
        let t13 = cos_theta * t9;
        let t14 = t5 - theta_dot * lit::<Real>(2.0);
        let t15 = cos_theta * sin_psi;
        let t16 = cos_phi * sin_psi;
        let t17 = t3 * cos_psi + psi_dot * t16;
        let t18 = cos_phi * cos_psi;
        let t19 = alpha_dot * t18;
        let t20 = psi_dot * t18;
        let t21 = sin_theta * t9;
        let t22 = cos_phi * cos_phi;
        let t23 = sin_phi * t4 - t20;
        let t24 = cos_phi * t7;
        let t25 = lit::<Real>(2.0) - t22;
        let mut mass_dot = zeros::<Real, 7, 7>();
        mass_dot[(0, 0)] = theta_dot * p12 * t1;
        mass_dot[(0, 1)] = ((lit::<Real>(1.0) - cos_theta * cos_theta * lit::<Real>(2.0))
            * t2 + t0 * t3) * p3;
        mass_dot[(1, 0)] = mass_dot[(0, 1)];
        mass_dot[(0, 3)] = (t6 * cos_alpha + sin_alpha * t8) * p4;
        mass_dot[(3, 0)] = mass_dot[(0, 3)];
        mass_dot[(0, 4)] = p4 * (t6 * sin_alpha - cos_alpha * t8);
        mass_dot[(4, 0)] = mass_dot[(0, 4)];
        mass_dot[(0, 5)] = p4 * (cos_psi * t9 - sin_psi * t5);
        mass_dot[(5, 0)] = mass_dot[(0, 5)];
        mass_dot[(0, 6)] = -p2
            * (l_p * l_p
                * (sin_theta * (cos_psi * (sin_theta * t12 + t13) - t14 * t15)
                    + cos_psi * t10) + cos_psi * psi_dot * p0);
        mass_dot[(6, 0)] = mass_dot[(0, 6)];
        mass_dot[(1, 1)] = -p12 * cos_phi
            * (t3 * (p0 - p1 * sin_theta * sin_theta) + t1 * t2);
        mass_dot[(1, 2)] = -p3 * t9;
        mass_dot[(2, 1)] = mass_dot[(1, 2)];
        mass_dot[(1, 3)] = p4 * (cos_alpha * t17 + sin_alpha * t19);
        mass_dot[(3, 1)] = mass_dot[(1, 3)];
        mass_dot[(1, 4)] = p4 * (sin_alpha * t17 - cos_alpha * t19);
        mass_dot[(4, 1)] = mass_dot[(1, 4)];
        mass_dot[(1, 5)] = -p4 * (t3 * sin_psi - t20);
        mass_dot[(5, 1)] = mass_dot[(1, 5)];
        mass_dot[(1, 6)] = -p2
            * (l_p * l_p
                * (sin_theta
                    * (cos_phi
                        * (cos_psi * (lit::<Real>(2.0) * t21 - cos_theta * t12)
                            - sin_theta * sin_psi * t14)
                        + phi_dot * (sin_phi * t15 - sin_theta * cos_psi))
                    - t2 * sin_psi)
                + p0
                    * (phi_dot * cos_psi * (lit::<Real>(1.0) - lit::<Real>(2.0) * t22)
                        + t5 * t16));
        mass_dot[(6, 1)] = mass_dot[(1, 6)];
        mass_dot[(2, 6)] = -p3 * t17;
        mass_dot[(6, 2)] = mass_dot[(2, 6)];
        mass_dot[(3, 6)] = -p4 * (sin_alpha * t23 + cos_alpha * t24);
        mass_dot[(6, 3)] = mass_dot[(3, 6)];
        mass_dot[(4, 6)] = -p4 * (sin_alpha * t24 - cos_alpha * t23);
        mass_dot[(6, 4)] = mass_dot[(4, 6)];
        mass_dot[(6, 6)] = p12
            * (l_p * l_p
                * (cos_psi
                    * (sin_theta
                        * (sin_psi * (t13 + sin_theta * (psi_dot * t25 - t11))
                            - cos_psi
                                * (sin_phi * t21
                                    - cos_theta * (lit::<Real>(2.0) * t5 - theta_dot * t25)))
                        - sin_psi * (psi_dot - t10)) - t0 * (t5 - theta_dot))
                + p0 * t17 * t18);
        mass_dot
    }

    fn mass_coriolis_gravity<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 7>,
        qd: &SVector<Real, 7>,
    ) -> ::crane_models::runtime::MassCoriolisGravity<Real, 7> {
        let phi = q[0];
        let psi = q[1];
        let theta = q[2];
        let alpha = q[6];
        let phi_dot = qd[0];
        let psi_dot = qd[1];
        let theta_dot = qd[2];
        let alpha_dot = qd[6];
        let b = params.b;
        let c = params.c;
        let m1 = params.m1;
        let l_p = params.l_p;
        let p0 = params.p0;
        let p1 = params.p1;
        let p2 = params.p2;
        let p3 = params.p3;
        let p4 = params.p4;
        let p5 = params.p5;
        let p6 = params.p6;
        let p7 = params.p7;
        let a = params.a;
        let cbeta = params.cbeta;
        let sbeta = params.sbeta;
        let p8 = params.p8;
        let p9 = params.p9;
        let p10 = params.p10;
        let p11 = params.p11;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t0 = sin_theta * sin_theta;
        let t1 = p1 * t0;
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let t2 = cos_phi * p3;
        let t3 = sin_theta * cos_theta;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let t4 = sin_psi * sin_phi;
        let t5 = cos_phi * sin_alpha - cos_alpha * t4;
        let t6 = sin_alpha * t4 + cos_phi * cos_alpha;
        let t7 = p4 * cos_psi;
        let t8 = sin_phi * t7;
        let t9 = sin_phi * cos_psi;
        let t10 = sin_theta * sin_psi + cos_theta * t9;
        let t11 = l_p * sin_theta * l_p;
        let t12 = cos_phi * cos_phi;
        let t13 = cos_phi * t7;
        let t14 = cos_phi * sin_psi;
        let t15 = p4 * t14;
        let t16 = cos_theta * sin_psi - sin_theta * t9;
        let t17 = p2 * cos_phi;
        let t18 = (t11 * t16 + p0 * t9) * t17;
        let t19 = sin_alpha * t14 - cos_alpha * sin_phi;
        let t20 = sin_alpha * sin_phi + cos_alpha * t14;
        let t21 = sin_theta * (t12 - lit::<Real>(2.0));
        let t22 = lit::<Real>(1.0) + sin_theta * t21;
        let t23 = t3 * lit::<Real>(2.0);
        let t24 = cos_psi * cos_psi;
        let t25 = p3 * theta_dot;
        let t26 = t2 * theta_dot;
        let t27 = t17 * (p0 - t1);
        let t28 = sin_phi * sin_phi;
        let t29 = cos_psi * ((lit::<Real>(1.0) - t28) * p7 + t1 * t28) - p1 * t3 * t4;
        let t30 = p2 * t29;
        let t31 = sin_phi * psi_dot * t27 - alpha_dot * t30;
        let t32 = p3 * phi_dot;
        let t33 = t2 * psi_dot;
        let t34 = t3 * t32 + t0 * t33;
        let t35 = sin_theta * t16;
        let t36 = p3 * alpha_dot;
        let t37 = t35 * t36;
        let t38 = p2 * psi_dot;
        let t39 = cos_psi * t18 * alpha_dot;
        let t40 = sin_phi * phi_dot;
        let t41 = cos_theta * cos_theta;
        let t42 = t3 * t12;
        let t43 = t2 * phi_dot;
        let t44 = cos_theta * t16;
        let t45 = p3 * psi_dot * t42 - t2 * alpha_dot * t44;
        let t46 = p0 * sin_psi * cos_psi * t12
            - l_p * l_p * (cos_psi * (sin_psi * t22 - t9 * t23) + t3 * sin_phi);
        let t47 = p2 * alpha_dot * t46;
        let t48 = cos_theta * lit::<Real>(2.0);
        let t49 = cos_psi * (t4 - cos_theta * (cos_psi * t21 + t4 * t48)) - t3;
        let t50 = t36 * t49;
        let t51 = p4 * phi_dot;
        let t52 = cos_alpha * psi_dot;
        let t53 = p4 * alpha_dot;
        let t54 = t7 * t40;
        let t55 = t13 * alpha_dot;
        let t56 = sin_alpha * psi_dot;
        let t57 = cos_psi * phi_dot;
        let t58 = t28 * p7 + t1 * t12;
        let t59 = cos_theta * t10;
        let t60 = sin_theta * t10;
        let t61 = cos_psi * t48 * b + c * sin_psi * sin_psi;
        let t62 = cos_psi * cbeta;
        let t63 = sin_psi * sbeta;
        let t64 = (c * (t61 - (t62 + t63) * p8) - p9).simd_sqrt();
        let t65 = (c * (t61 - p8 * (t62 - t63)) - p9).simd_sqrt();
        let t66 = t64 + t65;
        let t67 = cos_psi * c;
        let t68 = lit::<Real>(1.0) / t64;
        let t69 = lit::<Real>(1.0) / t65;
        let t70 = t68 + t69;
        let t71 = b * t70;
        let t72 = cos_phi * p10;
        let mut mass = zeros::<Real, 7, 7>();
        mass[(0, 0)] = (p0 + t1) * p2;
        mass[(0, 1)] = -t2 * t3;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 3)] = -t5 * p4;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = p4 * t6;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(0, 5)] = t8;
        mass[(5, 0)] = mass[(0, 5)];
        mass[(0, 6)] = -p2 * (t10 * t11 + p0 * sin_psi);
        mass[(6, 0)] = mass[(0, 6)];
        mass[(1, 1)] = p2 * (l_p * l_p * (lit::<Real>(1.0) - t0 * t12) + p0 * t12);
        mass[(1, 2)] = -p3 * sin_phi;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -cos_alpha * t13;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = -sin_alpha * t13;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(1, 5)] = t15;
        mass[(5, 1)] = mass[(1, 5)];
        mass[(1, 6)] = t18;
        mass[(6, 1)] = mass[(1, 6)];
        mass[(2, 2)] = p3;
        mass[(2, 6)] = t2 * cos_psi;
        mass[(6, 2)] = mass[(2, 6)];
        mass[(3, 3)] = p5;
        mass[(3, 6)] = p4 * t19;
        mass[(6, 3)] = mass[(3, 6)];
        mass[(4, 4)] = p5;
        mass[(4, 6)] = -p4 * t20;
        mass[(6, 4)] = mass[(4, 6)];
        mass[(5, 5)] = p5;
        mass[(6, 6)] = lit::<Real>(0.08333333333333333)
            * (m1
                * (l_p * l_p * (t0 + cos_psi * (cos_psi * t22 + t4 * t23))
                    + p0 * (lit::<Real>(1.0) - t12 * t24)) + p6);
        let mut coriolis = zeros::<Real, 7, 7>();
        coriolis[(0, 0)] = t3 * t25;
        coriolis[(0, 1)] = t0 * t26 + t31;
        coriolis[(0, 2)] = t34 - t37;
        coriolis[(0, 6)] = -(t29 * t38 + t25 * t35 + t39);
        coriolis[(1, 0)] = p3 * t3 * t40 - t31 - t26 * t41;
        coriolis[(1, 1)] = -(t27 * t40 + t25 * t42);
        coriolis[(1, 2)] = -t41 * t43 - t45;
        coriolis[(1, 6)] = t30 * phi_dot + t26 * t44 - t47;
        coriolis[(2, 0)] = t37 - t34;
        coriolis[(2, 1)] = t45 - t0 * t43;
        coriolis[(2, 6)] = t32 * t35 + t50 - t33 * t44;
        coriolis[(3, 0)] = t20 * t51 + t8 * t52 - t6 * t53;
        coriolis[(3, 1)] = cos_alpha * t54 + t15 * t52 + sin_alpha * t55;
        coriolis[(3, 6)] = t13 * t56 + t20 * t53 - t6 * t51;
        coriolis[(4, 0)] = t19 * t51 + t8 * t56 - t5 * t53;
        coriolis[(4, 1)] = sin_alpha * t54 + t15 * t56 - cos_alpha * t55;
        coriolis[(4, 6)] = t19 * t53 - t5 * t51 - t13 * t52;
        coriolis[(5, 0)] = t13 * phi_dot - t4 * p4 * psi_dot;
        coriolis[(5, 1)] = t13 * psi_dot - t4 * t51;
        coriolis[(6, 0)] = t39 - t2 * t3 * t57 - cos_psi * t38 * t58 - t25 * t59;
        coriolis[(6, 1)] = t47 - p2 * t57 * t58
            - t17 * psi_dot * (p0 * t4 - t11 * (sin_theta * t4 + cos_theta * cos_psi))
            - t26 * t60;
        coriolis[(6, 2)] = -(t50 + t32 * t59 + t33 * t60);
        coriolis[(6, 6)] = t18 * t57 + t38 * t46 - t25 * t49;
        let mut gravity = zeros::<Real, 7, 1>();
        gravity[0] = t9 * t66 * p10;
        gravity[1] = (t67
            * (sin_psi * (cos_theta * t71 - t67 * t70 - cbeta * t70 * a)
                + cos_psi * sbeta * a * (t68 - t69)) + sin_psi * t66) * t72;
        gravity[2] = sin_theta * t24 * c * t71 * t72;
        gravity[5] = p11;
        ::crane_models::runtime::MassCoriolisGravity {
            mass_matrix: mass,
            coriolis_matrix: coriolis,
            gravity_vector: gravity,
        }
    }

    fn mass_coriolis_force_gravity<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 7>,
        qd: &SVector<Real, 7>,
    ) -> ::crane_models::runtime::MassCoriolisForceGravity<Real, 7> {
        let phi = q[0];
        let psi = q[1];
        let theta = q[2];
        let alpha = q[6];
        let phi_dot = qd[0];
        let psi_dot = qd[1];
        let theta_dot = qd[2];
        let alpha_dot = qd[6];
        let b = params.b;
        let c = params.c;
        let m1 = params.m1;
        let l_p = params.l_p;
        let p0 = params.p0;
        let p1 = params.p1;
        let p2 = params.p2;
        let p3 = params.p3;
        let p4 = params.p4;
        let p5 = params.p5;
        let p6 = params.p6;
        let p7 = params.p7;
        let a = params.a;
        let cbeta = params.cbeta;
        let sbeta = params.sbeta;
        let p8 = params.p8;
        let p9 = params.p9;
        let p10 = params.p10;
        let p11 = params.p11;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t0 = sin_theta * sin_theta;
        let t1 = p1 * t0;
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let t2 = sin_theta * cos_theta;
        let t3 = p3 * t2;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let t4 = sin_psi * sin_phi;
        let t5 = cos_phi * sin_alpha - cos_alpha * t4;
        let t6 = sin_alpha * t4 + cos_phi * cos_alpha;
        let t7 = p4 * cos_psi;
        let t8 = sin_phi * cos_psi;
        let t9 = sin_theta * sin_psi + cos_theta * t8;
        let t10 = l_p * sin_theta * l_p;
        let t11 = cos_phi * cos_phi;
        let t12 = cos_phi * t7;
        let t13 = cos_phi * sin_psi;
        let t14 = cos_theta * sin_psi - sin_theta * t8;
        let t15 = t10 * t14 + p0 * t8;
        let t16 = cos_phi * cos_psi;
        let t17 = sin_alpha * t13 - cos_alpha * sin_phi;
        let t18 = sin_alpha * sin_phi + cos_alpha * t13;
        let t19 = sin_theta * (t11 - lit::<Real>(2.0));
        let t20 = lit::<Real>(1.0) + sin_theta * t19;
        let t21 = t2 * lit::<Real>(2.0);
        let t22 = cos_psi * cos_psi;
        let t23 = lit::<Real>(2.0) * phi_dot;
        let t24 = p3 * theta_dot;
        let t25 = t23 * t24;
        let t26 = p2 * psi_dot;
        let t27 = cos_phi * psi_dot;
        let t28 = (p0 - t1) * t27;
        let t29 = t0 * t27;
        let t30 = sin_phi * sin_phi;
        let t31 = cos_psi * ((lit::<Real>(1.0) - t30) * p7 + t1 * t30) - p1 * t2 * t4;
        let t32 = lit::<Real>(2.0) * alpha_dot;
        let t33 = t26 * t32;
        let t34 = t14 * t32;
        let t35 = sin_theta * t24;
        let t36 = p2 * alpha_dot;
        let t37 = t16 * t15 * t36;
        let t38 = p3 * phi_dot * t2 * phi_dot;
        let t39 = cos_theta * t34;
        let t40 = sin_phi * t23;
        let t41 = t11 * psi_dot;
        let t42 = p0 * sin_psi * cos_psi * t11
            - l_p * l_p * (cos_psi * (sin_psi * t20 - t8 * t21) + t2 * sin_phi);
        let t43 = p3 * alpha_dot;
        let t44 = cos_theta * lit::<Real>(2.0);
        let t45 = cos_psi * (t4 - cos_theta * (cos_psi * t19 + t4 * t44)) - t2;
        let t46 = phi_dot * p4 * phi_dot;
        let t47 = t7 * psi_dot;
        let t48 = t40 * t47;
        let t49 = cos_alpha * t27;
        let t50 = p4 * psi_dot;
        let t51 = sin_psi * t50;
        let t52 = sin_alpha * t27;
        let t53 = t7 * t32;
        let t54 = p4 * alpha_dot;
        let t55 = alpha_dot * t54;
        let t56 = t23 * t54;
        let t57 = cos_psi * t44 * b + c * sin_psi * sin_psi;
        let t58 = cos_psi * cbeta;
        let t59 = sin_psi * sbeta;
        let t60 = (c * (t57 - (t58 + t59) * p8) - p9).simd_sqrt();
        let t61 = (c * (t57 - p8 * (t58 - t59)) - p9).simd_sqrt();
        let t62 = t60 + t61;
        let t63 = cos_psi * c;
        let t64 = lit::<Real>(1.0) / t60;
        let t65 = lit::<Real>(1.0) / t61;
        let t66 = t64 + t65;
        let t67 = b * t66;
        let t68 = cos_phi * p10;
        let mut mass = zeros::<Real, 7, 7>();
        mass[(0, 0)] = (p0 + t1) * p2;
        mass[(0, 1)] = -cos_phi * t3;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 3)] = -t5 * p4;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = p4 * t6;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(0, 5)] = sin_phi * t7;
        mass[(5, 0)] = mass[(0, 5)];
        mass[(0, 6)] = -p2 * (t9 * t10 + p0 * sin_psi);
        mass[(6, 0)] = mass[(0, 6)];
        mass[(1, 1)] = p2 * (l_p * l_p * (lit::<Real>(1.0) - t0 * t11) + p0 * t11);
        mass[(1, 2)] = -p3 * sin_phi;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -cos_alpha * t12;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = -sin_alpha * t12;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(1, 5)] = p4 * t13;
        mass[(5, 1)] = mass[(1, 5)];
        mass[(1, 6)] = p2 * cos_phi * t15;
        mass[(6, 1)] = mass[(1, 6)];
        mass[(2, 2)] = p3;
        mass[(2, 6)] = p3 * t16;
        mass[(6, 2)] = mass[(2, 6)];
        mass[(3, 3)] = p5;
        mass[(3, 6)] = p4 * t17;
        mass[(6, 3)] = mass[(3, 6)];
        mass[(4, 4)] = p5;
        mass[(4, 6)] = -p4 * t18;
        mass[(6, 4)] = mass[(4, 6)];
        mass[(5, 5)] = p5;
        mass[(6, 6)] = lit::<Real>(0.08333333333333333)
            * (m1
                * (l_p * l_p * (t0 + cos_psi * (cos_psi * t20 + t4 * t21))
                    + p0 * (lit::<Real>(1.0) - t11 * t22)) + p6);
        let mut coriolis_force = zeros::<Real, 7, 1>();
        coriolis_force[0] = t2 * t25 + sin_phi * t26 * t28 + lit::<Real>(2.0) * t24 * t29
            - t31 * t33 - t34 * t35 - alpha_dot * t37;
        coriolis_force[1] = sin_phi * t38 + t23 * t31 * t36 + cos_phi * t24 * t39
            - p2 * t28 * t40 - cos_phi * t25 * cos_theta * cos_theta - t21 * t24 * t41
            - alpha_dot * t36 * t42;
        coriolis_force[2] = sin_theta * t14 * t23 * t43 + t3 * psi_dot * t41
            + alpha_dot * t43 * t45 - t38 - p3 * t23 * t29 - p3 * t27 * t39;
        coriolis_force[3] = t18 * t46 + cos_alpha * t48 + t49 * t51 + t52 * t53
            + t18 * t55 - t6 * t56;
        coriolis_force[4] = t17 * t46 + sin_alpha * t48 + t51 * t52 + t17 * t55
            - t5 * t56 - t49 * t53;
        coriolis_force[5] = phi_dot * t12 * phi_dot + t27 * t47 - t4 * t23 * t50;
        coriolis_force[6] = t23 * t37 + t33 * t42 - t16 * t38
            - cos_psi * t23 * t26 * (t30 * p7 + t1 * t11) - cos_theta * t9 * t25
            - t26 * t27 * (p0 * t4 - t10 * (sin_theta * t4 + cos_theta * cos_psi))
            - t9 * lit::<Real>(2.0) * t27 * t35 - t24 * t32 * t45;
        let mut gravity = zeros::<Real, 7, 1>();
        gravity[0] = t8 * t62 * p10;
        gravity[1] = (t63
            * (sin_psi * (cos_theta * t67 - t63 * t66 - cbeta * t66 * a)
                + cos_psi * sbeta * a * (t64 - t65)) + sin_psi * t62) * t68;
        gravity[2] = sin_theta * t22 * c * t67 * t68;
        gravity[5] = p11;
        ::crane_models::runtime::MassCoriolisForceGravity {
            mass_matrix: mass,
            coriolis_force: coriolis_force,
            gravity_vector: gravity,
        }
    }

    fn gravity_jacobian<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 7>,
    ) -> SMatrix<Real, 7, 7> {
        let phi = q[0];
        let psi = q[1];
        let theta = q[2];
        let b = params.b;
        let c = params.c;
        let a = params.a;
        let cbeta = params.cbeta;
        let sbeta = params.sbeta;
        let p8 = params.p8;
        let p9 = params.p9;
        let p10 = params.p10;
        let p13 = params.p13;
        let p14 = params.p14;
        let p15 = params.p15;
        let p16 = params.p16;
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t0 = b * cos_theta;
        let t1 = cos_psi * t0;
        let t2 = lit::<Real>(2.0) * t1 + c * sin_psi * sin_psi;
        let t3 = cos_psi * cbeta;
        let t4 = sin_psi * sbeta;
        let t5 = (c * (t2 - (t3 + t4) * p8) - p9).simd_sqrt();
        let t6 = (c * (t2 - p8 * (t3 - t4)) - p9).simd_sqrt();
        let t7 = t5 + t6;
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let t8 = cos_phi * p10;
        let t9 = cos_psi * c;
        let t10 = lit::<Real>(1.0) / t5;
        let t11 = lit::<Real>(1.0) / t6;
        let t12 = t10 + t11;
        let t13 = t0 * t12;
        let t14 = t12 * p13;
        let t15 = t10 - t11;
        let t16 = cos_psi * p14;
        let t17 = p10 * sin_phi;
        let t18 = cos_psi * cos_psi * p15;
        let t19 = t10 * t10 * t10;
        let t20 = t11 * t11 * t11;
        let t21 = t19 + t20;
        let t22 = cbeta * t21;
        let t23 = t19 - t20;
        let t24 = b * t21;
        let mut stiffness = zeros::<Real, 7, 7>();
        stiffness[(0, 0)] = cos_psi * t7 * t8;
        stiffness[(0, 1)] = -(t9 * (sin_psi * (t13 - t9 * t12 - t14) + t15 * t16)
            + sin_psi * t7) * t17;
        stiffness[(1, 0)] = stiffness[(0, 1)];
        stiffness[(0, 2)] = -t12 * t17 * sin_theta * t18;
        stiffness[(2, 0)] = stiffness[(0, 2)];
        stiffness[(1, 1)] = t8
            * (cos_psi * t7
                - c
                    * (cos_psi
                        * (c
                            * (t10 + t11
                                + sin_psi
                                    * (sin_psi
                                        * (c
                                            * (c * (sin_psi * sin_psi * t21 - t19 - t20)
                                                + lit::<Real>(2.0)
                                                    * (t1 * t21 - a * (cos_psi * t22 + t4 * t23)))
                                            + a
                                                * (lit::<Real>(2.0) * t0 * t22
                                                    - a * (cbeta * t22 - t21 * p16))
                                            - b * cos_theta * cos_theta * t24 - t12 * lit::<Real>(4.0))
                                        - lit::<Real>(2.0) * p14
                                            * (cos_psi * (t0 * t23 - p13 * t23) - c * t23))
                                - a * p16 * t21 * a)
                            - (t1 * t12 - a * (cos_psi * cbeta * t12 + t4 * t15))
                                * lit::<Real>(3.0)) + lit::<Real>(2.0) * (t13 - t14)));
        stiffness[(1, 2)] = -b * t8 * t9 * sin_theta
            * (lit::<Real>(2.0) * sin_psi * t12
                - t9 * (sin_psi * (t0 * t21 - t9 * t21 - a * t22) + t16 * t23));
        stiffness[(2, 1)] = stiffness[(1, 2)];
        stiffness[(2, 2)] = t8 * t18
            * (cos_theta * t12 + t9 * t24 * sin_theta * sin_theta);
        stiffness
    }

    fn kinetic_energy<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 7>,
        qd: &SVector<Real, 7>,
    ) -> Real {
        let phi = q[0];
        let psi = q[1];
        let theta = q[2];
        let alpha = q[6];
        let phi_dot = qd[0];
        let psi_dot = qd[1];
        let theta_dot = qd[2];
        let x_dot = qd[3];
        let y_dot = qd[4];
        let z_dot = qd[5];
        let alpha_dot = qd[6];
        let h0 = params.h0;
        let m1 = params.m1;
        let m2 = params.m2;
        let l_p = params.l_p;
        let p17 = params.p17;
        let p18 = params.p18;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let t0 = cos_phi * psi_dot;
        let t1 = lit::<Real>(2.0) * sin_phi;
        let t2 = cos_phi * cos_phi;
        let t3 = lit::<Real>(2.0) * sin_psi;
        let t4 = cos_phi * lit::<Real>(2.0);
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let t5 = cos_phi * sin_psi;
        let t6 = cos_alpha * x_dot + sin_alpha * y_dot;
        let t7 = sin_theta * sin_theta;
        let t8 = x_dot * x_dot;
        let t9 = y_dot * y_dot;
        let t10 = z_dot * z_dot;
        -((alpha_dot
            * (l_p * l_p
                * (sin_theta
                    * (cos_psi
                        * ((cos_theta * phi_dot + sin_theta * t0) * t1
                            - alpha_dot
                                * (sin_theta * cos_psi * (t2 - lit::<Real>(2.0))
                                    + cos_theta * sin_phi * t3))
                        + t3 * (sin_theta * phi_dot - cos_theta * t0)
                        - alpha_dot * sin_theta)
                    - cos_psi * (theta_dot * t4 + alpha_dot * cos_psi))
                + ((lit::<Real>(2.0) * (phi_dot * sin_psi - cos_psi * t0 * sin_phi)
                    - alpha_dot * (lit::<Real>(1.0) - t2 * cos_psi * cos_psi)) * h0
                    - lit::<Real>(2.0)
                        * ((sin_alpha * t5 - sin_phi * cos_alpha) * x_dot
                            - (sin_phi * sin_alpha + t5 * cos_alpha) * y_dot)) * p17)
            + p17
                * (t0 * (cos_psi * lit::<Real>(2.0) * t6 - t0 * h0 - t3 * z_dot)
                    - phi_dot
                        * (t1 * (sin_psi * t6 + cos_psi * z_dot) + phi_dot * h0
                            - t4 * (sin_alpha * x_dot - cos_alpha * y_dot)))
            + l_p * l_p
                * (psi_dot
                    * (lit::<Real>(2.0)
                        * (sin_theta * cos_theta * phi_dot * cos_phi
                            + sin_phi * theta_dot)
                        - psi_dot * (lit::<Real>(1.0) - t2 * t7))
                    - t7 * phi_dot * phi_dot - theta_dot * theta_dot)
            - lit::<Real>(12.0) * (t8 + t9 + t10)) * m1
            - (lit::<Real>(12.0) * t8 + lit::<Real>(12.0) * t9 + lit::<Real>(12.0) * t10
                + alpha_dot * alpha_dot * p18) * m2) * lit::<Real>(0.041666666666666664)
    }

    fn potential_energy<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 7>,
    ) -> Real {
        let phi = q[0];
        let psi = q[1];
        let theta = q[2];
        let z = q[5];
        let b = params.b;
        let c = params.c;
        let m1 = params.m1;
        let m2 = params.m2;
        let g = params.g;
        let cbeta = params.cbeta;
        let sbeta = params.sbeta;
        let p8 = params.p8;
        let p9 = params.p9;
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let cos_theta = theta.simd_cos();
        let t0 = lit::<Real>(2.0) * cos_psi * b * cos_theta + c * sin_psi * sin_psi;
        let t1 = cos_psi * cbeta;
        let t2 = sin_psi * sbeta;
        let cos_phi = phi.simd_cos();
        ((lit::<Real>(2.0) * z
            - cos_psi
                * ((c * (t0 - (t1 + t2) * p8) - p9).simd_sqrt()
                    + (c * (t0 - p8 * (t1 - t2)) - p9).simd_sqrt()) * cos_phi) * m1
            + lit::<Real>(2.0) * z * m2) * g * lit::<Real>(0.5)
    }

    fn inverse_dynamics<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 7>,
        qd: &SVector<Real, 7>,
        qdd: &SVector<Real, 7>,
    ) -> SVector<Real, 7> {
        let phi = q[0];
        let psi = q[1];
        let theta = q[2];
        let alpha = q[6];
        let phi_dot = qd[0];
        let psi_dot = qd[1];
        let theta_dot = qd[2];
        let alpha_dot = qd[6];
        let phi_ddot = qdd[0];
        let psi_ddot = qdd[1];
        let theta_ddot = qdd[2];
        let x_ddot = qdd[3];
        let y_ddot = qdd[4];
        let z_ddot = qdd[5];
        let alpha_ddot = qdd[6];
        let h0 = params.h0;
        let b = params.b;
        let c = params.c;
        let m1 = params.m1;
        let m2 = params.m2;
        let l_p = params.l_p;
        let g = params.g;
        let p0 = params.p0;
        let p1 = params.p1;
        let p2 = params.p2;
        let a = params.a;
        let cbeta = params.cbeta;
        let sbeta = params.sbeta;
        let p8 = params.p8;
        let p9 = params.p9;
        let p17 = params.p17;
        let p18 = params.p18;
        let p19 = params.p19;
        let p20 = params.p20;
        let p21 = params.p21;
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let t0 = psi_dot * lit::<Real>(2.0);
        let t1 = sin_phi * t0;
        let t2 = cos_psi * alpha_dot;
        let t3 = cos_phi * t2;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t4 = sin_theta * sin_theta;
        let t5 = lit::<Real>(2.0) * theta_dot;
        let t6 = cos_psi * cos_theta;
        let t7 = lit::<Real>(2.0) * b * t6 + c * sin_psi * sin_psi;
        let t8 = cos_psi * cbeta;
        let t9 = sin_psi * sbeta;
        let t10 = (c * (t7 - (t8 + t9) * p8) - p9).simd_sqrt();
        let t11 = (c * (t7 - p8 * (t8 - t9)) - p9).simd_sqrt();
        let t12 = t10 + t11;
        let t13 = sin_theta * cos_theta;
        let t14 = p1 * t13;
        let t15 = p0 - t4 * p1;
        let t16 = psi_dot * cos_phi;
        let t17 = lit::<Real>(2.0) * sin_psi;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let t18 = sin_alpha * y_ddot;
        let t19 = cos_alpha * x_ddot;
        let t20 = alpha_dot * sin_psi;
        let t21 = phi_dot - t20;
        let t22 = t5 * t21;
        let t23 = alpha_dot * alpha_dot;
        let t24 = t0 * cos_phi;
        let t25 = sin_psi * alpha_ddot - phi_ddot;
        let t26 = theta_dot * t24 - t25;
        let t27 = t0 * phi_dot;
        let t28 = cos_phi * psi_ddot;
        let t29 = sin_phi * t27 - t28;
        let t30 = lit::<Real>(1.0) / t10;
        let t31 = lit::<Real>(1.0) / t11;
        let t32 = t30 + t31;
        let t33 = b * t32;
        let t34 = lit::<Real>(2.0) * phi_dot;
        let t35 = sin_phi * t5;
        let t36 = sin_phi * alpha_ddot;
        let t37 = sin_phi * psi_dot;
        let t38 = phi_dot * phi_dot;
        let t39 = cos_theta * phi_dot;
        let t40 = cos_phi * cos_phi;
        let t41 = psi_dot * psi_dot;
        let t42 = cos_psi * alpha_ddot;
        let t43 = sin_phi * (cos_psi * t27 + sin_psi * phi_ddot - alpha_ddot)
            - cos_phi
                * (alpha_dot * t34 + cos_psi * psi_ddot - sin_psi * (t23 + t38 + t41));
        let t44 = alpha_dot * (sin_phi * (t17 * phi_dot - alpha_dot) - cos_psi * t24)
            - cos_phi * t25 - sin_phi * t38;
        let t45 = cos_phi * (t0 * (phi_dot + t20) - t42)
            + sin_phi * (psi_ddot + t2 * t34);
        let t46 = phi_dot - alpha_dot * t17;
        let t47 = psi_dot * sin_theta;
        let t48 = alpha_dot * lit::<Real>(2.0);
        let t49 = cos_phi * sin_psi;
        let mut tau = zeros::<Real, 7, 1>();
        tau[0] = (sin_phi
            * (cos_psi
                * (alpha_dot
                    * ((t1 - t3) * p19 * lit::<Real>(12.0)
                        - l_p * t4 * l_p * (t1 - t3 - t5)) + t12 * p20 + z_ddot * p17
                    - alpha_ddot * t14) + psi_dot * (t15 * t16 + alpha_dot * t14 * t17)
                + sin_psi * p17 * (t18 + t19))
            + l_p
                * (cos_theta * (t22 - cos_phi * (cos_psi * sin_psi * t23 + psi_ddot))
                    + sin_theta * t26) * l_p * sin_theta
            - p17
                * (h0 * (t25 + t0 * t2)
                    + cos_phi * (sin_alpha * x_ddot - y_ddot * cos_alpha))) * p2;
        tau[1] = -p2
            * (cos_phi
                * (lit::<Real>(6.0)
                    * (lit::<Real>(2.0) * h0 * (h0 * t29 - sin_psi * z_ddot)
                        - sin_psi * t12 * g)
                    - cos_psi
                        * ((sin_psi
                            * (cos_theta * t33 - cos_psi * c * t32 - cbeta * t32 * a)
                            + cos_psi * sbeta * a * (t30 - t31)) * p21
                            + alpha_dot * (cos_phi * (t15 * t34 - t15 * t20) - t14 * t35)
                            + p17 * (h0 * t36 - t18 - t19) - t4 * p1 * t36)
                    - l_p * l_p
                        * (sin_theta
                            * (sin_theta * (t34 * (theta_dot + t37) - t28 - t5 * t20)
                                - cos_theta * t26) - t22))
                + p1
                    * (alpha_dot
                        * (sin_theta
                            * (alpha_dot
                                * (cos_psi * lit::<Real>(2.0)
                                    * (sin_theta * sin_psi + sin_phi * t6)
                                    - sin_phi * cos_theta)
                                + t34
                                    * (sin_phi * cos_theta * sin_psi - cos_psi * sin_theta))
                            - t2 * sin_psi) - psi_ddot
                        - sin_phi * (t13 * t38 - theta_ddot)));
        tau[2] = -p2
            * (l_p * l_p
                * (sin_theta
                    * (phi_dot * (t39 + sin_theta * t24)
                        - alpha_dot
                            * (t17 * (t39 + sin_theta * t16)
                                - cos_psi
                                    * (sin_phi * lit::<Real>(2.0)
                                        * (sin_theta * phi_dot - cos_theta * t16)
                                        - alpha_dot
                                            * (sin_phi * sin_theta * t17
                                                - t6 * (t40 - lit::<Real>(2.0)))) - alpha_dot * cos_theta)
                        - cos_theta * t40 * t41) + t20 * (t24 + sin_phi * t2)
                    + sin_phi * psi_ddot - theta_ddot - cos_phi * t42)
                - cos_phi * sin_theta * t33 * p21 * cos_psi * cos_psi);
        tau[3] = m1 * (x_ddot + h0 * (cos_alpha * t43 - sin_alpha * t44)) + x_ddot * m2;
        tau[4] = m1 * (y_ddot + h0 * (sin_alpha * t43 + cos_alpha * t44)) + y_ddot * m2;
        tau[5] = -(m1
            * (h0
                * (sin_psi * t29
                    - cos_psi * (cos_phi * (t38 + t41) + sin_phi * phi_ddot)) - z_ddot
                - g) - m2 * (z_ddot + g));
        tau[6] = -lit::<Real>(0.08333333333333333)
            * (m1
                * (l_p * l_p
                    * (sin_theta
                        * (cos_psi
                            * (cos_phi
                                * (sin_theta * t45
                                    - cos_theta
                                        * (psi_dot * (psi_dot - t35) + cos_phi * t2 * t5
                                            - phi_dot * t46))
                                - sin_phi
                                    * (cos_theta
                                        * (psi_dot * t2 * lit::<Real>(4.0) + alpha_ddot * t17
                                            - phi_ddot) + sin_theta * t5 * t46)
                                - lit::<Real>(2.0)
                                    * ((sin_psi * t47 - theta_dot * t6) * t48
                                        - sin_theta * t42))
                            + sin_psi
                                * (t5 * cos_theta * phi_dot + sin_theta * phi_ddot
                                    - cos_phi * (t47 * (t37 - t5) + cos_theta * psi_ddot))
                            + cos_theta * t48 * (t37 - theta_dot)
                            - sin_theta * alpha_ddot)
                        + cos_psi * (t21 * t35 + t0 * t20 - t42 - cos_phi * theta_ddot))
                    + p17
                        * (h0
                            * (cos_psi * (t27 - cos_phi * t45)
                                + sin_psi * (phi_ddot + sin_phi * cos_phi * t41)
                                - alpha_ddot)
                            + cos_alpha * (y_ddot * t49 + sin_phi * x_ddot)
                            - sin_alpha * (x_ddot * t49 - sin_phi * y_ddot)))
                - alpha_ddot * m2 * p18);
        tau
    }

    fn inverse_dynamics_derivatives<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 7>,
        qd: &SVector<Real, 7>,
        qdd: &SVector<Real, 7>,
    ) -> ::crane_models::runtime::StateJacobians<Real, 7> {
        let phi = q[0];
        let psi = q[1];
        let theta = q[2];
        let alpha = q[6];
        let phi_dot = qd[0];
        let psi_dot = qd[1];
        let theta_dot = qd[2];
        let alpha_dot = qd[6];
        let phi_ddot = qdd[0];
        let psi_ddot = qdd[1];
        let theta_ddot = qdd[2];
        let x_ddot = qdd[3];
        let y_ddot = qdd[4];
        let z_ddot = qdd[5];
        let alpha_ddot = qdd[6];
        let h0 = params.h0;
        let b = params.b;
        let c = params.c;
        let l_p = params.l_p;
        let g = params.g;
        let p0 = params.p0;
        let p1 = params.p1;
        let p2 = params.p2;
        let p4 = params.p4;
        let p7 = params.p7;
        let a = params.a;
        let cbeta = params.cbeta;
        let sbeta = params.sbeta;
        let p8 = params.p8;
        let p9 = params.p9;
        let p12 = params.p12;
        let p13 = params.p13;
        let p14 = params.p14;
        let p15 = params.p15;
        let p16 = params.p16;
        let p17 = params.p17;
        let p19 = params.p19;
        let p20 = params.p20;
        let p22 = params.p22;
        let p23 = params.p23;
        let p24 = params.p24;
        let p25 = params.p25;
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t0 = psi_dot * lit::<Real>(2.0);
        let t1 = sin_theta * t0;
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let t2 = alpha_dot * alpha_dot;
        let t3 = psi_dot * psi_dot;
        let t4 = cos_psi * cos_psi;
        let t5 = t3 - t2 * t4;
        let t6 = l_p * sin_theta * l_p;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let t7 = sin_alpha * x_ddot - y_ddot * cos_alpha;
        let t8 = sin_phi * t0;
        let t9 = cos_psi * alpha_dot;
        let t10 = cos_phi * t9;
        let t11 = t8 - t10;
        let t12 = sin_theta * sin_theta;
        let t13 = l_p * l_p * t12;
        let t14 = lit::<Real>(2.0) * alpha_dot;
        let t15 = lit::<Real>(2.0) * cos_psi;
        let t16 = cos_theta * b;
        let t17 = t15 * t16 + c * sin_psi * sin_psi;
        let t18 = cos_psi * cbeta;
        let t19 = sin_psi * sbeta;
        let t20 = (c * (t17 - (t18 + t19) * p8) - p9).simd_sqrt();
        let t21 = (c * (t17 - p8 * (t18 - t19)) - p9).simd_sqrt();
        let t22 = t20 + t21;
        let t23 = p17 * z_ddot;
        let t24 = sin_theta * cos_theta;
        let t25 = p1 * t24;
        let t26 = alpha_ddot * t25;
        let t27 = t23 - t26;
        let t28 = t12 * p1;
        let t29 = p0 - t28;
        let t30 = psi_dot * cos_phi;
        let t31 = t29 * t30;
        let t32 = sin_psi * alpha_dot;
        let t33 = sin_alpha * y_ddot + x_ddot * cos_alpha;
        let t34 = lit::<Real>(2.0) * t4;
        let t35 = t34 - lit::<Real>(1.0);
        let t36 = alpha_dot * cos_phi;
        let t37 = theta_dot * lit::<Real>(2.0);
        let t38 = cos_psi * c;
        let t39 = lit::<Real>(1.0) / t20;
        let t40 = lit::<Real>(1.0) / t21;
        let t41 = t39 + t40;
        let t42 = t16 * t41;
        let t43 = t41 * p13;
        let t44 = p20 * (t20 + t21 + t38 * (t42 - t38 * t41 - t43));
        let t45 = sin_phi * psi_dot;
        let t46 = t45 - t10;
        let t47 = p0 * t46 - t13 * (t46 - theta_dot);
        let t48 = t33 * p22;
        let t49 = alpha_dot * t25;
        let t50 = psi_dot * t49;
        let t51 = t39 - t40;
        let t52 = g * t51;
        let t53 = t38 * p14;
        let t54 = cos_psi * alpha_ddot;
        let t55 = t11 - t37;
        let t56 = t37 * phi_dot;
        let t57 = t32 * t55 + t56;
        let t58 = sin_phi * cos_psi;
        let t59 = psi_ddot * cos_phi;
        let t60 = alpha_ddot * t58 + t59;
        let t61 = theta_dot * cos_phi;
        let t62 = t0 * t61;
        let t63 = sin_psi * alpha_ddot - phi_ddot;
        let t64 = lit::<Real>(2.0) * cos_theta;
        let t65 = sin_phi * sin_theta;
        let t66 = t4 * p23;
        let t67 = t41 * t65 * t66;
        let t68 = sin_phi * sin_psi;
        let t69 = sin_theta * phi_dot;
        let t70 = t37 * t69;
        let t71 = lit::<Real>(2.0) * phi_dot;
        let t72 = t9 * t71;
        let t73 = psi_ddot + t72;
        let t74 = sin_theta * t73;
        let t75 = theta_dot * cos_theta;
        let t76 = lit::<Real>(2.0) * cos_phi;
        let t77 = cos_theta * phi_ddot;
        let t78 = lit::<Real>(1.0) - t12;
        let t79 = t0 * phi_dot;
        let t80 = sin_psi * phi_dot;
        let t81 = cos_psi * cos_phi;
        let t82 = lit::<Real>(1.0) - t34;
        let t83 = alpha_dot * t82;
        let t84 = phi_dot * phi_dot;
        let t85 = cos_theta * t37;
        let t86 = sin_theta * alpha_ddot;
        let t87 = alpha_dot * t85 + t86;
        let t88 = cos_phi * theta_ddot;
        let t89 = cos_phi * cos_phi;
        let t90 = lit::<Real>(2.0) * t89;
        let t91 = lit::<Real>(1.0) - t90;
        let t92 = t90 - lit::<Real>(1.0);
        let t93 = sin_phi * sin_phi;
        let t94 = lit::<Real>(1.0) - t93;
        let t95 = t94 * p7 + t28 * t93;
        let t96 = cos_psi * t15;
        let t97 = lit::<Real>(1.0) + t93;
        let t98 = sin_psi * lit::<Real>(4.0);
        let t99 = t39 * t39 * t39;
        let t100 = t40 * t40 * t40;
        let t101 = t99 + t100;
        let t102 = cbeta * t101;
        let t103 = t99 - t100;
        let t104 = cos_theta * cos_theta;
        let t105 = b * t101;
        let t106 = cos_psi * t41;
        let t107 = t30 + sin_phi * t9;
        let t108 = sin_phi * cos_theta;
        let t109 = sin_theta * sin_psi + cos_theta * t58;
        let t110 = lit::<Real>(2.0) * sin_psi;
        let t111 = t41 * t110;
        let t112 = t38
            * (sin_psi * (t16 * t101 - t38 * t101 - a * t102) + cos_psi * p14 * t103);
        let t113 = t69 - cos_theta * t30;
        let t114 = cos_theta * cos_phi;
        let t115 = sin_theta * lit::<Real>(2.0);
        let t116 = sin_psi * cos_phi;
        let t117 = cos_theta * p1;
        let t118 = phi_dot - sin_psi * t14;
        let t119 = sin_psi * t113;
        let t120 = sin_theta * alpha_dot;
        let t121 = sin_phi * alpha_dot;
        let t122 = lit::<Real>(1.0) - lit::<Real>(2.0) * t12;
        let t123 = phi_dot * t122;
        let t124 = t24 * lit::<Real>(4.0);
        let t125 = t2 + t3 + t84;
        let t126 = t14 * phi_dot + cos_psi * psi_ddot - sin_psi * t125;
        let t127 = cos_psi * t79 + sin_psi * phi_ddot - alpha_ddot;
        let t128 = sin_phi * t126 + cos_phi * t127;
        let t129 = sin_psi * t71 - alpha_dot;
        let t130 = alpha_dot * (cos_phi * t129 + t0 * t58) + sin_phi * t63
            - cos_phi * t84;
        let t131 = sin_phi * t79 - t59;
        let t132 = sin_phi * phi_ddot;
        let t133 = sin_psi * t131 - cos_psi * (cos_phi * t125 + t132);
        let t134 = phi_dot * t58 + sin_psi * t30;
        let t135 = t14 * t134 - alpha_ddot * t81;
        let t136 = sin_phi * t127 - cos_phi * t126;
        let t137 = alpha_dot * (sin_phi * t129 - t0 * t81) - cos_phi * t63
            - sin_phi * t84;
        let t138 = t3 + t84;
        let t139 = sin_phi * psi_ddot;
        let t140 = t32 + phi_dot;
        let t141 = t0 * t140 - t54;
        let t142 = t45 - theta_dot;
        let t143 = sin_psi * t142;
        let t144 = t9 * lit::<Real>(4.0);
        let t145 = sin_phi * theta_dot;
        let t146 = phi_ddot - alpha_ddot * t110;
        let t147 = phi_dot * t118;
        let t148 = phi_dot - t32;
        let t149 = cos_phi * t148;
        let t150 = sin_phi * t37;
        let t151 = psi_dot - t150;
        let t152 = phi_dot * t81;
        let t153 = lit::<Real>(2.0) - t89;
        let t154 = t8 - theta_dot * t153;
        let t155 = sin_phi * phi_dot;
        let t156 = t14 * t155 - cos_phi * alpha_ddot;
        let t157 = psi_dot - t145;
        let t158 = sin_theta * (psi_dot * t153 - t150) + phi_dot * t114;
        let t159 = psi_dot * t58;
        let t160 = psi_dot * t151 + t10 * t37 - t147;
        let t161 = psi_dot * t144 - t146;
        let t162 = sin_theta * psi_dot;
        let t163 = t80 - alpha_dot;
        let t164 = theta_dot * t25;
        let t165 = cos_theta * sin_psi - sin_theta * t58;
        let t166 = cos_theta * phi_dot;
        let t167 = sin_theta * t30;
        let t168 = t166 + t167 - alpha_dot * t165;
        let t169 = t168 * p24;
        let t170 = sin_theta * t169;
        let t171 = cos_theta
            * (t119
                + cos_psi
                    * (sin_phi * (t166 + t167)
                        - alpha_dot
                            * (sin_theta * cos_psi * (t89 - lit::<Real>(2.0))
                                + t64 * t68)) - t120);
        let t172 = t159 + cos_phi * t163;
        let t173 = sin_phi * t148;
        let t174 = cos_psi * t30;
        let t175 = sin_phi * t163 - t174;
        let mut dtau_dq = zeros::<Real, 7, 7>();
        dtau_dq[(0, 0)] = -((sin_phi
            * (theta_dot * t1 - cos_theta * (cos_psi * sin_psi * t2 + psi_ddot))
            - sin_theta * t5) * t6 + (t5 * h0 - sin_phi * t7) * p17
            - cos_phi
                * (cos_psi
                    * ((t11 * p0 - (t11 - theta_dot) * t13) * t14 + t22 * p20 + t27)
                    + lit::<Real>(2.0)
                        * (psi_dot * (t31 + t25 * t32) + sin_psi * t33 * p22))) * p2;
        dtau_dq[(0, 1)] = p2
            * (alpha_dot
                * (psi_dot * sin_psi * p19 * lit::<Real>(24.0)
                    - l_p * t24 * l_p * (t35 * t36 + cos_psi * t37))
                - sin_phi
                    * (sin_psi * (t27 + t44 + t14 * t47)
                        - t15 * (t48 + t50 - lit::<Real>(3.0) * t52 * t53))
                - (p0 + t28) * t54);
        dtau_dq[(0, 2)] = -p2
            * (l_p * l_p
                * (t57 - t60
                    - (sin_theta * (t62 - sin_phi * (t9 * t55 + t3 * cos_phi) - t63)
                        + cos_theta * (t57 - t60)) * t64) + t67);
        dtau_dq[(0, 6)] = -(sin_alpha * (x_ddot * t68 + y_ddot * cos_phi)
            - cos_alpha * (y_ddot * t68 - x_ddot * cos_phi)) * p4;
        dtau_dq[(1, 0)] = p2
            * (sin_phi
                * (l_p * l_p * (t56 - sin_theta * (t70 - (t74 + t0 * t75) * t76 - t77))
                    - sin_psi
                        * (t23 + t26 + t44
                            + t14
                                * (l_p * l_p * (theta_dot * t78 + t10 * t12) - t10 * p0))
                    - lit::<Real>(6.0)
                        * (cos_psi
                            * (lit::<Real>(2.0) * h0
                                * (h0 * t36 * phi_dot * lit::<Real>(4.0) - t33) + t52 * t53)
                            + psi_ddot * cos_phi * p19 * lit::<Real>(4.0)))
                + l_p * l_p
                    * (sin_theta
                        * (cos_phi
                            * (sin_theta * t76 * (t79 - t54)
                                - cos_theta
                                    * (alpha_dot * (lit::<Real>(2.0) * (t80 + t37 * t81) - t83)
                                        - t84)) + cos_psi * t87 - sin_theta * t79) - t88)
                + p0 * (t79 * t91 + t54 * t92));
        dtau_dq[(1, 1)] = -p2
            * (alpha_dot
                * (t71 * (sin_psi * t95 + t25 * t58)
                    - alpha_dot
                        * (p0 * (lit::<Real>(1.0) - t93 - t94 * t96)
                            - l_p * l_p
                                * (lit::<Real>(1.0) - t34
                                    - sin_theta
                                        * (sin_theta * (lit::<Real>(1.0) + t93 - t96 * t97)
                                            + cos_theta * t58 * t98))))
                - cos_phi
                    * (p20
                        * (cos_psi * t22
                            - c
                                * (cos_psi
                                    * (c
                                        * (t39 + t40
                                            + sin_psi
                                                * (sin_psi
                                                    * (c
                                                        * (c * (sin_psi * sin_psi * t101 - t99 - t100)
                                                            + lit::<Real>(2.0)
                                                                * (cos_psi * t16 * t101
                                                                    - a * (cos_psi * t102 + t19 * t103)))
                                                        + a
                                                            * (lit::<Real>(2.0) * t16 * t102
                                                                - a * (cbeta * t102 - t101 * p16)) - b * t104 * t105
                                                        - t41 * lit::<Real>(4.0))
                                                    - lit::<Real>(2.0) * p14
                                                        * (cos_psi * (t16 * t103 - p13 * t103) - c * t103))
                                            - a * p16 * t101 * a)
                                        - lit::<Real>(3.0)
                                            * (t16 * t106 - a * (cbeta * t106 + t19 * t51)))
                                    + lit::<Real>(2.0) * (t42 - t43)))
                        + sin_psi
                            * (p1 * t65 * t87 - p17 * (sin_phi * h0 * alpha_ddot - t33))
                        + cos_psi * (t23 + l_p * t87 * cos_theta * l_p)));
        dtau_dq[(1, 2)] = p2
            * (l_p * l_p
                * (t64
                    * (cos_phi
                        * (sin_theta
                            * (t71 * (theta_dot + t46) - t60 - t32 * (t37 - t10))
                            - cos_theta * (t37 * t107 - t63)) + t84 * t108
                        - alpha_dot
                            * (alpha_dot * (t15 * t109 - t108)
                                + t71 * (cos_theta * t68 - sin_theta * cos_psi)))
                    + sin_phi
                        * (alpha_dot * (lit::<Real>(2.0) * (t80 + theta_dot * t81) - t83)
                            - t84) + cos_phi * (t62 - t63))
                - sin_theta * p23 * t81 * (t111 - t112));
        dtau_dq[(1, 6)] = t7 * p4 * t81;
        dtau_dq[(2, 0)] = p2
            * (l_p * l_p
                * (sin_phi * (t1 * t113 - t54) - t59
                    - alpha_dot
                        * (cos_psi
                            * (cos_phi
                                * (t32 + (t69 - alpha_dot * t109 - t0 * t114) * t115)
                                + t0 * t24) - t0 * t68 * t78)) - t67);
        dtau_dq[(2, 1)] = p2
            * (t15
                * (sin_theta
                    * (cos_phi
                        * (lit::<Real>(3.0) * g * p15 * (t112 - t111) + t2 * t116 * t117)
                        + alpha_dot * t117 * t118)
                    - alpha_dot * p1
                        * (t30 * t104
                            - sin_phi * t9
                                * (lit::<Real>(1.0) - lit::<Real>(2.0) * t104)))
                + p1 * ((alpha_dot + t115 * (t119 - t120)) * t121 - alpha_ddot * t116));
        dtau_dq[(2, 2)] = -p2
            * (l_p * l_p
                * (phi_dot * (t123 + t30 * t124)
                    - alpha_dot
                        * (t110 * (t123 + t0 * cos_phi * t24)
                            - cos_psi
                                * (sin_phi * lit::<Real>(2.0) * (t24 * t71 - t30 * t122)
                                    - alpha_dot
                                        * (cos_psi
                                            * (lit::<Real>(2.0) * t122 - cos_phi * cos_phi * t122)
                                            + t68 * t124)) - alpha_dot * t122) - t3 * t89 * t122)
                - cos_phi * t66 * (cos_theta * t41 + t12 * t38 * t105));
        dtau_dq[(3, 0)] = p4 * (cos_alpha * t128 - sin_alpha * t130);
        dtau_dq[(3, 1)] = -p4 * (cos_alpha * t133 + sin_alpha * t135);
        dtau_dq[(3, 6)] = -p4 * (sin_alpha * t136 + cos_alpha * t137);
        dtau_dq[(4, 0)] = p4 * (sin_alpha * t128 + cos_alpha * t130);
        dtau_dq[(4, 1)] = -p4 * (sin_alpha * t133 - cos_alpha * t135);
        dtau_dq[(4, 6)] = p4 * (cos_alpha * t136 - sin_alpha * t137);
        dtau_dq[(5, 0)] = -p4
            * (cos_psi * (sin_phi * t138 - cos_phi * phi_ddot)
                + sin_psi * (cos_phi * t79 + t139));
        dtau_dq[(5, 1)] = -p4 * (sin_psi * (t132 + cos_phi * t138) + cos_psi * t131);
        dtau_dq[(6, 0)] = -p2
            * (cos_psi
                * (p0 * (psi_ddot + t72 + t76 * (sin_phi * t141 - cos_phi * t73))
                    - l_p * l_p
                        * (sin_theta
                            * (t74
                                + cos_phi
                                    * (t115
                                        * (phi_dot * (theta_dot + t8 - t9 * t76) + t14 * t143 - t60)
                                        - cos_theta
                                            * (psi_dot * lit::<Real>(4.0) * (t61 - t9) + t144 * t145
                                                + t146))
                                - cos_theta * (sin_phi * (t3 - t147) - theta_dot * t0))
                            - t37 * t149 - sin_phi * theta_ddot)) + t76 * (t48 + t50)
                - sin_psi
                    * (psi_dot * (psi_dot * (t91 * p7 + t28 * t92) + sin_phi * t28 * t37)
                        - sin_phi * (t7 * p17 + psi_ddot * t25)));
        dtau_dq[(6, 1)] = p2
            * (l_p * l_p
                * (sin_theta
                    * (sin_psi
                        * (cos_phi
                            * (psi_dot * (t69 * t76 - cos_theta * t151) + cos_theta * t84
                                + psi_ddot * t65) - sin_phi * (t70 - t77))
                        - cos_psi
                            * (cos_theta
                                * (t56 - t59
                                    - alpha_dot * lit::<Real>(4.0) * (t152 - sin_psi * t154)
                                    - alpha_ddot * t58 * lit::<Real>(4.0))
                                - sin_theta
                                    * (cos_phi
                                        * (psi_dot * (t45 - t37 - t10 * lit::<Real>(4.0))
                                            + t110 * t156) + t9 * t157 * lit::<Real>(8.0)
                                        + alpha_ddot * t98 - phi_ddot))
                        - lit::<Real>(2.0) * (alpha_dot * t158 + alpha_ddot * t108))
                    + t14 * (psi_dot * t82 + t35 * t145)
                    + sin_psi * (t37 * t155 - t88 - t15 * alpha_ddot))
                + p17
                    * (h0
                        * (sin_psi * t79
                            - cos_phi
                                * (psi_dot * (t159 + t76 * (t80 + t83))
                                    + sin_psi * (t139 + t15 * t156)) - cos_psi * phi_ddot)
                        + t7 * t81));
        dtau_dq[(6, 2)] = -p1 * p2
            * (cos_psi
                * (t64
                    * (cos_phi
                        * (sin_theta * (cos_phi * t141 + sin_phi * t73)
                            - cos_theta * t160)
                        - sin_phi * (cos_theta * t161 + sin_theta * t37 * t118)
                        - lit::<Real>(2.0)
                            * (t14 * (sin_psi * t162 - cos_psi * t75) - sin_theta * t54))
                    + cos_phi * t160 + sin_phi * t161 - theta_dot * t144)
                + t64
                    * (sin_psi
                        * (phi_dot * t85 + sin_theta * phi_ddot
                            - cos_phi * (t162 * (t45 - t37) + cos_theta * psi_ddot))
                        + cos_theta * t14 * t142 - t86) + psi_ddot * t116 - t37 * t163
                - t0 * t121);
        dtau_dq[(6, 6)] = p4
            * (sin_alpha * (y_ddot * t116 + sin_phi * x_ddot)
                + cos_alpha * (x_ddot * t116 - sin_phi * y_ddot));
        let mut dtau_dqd = zeros::<Real, 7, 7>();
        dtau_dqd[(0, 0)] = p12 * t164;
        dtau_dqd[(0, 1)] = p12
            * (sin_phi * (t31 + alpha_dot * (t6 * t165 + p0 * t58)) + t28 * t61
                - t9 * p0);
        dtau_dqd[(0, 2)] = t170;
        dtau_dqd[(0, 6)] = -p12
            * (cos_psi * (psi_dot * p0 + t49 * t116 - sin_phi * t47) - t25 * t143);
        dtau_dqd[(1, 0)] = p12
            * (l_p * l_p * (sin_theta * (sin_phi * t168 + sin_theta * t61) - t61)
                - p0 * (sin_phi * t30 - t9 * t94));
        dtau_dqd[(1, 1)] = -cos_phi * p12 * (t29 * t155 + t25 * t61);
        dtau_dqd[(1, 2)] = -t114 * t169;
        dtau_dqd[(1, 6)] = p12
            * (cos_psi
                * (phi_dot * t95
                    - alpha_dot
                        * (sin_psi
                            * (p0 * t94
                                - l_p * l_p
                                    * (lit::<Real>(1.0) - sin_theta * sin_theta * t97))
                            + lit::<Real>(2.0) * t25 * t58) - sin_phi * t25 * t61)
                - t117
                    * (sin_psi * (phi_dot * t65 - cos_theta * t61) - alpha_dot * t65));
        dtau_dqd[(2, 0)] = -t170;
        dtau_dqd[(2, 1)] = -cos_phi * p24 * (phi_dot - cos_theta * t168);
        dtau_dqd[(2, 6)] = p24 * (t171 - t58 * t148);
        dtau_dqd[(3, 0)] = (cos_alpha * t172 + sin_alpha * t173) * p25;
        dtau_dqd[(3, 1)] = p25 * (cos_alpha * t134 + sin_alpha * t10);
        dtau_dqd[(3, 6)] = -p25 * (sin_alpha * t175 + cos_alpha * t149);
        dtau_dqd[(4, 0)] = p25 * (sin_alpha * t172 - cos_alpha * t173);
        dtau_dqd[(4, 1)] = p25 * (sin_alpha * t134 - cos_alpha * t10);
        dtau_dqd[(4, 6)] = -p25 * (sin_alpha * t149 - cos_alpha * t175);
        dtau_dqd[(5, 0)] = p25 * (t152 - psi_dot * t68);
        dtau_dqd[(5, 1)] = -p25 * (phi_dot * t68 - t174);
        dtau_dqd[(6, 0)] = -p12
            * (cos_psi
                * (l_p * l_p * (t145 + sin_theta * (cos_phi * t168 - theta_dot * t65))
                    + sin_phi * p0 * t46) + sin_psi * t164);
        dtau_dqd[(6, 1)] = -p12
            * (l_p * l_p
                * (sin_theta
                    * (cos_psi
                        * (cos_phi * (sin_theta * cos_phi * t140 - cos_theta * t157)
                            - t14 * t109) + cos_theta * t121 - sin_theta * t116 * t142)
                    + sin_psi * t9)
                + p0 * (cos_psi * (phi_dot * t93 - t32 * t89) + t30 * t68));
        dtau_dqd[(6, 2)] = -p24 * (t171 + sin_psi * t107);
        dtau_dqd[(6, 6)] = p12
            * (l_p * l_p
                * (cos_psi
                    * (sin_theta
                        * (sin_psi * t158
                            - cos_psi * (cos_phi * phi_dot * t65 - cos_theta * t154))
                        - sin_psi * t157) - t24 * t142) + p0 * t81 * t134);
        ::crane_models::runtime::StateJacobians {
            by_coordinates: dtau_dq,
            by_velocities: dtau_dqd,
        }
    }

    fn input_matrix<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 7>,
    ) -> DMatrix<Real> {
        let mut input = DMatrix::<Real>::zeros(7, 4);
        input[(3, 0)] = lit::<Real>(1.0);
        input[(4, 1)] = lit::<Real>(1.0);
        input[(5, 2)] = lit::<Real>(1.0);
        input[(6, 3)] = lit::<Real>(1.0);
        input
    }

    fn generalized_forces<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 7>,
        _qd: &SVector<Real, 7>,
        u: &[Real],
    ) -> Result<SVector<Real, 7>, ModelError> {
        if u.len() != 4 {
            return Err(ModelError::WrongLength {
                what: "u",
                expected: 4,
                found: u.len(),
            });
        }
        let tau_1 = u[0];
        let tau_2 = u[1];
        let tau_3 = u[2];
        let tau_4 = u[3];
        let mut forces = zeros::<Real, 7, 1>();
        forces[3] = tau_1;
        forces[4] = tau_2;
        forces[5] = tau_3;
        forces[6] = tau_4;
        Ok(forces)
    }

    fn generalized_forces_derivatives<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 7>,
        _qd: &SVector<Real, 7>,
        u: &[Real],
    ) -> Result<::crane_models::runtime::StateJacobians<Real, 7>, ModelError> {
        if u.len() != 4 {
            return Err(ModelError::WrongLength {
                what: "u",
                expected: 4,
                found: u.len(),
            });
        }
        let dforces_dq = zeros::<Real, 7, 7>();
        let dforces_dqd = zeros::<Real, 7, 7>();
        Ok(::crane_models::runtime::StateJacobians {
            by_coordinates: dforces_dq,
            by_velocities: dforces_dqd,
        })
    }

    fn dissipation<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 7>,
        _qd: &SVector<Real, 7>,
    ) -> Real {
        lit::<Real>(0.0)
    }

    fn damping_matrix<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 7>,
    ) -> SMatrix<Real, 7, 7> {
        let damping = zeros::<Real, 7, 7>();
        damping
    }

    fn forward_dynamics_derivatives<Real: RealField + SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 7>,
        qd: &SVector<Real, 7>,
        tau: &SVector<Real, 7>,
    ) -> Result<ForwardDynamicsDerivatives<Real, 7>, ModelError> {
        let phi = q[0];
        let psi = q[1];
        let theta = q[2];
        let alpha = q[6];
        let phi_dot = qd[0];
        let psi_dot = qd[1];
        let theta_dot = qd[2];
        let alpha_dot = qd[6];
        let h0 = params.h0;
        let b = params.b;
        let c = params.c;
        let m1 = params.m1;
        let l_p = params.l_p;
        let g = params.g;
        let p0 = params.p0;
        let p1 = params.p1;
        let p2 = params.p2;
        let p3 = params.p3;
        let p4 = params.p4;
        let p5 = params.p5;
        let p6 = params.p6;
        let p7 = params.p7;
        let a = params.a;
        let cbeta = params.cbeta;
        let sbeta = params.sbeta;
        let p8 = params.p8;
        let p9 = params.p9;
        let p10 = params.p10;
        let p11 = params.p11;
        let p12 = params.p12;
        let p13 = params.p13;
        let p14 = params.p14;
        let p15 = params.p15;
        let p16 = params.p16;
        let p17 = params.p17;
        let p19 = params.p19;
        let p20 = params.p20;
        let p22 = params.p22;
        let p24 = params.p24;
        let p25 = params.p25;
        let p26 = params.p26;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t0 = sin_theta * sin_theta;
        let t1 = p1 * t0;
        let t2 = p0 + t1;
        let t3 = sin_theta * cos_theta;
        let t4 = p1 * t3;
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let t5 = p2 * cos_phi;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let t6 = sin_psi * sin_phi;
        let t7 = sin_phi * cos_psi;
        let t8 = sin_theta * sin_psi;
        let t9 = t8 + cos_theta * t7;
        let t10 = l_p * sin_theta * l_p;
        let t11 = cos_phi * cos_phi;
        let t12 = cos_phi * cos_psi;
        let t13 = p4 * t12;
        let t14 = cos_phi * sin_psi;
        let t15 = cos_theta * sin_psi - sin_theta * t7;
        let t16 = t10 * t15 + p0 * t7;
        let t17 = sin_alpha * t14 - cos_alpha * sin_phi;
        let t18 = sin_alpha * sin_phi + cos_alpha * t14;
        let t19 = t11 - lit::<Real>(2.0);
        let t20 = sin_theta * t19;
        let t21 = cos_psi * cos_psi;
        let t22 = p0 - t1;
        let t23 = sin_phi * psi_dot;
        let t24 = lit::<Real>(2.0) * theta_dot;
        let t25 = cos_phi * psi_dot;
        let t26 = psi_dot * p19;
        let t27 = t4 * alpha_dot;
        let t28 = t14 * t27;
        let t29 = lit::<Real>(2.0) * psi_dot;
        let t30 = sin_phi * t29;
        let t31 = t12 * alpha_dot;
        let t32 = t30 - t31;
        let t33 = p0 * t32;
        let t34 = t32 - t24;
        let t35 = l_p * t0 * l_p;
        let t36 = t23 - theta_dot;
        let t37 = sin_psi * lit::<Real>(2.0);
        let t38 = t23 - t31;
        let t39 = lit::<Real>(2.0) * phi_dot;
        let t40 = alpha_dot * alpha_dot;
        let t41 = sin_psi * t40;
        let t42 = cos_theta * phi_dot;
        let t43 = sin_theta * cos_phi;
        let t44 = t42 + t29 * t43;
        let t45 = phi_dot * t37 - alpha_dot;
        let t46 = sin_phi * phi_dot;
        let t47 = cos_phi * theta_dot;
        let t48 = sin_theta * t46 - cos_theta * t47;
        let t49 = cos_psi * lit::<Real>(2.0);
        let t50 = cos_psi * alpha_dot;
        let t51 = cos_theta * theta_dot;
        let t52 = cos_psi * t41;
        let t53 = sin_psi * alpha_dot;
        let t54 = phi_dot - t53;
        let t55 = cos_phi * t54;
        let t56 = t24 * t55;
        let t57 = psi_dot * t43;
        let t58 = t42 + t57;
        let t59 = sin_theta * phi_dot;
        let t60 = t59 - cos_theta * t25;
        let t61 = sin_phi * lit::<Real>(2.0);
        let t62 = sin_theta * lit::<Real>(2.0);
        let t63 = psi_dot * psi_dot;
        let t64 = t11 * t63;
        let t65 = t7 * alpha_dot;
        let t66 = sin_psi * phi_dot;
        let t67 = lit::<Real>(2.0) * alpha_dot;
        let t68 = t7 * t29;
        let t69 = cos_phi * (t66 - t67) + t68;
        let t70 = phi_dot - sin_psi * t67;
        let t71 = sin_phi * t70;
        let t72 = t12 * t29;
        let t73 = t14 * t63;
        let t74 = t12 * phi_dot;
        let t75 = sin_phi * t24;
        let t76 = psi_dot - t75;
        let t77 = psi_dot * (t39 * t43 - cos_theta * t76);
        let t78 = phi_dot * phi_dot;
        let t79 = cos_theta * t78;
        let t80 = lit::<Real>(2.0) - t11;
        let t81 = cos_theta * cos_phi;
        let t82 = sin_theta * (psi_dot * t80 - t75) + phi_dot * t81;
        let t83 = t30 - theta_dot * t80;
        let t84 = sin_psi * t82 - cos_psi * (t43 * t46 - cos_theta * t83);
        let t85 = sin_theta * t24;
        let t86 = t66 - alpha_dot;
        let t87 = cos_theta * t24;
        let t88 = sin_theta * (t23 - t24);
        let t89 = cos_theta * sin_phi;
        let t90 = sin_phi * t54;
        let t91 = sin_phi * sin_phi;
        let t92 = phi_dot * t91 - t11 * t53;
        let t93 = t14 * t23;
        let t94 = cos_theta * b;
        let t95 = t49 * t94 + c * sin_psi * sin_psi;
        let t96 = cos_psi * cbeta;
        let t97 = sin_psi * sbeta;
        let t98 = (c * (t95 - (t96 + t97) * p8) - p9).simd_sqrt();
        let t99 = (c * (t95 - p8 * (t96 - t97)) - p9).simd_sqrt();
        let t100 = t98 + t99;
        let t101 = cos_psi * c;
        let t102 = lit::<Real>(1.0) / t98;
        let t103 = lit::<Real>(1.0) / t99;
        let t104 = t102 + t103;
        let t105 = t94 * t104;
        let t106 = t104 * p13;
        let t107 = t105 - t101 * t104 - t106;
        let t108 = t102 - t103;
        let t109 = t108 * p14;
        let t110 = t21 * p15;
        let t111 = t104 * t110;
        let t112 = sin_theta * t29;
        let t113 = t63 - t21 * t40;
        let t114 = t22 * t25;
        let t115 = lit::<Real>(2.0) * t21;
        let t116 = t115 - lit::<Real>(1.0);
        let t117 = p20 * (t98 + t99 + t101 * t107);
        let t118 = p0 * t38 - t35 * (t38 - theta_dot);
        let t119 = psi_dot * t27;
        let t120 = t101 * t109;
        let t121 = t24 * phi_dot;
        let t122 = t34 * t53 + t121;
        let t123 = t29 * t47;
        let t124 = cos_theta * lit::<Real>(2.0);
        let t125 = sin_theta * sin_phi;
        let t126 = t111 * p20 * t125;
        let t127 = phi_dot * t85;
        let t128 = cos_psi * phi_dot * t67;
        let t129 = cos_phi * lit::<Real>(2.0);
        let t130 = lit::<Real>(1.0) - t0;
        let t131 = alpha_dot * lit::<Real>(4.0);
        let t132 = phi_dot * t29;
        let t133 = lit::<Real>(1.0) - t115;
        let t134 = alpha_dot * t133;
        let t135 = t11 * lit::<Real>(2.0);
        let t136 = lit::<Real>(1.0) - t135;
        let t137 = t135 - lit::<Real>(1.0);
        let t138 = lit::<Real>(1.0) - t91;
        let t139 = t138 * p7 + t1 * t91;
        let t140 = cos_psi * t49;
        let t141 = lit::<Real>(1.0) + t91;
        let t142 = sin_psi * lit::<Real>(4.0);
        let t143 = t102 * t102 * t102;
        let t144 = t103 * t103 * t103;
        let t145 = t143 + t144;
        let t146 = cbeta * t145;
        let t147 = t143 - t144;
        let t148 = cos_theta * cos_theta;
        let t149 = b * t145;
        let t150 = cos_psi * t104;
        let t151 = t25 + t65;
        let t152 = t37 * t104;
        let t153 = t101
            * (sin_psi * (t94 * t145 - t101 * t145 - a * t146) + cos_psi * p14 * t147);
        let t154 = p1 * cos_theta;
        let t155 = sin_psi * t60;
        let t156 = sin_theta * alpha_dot;
        let t157 = sin_phi * alpha_dot;
        let t158 = lit::<Real>(1.0) - t0 * lit::<Real>(2.0);
        let t159 = phi_dot * t158;
        let t160 = t3 * lit::<Real>(4.0);
        let t161 = t40 + t63 + t78;
        let t162 = t7 * phi_dot + t14 * psi_dot;
        let t163 = t63 + t78;
        let t164 = phi_dot + t53;
        let t165 = sin_psi * t36;
        let t166 = psi_dot * lit::<Real>(4.0);
        let t167 = phi_dot * t70;
        let t168 = sin_phi * theta_dot;
        let t169 = psi_dot - t168;
        let t170 = t7 * psi_dot;
        let t171 = psi_dot * t76 + t24 * t31 - t167;
        let t172 = t4 * theta_dot;
        let t173 = t42 + t57 - t15 * alpha_dot;
        let t174 = t173 * p24;
        let t175 = sin_theta * t174;
        let t176 = cos_theta
            * (t155 + cos_psi * (sin_phi * t58 - alpha_dot * (cos_psi * t20 + t6 * t124))
                - t156);
        let t177 = t170 + cos_phi * t86;
        let t178 = t12 * psi_dot;
        let t179 = sin_phi * t86 - t178;
        let mut mass = zeros::<Real, 7, 7>();
        mass[(0, 0)] = t2 * p2;
        mass[(0, 1)] = -t4 * t5;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 3)] = -(cos_phi * sin_alpha - cos_alpha * t6) * p4;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = p4 * (sin_alpha * t6 + cos_phi * cos_alpha);
        mass[(4, 0)] = mass[(0, 4)];
        mass[(0, 5)] = p4 * t7;
        mass[(5, 0)] = mass[(0, 5)];
        mass[(0, 6)] = -p2 * (t9 * t10 + p0 * sin_psi);
        mass[(6, 0)] = mass[(0, 6)];
        mass[(1, 1)] = p2 * (l_p * l_p * (lit::<Real>(1.0) - t0 * t11) + p0 * t11);
        mass[(1, 2)] = -sin_phi * p3;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -cos_alpha * t13;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = -sin_alpha * t13;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(1, 5)] = p4 * t14;
        mass[(5, 1)] = mass[(1, 5)];
        mass[(1, 6)] = t5 * t16;
        mass[(6, 1)] = mass[(1, 6)];
        mass[(2, 2)] = p3;
        mass[(2, 6)] = p3 * t12;
        mass[(6, 2)] = mass[(2, 6)];
        mass[(3, 3)] = p5;
        mass[(3, 6)] = p4 * t17;
        mass[(6, 3)] = mass[(3, 6)];
        mass[(4, 4)] = p5;
        mass[(4, 6)] = -p4 * t18;
        mass[(6, 4)] = mass[(4, 6)];
        mass[(5, 5)] = p5;
        mass[(6, 6)] = lit::<Real>(0.08333333333333333)
            * (m1
                * (l_p * l_p
                    * (t0
                        + cos_psi
                            * (cos_psi * (lit::<Real>(1.0) + sin_theta * t20)
                                + t3 * t6 * lit::<Real>(2.0)))
                    + p0 * (lit::<Real>(1.0) - t11 * t21)) + p6);
        let mut coriolis_force = zeros::<Real, 7, 1>();
        coriolis_force[0] = p2
            * ((t22 * t23 + t1 * t24) * t25 + t4 * t24 * phi_dot
                - alpha_dot
                    * (cos_psi
                        * (lit::<Real>(24.0) * t26 + t28 - sin_phi * (t33 - t34 * t35))
                        - t4 * t36 * t37));
        coriolis_force[1] = -p2
            * (p0 * cos_phi * (t38 * t39 + t12 * t41)
                - l_p * l_p
                    * (sin_theta
                        * (phi_dot * (sin_phi * t44 + t24 * t43)
                            - alpha_dot
                                * (sin_phi
                                    * (cos_theta * t45
                                        - cos_psi
                                            * (lit::<Real>(2.0) * t48
                                                - alpha_dot * (sin_theta * t6 + cos_theta * t49)))
                                    + t8 * (cos_phi * t24 + t50)) - t11 * t29 * t51) + t52
                        - t56));
        coriolis_force[2] = -p3
            * (sin_theta
                * (phi_dot * t44
                    - alpha_dot
                        * (t37 * t58
                            - cos_psi
                                * (t60 * t61
                                    - alpha_dot * (t6 * t62 - cos_theta * cos_psi * t19))
                            - cos_theta * alpha_dot) - cos_theta * t64)
                + t53 * (cos_phi * t29 + t65));
        coriolis_force[3] = p4
            * (phi_dot * (cos_alpha * t69 + sin_alpha * t71)
                + alpha_dot * (t18 * alpha_dot + sin_alpha * t72) + cos_alpha * t73);
        coriolis_force[4] = p4
            * (phi_dot * (sin_alpha * t69 - cos_alpha * t71) + sin_alpha * t73
                - alpha_dot * (cos_alpha * t72 - t17 * alpha_dot));
        coriolis_force[5] = p4 * (phi_dot * (t74 - t6 * t29) + t12 * t63);
        coriolis_force[6] = -p2
            * (l_p * l_p
                * (sin_theta
                    * (cos_psi * (cos_phi * (t77 + t79) - t67 * t84 - t46 * t85)
                        + t86 * t87 - psi_dot * (t14 * t88 - t67 * t89))
                    + t49 * (theta_dot * t90 + psi_dot * t53))
                + p0 * (psi_dot * (t49 * t92 + t93) - cos_phi * t21 * t46 * t67));
        let mut gravity = zeros::<Real, 7, 1>();
        gravity[0] = t7 * t100 * p10;
        gravity[1] = cos_phi * p10
            * (t101 * (sin_psi * t107 + cos_psi * t109) + sin_psi * t100);
        gravity[2] = t43 * p10 * t111;
        gravity[5] = p11;
        let (qdd, mass_factor) = ::crane_models::runtime::solve_accelerations(
            &mass,
            &coriolis_force,
            &gravity,
            tau,
            &Self::CHOLESKY_PATTERN,
        )?;
        let phi_ddot = qdd[0];
        let psi_ddot = qdd[1];
        let theta_ddot = qdd[2];
        let x_ddot = qdd[3];
        let y_ddot = qdd[4];
        let z_ddot = qdd[5];
        let alpha_ddot = qdd[6];
        let t180 = sin_alpha * x_ddot - cos_alpha * y_ddot;
        let t181 = p17 * z_ddot;
        let t182 = t4 * alpha_ddot;
        let t183 = t181 - t182;
        let t184 = sin_alpha * y_ddot + cos_alpha * x_ddot;
        let t185 = t184 * p22;
        let t186 = cos_psi * alpha_ddot;
        let t187 = cos_phi * psi_ddot;
        let t188 = t7 * alpha_ddot + t187;
        let t189 = sin_psi * alpha_ddot - phi_ddot;
        let t190 = psi_ddot + t128;
        let t191 = sin_theta * t190;
        let t192 = cos_theta * phi_ddot;
        let t193 = sin_theta * alpha_ddot;
        let t194 = alpha_dot * t87 + t193;
        let t195 = cos_phi * theta_ddot;
        let t196 = phi_dot * t67 + cos_psi * psi_ddot - sin_psi * t161;
        let t197 = cos_psi * t132 + sin_psi * phi_ddot - alpha_ddot;
        let t198 = sin_phi * t196 + cos_phi * t197;
        let t199 = alpha_dot * (t68 + cos_phi * t45) + sin_phi * t189 - cos_phi * t78;
        let t200 = t29 * t46 - t187;
        let t201 = sin_phi * phi_ddot;
        let t202 = sin_psi * t200 - cos_psi * (cos_phi * t161 + t201);
        let t203 = t67 * t162 - t12 * alpha_ddot;
        let t204 = sin_phi * t197 - cos_phi * t196;
        let t205 = alpha_dot * (sin_phi * t45 - t72) - cos_phi * t189 - sin_phi * t78;
        let t206 = sin_phi * psi_ddot;
        let t207 = t29 * t164 - t186;
        let t208 = phi_ddot - t37 * alpha_ddot;
        let t209 = t46 * t67 - cos_phi * alpha_ddot;
        let t210 = t50 * t166 - t208;
        let mut dtau_dq = zeros::<Real, 7, 7>();
        dtau_dq[(0, 0)] = -p2
            * (t10
                * (sin_phi * (theta_dot * t112 - cos_theta * (t52 + psi_ddot))
                    - sin_theta * t113) + (t113 * h0 - sin_phi * t180) * p17
                - cos_phi
                    * (cos_psi
                        * (t67 * (t33 - t35 * (t32 - theta_dot)) + t100 * p20 + t183)
                        + lit::<Real>(2.0)
                            * (psi_dot * (t114 + t4 * t53) + sin_psi * t184 * p22)));
        dtau_dq[(0, 1)] = p2
            * (alpha_dot
                * (sin_psi * lit::<Real>(24.0) * t26
                    - t3 * l_p * l_p * (cos_phi * alpha_dot * t116 + cos_psi * t24))
                - sin_phi
                    * (sin_psi * (t183 + t117 + t67 * t118)
                        - t49 * (t185 + t119 - p26 * t120)) - t2 * t186);
        dtau_dq[(0, 2)] = -p2
            * (l_p * l_p
                * (t122 - t188
                    - (sin_theta * (t123 - sin_phi * (t34 * t50 + cos_phi * t63) - t189)
                        + cos_theta * (t122 - t188)) * t124) + t126);
        dtau_dq[(0, 6)] = -p4
            * (sin_alpha * (t6 * x_ddot + cos_phi * y_ddot)
                - cos_alpha * (t6 * y_ddot - cos_phi * x_ddot));
        dtau_dq[(1, 0)] = p2
            * (sin_phi
                * (l_p * l_p
                    * (t121 - sin_theta * (t127 - (t191 + t29 * t51) * t129 - t192))
                    - sin_psi
                        * (t181 + t182 + t117
                            + t67
                                * (l_p * l_p * (theta_dot * t130 + t0 * t31) - p0 * t31))
                    - lit::<Real>(6.0)
                        * (cos_psi
                            * (lit::<Real>(2.0) * h0
                                * (cos_phi * phi_dot * h0 * t131 - t184) + t120 * g)
                            + cos_phi * p19 * psi_ddot * lit::<Real>(4.0)))
                + l_p * l_p
                    * (sin_theta
                        * (cos_phi
                            * (lit::<Real>(2.0) * t43 * (t132 - t186)
                                - cos_theta
                                    * (alpha_dot * (lit::<Real>(2.0) * (t66 + t12 * t24) - t134)
                                        - t78)) + cos_psi * t194 - sin_theta * t132) - t195)
                + p0 * (t132 * t136 + t186 * t137));
        dtau_dq[(1, 1)] = -p2
            * (alpha_dot
                * (t39 * (sin_psi * t139 + t4 * t7)
                    - alpha_dot
                        * (p0 * (lit::<Real>(1.0) - t91 - t138 * t140)
                            - l_p * l_p
                                * (lit::<Real>(1.0) - t115
                                    - sin_theta
                                        * (sin_theta * (lit::<Real>(1.0) + t91 - t140 * t141)
                                            + cos_theta * t7 * t142))))
                - cos_phi
                    * (p20
                        * (cos_psi * t100
                            - c
                                * (cos_psi
                                    * (c
                                        * (t102 + t103
                                            + sin_psi
                                                * (sin_psi
                                                    * (c
                                                        * (c * (sin_psi * sin_psi * t145 - t143 - t144)
                                                            + lit::<Real>(2.0)
                                                                * (cos_psi * t94 * t145
                                                                    - a * (cos_psi * t146 + t97 * t147)))
                                                        + a
                                                            * (lit::<Real>(2.0) * t94 * t146
                                                                - a * (cbeta * t146 - t145 * p16)) - b * t148 * t149
                                                        - t104 * lit::<Real>(4.0))
                                                    - lit::<Real>(2.0) * p14
                                                        * (cos_psi * (t94 * t147 - p13 * t147) - c * t147))
                                            - a * p16 * t145 * a)
                                        - lit::<Real>(3.0)
                                            * (t94 * t150 - a * (cbeta * t150 + t97 * t108)))
                                    + lit::<Real>(2.0) * (t105 - t106)))
                        + sin_psi
                            * (p1 * t125 * t194
                                - p17 * (sin_phi * h0 * alpha_ddot - t184))
                        + cos_psi * (t181 + l_p * t194 * cos_theta * l_p)));
        dtau_dq[(1, 2)] = p2
            * (l_p * l_p
                * (t124
                    * (cos_phi
                        * (sin_theta
                            * (t39 * (theta_dot + t38) - t188 - t53 * (t24 - t31))
                            - cos_theta * (t24 * t151 - t189)) + t78 * t89
                        - alpha_dot
                            * (alpha_dot * (t9 * t49 - t89)
                                + t39 * (cos_theta * t6 - sin_theta * cos_psi)))
                    + sin_phi
                        * (alpha_dot
                            * (lit::<Real>(2.0) * (t66 + t12 * theta_dot) - t134) - t78)
                    + cos_phi * (t123 - t189))
                - sin_theta * t12 * p15 * p20 * (t152 - t153));
        dtau_dq[(1, 6)] = t13 * t180;
        dtau_dq[(2, 0)] = p2
            * (l_p * l_p
                * (sin_phi * (t60 * t112 - t186) - t187
                    - alpha_dot
                        * (cos_psi
                            * (cos_phi * (t53 + t62 * (t59 - t9 * alpha_dot - t29 * t81))
                                + t3 * t29) - t6 * t29 * t130)) - t126);
        dtau_dq[(2, 1)] = p2
            * (t49
                * (sin_theta
                    * (cos_phi * (p15 * p26 * (t153 - t152) + t14 * t40 * t154)
                        + alpha_dot * t70 * t154)
                    - p1 * alpha_dot
                        * (t25 * t148
                            - t7 * alpha_dot
                                * (lit::<Real>(1.0) - lit::<Real>(2.0) * t148)))
                + p1 * ((alpha_dot + t62 * (t155 - t156)) * t157 - t14 * alpha_ddot));
        dtau_dq[(2, 2)] = -p2
            * (l_p * l_p
                * (phi_dot * (t159 + t25 * t160)
                    - alpha_dot
                        * (t37 * (t159 + t3 * cos_phi * t29)
                            - cos_psi
                                * (t61 * (t3 * t39 - t25 * t158)
                                    - alpha_dot
                                        * (cos_psi
                                            * (lit::<Real>(2.0) * t158 - cos_phi * cos_phi * t158)
                                            + t6 * t160)) - alpha_dot * t158) - t64 * t158)
                - cos_phi * t110 * p20 * (cos_theta * t104 + t0 * t101 * t149));
        dtau_dq[(3, 0)] = p4 * (cos_alpha * t198 - sin_alpha * t199);
        dtau_dq[(3, 1)] = -p4 * (cos_alpha * t202 + sin_alpha * t203);
        dtau_dq[(3, 6)] = -p4 * (sin_alpha * t204 + cos_alpha * t205);
        dtau_dq[(4, 0)] = p4 * (sin_alpha * t198 + cos_alpha * t199);
        dtau_dq[(4, 1)] = -p4 * (sin_alpha * t202 - cos_alpha * t203);
        dtau_dq[(4, 6)] = p4 * (cos_alpha * t204 - sin_alpha * t205);
        dtau_dq[(5, 0)] = -p4
            * (cos_psi * (sin_phi * t163 - cos_phi * phi_ddot)
                + sin_psi * (cos_phi * t132 + t206));
        dtau_dq[(5, 1)] = -p4 * (sin_psi * (t201 + cos_phi * t163) + cos_psi * t200);
        dtau_dq[(6, 0)] = -p2
            * (cos_psi
                * (p0 * (psi_ddot + t128 + t129 * (sin_phi * t207 - cos_phi * t190))
                    - l_p * l_p
                        * (sin_theta
                            * (t191
                                + cos_phi
                                    * (t62
                                        * (phi_dot * (theta_dot + t30 - t12 * t67) + t67 * t165
                                            - t188)
                                        - cos_theta
                                            * ((t47 - t50) * t166 + t7 * theta_dot * t131 + t208))
                                - cos_theta * (sin_phi * (t63 - t167) - theta_dot * t29))
                            - t56 - sin_phi * theta_ddot)) + t129 * (t185 + t119)
                - sin_psi
                    * (psi_dot * (psi_dot * (t136 * p7 + t1 * t137) + t1 * sin_phi * t24)
                        - sin_phi * (t180 * p17 + t4 * psi_ddot)));
        dtau_dq[(6, 1)] = p2
            * (l_p * l_p
                * (sin_theta
                    * (sin_psi
                        * (cos_phi * (t77 + t79 + psi_ddot * t125)
                            - sin_phi * (t127 - t192))
                        - cos_psi
                            * (cos_theta
                                * (t121 - t187 - t131 * (t74 - sin_psi * t83)
                                    - t7 * alpha_ddot * lit::<Real>(4.0))
                                - sin_theta
                                    * (cos_phi
                                        * (psi_dot * (t23 - t24 - t31 * lit::<Real>(4.0))
                                            + t37 * t209) + t50 * t169 * lit::<Real>(8.0)
                                        + alpha_ddot * t142 - phi_ddot))
                        - lit::<Real>(2.0) * (alpha_dot * t82 + t89 * alpha_ddot))
                    + t67 * (psi_dot * t133 + sin_phi * theta_dot * t116)
                    + sin_psi * (t24 * t46 - t195 - t49 * alpha_ddot))
                + p17
                    * (h0
                        * (sin_psi * t132
                            - cos_phi
                                * (psi_dot * (t170 + t129 * (t66 + t134))
                                    + sin_psi * (t206 + t49 * t209)) - cos_psi * phi_ddot)
                        + t12 * t180));
        dtau_dq[(6, 2)] = -p3
            * (cos_psi
                * (t124
                    * (cos_phi
                        * (sin_theta * (cos_phi * t207 + sin_phi * t190)
                            - cos_theta * t171)
                        - sin_phi * (cos_theta * t210 + t70 * t85)
                        - lit::<Real>(2.0)
                            * (t67 * (t8 * psi_dot - cos_psi * t51) - sin_theta * t186))
                    + cos_phi * t171 + sin_phi * t210
                    - theta_dot * t50 * lit::<Real>(4.0))
                + t124
                    * (sin_psi
                        * (phi_dot * t87 + sin_theta * phi_ddot
                            - cos_phi * (psi_dot * t88 + cos_theta * psi_ddot))
                        + cos_theta * t36 * t67 - t193) + t14 * psi_ddot - t24 * t86
                - t29 * t157);
        dtau_dq[(6, 6)] = p4
            * (sin_alpha * (t14 * y_ddot + sin_phi * x_ddot)
                + cos_alpha * (t14 * x_ddot - sin_phi * y_ddot));
        let mut dtau_dqd = zeros::<Real, 7, 7>();
        dtau_dqd[(0, 0)] = p12 * t172;
        dtau_dqd[(0, 1)] = p12
            * (sin_phi * (t114 + t16 * alpha_dot) + t1 * t47 - p0 * t50);
        dtau_dqd[(0, 2)] = t175;
        dtau_dqd[(0, 6)] = -p12
            * (cos_psi * (t28 + p0 * psi_dot - sin_phi * t118) - t4 * t165);
        dtau_dqd[(1, 0)] = p12
            * (l_p * l_p * (sin_theta * (theta_dot * t43 + sin_phi * t173) - t47)
                - p0 * (sin_phi * t25 - t50 * t138));
        dtau_dqd[(1, 1)] = -cos_phi * p12 * (t22 * t46 + t4 * t47);
        dtau_dqd[(1, 2)] = -t81 * t174;
        dtau_dqd[(1, 6)] = p12
            * (cos_psi
                * (phi_dot * t139
                    - alpha_dot
                        * (sin_psi
                            * (p0 * t138
                                - l_p * l_p
                                    * (lit::<Real>(1.0) - sin_theta * sin_theta * t141))
                            + t4 * t7 * lit::<Real>(2.0)) - t4 * sin_phi * t47)
                - t154 * (sin_psi * t48 - alpha_dot * t125));
        dtau_dqd[(2, 0)] = -t175;
        dtau_dqd[(2, 1)] = -cos_phi * p24 * (phi_dot - cos_theta * t173);
        dtau_dqd[(2, 6)] = p24 * (t176 - t7 * t54);
        dtau_dqd[(3, 0)] = (cos_alpha * t177 + sin_alpha * t90) * p25;
        dtau_dqd[(3, 1)] = p25 * (cos_alpha * t162 + sin_alpha * t31);
        dtau_dqd[(3, 6)] = -p25 * (sin_alpha * t179 + cos_alpha * t55);
        dtau_dqd[(4, 0)] = p25 * (sin_alpha * t177 - cos_alpha * t90);
        dtau_dqd[(4, 1)] = p25 * (sin_alpha * t162 - cos_alpha * t31);
        dtau_dqd[(4, 6)] = -p25 * (sin_alpha * t55 - cos_alpha * t179);
        dtau_dqd[(5, 0)] = p25 * (t74 - t6 * psi_dot);
        dtau_dqd[(5, 1)] = -p25 * (t6 * phi_dot - t178);
        dtau_dqd[(6, 0)] = -p12
            * (cos_psi
                * (l_p * l_p * (t168 + sin_theta * (cos_phi * t173 - theta_dot * t125))
                    + p0 * sin_phi * t38) + sin_psi * t172);
        dtau_dqd[(6, 1)] = -p12
            * (l_p * l_p
                * (sin_theta
                    * (alpha_dot * t89
                        + cos_psi
                            * (cos_phi * (t43 * t164 - cos_theta * t169) - t9 * t67)
                        - sin_theta * t14 * t36) + cos_psi * t53)
                + p0 * (t93 + cos_psi * t92));
        dtau_dqd[(6, 2)] = -p24 * (t176 + sin_psi * t151);
        dtau_dqd[(6, 6)] = p12
            * (l_p * l_p * (cos_psi * (sin_theta * t84 - sin_psi * t169) - t3 * t36)
                + p0 * t12 * t162);
        ForwardDynamicsDerivatives::from_inverse_dynamics_derivatives(
            qdd,
            mass_factor,
            &dtau_dq,
            &dtau_dqd,
        )
    }
}
