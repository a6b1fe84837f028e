// @generated from models/knuckle_boom_crane.toml by `cargo run --release -p build-tools -- generate`.
// Do not edit: change the model file and regenerate. `cargo run --release -p build-tools -- check` fails while this file is stale.

//! Knuckle boom crane (slew, boom luff, jib luff, hoist, 2-angle payload swing).
//!
//! Source: Ambrosino, Garone: Modelling and control of a knuckle boom crane (Int. J. Control, 2021), section 2, eqs. (1)-(14), Tables 1-2, Appendix A.
//!
//! Generated from `models/knuckle_boom_crane.toml`.
//!
//! # Equations of motion
//!
//! M(q) q̈ + C(q, q̇) q̇ + G(q) = τ(q, q̇, u) with q = (alpha, beta, gamma, d, theta1, theta2), as derived, before factoring (`x_dot` is the velocity of `x`; entries not listed are zero).
//!
//! M, the mass matrix (symmetric: its upper triangle):
//!
//! ```text
//! M[0][0] = 2*d*m*l_B*cos(beta)*sin(theta2) + 2*d*m*l_J*cos(gamma)*sin(theta2) + d^2*m
//!           - d^2*m*cos(theta1)^2*cos(theta2)^2 + 1/4*m_B*l_B^2*cos(beta)^2
//!           + m_J*l_B*l_J*cos(beta)*cos(gamma) + m_J*l_B^2*cos(beta)^2
//!           + 1/4*m_J*l_J^2*cos(gamma)^2 + 2*m*l_B*l_J*cos(beta)*cos(gamma) + m*l_B^2*cos(beta)^2
//!           + m*l_J^2*cos(gamma)^2 + I_tot + I_Bz*cos(beta)^2 + I_Jz*cos(gamma)^2
//! M[0][1] = d*m*l_B*sin(beta)*sin(theta1)*cos(theta2)
//! M[0][2] = d*m*l_J*sin(gamma)*sin(theta1)*cos(theta2)
//! M[0][3] = m*l_B*cos(beta)*sin(theta1)*cos(theta2) + m*l_J*cos(gamma)*sin(theta1)*cos(theta2)
//! M[0][4] = d*m*l_B*cos(beta)*cos(theta1)*cos(theta2) + d*m*l_J*cos(gamma)*cos(theta1)*cos(theta2)
//!           + d^2*m*cos(theta1)*sin(theta2)*cos(theta2)
//! M[0][5] = -d*m*l_B*cos(beta)*sin(theta1)*sin(theta2)
//!           - d*m*l_J*cos(gamma)*sin(theta1)*sin(theta2) - d^2*m*sin(theta1)
//! M[1][1] = 1/4*m_B*l_B^2 + m_J*l_B^2 + m*l_B^2 + I_B
//! M[1][2] = 1/2*m_J*l_B*l_J*sin(beta)*sin(gamma) + 1/2*m_J*l_B*l_J*cos(beta)*cos(gamma)
//!           + m*l_B*l_J*sin(beta)*sin(gamma) + m*l_B*l_J*cos(beta)*cos(gamma)
//! M[1][3] = -m*l_B*sin(beta)*sin(theta2) - m*l_B*cos(beta)*cos(theta1)*cos(theta2)
//! M[1][4] = d*m*l_B*cos(beta)*sin(theta1)*cos(theta2)
//! M[1][5] = -d*m*l_B*sin(beta)*cos(theta2) + d*m*l_B*cos(beta)*cos(theta1)*sin(theta2)
//! M[2][2] = 1/4*m_J*l_J^2 + m*l_J^2 + I_J
//! M[2][3] = -m*l_J*sin(gamma)*sin(theta2) - m*l_J*cos(gamma)*cos(theta1)*cos(theta2)
//! M[2][4] = d*m*l_J*cos(gamma)*sin(theta1)*cos(theta2)
//! M[2][5] = -d*m*l_J*sin(gamma)*cos(theta2) + d*m*l_J*cos(gamma)*cos(theta1)*sin(theta2)
//! M[3][3] = m
//! M[4][4] = d^2*m*cos(theta2)^2
//! M[5][5] = d^2*m
//! ```
//!
//! C q̇, the Coriolis and centrifugal forces (C from Christoffel symbols):
//!
//! ```text
//! Cqd[0] = -2*d*alpha_dot*beta_dot*m*l_B*sin(beta)*sin(theta2)
//!          - 2*d*alpha_dot*gamma_dot*m*l_J*sin(gamma)*sin(theta2) + 2*d*alpha_dot*d_dot*m
//!          - 2*d*alpha_dot*d_dot*m*cos(theta1)^2*cos(theta2)^2
//!          + 2*d*alpha_dot*theta2_dot*m*l_B*cos(beta)*cos(theta2)
//!          + 2*d*alpha_dot*theta2_dot*m*l_J*cos(gamma)*cos(theta2)
//!          + d*beta_dot^2*m*l_B*cos(beta)*sin(theta1)*cos(theta2)
//!          + d*gamma_dot^2*m*l_J*cos(gamma)*sin(theta1)*cos(theta2)
//!          + 2*d*d_dot*theta1_dot*m*cos(theta1)*sin(theta2)*cos(theta2)
//!          - 2*d*d_dot*theta2_dot*m*sin(theta1)
//!          - 2*d*theta1_dot*theta2_dot*m*l_B*cos(beta)*cos(theta1)*sin(theta2)
//!          - 2*d*theta1_dot*theta2_dot*m*l_J*cos(gamma)*cos(theta1)*sin(theta2)
//!          - d*theta1_dot^2*m*l_B*cos(beta)*sin(theta1)*cos(theta2)
//!          - d*theta1_dot^2*m*l_J*cos(gamma)*sin(theta1)*cos(theta2)
//!          - d*theta2_dot^2*m*l_B*cos(beta)*sin(theta1)*cos(theta2)
//!          - d*theta2_dot^2*m*l_J*cos(gamma)*sin(theta1)*cos(theta2)
//!          + 2*d^2*alpha_dot*theta1_dot*m*sin(theta1)*cos(theta1)*cos(theta2)^2
//!          + 2*d^2*alpha_dot*theta2_dot*m*cos(theta1)^2*sin(theta2)*cos(theta2)
//!          - 2*d^2*theta1_dot*theta2_dot*m*cos(theta1)
//!          + 2*d^2*theta1_dot*theta2_dot*m*cos(theta1)*cos(theta2)^2
//!          - d^2*theta1_dot^2*m*sin(theta1)*sin(theta2)*cos(theta2)
//!          - 1/2*alpha_dot*beta_dot*m_B*l_B^2*sin(beta)*cos(beta)
//!          - alpha_dot*beta_dot*m_J*l_B*l_J*sin(beta)*cos(gamma)
//!          - 2*alpha_dot*beta_dot*m_J*l_B^2*sin(beta)*cos(beta)
//!          - 2*alpha_dot*beta_dot*m*l_B*l_J*sin(beta)*cos(gamma)
//!          - 2*alpha_dot*beta_dot*m*l_B^2*sin(beta)*cos(beta)
//!          - 2*alpha_dot*beta_dot*I_Bz*sin(beta)*cos(beta)
//!          - alpha_dot*gamma_dot*m_J*l_B*l_J*cos(beta)*sin(gamma)
//!          - 1/2*alpha_dot*gamma_dot*m_J*l_J^2*sin(gamma)*cos(gamma)
//!          - 2*alpha_dot*gamma_dot*m*l_B*l_J*cos(beta)*sin(gamma)
//!          - 2*alpha_dot*gamma_dot*m*l_J^2*sin(gamma)*cos(gamma)
//!          - 2*alpha_dot*gamma_dot*I_Jz*sin(gamma)*cos(gamma)
//!          + 2*alpha_dot*d_dot*m*l_B*cos(beta)*sin(theta2)
//!          + 2*alpha_dot*d_dot*m*l_J*cos(gamma)*sin(theta2)
//!          + 2*d_dot*theta1_dot*m*l_B*cos(beta)*cos(theta1)*cos(theta2)
//!          + 2*d_dot*theta1_dot*m*l_J*cos(gamma)*cos(theta1)*cos(theta2)
//!          - 2*d_dot*theta2_dot*m*l_B*cos(beta)*sin(theta1)*sin(theta2)
//!          - 2*d_dot*theta2_dot*m*l_J*cos(gamma)*sin(theta1)*sin(theta2)
//! Cqd[1] = 2*d*alpha_dot*theta1_dot*m*l_B*sin(beta)*cos(theta1)*cos(theta2)
//!          - 2*d*alpha_dot*theta2_dot*m*l_B*sin(beta)*sin(theta1)*sin(theta2)
//!          + d*alpha_dot^2*m*l_B*sin(beta)*sin(theta2)
//!          - 2*d*theta1_dot*theta2_dot*m*l_B*cos(beta)*sin(theta1)*sin(theta2)
//!          + d*theta1_dot^2*m*l_B*cos(beta)*cos(theta1)*cos(theta2)
//!          + d*theta2_dot^2*m*l_B*sin(beta)*sin(theta2)
//!          + d*theta2_dot^2*m*l_B*cos(beta)*cos(theta1)*cos(theta2)
//!          + 2*alpha_dot*d_dot*m*l_B*sin(beta)*sin(theta1)*cos(theta2)
//!          + 1/4*alpha_dot^2*m_B*l_B^2*sin(beta)*cos(beta)
//!          + 1/2*alpha_dot^2*m_J*l_B*l_J*sin(beta)*cos(gamma)
//!          + alpha_dot^2*m_J*l_B^2*sin(beta)*cos(beta)
//!          + alpha_dot^2*m*l_B*l_J*sin(beta)*cos(gamma) + alpha_dot^2*m*l_B^2*sin(beta)*cos(beta)
//!          + alpha_dot^2*I_Bz*sin(beta)*cos(beta)
//!          + 1/2*gamma_dot^2*m_J*l_B*l_J*sin(beta)*cos(gamma)
//!          - 1/2*gamma_dot^2*m_J*l_B*l_J*cos(beta)*sin(gamma)
//!          + gamma_dot^2*m*l_B*l_J*sin(beta)*cos(gamma)
//!          - gamma_dot^2*m*l_B*l_J*cos(beta)*sin(gamma)
//!          + 2*d_dot*theta1_dot*m*l_B*cos(beta)*sin(theta1)*cos(theta2)
//!          - 2*d_dot*theta2_dot*m*l_B*sin(beta)*cos(theta2)
//!          + 2*d_dot*theta2_dot*m*l_B*cos(beta)*cos(theta1)*sin(theta2)
//! Cqd[2] = 2*d*alpha_dot*theta1_dot*m*l_J*sin(gamma)*cos(theta1)*cos(theta2)
//!          - 2*d*alpha_dot*theta2_dot*m*l_J*sin(gamma)*sin(theta1)*sin(theta2)
//!          + d*alpha_dot^2*m*l_J*sin(gamma)*sin(theta2)
//!          - 2*d*theta1_dot*theta2_dot*m*l_J*cos(gamma)*sin(theta1)*sin(theta2)
//!          + d*theta1_dot^2*m*l_J*cos(gamma)*cos(theta1)*cos(theta2)
//!          + d*theta2_dot^2*m*l_J*sin(gamma)*sin(theta2)
//!          + d*theta2_dot^2*m*l_J*cos(gamma)*cos(theta1)*cos(theta2)
//!          + 2*alpha_dot*d_dot*m*l_J*sin(gamma)*sin(theta1)*cos(theta2)
//!          + 1/2*alpha_dot^2*m_J*l_B*l_J*cos(beta)*sin(gamma)
//!          + 1/4*alpha_dot^2*m_J*l_J^2*sin(gamma)*cos(gamma)
//!          + alpha_dot^2*m*l_B*l_J*cos(beta)*sin(gamma)
//!          + alpha_dot^2*m*l_J^2*sin(gamma)*cos(gamma) + alpha_dot^2*I_Jz*sin(gamma)*cos(gamma)
//!          - 1/2*beta_dot^2*m_J*l_B*l_J*sin(beta)*cos(gamma)
//!          + 1/2*beta_dot^2*m_J*l_B*l_J*cos(beta)*sin(gamma)
//!          - beta_dot^2*m*l_B*l_J*sin(beta)*cos(gamma) + beta_dot^2*m*l_B*l_J*cos(beta)*sin(gamma)
//!          + 2*d_dot*theta1_dot*m*l_J*cos(gamma)*sin(theta1)*cos(theta2)
//!          - 2*d_dot*theta2_dot*m*l_J*sin(gamma)*cos(theta2)
//!          + 2*d_dot*theta2_dot*m*l_J*cos(gamma)*cos(theta1)*sin(theta2)
//! Cqd[3] = -2*d*alpha_dot*theta1_dot*m*cos(theta1)*sin(theta2)*cos(theta2)
//!          + 2*d*alpha_dot*theta2_dot*m*sin(theta1) - d*alpha_dot^2*m
//!          + d*alpha_dot^2*m*cos(theta1)^2*cos(theta2)^2 - d*theta1_dot^2*m*cos(theta2)^2
//!          - d*theta2_dot^2*m - 2*alpha_dot*beta_dot*m*l_B*sin(beta)*sin(theta1)*cos(theta2)
//!          - 2*alpha_dot*gamma_dot*m*l_J*sin(gamma)*sin(theta1)*cos(theta2)
//!          - alpha_dot^2*m*l_B*cos(beta)*sin(theta2) - alpha_dot^2*m*l_J*cos(gamma)*sin(theta2)
//!          + beta_dot^2*m*l_B*sin(beta)*cos(theta1)*cos(theta2)
//!          - beta_dot^2*m*l_B*cos(beta)*sin(theta2)
//!          + gamma_dot^2*m*l_J*sin(gamma)*cos(theta1)*cos(theta2)
//!          - gamma_dot^2*m*l_J*cos(gamma)*sin(theta2)
//! Cqd[4] = -2*d*alpha_dot*beta_dot*m*l_B*sin(beta)*cos(theta1)*cos(theta2)
//!          - 2*d*alpha_dot*gamma_dot*m*l_J*sin(gamma)*cos(theta1)*cos(theta2)
//!          + 2*d*alpha_dot*d_dot*m*cos(theta1)*sin(theta2)*cos(theta2)
//!          - d*beta_dot^2*m*l_B*sin(beta)*sin(theta1)*cos(theta2)
//!          - d*gamma_dot^2*m*l_J*sin(gamma)*sin(theta1)*cos(theta2)
//!          + 2*d*d_dot*theta1_dot*m*cos(theta2)^2
//!          + 2*d^2*alpha_dot*theta2_dot*m*cos(theta1)*cos(theta2)^2
//!          - d^2*alpha_dot^2*m*sin(theta1)*cos(theta1)*cos(theta2)^2
//!          - 2*d^2*theta1_dot*theta2_dot*m*sin(theta2)*cos(theta2)
//! Cqd[5] = 2*d*alpha_dot*beta_dot*m*l_B*sin(beta)*sin(theta1)*sin(theta2)
//!          + 2*d*alpha_dot*gamma_dot*m*l_J*sin(gamma)*sin(theta1)*sin(theta2)
//!          - 2*d*alpha_dot*d_dot*m*sin(theta1) - d*alpha_dot^2*m*l_B*cos(beta)*cos(theta2)
//!          - d*alpha_dot^2*m*l_J*cos(gamma)*cos(theta2)
//!          - d*beta_dot^2*m*l_B*sin(beta)*cos(theta1)*sin(theta2)
//!          - d*beta_dot^2*m*l_B*cos(beta)*cos(theta2)
//!          - d*gamma_dot^2*m*l_J*sin(gamma)*cos(theta1)*sin(theta2)
//!          - d*gamma_dot^2*m*l_J*cos(gamma)*cos(theta2) + 2*d*d_dot*theta2_dot*m
//!          - 2*d^2*alpha_dot*theta1_dot*m*cos(theta1)*cos(theta2)^2
//!          - d^2*alpha_dot^2*m*cos(theta1)^2*sin(theta2)*cos(theta2)
//!          + d^2*theta1_dot^2*m*sin(theta2)*cos(theta2)
//! ```
//!
//! G = ∂V/∂q, the gravity vector:
//!
//! ```text
//! G[1] = 1/2*m_B*l_B*g*cos(beta) + m_J*l_B*g*cos(beta) + m*l_B*g*cos(beta)
//! G[2] = 1/2*m_J*l_J*g*cos(gamma) + m*l_J*g*cos(gamma)
//! G[3] = -m*g*cos(theta1)*cos(theta2)
//! G[4] = d*m*g*sin(theta1)*cos(theta2)
//! G[5] = d*m*g*cos(theta1)*sin(theta2)
//! ```
//!
//! B, the input map (row: coordinate, column: input):
//!
//! ```text
//! B[0][0] = 1
//! B[1][1] = 1
//! B[2][2] = 1
//! B[3][3] = 1
//! ```
//!
//! τ = B u + Q − ∂D/∂q̇, the generalized forces:
//!
//! ```text
//! tau[0] = u1
//! tau[1] = u2
//! tau[2] = u3
//! tau[3] = u4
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
    /// boom mass (Table 2) (unit: kg).
    pub m_B: Real,
    /// jib mass (Table 2) (unit: kg).
    pub m_J: Real,
    /// payload mass (Table 2) (unit: kg).
    pub m: Real,
    /// boom length, luff joint to knuckle (Table 2) (unit: m).
    pub l_B: Real,
    /// jib length, knuckle to rope sheave (Table 2) (unit: m).
    pub l_J: Real,
    /// tower moment of inertia about the slewing axis (Table 1 symbol; no value in the paper). Assumed 250, the value in the authors' released simulator (github.com/MikAmb95/Knuckle_crane_simulator-, model&control.m) for this crane size (unit: kg m^2).
    pub I_tot: Real,
    /// boom moment of inertia about its centre of mass, about the luff axis (Table 1 symbol; no value in the paper). Assumed m_B l_B^2/12 = 100 (uniform slender beam), the rule the authors' simulator follows (I_B = 156.25 for its l_B = 2.5) (unit: kg m^2).
    pub I_B: Real,
    /// jib moment of inertia about its centre of mass, about the luff axis (Table 1 symbol; no value in the paper). Assumed m_J l_J^2/12 = 110.208 (uniform slender beam), rounded (unit: kg m^2).
    pub I_J: Real,
    /// boom moment of inertia about its centre of mass, about the axis normal to the boom in its vertical plane. Not in the paper; eq. (2) corresponds to 0. A uniform slender beam has I_Bz = I_B (unit: kg m^2).
    pub I_Bz: Real,
    /// jib moment of inertia about its centre of mass, about the axis normal to the jib in its vertical plane. Not in the paper; eq. (2) corresponds to 0. A uniform slender beam has I_Jz = I_J (unit: kg m^2).
    pub I_Jz: Real,
    /// tower mass (not in the paper; assumed for an NK375b-size column). Adds only a constant to V (unit: kg).
    pub m_T: Real,
    /// tower height, slewing base to luff joint (not in the paper; assumed). Places the tower's centre of mass at h_T/2 below the luff joint; adds only a constant to V (unit: m).
    pub h_T: Real,
    /// acceleration due to gravity (value used in the paper's simulations) (unit: m/s^2).
    pub g: Real,
}

