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
    LagrangianModel, ModelError, ParameterInfo, visual, zeros,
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
    /// `p90407 = L^2`
    p90407: Real,
    /// `p40174 = L^2*m`
    p40174: Real,
    /// `p50273 = g*L*m`
    p50273: Real,
    /// `p46906 = L*m`
    p46906: Real,
    /// `p4832 = 2*m`
    p4832: Real,
}

impl<Real: SimdRealField + Copy> Params<Real> {
    /// The parameters from their values, with everything computed from them alone.
    pub fn new(values: ParameterValues<Real>) -> Self {
        let m = values.m;
        let L = values.L;
        let g = values.g;
        let t93837 = L * L;
        let t62874 = L * m;
        Params {
            values,
            p90407: t93837,
            p40174: t93837 * m,
            p50273: g * t62874,
            p46906: t62874,
            p4832: m * lit::<Real>(2.0),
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
    const VISUAL: visual::Scene = visual::Scene {
        points: &["pivot", "load"],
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
        let p90407 = params.p90407;
        let p40174 = params.p40174;
        let cos_phi_y = phi_y.simd_cos();
        let mut mass = zeros::<Real, 2, 2>();
        mass[(0, 0)] = m * p90407 * cos_phi_y * cos_phi_y;
        mass[(1, 1)] = p40174;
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
        let p40174 = params.p40174;
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let t5548 = p40174 * sin_phi_y * cos_phi_y;
        let t44511 = t5548 * phi_x_dot;
        let mut coriolis = zeros::<Real, 2, 2>();
        coriolis[(0, 0)] = -phi_y_dot * t5548;
        coriolis[(0, 1)] = -t44511;
        coriolis[(1, 0)] = t44511;
        coriolis
    }

    fn gravity_vector<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 2>,
    ) -> SVector<Real, 2> {
        let phi_x = q[0];
        let phi_y = q[1];
        let p50273 = params.p50273;
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let mut gravity = zeros::<Real, 2, 1>();
        gravity[0] = sin_phi_x * cos_phi_y * p50273;
        gravity[1] = p50273 * cos_phi_x * sin_phi_y;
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
        let p90407 = params.p90407;
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let mut mass_dot = zeros::<Real, 2, 2>();
        mass_dot[(0, 0)] = -phi_y_dot * m * p90407 * sin_phi_y * cos_phi_y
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
        let p40174 = params.p40174;
        let p50273 = params.p50273;
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let t71444 = p40174 * cos_phi_y * sin_phi_y;
        let t26679 = t71444 * phi_x_dot;
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let mut mass = zeros::<Real, 2, 2>();
        mass[(0, 0)] = cos_phi_y * cos_phi_y * p40174;
        mass[(1, 1)] = p40174;
        let mut coriolis = zeros::<Real, 2, 2>();
        coriolis[(0, 0)] = -phi_y_dot * t71444;
        coriolis[(0, 1)] = -t26679;
        coriolis[(1, 0)] = t26679;
        let mut gravity = zeros::<Real, 2, 1>();
        gravity[0] = cos_phi_y * sin_phi_x * p50273;
        gravity[1] = sin_phi_y * p50273 * cos_phi_x;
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
        let p40174 = params.p40174;
        let p50273 = params.p50273;
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let t92488 = cos_phi_y * phi_x_dot * p40174 * sin_phi_y;
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let mut mass = zeros::<Real, 2, 2>();
        mass[(0, 0)] = cos_phi_y * cos_phi_y * p40174;
        mass[(1, 1)] = p40174;
        let mut coriolis_force = zeros::<Real, 2, 1>();
        coriolis_force[0] = -phi_y_dot * lit::<Real>(2.0) * t92488;
        coriolis_force[1] = phi_x_dot * t92488;
        let mut gravity = zeros::<Real, 2, 1>();
        gravity[0] = cos_phi_y * sin_phi_x * p50273;
        gravity[1] = sin_phi_y * p50273 * cos_phi_x;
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
        let p50273 = params.p50273;
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let t77135 = cos_phi_x * cos_phi_y * p50273;
        let mut stiffness = zeros::<Real, 2, 2>();
        stiffness[(0, 0)] = t77135;
        stiffness[(0, 1)] = -p50273 * sin_phi_x * sin_phi_y;
        stiffness[(1, 0)] = stiffness[(0, 1)];
        stiffness[(1, 1)] = t77135;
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
        let p90407 = params.p90407;
        let cos_phi_y = phi_y.simd_cos();
        (phi_x_dot * phi_x_dot * cos_phi_y * cos_phi_y + phi_y_dot * phi_y_dot) * m
            * p90407 * lit::<Real>(0.5)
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
        let p46906 = params.p46906;
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let mut tau = zeros::<Real, 2, 1>();
        tau[0] = -cos_phi_y
            * ((phi_x_dot * phi_y_dot * sin_phi_y * lit::<Real>(2.0)
                - cos_phi_y * phi_x_ddot) * L - g * sin_phi_x) * p46906;
        tau[1] = p46906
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
        let p90407 = params.p90407;
        let p46906 = params.p46906;
        let p4832 = params.p4832;
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let t42576 = g * cos_phi_x;
        let t4122 = (lit::<Real>(1.0) - lit::<Real>(2.0) * cos_phi_y * cos_phi_y)
            * phi_x_dot;
        let t84396 = cos_phi_y * sin_phi_y;
        let t47890 = g * sin_phi_y;
        let t28754 = p4832 * t84396 * p90407;
        let t32473 = phi_x_dot * t28754;
        let mut dtau_dq = zeros::<Real, 2, 2>();
        dtau_dq[(0, 0)] = cos_phi_y * p46906 * t42576;
        dtau_dq[(0, 1)] = p46906
            * (L * lit::<Real>(2.0) * (phi_y_dot * t4122 - phi_x_ddot * t84396)
                - sin_phi_x * t47890);
        dtau_dq[(1, 0)] = -p46906 * sin_phi_x * t47890;
        dtau_dq[(1, 1)] = -p46906 * (L * phi_x_dot * t4122 - cos_phi_y * t42576);
        let mut dtau_dqd = zeros::<Real, 2, 2>();
        dtau_dqd[(0, 0)] = -phi_y_dot * t28754;
        dtau_dqd[(0, 1)] = -t32473;
        dtau_dqd[(1, 0)] = t32473;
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
        let p40174 = params.p40174;
        let p50273 = params.p50273;
        let p46906 = params.p46906;
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let t95865 = cos_phi_y * cos_phi_y;
        let t84396 = cos_phi_y * sin_phi_y;
        let t24491 = p40174 * t84396;
        let t88371 = lit::<Real>(2.0) * t24491;
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let t67654 = cos_phi_y * cos_phi_x;
        let t38507 = phi_x_dot * (lit::<Real>(1.0) - t95865 * lit::<Real>(2.0));
        let t82122 = sin_phi_y * sin_phi_x;
        let t99898 = phi_x_dot * t88371;
        let mut mass = zeros::<Real, 2, 2>();
        mass[(0, 0)] = t95865 * p40174;
        mass[(1, 1)] = p40174;
        let mut coriolis_force = zeros::<Real, 2, 1>();
        coriolis_force[0] = -phi_x_dot * phi_y_dot * t88371;
        coriolis_force[1] = t24491 * phi_x_dot * phi_x_dot;
        let mut gravity = zeros::<Real, 2, 1>();
        gravity[0] = cos_phi_y * sin_phi_x * p50273;
        gravity[1] = sin_phi_y * p50273 * cos_phi_x;
        let (qdd, mass_factor) = ::crane_models::runtime::solve_accelerations(
            &mass,
            &coriolis_force,
            &gravity,
            tau,
            &Self::CHOLESKY_PATTERN,
        )?;
        let phi_x_ddot = qdd[0];
        let mut dtau_dq = zeros::<Real, 2, 2>();
        dtau_dq[(0, 0)] = p50273 * t67654;
        dtau_dq[(0, 1)] = p46906
            * (lit::<Real>(2.0) * L * (phi_y_dot * t38507 - t84396 * phi_x_ddot)
                - g * t82122);
        dtau_dq[(1, 0)] = -p50273 * t82122;
        dtau_dq[(1, 1)] = -p46906 * (phi_x_dot * L * t38507 - t67654 * g);
        let mut dtau_dqd = zeros::<Real, 2, 2>();
        dtau_dqd[(0, 0)] = -phi_y_dot * t88371;
        dtau_dqd[(0, 1)] = -t99898;
        dtau_dqd[(1, 0)] = t99898;
        ForwardDynamicsDerivatives::from_inverse_dynamics_derivatives(
            qdd,
            mass_factor,
            &dtau_dq,
            &dtau_dqd,
        )
    }

    fn visual_positions<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 2>,
    ) -> DMatrix<Real> {
        let phi_x = q[0];
        let phi_y = q[1];
        let L = params.L;
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let t23786 = L * cos_phi_y;
        let mut points = DMatrix::<Real>::zeros(3, 2);
        points[(0, 1)] = -L * sin_phi_y;
        points[(1, 1)] = sin_phi_x * t23786;
        points[(2, 1)] = -t23786 * cos_phi_x;
        points
    }
}
