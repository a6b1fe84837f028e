//! The macro on a file and inline gives working models.

use crane_models::LagrangianModel;
use crane_models::runtime::StateJacobians;
use nalgebra::SVector;

crane_derive::model!("tests/models/cart_pendulum.toml");

crane_derive::model!(
    inline_pendulum,
    r#"
[model]
name = "InlinePendulum"
title = "Pendulum"
source = "inline"
[coordinates]
theta = { unit = "rad", domain = "abs(theta) < pi", doc = "swing" }
[parameters]
m = { value = 2, unit = "kg", doc = "mass" }
L = { value = 0.5, unit = "m", doc = "length" }
g = { value = 9.81, unit = "m/s^2", doc = "gravity" }
[energy]
T = "m/2*L^2*dot(theta)^2"
V = "-m*g*L*cos(theta)"
"#
);

// the same model as `inline_pendulum`, as tokens
crane_derive::model!(token_pendulum {
    [model]
    name = "TokenPendulum"
    title = "Pendulum"
    source = "inline"
    [coordinates]
    theta = { unit = "rad", domain = "abs(theta) < pi", doc = "swing" }
    [parameters]
    m = { value = 2, unit = "kg", doc = "mass" }
    L = { value = 0.5, unit = "m", doc = "length" }
    g = { value = 9.81, unit = "m/s^2", doc = "gravity" }
    [energy]
    T = "m/2*L^2*dot(theta)^2"
    V = "-m*g*L*cos(theta)"
});

// π stays a symbol through the derivation, so the generated code names it; a torsion spring
// about a rest angle of π/4 puts it into G
crane_derive::model!(
    pi_spring,
    r#"
[model]
name = "PiSpring"
title = "Pendulum on a torsion spring"
source = "inline"
[coordinates]
theta = { unit = "rad", domain = "abs(theta) < pi", doc = "swing" }
[parameters]
m = { value = 2, unit = "kg", doc = "mass" }
k = { value = 3, unit = "N m/rad", doc = "spring rate" }
[energy]
T = "m/2*dot(theta)^2"
V = "k/2*(theta - pi/4)^2"
"#
);

#[test]
fn pi_in_the_energies_works_on_every_scalar() {
    use crane_models::batch::Lanes;
    use nalgebra::SimdValue;
    use pi_spring::PiSpring;
    let p = PiSpring::default_params();
    let g = PiSpring::gravity_vector(&p, &SVector::from([0.1]));
    let by_hand = 3.0 * (0.1 - std::f64::consts::FRAC_PI_4);
    assert!((g[0] - by_hand).abs() < 1e-15, "{} vs {by_hand}", g[0]);
    let lanes = PiSpring::params_from_slice(&[Lanes::splat(2.0), Lanes::splat(3.0)]).unwrap();
    let g = PiSpring::gravity_vector(&lanes, &SVector::from([Lanes::splat(0.1)]));
    assert!((g[0].extract(3) - by_hand).abs() < 1e-15);
}

#[test]
fn file_form_builds_a_model() {
    use cart_pendulum::CartPendulum;
    let p = CartPendulum::default_params();
    let q = SVector::from([0.3, 0.2]);
    let qd = SVector::from([0.5, -1.0]);
    let n = CartPendulum::mass_matrix_dot(&p, &q, &qd)
        - CartPendulum::coriolis_matrix(&p, &q, &qd) * 2.0;
    assert!((n + n.transpose()).amax() < 1e-12);
    assert_eq!(CartPendulum::mass_matrix(&p, &q)[(0, 0)], p.m0 + p.m);
}

#[test]
fn inline_form_builds_a_model() {
    use inline_pendulum::InlinePendulum;
    let p = InlinePendulum::default_params();
    let m = InlinePendulum::mass_matrix(&p, &SVector::from([0.1]));
    assert!((m[(0, 0)] - 2.0 * 0.25).abs() < 1e-15);
    let g = InlinePendulum::gravity_vector(&p, &SVector::from([0.1]));
    assert!((g[0] - 2.0 * 9.81 * 0.5 * 0.1f64.sin()).abs() < 1e-12);
}

#[test]
fn token_form_matches_the_string_form() {
    use inline_pendulum::InlinePendulum;
    use token_pendulum::TokenPendulum;
    let (a, b) = (
        InlinePendulum::default_params(),
        TokenPendulum::default_params(),
    );
    for theta in [-2.0, -0.3, 0.0, 0.7, 3.0] {
        let q = SVector::from([theta]);
        let qd = SVector::from([0.4 * theta - 0.1]);
        assert_eq!(
            InlinePendulum::mass_coriolis_gravity(&a, &q, &qd),
            TokenPendulum::mass_coriolis_gravity(&b, &q, &qd)
        );
    }
    assert_eq!(
        InlinePendulum::coordinate_names(),
        TokenPendulum::coordinate_names()
    );
}

