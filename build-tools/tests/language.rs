//! Language features end to end through parse → expand → derive, checked against results
//! worked out by hand.

use build_tools::derive::derive;
use build_tools::expand::expand;
use build_tools::parse::parse_model;

fn derived_mass_matrix(text: &str) -> Vec<Vec<String>> {
    let model = parse_model("models/test_model.toml", text).unwrap_or_else(|d| panic!("{d}"));
    let expanded = expand(&model).unwrap_or_else(|d| panic!("{d}"));
    let d = derive(&model, expanded).unwrap_or_else(|d| panic!("{d}"));
    d.mass_matrix
        .iter()
        .map(|row| row.iter().map(|p| d.algebra.display(p)).collect())
        .collect()
}

const HEADER: &str = "[model]\nname = \"Test\"\ntitle = \"t\"\nsource = \"s\"\n";

#[test]
fn a_slender_rod_integrates_to_its_moment_of_inertia() {
    let text = format!(
        "{HEADER}[coordinates]\ntheta = {{ unit = \"rad\", doc = \"swing\" }}\n\
         [parameters]\nrho = {{ value = 2, unit = \"kg/m\", doc = \"line density\" }}\n\
         l = {{ value = 3, unit = \"m\", doc = \"length\" }}\n\
         [let]\nu = \"[sin(theta), 0, -cos(theta)]\"\n\
         [energy]\nT = \"integrate(rho/2*norm2(dt(s*u)), s, 0, l)\"\nV = \"integrate(rho*9.81*s*u[2], s, 0, l)\"\n"
    );
    // ∫₀ˡ ρ s² ds = ρ l³ / 3
    assert_eq!(
        derived_mass_matrix(&text),
        vec![vec!["1/3*rho*l^3".to_owned()]]
    );
}

#[test]
fn derived_parameters_are_symbols_of_their_own() {
    let text = format!(
        "{HEADER}[coordinates]\nx = {{ unit = \"m\", doc = \"position\" }}\n\
         [parameters]\nh0 = {{ value = 3, unit = \"m\", doc = \"height\" }}\n\
         b = {{ value = 4, unit = \"m\", doc = \"width\" }}\n\
         [derived]\na = \"sqrt(h0^2 + b^2)\"\n\
         [energy]\nT = \"a/2*dot(x)^2\"\nV = \"0\"\n"
    );
    assert_eq!(derived_mass_matrix(&text), vec![vec!["a".to_owned()]]);
}

#[test]
fn integrands_must_be_polynomial_and_variables_fresh() {
    let bad = |t: &str| {
        let text = format!(
            "{HEADER}[coordinates]\nx = {{ unit = \"m\", doc = \"position\" }}\n\
             [parameters]\nl = {{ value = 3, unit = \"m\", doc = \"length\" }}\n\
             [energy]\nT = \"{t}\"\nV = \"0\"\n"
        );
        let model = parse_model("models/test_model.toml", &text).unwrap();
        match expand(&model) {
            Ok(_) => panic!("accepted {t}"),
            Err(d) => d.message,
        }
    };
    assert!(bad("integrate(sin(s)*dot(x)^2, s, 0, l)").contains("not a polynomial in `s`"));
    assert!(bad("integrate(dot(x)^2/s, s, 1, l)").contains("not a polynomial in `s`"));
    assert!(bad("integrate(dot(x)^2, x, 0, l)").contains("fresh name"));
    assert!(bad("integrate(dot(x)^2, 2, 0, l)").contains("name of the integration variable"));
}

#[test]
fn rotations_compose_and_stay_orthogonal() {
    // |Rz(a) Ry(b) Rx(c) v|² = |v|², so T does not depend on the angles.
    let text = format!(
        "{HEADER}[coordinates]\na = {{ unit = \"rad\", doc = \"a\" }}\nb = {{ unit = \"rad\", doc = \"b\" }}\n\
         c = {{ unit = \"rad\", doc = \"c\" }}\nx = {{ unit = \"m\", doc = \"x\" }}\n\
         [let]\nR = \"Rz(a)*Ry(b)*Rx(c)\"\nv = \"R*[dot(x), 0, 0]\"\nI = \"transpose(R)*R\"\n\
         [energy]\nT = \"norm2(v)/2 + inner(I[0], [1, 0, 0])*dot(a)^2/2 + dot(b)^2/2 + dot(c)^2/2\"\nV = \"0\"\n"
    );
    let m = derived_mass_matrix(&text);
    let identity: Vec<Vec<String>> = (0..4)
        .map(|i| {
            (0..4)
                .map(|j| if i == j { "1" } else { "0" }.to_owned())
                .collect()
        })
        .collect();
    assert_eq!(m, identity);
}