/// The parameters as the functions take them: their values, read through `Deref`
/// (`params.m`) and never written, and what the functions compute from them alone,
/// computed once by [`Params::new`]. Changing a value means building `Params` again,
/// so nothing computed from the values can go stale.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params<Real> {
    values: ParameterValues<Real>,
    /// `p53874 = l_J^2`
    p53874: Real,
    /// `p41375 = l_J^2*m_J + 4*I_Jz`
    p41375: Real,
    /// `p97286 = 4*I_tot`
    p97286: Real,
    /// `p1783 = (l_B^2*(m_B + 4*m_J + 4*m) + 4*I_B)/4`
    p1783: Real,
    /// `p85734 = (l_J^2*(m_J + 4*m) + 4*I_J)/4`
    p85734: Real,
    /// `p39332 = m_B + 2*m_J + 2*m`
    p39332: Real,
    /// `p58939 = g/2`
    p58939: Real,
    /// `p97159 = m_J + 2*m`
    p97159: Real,
    /// `p82339 = m*g`
    p82339: Real,
    /// `p55015 = l_B*m`
    p55015: Real,
    /// `p27247 = l_J*m`
    p27247: Real,
    /// `p4832 = 2*m`
    p4832: Real,
    /// `p13010 = 4*m`
    p13010: Real,
    /// `p81311 = l_J/2`
    p81311: Real,
    /// `p4136 = l_B*l_J/2`
    p4136: Real,
    /// `p49447 = l_B/2`
    p49447: Real,
    /// `p4327 = 4*m_J`
    p4327: Real,
    /// `p42303 = l_J^2*m_J + 4*I_J`
    p42303: Real,
    /// `p86610 = m_T*h_T`
    p86610: Real,
    /// `p48434 = 2*l_B`
    p48434: Real,
    /// `p86942 = 2*g`
    p86942: Real,
    /// `p90341 = 2*m_J`
    p90341: Real,
    /// `p19315 = 4*I_Bz`
    p19315: Real,
    /// `p38683 = 4*I_Jz`
    p38683: Real,
    /// `p88033 = l_J*l_B`
    p88033: Real,
    /// `p7784 = l_J*l_B/2`
    p7784: Real,
    /// `p87647 = 2*l_B*m`
    p87647: Real,
    /// `p26327 = 2*l_J*m`
    p26327: Real,
}

impl<Real: SimdRealField + Copy> Params<Real> {
    /// The parameters from their values, with everything computed from them alone.
    pub fn new(values: ParameterValues<Real>) -> Self {
        let m_B = values.m_B;
        let m_J = values.m_J;
        let m = values.m;
        let l_B = values.l_B;
        let l_J = values.l_J;
        let I_tot = values.I_tot;
        let I_B = values.I_B;
        let I_J = values.I_J;
        let I_Bz = values.I_Bz;
        let I_Jz = values.I_Jz;
        let m_T = values.m_T;
        let h_T = values.h_T;
        let g = values.g;
        let t48805 = l_J * l_J;
        let t47886 = t48805 * m_J;
        let t61529 = lit::<Real>(4.0) * I_Jz;
        let t94405 = m_J * lit::<Real>(4.0);
        let t32352 = lit::<Real>(4.0) * m;
        let t35097 = lit::<Real>(4.0) * I_J;
        let t83839 = m_J * lit::<Real>(2.0);
        let t69250 = m * lit::<Real>(2.0);
        let t41991 = l_J * lit::<Real>(0.5);
        let t74493 = l_J * l_B;
        Params {
            values,
            p53874: t48805,
            p41375: t47886 + t61529,
            p97286: lit::<Real>(4.0) * I_tot,
            p1783: lit::<Real>(0.25)
                * (l_B * l_B * (m_B + t94405 + t32352) + lit::<Real>(4.0) * I_B),
            p85734: lit::<Real>(0.25) * (l_J * l_J * (m_J + t32352) + t35097),
            p39332: m_B + t83839 + t69250,
            p58939: g * lit::<Real>(0.5),
            p97159: m_J + t69250,
            p82339: m * g,
            p55015: l_B * m,
            p27247: l_J * m,
            p4832: t69250,
            p13010: t32352,
            p81311: t41991,
            p4136: l_B * t41991,
            p49447: l_B * lit::<Real>(0.5),
            p4327: t94405,
            p42303: t47886 + t35097,
            p86610: m_T * h_T,
            p48434: l_B * lit::<Real>(2.0),
            p86942: lit::<Real>(2.0) * g,
            p90341: t83839,
            p19315: lit::<Real>(4.0) * I_Bz,
            p38683: t61529,
            p88033: t74493,
            p7784: lit::<Real>(0.5) * t74493,
            p87647: l_B * t69250,
            p26327: l_J * t69250,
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

/// Knuckle boom crane (slew, boom luff, jib luff, hoist, 2-angle payload swing) (`models/knuckle_boom_crane.toml`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct KnuckleBoomCrane;

impl LagrangianModel<6> for KnuckleBoomCrane {
    type Params<Real: SimdRealField + Copy> = Params<Real>;
    const ID: &'static str = "knuckle_boom_crane";
    const NAME: &'static str = "KnuckleBoomCrane";
    const TITLE: &'static str = "Knuckle boom crane (slew, boom luff, jib luff, hoist, 2-angle payload swing)";
    const SOURCE: &'static str = "Ambrosino, Garone: Modelling and control of a knuckle boom crane (Int. J. Control, 2021), section 2, eqs. (1)-(14), Tables 1-2, Appendix A";
    const COORDINATES: &'static [CoordinateInfo] = &[
        CoordinateInfo {
            name: "alpha",
            unit: "rad",
            doc: "slew angle of the tower about the vertical axis (input u1)",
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
            name: "beta",
            unit: "rad",
            doc: "luff angle of the boom from the horizontal (input u2), Assumption 3",
            actuated: false,
            domain: Interval {
                lower: Some(-1.5707963267948966),
                upper: Some(1.5707963267948966),
                lower_inclusive: false,
                upper_inclusive: false,
                text: "abs(beta) < pi/2",
            },
        },
        CoordinateInfo {
            name: "gamma",
            unit: "rad",
            doc: "luff angle of the jib from the horizontal, absolute (input u3), Assumption 3",
            actuated: false,
            domain: Interval {
                lower: Some(-1.5707963267948966),
                upper: Some(1.5707963267948966),
                lower_inclusive: false,
                upper_inclusive: false,
                text: "abs(gamma) < pi/2",
            },
        },
        CoordinateInfo {
            name: "d",
            unit: "m",
            doc: "rope length from the jib tip to the payload (input u4), Assumption 2",
            actuated: false,
            domain: Interval {
                lower: Some(0.0),
                upper: None,
                lower_inclusive: false,
                upper_inclusive: false,
                text: "d > 0",
            },
        },
        CoordinateInfo {
            name: "theta1",
            unit: "rad",
            doc: "tangential payload swing (mainly from slewing), Assumption 1",
            actuated: false,
            domain: Interval {
                lower: Some(-1.5707963267948966),
                upper: Some(1.5707963267948966),
                lower_inclusive: false,
                upper_inclusive: false,
                text: "abs(theta1) < pi/2",
            },
        },
        CoordinateInfo {
            name: "theta2",
            unit: "rad",
            doc: "radial payload swing (mainly from luffing); M is singular at abs(theta2) = pi/2, Assumption 1",
            actuated: false,
            domain: Interval {
                lower: Some(-1.5707963267948966),
                upper: Some(1.5707963267948966),
                lower_inclusive: false,
                upper_inclusive: false,
                text: "abs(theta2) < pi/2",
            },
        },
    ];
    const PARAMETERS: &'static [ParameterInfo] = &[
        ParameterInfo {
            name: "m_B",
            unit: "kg",
            doc: "boom mass (Table 2)",
            default: 300.0,
        },
        ParameterInfo {
            name: "m_J",
            unit: "kg",
            doc: "jib mass (Table 2)",
            default: 250.0,
        },
        ParameterInfo {
            name: "m",
            unit: "kg",
            doc: "payload mass (Table 2)",
            default: 100.0,
        },
        ParameterInfo {
            name: "l_B",
            unit: "m",
            doc: "boom length, luff joint to knuckle (Table 2)",
            default: 2.0,
        },
        ParameterInfo {
            name: "l_J",
            unit: "m",
            doc: "jib length, knuckle to rope sheave (Table 2)",
            default: 2.3,
        },
        ParameterInfo {
            name: "I_tot",
            unit: "kg m^2",
            doc: "tower moment of inertia about the slewing axis (Table 1 symbol; no value in the paper). Assumed 250, the value in the authors' released simulator (github.com/MikAmb95/Knuckle_crane_simulator-, model&control.m) for this crane size",
            default: 250.0,
        },
        ParameterInfo {
            name: "I_B",
            unit: "kg m^2",
            doc: "boom moment of inertia about its centre of mass, about the luff axis (Table 1 symbol; no value in the paper). Assumed m_B l_B^2/12 = 100 (uniform slender beam), the rule the authors' simulator follows (I_B = 156.25 for its l_B = 2.5)",
            default: 100.0,
        },
        ParameterInfo {
            name: "I_J",
            unit: "kg m^2",
            doc: "jib moment of inertia about its centre of mass, about the luff axis (Table 1 symbol; no value in the paper). Assumed m_J l_J^2/12 = 110.208 (uniform slender beam), rounded",
            default: 110.21,
        },
        ParameterInfo {
            name: "I_Bz",
            unit: "kg m^2",
            doc: "boom moment of inertia about its centre of mass, about the axis normal to the boom in its vertical plane. Not in the paper; eq. (2) corresponds to 0. A uniform slender beam has I_Bz = I_B",
            default: 0.0,
        },
        ParameterInfo {
            name: "I_Jz",
            unit: "kg m^2",
            doc: "jib moment of inertia about its centre of mass, about the axis normal to the jib in its vertical plane. Not in the paper; eq. (2) corresponds to 0. A uniform slender beam has I_Jz = I_J",
            default: 0.0,
        },
        ParameterInfo {
            name: "m_T",
            unit: "kg",
            doc: "tower mass (not in the paper; assumed for an NK375b-size column). Adds only a constant to V",
            default: 400.0,
        },
        ParameterInfo {
            name: "h_T",
            unit: "m",
            doc: "tower height, slewing base to luff joint (not in the paper; assumed). Places the tower's centre of mass at h_T/2 below the luff joint; adds only a constant to V",
            default: 1.5,
        },
        ParameterInfo {
            name: "g",
            unit: "m/s^2",
            doc: "acceleration due to gravity (value used in the paper's simulations)",
            default: 9.81,
        },
    ];
    const INPUTS: &'static [InputInfo] = &[
        InputInfo {
            name: "u1",
            unit: "N m",
            doc: "slewing torque on alpha",
            min: None,
            max: None,
            acts_on: Some(0),
        },
        InputInfo {
            name: "u2",
            unit: "N m",
            doc: "boom luffing torque on beta",
            min: None,
            max: None,
            acts_on: Some(1),
        },
        InputInfo {
            name: "u3",
            unit: "N m",
            doc: "jib luffing torque on gamma",
            min: None,
            max: None,
            acts_on: Some(2),
        },
        InputInfo {
            name: "u4",
            unit: "N",
            doc: "hoisting force on the rope length d",
            min: None,
            max: None,
            acts_on: Some(3),
        },
    ];
    const CHOLESKY_PATTERN: [[bool; 6]; 6] = [
        [true, true, true, true, true, true],
        [true, true, true, true, true, true],
        [true, true, true, true, true, true],
        [true, true, true, true, true, true],
        [true, true, true, true, true, true],
        [true, true, true, true, true, true],
    ];
    const VISUAL: visual::Scene = visual::Scene {
        points: &["base", "luff", "knuckle", "tip", "payload"],
        links: &[
            visual::Link {
                name: "tower",
                from: 0,
                to: 1,
                kind: visual::LinkKind::Beam,
                radius: Some(visual::Size::Metres(0.15)),
            },
            visual::Link {
                name: "boom",
                from: 1,
                to: 2,
                kind: visual::LinkKind::Beam,
                radius: Some(visual::Size::Metres(0.08)),
            },
            visual::Link {
                name: "jib",
                from: 2,
                to: 3,
                kind: visual::LinkKind::Beam,
                radius: Some(visual::Size::Metres(0.06)),
            },
            visual::Link {
                name: "rope",
                from: 3,
                to: 4,
                kind: visual::LinkKind::Rope,
                radius: Some(visual::Size::Metres(0.012)),
            },
        ],
        bodies: &[
            visual::Body {
                name: "payload",
                at: 4,
                shape: visual::Shape::Box(
                    Some([
                        visual::Size::Metres(0.4),
                        visual::Size::Metres(0.4),
                        visual::Size::Metres(0.3),
                    ]),
                ),
            },
        ],
        trace: Some(4),
    };
    fn params_from_slice<Real: SimdRealField + Copy>(
        values: &[Real],
    ) -> Option<Params<Real>> {
        if values.len() != 13 {
            return None;
        }
        Some(
            Params::new(ParameterValues {
                m_B: values[0],
                m_J: values[1],
                m: values[2],
                l_B: values[3],
                l_J: values[4],
                I_tot: values[5],
                I_B: values[6],
                I_J: values[7],
                I_Bz: values[8],
                I_Jz: values[9],
                m_T: values[10],
                h_T: values[11],
                g: values[12],
            }),
        )
    }

    fn params_to_vec<Real: SimdRealField + Copy>(params: &Params<Real>) -> Vec<Real> {
        vec![
            params.m_B, params.m_J, params.m, params.l_B, params.l_J, params.I_tot,
            params.I_B, params.I_J, params.I_Bz, params.I_Jz, params.m_T, params.h_T,
            params.g
        ]
    }

