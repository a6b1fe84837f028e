//! The generated code against an independent derivation: `build-tools/casadi/crosscheck.py`
//! reads the same model files with its own parser, derives M, C, G, Ṁ, the inverse dynamics
//! ID = M q̈ + C q̇ + G and its Jacobians ∂ID/∂q, ∂ID/∂q̇ with CasADi and writes the values at
//! sampled states (each with its own q̈) to `tests/fixtures/casadi/<model>.json`, with the
//! positions of the points a view draws (`[visual]`).
//!
//! Tolerance rule ([`crane_tests::checks::close`] with [`Scale::Reference`]): an entry
//! passes when |ours − CasADi| ≤ 1e-12 · s, where s is the largest absolute entry of that
//! quantity at that sample (at least 1). Near-zero entries are thereby compared at the
//! scale of their matrix, where rounding in a cancellation lives.

use crane_models::generated::MODELS;
use crane_tests::checks::{Scale, close};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::PathBuf;

#[derive(Deserialize)]
#[allow(non_snake_case)]
struct Sample {
    params: BTreeMap<String, f64>,
    q: Vec<f64>,
    qd: Vec<f64>,
    M: Vec<Vec<f64>>,
    C: Vec<Vec<f64>>,
    G: Vec<f64>,
    Mdot: Vec<Vec<f64>>,
    T: f64,
    V: f64,
    qdd: Vec<f64>,
    ID: Vec<f64>,
    /// Row i is ∂ID_i/∂q.
    dID_dq: Vec<Vec<f64>>,
    /// Row i is ∂ID_i/∂q̇.
    dID_dqd: Vec<Vec<f64>>,
    /// The inputs of this sample.
    u: Vec<f64>,
    /// B(q), N rows of m.
    B: Vec<Vec<f64>>,
    /// τ(q, q̇, u) = B u + Q − ∂D/∂q̇.
    tau: Vec<f64>,
    /// Row i is ∂τ_i/∂q.
    dtau_dq: Vec<Vec<f64>>,
    /// Row i is ∂τ_i/∂q̇.
    dtau_dqd: Vec<Vec<f64>>,
    /// D(q, q̇).
    D: f64,
    /// R(q) = ∂²D/∂q̇².
    R: Vec<Vec<f64>>,
    /// The positions of the view's points at q, [x, y, z] per point.
    visual: Vec<Vec<f64>>,
}

#[derive(Deserialize)]
struct Fixture {
    model: String,
    coordinates: Vec<String>,
    parameters: Vec<String>,
    inputs: Vec<String>,
    /// The names of the view's points, in order.
    visual_points: Vec<String>,
    samples: Vec<Sample>,
}

const TOLERANCE: f64 = 1e-12;

fn fixtures_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fixtures/casadi")
}

#[test]
fn every_model_has_a_fixture_and_every_fixture_a_model() {
    let mut fixture_ids: Vec<String> = std::fs::read_dir(fixtures_dir())
        .expect("fixtures directory")
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter_map(|n| n.strip_suffix(".json").map(str::to_owned))
        .collect();
    fixture_ids.sort();
    let mut model_ids: Vec<String> = MODELS.iter().map(|m| m.id().to_owned()).collect();
    model_ids.sort();
    assert_eq!(
        fixture_ids, model_ids,
        "run `python3 build-tools/casadi/crosscheck.py`"
    );
}

