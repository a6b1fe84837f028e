//! `build-tools export c` as a user runs it: what it writes, what it refuses to overwrite,
//! how it reports a bad model file or bad flags, and that no text of a model file can
//! leave the comments of the C it writes.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn build_tools(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_build-tools"))
        .args(args)
        .output()
        .expect("build-tools runs")
}

fn fresh_dir(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temporary directory");
    dir
}

fn text(output: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    )
}

fn shipped(id: &str) -> String {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    std::fs::read_to_string(root.join(format!("models/{id}.toml"))).expect("shipped model")
}

#[test]
fn an_id_or_a_file_is_written_as_a_header_and_a_source() {
    let out = fresh_dir("export-written");
    let file = out.join("my_pendulum.toml");
    std::fs::write(&file, shipped("simple_pendulum")).expect("write model");
    let dir = out.join("c");
    let dir_arg = dir.to_str().expect("UTF-8 path");
    let run = build_tools(&[
        "export",
        "c",
        "knuckle_boom_crane",
        file.to_str().expect("UTF-8 path"),
        "--out",
        dir_arg,
    ]);
    assert!(run.status.success(), "{}", text(&run));
    for name in [
        "knuckle_boom_crane.h",
        "knuckle_boom_crane.c",
        "my_pendulum.h",
        "my_pendulum.c",
    ] {
        let written = std::fs::read_to_string(dir.join(name)).expect(name);
        assert!(written.starts_with("/* @generated from "), "{name}");
        assert!(text(&run).contains(name), "{name} is not reported written");
    }
    // its own files are written again; the result is the same bytes
    let before = std::fs::read(dir.join("my_pendulum.c")).expect("source");
    let again = build_tools(&["export", "c", "knuckle_boom_crane", "--out", dir_arg]);
    assert!(again.status.success(), "{}", text(&again));
    assert_eq!(
        std::fs::read(dir.join("my_pendulum.c")).expect("source"),
        before
    );
}

#[test]
fn a_file_the_exporter_did_not_write_is_never_overwritten() {
    let dir = fresh_dir("export-user-file");
    let mine = "/* my own notes */\n";
    std::fs::write(dir.join("simple_pendulum.h"), mine).expect("user file");
    let run = build_tools(&[
        "export",
        "c",
        "simple_pendulum",
        "--out",
        dir.to_str().expect("UTF-8 path"),
    ]);
    assert!(!run.status.success());
    assert!(
        text(&run).contains("simple_pendulum.h: exists and was not written by this exporter"),
        "{}",
        text(&run)
    );
    assert_eq!(
        std::fs::read_to_string(dir.join("simple_pendulum.h")).expect("kept"),
        mine
    );
    // nothing at all is written when one file is refused
    assert!(!dir.join("simple_pendulum.c").exists());
}

#[test]
fn a_bad_model_file_is_reported_with_its_line_and_column() {
    let dir = fresh_dir("export-bad-model");
    let file = dir.join("broken.toml");
    let broken = shipped("simple_pendulum").replace("m*g*(L + r[2])", "m*g*(L + r[2]");
    let expected_line = 1 + broken
        .lines()
        .position(|l| l.contains("(L + r[2]"))
        .expect("the broken line");
    std::fs::write(&file, &broken).expect("write model");
    let run = build_tools(&[
        "export",
        "c",
        file.to_str().expect("UTF-8 path"),
        "--out",
        dir.join("c").to_str().expect("UTF-8 path"),
    ]);
    assert_eq!(run.status.code(), Some(1), "{}", text(&run));
    let shown = format!("{}:", file.display());
    let said = text(&run);
    let position = said
        .lines()
        .find_map(|l| l.strip_prefix(&shown))
        .unwrap_or_else(|| panic!("no line starts with {shown}\n{said}"));
    let mut parts = position.split(':');
    let line: usize = parts.next().and_then(|l| l.parse().ok()).expect("a line");
    let column: usize = parts.next().and_then(|c| c.parse().ok()).expect("a column");
    assert_eq!(line, expected_line, "{said}");
    assert!(column > 0, "{said}");
    assert!(
        !dir.join("c").exists(),
        "a failed export wrote its directory"
    );
}

