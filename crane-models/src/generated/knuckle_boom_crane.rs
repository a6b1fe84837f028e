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
    LagrangianModel, ModelError, ParameterInfo, zeros,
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
    /// `p0 = l_J^2`
    p0: Real,
    /// `p1 = l_J^2*m_J + 4*I_Jz`
    p1: Real,
    /// `p2 = 4*I_tot`
    p2: Real,
    /// `p3 = (l_B^2*(m_B + 4*m_J + 4*m) + 4*I_B)/4`
    p3: Real,
    /// `p4 = (l_J^2*(m_J + 4*m) + 4*I_J)/4`
    p4: Real,
    /// `p5 = m_B + 2*m_J + 2*m`
    p5: Real,
    /// `p6 = g/2`
    p6: Real,
    /// `p7 = m_J + 2*m`
    p7: Real,
    /// `p8 = m*g`
    p8: Real,
    /// `p9 = l_B*m`
    p9: Real,
    /// `p10 = l_J*m`
    p10: Real,
    /// `p11 = 2*m`
    p11: Real,
    /// `p12 = 4*m`
    p12: Real,
    /// `p13 = l_J/2`
    p13: Real,
    /// `p14 = l_B*l_J/2`
    p14: Real,
    /// `p15 = l_B/2`
    p15: Real,
    /// `p16 = 4*m_J`
    p16: Real,
    /// `p17 = l_J^2*m_J + 4*I_J`
    p17: Real,
    /// `p18 = m_T*h_T`
    p18: Real,
    /// `p19 = 2*l_B`
    p19: Real,
    /// `p20 = 2*g`
    p20: Real,
    /// `p21 = 2*m_J`
    p21: Real,
    /// `p22 = 4*I_Bz`
    p22: Real,
    /// `p23 = 4*I_Jz`
    p23: Real,
    /// `p24 = l_J*l_B`
    p24: Real,
    /// `p25 = l_J*l_B/2`
    p25: Real,
    /// `p26 = 2*l_B*m`
    p26: Real,
    /// `p27 = 2*l_J*m`
    p27: Real,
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
        let t0 = l_J * l_J;
        let t1 = t0 * m_J;
        let t2 = lit::<Real>(4.0) * I_Jz;
        let t3 = m_J * lit::<Real>(4.0);
        let t4 = lit::<Real>(4.0) * m;
        let t5 = lit::<Real>(4.0) * I_J;
        let t6 = m_J * lit::<Real>(2.0);
        let t7 = m * lit::<Real>(2.0);
        let t8 = l_J * lit::<Real>(0.5);
        let t9 = l_J * l_B;
        Params {
            values,
            p0: t0,
            p1: t1 + t2,
            p2: lit::<Real>(4.0) * I_tot,
            p3: lit::<Real>(0.25)
                * (l_B * l_B * (m_B + t3 + t4) + lit::<Real>(4.0) * I_B),
            p4: lit::<Real>(0.25) * (l_J * l_J * (m_J + t4) + t5),
            p5: m_B + t6 + t7,
            p6: g * lit::<Real>(0.5),
            p7: m_J + t7,
            p8: m * g,
            p9: l_B * m,
            p10: l_J * m,
            p11: t7,
            p12: t4,
            p13: t8,
            p14: l_B * t8,
            p15: l_B * lit::<Real>(0.5),
            p16: t3,
            p17: t1 + t5,
            p18: m_T * h_T,
            p19: l_B * lit::<Real>(2.0),
            p20: lit::<Real>(2.0) * g,
            p21: t6,
            p22: lit::<Real>(4.0) * I_Bz,
            p23: t2,
            p24: t9,
            p25: lit::<Real>(0.5) * t9,
            p26: l_B * t7,
            p27: l_J * t7,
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
        let p0 = params.p0;
        let p1 = params.p1;
        let p2 = params.p2;
        let p3 = params.p3;
        let p4 = params.p4;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t0 = cos_theta2 * cos_theta2;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t1 = l_B * cos_beta;
        let (sin_gamma, cos_gamma) = gamma.simd_sin_cos();
        let t2 = l_J * cos_gamma;
        let t3 = t1 + t2;
        let t4 = d * m;
        let t5 = cos_theta2 * sin_theta1;
        let t6 = t4 * t5;
        let t7 = cos_theta1 * cos_theta2;
        let t8 = sin_beta * sin_gamma + cos_beta * cos_gamma;
        let t9 = cos_theta1 * sin_theta2;
        let t10 = d * d;
        let mut mass = zeros::<Real, 6, 6>();
        mass[(0, 0)] = ((d
            * (d * (lit::<Real>(1.0) - cos_theta1 * cos_theta1 * t0)
                + t3 * sin_theta2 * lit::<Real>(2.0)) + t1 * (t1 + t2 * lit::<Real>(2.0))
            + p0 * cos_gamma * cos_gamma) * lit::<Real>(4.0) * m
            + cos_beta
                * (l_B * (t3 * lit::<Real>(4.0) * m_J + t1 * m_B)
                    + cos_beta * lit::<Real>(4.0) * I_Bz) + cos_gamma * cos_gamma * p1
            + p2) * lit::<Real>(0.25);
        mass[(0, 1)] = l_B * sin_beta * t6;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = l_J * t6 * sin_gamma;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = t3 * m * t5;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = t4 * (t1 + t2 + d * sin_theta2) * t7;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(0, 5)] = -t4 * sin_theta1 * (d + t3 * sin_theta2);
        mass[(5, 0)] = mass[(0, 5)];
        mass[(1, 1)] = p3;
        mass[(1, 2)] = l_B * l_J * (m_J * t8 + lit::<Real>(2.0) * m * t8)
            * lit::<Real>(0.5);
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -l_B * m * (sin_theta2 * sin_beta + cos_beta * t7);
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = t1 * t6;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(1, 5)] = -l_B * t4 * (cos_theta2 * sin_beta - cos_beta * t9);
        mass[(5, 1)] = mass[(1, 5)];
        mass[(2, 2)] = p4;
        mass[(2, 3)] = -l_J * m * (sin_theta2 * sin_gamma + cos_gamma * t7);
        mass[(3, 2)] = mass[(2, 3)];
        mass[(2, 4)] = t2 * t6;
        mass[(4, 2)] = mass[(2, 4)];
        mass[(2, 5)] = -l_J * t4 * (cos_theta2 * sin_gamma - cos_gamma * t9);
        mass[(5, 2)] = mass[(2, 5)];
        mass[(3, 3)] = m;
        mass[(4, 4)] = t0 * m * t10;
        mass[(5, 5)] = m * t10;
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
        let t0 = cos_theta1 * cos_theta1;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t1 = cos_theta2 * cos_theta2;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t2 = l_B * cos_beta;
        let (sin_gamma, cos_gamma) = gamma.simd_sin_cos();
        let t3 = l_J * cos_gamma;
        let t4 = t2 + t3;
        let t5 = sin_theta2 * t4;
        let t6 = d * (lit::<Real>(1.0) - t0 * t1) + t5;
        let t7 = m * d_dot;
        let t8 = d * d;
        let t9 = cos_theta1 * m * t1 * t8;
        let t10 = sin_theta1 * t9;
        let t11 = d * m;
        let t12 = cos_theta2 * t11;
        let t13 = (t4 + d * t0 * sin_theta2) * t12;
        let t14 = t4 + d * sin_theta2;
        let t15 = m * t14 * lit::<Real>(4.0);
        let t16 = t3 + t2 * lit::<Real>(2.0);
        let t17 = lit::<Real>(0.25)
            * (l_B * (t15 + lit::<Real>(2.0) * t16 * m_J + t2 * m_B)
                + cos_beta * lit::<Real>(4.0) * I_Bz) * sin_beta;
        let t18 = sin_gamma * lit::<Real>(0.25)
            * (l_J * (t15 + t16 * m_J) + cos_gamma * lit::<Real>(4.0) * I_Jz);
        let t19 = sin_theta1 * t12;
        let t20 = t17 * alpha_dot;
        let t21 = t18 * alpha_dot;
        let t22 = t6 * m * alpha_dot;
        let t23 = theta1_dot * t14;
        let t24 = cos_theta2 * m;
        let t25 = cos_theta1 * t24;
        let t26 = m * theta2_dot;
        let t27 = sin_theta1 * (d + t5);
        let t28 = t10 * alpha_dot;
        let t29 = cos_theta1 * sin_theta2;
        let t30 = theta2_dot * t11;
        let t31 = t13 * alpha_dot;
        let t32 = l_B * sin_beta;
        let t33 = sin_theta1 * t24;
        let t34 = d_dot * t33;
        let t35 = cos_theta1 * t12;
        let t36 = theta1_dot * t35;
        let t37 = sin_theta1 * t11;
        let t38 = sin_theta2 * t37;
        let t39 = theta2_dot * t38;
        let t40 = l_J * gamma_dot;
        let t41 = cos_gamma * sin_beta - cos_beta * sin_gamma;
        let t42 = (m_J * t41 + m * lit::<Real>(2.0) * t41) * lit::<Real>(0.5);
        let t43 = alpha_dot * t33;
        let t44 = t32 * t43;
        let t45 = theta1_dot * t33;
        let t46 = l_B * (cos_theta2 * sin_beta - cos_beta * t29);
        let t47 = alpha_dot * t35;
        let t48 = t32 * t47;
        let t49 = cos_theta1 * cos_theta2;
        let t50 = alpha_dot * t38;
        let t51 = t32 * t50;
        let t52 = theta1_dot * t38;
        let t53 = l_J * sin_gamma;
        let t54 = l_B * beta_dot;
        let t55 = t43 * t53;
        let t56 = l_J * (cos_theta2 * sin_gamma - cos_gamma * t29);
        let t57 = t47 * t53;
        let t58 = t50 * t53;
        let t59 = beta_dot * t32;
        let t60 = gamma_dot * t53;
        let t61 = t1 * t11;
        let t62 = sin_theta2 * t47 + theta1_dot * t61;
        let t63 = alpha_dot * t37;
        let t64 = t24 * sin_theta2 * t8;
        let t65 = t9 * alpha_dot;
        let t66 = theta1_dot * t64;
        let mut coriolis = zeros::<Real, 6, 6>();
        coriolis[(0, 0)] = t6 * t7 + theta1_dot * t10 + theta2_dot * t13 - beta_dot * t17
            - gamma_dot * t18;
        coriolis[(0, 1)] = t2 * beta_dot * t19 - t20;
        coriolis[(0, 2)] = t3 * gamma_dot * t19 - t21;
        coriolis[(0, 3)] = t22 + t23 * t25 - t26 * t27;
        coriolis[(0, 4)] = t28 + d_dot * t14 * t25 - t19 * t23 - t14 * t29 * t30;
        coriolis[(0, 5)] = t31 - t7 * t27 - t11 * t23 * t29 - t4 * theta2_dot * t19;
        coriolis[(1, 0)] = t20 + t32 * t34 + t32 * t36 - t32 * t39;
        coriolis[(1, 2)] = l_B * t40 * t42;
        coriolis[(1, 3)] = t44 + t2 * t45 - t26 * t46;
        coriolis[(1, 4)] = t48 + t2 * t34 + t2 * t36 - t2 * t39;
        coriolis[(1, 5)] = l_B * t30 * (sin_theta2 * sin_beta + cos_beta * t49) - t51
            - t7 * t46 - t2 * t52;
        coriolis[(2, 0)] = t21 + t34 * t53 + t36 * t53 - t39 * t53;
        coriolis[(2, 1)] = -l_J * t42 * t54;
        coriolis[(2, 3)] = t55 + t3 * t45 - t26 * t56;
        coriolis[(2, 4)] = t57 + t3 * t34 + t3 * t36 - t3 * t39;
        coriolis[(2, 5)] = l_J * t30 * (sin_theta2 * sin_gamma + cos_gamma * t49) - t58
            - t7 * t56 - t3 * t52;
        coriolis[(3, 0)] = theta2_dot * t37 - t22 - t33 * t59 - t33 * t60
            - sin_theta2 * t36;
        coriolis[(3, 1)] = m * t54 * (sin_beta * t49 - sin_theta2 * cos_beta) - t44;
        coriolis[(3, 2)] = m * t40 * (sin_gamma * t49 - sin_theta2 * cos_gamma) - t55;
        coriolis[(3, 4)] = -t62;
        coriolis[(3, 5)] = t63 - t30;
        coriolis[(4, 0)] = sin_theta2 * d_dot * t35 + t9 * theta2_dot - t28 - t35 * t59
            - t35 * t60;
        coriolis[(4, 1)] = -(t48 + t19 * t59);
        coriolis[(4, 2)] = -(t57 + t19 * t60);
        coriolis[(4, 3)] = t62;
        coriolis[(4, 4)] = d_dot * t61 - theta2_dot * t64;
        coriolis[(4, 5)] = t65 - t66;
        coriolis[(5, 0)] = t38 * t59 + t38 * t60 - t31 - d_dot * t37 - theta1_dot * t9;
        coriolis[(5, 1)] = t51 - t11 * t54 * (sin_beta * t29 + cos_theta2 * cos_beta);
        coriolis[(5, 2)] = t58 - t11 * t40 * (sin_gamma * t29 + cos_theta2 * cos_gamma);
        coriolis[(5, 3)] = t30 - t63;
        coriolis[(5, 4)] = t66 - t65;
        coriolis[(5, 5)] = d_dot * t11;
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
        let p5 = params.p5;
        let p6 = params.p6;
        let p7 = params.p7;
        let p8 = params.p8;
        let cos_beta = beta.simd_cos();
        let cos_gamma = gamma.simd_cos();
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t0 = cos_theta1 * p8;
        let mut gravity = zeros::<Real, 6, 1>();
        gravity[1] = p5 * l_B * cos_beta * p6;
        gravity[2] = p6 * p7 * l_J * cos_gamma;
        gravity[3] = -cos_theta2 * t0;
        gravity[4] = cos_theta2 * p8 * d * sin_theta1;
        gravity[5] = t0 * d * sin_theta2;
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
        let p9 = params.p9;
        let p10 = params.p10;
        let p11 = params.p11;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t0 = beta_dot * sin_beta;
        let (sin_gamma, cos_gamma) = gamma.simd_sin_cos();
        let t1 = gamma_dot * sin_gamma;
        let t2 = l_J * t1;
        let t3 = l_B * t0 + t2;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t4 = sin_theta2 * d_dot;
        let t5 = l_J * cos_gamma;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t6 = l_B * cos_beta;
        let t7 = t5 + t6;
        let t8 = cos_theta2 * cos_theta1;
        let t9 = t3 * sin_theta2;
        let t10 = (t5 + t6 * lit::<Real>(2.0)) * m_J;
        let t11 = sin_theta2 * theta2_dot;
        let t12 = theta1_dot * t8 - sin_theta1 * t11;
        let t13 = cos_theta2 * sin_theta1;
        let t14 = d_dot * t13;
        let t15 = sin_theta2 * t7;
        let t16 = d_dot * t7;
        let t17 = sin_theta2 * sin_theta1;
        let t18 = sin_beta * cos_gamma - cos_beta * sin_gamma;
        let t19 = m_J * t18 + t18 * p11;
        let t20 = sin_beta * (beta_dot * cos_theta1 - theta2_dot);
        let t21 = cos_theta1 * theta2_dot;
        let t22 = beta_dot - t21;
        let t23 = theta1_dot * t13;
        let t24 = theta1_dot * t17;
        let t25 = sin_theta2 * cos_theta1;
        let t26 = sin_gamma * (gamma_dot * cos_theta1 - theta2_dot);
        let t27 = gamma_dot - t21;
        let t28 = d * p11;
        let mut mass_dot = zeros::<Real, 6, 6>();
        mass_dot[(0, 0)] = -((l_B * (cos_beta * (t3 - t4) + t0 * t5) + t5 * (t2 - t4)
            - d
                * (d_dot
                    + cos_theta2
                        * ((sin_theta2 * d * cos_theta1 * cos_theta1 + t7) * theta2_dot
                            + (d * theta1_dot * sin_theta1 - d_dot * cos_theta1) * t8)
                    - t9)) * lit::<Real>(4.0) * m
            + t0
                * (l_B * (lit::<Real>(2.0) * t10 + t6 * m_B)
                    + cos_beta * lit::<Real>(4.0) * I_Bz)
            + t1 * (l_J * t10 + cos_gamma * lit::<Real>(4.0) * I_Jz)) * lit::<Real>(0.5);
        mass_dot[(0, 1)] = (d * (sin_beta * t12 + cos_beta * beta_dot * t13)
            + sin_beta * t14) * p9;
        mass_dot[(1, 0)] = mass_dot[(0, 1)];
        mass_dot[(0, 2)] = (d * (sin_gamma * t12 + gamma_dot * cos_gamma * t13)
            + sin_gamma * t14) * p10;
        mass_dot[(2, 0)] = mass_dot[(0, 2)];
        mass_dot[(0, 3)] = -m
            * (sin_theta1 * (t7 * t11 + t3 * cos_theta2) - t7 * theta1_dot * t8);
        mass_dot[(3, 0)] = mass_dot[(0, 3)];
        mass_dot[(0, 4)] = -m
            * (d
                * (cos_theta1
                    * (theta2_dot
                        * (t15
                            + d
                                * (lit::<Real>(1.0)
                                    - lit::<Real>(2.0) * cos_theta2 * cos_theta2))
                        + cos_theta2 * (t3 - sin_theta2 * d_dot * lit::<Real>(2.0)))
                    + theta1_dot * t13 * (t7 + sin_theta2 * d)) - t8 * t16);
        mass_dot[(4, 0)] = mass_dot[(0, 4)];
        mass_dot[(0, 5)] = -m
            * (d
                * (cos_theta1 * theta1_dot * (d + t15)
                    - sin_theta1
                        * (t9 - cos_theta2 * t7 * theta2_dot - d_dot * lit::<Real>(2.0)))
                + t16 * t17);
        mass_dot[(5, 0)] = mass_dot[(0, 5)];
        mass_dot[(1, 2)] = -l_B * l_J * lit::<Real>(0.5)
            * (beta_dot * t19 - gamma_dot * t19);
        mass_dot[(2, 1)] = mass_dot[(1, 2)];
        mass_dot[(1, 3)] = p9 * (cos_theta2 * t20 - cos_beta * (sin_theta2 * t22 - t23));
        mass_dot[(3, 1)] = mass_dot[(1, 3)];
        mass_dot[(1, 4)] = -p9 * (d * (t0 * t13 - cos_beta * t12) - cos_beta * t14);
        mass_dot[(4, 1)] = mass_dot[(1, 4)];
        mass_dot[(1, 5)] = -p9
            * (d * (cos_beta * (cos_theta2 * t22 + t24) + sin_theta2 * t20)
                + d_dot * (sin_beta * cos_theta2 - cos_beta * t25));
        mass_dot[(5, 1)] = mass_dot[(1, 5)];
        mass_dot[(2, 3)] = p10
            * (cos_theta2 * t26 - cos_gamma * (sin_theta2 * t27 - t23));
        mass_dot[(3, 2)] = mass_dot[(2, 3)];
        mass_dot[(2, 4)] = -p10 * (d * (t1 * t13 - cos_gamma * t12) - cos_gamma * t14);
        mass_dot[(4, 2)] = mass_dot[(2, 4)];
        mass_dot[(2, 5)] = -p10
            * (d * (cos_gamma * (t24 + cos_theta2 * t27) + sin_theta2 * t26)
                + d_dot * (sin_gamma * cos_theta2 - cos_gamma * t25));
        mass_dot[(5, 2)] = mass_dot[(2, 5)];
        mass_dot[(4, 4)] = cos_theta2 * (d_dot * cos_theta2 - d * t11) * t28;
        mass_dot[(5, 5)] = d_dot * t28;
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
        let p0 = params.p0;
        let p1 = params.p1;
        let p2 = params.p2;
        let p3 = params.p3;
        let p4 = params.p4;
        let p5 = params.p5;
        let p7 = params.p7;
        let p9 = params.p9;
        let p10 = params.p10;
        let p11 = params.p11;
        let p12 = params.p12;
        let p13 = params.p13;
        let p14 = params.p14;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t0 = cos_theta1 * cos_theta1;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t1 = cos_theta2 * cos_theta2;
        let t2 = d * (lit::<Real>(1.0) - t0 * t1);
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t3 = l_B * cos_beta;
        let (sin_gamma, cos_gamma) = gamma.simd_sin_cos();
        let t4 = l_J * cos_gamma;
        let t5 = t3 + t4;
        let t6 = t3 * m_B;
        let t7 = cos_beta * lit::<Real>(4.0) * I_Bz;
        let t8 = d * m;
        let t9 = cos_theta2 * t8;
        let t10 = l_B * sin_theta1;
        let t11 = sin_beta * t10;
        let t12 = l_J * sin_theta1;
        let t13 = sin_gamma * t12;
        let t14 = cos_theta2 * m;
        let t15 = t5 + d * sin_theta2;
        let t16 = cos_theta1 * t9;
        let t17 = t5 * sin_theta2;
        let t18 = d + t17;
        let t19 = t8 * sin_theta1;
        let t20 = sin_beta * sin_gamma + cos_beta * cos_gamma;
        let t21 = cos_theta1 * cos_theta2;
        let t22 = sin_theta2 * sin_beta + cos_beta * t21;
        let t23 = cos_beta * t10;
        let t24 = cos_theta1 * sin_theta2;
        let t25 = cos_theta2 * sin_beta - cos_beta * t24;
        let t26 = l_B * t8;
        let t27 = sin_theta2 * sin_gamma + cos_gamma * t21;
        let t28 = cos_gamma * t12;
        let t29 = cos_theta2 * sin_gamma - cos_gamma * t24;
        let t30 = l_J * t8;
        let t31 = d * d;
        let t32 = t1 * m;
        let t33 = m * (t2 + t17);
        let t34 = t32 * cos_theta1 * t31;
        let t35 = sin_theta1 * t34;
        let t36 = t9 * (t5 + d * t0 * sin_theta2);
        let t37 = p12 * t15;
        let t38 = t4 + t3 * lit::<Real>(2.0);
        let t39 = (t7 + l_B * (t6 + t37 + lit::<Real>(2.0) * m_J * t38))
            * lit::<Real>(0.25) * sin_beta;
        let t40 = (l_J * (t37 + m_J * t38) + cos_gamma * lit::<Real>(4.0) * I_Jz)
            * lit::<Real>(0.25) * sin_gamma;
        let t41 = t39 * alpha_dot;
        let t42 = t40 * alpha_dot;
        let t43 = t33 * alpha_dot;
        let t44 = cos_theta1 * t15;
        let t45 = t14 * theta1_dot;
        let t46 = t18 * m * sin_theta1;
        let t47 = t35 * alpha_dot;
        let t48 = t14 * d_dot;
        let t49 = t9 * sin_theta1;
        let t50 = sin_theta2 * t8;
        let t51 = theta2_dot * t50;
        let t52 = t36 * alpha_dot;
        let t53 = theta1_dot * t50;
        let t54 = t16 * theta1_dot;
        let t55 = l_B * sin_beta;
        let t56 = cos_gamma * sin_beta - cos_beta * sin_gamma;
        let t57 = p14 * (m_J * t56 + p11 * t56);
        let t58 = t14 * alpha_dot;
        let t59 = t11 * t58;
        let t60 = p9 * t25;
        let t61 = t16 * alpha_dot;
        let t62 = t55 * t61;
        let t63 = alpha_dot * t50;
        let t64 = t11 * t63;
        let t65 = l_J * sin_gamma;
        let t66 = t13 * t58;
        let t67 = p10 * t29;
        let t68 = t61 * t65;
        let t69 = t13 * t63;
        let t70 = t11 * beta_dot;
        let t71 = t13 * gamma_dot;
        let t72 = t1 * t8;
        let t73 = sin_theta2 * t61 + theta1_dot * t72;
        let t74 = t19 * alpha_dot;
        let t75 = t8 * theta2_dot;
        let t76 = sin_theta2 * t31;
        let t77 = t34 * alpha_dot;
        let t78 = t45 * t76;
        let t79 = cos_theta1 * g;
        let mut mass = zeros::<Real, 6, 6>();
        mass[(0, 0)] = ((d * (t2 + t5 * sin_theta2 * lit::<Real>(2.0))
            + t3 * (t3 + t4 * lit::<Real>(2.0)) + p0 * cos_gamma * cos_gamma) * p12
            + cos_beta * (l_B * (t5 * lit::<Real>(4.0) * m_J + t6) + t7)
            + cos_gamma * cos_gamma * p1 + p2) * lit::<Real>(0.25);
        mass[(0, 1)] = t9 * t11;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = t9 * t13;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = t5 * sin_theta1 * t14;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = t15 * t16;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(0, 5)] = -t18 * t19;
        mass[(5, 0)] = mass[(0, 5)];
        mass[(1, 1)] = p3;
        mass[(1, 2)] = (m_J * t20 + t20 * p11) * p14;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -t22 * p9;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = t9 * t23;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(1, 5)] = -t25 * t26;
        mass[(5, 1)] = mass[(1, 5)];
        mass[(2, 2)] = p4;
        mass[(2, 3)] = -t27 * p10;
        mass[(3, 2)] = mass[(2, 3)];
        mass[(2, 4)] = t9 * t28;
        mass[(4, 2)] = mass[(2, 4)];
        mass[(2, 5)] = -t29 * t30;
        mass[(5, 2)] = mass[(2, 5)];
        mass[(3, 3)] = m;
        mass[(4, 4)] = t31 * t32;
        mass[(5, 5)] = m * t31;
        let mut coriolis = zeros::<Real, 6, 6>();
        coriolis[(0, 0)] = d_dot * t33 + theta1_dot * t35 + theta2_dot * t36
            - beta_dot * t39 - gamma_dot * t40;
        coriolis[(0, 1)] = t9 * t23 * beta_dot - t41;
        coriolis[(0, 2)] = t9 * t28 * gamma_dot - t42;
        coriolis[(0, 3)] = t43 + t44 * t45 - theta2_dot * t46;
        coriolis[(0, 4)] = t47 + t44 * t48 - t15 * theta1_dot * t49 - t44 * t51;
        coriolis[(0, 5)] = t52 - d_dot * t46 - t44 * t53 - t5 * theta2_dot * t49;
        coriolis[(1, 0)] = t41 + t11 * t48 + t54 * t55 - t11 * t51;
        coriolis[(1, 2)] = gamma_dot * t57;
        coriolis[(1, 3)] = t59 + t23 * t45 - theta2_dot * t60;
        coriolis[(1, 4)] = t62 + t23 * t48 + t3 * t54 - t23 * t51;
        coriolis[(1, 5)] = t22 * t26 * theta2_dot - t64 - d_dot * t60 - t23 * t53;
        coriolis[(2, 0)] = t42 + t13 * t48 + t54 * t65 - t13 * t51;
        coriolis[(2, 1)] = -beta_dot * t57;
        coriolis[(2, 3)] = t66 + t28 * t45 - theta2_dot * t67;
        coriolis[(2, 4)] = t68 + t28 * t48 + t4 * t54 - t28 * t51;
        coriolis[(2, 5)] = t27 * t30 * theta2_dot - t69 - d_dot * t67 - t28 * t53;
        coriolis[(3, 0)] = t19 * theta2_dot - t43 - t14 * t70 - t14 * t71
            - sin_theta2 * t54;
        coriolis[(3, 1)] = p9 * beta_dot * (sin_beta * t21 - cos_beta * sin_theta2)
            - t59;
        coriolis[(3, 2)] = p10 * gamma_dot * (sin_gamma * t21 - cos_gamma * sin_theta2)
            - t66;
        coriolis[(3, 4)] = -t73;
        coriolis[(3, 5)] = t74 - t75;
        coriolis[(4, 0)] = sin_theta2 * t16 * d_dot + t34 * theta2_dot - t47
            - t16 * beta_dot * t55 - t16 * gamma_dot * t65;
        coriolis[(4, 1)] = -(t62 + t9 * t70);
        coriolis[(4, 2)] = -(t68 + t9 * t71);
        coriolis[(4, 3)] = t73;
        coriolis[(4, 4)] = d_dot * t72 - t14 * theta2_dot * t76;
        coriolis[(4, 5)] = t77 - t78;
        coriolis[(5, 0)] = t50 * t70 + t50 * t71 - t52 - t19 * d_dot - theta1_dot * t34;
        coriolis[(5, 1)] = t64
            - t26 * beta_dot * (sin_beta * t24 + cos_theta2 * cos_beta);
        coriolis[(5, 2)] = t69
            - t30 * gamma_dot * (sin_gamma * t24 + cos_theta2 * cos_gamma);
        coriolis[(5, 3)] = t75 - t74;
        coriolis[(5, 4)] = t78 - t77;
        coriolis[(5, 5)] = t8 * d_dot;
        let mut gravity = zeros::<Real, 6, 1>();
        gravity[1] = t3 * lit::<Real>(0.5) * p5 * g;
        gravity[2] = cos_gamma * g * p13 * p7;
        gravity[3] = -t14 * t79;
        gravity[4] = t49 * g;
        gravity[5] = t50 * t79;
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
        let p0 = params.p0;
        let p1 = params.p1;
        let p2 = params.p2;
        let p3 = params.p3;
        let p4 = params.p4;
        let p5 = params.p5;
        let p6 = params.p6;
        let p7 = params.p7;
        let p11 = params.p11;
        let p12 = params.p12;
        let p15 = params.p15;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t0 = cos_theta1 * cos_theta1;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t1 = cos_theta2 * cos_theta2;
        let t2 = d * (lit::<Real>(1.0) - t0 * t1);
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t3 = l_B * cos_beta;
        let (sin_gamma, cos_gamma) = gamma.simd_sin_cos();
        let t4 = l_J * cos_gamma;
        let t5 = t3 + t4;
        let t6 = sin_theta2 * lit::<Real>(2.0);
        let t7 = t3 * m_B;
        let t8 = cos_beta * lit::<Real>(4.0) * I_Bz;
        let t9 = d * m;
        let t10 = cos_theta2 * t9;
        let t11 = sin_theta1 * t10;
        let t12 = l_B * sin_beta;
        let t13 = l_J * sin_gamma;
        let t14 = cos_theta2 * m;
        let t15 = t5 + d * sin_theta2;
        let t16 = t5 * sin_theta2;
        let t17 = d + t16;
        let t18 = sin_beta * sin_gamma + cos_beta * cos_gamma;
        let t19 = cos_theta1 * cos_theta2;
        let t20 = l_B * (sin_theta2 * sin_beta + cos_beta * t19);
        let t21 = cos_theta1 * sin_theta2;
        let t22 = l_B * (cos_theta2 * sin_beta - cos_beta * t21);
        let t23 = l_J * (sin_theta2 * sin_gamma + cos_gamma * t19);
        let t24 = l_J * (cos_theta2 * sin_gamma - cos_gamma * t21);
        let t25 = d * d;
        let t26 = t25 * t1 * m;
        let t27 = t2 + t16;
        let t28 = lit::<Real>(2.0) * alpha_dot;
        let t29 = cos_theta1 * theta1_dot;
        let t30 = sin_theta1 * t28;
        let t31 = t5 + d * t0 * sin_theta2;
        let t32 = t10 * t28;
        let t33 = l_B * beta_dot;
        let t34 = beta_dot * t33;
        let t35 = t11 * t34;
        let t36 = l_J * gamma_dot;
        let t37 = gamma_dot * t36;
        let t38 = t11 * t37;
        let t39 = lit::<Real>(2.0) * d_dot;
        let t40 = t15 * t29;
        let t41 = lit::<Real>(0.25) * t28;
        let t42 = p12 * t15;
        let t43 = t4 + t3 * lit::<Real>(2.0);
        let t44 = sin_beta * (t8 + l_B * (t7 + t42 + lit::<Real>(2.0) * m_J * t43));
        let t45 = sin_gamma
            * (l_J * (t42 + m_J * t43) + cos_gamma * lit::<Real>(4.0) * I_Jz);
        let t46 = m * theta2_dot;
        let t47 = sin_theta1 * t39;
        let t48 = t9 * theta2_dot;
        let t49 = t6 * t48;
        let t50 = alpha_dot * lit::<Real>(0.25) * alpha_dot;
        let t51 = t14 * t30;
        let t52 = d_dot * t51;
        let t53 = t29 * t32;
        let t54 = cos_gamma * sin_beta - cos_beta * sin_gamma;
        let t55 = m_J * t54 + p11 * t54;
        let t56 = t14 * theta1_dot;
        let t57 = t47 * t56;
        let t58 = t29 * t10 * theta1_dot;
        let t59 = theta2_dot * t48;
        let t60 = sin_theta2 * t30;
        let t61 = t48 * t60;
        let t62 = t39 * t46;
        let t63 = t49 * sin_theta1 * theta1_dot;
        let t64 = sin_beta * t33;
        let t65 = sin_gamma * t36;
        let t66 = t9 * t1 * theta1_dot;
        let t67 = t26 * t28;
        let t68 = cos_theta1 * t32;
        let t69 = t25 * t56;
        let t70 = t9 * t60;
        let mut mass = zeros::<Real, 6, 6>();
        mass[(0, 0)] = ((d * (t2 + t5 * t6) + t3 * (t3 + t4 * lit::<Real>(2.0))
            + p0 * cos_gamma * cos_gamma) * p12
            + cos_beta * (l_B * (t5 * lit::<Real>(4.0) * m_J + t7) + t8)
            + cos_gamma * cos_gamma * p1 + p2) * lit::<Real>(0.25);
        mass[(0, 1)] = t11 * t12;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = t11 * t13;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = t5 * sin_theta1 * t14;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = cos_theta1 * t10 * t15;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(0, 5)] = -sin_theta1 * t9 * t17;
        mass[(5, 0)] = mass[(0, 5)];
        mass[(1, 1)] = p3;
        mass[(1, 2)] = l_J * (m_J * t18 + t18 * p11) * p15;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -m * t20;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = t3 * t11;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(1, 5)] = -t9 * t22;
        mass[(5, 1)] = mass[(1, 5)];
        mass[(2, 2)] = p4;
        mass[(2, 3)] = -m * t23;
        mass[(3, 2)] = mass[(2, 3)];
        mass[(2, 4)] = t4 * t11;
        mass[(4, 2)] = mass[(2, 4)];
        mass[(2, 5)] = -t9 * t24;
        mass[(5, 2)] = mass[(2, 5)];
        mass[(3, 3)] = m;
        mass[(4, 4)] = t26;
        mass[(5, 5)] = m * t25;
        let mut coriolis_force = zeros::<Real, 6, 1>();
        coriolis_force[0] = m * t27 * d_dot * t28 + t26 * t29 * t30
            + t31 * theta2_dot * t32 + cos_beta * t35 + cos_gamma * t38 + t14 * t39 * t40
            - beta_dot * t41 * t44 - gamma_dot * t41 * t45 - t17 * t46 * t47
            - t11 * theta1_dot * t15 * theta1_dot - t40 * t49
            - t11 * theta2_dot * t5 * theta2_dot;
        coriolis_force[1] = t44 * t50 + t12 * t52 + t12 * t53 + p15 * t37 * t55
            + t3 * t57 + t3 * t58 + t20 * t59 - t12 * t61 - t22 * t62 - t3 * t63;
        coriolis_force[2] = t45 * t50 + t13 * t52 + t13 * t53 + t4 * t57 + t4 * t58
            + t23 * t59 - t13 * t61 - l_J * t34 * t55 * lit::<Real>(0.5) - t24 * t62
            - t4 * t63;
        coriolis_force[3] = t30 * t48
            + m * t34 * (sin_beta * t19 - cos_beta * sin_theta2)
            + m * t37 * (sin_gamma * t19 - cos_gamma * sin_theta2) - t59
            - t27 * alpha_dot * m * alpha_dot - t51 * t64 - t51 * t65 - sin_theta2 * t53
            - theta1_dot * t66;
        coriolis_force[4] = t21 * d_dot * t32 + cos_theta1 * theta2_dot * t67 + t39 * t66
            - sin_theta1 * t26 * alpha_dot * cos_theta1 * alpha_dot - t64 * t68
            - t65 * t68 - sin_beta * t35 - sin_gamma * t38 - t6 * theta2_dot * t69;
        coriolis_force[5] = t64 * t70 + t65 * t70 + t39 * t48
            + sin_theta2 * theta1_dot * t69 - t10 * alpha_dot * alpha_dot * t31
            - t9 * d_dot * t30 - t29 * t67
            - t9 * t34 * (sin_beta * t21 + cos_theta2 * cos_beta)
            - t9 * t37 * (sin_gamma * t21 + cos_theta2 * cos_gamma);
        let mut gravity = zeros::<Real, 6, 1>();
        gravity[1] = t3 * p5 * p6;
        gravity[2] = t4 * p6 * p7;
        gravity[3] = -cos_theta1 * t14 * g;
        gravity[4] = t11 * g;
        gravity[5] = t9 * t21 * g;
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
        let p5 = params.p5;
        let p6 = params.p6;
        let p7 = params.p7;
        let p8 = params.p8;
        let sin_beta = beta.simd_sin();
        let sin_gamma = gamma.simd_sin();
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t0 = sin_theta1 * p8;
        let t1 = p8 * cos_theta1;
        let t2 = cos_theta2 * t1 * d;
        let mut stiffness = zeros::<Real, 6, 6>();
        stiffness[(1, 1)] = -p5 * l_B * sin_beta * p6;
        stiffness[(2, 2)] = -p6 * p7 * l_J * sin_gamma;
        stiffness[(3, 4)] = cos_theta2 * t0;
        stiffness[(4, 3)] = stiffness[(3, 4)];
        stiffness[(3, 5)] = sin_theta2 * t1;
        stiffness[(5, 3)] = stiffness[(3, 5)];
        stiffness[(4, 4)] = t2;
        stiffness[(4, 5)] = -t0 * sin_theta2 * d;
        stiffness[(5, 4)] = stiffness[(4, 5)];
        stiffness[(5, 5)] = t2;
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
        let p1 = params.p1;
        let p2 = params.p2;
        let p16 = params.p16;
        let p17 = params.p17;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t0 = l_B * cos_beta;
        let (sin_gamma, cos_gamma) = gamma.simd_sin_cos();
        let t1 = l_J * cos_gamma;
        let t2 = t0 + t1;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t3 = lit::<Real>(2.0) * sin_theta1;
        let t4 = cos_theta2 * cos_theta1;
        let t5 = l_B * beta_dot;
        let t6 = l_J * gamma_dot;
        let t7 = sin_theta2 * cos_theta1;
        let t8 = lit::<Real>(2.0) * t6;
        let t9 = cos_theta2 * theta1_dot;
        let t10 = sin_beta * sin_gamma + cos_beta * cos_gamma;
        let t11 = lit::<Real>(2.0) * d_dot;
        let t12 = t3 * cos_theta2 * d_dot;
        ((d
            * (alpha_dot
                * (sin_theta2 * lit::<Real>(2.0)
                    * (alpha_dot * t2 - t2 * sin_theta1 * theta2_dot)
                    + d * (alpha_dot - theta2_dot * t3)
                    - cos_theta2
                        * (cos_theta1
                            * (d * alpha_dot * t4
                                - lit::<Real>(2.0) * (t0 + t1 + d * sin_theta2)
                                    * theta1_dot) - t3 * (sin_beta * t5 + sin_gamma * t6)))
                + theta2_dot
                    * (d * theta2_dot
                        - lit::<Real>(2.0) * t5 * (cos_theta2 * sin_beta - cos_beta * t7)
                        - (cos_theta2 * sin_gamma - cos_gamma * t7) * t8)
                + t9 * (t3 * (cos_beta * t5 + cos_gamma * t6) + d * t9))
            + l_B
                * (beta_dot
                    * (t5 + t8 * t10 - (sin_theta2 * sin_beta + cos_beta * t4) * t11)
                    + alpha_dot * cos_beta
                        * (alpha_dot * (t0 + lit::<Real>(2.0) * t1) + t12))
            + l_J
                * (gamma_dot * (t6 - t11 * (sin_theta2 * sin_gamma + cos_gamma * t4))
                    + alpha_dot * cos_gamma * (t12 + alpha_dot * t1)) + d_dot * d_dot)
            * lit::<Real>(4.0) * m
            + alpha_dot * alpha_dot
                * (cos_beta
                    * (l_B * (t2 * p16 + l_B * cos_beta * m_B)
                        + cos_beta * lit::<Real>(4.0) * I_Bz)
                    + cos_gamma * cos_gamma * p1 + p2)
            + beta_dot
                * (l_B * (p16 * (t5 + t6 * t10) + t5 * m_B)
                    + beta_dot * lit::<Real>(4.0) * I_B) + p17 * gamma_dot * gamma_dot)
            * lit::<Real>(0.125)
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
        let p18 = params.p18;
        let cos_theta1 = theta1.simd_cos();
        let cos_theta2 = theta2.simd_cos();
        let sin_beta = beta.simd_sin();
        let t0 = l_B * sin_beta;
        let sin_gamma = gamma.simd_sin();
        let t1 = l_J * sin_gamma;
        -((d * cos_theta1 * cos_theta2 - t0 - t1) * lit::<Real>(2.0) * m + p18
            - (t1 + t0 * lit::<Real>(2.0)) * m_J - t0 * m_B) * g * lit::<Real>(0.5)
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
        let p1 = params.p1;
        let p12 = params.p12;
        let p19 = params.p19;
        let p20 = params.p20;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t0 = beta_dot * sin_beta;
        let t1 = l_B * t0;
        let (sin_gamma, cos_gamma) = gamma.simd_sin_cos();
        let t2 = gamma_dot * sin_gamma;
        let t3 = l_J * t2;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t4 = t1 + t3 - sin_theta2 * d_dot;
        let t5 = alpha_dot * lit::<Real>(2.0);
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t6 = cos_theta1 * cos_theta2;
        let t7 = theta1_dot * t6;
        let t8 = sin_theta2 * theta2_dot;
        let t9 = d_dot * lit::<Real>(2.0);
        let t10 = l_B * cos_beta;
        let t11 = l_J * cos_gamma;
        let t12 = cos_theta2 * sin_theta1;
        let t13 = d_ddot * t12;
        let t14 = t2 * t5;
        let t15 = alpha_dot - sin_theta1 * theta2_dot;
        let t16 = t6 * d;
        let t17 = t10 + t11 + sin_theta2 * d;
        let t18 = beta_dot * beta_dot;
        let t19 = theta2_dot * theta2_dot;
        let t20 = sin_beta * beta_ddot;
        let t21 = gamma_dot * gamma_dot;
        let t22 = sin_gamma * gamma_ddot;
        let t23 = lit::<Real>(2.0) * theta2_dot;
        let t24 = t10 + t11;
        let t25 = alpha_dot * t6;
        let t26 = lit::<Real>(2.0) * theta1_dot;
        let t27 = cos_theta1 * theta2_dot * t26 + sin_theta1 * theta2_ddot;
        let t28 = t27 - lit::<Real>(2.0) * alpha_ddot;
        let t29 = t0 * t5;
        let t30 = alpha_ddot * t24;
        let t31 = t29 - cos_beta * alpha_ddot;
        let t32 = l_J * (t22 + cos_gamma * t21);
        let t33 = alpha_dot - sin_theta1 * t23;
        let t34 = sin_theta1 * alpha_ddot - theta2_ddot;
        let t35 = alpha_dot * t24;
        let t36 = cos_theta2 * t9;
        let t37 = d
            * (alpha_dot * (sin_theta2 * t33 + t6 * t26) + cos_theta2 * t34
                + sin_theta2 * t19) + alpha_dot * (t35 + t9 * t12)
            - (theta2_dot * t36 + sin_theta2 * d_ddot);
        let t38 = sin_gamma * t21 - cos_gamma * gamma_ddot;
        let t39 = l_J * t38 - g;
        let t40 = t8 * t26 - cos_theta2 * theta1_ddot;
        let t41 = theta1_dot * theta1_dot;
        let t42 = t6 * d_ddot
            + d
                * (sin_theta1 * t40
                    - cos_theta1 * (cos_theta2 * (t19 + t41) + sin_theta2 * theta2_ddot))
            - t9 * (theta1_dot * t12 + cos_theta1 * t8);
        let t43 = alpha_dot * alpha_dot;
        let t44 = t22 + cos_gamma * (t21 + t43);
        let t45 = cos_beta * sin_beta;
        let t46 = l_B * (beta_ddot + t43 * t45);
        let t47 = l_B * (t20 + cos_beta * t18);
        let t48 = l_B * (sin_beta * t18 - cos_beta * beta_ddot);
        let t49 = t18 + t43;
        let t50 = sin_gamma * cos_gamma;
        let t51 = t39 + t48;
        let t52 = cos_theta2 * d;
        let t53 = sin_theta1 * (t5 * (t1 + t3) - t30) + t41 * t52;
        let t54 = alpha_dot * sin_theta1;
        let mut tau = zeros::<Real, 6, 1>();
        tau[0] = -((l_B
            * (cos_beta
                * (t4 * t5 - (t7 - sin_theta1 * t8) * t9
                    - alpha_ddot * (t10 + lit::<Real>(2.0) * t11) - t13) + t0 * t5 * t11)
            + t11
                * (l_J * (t14 - alpha_ddot * cos_gamma) - t13
                    - t9 * (t7 + sin_theta2 * t15))
            - d
                * (cos_theta2
                    * (sin_theta1
                        * (theta1_dot * (t5 * t16 - theta1_dot * t17)
                            + l_B * (cos_beta * (t18 - t19) + t20)
                            + l_J * (cos_gamma * (t21 - t19) + t22))
                        + cos_theta1
                            * (d
                                * ((sin_theta2 * alpha_dot * cos_theta1
                                    + theta1_dot * cos_theta2) * t23 + sin_theta2 * theta1_ddot
                                    - t6 * alpha_ddot) + theta1_ddot * t24
                                - t9 * (t25 - sin_theta2 * theta1_dot))
                        + t5 * theta2_dot * t24) + t9 * t15
                    - sin_theta2
                        * (l_B * (cos_beta * t28 + t29) + l_J * (t14 + cos_gamma * t28))
                    - d * (t27 - alpha_ddot))) * p12
            + cos_beta
                * (l_B
                    * (lit::<Real>(4.0) * (alpha_dot * (t3 + t0 * p19) - t30) * m_J
                        + l_B * t31 * m_B) + lit::<Real>(4.0) * t31 * I_Bz)
            + cos_gamma
                * (t5 * (t2 * p1 + t0 * l_J * p19 * m_J) - alpha_ddot * cos_gamma * p1)
            - alpha_ddot * lit::<Real>(4.0) * I_tot) * lit::<Real>(0.25);
        tau[1] = lit::<Real>(0.25)
            * (l_B
                * (p12
                    * (sin_beta * (t32 + t37) + l_B * beta_ddot - cos_beta * (t39 + t42))
                    + lit::<Real>(2.0) * m_J
                        * (l_J * (sin_beta * t44 - cos_beta * t38)
                            + lit::<Real>(2.0) * (t46 + cos_beta * g))
                    + m_B * (t46 + cos_beta * p20))
                + lit::<Real>(4.0) * (I_Bz * t43 * t45 + beta_ddot * I_B));
        tau[2] = lit::<Real>(0.25)
            * (l_J
                * (p12
                    * (sin_gamma * (t37 + t47) + l_J * gamma_ddot
                        - cos_gamma * (t42 + t48 - g))
                    + m_J
                        * (p19
                            * (cos_beta * (sin_gamma * t49 + cos_gamma * beta_ddot)
                                - sin_beta * (cos_gamma * t18 - sin_gamma * beta_ddot))
                            + l_J * (gamma_ddot + t43 * t50) + cos_gamma * p20))
                + lit::<Real>(4.0) * (t43 * t50 * I_Jz + gamma_ddot * I_J));
        tau[3] = -m
            * (cos_theta2
                * (cos_theta1 * (alpha_dot * d * (sin_theta2 * t26 - t25) - t51) + t53)
                + sin_theta2 * (l_B * (t20 + cos_beta * t49) + l_J * t44)
                + d * (t19 + alpha_dot * t33) - d_ddot);
        tau[4] = -m * t52
            * (sin_theta1 * t51 + d * t40
                - cos_theta1
                    * (alpha_ddot * t17
                        - alpha_dot * (t4 * lit::<Real>(2.0) + t52 * (t54 - t23)))
                - theta1_dot * t36);
        tau[5] = -d * m
            * (sin_theta2 * (cos_theta1 * (t51 + t16 * t43) - t53)
                + cos_theta2 * (t32 + t47 + alpha_dot * (t35 + t16 * t26)) + d * t34
                + t9 * (t54 - theta2_dot));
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
        let p7 = params.p7;
        let p9 = params.p9;
        let p10 = params.p10;
        let p11 = params.p11;
        let p12 = params.p12;
        let p19 = params.p19;
        let p20 = params.p20;
        let p21 = params.p21;
        let p22 = params.p22;
        let p23 = params.p23;
        let p24 = params.p24;
        let p25 = params.p25;
        let p26 = params.p26;
        let p27 = params.p27;
        let t0 = beta_dot * beta_dot;
        let t1 = theta1_dot * theta1_dot;
        let t2 = theta2_dot * theta2_dot;
        let t3 = t1 + t2;
        let t4 = t0 - t3;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t5 = alpha_dot * lit::<Real>(2.0);
        let t6 = theta2_dot * t5 + cos_theta1 * theta1_ddot;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t7 = theta1_dot * lit::<Real>(2.0);
        let t8 = theta2_dot * t7;
        let t9 = sin_theta1 * theta2_ddot;
        let t10 = cos_theta1 * t8 + t9;
        let t11 = lit::<Real>(2.0) * alpha_ddot;
        let t12 = t10 - t11;
        let t13 = t12 * sin_theta2;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t14 = alpha_ddot * cos_beta;
        let t15 = theta2_dot * sin_theta1;
        let t16 = alpha_dot - t15;
        let t17 = cos_theta1 * cos_theta2;
        let t18 = theta1_dot * t17;
        let t19 = sin_theta2 * t16 + t18;
        let t20 = lit::<Real>(2.0) * d_dot;
        let t21 = sin_theta1 * cos_theta2;
        let t22 = d_ddot * t21;
        let t23 = t19 * t20 + t22;
        let (sin_gamma, cos_gamma) = gamma.simd_sin_cos();
        let t24 = alpha_dot * sin_gamma;
        let t25 = sin_theta2 * d;
        let t26 = p19 * cos_beta;
        let t27 = cos_gamma * l_J;
        let t28 = cos_theta2 * d;
        let t29 = sin_theta1 * t28;
        let t30 = t26 + t27;
        let t31 = t30 * p21;
        let t32 = l_B * cos_beta * m_B;
        let t33 = t31 + t32;
        let t34 = lit::<Real>(1.0) - lit::<Real>(2.0) * cos_beta * cos_beta;
        let t35 = gamma_dot * sin_gamma;
        let t36 = alpha_dot * t34;
        let t37 = gamma_dot * gamma_dot;
        let t38 = t37 - t3;
        let t39 = beta_dot * sin_beta;
        let t40 = l_B * cos_beta;
        let t41 = lit::<Real>(2.0) * t27;
        let t42 = lit::<Real>(1.0) - lit::<Real>(2.0) * cos_gamma * cos_gamma;
        let t43 = alpha_ddot * sin_gamma;
        let t44 = alpha_dot * t42;
        let t45 = alpha_dot * lit::<Real>(4.0);
        let t46 = cos_theta1 * t28;
        let t47 = t27 + t40;
        let t48 = lit::<Real>(2.0) * t25 + t47;
        let t49 = sin_beta * beta_ddot;
        let t50 = sin_gamma * gamma_ddot;
        let t51 = cos_theta1 * sin_theta2;
        let t52 = alpha_dot * t51 + theta1_dot * cos_theta2;
        let t53 = theta2_dot * lit::<Real>(2.0);
        let t54 = theta1_ddot * sin_theta2;
        let t55 = alpha_ddot * t17;
        let t56 = theta1_ddot * t47;
        let t57 = alpha_dot * t17;
        let t58 = theta1_dot * sin_theta2;
        let t59 = t57 - t58;
        let t60 = theta2_dot * t47;
        let t61 = t5 * t60;
        let t62 = t5 * t39;
        let t63 = t5 * t35;
        let t64 = sin_theta1 * sin_theta2;
        let t65 = t18 - theta2_dot * t64;
        let t66 = d_dot * t21;
        let t67 = l_B * (t49 + t4 * cos_beta) + l_J * (t50 + cos_gamma * t38);
        let t68 = t25 + t47;
        let t69 = theta2_dot * t28;
        let t70 = sin_theta2 * d_dot;
        let t71 = d + sin_theta2 * t47;
        let t72 = theta1_dot * sin_theta1;
        let t73 = cos_theta1 * d_dot;
        let t74 = d_ddot * t47;
        let t75 = theta1_dot * t47;
        let t76 = theta1_dot * t46;
        let t77 = cos_theta1 * alpha_ddot;
        let t78 = t5 * cos_theta1;
        let t79 = d_dot * t78;
        let t80 = lit::<Real>(2.0) * cos_theta2;
        let t81 = theta1_ddot + theta2_dot * t78;
        let t82 = t9 - t11;
        let t83 = t1 * lit::<Real>(2.0);
        let t84 = alpha_dot * t47;
        let t85 = sin_theta1 * t60;
        let t86 = t20 * t21;
        let t87 = l_J * (t50 + cos_gamma * t37);
        let t88 = alpha_dot - sin_theta1 * t53;
        let t89 = sin_theta1 * alpha_ddot;
        let t90 = t89 - theta2_ddot;
        let t91 = alpha_dot * (sin_theta2 * t88 + t7 * t17) + cos_theta2 * t90
            + t2 * sin_theta2;
        let t92 = sin_theta2 * d_ddot - (d * t91 - theta2_dot * cos_theta2 * t20);
        let t93 = sin_gamma * t37 - cos_gamma * gamma_ddot;
        let t94 = l_J * t93 - g;
        let t95 = theta2_dot * t51 + theta1_dot * t21;
        let t96 = t8 * sin_theta2 - theta1_ddot * cos_theta2;
        let t97 = t3 * cos_theta2 + theta2_ddot * sin_theta2;
        let t98 = sin_theta1 * t96 - cos_theta1 * t97;
        let t99 = t20 * t95 - (t17 * d_ddot + d * t98);
        let t100 = alpha_dot * alpha_dot;
        let t101 = l_B * alpha_dot * t36;
        let t102 = t37 + t100;
        let t103 = t50 + cos_gamma * t102;
        let t104 = alpha_dot * alpha_dot * p7;
        let t105 = cos_gamma * p7;
        let t106 = sin_gamma * p7;
        let t107 = sin_theta1 * t97 + cos_theta1 * t96;
        let t108 = t5 * t95 - t55;
        let t109 = alpha_dot * sin_beta;
        let t110 = cos_beta * t65 + t17 * t109;
        let t111 = sin_theta2 * t90 - alpha_dot * (cos_theta2 * t88 - t7 * t51)
            - t2 * cos_theta2;
        let t112 = cos_theta1 * (t3 * sin_theta2 - cos_theta2 * theta2_ddot)
            + sin_theta1 * (t54 + cos_theta2 * t8);
        let t113 = sin_theta1 * alpha_dot;
        let t114 = t113 - theta2_dot;
        let t115 = sin_beta * t114 + cos_beta * t72;
        let t116 = theta2_dot * cos_beta;
        let t117 = sin_theta2 * t115 - t17 * t116;
        let t118 = cos_theta2 * sin_beta - cos_beta * t51;
        let t119 = l_B * (t49 + t0 * cos_beta);
        let t120 = l_B * (t0 * sin_beta - cos_beta * beta_ddot);
        let t121 = t0 + t100;
        let t122 = cos_gamma * t65 + t17 * t24;
        let t123 = sin_gamma * t114 + cos_gamma * t72;
        let t124 = theta2_dot * cos_gamma;
        let t125 = sin_theta2 * t123 - t17 * t124;
        let t126 = cos_theta2 * sin_gamma - cos_gamma * t51;
        let t127 = sin_theta1 * t5;
        let t128 = beta_dot * (t127 - beta_dot * cos_theta1);
        let t129 = t89 - cos_theta1 * beta_ddot;
        let t130 = gamma_dot * (t127 - cos_theta1 * gamma_dot);
        let t131 = t89 - cos_theta1 * gamma_ddot;
        let t132 = cos_theta1 * cos_theta1;
        let t133 = cos_theta2 * cos_theta2;
        let t134 = alpha_dot * (lit::<Real>(1.0) - t132 * t133);
        let t135 = theta1_dot * sin_theta2 * t17;
        let t136 = t5 * d;
        let t137 = t94 + t120;
        let t138 = l_J * t35;
        let t139 = l_B * t39 + t138;
        let t140 = alpha_ddot * t47;
        let t141 = t5 * t139 - t140;
        let t142 = cos_theta1 * t141;
        let t143 = d * t78;
        let t144 = t137 + lit::<Real>(2.0) * t46 * t100;
        let t145 = cos_theta1 * t144;
        let t146 = sin_theta1 * t141 + t28 * t83;
        let t147 = sin_theta2 * (t145 - t146)
            + cos_theta2 * (t87 + t119 + alpha_dot * (t84 + lit::<Real>(4.0) * t76));
        let t148 = beta_dot * sin_theta1;
        let t149 = beta_dot * cos_beta;
        let t150 = sin_theta1 * gamma_dot;
        let t151 = t70 - t139;
        let t152 = lit::<Real>(2.0) * t133;
        let t153 = lit::<Real>(1.0) - t152;
        let t154 = sin_theta1 * t144;
        let t155 = d * m;
        let t156 = t47 + t25 * t132;
        let t157 = sin_theta2 * t139;
        let t158 = cos_beta * p22;
        let t159 = t30 * m_J;
        let t160 = cos_gamma * p23;
        let t161 = t68 * p12;
        let t162 = t31 + t32 + t161;
        let t163 = t29 * p12;
        let t164 = theta1_dot * t68;
        let t165 = d_dot * t47;
        let t166 = alpha_dot * t156;
        let t167 = cos_gamma * sin_beta - cos_beta * sin_gamma;
        let t168 = p24 * (m_J * t167 + p11 * t167);
        let t169 = t28 * p11;
        let t170 = t52 * t169;
        let t171 = d * p11;
        let t172 = t114 * t171;
        let t173 = alpha_dot * cos_theta1;
        let t174 = cos_theta2 * p11 * t59 * d * d;
        let mut dtau_dq = zeros::<Real, 6, 6>();
        dtau_dq[(0, 1)] = -(l_B
            * (((((t4 * sin_theta1 + t6) * cos_theta2 - t13) * d + p19 * t14 + t23
                - lit::<Real>(2.0) * (gamma_dot * t24 - alpha_ddot * cos_gamma) * l_J)
                * sin_beta + beta_dot * t5 * (cos_beta * (t25 + t26 + t27) - l_B)
                - cos_beta * beta_ddot * t29) * p11 + alpha_ddot * sin_beta * t33
                - alpha_dot
                    * (beta_dot
                        * (l_B * (m_B * t34 + t34 * m_J * lit::<Real>(4.0))
                            - cos_beta * t27 * p21) + l_J * sin_beta * p21 * t35))
            - (beta_dot * t36 - t14 * sin_beta) * p22) * lit::<Real>(0.5);
        dtau_dq[(0, 2)] = -lit::<Real>(0.5)
            * (l_J
                * (p11
                    * (sin_gamma
                        * (t23 + d * (cos_theta2 * (t6 + sin_theta1 * t38) - t13)
                            + t11 * t27 - p19 * (alpha_dot * t39 - t14))
                        + t5 * gamma_dot * (cos_gamma * (t25 + t40 + t41) - l_J)
                        - cos_gamma * t29 * gamma_ddot)
                    - m_J
                        * (alpha_dot
                            * (p19 * sin_gamma * t39
                                - gamma_dot * (p19 * cos_beta * cos_gamma - l_J * t42))
                            - t30 * t43)) - (gamma_dot * t44 - cos_gamma * t43) * p23);
        dtau_dq[(0, 3)] = m
            * (cos_theta2
                * (sin_theta1
                    * (theta1_dot * (t45 * t46 - theta1_dot * t48)
                        + l_B * (cos_beta * (t0 - t2) + t49)
                        + l_J * (cos_gamma * (t37 - t2) + t50))
                    + cos_theta1
                        * (lit::<Real>(2.0) * d * (t52 * t53 + t54 - t55) + t56
                            - t20 * t59) + t61)
                - sin_theta2
                    * (l_B * (t12 * cos_beta + t62) + l_J * (t12 * cos_gamma + t63))
                - lit::<Real>(2.0) * (d * (t10 - alpha_ddot) - t16 * d_dot));
        dtau_dq[(0, 4)] = m
            * (d
                * (cos_theta2
                    * (cos_theta1
                        * (d * (t45 * t65 + t11 * t21 - t1 * sin_theta2) + t45 * t66
                            + t67) - sin_theta1 * (theta1_ddot * t68 + t7 * (t69 + t70))
                        - theta1_dot * t5 * t28) + t53 * (t71 * t72 - t73)
                    - cos_theta1 * theta2_ddot * t71) + t17 * t74
                - t20 * (t21 * t75 + t51 * t60));
        dtau_dq[(0, 5)] = -m
            * (d
                * (sin_theta2
                    * (t61 + sin_theta1 * (t67 + t45 * t76)
                        + cos_theta1 * (t56 + (d * (t8 - t77) - t79) * t80))
                    + d * (cos_theta1 * t81 - t1 * sin_theta1)
                    + theta1_dot * cos_theta1 * t20
                    - cos_theta2
                        * (lit::<Real>(2.0) * cos_theta1
                            * (theta1_dot * (cos_theta2 * t20 - t60) + t28 * t81)
                            - l_B * (t62 + cos_beta * t82)
                            - l_J * (t63 + cos_gamma * t82) - t29 * t83)) + t64 * t74
                - t20 * (cos_theta2 * (t84 - t85) - t51 * t75));
        dtau_dq[(1, 1)] = (l_B
            * ((cos_beta * (alpha_dot * (alpha_dot * t30 + t86) + t87 - t92)
                + sin_beta * (t94 - t99) - l_B * t100) * p12
                - p21
                    * (lit::<Real>(2.0) * (t101 + sin_beta * g)
                        - l_J * (cos_beta * t103 + sin_beta * t93))
                - m_B * (t101 + sin_beta * p20)) - t34 * p22 * t100) * lit::<Real>(0.25);
        dtau_dq[(1, 2)] = -(sin_beta
            * (sin_gamma * (t104 + t37 * p7) - gamma_ddot * t105)
            + cos_beta * (gamma_dot * gamma_dot * t105 + gamma_ddot * t106)) * p25;
        dtau_dq[(1, 3)] = (sin_beta * t91 - cos_beta * t98) * p9;
        dtau_dq[(1, 4)] = -p9
            * (d * (cos_beta * t107 + sin_beta * t108) - t20 * t110 - cos_beta * t22);
        dtau_dq[(1, 5)] = -p9
            * (d * (sin_beta * t111 + cos_beta * t112) + t20 * t117 + d_ddot * t118);
        dtau_dq[(2, 1)] = -p25
            * (sin_beta * (sin_gamma * (t104 + t0 * p7) + beta_ddot * t105)
                + cos_beta * (beta_dot * beta_dot * t105 - beta_ddot * t106));
        dtau_dq[(2, 2)] = lit::<Real>(0.25)
            * (l_J
                * (p12
                    * (cos_gamma
                        * (alpha_dot * (t86 + alpha_dot * (t40 + t41)) + t119 - t92)
                        + sin_gamma * (t120 - g - t99) - l_J * t100)
                    + m_J
                        * (p19
                            * (cos_beta * (cos_gamma * t121 - sin_gamma * beta_ddot)
                                + sin_beta * (cos_gamma * beta_ddot + t0 * sin_gamma))
                            - alpha_dot * l_J * t44 - sin_gamma * p20))
                - t42 * p23 * t100);
        dtau_dq[(2, 3)] = (sin_gamma * t91 - cos_gamma * t98) * p10;
        dtau_dq[(2, 4)] = -p10
            * (d * (cos_gamma * t107 + sin_gamma * t108) - t20 * t122 - t22 * cos_gamma);
        dtau_dq[(2, 5)] = -p10
            * (d * (sin_gamma * t111 + cos_gamma * t112) + t20 * t125 + d_ddot * t126);
        dtau_dq[(3, 1)] = -p9
            * (cos_beta * (cos_theta2 * t128 + sin_theta2 * beta_ddot)
                - sin_beta * (sin_theta2 * t121 - cos_theta2 * t129));
        dtau_dq[(3, 2)] = -p10
            * (cos_gamma * (cos_theta2 * t130 + sin_theta2 * gamma_ddot)
                - sin_gamma * (sin_theta2 * t102 - cos_theta2 * t131));
        dtau_dq[(3, 3)] = -m
            * (t2 + alpha_dot * (t134 + lit::<Real>(2.0) * (t135 - t15)) + t1 * t133);
        dtau_dq[(3, 4)] = m
            * (cos_theta2 * (sin_theta1 * ((t58 - t57) * t136 - t137) - t142)
                + theta2_dot * t143);
        dtau_dq[(3, 5)] = m * (theta1_dot * t143 - t147);
        dtau_dq[(4, 1)] = -t28 * p9
            * ((t78 + t148) * t149 + sin_beta * (t77 + sin_theta1 * beta_ddot));
        dtau_dq[(4, 2)] = -t28 * p10
            * (gamma_dot * cos_gamma * (t78 + t150)
                + sin_gamma * (t77 + sin_theta1 * gamma_ddot));
        dtau_dq[(4, 3)] = cos_theta2 * m
            * (cos_theta1 * (alpha_ddot * t48 - t5 * (t28 * (t113 - t53) - t151))
                - sin_theta1 * t137
                - lit::<Real>(2.0) * (d * t96 - theta1_dot * cos_theta2 * d_dot));
        dtau_dq[(4, 4)] = t28 * m
            * (t28 * t100 - t145 - sin_theta1 * (t5 * (t69 + t151) + alpha_ddot * t68));
        dtau_dq[(4, 5)] = (d
            * (t8 * t153 + cos_theta1 * alpha_ddot * (t152 - lit::<Real>(1.0)))
            - sin_theta2
                * (cos_theta1 * (t140 + t5 * (t28 * t53 - t139))
                    + t80 * (theta1_ddot * d + theta1_dot * t20) - t154)
            - d_dot * t78 * t153) * t155;
        dtau_dq[(5, 1)] = d * p9
            * (sin_beta * (sin_theta2 * t129 + cos_theta2 * t121)
                + cos_beta * (sin_theta2 * t128 - cos_theta2 * beta_ddot));
        dtau_dq[(5, 2)] = d * p10
            * (sin_gamma * (sin_theta2 * t131 + cos_theta2 * t102)
                + cos_gamma * (sin_theta2 * t130 - cos_theta2 * gamma_ddot));
        dtau_dq[(5, 3)] = -m * (t147 + lit::<Real>(2.0) * (d * t90 + d_dot * t114));
        dtau_dq[(5, 4)] = t155
            * (sin_theta2 * (t142 + t154) + d * (t5 * t72 * t133 - t77) - t79);
        dtau_dq[(5, 5)] = t155
            * (cos_theta2 * (t146 + cos_theta1 * (t136 * (t7 * sin_theta2 - t57) - t137))
                + sin_theta2 * (l_B * (t49 + cos_beta * t121) + l_J * t103)
                + d * (t100 * t132 - t1));
        let mut dtau_dqd = zeros::<Real, 6, 6>();
        dtau_dqd[(0, 0)] = -lit::<Real>(0.5)
            * (p12
                * (l_B * (cos_beta * (t139 - t70) + t27 * t39) + t27 * (t138 - t70)
                    - d
                        * (d_dot
                            + cos_theta2 * (theta2_dot * t156 + t17 * (d * t72 - t73))
                            - t157)) + t39 * (l_B * t33 + t158)
                + t35 * (l_J * t159 + t160));
        dtau_dqd[(0, 1)] = -lit::<Real>(0.5)
            * (t109 * (t158 + l_B * t162) - l_B * t149 * t163);
        dtau_dqd[(0, 2)] = -lit::<Real>(0.5)
            * (t24 * (t160 + l_J * (t159 + t161)) - gamma_dot * t27 * t163);
        dtau_dqd[(0, 3)] = p11
            * (sin_theta2 * (t76 + t84 - t85) + d * (t134 - t15) + t17 * t75);
        dtau_dqd[(0, 4)] = p11
            * (d
                * (cos_theta1
                    * (cos_theta2 * (t70 + alpha_dot * t29)
                        - theta2_dot * sin_theta2 * t68) - t21 * t164) + t17 * t165);
        dtau_dqd[(0, 5)] = p11
            * (d * (cos_theta2 * (t166 - t85) - t51 * t164 - sin_theta1 * d_dot)
                - t64 * t165);
        dtau_dqd[(1, 0)] = sin_beta * lit::<Real>(0.5)
            * (l_B * (alpha_dot * t162 + p12 * (t66 + d * t65)) + cos_beta * t45 * I_Bz);
        dtau_dqd[(1, 2)] = gamma_dot * t168;
        dtau_dqd[(1, 3)] = (cos_theta2 * t115 + t51 * t116) * p26;
        dtau_dqd[(1, 4)] = p26 * (d * t110 + cos_beta * t66);
        dtau_dqd[(1, 5)] = -p26 * (d * t117 + d_dot * t118);
        dtau_dqd[(2, 0)] = sin_gamma * lit::<Real>(0.5)
            * (l_J * (p12 * (t66 + t84 + d * t19) + alpha_dot * t159)
                + cos_gamma * t45 * I_Jz);
        dtau_dqd[(2, 1)] = -beta_dot * t168;
        dtau_dqd[(2, 3)] = (cos_theta2 * t123 + t51 * t124) * p27;
        dtau_dqd[(2, 4)] = p27 * (d * t122 + cos_gamma * t66);
        dtau_dqd[(2, 5)] = -p27 * (d * t125 + d_dot * t126);
        dtau_dqd[(3, 0)] = -p11
            * (d * (t134 + t135 - t15) + alpha_dot * sin_theta2 * t47 + t21 * t139);
        dtau_dqd[(3, 1)] = -p26
            * (t21 * t109 - beta_dot * (t17 * sin_beta - sin_theta2 * cos_beta));
        dtau_dqd[(3, 2)] = -p27
            * (t21 * t24 - gamma_dot * (t17 * sin_gamma - sin_theta2 * cos_gamma));
        dtau_dqd[(3, 4)] = -t170;
        dtau_dqd[(3, 5)] = t172;
        dtau_dqd[(4, 0)] = -p11 * t46 * (t28 * t114 - t151);
        dtau_dqd[(4, 1)] = -sin_beta * t28 * p26 * (t148 + t173);
        dtau_dqd[(4, 2)] = -sin_gamma * t28 * p27 * (t150 + t173);
        dtau_dqd[(4, 3)] = t170;
        dtau_dqd[(4, 4)] = t169 * (cos_theta2 * d_dot - theta2_dot * t25);
        dtau_dqd[(4, 5)] = t174;
        dtau_dqd[(5, 0)] = -t171
            * (cos_theta2 * (t76 + t166) - sin_theta1 * (t157 - d_dot));
        dtau_dqd[(5, 1)] = d * p26
            * (t64 * t109 - beta_dot * (sin_beta * t51 + cos_theta2 * cos_beta));
        dtau_dqd[(5, 2)] = d * p27
            * (t24 * t64 - gamma_dot * (sin_gamma * t51 + cos_theta2 * cos_gamma));
        dtau_dqd[(5, 3)] = -t172;
        dtau_dqd[(5, 4)] = -t174;
        dtau_dqd[(5, 5)] = d_dot * t171;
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
        let p0 = params.p0;
        let p1 = params.p1;
        let p2 = params.p2;
        let p3 = params.p3;
        let p4 = params.p4;
        let p5 = params.p5;
        let p6 = params.p6;
        let p7 = params.p7;
        let p9 = params.p9;
        let p10 = params.p10;
        let p11 = params.p11;
        let p12 = params.p12;
        let p16 = params.p16;
        let p19 = params.p19;
        let p20 = params.p20;
        let p21 = params.p21;
        let p22 = params.p22;
        let p23 = params.p23;
        let p24 = params.p24;
        let p25 = params.p25;
        let p26 = params.p26;
        let p27 = params.p27;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t0 = cos_theta1 * cos_theta1;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t1 = cos_theta2 * cos_theta2;
        let t2 = lit::<Real>(1.0) - t0 * t1;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t3 = l_B * cos_beta;
        let (sin_gamma, cos_gamma) = gamma.simd_sin_cos();
        let t4 = l_J * cos_gamma;
        let t5 = t3 + t4;
        let t6 = t5 * sin_theta2;
        let t7 = lit::<Real>(2.0) * t4;
        let t8 = t3 + t7;
        let t9 = cos_gamma * cos_gamma;
        let t10 = t3 * m_B;
        let t11 = cos_beta * p22;
        let t12 = d * cos_theta2;
        let t13 = m * t12;
        let t14 = sin_theta1 * t13;
        let t15 = l_B * sin_beta;
        let t16 = l_J * sin_gamma;
        let t17 = cos_theta2 * sin_theta1;
        let t18 = d * sin_theta2;
        let t19 = t5 + t18;
        let t20 = d + t6;
        let t21 = d * m;
        let t22 = sin_beta * sin_gamma + cos_beta * cos_gamma;
        let t23 = cos_theta1 * cos_theta2;
        let t24 = cos_theta1 * sin_theta2;
        let t25 = cos_theta2 * sin_beta - cos_beta * t24;
        let t26 = l_B * t21;
        let t27 = cos_theta2 * sin_gamma - cos_gamma * t24;
        let t28 = l_J * t21;
        let t29 = d * d;
        let t30 = sin_beta * beta_dot;
        let t31 = t16 * gamma_dot;
        let t32 = l_B * t30 + t31;
        let t33 = sin_theta2 * d_dot;
        let t34 = t32 - t33;
        let t35 = l_B * (cos_beta * t34 + t4 * t30);
        let t36 = t4 * (t31 - t33);
        let t37 = t5 * theta1_dot;
        let t38 = t23 * t37;
        let t39 = sin_theta2 * sin_theta1;
        let t40 = t5 * theta2_dot;
        let t41 = lit::<Real>(2.0) * alpha_dot;
        let t42 = cos_theta1 * t12;
        let t43 = t19 * theta1_dot;
        let t44 = beta_dot * beta_dot;
        let t45 = t3 * t44;
        let t46 = gamma_dot * gamma_dot;
        let t47 = t4 * t46;
        let t48 = t5 + t0 * t18;
        let t49 = theta2_dot * t48;
        let t50 = cos_theta2 * d_dot;
        let t51 = t12 * theta2_dot;
        let t52 = t33 + t51;
        let t53 = cos_theta1 * theta1_dot;
        let t54 = sin_theta1 * d_dot;
        let t55 = sin_theta2 * t32;
        let t56 = t55 - d_dot;
        let t57 = lit::<Real>(2.0) * t3;
        let t58 = t4 + t57;
        let t59 = t58 * p21;
        let t60 = t10 + t59;
        let t61 = t30 * (t11 + l_B * t60);
        let t62 = m_J * t58;
        let t63 = cos_gamma * p23;
        let t64 = sin_gamma * gamma_dot;
        let t65 = (l_J * t62 + t63) * t64;
        let t66 = lit::<Real>(2.0) * theta2_dot;
        let t67 = alpha_dot - sin_theta1 * t66;
        let t68 = lit::<Real>(2.0) * theta1_dot;
        let t69 = sin_theta2 * t67 + t23 * t68;
        let t70 = t5 * alpha_dot;
        let t71 = lit::<Real>(2.0) * d_dot;
        let t72 = t17 * t71;
        let t73 = t18 * theta2_dot;
        let t74 = cos_theta2 * t71;
        let t75 = alpha_dot * (d * t69 + t70 + t72) + theta2_dot * (t73 - t74);
        let t76 = t16 * t46;
        let t77 = t23 * theta1_dot;
        let t78 = theta2_dot * theta2_dot;
        let t79 = t17 * theta1_dot + t24 * theta2_dot;
        let t80 = t71 * t79;
        let t81 = d * (theta1_dot * (t77 - t39 * t66) + t23 * t78) + t80;
        let t82 = cos_gamma * sin_beta - cos_beta * sin_gamma;
        let t83 = alpha_dot * alpha_dot;
        let t84 = sin_beta * t83;
        let t85 = t15 * t44;
        let t86 = sin_gamma * t83;
        let t87 = t2 * alpha_dot;
        let t88 = sin_theta2 * t23 * theta1_dot;
        let t89 = sin_theta1 * theta2_dot;
        let t90 = t87 + lit::<Real>(2.0) * (t88 - t89);
        let t91 = t6 * alpha_dot;
        let t92 = theta1_dot * theta1_dot;
        let t93 = t76 + t85;
        let t94 = t12 * t92 - cos_theta1 * t93;
        let t95 = t45 + t47;
        let t96 = sin_theta1 * alpha_dot;
        let t97 = t12 * (t96 - t66);
        let t98 = alpha_dot * t48;
        let t99 = t78 + t92;
        let t100 = t44 - t99;
        let t101 = theta2_dot * t68;
        let t102 = alpha_dot - t89;
        let t103 = t77 + sin_theta2 * t102;
        let t104 = sin_gamma * alpha_dot;
        let t105 = sin_theta1 * t12;
        let t106 = lit::<Real>(1.0) - lit::<Real>(2.0) * cos_beta * cos_beta;
        let t107 = alpha_dot * t106;
        let t108 = t46 - t99;
        let t109 = lit::<Real>(1.0) - lit::<Real>(2.0) * t9;
        let t110 = alpha_dot * t109;
        let t111 = alpha_dot * lit::<Real>(4.0);
        let t112 = t5 + lit::<Real>(2.0) * t18;
        let t113 = t24 * alpha_dot + cos_theta2 * theta1_dot;
        let t114 = t23 * alpha_dot;
        let t115 = sin_theta2 * theta1_dot;
        let t116 = t114 - t115;
        let t117 = t40 * t41;
        let t118 = t30 * t41;
        let t119 = t41 * t64;
        let t120 = t77 - t39 * theta2_dot;
        let t121 = t17 * d_dot;
        let t122 = sin_theta1 * theta1_dot;
        let t123 = cos_theta1 * d_dot;
        let t124 = theta1_dot * t42;
        let t125 = cos_theta1 * t41;
        let t126 = d_dot * t125;
        let t127 = cos_theta2 * lit::<Real>(2.0);
        let t128 = lit::<Real>(2.0) * t92;
        let t129 = sin_theta1 * t40;
        let t130 = l_B * alpha_dot * t107;
        let t131 = t46 + t83;
        let t132 = alpha_dot * alpha_dot * p7;
        let t133 = cos_gamma * p7;
        let t134 = sin_gamma * p7;
        let t135 = sin_beta * alpha_dot;
        let t136 = cos_beta * t120 + t23 * t135;
        let t137 = t96 - theta2_dot;
        let t138 = sin_beta * t137 + cos_beta * t122;
        let t139 = cos_beta * theta2_dot;
        let t140 = sin_theta2 * t138 - t23 * t139;
        let t141 = t44 + t83;
        let t142 = cos_gamma * t120 + t23 * t104;
        let t143 = sin_gamma * t137 + cos_gamma * t122;
        let t144 = cos_gamma * theta2_dot;
        let t145 = sin_theta2 * t143 - t23 * t144;
        let t146 = sin_theta1 * t41;
        let t147 = beta_dot * (t146 - cos_theta1 * beta_dot);
        let t148 = gamma_dot * (t146 - cos_theta1 * gamma_dot);
        let t149 = d * t41;
        let t150 = d * t125;
        let t151 = sin_theta1 * beta_dot;
        let t152 = sin_theta1 * gamma_dot;
        let t153 = t33 - t32;
        let t154 = t1 * lit::<Real>(2.0);
        let t155 = lit::<Real>(1.0) - t154;
        let t156 = p12 * t19;
        let t157 = t10 + t59 + t156;
        let t158 = t14 * lit::<Real>(4.0);
        let t159 = t5 * d_dot;
        let t160 = p24 * (m_J * t82 + p11 * t82);
        let t161 = t12 * p11;
        let t162 = t113 * t161;
        let t163 = d * p11;
        let t164 = t137 * t163;
        let t165 = cos_theta1 * alpha_dot;
        let t166 = cos_theta2 * p11 * t29 * t116;
        let mut mass = zeros::<Real, 6, 6>();
        mass[(0, 0)] = ((d * (d * t2 + lit::<Real>(2.0) * t6) + t3 * t8 + p0 * t9) * p12
            + cos_beta * (l_B * (t5 * p16 + t10) + t11) + cos_gamma * cos_gamma * p1
            + p2) * lit::<Real>(0.25);
        mass[(0, 1)] = t14 * t15;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = t14 * t16;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = t5 * m * t17;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = cos_theta1 * t13 * t19;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(0, 5)] = -sin_theta1 * t20 * t21;
        mass[(5, 0)] = mass[(0, 5)];
        mass[(1, 1)] = p3;
        mass[(1, 2)] = (m_J * t22 + t22 * p11) * p25;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -(sin_theta2 * sin_beta + cos_beta * t23) * p9;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = t3 * t14;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(1, 5)] = -t25 * t26;
        mass[(5, 1)] = mass[(1, 5)];
        mass[(2, 2)] = p4;
        mass[(2, 3)] = -(sin_theta2 * sin_gamma + cos_gamma * t23) * p10;
        mass[(3, 2)] = mass[(2, 3)];
        mass[(2, 4)] = t4 * t14;
        mass[(4, 2)] = mass[(2, 4)];
        mass[(2, 5)] = -t27 * t28;
        mass[(5, 2)] = mass[(2, 5)];
        mass[(3, 3)] = m;
        mass[(4, 4)] = t1 * m * t29;
        mass[(5, 5)] = m * t29;
        let mut coriolis_force = zeros::<Real, 6, 1>();
        coriolis_force[0] = -lit::<Real>(0.5)
            * (p11
                * (lit::<Real>(2.0)
                    * (alpha_dot * (t35 + t36) - d_dot * (t38 - t39 * t40))
                    - d
                        * (cos_theta2
                            * (sin_theta1
                                * (theta1_dot * (t41 * t42 - t43) + t45 + t47
                                    - theta2_dot * t40)
                                + lit::<Real>(2.0)
                                    * (alpha_dot * (t49 - t0 * t50) + t52 * t53))
                            - lit::<Real>(2.0)
                                * (theta2_dot * (t20 * t53 + t54) + alpha_dot * t56)))
                + alpha_dot * (t61 + t65));
        coriolis_force[1] = lit::<Real>(0.25)
            * (l_B
                * (p12 * (sin_beta * (t47 + t75) - cos_beta * (t76 - t81))
                    + p21
                        * (l_J * (gamma_dot * gamma_dot * t82 + cos_gamma * t84)
                            + t57 * t84) + t3 * m_B * t84) + cos_beta * p22 * t84);
        coriolis_force[2] = lit::<Real>(0.25)
            * (l_J
                * (p12 * (sin_gamma * (t45 + t75) - cos_gamma * (t85 - t81))
                    + m_J
                        * ((cos_beta * t86 - beta_dot * beta_dot * t82) * p19
                            + t4 * t86)) + cos_gamma * p23 * t86);
        coriolis_force[3] = -m
            * (alpha_dot * (d * t90 + t91 + lit::<Real>(2.0) * t17 * t32)
                + cos_theta2 * t94 + sin_theta2 * t95 + d * t78);
        coriolis_force[4] = -t13
            * (cos_theta1 * alpha_dot * (t97 + lit::<Real>(2.0) * t34)
                + t68 * (t73 - t50) + sin_theta1 * t93);
        coriolis_force[5] = t21
            * (sin_theta2 * t94 + theta2_dot * t71
                - alpha_dot
                    * (cos_theta2 * (t98 + t42 * t68)
                        - lit::<Real>(2.0) * sin_theta1 * t56) - cos_theta2 * t95);
        let mut gravity = zeros::<Real, 6, 1>();
        gravity[1] = t3 * p5 * p6;
        gravity[2] = t4 * p6 * p7;
        gravity[3] = -m * t23 * g;
        gravity[4] = t14 * g;
        gravity[5] = t21 * t24 * g;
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
        let t167 = theta2_dot * t41 + cos_theta1 * theta1_ddot;
        let t168 = sin_theta1 * theta2_ddot;
        let t169 = cos_theta1 * t101 + t168;
        let t170 = lit::<Real>(2.0) * alpha_ddot;
        let t171 = t169 - t170;
        let t172 = sin_theta2 * t171;
        let t173 = t17 * d_ddot;
        let t174 = t71 * t103 + t173;
        let t175 = sin_beta * alpha_ddot;
        let t176 = sin_gamma * alpha_ddot;
        let t177 = sin_beta * beta_ddot;
        let t178 = sin_gamma * gamma_ddot;
        let t179 = sin_theta2 * theta1_ddot;
        let t180 = t23 * alpha_ddot;
        let t181 = t5 * theta1_ddot;
        let t182 = l_B * (t177 + cos_beta * t100) + l_J * (t178 + cos_gamma * t108);
        let t183 = t5 * d_ddot;
        let t184 = cos_theta1 * alpha_ddot;
        let t185 = theta1_ddot + theta2_dot * t125;
        let t186 = t168 - t170;
        let t187 = l_J * (t178 + cos_gamma * t46);
        let t188 = sin_theta1 * alpha_ddot;
        let t189 = t188 - theta2_ddot;
        let t190 = alpha_dot * t69 + cos_theta2 * t189 + sin_theta2 * t78;
        let t191 = sin_theta2 * d_ddot - (d * t190 - cos_theta2 * theta2_dot * t71);
        let t192 = sin_theta2 * t101 - cos_theta2 * theta1_ddot;
        let t193 = cos_theta2 * t99 + sin_theta2 * theta2_ddot;
        let t194 = sin_theta1 * t192 - cos_theta1 * t193;
        let t195 = d * t194 - (t80 - t23 * d_ddot);
        let t196 = sin_gamma * t46 - cos_gamma * gamma_ddot;
        let t197 = g - l_J * t196;
        let t198 = t178 + cos_gamma * t131;
        let t199 = sin_theta1 * t193 + cos_theta1 * t192;
        let t200 = t41 * t79 - t180;
        let t201 = sin_theta2 * t189 - alpha_dot * (cos_theta2 * t67 - t24 * t68)
            - cos_theta2 * t78;
        let t202 = cos_theta1 * (sin_theta2 * t99 - cos_theta2 * theta2_ddot)
            + sin_theta1 * (t179 + cos_theta2 * t101);
        let t203 = l_B * (t177 + cos_beta * t44);
        let t204 = l_B * (sin_beta * t44 - cos_beta * beta_ddot);
        let t205 = t188 - cos_theta1 * beta_ddot;
        let t206 = t188 - cos_theta1 * gamma_ddot;
        let t207 = t204 - t197;
        let t208 = t5 * alpha_ddot;
        let t209 = t32 * t41 - t208;
        let t210 = cos_theta1 * t209;
        let t211 = t207 + lit::<Real>(2.0) * t42 * t83;
        let t212 = cos_theta1 * t211;
        let t213 = sin_theta1 * t209 + t12 * t128;
        let t214 = sin_theta2 * (t212 - t213)
            + cos_theta2 * (t187 + t203 + alpha_dot * (t70 + lit::<Real>(4.0) * t124));
        let t215 = sin_theta1 * t211;
        let mut dtau_dq = zeros::<Real, 6, 6>();
        dtau_dq[(0, 1)] = -lit::<Real>(0.5)
            * (l_B
                * (p11
                    * (sin_beta
                        * (d * (cos_theta2 * (sin_theta1 * t100 + t167) - t172)
                            + t3 * t170 + t174
                            - lit::<Real>(2.0) * l_J
                                * (gamma_dot * t104 - cos_gamma * alpha_ddot))
                        + beta_dot * t41 * (cos_beta * (t4 + t18 + t57) - l_B)
                        - cos_beta * beta_ddot * t105) + t60 * t175
                    - alpha_dot
                        * (beta_dot
                            * (l_B * (m_B * t106 + p16 * t106) - cos_beta * t4 * p21)
                            + sin_beta * t16 * gamma_dot * p21))
                - p22 * (beta_dot * t107 - cos_beta * t175));
        dtau_dq[(0, 2)] = -lit::<Real>(0.5)
            * (l_J
                * (p11
                    * (sin_gamma
                        * (t174 + d * (cos_theta2 * (t167 + sin_theta1 * t108) - t172)
                            + t4 * t170
                            - p19 * (alpha_dot * t30 - cos_beta * alpha_ddot))
                        + gamma_dot * t41 * (cos_gamma * (t3 + t7 + t18) - l_J)
                        - cos_gamma * t105 * gamma_ddot)
                    - m_J
                        * (alpha_dot
                            * (sin_gamma * t30 * p19
                                - gamma_dot * (cos_gamma * t57 - l_J * t109)) - t58 * t176))
                - p23 * (gamma_dot * t110 - cos_gamma * t176));
        dtau_dq[(0, 3)] = m
            * (cos_theta2
                * (sin_theta1
                    * (theta1_dot * (t42 * t111 - theta1_dot * t112)
                        + l_B * (cos_beta * (t44 - t78) + t177)
                        + l_J * (cos_gamma * (t46 - t78) + t178))
                    + cos_theta1
                        * (d * lit::<Real>(2.0) * (t66 * t113 + t179 - t180) + t181
                            - t71 * t116) + t117)
                - sin_theta2
                    * (l_B * (cos_beta * t171 + t118) + l_J * (cos_gamma * t171 + t119))
                - lit::<Real>(2.0) * (d * (t169 - alpha_ddot) - d_dot * t102));
        dtau_dq[(0, 4)] = m
            * (d
                * (cos_theta2
                    * (cos_theta1
                        * (d * (t111 * t120 + t17 * t170 - sin_theta2 * t92)
                            + t111 * t121 + t182)
                        - sin_theta1 * (t19 * theta1_ddot + t52 * t68)
                        - t12 * theta1_dot * t41) + t66 * (t20 * t122 - t123)
                    - cos_theta1 * t20 * theta2_ddot) + t23 * t183
                - t71 * (t17 * t37 + t24 * t40));
        dtau_dq[(0, 5)] = -m
            * (d
                * (sin_theta2
                    * (t117 + sin_theta1 * (t182 + t111 * t124)
                        + cos_theta1 * (t181 + (d * (t101 - t184) - t126) * t127))
                    + d * (cos_theta1 * t185 - sin_theta1 * t92) + t53 * t71
                    - cos_theta2
                        * (cos_theta1 * lit::<Real>(2.0)
                            * (theta1_dot * (t74 - t40) + t12 * t185)
                            - l_B * (t118 + cos_beta * t186)
                            - l_J * (t119 + cos_gamma * t186) - t105 * t128))
                + t39 * t183 - t71 * (cos_theta2 * (t70 - t129) - t24 * t37));
        dtau_dq[(1, 1)] = lit::<Real>(0.25)
            * (l_B
                * (p12
                    * (cos_beta * (alpha_dot * (t72 + alpha_dot * t58) + t187 - t191)
                        + sin_beta * (t195 - t197) - l_B * t83)
                    - p21
                        * (lit::<Real>(2.0) * (t130 + sin_beta * g)
                            - l_J * (cos_beta * t198 + sin_beta * t196))
                    - m_B * (t130 + sin_beta * p20)) - p22 * t83 * t106);
        dtau_dq[(1, 2)] = -p25
            * (sin_beta * (sin_gamma * (t132 + t46 * p7) - gamma_ddot * t133)
                + cos_beta * (gamma_dot * gamma_dot * t133 + gamma_ddot * t134));
        dtau_dq[(1, 3)] = p9 * (sin_beta * t190 - cos_beta * t194);
        dtau_dq[(1, 4)] = -p9
            * (d * (cos_beta * t199 + sin_beta * t200) - t71 * t136 - cos_beta * t173);
        dtau_dq[(1, 5)] = -p9
            * (d * (sin_beta * t201 + cos_beta * t202) + t71 * t140 + t25 * d_ddot);
        dtau_dq[(2, 1)] = -p25
            * (sin_beta * (sin_gamma * (t132 + t44 * p7) + beta_ddot * t133)
                + cos_beta * (beta_dot * beta_dot * t133 - beta_ddot * t134));
        dtau_dq[(2, 2)] = lit::<Real>(0.25)
            * (l_J
                * (p12
                    * (cos_gamma * (alpha_dot * (t72 + t8 * alpha_dot) + t203 - t191)
                        + sin_gamma * (t195 + t204 - g) - l_J * t83)
                    + m_J
                        * (p19
                            * (cos_beta * (cos_gamma * t141 - sin_gamma * beta_ddot)
                                + sin_beta * (cos_gamma * beta_ddot + sin_gamma * t44))
                            - l_J * alpha_dot * t110 - sin_gamma * p20))
                - p23 * t83 * t109);
        dtau_dq[(2, 3)] = p10 * (sin_gamma * t190 - cos_gamma * t194);
        dtau_dq[(2, 4)] = -p10
            * (d * (cos_gamma * t199 + sin_gamma * t200) - t71 * t142
                - cos_gamma * t173);
        dtau_dq[(2, 5)] = -p10
            * (d * (sin_gamma * t201 + cos_gamma * t202) + t71 * t145 + t27 * d_ddot);
        dtau_dq[(3, 1)] = -p9
            * (cos_beta * (cos_theta2 * t147 + sin_theta2 * beta_ddot)
                - sin_beta * (sin_theta2 * t141 - cos_theta2 * t205));
        dtau_dq[(3, 2)] = -p10
            * (cos_gamma * (cos_theta2 * t148 + sin_theta2 * gamma_ddot)
                - sin_gamma * (sin_theta2 * t131 - cos_theta2 * t206));
        dtau_dq[(3, 3)] = -m * (t78 + alpha_dot * t90 + t1 * t92);
        dtau_dq[(3, 4)] = m
            * (cos_theta2 * (sin_theta1 * ((t115 - t114) * t149 - t207) - t210)
                + theta2_dot * t150);
        dtau_dq[(3, 5)] = m * (theta1_dot * t150 - t214);
        dtau_dq[(4, 1)] = -l_B * t13
            * (cos_beta * beta_dot * (t125 + t151)
                + sin_beta * (t184 + sin_theta1 * beta_ddot));
        dtau_dq[(4, 2)] = -l_J * t13
            * (cos_gamma * gamma_dot * (t125 + t152)
                + sin_gamma * (t184 + sin_theta1 * gamma_ddot));
        dtau_dq[(4, 3)] = cos_theta2 * m
            * (cos_theta1 * (alpha_ddot * t112 - t41 * (t97 - t153)) - sin_theta1 * t207
                - lit::<Real>(2.0) * (d * t192 - theta1_dot * t50));
        dtau_dq[(4, 4)] = t13
            * (t12 * t83 - t212 - sin_theta1 * (t41 * (t51 + t153) + t19 * alpha_ddot));
        dtau_dq[(4, 5)] = t21
            * (d * (t101 * t155 + cos_theta1 * alpha_ddot * (t154 - lit::<Real>(1.0)))
                - sin_theta2
                    * (cos_theta1 * (t208 + t41 * (t12 * t66 - t32))
                        + t127 * (d * theta1_ddot + theta1_dot * t71) - t215)
                - d_dot * t125 * t155);
        dtau_dq[(5, 1)] = t26
            * (sin_beta * (sin_theta2 * t205 + cos_theta2 * t141)
                + cos_beta * (sin_theta2 * t147 - cos_theta2 * beta_ddot));
        dtau_dq[(5, 2)] = t28
            * (sin_gamma * (sin_theta2 * t206 + cos_theta2 * t131)
                + cos_gamma * (sin_theta2 * t148 - cos_theta2 * gamma_ddot));
        dtau_dq[(5, 3)] = -m * (t214 + lit::<Real>(2.0) * (d * t189 + d_dot * t137));
        dtau_dq[(5, 4)] = t21
            * (sin_theta2 * (t210 + t215) + d * (t1 * t41 * t122 - t184) - t126);
        dtau_dq[(5, 5)] = t21
            * (cos_theta2
                * (t213 + cos_theta1 * (t149 * (sin_theta2 * t68 - t114) - t207))
                + sin_theta2 * (l_B * (t177 + cos_beta * t141) + l_J * t198)
                + d * (t0 * t83 - t92));
        let mut dtau_dqd = zeros::<Real, 6, 6>();
        dtau_dqd[(0, 0)] = -lit::<Real>(0.5)
            * (t61 + t65
                + p12
                    * (t35 + t36
                        - d
                            * (d_dot + cos_theta2 * (t49 + t23 * (d * t122 - t123))
                                - t55)));
        dtau_dqd[(0, 1)] = -lit::<Real>(0.5)
            * (t135 * (t11 + l_B * t157) - t3 * beta_dot * t158);
        dtau_dqd[(0, 2)] = -lit::<Real>(0.5)
            * (t104 * (t63 + l_J * (t62 + t156)) - t4 * gamma_dot * t158);
        dtau_dqd[(0, 3)] = p11
            * (t38 + sin_theta2 * (t70 + t124 - t129) + d * (t87 - t89));
        dtau_dqd[(0, 4)] = p11
            * (d
                * (cos_theta1
                    * (cos_theta2 * (t33 + alpha_dot * t105)
                        - sin_theta2 * t19 * theta2_dot) - t17 * t43) + t23 * t159);
        dtau_dqd[(0, 5)] = p11
            * (d * (cos_theta2 * (t98 - t129) - t54 - t24 * t43) - t39 * t159);
        dtau_dqd[(1, 0)] = sin_beta * lit::<Real>(0.5)
            * (l_B * (alpha_dot * t157 + p12 * (t121 + d * t120))
                + cos_beta * t111 * I_Bz);
        dtau_dqd[(1, 2)] = gamma_dot * t160;
        dtau_dqd[(1, 3)] = (cos_theta2 * t138 + t24 * t139) * p26;
        dtau_dqd[(1, 4)] = p26 * (d * t136 + cos_beta * t121);
        dtau_dqd[(1, 5)] = -p26 * (d * t140 + t25 * d_dot);
        dtau_dqd[(2, 0)] = sin_gamma * lit::<Real>(0.5)
            * (l_J * (p12 * (t70 + t121 + d * t103) + alpha_dot * t62)
                + cos_gamma * t111 * I_Jz);
        dtau_dqd[(2, 1)] = -beta_dot * t160;
        dtau_dqd[(2, 3)] = (cos_theta2 * t143 + t24 * t144) * p27;
        dtau_dqd[(2, 4)] = p27 * (d * t142 + cos_gamma * t121);
        dtau_dqd[(2, 5)] = -p27 * (d * t145 + t27 * d_dot);
        dtau_dqd[(3, 0)] = -p11 * (t91 + t17 * t32 + d * (t87 + t88 - t89));
        dtau_dqd[(3, 1)] = -p26
            * (t17 * t135 - beta_dot * (sin_beta * t23 - cos_beta * sin_theta2));
        dtau_dqd[(3, 2)] = -p27
            * (t17 * t104 - gamma_dot * (sin_gamma * t23 - cos_gamma * sin_theta2));
        dtau_dqd[(3, 4)] = -t162;
        dtau_dqd[(3, 5)] = t164;
        dtau_dqd[(4, 0)] = -p11 * t42 * (t12 * t137 - t153);
        dtau_dqd[(4, 1)] = -t12 * sin_beta * p26 * (t151 + t165);
        dtau_dqd[(4, 2)] = -t12 * sin_gamma * p27 * (t152 + t165);
        dtau_dqd[(4, 3)] = t162;
        dtau_dqd[(4, 4)] = t161 * (t50 - t73);
        dtau_dqd[(4, 5)] = t166;
        dtau_dqd[(5, 0)] = -t163 * (cos_theta2 * (t98 + t124) - sin_theta1 * t56);
        dtau_dqd[(5, 1)] = d * p26
            * (t39 * t135 - beta_dot * (sin_beta * t24 + cos_theta2 * cos_beta));
        dtau_dqd[(5, 2)] = d * p27
            * (t39 * t104 - gamma_dot * (sin_gamma * t24 + cos_theta2 * cos_gamma));
        dtau_dqd[(5, 3)] = -t164;
        dtau_dqd[(5, 4)] = -t166;
        dtau_dqd[(5, 5)] = d_dot * t163;
        ForwardDynamicsDerivatives::from_inverse_dynamics_derivatives(
            qdd,
            mass_factor,
            &dtau_dq,
            &dtau_dqd,
        )
    }
}
