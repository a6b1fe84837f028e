//! The macro on a file and inline gives working models.

use crane_models::LagrangianModel;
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
    let lanes = PiSpring::params_from_values(&[Lanes::splat(2.0), Lanes::splat(3.0)]).unwrap();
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
