// @generated from models/spherical_pendulum.toml by `cargo run --release -p build-tools -- generate`.
// Do not edit: change the model file and regenerate. `cargo run --release -p build-tools -- check` fails while this file is stale.

//! Spherical pendulum with Euler angles.
//!
//! Source: Egeland, Crane-Load Dynamics and Control (working note, 2018), section 3.1, eqs. (59)-(74).
//!
//! Generated from `models/spherical_pendulum.toml`.
//!
//! # Equations of motion
//!
//! M(q) q̈ + C(q, q̇) q̇ + G(q) = τ(q, q̇, u) with q = (phi_x, phi_y), as derived, before factoring (`x_dot` is the velocity of `x`; entries not listed are zero).
//!
//! M, the mass matrix (symmetric: its upper triangle):
//!
//! ```text
//! M[0][0] = m*L^2*cos(phi_y)^2
//! M[1][1] = m*L^2
//! ```
//!
//! C q̇, the Coriolis and centrifugal forces (C from Christoffel symbols):
//!
//! ```text
//! Cqd[0] = -2*phi_x_dot*phi_y_dot*m*L^2*sin(phi_y)*cos(phi_y)
//! Cqd[1] = phi_x_dot^2*m*L^2*sin(phi_y)*cos(phi_y)
//! ```
//!
//! G = ∂V/∂q, the gravity vector:
//!
//! ```text
//! G[0] = m*L*g*sin(phi_x)*cos(phi_y)
//! G[1] = m*L*g*cos(phi_x)*sin(phi_y)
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
    /// load mass (the note gives no value) (unit: kg).
    pub m: Real,
    /// rope length (the note gives no value) (unit: m).
    pub L: Real,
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
    /// `p0 = L^2`
    p0: Real,
    /// `p1 = L^2*m`
    p1: Real,
    /// `p2 = g*L*m`
    p2: Real,
    /// `p3 = L*m`
    p3: Real,
    /// `p4 = 2*m`
    p4: Real,
}

impl<Real: SimdRealField + Copy> Params<Real> {
    /// The parameters from their values, with everything computed from them alone.
    pub fn new(values: ParameterValues<Real>) -> Self {
        let m = values.m;
        let L = values.L;
        let g = values.g;
        let t0 = L * L;
        let t1 = L * m;
        Params {
            values,
            p0: t0,
            p1: t0 * m,
            p2: g * t1,
            p3: t1,
            p4: m * lit::<Real>(2.0),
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

/// Spherical pendulum with Euler angles (`models/spherical_pendulum.toml`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SphericalPendulum;

impl LagrangianModel<2> for SphericalPendulum {
    type Params<Real: SimdRealField + Copy> = Params<Real>;
    const ID: &'static str = "spherical_pendulum";
    const NAME: &'static str = "SphericalPendulum";
    const TITLE: &'static str = "Spherical pendulum with Euler angles";
    const SOURCE: &'static str = "Egeland, Crane-Load Dynamics and Control (working note, 2018), section 3.1, eqs. (59)-(74)";
    const COORDINATES: &'static [CoordinateInfo] = &[
        CoordinateInfo {
            name: "phi_x",
            unit: "rad",
            doc: "Euler angle about the x axis of frame n",
            actuated: false,
            domain: Interval {
                lower: Some(-1.5707963267948966),
                upper: Some(1.5707963267948966),
                lower_inclusive: false,
                upper_inclusive: false,
                text: "abs(phi_x) < pi/2",
            },
        },
        CoordinateInfo {
            name: "phi_y",
            unit: "rad",
            doc: "Euler angle about the rotated y axis (M is singular at |phi_y| = pi/2)",
            actuated: false,
            domain: Interval {
                lower: Some(-1.5707963267948966),
                upper: Some(1.5707963267948966),
                lower_inclusive: false,
                upper_inclusive: false,
                text: "abs(phi_y) < pi/2",
            },
        },
    ];
    const PARAMETERS: &'static [ParameterInfo] = &[
        ParameterInfo {
            name: "m",
            unit: "kg",
            doc: "load mass (the note gives no value)",
            default: 1.0,
        },
        ParameterInfo {
            name: "L",
            unit: "m",
            doc: "rope length (the note gives no value)",
            default: 1.0,
        },
        ParameterInfo {
            name: "g",
            unit: "m/s^2",
            doc: "acceleration due to gravity",
            default: 9.81,
        },
    ];
    const INPUTS: &'static [InputInfo] = &[];
    const CHOLESKY_PATTERN: [[bool; 2]; 2] = [[true, false], [false, true]];
    fn params_from_slice<Real: SimdRealField + Copy>(
        values: &[Real],
    ) -> Option<Params<Real>> {
        if values.len() != 3 {
            return None;
        }
        Some(
            Params::new(ParameterValues {
                m: values[0],
                L: values[1],
                g: values[2],
            }),
        )
    }

    fn params_to_vec<Real: SimdRealField + Copy>(params: &Params<Real>) -> Vec<Real> {
        vec![params.m, params.L, params.g]
    }

    fn mass_matrix<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 2>,
    ) -> SMatrix<Real, 2, 2> {
        let phi_y = q[1];
        let m = params.m;
        let p0 = params.p0;
        let p1 = params.p1;
        let cos_phi_y = phi_y.simd_cos();
        let mut mass = zeros::<Real, 2, 2>();
        mass[(0, 0)] = m * p0 * cos_phi_y * cos_phi_y;
        mass[(1, 1)] = p1;
        mass
    }

