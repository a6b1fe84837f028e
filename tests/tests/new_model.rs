//! Adding a crane needs a model file and nothing else: in a copy of the workspace, a new
//! model is written under `models/` and taken through the README's "Adding a crane"
//! steps (generate, check, structure tests, CasADi cross-check, CasADi fixture test)
//! without touching any other file by hand. Afterwards every file of the copy that
//! changed must be generated output.
//!
//! The nested builds take minutes and the cross-check needs Python with CasADi, so the
//! test is ignored by default; `.ci/run` runs it with
//! `cargo test -p crane-tests --test new_model -- --ignored`.

use crane_tests::workspace_root;
use std::collections::{BTreeMap, BTreeSet};
use std::hash::{DefaultHasher, Hash, Hasher};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

/// The new model's id (its file name) and text. Unlike the existing models, a slewing
/// jib: the hoist rope hangs from the tip of a jib that turns about the mast, its length
/// is a coordinate, and the jib's inertia is a derived parameter.
const MODEL_ID: &str = "slewing_jib_hoist";
const MODEL_TEXT: &str = r#"# A slewing jib with a hoisted load. The jib, a slender rod of mass m_j and length R,
# turns about the vertical axis; the rope hangs from its tip and is reeled in and out,
# so its length l is a coordinate; the load swings in the vertical plane of the jib.
[model]
name = "SlewingJibHoist"
title = "Slewing jib with a hoisted load swinging in the jib's plane"
source = "crane-tests new_model test: a crane added by its model file alone"

[coordinates]
phi   = { unit = "rad", actuated = true, doc = "slewing angle of the jib about the vertical axis" }
l     = { unit = "m", actuated = true, domain = "0.5 <= l < 30", doc = "rope length (hoist)" }
theta = { unit = "rad", domain = "abs(theta) < pi/2", doc = "swing of the load away from the mast, in the jib's plane" }

[parameters]
m_j = { value = 50,   unit = "kg",    doc = "jib mass (slender rod)" }
R   = { value = 4,    unit = "m",     doc = "jib length, from the mast to the rope" }
m   = { value = 5,    unit = "kg",    doc = "load mass" }
g   = { value = 9.81, unit = "m/s^2", doc = "acceleration due to gravity" }

[derived]
# moment of inertia of the jib about the mast
J = "m_j*R^2/3"

[let]
# the load, in the frame of the mast foot
p = "Rz(phi)*[R + l*sin(theta), 0, -l*cos(theta)]"

[energy]
T = "J/2*dot(phi)^2 + m/2*norm2(dt(p))"
V = "m*g*p[2]"
"#;

/// Where generated output goes; a file outside these that changed was edited by hand.
const GENERATED_DIRS: &[&str] = &["crane-models/src/generated/", "tests/fixtures/casadi/"];

/// Lines of a failed command's output shown in the failure message.
const TAIL_LINES: usize = 60;

/// The cargo target directory of this build (the parent of `CARGO_TARGET_TMPDIR`).
fn target_dir() -> PathBuf {
    Path::new(env!("CARGO_TARGET_TMPDIR"))
        .parent()
        .expect("CARGO_TARGET_TMPDIR is inside the target directory")
        .to_path_buf()
}

/// The workspace's files, relative to its root: what git tracks plus untracked files it
/// does not ignore (so work in progress is copied too), without files deleted from the
/// work tree. Without git: every file outside `target/`, `.git/` and `__pycache__/`.
fn workspace_files(root: &Path) -> Vec<PathBuf> {
    let listed = Command::new("git")
        .args([
            "ls-files",
            "-z",
            "--cached",
            "--others",
            "--exclude-standard",
        ])
        .current_dir(root)
        .output();
    match listed {
        Ok(out) if out.status.success() => {
            let mut files: Vec<PathBuf> = out
                .stdout
                .split(|&b| b == 0)
                .filter(|p| !p.is_empty())
                .map(|p| PathBuf::from(String::from_utf8_lossy(p).into_owned()))
                .filter(|p| root.join(p).is_file())
                .collect();
            files.sort();
            files.dedup();
            files
        }
        _ => {
            let mut files = Vec::new();
            walk(
                root,
                Path::new(""),
                &["target", ".git", "__pycache__"],
                &mut files,
            );
            files
        }
    }
}

