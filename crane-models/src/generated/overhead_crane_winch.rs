// @generated from models/overhead_crane_winch.toml by `cargo run --release -p build-tools -- generate`.
// Do not edit: change the model file and regenerate. `cargo run --release -p build-tools -- check` fails while this file is stale.

//! 3D overhead crane with hoist winch, friction and payload drag.
//!
//! Source: representative laboratory crane; kinematics as overhead_crane_3d (Laus et al., eq. (1)) with the rope length a coordinate.
//!
//! Generated from `models/overhead_crane_winch.toml`.
//!
//! # Equations of motion
//!
//! M(q) q̈ + C(q, q̇) q̇ + G(q) = τ(q, q̇, u) with q = (x, y, l, alpha, beta), as derived, before factoring (`x_dot` is the velocity of `x`; entries not listed are zero).
//!
//! M, the mass matrix (symmetric: its upper triangle):
//!
//! ```text
//! M[0][0] = m_t + m_p
//! M[0][2] = m_p*cos(beta)*sin(alpha)
//! M[0][3] = l*m_p*cos(beta)*cos(alpha)
//! M[0][4] = -l*m_p*sin(beta)*sin(alpha)
//! M[1][1] = m_t + m_b + m_p
//! M[1][2] = m_p*sin(beta)
//! M[1][4] = l*m_p*cos(beta)
//! M[2][2] = m_p + J_w*r_d^-2
//! M[3][3] = l^2*m_p*cos(beta)^2
//! M[4][4] = l^2*m_p
//! ```
//!
//! C q̇, the Coriolis and centrifugal forces (C from Christoffel symbols):
//!
//! ```text
//! Cqd[0] = -2*l*alpha_dot*beta_dot*m_p*sin(beta)*cos(alpha)
//!          - l*alpha_dot^2*m_p*cos(beta)*sin(alpha) - l*beta_dot^2*m_p*cos(beta)*sin(alpha)
//!          + 2*l_dot*alpha_dot*m_p*cos(beta)*cos(alpha)
//!          - 2*l_dot*beta_dot*m_p*sin(beta)*sin(alpha)
//! Cqd[1] = -l*beta_dot^2*m_p*sin(beta) + 2*l_dot*beta_dot*m_p*cos(beta)
//! Cqd[2] = -l*alpha_dot^2*m_p*cos(beta)^2 - l*beta_dot^2*m_p
//! Cqd[3] = 2*l*l_dot*alpha_dot*m_p*cos(beta)^2 - 2*l^2*alpha_dot*beta_dot*m_p*sin(beta)*cos(beta)
//! Cqd[4] = 2*l*l_dot*beta_dot*m_p + l^2*alpha_dot^2*m_p*sin(beta)*cos(beta)
//! ```
//!
//! G = ∂V/∂q, the gravity vector:
//!
//! ```text
//! G[2] = -m_p*g*cos(beta)*cos(alpha)
//! G[3] = l*m_p*g*cos(beta)*sin(alpha)
//! G[4] = l*m_p*g*sin(beta)*cos(alpha)
//! ```
//!
//! B, the input map (row: coordinate, column: input):
//!
//! ```text
//! B[0][0] = 1
//! B[1][1] = 1
//! B[2][2] = -r_d^-1
//! ```
//!
//! τ = B u + Q − ∂D/∂q̇, the generalized forces:
//!
//! ```text
//! tau[0] = -l*alpha_dot*k_d*cos(beta)*cos(alpha)*abs(l*alpha_dot*cos(beta)*cos(alpha)
//!          - l*beta_dot*sin(beta)*sin(alpha) + x_dot + l_dot*cos(beta)*sin(alpha) - w_x)
//!          + l*beta_dot*k_d*sin(beta)*sin(alpha)*abs(l*alpha_dot*cos(beta)*cos(alpha)
//!          - l*beta_dot*sin(beta)*sin(alpha) + x_dot + l_dot*cos(beta)*sin(alpha) - w_x)
//!          - x_dot*b_x - x_dot*k_d*abs(l*alpha_dot*cos(beta)*cos(alpha)
//!          - l*beta_dot*sin(beta)*sin(alpha) + x_dot + l_dot*cos(beta)*sin(alpha) - w_x)
//!          - l_dot*k_d*cos(beta)*sin(alpha)*abs(l*alpha_dot*cos(beta)*cos(alpha)
//!          - l*beta_dot*sin(beta)*sin(alpha) + x_dot + l_dot*cos(beta)*sin(alpha) - w_x)
//!          - F_cx*tanh(x_dot*v_s^-1) + k_d*w_x*abs(l*alpha_dot*cos(beta)*cos(alpha)
//!          - l*beta_dot*sin(beta)*sin(alpha) + x_dot + l_dot*cos(beta)*sin(alpha) - w_x) + F_x
//! tau[1] = -l*beta_dot*k_d*cos(beta)*abs(l*beta_dot*cos(beta) + y_dot + l_dot*sin(beta) - w_y)
//!          - y_dot*b_y - y_dot*k_d*abs(l*beta_dot*cos(beta) + y_dot + l_dot*sin(beta) - w_y)
//!          - l_dot*k_d*sin(beta)*abs(l*beta_dot*cos(beta) + y_dot + l_dot*sin(beta) - w_y)
//!          - F_cy*tanh(y_dot*v_s^-1) + k_d*w_y*abs(l*beta_dot*cos(beta) + y_dot + l_dot*sin(beta)
//!          - w_y) + F_y
//! tau[2] = -l*alpha_dot*k_d*cos(beta)^2*sin(alpha)*cos(alpha)*abs(l*alpha_dot*cos(beta)*cos(alpha)
//!          - l*beta_dot*sin(beta)*sin(alpha) + x_dot + l_dot*cos(beta)*sin(alpha) - w_x)
//!          + l*alpha_dot*k_d*cos(beta)^2*sin(alpha)*cos(alpha)*abs(l*alpha_dot*cos(beta)*sin(alpha)
//!          + l*beta_dot*sin(beta)*cos(alpha) - l_dot*cos(beta)*cos(alpha))
//!          - l*beta_dot*k_d*sin(beta)*cos(beta)*cos(alpha)^2*abs(l*alpha_dot*cos(beta)*cos(alpha)
//!          - l*beta_dot*sin(beta)*sin(alpha) + x_dot + l_dot*cos(beta)*sin(alpha) - w_x)
//!          + l*beta_dot*k_d*sin(beta)*cos(beta)*cos(alpha)^2*abs(l*alpha_dot*cos(beta)*sin(alpha)
//!          + l*beta_dot*sin(beta)*cos(alpha) - l_dot*cos(beta)*cos(alpha))
//!          + l*beta_dot*k_d*sin(beta)*cos(beta)*abs(l*alpha_dot*cos(beta)*cos(alpha)
//!          - l*beta_dot*sin(beta)*sin(alpha) + x_dot + l_dot*cos(beta)*sin(alpha) - w_x)
//!          - l*beta_dot*k_d*sin(beta)*cos(beta)*abs(l*beta_dot*cos(beta) + y_dot + l_dot*sin(beta)
//!          - w_y) - x_dot*k_d*cos(beta)*sin(alpha)*abs(l*alpha_dot*cos(beta)*cos(alpha)
//!          - l*beta_dot*sin(beta)*sin(alpha) + x_dot + l_dot*cos(beta)*sin(alpha) - w_x)
//!          - y_dot*k_d*sin(beta)*abs(l*beta_dot*cos(beta) + y_dot + l_dot*sin(beta) - w_y)
//!          - l_dot*b_l + l_dot*k_d*cos(beta)^2*cos(alpha)^2*abs(l*alpha_dot*cos(beta)*cos(alpha)
//!          - l*beta_dot*sin(beta)*sin(alpha) + x_dot + l_dot*cos(beta)*sin(alpha) - w_x)
//!          - l_dot*k_d*cos(beta)^2*cos(alpha)^2*abs(l*alpha_dot*cos(beta)*sin(alpha)
//!          + l*beta_dot*sin(beta)*cos(alpha) - l_dot*cos(beta)*cos(alpha))
//!          - l_dot*k_d*cos(beta)^2*abs(l*alpha_dot*cos(beta)*cos(alpha)
//!          - l*beta_dot*sin(beta)*sin(alpha) + x_dot + l_dot*cos(beta)*sin(alpha) - w_x)
//!          + l_dot*k_d*cos(beta)^2*abs(l*beta_dot*cos(beta) + y_dot + l_dot*sin(beta) - w_y)
//!          - l_dot*k_d*abs(l*beta_dot*cos(beta) + y_dot + l_dot*sin(beta) - w_y) - r_d^-1*tau_w
//!          + k_d*w_x*cos(beta)*sin(alpha)*abs(l*alpha_dot*cos(beta)*cos(alpha)
//!          - l*beta_dot*sin(beta)*sin(alpha) + x_dot + l_dot*cos(beta)*sin(alpha) - w_x)
//!          + k_d*w_y*sin(beta)*abs(l*beta_dot*cos(beta) + y_dot + l_dot*sin(beta) - w_y)
//! tau[3] = -l*x_dot*k_d*cos(beta)*cos(alpha)*abs(l*alpha_dot*cos(beta)*cos(alpha)
//!          - l*beta_dot*sin(beta)*sin(alpha) + x_dot + l_dot*cos(beta)*sin(alpha) - w_x)
//!          - l*l_dot*k_d*cos(beta)^2*sin(alpha)*cos(alpha)*abs(l*alpha_dot*cos(beta)*cos(alpha)
//!          - l*beta_dot*sin(beta)*sin(alpha) + x_dot + l_dot*cos(beta)*sin(alpha) - w_x)
//!          + l*l_dot*k_d*cos(beta)^2*sin(alpha)*cos(alpha)*abs(l*alpha_dot*cos(beta)*sin(alpha)
//!          + l*beta_dot*sin(beta)*cos(alpha) - l_dot*cos(beta)*cos(alpha))
//!          + l*k_d*w_x*cos(beta)*cos(alpha)*abs(l*alpha_dot*cos(beta)*cos(alpha)
//!          - l*beta_dot*sin(beta)*sin(alpha) + x_dot + l_dot*cos(beta)*sin(alpha) - w_x)
//!          - l^2*alpha_dot*k_d*cos(beta)^2*cos(alpha)^2*abs(l*alpha_dot*cos(beta)*cos(alpha)
//!          - l*beta_dot*sin(beta)*sin(alpha) + x_dot + l_dot*cos(beta)*sin(alpha) - w_x)
//!          + l^2*alpha_dot*k_d*cos(beta)^2*cos(alpha)^2*abs(l*alpha_dot*cos(beta)*sin(alpha)
//!          + l*beta_dot*sin(beta)*cos(alpha) - l_dot*cos(beta)*cos(alpha))
//!          - l^2*alpha_dot*k_d*cos(beta)^2*abs(l*alpha_dot*cos(beta)*sin(alpha)
//!          + l*beta_dot*sin(beta)*cos(alpha) - l_dot*cos(beta)*cos(alpha))
//!          + l^2*beta_dot*k_d*sin(beta)*cos(beta)*sin(alpha)*cos(alpha)*abs(l*alpha_dot*cos(beta)*cos(alpha)
//!          - l*beta_dot*sin(beta)*sin(alpha) + x_dot + l_dot*cos(beta)*sin(alpha) - w_x)
//!          - l^2*beta_dot*k_d*sin(beta)*cos(beta)*sin(alpha)*cos(alpha)*abs(l*alpha_dot*cos(beta)*sin(alpha)
//!          + l*beta_dot*sin(beta)*cos(alpha) - l_dot*cos(beta)*cos(alpha)) - alpha_dot*c_s
//! tau[4] = l*x_dot*k_d*sin(beta)*sin(alpha)*abs(l*alpha_dot*cos(beta)*cos(alpha)
//!          - l*beta_dot*sin(beta)*sin(alpha) + x_dot + l_dot*cos(beta)*sin(alpha) - w_x)
//!          - l*y_dot*k_d*cos(beta)*abs(l*beta_dot*cos(beta) + y_dot + l_dot*sin(beta) - w_y)
//!          - l*l_dot*k_d*sin(beta)*cos(beta)*cos(alpha)^2*abs(l*alpha_dot*cos(beta)*cos(alpha)
//!          - l*beta_dot*sin(beta)*sin(alpha) + x_dot + l_dot*cos(beta)*sin(alpha) - w_x)
//!          + l*l_dot*k_d*sin(beta)*cos(beta)*cos(alpha)^2*abs(l*alpha_dot*cos(beta)*sin(alpha)
//!          + l*beta_dot*sin(beta)*cos(alpha) - l_dot*cos(beta)*cos(alpha))
//!          + l*l_dot*k_d*sin(beta)*cos(beta)*abs(l*alpha_dot*cos(beta)*cos(alpha)
//!          - l*beta_dot*sin(beta)*sin(alpha) + x_dot + l_dot*cos(beta)*sin(alpha) - w_x)
//!          - l*l_dot*k_d*sin(beta)*cos(beta)*abs(l*beta_dot*cos(beta) + y_dot + l_dot*sin(beta)
//!          - w_y) - l*k_d*w_x*sin(beta)*sin(alpha)*abs(l*alpha_dot*cos(beta)*cos(alpha)
//!          - l*beta_dot*sin(beta)*sin(alpha) + x_dot + l_dot*cos(beta)*sin(alpha) - w_x)
//!          + l*k_d*w_y*cos(beta)*abs(l*beta_dot*cos(beta) + y_dot + l_dot*sin(beta) - w_y)
//!          + l^2*alpha_dot*k_d*sin(beta)*cos(beta)*sin(alpha)*cos(alpha)*abs(l*alpha_dot*cos(beta)*cos(alpha)
//!          - l*beta_dot*sin(beta)*sin(alpha) + x_dot + l_dot*cos(beta)*sin(alpha) - w_x)
//!          - l^2*alpha_dot*k_d*sin(beta)*cos(beta)*sin(alpha)*cos(alpha)*abs(l*alpha_dot*cos(beta)*sin(alpha)
//!          + l*beta_dot*sin(beta)*cos(alpha) - l_dot*cos(beta)*cos(alpha))
//!          - l^2*beta_dot*k_d*cos(beta)^2*cos(alpha)^2*abs(l*alpha_dot*cos(beta)*cos(alpha)
//!          - l*beta_dot*sin(beta)*sin(alpha) + x_dot + l_dot*cos(beta)*sin(alpha) - w_x)
//!          + l^2*beta_dot*k_d*cos(beta)^2*cos(alpha)^2*abs(l*alpha_dot*cos(beta)*sin(alpha)
//!          + l*beta_dot*sin(beta)*cos(alpha) - l_dot*cos(beta)*cos(alpha))
//!          + l^2*beta_dot*k_d*cos(beta)^2*abs(l*alpha_dot*cos(beta)*cos(alpha)
//!          - l*beta_dot*sin(beta)*sin(alpha) + x_dot + l_dot*cos(beta)*sin(alpha) - w_x)
//!          - l^2*beta_dot*k_d*cos(beta)^2*abs(l*beta_dot*cos(beta) + y_dot + l_dot*sin(beta)
//!          - w_y) + l^2*beta_dot*k_d*cos(alpha)^2*abs(l*alpha_dot*cos(beta)*cos(alpha)
//!          - l*beta_dot*sin(beta)*sin(alpha) + x_dot + l_dot*cos(beta)*sin(alpha) - w_x)
//!          - l^2*beta_dot*k_d*cos(alpha)^2*abs(l*alpha_dot*cos(beta)*sin(alpha)
//!          + l*beta_dot*sin(beta)*cos(alpha) - l_dot*cos(beta)*cos(alpha))
//!          - l^2*beta_dot*k_d*abs(l*alpha_dot*cos(beta)*cos(alpha)
//!          - l*beta_dot*sin(beta)*sin(alpha) + x_dot + l_dot*cos(beta)*sin(alpha) - w_x)
//!          - beta_dot*c_s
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
    /// trolley mass (unit: kg).
    pub m_t: Real,
    /// bridge mass (unit: kg).
    pub m_b: Real,
    /// payload mass (unit: kg).
    pub m_p: Real,
    /// winch motor and drum inertia, reflected on the drum (unit: kg m^2).
    pub J_w: Real,
    /// drum radius (unit: m).
    pub r_d: Real,
    /// acceleration due to gravity (unit: m/s^2).
    pub g: Real,
    /// viscous friction of the trolley (unit: N s/m).
    pub b_x: Real,
    /// viscous friction of the bridge (unit: N s/m).
    pub b_y: Real,
    /// Coulomb friction force of the trolley (unit: N).
    pub F_cx: Real,
    /// Coulomb friction force of the bridge (unit: N).
    pub F_cy: Real,
    /// velocity scale of the smoothed Coulomb friction (tanh) (unit: m/s).
    pub v_s: Real,
    /// axial damping of the rope and the hoist (unit: N s/m).
    pub b_l: Real,
    /// damping of the swing at the rope's attachment (unit: N m s).
    pub c_s: Real,
    /// drag constant rho c_D A / 2 of the payload (air 1.2 kg/m^3, c_D 1.05, A 0.04 m^2) (unit: kg/m).
    pub k_d: Real,
    /// wind velocity along x_w (unit: m/s).
    pub w_x: Real,
    /// wind velocity along y_w (unit: m/s).
    pub w_y: Real,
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
    /// `p86549 = m_t + m_p + m_b`
    p86549: Real,
    /// `p40408 = m_p + J_w*(1/r_d)^2`
    p40408: Real,
    /// `p71496 = m_p*g`
    p71496: Real,
    /// `p95692 = m_t + m_b`
    p95692: Real,
    /// `p91747 = (1/r_d)^2`
    p91747: Real,
    /// `p13735 = 2*m_p`
    p13735: Real,
    /// `p23616 = -(1/r_d)`
    p23616: Real,
    /// `p37631 = 1/v_s`
    p37631: Real,
    /// `p70298 = 1/r_d`
    p70298: Real,
}

