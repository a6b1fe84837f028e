// @generated from models/bifilar_crane_payload.toml by `cargo run --release -p build-tools -- generate`.
// Do not edit: change the model file and regenerate. `cargo run --release -p build-tools -- check` fails while this file is stale.

//! Bifilar crane payload (sway and skew) on a translating and rotating cart.
//!
//! Source: Cibicik, Myhre, Egeland: Modeling and Control of a Bifilar Crane Payload, eqs. (1)-(19), (27)-(35), Table I.
//!
//! Generated from `models/bifilar_crane_payload.toml`.

#![allow(non_snake_case, clippy::all)]

use ::crane_models::runtime::{
    lit, CoordinateInfo, ForwardDynamicsDerivatives, InputInfo, Interval,
    LagrangianModel, ModelError, ParameterInfo, zeros,
};
use nalgebra::{DMatrix, RealField, SMatrix, SVector, SimdRealField};

/// Parameters, with the source's values as defaults.
///
/// Derived parameters, computed from these wherever they are used:
///
/// - `a = sqrt(h0^2 + b^2)`
/// - `cbeta = b/a`
/// - `sbeta = h0/a`
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params<Real> {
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
    fn params_from_values<Real: SimdRealField + Copy>(
        values: &[Real],
    ) -> Option<Params<Real>> {
        if values.len() != 8 {
            return None;
        }
        Some(Params {
            h0: values[0],
            b: values[1],
            c: values[2],
            m1: values[3],
            m2: values[4],
            l_p: values[5],
            l_c: values[6],
            g: values[7],
        })
    }

    fn params_values<Real: SimdRealField + Copy>(params: &Params<Real>) -> Vec<Real> {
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
        let h0 = params.h0;
        let m1 = params.m1;
        let m2 = params.m2;
        let l_p = params.l_p;
        let l_c = params.l_c;
        let t0 = h0 * h0 * lit::<Real>(12.0);
        let t1 = l_p * l_p;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t2 = sin_theta * sin_theta;
        let t3 = m1 * lit::<Real>(0.08333333333333333);
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let t4 = t1 * t3;
        let t5 = sin_theta * cos_theta;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let t6 = sin_psi * sin_phi;
        let t7 = h0 * m1;
        let t8 = sin_phi * cos_psi;
        let t9 = l_p * l_p * sin_theta;
        let t10 = cos_phi * cos_phi;
        let t11 = cos_phi * cos_psi;
        let t12 = t7 * t11;
        let t13 = cos_phi * sin_psi;
        let t14 = m1 + m2;
        let mut mass = zeros::<Real, 7, 7>();
        mass[(0, 0)] = (t0 + t1 * t2) * t3;
        mass[(0, 1)] = -cos_phi * t4 * t5;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 3)] = -(cos_phi * sin_alpha - cos_alpha * t6) * t7;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = t7 * (sin_alpha * t6 + cos_phi * cos_alpha);
        mass[(4, 0)] = mass[(0, 4)];
        mass[(0, 5)] = t7 * t8;
        mass[(5, 0)] = mass[(0, 5)];
        mass[(0, 6)] = -t3
            * ((sin_theta * sin_psi + cos_theta * t8) * t9 + t0 * sin_psi);
        mass[(6, 0)] = mass[(0, 6)];
        mass[(1, 1)] = t3 * (l_p * l_p * (lit::<Real>(1.0) - t2 * t10) + t0 * t10);
        mass[(1, 2)] = -t4 * sin_phi;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -cos_alpha * t12;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = -sin_alpha * t12;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(1, 5)] = t7 * t13;
        mass[(5, 1)] = mass[(1, 5)];
        mass[(1, 6)] = t3 * cos_phi
            * (t9 * (cos_theta * sin_psi - sin_theta * t8) + t0 * t8);
        mass[(6, 1)] = mass[(1, 6)];
        mass[(2, 2)] = t4;
        mass[(2, 6)] = t4 * t11;
        mass[(6, 2)] = mass[(2, 6)];
        mass[(3, 3)] = t14;
        mass[(3, 6)] = t7 * (sin_alpha * t13 - cos_alpha * sin_phi);
        mass[(6, 3)] = mass[(3, 6)];
        mass[(4, 4)] = t14;
        mass[(4, 6)] = -t7 * (sin_alpha * sin_phi + cos_alpha * t13);
        mass[(6, 4)] = mass[(4, 6)];
        mass[(5, 5)] = t14;
        mass[(6, 6)] = lit::<Real>(0.08333333333333333)
            * (m1
                * (l_p * l_p
                    * (t2
                        + cos_psi
                            * (cos_psi
                                * (lit::<Real>(1.0)
                                    + sin_theta * sin_theta * (t10 - lit::<Real>(2.0)))
                                + t5 * t6 * lit::<Real>(2.0)))
                    + t0 * (lit::<Real>(1.0) - t10 * cos_psi * cos_psi))
                + m2 * l_c * l_c);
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
        let h0 = params.h0;
        let m1 = params.m1;
        let l_p = params.l_p;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t0 = l_p * l_p;
        let t1 = m1 * lit::<Real>(0.08333333333333333);
        let t2 = t0 * t1;
        let t3 = sin_theta * t2;
        let t4 = cos_theta * t3;
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let t5 = theta_dot * cos_phi;
        let t6 = sin_theta * sin_theta;
        let t7 = t2 * t6;
        let t8 = h0 * h0 * lit::<Real>(12.0);
        let t9 = t0 * t6;
        let t10 = (t8 - t9) * sin_phi;
        let t11 = cos_phi * psi_dot;
        let t12 = t1 * t11;
        let t13 = sin_phi * sin_phi;
        let t14 = h0 * h0 * lit::<Real>(12.0);
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let t15 = sin_phi * sin_psi;
        let t16 = cos_theta * sin_theta;
        let t17 = t1
            * (((lit::<Real>(1.0) - t13) * t14 + t9 * t13) * cos_psi - t0 * t15 * t16);
        let t18 = t10 * t12 - alpha_dot * t17;
        let t19 = t4 * phi_dot + t7 * t11;
        let t20 = sin_phi * cos_psi;
        let t21 = cos_theta * sin_psi - sin_theta * t20;
        let t22 = t3 * t21;
        let t23 = alpha_dot * t22;
        let t24 = cos_phi * alpha_dot;
        let t25 = l_p * sin_theta * l_p;
        let t26 = t1 * cos_psi;
        let t27 = (t21 * t25 + t8 * t20) * t26;
        let t28 = t24 * t27;
        let t29 = t2 * cos_theta * cos_theta;
        let t30 = cos_phi * phi_dot;
        let t31 = cos_phi * cos_phi;
        let t32 = t4 * t31;
        let t33 = cos_theta * t2;
        let t34 = t21 * t33;
        let t35 = psi_dot * t32 - t24 * t34;
        let t36 = sin_theta * (t31 - lit::<Real>(2.0));
        let t37 = t1
            * (t8 * cos_psi * sin_psi * t31
                - l_p * l_p
                    * (cos_psi
                        * (sin_psi * (lit::<Real>(1.0) + sin_theta * t36)
                            - t16 * t20 * lit::<Real>(2.0)) + sin_phi * t16));
        let t38 = alpha_dot * t37;
        let t39 = t2
            * (cos_psi
                * (t15
                    - cos_theta * (cos_psi * t36 + cos_theta * t15 * lit::<Real>(2.0)))
                - t16);
        let t40 = alpha_dot * t39;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let t41 = cos_phi * sin_psi;
        let t42 = sin_phi * sin_alpha + cos_alpha * t41;
        let t43 = m1 * h0;
        let t44 = phi_dot * t43;
        let t45 = cos_psi * t43;
        let t46 = sin_phi * t45;
        let t47 = psi_dot * t46;
        let t48 = t15 * sin_alpha + cos_phi * cos_alpha;
        let t49 = alpha_dot * t43;
        let t50 = phi_dot * t46;
        let t51 = sin_psi * t43;
        let t52 = t11 * cos_alpha;
        let t53 = t24 * t45;
        let t54 = t11 * sin_alpha;
        let t55 = sin_alpha * t41 - sin_phi * cos_alpha;
        let t56 = cos_phi * sin_alpha - t15 * cos_alpha;
        let t57 = t26 * (t13 * t14 + t9 * t31);
        let t58 = sin_theta * sin_psi + cos_theta * t20;
        let t59 = t33 * t58;
        let t60 = t3 * t58;
        let mut coriolis = zeros::<Real, 7, 7>();
        coriolis[(0, 0)] = theta_dot * t4;
        coriolis[(0, 1)] = t5 * t7 + t18;
        coriolis[(0, 2)] = t19 - t23;
        coriolis[(0, 6)] = -(psi_dot * t17 + theta_dot * t22 + t28);
        coriolis[(1, 0)] = t4 * sin_phi * phi_dot - t18 - t5 * t29;
        coriolis[(1, 1)] = -(t1 * t10 * t30 + theta_dot * t32);
        coriolis[(1, 2)] = -t29 * t30 - t35;
        coriolis[(1, 6)] = t17 * phi_dot + t5 * t34 - t38;
        coriolis[(2, 0)] = t23 - t19;
        coriolis[(2, 1)] = t35 - t7 * t30;
        coriolis[(2, 6)] = phi_dot * t22 + t40 - t11 * t34;
        coriolis[(3, 0)] = t42 * t44 + cos_alpha * t47 - t48 * t49;
        coriolis[(3, 1)] = cos_alpha * t50 + t51 * t52 + sin_alpha * t53;
        coriolis[(3, 6)] = t45 * t54 + t42 * t49 - t44 * t48;
        coriolis[(4, 0)] = t44 * t55 + sin_alpha * t47 - t49 * t56;
        coriolis[(4, 1)] = sin_alpha * t50 + t51 * t54 - cos_alpha * t53;
        coriolis[(4, 6)] = t49 * t55 - t44 * t56 - t45 * t52;
        coriolis[(5, 0)] = t30 * t45 - psi_dot * t15 * t43;
        coriolis[(5, 1)] = t11 * t45 - t15 * t44;
        coriolis[(6, 0)] = t28 - t4 * cos_psi * t30 - psi_dot * t57 - theta_dot * t59;
        coriolis[(6, 1)] = t38 - phi_dot * t57
            - t12 * (t8 * t15 - t25 * (sin_theta * t15 + cos_theta * cos_psi))
            - t5 * t60;
        coriolis[(6, 2)] = -(t40 + phi_dot * t59 + t11 * t60);
        coriolis[(6, 6)] = t27 * t30 + psi_dot * t37 - theta_dot * t39;
        coriolis
    }

    fn gravity_vector<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 7>,
    ) -> SVector<Real, 7> {
        let phi = q[0];
        let psi = q[1];
        let theta = q[2];
        let h0 = params.h0;
        let b = params.b;
        let c = params.c;
        let m1 = params.m1;
        let m2 = params.m2;
        let g = params.g;
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t0 = b * cos_theta;
        let t1 = cos_psi * lit::<Real>(2.0) * t0 + c * sin_psi * sin_psi;
        let t2 = b * b;
        let a = (h0 * h0 + t2).simd_sqrt();
        let t3 = lit::<Real>(1.0) / a;
        let cbeta = b * t3;
        let t4 = cos_psi * cbeta;
        let sbeta = h0 * t3;
        let t5 = sin_psi * sbeta;
        let t6 = lit::<Real>(2.0) * a;
        let t7 = t2 - a * a;
        let t8 = (c * (t1 - (t4 + t5) * t6) - t7).simd_sqrt();
        let t9 = (c * (t1 - t6 * (t4 - t5)) - t7).simd_sqrt();
        let t10 = t8 + t9;
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let t11 = lit::<Real>(0.5) * m1 * g;
        let t12 = lit::<Real>(1.0) / t8;
        let t13 = lit::<Real>(1.0) / t9;
        let t14 = t12 + t13;
        let t15 = cos_psi * c;
        let t16 = t11 * cos_phi;
        let mut gravity = zeros::<Real, 7, 1>();
        gravity[0] = cos_psi * t10 * sin_phi * t11;
        gravity[1] = (t15
            * (sin_psi * (t0 * t14 - t14 * t15 - a * cbeta * t14)
                + cos_psi * a * sbeta * (t12 - t13)) + sin_psi * t10) * t16;
        gravity[2] = c * b * t14 * t16 * cos_psi * cos_psi * sin_theta;
        gravity[5] = g * (m1 + m2);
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
        let h0 = params.h0;
        let m1 = params.m1;
        let l_p = params.l_p;
        let t0 = m1 * lit::<Real>(0.16666666666666666);
        let t1 = l_p * l_p;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t2 = sin_theta * cos_theta;
        let t3 = t1 * t2;
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let t4 = theta_dot * cos_phi;
        let t5 = phi_dot * sin_phi;
        let t6 = m1 * lit::<Real>(0.08333333333333333);
        let t7 = t1 * t6;
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let t8 = phi_dot * sin_psi - alpha_dot;
        let t9 = sin_phi * psi_dot;
        let t10 = cos_phi * t8 + cos_psi * t9;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let t11 = phi_dot - sin_psi * alpha_dot;
        let t12 = sin_phi * t11;
        let t13 = m1 * h0;
        let t14 = cos_phi * phi_dot;
        let t15 = theta_dot * sin_phi;
        let t16 = lit::<Real>(2.0) * t15;
        let t17 = psi_dot - t16;
        let t18 = cos_theta * t14;
        let t19 = t9 - theta_dot * lit::<Real>(2.0);
        let t20 = cos_theta * sin_psi;
        let t21 = h0 * h0 * lit::<Real>(12.0);
        let t22 = cos_phi * sin_psi;
        let t23 = t5 * cos_psi + psi_dot * t22;
        let t24 = cos_phi * cos_psi;
        let t25 = alpha_dot * t24;
        let t26 = psi_dot * t24;
        let t27 = sin_theta * t14;
        let t28 = cos_phi * cos_phi;
        let t29 = sin_phi * t8 - t26;
        let t30 = cos_phi * t11;
        let t31 = lit::<Real>(2.0) - t28;
        let mut mass_dot = zeros::<Real, 7, 7>();
        mass_dot[(0, 0)] = theta_dot * t0 * t3;
        mass_dot[(0, 1)] = ((lit::<Real>(1.0) - cos_theta * cos_theta * lit::<Real>(2.0))
            * t4 + t2 * t5) * t7;
        mass_dot[(1, 0)] = mass_dot[(0, 1)];
        mass_dot[(0, 3)] = (t10 * cos_alpha + sin_alpha * t12) * t13;
        mass_dot[(3, 0)] = mass_dot[(0, 3)];
        mass_dot[(0, 4)] = t13 * (t10 * sin_alpha - cos_alpha * t12);
        mass_dot[(4, 0)] = mass_dot[(0, 4)];
        mass_dot[(0, 5)] = t13 * (cos_psi * t14 - sin_psi * t9);
        mass_dot[(5, 0)] = mass_dot[(0, 5)];
        mass_dot[(0, 6)] = -t6
            * (l_p * l_p
                * (sin_theta * (cos_psi * (sin_theta * t17 + t18) - t19 * t20)
                    + cos_psi * t15) + cos_psi * psi_dot * t21);
        mass_dot[(6, 0)] = mass_dot[(0, 6)];
        mass_dot[(1, 1)] = -t0 * cos_phi
            * (t5 * (t21 - t1 * sin_theta * sin_theta) + t3 * t4);
        mass_dot[(1, 2)] = -t7 * t14;
        mass_dot[(2, 1)] = mass_dot[(1, 2)];
        mass_dot[(1, 3)] = t13 * (cos_alpha * t23 + sin_alpha * t25);
        mass_dot[(3, 1)] = mass_dot[(1, 3)];
        mass_dot[(1, 4)] = t13 * (sin_alpha * t23 - cos_alpha * t25);
        mass_dot[(4, 1)] = mass_dot[(1, 4)];
        mass_dot[(1, 5)] = -t13 * (t5 * sin_psi - t26);
        mass_dot[(5, 1)] = mass_dot[(1, 5)];
        mass_dot[(1, 6)] = -t6
            * (l_p * l_p
                * (sin_theta
                    * (cos_phi
                        * (cos_psi * (lit::<Real>(2.0) * t27 - cos_theta * t17)
                            - sin_theta * sin_psi * t19)
                        + phi_dot * (sin_phi * t20 - sin_theta * cos_psi))
                    - t4 * sin_psi)
                + t21
                    * (phi_dot * cos_psi * (lit::<Real>(1.0) - lit::<Real>(2.0) * t28)
                        + t9 * t22));
        mass_dot[(6, 1)] = mass_dot[(1, 6)];
        mass_dot[(2, 6)] = -t7 * t23;
        mass_dot[(6, 2)] = mass_dot[(2, 6)];
        mass_dot[(3, 6)] = -t13 * (sin_alpha * t29 + cos_alpha * t30);
        mass_dot[(6, 3)] = mass_dot[(3, 6)];
        mass_dot[(4, 6)] = -t13 * (sin_alpha * t30 - cos_alpha * t29);
        mass_dot[(6, 4)] = mass_dot[(4, 6)];
        mass_dot[(6, 6)] = t0
            * (l_p * l_p
                * (cos_psi
                    * (sin_theta
                        * (sin_psi * (t18 + sin_theta * (psi_dot * t31 - t16))
                            - cos_psi
                                * (sin_phi * t27
                                    - cos_theta * (lit::<Real>(2.0) * t9 - theta_dot * t31)))
                        - sin_psi * (psi_dot - t15)) - t2 * (t9 - theta_dot))
                + t21 * t23 * t24);
        mass_dot
    }

    fn mass_coriolis_gravity<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 7>,
        qd: &SVector<Real, 7>,
    ) -> (SMatrix<Real, 7, 7>, SMatrix<Real, 7, 7>, SVector<Real, 7>) {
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
        let m2 = params.m2;
        let l_p = params.l_p;
        let l_c = params.l_c;
        let g = params.g;
        let t0 = h0 * h0;
        let t1 = t0 * lit::<Real>(12.0);
        let t2 = l_p * l_p;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t3 = sin_theta * sin_theta;
        let t4 = t2 * t3;
        let t5 = m1 * lit::<Real>(0.08333333333333333);
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let t6 = t2 * t5;
        let t7 = cos_phi * t6;
        let t8 = sin_theta * cos_theta;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let t9 = sin_psi * sin_phi;
        let t10 = cos_phi * sin_alpha - cos_alpha * t9;
        let t11 = h0 * m1;
        let t12 = sin_alpha * t9 + cos_phi * cos_alpha;
        let t13 = t11 * cos_psi;
        let t14 = sin_phi * t13;
        let t15 = sin_phi * cos_psi;
        let t16 = sin_theta * sin_psi + cos_theta * t15;
        let t17 = l_p * l_p * sin_theta;
        let t18 = cos_phi * cos_phi;
        let t19 = cos_phi * t13;
        let t20 = cos_phi * sin_psi;
        let t21 = t11 * t20;
        let t22 = cos_theta * sin_psi - sin_theta * t15;
        let t23 = t5 * cos_phi;
        let t24 = (t17 * t22 + t1 * t15) * t23;
        let t25 = m1 + m2;
        let t26 = sin_alpha * t20 - cos_alpha * sin_phi;
        let t27 = sin_alpha * sin_phi + cos_alpha * t20;
        let t28 = sin_theta * (t18 - lit::<Real>(2.0));
        let t29 = lit::<Real>(1.0) + sin_theta * t28;
        let t30 = t8 * lit::<Real>(2.0);
        let t31 = cos_psi * cos_psi;
        let t32 = t6 * theta_dot;
        let t33 = t7 * theta_dot;
        let t34 = t23 * (t1 - t4);
        let t35 = sin_phi * sin_phi;
        let t36 = h0 * h0 * lit::<Real>(12.0);
        let t37 = cos_psi * ((lit::<Real>(1.0) - t35) * t36 + t4 * t35) - t2 * t8 * t9;
        let t38 = t5 * t37;
        let t39 = sin_phi * psi_dot * t34 - alpha_dot * t38;
        let t40 = t6 * phi_dot;
        let t41 = t7 * psi_dot;
        let t42 = t8 * t40 + t3 * t41;
        let t43 = sin_theta * t22;
        let t44 = t6 * alpha_dot;
        let t45 = t43 * t44;
        let t46 = t5 * psi_dot;
        let t47 = cos_psi * t24 * alpha_dot;
        let t48 = sin_phi * phi_dot;
        let t49 = cos_theta * cos_theta;
        let t50 = t8 * t18;
        let t51 = t7 * phi_dot;
        let t52 = cos_theta * t22;
        let t53 = t6 * psi_dot * t50 - t7 * alpha_dot * t52;
        let t54 = t1 * sin_psi * cos_psi * t18
            - l_p * l_p * (cos_psi * (sin_psi * t29 - t15 * t30) + t8 * sin_phi);
        let t55 = t5 * alpha_dot * t54;
        let t56 = cos_theta * lit::<Real>(2.0);
        let t57 = cos_psi * (t9 - cos_theta * (cos_psi * t28 + t9 * t56)) - t8;
        let t58 = t44 * t57;
        let t59 = t11 * phi_dot;
        let t60 = cos_alpha * psi_dot;
        let t61 = t11 * alpha_dot;
        let t62 = t13 * t48;
        let t63 = t19 * alpha_dot;
        let t64 = sin_alpha * psi_dot;
        let t65 = cos_psi * phi_dot;
        let t66 = t35 * t36 + t4 * t18;
        let t67 = cos_theta * t16;
        let t68 = sin_theta * t16;
        let t69 = cos_psi * t56 * b + c * sin_psi * sin_psi;
        let t70 = b * b;
        let a = (t0 + t70).simd_sqrt();
        let t71 = lit::<Real>(1.0) / a;
        let cbeta = b * t71;
        let t72 = cos_psi * cbeta;
        let sbeta = h0 * t71;
        let t73 = sin_psi * sbeta;
        let t74 = lit::<Real>(2.0) * a;
        let t75 = t70 - a * a;
        let t76 = (c * (t69 - (t72 + t73) * t74) - t75).simd_sqrt();
        let t77 = (c * (t69 - t74 * (t72 - t73)) - t75).simd_sqrt();
        let t78 = t76 + t77;
        let t79 = lit::<Real>(0.5) * m1 * g;
        let t80 = lit::<Real>(1.0) / t76;
        let t81 = lit::<Real>(1.0) / t77;
        let t82 = t80 + t81;
        let t83 = b * t82;
        let t84 = cos_psi * c;
        let t85 = cos_phi * t79;
        let mut mass = zeros::<Real, 7, 7>();
        mass[(0, 0)] = (t1 + t4) * t5;
        mass[(0, 1)] = -t7 * t8;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 3)] = -t10 * t11;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = t11 * t12;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(0, 5)] = t14;
        mass[(5, 0)] = mass[(0, 5)];
        mass[(0, 6)] = -t5 * (t16 * t17 + t1 * sin_psi);
        mass[(6, 0)] = mass[(0, 6)];
        mass[(1, 1)] = t5 * (l_p * l_p * (lit::<Real>(1.0) - t3 * t18) + t1 * t18);
        mass[(1, 2)] = -t6 * sin_phi;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -cos_alpha * t19;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = -sin_alpha * t19;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(1, 5)] = t21;
        mass[(5, 1)] = mass[(1, 5)];
        mass[(1, 6)] = t24;
        mass[(6, 1)] = mass[(1, 6)];
        mass[(2, 2)] = t6;
        mass[(2, 6)] = t7 * cos_psi;
        mass[(6, 2)] = mass[(2, 6)];
        mass[(3, 3)] = t25;
        mass[(3, 6)] = t11 * t26;
        mass[(6, 3)] = mass[(3, 6)];
        mass[(4, 4)] = t25;
        mass[(4, 6)] = -t11 * t27;
        mass[(6, 4)] = mass[(4, 6)];
        mass[(5, 5)] = t25;
        mass[(6, 6)] = lit::<Real>(0.08333333333333333)
            * (m1
                * (l_p * l_p * (t3 + cos_psi * (cos_psi * t29 + t9 * t30))
                    + t1 * (lit::<Real>(1.0) - t18 * t31)) + m2 * l_c * l_c);
        let mut coriolis = zeros::<Real, 7, 7>();
        coriolis[(0, 0)] = t8 * t32;
        coriolis[(0, 1)] = t3 * t33 + t39;
        coriolis[(0, 2)] = t42 - t45;
        coriolis[(0, 6)] = -(t37 * t46 + t32 * t43 + t47);
        coriolis[(1, 0)] = t6 * t8 * t48 - t39 - t33 * t49;
        coriolis[(1, 1)] = -(t34 * t48 + t32 * t50);
        coriolis[(1, 2)] = -t49 * t51 - t53;
        coriolis[(1, 6)] = t38 * phi_dot + t33 * t52 - t55;
        coriolis[(2, 0)] = t45 - t42;
        coriolis[(2, 1)] = t53 - t3 * t51;
        coriolis[(2, 6)] = t40 * t43 + t58 - t41 * t52;
        coriolis[(3, 0)] = t27 * t59 + t14 * t60 - t12 * t61;
        coriolis[(3, 1)] = cos_alpha * t62 + t21 * t60 + sin_alpha * t63;
        coriolis[(3, 6)] = t19 * t64 + t27 * t61 - t12 * t59;
        coriolis[(4, 0)] = t26 * t59 + t14 * t64 - t10 * t61;
        coriolis[(4, 1)] = sin_alpha * t62 + t21 * t64 - cos_alpha * t63;
        coriolis[(4, 6)] = t26 * t61 - t10 * t59 - t19 * t60;
        coriolis[(5, 0)] = t19 * phi_dot - t9 * t11 * psi_dot;
        coriolis[(5, 1)] = t19 * psi_dot - t9 * t59;
        coriolis[(6, 0)] = t47 - t7 * t8 * t65 - cos_psi * t46 * t66 - t32 * t67;
        coriolis[(6, 1)] = t55 - t5 * t65 * t66
            - t23 * psi_dot * (t1 * t9 - t17 * (sin_theta * t9 + cos_theta * cos_psi))
            - t33 * t68;
        coriolis[(6, 2)] = -(t58 + t40 * t67 + t41 * t68);
        coriolis[(6, 6)] = t24 * t65 + t46 * t54 - t32 * t57;
        let mut gravity = zeros::<Real, 7, 1>();
        gravity[0] = t15 * t78 * t79;
        gravity[1] = (t84
            * (sin_psi * (cos_theta * t83 - t82 * t84 - a * cbeta * t82)
                + cos_psi * a * sbeta * (t80 - t81)) + sin_psi * t78) * t85;
        gravity[2] = sin_theta * t31 * c * t83 * t85;
        gravity[5] = t25 * g;
        (mass, coriolis, gravity)
    }

    fn mass_coriolis_force_gravity<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 7>,
        qd: &SVector<Real, 7>,
    ) -> (SMatrix<Real, 7, 7>, SVector<Real, 7>, SVector<Real, 7>) {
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
        let m2 = params.m2;
        let l_p = params.l_p;
        let l_c = params.l_c;
        let g = params.g;
        let t0 = h0 * h0;
        let t1 = t0 * lit::<Real>(12.0);
        let t2 = l_p * l_p;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t3 = sin_theta * sin_theta;
        let t4 = t2 * t3;
        let t5 = m1 * lit::<Real>(0.08333333333333333);
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let t6 = t2 * t5;
        let t7 = sin_theta * cos_theta;
        let t8 = t6 * t7;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let t9 = sin_psi * sin_phi;
        let t10 = cos_phi * sin_alpha - cos_alpha * t9;
        let t11 = h0 * m1;
        let t12 = sin_alpha * t9 + cos_phi * cos_alpha;
        let t13 = t11 * cos_psi;
        let t14 = sin_phi * cos_psi;
        let t15 = sin_theta * sin_psi + cos_theta * t14;
        let t16 = l_p * l_p * sin_theta;
        let t17 = cos_phi * cos_phi;
        let t18 = cos_phi * t13;
        let t19 = cos_phi * sin_psi;
        let t20 = cos_theta * sin_psi - sin_theta * t14;
        let t21 = t16 * t20 + t1 * t14;
        let t22 = cos_phi * cos_psi;
        let t23 = m1 + m2;
        let t24 = sin_alpha * t19 - cos_alpha * sin_phi;
        let t25 = sin_alpha * sin_phi + cos_alpha * t19;
        let t26 = sin_theta * (t17 - lit::<Real>(2.0));
        let t27 = lit::<Real>(1.0) + sin_theta * t26;
        let t28 = t7 * lit::<Real>(2.0);
        let t29 = cos_psi * cos_psi;
        let t30 = lit::<Real>(2.0) * phi_dot;
        let t31 = t6 * theta_dot;
        let t32 = t30 * t31;
        let t33 = t5 * psi_dot;
        let t34 = cos_phi * psi_dot;
        let t35 = (t1 - t4) * t34;
        let t36 = t3 * t34;
        let t37 = sin_phi * sin_phi;
        let t38 = h0 * h0 * lit::<Real>(12.0);
        let t39 = cos_psi * ((lit::<Real>(1.0) - t37) * t38 + t4 * t37) - t2 * t7 * t9;
        let t40 = lit::<Real>(2.0) * alpha_dot;
        let t41 = t33 * t40;
        let t42 = t20 * t40;
        let t43 = sin_theta * t31;
        let t44 = t5 * alpha_dot;
        let t45 = t22 * t21 * t44;
        let t46 = t6 * phi_dot * t7 * phi_dot;
        let t47 = cos_theta * t42;
        let t48 = sin_phi * t30;
        let t49 = t17 * psi_dot;
        let t50 = t1 * sin_psi * cos_psi * t17
            - l_p * l_p * (cos_psi * (sin_psi * t27 - t14 * t28) + t7 * sin_phi);
        let t51 = t6 * alpha_dot;
        let t52 = cos_theta * lit::<Real>(2.0);
        let t53 = cos_psi * (t9 - cos_theta * (cos_psi * t26 + t9 * t52)) - t7;
        let t54 = phi_dot * t11 * phi_dot;
        let t55 = t13 * psi_dot;
        let t56 = t48 * t55;
        let t57 = cos_alpha * t34;
        let t58 = t11 * psi_dot;
        let t59 = sin_psi * t58;
        let t60 = sin_alpha * t34;
        let t61 = t13 * t40;
        let t62 = t11 * alpha_dot;
        let t63 = alpha_dot * t62;
        let t64 = t30 * t62;
        let t65 = cos_psi * t52 * b + c * sin_psi * sin_psi;
        let t66 = b * b;
        let a = (t0 + t66).simd_sqrt();
        let t67 = lit::<Real>(1.0) / a;
        let cbeta = b * t67;
        let t68 = cos_psi * cbeta;
        let sbeta = h0 * t67;
        let t69 = sin_psi * sbeta;
        let t70 = lit::<Real>(2.0) * a;
        let t71 = t66 - a * a;
        let t72 = (c * (t65 - (t68 + t69) * t70) - t71).simd_sqrt();
        let t73 = (c * (t65 - t70 * (t68 - t69)) - t71).simd_sqrt();
        let t74 = t72 + t73;
        let t75 = lit::<Real>(0.5) * m1 * g;
        let t76 = lit::<Real>(1.0) / t72;
        let t77 = lit::<Real>(1.0) / t73;
        let t78 = t76 + t77;
        let t79 = b * t78;
        let t80 = cos_psi * c;
        let t81 = cos_phi * t75;
        let mut mass = zeros::<Real, 7, 7>();
        mass[(0, 0)] = (t1 + t4) * t5;
        mass[(0, 1)] = -cos_phi * t8;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 3)] = -t10 * t11;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = t11 * t12;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(0, 5)] = sin_phi * t13;
        mass[(5, 0)] = mass[(0, 5)];
        mass[(0, 6)] = -t5 * (t15 * t16 + t1 * sin_psi);
        mass[(6, 0)] = mass[(0, 6)];
        mass[(1, 1)] = t5 * (l_p * l_p * (lit::<Real>(1.0) - t3 * t17) + t1 * t17);
        mass[(1, 2)] = -t6 * sin_phi;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -cos_alpha * t18;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = -sin_alpha * t18;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(1, 5)] = t11 * t19;
        mass[(5, 1)] = mass[(1, 5)];
        mass[(1, 6)] = t5 * cos_phi * t21;
        mass[(6, 1)] = mass[(1, 6)];
        mass[(2, 2)] = t6;
        mass[(2, 6)] = t6 * t22;
        mass[(6, 2)] = mass[(2, 6)];
        mass[(3, 3)] = t23;
        mass[(3, 6)] = t11 * t24;
        mass[(6, 3)] = mass[(3, 6)];
        mass[(4, 4)] = t23;
        mass[(4, 6)] = -t11 * t25;
        mass[(6, 4)] = mass[(4, 6)];
        mass[(5, 5)] = t23;
        mass[(6, 6)] = lit::<Real>(0.08333333333333333)
            * (m1
                * (l_p * l_p * (t3 + cos_psi * (cos_psi * t27 + t9 * t28))
                    + t1 * (lit::<Real>(1.0) - t17 * t29)) + m2 * l_c * l_c);
        let mut coriolis_force = zeros::<Real, 7, 1>();
        coriolis_force[0] = t7 * t32 + sin_phi * t33 * t35 + lit::<Real>(2.0) * t31 * t36
            - t39 * t41 - t42 * t43 - alpha_dot * t45;
        coriolis_force[1] = sin_phi * t46 + t30 * t39 * t44 + cos_phi * t31 * t47
            - t5 * t35 * t48 - cos_phi * t32 * cos_theta * cos_theta - t28 * t31 * t49
            - alpha_dot * t44 * t50;
        coriolis_force[2] = sin_theta * t20 * t30 * t51 + t8 * psi_dot * t49
            + alpha_dot * t51 * t53 - t46 - t6 * t30 * t36 - t6 * t34 * t47;
        coriolis_force[3] = t25 * t54 + cos_alpha * t56 + t57 * t59 + t60 * t61
            + t25 * t63 - t12 * t64;
        coriolis_force[4] = t24 * t54 + sin_alpha * t56 + t59 * t60 + t24 * t63
            - t10 * t64 - t57 * t61;
        coriolis_force[5] = phi_dot * t18 * phi_dot + t34 * t55 - t9 * t30 * t58;
        coriolis_force[6] = t30 * t45 + t41 * t50 - t22 * t46
            - cos_psi * t30 * t33 * (t37 * t38 + t4 * t17) - cos_theta * t15 * t32
            - t33 * t34 * (t1 * t9 - t16 * (sin_theta * t9 + cos_theta * cos_psi))
            - t15 * lit::<Real>(2.0) * t34 * t43 - t31 * t40 * t53;
        let mut gravity = zeros::<Real, 7, 1>();
        gravity[0] = t14 * t74 * t75;
        gravity[1] = (t80
            * (sin_psi * (cos_theta * t79 - t78 * t80 - a * cbeta * t78)
                + cos_psi * a * sbeta * (t76 - t77)) + sin_psi * t74) * t81;
        gravity[2] = sin_theta * t29 * c * t79 * t81;
        gravity[5] = t23 * g;
        (mass, coriolis_force, gravity)
    }

    fn gravity_jacobian<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 7>,
    ) -> SMatrix<Real, 7, 7> {
        let phi = q[0];
        let psi = q[1];
        let theta = q[2];
        let h0 = params.h0;
        let b = params.b;
        let c = params.c;
        let m1 = params.m1;
        let g = params.g;
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t0 = b * cos_theta;
        let t1 = cos_psi * t0;
        let t2 = lit::<Real>(2.0) * t1 + c * sin_psi * sin_psi;
        let t3 = b * b;
        let a = (h0 * h0 + t3).simd_sqrt();
        let t4 = lit::<Real>(1.0) / a;
        let cbeta = b * t4;
        let t5 = cos_psi * cbeta;
        let sbeta = h0 * t4;
        let t6 = sin_psi * sbeta;
        let t7 = lit::<Real>(2.0) * a;
        let t8 = t3 - a * a;
        let t9 = (c * (t2 - (t5 + t6) * t7) - t8).simd_sqrt();
        let t10 = (c * (t2 - t7 * (t5 - t6)) - t8).simd_sqrt();
        let t11 = t9 + t10;
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let t12 = lit::<Real>(0.5) * m1 * g;
        let t13 = cos_phi * t12;
        let t14 = lit::<Real>(1.0) / t9;
        let t15 = lit::<Real>(1.0) / t10;
        let t16 = t14 + t15;
        let t17 = t0 * t16;
        let t18 = cos_psi * c;
        let t19 = a * cbeta;
        let t20 = t16 * t19;
        let t21 = t14 - t15;
        let t22 = a * sbeta;
        let t23 = cos_psi * t22;
        let t24 = t12 * sin_phi;
        let t25 = cos_psi * cos_psi * c * b;
        let t26 = t14 * t14 * t14;
        let t27 = t15 * t15 * t15;
        let t28 = t26 + t27;
        let t29 = cbeta * t28;
        let t30 = t26 - t27;
        let t31 = sbeta * sbeta;
        let t32 = b * t28;
        let mut stiffness = zeros::<Real, 7, 7>();
        stiffness[(0, 0)] = cos_psi * t11 * t13;
        stiffness[(0, 1)] = -(t18 * (sin_psi * (t17 - t16 * t18 - t20) + t21 * t23)
            + sin_psi * t11) * t24;
        stiffness[(1, 0)] = stiffness[(0, 1)];
        stiffness[(0, 2)] = -t16 * t24 * sin_theta * t25;
        stiffness[(2, 0)] = stiffness[(0, 2)];
        stiffness[(1, 1)] = t13
            * (cos_psi * t11
                - c
                    * (cos_psi
                        * (c
                            * (t14 + t15
                                + sin_psi
                                    * (sin_psi
                                        * (c
                                            * (c * (sin_psi * sin_psi * t28 - t26 - t27)
                                                + lit::<Real>(2.0)
                                                    * (t1 * t28 - a * (cos_psi * t29 + t6 * t30)))
                                            + a
                                                * (lit::<Real>(2.0) * t0 * t29
                                                    - a * (cbeta * t29 - t28 * t31))
                                            - b * cos_theta * cos_theta * t32 - t16 * lit::<Real>(4.0))
                                        - lit::<Real>(2.0) * t22
                                            * (cos_psi * (t0 * t30 - t19 * t30) - c * t30))
                                - a * t31 * a * t28)
                            - (t1 * t16 - a * (cos_psi * cbeta * t16 + t6 * t21))
                                * lit::<Real>(3.0)) + lit::<Real>(2.0) * (t17 - t20)));
        stiffness[(1, 2)] = -b * t13 * t18 * sin_theta
            * (lit::<Real>(2.0) * sin_psi * t16
                - t18 * (sin_psi * (t0 * t28 - t18 * t28 - a * t29) + t23 * t30));
        stiffness[(2, 1)] = stiffness[(1, 2)];
        stiffness[(2, 2)] = t13 * t25
            * (cos_theta * t16 + t18 * t32 * sin_theta * sin_theta);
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
        let l_c = params.l_c;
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
        let t6 = h0 * lit::<Real>(12.0);
        let t7 = cos_alpha * x_dot + sin_alpha * y_dot;
        let t8 = sin_theta * sin_theta;
        let t9 = x_dot * x_dot;
        let t10 = y_dot * y_dot;
        let t11 = z_dot * z_dot;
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
                            - (sin_phi * sin_alpha + t5 * cos_alpha) * y_dot)) * t6)
            + t6
                * (t0 * (cos_psi * lit::<Real>(2.0) * t7 - t0 * h0 - t3 * z_dot)
                    - phi_dot
                        * (t1 * (sin_psi * t7 + cos_psi * z_dot) + phi_dot * h0
                            - t4 * (sin_alpha * x_dot - cos_alpha * y_dot)))
            + l_p * l_p
                * (psi_dot
                    * (lit::<Real>(2.0)
                        * (sin_theta * cos_theta * phi_dot * cos_phi
                            + sin_phi * theta_dot)
                        - psi_dot * (lit::<Real>(1.0) - t2 * t8))
                    - t8 * phi_dot * phi_dot - theta_dot * theta_dot)
            - lit::<Real>(12.0) * (t9 + t10 + t11)) * m1
            - (lit::<Real>(12.0) * t9 + lit::<Real>(12.0) * t10 + lit::<Real>(12.0) * t11
                + alpha_dot * alpha_dot * l_c * l_c) * m2)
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
        let h0 = params.h0;
        let b = params.b;
        let c = params.c;
        let m1 = params.m1;
        let m2 = params.m2;
        let g = params.g;
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let cos_theta = theta.simd_cos();
        let t0 = lit::<Real>(2.0) * cos_psi * b * cos_theta + c * sin_psi * sin_psi;
        let t1 = b * b;
        let a = (h0 * h0 + t1).simd_sqrt();
        let t2 = lit::<Real>(1.0) / a;
        let cbeta = b * t2;
        let t3 = cos_psi * cbeta;
        let sbeta = h0 * t2;
        let t4 = sin_psi * sbeta;
        let t5 = lit::<Real>(2.0) * a;
        let t6 = t1 - a * a;
        let cos_phi = phi.simd_cos();
        ((lit::<Real>(2.0) * z
            - cos_psi
                * ((c * (t0 - (t3 + t4) * t5) - t6).simd_sqrt()
                    + (c * (t0 - t5 * (t3 - t4)) - t6).simd_sqrt()) * cos_phi) * m1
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
        let l_c = params.l_c;
        let g = params.g;
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let t0 = psi_dot * lit::<Real>(2.0);
        let t1 = sin_phi * t0;
        let t2 = cos_psi * alpha_dot;
        let t3 = cos_phi * t2;
        let t4 = h0 * h0;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t5 = sin_theta * sin_theta;
        let t6 = lit::<Real>(2.0) * theta_dot;
        let t7 = cos_psi * cos_theta;
        let t8 = lit::<Real>(2.0) * b * t7 + c * sin_psi * sin_psi;
        let t9 = b * b;
        let a = (t4 + t9).simd_sqrt();
        let t10 = lit::<Real>(1.0) / a;
        let cbeta = b * t10;
        let t11 = cos_psi * cbeta;
        let sbeta = h0 * t10;
        let t12 = sin_psi * sbeta;
        let t13 = lit::<Real>(2.0) * a;
        let t14 = t9 - a * a;
        let t15 = (c * (t8 - (t11 + t12) * t13) - t14).simd_sqrt();
        let t16 = (c * (t8 - t13 * (t11 - t12)) - t14).simd_sqrt();
        let t17 = t15 + t16;
        let t18 = lit::<Real>(6.0) * g;
        let t19 = h0 * lit::<Real>(12.0);
        let t20 = l_p * l_p;
        let t21 = sin_theta * cos_theta;
        let t22 = t20 * t21;
        let t23 = t4 * lit::<Real>(12.0) - t5 * t20;
        let t24 = psi_dot * cos_phi;
        let t25 = lit::<Real>(2.0) * sin_psi;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let t26 = sin_alpha * y_ddot;
        let t27 = cos_alpha * x_ddot;
        let t28 = alpha_dot * sin_psi;
        let t29 = phi_dot - t28;
        let t30 = t6 * t29;
        let t31 = alpha_dot * alpha_dot;
        let t32 = t0 * cos_phi;
        let t33 = sin_psi * alpha_ddot - phi_ddot;
        let t34 = theta_dot * t32 - t33;
        let t35 = m1 * lit::<Real>(0.08333333333333333);
        let t36 = t0 * phi_dot;
        let t37 = cos_phi * psi_ddot;
        let t38 = sin_phi * t36 - t37;
        let t39 = lit::<Real>(1.0) / t15;
        let t40 = lit::<Real>(1.0) / t16;
        let t41 = t39 + t40;
        let t42 = b * t41;
        let t43 = c * t18;
        let t44 = lit::<Real>(2.0) * phi_dot;
        let t45 = sin_phi * t6;
        let t46 = sin_phi * alpha_ddot;
        let t47 = sin_phi * psi_dot;
        let t48 = phi_dot * phi_dot;
        let t49 = cos_theta * phi_dot;
        let t50 = cos_phi * cos_phi;
        let t51 = psi_dot * psi_dot;
        let t52 = cos_psi * alpha_ddot;
        let t53 = sin_phi * (cos_psi * t36 + sin_psi * phi_ddot - alpha_ddot)
            - cos_phi
                * (alpha_dot * t44 + cos_psi * psi_ddot - sin_psi * (t31 + t48 + t51));
        let t54 = alpha_dot * (sin_phi * (t25 * phi_dot - alpha_dot) - cos_psi * t32)
            - cos_phi * t33 - sin_phi * t48;
        let t55 = cos_phi * (t0 * (phi_dot + t28) - t52)
            + sin_phi * (psi_ddot + t2 * t44);
        let t56 = phi_dot - alpha_dot * t25;
        let t57 = psi_dot * sin_theta;
        let t58 = alpha_dot * lit::<Real>(2.0);
        let t59 = cos_phi * sin_psi;
        let mut tau = zeros::<Real, 7, 1>();
        tau[0] = (sin_phi
            * (cos_psi
                * (alpha_dot
                    * ((t1 - t3) * t4 * lit::<Real>(12.0)
                        - l_p * t5 * l_p * (t1 - t3 - t6)) + t17 * t18 + z_ddot * t19
                    - alpha_ddot * t22) + psi_dot * (t23 * t24 + alpha_dot * t22 * t25)
                + sin_psi * t19 * (t26 + t27))
            + l_p
                * (cos_theta * (t30 - cos_phi * (cos_psi * sin_psi * t31 + psi_ddot))
                    + sin_theta * t34) * l_p * sin_theta
            - t19
                * (h0 * (t33 + t0 * t2)
                    + cos_phi * (sin_alpha * x_ddot - y_ddot * cos_alpha))) * t35;
        tau[1] = -t35
            * (cos_phi
                * (lit::<Real>(6.0)
                    * (lit::<Real>(2.0) * h0 * (h0 * t38 - sin_psi * z_ddot)
                        - sin_psi * t17 * g)
                    - cos_psi
                        * ((sin_psi
                            * (cos_theta * t42 - cos_psi * c * t41 - a * cbeta * t41)
                            + cos_psi * a * sbeta * (t39 - t40)) * t43
                            + alpha_dot * (cos_phi * (t23 * t44 - t23 * t28) - t22 * t45)
                            + t19 * (h0 * t46 - t26 - t27) - t5 * t20 * t46)
                    - l_p * l_p
                        * (sin_theta
                            * (sin_theta * (t44 * (theta_dot + t47) - t37 - t6 * t28)
                                - cos_theta * t34) - t30))
                + t20
                    * (alpha_dot
                        * (sin_theta
                            * (alpha_dot
                                * (cos_psi * lit::<Real>(2.0)
                                    * (sin_theta * sin_psi + sin_phi * t7)
                                    - sin_phi * cos_theta)
                                + t44
                                    * (sin_phi * cos_theta * sin_psi - cos_psi * sin_theta))
                            - t2 * sin_psi) - psi_ddot
                        - sin_phi * (t21 * t48 - theta_ddot)));
        tau[2] = -t35
            * (l_p * l_p
                * (sin_theta
                    * (phi_dot * (t49 + sin_theta * t32)
                        - alpha_dot
                            * (t25 * (t49 + sin_theta * t24)
                                - cos_psi
                                    * (sin_phi * lit::<Real>(2.0)
                                        * (sin_theta * phi_dot - cos_theta * t24)
                                        - alpha_dot
                                            * (sin_phi * sin_theta * t25
                                                - t7 * (t50 - lit::<Real>(2.0)))) - alpha_dot * cos_theta)
                        - cos_theta * t50 * t51) + t28 * (t32 + sin_phi * t2)
                    + sin_phi * psi_ddot - theta_ddot - cos_phi * t52)
                - cos_phi * sin_theta * t42 * t43 * cos_psi * cos_psi);
        tau[3] = m1 * (x_ddot + h0 * (cos_alpha * t53 - sin_alpha * t54)) + x_ddot * m2;
        tau[4] = m1 * (y_ddot + h0 * (sin_alpha * t53 + cos_alpha * t54)) + y_ddot * m2;
        tau[5] = -(m1
            * (h0
                * (sin_psi * t38
                    - cos_psi * (cos_phi * (t48 + t51) + sin_phi * phi_ddot)) - g
                - z_ddot) - m2 * (g + z_ddot));
        tau[6] = -lit::<Real>(0.08333333333333333)
            * (m1
                * (l_p * l_p
                    * (sin_theta
                        * (cos_psi
                            * (cos_phi
                                * (sin_theta * t55
                                    - cos_theta
                                        * (psi_dot * (psi_dot - t45) + cos_phi * t2 * t6
                                            - phi_dot * t56))
                                - sin_phi
                                    * (cos_theta
                                        * (psi_dot * t2 * lit::<Real>(4.0) + alpha_ddot * t25
                                            - phi_ddot) + sin_theta * t6 * t56)
                                - lit::<Real>(2.0)
                                    * ((sin_psi * t57 - theta_dot * t7) * t58
                                        - sin_theta * t52))
                            + sin_psi
                                * (t6 * cos_theta * phi_dot + sin_theta * phi_ddot
                                    - cos_phi * (t57 * (t47 - t6) + cos_theta * psi_ddot))
                            + cos_theta * t58 * (t47 - theta_dot)
                            - sin_theta * alpha_ddot)
                        + cos_psi * (t29 * t45 + t0 * t28 - t52 - cos_phi * theta_ddot))
                    + t19
                        * (h0
                            * (cos_psi * (t36 - cos_phi * t55)
                                + sin_psi * (phi_ddot + sin_phi * cos_phi * t51)
                                - alpha_ddot)
                            + cos_alpha * (y_ddot * t59 + sin_phi * x_ddot)
                            - sin_alpha * (x_ddot * t59 - sin_phi * y_ddot)))
                - alpha_ddot * m2 * l_c * l_c);
        tau
    }

    fn inverse_dynamics_derivatives<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 7>,
        qd: &SVector<Real, 7>,
        qdd: &SVector<Real, 7>,
    ) -> (SMatrix<Real, 7, 7>, SMatrix<Real, 7, 7>) {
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
        let l_p = params.l_p;
        let g = params.g;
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
        let t8 = h0 * lit::<Real>(12.0);
        let t9 = sin_phi * t0;
        let t10 = cos_psi * alpha_dot;
        let t11 = cos_phi * t10;
        let t12 = t9 - t11;
        let t13 = h0 * h0;
        let t14 = lit::<Real>(12.0) * t13;
        let t15 = sin_theta * sin_theta;
        let t16 = l_p * l_p * t15;
        let t17 = lit::<Real>(2.0) * alpha_dot;
        let t18 = lit::<Real>(2.0) * cos_psi;
        let t19 = cos_theta * b;
        let t20 = t18 * t19 + c * sin_psi * sin_psi;
        let t21 = b * b;
        let a = (t13 + t21).simd_sqrt();
        let t22 = lit::<Real>(1.0) / a;
        let cbeta = b * t22;
        let t23 = cos_psi * cbeta;
        let sbeta = h0 * t22;
        let t24 = sin_psi * sbeta;
        let t25 = lit::<Real>(2.0) * a;
        let t26 = t21 - a * a;
        let t27 = (c * (t20 - (t23 + t24) * t25) - t26).simd_sqrt();
        let t28 = (c * (t20 - t25 * (t23 - t24)) - t26).simd_sqrt();
        let t29 = t27 + t28;
        let t30 = lit::<Real>(6.0) * g;
        let t31 = t8 * z_ddot;
        let t32 = l_p * l_p;
        let t33 = sin_theta * cos_theta;
        let t34 = t32 * t33;
        let t35 = alpha_ddot * t34;
        let t36 = t31 - t35;
        let t37 = t15 * t32;
        let t38 = t14 - t37;
        let t39 = psi_dot * cos_phi;
        let t40 = t38 * t39;
        let t41 = sin_psi * alpha_dot;
        let t42 = sin_alpha * y_ddot + x_ddot * cos_alpha;
        let t43 = h0 * lit::<Real>(6.0);
        let t44 = m1 * lit::<Real>(0.08333333333333333);
        let t45 = lit::<Real>(2.0) * t4;
        let t46 = t45 - lit::<Real>(1.0);
        let t47 = alpha_dot * cos_phi;
        let t48 = theta_dot * lit::<Real>(2.0);
        let t49 = lit::<Real>(1.0) / t27;
        let t50 = lit::<Real>(1.0) / t28;
        let t51 = t49 + t50;
        let t52 = t19 * t51;
        let t53 = cos_psi * c;
        let t54 = a * cbeta;
        let t55 = t51 * t54;
        let t56 = t30 * (t27 + t28 + t53 * (t52 - t51 * t53 - t55));
        let t57 = sin_phi * psi_dot;
        let t58 = t57 - t11;
        let t59 = t14 * t58 - t16 * (t58 - theta_dot);
        let t60 = t42 * t43;
        let t61 = alpha_dot * t34;
        let t62 = psi_dot * t61;
        let t63 = t49 - t50;
        let t64 = g * t63;
        let t65 = a * sbeta;
        let t66 = t53 * t65;
        let t67 = cos_psi * alpha_ddot;
        let t68 = t12 - t48;
        let t69 = t48 * phi_dot;
        let t70 = t41 * t68 + t69;
        let t71 = theta_dot * cos_phi;
        let t72 = t0 * t71;
        let t73 = sin_psi * alpha_ddot - phi_ddot;
        let t74 = sin_phi * cos_psi;
        let t75 = psi_ddot * cos_phi;
        let t76 = alpha_ddot * t74 + t75;
        let t77 = lit::<Real>(2.0) * cos_theta;
        let t78 = sin_phi * sin_theta;
        let t79 = c * b;
        let t80 = t30 * t79;
        let t81 = t4 * t80;
        let t82 = t51 * t78 * t81;
        let t83 = sin_phi * sin_psi;
        let t84 = h0 * m1;
        let t85 = sin_theta * phi_dot;
        let t86 = t48 * t85;
        let t87 = lit::<Real>(2.0) * phi_dot;
        let t88 = t10 * t87;
        let t89 = psi_ddot + t88;
        let t90 = sin_theta * t89;
        let t91 = theta_dot * cos_theta;
        let t92 = lit::<Real>(2.0) * cos_phi;
        let t93 = cos_theta * phi_ddot;
        let t94 = lit::<Real>(1.0) - t15;
        let t95 = t0 * phi_dot;
        let t96 = sin_psi * phi_dot;
        let t97 = cos_psi * cos_phi;
        let t98 = lit::<Real>(1.0) - t45;
        let t99 = alpha_dot * t98;
        let t100 = phi_dot * phi_dot;
        let t101 = cos_theta * t48;
        let t102 = sin_theta * alpha_ddot;
        let t103 = alpha_dot * t101 + t102;
        let t104 = cos_phi * theta_ddot;
        let t105 = cos_phi * cos_phi;
        let t106 = lit::<Real>(2.0) * t105;
        let t107 = lit::<Real>(1.0) - t106;
        let t108 = t106 - lit::<Real>(1.0);
        let t109 = sin_phi * sin_phi;
        let t110 = lit::<Real>(1.0) - t109;
        let t111 = h0 * t8;
        let t112 = t110 * t111 + t37 * t109;
        let t113 = cos_psi * t18;
        let t114 = lit::<Real>(1.0) + t109;
        let t115 = sin_psi * lit::<Real>(4.0);
        let t116 = t49 * t49 * t49;
        let t117 = t50 * t50 * t50;
        let t118 = t116 + t117;
        let t119 = cbeta * t118;
        let t120 = t116 - t117;
        let t121 = sbeta * sbeta;
        let t122 = cos_theta * cos_theta;
        let t123 = b * t118;
        let t124 = cos_psi * t51;
        let t125 = t39 + sin_phi * t10;
        let t126 = sin_phi * cos_theta;
        let t127 = sin_theta * sin_psi + cos_theta * t74;
        let t128 = lit::<Real>(2.0) * sin_psi;
        let t129 = t51 * t128;
        let t130 = t53
            * (sin_psi * (t19 * t118 - t53 * t118 - a * t119) + cos_psi * t65 * t120);
        let t131 = t85 - cos_theta * t39;
        let t132 = cos_theta * cos_phi;
        let t133 = sin_theta * lit::<Real>(2.0);
        let t134 = sin_psi * cos_phi;
        let t135 = cos_theta * t32;
        let t136 = phi_dot - sin_psi * t17;
        let t137 = sin_psi * t131;
        let t138 = sin_theta * alpha_dot;
        let t139 = sin_phi * alpha_dot;
        let t140 = lit::<Real>(1.0) - lit::<Real>(2.0) * t15;
        let t141 = phi_dot * t140;
        let t142 = t33 * lit::<Real>(4.0);
        let t143 = t2 + t3 + t100;
        let t144 = t17 * phi_dot + cos_psi * psi_ddot - sin_psi * t143;
        let t145 = cos_psi * t95 + sin_psi * phi_ddot - alpha_ddot;
        let t146 = sin_phi * t144 + cos_phi * t145;
        let t147 = sin_psi * t87 - alpha_dot;
        let t148 = alpha_dot * (cos_phi * t147 + t0 * t74) + sin_phi * t73
            - cos_phi * t100;
        let t149 = sin_phi * t95 - t75;
        let t150 = sin_phi * phi_ddot;
        let t151 = sin_psi * t149 - cos_psi * (cos_phi * t143 + t150);
        let t152 = phi_dot * t74 + sin_psi * t39;
        let t153 = t17 * t152 - alpha_ddot * t97;
        let t154 = sin_phi * t145 - cos_phi * t144;
        let t155 = alpha_dot * (sin_phi * t147 - t0 * t97) - cos_phi * t73
            - sin_phi * t100;
        let t156 = t3 + t100;
        let t157 = sin_phi * psi_ddot;
        let t158 = t41 + phi_dot;
        let t159 = t0 * t158 - t67;
        let t160 = t57 - theta_dot;
        let t161 = sin_psi * t160;
        let t162 = t10 * lit::<Real>(4.0);
        let t163 = sin_phi * theta_dot;
        let t164 = phi_ddot - alpha_ddot * t128;
        let t165 = phi_dot * t136;
        let t166 = phi_dot - t41;
        let t167 = cos_phi * t166;
        let t168 = sin_phi * t48;
        let t169 = psi_dot - t168;
        let t170 = phi_dot * t97;
        let t171 = lit::<Real>(2.0) - t105;
        let t172 = t9 - theta_dot * t171;
        let t173 = sin_phi * phi_dot;
        let t174 = t17 * t173 - cos_phi * alpha_ddot;
        let t175 = psi_dot - t163;
        let t176 = sin_theta * (psi_dot * t171 - t168) + phi_dot * t132;
        let t177 = psi_dot * t74;
        let t178 = psi_dot * t169 + t11 * t48 - t165;
        let t179 = psi_dot * t162 - t164;
        let t180 = sin_theta * psi_dot;
        let t181 = t96 - alpha_dot;
        let t182 = m1 * lit::<Real>(0.16666666666666666);
        let t183 = theta_dot * t34;
        let t184 = cos_theta * sin_psi - sin_theta * t74;
        let t185 = cos_theta * phi_dot;
        let t186 = sin_theta * t39;
        let t187 = t185 + t186 - alpha_dot * t184;
        let t188 = t32 * t182;
        let t189 = t187 * t188;
        let t190 = sin_theta * t189;
        let t191 = cos_theta
            * (t137
                + cos_psi
                    * (sin_phi * (t185 + t186)
                        - alpha_dot
                            * (sin_theta * cos_psi * (t105 - lit::<Real>(2.0))
                                + t77 * t83)) - t138);
        let t192 = t177 + cos_phi * t181;
        let t193 = sin_phi * t166;
        let t194 = lit::<Real>(2.0) * t84;
        let t195 = cos_psi * t39;
        let t196 = sin_phi * t181 - t195;
        let mut dtau_dq = zeros::<Real, 7, 7>();
        dtau_dq[(0, 0)] = -((sin_phi
            * (theta_dot * t1 - cos_theta * (cos_psi * sin_psi * t2 + psi_ddot))
            - sin_theta * t5) * t6 + (t5 * h0 - sin_phi * t7) * t8
            - cos_phi
                * (cos_psi
                    * ((t12 * t14 - (t12 - theta_dot) * t16) * t17 + t29 * t30 + t36)
                    + lit::<Real>(2.0)
                        * (psi_dot * (t40 + t34 * t41) + sin_psi * t42 * t43))) * t44;
        dtau_dq[(0, 1)] = t44
            * (alpha_dot
                * (psi_dot * sin_psi * t13 * lit::<Real>(24.0)
                    - l_p * t33 * l_p * (t46 * t47 + cos_psi * t48))
                - sin_phi
                    * (sin_psi * (t36 + t56 + t17 * t59)
                        - t18 * (t60 + t62 - lit::<Real>(3.0) * t64 * t66))
                - (t14 + t37) * t67);
        dtau_dq[(0, 2)] = -t44
            * (l_p * l_p
                * (t70 - t76
                    - (sin_theta * (t72 - sin_phi * (t10 * t68 + t3 * cos_phi) - t73)
                        + cos_theta * (t70 - t76)) * t77) + t82);
        dtau_dq[(0, 6)] = -(sin_alpha * (x_ddot * t83 + y_ddot * cos_phi)
            - cos_alpha * (y_ddot * t83 - x_ddot * cos_phi)) * t84;
        dtau_dq[(1, 0)] = t44
            * (sin_phi
                * (l_p * l_p * (t69 - sin_theta * (t86 - (t90 + t0 * t91) * t92 - t93))
                    - sin_psi
                        * (t31 + t35 + t56
                            + t17
                                * (l_p * l_p * (theta_dot * t94 + t11 * t15) - t11 * t14))
                    - lit::<Real>(6.0)
                        * (cos_psi
                            * (lit::<Real>(2.0) * h0
                                * (h0 * t47 * phi_dot * lit::<Real>(4.0) - t42) + t64 * t66)
                            + psi_ddot * cos_phi * t13 * lit::<Real>(4.0)))
                + l_p * l_p
                    * (sin_theta
                        * (cos_phi
                            * (sin_theta * t92 * (t95 - t67)
                                - cos_theta
                                    * (alpha_dot * (lit::<Real>(2.0) * (t96 + t48 * t97) - t99)
                                        - t100)) + cos_psi * t103 - sin_theta * t95) - t104)
                + t14 * (t95 * t107 + t67 * t108));
        dtau_dq[(1, 1)] = -t44
            * (alpha_dot
                * (t87 * (sin_psi * t112 + t34 * t74)
                    - alpha_dot
                        * (t14 * (lit::<Real>(1.0) - t109 - t110 * t113)
                            - l_p * l_p
                                * (lit::<Real>(1.0) - t45
                                    - sin_theta
                                        * (sin_theta * (lit::<Real>(1.0) + t109 - t113 * t114)
                                            + cos_theta * t74 * t115))))
                - cos_phi
                    * (t30
                        * (cos_psi * t29
                            - c
                                * (cos_psi
                                    * (c
                                        * (t49 + t50
                                            + sin_psi
                                                * (sin_psi
                                                    * (c
                                                        * (c * (sin_psi * sin_psi * t118 - t116 - t117)
                                                            + lit::<Real>(2.0)
                                                                * (cos_psi * t19 * t118
                                                                    - a * (cos_psi * t119 + t24 * t120)))
                                                        + a
                                                            * (lit::<Real>(2.0) * t19 * t119
                                                                - a * (cbeta * t119 - t118 * t121)) - b * t122 * t123
                                                        - t51 * lit::<Real>(4.0))
                                                    - lit::<Real>(2.0) * t65
                                                        * (cos_psi * (t19 * t120 - t54 * t120) - c * t120))
                                            - a * t121 * a * t118)
                                        - lit::<Real>(3.0)
                                            * (t19 * t124 - a * (cbeta * t124 + t24 * t63)))
                                    + lit::<Real>(2.0) * (t52 - t55)))
                        + sin_psi
                            * (t32 * t78 * t103 - t8 * (sin_phi * h0 * alpha_ddot - t42))
                        + cos_psi * (t31 + l_p * t103 * cos_theta * l_p)));
        dtau_dq[(1, 2)] = t44
            * (l_p * l_p
                * (t77
                    * (cos_phi
                        * (sin_theta
                            * (t87 * (theta_dot + t58) - t76 - t41 * (t48 - t11))
                            - cos_theta * (t48 * t125 - t73)) + t100 * t126
                        - alpha_dot
                            * (alpha_dot * (t18 * t127 - t126)
                                + t87 * (cos_theta * t83 - sin_theta * cos_psi)))
                    + sin_phi
                        * (alpha_dot * (lit::<Real>(2.0) * (t96 + theta_dot * t97) - t99)
                            - t100) + cos_phi * (t72 - t73))
                - sin_theta * t80 * t97 * (t129 - t130));
        dtau_dq[(1, 6)] = t7 * t84 * t97;
        dtau_dq[(2, 0)] = t44
            * (l_p * l_p
                * (sin_phi * (t1 * t131 - t67) - t75
                    - alpha_dot
                        * (cos_psi
                            * (cos_phi
                                * (t41 + (t85 - alpha_dot * t127 - t0 * t132) * t133)
                                + t0 * t33) - t0 * t83 * t94)) - t82);
        dtau_dq[(2, 1)] = t44
            * (t18
                * (sin_theta
                    * (cos_phi
                        * (g * lit::<Real>(3.0) * t79 * (t130 - t129) + t2 * t134 * t135)
                        + alpha_dot * t135 * t136)
                    - alpha_dot * t32
                        * (t39 * t122
                            - sin_phi * t10
                                * (lit::<Real>(1.0) - lit::<Real>(2.0) * t122)))
                + t32 * ((alpha_dot + t133 * (t137 - t138)) * t139 - alpha_ddot * t134));
        dtau_dq[(2, 2)] = -t44
            * (l_p * l_p
                * (phi_dot * (t141 + t39 * t142)
                    - alpha_dot
                        * (t128 * (t141 + t0 * cos_phi * t33)
                            - cos_psi
                                * (sin_phi * lit::<Real>(2.0) * (t33 * t87 - t39 * t140)
                                    - alpha_dot
                                        * (cos_psi
                                            * (lit::<Real>(2.0) * t140 - cos_phi * cos_phi * t140)
                                            + t83 * t142)) - alpha_dot * t140) - t3 * t105 * t140)
                - cos_phi * t81 * (cos_theta * t51 + t15 * t53 * t123));
        dtau_dq[(3, 0)] = t84 * (cos_alpha * t146 - sin_alpha * t148);
        dtau_dq[(3, 1)] = -t84 * (cos_alpha * t151 + sin_alpha * t153);
        dtau_dq[(3, 6)] = -t84 * (sin_alpha * t154 + cos_alpha * t155);
        dtau_dq[(4, 0)] = t84 * (sin_alpha * t146 + cos_alpha * t148);
        dtau_dq[(4, 1)] = -t84 * (sin_alpha * t151 - cos_alpha * t153);
        dtau_dq[(4, 6)] = t84 * (cos_alpha * t154 - sin_alpha * t155);
        dtau_dq[(5, 0)] = -t84
            * (cos_psi * (sin_phi * t156 - cos_phi * phi_ddot)
                + sin_psi * (cos_phi * t95 + t157));
        dtau_dq[(5, 1)] = -t84 * (sin_psi * (t150 + cos_phi * t156) + cos_psi * t149);
        dtau_dq[(6, 0)] = -t44
            * (cos_psi
                * (t14 * (psi_ddot + t88 + t92 * (sin_phi * t159 - cos_phi * t89))
                    - l_p * l_p
                        * (sin_theta
                            * (t90
                                + cos_phi
                                    * (t133
                                        * (phi_dot * (theta_dot + t9 - t10 * t92) + t17 * t161
                                            - t76)
                                        - cos_theta
                                            * (psi_dot * lit::<Real>(4.0) * (t71 - t10) + t162 * t163
                                                + t164))
                                - cos_theta * (sin_phi * (t3 - t165) - theta_dot * t0))
                            - t48 * t167 - sin_phi * theta_ddot)) + t92 * (t60 + t62)
                - sin_psi
                    * (psi_dot
                        * (psi_dot * (t107 * t111 + t37 * t108) + sin_phi * t37 * t48)
                        - sin_phi * (t7 * t8 + psi_ddot * t34)));
        dtau_dq[(6, 1)] = t44
            * (l_p * l_p
                * (sin_theta
                    * (sin_psi
                        * (cos_phi
                            * (psi_dot * (t85 * t92 - cos_theta * t169)
                                + cos_theta * t100 + psi_ddot * t78)
                            - sin_phi * (t86 - t93))
                        - cos_psi
                            * (cos_theta
                                * (t69 - t75
                                    - alpha_dot * lit::<Real>(4.0) * (t170 - sin_psi * t172)
                                    - alpha_ddot * t74 * lit::<Real>(4.0))
                                - sin_theta
                                    * (cos_phi
                                        * (psi_dot * (t57 - t48 - t11 * lit::<Real>(4.0))
                                            + t128 * t174) + t10 * t175 * lit::<Real>(8.0)
                                        + alpha_ddot * t115 - phi_ddot))
                        - lit::<Real>(2.0) * (alpha_dot * t176 + alpha_ddot * t126))
                    + t17 * (psi_dot * t98 + t46 * t163)
                    + sin_psi * (t48 * t173 - t104 - t18 * alpha_ddot))
                + t8
                    * (h0
                        * (sin_psi * t95
                            - cos_phi
                                * (psi_dot * (t177 + t92 * (t96 + t99))
                                    + sin_psi * (t157 + t18 * t174)) - cos_psi * phi_ddot)
                        + t7 * t97));
        dtau_dq[(6, 2)] = -t32 * t44
            * (cos_psi
                * (t77
                    * (cos_phi
                        * (sin_theta * (cos_phi * t159 + sin_phi * t89)
                            - cos_theta * t178)
                        - sin_phi * (cos_theta * t179 + sin_theta * t48 * t136)
                        - lit::<Real>(2.0)
                            * (t17 * (sin_psi * t180 - cos_psi * t91) - sin_theta * t67))
                    + cos_phi * t178 + sin_phi * t179 - theta_dot * t162)
                + t77
                    * (sin_psi
                        * (phi_dot * t101 + sin_theta * phi_ddot
                            - cos_phi * (t180 * (t57 - t48) + cos_theta * psi_ddot))
                        + cos_theta * t17 * t160 - t102) + psi_ddot * t134 - t48 * t181
                - t0 * t139);
        dtau_dq[(6, 6)] = t84
            * (sin_alpha * (y_ddot * t134 + sin_phi * x_ddot)
                + cos_alpha * (x_ddot * t134 - sin_phi * y_ddot));
        let mut dtau_dqd = zeros::<Real, 7, 7>();
        dtau_dqd[(0, 0)] = t182 * t183;
        dtau_dqd[(0, 1)] = t182
            * (sin_phi * (t40 + alpha_dot * (t6 * t184 + t14 * t74)) + t37 * t71
                - t10 * t14);
        dtau_dqd[(0, 2)] = t190;
        dtau_dqd[(0, 6)] = -t182
            * (cos_psi * (psi_dot * t14 + t61 * t134 - sin_phi * t59) - t34 * t161);
        dtau_dqd[(1, 0)] = t182
            * (l_p * l_p * (sin_theta * (sin_phi * t187 + sin_theta * t71) - t71)
                - t14 * (sin_phi * t39 - t10 * t110));
        dtau_dqd[(1, 1)] = -cos_phi * t182 * (t38 * t173 + t34 * t71);
        dtau_dqd[(1, 2)] = -t132 * t189;
        dtau_dqd[(1, 6)] = t182
            * (cos_psi
                * (phi_dot * t112
                    - alpha_dot
                        * (sin_psi
                            * (t14 * t110
                                - l_p * l_p
                                    * (lit::<Real>(1.0) - sin_theta * sin_theta * t114))
                            + lit::<Real>(2.0) * t34 * t74) - sin_phi * t34 * t71)
                - t135
                    * (sin_psi * (phi_dot * t78 - cos_theta * t71) - alpha_dot * t78));
        dtau_dqd[(2, 0)] = -t190;
        dtau_dqd[(2, 1)] = -cos_phi * t188 * (phi_dot - cos_theta * t187);
        dtau_dqd[(2, 6)] = t188 * (t191 - t74 * t166);
        dtau_dqd[(3, 0)] = (cos_alpha * t192 + sin_alpha * t193) * t194;
        dtau_dqd[(3, 1)] = t194 * (cos_alpha * t152 + sin_alpha * t11);
        dtau_dqd[(3, 6)] = -t194 * (sin_alpha * t196 + cos_alpha * t167);
        dtau_dqd[(4, 0)] = t194 * (sin_alpha * t192 - cos_alpha * t193);
        dtau_dqd[(4, 1)] = t194 * (sin_alpha * t152 - cos_alpha * t11);
        dtau_dqd[(4, 6)] = -t194 * (sin_alpha * t167 - cos_alpha * t196);
        dtau_dqd[(5, 0)] = t194 * (t170 - psi_dot * t83);
        dtau_dqd[(5, 1)] = -t194 * (phi_dot * t83 - t195);
        dtau_dqd[(6, 0)] = -t182
            * (cos_psi
                * (l_p * l_p * (t163 + sin_theta * (cos_phi * t187 - theta_dot * t78))
                    + sin_phi * t14 * t58) + sin_psi * t183);
        dtau_dqd[(6, 1)] = -t182
            * (l_p * l_p
                * (sin_theta
                    * (cos_psi
                        * (cos_phi * (sin_theta * cos_phi * t158 - cos_theta * t175)
                            - t17 * t127) + cos_theta * t139 - sin_theta * t134 * t160)
                    + sin_psi * t10)
                + t14 * (cos_psi * (phi_dot * t109 - t41 * t105) + t39 * t83));
        dtau_dqd[(6, 2)] = -t188 * (t191 + sin_psi * t125);
        dtau_dqd[(6, 6)] = t182
            * (l_p * l_p
                * (cos_psi
                    * (sin_theta
                        * (sin_psi * t176
                            - cos_psi * (cos_phi * phi_dot * t78 - cos_theta * t172))
                        - sin_psi * t175) - t33 * t160) + t14 * t97 * t152);
        (dtau_dq, dtau_dqd)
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
    ) -> Result<(SMatrix<Real, 7, 7>, SMatrix<Real, 7, 7>), ModelError> {
        if u.len() != 4 {
            return Err(ModelError::WrongLength {
                what: "u",
                expected: 4,
                found: u.len(),
            });
        }
        let dforces_dq = zeros::<Real, 7, 7>();
        let dforces_dqd = zeros::<Real, 7, 7>();
        Ok((dforces_dq, dforces_dqd))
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
        let m2 = params.m2;
        let l_p = params.l_p;
        let l_c = params.l_c;
        let g = params.g;
        let t0 = h0 * h0;
        let t1 = t0 * lit::<Real>(12.0);
        let t2 = l_p * l_p;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t3 = sin_theta * sin_theta;
        let t4 = t2 * t3;
        let t5 = t1 + t4;
        let t6 = m1 * lit::<Real>(0.08333333333333333);
        let t7 = sin_theta * cos_theta;
        let t8 = t2 * t7;
        let (sin_phi, cos_phi) = phi.simd_sin_cos();
        let t9 = t6 * cos_phi;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_psi, cos_psi) = psi.simd_sin_cos();
        let t10 = sin_psi * sin_phi;
        let t11 = h0 * m1;
        let t12 = sin_phi * cos_psi;
        let t13 = sin_theta * sin_psi;
        let t14 = t13 + cos_theta * t12;
        let t15 = l_p * l_p * sin_theta;
        let t16 = cos_phi * cos_phi;
        let t17 = t2 * t6;
        let t18 = cos_phi * cos_psi;
        let t19 = t11 * t18;
        let t20 = cos_phi * sin_psi;
        let t21 = cos_theta * sin_psi - sin_theta * t12;
        let t22 = t15 * t21 + t1 * t12;
        let t23 = m1 + m2;
        let t24 = sin_alpha * t20 - cos_alpha * sin_phi;
        let t25 = sin_alpha * sin_phi + cos_alpha * t20;
        let t26 = t16 - lit::<Real>(2.0);
        let t27 = sin_theta * t26;
        let t28 = cos_psi * cos_psi;
        let t29 = t1 - t4;
        let t30 = sin_phi * psi_dot;
        let t31 = lit::<Real>(2.0) * theta_dot;
        let t32 = cos_phi * psi_dot;
        let t33 = t0 * psi_dot;
        let t34 = t8 * alpha_dot;
        let t35 = t20 * t34;
        let t36 = lit::<Real>(2.0) * psi_dot;
        let t37 = sin_phi * t36;
        let t38 = t18 * alpha_dot;
        let t39 = t37 - t38;
        let t40 = t1 * t39;
        let t41 = t39 - t31;
        let t42 = l_p * l_p * t3;
        let t43 = t30 - theta_dot;
        let t44 = sin_psi * lit::<Real>(2.0);
        let t45 = t30 - t38;
        let t46 = lit::<Real>(2.0) * phi_dot;
        let t47 = alpha_dot * alpha_dot;
        let t48 = sin_psi * t47;
        let t49 = cos_theta * phi_dot;
        let t50 = sin_theta * cos_phi;
        let t51 = t49 + t36 * t50;
        let t52 = phi_dot * t44 - alpha_dot;
        let t53 = sin_phi * phi_dot;
        let t54 = cos_phi * theta_dot;
        let t55 = sin_theta * t53 - cos_theta * t54;
        let t56 = cos_psi * lit::<Real>(2.0);
        let t57 = cos_psi * alpha_dot;
        let t58 = cos_theta * theta_dot;
        let t59 = cos_psi * t48;
        let t60 = sin_psi * alpha_dot;
        let t61 = phi_dot - t60;
        let t62 = cos_phi * t61;
        let t63 = t31 * t62;
        let t64 = psi_dot * t50;
        let t65 = t49 + t64;
        let t66 = sin_theta * phi_dot;
        let t67 = t66 - cos_theta * t32;
        let t68 = sin_phi * lit::<Real>(2.0);
        let t69 = sin_theta * lit::<Real>(2.0);
        let t70 = psi_dot * psi_dot;
        let t71 = t16 * t70;
        let t72 = t12 * alpha_dot;
        let t73 = sin_psi * phi_dot;
        let t74 = lit::<Real>(2.0) * alpha_dot;
        let t75 = t12 * t36;
        let t76 = cos_phi * (t73 - t74) + t75;
        let t77 = phi_dot - sin_psi * t74;
        let t78 = sin_phi * t77;
        let t79 = t18 * t36;
        let t80 = t20 * t70;
        let t81 = t18 * phi_dot;
        let t82 = sin_phi * t31;
        let t83 = psi_dot - t82;
        let t84 = psi_dot * (t46 * t50 - cos_theta * t83);
        let t85 = phi_dot * phi_dot;
        let t86 = cos_theta * t85;
        let t87 = lit::<Real>(2.0) - t16;
        let t88 = cos_theta * cos_phi;
        let t89 = sin_theta * (psi_dot * t87 - t82) + phi_dot * t88;
        let t90 = t37 - theta_dot * t87;
        let t91 = sin_psi * t89 - cos_psi * (t50 * t53 - cos_theta * t90);
        let t92 = sin_theta * t31;
        let t93 = t73 - alpha_dot;
        let t94 = cos_theta * t31;
        let t95 = sin_theta * (t30 - t31);
        let t96 = cos_theta * sin_phi;
        let t97 = sin_phi * t61;
        let t98 = sin_phi * sin_phi;
        let t99 = phi_dot * t98 - t16 * t60;
        let t100 = t20 * t30;
        let t101 = cos_theta * b;
        let t102 = t56 * t101 + c * sin_psi * sin_psi;
        let t103 = b * b;
        let a = (t0 + t103).simd_sqrt();
        let t104 = lit::<Real>(1.0) / a;
        let cbeta = b * t104;
        let t105 = cos_psi * cbeta;
        let sbeta = h0 * t104;
        let t106 = sin_psi * sbeta;
        let t107 = lit::<Real>(2.0) * a;
        let t108 = t103 - a * a;
        let t109 = (c * (t102 - (t105 + t106) * t107) - t108).simd_sqrt();
        let t110 = (c * (t102 - t107 * (t105 - t106)) - t108).simd_sqrt();
        let t111 = t109 + t110;
        let t112 = lit::<Real>(0.5) * m1 * g;
        let t113 = lit::<Real>(1.0) / t109;
        let t114 = lit::<Real>(1.0) / t110;
        let t115 = t113 + t114;
        let t116 = t101 * t115;
        let t117 = cos_psi * c;
        let t118 = a * cbeta;
        let t119 = t115 * t118;
        let t120 = t116 - t115 * t117 - t119;
        let t121 = t113 - t114;
        let t122 = a * sbeta;
        let t123 = t121 * t122;
        let t124 = c * b;
        let t125 = t28 * t124;
        let t126 = t115 * t125;
        let t127 = sin_theta * t36;
        let t128 = t70 - t28 * t47;
        let t129 = h0 * lit::<Real>(12.0);
        let t130 = g * lit::<Real>(6.0);
        let t131 = t29 * t32;
        let t132 = h0 * lit::<Real>(6.0);
        let t133 = lit::<Real>(2.0) * t28;
        let t134 = t133 - lit::<Real>(1.0);
        let t135 = t130 * (t109 + t110 + t117 * t120);
        let t136 = t1 * t45 - t42 * (t45 - theta_dot);
        let t137 = psi_dot * t34;
        let t138 = g * lit::<Real>(3.0);
        let t139 = t117 * t123;
        let t140 = t31 * phi_dot;
        let t141 = t41 * t60 + t140;
        let t142 = t36 * t54;
        let t143 = cos_theta * lit::<Real>(2.0);
        let t144 = sin_theta * sin_phi;
        let t145 = t126 * t130 * t144;
        let t146 = phi_dot * t92;
        let t147 = cos_psi * phi_dot * t74;
        let t148 = cos_phi * lit::<Real>(2.0);
        let t149 = lit::<Real>(1.0) - t3;
        let t150 = alpha_dot * lit::<Real>(4.0);
        let t151 = phi_dot * t36;
        let t152 = lit::<Real>(1.0) - t133;
        let t153 = alpha_dot * t152;
        let t154 = t16 * lit::<Real>(2.0);
        let t155 = lit::<Real>(1.0) - t154;
        let t156 = t154 - lit::<Real>(1.0);
        let t157 = lit::<Real>(1.0) - t98;
        let t158 = h0 * t129;
        let t159 = t157 * t158 + t4 * t98;
        let t160 = cos_psi * t56;
        let t161 = lit::<Real>(1.0) + t98;
        let t162 = sin_psi * lit::<Real>(4.0);
        let t163 = t113 * t113 * t113;
        let t164 = t114 * t114 * t114;
        let t165 = t163 + t164;
        let t166 = cbeta * t165;
        let t167 = t163 - t164;
        let t168 = sbeta * sbeta;
        let t169 = cos_theta * cos_theta;
        let t170 = b * t165;
        let t171 = cos_psi * t115;
        let t172 = t32 + t72;
        let t173 = t44 * t115;
        let t174 = t117
            * (sin_psi * (t101 * t165 - t117 * t165 - a * t166) + cos_psi * t122 * t167);
        let t175 = t2 * cos_theta;
        let t176 = sin_psi * t67;
        let t177 = sin_theta * alpha_dot;
        let t178 = sin_phi * alpha_dot;
        let t179 = lit::<Real>(1.0) - t3 * lit::<Real>(2.0);
        let t180 = phi_dot * t179;
        let t181 = t7 * lit::<Real>(4.0);
        let t182 = t47 + t70 + t85;
        let t183 = t12 * phi_dot + t20 * psi_dot;
        let t184 = t70 + t85;
        let t185 = phi_dot + t60;
        let t186 = sin_psi * t43;
        let t187 = psi_dot * lit::<Real>(4.0);
        let t188 = phi_dot * t77;
        let t189 = sin_phi * theta_dot;
        let t190 = psi_dot - t189;
        let t191 = t12 * psi_dot;
        let t192 = psi_dot * t83 + t31 * t38 - t188;
        let t193 = m1 * lit::<Real>(0.16666666666666666);
        let t194 = t8 * theta_dot;
        let t195 = t49 + t64 - t21 * alpha_dot;
        let t196 = t2 * t193;
        let t197 = t195 * t196;
        let t198 = sin_theta * t197;
        let t199 = cos_theta
            * (t176
                + cos_psi * (sin_phi * t65 - alpha_dot * (cos_psi * t27 + t10 * t143))
                - t177);
        let t200 = t191 + cos_phi * t93;
        let t201 = t11 * lit::<Real>(2.0);
        let t202 = t18 * psi_dot;
        let t203 = sin_phi * t93 - t202;
        let mut mass = zeros::<Real, 7, 7>();
        mass[(0, 0)] = t5 * t6;
        mass[(0, 1)] = -t8 * t9;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 3)] = -(cos_phi * sin_alpha - cos_alpha * t10) * t11;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = t11 * (sin_alpha * t10 + cos_phi * cos_alpha);
        mass[(4, 0)] = mass[(0, 4)];
        mass[(0, 5)] = t11 * t12;
        mass[(5, 0)] = mass[(0, 5)];
        mass[(0, 6)] = -t6 * (t14 * t15 + t1 * sin_psi);
        mass[(6, 0)] = mass[(0, 6)];
        mass[(1, 1)] = t6 * (l_p * l_p * (lit::<Real>(1.0) - t3 * t16) + t1 * t16);
        mass[(1, 2)] = -sin_phi * t17;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -cos_alpha * t19;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = -sin_alpha * t19;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(1, 5)] = t11 * t20;
        mass[(5, 1)] = mass[(1, 5)];
        mass[(1, 6)] = t9 * t22;
        mass[(6, 1)] = mass[(1, 6)];
        mass[(2, 2)] = t17;
        mass[(2, 6)] = t17 * t18;
        mass[(6, 2)] = mass[(2, 6)];
        mass[(3, 3)] = t23;
        mass[(3, 6)] = t11 * t24;
        mass[(6, 3)] = mass[(3, 6)];
        mass[(4, 4)] = t23;
        mass[(4, 6)] = -t11 * t25;
        mass[(6, 4)] = mass[(4, 6)];
        mass[(5, 5)] = t23;
        mass[(6, 6)] = lit::<Real>(0.08333333333333333)
            * (m1
                * (l_p * l_p
                    * (t3
                        + cos_psi
                            * (cos_psi * (lit::<Real>(1.0) + sin_theta * t27)
                                + t7 * t10 * lit::<Real>(2.0)))
                    + t1 * (lit::<Real>(1.0) - t16 * t28)) + m2 * l_c * l_c);
        let mut coriolis_force = zeros::<Real, 7, 1>();
        coriolis_force[0] = t6
            * ((t29 * t30 + t4 * t31) * t32 + t8 * t31 * phi_dot
                - alpha_dot
                    * (cos_psi
                        * (lit::<Real>(24.0) * t33 + t35 - sin_phi * (t40 - t41 * t42))
                        - t8 * t43 * t44));
        coriolis_force[1] = -t6
            * (t1 * cos_phi * (t45 * t46 + t18 * t48)
                - l_p * l_p
                    * (sin_theta
                        * (phi_dot * (sin_phi * t51 + t31 * t50)
                            - alpha_dot
                                * (sin_phi
                                    * (cos_theta * t52
                                        - cos_psi
                                            * (lit::<Real>(2.0) * t55
                                                - alpha_dot * (sin_theta * t10 + cos_theta * t56)))
                                    + t13 * (cos_phi * t31 + t57)) - t16 * t36 * t58) + t59
                        - t63));
        coriolis_force[2] = -t17
            * (sin_theta
                * (phi_dot * t51
                    - alpha_dot
                        * (t44 * t65
                            - cos_psi
                                * (t67 * t68
                                    - alpha_dot * (t10 * t69 - cos_theta * cos_psi * t26))
                            - cos_theta * alpha_dot) - cos_theta * t71)
                + t60 * (cos_phi * t36 + t72));
        coriolis_force[3] = t11
            * (phi_dot * (cos_alpha * t76 + sin_alpha * t78)
                + alpha_dot * (t25 * alpha_dot + sin_alpha * t79) + cos_alpha * t80);
        coriolis_force[4] = t11
            * (phi_dot * (sin_alpha * t76 - cos_alpha * t78) + sin_alpha * t80
                - alpha_dot * (cos_alpha * t79 - t24 * alpha_dot));
        coriolis_force[5] = t11 * (phi_dot * (t81 - t10 * t36) + t18 * t70);
        coriolis_force[6] = -t6
            * (l_p * l_p
                * (sin_theta
                    * (cos_psi * (cos_phi * (t84 + t86) - t74 * t91 - t53 * t92)
                        + t93 * t94 - psi_dot * (t20 * t95 - t74 * t96))
                    + t56 * (theta_dot * t97 + psi_dot * t60))
                + t1 * (psi_dot * (t56 * t99 + t100) - cos_phi * t28 * t53 * t74));
        let mut gravity = zeros::<Real, 7, 1>();
        gravity[0] = t12 * t111 * t112;
        gravity[1] = cos_phi * t112
            * (t117 * (sin_psi * t120 + cos_psi * t123) + sin_psi * t111);
        gravity[2] = t50 * t112 * t126;
        gravity[5] = t23 * g;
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
        let t204 = sin_alpha * x_ddot - cos_alpha * y_ddot;
        let t205 = t129 * z_ddot;
        let t206 = t8 * alpha_ddot;
        let t207 = t205 - t206;
        let t208 = sin_alpha * y_ddot + cos_alpha * x_ddot;
        let t209 = t208 * t132;
        let t210 = cos_psi * alpha_ddot;
        let t211 = sin_psi * alpha_ddot - phi_ddot;
        let t212 = cos_phi * psi_ddot;
        let t213 = t12 * alpha_ddot + t212;
        let t214 = psi_ddot + t147;
        let t215 = sin_theta * t214;
        let t216 = cos_theta * phi_ddot;
        let t217 = sin_theta * alpha_ddot;
        let t218 = alpha_dot * t94 + t217;
        let t219 = cos_phi * theta_ddot;
        let t220 = phi_dot * t74 + cos_psi * psi_ddot - sin_psi * t182;
        let t221 = cos_psi * t151 + sin_psi * phi_ddot - alpha_ddot;
        let t222 = sin_phi * t220 + cos_phi * t221;
        let t223 = alpha_dot * (t75 + cos_phi * t52) + sin_phi * t211 - cos_phi * t85;
        let t224 = t36 * t53 - t212;
        let t225 = sin_phi * phi_ddot;
        let t226 = sin_psi * t224 - cos_psi * (cos_phi * t182 + t225);
        let t227 = t74 * t183 - t18 * alpha_ddot;
        let t228 = sin_phi * t221 - cos_phi * t220;
        let t229 = alpha_dot * (sin_phi * t52 - t79) - cos_phi * t211 - sin_phi * t85;
        let t230 = sin_phi * psi_ddot;
        let t231 = t36 * t185 - t210;
        let t232 = phi_ddot - t44 * alpha_ddot;
        let t233 = t53 * t74 - cos_phi * alpha_ddot;
        let t234 = t57 * t187 - t232;
        let mut dtau_dq = zeros::<Real, 7, 7>();
        dtau_dq[(0, 0)] = -t6
            * (t15
                * (sin_phi * (theta_dot * t127 - cos_theta * (t59 + psi_ddot))
                    - sin_theta * t128) + (h0 * t128 - sin_phi * t204) * t129
                - cos_phi
                    * (cos_psi
                        * (t74 * (t40 - t42 * (t39 - theta_dot)) + t111 * t130 + t207)
                        + lit::<Real>(2.0)
                            * (psi_dot * (t131 + t8 * t60) + sin_psi * t208 * t132)));
        dtau_dq[(0, 1)] = t6
            * (alpha_dot
                * (sin_psi * lit::<Real>(24.0) * t33
                    - l_p * t7 * l_p * (cos_phi * alpha_dot * t134 + cos_psi * t31))
                - sin_phi
                    * (sin_psi * (t207 + t135 + t74 * t136)
                        - t56 * (t209 + t137 - t138 * t139)) - t5 * t210);
        dtau_dq[(0, 2)] = -t6
            * (l_p * l_p
                * (t141 - t213
                    - (sin_theta * (t142 - sin_phi * (t41 * t57 + cos_phi * t70) - t211)
                        + cos_theta * (t141 - t213)) * t143) + t145);
        dtau_dq[(0, 6)] = -t11
            * (sin_alpha * (t10 * x_ddot + cos_phi * y_ddot)
                - cos_alpha * (t10 * y_ddot - cos_phi * x_ddot));
        dtau_dq[(1, 0)] = t6
            * (sin_phi
                * (l_p * l_p
                    * (t140 - sin_theta * (t146 - (t215 + t36 * t58) * t148 - t216))
                    - sin_psi
                        * (t205 + t206 + t135
                            + t74
                                * (l_p * l_p * (theta_dot * t149 + t3 * t38) - t1 * t38))
                    - lit::<Real>(6.0)
                        * (cos_psi
                            * (h0 * lit::<Real>(2.0)
                                * (h0 * cos_phi * phi_dot * t150 - t208) + g * t139)
                            + t0 * cos_phi * psi_ddot * lit::<Real>(4.0)))
                + l_p * l_p
                    * (sin_theta
                        * (cos_phi
                            * (lit::<Real>(2.0) * t50 * (t151 - t210)
                                - cos_theta
                                    * (alpha_dot * (lit::<Real>(2.0) * (t73 + t18 * t31) - t153)
                                        - t85)) + cos_psi * t218 - sin_theta * t151) - t219)
                + t1 * (t151 * t155 + t210 * t156));
        dtau_dq[(1, 1)] = -t6
            * (alpha_dot
                * (t46 * (sin_psi * t159 + t8 * t12)
                    - alpha_dot
                        * (t1 * (lit::<Real>(1.0) - t98 - t157 * t160)
                            - l_p * l_p
                                * (lit::<Real>(1.0) - t133
                                    - sin_theta
                                        * (sin_theta * (lit::<Real>(1.0) + t98 - t160 * t161)
                                            + cos_theta * t12 * t162))))
                - cos_phi
                    * (t130
                        * (cos_psi * t111
                            - c
                                * (cos_psi
                                    * (c
                                        * (t113 + t114
                                            + sin_psi
                                                * (sin_psi
                                                    * (c
                                                        * (c * (sin_psi * sin_psi * t165 - t163 - t164)
                                                            + lit::<Real>(2.0)
                                                                * (cos_psi * t101 * t165
                                                                    - a * (cos_psi * t166 + t106 * t167)))
                                                        + a
                                                            * (lit::<Real>(2.0) * t101 * t166
                                                                - a * (cbeta * t166 - t165 * t168)) - b * t169 * t170
                                                        - t115 * lit::<Real>(4.0))
                                                    - lit::<Real>(2.0) * t122
                                                        * (cos_psi * (t101 * t167 - t118 * t167) - c * t167))
                                            - a * t168 * a * t165)
                                        - lit::<Real>(3.0)
                                            * (t101 * t171 - a * (cbeta * t171 + t106 * t121)))
                                    + lit::<Real>(2.0) * (t116 - t119)))
                        + sin_psi
                            * (t2 * t144 * t218
                                - t129 * (h0 * sin_phi * alpha_ddot - t208))
                        + cos_psi * (t205 + l_p * t218 * l_p * cos_theta)));
        dtau_dq[(1, 2)] = t6
            * (l_p * l_p
                * (t143
                    * (cos_phi
                        * (sin_theta
                            * (t46 * (theta_dot + t45) - t213 - t60 * (t31 - t38))
                            - cos_theta * (t31 * t172 - t211)) + t85 * t96
                        - alpha_dot
                            * (alpha_dot * (t14 * t56 - t96)
                                + t46 * (cos_theta * t10 - sin_theta * cos_psi)))
                    + sin_phi
                        * (alpha_dot
                            * (lit::<Real>(2.0) * (t73 + t18 * theta_dot) - t153) - t85)
                    + cos_phi * (t142 - t211))
                - sin_theta * t18 * t124 * t130 * (t173 - t174));
        dtau_dq[(1, 6)] = t19 * t204;
        dtau_dq[(2, 0)] = t6
            * (l_p * l_p
                * (sin_phi * (t67 * t127 - t210) - t212
                    - alpha_dot
                        * (cos_psi
                            * (cos_phi
                                * (t60 + t69 * (t66 - t14 * alpha_dot - t36 * t88))
                                + t7 * t36) - t10 * t36 * t149)) - t145);
        dtau_dq[(2, 1)] = t6
            * (t56
                * (sin_theta
                    * (cos_phi * (t124 * t138 * (t174 - t173) + t20 * t47 * t175)
                        + alpha_dot * t77 * t175)
                    - t2 * alpha_dot
                        * (t32 * t169
                            - t12 * alpha_dot
                                * (lit::<Real>(1.0) - lit::<Real>(2.0) * t169)))
                + t2 * ((alpha_dot + t69 * (t176 - t177)) * t178 - t20 * alpha_ddot));
        dtau_dq[(2, 2)] = -t6
            * (l_p * l_p
                * (phi_dot * (t180 + t32 * t181)
                    - alpha_dot
                        * (t44 * (t180 + t7 * cos_phi * t36)
                            - cos_psi
                                * (t68 * (t7 * t46 - t32 * t179)
                                    - alpha_dot
                                        * (cos_psi
                                            * (lit::<Real>(2.0) * t179 - cos_phi * cos_phi * t179)
                                            + t10 * t181)) - alpha_dot * t179) - t71 * t179)
                - cos_phi * t125 * t130 * (cos_theta * t115 + t3 * t117 * t170));
        dtau_dq[(3, 0)] = t11 * (cos_alpha * t222 - sin_alpha * t223);
        dtau_dq[(3, 1)] = -t11 * (cos_alpha * t226 + sin_alpha * t227);
        dtau_dq[(3, 6)] = -t11 * (sin_alpha * t228 + cos_alpha * t229);
        dtau_dq[(4, 0)] = t11 * (sin_alpha * t222 + cos_alpha * t223);
        dtau_dq[(4, 1)] = -t11 * (sin_alpha * t226 - cos_alpha * t227);
        dtau_dq[(4, 6)] = t11 * (cos_alpha * t228 - sin_alpha * t229);
        dtau_dq[(5, 0)] = -t11
            * (cos_psi * (sin_phi * t184 - cos_phi * phi_ddot)
                + sin_psi * (cos_phi * t151 + t230));
        dtau_dq[(5, 1)] = -t11 * (sin_psi * (t225 + cos_phi * t184) + cos_psi * t224);
        dtau_dq[(6, 0)] = -t6
            * (cos_psi
                * (t1 * (psi_ddot + t147 + t148 * (sin_phi * t231 - cos_phi * t214))
                    - l_p * l_p
                        * (sin_theta
                            * (t215
                                + cos_phi
                                    * (t69
                                        * (phi_dot * (theta_dot + t37 - t18 * t74) + t74 * t186
                                            - t213)
                                        - cos_theta
                                            * ((t54 - t57) * t187 + t12 * theta_dot * t150 + t232))
                                - cos_theta * (sin_phi * (t70 - t188) - theta_dot * t36))
                            - t63 - sin_phi * theta_ddot)) + t148 * (t209 + t137)
                - sin_psi
                    * (psi_dot
                        * (psi_dot * (t155 * t158 + t4 * t156) + t4 * sin_phi * t31)
                        - sin_phi * (t204 * t129 + t8 * psi_ddot)));
        dtau_dq[(6, 1)] = t6
            * (l_p * l_p
                * (sin_theta
                    * (sin_psi
                        * (cos_phi * (t84 + t86 + psi_ddot * t144)
                            - sin_phi * (t146 - t216))
                        - cos_psi
                            * (cos_theta
                                * (t140 - t212 - t150 * (t81 - sin_psi * t90)
                                    - t12 * alpha_ddot * lit::<Real>(4.0))
                                - sin_theta
                                    * (cos_phi
                                        * (psi_dot * (t30 - t31 - t38 * lit::<Real>(4.0))
                                            + t44 * t233) + t57 * t190 * lit::<Real>(8.0)
                                        + alpha_ddot * t162 - phi_ddot))
                        - lit::<Real>(2.0) * (alpha_dot * t89 + t96 * alpha_ddot))
                    + t74 * (psi_dot * t152 + sin_phi * theta_dot * t134)
                    + sin_psi * (t31 * t53 - t219 - t56 * alpha_ddot))
                + t129
                    * (h0
                        * (sin_psi * t151
                            - cos_phi
                                * (psi_dot * (t191 + t148 * (t73 + t153))
                                    + sin_psi * (t230 + t56 * t233)) - cos_psi * phi_ddot)
                        + t18 * t204));
        dtau_dq[(6, 2)] = -t17
            * (cos_psi
                * (t143
                    * (cos_phi
                        * (sin_theta * (cos_phi * t231 + sin_phi * t214)
                            - cos_theta * t192)
                        - sin_phi * (cos_theta * t234 + t77 * t92)
                        - lit::<Real>(2.0)
                            * (t74 * (t13 * psi_dot - cos_psi * t58) - sin_theta * t210))
                    + cos_phi * t192 + sin_phi * t234
                    - theta_dot * t57 * lit::<Real>(4.0))
                + t143
                    * (sin_psi
                        * (phi_dot * t94 + sin_theta * phi_ddot
                            - cos_phi * (psi_dot * t95 + cos_theta * psi_ddot))
                        + cos_theta * t43 * t74 - t217) + t20 * psi_ddot - t31 * t93
                - t36 * t178);
        dtau_dq[(6, 6)] = t11
            * (sin_alpha * (t20 * y_ddot + sin_phi * x_ddot)
                + cos_alpha * (t20 * x_ddot - sin_phi * y_ddot));
        let mut dtau_dqd = zeros::<Real, 7, 7>();
        dtau_dqd[(0, 0)] = t193 * t194;
        dtau_dqd[(0, 1)] = t193
            * (sin_phi * (t131 + t22 * alpha_dot) + t4 * t54 - t1 * t57);
        dtau_dqd[(0, 2)] = t198;
        dtau_dqd[(0, 6)] = -t193
            * (cos_psi * (t35 + t1 * psi_dot - sin_phi * t136) - t8 * t186);
        dtau_dqd[(1, 0)] = t193
            * (l_p * l_p * (sin_theta * (theta_dot * t50 + sin_phi * t195) - t54)
                - t1 * (sin_phi * t32 - t57 * t157));
        dtau_dqd[(1, 1)] = -cos_phi * t193 * (t29 * t53 + t8 * t54);
        dtau_dqd[(1, 2)] = -t88 * t197;
        dtau_dqd[(1, 6)] = t193
            * (cos_psi
                * (phi_dot * t159
                    - alpha_dot
                        * (sin_psi
                            * (t1 * t157
                                - l_p * l_p
                                    * (lit::<Real>(1.0) - sin_theta * sin_theta * t161))
                            + t8 * t12 * lit::<Real>(2.0)) - t8 * sin_phi * t54)
                - t175 * (sin_psi * t55 - alpha_dot * t144));
        dtau_dqd[(2, 0)] = -t198;
        dtau_dqd[(2, 1)] = -cos_phi * t196 * (phi_dot - cos_theta * t195);
        dtau_dqd[(2, 6)] = t196 * (t199 - t12 * t61);
        dtau_dqd[(3, 0)] = (cos_alpha * t200 + sin_alpha * t97) * t201;
        dtau_dqd[(3, 1)] = t201 * (cos_alpha * t183 + sin_alpha * t38);
        dtau_dqd[(3, 6)] = -t201 * (sin_alpha * t203 + cos_alpha * t62);
        dtau_dqd[(4, 0)] = t201 * (sin_alpha * t200 - cos_alpha * t97);
        dtau_dqd[(4, 1)] = t201 * (sin_alpha * t183 - cos_alpha * t38);
        dtau_dqd[(4, 6)] = -t201 * (sin_alpha * t62 - cos_alpha * t203);
        dtau_dqd[(5, 0)] = t201 * (t81 - t10 * psi_dot);
        dtau_dqd[(5, 1)] = -t201 * (t10 * phi_dot - t202);
        dtau_dqd[(6, 0)] = -t193
            * (cos_psi
                * (l_p * l_p * (t189 + sin_theta * (cos_phi * t195 - theta_dot * t144))
                    + t1 * sin_phi * t45) + sin_psi * t194);
        dtau_dqd[(6, 1)] = -t193
            * (l_p * l_p
                * (sin_theta
                    * (alpha_dot * t96
                        + cos_psi
                            * (cos_phi * (t50 * t185 - cos_theta * t190) - t14 * t74)
                        - sin_theta * t20 * t43) + cos_psi * t60)
                + t1 * (t100 + cos_psi * t99));
        dtau_dqd[(6, 2)] = -t196 * (t199 + sin_psi * t172);
        dtau_dqd[(6, 6)] = t193
            * (l_p * l_p * (cos_psi * (sin_theta * t91 - sin_psi * t190) - t7 * t43)
                + t1 * t18 * t183);
        ForwardDynamicsDerivatives::from_inverse_dynamics_derivatives(
            qdd,
            mass_factor,
            &dtau_dq,
            &dtau_dqd,
        )
    }
}
