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
    LagrangianModel, ModelError, ParameterInfo, zeros,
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
    /// `p0 = m_t + m_p`
    p0: Real,
    /// `p1 = m_t + m_p + m_b`
    p1: Real,
    /// `p2 = m_p + J_w*(1/r_d)^2`
    p2: Real,
    /// `p3 = m_p*g`
    p3: Real,
    /// `p4 = m_t + m_b`
    p4: Real,
    /// `p5 = (1/r_d)^2`
    p5: Real,
    /// `p6 = 2*m_p`
    p6: Real,
    /// `p7 = -(1/r_d)`
    p7: Real,
    /// `p8 = 1/v_s`
    p8: Real,
    /// `p9 = 1/r_d`
    p9: Real,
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
        let t0 = lit::<Real>(1.0) / r_d;
        let t1 = t0 * t0;
        Params {
            values,
            p0: m_t + m_p,
            p1: m_t + m_p + m_b,
            p2: m_p + J_w * t1,
            p3: m_p * g,
            p4: m_t + m_b,
            p5: t1,
            p6: m_p * lit::<Real>(2.0),
            p7: -t0,
            p8: lit::<Real>(1.0) / v_s,
            p9: t0,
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
        let p0 = params.p0;
        let p1 = params.p1;
        let p2 = params.p2;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t0 = m_p * cos_beta;
        let t1 = l * l;
        let mut mass = zeros::<Real, 5, 5>();
        mass[(0, 0)] = p0;
        mass[(0, 2)] = sin_alpha * t0;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = t0 * l * cos_alpha;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = -sin_alpha * m_p * l * sin_beta;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(1, 1)] = p1;
        mass[(1, 2)] = m_p * sin_beta;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 4)] = t0 * l;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(2, 2)] = p2;
        mass[(3, 3)] = m_p * t1 * cos_beta * cos_beta;
        mass[(4, 4)] = m_p * t1;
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
        let t0 = m_p * cos_beta;
        let t1 = cos_alpha * t0;
        let t2 = sin_beta * beta_dot;
        let t3 = m_p * sin_alpha;
        let t4 = m_p * l;
        let t5 = alpha_dot * t4;
        let t6 = cos_beta * sin_alpha;
        let t7 = cos_beta * cos_beta;
        let t8 = t5 * t7;
        let t9 = beta_dot * t4;
        let t10 = t0 * l * l;
        let t11 = alpha_dot * sin_beta * t10;
        let mut coriolis = zeros::<Real, 5, 5>();
        coriolis[(0, 2)] = alpha_dot * t1 - t2 * t3;
        coriolis[(0, 3)] = t1 * l_dot - t5 * t6 - cos_alpha * t2 * t4;
        coriolis[(0, 4)] = -(sin_beta * t3 * l_dot + cos_alpha * sin_beta * t5
            + beta_dot * t4 * t6);
        coriolis[(1, 2)] = t0 * beta_dot;
        coriolis[(1, 4)] = t0 * l_dot - t2 * t4;
        coriolis[(2, 3)] = -t8;
        coriolis[(2, 4)] = -t9;
        coriolis[(3, 2)] = t8;
        coriolis[(3, 3)] = l_dot * t4 * t7 - t2 * t10;
        coriolis[(3, 4)] = -t11;
        coriolis[(4, 2)] = t9;
        coriolis[(4, 3)] = t11;
        coriolis[(4, 4)] = l_dot * t4;
        coriolis
    }

    fn gravity_vector<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 5>,
    ) -> SVector<Real, 5> {
        let l = q[2];
        let alpha = q[3];
        let beta = q[4];
        let p3 = params.p3;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t0 = cos_beta * p3;
        let mut gravity = zeros::<Real, 5, 1>();
        gravity[2] = -cos_alpha * t0;
        gravity[3] = t0 * l * sin_alpha;
        gravity[4] = cos_alpha * p3 * l * sin_beta;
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
        let t0 = alpha_dot * cos_beta;
        let t1 = beta_dot * sin_beta;
        let t2 = cos_beta * beta_dot;
        let t3 = t1 * l;
        let t4 = cos_beta * l_dot;
        let t5 = lit::<Real>(2.0) * m_p * l;
        let mut mass_dot = zeros::<Real, 5, 5>();
        mass_dot[(0, 2)] = (cos_alpha * t0 - sin_alpha * t1) * m_p;
        mass_dot[(2, 0)] = mass_dot[(0, 2)];
        mass_dot[(0, 3)] = -m_p
            * ((t0 * sin_alpha + cos_alpha * t1) * l - cos_alpha * cos_beta * l_dot);
        mass_dot[(3, 0)] = mass_dot[(0, 3)];
        mass_dot[(0, 4)] = -m_p
            * (l * (cos_alpha * alpha_dot * sin_beta + sin_alpha * t2)
                + sin_alpha * sin_beta * l_dot);
        mass_dot[(4, 0)] = mass_dot[(0, 4)];
        mass_dot[(1, 2)] = m_p * t2;
        mass_dot[(2, 1)] = mass_dot[(1, 2)];
        mass_dot[(1, 4)] = -m_p * (t3 - t4);
        mass_dot[(4, 1)] = mass_dot[(1, 4)];
        mass_dot[(3, 3)] = cos_beta * (t4 - t3) * t5;
        mass_dot[(4, 4)] = l_dot * t5;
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
        let p0 = params.p0;
        let p1 = params.p1;
        let p2 = params.p2;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t0 = m_p * cos_beta;
        let t1 = m_p * l;
        let t2 = cos_beta * t1;
        let t3 = t1 * sin_beta;
        let t4 = l * l;
        let t5 = cos_beta * cos_beta;
        let t6 = t0 * cos_alpha;
        let t7 = sin_beta * sin_alpha * m_p;
        let t8 = sin_alpha * t2;
        let t9 = cos_alpha * t3;
        let t10 = t1 * t5;
        let t11 = alpha_dot * t10;
        let t12 = t1 * beta_dot;
        let t13 = t0 * sin_beta * t4;
        let t14 = alpha_dot * t13;
        let mut mass = zeros::<Real, 5, 5>();
        mass[(0, 0)] = p0;
        mass[(0, 2)] = sin_alpha * t0;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = cos_alpha * t2;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = -sin_alpha * t3;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(1, 1)] = p1;
        mass[(1, 2)] = m_p * sin_beta;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 4)] = t2;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(2, 2)] = p2;
        mass[(3, 3)] = m_p * t4 * t5;
        mass[(4, 4)] = m_p * t4;
        let mut coriolis = zeros::<Real, 5, 5>();
        coriolis[(0, 2)] = alpha_dot * t6 - beta_dot * t7;
        coriolis[(0, 3)] = t6 * l_dot - alpha_dot * t8 - beta_dot * t9;
        coriolis[(0, 4)] = -(t7 * l_dot + alpha_dot * t9 + beta_dot * t8);
        coriolis[(1, 2)] = t0 * beta_dot;
        coriolis[(1, 4)] = t0 * l_dot - t3 * beta_dot;
        coriolis[(2, 3)] = -t11;
        coriolis[(2, 4)] = -t12;
        coriolis[(3, 2)] = t11;
        coriolis[(3, 3)] = l_dot * t10 - beta_dot * t13;
        coriolis[(3, 4)] = -t14;
        coriolis[(4, 2)] = t12;
        coriolis[(4, 3)] = t14;
        coriolis[(4, 4)] = t1 * l_dot;
        let mut gravity = zeros::<Real, 5, 1>();
        gravity[2] = -t6 * g;
        gravity[3] = t8 * g;
        gravity[4] = t9 * g;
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
        let p0 = params.p0;
        let p1 = params.p1;
        let p2 = params.p2;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t0 = m_p * cos_beta;
        let t1 = m_p * l;
        let t2 = sin_alpha * sin_beta;
        let t3 = l * l;
        let t4 = cos_beta * cos_beta;
        let t5 = l_dot * lit::<Real>(2.0);
        let t6 = t5 * beta_dot;
        let t7 = t1 * alpha_dot;
        let t8 = sin_alpha * cos_beta;
        let t9 = t1 * beta_dot;
        let t10 = sin_beta * alpha_dot;
        let t11 = lit::<Real>(2.0) * t10;
        let t12 = beta_dot * t9;
        let t13 = t4 * t7;
        let t14 = t0 * t3;
        let t15 = cos_alpha * g;
        let mut mass = zeros::<Real, 5, 5>();
        mass[(0, 0)] = p0;
        mass[(0, 2)] = sin_alpha * t0;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = cos_beta * cos_alpha * t1;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = -t1 * t2;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(1, 1)] = p1;
        mass[(1, 2)] = m_p * sin_beta;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 4)] = cos_beta * t1;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(2, 2)] = p2;
        mass[(3, 3)] = m_p * t3 * t4;
        mass[(4, 4)] = m_p * t3;
        let mut coriolis_force = zeros::<Real, 5, 1>();
        coriolis_force[0] = t0 * cos_alpha * alpha_dot * t5 - m_p * t2 * t6
            - alpha_dot * t7 * t8 - cos_alpha * t9 * t11 - t8 * t12;
        coriolis_force[1] = t0 * t6 - sin_beta * t12;
        coriolis_force[2] = -(t12 + alpha_dot * t13);
        coriolis_force[3] = t5 * t13 - beta_dot * t11 * t14;
        coriolis_force[4] = t5 * t9 + alpha_dot * t10 * t14;
        let mut gravity = zeros::<Real, 5, 1>();
        gravity[2] = -t0 * t15;
        gravity[3] = t1 * t8 * g;
        gravity[4] = t1 * sin_beta * t15;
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
        let p3 = params.p3;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t0 = cos_beta * p3;
        let t1 = p3 * sin_beta;
        let t2 = t0 * cos_alpha * l;
        let mut stiffness = zeros::<Real, 5, 5>();
        stiffness[(2, 3)] = sin_alpha * t0;
        stiffness[(3, 2)] = stiffness[(2, 3)];
        stiffness[(2, 4)] = cos_alpha * t1;
        stiffness[(4, 2)] = stiffness[(2, 4)];
        stiffness[(3, 3)] = t2;
        stiffness[(3, 4)] = -sin_alpha * t1 * l;
        stiffness[(4, 3)] = stiffness[(3, 4)];
        stiffness[(4, 4)] = t2;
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
        let p4 = params.p4;
        let p5 = params.p5;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t0 = lit::<Real>(2.0) * y_dot;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let t1 = lit::<Real>(2.0) * x_dot;
        let t2 = sin_alpha * t1;
        let t3 = cos_beta * alpha_dot;
        let t4 = x_dot * x_dot;
        ((l
            * (beta_dot * (l * beta_dot + cos_beta * t0 - sin_beta * t2)
                + t3 * (l * t3 + t1 * cos_alpha))
            + l_dot * (l_dot + cos_beta * t2 + t0 * sin_beta) + t4 + y_dot * y_dot) * m_p
            + y_dot * y_dot * p4 + t4 * m_t + l_dot * l_dot * J_w * p5)
            * lit::<Real>(0.5)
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
        let p4 = params.p4;
        let p5 = params.p5;
        let t0 = alpha_dot * alpha_dot;
        let t1 = beta_dot * beta_dot;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t2 = beta_dot * lit::<Real>(2.0);
        let t3 = alpha_dot * cos_alpha;
        let t4 = cos_beta * l_dot;
        let t5 = cos_beta * l;
        let t6 = t0 * t5 + cos_alpha * g - sin_alpha * x_ddot;
        let mut tau = zeros::<Real, 5, 1>();
        tau[0] = -(((((t0 + t1) * sin_alpha - cos_alpha * alpha_ddot) * cos_beta
            + (t2 * t3 + sin_alpha * beta_ddot) * sin_beta) * l
            - lit::<Real>(2.0) * (cos_beta * t3 - beta_dot * sin_alpha * sin_beta)
                * l_dot - sin_alpha * cos_beta * l_ddot - x_ddot) * m_p - x_ddot * m_t);
        tau[1] = -(m_p
            * (l * (t1 * sin_beta - cos_beta * beta_ddot) - t2 * t4 - sin_beta * l_ddot
                - y_ddot) - y_ddot * p4);
        tau[2] = -(m_p * (cos_beta * t6 + t1 * l - l_ddot - sin_beta * y_ddot)
            - l_ddot * J_w * p5);
        tau[3] = m_p * t5
            * (alpha_dot * lit::<Real>(2.0) * t4 + sin_alpha * g + cos_alpha * x_ddot
                - l * (alpha_dot * t2 * sin_beta - alpha_ddot * cos_beta));
        tau[4] = l * m_p
            * (sin_beta * t6 + beta_ddot * l + t2 * l_dot + cos_beta * y_ddot);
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
        let p6 = params.p6;
        let t0 = alpha_dot * alpha_dot;
        let t1 = beta_dot * beta_dot;
        let t2 = t0 + t1;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let t3 = t2 * sin_alpha - cos_alpha * alpha_ddot;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t4 = alpha_dot * lit::<Real>(2.0);
        let t5 = beta_dot * t4;
        let t6 = cos_alpha * t5 + sin_alpha * beta_ddot;
        let t7 = cos_alpha * cos_beta;
        let t8 = alpha_dot * cos_beta;
        let t9 = beta_dot * sin_beta;
        let t10 = sin_alpha * t8 + cos_alpha * t9;
        let t11 = lit::<Real>(2.0) * l_dot;
        let t12 = beta_dot * cos_beta;
        let t13 = alpha_dot * cos_alpha * sin_beta + sin_alpha * t12;
        let t14 = sin_alpha * sin_beta;
        let t15 = cos_beta * cos_beta;
        let t16 = sin_alpha * g + cos_alpha * x_ddot;
        let t17 = cos_beta * m_p;
        let t18 = lit::<Real>(2.0) * l;
        let t19 = cos_alpha * g;
        let t20 = sin_alpha * x_ddot;
        let t21 = t0 * cos_beta * t18 + t19 - t20;
        let t22 = sin_beta * t21;
        let t23 = cos_beta * y_ddot;
        let t24 = m_p * l;
        let t25 = l * t9;
        let t26 = cos_beta * l_dot;
        let t27 = l * p6;
        let t28 = alpha_dot * t15 * t27;
        let t29 = beta_dot * t27;
        let t30 = sin_beta * t8 * p6 * l * l;
        let mut dtau_dq = zeros::<Real, 5, 5>();
        dtau_dq[(0, 2)] = -(t3 * cos_beta + t6 * sin_beta) * m_p;
        dtau_dq[(0, 3)] = m_p
            * ((sin_beta * (sin_alpha * t5 - cos_alpha * beta_ddot)
                - cos_beta * (t2 * cos_alpha + sin_alpha * alpha_ddot)) * l + l_ddot * t7
                - t10 * t11);
        dtau_dq[(0, 4)] = -m_p
            * (l * (cos_beta * t6 - t3 * sin_beta) + t11 * t13 + l_ddot * t14);
        dtau_dq[(1, 2)] = -m_p * (t1 * sin_beta - cos_beta * beta_ddot);
        dtau_dq[(1, 4)] = -m_p
            * (l * (t1 * cos_beta + beta_ddot * sin_beta) + t9 * t11
                - cos_beta * l_ddot);
        dtau_dq[(2, 2)] = -m_p * (t1 + t0 * t15);
        dtau_dq[(2, 3)] = t16 * t17;
        dtau_dq[(2, 4)] = m_p * (t22 + t23);
        dtau_dq[(3, 2)] = -t17
            * (t18 * (t4 * t9 - alpha_ddot * cos_beta) - t16 - cos_beta * t4 * l_dot);
        dtau_dq[(3, 3)] = cos_beta * (t19 - t20) * t24;
        dtau_dq[(3, 4)] = -t24
            * (sin_beta
                * (t16 + cos_beta * lit::<Real>(2.0) * (alpha_ddot * l + t4 * l_dot))
                - t5 * l * (lit::<Real>(1.0) - lit::<Real>(2.0) * t15));
        dtau_dq[(4, 2)] = m_p * (t22 + t23 + beta_ddot * t18 + beta_dot * t11);
        dtau_dq[(4, 3)] = -sin_beta * t16 * t24;
        dtau_dq[(4, 4)] = t24 * (cos_beta * t21 - t0 * l - sin_beta * y_ddot);
        let mut dtau_dqd = zeros::<Real, 5, 5>();
        dtau_dqd[(0, 2)] = (cos_alpha * t8 - sin_alpha * t9) * p6;
        dtau_dqd[(0, 3)] = -p6 * (l * t10 - t7 * l_dot);
        dtau_dqd[(0, 4)] = -p6 * (l * t13 + l_dot * t14);
        dtau_dqd[(1, 2)] = t12 * p6;
        dtau_dqd[(1, 4)] = -p6 * (t25 - t26);
        dtau_dqd[(2, 3)] = -t28;
        dtau_dqd[(2, 4)] = -t29;
        dtau_dqd[(3, 2)] = t28;
        dtau_dqd[(3, 3)] = cos_beta * t27 * (t26 - t25);
        dtau_dqd[(3, 4)] = -t30;
        dtau_dqd[(4, 2)] = t29;
        dtau_dqd[(4, 3)] = t30;
        dtau_dqd[(4, 4)] = l_dot * t27;
        ::crane_models::runtime::StateJacobians {
            by_coordinates: dtau_dq,
            by_velocities: dtau_dqd,
        }
    }

    fn input_matrix<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        _q: &SVector<Real, 5>,
    ) -> DMatrix<Real> {
        let p7 = params.p7;
        let mut input = DMatrix::<Real>::zeros(5, 3);
        input[(0, 0)] = lit::<Real>(1.0);
        input[(1, 1)] = lit::<Real>(1.0);
        input[(2, 2)] = p7;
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
        let p8 = params.p8;
        let p9 = params.p9;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t0 = alpha_dot * cos_beta;
        let t1 = beta_dot * sin_beta;
        let t2 = (cos_alpha * t0 - sin_alpha * t1) * l;
        let t3 = cos_beta * l_dot;
        let t4 = sin_alpha * t3;
        let t5 = t2 + x_dot + t4 - w_x;
        let t6 = t5 * t5.simd_abs();
        let t7 = cos_beta * l;
        let t8 = beta_dot * t7 + y_dot + sin_beta * l_dot - w_y;
        let t9 = t8.simd_abs();
        let t10 = (l * (t0 * sin_alpha + cos_alpha * t1) - cos_alpha * t3).simd_abs();
        let t11 = cos_alpha * cos_alpha * t10 - t9;
        let t12 = t0 * t10;
        let t13 = sin_alpha * t6 + t3 * t11
            - l * (t1 * t11 + cos_alpha * sin_alpha * t12);
        let t14 = y_dot - w_y;
        let mut forces = zeros::<Real, 5, 1>();
        forces[0] = -(k_d * t6 + x_dot * b_x + F_cx * (x_dot * p8).simd_tanh() - F_x);
        forces[1] = -(k_d * t8 * t9 + y_dot * b_y + F_cy * (p8 * y_dot).simd_tanh()
            - F_y);
        forces[2] = -(k_d * (cos_beta * t13 + t9 * (l_dot + sin_beta * t14))
            + l_dot * b_l + p9 * tau_w);
        forces[3] = -(k_d * t7 * (cos_alpha * (t6 - t10 * (t2 + t4)) + l * t12)
            + alpha_dot * c_s);
        forces[4] = k_d * l * (sin_beta * t13 - t9 * (cos_beta * t14 + beta_dot * l))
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
        let p8 = params.p8;
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let t0 = sin_alpha * sin_alpha;
        let t1 = beta_dot * l;
        let t2 = cos_beta * t1;
        let t3 = sin_beta * l_dot;
        let t4 = lit::<Real>(1.0) - t0;
        let t5 = cos_beta * alpha_dot;
        let t6 = l * t5;
        let t7 = beta_dot * sin_beta;
        let t8 = lit::<Real>(2.0) * t7;
        let t9 = cos_beta * l_dot;
        let t10 = x_dot - w_x;
        let t11 = sin_alpha * t1 - sin_beta * t10;
        let t12 = beta_dot * sin_alpha;
        let t13 = t5 * cos_alpha;
        let t14 = sin_alpha * t7;
        let t15 = t13 - t14;
        let t16 = t10 + sin_alpha * t9;
        let t17 = l * t15 + t16;
        let t18 = t17.simd_signum();
        let t19 = t17.simd_abs();
        let t20 = sin_alpha * t5;
        let t21 = t7 * cos_alpha;
        let t22 = t9 * cos_alpha;
        let t23 = l * (t20 + t21) - t22;
        let t24 = lit::<Real>(1.0) - lit::<Real>(2.0) * cos_alpha * cos_alpha;
        let t25 = sin_alpha * t10;
        let t26 = l_dot * lit::<Real>(2.0);
        let t27 = sin_beta * t26;
        let t28 = l * (t5 * lit::<Real>(2.0) * cos_alpha - t14);
        let t29 = lit::<Real>(2.0) * t9;
        let t30 = t10 + sin_alpha * t29;
        let t31 = t28 + t30;
        let t32 = l * alpha_dot;
        let t33 = cos_alpha * t32;
        let t34 = sin_beta * t5;
        let t35 = sin_alpha * sin_beta;
        let t36 = alpha_dot * cos_alpha;
        let t37 = y_dot - w_y;
        let t38 = t2 + t3 + t37;
        let t39 = t38.simd_signum();
        let t40 = t38 * t39;
        let t41 = t38.simd_abs();
        let t42 = t40 + t41;
        let t43 = cos_beta * k_d;
        let t44 = t2 + t37;
        let t45 = cos_beta * cos_beta;
        let t46 = t3 + t37;
        let t47 = l * t7;
        let t48 = t47 - t9;
        let t49 = t23.simd_signum();
        let t50 = t6 * t49;
        let t51 = t23.simd_abs();
        let t52 = t19 - t51;
        let t53 = l * (t21 + lit::<Real>(2.0) * t20);
        let t54 = t18 * (t16 + t28) - t49 * (t53 - t22);
        let t55 = t41 - t51;
        let t56 = cos_alpha * t49;
        let t57 = t48 * t56;
        let t58 = t40 - t57;
        let t59 = t55 + t58;
        let t60 = t10 * t18;
        let t61 = t52 + t60;
        let t62 = sin_alpha * t18;
        let t63 = t56 + t62;
        let t64 = t32 * t63;
        let t65 = sin_alpha * t49;
        let t66 = cos_alpha * t18;
        let t67 = t65 - t66;
        let t68 = t64 + l_dot * t67;
        let t69 = t18 * t32;
        let t70 = cos_alpha * t29;
        let t71 = lit::<Real>(2.0) * t52;
        let t72 = cos_beta * t67;
        let t73 = sin_beta * t67;
        let t74 = sin_alpha
            * (alpha_dot
                * (t49 * (l * (t20 + t8 * cos_alpha) - t70)
                    - t18 * (t30 + l * (t13 - sin_alpha * t8)) - t71)
                + beta_dot * (t1 * t72 + t26 * t73));
        let t75 = t5 * t18;
        let t76 = t75 - t8 * t49;
        let t77 = t5 * t49 + t7 * t18;
        let t78 = t60 + t71;
        let t79 = cos_alpha * (sin_alpha * t1 * t18 - sin_beta * t78);
        let t80 = t0 - lit::<Real>(1.0);
        let t81 = t49 * t80;
        let t82 = t16 * t18;
        let t83 = cos_alpha * (t71 + t82);
        let t84 = t10 * t19;
        let t85 = cos_alpha * t84;
        let t86 = sin_beta * sin_beta;
        let t87 = lit::<Real>(2.0) * t86 - lit::<Real>(1.0);
        let t88 = sin_alpha * alpha_dot;
        let t89 = cos_beta * cos_alpha;
        let t90 = l_dot * t87;
        let t91 = cos_beta * lit::<Real>(2.0) * t52;
        let t92 = cos_beta * sin_alpha;
        let t93 = cos_beta * t10;
        let t94 = t49 * (l * (t87 * t88 - t7 * t89) - cos_alpha * t90) + t91
            - t18 * (l * (t36 * t87 + t7 * t92) + sin_alpha * t90 - t93);
        let t95 = t64 + t26 * t67;
        let t96 = t34 * t95;
        let t97 = cos_alpha * t78;
        let t98 = t1 * t39;
        let t99 = t47 * t56;
        let t100 = lit::<Real>(2.0) * t41;
        let t101 = lit::<Real>(2.0) * t51;
        let t102 = t100 - t101;
        let t103 = cos_beta * (t99 - t39 * (t27 + t37) - t102) + t56 * t90;
        let t104 = t9 * t56;
        let t105 = t82 + t104 + lit::<Real>(2.0) * t19 - t101;
        let t106 = t39 * t46;
        let t107 = sin_alpha * sin_alpha * t105 - t102 - t104 - t106;
        let t108 = t37 * t41;
        let t109 = sin_alpha * sin_alpha * t52 - t55;
        let t110 = t97 + t6 * t18;
        let t111 = sin_alpha * t51;
        let t112 = sin_alpha * t50;
        let t113 = t101 + t112;
        let t114 = t0 * t49;
        let t115 = t9 * t114;
        let t116 = l * k_d;
        let t117 = cos_beta * t116;
        let t118 = l_dot * t63;
        let t119 = t32 * t67;
        let t120 = l_dot * t39;
        let t121 = t66 + sin_beta * t73 - t65;
        let t122 = t86 - lit::<Real>(1.0);
        let t123 = l_dot * t122;
        let t124 = t18 * (sin_alpha * t48 - t10);
        let t125 = t39 * t44;
        let t126 = t26 * t122;
        let t127 = t17 * t18;
        let t128 = t19 + t127;
        let t129 = -sin_alpha * t43 * t128;
        let t130 = t116 * t128;
        let t131 = -t89 * t130;
        let t132 = t35 * t130;
        let t133 = -sin_beta * k_d * t42;
        let t134 = -t42 * t117;
        let t135 = sin_alpha * (t50 - sin_alpha * (t23 * t49 - t52 - t127)) - t59;
        let t136 = -cos_alpha * t45 * t116
            * (sin_alpha * (t61 + cos_alpha * (t9 * t49 + l * (t75 - t7 * t49)))
                - t0 * (l * t77 - t9 * t18));
        let t137 = cos_beta * (t119 - t118);
        let t138 = sin_alpha * t63;
        let t139 = t117
            * (sin_beta
                * (sin_alpha * (t50 - sin_alpha * (t137 - t61)) - t55 - t104 - t125)
                - t86 * (t120 + t1 * (sin_alpha * t138 - t56)));
        let t140 = l * t116;
        let t141 = cos_alpha * t43 * (t35 * (t61 - t137) - t1 * t86 * t138) * l * l;
        let mut dforces_dq = zeros::<Real, 5, 5>();
        dforces_dq[(0, 2)] = ((cos_beta
            * (beta_dot * t0 * (t2 + t3)
                - alpha_dot * (t4 * t6 - (sin_alpha * (l * t8 - t9) - t10) * cos_alpha))
            - t11 * t12) * t18 - t15 * t19) * k_d;
        dforces_dq[(0, 3)] = k_d
            * (t19 * t23
                - t18
                    * (l
                        * (beta_dot * cos_alpha * t11
                            - cos_beta
                                * (alpha_dot
                                    * (l * (cos_alpha * t20 - t7 * t24) + t9 * t24 + t25)
                                    + cos_alpha * t12 * (t2 + t27))) + t9 * cos_alpha * t16));
        dforces_dq[(0, 4)] = k_d
            * (t18
                * (l
                    * (sin_alpha
                        * (beta_dot * (cos_beta * t31 - t33 - sin_alpha * l_dot)
                            - (sin_alpha * t32 - cos_alpha * t26) * t34)
                        + sin_beta * alpha_dot * (t6 + t10 * cos_alpha))
                    + l_dot * t16 * t35)
                + t19 * (l_dot * t35 + l * (sin_beta * t36 + cos_beta * t12)));
        dforces_dq[(1, 2)] = -beta_dot * t42 * t43;
        dforces_dq[(1, 4)] = k_d
            * (t39
                * (t1
                    * (sin_beta * t44
                        + l_dot * (lit::<Real>(1.0) - lit::<Real>(2.0) * t45))
                    - t9 * t46) + t41 * t48);
        dforces_dq[(2, 2)] = t43
            * (t7
                * (sin_alpha * (lit::<Real>(2.0) * t50 - sin_alpha * (-t52 - t54)) - t59)
                - t20
                    * (cos_alpha * t61
                        - cos_beta * (sin_alpha * t68 - t69 - l_dot * t49)));
        dforces_dq[(2, 3)] = t43
            * (t6 * (t57 - t52)
                - sin_alpha
                    * (l
                        * (cos_beta
                            * (t74 + l_dot * t76
                                - l
                                    * (alpha_dot * t77 + cos_beta * t49 * beta_dot * beta_dot))
                            + beta_dot * (t79 - t1 * t81)) + t9 * (t83 - t9 * t81))
                - t85);
        dforces_dq[(2, 4)] = k_d
            * (cos_beta
                * (l
                    * (sin_alpha
                        * (sin_alpha * (beta_dot * t94 - t96)
                            + alpha_dot
                                * (t1 * t49 + sin_beta * (t97 + l * t76 + t29 * t49)))
                        + beta_dot * (t86 * t98 + t103)) + t3 * t107 - t108)
                + t1 * (t106 - t109) + t35 * t84);
        dforces_dq[(3, 2)] = -t43
            * (cos_alpha
                * (l
                    * (sin_alpha * (t7 * (-t54 - t71) - alpha_dot * t45 * t68)
                        + t5 * t110) + t16 * t19 - t9 * t111) + t6 * t113);
        dforces_dq[(3, 3)] = -(cos_alpha
            * (l
                * (cos_beta * (t74 - alpha_dot * t18 * t48)
                    + beta_dot * (t79 - t1 * t114)) + t9 * (t83 - t115)) + t9 * t51
            - l * (t7 * (t112 - t52) - l_dot * t45 * t49 * t88) - t19 * (t9 + t25))
            * t117;
        dforces_dq[(3, 4)] = t116
            * (cos_alpha
                * (cos_beta
                    * (sin_alpha
                        * (t3 * t105
                            - l
                                * (t96
                                    + beta_dot
                                        * (cos_beta * (t49 * (t53 - t70) - t71 - t18 * t31) + t118
                                            - t119))) + sin_beta * t32 * t110) + t1 * t111 - t11 * t19)
                + sin_beta * t6 * t113);
        dforces_dq[(4, 2)] = k_d
            * (sin_beta
                * (t9 * t109 + sin_alpha * t84
                    - l
                        * (beta_dot * (sin_beta * (-t58 - lit::<Real>(2.0) * t55) + t120)
                            - sin_alpha
                                * (alpha_dot
                                    * (sin_alpha
                                        * (l
                                            * (alpha_dot * (sin_beta * sin_beta * t63 - t56 - t62)
                                                + t8 * t72) + l_dot * t121)
                                        - cos_beta * (l * t8 * t49 - t97) - t18 * t32 * t122
                                        - t49 * t123) + sin_alpha * t7 * (t57 + t124 - t71))))
                - t1 * (t100 + t125) - cos_beta * t37 * t41);
        dforces_dq[(4, 3)] = sin_beta * t116
            * (t85
                + sin_alpha
                    * (l
                        * (alpha_dot
                            * (l * (alpha_dot * t49 * t122 - cos_beta * t7 * t18)
                                - sin_alpha
                                    * (t91
                                        + t49 * (l * (t88 * t122 - t8 * t89) - cos_alpha * t126)
                                        - t18
                                            * (l * (t36 * t122 + t8 * t92) + sin_alpha * t126 - t93))
                                - t18 * t123)
                            + t7
                                * (cos_alpha * (t18 * (sin_alpha * (t47 - t29) - t10) - t71)
                                    - t49 * (t4 * t29 - t4 * t47)))
                        + l_dot * (t78 * t89 - l_dot * (t49 * t122 - sin_alpha * t121)))
                - t32 * (cos_beta * (t99 - t52) + t56 * t123));
        dforces_dq[(4, 4)] = -t116
            * (sin_beta
                * (l_dot * (t120 + sin_beta * t107) - t108
                    - l
                        * (beta_dot
                            * (sin_alpha * (t32 * t49 * t87 - sin_alpha * t94) - t103
                                - t98 * t122)
                            - alpha_dot * t35
                                * (t97 - cos_beta * (sin_alpha * t95 - t69 - t26 * t49))))
                + l_dot * (t125 - t109)
                - sin_alpha * (t19 * (t33 + t93) - cos_alpha * t32 * t51));
        let mut dforces_dqd = zeros::<Real, 5, 5>();
        dforces_dqd[(0, 0)] = -(k_d * t128
            + p8 * (lit::<Real>(1.0) - (x_dot * p8).simd_tanh().simd_powi(2)) * F_cx
            + b_x);
        dforces_dqd[(0, 2)] = t129;
        dforces_dqd[(0, 3)] = t131;
        dforces_dqd[(0, 4)] = t132;
        dforces_dqd[(1, 1)] = -(k_d * t42
            + p8 * (lit::<Real>(1.0) - (y_dot * p8).simd_tanh().simd_powi(2)) * F_cy
            + b_y);
        dforces_dqd[(1, 2)] = t133;
        dforces_dqd[(1, 4)] = t134;
        dforces_dqd[(2, 0)] = t129;
        dforces_dqd[(2, 1)] = t133;
        dforces_dqd[(2, 2)] = -(k_d * (t41 + t106 + cos_beta * (t98 + cos_beta * t135))
            + b_l);
        dforces_dqd[(2, 3)] = t136;
        dforces_dqd[(2, 4)] = t139;
        dforces_dqd[(3, 0)] = t131;
        dforces_dqd[(3, 2)] = t136;
        dforces_dqd[(3, 3)] = -(t45
            * (t51 + t112
                - cos_alpha
                    * (t115 + cos_alpha * (t112 + t124 - t52)
                        + l * (t5 * t18 * t80 - t7 * t114))) * t140 + c_s);
        dforces_dqd[(3, 4)] = t141;
        dforces_dqd[(4, 0)] = t132;
        dforces_dqd[(4, 1)] = t134;
        dforces_dqd[(4, 2)] = t139;
        dforces_dqd[(4, 3)] = t141;
        dforces_dqd[(4, 4)] = -(c_s
            + t140 * (t41 + t125 + sin_beta * (t120 + sin_beta * t135)));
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
        let p0 = params.p0;
        let p1 = params.p1;
        let p2 = params.p2;
        let p6 = params.p6;
        let (sin_alpha, cos_alpha) = alpha.simd_sin_cos();
        let (sin_beta, cos_beta) = beta.simd_sin_cos();
        let t0 = m_p * cos_beta;
        let t1 = m_p * l;
        let t2 = cos_beta * t1;
        let t3 = sin_alpha * sin_beta;
        let t4 = l * l;
        let t5 = cos_beta * cos_beta;
        let t6 = sin_alpha * cos_beta;
        let t7 = alpha_dot * t6;
        let t8 = sin_beta * beta_dot;
        let t9 = beta_dot * beta_dot;
        let t10 = cos_beta * cos_alpha;
        let t11 = alpha_dot * t10 - sin_alpha * t8;
        let t12 = lit::<Real>(2.0) * l_dot;
        let t13 = l * t8;
        let t14 = alpha_dot * alpha_dot;
        let t15 = t9 + t5 * t14;
        let t16 = alpha_dot * lit::<Real>(2.0);
        let t17 = cos_beta * l_dot;
        let t18 = t2 * (t17 - t13);
        let t19 = cos_beta * t14;
        let t20 = beta_dot * t12;
        let t21 = cos_alpha * sin_beta;
        let t22 = t9 + t14;
        let t23 = beta_dot * t16;
        let t24 = t7 + cos_alpha * t8;
        let t25 = alpha_dot * t21 + t6 * beta_dot;
        let t26 = l * lit::<Real>(2.0);
        let t27 = cos_alpha * g;
        let t28 = lit::<Real>(2.0) * beta_dot;
        let t29 = t1 * t5 * t16;
        let t30 = t1 * t28;
        let t31 = t0 * sin_beta * t4 * t16;
        let mut mass = zeros::<Real, 5, 5>();
        mass[(0, 0)] = p0;
        mass[(0, 2)] = sin_alpha * t0;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = cos_alpha * t2;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(0, 4)] = -t1 * t3;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(1, 1)] = p1;
        mass[(1, 2)] = m_p * sin_beta;
        mass[(2, 1)] = mass[(1, 2)];
        mass[(1, 4)] = t2;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(2, 2)] = p2;
        mass[(3, 3)] = m_p * t4 * t5;
        mass[(4, 4)] = m_p * t4;
        let mut coriolis_force = zeros::<Real, 5, 1>();
        coriolis_force[0] = -m_p
            * (l * (alpha_dot * (t7 + cos_alpha * lit::<Real>(2.0) * t8) + t6 * t9)
                - t11 * t12);
        coriolis_force[1] = -m_p * beta_dot * (t13 - cos_beta * t12);
        coriolis_force[2] = -t1 * t15;
        coriolis_force[3] = t16 * t18;
        coriolis_force[4] = t1 * (l * sin_beta * t19 + t20);
        let mut gravity = zeros::<Real, 5, 1>();
        gravity[2] = -t0 * cos_alpha * g;
        gravity[3] = sin_alpha * t2 * g;
        gravity[4] = t1 * g * t21;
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
        let t32 = sin_alpha * t22 - cos_alpha * alpha_ddot;
        let t33 = cos_alpha * t23 + sin_alpha * beta_ddot;
        let t34 = sin_alpha * g + cos_alpha * x_ddot;
        let t35 = sin_alpha * x_ddot;
        let t36 = t19 * t26 + t27 - t35;
        let t37 = sin_beta * t36;
        let t38 = cos_beta * y_ddot;
        let mut dtau_dq = zeros::<Real, 5, 5>();
        dtau_dq[(0, 2)] = -m_p * (cos_beta * t32 + sin_beta * t33);
        dtau_dq[(0, 3)] = m_p
            * (l
                * (sin_beta * (sin_alpha * t23 - cos_alpha * beta_ddot)
                    - cos_beta * (cos_alpha * t22 + sin_alpha * alpha_ddot))
                + t10 * l_ddot - t12 * t24);
        dtau_dq[(0, 4)] = -m_p
            * (l * (cos_beta * t33 - sin_beta * t32) + t12 * t25 + t3 * l_ddot);
        dtau_dq[(1, 2)] = -m_p * (sin_beta * t9 - cos_beta * beta_ddot);
        dtau_dq[(1, 4)] = -m_p
            * (l * (cos_beta * t9 + sin_beta * beta_ddot) + t8 * t12
                - cos_beta * l_ddot);
        dtau_dq[(2, 2)] = -m_p * t15;
        dtau_dq[(2, 3)] = t0 * t34;
        dtau_dq[(2, 4)] = m_p * (t37 + t38);
        dtau_dq[(3, 2)] = -t0
            * (t26 * (t8 * t16 - cos_beta * alpha_ddot) - t34 - cos_beta * l_dot * t16);
        dtau_dq[(3, 3)] = t2 * (t27 - t35);
        dtau_dq[(3, 4)] = -t1
            * (sin_beta
                * (t34 + cos_beta * lit::<Real>(2.0) * (l * alpha_ddot + l_dot * t16))
                - l * t23 * (lit::<Real>(1.0) - t5 * lit::<Real>(2.0)));
        dtau_dq[(4, 2)] = m_p * (t20 + t37 + t38 + beta_ddot * t26);
        dtau_dq[(4, 3)] = -t1 * sin_beta * t34;
        dtau_dq[(4, 4)] = t1 * (cos_beta * t36 - l * t14 - sin_beta * y_ddot);
        let mut dtau_dqd = zeros::<Real, 5, 5>();
        dtau_dqd[(0, 2)] = t11 * p6;
        dtau_dqd[(0, 3)] = -p6 * (l * t24 - t10 * l_dot);
        dtau_dqd[(0, 4)] = -p6 * (l * t25 + t3 * l_dot);
        dtau_dqd[(1, 2)] = t0 * t28;
        dtau_dqd[(1, 4)] = -p6 * (t13 - t17);
        dtau_dqd[(2, 3)] = -t29;
        dtau_dqd[(2, 4)] = -t30;
        dtau_dqd[(3, 2)] = t29;
        dtau_dqd[(3, 3)] = lit::<Real>(2.0) * t18;
        dtau_dqd[(3, 4)] = -t31;
        dtau_dqd[(4, 2)] = t30;
        dtau_dqd[(4, 3)] = t31;
        dtau_dqd[(4, 4)] = t1 * t12;
        ForwardDynamicsDerivatives::from_inverse_dynamics_derivatives(
            qdd,
            mass_factor,
            &dtau_dq,
            &dtau_dqd,
        )
    }
}
