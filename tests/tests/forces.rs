//! The winch crane's generalized forces against virtual work computed here, by hand, from the
//! model file's forces: each force's generalized force is Q_i = F · ∂p/∂q_i (a force at a
//! point, the Jacobian by central differences of the payload position written out below) or
//! τ · ∂ω/∂q̇_i (the drum torque), plus the forces on coordinates and −∂D/∂q̇. Nothing here
//! goes through the derivation.

use crane_models::LagrangianModel;
use crane_models::generated::overhead_crane_winch::{OverheadCraneWinch, Params};
use crane_tests::checks::{Check, Scale, close};
use crane_tests::sampling::Uniform;
use nalgebra::{SVector, Vector3};

/// The payload position of the model file: trolley at (x, y, 0), rope of length l at the
/// cable angles α, β.
fn payload(q: &SVector<f64, 5>) -> Vector3<f64> {
    let (x, y, l, alpha, beta) = (q[0], q[1], q[2], q[3], q[4]);
    Vector3::new(
        x + l * beta.cos() * alpha.sin(),
        y + l * beta.sin(),
        -l * alpha.cos() * beta.cos(),
    )
}

/// ∂p/∂q by central differences, column i for q_i.
fn payload_jacobian(q: &SVector<f64, 5>) -> [Vector3<f64>; 5] {
    std::array::from_fn(|i| {
        let h = 1e-6;
        let (mut plus, mut minus) = (*q, *q);
        plus[i] += h;
        minus[i] -= h;
        (payload(&plus) - payload(&minus)) / (2.0 * h)
    })
}

/// τ(q, q̇, u) by virtual work, force by force as the model file declares them.
fn virtual_work(
    p: &Params<f64>,
    q: &SVector<f64, 5>,
    qd: &SVector<f64, 5>,
    u: &[f64; 3],
) -> SVector<f64, 5> {
    let [f_x, f_y, tau_w] = *u;
    let jacobian = payload_jacobian(q);
    let velocity = jacobian
        .iter()
        .zip(qd.iter())
        .map(|(c, v)| c * *v)
        .sum::<Vector3<f64>>();
    let relative = velocity - Vector3::new(p.w_x, p.w_y, 0.0);
    let drag = -p.k_d * relative.map(|v| v.abs() * v);
    let mut tau = SVector::<f64, 5>::from_fn(|i, _| drag.dot(&jacobian[i]));
    // forces on coordinates: drives and smoothed Coulomb friction
    tau[0] += f_x - p.F_cx * (qd[0] / p.v_s).tanh();
    tau[1] += f_y - p.F_cy * (qd[1] / p.v_s).tanh();
    // the drum's angular velocity is (−l̇/r_d, 0, 0): the torque τ_w about x does τ_w · ∂ω/∂l̇
    tau[2] += tau_w * (-1.0 / p.r_d);
    // −∂D/∂q̇ of D = b_x/2 ẋ² + b_y/2 ẏ² + b_l/2 l̇² + c_s/2 (α̇² + β̇²)
    let damping = [p.b_x, p.b_y, p.b_l, p.c_s, p.c_s];
    for i in 0..5 {
        tau[i] -= damping[i] * qd[i];
    }
    tau
}

#[test]
fn winch_crane_forces_are_their_virtual_work() {
    let p = OverheadCraneWinch::default_params();
    let mut random = Uniform(0x9e37_79b9_7f4a_7c15);
    let mut next = move || random.draw();
    for _ in 0..50 {
        let q = SVector::<f64, 5>::new(
            4.0 * next() - 2.0,
            4.0 * next() - 2.0,
            0.2 + 3.0 * next(),
            2.8 * next() - 1.4,
            2.8 * next() - 1.4,
        );
        let qd = SVector::<f64, 5>::from_fn(|_, _| 2.0 * next() - 1.0);
        let u = [
            400.0 * next() - 200.0,
            600.0 * next() - 300.0,
            20.0 * next() - 10.0,
        ];
        let ours = OverheadCraneWinch::generalized_forces(&p, &q, &qd, &u).unwrap();
        let reference = virtual_work(&p, &q, &qd, &u);
        // the Jacobian by differences carries about 1e-10 relative error
        close("τ vs virtual work", &ours, &reference, 1e-8, Scale::Largest).check();
        // B(q) is the slope of the virtual work in u
        let input = OverheadCraneWinch::input_matrix(&p, &q);
        for k in 0..3 {
            let mut shifted = u;
            shifted[k] += 1.0;
            let column = virtual_work(&p, &q, &qd, &shifted) - reference;
            let ours = input.column(k).into_owned();
            close(
                "B column vs virtual work",
                &ours,
                &column,
                1e-8,
                Scale::Largest,
            )
            .check();
        }
    }
}
