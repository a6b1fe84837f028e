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
        let t0 = h0 * h0;
        let t1 = l_p * l_p;
        let (sin_theta, cos_theta) = theta.sin_cos();
        let t2 = sin_theta * sin_theta;
        let (sin_phi, cos_phi) = phi.sin_cos();
        let (sin_alpha, cos_alpha) = alpha.sin_cos();
        let (sin_psi, cos_psi) = psi.sin_cos();
        let t3 = cos_phi * cos_phi;
        let t4 = m1 + m2;
        let mut matrix = SMatrix::<Real, 7, 7>::zeros();
        matrix[(0, 0)] = (t0 * lit::<Real>(12.0) + t1 * t2) * m1
            * lit::<Real>(0.08333333333333333);
        matrix[(0, 1)] = -t1 * sin_theta * m1 * lit::<Real>(0.08333333333333333)
            * cos_phi * cos_theta;
        matrix[(1, 0)] = matrix[(0, 1)];
        matrix[(0, 3)] = -h0 * m1
            * (cos_phi * sin_alpha - cos_alpha * sin_psi * sin_phi);
        matrix[(3, 0)] = matrix[(0, 3)];
        matrix[(0, 4)] = h0 * m1 * (sin_alpha * sin_psi * sin_phi + cos_phi * cos_alpha);
        matrix[(4, 0)] = matrix[(0, 4)];
        matrix[(0, 5)] = h0 * m1 * sin_phi * cos_psi;
        matrix[(5, 0)] = matrix[(0, 5)];
        matrix[(0, 6)] = -m1 * lit::<Real>(0.08333333333333333)
            * (l_p * l_p * sin_theta
                * (sin_theta * sin_psi + cos_theta * sin_phi * cos_psi)
                + t0 * lit::<Real>(12.0) * sin_psi);
        matrix[(6, 0)] = matrix[(0, 6)];
        matrix[(1, 1)] = m1 * lit::<Real>(0.08333333333333333)
            * (l_p * l_p * (lit::<Real>(1.0) - t2 * t3) + t0 * lit::<Real>(12.0) * t3);
        matrix[(1, 2)] = -t1 * m1 * lit::<Real>(0.08333333333333333) * sin_phi;
        matrix[(2, 1)] = matrix[(1, 2)];
        matrix[(1, 3)] = -h0 * m1 * cos_phi * cos_alpha * cos_psi;
        matrix[(3, 1)] = matrix[(1, 3)];
        matrix[(1, 4)] = -h0 * m1 * cos_phi * sin_alpha * cos_psi;
        matrix[(4, 1)] = matrix[(1, 4)];
        matrix[(1, 5)] = h0 * m1 * cos_phi * sin_psi;
        matrix[(5, 1)] = matrix[(1, 5)];
        matrix[(1, 6)] = m1 * lit::<Real>(0.08333333333333333) * cos_phi
            * (l_p * l_p * sin_theta
                * (cos_theta * sin_psi - sin_theta * sin_phi * cos_psi)
                + t0 * lit::<Real>(12.0) * sin_phi * cos_psi);
        matrix[(6, 1)] = matrix[(1, 6)];
        matrix[(2, 2)] = t1 * m1 * lit::<Real>(0.08333333333333333);
        matrix[(2, 6)] = t1 * m1 * lit::<Real>(0.08333333333333333) * cos_phi * cos_psi;
        matrix[(6, 2)] = matrix[(2, 6)];
        matrix[(3, 3)] = t4;
        matrix[(3, 6)] = h0 * m1 * (cos_phi * sin_alpha * sin_psi - cos_alpha * sin_phi);
        matrix[(6, 3)] = matrix[(3, 6)];
        matrix[(4, 4)] = t4;
        matrix[(4, 6)] = -h0 * m1
            * (sin_alpha * sin_phi + cos_phi * cos_alpha * sin_psi);
        matrix[(6, 4)] = matrix[(4, 6)];
        matrix[(5, 5)] = t4;
        matrix[(6, 6)] = lit::<Real>(0.08333333333333333)
            * (m1
                * (l_p * l_p
                    * (t2
                        + cos_psi
                            * (cos_psi
                                * (lit::<Real>(1.0)
                                    + sin_theta * sin_theta * (t3 - lit::<Real>(2.0)))
                                + sin_theta * cos_theta * sin_psi * sin_phi
                                    * lit::<Real>(2.0)))
                    + t0 * lit::<Real>(12.0)
                        * (lit::<Real>(1.0) - t3 * cos_psi * cos_psi)) + m2 * l_c * l_c);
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
        let (sin_psi, cos_psi) = psi.sin_cos();
        let (sin_phi, cos_phi) = phi.sin_cos();
        let t1 = cos_theta * sin_psi - sin_theta * cos_psi * sin_phi;
        let t2 = h0 * h0;
        let t3 = sin_theta * sin_theta;
        let t4 = t2 * lit::<Real>(12.0) - t0 * t3;
        let t5 = cos_theta * phi_dot;
        let t6 = sin_theta * psi_dot * cos_phi;
        let t7 = t5 + t6 - t1 * alpha_dot;
        let t8 = m1 * t0 * sin_theta * lit::<Real>(0.08333333333333333) * t7;
        let t9 = sin_phi * psi_dot;
        let t10 = cos_psi * alpha_dot * cos_phi;
        let t11 = t9 - t10;
        let t12 = t9 - theta_dot;
        let t13 = sin_phi * sin_phi;
        let t14 = lit::<Real>(1.0) - t13;
        let t15 = cos_phi * cos_phi;
        let t16 = cos_theta
            * (cos_psi
                * (sin_phi * (t5 + t6)
                    - alpha_dot
                        * (sin_theta * cos_psi * (t15 - lit::<Real>(2.0))
                            + cos_theta * sin_psi * sin_phi * lit::<Real>(2.0)))
                + sin_psi * (sin_theta * phi_dot - cos_theta * psi_dot * cos_phi)
                - sin_theta * alpha_dot);
        let t17 = sin_psi * alpha_dot;
        let t18 = phi_dot - t17;
        let t19 = sin_psi * phi_dot - alpha_dot;
        let t20 = cos_phi * t19 + cos_psi * sin_phi * psi_dot;
        let (sin_alpha, cos_alpha) = alpha.sin_cos();
        let t21 = cos_psi * sin_phi * phi_dot + sin_psi * psi_dot * cos_phi;
        let t22 = cos_psi * psi_dot * cos_phi;
        let t23 = sin_phi * t19 - t22;
        let t24 = theta_dot * sin_phi;
        let t25 = psi_dot - t24;
        let t26 = lit::<Real>(2.0) - t15;
        let mut matrix = SMatrix::<Real, 7, 7>::zeros();
        matrix[(0, 0)] = theta_dot * m1 * t0 * sin_theta * cos_theta
            * lit::<Real>(0.08333333333333333);
        matrix[(0, 1)] = m1 * lit::<Real>(0.08333333333333333)
            * (sin_phi
                * ((l_p * l_p * sin_theta * t1
                    + cos_psi * sin_phi * t2 * lit::<Real>(12.0)) * alpha_dot
                    + t4 * psi_dot * cos_phi) + theta_dot * t0 * t3 * cos_phi
                - cos_psi * t2 * lit::<Real>(12.0) * alpha_dot);
        matrix[(0, 2)] = t8;
        matrix[(0, 6)] = -m1 * lit::<Real>(0.08333333333333333)
            * (cos_psi
                * (t2 * lit::<Real>(12.0) * psi_dot
                    + t0 * sin_theta * cos_theta * sin_psi * alpha_dot * cos_phi
                    - sin_phi
                        * (t2 * lit::<Real>(12.0) * t11
                            - l_p * l_p * t3 * (t9 - theta_dot - t10)))
                - t0 * sin_theta * cos_theta * sin_psi * t12);
        matrix[(1, 0)] = m1 * lit::<Real>(0.08333333333333333)
            * (l_p * l_p
                * (sin_theta * (sin_phi * t7 + theta_dot * sin_theta * cos_phi)
                    - theta_dot * cos_phi)
                - t2 * lit::<Real>(12.0)
                    * (sin_phi * psi_dot * cos_phi - cos_psi * alpha_dot * t14));
        matrix[(1, 1)] = -m1 * lit::<Real>(0.08333333333333333) * cos_phi
            * (sin_phi * t4 * phi_dot
                + theta_dot * t0 * sin_theta * cos_theta * cos_phi);
        matrix[(1, 2)] = -m1 * t0 * cos_theta * lit::<Real>(0.08333333333333333)
            * cos_phi * t7;
        matrix[(1, 6)] = m1 * lit::<Real>(0.08333333333333333)
            * (cos_psi
                * (phi_dot * (h0 * h0 * lit::<Real>(12.0) * t14 + t0 * t3 * t13)
                    - alpha_dot
                        * (sin_psi
                            * (t2 * lit::<Real>(12.0) * t14
                                - l_p * l_p
                                    * (lit::<Real>(1.0)
                                        - sin_theta * sin_theta * (lit::<Real>(1.0) + t13)))
                            + t0 * sin_theta * cos_theta * cos_psi * sin_phi
                                * lit::<Real>(2.0))
                    - theta_dot * t0 * sin_theta * cos_theta * sin_phi * cos_phi)
                - t0 * cos_theta
                    * (sin_psi
                        * (sin_theta * sin_phi * phi_dot
                            - theta_dot * cos_theta * cos_phi)
                        - sin_theta * sin_phi * alpha_dot));
        matrix[(2, 0)] = -t8;
        matrix[(2, 1)] = -m1 * t0 * lit::<Real>(0.08333333333333333) * cos_phi
            * (phi_dot - cos_theta * t7);
        matrix[(2, 6)] = m1 * t0 * lit::<Real>(0.08333333333333333)
            * (t16 - cos_psi * sin_phi * t18);
        matrix[(3, 0)] = m1 * h0 * (t20 * cos_alpha + sin_phi * t18 * sin_alpha);
        matrix[(3, 1)] = m1 * h0
            * (cos_alpha * t21 + cos_psi * alpha_dot * cos_phi * sin_alpha);
        matrix[(3, 6)] = -m1 * h0 * (sin_alpha * t23 + cos_phi * t18 * cos_alpha);
        matrix[(4, 0)] = m1 * h0 * (t20 * sin_alpha - sin_phi * t18 * cos_alpha);
        matrix[(4, 1)] = m1 * h0
            * (sin_alpha * t21 - cos_psi * alpha_dot * cos_phi * cos_alpha);
        matrix[(4, 6)] = -m1 * h0 * (cos_phi * t18 * sin_alpha - cos_alpha * t23);
        matrix[(5, 0)] = m1 * h0
            * (cos_psi * cos_phi * phi_dot - sin_psi * sin_phi * psi_dot);
        matrix[(5, 1)] = -m1 * h0 * (sin_psi * sin_phi * phi_dot - t22);
        matrix[(6, 0)] = -m1 * lit::<Real>(0.08333333333333333)
            * (cos_psi
                * (l_p * l_p
                    * (sin_theta * (cos_phi * t7 - theta_dot * sin_theta * sin_phi)
                        + t24) + sin_phi * t2 * lit::<Real>(12.0) * t11)
                + theta_dot * t0 * sin_theta * cos_theta * sin_psi);
        matrix[(6, 1)] = -m1 * lit::<Real>(0.08333333333333333)
            * (l_p * l_p
                * (sin_theta
                    * (cos_psi
                        * (cos_phi
                            * (sin_theta * cos_phi * (phi_dot + t17) - cos_theta * t25)
                            - alpha_dot * lit::<Real>(2.0)
                                * (sin_theta * sin_psi + cos_theta * cos_psi * sin_phi))
                        + cos_theta * sin_phi * alpha_dot
                        - sin_theta * sin_psi * cos_phi * t12)
                    + sin_psi * cos_psi * alpha_dot)
                + t2 * lit::<Real>(12.0)
                    * (cos_psi * (phi_dot * t13 - sin_psi * alpha_dot * t15)
                        + sin_psi * sin_phi * psi_dot * cos_phi));
        matrix[(6, 2)] = -m1 * t0 * lit::<Real>(0.08333333333333333)
            * (t16 + sin_psi * (psi_dot * cos_phi + cos_psi * sin_phi * alpha_dot));
        matrix[(6, 6)] = m1 * lit::<Real>(0.08333333333333333)
            * (l_p * l_p
                * (cos_psi
                    * (sin_theta
                        * (sin_psi
                            * (sin_theta
                                * (psi_dot * t26 - theta_dot * sin_phi * lit::<Real>(2.0))
                                + cos_theta * cos_phi * phi_dot)
                            - cos_psi
                                * (sin_theta * sin_phi * cos_phi * phi_dot
                                    - cos_theta
                                        * (sin_phi * psi_dot * lit::<Real>(2.0) - theta_dot * t26)))
                        - sin_psi * t25) - sin_theta * cos_theta * t12)
                + cos_psi * t2 * lit::<Real>(12.0) * cos_phi * t21);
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
        let t0 = cbeta * cos_psi;
        let t1 = sbeta * sin_psi;
        let (sin_theta, cos_theta) = theta.sin_cos();
        let t2 = cos_psi * lit::<Real>(2.0) * b * cos_theta;
        let t3 = c * sin_psi * sin_psi;
        let t4 = b * b;
        let t5 = a * a;
        let t6 = (c * (t2 + t3 - (t0 + t1) * lit::<Real>(2.0) * a) + t5 - t4).sqrt();
        let t7 = (t5 + c * (t2 + t3 - lit::<Real>(2.0) * a * (t0 - t1)) - t4).sqrt();
        let t8 = t6 + t7;
        let (sin_phi, cos_phi) = phi.sin_cos();
        let t9 = lit::<Real>(1.0) / t6;
        let t10 = lit::<Real>(1.0) / t7;
        let t11 = t9 + t10;
        let mut vector = SVector::<Real, 7>::zeros();
        vector[0] = cos_psi * t8 * m1 * g * sin_phi * lit::<Real>(0.5);
        vector[1] = m1 * g * lit::<Real>(0.5)
            * (cos_psi * c
                * (sin_psi * (b * cos_theta * t11 - cos_psi * c * t11 - cbeta * a * t11)
                    + cos_psi * sbeta * a * (t9 - t10)) + sin_psi * t8) * cos_phi;
        vector[2] = b * c * m1 * g * lit::<Real>(0.5) * t11 * cos_phi * cos_psi * cos_psi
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
        let (sin_phi, cos_phi) = phi.sin_cos();
        let (sin_psi, cos_psi) = psi.sin_cos();
        let t1 = phi_dot * sin_psi - alpha_dot;
        let t2 = cos_phi * t1 + sin_phi * psi_dot * cos_psi;
        let (sin_alpha, cos_alpha) = alpha.sin_cos();
        let t3 = phi_dot - sin_psi * alpha_dot;
        let t4 = theta_dot * lit::<Real>(2.0) * sin_phi;
        let t5 = psi_dot - t4;
        let t6 = cos_theta * cos_phi * phi_dot;
        let t7 = sin_phi * psi_dot;
        let t8 = t7 - theta_dot * lit::<Real>(2.0);
        let t9 = h0 * h0;
        let t10 = phi_dot * sin_phi * cos_psi + cos_phi * sin_psi * psi_dot;
        let t11 = cos_phi * psi_dot * cos_psi;
        let t12 = cos_phi * cos_phi;
        let t13 = sin_phi * t1 - t11;
        let t14 = lit::<Real>(2.0) - t12;
        let mut matrix = SMatrix::<Real, 7, 7>::zeros();
        matrix[(0, 0)] = theta_dot * m1 * t0 * sin_theta * cos_theta
            * lit::<Real>(0.16666666666666666);
        matrix[(0, 1)] = m1 * t0
            * (theta_dot * (lit::<Real>(1.0) - cos_theta * cos_theta * lit::<Real>(2.0))
                * cos_phi + sin_theta * cos_theta * phi_dot * sin_phi)
            * lit::<Real>(0.08333333333333333);
        matrix[(1, 0)] = matrix[(0, 1)];
        matrix[(0, 3)] = m1 * (t2 * cos_alpha + sin_phi * t3 * sin_alpha) * h0;
        matrix[(3, 0)] = matrix[(0, 3)];
        matrix[(0, 4)] = m1 * h0 * (t2 * sin_alpha - sin_phi * cos_alpha * t3);
        matrix[(4, 0)] = matrix[(0, 4)];
        matrix[(0, 5)] = m1 * h0
            * (cos_phi * phi_dot * cos_psi - sin_phi * sin_psi * psi_dot);
        matrix[(5, 0)] = matrix[(0, 5)];
        matrix[(0, 6)] = -m1 * lit::<Real>(0.08333333333333333)
            * (l_p * l_p
                * (sin_theta
                    * (cos_psi * (sin_theta * t5 + t6) - cos_theta * sin_psi * t8)
                    + theta_dot * sin_phi * cos_psi)
                + psi_dot * cos_psi * t9 * lit::<Real>(12.0));
        matrix[(6, 0)] = matrix[(0, 6)];
        matrix[(1, 1)] = -m1 * lit::<Real>(0.16666666666666666) * cos_phi
            * (phi_dot * sin_phi * (t9 * lit::<Real>(12.0) - t0 * sin_theta * sin_theta)
                + theta_dot * t0 * sin_theta * cos_theta * cos_phi);
        matrix[(1, 2)] = -m1 * t0 * cos_phi * phi_dot * lit::<Real>(0.08333333333333333);
        matrix[(2, 1)] = matrix[(1, 2)];
        matrix[(1, 3)] = m1 * h0
            * (cos_alpha * t10 + cos_phi * alpha_dot * cos_psi * sin_alpha);
        matrix[(3, 1)] = matrix[(1, 3)];
        matrix[(1, 4)] = m1 * h0
            * (sin_alpha * t10 - cos_phi * alpha_dot * cos_psi * cos_alpha);
        matrix[(4, 1)] = matrix[(1, 4)];
        matrix[(1, 5)] = -m1 * h0 * (phi_dot * sin_phi * sin_psi - t11);
        matrix[(5, 1)] = matrix[(1, 5)];
        matrix[(1, 6)] = -m1 * lit::<Real>(0.08333333333333333)
            * (l_p * l_p
                * (sin_theta
                    * (cos_phi
                        * (cos_psi
                            * (sin_theta * lit::<Real>(2.0) * cos_phi * phi_dot
                                - cos_theta * t5) - sin_theta * sin_psi * t8)
                        + phi_dot
                            * (cos_theta * sin_phi * sin_psi - sin_theta * cos_psi))
                    - theta_dot * cos_phi * sin_psi)
                + t9 * lit::<Real>(12.0)
                    * (phi_dot * cos_psi * (lit::<Real>(1.0) - lit::<Real>(2.0) * t12)
                        + cos_phi * sin_phi * sin_psi * psi_dot));
        matrix[(6, 1)] = matrix[(1, 6)];
        matrix[(2, 6)] = -m1 * t0 * lit::<Real>(0.08333333333333333) * t10;
        matrix[(6, 2)] = matrix[(2, 6)];
        matrix[(3, 6)] = -m1 * h0 * (sin_alpha * t13 + cos_phi * cos_alpha * t3);
        matrix[(6, 3)] = matrix[(3, 6)];
        matrix[(4, 6)] = -m1 * h0 * (cos_phi * t3 * sin_alpha - cos_alpha * t13);
        matrix[(6, 4)] = matrix[(4, 6)];
        matrix[(6, 6)] = m1 * lit::<Real>(0.16666666666666666)
            * (l_p * l_p
                * (cos_psi
                    * (sin_theta
                        * (sin_psi * (t6 + sin_theta * (psi_dot * t14 - t4))
                            - cos_psi
                                * (sin_theta * cos_phi * phi_dot * sin_phi
                                    - cos_theta
                                        * (lit::<Real>(2.0) * sin_phi * psi_dot - theta_dot * t14)))
                        - sin_psi * (psi_dot - theta_dot * sin_phi))
                    - sin_theta * cos_theta * (t7 - theta_dot))
                + cos_phi * cos_psi * t9 * lit::<Real>(12.0) * t10);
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
        let (sin_psi, cos_psi) = psi.sin_cos();
        let t0 = cbeta * cos_psi;
        let t1 = sbeta * sin_psi;
        let (sin_theta, cos_theta) = theta.sin_cos();
        let t2 = cos_psi * lit::<Real>(2.0) * b * cos_theta;
        let t3 = c * sin_psi * sin_psi;
        let t4 = b * b;
        let t5 = a * a;
        let t6 = (c * (t2 + t3 - (t0 + t1) * lit::<Real>(2.0) * a) + t5 - t4).sqrt();
        let t7 = (t5 + c * (t2 + t3 - lit::<Real>(2.0) * a * (t0 - t1)) - t4).sqrt();
        let t8 = t6 + t7;
        let (sin_phi, cos_phi) = phi.sin_cos();
        let t9 = lit::<Real>(1.0) / t6;
        let t10 = lit::<Real>(1.0) / t7;
        let t11 = t9 + t10;
        let t12 = b * cos_theta * t11;
        let t13 = cbeta * a * t11;
        let t14 = t9 - t10;
        let t15 = cos_psi * cos_psi;
        let t16 = t9 * t9 * t9;
        let t17 = t10 * t10 * t10;
        let t18 = t16 + t17;
        let t19 = t16 - t17;
        let t20 = sbeta * sbeta;
        let mut matrix = SMatrix::<Real, 7, 7>::zeros();
        matrix[(0, 0)] = cos_psi * t8 * m1 * g * cos_phi * lit::<Real>(0.5);
        matrix[(0, 1)] = -m1 * g * lit::<Real>(0.5)
            * (cos_psi * c
                * (sin_psi * (t12 - cos_psi * c * t11 - t13) + cos_psi * sbeta * a * t14)
                + sin_psi * t8) * sin_phi;
        matrix[(1, 0)] = matrix[(0, 1)];
        matrix[(0, 2)] = -b * c * m1 * g * lit::<Real>(0.5) * t11 * sin_phi * t15
            * sin_theta;
        matrix[(2, 0)] = matrix[(0, 2)];
        matrix[(1, 1)] = m1 * g * cos_phi * lit::<Real>(0.5)
            * (cos_psi * t8
                - c
                    * (cos_psi
                        * (c
                            * (t9 + t10
                                + sin_psi
                                    * (sin_psi
                                        * (c
                                            * (c * (sin_psi * sin_psi * t18 - t16 - t17)
                                                + lit::<Real>(2.0)
                                                    * (cos_psi * b * cos_theta * t18
                                                        - a * (cbeta * cos_psi * t18 + sbeta * sin_psi * t19)))
                                            + a
                                                * (cbeta * lit::<Real>(2.0) * b * cos_theta * t18
                                                    - a * (cbeta * cbeta * t18 - t18 * t20))
                                            - b * b * t18 * cos_theta * cos_theta
                                            - t11 * lit::<Real>(4.0))
                                        - sbeta * lit::<Real>(2.0) * a
                                            * (cos_psi * (b * cos_theta * t19 - cbeta * a * t19)
                                                - c * t19)) - a * a * t18 * t20)
                            - (cos_psi * b * cos_theta * t11
                                - a * (cbeta * cos_psi * t11 + sbeta * sin_psi * t14))
                                * lit::<Real>(3.0)) + lit::<Real>(2.0) * (t12 - t13)));
        matrix[(1, 2)] = -cos_psi * b * c * m1 * g * cos_phi * lit::<Real>(0.5)
            * sin_theta
            * (sin_psi * lit::<Real>(2.0) * t11
                - cos_psi * c
                    * (sin_psi
                        * (b * cos_theta * t18 - cos_psi * c * t18 - cbeta * a * t18)
                        + cos_psi * sbeta * a * t19));
        matrix[(2, 1)] = matrix[(1, 2)];
        matrix[(2, 2)] = b * c * m1 * g * cos_phi * lit::<Real>(0.5) * t15
            * (cos_theta * t11 + cos_psi * b * c * t18 * sin_theta * sin_theta);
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
        let (sin_phi, cos_phi) = phi.sin_cos();
        let t0 = cos_phi * cos_phi;
        let (sin_theta, cos_theta) = theta.sin_cos();
        let (sin_psi, cos_psi) = psi.sin_cos();
        let (sin_alpha, cos_alpha) = alpha.sin_cos();
        let t1 = cos_alpha * x_dot + sin_alpha * y_dot;
        let t2 = sin_theta * sin_theta;
        let t3 = x_dot * x_dot;
        let t4 = y_dot * y_dot;
        let t5 = z_dot * z_dot;
        -((alpha_dot
            * ((sin_theta
                * (cos_psi
                    * (lit::<Real>(2.0) * sin_phi
                        * (cos_theta * phi_dot + cos_phi * sin_theta * psi_dot)
                        - ((t0 - lit::<Real>(2.0)) * sin_theta * cos_psi
                            + lit::<Real>(2.0) * sin_psi * sin_phi * cos_theta)
                            * alpha_dot)
                    + lit::<Real>(2.0) * sin_psi
                        * (sin_theta * phi_dot - cos_phi * cos_theta * psi_dot)
                    - sin_theta * alpha_dot)
                - cos_psi
                    * (lit::<Real>(2.0) * cos_phi * theta_dot + cos_psi * alpha_dot))
                * l_p * l_p
                + h0
                    * ((lit::<Real>(2.0)
                        * (sin_psi * phi_dot - cos_phi * cos_psi * sin_phi * psi_dot)
                        - alpha_dot * (lit::<Real>(1.0) - t0 * cos_psi * cos_psi)) * h0
                        - lit::<Real>(2.0)
                            * ((cos_phi * sin_psi * sin_alpha - sin_phi * cos_alpha)
                                * x_dot
                                - (sin_phi * sin_alpha + cos_phi * sin_psi * cos_alpha)
                                    * y_dot)) * lit::<Real>(12.0))
            + h0 * lit::<Real>(12.0)
                * (cos_phi * psi_dot
                    * (lit::<Real>(2.0) * cos_psi * t1 - cos_phi * psi_dot * h0
                        - lit::<Real>(2.0) * sin_psi * z_dot)
                    - phi_dot
                        * (lit::<Real>(2.0) * sin_phi * (sin_psi * t1 + cos_psi * z_dot)
                            + phi_dot * h0
                            - lit::<Real>(2.0) * cos_phi
                                * (sin_alpha * x_dot - cos_alpha * y_dot)))
            + l_p * l_p
                * (psi_dot
                    * (lit::<Real>(2.0)
                        * (cos_phi * sin_theta * cos_theta * phi_dot
                            + sin_phi * theta_dot)
                        - psi_dot * (lit::<Real>(1.0) - t0 * t2))
                    - t2 * phi_dot * phi_dot - theta_dot * theta_dot)
            - lit::<Real>(12.0) * (t3 + t4 + t5)) * m1
            - (lit::<Real>(12.0) * t3 + lit::<Real>(12.0) * t4 + lit::<Real>(12.0) * t5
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
        let t0 = cbeta * cos_psi;
        let t1 = sbeta * sin_psi;
        let cos_theta = theta.cos();
        let t2 = cos_psi * lit::<Real>(2.0) * b * cos_theta;
        let t3 = c * sin_psi * sin_psi;
        let t4 = b * b;
        let t5 = a * a;
        let cos_phi = phi.cos();
        ((lit::<Real>(2.0) * z
            - cos_psi
                * ((c * (t2 + t3 - (t0 + t1) * lit::<Real>(2.0) * a) + t5 - t4).sqrt()
                    + (t5 + c * (t2 + t3 - lit::<Real>(2.0) * a * (t0 - t1)) - t4)
                        .sqrt()) * cos_phi) * m1 + lit::<Real>(2.0) * z * m2) * g
            * lit::<Real>(0.5)
    }
}
