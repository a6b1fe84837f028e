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
    LagrangianModel, ModelError, ParameterInfo, visual, zeros,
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
    /// `p3490 = m_t + m_p`
    p3490: Real,
    /// `p63927 = m_p*R`
    p63927: Real,
    /// `p86549 = m_t + m_p + m_b`
    p86549: Real,
    /// `p21209 = R^2`
    p21209: Real,
    /// `p26198 = I_p + m_p*R^2`
    p26198: Real,
    /// `p11424 = m_p*R*g`
    p11424: Real,
    /// `p66907 = m_p*R^2`
    p66907: Real,
    /// `p95692 = m_t + m_b`
    p95692: Real,
    /// `p76621 = 2*R`
    p76621: Real,
    /// `p91871 = 2*m_p*R`
    p91871: Real,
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
        let t30087 = m_p * R;
        let t64141 = R * R;
        let t48037 = m_p * t64141;
        Params {
            values,
            p3490: m_t + m_p,
            p63927: t30087,
            p86549: m_t + m_p + m_b,
            p21209: t64141,
            p26198: I_p + t48037,
            p11424: t30087 * g,
            p66907: t48037,
            p95692: m_t + m_b,
            p76621: R * lit::<Real>(2.0),
            p91871: t30087 * lit::<Real>(2.0),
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
    const VISUAL: visual::Scene = visual::Scene {
        points: &["trolley", "payload"],
        links: &[
            visual::Link {
                name: "cable",
                from: 0,
                to: 1,
                kind: visual::LinkKind::Rope,
                radius: Some(visual::Size::Metres(0.02)),
            },
        ],
        bodies: &[
            visual::Body {
                name: "trolley",
                at: 0,
                shape: visual::Shape::Box(
                    Some([
                        visual::Size::Metres(0.6),
                        visual::Size::Metres(0.5),
                        visual::Size::Metres(0.25),
                    ]),
                ),
            },
            visual::Body {
                name: "payload",
                at: 1,
                shape: visual::Shape::Box(
                    Some([
                        visual::Size::Metres(0.5),
                        visual::Size::Metres(0.5),
                        visual::Size::Metres(0.4),
                    ]),
                ),
            },
        ],
        trace: Some(1),
    };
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
        let p3490 = params.p3490;
        let p63927 = params.p63927;
        let p86549 = params.p86549;
        let p21209 = params.p21209;
        let p26198 = params.p26198;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let mut mass = zeros::<Real, 4, 4>();
        mass[(0, 0)] = p3490;
        mass[(0, 2)] = cos_beta * cos_alpha * p63927;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = -p63927 * sin_beta * sin_alpha;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(1, 1)] = p86549;
        mass[(1, 3)] = cos_beta * p63927;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(2, 2)] = m_p * p21209 * cos_beta * cos_beta + I_p;
        mass[(3, 3)] = p26198;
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
        let p63927 = params.p63927;
        let p21209 = params.p21209;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let t59971 = p63927 * cos_beta * sin_alpha;
        let t95212 = sin_beta * beta_dot;
        let t16050 = p63927 * cos_alpha;
        let t51882 = alpha_dot * sin_beta;
        let t60727 = p21209 * cos_beta * m_p;
        let t76989 = t51882 * t60727;
        let mut coriolis = zeros::<Real, 4, 4>();
        coriolis[(0, 2)] = -(alpha_dot * t59971 + t95212 * t16050);
        coriolis[(0, 3)] = -(t16050 * t51882 + t59971 * beta_dot);
        coriolis[(1, 3)] = -p63927 * t95212;
        coriolis[(2, 2)] = -t95212 * t60727;
        coriolis[(2, 3)] = -t76989;
        coriolis[(3, 2)] = t76989;
        coriolis
    }

    fn gravity_vector<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
    ) -> SVector<Real, 4> {
        let alpha = q[2];
        let beta = q[3];
        let p11424 = params.p11424;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let mut gravity = zeros::<Real, 4, 1>();
        gravity[2] = cos_beta * sin_alpha * p11424;
        gravity[3] = p11424 * sin_beta * cos_alpha;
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
        let p63927 = params.p63927;
        let p21209 = params.p21209;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let t62068 = cos_beta * sin_alpha;
        let t88670 = beta_dot * sin_beta;
        let mut mass_dot = zeros::<Real, 4, 4>();
        mass_dot[(0, 2)] = -(alpha_dot * t62068 + cos_alpha * t88670) * p63927;
        mass_dot[(2, 0)] = mass_dot[(0, 2)];
        mass_dot[(0, 3)] = -p63927
            * (alpha_dot * cos_alpha * sin_beta + t62068 * beta_dot);
        mass_dot[(3, 0)] = mass_dot[(0, 3)];
        mass_dot[(1, 3)] = -t88670 * p63927;
        mass_dot[(3, 1)] = mass_dot[(1, 3)];
        mass_dot[(2, 2)] = -cos_beta * t88670 * m_p * p21209 * lit::<Real>(2.0);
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
        let p3490 = params.p3490;
        let p63927 = params.p63927;
        let p86549 = params.p86549;
        let p26198 = params.p26198;
        let p66907 = params.p66907;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t19426 = cos_beta * p63927;
        let t94923 = p63927 * sin_beta;
        let t36744 = t19426 * sin_alpha;
        let t93860 = cos_alpha * t94923;
        let t71004 = p66907 * cos_beta * sin_beta;
        let t96211 = alpha_dot * t71004;
        let mut mass = zeros::<Real, 4, 4>();
        mass[(0, 0)] = p3490;
        mass[(0, 2)] = cos_alpha * t19426;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = -sin_alpha * t94923;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(1, 1)] = p86549;
        mass[(1, 3)] = t19426;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(2, 2)] = cos_beta * cos_beta * p66907 + I_p;
        mass[(3, 3)] = p26198;
        let mut coriolis = zeros::<Real, 4, 4>();
        coriolis[(0, 2)] = -(alpha_dot * t36744 + beta_dot * t93860);
        coriolis[(0, 3)] = -(alpha_dot * t93860 + t36744 * beta_dot);
        coriolis[(1, 3)] = -t94923 * beta_dot;
        coriolis[(2, 2)] = -beta_dot * t71004;
        coriolis[(2, 3)] = -t96211;
        coriolis[(3, 2)] = t96211;
        let mut gravity = zeros::<Real, 4, 1>();
        gravity[2] = t36744 * g;
        gravity[3] = t93860 * g;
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
        let p3490 = params.p3490;
        let p63927 = params.p63927;
        let p86549 = params.p86549;
        let p26198 = params.p26198;
        let p66907 = params.p66907;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let t94923 = p63927 * sin_beta;
        let t62068 = cos_beta * sin_alpha;
        let t95101 = beta_dot * lit::<Real>(2.0);
        let t17541 = beta_dot * beta_dot;
        let t71004 = p66907 * cos_beta * sin_beta;
        let mut mass = zeros::<Real, 4, 4>();
        mass[(0, 0)] = p3490;
        mass[(0, 2)] = cos_beta * cos_alpha * p63927;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = -sin_alpha * t94923;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(1, 1)] = p86549;
        mass[(1, 3)] = cos_beta * p63927;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(2, 2)] = cos_beta * cos_beta * p66907 + I_p;
        mass[(3, 3)] = p26198;
        let mut coriolis_force = zeros::<Real, 4, 1>();
        coriolis_force[0] = -p63927
            * (alpha_dot * (alpha_dot * t62068 + cos_alpha * sin_beta * t95101)
                + t62068 * t17541);
        coriolis_force[1] = -t94923 * t17541;
        coriolis_force[2] = -alpha_dot * t95101 * t71004;
        coriolis_force[3] = t71004 * alpha_dot * alpha_dot;
        let mut gravity = zeros::<Real, 4, 1>();
        gravity[2] = p63927 * t62068 * g;
        gravity[3] = cos_alpha * t94923 * g;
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
        let p11424 = params.p11424;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let t19797 = cos_beta * cos_alpha * p11424;
        let mut stiffness = zeros::<Real, 4, 4>();
        stiffness[(2, 2)] = t19797;
        stiffness[(2, 3)] = -p11424 * sin_beta * sin_alpha;
        stiffness[(3, 2)] = stiffness[(2, 3)];
        stiffness[(3, 3)] = t19797;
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
        let p95692 = params.p95692;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t99557 = cos_beta * alpha_dot;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let t18045 = x_dot * lit::<Real>(2.0);
        let t81013 = x_dot * x_dot;
        ((R
            * (t99557 * (cos_alpha * t18045 + R * t99557)
                - beta_dot
                    * (t18045 * sin_beta * sin_alpha
                        - cos_beta * lit::<Real>(2.0) * y_dot - R * beta_dot)) + t81013
            + y_dot * y_dot) * m_p + y_dot * y_dot * p95692
            + (alpha_dot * alpha_dot + beta_dot * beta_dot) * I_p + t81013 * m_t)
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
        let p95692 = params.p95692;
        let t47757 = alpha_dot * alpha_dot;
        let t17541 = beta_dot * beta_dot;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t21627 = lit::<Real>(2.0) * alpha_dot * beta_dot;
        let t87827 = cos_beta * R;
        let mut tau = zeros::<Real, 4, 1>();
        tau[0] = -(((((t47757 + t17541) * sin_alpha - cos_alpha * alpha_ddot) * cos_beta
            + (cos_alpha * t21627 + sin_alpha * beta_ddot) * sin_beta) * R - x_ddot)
            * m_p - x_ddot * m_t);
        tau[1] = -(m_p * (R * (t17541 * sin_beta - cos_beta * beta_ddot) - y_ddot)
            - y_ddot * p95692);
        tau[2] = -(m_p
            * (R * (t21627 * sin_beta - alpha_ddot * cos_beta) - sin_alpha * g
                - cos_alpha * x_ddot) * t87827 - alpha_ddot * I_p);
        tau[3] = R * m_p
            * (sin_beta * (t47757 * t87827 + cos_alpha * g - sin_alpha * x_ddot)
                + beta_ddot * R + cos_beta * y_ddot) + beta_ddot * I_p;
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
        let p63927 = params.p63927;
        let p66907 = params.p66907;
        let p76621 = params.p76621;
        let p91871 = params.p91871;
        let t95101 = beta_dot * lit::<Real>(2.0);
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let t23212 = alpha_dot * sin_alpha;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t47757 = alpha_dot * alpha_dot;
        let t17541 = beta_dot * beta_dot;
        let t8946 = t47757 + t17541;
        let t67785 = alpha_dot * cos_alpha;
        let t49848 = cos_alpha * g;
        let t42462 = sin_alpha * x_ddot;
        let t11456 = sin_beta * cos_beta;
        let t89940 = sin_alpha * g + cos_alpha * x_ddot;
        let t80983 = sin_beta * p63927;
        let t59904 = t11456 * p66907;
        let t37480 = lit::<Real>(2.0) * alpha_dot * t59904;
        let mut dtau_dq = zeros::<Real, 4, 4>();
        dtau_dq[(0, 2)] = ((t95101 * t23212 - cos_alpha * beta_ddot) * sin_beta
            - (cos_alpha * t8946 + sin_alpha * alpha_ddot) * cos_beta) * p63927;
        dtau_dq[(0, 3)] = -p63927
            * (cos_beta * (t95101 * t67785 + sin_alpha * beta_ddot)
                - sin_beta * (sin_alpha * t8946 - cos_alpha * alpha_ddot));
        dtau_dq[(1, 3)] = -p63927 * (t17541 * cos_beta + beta_ddot * sin_beta);
        dtau_dq[(2, 2)] = cos_beta * p63927 * (t49848 - t42462);
        dtau_dq[(2, 3)] = p63927
            * ((beta_dot * alpha_dot
                * (lit::<Real>(1.0) - lit::<Real>(2.0) * cos_beta * cos_beta)
                - alpha_ddot * t11456) * p76621 - sin_beta * t89940);
        dtau_dq[(3, 2)] = -t89940 * t80983;
        dtau_dq[(3, 3)] = -p63927
            * (t47757 * R + sin_beta * y_ddot
                - cos_beta * (t49848 + t47757 * cos_beta * p76621 - t42462));
        let mut dtau_dqd = zeros::<Real, 4, 4>();
        dtau_dqd[(0, 2)] = -(t23212 * cos_beta + beta_dot * cos_alpha * sin_beta)
            * p91871;
        dtau_dqd[(0, 3)] = -p91871
            * (sin_beta * t67785 + beta_dot * sin_alpha * cos_beta);
        dtau_dqd[(1, 3)] = -t95101 * t80983;
        dtau_dqd[(2, 2)] = -t95101 * t59904;
        dtau_dqd[(2, 3)] = -t37480;
        dtau_dqd[(3, 2)] = t37480;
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
        let p3490 = params.p3490;
        let p63927 = params.p63927;
        let p86549 = params.p86549;
        let p26198 = params.p26198;
        let p66907 = params.p66907;
        let p76621 = params.p76621;
        let p91871 = params.p91871;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t19426 = cos_beta * p63927;
        let t94923 = p63927 * sin_beta;
        let t85301 = cos_beta * cos_beta;
        let t62068 = cos_beta * sin_alpha;
        let t82269 = alpha_dot * t62068;
        let t95101 = beta_dot * lit::<Real>(2.0);
        let t53038 = cos_alpha * sin_beta;
        let t17541 = beta_dot * beta_dot;
        let t41442 = cos_beta * sin_beta;
        let t78268 = p66907 * t41442;
        let t46897 = alpha_dot * t95101;
        let t47757 = alpha_dot * alpha_dot;
        let t34082 = t17541 + t47757;
        let t49848 = cos_alpha * g;
        let t37680 = alpha_dot * lit::<Real>(2.0) * t78268;
        let mut mass = zeros::<Real, 4, 4>();
        mass[(0, 0)] = p3490;
        mass[(0, 2)] = cos_alpha * t19426;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = -sin_alpha * t94923;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(1, 1)] = p86549;
        mass[(1, 3)] = t19426;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(2, 2)] = t85301 * p66907 + I_p;
        mass[(3, 3)] = p26198;
        let mut coriolis_force = zeros::<Real, 4, 1>();
        coriolis_force[0] = -p63927
            * (alpha_dot * (t82269 + t95101 * t53038) + t62068 * t17541);
        coriolis_force[1] = -t94923 * t17541;
        coriolis_force[2] = -t78268 * t46897;
        coriolis_force[3] = t78268 * t47757;
        let mut gravity = zeros::<Real, 4, 1>();
        gravity[2] = p63927 * t62068 * g;
        gravity[3] = cos_alpha * t94923 * g;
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
        let t42462 = sin_alpha * x_ddot;
        let t89940 = sin_alpha * g + cos_alpha * x_ddot;
        let mut dtau_dq = zeros::<Real, 4, 4>();
        dtau_dq[(0, 2)] = p63927
            * (sin_beta * (sin_alpha * t46897 - cos_alpha * beta_ddot)
                - cos_beta * (cos_alpha * t34082 + sin_alpha * alpha_ddot));
        dtau_dq[(0, 3)] = -p63927
            * (cos_beta * (cos_alpha * t46897 + sin_alpha * beta_ddot)
                - sin_beta * (sin_alpha * t34082 - cos_alpha * alpha_ddot));
        dtau_dq[(1, 3)] = -p63927 * (cos_beta * t17541 + sin_beta * beta_ddot);
        dtau_dq[(2, 2)] = t19426 * (t49848 - t42462);
        dtau_dq[(2, 3)] = p63927
            * ((alpha_dot * beta_dot * (lit::<Real>(1.0) - t85301 * lit::<Real>(2.0))
                - t41442 * alpha_ddot) * p76621 - sin_beta * t89940);
        dtau_dq[(3, 2)] = -t94923 * t89940;
        dtau_dq[(3, 3)] = -p63927
            * (t47757 * R + sin_beta * y_ddot
                - cos_beta * (t49848 + cos_beta * t47757 * p76621 - t42462));
        let mut dtau_dqd = zeros::<Real, 4, 4>();
        dtau_dqd[(0, 2)] = -(t82269 + beta_dot * t53038) * p91871;
        dtau_dqd[(0, 3)] = -p91871 * (alpha_dot * t53038 + t62068 * beta_dot);
        dtau_dqd[(1, 3)] = -t94923 * t95101;
        dtau_dqd[(2, 2)] = -t95101 * t78268;
        dtau_dqd[(2, 3)] = -t37680;
        dtau_dqd[(3, 2)] = t37680;
        ForwardDynamicsDerivatives::from_inverse_dynamics_derivatives(
            qdd,
            mass_factor,
            &dtau_dq,
            &dtau_dqd,
        )
    }

    fn visual_positions<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
    ) -> DMatrix<Real> {
        let x = q[0];
        let y = q[1];
        let alpha = q[2];
        let beta = q[3];
        let R = params.R;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t12115 = R * cos_beta;
        let mut points = DMatrix::<Real>::zeros(3, 2);
        points[(0, 0)] = x;
        points[(1, 0)] = y;
        points[(0, 1)] = x + sin_alpha * t12115;
        points[(1, 1)] = y + R * sin_beta;
        points[(2, 1)] = -t12115 * cos_alpha;
        points
    }
}
