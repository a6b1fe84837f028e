//! The papers' printed equations, transcribed by hand in `tests/src/printed/`, against
//! the derived models. Where a paper is wrong the test asserts the disagreement that
//! `docs/errata.md` records, so a change on either side shows up.

use crane_models::LagrangianModel;
use crane_models::generated::{
    bifilar_crane_payload::BifilarCranePayload,
    double_pendulum_crane::DoublePendulumCrane,
    knuckle_boom_crane::KnuckleBoomCrane,
    overhead_crane_3d::{self, OverheadCrane3d},
    pendulum_moving_attachment::{self, PendulumMovingAttachment},
    pendulum_varying_rope::{self, PendulumVaryingRope},
    simple_pendulum::{self, SimplePendulum},
    spherical_pendulum::{self, SphericalPendulum},
    spherical_pendulum_moving_attachment::{
        self as spherical_moving, SphericalPendulumMovingAttachment,
    },
};
use crane_models::runtime::Linearization;
use crane_tests::checks::{Check, Scale, close};
use crane_tests::printed::{
    bifilar_crane_payload as cibicik, double_pendulum_crane as vrabel,
    knuckle_boom_crane as ambrosino, overhead_crane_3d as laus, working_note as note,
};
use crane_tests::sampling::{Uniform, coordinate_at, rate_at};
use nalgebra::{DMatrix, DVector};
use nalgebra::{SMatrix, SVector};

const SAMPLES: usize = 200;

/// Random (q, q̇, q̈) inside the model's domain.
fn states<M: LagrangianModel<N>, const N: usize>(seed: u64) -> Vec<[SVector<f64, N>; 3]> {
    let mut u = Uniform(seed);
    (0..SAMPLES)
        .map(|_| {
            let q = SVector::from_fn(|i, _| coordinate_at(&M::COORDINATES[i], u.draw()));
            let qd = SVector::from_fn(|_, _| rate_at(u.draw()));
            let qdd = SVector::from_fn(|_, _| rate_at(u.draw()));
            [q, qd, qdd]
        })
        .collect()
}

/// M q̈ + C q̇ + G: the left-hand side of the derived equations of motion.
fn equations_of_motion<M: LagrangianModel<N>, const N: usize>(
    p: &M::Params<f64>,
    [q, qd, qdd]: &[SVector<f64, N>; 3],
) -> SVector<f64, N> {
    M::mass_matrix(p, q) * qdd + M::coriolis_matrix(p, q, qd) * qd + M::gravity_vector(p, q)
}

// ---------------------------------------------------------------- Laus et al. (overhead crane)

fn laus_params() -> (overhead_crane_3d::Params<f64>, laus::Params) {
    (OverheadCrane3d::default_params(), laus::Params::table1())
}

fn array<const N: usize>(v: &SVector<f64, N>) -> [f64; N] {
    std::array::from_fn(|i| v[i])
}

fn matrix4(a: [[f64; 4]; 4]) -> SMatrix<f64, 4, 4> {
    SMatrix::from_fn(|r, c| a[r][c])
}

#[test]
fn overhead_crane_defaults_are_table_1() {
    let (ours, printed) = laus_params();
    assert_eq!(
        [ours.R, ours.m_t, ours.m_b, ours.m_p, ours.I_p, ours.g],
        [
            printed.R,
            printed.m_t,
            printed.m_b,
            printed.m_p,
            printed.I_p,
            printed.g
        ]
    );
}

#[test]
fn overhead_crane_mass_gravity_and_energies_match_eqs_2_to_7_16_18() {
    let (p, printed) = laus_params();
    for [q, qd, _] in states::<OverheadCrane3d, 4>(1) {
        let (qa, qda) = (array(&q), array(&qd));
        close(
            "M (16)",
            &OverheadCrane3d::mass_matrix(&p, &q),
            &matrix4(laus::mass_matrix(&printed, &qa)),
            1e-10,
            Scale::Largest,
        )
        .check();
        let g = laus::gravity_vector(&printed, &qa);
        close(
            "G (18)",
            &OverheadCrane3d::gravity_vector(&p, &q),
            &SVector::from(g),
            1e-10,
            Scale::Largest,
        )
        .check();
        let t = OverheadCrane3d::kinetic_energy(&p, &q, &qd);
        close(
            "T (2)-(6)",
            &t,
            &laus::kinetic_energy(&printed, &qa, &qda),
            1e-10,
            Scale::Of(t.abs()),
        )
        .check();
        let v = OverheadCrane3d::potential_energy(&p, &q);
        close(
            "U (7)",
            &v,
            &laus::potential_energy(&printed, &qa),
            1e-10,
            Scale::Of(v.abs()),
        )
        .check();
    }
}

