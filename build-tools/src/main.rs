//! `build-tools generate` writes every model's Rust; `build-tools check` fails when a
//! checked-in file is stale.

use build_tools::generate_all;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_default()
}

const USAGE: &str = "usage: build-tools <generate|check>\n\
  generate  write every model in models/ to crane-models/src/generated/\n\
  check     exit non-zero with a diff when a generated file is stale";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let root = workspace_root();
    let models = root.join("models");
    let out = root.join("crane-models/src/generated");
    match args
        .iter()
        .map(String::as_str)
        .collect::<Vec<_>>()
        .as_slice()
    {
        ["generate"] => generate(&models, &out),
        ["check"] => check(&models, &out),
        _ => {
            eprintln!("{USAGE}");
            ExitCode::from(2)
        }
    }
}

fn expected(models: &Path) -> Result<Vec<(String, String)>, ExitCode> {
    generate_all(models, "models").map_err(|errors| {
        for e in errors {
            eprintln!("{e}\n");
        }
        ExitCode::FAILURE
    })
}

fn generate(models: &Path, out: &Path) -> ExitCode {
    let files = match expected(models) {
        Ok(f) => f,
        Err(code) => return code,
    };
    if let Err(e) = std::fs::create_dir_all(out) {
        eprintln!("{}: {e}", out.display());
        return ExitCode::FAILURE;
    }
    for stale in build_tools::generate::orphan_files(out, &files) {
        if let Err(e) = std::fs::remove_file(out.join(&stale)) {
            eprintln!("{stale}: {e}");
            return ExitCode::FAILURE;
        }
        println!("removed {stale}");
    }
    for (name, text) in &files {
        let path = out.join(name);
        if std::fs::read_to_string(&path).ok().as_deref() == Some(text) {
            continue;
        }
        if let Err(e) = std::fs::write(&path, text) {
            eprintln!("{}: {e}", path.display());
            return ExitCode::FAILURE;
        }
        println!("wrote crane-models/src/generated/{name}");
    }
    println!("{} models up to date", files.len() - 1);
    ExitCode::SUCCESS
}

fn check(models: &Path, out: &Path) -> ExitCode {
    let files = match expected(models) {
        Ok(f) => f,
        Err(code) => return code,
    };
    let report = build_tools::generate::staleness_report(out, &files);
    if report.is_empty() {
        println!("{} generated files are fresh", files.len());
        ExitCode::SUCCESS
    } else {
        eprint!("{report}");
        eprintln!(
            "generated code is stale: run `{}`",
            build_tools::emit::GENERATE_COMMAND
        );
        ExitCode::FAILURE
    }
}
