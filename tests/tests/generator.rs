//! The generator as a user meets it: diagnostics for bad model files (snapshots in
//! `tests/bad-models/*.stderr`, refreshed with `UPDATE_SNAPSHOTS=1 cargo test`),
//! byte-identical output, and the staleness check on an edited generated file.

use build_tools::generate::{generate_all, staleness_report};
use build_tools::generate_model;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

#[test]
fn bad_model_files_get_the_expected_diagnostics() {
    let dir = root().join("tests/bad-models");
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
    let expected = generate_all(&root().join("models"), "models").expect("models generate");
    let report = staleness_report(&root().join("crane-models/src/generated"), &expected);
    assert!(
        report.is_empty(),
        "run `cargo run --release -p build-tools -- generate`:\n{report}"
    );
}

#[test]
fn generation_is_byte_identical_run_to_run() {
    let first = generate_all(&root().join("models"), "models").unwrap();
    let second = generate_all(&root().join("models"), "models").unwrap();
    assert_eq!(first, second);
}

#[test]
fn the_staleness_check_catches_an_edited_and_an_orphaned_file() {
    let expected = generate_all(&root().join("models"), "models").unwrap();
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
    for file in build_tools::generate::model_files(&root().join("models")).unwrap() {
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
        let generated =
            std::fs::read_to_string(root().join(format!("crane-models/src/generated/{id}.rs")))
                .unwrap();
        let without_header = generated
            .strip_prefix(&build_tools::emit::header(&shown))
            .expect("header");
        assert_eq!(formatted, without_header, "{shown}");
    }
}
