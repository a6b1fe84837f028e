//! `crane simulate SCENARIO... [--out DIR] [--markdown FILE] [--html] [--gif]`: runs scenario
//! files and writes, per scenario, DIR/NAME.csv, .json and .svg (with `--html` NAME.html, the
//! crane in 3D with its plots; with `--gif` NAME.gif, its side and top views animated), and
//! optionally one markdown document of every run; progress on a terminal.
//!
//! Before anything runs, the outputs are checked not to collide: two scenarios with the same
//! name, or an output that is one of the inputs, is refused, so no run overwrites another's
//! files or a user's scenario.

use crate::Error;
use crane_sim::scenario::Scenario;
use std::path::{Component, Path, PathBuf};

/// The long help of `crane simulate`.
pub const ABOUT: &str = "Run scenario files (see docs/scenarios.md): integrate each model \
    under its scenario's law and write DIR/NAME.csv (t, q, q̇, u on the output grid), \
    DIR/NAME.json (how the run ended, final state, peaks, settling times, energies and each \
    of the paper's claims with our value) and DIR/NAME.svg (the coordinates, swing angles \
    and inputs against time). A progress bar goes to stderr on a terminal. A run that ends \
    early (a coordinate leaving its domain, M not positive definite, the integrator's work \
    limit reached) still writes what it computed, and the command then exits with status 1. \
    Two scenarios with the same name, or an output file that is one of the inputs, are \
    refused before anything runs (status 2).";

/// Arguments of `crane simulate`.
#[derive(clap::Args)]
pub struct Args {
    /// Scenario files, e.g. scenarios/overhead_crane_3d_laus_fig4.toml
    #[arg(value_name = "SCENARIO", required = true)]
    scenarios: Vec<PathBuf>,
    /// Directory for the CSV, JSON and SVG files
    #[arg(long, value_name = "DIR", default_value = "target/simulations")]
    out: PathBuf,
    /// Also write one markdown document with a section per scenario: its plot and its claims
    #[arg(long, value_name = "FILE")]
    markdown: Option<PathBuf>,
    /// Also write DIR/NAME.html: the crane in 3D, played back with the plots and claims, in one
    /// page that opens from disk with no network
    #[arg(long)]
    html: bool,
    /// Also write DIR/NAME.gif: the same scene from the side and from above, animated
    #[arg(long)]
    gif: bool,
}

/// Runs every scenario; status 1 when one ended early, 2 on a bad scenario or output.
pub fn run(args: &Args) -> Result<(), Error> {
    let scenarios = args
        .scenarios
        .iter()
        .map(|path| crane_sim::scenario::read_scenario(path).map(|s| (path.as_path(), s)))
        .collect::<Result<Vec<_>, String>>()
        .map_err(reported)?;
    check_outputs(args, &scenarios)?;
    let image_dir = match &args.markdown {
        Some(file) => relative_image_dir(file, &args.out)?,
        None => String::new(),
    };
    let mut sections = Vec::new();
    let mut ended_early = false;
    for (_, scenario) in &scenarios {
        let (section, completed) = run_one(scenario, args, &image_dir)?;
        sections.push(section);
        ended_early |= !completed;
    }
    if let Some(file) = &args.markdown {
        let text = crane_sim::report::markdown_document(&sections);
        std::fs::write(file, text).map_err(|e| format!("{}: {e}", file.display()))?;
        crate::output::print_text(&format!("{}\n", file.display()))?;
    }
    if ended_early {
        return Err(Error::reported(1));
    }
    Ok(())
}

/// A message that already carries its own `file:line:col: error:` prefix.
fn reported(message: String) -> Error {
    eprintln!("{message}");
    Error::reported(2)
}

/// Refuses runs whose outputs would overwrite each other or an input.
fn check_outputs(args: &Args, scenarios: &[(&Path, Scenario)]) -> Result<(), Error> {
    for (i, (path, scenario)) in scenarios.iter().enumerate() {
        if let Some((other, _)) = scenarios[..i].iter().find(|(_, s)| s.name == scenario.name) {
            return Err(Error::usage(format!(
                "{} and {} are both named `{}`: their outputs would overwrite each other in {}; run them with different --out",
                other.display(),
                path.display(),
                scenario.name,
                args.out.display()
            )));
        }
    }
    let inputs: Vec<PathBuf> = scenarios
        .iter()
        .filter_map(|(path, _)| std::fs::canonicalize(path).ok())
        .collect();
    let mut outputs: Vec<PathBuf> = scenarios
        .iter()
        .flat_map(|(_, s)| {
            ["csv", "json", "svg", "html", "gif"].map(|e| args.out.join(format!("{}.{e}", s.name)))
        })
        .collect();
    outputs.extend(args.markdown.iter().cloned());
    for output in outputs {
        if let Some(input) = inputs.iter().find(|i| same_file(i, &output)) {
            return Err(Error::usage(format!(
                "{} is an input scenario; writing the output there would overwrite it",
                input.display()
            )));
        }
    }
    Ok(())
}

