//! A name in a model file that the generated code also uses must be refused with a
//! diagnostic or produce code that compiles; it must never produce broken Rust.
//!
//! The names tried: every identifier of the checked-in generated files (locals,
//! arguments, fields, items, imports), the names each of them imports, the names of
//! Rust's 2024 prelude and the model's own type name. Each is used in turn as a
//! coordinate, a parameter, a derived parameter, a `[let]` name and, when it is
//! UpperCamelCase, as the model's `name`, in a one-coordinate pendulum. Every model the
//! generator accepts becomes a module of one temporary crate, checked with one
//! `cargo check` (its own target directory, `target/name-collisions`).
//!
//! The same cases are exported as C, and every one the generator accepts must compile with
//! `gcc -std=c99 -Wall -Wextra -Wpedantic -Werror`; the names tried then include C's
//! keywords, every identifier of the shipped models' C, and every macro `<math.h>` defines
//! in strict C99 and in GNU C (as gcc itself lists them).
//!
//! A full table of the outcomes is written to `target/tmp/name-collisions.txt`.

use crane_tests::workspace_root;
use proc_macro2::{TokenStream, TokenTree};
use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

/// Rust's 2024 prelude (`std::prelude::rust_2024`): types, traits, functions and
/// variants; the macros in scope everywhere; primitive types; crates in the extern
/// prelude.
const PRELUDE: &[&str] = &[
    // marker, ops, mem
    "Copy Send Sized Sync Unpin Drop Fn FnMut FnOnce AsyncFn AsyncFnMut AsyncFnOnce",
    "drop size_of size_of_val align_of align_of_val",
    // boxed, borrow, clone, cmp, convert, default
    "Box ToOwned Clone PartialEq PartialOrd Eq Ord AsRef AsMut Into From TryFrom TryInto Default",
    // iter, future
    "Iterator Extend IntoIterator DoubleEndedIterator ExactSizeIterator FromIterator",
    "Future IntoFuture",
    // option, result, string, vec
    "Option Some None Result Ok Err String ToString Vec",
    // derive macros
    "Debug Hash",
    // macros
    "assert assert_eq assert_ne debug_assert debug_assert_eq cfg column concat dbg env",
    "eprint eprintln file format format_args include include_str line matches module_path",
    "panic print println stringify todo unimplemented unreachable vec write writeln",
    // primitive types
    "bool char str f32 f64 i8 i16 i32 i64 i128 isize u8 u16 u32 u64 u128 usize",
    // extern prelude
    "std core alloc",
];

/// C99's keywords.
const C_KEYWORDS: &str = "auto break case char const continue default do double else enum \
    extern float for goto if inline int long register restrict return short signed sizeof \
    static struct switch typedef union unsigned void volatile while";

/// Identifiers of C text outside its comments.
fn c_identifiers(text: &str, out: &mut BTreeSet<String>) {
    let mut rest = text;
    let mut code = String::new();
    while let Some(start) = rest.find("/*") {
        code.push_str(&rest[..start]);
        rest = rest[start..]
            .split_once("*/")
            .map_or("", |(_, after)| after);
    }
    code.push_str(rest);
    for word in code.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_')) {
        if word.starts_with(|c: char| c.is_ascii_alphabetic() || c == '_') {
            out.insert(word.to_owned());
        }
    }
}

/// The names a model name meets in C: keywords, the shipped models' C, and the macros
/// gcc defines with `<math.h>` included, in strict C99 and in GNU C.
fn c_names(root: &Path) -> BTreeSet<String> {
    let mut names: BTreeSet<String> = C_KEYWORDS.split_whitespace().map(str::to_owned).collect();
    for path in build_tools::generate::model_files(&root.join("models")).expect("models/") {
        let text = std::fs::read_to_string(&path).expect("model file");
        let files = build_tools::generate::generate_c("models/x.toml", &text).expect("exports");
        for (_, text) in files {
            c_identifiers(&text, &mut names);
        }
    }
    // temporaries and products (`t` or `p` and digits) are one rule, tried already with
    // the thousands of them in the Rust
    names.retain(|n| {
        !(n.len() > 1
            && (n.starts_with('t') || n.starts_with('p'))
            && n[1..].bytes().all(|b| b.is_ascii_digit()))
    });
    for standard in [&["-std=c99"][..], &[]] {
        let out = Command::new("gcc")
            .args(standard)
            .args(["-dM", "-E", "-include", "math.h", "-x", "c", "/dev/null"])
            .output()
            .expect("gcc runs");
        assert!(out.status.success(), "gcc -dM -E fails");
        for line in String::from_utf8_lossy(&out.stdout).lines() {
            if let Some(name) = line
                .strip_prefix("#define ")
                .and_then(|l| l.split([' ', '(']).next())
            {
                names.insert(name.to_owned());
            }
        }
    }
    names
}

