//! The `crane` binary as a user runs it: exit status, stdout and stderr of real invocations,
//! and the runtime's forward-dynamics errors the binary's messages build on.

use crane_models::generated::MODELS;
use crane_models::{Model, ModelError};
use serde_json::Value;
use std::process::Command;

mod common;
use common::crane;

fn model(id: &str) -> &'static dyn Model {
    MODELS.iter().copied().find(|m| m.id() == id).unwrap()
}

/// Equal to rounding: serde_json reads floats back to within an ulp or so.
fn assert_close(found: &[f64], expected: &[f64]) {
    assert_eq!(found.len(), expected.len());
    for (f, e) in found.iter().zip(expected) {
        assert!(
            (f - e).abs() <= 1e-14 * e.abs(),
            "{found:?} != {expected:?}"
        );
    }
}

fn keys(v: &Value) -> Vec<&str> {
    v.as_object().unwrap().keys().map(String::as_str).collect()
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

// ---------------------------------------------------------------------------------------------
// help

#[test]
fn help_describes_every_command() {
    for args in [&["--help"][..], &["-h"], &["help"]] {
        let out = crane(args);
        let text = out.ok();
        for line in [
            "list       Print the id of every model",
            "show       Describe a model",
            "eval       Print M, C, G, Mdot",
            "linearize  Print A, B and the controllability rank",
            "simulate   Run scenario files",
            "optimize   Solve an optimal-control problem",
            "sweep      Run sweep files on all cores",
            "laws       List the control laws",
        ] {
            assert!(
                text.contains(line),
                "`crane {args:?}` lacks {line:?}:\n{text}"
            );
        }
    }
}

#[test]
fn help_of_each_command_describes_its_flags() {
    let expected: &[(&str, &[&str])] = &[
        ("list", &["Print the id of every model"]),
        (
            "show",
            &[
                "<MODEL>",
                "Model id, as printed by `crane list`",
                "--json",
                "JSON object",
            ],
        ),
        (
            "eval",
            &[
                "<MODEL>",
                "--q <V1,V2,...>",
                "Generalized coordinates q",
                "--qd <V1,V2,...>",
                "Generalized velocities",
                "--param <NAME=VALUE>",
                "Override one parameter's default",
                "--u <V1,... | NAME=V,...>",
                "`inputs`",
                "B (N rows",
                "tau = B u",
                "qdd",
            ],
        ),
        (
            "linearize",
            &[
                "<MODEL>",
                "--q <V1,V2,...>",
                "Coordinates q of the equilibrium",
                "--u <V1,... | NAME=V,...>",
                "Inputs u, in `crane show` order",
                "--param <NAME=VALUE>",
            ],
        ),
    ];
    for (command, phrases) in expected {
        for out in [crane(&[command, "--help"]), crane(&["help", command])] {
            let text = out.ok();
            for phrase in *phrases {
                assert!(
                    text.contains(phrase),
                    "`{command}` help lacks {phrase:?}:\n{text}"
                );
            }
        }
    }
}

#[test]
fn no_command_is_an_error_that_shows_the_commands() {
    let out = crane(&[]);
    assert_eq!(out.code, 2);
    assert!(
        out.stderr.contains("Usage: crane <COMMAND>"),
        "{}",
        out.stderr
    );
    assert!(out.stderr.contains("linearize"), "{}", out.stderr);
}

#[test]
fn unknown_command_and_unknown_flag_are_errors() {
    assert!(crane(&["frobnicate"]).fails().contains("frobnicate"));
    let out = crane(&["eval", "simple_pendulum", "--q", "0", "--x", "1"]);
    assert!(out.fails().contains("--x"), "{}", out.stderr);
}

// ---------------------------------------------------------------------------------------------
// list

#[test]
fn list_prints_every_model_id_on_its_own_line() {
    let out = crane(&["list"]);
    let ids: Vec<&str> = out.ok().lines().collect();
    let expected: Vec<&str> = MODELS.iter().map(|m| m.id()).collect();
    assert_eq!(ids, expected);
}

// ---------------------------------------------------------------------------------------------
// eval

#[test]
fn eval_takes_unquoted_negative_values_and_keeps_its_keys() {
    let out = crane(&[
        "eval",
        "overhead_crane_3d",
        "--q",
        "-0.1,-0.2,0.3,-0.4",
        "--qd",
        "-1e-3,0,0,0",
        "--param",
        "m_p=100",
    ]);
    let v = out.json();
    assert_eq!(
        keys(&v),
        [
            "model",
            "coordinates",
            "q",
            "qd",
            "params",
            "M",
            "C",
            "G",
            "Mdot",
            "T",
            "V",
            "inputs",
            "u",
            "B",
            "tau",
            "qdd"
        ]
    );
    assert_eq!(v["model"], "overhead_crane_3d");
    assert_eq!(numbers(&v["q"]), [-0.1, -0.2, 0.3, -0.4]);
    assert_eq!(numbers(&v["qd"]), [-1e-3, 0.0, 0.0, 0.0]);
    assert_eq!(v["params"]["m_p"], 100.0);

    let m = model("overhead_crane_3d");
    let mut params: Vec<f64> = m.parameters().iter().map(|p| p.default).collect();
    let index = m.parameters().iter().position(|p| p.name == "m_p").unwrap();
    params[index] = 100.0;
    let e = m
        .evaluate(&params, &[-0.1, -0.2, 0.3, -0.4], &[-1e-3, 0.0, 0.0, 0.0])
        .unwrap();
    let row: Vec<f64> = e.mass_matrix.row(0).iter().copied().collect();
    assert_close(&numbers(&v["M"][0]), &row);
    assert_close(&numbers(&v["G"]), e.gravity_vector.as_slice());
    assert_close(&[v["T"].as_f64().unwrap()], &[e.kinetic_energy]);
    assert_close(&[v["V"].as_f64().unwrap()], &[e.potential_energy]);
}

#[test]
fn eval_without_qd_is_at_rest() {
    let v = crane(&["eval", "simple_pendulum", "--q", "0.5"]).json();
    assert_eq!(numbers(&v["qd"]), [0.0]);
    assert_eq!(v["T"], 0.0);
}

#[test]
fn eval_refuses_an_overflowing_kinetic_energy() {
    let out = crane(&[
        "eval",
        "overhead_crane_3d",
        "--q",
        "0,0,0,0",
        "--qd",
        "1e200,0,0,0",
    ]);
    let stderr = out.fails();
    assert!(
        stderr.contains("T is not finite"),
        "the message names T: {stderr}"
    );
}

#[test]
fn eval_names_every_quantity_that_overflows() {
    let out = crane(&[
        "eval",
        "overhead_crane_3d",
        "--q",
        "0,0,0.3,0",
        "--param",
        "R=1e200",
    ]);
    // m_p R² is computed once per parameter set and overflows; Ṁ at q̇ = 0 is that times
    // zero, NaN, so Ṁ is named with M and C
    assert!(
        out.fails().contains("M, C and Mdot are not finite"),
        "{}",
        out.stderr
    );
    let out = crane(&[
        "eval",
        "overhead_crane_3d",
        "--q",
        "0,0,0.3,0",
        "--param",
        "m_p=1e200",
        "--param",
        "g=1e200",
    ]);
    assert!(
        out.fails().contains("G and V are not finite"),
        "{}",
        out.stderr
    );
}

#[test]
fn eval_refuses_states_outside_the_domain_and_wrong_lengths() {
    let out = crane(&["eval", "simple_pendulum", "--q", "4"]);
    assert!(
        out.fails().contains("outside its domain `abs(theta) < pi`"),
        "{}",
        out.stderr
    );
    let out = crane(&["eval", "overhead_crane_3d", "--q", "0,0"]);
    assert!(
        out.fails().contains("expected 4 values for q, found 2"),
        "{}",
        out.stderr
    );
    let out = crane(&["eval", "overhead_crane_3d", "--q", "0,0,0,0", "--qd", "0"]);
    assert!(
        out.fails().contains("expected 4 values for qd, found 1"),
        "{}",
        out.stderr
    );
}

#[test]
fn eval_needs_q() {
    let out = crane(&["eval", "simple_pendulum"]);
    assert!(out.fails().contains("--q <V1,V2,...>"), "{}", out.stderr);
}

#[test]
fn values_must_be_finite_numbers() {
    for bad in ["abc", "1e400", "nan", "inf", "1,,2"] {
        let out = crane(&["eval", "simple_pendulum", "--q", bad]);
        assert!(
            out.fails().contains("is not a finite number"),
            "{bad}: {}",
            out.stderr
        );
    }
}

// ---------------------------------------------------------------------------------------------
// repeated flags and --param

#[test]
fn a_repeated_flag_is_an_error() {
    let cases: &[&[&str]] = &[
        &["eval", "simple_pendulum", "--q", "1", "--q", "2"],
        &[
            "eval",
            "simple_pendulum",
            "--q",
            "1",
            "--qd",
            "0",
            "--qd",
            "1",
        ],
        &["linearize", "simple_pendulum", "--q", "0", "--q", "0"],
        &["linearize", "overhead_crane_3d", "--u", "0,0", "--u", "0,0"],
        &["show", "simple_pendulum", "--json", "--json"],
    ];
    for args in cases {
        let out = crane(args);
        assert!(
            out.fails().contains("cannot be used multiple times"),
            "{args:?}: {}",
            out.stderr
        );
    }
}

#[test]
fn the_same_param_twice_is_an_error() {
    for command in ["eval", "linearize"] {
        let out = crane(&[
            command,
            "simple_pendulum",
            "--q",
            "0",
            "--param",
            "m=1",
            "--param",
            "m=2",
        ]);
        assert!(
            out.fails().contains("--param m is given more than once"),
            "{}",
            out.stderr
        );
    }
}

#[test]
fn params_with_different_names_may_repeat() {
    let v = crane(&[
        "eval",
        "simple_pendulum",
        "--q",
        "0.5",
        "--param",
        "m=2",
        "--param",
        "L=-3",
        "--param",
        "g=1.5",
    ])
    .json();
    assert_eq!(
        v["params"],
        serde_json::json!({ "m": 2.0, "L": -3.0, "g": 1.5 })
    );
}

#[test]
fn a_malformed_or_unknown_param_is_an_error() {
    let out = crane(&["eval", "simple_pendulum", "--q", "0", "--param", "m"]);
    assert!(
        out.fails().contains("takes NAME=VALUE, found `m`"),
        "{}",
        out.stderr
    );
    let out = crane(&["eval", "simple_pendulum", "--q", "0", "--param", "m=1,2"]);
    assert!(out.fails().contains("m takes one number"), "{}", out.stderr);
    let out = crane(&["eval", "simple_pendulum", "--q", "0", "--param", "m=x"]);
    assert!(
        out.fails().contains("`x` is not a finite number"),
        "{}",
        out.stderr
    );
    let out = crane(&["eval", "simple_pendulum", "--q", "0", "--param", "mass=1"]);
    assert!(
        out.fails()
            .contains("`simple_pendulum` has no parameter `mass`; parameters: m, L, g"),
        "{}",
        out.stderr
    );
}

#[test]
fn an_unknown_model_lists_the_known_ones() {
    let all: Vec<&str> = MODELS.iter().map(|m| m.id()).collect();
    let expected = format!("unknown model `crane9`; models: {}", all.join(", "));
    for args in [
        &["eval", "crane9", "--q", "0"][..],
        &["linearize", "crane9"],
        &["show", "crane9"],
        &["show", "crane9", "--json"],
    ] {
        let out = crane(args);
        assert!(out.fails().contains(&expected), "{args:?}: {}", out.stderr);
    }
}

// ---------------------------------------------------------------------------------------------
// linearize

#[test]
fn linearize_keeps_its_keys_and_finds_full_rank() {
    let v = crane(&["linearize", "overhead_crane_3d"]).json();
    assert_eq!(
        keys(&v),
        [
            "model",
            "coordinates",
            "state",
            "inputs",
            "equilibrium",
            "acceleration",
            "params",
            "A",
            "B",
            "controllability_rank",
            "state_dimension"
        ]
    );
    assert_eq!(v["controllability_rank"], 8);
    assert_eq!(v["state_dimension"], 8);
    assert_eq!(v["inputs"], serde_json::json!(["x", "y"]));
}

#[test]
fn linearize_at_a_given_equilibrium() {
    let v = crane(&[
        "linearize",
        "overhead_crane_3d",
        "--q",
        "1,-2,0,0",
        "--u",
        "0,0",
    ])
    .json();
    assert_eq!(numbers(&v["equilibrium"]["q"]), [1.0, -2.0, 0.0, 0.0]);
    assert_eq!(numbers(&v["equilibrium"]["u"]), [0.0, 0.0]);
}

/// Inputs by name: the winch torque reaches the rope length through −1/r_d, friction and
/// drag act with the inputs at rest, and an unknown name is refused with the list.
#[test]
fn eval_takes_inputs_by_name_and_prints_the_input_map() {
    let v = crane(&[
        "eval",
        "overhead_crane_winch",
        "--q",
        "0,0,2,0,0",
        "--u",
        "tau_w=2",
        "--param",
        "w_x=0",
    ])
    .json();
    assert_eq!(v["inputs"], serde_json::json!(["F_x", "F_y", "tau_w"]));
    assert_eq!(numbers(&v["u"]), [0.0, 0.0, 2.0]);
    let r_d = 0.05;
    assert_eq!(numbers(&v["B"][2]), [0.0, 0.0, -1.0 / r_d]);
    let tau = numbers(&v["tau"]);
    assert!((tau[2] + 2.0 / r_d).abs() < 1e-12, "{tau:?}");
    assert!(
        tau.iter()
            .enumerate()
            .all(|(i, t)| i == 2 || t.abs() < 1e-12),
        "{tau:?}"
    );
    let out = crane(&[
        "eval",
        "overhead_crane_winch",
        "--q",
        "0,0,2,0,0",
        "--u",
        "F_z=1",
    ]);
    assert!(
        out.fails().contains("its inputs are: F_x, F_y, tau_w"),
        "{}",
        out.stderr
    );
    let out = crane(&[
        "eval",
        "overhead_crane_winch",
        "--q",
        "0,0,2,0,0",
        "--u",
        "1,2",
    ]);
    assert!(out.fails().contains("--u has 2 values"), "{}", out.stderr);
}

/// Three inputs for five coordinates: the equilibrium input is found by least squares, and
/// the wind's drag on the hanging payload is a force no input can balance.
#[test]
fn linearize_solves_the_equilibrium_input_by_least_squares() {
    let v = crane(&[
        "linearize",
        "overhead_crane_winch",
        "--q",
        "0,0,2,0,0",
        "--param",
        "w_x=0",
    ])
    .json();
    let u = numbers(&v["equilibrium"]["u"]);
    // the winch holds the payload: tau_w = −r_d · G_l = r_d m_p g
    let (r_d, m_p, g) = (0.05, 5.0, 9.81);
    assert!((u[2] - r_d * m_p * g).abs() < 1e-9, "{u:?}");
    assert!(u[0].abs() < 1e-12 && u[1].abs() < 1e-12, "{u:?}");
    let windy = crane(&["linearize", "overhead_crane_winch", "--q", "0,0,2,0,0"]);
    let message = windy.fails();
    assert!(
        message.contains("is not an equilibrium") && message.contains("alpha"),
        "{message}"
    );
}

#[test]
fn linearize_refuses_a_point_that_is_not_an_equilibrium() {
    let out = crane(&["linearize", "overhead_crane_3d", "--q", "0,0,0.3,0"]);
    assert!(
        out.fails().contains("is not an equilibrium"),
        "{}",
        out.stderr
    );
}

#[test]
fn linearize_refuses_non_finite_results() {
    let cases: &[(&[&str], &str)] = &[
        (&["--param", "R=1e200"], "M is not finite"),
        (
            &[
                "--param",
                "m_p=1e200",
                "--param",
                "g=1e200",
                "--q",
                "0,0,0.3,0",
            ],
            "G is not finite",
        ),
    ];
    for (extra, message) in cases {
        let mut args = vec!["linearize", "overhead_crane_3d"];
        args.extend_from_slice(extra);
        let out = crane(&args);
        assert!(out.fails().contains(message), "{args:?}: {}", out.stderr);
    }
    let out = crane(&[
        "linearize",
        "simple_pendulum",
        "--param",
        "g=1e300",
        "--param",
        "L=1e-10",
    ]);
    // q̈ is finite, its derivative by q overflows (g/L = 1e310) and is named
    assert!(
        out.fails().contains("∂q̈/∂q is not finite"),
        "{}",
        out.stderr
    );
}

#[test]
fn linearize_about_a_moving_state() {
    // the swing of a spherical pendulum about φ_y = 0.3 at φ̇_x = 1: ∂q̈/∂q̇ is nonzero
    let v = crane(&[
        "linearize",
        "spherical_pendulum",
        "--q",
        "0.2,0.3",
        "--qd",
        "1,-0.5",
    ]);
    let v = v.json();
    assert!(v.get("equilibrium").is_none());
    assert_eq!(v["point"]["qd"], serde_json::json!([1.0, -0.5]));
    let a = &v["A"];
    let velocity_block: f64 = (2..4)
        .flat_map(|i| (2..4).map(move |j| (i, j)))
        .map(|(i, j)| a[i][j].as_f64().unwrap().abs())
        .sum();
    assert!(velocity_block > 1e-3, "{a}");
    assert!(v["acceleration"][0].as_f64().unwrap().abs() > 1e-3);
}

#[test]
fn linearize_ends_when_powers_of_a_huge_a_overflow() {
    // A is finite (entries near 1e292) but A^k B is not: the rank must still come back.
    let v = crane(&[
        "linearize",
        "overhead_crane_3d",
        "--param",
        "g=1e300",
        "--param",
        "R=1e-10",
    ])
    .json();
    assert!(v["controllability_rank"].as_u64().unwrap() <= 8);
}

// ---------------------------------------------------------------------------------------------
// show

#[test]
fn show_prints_the_model_as_aligned_text() {
    let m = model("overhead_crane_3d");
    let out = crane(&["show", "overhead_crane_3d"]);
    let text = out.ok();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], m.title());
    assert!(lines.contains(&"id      overhead_crane_3d"), "{text}");
    assert!(lines.contains(&"type    OverheadCrane3d"), "{text}");
    assert!(
        lines.contains(&format!("source  {}", m.source()).as_str()),
        "{text}"
    );

    let header = lines
        .iter()
        .position(|l| l.trim_start().starts_with("name") && l.contains("driven by"))
        .expect("a coordinate table");
    assert_eq!(lines[header - 1], "coordinates");
    let columns = ["unit", "domain", "driven by", "doc"].map(|c| lines[header].find(c).unwrap());
    for (row, c) in lines[header + 1..].iter().zip(m.coordinates()) {
        let domain = if c.domain.text.is_empty() {
            "unbounded"
        } else {
            c.domain.text
        };
        // the shorthand `actuated = true` names the input after its coordinate
        let driven = if c.actuated { c.name } else { "-" };
        for (column, cell) in columns.iter().zip([c.unit, domain, driven, c.doc]) {
            assert_eq!(&row[*column..*column + cell.len()], cell, "row {row:?}");
        }
        assert_eq!(row[..columns[0]].trim(), c.name);
    }

    let header = lines
        .iter()
        .position(|l| l.trim_start().starts_with("name") && l.contains("default"))
        .expect("a parameter table");
    assert_eq!(lines[header - 1], "parameters");
    let columns = ["unit", "default", "doc"].map(|c| lines[header].find(c).unwrap());
    let rows = &lines[header + 1..];
    assert_eq!(rows.len(), m.parameters().len());
    for (row, p) in rows.iter().zip(m.parameters()) {
        let default = p.default.to_string();
        for (column, cell) in columns.iter().zip([p.unit, default.as_str(), p.doc]) {
            assert_eq!(&row[*column..*column + cell.len()], cell, "row {row:?}");
        }
        assert_eq!(row[..columns[0]].trim(), p.name);
    }
    assert!(
        text.lines().all(|l| l == l.trim_end()),
        "no trailing spaces"
    );
}