    fn coriolis_matrix<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 2>,
        qd: &SVector<Real, 2>,
    ) -> SMatrix<Real, 2, 2> {
        let phi_y = q[1];
        let phi_x_dot = qd[0];
        let phi_y_dot = qd[1];
        let p1 = params.p1;
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let t0 = p1 * sin_phi_y * cos_phi_y;
        let t1 = t0 * phi_x_dot;
        let mut coriolis = zeros::<Real, 2, 2>();
        coriolis[(0, 0)] = -phi_y_dot * t0;
        coriolis[(0, 1)] = -t1;
        coriolis[(1, 0)] = t1;
        coriolis
    }

    fn gravity_vector<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 2>,
    ) -> SVector<Real, 2> {
        let phi_x = q[0];
        let phi_y = q[1];
        let p2 = params.p2;
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let mut gravity = zeros::<Real, 2, 1>();
        gravity[0] = sin_phi_x * cos_phi_y * p2;
        gravity[1] = p2 * cos_phi_x * sin_phi_y;
        gravity
    }

    fn mass_matrix_dot<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 2>,
        qd: &SVector<Real, 2>,
    ) -> SMatrix<Real, 2, 2> {
        let phi_y = q[1];
        let phi_y_dot = qd[1];
        let m = params.m;
        let p0 = params.p0;
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let mut mass_dot = zeros::<Real, 2, 2>();
        mass_dot[(0, 0)] = -phi_y_dot * m * p0 * sin_phi_y * cos_phi_y
            * lit::<Real>(2.0);
        mass_dot
    }

    fn mass_coriolis_gravity<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 2>,
        qd: &SVector<Real, 2>,
    ) -> ::crane_models::runtime::MassCoriolisGravity<Real, 2> {
        let phi_x = q[0];
        let phi_y = q[1];
        let phi_x_dot = qd[0];
        let phi_y_dot = qd[1];
        let p1 = params.p1;
        let p2 = params.p2;
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let t0 = p1 * cos_phi_y * sin_phi_y;
        let t1 = t0 * phi_x_dot;
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let mut mass = zeros::<Real, 2, 2>();
        mass[(0, 0)] = cos_phi_y * cos_phi_y * p1;
        mass[(1, 1)] = p1;
        let mut coriolis = zeros::<Real, 2, 2>();
        coriolis[(0, 0)] = -phi_y_dot * t0;
        coriolis[(0, 1)] = -t1;
        coriolis[(1, 0)] = t1;
        let mut gravity = zeros::<Real, 2, 1>();
        gravity[0] = cos_phi_y * sin_phi_x * p2;
        gravity[1] = sin_phi_y * p2 * cos_phi_x;
        ::crane_models::runtime::MassCoriolisGravity {
            mass_matrix: mass,
            coriolis_matrix: coriolis,
            gravity_vector: gravity,
        }
    }

    fn mass_coriolis_force_gravity<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 2>,
        qd: &SVector<Real, 2>,
    ) -> ::crane_models::runtime::MassCoriolisForceGravity<Real, 2> {
        let phi_x = q[0];
        let phi_y = q[1];
        let phi_x_dot = qd[0];
        let phi_y_dot = qd[1];
        let p1 = params.p1;
        let p2 = params.p2;
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let t0 = cos_phi_y * phi_x_dot * p1 * sin_phi_y;
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let mut mass = zeros::<Real, 2, 2>();
        mass[(0, 0)] = cos_phi_y * cos_phi_y * p1;
        mass[(1, 1)] = p1;
        let mut coriolis_force = zeros::<Real, 2, 1>();
        coriolis_force[0] = -phi_y_dot * lit::<Real>(2.0) * t0;
        coriolis_force[1] = phi_x_dot * t0;
        let mut gravity = zeros::<Real, 2, 1>();
        gravity[0] = cos_phi_y * sin_phi_x * p2;
        gravity[1] = sin_phi_y * p2 * cos_phi_x;
        ::crane_models::runtime::MassCoriolisForceGravity {
            mass_matrix: mass,
            coriolis_force: coriolis_force,
            gravity_vector: gravity,
        }
    }

    fn gravity_jacobian<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 2>,
    ) -> SMatrix<Real, 2, 2> {
        let phi_x = q[0];
        let phi_y = q[1];
        let p2 = params.p2;
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let t0 = cos_phi_x * cos_phi_y * p2;
        let mut stiffness = zeros::<Real, 2, 2>();
        stiffness[(0, 0)] = t0;
        stiffness[(0, 1)] = -p2 * sin_phi_x * sin_phi_y;
        stiffness[(1, 0)] = stiffness[(0, 1)];
        stiffness[(1, 1)] = t0;
        stiffness
    }

    fn kinetic_energy<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 2>,
        qd: &SVector<Real, 2>,
    ) -> Real {
        let phi_y = q[1];
        let phi_x_dot = qd[0];
        let phi_y_dot = qd[1];
        let m = params.m;
        let p0 = params.p0;
        let cos_phi_y = phi_y.simd_cos();
        (phi_x_dot * phi_x_dot * cos_phi_y * cos_phi_y + phi_y_dot * phi_y_dot) * m * p0
            * lit::<Real>(0.5)
    }

    fn potential_energy<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 2>,
    ) -> Real {
        let phi_x = q[0];
        let phi_y = q[1];
        let m = params.m;
        let L = params.L;
        let g = params.g;
        let cos_phi_x = phi_x.simd_cos();
        let cos_phi_y = phi_y.simd_cos();
        (lit::<Real>(1.0) - cos_phi_x * cos_phi_y) * m * L * g
    }

    fn inverse_dynamics<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 2>,
        qd: &SVector<Real, 2>,
        qdd: &SVector<Real, 2>,
    ) -> SVector<Real, 2> {
        let phi_x = q[0];
        let phi_y = q[1];
        let phi_x_dot = qd[0];
        let phi_y_dot = qd[1];
        let phi_x_ddot = qdd[0];
        let phi_y_ddot = qdd[1];
        let L = params.L;
        let g = params.g;
        let p3 = params.p3;
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let mut tau = zeros::<Real, 2, 1>();
        tau[0] = -cos_phi_y
            * ((phi_x_dot * phi_y_dot * sin_phi_y * lit::<Real>(2.0)
                - cos_phi_y * phi_x_ddot) * L - g * sin_phi_x) * p3;
        tau[1] = p3
            * (L * (cos_phi_y * sin_phi_y * phi_x_dot * phi_x_dot + phi_y_ddot)
                + sin_phi_y * g * cos_phi_x);
        tau
    }

    fn inverse_dynamics_derivatives<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 2>,
        qd: &SVector<Real, 2>,
        qdd: &SVector<Real, 2>,
    ) -> ::crane_models::runtime::StateJacobians<Real, 2> {
        let phi_x = q[0];
        let phi_y = q[1];
        let phi_x_dot = qd[0];
        let phi_y_dot = qd[1];
        let phi_x_ddot = qdd[0];
        let L = params.L;
        let g = params.g;
        let p0 = params.p0;
        let p3 = params.p3;
        let p4 = params.p4;
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let t0 = g * cos_phi_x;
        let t1 = (lit::<Real>(1.0) - lit::<Real>(2.0) * cos_phi_y * cos_phi_y)
            * phi_x_dot;
        let t2 = cos_phi_y * sin_phi_y;
        let t3 = g * sin_phi_y;
        let t4 = p4 * t2 * p0;
        let t5 = phi_x_dot * t4;
        let mut dtau_dq = zeros::<Real, 2, 2>();
        dtau_dq[(0, 0)] = cos_phi_y * p3 * t0;
        dtau_dq[(0, 1)] = p3
            * (L * lit::<Real>(2.0) * (phi_y_dot * t1 - phi_x_ddot * t2)
                - sin_phi_x * t3);
        dtau_dq[(1, 0)] = -p3 * sin_phi_x * t3;
        dtau_dq[(1, 1)] = -p3 * (L * phi_x_dot * t1 - cos_phi_y * t0);
        let mut dtau_dqd = zeros::<Real, 2, 2>();
        dtau_dqd[(0, 0)] = -phi_y_dot * t4;
        dtau_dqd[(0, 1)] = -t5;
        dtau_dqd[(1, 0)] = t5;
        ::crane_models::runtime::StateJacobians {
            by_coordinates: dtau_dq,
            by_velocities: dtau_dqd,
        }
    }

    fn input_matrix<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 2>,
    ) -> DMatrix<Real> {
        let input = DMatrix::<Real>::zeros(2, 0);
        input
    }

    fn generalized_forces<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 2>,
        _qd: &SVector<Real, 2>,
        u: &[Real],
    ) -> Result<SVector<Real, 2>, ModelError> {
        if u.len() != 0 {
            return Err(ModelError::WrongLength {
                what: "u",
                expected: 0,
                found: u.len(),
            });
        }
        let forces = zeros::<Real, 2, 1>();
        Ok(forces)
    }

    fn generalized_forces_derivatives<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 2>,
        _qd: &SVector<Real, 2>,
        u: &[Real],
    ) -> Result<::crane_models::runtime::StateJacobians<Real, 2>, ModelError> {
        if u.len() != 0 {
            return Err(ModelError::WrongLength {
                what: "u",
                expected: 0,
                found: u.len(),
            });
        }
        let dforces_dq = zeros::<Real, 2, 2>();
        let dforces_dqd = zeros::<Real, 2, 2>();
        Ok(::crane_models::runtime::StateJacobians {
            by_coordinates: dforces_dq,
            by_velocities: dforces_dqd,
        })
    }

    fn dissipation<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 2>,
        _qd: &SVector<Real, 2>,
    ) -> Real {
        lit::<Real>(0.0)
    }

    fn damping_matrix<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 2>,
    ) -> SMatrix<Real, 2, 2> {
        let damping = zeros::<Real, 2, 2>();
        damping
    }

    fn forward_dynamics_derivatives<Real: RealField + SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 2>,
        qd: &SVector<Real, 2>,
        tau: &SVector<Real, 2>,
    ) -> Result<ForwardDynamicsDerivatives<Real, 2>, ModelError> {
        let phi_x = q[0];
        let phi_y = q[1];
        let phi_x_dot = qd[0];
        let phi_y_dot = qd[1];
        let L = params.L;
        let g = params.g;
        let p1 = params.p1;
        let p2 = params.p2;
        let p3 = params.p3;
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let t0 = cos_phi_y * cos_phi_y;
        let t1 = cos_phi_y * sin_phi_y;
        let t2 = p1 * t1;
        let t3 = lit::<Real>(2.0) * t2;
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let t4 = cos_phi_y * cos_phi_x;
        let t5 = phi_x_dot * (lit::<Real>(1.0) - t0 * lit::<Real>(2.0));
        let t6 = sin_phi_y * sin_phi_x;
        let t7 = phi_x_dot * t3;
        let mut mass = zeros::<Real, 2, 2>();
        mass[(0, 0)] = t0 * p1;
        mass[(1, 1)] = p1;
        let mut coriolis_force = zeros::<Real, 2, 1>();
        coriolis_force[0] = -phi_x_dot * phi_y_dot * t3;
        coriolis_force[1] = t2 * phi_x_dot * phi_x_dot;
        let mut gravity = zeros::<Real, 2, 1>();
        gravity[0] = cos_phi_y * sin_phi_x * p2;
        gravity[1] = sin_phi_y * p2 * cos_phi_x;
        let (qdd, mass_factor) = ::crane_models::runtime::solve_accelerations(
            &mass,
            &coriolis_force,
            &gravity,
            tau,
            &Self::CHOLESKY_PATTERN,
        )?;
        let phi_x_ddot = qdd[0];
        let mut dtau_dq = zeros::<Real, 2, 2>();
        dtau_dq[(0, 0)] = p2 * t4;
        dtau_dq[(0, 1)] = p3
            * (lit::<Real>(2.0) * L * (phi_y_dot * t5 - t1 * phi_x_ddot) - g * t6);
        dtau_dq[(1, 0)] = -p2 * t6;
        dtau_dq[(1, 1)] = -p3 * (phi_x_dot * L * t5 - t4 * g);
        let mut dtau_dqd = zeros::<Real, 2, 2>();
        dtau_dqd[(0, 0)] = -phi_y_dot * t3;
        dtau_dqd[(0, 1)] = -t7;
        dtau_dqd[(1, 0)] = t7;
        ForwardDynamicsDerivatives::from_inverse_dynamics_derivatives(
            qdd,
            mass_factor,
            &dtau_dq,
            &dtau_dqd,
        )
    }
}