#[test]
fn overhead_crane_printed_c_is_the_christoffel_c() {
    let (p, printed) = laus_params();
    for [q, qd, _] in states::<OverheadCrane3d, 4>(2) {
        let c_printed = matrix4(laus::coriolis_matrix(&printed, &array(&q), &array(&qd)));
        let c = OverheadCrane3d::coriolis_matrix(&p, &q, &qd);
        // C is not unique; C q̇ is.
        close(
            "C(17) q̇",
            &(c * qd),
            &(c_printed * qd),
            1e-10,
            Scale::Largest,
        )
        .check();
        // The printed C also makes Ṁ − 2C skew-symmetric; in fact it is the Christoffel C.
        let n = OverheadCrane3d::mass_matrix_dot(&p, &q, &qd) - c_printed * 2.0;
        close(
            "Ṁ − 2 C(17) skew",
            &(n + n.transpose()),
            &SMatrix::<f64, 4, 4>::zeros(),
            1e-10,
            Scale::Largest,
        )
        .check();
        close("C(17)", &c, &c_printed, 1e-10, Scale::Largest).check();
    }
}

/// Eq. (37): r̈ = (P F + W)/det M. P (38) is right: it is the F-part of the forward
/// dynamics. W is not (sign and three terms, see docs/errata.md).
#[test]
fn overhead_crane_eq_37_p_is_right_and_w_is_not() {
    let (p, printed) = laus_params();
    let mut w_disagrees = 0;
    for [q, qd, _] in states::<OverheadCrane3d, 4>(3) {
        let (qa, qda) = (array(&q), array(&qd));
        let det = laus::det_mass_matrix(&printed, &qa);
        close(
            "det M",
            &OverheadCrane3d::mass_matrix(&p, &q).determinant(),
            &det,
            1e-10,
            Scale::Of(det.abs()),
        )
        .check();
        let pm = laus::p_matrix(&printed, &qa);
        let free = OverheadCrane3d::forward_dynamics(&p, &q, &qd, &SVector::zeros()).unwrap();
        for (k, force) in [[1.0, 0.0], [0.0, 1.0]].into_iter().enumerate() {
            let tau = SVector::<f64, 4>::new(force[0], force[1], 0.0, 0.0);
            let forced = OverheadCrane3d::forward_dynamics(&p, &q, &qd, &tau).unwrap();
            for i in 0..2 {
                let derived = forced[i] - free[i];
                close(
                    "P (38) / det M",
                    &derived,
                    &(pm[i][k] / det),
                    1e-10,
                    Scale::Of(derived.abs() * 1e2),
                )
                .check();
            }
        }
        let printed_free = laus::eq37_r_ddot(&printed, &qa, &qda, &[0.0, 0.0]);
        let w_close = close(
            "r̈ (37)",
            &printed_free[..],
            &free.fixed_rows::<2>(0),
            1e-6,
            Scale::Of(1.0 + free[0].abs() + free[1].abs()),
        );
        if w_close.is_err() {
            w_disagrees += 1;
        }
    }
    assert!(
        w_disagrees > SAMPLES * 9 / 10,
        "W (38) agrees at {} of {SAMPLES} states",
        SAMPLES - w_disagrees
    );
}

// ---------------------------------------------------------------- Egeland (working note)

#[test]
fn simple_pendulum_matches_eqs_4_5_10() {
    let p = SimplePendulum::default_params();
    let simple_pendulum::ParameterValues { m, L, g } = *p.values();
    for s @ [q, qd, qdd] in states::<SimplePendulum, 1>(10) {
        let row = equations_of_motion::<SimplePendulum, 1>(&p, &s);
        close(
            "(10)",
            &row[0],
            &note::eq10_residual(m, L, g, q[0], qdd[0]),
            1e-10,
            Scale::Of(row[0].abs()),
        )
        .check();
        close(
            "(2)",
            &(row[0] / (m * L * L)),
            &note::eq2_residual(L, g, q[0], qdd[0]),
            1e-10,
            Scale::Of(row[0].abs()),
        )
        .check();
        let t = SimplePendulum::kinetic_energy(&p, &q, &qd);
        close(
            "K (4)",
            &t,
            &note::kinetic_energy_eq4(m, L, qd[0]),
            1e-10,
            Scale::Of(t),
        )
        .check();
        let v = SimplePendulum::potential_energy(&p, &q);
        close(
            "U (5)",
            &v,
            &note::potential_energy_eq5(m, g, L, q[0]),
            1e-10,
            Scale::Of(v),
        )
        .check();
    }
}