#[test]
fn generated_code_matches_casadi() {
    let mut failures = Vec::new();
    let mut compared = 0;
    for model in MODELS {
        let path = fixtures_dir().join(format!("{}.json", model.id()));
        let Ok(text) = std::fs::read_to_string(&path) else {
            continue;
        };
        let fixture: Fixture = serde_json::from_str(&text).expect("fixture parses");
        assert_eq!(fixture.model, model.id());
        let coords: Vec<&str> = model.coordinates().iter().map(|c| c.name).collect();
        assert_eq!(fixture.coordinates, coords, "{}: coordinates", model.id());
        let params: Vec<&str> = model.parameters().iter().map(|p| p.name).collect();
        assert_eq!(fixture.parameters, params, "{}: parameters", model.id());
        let inputs: Vec<&str> = model.inputs().iter().map(|i| i.name).collect();
        assert_eq!(fixture.inputs, inputs, "{}: inputs", model.id());
        let points = model.visual_scene().points;
        assert_eq!(
            fixture.visual_points,
            points,
            "{}: the view's points",
            model.id()
        );
        assert!(!fixture.samples.is_empty(), "{}: no samples", model.id());
        for (k, s) in fixture.samples.iter().enumerate() {
            let values: Vec<f64> = params.iter().map(|p| s.params[*p]).collect();
            let e = model
                .evaluate(&values, &s.q, &s.qd)
                .expect("sample inside the domain");
            let (id, by_q, by_qd) = model
                .inverse_dynamics_derivatives(&values, &s.q, &s.qd, &s.qdd)
                .expect("sample inside the domain");
            let forces = model
                .evaluate_forces(&values, &s.q, &s.qd, &s.u)
                .expect("sample inside the domain");
            let flat = |m: &[Vec<f64>]| m.concat();
            let visual = model
                .visual_positions(&values, &s.q)
                .expect("one value per coordinate");
            let results = [
                // one column per point: the same order as CasADi's [x, y, z] per point
                close(
                    "visual",
                    visual.as_slice(),
                    &flat(&s.visual),
                    TOLERANCE,
                    Scale::Reference,
                ),
                close(
                    "B",
                    &forces.input_matrix,
                    &flat(&s.B),
                    TOLERANCE,
                    Scale::Reference,
                ),
                close(
                    "tau",
                    forces.generalized_forces.as_slice(),
                    &s.tau,
                    TOLERANCE,
                    Scale::Reference,
                ),
                close(
                    "dtau_dq",
                    &forces.by_coordinates,
                    &flat(&s.dtau_dq),
                    TOLERANCE,
                    Scale::Reference,
                ),
                close(
                    "dtau_dqd",
                    &forces.by_velocities,
                    &flat(&s.dtau_dqd),
                    TOLERANCE,
                    Scale::Reference,
                ),
                close("D", &forces.dissipation, &s.D, TOLERANCE, Scale::Reference),
                close(
                    "R",
                    &forces.damping_matrix,
                    &flat(&s.R),
                    TOLERANCE,
                    Scale::Reference,
                ),
                close(
                    "M",
                    &e.mass_matrix,
                    &flat(&s.M),
                    TOLERANCE,
                    Scale::Reference,
                ),
                close(
                    "C",
                    &e.coriolis_matrix,
                    &flat(&s.C),
                    TOLERANCE,
                    Scale::Reference,
                ),
                close("G", &e.gravity_vector, &s.G, TOLERANCE, Scale::Reference),
                close(
                    "Mdot",
                    &e.mass_matrix_dot,
                    &flat(&s.Mdot),
                    TOLERANCE,
                    Scale::Reference,
                ),
                close("T", &e.kinetic_energy, &s.T, TOLERANCE, Scale::Reference),
                close("V", &e.potential_energy, &s.V, TOLERANCE, Scale::Reference),
                close("ID", &id, &s.ID, TOLERANCE, Scale::Reference),
                close(
                    "dID_dq",
                    &by_q,
                    &flat(&s.dID_dq),
                    TOLERANCE,
                    Scale::Reference,
                ),
                close(
                    "dID_dqd",
                    &by_qd,
                    &flat(&s.dID_dqd),
                    TOLERANCE,
                    Scale::Reference,
                ),
            ];
            for r in results {
                if let Err(msg) = r {
                    failures.push(format!("{} sample {k}: {msg}", model.id()));
                }
            }
            compared += 1;
        }
    }
    assert!(compared > 0, "no fixture samples compared");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
