//! Laus, Moreno, de Pieri & Castelan, Passivity based control of a 3D overhead crane,
//! eqs. (27)-(45): the passivity-based law for `overhead_crane_3d`, as the derivation
//! (39)-(43) requires it and as (38) prints it (the printed W has the opposite sign of the one
//! the dynamics (19) give: docs/errata.md).

use crate::controller::{Controller, Design, Gains, Law, LyapunovClaim, Models};
use crane_models::LagrangianModel;
use crane_models::generated::overhead_crane_3d::{OverheadCrane3d, Params};
use crane_models::runtime::MassCoriolisForceGravity;
use nalgebra::{Matrix2, SMatrix, SVector, Vector2};

/// The paper's laws.
pub const LAWS: &[Law] = &[
    Law {
        name: "laus_passivity",
        models: Models::Only(&["overhead_crane_3d"]),
        gains: Gains::Named(&["k_E", "k_v", "k_p", "k_d"]),
        source: "Laus, Moreno, de Pieri, Castelan: Passivity based control of a 3D overhead crane, eqs. (34)-(45)",
        doc: "F = Ω⁻¹ (k_p e − k_d ṙ + k_v b), Ω = k_E E I + k_v A, with ṙ̇ = A F − b from the dynamics: V̇ = −k_d |ṙ|²",
        lyapunov: LyapunovClaim::NonIncreasing,
        build: derived,
    },
    Law {
        name: "laus_passivity_printed",
        models: Models::Only(&["overhead_crane_3d"]),
        gains: Gains::Named(&["k_E", "k_v", "k_p", "k_d"]),
        source: "Laus, Moreno, de Pieri, Castelan: Passivity based control of a 3D overhead crane, eqs. (38), (44)-(45) as printed",
        doc: "(44) with W of (38) as printed, i.e. F = Ω⁻¹ (k_p e − k_d ṙ − k_v b): V̇ is not sign-definite",
        lyapunov: LyapunovClaim::Refuted,
        build: printed,
    },
];

struct Passivity {
    params: Params<f64>,
    target: Vector2<f64>,
    k_e: f64,
    k_v: f64,
    k_p: f64,
    k_d: f64,
    /// +1 for the derived law, −1 for the printed sign of W.
    w_sign: f64,
}

fn derived(design: &Design) -> Result<Box<dyn Controller>, String> {
    build(design, 1.0)
}

fn printed(design: &Design) -> Result<Box<dyn Controller>, String> {
    build(design, -1.0)
}

fn build(design: &Design, w_sign: f64) -> Result<Box<dyn Controller>, String> {
    design.require_model_inputs()?;
    let params =
        OverheadCrane3d::params_from_slice(design.params).ok_or("wrong number of parameters")?;
    Ok(Box::new(Passivity {
        params,
        target: Vector2::new(design.target_of("x"), design.target_of("y")),
        k_e: design.gain("k_E"),
        k_v: design.gain("k_v"),
        k_p: design.gain("k_p"),
        k_d: design.gain("k_d"),
        w_sign,
    }))
}

impl Passivity {
    fn energy(&self, q: &SVector<f64, 4>, qd: &SVector<f64, 4>) -> f64 {
        OverheadCrane3d::kinetic_energy(&self.params, q, qd)
            + OverheadCrane3d::potential_energy(&self.params, q)
    }
}

impl Controller for Passivity {
    fn inputs(&mut self, _t: f64, q: &[f64], qd: &[f64], u: &mut [f64]) {
        let q = SVector::<f64, 4>::from_column_slice(q);
        let qd = SVector::<f64, 4>::from_column_slice(qd);
        let MassCoriolisForceGravity {
            mass_matrix: m,
            coriolis_force: coriolis,
            gravity_vector: gravity,
        } = OverheadCrane3d::mass_coriolis_force_gravity(&self.params, &q, &qd);
        let h = coriolis + gravity;
        // r̈ = A F − b with A = [M⁻¹]_rr and b = [M⁻¹ h]_r: one solve of M against [e_x, e_y, h]
        let mut rhs = SMatrix::<f64, 4, 3>::zeros();
        rhs[(0, 0)] = 1.0;
        rhs[(1, 1)] = 1.0;
        rhs.set_column(2, &h);
        let Some(solution) = m.cholesky().map(|c| c.solve(&rhs)) else {
            u.fill(f64::NAN);
            return;
        };
        let a = Matrix2::new(
            solution[(0, 0)],
            solution[(0, 1)],
            solution[(1, 0)],
            solution[(1, 1)],
        );
        let b = Vector2::new(solution[(0, 2)], solution[(1, 2)]);
        let omega = Matrix2::identity() * (self.k_e * self.energy(&q, &qd)) + a * self.k_v;
        let e = self.target - Vector2::new(q[0], q[1]);
        let rate = Vector2::new(qd[0], qd[1]);
        let bracket = e * self.k_p - rate * self.k_d + b * (self.k_v * self.w_sign);
        // Ω is positive definite (a block of M⁻¹ plus k_E E ≥ 0), so it has a Cholesky factor
        let force = omega
            .cholesky()
            .map_or(Vector2::repeat(f64::NAN), |c| c.solve(&bracket));
        u[0] = force[0];
        u[1] = force[1];
    }

    /// (34): V = k_E/2 E² + k_v/2 |ṙ|² + k_p/2 |e|².
    fn lyapunov(&self, q: &[f64], qd: &[f64]) -> Option<f64> {
        let q = SVector::<f64, 4>::from_column_slice(q);
        let qd = SVector::<f64, 4>::from_column_slice(qd);
        let e = self.target - Vector2::new(q[0], q[1]);
        let rate = Vector2::new(qd[0], qd[1]);
        let energy = self.energy(&q, &qd);
        Some(
            0.5 * self.k_e * energy * energy
                + 0.5 * self.k_v * rate.norm_squared()
                + 0.5 * self.k_p * e.norm_squared(),
        )
    }
}
