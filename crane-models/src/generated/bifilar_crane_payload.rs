// @generated from models/bifilar_crane_payload.toml by `cargo run --release -p build-tools -- generate`.
// Do not edit: change the model file and regenerate. `cargo run --release -p build-tools -- check` fails while this file is stale.

//! Bifilar crane payload (sway and skew) on a translating and rotating cart.
//!
//! Source: Cibicik, Myhre, Egeland: Modeling and Control of a Bifilar Crane Payload, eqs. (1)-(19), (27)-(35), Table I.
//!
//! Generated from `models/bifilar_crane_payload.toml`.

#![allow(non_snake_case, clippy::all)]

use ::crane_models::runtime::{

    lit, CoordinateInfo, Interval, LagrangianModel, ParameterInfo,
};
use nalgebra::{RealField, SMatrix, SVector};

/// Parameters, with the source's values as defaults.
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
    /// Derived parameter `a = sqrt(h0^2 + b^2)`, set by `params_from_values` from the parameters above.
    pub a: Real,
    /// Derived parameter `cbeta = b/a`, set by `params_from_values` from the parameters above.
    pub cbeta: Real,
    /// Derived parameter `sbeta = h0/a`, set by `params_from_values` from the parameters above.
    pub sbeta: Real,
}

impl Default for Params<f64> {
    fn default() -> Self {
        <BifilarCranePayload as LagrangianModel<
            7,
        >>::params_from_values(&[10.0, 0.25, 1.0, 10000.0, 1000.0, 2.0, 2.0, 9.81])
            .expect("one default per parameter")
    }
}

/// Bifilar crane payload (sway and skew) on a translating and rotating cart (`models/bifilar_crane_payload.toml`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BifilarCranePayload;

impl LagrangianModel<7> for BifilarCranePayload {
    type Params<Real: RealField + Copy> = Params<Real>;
    const ID: &'static str = "bifilar_crane_payload";
    const NAME: &'static str = stringify!(BifilarCranePayload);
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
            name: "y",
            unit: "m",
            doc: "cart CoG position y (input tau_2)",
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
            name: "z",
            unit: "m",
            doc: "cart CoG position z, vertical and up (input tau_3)",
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
            name: "alpha",
            unit: "rad",
            doc: "cart rotation about the z axis (input tau_4)",
            actuated: true,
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
    fn params_from_values<Real: RealField + Copy>(
        values: &[Real],
    ) -> Option<Params<Real>> {
        if values.len() != 8 {
            return None;
        }
        let h0 = values[0];
        let b = values[1];
        let c = values[2];
        let m1 = values[3];
        let m2 = values[4];
        let l_p = values[5];
        let l_c = values[6];
        let g = values[7];
        let a = { (h0 * h0 + b * b).sqrt() };
        let cbeta = { b * (lit::<Real>(1.0) / a) };
        let sbeta = { h0 * (lit::<Real>(1.0) / a) };
        Some(Params {
            h0,
            b,
            c,
            m1,
            m2,
            l_p,
            l_c,
            g,
            a,
            cbeta,
            sbeta,
        })
    }

    fn params_values<Real: RealField + Copy>(params: &Params<Real>) -> Vec<Real> {
        vec![
            params.h0, params.b, params.c, params.m1, params.m2, params.l_p, params.l_c,
            params.g
        ]
    }

