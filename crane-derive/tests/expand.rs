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
