// @generated from models/overhead_crane_3d.toml by `cargo run --release -p build-tools -- generate`.
// Do not edit: change the model file and regenerate. `cargo run --release -p build-tools -- check` fails while this file is stale.

//! 3D overhead crane (trolley, bridge, spherical payload pendulum).
//!
//! Source: Laus, Moreno, de Pieri, Castelan: Passivity based control of a 3D overhead crane, eqs. (1)-(7), Table 1.
//!
//! Generated from `models/overhead_crane_3d.toml`.

#![allow(non_snake_case, clippy::all)]

use crate::runtime::{lit, CoordinateInfo, Interval, LagrangianModel, ParameterInfo};
use nalgebra::{RealField, SMatrix, SVector};

/// Parameters, with the source's values as defaults.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params<Real> {
    /// cable length (Table 1) (unit: m).
    pub R: Real,
    /// trolley mass (Table 1) (unit: kg).
    pub m_t: Real,
    /// bridge mass (Table 1) (unit: kg).
    pub m_b: Real,
    /// payload mass (Table 1) (unit: kg).
    pub m_p: Real,
    /// payload moment of inertia (Table 1) (unit: kg m^2).
    pub I_p: Real,
    /// acceleration due to gravity (Table 1) (unit: m/s^2).
    pub g: Real,
}

impl Default for Params<f64> {
    fn default() -> Self {
        <OverheadCrane3d as LagrangianModel<
            4,
        >>::params_from_values(&[2.5, 23.0, 190.0, 160.0, 1.5, 9.81])
            .expect("one default per parameter")
    }
}

/// 3D overhead crane (trolley, bridge, spherical payload pendulum) (`models/overhead_crane_3d.toml`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OverheadCrane3d;

