// @generated from models/overhead_crane_3d.toml by `cargo run --release -p build-tools -- generate`.
// Do not edit: change the model file and regenerate. `cargo run --release -p build-tools -- check` fails while this file is stale.

//! 3D overhead crane (trolley, bridge, spherical payload pendulum).
//!
//! Source: Laus, Moreno, de Pieri, Castelan: Passivity based control of a 3D overhead crane, eqs. (1)-(7), Table 1.
//!
//! Generated from `models/overhead_crane_3d.toml`.
//!
//! # Equations of motion
//!
//! M(q) q̈ + C(q, q̇) q̇ + G(q) = τ(q, q̇, u) with q = (x, y, alpha, beta), as derived, before factoring (`x_dot` is the velocity of `x`; entries not listed are zero).
//!
//! M, the mass matrix (symmetric: its upper triangle):
//!
//! ```text
//! M[0][0] = m_t + m_p
//! M[0][2] = R*m_p*cos(beta)*cos(alpha)
//! M[0][3] = -R*m_p*sin(beta)*sin(alpha)
//! M[1][1] = m_t + m_b + m_p
//! M[1][3] = R*m_p*cos(beta)
//! M[2][2] = R^2*m_p*cos(beta)^2 + I_p
//! M[3][3] = R^2*m_p + I_p
//! ```
//!
//! C q̇, the Coriolis and centrifugal forces (C from Christoffel symbols):
//!
//! ```text
//! Cqd[0] = -2*alpha_dot*beta_dot*R*m_p*sin(beta)*cos(alpha)
//!          - alpha_dot^2*R*m_p*cos(beta)*sin(alpha) - beta_dot^2*R*m_p*cos(beta)*sin(alpha)
//! Cqd[1] = -beta_dot^2*R*m_p*sin(beta)
//! Cqd[2] = -2*alpha_dot*beta_dot*R^2*m_p*sin(beta)*cos(beta)
//! Cqd[3] = alpha_dot^2*R^2*m_p*sin(beta)*cos(beta)
//! ```
//!
//! G = ∂V/∂q, the gravity vector:
//!
//! ```text
//! G[2] = R*m_p*g*cos(beta)*sin(alpha)
//! G[3] = R*m_p*g*sin(beta)*cos(alpha)
//! ```
//!
//! B, the input map (row: coordinate, column: input):
//!
//! ```text
//! B[0][0] = 1
//! B[1][1] = 1
//! ```
//!
//! τ = B u + Q − ∂D/∂q̇, the generalized forces:
//!
//! ```text
//! tau[0] = u_x
//! tau[1] = u_y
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

/// The parameters as the functions take them: their values, read through `Deref`
/// (`params.m`) and never written, and what the functions compute from them alone,
/// computed once by [`Params::new`]. Changing a value means building `Params` again,
/// so nothing computed from the values can go stale.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params<Real> {
    values: ParameterValues<Real>,
    /// `p0 = m_t + m_p`
    p0: Real,
    /// `p1 = m_p*R`
    p1: Real,
    /// `p2 = m_t + m_p + m_b`
    p2: Real,
    /// `p3 = R^2`
    p3: Real,
    /// `p4 = I_p + m_p*R^2`
    p4: Real,
    /// `p5 = m_p*R*g`
    p5: Real,
    /// `p6 = m_p*R^2`
    p6: Real,
    /// `p7 = m_t + m_b`
    p7: Real,
    /// `p8 = 2*R`
    p8: Real,
    /// `p9 = 2*m_p*R`
    p9: Real,
}

