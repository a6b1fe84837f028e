// @generated from models/bifilar_crane_payload.toml by `cargo run --release -p build-tools -- generate`.
// Do not edit: change the model file and regenerate. `cargo run --release -p build-tools -- check` fails while this file is stale.

//! Bifilar crane payload (sway and skew) on a translating and rotating cart.
//!
//! Source: Cibicik, Myhre, Egeland: Modeling and Control of a Bifilar Crane Payload, eqs. (1)-(19), (27)-(35), Table I.
//!
//! Generated from `models/bifilar_crane_payload.toml`.

#![allow(non_snake_case, clippy::all)]

use crate::runtime::{lit, CoordinateInfo, Interval, LagrangianModel, ParameterInfo};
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
        let (sin_theta, cos_theta) = theta.sin_cos();
        let t0 = cos_theta * cos_theta;
        let t1 = lit::<Real>(1.0) - t0;
        let t2 = h0 * h0;
        let t3 = l_p * l_p;
        let (sin_phi, cos_phi) = phi.sin_cos();
        let (sin_alpha, cos_alpha) = alpha.sin_cos();
        let (sin_psi, cos_psi) = psi.sin_cos();
        let t4 = t1 * cos_phi * cos_phi;
        let t5 = cos_phi * cos_phi;
        let t6 = m1 + m2;
        let mut matrix = SMatrix::<Real, 7, 7>::zeros();
        matrix[(0, 0)] = (t1 * l_p * l_p + t2 * lit::<Real>(12.0)) * m1
            * lit::<Real>(0.08333333333333333);
        matrix[(0, 1)] = -cos_theta * m1 * lit::<Real>(0.08333333333333333) * t3
            * cos_phi * sin_theta;
        matrix[(1, 0)] = matrix[(0, 1)];
        matrix[(0, 3)] = -h0 * m1
            * (cos_phi * sin_alpha - cos_alpha * sin_psi * sin_phi);
        matrix[(3, 0)] = matrix[(0, 3)];
        matrix[(0, 4)] = h0 * m1 * (sin_alpha * sin_psi * sin_phi + cos_phi * cos_alpha);
        matrix[(4, 0)] = matrix[(0, 4)];
        matrix[(0, 5)] = h0 * m1 * sin_phi * cos_psi;
        matrix[(5, 0)] = matrix[(0, 5)];
        matrix[(0, 6)] = -m1 * lit::<Real>(0.08333333333333333)
            * (l_p * l_p * (t1 * sin_psi + cos_theta * sin_theta * sin_phi * cos_psi)
                + t2 * lit::<Real>(12.0) * sin_psi);
        matrix[(6, 0)] = matrix[(0, 6)];
        matrix[(1, 1)] = m1 * lit::<Real>(0.08333333333333333)
            * (l_p * l_p * (lit::<Real>(1.0) - t4) + t2 * lit::<Real>(12.0) * t5);
        matrix[(1, 2)] = -m1 * lit::<Real>(0.08333333333333333) * t3 * sin_phi;
        matrix[(2, 1)] = matrix[(1, 2)];
        matrix[(1, 3)] = -h0 * m1 * cos_phi * cos_alpha * cos_psi;
        matrix[(3, 1)] = matrix[(1, 3)];
        matrix[(1, 4)] = -h0 * m1 * cos_phi * sin_alpha * cos_psi;
        matrix[(4, 1)] = matrix[(1, 4)];
        matrix[(1, 5)] = h0 * m1 * cos_phi * sin_psi;
        matrix[(5, 1)] = matrix[(1, 5)];
        matrix[(1, 6)] = m1 * lit::<Real>(0.08333333333333333) * cos_phi
            * (l_p * l_p * (cos_theta * sin_theta * sin_psi - t1 * sin_phi * cos_psi)
                + t2 * lit::<Real>(12.0) * sin_phi * cos_psi);
        matrix[(6, 1)] = matrix[(1, 6)];
        matrix[(2, 2)] = m1 * lit::<Real>(0.08333333333333333) * t3;
        matrix[(2, 6)] = m1 * lit::<Real>(0.08333333333333333) * t3 * cos_phi * cos_psi;
        matrix[(6, 2)] = matrix[(2, 6)];
        matrix[(3, 3)] = t6;
        matrix[(3, 6)] = h0 * m1 * (cos_phi * sin_alpha * sin_psi - cos_alpha * sin_phi);
        matrix[(6, 3)] = matrix[(3, 6)];
        matrix[(4, 4)] = t6;
        matrix[(4, 6)] = -h0 * m1
            * (sin_alpha * sin_phi + cos_phi * cos_alpha * sin_psi);
        matrix[(6, 4)] = matrix[(4, 6)];
        matrix[(5, 5)] = t6;
        matrix[(6, 6)] = lit::<Real>(0.08333333333333333)
            * (m1
                * (l_p * l_p
                    * (lit::<Real>(1.0)
                        + cos_psi
                            * (cos_theta * sin_theta * sin_psi * sin_phi
                                * lit::<Real>(2.0)
                                - cos_psi * (lit::<Real>(1.0) - t4 - t0 * lit::<Real>(2.0)))
                        - t0)
                    + t2 * lit::<Real>(12.0)
                        * (lit::<Real>(1.0) - t5 * cos_psi * cos_psi)) + m2 * l_c * l_c);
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
        let t0 = l_p * l_p;
        let (sin_theta, cos_theta) = theta.sin_cos();
        let (sin_phi, cos_phi) = phi.sin_cos();
        let t1 = psi_dot * sin_phi;
        let (sin_psi, cos_psi) = psi.sin_cos();
        let t2 = alpha_dot * cos_psi * cos_phi;
        let t3 = t1 - theta_dot - t2 - cos_theta * cos_theta * (t1 - theta_dot - t2);
        let t4 = cos_theta * cos_theta;
        let t5 = lit::<Real>(1.0) - t4;
        let t6 = h0 * h0;
        let t7 = cos_phi * (t1 - t2) * t6 * lit::<Real>(12.0);
        let t8 = sin_theta * phi_dot;
        let t9 = cos_theta * psi_dot * cos_phi;
        let t10 = psi_dot * cos_phi;
        let t11 = sin_phi * alpha_dot * cos_psi;
        let t12 = t10 + t11;
        let t13 = cos_theta
            * (t8 - alpha_dot * (sin_theta * sin_psi + cos_theta * sin_phi * cos_psi)
                - t9) + t10 + t11;
        let t14 = m1 * t0 * lit::<Real>(0.08333333333333333) * t13;
        let t15 = theta_dot * sin_phi;
        let t16 = t1 - theta_dot;
        let t17 = phi_dot - alpha_dot * sin_psi;
        let t18 = cos_phi * cos_phi;
        let t19 = lit::<Real>(1.0) - t18;
        let t20 = cos_theta * phi_dot;
        let t21 = sin_theta * psi_dot * cos_phi;
        let t22 = t20 + t21
            - alpha_dot * (cos_theta * sin_psi - sin_theta * sin_phi * cos_psi);
        let t23 = phi_dot * t19;
        let t24 = lit::<Real>(2.0) - t18;
        let t25 = cos_theta
            * (cos_psi
                * (sin_phi * (t20 + t21)
                    - alpha_dot
                        * (sin_theta * cos_psi * (t18 - lit::<Real>(2.0))
                            + cos_theta * sin_phi * sin_psi * lit::<Real>(2.0)))
                + sin_psi * (t8 - t9) - sin_theta * alpha_dot);
        let t26 = sin_psi * phi_dot - alpha_dot;
        let t27 = cos_phi * t26 + psi_dot * sin_phi * cos_psi;
        let (sin_alpha, cos_alpha) = alpha.sin_cos();
        let t28 = sin_phi * cos_psi * phi_dot + psi_dot * cos_phi * sin_psi;
        let t29 = psi_dot * cos_psi * cos_phi;
        let t30 = sin_phi * t26 - t29;
        let mut matrix = SMatrix::<Real, 7, 7>::zeros();
        matrix[(0, 0)] = theta_dot * m1 * t0 * sin_theta * cos_theta
            * lit::<Real>(0.08333333333333333);
        matrix[(0, 1)] = m1 * lit::<Real>(0.08333333333333333)
            * (t7
                - l_p * l_p
                    * (cos_phi * t3
                        - alpha_dot
                            * (sin_theta * cos_theta * sin_phi * sin_psi
                                - cos_psi * t5)));
        matrix[(0, 2)] = t14;
        matrix[(0, 6)] = -m1 * lit::<Real>(0.08333333333333333)
            * (cos_psi * cos_phi * t6 * lit::<Real>(12.0) * t12
                - l_p * l_p
                    * (sin_theta * cos_theta * sin_psi * t16
                        - cos_psi
                            * (psi_dot * t5
                                - cos_phi
                                    * (psi_dot * cos_phi * t5
                                        - alpha_dot
                                            * (sin_theta * cos_theta * sin_psi
                                                - sin_phi * cos_psi * t5)) - theta_dot * sin_phi * t5)));
        matrix[(1, 0)] = m1 * lit::<Real>(0.08333333333333333)
            * (l_p * l_p
                * (cos_theta
                    * (sin_theta * sin_phi * t17
                        - cos_theta
                            * (cos_phi * (theta_dot + t1 - t2) + alpha_dot * cos_psi))
                    + alpha_dot * cos_psi * t19 + psi_dot * sin_phi * cos_phi) - t7);
        matrix[(1, 1)] = -m1 * lit::<Real>(0.08333333333333333) * cos_phi
            * (sin_phi * phi_dot * (t6 * lit::<Real>(12.0) - l_p * l_p * t5)
                + theta_dot * t0 * sin_theta * cos_theta * cos_phi);
        matrix[(1, 2)] = -m1 * t0 * cos_theta * lit::<Real>(0.08333333333333333)
            * cos_phi * t22;
        matrix[(1, 6)] = m1 * lit::<Real>(0.08333333333333333)
            * (cos_psi * t6 * lit::<Real>(12.0) * t17 * t18
                - l_p * l_p
                    * (cos_theta
                        * (sin_psi
                            * (sin_theta * sin_phi * phi_dot
                                - theta_dot * cos_theta * cos_phi)
                            - sin_theta * sin_phi * alpha_dot)
                        - cos_psi
                            * (t23
                                - cos_theta
                                    * (cos_theta * (t23 - alpha_dot * sin_psi * t24)
                                        + sin_theta * sin_phi
                                            * (theta_dot * cos_phi
                                                + alpha_dot * cos_psi * lit::<Real>(2.0)))
                                - alpha_dot * sin_psi * t19)));
        matrix[(2, 0)] = -t14;
        matrix[(2, 1)] = -m1 * t0 * lit::<Real>(0.08333333333333333) * cos_phi
            * (phi_dot - cos_theta * t22);
        matrix[(2, 6)] = m1 * t0 * lit::<Real>(0.08333333333333333)
            * (t25 - sin_phi * cos_psi * t17);
        matrix[(3, 0)] = m1 * h0 * (t27 * cos_alpha + sin_phi * t17 * sin_alpha);
        matrix[(3, 1)] = m1 * h0
            * (cos_alpha * t28 + alpha_dot * cos_psi * cos_phi * sin_alpha);
        matrix[(3, 6)] = -m1 * h0 * (sin_alpha * t30 + cos_phi * t17 * cos_alpha);
        matrix[(4, 0)] = m1 * h0 * (t27 * sin_alpha - sin_phi * t17 * cos_alpha);
        matrix[(4, 1)] = m1 * h0
            * (sin_alpha * t28 - alpha_dot * cos_psi * cos_phi * cos_alpha);
        matrix[(4, 6)] = -m1 * h0 * (cos_phi * t17 * sin_alpha - cos_alpha * t30);
        matrix[(5, 0)] = m1 * h0
            * (cos_psi * cos_phi * phi_dot - psi_dot * sin_phi * sin_psi);
        matrix[(5, 1)] = -m1 * h0 * (sin_phi * sin_psi * phi_dot - t29);
        matrix[(6, 0)] = -m1 * lit::<Real>(0.08333333333333333)
            * (cos_psi
                * (cos_phi * (l_p * l_p * t13 - t6 * lit::<Real>(12.0) * t12)
                    + psi_dot * t6 * lit::<Real>(12.0) + theta_dot * t0 * sin_phi * t4)
                + theta_dot * t0 * sin_theta * cos_theta * sin_psi);
        matrix[(6, 1)] = -m1 * lit::<Real>(0.08333333333333333)
            * (l_p * l_p
                * (cos_phi
                    * (cos_psi
                        * (cos_phi * phi_dot
                            - cos_theta
                                * (sin_theta * (psi_dot - t15)
                                    + cos_theta * cos_phi * phi_dot)) - t3 * sin_psi)
                    - alpha_dot
                        * (cos_psi
                            * (sin_psi * (lit::<Real>(1.0) - t4 * lit::<Real>(2.0))
                                + sin_theta * cos_theta * sin_phi * cos_psi
                                    * lit::<Real>(2.0)) - sin_theta * cos_theta * sin_phi))
                + t6 * lit::<Real>(12.0)
                    * (cos_psi * (t23 - alpha_dot * sin_psi * t18)
                        + psi_dot * sin_phi * cos_phi * sin_psi));
        matrix[(6, 2)] = -m1 * t0 * lit::<Real>(0.08333333333333333)
            * (t25 + sin_psi * t12);
        matrix[(6, 6)] = m1 * lit::<Real>(0.08333333333333333)
            * (l_p * l_p
                * (cos_psi
                    * (cos_theta
                        * (sin_psi
                            * (sin_theta * cos_phi * phi_dot
                                - cos_theta
                                    * (psi_dot * t24 - theta_dot * sin_phi * lit::<Real>(2.0)))
                            + cos_psi
                                * (sin_theta
                                    * (psi_dot * sin_phi * lit::<Real>(2.0) - theta_dot * t24)
                                    + cos_theta * sin_phi * cos_phi * phi_dot))
                        + sin_psi * (psi_dot * t19 - t15)
                        - sin_phi * cos_psi * cos_phi * phi_dot)
                    - sin_theta * cos_theta * t16)
                + cos_psi * cos_phi * t6 * lit::<Real>(12.0) * t28);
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
        let (sin_theta, cos_theta) = theta.sin_cos();
        let (sin_psi, cos_psi) = psi.sin_cos();
        let t0 = cos_psi
            * (b * cos_theta * lit::<Real>(2.0) - c * cos_psi
                - lit::<Real>(2.0) * a * cbeta);
        let t1 = lit::<Real>(2.0) * a * sbeta * sin_psi;
        let t2 = b * b;
        let t3 = a * a;
        let t4 = (c * (c + t0 - t1) + t3 - t2).sqrt();
        let t5 = (t3 + c * (c + t0 + t1) - t2).sqrt();
        let t6 = t4 + t5;
        let (sin_phi, cos_phi) = phi.sin_cos();
        let t7 = lit::<Real>(1.0) / t4;
        let t8 = lit::<Real>(1.0) / t5;
        let t9 = t7 + t8;
        let mut vector = SVector::<Real, 7>::zeros();
        vector[0] = cos_psi * t6 * m1 * g * sin_phi * lit::<Real>(0.5);
        vector[1] = m1 * g * lit::<Real>(0.5)
            * (c * cos_psi
                * (sin_psi * (b * cos_theta * t9 - c * cos_psi * t9 - a * cbeta * t9)
                    + cos_psi * a * sbeta * (t7 - t8)) + sin_psi * t6) * cos_phi;
        vector[2] = b * c * m1 * g * lit::<Real>(0.5) * t9 * cos_phi * cos_psi * cos_psi
            * sin_theta;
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
        let t0 = l_p * l_p;
        let (sin_theta, cos_theta) = theta.sin_cos();
        let t1 = cos_theta * cos_theta;
        let (sin_phi, cos_phi) = phi.sin_cos();
        let (sin_psi, cos_psi) = psi.sin_cos();
        let t2 = phi_dot * sin_psi - alpha_dot;
        let t3 = cos_phi * t2 + sin_phi * psi_dot * cos_psi;
        let (sin_alpha, cos_alpha) = alpha.sin_cos();
        let t4 = phi_dot - sin_psi * alpha_dot;
        let t5 = theta_dot * sin_phi;
        let t6 = theta_dot * lit::<Real>(2.0) * sin_phi;
        let t7 = psi_dot - t6;
        let t8 = sin_theta * cos_phi * phi_dot;
        let t9 = sin_phi * psi_dot;
        let t10 = t9 - theta_dot * lit::<Real>(2.0);
        let t11 = h0 * h0;
        let t12 = lit::<Real>(1.0) - t1;
        let t13 = phi_dot * sin_phi * cos_psi + cos_phi * sin_psi * psi_dot;
        let t14 = cos_phi * psi_dot * cos_psi;
        let t15 = t9 - theta_dot;
        let t16 = cos_phi * cos_phi;
        let t17 = sin_phi * t2 - t14;
        let t18 = lit::<Real>(2.0) - t16;
        let mut matrix = SMatrix::<Real, 7, 7>::zeros();
        matrix[(0, 0)] = theta_dot * m1 * t0 * sin_theta * cos_theta
            * lit::<Real>(0.16666666666666666);
        matrix[(0, 1)] = m1 * t0
            * (theta_dot * (lit::<Real>(1.0) - t1 * lit::<Real>(2.0)) * cos_phi
                + sin_theta * cos_theta * phi_dot * sin_phi)
            * lit::<Real>(0.08333333333333333);
        matrix[(1, 0)] = matrix[(0, 1)];
        matrix[(0, 3)] = m1 * (t3 * cos_alpha + sin_phi * t4 * sin_alpha) * h0;
        matrix[(3, 0)] = matrix[(0, 3)];
        matrix[(0, 4)] = m1 * h0 * (t3 * sin_alpha - sin_phi * cos_alpha * t4);
        matrix[(4, 0)] = matrix[(0, 4)];
        matrix[(0, 5)] = m1 * h0
            * (cos_phi * phi_dot * cos_psi - sin_phi * sin_psi * psi_dot);
        matrix[(5, 0)] = matrix[(0, 5)];
        matrix[(0, 6)] = -m1 * lit::<Real>(0.08333333333333333)
            * (l_p * l_p
                * (cos_psi * (psi_dot + cos_theta * (t8 - cos_theta * t7) - t5)
                    - sin_theta * cos_theta * sin_psi * t10)
                + psi_dot * cos_psi * t11 * lit::<Real>(12.0));
        matrix[(6, 0)] = matrix[(0, 6)];
        matrix[(1, 1)] = -m1 * lit::<Real>(0.16666666666666666) * cos_phi
            * (phi_dot * sin_phi * (t11 * lit::<Real>(12.0) - l_p * l_p * t12)
                + theta_dot * t0 * sin_theta * cos_theta * cos_phi);
        matrix[(1, 2)] = -m1 * t0 * cos_phi * phi_dot * lit::<Real>(0.08333333333333333);
        matrix[(2, 1)] = matrix[(1, 2)];
        matrix[(1, 3)] = m1 * h0
            * (cos_alpha * t13 + cos_phi * alpha_dot * cos_psi * sin_alpha);
        matrix[(3, 1)] = matrix[(1, 3)];
        matrix[(1, 4)] = m1 * h0
            * (sin_alpha * t13 - cos_phi * alpha_dot * cos_psi * cos_alpha);
        matrix[(4, 1)] = matrix[(1, 4)];
        matrix[(1, 5)] = -m1 * h0 * (phi_dot * sin_phi * sin_psi - t14);
        matrix[(5, 1)] = matrix[(1, 5)];
        matrix[(1, 6)] = -m1 * lit::<Real>(0.08333333333333333)
            * (l_p * l_p
                * (cos_phi
                    * (lit::<Real>(2.0) * cos_phi * phi_dot * cos_psi
                        - cos_theta
                            * (cos_psi
                                * (sin_theta * t7
                                    + cos_theta * lit::<Real>(2.0) * cos_phi * phi_dot)
                                - cos_theta * sin_psi * t10) - sin_psi * t15)
                    + phi_dot
                        * (sin_theta * cos_theta * sin_phi * sin_psi - cos_psi * t12))
                + t11 * lit::<Real>(12.0)
                    * (phi_dot * cos_psi * (lit::<Real>(1.0) - lit::<Real>(2.0) * t16)
                        + cos_phi * sin_phi * sin_psi * psi_dot));
        matrix[(6, 1)] = matrix[(1, 6)];
        matrix[(2, 6)] = -m1 * t0 * lit::<Real>(0.08333333333333333) * t13;
        matrix[(6, 2)] = matrix[(2, 6)];
        matrix[(3, 6)] = -m1 * h0 * (sin_alpha * t17 + cos_phi * cos_alpha * t4);
        matrix[(6, 3)] = matrix[(3, 6)];
        matrix[(4, 6)] = -m1 * h0 * (cos_phi * t4 * sin_alpha - cos_alpha * t17);
        matrix[(6, 4)] = matrix[(4, 6)];
        matrix[(6, 6)] = m1 * lit::<Real>(0.16666666666666666)
            * (l_p * l_p
                * (cos_psi
                    * (cos_theta
                        * (sin_psi * (t8 - cos_theta * (psi_dot * t18 - t6))
                            + cos_psi
                                * (sin_theta
                                    * (lit::<Real>(2.0) * sin_phi * psi_dot - theta_dot * t18)
                                    + cos_theta * cos_phi * phi_dot * sin_phi))
                        + sin_psi * (psi_dot * (lit::<Real>(1.0) - t16) - t5)
                        - cos_phi * phi_dot * sin_phi * cos_psi)
                    - sin_theta * cos_theta * t15)
                + cos_phi * cos_psi * t11 * lit::<Real>(12.0) * t13);
        matrix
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
        let (sin_theta, cos_theta) = theta.sin_cos();
        let (sin_psi, cos_psi) = psi.sin_cos();
        let t0 = cos_psi
            * (b * cos_theta * lit::<Real>(2.0) - c * cos_psi
                - lit::<Real>(2.0) * a * cbeta);
        let t1 = lit::<Real>(2.0) * a * sbeta * sin_psi;
        let t2 = b * b;
        let t3 = a * a;
        let t4 = (c * (c + t0 - t1) + t3 - t2).sqrt();
        let t5 = (t3 + c * (c + t0 + t1) - t2).sqrt();
        let t6 = t4 + t5;
        let (sin_phi, cos_phi) = phi.sin_cos();
        let t7 = lit::<Real>(1.0) / t4;
        let t8 = lit::<Real>(1.0) / t5;
        let t9 = t7 + t8;
        let t10 = b * cos_theta * t9;
        let t11 = a * cbeta * t9;
        let t12 = t7 - t8;
        let t13 = cos_psi * cos_psi;
        let t14 = t7 * t7 * t7;
        let t15 = t8 * t8 * t8;
        let t16 = t14 + t15;
        let t17 = c * cos_psi * t16;
        let t18 = lit::<Real>(2.0) * a * cbeta * t16;
        let t19 = c * t16;
        let t20 = t14 - t15;
        let t21 = b * cos_theta * t16;
        let mut matrix = SMatrix::<Real, 7, 7>::zeros();
        matrix[(0, 0)] = cos_psi * t6 * m1 * g * cos_phi * lit::<Real>(0.5);
        matrix[(0, 1)] = -m1 * g * lit::<Real>(0.5)
            * (c * cos_psi
                * (sin_psi * (t10 - c * cos_psi * t9 - t11) + cos_psi * a * sbeta * t12)
                + sin_psi * t6) * sin_phi;
        matrix[(1, 0)] = matrix[(0, 1)];
        matrix[(0, 2)] = -b * c * m1 * g * lit::<Real>(0.5) * t9 * sin_phi * t13
            * sin_theta;
        matrix[(2, 0)] = matrix[(0, 2)];
        matrix[(1, 1)] = m1 * g * cos_phi * lit::<Real>(0.5)
            * (cos_psi * t6
                - c
                    * (lit::<Real>(2.0) * (t10 - t11)
                        - cos_psi
                            * (c
                                * (cos_psi
                                    * (cos_psi
                                        * (c
                                            * (cos_psi
                                                * (b * cos_theta * lit::<Real>(2.0) * t16 - t17 - t18) + t19
                                                - lit::<Real>(2.0) * a * sbeta * sin_psi * t20)
                                            + a
                                                * (b * cos_theta * lit::<Real>(2.0) * cbeta * t16
                                                    - a * (cbeta * cbeta * t16 - t16 * sbeta * sbeta))
                                            - b * b * t16 * cos_theta * cos_theta
                                            - t9 * lit::<Real>(4.0))
                                        - lit::<Real>(2.0)
                                            * (b * cos_theta * c * t16
                                                - a
                                                    * (cbeta * (t19 - a * sbeta * sin_psi * t20)
                                                        + b * cos_theta * sbeta * sin_psi * t20)))
                                    + b * cos_theta * (t21 - t18) + a * a * t16 * cbeta * cbeta
                                    + t9 * lit::<Real>(3.0))
                                + lit::<Real>(3.0)
                                    * (b * cos_theta * cos_psi * t9
                                        - a * (cos_psi * cbeta * t9 + sbeta * sin_psi * t12)))));
        matrix[(1, 2)] = -b * c * cos_psi * m1 * g * cos_phi * lit::<Real>(0.5)
            * sin_theta
            * (lit::<Real>(2.0) * sin_psi * t9
                - c * cos_psi
                    * (sin_psi * (t21 - t17 - a * cbeta * t16)
                        + cos_psi * a * sbeta * t20));
        matrix[(2, 1)] = matrix[(1, 2)];
        matrix[(2, 2)] = b * c * m1 * g * cos_phi * lit::<Real>(0.5) * t13
            * (cos_theta * t9
                - b * c * cos_psi * (cos_theta * cos_theta * t16 - t14 - t15));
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
        let t0 = cos_theta * cos_theta;
        let t1 = lit::<Real>(1.0) - t0;
        let (sin_phi, cos_phi) = phi.sin_cos();
        let t2 = t1 * cos_phi * cos_phi;
        let (sin_psi, cos_psi) = psi.sin_cos();
        let (sin_alpha, cos_alpha) = alpha.sin_cos();
        let t3 = cos_alpha * x_dot + sin_alpha * y_dot;
        let t4 = x_dot * x_dot;
        let t5 = y_dot * y_dot;
        let t6 = z_dot * z_dot;
        -((alpha_dot
            * ((cos_psi
                * (lit::<Real>(2.0)
                    * (sin_phi
                        * (t1 * cos_phi * psi_dot + cos_theta * sin_theta * phi_dot)
                        - cos_phi * theta_dot)
                    - (cos_theta * lit::<Real>(2.0) * sin_psi * sin_phi * sin_theta
                        - (lit::<Real>(1.0) - t2 - t0 * lit::<Real>(2.0)) * cos_psi)
                        * alpha_dot)
                + lit::<Real>(2.0) * sin_psi
                    * (t1 * phi_dot - cos_theta * cos_phi * sin_theta * psi_dot)
                - t1 * alpha_dot) * l_p * l_p
                + h0
                    * ((lit::<Real>(2.0)
                        * (sin_psi * phi_dot - cos_phi * cos_psi * sin_phi * psi_dot)
                        - alpha_dot
                            * (lit::<Real>(1.0) - cos_psi * cos_psi * cos_phi * cos_phi))
                        * h0
                        - lit::<Real>(2.0)
                            * ((cos_phi * sin_psi * sin_alpha - sin_phi * cos_alpha)
                                * x_dot
                                - (sin_phi * sin_alpha + cos_phi * sin_psi * cos_alpha)
                                    * y_dot)) * lit::<Real>(12.0))
            + h0 * lit::<Real>(12.0)
                * (cos_phi * psi_dot
                    * (lit::<Real>(2.0) * cos_psi * t3 - cos_phi * psi_dot * h0
                        - lit::<Real>(2.0) * sin_psi * z_dot)
                    - phi_dot
                        * (lit::<Real>(2.0) * sin_phi * (sin_psi * t3 + cos_psi * z_dot)
                            + phi_dot * h0
                            - cos_phi * lit::<Real>(2.0)
                                * (sin_alpha * x_dot - cos_alpha * y_dot)))
            + l_p * l_p
                * (psi_dot
                    * (lit::<Real>(2.0)
                        * (cos_theta * cos_phi * sin_theta * phi_dot
                            + sin_phi * theta_dot) - psi_dot * (lit::<Real>(1.0) - t2))
                    - t1 * phi_dot * phi_dot - theta_dot * theta_dot)
            - lit::<Real>(12.0) * (t4 + t5 + t6)) * m1
            - (lit::<Real>(12.0) * t4 + lit::<Real>(12.0) * t5 + lit::<Real>(12.0) * t6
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
        let cos_theta = theta.cos();
        let (sin_psi, cos_psi) = psi.sin_cos();
        let t0 = cos_psi
            * (b * cos_theta * lit::<Real>(2.0) - c * cos_psi
                - lit::<Real>(2.0) * a * cbeta);
        let t1 = lit::<Real>(2.0) * a * sbeta * sin_psi;
        let t2 = b * b;
        let t3 = a * a;
        let cos_phi = phi.cos();
        ((lit::<Real>(2.0) * z
            - cos_psi
                * ((c * (c + t0 - t1) + t3 - t2).sqrt()
                    + (t3 + c * (c + t0 + t1) - t2).sqrt()) * cos_phi) * m1
            + lit::<Real>(2.0) * z * m2) * g * lit::<Real>(0.5)
    }
}
