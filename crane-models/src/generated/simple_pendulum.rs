// @generated from models/simple_pendulum.toml by `cargo run --release -p build-tools -- generate`.
// Do not edit: change the model file and regenerate. `cargo run --release -p build-tools -- check` fails while this file is stale.

//! Simple pendulum.
//!
//! Source: Egeland, Crane-Load Dynamics and Control (working note, 2018), section 2.2, eqs. (4)-(10).
//!
//! Generated from `models/simple_pendulum.toml`.
//!
//! # Equations of motion
//!
//! M(q) q̈ + C(q, q̇) q̇ + G(q) = τ(q, q̇, u) with q = (theta), as derived, before factoring (`x_dot` is the velocity of `x`; entries not listed are zero).
//!
//! M, the mass matrix (symmetric: its upper triangle):
//!
//! ```text
//! M[0][0] = m*L^2
//! ```
//!
//! C q̇, the Coriolis and centrifugal forces (C from Christoffel symbols):
//!
//! ```text
//! 0
//! ```
//!
//! G = ∂V/∂q, the gravity vector:
//!
//! ```text
//! G[0] = m*L*g*sin(theta)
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
    /// `p99718 = m*L^2`
    p99718: Real,
    /// `p90407 = L^2`
    p90407: Real,
    /// `p93389 = g*m*L`
    p93389: Real,
}

impl<Real: SimdRealField + Copy> Params<Real> {
    /// The parameters from their values, with everything computed from them alone.
    pub fn new(values: ParameterValues<Real>) -> Self {
        let m = values.m;
        let L = values.L;
        let g = values.g;
        let t93837 = L * L;
        Params {
            values,
            p99718: m * t93837,
            p90407: t93837,
            p93389: g * m * L,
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

/// Simple pendulum (`models/simple_pendulum.toml`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SimplePendulum;

impl LagrangianModel<1> for SimplePendulum {
    type Params<Real: SimdRealField + Copy> = Params<Real>;
    const ID: &'static str = "simple_pendulum";
    const NAME: &'static str = "SimplePendulum";
    const TITLE: &'static str = "Simple pendulum";
    const SOURCE: &'static str = "Egeland, Crane-Load Dynamics and Control (working note, 2018), section 2.2, eqs. (4)-(10)";
    const COORDINATES: &'static [CoordinateInfo] = &[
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
    const CHOLESKY_PATTERN: [[bool; 1]; 1] = [[true]];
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
        _q: &SVector<Real, 1>,
    ) -> SMatrix<Real, 1, 1> {
        let p99718 = params.p99718;
        let mut mass = zeros::<Real, 1, 1>();
        mass[(0, 0)] = p99718;
        mass
    }

    fn coriolis_matrix<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 1>,
        _qd: &SVector<Real, 1>,
    ) -> SMatrix<Real, 1, 1> {
        let coriolis = zeros::<Real, 1, 1>();
        coriolis
    }

    fn gravity_vector<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 1>,
    ) -> SVector<Real, 1> {
        let theta = q[0];
        let m = params.m;
        let L = params.L;
        let g = params.g;
        let sin_theta = theta.simd_sin();
        let mut gravity = zeros::<Real, 1, 1>();
        gravity[0] = m * L * g * sin_theta;
        gravity
    }

