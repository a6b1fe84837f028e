// @generated from models/spherical_pendulum_moving_attachment.toml by `cargo run --release -p build-tools -- generate`.
// Do not edit: change the model file and regenerate. `cargo run --release -p build-tools -- check` fails while this file is stale.

//! Spherical pendulum with moving attachment point (body of mass m0).
//!
//! Source: Egeland, Crane-Load Dynamics and Control (working note, 2018), section 3.2, eqs. (77)-(112).
//!
//! Generated from `models/spherical_pendulum_moving_attachment.toml`.
//!
//! # Equations of motion
//!
//! M(q) q̈ + C(q, q̇) q̇ + G(q) = τ(q, q̇, u) with q = (x0, y0, z0, phi_x, phi_y), as derived, before factoring (`x_dot` is the velocity of `x`; entries not listed are zero).
//!
//! M, the mass matrix (symmetric: its upper triangle):
//!
//! ```text
//! M[0][0] = m0 + m
//! M[0][4] = -m*L*cos(phi_y)
//! M[1][1] = m0 + m
//! M[1][3] = m*L*cos(phi_x)*cos(phi_y)
//! M[1][4] = -m*L*sin(phi_x)*sin(phi_y)
//! M[2][2] = m0 + m
//! M[2][3] = m*L*sin(phi_x)*cos(phi_y)
//! M[2][4] = m*L*cos(phi_x)*sin(phi_y)
//! M[3][3] = m*L^2*cos(phi_y)^2
//! M[4][4] = m*L^2
//! ```
//!
//! C q̇, the Coriolis and centrifugal forces (C from Christoffel symbols):
//!
//! ```text
//! Cqd[0] = phi_y_dot^2*m*L*sin(phi_y)
//! Cqd[1] = -2*phi_x_dot*phi_y_dot*m*L*cos(phi_x)*sin(phi_y)
//!          - phi_x_dot^2*m*L*sin(phi_x)*cos(phi_y) - phi_y_dot^2*m*L*sin(phi_x)*cos(phi_y)
//! Cqd[2] = -2*phi_x_dot*phi_y_dot*m*L*sin(phi_x)*sin(phi_y)
//!          + phi_x_dot^2*m*L*cos(phi_x)*cos(phi_y) + phi_y_dot^2*m*L*cos(phi_x)*cos(phi_y)
//! Cqd[3] = -2*phi_x_dot*phi_y_dot*m*L^2*sin(phi_y)*cos(phi_y)
//! Cqd[4] = phi_x_dot^2*m*L^2*sin(phi_y)*cos(phi_y)
//! ```
//!
//! G = ∂V/∂q, the gravity vector:
//!
//! ```text
//! G[2] = m0*g + m*g
//! G[3] = m*L*g*sin(phi_x)*cos(phi_y)
//! G[4] = m*L*g*cos(phi_x)*sin(phi_y)
//! ```
//!
//! B, the input map (row: coordinate, column: input):
//!
//! ```text
//! B[0][0] = 1
//! B[1][1] = 1
//! B[2][2] = 1
//! ```
//!
//! τ = B u + Q − ∂D/∂q̇, the generalized forces:
//!
//! ```text
//! tau[0] = u_x0
//! tau[1] = u_y0
//! tau[2] = u_z0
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
    /// attachment (trolley/hook) mass (not in the note; makes M regular) (unit: kg).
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
    /// `p38990 = m*L`
    p38990: Real,
    /// `p90407 = L^2`
    p90407: Real,
    /// `p99718 = m*L^2`
    p99718: Real,
    /// `p37820 = (m0 + m)*g`
    p37820: Real,
    /// `p87765 = L*m*g`
    p87765: Real,
    /// `p25937 = m*L*g`
    p25937: Real,
    /// `p62710 = 2*m*L`
    p62710: Real,
}

