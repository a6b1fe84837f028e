// @generated from models/double_pendulum_crane.toml by `cargo run --release -p build-tools -- generate`.
// Do not edit: change the model file and regenerate. `cargo run --release -p build-tools -- check` fails while this file is stale.

//! Double-pendulum overhead crane with varying hoisting rope length.
//!
//! Source: Vrabel, Feedback stabilization of double pendulum: application to the crane systems with time-varying rope length (2018), Section 2 (KE, PE, eqs. L_z, L_l1, L_theta1, L_theta2), Section 4 data.
//!
//! Generated from `models/double_pendulum_crane.toml`.
//!
//! # Equations of motion
//!
//! M(q) q̈ + C(q, q̇) q̇ + G(q) = τ(q, q̇, u) with q = (z, l1, theta1, theta2), as derived, before factoring (`x_dot` is the velocity of `x`; entries not listed are zero).
//!
//! M, the mass matrix (symmetric: its upper triangle):
//!
//! ```text
//! M[0][0] = M + m_h + m_p
//! M[0][1] = m_h*sin(theta1) + m_p*sin(theta1)
//! M[0][2] = l1*m_h*cos(theta1) + l1*m_p*cos(theta1)
//! M[0][3] = m_p*l2*cos(theta2)
//! M[1][1] = m_h + m_p
//! M[1][3] = m_p*l2*sin(theta1)*cos(theta2) - m_p*l2*cos(theta1)*sin(theta2)
//! M[2][2] = l1^2*m_h + l1^2*m_p + I_h
//! M[2][3] = l1*m_p*l2*sin(theta1)*sin(theta2) + l1*m_p*l2*cos(theta1)*cos(theta2)
//! M[3][3] = m_p*l2^2 + I_p
//! ```
//!
//! C q̇, the Coriolis and centrifugal forces (C from Christoffel symbols):
//!
//! ```text
//! Cqd[0] = -l1*theta1_dot^2*m_h*sin(theta1) - l1*theta1_dot^2*m_p*sin(theta1)
//!          + 2*l1_dot*theta1_dot*m_h*cos(theta1) + 2*l1_dot*theta1_dot*m_p*cos(theta1)
//!          - theta2_dot^2*m_p*l2*sin(theta2)
//! Cqd[1] = -l1*theta1_dot^2*m_h - l1*theta1_dot^2*m_p
//!          - theta2_dot^2*m_p*l2*sin(theta1)*sin(theta2)
//!          - theta2_dot^2*m_p*l2*cos(theta1)*cos(theta2)
//! Cqd[2] = 2*l1*l1_dot*theta1_dot*m_h + 2*l1*l1_dot*theta1_dot*m_p
//!          + l1*theta2_dot^2*m_p*l2*sin(theta1)*cos(theta2)
//!          - l1*theta2_dot^2*m_p*l2*cos(theta1)*sin(theta2)
//! Cqd[3] = -l1*theta1_dot^2*m_p*l2*sin(theta1)*cos(theta2)
//!          + l1*theta1_dot^2*m_p*l2*cos(theta1)*sin(theta2)
//!          + 2*l1_dot*theta1_dot*m_p*l2*sin(theta1)*sin(theta2)
//!          + 2*l1_dot*theta1_dot*m_p*l2*cos(theta1)*cos(theta2)
//! ```
//!
//! G = ∂V/∂q, the gravity vector:
//!
//! ```text
//! G[1] = -m_h*g*cos(theta1) - m_p*g*cos(theta1)
//! G[2] = l1*m_h*g*sin(theta1) + l1*m_p*g*sin(theta1)
//! G[3] = m_p*l2*g*sin(theta2)
//! ```
//!
//! B, the input map (row: coordinate, column: input):
//!
//! ```text
//! B[0][0] = 1
//! B[1][1] = (2*M*m_p*I_h*l2^2 + 2*M*I_h*I_p + 2*m_h*m_p*I_h*l2^2 + 2*m_h*I_h*I_p + 2*m_p*I_h*I_p
//!           + m_p^2*I_h*l2^2 - m_p^2*I_h*l2^2*cos(2*theta2))^-1
//! B[2][2] = 1
//! ```
//!
//! τ = B u + Q − ∂D/∂q̇, the generalized forces:
//!
//! ```text
//! tau[0] = F_z
//! tau[1] = -2*M*m_h*m_p*I_h*l2^2*g*cos(theta1)*(2*M*m_p*I_h*l2^2 + 2*M*I_h*I_p
//!          + 2*m_h*m_p*I_h*l2^2 + 2*m_h*I_h*I_p + 2*m_p*I_h*I_p + m_p^2*I_h*l2^2
//!          - m_p^2*I_h*l2^2*cos(2*theta2))^-1 - 2*M*m_h*I_h*I_p*g*cos(theta1)*(2*M*m_p*I_h*l2^2
//!          + 2*M*I_h*I_p + 2*m_h*m_p*I_h*l2^2 + 2*m_h*I_h*I_p + 2*m_p*I_h*I_p + m_p^2*I_h*l2^2
//!          - m_p^2*I_h*l2^2*cos(2*theta2))^-1 - 2*M*m_p*I_h*I_p*g*cos(theta1)*(2*M*m_p*I_h*l2^2
//!          + 2*M*I_h*I_p + 2*m_h*m_p*I_h*l2^2 + 2*m_h*I_h*I_p + 2*m_p*I_h*I_p + m_p^2*I_h*l2^2
//!          - m_p^2*I_h*l2^2*cos(2*theta2))^-1 - M*m_p^2*I_h*l2^2*g*cos(theta1)*(2*M*m_p*I_h*l2^2
//!          + 2*M*I_h*I_p + 2*m_h*m_p*I_h*l2^2 + 2*m_h*I_h*I_p + 2*m_p*I_h*I_p + m_p^2*I_h*l2^2
//!          - m_p^2*I_h*l2^2*cos(2*theta2))^-1 - M*m_p^2*I_h*l2^2*g*cos(theta1
//!          - 2*theta2)*(2*M*m_p*I_h*l2^2 + 2*M*I_h*I_p + 2*m_h*m_p*I_h*l2^2 + 2*m_h*I_h*I_p
//!          + 2*m_p*I_h*I_p + m_p^2*I_h*l2^2 - m_p^2*I_h*l2^2*cos(2*theta2))^-1
//!          - 4*m_h*m_p*I_h*I_p*g*cos(theta1)*(2*M*m_p*I_h*l2^2 + 2*M*I_h*I_p + 2*m_h*m_p*I_h*l2^2
//!          + 2*m_h*I_h*I_p + 2*m_p*I_h*I_p + m_p^2*I_h*l2^2 - m_p^2*I_h*l2^2*cos(2*theta2))^-1
//!          - 2*m_h*m_p^2*I_h*l2^2*g*cos(theta1)*(2*M*m_p*I_h*l2^2 + 2*M*I_h*I_p
//!          + 2*m_h*m_p*I_h*l2^2 + 2*m_h*I_h*I_p + 2*m_p*I_h*I_p + m_p^2*I_h*l2^2
//!          - m_p^2*I_h*l2^2*cos(2*theta2))^-1
//!          - 2*m_h^2*m_p*I_h*l2^2*g*cos(theta1)*(2*M*m_p*I_h*l2^2 + 2*M*I_h*I_p
//!          + 2*m_h*m_p*I_h*l2^2 + 2*m_h*I_h*I_p + 2*m_p*I_h*I_p + m_p^2*I_h*l2^2
//!          - m_p^2*I_h*l2^2*cos(2*theta2))^-1 - 2*m_h^2*I_h*I_p*g*cos(theta1)*(2*M*m_p*I_h*l2^2
//!          + 2*M*I_h*I_p + 2*m_h*m_p*I_h*l2^2 + 2*m_h*I_h*I_p + 2*m_p*I_h*I_p + m_p^2*I_h*l2^2
//!          - m_p^2*I_h*l2^2*cos(2*theta2))^-1 - 2*m_p^2*I_h*I_p*g*cos(theta1)*(2*M*m_p*I_h*l2^2
//!          + 2*M*I_h*I_p + 2*m_h*m_p*I_h*l2^2 + 2*m_h*I_h*I_p + 2*m_p*I_h*I_p + m_p^2*I_h*l2^2
//!          - m_p^2*I_h*l2^2*cos(2*theta2))^-1 + u2*(2*M*m_p*I_h*l2^2 + 2*M*I_h*I_p
//!          + 2*m_h*m_p*I_h*l2^2 + 2*m_h*I_h*I_p + 2*m_p*I_h*I_p + m_p^2*I_h*l2^2
//!          - m_p^2*I_h*l2^2*cos(2*theta2))^-1
//! tau[2] = F_theta1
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
    /// trolley mass, M = 0.2 \[x 10^3 kg\] (Section 4 data) (unit: 10^3 kg).
    pub M: Real,
    /// hook mass, m_h = 0.1 \[x 10^3 kg\] (Section 4 data) (unit: 10^3 kg).
    pub m_h: Real,
    /// payload mass, m_p = 10 \[x 10^3 kg\] (Section 4 data) (unit: 10^3 kg).
    pub m_p: Real,
    /// hook moment of inertia about its centre of mass, I_h = 0.05 \[x 10^3 kg m^2\] (Section 4 data) (unit: 10^3 kg m^2).
    pub I_h: Real,
    /// payload moment of inertia about its centre of mass, I_p = 4 \[x 10^3 kg m^2\] (Section 4 data) (unit: 10^3 kg m^2).
    pub I_p: Real,
    /// connecting rope length, hook to payload centre of mass (constant), l2 = 2 m (Section 4 data) (unit: m).
    pub l2: Real,
    /// gravitational acceleration (Section 4 data) (unit: m/s^2).
    pub g: Real,
}

