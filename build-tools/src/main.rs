//! `build-tools generate` writes every model's Rust; `build-tools check` fails when a
//! checked-in file is stale.

use build_tools::generate::{Mode, update};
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
    let mode = match args
        .iter()
        .map(String::as_str)
        .collect::<Vec<_>>()
        .as_slice()
    {
        ["generate"] => Mode::Write,
        ["check"] => Mode::Check,
        ["--help" | "-h" | "help"] => {
            println!("{USAGE}");
            return ExitCode::SUCCESS;
        }
        _ => {
            eprintln!("{USAGE}");
            return ExitCode::from(2);
        }
    };
    let root = workspace_root();
    let out = root.join(build_tools::generate::GENERATED_DIR);
    match update(&root.join("models"), &out, mode) {
        Ok(log) => {
            print!("{log}");
            ExitCode::SUCCESS
        }
        Err(report) => {
            eprintln!("{report}");
            ExitCode::FAILURE
        }
    }
}