#[test]
fn show_marks_bounded_and_unbounded_domains_and_actuation() {
    let out = crane(&["show", "overhead_crane_3d"]);
    let text = out.ok();
    let row = |text: &str, name: &str| {
        text.lines()
            .find(|l| l.split_whitespace().next() == Some(name))
            .unwrap_or_else(|| panic!("no row {name}: {text}"))
            .split_whitespace()
            .map(str::to_owned)
            .collect::<Vec<_>>()
    };
    assert_eq!(row(text, "x")[..4], ["x", "m", "unbounded", "x"]);
    assert_eq!(row(text, "alpha")[..2], ["alpha", "rad"]);
    assert!(row(text, "alpha").contains(&"-".to_owned()));
    assert!(text.contains("abs(alpha) < pi"), "{text}");
    // a model with [inputs]: the coordinates they drive (models/overhead_crane_winch.toml:
    // F_x on x, F_y on y, the winch torque on the rope length) and the inputs with bounds
    let winch = crane(&["show", "overhead_crane_winch"]);
    let text = winch.ok();
    assert_eq!(row(text, "x")[3], "F_x");
    assert_eq!(row(text, "y")[3], "F_y");
    assert!(row(text, "l").contains(&"tau_w".to_owned()));
    assert!(row(text, "beta").contains(&"-".to_owned()));
    assert!(text.contains("inputs (the order of --u)"), "{text}");
    assert_eq!(row(text, "tau_w")[..5], ["tau_w", "N", "m", "-10", "10"]);
    assert_eq!(row(text, "F_x")[..4], ["F_x", "N", "-200", "200"]);
}