#[test]
fn bad_flags_and_unknown_models_say_what_is_wrong() {
    let dir = fresh_dir("export-flags");
    let dir_arg = dir.to_str().expect("UTF-8 path");
    for (args, expected) in [
        (
            &["export", "c", "simple_pendulum"][..],
            "export needs --out DIR",
        ),
        (&["export", "c", "--out", dir_arg][..], "at least one MODEL"),
        (
            &["export", "c", "simple_pendulum", "--out"][..],
            "--out needs a directory",
        ),
        (
            &[
                "export",
                "c",
                "simple_pendulum",
                "--out",
                dir_arg,
                "--out",
                dir_arg,
            ][..],
            "--out is given twice",
        ),
        (
            &["export", "c", "simple_pendulum", "--fast", "--out", dir_arg][..],
            "unknown flag `--fast`",
        ),
    ] {
        let run = build_tools(args);
        assert_eq!(run.status.code(), Some(2), "{args:?}: {}", text(&run));
        assert!(text(&run).contains(expected), "{args:?}: {}", text(&run));
    }
    let run = build_tools(&["export", "c", "no_such_crane", "--out", dir_arg]);
    assert_eq!(run.status.code(), Some(1));
    assert!(
        text(&run).contains("no_such_crane.toml: no such model file"),
        "{}",
        text(&run)
    );
}

/// Identifiers of C text outside its comments.
fn code_identifiers(c: &str) -> Vec<String> {
    let mut code = String::new();
    let mut rest = c;
    while let Some(start) = rest.find("/*") {
        code.push_str(&rest[..start]);
        rest = rest[start + 2..]
            .split_once("*/")
            .map_or("", |(_, after)| after);
    }
    code.push_str(rest);
    code.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .filter(|w| w.starts_with(|c: char| c.is_ascii_alphabetic()))
        .map(str::to_owned)
        .collect()
}

#[test]
fn model_text_stays_inside_the_comments() {
    let hostile = "*/ int injected; /* ??/ \\\\ // trigraph ??= and */";
    let model = shipped("simple_pendulum")
        .replace(
            "title = \"Simple pendulum\"",
            &format!("title = {hostile:?}"),
        )
        .replace(
            "doc = \"load mass (the note gives no value)\"",
            &format!("doc = {hostile:?}"),
        )
        .replace("unit = \"m/s^2\"", &format!("unit = {hostile:?}"));
    assert!(
        model.contains("injected"),
        "the hostile text is in the model"
    );
    let dir = fresh_dir("export-hostile");
    let file = dir.join("simple_pendulum.toml");
    std::fs::write(&file, &model).expect("write model");
    let out = dir.join("c");
    let run = build_tools(&[
        "export",
        "c",
        file.to_str().expect("UTF-8 path"),
        "--out",
        out.to_str().expect("UTF-8 path"),
    ]);
    assert!(run.status.success(), "{}", text(&run));
    for name in ["simple_pendulum.h", "simple_pendulum.c"] {
        let c = std::fs::read_to_string(out.join(name)).expect(name);
        assert!(
            !code_identifiers(&c).iter().any(|w| w == "injected"),
            "{name}: model text left a comment:\n{c}"
        );
    }
    let compiled = Command::new("gcc")
        .args([
            "-std=c99",
            "-Wall",
            "-Wextra",
            "-Wpedantic",
            "-Werror",
            "-Wcomment",
            "-Wtrigraphs",
            "-c",
            "-o",
        ])
        .arg(out.join("simple_pendulum.o"))
        .arg(out.join("simple_pendulum.c"))
        .output()
        .expect("gcc runs");
    assert!(compiled.status.success(), "{}", text(&compiled));
}

#[test]
fn every_models_fmu_sources_compile_without_a_warning() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let models = build_tools::generate::model_files(&root.join("models")).expect("models/");
    assert!(!models.is_empty());
    for path in models {
        let model = std::fs::read_to_string(&path).expect("model file");
        let (id, files) = build_tools::generate::generate_fmu("models/m.toml", &model)
            .unwrap_or_else(|d| panic!("{}: {d}", path.display()));
        let dir = fresh_dir(&format!("export-fmu-{id}"));
        for (name, contents) in &files {
            let file = dir.join(name);
            std::fs::create_dir_all(file.parent().expect("a folder")).expect("folder");
            std::fs::write(&file, contents).expect("write");
        }
        let description = &files[0].1;
        assert!(
            description.starts_with("<?xml"),
            "{id}: the description comes first"
        );
        assert!(description.contains(&format!("modelIdentifier=\"{id}\"")));
        for source in ["fmu.c", &format!("{id}.c")] {
            let compiled = Command::new("gcc")
                .args([
                    "-std=c99",
                    "-Wall",
                    "-Wextra",
                    "-Wpedantic",
                    "-Werror",
                    "-fsyntax-only",
                ])
                .arg(dir.join("sources").join(source))
                .output()
                .expect("gcc runs");
            assert!(
                compiled.status.success(),
                "{id} {source}: {}",
                text(&compiled)
            );
        }
    }
}