// A crane with quadratic payload drag, written as a user would from the docs: as
// `sqrt(norm2(v))*v` (a sum of squares under a root) and with `norm`. Both must give finite
// forces and derivatives at rest, where a plain square root divides by zero, so the crane
// can be linearised at its equilibria.
crane_derive::model!(
    drag_crane,
    r#"
[model]
name = "DragCrane"
title = "Trolley and pendulum with quadratic payload drag"
source = "inline"
[coordinates]
x     = { unit = "m", doc = "trolley" }
theta = { unit = "rad", domain = "abs(theta) < pi/2", doc = "swing" }
[parameters]
m_t = { value = 10, unit = "kg", doc = "trolley mass" }
m_p = { value = 50, unit = "kg", doc = "payload mass" }
L   = { value = 3, unit = "m", doc = "rope length" }
g   = { value = 9.81, unit = "m/s^2", doc = "gravity" }
c_d = { value = 0.8, unit = "N s^2/m^2", doc = "drag coefficient" }
w   = { value = 0, unit = "m/s", doc = "wind speed along x" }
[inputs]
F = { unit = "N", min = -500, max = 500, doc = "trolley drive" }
[let]
p = "[x + L*sin(theta), 0, -L*cos(theta)]"
v = "dt(p) - [w, 0, 0]"
[energy]
T = "m_t/2*dot(x)^2 + m_p/2*norm2(dt(p))"
V = "m_p*g*p[2]"
[forces.drive]
on = "x"
force = "F"
[forces.drag_root]
at = "p"
force = "-c_d/2*sqrt(norm2(v))*v"
[forces.drag_norm]
at = "p"
force = "-c_d/2*norm(v)*v"
"#
);

#[test]
fn quadratic_drag_is_finite_at_rest_and_its_derivatives_match_finite_differences() {
    use drag_crane::DragCrane;
    let p = DragCrane::default_params();
    let u = [0.0];
    // at rest: drag and its derivative by q̇ vanish (|v| v has derivative 2|v| = 0)
    for q in [SVector::from([0.0, 0.0]), SVector::from([1.5, 0.3])] {
        let rest = SVector::zeros();
        let tau = DragCrane::generalized_forces(&p, &q, &rest, &u).unwrap();
        let StateJacobians {
            by_coordinates: by_q,
            by_velocities: by_qd,
        } = DragCrane::generalized_forces_derivatives(&p, &q, &rest, &u).unwrap();
        assert!(tau.iter().all(|x| *x == 0.0), "{tau}");
        assert!(by_q.iter().chain(by_qd.iter()).all(|x| *x == 0.0));
    }
    // the hanging equilibrium linearises, with finite A and B
    let lin = DragCrane::linearize(
        &p,
        &SVector::zeros(),
        &SVector::zeros(),
        &nalgebra::DVector::from_element(1, 0.0),
    )
    .unwrap();
    assert!(lin.a.iter().chain(lin.b.iter()).all(|x| x.is_finite()));
    assert_eq!(lin.controllability_rank(), 4);
    // moving: ∂τ/∂q̇ against central differences of τ; the two drags add up to c_d |v| v
    let q = SVector::from([0.2, 0.4]);
    let qd = SVector::from([0.7, -1.1]);
    let StateJacobians {
        by_coordinates: _,
        by_velocities: by_qd,
    } = DragCrane::generalized_forces_derivatives(&p, &q, &qd, &u).unwrap();
    let h = 1e-6;
    for j in 0..2 {
        let mut step = SVector::<f64, 2>::zeros();
        step[j] = h;
        let plus = DragCrane::generalized_forces(&p, &q, &(qd + step), &u).unwrap();
        let minus = DragCrane::generalized_forces(&p, &q, &(qd - step), &u).unwrap();
        let fd = (plus - minus) / (2.0 * h);
        for i in 0..2 {
            assert!(
                (by_qd[(i, j)] - fd[i]).abs() < 1e-6,
                "{i} {j}: {} {}",
                by_qd[(i, j)],
                fd[i]
            );
        }
    }
    let l = 3.0_f64;
    let velocity = [qd[0] + l * q[1].cos() * qd[1], l * q[1].sin() * qd[1]];
    let speed = (velocity[0].powi(2) + velocity[1].powi(2)).sqrt();
    let tau = DragCrane::generalized_forces(&p, &q, &qd, &u).unwrap();
    // Q_x = F_x; F = −c_d |v| v with c_d = 0.8
    assert!((tau[0] + 0.8 * speed * velocity[0]).abs() < 1e-12, "{tau}");
}