#[test]
fn show_json_matches_the_model_for_every_model() {
    for m in MODELS {
        let v = crane(&["show", m.id(), "--json"]).json();
        assert_eq!(
            keys(&v),
            [
                "id",
                "title",
                "type",
                "source",
                "coordinates",
                "inputs",
                "parameters"
            ]
        );
        assert_eq!(v["id"], m.id());
        assert_eq!(v["title"], m.title());
        assert_eq!(v["type"], m.name());
        assert_eq!(v["source"], m.source());
        let coordinates = v["coordinates"].as_array().unwrap();
        assert_eq!(coordinates.len(), m.coordinates().len());
        for (j, c) in coordinates.iter().zip(m.coordinates()) {
            assert_eq!(
                keys(j),
                ["name", "unit", "domain", "actuated", "driven_by", "doc"]
            );
            assert_eq!(j["name"], c.name);
            assert_eq!(j["unit"], c.unit);
            if c.actuated {
                assert_eq!(j["actuated"], true);
                assert_eq!(j["driven_by"], serde_json::json!([c.name]));
            }
            assert_eq!(
                j["actuated"],
                !j["driven_by"].as_array().unwrap().is_empty()
            );
            assert_eq!(j["doc"], c.doc);
            if c.domain.text.is_empty() {
                assert_eq!(j["domain"], Value::Null, "{}", c.name);
            } else {
                assert_eq!(j["domain"]["text"], c.domain.text);
                assert_eq!(j["domain"]["lower"].as_f64(), c.domain.lower);
                assert_eq!(j["domain"]["upper"].as_f64(), c.domain.upper);
                assert_eq!(j["domain"]["lower_inclusive"], c.domain.lower_inclusive);
                assert_eq!(j["domain"]["upper_inclusive"], c.domain.upper_inclusive);
            }
        }
        let inputs = v["inputs"].as_array().unwrap();
        assert_eq!(inputs.len(), m.inputs().len());
        for (j, i) in inputs.iter().zip(m.inputs()) {
            assert_eq!(keys(j), ["name", "unit", "min", "max", "doc"]);
            assert_eq!(j["name"], i.name);
            assert_eq!(j["min"].as_f64(), i.min);
            assert_eq!(j["max"].as_f64(), i.max);
        }
        let parameters = v["parameters"].as_array().unwrap();
        assert_eq!(parameters.len(), m.parameters().len());
        for (j, p) in parameters.iter().zip(m.parameters()) {
            assert_eq!(keys(j), ["name", "unit", "default", "doc"]);
            assert_eq!(j["name"], p.name);
            assert_eq!(j["unit"], p.unit);
            assert_eq!(j["default"].as_f64().unwrap(), p.default);
            assert_eq!(j["doc"], p.doc);
        }
    }
}