#[test]
fn moving_attachment_theta_row_is_eq_18() {
    let p = PendulumMovingAttachment::default_params();
    let pendulum_moving_attachment::ParameterValues { m0, m, L, g } = *p.values();
    for s @ [q, qd, qdd] in states::<PendulumMovingAttachment, 2>(11) {
        let row = equations_of_motion::<PendulumMovingAttachment, 2>(&p, &s);
        close(
            "(18)",
            &row[1],
            &note::eq18_residual(m, L, g, q[1], qdd[1], qdd[0]),
            1e-10,
            Scale::Of(row[1].abs()),
        )
        .check();
        close(
            "(19)",
            &(row[1] / (m * L * L)),
            &note::eq19_residual(L, g, q[1], qdd[1], qdd[0]),
            1e-10,
            Scale::Of(row[1].abs()),
        )
        .check();
        // the note's K (13) is the load alone; the cart adds m0/2 ẋ0²
        let t = PendulumMovingAttachment::kinetic_energy(&p, &q, &qd) - 0.5 * m0 * qd[0] * qd[0];
        close(
            "K (13)",
            &t,
            &note::kinetic_energy_eq13(m, L, q[1], qd[1], qd[0]),
            1e-10,
            Scale::Of(t.abs()),
        )
        .check();
        let v = PendulumMovingAttachment::potential_energy(&p, &q);
        close(
            "U (2.3)",
            &v,
            &note::potential_energy_sec2_3(m, g, L, q[1]),
            1e-10,
            Scale::Of(v.abs()),
        )
        .check();
    }
}

fn varying_rope_state([q, qd, qdd]: &[SVector<f64, 3>; 3]) -> note::VaryingRope {
    note::VaryingRope {
        theta: q[2],
        theta_d: qd[2],
        theta_dd: qdd[2],
        L: q[1],
        L_d: qd[1],
        x0_d: qd[0],
        x0_dd: qdd[0],
    }
}

#[test]
fn varying_rope_theta_row_is_eq_57_and_the_notes_u_adds_a_rope_force() {
    let p = PendulumVaryingRope::default_params();
    let pendulum_varying_rope::ParameterValues { m0, m, g } = *p.values();
    for s in states::<PendulumVaryingRope, 3>(12) {
        let row = equations_of_motion::<PendulumVaryingRope, 3>(&p, &s);
        let ns = varying_rope_state(&s);
        let [q, qd, _] = s;
        close(
            "(57)",
            &row[2],
            &note::eq57_residual(m, g, &ns),
            1e-10,
            Scale::Of(row[2].abs()),
        )
        .check();
        close(
            "(58)",
            &(row[2] / (m * q[1] * q[1])),
            &note::eq58_residual(g, &ns),
            1e-10,
            Scale::Of(row[2].abs()),
        )
        .check();
        let t = PendulumVaryingRope::kinetic_energy(&p, &q, &qd) - 0.5 * m0 * qd[0] * qd[0];
        close(
            "K (52)",
            &t,
            &note::kinetic_energy_eq52(m, &ns),
            1e-10,
            Scale::Of(t.abs()),
        )
        .check();
        // The note's U = m g L (1 − cos θ) differs from the load's height energy by m g L:
        // a spurious generalized force m g on the rope (∂/∂L of the difference).
        let h = 1e-6;
        let difference = |l: f64| {
            let mut ql = q;
            ql[1] = l;
            let state = note::VaryingRope { L: l, ..ns };
            note::potential_energy_sec2_8(m, g, &state)
                - PendulumVaryingRope::potential_energy(&p, &ql)
        };
        let spurious_force = (difference(q[1] + h) - difference(q[1] - h)) / (2.0 * h);
        close(
            "∂(U_note − V)/∂L",
            &spurious_force,
            &(m * g),
            1e-10,
            Scale::Of(1e3),
        )
        .check();
    }
}

