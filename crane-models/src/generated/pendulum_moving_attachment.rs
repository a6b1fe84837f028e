// @generated from models/pendulum_moving_attachment.toml by `cargo run --release -p build-tools -- generate`.
// Do not edit: change the model file and regenerate. `cargo run --release -p build-tools -- check` fails while this file is stale.

//! Pendulum with moving attachment point (cart of mass m0).
//!
//! Source: Egeland, Crane-Load Dynamics and Control (working note, 2018), section 2.3, eqs. (11)-(18).
//!
//! Generated from `models/pendulum_moving_attachment.toml`.
//!
//! # Equations of motion
//!
//! M(q) q̈ + C(q, q̇) q̇ + G(q) = τ(q, q̇, u) with q = (x0, theta), as derived, before factoring (`x_dot` is the velocity of `x`; entries not listed are zero).
//!
//! M, the mass matrix (symmetric: its upper triangle):
//!
//! ```text
//! M[0][0] = m0 + m
//! M[0][1] = -m*L*cos(theta)
//! M[1][1] = m*L^2
//! ```
//!
//! C q̇, the Coriolis and centrifugal forces (C from Christoffel symbols):
//!
//! ```text
//! Cqd[0] = theta_dot^2*m*L*sin(theta)
//! ```
//!
//! G = ∂V/∂q, the gravity vector:
//!
//! ```text
//! G[1] = m*L*g*sin(theta)
//! ```
//!
//! B, the input map (row: coordinate, column: input):
//!
//! ```text
//! B[0][0] = 1
//! ```
//!
//! τ = B u + Q − ∂D/∂q̇, the generalized forces:
//!
//! ```text
//! tau[0] = u_x0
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
    /// `p54146 = m0 + m`
    p54146: Real,
    /// `p99718 = m*L^2`
    p99718: Real,
    /// `p38990 = m*L`
    p38990: Real,
    /// `p90407 = L^2`
    p90407: Real,
}