impl<Real: SimdRealField + Copy> Params<Real> {
    /// The parameters from their values, with everything computed from them alone.
    pub fn new(values: ParameterValues<Real>) -> Self {
        let m0 = values.m0;
        let m = values.m;
        let L = values.L;
        let g = values.g;
        let t54146 = m0 + m;
        let t85786 = m * L;
        let t93837 = L * L;
        Params {
            values,
            p54146: t54146,
            p38990: t85786,
            p90407: t93837,
            p99718: m * t93837,
            p37820: t54146 * g,
            p87765: L * m * g,
            p25937: t85786 * g,
            p62710: t85786 * lit::<Real>(2.0),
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

/// Spherical pendulum with moving attachment point (body of mass m0) (`models/spherical_pendulum_moving_attachment.toml`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SphericalPendulumMovingAttachment;

impl LagrangianModel<5> for SphericalPendulumMovingAttachment {
    type Params<Real: SimdRealField + Copy> = Params<Real>;
    const ID: &'static str = "spherical_pendulum_moving_attachment";
    const NAME: &'static str = "SphericalPendulumMovingAttachment";
    const TITLE: &'static str = "Spherical pendulum with moving attachment point (body of mass m0)";
    const SOURCE: &'static str = "Egeland, Crane-Load Dynamics and Control (working note, 2018), section 3.2, eqs. (77)-(112)";
    const COORDINATES: &'static [CoordinateInfo] = &[
        CoordinateInfo {
            name: "x0",
            unit: "m",
            doc: "attachment point position along n1",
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
            name: "y0",
            unit: "m",
            doc: "attachment point position along n2",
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
            name: "z0",
            unit: "m",
            doc: "attachment point position along n3 (up)",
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
            doc: "Euler angle about the rotated y axis",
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
            name: "m0",
            unit: "kg",
            doc: "attachment (trolley/hook) mass (not in the note; makes M regular)",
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
        InputInfo {
            name: "y0",
            unit: "N",
            doc: "generalized force on `y0` (`actuated = true`)",
            min: None,
            max: None,
            acts_on: Some(1),
        },
        InputInfo {
            name: "z0",
            unit: "N",
            doc: "generalized force on `z0` (`actuated = true`)",
            min: None,
            max: None,
            acts_on: Some(2),
        },
    ];
    const CHOLESKY_PATTERN: [[bool; 5]; 5] = [
        [true, false, false, false, true],
        [false, true, false, true, true],
        [false, false, true, true, true],
        [false, true, true, true, true],
        [true, true, true, true, true],
    ];
    const VISUAL: visual::Scene = visual::Scene {
        points: &["attachment", "load"],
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
                name: "attachment",
                at: 0,
                shape: visual::Shape::Box(
                    Some([
                        visual::Size::Metres(0.2),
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
        q: &SVector<Real, 5>,
    ) -> SMatrix<Real, 5, 5> {
        let phi_x = q[3];
        let phi_y = q[4];
        let m = params.m;
        let p54146 = params.p54146;
        let p38990 = params.p38990;
        let p90407 = params.p90407;
        let p99718 = params.p99718;
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let t2225 = cos_phi_y * p38990;
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let t47850 = p38990 * sin_phi_y;
        let mut mass = zeros::<Real, 5, 5>();
        mass[(0, 0)] = p54146;
        mass[(0, 4)] = -t2225;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(1, 1)] = p54146;
        mass[(1, 3)] = t2225 * cos_phi_x;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = -sin_phi_x * t47850;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(2, 2)] = p54146;
        mass[(2, 3)] = t2225 * sin_phi_x;
        mass[(3, 2)] = mass[(2, 3)];
        mass[(2, 4)] = cos_phi_x * t47850;
        mass[(4, 2)] = mass[(2, 4)];
        mass[(3, 3)] = m * p90407 * cos_phi_y * cos_phi_y;
        mass[(4, 4)] = p99718;
        mass
    }

    fn coriolis_matrix<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 5>,
        qd: &SVector<Real, 5>,
    ) -> SMatrix<Real, 5, 5> {
        let phi_x = q[3];
        let phi_y = q[4];
        let phi_x_dot = qd[3];
        let phi_y_dot = qd[4];
        let m = params.m;
        let p38990 = params.p38990;
        let p90407 = params.p90407;
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let t66454 = sin_phi_y * p38990;
        let t50219 = p38990 * cos_phi_y;
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let t20856 = sin_phi_x * phi_x_dot;
        let t68002 = phi_y_dot * cos_phi_x;
        let t89717 = phi_x_dot * cos_phi_x;
        let t70699 = phi_y_dot * sin_phi_x;
        let t66615 = sin_phi_y * m * cos_phi_y * p90407;
        let t88263 = phi_x_dot * t66615;
        let mut coriolis = zeros::<Real, 5, 5>();
        coriolis[(0, 4)] = phi_y_dot * t66454;
        coriolis[(1, 3)] = -(t50219 * t20856 + t66454 * t68002);
        coriolis[(1, 4)] = -(t66454 * t89717 + t50219 * t70699);
        coriolis[(2, 3)] = t50219 * t89717 - t66454 * t70699;
        coriolis[(2, 4)] = t50219 * t68002 - t66454 * t20856;
        coriolis[(3, 3)] = -phi_y_dot * t66615;
        coriolis[(3, 4)] = -t88263;
        coriolis[(4, 3)] = t88263;
        coriolis
    }

    fn gravity_vector<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 5>,
    ) -> SVector<Real, 5> {
        let phi_x = q[3];
        let phi_y = q[4];
        let p37820 = params.p37820;
        let p87765 = params.p87765;
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let mut gravity = zeros::<Real, 5, 1>();
        gravity[2] = p37820;
        gravity[3] = sin_phi_x * cos_phi_y * p87765;
        gravity[4] = p87765 * cos_phi_x * sin_phi_y;
        gravity
    }

    fn mass_matrix_dot<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 5>,
        qd: &SVector<Real, 5>,
    ) -> SMatrix<Real, 5, 5> {
        let phi_x = q[3];
        let phi_y = q[4];
        let phi_x_dot = qd[3];
        let phi_y_dot = qd[4];
        let m = params.m;
        let p38990 = params.p38990;
        let p90407 = params.p90407;
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let t42488 = phi_y_dot * sin_phi_y;
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let t61506 = phi_x_dot * cos_phi_y;
        let t43019 = sin_phi_y * phi_x_dot;
        let t96213 = phi_y_dot * cos_phi_y;
        let mut mass_dot = zeros::<Real, 5, 5>();
        mass_dot[(0, 4)] = p38990 * t42488;
        mass_dot[(4, 0)] = mass_dot[(0, 4)];
        mass_dot[(1, 3)] = -p38990 * (sin_phi_x * t61506 + t42488 * cos_phi_x);
        mass_dot[(3, 1)] = mass_dot[(1, 3)];
        mass_dot[(1, 4)] = -p38990 * (cos_phi_x * t43019 + sin_phi_x * t96213);
        mass_dot[(4, 1)] = mass_dot[(1, 4)];
        mass_dot[(2, 3)] = p38990 * (t61506 * cos_phi_x - t42488 * sin_phi_x);
        mass_dot[(3, 2)] = mass_dot[(2, 3)];
        mass_dot[(2, 4)] = -p38990 * (sin_phi_x * t43019 - cos_phi_x * t96213);
        mass_dot[(4, 2)] = mass_dot[(2, 4)];
        mass_dot[(3, 3)] = -t42488 * cos_phi_y * m * p90407 * lit::<Real>(2.0);
        mass_dot
    }

    fn mass_coriolis_gravity<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 5>,
        qd: &SVector<Real, 5>,
    ) -> ::crane_models::runtime::MassCoriolisGravity<Real, 5> {
        let phi_x = q[3];
        let phi_y = q[4];
        let phi_x_dot = qd[3];
        let phi_y_dot = qd[4];
        let g = params.g;
        let p54146 = params.p54146;
        let p38990 = params.p38990;
        let p99718 = params.p99718;
        let p37820 = params.p37820;
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let t2225 = cos_phi_y * p38990;
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let t2644 = t2225 * cos_phi_x;
        let t47850 = p38990 * sin_phi_y;
        let t99366 = sin_phi_x * t47850;
        let t50505 = t2225 * sin_phi_x;
        let t28717 = cos_phi_x * t47850;
        let t59110 = p99718 * cos_phi_y * sin_phi_y;
        let t91903 = phi_x_dot * t59110;
        let mut mass = zeros::<Real, 5, 5>();
        mass[(0, 0)] = p54146;
        mass[(0, 4)] = -t2225;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(1, 1)] = p54146;
        mass[(1, 3)] = t2644;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = -t99366;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(2, 2)] = p54146;
        mass[(2, 3)] = t50505;
        mass[(3, 2)] = mass[(2, 3)];
        mass[(2, 4)] = t28717;
        mass[(4, 2)] = mass[(2, 4)];
        mass[(3, 3)] = cos_phi_y * cos_phi_y * p99718;
        mass[(4, 4)] = p99718;
        let mut coriolis = zeros::<Real, 5, 5>();
        coriolis[(0, 4)] = t47850 * phi_y_dot;
        coriolis[(1, 3)] = -(t50505 * phi_x_dot + t28717 * phi_y_dot);
        coriolis[(1, 4)] = -(t28717 * phi_x_dot + t50505 * phi_y_dot);
        coriolis[(2, 3)] = t2644 * phi_x_dot - t99366 * phi_y_dot;
        coriolis[(2, 4)] = t2644 * phi_y_dot - t99366 * phi_x_dot;
        coriolis[(3, 3)] = -phi_y_dot * t59110;
        coriolis[(3, 4)] = -t91903;
        coriolis[(4, 3)] = t91903;
        let mut gravity = zeros::<Real, 5, 1>();
        gravity[2] = p37820;
        gravity[3] = t50505 * g;
        gravity[4] = t28717 * g;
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
        let phi_x = q[3];
        let phi_y = q[4];
        let phi_x_dot = qd[3];
        let phi_y_dot = qd[4];
        let g = params.g;
        let p54146 = params.p54146;
        let p38990 = params.p38990;
        let p99718 = params.p99718;
        let p37820 = params.p37820;
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let t22008 = p38990 * cos_phi_x;
        let t76061 = p38990 * sin_phi_x;
        let t87055 = p38990 * phi_y_dot;
        let t95219 = phi_y_dot * t87055;
        let t56794 = cos_phi_y * phi_x_dot;
        let t16010 = phi_x_dot * t56794;
        let t43019 = sin_phi_y * phi_x_dot;
        let t53021 = t43019 * t87055 * lit::<Real>(2.0);
        let t49284 = cos_phi_y * t95219;
        let t1082 = p99718 * t56794;
        let mut mass = zeros::<Real, 5, 5>();
        mass[(0, 0)] = p54146;
        mass[(0, 4)] = -cos_phi_y * p38990;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(1, 1)] = p54146;
        mass[(1, 3)] = cos_phi_y * t22008;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = -sin_phi_y * t76061;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(2, 2)] = p54146;
        mass[(2, 3)] = cos_phi_y * t76061;
        mass[(3, 2)] = mass[(2, 3)];
        mass[(2, 4)] = t22008 * sin_phi_y;
        mass[(4, 2)] = mass[(2, 4)];
        mass[(3, 3)] = cos_phi_y * cos_phi_y * p99718;
        mass[(4, 4)] = p99718;
        let mut coriolis_force = zeros::<Real, 5, 1>();
        coriolis_force[0] = sin_phi_y * t95219;
        coriolis_force[1] = -(t76061 * t16010 + cos_phi_x * t53021 + sin_phi_x * t49284);
        coriolis_force[2] = t22008 * t16010 + cos_phi_x * t49284 - sin_phi_x * t53021;
        coriolis_force[3] = -sin_phi_y * phi_y_dot * lit::<Real>(2.0) * t1082;
        coriolis_force[4] = t43019 * t1082;
        let mut gravity = zeros::<Real, 5, 1>();
        gravity[2] = p37820;
        gravity[3] = cos_phi_y * t76061 * g;
        gravity[4] = t22008 * sin_phi_y * g;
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
        let phi_x = q[3];
        let phi_y = q[4];
        let p25937 = params.p25937;
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let t94034 = cos_phi_x * cos_phi_y * p25937;
        let mut stiffness = zeros::<Real, 5, 5>();
        stiffness[(3, 3)] = t94034;
        stiffness[(3, 4)] = -p25937 * sin_phi_x * sin_phi_y;
        stiffness[(4, 3)] = stiffness[(3, 4)];
        stiffness[(4, 4)] = t94034;
        stiffness
    }

    fn kinetic_energy<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 5>,
        qd: &SVector<Real, 5>,
    ) -> Real {
        let phi_x = q[3];
        let phi_y = q[4];
        let x0_dot = qd[0];
        let y0_dot = qd[1];
        let z0_dot = qd[2];
        let phi_x_dot = qd[3];
        let phi_y_dot = qd[4];
        let m0 = params.m0;
        let m = params.m;
        let L = params.L;
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let t56794 = cos_phi_y * phi_x_dot;
        let t24173 = z0_dot * z0_dot;
        let t74708 = x0_dot * x0_dot + y0_dot * y0_dot;
        -((L
            * (phi_y_dot
                * ((y0_dot * sin_phi_x - z0_dot * cos_phi_x) * lit::<Real>(2.0)
                    * sin_phi_y + lit::<Real>(2.0) * x0_dot * cos_phi_y - L * phi_y_dot)
                - t56794
                    * (y0_dot * cos_phi_x * lit::<Real>(2.0)
                        + sin_phi_x * z0_dot * lit::<Real>(2.0) + L * t56794)) - t24173
            - t74708) * m - (t24173 + t74708) * m0) * lit::<Real>(0.5)
    }

    fn potential_energy<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 5>,
    ) -> Real {
        let z0 = q[2];
        let phi_x = q[3];
        let phi_y = q[4];
        let m0 = params.m0;
        let m = params.m;
        let L = params.L;
        let g = params.g;
        let cos_phi_x = phi_x.simd_cos();
        let cos_phi_y = phi_y.simd_cos();
        (((lit::<Real>(1.0) - cos_phi_x * cos_phi_y) * L + z0) * m + z0 * m0) * g
    }

    fn inverse_dynamics<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 5>,
        qd: &SVector<Real, 5>,
        qdd: &SVector<Real, 5>,
    ) -> SVector<Real, 5> {
        let phi_x = q[3];
        let phi_y = q[4];
        let phi_x_dot = qd[3];
        let phi_y_dot = qd[4];
        let x0_ddot = qdd[0];
        let y0_ddot = qdd[1];
        let z0_ddot = qdd[2];
        let phi_x_ddot = qdd[3];
        let phi_y_ddot = qdd[4];
        let m0 = params.m0;
        let m = params.m;
        let L = params.L;
        let g = params.g;
        let t94777 = phi_y_dot * phi_y_dot;
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let t55081 = phi_x_dot * phi_x_dot;
        let t69561 = cos_phi_y * (t94777 + t55081) + sin_phi_y * phi_y_ddot;
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let t20944 = phi_y_dot * sin_phi_y * phi_x_dot * lit::<Real>(2.0)
            - cos_phi_y * phi_x_ddot;
        let t33415 = g + z0_ddot;
        let t81494 = cos_phi_y * L;
        let mut tau = zeros::<Real, 5, 1>();
        tau[0] = ((t94777 * sin_phi_y - cos_phi_y * phi_y_ddot) * L + x0_ddot) * m
            + x0_ddot * m0;
        tau[1] = -(m * (L * (t69561 * sin_phi_x + t20944 * cos_phi_x) - y0_ddot)
            - m0 * y0_ddot);
        tau[2] = -(m * (L * (sin_phi_x * t20944 - t69561 * cos_phi_x) - g - z0_ddot)
            - m0 * t33415);
        tau[3] = -m * (L * t20944 - sin_phi_x * t33415 - cos_phi_x * y0_ddot) * t81494;
        tau[4] = L * m
            * (sin_phi_y * (cos_phi_x * t33415 + t55081 * t81494 - sin_phi_x * y0_ddot)
                + phi_y_ddot * L - cos_phi_y * x0_ddot);
        tau
    }

    fn inverse_dynamics_derivatives<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 5>,
        qd: &SVector<Real, 5>,
        qdd: &SVector<Real, 5>,
    ) -> ::crane_models::runtime::StateJacobians<Real, 5> {
        let phi_x = q[3];
        let phi_y = q[4];
        let phi_x_dot = qd[3];
        let phi_y_dot = qd[4];
        let x0_ddot = qdd[0];
        let y0_ddot = qdd[1];
        let z0_ddot = qdd[2];
        let phi_x_ddot = qdd[3];
        let phi_y_ddot = qdd[4];
        let L = params.L;
        let g = params.g;
        let p38990 = params.p38990;
        let p99718 = params.p99718;
        let p62710 = params.p62710;
        let t94777 = phi_y_dot * phi_y_dot;
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let t50886 = sin_phi_y * phi_y_ddot;
        let t42488 = phi_y_dot * sin_phi_y;
        let t40265 = phi_x_dot * lit::<Real>(2.0) * t42488 - cos_phi_y * phi_x_ddot;
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let t55081 = phi_x_dot * phi_x_dot;
        let t4057 = t94777 + t55081;
        let t39084 = t50886 + cos_phi_y * t4057;
        let t26494 = cos_phi_y * lit::<Real>(2.0);
        let t41110 = phi_y_dot * phi_x_dot;
        let t16138 = t26494 * t41110 + sin_phi_y * phi_x_ddot;
        let t9756 = sin_phi_y * t4057 - cos_phi_y * phi_y_ddot;
        let t33415 = g + z0_ddot;
        let t7263 = cos_phi_x * t33415;
        let t93149 = sin_phi_x * y0_ddot;
        let t91456 = sin_phi_x * t33415;
        let t53886 = t26494 * L;
        let t15144 = cos_phi_x * y0_ddot;
        let t56794 = cos_phi_y * phi_x_dot;
        let t43019 = sin_phi_y * phi_x_dot;
        let t96213 = phi_y_dot * cos_phi_y;
        let t97220 = t26494 * p99718;
        let t58982 = t43019 * t97220;
        let mut dtau_dq = zeros::<Real, 5, 5>();
        dtau_dq[(0, 4)] = (t94777 * cos_phi_y + t50886) * p38990;
        dtau_dq[(1, 3)] = p38990 * (t40265 * sin_phi_x - t39084 * cos_phi_x);
        dtau_dq[(1, 4)] = -p38990 * (cos_phi_x * t16138 - sin_phi_x * t9756);
        dtau_dq[(2, 3)] = -p38990 * (sin_phi_x * t39084 + t40265 * cos_phi_x);
        dtau_dq[(2, 4)] = -p38990 * (cos_phi_x * t9756 + sin_phi_x * t16138);
        dtau_dq[(3, 3)] = cos_phi_y * p38990 * (t7263 - t93149);
        dtau_dq[(3, 4)] = p38990
            * (lit::<Real>(2.0) * t41110 * L
                * (lit::<Real>(1.0) - lit::<Real>(2.0) * cos_phi_y * cos_phi_y)
                - sin_phi_y * (t91456 + phi_x_ddot * t53886 + t15144));
        dtau_dq[(4, 3)] = -sin_phi_y * p38990 * (t91456 + t15144);
        dtau_dq[(4, 4)] = -p38990
            * (t55081 * L - cos_phi_y * (t7263 + t55081 * t53886 - t93149)
                - sin_phi_y * x0_ddot);
        let mut dtau_dqd = zeros::<Real, 5, 5>();
        dtau_dqd[(0, 4)] = t42488 * p62710;
        dtau_dqd[(1, 3)] = -p62710 * (sin_phi_x * t56794 + t42488 * cos_phi_x);
        dtau_dqd[(1, 4)] = -p62710 * (cos_phi_x * t43019 + sin_phi_x * t96213);
        dtau_dqd[(2, 3)] = p62710 * (cos_phi_x * t56794 - t42488 * sin_phi_x);
        dtau_dqd[(2, 4)] = -p62710 * (sin_phi_x * t43019 - cos_phi_x * t96213);
        dtau_dqd[(3, 3)] = -t42488 * t97220;
        dtau_dqd[(3, 4)] = -t58982;
        dtau_dqd[(4, 3)] = t58982;
        ::crane_models::runtime::StateJacobians {
            by_coordinates: dtau_dq,
            by_velocities: dtau_dqd,
        }
    }

    fn input_matrix<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 5>,
    ) -> DMatrix<Real> {
        let mut input = DMatrix::<Real>::zeros(5, 3);
        input[(0, 0)] = lit::<Real>(1.0);
        input[(1, 1)] = lit::<Real>(1.0);
        input[(2, 2)] = lit::<Real>(1.0);
        input
    }

    fn generalized_forces<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 5>,
        _qd: &SVector<Real, 5>,
        u: &[Real],
    ) -> Result<SVector<Real, 5>, ModelError> {
        if u.len() != 3 {
            return Err(ModelError::WrongLength {
                what: "u",
                expected: 3,
                found: u.len(),
            });
        }
        let mut forces = zeros::<Real, 5, 1>();
        forces[0] = u[0];
        forces[1] = u[1];
        forces[2] = u[2];
        Ok(forces)
    }

    fn generalized_forces_derivatives<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 5>,
        _qd: &SVector<Real, 5>,
        u: &[Real],
    ) -> Result<::crane_models::runtime::StateJacobians<Real, 5>, ModelError> {
        if u.len() != 3 {
            return Err(ModelError::WrongLength {
                what: "u",
                expected: 3,
                found: u.len(),
            });
        }
        let dforces_dq = zeros::<Real, 5, 5>();
        let dforces_dqd = zeros::<Real, 5, 5>();
        Ok(::crane_models::runtime::StateJacobians {
            by_coordinates: dforces_dq,
            by_velocities: dforces_dqd,
        })
    }

    fn dissipation<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 5>,
        _qd: &SVector<Real, 5>,
    ) -> Real {
        lit::<Real>(0.0)
    }

    fn damping_matrix<Real: SimdRealField + Copy>(
        _params: &Params<Real>,
        _q: &SVector<Real, 5>,
    ) -> SMatrix<Real, 5, 5> {
        let damping = zeros::<Real, 5, 5>();
        damping
    }

    fn forward_dynamics_derivatives<Real: RealField + SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 5>,
        qd: &SVector<Real, 5>,
        tau: &SVector<Real, 5>,
    ) -> Result<ForwardDynamicsDerivatives<Real, 5>, ModelError> {
        let phi_x = q[3];
        let phi_y = q[4];
        let phi_x_dot = qd[3];
        let phi_y_dot = qd[4];
        let L = params.L;
        let g = params.g;
        let p54146 = params.p54146;
        let p38990 = params.p38990;
        let p99718 = params.p99718;
        let p37820 = params.p37820;
        let p62710 = params.p62710;
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let t67654 = cos_phi_y * cos_phi_x;
        let t47850 = p38990 * sin_phi_y;
        let t12607 = cos_phi_y * sin_phi_x;
        let t95865 = cos_phi_y * cos_phi_y;
        let t94777 = phi_y_dot * phi_y_dot;
        let t15733 = t12607 * phi_x_dot;
        let t64136 = sin_phi_y * phi_y_dot;
        let t99131 = lit::<Real>(2.0) * t64136;
        let t69873 = t67654 * phi_x_dot;
        let t26494 = cos_phi_y * lit::<Real>(2.0);
        let t75970 = p99718 * t26494;
        let t55081 = phi_x_dot * phi_x_dot;
        let t4057 = t94777 + t55081;
        let t41110 = phi_y_dot * phi_x_dot;
        let t53886 = t26494 * L;
        let t43019 = sin_phi_y * phi_x_dot;
        let t79912 = t75970 * t43019;
        let mut mass = zeros::<Real, 5, 5>();
        mass[(0, 0)] = p54146;
        mass[(0, 4)] = -cos_phi_y * p38990;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(1, 1)] = p54146;
        mass[(1, 3)] = p38990 * t67654;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = -sin_phi_x * t47850;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(2, 2)] = p54146;
        mass[(2, 3)] = p38990 * t12607;
        mass[(3, 2)] = mass[(2, 3)];
        mass[(2, 4)] = cos_phi_x * t47850;
        mass[(4, 2)] = mass[(2, 4)];
        mass[(3, 3)] = t95865 * p99718;
        mass[(4, 4)] = p99718;
        let mut coriolis_force = zeros::<Real, 5, 1>();
        coriolis_force[0] = t47850 * t94777;
        coriolis_force[1] = -p38990
            * (phi_x_dot * (t15733 + cos_phi_x * t99131) + t12607 * t94777);
        coriolis_force[2] = p38990
            * (phi_x_dot * (t69873 - sin_phi_x * t99131) + t67654 * t94777);
        coriolis_force[3] = -phi_x_dot * t64136 * t75970;
        coriolis_force[4] = cos_phi_y * sin_phi_y * p99718 * t55081;
        let mut gravity = zeros::<Real, 5, 1>();
        gravity[2] = p37820;
        gravity[3] = p38990 * t12607 * g;
        gravity[4] = cos_phi_x * t47850 * g;
        let (qdd, mass_factor) = ::crane_models::runtime::solve_accelerations(
            &mass,
            &coriolis_force,
            &gravity,
            tau,
            &Self::CHOLESKY_PATTERN,
        )?;
        let x0_ddot = qdd[0];
        let y0_ddot = qdd[1];
        let z0_ddot = qdd[2];
        let phi_x_ddot = qdd[3];
        let phi_y_ddot = qdd[4];
        let t50886 = sin_phi_y * phi_y_ddot;
        let t63810 = phi_x_dot * t99131 - cos_phi_y * phi_x_ddot;
        let t39084 = t50886 + cos_phi_y * t4057;
        let t16138 = t26494 * t41110 + sin_phi_y * phi_x_ddot;
        let t9756 = sin_phi_y * t4057 - cos_phi_y * phi_y_ddot;
        let t33415 = g + z0_ddot;
        let t7263 = cos_phi_x * t33415;
        let t93149 = sin_phi_x * y0_ddot;
        let t91456 = sin_phi_x * t33415;
        let t15144 = cos_phi_x * y0_ddot;
        let mut dtau_dq = zeros::<Real, 5, 5>();
        dtau_dq[(0, 4)] = p38990 * (cos_phi_y * t94777 + t50886);
        dtau_dq[(1, 3)] = p38990 * (sin_phi_x * t63810 - cos_phi_x * t39084);
        dtau_dq[(1, 4)] = -p38990 * (cos_phi_x * t16138 - sin_phi_x * t9756);
        dtau_dq[(2, 3)] = -p38990 * (sin_phi_x * t39084 + cos_phi_x * t63810);
        dtau_dq[(2, 4)] = -p38990 * (cos_phi_x * t9756 + sin_phi_x * t16138);
        dtau_dq[(3, 3)] = cos_phi_y * p38990 * (t7263 - t93149);
        dtau_dq[(3, 4)] = p38990
            * (lit::<Real>(2.0) * t41110 * L
                * (lit::<Real>(1.0) - t95865 * lit::<Real>(2.0))
                - sin_phi_y * (t91456 + phi_x_ddot * t53886 + t15144));
        dtau_dq[(4, 3)] = -t47850 * (t91456 + t15144);
        dtau_dq[(4, 4)] = -p38990
            * (t55081 * L - cos_phi_y * (t7263 + t55081 * t53886 - t93149)
                - sin_phi_y * x0_ddot);
        let mut dtau_dqd = zeros::<Real, 5, 5>();
        dtau_dqd[(0, 4)] = t64136 * p62710;
        dtau_dqd[(1, 3)] = -p62710 * (t15733 + cos_phi_x * t64136);
        dtau_dqd[(1, 4)] = -p62710 * (cos_phi_x * t43019 + t12607 * phi_y_dot);
        dtau_dqd[(2, 3)] = p62710 * (t69873 - sin_phi_x * t64136);
        dtau_dqd[(2, 4)] = -p62710 * (sin_phi_x * t43019 - t67654 * phi_y_dot);
        dtau_dqd[(3, 3)] = -t64136 * t75970;
        dtau_dqd[(3, 4)] = -t79912;
        dtau_dqd[(4, 3)] = t79912;
        ForwardDynamicsDerivatives::from_inverse_dynamics_derivatives(
            qdd,
            mass_factor,
            &dtau_dq,
            &dtau_dqd,
        )
    }

    fn visual_positions<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 5>,
    ) -> DMatrix<Real> {
        let x0 = q[0];
        let y0 = q[1];
        let z0 = q[2];
        let phi_x = q[3];
        let phi_y = q[4];
        let L = params.L;
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let t23786 = L * cos_phi_y;
        let mut points = DMatrix::<Real>::zeros(3, 2);
        points[(0, 0)] = x0;
        points[(1, 0)] = y0;
        points[(2, 0)] = z0;
        points[(0, 1)] = x0 - L * sin_phi_y;
        points[(1, 1)] = y0 + sin_phi_x * t23786;
        points[(2, 1)] = z0 - t23786 * cos_phi_x;
        points
    }
}