impl LagrangianModel<4> for OverheadCrane3d {
    type Params<Real: RealField + Copy> = Params<Real>;
    const ID: &'static str = "overhead_crane_3d";
    const NAME: &'static str = stringify!(OverheadCrane3d);
    const TITLE: &'static str = "3D overhead crane (trolley, bridge, spherical payload pendulum)";
    const SOURCE: &'static str = "Laus, Moreno, de Pieri, Castelan: Passivity based control of a 3D overhead crane, eqs. (1)-(7), Table 1";
    const COORDINATES: &'static [CoordinateInfo] = &[
        CoordinateInfo {
            name: "x",
            unit: "m",
            doc: "trolley position (cable attachment point) along x_w",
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
            doc: "bridge position (cable attachment point) along y_w",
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
            doc: "cable angle alpha (Fig. 1a), assumption 9",
            actuated: false,
            domain: Interval {
                lower: Some(-3.141592653589793),
                upper: Some(3.141592653589793),
                lower_inclusive: false,
                upper_inclusive: false,
                text: "abs(alpha) < pi",
            },
        },
        CoordinateInfo {
            name: "beta",
            unit: "rad",
            doc: "cable angle beta out of the x-z plane (Fig. 1a), assumption 9",
            actuated: false,
            domain: Interval {
                lower: Some(-3.141592653589793),
                upper: Some(3.141592653589793),
                lower_inclusive: false,
                upper_inclusive: false,
                text: "abs(beta) < pi",
            },
        },
    ];
    const PARAMETERS: &'static [ParameterInfo] = &[
        ParameterInfo {
            name: "R",
            unit: "m",
            doc: "cable length (Table 1)",
            default: 2.5,
        },
        ParameterInfo {
            name: "m_t",
            unit: "kg",
            doc: "trolley mass (Table 1)",
            default: 23.0,
        },
        ParameterInfo {
            name: "m_b",
            unit: "kg",
            doc: "bridge mass (Table 1)",
            default: 190.0,
        },
        ParameterInfo {
            name: "m_p",
            unit: "kg",
            doc: "payload mass (Table 1)",
            default: 160.0,
        },
        ParameterInfo {
            name: "I_p",
            unit: "kg m^2",
            doc: "payload moment of inertia (Table 1)",
            default: 1.5,
        },
        ParameterInfo {
            name: "g",
            unit: "m/s^2",
            doc: "acceleration due to gravity (Table 1)",
            default: 9.81,
        },
    ];
    fn params_from_values<Real: RealField + Copy>(
        values: &[Real],
    ) -> Option<Params<Real>> {
        if values.len() != 6 {
            return None;
        }
        let R = values[0];
        let m_t = values[1];
        let m_b = values[2];
        let m_p = values[3];
        let I_p = values[4];
        let g = values[5];
        Some(Params { R, m_t, m_b, m_p, I_p, g })
    }

    fn params_values<Real: RealField + Copy>(params: &Params<Real>) -> Vec<Real> {
        vec![params.R, params.m_t, params.m_b, params.m_p, params.I_p, params.g]
    }

    fn mass_matrix<Real: RealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
    ) -> SMatrix<Real, 4, 4> {
        let alpha = q[2];
        let beta = q[3];
        let R = params.R;
        let m_t = params.m_t;
        let m_b = params.m_b;
        let m_p = params.m_p;
        let I_p = params.I_p;
        let (sin_beta, cos_beta) = beta.sin_cos();
        let (sin_alpha, cos_alpha) = alpha.sin_cos();
        let t0 = R * R;
        let mut matrix = SMatrix::<Real, 4, 4>::zeros();
        matrix[(0, 0)] = m_t + m_p;
        matrix[(0, 2)] = m_p * R * cos_beta * cos_alpha;
        matrix[(2, 0)] = matrix[(0, 2)];
        matrix[(0, 3)] = -m_p * R * sin_beta * sin_alpha;
        matrix[(3, 0)] = matrix[(0, 3)];
        matrix[(1, 1)] = m_t + m_p + m_b;
        matrix[(1, 3)] = m_p * R * cos_beta;
        matrix[(3, 1)] = matrix[(1, 3)];
        matrix[(2, 2)] = m_p * t0 * cos_beta * cos_beta + I_p;
        matrix[(3, 3)] = I_p + m_p * t0;
        matrix
    }

    fn coriolis_matrix<Real: RealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
        qd: &SVector<Real, 4>,
    ) -> SMatrix<Real, 4, 4> {
        let alpha = q[2];
        let beta = q[3];
        let alpha_dot = qd[2];
        let beta_dot = qd[3];
        let R = params.R;
        let m_p = params.m_p;
        let (sin_beta, cos_beta) = beta.sin_cos();
        let (sin_alpha, cos_alpha) = alpha.sin_cos();
        let t0 = R * R;
        let t1 = alpha_dot * cos_beta * sin_beta * m_p * t0;
        let mut matrix = SMatrix::<Real, 4, 4>::zeros();
        matrix[(0, 2)] = -(alpha_dot * cos_beta * sin_alpha
            + beta_dot * sin_beta * cos_alpha) * R * m_p;
        matrix[(0, 3)] = -R * m_p
            * (alpha_dot * sin_beta * cos_alpha + cos_beta * sin_alpha * beta_dot);
        matrix[(1, 3)] = -beta_dot * sin_beta * R * m_p;
        matrix[(2, 2)] = -cos_beta * beta_dot * sin_beta * m_p * t0;
        matrix[(2, 3)] = -t1;
        matrix[(3, 2)] = t1;
        matrix
    }

    fn gravity_vector<Real: RealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
    ) -> SVector<Real, 4> {
        let alpha = q[2];
        let beta = q[3];
        let R = params.R;
        let m_p = params.m_p;
        let g = params.g;
        let (sin_beta, cos_beta) = beta.sin_cos();
        let (sin_alpha, cos_alpha) = alpha.sin_cos();
        let mut vector = SVector::<Real, 4>::zeros();
        vector[2] = R * m_p * g * cos_beta * sin_alpha;
        vector[3] = R * m_p * g * sin_beta * cos_alpha;
        vector
    }

    fn mass_matrix_dot<Real: RealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
        qd: &SVector<Real, 4>,
    ) -> SMatrix<Real, 4, 4> {
        let alpha = q[2];
        let beta = q[3];
        let alpha_dot = qd[2];
        let beta_dot = qd[3];
        let R = params.R;
        let m_p = params.m_p;
        let (sin_beta, cos_beta) = beta.sin_cos();
        let (sin_alpha, cos_alpha) = alpha.sin_cos();
        let mut matrix = SMatrix::<Real, 4, 4>::zeros();
        matrix[(0, 2)] = -(alpha_dot * cos_beta * sin_alpha
            + beta_dot * sin_beta * cos_alpha) * R * m_p;
        matrix[(2, 0)] = matrix[(0, 2)];
        matrix[(0, 3)] = -R * m_p
            * (alpha_dot * sin_beta * cos_alpha + cos_beta * sin_alpha * beta_dot);
        matrix[(3, 0)] = matrix[(0, 3)];
        matrix[(1, 3)] = -beta_dot * sin_beta * R * m_p;
        matrix[(3, 1)] = matrix[(1, 3)];
        matrix[(2, 2)] = -cos_beta * beta_dot * sin_beta * m_p * R * R
            * lit::<Real>(2.0);
        matrix
    }

    fn gravity_jacobian<Real: RealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
    ) -> SMatrix<Real, 4, 4> {
        let alpha = q[2];
        let beta = q[3];
        let R = params.R;
        let m_p = params.m_p;
        let g = params.g;
        let (sin_beta, cos_beta) = beta.sin_cos();
        let (sin_alpha, cos_alpha) = alpha.sin_cos();
        let t0 = R * m_p * g * cos_beta * cos_alpha;
        let mut matrix = SMatrix::<Real, 4, 4>::zeros();
        matrix[(2, 2)] = t0;
        matrix[(2, 3)] = -R * m_p * g * sin_beta * sin_alpha;
        matrix[(3, 2)] = matrix[(2, 3)];
        matrix[(3, 3)] = t0;
        matrix
    }

    fn kinetic_energy<Real: RealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
        qd: &SVector<Real, 4>,
    ) -> Real {
        let alpha = q[2];
        let beta = q[3];
        let x_dot = qd[0];
        let y_dot = qd[1];
        let alpha_dot = qd[2];
        let beta_dot = qd[3];
        let R = params.R;
        let m_t = params.m_t;
        let m_b = params.m_b;
        let m_p = params.m_p;
        let I_p = params.I_p;
        let (sin_beta, cos_beta) = beta.sin_cos();
        let (sin_alpha, cos_alpha) = alpha.sin_cos();
        let t0 = x_dot * x_dot;
        ((R
            * (cos_beta * alpha_dot
                * (x_dot * lit::<Real>(2.0) * cos_alpha + cos_beta * R * alpha_dot)
                - beta_dot
                    * (x_dot * sin_beta * sin_alpha * lit::<Real>(2.0)
                        - lit::<Real>(2.0) * y_dot * cos_beta - beta_dot * R)) + t0
            + y_dot * y_dot) * m_p + y_dot * y_dot * (m_t + m_b)
            + (alpha_dot * alpha_dot + beta_dot * beta_dot) * I_p + t0 * m_t)
            * lit::<Real>(0.5)
    }

    fn potential_energy<Real: RealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
    ) -> Real {
        let alpha = q[2];
        let beta = q[3];
        let R = params.R;
        let m_p = params.m_p;
        let g = params.g;
        let cos_beta = beta.cos();
        let cos_alpha = alpha.cos();
        (lit::<Real>(1.0) - cos_beta * cos_alpha) * R * m_p * g
    }
}
