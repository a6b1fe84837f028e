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
    LagrangianModel, ModelError, ParameterInfo, zeros,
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
    /// `p0 = m0 + m`
    p0: Real,
    /// `p1 = m*g`
    p1: Real,
}

impl<Real: SimdRealField + Copy> Params<Real> {
    /// The parameters from their values, with everything computed from them alone.
    pub fn new(values: ParameterValues<Real>) -> Self {
        let m0 = values.m0;
        let m = values.m;
        let g = values.g;
        Params {
            values,
            p0: m0 + m,
            p1: m * g,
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
        let p0 = params.p0;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let mut mass = zeros::<Real, 3, 3>();
        mass[(0, 0)] = p0;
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
        let t0 = m * theta_dot;
        let t1 = m * L_dot;
        let t2 = t0 * L;
        let mut coriolis = zeros::<Real, 3, 3>();
        coriolis[(0, 1)] = -cos_theta * t0;
        coriolis[(0, 2)] = t0 * L * sin_theta - cos_theta * t1;
        coriolis[(1, 2)] = -t2;
        coriolis[(2, 1)] = t2;
        coriolis[(2, 2)] = L * t1;
        coriolis
    }

    fn gravity_vector<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 3>,
    ) -> SVector<Real, 3> {
        let L = q[1];
        let theta = q[2];
        let p1 = params.p1;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let mut gravity = zeros::<Real, 3, 1>();
        gravity[1] = -cos_theta * p1;
        gravity[2] = p1 * L * sin_theta;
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
        let p0 = params.p0;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t0 = m * L;
        let t1 = m * cos_theta;
        let t2 = sin_theta * t0;
        let t3 = t0 * theta_dot;
        let mut mass = zeros::<Real, 3, 3>();
        mass[(0, 0)] = p0;
        mass[(0, 1)] = -m * sin_theta;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = -cos_theta * t0;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(1, 1)] = m;
        mass[(2, 2)] = m * L * L;
        let mut coriolis = zeros::<Real, 3, 3>();
        coriolis[(0, 1)] = -theta_dot * t1;
        coriolis[(0, 2)] = theta_dot * t2 - t1 * L_dot;
        coriolis[(1, 2)] = -t3;
        coriolis[(2, 1)] = t3;
        coriolis[(2, 2)] = t0 * L_dot;
        let mut gravity = zeros::<Real, 3, 1>();
        gravity[1] = -t1 * g;
        gravity[2] = t2 * g;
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
        let p0 = params.p0;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t0 = m * L;
        let t1 = m * theta_dot;
        let t2 = L * t1;
        let t3 = L_dot * lit::<Real>(2.0);
        let mut mass = zeros::<Real, 3, 3>();
        mass[(0, 0)] = p0;
        mass[(0, 1)] = -m * sin_theta;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = -cos_theta * t0;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(1, 1)] = m;
        mass[(2, 2)] = m * L * L;
        let mut coriolis_force = zeros::<Real, 3, 1>();
        coriolis_force[0] = sin_theta * theta_dot * t2 - cos_theta * t1 * t3;
        coriolis_force[1] = -theta_dot * t2;
        coriolis_force[2] = t2 * t3;
        let mut gravity = zeros::<Real, 3, 1>();
        gravity[1] = -m * cos_theta * g;
        gravity[2] = sin_theta * t0 * g;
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
        let p1 = params.p1;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let mut stiffness = zeros::<Real, 3, 3>();
        stiffness[(1, 2)] = sin_theta * p1;
        stiffness[(2, 1)] = stiffness[(1, 2)];
        stiffness[(2, 2)] = p1 * L * cos_theta;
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
        let t0 = theta_dot * theta_dot;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t1 = theta_dot * L_dot;
        let mut tau = zeros::<Real, 3, 1>();
        tau[0] = ((t0 * sin_theta - cos_theta * theta_ddot) * L + x0_ddot
            - cos_theta * lit::<Real>(2.0) * t1 - sin_theta * L_ddot) * m + x0_ddot * m0;
        tau[1] = -m * (t0 * L + cos_theta * g + sin_theta * x0_ddot - L_ddot);
        tau[2] = L * m
            * (theta_ddot * L + lit::<Real>(2.0) * t1 + sin_theta * g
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
        let t0 = theta_dot * theta_dot;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t1 = theta_dot * lit::<Real>(2.0);
        let t2 = sin_theta * g;
        let t3 = cos_theta * x0_ddot;
        let t4 = m * L;
        let t5 = t1 * t4;
        let mut dtau_dq = zeros::<Real, 3, 3>();
        dtau_dq[(0, 1)] = (t0 * sin_theta - cos_theta * theta_ddot) * m;
        dtau_dq[(0, 2)] = m
            * ((t0 * cos_theta + sin_theta * theta_ddot) * L + sin_theta * L_dot * t1
                - cos_theta * L_ddot);
        dtau_dq[(1, 1)] = -t0 * m;
        dtau_dq[(1, 2)] = m * (t2 - t3);
        dtau_dq[(2, 1)] = m * (t2 + theta_ddot * L * lit::<Real>(2.0) + L_dot * t1 - t3);
        dtau_dq[(2, 2)] = (cos_theta * g + sin_theta * x0_ddot) * t4;
        let mut dtau_dqd = zeros::<Real, 3, 3>();
        dtau_dqd[(0, 1)] = -cos_theta * m * t1;
        dtau_dqd[(0, 2)] = m * lit::<Real>(2.0)
            * (theta_dot * sin_theta * L - cos_theta * L_dot);
        dtau_dqd[(1, 2)] = -t5;
        dtau_dqd[(2, 1)] = t5;
        dtau_dqd[(2, 2)] = L_dot * lit::<Real>(2.0) * t4;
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
        let p0 = params.p0;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t0 = m * L;
        let t1 = sin_theta * L * theta_dot;
        let t2 = L_dot * lit::<Real>(2.0);
        let t3 = theta_dot * theta_dot;
        let t4 = theta_dot * lit::<Real>(2.0);
        let t5 = L_dot * t4;
        let t6 = m * cos_theta;
        let t7 = sin_theta * g;
        let t8 = t0 * t4;
        let mut mass = zeros::<Real, 3, 3>();
        mass[(0, 0)] = p0;
        mass[(0, 1)] = -m * sin_theta;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(0, 2)] = -cos_theta * t0;
        mass[(2, 0)] = mass[(0, 2)];
        mass[(1, 1)] = m;
        mass[(2, 2)] = m * L * L;
        let mut coriolis_force = zeros::<Real, 3, 1>();
        coriolis_force[0] = m * theta_dot * (t1 - cos_theta * t2);
        coriolis_force[1] = -t0 * t3;
        coriolis_force[2] = t0 * t5;
        let mut gravity = zeros::<Real, 3, 1>();
        gravity[1] = -g * t6;
        gravity[2] = sin_theta * t0 * g;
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
        let t9 = cos_theta * x0_ddot;
        let mut dtau_dq = zeros::<Real, 3, 3>();
        dtau_dq[(0, 1)] = m * (sin_theta * t3 - cos_theta * theta_ddot);
        dtau_dq[(0, 2)] = m
            * (L * (cos_theta * t3 + sin_theta * theta_ddot) + sin_theta * t5
                - cos_theta * L_ddot);
        dtau_dq[(1, 1)] = -m * t3;
        dtau_dq[(1, 2)] = m * (t7 - t9);
        dtau_dq[(2, 1)] = m * (t5 + t7 + L * lit::<Real>(2.0) * theta_ddot - t9);
        dtau_dq[(2, 2)] = t0 * (cos_theta * g + sin_theta * x0_ddot);
        let mut dtau_dqd = zeros::<Real, 3, 3>();
        dtau_dqd[(0, 1)] = -t4 * t6;
        dtau_dqd[(0, 2)] = m * lit::<Real>(2.0) * (t1 - cos_theta * L_dot);
        dtau_dqd[(1, 2)] = -t8;
        dtau_dqd[(2, 1)] = t8;
        dtau_dqd[(2, 2)] = t0 * t2;
        ForwardDynamicsDerivatives::from_inverse_dynamics_derivatives(
            qdd,
            mass_factor,
            &dtau_dq,
            &dtau_dqd,
        )
    }
}
