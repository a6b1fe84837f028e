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
    LagrangianModel, ModelError, ParameterInfo, visual, zeros,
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
    /// `p37024 = 12*h0^2`
    p37024: Real,
    /// `p75284 = l_p^2`
    p75284: Real,
    /// `p39567 = m1/12`
    p39567: Real,
    /// `p20222 = l_p^2*m1/12`
    p20222: Real,
    /// `p15123 = h0*m1`
    p15123: Real,
    /// `p84789 = m1 + m2`
    p84789: Real,
    /// `p22266 = m2*l_c^2`
    p22266: Real,
    /// `p37025 = 12*h0^2`
    p37025: Real,
    /// `a = a`
    a: Real,
    /// `cbeta = cbeta`
    cbeta: Real,
    /// `sbeta = sbeta`
    sbeta: Real,
    /// `p43364 = 2*a`
    p43364: Real,
    /// `p90489 = b^2 - a^2`
    p90489: Real,
    /// `p31041 = m1*g/2`
    p31041: Real,
    /// `p29729 = (m1 + m2)*g`
    p29729: Real,
    /// `p90350 = m1/6`
    p90350: Real,
    /// `p3257 = a*cbeta`
    p3257: Real,
    /// `p18761 = a*sbeta`
    p18761: Real,
    /// `p29978 = b*c`
    p29978: Real,
    /// `p41416 = sbeta^2`
    p41416: Real,
    /// `p21624 = 12*h0`
    p21624: Real,
    /// `p25153 = l_c^2`
    p25153: Real,
    /// `p1897 = h0^2`
    p1897: Real,
    /// `p22906 = 6*g`
    p22906: Real,
    /// `p82641 = 6*c*g`
    p82641: Real,
    /// `p3593 = 6*h0`
    p3593: Real,
    /// `p26601 = 6*b*c*g`
    p26601: Real,
    /// `p71869 = l_p^2*m1/6`
    p71869: Real,
    /// `p29787 = 2*h0*m1`
    p29787: Real,
    /// `p8909 = 3*g`
    p8909: Real,
    /// `p27997 = 2*b`
    p27997: Real,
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
        let t26029 = h0 * h0;
        let t56617 = l_p * l_p;
        let t37626 = m1 * lit::<Real>(0.08333333333333333);
        let t79763 = h0 * m1;
        let t84789 = m1 + m2;
        let t51501 = l_c * l_c;
        let t86608 = h0 * lit::<Real>(12.0);
        let t2381 = b * b;
        let a = (t26029 + t2381).simd_sqrt();
        let t68482 = lit::<Real>(1.0) / a;
        let cbeta = b * t68482;
        let sbeta = h0 * t68482;
        let t5954 = m1 * lit::<Real>(0.16666666666666666);
        let t74170 = b * c;
        let t58384 = g * lit::<Real>(6.0);
        Params {
            values,
            p37024: t26029 * lit::<Real>(12.0),
            p75284: t56617,
            p39567: t37626,
            p20222: t56617 * t37626,
            p15123: t79763,
            p84789: t84789,
            p22266: m2 * t51501,
            p37025: h0 * t86608,
            a,
            cbeta,
            sbeta,
            p43364: a * lit::<Real>(2.0),
            p90489: t2381 - a * a,
            p31041: lit::<Real>(0.5) * m1 * g,
            p29729: t84789 * g,
            p90350: t5954,
            p3257: a * cbeta,
            p18761: a * sbeta,
            p29978: t74170,
            p41416: sbeta * sbeta,
            p21624: t86608,
            p25153: t51501,
            p1897: t26029,
            p22906: t58384,
            p82641: c * t58384,
            p3593: h0 * lit::<Real>(6.0),
            p26601: t74170 * t58384,
            p71869: t56617 * t5954,
            p29787: t79763 * lit::<Real>(2.0),
            p8909: g * lit::<Real>(3.0),
            p27997: b * lit::<Real>(2.0),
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
    const VISUAL: visual::Scene = visual::Scene {
        points: &[
            "cart_front",
            "cart_back",
            "cable_A",
            "cable_C",
            "payload",
            "sheave_D",
            "sheave_F",
            "payload_front",
            "payload_back",
        ],
        links: &[
            visual::Link {
                name: "cart",
                from: 1,
                to: 0,
                kind: visual::LinkKind::Beam,
                radius: Some(visual::Size::Metres(0.1)),
            },
            visual::Link {
                name: "cable_1",
                from: 2,
                to: 5,
                kind: visual::LinkKind::Cable,
                radius: Some(visual::Size::Metres(0.02)),
            },
            visual::Link {
                name: "cable_2",
                from: 3,
                to: 6,
                kind: visual::LinkKind::Cable,
                radius: Some(visual::Size::Metres(0.02)),
            },
            visual::Link {
                name: "payload",
                from: 8,
                to: 7,
                kind: visual::LinkKind::Beam,
                radius: Some(visual::Size::Metres(0.15)),
            },
        ],
        bodies: &[],
        trace: Some(4),
    };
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
        let p37024 = params.p37024;
        let p75284 = params.p75284;
        let p39567 = params.p39567;
        let p20222 = params.p20222;
        let p15123 = params.p15123;
        let p84789 = params.p84789;
        let p22266 = params.p22266;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t1329 = sin_theta * sin_theta;
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let t67176 = sin_theta * cos_theta;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let t9154 = sin_psi * sin_phi;
        let t35755 = sin_phi * cos_psi;
        let t98926 = l_p * sin_theta * l_p;
        let t12997 = cos_phi * cos_phi;
        let t49326 = cos_phi * cos_psi;
        let t12771 = p15123 * t49326;
        let t54455 = cos_phi * sin_psi;
        let mut mass = zeros::<Real, 7, 7>();
        mass[(0, 0)] = (p37024 + p75284 * t1329) * p39567;
        mass[(0, 1)] = -cos_phi * p20222 * t67176;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 3)] = -(cos_phi * sin_alpha - cos_alpha * t9154) * p15123;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = p15123 * (sin_alpha * t9154 + cos_phi * cos_alpha);
        mass[(4, 0)] = mass[(0, 4)];
        mass[(0, 5)] = p15123 * t35755;
        mass[(5, 0)] = mass[(0, 5)];
        mass[(0, 6)] = -p39567
            * ((sin_theta * sin_psi + cos_theta * t35755) * t98926 + p37024 * sin_psi);
        mass[(6, 0)] = mass[(0, 6)];
        mass[(1, 1)] = p39567
            * (l_p * l_p * (lit::<Real>(1.0) - t1329 * t12997) + p37024 * t12997);
        mass[(1, 2)] = -p20222 * sin_phi;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -cos_alpha * t12771;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = -sin_alpha * t12771;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(1, 5)] = p15123 * t54455;
        mass[(5, 1)] = mass[(1, 5)];
        mass[(1, 6)] = p39567 * cos_phi
            * (t98926 * (cos_theta * sin_psi - sin_theta * t35755) + p37024 * t35755);
        mass[(6, 1)] = mass[(1, 6)];
        mass[(2, 2)] = p20222;
        mass[(2, 6)] = p20222 * t49326;
        mass[(6, 2)] = mass[(2, 6)];
        mass[(3, 3)] = p84789;
        mass[(3, 6)] = p15123 * (sin_alpha * t54455 - cos_alpha * sin_phi);
        mass[(6, 3)] = mass[(3, 6)];
        mass[(4, 4)] = p84789;
        mass[(4, 6)] = -p15123 * (sin_alpha * sin_phi + cos_alpha * t54455);
        mass[(6, 4)] = mass[(4, 6)];
        mass[(5, 5)] = p84789;
        mass[(6, 6)] = lit::<Real>(0.08333333333333333)
            * (m1
                * (l_p * l_p
                    * (t1329
                        + cos_psi
                            * (cos_psi
                                * (lit::<Real>(1.0)
                                    + sin_theta * sin_theta * (t12997 - lit::<Real>(2.0)))
                                + t67176 * t9154 * lit::<Real>(2.0)))
                    + p37024 * (lit::<Real>(1.0) - t12997 * cos_psi * cos_psi))
                + p22266);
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
        let p37024 = params.p37024;
        let p75284 = params.p75284;
        let p39567 = params.p39567;
        let p20222 = params.p20222;
        let p15123 = params.p15123;
        let p37025 = params.p37025;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t96396 = sin_theta * p20222;
        let t59824 = cos_theta * t96396;
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let t36522 = theta_dot * cos_phi;
        let t1329 = sin_theta * sin_theta;
        let t71042 = p20222 * t1329;
        let t75046 = t1329 * p75284;
        let t20533 = (p37024 - t75046) * sin_phi;
        let t70634 = cos_phi * psi_dot;
        let t64425 = p39567 * t70634;
        let t15037 = sin_phi * sin_phi;
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let t57174 = sin_phi * sin_psi;
        let t77072 = cos_theta * sin_theta;
        let t87380 = p39567
            * (((lit::<Real>(1.0) - t15037) * p37025 + t75046 * t15037) * cos_psi
                - p75284 * t57174 * t77072);
        let t16644 = t20533 * t64425 - alpha_dot * t87380;
        let t27001 = t59824 * phi_dot + t71042 * t70634;
        let t35755 = sin_phi * cos_psi;
        let t88075 = cos_theta * sin_psi - sin_theta * t35755;
        let t88976 = t96396 * t88075;
        let t71213 = alpha_dot * t88976;
        let t33970 = cos_phi * alpha_dot;
        let t98926 = l_p * sin_theta * l_p;
        let t47115 = p39567 * cos_psi;
        let t92970 = (t88075 * t98926 + p37024 * t35755) * t47115;
        let t12370 = t33970 * t92970;
        let t97653 = p20222 * cos_theta * cos_theta;
        let t21057 = cos_phi * phi_dot;
        let t12997 = cos_phi * cos_phi;
        let t68079 = t59824 * t12997;
        let t14655 = cos_theta * p20222;
        let t93974 = t88075 * t14655;
        let t94778 = psi_dot * t68079 - t33970 * t93974;
        let t90976 = sin_theta * (t12997 - lit::<Real>(2.0));
        let t17843 = p39567
            * (p37024 * cos_psi * sin_psi * t12997
                - l_p * l_p
                    * (cos_psi
                        * (sin_psi * (lit::<Real>(1.0) + sin_theta * t90976)
                            - t77072 * t35755 * lit::<Real>(2.0)) + sin_phi * t77072));
        let t80450 = alpha_dot * t17843;
        let t2799 = p20222
            * (cos_psi
                * (t57174
                    - cos_theta
                        * (cos_psi * t90976 + cos_theta * t57174 * lit::<Real>(2.0)))
                - t77072);
        let t11844 = alpha_dot * t2799;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let t54455 = cos_phi * sin_psi;
        let t87302 = sin_phi * sin_alpha + cos_alpha * t54455;
        let t98884 = phi_dot * p15123;
        let t60881 = cos_psi * p15123;
        let t98436 = sin_phi * t60881;
        let t11377 = psi_dot * t98436;
        let t38366 = t57174 * sin_alpha + cos_phi * cos_alpha;
        let t29985 = alpha_dot * p15123;
        let t24584 = phi_dot * t98436;
        let t71014 = sin_psi * p15123;
        let t46603 = t70634 * cos_alpha;
        let t52882 = t33970 * t60881;
        let t48762 = t70634 * sin_alpha;
        let t16266 = sin_alpha * t54455 - sin_phi * cos_alpha;
        let t79478 = cos_phi * sin_alpha - t57174 * cos_alpha;
        let t36536 = t47115 * (t15037 * p37025 + t75046 * t12997);
        let t98753 = sin_theta * sin_psi + cos_theta * t35755;
        let t45998 = t14655 * t98753;
        let t45866 = t96396 * t98753;
        let mut coriolis = zeros::<Real, 7, 7>();
        coriolis[(0, 0)] = theta_dot * t59824;
        coriolis[(0, 1)] = t36522 * t71042 + t16644;
        coriolis[(0, 2)] = t27001 - t71213;
        coriolis[(0, 6)] = -(psi_dot * t87380 + theta_dot * t88976 + t12370);
        coriolis[(1, 0)] = t59824 * sin_phi * phi_dot - t16644 - t36522 * t97653;
        coriolis[(1, 1)] = -(t20533 * p39567 * t21057 + theta_dot * t68079);
        coriolis[(1, 2)] = -t97653 * t21057 - t94778;
        coriolis[(1, 6)] = t87380 * phi_dot + t36522 * t93974 - t80450;
        coriolis[(2, 0)] = t71213 - t27001;
        coriolis[(2, 1)] = t94778 - t71042 * t21057;
        coriolis[(2, 6)] = phi_dot * t88976 + t11844 - t70634 * t93974;
        coriolis[(3, 0)] = t87302 * t98884 + cos_alpha * t11377 - t38366 * t29985;
        coriolis[(3, 1)] = cos_alpha * t24584 + t71014 * t46603 + sin_alpha * t52882;
        coriolis[(3, 6)] = t60881 * t48762 + t87302 * t29985 - t98884 * t38366;
        coriolis[(4, 0)] = t98884 * t16266 + sin_alpha * t11377 - t29985 * t79478;
        coriolis[(4, 1)] = sin_alpha * t24584 + t71014 * t48762 - cos_alpha * t52882;
        coriolis[(4, 6)] = t29985 * t16266 - t98884 * t79478 - t60881 * t46603;
        coriolis[(5, 0)] = t21057 * t60881 - psi_dot * t57174 * p15123;
        coriolis[(5, 1)] = t70634 * t60881 - t57174 * t98884;
        coriolis[(6, 0)] = t12370 - t59824 * cos_psi * t21057 - psi_dot * t36536
            - theta_dot * t45998;
        coriolis[(6, 1)] = t80450 - phi_dot * t36536
            - t64425
                * (p37024 * t57174 - t98926 * (sin_theta * t57174 + cos_theta * cos_psi))
            - t36522 * t45866;
        coriolis[(6, 2)] = -(t11844 + phi_dot * t45998 + t70634 * t45866);
        coriolis[(6, 6)] = t92970 * t21057 + psi_dot * t17843 - theta_dot * t2799;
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
        let p43364 = params.p43364;
        let p90489 = params.p90489;
        let p31041 = params.p31041;
        let p29729 = params.p29729;
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t10295 = b * cos_theta;
        let t77306 = cos_psi * lit::<Real>(2.0) * t10295 + c * sin_psi * sin_psi;
        let t41514 = cos_psi * cbeta;
        let t41595 = sin_psi * sbeta;
        let t58713 = (c * (t77306 - (t41514 + t41595) * p43364) - p90489).simd_sqrt();
        let t48621 = (c * (t77306 - p43364 * (t41514 - t41595)) - p90489).simd_sqrt();
        let t55841 = t58713 + t48621;
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let t1256 = cos_psi * c;
        let t50321 = lit::<Real>(1.0) / t58713;
        let t50104 = lit::<Real>(1.0) / t48621;
        let t61409 = t50321 + t50104;
        let t53087 = p31041 * cos_phi;
        let mut gravity = zeros::<Real, 7, 1>();
        gravity[0] = cos_psi * t55841 * sin_phi * p31041;
        gravity[1] = (t1256
            * (sin_psi * (t10295 * t61409 - t1256 * t61409 - cbeta * t61409 * a)
                + cos_psi * sbeta * a * (t50321 - t50104)) + sin_psi * t55841) * t53087;
        gravity[2] = c * b * t61409 * t53087 * cos_psi * cos_psi * sin_theta;
        gravity[5] = p29729;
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
        let p37024 = params.p37024;
        let p75284 = params.p75284;
        let p39567 = params.p39567;
        let p20222 = params.p20222;
        let p15123 = params.p15123;
        let p90350 = params.p90350;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t67176 = sin_theta * cos_theta;
        let t68820 = p75284 * t67176;
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let t36522 = theta_dot * cos_phi;
        let t42224 = phi_dot * sin_phi;
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let t80800 = phi_dot * sin_psi - alpha_dot;
        let t5111 = sin_phi * psi_dot;
        let t20761 = cos_phi * t80800 + cos_psi * t5111;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let t56376 = phi_dot - sin_psi * alpha_dot;
        let t55248 = sin_phi * t56376;
        let t21057 = cos_phi * phi_dot;
        let t93851 = theta_dot * sin_phi;
        let t78561 = lit::<Real>(2.0) * t93851;
        let t57711 = psi_dot - t78561;
        let t82240 = cos_theta * t21057;
        let t53058 = t5111 - theta_dot * lit::<Real>(2.0);
        let t93092 = cos_theta * sin_psi;
        let t54455 = cos_phi * sin_psi;
        let t73431 = t42224 * cos_psi + psi_dot * t54455;
        let t49326 = cos_phi * cos_psi;
        let t92547 = alpha_dot * t49326;
        let t46911 = psi_dot * t49326;
        let t8671 = sin_theta * t21057;
        let t12997 = cos_phi * cos_phi;
        let t64901 = sin_phi * t80800 - t46911;
        let t41295 = cos_phi * t56376;
        let t28898 = lit::<Real>(2.0) - t12997;
        let mut mass_dot = zeros::<Real, 7, 7>();
        mass_dot[(0, 0)] = theta_dot * p90350 * t68820;
        mass_dot[(0, 1)] = ((lit::<Real>(1.0) - cos_theta * cos_theta * lit::<Real>(2.0))
            * t36522 + t67176 * t42224) * p20222;
        mass_dot[(1, 0)] = mass_dot[(0, 1)];
        mass_dot[(0, 3)] = (t20761 * cos_alpha + sin_alpha * t55248) * p15123;
        mass_dot[(3, 0)] = mass_dot[(0, 3)];
        mass_dot[(0, 4)] = p15123 * (t20761 * sin_alpha - cos_alpha * t55248);
        mass_dot[(4, 0)] = mass_dot[(0, 4)];
        mass_dot[(0, 5)] = p15123 * (cos_psi * t21057 - sin_psi * t5111);
        mass_dot[(5, 0)] = mass_dot[(0, 5)];
        mass_dot[(0, 6)] = -p39567
            * (l_p * l_p
                * (sin_theta
                    * (cos_psi * (sin_theta * t57711 + t82240) - t53058 * t93092)
                    + cos_psi * t93851) + cos_psi * psi_dot * p37024);
        mass_dot[(6, 0)] = mass_dot[(0, 6)];
        mass_dot[(1, 1)] = -p90350 * cos_phi
            * (t42224 * (p37024 - p75284 * sin_theta * sin_theta) + t68820 * t36522);
        mass_dot[(1, 2)] = -p20222 * t21057;
        mass_dot[(2, 1)] = mass_dot[(1, 2)];
        mass_dot[(1, 3)] = p15123 * (cos_alpha * t73431 + sin_alpha * t92547);
        mass_dot[(3, 1)] = mass_dot[(1, 3)];
        mass_dot[(1, 4)] = p15123 * (sin_alpha * t73431 - cos_alpha * t92547);
        mass_dot[(4, 1)] = mass_dot[(1, 4)];
        mass_dot[(1, 5)] = -p15123 * (t42224 * sin_psi - t46911);
        mass_dot[(5, 1)] = mass_dot[(1, 5)];
        mass_dot[(1, 6)] = -p39567
            * (l_p * l_p
                * (sin_theta
                    * (cos_phi
                        * (cos_psi * (lit::<Real>(2.0) * t8671 - cos_theta * t57711)
                            - sin_theta * sin_psi * t53058)
                        + phi_dot * (sin_phi * t93092 - sin_theta * cos_psi))
                    - t36522 * sin_psi)
                + p37024
                    * (phi_dot * cos_psi * (lit::<Real>(1.0) - lit::<Real>(2.0) * t12997)
                        + t5111 * t54455));
        mass_dot[(6, 1)] = mass_dot[(1, 6)];
        mass_dot[(2, 6)] = -p20222 * t73431;
        mass_dot[(6, 2)] = mass_dot[(2, 6)];
        mass_dot[(3, 6)] = -p15123 * (sin_alpha * t64901 + cos_alpha * t41295);
        mass_dot[(6, 3)] = mass_dot[(3, 6)];
        mass_dot[(4, 6)] = -p15123 * (sin_alpha * t41295 - cos_alpha * t64901);
        mass_dot[(6, 4)] = mass_dot[(4, 6)];
        mass_dot[(6, 6)] = p90350
            * (l_p * l_p
                * (cos_psi
                    * (sin_theta
                        * (sin_psi * (t82240 + sin_theta * (psi_dot * t28898 - t78561))
                            - cos_psi
                                * (sin_phi * t8671
                                    - cos_theta
                                        * (lit::<Real>(2.0) * t5111 - theta_dot * t28898)))
                        - sin_psi * (psi_dot - t93851)) - t67176 * (t5111 - theta_dot))
                + p37024 * t73431 * t49326);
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
        let p37024 = params.p37024;
        let p75284 = params.p75284;
        let p39567 = params.p39567;
        let p20222 = params.p20222;
        let p15123 = params.p15123;
        let p84789 = params.p84789;
        let p22266 = params.p22266;
        let p37025 = params.p37025;
        let a = params.a;
        let cbeta = params.cbeta;
        let sbeta = params.sbeta;
        let p43364 = params.p43364;
        let p90489 = params.p90489;
        let p31041 = params.p31041;
        let p29729 = params.p29729;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t1329 = sin_theta * sin_theta;
        let t30036 = p75284 * t1329;
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let t24606 = cos_phi * p20222;
        let t67176 = sin_theta * cos_theta;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let t9154 = sin_psi * sin_phi;
        let t86101 = cos_phi * sin_alpha - cos_alpha * t9154;
        let t27847 = sin_alpha * t9154 + cos_phi * cos_alpha;
        let t58321 = p15123 * cos_psi;
        let t75170 = sin_phi * t58321;
        let t35755 = sin_phi * cos_psi;
        let t98753 = sin_theta * sin_psi + cos_theta * t35755;
        let t98926 = l_p * sin_theta * l_p;
        let t12997 = cos_phi * cos_phi;
        let t81737 = cos_phi * t58321;
        let t54455 = cos_phi * sin_psi;
        let t63662 = p15123 * t54455;
        let t88075 = cos_theta * sin_psi - sin_theta * t35755;
        let t63512 = p39567 * cos_phi;
        let t7345 = (t98926 * t88075 + p37024 * t35755) * t63512;
        let t20194 = sin_alpha * t54455 - cos_alpha * sin_phi;
        let t74514 = sin_alpha * sin_phi + cos_alpha * t54455;
        let t90976 = sin_theta * (t12997 - lit::<Real>(2.0));
        let t65891 = lit::<Real>(1.0) + sin_theta * t90976;
        let t58004 = t67176 * lit::<Real>(2.0);
        let t5985 = cos_psi * cos_psi;
        let t907 = p20222 * theta_dot;
        let t18969 = t24606 * theta_dot;
        let t61254 = t63512 * (p37024 - t30036);
        let t15037 = sin_phi * sin_phi;
        let t24542 = cos_psi * ((lit::<Real>(1.0) - t15037) * p37025 + t30036 * t15037)
            - p75284 * t67176 * t9154;
        let t67426 = p39567 * t24542;
        let t49771 = sin_phi * psi_dot * t61254 - alpha_dot * t67426;
        let t60340 = p20222 * phi_dot;
        let t37441 = t24606 * psi_dot;
        let t16042 = t67176 * t60340 + t1329 * t37441;
        let t98820 = sin_theta * t88075;
        let t89931 = p20222 * alpha_dot;
        let t73280 = t98820 * t89931;
        let t16471 = p39567 * psi_dot;
        let t77406 = cos_psi * t7345 * alpha_dot;
        let t57652 = sin_phi * phi_dot;
        let t74109 = cos_theta * cos_theta;
        let t67002 = t67176 * t12997;
        let t87018 = t24606 * phi_dot;
        let t61923 = cos_theta * t88075;
        let t21822 = p20222 * psi_dot * t67002 - t24606 * alpha_dot * t61923;
        let t37788 = p37024 * sin_psi * cos_psi * t12997
            - l_p * l_p
                * (cos_psi * (sin_psi * t65891 - t35755 * t58004) + t67176 * sin_phi);
        let t63608 = p39567 * alpha_dot * t37788;
        let t97021 = cos_theta * lit::<Real>(2.0);
        let t14537 = cos_psi * (t9154 - cos_theta * (cos_psi * t90976 + t9154 * t97021))
            - t67176;
        let t12969 = t89931 * t14537;
        let t7798 = p15123 * phi_dot;
        let t84649 = cos_alpha * psi_dot;
        let t7149 = p15123 * alpha_dot;
        let t76397 = t58321 * t57652;
        let t91537 = t81737 * alpha_dot;
        let t21496 = sin_alpha * psi_dot;
        let t81222 = cos_psi * phi_dot;
        let t42135 = t15037 * p37025 + t30036 * t12997;
        let t72073 = cos_theta * t98753;
        let t6606 = sin_theta * t98753;
        let t99722 = cos_psi * t97021 * b + c * sin_psi * sin_psi;
        let t41514 = cos_psi * cbeta;
        let t41595 = sin_psi * sbeta;
        let t86171 = (c * (t99722 - (t41514 + t41595) * p43364) - p90489).simd_sqrt();
        let t803 = (c * (t99722 - p43364 * (t41514 - t41595)) - p90489).simd_sqrt();
        let t27634 = t86171 + t803;
        let t1256 = cos_psi * c;
        let t85730 = lit::<Real>(1.0) / t86171;
        let t57630 = lit::<Real>(1.0) / t803;
        let t98472 = t85730 + t57630;
        let t39839 = b * t98472;
        let t7957 = cos_phi * p31041;
        let mut mass = zeros::<Real, 7, 7>();
        mass[(0, 0)] = (p37024 + t30036) * p39567;
        mass[(0, 1)] = -t24606 * t67176;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 3)] = -t86101 * p15123;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = p15123 * t27847;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(0, 5)] = t75170;
        mass[(5, 0)] = mass[(0, 5)];
        mass[(0, 6)] = -p39567 * (t98753 * t98926 + p37024 * sin_psi);
        mass[(6, 0)] = mass[(0, 6)];
        mass[(1, 1)] = p39567
            * (l_p * l_p * (lit::<Real>(1.0) - t1329 * t12997) + p37024 * t12997);
        mass[(1, 2)] = -p20222 * sin_phi;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -cos_alpha * t81737;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = -sin_alpha * t81737;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(1, 5)] = t63662;
        mass[(5, 1)] = mass[(1, 5)];
        mass[(1, 6)] = t7345;
        mass[(6, 1)] = mass[(1, 6)];
        mass[(2, 2)] = p20222;
        mass[(2, 6)] = t24606 * cos_psi;
        mass[(6, 2)] = mass[(2, 6)];
        mass[(3, 3)] = p84789;
        mass[(3, 6)] = p15123 * t20194;
        mass[(6, 3)] = mass[(3, 6)];
        mass[(4, 4)] = p84789;
        mass[(4, 6)] = -p15123 * t74514;
        mass[(6, 4)] = mass[(4, 6)];
        mass[(5, 5)] = p84789;
        mass[(6, 6)] = lit::<Real>(0.08333333333333333)
            * (m1
                * (l_p * l_p * (t1329 + cos_psi * (cos_psi * t65891 + t9154 * t58004))
                    + p37024 * (lit::<Real>(1.0) - t12997 * t5985)) + p22266);
        let mut coriolis = zeros::<Real, 7, 7>();
        coriolis[(0, 0)] = t67176 * t907;
        coriolis[(0, 1)] = t1329 * t18969 + t49771;
        coriolis[(0, 2)] = t16042 - t73280;
        coriolis[(0, 6)] = -(t24542 * t16471 + t907 * t98820 + t77406);
        coriolis[(1, 0)] = p20222 * t67176 * t57652 - t49771 - t18969 * t74109;
        coriolis[(1, 1)] = -(t61254 * t57652 + t907 * t67002);
        coriolis[(1, 2)] = -t74109 * t87018 - t21822;
        coriolis[(1, 6)] = t67426 * phi_dot + t18969 * t61923 - t63608;
        coriolis[(2, 0)] = t73280 - t16042;
        coriolis[(2, 1)] = t21822 - t1329 * t87018;
        coriolis[(2, 6)] = t60340 * t98820 + t12969 - t37441 * t61923;
        coriolis[(3, 0)] = t74514 * t7798 + t75170 * t84649 - t27847 * t7149;
        coriolis[(3, 1)] = cos_alpha * t76397 + t63662 * t84649 + sin_alpha * t91537;
        coriolis[(3, 6)] = t81737 * t21496 + t74514 * t7149 - t27847 * t7798;
        coriolis[(4, 0)] = t20194 * t7798 + t75170 * t21496 - t86101 * t7149;
        coriolis[(4, 1)] = sin_alpha * t76397 + t63662 * t21496 - cos_alpha * t91537;
        coriolis[(4, 6)] = t20194 * t7149 - t86101 * t7798 - t81737 * t84649;
        coriolis[(5, 0)] = t81737 * phi_dot - t9154 * p15123 * psi_dot;
        coriolis[(5, 1)] = t81737 * psi_dot - t9154 * t7798;
        coriolis[(6, 0)] = t77406 - t24606 * t67176 * t81222 - cos_psi * t16471 * t42135
            - t907 * t72073;
        coriolis[(6, 1)] = t63608 - p39567 * t81222 * t42135
            - t63512 * psi_dot
                * (p37024 * t9154 - t98926 * (sin_theta * t9154 + cos_theta * cos_psi))
            - t18969 * t6606;
        coriolis[(6, 2)] = -(t12969 + t60340 * t72073 + t37441 * t6606);
        coriolis[(6, 6)] = t7345 * t81222 + t16471 * t37788 - t907 * t14537;
        let mut gravity = zeros::<Real, 7, 1>();
        gravity[0] = t35755 * t27634 * p31041;
        gravity[1] = (t1256
            * (sin_psi * (cos_theta * t39839 - t1256 * t98472 - cbeta * t98472 * a)
                + cos_psi * sbeta * a * (t85730 - t57630)) + sin_psi * t27634) * t7957;
        gravity[2] = sin_theta * t5985 * c * t39839 * t7957;
        gravity[5] = p29729;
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
        let p37024 = params.p37024;
        let p75284 = params.p75284;
        let p39567 = params.p39567;
        let p20222 = params.p20222;
        let p15123 = params.p15123;
        let p84789 = params.p84789;
        let p22266 = params.p22266;
        let p37025 = params.p37025;
        let a = params.a;
        let cbeta = params.cbeta;
        let sbeta = params.sbeta;
        let p43364 = params.p43364;
        let p90489 = params.p90489;
        let p31041 = params.p31041;
        let p29729 = params.p29729;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t1329 = sin_theta * sin_theta;
        let t30036 = p75284 * t1329;
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let t67176 = sin_theta * cos_theta;
        let t30094 = p20222 * t67176;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let t9154 = sin_psi * sin_phi;
        let t86101 = cos_phi * sin_alpha - cos_alpha * t9154;
        let t27847 = sin_alpha * t9154 + cos_phi * cos_alpha;
        let t58321 = p15123 * cos_psi;
        let t35755 = sin_phi * cos_psi;
        let t98753 = sin_theta * sin_psi + cos_theta * t35755;
        let t98926 = l_p * sin_theta * l_p;
        let t12997 = cos_phi * cos_phi;
        let t81737 = cos_phi * t58321;
        let t54455 = cos_phi * sin_psi;
        let t88075 = cos_theta * sin_psi - sin_theta * t35755;
        let t74669 = t98926 * t88075 + p37024 * t35755;
        let t49326 = cos_phi * cos_psi;
        let t20194 = sin_alpha * t54455 - cos_alpha * sin_phi;
        let t74514 = sin_alpha * sin_phi + cos_alpha * t54455;
        let t90976 = sin_theta * (t12997 - lit::<Real>(2.0));
        let t65891 = lit::<Real>(1.0) + sin_theta * t90976;
        let t58004 = t67176 * lit::<Real>(2.0);
        let t5985 = cos_psi * cos_psi;
        let t96546 = lit::<Real>(2.0) * phi_dot;
        let t907 = p20222 * theta_dot;
        let t47383 = t96546 * t907;
        let t16471 = p39567 * psi_dot;
        let t70634 = cos_phi * psi_dot;
        let t93315 = (p37024 - t30036) * t70634;
        let t26260 = t1329 * t70634;
        let t15037 = sin_phi * sin_phi;
        let t24542 = cos_psi * ((lit::<Real>(1.0) - t15037) * p37025 + t30036 * t15037)
            - p75284 * t67176 * t9154;
        let t82961 = lit::<Real>(2.0) * alpha_dot;
        let t26910 = t16471 * t82961;
        let t58322 = t88075 * t82961;
        let t97294 = sin_theta * t907;
        let t36331 = p39567 * alpha_dot;
        let t49081 = t49326 * t74669 * t36331;
        let t47556 = p20222 * phi_dot * t67176 * phi_dot;
        let t46365 = cos_theta * t58322;
        let t70965 = sin_phi * t96546;
        let t32745 = t12997 * psi_dot;
        let t37788 = p37024 * sin_psi * cos_psi * t12997
            - l_p * l_p
                * (cos_psi * (sin_psi * t65891 - t35755 * t58004) + t67176 * sin_phi);
        let t89931 = p20222 * alpha_dot;
        let t97021 = cos_theta * lit::<Real>(2.0);
        let t14537 = cos_psi * (t9154 - cos_theta * (cos_psi * t90976 + t9154 * t97021))
            - t67176;
        let t84789 = phi_dot * p15123 * phi_dot;
        let t37764 = t58321 * psi_dot;
        let t64861 = t70965 * t37764;
        let t11399 = cos_alpha * t70634;
        let t73821 = p15123 * psi_dot;
        let t74603 = sin_psi * t73821;
        let t44496 = sin_alpha * t70634;
        let t27784 = t58321 * t82961;
        let t7149 = p15123 * alpha_dot;
        let t78950 = alpha_dot * t7149;
        let t32960 = t96546 * t7149;
        let t99722 = cos_psi * t97021 * b + c * sin_psi * sin_psi;
        let t41514 = cos_psi * cbeta;
        let t41595 = sin_psi * sbeta;
        let t86171 = (c * (t99722 - (t41514 + t41595) * p43364) - p90489).simd_sqrt();
        let t803 = (c * (t99722 - p43364 * (t41514 - t41595)) - p90489).simd_sqrt();
        let t27634 = t86171 + t803;
        let t1256 = cos_psi * c;
        let t85730 = lit::<Real>(1.0) / t86171;
        let t57630 = lit::<Real>(1.0) / t803;
        let t98472 = t85730 + t57630;
        let t39839 = b * t98472;
        let t7957 = cos_phi * p31041;
        let mut mass = zeros::<Real, 7, 7>();
        mass[(0, 0)] = (p37024 + t30036) * p39567;
        mass[(0, 1)] = -cos_phi * t30094;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 3)] = -t86101 * p15123;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = p15123 * t27847;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(0, 5)] = sin_phi * t58321;
        mass[(5, 0)] = mass[(0, 5)];
        mass[(0, 6)] = -p39567 * (t98753 * t98926 + p37024 * sin_psi);
        mass[(6, 0)] = mass[(0, 6)];
        mass[(1, 1)] = p39567
            * (l_p * l_p * (lit::<Real>(1.0) - t1329 * t12997) + p37024 * t12997);
        mass[(1, 2)] = -p20222 * sin_phi;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -cos_alpha * t81737;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = -sin_alpha * t81737;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(1, 5)] = p15123 * t54455;
        mass[(5, 1)] = mass[(1, 5)];
        mass[(1, 6)] = p39567 * cos_phi * t74669;
        mass[(6, 1)] = mass[(1, 6)];
        mass[(2, 2)] = p20222;
        mass[(2, 6)] = p20222 * t49326;
        mass[(6, 2)] = mass[(2, 6)];
        mass[(3, 3)] = p84789;
        mass[(3, 6)] = p15123 * t20194;
        mass[(6, 3)] = mass[(3, 6)];
        mass[(4, 4)] = p84789;
        mass[(4, 6)] = -p15123 * t74514;
        mass[(6, 4)] = mass[(4, 6)];
        mass[(5, 5)] = p84789;
        mass[(6, 6)] = lit::<Real>(0.08333333333333333)
            * (m1
                * (l_p * l_p * (t1329 + cos_psi * (cos_psi * t65891 + t9154 * t58004))
                    + p37024 * (lit::<Real>(1.0) - t12997 * t5985)) + p22266);
        let mut coriolis_force = zeros::<Real, 7, 1>();
        coriolis_force[0] = t67176 * t47383 + sin_phi * t16471 * t93315
            + lit::<Real>(2.0) * t907 * t26260 - t24542 * t26910 - t58322 * t97294
            - alpha_dot * t49081;
        coriolis_force[1] = sin_phi * t47556 + t96546 * t24542 * t36331
            + cos_phi * t907 * t46365 - p39567 * t93315 * t70965
            - cos_phi * t47383 * cos_theta * cos_theta - t58004 * t907 * t32745
            - alpha_dot * t36331 * t37788;
        coriolis_force[2] = sin_theta * t88075 * t96546 * t89931
            + t30094 * psi_dot * t32745 + alpha_dot * t89931 * t14537 - t47556
            - p20222 * t96546 * t26260 - p20222 * t70634 * t46365;
        coriolis_force[3] = t74514 * t84789 + cos_alpha * t64861 + t11399 * t74603
            + t44496 * t27784 + t74514 * t78950 - t27847 * t32960;
        coriolis_force[4] = t20194 * t84789 + sin_alpha * t64861 + t74603 * t44496
            + t20194 * t78950 - t86101 * t32960 - t11399 * t27784;
        coriolis_force[5] = phi_dot * t81737 * phi_dot + t70634 * t37764
            - t9154 * t96546 * t73821;
        coriolis_force[6] = t96546 * t49081 + t26910 * t37788 - t49326 * t47556
            - cos_psi * t96546 * t16471 * (t15037 * p37025 + t30036 * t12997)
            - cos_theta * t98753 * t47383
            - t16471 * t70634
                * (p37024 * t9154 - t98926 * (sin_theta * t9154 + cos_theta * cos_psi))
            - t98753 * lit::<Real>(2.0) * t70634 * t97294 - t907 * t82961 * t14537;
        let mut gravity = zeros::<Real, 7, 1>();
        gravity[0] = t35755 * t27634 * p31041;
        gravity[1] = (t1256
            * (sin_psi * (cos_theta * t39839 - t1256 * t98472 - cbeta * t98472 * a)
                + cos_psi * sbeta * a * (t85730 - t57630)) + sin_psi * t27634) * t7957;
        gravity[2] = sin_theta * t5985 * c * t39839 * t7957;
        gravity[5] = p29729;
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
        let p43364 = params.p43364;
        let p90489 = params.p90489;
        let p31041 = params.p31041;
        let p3257 = params.p3257;
        let p18761 = params.p18761;
        let p29978 = params.p29978;
        let p41416 = params.p41416;
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t10295 = b * cos_theta;
        let t20372 = cos_psi * t10295;
        let t36569 = lit::<Real>(2.0) * t20372 + c * sin_psi * sin_psi;
        let t41514 = cos_psi * cbeta;
        let t41595 = sin_psi * sbeta;
        let t39709 = (c * (t36569 - (t41514 + t41595) * p43364) - p90489).simd_sqrt();
        let t57561 = (c * (t36569 - p43364 * (t41514 - t41595)) - p90489).simd_sqrt();
        let t29520 = t39709 + t57561;
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let t7957 = cos_phi * p31041;
        let t1256 = cos_psi * c;
        let t27793 = lit::<Real>(1.0) / t39709;
        let t71893 = lit::<Real>(1.0) / t57561;
        let t46360 = t27793 + t71893;
        let t33721 = t10295 * t46360;
        let t14707 = t46360 * p3257;
        let t19414 = t27793 - t71893;
        let t26192 = cos_psi * p18761;
        let t54402 = p31041 * sin_phi;
        let t5690 = cos_psi * cos_psi * p29978;
        let t46409 = t27793 * t27793 * t27793;
        let t35309 = t71893 * t71893 * t71893;
        let t14409 = t46409 + t35309;
        let t398 = cbeta * t14409;
        let t64179 = t46409 - t35309;
        let t84921 = b * t14409;
        let mut stiffness = zeros::<Real, 7, 7>();
        stiffness[(0, 0)] = cos_psi * t29520 * t7957;
        stiffness[(0, 1)] = -(t1256
            * (sin_psi * (t33721 - t1256 * t46360 - t14707) + t19414 * t26192)
            + sin_psi * t29520) * t54402;
        stiffness[(1, 0)] = stiffness[(0, 1)];
        stiffness[(0, 2)] = -t46360 * t54402 * sin_theta * t5690;
        stiffness[(2, 0)] = stiffness[(0, 2)];
        stiffness[(1, 1)] = t7957
            * (cos_psi * t29520
                - c
                    * (cos_psi
                        * (c
                            * (t27793 + t71893
                                + sin_psi
                                    * (sin_psi
                                        * (c
                                            * (c * (sin_psi * sin_psi * t14409 - t46409 - t35309)
                                                + lit::<Real>(2.0)
                                                    * (t20372 * t14409
                                                        - a * (cos_psi * t398 + t41595 * t64179)))
                                            + a
                                                * (lit::<Real>(2.0) * t10295 * t398
                                                    - a * (cbeta * t398 - t14409 * p41416))
                                            - b * cos_theta * cos_theta * t84921
                                            - t46360 * lit::<Real>(4.0))
                                        - lit::<Real>(2.0) * p18761
                                            * (cos_psi * (t10295 * t64179 - p3257 * t64179)
                                                - c * t64179)) - a * p41416 * t14409 * a)
                            - (t20372 * t46360
                                - a * (cos_psi * cbeta * t46360 + t41595 * t19414))
                                * lit::<Real>(3.0))
                        + lit::<Real>(2.0) * (t33721 - t14707)));
        stiffness[(1, 2)] = -b * t7957 * t1256 * sin_theta
            * (lit::<Real>(2.0) * sin_psi * t46360
                - t1256
                    * (sin_psi * (t10295 * t14409 - t1256 * t14409 - a * t398)
                        + t26192 * t64179));
        stiffness[(2, 1)] = stiffness[(1, 2)];
        stiffness[(2, 2)] = t7957 * t5690
            * (cos_theta * t46360 + t1256 * t84921 * sin_theta * sin_theta);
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
        let p21624 = params.p21624;
        let p25153 = params.p25153;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let t70634 = cos_phi * psi_dot;
        let t78967 = lit::<Real>(2.0) * sin_phi;
        let t12997 = cos_phi * cos_phi;
        let t14836 = lit::<Real>(2.0) * sin_psi;
        let t65994 = cos_phi * lit::<Real>(2.0);
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let t54455 = cos_phi * sin_psi;
        let t64452 = cos_alpha * x_dot + sin_alpha * y_dot;
        let t1329 = sin_theta * sin_theta;
        let t81013 = x_dot * x_dot;
        let t43077 = y_dot * y_dot;
        let t89357 = z_dot * z_dot;
        -((alpha_dot
            * (l_p * l_p
                * (sin_theta
                    * (cos_psi
                        * ((cos_theta * phi_dot + sin_theta * t70634) * t78967
                            - alpha_dot
                                * (sin_theta * cos_psi * (t12997 - lit::<Real>(2.0))
                                    + cos_theta * sin_phi * t14836))
                        + t14836 * (sin_theta * phi_dot - cos_theta * t70634)
                        - alpha_dot * sin_theta)
                    - cos_psi * (theta_dot * t65994 + alpha_dot * cos_psi))
                + ((lit::<Real>(2.0) * (phi_dot * sin_psi - cos_psi * t70634 * sin_phi)
                    - alpha_dot * (lit::<Real>(1.0) - t12997 * cos_psi * cos_psi)) * h0
                    - lit::<Real>(2.0)
                        * ((sin_alpha * t54455 - sin_phi * cos_alpha) * x_dot
                            - (sin_phi * sin_alpha + t54455 * cos_alpha) * y_dot))
                    * p21624)
            + p21624
                * (t70634
                    * (cos_psi * lit::<Real>(2.0) * t64452 - t70634 * h0
                        - t14836 * z_dot)
                    - phi_dot
                        * (t78967 * (sin_psi * t64452 + cos_psi * z_dot) + phi_dot * h0
                            - t65994 * (sin_alpha * x_dot - cos_alpha * y_dot)))
            + l_p * l_p
                * (psi_dot
                    * (lit::<Real>(2.0)
                        * (sin_theta * cos_theta * phi_dot * cos_phi
                            + sin_phi * theta_dot)
                        - psi_dot * (lit::<Real>(1.0) - t12997 * t1329))
                    - t1329 * phi_dot * phi_dot - theta_dot * theta_dot)
            - lit::<Real>(12.0) * (t81013 + t43077 + t89357)) * m1
            - (lit::<Real>(12.0) * t81013 + lit::<Real>(12.0) * t43077
                + lit::<Real>(12.0) * t89357 + alpha_dot * alpha_dot * p25153) * m2)
            * lit::<Real>(0.041666666666666664)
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
        let p43364 = params.p43364;
        let p90489 = params.p90489;
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let cos_theta = theta.simd_cos();
        let t44707 = lit::<Real>(2.0) * cos_psi * b * cos_theta + c * sin_psi * sin_psi;
        let t41514 = cos_psi * cbeta;
        let t41595 = sin_psi * sbeta;
        let cos_phi = phi.simd_cos();
        ((lit::<Real>(2.0) * z
            - cos_psi
                * ((c * (t44707 - (t41514 + t41595) * p43364) - p90489).simd_sqrt()
                    + (c * (t44707 - p43364 * (t41514 - t41595)) - p90489).simd_sqrt())
                * cos_phi) * m1 + lit::<Real>(2.0) * z * m2) * g * lit::<Real>(0.5)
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
        let p37024 = params.p37024;
        let p75284 = params.p75284;
        let p39567 = params.p39567;
        let a = params.a;
        let cbeta = params.cbeta;
        let sbeta = params.sbeta;
        let p43364 = params.p43364;
        let p90489 = params.p90489;
        let p21624 = params.p21624;
        let p25153 = params.p25153;
        let p1897 = params.p1897;
        let p22906 = params.p22906;
        let p82641 = params.p82641;
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let t44541 = psi_dot * lit::<Real>(2.0);
        let t37073 = sin_phi * t44541;
        let t35293 = cos_psi * alpha_dot;
        let t79680 = cos_phi * t35293;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t1329 = sin_theta * sin_theta;
        let t84449 = lit::<Real>(2.0) * theta_dot;
        let t95225 = cos_psi * cos_theta;
        let t59066 = lit::<Real>(2.0) * b * t95225 + c * sin_psi * sin_psi;
        let t41514 = cos_psi * cbeta;
        let t41595 = sin_psi * sbeta;
        let t49088 = (c * (t59066 - (t41514 + t41595) * p43364) - p90489).simd_sqrt();
        let t32500 = (c * (t59066 - p43364 * (t41514 - t41595)) - p90489).simd_sqrt();
        let t90459 = t49088 + t32500;
        let t67176 = sin_theta * cos_theta;
        let t68820 = p75284 * t67176;
        let t8885 = p37024 - t1329 * p75284;
        let t10182 = psi_dot * cos_phi;
        let t14836 = lit::<Real>(2.0) * sin_psi;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let t6159 = sin_alpha * y_ddot;
        let t19541 = cos_alpha * x_ddot;
        let t39224 = alpha_dot * sin_psi;
        let t90761 = phi_dot - t39224;
        let t64047 = t84449 * t90761;
        let t47757 = alpha_dot * alpha_dot;
        let t79452 = t44541 * cos_phi;
        let t12872 = sin_psi * alpha_ddot - phi_ddot;
        let t54681 = theta_dot * t79452 - t12872;
        let t85912 = t44541 * phi_dot;
        let t67836 = cos_phi * psi_ddot;
        let t33165 = sin_phi * t85912 - t67836;
        let t33326 = lit::<Real>(1.0) / t49088;
        let t2363 = lit::<Real>(1.0) / t32500;
        let t68199 = t33326 + t2363;
        let t25546 = b * t68199;
        let t96546 = lit::<Real>(2.0) * phi_dot;
        let t32986 = sin_phi * t84449;
        let t38071 = sin_phi * alpha_ddot;
        let t5111 = sin_phi * psi_dot;
        let t46765 = phi_dot * phi_dot;
        let t79250 = cos_theta * phi_dot;
        let t12997 = cos_phi * cos_phi;
        let t51353 = psi_dot * psi_dot;
        let t6781 = cos_psi * alpha_ddot;
        let t89209 = sin_phi * (cos_psi * t85912 + sin_psi * phi_ddot - alpha_ddot)
            - cos_phi
                * (alpha_dot * t96546 + cos_psi * psi_ddot
                    - sin_psi * (t47757 + t46765 + t51353));
        let t8312 = alpha_dot
            * (sin_phi * (t14836 * phi_dot - alpha_dot) - cos_psi * t79452)
            - cos_phi * t12872 - sin_phi * t46765;
        let t68562 = cos_phi * (t44541 * (phi_dot + t39224) - t6781)
            + sin_phi * (psi_ddot + t35293 * t96546);
        let t98993 = phi_dot - alpha_dot * t14836;
        let t52912 = psi_dot * sin_theta;
        let t14841 = alpha_dot * lit::<Real>(2.0);
        let t54455 = cos_phi * sin_psi;
        let mut tau = zeros::<Real, 7, 1>();
        tau[0] = (sin_phi
            * (cos_psi
                * (alpha_dot
                    * ((t37073 - t79680) * p1897 * lit::<Real>(12.0)
                        - l_p * t1329 * l_p * (t37073 - t79680 - t84449))
                    + t90459 * p22906 + z_ddot * p21624 - alpha_ddot * t68820)
                + psi_dot * (t8885 * t10182 + alpha_dot * t68820 * t14836)
                + sin_psi * p21624 * (t6159 + t19541))
            + l_p
                * (cos_theta
                    * (t64047 - cos_phi * (cos_psi * sin_psi * t47757 + psi_ddot))
                    + sin_theta * t54681) * l_p * sin_theta
            - p21624
                * (h0 * (t12872 + t44541 * t35293)
                    + cos_phi * (sin_alpha * x_ddot - y_ddot * cos_alpha))) * p39567;
        tau[1] = -p39567
            * (cos_phi
                * (lit::<Real>(6.0)
                    * (lit::<Real>(2.0) * h0 * (h0 * t33165 - sin_psi * z_ddot)
                        - sin_psi * t90459 * g)
                    - cos_psi
                        * ((sin_psi
                            * (cos_theta * t25546 - cos_psi * c * t68199
                                - cbeta * t68199 * a)
                            + cos_psi * sbeta * a * (t33326 - t2363)) * p82641
                            + alpha_dot
                                * (cos_phi * (t8885 * t96546 - t8885 * t39224)
                                    - t68820 * t32986) + p21624 * (h0 * t38071 - t6159 - t19541)
                            - t1329 * p75284 * t38071)
                    - l_p * l_p
                        * (sin_theta
                            * (sin_theta
                                * (t96546 * (theta_dot + t5111) - t67836 - t84449 * t39224)
                                - cos_theta * t54681) - t64047))
                + p75284
                    * (alpha_dot
                        * (sin_theta
                            * (alpha_dot
                                * (cos_psi * lit::<Real>(2.0)
                                    * (sin_theta * sin_psi + sin_phi * t95225)
                                    - sin_phi * cos_theta)
                                + t96546
                                    * (sin_phi * cos_theta * sin_psi - cos_psi * sin_theta))
                            - t35293 * sin_psi) - psi_ddot
                        - sin_phi * (t67176 * t46765 - theta_ddot)));
        tau[2] = -p39567
            * (l_p * l_p
                * (sin_theta
                    * (phi_dot * (t79250 + sin_theta * t79452)
                        - alpha_dot
                            * (t14836 * (t79250 + sin_theta * t10182)
                                - cos_psi
                                    * (sin_phi * lit::<Real>(2.0)
                                        * (sin_theta * phi_dot - cos_theta * t10182)
                                        - alpha_dot
                                            * (sin_phi * sin_theta * t14836
                                                - t95225 * (t12997 - lit::<Real>(2.0))))
                                - alpha_dot * cos_theta) - cos_theta * t12997 * t51353)
                    + t39224 * (t79452 + sin_phi * t35293) + sin_phi * psi_ddot
                    - theta_ddot - cos_phi * t6781)
                - cos_phi * sin_theta * t25546 * p82641 * cos_psi * cos_psi);
        tau[3] = m1 * (x_ddot + h0 * (cos_alpha * t89209 - sin_alpha * t8312))
            + x_ddot * m2;
        tau[4] = m1 * (y_ddot + h0 * (sin_alpha * t89209 + cos_alpha * t8312))
            + y_ddot * m2;
        tau[5] = -(m1
            * (h0
                * (sin_psi * t33165
                    - cos_psi * (cos_phi * (t46765 + t51353) + sin_phi * phi_ddot))
                - z_ddot - g) - m2 * (z_ddot + g));
        tau[6] = -lit::<Real>(0.08333333333333333)
            * (m1
                * (l_p * l_p
                    * (sin_theta
                        * (cos_psi
                            * (cos_phi
                                * (sin_theta * t68562
                                    - cos_theta
                                        * (psi_dot * (psi_dot - t32986) + cos_phi * t35293 * t84449
                                            - phi_dot * t98993))
                                - sin_phi
                                    * (cos_theta
                                        * (psi_dot * t35293 * lit::<Real>(4.0) + alpha_ddot * t14836
                                            - phi_ddot) + sin_theta * t84449 * t98993)
                                - lit::<Real>(2.0)
                                    * ((sin_psi * t52912 - theta_dot * t95225) * t14841
                                        - sin_theta * t6781))
                            + sin_psi
                                * (t84449 * cos_theta * phi_dot + sin_theta * phi_ddot
                                    - cos_phi
                                        * (t52912 * (t5111 - t84449) + cos_theta * psi_ddot))
                            + cos_theta * t14841 * (t5111 - theta_dot)
                            - sin_theta * alpha_ddot)
                        + cos_psi
                            * (t90761 * t32986 + t44541 * t39224 - t6781
                                - cos_phi * theta_ddot))
                    + p21624
                        * (h0
                            * (cos_psi * (t85912 - cos_phi * t68562)
                                + sin_psi * (phi_ddot + sin_phi * cos_phi * t51353)
                                - alpha_ddot)
                            + cos_alpha * (y_ddot * t54455 + sin_phi * x_ddot)
                            - sin_alpha * (x_ddot * t54455 - sin_phi * y_ddot)))
                - alpha_ddot * m2 * p25153);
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
        let p37024 = params.p37024;
        let p75284 = params.p75284;
        let p39567 = params.p39567;
        let p15123 = params.p15123;
        let p37025 = params.p37025;
        let a = params.a;
        let cbeta = params.cbeta;
        let sbeta = params.sbeta;
        let p43364 = params.p43364;
        let p90489 = params.p90489;
        let p90350 = params.p90350;
        let p3257 = params.p3257;
        let p18761 = params.p18761;
        let p29978 = params.p29978;
        let p41416 = params.p41416;
        let p21624 = params.p21624;
        let p1897 = params.p1897;
        let p22906 = params.p22906;
        let p3593 = params.p3593;
        let p26601 = params.p26601;
        let p71869 = params.p71869;
        let p29787 = params.p29787;
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t44541 = psi_dot * lit::<Real>(2.0);
        let t22044 = sin_theta * t44541;
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let t47757 = alpha_dot * alpha_dot;
        let t51353 = psi_dot * psi_dot;
        let t5985 = cos_psi * cos_psi;
        let t73970 = t51353 - t47757 * t5985;
        let t98926 = l_p * sin_theta * l_p;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let t40730 = sin_alpha * x_ddot - y_ddot * cos_alpha;
        let t37073 = sin_phi * t44541;
        let t35293 = cos_psi * alpha_dot;
        let t79680 = cos_phi * t35293;
        let t96152 = t37073 - t79680;
        let t1329 = sin_theta * sin_theta;
        let t78446 = l_p * l_p * t1329;
        let t82961 = lit::<Real>(2.0) * alpha_dot;
        let t285 = lit::<Real>(2.0) * cos_psi;
        let t98055 = cos_theta * b;
        let t83467 = t285 * t98055 + c * sin_psi * sin_psi;
        let t41514 = cos_psi * cbeta;
        let t41595 = sin_psi * sbeta;
        let t28386 = (c * (t83467 - (t41514 + t41595) * p43364) - p90489).simd_sqrt();
        let t10762 = (c * (t83467 - p43364 * (t41514 - t41595)) - p90489).simd_sqrt();
        let t22417 = t28386 + t10762;
        let t2732 = p21624 * z_ddot;
        let t67176 = sin_theta * cos_theta;
        let t68820 = p75284 * t67176;
        let t35719 = alpha_ddot * t68820;
        let t89633 = t2732 - t35719;
        let t75046 = t1329 * p75284;
        let t53516 = p37024 - t75046;
        let t10182 = psi_dot * cos_phi;
        let t53491 = t53516 * t10182;
        let t77820 = sin_psi * alpha_dot;
        let t25170 = sin_alpha * y_ddot + x_ddot * cos_alpha;
        let t55440 = lit::<Real>(2.0) * t5985;
        let t81915 = t55440 - lit::<Real>(1.0);
        let t47802 = alpha_dot * cos_phi;
        let t30217 = theta_dot * lit::<Real>(2.0);
        let t1256 = cos_psi * c;
        let t16018 = lit::<Real>(1.0) / t28386;
        let t89401 = lit::<Real>(1.0) / t10762;
        let t158 = t16018 + t89401;
        let t19560 = t98055 * t158;
        let t48980 = t158 * p3257;
        let t99115 = p22906
            * (t28386 + t10762 + t1256 * (t19560 - t1256 * t158 - t48980));
        let t5111 = sin_phi * psi_dot;
        let t88262 = t5111 - t79680;
        let t53735 = p37024 * t88262 - t78446 * (t88262 - theta_dot);
        let t32172 = t25170 * p3593;
        let t36339 = alpha_dot * t68820;
        let t23397 = psi_dot * t36339;
        let t79236 = t16018 - t89401;
        let t8795 = g * t79236;
        let t6476 = t1256 * p18761;
        let t6781 = cos_psi * alpha_ddot;
        let t2350 = t96152 - t30217;
        let t79395 = t30217 * phi_dot;
        let t45599 = t77820 * t2350 + t79395;
        let t35755 = sin_phi * cos_psi;
        let t42290 = psi_ddot * cos_phi;
        let t96786 = alpha_ddot * t35755 + t42290;
        let t36522 = theta_dot * cos_phi;
        let t40321 = t44541 * t36522;
        let t12872 = sin_psi * alpha_ddot - phi_ddot;
        let t93421 = lit::<Real>(2.0) * cos_theta;
        let t50278 = sin_phi * sin_theta;
        let t49977 = t5985 * p26601;
        let t89817 = t158 * t50278 * t49977;
        let t57174 = sin_phi * sin_psi;
        let t90075 = sin_theta * phi_dot;
        let t263 = t30217 * t90075;
        let t96546 = lit::<Real>(2.0) * phi_dot;
        let t64659 = t35293 * t96546;
        let t86964 = psi_ddot + t64659;
        let t1799 = sin_theta * t86964;
        let t67833 = theta_dot * cos_theta;
        let t42422 = lit::<Real>(2.0) * cos_phi;
        let t74100 = cos_theta * phi_ddot;
        let t92714 = lit::<Real>(1.0) - t1329;
        let t85912 = t44541 * phi_dot;
        let t97515 = sin_psi * phi_dot;
        let t93994 = cos_psi * cos_phi;
        let t93391 = lit::<Real>(1.0) - t55440;
        let t88712 = alpha_dot * t93391;
        let t46765 = phi_dot * phi_dot;
        let t41484 = cos_theta * t30217;
        let t76186 = sin_theta * alpha_ddot;
        let t63019 = alpha_dot * t41484 + t76186;
        let t1620 = cos_phi * theta_ddot;
        let t12997 = cos_phi * cos_phi;
        let t37841 = lit::<Real>(2.0) * t12997;
        let t63240 = lit::<Real>(1.0) - t37841;
        let t15608 = t37841 - lit::<Real>(1.0);
        let t15037 = sin_phi * sin_phi;
        let t18765 = lit::<Real>(1.0) - t15037;
        let t29446 = t18765 * p37025 + t75046 * t15037;
        let t8542 = cos_psi * t285;
        let t61139 = lit::<Real>(1.0) + t15037;
        let t15414 = sin_psi * lit::<Real>(4.0);
        let t55921 = t16018 * t16018 * t16018;
        let t68019 = t89401 * t89401 * t89401;
        let t93028 = t55921 + t68019;
        let t7872 = cbeta * t93028;
        let t94998 = t55921 - t68019;
        let t74109 = cos_theta * cos_theta;
        let t79903 = b * t93028;
        let t27777 = cos_psi * t158;
        let t73588 = t10182 + sin_phi * t35293;
        let t71479 = sin_phi * cos_theta;
        let t98753 = sin_theta * sin_psi + cos_theta * t35755;
        let t14836 = lit::<Real>(2.0) * sin_psi;
        let t38853 = t158 * t14836;
        let t33953 = t1256
            * (sin_psi * (t98055 * t93028 - t1256 * t93028 - a * t7872)
                + cos_psi * p18761 * t94998);
        let t80607 = t90075 - cos_theta * t10182;
        let t76198 = cos_theta * cos_phi;
        let t1836 = sin_theta * lit::<Real>(2.0);
        let t7839 = sin_psi * cos_phi;
        let t62789 = cos_theta * p75284;
        let t32464 = phi_dot - sin_psi * t82961;
        let t56047 = sin_psi * t80607;
        let t70380 = sin_theta * alpha_dot;
        let t47051 = sin_phi * alpha_dot;
        let t98072 = lit::<Real>(1.0) - lit::<Real>(2.0) * t1329;
        let t95708 = phi_dot * t98072;
        let t74862 = t67176 * lit::<Real>(4.0);
        let t41342 = t47757 + t51353 + t46765;
        let t83831 = t82961 * phi_dot + cos_psi * psi_ddot - sin_psi * t41342;
        let t59594 = cos_psi * t85912 + sin_psi * phi_ddot - alpha_ddot;
        let t75410 = sin_phi * t83831 + cos_phi * t59594;
        let t76871 = sin_psi * t96546 - alpha_dot;
        let t68293 = alpha_dot * (cos_phi * t76871 + t44541 * t35755) + sin_phi * t12872
            - cos_phi * t46765;
        let t41676 = sin_phi * t85912 - t42290;
        let t55602 = sin_phi * phi_ddot;
        let t58 = sin_psi * t41676 - cos_psi * (cos_phi * t41342 + t55602);
        let t34363 = phi_dot * t35755 + sin_psi * t10182;
        let t51535 = t82961 * t34363 - alpha_ddot * t93994;
        let t27546 = sin_phi * t59594 - cos_phi * t83831;
        let t41445 = alpha_dot * (sin_phi * t76871 - t44541 * t93994) - cos_phi * t12872
            - sin_phi * t46765;
        let t41007 = t51353 + t46765;
        let t14035 = sin_phi * psi_ddot;
        let t11171 = t77820 + phi_dot;
        let t71143 = t44541 * t11171 - t6781;
        let t91544 = t5111 - theta_dot;
        let t88669 = sin_psi * t91544;
        let t89267 = t35293 * lit::<Real>(4.0);
        let t32139 = sin_phi * theta_dot;
        let t70871 = phi_ddot - alpha_ddot * t14836;
        let t40387 = phi_dot * t32464;
        let t39557 = phi_dot - t77820;
        let t86121 = cos_phi * t39557;
        let t43214 = sin_phi * t30217;
        let t87748 = psi_dot - t43214;
        let t76020 = phi_dot * t93994;
        let t28898 = lit::<Real>(2.0) - t12997;
        let t11803 = t37073 - theta_dot * t28898;
        let t57652 = sin_phi * phi_dot;
        let t12600 = t82961 * t57652 - cos_phi * alpha_ddot;
        let t39972 = psi_dot - t32139;
        let t78882 = sin_theta * (psi_dot * t28898 - t43214) + phi_dot * t76198;
        let t51032 = psi_dot * t35755;
        let t10804 = psi_dot * t87748 + t79680 * t30217 - t40387;
        let t43501 = psi_dot * t89267 - t70871;
        let t27784 = sin_theta * psi_dot;
        let t2079 = t97515 - alpha_dot;
        let t45155 = theta_dot * t68820;
        let t88075 = cos_theta * sin_psi - sin_theta * t35755;
        let t79250 = cos_theta * phi_dot;
        let t69834 = sin_theta * t10182;
        let t34996 = t79250 + t69834 - alpha_dot * t88075;
        let t60403 = t34996 * p71869;
        let t64775 = sin_theta * t60403;
        let t2939 = cos_theta
            * (t56047
                + cos_psi
                    * (sin_phi * (t79250 + t69834)
                        - alpha_dot
                            * (sin_theta * cos_psi * (t12997 - lit::<Real>(2.0))
                                + t93421 * t57174)) - t70380);
        let t7816 = t51032 + cos_phi * t2079;
        let t72102 = sin_phi * t39557;
        let t6365 = cos_psi * t10182;
        let t41136 = sin_phi * t2079 - t6365;
        let mut dtau_dq = zeros::<Real, 7, 7>();
        dtau_dq[(0, 0)] = -((sin_phi
            * (theta_dot * t22044 - cos_theta * (cos_psi * sin_psi * t47757 + psi_ddot))
            - sin_theta * t73970) * t98926 + (t73970 * h0 - sin_phi * t40730) * p21624
            - cos_phi
                * (cos_psi
                    * ((t96152 * p37024 - (t96152 - theta_dot) * t78446) * t82961
                        + t22417 * p22906 + t89633)
                    + lit::<Real>(2.0)
                        * (psi_dot * (t53491 + t68820 * t77820)
                            + sin_psi * t25170 * p3593))) * p39567;
        dtau_dq[(0, 1)] = p39567
            * (alpha_dot
                * (psi_dot * sin_psi * p1897 * lit::<Real>(24.0)
                    - l_p * t67176 * l_p * (t81915 * t47802 + cos_psi * t30217))
                - sin_phi
                    * (sin_psi * (t89633 + t99115 + t82961 * t53735)
                        - t285 * (t32172 + t23397 - lit::<Real>(3.0) * t8795 * t6476))
                - (p37024 + t75046) * t6781);
        dtau_dq[(0, 2)] = -p39567
            * (l_p * l_p
                * (t45599 - t96786
                    - (sin_theta
                        * (t40321 - sin_phi * (t35293 * t2350 + t51353 * cos_phi)
                            - t12872) + cos_theta * (t45599 - t96786)) * t93421)
                + t89817);
        dtau_dq[(0, 6)] = -(sin_alpha * (x_ddot * t57174 + y_ddot * cos_phi)
            - cos_alpha * (y_ddot * t57174 - x_ddot * cos_phi)) * p15123;
        dtau_dq[(1, 0)] = p39567
            * (sin_phi
                * (l_p * l_p
                    * (t79395
                        - sin_theta
                            * (t263 - (t1799 + t44541 * t67833) * t42422 - t74100))
                    - sin_psi
                        * (t2732 + t35719 + t99115
                            + t82961
                                * (l_p * l_p * (theta_dot * t92714 + t79680 * t1329)
                                    - t79680 * p37024))
                    - lit::<Real>(6.0)
                        * (cos_psi
                            * (lit::<Real>(2.0) * h0
                                * (h0 * t47802 * phi_dot * lit::<Real>(4.0) - t25170)
                                + t8795 * t6476)
                            + psi_ddot * cos_phi * p1897 * lit::<Real>(4.0)))
                + l_p * l_p
                    * (sin_theta
                        * (cos_phi
                            * (sin_theta * t42422 * (t85912 - t6781)
                                - cos_theta
                                    * (alpha_dot
                                        * (lit::<Real>(2.0) * (t97515 + t30217 * t93994) - t88712)
                                        - t46765)) + cos_psi * t63019 - sin_theta * t85912) - t1620)
                + p37024 * (t85912 * t63240 + t6781 * t15608));
        dtau_dq[(1, 1)] = -p39567
            * (alpha_dot
                * (t96546 * (sin_psi * t29446 + t68820 * t35755)
                    - alpha_dot
                        * (p37024 * (lit::<Real>(1.0) - t15037 - t18765 * t8542)
                            - l_p * l_p
                                * (lit::<Real>(1.0) - t55440
                                    - sin_theta
                                        * (sin_theta * (lit::<Real>(1.0) + t15037 - t8542 * t61139)
                                            + cos_theta * t35755 * t15414))))
                - cos_phi
                    * (p22906
                        * (cos_psi * t22417
                            - c
                                * (cos_psi
                                    * (c
                                        * (t16018 + t89401
                                            + sin_psi
                                                * (sin_psi
                                                    * (c
                                                        * (c * (sin_psi * sin_psi * t93028 - t55921 - t68019)
                                                            + lit::<Real>(2.0)
                                                                * (cos_psi * t98055 * t93028
                                                                    - a * (cos_psi * t7872 + t41595 * t94998)))
                                                        + a
                                                            * (lit::<Real>(2.0) * t98055 * t7872
                                                                - a * (cbeta * t7872 - t93028 * p41416))
                                                        - b * t74109 * t79903 - t158 * lit::<Real>(4.0))
                                                    - lit::<Real>(2.0) * p18761
                                                        * (cos_psi * (t98055 * t94998 - p3257 * t94998)
                                                            - c * t94998)) - a * p41416 * t93028 * a)
                                        - lit::<Real>(3.0)
                                            * (t98055 * t27777
                                                - a * (cbeta * t27777 + t41595 * t79236)))
                                    + lit::<Real>(2.0) * (t19560 - t48980)))
                        + sin_psi
                            * (p75284 * t50278 * t63019
                                - p21624 * (sin_phi * h0 * alpha_ddot - t25170))
                        + cos_psi * (t2732 + l_p * t63019 * cos_theta * l_p)));
        dtau_dq[(1, 2)] = p39567
            * (l_p * l_p
                * (t93421
                    * (cos_phi
                        * (sin_theta
                            * (t96546 * (theta_dot + t88262) - t96786
                                - t77820 * (t30217 - t79680))
                            - cos_theta * (t30217 * t73588 - t12872)) + t46765 * t71479
                        - alpha_dot
                            * (alpha_dot * (t285 * t98753 - t71479)
                                + t96546 * (cos_theta * t57174 - sin_theta * cos_psi)))
                    + sin_phi
                        * (alpha_dot
                            * (lit::<Real>(2.0) * (t97515 + theta_dot * t93994) - t88712)
                            - t46765) + cos_phi * (t40321 - t12872))
                - sin_theta * p26601 * t93994 * (t38853 - t33953));
        dtau_dq[(1, 6)] = t40730 * p15123 * t93994;
        dtau_dq[(2, 0)] = p39567
            * (l_p * l_p
                * (sin_phi * (t22044 * t80607 - t6781) - t42290
                    - alpha_dot
                        * (cos_psi
                            * (cos_phi
                                * (t77820
                                    + (t90075 - alpha_dot * t98753 - t44541 * t76198) * t1836)
                                + t44541 * t67176) - t44541 * t57174 * t92714)) - t89817);
        dtau_dq[(2, 1)] = p39567
            * (t285
                * (sin_theta
                    * (cos_phi
                        * (lit::<Real>(3.0) * g * p29978 * (t33953 - t38853)
                            + t47757 * t7839 * t62789) + alpha_dot * t62789 * t32464)
                    - alpha_dot * p75284
                        * (t10182 * t74109
                            - sin_phi * t35293
                                * (lit::<Real>(1.0) - lit::<Real>(2.0) * t74109)))
                + p75284
                    * ((alpha_dot + t1836 * (t56047 - t70380)) * t47051
                        - alpha_ddot * t7839));
        dtau_dq[(2, 2)] = -p39567
            * (l_p * l_p
                * (phi_dot * (t95708 + t10182 * t74862)
                    - alpha_dot
                        * (t14836 * (t95708 + t44541 * cos_phi * t67176)
                            - cos_psi
                                * (sin_phi * lit::<Real>(2.0)
                                    * (t67176 * t96546 - t10182 * t98072)
                                    - alpha_dot
                                        * (cos_psi
                                            * (lit::<Real>(2.0) * t98072 - cos_phi * cos_phi * t98072)
                                            + t57174 * t74862)) - alpha_dot * t98072)
                    - t51353 * t12997 * t98072)
                - cos_phi * t49977 * (cos_theta * t158 + t1329 * t1256 * t79903));
        dtau_dq[(3, 0)] = p15123 * (cos_alpha * t75410 - sin_alpha * t68293);
        dtau_dq[(3, 1)] = -p15123 * (cos_alpha * t58 + sin_alpha * t51535);
        dtau_dq[(3, 6)] = -p15123 * (sin_alpha * t27546 + cos_alpha * t41445);
        dtau_dq[(4, 0)] = p15123 * (sin_alpha * t75410 + cos_alpha * t68293);
        dtau_dq[(4, 1)] = -p15123 * (sin_alpha * t58 - cos_alpha * t51535);
        dtau_dq[(4, 6)] = p15123 * (cos_alpha * t27546 - sin_alpha * t41445);
        dtau_dq[(5, 0)] = -p15123
            * (cos_psi * (sin_phi * t41007 - cos_phi * phi_ddot)
                + sin_psi * (cos_phi * t85912 + t14035));
        dtau_dq[(5, 1)] = -p15123
            * (sin_psi * (t55602 + cos_phi * t41007) + cos_psi * t41676);
        dtau_dq[(6, 0)] = -p39567
            * (cos_psi
                * (p37024
                    * (psi_ddot + t64659
                        + t42422 * (sin_phi * t71143 - cos_phi * t86964))
                    - l_p * l_p
                        * (sin_theta
                            * (t1799
                                + cos_phi
                                    * (t1836
                                        * (phi_dot * (theta_dot + t37073 - t35293 * t42422)
                                            + t82961 * t88669 - t96786)
                                        - cos_theta
                                            * (psi_dot * lit::<Real>(4.0) * (t36522 - t35293)
                                                + t89267 * t32139 + t70871))
                                - cos_theta
                                    * (sin_phi * (t51353 - t40387) - theta_dot * t44541))
                            - t30217 * t86121 - sin_phi * theta_ddot))
                + t42422 * (t32172 + t23397)
                - sin_psi
                    * (psi_dot
                        * (psi_dot * (t63240 * p37025 + t75046 * t15608)
                            + sin_phi * t75046 * t30217)
                        - sin_phi * (t40730 * p21624 + psi_ddot * t68820)));
        dtau_dq[(6, 1)] = p39567
            * (l_p * l_p
                * (sin_theta
                    * (sin_psi
                        * (cos_phi
                            * (psi_dot * (t90075 * t42422 - cos_theta * t87748)
                                + cos_theta * t46765 + psi_ddot * t50278)
                            - sin_phi * (t263 - t74100))
                        - cos_psi
                            * (cos_theta
                                * (t79395 - t42290
                                    - alpha_dot * lit::<Real>(4.0) * (t76020 - sin_psi * t11803)
                                    - alpha_ddot * t35755 * lit::<Real>(4.0))
                                - sin_theta
                                    * (cos_phi
                                        * (psi_dot * (t5111 - t30217 - t79680 * lit::<Real>(4.0))
                                            + t14836 * t12600) + t35293 * t39972 * lit::<Real>(8.0)
                                        + alpha_ddot * t15414 - phi_ddot))
                        - lit::<Real>(2.0) * (alpha_dot * t78882 + alpha_ddot * t71479))
                    + t82961 * (psi_dot * t93391 + t81915 * t32139)
                    + sin_psi * (t30217 * t57652 - t1620 - t285 * alpha_ddot))
                + p21624
                    * (h0
                        * (sin_psi * t85912
                            - cos_phi
                                * (psi_dot * (t51032 + t42422 * (t97515 + t88712))
                                    + sin_psi * (t14035 + t285 * t12600)) - cos_psi * phi_ddot)
                        + t40730 * t93994));
        dtau_dq[(6, 2)] = -p75284 * p39567
            * (cos_psi
                * (t93421
                    * (cos_phi
                        * (sin_theta * (cos_phi * t71143 + sin_phi * t86964)
                            - cos_theta * t10804)
                        - sin_phi * (cos_theta * t43501 + sin_theta * t30217 * t32464)
                        - lit::<Real>(2.0)
                            * (t82961 * (sin_psi * t27784 - cos_psi * t67833)
                                - sin_theta * t6781)) + cos_phi * t10804 + sin_phi * t43501
                    - theta_dot * t89267)
                + t93421
                    * (sin_psi
                        * (phi_dot * t41484 + sin_theta * phi_ddot
                            - cos_phi
                                * (t27784 * (t5111 - t30217) + cos_theta * psi_ddot))
                        + cos_theta * t82961 * t91544 - t76186) + psi_ddot * t7839
                - t30217 * t2079 - t44541 * t47051);
        dtau_dq[(6, 6)] = p15123
            * (sin_alpha * (y_ddot * t7839 + sin_phi * x_ddot)
                + cos_alpha * (x_ddot * t7839 - sin_phi * y_ddot));
        let mut dtau_dqd = zeros::<Real, 7, 7>();
        dtau_dqd[(0, 0)] = p90350 * t45155;
        dtau_dqd[(0, 1)] = p90350
            * (sin_phi * (t53491 + alpha_dot * (t98926 * t88075 + p37024 * t35755))
                + t75046 * t36522 - t35293 * p37024);
        dtau_dqd[(0, 2)] = t64775;
        dtau_dqd[(0, 6)] = -p90350
            * (cos_psi * (psi_dot * p37024 + t36339 * t7839 - sin_phi * t53735)
                - t68820 * t88669);
        dtau_dqd[(1, 0)] = p90350
            * (l_p * l_p * (sin_theta * (sin_phi * t34996 + sin_theta * t36522) - t36522)
                - p37024 * (sin_phi * t10182 - t35293 * t18765));
        dtau_dqd[(1, 1)] = -cos_phi * p90350 * (t53516 * t57652 + t68820 * t36522);
        dtau_dqd[(1, 2)] = -t76198 * t60403;
        dtau_dqd[(1, 6)] = p90350
            * (cos_psi
                * (phi_dot * t29446
                    - alpha_dot
                        * (sin_psi
                            * (p37024 * t18765
                                - l_p * l_p
                                    * (lit::<Real>(1.0) - sin_theta * sin_theta * t61139))
                            + lit::<Real>(2.0) * t68820 * t35755)
                    - sin_phi * t68820 * t36522)
                - t62789
                    * (sin_psi * (phi_dot * t50278 - cos_theta * t36522)
                        - alpha_dot * t50278));
        dtau_dqd[(2, 0)] = -t64775;
        dtau_dqd[(2, 1)] = -cos_phi * p71869 * (phi_dot - cos_theta * t34996);
        dtau_dqd[(2, 6)] = p71869 * (t2939 - t35755 * t39557);
        dtau_dqd[(3, 0)] = (cos_alpha * t7816 + sin_alpha * t72102) * p29787;
        dtau_dqd[(3, 1)] = p29787 * (cos_alpha * t34363 + sin_alpha * t79680);
        dtau_dqd[(3, 6)] = -p29787 * (sin_alpha * t41136 + cos_alpha * t86121);
        dtau_dqd[(4, 0)] = p29787 * (sin_alpha * t7816 - cos_alpha * t72102);
        dtau_dqd[(4, 1)] = p29787 * (sin_alpha * t34363 - cos_alpha * t79680);
        dtau_dqd[(4, 6)] = -p29787 * (sin_alpha * t86121 - cos_alpha * t41136);
        dtau_dqd[(5, 0)] = p29787 * (t76020 - psi_dot * t57174);
        dtau_dqd[(5, 1)] = -p29787 * (phi_dot * t57174 - t6365);
        dtau_dqd[(6, 0)] = -p90350
            * (cos_psi
                * (l_p * l_p
                    * (t32139 + sin_theta * (cos_phi * t34996 - theta_dot * t50278))
                    + sin_phi * p37024 * t88262) + sin_psi * t45155);
        dtau_dqd[(6, 1)] = -p90350
            * (l_p * l_p
                * (sin_theta
                    * (cos_psi
                        * (cos_phi * (sin_theta * cos_phi * t11171 - cos_theta * t39972)
                            - t82961 * t98753) + cos_theta * t47051
                        - sin_theta * t7839 * t91544) + sin_psi * t35293)
                + p37024
                    * (cos_psi * (phi_dot * t15037 - t77820 * t12997)
                        + t10182 * t57174));
        dtau_dqd[(6, 2)] = -p71869 * (t2939 + sin_psi * t73588);
        dtau_dqd[(6, 6)] = p90350
            * (l_p * l_p
                * (cos_psi
                    * (sin_theta
                        * (sin_psi * t78882
                            - cos_psi
                                * (cos_phi * phi_dot * t50278 - cos_theta * t11803))
                        - sin_psi * t39972) - t67176 * t91544)
                + p37024 * t93994 * t34363);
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
        let p37024 = params.p37024;
        let p75284 = params.p75284;
        let p39567 = params.p39567;
        let p20222 = params.p20222;
        let p15123 = params.p15123;
        let p84789 = params.p84789;
        let p22266 = params.p22266;
        let p37025 = params.p37025;
        let a = params.a;
        let cbeta = params.cbeta;
        let sbeta = params.sbeta;
        let p43364 = params.p43364;
        let p90489 = params.p90489;
        let p31041 = params.p31041;
        let p29729 = params.p29729;
        let p90350 = params.p90350;
        let p3257 = params.p3257;
        let p18761 = params.p18761;
        let p29978 = params.p29978;
        let p41416 = params.p41416;
        let p21624 = params.p21624;
        let p1897 = params.p1897;
        let p22906 = params.p22906;
        let p3593 = params.p3593;
        let p71869 = params.p71869;
        let p29787 = params.p29787;
        let p8909 = params.p8909;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t1329 = sin_theta * sin_theta;
        let t30036 = p75284 * t1329;
        let t55016 = p37024 + t30036;
        let t67176 = sin_theta * cos_theta;
        let t68820 = p75284 * t67176;
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let t63512 = p39567 * cos_phi;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let t9154 = sin_psi * sin_phi;
        let t35755 = sin_phi * cos_psi;
        let t86585 = sin_theta * sin_psi;
        let t89323 = t86585 + cos_theta * t35755;
        let t98926 = l_p * sin_theta * l_p;
        let t12997 = cos_phi * cos_phi;
        let t49326 = cos_phi * cos_psi;
        let t12771 = p15123 * t49326;
        let t54455 = cos_phi * sin_psi;
        let t88075 = cos_theta * sin_psi - sin_theta * t35755;
        let t74669 = t98926 * t88075 + p37024 * t35755;
        let t20194 = sin_alpha * t54455 - cos_alpha * sin_phi;
        let t74514 = sin_alpha * sin_phi + cos_alpha * t54455;
        let t92812 = t12997 - lit::<Real>(2.0);
        let t94226 = sin_theta * t92812;
        let t5985 = cos_psi * cos_psi;
        let t90946 = p37024 - t30036;
        let t5111 = sin_phi * psi_dot;
        let t84449 = lit::<Real>(2.0) * theta_dot;
        let t70634 = cos_phi * psi_dot;
        let t55552 = psi_dot * p1897;
        let t38835 = t68820 * alpha_dot;
        let t9167 = t54455 * t38835;
        let t91241 = lit::<Real>(2.0) * psi_dot;
        let t19686 = sin_phi * t91241;
        let t51063 = t49326 * alpha_dot;
        let t69501 = t19686 - t51063;
        let t79514 = p37024 * t69501;
        let t57096 = t69501 - t84449;
        let t54050 = l_p * t1329 * l_p;
        let t91544 = t5111 - theta_dot;
        let t74364 = sin_psi * lit::<Real>(2.0);
        let t59657 = t5111 - t51063;
        let t96546 = lit::<Real>(2.0) * phi_dot;
        let t47757 = alpha_dot * alpha_dot;
        let t76402 = sin_psi * t47757;
        let t79250 = cos_theta * phi_dot;
        let t5263 = sin_theta * cos_phi;
        let t96492 = t79250 + t91241 * t5263;
        let t56771 = phi_dot * t74364 - alpha_dot;
        let t57652 = sin_phi * phi_dot;
        let t55474 = cos_phi * theta_dot;
        let t52293 = sin_theta * t57652 - cos_theta * t55474;
        let t68649 = cos_psi * lit::<Real>(2.0);
        let t35293 = cos_psi * alpha_dot;
        let t50321 = cos_theta * theta_dot;
        let t34410 = cos_psi * t76402;
        let t77820 = sin_psi * alpha_dot;
        let t39557 = phi_dot - t77820;
        let t86121 = cos_phi * t39557;
        let t58592 = t84449 * t86121;
        let t97717 = psi_dot * t5263;
        let t73624 = t79250 + t97717;
        let t90075 = sin_theta * phi_dot;
        let t7301 = t90075 - cos_theta * t70634;
        let t44439 = sin_phi * lit::<Real>(2.0);
        let t1836 = sin_theta * lit::<Real>(2.0);
        let t51353 = psi_dot * psi_dot;
        let t32024 = t12997 * t51353;
        let t67556 = t35755 * alpha_dot;
        let t97515 = sin_psi * phi_dot;
        let t82961 = lit::<Real>(2.0) * alpha_dot;
        let t93159 = t35755 * t91241;
        let t26071 = cos_phi * (t97515 - t82961) + t93159;
        let t32464 = phi_dot - sin_psi * t82961;
        let t44404 = sin_phi * t32464;
        let t56818 = t49326 * t91241;
        let t24025 = t54455 * t51353;
        let t7048 = t49326 * phi_dot;
        let t32986 = sin_phi * t84449;
        let t36958 = psi_dot - t32986;
        let t24598 = psi_dot * (t96546 * t5263 - cos_theta * t36958);
        let t46765 = phi_dot * phi_dot;
        let t79817 = cos_theta * t46765;
        let t28898 = lit::<Real>(2.0) - t12997;
        let t76198 = cos_theta * cos_phi;
        let t8808 = sin_theta * (psi_dot * t28898 - t32986) + phi_dot * t76198;
        let t27941 = t19686 - theta_dot * t28898;
        let t1231 = sin_psi * t8808 - cos_psi * (t5263 * t57652 - cos_theta * t27941);
        let t95563 = sin_theta * t84449;
        let t2079 = t97515 - alpha_dot;
        let t68428 = cos_theta * t84449;
        let t66357 = sin_theta * (t5111 - t84449);
        let t85255 = cos_theta * sin_phi;
        let t72102 = sin_phi * t39557;
        let t15037 = sin_phi * sin_phi;
        let t52153 = phi_dot * t15037 - t12997 * t77820;
        let t92554 = t54455 * t5111;
        let t98055 = cos_theta * b;
        let t41625 = t68649 * t98055 + c * sin_psi * sin_psi;
        let t41514 = cos_psi * cbeta;
        let t41595 = sin_psi * sbeta;
        let t83664 = (c * (t41625 - (t41514 + t41595) * p43364) - p90489).simd_sqrt();
        let t97956 = (c * (t41625 - p43364 * (t41514 - t41595)) - p90489).simd_sqrt();
        let t63133 = t83664 + t97956;
        let t1256 = cos_psi * c;
        let t6808 = lit::<Real>(1.0) / t83664;
        let t90671 = lit::<Real>(1.0) / t97956;
        let t70917 = t6808 + t90671;
        let t93580 = t98055 * t70917;
        let t15648 = t70917 * p3257;
        let t25244 = t93580 - t1256 * t70917 - t15648;
        let t71323 = t6808 - t90671;
        let t63576 = t71323 * p18761;
        let t25719 = t5985 * p29978;
        let t48723 = t70917 * t25719;
        let t57487 = sin_theta * t91241;
        let t75680 = t51353 - t5985 * t47757;
        let t54307 = t90946 * t70634;
        let t55440 = lit::<Real>(2.0) * t5985;
        let t81915 = t55440 - lit::<Real>(1.0);
        let t8231 = p22906 * (t83664 + t97956 + t1256 * t25244);
        let t88220 = p37024 * t59657 - t54050 * (t59657 - theta_dot);
        let t49262 = psi_dot * t38835;
        let t35080 = t1256 * t63576;
        let t49823 = t84449 * phi_dot;
        let t90941 = t57096 * t77820 + t49823;
        let t69273 = t91241 * t55474;
        let t97021 = cos_theta * lit::<Real>(2.0);
        let t94066 = sin_theta * sin_phi;
        let t11187 = t48723 * p22906 * t94066;
        let t55272 = phi_dot * t95563;
        let t57532 = cos_psi * phi_dot * t82961;
        let t65994 = cos_phi * lit::<Real>(2.0);
        let t92714 = lit::<Real>(1.0) - t1329;
        let t28107 = alpha_dot * lit::<Real>(4.0);
        let t41201 = phi_dot * t91241;
        let t93391 = lit::<Real>(1.0) - t55440;
        let t88712 = alpha_dot * t93391;
        let t43693 = t12997 * lit::<Real>(2.0);
        let t41268 = lit::<Real>(1.0) - t43693;
        let t61796 = t43693 - lit::<Real>(1.0);
        let t18765 = lit::<Real>(1.0) - t15037;
        let t572 = t18765 * p37025 + t30036 * t15037;
        let t34064 = cos_psi * t68649;
        let t61139 = lit::<Real>(1.0) + t15037;
        let t15414 = sin_psi * lit::<Real>(4.0);
        let t20773 = t6808 * t6808 * t6808;
        let t9710 = t90671 * t90671 * t90671;
        let t10820 = t20773 + t9710;
        let t17755 = cbeta * t10820;
        let t53646 = t20773 - t9710;
        let t74109 = cos_theta * cos_theta;
        let t25476 = b * t10820;
        let t26189 = cos_psi * t70917;
        let t11545 = t70634 + t67556;
        let t19773 = t74364 * t70917;
        let t61273 = t1256
            * (sin_psi * (t98055 * t10820 - t1256 * t10820 - a * t17755)
                + cos_psi * p18761 * t53646);
        let t36697 = p75284 * cos_theta;
        let t265 = sin_psi * t7301;
        let t70380 = sin_theta * alpha_dot;
        let t47051 = sin_phi * alpha_dot;
        let t98016 = lit::<Real>(1.0) - t1329 * lit::<Real>(2.0);
        let t98894 = phi_dot * t98016;
        let t74862 = t67176 * lit::<Real>(4.0);
        let t41342 = t47757 + t51353 + t46765;
        let t38537 = t35755 * phi_dot + t54455 * psi_dot;
        let t41007 = t51353 + t46765;
        let t45463 = phi_dot + t77820;
        let t88669 = sin_psi * t91544;
        let t94071 = psi_dot * lit::<Real>(4.0);
        let t40387 = phi_dot * t32464;
        let t32139 = sin_phi * theta_dot;
        let t39972 = psi_dot - t32139;
        let t63792 = t35755 * psi_dot;
        let t65894 = psi_dot * t36958 + t84449 * t51063 - t40387;
        let t8003 = t68820 * theta_dot;
        let t15075 = t79250 + t97717 - t88075 * alpha_dot;
        let t77010 = t15075 * p71869;
        let t1871 = sin_theta * t77010;
        let t24460 = cos_theta
            * (t265
                + cos_psi
                    * (sin_phi * t73624
                        - alpha_dot * (cos_psi * t94226 + t9154 * t97021)) - t70380);
        let t56880 = t63792 + cos_phi * t2079;
        let t69339 = t49326 * psi_dot;
        let t39824 = sin_phi * t2079 - t69339;
        let mut mass = zeros::<Real, 7, 7>();
        mass[(0, 0)] = t55016 * p39567;
        mass[(0, 1)] = -t68820 * t63512;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 3)] = -(cos_phi * sin_alpha - cos_alpha * t9154) * p15123;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = p15123 * (sin_alpha * t9154 + cos_phi * cos_alpha);
        mass[(4, 0)] = mass[(0, 4)];
        mass[(0, 5)] = p15123 * t35755;
        mass[(5, 0)] = mass[(0, 5)];
        mass[(0, 6)] = -p39567 * (t89323 * t98926 + p37024 * sin_psi);
        mass[(6, 0)] = mass[(0, 6)];
        mass[(1, 1)] = p39567
            * (l_p * l_p * (lit::<Real>(1.0) - t1329 * t12997) + p37024 * t12997);
        mass[(1, 2)] = -sin_phi * p20222;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -cos_alpha * t12771;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = -sin_alpha * t12771;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(1, 5)] = p15123 * t54455;
        mass[(5, 1)] = mass[(1, 5)];
        mass[(1, 6)] = t63512 * t74669;
        mass[(6, 1)] = mass[(1, 6)];
        mass[(2, 2)] = p20222;
        mass[(2, 6)] = p20222 * t49326;
        mass[(6, 2)] = mass[(2, 6)];
        mass[(3, 3)] = p84789;
        mass[(3, 6)] = p15123 * t20194;
        mass[(6, 3)] = mass[(3, 6)];
        mass[(4, 4)] = p84789;
        mass[(4, 6)] = -p15123 * t74514;
        mass[(6, 4)] = mass[(4, 6)];
        mass[(5, 5)] = p84789;
        mass[(6, 6)] = lit::<Real>(0.08333333333333333)
            * (m1
                * (l_p * l_p
                    * (t1329
                        + cos_psi
                            * (cos_psi * (lit::<Real>(1.0) + sin_theta * t94226)
                                + t67176 * t9154 * lit::<Real>(2.0)))
                    + p37024 * (lit::<Real>(1.0) - t12997 * t5985)) + p22266);
        let mut coriolis_force = zeros::<Real, 7, 1>();
        coriolis_force[0] = p39567
            * ((t90946 * t5111 + t30036 * t84449) * t70634 + t68820 * t84449 * phi_dot
                - alpha_dot
                    * (cos_psi
                        * (lit::<Real>(24.0) * t55552 + t9167
                            - sin_phi * (t79514 - t57096 * t54050))
                        - t68820 * t91544 * t74364));
        coriolis_force[1] = -p39567
            * (p37024 * cos_phi * (t59657 * t96546 + t49326 * t76402)
                - l_p * l_p
                    * (sin_theta
                        * (phi_dot * (sin_phi * t96492 + t84449 * t5263)
                            - alpha_dot
                                * (sin_phi
                                    * (cos_theta * t56771
                                        - cos_psi
                                            * (lit::<Real>(2.0) * t52293
                                                - alpha_dot * (sin_theta * t9154 + cos_theta * t68649)))
                                    + t86585 * (cos_phi * t84449 + t35293))
                            - t12997 * t91241 * t50321) + t34410 - t58592));
        coriolis_force[2] = -p20222
            * (sin_theta
                * (phi_dot * t96492
                    - alpha_dot
                        * (t74364 * t73624
                            - cos_psi
                                * (t7301 * t44439
                                    - alpha_dot
                                        * (t9154 * t1836 - cos_theta * cos_psi * t92812))
                            - cos_theta * alpha_dot) - cos_theta * t32024)
                + t77820 * (cos_phi * t91241 + t67556));
        coriolis_force[3] = p15123
            * (phi_dot * (cos_alpha * t26071 + sin_alpha * t44404)
                + alpha_dot * (t74514 * alpha_dot + sin_alpha * t56818)
                + cos_alpha * t24025);
        coriolis_force[4] = p15123
            * (phi_dot * (sin_alpha * t26071 - cos_alpha * t44404) + sin_alpha * t24025
                - alpha_dot * (cos_alpha * t56818 - t20194 * alpha_dot));
        coriolis_force[5] = p15123
            * (phi_dot * (t7048 - t9154 * t91241) + t49326 * t51353);
        coriolis_force[6] = -p39567
            * (l_p * l_p
                * (sin_theta
                    * (cos_psi
                        * (cos_phi * (t24598 + t79817) - t82961 * t1231
                            - t57652 * t95563) + t2079 * t68428
                        - psi_dot * (t54455 * t66357 - t82961 * t85255))
                    + t68649 * (theta_dot * t72102 + psi_dot * t77820))
                + p37024
                    * (psi_dot * (t68649 * t52153 + t92554)
                        - cos_phi * t5985 * t57652 * t82961));
        let mut gravity = zeros::<Real, 7, 1>();
        gravity[0] = t35755 * t63133 * p31041;
        gravity[1] = cos_phi * p31041
            * (t1256 * (sin_psi * t25244 + cos_psi * t63576) + sin_psi * t63133);
        gravity[2] = t5263 * p31041 * t48723;
        gravity[5] = p29729;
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
        let t82154 = sin_alpha * x_ddot - cos_alpha * y_ddot;
        let t2732 = p21624 * z_ddot;
        let t47535 = t68820 * alpha_ddot;
        let t70574 = t2732 - t47535;
        let t94170 = sin_alpha * y_ddot + cos_alpha * x_ddot;
        let t68448 = t94170 * p3593;
        let t6781 = cos_psi * alpha_ddot;
        let t67836 = cos_phi * psi_ddot;
        let t16717 = t35755 * alpha_ddot + t67836;
        let t12872 = sin_psi * alpha_ddot - phi_ddot;
        let t44380 = psi_ddot + t57532;
        let t23221 = sin_theta * t44380;
        let t74100 = cos_theta * phi_ddot;
        let t76186 = sin_theta * alpha_ddot;
        let t52880 = alpha_dot * t68428 + t76186;
        let t1620 = cos_phi * theta_ddot;
        let t51509 = phi_dot * t82961 + cos_psi * psi_ddot - sin_psi * t41342;
        let t6183 = cos_psi * t41201 + sin_psi * phi_ddot - alpha_ddot;
        let t98819 = sin_phi * t51509 + cos_phi * t6183;
        let t85338 = alpha_dot * (t93159 + cos_phi * t56771) + sin_phi * t12872
            - cos_phi * t46765;
        let t91414 = t91241 * t57652 - t67836;
        let t55602 = sin_phi * phi_ddot;
        let t89223 = sin_psi * t91414 - cos_psi * (cos_phi * t41342 + t55602);
        let t96930 = t82961 * t38537 - t49326 * alpha_ddot;
        let t89433 = sin_phi * t6183 - cos_phi * t51509;
        let t43420 = alpha_dot * (sin_phi * t56771 - t56818) - cos_phi * t12872
            - sin_phi * t46765;
        let t14035 = sin_phi * psi_ddot;
        let t12861 = t91241 * t45463 - t6781;
        let t39191 = phi_ddot - t74364 * alpha_ddot;
        let t29674 = t57652 * t82961 - cos_phi * alpha_ddot;
        let t29808 = t35293 * t94071 - t39191;
        let mut dtau_dq = zeros::<Real, 7, 7>();
        dtau_dq[(0, 0)] = -p39567
            * (t98926
                * (sin_phi * (theta_dot * t57487 - cos_theta * (t34410 + psi_ddot))
                    - sin_theta * t75680) + (t75680 * h0 - sin_phi * t82154) * p21624
                - cos_phi
                    * (cos_psi
                        * (t82961 * (t79514 - t54050 * (t69501 - theta_dot))
                            + t63133 * p22906 + t70574)
                        + lit::<Real>(2.0)
                            * (psi_dot * (t54307 + t68820 * t77820)
                                + sin_psi * t94170 * p3593)));
        dtau_dq[(0, 1)] = p39567
            * (alpha_dot
                * (sin_psi * lit::<Real>(24.0) * t55552
                    - t67176 * l_p * l_p
                        * (cos_phi * alpha_dot * t81915 + cos_psi * t84449))
                - sin_phi
                    * (sin_psi * (t70574 + t8231 + t82961 * t88220)
                        - t68649 * (t68448 + t49262 - p8909 * t35080)) - t55016 * t6781);
        dtau_dq[(0, 2)] = -p39567
            * (l_p * l_p
                * (t90941 - t16717
                    - (sin_theta
                        * (t69273 - sin_phi * (t57096 * t35293 + cos_phi * t51353)
                            - t12872) + cos_theta * (t90941 - t16717)) * t97021)
                + t11187);
        dtau_dq[(0, 6)] = -p15123
            * (sin_alpha * (t9154 * x_ddot + cos_phi * y_ddot)
                - cos_alpha * (t9154 * y_ddot - cos_phi * x_ddot));
        dtau_dq[(1, 0)] = p39567
            * (sin_phi
                * (l_p * l_p
                    * (t49823
                        - sin_theta
                            * (t55272 - (t23221 + t91241 * t50321) * t65994 - t74100))
                    - sin_psi
                        * (t2732 + t47535 + t8231
                            + t82961
                                * (l_p * l_p * (theta_dot * t92714 + t1329 * t51063)
                                    - p37024 * t51063))
                    - lit::<Real>(6.0)
                        * (cos_psi
                            * (lit::<Real>(2.0) * h0
                                * (cos_phi * phi_dot * h0 * t28107 - t94170) + t35080 * g)
                            + cos_phi * p1897 * psi_ddot * lit::<Real>(4.0)))
                + l_p * l_p
                    * (sin_theta
                        * (cos_phi
                            * (lit::<Real>(2.0) * t5263 * (t41201 - t6781)
                                - cos_theta
                                    * (alpha_dot
                                        * (lit::<Real>(2.0) * (t97515 + t49326 * t84449) - t88712)
                                        - t46765)) + cos_psi * t52880 - sin_theta * t41201) - t1620)
                + p37024 * (t41201 * t41268 + t6781 * t61796));
        dtau_dq[(1, 1)] = -p39567
            * (alpha_dot
                * (t96546 * (sin_psi * t572 + t68820 * t35755)
                    - alpha_dot
                        * (p37024 * (lit::<Real>(1.0) - t15037 - t18765 * t34064)
                            - l_p * l_p
                                * (lit::<Real>(1.0) - t55440
                                    - sin_theta
                                        * (sin_theta * (lit::<Real>(1.0) + t15037 - t34064 * t61139)
                                            + cos_theta * t35755 * t15414))))
                - cos_phi
                    * (p22906
                        * (cos_psi * t63133
                            - c
                                * (cos_psi
                                    * (c
                                        * (t6808 + t90671
                                            + sin_psi
                                                * (sin_psi
                                                    * (c
                                                        * (c * (sin_psi * sin_psi * t10820 - t20773 - t9710)
                                                            + lit::<Real>(2.0)
                                                                * (cos_psi * t98055 * t10820
                                                                    - a * (cos_psi * t17755 + t41595 * t53646)))
                                                        + a
                                                            * (lit::<Real>(2.0) * t98055 * t17755
                                                                - a * (cbeta * t17755 - t10820 * p41416))
                                                        - b * t74109 * t25476 - t70917 * lit::<Real>(4.0))
                                                    - lit::<Real>(2.0) * p18761
                                                        * (cos_psi * (t98055 * t53646 - p3257 * t53646)
                                                            - c * t53646)) - a * p41416 * t10820 * a)
                                        - lit::<Real>(3.0)
                                            * (t98055 * t26189
                                                - a * (cbeta * t26189 + t41595 * t71323)))
                                    + lit::<Real>(2.0) * (t93580 - t15648)))
                        + sin_psi
                            * (p75284 * t94066 * t52880
                                - p21624 * (sin_phi * h0 * alpha_ddot - t94170))
                        + cos_psi * (t2732 + l_p * t52880 * cos_theta * l_p)));
        dtau_dq[(1, 2)] = p39567
            * (l_p * l_p
                * (t97021
                    * (cos_phi
                        * (sin_theta
                            * (t96546 * (theta_dot + t59657) - t16717
                                - t77820 * (t84449 - t51063))
                            - cos_theta * (t84449 * t11545 - t12872)) + t46765 * t85255
                        - alpha_dot
                            * (alpha_dot * (t89323 * t68649 - t85255)
                                + t96546 * (cos_theta * t9154 - sin_theta * cos_psi)))
                    + sin_phi
                        * (alpha_dot
                            * (lit::<Real>(2.0) * (t97515 + t49326 * theta_dot) - t88712)
                            - t46765) + cos_phi * (t69273 - t12872))
                - sin_theta * t49326 * p29978 * p22906 * (t19773 - t61273));
        dtau_dq[(1, 6)] = t12771 * t82154;
        dtau_dq[(2, 0)] = p39567
            * (l_p * l_p
                * (sin_phi * (t7301 * t57487 - t6781) - t67836
                    - alpha_dot
                        * (cos_psi
                            * (cos_phi
                                * (t77820
                                    + t1836 * (t90075 - t89323 * alpha_dot - t91241 * t76198))
                                + t67176 * t91241) - t9154 * t91241 * t92714)) - t11187);
        dtau_dq[(2, 1)] = p39567
            * (t68649
                * (sin_theta
                    * (cos_phi
                        * (p29978 * p8909 * (t61273 - t19773) + t54455 * t47757 * t36697)
                        + alpha_dot * t32464 * t36697)
                    - p75284 * alpha_dot
                        * (t70634 * t74109
                            - t35755 * alpha_dot
                                * (lit::<Real>(1.0) - lit::<Real>(2.0) * t74109)))
                + p75284
                    * ((alpha_dot + t1836 * (t265 - t70380)) * t47051
                        - t54455 * alpha_ddot));
        dtau_dq[(2, 2)] = -p39567
            * (l_p * l_p
                * (phi_dot * (t98894 + t70634 * t74862)
                    - alpha_dot
                        * (t74364 * (t98894 + t67176 * cos_phi * t91241)
                            - cos_psi
                                * (t44439 * (t67176 * t96546 - t70634 * t98016)
                                    - alpha_dot
                                        * (cos_psi
                                            * (lit::<Real>(2.0) * t98016 - cos_phi * cos_phi * t98016)
                                            + t9154 * t74862)) - alpha_dot * t98016) - t32024 * t98016)
                - cos_phi * t25719 * p22906
                    * (cos_theta * t70917 + t1329 * t1256 * t25476));
        dtau_dq[(3, 0)] = p15123 * (cos_alpha * t98819 - sin_alpha * t85338);
        dtau_dq[(3, 1)] = -p15123 * (cos_alpha * t89223 + sin_alpha * t96930);
        dtau_dq[(3, 6)] = -p15123 * (sin_alpha * t89433 + cos_alpha * t43420);
        dtau_dq[(4, 0)] = p15123 * (sin_alpha * t98819 + cos_alpha * t85338);
        dtau_dq[(4, 1)] = -p15123 * (sin_alpha * t89223 - cos_alpha * t96930);
        dtau_dq[(4, 6)] = p15123 * (cos_alpha * t89433 - sin_alpha * t43420);
        dtau_dq[(5, 0)] = -p15123
            * (cos_psi * (sin_phi * t41007 - cos_phi * phi_ddot)
                + sin_psi * (cos_phi * t41201 + t14035));
        dtau_dq[(5, 1)] = -p15123
            * (sin_psi * (t55602 + cos_phi * t41007) + cos_psi * t91414);
        dtau_dq[(6, 0)] = -p39567
            * (cos_psi
                * (p37024
                    * (psi_ddot + t57532
                        + t65994 * (sin_phi * t12861 - cos_phi * t44380))
                    - l_p * l_p
                        * (sin_theta
                            * (t23221
                                + cos_phi
                                    * (t1836
                                        * (phi_dot * (theta_dot + t19686 - t49326 * t82961)
                                            + t82961 * t88669 - t16717)
                                        - cos_theta
                                            * ((t55474 - t35293) * t94071 + t35755 * theta_dot * t28107
                                                + t39191))
                                - cos_theta
                                    * (sin_phi * (t51353 - t40387) - theta_dot * t91241))
                            - t58592 - sin_phi * theta_ddot))
                + t65994 * (t68448 + t49262)
                - sin_psi
                    * (psi_dot
                        * (psi_dot * (t41268 * p37025 + t30036 * t61796)
                            + t30036 * sin_phi * t84449)
                        - sin_phi * (t82154 * p21624 + t68820 * psi_ddot)));
        dtau_dq[(6, 1)] = p39567
            * (l_p * l_p
                * (sin_theta
                    * (sin_psi
                        * (cos_phi * (t24598 + t79817 + psi_ddot * t94066)
                            - sin_phi * (t55272 - t74100))
                        - cos_psi
                            * (cos_theta
                                * (t49823 - t67836 - t28107 * (t7048 - sin_psi * t27941)
                                    - t35755 * alpha_ddot * lit::<Real>(4.0))
                                - sin_theta
                                    * (cos_phi
                                        * (psi_dot * (t5111 - t84449 - t51063 * lit::<Real>(4.0))
                                            + t74364 * t29674) + t35293 * t39972 * lit::<Real>(8.0)
                                        + alpha_ddot * t15414 - phi_ddot))
                        - lit::<Real>(2.0) * (alpha_dot * t8808 + t85255 * alpha_ddot))
                    + t82961 * (psi_dot * t93391 + sin_phi * theta_dot * t81915)
                    + sin_psi * (t84449 * t57652 - t1620 - t68649 * alpha_ddot))
                + p21624
                    * (h0
                        * (sin_psi * t41201
                            - cos_phi
                                * (psi_dot * (t63792 + t65994 * (t97515 + t88712))
                                    + sin_psi * (t14035 + t68649 * t29674))
                            - cos_psi * phi_ddot) + t49326 * t82154));
        dtau_dq[(6, 2)] = -p20222
            * (cos_psi
                * (t97021
                    * (cos_phi
                        * (sin_theta * (cos_phi * t12861 + sin_phi * t44380)
                            - cos_theta * t65894)
                        - sin_phi * (cos_theta * t29808 + t32464 * t95563)
                        - lit::<Real>(2.0)
                            * (t82961 * (t86585 * psi_dot - cos_psi * t50321)
                                - sin_theta * t6781)) + cos_phi * t65894 + sin_phi * t29808
                    - theta_dot * t35293 * lit::<Real>(4.0))
                + t97021
                    * (sin_psi
                        * (phi_dot * t68428 + sin_theta * phi_ddot
                            - cos_phi * (psi_dot * t66357 + cos_theta * psi_ddot))
                        + cos_theta * t91544 * t82961 - t76186) + t54455 * psi_ddot
                - t84449 * t2079 - t91241 * t47051);
        dtau_dq[(6, 6)] = p15123
            * (sin_alpha * (t54455 * y_ddot + sin_phi * x_ddot)
                + cos_alpha * (t54455 * x_ddot - sin_phi * y_ddot));
        let mut dtau_dqd = zeros::<Real, 7, 7>();
        dtau_dqd[(0, 0)] = p90350 * t8003;
        dtau_dqd[(0, 1)] = p90350
            * (sin_phi * (t54307 + t74669 * alpha_dot) + t30036 * t55474
                - p37024 * t35293);
        dtau_dqd[(0, 2)] = t1871;
        dtau_dqd[(0, 6)] = -p90350
            * (cos_psi * (t9167 + p37024 * psi_dot - sin_phi * t88220)
                - t68820 * t88669);
        dtau_dqd[(1, 0)] = p90350
            * (l_p * l_p * (sin_theta * (theta_dot * t5263 + sin_phi * t15075) - t55474)
                - p37024 * (sin_phi * t70634 - t35293 * t18765));
        dtau_dqd[(1, 1)] = -cos_phi * p90350 * (t90946 * t57652 + t68820 * t55474);
        dtau_dqd[(1, 2)] = -t76198 * t77010;
        dtau_dqd[(1, 6)] = p90350
            * (cos_psi
                * (phi_dot * t572
                    - alpha_dot
                        * (sin_psi
                            * (p37024 * t18765
                                - l_p * l_p
                                    * (lit::<Real>(1.0) - sin_theta * sin_theta * t61139))
                            + t68820 * t35755 * lit::<Real>(2.0))
                    - t68820 * sin_phi * t55474)
                - t36697 * (sin_psi * t52293 - alpha_dot * t94066));
        dtau_dqd[(2, 0)] = -t1871;
        dtau_dqd[(2, 1)] = -cos_phi * p71869 * (phi_dot - cos_theta * t15075);
        dtau_dqd[(2, 6)] = p71869 * (t24460 - t35755 * t39557);
        dtau_dqd[(3, 0)] = (cos_alpha * t56880 + sin_alpha * t72102) * p29787;
        dtau_dqd[(3, 1)] = p29787 * (cos_alpha * t38537 + sin_alpha * t51063);
        dtau_dqd[(3, 6)] = -p29787 * (sin_alpha * t39824 + cos_alpha * t86121);
        dtau_dqd[(4, 0)] = p29787 * (sin_alpha * t56880 - cos_alpha * t72102);
        dtau_dqd[(4, 1)] = p29787 * (sin_alpha * t38537 - cos_alpha * t51063);
        dtau_dqd[(4, 6)] = -p29787 * (sin_alpha * t86121 - cos_alpha * t39824);
        dtau_dqd[(5, 0)] = p29787 * (t7048 - t9154 * psi_dot);
        dtau_dqd[(5, 1)] = -p29787 * (t9154 * phi_dot - t69339);
        dtau_dqd[(6, 0)] = -p90350
            * (cos_psi
                * (l_p * l_p
                    * (t32139 + sin_theta * (cos_phi * t15075 - theta_dot * t94066))
                    + p37024 * sin_phi * t59657) + sin_psi * t8003);
        dtau_dqd[(6, 1)] = -p90350
            * (l_p * l_p
                * (sin_theta
                    * (alpha_dot * t85255
                        + cos_psi
                            * (cos_phi * (t5263 * t45463 - cos_theta * t39972)
                                - t89323 * t82961) - sin_theta * t54455 * t91544)
                    + cos_psi * t77820) + p37024 * (t92554 + cos_psi * t52153));
        dtau_dqd[(6, 2)] = -p71869 * (t24460 + sin_psi * t11545);
        dtau_dqd[(6, 6)] = p90350
            * (l_p * l_p
                * (cos_psi * (sin_theta * t1231 - sin_psi * t39972) - t67176 * t91544)
                + p37024 * t49326 * t38537);
        ForwardDynamicsDerivatives::from_inverse_dynamics_derivatives(
            qdd,
            mass_factor,
            &dtau_dq,
            &dtau_dqd,
        )
    }

    fn visual_positions<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 7>,
    ) -> DMatrix<Real> {
        let phi = q[0];
        let psi = q[1];
        let theta = q[2];
        let x = q[3];
        let y = q[4];
        let z = q[5];
        let alpha = q[6];
        let b = params.b;
        let c = params.c;
        let l_p = params.l_p;
        let l_c = params.l_c;
        let cbeta = params.cbeta;
        let sbeta = params.sbeta;
        let p43364 = params.p43364;
        let p90489 = params.p90489;
        let p27997 = params.p27997;
        let t38357 = x * lit::<Real>(2.0);
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let t66927 = l_c * cos_alpha;
        let t5442 = lit::<Real>(2.0) * y;
        let t11694 = l_c * sin_alpha;
        let t62692 = cos_alpha * c;
        let t52633 = sin_alpha * c;
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t95225 = cos_psi * cos_theta;
        let t67818 = p27997 * t95225;
        let t85949 = t67818 + c * sin_psi * sin_psi;
        let t41514 = cos_psi * cbeta;
        let t41595 = sin_psi * sbeta;
        let t82178 = (c * (t85949 - (t41514 + t41595) * p43364) - p90489).simd_sqrt()
            + (c * (t85949 - p43364 * (t41514 - t41595)) - p90489).simd_sqrt();
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let t56983 = t82178 * sin_phi;
        let t77686 = t82178 * cos_phi;
        let t69278 = sin_psi * t77686;
        let t77231 = lit::<Real>(2.0) * z;
        let t50278 = sin_phi * sin_theta;
        let t4873 = p27997 * t50278;
        let t63276 = t4873 - t77686;
        let t14247 = t67818 + sin_psi * t63276;
        let t88107 = cos_phi * sin_theta;
        let t44937 = p27997 * t88107;
        let t70064 = t56983 + t44937;
        let t93092 = cos_theta * sin_psi;
        let t72474 = b * t93092;
        let t35122 = t44937 - t56983;
        let t53112 = t77686 + t4873;
        let t31233 = t67818 + sin_psi * t53112;
        let t74178 = t50278 * l_p;
        let t14287 = t74178 - t77686;
        let t63793 = t95225 * l_p;
        let t7315 = sin_psi * t14287 + t63793;
        let t37262 = t88107 * l_p;
        let t12225 = t56983 + t37262;
        let t73383 = t93092 * l_p;
        let t33877 = t37262 - t56983;
        let t11463 = t77686 + t74178;
        let t63664 = t63793 + sin_psi * t11463;
        let mut points = DMatrix::<Real>::zeros(3, 9);
        points[(0, 0)] = (t38357 + t66927) * lit::<Real>(0.5);
        points[(1, 0)] = lit::<Real>(0.5) * (t5442 + t11694);
        points[(2, 0)] = z;
        points[(0, 1)] = lit::<Real>(0.5) * (t38357 - t66927);
        points[(1, 1)] = lit::<Real>(0.5) * (t5442 - t11694);
        points[(2, 1)] = z;
        points[(0, 2)] = x + t62692;
        points[(1, 2)] = y + t52633;
        points[(2, 2)] = z;
        points[(0, 3)] = x - t62692;
        points[(1, 3)] = y - t52633;
        points[(2, 3)] = z;
        points[(0, 4)] = lit::<Real>(0.5)
            * (t38357 - sin_alpha * t56983 - cos_alpha * t69278);
        points[(1, 4)] = lit::<Real>(0.5)
            * (t5442 + cos_alpha * t56983 - sin_alpha * t69278);
        points[(2, 4)] = lit::<Real>(0.5) * (t77231 - cos_psi * t77686);
        points[(0, 5)] = lit::<Real>(0.5)
            * (t38357 + cos_alpha * t14247 - sin_alpha * t70064);
        points[(1, 5)] = lit::<Real>(0.5)
            * (t5442 + sin_alpha * t14247 + cos_alpha * t70064);
        points[(2, 5)] = lit::<Real>(0.5)
            * (cos_psi * t63276 + lit::<Real>(2.0) * (z - t72474));
        points[(0, 6)] = lit::<Real>(0.5)
            * (t38357 + sin_alpha * t35122 - cos_alpha * t31233);
        points[(1, 6)] = lit::<Real>(0.5)
            * (t5442 - sin_alpha * t31233 - cos_alpha * t35122);
        points[(2, 6)] = lit::<Real>(0.5)
            * (lit::<Real>(2.0) * (z + t72474) - cos_psi * t53112);
        points[(0, 7)] = lit::<Real>(0.5)
            * (t38357 + cos_alpha * t7315 - sin_alpha * t12225);
        points[(1, 7)] = lit::<Real>(0.5)
            * (t5442 + sin_alpha * t7315 + cos_alpha * t12225);
        points[(2, 7)] = lit::<Real>(0.5) * (t77231 + cos_psi * t14287 - t73383);
        points[(0, 8)] = lit::<Real>(0.5)
            * (t38357 + sin_alpha * t33877 - cos_alpha * t63664);
        points[(1, 8)] = lit::<Real>(0.5)
            * (t5442 - sin_alpha * t63664 - cos_alpha * t33877);
        points[(2, 8)] = lit::<Real>(0.5) * (t77231 + t73383 - cos_psi * t11463);
        points
    }
}
