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
    LagrangianModel, ModelError, ParameterInfo, zeros,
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
    /// `p0 = M + m_h + m_p`
    p0: Real,
    /// `p1 = m_h + m_p`
    p1: Real,
    /// `p2 = m_p*l2`
    p2: Real,
    /// `p3 = m_p*l2^2 + I_p`
    p3: Real,
    /// `p4 = (m_h + m_p)*g`
    p4: Real,
    /// `p5 = 2*m_p*l2`
    p5: Real,
    /// `p6 = 2*(M + m_h)`
    p6: Real,
    /// `p7 = 2*I_p`
    p7: Real,
    /// `p8 = 2*I_p*(M + m_h)`
    p8: Real,
    /// `p9 = l2^2`
    p9: Real,
    /// `p10 = m_p*(2*m_h*(2*I_p + l2^2*(M + m_h + m_p)) + M*(m_p*l2^2 + 2*I_p) + 2*m_p*I_p) + 2*m_h*(M + m_h)*I_p`
    p10: Real,
    /// `p11 = m_p^2`
    p11: Real,
    /// `p12 = 2*(M + m_h)*I_p`
    p12: Real,
    /// `p13 = l2^2*m_p^2`
    p13: Real,
    /// `p14 = M*l2^2*m_p^2`
    p14: Real,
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
        let t0 = M + m_h + m_p;
        let t1 = m_h + m_p;
        let t2 = m_p * l2;
        let t3 = l2 * l2;
        let t4 = m_p * t3;
        let t5 = M + m_h;
        let t6 = I_p * lit::<Real>(2.0);
        let t7 = m_p * m_p;
        let t8 = t3 * t7;
        Params {
            values,
            p0: t0,
            p1: t1,
            p2: t2,
            p3: t4 + I_p,
            p4: t1 * g,
            p5: t2 * lit::<Real>(2.0),
            p6: lit::<Real>(2.0) * t5,
            p7: t6,
            p8: I_p * lit::<Real>(2.0) * t5,
            p9: t3,
            p10: m_p
                * (m_h * lit::<Real>(2.0) * (t6 + l2 * t0 * l2) + M * (t4 + t6)
                    + m_p * t6) + m_h * t5 * t6,
            p11: t7,
            p12: t5 * t6,
            p13: t8,
            p14: M * t8,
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
        let p0 = params.p0;
        let p1 = params.p1;
        let p2 = params.p2;
        let p3 = params.p3;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t0 = p1 * l1;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let mut mass = zeros::<Real, 4, 4>();
        mass[(0, 0)] = p0;
        mass[(0, 1)] = p1 * sin_theta1;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = cos_theta1 * t0;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = cos_theta2 * p2;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(1, 1)] = p1;
        mass[(1, 3)] = p2 * (sin_theta1 * cos_theta2 - cos_theta1 * sin_theta2);
        mass[(3, 1)] = mass[(1, 3)];
        mass[(2, 2)] = l1 * t0 + I_h;
        mass[(2, 3)] = l1 * p2 * (sin_theta1 * sin_theta2 + cos_theta1 * cos_theta2);
        mass[(3, 2)] = mass[(2, 3)];
        mass[(3, 3)] = p3;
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
        let p1 = params.p1;
        let p2 = params.p2;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t0 = p1 * theta1_dot;
        let t1 = p1 * l1_dot;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t2 = theta2_dot * p2;
        let t3 = t0 * l1;
        let t4 = sin_theta1 * sin_theta2 + cos_theta1 * cos_theta2;
        let t5 = l1 * (sin_theta1 * cos_theta2 - cos_theta1 * sin_theta2);
        let t6 = theta1_dot * p2;
        let mut coriolis = zeros::<Real, 4, 4>();
        coriolis[(0, 1)] = cos_theta1 * t0;
        coriolis[(0, 2)] = cos_theta1 * t1 - t0 * l1 * sin_theta1;
        coriolis[(0, 3)] = -sin_theta2 * t2;
        coriolis[(1, 2)] = -t3;
        coriolis[(1, 3)] = -t2 * t4;
        coriolis[(2, 1)] = t3;
        coriolis[(2, 2)] = t1 * l1;
        coriolis[(2, 3)] = t2 * t5;
        coriolis[(3, 1)] = t4 * t6;
        coriolis[(3, 2)] = l1_dot * p2 * t4 - t5 * t6;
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
        let p4 = params.p4;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let sin_theta2 = theta2.simd_sin();
        let mut gravity = zeros::<Real, 4, 1>();
        gravity[1] = -cos_theta1 * p4;
        gravity[2] = p4 * l1 * sin_theta1;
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
        let p1 = params.p1;
        let p2 = params.p2;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t0 = p1 * theta1_dot;
        let t1 = p1 * l1_dot;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t2 = sin_theta1 * sin_theta2 + cos_theta1 * cos_theta2;
        let t3 = sin_theta1 * cos_theta2 - cos_theta1 * sin_theta2;
        let mut mass_dot = zeros::<Real, 4, 4>();
        mass_dot[(0, 1)] = cos_theta1 * t0;
        mass_dot[(1, 0)] = mass_dot[(0, 1)];
        mass_dot[(0, 2)] = -(t0 * sin_theta1 * l1 - cos_theta1 * t1);
        mass_dot[(2, 0)] = mass_dot[(0, 2)];
        mass_dot[(0, 3)] = -theta2_dot * sin_theta2 * p2;
        mass_dot[(3, 0)] = mass_dot[(0, 3)];
        mass_dot[(1, 3)] = p2 * (theta1_dot * t2 - theta2_dot * t2);
        mass_dot[(3, 1)] = mass_dot[(1, 3)];
        mass_dot[(2, 2)] = l1 * t1 * lit::<Real>(2.0);
        mass_dot[(2, 3)] = -p2
            * (l1 * (theta1_dot * t3 - theta2_dot * t3) - l1_dot * t2);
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
        let p0 = params.p0;
        let p1 = params.p1;
        let p2 = params.p2;
        let p3 = params.p3;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t0 = p1 * l1;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t1 = sin_theta1 * cos_theta2 - cos_theta1 * sin_theta2;
        let t2 = p2 * (sin_theta1 * sin_theta2 + cos_theta1 * cos_theta2);
        let t3 = p1 * cos_theta1;
        let t4 = sin_theta1 * t0;
        let t5 = p2 * sin_theta2;
        let t6 = t0 * theta1_dot;
        let t7 = p2 * l1 * t1;
        let mut mass = zeros::<Real, 4, 4>();
        mass[(0, 0)] = p0;
        mass[(0, 1)] = p1 * sin_theta1;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = cos_theta1 * t0;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = cos_theta2 * p2;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(1, 1)] = p1;
        mass[(1, 3)] = p2 * t1;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(2, 2)] = l1 * t0 + I_h;
        mass[(2, 3)] = l1 * t2;
        mass[(3, 2)] = mass[(2, 3)];
        mass[(3, 3)] = p3;
        let mut coriolis = zeros::<Real, 4, 4>();
        coriolis[(0, 1)] = theta1_dot * t3;
        coriolis[(0, 2)] = t3 * l1_dot - theta1_dot * t4;
        coriolis[(0, 3)] = -theta2_dot * t5;
        coriolis[(1, 2)] = -t6;
        coriolis[(1, 3)] = -t2 * theta2_dot;
        coriolis[(2, 1)] = t6;
        coriolis[(2, 2)] = t0 * l1_dot;
        coriolis[(2, 3)] = theta2_dot * t7;
        coriolis[(3, 1)] = t2 * theta1_dot;
        coriolis[(3, 2)] = t2 * l1_dot - theta1_dot * t7;
        let mut gravity = zeros::<Real, 4, 1>();
        gravity[1] = -t3 * g;
        gravity[2] = t4 * g;
        gravity[3] = t5 * g;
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
        let p0 = params.p0;
        let p1 = params.p1;
        let p2 = params.p2;
        let p3 = params.p3;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t0 = p1 * l1;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t1 = sin_theta1 * cos_theta2 - cos_theta1 * sin_theta2;
        let t2 = sin_theta1 * sin_theta2 + cos_theta1 * cos_theta2;
        let t3 = l1_dot * lit::<Real>(2.0);
        let t4 = p1 * cos_theta1;
        let t5 = t0 * theta1_dot;
        let t6 = theta2_dot * p2 * theta2_dot;
        let t7 = l1 * t1;
        let t8 = p2 * theta1_dot;
        let mut mass = zeros::<Real, 4, 4>();
        mass[(0, 0)] = p0;
        mass[(0, 1)] = p1 * sin_theta1;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = cos_theta1 * t0;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = cos_theta2 * p2;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(1, 1)] = p1;
        mass[(1, 3)] = p2 * t1;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(2, 2)] = l1 * t0 + I_h;
        mass[(2, 3)] = l1 * p2 * t2;
        mass[(3, 2)] = mass[(2, 3)];
        mass[(3, 3)] = p3;
        let mut coriolis_force = zeros::<Real, 4, 1>();
        coriolis_force[0] = theta1_dot * t3 * t4 - sin_theta1 * theta1_dot * t5
            - sin_theta2 * t6;
        coriolis_force[1] = -(theta1_dot * t5 + t2 * t6);
        coriolis_force[2] = t3 * t5 + t6 * t7;
        coriolis_force[3] = t2 * t3 * t8 - theta1_dot * t7 * t8;
        let mut gravity = zeros::<Real, 4, 1>();
        gravity[1] = -t4 * g;
        gravity[2] = sin_theta1 * t0 * g;
        gravity[3] = p2 * sin_theta2 * g;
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
        let p4 = params.p4;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let cos_theta2 = theta2.simd_cos();
        let mut stiffness = zeros::<Real, 4, 4>();
        stiffness[(1, 2)] = sin_theta1 * p4;
        stiffness[(2, 1)] = stiffness[(1, 2)];
        stiffness[(2, 2)] = p4 * l1 * cos_theta1;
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
        let t0 = l1 * theta1_dot;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t1 = l1_dot * l1_dot;
        let t2 = theta1_dot * theta1_dot;
        let t3 = z_dot
            * (z_dot + cos_theta1 * t0 * lit::<Real>(2.0)
                + l1_dot * sin_theta1 * lit::<Real>(2.0)) + l1 * l1 * t2;
        ((theta2_dot * l2
            * ((cos_theta1 * t0 + z_dot + l1_dot * sin_theta1) * lit::<Real>(2.0)
                * cos_theta2
                + lit::<Real>(2.0) * (t0 * sin_theta1 - cos_theta1 * l1_dot) * sin_theta2
                + theta2_dot * l2) + t1 + t3) * m_p + (t1 + t3) * m_h + z_dot * z_dot * M
            + t2 * I_h + theta2_dot * theta2_dot * I_p) * lit::<Real>(0.5)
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
        let p1 = params.p1;
        let cos_theta1 = theta1.simd_cos();
        let cos_theta2 = theta2.simd_cos();
        -(p1 * cos_theta1 * l1 + m_p * l2 * cos_theta2) * g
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
        let t0 = theta1_dot * theta1_dot;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t1 = lit::<Real>(2.0) * theta1_dot * l1_dot;
        let t2 = (t0 * sin_theta1 - cos_theta1 * theta1_ddot) * l1 - cos_theta1 * t1;
        let t3 = sin_theta1 * l1_ddot + z_ddot;
        let t4 = t2 - t3;
        let t5 = sin_theta2 * sin_theta1 + cos_theta2 * cos_theta1;
        let t6 = cos_theta2 * sin_theta1 - sin_theta2 * cos_theta1;
        let t7 = cos_theta1 * g - sin_theta1 * z_ddot;
        let t8 = l1_ddot - t0 * l1;
        let t9 = t1 + theta1_ddot * l1;
        let t10 = sin_theta1 * g + cos_theta1 * z_ddot;
        let mut tau = zeros::<Real, 4, 1>();
        tau[0] = -(((theta2_dot * theta2_dot * sin_theta2 - cos_theta2 * theta2_ddot)
            * l2 + t2 - t3) * m_p + t4 * m_h - z_ddot * M);
        tau[1] = -(m_p
            * (l2 * (theta2_dot * theta2_dot * t5 - theta2_ddot * t6) + t7 - t8)
            + m_h * (t7 - t8));
        tau[2] = l1
            * (m_p * (l2 * (theta2_dot * theta2_dot * t6 + theta2_ddot * t5) + t9 + t10)
                + m_h * (t9 + t10)) + theta1_ddot * I_h;
        tau[3] = -(l2 * m_p
            * (cos_theta2 * t4
                - sin_theta2
                    * (g + l1 * (t0 * cos_theta1 + sin_theta1 * theta1_ddot)
                        + sin_theta1 * t1 - cos_theta1 * l1_ddot) - theta2_ddot * l2)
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
        let p1 = params.p1;
        let p2 = params.p2;
        let p5 = params.p5;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t0 = theta1_dot * p1;
        let t1 = sin_theta1 * t0;
        let t2 = p1 * cos_theta1;
        let t3 = theta1_dot * cos_theta1;
        let t4 = lit::<Real>(2.0) * l1_dot;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t5 = theta1_dot * theta1_dot;
        let t6 = sin_theta1 * cos_theta2 - cos_theta1 * sin_theta2;
        let t7 = theta2_dot * t6;
        let t8 = sin_theta1 * sin_theta2 + cos_theta1 * cos_theta2;
        let t9 = theta2_dot * t7 + theta2_ddot * t8;
        let t10 = l2 * t9;
        let t11 = sin_theta1 * g + cos_theta1 * z_ddot;
        let t12 = l1 * lit::<Real>(2.0);
        let t13 = theta1_ddot * t12 + theta1_dot * t4;
        let t14 = theta2_dot * t8;
        let t15 = theta2_dot * t14 - theta2_ddot * t6;
        let t16 = cos_theta1 * g;
        let t17 = sin_theta1 * z_ddot;
        let t18 = theta1_dot * t6;
        let t19 = theta1_dot * t8;
        let t20 = t0 * t12;
        let mut dtau_dq = zeros::<Real, 4, 4>();
        dtau_dq[(0, 1)] = -(theta1_dot * t1 - theta1_ddot * t2);
        dtau_dq[(0, 2)] = -((t0 * t3 + sin_theta1 * p1 * theta1_ddot) * l1 + t1 * t4
            - t2 * l1_ddot);
        dtau_dq[(0, 3)] = -(theta2_dot * theta2_dot * cos_theta2
            + sin_theta2 * theta2_ddot) * p2;
        dtau_dq[(1, 1)] = -p1 * t5;
        dtau_dq[(1, 2)] = m_p * (t10 + t11) + t11 * m_h;
        dtau_dq[(1, 3)] = -p2 * t9;
        dtau_dq[(2, 1)] = m_p * (t10 + t11 + t13) + m_h * (t11 + t13);
        dtau_dq[(2, 2)] = l1 * (m_p * (l2 * t15 + t16 - t17) + m_h * (t16 - t17));
        dtau_dq[(2, 3)] = -l1 * p2 * t15;
        dtau_dq[(3, 1)] = -p2 * (theta1_dot * t18 - theta1_ddot * t8);
        dtau_dq[(3, 2)] = -p2
            * (l1 * (theta1_dot * t19 + theta1_ddot * t6) + t4 * t18 - l1_ddot * t8);
        dtau_dq[(3, 3)] = p2
            * (sin_theta2
                * (l1 * (sin_theta1 * t5 - theta1_ddot * cos_theta1) - z_ddot - t3 * t4
                    - sin_theta1 * l1_ddot)
                + cos_theta2
                    * (g + l1 * (sin_theta1 * theta1_ddot + cos_theta1 * t5)
                        + theta1_dot * sin_theta1 * t4 - cos_theta1 * l1_ddot));
        let mut dtau_dqd = zeros::<Real, 4, 4>();
        dtau_dqd[(0, 1)] = t0 * cos_theta1 * lit::<Real>(2.0);
        dtau_dqd[(0, 2)] = -lit::<Real>(2.0) * (t1 * l1 - t2 * l1_dot);
        dtau_dqd[(0, 3)] = -theta2_dot * sin_theta2 * p5;
        dtau_dqd[(1, 2)] = -t20;
        dtau_dqd[(1, 3)] = -t14 * p5;
        dtau_dqd[(2, 1)] = t20;
        dtau_dqd[(2, 2)] = p1 * l1 * t4;
        dtau_dqd[(2, 3)] = l1 * t7 * p5;
        dtau_dqd[(3, 1)] = t19 * p5;
        dtau_dqd[(3, 2)] = -p5 * (l1 * t18 - l1_dot * t8);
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
        let p6 = params.p6;
        let p7 = params.p7;
        let p8 = params.p8;
        let t0 = theta2 * lit::<Real>(2.0);
        let cos_t0 = t0.simd_cos();
        let mut input = DMatrix::<Real>::zeros(4, 3);
        input[(0, 0)] = lit::<Real>(1.0);
        input[(1, 1)] = lit::<Real>(1.0)
            / ((m_p * (l2 * l2 * (m_p * (lit::<Real>(1.0) - cos_t0) + p6) + p7) + p8)
                * I_h);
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
        let p6 = params.p6;
        let p7 = params.p7;
        let p9 = params.p9;
        let p10 = params.p10;
        let p11 = params.p11;
        let p12 = params.p12;
        let cos_theta1 = theta1.simd_cos();
        let t0 = theta1 - lit::<Real>(2.0) * theta2;
        let cos_t0 = t0.simd_cos();
        let t1 = lit::<Real>(2.0) * theta2;
        let cos_t1 = t1.simd_cos();
        let mut forces = zeros::<Real, 4, 1>();
        forces[0] = F_z;
        forces[1] = -((p10 * cos_theta1 + M * p9 * p11 * cos_t0) * g * I_h - u2)
            * (lit::<Real>(1.0)
                / (I_h
                    * (m_p * (p7 + l2 * l2 * (m_p * (lit::<Real>(1.0) - cos_t1) + p6))
                        + p12)));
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
        let p6 = params.p6;
        let p7 = params.p7;
        let p10 = params.p10;
        let p12 = params.p12;
        let p13 = params.p13;
        let p14 = params.p14;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t0 = theta1 - lit::<Real>(2.0) * theta2;
        let (sin_t0, cos_t0) = t0.simd_sin_cos();
        let t1 = lit::<Real>(2.0) * theta2;
        let (sin_t1, cos_t1) = t1.simd_sin_cos();
        let t2 = lit::<Real>(1.0)
            / (I_h
                * (m_p * (p7 + l2 * l2 * (m_p * (lit::<Real>(1.0) - cos_t1) + p6))
                    + p12));
        let t3 = I_h * t2;
        let mut dforces_dq = zeros::<Real, 4, 4>();
        dforces_dq[(1, 2)] = (p10 * sin_theta1 + sin_t0 * p14) * g * t3;
        dforces_dq[(1, 3)] = lit::<Real>(2.0) * t3 * p13
            * (g * (t3 * (p10 * cos_theta1 + p14 * cos_t0) * sin_t1 - sin_t0 * M)
                - t2 * sin_t1 * u2);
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
        let p0 = params.p0;
        let p1 = params.p1;
        let p2 = params.p2;
        let p3 = params.p3;
        let p5 = params.p5;
        let (sin_theta1, cos_theta1) = theta1.simd_sin_cos();
        let t0 = p1 * l1;
        let (sin_theta2, cos_theta2) = theta2.simd_sin_cos();
        let t1 = sin_theta1 * cos_theta2 - cos_theta1 * sin_theta2;
        let t2 = sin_theta1 * sin_theta2 + cos_theta1 * cos_theta2;
        let t3 = l1 * p2;
        let t4 = l1_dot * lit::<Real>(2.0);
        let t5 = p1 * theta1_dot;
        let t6 = cos_theta1 * t5;
        let t7 = l1 * t5;
        let t8 = sin_theta1 * theta1_dot;
        let t9 = p2 * theta2_dot;
        let t10 = t2 * theta2_dot;
        let t11 = t1 * theta2_dot;
        let t12 = t2 * theta1_dot;
        let t13 = t1 * theta1_dot;
        let t14 = p1 * cos_theta1;
        let t15 = theta1_dot * theta1_dot;
        let t16 = cos_theta1 * g;
        let t17 = lit::<Real>(2.0) * t9;
        let t18 = lit::<Real>(2.0) * t7;
        let mut mass = zeros::<Real, 4, 4>();
        mass[(0, 0)] = p0;
        mass[(0, 1)] = p1 * sin_theta1;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = cos_theta1 * t0;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(0, 3)] = cos_theta2 * p2;
        mass[(3, 0)] = mass[(0, 3)];
        mass[(1, 1)] = p1;
        mass[(1, 3)] = p2 * t1;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(2, 2)] = l1 * t0 + I_h;
        mass[(2, 3)] = t2 * t3;
        mass[(3, 2)] = mass[(2, 3)];
        mass[(3, 3)] = p3;
        let mut coriolis_force = zeros::<Real, 4, 1>();
        coriolis_force[0] = t4 * t6 - t7 * t8 - sin_theta2 * theta2_dot * t9;
        coriolis_force[1] = -(theta1_dot * t7 + t9 * t10);
        coriolis_force[2] = t4 * t7 + l1 * t9 * t11;
        coriolis_force[3] = p2 * t4 * t12 - t3 * theta1_dot * t13;
        let mut gravity = zeros::<Real, 4, 1>();
        gravity[1] = -g * t14;
        gravity[2] = sin_theta1 * t0 * g;
        gravity[3] = p2 * sin_theta2 * g;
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
        let t19 = theta2_dot * t11 + t2 * theta2_ddot;
        let t20 = l2 * t19;
        let t21 = sin_theta1 * g + cos_theta1 * z_ddot;
        let t22 = l1 * lit::<Real>(2.0) * theta1_ddot + t4 * theta1_dot;
        let t23 = theta2_dot * t10 - t1 * theta2_ddot;
        let t24 = sin_theta1 * z_ddot;
        let mut dtau_dq = zeros::<Real, 4, 4>();
        dtau_dq[(0, 1)] = -(t5 * t8 - t14 * theta1_ddot);
        dtau_dq[(0, 2)] = -(l1 * (theta1_dot * t6 + p1 * sin_theta1 * theta1_ddot)
            + sin_theta1 * t4 * t5 - t14 * l1_ddot);
        dtau_dq[(0, 3)] = -p2
            * (cos_theta2 * theta2_dot * theta2_dot + sin_theta2 * theta2_ddot);
        dtau_dq[(1, 1)] = -p1 * t15;
        dtau_dq[(1, 2)] = m_p * (t20 + t21) + t21 * m_h;
        dtau_dq[(1, 3)] = -p2 * t19;
        dtau_dq[(2, 1)] = m_p * (t20 + t21 + t22) + m_h * (t21 + t22);
        dtau_dq[(2, 2)] = l1 * (m_p * (t16 + l2 * t23 - t24) + m_h * (t16 - t24));
        dtau_dq[(2, 3)] = -t3 * t23;
        dtau_dq[(3, 1)] = -p2 * (theta1_dot * t13 - t2 * theta1_ddot);
        dtau_dq[(3, 2)] = -p2
            * (l1 * (theta1_dot * t12 + t1 * theta1_ddot) + t4 * t13 - t2 * l1_ddot);
        dtau_dq[(3, 3)] = p2
            * (sin_theta2
                * (l1 * (sin_theta1 * t15 - cos_theta1 * theta1_ddot) - z_ddot
                    - cos_theta1 * t4 * theta1_dot - sin_theta1 * l1_ddot)
                + cos_theta2
                    * (g + l1 * (sin_theta1 * theta1_ddot + cos_theta1 * t15) + t4 * t8
                        - cos_theta1 * l1_ddot));
        let mut dtau_dqd = zeros::<Real, 4, 4>();
        dtau_dqd[(0, 1)] = lit::<Real>(2.0) * t6;
        dtau_dqd[(0, 2)] = -lit::<Real>(2.0) * (sin_theta1 * t7 - l1_dot * t14);
        dtau_dqd[(0, 3)] = -sin_theta2 * t17;
        dtau_dqd[(1, 2)] = -t18;
        dtau_dqd[(1, 3)] = -t2 * t17;
        dtau_dqd[(2, 1)] = t18;
        dtau_dqd[(2, 2)] = t0 * t4;
        dtau_dqd[(2, 3)] = l1 * t1 * t17;
        dtau_dqd[(3, 1)] = t12 * p5;
        dtau_dqd[(3, 2)] = -p5 * (l1 * t13 - t2 * l1_dot);
        ForwardDynamicsDerivatives::from_inverse_dynamics_derivatives(
            qdd,
            mass_factor,
            &dtau_dq,
            &dtau_dqd,
        )
    }
}
