//! Bad problem files get a diagnostic at the offending text that says what is wrong.

const BASE: &str = r#"title = "a move"
model = "overhead_crane_3d"
source = "none"

[horizon]
duration = 5.0
intervals = 10

[initial]
q = { x = 0.0 }

[target]
q = { x = 1.0 }

[terminal]
at_rest = true

[cost]
u = { x = 1.0, y = 1.0 }

[bounds]
u = { x = [-100.0, 100.0] }
"#;

/// `BASE` with `from` replaced by `to`: the diagnostic must be at `line:column` and say
/// `says`.
const CASES: &[(&str, &str, &str, &str)] = &[
    (
        "model = \"overhead_crane_3d\"",
        "model = \"overhead_crane\"",
        "2:9",
        "is not a model in models/",
    ),
    (
        "duration = 5.0",
        "duration = -5.0",
        "6:12",
        "the duration must be positive",
    ),
    (
        "duration = 5.0",
        "duration = nan",
        "6:12",
        "must be a finite number",
    ),
    ("intervals = 10", "intervals = 0", "7:13", "from 1 to 10000"),
    (
        "intervals = 10",
        "intervals = 100000",
        "7:13",
        "from 1 to 10000",
    ),
    (
        "intervals = 10",
        "intervals = 10\nsubsteps = 1000",
        "8:12",
        "from 1 to 100",
    ),
    (
        "q = { x = 0.0 }",
        "q = { alpha = 4.0 }",
        "10:7",
        "outside its domain",
    ),
    (
        "q = { x = 1.0 }",
        "q = { xx = 1.0 }",
        "13:7",
        "did you mean `x`?",
    ),
    (
        "u = { x = 1.0, y = 1.0 }",
        "u = { x = -1.0, y = 1.0 }",
        "19:11",
        "must not be negative",
    ),
    (
        "u = { x = 1.0, y = 1.0 }",
        "u = { x = 1.0 }",
        "18:1",
        "input `y` has neither",
    ),
    (
        "u = { x = [-100.0, 100.0] }",
        "u = { x = [100.0, -100.0] }",
        "22:11",
        "is empty",
    ),
    (
        "u = { x = [-100.0, 100.0] }",
        "u = { x = [1.0] }",
        "22:11",
        "two numbers",
    ),
    (
        "u = { x = [-100.0, 100.0] }",
        "q = { alpha = [4.0, 5.0] }",
        "22:15",
        "outside its domain",
    ),
    (
        "u = { x = [-100.0, 100.0] }",
        "q = { x = [-1.0, 0.5] }",
        "22:11",
        "cannot be reached at rest",
    ),
    (
        "at_rest = true",
        "at_rest = true\n[solver]\nhessian = \"newton\"",
        "18:11",
        "is not a Hessian",
    ),
    (
        "at_rest = true",
        "at_rest = true\n[solver]\ntolerance = 1.0",
        "18:13",
        "must lie in [1e-14, 1e-2]",
    ),
    (
        "source = \"none\"",
        "source = \"none\"\nhorizon_typo = 1",
        "4:1",
        "unknown field",
    ),
];

#[test]
fn each_bad_file_is_refused_at_its_line_and_column_with_the_reason() {
    assert!(crane_ocp::parse_problem("ocp/base.toml", BASE).is_ok());
    for (from, to, at, says) in CASES {
        assert!(BASE.contains(from), "{from}");
        let text = BASE.replacen(from, to, 1);
        let error = crane_ocp::parse_problem("ocp/bad.toml", &text)
            .err()
            .unwrap_or_else(|| panic!("`{to}` was accepted"))
            .to_string();
        assert!(
            error.starts_with(&format!("ocp/bad.toml:{at}: error: ")) && error.contains(says),
            "`{to}`: expected {at} `{says}`, got\n{error}"
        );
    }
}

#[test]
fn a_target_that_no_input_holds_is_refused_when_the_move_must_end_at_rest() {
    // the cable angle alpha is not actuated: the crane cannot hold it at 0.3 rad
    let text = BASE.replacen("q = { x = 1.0 }", "q = { x = 1.0, alpha = 0.3 }", 1);
    let error = crane_ocp::parse_problem("ocp/bad.toml", &text)
        .expect_err("refused")
        .to_string();
    assert!(
        error.contains("not an equilibrium the inputs can hold") && error.contains("alpha"),
        "{error}"
    );
    // without at_rest the same target is a tracking goal and is read
    let free = text.replacen("at_rest = true", "at_rest = false", 1);
    assert!(crane_ocp::parse_problem("ocp/free.toml", &free).is_ok());
}