    fn mass_matrix<Real: RealField + Copy>(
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
        let (sin_theta, cos_theta) = theta.sin_cos();
        let t2 = sin_theta * sin_theta;
        let t3 = m1 * lit::<Real>(0.08333333333333333);
        let (sin_phi, cos_phi) = phi.sin_cos();
        let t4 = t1 * t3;
        let t5 = sin_theta * cos_theta;
        let (sin_alpha, cos_alpha) = alpha.sin_cos();
        let (sin_psi, cos_psi) = psi.sin_cos();
        let t6 = sin_psi * sin_phi;
        let t7 = h0 * m1;
        let t8 = sin_phi * cos_psi;
        let t9 = l_p * l_p * sin_theta;
        let t10 = cos_phi * cos_phi;
        let t11 = cos_phi * cos_psi;
        let t12 = t7 * t11;
        let t13 = cos_phi * sin_psi;
        let t14 = m1 + m2;
        let mut matrix = SMatrix::<Real, 7, 7>::zeros();
        matrix[(0, 0)] = (t0 + t1 * t2) * t3;
        matrix[(0, 1)] = -cos_phi * t4 * t5;
        matrix[(1, 0)] = matrix[(0, 1)];
        matrix[(0, 3)] = -(cos_phi * sin_alpha - cos_alpha * t6) * t7;
        matrix[(3, 0)] = matrix[(0, 3)];
        matrix[(0, 4)] = t7 * (sin_alpha * t6 + cos_phi * cos_alpha);
        matrix[(4, 0)] = matrix[(0, 4)];
        matrix[(0, 5)] = t7 * t8;
        matrix[(5, 0)] = matrix[(0, 5)];
        matrix[(0, 6)] = -t3
            * ((sin_theta * sin_psi + cos_theta * t8) * t9 + t0 * sin_psi);
        matrix[(6, 0)] = matrix[(0, 6)];
        matrix[(1, 1)] = t3 * (l_p * l_p * (lit::<Real>(1.0) - t2 * t10) + t0 * t10);
        matrix[(1, 2)] = -t4 * sin_phi;
        matrix[(2, 1)] = matrix[(1, 2)];
        matrix[(1, 3)] = -cos_alpha * t12;
        matrix[(3, 1)] = matrix[(1, 3)];
        matrix[(1, 4)] = -sin_alpha * t12;
        matrix[(4, 1)] = matrix[(1, 4)];
        matrix[(1, 5)] = t7 * t13;
        matrix[(5, 1)] = matrix[(1, 5)];
        matrix[(1, 6)] = t3 * cos_phi
            * (t9 * (cos_theta * sin_psi - sin_theta * t8) + t0 * t8);
        matrix[(6, 1)] = matrix[(1, 6)];
        matrix[(2, 2)] = t4;
        matrix[(2, 6)] = t4 * t11;
        matrix[(6, 2)] = matrix[(2, 6)];
        matrix[(3, 3)] = t14;
        matrix[(3, 6)] = t7 * (sin_alpha * t13 - cos_alpha * sin_phi);
        matrix[(6, 3)] = matrix[(3, 6)];
        matrix[(4, 4)] = t14;
        matrix[(4, 6)] = -t7 * (sin_alpha * sin_phi + cos_alpha * t13);
        matrix[(6, 4)] = matrix[(4, 6)];
        matrix[(5, 5)] = t14;
        matrix[(6, 6)] = lit::<Real>(0.08333333333333333)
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
        matrix
    }

