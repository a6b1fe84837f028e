// @generated from models/knuckle_boom_crane.toml by `cargo run --release -p build-tools -- generate`.
// Do not edit: change the model file and regenerate. `cargo run --release -p build-tools -- check` fails while this file is stale.

//! Knuckle boom crane (slew, boom luff, jib luff, hoist, 2-angle payload swing).
//!
//! Source: Ambrosino, Garone: Modelling and control of a knuckle boom crane (Int. J. Control, 2021), section 2, eqs. (1)-(14), Tables 1-2, Appendix A.
//!
//! Generated from `models/knuckle_boom_crane.toml`.

#![allow(non_snake_case, clippy::all)]

use crate::runtime::{lit, CoordinateInfo, Interval, LagrangianModel, ParameterInfo};
use nalgebra::{RealField, SMatrix, SVector};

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

impl Default for Params<f64> {
    fn default() -> Self {
        <KnuckleBoomCrane as LagrangianModel<
            6,
        >>::params_from_values(
                &[
                    300.0,
                    250.0,
                    100.0,
                    2.0,
                    2.3,
                    250.0,
                    100.0,
                    110.21,
                    0.0,
                    0.0,
                    400.0,
                    1.5,
                    9.81,
                ],
            )
            .expect("one default per parameter")
    }
}

/// Knuckle boom crane (slew, boom luff, jib luff, hoist, 2-angle payload swing) (`models/knuckle_boom_crane.toml`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct KnuckleBoomCrane;

