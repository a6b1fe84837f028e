// @generated from models/pendulum_varying_rope.toml by `cargo run --release -p build-tools -- generate`.
// Do not edit: change the model file and regenerate. `cargo run --release -p build-tools -- check` fails while this file is stale.

//! Pendulum with moving attachment point and varying rope length.
//!
//! Source: Egeland, Crane-Load Dynamics and Control (working note, 2018), section 2.8, eqs. (48)-(58).
//!
//! Generated from `models/pendulum_varying_rope.toml`.
//!
//! # Equations of motion
//!
//! M(q) q̈ + C(q, q̇) q̇ + G(q) = τ(q, q̇, u) with q = (x0, L, theta), as derived, before factoring (`x_dot` is the velocity of `x`; entries not listed are zero).
//!
//! M, the mass matrix (symmetric: its upper triangle):
//!
//! ```text
//! M[0][0] = m0 + m
//! M[0][1] = -m*sin(theta)
//! M[0][2] = -L*m*cos(theta)
//! M[1][1] = m
//! M[2][2] = L^2*m
//! ```
//!
//! C q̇, the Coriolis and centrifugal forces (C from Christoffel symbols):
//!
//! ```text
//! Cqd[0] = L*theta_dot^2*m*sin(theta) - 2*L_dot*theta_dot*m*cos(theta)
//! Cqd[1] = -L*theta_dot^2*m
//! Cqd[2] = 2*L*L_dot*theta_dot*m
//! ```
//!
//! G = ∂V/∂q, the gravity vector:
//!
//! ```text
//! G[1] = -m*g*cos(theta)
//! G[2] = L*m*g*sin(theta)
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
//! tau[0] = u_x0
//! tau[1] = u_L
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
    /// cart mass (not in the note; makes M regular) (unit: kg).
    pub m0: Real,
    /// load mass (the note gives no value) (unit: kg).
    pub m: Real,
    /// acceleration due to gravity (unit: m/s^2).
    pub g: Real,
}

/// The parameters as the functions take them: their values, read through `Deref`
/// (`params.m`) and never written, and what the functions compute from them alone,
/// computed once by [`Params::new`]. Changing a value means building `Params` again,
/// so nothing computed from the values can go stale.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params<Real> {
    values: ParameterValues<Real>,
    /// `p54146 = m0 + m`
    p54146: Real,
    /// `p82339 = m*g`
    p82339: Real,
}