    fn coriolis_matrix<Real: RealField + Copy>(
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
        let (sin_theta, cos_theta) = theta.sin_cos();
        let t0 = m1 * lit::<Real>(0.08333333333333333);
        let t1 = l_p * l_p;
        let t2 = t1 * cos_theta;
        let t3 = theta_dot * t2;
        let (sin_phi, cos_phi) = phi.sin_cos();
        let (sin_psi, cos_psi) = psi.sin_cos();
        let t4 = sin_phi * cos_psi;
        let t5 = cos_theta * sin_psi - sin_theta * t4;
        let t6 = h0 * h0 * lit::<Real>(12.0);
        let t7 = sin_theta * sin_theta;
        let t8 = t1 * t7;
        let t9 = t6 - t8;
        let t10 = psi_dot * cos_phi;
        let t11 = theta_dot * cos_phi;
        let t12 = cos_psi * alpha_dot;
        let t13 = cos_theta * phi_dot;
        let t14 = sin_theta * cos_phi;
        let t15 = psi_dot * t14;
        let t16 = t13 + t15 - t5 * alpha_dot;
        let t17 = t0 * t1;
        let t18 = sin_theta * t16 * t17;
        let t19 = sin_psi * alpha_dot;
        let t20 = sin_phi * psi_dot;
        let t21 = cos_phi * t12;
        let t22 = t20 - t21;
        let t23 = t20 - theta_dot;
        let t24 = sin_theta * sin_psi;
        let t25 = sin_phi * sin_phi;
        let t26 = lit::<Real>(1.0) - t25;
        let t27 = sin_phi * phi_dot;
        let t28 = t0 * cos_phi;
        let t29 = sin_theta * sin_phi;
        let t30 = cos_phi * cos_phi;
        let t31 = sin_phi * sin_psi;
        let t32 = cos_theta
            * (cos_psi
                * (sin_phi * (t13 + t15)
                    - alpha_dot
                        * (sin_theta * cos_psi * (t30 - lit::<Real>(2.0))
                            + cos_theta * lit::<Real>(2.0) * t31))
                + sin_psi * (sin_theta * phi_dot - cos_theta * t10)
                - sin_theta * alpha_dot);
        let t33 = phi_dot - t19;
        let t34 = sin_psi * phi_dot - alpha_dot;
        let t35 = cos_phi * t34 + t4 * psi_dot;
        let (sin_alpha, cos_alpha) = alpha.sin_cos();
        let t36 = sin_phi * t33;
        let t37 = m1 * h0;
        let t38 = t4 * phi_dot + sin_psi * t10;
        let t39 = cos_psi * t10;
        let t40 = sin_phi * t34 - t39;
        let t41 = cos_phi * t33;
        let t42 = cos_psi * cos_phi;
        let t43 = theta_dot * sin_phi;
        let t44 = psi_dot - t43;
        let t45 = lit::<Real>(2.0) - t30;
        let t46 = sin_phi * lit::<Real>(2.0);
        let mut matrix = SMatrix::<Real, 7, 7>::zeros();
        matrix[(0, 0)] = sin_theta * t0 * t3;
        matrix[(0, 1)] = t0
            * (sin_phi * ((l_p * t5 * sin_theta * l_p + t4 * t6) * alpha_dot + t9 * t10)
                + t8 * t11 - t6 * t12);
        matrix[(0, 2)] = t18;
        matrix[(0, 6)] = -t0
            * (cos_psi
                * (t6 * psi_dot + t2 * t14 * t19
                    - sin_phi * (t6 * t22 - l_p * (t20 - theta_dot - t21) * l_p * t7))
                - t2 * t23 * t24);
        matrix[(1, 0)] = t0
            * (l_p * l_p * (sin_theta * (sin_phi * t16 + theta_dot * t14) - t11)
                - t6 * (sin_phi * t10 - t12 * t26));
        matrix[(1, 1)] = -(t9 * t27 + t3 * t14) * t28;
        matrix[(1, 2)] = -t2 * t16 * t28;
        matrix[(1, 6)] = t0
            * (cos_psi
                * (phi_dot * (h0 * t26 * h0 * lit::<Real>(12.0) + t8 * t25)
                    - alpha_dot
                        * (sin_psi
                            * (t6 * t26
                                - l_p * l_p
                                    * (lit::<Real>(1.0)
                                        - sin_theta * sin_theta * (lit::<Real>(1.0) + t25)))
                            + sin_theta * t2 * t4 * lit::<Real>(2.0))
                    - t3 * sin_phi * t14)
                - t2 * (sin_psi * (phi_dot * t29 - cos_theta * t11) - alpha_dot * t29));
        matrix[(2, 0)] = -t18;
        matrix[(2, 1)] = -cos_phi * t17 * (phi_dot - cos_theta * t16);
        matrix[(2, 6)] = t17 * (t32 - t4 * t33);
        matrix[(3, 0)] = (t35 * cos_alpha + sin_alpha * t36) * t37;
        matrix[(3, 1)] = t37 * (cos_alpha * t38 + t21 * sin_alpha);
        matrix[(3, 6)] = -t37 * (sin_alpha * t40 + cos_alpha * t41);
        matrix[(4, 0)] = t37 * (t35 * sin_alpha - cos_alpha * t36);
        matrix[(4, 1)] = t37 * (sin_alpha * t38 - t21 * cos_alpha);
        matrix[(4, 6)] = -t37 * (sin_alpha * t41 - cos_alpha * t40);
        matrix[(5, 0)] = t37 * (phi_dot * t42 - psi_dot * t31);
        matrix[(5, 1)] = -t37 * (phi_dot * t31 - t39);
        matrix[(6, 0)] = -t0
            * (cos_psi
                * (l_p * l_p * (sin_theta * (cos_phi * t16 - theta_dot * t29) + t43)
                    + sin_phi * t6 * t22) + t3 * t24);
        matrix[(6, 1)] = -t0
            * (l_p * l_p
                * (sin_theta
                    * (cos_psi
                        * (cos_phi * (t14 * (phi_dot + t19) - cos_theta * t44)
                            - alpha_dot * lit::<Real>(2.0) * (t24 + cos_theta * t4))
                        + cos_theta * sin_phi * alpha_dot - sin_psi * t14 * t23)
                    + sin_psi * t12)
                + t6 * (cos_psi * (phi_dot * t25 - t19 * t30) + t10 * t31));
        matrix[(6, 2)] = -t17 * (t32 + sin_psi * (t10 + t4 * alpha_dot));
        matrix[(6, 6)] = t0
            * (l_p * l_p
                * (cos_psi
                    * (sin_theta
                        * (sin_psi
                            * (sin_theta * (psi_dot * t45 - theta_dot * t46)
                                + cos_theta * cos_phi * phi_dot)
                            - cos_psi
                                * (t14 * t27
                                    - cos_theta * (psi_dot * t46 - theta_dot * t45)))
                        - sin_psi * t44) - sin_theta * cos_theta * t23)
                + t6 * t38 * t42);
        matrix
    }

