//! The generator as a user meets it: diagnostics for bad model files (snapshots in
//! `tests/bad-models/*.stderr`, refreshed with `UPDATE_SNAPSHOTS=1 cargo test`),
//! byte-identical output, and the staleness check on an edited generated file.

use build_tools::generate::{generate_all, staleness_report};
use build_tools::generate_model;
use crane_tests::workspace_root;
use std::path::PathBuf;

#[test]
fn bad_model_files_get_the_expected_diagnostics() {
    let dir = workspace_root().join("tests/bad-models");
    let update = std::env::var_os("UPDATE_SNAPSHOTS").is_some();
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    assert!(files.len() >= 6, "at least six kinds of bad model file");
    let mut mismatches = Vec::new();
    for file in files {
        let name = file.file_name().unwrap().to_str().unwrap();
        let shown = format!("tests/bad-models/{name}");
        let text = std::fs::read_to_string(&file).unwrap();
        let diagnostic = match generate_model(&shown, &text) {
            Ok(_) => panic!("{shown} was accepted"),
            Err(d) => format!("{d}\n"),
        };
        assert!(diagnostic.starts_with(&format!("{shown}:")), "{diagnostic}");
        let snapshot = file.with_extension("stderr");
        if update {
            std::fs::write(&snapshot, &diagnostic).unwrap();
            continue;
        }
        let expected = std::fs::read_to_string(&snapshot).unwrap_or_default();
        if expected != diagnostic {
            mismatches.push(format!(
                "{shown}\n--- expected\n{expected}--- got\n{diagnostic}"
            ));
        }
    }
    assert!(mismatches.is_empty(), "{}", mismatches.join("\n"));
}

#[test]
fn the_checked_in_generated_code_is_fresh() {
    let expected =
        generate_all(&workspace_root().join("models"), "models").expect("models generate");
    let report = staleness_report(
        &workspace_root().join("crane-models/src/generated"),
        &expected,
    );
    assert!(
        report.is_empty(),
        "run `cargo run --release -p build-tools -- generate`:\n{report}"
    );
}

#[test]
fn generation_is_byte_identical_run_to_run() {
    let first = generate_all(&workspace_root().join("models"), "models").unwrap();
    let second = generate_all(&workspace_root().join("models"), "models").unwrap();
    assert_eq!(first, second);
}

#[test]
fn the_staleness_check_catches_an_edited_and_an_orphaned_file() {
    let expected = generate_all(&workspace_root().join("models"), "models").unwrap();
    let out = std::env::temp_dir().join(format!("crane-staleness-{}", std::process::id()));
    std::fs::create_dir_all(&out).unwrap();
    for (name, text) in &expected {
        std::fs::write(out.join(name), text).unwrap();
    }
    assert_eq!(staleness_report(&out, &expected), "");

    let edited = out.join("simple_pendulum.rs");
    let text = std::fs::read_to_string(&edited).unwrap();
    std::fs::write(
        &edited,
        text.replace(
            "m * L * g * sin_theta",
            "m * L * g * sin_theta * lit::<Real>(1.01)",
        ),
    )
    .unwrap();
    std::fs::write(out.join("removed_model.rs"), "// left over\n").unwrap();
    let report = staleness_report(&out, &expected);
    std::fs::remove_dir_all(&out).unwrap();
    assert!(
        report.contains("--- crane-models/src/generated/simple_pendulum.rs (checked in)"),
        "{report}"
    );
    assert!(
        report.contains("-        gravity[0] = m * L * g * sin_theta * lit::<Real>(1.01);"),
        "{report}"
    );
    assert!(
        report.contains("+        gravity[0] = m * L * g * sin_theta;"),
        "{report}"
    );
    assert!(
        report.contains("removed_model.rs: no model produces this file"),
        "{report}"
    );
}