/// The parameters as the functions take them: their values, read through `Deref`
/// (`params.m`) and never written, and what the functions compute from them alone,
/// computed once by [`Params::new`]. Changing a value means building `Params` again,
/// so nothing computed from the values can go stale.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params<Real> {
    values: ParameterValues<Real>,
    /// `p89276 = M + m_h + m_p`
    p89276: Real,
    /// `p34790 = m_h + m_p`
    p34790: Real,
    /// `p40513 = m_p*l2`
    p40513: Real,
    /// `p20704 = m_p*l2^2 + I_p`
    p20704: Real,
    /// `p83084 = (m_h + m_p)*g`
    p83084: Real,
    /// `p98793 = 2*m_p*l2`
    p98793: Real,
    /// `p63734 = 2*(M + m_h)`
    p63734: Real,
    /// `p69179 = 2*I_p`
    p69179: Real,
    /// `p57440 = 2*I_p*(M + m_h)`
    p57440: Real,
    /// `p65143 = l2^2`
    p65143: Real,
    /// `p74765 = m_p*(2*m_h*(2*I_p + l2^2*(M + m_h + m_p)) + M*(m_p*l2^2 + 2*I_p) + 2*m_p*I_p) + 2*m_h*(M + m_h)*I_p`
    p74765: Real,
    /// `p44195 = m_p^2`
    p44195: Real,
    /// `p23912 = 2*(M + m_h)*I_p`
    p23912: Real,
    /// `p98677 = l2^2*m_p^2`
    p98677: Real,
    /// `p71066 = M*l2^2*m_p^2`
    p71066: Real,
}