    fn mass_matrix_dot<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 1>,
        _qd: &SVector<Real, 1>,
    ) -> SMatrix<Real, 1, 1> {
        let mass_dot = zeros::<Real, 1, 1>();
        mass_dot
    }

    fn mass_coriolis_gravity<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 1>,
        _qd: &SVector<Real, 1>,
    ) -> ::crane_models::runtime::MassCoriolisGravity<Real, 1> {
        let theta = q[0];
        let m = params.m;
        let L = params.L;
        let g = params.g;
        let p99718 = params.p99718;
        let sin_theta = theta.simd_sin();
        let mut mass = zeros::<Real, 1, 1>();
        mass[(0, 0)] = p99718;
        let coriolis = zeros::<Real, 1, 1>();
        let mut gravity = zeros::<Real, 1, 1>();
        gravity[0] = m * L * g * sin_theta;
        ::crane_models::runtime::MassCoriolisGravity {
            mass_matrix: mass,
            coriolis_matrix: coriolis,
            gravity_vector: gravity,
        }
    }

    fn mass_coriolis_force_gravity<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 1>,
        _qd: &SVector<Real, 1>,
    ) -> ::crane_models::runtime::MassCoriolisForceGravity<Real, 1> {
        let theta = q[0];
        let m = params.m;
        let L = params.L;
        let g = params.g;
        let p99718 = params.p99718;
        let sin_theta = theta.simd_sin();
        let mut mass = zeros::<Real, 1, 1>();
        mass[(0, 0)] = p99718;
        let coriolis_force = zeros::<Real, 1, 1>();
        let mut gravity = zeros::<Real, 1, 1>();
        gravity[0] = m * L * g * sin_theta;
        ::crane_models::runtime::MassCoriolisForceGravity {
            mass_matrix: mass,
            coriolis_force: coriolis_force,
            gravity_vector: gravity,
        }
    }

    fn gravity_jacobian<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 1>,
    ) -> SMatrix<Real, 1, 1> {
        let theta = q[0];
        let m = params.m;
        let L = params.L;
        let g = params.g;
        let cos_theta = theta.simd_cos();
        let mut stiffness = zeros::<Real, 1, 1>();
        stiffness[(0, 0)] = m * L * g * cos_theta;
        stiffness
    }

    fn kinetic_energy<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        _q: &SVector<Real, 1>,
        qd: &SVector<Real, 1>,
    ) -> Real {
        let theta_dot = qd[0];
        let m = params.m;
        let p90407 = params.p90407;
        theta_dot * theta_dot * m * p90407 * lit::<Real>(0.5)
    }

    fn potential_energy<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 1>,
    ) -> Real {
        let theta = q[0];
        let m = params.m;
        let L = params.L;
        let g = params.g;
        let cos_theta = theta.simd_cos();
        (lit::<Real>(1.0) - cos_theta) * m * L * g
    }

    fn inverse_dynamics<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 1>,
        _qd: &SVector<Real, 1>,
        qdd: &SVector<Real, 1>,
    ) -> SVector<Real, 1> {
        let theta = q[0];
        let theta_ddot = qdd[0];
        let m = params.m;
        let L = params.L;
        let g = params.g;
        let sin_theta = theta.simd_sin();
        let mut tau = zeros::<Real, 1, 1>();
        tau[0] = L * (L * theta_ddot + g * sin_theta) * m;
        tau
    }

    fn inverse_dynamics_derivatives<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 1>,
        _qd: &SVector<Real, 1>,
        _qdd: &SVector<Real, 1>,
    ) -> ::crane_models::runtime::StateJacobians<Real, 1> {
        let theta = q[0];
        let m = params.m;
        let L = params.L;
        let g = params.g;
        let cos_theta = theta.simd_cos();
        let mut dtau_dq = zeros::<Real, 1, 1>();
        dtau_dq[(0, 0)] = m * L * g * cos_theta;
        let dtau_dqd = zeros::<Real, 1, 1>();
        ::crane_models::runtime::StateJacobians {
            by_coordinates: dtau_dq,
            by_velocities: dtau_dqd,
        }
    }

    fn input_matrix<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 1>,
    ) -> DMatrix<Real> {
        let input = DMatrix::<Real>::zeros(1, 0);
        input
    }

    fn generalized_forces<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 1>,
        _qd: &SVector<Real, 1>,
        u: &[Real],
    ) -> Result<SVector<Real, 1>, ModelError> {
        if u.len() != 0 {
            return Err(ModelError::WrongLength {
                what: "u",
                expected: 0,
                found: u.len(),
            });
        }
        let forces = zeros::<Real, 1, 1>();
        Ok(forces)
    }

    fn generalized_forces_derivatives<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 1>,
        _qd: &SVector<Real, 1>,
        u: &[Real],
    ) -> Result<::crane_models::runtime::StateJacobians<Real, 1>, ModelError> {
        if u.len() != 0 {
            return Err(ModelError::WrongLength {
                what: "u",
                expected: 0,
                found: u.len(),
            });
        }
        let dforces_dq = zeros::<Real, 1, 1>();
        let dforces_dqd = zeros::<Real, 1, 1>();
        Ok(::crane_models::runtime::StateJacobians {
            by_coordinates: dforces_dq,
            by_velocities: dforces_dqd,
        })
    }

    fn dissipation<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 1>,
        _qd: &SVector<Real, 1>,
    ) -> Real {
        lit::<Real>(0.0)
    }

    fn damping_matrix<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 1>,
    ) -> SMatrix<Real, 1, 1> {
        let damping = zeros::<Real, 1, 1>();
        damping
    }

    fn forward_dynamics_derivatives<Real: RealField + SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 1>,
        _qd: &SVector<Real, 1>,
        tau: &SVector<Real, 1>,
    ) -> Result<ForwardDynamicsDerivatives<Real, 1>, ModelError> {
        let theta = q[0];
        let p99718 = params.p99718;
        let p93389 = params.p93389;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let mut mass = zeros::<Real, 1, 1>();
        mass[(0, 0)] = p99718;
        let coriolis_force = zeros::<Real, 1, 1>();
        let mut gravity = zeros::<Real, 1, 1>();
        gravity[0] = sin_theta * p93389;
        let (qdd, mass_factor) = ::crane_models::runtime::solve_accelerations(
            &mass,
            &coriolis_force,
            &gravity,
            tau,
            &Self::CHOLESKY_PATTERN,
        )?;
        let mut dtau_dq = zeros::<Real, 1, 1>();
        dtau_dq[(0, 0)] = p93389 * cos_theta;
        let dtau_dqd = zeros::<Real, 1, 1>();
        ForwardDynamicsDerivatives::from_inverse_dynamics_derivatives(
            qdd,
            mass_factor,
            &dtau_dq,
            &dtau_dqd,
        )
    }

    fn visual_positions<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 1>,
    ) -> DMatrix<Real> {
        let theta = q[0];
        let L = params.L;
        let (sin_theta, cos_theta) = theta.simd_sin_cos();
        let mut points = DMatrix::<Real>::zeros(3, 2);
        points[(0, 1)] = -L * sin_theta;
        points[(2, 1)] = -L * cos_theta;
        points
    }
}
