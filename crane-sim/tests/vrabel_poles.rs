//! Vrabel's state feedback places the closed-loop eigenvalues it was designed for: the
//! Jacobian of the closed loop ẋ = f(x, u(x)) at the target, by central differences of the
//! generated forward dynamics under the law, has the eigenvalues p = −0.5, −1, …, −4 of
//! sections 4 and 5, to what the four printed decimals of K allow.

mod common;

use crane_models::LagrangianModel;
use crane_models::generated::double_pendulum_crane::DoublePendulumCrane;
use crane_sim::integrate::State;
use crane_sim::simulate::plant_forces;
use nalgebra::{DMatrix, SVector};

fn closed_loop_eigenvalues(scenario_name: &str) -> Vec<f64> {
    let scenario = common::scenarios()
        .into_iter()
        .find(|s| s.name == scenario_name)
        .expect("the scenario");
    let mut controller = common::law(&scenario);
    let params = DoublePendulumCrane::params_from_slice(&scenario.setup.params).unwrap();
    let actuators = scenario.setup.actuators.clone();
    let m = DoublePendulumCrane::INPUTS.len();
    // the generic forward dynamics: the target l1 = 0 is on the domain's edge, and the
    // differences step across it
    let mut field = |x: &[f64; 8]| -> [f64; 8] {
        let (q, qd) = (&x[..4], &x[4..]);
        let mut u = vec![0.0; m + actuators.len()];
        controller.inputs(0.0, q, qd, &mut u);
        // the plant's forces: eq. (1) is the model's, F_θ2 of section 5 an extra actuator
        let state = State::new(
            SVector::from_column_slice(q),
            SVector::from_column_slice(qd),
        );
        let tau =
            plant_forces::<DoublePendulumCrane, 4>(&params, &state, &u[..m], &actuators, &u[m..])
                .expect("inside the domain");
        let qdd = DoublePendulumCrane::forward_dynamics(
            &params,
            &SVector::from_column_slice(q),
            &SVector::from_column_slice(qd),
            &tau,
        )
        .expect("M is regular at the target (I_h > 0)");
        std::array::from_fn(|i| if i < 4 { qd[i] } else { qdd[i - 4] })
    };
    let mut jacobian = DMatrix::zeros(8, 8);
    let h = 1e-6;
    for j in 0..8 {
        let (mut plus, mut minus) = ([0.0; 8], [0.0; 8]);
        plus[j] = h;
        minus[j] = -h;
        let (a, b) = (field(&plus), field(&minus));
        for i in 0..8 {
            jacobian[(i, j)] = (a[i] - b[i]) / (2.0 * h);
        }
    }
    let eigenvalues = jacobian.complex_eigenvalues();
    for l in eigenvalues.iter() {
        assert!(
            l.im.abs() < 1e-6,
            "{scenario_name}: a complex eigenvalue {l}"
        );
    }
    let mut real: Vec<f64> = eigenvalues.iter().map(|l| l.re).collect();
    real.sort_by(|a, b| b.total_cmp(a));
    real
}

#[test]
fn both_sections_place_the_papers_poles() {
    let designed = [-0.5, -1.0, -1.5, -2.0, -2.5, -3.0, -3.5, -4.0];
    // rounding each entry of K to four decimals moves the eigenvalues by up to 3.3e-3
    for scenario in [
        "double_pendulum_crane_vrabel_fig3",
        "double_pendulum_crane_vrabel_fig6",
    ] {
        let found = closed_loop_eigenvalues(scenario);
        for (f, p) in found.iter().zip(designed) {
            assert!((f - p).abs() < 5e-3, "{scenario}: {found:?}");
        }
    }
}