/// gcc on every accepted case's C (its header pasted in place of the include, so each file
/// stands alone): the first error of each case that fails.
fn check_c(dir: &Path, sources: &[[(String, String); 2]]) -> BTreeMap<usize, String> {
    if dir.exists() {
        std::fs::remove_dir_all(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    }
    std::fs::create_dir_all(dir).expect("create the C case directory");
    let mut files = Vec::new();
    for (i, [(header_name, header), (_, source)]) in sources.iter().enumerate() {
        let include = format!("#include \"{header_name}\"");
        let file = dir.join(format!("case_{i}.c"));
        std::fs::write(&file, source.replace(&include, header)).expect("write C case");
        files.push(file);
    }
    let mut errors = BTreeMap::new();
    // a few hundred files per gcc, so no command line grows too long
    for chunk in files.chunks(200) {
        let out = Command::new("gcc")
            .args([
                "-std=c99",
                "-Wall",
                "-Wextra",
                "-Wpedantic",
                "-Werror",
                "-fsyntax-only",
            ])
            .args(chunk)
            .current_dir(dir)
            .output()
            .expect("gcc runs");
        for line in String::from_utf8_lossy(&out.stderr).lines() {
            let Some(rest) = line.split("case_").nth(1) else {
                continue;
            };
            let Some((number, after)) = rest.split_once(".c:") else {
                continue;
            };
            if after.contains("error")
                && let Ok(i) = number.parse::<usize>()
            {
                errors.entry(i).or_insert_with(|| line.to_owned());
            }
        }
        if !out.status.success() && errors.is_empty() {
            panic!(
                "gcc fails, and not in a case: {}",
                String::from_utf8_lossy(&out.stderr)
            );
        }
    }
    errors
}

/// Where the generated code lives.
const GENERATED_DIR: &str = "crane-models/src/generated";

/// The path every case is generated under (and that its diagnostics must name).
const CASE_PATH: &str = "models/name_collision.toml";

/// Rounds of `cargo check`: after a failing round the cases it reported are set aside and
/// the rest are checked again, so one run lists every case that breaks.
const MAX_ROUNDS: usize = 6;

fn tmp_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
}

fn target_dir() -> PathBuf {
    tmp_dir()
        .parent()
        .expect("CARGO_TARGET_TMPDIR is inside the target directory")
        .to_path_buf()
}

fn collect_idents(tokens: TokenStream, out: &mut BTreeSet<String>) {
    for tree in tokens {
        match tree {
            TokenTree::Ident(ident) => {
                let text = ident.to_string();
                out.insert(text.strip_prefix("r#").unwrap_or(&text).to_owned());
            }
            TokenTree::Group(group) => collect_idents(group.stream(), out),
            TokenTree::Punct(_) | TokenTree::Literal(_) => {}
        }
    }
}

fn collect_imports(tree: &syn::UseTree, out: &mut BTreeSet<String>) {
    match tree {
        syn::UseTree::Path(p) => collect_imports(&p.tree, out),
        syn::UseTree::Name(n) => {
            out.insert(n.ident.to_string());
        }
        syn::UseTree::Rename(r) => {
            out.insert(r.rename.to_string());
        }
        syn::UseTree::Group(g) => g.items.iter().for_each(|t| collect_imports(t, out)),
        syn::UseTree::Glob(_) => {}
    }
}