fn spherical_state([q, qd, qdd]: &[SVector<f64, 2>; 3]) -> note::Spherical {
    note::Spherical {
        phi_x: q[0],
        phi_y: q[1],
        phi_x_d: qd[0],
        phi_y_d: qd[1],
        phi_x_dd: qdd[0],
        phi_y_dd: qdd[1],
    }
}

#[test]
fn spherical_pendulum_matches_eqs_66_67_73_to_76() {
    let p = SphericalPendulum::default_params();
    let spherical_pendulum::ParameterValues { m, L, g } = *p.values();
    for s in states::<SphericalPendulum, 2>(13) {
        let row = equations_of_motion::<SphericalPendulum, 2>(&p, &s);
        let ns = spherical_state(&s);
        let [q, qd, _] = s;
        let scale = row.abs().max();
        close(
            "(73)",
            &row[0],
            &note::eq73_residual(m, L, g, &ns),
            1e-10,
            Scale::Of(scale),
        )
        .check();
        close(
            "(74)",
            &row[1],
            &note::eq74_residual(m, L, g, &ns),
            1e-10,
            Scale::Of(scale),
        )
        .check();
        close(
            "(75)",
            &(row[0] / (m * L * L * q[1].cos())),
            &note::eq75_residual(L, g, &ns),
            1e-10,
            Scale::Of(scale),
        )
        .check();
        close(
            "(76)",
            &(row[1] / (m * L * L)),
            &note::eq76_residual(L, g, &ns),
            1e-10,
            Scale::Of(scale),
        )
        .check();
        let t = SphericalPendulum::kinetic_energy(&p, &q, &qd);
        close(
            "K (64)-(65)",
            &t,
            &note::kinetic_energy_eq64_65(m, L, &ns),
            1e-10,
            Scale::Of(t),
        )
        .check();
        close(
            "K (66)",
            &t,
            &note::kinetic_energy_eq66(m, L, &ns),
            1e-10,
            Scale::Of(t),
        )
        .check();
        let v = SphericalPendulum::potential_energy(&p, &q);
        close(
            "U (3.1)",
            &v,
            &note::potential_energy_sec3_1(m, g, L, &ns),
            1e-10,
            Scale::Of(v),
        )
        .check();
        close(
            "L (67)",
            &(t - v),
            &note::lagrangian_eq67(m, L, g, &ns),
            1e-10,
            Scale::Of(t + v),
        )
        .check();
    }
}

#[test]
fn spherical_moving_attachment_phi_rows_are_eqs_109_to_115() {
    let p = SphericalPendulumMovingAttachment::default_params();
    let spherical_moving::ParameterValues { m0, m, L, g } = *p.values();
    for s @ [q, qd, qdd] in states::<SphericalPendulumMovingAttachment, 5>(14) {
        let row = equations_of_motion::<SphericalPendulumMovingAttachment, 5>(&p, &s);
        let ns = note::SphericalMovingAttachment {
            phi_x: q[3],
            phi_y: q[4],
            phi_x_d: qd[3],
            phi_y_d: qd[4],
            phi_x_dd: qdd[3],
            phi_y_dd: qdd[4],
            x0_d: qd[0],
            y0_d: qd[1],
            z0_d: qd[2],
            x0_dd: qdd[0],
            y0_dd: qdd[1],
            z0_dd: qdd[2],
        };
        let scale = row.abs().max();
        close(
            "(109)-(110)",
            &row[3],
            &note::eq109_110_residual(m, L, g, &ns),
            1e-10,
            Scale::Of(scale),
        )
        .check();
        close(
            "(111)-(112)",
            &row[4],
            &note::eq111_112_residual(m, L, g, &ns),
            1e-10,
            Scale::Of(scale),
        )
        .check();
        close(
            "(113)",
            &(row[3] / (m * L * L * q[4].cos())),
            &note::eq113_residual(L, g, &ns),
            1e-10,
            Scale::Of(scale),
        )
        .check();
        close(
            "(114)-(115)",
            &(row[4] / (m * L * L)),
            &note::eq114_115_residual(L, g, &ns),
            1e-10,
            Scale::Of(scale),
        )
        .check();
        let attachment = 0.5 * m0 * qd.fixed_rows::<3>(0).norm_squared();
        let t = SphericalPendulumMovingAttachment::kinetic_energy(&p, &q, &qd);
        close(
            "K (81)-(84)",
            &(t - attachment),
            &note::kinetic_energy_eq81_84(m, L, &ns),
            1e-10,
            Scale::Of(t),
        )
        .check();
        // the note's U leaves out the attachment height z0 (prescribed there)
        let v = SphericalPendulumMovingAttachment::potential_energy(&p, &q) - (m0 + m) * g * q[2];
        close(
            "U (3.2)",
            &v,
            &note::potential_energy_sec3_2(m, g, L, &ns),
            1e-10,
            Scale::Of(v.abs() + m * g * q[2].abs()),
        )
        .check();
    }
}

