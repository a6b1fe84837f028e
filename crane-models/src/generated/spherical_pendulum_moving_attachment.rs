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
    LagrangianModel, ModelError, ParameterInfo, zeros,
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
    /// `p0 = m0 + m`
    p0: Real,
    /// `p1 = m*L`
    p1: Real,
    /// `p2 = L^2`
    p2: Real,
    /// `p3 = m*L^2`
    p3: Real,
    /// `p4 = (m0 + m)*g`
    p4: Real,
    /// `p5 = L*m*g`
    p5: Real,
    /// `p6 = m*L*g`
    p6: Real,
    /// `p7 = 2*m*L`
    p7: Real,
}

impl<Real: SimdRealField + Copy> Params<Real> {
    /// The parameters from their values, with everything computed from them alone.
    pub fn new(values: ParameterValues<Real>) -> Self {
        let m0 = values.m0;
        let m = values.m;
        let L = values.L;
        let g = values.g;
        let t0 = m0 + m;
        let t1 = m * L;
        let t2 = L * L;
        Params {
            values,
            p0: t0,
            p1: t1,
            p2: t2,
            p3: m * t2,
            p4: t0 * g,
            p5: L * m * g,
            p6: t1 * g,
            p7: t1 * lit::<Real>(2.0),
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
        let p0 = params.p0;
        let p1 = params.p1;
        let p2 = params.p2;
        let p3 = params.p3;
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let t0 = cos_phi_y * p1;
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let t1 = p1 * sin_phi_y;
        let mut mass = zeros::<Real, 5, 5>();
        mass[(0, 0)] = p0;
        mass[(0, 4)] = -t0;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(1, 1)] = p0;
        mass[(1, 3)] = t0 * cos_phi_x;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = -sin_phi_x * t1;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(2, 2)] = p0;
        mass[(2, 3)] = t0 * sin_phi_x;
        mass[(3, 2)] = mass[(2, 3)];
        mass[(2, 4)] = cos_phi_x * t1;
        mass[(4, 2)] = mass[(2, 4)];
        mass[(3, 3)] = m * p2 * cos_phi_y * cos_phi_y;
        mass[(4, 4)] = p3;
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
        let p1 = params.p1;
        let p2 = params.p2;
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let t0 = sin_phi_y * p1;
        let t1 = p1 * cos_phi_y;
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let t2 = sin_phi_x * phi_x_dot;
        let t3 = phi_y_dot * cos_phi_x;
        let t4 = phi_x_dot * cos_phi_x;
        let t5 = phi_y_dot * sin_phi_x;
        let t6 = sin_phi_y * m * cos_phi_y * p2;
        let t7 = phi_x_dot * t6;
        let mut coriolis = zeros::<Real, 5, 5>();
        coriolis[(0, 4)] = phi_y_dot * t0;
        coriolis[(1, 3)] = -(t1 * t2 + t0 * t3);
        coriolis[(1, 4)] = -(t0 * t4 + t1 * t5);
        coriolis[(2, 3)] = t1 * t4 - t0 * t5;
        coriolis[(2, 4)] = t1 * t3 - t0 * t2;
        coriolis[(3, 3)] = -phi_y_dot * t6;
        coriolis[(3, 4)] = -t7;
        coriolis[(4, 3)] = t7;
        coriolis
    }

    fn gravity_vector<Real: SimdRealField + Copy>(
        params: &Params<Real>,
        q: &SVector<Real, 5>,
    ) -> SVector<Real, 5> {
        let phi_x = q[3];
        let phi_y = q[4];
        let p4 = params.p4;
        let p5 = params.p5;
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let mut gravity = zeros::<Real, 5, 1>();
        gravity[2] = p4;
        gravity[3] = sin_phi_x * cos_phi_y * p5;
        gravity[4] = p5 * cos_phi_x * sin_phi_y;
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
        let p1 = params.p1;
        let p2 = params.p2;
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let t0 = phi_y_dot * sin_phi_y;
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let t1 = phi_x_dot * cos_phi_y;
        let t2 = sin_phi_y * phi_x_dot;
        let t3 = phi_y_dot * cos_phi_y;
        let mut mass_dot = zeros::<Real, 5, 5>();
        mass_dot[(0, 4)] = p1 * t0;
        mass_dot[(4, 0)] = mass_dot[(0, 4)];
        mass_dot[(1, 3)] = -p1 * (sin_phi_x * t1 + t0 * cos_phi_x);
        mass_dot[(3, 1)] = mass_dot[(1, 3)];
        mass_dot[(1, 4)] = -p1 * (cos_phi_x * t2 + sin_phi_x * t3);
        mass_dot[(4, 1)] = mass_dot[(1, 4)];
        mass_dot[(2, 3)] = p1 * (t1 * cos_phi_x - t0 * sin_phi_x);
        mass_dot[(3, 2)] = mass_dot[(2, 3)];
        mass_dot[(2, 4)] = -p1 * (sin_phi_x * t2 - cos_phi_x * t3);
        mass_dot[(4, 2)] = mass_dot[(2, 4)];
        mass_dot[(3, 3)] = -t0 * cos_phi_y * m * p2 * lit::<Real>(2.0);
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
        let p0 = params.p0;
        let p1 = params.p1;
        let p3 = params.p3;
        let p4 = params.p4;
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let t0 = cos_phi_y * p1;
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let t1 = t0 * cos_phi_x;
        let t2 = p1 * sin_phi_y;
        let t3 = sin_phi_x * t2;
        let t4 = t0 * sin_phi_x;
        let t5 = cos_phi_x * t2;
        let t6 = p3 * cos_phi_y * sin_phi_y;
        let t7 = phi_x_dot * t6;
        let mut mass = zeros::<Real, 5, 5>();
        mass[(0, 0)] = p0;
        mass[(0, 4)] = -t0;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(1, 1)] = p0;
        mass[(1, 3)] = t1;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = -t3;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(2, 2)] = p0;
        mass[(2, 3)] = t4;
        mass[(3, 2)] = mass[(2, 3)];
        mass[(2, 4)] = t5;
        mass[(4, 2)] = mass[(2, 4)];
        mass[(3, 3)] = cos_phi_y * cos_phi_y * p3;
        mass[(4, 4)] = p3;
        let mut coriolis = zeros::<Real, 5, 5>();
        coriolis[(0, 4)] = t2 * phi_y_dot;
        coriolis[(1, 3)] = -(t4 * phi_x_dot + t5 * phi_y_dot);
        coriolis[(1, 4)] = -(t5 * phi_x_dot + t4 * phi_y_dot);
        coriolis[(2, 3)] = t1 * phi_x_dot - t3 * phi_y_dot;
        coriolis[(2, 4)] = t1 * phi_y_dot - t3 * phi_x_dot;
        coriolis[(3, 3)] = -phi_y_dot * t6;
        coriolis[(3, 4)] = -t7;
        coriolis[(4, 3)] = t7;
        let mut gravity = zeros::<Real, 5, 1>();
        gravity[2] = p4;
        gravity[3] = t4 * g;
        gravity[4] = t5 * g;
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
        let p0 = params.p0;
        let p1 = params.p1;
        let p3 = params.p3;
        let p4 = params.p4;
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let t0 = p1 * cos_phi_x;
        let t1 = p1 * sin_phi_x;
        let t2 = p1 * phi_y_dot;
        let t3 = phi_y_dot * t2;
        let t4 = cos_phi_y * phi_x_dot;
        let t5 = phi_x_dot * t4;
        let t6 = sin_phi_y * phi_x_dot;
        let t7 = t6 * t2 * lit::<Real>(2.0);
        let t8 = cos_phi_y * t3;
        let t9 = p3 * t4;
        let mut mass = zeros::<Real, 5, 5>();
        mass[(0, 0)] = p0;
        mass[(0, 4)] = -cos_phi_y * p1;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(1, 1)] = p0;
        mass[(1, 3)] = cos_phi_y * t0;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = -sin_phi_y * t1;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(2, 2)] = p0;
        mass[(2, 3)] = cos_phi_y * t1;
        mass[(3, 2)] = mass[(2, 3)];
        mass[(2, 4)] = t0 * sin_phi_y;
        mass[(4, 2)] = mass[(2, 4)];
        mass[(3, 3)] = cos_phi_y * cos_phi_y * p3;
        mass[(4, 4)] = p3;
        let mut coriolis_force = zeros::<Real, 5, 1>();
        coriolis_force[0] = sin_phi_y * t3;
        coriolis_force[1] = -(t1 * t5 + cos_phi_x * t7 + sin_phi_x * t8);
        coriolis_force[2] = t0 * t5 + cos_phi_x * t8 - sin_phi_x * t7;
        coriolis_force[3] = -sin_phi_y * phi_y_dot * lit::<Real>(2.0) * t9;
        coriolis_force[4] = t6 * t9;
        let mut gravity = zeros::<Real, 5, 1>();
        gravity[2] = p4;
        gravity[3] = cos_phi_y * t1 * g;
        gravity[4] = t0 * sin_phi_y * g;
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
        let p6 = params.p6;
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let t0 = cos_phi_x * cos_phi_y * p6;
        let mut stiffness = zeros::<Real, 5, 5>();
        stiffness[(3, 3)] = t0;
        stiffness[(3, 4)] = -p6 * sin_phi_x * sin_phi_y;
        stiffness[(4, 3)] = stiffness[(3, 4)];
        stiffness[(4, 4)] = t0;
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
        let t0 = cos_phi_y * phi_x_dot;
        let t1 = z0_dot * z0_dot;
        let t2 = x0_dot * x0_dot + y0_dot * y0_dot;
        -((L
            * (phi_y_dot
                * ((y0_dot * sin_phi_x - z0_dot * cos_phi_x) * lit::<Real>(2.0)
                    * sin_phi_y + lit::<Real>(2.0) * x0_dot * cos_phi_y - L * phi_y_dot)
                - t0
                    * (y0_dot * cos_phi_x * lit::<Real>(2.0)
                        + sin_phi_x * z0_dot * lit::<Real>(2.0) + L * t0)) - t1 - t2) * m
            - (t1 + t2) * m0) * lit::<Real>(0.5)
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
        let t0 = phi_y_dot * phi_y_dot;
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let t1 = phi_x_dot * phi_x_dot;
        let t2 = cos_phi_y * (t0 + t1) + sin_phi_y * phi_y_ddot;
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let t3 = phi_y_dot * sin_phi_y * phi_x_dot * lit::<Real>(2.0)
            - cos_phi_y * phi_x_ddot;
        let t4 = g + z0_ddot;
        let t5 = cos_phi_y * L;
        let mut tau = zeros::<Real, 5, 1>();
        tau[0] = ((t0 * sin_phi_y - cos_phi_y * phi_y_ddot) * L + x0_ddot) * m
            + x0_ddot * m0;
        tau[1] = -(m * (L * (t2 * sin_phi_x + t3 * cos_phi_x) - y0_ddot) - m0 * y0_ddot);
        tau[2] = -(m * (L * (sin_phi_x * t3 - t2 * cos_phi_x) - g - z0_ddot) - m0 * t4);
        tau[3] = -m * (L * t3 - sin_phi_x * t4 - cos_phi_x * y0_ddot) * t5;
        tau[4] = L * m
            * (sin_phi_y * (cos_phi_x * t4 + t1 * t5 - sin_phi_x * y0_ddot)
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
        let p1 = params.p1;
        let p3 = params.p3;
        let p7 = params.p7;
        let t0 = phi_y_dot * phi_y_dot;
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let t1 = sin_phi_y * phi_y_ddot;
        let t2 = phi_y_dot * sin_phi_y;
        let t3 = phi_x_dot * lit::<Real>(2.0) * t2 - cos_phi_y * phi_x_ddot;
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let t4 = phi_x_dot * phi_x_dot;
        let t5 = t0 + t4;
        let t6 = t1 + cos_phi_y * t5;
        let t7 = cos_phi_y * lit::<Real>(2.0);
        let t8 = phi_y_dot * phi_x_dot;
        let t9 = t7 * t8 + sin_phi_y * phi_x_ddot;
        let t10 = sin_phi_y * t5 - cos_phi_y * phi_y_ddot;
        let t11 = g + z0_ddot;
        let t12 = cos_phi_x * t11;
        let t13 = sin_phi_x * y0_ddot;
        let t14 = sin_phi_x * t11;
        let t15 = t7 * L;
        let t16 = cos_phi_x * y0_ddot;
        let t17 = cos_phi_y * phi_x_dot;
        let t18 = sin_phi_y * phi_x_dot;
        let t19 = phi_y_dot * cos_phi_y;
        let t20 = t7 * p3;
        let t21 = t18 * t20;
        let mut dtau_dq = zeros::<Real, 5, 5>();
        dtau_dq[(0, 4)] = (t0 * cos_phi_y + t1) * p1;
        dtau_dq[(1, 3)] = p1 * (t3 * sin_phi_x - t6 * cos_phi_x);
        dtau_dq[(1, 4)] = -p1 * (cos_phi_x * t9 - sin_phi_x * t10);
        dtau_dq[(2, 3)] = -p1 * (sin_phi_x * t6 + t3 * cos_phi_x);
        dtau_dq[(2, 4)] = -p1 * (cos_phi_x * t10 + sin_phi_x * t9);
        dtau_dq[(3, 3)] = cos_phi_y * p1 * (t12 - t13);
        dtau_dq[(3, 4)] = p1
            * (lit::<Real>(2.0) * t8 * L
                * (lit::<Real>(1.0) - lit::<Real>(2.0) * cos_phi_y * cos_phi_y)
                - sin_phi_y * (t14 + phi_x_ddot * t15 + t16));
        dtau_dq[(4, 3)] = -sin_phi_y * p1 * (t14 + t16);
        dtau_dq[(4, 4)] = -p1
            * (t4 * L - cos_phi_y * (t12 + t4 * t15 - t13) - sin_phi_y * x0_ddot);
        let mut dtau_dqd = zeros::<Real, 5, 5>();
        dtau_dqd[(0, 4)] = t2 * p7;
        dtau_dqd[(1, 3)] = -p7 * (sin_phi_x * t17 + t2 * cos_phi_x);
        dtau_dqd[(1, 4)] = -p7 * (cos_phi_x * t18 + sin_phi_x * t19);
        dtau_dqd[(2, 3)] = p7 * (cos_phi_x * t17 - t2 * sin_phi_x);
        dtau_dqd[(2, 4)] = -p7 * (sin_phi_x * t18 - cos_phi_x * t19);
        dtau_dqd[(3, 3)] = -t2 * t20;
        dtau_dqd[(3, 4)] = -t21;
        dtau_dqd[(4, 3)] = t21;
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
        let p0 = params.p0;
        let p1 = params.p1;
        let p3 = params.p3;
        let p4 = params.p4;
        let p7 = params.p7;
        let (sin_phi_y, cos_phi_y) = phi_y.simd_sin_cos();
        let (sin_phi_x, cos_phi_x) = phi_x.simd_sin_cos();
        let t0 = cos_phi_y * cos_phi_x;
        let t1 = p1 * sin_phi_y;
        let t2 = cos_phi_y * sin_phi_x;
        let t3 = cos_phi_y * cos_phi_y;
        let t4 = phi_y_dot * phi_y_dot;
        let t5 = t2 * phi_x_dot;
        let t6 = sin_phi_y * phi_y_dot;
        let t7 = lit::<Real>(2.0) * t6;
        let t8 = t0 * phi_x_dot;
        let t9 = cos_phi_y * lit::<Real>(2.0);
        let t10 = p3 * t9;
        let t11 = phi_x_dot * phi_x_dot;
        let t12 = t4 + t11;
        let t13 = phi_y_dot * phi_x_dot;
        let t14 = t9 * L;
        let t15 = sin_phi_y * phi_x_dot;
        let t16 = t10 * t15;
        let mut mass = zeros::<Real, 5, 5>();
        mass[(0, 0)] = p0;
        mass[(0, 4)] = -cos_phi_y * p1;
        mass[(4, 0)] = mass[(0, 4)];
        mass[(1, 1)] = p0;
        mass[(1, 3)] = p1 * t0;
        mass[(3, 1)] = mass[(1, 3)];
        mass[(1, 4)] = -sin_phi_x * t1;
        mass[(4, 1)] = mass[(1, 4)];
        mass[(2, 2)] = p0;
        mass[(2, 3)] = p1 * t2;
        mass[(3, 2)] = mass[(2, 3)];
        mass[(2, 4)] = cos_phi_x * t1;
        mass[(4, 2)] = mass[(2, 4)];
        mass[(3, 3)] = t3 * p3;
        mass[(4, 4)] = p3;
        let mut coriolis_force = zeros::<Real, 5, 1>();
        coriolis_force[0] = t1 * t4;
        coriolis_force[1] = -p1 * (phi_x_dot * (t5 + cos_phi_x * t7) + t2 * t4);
        coriolis_force[2] = p1 * (phi_x_dot * (t8 - sin_phi_x * t7) + t0 * t4);
        coriolis_force[3] = -phi_x_dot * t6 * t10;
        coriolis_force[4] = cos_phi_y * sin_phi_y * p3 * t11;
        let mut gravity = zeros::<Real, 5, 1>();
        gravity[2] = p4;
        gravity[3] = p1 * t2 * g;
        gravity[4] = cos_phi_x * t1 * g;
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
        let t17 = sin_phi_y * phi_y_ddot;
        let t18 = phi_x_dot * t7 - cos_phi_y * phi_x_ddot;
        let t19 = t17 + cos_phi_y * t12;
        let t20 = t9 * t13 + sin_phi_y * phi_x_ddot;
        let t21 = sin_phi_y * t12 - cos_phi_y * phi_y_ddot;
        let t22 = g + z0_ddot;
        let t23 = cos_phi_x * t22;
        let t24 = sin_phi_x * y0_ddot;
        let t25 = sin_phi_x * t22;
        let t26 = cos_phi_x * y0_ddot;
        let mut dtau_dq = zeros::<Real, 5, 5>();
        dtau_dq[(0, 4)] = p1 * (cos_phi_y * t4 + t17);
        dtau_dq[(1, 3)] = p1 * (sin_phi_x * t18 - cos_phi_x * t19);
        dtau_dq[(1, 4)] = -p1 * (cos_phi_x * t20 - sin_phi_x * t21);
        dtau_dq[(2, 3)] = -p1 * (sin_phi_x * t19 + cos_phi_x * t18);
        dtau_dq[(2, 4)] = -p1 * (cos_phi_x * t21 + sin_phi_x * t20);
        dtau_dq[(3, 3)] = cos_phi_y * p1 * (t23 - t24);
        dtau_dq[(3, 4)] = p1
            * (lit::<Real>(2.0) * t13 * L * (lit::<Real>(1.0) - t3 * lit::<Real>(2.0))
                - sin_phi_y * (t25 + phi_x_ddot * t14 + t26));
        dtau_dq[(4, 3)] = -t1 * (t25 + t26);
        dtau_dq[(4, 4)] = -p1
            * (t11 * L - cos_phi_y * (t23 + t11 * t14 - t24) - sin_phi_y * x0_ddot);
        let mut dtau_dqd = zeros::<Real, 5, 5>();
        dtau_dqd[(0, 4)] = t6 * p7;
        dtau_dqd[(1, 3)] = -p7 * (t5 + cos_phi_x * t6);
        dtau_dqd[(1, 4)] = -p7 * (cos_phi_x * t15 + t2 * phi_y_dot);
        dtau_dqd[(2, 3)] = p7 * (t8 - sin_phi_x * t6);
        dtau_dqd[(2, 4)] = -p7 * (sin_phi_x * t15 - t0 * phi_y_dot);
        dtau_dqd[(3, 3)] = -t6 * t10;
        dtau_dqd[(3, 4)] = -t16;
        dtau_dqd[(4, 3)] = t16;
        ForwardDynamicsDerivatives::from_inverse_dynamics_derivatives(
            qdd,
            mass_factor,
            &dtau_dq,
            &dtau_dqd,
        )
    }
}
