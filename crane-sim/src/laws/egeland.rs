//! Egeland, Crane-Load Dynamics and Control (working note, 2018): the sway-damping laws of
//! sections 2.4–2.6, 3.3 and 3.5, and the PD law of section 4.
//!
//! The note prescribes the acceleration of the suspension point; the models' inputs are forces.
//! A law here computes the demanded actuated accelerations a_d and realises them exactly through
//! the model (collocated partial feedback linearisation, with the parameters the law believes):
//! q̈_p = M_pp⁻¹(−h_p − M_pa a_d), u = M_aa a_d + M_ap q̈_p + h_a, h = C q̇ + G. Actuated
//! coordinates the note does not move (the rope length, z0) get a_d = 0.

use crate::controller::{Controller, Design, Gains, Law, LyapunovClaim, Models, coordinate_index};
use crane_models::runtime::MassCoriolisForceGravity;
use crane_models::{LagrangianModel, ModelVisitor};
use nalgebra::{DMatrix, DVector, SVector};

const PLANAR: Models = Models::Only(&["pendulum_moving_attachment", "pendulum_varying_rope"]);
const SPHERICAL: Models = Models::Only(&["spherical_pendulum_moving_attachment"]);

/// The note's laws.
pub const LAWS: &[Law] = &[
    Law {
        name: "egeland_damping",
        models: PLANAR,
        gains: Gains::Named(&["zeta"]),
        source: "Egeland, Crane-Load Dynamics and Control (working note, 2018), section 2.4, eq. (20); V of (44), (47)",
        doc: "ẍ0 = −2 L ζ ω0 θ̇: the sway is damped with ratio ζ (the cart is not stopped)",
        lyapunov: LyapunovClaim::NonIncreasing,
        build: |d| build(d, Kind::Damping),
    },
    Law {
        name: "egeland_velocity_damping",
        models: PLANAR,
        gains: Gains::Named(&["zeta", "T_v"]),
        source: "Egeland, Crane-Load Dynamics and Control (working note, 2018), section 2.4 after eq. (23), section 2.6 eq. (39)",
        doc: "ẋ0 commanded to −2 L ζ ω0 θ through a velocity loop of time constant T_v",
        lyapunov: LyapunovClaim::None,
        build: |d| build(d, Kind::VelocityDamping),
    },
    Law {
        name: "egeland_outer_loop",
        models: PLANAR,
        gains: Gains::Named(&["zeta", "k_p", "k_d"]),
        source: "Egeland, Crane-Load Dynamics and Control (working note, 2018), section 2.5, eqs. (28), (29), (38)",
        doc: "ẍ0 = −2 L ζ ω0 θ̇ + k_p (x_d − x0) − k_d ẋ0: sway damping inside a position loop",
        lyapunov: LyapunovClaim::None,
        build: |d| build(d, Kind::OuterLoop),
    },
    Law {
        name: "egeland_spherical_damping",
        models: SPHERICAL,
        gains: Gains::Named(&["zeta"]),
        source: "Egeland, Crane-Load Dynamics and Control (working note, 2018), section 3.3, eqs. (116)-(117); V of (122), (134)",
        doc: "ÿ0 = 2 ζ ω0 L φ̇x, ẍ0 = −2 ζ ω0 L φ̇y − ÿ0 sin φx sin φy / cos φy, z̈0 = 0",
        lyapunov: LyapunovClaim::NonIncreasing,
        build: |d| build(d, Kind::SphericalDamping),
    },
    Law {
        name: "egeland_spherical_pd",
        models: SPHERICAL,
        gains: Gains::Named(&["k_p", "k_d"]),
        source: "Egeland, Crane-Load Dynamics and Control (working note, 2018), section 3.5, eqs. (135)-(136)",
        doc: "ÿ0 = L (k_d φ̇x + k_p φx), ẍ0 = −L (k_d φ̇y + k_p φy) − ÿ0 sin φx sin φy / cos φy, z̈0 = 0",
        lyapunov: LyapunovClaim::None,
        build: |d| build(d, Kind::SphericalPd),
    },
    Law {
        name: "egeland_pd",
        models: Models::Only(&[
            "pendulum_moving_attachment",
            "pendulum_varying_rope",
            "spherical_pendulum_moving_attachment",
        ]),
        gains: Gains::Named(&["k_p", "k_d"]),
        source: "Egeland, Crane-Load Dynamics and Control (working note, 2018), section 4, eqs. (142)-(144)",
        doc: "u_i = G_i(q) − k_p (q_i − q_i*) − k_d q̇_i on every actuated coordinate (the weight compensated)",
        lyapunov: LyapunovClaim::None,
        build: |d| build(d, Kind::Pd),
    },
];

