//! Ambrosino & Garone, Modelling and control of a knuckle boom crane (2021): the energy-based
//! PD law with gravity compensation (22)-(25) and the LQR of the comparison analysis, for
//! `knuckle_boom_crane`.

use super::generic::Regulator;
use crate::controller::{Controller, Design, Gains, Law, LyapunovClaim, Models};
use crate::riccati::lqr;
use crane_models::LagrangianModel;
use crane_models::generated::knuckle_boom_crane::{KnuckleBoomCrane, ParameterValues, Params};
use nalgebra::{DMatrix, DVector, SVector};

const STATES: [&str; 12] = [
    "alpha",
    "beta",
    "gamma",
    "d",
    "theta1",
    "theta2",
    "alpha_dot",
    "beta_dot",
    "gamma_dot",
    "d_dot",
    "theta1_dot",
    "theta2_dot",
];

/// The paper's laws.
pub const LAWS: &[Law] = &[
    Law {
        name: "ambrosino_garone_energy",
        models: Models::Only(&["knuckle_boom_crane"]),
        gains: Gains::Named(&[
            "k_palpha", "k_pbeta", "k_pgamma", "k_pd", "k_dalpha", "k_dbeta", "k_dgamma", "k_dd",
        ]),
        source: "Ambrosino, Garone: Modelling and control of a knuckle boom crane (2021), eqs. (19)-(26)",
        doc: "PD on α, β, γ, d with the boom's, jib's and payload's weight compensated: V of (19) falls as −Σ k_d q̇²",
        lyapunov: LyapunovClaim::NonIncreasing,
        build: energy,
    },
    Law {
        name: "ambrosino_garone_lqr",
        models: Models::Only(&["knuckle_boom_crane"]),
        gains: Gains::Named(&[
            "q_alpha",
            "q_beta",
            "q_gamma",
            "q_d",
            "q_theta1",
            "q_theta2",
            "q_alpha_dot",
            "q_beta_dot",
            "q_gamma_dot",
            "q_d_dot",
            "q_theta1_dot",
            "q_theta2_dot",
            "r_alpha",
            "r_beta",
            "r_gamma",
            "r_d",
        ]),
        source: "Ambrosino, Garone: Modelling and control of a knuckle boom crane (2021), section 5, comparison analysis",
        doc: "u = u_eq − K (x − x_d), K the LQR gain for Q, R on the linearisation at the target (x = [q; q̇])",
        lyapunov: LyapunovClaim::None,
        build: regulator,
    },
];

struct Energy {
    params: Params<f64>,
    target: [f64; 4],
    k_p: [f64; 4],
    k_d: [f64; 4],
}

fn energy(design: &Design) -> Result<Box<dyn Controller>, String> {
    design.require_model_inputs()?;
    let params =
        KnuckleBoomCrane::params_from_slice(design.params).ok_or("wrong number of parameters")?;
    let names = ["alpha", "beta", "gamma", "d"];
    Ok(Box::new(Energy {
        params,
        target: std::array::from_fn(|i| design.target_of(names[i])),
        k_p: ["k_palpha", "k_pbeta", "k_pgamma", "k_pd"].map(|g| design.gain(g)),
        k_d: ["k_dalpha", "k_dbeta", "k_dgamma", "k_dd"].map(|g| design.gain(g)),
    }))
}

impl Controller for Energy {
    fn inputs(&mut self, _t: f64, q: &[f64], qd: &[f64], u: &mut [f64]) {
        let ParameterValues {
            m,
            m_B,
            m_J,
            l_B,
            l_J,
            g,
            ..
        } = *self.params.values();
        // (23)-(25): the weight of boom, jib and payload on β, γ, and the payload's on d
        let compensation = [
            0.0,
            g * l_B * q[1].cos() * (m + 0.5 * m_B + m_J),
            g * l_J * q[2].cos() * (m + 0.5 * m_J),
            -m * g,
        ];
        for i in 0..4 {
            u[i] = self.k_p[i] * (self.target[i] - q[i]) - self.k_d[i] * qd[i] + compensation[i];
        }
    }

    /// (19): V = T + m g d (1 − cos θ1 cos θ2) + ½ Σ k_p e².
    fn lyapunov(&self, q: &[f64], qd: &[f64]) -> Option<f64> {
        let p = &self.params;
        let qv = SVector::<f64, 6>::from_column_slice(q);
        let qdv = SVector::<f64, 6>::from_column_slice(qd);
        let kinetic = KnuckleBoomCrane::kinetic_energy(p, &qv, &qdv);
        let swing = p.m * p.g * q[3] * (1.0 - q[4].cos() * q[5].cos());
        let springs: f64 = (0..4)
            .map(|i| 0.5 * self.k_p[i] * (self.target[i] - q[i]).powi(2))
            .sum();
        Some(kinetic + swing + springs)
    }
}

fn regulator(design: &Design) -> Result<Box<dyn Controller>, String> {
    design.require_model_inputs()?;
    // the equilibrium: the target with the payload hanging straight (θ = 0) and at rest,
    // held by the actuated rows of G
    let mut q = design.target.to_vec();
    q[4] = 0.0;
    q[5] = 0.0;
    if design.target[4] != 0.0 || design.target[5] != 0.0 {
        return Err(
            "the payload hangs straight at an equilibrium: the targets of theta1, theta2 must be 0"
                .to_owned(),
        );
    }
    let model = design.model;
    let gravity = model
        .gravity_vector(design.params, &q)
        .map_err(|e| e.to_string())?;
    let holding = DVector::from_column_slice(&gravity[..4]);
    let linear = model
        .linearize(design.params, &q, &[0.0; 6], holding.as_slice())
        .map_err(|e| e.to_string())?;
    let weights = DMatrix::from_diagonal(&DVector::from_fn(12, |i, _| {
        design.gain(&format!("q_{}", STATES[i]))
    }));
    let costs = DMatrix::from_diagonal(&DVector::from_fn(4, |i, _| {
        design.gain(&format!("r_{}", ["alpha", "beta", "gamma", "d"][i]))
    }));
    let solution = lqr(&linear.a, &linear.b, &weights, &costs)?;
    Ok(Box::new(Regulator::new(&q, holding, solution.k)))
}
