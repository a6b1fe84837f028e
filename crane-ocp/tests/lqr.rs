//! Near an equilibrium, with a quadratic cost and no active bound, the optimal first input of
//! the nonlinear program equals the LQ regulator's, −K₀ x(0), from the backward Riccati
//! recursion of the interval map linearised at the equilibrium: the textbook recursion here,
//! the interval Jacobians from `discrete` (checked against differences of the step).

use crane_models::runtime::State;
use crane_ocp::discrete::interval_jacobians;
use nalgebra::{DMatrix, DVector, SVector};

const PROBLEM: &str = r#"title = "regulate a small swing of the overhead crane"
model = "overhead_crane_3d"
source = "none"

[horizon]
duration = 40.0
intervals = 200

[initial]
q = { x = 1e-4, y = -2e-4, alpha = 2e-5, beta = -1e-5 }

[cost]
q = { x = 1.0, y = 1.0, alpha = 10.0, beta = 10.0 }
qd = { x = 0.1, y = 0.1 }
u = { x = 1e-4, y = 2e-4 }
"#;

#[test]
fn the_first_optimal_input_near_rest_is_the_lq_regulators() {
    type Model = crane_models::generated::overhead_crane_3d::OverheadCrane3d;
    let problem = crane_ocp::parse_problem("ocp/lqr.toml", PROBLEM).expect("reads");
    let solution = crane_ocp::optimize(&problem).expect("solves");
    assert!(solution.converged(), "{:?}", solution.outcome.status);
    let ours = DVector::from_column_slice(&solution.u[0]);

    // the LQ problem: x⁺ = A x + B u, cost Σ h (xᵀ Q x + uᵀ R u), no terminal cost
    let params = <Model as crane_models::LagrangianModel<4>>::default_params();
    let rest = State::new(SVector::zeros(), SVector::zeros());
    let h = problem.horizon.interval();
    let step = interval_jacobians::<Model, 4>(&params, &rest, &DVector::zeros(2), h, 1)
        .expect("rest is inside the domain");
    let (a, b) = (step.by_state, step.by_input);
    let w = &problem.weights;
    let q = DMatrix::from_diagonal(&DVector::from_iterator(
        8,
        w.q.iter().chain(&w.qd).map(|v| h * v),
    ));
    let r = DMatrix::from_diagonal(&DVector::from_iterator(2, w.u.iter().map(|v| h * v)));
    let mut p = DMatrix::<f64>::zeros(8, 8);
    let mut gain = DMatrix::<f64>::zeros(2, 8);
    // P_N = 0; the stage cost of x_N is not counted, the terminal weights being zero
    for _ in 0..problem.horizon.intervals {
        let bpb = &r + b.transpose() * &p * &b;
        gain = bpb
            .clone()
            .lu()
            .solve(&(b.transpose() * &p * &a))
            .expect("R + BᵀPB is regular");
        p = &q + a.transpose() * &p * (&a - &b * &gain);
        p = (&p + p.transpose()) * 0.5;
    }
    let x0 = DVector::from_column_slice(&problem.initial);
    let lq = -&gain * x0;
    // the nonlinear optimum differs from the LQ one by O(|x(0)|²), relative 1e-4 here
    let error = (&ours - &lq).amax() / lq.amax();
    assert!(
        error <= 1e-3,
        "u₀ = {ours} against the LQ regulator's {lq} (relative {error:e})"
    );
}