/// Every identifier of the generated files, and the names they import.
fn generated_names(root: &Path) -> (BTreeSet<String>, BTreeSet<String>, usize) {
    let dir = root.join(GENERATED_DIR);
    let mut idents = BTreeSet::new();
    let mut imports = BTreeSet::new();
    let mut files = 0;
    for entry in std::fs::read_dir(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
        let path = entry.expect("directory entry").path();
        if path.extension().is_none_or(|e| e != "rs") {
            continue;
        }
        let text = std::fs::read_to_string(&path).expect("generated file is UTF-8");
        let tokens: TokenStream = text
            .parse()
            .unwrap_or_else(|e| panic!("{}: does not tokenise: {e:?}", path.display()));
        collect_idents(tokens, &mut idents);
        let file = syn::parse_file(&text)
            .unwrap_or_else(|e| panic!("{}: does not parse: {e}", path.display()));
        for item in &file.items {
            if let syn::Item::Use(u) = item {
                collect_imports(&u.tree, &mut imports);
            }
        }
        files += 1;
    }
    assert!(files > 0, "no generated files in {}", dir.display());
    (idents, imports, files)
}

/// The names of the case model, a pendulum whose rope winds onto a drum as it swings
/// (free length `l + a*c`), so the coordinate appears in M, C, G, Ṁ, T and V both inside
/// sin/cos and outside; each name is replaced in one role at a time.
#[derive(Clone)]
struct Template {
    name: String,
    coordinate: String,
    mass: String,
    length: String,
    gravity: String,
    radius: String,
    weight: String,
    position: String,
}

impl Template {
    /// The case model with none of `taken` as its own names.
    fn new(taken: &BTreeSet<String>) -> Self {
        let fresh = |base: &str| {
            (0..)
                .map(|i| {
                    if i == 0 {
                        base.to_owned()
                    } else {
                        format!("{base}{i}")
                    }
                })
                .find(|n| !taken.contains(n))
                .expect("a fresh name")
        };
        Template {
            name: fresh("NameCollisionCase"),
            coordinate: fresh("swing"),
            mass: fresh("load"),
            length: fresh("rope"),
            gravity: fresh("grav"),
            radius: fresh("drum"),
            weight: fresh("heft"),
            position: fresh("tip"),
        }
    }