impl LagrangianModel<6> for KnuckleBoomCrane {
    type Params<Real: RealField + Copy> = Params<Real>;
    const ID: &'static str = "knuckle_boom_crane";
    const NAME: &'static str = stringify!(KnuckleBoomCrane);
    const TITLE: &'static str = "Knuckle boom crane (slew, boom luff, jib luff, hoist, 2-angle payload swing)";
    const SOURCE: &'static str = "Ambrosino, Garone: Modelling and control of a knuckle boom crane (Int. J. Control, 2021), section 2, eqs. (1)-(14), Tables 1-2, Appendix A";
    const COORDINATES: &'static [CoordinateInfo] = &[
        CoordinateInfo {
            name: "alpha",
            unit: "rad",
            doc: "slew angle of the tower about the vertical axis (input u1)",
            actuated: true,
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
            actuated: true,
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
            actuated: true,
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
            actuated: true,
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
    fn params_from_values<Real: RealField + Copy>(
        values: &[Real],
    ) -> Option<Params<Real>> {
        if values.len() != 13 {
            return None;
        }
        let m_B = values[0];
        let m_J = values[1];
        let m = values[2];
        let l_B = values[3];
        let l_J = values[4];
        let I_tot = values[5];
        let I_B = values[6];
        let I_J = values[7];
        let I_Bz = values[8];
        let I_Jz = values[9];
        let m_T = values[10];
        let h_T = values[11];
        let g = values[12];
        Some(Params {
            m_B,
            m_J,
            m,
            l_B,
            l_J,
            I_tot,
            I_B,
            I_J,
            I_Bz,
            I_Jz,
            m_T,
            h_T,
            g,
        })
    }

    fn params_values<Real: RealField + Copy>(params: &Params<Real>) -> Vec<Real> {
        vec![
            params.m_B, params.m_J, params.m, params.l_B, params.l_J, params.I_tot,
            params.I_B, params.I_J, params.I_Bz, params.I_Jz, params.m_T, params.h_T,
            params.g
        ]
    }

    fn mass_matrix<Real: RealField + Copy>(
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
        let (sin_theta1, cos_theta1) = theta1.sin_cos();
        let (sin_theta2, cos_theta2) = theta2.sin_cos();
        let t0 = cos_theta2 * cos_theta2;
        let (sin_beta, cos_beta) = beta.sin_cos();
        let t1 = l_B * cos_beta;
        let (sin_gamma, cos_gamma) = gamma.sin_cos();
        let t2 = l_J * cos_gamma;
        let t3 = t1 + t2;
        let t4 = l_J * l_J;
        let t5 = lit::<Real>(4.0) * m;
        let t6 = sin_beta * sin_gamma + cos_beta * cos_gamma;
        let t7 = d * d;
        let mut matrix = SMatrix::<Real, 6, 6>::zeros();
        matrix[(0, 0)] = ((d
            * ((lit::<Real>(1.0) - cos_theta1 * cos_theta1 * t0) * d
                + t3 * sin_theta2 * lit::<Real>(2.0))
            + l_B * cos_beta * (t1 + l_J * cos_gamma * lit::<Real>(2.0))
            + t4 * cos_gamma * cos_gamma) * lit::<Real>(4.0) * m
            + cos_beta
                * (l_B * (t3 * lit::<Real>(4.0) * m_J + l_B * cos_beta * m_B)
                    + cos_beta * lit::<Real>(4.0) * I_Bz)
            + cos_gamma * cos_gamma * (t4 * m_J + lit::<Real>(4.0) * I_Jz)
            + lit::<Real>(4.0) * I_tot) * lit::<Real>(0.25);
        matrix[(0, 1)] = cos_theta2 * d * l_B * m * sin_beta * sin_theta1;
        matrix[(1, 0)] = matrix[(0, 1)];
        matrix[(0, 2)] = cos_theta2 * d * l_J * m * sin_theta1 * sin_gamma;
        matrix[(2, 0)] = matrix[(0, 2)];
        matrix[(0, 3)] = cos_theta2 * t3 * m * sin_theta1;
        matrix[(3, 0)] = matrix[(0, 3)];
        matrix[(0, 4)] = cos_theta1 * cos_theta2 * d * m * (t1 + t2 + d * sin_theta2);
        matrix[(4, 0)] = matrix[(0, 4)];
        matrix[(0, 5)] = -d * m * sin_theta1 * (d + t3 * sin_theta2);
        matrix[(5, 0)] = matrix[(0, 5)];
        matrix[(1, 1)] = lit::<Real>(0.25)
            * (l_B * l_B * (m_B + lit::<Real>(4.0) * m_J + t5) + lit::<Real>(4.0) * I_B);
        matrix[(1, 2)] = l_B * l_J * (m_J * t6 + lit::<Real>(2.0) * m * t6)
            * lit::<Real>(0.5);
        matrix[(2, 1)] = matrix[(1, 2)];
        matrix[(1, 3)] = -l_B * m
            * (sin_theta2 * sin_beta + cos_theta1 * cos_theta2 * cos_beta);
        matrix[(3, 1)] = matrix[(1, 3)];
        matrix[(1, 4)] = cos_theta2 * d * l_B * cos_beta * m * sin_theta1;
        matrix[(4, 1)] = matrix[(1, 4)];
        matrix[(1, 5)] = -d * l_B * m
            * (cos_theta2 * sin_beta - cos_theta1 * cos_beta * sin_theta2);
        matrix[(5, 1)] = matrix[(1, 5)];
        matrix[(2, 2)] = lit::<Real>(0.25)
            * (l_J * l_J * (m_J + t5) + lit::<Real>(4.0) * I_J);
        matrix[(2, 3)] = -l_J * m
            * (sin_theta2 * sin_gamma + cos_theta1 * cos_theta2 * cos_gamma);
        matrix[(3, 2)] = matrix[(2, 3)];
        matrix[(2, 4)] = cos_theta2 * d * l_J * cos_gamma * m * sin_theta1;
        matrix[(4, 2)] = matrix[(2, 4)];
        matrix[(2, 5)] = -d * l_J * m
            * (cos_theta2 * sin_gamma - cos_theta1 * cos_gamma * sin_theta2);
        matrix[(5, 2)] = matrix[(2, 5)];
        matrix[(3, 3)] = m;
        matrix[(4, 4)] = t0 * m * t7;
        matrix[(5, 5)] = m * t7;
        matrix
    }

    fn coriolis_matrix<Real: RealField + Copy>(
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
        let (sin_theta1, cos_theta1) = theta1.sin_cos();
        let t0 = cos_theta1 * cos_theta1;
        let (sin_theta2, cos_theta2) = theta2.sin_cos();
        let (sin_beta, cos_beta) = beta.sin_cos();
        let t1 = l_B * cos_beta;
        let (sin_gamma, cos_gamma) = gamma.sin_cos();
        let t2 = l_J * cos_gamma;
        let t3 = d * t0 * sin_theta2 + t1 + t2;
        let t4 = l_B * beta_dot * sin_beta;
        let t5 = l_J * gamma_dot * sin_gamma;
        let t6 = t4 + t5;
        let t7 = sin_theta2 * t6;
        let t8 = sin_theta2 * d_dot;
        let t9 = t2 + l_B * cos_beta * lit::<Real>(2.0);
        let t10 = lit::<Real>(2.0) * t9 * m_J;
        let t11 = l_B * cos_beta * m_B;
        let t12 = cos_beta * lit::<Real>(4.0) * I_Bz;
        let t13 = cos_gamma * lit::<Real>(4.0) * I_Jz;
        let t14 = t1 + t2 + d * sin_theta2;
        let t15 = lit::<Real>(4.0) * m * t14;
        let t16 = t10 + t11 + t15;
        let t17 = t1 + t2;
        let t18 = alpha_dot * t17;
        let t19 = theta2_dot * sin_theta1 * t17;
        let t20 = d * cos_theta1 * theta1_dot * cos_theta2;
        let t21 = alpha_dot * (lit::<Real>(1.0) - t0 * cos_theta2 * cos_theta2);
        let t22 = theta2_dot * sin_theta1;
        let t23 = cos_theta1 * theta1_dot * cos_theta2;
        let t24 = t3 * alpha_dot;
        let t25 = t23 - sin_theta2 * theta2_dot * sin_theta1;
        let t26 = sin_theta1 * d_dot * cos_theta2;
        let t27 = cos_gamma * sin_beta - cos_beta * sin_gamma;
        let t28 = m_J * t27 + m * lit::<Real>(2.0) * t27;
        let t29 = sin_theta1 * alpha_dot - theta2_dot;
        let t30 = sin_beta * t29 + cos_beta * theta1_dot * sin_theta1;
        let t31 = sin_gamma * t29 + cos_gamma * theta1_dot * sin_theta1;
        let t32 = d * cos_theta2 * m
            * (cos_theta1 * sin_theta2 * alpha_dot + theta1_dot * cos_theta2);
        let t33 = d * m * t29;
        let t34 = cos_theta1 * alpha_dot;
        let t35 = cos_theta2 * m
            * (cos_theta1 * cos_theta2 * alpha_dot - sin_theta2 * theta1_dot) * d * d;
        let mut matrix = SMatrix::<Real, 6, 6>::zeros();
        matrix[(0, 0)] = -((l_B
            * (cos_beta * (t4 + t5 - t8) + l_J * cos_gamma * beta_dot * sin_beta)
            + l_J * cos_gamma * (t5 - t8)
            - d
                * (d_dot
                    + cos_theta2
                        * (t3 * theta2_dot
                            + cos_theta1
                                * (d * theta1_dot * sin_theta1 - cos_theta1 * d_dot)
                                * cos_theta2) - t7)) * lit::<Real>(4.0) * m
            + beta_dot * sin_beta * (l_B * (t10 + t11) + t12)
            + gamma_dot * sin_gamma * (l_J * t9 * m_J + t13)) * lit::<Real>(0.25);
        matrix[(0, 1)] = -lit::<Real>(0.25)
            * (sin_beta * (t12 + l_B * t16) * alpha_dot
                - d * l_B * cos_beta * sin_theta1 * cos_theta2 * beta_dot
                    * lit::<Real>(4.0) * m);
        matrix[(0, 2)] = -lit::<Real>(0.25)
            * (sin_gamma * alpha_dot * (t13 + l_J * (t15 + t9 * m_J))
                - d * l_J * cos_gamma * sin_theta1 * cos_theta2 * gamma_dot
                    * lit::<Real>(4.0) * m);
        matrix[(0, 3)] = m
            * (sin_theta2 * (t18 + t20 - t19) + d * (t21 - t22)
                + cos_theta1 * theta1_dot * cos_theta2 * t17);
        matrix[(0, 4)] = m
            * (d
                * (cos_theta1
                    * (cos_theta2 * (t8 + d * sin_theta1 * cos_theta2 * alpha_dot)
                        - sin_theta2 * theta2_dot * t14)
                    - theta1_dot * sin_theta1 * cos_theta2 * t14)
                + cos_theta1 * d_dot * cos_theta2 * t17);
        matrix[(0, 5)] = m
            * (d
                * (cos_theta2 * (t24 - t19) - cos_theta1 * sin_theta2 * theta1_dot * t14
                    - sin_theta1 * d_dot) - sin_theta2 * sin_theta1 * d_dot * t17);
        matrix[(1, 0)] = sin_beta * lit::<Real>(0.25)
            * (l_B * (t16 * alpha_dot + lit::<Real>(4.0) * m * (d * t25 + t26))
                + cos_beta * lit::<Real>(4.0) * I_Bz * alpha_dot);
        matrix[(1, 2)] = l_B * l_J * gamma_dot * t28 * lit::<Real>(0.5);
        matrix[(1, 3)] = l_B * m
            * (cos_theta2 * t30 + cos_theta1 * sin_theta2 * cos_beta * theta2_dot);
        matrix[(1, 4)] = l_B * m
            * (d * (cos_beta * t25 + cos_theta1 * cos_theta2 * sin_beta * alpha_dot)
                + cos_beta * sin_theta1 * d_dot * cos_theta2);
        matrix[(1, 5)] = -l_B * m
            * (d * (sin_theta2 * t30 - cos_theta1 * cos_beta * theta2_dot * cos_theta2)
                + d_dot * (cos_theta2 * sin_beta - cos_theta1 * sin_theta2 * cos_beta));
        matrix[(2, 0)] = sin_gamma * lit::<Real>(0.25)
            * (l_J
                * (lit::<Real>(4.0) * m
                    * (t18 + t26 + d * (t23 + sin_theta2 * (alpha_dot - t22)))
                    + t9 * m_J * alpha_dot)
                + cos_gamma * lit::<Real>(4.0) * I_Jz * alpha_dot);
        matrix[(2, 1)] = -l_B * l_J * beta_dot * t28 * lit::<Real>(0.5);
        matrix[(2, 3)] = l_J * m
            * (cos_theta2 * t31 + cos_theta1 * sin_theta2 * cos_gamma * theta2_dot);
        matrix[(2, 4)] = l_J * m
            * (d * (cos_gamma * t25 + cos_theta1 * cos_theta2 * sin_gamma * alpha_dot)
                + cos_gamma * sin_theta1 * d_dot * cos_theta2);
        matrix[(2, 5)] = -l_J * m
            * (d * (sin_theta2 * t31 - cos_theta1 * cos_gamma * theta2_dot * cos_theta2)
                + d_dot
                    * (cos_theta2 * sin_gamma - cos_theta1 * sin_theta2 * cos_gamma));
        matrix[(3, 0)] = -m
            * (d * (t21 + cos_theta1 * sin_theta2 * theta1_dot * cos_theta2 - t22)
                + sin_theta2 * alpha_dot * t17 + sin_theta1 * cos_theta2 * t6);
        matrix[(3, 1)] = -l_B * m
            * (sin_theta1 * cos_theta2 * sin_beta * alpha_dot
                - beta_dot
                    * (cos_theta1 * cos_theta2 * sin_beta - sin_theta2 * cos_beta));
        matrix[(3, 2)] = -l_J * m
            * (sin_theta1 * cos_theta2 * sin_gamma * alpha_dot
                - gamma_dot
                    * (cos_theta1 * cos_theta2 * sin_gamma - sin_theta2 * cos_gamma));
        matrix[(3, 4)] = -t32;
        matrix[(3, 5)] = t33;
        matrix[(4, 0)] = -d * cos_theta1 * cos_theta2 * m
            * (t4 + t5 + d * cos_theta2 * t29 - t8);
        matrix[(4, 1)] = -d * l_B * cos_theta2 * sin_beta * m
            * (t34 + sin_theta1 * beta_dot);
        matrix[(4, 2)] = -d * l_J * cos_theta2 * sin_gamma * m
            * (t34 + sin_theta1 * gamma_dot);
        matrix[(4, 3)] = t32;
        matrix[(4, 4)] = d * cos_theta2 * m
            * (d_dot * cos_theta2 - d * sin_theta2 * theta2_dot);
        matrix[(4, 5)] = t35;
        matrix[(5, 0)] = -d * m * (cos_theta2 * (t20 + t24) - sin_theta1 * (t7 - d_dot));
        matrix[(5, 1)] = d * l_B * m
            * (sin_theta2 * sin_theta1 * sin_beta * alpha_dot
                - beta_dot
                    * (cos_theta1 * sin_theta2 * sin_beta + cos_beta * cos_theta2));
        matrix[(5, 2)] = d * l_J * m
            * (sin_theta2 * sin_theta1 * sin_gamma * alpha_dot
                - gamma_dot
                    * (cos_theta1 * sin_theta2 * sin_gamma + cos_gamma * cos_theta2));
        matrix[(5, 3)] = -t33;
        matrix[(5, 4)] = -t35;
        matrix[(5, 5)] = d * d_dot * m;
        matrix
    }

    fn gravity_vector<Real: RealField + Copy>(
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
        let cos_beta = beta.cos();
        let cos_gamma = gamma.cos();
        let (sin_theta1, cos_theta1) = theta1.sin_cos();
        let (sin_theta2, cos_theta2) = theta2.sin_cos();
        let mut vector = SVector::<Real, 6>::zeros();
        vector[1] = (m_B + m_J * lit::<Real>(2.0) + t0) * l_B * g * cos_beta
            * lit::<Real>(0.5);
        vector[2] = g * lit::<Real>(0.5) * (m_J + t0) * l_J * cos_gamma;
        vector[3] = -m * g * cos_theta1 * cos_theta2;
        vector[4] = m * g * cos_theta2 * d * sin_theta1;
        vector[5] = m * g * cos_theta1 * d * sin_theta2;
        vector
    }

    fn mass_matrix_dot<Real: RealField + Copy>(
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
        let (sin_theta1, cos_theta1) = theta1.sin_cos();
        let (sin_theta2, cos_theta2) = theta2.sin_cos();
        let (sin_beta, cos_beta) = beta.sin_cos();
        let t0 = l_B * cos_beta;
        let (sin_gamma, cos_gamma) = gamma.sin_cos();
        let t1 = l_J * cos_gamma;
        let t2 = l_B * beta_dot * sin_beta;
        let t3 = l_J * gamma_dot * sin_gamma;
        let t4 = t2 + t3;
        let t5 = sin_theta2 * t4;
        let t6 = sin_theta2 * d_dot;
        let t7 = t1 + l_B * cos_beta * lit::<Real>(2.0);
        let t8 = cos_theta1 * theta1_dot * cos_theta2
            - sin_theta2 * theta2_dot * sin_theta1;
        let t9 = t0 + t1;
        let t10 = sin_theta2 * t9;
        let t11 = theta1_dot * sin_theta1 * cos_theta2;
        let t12 = cos_gamma * sin_beta - cos_beta * sin_gamma;
        let t13 = m_J * t12 + m * lit::<Real>(2.0) * t12;
        let t14 = cos_theta1 * theta2_dot;
        let t15 = beta_dot - t14;
        let t16 = cos_theta1 * beta_dot - theta2_dot;
        let t17 = sin_theta2 * theta1_dot * sin_theta1;
        let t18 = gamma_dot - t14;
        let t19 = cos_theta1 * gamma_dot - theta2_dot;
        let mut matrix = SMatrix::<Real, 6, 6>::zeros();
        matrix[(0, 0)] = -((l_B
            * (cos_beta * (t2 + t3 - t6) + l_J * cos_gamma * beta_dot * sin_beta)
            + l_J * cos_gamma * (t3 - t6)
            - d
                * (d_dot
                    + cos_theta2
                        * ((d * cos_theta1 * cos_theta1 * sin_theta2 + t0 + t1)
                            * theta2_dot
                            + cos_theta1
                                * (d * theta1_dot * sin_theta1 - cos_theta1 * d_dot)
                                * cos_theta2) - t5)) * lit::<Real>(4.0) * m
            + beta_dot * sin_beta
                * (l_B * (lit::<Real>(2.0) * t7 * m_J + l_B * cos_beta * m_B)
                    + cos_beta * lit::<Real>(4.0) * I_Bz)
            + gamma_dot * sin_gamma
                * (l_J * t7 * m_J + cos_gamma * lit::<Real>(4.0) * I_Jz))
            * lit::<Real>(0.5);
        matrix[(0, 1)] = l_B * m
            * (d * (sin_beta * t8 + cos_beta * sin_theta1 * cos_theta2 * beta_dot)
                + sin_theta1 * d_dot * cos_theta2 * sin_beta);
        matrix[(1, 0)] = matrix[(0, 1)];
        matrix[(0, 2)] = l_J * m
            * (d * (sin_gamma * t8 + cos_gamma * sin_theta1 * cos_theta2 * gamma_dot)
                + sin_theta1 * d_dot * cos_theta2 * sin_gamma);
        matrix[(2, 0)] = matrix[(0, 2)];
        matrix[(0, 3)] = -m
            * (sin_theta1 * (sin_theta2 * theta2_dot * t9 + cos_theta2 * t4)
                - cos_theta1 * theta1_dot * cos_theta2 * t9);
        matrix[(3, 0)] = matrix[(0, 3)];
        matrix[(0, 4)] = -m
            * (d
                * (cos_theta1
                    * (theta2_dot
                        * (t10
                            + d
                                * (lit::<Real>(1.0)
                                    - lit::<Real>(2.0) * cos_theta2 * cos_theta2))
                        + cos_theta2 * (t2 + t3 - sin_theta2 * d_dot * lit::<Real>(2.0)))
                    + theta1_dot * sin_theta1 * cos_theta2 * (t0 + t1 + d * sin_theta2))
                - cos_theta1 * d_dot * cos_theta2 * t9);
        matrix[(4, 0)] = matrix[(0, 4)];
        matrix[(0, 5)] = -m
            * (d
                * (cos_theta1 * theta1_dot * (d + t10)
                    - sin_theta1
                        * (t5 - theta2_dot * cos_theta2 * t9 - d_dot * lit::<Real>(2.0)))
                + sin_theta2 * sin_theta1 * d_dot * t9);
        matrix[(5, 0)] = matrix[(0, 5)];
        matrix[(1, 2)] = -l_B * l_J * lit::<Real>(0.5)
            * (beta_dot * t13 - gamma_dot * t13);
        matrix[(2, 1)] = matrix[(1, 2)];
        matrix[(1, 3)] = l_B * m
            * (cos_theta2 * sin_beta * t16 - cos_beta * (sin_theta2 * t15 - t11));
        matrix[(3, 1)] = matrix[(1, 3)];
        matrix[(1, 4)] = -l_B * m
            * (d * (sin_theta1 * cos_theta2 * beta_dot * sin_beta - cos_beta * t8)
                - cos_beta * sin_theta1 * d_dot * cos_theta2);
        matrix[(4, 1)] = matrix[(1, 4)];
        matrix[(1, 5)] = -l_B * m
            * (d * (cos_beta * (cos_theta2 * t15 + t17) + sin_theta2 * sin_beta * t16)
                + d_dot * (cos_theta2 * sin_beta - cos_theta1 * sin_theta2 * cos_beta));
        matrix[(5, 1)] = matrix[(1, 5)];
        matrix[(2, 3)] = l_J * m
            * (cos_theta2 * sin_gamma * t19 - cos_gamma * (sin_theta2 * t18 - t11));
        matrix[(3, 2)] = matrix[(2, 3)];
        matrix[(2, 4)] = -l_J * m
            * (d * (sin_theta1 * cos_theta2 * gamma_dot * sin_gamma - cos_gamma * t8)
                - cos_gamma * sin_theta1 * d_dot * cos_theta2);
        matrix[(4, 2)] = matrix[(2, 4)];
        matrix[(2, 5)] = -l_J * m
            * (d * (cos_gamma * (t17 + cos_theta2 * t18) + sin_theta2 * sin_gamma * t19)
                + d_dot
                    * (cos_theta2 * sin_gamma - cos_theta1 * sin_theta2 * cos_gamma));
        matrix[(5, 2)] = matrix[(2, 5)];
        matrix[(4, 4)] = d * cos_theta2 * m * lit::<Real>(2.0)
            * (d_dot * cos_theta2 - d * sin_theta2 * theta2_dot);
        matrix[(5, 5)] = d * d_dot * m * lit::<Real>(2.0);
        matrix
    }

    fn gravity_jacobian<Real: RealField + Copy>(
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
        let sin_beta = beta.sin();
        let sin_gamma = gamma.sin();
        let (sin_theta1, cos_theta1) = theta1.sin_cos();
        let (sin_theta2, cos_theta2) = theta2.sin_cos();
        let t1 = m * g * cos_theta2 * cos_theta1 * d;
        let mut matrix = SMatrix::<Real, 6, 6>::zeros();
        matrix[(1, 1)] = -(m_B + m_J * lit::<Real>(2.0) + t0) * l_B * g * sin_beta
            * lit::<Real>(0.5);
        matrix[(2, 2)] = -g * lit::<Real>(0.5) * (m_J + t0) * l_J * sin_gamma;
        matrix[(3, 4)] = m * g * sin_theta1 * cos_theta2;
        matrix[(4, 3)] = matrix[(3, 4)];
        matrix[(3, 5)] = m * g * cos_theta1 * sin_theta2;
        matrix[(5, 3)] = matrix[(3, 5)];
        matrix[(4, 4)] = t1;
        matrix[(4, 5)] = -m * g * sin_theta1 * sin_theta2 * d;
        matrix[(5, 4)] = matrix[(4, 5)];
        matrix[(5, 5)] = t1;
        matrix
    }

    fn kinetic_energy<Real: RealField + Copy>(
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
        let (sin_theta2, cos_theta2) = theta2.sin_cos();
        let (sin_beta, cos_beta) = beta.sin_cos();
        let t0 = l_B * cos_beta;
        let (sin_gamma, cos_gamma) = gamma.sin_cos();
        let t1 = l_J * cos_gamma;
        let (sin_theta1, cos_theta1) = theta1.sin_cos();
        let t2 = t0 + t1;
        let t3 = sin_beta * sin_gamma + cos_beta * cos_gamma;
        let t4 = l_B * beta_dot;
        let t5 = lit::<Real>(2.0) * cos_theta2 * sin_theta1 * d_dot;
        let t6 = m_J * l_J * l_J;
        ((d
            * (alpha_dot
                * (sin_theta2 * lit::<Real>(2.0)
                    * (alpha_dot * t2 - sin_theta1 * t2 * theta2_dot)
                    + d * (alpha_dot - lit::<Real>(2.0) * sin_theta1 * theta2_dot)
                    - cos_theta2
                        * (cos_theta1
                            * (d * alpha_dot * cos_theta1 * cos_theta2
                                - (d * sin_theta2 + t0 + t1) * lit::<Real>(2.0)
                                    * theta1_dot)
                            - lit::<Real>(2.0)
                                * (l_B * beta_dot * sin_beta + l_J * gamma_dot * sin_gamma)
                                * sin_theta1))
                + theta2_dot
                    * (d * theta2_dot
                        - l_B * lit::<Real>(2.0) * beta_dot
                            * (cos_theta2 * sin_beta
                                - sin_theta2 * cos_beta * cos_theta1)
                        - l_J * lit::<Real>(2.0) * gamma_dot
                            * (cos_theta2 * sin_gamma
                                - sin_theta2 * cos_gamma * cos_theta1))
                + theta1_dot * cos_theta2
                    * (lit::<Real>(2.0) * sin_theta1
                        * (l_B * cos_beta * beta_dot + l_J * cos_gamma * gamma_dot)
                        + d * theta1_dot * cos_theta2))
            + l_B
                * (beta_dot
                    * (l_J * lit::<Real>(2.0) * gamma_dot * t3 + t4
                        - lit::<Real>(2.0)
                            * (sin_theta2 * sin_beta
                                + cos_beta * cos_theta1 * cos_theta2) * d_dot)
                    + cos_beta * alpha_dot
                        * (alpha_dot * (t0 + l_J * cos_gamma * lit::<Real>(2.0)) + t5))
            + l_J
                * (gamma_dot
                    * (l_J * gamma_dot
                        - lit::<Real>(2.0) * d_dot
                            * (sin_theta2 * sin_gamma
                                + cos_gamma * cos_theta1 * cos_theta2))
                    + cos_gamma * alpha_dot * (t5 + l_J * cos_gamma * alpha_dot))
            + d_dot * d_dot) * lit::<Real>(4.0) * m
            + alpha_dot * alpha_dot
                * (cos_beta
                    * (l_B * (t2 * lit::<Real>(4.0) * m_J + l_B * cos_beta * m_B)
                        + cos_beta * lit::<Real>(4.0) * I_Bz)
                    + cos_gamma * cos_gamma * (t6 + lit::<Real>(4.0) * I_Jz)
                    + lit::<Real>(4.0) * I_tot)
            + beta_dot
                * (l_B
                    * (lit::<Real>(4.0) * m_J * (t4 + l_J * gamma_dot * t3)
                        + l_B * beta_dot * m_B) + beta_dot * lit::<Real>(4.0) * I_B)
            + (t6 + lit::<Real>(4.0) * I_J) * gamma_dot * gamma_dot) * lit::<Real>(0.125)
    }

    fn potential_energy<Real: RealField + Copy>(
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
        let cos_theta1 = theta1.cos();
        let cos_theta2 = theta2.cos();
        let sin_beta = beta.sin();
        let sin_gamma = gamma.sin();
        let t0 = l_J * sin_gamma;
        -((d * cos_theta1 * cos_theta2 - l_B * sin_beta - t0) * lit::<Real>(2.0) * m
            + m_T * h_T - (t0 + l_B * sin_beta * lit::<Real>(2.0)) * m_J
            - l_B * sin_beta * m_B) * g * lit::<Real>(0.5)
    }
}
