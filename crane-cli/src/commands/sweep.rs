//! `crane sweep SWEEP... [--out DIR] [--shard i/n] [--jobs N] [--markdown FILE]`: runs sweep
//! files on all cores and writes, per sweep, DIR/NAME.csv and DIR/NAME.parquet (one row per
//! run: the values it took and what it gave) and DIR/NAME.json (the sweep, and every column
//! with its meaning and statistics); a progress bar on a terminal.
//!
//! With `--shard i/n` only the i-th of n contiguous parts runs, into NAME.part-i-of-n.*: the
//! parts of a cluster job concatenate, in order, to the whole sweep's table.

use crate::Error;
use crane_sim::sweep::plan::{self, Shard};
use crane_sim::sweep::read::Sweep;
use crane_sim::sweep::report;
use std::path::{Path, PathBuf};

/// The long help of `crane sweep`.
pub const ABOUT: &str = "Run sweep files (see docs/sweeps.md): many runs of one scenario or \
    optimal-control problem, each with values taken from a grid or drawn (seeded) at paths of \
    that file, on all cores. Writes DIR/NAME.csv and DIR/NAME.parquet, one row per run (its \
    index, the values it took, whether it completed and why not, final values, peaks, \
    settling times, each claim's value and verdict), and DIR/NAME.json (the sweep, each \
    column's meaning and statistics). A run that ends early or that its values make invalid \
    is a row saying why, not a failure of the sweep. --shard i/n runs the i-th of n \
    contiguous parts into NAME.part-i-of-n.*, so a scheduler (Slurm, GNU parallel) can fan a \
    sweep out; the parts' rows in order are the whole sweep's. A bad sweep file exits with 2 \
    before anything runs.";

/// Arguments of `crane sweep`.
#[derive(clap::Args)]
pub struct Args {
    /// Sweep files, e.g. sweeps/knuckle_boom_crane_payload_uncertainty.toml
    #[arg(value_name = "SWEEP", required = true)]
    sweeps: Vec<PathBuf>,
    /// Directory for the CSV, Parquet and JSON files
    #[arg(long, value_name = "DIR", default_value = "target/sweeps")]
    out: PathBuf,
    /// Run only the i-th of n contiguous parts (1 ≤ i ≤ n), e.g. 3/8
    #[arg(long, value_name = "i/n", value_parser = Shard::parse)]
    shard: Option<Shard>,
    /// Worker threads [default: one per core]
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u16).range(1..))]
    jobs: Option<u16>,
    /// Also write one markdown document with a section per sweep: what varied and how the results spread
    #[arg(long, value_name = "FILE")]
    markdown: Option<PathBuf>,
}

/// Runs every sweep; status 2 on a bad sweep file or output.
pub fn run(args: &Args) -> Result<(), Error> {
    let shard = args.shard.unwrap_or(Shard::WHOLE);
    let sweeps = args
        .sweeps
        .iter()
        .map(|path| crane_sim::sweep::read::read_sweep(path).map(|s| (path.as_path(), s)))
        .collect::<Result<Vec<_>, String>>()
        .map_err(|message| {
            eprintln!("{message}");
            Error::reported(2)
        })?;
    check_outputs(args, shard, &sweeps)?;
    std::fs::create_dir_all(&args.out).map_err(|e| format!("{}: {e}", args.out.display()))?;
    let mut sections = Vec::new();
    for (_, sweep) in &sweeps {
        sections.push(run_one(args, shard, sweep)?);
    }
    if let Some(file) = &args.markdown {
        let command = "cargo run --release --bin crane -- sweep sweeps/*.toml --markdown docs/sweep-results.md";
        let text = report::markdown_document(&sections, command);
        std::fs::write(file, text).map_err(|e| format!("{}: {e}", file.display()))?;
        crate::output::print_text(&format!("{}\n", file.display()))?;
    }
    Ok(())
}

/// The files a sweep writes, CSV, Parquet and JSON.
fn outputs(out: &Path, shard: Shard, sweep: &Sweep) -> [PathBuf; 3] {
    let stem = if shard.is_whole() {
        sweep.name.clone()
    } else {
        format!("{}.part-{}-of-{}", sweep.name, shard.index(), shard.count())
    };
    ["csv", "parquet", "json"].map(|e| out.join(format!("{stem}.{e}")))
}

/// Refuses sweeps whose outputs would overwrite each other, a sweep file or a file a sweep varies.
fn check_outputs(args: &Args, shard: Shard, sweeps: &[(&Path, Sweep)]) -> Result<(), Error> {
    for (i, (path, sweep)) in sweeps.iter().enumerate() {
        if let Some((other, _)) = sweeps[..i].iter().find(|(_, s)| s.name == sweep.name) {
            return Err(Error::usage(format!(
                "{} and {} are both named `{}`: their outputs would overwrite each other in {}; run them with different --out",
                other.display(),
                path.display(),
                sweep.name,
                args.out.display()
            )));
        }
    }
    let inputs: Vec<PathBuf> = sweeps
        .iter()
        .flat_map(|(path, sweep)| [path.to_path_buf(), PathBuf::from(&sweep.base.path)])
        .filter_map(|p| std::fs::canonicalize(p).ok())
        .collect();
    let mut files: Vec<PathBuf> = sweeps
        .iter()
        .flat_map(|(_, s)| outputs(&args.out, shard, s))
        .collect();
    files.extend(args.markdown.iter().cloned());
    for file in files {
        if let Some(input) = inputs
            .iter()
            .find(|i| std::fs::canonicalize(&file).is_ok_and(|o| o == **i))
        {
            return Err(Error::usage(format!(
                "{} is an input of the sweep; writing an output there would overwrite it",
                input.display()
            )));
        }
    }
    Ok(())
}

/// Runs the part `shard` of `sweep` and writes its files; its markdown section.
fn run_one(args: &Args, shard: Shard, sweep: &Sweep) -> Result<String, Error> {
    let runs = shard.runs(plan::run_count(sweep));
    let bar = crate::output::progress_bar(
        runs.len() as u64,
        "{prefix} [{bar:30}] {pos}/{len} runs ({elapsed} elapsed, {eta} left)",
        &sweep.name,
    );
    let table =
        crane_sim::sweep::run::run(sweep, runs.clone(), args.jobs.map(usize::from), &|| {
            bar.inc(1)
        })?;
    bar.finish_and_clear();
    let mut description = report::description(sweep, runs, &table);
    description["shard"] = serde_json::json!({ "index": shard.index(), "count": shard.count() });
    let json = serde_json::to_string_pretty(&description).map_err(|e| e.to_string())? + "\n";
    let contents = [
        report::csv(&table)?.into_bytes(),
        crate::parquet::parquet(&table, &description)?,
        json.into_bytes(),
    ];
    for (file, bytes) in outputs(&args.out, shard, sweep).iter().zip(contents) {
        std::fs::write(file, bytes).map_err(|e| format!("{}: {e}", file.display()))?;
        crate::output::print_text(&format!("{}\n", file.display()))?;
    }
    let failed = table
        .rows
        .iter()
        .filter(|row| {
            row.iter().zip(&table.columns).any(|(c, col)| {
                col.name == "error" && *c != crane_sim::sweep::record::Cell::Text(None)
            })
        })
        .count();
    if failed > 0 {
        eprintln!(
            "{}: {failed} of {} runs ended early or could not be made; their rows say why",
            sweep.path,
            table.rows.len()
        );
    }
    Ok(report::markdown_section(sweep, &table))
}