impl<Real: SimdRealField + Copy> Params<Real> {
    /// The parameters from their values, with everything computed from them alone.
    pub fn new(values: ParameterValues<Real>) -> Self {
        let m_t = values.m_t;
        let m_b = values.m_b;
        let m_p = values.m_p;
        let J_w = values.J_w;
        let r_d = values.r_d;
        let g = values.g;
        let v_s = values.v_s;
        let t96780 = lit::<Real>(1.0) / r_d;
        let t79949 = t96780 * t96780;
        Params {
            values,
            p3490: m_t + m_p,
            p86549: m_t + m_p + m_b,
            p40408: m_p + J_w * t79949,
            p71496: m_p * g,
            p95692: m_t + m_b,
            p91747: t79949,
            p13735: m_p * lit::<Real>(2.0),
            p23616: -t96780,
            p37631: lit::<Real>(1.0) / v_s,
            p70298: t96780,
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

/// 3D overhead crane with hoist winch, friction and payload drag (`models/overhead_crane_winch.toml`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OverheadCraneWinch;

impl LagrangianModel<5> for OverheadCraneWinch {
    type Params<Real: SimdRealField + Copy> = Params<Real>;
    const ID: &'static str = "overhead_crane_winch";
    const NAME: &'static str = "OverheadCraneWinch";
    const TITLE: &'static str = "3D overhead crane with hoist winch, friction and payload drag";
    const SOURCE: &'static str = "representative laboratory crane; kinematics as overhead_crane_3d (Laus et al., eq. (1)) with the rope length a coordinate";
    const COORDINATES: &'static [CoordinateInfo] = &[
        CoordinateInfo {
            name: "x",
            unit: "m",
            doc: "trolley position along the bridge (x_w)",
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
            doc: "bridge position along the runway (y_w)",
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
            name: "l",
            unit: "m",
            doc: "rope length from the drum to the payload",
            actuated: false,
            domain: Interval {
                lower: Some(0.1),
                upper: None,
                lower_inclusive: false,
                upper_inclusive: false,
                text: "l > 0.1",
            },
        },
        CoordinateInfo {
            name: "alpha",
            unit: "rad",
            doc: "cable angle in the x-z plane",
            actuated: false,
            domain: Interval {
                lower: Some(-1.5707963267948966),
                upper: Some(1.5707963267948966),
                lower_inclusive: false,
                upper_inclusive: false,
                text: "abs(alpha) < pi/2",
            },
        },
        CoordinateInfo {
            name: "beta",
            unit: "rad",
            doc: "cable angle out of the x-z plane",
            actuated: false,
            domain: Interval {
                lower: Some(-1.5707963267948966),
                upper: Some(1.5707963267948966),
                lower_inclusive: false,
                upper_inclusive: false,
                text: "abs(beta) < pi/2",
            },
        },
    ];
    const PARAMETERS: &'static [ParameterInfo] = &[
        ParameterInfo {
            name: "m_t",
            unit: "kg",
            doc: "trolley mass",
            default: 10.0,
        },
        ParameterInfo {
            name: "m_b",
            unit: "kg",
            doc: "bridge mass",
            default: 25.0,
        },
        ParameterInfo {
            name: "m_p",
            unit: "kg",
            doc: "payload mass",
            default: 5.0,
        },
        ParameterInfo {
            name: "J_w",
            unit: "kg m^2",
            doc: "winch motor and drum inertia, reflected on the drum",
            default: 0.01,
        },
        ParameterInfo {
            name: "r_d",
            unit: "m",
            doc: "drum radius",
            default: 0.05,
        },
        ParameterInfo {
            name: "g",
            unit: "m/s^2",
            doc: "acceleration due to gravity",
            default: 9.81,
        },
        ParameterInfo {
            name: "b_x",
            unit: "N s/m",
            doc: "viscous friction of the trolley",
            default: 20.0,
        },
        ParameterInfo {
            name: "b_y",
            unit: "N s/m",
            doc: "viscous friction of the bridge",
            default: 30.0,
        },
        ParameterInfo {
            name: "F_cx",
            unit: "N",
            doc: "Coulomb friction force of the trolley",
            default: 5.0,
        },
        ParameterInfo {
            name: "F_cy",
            unit: "N",
            doc: "Coulomb friction force of the bridge",
            default: 8.0,
        },
        ParameterInfo {
            name: "v_s",
            unit: "m/s",
            doc: "velocity scale of the smoothed Coulomb friction (tanh)",
            default: 0.01,
        },
        ParameterInfo {
            name: "b_l",
            unit: "N s/m",
            doc: "axial damping of the rope and the hoist",
            default: 5.0,
        },
        ParameterInfo {
            name: "c_s",
            unit: "N m s",
            doc: "damping of the swing at the rope's attachment",
            default: 0.05,
        },
        ParameterInfo {
            name: "k_d",
            unit: "kg/m",
            doc: "drag constant rho c_D A / 2 of the payload (air 1.2 kg/m^3, c_D 1.05, A 0.04 m^2)",
            default: 0.025,
        },
        ParameterInfo {
            name: "w_x",
            unit: "m/s",
            doc: "wind velocity along x_w",
            default: 2.0,
        },
        ParameterInfo {
            name: "w_y",
            unit: "m/s",
            doc: "wind velocity along y_w",
            default: 0.0,
        },
    ];
    const INPUTS: &'static [InputInfo] = &[
        InputInfo {
            name: "F_x",
            unit: "N",
            doc: "trolley drive force",
            min: Some(-200.0),
            max: Some(200.0),
            acts_on: Some(0),
        },
        InputInfo {
            name: "F_y",
            unit: "N",
            doc: "bridge drive force",
            min: Some(-300.0),
            max: Some(300.0),
            acts_on: Some(1),
        },
        InputInfo {
            name: "tau_w",
            unit: "N m",
            doc: "winch motor torque; positive hoists (shortens the rope)",
            min: Some(-10.0),
            max: Some(10.0),
            acts_on: None,
        },
    ];
    const CHOLESKY_PATTERN: [[bool; 5]; 5] = [
        [true, false, true, true, true],
        [false, true, true, false, true],
        [true, true, true, true, true],
        [true, false, true, true, true],
        [true, true, true, true, true],
    ];
    const VISUAL: visual::Scene = visual::Scene {
        points: &["trolley", "payload"],
        links: &[
            visual::Link {
                name: "rope",
                from: 0,
                to: 1,
                kind: visual::LinkKind::Rope,
                radius: Some(visual::Size::Metres(0.01)),
            },
        ],
        bodies: &[
            visual::Body {
                name: "trolley",
                at: 0,
                shape: visual::Shape::Box(
                    Some([
                        visual::Size::Metres(0.3),
                        visual::Size::Metres(0.25),
                        visual::Size::Metres(0.12),
                    ]),
                ),
            },
            visual::Body {
                name: "payload",
                at: 1,
                shape: visual::Shape::Sphere(Some(visual::Size::Metres(0.1))),
            },
        ],
        trace: Some(1),
    };
    fn params_from_slice<Real: SimdRealField + Copy>(
        values: &[Real],
    ) -> Option<Params<Real>> {
        if values.len() != 16 {
            return None;
        }
        Some(
            Params::new(ParameterValues {
                m_t: values[0],
                m_b: values[1],
                m_p: values[2],
                J_w: values[3],
                r_d: values[4],
                g: values[5],
                b_x: values[6],
                b_y: values[7],
                F_cx: values[8],
                F_cy: values[9],
                v_s: values[10],
                b_l: values[11],
                c_s: values[12],
                k_d: values[13],
                w_x: values[14],
                w_y: values[15],
            }),
        )
    }