impl<Real: SimdRealField + Copy> Params<Real> {
    /// The parameters from their values, with everything computed from them alone.
    pub fn new(values: ParameterValues<Real>) -> Self {
        let m0 = values.m0;
        let m = values.m;
        let g = values.g;
        Params {
            values,
            p54146: m0 + m,
            p82339: m * g,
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

/// Pendulum with moving attachment point and varying rope length (`models/pendulum_varying_rope.toml`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PendulumVaryingRope;

impl LagrangianModel<3> for PendulumVaryingRope {
    type Params<Real: SimdRealField + Copy> = Params<Real>;
    const ID: &'static str = "pendulum_varying_rope";
    const NAME: &'static str = "PendulumVaryingRope";
    const TITLE: &'static str = "Pendulum with moving attachment point and varying rope length";
    const SOURCE: &'static str = "Egeland, Crane-Load Dynamics and Control (working note, 2018), section 2.8, eqs. (48)-(58)";
    const COORDINATES: &'static [CoordinateInfo] = &[
        CoordinateInfo {
            name: "x0",
            unit: "m",
            doc: "position of the attachment point (cart) along x",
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
            name: "L",
            unit: "m",
            doc: "rope length (hoist)",
            actuated: true,
            domain: Interval {
                lower: Some(0.0),
                upper: None,
                lower_inclusive: false,
                upper_inclusive: false,
                text: "L > 0",
            },
        },
        CoordinateInfo {
            name: "theta",
            unit: "rad",
            doc: "rotation of the pendulum about the y axis",
            actuated: false,
            domain: Interval {
                lower: Some(-3.141592653589793),
                upper: Some(3.141592653589793),
                lower_inclusive: false,
                upper_inclusive: false,
                text: "abs(theta) < pi",
            },
        },
    ];
    const PARAMETERS: &'static [ParameterInfo] = &[
        ParameterInfo {
            name: "m0",
            unit: "kg",
            doc: "cart mass (not in the note; makes M regular)",
            default: 10.0,
        },
        ParameterInfo {
            name: "m",
            unit: "kg",
            doc: "load mass (the note gives no value)",
            default: 1.0,
        },
        ParameterInfo {
            name: "g",
            unit: "m/s^2",
            doc: "acceleration due to gravity",
            default: 9.81,
        },
    ];
    const INPUTS: &'static [InputInfo] = &[
        InputInfo {
            name: "x0",
            unit: "N",
            doc: "generalized force on `x0` (`actuated = true`)",
            min: None,
            max: None,
            acts_on: Some(0),
        },
        InputInfo {
            name: "L",
            unit: "N",
            doc: "generalized force on `L` (`actuated = true`)",
            min: None,
            max: None,
            acts_on: Some(1),
        },
    ];
    const CHOLESKY_PATTERN: [[bool; 3]; 3] = [
        [true, true, true],
        [true, true, true],
        [true, true, true],
    ];
    const VISUAL: visual::Scene = visual::Scene {
        points: &["cart", "load"],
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
                name: "cart",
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
                name: "load",
                at: 1,
                shape: visual::Shape::Sphere(Some(visual::Size::Metres(0.06))),
            },
        ],
        trace: Some(1),
    };
    fn params_from_slice<Real: SimdRealField + Copy>(
        values: &[Real],
    ) -> Option<Params<Real>> {
        if values.len() != 3 {
            return None;
        }
        Some(
            Params::new(ParameterValues {
                m0: values[0],
                m: values[1],
                g: values[2],
            }),
        )
    }

    fn params_to_vec<Real: SimdRealField + Copy>(params: &Params<Real>) -> Vec<Real> {
        vec![params.m0, params.m, params.g]
    }

    fn mass_matrix<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 3>,
    ) -> SMatrix<Real, 3, 3> {
        let L = q[1];
        let theta = q[2];
        let m = params.m;
        let p54146 = params.p54146;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let mut mass = zeros::<Real, 3, 3>();
        mass[(0, 0)] = p54146;
        mass[(0, 1)] = -m * sin_theta;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = -m * L * cos_theta;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(1, 1)] = m;
        mass[(2, 2)] = m * L * L;
        mass
    }

    fn coriolis_matrix<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 3>,
        qd: &SVector<Real, 3>,
    ) -> SMatrix<Real, 3, 3> {
        let L = q[1];
        let theta = q[2];
        let L_dot = qd[1];
        let theta_dot = qd[2];
        let m = params.m;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t21946 = m * theta_dot;
        let t47482 = m * L_dot;
        let t98225 = t21946 * L;
        let mut coriolis = zeros::<Real, 3, 3>();
        coriolis[(0, 1)] = -cos_theta * t21946;
        coriolis[(0, 2)] = t21946 * L * sin_theta - cos_theta * t47482;
        coriolis[(1, 2)] = -t98225;
        coriolis[(2, 1)] = t98225;
        coriolis[(2, 2)] = L * t47482;
        coriolis
    }

    fn gravity_vector<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 3>,
    ) -> SVector<Real, 3> {
        let L = q[1];
        let theta = q[2];
        let p82339 = params.p82339;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let mut gravity = zeros::<Real, 3, 1>();
        gravity[1] = -cos_theta * p82339;
        gravity[2] = p82339 * L * sin_theta;
        gravity
    }

    fn mass_matrix_dot<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 3>,
        qd: &SVector<Real, 3>,
    ) -> SMatrix<Real, 3, 3> {
        let L = q[1];
        let theta = q[2];
        let L_dot = qd[1];
        let theta_dot = qd[2];
        let m = params.m;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let mut mass_dot = zeros::<Real, 3, 3>();
        mass_dot[(0, 1)] = -theta_dot * m * cos_theta;
        mass_dot[(1, 0)] = mass_dot[(0, 1)];
        mass_dot[(0, 2)] = m * (theta_dot * L * sin_theta - cos_theta * L_dot);
        mass_dot[(2, 0)] = mass_dot[(0, 2)];
        mass_dot[(2, 2)] = m * L * L_dot * lit::<Real>(2.0);
        mass_dot
    }

    fn mass_coriolis_gravity<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 3>,
        qd: &SVector<Real, 3>,
    ) -> ::crane_models::runtime::MassCoriolisGravity<Real, 3> {
        let L = q[1];
        let theta = q[2];
        let L_dot = qd[1];
        let theta_dot = qd[2];
        let m = params.m;
        let g = params.g;
        let p54146 = params.p54146;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t85786 = m * L;
        let t20294 = m * cos_theta;
        let t73558 = sin_theta * t85786;
        let t90937 = t85786 * theta_dot;
        let mut mass = zeros::<Real, 3, 3>();
        mass[(0, 0)] = p54146;
        mass[(0, 1)] = -m * sin_theta;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = -cos_theta * t85786;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(1, 1)] = m;
        mass[(2, 2)] = m * L * L;
        let mut coriolis = zeros::<Real, 3, 3>();
        coriolis[(0, 1)] = -theta_dot * t20294;
        coriolis[(0, 2)] = theta_dot * t73558 - t20294 * L_dot;
        coriolis[(1, 2)] = -t90937;
        coriolis[(2, 1)] = t90937;
        coriolis[(2, 2)] = t85786 * L_dot;
        let mut gravity = zeros::<Real, 3, 1>();
        gravity[1] = -t20294 * g;
        gravity[2] = t73558 * g;
        ::crane_models::runtime::MassCoriolisGravity {
            mass_matrix: mass,
            coriolis_matrix: coriolis,
            gravity_vector: gravity,
        }
    }

    fn mass_coriolis_force_gravity<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 3>,
        qd: &SVector<Real, 3>,
    ) -> ::crane_models::runtime::MassCoriolisForceGravity<Real, 3> {
        let L = q[1];
        let theta = q[2];
        let L_dot = qd[1];
        let theta_dot = qd[2];
        let m = params.m;
        let g = params.g;
        let p54146 = params.p54146;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t85786 = m * L;
        let t21946 = m * theta_dot;
        let t85461 = L * t21946;
        let t29081 = L_dot * lit::<Real>(2.0);
        let mut mass = zeros::<Real, 3, 3>();
        mass[(0, 0)] = p54146;
        mass[(0, 1)] = -m * sin_theta;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = -cos_theta * t85786;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(1, 1)] = m;
        mass[(2, 2)] = m * L * L;
        let mut coriolis_force = zeros::<Real, 3, 1>();
        coriolis_force[0] = sin_theta * theta_dot * t85461 - cos_theta * t21946 * t29081;
        coriolis_force[1] = -theta_dot * t85461;
        coriolis_force[2] = t85461 * t29081;
        let mut gravity = zeros::<Real, 3, 1>();
        gravity[1] = -m * cos_theta * g;
        gravity[2] = sin_theta * t85786 * g;
        ::crane_models::runtime::MassCoriolisForceGravity {
            mass_matrix: mass,
            coriolis_force: coriolis_force,
            gravity_vector: gravity,
        }
    }

    fn gravity_jacobian<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 3>,
    ) -> SMatrix<Real, 3, 3> {
        let L = q[1];
        let theta = q[2];
        let p82339 = params.p82339;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let mut stiffness = zeros::<Real, 3, 3>();
        stiffness[(1, 2)] = sin_theta * p82339;
        stiffness[(2, 1)] = stiffness[(1, 2)];
        stiffness[(2, 2)] = p82339 * L * cos_theta;
        stiffness
    }

    fn kinetic_energy<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 3>,
        qd: &SVector<Real, 3>,
    ) -> Real {
        let L = q[1];
        let theta = q[2];
        let x0_dot = qd[0];
        let L_dot = qd[1];
        let theta_dot = qd[2];
        let m0 = params.m0;
        let m = params.m;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        -((x0_dot
            * (L * theta_dot * cos_theta * lit::<Real>(2.0)
                + lit::<Real>(2.0) * L_dot * sin_theta - x0_dot)
            - L * L * theta_dot * theta_dot - L_dot * L_dot) * m - x0_dot * x0_dot * m0)
            * lit::<Real>(0.5)
    }

    fn potential_energy<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 3>,
    ) -> Real {
        let L = q[1];
        let theta = q[2];
        let m = params.m;
        let g = params.g;
        let cos_theta = theta.simd_cos();
        -L * m * g * cos_theta
    }

    fn inverse_dynamics<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 3>,
        qd: &SVector<Real, 3>,
        qdd: &SVector<Real, 3>,
    ) -> SVector<Real, 3> {
        let L = q[1];
        let theta = q[2];
        let L_dot = qd[1];
        let theta_dot = qd[2];
        let x0_ddot = qdd[0];
        let L_ddot = qdd[1];
        let theta_ddot = qdd[2];
        let m0 = params.m0;
        let m = params.m;
        let g = params.g;
        let t41629 = theta_dot * theta_dot;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t37637 = theta_dot * L_dot;
        let mut tau = zeros::<Real, 3, 1>();
        tau[0] = ((t41629 * sin_theta - cos_theta * theta_ddot) * L + x0_ddot
            - cos_theta * lit::<Real>(2.0) * t37637 - sin_theta * L_ddot) * m
            + x0_ddot * m0;
        tau[1] = -m * (t41629 * L + cos_theta * g + sin_theta * x0_ddot - L_ddot);
        tau[2] = L * m
            * (theta_ddot * L + lit::<Real>(2.0) * t37637 + sin_theta * g
                - cos_theta * x0_ddot);
        tau
    }

    fn inverse_dynamics_derivatives<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 3>,
        qd: &SVector<Real, 3>,
        qdd: &SVector<Real, 3>,
    ) -> ::crane_models::runtime::StateJacobians<Real, 3> {
        let L = q[1];
        let theta = q[2];
        let L_dot = qd[1];
        let theta_dot = qd[2];
        let x0_ddot = qdd[0];
        let L_ddot = qdd[1];
        let theta_ddot = qdd[2];
        let m = params.m;
        let g = params.g;
        let t41629 = theta_dot * theta_dot;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t30217 = theta_dot * lit::<Real>(2.0);
        let t75061 = sin_theta * g;
        let t7875 = cos_theta * x0_ddot;
        let t85786 = m * L;
        let t79310 = t30217 * t85786;
        let mut dtau_dq = zeros::<Real, 3, 3>();
        dtau_dq[(0, 1)] = (t41629 * sin_theta - cos_theta * theta_ddot) * m;
        dtau_dq[(0, 2)] = m
            * ((t41629 * cos_theta + sin_theta * theta_ddot) * L
                + sin_theta * L_dot * t30217 - cos_theta * L_ddot);
        dtau_dq[(1, 1)] = -t41629 * m;
        dtau_dq[(1, 2)] = m * (t75061 - t7875);
        dtau_dq[(2, 1)] = m
            * (t75061 + theta_ddot * L * lit::<Real>(2.0) + L_dot * t30217 - t7875);
        dtau_dq[(2, 2)] = (cos_theta * g + sin_theta * x0_ddot) * t85786;
        let mut dtau_dqd = zeros::<Real, 3, 3>();
        dtau_dqd[(0, 1)] = -cos_theta * m * t30217;
        dtau_dqd[(0, 2)] = m * lit::<Real>(2.0)
            * (theta_dot * sin_theta * L - cos_theta * L_dot);
        dtau_dqd[(1, 2)] = -t79310;
        dtau_dqd[(2, 1)] = t79310;
        dtau_dqd[(2, 2)] = L_dot * lit::<Real>(2.0) * t85786;
        ::crane_models::runtime::StateJacobians {
            by_coordinates: dtau_dq,
            by_velocities: dtau_dqd,
        }
    }

    fn input_matrix<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 3>,
    ) -> DMatrix<Real> {
        let mut input = DMatrix::<Real>::zeros(3, 2);
        input[(0, 0)] = lit::<Real>(1.0);
        input[(1, 1)] = lit::<Real>(1.0);
        input
    }

    fn generalized_forces<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 3>,
        _qd: &SVector<Real, 3>,
        u: &[Real],
    ) -> Result<SVector<Real, 3>, ModelError> {
        if u.len() != 2 {
            return Err(ModelError::WrongLength {
                what: "u",
                expected: 2,
                found: u.len(),
            });
        }
        let mut forces = zeros::<Real, 3, 1>();
        forces[0] = u[0];
        forces[1] = u[1];
        Ok(forces)
    }

    fn generalized_forces_derivatives<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 3>,
        _qd: &SVector<Real, 3>,
        u: &[Real],
    ) -> Result<::crane_models::runtime::StateJacobians<Real, 3>, ModelError> {
        if u.len() != 2 {
            return Err(ModelError::WrongLength {
                what: "u",
                expected: 2,
                found: u.len(),
            });
        }
        let dforces_dq = zeros::<Real, 3, 3>();
        let dforces_dqd = zeros::<Real, 3, 3>();
        Ok(::crane_models::runtime::StateJacobians {
            by_coordinates: dforces_dq,
            by_velocities: dforces_dqd,
        })
    }

    fn dissipation<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 3>,
        _qd: &SVector<Real, 3>,
    ) -> Real {
        lit::<Real>(0.0)
    }

    fn damping_matrix<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 3>,
    ) -> SMatrix<Real, 3, 3> {
        let damping = zeros::<Real, 3, 3>();
        damping
    }

    fn forward_dynamics_derivatives<Real: RealField + SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 3>,
        qd: &SVector<Real, 3>,
        tau: &SVector<Real, 3>,
    ) -> Result<ForwardDynamicsDerivatives<Real, 3>, ModelError> {
        let L = q[1];
        let theta = q[2];
        let L_dot = qd[1];
        let theta_dot = qd[2];
        let m = params.m;
        let g = params.g;
        let p54146 = params.p54146;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t85786 = m * L;
        let t42974 = sin_theta * L * theta_dot;
        let t29081 = L_dot * lit::<Real>(2.0);
        let t41629 = theta_dot * theta_dot;
        let t30217 = theta_dot * lit::<Real>(2.0);
        let t74696 = L_dot * t30217;
        let t20294 = m * cos_theta;
        let t75061 = sin_theta * g;
        let t92660 = t85786 * t30217;
        let mut mass = zeros::<Real, 3, 3>();
        mass[(0, 0)] = p54146;
        mass[(0, 1)] = -m * sin_theta;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = -cos_theta * t85786;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(1, 1)] = m;
        mass[(2, 2)] = m * L * L;
        let mut coriolis_force = zeros::<Real, 3, 1>();
        coriolis_force[0] = m * theta_dot * (t42974 - cos_theta * t29081);
        coriolis_force[1] = -t85786 * t41629;
        coriolis_force[2] = t85786 * t74696;
        let mut gravity = zeros::<Real, 3, 1>();
        gravity[1] = -g * t20294;
        gravity[2] = sin_theta * t85786 * g;
        let (qdd, mass_factor) = ::crane_models::runtime::solve_accelerations(
            &mass,
            &coriolis_force,
            &gravity,
            tau,
            &Self::CHOLESKY_PATTERN,
        )?;
        let x0_ddot = qdd[0];
        let L_ddot = qdd[1];
        let theta_ddot = qdd[2];
        let t7875 = cos_theta * x0_ddot;
        let mut dtau_dq = zeros::<Real, 3, 3>();
        dtau_dq[(0, 1)] = m * (sin_theta * t41629 - cos_theta * theta_ddot);
        dtau_dq[(0, 2)] = m
            * (L * (cos_theta * t41629 + sin_theta * theta_ddot) + sin_theta * t74696
                - cos_theta * L_ddot);
        dtau_dq[(1, 1)] = -m * t41629;
        dtau_dq[(1, 2)] = m * (t75061 - t7875);
        dtau_dq[(2, 1)] = m
            * (t74696 + t75061 + L * lit::<Real>(2.0) * theta_ddot - t7875);
        dtau_dq[(2, 2)] = t85786 * (cos_theta * g + sin_theta * x0_ddot);
        let mut dtau_dqd = zeros::<Real, 3, 3>();
        dtau_dqd[(0, 1)] = -t30217 * t20294;
        dtau_dqd[(0, 2)] = m * lit::<Real>(2.0) * (t42974 - cos_theta * L_dot);
        dtau_dqd[(1, 2)] = -t92660;
        dtau_dqd[(2, 1)] = t92660;
        dtau_dqd[(2, 2)] = t85786 * t29081;
        ForwardDynamicsDerivatives::from_inverse_dynamics_derivatives(
            qdd,
            mass_factor,
            &dtau_dq,
            &dtau_dqd,
        )
    }

    fn visual_positions<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        q: &SVector<Real, 3>,
    ) -> DMatrix<Real> {
        let x0 = q[0];
        let L = q[1];
        let theta = q[2];
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let mut points = DMatrix::<Real>::zeros(3, 2);
        points[(0, 0)] = x0;
        points[(0, 1)] = x0 - L * sin_theta;
        points[(2, 1)] = -L * cos_theta;
        points
    }
}