    fn mass_matrix<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 6>,
    ) -> SMatrix<Real, 6, 6> {
        let beta = q[1];
        let gamma = q[2];
        let d = q[3];
        let theta1 = q[4];
        let theta2 = q[5];
        let m_B = params.m_B;
        let m_J = params.m_J;
        let m = params.m;
        let l_B = params.l_B;
        let l_J = params.l_J;
        let I_Bz = params.I_Bz;
        let p53874 = params.p53874;
        let p41375 = params.p41375;
        let p97286 = params.p97286;
        let p1783 = params.p1783;
        let p85734 = params.p85734;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t1861 = cos_theta2 * cos_theta2;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t97978 = l_B * cos_beta;
        let (sin_gamma, cos_gamma) = gamma.simd_sin_cos();
        let t51073 = l_J * cos_gamma;
        let t73860 = t97978 + t51073;
        let t86338 = d * m;
        let t16811 = cos_theta2 * sin_theta1;
        let t18810 = t86338 * t16811;
        let t5962 = cos_theta1 * cos_theta2;
        let t54728 = sin_beta * sin_gamma + cos_beta * cos_gamma;
        let t72149 = cos_theta1 * sin_theta2;
        let t40237 = d * d;
        let mut mass = zeros::<Real, 6, 6>();
        mass[(0, 0)] = ((d
            * (d * (lit::<Real>(1.0) - cos_theta1 * cos_theta1 * t1861)
                + t73860 * sin_theta2 * lit::<Real>(2.0))
            + t97978 * (t97978 + t51073 * lit::<Real>(2.0))
            + p53874 * cos_gamma * cos_gamma) * lit::<Real>(4.0) * m
            + cos_beta
                * (l_B * (t73860 * lit::<Real>(4.0) * m_J + t97978 * m_B)
                    + cos_beta * lit::<Real>(4.0) * I_Bz)
            + cos_gamma * cos_gamma * p41375 + p97286) * lit::<Real>(0.25);
        mass[(0, 1)] = l_B * sin_beta * t18810;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = l_J * t18810 * sin_gamma;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = t73860 * m * t16811;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = t86338 * (t97978 + t51073 + d * sin_theta2) * t5962;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(0, 5)] = -t86338 * sin_theta1 * (d + t73860 * sin_theta2);
        mass[(5, 0)] = mass[(0, 5)];
        mass[(1, 1)] = p1783;
        mass[(1, 2)] = l_B * l_J * (m_J * t54728 + lit::<Real>(2.0) * m * t54728)
            * lit::<Real>(0.5);
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -l_B * m * (sin_theta2 * sin_beta + cos_beta * t5962);
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = t97978 * t18810;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(1, 5)] = -l_B * t86338 * (cos_theta2 * sin_beta - cos_beta * t72149);
        mass[(5, 1)] = mass[(1, 5)];
        mass[(2, 2)] = p85734;
        mass[(2, 3)] = -l_J * m * (sin_theta2 * sin_gamma + cos_gamma * t5962);
        mass[(3, 2)] = mass[(2, 3)];
        mass[(2, 4)] = t51073 * t18810;
        mass[(4, 2)] = mass[(2, 4)];
        mass[(2, 5)] = -l_J * t86338 * (cos_theta2 * sin_gamma - cos_gamma * t72149);
        mass[(5, 2)] = mass[(2, 5)];
        mass[(3, 3)] = m;
        mass[(4, 4)] = t1861 * m * t40237;
        mass[(5, 5)] = m * t40237;
        mass
    }

    fn coriolis_matrix<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 6>,
        qd: &SVector<Real, 6>,
    ) -> SMatrix<Real, 6, 6> {
        let beta = q[1];
        let gamma = q[2];
        let d = q[3];
        let theta1 = q[4];
        let theta2 = q[5];
        let alpha_dot = qd[0];
        let beta_dot = qd[1];
        let gamma_dot = qd[2];
        let d_dot = qd[3];
        let theta1_dot = qd[4];
        let theta2_dot = qd[5];
        let m_B = params.m_B;
        let m_J = params.m_J;
        let m = params.m;
        let l_B = params.l_B;
        let l_J = params.l_J;
        let I_Bz = params.I_Bz;
        let I_Jz = params.I_Jz;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t77751 = cos_theta1 * cos_theta1;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t1861 = cos_theta2 * cos_theta2;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t97978 = l_B * cos_beta;
        let (sin_gamma, cos_gamma) = gamma.simd_sin_cos();
        let t51073 = l_J * cos_gamma;
        let t73860 = t97978 + t51073;
        let t79950 = sin_theta2 * t73860;
        let t31302 = d * (lit::<Real>(1.0) - t77751 * t1861) + t79950;
        let t73506 = m * d_dot;
        let t40237 = d * d;
        let t42129 = cos_theta1 * m * t1861 * t40237;
        let t19225 = sin_theta1 * t42129;
        let t86338 = d * m;
        let t69687 = cos_theta2 * t86338;
        let t4079 = (t73860 + d * t77751 * sin_theta2) * t69687;
        let t57439 = t73860 + d * sin_theta2;
        let t34538 = m * t57439 * lit::<Real>(4.0);
        let t41490 = t51073 + t97978 * lit::<Real>(2.0);
        let t84022 = lit::<Real>(0.25)
            * (l_B * (t34538 + lit::<Real>(2.0) * t41490 * m_J + t97978 * m_B)
                + cos_beta * lit::<Real>(4.0) * I_Bz) * sin_beta;
        let t82315 = sin_gamma * lit::<Real>(0.25)
            * (l_J * (t34538 + t41490 * m_J) + cos_gamma * lit::<Real>(4.0) * I_Jz);
        let t84401 = sin_theta1 * t69687;
        let t32835 = t84022 * alpha_dot;
        let t38330 = t82315 * alpha_dot;
        let t84753 = t31302 * m * alpha_dot;
        let t45872 = theta1_dot * t57439;
        let t30478 = cos_theta2 * m;
        let t50962 = cos_theta1 * t30478;
        let t89312 = m * theta2_dot;
        let t17517 = sin_theta1 * (d + t79950);
        let t99210 = t19225 * alpha_dot;
        let t72149 = cos_theta1 * sin_theta2;
        let t4331 = theta2_dot * t86338;
        let t94173 = t4079 * alpha_dot;
        let t20121 = l_B * sin_beta;
        let t36795 = sin_theta1 * t30478;
        let t50711 = d_dot * t36795;
        let t84736 = cos_theta1 * t69687;
        let t70628 = theta1_dot * t84736;
        let t25249 = sin_theta1 * t86338;
        let t60780 = sin_theta2 * t25249;
        let t53044 = theta2_dot * t60780;
        let t96925 = l_J * gamma_dot;
        let t52718 = cos_gamma * sin_beta - cos_beta * sin_gamma;
        let t94077 = (m_J * t52718 + m * lit::<Real>(2.0) * t52718) * lit::<Real>(0.5);
        let t91135 = alpha_dot * t36795;
        let t7280 = t20121 * t91135;
        let t79308 = theta1_dot * t36795;
        let t95712 = l_B * (cos_theta2 * sin_beta - cos_beta * t72149);
        let t7887 = alpha_dot * t84736;
        let t36273 = t20121 * t7887;
        let t5962 = cos_theta1 * cos_theta2;
        let t57876 = alpha_dot * t60780;
        let t83344 = t20121 * t57876;
        let t1255 = theta1_dot * t60780;
        let t52240 = l_J * sin_gamma;
        let t98726 = l_B * beta_dot;
        let t71489 = t91135 * t52240;
        let t65322 = l_J * (cos_theta2 * sin_gamma - cos_gamma * t72149);
        let t8438 = t7887 * t52240;
        let t47617 = t57876 * t52240;
        let t82847 = beta_dot * t20121;
        let t32387 = gamma_dot * t52240;
        let t48799 = t1861 * t86338;
        let t4461 = sin_theta2 * t7887 + theta1_dot * t48799;
        let t5845 = alpha_dot * t25249;
        let t9316 = t30478 * sin_theta2 * t40237;
        let t40567 = t42129 * alpha_dot;
        let t43739 = theta1_dot * t9316;
        let mut coriolis = zeros::<Real, 6, 6>();
        coriolis[(0, 0)] = t31302 * t73506 + theta1_dot * t19225 + theta2_dot * t4079
            - beta_dot * t84022 - gamma_dot * t82315;
        coriolis[(0, 1)] = t97978 * beta_dot * t84401 - t32835;
        coriolis[(0, 2)] = t51073 * gamma_dot * t84401 - t38330;
        coriolis[(0, 3)] = t84753 + t45872 * t50962 - t89312 * t17517;
        coriolis[(0, 4)] = t99210 + d_dot * t57439 * t50962 - t84401 * t45872
            - t57439 * t72149 * t4331;
        coriolis[(0, 5)] = t94173 - t73506 * t17517 - t86338 * t45872 * t72149
            - t73860 * theta2_dot * t84401;
        coriolis[(1, 0)] = t32835 + t20121 * t50711 + t20121 * t70628 - t20121 * t53044;
        coriolis[(1, 2)] = l_B * t96925 * t94077;
        coriolis[(1, 3)] = t7280 + t97978 * t79308 - t89312 * t95712;
        coriolis[(1, 4)] = t36273 + t97978 * t50711 + t97978 * t70628 - t97978 * t53044;
        coriolis[(1, 5)] = l_B * t4331 * (sin_theta2 * sin_beta + cos_beta * t5962)
            - t83344 - t73506 * t95712 - t97978 * t1255;
        coriolis[(2, 0)] = t38330 + t50711 * t52240 + t70628 * t52240 - t53044 * t52240;
        coriolis[(2, 1)] = -l_J * t94077 * t98726;
        coriolis[(2, 3)] = t71489 + t51073 * t79308 - t89312 * t65322;
        coriolis[(2, 4)] = t8438 + t51073 * t50711 + t51073 * t70628 - t51073 * t53044;
        coriolis[(2, 5)] = l_J * t4331 * (sin_theta2 * sin_gamma + cos_gamma * t5962)
            - t47617 - t73506 * t65322 - t51073 * t1255;
        coriolis[(3, 0)] = theta2_dot * t25249 - t84753 - t36795 * t82847
            - t36795 * t32387 - sin_theta2 * t70628;
        coriolis[(3, 1)] = m * t98726 * (sin_beta * t5962 - sin_theta2 * cos_beta)
            - t7280;
        coriolis[(3, 2)] = m * t96925 * (sin_gamma * t5962 - sin_theta2 * cos_gamma)
            - t71489;
        coriolis[(3, 4)] = -t4461;
        coriolis[(3, 5)] = t5845 - t4331;
        coriolis[(4, 0)] = sin_theta2 * d_dot * t84736 + t42129 * theta2_dot - t99210
            - t84736 * t82847 - t84736 * t32387;
        coriolis[(4, 1)] = -(t36273 + t84401 * t82847);
        coriolis[(4, 2)] = -(t8438 + t84401 * t32387);
        coriolis[(4, 3)] = t4461;
        coriolis[(4, 4)] = d_dot * t48799 - theta2_dot * t9316;
        coriolis[(4, 5)] = t40567 - t43739;
        coriolis[(5, 0)] = t60780 * t82847 + t60780 * t32387 - t94173 - d_dot * t25249
            - theta1_dot * t42129;
        coriolis[(5, 1)] = t83344
            - t86338 * t98726 * (sin_beta * t72149 + cos_theta2 * cos_beta);
        coriolis[(5, 2)] = t47617
            - t86338 * t96925 * (sin_gamma * t72149 + cos_theta2 * cos_gamma);
        coriolis[(5, 3)] = t4331 - t5845;
        coriolis[(5, 4)] = t43739 - t40567;
        coriolis[(5, 5)] = d_dot * t86338;
        coriolis
    }

    fn gravity_vector<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 6>,
    ) -> SVector<Real, 6> {
        let beta = q[1];
        let gamma = q[2];
        let d = q[3];
        let theta1 = q[4];
        let theta2 = q[5];
        let l_B = params.l_B;
        let l_J = params.l_J;
        let p39332 = params.p39332;
        let p58939 = params.p58939;
        let p97159 = params.p97159;
        let p82339 = params.p82339;
        let cos_beta = beta.simd_cos();
        let cos_gamma = gamma.simd_cos();
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t47603 = cos_theta1 * p82339;
        let mut gravity = zeros::<Real, 6, 1>();
        gravity[1] = p39332 * l_B * cos_beta * p58939;
        gravity[2] = p58939 * p97159 * l_J * cos_gamma;
        gravity[3] = -cos_theta2 * t47603;
        gravity[4] = cos_theta2 * p82339 * d * sin_theta1;
        gravity[5] = t47603 * d * sin_theta2;
        gravity
    }

    fn mass_matrix_dot<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 6>,
        qd: &SVector<Real, 6>,
    ) -> SMatrix<Real, 6, 6> {
        let beta = q[1];
        let gamma = q[2];
        let d = q[3];
        let theta1 = q[4];
        let theta2 = q[5];
        let beta_dot = qd[1];
        let gamma_dot = qd[2];
        let d_dot = qd[3];
        let theta1_dot = qd[4];
        let theta2_dot = qd[5];
        let m_B = params.m_B;
        let m_J = params.m_J;
        let m = params.m;
        let l_B = params.l_B;
        let l_J = params.l_J;
        let I_Bz = params.I_Bz;
        let I_Jz = params.I_Jz;
        let p55015 = params.p55015;
        let p27247 = params.p27247;
        let p4832 = params.p4832;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t88670 = beta_dot * sin_beta;
        let (sin_gamma, cos_gamma) = gamma.simd_sin_cos();
        let t48504 = gamma_dot * sin_gamma;
        let t17127 = l_J * t48504;
        let t59968 = l_B * t88670 + t17127;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t9734 = sin_theta2 * d_dot;
        let t51073 = l_J * cos_gamma;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t97978 = l_B * cos_beta;
        let t47496 = t51073 + t97978;
        let t17228 = cos_theta2 * cos_theta1;
        let t76417 = t59968 * sin_theta2;
        let t96263 = (t51073 + t97978 * lit::<Real>(2.0)) * m_J;
        let t51820 = sin_theta2 * theta2_dot;
        let t54789 = theta1_dot * t17228 - sin_theta1 * t51820;
        let t16811 = cos_theta2 * sin_theta1;
        let t90584 = d_dot * t16811;
        let t45894 = sin_theta2 * t47496;
        let t46143 = d_dot * t47496;
        let t46626 = sin_theta2 * sin_theta1;
        let t30096 = sin_beta * cos_gamma - cos_beta * sin_gamma;
        let t49639 = m_J * t30096 + t30096 * p4832;
        let t86547 = sin_beta * (beta_dot * cos_theta1 - theta2_dot);
        let t90606 = cos_theta1 * theta2_dot;
        let t60735 = beta_dot - t90606;
        let t23651 = theta1_dot * t16811;
        let t87660 = theta1_dot * t46626;
        let t50785 = sin_theta2 * cos_theta1;
        let t85097 = sin_gamma * (gamma_dot * cos_theta1 - theta2_dot);
        let t2572 = gamma_dot - t90606;
        let t75120 = d * p4832;
        let mut mass_dot = zeros::<Real, 6, 6>();
        mass_dot[(0, 0)] = -((l_B * (cos_beta * (t59968 - t9734) + t88670 * t51073)
            + t51073 * (t17127 - t9734)
            - d
                * (d_dot
                    + cos_theta2
                        * ((sin_theta2 * d * cos_theta1 * cos_theta1 + t47496)
                            * theta2_dot
                            + (d * theta1_dot * sin_theta1 - d_dot * cos_theta1)
                                * t17228) - t76417)) * lit::<Real>(4.0) * m
            + t88670
                * (l_B * (lit::<Real>(2.0) * t96263 + t97978 * m_B)
                    + cos_beta * lit::<Real>(4.0) * I_Bz)
            + t48504 * (l_J * t96263 + cos_gamma * lit::<Real>(4.0) * I_Jz))
            * lit::<Real>(0.5);
        mass_dot[(0, 1)] = (d * (sin_beta * t54789 + cos_beta * beta_dot * t16811)
            + sin_beta * t90584) * p55015;
        mass_dot[(1, 0)] = mass_dot[(0, 1)];
        mass_dot[(0, 2)] = (d * (sin_gamma * t54789 + gamma_dot * cos_gamma * t16811)
            + sin_gamma * t90584) * p27247;
        mass_dot[(2, 0)] = mass_dot[(0, 2)];
        mass_dot[(0, 3)] = -m
            * (sin_theta1 * (t47496 * t51820 + t59968 * cos_theta2)
                - t47496 * theta1_dot * t17228);
        mass_dot[(3, 0)] = mass_dot[(0, 3)];
        mass_dot[(0, 4)] = -m
            * (d
                * (cos_theta1
                    * (theta2_dot
                        * (t45894
                            + d
                                * (lit::<Real>(1.0)
                                    - lit::<Real>(2.0) * cos_theta2 * cos_theta2))
                        + cos_theta2 * (t59968 - sin_theta2 * d_dot * lit::<Real>(2.0)))
                    + theta1_dot * t16811 * (t47496 + sin_theta2 * d))
                - t17228 * t46143);
        mass_dot[(4, 0)] = mass_dot[(0, 4)];
        mass_dot[(0, 5)] = -m
            * (d
                * (cos_theta1 * theta1_dot * (d + t45894)
                    - sin_theta1
                        * (t76417 - cos_theta2 * t47496 * theta2_dot
                            - d_dot * lit::<Real>(2.0))) + t46143 * t46626);
        mass_dot[(5, 0)] = mass_dot[(0, 5)];
        mass_dot[(1, 2)] = -l_B * l_J * lit::<Real>(0.5)
            * (beta_dot * t49639 - gamma_dot * t49639);
        mass_dot[(2, 1)] = mass_dot[(1, 2)];
        mass_dot[(1, 3)] = p55015
            * (cos_theta2 * t86547 - cos_beta * (sin_theta2 * t60735 - t23651));
        mass_dot[(3, 1)] = mass_dot[(1, 3)];
        mass_dot[(1, 4)] = -p55015
            * (d * (t88670 * t16811 - cos_beta * t54789) - cos_beta * t90584);
        mass_dot[(4, 1)] = mass_dot[(1, 4)];
        mass_dot[(1, 5)] = -p55015
            * (d * (cos_beta * (cos_theta2 * t60735 + t87660) + sin_theta2 * t86547)
                + d_dot * (sin_beta * cos_theta2 - cos_beta * t50785));
        mass_dot[(5, 1)] = mass_dot[(1, 5)];
        mass_dot[(2, 3)] = p27247
            * (cos_theta2 * t85097 - cos_gamma * (sin_theta2 * t2572 - t23651));
        mass_dot[(3, 2)] = mass_dot[(2, 3)];
        mass_dot[(2, 4)] = -p27247
            * (d * (t48504 * t16811 - cos_gamma * t54789) - cos_gamma * t90584);
        mass_dot[(4, 2)] = mass_dot[(2, 4)];
        mass_dot[(2, 5)] = -p27247
            * (d * (cos_gamma * (t87660 + cos_theta2 * t2572) + sin_theta2 * t85097)
                + d_dot * (sin_gamma * cos_theta2 - cos_gamma * t50785));
        mass_dot[(5, 2)] = mass_dot[(2, 5)];
        mass_dot[(4, 4)] = cos_theta2 * (d_dot * cos_theta2 - d * t51820) * t75120;
        mass_dot[(5, 5)] = d_dot * t75120;
        mass_dot
    }

    fn mass_coriolis_gravity<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 6>,
        qd: &SVector<Real, 6>,
    ) -> ::crane_models::runtime::MassCoriolisGravity<Real, 6> {
        let beta = q[1];
        let gamma = q[2];
        let d = q[3];
        let theta1 = q[4];
        let theta2 = q[5];
        let alpha_dot = qd[0];
        let beta_dot = qd[1];
        let gamma_dot = qd[2];
        let d_dot = qd[3];
        let theta1_dot = qd[4];
        let theta2_dot = qd[5];
        let m_B = params.m_B;
        let m_J = params.m_J;
        let m = params.m;
        let l_B = params.l_B;
        let l_J = params.l_J;
        let I_Bz = params.I_Bz;
        let I_Jz = params.I_Jz;
        let g = params.g;
        let p53874 = params.p53874;
        let p41375 = params.p41375;
        let p97286 = params.p97286;
        let p1783 = params.p1783;
        let p85734 = params.p85734;
        let p39332 = params.p39332;
        let p97159 = params.p97159;
        let p55015 = params.p55015;
        let p27247 = params.p27247;
        let p4832 = params.p4832;
        let p13010 = params.p13010;
        let p81311 = params.p81311;
        let p4136 = params.p4136;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t77751 = cos_theta1 * cos_theta1;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t1861 = cos_theta2 * cos_theta2;
        let t22409 = d * (lit::<Real>(1.0) - t77751 * t1861);
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t97978 = l_B * cos_beta;
        let (sin_gamma, cos_gamma) = gamma.simd_sin_cos();
        let t51073 = l_J * cos_gamma;
        let t73860 = t97978 + t51073;
        let t25177 = t97978 * m_B;
        let t42707 = cos_beta * lit::<Real>(4.0) * I_Bz;
        let t86338 = d * m;
        let t69687 = cos_theta2 * t86338;
        let t56876 = l_B * sin_theta1;
        let t23530 = sin_beta * t56876;
        let t2004 = l_J * sin_theta1;
        let t95519 = sin_gamma * t2004;
        let t30478 = cos_theta2 * m;
        let t57439 = t73860 + d * sin_theta2;
        let t84736 = cos_theta1 * t69687;
        let t41176 = t73860 * sin_theta2;
        let t1265 = d + t41176;
        let t81569 = t86338 * sin_theta1;
        let t54728 = sin_beta * sin_gamma + cos_beta * cos_gamma;
        let t5962 = cos_theta1 * cos_theta2;
        let t47288 = sin_theta2 * sin_beta + cos_beta * t5962;
        let t24775 = cos_beta * t56876;
        let t72149 = cos_theta1 * sin_theta2;
        let t12494 = cos_theta2 * sin_beta - cos_beta * t72149;
        let t71040 = l_B * t86338;
        let t10282 = sin_theta2 * sin_gamma + cos_gamma * t5962;
        let t54490 = cos_gamma * t2004;
        let t90380 = cos_theta2 * sin_gamma - cos_gamma * t72149;
        let t33416 = l_J * t86338;
        let t40237 = d * d;
        let t59318 = t1861 * m;
        let t13038 = m * (t22409 + t41176);
        let t77394 = t59318 * cos_theta1 * t40237;
        let t31115 = sin_theta1 * t77394;
        let t24435 = t69687 * (t73860 + d * t77751 * sin_theta2);
        let t10938 = p13010 * t57439;
        let t41490 = t51073 + t97978 * lit::<Real>(2.0);
        let t15170 = (t42707 + l_B * (t25177 + t10938 + lit::<Real>(2.0) * m_J * t41490))
            * lit::<Real>(0.25) * sin_beta;
        let t96521 = (l_J * (t10938 + m_J * t41490)
            + cos_gamma * lit::<Real>(4.0) * I_Jz) * lit::<Real>(0.25) * sin_gamma;
        let t99337 = t15170 * alpha_dot;
        let t39744 = t96521 * alpha_dot;
        let t32116 = t13038 * alpha_dot;
        let t53140 = cos_theta1 * t57439;
        let t69604 = t30478 * theta1_dot;
        let t52578 = t1265 * m * sin_theta1;
        let t51490 = t31115 * alpha_dot;
        let t22437 = t30478 * d_dot;
        let t41425 = t69687 * sin_theta1;
        let t2270 = sin_theta2 * t86338;
        let t43706 = theta2_dot * t2270;
        let t58289 = t24435 * alpha_dot;
        let t36295 = theta1_dot * t2270;
        let t63750 = t84736 * theta1_dot;
        let t20121 = l_B * sin_beta;
        let t52718 = cos_gamma * sin_beta - cos_beta * sin_gamma;
        let t12700 = p4136 * (m_J * t52718 + p4832 * t52718);
        let t69605 = t30478 * alpha_dot;
        let t94312 = t23530 * t69605;
        let t38289 = p55015 * t12494;
        let t11195 = t84736 * alpha_dot;
        let t25886 = t20121 * t11195;
        let t8378 = alpha_dot * t2270;
        let t3788 = t23530 * t8378;
        let t52240 = l_J * sin_gamma;
        let t91358 = t95519 * t69605;
        let t99285 = p27247 * t90380;
        let t10935 = t11195 * t52240;
        let t41614 = t95519 * t8378;
        let t34484 = t23530 * beta_dot;
        let t65141 = t95519 * gamma_dot;
        let t48799 = t1861 * t86338;
        let t95080 = sin_theta2 * t11195 + theta1_dot * t48799;
        let t68948 = t81569 * alpha_dot;
        let t27959 = t86338 * theta2_dot;
        let t98874 = sin_theta2 * t40237;
        let t89365 = t77394 * alpha_dot;
        let t83570 = t69604 * t98874;
        let t68745 = cos_theta1 * g;
        let mut mass = zeros::<Real, 6, 6>();
        mass[(0, 0)] = ((d * (t22409 + t73860 * sin_theta2 * lit::<Real>(2.0))
            + t97978 * (t97978 + t51073 * lit::<Real>(2.0))
            + p53874 * cos_gamma * cos_gamma) * p13010
            + cos_beta * (l_B * (t73860 * lit::<Real>(4.0) * m_J + t25177) + t42707)
            + cos_gamma * cos_gamma * p41375 + p97286) * lit::<Real>(0.25);
        mass[(0, 1)] = t69687 * t23530;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = t69687 * t95519;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = t73860 * sin_theta1 * t30478;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = t57439 * t84736;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(0, 5)] = -t1265 * t81569;
        mass[(5, 0)] = mass[(0, 5)];
        mass[(1, 1)] = p1783;
        mass[(1, 2)] = (m_J * t54728 + t54728 * p4832) * p4136;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -t47288 * p55015;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = t69687 * t24775;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(1, 5)] = -t12494 * t71040;
        mass[(5, 1)] = mass[(1, 5)];
        mass[(2, 2)] = p85734;
        mass[(2, 3)] = -t10282 * p27247;
        mass[(3, 2)] = mass[(2, 3)];
        mass[(2, 4)] = t69687 * t54490;
        mass[(4, 2)] = mass[(2, 4)];
        mass[(2, 5)] = -t90380 * t33416;
        mass[(5, 2)] = mass[(2, 5)];
        mass[(3, 3)] = m;
        mass[(4, 4)] = t40237 * t59318;
        mass[(5, 5)] = m * t40237;
        let mut coriolis = zeros::<Real, 6, 6>();
        coriolis[(0, 0)] = d_dot * t13038 + theta1_dot * t31115 + theta2_dot * t24435
            - beta_dot * t15170 - gamma_dot * t96521;
        coriolis[(0, 1)] = t69687 * t24775 * beta_dot - t99337;
        coriolis[(0, 2)] = t69687 * t54490 * gamma_dot - t39744;
        coriolis[(0, 3)] = t32116 + t53140 * t69604 - theta2_dot * t52578;
        coriolis[(0, 4)] = t51490 + t53140 * t22437 - t57439 * theta1_dot * t41425
            - t53140 * t43706;
        coriolis[(0, 5)] = t58289 - d_dot * t52578 - t53140 * t36295
            - t73860 * theta2_dot * t41425;
        coriolis[(1, 0)] = t99337 + t23530 * t22437 + t63750 * t20121 - t23530 * t43706;
        coriolis[(1, 2)] = gamma_dot * t12700;
        coriolis[(1, 3)] = t94312 + t24775 * t69604 - theta2_dot * t38289;
        coriolis[(1, 4)] = t25886 + t24775 * t22437 + t97978 * t63750 - t24775 * t43706;
        coriolis[(1, 5)] = t47288 * t71040 * theta2_dot - t3788 - d_dot * t38289
            - t24775 * t36295;
        coriolis[(2, 0)] = t39744 + t95519 * t22437 + t63750 * t52240 - t95519 * t43706;
        coriolis[(2, 1)] = -beta_dot * t12700;
        coriolis[(2, 3)] = t91358 + t54490 * t69604 - theta2_dot * t99285;
        coriolis[(2, 4)] = t10935 + t54490 * t22437 + t51073 * t63750 - t54490 * t43706;
        coriolis[(2, 5)] = t10282 * t33416 * theta2_dot - t41614 - d_dot * t99285
            - t54490 * t36295;
        coriolis[(3, 0)] = t81569 * theta2_dot - t32116 - t30478 * t34484
            - t30478 * t65141 - sin_theta2 * t63750;
        coriolis[(3, 1)] = p55015 * beta_dot * (sin_beta * t5962 - cos_beta * sin_theta2)
            - t94312;
        coriolis[(3, 2)] = p27247 * gamma_dot
            * (sin_gamma * t5962 - cos_gamma * sin_theta2) - t91358;
        coriolis[(3, 4)] = -t95080;
        coriolis[(3, 5)] = t68948 - t27959;
        coriolis[(4, 0)] = sin_theta2 * t84736 * d_dot + t77394 * theta2_dot - t51490
            - t84736 * beta_dot * t20121 - t84736 * gamma_dot * t52240;
        coriolis[(4, 1)] = -(t25886 + t69687 * t34484);
        coriolis[(4, 2)] = -(t10935 + t69687 * t65141);
        coriolis[(4, 3)] = t95080;
        coriolis[(4, 4)] = d_dot * t48799 - t30478 * theta2_dot * t98874;
        coriolis[(4, 5)] = t89365 - t83570;
        coriolis[(5, 0)] = t2270 * t34484 + t2270 * t65141 - t58289 - t81569 * d_dot
            - theta1_dot * t77394;
        coriolis[(5, 1)] = t3788
            - t71040 * beta_dot * (sin_beta * t72149 + cos_theta2 * cos_beta);
        coriolis[(5, 2)] = t41614
            - t33416 * gamma_dot * (sin_gamma * t72149 + cos_theta2 * cos_gamma);
        coriolis[(5, 3)] = t27959 - t68948;
        coriolis[(5, 4)] = t83570 - t89365;
        coriolis[(5, 5)] = t86338 * d_dot;
        let mut gravity = zeros::<Real, 6, 1>();
        gravity[1] = t97978 * lit::<Real>(0.5) * p39332 * g;
        gravity[2] = cos_gamma * g * p81311 * p97159;
        gravity[3] = -t30478 * t68745;
        gravity[4] = t41425 * g;
        gravity[5] = t2270 * t68745;
        ::crane_models::runtime::MassCoriolisGravity {
            mass_matrix: mass,
            coriolis_matrix: coriolis,
            gravity_vector: gravity,
        }
    }

    fn mass_coriolis_force_gravity<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 6>,
        qd: &SVector<Real, 6>,
    ) -> ::crane_models::runtime::MassCoriolisForceGravity<Real, 6> {
        let beta = q[1];
        let gamma = q[2];
        let d = q[3];
        let theta1 = q[4];
        let theta2 = q[5];
        let alpha_dot = qd[0];
        let beta_dot = qd[1];
        let gamma_dot = qd[2];
        let d_dot = qd[3];
        let theta1_dot = qd[4];
        let theta2_dot = qd[5];
        let m_B = params.m_B;
        let m_J = params.m_J;
        let m = params.m;
        let l_B = params.l_B;
        let l_J = params.l_J;
        let I_Bz = params.I_Bz;
        let I_Jz = params.I_Jz;
        let g = params.g;
        let p53874 = params.p53874;
        let p41375 = params.p41375;
        let p97286 = params.p97286;
        let p1783 = params.p1783;
        let p85734 = params.p85734;
        let p39332 = params.p39332;
        let p58939 = params.p58939;
        let p97159 = params.p97159;
        let p4832 = params.p4832;
        let p13010 = params.p13010;
        let p49447 = params.p49447;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t77751 = cos_theta1 * cos_theta1;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t1861 = cos_theta2 * cos_theta2;
        let t22409 = d * (lit::<Real>(1.0) - t77751 * t1861);
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t97978 = l_B * cos_beta;
        let (sin_gamma, cos_gamma) = gamma.simd_sin_cos();
        let t51073 = l_J * cos_gamma;
        let t73860 = t97978 + t51073;
        let t65702 = sin_theta2 * lit::<Real>(2.0);
        let t25177 = t97978 * m_B;
        let t42707 = cos_beta * lit::<Real>(4.0) * I_Bz;
        let t86338 = d * m;
        let t69687 = cos_theta2 * t86338;
        let t84401 = sin_theta1 * t69687;
        let t20121 = l_B * sin_beta;
        let t52240 = l_J * sin_gamma;
        let t30478 = cos_theta2 * m;
        let t57439 = t73860 + d * sin_theta2;
        let t41176 = t73860 * sin_theta2;
        let t1265 = d + t41176;
        let t54728 = sin_beta * sin_gamma + cos_beta * cos_gamma;
        let t5962 = cos_theta1 * cos_theta2;
        let t88704 = l_B * (sin_theta2 * sin_beta + cos_beta * t5962);
        let t72149 = cos_theta1 * sin_theta2;
        let t95712 = l_B * (cos_theta2 * sin_beta - cos_beta * t72149);
        let t30306 = l_J * (sin_theta2 * sin_gamma + cos_gamma * t5962);
        let t65322 = l_J * (cos_theta2 * sin_gamma - cos_gamma * t72149);
        let t40237 = d * d;
        let t7266 = t40237 * t1861 * m;
        let t39026 = t22409 + t41176;
        let t82961 = lit::<Real>(2.0) * alpha_dot;
        let t90947 = cos_theta1 * theta1_dot;
        let t92649 = sin_theta1 * t82961;
        let t7774 = t73860 + d * t77751 * sin_theta2;
        let t88597 = t69687 * t82961;
        let t98726 = l_B * beta_dot;
        let t9577 = beta_dot * t98726;
        let t19804 = t84401 * t9577;
        let t96925 = l_J * gamma_dot;
        let t58983 = gamma_dot * t96925;
        let t29033 = t84401 * t58983;
        let t44401 = lit::<Real>(2.0) * d_dot;
        let t94480 = t57439 * t90947;
        let t19148 = lit::<Real>(0.25) * t82961;
        let t10938 = p13010 * t57439;
        let t41490 = t51073 + t97978 * lit::<Real>(2.0);
        let t41315 = sin_beta
            * (t42707 + l_B * (t25177 + t10938 + lit::<Real>(2.0) * m_J * t41490));
        let t99824 = sin_gamma
            * (l_J * (t10938 + m_J * t41490) + cos_gamma * lit::<Real>(4.0) * I_Jz);
        let t89312 = m * theta2_dot;
        let t26442 = sin_theta1 * t44401;
        let t27959 = t86338 * theta2_dot;
        let t29393 = t65702 * t27959;
        let t36518 = alpha_dot * lit::<Real>(0.25) * alpha_dot;
        let t35171 = t30478 * t92649;
        let t10544 = d_dot * t35171;
        let t28561 = t90947 * t88597;
        let t52718 = cos_gamma * sin_beta - cos_beta * sin_gamma;
        let t26395 = m_J * t52718 + p4832 * t52718;
        let t69604 = t30478 * theta1_dot;
        let t10042 = t26442 * t69604;
        let t4283 = t90947 * t69687 * theta1_dot;
        let t29627 = theta2_dot * t27959;
        let t6242 = sin_theta2 * t92649;
        let t46537 = t27959 * t6242;
        let t16163 = t44401 * t89312;
        let t52040 = t29393 * sin_theta1 * theta1_dot;
        let t63512 = sin_beta * t98726;
        let t32428 = sin_gamma * t96925;
        let t3116 = t86338 * t1861 * theta1_dot;
        let t99164 = t7266 * t82961;
        let t63295 = cos_theta1 * t88597;
        let t53564 = t40237 * t69604;
        let t35997 = t86338 * t6242;
        let mut mass = zeros::<Real, 6, 6>();
        mass[(0, 0)] = ((d * (t22409 + t73860 * t65702)
            + t97978 * (t97978 + t51073 * lit::<Real>(2.0))
            + p53874 * cos_gamma * cos_gamma) * p13010
            + cos_beta * (l_B * (t73860 * lit::<Real>(4.0) * m_J + t25177) + t42707)
            + cos_gamma * cos_gamma * p41375 + p97286) * lit::<Real>(0.25);
        mass[(0, 1)] = t84401 * t20121;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = t84401 * t52240;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = t73860 * sin_theta1 * t30478;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = cos_theta1 * t69687 * t57439;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(0, 5)] = -sin_theta1 * t86338 * t1265;
        mass[(5, 0)] = mass[(0, 5)];
        mass[(1, 1)] = p1783;
        mass[(1, 2)] = l_J * (m_J * t54728 + t54728 * p4832) * p49447;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -m * t88704;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = t97978 * t84401;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(1, 5)] = -t86338 * t95712;
        mass[(5, 1)] = mass[(1, 5)];
        mass[(2, 2)] = p85734;
        mass[(2, 3)] = -m * t30306;
        mass[(3, 2)] = mass[(2, 3)];
        mass[(2, 4)] = t51073 * t84401;
        mass[(4, 2)] = mass[(2, 4)];
        mass[(2, 5)] = -t86338 * t65322;
        mass[(5, 2)] = mass[(2, 5)];
        mass[(3, 3)] = m;
        mass[(4, 4)] = t7266;
        mass[(5, 5)] = m * t40237;
        let mut coriolis_force = zeros::<Real, 6, 1>();
        coriolis_force[0] = m * t39026 * d_dot * t82961 + t7266 * t90947 * t92649
            + t7774 * theta2_dot * t88597 + cos_beta * t19804 + cos_gamma * t29033
            + t30478 * t44401 * t94480 - beta_dot * t19148 * t41315
            - gamma_dot * t19148 * t99824 - t1265 * t89312 * t26442
            - t84401 * theta1_dot * t57439 * theta1_dot - t94480 * t29393
            - t84401 * theta2_dot * t73860 * theta2_dot;
        coriolis_force[1] = t41315 * t36518 + t20121 * t10544 + t20121 * t28561
            + p49447 * t58983 * t26395 + t97978 * t10042 + t97978 * t4283
            + t88704 * t29627 - t20121 * t46537 - t95712 * t16163 - t97978 * t52040;
        coriolis_force[2] = t99824 * t36518 + t52240 * t10544 + t52240 * t28561
            + t51073 * t10042 + t51073 * t4283 + t30306 * t29627 - t52240 * t46537
            - l_J * t9577 * t26395 * lit::<Real>(0.5) - t65322 * t16163
            - t51073 * t52040;
        coriolis_force[3] = t92649 * t27959
            + m * t9577 * (sin_beta * t5962 - cos_beta * sin_theta2)
            + m * t58983 * (sin_gamma * t5962 - cos_gamma * sin_theta2) - t29627
            - t39026 * alpha_dot * m * alpha_dot - t35171 * t63512 - t35171 * t32428
            - sin_theta2 * t28561 - theta1_dot * t3116;
        coriolis_force[4] = t72149 * d_dot * t88597 + cos_theta1 * theta2_dot * t99164
            + t44401 * t3116 - sin_theta1 * t7266 * alpha_dot * cos_theta1 * alpha_dot
            - t63512 * t63295 - t32428 * t63295 - sin_beta * t19804 - sin_gamma * t29033
            - t65702 * theta2_dot * t53564;
        coriolis_force[5] = t63512 * t35997 + t32428 * t35997 + t44401 * t27959
            + sin_theta2 * theta1_dot * t53564 - t69687 * alpha_dot * alpha_dot * t7774
            - t86338 * d_dot * t92649 - t90947 * t99164
            - t86338 * t9577 * (sin_beta * t72149 + cos_theta2 * cos_beta)
            - t86338 * t58983 * (sin_gamma * t72149 + cos_theta2 * cos_gamma);
        let mut gravity = zeros::<Real, 6, 1>();
        gravity[1] = t97978 * p39332 * p58939;
        gravity[2] = t51073 * p58939 * p97159;
        gravity[3] = -cos_theta1 * t30478 * g;
        gravity[4] = t84401 * g;
        gravity[5] = t86338 * t72149 * g;
        ::crane_models::runtime::MassCoriolisForceGravity {
            mass_matrix: mass,
            coriolis_force: coriolis_force,
            gravity_vector: gravity,
        }
    }

    fn gravity_jacobian<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 6>,
    ) -> SMatrix<Real, 6, 6> {
        let beta = q[1];
        let gamma = q[2];
        let d = q[3];
        let theta1 = q[4];
        let theta2 = q[5];
        let l_B = params.l_B;
        let l_J = params.l_J;
        let p39332 = params.p39332;
        let p58939 = params.p58939;
        let p97159 = params.p97159;
        let p82339 = params.p82339;
        let sin_beta = beta.simd_sin();
        let sin_gamma = gamma.simd_sin();
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t77886 = sin_theta1 * p82339;
        let t70667 = p82339 * cos_theta1;
        let t39625 = cos_theta2 * t70667 * d;
        let mut stiffness = zeros::<Real, 6, 6>();
        stiffness[(1, 1)] = -p39332 * l_B * sin_beta * p58939;
        stiffness[(2, 2)] = -p58939 * p97159 * l_J * sin_gamma;
        stiffness[(3, 4)] = cos_theta2 * t77886;
        stiffness[(4, 3)] = stiffness[(3, 4)];
        stiffness[(3, 5)] = sin_theta2 * t70667;
        stiffness[(5, 3)] = stiffness[(3, 5)];
        stiffness[(4, 4)] = t39625;
        stiffness[(4, 5)] = -t77886 * sin_theta2 * d;
        stiffness[(5, 4)] = stiffness[(4, 5)];
        stiffness[(5, 5)] = t39625;
        stiffness
    }

    fn kinetic_energy<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 6>,
        qd: &SVector<Real, 6>,
    ) -> Real {
        let beta = q[1];
        let gamma = q[2];
        let d = q[3];
        let theta1 = q[4];
        let theta2 = q[5];
        let alpha_dot = qd[0];
        let beta_dot = qd[1];
        let gamma_dot = qd[2];
        let d_dot = qd[3];
        let theta1_dot = qd[4];
        let theta2_dot = qd[5];
        let m_B = params.m_B;
        let m = params.m;
        let l_B = params.l_B;
        let l_J = params.l_J;
        let I_B = params.I_B;
        let I_Bz = params.I_Bz;
        let p41375 = params.p41375;
        let p97286 = params.p97286;
        let p4327 = params.p4327;
        let p42303 = params.p42303;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t97978 = l_B * cos_beta;
        let (sin_gamma, cos_gamma) = gamma.simd_sin_cos();
        let t51073 = l_J * cos_gamma;
        let t73860 = t97978 + t51073;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t82051 = lit::<Real>(2.0) * sin_theta1;
        let t17228 = cos_theta2 * cos_theta1;
        let t98726 = l_B * beta_dot;
        let t96925 = l_J * gamma_dot;
        let t50785 = sin_theta2 * cos_theta1;
        let t77228 = lit::<Real>(2.0) * t96925;
        let t6192 = cos_theta2 * theta1_dot;
        let t54728 = sin_beta * sin_gamma + cos_beta * cos_gamma;
        let t44401 = lit::<Real>(2.0) * d_dot;
        let t51509 = t82051 * cos_theta2 * d_dot;
        ((d
            * (alpha_dot
                * (sin_theta2 * lit::<Real>(2.0)
                    * (alpha_dot * t73860 - t73860 * sin_theta1 * theta2_dot)
                    + d * (alpha_dot - theta2_dot * t82051)
                    - cos_theta2
                        * (cos_theta1
                            * (d * alpha_dot * t17228
                                - lit::<Real>(2.0) * (t97978 + t51073 + d * sin_theta2)
                                    * theta1_dot)
                            - t82051 * (sin_beta * t98726 + sin_gamma * t96925)))
                + theta2_dot
                    * (d * theta2_dot
                        - lit::<Real>(2.0) * t98726
                            * (cos_theta2 * sin_beta - cos_beta * t50785)
                        - (cos_theta2 * sin_gamma - cos_gamma * t50785) * t77228)
                + t6192
                    * (t82051 * (cos_beta * t98726 + cos_gamma * t96925) + d * t6192))
            + l_B
                * (beta_dot
                    * (t98726 + t77228 * t54728
                        - (sin_theta2 * sin_beta + cos_beta * t17228) * t44401)
                    + alpha_dot * cos_beta
                        * (alpha_dot * (t97978 + lit::<Real>(2.0) * t51073) + t51509))
            + l_J
                * (gamma_dot
                    * (t96925 - t44401 * (sin_theta2 * sin_gamma + cos_gamma * t17228))
                    + alpha_dot * cos_gamma * (t51509 + alpha_dot * t51073))
            + d_dot * d_dot) * lit::<Real>(4.0) * m
            + alpha_dot * alpha_dot
                * (cos_beta
                    * (l_B * (t73860 * p4327 + l_B * cos_beta * m_B)
                        + cos_beta * lit::<Real>(4.0) * I_Bz)
                    + cos_gamma * cos_gamma * p41375 + p97286)
            + beta_dot
                * (l_B * (p4327 * (t98726 + t96925 * t54728) + t98726 * m_B)
                    + beta_dot * lit::<Real>(4.0) * I_B)
            + p42303 * gamma_dot * gamma_dot) * lit::<Real>(0.125)
    }

    fn potential_energy<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 6>,
    ) -> Real {
        let beta = q[1];
        let gamma = q[2];
        let d = q[3];
        let theta1 = q[4];
        let theta2 = q[5];
        let m_B = params.m_B;
        let m_J = params.m_J;
        let m = params.m;
        let l_B = params.l_B;
        let l_J = params.l_J;
        let g = params.g;
        let p86610 = params.p86610;
        let cos_theta1 = theta1.simd_cos();
        let cos_theta2 = theta2.simd_cos();
        let sin_beta = beta.simd_sin();
        let t20121 = l_B * sin_beta;
        let sin_gamma = gamma.simd_sin();
        let t52240 = l_J * sin_gamma;
        -((d * cos_theta1 * cos_theta2 - t20121 - t52240) * lit::<Real>(2.0) * m + p86610
            - (t52240 + t20121 * lit::<Real>(2.0)) * m_J - t20121 * m_B) * g
            * lit::<Real>(0.5)
    }

    fn inverse_dynamics<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 6>,
        qd: &SVector<Real, 6>,
        qdd: &SVector<Real, 6>,
    ) -> SVector<Real, 6> {
        let beta = q[1];
        let gamma = q[2];
        let d = q[3];
        let theta1 = q[4];
        let theta2 = q[5];
        let alpha_dot = qd[0];
        let beta_dot = qd[1];
        let gamma_dot = qd[2];
        let d_dot = qd[3];
        let theta1_dot = qd[4];
        let theta2_dot = qd[5];
        let alpha_ddot = qdd[0];
        let beta_ddot = qdd[1];
        let gamma_ddot = qdd[2];
        let d_ddot = qdd[3];
        let theta1_ddot = qdd[4];
        let theta2_ddot = qdd[5];
        let m_B = params.m_B;
        let m_J = params.m_J;
        let m = params.m;
        let l_B = params.l_B;
        let l_J = params.l_J;
        let I_tot = params.I_tot;
        let I_B = params.I_B;
        let I_J = params.I_J;
        let I_Bz = params.I_Bz;
        let I_Jz = params.I_Jz;
        let g = params.g;
        let p41375 = params.p41375;
        let p13010 = params.p13010;
        let p48434 = params.p48434;
        let p86942 = params.p86942;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t88670 = beta_dot * sin_beta;
        let t24461 = l_B * t88670;
        let (sin_gamma, cos_gamma) = gamma.simd_sin_cos();
        let t48504 = gamma_dot * sin_gamma;
        let t17127 = l_J * t48504;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t33009 = t24461 + t17127 - sin_theta2 * d_dot;
        let t14841 = alpha_dot * lit::<Real>(2.0);
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t5962 = cos_theta1 * cos_theta2;
        let t63830 = theta1_dot * t5962;
        let t51820 = sin_theta2 * theta2_dot;
        let t23089 = d_dot * lit::<Real>(2.0);
        let t97978 = l_B * cos_beta;
        let t51073 = l_J * cos_gamma;
        let t16811 = cos_theta2 * sin_theta1;
        let t3548 = d_ddot * t16811;
        let t2176 = t48504 * t14841;
        let t52372 = alpha_dot - sin_theta1 * theta2_dot;
        let t64763 = t5962 * d;
        let t42868 = t97978 + t51073 + sin_theta2 * d;
        let t17541 = beta_dot * beta_dot;
        let t36813 = theta2_dot * theta2_dot;
        let t95514 = sin_beta * beta_ddot;
        let t74261 = gamma_dot * gamma_dot;
        let t11498 = sin_gamma * gamma_ddot;
        let t71017 = lit::<Real>(2.0) * theta2_dot;
        let t73860 = t97978 + t51073;
        let t95687 = alpha_dot * t5962;
        let t51192 = lit::<Real>(2.0) * theta1_dot;
        let t88199 = cos_theta1 * theta2_dot * t51192 + sin_theta1 * theta2_ddot;
        let t41053 = t88199 - lit::<Real>(2.0) * alpha_ddot;
        let t74646 = t88670 * t14841;
        let t56239 = alpha_ddot * t73860;
        let t69729 = t74646 - cos_beta * alpha_ddot;
        let t13716 = l_J * (t11498 + cos_gamma * t74261);
        let t89858 = alpha_dot - sin_theta1 * t71017;
        let t3140 = sin_theta1 * alpha_ddot - theta2_ddot;
        let t78819 = alpha_dot * t73860;
        let t44981 = cos_theta2 * t23089;
        let t57436 = d
            * (alpha_dot * (sin_theta2 * t89858 + t5962 * t51192) + cos_theta2 * t3140
                + sin_theta2 * t36813) + alpha_dot * (t78819 + t23089 * t16811)
            - (theta2_dot * t44981 + sin_theta2 * d_ddot);
        let t92702 = sin_gamma * t74261 - cos_gamma * gamma_ddot;
        let t75596 = l_J * t92702 - g;
        let t16939 = t51820 * t51192 - cos_theta2 * theta1_ddot;
        let t3511 = theta1_dot * theta1_dot;
        let t43765 = t5962 * d_ddot
            + d
                * (sin_theta1 * t16939
                    - cos_theta1
                        * (cos_theta2 * (t36813 + t3511) + sin_theta2 * theta2_ddot))
            - t23089 * (theta1_dot * t16811 + cos_theta1 * t51820);
        let t47757 = alpha_dot * alpha_dot;
        let t42702 = t11498 + cos_gamma * (t74261 + t47757);
        let t41442 = cos_beta * sin_beta;
        let t2701 = l_B * (beta_ddot + t47757 * t41442);
        let t41176 = l_B * (t95514 + cos_beta * t17541);
        let t21433 = l_B * (sin_beta * t17541 - cos_beta * beta_ddot);
        let t34082 = t17541 + t47757;
        let t17584 = sin_gamma * cos_gamma;
        let t94929 = t75596 + t21433;
        let t33001 = cos_theta2 * d;
        let t5089 = sin_theta1 * (t14841 * (t24461 + t17127) - t56239) + t3511 * t33001;
        let t28567 = alpha_dot * sin_theta1;
        let mut tau = zeros::<Real, 6, 1>();
        tau[0] = -((l_B
            * (cos_beta
                * (t33009 * t14841 - (t63830 - sin_theta1 * t51820) * t23089
                    - alpha_ddot * (t97978 + lit::<Real>(2.0) * t51073) - t3548)
                + t88670 * t14841 * t51073)
            + t51073
                * (l_J * (t2176 - alpha_ddot * cos_gamma) - t3548
                    - t23089 * (t63830 + sin_theta2 * t52372))
            - d
                * (cos_theta2
                    * (sin_theta1
                        * (theta1_dot * (t14841 * t64763 - theta1_dot * t42868)
                            + l_B * (cos_beta * (t17541 - t36813) + t95514)
                            + l_J * (cos_gamma * (t74261 - t36813) + t11498))
                        + cos_theta1
                            * (d
                                * ((sin_theta2 * alpha_dot * cos_theta1
                                    + theta1_dot * cos_theta2) * t71017
                                    + sin_theta2 * theta1_ddot - t5962 * alpha_ddot)
                                + theta1_ddot * t73860
                                - t23089 * (t95687 - sin_theta2 * theta1_dot))
                        + t14841 * theta2_dot * t73860) + t23089 * t52372
                    - sin_theta2
                        * (l_B * (cos_beta * t41053 + t74646)
                            + l_J * (t2176 + cos_gamma * t41053))
                    - d * (t88199 - alpha_ddot))) * p13010
            + cos_beta
                * (l_B
                    * (lit::<Real>(4.0)
                        * (alpha_dot * (t17127 + t88670 * p48434) - t56239) * m_J
                        + l_B * t69729 * m_B) + lit::<Real>(4.0) * t69729 * I_Bz)
            + cos_gamma
                * (t14841 * (t48504 * p41375 + t88670 * l_J * p48434 * m_J)
                    - alpha_ddot * cos_gamma * p41375)
            - alpha_ddot * lit::<Real>(4.0) * I_tot) * lit::<Real>(0.25);
        tau[1] = lit::<Real>(0.25)
            * (l_B
                * (p13010
                    * (sin_beta * (t13716 + t57436) + l_B * beta_ddot
                        - cos_beta * (t75596 + t43765))
                    + lit::<Real>(2.0) * m_J
                        * (l_J * (sin_beta * t42702 - cos_beta * t92702)
                            + lit::<Real>(2.0) * (t2701 + cos_beta * g))
                    + m_B * (t2701 + cos_beta * p86942))
                + lit::<Real>(4.0) * (I_Bz * t47757 * t41442 + beta_ddot * I_B));
        tau[2] = lit::<Real>(0.25)
            * (l_J
                * (p13010
                    * (sin_gamma * (t57436 + t41176) + l_J * gamma_ddot
                        - cos_gamma * (t43765 + t21433 - g))
                    + m_J
                        * (p48434
                            * (cos_beta * (sin_gamma * t34082 + cos_gamma * beta_ddot)
                                - sin_beta * (cos_gamma * t17541 - sin_gamma * beta_ddot))
                            + l_J * (gamma_ddot + t47757 * t17584) + cos_gamma * p86942))
                + lit::<Real>(4.0) * (t47757 * t17584 * I_Jz + gamma_ddot * I_J));
        tau[3] = -m
            * (cos_theta2
                * (cos_theta1 * (alpha_dot * d * (sin_theta2 * t51192 - t95687) - t94929)
                    + t5089)
                + sin_theta2 * (l_B * (t95514 + cos_beta * t34082) + l_J * t42702)
                + d * (t36813 + alpha_dot * t89858) - d_ddot);
        tau[4] = -m * t33001
            * (sin_theta1 * t94929 + d * t16939
                - cos_theta1
                    * (alpha_ddot * t42868
                        - alpha_dot
                            * (t33009 * lit::<Real>(2.0) + t33001 * (t28567 - t71017)))
                - theta1_dot * t44981);
        tau[5] = -d * m
            * (sin_theta2 * (cos_theta1 * (t94929 + t64763 * t47757) - t5089)
                + cos_theta2 * (t13716 + t41176 + alpha_dot * (t78819 + t64763 * t51192))
                + d * t3140 + t23089 * (t28567 - theta2_dot));
        tau
    }

    fn inverse_dynamics_derivatives<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 6>,
        qd: &SVector<Real, 6>,
        qdd: &SVector<Real, 6>,
    ) -> ::crane_models::runtime::StateJacobians<Real, 6> {
        let beta = q[1];
        let gamma = q[2];
        let d = q[3];
        let theta1 = q[4];
        let theta2 = q[5];
        let alpha_dot = qd[0];
        let beta_dot = qd[1];
        let gamma_dot = qd[2];
        let d_dot = qd[3];
        let theta1_dot = qd[4];
        let theta2_dot = qd[5];
        let alpha_ddot = qdd[0];
        let beta_ddot = qdd[1];
        let gamma_ddot = qdd[2];
        let d_ddot = qdd[3];
        let theta1_ddot = qdd[4];
        let theta2_ddot = qdd[5];
        let m_B = params.m_B;
        let m_J = params.m_J;
        let m = params.m;
        let l_B = params.l_B;
        let l_J = params.l_J;
        let I_Bz = params.I_Bz;
        let I_Jz = params.I_Jz;
        let g = params.g;
        let p97159 = params.p97159;
        let p55015 = params.p55015;
        let p27247 = params.p27247;
        let p4832 = params.p4832;
        let p13010 = params.p13010;
        let p48434 = params.p48434;
        let p86942 = params.p86942;
        let p90341 = params.p90341;
        let p19315 = params.p19315;
        let p38683 = params.p38683;
        let p88033 = params.p88033;
        let p7784 = params.p7784;
        let p87647 = params.p87647;
        let p26327 = params.p26327;
        let t17541 = beta_dot * beta_dot;
        let t3511 = theta1_dot * theta1_dot;
        let t36813 = theta2_dot * theta2_dot;
        let t18479 = t3511 + t36813;
        let t70649 = t17541 - t18479;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t14841 = alpha_dot * lit::<Real>(2.0);
        let t51204 = theta2_dot * t14841 + cos_theta1 * theta1_ddot;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t86012 = theta1_dot * lit::<Real>(2.0);
        let t7926 = theta2_dot * t86012;
        let t33583 = sin_theta1 * theta2_ddot;
        let t8171 = cos_theta1 * t7926 + t33583;
        let t78513 = lit::<Real>(2.0) * alpha_ddot;
        let t13499 = t8171 - t78513;
        let t57082 = t13499 * sin_theta2;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t65697 = alpha_ddot * cos_beta;
        let t96663 = theta2_dot * sin_theta1;
        let t67620 = alpha_dot - t96663;
        let t5962 = cos_theta1 * cos_theta2;
        let t63830 = theta1_dot * t5962;
        let t7676 = sin_theta2 * t67620 + t63830;
        let t44401 = lit::<Real>(2.0) * d_dot;
        let t71431 = sin_theta1 * cos_theta2;
        let t51455 = d_ddot * t71431;
        let t51515 = t7676 * t44401 + t51455;
        let (sin_gamma, cos_gamma) = gamma.simd_sin_cos();
        let t48857 = alpha_dot * sin_gamma;
        let t75222 = sin_theta2 * d;
        let t14234 = p48434 * cos_beta;
        let t10497 = cos_gamma * l_J;
        let t33001 = cos_theta2 * d;
        let t27232 = sin_theta1 * t33001;
        let t69593 = t14234 + t10497;
        let t98328 = t69593 * p90341;
        let t16026 = l_B * cos_beta * m_B;
        let t4701 = t98328 + t16026;
        let t26439 = lit::<Real>(1.0) - lit::<Real>(2.0) * cos_beta * cos_beta;
        let t48504 = gamma_dot * sin_gamma;
        let t74743 = alpha_dot * t26439;
        let t74261 = gamma_dot * gamma_dot;
        let t57355 = t74261 - t18479;
        let t88670 = beta_dot * sin_beta;
        let t97978 = l_B * cos_beta;
        let t69176 = lit::<Real>(2.0) * t10497;
        let t38735 = lit::<Real>(1.0) - lit::<Real>(2.0) * cos_gamma * cos_gamma;
        let t45101 = alpha_ddot * sin_gamma;
        let t56575 = alpha_dot * t38735;
        let t28107 = alpha_dot * lit::<Real>(4.0);
        let t51485 = cos_theta1 * t33001;
        let t38849 = t10497 + t97978;
        let t41154 = lit::<Real>(2.0) * t75222 + t38849;
        let t95514 = sin_beta * beta_ddot;
        let t11498 = sin_gamma * gamma_ddot;
        let t72149 = cos_theta1 * sin_theta2;
        let t9424 = alpha_dot * t72149 + theta1_dot * cos_theta2;
        let t46073 = theta2_dot * lit::<Real>(2.0);
        let t69595 = theta1_ddot * sin_theta2;
        let t36555 = alpha_ddot * t5962;
        let t29924 = theta1_ddot * t38849;
        let t95687 = alpha_dot * t5962;
        let t87113 = theta1_dot * sin_theta2;
        let t2257 = t95687 - t87113;
        let t49609 = theta2_dot * t38849;
        let t14949 = t14841 * t49609;
        let t27924 = t14841 * t88670;
        let t66318 = t14841 * t48504;
        let t82932 = sin_theta1 * sin_theta2;
        let t81384 = t63830 - theta2_dot * t82932;
        let t26451 = d_dot * t71431;
        let t89025 = l_B * (t95514 + t70649 * cos_beta)
            + l_J * (t11498 + cos_gamma * t57355);
        let t90676 = t75222 + t38849;
        let t82070 = theta2_dot * t33001;
        let t9734 = sin_theta2 * d_dot;
        let t16201 = d + sin_theta2 * t38849;
        let t2480 = theta1_dot * sin_theta1;
        let t49496 = cos_theta1 * d_dot;
        let t55845 = d_ddot * t38849;
        let t84238 = theta1_dot * t38849;
        let t30261 = theta1_dot * t51485;
        let t68446 = cos_theta1 * alpha_ddot;
        let t73454 = t14841 * cos_theta1;
        let t98472 = d_dot * t73454;
        let t38029 = lit::<Real>(2.0) * cos_theta2;
        let t96002 = theta1_ddot + theta2_dot * t73454;
        let t4976 = t33583 - t78513;
        let t7019 = t3511 * lit::<Real>(2.0);
        let t54441 = alpha_dot * t38849;
        let t92161 = sin_theta1 * t49609;
        let t75584 = t44401 * t71431;
        let t13716 = l_J * (t11498 + cos_gamma * t74261);
        let t31770 = alpha_dot - sin_theta1 * t46073;
        let t22607 = sin_theta1 * alpha_ddot;
        let t22089 = t22607 - theta2_ddot;
        let t5972 = alpha_dot * (sin_theta2 * t31770 + t86012 * t5962)
            + cos_theta2 * t22089 + t36813 * sin_theta2;
        let t3313 = sin_theta2 * d_ddot - (d * t5972 - theta2_dot * cos_theta2 * t44401);
        let t92702 = sin_gamma * t74261 - cos_gamma * gamma_ddot;
        let t75596 = l_J * t92702 - g;
        let t31826 = theta2_dot * t72149 + theta1_dot * t71431;
        let t7626 = t7926 * sin_theta2 - theta1_ddot * cos_theta2;
        let t97406 = t18479 * cos_theta2 + theta2_ddot * sin_theta2;
        let t68380 = sin_theta1 * t7626 - cos_theta1 * t97406;
        let t88668 = t44401 * t31826 - (t5962 * d_ddot + d * t68380);
        let t47757 = alpha_dot * alpha_dot;
        let t11387 = l_B * alpha_dot * t74743;
        let t91416 = t74261 + t47757;
        let t48837 = t11498 + cos_gamma * t91416;
        let t84556 = alpha_dot * alpha_dot * p97159;
        let t53365 = cos_gamma * p97159;
        let t15426 = sin_gamma * p97159;
        let t99006 = sin_theta1 * t97406 + cos_theta1 * t7626;
        let t67416 = t14841 * t31826 - t36555;
        let t51882 = alpha_dot * sin_beta;
        let t71778 = cos_beta * t81384 + t5962 * t51882;
        let t16684 = sin_theta2 * t22089
            - alpha_dot * (cos_theta2 * t31770 - t86012 * t72149) - t36813 * cos_theta2;
        let t96175 = cos_theta1 * (t18479 * sin_theta2 - cos_theta2 * theta2_ddot)
            + sin_theta1 * (t69595 + cos_theta2 * t7926);
        let t63795 = sin_theta1 * alpha_dot;
        let t97026 = t63795 - theta2_dot;
        let t43515 = sin_beta * t97026 + cos_beta * t2480;
        let t97933 = theta2_dot * cos_beta;
        let t51572 = sin_theta2 * t43515 - t5962 * t97933;
        let t12494 = cos_theta2 * sin_beta - cos_beta * t72149;
        let t57764 = l_B * (t95514 + t17541 * cos_beta);
        let t74115 = l_B * (t17541 * sin_beta - cos_beta * beta_ddot);
        let t34082 = t17541 + t47757;
        let t32011 = cos_gamma * t81384 + t5962 * t48857;
        let t98199 = sin_gamma * t97026 + cos_gamma * t2480;
        let t5292 = theta2_dot * cos_gamma;
        let t49635 = sin_theta2 * t98199 - t5962 * t5292;
        let t90380 = cos_theta2 * sin_gamma - cos_gamma * t72149;
        let t51921 = sin_theta1 * t14841;
        let t95636 = beta_dot * (t51921 - beta_dot * cos_theta1);
        let t19690 = t22607 - cos_theta1 * beta_ddot;
        let t96996 = gamma_dot * (t51921 - cos_theta1 * gamma_dot);
        let t91555 = t22607 - cos_theta1 * gamma_ddot;
        let t77751 = cos_theta1 * cos_theta1;
        let t1861 = cos_theta2 * cos_theta2;
        let t72633 = alpha_dot * (lit::<Real>(1.0) - t77751 * t1861);
        let t12473 = theta1_dot * sin_theta2 * t5962;
        let t95551 = t14841 * d;
        let t10104 = t75596 + t74115;
        let t17127 = l_J * t48504;
        let t59968 = l_B * t88670 + t17127;
        let t89885 = alpha_ddot * t38849;
        let t90837 = t14841 * t59968 - t89885;
        let t98925 = cos_theta1 * t90837;
        let t22000 = d * t73454;
        let t37933 = t10104 + lit::<Real>(2.0) * t51485 * t47757;
        let t56567 = cos_theta1 * t37933;
        let t12613 = sin_theta1 * t90837 + t33001 * t7019;
        let t50561 = sin_theta2 * (t56567 - t12613)
            + cos_theta2
                * (t13716 + t57764 + alpha_dot * (t54441 + lit::<Real>(4.0) * t30261));
        let t25939 = beta_dot * sin_theta1;
        let t60929 = beta_dot * cos_beta;
        let t14938 = sin_theta1 * gamma_dot;
        let t1154 = t9734 - t59968;
        let t36289 = lit::<Real>(2.0) * t1861;
        let t11075 = lit::<Real>(1.0) - t36289;
        let t70802 = sin_theta1 * t37933;
        let t86338 = d * m;
        let t50591 = t38849 + t75222 * t77751;
        let t53069 = sin_theta2 * t59968;
        let t95010 = cos_beta * p19315;
        let t93541 = t69593 * m_J;
        let t92914 = cos_gamma * p38683;
        let t92896 = t90676 * p13010;
        let t19994 = t98328 + t16026 + t92896;
        let t50850 = t27232 * p13010;
        let t50444 = theta1_dot * t90676;
        let t35137 = d_dot * t38849;
        let t35249 = alpha_dot * t50591;
        let t52718 = cos_gamma * sin_beta - cos_beta * sin_gamma;
        let t83298 = p88033 * (m_J * t52718 + p4832 * t52718);
        let t55267 = t33001 * p4832;
        let t28397 = t9424 * t55267;
        let t75120 = d * p4832;
        let t34652 = t97026 * t75120;
        let t83848 = alpha_dot * cos_theta1;
        let t54406 = cos_theta2 * p4832 * t2257 * d * d;
        let mut dtau_dq = zeros::<Real, 6, 6>();
        dtau_dq[(0, 1)] = -(l_B
            * (((((t70649 * sin_theta1 + t51204) * cos_theta2 - t57082) * d
                + p48434 * t65697 + t51515
                - lit::<Real>(2.0) * (gamma_dot * t48857 - alpha_ddot * cos_gamma) * l_J)
                * sin_beta
                + beta_dot * t14841 * (cos_beta * (t75222 + t14234 + t10497) - l_B)
                - cos_beta * beta_ddot * t27232) * p4832 + alpha_ddot * sin_beta * t4701
                - alpha_dot
                    * (beta_dot
                        * (l_B * (m_B * t26439 + t26439 * m_J * lit::<Real>(4.0))
                            - cos_beta * t10497 * p90341)
                        + l_J * sin_beta * p90341 * t48504))
            - (beta_dot * t74743 - t65697 * sin_beta) * p19315) * lit::<Real>(0.5);
        dtau_dq[(0, 2)] = -lit::<Real>(0.5)
            * (l_J
                * (p4832
                    * (sin_gamma
                        * (t51515
                            + d * (cos_theta2 * (t51204 + sin_theta1 * t57355) - t57082)
                            + t78513 * t10497 - p48434 * (alpha_dot * t88670 - t65697))
                        + t14841 * gamma_dot
                            * (cos_gamma * (t75222 + t97978 + t69176) - l_J)
                        - cos_gamma * t27232 * gamma_ddot)
                    - m_J
                        * (alpha_dot
                            * (p48434 * sin_gamma * t88670
                                - gamma_dot
                                    * (p48434 * cos_beta * cos_gamma - l_J * t38735))
                            - t69593 * t45101))
                - (gamma_dot * t56575 - cos_gamma * t45101) * p38683);
        dtau_dq[(0, 3)] = m
            * (cos_theta2
                * (sin_theta1
                    * (theta1_dot * (t28107 * t51485 - theta1_dot * t41154)
                        + l_B * (cos_beta * (t17541 - t36813) + t95514)
                        + l_J * (cos_gamma * (t74261 - t36813) + t11498))
                    + cos_theta1
                        * (lit::<Real>(2.0) * d * (t9424 * t46073 + t69595 - t36555)
                            + t29924 - t44401 * t2257) + t14949)
                - sin_theta2
                    * (l_B * (t13499 * cos_beta + t27924)
                        + l_J * (t13499 * cos_gamma + t66318))
                - lit::<Real>(2.0) * (d * (t8171 - alpha_ddot) - t67620 * d_dot));
        dtau_dq[(0, 4)] = m
            * (d
                * (cos_theta2
                    * (cos_theta1
                        * (d * (t28107 * t81384 + t78513 * t71431 - t3511 * sin_theta2)
                            + t28107 * t26451 + t89025)
                        - sin_theta1 * (theta1_ddot * t90676 + t86012 * (t82070 + t9734))
                        - theta1_dot * t14841 * t33001)
                    + t46073 * (t16201 * t2480 - t49496)
                    - cos_theta1 * theta2_ddot * t16201) + t5962 * t55845
                - t44401 * (t71431 * t84238 + t72149 * t49609));
        dtau_dq[(0, 5)] = -m
            * (d
                * (sin_theta2
                    * (t14949 + sin_theta1 * (t89025 + t28107 * t30261)
                        + cos_theta1
                            * (t29924 + (d * (t7926 - t68446) - t98472) * t38029))
                    + d * (cos_theta1 * t96002 - t3511 * sin_theta1)
                    + theta1_dot * cos_theta1 * t44401
                    - cos_theta2
                        * (lit::<Real>(2.0) * cos_theta1
                            * (theta1_dot * (cos_theta2 * t44401 - t49609)
                                + t33001 * t96002) - l_B * (t27924 + cos_beta * t4976)
                            - l_J * (t66318 + cos_gamma * t4976) - t27232 * t7019))
                + t82932 * t55845
                - t44401 * (cos_theta2 * (t54441 - t92161) - t72149 * t84238));
        dtau_dq[(1, 1)] = (l_B
            * ((cos_beta * (alpha_dot * (alpha_dot * t69593 + t75584) + t13716 - t3313)
                + sin_beta * (t75596 - t88668) - l_B * t47757) * p13010
                - p90341
                    * (lit::<Real>(2.0) * (t11387 + sin_beta * g)
                        - l_J * (cos_beta * t48837 + sin_beta * t92702))
                - m_B * (t11387 + sin_beta * p86942)) - t26439 * p19315 * t47757)
            * lit::<Real>(0.25);
        dtau_dq[(1, 2)] = -(sin_beta
            * (sin_gamma * (t84556 + t74261 * p97159) - gamma_ddot * t53365)
            + cos_beta * (gamma_dot * gamma_dot * t53365 + gamma_ddot * t15426)) * p7784;
        dtau_dq[(1, 3)] = (sin_beta * t5972 - cos_beta * t68380) * p55015;
        dtau_dq[(1, 4)] = -p55015
            * (d * (cos_beta * t99006 + sin_beta * t67416) - t44401 * t71778
                - cos_beta * t51455);
        dtau_dq[(1, 5)] = -p55015
            * (d * (sin_beta * t16684 + cos_beta * t96175) + t44401 * t51572
                + d_ddot * t12494);
        dtau_dq[(2, 1)] = -p7784
            * (sin_beta * (sin_gamma * (t84556 + t17541 * p97159) + beta_ddot * t53365)
                + cos_beta * (beta_dot * beta_dot * t53365 - beta_ddot * t15426));
        dtau_dq[(2, 2)] = lit::<Real>(0.25)
            * (l_J
                * (p13010
                    * (cos_gamma
                        * (alpha_dot * (t75584 + alpha_dot * (t97978 + t69176)) + t57764
                            - t3313) + sin_gamma * (t74115 - g - t88668) - l_J * t47757)
                    + m_J
                        * (p48434
                            * (cos_beta * (cos_gamma * t34082 - sin_gamma * beta_ddot)
                                + sin_beta * (cos_gamma * beta_ddot + t17541 * sin_gamma))
                            - alpha_dot * l_J * t56575 - sin_gamma * p86942))
                - t38735 * p38683 * t47757);
        dtau_dq[(2, 3)] = (sin_gamma * t5972 - cos_gamma * t68380) * p27247;
        dtau_dq[(2, 4)] = -p27247
            * (d * (cos_gamma * t99006 + sin_gamma * t67416) - t44401 * t32011
                - t51455 * cos_gamma);
        dtau_dq[(2, 5)] = -p27247
            * (d * (sin_gamma * t16684 + cos_gamma * t96175) + t44401 * t49635
                + d_ddot * t90380);
        dtau_dq[(3, 1)] = -p55015
            * (cos_beta * (cos_theta2 * t95636 + sin_theta2 * beta_ddot)
                - sin_beta * (sin_theta2 * t34082 - cos_theta2 * t19690));
        dtau_dq[(3, 2)] = -p27247
            * (cos_gamma * (cos_theta2 * t96996 + sin_theta2 * gamma_ddot)
                - sin_gamma * (sin_theta2 * t91416 - cos_theta2 * t91555));
        dtau_dq[(3, 3)] = -m
            * (t36813 + alpha_dot * (t72633 + lit::<Real>(2.0) * (t12473 - t96663))
                + t3511 * t1861);
        dtau_dq[(3, 4)] = m
            * (cos_theta2 * (sin_theta1 * ((t87113 - t95687) * t95551 - t10104) - t98925)
                + theta2_dot * t22000);
        dtau_dq[(3, 5)] = m * (theta1_dot * t22000 - t50561);
        dtau_dq[(4, 1)] = -t33001 * p55015
            * ((t73454 + t25939) * t60929
                + sin_beta * (t68446 + sin_theta1 * beta_ddot));
        dtau_dq[(4, 2)] = -t33001 * p27247
            * (gamma_dot * cos_gamma * (t73454 + t14938)
                + sin_gamma * (t68446 + sin_theta1 * gamma_ddot));
        dtau_dq[(4, 3)] = cos_theta2 * m
            * (cos_theta1
                * (alpha_ddot * t41154 - t14841 * (t33001 * (t63795 - t46073) - t1154))
                - sin_theta1 * t10104
                - lit::<Real>(2.0) * (d * t7626 - theta1_dot * cos_theta2 * d_dot));
        dtau_dq[(4, 4)] = t33001 * m
            * (t33001 * t47757 - t56567
                - sin_theta1 * (t14841 * (t82070 + t1154) + alpha_ddot * t90676));
        dtau_dq[(4, 5)] = (d
            * (t7926 * t11075 + cos_theta1 * alpha_ddot * (t36289 - lit::<Real>(1.0)))
            - sin_theta2
                * (cos_theta1 * (t89885 + t14841 * (t33001 * t46073 - t59968))
                    + t38029 * (theta1_ddot * d + theta1_dot * t44401) - t70802)
            - d_dot * t73454 * t11075) * t86338;
        dtau_dq[(5, 1)] = d * p55015
            * (sin_beta * (sin_theta2 * t19690 + cos_theta2 * t34082)
                + cos_beta * (sin_theta2 * t95636 - cos_theta2 * beta_ddot));
        dtau_dq[(5, 2)] = d * p27247
            * (sin_gamma * (sin_theta2 * t91555 + cos_theta2 * t91416)
                + cos_gamma * (sin_theta2 * t96996 - cos_theta2 * gamma_ddot));
        dtau_dq[(5, 3)] = -m
            * (t50561 + lit::<Real>(2.0) * (d * t22089 + d_dot * t97026));
        dtau_dq[(5, 4)] = t86338
            * (sin_theta2 * (t98925 + t70802) + d * (t14841 * t2480 * t1861 - t68446)
                - t98472);
        dtau_dq[(5, 5)] = t86338
            * (cos_theta2
                * (t12613
                    + cos_theta1 * (t95551 * (t86012 * sin_theta2 - t95687) - t10104))
                + sin_theta2 * (l_B * (t95514 + cos_beta * t34082) + l_J * t48837)
                + d * (t47757 * t77751 - t3511));
        let mut dtau_dqd = zeros::<Real, 6, 6>();
        dtau_dqd[(0, 0)] = -lit::<Real>(0.5)
            * (p13010
                * (l_B * (cos_beta * (t59968 - t9734) + t10497 * t88670)
                    + t10497 * (t17127 - t9734)
                    - d
                        * (d_dot
                            + cos_theta2
                                * (theta2_dot * t50591 + t5962 * (d * t2480 - t49496))
                            - t53069)) + t88670 * (l_B * t4701 + t95010)
                + t48504 * (l_J * t93541 + t92914));
        dtau_dqd[(0, 1)] = -lit::<Real>(0.5)
            * (t51882 * (t95010 + l_B * t19994) - l_B * t60929 * t50850);
        dtau_dqd[(0, 2)] = -lit::<Real>(0.5)
            * (t48857 * (t92914 + l_J * (t93541 + t92896))
                - gamma_dot * t10497 * t50850);
        dtau_dqd[(0, 3)] = p4832
            * (sin_theta2 * (t30261 + t54441 - t92161) + d * (t72633 - t96663)
                + t5962 * t84238);
        dtau_dqd[(0, 4)] = p4832
            * (d
                * (cos_theta1
                    * (cos_theta2 * (t9734 + alpha_dot * t27232)
                        - theta2_dot * sin_theta2 * t90676) - t71431 * t50444)
                + t5962 * t35137);
        dtau_dqd[(0, 5)] = p4832
            * (d
                * (cos_theta2 * (t35249 - t92161) - t72149 * t50444 - sin_theta1 * d_dot)
                - t82932 * t35137);
        dtau_dqd[(1, 0)] = sin_beta * lit::<Real>(0.5)
            * (l_B * (alpha_dot * t19994 + p13010 * (t26451 + d * t81384))
                + cos_beta * t28107 * I_Bz);
        dtau_dqd[(1, 2)] = gamma_dot * t83298;
        dtau_dqd[(1, 3)] = (cos_theta2 * t43515 + t72149 * t97933) * p87647;
        dtau_dqd[(1, 4)] = p87647 * (d * t71778 + cos_beta * t26451);
        dtau_dqd[(1, 5)] = -p87647 * (d * t51572 + d_dot * t12494);
        dtau_dqd[(2, 0)] = sin_gamma * lit::<Real>(0.5)
            * (l_J * (p13010 * (t26451 + t54441 + d * t7676) + alpha_dot * t93541)
                + cos_gamma * t28107 * I_Jz);
        dtau_dqd[(2, 1)] = -beta_dot * t83298;
        dtau_dqd[(2, 3)] = (cos_theta2 * t98199 + t72149 * t5292) * p26327;
        dtau_dqd[(2, 4)] = p26327 * (d * t32011 + cos_gamma * t26451);
        dtau_dqd[(2, 5)] = -p26327 * (d * t49635 + d_dot * t90380);
        dtau_dqd[(3, 0)] = -p4832
            * (d * (t72633 + t12473 - t96663) + alpha_dot * sin_theta2 * t38849
                + t71431 * t59968);
        dtau_dqd[(3, 1)] = -p87647
            * (t71431 * t51882 - beta_dot * (t5962 * sin_beta - sin_theta2 * cos_beta));
        dtau_dqd[(3, 2)] = -p26327
            * (t71431 * t48857
                - gamma_dot * (t5962 * sin_gamma - sin_theta2 * cos_gamma));
        dtau_dqd[(3, 4)] = -t28397;
        dtau_dqd[(3, 5)] = t34652;
        dtau_dqd[(4, 0)] = -p4832 * t51485 * (t33001 * t97026 - t1154);
        dtau_dqd[(4, 1)] = -sin_beta * t33001 * p87647 * (t25939 + t83848);
        dtau_dqd[(4, 2)] = -sin_gamma * t33001 * p26327 * (t14938 + t83848);
        dtau_dqd[(4, 3)] = t28397;
        dtau_dqd[(4, 4)] = t55267 * (cos_theta2 * d_dot - theta2_dot * t75222);
        dtau_dqd[(4, 5)] = t54406;
        dtau_dqd[(5, 0)] = -t75120
            * (cos_theta2 * (t30261 + t35249) - sin_theta1 * (t53069 - d_dot));
        dtau_dqd[(5, 1)] = d * p87647
            * (t82932 * t51882 - beta_dot * (sin_beta * t72149 + cos_theta2 * cos_beta));
        dtau_dqd[(5, 2)] = d * p26327
            * (t48857 * t82932
                - gamma_dot * (sin_gamma * t72149 + cos_theta2 * cos_gamma));
        dtau_dqd[(5, 3)] = -t34652;
        dtau_dqd[(5, 4)] = -t54406;
        dtau_dqd[(5, 5)] = d_dot * t75120;
        ::crane_models::runtime::StateJacobians {
            by_coordinates: dtau_dq,
            by_velocities: dtau_dqd,
        }
    }

    fn input_matrix<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 6>,
    ) -> DMatrix<Real> {
        let mut input = DMatrix::<Real>::zeros(6, 4);
        input[(0, 0)] = lit::<Real>(1.0);
        input[(1, 1)] = lit::<Real>(1.0);
        input[(2, 2)] = lit::<Real>(1.0);
        input[(3, 3)] = lit::<Real>(1.0);
        input
    }

    fn generalized_forces<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 6>,
        _qd: &SVector<Real, 6>,
        u: &[Real],
    ) -> Result<SVector<Real, 6>, ModelError> {
        if u.len() != 4 {
            return Err(ModelError::WrongLength {
                what: "u",
                expected: 4,
                found: u.len(),
            });
        }
        let u1 = u[0];
        let u2 = u[1];
        let u3 = u[2];
        let u4 = u[3];
        let mut forces = zeros::<Real, 6, 1>();
        forces[0] = u1;
        forces[1] = u2;
        forces[2] = u3;
        forces[3] = u4;
        Ok(forces)
    }

    fn generalized_forces_derivatives<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 6>,
        _qd: &SVector<Real, 6>,
        u: &[Real],
    ) -> Result<::crane_models::runtime::StateJacobians<Real, 6>, ModelError> {
        if u.len() != 4 {
            return Err(ModelError::WrongLength {
                what: "u",
                expected: 4,
                found: u.len(),
            });
        }
        let dforces_dq = zeros::<Real, 6, 6>();
        let dforces_dqd = zeros::<Real, 6, 6>();
        Ok(::crane_models::runtime::StateJacobians {
            by_coordinates: dforces_dq,
            by_velocities: dforces_dqd,
        })
    }

    fn dissipation<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 6>,
        _qd: &SVector<Real, 6>,
    ) -> Real {
        lit::<Real>(0.0)
    }

    fn damping_matrix<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 6>,
    ) -> SMatrix<Real, 6, 6> {
        let damping = zeros::<Real, 6, 6>();
        damping
    }

    fn forward_dynamics_derivatives<Real: RealField + SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 6>,
        qd: &SVector<Real, 6>,
        tau: &SVector<Real, 6>,
    ) -> Result<ForwardDynamicsDerivatives<Real, 6>, ModelError> {
        let beta = q[1];
        let gamma = q[2];
        let d = q[3];
        let theta1 = q[4];
        let theta2 = q[5];
        let alpha_dot = qd[0];
        let beta_dot = qd[1];
        let gamma_dot = qd[2];
        let d_dot = qd[3];
        let theta1_dot = qd[4];
        let theta2_dot = qd[5];
        let m_B = params.m_B;
        let m_J = params.m_J;
        let m = params.m;
        let l_B = params.l_B;
        let l_J = params.l_J;
        let I_Bz = params.I_Bz;
        let I_Jz = params.I_Jz;
        let g = params.g;
        let p53874 = params.p53874;
        let p41375 = params.p41375;
        let p97286 = params.p97286;
        let p1783 = params.p1783;
        let p85734 = params.p85734;
        let p39332 = params.p39332;
        let p58939 = params.p58939;
        let p97159 = params.p97159;
        let p55015 = params.p55015;
        let p27247 = params.p27247;
        let p4832 = params.p4832;
        let p13010 = params.p13010;
        let p4327 = params.p4327;
        let p48434 = params.p48434;
        let p86942 = params.p86942;
        let p90341 = params.p90341;
        let p19315 = params.p19315;
        let p38683 = params.p38683;
        let p88033 = params.p88033;
        let p7784 = params.p7784;
        let p87647 = params.p87647;
        let p26327 = params.p26327;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t77751 = cos_theta1 * cos_theta1;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t1861 = cos_theta2 * cos_theta2;
        let t89182 = lit::<Real>(1.0) - t77751 * t1861;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t97978 = l_B * cos_beta;
        let (sin_gamma, cos_gamma) = gamma.simd_sin_cos();
        let t51073 = l_J * cos_gamma;
        let t73860 = t97978 + t51073;
        let t41176 = t73860 * sin_theta2;
        let t2751 = lit::<Real>(2.0) * t51073;
        let t80749 = t97978 + t2751;
        let t61493 = cos_gamma * cos_gamma;
        let t25177 = t97978 * m_B;
        let t95010 = cos_beta * p19315;
        let t12721 = d * cos_theta2;
        let t49763 = m * t12721;
        let t88010 = sin_theta1 * t49763;
        let t20121 = l_B * sin_beta;
        let t52240 = l_J * sin_gamma;
        let t16811 = cos_theta2 * sin_theta1;
        let t72186 = d * sin_theta2;
        let t9034 = t73860 + t72186;
        let t1265 = d + t41176;
        let t86338 = d * m;
        let t54728 = sin_beta * sin_gamma + cos_beta * cos_gamma;
        let t5962 = cos_theta1 * cos_theta2;
        let t72149 = cos_theta1 * sin_theta2;
        let t12494 = cos_theta2 * sin_beta - cos_beta * t72149;
        let t71040 = l_B * t86338;
        let t90380 = cos_theta2 * sin_gamma - cos_gamma * t72149;
        let t33416 = l_J * t86338;
        let t40237 = d * d;
        let t95212 = sin_beta * beta_dot;
        let t63885 = t52240 * gamma_dot;
        let t40328 = l_B * t95212 + t63885;
        let t9734 = sin_theta2 * d_dot;
        let t11450 = t40328 - t9734;
        let t77138 = l_B * (cos_beta * t11450 + t51073 * t95212);
        let t16804 = t51073 * (t63885 - t9734);
        let t56226 = t73860 * theta1_dot;
        let t178 = t5962 * t56226;
        let t46626 = sin_theta2 * sin_theta1;
        let t12071 = t73860 * theta2_dot;
        let t82961 = lit::<Real>(2.0) * alpha_dot;
        let t96641 = cos_theta1 * t12721;
        let t8270 = t9034 * theta1_dot;
        let t17541 = beta_dot * beta_dot;
        let t6565 = t97978 * t17541;
        let t74261 = gamma_dot * gamma_dot;
        let t63731 = t51073 * t74261;
        let t9519 = t73860 + t77751 * t72186;
        let t75157 = theta2_dot * t9519;
        let t32777 = cos_theta2 * d_dot;
        let t90576 = t12721 * theta2_dot;
        let t3042 = t9734 + t90576;
        let t90947 = cos_theta1 * theta1_dot;
        let t35579 = sin_theta1 * d_dot;
        let t1745 = sin_theta2 * t40328;
        let t83563 = t1745 - d_dot;
        let t81387 = lit::<Real>(2.0) * t97978;
        let t38533 = t51073 + t81387;
        let t59296 = t38533 * p90341;
        let t84633 = t25177 + t59296;
        let t41074 = t95212 * (t95010 + l_B * t84633);
        let t48509 = m_J * t38533;
        let t92914 = cos_gamma * p38683;
        let t71772 = sin_gamma * gamma_dot;
        let t54413 = (l_J * t48509 + t92914) * t71772;
        let t71017 = lit::<Real>(2.0) * theta2_dot;
        let t89858 = alpha_dot - sin_theta1 * t71017;
        let t51192 = lit::<Real>(2.0) * theta1_dot;
        let t25783 = sin_theta2 * t89858 + t5962 * t51192;
        let t36735 = t73860 * alpha_dot;
        let t44401 = lit::<Real>(2.0) * d_dot;
        let t15955 = t16811 * t44401;
        let t76033 = t72186 * theta2_dot;
        let t89596 = cos_theta2 * t44401;
        let t24555 = alpha_dot * (d * t25783 + t36735 + t15955)
            + theta2_dot * (t76033 - t89596);
        let t79506 = t52240 * t74261;
        let t9846 = t5962 * theta1_dot;
        let t36813 = theta2_dot * theta2_dot;
        let t49995 = t16811 * theta1_dot + t72149 * theta2_dot;
        let t62492 = t44401 * t49995;
        let t20490 = d * (theta1_dot * (t9846 - t46626 * t71017) + t5962 * t36813)
            + t62492;
        let t52718 = cos_gamma * sin_beta - cos_beta * sin_gamma;
        let t47757 = alpha_dot * alpha_dot;
        let t2996 = sin_beta * t47757;
        let t44601 = t20121 * t17541;
        let t85197 = sin_gamma * t47757;
        let t53167 = t89182 * alpha_dot;
        let t20905 = sin_theta2 * t5962 * theta1_dot;
        let t70195 = sin_theta1 * theta2_dot;
        let t69716 = t53167 + lit::<Real>(2.0) * (t20905 - t70195);
        let t84008 = t41176 * alpha_dot;
        let t3511 = theta1_dot * theta1_dot;
        let t66218 = t79506 + t44601;
        let t70547 = t12721 * t3511 - cos_theta1 * t66218;
        let t7750 = t6565 + t63731;
        let t63795 = sin_theta1 * alpha_dot;
        let t68740 = t12721 * (t63795 - t71017);
        let t39829 = alpha_dot * t9519;
        let t6985 = t36813 + t3511;
        let t80004 = t17541 - t6985;
        let t25429 = theta2_dot * t51192;
        let t58420 = alpha_dot - t70195;
        let t1885 = t9846 + sin_theta2 * t58420;
        let t60977 = sin_gamma * alpha_dot;
        let t7384 = sin_theta1 * t12721;
        let t26439 = lit::<Real>(1.0) - lit::<Real>(2.0) * cos_beta * cos_beta;
        let t74743 = alpha_dot * t26439;
        let t95650 = t74261 - t6985;
        let t43440 = lit::<Real>(1.0) - lit::<Real>(2.0) * t61493;
        let t91392 = alpha_dot * t43440;
        let t28107 = alpha_dot * lit::<Real>(4.0);
        let t91636 = t73860 + lit::<Real>(2.0) * t72186;
        let t52434 = t72149 * alpha_dot + cos_theta2 * theta1_dot;
        let t91499 = t5962 * alpha_dot;
        let t34541 = sin_theta2 * theta1_dot;
        let t46751 = t91499 - t34541;
        let t51254 = t12071 * t82961;
        let t55940 = t95212 * t82961;
        let t86521 = t82961 * t71772;
        let t77387 = t9846 - t46626 * theta2_dot;
        let t82756 = t16811 * d_dot;
        let t65374 = sin_theta1 * theta1_dot;
        let t49496 = cos_theta1 * d_dot;
        let t87976 = theta1_dot * t96641;
        let t4184 = cos_theta1 * t82961;
        let t11770 = d_dot * t4184;
        let t33765 = cos_theta2 * lit::<Real>(2.0);
        let t38315 = lit::<Real>(2.0) * t3511;
        let t39816 = sin_theta1 * t12071;
        let t11387 = l_B * alpha_dot * t74743;
        let t91416 = t74261 + t47757;
        let t84556 = alpha_dot * alpha_dot * p97159;
        let t53365 = cos_gamma * p97159;
        let t15426 = sin_gamma * p97159;
        let t68686 = sin_beta * alpha_dot;
        let t13498 = cos_beta * t77387 + t5962 * t68686;
        let t97026 = t63795 - theta2_dot;
        let t75598 = sin_beta * t97026 + cos_beta * t65374;
        let t98117 = cos_beta * theta2_dot;
        let t65857 = sin_theta2 * t75598 - t5962 * t98117;
        let t34082 = t17541 + t47757;
        let t41418 = cos_gamma * t77387 + t5962 * t60977;
        let t83386 = sin_gamma * t97026 + cos_gamma * t65374;
        let t93826 = cos_gamma * theta2_dot;
        let t52583 = sin_theta2 * t83386 - t5962 * t93826;
        let t92649 = sin_theta1 * t82961;
        let t44178 = beta_dot * (t92649 - cos_theta1 * beta_dot);
        let t38836 = gamma_dot * (t92649 - cos_theta1 * gamma_dot);
        let t69311 = d * t82961;
        let t9410 = d * t4184;
        let t84239 = sin_theta1 * beta_dot;
        let t14938 = sin_theta1 * gamma_dot;
        let t32274 = t9734 - t40328;
        let t797 = t1861 * lit::<Real>(2.0);
        let t59384 = lit::<Real>(1.0) - t797;
        let t98052 = p13010 * t9034;
        let t65636 = t25177 + t59296 + t98052;
        let t44456 = t88010 * lit::<Real>(4.0);
        let t56183 = t73860 * d_dot;
        let t83298 = p88033 * (m_J * t52718 + p4832 * t52718);
        let t20155 = t12721 * p4832;
        let t92088 = t52434 * t20155;
        let t75120 = d * p4832;
        let t34652 = t97026 * t75120;
        let t92240 = cos_theta1 * alpha_dot;
        let t81897 = cos_theta2 * p4832 * t40237 * t46751;
        let mut mass = zeros::<Real, 6, 6>();
        mass[(0, 0)] = ((d * (d * t89182 + lit::<Real>(2.0) * t41176) + t97978 * t80749
            + p53874 * t61493) * p13010
            + cos_beta * (l_B * (t73860 * p4327 + t25177) + t95010)
            + cos_gamma * cos_gamma * p41375 + p97286) * lit::<Real>(0.25);
        mass[(0, 1)] = t88010 * t20121;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = t88010 * t52240;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = t73860 * m * t16811;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = cos_theta1 * t49763 * t9034;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(0, 5)] = -sin_theta1 * t1265 * t86338;
        mass[(5, 0)] = mass[(0, 5)];
        mass[(1, 1)] = p1783;
        mass[(1, 2)] = (m_J * t54728 + t54728 * p4832) * p7784;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -(sin_theta2 * sin_beta + cos_beta * t5962) * p55015;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = t97978 * t88010;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(1, 5)] = -t12494 * t71040;
        mass[(5, 1)] = mass[(1, 5)];
        mass[(2, 2)] = p85734;
        mass[(2, 3)] = -(sin_theta2 * sin_gamma + cos_gamma * t5962) * p27247;
        mass[(3, 2)] = mass[(2, 3)];
        mass[(2, 4)] = t51073 * t88010;
        mass[(4, 2)] = mass[(2, 4)];
        mass[(2, 5)] = -t90380 * t33416;
        mass[(5, 2)] = mass[(2, 5)];
        mass[(3, 3)] = m;
        mass[(4, 4)] = t1861 * m * t40237;
        mass[(5, 5)] = m * t40237;
        let mut coriolis_force = zeros::<Real, 6, 1>();
        coriolis_force[0] = -lit::<Real>(0.5)
            * (p4832
                * (lit::<Real>(2.0)
                    * (alpha_dot * (t77138 + t16804) - d_dot * (t178 - t46626 * t12071))
                    - d
                        * (cos_theta2
                            * (sin_theta1
                                * (theta1_dot * (t82961 * t96641 - t8270) + t6565 + t63731
                                    - theta2_dot * t12071)
                                + lit::<Real>(2.0)
                                    * (alpha_dot * (t75157 - t77751 * t32777) + t3042 * t90947))
                            - lit::<Real>(2.0)
                                * (theta2_dot * (t1265 * t90947 + t35579)
                                    + alpha_dot * t83563))) + alpha_dot * (t41074 + t54413));
        coriolis_force[1] = lit::<Real>(0.25)
            * (l_B
                * (p13010 * (sin_beta * (t63731 + t24555) - cos_beta * (t79506 - t20490))
                    + p90341
                        * (l_J * (gamma_dot * gamma_dot * t52718 + cos_gamma * t2996)
                            + t81387 * t2996) + t97978 * m_B * t2996)
                + cos_beta * p19315 * t2996);
        coriolis_force[2] = lit::<Real>(0.25)
            * (l_J
                * (p13010
                    * (sin_gamma * (t6565 + t24555) - cos_gamma * (t44601 - t20490))
                    + m_J
                        * ((cos_beta * t85197 - beta_dot * beta_dot * t52718) * p48434
                            + t51073 * t85197)) + cos_gamma * p38683 * t85197);
        coriolis_force[3] = -m
            * (alpha_dot * (d * t69716 + t84008 + lit::<Real>(2.0) * t16811 * t40328)
                + cos_theta2 * t70547 + sin_theta2 * t7750 + d * t36813);
        coriolis_force[4] = -t49763
            * (cos_theta1 * alpha_dot * (t68740 + lit::<Real>(2.0) * t11450)
                + t51192 * (t76033 - t32777) + sin_theta1 * t66218);
        coriolis_force[5] = t86338
            * (sin_theta2 * t70547 + theta2_dot * t44401
                - alpha_dot
                    * (cos_theta2 * (t39829 + t96641 * t51192)
                        - lit::<Real>(2.0) * sin_theta1 * t83563) - cos_theta2 * t7750);
        let mut gravity = zeros::<Real, 6, 1>();
        gravity[1] = t97978 * p39332 * p58939;
        gravity[2] = t51073 * p58939 * p97159;
        gravity[3] = -m * t5962 * g;
        gravity[4] = t88010 * g;
        gravity[5] = t86338 * t72149 * g;
        let (qdd, mass_factor) = ::crane_models::runtime::solve_accelerations(
            &mass,
            &coriolis_force,
            &gravity,
            tau,
            &Self::CHOLESKY_PATTERN,
        )?;
        let alpha_ddot = qdd[0];
        let beta_ddot = qdd[1];
        let gamma_ddot = qdd[2];
        let d_ddot = qdd[3];
        let theta1_ddot = qdd[4];
        let theta2_ddot = qdd[5];
        let t88724 = theta2_dot * t82961 + cos_theta1 * theta1_ddot;
        let t33583 = sin_theta1 * theta2_ddot;
        let t56101 = cos_theta1 * t25429 + t33583;
        let t78513 = lit::<Real>(2.0) * alpha_ddot;
        let t39803 = t56101 - t78513;
        let t11339 = sin_theta2 * t39803;
        let t3906 = t16811 * d_ddot;
        let t78205 = t44401 * t1885 + t3906;
        let t50736 = sin_beta * alpha_ddot;
        let t26033 = sin_gamma * alpha_ddot;
        let t95514 = sin_beta * beta_ddot;
        let t11498 = sin_gamma * gamma_ddot;
        let t43341 = sin_theta2 * theta1_ddot;
        let t75991 = t5962 * alpha_ddot;
        let t29508 = t73860 * theta1_ddot;
        let t65123 = l_B * (t95514 + cos_beta * t80004)
            + l_J * (t11498 + cos_gamma * t95650);
        let t2931 = t73860 * d_ddot;
        let t68446 = cos_theta1 * alpha_ddot;
        let t26416 = theta1_ddot + theta2_dot * t4184;
        let t4976 = t33583 - t78513;
        let t13716 = l_J * (t11498 + cos_gamma * t74261);
        let t22607 = sin_theta1 * alpha_ddot;
        let t22089 = t22607 - theta2_ddot;
        let t38197 = alpha_dot * t25783 + cos_theta2 * t22089 + sin_theta2 * t36813;
        let t97506 = sin_theta2 * d_ddot
            - (d * t38197 - cos_theta2 * theta2_dot * t44401);
        let t61938 = sin_theta2 * t25429 - cos_theta2 * theta1_ddot;
        let t54565 = cos_theta2 * t6985 + sin_theta2 * theta2_ddot;
        let t22467 = sin_theta1 * t61938 - cos_theta1 * t54565;
        let t71918 = d * t22467 - (t62492 - t5962 * d_ddot);
        let t92702 = sin_gamma * t74261 - cos_gamma * gamma_ddot;
        let t87708 = g - l_J * t92702;
        let t48837 = t11498 + cos_gamma * t91416;
        let t19213 = sin_theta1 * t54565 + cos_theta1 * t61938;
        let t65275 = t82961 * t49995 - t75991;
        let t48921 = sin_theta2 * t22089
            - alpha_dot * (cos_theta2 * t89858 - t72149 * t51192) - cos_theta2 * t36813;
        let t17699 = cos_theta1 * (sin_theta2 * t6985 - cos_theta2 * theta2_ddot)
            + sin_theta1 * (t43341 + cos_theta2 * t25429);
        let t41177 = l_B * (t95514 + cos_beta * t17541);
        let t21433 = l_B * (sin_beta * t17541 - cos_beta * beta_ddot);
        let t19690 = t22607 - cos_theta1 * beta_ddot;
        let t91555 = t22607 - cos_theta1 * gamma_ddot;
        let t62299 = t21433 - t87708;
        let t39947 = t73860 * alpha_ddot;
        let t25919 = t40328 * t82961 - t39947;
        let t24334 = cos_theta1 * t25919;
        let t13386 = t62299 + lit::<Real>(2.0) * t96641 * t47757;
        let t65791 = cos_theta1 * t13386;
        let t19349 = sin_theta1 * t25919 + t12721 * t38315;
        let t32113 = sin_theta2 * (t65791 - t19349)
            + cos_theta2
                * (t13716 + t41177 + alpha_dot * (t36735 + lit::<Real>(4.0) * t87976));
        let t20854 = sin_theta1 * t13386;
        let mut dtau_dq = zeros::<Real, 6, 6>();
        dtau_dq[(0, 1)] = -lit::<Real>(0.5)
            * (l_B
                * (p4832
                    * (sin_beta
                        * (d * (cos_theta2 * (sin_theta1 * t80004 + t88724) - t11339)
                            + t97978 * t78513 + t78205
                            - lit::<Real>(2.0) * l_J
                                * (gamma_dot * t60977 - cos_gamma * alpha_ddot))
                        + beta_dot * t82961
                            * (cos_beta * (t51073 + t72186 + t81387) - l_B)
                        - cos_beta * beta_ddot * t7384) + t84633 * t50736
                    - alpha_dot
                        * (beta_dot
                            * (l_B * (m_B * t26439 + p4327 * t26439)
                                - cos_beta * t51073 * p90341)
                            + sin_beta * t52240 * gamma_dot * p90341))
                - p19315 * (beta_dot * t74743 - cos_beta * t50736));
        dtau_dq[(0, 2)] = -lit::<Real>(0.5)
            * (l_J
                * (p4832
                    * (sin_gamma
                        * (t78205
                            + d * (cos_theta2 * (t88724 + sin_theta1 * t95650) - t11339)
                            + t51073 * t78513
                            - p48434 * (alpha_dot * t95212 - cos_beta * alpha_ddot))
                        + gamma_dot * t82961
                            * (cos_gamma * (t97978 + t2751 + t72186) - l_J)
                        - cos_gamma * t7384 * gamma_ddot)
                    - m_J
                        * (alpha_dot
                            * (sin_gamma * t95212 * p48434
                                - gamma_dot * (cos_gamma * t81387 - l_J * t43440))
                            - t38533 * t26033))
                - p38683 * (gamma_dot * t91392 - cos_gamma * t26033));
        dtau_dq[(0, 3)] = m
            * (cos_theta2
                * (sin_theta1
                    * (theta1_dot * (t96641 * t28107 - theta1_dot * t91636)
                        + l_B * (cos_beta * (t17541 - t36813) + t95514)
                        + l_J * (cos_gamma * (t74261 - t36813) + t11498))
                    + cos_theta1
                        * (d * lit::<Real>(2.0) * (t71017 * t52434 + t43341 - t75991)
                            + t29508 - t44401 * t46751) + t51254)
                - sin_theta2
                    * (l_B * (cos_beta * t39803 + t55940)
                        + l_J * (cos_gamma * t39803 + t86521))
                - lit::<Real>(2.0) * (d * (t56101 - alpha_ddot) - d_dot * t58420));
        dtau_dq[(0, 4)] = m
            * (d
                * (cos_theta2
                    * (cos_theta1
                        * (d * (t28107 * t77387 + t16811 * t78513 - sin_theta2 * t3511)
                            + t28107 * t82756 + t65123)
                        - sin_theta1 * (t9034 * theta1_ddot + t3042 * t51192)
                        - t12721 * theta1_dot * t82961)
                    + t71017 * (t1265 * t65374 - t49496)
                    - cos_theta1 * t1265 * theta2_ddot) + t5962 * t2931
                - t44401 * (t16811 * t56226 + t72149 * t12071));
        dtau_dq[(0, 5)] = -m
            * (d
                * (sin_theta2
                    * (t51254 + sin_theta1 * (t65123 + t28107 * t87976)
                        + cos_theta1
                            * (t29508 + (d * (t25429 - t68446) - t11770) * t33765))
                    + d * (cos_theta1 * t26416 - sin_theta1 * t3511) + t90947 * t44401
                    - cos_theta2
                        * (cos_theta1 * lit::<Real>(2.0)
                            * (theta1_dot * (t89596 - t12071) + t12721 * t26416)
                            - l_B * (t55940 + cos_beta * t4976)
                            - l_J * (t86521 + cos_gamma * t4976) - t7384 * t38315))
                + t46626 * t2931
                - t44401 * (cos_theta2 * (t36735 - t39816) - t72149 * t56226));
        dtau_dq[(1, 1)] = lit::<Real>(0.25)
            * (l_B
                * (p13010
                    * (cos_beta
                        * (alpha_dot * (t15955 + alpha_dot * t38533) + t13716 - t97506)
                        + sin_beta * (t71918 - t87708) - l_B * t47757)
                    - p90341
                        * (lit::<Real>(2.0) * (t11387 + sin_beta * g)
                            - l_J * (cos_beta * t48837 + sin_beta * t92702))
                    - m_B * (t11387 + sin_beta * p86942)) - p19315 * t47757 * t26439);
        dtau_dq[(1, 2)] = -p7784
            * (sin_beta * (sin_gamma * (t84556 + t74261 * p97159) - gamma_ddot * t53365)
                + cos_beta * (gamma_dot * gamma_dot * t53365 + gamma_ddot * t15426));
        dtau_dq[(1, 3)] = p55015 * (sin_beta * t38197 - cos_beta * t22467);
        dtau_dq[(1, 4)] = -p55015
            * (d * (cos_beta * t19213 + sin_beta * t65275) - t44401 * t13498
                - cos_beta * t3906);
        dtau_dq[(1, 5)] = -p55015
            * (d * (sin_beta * t48921 + cos_beta * t17699) + t44401 * t65857
                + t12494 * d_ddot);
        dtau_dq[(2, 1)] = -p7784
            * (sin_beta * (sin_gamma * (t84556 + t17541 * p97159) + beta_ddot * t53365)
                + cos_beta * (beta_dot * beta_dot * t53365 - beta_ddot * t15426));
        dtau_dq[(2, 2)] = lit::<Real>(0.25)
            * (l_J
                * (p13010
                    * (cos_gamma
                        * (alpha_dot * (t15955 + t80749 * alpha_dot) + t41177 - t97506)
                        + sin_gamma * (t71918 + t21433 - g) - l_J * t47757)
                    + m_J
                        * (p48434
                            * (cos_beta * (cos_gamma * t34082 - sin_gamma * beta_ddot)
                                + sin_beta * (cos_gamma * beta_ddot + sin_gamma * t17541))
                            - l_J * alpha_dot * t91392 - sin_gamma * p86942))
                - p38683 * t47757 * t43440);
        dtau_dq[(2, 3)] = p27247 * (sin_gamma * t38197 - cos_gamma * t22467);
        dtau_dq[(2, 4)] = -p27247
            * (d * (cos_gamma * t19213 + sin_gamma * t65275) - t44401 * t41418
                - cos_gamma * t3906);
        dtau_dq[(2, 5)] = -p27247
            * (d * (sin_gamma * t48921 + cos_gamma * t17699) + t44401 * t52583
                + t90380 * d_ddot);
        dtau_dq[(3, 1)] = -p55015
            * (cos_beta * (cos_theta2 * t44178 + sin_theta2 * beta_ddot)
                - sin_beta * (sin_theta2 * t34082 - cos_theta2 * t19690));
        dtau_dq[(3, 2)] = -p27247
            * (cos_gamma * (cos_theta2 * t38836 + sin_theta2 * gamma_ddot)
                - sin_gamma * (sin_theta2 * t91416 - cos_theta2 * t91555));
        dtau_dq[(3, 3)] = -m * (t36813 + alpha_dot * t69716 + t1861 * t3511);
        dtau_dq[(3, 4)] = m
            * (cos_theta2 * (sin_theta1 * ((t34541 - t91499) * t69311 - t62299) - t24334)
                + theta2_dot * t9410);
        dtau_dq[(3, 5)] = m * (theta1_dot * t9410 - t32113);
        dtau_dq[(4, 1)] = -l_B * t49763
            * (cos_beta * beta_dot * (t4184 + t84239)
                + sin_beta * (t68446 + sin_theta1 * beta_ddot));
        dtau_dq[(4, 2)] = -l_J * t49763
            * (cos_gamma * gamma_dot * (t4184 + t14938)
                + sin_gamma * (t68446 + sin_theta1 * gamma_ddot));
        dtau_dq[(4, 3)] = cos_theta2 * m
            * (cos_theta1 * (alpha_ddot * t91636 - t82961 * (t68740 - t32274))
                - sin_theta1 * t62299
                - lit::<Real>(2.0) * (d * t61938 - theta1_dot * t32777));
        dtau_dq[(4, 4)] = t49763
            * (t12721 * t47757 - t65791
                - sin_theta1 * (t82961 * (t90576 + t32274) + t9034 * alpha_ddot));
        dtau_dq[(4, 5)] = t86338
            * (d
                * (t25429 * t59384 + cos_theta1 * alpha_ddot * (t797 - lit::<Real>(1.0)))
                - sin_theta2
                    * (cos_theta1 * (t39947 + t82961 * (t12721 * t71017 - t40328))
                        + t33765 * (d * theta1_ddot + theta1_dot * t44401) - t20854)
                - d_dot * t4184 * t59384);
        dtau_dq[(5, 1)] = t71040
            * (sin_beta * (sin_theta2 * t19690 + cos_theta2 * t34082)
                + cos_beta * (sin_theta2 * t44178 - cos_theta2 * beta_ddot));
        dtau_dq[(5, 2)] = t33416
            * (sin_gamma * (sin_theta2 * t91555 + cos_theta2 * t91416)
                + cos_gamma * (sin_theta2 * t38836 - cos_theta2 * gamma_ddot));
        dtau_dq[(5, 3)] = -m
            * (t32113 + lit::<Real>(2.0) * (d * t22089 + d_dot * t97026));
        dtau_dq[(5, 4)] = t86338
            * (sin_theta2 * (t24334 + t20854) + d * (t1861 * t82961 * t65374 - t68446)
                - t11770);
        dtau_dq[(5, 5)] = t86338
            * (cos_theta2
                * (t19349
                    + cos_theta1 * (t69311 * (sin_theta2 * t51192 - t91499) - t62299))
                + sin_theta2 * (l_B * (t95514 + cos_beta * t34082) + l_J * t48837)
                + d * (t77751 * t47757 - t3511));
        let mut dtau_dqd = zeros::<Real, 6, 6>();
        dtau_dqd[(0, 0)] = -lit::<Real>(0.5)
            * (t41074 + t54413
                + p13010
                    * (t77138 + t16804
                        - d
                            * (d_dot
                                + cos_theta2 * (t75157 + t5962 * (d * t65374 - t49496))
                                - t1745)));
        dtau_dqd[(0, 1)] = -lit::<Real>(0.5)
            * (t68686 * (t95010 + l_B * t65636) - t97978 * beta_dot * t44456);
        dtau_dqd[(0, 2)] = -lit::<Real>(0.5)
            * (t60977 * (t92914 + l_J * (t48509 + t98052))
                - t51073 * gamma_dot * t44456);
        dtau_dqd[(0, 3)] = p4832
            * (t178 + sin_theta2 * (t36735 + t87976 - t39816) + d * (t53167 - t70195));
        dtau_dqd[(0, 4)] = p4832
            * (d
                * (cos_theta1
                    * (cos_theta2 * (t9734 + alpha_dot * t7384)
                        - sin_theta2 * t9034 * theta2_dot) - t16811 * t8270)
                + t5962 * t56183);
        dtau_dqd[(0, 5)] = p4832
            * (d * (cos_theta2 * (t39829 - t39816) - t35579 - t72149 * t8270)
                - t46626 * t56183);
        dtau_dqd[(1, 0)] = sin_beta * lit::<Real>(0.5)
            * (l_B * (alpha_dot * t65636 + p13010 * (t82756 + d * t77387))
                + cos_beta * t28107 * I_Bz);
        dtau_dqd[(1, 2)] = gamma_dot * t83298;
        dtau_dqd[(1, 3)] = (cos_theta2 * t75598 + t72149 * t98117) * p87647;
        dtau_dqd[(1, 4)] = p87647 * (d * t13498 + cos_beta * t82756);
        dtau_dqd[(1, 5)] = -p87647 * (d * t65857 + t12494 * d_dot);
        dtau_dqd[(2, 0)] = sin_gamma * lit::<Real>(0.5)
            * (l_J * (p13010 * (t36735 + t82756 + d * t1885) + alpha_dot * t48509)
                + cos_gamma * t28107 * I_Jz);
        dtau_dqd[(2, 1)] = -beta_dot * t83298;
        dtau_dqd[(2, 3)] = (cos_theta2 * t83386 + t72149 * t93826) * p26327;
        dtau_dqd[(2, 4)] = p26327 * (d * t41418 + cos_gamma * t82756);
        dtau_dqd[(2, 5)] = -p26327 * (d * t52583 + t90380 * d_dot);
        dtau_dqd[(3, 0)] = -p4832
            * (t84008 + t16811 * t40328 + d * (t53167 + t20905 - t70195));
        dtau_dqd[(3, 1)] = -p87647
            * (t16811 * t68686 - beta_dot * (sin_beta * t5962 - cos_beta * sin_theta2));
        dtau_dqd[(3, 2)] = -p26327
            * (t16811 * t60977
                - gamma_dot * (sin_gamma * t5962 - cos_gamma * sin_theta2));
        dtau_dqd[(3, 4)] = -t92088;
        dtau_dqd[(3, 5)] = t34652;
        dtau_dqd[(4, 0)] = -p4832 * t96641 * (t12721 * t97026 - t32274);
        dtau_dqd[(4, 1)] = -t12721 * sin_beta * p87647 * (t84239 + t92240);
        dtau_dqd[(4, 2)] = -t12721 * sin_gamma * p26327 * (t14938 + t92240);
        dtau_dqd[(4, 3)] = t92088;
        dtau_dqd[(4, 4)] = t20155 * (t32777 - t76033);
        dtau_dqd[(4, 5)] = t81897;
        dtau_dqd[(5, 0)] = -t75120
            * (cos_theta2 * (t39829 + t87976) - sin_theta1 * t83563);
        dtau_dqd[(5, 1)] = d * p87647
            * (t46626 * t68686 - beta_dot * (sin_beta * t72149 + cos_theta2 * cos_beta));
        dtau_dqd[(5, 2)] = d * p26327
            * (t46626 * t60977
                - gamma_dot * (sin_gamma * t72149 + cos_theta2 * cos_gamma));
        dtau_dqd[(5, 3)] = -t34652;
        dtau_dqd[(5, 4)] = -t81897;
        dtau_dqd[(5, 5)] = d_dot * t75120;
        ForwardDynamicsDerivatives::from_inverse_dynamics_derivatives(
            qdd,
            mass_factor,
            &dtau_dq,
            &dtau_dqd,
        )
    }

    fn visual_positions<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 6>,
    ) -> DMatrix<Real> {
        let alpha = q[0];
        let beta = q[1];
        let gamma = q[2];
        let d = q[3];
        let theta1 = q[4];
        let theta2 = q[5];
        let l_B = params.l_B;
        let l_J = params.l_J;
        let h_T = params.h_T;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t97978 = l_B * cos_beta;
        let t20121 = l_B * sin_beta;
        let (sin_gamma, cos_gamma) = gamma.simd_sin_cos();
        let t51073 = l_J * cos_gamma;
        let t73860 = t97978 + t51073;
        let t52240 = l_J * sin_gamma;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t12721 = d * cos_theta2;
        let t7384 = sin_theta1 * t12721;
        let t73016 = t97978 + t51073 + d * sin_theta2;
        let mut points = DMatrix::<Real>::zeros(3, 5);
        points[(2, 0)] = -h_T;
        points[(0, 2)] = cos_alpha * t97978;
        points[(1, 2)] = t97978 * sin_alpha;
        points[(2, 2)] = t20121;
        points[(0, 3)] = cos_alpha * t73860;
        points[(1, 3)] = sin_alpha * t73860;
        points[(2, 3)] = t20121 + t52240;
        points[(0, 4)] = -(sin_alpha * t7384 - cos_alpha * t73016);
        points[(1, 4)] = sin_alpha * t73016 + cos_alpha * t7384;
        points[(2, 4)] = -(t12721 * cos_theta1 - t20121 - t52240);
        points
    }
}
