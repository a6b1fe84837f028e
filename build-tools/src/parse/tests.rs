use super::*;

const OVERHEAD: &str = include_str!("../../../models/overhead_crane_3d.toml");

#[test]
fn parses_overhead_crane() {
    let m = parse_model("models/overhead_crane_3d.toml", OVERHEAD).unwrap();
    assert_eq!(m.name, "OverheadCrane3d");
    let names: Vec<_> = m.coordinates.iter().map(|c| c.name.text.as_str()).collect();
    assert_eq!(names, ["x", "y", "alpha", "beta"]);
    assert!(m.coordinates[0].actuated && !m.coordinates[2].actuated);
    let pi = std::f64::consts::PI;
    assert_eq!(m.coordinates[2].domain.lower, Some(-pi));
    assert_eq!(m.coordinates[2].domain.upper, Some(pi));
    assert_eq!(m.parameters[0].name.text, "R");
    assert_eq!(m.parameters[0].value, 2.5);
    assert_eq!(m.parameters[1].value, 23.0);
}

#[test]
fn numbers_are_exact() {
    let e = expr::parse_expr("9.81 + 1e-3 + 2.5e2", Origin::Exact(0)).unwrap();
    let ExprKind::Sum(terms) = e.kind else {
        panic!("{:?}", e.kind)
    };
    let values: Vec<_> = terms.into_iter().map(|(_, t)| t.kind).collect();
    let rational = |n: i64, d: i64| {
        ExprKind::Number(crate::symbolic::Coef::from_parts_signed(n.into(), d.into()))
    };
    assert_eq!(
        values,
        [rational(981, 100), rational(1, 1000), rational(250, 1)]
    );
}

#[test]
fn chains_are_flat_and_keep_their_signs() {
    let long = vec!["x"; 5000].join(" - ");
    let e = expr::parse_expr(&long, Origin::Exact(0)).unwrap();
    let ExprKind::Sum(terms) = e.kind else {
        panic!()
    };
    assert_eq!(terms.len(), 5000);
    assert!(!terms[0].0 && terms[1..].iter().all(|(minus, _)| *minus));
    let e = expr::parse_expr("a / b * c", Origin::Exact(0)).unwrap();
    let ExprKind::Product(factors) = e.kind else {
        panic!()
    };
    let divided: Vec<bool> = factors.iter().map(|(d, _)| *d).collect();
    assert_eq!(divided, [false, true, false]);
}

#[test]
fn spans_point_into_the_file() {
    let text = "[model]\nname = \"A\"\ntitle = \"t\"\nsource = \"s\"\n[coordinates]\nx = { unit = \"m\", doc = \"d\" }\n[energy]\nT = \"dot(x)^2 $ 2\"\nV = \"0\"\n";
    let d = parse_model("models/a.toml", text).unwrap_err();
    assert_eq!((d.line, d.column), (8, 15));
    assert!(d.message.contains("unexpected character"), "{}", d.message);
}

#[test]
fn domains() {
    let cases = [
        (
            "abs(q) < pi/2",
            Some(-std::f64::consts::FRAC_PI_2),
            Some(std::f64::consts::FRAC_PI_2),
        ),
        ("q > 0", Some(0.0), None),
        ("0 < q", Some(0.0), None),
        ("q < 3", None, Some(3.0)),
        ("-1 < q < 2", Some(-1.0), Some(2.0)),
        ("2 > q > -1", Some(-1.0), Some(2.0)),
        ("q >= 0", Some(0.0), None),
        ("-1 <= q < 2", Some(-1.0), Some(2.0)),
    ];
    for (text, lower, upper) in cases {
        let file = format!(
            "[model]\nname = \"A\"\ntitle = \"t\"\nsource = \"s\"\n[coordinates]\ns = {{ unit = \"m\", doc = \"d\", domain = \"{}\" }}\n[energy]\nT = \"dot(s)^2\"\nV = \"0\"\n",
            text.replace('q', "s")
        );
        let m = parse_model("models/a.toml", &file).unwrap();
        assert_eq!(m.coordinates[0].domain.lower, lower, "{text}");
        assert_eq!(m.coordinates[0].domain.upper, upper, "{text}");
    }
}

#[test]
fn deep_nesting_is_an_error_not_a_crash() {
    let deep = format!("{}x{}", "(".repeat(10_000), ")".repeat(10_000));
    let e = expr::parse_expr(&deep, Origin::Exact(0)).unwrap_err();
    assert!(e.message.contains("nested"), "{}", e.message);
    let deep = format!("{}x", "-".repeat(10_000));
    assert!(expr::parse_expr(&deep, Origin::Exact(0)).is_err());
    let deep = format!("v{}", "[0]".repeat(10_000));
    let e = expr::parse_expr(&deep, Origin::Exact(0)).unwrap_err();
    assert!(e.message.contains("nested"), "{}", e.message);
}