// ---------------------------------------------------------------- Vrabel (double-pendulum crane)

fn vrabel_params() -> (
    crane_models::generated::double_pendulum_crane::Params<f64>,
    vrabel::Params,
) {
    (
        DoublePendulumCrane::default_params(),
        vrabel::Params::section4(),
    )
}

#[test]
fn double_pendulum_equations_of_motion_are_the_printed_l_equations() {
    let (p, printed) = vrabel_params();
    for s @ [q, qd, qdd] in states::<DoublePendulumCrane, 4>(20) {
        // the generalized forces that make the derived equations hold
        let tau = equations_of_motion::<DoublePendulumCrane, 4>(&p, &s);
        let r = vrabel::residuals(
            &printed,
            &array(&q),
            &array(&qd),
            &array(&qdd),
            &array(&tau),
        );
        for (name, value) in ["(L_z)", "(L_l1)", "(L_theta1)", "(L_theta2)"]
            .iter()
            .zip(r)
        {
            close(name, &value, &0.0, 1e-10, Scale::Of(tau.abs().max())).check();
        }
    }
}

/// The paper's G_x(0, 0), G_u(0, 0): the derived linearisation of the model, whose input u2
/// enters through the hoist force of eq. (1) in the model file. That force is first checked
/// against the hand transcription of eq. (1) at random states and inputs, and at rest against
/// Remark 4.1's limit −g(m_h + m_p).
fn vrabel_linearization(section5: bool) -> (DMatrix<f64>, DMatrix<f64>) {
    let (p, printed) = vrabel_params();
    let mut random = Uniform(0x5eed_0001);
    for [q, qd, _] in states::<DoublePendulumCrane, 4>(21) {
        let u = [0.0, 200.0 * (random.draw() - 0.5), 0.0];
        let tau = DoublePendulumCrane::generalized_forces(&p, &q, &qd, &u).unwrap();
        let x: [f64; 8] = std::array::from_fn(|i| if i < 4 { q[i] } else { qd[i - 4] });
        close(
            "F_l1 of the model vs eq. (1)",
            &tau[1],
            &vrabel::f_l1_eq1(&printed, &x, u[1]),
            1e-12,
            Scale::Largest,
        )
        .check();
    }
    let q = SVector::<f64, 4>::zeros();
    let at_rest = DoublePendulumCrane::generalized_forces(&p, &q, &q, &[0.0; 3]).unwrap();
    close(
        "F_l1 at rest, Remark 4.1",
        &at_rest[1],
        &vrabel::f_l1_limit_remark41(&printed)[1],
        1e-10,
        Scale::Of(1e2),
    )
    .check();
    let lin =
        DoublePendulumCrane::linearize(&p, &q, &SVector::zeros(), &DVector::zeros(3)).unwrap();
    // G(0, 0) = 0, absolute: at the floor
    close(
        "x = 0 is an equilibrium: q̈",
        &lin.acceleration,
        &DVector::<f64>::zeros(lin.acceleration.len()),
        1e-12,
        Scale::Of(0.0),
    )
    .check();
    let mut columns: Vec<DVector<f64>> = lin.b.column_iter().map(|c| c.into_owned()).collect();
    if section5 {
        // Section 5 also drives θ2: its column is [0; M⁻¹ e4]
        let m = DoublePendulumCrane::mass_matrix(&p, &q);
        let response = m
            .cholesky()
            .unwrap()
            .solve(&SVector::<f64, 4>::new(0.0, 0.0, 0.0, 1.0));
        columns.push(DVector::from_iterator(
            8,
            std::iter::repeat_n(0.0, 4).chain(response.iter().copied()),
        ));
    }
    (lin.a, DMatrix::from_columns(&columns))
}

fn dmatrix<const R: usize, const C: usize>(a: [[f64; C]; R]) -> DMatrix<f64> {
    DMatrix::from_fn(R, C, |r, c| a[r][c])
}

