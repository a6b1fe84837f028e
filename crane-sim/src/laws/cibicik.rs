//! Cibicik, Myhre & Egeland, Modeling and Control of a Bifilar Crane Payload, section III:
//! the energy-based PD law with gravity compensation (59) for `bifilar_crane_payload`.

use crate::controller::{Controller, Design, Gains, Law, LyapunovClaim, Models};
use crane_models::LagrangianModel;
use crane_models::generated::bifilar_crane_payload::{BifilarCranePayload, Params};
use nalgebra::SVector;

/// The paper's laws.
pub const LAWS: &[Law] = &[Law {
    name: "cibicik_energy",
    models: Models::Only(&["bifilar_crane_payload"]),
    gains: Gains::Named(&["k_P", "k_D"]),
    source: "Cibicik, Myhre, Egeland: Modeling and Control of a Bifilar Crane Payload, eqs. (45)-(59)",
    doc: "τ_a = −k_D q̇_a − k_P (q_a − q_a*) + G_a on x, y, z, α; G_a = [0, 0, g (m1 + m2), 0]",
    lyapunov: LyapunovClaim::NonIncreasing,
    build: energy,
}];

/// The actuated coordinates x, y, z, α are q[3..7].
const ACTUATED: std::ops::Range<usize> = 3..7;

struct Energy {
    params: Params<f64>,
    target: [f64; 4],
    k_p: f64,
    k_d: f64,
}

fn energy(design: &Design) -> Result<Box<dyn Controller>, String> {
    // gravity fixes the unactuated equilibrium at φ = ψ = ϑ = 0; the law cannot hold another
    for name in ["phi", "psi", "theta"] {
        if design.target_of(name) != 0.0 {
            return Err(format!(
                "the target of {name} must be 0: the law regulates the payload to its hanging equilibrium"
            ));
        }
    }
    design.require_model_inputs()?;
    let params = BifilarCranePayload::params_from_slice(design.params)
        .ok_or("wrong number of parameters")?;
    Ok(Box::new(Energy {
        params,
        target: std::array::from_fn(|i| design.target[ACTUATED.start + i]),
        k_p: design.gain("k_P"),
        k_d: design.gain("k_D"),
    }))
}

impl Controller for Energy {
    fn inputs(&mut self, _t: f64, q: &[f64], qd: &[f64], u: &mut [f64]) {
        let p = &self.params;
        // (45): the weight of cart and payload, carried by the z actuator
        let gravity = [0.0, 0.0, p.g * (p.m1 + p.m2), 0.0];
        for i in 0..4 {
            let k = ACTUATED.start + i;
            u[i] = -self.k_d * qd[k] - self.k_p * (q[k] - self.target[i]) + gravity[i];
        }
    }

    /// (46)/(48): V = T + k_P/2 |q_a − q_a*|² + m1 g (e3ᵀp_m + h0), the payload's height term
    /// being the model's V less the weight on z, plus m1 g h0.
    fn lyapunov(&self, q: &[f64], qd: &[f64]) -> Option<f64> {
        let p = &self.params;
        let (q, qd) = (
            SVector::<f64, 7>::from_column_slice(q),
            SVector::<f64, 7>::from_column_slice(qd),
        );
        let kinetic = BifilarCranePayload::kinetic_energy(p, &q, &qd);
        let payload = BifilarCranePayload::potential_energy(p, &q) - p.g * (p.m1 + p.m2) * q[5]
            + p.m1 * p.g * p.h0;
        let spring: f64 = (0..4)
            .map(|i| (q[ACTUATED.start + i] - self.target[i]).powi(2))
            .sum();
        Some(kinetic + 0.5 * self.k_p * spring + payload)
    }
}