impl<Real: SimdRealField + Copy> Params<Real> {
    /// The parameters from their values, with everything computed from them alone.
    pub fn new(values: ParameterValues<Real>) -> Self {
        let R = values.R;
        let m_t = values.m_t;
        let m_b = values.m_b;
        let m_p = values.m_p;
        let I_p = values.I_p;
        let g = values.g;
        let t0 = m_p * R;
        let t1 = R * R;
        let t2 = m_p * t1;
        Params {
            values,
            p0: m_t + m_p,
            p1: t0,
            p2: m_t + m_p + m_b,
            p3: t1,
            p4: I_p + t2,
            p5: t0 * g,
            p6: t2,
            p7: m_t + m_b,
            p8: R * lit::<Real>(2.0),
            p9: t0 * lit::<Real>(2.0),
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

/// 3D overhead crane (trolley, bridge, spherical payload pendulum) (`models/overhead_crane_3d.toml`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OverheadCrane3d;

impl LagrangianModel<4> for OverheadCrane3d {
    type Params<Real: SimdRealField + Copy> = Params<Real>;
    const ID: &'static str = "overhead_crane_3d";
    const NAME: &'static str = "OverheadCrane3d";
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
    const INPUTS: &'static [InputInfo] = &[
        InputInfo {
            name: "x",
            unit: "N",
            doc: "generalized force on `x` (`actuated = true`)",
            min: None,
            max: None,
            acts_on: Some(0),
        },
        InputInfo {
            name: "y",
            unit: "N",
            doc: "generalized force on `y` (`actuated = true`)",
            min: None,
            max: None,
            acts_on: Some(1),
        },
    ];
    const CHOLESKY_PATTERN: [[bool; 4]; 4] = [
        [true, false, true, true],
        [false, true, false, true],
        [true, false, true, true],
        [true, true, true, true],
    ];
    fn params_from_slice<Real: SimdRealField + Copy>(
        values: &[Real],
    ) -> Option<Params<Real>> {
        if values.len() != 6 {
            return None;
        }
        Some(
            Params::new(ParameterValues {
                R: values[0],
                m_t: values[1],
                m_b: values[2],
                m_p: values[3],
                I_p: values[4],
                g: values[5],
            }),
        )
    }

    fn params_to_vec<Real: SimdRealField + Copy>(params: &Params<Real>) -> Vec<Real> {
        vec![params.R, params.m_t, params.m_b, params.m_p, params.I_p, params.g]
    }

    fn mass_matrix<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
    ) -> SMatrix<Real, 4, 4> {
        let alpha = q[2];
        let beta = q[3];
        let m_p = params.m_p;
        let I_p = params.I_p;
        let p0 = params.p0;
        let p1 = params.p1;
        let p2 = params.p2;
        let p3 = params.p3;
        let p4 = params.p4;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let mut mass = zeros::<Real, 4, 4>();
        mass[(0, 0)] = p0;
        mass[(0, 2)] = cos_beta * cos_alpha * p1;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = -p1 * sin_beta * sin_alpha;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(1, 1)] = p2;
        mass[(1, 3)] = cos_beta * p1;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(2, 2)] = m_p * p3 * cos_beta * cos_beta + I_p;
        mass[(3, 3)] = p4;
        mass
    }

    fn coriolis_matrix<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
        qd: &SVector<Real, 4>,
    ) -> SMatrix<Real, 4, 4> {
        let alpha = q[2];
        let beta = q[3];
        let alpha_dot = qd[2];
        let beta_dot = qd[3];
        let m_p = params.m_p;
        let p1 = params.p1;
        let p3 = params.p3;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let t0 = p1 * cos_beta * sin_alpha;
        let t1 = sin_beta * beta_dot;
        let t2 = p1 * cos_alpha;
        let t3 = alpha_dot * sin_beta;
        let t4 = p3 * cos_beta * m_p;
        let t5 = t3 * t4;
        let mut coriolis = zeros::<Real, 4, 4>();
        coriolis[(0, 2)] = -(alpha_dot * t0 + t1 * t2);
        coriolis[(0, 3)] = -(t2 * t3 + t0 * beta_dot);
        coriolis[(1, 3)] = -p1 * t1;
        coriolis[(2, 2)] = -t1 * t4;
        coriolis[(2, 3)] = -t5;
        coriolis[(3, 2)] = t5;
        coriolis
    }

    fn gravity_vector<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
    ) -> SVector<Real, 4> {
        let alpha = q[2];
        let beta = q[3];
        let p5 = params.p5;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let mut gravity = zeros::<Real, 4, 1>();
        gravity[2] = cos_beta * sin_alpha * p5;
        gravity[3] = p5 * sin_beta * cos_alpha;
        gravity
    }

    fn mass_matrix_dot<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
        qd: &SVector<Real, 4>,
    ) -> SMatrix<Real, 4, 4> {
        let alpha = q[2];
        let beta = q[3];
        let alpha_dot = qd[2];
        let beta_dot = qd[3];
        let m_p = params.m_p;
        let p1 = params.p1;
        let p3 = params.p3;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let t0 = cos_beta * sin_alpha;
        let t1 = beta_dot * sin_beta;
        let mut mass_dot = zeros::<Real, 4, 4>();
        mass_dot[(0, 2)] = -(alpha_dot * t0 + cos_alpha * t1) * p1;
        mass_dot[(2, 0)] = mass_dot[(0, 2)];
        mass_dot[(0, 3)] = -p1 * (alpha_dot * cos_alpha * sin_beta + t0 * beta_dot);
        mass_dot[(3, 0)] = mass_dot[(0, 3)];
        mass_dot[(1, 3)] = -t1 * p1;
        mass_dot[(3, 1)] = mass_dot[(1, 3)];
        mass_dot[(2, 2)] = -cos_beta * t1 * m_p * p3 * lit::<Real>(2.0);
        mass_dot
    }

    fn mass_coriolis_gravity<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
        qd: &SVector<Real, 4>,
    ) -> ::crane_models::runtime::MassCoriolisGravity<Real, 4> {
        let alpha = q[2];
        let beta = q[3];
        let alpha_dot = qd[2];
        let beta_dot = qd[3];
        let I_p = params.I_p;
        let g = params.g;
        let p0 = params.p0;
        let p1 = params.p1;
        let p2 = params.p2;
        let p4 = params.p4;
        let p6 = params.p6;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t0 = cos_beta * p1;
        let t1 = p1 * sin_beta;
        let t2 = t0 * sin_alpha;
        let t3 = cos_alpha * t1;
        let t4 = p6 * cos_beta * sin_beta;
        let t5 = alpha_dot * t4;
        let mut mass = zeros::<Real, 4, 4>();
        mass[(0, 0)] = p0;
        mass[(0, 2)] = cos_alpha * t0;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = -sin_alpha * t1;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(1, 1)] = p2;
        mass[(1, 3)] = t0;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(2, 2)] = cos_beta * cos_beta * p6 + I_p;
        mass[(3, 3)] = p4;
        let mut coriolis = zeros::<Real, 4, 4>();
        coriolis[(0, 2)] = -(alpha_dot * t2 + beta_dot * t3);
        coriolis[(0, 3)] = -(alpha_dot * t3 + t2 * beta_dot);
        coriolis[(1, 3)] = -t1 * beta_dot;
        coriolis[(2, 2)] = -beta_dot * t4;
        coriolis[(2, 3)] = -t5;
        coriolis[(3, 2)] = t5;
        let mut gravity = zeros::<Real, 4, 1>();
        gravity[2] = t2 * g;
        gravity[3] = t3 * g;
        ::crane_models::runtime::MassCoriolisGravity {
            mass_matrix: mass,
            coriolis_matrix: coriolis,
            gravity_vector: gravity,
        }
    }

    fn mass_coriolis_force_gravity<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
        qd: &SVector<Real, 4>,
    ) -> ::crane_models::runtime::MassCoriolisForceGravity<Real, 4> {
        let alpha = q[2];
        let beta = q[3];
        let alpha_dot = qd[2];
        let beta_dot = qd[3];
        let I_p = params.I_p;
        let g = params.g;
        let p0 = params.p0;
        let p1 = params.p1;
        let p2 = params.p2;
        let p4 = params.p4;
        let p6 = params.p6;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let t0 = p1 * sin_beta;
        let t1 = cos_beta * sin_alpha;
        let t2 = beta_dot * lit::<Real>(2.0);
        let t3 = beta_dot * beta_dot;
        let t4 = p6 * cos_beta * sin_beta;
        let mut mass = zeros::<Real, 4, 4>();
        mass[(0, 0)] = p0;
        mass[(0, 2)] = cos_beta * cos_alpha * p1;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = -sin_alpha * t0;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(1, 1)] = p2;
        mass[(1, 3)] = cos_beta * p1;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(2, 2)] = cos_beta * cos_beta * p6 + I_p;
        mass[(3, 3)] = p4;
        let mut coriolis_force = zeros::<Real, 4, 1>();
        coriolis_force[0] = -p1
            * (alpha_dot * (alpha_dot * t1 + cos_alpha * sin_beta * t2) + t1 * t3);
        coriolis_force[1] = -t0 * t3;
        coriolis_force[2] = -alpha_dot * t2 * t4;
        coriolis_force[3] = t4 * alpha_dot * alpha_dot;
        let mut gravity = zeros::<Real, 4, 1>();
        gravity[2] = p1 * t1 * g;
        gravity[3] = cos_alpha * t0 * g;
        ::crane_models::runtime::MassCoriolisForceGravity {
            mass_matrix: mass,
            coriolis_force: coriolis_force,
            gravity_vector: gravity,
        }
    }

    fn gravity_jacobian<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
    ) -> SMatrix<Real, 4, 4> {
        let alpha = q[2];
        let beta = q[3];
        let p5 = params.p5;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let t0 = cos_beta * cos_alpha * p5;
        let mut stiffness = zeros::<Real, 4, 4>();
        stiffness[(2, 2)] = t0;
        stiffness[(2, 3)] = -p5 * sin_beta * sin_alpha;
        stiffness[(3, 2)] = stiffness[(2, 3)];
        stiffness[(3, 3)] = t0;
        stiffness
    }

    fn kinetic_energy<Real: SimdRealField + Copy>(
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
        let m_p = params.m_p;
        let I_p = params.I_p;
        let p7 = params.p7;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t0 = cos_beta * alpha_dot;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let t1 = x_dot * lit::<Real>(2.0);
        let t2 = x_dot * x_dot;
        ((R
            * (t0 * (cos_alpha * t1 + R * t0)
                - beta_dot
                    * (t1 * sin_beta * sin_alpha - cos_beta * lit::<Real>(2.0) * y_dot
                        - R * beta_dot)) + t2 + y_dot * y_dot) * m_p + y_dot * y_dot * p7
            + (alpha_dot * alpha_dot + beta_dot * beta_dot) * I_p + t2 * m_t)
            * lit::<Real>(0.5)
    }

    fn potential_energy<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
    ) -> Real {
        let alpha = q[2];
        let beta = q[3];
        let R = params.R;
        let m_p = params.m_p;
        let g = params.g;
        let cos_beta = beta.simd_cos();
        let cos_alpha = alpha.simd_cos();
        (lit::<Real>(1.0) - cos_beta * cos_alpha) * R * m_p * g
    }

    fn inverse_dynamics<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
        qd: &SVector<Real, 4>,
        qdd: &SVector<Real, 4>,
    ) -> SVector<Real, 4> {
        let alpha = q[2];
        let beta = q[3];
        let alpha_dot = qd[2];
        let beta_dot = qd[3];
        let x_ddot = qdd[0];
        let y_ddot = qdd[1];
        let alpha_ddot = qdd[2];
        let beta_ddot = qdd[3];
        let R = params.R;
        let m_t = params.m_t;
        let m_p = params.m_p;
        let I_p = params.I_p;
        let g = params.g;
        let p7 = params.p7;
        let t0 = alpha_dot * alpha_dot;
        let t1 = beta_dot * beta_dot;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t2 = lit::<Real>(2.0) * alpha_dot * beta_dot;
        let t3 = cos_beta * R;
        let mut tau = zeros::<Real, 4, 1>();
        tau[0] = -(((((t0 + t1) * sin_alpha - cos_alpha * alpha_ddot) * cos_beta
            + (cos_alpha * t2 + sin_alpha * beta_ddot) * sin_beta) * R - x_ddot) * m_p
            - x_ddot * m_t);
        tau[1] = -(m_p * (R * (t1 * sin_beta - cos_beta * beta_ddot) - y_ddot)
            - y_ddot * p7);
        tau[2] = -(m_p
            * (R * (t2 * sin_beta - alpha_ddot * cos_beta) - sin_alpha * g
                - cos_alpha * x_ddot) * t3 - alpha_ddot * I_p);
        tau[3] = R * m_p
            * (sin_beta * (t0 * t3 + cos_alpha * g - sin_alpha * x_ddot) + beta_ddot * R
                + cos_beta * y_ddot) + beta_ddot * I_p;
        tau
    }

    fn inverse_dynamics_derivatives<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
        qd: &SVector<Real, 4>,
        qdd: &SVector<Real, 4>,
    ) -> ::crane_models::runtime::StateJacobians<Real, 4> {
        let alpha = q[2];
        let beta = q[3];
        let alpha_dot = qd[2];
        let beta_dot = qd[3];
        let x_ddot = qdd[0];
        let y_ddot = qdd[1];
        let alpha_ddot = qdd[2];
        let beta_ddot = qdd[3];
        let R = params.R;
        let g = params.g;
        let p1 = params.p1;
        let p6 = params.p6;
        let p8 = params.p8;
        let p9 = params.p9;
        let t0 = beta_dot * lit::<Real>(2.0);
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let t1 = alpha_dot * sin_alpha;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t2 = alpha_dot * alpha_dot;
        let t3 = beta_dot * beta_dot;
        let t4 = t2 + t3;
        let t5 = alpha_dot * cos_alpha;
        let t6 = cos_alpha * g;
        let t7 = sin_alpha * x_ddot;
        let t8 = sin_beta * cos_beta;
        let t9 = sin_alpha * g + cos_alpha * x_ddot;
        let t10 = sin_beta * p1;
        let t11 = t8 * p6;
        let t12 = lit::<Real>(2.0) * alpha_dot * t11;
        let mut dtau_dq = zeros::<Real, 4, 4>();
        dtau_dq[(0, 2)] = ((t0 * t1 - cos_alpha * beta_ddot) * sin_beta
            - (cos_alpha * t4 + sin_alpha * alpha_ddot) * cos_beta) * p1;
        dtau_dq[(0, 3)] = -p1
            * (cos_beta * (t0 * t5 + sin_alpha * beta_ddot)
                - sin_beta * (sin_alpha * t4 - cos_alpha * alpha_ddot));
        dtau_dq[(1, 3)] = -p1 * (t3 * cos_beta + beta_ddot * sin_beta);
        dtau_dq[(2, 2)] = cos_beta * p1 * (t6 - t7);
        dtau_dq[(2, 3)] = p1
            * ((beta_dot * alpha_dot
                * (lit::<Real>(1.0) - lit::<Real>(2.0) * cos_beta * cos_beta)
                - alpha_ddot * t8) * p8 - sin_beta * t9);
        dtau_dq[(3, 2)] = -t9 * t10;
        dtau_dq[(3, 3)] = -p1
            * (t2 * R + sin_beta * y_ddot - cos_beta * (t6 + t2 * cos_beta * p8 - t7));
        let mut dtau_dqd = zeros::<Real, 4, 4>();
        dtau_dqd[(0, 2)] = -(t1 * cos_beta + beta_dot * cos_alpha * sin_beta) * p9;
        dtau_dqd[(0, 3)] = -p9 * (sin_beta * t5 + beta_dot * sin_alpha * cos_beta);
        dtau_dqd[(1, 3)] = -t0 * t10;
        dtau_dqd[(2, 2)] = -t0 * t11;
        dtau_dqd[(2, 3)] = -t12;
        dtau_dqd[(3, 2)] = t12;
        ::crane_models::runtime::StateJacobians {
            by_coordinates: dtau_dq,
            by_velocities: dtau_dqd,
        }
    }

    fn input_matrix<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 4>,
    ) -> DMatrix<Real> {
        let mut input = DMatrix::<Real>::zeros(4, 2);
        input[(0, 0)] = lit::<Real>(1.0);
        input[(1, 1)] = lit::<Real>(1.0);
        input
    }

    fn generalized_forces<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 4>,
        _qd: &SVector<Real, 4>,
        u: &[Real],
    ) -> Result<SVector<Real, 4>, ModelError> {
        if u.len() != 2 {
            return Err(ModelError::WrongLength {
                what: "u",
                expected: 2,
                found: u.len(),
            });
        }
        let mut forces = zeros::<Real, 4, 1>();
        forces[0] = u[0];
        forces[1] = u[1];
        Ok(forces)
    }

    fn generalized_forces_derivatives<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 4>,
        _qd: &SVector<Real, 4>,
        u: &[Real],
    ) -> Result<::crane_models::runtime::StateJacobians<Real, 4>, ModelError> {
        if u.len() != 2 {
            return Err(ModelError::WrongLength {
                what: "u",
                expected: 2,
                found: u.len(),
            });
        }
        let dforces_dq = zeros::<Real, 4, 4>();
        let dforces_dqd = zeros::<Real, 4, 4>();
        Ok(::crane_models::runtime::StateJacobians {
            by_coordinates: dforces_dq,
            by_velocities: dforces_dqd,
        })
    }

    fn dissipation<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 4>,
        _qd: &SVector<Real, 4>,
    ) -> Real {
        lit::<Real>(0.0)
    }

    fn damping_matrix<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 4>,
    ) -> SMatrix<Real, 4, 4> {
        let damping = zeros::<Real, 4, 4>();
        damping
    }

    fn forward_dynamics_derivatives<Real: RealField + SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
        qd: &SVector<Real, 4>,
        tau: &SVector<Real, 4>,
    ) -> Result<ForwardDynamicsDerivatives<Real, 4>, ModelError> {
        let alpha = q[2];
        let beta = q[3];
        let alpha_dot = qd[2];
        let beta_dot = qd[3];
        let R = params.R;
        let I_p = params.I_p;
        let g = params.g;
        let p0 = params.p0;
        let p1 = params.p1;
        let p2 = params.p2;
        let p4 = params.p4;
        let p6 = params.p6;
        let p8 = params.p8;
        let p9 = params.p9;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t0 = cos_beta * p1;
        let t1 = p1 * sin_beta;
        let t2 = cos_beta * cos_beta;
        let t3 = cos_beta * sin_alpha;
        let t4 = alpha_dot * t3;
        let t5 = beta_dot * lit::<Real>(2.0);
        let t6 = cos_alpha * sin_beta;
        let t7 = beta_dot * beta_dot;
        let t8 = cos_beta * sin_beta;
        let t9 = p6 * t8;
        let t10 = alpha_dot * t5;
        let t11 = alpha_dot * alpha_dot;
        let t12 = t7 + t11;
        let t13 = cos_alpha * g;
        let t14 = alpha_dot * lit::<Real>(2.0) * t9;
        let mut mass = zeros::<Real, 4, 4>();
        mass[(0, 0)] = p0;
        mass[(0, 2)] = cos_alpha * t0;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = -sin_alpha * t1;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(1, 1)] = p2;
        mass[(1, 3)] = t0;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(2, 2)] = t2 * p6 + I_p;
        mass[(3, 3)] = p4;
        let mut coriolis_force = zeros::<Real, 4, 1>();
        coriolis_force[0] = -p1 * (alpha_dot * (t4 + t5 * t6) + t3 * t7);
        coriolis_force[1] = -t1 * t7;
        coriolis_force[2] = -t9 * t10;
        coriolis_force[3] = t9 * t11;
        let mut gravity = zeros::<Real, 4, 1>();
        gravity[2] = p1 * t3 * g;
        gravity[3] = cos_alpha * t1 * g;
        let (qdd, mass_factor) = ::crane_models::runtime::solve_accelerations(
            &mass,
            &coriolis_force,
            &gravity,
            tau,
            &Self::CHOLESKY_PATTERN,
        )?;
        let x_ddot = qdd[0];
        let y_ddot = qdd[1];
        let alpha_ddot = qdd[2];
        let beta_ddot = qdd[3];
        let t15 = sin_alpha * x_ddot;
        let t16 = sin_alpha * g + cos_alpha * x_ddot;
        let mut dtau_dq = zeros::<Real, 4, 4>();
        dtau_dq[(0, 2)] = p1
            * (sin_beta * (sin_alpha * t10 - cos_alpha * beta_ddot)
                - cos_beta * (cos_alpha * t12 + sin_alpha * alpha_ddot));
        dtau_dq[(0, 3)] = -p1
            * (cos_beta * (cos_alpha * t10 + sin_alpha * beta_ddot)
                - sin_beta * (sin_alpha * t12 - cos_alpha * alpha_ddot));
        dtau_dq[(1, 3)] = -p1 * (cos_beta * t7 + sin_beta * beta_ddot);
        dtau_dq[(2, 2)] = t0 * (t13 - t15);
        dtau_dq[(2, 3)] = p1
            * ((alpha_dot * beta_dot * (lit::<Real>(1.0) - t2 * lit::<Real>(2.0))
                - t8 * alpha_ddot) * p8 - sin_beta * t16);
        dtau_dq[(3, 2)] = -t1 * t16;
        dtau_dq[(3, 3)] = -p1
            * (t11 * R + sin_beta * y_ddot
                - cos_beta * (t13 + cos_beta * t11 * p8 - t15));
        let mut dtau_dqd = zeros::<Real, 4, 4>();
        dtau_dqd[(0, 2)] = -(t4 + beta_dot * t6) * p9;
        dtau_dqd[(0, 3)] = -p9 * (alpha_dot * t6 + t3 * beta_dot);
        dtau_dqd[(1, 3)] = -t1 * t5;
        dtau_dqd[(2, 2)] = -t5 * t9;
        dtau_dqd[(2, 3)] = -t14;
        dtau_dqd[(3, 2)] = t14;
        ForwardDynamicsDerivatives::from_inverse_dynamics_derivatives(
            qdd,
            mass_factor,
            &dtau_dq,
            &dtau_dqd,
        )
    }
}
