//! A tower crane that is in no paper: slewing jib, trolley along the jib, and a load on a
//! rope of fixed length swinging in two angles. Defined inline, derived at compile time,
//! evaluated here; `cargo run -p inline-crane` prints M, C, G at one state and checks that
//! Ṁ − 2C is skew-symmetric there.

use crane_models::LagrangianModel;
use crane_models::runtime::MassCoriolisGravity;
use nalgebra::SVector;

crane_derive::model!(tower_crane {
    [model]
    name = "TowerCrane"
    title = "Tower crane: slewing jib, trolley, spherical load pendulum"
    source = "example model"

    [coordinates]
    slew    = { unit = "rad", actuated = true, doc = "jib angle about the vertical tower axis" }
    r       = { unit = "m",   actuated = true, domain = "r > 0", doc = "trolley distance from the tower axis" }
    swing_r = { unit = "rad", domain = "abs(swing_r) < pi/2", doc = "rope angle in the jib plane" }
    swing_t = { unit = "rad", domain = "abs(swing_t) < pi/2", doc = "rope angle across the jib plane" }

    [parameters]
    J_jib = { value = 4.0e4, unit = "kg m^2", doc = "jib moment of inertia about the tower axis" }
    m_t   = { value = 500,   unit = "kg",     doc = "trolley mass" }
    m     = { value = 2000,  unit = "kg",     doc = "load mass" }
    l     = { value = 15,    unit = "m",      doc = "rope length" }
    g     = { value = 9.81,  unit = "m/s^2",  doc = "gravity" }

    [let]
    R = "Rz(slew)"
    trolley = "R*[r, 0, 0]"
    load = "trolley + l*R*Ry(swing_r)*Rx(swing_t)*[0, 0, -1]"

    [energy]
    T = "J_jib/2*dot(slew)^2 + m_t/2*norm2(dt(trolley)) + m/2*norm2(dt(load))"
    V = "m*g*load[2]"
});

use tower_crane::TowerCrane;

fn main() {
    let p = TowerCrane::default_params();
    let q = SVector::from([0.3, 12.0, 0.05, -0.02]);
    let qd = SVector::from([0.1, 0.5, -0.2, 0.1]);
    let MassCoriolisGravity {
        mass_matrix: m,
        coriolis_matrix: c,
        gravity_vector: g,
    } = TowerCrane::mass_coriolis_gravity(&p, &q, &qd);
    println!("coordinates: {:?}", TowerCrane::coordinate_names());
    println!("M = {m}C = {c}G = {g}");
    let n = TowerCrane::mass_matrix_dot(&p, &q, &qd) - c * 2.0;
    let asymmetry = (n + n.transpose()).amax();
    assert!(
        asymmetry <= 1e-9 * n.amax().max(1.0),
        "Ṁ − 2C is not skew-symmetric: {asymmetry}"
    );
    println!("Ṁ − 2C is skew-symmetric (largest |N + Nᵀ| = {asymmetry:e})");
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_inline_crane_has_the_structure_of_a_lagrangian_model() {
        let p = TowerCrane::default_params();
        for k in 0..20 {
            let t = k as f64 / 20.0;
            let q = SVector::from([t, 5.0 + 10.0 * t, 0.4 * (t - 0.5), -0.3 * t]);
            let qd = SVector::from([0.2 - t, 1.0, -t, 0.5]);
            let MassCoriolisGravity {
                mass_matrix: m,
                coriolis_matrix: c,
                gravity_vector: _,
            } = TowerCrane::mass_coriolis_gravity(&p, &q, &qd);
            assert!(m.cholesky().is_some(), "M is positive definite");
            let n = TowerCrane::mass_matrix_dot(&p, &q, &qd) - c * 2.0;
            assert!((n + n.transpose()).amax() <= 1e-9 * n.amax().max(1.0));
        }
        // hanging straight down under the trolley, the load's weight acts on no coordinate
        let g = TowerCrane::gravity_vector(&p, &SVector::from([0.7, 8.0, 0.0, 0.0]));
        assert!(g.amax() < 1e-9, "{g}");
    }
}
