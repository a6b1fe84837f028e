//! `crane view RUN.json... [--out DIR]`: the page of a run already on disk, from the summary
//! `crane simulate` wrote and the CSV beside it, as `crane simulate --html` would have written
//! it; the scenario is read again from the file the summary names.

use crate::Error;
use std::path::{Path, PathBuf};

/// What `crane view --help` says at length.
pub const ABOUT: &str = "Write the page of a run already on disk (NAME.html, the crane in 3D with \
its plots and claims), from the NAME.json that crane simulate wrote and the NAME.csv beside it. \
The scenario file the summary names is read again, from where the run was made.";

#[derive(clap::Args)]
pub struct Args {
    /// Run summaries written by crane simulate, e.g. target/simulations/overhead_crane_3d_laus_fig4.json
    #[arg(value_name = "RUN.json", required = true)]
    runs: Vec<PathBuf>,
    /// Where to write NAME.html [default: beside each summary]
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
}

/// Writes one page per run; status 2 on a run that cannot be read.
pub fn run(args: &Args) -> Result<(), Error> {
    for summary in &args.runs {
        let file = page_path(summary, args.out.as_deref())?;
        let recorded = crane_sim::view::recorded::read_run(summary)?;
        let page =
            crane_sim::view::page(&recorded.scenario, &recorded.trajectory, &recorded.outcome)
                .map_err(|why| format!("{}: {why}", summary.display()))?;
        if let Some(dir) = &args.out {
            std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        }
        std::fs::write(&file, page).map_err(|e| format!("{}: {e}", file.display()))?;
        crate::output::print_text(&format!("{}\n", file.display()))?;
    }
    Ok(())
}

/// `NAME.html` in `out`, or beside the summary; refused where it would be the summary itself.
fn page_path(summary: &Path, out: Option<&Path>) -> Result<PathBuf, Error> {
    if summary.extension().and_then(|e| e.to_str()) != Some("json") {
        return Err(Error::usage(format!(
            "{}: crane view reads the NAME.json summary of a run (crane simulate writes it beside NAME.csv)",
            summary.display()
        )));
    }
    let name = summary.file_stem().unwrap_or_default();
    let folder = out.map_or_else(
        || summary.parent().unwrap_or(Path::new("")).to_path_buf(),
        Path::to_path_buf,
    );
    Ok(folder.join(name).with_extension("html"))
}
