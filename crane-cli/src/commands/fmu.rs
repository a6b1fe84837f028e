//! `crane fmu MODEL --out FILE.fmu`: a model as an FMI 2.0 FMU, model exchange and
//! co-simulation, with its C sources and a binary for this platform built by the C compiler.
//!
//! In: a model file (or the id of one in `models/`). Out: the archive, written only when
//! the model exports and the binary builds, and never over an existing file.

use crate::Error;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The long help of `crane fmu`.
pub const ABOUT: &str = "Write a model as an FMI 2.0 FMU for model exchange and \
    co-simulation (see docs/export.md): modelDescription.xml (the parameters as tunable \
    parameters with their units and docs, the inputs, q and q̇ as continuous states and \
    outputs, T, V and the generalized forces as outputs), the C sources, and a binary for \
    this platform built with the C compiler ($CC, else cc). MODEL is a model file or the id \
    of one in ./models. Refuses to overwrite an existing file; exits with 2 on a bad model \
    file (with its line and column) or a compiler that fails.";

/// Arguments of `crane fmu`.
#[derive(clap::Args)]
pub struct Args {
    /// Model file, or the id of one in ./models, e.g. overhead_crane_3d
    #[arg(value_name = "MODEL")]
    model: String,
    /// The FMU to write, e.g. overhead_crane_3d.fmu
    #[arg(long, value_name = "FILE")]
    out: PathBuf,
}

/// The platform folder of the binary, as FMI 2.0 names it.
fn platform() -> Result<&'static str, Error> {
    match (std::env::consts::OS, std::env::consts::ARCH) {
        ("linux", "x86_64") => Ok("linux64"),
        ("linux", "x86") => Ok("linux32"),
        ("macos", _) => Ok("darwin64"),
        (os, arch) => Err(Error::usage(format!(
            "no FMI 2.0 platform name for {os} on {arch}; only Linux and macOS binaries are built"
        ))),
    }
}

/// Writes the FMU; status 2 on a bad model file, a failing compiler or an existing output.
pub fn run(args: &Args) -> Result<(), Error> {
    let path = if args.model.ends_with(".toml") || args.model.contains('/') {
        PathBuf::from(&args.model)
    } else {
        Path::new("models").join(format!("{}.toml", args.model))
    };
    if args.out.exists() {
        return Err(Error::usage(format!(
            "{} exists; not overwriting it (remove it or choose another --out)",
            args.out.display()
        )));
    }
    if args.out.extension().is_none_or(|e| e != "fmu") {
        return Err(Error::usage(format!(
            "--out {}: an FMU's file name ends in .fmu",
            args.out.display()
        )));
    }
    let text = std::fs::read(&path)
        .map_err(|e| format!("{}: cannot read the model file: {e}", path.display()))?;
    let text =
        String::from_utf8(text).map_err(|_| format!("{}: not UTF-8 text", path.display()))?;
    let (id, files) = build_tools::generate::generate_fmu(&path.display().to_string(), &text)
        .map_err(|diagnostic| {
            // a diagnostic says where and what itself, as `crane simulate` prints them
            eprintln!("{diagnostic}");
            Error::reported(2)
        })?;
    let build = tempfile::tempdir().map_err(|e| format!("a temporary directory: {e}"))?;
    for (name, text) in &files {
        let file = build.path().join(name);
        if let Some(parent) = file.parent() {
            std::fs::create_dir_all(parent).map_err(|e| format!("{}: {e}", parent.display()))?;
        }
        std::fs::write(&file, text).map_err(|e| format!("{}: {e}", file.display()))?;
    }
    let binary = format!("binaries/{}/{id}.so", platform()?);
    compile(build.path(), &id, &binary)?;
    let mut entries: Vec<String> = files.into_iter().map(|(name, _)| name).collect();
    entries.push(binary);
    archive(build.path(), &entries, &args.out)?;
    crate::output::print_text(&format!("{}\n", args.out.display()))?;
    Ok(())
}

/// The shared library of the FMU from its sources, with the compiler a user's build uses.
fn compile(dir: &Path, id: &str, binary: &str) -> Result<(), Error> {
    let compiler = std::env::var("CC").unwrap_or_else(|_| "cc".to_owned());
    let out = dir.join(binary);
    if let Some(parent) = out.parent() {
        std::fs::create_dir_all(parent).map_err(|e| format!("{}: {e}", parent.display()))?;
    }
    let sources = dir.join("sources");
    let output = Command::new(&compiler)
        .args([
            "-std=c99",
            "-O2",
            "-fPIC",
            "-shared",
            "-fvisibility=hidden",
            "-o",
        ])
        .arg(&out)
        .arg(sources.join(format!("{id}.c")))
        .arg(sources.join("fmu.c"))
        .arg("-lm")
        .output()
        .map_err(|e| Error::usage(format!("{compiler}: cannot run the C compiler: {e}")))?;
    if !output.status.success() {
        return Err(Error::usage(format!(
            "{compiler} failed to build the FMU's binary:\n{}",
            String::from_utf8_lossy(&output.stderr)
        )));
    }
    Ok(())
}

/// The files `entries` of `dir` as a zip archive at `out`, created new.
fn archive(dir: &Path, entries: &[String], out: &Path) -> Result<(), Error> {
    let file = std::fs::File::create_new(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        // a fixed time, so the same model gives the same bytes
        .last_modified_time(zip::DateTime::default());
    for entry in entries {
        let bytes = std::fs::read(dir.join(entry)).map_err(|e| format!("{entry}: {e}"))?;
        zip.start_file(entry.as_str(), options)
            .and_then(|()| zip.write_all(&bytes).map_err(zip::result::ZipError::Io))
            .map_err(|e| format!("{}: {e}", out.display()))?;
    }
    zip.finish()
        .map_err(|e| format!("{}: {e}", out.display()))?;
    Ok(())
}