/// Files under `root/rel`, relative to `root`, skipping directories named in `skip`.
fn walk(root: &Path, rel: &Path, skip: &[&str], files: &mut Vec<PathBuf>) {
    let dir = root.join(rel);
    let mut entries: Vec<_> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.expect("directory entry"))
        .collect();
    entries.sort_by_key(|e| e.file_name());
    for entry in entries {
        let path = rel.join(entry.file_name());
        let kind = entry.file_type().expect("file type");
        if kind.is_dir() {
            if !skip.iter().any(|s| entry.file_name() == *s) {
                walk(root, &path, skip, files);
            }
        } else if kind.is_file() {
            files.push(path);
        }
    }
}

/// Every file of a directory tree with its contents.
fn snapshot(root: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut files = Vec::new();
    walk(root, Path::new(""), &[], &mut files);
    files
        .into_iter()
        .map(|p| {
            let bytes = std::fs::read(root.join(&p)).expect("readable file");
            (p, bytes)
        })
        .collect()
}

fn tail(text: &str) -> String {
    let lines: Vec<&str> = text.lines().collect();
    let start = lines.len().saturating_sub(TAIL_LINES);
    let mut out = String::new();
    if start > 0 {
        out.push_str(&format!("[... {start} lines before]\n"));
    }
    for line in &lines[start..] {
        out.push_str(line);
        out.push('\n');
    }
    out
}

/// Runs `cmd` in `dir`; on failure panics with the command, its status and the tail of
/// its output. Returns stdout.
fn run(what: &str, dir: &Path, program: &str, args: &[&str]) -> String {
    let mut cmd = Command::new(program);
    cmd.args(args)
        .current_dir(dir)
        .env("CARGO_TERM_COLOR", "never")
        .env("PYTHONDONTWRITEBYTECODE", "1");
    let shown = format!("{program} {}", args.join(" "));
    let start = Instant::now();
    let out = cmd
        .output()
        .unwrap_or_else(|e| panic!("{what}: cannot run `{shown}`: {e}"));
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(
        out.status.success(),
        "{what}: `{shown}` in {} failed ({})\n--- stdout (tail)\n{}--- stderr (tail)\n{}",
        dir.display(),
        out.status,
        tail(&stdout),
        tail(&stderr),
    );
    eprintln!(
        "{what}: `{shown}` ok in {:.1} s",
        start.elapsed().as_secs_f64()
    );
    stdout
}

/// Names of the tests reported as passed in libtest output, by their first path segment.
fn passed_tests(output: &str) -> BTreeMap<String, BTreeSet<String>> {
    let mut by_module: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for line in output.lines() {
        let Some(rest) = line.strip_prefix("test ") else {
            continue;
        };
        let Some(name) = rest.strip_suffix(" ... ok") else {
            continue;
        };
        if let Some((module, test)) = name.split_once("::") {
            by_module
                .entry(module.to_owned())
                .or_default()
                .insert(test.to_owned());
        }
    }
    by_module
}

#[test]
#[ignore = "builds a copy of the workspace (minutes) and needs python3 with casadi==3.8.2; \
            run by .ci/run with `cargo test -p crane-tests --test new_model -- --ignored`"]