/// `crane_derive::model!` expands to `pub mod <id> { ... }` whose contents, formatted, are
/// byte for byte the checked-in generated file (after its header), for every model.
#[test]
fn the_macro_expansion_is_the_generated_file() {
    for file in build_tools::generate::model_files(&workspace_root().join("models")).unwrap() {
        let name = file.file_name().unwrap().to_str().unwrap().to_owned();
        let shown = format!("models/{name}");
        let text = std::fs::read_to_string(&file).unwrap();
        let expansion: syn::ItemMod =
            syn::parse2(build_tools::generate::model_module(&shown, &text).unwrap()).unwrap();
        let id = name.trim_end_matches(".toml");
        assert_eq!(expansion.ident, id);
        let (_, items) = expansion.content.expect("an inline module");
        // syn keeps the module's inner attributes (`#![doc]`, `#![allow]`) on the module
        let inner = &expansion.attrs;
        assert!(
            inner
                .iter()
                .all(|a| matches!(a.style, syn::AttrStyle::Inner(_)))
        );
        let body = quote::quote! { #(#inner)* #(#items)* };
        let formatted = build_tools::emit::format_module(body).unwrap();
        let generated = std::fs::read_to_string(
            workspace_root().join(format!("crane-models/src/generated/{id}.rs")),
        )
        .unwrap();
        let without_header = generated
            .strip_prefix(&build_tools::emit::header(&shown))
            .expect("header");
        assert_eq!(formatted, without_header, "{shown}");
    }
}

/// A small valid model with `extra` inserted before its `[energy]` table and the given V.
fn pendulum(extra: &str, potential: &str) -> String {
    format!(
        "[model]\nname = \"Pendulum\"\ntitle = \"pendulum\"\nsource = \"s\"\n\
         [coordinates]\ntheta = {{ unit = \"rad\", domain = \"abs(theta) < pi\", doc = \"swing\" }}\n\
         [parameters]\nm = {{ value = 2, unit = \"kg\", doc = \"mass\" }}\n\
         L = {{ value = 0.5, unit = \"m\", doc = \"length\" }}\n\
         {extra}\n[energy]\nT = \"m/2*L^2*dot(theta)^2\"\nV = \"{potential}\"\n"
    )
}

#[test]
fn a_path_that_would_break_the_header_is_refused() {
    let text = pendulum("", "-m*9.81*L*cos(theta)");
    for path in [
        "models/x\n#![allow(warnings)] fn evil() {}\n/pendulum.toml",
        "models/\u{202e}/pendulum.toml",
        "models/a\rb/pendulum.toml",
    ] {
        let d = generate_model(path, &text).err().expect("refused");
        assert!(d.message.contains("path"), "{d}");
        assert!(
            !d.to_string().lines().next().unwrap().contains('\u{202e}'),
            "{d}"
        );
    }
    // an unusual but visible path is fine, and stays on the header's comment line
    let g = generate_model("models/with `ticks` [and] spaces/pendulum.toml", &text).unwrap();
    assert!(
        g.source
            .lines()
            .next()
            .unwrap()
            .contains("with `ticks` [and] spaces")
    );
    syn::parse_file(&g.source).expect("valid Rust");
}

#[test]
fn crlf_line_endings_generate_the_same_code() {
    let text = pendulum("[let]\nh = \"L*cos(theta)\"\n", "-m*9.81*h");
    let lf = generate_model("models/pendulum.toml", &text)
        .unwrap()
        .source;
    let crlf = generate_model("models/pendulum.toml", &text.replace('\n', "\r\n"))
        .unwrap()
        .source;
    assert_eq!(lf, crlf);
}

/// Each definition squares the one before, so evaluating all 60 would need terms beyond any
/// budget: unused definitions must cost nothing (their names still resolve).
#[test]
fn unused_definitions_cost_nothing() {
    let mut lets = String::from("[let]\na0 = \"(theta + m + 1)^2\"\n");
    for i in 1..60 {
        lets.push_str(&format!("a{i} = \"(a{} + theta + 1)^2\"\n", i - 1));
    }
    generate_model(
        "models/pendulum.toml",
        &pendulum(&lets, "-m*9.81*L*cos(theta)"),
    )
    .unwrap_or_else(|d| panic!("{d}"));
    let misspelt = lets.replace("a59 = \"(a58", "a59 = \"(b58");
    let d = generate_model("models/pendulum.toml", &pendulum(&misspelt, "0"))
        .err()
        .expect("an unknown name in an unused definition is still an error");
    assert!(d.message.contains("unknown name `b58`"), "{d}");
}

/// Long flat chains and deep index chains derive on a 1 MiB stack, and the result is right.
#[test]
fn long_chains_need_no_deep_stack() {
    let result = std::thread::Builder::new()
        .stack_size(1 << 20)
        .spawn(|| {
            let sum = vec!["m*L*theta"; 4000].join(" + ");
            let product = vec!["(1 + theta/1000)"; 50].join("*");
            let index = "[[1, 2, 3], [4, 5, 6], [7, 8, 9]][1]";
            let v = format!("{sum} - 4000*m*L*theta + {product} - {product} + {index}[0]*theta");
            generate_model("models/pendulum.toml", &pendulum("", &v)).map(|g| g.source)
        })
        .unwrap()
        .join()
        .expect("no stack overflow");
    let source = result.unwrap_or_else(|d| panic!("{d}"));
    // V = 4θ: the chains cancel exactly, so G is the constant 4
    assert!(
        source.contains("gravity[0] = lit::<Real>(4.0);"),
        "{source}"
    );
}

/// A chain of 4000 derived parameters, each of the one before, moves whole into
/// `Params::new` and still derives on a 1 MiB stack.
#[test]
fn deep_parameter_chains_need_no_deep_stack() {
    let result = std::thread::Builder::new()
        .stack_size(1 << 20)
        .spawn(|| {
            let derived: String = (1..4000)
                .map(|k| format!("d{k} = \"sqrt(d{} + L)\"\n", k - 1))
                .collect();
            let extra = format!("[derived]\nd0 = \"sqrt(m + L)\"\n{derived}");
            generate_model("models/pendulum.toml", &pendulum(&extra, "d3999*theta^2"))
                .map(|g| g.source)
        })
        .unwrap()
        .join()
        .expect("no stack overflow");
    let source = result.unwrap_or_else(|d| panic!("{d}"));
    assert!(
        source.contains("pub fn new(values: ParameterValues<Real>)"),
        "{source}"
    );
}

/// Every identifier in every generated file is a keyword, a name the generated code owns
/// (`build_tools::names`) or one of the model's own names: so refusing the owned names in
/// model files is enough to keep the two apart.
#[test]
fn generated_code_uses_only_its_own_names_and_the_models() {
    fn idents(tokens: proc_macro2::TokenStream, out: &mut Vec<String>) {
        for t in tokens {
            match t {
                proc_macro2::TokenTree::Ident(i) => out.push(i.to_string()),
                proc_macro2::TokenTree::Group(g) => idents(g.stream(), out),
                _ => {}
            }
        }
    }
    for file in build_tools::generate::model_files(&workspace_root().join("models")).unwrap() {
        let name = file.file_name().unwrap().to_str().unwrap().to_owned();
        let shown = format!("models/{name}");
        let text = std::fs::read_to_string(&file).unwrap();
        let generated = generate_model(&shown, &text).unwrap();
        let mut found = Vec::new();
        idents(generated.source.parse().unwrap(), &mut found);
        found.sort();
        found.dedup();
        let unexpected: Vec<&String> = found
            .iter()
            .filter(|i| !build_tools::emit::is_expected_identifier(&generated.model, i))
            .collect();
        assert!(
            unexpected.is_empty(),
            "{shown}: the generated code writes {unexpected:?}, which build_tools::names does not list"
        );
    }
}

/// Without `[visual]`, a model draws the origin and the positions whose velocities enter T:
/// a scalar the energy differentiates, a vector of the velocities and a `let` nothing uses
/// are left out, and the points are linked in file order.
#[test]
fn the_default_scene_draws_the_moving_positions() {
    let text = r#"
[model]
name = "Planar"
title = "a cart and a pendulum written with a scalar and a vector position"
source = "none"

[coordinates]
x     = { unit = "m", doc = "cart" }
theta = { unit = "rad", domain = "abs(theta) < pi/2", doc = "swing" }

[parameters]
m = { value = 1, unit = "kg", doc = "mass" }
L = { value = 1, unit = "m", doc = "length" }
g = { value = 9.81, unit = "m/s^2", doc = "gravity" }

[let]
cart = "x"
p = "[x + L*sin(theta), 0, -L*cos(theta)]"
v = "dt(p)"
q_far = "[x, 1, 1]"
unused = "dt(q_far)"

[energy]
T = "m/2*dt(cart)^2 + m/2*norm2(v)"
V = "m*g*p[2]"
"#;
    let generated = generate_model("models/planar.toml", text).expect("generates");
    let visual = &generated.model.visual;
    let names: Vec<&str> = visual.points.iter().map(|p| p.name.text.as_str()).collect();
    assert_eq!(names, ["origin", "p"]);
    assert!(!visual.given);
    assert_eq!(
        (visual.links.len(), visual.links[0].from, visual.links[0].to),
        (1, 0, 1)
    );
    assert_eq!(visual.trace, Some(1));
    assert!(generated.source.contains(r#"points: &["origin", "p"]"#));
}