#[test]
fn every_model_shows_as_text() {
    for m in MODELS {
        let out = crane(&["show", m.id()]);
        let text = out.ok();
        assert!(text.starts_with(m.title()), "{text}");
        for c in m.coordinates() {
            assert!(text.contains(c.doc), "{}: {}", m.id(), c.name);
        }
        for p in m.parameters() {
            assert!(text.contains(p.doc), "{}: {}", m.id(), p.name);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// forward dynamics: which error for which overflow

fn defaults(m: &dyn Model) -> Vec<f64> {
    m.parameters().iter().map(|p| p.default).collect()
}

fn with(m: &dyn Model, name: &str, value: f64) -> Vec<f64> {
    let mut p = defaults(m);
    p[m.parameters().iter().position(|i| i.name == name).unwrap()] = value;
    p
}

#[test]
fn forward_dynamics_names_the_quantity_that_overflows() {
    let crane3d = model("overhead_crane_3d");
    let rest = [0.0; 4];
    let q = [0.0, 0.0, 0.3, 0.1];
    let not_finite = |quantity| Err(ModelError::NotFinite { quantity });

    // C q̇ is quadratic in q̇: 1e200 overflows it while M, G and τ stay finite.
    let fast = [0.0, 0.0, 1e200, 0.0];
    let p = defaults(crane3d);
    assert_eq!(
        crane3d.forward_dynamics(&p, &q, &fast, &rest),
        not_finite("C q̇")
    );

    // g enters G but not M.
    let p = with(crane3d, "g", 1e308);
    assert_eq!(
        crane3d.forward_dynamics(&p, &q, &rest, &rest),
        not_finite("G")
    );

    let p = defaults(crane3d);
    let tau = [f64::INFINITY, 0.0, 0.0, 0.0];
    assert_eq!(
        crane3d.forward_dynamics(&p, &q, &rest, &tau),
        not_finite("τ")
    );

    // Each term finite, their difference not: τ = 1.5e308 against G = -1.5e308.
    let pendulum = model("simple_pendulum");
    let p = with(pendulum, "g", 1.5e308);
    let down = [-std::f64::consts::FRAC_PI_2];
    assert_eq!(
        pendulum.forward_dynamics(&p, &down, &[0.0], &[1.5e308]),
        not_finite("τ − C q̇ − G")
    );

    // M = m L² = 1e-300 is positive definite; q̈ = τ / M overflows.
    let p = with(pendulum, "m", 1e-300);
    assert_eq!(
        pendulum.forward_dynamics(&p, &[0.0], &[0.0], &[1e10]),
        not_finite("q̈")
    );
}

#[test]
fn forward_dynamics_keeps_mass_matrix_errors_for_m() {
    let crane3d = model("overhead_crane_3d");
    let q = [0.0, 0.0, 0.3, 0.1];
    let p = with(crane3d, "R", 1e200);
    assert_eq!(
        crane3d.forward_dynamics(&p, &q, &[0.0; 4], &[0.0; 4]),
        Err(ModelError::MassMatrixNotPositiveDefinite)
    );
    // m = 0 leaves M singular.
    let pendulum = model("simple_pendulum");
    let p = with(pendulum, "m", 0.0);
    assert_eq!(
        pendulum.forward_dynamics(&p, &[0.0], &[0.0], &[0.0]),
        Err(ModelError::MassMatrixNotPositiveDefinite)
    );
}

#[test]
fn not_finite_says_which_quantity() {
    let e = ModelError::NotFinite { quantity: "C q̇" };
    assert_eq!(
        e.to_string(),
        "C q̇ is not finite (overflow or NaN) at this state"
    );
}

// ---------------------------------------------------------------------------------------------
// simulate

fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("crane-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

const OVER_THE_TOP: &str = r#"title = "a pendulum started fast enough to go over the top"
model = "simple_pendulum"

[source]
paper = "none"
section = "none"
figure = "none"

[initial]
qd = { theta = 8.0 }

[simulation]
duration = 5.0
integrator = "dopri5"
rtol = 1e-9
atol = 1e-11
output_step = 0.01
"#;

#[test]
fn simulate_writes_the_trajectory_summary_and_plot_and_is_quiet_in_a_pipe() {
    let out = scratch("laus");
    let scenario = LAUS_FIG4;
    let run = crane(&["simulate", scenario, "--out", out.to_str().unwrap()]);
    let listed = run.ok();
    assert_eq!(listed.lines().count(), 3, "{listed}");
    let csv = std::fs::read_to_string(out.join("overhead_crane_3d_laus_fig4.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "t,x,y,alpha,beta,x_dot,y_dot,alpha_dot,beta_dot,u.x,u.y"
    );
    assert_eq!(lines.count(), 6001);
    let summary: Value = serde_json::from_str(
        &std::fs::read_to_string(out.join("overhead_crane_3d_laus_fig4.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(summary["completed"], true);
    assert_eq!(summary["law"], "laus_passivity");
    let claims = summary["claims"].as_array().unwrap();
    assert!(!claims.is_empty());
    assert!(
        claims
            .iter()
            .all(|c| c["holds"] == (c["expected"] == "agrees"))
    );
    let svg = std::fs::read_to_string(out.join("overhead_crane_3d_laus_fig4.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("swing coordinates (deg)"));
}

/// The scenario of Laus et al.'s Figs. 4-6: a 60 s move of the 3D overhead crane.
const LAUS_FIG4: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../scenarios/overhead_crane_3d_laus_fig4.toml"
);

/// The run data a page carries, parsed back out of it.
fn page_run(page: &str) -> Value {
    let open = "<script id=\"crane-run\" type=\"application/json\">";
    let start = page.find(open).expect("the page carries its run") + open.len();
    let end = start + page[start..].find("</script>").unwrap();
    serde_json::from_str(&page[start..end]).unwrap()
}

#[test]
fn simulate_html_writes_one_page_that_needs_nothing_else() {
    let out = scratch("laus-html");
    let scenario = LAUS_FIG4;
    let run = crane(&[
        "simulate",
        scenario,
        "--out",
        out.to_str().unwrap(),
        "--html",
    ]);
    assert_eq!(run.ok().lines().count(), 4);
    let page = std::fs::read_to_string(out.join("overhead_crane_3d_laus_fig4.html")).unwrap();
    // nothing is fetched: no script, style sheet or image from elsewhere
    for outside in ["<script src", "<link", "@import", "<img"] {
        assert!(!page.contains(outside), "{outside}");
    }
    assert!(page.contains("three 0.188.0 (MIT)") && page.contains("uplot 1.6.32 (MIT)"));
    let data = page_run(&page);
    let names: Vec<&str> = data["scene"]["points"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["trolley", "payload"]);
    // 60 s at 30 frames per second, the first and last samples among them
    let t = data["frames"]["t"].as_array().unwrap();
    assert_eq!(t.len(), 1801);
    assert_eq!((t[0].as_f64(), t[1800].as_f64()), (Some(0.0), Some(60.0)));
    let xyz: Vec<f64> = data["frames"]["xyz"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(xyz.len(), 1801 * 2 * 3);
    // at rest at the origin with the 2.5 m cable of Table 1: the payload hangs below
    assert_eq!(xyz[..6], [0.0, 0.0, 0.0, 0.0, 0.0, -2.5]);
    assert_eq!(data["scene"]["trace"], 1);
    assert_eq!(data["plots"].as_array().unwrap().len(), 3);
    assert!(page.contains("<td class=\"holds\">yes (agrees)</td>"));
}

#[test]
fn view_writes_the_page_of_a_run_on_disk_as_simulate_did() {
    let out = scratch("laus-view");
    let scenario = LAUS_FIG4;
    crane(&[
        "simulate",
        scenario,
        "--out",
        out.to_str().unwrap(),
        "--html",
    ])
    .ok();
    let page = out.join("overhead_crane_3d_laus_fig4.html");
    let written = std::fs::read_to_string(&page).unwrap();
    std::fs::remove_file(&page).unwrap();
    let summary = out.join("overhead_crane_3d_laus_fig4.json");
    let listed = crane(&["view", summary.to_str().unwrap()]).ok().to_owned();
    assert_eq!(listed.trim(), page.display().to_string());
    // the CSV holds every sample to the last bit, so the page is the same
    assert!(std::fs::read_to_string(&page).unwrap() == written);

    // a damaged trajectory is named by file and line, and nothing is written
    let csv = out.join("overhead_crane_3d_laus_fig4.csv");
    let text = std::fs::read_to_string(&csv).unwrap();
    let damaged: Vec<String> = text
        .lines()
        .enumerate()
        .map(|(k, l)| {
            if k == 3 {
                l.replacen(',', ",NaN,", 1)
            } else {
                l.to_owned()
            }
        })
        .collect();
    std::fs::write(&csv, damaged.join("\n")).unwrap();
    std::fs::remove_file(&page).unwrap();
    let error = crane(&["view", summary.to_str().unwrap()])
        .fails()
        .to_owned();
    assert!(
        error.contains("overhead_crane_3d_laus_fig4.csv:4: 12 values where the header has 11"),
        "{error}"
    );
    assert!(!page.exists());
    // not a summary
    let error = crane(&["view", csv.to_str().unwrap()]).fails().to_owned();
    assert!(
        error.contains("crane view reads the NAME.json summary"),
        "{error}"
    );
}

#[test]
fn simulate_gif_animates_the_side_and_top_views() {
    let out = scratch("laus-gif");
    let scenario = LAUS_FIG4;
    let run = crane(&[
        "simulate",
        scenario,
        "--out",
        out.to_str().unwrap(),
        "--gif",
    ]);
    assert_eq!(run.ok().lines().count(), 4);
    let file = std::fs::File::open(out.join("overhead_crane_3d_laus_fig4.gif")).unwrap();
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::RGBA);
    let mut decoder = options.read_info(file).unwrap();
    assert_eq!((decoder.width(), decoder.height()), (720, 360));
    let mut frames = Vec::new();
    while let Some(frame) = decoder.read_next_frame().unwrap() {
        frames.push(frame.buffer.to_vec());
    }
    // 6001 samples thinned to 200 frames, 100 ms each: a 20 s loop
    assert_eq!(frames.len(), 200);
    let blue = |f: &[u8]| f.chunks(4).filter(|p| p[2] > 150 && p[0] < 90).count();
    assert!(
        frames.iter().all(|f| blue(f) > 50),
        "a frame without the trolley or payload"
    );
    // the payload moves 10 m to the right: the first and last frames differ
    assert_ne!(frames[0], frames[199]);
}

#[test]
fn a_scenario_title_cannot_inject_into_its_page() {
    let out = scratch("inject-html");
    let scenario = out.join("inject.toml");
    let text = OVER_THE_TOP.replace(
        "a pendulum started fast enough to go over the top",
        "</script><script>alert(1)</script><b onmouseover='x'>",
    );
    std::fs::write(&scenario, text).unwrap();
    let _ = crane(&[
        "simulate",
        scenario.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--html",
    ]);
    let page = std::fs::read_to_string(out.join("inject.html")).unwrap();
    assert!(
        !page.contains("<script>alert(1)"),
        "the title reached the page as markup"
    );
    assert!(!page.contains("<b onmouseover"));
    assert!(page.contains("&lt;/script&gt;&lt;script&gt;alert(1)"));
    assert_eq!(
        page_run(&page)["title"],
        "</script><script>alert(1)</script><b onmouseover='x'>"
    );
}

#[test]
fn a_run_that_leaves_its_domain_keeps_its_files_and_exits_1() {
    let out = scratch("over-the-top");
    let scenario = out.join("over_the_top.toml");
    std::fs::write(&scenario, OVER_THE_TOP).unwrap();
    let run = crane(&[
        "simulate",
        scenario.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(run.code, 1, "{}", run.stderr);
    assert!(
        run.stderr.contains("theta = 3.14159")
            && run.stderr.contains("left its domain abs(theta) < pi"),
        "{}",
        run.stderr
    );
    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("over_the_top.json")).unwrap())
            .unwrap();
    assert_eq!(summary["completed"], false);
    let end = summary["end_time"].as_f64().unwrap();
    assert!(end > 0.3 && end < 5.0, "{end}");
}

#[test]
fn a_bad_scenario_is_refused_with_its_line_and_column() {
    let out = scratch("bad");
    let scenario = out.join("bad.toml");
    std::fs::write(
        &scenario,
        OVER_THE_TOP.replace("theta = 8.0", "thetta = 8.0"),
    )
    .unwrap();
    let run = crane(&[
        "simulate",
        scenario.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    let message = run.fails();
    assert!(
        message.contains("bad.toml:10:8: error: `thetta` is not a coordinate of `simple_pendulum`"),
        "{message}"
    );
    assert!(!out.join("bad.csv").exists());
}

#[test]
fn laws_lists_every_law_with_its_gains() {
    let text = crane(&["laws"]).ok().to_owned();
    for law in crane_sim::laws::all() {
        assert!(
            text.contains(law.name) && text.contains(&law.gains.describe()),
            "{}",
            law.name
        );
    }
}

#[test]
fn eval_prints_the_accelerations_the_equations_give() {
    let v = crane(&[
        "eval",
        "overhead_crane_winch",
        "--q",
        "0.3,-0.2,1.5,0.2,-0.1",
        "--qd",
        "0.4,0.1,-0.2,0.5,-0.3",
        "--u",
        "F_x=20,tau_w=3",
    ])
    .json();
    // q̈ from the printed M, C, G and τ by an LU solve of M q̈ = τ − C q̇ − G, not the
    // runtime's structured Cholesky
    let n = 5;
    let matrix =
        |key: &str| nalgebra::DMatrix::from_fn(n, n, |i, j| v[key][i][j].as_f64().unwrap());
    let vector = |key: &str| nalgebra::DVector::from_vec(numbers(&v[key]));
    let rhs = vector("tau") - matrix("C") * vector("qd") - vector("G");
    let expected = matrix("M").lu().solve(&rhs).unwrap();
    let qdd = numbers(&v["qdd"]);
    for (found, want) in qdd.iter().zip(expected.iter()) {
        assert!(
            (found - want).abs() <= 1e-10 * (1.0 + want.abs()),
            "{qdd:?} {expected}"
        );
    }
}

#[test]
fn linearize_finds_the_deflected_equilibrium_of_a_payload_in_the_wind() {
    // models/overhead_crane_winch.toml blows a steady wind w_x on the payload: at rest it
    // cannot hang plumb, and the rope lines up with drag plus weight, tan α = k_d w² / (m_p g)
    let v = crane(&["linearize", "overhead_crane_winch", "--param", "w_x=4"]).json();
    let q = numbers(&v["equilibrium"]["q"]);
    let (k_d, m_p, g, w): (f64, f64, f64, f64) = (0.025, 5.0, 9.81, 4.0);
    let alpha: f64 = (k_d * w * w / (m_p * g)).atan();
    assert!((q[3] - alpha).abs() < 1e-9, "{q:?} {alpha}");
    assert!(q[4].abs() < 1e-12, "{q:?}");
    let u = numbers(&v["equilibrium"]["u"]);
    assert!(
        (u[0] + k_d * w * w).abs() < 1e-9,
        "the trolley drive holds the drag: {u:?}"
    );
    assert!(numbers(&v["acceleration"]).iter().all(|a| a.abs() < 1e-9));
    // a q given by hand that the wind does not let rest is refused, naming the swing
    let out = crane(&[
        "linearize",
        "overhead_crane_winch",
        "--param",
        "w_x=4",
        "--q",
        "0,0,1,0,0",
    ]);
    assert!(out.fails().contains("alpha"), "{}", out.stderr);
}

/// A scenario file at `dir/name.toml` with the given duration and extra `[simulation]` lines.
fn pendulum_scenario(dir: &std::path::Path, name: &str, extra: &str) -> std::path::PathBuf {
    let path = dir.join(format!("{name}.toml"));
    let text = OVER_THE_TOP.replace("theta = 8.0", "theta = 1.0").replace(
        "output_step = 0.01\n",
        &format!("output_step = 0.01\n{extra}"),
    );
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn two_scenarios_of_one_name_are_refused_before_either_runs() {
    let out = scratch("same-name");
    std::fs::create_dir_all(out.join("a")).unwrap();
    std::fs::create_dir_all(out.join("b")).unwrap();
    let first = pendulum_scenario(&out.join("a"), "swing", "");
    let second = pendulum_scenario(&out.join("b"), "swing", "");
    let results = out.join("results");
    let run = crane(&[
        "simulate",
        first.to_str().unwrap(),
        second.to_str().unwrap(),
        "--out",
        results.to_str().unwrap(),
    ]);
    assert!(
        run.fails().contains("are both named `swing`"),
        "{}",
        run.stderr
    );
    assert!(!results.join("swing.csv").exists());
}

#[test]
fn an_output_that_is_an_input_is_refused_and_the_input_kept() {
    let out = scratch("overwrite");
    let scenario = pendulum_scenario(&out, "swing", "");
    let before = std::fs::read_to_string(&scenario).unwrap();
    let run = crane(&[
        "simulate",
        scenario.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--markdown",
        scenario.to_str().unwrap(),
    ]);
    assert!(
        run.fails().contains("is an input scenario"),
        "{}",
        run.stderr
    );
    assert_eq!(std::fs::read_to_string(&scenario).unwrap(), before);
}

#[test]
fn the_markdown_links_images_relative_to_itself() {
    for (markdown_dir, out_dir) in [(".", "."), (".", "plots"), ("docs", "plots")] {
        let root = scratch(&format!("links-{}", out_dir.len() + markdown_dir.len()));
        let scenario = pendulum_scenario(&root, "swing", "");
        std::fs::create_dir_all(root.join(markdown_dir)).unwrap();
        let markdown = root.join(markdown_dir).join("runs.md");
        let out = root.join(out_dir);
        crane(&[
            "simulate",
            scenario.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--markdown",
            markdown.to_str().unwrap(),
        ])
        .ok();
        let text = std::fs::read_to_string(&markdown).unwrap();
        let link = text
            .split("](")
            .nth(1)
            .and_then(|rest| rest.split(')').next())
            .unwrap_or_else(|| panic!("no image link: {text}"));
        assert!(!link.starts_with('/'), "{link}");
        assert!(
            markdown.parent().unwrap().join(link).is_file(),
            "{markdown_dir} / {out_dir}: the link {link} names no file"
        );
    }
}

#[test]
fn a_run_that_uses_up_its_work_limit_ends_with_its_files_and_exits_1() {
    let out = scratch("work-limit");
    let scenario = pendulum_scenario(&out, "stiff", "max_evaluations = 500\n");
    let run = crane(&[
        "simulate",
        scenario.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(run.code, 1, "{}", run.stderr);
    assert!(run.stderr.contains("500 evaluations"), "{}", run.stderr);
    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("stiff.json")).unwrap()).unwrap();
    assert_eq!(summary["completed"], false);
    assert!(out.join("stiff.csv").is_file());
}

#[test]
fn only_regular_files_are_read_as_scenarios() {
    let out = scratch("not-files");
    for path in ["/dev/zero", "/dev/null", out.to_str().unwrap()] {
        let run = crane(&["simulate", path, "--out", out.to_str().unwrap()]);
        assert!(
            run.fails().contains("not a regular file"),
            "{path}: {}",
            run.stderr
        );
    }
    let fifo = out.join("fifo.toml");
    let made = Command::new("mkfifo").arg(&fifo).status();
    if made.is_ok_and(|s| s.success()) {
        // opening a FIFO with no writer would block: it must be refused before it is opened
        let run = crane(&[
            "simulate",
            fifo.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(run.fails().contains("not a regular file"), "{}", run.stderr);
    }
}

// optimize

#[test]
fn optimize_writes_the_optimal_trajectory_summary_and_plot() {
    let out = scratch("optimize");
    let problem = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../ocp/overhead_crane_3d_laus_move.toml"
    );
    let run = crane(&["optimize", problem, "--out", out.to_str().unwrap()]);
    assert_eq!(run.ok().lines().count(), 3, "{}", run.stdout);
    let csv = std::fs::read_to_string(out.join("overhead_crane_3d_laus_move.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "t,x,y,alpha,beta,x_dot,y_dot,alpha_dot,beta_dot,u.x,u.y"
    );
    // one row per node: 40 intervals
    assert_eq!(lines.clone().count(), 41);
    let last: Vec<f64> = lines
        .last()
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    // at rest at the target at t = 8 s
    for (found, expected) in last[..9]
        .iter()
        .zip([8.0, 10.0, 3.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    {
        assert!((found - expected).abs() <= 1e-8, "{last:?}");
    }
    let summary: Value = serde_json::from_str(
        &std::fs::read_to_string(out.join("overhead_crane_3d_laus_move.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(summary["status"], "Converged");
    assert_eq!(summary["converged"], true);
    assert!(summary["kkt"]["stationarity"].as_f64().unwrap() < 1e-7);
    assert!(summary["peak_abs_u"]["x"].as_f64().unwrap() <= 500.0 + 1e-9);
    let svg = std::fs::read_to_string(out.join("overhead_crane_3d_laus_move.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("inputs (held over each interval)"));
}

#[test]
fn optimize_refuses_a_bad_file_with_its_line_and_column() {
    let out = scratch("optimize-bad");
    let file = out.join("bad.toml");
    std::fs::write(
        &file,
        "title = \"t\"\nmodel = \"overhead_crane_3d\"\nsource = \"s\"\n[horizon]\nduration = 5.0\nintervals = 10\n[cost]\nu = { x = 1.0, y = 1.0 }\nq = { alpah = 1.0 }\n",
    )
    .unwrap();
    let run = crane(&[
        "optimize",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    let stderr = run.fails();
    assert!(
        stderr.contains("bad.toml:9:7: error: `alpah` is not a coordinate of the model")
            && stderr.contains("did you mean `alpha`?"),
        "{stderr}"
    );
    assert!(!out.join("bad.csv").exists());
}

#[test]
fn optimize_never_writes_over_its_problem_file() {
    let out = scratch("optimize-same");
    let file = out.join("move.json");
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../ocp/overhead_crane_3d_laus_move.toml"
    ))
    .unwrap();
    // a problem file named like one of the outputs, in the output directory
    std::fs::write(&file, &text).unwrap();
    let run = crane(&[
        "optimize",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        run.fails().contains("is the problem file"),
        "{}",
        run.stderr
    );
    assert_eq!(std::fs::read_to_string(&file).unwrap(), text);
}

#[test]
fn a_closed_stdout_ends_simulate_and_optimize_without_a_panic() {
    for (command, file) in [
        (
            "simulate",
            "/../scenarios/simple_pendulum_egeland_open_loop.toml",
        ),
        ("optimize", "/../ocp/overhead_crane_3d_laus_move.toml"),
    ] {
        let out = scratch(&format!("closed-{command}"));
        let (reader, writer) = std::io::pipe().unwrap();
        drop(reader);
        let path = format!("{}{file}", env!("CARGO_MANIFEST_DIR"));
        let output = std::process::Command::new(env!("CARGO_BIN_EXE_crane"))
            .args([command, path.as_str(), "--out", out.to_str().unwrap()])
            .stdout(writer)
            .stderr(std::process::Stdio::piped())
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(!stderr.contains("panicked"), "{command}: {stderr}");
        assert_eq!(output.status.code(), Some(0), "{command}: {stderr}");
    }
}

/// A fresh directory for one test's files.
fn fmu_dir(name: &str) -> std::path::PathBuf {
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temporary directory");
    dir
}

fn model_file(id: &str) -> String {
    let root = crane_tests::workspace_root();
    root.join(format!("models/{id}.toml"))
        .to_str()
        .expect("UTF-8 path")
        .to_owned()
}

#[test]
fn fmu_writes_an_archive_with_description_sources_and_binary() {
    let dir = fmu_dir("fmu-written");
    let out = dir.join("pendulum.fmu");
    let shown = crane(&[
        "fmu",
        &model_file("simple_pendulum"),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(shown.ok().contains("pendulum.fmu"));
    let bytes = std::fs::read(&out).expect("the FMU");
    // a zip archive, holding its entries by name
    assert_eq!(&bytes[..4], b"PK\x03\x04");
    let text = String::from_utf8_lossy(&bytes);
    for entry in [
        "modelDescription.xml",
        "sources/simple_pendulum.c",
        "sources/simple_pendulum.h",
        "sources/fmu.c",
        "sources/fmi2Functions.h",
        "binaries/linux64/simple_pendulum.so",
    ] {
        assert!(text.contains(entry), "no {entry} in the archive");
    }
    // the same model gives the same bytes
    let again = dir.join("again.fmu");
    crane(&[
        "fmu",
        &model_file("simple_pendulum"),
        "--out",
        again.to_str().unwrap(),
    ])
    .ok();
    assert_eq!(std::fs::read(&again).expect("the FMU"), bytes);
}

#[test]
fn fmu_refuses_to_overwrite_a_file_or_to_write_another_kind() {
    let dir = fmu_dir("fmu-refused");
    let existing = dir.join("mine.fmu");
    std::fs::write(&existing, "a user's file").expect("write");
    let said = crane(&[
        "fmu",
        &model_file("simple_pendulum"),
        "--out",
        existing.to_str().unwrap(),
    ]);
    assert!(
        said.fails().contains("exists; not overwriting it"),
        "{}",
        said.stderr
    );
    assert_eq!(std::fs::read_to_string(&existing).unwrap(), "a user's file");
    let zip = dir.join("model.zip");
    let said = crane(&[
        "fmu",
        &model_file("simple_pendulum"),
        "--out",
        zip.to_str().unwrap(),
    ]);
    assert!(said.fails().contains("ends in .fmu"), "{}", said.stderr);
    assert!(!zip.exists());
}

#[test]
fn fmu_reports_a_bad_model_file_with_its_line_and_column() {
    let dir = fmu_dir("fmu-bad-model");
    let model = dir.join("broken.toml");
    let text = std::fs::read_to_string(model_file("simple_pendulum")).unwrap();
    std::fs::write(&model, text.replace("m*g*(L + r[2])", "m*g*(L + r[2]")).unwrap();
    let out = dir.join("broken.fmu");
    let said = crane(&[
        "fmu",
        model.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    let stderr = said.fails();
    let prefix = format!("{}:", model.display());
    let position = stderr
        .lines()
        .find_map(|l| l.strip_prefix(&prefix))
        .unwrap_or_else(|| panic!("no line names {prefix}\n{stderr}"));
    let mut parts = position.split(':');
    assert!(
        parts.next().is_some_and(|l| l.parse::<usize>().is_ok()),
        "{stderr}"
    );
    assert!(
        parts.next().is_some_and(|c| c.parse::<usize>().is_ok()),
        "{stderr}"
    );
    assert!(!out.exists(), "a failed export wrote its archive");
    let said = crane(&["fmu", "no_such_crane", "--out", out.to_str().unwrap()]);
    assert!(
        said.fails().contains("cannot read the model file"),
        "{}",
        said.stderr
    );
}

// sweep

/// A sweep over the pendulum's damping scenario, written into `dir` as `name`.
fn sweep_file(dir: &std::path::Path, name: &str, body: &str) -> String {
    let scenario = crane_tests::workspace_root()
        .join("scenarios/pendulum_moving_attachment_egeland_damping.toml");
    let text = format!(
        "title = \"pendulum damping over zeta and the initial swing\"\nscenario = {:?}\n{body}",
        scenario.to_str().expect("UTF-8 path")
    );
    let path = dir.join(name);
    std::fs::write(&path, text).expect("sweep file written");
    path.to_str().expect("UTF-8 path").to_owned()
}

const SWEEP_BODY: &str = "seed = 11\ndraws = 3\n[vary]\n\"controller.gains.zeta\" = { values = [0.1, 0.3] }\n\"initial.q.theta\" = { normal = [0.1, 0.02] }\n";

#[test]
fn sweep_writes_csv_parquet_and_json_and_its_parts_make_the_whole() {
    let dir = fmu_dir("sweep-written");
    let file = sweep_file(&dir, "damping.toml", SWEEP_BODY);
    let out = dir.join("out");
    let out = out.to_str().unwrap();
    let said = crane(&["sweep", &file, "--out", out]);
    let listed = said.ok();
    for ext in ["csv", "parquet", "json"] {
        assert!(listed.contains(&format!("damping.{ext}")), "{listed}");
    }
    let whole = std::fs::read_to_string(dir.join("out/damping.csv")).unwrap();
    let lines: Vec<&str> = whole.lines().collect();
    assert_eq!(lines.len(), 1 + 6, "{whole}");
    assert!(lines[0].starts_with("run,controller.gains.zeta,initial.q.theta,completed,error,"));
    // the parts, each on one thread, concatenate to the whole, header once
    let mut joined = vec![lines[0].to_owned()];
    for i in 1..=4 {
        let shard = format!("{i}/4");
        crane(&[
            "sweep", &file, "--out", out, "--shard", &shard, "--jobs", "1",
        ])
        .ok();
        let part =
            std::fs::read_to_string(dir.join(format!("out/damping.part-{i}-of-4.csv"))).unwrap();
        let mut part_lines = part.lines();
        assert_eq!(part_lines.next(), Some(lines[0]));
        joined.extend(part_lines.map(str::to_owned));
    }
    assert_eq!(joined.join("\n") + "\n", whole);
    // the Parquet file holds the CSV's rows, nulls where the CSV is empty, and the JSON
    let description: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("out/damping.json")).unwrap())
            .unwrap();
    assert_eq!(description["runs_in_sweep"], 6);
    assert_eq!(description["shard"]["count"], 1);
    use parquet::file::reader::{FileReader, SerializedFileReader};
    let reader =
        SerializedFileReader::new(std::fs::File::open(dir.join("out/damping.parquet")).unwrap())
            .unwrap();
    let metadata = reader.metadata().file_metadata();
    let stored = metadata
        .key_value_metadata()
        .and_then(|kv| kv.iter().find(|k| k.key == "crane.sweep"))
        .and_then(|k| k.value.clone())
        .expect("the description in the Parquet file");
    assert_eq!(serde_json::from_str::<Value>(&stored).unwrap(), description);
    let header: Vec<&str> = lines[0].split(',').collect();
    let rows: Vec<parquet::record::Row> = reader
        .get_row_iter(None)
        .unwrap()
        .map(|r| r.unwrap())
        .collect();
    assert_eq!(rows.len(), 6);
    for (row, line) in rows.iter().zip(&lines[1..]) {
        let fields: Vec<&str> = line.split(',').collect();
        assert_eq!(row.get_column_iter().count(), header.len());
        for ((name, value), (field, column)) in
            row.get_column_iter().zip(fields.iter().zip(&header))
        {
            assert_eq!(name, column);
            use parquet::record::Field;
            let same = match value {
                Field::Null => field.is_empty(),
                Field::Long(v) => field.parse::<i64>().ok() == Some(*v),
                Field::Double(v) => field.parse::<f64>().ok() == Some(*v),
                Field::Bool(v) => field.parse::<bool>().ok() == Some(*v),
                Field::Str(v) => field == v,
                other => panic!("{name}: {other:?}"),
            };
            assert!(same, "{name}: parquet {value:?}, csv {field:?}");
        }
    }
}

#[test]
fn sweep_refuses_to_overwrite_its_own_file() {
    let dir = fmu_dir("sweep-overwrite");
    // a sweep file named like an output: writing damping.json would replace it
    let file = sweep_file(&dir, "damping.json", SWEEP_BODY);
    let before = std::fs::read_to_string(&file).unwrap();
    let said = crane(&["sweep", &file, "--out", dir.to_str().unwrap()]);
    assert!(
        said.fails().contains("would overwrite it"),
        "{}",
        said.stderr
    );
    assert_eq!(std::fs::read_to_string(&file).unwrap(), before);
    assert!(!dir.join("damping.csv").exists());
}

#[test]
fn sweep_reports_a_bad_file_at_its_line_and_column_and_writes_nothing() {
    let dir = fmu_dir("sweep-bad");
    let file = sweep_file(
        &dir,
        "bad.toml",
        "[vary]\n\"parameters.mass\" = { values = [1.0] }\n",
    );
    let out = dir.join("out");
    let said = crane(&["sweep", &file, "--out", out.to_str().unwrap()]);
    let message = said.fails();
    assert!(
        message.contains("bad.toml:4:33: error: `parameters.mass` cannot be varied"),
        "{message}"
    );
    assert!(!out.exists());
}

#[test]
fn sweep_flags_are_checked_before_anything_runs() {
    let dir = fmu_dir("sweep-flags");
    let file = sweep_file(&dir, "damping.toml", SWEEP_BODY);
    for (flag, value, phrase) in [
        ("--shard", "0/4", "1 ≤ i ≤ n"),
        ("--shard", "5/4", "does not exist"),
        ("--shard", "2", "write i/n"),
        ("--jobs", "0", "--jobs"),
    ] {
        let said = crane(&["sweep", &file, "--out", dir.to_str().unwrap(), flag, value]);
        let message = said.fails();
        assert!(
            message.contains(flag) && message.contains(phrase),
            "{flag} {value}: {message}"
        );
    }
    assert!(!dir.join("damping.csv").exists());
}