    fn text(&self) -> String {
        let Template {
            name,
            coordinate: c,
            mass: m,
            length: l,
            gravity: g,
            radius: a,
            weight: w,
            position: p,
        } = self;
        format!(
            r#"[model]
name = "{name}"
title = "Pendulum on a rope that winds onto a drum"
source = "crane-tests name_collisions test"

[coordinates]
{c} = {{ unit = "rad", domain = "abs({c}) < pi/2", doc = "swing angle" }}

[parameters]
{m} = {{ value = 1, unit = "kg", doc = "load mass" }}
{l} = {{ value = 1, unit = "m", doc = "free rope length at zero swing" }}
{g} = {{ value = 9.81, unit = "m/s^2", doc = "acceleration due to gravity" }}
{a} = {{ value = 0.1, unit = "m", doc = "drum radius" }}

[derived]
{w} = "{m}*{g}"

[let]
{p} = "{a}*[cos({c}), 0, sin({c})] + ({l} + {a}*{c})*[sin({c}), 0, -cos({c})]"

[energy]
T = "{m}/2*norm2(dt({p}))"
V = "{w}*{p}[2]"
"#
        )
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Role {
    Coordinate,
    Parameter,
    Derived,
    Let,
    ModelName,
}

impl Role {
    fn apply(self, template: &Template, name: &str) -> Template {
        let mut t = template.clone();
        let slot = match self {
            Role::Coordinate => &mut t.coordinate,
            Role::Parameter => &mut t.mass,
            Role::Derived => &mut t.weight,
            Role::Let => &mut t.position,
            Role::ModelName => &mut t.name,
        };
        *slot = name.to_owned();
        t
    }
}

fn is_upper_camel_case(name: &str) -> bool {
    name.starts_with(|c: char| c.is_ascii_uppercase())
        && name.chars().all(|c| c.is_ascii_alphanumeric())
}

enum Outcome {
    /// Refused with a well-formed diagnostic (its first line).
    Refused(String),
    /// Refused, but the diagnostic lacks the file, a position or a reason.
    BadDiagnostic(String),
    /// The generator panicked.
    Panicked(String),
    /// Generated; the index of its source among the distinct sources.
    Generated(usize),
}

/// Problems with a diagnostic for `name` in a model file whose text is `text`, if any.
fn diagnostic_problem(shown: &str, text: &str, name: &str) -> Option<String> {
    let first = shown.lines().next().unwrap_or("");
    let Some(rest) = first.strip_prefix(&format!("{CASE_PATH}:")) else {
        return Some(format!("does not start with the file `{CASE_PATH}:`"));
    };
    let mut parts = rest.splitn(3, ':');
    let (Some(line), Some(column), Some(message)) = (parts.next(), parts.next(), parts.next())
    else {
        return Some("has no line:column".into());
    };
    let (Ok(line), Ok(column)) = (line.parse::<usize>(), column.parse::<usize>()) else {
        return Some("has no numeric line:column".into());
    };
    let Some(source_line) = line.checked_sub(1).and_then(|i| text.lines().nth(i)) else {
        return Some(format!("line {line} is not in the file"));
    };
    if column == 0 || column > source_line.chars().count() + 1 {
        return Some(format!("column {column} is not on line {line}"));
    }
    let message = message.trim_start();
    let message = message.strip_prefix("error:").unwrap_or(message).trim();
    if message.is_empty() {
        return Some("says nothing about why".into());
    }
    if !message.contains(name) && !source_line.contains(name) {
        return Some(format!(
            "neither the message nor line {line} (`{source_line}`) mentions `{name}`"
        ));
    }
    None
}

fn generate(text: &str, name: &str, sources: &mut Vec<String>) -> Outcome {
    let result =
        std::panic::catch_unwind(|| build_tools::generate_model(CASE_PATH, text).map(|g| g.source));
    match result {
        Err(panic) => Outcome::Panicked(
            panic
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| panic.downcast_ref::<&str>().map(|s| (*s).to_owned()))
                .unwrap_or_else(|| "(no message)".into()),
        ),
        Ok(Err(diagnostic)) => {
            let shown = diagnostic.to_string();
            match diagnostic_problem(&shown, text, name) {
                None => Outcome::Refused(shown.lines().next().unwrap_or("").to_owned()),
                Some(problem) => Outcome::BadDiagnostic(format!("{problem}:\n{shown}")),
            }
        }
        Ok(Ok(source)) => match sources.iter().position(|s| *s == source) {
            Some(i) => Outcome::Generated(i),
            None => {
                sources.push(source);
                Outcome::Generated(sources.len() - 1)
            }
        },
    }
}

/// `nalgebra = ...` as the workspace's `Cargo.toml` declares it.
fn nalgebra_dependency(root: &Path) -> String {
    let manifest = std::fs::read_to_string(root.join("Cargo.toml")).expect("workspace Cargo.toml");
    let mut in_dependencies = false;
    for line in manifest.lines() {
        let line = line.trim();
        if line.starts_with('[') {
            in_dependencies = line == "[workspace.dependencies]";
        } else if in_dependencies
            && line
                .strip_prefix("nalgebra")
                .is_some_and(|r| r.trim_start().starts_with('='))
        {
            return line.to_owned();
        }
    }
    panic!("no nalgebra in [workspace.dependencies] of the workspace Cargo.toml")
}

/// Writes the crate of generated cases; `lib.rs` is written per round.
fn write_crate(root: &Path, dir: &Path, sources: &[String]) {
    if dir.exists() {
        std::fs::remove_dir_all(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    }
    std::fs::create_dir_all(dir.join("src/cases")).expect("create the case crate");
    let crane_models = root.join("crane-models");
    let manifest = format!(
        "[package]\nname = \"name-collision-cases\"\nversion = \"0.0.0\"\nedition = \"2024\"\npublish = false\n\n\
         [dependencies]\ncrane-models = {{ path = {:?} }}\n{}\n\n\
         # not a member of any enclosing workspace\n[workspace]\n",
        crane_models.to_str().expect("UTF-8 path"),
        nalgebra_dependency(root),
    );
    std::fs::write(dir.join("Cargo.toml"), manifest).expect("write Cargo.toml");
    // the workspace's versions of crane-models' dependencies, so --offline resolves
    std::fs::copy(root.join("Cargo.lock"), dir.join("Cargo.lock")).expect("copy Cargo.lock");
    for (i, source) in sources.iter().enumerate() {
        std::fs::write(dir.join(format!("src/cases/case_{i}.rs")), source).expect("write case");
    }
}

/// `cargo check` of the cases in `included`: Ok, or the first error of each case that
/// failed and the whole output.
fn check(dir: &Path, included: &BTreeSet<usize>) -> Result<(), (BTreeMap<usize, String>, String)> {
    let mut lib =
        String::from("//! Generated models whose names collide with the generated code.\n\n");
    for i in included {
        writeln!(lib, "#[path = \"cases/case_{i}.rs\"]\npub mod case_{i};").expect("write");
    }
    std::fs::write(dir.join("src/lib.rs"), lib).expect("write lib.rs");
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned());
    let out = Command::new(cargo)
        .args([
            "check",
            "--offline",
            "--lib",
            "--message-format=short",
            "--target-dir",
        ])
        .arg(target_dir().join("name-collisions"))
        .current_dir(dir)
        .env("CARGO_TERM_COLOR", "never")
        .output()
        .expect("run cargo check");
    if out.status.success() {
        return Ok(());
    }
    let output = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    let mut errors = BTreeMap::new();
    for line in output.lines() {
        let Some(rest) = line.strip_prefix("src/cases/case_") else {
            continue;
        };
        let Some((number, after)) = rest.split_once(".rs:") else {
            continue;
        };
        if !after.contains(": error") {
            continue;
        }
        if let Ok(i) = number.parse::<usize>() {
            errors.entry(i).or_insert_with(|| line.to_owned());
        }
    }
    Err((errors, output))
}

fn head(text: &str, lines: usize) -> String {
    text.lines().take(lines).collect::<Vec<_>>().join("\n")
}

fn tail(text: &str, lines: usize) -> String {
    let all: Vec<&str> = text.lines().collect();
    all[all.len().saturating_sub(lines)..].join("\n")
}

#[test]
#[ignore = "checks a crate of several hundred generated modules (about a minute or more); \
            run by .ci/run with `cargo test -p crane-tests --test name_collisions -- --ignored`"]
fn colliding_names_are_refused_or_compile() {
    let started = Instant::now();
    let root = workspace_root();
    let (idents, imports, files) = generated_names(&root);
    let mut names: BTreeSet<String> = idents.union(&imports).cloned().collect();
    names.extend(
        PRELUDE
            .iter()
            .flat_map(|g| g.split_whitespace())
            .map(str::to_owned),
    );
    names.extend(c_names(&root));
    let template = Template::new(&names);
    // a name like the model's own type
    names.insert(template.name.clone());

    let mut sources = Vec::new();
    let mut cases: Vec<(String, Role, String, Outcome)> = Vec::new();
    // the C of each generated case, by the case's index
    let mut c_cases: Vec<(usize, [(String, String); 2])> = Vec::new();
    let mut c_refused: Vec<String> = Vec::new();
    for name in &names {
        for role in [
            Role::Coordinate,
            Role::Parameter,
            Role::Derived,
            Role::Let,
            Role::ModelName,
        ] {
            if role == Role::ModelName && !is_upper_camel_case(name) {
                continue;
            }
            let text = role.apply(&template, name).text();
            let outcome = generate(&text, name, &mut sources);
            if matches!(outcome, Outcome::Generated(_)) {
                match build_tools::generate::generate_c(CASE_PATH, &text) {
                    Ok(files) => c_cases.push((cases.len(), files)),
                    Err(d) => c_refused.push(format!(
                        "{name} as {role:?}: Rust generated, C refused: {d}"
                    )),
                }
            }
            cases.push((name.clone(), role, text, outcome));
        }
    }
    let generated_in = started.elapsed();

    let dir = tmp_dir().join("name-collisions-crate");
    write_crate(&root, &dir, &sources);
    let mut remaining: BTreeSet<usize> = (0..sources.len()).collect();
    let mut broken: BTreeMap<usize, String> = BTreeMap::new();
    let mut unchecked = None;
    let mut first_output = None;
    let mut rounds = 0;
    for round in 0.. {
        rounds = round + 1;
        match check(&dir, &remaining) {
            Ok(()) => break,
            Err((errors, output)) => {
                first_output.get_or_insert_with(|| head(&output, 60));
                assert!(
                    !errors.is_empty(),
                    "cargo check failed, and not in a case module:\n{}",
                    tail(&output, 80)
                );
                if round + 1 == MAX_ROUNDS {
                    unchecked = Some(tail(&output, 40));
                    for (i, e) in errors {
                        broken.insert(i, e);
                    }
                    break;
                }
                for (i, e) in errors {
                    remaining.remove(&i);
                    broken.insert(i, e);
                }
            }
        }
    }

    let c_files: Vec<[(String, String); 2]> = c_cases.iter().map(|(_, f)| f.clone()).collect();
    let c_broken: BTreeMap<usize, String> = check_c(&tmp_dir().join("name-collisions-c"), &c_files)
        .into_iter()
        .map(|(i, e)| (c_cases[i].0, e))
        .collect();

    // the table, and what went wrong
    let mut table = String::new();
    let mut failures: Vec<String> = c_refused;
    let (mut refused, mut compiled) = (0, 0);
    for (index, (name, role, text, outcome)) in cases.iter().enumerate() {
        let (status, detail) = match outcome {
            Outcome::Refused(first) => {
                refused += 1;
                ("refused", first.clone())
            }
            Outcome::Generated(i) => match broken.get(i) {
                None if c_broken.contains_key(&index) => {
                    let error = &c_broken[&index];
                    failures.push(format!(
                        "{name} as {role:?}: its C does not compile: {error}"
                    ));
                    ("BROKEN C", error.clone())
                }
                None => {
                    compiled += 1;
                    ("compiles", format!("case_{i}"))
                }
                Some(error) => {
                    failures.push(format!("{name} as {role:?}: does not compile: {error}"));
                    ("BROKEN", error.clone())
                }
            },
            Outcome::BadDiagnostic(why) => {
                failures.push(format!(
                    "{name} as {role:?}: refused, but the diagnostic {why}\n{text}"
                ));
                (
                    "BAD DIAGNOSTIC",
                    why.lines().next().unwrap_or("").to_owned(),
                )
            }
            Outcome::Panicked(message) => {
                failures.push(format!(
                    "{name} as {role:?}: the generator panicked: {message}"
                ));
                ("PANICKED", message.clone())
            }
        };
        writeln!(table, "{name}\t{role:?}\t{status}\t{detail}").expect("write");
    }
    let report = tmp_dir().join("name-collisions.txt");
    std::fs::write(&report, &table).expect("write the report");
    eprintln!(
        "{} names from {files} generated files and the prelude, {} cases: {refused} refused, \
         {compiled} compile, {} fail ({} distinct sources, {rounds} rounds of cargo check); \
         generation {:.1} s, total {:.1} s; table in {}",
        names.len(),
        cases.len(),
        failures.len(),
        sources.len(),
        generated_in.as_secs_f64(),
        started.elapsed().as_secs_f64(),
        report.display(),
    );
    if let Some(output) = &unchecked {
        failures.push(format!(
            "after {MAX_ROUNDS} rounds of cargo check further cases may break; the last output:\n{output}"
        ));
    }
    if let Some(output) = &first_output {
        failures.push(format!(
            "cargo check of {} (cases in src/cases/), first round:\n{output}",
            dir.display()
        ));
    }
    assert!(
        failures.is_empty(),
        "{} of {} cases fail (table: {}):\n{}",
        failures.len() - usize::from(first_output.is_some()),
        cases.len(),
        report.display(),
        failures.join("\n")
    );
}