fn a_new_model_file_is_all_it_takes() {
    let root = workspace_root();
    let model_rel = format!("models/{MODEL_ID}.toml");
    assert!(
        !root.join(&model_rel).exists(),
        "{model_rel} already exists in the workspace: give the test's model another id"
    );

    // One copy per workspace, at a fixed path so the reused target directory does not
    // collect a set of artifacts per run.
    let mut hasher = DefaultHasher::new();
    root.hash(&mut hasher);
    let copy = std::env::temp_dir().join(format!("crane-new-model-{:016x}", hasher.finish()));
    if copy.exists() {
        std::fs::remove_dir_all(&copy).unwrap_or_else(|e| panic!("{}: {e}", copy.display()));
    }
    let files = workspace_files(&root);
    assert!(
        files.iter().any(|f| f == Path::new("Cargo.lock")),
        "Cargo.lock is not among the workspace files; the nested --offline build needs it"
    );
    for rel in &files {
        let to = copy.join(rel);
        std::fs::create_dir_all(to.parent().expect("a file has a parent")).expect("mkdir");
        std::fs::copy(root.join(rel), &to)
            .unwrap_or_else(|e| panic!("copy {}: {e}", rel.display()));
    }
    std::fs::write(copy.join(&model_rel), MODEL_TEXT).expect("write the model file");
    let before = snapshot(&copy);
    eprintln!("copied {} files to {}", files.len(), copy.display());

    let nested_target = target_dir().join("new-model-check");
    let nested_target = nested_target.to_str().expect("UTF-8 target path");
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned());
    let cargo_in_copy = |what: &str, args: &[&str]| {
        let mut all = args.to_vec();
        // `cargo <sub> --offline --target-dir DIR <rest>`: options before any `--`.
        all.splice(1..1, ["--offline", "--target-dir", nested_target]);
        run(what, &copy, &cargo, &all)
    };

    // README, "Adding a crane", step 2: generate, and the check that it is fresh.
    cargo_in_copy(
        "generate",
        &["run", "--release", "-p", "build-tools", "--", "generate"],
    );
    let generated = format!("crane-models/src/generated/{MODEL_ID}.rs");
    assert!(
        copy.join(&generated).is_file(),
        "generate did not write {generated}"
    );
    cargo_in_copy(
        "check",
        &["run", "--release", "-p", "build-tools", "--", "check"],
    );

    // The structure tests pick the new model up through for_each_model!.
    let structure = cargo_in_copy(
        "structure tests",
        &["test", "-p", "crane-tests", "--test", "structure"],
    );
    let passed = passed_tests(&structure);
    let ours = passed.get(MODEL_ID).cloned().unwrap_or_default();
    assert!(
        !ours.is_empty(),
        "the structure tests ran no test of `{MODEL_ID}`; they ran:\n{}",
        tail(&structure)
    );
    for (module, tests) in passed.iter().filter(|(m, _)| *m != MODEL_ID) {
        let missing: Vec<&String> = tests.difference(&ours).collect();
        assert!(
            missing.is_empty(),
            "`{module}` ran structure tests {missing:?} that `{MODEL_ID}` did not (it ran {ours:?})"
        );
    }
    eprintln!("structure tests of {MODEL_ID}: {ours:?}");

    // Step 3: the CasADi fixture, with the second opinion compared against the generated
    // code through the copy's own `crane eval`, then the fixture test.
    cargo_in_copy("crane binary", &["build", "--release", "--bin", "crane"]);
    let crane = format!("{nested_target}/release/crane");
    let opinion = run(
        "CasADi cross-check",
        &copy,
        "python3",
        &[
            "build-tools/casadi/crosscheck.py",
            "--crane",
            &crane,
            &model_rel,
        ],
    );
    assert!(
        opinion.contains("CasADi and the generated code agree"),
        "the second opinion does not say the derivations agree:\n{opinion}"
    );
    let fixture_rel = format!("tests/fixtures/casadi/{MODEL_ID}.json");
    let fixture = std::fs::read_to_string(copy.join(&fixture_rel))
        .unwrap_or_else(|e| panic!("the cross-check wrote no {fixture_rel}: {e}"));
    let fixture: serde_json::Value = serde_json::from_str(&fixture).expect("fixture is JSON");
    assert_eq!(fixture["model"], MODEL_ID, "{fixture_rel}: model id");
    let casadi = cargo_in_copy(
        "CasADi fixture test",
        &["test", "-p", "crane-tests", "--test", "casadi"],
    );
    assert!(
        casadi.contains("test generated_code_matches_casadi ... ok"),
        "the fixture comparison did not run:\n{}",
        tail(&casadi)
    );

    // Nothing but generated output changed besides the model file written above.
    let after = snapshot(&copy);
    let changed: Vec<&PathBuf> = after
        .keys()
        .chain(before.keys())
        .collect::<BTreeSet<_>>()
        .into_iter()
        .filter(|p| before.get(*p) != after.get(*p))
        .collect();
    let by_hand: Vec<&&PathBuf> = changed
        .iter()
        .filter(|p| {
            let p = p.to_string_lossy().replace('\\', "/");
            !GENERATED_DIRS.iter().any(|d| p.starts_with(d))
        })
        .collect();
    assert!(
        by_hand.is_empty(),
        "files outside {GENERATED_DIRS:?} changed: {by_hand:?}"
    );
    for expected in [&generated, &fixture_rel] {
        assert!(
            changed.iter().any(|p| p.as_path() == Path::new(expected)),
            "{expected} is not among the changed files {changed:?}"
        );
    }
    eprintln!("changed besides {model_rel}: {changed:?}");
    std::fs::remove_dir_all(&copy).unwrap_or_else(|e| panic!("{}: {e}", copy.display()));
}