impl<Real: SimdRealField + Copy> Params<Real> {
    /// The parameters from their values, with everything computed from them alone.
    pub fn new(values: ParameterValues<Real>) -> Self {
        let M = values.M;
        let m_h = values.m_h;
        let m_p = values.m_p;
        let I_p = values.I_p;
        let l2 = values.l2;
        let g = values.g;
        let t89276 = M + m_h + m_p;
        let t34790 = m_h + m_p;
        let t28433 = m_p * l2;
        let t69085 = l2 * l2;
        let t63003 = m_p * t69085;
        let t26749 = M + m_h;
        let t33817 = I_p * lit::<Real>(2.0);
        let t72689 = m_p * m_p;
        let t70087 = t69085 * t72689;
        Params {
            values,
            p89276: t89276,
            p34790: t34790,
            p40513: t28433,
            p20704: t63003 + I_p,
            p83084: t34790 * g,
            p98793: t28433 * lit::<Real>(2.0),
            p63734: lit::<Real>(2.0) * t26749,
            p69179: t33817,
            p57440: I_p * lit::<Real>(2.0) * t26749,
            p65143: t69085,
            p74765: m_p
                * (m_h * lit::<Real>(2.0) * (t33817 + l2 * t89276 * l2)
                    + M * (t63003 + t33817) + m_p * t33817) + m_h * t26749 * t33817,
            p44195: t72689,
            p23912: t26749 * t33817,
            p98677: t70087,
            p71066: M * t70087,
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

/// Double-pendulum overhead crane with varying hoisting rope length (`models/double_pendulum_crane.toml`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct DoublePendulumCrane;

impl LagrangianModel<4> for DoublePendulumCrane {
    type Params<Real: SimdRealField + Copy> = Params<Real>;
    const ID: &'static str = "double_pendulum_crane";
    const NAME: &'static str = "DoublePendulumCrane";
    const TITLE: &'static str = "Double-pendulum overhead crane with varying hoisting rope length";
    const SOURCE: &'static str = "Vrabel, Feedback stabilization of double pendulum: application to the crane systems with time-varying rope length (2018), Section 2 (KE, PE, eqs. L_z, L_l1, L_theta1, L_theta2), Section 4 data";
    const COORDINATES: &'static [CoordinateInfo] = &[
        CoordinateInfo {
            name: "z",
            unit: "m",
            doc: "trolley position z (q1)",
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
            name: "l1",
            unit: "m",
            doc: "hoisting rope length, trolley to hook centre of mass (q2)",
            actuated: false,
            domain: Interval {
                lower: Some(0.0),
                upper: None,
                lower_inclusive: true,
                upper_inclusive: false,
                text: "l1 >= 0",
            },
        },
        CoordinateInfo {
            name: "theta1",
            unit: "rad",
            doc: "hook angle from the negative y axis (q3), torque F_theta1",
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
            doc: "payload angle from the negative y axis (q4); F_theta2 = 0 in Section 4, actuated in Section 5",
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
            name: "M",
            unit: "10^3 kg",
            doc: "trolley mass, M = 0.2 [x 10^3 kg] (Section 4 data)",
            default: 0.2,
        },
        ParameterInfo {
            name: "m_h",
            unit: "10^3 kg",
            doc: "hook mass, m_h = 0.1 [x 10^3 kg] (Section 4 data)",
            default: 0.1,
        },
        ParameterInfo {
            name: "m_p",
            unit: "10^3 kg",
            doc: "payload mass, m_p = 10 [x 10^3 kg] (Section 4 data)",
            default: 10.0,
        },
        ParameterInfo {
            name: "I_h",
            unit: "10^3 kg m^2",
            doc: "hook moment of inertia about its centre of mass, I_h = 0.05 [x 10^3 kg m^2] (Section 4 data)",
            default: 0.05,
        },
        ParameterInfo {
            name: "I_p",
            unit: "10^3 kg m^2",
            doc: "payload moment of inertia about its centre of mass, I_p = 4 [x 10^3 kg m^2] (Section 4 data)",
            default: 4.0,
        },
        ParameterInfo {
            name: "l2",
            unit: "m",
            doc: "connecting rope length, hook to payload centre of mass (constant), l2 = 2 m (Section 4 data)",
            default: 2.0,
        },
        ParameterInfo {
            name: "g",
            unit: "m/s^2",
            doc: "gravitational acceleration (Section 4 data)",
            default: 9.81,
        },
    ];
    const INPUTS: &'static [InputInfo] = &[
        InputInfo {
            name: "F_z",
            unit: "kN",
            doc: "u1 = F_z, the force on the trolley (Section 4)",
            min: None,
            max: None,
            acts_on: Some(0),
        },
        InputInfo {
            name: "u2",
            unit: "kN x Theta_l1",
            doc: "u2 of eq. (1): the hoist force is F_l1 = -(Gamma_l1 - u2)/Theta_l1",
            min: None,
            max: None,
            acts_on: None,
        },
        InputInfo {
            name: "F_theta1",
            unit: "kN m",
            doc: "u3 = F_theta1, the torque on the hook angle (Section 4)",
            min: None,
            max: None,
            acts_on: Some(2),
        },
    ];
    const CHOLESKY_PATTERN: [[bool; 4]; 4] = [
        [true, true, true, true],
        [true, true, true, true],
        [true, true, true, true],
        [true, true, true, true],
    ];
    const VISUAL: visual::Scene = visual::Scene {
        points: &["trolley", "hook", "payload"],
        links: &[
            visual::Link {
                name: "hoist_rope",
                from: 0,
                to: 1,
                kind: visual::LinkKind::Rope,
                radius: Some(visual::Size::Metres(0.008)),
            },
            visual::Link {
                name: "rigging",
                from: 1,
                to: 2,
                kind: visual::LinkKind::Rope,
                radius: Some(visual::Size::Metres(0.008)),
            },
        ],
        bodies: &[
            visual::Body {
                name: "trolley",
                at: 0,
                shape: visual::Shape::Box(
                    Some([
                        visual::Size::Metres(0.3),
                        visual::Size::Metres(0.2),
                        visual::Size::Metres(0.1),
                    ]),
                ),
            },
            visual::Body {
                name: "hook",
                at: 1,
                shape: visual::Shape::Sphere(Some(visual::Size::Metres(0.04))),
            },
            visual::Body {
                name: "payload",
                at: 2,
                shape: visual::Shape::Box(
                    Some([
                        visual::Size::Metres(0.4),
                        visual::Size::Metres(0.4),
                        visual::Size::Metres(0.3),
                    ]),
                ),
            },
        ],
        trace: Some(2),
    };
    fn params_from_slice<Real: SimdRealField + Copy>(
        values: &[Real],
    ) -> Option<Params<Real>> {
        if values.len() != 7 {
            return None;
        }
        Some(
            Params::new(ParameterValues {
                M: values[0],
                m_h: values[1],
                m_p: values[2],
                I_h: values[3],
                I_p: values[4],
                l2: values[5],
                g: values[6],
            }),
        )
    }

    fn params_to_vec<Real: SimdRealField + Copy>(params: &Params<Real>) -> Vec<Real> {
        vec![
            params.M, params.m_h, params.m_p, params.I_h, params.I_p, params.l2, params.g
        ]
    }

    fn mass_matrix<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
    ) -> SMatrix<Real, 4, 4> {
        let l1 = q[1];
        let theta1 = q[2];
        let theta2 = q[3];
        let I_h = params.I_h;
        let p89276 = params.p89276;
        let p34790 = params.p34790;
        let p40513 = params.p40513;
        let p20704 = params.p20704;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t38293 = p34790 * l1;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let mut mass = zeros::<Real, 4, 4>();
        mass[(0, 0)] = p89276;
        mass[(0, 1)] = p34790 * sin_theta1;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = cos_theta1 * t38293;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = cos_theta2 * p40513;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(1, 1)] = p34790;
        mass[(1, 3)] = p40513 * (sin_theta1 * cos_theta2 - cos_theta1 * sin_theta2);
        mass[(3, 1)] = mass[(1, 3)];
        mass[(2, 2)] = l1 * t38293 + I_h;
        mass[(2, 3)] = l1 * p40513 * (sin_theta1 * sin_theta2 + cos_theta1 * cos_theta2);
        mass[(3, 2)] = mass[(2, 3)];
        mass[(3, 3)] = p20704;
        mass
    }

    fn coriolis_matrix<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
        qd: &SVector<Real, 4>,
    ) -> SMatrix<Real, 4, 4> {
        let l1 = q[1];
        let theta1 = q[2];
        let theta2 = q[3];
        let l1_dot = qd[1];
        let theta1_dot = qd[2];
        let theta2_dot = qd[3];
        let p34790 = params.p34790;
        let p40513 = params.p40513;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t89269 = p34790 * theta1_dot;
        let t54757 = p34790 * l1_dot;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t38040 = theta2_dot * p40513;
        let t23708 = t89269 * l1;
        let t26712 = sin_theta1 * sin_theta2 + cos_theta1 * cos_theta2;
        let t81520 = l1 * (sin_theta1 * cos_theta2 - cos_theta1 * sin_theta2);
        let t28719 = theta1_dot * p40513;
        let mut coriolis = zeros::<Real, 4, 4>();
        coriolis[(0, 1)] = cos_theta1 * t89269;
        coriolis[(0, 2)] = cos_theta1 * t54757 - t89269 * l1 * sin_theta1;
        coriolis[(0, 3)] = -sin_theta2 * t38040;
        coriolis[(1, 2)] = -t23708;
        coriolis[(1, 3)] = -t38040 * t26712;
        coriolis[(2, 1)] = t23708;
        coriolis[(2, 2)] = t54757 * l1;
        coriolis[(2, 3)] = t38040 * t81520;
        coriolis[(3, 1)] = t26712 * t28719;
        coriolis[(3, 2)] = l1_dot * p40513 * t26712 - t81520 * t28719;
        coriolis
    }

    fn gravity_vector<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
    ) -> SVector<Real, 4> {
        let l1 = q[1];
        let theta1 = q[2];
        let theta2 = q[3];
        let m_p = params.m_p;
        let l2 = params.l2;
        let g = params.g;
        let p83084 = params.p83084;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let sin_theta2 = theta2.simd_sin();
        let mut gravity = zeros::<Real, 4, 1>();
        gravity[1] = -cos_theta1 * p83084;
        gravity[2] = p83084 * l1 * sin_theta1;
        gravity[3] = m_p * g * l2 * sin_theta2;
        gravity
    }

    fn mass_matrix_dot<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
        qd: &SVector<Real, 4>,
    ) -> SMatrix<Real, 4, 4> {
        let l1 = q[1];
        let theta1 = q[2];
        let theta2 = q[3];
        let l1_dot = qd[1];
        let theta1_dot = qd[2];
        let theta2_dot = qd[3];
        let p34790 = params.p34790;
        let p40513 = params.p40513;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t89269 = p34790 * theta1_dot;
        let t54757 = p34790 * l1_dot;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t26712 = sin_theta1 * sin_theta2 + cos_theta1 * cos_theta2;
        let t20970 = sin_theta1 * cos_theta2 - cos_theta1 * sin_theta2;
        let mut mass_dot = zeros::<Real, 4, 4>();
        mass_dot[(0, 1)] = cos_theta1 * t89269;
        mass_dot[(1, 0)] = mass_dot[(0, 1)];
        mass_dot[(0, 2)] = -(t89269 * sin_theta1 * l1 - cos_theta1 * t54757);
        mass_dot[(2, 0)] = mass_dot[(0, 2)];
        mass_dot[(0, 3)] = -theta2_dot * sin_theta2 * p40513;
        mass_dot[(3, 0)] = mass_dot[(0, 3)];
        mass_dot[(1, 3)] = p40513 * (theta1_dot * t26712 - theta2_dot * t26712);
        mass_dot[(3, 1)] = mass_dot[(1, 3)];
        mass_dot[(2, 2)] = l1 * t54757 * lit::<Real>(2.0);
        mass_dot[(2, 3)] = -p40513
            * (l1 * (theta1_dot * t20970 - theta2_dot * t20970) - l1_dot * t26712);
        mass_dot[(3, 2)] = mass_dot[(2, 3)];
        mass_dot
    }

    fn mass_coriolis_gravity<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
        qd: &SVector<Real, 4>,
    ) -> ::crane_models::runtime::MassCoriolisGravity<Real, 4> {
        let l1 = q[1];
        let theta1 = q[2];
        let theta2 = q[3];
        let l1_dot = qd[1];
        let theta1_dot = qd[2];
        let theta2_dot = qd[3];
        let I_h = params.I_h;
        let g = params.g;
        let p89276 = params.p89276;
        let p34790 = params.p34790;
        let p40513 = params.p40513;
        let p20704 = params.p20704;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t38293 = p34790 * l1;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t20970 = sin_theta1 * cos_theta2 - cos_theta1 * sin_theta2;
        let t70898 = p40513 * (sin_theta1 * sin_theta2 + cos_theta1 * cos_theta2);
        let t93641 = p34790 * cos_theta1;
        let t8882 = sin_theta1 * t38293;
        let t58473 = p40513 * sin_theta2;
        let t9899 = t38293 * theta1_dot;
        let t77161 = p40513 * l1 * t20970;
        let mut mass = zeros::<Real, 4, 4>();
        mass[(0, 0)] = p89276;
        mass[(0, 1)] = p34790 * sin_theta1;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = cos_theta1 * t38293;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = cos_theta2 * p40513;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(1, 1)] = p34790;
        mass[(1, 3)] = p40513 * t20970;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(2, 2)] = l1 * t38293 + I_h;
        mass[(2, 3)] = l1 * t70898;
        mass[(3, 2)] = mass[(2, 3)];
        mass[(3, 3)] = p20704;
        let mut coriolis = zeros::<Real, 4, 4>();
        coriolis[(0, 1)] = theta1_dot * t93641;
        coriolis[(0, 2)] = t93641 * l1_dot - theta1_dot * t8882;
        coriolis[(0, 3)] = -theta2_dot * t58473;
        coriolis[(1, 2)] = -t9899;
        coriolis[(1, 3)] = -t70898 * theta2_dot;
        coriolis[(2, 1)] = t9899;
        coriolis[(2, 2)] = t38293 * l1_dot;
        coriolis[(2, 3)] = theta2_dot * t77161;
        coriolis[(3, 1)] = t70898 * theta1_dot;
        coriolis[(3, 2)] = t70898 * l1_dot - theta1_dot * t77161;
        let mut gravity = zeros::<Real, 4, 1>();
        gravity[1] = -t93641 * g;
        gravity[2] = t8882 * g;
        gravity[3] = t58473 * g;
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
        let l1 = q[1];
        let theta1 = q[2];
        let theta2 = q[3];
        let l1_dot = qd[1];
        let theta1_dot = qd[2];
        let theta2_dot = qd[3];
        let I_h = params.I_h;
        let g = params.g;
        let p89276 = params.p89276;
        let p34790 = params.p34790;
        let p40513 = params.p40513;
        let p20704 = params.p20704;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t38293 = p34790 * l1;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t20970 = sin_theta1 * cos_theta2 - cos_theta1 * sin_theta2;
        let t26712 = sin_theta1 * sin_theta2 + cos_theta1 * cos_theta2;
        let t44140 = l1_dot * lit::<Real>(2.0);
        let t93641 = p34790 * cos_theta1;
        let t9899 = t38293 * theta1_dot;
        let t88224 = theta2_dot * p40513 * theta2_dot;
        let t80674 = l1 * t20970;
        let t26487 = p40513 * theta1_dot;
        let mut mass = zeros::<Real, 4, 4>();
        mass[(0, 0)] = p89276;
        mass[(0, 1)] = p34790 * sin_theta1;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = cos_theta1 * t38293;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = cos_theta2 * p40513;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(1, 1)] = p34790;
        mass[(1, 3)] = p40513 * t20970;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(2, 2)] = l1 * t38293 + I_h;
        mass[(2, 3)] = l1 * p40513 * t26712;
        mass[(3, 2)] = mass[(2, 3)];
        mass[(3, 3)] = p20704;
        let mut coriolis_force = zeros::<Real, 4, 1>();
        coriolis_force[0] = theta1_dot * t44140 * t93641
            - sin_theta1 * theta1_dot * t9899 - sin_theta2 * t88224;
        coriolis_force[1] = -(theta1_dot * t9899 + t26712 * t88224);
        coriolis_force[2] = t44140 * t9899 + t88224 * t80674;
        coriolis_force[3] = t26712 * t44140 * t26487 - theta1_dot * t80674 * t26487;
        let mut gravity = zeros::<Real, 4, 1>();
        gravity[1] = -t93641 * g;
        gravity[2] = sin_theta1 * t38293 * g;
        gravity[3] = p40513 * sin_theta2 * g;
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
        let l1 = q[1];
        let theta1 = q[2];
        let theta2 = q[3];
        let m_p = params.m_p;
        let l2 = params.l2;
        let g = params.g;
        let p83084 = params.p83084;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let cos_theta2 = theta2.simd_cos();
        let mut stiffness = zeros::<Real, 4, 4>();
        stiffness[(1, 2)] = sin_theta1 * p83084;
        stiffness[(2, 1)] = stiffness[(1, 2)];
        stiffness[(2, 2)] = p83084 * l1 * cos_theta1;
        stiffness[(3, 3)] = m_p * g * l2 * cos_theta2;
        stiffness
    }

    fn kinetic_energy<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
        qd: &SVector<Real, 4>,
    ) -> Real {
        let l1 = q[1];
        let theta1 = q[2];
        let theta2 = q[3];
        let z_dot = qd[0];
        let l1_dot = qd[1];
        let theta1_dot = qd[2];
        let theta2_dot = qd[3];
        let M = params.M;
        let m_h = params.m_h;
        let m_p = params.m_p;
        let I_h = params.I_h;
        let I_p = params.I_p;
        let l2 = params.l2;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t7159 = l1 * theta1_dot;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t63511 = l1_dot * l1_dot;
        let t3511 = theta1_dot * theta1_dot;
        let t84719 = z_dot
            * (z_dot + cos_theta1 * t7159 * lit::<Real>(2.0)
                + l1_dot * sin_theta1 * lit::<Real>(2.0)) + l1 * l1 * t3511;
        ((theta2_dot * l2
            * ((cos_theta1 * t7159 + z_dot + l1_dot * sin_theta1) * lit::<Real>(2.0)
                * cos_theta2
                + lit::<Real>(2.0) * (t7159 * sin_theta1 - cos_theta1 * l1_dot)
                    * sin_theta2 + theta2_dot * l2) + t63511 + t84719) * m_p
            + (t63511 + t84719) * m_h + z_dot * z_dot * M + t3511 * I_h
            + theta2_dot * theta2_dot * I_p) * lit::<Real>(0.5)
    }

    fn potential_energy<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
    ) -> Real {
        let l1 = q[1];
        let theta1 = q[2];
        let theta2 = q[3];
        let m_p = params.m_p;
        let l2 = params.l2;
        let g = params.g;
        let p34790 = params.p34790;
        let cos_theta1 = theta1.simd_cos();
        let cos_theta2 = theta2.simd_cos();
        -(p34790 * cos_theta1 * l1 + m_p * l2 * cos_theta2) * g
    }

    fn inverse_dynamics<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
        qd: &SVector<Real, 4>,
        qdd: &SVector<Real, 4>,
    ) -> SVector<Real, 4> {
        let l1 = q[1];
        let theta1 = q[2];
        let theta2 = q[3];
        let l1_dot = qd[1];
        let theta1_dot = qd[2];
        let theta2_dot = qd[3];
        let z_ddot = qdd[0];
        let l1_ddot = qdd[1];
        let theta1_ddot = qdd[2];
        let theta2_ddot = qdd[3];
        let M = params.M;
        let m_h = params.m_h;
        let m_p = params.m_p;
        let I_h = params.I_h;
        let I_p = params.I_p;
        let l2 = params.l2;
        let g = params.g;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t3511 = theta1_dot * theta1_dot;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t48113 = lit::<Real>(2.0) * theta1_dot * l1_dot;
        let t82357 = (t3511 * sin_theta1 - cos_theta1 * theta1_ddot) * l1
            - cos_theta1 * t48113;
        let t73887 = sin_theta1 * l1_ddot + z_ddot;
        let t91840 = t82357 - t73887;
        let t37564 = sin_theta2 * sin_theta1 + cos_theta2 * cos_theta1;
        let t8314 = cos_theta2 * sin_theta1 - sin_theta2 * cos_theta1;
        let t68836 = cos_theta1 * g - sin_theta1 * z_ddot;
        let t38018 = l1_ddot - t3511 * l1;
        let t70997 = t48113 + theta1_ddot * l1;
        let t86928 = sin_theta1 * g + cos_theta1 * z_ddot;
        let mut tau = zeros::<Real, 4, 1>();
        tau[0] = -(((theta2_dot * theta2_dot * sin_theta2 - cos_theta2 * theta2_ddot)
            * l2 + t82357 - t73887) * m_p + t91840 * m_h - z_ddot * M);
        tau[1] = -(m_p
            * (l2 * (theta2_dot * theta2_dot * t37564 - theta2_ddot * t8314) + t68836
                - t38018) + m_h * (t68836 - t38018));
        tau[2] = l1
            * (m_p
                * (l2 * (theta2_dot * theta2_dot * t8314 + theta2_ddot * t37564) + t70997
                    + t86928) + m_h * (t70997 + t86928)) + theta1_ddot * I_h;
        tau[3] = -(l2 * m_p
            * (cos_theta2 * t91840
                - sin_theta2
                    * (g + l1 * (t3511 * cos_theta1 + sin_theta1 * theta1_ddot)
                        + sin_theta1 * t48113 - cos_theta1 * l1_ddot) - theta2_ddot * l2)
            - theta2_ddot * I_p);
        tau
    }

    fn inverse_dynamics_derivatives<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
        qd: &SVector<Real, 4>,
        qdd: &SVector<Real, 4>,
    ) -> ::crane_models::runtime::StateJacobians<Real, 4> {
        let l1 = q[1];
        let theta1 = q[2];
        let theta2 = q[3];
        let l1_dot = qd[1];
        let theta1_dot = qd[2];
        let theta2_dot = qd[3];
        let z_ddot = qdd[0];
        let l1_ddot = qdd[1];
        let theta1_ddot = qdd[2];
        let theta2_ddot = qdd[3];
        let m_h = params.m_h;
        let m_p = params.m_p;
        let l2 = params.l2;
        let g = params.g;
        let p34790 = params.p34790;
        let p40513 = params.p40513;
        let p98793 = params.p98793;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t7313 = theta1_dot * p34790;
        let t53957 = sin_theta1 * t7313;
        let t93641 = p34790 * cos_theta1;
        let t41771 = theta1_dot * cos_theta1;
        let t72640 = lit::<Real>(2.0) * l1_dot;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t3511 = theta1_dot * theta1_dot;
        let t20970 = sin_theta1 * cos_theta2 - cos_theta1 * sin_theta2;
        let t75749 = theta2_dot * t20970;
        let t26712 = sin_theta1 * sin_theta2 + cos_theta1 * cos_theta2;
        let t93372 = theta2_dot * t75749 + theta2_ddot * t26712;
        let t51351 = l2 * t93372;
        let t86928 = sin_theta1 * g + cos_theta1 * z_ddot;
        let t7420 = l1 * lit::<Real>(2.0);
        let t98140 = theta1_ddot * t7420 + theta1_dot * t72640;
        let t46241 = theta2_dot * t26712;
        let t53673 = theta2_dot * t46241 - theta2_ddot * t20970;
        let t68745 = cos_theta1 * g;
        let t21549 = sin_theta1 * z_ddot;
        let t97282 = theta1_dot * t20970;
        let t78046 = theta1_dot * t26712;
        let t18242 = t7313 * t7420;
        let mut dtau_dq = zeros::<Real, 4, 4>();
        dtau_dq[(0, 1)] = -(theta1_dot * t53957 - theta1_ddot * t93641);
        dtau_dq[(0, 2)] = -((t7313 * t41771 + sin_theta1 * p34790 * theta1_ddot) * l1
            + t53957 * t72640 - t93641 * l1_ddot);
        dtau_dq[(0, 3)] = -(theta2_dot * theta2_dot * cos_theta2
            + sin_theta2 * theta2_ddot) * p40513;
        dtau_dq[(1, 1)] = -p34790 * t3511;
        dtau_dq[(1, 2)] = m_p * (t51351 + t86928) + t86928 * m_h;
        dtau_dq[(1, 3)] = -p40513 * t93372;
        dtau_dq[(2, 1)] = m_p * (t51351 + t86928 + t98140) + m_h * (t86928 + t98140);
        dtau_dq[(2, 2)] = l1
            * (m_p * (l2 * t53673 + t68745 - t21549) + m_h * (t68745 - t21549));
        dtau_dq[(2, 3)] = -l1 * p40513 * t53673;
        dtau_dq[(3, 1)] = -p40513 * (theta1_dot * t97282 - theta1_ddot * t26712);
        dtau_dq[(3, 2)] = -p40513
            * (l1 * (theta1_dot * t78046 + theta1_ddot * t20970) + t72640 * t97282
                - l1_ddot * t26712);
        dtau_dq[(3, 3)] = p40513
            * (sin_theta2
                * (l1 * (sin_theta1 * t3511 - theta1_ddot * cos_theta1) - z_ddot
                    - t41771 * t72640 - sin_theta1 * l1_ddot)
                + cos_theta2
                    * (g + l1 * (sin_theta1 * theta1_ddot + cos_theta1 * t3511)
                        + theta1_dot * sin_theta1 * t72640 - cos_theta1 * l1_ddot));
        let mut dtau_dqd = zeros::<Real, 4, 4>();
        dtau_dqd[(0, 1)] = t7313 * cos_theta1 * lit::<Real>(2.0);
        dtau_dqd[(0, 2)] = -lit::<Real>(2.0) * (t53957 * l1 - t93641 * l1_dot);
        dtau_dqd[(0, 3)] = -theta2_dot * sin_theta2 * p98793;
        dtau_dqd[(1, 2)] = -t18242;
        dtau_dqd[(1, 3)] = -t46241 * p98793;
        dtau_dqd[(2, 1)] = t18242;
        dtau_dqd[(2, 2)] = p34790 * l1 * t72640;
        dtau_dqd[(2, 3)] = l1 * t75749 * p98793;
        dtau_dqd[(3, 1)] = t78046 * p98793;
        dtau_dqd[(3, 2)] = -p98793 * (l1 * t97282 - l1_dot * t26712);
        ::crane_models::runtime::StateJacobians {
            by_coordinates: dtau_dq,
            by_velocities: dtau_dqd,
        }
    }

    fn input_matrix<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
    ) -> DMatrix<Real> {
        let theta2 = q[3];
        let m_p = params.m_p;
        let I_h = params.I_h;
        let l2 = params.l2;
        let p63734 = params.p63734;
        let p69179 = params.p69179;
        let p57440 = params.p57440;
        let t9041 = theta2 * lit::<Real>(2.0);
        let cos_t9041 = t9041.simd_cos();
        let mut input = DMatrix::<Real>::zeros(4, 3);
        input[(0, 0)] = lit::<Real>(1.0);
        input[(1, 1)] = lit::<Real>(1.0)
            / ((m_p
                * (l2 * l2 * (m_p * (lit::<Real>(1.0) - cos_t9041) + p63734) + p69179)
                + p57440) * I_h);
        input[(2, 2)] = lit::<Real>(1.0);
        input
    }

    fn generalized_forces<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
        _qd: &SVector<Real, 4>,
        u: &[Real],
    ) -> Result<SVector<Real, 4>, ModelError> {
        if u.len() != 3 {
            return Err(ModelError::WrongLength {
                what: "u",
                expected: 3,
                found: u.len(),
            });
        }
        let theta1 = q[2];
        let theta2 = q[3];
        let M = params.M;
        let m_p = params.m_p;
        let I_h = params.I_h;
        let l2 = params.l2;
        let g = params.g;
        let F_z = u[0];
        let u2 = u[1];
        let F_theta1 = u[2];
        let p63734 = params.p63734;
        let p69179 = params.p69179;
        let p65143 = params.p65143;
        let p74765 = params.p74765;
        let p44195 = params.p44195;
        let p23912 = params.p23912;
        let cos_theta1 = theta1.simd_cos();
        let t11915 = theta1 - lit::<Real>(2.0) * theta2;
        let cos_t11915 = t11915.simd_cos();
        let t8713 = lit::<Real>(2.0) * theta2;
        let cos_t8713 = t8713.simd_cos();
        let mut forces = zeros::<Real, 4, 1>();
        forces[0] = F_z;
        forces[1] = -((p74765 * cos_theta1 + M * p65143 * p44195 * cos_t11915) * g * I_h
            - u2)
            * (lit::<Real>(1.0)
                / (I_h
                    * (m_p
                        * (p69179
                            + l2 * l2 * (m_p * (lit::<Real>(1.0) - cos_t8713) + p63734))
                        + p23912)));
        forces[2] = F_theta1;
        Ok(forces)
    }

    fn generalized_forces_derivatives<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 4>,
        _qd: &SVector<Real, 4>,
        u: &[Real],
    ) -> Result<::crane_models::runtime::StateJacobians<Real, 4>, ModelError> {
        if u.len() != 3 {
            return Err(ModelError::WrongLength {
                what: "u",
                expected: 3,
                found: u.len(),
            });
        }
        let theta1 = q[2];
        let theta2 = q[3];
        let M = params.M;
        let m_p = params.m_p;
        let I_h = params.I_h;
        let l2 = params.l2;
        let g = params.g;
        let u2 = u[1];
        let p63734 = params.p63734;
        let p69179 = params.p69179;
        let p74765 = params.p74765;
        let p23912 = params.p23912;
        let p98677 = params.p98677;
        let p71066 = params.p71066;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t11915 = theta1 - lit::<Real>(2.0) * theta2;
        let (sin_t11915, cos_t11915) = t11915.simd_sin_cos();
        let t8713 = lit::<Real>(2.0) * theta2;
        let (sin_t8713, cos_t8713) = t8713.simd_sin_cos();
        let t20920 = lit::<Real>(1.0)
            / (I_h
                * (m_p
                    * (p69179
                        + l2 * l2 * (m_p * (lit::<Real>(1.0) - cos_t8713) + p63734))
                    + p23912));
        let t10192 = I_h * t20920;
        let mut dforces_dq = zeros::<Real, 4, 4>();
        dforces_dq[(1, 2)] = (p74765 * sin_theta1 + sin_t11915 * p71066) * g * t10192;
        dforces_dq[(1, 3)] = lit::<Real>(2.0) * t10192 * p98677
            * (g
                * (t10192 * (p74765 * cos_theta1 + p71066 * cos_t11915) * sin_t8713
                    - sin_t11915 * M) - t20920 * sin_t8713 * u2);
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
        let l1 = q[1];
        let theta1 = q[2];
        let theta2 = q[3];
        let l1_dot = qd[1];
        let theta1_dot = qd[2];
        let theta2_dot = qd[3];
        let m_h = params.m_h;
        let m_p = params.m_p;
        let I_h = params.I_h;
        let l2 = params.l2;
        let g = params.g;
        let p89276 = params.p89276;
        let p34790 = params.p34790;
        let p40513 = params.p40513;
        let p20704 = params.p20704;
        let p98793 = params.p98793;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t38293 = p34790 * l1;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t20970 = sin_theta1 * cos_theta2 - cos_theta1 * sin_theta2;
        let t26712 = sin_theta1 * sin_theta2 + cos_theta1 * cos_theta2;
        let t60495 = l1 * p40513;
        let t44140 = l1_dot * lit::<Real>(2.0);
        let t89269 = p34790 * theta1_dot;
        let t86914 = cos_theta1 * t89269;
        let t66158 = l1 * t89269;
        let t65374 = sin_theta1 * theta1_dot;
        let t5842 = p40513 * theta2_dot;
        let t4485 = t26712 * theta2_dot;
        let t9833 = t20970 * theta2_dot;
        let t65764 = t26712 * theta1_dot;
        let t91480 = t20970 * theta1_dot;
        let t93641 = p34790 * cos_theta1;
        let t3511 = theta1_dot * theta1_dot;
        let t68745 = cos_theta1 * g;
        let t85358 = lit::<Real>(2.0) * t5842;
        let t5501 = lit::<Real>(2.0) * t66158;
        let mut mass = zeros::<Real, 4, 4>();
        mass[(0, 0)] = p89276;
        mass[(0, 1)] = p34790 * sin_theta1;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = cos_theta1 * t38293;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = cos_theta2 * p40513;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(1, 1)] = p34790;
        mass[(1, 3)] = p40513 * t20970;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(2, 2)] = l1 * t38293 + I_h;
        mass[(2, 3)] = t26712 * t60495;
        mass[(3, 2)] = mass[(2, 3)];
        mass[(3, 3)] = p20704;
        let mut coriolis_force = zeros::<Real, 4, 1>();
        coriolis_force[0] = t44140 * t86914 - t66158 * t65374
            - sin_theta2 * theta2_dot * t5842;
        coriolis_force[1] = -(theta1_dot * t66158 + t5842 * t4485);
        coriolis_force[2] = t44140 * t66158 + l1 * t5842 * t9833;
        coriolis_force[3] = p40513 * t44140 * t65764 - t60495 * theta1_dot * t91480;
        let mut gravity = zeros::<Real, 4, 1>();
        gravity[1] = -g * t93641;
        gravity[2] = sin_theta1 * t38293 * g;
        gravity[3] = p40513 * sin_theta2 * g;
        let (qdd, mass_factor) = ::crane_models::runtime::solve_accelerations(
            &mass,
            &coriolis_force,
            &gravity,
            tau,
            &Self::CHOLESKY_PATTERN,
        )?;
        let z_ddot = qdd[0];
        let l1_ddot = qdd[1];
        let theta1_ddot = qdd[2];
        let theta2_ddot = qdd[3];
        let t69789 = theta2_dot * t9833 + t26712 * theta2_ddot;
        let t88714 = l2 * t69789;
        let t86928 = sin_theta1 * g + cos_theta1 * z_ddot;
        let t93696 = l1 * lit::<Real>(2.0) * theta1_ddot + t44140 * theta1_dot;
        let t46347 = theta2_dot * t4485 - t20970 * theta2_ddot;
        let t21549 = sin_theta1 * z_ddot;
        let mut dtau_dq = zeros::<Real, 4, 4>();
        dtau_dq[(0, 1)] = -(t89269 * t65374 - t93641 * theta1_ddot);
        dtau_dq[(0, 2)] = -(l1
            * (theta1_dot * t86914 + p34790 * sin_theta1 * theta1_ddot)
            + sin_theta1 * t44140 * t89269 - t93641 * l1_ddot);
        dtau_dq[(0, 3)] = -p40513
            * (cos_theta2 * theta2_dot * theta2_dot + sin_theta2 * theta2_ddot);
        dtau_dq[(1, 1)] = -p34790 * t3511;
        dtau_dq[(1, 2)] = m_p * (t88714 + t86928) + t86928 * m_h;
        dtau_dq[(1, 3)] = -p40513 * t69789;
        dtau_dq[(2, 1)] = m_p * (t88714 + t86928 + t93696) + m_h * (t86928 + t93696);
        dtau_dq[(2, 2)] = l1
            * (m_p * (t68745 + l2 * t46347 - t21549) + m_h * (t68745 - t21549));
        dtau_dq[(2, 3)] = -t60495 * t46347;
        dtau_dq[(3, 1)] = -p40513 * (theta1_dot * t91480 - t26712 * theta1_ddot);
        dtau_dq[(3, 2)] = -p40513
            * (l1 * (theta1_dot * t65764 + t20970 * theta1_ddot) + t44140 * t91480
                - t26712 * l1_ddot);
        dtau_dq[(3, 3)] = p40513
            * (sin_theta2
                * (l1 * (sin_theta1 * t3511 - cos_theta1 * theta1_ddot) - z_ddot
                    - cos_theta1 * t44140 * theta1_dot - sin_theta1 * l1_ddot)
                + cos_theta2
                    * (g + l1 * (sin_theta1 * theta1_ddot + cos_theta1 * t3511)
                        + t44140 * t65374 - cos_theta1 * l1_ddot));
        let mut dtau_dqd = zeros::<Real, 4, 4>();
        dtau_dqd[(0, 1)] = lit::<Real>(2.0) * t86914;
        dtau_dqd[(0, 2)] = -lit::<Real>(2.0) * (sin_theta1 * t66158 - l1_dot * t93641);
        dtau_dqd[(0, 3)] = -sin_theta2 * t85358;
        dtau_dqd[(1, 2)] = -t5501;
        dtau_dqd[(1, 3)] = -t26712 * t85358;
        dtau_dqd[(2, 1)] = t5501;
        dtau_dqd[(2, 2)] = t38293 * t44140;
        dtau_dqd[(2, 3)] = l1 * t20970 * t85358;
        dtau_dqd[(3, 1)] = t65764 * p98793;
        dtau_dqd[(3, 2)] = -p98793 * (l1 * t91480 - t26712 * l1_dot);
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
        let z = q[0];
        let l1 = q[1];
        let theta1 = q[2];
        let theta2 = q[3];
        let l2 = params.l2;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t49872 = l1 * sin_theta1;
        let t29707 = l1 * cos_theta1;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let mut points = DMatrix::<Real>::zeros(3, 3);
        points[(0, 0)] = z;
        points[(0, 1)] = z + t49872;
        points[(2, 1)] = -t29707;
        points[(0, 2)] = z + t49872 + l2 * sin_theta2;
        points[(2, 2)] = -(t29707 + l2 * cos_theta2);
        points
    }
}