    fn gravity_vector<Real: RealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 7>,
    ) -> SVector<Real, 7> {
        let phi = q[0];
        let psi = q[1];
        let theta = q[2];
        let b = params.b;
        let c = params.c;
        let m1 = params.m1;
        let m2 = params.m2;
        let g = params.g;
        let a = params.a;
        let cbeta = params.cbeta;
        let sbeta = params.sbeta;
        let (sin_psi, cos_psi) = psi.sin_cos();
        let (sin_theta, cos_theta) = theta.sin_cos();
        let t0 = b * cos_theta;
        let t1 = cos_psi * lit::<Real>(2.0) * t0 + c * sin_psi * sin_psi;
        let t2 = cos_psi * cbeta;
        let t3 = sin_psi * sbeta;
        let t4 = lit::<Real>(2.0) * a;
        let t5 = b * b - a * a;
        let t6 = (c * (t1 - (t2 + t3) * t4) - t5).sqrt();
        let t7 = (c * (t1 - t4 * (t2 - t3)) - t5).sqrt();
        let t8 = t6 + t7;
        let (sin_phi, cos_phi) = phi.sin_cos();
        let t9 = lit::<Real>(0.5) * m1 * g;
        let t10 = lit::<Real>(1.0) / t6;
        let t11 = lit::<Real>(1.0) / t7;
        let t12 = t10 + t11;
        let t13 = cos_psi * c;
        let t14 = t9 * cos_phi;
        let mut vector = SVector::<Real, 7>::zeros();
        vector[0] = cos_psi * t8 * sin_phi * t9;
        vector[1] = (t13
            * (sin_psi * (t0 * t12 - t12 * t13 - cbeta * a * t12)
                + cos_psi * sbeta * a * (t10 - t11)) + sin_psi * t8) * t14;
        vector[2] = c * b * t12 * t14 * cos_psi * cos_psi * sin_theta;
        vector[5] = g * (m1 + m2);
        vector
    }

    fn mass_matrix_dot<Real: RealField + Copy>(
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
        let (sin_theta, cos_theta) = theta.sin_cos();
        let t2 = sin_theta * cos_theta;
        let t3 = t1 * t2;
        let (sin_phi, cos_phi) = phi.sin_cos();
        let t4 = theta_dot * cos_phi;
        let t5 = phi_dot * sin_phi;
        let t6 = m1 * lit::<Real>(0.08333333333333333);
        let t7 = t1 * t6;
        let (sin_psi, cos_psi) = psi.sin_cos();
        let t8 = phi_dot * sin_psi - alpha_dot;
        let t9 = sin_phi * psi_dot;
        let t10 = cos_phi * t8 + cos_psi * t9;
        let (sin_alpha, cos_alpha) = alpha.sin_cos();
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
        let mut matrix = SMatrix::<Real, 7, 7>::zeros();
        matrix[(0, 0)] = theta_dot * t0 * t3;
        matrix[(0, 1)] = ((lit::<Real>(1.0) - cos_theta * cos_theta * lit::<Real>(2.0))
            * t4 + t2 * t5) * t7;
        matrix[(1, 0)] = matrix[(0, 1)];
        matrix[(0, 3)] = (t10 * cos_alpha + sin_alpha * t12) * t13;
        matrix[(3, 0)] = matrix[(0, 3)];
        matrix[(0, 4)] = t13 * (t10 * sin_alpha - cos_alpha * t12);
        matrix[(4, 0)] = matrix[(0, 4)];
        matrix[(0, 5)] = t13 * (cos_psi * t14 - sin_psi * t9);
        matrix[(5, 0)] = matrix[(0, 5)];
        matrix[(0, 6)] = -t6
            * (l_p * l_p
                * (sin_theta * (cos_psi * (sin_theta * t17 + t18) - t19 * t20)
                    + cos_psi * t15) + cos_psi * psi_dot * t21);
        matrix[(6, 0)] = matrix[(0, 6)];
        matrix[(1, 1)] = -t0 * cos_phi
            * (t5 * (t21 - t1 * sin_theta * sin_theta) + t3 * t4);
        matrix[(1, 2)] = -t7 * t14;
        matrix[(2, 1)] = matrix[(1, 2)];
        matrix[(1, 3)] = t13 * (cos_alpha * t23 + sin_alpha * t25);
        matrix[(3, 1)] = matrix[(1, 3)];
        matrix[(1, 4)] = t13 * (sin_alpha * t23 - cos_alpha * t25);
        matrix[(4, 1)] = matrix[(1, 4)];
        matrix[(1, 5)] = -t13 * (t5 * sin_psi - t26);
        matrix[(5, 1)] = matrix[(1, 5)];
        matrix[(1, 6)] = -t6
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
        matrix[(6, 1)] = matrix[(1, 6)];
        matrix[(2, 6)] = -t7 * t23;
        matrix[(6, 2)] = matrix[(2, 6)];
        matrix[(3, 6)] = -t13 * (sin_alpha * t29 + cos_alpha * t30);
        matrix[(6, 3)] = matrix[(3, 6)];
        matrix[(4, 6)] = -t13 * (sin_alpha * t30 - cos_alpha * t29);
        matrix[(6, 4)] = matrix[(4, 6)];
        matrix[(6, 6)] = t0
            * (l_p * l_p
                * (cos_psi
                    * (sin_theta
                        * (sin_psi * (t18 + sin_theta * (psi_dot * t31 - t16))
                            - cos_psi
                                * (sin_phi * t27
                                    - cos_theta * (lit::<Real>(2.0) * t9 - theta_dot * t31)))
                        - sin_psi * (psi_dot - t15)) - t2 * (t9 - theta_dot))
                + t21 * t23 * t24);
        matrix
    }

    fn mass_coriolis_gravity<Real: RealField + Copy>(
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
        let a = params.a;
        let cbeta = params.cbeta;
        let sbeta = params.sbeta;
        let t0 = h0 * h0 * lit::<Real>(12.0);
        let t1 = l_p * l_p;
        let (sin_theta, cos_theta) = theta.sin_cos();
        let t2 = sin_theta * sin_theta;
        let t3 = t1 * t2;
        let t4 = m1 * lit::<Real>(0.08333333333333333);
        let (sin_phi, cos_phi) = phi.sin_cos();
        let t5 = t1 * t4;
        let t6 = cos_phi * t5;
        let t7 = sin_theta * cos_theta;
        let (sin_alpha, cos_alpha) = alpha.sin_cos();
        let (sin_psi, cos_psi) = psi.sin_cos();
        let t8 = sin_psi * sin_phi;
        let t9 = cos_phi * sin_alpha - cos_alpha * t8;
        let t10 = h0 * m1;
        let t11 = sin_alpha * t8 + cos_phi * cos_alpha;
        let t12 = t10 * cos_psi;
        let t13 = sin_phi * t12;
        let t14 = sin_phi * cos_psi;
        let t15 = sin_theta * sin_psi + cos_theta * t14;
        let t16 = l_p * l_p * sin_theta;
        let t17 = cos_phi * cos_phi;
        let t18 = cos_phi * t12;
        let t19 = cos_phi * sin_psi;
        let t20 = t10 * t19;
        let t21 = cos_theta * sin_psi - sin_theta * t14;
        let t22 = t4 * cos_phi;
        let t23 = (t16 * t21 + t0 * t14) * t22;
        let t24 = m1 + m2;
        let t25 = sin_alpha * t19 - cos_alpha * sin_phi;
        let t26 = sin_alpha * sin_phi + cos_alpha * t19;
        let t27 = sin_theta * (t17 - lit::<Real>(2.0));
        let t28 = lit::<Real>(1.0) + sin_theta * t27;
        let t29 = t7 * lit::<Real>(2.0);
        let t30 = cos_psi * cos_psi;
        let t31 = t5 * theta_dot;
        let t32 = t6 * theta_dot;
        let t33 = t22 * (t0 - t3);
        let t34 = sin_phi * sin_phi;
        let t35 = h0 * h0 * lit::<Real>(12.0);
        let t36 = cos_psi * ((lit::<Real>(1.0) - t34) * t35 + t3 * t34) - t1 * t7 * t8;
        let t37 = t4 * t36;
        let t38 = sin_phi * psi_dot * t33 - alpha_dot * t37;
        let t39 = t5 * phi_dot;
        let t40 = t6 * psi_dot;
        let t41 = t7 * t39 + t2 * t40;
        let t42 = sin_theta * t21;
        let t43 = t5 * alpha_dot;
        let t44 = t42 * t43;
        let t45 = t4 * psi_dot;
        let t46 = cos_psi * t23 * alpha_dot;
        let t47 = sin_phi * phi_dot;
        let t48 = cos_theta * cos_theta;
        let t49 = t7 * t17;
        let t50 = t6 * phi_dot;
        let t51 = cos_theta * t21;
        let t52 = t5 * psi_dot * t49 - t6 * alpha_dot * t51;
        let t53 = t0 * sin_psi * cos_psi * t17
            - l_p * l_p * (cos_psi * (sin_psi * t28 - t14 * t29) + t7 * sin_phi);
        let t54 = t4 * alpha_dot * t53;
        let t55 = cos_theta * lit::<Real>(2.0);
        let t56 = cos_psi * (t8 - cos_theta * (cos_psi * t27 + t8 * t55)) - t7;
        let t57 = t43 * t56;
        let t58 = t10 * phi_dot;
        let t59 = cos_alpha * psi_dot;
        let t60 = t10 * alpha_dot;
        let t61 = t12 * t47;
        let t62 = t18 * alpha_dot;
        let t63 = sin_alpha * psi_dot;
        let t64 = cos_psi * phi_dot;
        let t65 = t34 * t35 + t3 * t17;
        let t66 = cos_theta * t15;
        let t67 = sin_theta * t15;
        let t68 = cos_psi * t55 * b + c * sin_psi * sin_psi;
        let t69 = cos_psi * cbeta;
        let t70 = sin_psi * sbeta;
        let t71 = lit::<Real>(2.0) * a;
        let t72 = b * b - a * a;
        let t73 = (c * (t68 - (t69 + t70) * t71) - t72).sqrt();
        let t74 = (c * (t68 - t71 * (t69 - t70)) - t72).sqrt();
        let t75 = t73 + t74;
        let t76 = lit::<Real>(0.5) * m1 * g;
        let t77 = lit::<Real>(1.0) / t73;
        let t78 = lit::<Real>(1.0) / t74;
        let t79 = t77 + t78;
        let t80 = b * t79;
        let t81 = cos_psi * c;
        let t82 = cos_phi * t76;
        let mut mass = SMatrix::<Real, 7, 7>::zeros();
        let mut coriolis = SMatrix::<Real, 7, 7>::zeros();
        let mut gravity = SVector::<Real, 7>::zeros();
        mass[(0, 0)] = (t0 + t3) * t4;
        mass[(0, 1)] = -t6 * t7;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 3)] = -t9 * t10;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = t10 * t11;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(0, 5)] = t13;
        mass[(5, 0)] = mass[(0, 5)];
        mass[(0, 6)] = -t4 * (t15 * t16 + t0 * sin_psi);
        mass[(6, 0)] = mass[(0, 6)];
        mass[(1, 1)] = t4 * (l_p * l_p * (lit::<Real>(1.0) - t2 * t17) + t0 * t17);
        mass[(1, 2)] = -t5 * sin_phi;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 3)] = -cos_alpha * t18;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = -sin_alpha * t18;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(1, 5)] = t20;
        mass[(5, 1)] = mass[(1, 5)];
        mass[(1, 6)] = t23;
        mass[(6, 1)] = mass[(1, 6)];
        mass[(2, 2)] = t5;
        mass[(2, 6)] = t6 * cos_psi;
        mass[(6, 2)] = mass[(2, 6)];
        mass[(3, 3)] = t24;
        mass[(3, 6)] = t10 * t25;
        mass[(6, 3)] = mass[(3, 6)];
        mass[(4, 4)] = t24;
        mass[(4, 6)] = -t10 * t26;
        mass[(6, 4)] = mass[(4, 6)];
        mass[(5, 5)] = t24;
        mass[(6, 6)] = lit::<Real>(0.08333333333333333)
            * (m1
                * (l_p * l_p * (t2 + cos_psi * (cos_psi * t28 + t8 * t29))
                    + t0 * (lit::<Real>(1.0) - t17 * t30)) + m2 * l_c * l_c);
        coriolis[(0, 0)] = t7 * t31;
        coriolis[(0, 1)] = t2 * t32 + t38;
        coriolis[(0, 2)] = t41 - t44;
        coriolis[(0, 6)] = -(t36 * t45 + t31 * t42 + t46);
        coriolis[(1, 0)] = t5 * t7 * t47 - t38 - t32 * t48;
        coriolis[(1, 1)] = -(t33 * t47 + t31 * t49);
        coriolis[(1, 2)] = -t48 * t50 - t52;
        coriolis[(1, 6)] = t37 * phi_dot + t32 * t51 - t54;
        coriolis[(2, 0)] = t44 - t41;
        coriolis[(2, 1)] = t52 - t2 * t50;
        coriolis[(2, 6)] = t39 * t42 + t57 - t40 * t51;
        coriolis[(3, 0)] = t26 * t58 + t13 * t59 - t11 * t60;
        coriolis[(3, 1)] = cos_alpha * t61 + t20 * t59 + sin_alpha * t62;
        coriolis[(3, 6)] = t18 * t63 + t26 * t60 - t11 * t58;
        coriolis[(4, 0)] = t25 * t58 + t13 * t63 - t9 * t60;
        coriolis[(4, 1)] = sin_alpha * t61 + t20 * t63 - cos_alpha * t62;
        coriolis[(4, 6)] = t25 * t60 - t9 * t58 - t18 * t59;
        coriolis[(5, 0)] = t18 * phi_dot - t8 * t10 * psi_dot;
        coriolis[(5, 1)] = t18 * psi_dot - t8 * t58;
        coriolis[(6, 0)] = t46 - t6 * t7 * t64 - cos_psi * t45 * t65 - t31 * t66;
        coriolis[(6, 1)] = t54 - t4 * t64 * t65
            - t22 * psi_dot * (t0 * t8 - t16 * (sin_theta * t8 + cos_theta * cos_psi))
            - t32 * t67;
        coriolis[(6, 2)] = -(t57 + t39 * t66 + t40 * t67);
        coriolis[(6, 6)] = t23 * t64 + t45 * t53 - t31 * t56;
        gravity[0] = t14 * t75 * t76;
        gravity[1] = (t81
            * (sin_psi * (cos_theta * t80 - t79 * t81 - cbeta * a * t79)
                + cos_psi * sbeta * a * (t77 - t78)) + sin_psi * t75) * t82;
        gravity[2] = sin_theta * t30 * c * t80 * t82;
        gravity[5] = t24 * g;
        (mass, coriolis, gravity)
    }

    fn gravity_jacobian<Real: RealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 7>,
    ) -> SMatrix<Real, 7, 7> {
        let phi = q[0];
        let psi = q[1];
        let theta = q[2];
        let b = params.b;
        let c = params.c;
        let m1 = params.m1;
        let g = params.g;
        let a = params.a;
        let cbeta = params.cbeta;
        let sbeta = params.sbeta;
        let (sin_psi, cos_psi) = psi.sin_cos();
        let (sin_theta, cos_theta) = theta.sin_cos();
        let t0 = b * cos_theta;
        let t1 = cos_psi * t0;
        let t2 = lit::<Real>(2.0) * t1 + c * sin_psi * sin_psi;
        let t3 = cos_psi * cbeta;
        let t4 = sin_psi * sbeta;
        let t5 = lit::<Real>(2.0) * a;
        let t6 = b * b - a * a;
        let t7 = (c * (t2 - (t3 + t4) * t5) - t6).sqrt();
        let t8 = (c * (t2 - t5 * (t3 - t4)) - t6).sqrt();
        let t9 = t7 + t8;
        let (sin_phi, cos_phi) = phi.sin_cos();
        let t10 = lit::<Real>(0.5) * m1 * g;
        let t11 = cos_phi * t10;
        let t12 = lit::<Real>(1.0) / t7;
        let t13 = lit::<Real>(1.0) / t8;
        let t14 = t12 + t13;
        let t15 = t0 * t14;
        let t16 = cos_psi * c;
        let t17 = cbeta * a;
        let t18 = t14 * t17;
        let t19 = t12 - t13;
        let t20 = sbeta * a;
        let t21 = cos_psi * t20;
        let t22 = t10 * sin_phi;
        let t23 = cos_psi * cos_psi * c * b;
        let t24 = t12 * t12 * t12;
        let t25 = t13 * t13 * t13;
        let t26 = t24 + t25;
        let t27 = cbeta * t26;
        let t28 = t24 - t25;
        let t29 = sbeta * sbeta;
        let t30 = b * t26;
        let mut matrix = SMatrix::<Real, 7, 7>::zeros();
        matrix[(0, 0)] = cos_psi * t9 * t11;
        matrix[(0, 1)] = -(t16 * (sin_psi * (t15 - t14 * t16 - t18) + t19 * t21)
            + sin_psi * t9) * t22;
        matrix[(1, 0)] = matrix[(0, 1)];
        matrix[(0, 2)] = -t14 * t22 * sin_theta * t23;
        matrix[(2, 0)] = matrix[(0, 2)];
        matrix[(1, 1)] = t11
            * (cos_psi * t9
                - c
                    * (cos_psi
                        * (c
                            * (t12 + t13
                                + sin_psi
                                    * (sin_psi
                                        * (c
                                            * (c * (sin_psi * sin_psi * t26 - t24 - t25)
                                                + lit::<Real>(2.0)
                                                    * (t1 * t26 - a * (cos_psi * t27 + t4 * t28)))
                                            + a
                                                * (lit::<Real>(2.0) * t0 * t27
                                                    - a * (cbeta * t27 - t26 * t29))
                                            - b * cos_theta * cos_theta * t30 - t14 * lit::<Real>(4.0))
                                        - lit::<Real>(2.0) * t20
                                            * (cos_psi * (t0 * t28 - t17 * t28) - c * t28))
                                - a * t29 * a * t26)
                            - (t1 * t14 - a * (cos_psi * cbeta * t14 + t4 * t19))
                                * lit::<Real>(3.0)) + lit::<Real>(2.0) * (t15 - t18)));
        matrix[(1, 2)] = -b * t11 * t16 * sin_theta
            * (lit::<Real>(2.0) * sin_psi * t14
                - t16 * (sin_psi * (t0 * t26 - t16 * t26 - a * t27) + t21 * t28));
        matrix[(2, 1)] = matrix[(1, 2)];
        matrix[(2, 2)] = t11 * t23
            * (cos_theta * t14 + t16 * t30 * sin_theta * sin_theta);
        matrix
    }

    fn kinetic_energy<Real: RealField + Copy>(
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
        let (sin_theta, cos_theta) = theta.sin_cos();
        let (sin_psi, cos_psi) = psi.sin_cos();
        let (sin_phi, cos_phi) = phi.sin_cos();
        let t0 = cos_phi * psi_dot;
        let t1 = lit::<Real>(2.0) * sin_phi;
        let t2 = cos_phi * cos_phi;
        let t3 = lit::<Real>(2.0) * sin_psi;
        let t4 = cos_phi * lit::<Real>(2.0);
        let (sin_alpha, cos_alpha) = alpha.sin_cos();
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

    fn potential_energy<Real: RealField + Copy>(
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
        let a = params.a;
        let cbeta = params.cbeta;
        let sbeta = params.sbeta;
        let (sin_psi, cos_psi) = psi.sin_cos();
        let cos_theta = theta.cos();
        let t0 = lit::<Real>(2.0) * cos_psi * b * cos_theta + c * sin_psi * sin_psi;
        let t1 = cos_psi * cbeta;
        let t2 = sin_psi * sbeta;
        let t3 = lit::<Real>(2.0) * a;
        let t4 = b * b - a * a;
        let cos_phi = phi.cos();
        ((lit::<Real>(2.0) * z
            - cos_psi
                * ((c * (t0 - (t1 + t2) * t3) - t4).sqrt()
                    + (c * (t0 - t3 * (t1 - t2)) - t4).sqrt()) * cos_phi) * m1
            + lit::<Real>(2.0) * z * m2) * g * lit::<Real>(0.5)
    }
}