    fn params_to_vec<Real: SimdRealField + Copy>(params: &Params<Real>) -> Vec<Real> {
        vec![
            params.m_t, params.m_b, params.m_p, params.J_w, params.r_d, params.g, params
            .b_x, params.b_y, params.F_cx, params.F_cy, params.v_s, params.b_l, params
            .c_s, params.k_d, params.w_x, params.w_y
        ]
    }

    fn mass_matrix<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 5>,
    ) -> SMatrix<Real, 5, 5> {
        let l = q[2];
        let alpha = q[3];
        let beta = q[4];
        let m_p = params.m_p;
        let p3490 = params.p3490;
        let p86549 = params.p86549;
        let p40408 = params.p40408;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t40721 = m_p * cos_beta;
        let t72301 = l * l;
        let mut mass = zeros::<Real, 5, 5>();
        mass[(0, 0)] = p3490;
        mass[(0, 2)] = sin_alpha * t40721;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = t40721 * l * cos_alpha;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = -sin_alpha * m_p * l * sin_beta;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(1, 1)] = p86549;
        mass[(1, 2)] = m_p * sin_beta;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 4)] = t40721 * l;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(2, 2)] = p40408;
        mass[(3, 3)] = m_p * t72301 * cos_beta * cos_beta;
        mass[(4, 4)] = m_p * t72301;
        mass
    }

    fn coriolis_matrix<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 5>,
        qd: &SVector<Real, 5>,
    ) -> SMatrix<Real, 5, 5> {
        let l = q[2];
        let alpha = q[3];
        let beta = q[4];
        let l_dot = qd[2];
        let alpha_dot = qd[3];
        let beta_dot = qd[4];
        let m_p = params.m_p;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t40721 = m_p * cos_beta;
        let t69791 = cos_alpha * t40721;
        let t95212 = sin_beta * beta_dot;
        let t23872 = m_p * sin_alpha;
        let t99353 = m_p * l;
        let t83536 = alpha_dot * t99353;
        let t62068 = cos_beta * sin_alpha;
        let t85301 = cos_beta * cos_beta;
        let t24649 = t83536 * t85301;
        let t13012 = beta_dot * t99353;
        let t28381 = t40721 * l * l;
        let t98264 = alpha_dot * sin_beta * t28381;
        let mut coriolis = zeros::<Real, 5, 5>();
        coriolis[(0, 2)] = alpha_dot * t69791 - t95212 * t23872;
        coriolis[(0, 3)] = t69791 * l_dot - t83536 * t62068
            - cos_alpha * t95212 * t99353;
        coriolis[(0, 4)] = -(sin_beta * t23872 * l_dot + cos_alpha * sin_beta * t83536
            + beta_dot * t99353 * t62068);
        coriolis[(1, 2)] = t40721 * beta_dot;
        coriolis[(1, 4)] = t40721 * l_dot - t95212 * t99353;
        coriolis[(2, 3)] = -t24649;
        coriolis[(2, 4)] = -t13012;
        coriolis[(3, 2)] = t24649;
        coriolis[(3, 3)] = l_dot * t99353 * t85301 - t95212 * t28381;
        coriolis[(3, 4)] = -t98264;
        coriolis[(4, 2)] = t13012;
        coriolis[(4, 3)] = t98264;
        coriolis[(4, 4)] = l_dot * t99353;
        coriolis
    }

    fn gravity_vector<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 5>,
    ) -> SVector<Real, 5> {
        let l = q[2];
        let alpha = q[3];
        let beta = q[4];
        let p71496 = params.p71496;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t61532 = cos_beta * p71496;
        let mut gravity = zeros::<Real, 5, 1>();
        gravity[2] = -cos_alpha * t61532;
        gravity[3] = t61532 * l * sin_alpha;
        gravity[4] = cos_alpha * p71496 * l * sin_beta;
        gravity
    }

    fn mass_matrix_dot<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 5>,
        qd: &SVector<Real, 5>,
    ) -> SMatrix<Real, 5, 5> {
        let l = q[2];
        let alpha = q[3];
        let beta = q[4];
        let l_dot = qd[2];
        let alpha_dot = qd[3];
        let beta_dot = qd[4];
        let m_p = params.m_p;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t21229 = alpha_dot * cos_beta;
        let t88670 = beta_dot * sin_beta;
        let t26441 = cos_beta * beta_dot;
        let t37074 = t88670 * l;
        let t76381 = cos_beta * l_dot;
        let t11047 = lit::<Real>(2.0) * m_p * l;
        let mut mass_dot = zeros::<Real, 5, 5>();
        mass_dot[(0, 2)] = (cos_alpha * t21229 - sin_alpha * t88670) * m_p;
        mass_dot[(2, 0)] = mass_dot[(0, 2)];
        mass_dot[(0, 3)] = -m_p
            * ((t21229 * sin_alpha + cos_alpha * t88670) * l
                - cos_alpha * cos_beta * l_dot);
        mass_dot[(3, 0)] = mass_dot[(0, 3)];
        mass_dot[(0, 4)] = -m_p
            * (l * (cos_alpha * alpha_dot * sin_beta + sin_alpha * t26441)
                + sin_alpha * sin_beta * l_dot);
        mass_dot[(4, 0)] = mass_dot[(0, 4)];
        mass_dot[(1, 2)] = m_p * t26441;
        mass_dot[(2, 1)] = mass_dot[(1, 2)];
        mass_dot[(1, 4)] = -m_p * (t37074 - t76381);
        mass_dot[(4, 1)] = mass_dot[(1, 4)];
        mass_dot[(3, 3)] = cos_beta * (t76381 - t37074) * t11047;
        mass_dot[(4, 4)] = l_dot * t11047;
        mass_dot
    }

    fn mass_coriolis_gravity<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 5>,
        qd: &SVector<Real, 5>,
    ) -> ::crane_models::runtime::MassCoriolisGravity<Real, 5> {
        let l = q[2];
        let alpha = q[3];
        let beta = q[4];
        let l_dot = qd[2];
        let alpha_dot = qd[3];
        let beta_dot = qd[4];
        let m_p = params.m_p;
        let g = params.g;
        let p3490 = params.p3490;
        let p86549 = params.p86549;
        let p40408 = params.p40408;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t40721 = m_p * cos_beta;
        let t99353 = m_p * l;
        let t1656 = cos_beta * t99353;
        let t5681 = t99353 * sin_beta;
        let t72301 = l * l;
        let t85301 = cos_beta * cos_beta;
        let t88895 = t40721 * cos_alpha;
        let t61033 = sin_beta * sin_alpha * m_p;
        let t87372 = sin_alpha * t1656;
        let t16633 = cos_alpha * t5681;
        let t35831 = t99353 * t85301;
        let t10095 = alpha_dot * t35831;
        let t7982 = t99353 * beta_dot;
        let t51971 = t40721 * sin_beta * t72301;
        let t15574 = alpha_dot * t51971;
        let mut mass = zeros::<Real, 5, 5>();
        mass[(0, 0)] = p3490;
        mass[(0, 2)] = sin_alpha * t40721;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = cos_alpha * t1656;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = -sin_alpha * t5681;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(1, 1)] = p86549;
        mass[(1, 2)] = m_p * sin_beta;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 4)] = t1656;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(2, 2)] = p40408;
        mass[(3, 3)] = m_p * t72301 * t85301;
        mass[(4, 4)] = m_p * t72301;
        let mut coriolis = zeros::<Real, 5, 5>();
        coriolis[(0, 2)] = alpha_dot * t88895 - beta_dot * t61033;
        coriolis[(0, 3)] = t88895 * l_dot - alpha_dot * t87372 - beta_dot * t16633;
        coriolis[(0, 4)] = -(t61033 * l_dot + alpha_dot * t16633 + beta_dot * t87372);
        coriolis[(1, 2)] = t40721 * beta_dot;
        coriolis[(1, 4)] = t40721 * l_dot - t5681 * beta_dot;
        coriolis[(2, 3)] = -t10095;
        coriolis[(2, 4)] = -t7982;
        coriolis[(3, 2)] = t10095;
        coriolis[(3, 3)] = l_dot * t35831 - beta_dot * t51971;
        coriolis[(3, 4)] = -t15574;
        coriolis[(4, 2)] = t7982;
        coriolis[(4, 3)] = t15574;
        coriolis[(4, 4)] = t99353 * l_dot;
        let mut gravity = zeros::<Real, 5, 1>();
        gravity[2] = -t88895 * g;
        gravity[3] = t87372 * g;
        gravity[4] = t16633 * g;
        ::crane_models::runtime::MassCoriolisGravity {
            mass_matrix: mass,
            coriolis_matrix: coriolis,
            gravity_vector: gravity,
        }
    }

    fn mass_coriolis_force_gravity<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 5>,
        qd: &SVector<Real, 5>,
    ) -> ::crane_models::runtime::MassCoriolisForceGravity<Real, 5> {
        let l = q[2];
        let alpha = q[3];
        let beta = q[4];
        let l_dot = qd[2];
        let alpha_dot = qd[3];
        let beta_dot = qd[4];
        let m_p = params.m_p;
        let g = params.g;
        let p3490 = params.p3490;
        let p86549 = params.p86549;
        let p40408 = params.p40408;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t40721 = m_p * cos_beta;
        let t99353 = m_p * l;
        let t56069 = sin_alpha * sin_beta;
        let t72301 = l * l;
        let t85301 = cos_beta * cos_beta;
        let t60345 = l_dot * lit::<Real>(2.0);
        let t93759 = t60345 * beta_dot;
        let t24248 = t99353 * alpha_dot;
        let t55174 = sin_alpha * cos_beta;
        let t7982 = t99353 * beta_dot;
        let t68686 = sin_beta * alpha_dot;
        let t95173 = lit::<Real>(2.0) * t68686;
        let t71579 = beta_dot * t7982;
        let t81560 = t85301 * t24248;
        let t91280 = t40721 * t72301;
        let t49848 = cos_alpha * g;
        let mut mass = zeros::<Real, 5, 5>();
        mass[(0, 0)] = p3490;
        mass[(0, 2)] = sin_alpha * t40721;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = cos_beta * cos_alpha * t99353;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = -t99353 * t56069;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(1, 1)] = p86549;
        mass[(1, 2)] = m_p * sin_beta;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 4)] = cos_beta * t99353;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(2, 2)] = p40408;
        mass[(3, 3)] = m_p * t72301 * t85301;
        mass[(4, 4)] = m_p * t72301;
        let mut coriolis_force = zeros::<Real, 5, 1>();
        coriolis_force[0] = t40721 * cos_alpha * alpha_dot * t60345
            - m_p * t56069 * t93759 - alpha_dot * t24248 * t55174
            - cos_alpha * t7982 * t95173 - t55174 * t71579;
        coriolis_force[1] = t40721 * t93759 - sin_beta * t71579;
        coriolis_force[2] = -(t71579 + alpha_dot * t81560);
        coriolis_force[3] = t60345 * t81560 - beta_dot * t95173 * t91280;
        coriolis_force[4] = t60345 * t7982 + alpha_dot * t68686 * t91280;
        let mut gravity = zeros::<Real, 5, 1>();
        gravity[2] = -t40721 * t49848;
        gravity[3] = t99353 * t55174 * g;
        gravity[4] = t99353 * sin_beta * t49848;
        ::crane_models::runtime::MassCoriolisForceGravity {
            mass_matrix: mass,
            coriolis_force: coriolis_force,
            gravity_vector: gravity,
        }
    }

    fn gravity_jacobian<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 5>,
    ) -> SMatrix<Real, 5, 5> {
        let l = q[2];
        let alpha = q[3];
        let beta = q[4];
        let p71496 = params.p71496;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t61532 = cos_beta * p71496;
        let t65285 = p71496 * sin_beta;
        let t94604 = t61532 * cos_alpha * l;
        let mut stiffness = zeros::<Real, 5, 5>();
        stiffness[(2, 3)] = sin_alpha * t61532;
        stiffness[(3, 2)] = stiffness[(2, 3)];
        stiffness[(2, 4)] = cos_alpha * t65285;
        stiffness[(4, 2)] = stiffness[(2, 4)];
        stiffness[(3, 3)] = t94604;
        stiffness[(3, 4)] = -sin_alpha * t65285 * l;
        stiffness[(4, 3)] = stiffness[(3, 4)];
        stiffness[(4, 4)] = t94604;
        stiffness
    }

    fn kinetic_energy<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 5>,
        qd: &SVector<Real, 5>,
    ) -> Real {
        let l = q[2];
        let alpha = q[3];
        let beta = q[4];
        let x_dot = qd[0];
        let y_dot = qd[1];
        let l_dot = qd[2];
        let alpha_dot = qd[3];
        let beta_dot = qd[4];
        let m_t = params.m_t;
        let m_p = params.m_p;
        let J_w = params.J_w;
        let p95692 = params.p95692;
        let p91747 = params.p91747;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t90658 = lit::<Real>(2.0) * y_dot;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let t64581 = lit::<Real>(2.0) * x_dot;
        let t54062 = sin_alpha * t64581;
        let t99557 = cos_beta * alpha_dot;
        let t81013 = x_dot * x_dot;
        ((l
            * (beta_dot * (l * beta_dot + cos_beta * t90658 - sin_beta * t54062)
                + t99557 * (l * t99557 + t64581 * cos_alpha))
            + l_dot * (l_dot + cos_beta * t54062 + t90658 * sin_beta) + t81013
            + y_dot * y_dot) * m_p + y_dot * y_dot * p95692 + t81013 * m_t
            + l_dot * l_dot * J_w * p91747) * lit::<Real>(0.5)
    }

    fn potential_energy<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 5>,
    ) -> Real {
        let l = q[2];
        let alpha = q[3];
        let beta = q[4];
        let m_p = params.m_p;
        let g = params.g;
        let cos_beta = beta.simd_cos();
        let cos_alpha = alpha.simd_cos();
        -l * m_p * g * cos_beta * cos_alpha
    }

    fn inverse_dynamics<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 5>,
        qd: &SVector<Real, 5>,
        qdd: &SVector<Real, 5>,
    ) -> SVector<Real, 5> {
        let l = q[2];
        let alpha = q[3];
        let beta = q[4];
        let l_dot = qd[2];
        let alpha_dot = qd[3];
        let beta_dot = qd[4];
        let x_ddot = qdd[0];
        let y_ddot = qdd[1];
        let l_ddot = qdd[2];
        let alpha_ddot = qdd[3];
        let beta_ddot = qdd[4];
        let m_t = params.m_t;
        let m_p = params.m_p;
        let J_w = params.J_w;
        let g = params.g;
        let p95692 = params.p95692;
        let p91747 = params.p91747;
        let t47757 = alpha_dot * alpha_dot;
        let t17541 = beta_dot * beta_dot;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t95101 = beta_dot * lit::<Real>(2.0);
        let t67785 = alpha_dot * cos_alpha;
        let t76381 = cos_beta * l_dot;
        let t31405 = cos_beta * l;
        let t7808 = t47757 * t31405 + cos_alpha * g - sin_alpha * x_ddot;
        let mut tau = zeros::<Real, 5, 1>();
        tau[0] = -(((((t47757 + t17541) * sin_alpha - cos_alpha * alpha_ddot) * cos_beta
            + (t95101 * t67785 + sin_alpha * beta_ddot) * sin_beta) * l
            - lit::<Real>(2.0) * (cos_beta * t67785 - beta_dot * sin_alpha * sin_beta)
                * l_dot - sin_alpha * cos_beta * l_ddot - x_ddot) * m_p - x_ddot * m_t);
        tau[1] = -(m_p
            * (l * (t17541 * sin_beta - cos_beta * beta_ddot) - t95101 * t76381
                - sin_beta * l_ddot - y_ddot) - y_ddot * p95692);
        tau[2] = -(m_p * (cos_beta * t7808 + t17541 * l - l_ddot - sin_beta * y_ddot)
            - l_ddot * J_w * p91747);
        tau[3] = m_p * t31405
            * (alpha_dot * lit::<Real>(2.0) * t76381 + sin_alpha * g + cos_alpha * x_ddot
                - l * (alpha_dot * t95101 * sin_beta - alpha_ddot * cos_beta));
        tau[4] = l * m_p
            * (sin_beta * t7808 + beta_ddot * l + t95101 * l_dot + cos_beta * y_ddot);
        tau
    }

    fn inverse_dynamics_derivatives<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 5>,
        qd: &SVector<Real, 5>,
        qdd: &SVector<Real, 5>,
    ) -> ::crane_models::runtime::StateJacobians<Real, 5> {
        let l = q[2];
        let alpha = q[3];
        let beta = q[4];
        let l_dot = qd[2];
        let alpha_dot = qd[3];
        let beta_dot = qd[4];
        let x_ddot = qdd[0];
        let y_ddot = qdd[1];
        let l_ddot = qdd[2];
        let alpha_ddot = qdd[3];
        let beta_ddot = qdd[4];
        let m_p = params.m_p;
        let g = params.g;
        let p13735 = params.p13735;
        let t47757 = alpha_dot * alpha_dot;
        let t17541 = beta_dot * beta_dot;
        let t8946 = t47757 + t17541;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let t38222 = t8946 * sin_alpha - cos_alpha * alpha_ddot;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t14841 = alpha_dot * lit::<Real>(2.0);
        let t20155 = beta_dot * t14841;
        let t76902 = cos_alpha * t20155 + sin_alpha * beta_ddot;
        let t71857 = cos_alpha * cos_beta;
        let t21229 = alpha_dot * cos_beta;
        let t88670 = beta_dot * sin_beta;
        let t72188 = sin_alpha * t21229 + cos_alpha * t88670;
        let t77945 = lit::<Real>(2.0) * l_dot;
        let t60929 = beta_dot * cos_beta;
        let t51150 = alpha_dot * cos_alpha * sin_beta + sin_alpha * t60929;
        let t56069 = sin_alpha * sin_beta;
        let t85301 = cos_beta * cos_beta;
        let t89940 = sin_alpha * g + cos_alpha * x_ddot;
        let t4605 = cos_beta * m_p;
        let t69433 = lit::<Real>(2.0) * l;
        let t49848 = cos_alpha * g;
        let t42462 = sin_alpha * x_ddot;
        let t86049 = t47757 * cos_beta * t69433 + t49848 - t42462;
        let t32675 = sin_beta * t86049;
        let t97872 = cos_beta * y_ddot;
        let t99353 = m_p * l;
        let t7926 = l * t88670;
        let t76381 = cos_beta * l_dot;
        let t34002 = l * p13735;
        let t24425 = alpha_dot * t85301 * t34002;
        let t5212 = beta_dot * t34002;
        let t48729 = sin_beta * t21229 * p13735 * l * l;
        let mut dtau_dq = zeros::<Real, 5, 5>();
        dtau_dq[(0, 2)] = -(t38222 * cos_beta + t76902 * sin_beta) * m_p;
        dtau_dq[(0, 3)] = m_p
            * ((sin_beta * (sin_alpha * t20155 - cos_alpha * beta_ddot)
                - cos_beta * (t8946 * cos_alpha + sin_alpha * alpha_ddot)) * l
                + l_ddot * t71857 - t72188 * t77945);
        dtau_dq[(0, 4)] = -m_p
            * (l * (cos_beta * t76902 - t38222 * sin_beta) + t77945 * t51150
                + l_ddot * t56069);
        dtau_dq[(1, 2)] = -m_p * (t17541 * sin_beta - cos_beta * beta_ddot);
        dtau_dq[(1, 4)] = -m_p
            * (l * (t17541 * cos_beta + beta_ddot * sin_beta) + t88670 * t77945
                - cos_beta * l_ddot);
        dtau_dq[(2, 2)] = -m_p * (t17541 + t47757 * t85301);
        dtau_dq[(2, 3)] = t89940 * t4605;
        dtau_dq[(2, 4)] = m_p * (t32675 + t97872);
        dtau_dq[(3, 2)] = -t4605
            * (t69433 * (t14841 * t88670 - alpha_ddot * cos_beta) - t89940
                - cos_beta * t14841 * l_dot);
        dtau_dq[(3, 3)] = cos_beta * (t49848 - t42462) * t99353;
        dtau_dq[(3, 4)] = -t99353
            * (sin_beta
                * (t89940
                    + cos_beta * lit::<Real>(2.0) * (alpha_ddot * l + t14841 * l_dot))
                - t20155 * l * (lit::<Real>(1.0) - lit::<Real>(2.0) * t85301));
        dtau_dq[(4, 2)] = m_p
            * (t32675 + t97872 + beta_ddot * t69433 + beta_dot * t77945);
        dtau_dq[(4, 3)] = -sin_beta * t89940 * t99353;
        dtau_dq[(4, 4)] = t99353 * (cos_beta * t86049 - t47757 * l - sin_beta * y_ddot);
        let mut dtau_dqd = zeros::<Real, 5, 5>();
        dtau_dqd[(0, 2)] = (cos_alpha * t21229 - sin_alpha * t88670) * p13735;
        dtau_dqd[(0, 3)] = -p13735 * (l * t72188 - t71857 * l_dot);
        dtau_dqd[(0, 4)] = -p13735 * (l * t51150 + l_dot * t56069);
        dtau_dqd[(1, 2)] = t60929 * p13735;
        dtau_dqd[(1, 4)] = -p13735 * (t7926 - t76381);
        dtau_dqd[(2, 3)] = -t24425;
        dtau_dqd[(2, 4)] = -t5212;
        dtau_dqd[(3, 2)] = t24425;
        dtau_dqd[(3, 3)] = cos_beta * t34002 * (t76381 - t7926);
        dtau_dqd[(3, 4)] = -t48729;
        dtau_dqd[(4, 2)] = t5212;
        dtau_dqd[(4, 3)] = t48729;
        dtau_dqd[(4, 4)] = l_dot * t34002;
        ::crane_models::runtime::StateJacobians {
            by_coordinates: dtau_dq,
            by_velocities: dtau_dqd,
        }
    }

    fn input_matrix<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        _q: &SVector<Real, 5>,
    ) -> DMatrix<Real> {
        let p23616 = params.p23616;
        let mut input = DMatrix::<Real>::zeros(5, 3);
        input[(0, 0)] = lit::<Real>(1.0);
        input[(1, 1)] = lit::<Real>(1.0);
        input[(2, 2)] = p23616;
        input
    }

    fn generalized_forces<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 5>,
        qd: &SVector<Real, 5>,
        u: &[Real],
    ) -> Result<SVector<Real, 5>, ModelError> {
        if u.len() != 3 {
            return Err(ModelError::WrongLength {
                what: "u",
                expected: 3,
                found: u.len(),
            });
        }
        let l = q[2];
        let alpha = q[3];
        let beta = q[4];
        let x_dot = qd[0];
        let y_dot = qd[1];
        let l_dot = qd[2];
        let alpha_dot = qd[3];
        let beta_dot = qd[4];
        let b_x = params.b_x;
        let b_y = params.b_y;
        let F_cx = params.F_cx;
        let F_cy = params.F_cy;
        let b_l = params.b_l;
        let c_s = params.c_s;
        let k_d = params.k_d;
        let w_x = params.w_x;
        let w_y = params.w_y;
        let F_x = u[0];
        let F_y = u[1];
        let tau_w = u[2];
        let p37631 = params.p37631;
        let p70298 = params.p70298;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t21229 = alpha_dot * cos_beta;
        let t88670 = beta_dot * sin_beta;
        let t98687 = (cos_alpha * t21229 - sin_alpha * t88670) * l;
        let t76381 = cos_beta * l_dot;
        let t31757 = sin_alpha * t76381;
        let t67615 = t98687 + x_dot + t31757 - w_x;
        let t23576 = t67615 * t67615.simd_abs();
        let t31405 = cos_beta * l;
        let t91892 = beta_dot * t31405 + y_dot + sin_beta * l_dot - w_y;
        let t63047 = t91892.simd_abs();
        let t15437 = (l * (t21229 * sin_alpha + cos_alpha * t88670) - cos_alpha * t76381)
            .simd_abs();
        let t43526 = cos_alpha * cos_alpha * t15437 - t63047;
        let t55621 = t21229 * t15437;
        let t30803 = sin_alpha * t23576 + t76381 * t43526
            - l * (t88670 * t43526 + cos_alpha * sin_alpha * t55621);
        let t96634 = y_dot - w_y;
        let mut forces = zeros::<Real, 5, 1>();
        forces[0] = -(k_d * t23576 + x_dot * b_x + F_cx * (x_dot * p37631).simd_tanh()
            - F_x);
        forces[1] = -(k_d * t91892 * t63047 + y_dot * b_y
            + F_cy * (p37631 * y_dot).simd_tanh() - F_y);
        forces[2] = -(k_d * (cos_beta * t30803 + t63047 * (l_dot + sin_beta * t96634))
            + l_dot * b_l + p70298 * tau_w);
        forces[3] = -(k_d * t31405
            * (cos_alpha * (t23576 - t15437 * (t98687 + t31757)) + l * t55621)
            + alpha_dot * c_s);
        forces[4] = k_d * l
            * (sin_beta * t30803 - t63047 * (cos_beta * t96634 + beta_dot * l))
            - beta_dot * c_s;
        Ok(forces)
    }

    fn generalized_forces_derivatives<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 5>,
        qd: &SVector<Real, 5>,
        u: &[Real],
    ) -> Result<::crane_models::runtime::StateJacobians<Real, 5>, ModelError> {
        if u.len() != 3 {
            return Err(ModelError::WrongLength {
                what: "u",
                expected: 3,
                found: u.len(),
            });
        }
        let l = q[2];
        let alpha = q[3];
        let beta = q[4];
        let x_dot = qd[0];
        let y_dot = qd[1];
        let l_dot = qd[2];
        let alpha_dot = qd[3];
        let beta_dot = qd[4];
        let b_x = params.b_x;
        let b_y = params.b_y;
        let F_cx = params.F_cx;
        let F_cy = params.F_cy;
        let b_l = params.b_l;
        let c_s = params.c_s;
        let k_d = params.k_d;
        let w_x = params.w_x;
        let w_y = params.w_y;
        let p37631 = params.p37631;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let t39441 = sin_alpha * sin_alpha;
        let t90857 = beta_dot * l;
        let t532 = cos_beta * t90857;
        let t98574 = sin_beta * l_dot;
        let t24542 = lit::<Real>(1.0) - t39441;
        let t99557 = cos_beta * alpha_dot;
        let t50490 = l * t99557;
        let t88670 = beta_dot * sin_beta;
        let t9962 = lit::<Real>(2.0) * t88670;
        let t76381 = cos_beta * l_dot;
        let t59122 = x_dot - w_x;
        let t38680 = sin_alpha * t90857 - sin_beta * t59122;
        let t560 = beta_dot * sin_alpha;
        let t77494 = t99557 * cos_alpha;
        let t47393 = sin_alpha * t88670;
        let t76269 = t77494 - t47393;
        let t73667 = t59122 + sin_alpha * t76381;
        let t60157 = l * t76269 + t73667;
        let t74142 = t60157.simd_signum();
        let t1123 = t60157.simd_abs();
        let t80997 = sin_alpha * t99557;
        let t18830 = t88670 * cos_alpha;
        let t68346 = t76381 * cos_alpha;
        let t96120 = l * (t80997 + t18830) - t68346;
        let t66095 = lit::<Real>(1.0) - lit::<Real>(2.0) * cos_alpha * cos_alpha;
        let t80773 = sin_alpha * t59122;
        let t60345 = l_dot * lit::<Real>(2.0);
        let t710 = sin_beta * t60345;
        let t80046 = l * (t99557 * lit::<Real>(2.0) * cos_alpha - t47393);
        let t83498 = lit::<Real>(2.0) * t76381;
        let t63960 = t59122 + sin_alpha * t83498;
        let t6522 = t80046 + t63960;
        let t46789 = l * alpha_dot;
        let t90583 = cos_alpha * t46789;
        let t97735 = sin_beta * t99557;
        let t56069 = sin_alpha * sin_beta;
        let t67785 = alpha_dot * cos_alpha;
        let t96634 = y_dot - w_y;
        let t8312 = t532 + t98574 + t96634;
        let t60741 = t8312.simd_signum();
        let t1525 = t8312 * t60741;
        let t94402 = t8312.simd_abs();
        let t49902 = t1525 + t94402;
        let t88515 = cos_beta * k_d;
        let t25118 = t532 + t96634;
        let t85301 = cos_beta * cos_beta;
        let t62057 = t98574 + t96634;
        let t7926 = l * t88670;
        let t95241 = t7926 - t76381;
        let t30505 = t96120.simd_signum();
        let t95302 = t50490 * t30505;
        let t69438 = t96120.simd_abs();
        let t50511 = t1123 - t69438;
        let t74480 = l * (t18830 + lit::<Real>(2.0) * t80997);
        let t34652 = t74142 * (t73667 + t80046) - t30505 * (t74480 - t68346);
        let t53289 = t94402 - t69438;
        let t5966 = cos_alpha * t30505;
        let t374 = t95241 * t5966;
        let t3079 = t1525 - t374;
        let t2902 = t53289 + t3079;
        let t10598 = t59122 * t74142;
        let t33451 = t50511 + t10598;
        let t21016 = sin_alpha * t74142;
        let t6384 = t5966 + t21016;
        let t12704 = t46789 * t6384;
        let t98837 = sin_alpha * t30505;
        let t59631 = cos_alpha * t74142;
        let t58393 = t98837 - t59631;
        let t58412 = t12704 + l_dot * t58393;
        let t69821 = t74142 * t46789;
        let t90573 = cos_alpha * t83498;
        let t84357 = lit::<Real>(2.0) * t50511;
        let t54769 = cos_beta * t58393;
        let t6520 = sin_beta * t58393;
        let t66263 = sin_alpha
            * (alpha_dot
                * (t30505 * (l * (t80997 + t9962 * cos_alpha) - t90573)
                    - t74142 * (t63960 + l * (t77494 - sin_alpha * t9962)) - t84357)
                + beta_dot * (t90857 * t54769 + t60345 * t6520));
        let t40346 = t99557 * t74142;
        let t92226 = t40346 - t9962 * t30505;
        let t93011 = t99557 * t30505 + t88670 * t74142;
        let t92670 = t10598 + t84357;
        let t72356 = cos_alpha * (sin_alpha * t90857 * t74142 - sin_beta * t92670);
        let t56938 = t39441 - lit::<Real>(1.0);
        let t36003 = t30505 * t56938;
        let t20512 = t73667 * t74142;
        let t77976 = cos_alpha * (t84357 + t20512);
        let t34803 = t59122 * t1123;
        let t71575 = cos_alpha * t34803;
        let t52515 = sin_beta * sin_beta;
        let t43439 = lit::<Real>(2.0) * t52515 - lit::<Real>(1.0);
        let t82684 = sin_alpha * alpha_dot;
        let t40449 = cos_beta * cos_alpha;
        let t57444 = l_dot * t43439;
        let t42015 = cos_beta * lit::<Real>(2.0) * t50511;
        let t62068 = cos_beta * sin_alpha;
        let t60082 = cos_beta * t59122;
        let t10434 = t30505
            * (l * (t43439 * t82684 - t88670 * t40449) - cos_alpha * t57444) + t42015
            - t74142
                * (l * (t67785 * t43439 + t88670 * t62068) + sin_alpha * t57444
                    - t60082);
        let t81472 = t12704 + t60345 * t58393;
        let t77066 = t97735 * t81472;
        let t54023 = cos_alpha * t92670;
        let t48748 = t90857 * t60741;
        let t16011 = t7926 * t5966;
        let t27398 = lit::<Real>(2.0) * t94402;
        let t79571 = lit::<Real>(2.0) * t69438;
        let t66650 = t27398 - t79571;
        let t46985 = cos_beta * (t16011 - t60741 * (t710 + t96634) - t66650)
            + t5966 * t57444;
        let t11756 = t76381 * t5966;
        let t91778 = t20512 + t11756 + lit::<Real>(2.0) * t1123 - t79571;
        let t19221 = t60741 * t62057;
        let t81946 = sin_alpha * sin_alpha * t91778 - t66650 - t11756 - t19221;
        let t80472 = t96634 * t94402;
        let t49889 = sin_alpha * sin_alpha * t50511 - t53289;
        let t86652 = t54023 + t50490 * t74142;
        let t4728 = sin_alpha * t69438;
        let t69365 = sin_alpha * t95302;
        let t10435 = t79571 + t69365;
        let t21861 = t39441 * t30505;
        let t46496 = t76381 * t21861;
        let t87363 = l * k_d;
        let t87498 = cos_beta * t87363;
        let t64378 = l_dot * t6384;
        let t12475 = t46789 * t58393;
        let t25899 = l_dot * t60741;
        let t13684 = t59631 + sin_beta * t6520 - t98837;
        let t78349 = t52515 - lit::<Real>(1.0);
        let t22404 = l_dot * t78349;
        let t9254 = t74142 * (sin_alpha * t95241 - t59122);
        let t1360 = t60741 * t25118;
        let t56550 = t60345 * t78349;
        let t75670 = t60157 * t74142;
        let t55872 = t1123 + t75670;
        let t22973 = -sin_alpha * t88515 * t55872;
        let t34577 = t87363 * t55872;
        let t3227 = -t40449 * t34577;
        let t58809 = t56069 * t34577;
        let t59073 = -sin_beta * k_d * t49902;
        let t52532 = -t49902 * t87498;
        let t53531 = sin_alpha
            * (t95302 - sin_alpha * (t96120 * t30505 - t50511 - t75670)) - t2902;
        let t95050 = -cos_alpha * t85301 * t87363
            * (sin_alpha
                * (t33451
                    + cos_alpha * (t76381 * t30505 + l * (t40346 - t88670 * t30505)))
                - t39441 * (l * t93011 - t76381 * t74142));
        let t88980 = cos_beta * (t12475 - t64378);
        let t77707 = sin_alpha * t6384;
        let t12492 = t87498
            * (sin_beta
                * (sin_alpha * (t95302 - sin_alpha * (t88980 - t33451)) - t53289 - t11756
                    - t1360)
                - t52515 * (t25899 + t90857 * (sin_alpha * t77707 - t5966)));
        let t40394 = l * t87363;
        let t54204 = cos_alpha * t88515
            * (t56069 * (t33451 - t88980) - t90857 * t52515 * t77707) * l * l;
        let mut dforces_dq = zeros::<Real, 5, 5>();
        dforces_dq[(0, 2)] = ((cos_beta
            * (beta_dot * t39441 * (t532 + t98574)
                - alpha_dot
                    * (t24542 * t50490
                        - (sin_alpha * (l * t9962 - t76381) - t59122) * cos_alpha))
            - t38680 * t560) * t74142 - t76269 * t1123) * k_d;
        dforces_dq[(0, 3)] = k_d
            * (t1123 * t96120
                - t74142
                    * (l
                        * (beta_dot * cos_alpha * t38680
                            - cos_beta
                                * (alpha_dot
                                    * (l * (cos_alpha * t80997 - t88670 * t66095)
                                        + t76381 * t66095 + t80773)
                                    + cos_alpha * t560 * (t532 + t710)))
                        + t76381 * cos_alpha * t73667));
        dforces_dq[(0, 4)] = k_d
            * (t74142
                * (l
                    * (sin_alpha
                        * (beta_dot * (cos_beta * t6522 - t90583 - sin_alpha * l_dot)
                            - (sin_alpha * t46789 - cos_alpha * t60345) * t97735)
                        + sin_beta * alpha_dot * (t50490 + t59122 * cos_alpha))
                    + l_dot * t73667 * t56069)
                + t1123 * (l_dot * t56069 + l * (sin_beta * t67785 + cos_beta * t560)));
        dforces_dq[(1, 2)] = -beta_dot * t49902 * t88515;
        dforces_dq[(1, 4)] = k_d
            * (t60741
                * (t90857
                    * (sin_beta * t25118
                        + l_dot * (lit::<Real>(1.0) - lit::<Real>(2.0) * t85301))
                    - t76381 * t62057) + t94402 * t95241);
        dforces_dq[(2, 2)] = t88515
            * (t88670
                * (sin_alpha
                    * (lit::<Real>(2.0) * t95302 - sin_alpha * (-t50511 - t34652))
                    - t2902)
                - t80997
                    * (cos_alpha * t33451
                        - cos_beta * (sin_alpha * t58412 - t69821 - l_dot * t30505)));
        dforces_dq[(2, 3)] = t88515
            * (t50490 * (t374 - t50511)
                - sin_alpha
                    * (l
                        * (cos_beta
                            * (t66263 + l_dot * t92226
                                - l
                                    * (alpha_dot * t93011
                                        + cos_beta * t30505 * beta_dot * beta_dot))
                            + beta_dot * (t72356 - t90857 * t36003))
                        + t76381 * (t77976 - t76381 * t36003)) - t71575);
        dforces_dq[(2, 4)] = k_d
            * (cos_beta
                * (l
                    * (sin_alpha
                        * (sin_alpha * (beta_dot * t10434 - t77066)
                            + alpha_dot
                                * (t90857 * t30505
                                    + sin_beta * (t54023 + l * t92226 + t83498 * t30505)))
                        + beta_dot * (t52515 * t48748 + t46985)) + t98574 * t81946
                    - t80472) + t90857 * (t19221 - t49889) + t56069 * t34803);
        dforces_dq[(3, 2)] = -t88515
            * (cos_alpha
                * (l
                    * (sin_alpha
                        * (t88670 * (-t34652 - t84357) - alpha_dot * t85301 * t58412)
                        + t99557 * t86652) + t73667 * t1123 - t76381 * t4728)
                + t50490 * t10435);
        dforces_dq[(3, 3)] = -(cos_alpha
            * (l
                * (cos_beta * (t66263 - alpha_dot * t74142 * t95241)
                    + beta_dot * (t72356 - t90857 * t21861))
                + t76381 * (t77976 - t46496)) + t76381 * t69438
            - l * (t88670 * (t69365 - t50511) - l_dot * t85301 * t30505 * t82684)
            - t1123 * (t76381 + t80773)) * t87498;
        dforces_dq[(3, 4)] = t87363
            * (cos_alpha
                * (cos_beta
                    * (sin_alpha
                        * (t98574 * t91778
                            - l
                                * (t77066
                                    + beta_dot
                                        * (cos_beta
                                            * (t30505 * (t74480 - t90573) - t84357 - t74142 * t6522)
                                            + t64378 - t12475))) + sin_beta * t46789 * t86652)
                    + t90857 * t4728 - t38680 * t1123) + sin_beta * t50490 * t10435);
        dforces_dq[(4, 2)] = k_d
            * (sin_beta
                * (t76381 * t49889 + sin_alpha * t34803
                    - l
                        * (beta_dot
                            * (sin_beta * (-t3079 - lit::<Real>(2.0) * t53289) + t25899)
                            - sin_alpha
                                * (alpha_dot
                                    * (sin_alpha
                                        * (l
                                            * (alpha_dot
                                                * (sin_beta * sin_beta * t6384 - t5966 - t21016)
                                                + t9962 * t54769) + l_dot * t13684)
                                        - cos_beta * (l * t9962 * t30505 - t54023)
                                        - t74142 * t46789 * t78349 - t30505 * t22404)
                                    + sin_alpha * t88670 * (t374 + t9254 - t84357))))
                - t90857 * (t27398 + t1360) - cos_beta * t96634 * t94402);
        dforces_dq[(4, 3)] = sin_beta * t87363
            * (t71575
                + sin_alpha
                    * (l
                        * (alpha_dot
                            * (l
                                * (alpha_dot * t30505 * t78349 - cos_beta * t88670 * t74142)
                                - sin_alpha
                                    * (t42015
                                        + t30505
                                            * (l * (t82684 * t78349 - t9962 * t40449)
                                                - cos_alpha * t56550)
                                        - t74142
                                            * (l * (t67785 * t78349 + t9962 * t62068)
                                                + sin_alpha * t56550 - t60082)) - t74142 * t22404)
                            + t88670
                                * (cos_alpha
                                    * (t74142 * (sin_alpha * (t7926 - t83498) - t59122)
                                        - t84357) - t30505 * (t24542 * t83498 - t24542 * t7926)))
                        + l_dot
                            * (t92670 * t40449
                                - l_dot * (t30505 * t78349 - sin_alpha * t13684)))
                - t46789 * (cos_beta * (t16011 - t50511) + t5966 * t22404));
        dforces_dq[(4, 4)] = -t87363
            * (sin_beta
                * (l_dot * (t25899 + sin_beta * t81946) - t80472
                    - l
                        * (beta_dot
                            * (sin_alpha
                                * (t46789 * t30505 * t43439 - sin_alpha * t10434) - t46985
                                - t48748 * t78349)
                            - alpha_dot * t56069
                                * (t54023
                                    - cos_beta
                                        * (sin_alpha * t81472 - t69821 - t60345 * t30505))))
                + l_dot * (t1360 - t49889)
                - sin_alpha * (t1123 * (t90583 + t60082) - cos_alpha * t46789 * t69438));
        let mut dforces_dqd = zeros::<Real, 5, 5>();
        dforces_dqd[(0, 0)] = -(k_d * t55872
            + p37631 * (lit::<Real>(1.0) - (x_dot * p37631).simd_tanh().simd_powi(2))
                * F_cx + b_x);
        dforces_dqd[(0, 2)] = t22973;
        dforces_dqd[(0, 3)] = t3227;
        dforces_dqd[(0, 4)] = t58809;
        dforces_dqd[(1, 1)] = -(k_d * t49902
            + p37631 * (lit::<Real>(1.0) - (y_dot * p37631).simd_tanh().simd_powi(2))
                * F_cy + b_y);
        dforces_dqd[(1, 2)] = t59073;
        dforces_dqd[(1, 4)] = t52532;
        dforces_dqd[(2, 0)] = t22973;
        dforces_dqd[(2, 1)] = t59073;
        dforces_dqd[(2, 2)] = -(k_d
            * (t94402 + t19221 + cos_beta * (t48748 + cos_beta * t53531)) + b_l);
        dforces_dqd[(2, 3)] = t95050;
        dforces_dqd[(2, 4)] = t12492;
        dforces_dqd[(3, 0)] = t3227;
        dforces_dqd[(3, 2)] = t95050;
        dforces_dqd[(3, 3)] = -(t85301
            * (t69438 + t69365
                - cos_alpha
                    * (t46496 + cos_alpha * (t69365 + t9254 - t50511)
                        + l * (t99557 * t74142 * t56938 - t88670 * t21861))) * t40394
            + c_s);
        dforces_dqd[(3, 4)] = t54204;
        dforces_dqd[(4, 0)] = t58809;
        dforces_dqd[(4, 1)] = t52532;
        dforces_dqd[(4, 2)] = t12492;
        dforces_dqd[(4, 3)] = t54204;
        dforces_dqd[(4, 4)] = -(c_s
            + t40394 * (t94402 + t1360 + sin_beta * (t25899 + sin_beta * t53531)));
        Ok(::crane_models::runtime::StateJacobians {
            by_coordinates: dforces_dq,
            by_velocities: dforces_dqd,
        })
    }

    fn dissipation<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        _q: &SVector<Real, 5>,
        qd: &SVector<Real, 5>,
    ) -> Real {
        let x_dot = qd[0];
        let y_dot = qd[1];
        let l_dot = qd[2];
        let alpha_dot = qd[3];
        let beta_dot = qd[4];
        let b_x = params.b_x;
        let b_y = params.b_y;
        let b_l = params.b_l;
        let c_s = params.c_s;
        ((alpha_dot * alpha_dot + beta_dot * beta_dot) * c_s + x_dot * x_dot * b_x
            + y_dot * y_dot * b_y + l_dot * l_dot * b_l) * lit::<Real>(0.5)
    }

    fn damping_matrix<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        _q: &SVector<Real, 5>,
    ) -> SMatrix<Real, 5, 5> {
        let b_x = params.b_x;
        let b_y = params.b_y;
        let b_l = params.b_l;
        let c_s = params.c_s;
        let mut damping = zeros::<Real, 5, 5>();
        damping[(0, 0)] = b_x;
        damping[(1, 1)] = b_y;
        damping[(2, 2)] = b_l;
        damping[(3, 3)] = c_s;
        damping[(4, 4)] = c_s;
        damping
    }

    fn forward_dynamics_derivatives<Real: RealField + SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 5>,
        qd: &SVector<Real, 5>,
        tau: &SVector<Real, 5>,
    ) -> Result<ForwardDynamicsDerivatives<Real, 5>, ModelError> {
        let l = q[2];
        let alpha = q[3];
        let beta = q[4];
        let l_dot = qd[2];
        let alpha_dot = qd[3];
        let beta_dot = qd[4];
        let m_p = params.m_p;
        let g = params.g;
        let p3490 = params.p3490;
        let p86549 = params.p86549;
        let p40408 = params.p40408;
        let p13735 = params.p13735;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t40721 = m_p * cos_beta;
        let t99353 = m_p * l;
        let t1656 = cos_beta * t99353;
        let t56069 = sin_alpha * sin_beta;
        let t72301 = l * l;
        let t85301 = cos_beta * cos_beta;
        let t55174 = sin_alpha * cos_beta;
        let t5857 = alpha_dot * t55174;
        let t95212 = sin_beta * beta_dot;
        let t17541 = beta_dot * beta_dot;
        let t40449 = cos_beta * cos_alpha;
        let t43519 = alpha_dot * t40449 - sin_alpha * t95212;
        let t77945 = lit::<Real>(2.0) * l_dot;
        let t27900 = l * t95212;
        let t47757 = alpha_dot * alpha_dot;
        let t67249 = t17541 + t85301 * t47757;
        let t14841 = alpha_dot * lit::<Real>(2.0);
        let t76381 = cos_beta * l_dot;
        let t78578 = t1656 * (t76381 - t27900);
        let t57761 = cos_beta * t47757;
        let t56677 = beta_dot * t77945;
        let t53038 = cos_alpha * sin_beta;
        let t34082 = t17541 + t47757;
        let t20155 = beta_dot * t14841;
        let t85928 = t5857 + cos_alpha * t95212;
        let t74619 = alpha_dot * t53038 + t55174 * beta_dot;
        let t72849 = l * lit::<Real>(2.0);
        let t49848 = cos_alpha * g;
        let t469 = lit::<Real>(2.0) * beta_dot;
        let t68099 = t99353 * t85301 * t14841;
        let t33453 = t99353 * t469;
        let t48831 = t40721 * sin_beta * t72301 * t14841;
        let mut mass = zeros::<Real, 5, 5>();
        mass[(0, 0)] = p3490;
        mass[(0, 2)] = sin_alpha * t40721;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = cos_alpha * t1656;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = -t99353 * t56069;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(1, 1)] = p86549;
        mass[(1, 2)] = m_p * sin_beta;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 4)] = t1656;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(2, 2)] = p40408;
        mass[(3, 3)] = m_p * t72301 * t85301;
        mass[(4, 4)] = m_p * t72301;
        let mut coriolis_force = zeros::<Real, 5, 1>();
        coriolis_force[0] = -m_p
            * (l
                * (alpha_dot * (t5857 + cos_alpha * lit::<Real>(2.0) * t95212)
                    + t55174 * t17541) - t43519 * t77945);
        coriolis_force[1] = -m_p * beta_dot * (t27900 - cos_beta * t77945);
        coriolis_force[2] = -t99353 * t67249;
        coriolis_force[3] = t14841 * t78578;
        coriolis_force[4] = t99353 * (l * sin_beta * t57761 + t56677);
        let mut gravity = zeros::<Real, 5, 1>();
        gravity[2] = -t40721 * cos_alpha * g;
        gravity[3] = sin_alpha * t1656 * g;
        gravity[4] = t99353 * g * t53038;
        let (qdd, mass_factor) = ::crane_models::runtime::solve_accelerations(
            &mass,
            &coriolis_force,
            &gravity,
            tau,
            &Self::CHOLESKY_PATTERN,
        )?;
        let x_ddot = qdd[0];
        let y_ddot = qdd[1];
        let l_ddot = qdd[2];
        let alpha_ddot = qdd[3];
        let beta_ddot = qdd[4];
        let t92864 = sin_alpha * t34082 - cos_alpha * alpha_ddot;
        let t76902 = cos_alpha * t20155 + sin_alpha * beta_ddot;
        let t89940 = sin_alpha * g + cos_alpha * x_ddot;
        let t42462 = sin_alpha * x_ddot;
        let t19212 = t57761 * t72849 + t49848 - t42462;
        let t71505 = sin_beta * t19212;
        let t97872 = cos_beta * y_ddot;
        let mut dtau_dq = zeros::<Real, 5, 5>();
        dtau_dq[(0, 2)] = -m_p * (cos_beta * t92864 + sin_beta * t76902);
        dtau_dq[(0, 3)] = m_p
            * (l
                * (sin_beta * (sin_alpha * t20155 - cos_alpha * beta_ddot)
                    - cos_beta * (cos_alpha * t34082 + sin_alpha * alpha_ddot))
                + t40449 * l_ddot - t77945 * t85928);
        dtau_dq[(0, 4)] = -m_p
            * (l * (cos_beta * t76902 - sin_beta * t92864) + t77945 * t74619
                + t56069 * l_ddot);
        dtau_dq[(1, 2)] = -m_p * (sin_beta * t17541 - cos_beta * beta_ddot);
        dtau_dq[(1, 4)] = -m_p
            * (l * (cos_beta * t17541 + sin_beta * beta_ddot) + t95212 * t77945
                - cos_beta * l_ddot);
        dtau_dq[(2, 2)] = -m_p * t67249;
        dtau_dq[(2, 3)] = t40721 * t89940;
        dtau_dq[(2, 4)] = m_p * (t71505 + t97872);
        dtau_dq[(3, 2)] = -t40721
            * (t72849 * (t95212 * t14841 - cos_beta * alpha_ddot) - t89940
                - cos_beta * l_dot * t14841);
        dtau_dq[(3, 3)] = t1656 * (t49848 - t42462);
        dtau_dq[(3, 4)] = -t99353
            * (sin_beta
                * (t89940
                    + cos_beta * lit::<Real>(2.0) * (l * alpha_ddot + l_dot * t14841))
                - l * t20155 * (lit::<Real>(1.0) - t85301 * lit::<Real>(2.0)));
        dtau_dq[(4, 2)] = m_p * (t56677 + t71505 + t97872 + beta_ddot * t72849);
        dtau_dq[(4, 3)] = -t99353 * sin_beta * t89940;
        dtau_dq[(4, 4)] = t99353 * (cos_beta * t19212 - l * t47757 - sin_beta * y_ddot);
        let mut dtau_dqd = zeros::<Real, 5, 5>();
        dtau_dqd[(0, 2)] = t43519 * p13735;
        dtau_dqd[(0, 3)] = -p13735 * (l * t85928 - t40449 * l_dot);
        dtau_dqd[(0, 4)] = -p13735 * (l * t74619 + t56069 * l_dot);
        dtau_dqd[(1, 2)] = t40721 * t469;
        dtau_dqd[(1, 4)] = -p13735 * (t27900 - t76381);
        dtau_dqd[(2, 3)] = -t68099;
        dtau_dqd[(2, 4)] = -t33453;
        dtau_dqd[(3, 2)] = t68099;
        dtau_dqd[(3, 3)] = lit::<Real>(2.0) * t78578;
        dtau_dqd[(3, 4)] = -t48831;
        dtau_dqd[(4, 2)] = t33453;
        dtau_dqd[(4, 3)] = t48831;
        dtau_dqd[(4, 4)] = t99353 * t77945;
        ForwardDynamicsDerivatives::from_inverse_dynamics_derivatives(
            qdd,
            mass_factor,
            &dtau_dq,
            &dtau_dqd,
        )
    }

    fn visual_positions<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        q: &SVector<Real, 5>,
    ) -> DMatrix<Real> {
        let x = q[0];
        let y = q[1];
        let l = q[2];
        let alpha = q[3];
        let beta = q[4];
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t90197 = l * cos_beta;
        let mut points = DMatrix::<Real>::zeros(3, 2);
        points[(0, 0)] = x;
        points[(1, 0)] = y;
        points[(0, 1)] = x + sin_alpha * t90197;
        points[(1, 1)] = y + l * sin_beta;
        points[(2, 1)] = -t90197 * cos_alpha;
        points
    }
}
