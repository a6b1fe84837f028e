//! Vrabel, Feedback stabilization of double pendulum (2018), sections 4 and 5: the state
//! feedback u = −K x of `place` for `double_pendulum_crane`, in the paper's 10³-kg units. The
//! model's inputs are the paper's u1 = F_z, u2 and u3 = F_θ1, with the hoist force of eq. (1)
//! in the model file. Section 5 adds a torque F_θ2 = u4 on θ2, which the model leaves free:
//! its scenarios give the plant that actuator (`actuated = ["theta2"]`).

use crate::controller::{Controller, Design, Gains, Law, LyapunovClaim, Models};

/// The paper's laws.
pub const LAWS: &[Law] = &[
    Law {
        name: "vrabel_section4",
        models: Models::Only(&["double_pendulum_crane"]),
        gains: Gains::Named(&[
            "K11", "K12", "K13", "K14", "K15", "K16", "K17", "K18", "K21", "K22", "K23", "K24",
            "K25", "K26", "K27", "K28", "K31", "K32", "K33", "K34", "K35", "K36", "K37", "K38",
        ]),
        source: "Vrabel: Feedback stabilization of double pendulum (2018), section 4 (K of place); eq. (1) is in the model",
        doc: "(u1, u2, u3) = −K (q − q*, q̇); the model turns u2 into F_l1 by eq. (1)",
        lyapunov: LyapunovClaim::None,
        build: section4,
    },
    Law {
        name: "vrabel_section5",
        models: Models::Only(&["double_pendulum_crane"]),
        gains: Gains::Named(&[
            "Khat11", "Khat12", "Khat13", "Khat14", "Khat15", "Khat16", "Khat17", "Khat18",
            "Khat21", "Khat22", "Khat23", "Khat24", "Khat25", "Khat26", "Khat27", "Khat28",
            "Khat31", "Khat32", "Khat33", "Khat34", "Khat35", "Khat36", "Khat37", "Khat38",
            "Khat41", "Khat42", "Khat43", "Khat44", "Khat45", "Khat46", "Khat47", "Khat48",
        ]),
        source: "Vrabel: Feedback stabilization of double pendulum (2018), section 5 (K-hat of place); eq. (1) is in the model",
        doc: "(u1, ..., u4) = −K̂ (q − q*, q̇); as section 4 plus F_θ2 = u4, a torque on θ2 the plant must have",
        lyapunov: LyapunovClaim::None,
        build: section5,
    },
];

/// u = −K x with three rows (section 4: F_z, u2, F_θ1) or four (section 5: and F_θ2).
struct StateFeedback {
    target: [f64; 4],
    gain: Vec<[f64; 8]>,
}

fn section4(design: &Design) -> Result<Box<dyn Controller>, String> {
    design.require_model_inputs()?;
    feedback(design, "K", 3)
}

fn section5(design: &Design) -> Result<Box<dyn Controller>, String> {
    // the model's F_z, u2, F_θ1, then F_θ2 on θ2 (coordinate 3)
    if design.actuators != [3] {
        return Err(
            "the law drives the model's inputs and F_theta2 of section 5: give the scenario \
             `actuated = [\"theta2\"]`"
                .to_owned(),
        );
    }
    feedback(design, "Khat", 4)
}

fn feedback(design: &Design, symbol: &str, rows: usize) -> Result<Box<dyn Controller>, String> {
    let gain = (0..rows)
        .map(|i| std::array::from_fn(|j| design.gain(&format!("{symbol}{}{}", i + 1, j + 1))))
        .collect();
    Ok(Box::new(StateFeedback {
        target: std::array::from_fn(|i| design.target[i]),
        gain,
    }))
}

impl Controller for StateFeedback {
    fn inputs(&mut self, _t: f64, q: &[f64], qd: &[f64], u: &mut [f64]) {
        let x: [f64; 8] = std::array::from_fn(|j| {
            if j < 4 {
                q[j] - self.target[j]
            } else {
                qd[j - 4]
            }
        });
        for (slot, row) in u.iter_mut().zip(&self.gain) {
            *slot = -row.iter().zip(&x).map(|(k, x)| k * x).sum::<f64>();
        }
    }
}