#[derive(Clone, Copy, PartialEq)]
enum Kind {
    Damping,
    VelocityDamping,
    OuterLoop,
    SphericalDamping,
    SphericalPd,
    Pd,
}

/// The coordinates and believed constants a law reads, resolved once.
#[derive(Clone)]
struct Plan {
    kind: Kind,
    gains: Vec<f64>,
    target: Vec<f64>,
    /// x0 and, on the planar models, θ; on the spherical model y0, φx, φy too.
    x0: usize,
    angle: usize,
    y0: usize,
    phi_y: usize,
    /// The rope length: a parameter, or the coordinate L of the varying-rope model.
    rope: Rope,
    mass: f64,
    gravity: f64,
}

#[derive(Clone, Copy)]
enum Rope {
    Parameter(f64),
    Coordinate(usize),
}

fn build(design: &Design, kind: Kind) -> Result<Box<dyn Controller>, String> {
    design.require_model_inputs()?;
    let model = design.model;
    let has = |name: &str| model.coordinates().iter().any(|c| c.name == name);
    let index = |name: &str| coordinate_index(model, name, design.law.name);
    let spherical = has("phi_x");
    let rope = if has("L") {
        Rope::Coordinate(index("L"))
    } else {
        Rope::Parameter(design.param("L"))
    };
    let plan = Plan {
        kind,
        gains: design.gains.to_vec(),
        target: design.target.to_vec(),
        x0: index("x0"),
        angle: if spherical {
            index("phi_x")
        } else {
            index("theta")
        },
        y0: if spherical { index("y0") } else { 0 },
        phi_y: if spherical { index("phi_y") } else { 0 },
        rope,
        mass: design.param("m"),
        gravity: design.param("g"),
    };
    crane_models::generated::visit(
        model.id(),
        Builder {
            plan,
            params: design.params,
        },
    )
    .ok_or_else(|| format!("no model `{}`", model.id()))?
}

struct Builder<'a> {
    plan: Plan,
    params: &'a [f64],
}

impl ModelVisitor for Builder<'_> {
    type Output = Result<Box<dyn Controller>, String>;
    fn visit<M: LagrangianModel<N> + 'static, const N: usize>(self) -> Self::Output {
        let params = M::params_from_slice(self.params).ok_or("wrong number of parameters")?;
        let actuated: Vec<usize> = (0..N).filter(|&i| M::COORDINATES[i].actuated).collect();
        let passive: Vec<usize> = (0..N).filter(|&i| !M::COORDINATES[i].actuated).collect();
        Ok(Box::new(Acceleration::<M, N> {
            plan: self.plan,
            params,
            actuated,
            passive,
        }))
    }
}

struct Acceleration<M: LagrangianModel<N>, const N: usize> {
    plan: Plan,
    params: M::Params<f64>,
    actuated: Vec<usize>,
    passive: Vec<usize>,
}

impl<M: LagrangianModel<N>, const N: usize> Acceleration<M, N> {
    fn rope(&self, q: &[f64]) -> f64 {
        match self.plan.rope {
            Rope::Parameter(l) => l,
            Rope::Coordinate(i) => q[i],
        }
    }

