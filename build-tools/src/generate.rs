//! The whole pipeline for one model file, and for a directory of them.
//!
//! In: model files. Out: the generated Rust files (text), or diagnostics. Each stage is a
//! function from its input to its output, and this module only chains them;
//! [`update`] writes or checks the generated directory, in one function with a [`Mode`].

use crate::derive::{Derived, applied_span, check_at_sample_states, derive};
use crate::diagnostic::{Diagnostic, Span};
use crate::emit::{emit_model, emit_registry, model_tokens};
use crate::expand::expand;
use crate::functions::Energy;
use crate::parse::{ModelFile, parse_model};
use crate::simplify::{LoweringError, OpCounts, Programs, has_constant_out_of_range, simplify};
use std::path::{Path, PathBuf};

/// One model's generated module and what it took.
pub struct Generated {
    /// The parsed model.
    pub model: ModelFile,
    /// Rust source of `crane-models/src/generated/<id>.rs`.
    pub source: String,
    /// Operations of M + C + G together.
    pub mcg_ops: OpCounts,
    /// Operations of every generated function, by name, in the order of the table.
    pub function_ops: Vec<(&'static str, OpCounts)>,
    /// Units of work the derivation and simplification took (see [`crate::symbolic::MAX_WORK`]).
    pub work: u64,
}

/// Runs parse → expand → derive → simplify on one model file, then checks the derived
/// quantities at sample states: the parsed model and one program per generated function,
/// ready to emit.
pub(crate) fn derive_programs(path: &str, text: &str) -> Result<(ModelFile, Programs), Diagnostic> {
    let text = text.replace("\r\n", "\n");
    let mut model = parse_model(path, &text)?;
    let expanded = expand(&model)?;
    if !model.visual.given {
        model.visual = model.visual.keeping(&expanded.visual_kept);
    }
    let mut derived = derive(&model, expanded)?;
    let programs = simplify(&derived).map_err(|e| lowering_error(&model, &mut derived, &e))?;
    check_at_sample_states(&model, &mut derived)?;
    Ok((model, programs))
}

fn lowering_error(model: &ModelFile, derived: &mut Derived, e: &LoweringError) -> Diagnostic {
    let span = match e.quantity.energy() {
        Energy::Kinetic => model.kinetic.span,
        Energy::Potential => model.potential.span,
        Energy::Applied => applied_source(model, derived).unwrap_or_else(|| applied_span(model)),
        Energy::Visual => visual_source(model, derived).unwrap_or(model.kinetic.span),
    };
    model.error(span, e.to_string())
}

/// The first point of the view whose position holds a constant beyond `f64`.
fn visual_source(model: &ModelFile, derived: &Derived) -> Option<Span> {
    let column = (0..derived.visual_points()).find(|&k| {
        (0..3).any(|axis| {
            has_constant_out_of_range(&derived.algebra, &derived.visual_positions[axis][k])
        })
    })?;
    Some(model.visual.points[column].position.span)
}

/// The first of D and the forces (in file order) that holds a constant beyond `f64`, in
/// itself or in one of its derivatives by q, q̇ or u.
fn applied_source(model: &ModelFile, derived: &mut Derived) -> Option<Span> {
    let alg = &mut derived.algebra;
    let by: Vec<_> = derived
        .coordinate_symbols
        .iter()
        .chain(&derived.velocity_symbols)
        .chain(&derived.input_symbols)
        .copied()
        .collect();
    let mut out_of_range = |p: &crate::symbolic::Poly| {
        has_constant_out_of_range(alg, p)
            || by.iter().any(|&s| {
                alg.diff(p, s)
                    .is_ok_and(|dp| has_constant_out_of_range(alg, &dp))
            })
    };
    if let Some(d) = &model.dissipation
        && out_of_range(&derived.dissipation)
    {
        return Some(d.span);
    }
    model
        .forces
        .iter()
        .zip(&derived.applied_forces)
        .find(|(_, q)| q.iter().any(&mut out_of_range))
        .map(|(f, _)| f.value().span)
}

/// Runs parse → expand → derive → simplify → emit on one model file.
pub fn generate_model(path: &str, text: &str) -> Result<Generated, Diagnostic> {
    let (model, programs) = derive_programs(path, text)?;
    let mcg_ops = programs
        .get("mass_coriolis_gravity")
        .map(|p| p.op_counts())
        .unwrap_or_default();
    let work = programs.work();
    let function_ops = programs
        .iter()
        .map(|(f, p)| (f.name, p.op_counts()))
        .collect();
    let source = emit_model(&model, &programs).map_err(|e| {
        model.error(
            Span::default(),
            format!("internal error: the generated code does not parse ({e})"),
        )
    })?;
    Ok(Generated {
        model,
        source,
        mcg_ops,
        function_ops,
        work,
    })
}

/// Runs parse → expand → derive → simplify → emit on one model file, printing C: the
/// header and source, each as (file name, text).
pub fn generate_c(path: &str, text: &str) -> Result<[(String, String); 2], Diagnostic> {
    let (model, programs) = derive_programs(path, text)?;
    let (header, source) = crate::emit::c::emit_c(&model, &programs);
    Ok([
        (format!("{}.h", model.id), header),
        (format!("{}.c", model.id), source),
    ])
}

/// [`generate_c`] and the CasADi external functions over it, `<id>_casadi.c`.
pub fn generate_casadi(path: &str, text: &str) -> Result<[(String, String); 3], Diagnostic> {
    let (model, programs) = derive_programs(path, text)?;
    let (header, source) = crate::emit::c::emit_c(&model, &programs);
    let header_name = format!("{}.h", model.id);
    let external = crate::emit::casadi::emit_casadi(&model, &header_name);
    Ok([
        (header_name, header),
        (format!("{}.c", model.id), source),
        (format!("{}_casadi.c", model.id), external),
    ])
}

/// The files of an FMI 2.0 FMU of the model (description and C sources), by their paths in
/// the archive, and the model id (the FMU's model identifier).
pub fn generate_fmu(path: &str, text: &str) -> Result<(String, Vec<(String, String)>), Diagnostic> {
    let (model, programs) = derive_programs(path, text)?;
    let (header, source) = crate::emit::c::emit_c(&model, &programs);
    let files = crate::emit::fmu::emit_fmu(&model, &header, &source);
    Ok((model.id.clone(), files))
}

/// What `crane_derive::model!` expands to: `pub mod <id> { <the generated file> }`.
pub fn model_module(path: &str, text: &str) -> Result<proc_macro2::TokenStream, Diagnostic> {
    let (model, programs) = derive_programs(path, text)?;
    let id = quote::format_ident!("{}", model.id);
    let body = model_tokens(&model, &programs);
    Ok(quote::quote! { pub mod #id { #body } })
}

/// Where generated files live, relative to the workspace, as reports name them.
pub const GENERATED_DIR: &str = "crane-models/src/generated";

/// How reports show the generated file `name`.
fn shown(name: &str) -> String {
    format!("{GENERATED_DIR}/{name}")
}

/// Model files in `dir`, sorted by name.
pub fn model_files(dir: &Path) -> std::io::Result<Vec<PathBuf>> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    Ok(files)
}

/// Every generated file for the models in `models_dir`: (file name, contents), the
/// registry `mod.rs` last. `display_prefix` is how the models directory is shown.
pub fn generate_all(
    models_dir: &Path,
    display_prefix: &str,
) -> Result<Vec<(String, String)>, Vec<String>> {
    let files =
        model_files(models_dir).map_err(|e| vec![format!("{}: {e}", models_dir.display())])?;
    let mut outputs = Vec::new();
    let mut registry = Vec::new();
    let mut errors = Vec::new();
    for file in files {
        let name = file
            .file_name()
            .and_then(|n| n.to_str())
            .unwrap_or_default()
            .to_owned();
        let shown = format!("{display_prefix}/{name}");
        if !std::fs::metadata(&file).is_ok_and(|m| m.is_file()) {
            errors.push(format!(
                "{shown}: not a regular file (a model file must be a plain file, not a FIFO, device or directory)"
            ));
            continue;
        }
        let bytes = match std::fs::read(&file) {
            Ok(b) => b,
            Err(e) => {
                errors.push(format!("{shown}: cannot read: {e}"));
                continue;
            }
        };
        let Ok(text) = String::from_utf8(bytes) else {
            errors.push(format!("{shown}: not UTF-8 text"));
            continue;
        };
        match generate_model(&shown, &text) {
            Ok(g) => {
                registry.push((
                    g.model.id.clone(),
                    g.model.name.clone(),
                    g.model.coordinates.len(),
                ));
                outputs.push((format!("{}.rs", g.model.id), g.source));
            }
            Err(d) => errors.push(d.to_string()),
        }
    }
    if !errors.is_empty() {
        return Err(errors);
    }
    let mut names: Vec<&str> = registry.iter().map(|r| r.1.as_str()).collect();
    names.sort();
    if let Some(w) = names.windows(2).find(|w| w[0] == w[1]) {
        return Err(vec![format!(
            "two models are named `{}`; model names must be unique",
            w[0]
        )]);
    }
    let registry = emit_registry(&registry).map_err(|e| vec![format!("internal error: {e}")])?;
    outputs.push(("mod.rs".to_owned(), registry));
    Ok(outputs)
}

/// Differences between the files in `out` and `expected`, as unified diffs; empty when
/// everything is fresh. Files in `out` that no model produces are reported too.
pub fn staleness_report(out: &Path, expected: &[(String, String)]) -> String {
    let mut report = String::new();
    for (name, text) in expected {
        let shown = shown(name);
        match std::fs::read_to_string(out.join(name)).map(|t| t.replace("\r\n", "\n")) {
            Ok(actual) if actual == *text => {}
            Ok(actual) => {
                let diff = similar::TextDiff::from_lines(&actual, text);
                report.push_str(
                    &diff
                        .unified_diff()
                        .context_radius(3)
                        .header(
                            &format!("{shown} (checked in)"),
                            &format!("{shown} (generated)"),
                        )
                        .to_string(),
                );
            }
            Err(_) => report.push_str(&format!("{shown}: missing\n")),
        }
    }
    for n in orphan_files(out, expected) {
        report.push_str(&format!("{}: no model produces this file\n", shown(&n)));
    }
    report
}

/// `.rs` files in `out` that no model produces (a model was removed or renamed).
pub(crate) fn orphan_files(out: &Path, expected: &[(String, String)]) -> Vec<String> {
    let mut orphans: Vec<String> = std::fs::read_dir(out)
        .into_iter()
        .flatten()
        .filter_map(|e| e.ok())
        .filter_map(|e| e.file_name().into_string().ok())
        .filter(|n| n.ends_with(".rs") && !expected.iter().any(|(f, _)| f == n))
        .collect();
    orphans.sort();
    orphans
}

/// What [`update`] does with the generated directory.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// Write every file that differs and remove orphans.
    Write,
    /// Change nothing; report what differs.
    Check,
}

/// Generates every model in `models_dir` and writes (or checks) `out_dir`. Returns the
/// lines to print: what was written, or the staleness report; `Err` carries diagnostics,
/// I/O errors or, in [`Mode::Check`], the report of a stale directory.
pub fn update(models_dir: &Path, out_dir: &Path, mode: Mode) -> Result<String, String> {
    let files = generate_all(models_dir, "models").map_err(|errors| errors.join("\n\n"))?;
    if mode == Mode::Check {
        let report = staleness_report(out_dir, &files);
        return if report.is_empty() {
            Ok(format!("{} generated files are fresh\n", files.len()))
        } else {
            Err(format!(
                "{report}generated code is stale: run `{}`",
                crate::emit::GENERATE_COMMAND
            ))
        };
    }
    std::fs::create_dir_all(out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let mut log = String::new();
    for stale in orphan_files(out_dir, &files) {
        std::fs::remove_file(out_dir.join(&stale)).map_err(|e| format!("{stale}: {e}"))?;
        log.push_str(&format!("removed {}\n", shown(&stale)));
    }
    for (name, text) in &files {
        let path = out_dir.join(name);
        if std::fs::read_to_string(&path).ok().as_deref() == Some(text) {
            continue;
        }
        std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
        log.push_str(&format!("wrote {}\n", shown(name)));
    }
    log.push_str(&format!("{} models up to date\n", files.len() - 1));
    Ok(log)
}

/// Writes each of `models` (a model file's path, or the id of a file in `models_dir`) as
/// C into `out`, creating it; with `casadi`, also its CasADi external functions. Returns the lines to print; `Err` carries a diagnostic with
/// file, line and column, an I/O error, or the refusal to overwrite a file this exporter
/// did not write. Nothing is written unless every model exports.
pub fn export_c(
    models_dir: &Path,
    models: &[&str],
    out: &Path,
    casadi: bool,
) -> Result<String, String> {
    let mut files = Vec::new();
    for model in models {
        let path = if model.ends_with(".toml") || model.contains('/') {
            PathBuf::from(model)
        } else {
            models_dir.join(format!("{model}.toml"))
        };
        let shown = path.display().to_string();
        if !std::fs::metadata(&path).is_ok_and(|m| m.is_file()) {
            return Err(format!(
                "{shown}: no such model file (give a model file or the id of one in {})",
                models_dir.display()
            ));
        }
        let text = std::fs::read(&path)
            .map_err(|e| format!("{shown}: cannot read: {e}"))
            .and_then(|b| String::from_utf8(b).map_err(|_| format!("{shown}: not UTF-8 text")))?;
        if casadi {
            files.extend(generate_casadi(&shown, &text).map_err(|d| d.to_string())?);
        } else {
            files.extend(generate_c(&shown, &text).map_err(|d| d.to_string())?);
        }
    }
    let mut names: Vec<&str> = files.iter().map(|(n, _)| n.as_str()).collect();
    names.sort();
    if let Some(w) = names.windows(2).find(|w| w[0] == w[1]) {
        return Err(format!("two models would both write {}", w[0]));
    }
    for (name, _) in &files {
        let path = out.join(name);
        if let Ok(existing) = std::fs::read_to_string(&path)
            && !existing.starts_with(crate::emit::c::GENERATED_MARK)
        {
            return Err(format!(
                "{}: exists and was not written by this exporter; not overwriting it",
                path.display()
            ));
        }
        if path.exists() && !path.is_file() {
            return Err(format!("{}: exists and is not a file", path.display()));
        }
    }
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut log = String::new();
    for (name, text) in &files {
        let path = out.join(name);
        std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
        log.push_str(&format!("wrote {}\n", path.display()));
    }
    Ok(log)
}
