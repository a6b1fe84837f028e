//! `build-tools generate` writes every model's Rust; `build-tools check` fails when a
//! checked-in file is stale; `build-tools export c MODEL... --out DIR` writes models as C,
//! `export casadi` as C with CasADi external functions.

use build_tools::generate::{Mode, export_c, update};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_default()
}

const USAGE: &str = "usage: build-tools <generate|check|export (c|casadi) MODEL... --out DIR>\n\
  generate                  write every model in models/ to crane-models/src/generated/\n\
  check                     exit non-zero with a diff when a generated file is stale\n\
  export c MODEL... --out DIR\n\
                            write each model (a model file, or the id of one in models/)\n\
                            as C99, <id>.h and <id>.c, into DIR\n\
  export casadi MODEL... --out DIR\n\
                            the same and <id>_casadi.c, its CasADi external functions";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let root = workspace_root();
    let mode = match args.as_slice() {
        ["generate"] => Mode::Write,
        ["check"] => Mode::Check,
        ["export", "c", rest @ ..] => return export(&root, rest, false),
        ["export", "casadi", rest @ ..] => return export(&root, rest, true),
        ["--help" | "-h" | "help"] => {
            println!("{USAGE}");
            return ExitCode::SUCCESS;
        }
        _ => {
            eprintln!("{USAGE}");
            return ExitCode::from(2);
        }
    };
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

/// `export c MODEL... --out DIR`, and with `casadi` `export casadi ...`.
fn export(root: &Path, args: &[&str], casadi: bool) -> ExitCode {
    let mut models = Vec::new();
    let mut out = None;
    let mut rest = args.iter();
    while let Some(&arg) = rest.next() {
        match arg {
            "--out" => match rest.next() {
                Some(dir) if out.is_none() => out = Some(PathBuf::from(dir)),
                Some(_) => return usage_error("--out is given twice"),
                None => return usage_error("--out needs a directory"),
            },
            flag if flag.starts_with("--") => {
                return usage_error(&format!("unknown flag `{flag}`"));
            }
            model => models.push(model),
        }
    }
    let Some(out) = out else {
        return usage_error("export needs --out DIR");
    };
    if models.is_empty() {
        return usage_error("export needs at least one MODEL");
    }
    match export_c(&root.join("models"), &models, &out, casadi) {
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

fn usage_error(why: &str) -> ExitCode {
    eprintln!("error: {why}\n\n{USAGE}");
    ExitCode::from(2)
}