/// Whether `output` (which may not exist yet) names the existing file `input`.
fn same_file(input: &Path, output: &Path) -> bool {
    std::fs::canonicalize(output).is_ok_and(|o| o == input)
}

/// The output directory as the markdown document at `file` links to it: relative to the
/// document's folder, with `/` separators, and empty for the same folder.
fn relative_image_dir(file: &Path, out: &Path) -> Result<String, Error> {
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let folder = file
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let absolute = |p: &Path| std::fs::canonicalize(p).map_err(|e| format!("{}: {e}", p.display()));
    let (from, to) = (absolute(folder)?, absolute(out)?);
    Ok(relative_path(&from, &to))
}

/// `to` relative to the directory `from`, both absolute and canonical.
fn relative_path(from: &Path, to: &Path) -> String {
    let from: Vec<Component> = from.components().collect();
    let to: Vec<Component> = to.components().collect();
    let common = from.iter().zip(&to).take_while(|(a, b)| a == b).count();
    let mut parts: Vec<String> = vec!["..".to_owned(); from.len() - common];
    parts.extend(
        to[common..]
            .iter()
            .map(|c| c.as_os_str().to_string_lossy().into_owned()),
    );
    parts.join("/")
}

/// Runs one scenario and writes its files into `args.out`; its markdown section (its image in
/// `image_dir`, relative to the document) and whether it completed.
fn run_one(scenario: &Scenario, args: &Args, image_dir: &str) -> Result<(String, bool), Error> {
    let out = args.out.as_path();
    let mut controller = scenario
        .law()
        .map_err(|why| format!("{}: {why}", scenario.path))?;
    let duration = scenario.setup.duration;
    let bar = crate::output::progress_bar(
        1000,
        "{prefix} [{bar:30}] {msg} ({elapsed} elapsed, {eta} left)",
        &scenario.name,
    );
    let mut progress = |t: f64| {
        bar.set_position((1000.0 * t / duration).clamp(0.0, 1000.0) as u64);
        bar.set_message(format!("t = {t:.2} of {duration} s"));
    };
    let trajectory = crane_sim::simulate::simulate(
        scenario.model.id(),
        &scenario.setup,
        controller.as_mut(),
        &mut progress,
    )
    .ok_or_else(|| format!("no model `{}`", scenario.model.id()))?;
    bar.finish_and_clear();
    let summary = crane_sim::metrics::summary(scenario, &trajectory);
    for file in crane_sim::report::write_all(out, scenario, &trajectory, &summary)? {
        crate::output::print_text(&format!("{}\n", file.display()))?;
    }
    if args.html {
        let outcome = crane_sim::view::Outcome::of(&summary);
        let page = crane_sim::view::page(scenario, &trajectory, &outcome)
            .map_err(|why| format!("{}: {why}", scenario.path))?;
        let file = out.join(format!("{}.html", scenario.name));
        std::fs::write(&file, page).map_err(|e| format!("{}: {e}", file.display()))?;
        crate::output::print_text(&format!("{}\n", file.display()))?;
    }
    if args.gif {
        let file = out.join(format!("{}.gif", scenario.name));
        crane_sim::view::animation::write_gif(scenario, &trajectory, &file)
            .map_err(|why| format!("{}: {why}", scenario.path))?;
        crate::output::print_text(&format!("{}\n", file.display()))?;
    }
    if let Err(error) = &trajectory.ending {
        eprintln!("error: {}: the run ended early {error}", scenario.path);
    }
    let image = if image_dir.is_empty() {
        format!("{}.svg", scenario.name)
    } else {
        format!("{image_dir}/{}.svg", scenario.name)
    };
    let section = crane_sim::report::markdown_section(scenario, &trajectory, &image);
    Ok((section, trajectory.ending.is_ok()))
}

#[cfg(test)]
mod tests {
    use super::relative_path;
    use std::path::Path;

    #[test]
    fn images_are_linked_relative_to_the_document() {
        assert_eq!(
            relative_path(Path::new("/a/docs"), Path::new("/a/docs/sim")),
            "sim"
        );
        assert_eq!(
            relative_path(Path::new("/a/docs"), Path::new("/a/docs")),
            ""
        );
        assert_eq!(
            relative_path(Path::new("/a/docs"), Path::new("/a/out")),
            "../out"
        );
        assert_eq!(relative_path(Path::new("/"), Path::new("/x/y")), "x/y");
    }
}