#[test]
fn double_pendulum_linearization_is_the_printed_g_x_and_g_u_of_section_4() {
    let (_, printed) = vrabel_params();
    let (a, b) = vrabel_linearization(false);
    close(
        "G_x(0, 0)",
        &a,
        &dmatrix(vrabel::gx_section4(&printed)),
        1e-7,
        Scale::Largest,
    )
    .check();
    close(
        "G_u(0, 0)",
        &b,
        &dmatrix(vrabel::gu_section4(&printed)),
        1e-7,
        Scale::Largest,
    )
    .check();
    let rank = Linearization {
        a,
        b,
        acceleration: DVector::zeros(4),
    }
    .controllability_rank();
    assert_eq!(rank, vrabel::RANK_SECTION4);
}

#[test]
fn double_pendulum_linearization_is_the_printed_g_x_and_g_u_of_section_5() {
    let (_, printed) = vrabel_params();
    let (a, b) = vrabel_linearization(true);
    close(
        "G^_x(0, 0)",
        &a,
        &dmatrix(vrabel::gx_section5(&printed)),
        1e-7,
        Scale::Largest,
    )
    .check();
    close(
        "G^_u(0, 0)",
        &b,
        &dmatrix(vrabel::gu_section5(&printed)),
        1e-7,
        Scale::Largest,
    )
    .check();
    let rank = Linearization {
        a,
        b,
        acceleration: DVector::zeros(4),
    }
    .controllability_rank();
    assert_eq!(rank, vrabel::RANK_SECTION5);
}

// ---------------------------------------------------------------- Cibicik et al. (bifilar payload)

/// The model's parameters for one of the paper's cases.
fn cibicik_case(
    printed: &cibicik::Params,
) -> crane_models::generated::bifilar_crane_payload::Params<f64> {
    let values = [
        printed.h0,
        printed.b,
        printed.c,
        printed.m1,
        printed.m2,
        printed.l_p,
        printed.l_c,
        printed.g,
    ];
    BifilarCranePayload::params_from_slice(&values).unwrap()
}

fn cibicik_cases() -> [cibicik::Params; 3] {
    [
        cibicik::Params::table1(),
        cibicik::Params::table2(),
        cibicik::Params::fig9(),
    ]
}

fn matrix7(a: [[f64; 7]; 7]) -> SMatrix<f64, 7, 7> {
    SMatrix::from_fn(|r, c| a[r][c])
}

#[test]
fn bifilar_defaults_are_table_i() {
    assert_eq!(
        BifilarCranePayload::default_params(),
        cibicik_case(&cibicik::Params::table1())
    );
}

#[test]
fn bifilar_mass_matrix_energies_and_gravity_match_eqs_30_to_39() {
    for printed in cibicik_cases() {
        let p = cibicik_case(&printed);
        for [q, qd, _] in states::<BifilarCranePayload, 7>(30).into_iter().take(50) {
            let (qa, qda) = (array(&q), array(&qd));
            let m = BifilarCranePayload::mass_matrix(&p, &q);
            close(
                "M (30) + (32)",
                &m,
                &matrix7(cibicik::mass_matrix(&printed, &qa)),
                1e-10,
                Scale::Largest,
            )
            .check();
            let t = BifilarCranePayload::kinetic_energy(&p, &q, &qd);
            close(
                "T (29)-(31)",
                &t,
                &cibicik::kinetic_energy(&printed, &qa, &qda),
                1e-10,
                Scale::Of(t.abs()),
            )
            .check();
            let v = BifilarCranePayload::potential_energy(&p, &q);
            close(
                "V (33)-(34)",
                &v,
                &cibicik::potential_energy(&printed, &qa),
                1e-10,
                Scale::Of(v.abs()),
            )
            .check();
            let g = BifilarCranePayload::gravity_vector(&p, &q);
            close(
                "G (39)",
                &g,
                &SVector::from(cibicik::gravity_vector(&printed, &qa)),
                1e-10,
                Scale::Largest,
            )
            .check();
            // (45): G_a, the actuated part, is the constant [0, 0, g (m1 + m2), 0]
            let g_a = cibicik::g_a_eq45(&printed);
            close(
                "G_a (45)",
                &g.fixed_rows::<4>(3).into_owned(),
                &SVector::from(g_a),
                1e-10,
                Scale::Largest,
            )
            .check();
        }
        let g0 = BifilarCranePayload::gravity_vector(&p, &SVector::zeros());
        assert_eq!(g0.fixed_rows::<3>(0).amax(), 0.0, "G_u(0) = 0");
    }
}