impl<Real: SimdRealField + Copy> Params<Real> {
    /// The parameters from their values, with everything computed from them alone.
    pub fn new(values: ParameterValues<Real>) -> Self {
        let m0 = values.m0;
        let m = values.m;
        let L = values.L;
        let t93837 = L * L;
        Params {
            values,
            p54146: m0 + m,
            p99718: m * t93837,
            p38990: m * L,
            p90407: t93837,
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

/// Pendulum with moving attachment point (cart of mass m0) (`models/pendulum_moving_attachment.toml`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PendulumMovingAttachment;

impl LagrangianModel<2> for PendulumMovingAttachment {
    type Params<Real: SimdRealField + Copy> = Params<Real>;
    const ID: &'static str = "pendulum_moving_attachment";
    const NAME: &'static str = "PendulumMovingAttachment";
    const TITLE: &'static str = "Pendulum with moving attachment point (cart of mass m0)";
    const SOURCE: &'static str = "Egeland, Crane-Load Dynamics and Control (working note, 2018), section 2.3, eqs. (11)-(18)";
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
    const INPUTS: &'static [InputInfo] = &[
        InputInfo {
            name: "x0",
            unit: "N",
            doc: "generalized force on `x0` (`actuated = true`)",
            min: None,
            max: None,
            acts_on: Some(0),
        },
    ];
    const CHOLESKY_PATTERN: [[bool; 2]; 2] = [[true, true], [true, true]];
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
        if values.len() != 4 {
            return None;
        }
        Some(
            Params::new(ParameterValues {
                m0: values[0],
                m: values[1],
                L: values[2],
                g: values[3],
            }),
        )
    }

    fn params_to_vec<Real: SimdRealField + Copy>(params: &Params<Real>) -> Vec<Real> {
        vec![params.m0, params.m, params.L, params.g]
    }

    fn mass_matrix<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 2>,
    ) -> SMatrix<Real, 2, 2> {
        let theta = q[1];
        let m = params.m;
        let L = params.L;
        let p54146 = params.p54146;
        let p99718 = params.p99718;
        let cos_theta = theta.simd_cos();
        let mut mass = zeros::<Real, 2, 2>();
        mass[(0, 0)] = p54146;
        mass[(0, 1)] = -m * L * cos_theta;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(1, 1)] = p99718;
        mass
    }

    fn coriolis_matrix<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 2>,
        qd: &SVector<Real, 2>,
    ) -> SMatrix<Real, 2, 2> {
        let theta = q[1];
        let theta_dot = qd[1];
        let m = params.m;
        let L = params.L;
        let sin_theta = theta.simd_sin();
        let mut coriolis = zeros::<Real, 2, 2>();
        coriolis[(0, 1)] = theta_dot * m * L * sin_theta;
        coriolis
    }

    fn gravity_vector<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 2>,
    ) -> SVector<Real, 2> {
        let theta = q[1];
        let m = params.m;
        let L = params.L;
        let g = params.g;
        let sin_theta = theta.simd_sin();
        let mut gravity = zeros::<Real, 2, 1>();
        gravity[1] = m * L * g * sin_theta;
        gravity
    }

    fn mass_matrix_dot<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 2>,
        qd: &SVector<Real, 2>,
    ) -> SMatrix<Real, 2, 2> {
        let theta = q[1];
        let theta_dot = qd[1];
        let m = params.m;
        let L = params.L;
        let sin_theta = theta.simd_sin();
        let mut mass_dot = zeros::<Real, 2, 2>();
        mass_dot[(0, 1)] = theta_dot * m * L * sin_theta;
        mass_dot[(1, 0)] = mass_dot[(0, 1)];
        mass_dot
    }

    fn mass_coriolis_gravity<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 2>,
        qd: &SVector<Real, 2>,
    ) -> ::crane_models::runtime::MassCoriolisGravity<Real, 2> {
        let theta = q[1];
        let theta_dot = qd[1];
        let g = params.g;
        let p54146 = params.p54146;
        let p99718 = params.p99718;
        let p38990 = params.p38990;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t56305 = p38990 * sin_theta;
        let mut mass = zeros::<Real, 2, 2>();
        mass[(0, 0)] = p54146;
        mass[(0, 1)] = -cos_theta * p38990;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(1, 1)] = p99718;
        let mut coriolis = zeros::<Real, 2, 2>();
        coriolis[(0, 1)] = theta_dot * t56305;
        let mut gravity = zeros::<Real, 2, 1>();
        gravity[1] = t56305 * g;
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
        let theta = q[1];
        let theta_dot = qd[1];
        let g = params.g;
        let p54146 = params.p54146;
        let p99718 = params.p99718;
        let p38990 = params.p38990;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t56305 = p38990 * sin_theta;
        let mut mass = zeros::<Real, 2, 2>();
        mass[(0, 0)] = p54146;
        mass[(0, 1)] = -cos_theta * p38990;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(1, 1)] = p99718;
        let mut coriolis_force = zeros::<Real, 2, 1>();
        coriolis_force[0] = theta_dot * theta_dot * t56305;
        let mut gravity = zeros::<Real, 2, 1>();
        gravity[1] = t56305 * g;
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
        let theta = q[1];
        let m = params.m;
        let L = params.L;
        let g = params.g;
        let cos_theta = theta.simd_cos();
        let mut stiffness = zeros::<Real, 2, 2>();
        stiffness[(1, 1)] = m * L * g * cos_theta;
        stiffness
    }

    fn kinetic_energy<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 2>,
        qd: &SVector<Real, 2>,
    ) -> Real {
        let theta = q[1];
        let x0_dot = qd[0];
        let theta_dot = qd[1];
        let m = params.m;
        let L = params.L;
        let p54146 = params.p54146;
        let p90407 = params.p90407;
        let cos_theta = theta.simd_cos();
        (x0_dot * (x0_dot * p54146 - m * theta_dot * L * cos_theta * lit::<Real>(2.0))
            + m * theta_dot * theta_dot * p90407) * lit::<Real>(0.5)
    }

    fn potential_energy<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 2>,
    ) -> Real {
        let theta = q[1];
        let m = params.m;
        let L = params.L;
        let g = params.g;
        let cos_theta = theta.simd_cos();
        (lit::<Real>(1.0) - cos_theta) * m * L * g
    }

    fn inverse_dynamics<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 2>,
        qd: &SVector<Real, 2>,
        qdd: &SVector<Real, 2>,
    ) -> SVector<Real, 2> {
        let theta = q[1];
        let theta_dot = qd[1];
        let x0_ddot = qdd[0];
        let theta_ddot = qdd[1];
        let m0 = params.m0;
        let m = params.m;
        let L = params.L;
        let g = params.g;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let mut tau = zeros::<Real, 2, 1>();
        tau[0] = ((theta_dot * theta_dot * sin_theta - cos_theta * theta_ddot) * L
            + x0_ddot) * m + x0_ddot * m0;
        tau[1] = L * m * (theta_ddot * L + sin_theta * g - cos_theta * x0_ddot);
        tau
    }

    fn inverse_dynamics_derivatives<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 2>,
        qd: &SVector<Real, 2>,
        qdd: &SVector<Real, 2>,
    ) -> ::crane_models::runtime::StateJacobians<Real, 2> {
        let theta = q[1];
        let theta_dot = qd[1];
        let x0_ddot = qdd[0];
        let theta_ddot = qdd[1];
        let g = params.g;
        let p38990 = params.p38990;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let mut dtau_dq = zeros::<Real, 2, 2>();
        dtau_dq[(0, 1)] = (theta_dot * theta_dot * cos_theta + sin_theta * theta_ddot)
            * p38990;
        dtau_dq[(1, 1)] = p38990 * (cos_theta * g + sin_theta * x0_ddot);
        let mut dtau_dqd = zeros::<Real, 2, 2>();
        dtau_dqd[(0, 1)] = theta_dot * sin_theta * p38990 * lit::<Real>(2.0);
        ::crane_models::runtime::StateJacobians {
            by_coordinates: dtau_dq,
            by_velocities: dtau_dqd,
        }
    }

    fn input_matrix<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 2>,
    ) -> DMatrix<Real> {
        let mut input = DMatrix::<Real>::zeros(2, 1);
        input[(0, 0)] = lit::<Real>(1.0);
        input
    }

    fn generalized_forces<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 2>,
        _qd: &SVector<Real, 2>,
        u: &[Real],
    ) -> Result<SVector<Real, 2>, ModelError> {
        if u.len() != 1 {
            return Err(ModelError::WrongLength {
                what: "u",
                expected: 1,
                found: u.len(),
            });
        }
        let mut forces = zeros::<Real, 2, 1>();
        forces[0] = u[0];
        Ok(forces)
    }

    fn generalized_forces_derivatives<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 2>,
        _qd: &SVector<Real, 2>,
        u: &[Real],
    ) -> Result<::crane_models::runtime::StateJacobians<Real, 2>, ModelError> {
        if u.len() != 1 {
            return Err(ModelError::WrongLength {
                what: "u",
                expected: 1,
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
        let theta = q[1];
        let theta_dot = qd[1];
        let g = params.g;
        let p54146 = params.p54146;
        let p99718 = params.p99718;
        let p38990 = params.p38990;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let t41629 = theta_dot * theta_dot;
        let t56305 = p38990 * sin_theta;
        let mut mass = zeros::<Real, 2, 2>();
        mass[(0, 0)] = p54146;
        mass[(0, 1)] = -cos_theta * p38990;
        mass[(1, 0)] = mass[(0, 1)];
        mass[(1, 1)] = p99718;
        let mut coriolis_force = zeros::<Real, 2, 1>();
        coriolis_force[0] = t41629 * t56305;
        let mut gravity = zeros::<Real, 2, 1>();
        gravity[1] = t56305 * g;
        let (qdd, mass_factor) = ::crane_models::runtime::solve_accelerations(
            &mass,
            &coriolis_force,
            &gravity,
            tau,
            &Self::CHOLESKY_PATTERN,
        )?;
        let x0_ddot = qdd[0];
        let theta_ddot = qdd[1];
        let mut dtau_dq = zeros::<Real, 2, 2>();
        dtau_dq[(0, 1)] = p38990 * (cos_theta * t41629 + sin_theta * theta_ddot);
        dtau_dq[(1, 1)] = p38990 * (cos_theta * g + sin_theta * x0_ddot);
        let mut dtau_dqd = zeros::<Real, 2, 2>();
        dtau_dqd[(0, 1)] = theta_dot * t56305 * lit::<Real>(2.0);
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
        let x0 = q[0];
        let theta = q[1];
        let L = params.L;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let mut points = DMatrix::<Real>::zeros(3, 2);
        points[(0, 0)] = x0;
        points[(0, 1)] = x0 - L * sin_theta;
        points[(2, 1)] = -L * cos_theta;
        points
    }
}
