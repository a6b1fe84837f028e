//! The whole pipeline for one model file, and for a directory of them.
//!
//! In: model files. Out: the generated Rust files (text), or diagnostics. Writing and
//! comparing files is the CLI's job; everything here is pure.

use crate::derive::{Derived, derive};
use crate::diagnostic::Diagnostic;
use crate::emit::{Programs, emit_model, emit_registry};
use crate::expand::expand;
use crate::parse::{ModelFile, parse_model};
use crate::simplify::{Lowering, OpCounts};
use crate::symbolic::Algebra;
use std::path::{Path, PathBuf};

/// One model's generated module and what it took.
pub struct Generated {
    /// The parsed model.
    pub model: ModelFile,
    /// Rust source of `crane-models/src/generated/<id>.rs`.
    pub source: String,
    /// Operations of M + C + G together.
    pub mcg_ops: OpCounts,
}

/// Runs parse → expand → derive → simplify on one model file: the parsed model and one
/// program per generated function, ready to emit.
pub fn derive_programs(path: &str, text: &str) -> Result<(ModelFile, Programs), Diagnostic> {
    let model = parse_model(path, text)?;
    let mut expanded = expand(&model)?;
    let derived = derive(&mut expanded)
        .map_err(|e| model.error(model.kinetic.span, format!("the derivation stopped: {e}")))?;
    let programs = lower(
        &expanded.algebra,
        &derived,
        &expanded.velocity_atoms,
        &expanded.derived_values,
    );
    Ok((model, programs))
}

/// Runs parse → expand → derive → simplify → emit on one model file.
pub fn generate_model(path: &str, text: &str) -> Result<Generated, Diagnostic> {
    let (model, programs) = derive_programs(path, text)?;
    let mcg_ops = programs.mass_coriolis_gravity.op_counts();
    let source = emit_model(&model, &programs);
    Ok(Generated {
        model,
        source,
        mcg_ops,
    })
}

/// What `crane_derive::model!` expands to: `pub mod <id> { <the generated file> }`.
pub fn model_module(path: &str, text: &str) -> Result<proc_macro2::TokenStream, Diagnostic> {
    let (model, programs) = derive_programs(path, text)?;
    let id = quote::format_ident!("{}", model.id);
    let body = crate::emit::model_tokens(&model, &programs);
    Ok(quote::quote! { pub mod #id { #body } })
}

/// One program per generated function.
pub fn lower(
    alg: &Algebra,
    d: &Derived,
    velocities: &[crate::symbolic::AtomId],
    derived_parameters: &[crate::symbolic::Poly],
) -> Programs {
    let n = d.gravity_vector.len();
    let matrix = |m: &[Vec<crate::symbolic::Poly>], upper_only: bool| {
        let mut l = Lowering::new(alg);
        for (i, row) in m.iter().enumerate() {
            for (j, entry) in row.iter().enumerate() {
                if !upper_only || j >= i {
                    l.output(i, j, entry);
                }
            }
        }
        l.finish()
    };
    let vector = |v: &[crate::symbolic::Poly]| {
        let mut l = Lowering::new(alg);
        for (i, e) in v.iter().enumerate() {
            l.output(i, 0, e);
        }
        l.finish()
    };
    let scalar = |p: &crate::symbolic::Poly| {
        let mut l = Lowering::new(alg);
        l.output(0, 0, p);
        l.finish()
    };
    debug_assert_eq!(d.mass_matrix.len(), n);
    // C two ways: from its expanded entries, or from the distinct Christoffel symbols
    // combined with q̇; the cheaper program is kept.
    let one_pass = |by_christoffel: bool| {
        let mut l = Lowering::new(alg);
        for (i, row) in d.mass_matrix.iter().enumerate() {
            for (j, entry) in row.iter().enumerate().skip(i) {
                l.block_output(0, i, j, entry);
            }
        }
        if by_christoffel {
            l.christoffel_outputs(1, &d.christoffel, velocities);
        } else {
            for (i, row) in d.coriolis_matrix.iter().enumerate() {
                for (j, entry) in row.iter().enumerate() {
                    l.block_output(1, i, j, entry);
                }
            }
        }
        for (i, entry) in d.gravity_vector.iter().enumerate() {
            l.block_output(2, i, 0, entry);
        }
        l.finish()
    };
    let expanded = one_pass(false);
    let by_christoffel = one_pass(true);
    let mass_coriolis_gravity = if by_christoffel.op_counts().total() < expanded.op_counts().total()
    {
        by_christoffel
    } else {
        expanded
    };
    Programs {
        mass_coriolis_gravity,
        mass_matrix: matrix(&d.mass_matrix, true),
        coriolis_matrix: matrix(&d.coriolis_matrix, false),
        gravity_vector: vector(&d.gravity_vector),
        mass_matrix_dot: matrix(&d.mass_matrix_dot, true),
        gravity_jacobian: matrix(&d.gravity_jacobian, true),
        kinetic_energy: scalar(&d.kinetic_energy),
        potential_energy: scalar(&d.potential_energy),
        derived_parameters: derived_parameters.iter().map(scalar).collect(),
    }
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
    outputs.push(("mod.rs".to_owned(), emit_registry(&registry)));
    Ok(outputs)
}

/// Differences between the files in `out` and `expected`, as unified diffs; empty when
/// everything is fresh. Files in `out` that no model produces are reported too.
pub fn staleness_report(out: &Path, expected: &[(String, String)]) -> String {
    let mut report = String::new();
    for (name, text) in expected {
        let shown = format!("crane-models/src/generated/{name}");
        match std::fs::read_to_string(out.join(name)) {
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
        report.push_str(&format!(
            "crane-models/src/generated/{n}: no model produces this file\n"
        ));
    }
    report
}

/// `.rs` files in `out` that no model produces (a model was removed or renamed).
pub fn orphan_files(out: &Path, expected: &[(String, String)]) -> Vec<String> {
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