/// (38) gives the right Coriolis vector but not a skew-symmetric Ṁ − 2C, although (53)
/// says so; only q̇ᵀ(Ṁ − 2C)q̇ = 0 holds, which is all (53) needs.
#[test]
fn bifilar_eq_38_gives_the_coriolis_vector_but_not_skew_symmetry() {
    let printed = cibicik::Params::table1();
    let p = cibicik_case(&printed);
    let mut not_skew = 0;
    let states = states::<BifilarCranePayload, 7>(31);
    for [q, qd, _] in &states {
        let c38 = matrix7(cibicik::coriolis_matrix_eq38(
            &printed,
            &array(q),
            &array(qd),
        ));
        let c = BifilarCranePayload::coriolis_matrix(&p, q, qd);
        close("C(38) q̇", &(c38 * qd), &(c * qd), 1e-10, Scale::Largest).check();
        let s = BifilarCranePayload::mass_matrix_dot(&p, q, qd) - c38 * 2.0;
        let scale = s.abs().max();
        close(
            "q̇ᵀ(Ṁ − 2 C(38))q̇",
            &qd.dot(&(s * qd)),
            &0.0,
            1e-10,
            Scale::Of(scale * qd.norm_squared()),
        )
        .check();
        if (s + s.transpose()).abs().max() > 0.1 * scale {
            not_skew += 1;
        }
    }
    assert!(
        not_skew > states.len() * 9 / 10,
        "Ṁ − 2 C(38) skew at {} states",
        states.len() - not_skew
    );
}

// ---------------------------------------------------------------- Ambrosino & Garone (knuckle boom)

/// The model with the transcription's parameters and the paper's physics (no inertia about
/// the beams' normal axes, as eq. (2) has none).
fn ambrosino_model_params(
    p: &ambrosino::Params,
) -> crane_models::generated::knuckle_boom_crane::Params<f64> {
    let d = KnuckleBoomCrane::default_params();
    let values = [
        p.m_B, p.m_J, p.m, p.l_B, p.l_J, p.I_tot, p.I_B, p.I_J, 0.0, 0.0, d.m_T, d.h_T, p.g,
    ];
    KnuckleBoomCrane::params_from_slice(&values).unwrap()
}

fn matrix6(a: [[f64; 6]; 6]) -> SMatrix<f64, 6, 6> {
    SMatrix::from_fn(|r, c| a[r][c])
}

/// Which of `n` printed quantities agree with the derived ones at every sampled state.
fn agreeing(n: usize, mut differs: impl FnMut(usize, &[SVector<f64, 6>; 3]) -> bool) -> Vec<usize> {
    let states = states::<KnuckleBoomCrane, 6>(40);
    (0..n)
        .filter(|&i| !states.iter().any(|s| differs(i, s)))
        .collect()
}

fn far(a: f64, b: f64) -> bool {
    close("", &a, &b, 1e-9, Scale::Largest).is_err()
}

#[test]
fn knuckle_boom_potential_and_gravity_are_eq_3_and_appendix_a() {
    let printed = ambrosino::Params::table2();
    let p = ambrosino_model_params(&printed);
    // V also has the tower's constant m_T g (−h_T/2), which (3) leaves out
    let tower = p.m_T * p.g * (-p.h_T / 2.0);
    for [q, _, _] in states::<KnuckleBoomCrane, 6>(41) {
        let qa = array(&q);
        let v = KnuckleBoomCrane::potential_energy(&p, &q) - tower;
        close(
            "U (3)",
            &v,
            &ambrosino::potential_energy(&printed, &qa),
            1e-10,
            Scale::Of(v.abs()),
        )
        .check();
        let g = KnuckleBoomCrane::gravity_vector(&p, &q);
        close(
            "g_i (Appendix A)",
            &g,
            &SVector::from(ambrosino::gravity_vector(&printed, &qa)),
            1e-10,
            Scale::Largest,
        )
        .check();
    }
}

