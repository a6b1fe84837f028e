// @generated from models/knuckle_boom_crane.toml by `cargo run --release -p build-tools -- generate`.
// Do not edit: change the model file and regenerate. `cargo run --release -p build-tools -- check` fails while this file is stale.

//! Knuckle boom crane (slew, boom luff, jib luff, hoist, 2-angle payload swing).
//!
//! Source: Ambrosino, Garone: Modelling and control of a knuckle boom crane (Int. J. Control, 2021), section 2, eqs. (1)-(14), Tables 1-2, Appendix A.
//!
//! Generated from `models/knuckle_boom_crane.toml`.

#![allow(non_snake_case, clippy::all)]

use ::crane_models::runtime::{
    lit, CoordinateInfo, ForwardDynamicsDerivatives, InputInfo, Interval,
    LagrangianModel, ModelError, ParameterInfo, zeros,
};
use nalgebra::{DMatrix, RealField, SMatrix, SVector, SimdRealField};

/// Parameters, with the source's values as defaults.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params<Real> {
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
    fn params_from_values<Real: SimdRealField + Copy>(
        values: &[Real],
    ) -> Option<Params<Real>> {
        if values.len() != 13 {
            return None;
        }
        Some(Params {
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
        })
    }

    fn params_values<Real: SimdRealField + Copy>(params: &Params<Real>) -> Vec<Real> {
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
        let I_tot = params.I_tot;
        let I_B = params.I_B;
        let I_J = params.I_J;
        let I_Bz = params.I_Bz;
        let I_Jz = params.I_Jz;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t0 = cos_theta2 * cos_theta2;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t1 = l_B * cos_beta;
        let (sin_gamma, cos_gamma) = gamma.simd_sin_cos();
        let t2 = l_J * cos_gamma;
        let t3 = t1 + t2;
        let t4 = l_J * l_J;
        let t5 = d * m;
        let t6 = cos_theta2 * sin_theta1;
        let t7 = t5 * t6;
        let t8 = cos_theta1 * cos_theta2;
        let t9 = lit::<Real>(4.0) * m;
        let t10 = sin_beta * sin_gamma + cos_beta * cos_gamma;
        let t11 = cos_theta1 * sin_theta2;
        let t12 = d * d;
        let mut mass = zeros::<Real, 6, 6>();
        mass[(0, 0)] = ((d
            * (d * (lit::<Real>(1.0) - cos_theta1 * cos_theta1 * t0)
                + t3 * sin_theta2 * lit::<Real>(2.0)) + t1 * (t1 + t2 * lit::<Real>(2.0))
            + t4 * cos_gamma * cos_gamma) * lit::<Real>(4.0) * m
            + cos_beta
                * (l_B * (t3 * lit::<Real>(4.0) * m_J + t1 * m_B)
                    + cos_beta * lit::<Real>(4.0) * I_Bz)
            + cos_gamma * cos_gamma * (t4 * m_J + lit::<Real>(4.0) * I_Jz)
            + lit::<Real>(4.0) * I_tot) * lit::<Real>(0.25);
        mass[(0, 1)] = l_B * sin_beta * t7;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = l_J * t7 * sin_gamma;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = t3 * m * t6;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = t5 * (t1 + t2 + d * sin_theta2) * t8;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(0, 5)] = -t5 * sin_theta1 * (d + t3 * sin_theta2);
        mass[(5, 0)] = mass[(0, 5)];
        mass[(1, 1)] = lit::<Real>(0.25)
            * (l_B * l_B * (m_B + lit::<Real>(4.0) * m_J + t9) + lit::<Real>(4.0) * I_B);
        mass[(1, 2)] = l_B * l_J * (m_J * t10 + lit::<Real>(2.0) * m * t10)
            * lit::<Real>(0.5);
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -l_B * m * (sin_theta2 * sin_beta + cos_beta * t8);
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = t1 * t7;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(1, 5)] = -l_B * t5 * (cos_theta2 * sin_beta - cos_beta * t11);
        mass[(5, 1)] = mass[(1, 5)];
        mass[(2, 2)] = lit::<Real>(0.25)
            * (l_J * l_J * (m_J + t9) + lit::<Real>(4.0) * I_J);
        mass[(2, 3)] = -l_J * m * (sin_theta2 * sin_gamma + cos_gamma * t8);
        mass[(3, 2)] = mass[(2, 3)];
        mass[(2, 4)] = t2 * t7;
        mass[(4, 2)] = mass[(2, 4)];
        mass[(2, 5)] = -l_J * t5 * (cos_theta2 * sin_gamma - cos_gamma * t11);
        mass[(5, 2)] = mass[(2, 5)];
        mass[(3, 3)] = m;
        mass[(4, 4)] = t0 * m * t12;
        mass[(5, 5)] = m * t12;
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
        let m_B = params.m_B;
        let m_J = params.m_J;
        let m = params.m;
        let l_B = params.l_B;
        let l_J = params.l_J;
        let g = params.g;
        let t0 = lit::<Real>(2.0) * m;
        let cos_beta = beta.simd_cos();
        let t1 = g * lit::<Real>(0.5);
        let cos_gamma = gamma.simd_cos();
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t2 = m * g;
        let t3 = cos_theta1 * t2;
        let mut gravity = zeros::<Real, 6, 1>();
        gravity[1] = (m_B + m_J * lit::<Real>(2.0) + t0) * l_B * cos_beta * t1;
        gravity[2] = t1 * (m_J + t0) * l_J * cos_gamma;
        gravity[3] = -cos_theta2 * t3;
        gravity[4] = cos_theta2 * t2 * d * sin_theta1;
        gravity[5] = t3 * d * sin_theta2;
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
        let t15 = l_B * m;
        let t16 = l_J * m;
        let t17 = sin_theta2 * t7;
        let t18 = d_dot * t7;
        let t19 = sin_theta2 * sin_theta1;
        let t20 = sin_beta * cos_gamma - cos_beta * sin_gamma;
        let t21 = m * lit::<Real>(2.0);
        let t22 = m_J * t20 + t20 * t21;
        let t23 = sin_beta * (beta_dot * cos_theta1 - theta2_dot);
        let t24 = cos_theta1 * theta2_dot;
        let t25 = beta_dot - t24;
        let t26 = theta1_dot * t13;
        let t27 = theta1_dot * t19;
        let t28 = sin_theta2 * cos_theta1;
        let t29 = sin_gamma * (gamma_dot * cos_theta1 - theta2_dot);
        let t30 = gamma_dot - t24;
        let t31 = d * t21;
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
            + sin_beta * t14) * t15;
        mass_dot[(1, 0)] = mass_dot[(0, 1)];
        mass_dot[(0, 2)] = (d * (sin_gamma * t12 + gamma_dot * cos_gamma * t13)
            + sin_gamma * t14) * t16;
        mass_dot[(2, 0)] = mass_dot[(0, 2)];
        mass_dot[(0, 3)] = -m
            * (sin_theta1 * (t7 * t11 + t3 * cos_theta2) - t7 * theta1_dot * t8);
        mass_dot[(3, 0)] = mass_dot[(0, 3)];
        mass_dot[(0, 4)] = -m
            * (d
                * (cos_theta1
                    * (theta2_dot
                        * (t17
                            + d
                                * (lit::<Real>(1.0)
                                    - lit::<Real>(2.0) * cos_theta2 * cos_theta2))
                        + cos_theta2 * (t3 - sin_theta2 * d_dot * lit::<Real>(2.0)))
                    + theta1_dot * t13 * (t7 + sin_theta2 * d)) - t8 * t18);
        mass_dot[(4, 0)] = mass_dot[(0, 4)];
        mass_dot[(0, 5)] = -m
            * (d
                * (cos_theta1 * theta1_dot * (d + t17)
                    - sin_theta1
                        * (t9 - cos_theta2 * t7 * theta2_dot - d_dot * lit::<Real>(2.0)))
                + t18 * t19);
        mass_dot[(5, 0)] = mass_dot[(0, 5)];
        mass_dot[(1, 2)] = -l_B * l_J * lit::<Real>(0.5)
            * (beta_dot * t22 - gamma_dot * t22);
        mass_dot[(2, 1)] = mass_dot[(1, 2)];
        mass_dot[(1, 3)] = t15
            * (cos_theta2 * t23 - cos_beta * (sin_theta2 * t25 - t26));
        mass_dot[(3, 1)] = mass_dot[(1, 3)];
        mass_dot[(1, 4)] = -t15 * (d * (t0 * t13 - cos_beta * t12) - cos_beta * t14);
        mass_dot[(4, 1)] = mass_dot[(1, 4)];
        mass_dot[(1, 5)] = -t15
            * (d * (cos_beta * (cos_theta2 * t25 + t27) + sin_theta2 * t23)
                + d_dot * (sin_beta * cos_theta2 - cos_beta * t28));
        mass_dot[(5, 1)] = mass_dot[(1, 5)];
        mass_dot[(2, 3)] = t16
            * (cos_theta2 * t29 - cos_gamma * (sin_theta2 * t30 - t26));
        mass_dot[(3, 2)] = mass_dot[(2, 3)];
        mass_dot[(2, 4)] = -t16 * (d * (t1 * t13 - cos_gamma * t12) - cos_gamma * t14);
        mass_dot[(4, 2)] = mass_dot[(2, 4)];
        mass_dot[(2, 5)] = -t16
            * (d * (cos_gamma * (t27 + cos_theta2 * t30) + sin_theta2 * t29)
                + d_dot * (sin_gamma * cos_theta2 - cos_gamma * t28));
        mass_dot[(5, 2)] = mass_dot[(2, 5)];
        mass_dot[(4, 4)] = cos_theta2 * (d_dot * cos_theta2 - d * t11) * t31;
        mass_dot[(5, 5)] = d_dot * t31;
        mass_dot
    }

    fn mass_coriolis_gravity<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 6>,
        qd: &SVector<Real, 6>,
    ) -> (SMatrix<Real, 6, 6>, SMatrix<Real, 6, 6>, SVector<Real, 6>) {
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
        let I_tot = params.I_tot;
        let I_B = params.I_B;
        let I_J = params.I_J;
        let I_Bz = params.I_Bz;
        let I_Jz = params.I_Jz;
        let g = params.g;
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
        let t6 = l_J * l_J;
        let t7 = lit::<Real>(4.0) * m;
        let t8 = t3 * m_B;
        let t9 = cos_beta * lit::<Real>(4.0) * I_Bz;
        let t10 = d * m;
        let t11 = cos_theta2 * t10;
        let t12 = l_B * sin_theta1;
        let t13 = sin_beta * t12;
        let t14 = l_J * sin_theta1;
        let t15 = sin_gamma * t14;
        let t16 = cos_theta2 * m;
        let t17 = t5 + d * sin_theta2;
        let t18 = cos_theta1 * t11;
        let t19 = t5 * sin_theta2;
        let t20 = d + t19;
        let t21 = t10 * sin_theta1;
        let t22 = sin_beta * sin_gamma + cos_beta * cos_gamma;
        let t23 = lit::<Real>(2.0) * m;
        let t24 = l_J * lit::<Real>(0.5);
        let t25 = l_B * t24;
        let t26 = cos_theta1 * cos_theta2;
        let t27 = sin_theta2 * sin_beta + cos_beta * t26;
        let t28 = l_B * m;
        let t29 = cos_beta * t12;
        let t30 = cos_theta1 * sin_theta2;
        let t31 = cos_theta2 * sin_beta - cos_beta * t30;
        let t32 = l_B * t10;
        let t33 = sin_theta2 * sin_gamma + cos_gamma * t26;
        let t34 = l_J * m;
        let t35 = cos_gamma * t14;
        let t36 = cos_theta2 * sin_gamma - cos_gamma * t30;
        let t37 = l_J * t10;
        let t38 = d * d;
        let t39 = t1 * m;
        let t40 = m * (t2 + t19);
        let t41 = t39 * cos_theta1 * t38;
        let t42 = sin_theta1 * t41;
        let t43 = t11 * (t5 + d * t0 * sin_theta2);
        let t44 = t7 * t17;
        let t45 = t4 + t3 * lit::<Real>(2.0);
        let t46 = (t9 + l_B * (t8 + t44 + lit::<Real>(2.0) * m_J * t45))
            * lit::<Real>(0.25) * sin_beta;
        let t47 = (l_J * (t44 + m_J * t45) + cos_gamma * lit::<Real>(4.0) * I_Jz)
            * lit::<Real>(0.25) * sin_gamma;
        let t48 = t46 * alpha_dot;
        let t49 = t47 * alpha_dot;
        let t50 = t40 * alpha_dot;
        let t51 = cos_theta1 * t17;
        let t52 = t16 * theta1_dot;
        let t53 = t20 * m * sin_theta1;
        let t54 = t42 * alpha_dot;
        let t55 = t16 * d_dot;
        let t56 = t11 * sin_theta1;
        let t57 = sin_theta2 * t10;
        let t58 = theta2_dot * t57;
        let t59 = t43 * alpha_dot;
        let t60 = theta1_dot * t57;
        let t61 = t18 * theta1_dot;
        let t62 = l_B * sin_beta;
        let t63 = cos_gamma * sin_beta - cos_beta * sin_gamma;
        let t64 = t25 * (m_J * t63 + t23 * t63);
        let t65 = t16 * alpha_dot;
        let t66 = t13 * t65;
        let t67 = t28 * t31;
        let t68 = t18 * alpha_dot;
        let t69 = t62 * t68;
        let t70 = alpha_dot * t57;
        let t71 = t13 * t70;
        let t72 = l_J * sin_gamma;
        let t73 = t15 * t65;
        let t74 = t34 * t36;
        let t75 = t68 * t72;
        let t76 = t15 * t70;
        let t77 = t13 * beta_dot;
        let t78 = t15 * gamma_dot;
        let t79 = t1 * t10;
        let t80 = sin_theta2 * t68 + theta1_dot * t79;
        let t81 = t21 * alpha_dot;
        let t82 = t10 * theta2_dot;
        let t83 = sin_theta2 * t38;
        let t84 = t41 * alpha_dot;
        let t85 = t52 * t83;
        let t86 = cos_theta1 * g;
        let mut mass = zeros::<Real, 6, 6>();
        mass[(0, 0)] = ((d * (t2 + t5 * sin_theta2 * lit::<Real>(2.0))
            + t3 * (t3 + t4 * lit::<Real>(2.0)) + t6 * cos_gamma * cos_gamma) * t7
            + cos_beta * (l_B * (t5 * lit::<Real>(4.0) * m_J + t8) + t9)
            + cos_gamma * cos_gamma * (t6 * m_J + lit::<Real>(4.0) * I_Jz)
            + lit::<Real>(4.0) * I_tot) * lit::<Real>(0.25);
        mass[(0, 1)] = t11 * t13;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = t11 * t15;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = t5 * sin_theta1 * t16;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = t17 * t18;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(0, 5)] = -t20 * t21;
        mass[(5, 0)] = mass[(0, 5)];
        mass[(1, 1)] = lit::<Real>(0.25)
            * (l_B * l_B * (t7 + m_B + lit::<Real>(4.0) * m_J) + lit::<Real>(4.0) * I_B);
        mass[(1, 2)] = (m_J * t22 + t22 * t23) * t25;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -t27 * t28;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = t11 * t29;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(1, 5)] = -t31 * t32;
        mass[(5, 1)] = mass[(1, 5)];
        mass[(2, 2)] = lit::<Real>(0.25)
            * (l_J * l_J * (t7 + m_J) + lit::<Real>(4.0) * I_J);
        mass[(2, 3)] = -t33 * t34;
        mass[(3, 2)] = mass[(2, 3)];
        mass[(2, 4)] = t11 * t35;
        mass[(4, 2)] = mass[(2, 4)];
        mass[(2, 5)] = -t36 * t37;
        mass[(5, 2)] = mass[(2, 5)];
        mass[(3, 3)] = m;
        mass[(4, 4)] = t38 * t39;
        mass[(5, 5)] = m * t38;
        let mut coriolis = zeros::<Real, 6, 6>();
        coriolis[(0, 0)] = d_dot * t40 + theta1_dot * t42 + theta2_dot * t43
            - beta_dot * t46 - gamma_dot * t47;
        coriolis[(0, 1)] = t11 * t29 * beta_dot - t48;
        coriolis[(0, 2)] = t11 * t35 * gamma_dot - t49;
        coriolis[(0, 3)] = t50 + t51 * t52 - theta2_dot * t53;
        coriolis[(0, 4)] = t54 + t51 * t55 - t17 * theta1_dot * t56 - t51 * t58;
        coriolis[(0, 5)] = t59 - d_dot * t53 - t51 * t60 - t5 * theta2_dot * t56;
        coriolis[(1, 0)] = t48 + t13 * t55 + t61 * t62 - t13 * t58;
        coriolis[(1, 2)] = gamma_dot * t64;
        coriolis[(1, 3)] = t66 + t29 * t52 - theta2_dot * t67;
        coriolis[(1, 4)] = t69 + t29 * t55 + t3 * t61 - t29 * t58;
        coriolis[(1, 5)] = t27 * t32 * theta2_dot - t71 - d_dot * t67 - t29 * t60;
        coriolis[(2, 0)] = t49 + t15 * t55 + t61 * t72 - t15 * t58;
        coriolis[(2, 1)] = -beta_dot * t64;
        coriolis[(2, 3)] = t73 + t35 * t52 - theta2_dot * t74;
        coriolis[(2, 4)] = t75 + t35 * t55 + t4 * t61 - t35 * t58;
        coriolis[(2, 5)] = t33 * t37 * theta2_dot - t76 - d_dot * t74 - t35 * t60;
        coriolis[(3, 0)] = t21 * theta2_dot - t50 - t16 * t77 - t16 * t78
            - sin_theta2 * t61;
        coriolis[(3, 1)] = t28 * beta_dot * (sin_beta * t26 - cos_beta * sin_theta2)
            - t66;
        coriolis[(3, 2)] = t34 * gamma_dot * (sin_gamma * t26 - cos_gamma * sin_theta2)
            - t73;
        coriolis[(3, 4)] = -t80;
        coriolis[(3, 5)] = t81 - t82;
        coriolis[(4, 0)] = sin_theta2 * t18 * d_dot + t41 * theta2_dot - t54
            - t18 * beta_dot * t62 - t18 * gamma_dot * t72;
        coriolis[(4, 1)] = -(t69 + t11 * t77);
        coriolis[(4, 2)] = -(t75 + t11 * t78);
        coriolis[(4, 3)] = t80;
        coriolis[(4, 4)] = d_dot * t79 - t16 * theta2_dot * t83;
        coriolis[(4, 5)] = t84 - t85;
        coriolis[(5, 0)] = t57 * t77 + t57 * t78 - t59 - t21 * d_dot - theta1_dot * t41;
        coriolis[(5, 1)] = t71
            - t32 * beta_dot * (sin_beta * t30 + cos_theta2 * cos_beta);
        coriolis[(5, 2)] = t76
            - t37 * gamma_dot * (sin_gamma * t30 + cos_theta2 * cos_gamma);
        coriolis[(5, 3)] = t82 - t81;
        coriolis[(5, 4)] = t85 - t84;
        coriolis[(5, 5)] = t10 * d_dot;
        let mut gravity = zeros::<Real, 6, 1>();
        gravity[1] = t3 * lit::<Real>(0.5) * (m_B + t23 + lit::<Real>(2.0) * m_J) * g;
        gravity[2] = cos_gamma * t24 * g * (m_J + t23);
        gravity[3] = -t16 * t86;
        gravity[4] = t56 * g;
        gravity[5] = t57 * t86;
        (mass, coriolis, gravity)
    }

    fn mass_coriolis_force_gravity<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 6>,
        qd: &SVector<Real, 6>,
    ) -> (SMatrix<Real, 6, 6>, SVector<Real, 6>, SVector<Real, 6>) {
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
        let I_tot = params.I_tot;
        let I_B = params.I_B;
        let I_J = params.I_J;
        let I_Bz = params.I_Bz;
        let I_Jz = params.I_Jz;
        let g = params.g;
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
        let t7 = l_J * l_J;
        let t8 = lit::<Real>(4.0) * m;
        let t9 = t3 * m_B;
        let t10 = cos_beta * lit::<Real>(4.0) * I_Bz;
        let t11 = d * m;
        let t12 = cos_theta2 * t11;
        let t13 = sin_theta1 * t12;
        let t14 = l_B * sin_beta;
        let t15 = l_J * sin_gamma;
        let t16 = cos_theta2 * m;
        let t17 = t5 + d * sin_theta2;
        let t18 = t5 * sin_theta2;
        let t19 = d + t18;
        let t20 = sin_beta * sin_gamma + cos_beta * cos_gamma;
        let t21 = lit::<Real>(2.0) * m;
        let t22 = l_B * lit::<Real>(0.5);
        let t23 = cos_theta1 * cos_theta2;
        let t24 = l_B * (sin_theta2 * sin_beta + cos_beta * t23);
        let t25 = cos_theta1 * sin_theta2;
        let t26 = l_B * (cos_theta2 * sin_beta - cos_beta * t25);
        let t27 = l_J * (sin_theta2 * sin_gamma + cos_gamma * t23);
        let t28 = l_J * (cos_theta2 * sin_gamma - cos_gamma * t25);
        let t29 = d * d;
        let t30 = t29 * t1 * m;
        let t31 = t2 + t18;
        let t32 = lit::<Real>(2.0) * alpha_dot;
        let t33 = cos_theta1 * theta1_dot;
        let t34 = sin_theta1 * t32;
        let t35 = t5 + d * t0 * sin_theta2;
        let t36 = t12 * t32;
        let t37 = l_B * beta_dot;
        let t38 = beta_dot * t37;
        let t39 = t13 * t38;
        let t40 = l_J * gamma_dot;
        let t41 = gamma_dot * t40;
        let t42 = t13 * t41;
        let t43 = lit::<Real>(2.0) * d_dot;
        let t44 = t17 * t33;
        let t45 = lit::<Real>(0.25) * t32;
        let t46 = t8 * t17;
        let t47 = t4 + t3 * lit::<Real>(2.0);
        let t48 = sin_beta * (t10 + l_B * (t9 + t46 + lit::<Real>(2.0) * m_J * t47));
        let t49 = sin_gamma
            * (l_J * (t46 + m_J * t47) + cos_gamma * lit::<Real>(4.0) * I_Jz);
        let t50 = m * theta2_dot;
        let t51 = sin_theta1 * t43;
        let t52 = t11 * theta2_dot;
        let t53 = t6 * t52;
        let t54 = alpha_dot * lit::<Real>(0.25) * alpha_dot;
        let t55 = t16 * t34;
        let t56 = d_dot * t55;
        let t57 = t33 * t36;
        let t58 = cos_gamma * sin_beta - cos_beta * sin_gamma;
        let t59 = m_J * t58 + t21 * t58;
        let t60 = t16 * theta1_dot;
        let t61 = t51 * t60;
        let t62 = t33 * t12 * theta1_dot;
        let t63 = theta2_dot * t52;
        let t64 = sin_theta2 * t34;
        let t65 = t52 * t64;
        let t66 = t43 * t50;
        let t67 = t53 * sin_theta1 * theta1_dot;
        let t68 = sin_beta * t37;
        let t69 = sin_gamma * t40;
        let t70 = t11 * t1 * theta1_dot;
        let t71 = t30 * t32;
        let t72 = cos_theta1 * t36;
        let t73 = t29 * t60;
        let t74 = t11 * t64;
        let t75 = lit::<Real>(0.5) * g;
        let mut mass = zeros::<Real, 6, 6>();
        mass[(0, 0)] = ((d * (t2 + t5 * t6) + t3 * (t3 + t4 * lit::<Real>(2.0))
            + t7 * cos_gamma * cos_gamma) * t8
            + cos_beta * (l_B * (t5 * lit::<Real>(4.0) * m_J + t9) + t10)
            + cos_gamma * cos_gamma * (t7 * m_J + lit::<Real>(4.0) * I_Jz)
            + lit::<Real>(4.0) * I_tot) * lit::<Real>(0.25);
        mass[(0, 1)] = t13 * t14;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = t13 * t15;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = t5 * sin_theta1 * t16;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = cos_theta1 * t12 * t17;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(0, 5)] = -sin_theta1 * t11 * t19;
        mass[(5, 0)] = mass[(0, 5)];
        mass[(1, 1)] = lit::<Real>(0.25)
            * (l_B * l_B * (t8 + m_B + lit::<Real>(4.0) * m_J) + lit::<Real>(4.0) * I_B);
        mass[(1, 2)] = l_J * (m_J * t20 + t20 * t21) * t22;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -m * t24;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = t3 * t13;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(1, 5)] = -t11 * t26;
        mass[(5, 1)] = mass[(1, 5)];
        mass[(2, 2)] = lit::<Real>(0.25)
            * (l_J * l_J * (t8 + m_J) + lit::<Real>(4.0) * I_J);
        mass[(2, 3)] = -m * t27;
        mass[(3, 2)] = mass[(2, 3)];
        mass[(2, 4)] = t4 * t13;
        mass[(4, 2)] = mass[(2, 4)];
        mass[(2, 5)] = -t11 * t28;
        mass[(5, 2)] = mass[(2, 5)];
        mass[(3, 3)] = m;
        mass[(4, 4)] = t30;
        mass[(5, 5)] = m * t29;
        let mut coriolis_force = zeros::<Real, 6, 1>();
        coriolis_force[0] = m * t31 * d_dot * t32 + t30 * t33 * t34
            + t35 * theta2_dot * t36 + cos_beta * t39 + cos_gamma * t42 + t16 * t43 * t44
            - beta_dot * t45 * t48 - gamma_dot * t45 * t49 - t19 * t50 * t51
            - t13 * theta1_dot * t17 * theta1_dot - t44 * t53
            - t13 * theta2_dot * t5 * theta2_dot;
        coriolis_force[1] = t48 * t54 + t14 * t56 + t14 * t57 + t22 * t41 * t59
            + t3 * t61 + t3 * t62 + t24 * t63 - t14 * t65 - t26 * t66 - t3 * t67;
        coriolis_force[2] = t49 * t54 + t15 * t56 + t15 * t57 + t4 * t61 + t4 * t62
            + t27 * t63 - t15 * t65 - l_J * lit::<Real>(0.5) * t38 * t59 - t28 * t66
            - t4 * t67;
        coriolis_force[3] = t34 * t52
            + m * t38 * (sin_beta * t23 - cos_beta * sin_theta2)
            + m * t41 * (sin_gamma * t23 - cos_gamma * sin_theta2) - t63
            - t31 * alpha_dot * m * alpha_dot - t55 * t68 - t55 * t69 - sin_theta2 * t57
            - theta1_dot * t70;
        coriolis_force[4] = t25 * d_dot * t36 + cos_theta1 * theta2_dot * t71 + t43 * t70
            - sin_theta1 * t30 * alpha_dot * cos_theta1 * alpha_dot - t68 * t72
            - t69 * t72 - sin_beta * t39 - sin_gamma * t42 - t6 * theta2_dot * t73;
        coriolis_force[5] = t68 * t74 + t69 * t74 + t43 * t52
            + sin_theta2 * theta1_dot * t73 - t12 * alpha_dot * alpha_dot * t35
            - t11 * d_dot * t34 - t33 * t71
            - t11 * t38 * (sin_beta * t25 + cos_theta2 * cos_beta)
            - t11 * t41 * (sin_gamma * t25 + cos_theta2 * cos_gamma);
        let mut gravity = zeros::<Real, 6, 1>();
        gravity[1] = t3 * (m_B + t21 + lit::<Real>(2.0) * m_J) * t75;
        gravity[2] = t4 * t75 * (m_J + t21);
        gravity[3] = -cos_theta1 * t16 * g;
        gravity[4] = t13 * g;
        gravity[5] = t11 * t25 * g;
        (mass, coriolis_force, gravity)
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
        let m_B = params.m_B;
        let m_J = params.m_J;
        let m = params.m;
        let l_B = params.l_B;
        let l_J = params.l_J;
        let g = params.g;
        let t0 = lit::<Real>(2.0) * m;
        let sin_beta = beta.simd_sin();
        let t1 = g * lit::<Real>(0.5);
        let sin_gamma = gamma.simd_sin();
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t2 = m * g;
        let t3 = sin_theta1 * t2;
        let t4 = t2 * cos_theta1;
        let t5 = cos_theta2 * t4 * d;
        let mut stiffness = zeros::<Real, 6, 6>();
        stiffness[(1, 1)] = -(m_B + m_J * lit::<Real>(2.0) + t0) * l_B * sin_beta * t1;
        stiffness[(2, 2)] = -t1 * (m_J + t0) * l_J * sin_gamma;
        stiffness[(3, 4)] = cos_theta2 * t3;
        stiffness[(4, 3)] = stiffness[(3, 4)];
        stiffness[(3, 5)] = sin_theta2 * t4;
        stiffness[(5, 3)] = stiffness[(3, 5)];
        stiffness[(4, 4)] = t5;
        stiffness[(4, 5)] = -t3 * sin_theta2 * d;
        stiffness[(5, 4)] = stiffness[(4, 5)];
        stiffness[(5, 5)] = t5;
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
        let m_J = params.m_J;
        let m = params.m;
        let l_B = params.l_B;
        let l_J = params.l_J;
        let I_tot = params.I_tot;
        let I_B = params.I_B;
        let I_J = params.I_J;
        let I_Bz = params.I_Bz;
        let I_Jz = params.I_Jz;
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
        let t13 = lit::<Real>(4.0) * m_J;
        let t14 = m_J * l_J * l_J;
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
                    * (l_B * (t2 * t13 + l_B * cos_beta * m_B)
                        + cos_beta * lit::<Real>(4.0) * I_Bz)
                    + cos_gamma * cos_gamma * (t14 + lit::<Real>(4.0) * I_Jz)
                    + lit::<Real>(4.0) * I_tot)
            + beta_dot
                * (l_B * (t13 * (t5 + t6 * t10) + t5 * m_B)
                    + beta_dot * lit::<Real>(4.0) * I_B)
            + (t14 + lit::<Real>(4.0) * I_J) * gamma_dot * gamma_dot)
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
        let m_T = params.m_T;
        let h_T = params.h_T;
        let g = params.g;
        let cos_theta1 = theta1.simd_cos();
        let cos_theta2 = theta2.simd_cos();
        let sin_beta = beta.simd_sin();
        let t0 = l_B * sin_beta;
        let sin_gamma = gamma.simd_sin();
        let t1 = l_J * sin_gamma;
        -((d * cos_theta1 * cos_theta2 - t0 - t1) * lit::<Real>(2.0) * m + m_T * h_T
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
        let t30 = lit::<Real>(4.0) * m;
        let t31 = l_B * lit::<Real>(2.0);
        let t32 = alpha_ddot * t24;
        let t33 = t29 - cos_beta * alpha_ddot;
        let t34 = m_J * l_J * l_J + lit::<Real>(4.0) * I_Jz;
        let t35 = l_J * (t22 + cos_gamma * t21);
        let t36 = alpha_dot - sin_theta1 * t23;
        let t37 = sin_theta1 * alpha_ddot - theta2_ddot;
        let t38 = alpha_dot * t24;
        let t39 = cos_theta2 * t9;
        let t40 = d
            * (alpha_dot * (sin_theta2 * t36 + t6 * t26) + cos_theta2 * t37
                + sin_theta2 * t19) + alpha_dot * (t38 + t9 * t12)
            - (theta2_dot * t39 + sin_theta2 * d_ddot);
        let t41 = sin_gamma * t21 - cos_gamma * gamma_ddot;
        let t42 = l_J * t41 - g;
        let t43 = t8 * t26 - cos_theta2 * theta1_ddot;
        let t44 = theta1_dot * theta1_dot;
        let t45 = t6 * d_ddot
            + d
                * (sin_theta1 * t43
                    - cos_theta1 * (cos_theta2 * (t19 + t44) + sin_theta2 * theta2_ddot))
            - t9 * (theta1_dot * t12 + cos_theta1 * t8);
        let t46 = alpha_dot * alpha_dot;
        let t47 = t22 + cos_gamma * (t21 + t46);
        let t48 = cos_beta * sin_beta;
        let t49 = l_B * (beta_ddot + t46 * t48);
        let t50 = lit::<Real>(2.0) * g;
        let t51 = l_B * (t20 + cos_beta * t18);
        let t52 = l_B * (sin_beta * t18 - cos_beta * beta_ddot);
        let t53 = t18 + t46;
        let t54 = sin_gamma * cos_gamma;
        let t55 = t42 + t52;
        let t56 = cos_theta2 * d;
        let t57 = sin_theta1 * (t5 * (t1 + t3) - t32) + t44 * t56;
        let t58 = alpha_dot * sin_theta1;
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
                    - d * (t27 - alpha_ddot))) * t30
            + cos_beta
                * (l_B
                    * (lit::<Real>(4.0) * (alpha_dot * (t3 + t0 * t31) - t32) * m_J
                        + l_B * t33 * m_B) + lit::<Real>(4.0) * t33 * I_Bz)
            + cos_gamma
                * (t5 * (t2 * t34 + t0 * l_J * t31 * m_J) - alpha_ddot * cos_gamma * t34)
            - alpha_ddot * lit::<Real>(4.0) * I_tot) * lit::<Real>(0.25);
        tau[1] = lit::<Real>(0.25)
            * (l_B
                * (t30
                    * (sin_beta * (t35 + t40) + l_B * beta_ddot - cos_beta * (t42 + t45))
                    + lit::<Real>(2.0) * m_J
                        * (l_J * (sin_beta * t47 - cos_beta * t41)
                            + lit::<Real>(2.0) * (t49 + cos_beta * g))
                    + m_B * (t49 + cos_beta * t50))
                + lit::<Real>(4.0) * (I_Bz * t46 * t48 + beta_ddot * I_B));
        tau[2] = lit::<Real>(0.25)
            * (l_J
                * (t30
                    * (sin_gamma * (t40 + t51) + l_J * gamma_ddot
                        - cos_gamma * (t45 + t52 - g))
                    + m_J
                        * (t31
                            * (cos_beta * (sin_gamma * t53 + cos_gamma * beta_ddot)
                                - sin_beta * (cos_gamma * t18 - sin_gamma * beta_ddot))
                            + l_J * (gamma_ddot + t46 * t54) + cos_gamma * t50))
                + lit::<Real>(4.0) * (I_Jz * t46 * t54 + gamma_ddot * I_J));
        tau[3] = -m
            * (cos_theta2
                * (cos_theta1 * (alpha_dot * d * (sin_theta2 * t26 - t25) - t55) + t57)
                + sin_theta2 * (l_B * (t20 + cos_beta * t53) + l_J * t47)
                + d * (t19 + alpha_dot * t36) - d_ddot);
        tau[4] = -m * t56
            * (sin_theta1 * t55 + d * t43
                - cos_theta1
                    * (alpha_ddot * t17
                        - alpha_dot * (t4 * lit::<Real>(2.0) + t56 * (t58 - t23)))
                - theta1_dot * t39);
        tau[5] = -d * m
            * (sin_theta2 * (cos_theta1 * (t55 + t16 * t46) - t57)
                + cos_theta2 * (t35 + t51 + alpha_dot * (t38 + t16 * t26)) + d * t37
                + t9 * (t58 - theta2_dot));
        tau
    }

    fn inverse_dynamics_derivatives<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 6>,
        qd: &SVector<Real, 6>,
        qdd: &SVector<Real, 6>,
    ) -> (SMatrix<Real, 6, 6>, SMatrix<Real, 6, 6>) {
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
        let t14 = l_B * lit::<Real>(2.0);
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t15 = alpha_ddot * cos_beta;
        let t16 = theta2_dot * sin_theta1;
        let t17 = alpha_dot - t16;
        let t18 = cos_theta1 * cos_theta2;
        let t19 = theta1_dot * t18;
        let t20 = sin_theta2 * t17 + t19;
        let t21 = lit::<Real>(2.0) * d_dot;
        let t22 = sin_theta1 * cos_theta2;
        let t23 = d_ddot * t22;
        let t24 = t20 * t21 + t23;
        let (sin_gamma, cos_gamma) = gamma.simd_sin_cos();
        let t25 = alpha_dot * sin_gamma;
        let t26 = sin_theta2 * d;
        let t27 = t14 * cos_beta;
        let t28 = cos_gamma * l_J;
        let t29 = cos_theta2 * d;
        let t30 = sin_theta1 * t29;
        let t31 = lit::<Real>(2.0) * m;
        let t32 = t27 + t28;
        let t33 = lit::<Real>(2.0) * m_J;
        let t34 = t32 * t33;
        let t35 = l_B * cos_beta * m_B;
        let t36 = t34 + t35;
        let t37 = lit::<Real>(1.0) - lit::<Real>(2.0) * cos_beta * cos_beta;
        let t38 = gamma_dot * sin_gamma;
        let t39 = alpha_dot * t37;
        let t40 = lit::<Real>(4.0) * I_Bz;
        let t41 = gamma_dot * gamma_dot;
        let t42 = t41 - t3;
        let t43 = beta_dot * sin_beta;
        let t44 = l_B * cos_beta;
        let t45 = lit::<Real>(2.0) * t28;
        let t46 = lit::<Real>(1.0) - lit::<Real>(2.0) * cos_gamma * cos_gamma;
        let t47 = alpha_ddot * sin_gamma;
        let t48 = alpha_dot * t46;
        let t49 = lit::<Real>(4.0) * I_Jz;
        let t50 = alpha_dot * lit::<Real>(4.0);
        let t51 = cos_theta1 * t29;
        let t52 = t28 + t44;
        let t53 = lit::<Real>(2.0) * t26 + t52;
        let t54 = sin_beta * beta_ddot;
        let t55 = sin_gamma * gamma_ddot;
        let t56 = cos_theta1 * sin_theta2;
        let t57 = alpha_dot * t56 + theta1_dot * cos_theta2;
        let t58 = theta2_dot * lit::<Real>(2.0);
        let t59 = theta1_ddot * sin_theta2;
        let t60 = alpha_ddot * t18;
        let t61 = theta1_ddot * t52;
        let t62 = alpha_dot * t18;
        let t63 = theta1_dot * sin_theta2;
        let t64 = t62 - t63;
        let t65 = theta2_dot * t52;
        let t66 = t5 * t65;
        let t67 = t5 * t43;
        let t68 = t5 * t38;
        let t69 = sin_theta1 * sin_theta2;
        let t70 = t19 - theta2_dot * t69;
        let t71 = d_dot * t22;
        let t72 = l_B * (t54 + t4 * cos_beta) + l_J * (t55 + cos_gamma * t42);
        let t73 = t26 + t52;
        let t74 = theta2_dot * t29;
        let t75 = sin_theta2 * d_dot;
        let t76 = d + sin_theta2 * t52;
        let t77 = theta1_dot * sin_theta1;
        let t78 = cos_theta1 * d_dot;
        let t79 = d_ddot * t52;
        let t80 = theta1_dot * t52;
        let t81 = theta1_dot * t51;
        let t82 = cos_theta1 * alpha_ddot;
        let t83 = t5 * cos_theta1;
        let t84 = d_dot * t83;
        let t85 = lit::<Real>(2.0) * cos_theta2;
        let t86 = theta1_ddot + theta2_dot * t83;
        let t87 = t9 - t11;
        let t88 = t1 * lit::<Real>(2.0);
        let t89 = alpha_dot * t52;
        let t90 = sin_theta1 * t65;
        let t91 = t21 * t22;
        let t92 = l_J * (t55 + cos_gamma * t41);
        let t93 = alpha_dot - sin_theta1 * t58;
        let t94 = sin_theta1 * alpha_ddot;
        let t95 = t94 - theta2_ddot;
        let t96 = alpha_dot * (sin_theta2 * t93 + t7 * t18) + cos_theta2 * t95
            + t2 * sin_theta2;
        let t97 = sin_theta2 * d_ddot - (d * t96 - theta2_dot * cos_theta2 * t21);
        let t98 = sin_gamma * t41 - cos_gamma * gamma_ddot;
        let t99 = l_J * t98 - g;
        let t100 = theta2_dot * t56 + theta1_dot * t22;
        let t101 = t8 * sin_theta2 - theta1_ddot * cos_theta2;
        let t102 = t3 * cos_theta2 + theta2_ddot * sin_theta2;
        let t103 = sin_theta1 * t101 - cos_theta1 * t102;
        let t104 = t21 * t100 - (t18 * d_ddot + d * t103);
        let t105 = alpha_dot * alpha_dot;
        let t106 = m * lit::<Real>(4.0);
        let t107 = l_B * alpha_dot * t39;
        let t108 = t41 + t105;
        let t109 = t55 + cos_gamma * t108;
        let t110 = lit::<Real>(2.0) * g;
        let t111 = t31 + m_J;
        let t112 = alpha_dot * alpha_dot * t111;
        let t113 = cos_gamma * t111;
        let t114 = sin_gamma * t111;
        let t115 = l_B * l_J;
        let t116 = lit::<Real>(0.5) * t115;
        let t117 = l_B * m;
        let t118 = sin_theta1 * t102 + cos_theta1 * t101;
        let t119 = t5 * t100 - t60;
        let t120 = alpha_dot * sin_beta;
        let t121 = cos_beta * t70 + t18 * t120;
        let t122 = sin_theta2 * t95 - alpha_dot * (cos_theta2 * t93 - t7 * t56)
            - t2 * cos_theta2;
        let t123 = cos_theta1 * (t3 * sin_theta2 - cos_theta2 * theta2_ddot)
            + sin_theta1 * (t59 + cos_theta2 * t8);
        let t124 = sin_theta1 * alpha_dot;
        let t125 = t124 - theta2_dot;
        let t126 = sin_beta * t125 + cos_beta * t77;
        let t127 = theta2_dot * cos_beta;
        let t128 = sin_theta2 * t126 - t18 * t127;
        let t129 = cos_theta2 * sin_beta - cos_beta * t56;
        let t130 = l_B * (t54 + t0 * cos_beta);
        let t131 = l_B * (t0 * sin_beta - cos_beta * beta_ddot);
        let t132 = t0 + t105;
        let t133 = l_J * m;
        let t134 = cos_gamma * t70 + t18 * t25;
        let t135 = sin_gamma * t125 + cos_gamma * t77;
        let t136 = theta2_dot * cos_gamma;
        let t137 = sin_theta2 * t135 - t18 * t136;
        let t138 = cos_theta2 * sin_gamma - cos_gamma * t56;
        let t139 = sin_theta1 * t5;
        let t140 = beta_dot * (t139 - beta_dot * cos_theta1);
        let t141 = t94 - cos_theta1 * beta_ddot;
        let t142 = gamma_dot * (t139 - cos_theta1 * gamma_dot);
        let t143 = t94 - cos_theta1 * gamma_ddot;
        let t144 = cos_theta1 * cos_theta1;
        let t145 = cos_theta2 * cos_theta2;
        let t146 = alpha_dot * (lit::<Real>(1.0) - t144 * t145);
        let t147 = theta1_dot * sin_theta2 * t18;
        let t148 = t5 * d;
        let t149 = t99 + t131;
        let t150 = l_J * t38;
        let t151 = l_B * t43 + t150;
        let t152 = alpha_ddot * t52;
        let t153 = t5 * t151 - t152;
        let t154 = cos_theta1 * t153;
        let t155 = d * t83;
        let t156 = t149 + lit::<Real>(2.0) * t51 * t105;
        let t157 = cos_theta1 * t156;
        let t158 = sin_theta1 * t153 + t29 * t88;
        let t159 = sin_theta2 * (t157 - t158)
            + cos_theta2 * (t92 + t130 + alpha_dot * (t89 + lit::<Real>(4.0) * t81));
        let t160 = beta_dot * sin_theta1;
        let t161 = beta_dot * cos_beta;
        let t162 = sin_theta1 * gamma_dot;
        let t163 = t75 - t151;
        let t164 = lit::<Real>(2.0) * t145;
        let t165 = lit::<Real>(1.0) - t164;
        let t166 = sin_theta1 * t156;
        let t167 = d * m;
        let t168 = t52 + t26 * t144;
        let t169 = sin_theta2 * t151;
        let t170 = cos_beta * t40;
        let t171 = t32 * m_J;
        let t172 = cos_gamma * t49;
        let t173 = t73 * t106;
        let t174 = t34 + t35 + t173;
        let t175 = t30 * t106;
        let t176 = theta1_dot * t73;
        let t177 = d_dot * t52;
        let t178 = alpha_dot * t168;
        let t179 = cos_gamma * sin_beta - cos_beta * sin_gamma;
        let t180 = t115 * (m_J * t179 + t31 * t179);
        let t181 = l_B * t31;
        let t182 = l_J * t31;
        let t183 = t29 * t31;
        let t184 = t57 * t183;
        let t185 = d * t31;
        let t186 = t125 * t185;
        let t187 = alpha_dot * cos_theta1;
        let t188 = cos_theta2 * t31 * t64 * d * d;
        let mut dtau_dq = zeros::<Real, 6, 6>();
        dtau_dq[(0, 1)] = -(l_B
            * (((((t4 * sin_theta1 + t6) * cos_theta2 - t13) * d + t14 * t15 + t24
                - lit::<Real>(2.0) * (gamma_dot * t25 - alpha_ddot * cos_gamma) * l_J)
                * sin_beta + beta_dot * t5 * (cos_beta * (t26 + t27 + t28) - l_B)
                - cos_beta * beta_ddot * t30) * t31 + alpha_ddot * sin_beta * t36
                - alpha_dot
                    * (beta_dot
                        * (l_B * (m_B * t37 + m_J * t37 * lit::<Real>(4.0))
                            - cos_beta * t28 * t33) + l_J * sin_beta * t33 * t38))
            - (beta_dot * t39 - t15 * sin_beta) * t40) * lit::<Real>(0.5);
        dtau_dq[(0, 2)] = -lit::<Real>(0.5)
            * (l_J
                * (t31
                    * (sin_gamma
                        * (t24 + d * (cos_theta2 * (t6 + sin_theta1 * t42) - t13)
                            + t11 * t28 - t14 * (alpha_dot * t43 - t15))
                        + t5 * gamma_dot * (cos_gamma * (t26 + t44 + t45) - l_J)
                        - cos_gamma * t30 * gamma_ddot)
                    - m_J
                        * (alpha_dot
                            * (t14 * sin_gamma * t43
                                - gamma_dot * (t14 * cos_beta * cos_gamma - l_J * t46))
                            - t32 * t47)) - (gamma_dot * t48 - cos_gamma * t47) * t49);
        dtau_dq[(0, 3)] = m
            * (cos_theta2
                * (sin_theta1
                    * (theta1_dot * (t50 * t51 - theta1_dot * t53)
                        + l_B * (cos_beta * (t0 - t2) + t54)
                        + l_J * (cos_gamma * (t41 - t2) + t55))
                    + cos_theta1
                        * (lit::<Real>(2.0) * d * (t57 * t58 + t59 - t60) + t61
                            - t21 * t64) + t66)
                - sin_theta2
                    * (l_B * (t12 * cos_beta + t67) + l_J * (t12 * cos_gamma + t68))
                - lit::<Real>(2.0) * (d * (t10 - alpha_ddot) - t17 * d_dot));
        dtau_dq[(0, 4)] = m
            * (d
                * (cos_theta2
                    * (cos_theta1
                        * (d * (t50 * t70 + t11 * t22 - t1 * sin_theta2) + t50 * t71
                            + t72) - sin_theta1 * (theta1_ddot * t73 + t7 * (t74 + t75))
                        - theta1_dot * t5 * t29) + t58 * (t76 * t77 - t78)
                    - cos_theta1 * theta2_ddot * t76) + t18 * t79
                - t21 * (t22 * t80 + t56 * t65));
        dtau_dq[(0, 5)] = -m
            * (d
                * (sin_theta2
                    * (t66 + sin_theta1 * (t72 + t50 * t81)
                        + cos_theta1 * (t61 + (d * (t8 - t82) - t84) * t85))
                    + d * (cos_theta1 * t86 - t1 * sin_theta1)
                    + theta1_dot * cos_theta1 * t21
                    - cos_theta2
                        * (lit::<Real>(2.0) * cos_theta1
                            * (theta1_dot * (cos_theta2 * t21 - t65) + t29 * t86)
                            - l_B * (t67 + cos_beta * t87)
                            - l_J * (t68 + cos_gamma * t87) - t30 * t88)) + t69 * t79
                - t21 * (cos_theta2 * (t89 - t90) - t56 * t80));
        dtau_dq[(1, 1)] = (l_B
            * ((cos_beta * (alpha_dot * (alpha_dot * t32 + t91) + t92 - t97)
                + sin_beta * (t99 - t104) - l_B * t105) * t106
                - t33
                    * (lit::<Real>(2.0) * (t107 + sin_beta * g)
                        - l_J * (cos_beta * t109 + sin_beta * t98))
                - m_B * (t107 + sin_beta * t110)) - t37 * t40 * t105)
            * lit::<Real>(0.25);
        dtau_dq[(1, 2)] = -(sin_beta
            * (sin_gamma * (t112 + t41 * t111) - gamma_ddot * t113)
            + cos_beta * (gamma_dot * gamma_dot * t113 + gamma_ddot * t114)) * t116;
        dtau_dq[(1, 3)] = (sin_beta * t96 - cos_beta * t103) * t117;
        dtau_dq[(1, 4)] = -t117
            * (d * (cos_beta * t118 + sin_beta * t119) - t21 * t121 - cos_beta * t23);
        dtau_dq[(1, 5)] = -t117
            * (d * (sin_beta * t122 + cos_beta * t123) + t21 * t128 + d_ddot * t129);
        dtau_dq[(2, 1)] = -t116
            * (sin_beta * (sin_gamma * (t112 + t0 * t111) + beta_ddot * t113)
                + cos_beta * (beta_dot * beta_dot * t113 - beta_ddot * t114));
        dtau_dq[(2, 2)] = lit::<Real>(0.25)
            * (l_J
                * (t106
                    * (cos_gamma
                        * (alpha_dot * (t91 + alpha_dot * (t44 + t45)) + t130 - t97)
                        + sin_gamma * (t131 - g - t104) - l_J * t105)
                    + m_J
                        * (t14
                            * (cos_beta * (cos_gamma * t132 - sin_gamma * beta_ddot)
                                + sin_beta * (cos_gamma * beta_ddot + t0 * sin_gamma))
                            - alpha_dot * l_J * t48 - sin_gamma * t110))
                - t46 * t49 * t105);
        dtau_dq[(2, 3)] = (sin_gamma * t96 - cos_gamma * t103) * t133;
        dtau_dq[(2, 4)] = -t133
            * (d * (cos_gamma * t118 + sin_gamma * t119) - t21 * t134 - t23 * cos_gamma);
        dtau_dq[(2, 5)] = -t133
            * (d * (sin_gamma * t122 + cos_gamma * t123) + t21 * t137 + d_ddot * t138);
        dtau_dq[(3, 1)] = -t117
            * (cos_beta * (cos_theta2 * t140 + sin_theta2 * beta_ddot)
                - sin_beta * (sin_theta2 * t132 - cos_theta2 * t141));
        dtau_dq[(3, 2)] = -t133
            * (cos_gamma * (cos_theta2 * t142 + sin_theta2 * gamma_ddot)
                - sin_gamma * (sin_theta2 * t108 - cos_theta2 * t143));
        dtau_dq[(3, 3)] = -m
            * (t2 + alpha_dot * (t146 + lit::<Real>(2.0) * (t147 - t16)) + t1 * t145);
        dtau_dq[(3, 4)] = m
            * (cos_theta2 * (sin_theta1 * ((t63 - t62) * t148 - t149) - t154)
                + theta2_dot * t155);
        dtau_dq[(3, 5)] = m * (theta1_dot * t155 - t159);
        dtau_dq[(4, 1)] = -t29 * t117
            * ((t83 + t160) * t161 + sin_beta * (t82 + sin_theta1 * beta_ddot));
        dtau_dq[(4, 2)] = -t29 * t133
            * (gamma_dot * cos_gamma * (t83 + t162)
                + sin_gamma * (t82 + sin_theta1 * gamma_ddot));
        dtau_dq[(4, 3)] = cos_theta2 * m
            * (cos_theta1 * (alpha_ddot * t53 - t5 * (t29 * (t124 - t58) - t163))
                - sin_theta1 * t149
                - lit::<Real>(2.0) * (d * t101 - theta1_dot * cos_theta2 * d_dot));
        dtau_dq[(4, 4)] = t29 * m
            * (t29 * t105 - t157 - sin_theta1 * (t5 * (t74 + t163) + alpha_ddot * t73));
        dtau_dq[(4, 5)] = (d
            * (t8 * t165 + cos_theta1 * alpha_ddot * (t164 - lit::<Real>(1.0)))
            - sin_theta2
                * (cos_theta1 * (t152 + t5 * (t29 * t58 - t151))
                    + t85 * (theta1_ddot * d + theta1_dot * t21) - t166)
            - d_dot * t83 * t165) * t167;
        dtau_dq[(5, 1)] = d * t117
            * (sin_beta * (sin_theta2 * t141 + cos_theta2 * t132)
                + cos_beta * (sin_theta2 * t140 - cos_theta2 * beta_ddot));
        dtau_dq[(5, 2)] = d * t133
            * (sin_gamma * (sin_theta2 * t143 + cos_theta2 * t108)
                + cos_gamma * (sin_theta2 * t142 - cos_theta2 * gamma_ddot));
        dtau_dq[(5, 3)] = -m * (t159 + lit::<Real>(2.0) * (d * t95 + d_dot * t125));
        dtau_dq[(5, 4)] = t167
            * (sin_theta2 * (t154 + t166) + d * (t5 * t77 * t145 - t82) - t84);
        dtau_dq[(5, 5)] = t167
            * (cos_theta2 * (t158 + cos_theta1 * (t148 * (t7 * sin_theta2 - t62) - t149))
                + sin_theta2 * (l_B * (t54 + cos_beta * t132) + l_J * t109)
                + d * (t105 * t144 - t1));
        let mut dtau_dqd = zeros::<Real, 6, 6>();
        dtau_dqd[(0, 0)] = -lit::<Real>(0.5)
            * (t106
                * (l_B * (cos_beta * (t151 - t75) + t28 * t43) + t28 * (t150 - t75)
                    - d
                        * (d_dot
                            + cos_theta2 * (theta2_dot * t168 + t18 * (d * t77 - t78))
                            - t169)) + t43 * (l_B * t36 + t170)
                + t38 * (l_J * t171 + t172));
        dtau_dqd[(0, 1)] = -lit::<Real>(0.5)
            * (t120 * (t170 + l_B * t174) - l_B * t161 * t175);
        dtau_dqd[(0, 2)] = -lit::<Real>(0.5)
            * (t25 * (t172 + l_J * (t171 + t173)) - gamma_dot * t28 * t175);
        dtau_dqd[(0, 3)] = t31
            * (sin_theta2 * (t81 + t89 - t90) + d * (t146 - t16) + t18 * t80);
        dtau_dqd[(0, 4)] = t31
            * (d
                * (cos_theta1
                    * (cos_theta2 * (t75 + alpha_dot * t30)
                        - theta2_dot * sin_theta2 * t73) - t22 * t176) + t18 * t177);
        dtau_dqd[(0, 5)] = t31
            * (d * (cos_theta2 * (t178 - t90) - t56 * t176 - sin_theta1 * d_dot)
                - t69 * t177);
        dtau_dqd[(1, 0)] = sin_beta * lit::<Real>(0.5)
            * (l_B * (alpha_dot * t174 + t106 * (t71 + d * t70))
                + cos_beta * I_Bz * t50);
        dtau_dqd[(1, 2)] = gamma_dot * t180;
        dtau_dqd[(1, 3)] = (cos_theta2 * t126 + t56 * t127) * t181;
        dtau_dqd[(1, 4)] = t181 * (d * t121 + cos_beta * t71);
        dtau_dqd[(1, 5)] = -t181 * (d * t128 + d_dot * t129);
        dtau_dqd[(2, 0)] = sin_gamma * lit::<Real>(0.5)
            * (l_J * (t106 * (t71 + t89 + d * t20) + alpha_dot * t171)
                + cos_gamma * I_Jz * t50);
        dtau_dqd[(2, 1)] = -beta_dot * t180;
        dtau_dqd[(2, 3)] = (cos_theta2 * t135 + t56 * t136) * t182;
        dtau_dqd[(2, 4)] = t182 * (d * t134 + cos_gamma * t71);
        dtau_dqd[(2, 5)] = -t182 * (d * t137 + d_dot * t138);
        dtau_dqd[(3, 0)] = -t31
            * (d * (t146 + t147 - t16) + alpha_dot * sin_theta2 * t52 + t22 * t151);
        dtau_dqd[(3, 1)] = -t181
            * (t22 * t120 - beta_dot * (t18 * sin_beta - sin_theta2 * cos_beta));
        dtau_dqd[(3, 2)] = -t182
            * (t22 * t25 - gamma_dot * (t18 * sin_gamma - sin_theta2 * cos_gamma));
        dtau_dqd[(3, 4)] = -t184;
        dtau_dqd[(3, 5)] = t186;
        dtau_dqd[(4, 0)] = -t31 * t51 * (t29 * t125 - t163);
        dtau_dqd[(4, 1)] = -sin_beta * t29 * t181 * (t160 + t187);
        dtau_dqd[(4, 2)] = -sin_gamma * t29 * t182 * (t162 + t187);
        dtau_dqd[(4, 3)] = t184;
        dtau_dqd[(4, 4)] = t183 * (cos_theta2 * d_dot - theta2_dot * t26);
        dtau_dqd[(4, 5)] = t188;
        dtau_dqd[(5, 0)] = -t185
            * (cos_theta2 * (t81 + t178) - sin_theta1 * (t169 - d_dot));
        dtau_dqd[(5, 1)] = d * t181
            * (t69 * t120 - beta_dot * (sin_beta * t56 + cos_theta2 * cos_beta));
        dtau_dqd[(5, 2)] = d * t182
            * (t25 * t69 - gamma_dot * (sin_gamma * t56 + cos_theta2 * cos_gamma));
        dtau_dqd[(5, 3)] = -t186;
        dtau_dqd[(5, 4)] = -t188;
        dtau_dqd[(5, 5)] = d_dot * t185;
        (dtau_dq, dtau_dqd)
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
    ) -> Result<(SMatrix<Real, 6, 6>, SMatrix<Real, 6, 6>), ModelError> {
        if u.len() != 4 {
            return Err(ModelError::WrongLength {
                what: "u",
                expected: 4,
                found: u.len(),
            });
        }
        let dforces_dq = zeros::<Real, 6, 6>();
        let dforces_dqd = zeros::<Real, 6, 6>();
        Ok((dforces_dq, dforces_dqd))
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
        let I_tot = params.I_tot;
        let I_B = params.I_B;
        let I_J = params.I_J;
        let I_Bz = params.I_Bz;
        let I_Jz = params.I_Jz;
        let g = params.g;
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
        let t9 = l_J * l_J;
        let t10 = cos_gamma * cos_gamma;
        let t11 = lit::<Real>(4.0) * m;
        let t12 = lit::<Real>(4.0) * m_J;
        let t13 = t3 * m_B;
        let t14 = lit::<Real>(4.0) * I_Bz;
        let t15 = cos_beta * t14;
        let t16 = lit::<Real>(4.0) * I_Jz;
        let t17 = d * cos_theta2;
        let t18 = m * t17;
        let t19 = sin_theta1 * t18;
        let t20 = l_B * sin_beta;
        let t21 = l_J * sin_gamma;
        let t22 = cos_theta2 * sin_theta1;
        let t23 = d * sin_theta2;
        let t24 = t5 + t23;
        let t25 = d + t6;
        let t26 = d * m;
        let t27 = sin_beta * sin_gamma + cos_beta * cos_gamma;
        let t28 = lit::<Real>(2.0) * m;
        let t29 = l_B * l_J;
        let t30 = lit::<Real>(0.5) * t29;
        let t31 = cos_theta1 * cos_theta2;
        let t32 = l_B * m;
        let t33 = cos_theta1 * sin_theta2;
        let t34 = cos_theta2 * sin_beta - cos_beta * t33;
        let t35 = l_B * t26;
        let t36 = l_J * m;
        let t37 = cos_theta2 * sin_gamma - cos_gamma * t33;
        let t38 = l_J * t26;
        let t39 = d * d;
        let t40 = sin_beta * beta_dot;
        let t41 = t21 * gamma_dot;
        let t42 = l_B * t40 + t41;
        let t43 = sin_theta2 * d_dot;
        let t44 = t42 - t43;
        let t45 = l_B * (cos_beta * t44 + t4 * t40);
        let t46 = t4 * (t41 - t43);
        let t47 = t5 * theta1_dot;
        let t48 = t31 * t47;
        let t49 = sin_theta2 * sin_theta1;
        let t50 = t5 * theta2_dot;
        let t51 = lit::<Real>(2.0) * alpha_dot;
        let t52 = cos_theta1 * t17;
        let t53 = t24 * theta1_dot;
        let t54 = beta_dot * beta_dot;
        let t55 = t3 * t54;
        let t56 = gamma_dot * gamma_dot;
        let t57 = t4 * t56;
        let t58 = t5 + t0 * t23;
        let t59 = theta2_dot * t58;
        let t60 = cos_theta2 * d_dot;
        let t61 = t17 * theta2_dot;
        let t62 = t43 + t61;
        let t63 = cos_theta1 * theta1_dot;
        let t64 = sin_theta1 * d_dot;
        let t65 = sin_theta2 * t42;
        let t66 = t65 - d_dot;
        let t67 = lit::<Real>(2.0) * t3;
        let t68 = t4 + t67;
        let t69 = lit::<Real>(2.0) * m_J;
        let t70 = t68 * t69;
        let t71 = t13 + t70;
        let t72 = t40 * (t15 + l_B * t71);
        let t73 = m_J * t68;
        let t74 = cos_gamma * t16;
        let t75 = sin_gamma * gamma_dot;
        let t76 = (l_J * t73 + t74) * t75;
        let t77 = lit::<Real>(2.0) * theta2_dot;
        let t78 = alpha_dot - sin_theta1 * t77;
        let t79 = lit::<Real>(2.0) * theta1_dot;
        let t80 = sin_theta2 * t78 + t31 * t79;
        let t81 = t5 * alpha_dot;
        let t82 = lit::<Real>(2.0) * d_dot;
        let t83 = t22 * t82;
        let t84 = t23 * theta2_dot;
        let t85 = cos_theta2 * t82;
        let t86 = alpha_dot * (d * t80 + t81 + t83) + theta2_dot * (t84 - t85);
        let t87 = t21 * t56;
        let t88 = t31 * theta1_dot;
        let t89 = theta2_dot * theta2_dot;
        let t90 = t22 * theta1_dot + t33 * theta2_dot;
        let t91 = t82 * t90;
        let t92 = d * (theta1_dot * (t88 - t49 * t77) + t31 * t89) + t91;
        let t93 = cos_gamma * sin_beta - cos_beta * sin_gamma;
        let t94 = alpha_dot * alpha_dot;
        let t95 = sin_beta * t94;
        let t96 = t20 * t54;
        let t97 = sin_gamma * t94;
        let t98 = lit::<Real>(2.0) * l_B;
        let t99 = t2 * alpha_dot;
        let t100 = sin_theta2 * t31 * theta1_dot;
        let t101 = sin_theta1 * theta2_dot;
        let t102 = t99 + lit::<Real>(2.0) * (t100 - t101);
        let t103 = t6 * alpha_dot;
        let t104 = theta1_dot * theta1_dot;
        let t105 = t87 + t96;
        let t106 = t17 * t104 - cos_theta1 * t105;
        let t107 = t55 + t57;
        let t108 = sin_theta1 * alpha_dot;
        let t109 = t17 * (t108 - t77);
        let t110 = alpha_dot * t58;
        let t111 = lit::<Real>(0.5) * g;
        let t112 = m_J + t28;
        let t113 = t89 + t104;
        let t114 = t54 - t113;
        let t115 = theta2_dot * t79;
        let t116 = alpha_dot - t101;
        let t117 = t88 + sin_theta2 * t116;
        let t118 = sin_gamma * alpha_dot;
        let t119 = sin_theta1 * t17;
        let t120 = lit::<Real>(1.0) - lit::<Real>(2.0) * cos_beta * cos_beta;
        let t121 = alpha_dot * t120;
        let t122 = t56 - t113;
        let t123 = lit::<Real>(1.0) - lit::<Real>(2.0) * t10;
        let t124 = alpha_dot * t123;
        let t125 = lit::<Real>(4.0) * alpha_dot;
        let t126 = t5 + lit::<Real>(2.0) * t23;
        let t127 = t33 * alpha_dot + cos_theta2 * theta1_dot;
        let t128 = t31 * alpha_dot;
        let t129 = sin_theta2 * theta1_dot;
        let t130 = t128 - t129;
        let t131 = t50 * t51;
        let t132 = t40 * t51;
        let t133 = t51 * t75;
        let t134 = t88 - t49 * theta2_dot;
        let t135 = t22 * d_dot;
        let t136 = sin_theta1 * theta1_dot;
        let t137 = cos_theta1 * d_dot;
        let t138 = theta1_dot * t52;
        let t139 = cos_theta1 * t51;
        let t140 = d_dot * t139;
        let t141 = cos_theta2 * lit::<Real>(2.0);
        let t142 = lit::<Real>(2.0) * t104;
        let t143 = sin_theta1 * t50;
        let t144 = l_B * alpha_dot * t121;
        let t145 = t56 + t94;
        let t146 = lit::<Real>(2.0) * g;
        let t147 = alpha_dot * alpha_dot * t112;
        let t148 = cos_gamma * t112;
        let t149 = sin_gamma * t112;
        let t150 = sin_beta * alpha_dot;
        let t151 = cos_beta * t134 + t31 * t150;
        let t152 = t108 - theta2_dot;
        let t153 = sin_beta * t152 + cos_beta * t136;
        let t154 = cos_beta * theta2_dot;
        let t155 = sin_theta2 * t153 - t31 * t154;
        let t156 = t54 + t94;
        let t157 = cos_gamma * t134 + t31 * t118;
        let t158 = sin_gamma * t152 + cos_gamma * t136;
        let t159 = cos_gamma * theta2_dot;
        let t160 = sin_theta2 * t158 - t31 * t159;
        let t161 = sin_theta1 * t51;
        let t162 = beta_dot * (t161 - cos_theta1 * beta_dot);
        let t163 = gamma_dot * (t161 - cos_theta1 * gamma_dot);
        let t164 = d * t51;
        let t165 = d * t139;
        let t166 = sin_theta1 * beta_dot;
        let t167 = sin_theta1 * gamma_dot;
        let t168 = t43 - t42;
        let t169 = t1 * lit::<Real>(2.0);
        let t170 = lit::<Real>(1.0) - t169;
        let t171 = t11 * t24;
        let t172 = t13 + t70 + t171;
        let t173 = lit::<Real>(4.0) * t19;
        let t174 = t5 * d_dot;
        let t175 = t29 * (m_J * t93 + t28 * t93);
        let t176 = l_B * t28;
        let t177 = l_J * t28;
        let t178 = t17 * t28;
        let t179 = t127 * t178;
        let t180 = d * t28;
        let t181 = t152 * t180;
        let t182 = cos_theta1 * alpha_dot;
        let t183 = cos_theta2 * t28 * t39 * t130;
        let mut mass = zeros::<Real, 6, 6>();
        mass[(0, 0)] = ((d * (d * t2 + lit::<Real>(2.0) * t6) + t3 * t8 + t9 * t10) * t11
            + cos_beta * (l_B * (t5 * t12 + t13) + t15)
            + cos_gamma * cos_gamma * (t9 * m_J + t16) + lit::<Real>(4.0) * I_tot)
            * lit::<Real>(0.25);
        mass[(0, 1)] = t19 * t20;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = t19 * t21;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = t5 * m * t22;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = cos_theta1 * t18 * t24;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(0, 5)] = -sin_theta1 * t25 * t26;
        mass[(5, 0)] = mass[(0, 5)];
        mass[(1, 1)] = lit::<Real>(0.25)
            * (l_B * l_B * (t11 + t12 + m_B) + lit::<Real>(4.0) * I_B);
        mass[(1, 2)] = (m_J * t27 + t27 * t28) * t30;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -(sin_theta2 * sin_beta + cos_beta * t31) * t32;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = t3 * t19;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(1, 5)] = -t34 * t35;
        mass[(5, 1)] = mass[(1, 5)];
        mass[(2, 2)] = lit::<Real>(0.25)
            * (l_J * l_J * (t11 + m_J) + lit::<Real>(4.0) * I_J);
        mass[(2, 3)] = -(sin_theta2 * sin_gamma + cos_gamma * t31) * t36;
        mass[(3, 2)] = mass[(2, 3)];
        mass[(2, 4)] = t4 * t19;
        mass[(4, 2)] = mass[(2, 4)];
        mass[(2, 5)] = -t37 * t38;
        mass[(5, 2)] = mass[(2, 5)];
        mass[(3, 3)] = m;
        mass[(4, 4)] = t1 * m * t39;
        mass[(5, 5)] = m * t39;
        let mut coriolis_force = zeros::<Real, 6, 1>();
        coriolis_force[0] = -lit::<Real>(0.5)
            * (t28
                * (lit::<Real>(2.0)
                    * (alpha_dot * (t45 + t46) - d_dot * (t48 - t49 * t50))
                    - d
                        * (cos_theta2
                            * (sin_theta1
                                * (theta1_dot * (t51 * t52 - t53) + t55 + t57
                                    - theta2_dot * t50)
                                + lit::<Real>(2.0)
                                    * (alpha_dot * (t59 - t0 * t60) + t62 * t63))
                            - lit::<Real>(2.0)
                                * (theta2_dot * (t25 * t63 + t64) + alpha_dot * t66)))
                + alpha_dot * (t72 + t76));
        coriolis_force[1] = lit::<Real>(0.25)
            * (l_B
                * (t11 * (sin_beta * (t57 + t86) - cos_beta * (t87 - t92))
                    + t69
                        * (l_J * (gamma_dot * gamma_dot * t93 + cos_gamma * t95)
                            + t67 * t95) + t3 * m_B * t95) + cos_beta * t14 * t95);
        coriolis_force[2] = lit::<Real>(0.25)
            * (l_J
                * (t11 * (sin_gamma * (t55 + t86) - cos_gamma * (t96 - t92))
                    + m_J
                        * ((cos_beta * t97 - beta_dot * beta_dot * t93) * t98
                            + t4 * t97)) + cos_gamma * t16 * t97);
        coriolis_force[3] = -m
            * (alpha_dot * (d * t102 + t103 + lit::<Real>(2.0) * t22 * t42)
                + cos_theta2 * t106 + sin_theta2 * t107 + d * t89);
        coriolis_force[4] = -t18
            * (cos_theta1 * alpha_dot * (t109 + lit::<Real>(2.0) * t44)
                + t79 * (t84 - t60) + sin_theta1 * t105);
        coriolis_force[5] = t26
            * (sin_theta2 * t106 + theta2_dot * t82
                - alpha_dot
                    * (cos_theta2 * (t110 + t52 * t79)
                        - lit::<Real>(2.0) * sin_theta1 * t66) - cos_theta2 * t107);
        let mut gravity = zeros::<Real, 6, 1>();
        gravity[1] = t3 * (m_B + t28 + t69) * t111;
        gravity[2] = t4 * t111 * t112;
        gravity[3] = -m * t31 * g;
        gravity[4] = t19 * g;
        gravity[5] = t26 * t33 * g;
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
        let t184 = theta2_dot * t51 + cos_theta1 * theta1_ddot;
        let t185 = sin_theta1 * theta2_ddot;
        let t186 = cos_theta1 * t115 + t185;
        let t187 = lit::<Real>(2.0) * alpha_ddot;
        let t188 = t186 - t187;
        let t189 = sin_theta2 * t188;
        let t190 = t22 * d_ddot;
        let t191 = t82 * t117 + t190;
        let t192 = sin_beta * alpha_ddot;
        let t193 = sin_gamma * alpha_ddot;
        let t194 = sin_beta * beta_ddot;
        let t195 = sin_gamma * gamma_ddot;
        let t196 = sin_theta2 * theta1_ddot;
        let t197 = t31 * alpha_ddot;
        let t198 = t5 * theta1_ddot;
        let t199 = l_B * (t194 + cos_beta * t114) + l_J * (t195 + cos_gamma * t122);
        let t200 = t5 * d_ddot;
        let t201 = cos_theta1 * alpha_ddot;
        let t202 = theta1_ddot + theta2_dot * t139;
        let t203 = t185 - t187;
        let t204 = l_J * (t195 + cos_gamma * t56);
        let t205 = sin_theta1 * alpha_ddot;
        let t206 = t205 - theta2_ddot;
        let t207 = alpha_dot * t80 + cos_theta2 * t206 + sin_theta2 * t89;
        let t208 = sin_theta2 * d_ddot - (d * t207 - cos_theta2 * theta2_dot * t82);
        let t209 = sin_theta2 * t115 - cos_theta2 * theta1_ddot;
        let t210 = cos_theta2 * t113 + sin_theta2 * theta2_ddot;
        let t211 = sin_theta1 * t209 - cos_theta1 * t210;
        let t212 = d * t211 - (t91 - t31 * d_ddot);
        let t213 = sin_gamma * t56 - cos_gamma * gamma_ddot;
        let t214 = g - l_J * t213;
        let t215 = t195 + cos_gamma * t145;
        let t216 = sin_theta1 * t210 + cos_theta1 * t209;
        let t217 = t51 * t90 - t197;
        let t218 = sin_theta2 * t206 - alpha_dot * (cos_theta2 * t78 - t33 * t79)
            - cos_theta2 * t89;
        let t219 = cos_theta1 * (sin_theta2 * t113 - cos_theta2 * theta2_ddot)
            + sin_theta1 * (t196 + cos_theta2 * t115);
        let t220 = l_B * (t194 + cos_beta * t54);
        let t221 = l_B * (sin_beta * t54 - cos_beta * beta_ddot);
        let t222 = t205 - cos_theta1 * beta_ddot;
        let t223 = t205 - cos_theta1 * gamma_ddot;
        let t224 = t221 - t214;
        let t225 = t5 * alpha_ddot;
        let t226 = t42 * t51 - t225;
        let t227 = cos_theta1 * t226;
        let t228 = t224 + lit::<Real>(2.0) * t52 * t94;
        let t229 = cos_theta1 * t228;
        let t230 = sin_theta1 * t226 + t17 * t142;
        let t231 = sin_theta2 * (t229 - t230)
            + cos_theta2 * (t204 + t220 + alpha_dot * (t81 + lit::<Real>(4.0) * t138));
        let t232 = sin_theta1 * t228;
        let mut dtau_dq = zeros::<Real, 6, 6>();
        dtau_dq[(0, 1)] = -lit::<Real>(0.5)
            * (l_B
                * (t28
                    * (sin_beta
                        * (d * (cos_theta2 * (sin_theta1 * t114 + t184) - t189)
                            + t3 * t187 + t191
                            - lit::<Real>(2.0) * l_J
                                * (gamma_dot * t118 - cos_gamma * alpha_ddot))
                        + beta_dot * t51 * (cos_beta * (t4 + t23 + t67) - l_B)
                        - cos_beta * beta_ddot * t119) + t71 * t192
                    - alpha_dot
                        * (beta_dot
                            * (l_B * (m_B * t120 + t12 * t120) - cos_beta * t4 * t69)
                            + sin_beta * t21 * gamma_dot * t69))
                - t14 * (beta_dot * t121 - cos_beta * t192));
        dtau_dq[(0, 2)] = -lit::<Real>(0.5)
            * (l_J
                * (t28
                    * (sin_gamma
                        * (t191 + d * (cos_theta2 * (t184 + sin_theta1 * t122) - t189)
                            + t4 * t187
                            - t98 * (alpha_dot * t40 - cos_beta * alpha_ddot))
                        + gamma_dot * t51 * (cos_gamma * (t3 + t7 + t23) - l_J)
                        - cos_gamma * t119 * gamma_ddot)
                    - m_J
                        * (alpha_dot
                            * (sin_gamma * t40 * t98
                                - gamma_dot * (cos_gamma * t67 - l_J * t123)) - t68 * t193))
                - t16 * (gamma_dot * t124 - cos_gamma * t193));
        dtau_dq[(0, 3)] = m
            * (cos_theta2
                * (sin_theta1
                    * (theta1_dot * (t52 * t125 - theta1_dot * t126)
                        + l_B * (cos_beta * (t54 - t89) + t194)
                        + l_J * (cos_gamma * (t56 - t89) + t195))
                    + cos_theta1
                        * (d * lit::<Real>(2.0) * (t77 * t127 + t196 - t197) + t198
                            - t82 * t130) + t131)
                - sin_theta2
                    * (l_B * (cos_beta * t188 + t132) + l_J * (cos_gamma * t188 + t133))
                - lit::<Real>(2.0) * (d * (t186 - alpha_ddot) - d_dot * t116));
        dtau_dq[(0, 4)] = m
            * (d
                * (cos_theta2
                    * (cos_theta1
                        * (d * (t125 * t134 + t22 * t187 - sin_theta2 * t104)
                            + t125 * t135 + t199)
                        - sin_theta1 * (t24 * theta1_ddot + t62 * t79)
                        - t17 * theta1_dot * t51) + t77 * (t25 * t136 - t137)
                    - cos_theta1 * t25 * theta2_ddot) + t31 * t200
                - t82 * (t22 * t47 + t33 * t50));
        dtau_dq[(0, 5)] = -m
            * (d
                * (sin_theta2
                    * (t131 + sin_theta1 * (t199 + t125 * t138)
                        + cos_theta1 * (t198 + (d * (t115 - t201) - t140) * t141))
                    + d * (cos_theta1 * t202 - sin_theta1 * t104) + t63 * t82
                    - cos_theta2
                        * (cos_theta1 * lit::<Real>(2.0)
                            * (theta1_dot * (t85 - t50) + t17 * t202)
                            - l_B * (t132 + cos_beta * t203)
                            - l_J * (t133 + cos_gamma * t203) - t119 * t142))
                + t49 * t200 - t82 * (cos_theta2 * (t81 - t143) - t33 * t47));
        dtau_dq[(1, 1)] = lit::<Real>(0.25)
            * (l_B
                * (t11
                    * (cos_beta * (alpha_dot * (t83 + alpha_dot * t68) + t204 - t208)
                        + sin_beta * (t212 - t214) - l_B * t94)
                    - t69
                        * (lit::<Real>(2.0) * (t144 + sin_beta * g)
                            - l_J * (cos_beta * t215 + sin_beta * t213))
                    - m_B * (t144 + sin_beta * t146)) - t14 * t94 * t120);
        dtau_dq[(1, 2)] = -t30
            * (sin_beta * (sin_gamma * (t147 + t56 * t112) - gamma_ddot * t148)
                + cos_beta * (gamma_dot * gamma_dot * t148 + gamma_ddot * t149));
        dtau_dq[(1, 3)] = t32 * (sin_beta * t207 - cos_beta * t211);
        dtau_dq[(1, 4)] = -t32
            * (d * (cos_beta * t216 + sin_beta * t217) - t82 * t151 - cos_beta * t190);
        dtau_dq[(1, 5)] = -t32
            * (d * (sin_beta * t218 + cos_beta * t219) + t82 * t155 + t34 * d_ddot);
        dtau_dq[(2, 1)] = -t30
            * (sin_beta * (sin_gamma * (t147 + t54 * t112) + beta_ddot * t148)
                + cos_beta * (beta_dot * beta_dot * t148 - beta_ddot * t149));
        dtau_dq[(2, 2)] = lit::<Real>(0.25)
            * (l_J
                * (t11
                    * (cos_gamma * (alpha_dot * (t83 + t8 * alpha_dot) + t220 - t208)
                        + sin_gamma * (t212 + t221 - g) - l_J * t94)
                    + m_J
                        * (t98
                            * (cos_beta * (cos_gamma * t156 - sin_gamma * beta_ddot)
                                + sin_beta * (cos_gamma * beta_ddot + sin_gamma * t54))
                            - l_J * alpha_dot * t124 - sin_gamma * t146))
                - t16 * t94 * t123);
        dtau_dq[(2, 3)] = t36 * (sin_gamma * t207 - cos_gamma * t211);
        dtau_dq[(2, 4)] = -t36
            * (d * (cos_gamma * t216 + sin_gamma * t217) - t82 * t157
                - cos_gamma * t190);
        dtau_dq[(2, 5)] = -t36
            * (d * (sin_gamma * t218 + cos_gamma * t219) + t82 * t160 + t37 * d_ddot);
        dtau_dq[(3, 1)] = -t32
            * (cos_beta * (cos_theta2 * t162 + sin_theta2 * beta_ddot)
                - sin_beta * (sin_theta2 * t156 - cos_theta2 * t222));
        dtau_dq[(3, 2)] = -t36
            * (cos_gamma * (cos_theta2 * t163 + sin_theta2 * gamma_ddot)
                - sin_gamma * (sin_theta2 * t145 - cos_theta2 * t223));
        dtau_dq[(3, 3)] = -m * (t89 + alpha_dot * t102 + t1 * t104);
        dtau_dq[(3, 4)] = m
            * (cos_theta2 * (sin_theta1 * ((t129 - t128) * t164 - t224) - t227)
                + theta2_dot * t165);
        dtau_dq[(3, 5)] = m * (theta1_dot * t165 - t231);
        dtau_dq[(4, 1)] = -l_B * t18
            * (cos_beta * beta_dot * (t139 + t166)
                + sin_beta * (t201 + sin_theta1 * beta_ddot));
        dtau_dq[(4, 2)] = -l_J * t18
            * (cos_gamma * gamma_dot * (t139 + t167)
                + sin_gamma * (t201 + sin_theta1 * gamma_ddot));
        dtau_dq[(4, 3)] = cos_theta2 * m
            * (cos_theta1 * (alpha_ddot * t126 - t51 * (t109 - t168)) - sin_theta1 * t224
                - lit::<Real>(2.0) * (d * t209 - theta1_dot * t60));
        dtau_dq[(4, 4)] = t18
            * (t17 * t94 - t229 - sin_theta1 * (t51 * (t61 + t168) + t24 * alpha_ddot));
        dtau_dq[(4, 5)] = t26
            * (d * (t115 * t170 + cos_theta1 * alpha_ddot * (t169 - lit::<Real>(1.0)))
                - sin_theta2
                    * (cos_theta1 * (t225 + t51 * (t17 * t77 - t42))
                        + t141 * (d * theta1_ddot + theta1_dot * t82) - t232)
                - d_dot * t139 * t170);
        dtau_dq[(5, 1)] = t35
            * (sin_beta * (sin_theta2 * t222 + cos_theta2 * t156)
                + cos_beta * (sin_theta2 * t162 - cos_theta2 * beta_ddot));
        dtau_dq[(5, 2)] = t38
            * (sin_gamma * (sin_theta2 * t223 + cos_theta2 * t145)
                + cos_gamma * (sin_theta2 * t163 - cos_theta2 * gamma_ddot));
        dtau_dq[(5, 3)] = -m * (t231 + lit::<Real>(2.0) * (d * t206 + d_dot * t152));
        dtau_dq[(5, 4)] = t26
            * (sin_theta2 * (t227 + t232) + d * (t1 * t51 * t136 - t201) - t140);
        dtau_dq[(5, 5)] = t26
            * (cos_theta2
                * (t230 + cos_theta1 * (t164 * (sin_theta2 * t79 - t128) - t224))
                + sin_theta2 * (l_B * (t194 + cos_beta * t156) + l_J * t215)
                + d * (t0 * t94 - t104));
        let mut dtau_dqd = zeros::<Real, 6, 6>();
        dtau_dqd[(0, 0)] = -lit::<Real>(0.5)
            * (t72 + t76
                + t11
                    * (t45 + t46
                        - d
                            * (d_dot + cos_theta2 * (t59 + t31 * (d * t136 - t137))
                                - t65)));
        dtau_dqd[(0, 1)] = -lit::<Real>(0.5)
            * (t150 * (t15 + l_B * t172) - t3 * beta_dot * t173);
        dtau_dqd[(0, 2)] = -lit::<Real>(0.5)
            * (t118 * (t74 + l_J * (t73 + t171)) - t4 * gamma_dot * t173);
        dtau_dqd[(0, 3)] = t28
            * (t48 + sin_theta2 * (t81 + t138 - t143) + d * (t99 - t101));
        dtau_dqd[(0, 4)] = t28
            * (d
                * (cos_theta1
                    * (cos_theta2 * (t43 + alpha_dot * t119)
                        - sin_theta2 * t24 * theta2_dot) - t22 * t53) + t31 * t174);
        dtau_dqd[(0, 5)] = t28
            * (d * (cos_theta2 * (t110 - t143) - t64 - t33 * t53) - t49 * t174);
        dtau_dqd[(1, 0)] = sin_beta * lit::<Real>(0.5)
            * (l_B * (alpha_dot * t172 + t11 * (t135 + d * t134))
                + cos_beta * I_Bz * t125);
        dtau_dqd[(1, 2)] = gamma_dot * t175;
        dtau_dqd[(1, 3)] = (cos_theta2 * t153 + t33 * t154) * t176;
        dtau_dqd[(1, 4)] = t176 * (d * t151 + cos_beta * t135);
        dtau_dqd[(1, 5)] = -t176 * (d * t155 + t34 * d_dot);
        dtau_dqd[(2, 0)] = sin_gamma * lit::<Real>(0.5)
            * (l_J * (t11 * (t81 + t135 + d * t117) + alpha_dot * t73)
                + cos_gamma * I_Jz * t125);
        dtau_dqd[(2, 1)] = -beta_dot * t175;
        dtau_dqd[(2, 3)] = (cos_theta2 * t158 + t33 * t159) * t177;
        dtau_dqd[(2, 4)] = t177 * (d * t157 + cos_gamma * t135);
        dtau_dqd[(2, 5)] = -t177 * (d * t160 + t37 * d_dot);
        dtau_dqd[(3, 0)] = -t28 * (t103 + t22 * t42 + d * (t99 + t100 - t101));
        dtau_dqd[(3, 1)] = -t176
            * (t22 * t150 - beta_dot * (sin_beta * t31 - cos_beta * sin_theta2));
        dtau_dqd[(3, 2)] = -t177
            * (t22 * t118 - gamma_dot * (sin_gamma * t31 - cos_gamma * sin_theta2));
        dtau_dqd[(3, 4)] = -t179;
        dtau_dqd[(3, 5)] = t181;
        dtau_dqd[(4, 0)] = -t28 * t52 * (t17 * t152 - t168);
        dtau_dqd[(4, 1)] = -t17 * sin_beta * t176 * (t166 + t182);
        dtau_dqd[(4, 2)] = -t17 * sin_gamma * t177 * (t167 + t182);
        dtau_dqd[(4, 3)] = t179;
        dtau_dqd[(4, 4)] = t178 * (t60 - t84);
        dtau_dqd[(4, 5)] = t183;
        dtau_dqd[(5, 0)] = -t180 * (cos_theta2 * (t110 + t138) - sin_theta1 * t66);
        dtau_dqd[(5, 1)] = d * t176
            * (t49 * t150 - beta_dot * (sin_beta * t33 + cos_theta2 * cos_beta));
        dtau_dqd[(5, 2)] = d * t177
            * (t49 * t118 - gamma_dot * (sin_gamma * t33 + cos_theta2 * cos_gamma));
        dtau_dqd[(5, 3)] = -t181;
        dtau_dqd[(5, 4)] = -t183;
        dtau_dqd[(5, 5)] = d_dot * t180;
        ForwardDynamicsDerivatives::from_inverse_dynamics_derivatives(
            qdd,
            mass_factor,
            &dtau_dq,
            &dtau_dqd,
        )
    }
}