    /// The demanded acceleration of each coordinate the law moves (0 for the others).
    fn demanded(&self, q: &[f64], qd: &[f64]) -> SVector<f64, N> {
        let p = &self.plan;
        let l = self.rope(q);
        let omega = (p.gravity / l).sqrt();
        let gain = |i: usize| p.gains[i];
        let mut a = SVector::<f64, N>::zeros();
        let (theta, theta_dot) = (q[p.angle], qd[p.angle]);
        match p.kind {
            Kind::Damping => a[p.x0] = -2.0 * l * gain(0) * omega * theta_dot,
            Kind::VelocityDamping => {
                let commanded = -2.0 * l * gain(0) * omega * theta;
                a[p.x0] = (commanded - qd[p.x0]) / gain(1);
            }
            Kind::OuterLoop => {
                let position = gain(1) * (p.target[p.x0] - q[p.x0]) - gain(2) * qd[p.x0];
                a[p.x0] = -2.0 * l * gain(0) * omega * theta_dot + position;
            }
            Kind::SphericalDamping | Kind::SphericalPd => {
                let (phi_x, phi_y) = (q[p.angle], q[p.phi_y]);
                let (rate_x, rate_y) = (qd[p.angle], qd[p.phi_y]);
                let (ay, ax) = if p.kind == Kind::SphericalDamping {
                    (
                        2.0 * gain(0) * omega * l * rate_x,
                        -2.0 * gain(0) * omega * l * rate_y,
                    )
                } else {
                    (
                        l * (gain(1) * rate_x + gain(0) * phi_x),
                        -l * (gain(1) * rate_y + gain(0) * phi_y),
                    )
                };
                a[p.y0] = ay;
                a[p.x0] = ax - ay * phi_x.sin() * phi_y.sin() / phi_y.cos();
            }
            Kind::Pd => {}
        }
        a
    }
}

impl<M: LagrangianModel<N>, const N: usize> Controller for Acceleration<M, N> {
    fn inputs(&mut self, _t: f64, q: &[f64], qd: &[f64], u: &mut [f64]) {
        let (qv, qdv) = (
            SVector::<f64, N>::from_column_slice(q),
            SVector::<f64, N>::from_column_slice(qd),
        );
        if self.plan.kind == Kind::Pd {
            let gravity = M::gravity_vector(&self.params, &qv);
            let (k_p, k_d) = (self.plan.gains[0], self.plan.gains[1]);
            for (slot, &i) in u.iter_mut().zip(&self.actuated) {
                *slot = gravity[i] - k_p * (q[i] - self.plan.target[i]) - k_d * qd[i];
            }
            return;
        }
        let MassCoriolisForceGravity {
            mass_matrix: m,
            coriolis_force: coriolis,
            gravity_vector: gravity,
        } = M::mass_coriolis_force_gravity(&self.params, &qv, &qdv);
        let h = coriolis + gravity;
        let a_d = self.demanded(q, qd);
        let (act, pas) = (&self.actuated, &self.passive);
        let block = |rows: &[usize], cols: &[usize]| {
            DMatrix::from_fn(rows.len(), cols.len(), |r, c| m[(rows[r], cols[c])])
        };
        let demanded = DVector::from_iterator(act.len(), act.iter().map(|&i| a_d[i]));
        let h_p = DVector::from_iterator(pas.len(), pas.iter().map(|&i| h[i]));
        let rhs = -h_p - block(pas, act) * &demanded;
        let Some(passive) = block(pas, pas).cholesky().map(|c| c.solve(&rhs)) else {
            u.fill(f64::NAN);
            return;
        };
        let force = block(act, act) * demanded + block(act, pas) * passive;
        for ((slot, &i), f) in u.iter_mut().zip(act).zip(force.iter()) {
            *slot = f + h[i];
        }
    }

    /// The note's pendulum energy: (44) ½ m L² θ̇² + m g L (1 − cos θ) for the planar laws,
    /// (122) ½ m L² (φ̇x² cos² φy + φ̇y²) + m g L (1 − cos φx cos φy) for the spherical one.
    fn lyapunov(&self, q: &[f64], qd: &[f64]) -> Option<f64> {
        let p = &self.plan;
        let (m, g, l) = (p.mass, p.gravity, self.rope(q));
        match p.kind {
            Kind::Damping => {
                let theta = q[p.angle];
                Some(0.5 * m * l * l * qd[p.angle].powi(2) + m * g * l * (1.0 - theta.cos()))
            }
            Kind::SphericalDamping => {
                let (phi_x, phi_y) = (q[p.angle], q[p.phi_y]);
                let kinetic = (qd[p.angle] * phi_y.cos()).powi(2) + qd[p.phi_y].powi(2);
                Some(0.5 * m * l * l * kinetic + m * g * l * (1.0 - phi_x.cos() * phi_y.cos()))
            }
            _ => None,
        }
    }
}