/// Appendix A's m_ij agree once A4, A5 are read as Appendix A uses them (K1), except m55
/// and m66, which are printed with d for d² (K3).
#[test]
fn knuckle_boom_mass_matrix_is_appendix_a_read_with_k1_except_m55_m66() {
    let printed = ambrosino::Params::table2();
    let p = ambrosino_model_params(&printed);
    let used = ambrosino::aux_as_used(&printed);
    let entries = agreeing(36, |k, [q, _, _]| {
        let (i, j) = (k / 6, k % 6);
        let ours = KnuckleBoomCrane::mass_matrix(&p, q)[(i, j)];
        far(
            ours,
            ambrosino::mass_matrix_with(&printed, &used, &array(q))[i][j],
        )
    });
    let expected: Vec<usize> = (0..36)
        .filter(|&k| k != 4 * 6 + 4 && k != 5 * 6 + 5)
        .collect();
    assert_eq!(entries, expected, "entries (row * 6 + column) that agree");
    for [q, _, _] in states::<KnuckleBoomCrane, 6>(42) {
        let m = KnuckleBoomCrane::mass_matrix(&p, &q);
        let printed_m = ambrosino::mass_matrix_with(&printed, &used, &array(&q));
        close(
            "m55 = d · printed",
            &m[(4, 4)],
            &(q[3] * printed_m[4][4]),
            1e-10,
            Scale::Of(m[(4, 4)]),
        )
        .check();
        close(
            "m66 = d · printed",
            &m[(5, 5)],
            &(q[3] * printed_m[5][5]),
            1e-10,
            Scale::Of(m[(5, 5)]),
        )
        .check();
    }
    // as printed, with A4 = 2 l_B m, only the entries free of A4 and A5 agree
    let as_printed = agreeing(36, |k, [q, _, _]| {
        let (i, j) = (k / 6, k % 6);
        far(
            KnuckleBoomCrane::mass_matrix(&p, q)[(i, j)],
            ambrosino::mass_matrix(&printed, &array(q))[i][j],
        )
    });
    assert!(
        !as_printed.contains(&1) && as_printed.contains(&(6 + 1)),
        "{as_printed:?}"
    );
}

/// T (2) as printed has Sα Sθ2 γ̇ where ḋ belongs (K2), so it is not the payload's energy.
#[test]
fn knuckle_boom_printed_kinetic_energy_has_the_k2_slip() {
    let printed = ambrosino::Params::table2();
    let p = ambrosino_model_params(&printed);
    let differs = states::<KnuckleBoomCrane, 6>(43)
        .iter()
        .filter(|[q, qd, _]| {
            far(
                KnuckleBoomCrane::kinetic_energy(&p, q, qd),
                ambrosino::kinetic_energy(&printed, &array(q), &array(qd)),
            )
        })
        .count();
    assert!(
        differs > SAMPLES * 9 / 10,
        "T (2) agrees at {} of {SAMPLES} states",
        SAMPLES - differs
    );
}

/// The printed C (read with K1) gives the right Coriolis vector only in row 4; rows 1, 2,
/// 3, 5, 6 carry K4–K9. The printed equations of motion: only (8) agrees with K1.
#[test]
fn knuckle_boom_printed_c_and_equations_of_motion() {
    let printed = ambrosino::Params::table2();
    let p = ambrosino_model_params(&printed);
    let used = ambrosino::aux_as_used(&printed);
    let rows = agreeing(6, |i, [q, qd, _]| {
        let ours = KnuckleBoomCrane::coriolis_matrix(&p, q, qd) * qd;
        let theirs = matrix6(ambrosino::coriolis_matrix_with(
            &printed,
            &used,
            &array(q),
            &array(qd),
        )) * qd;
        far(ours[i], theirs[i])
    });
    assert_eq!(rows, vec![3], "rows of C q̇ that agree");
    type Residual =
        fn(&ambrosino::Params, &ambrosino::Aux, &[f64; 6], &[f64; 6], &[f64; 6], &[f64; 4]) -> f64;
    let equations: [Residual; 6] = [
        ambrosino::eq5_residual_with,
        ambrosino::eq6_residual_with,
        ambrosino::eq7_residual_with,
        ambrosino::eq8_residual_with,
        ambrosino::eq9_residual_with,
        ambrosino::eq10_residual_with,
    ];
    let agree = agreeing(6, |i, s @ [q, qd, qdd]| {
        // with u = 0 the printed residual is the printed left-hand side of row i
        let row = equations_of_motion::<KnuckleBoomCrane, 6>(&p, s)[i];
        far(
            row,
            equations[i](
                &printed,
                &used,
                &array(q),
                &array(qd),
                &array(qdd),
                &[0.0; 4],
            ),
        )
    });
    assert_eq!(agree, vec![3], "equations (5)-(10) that agree, 0 = (5)");
}
