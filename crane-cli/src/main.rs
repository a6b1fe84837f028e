//! `crane`: the generated models from the command line, one module per command.
//!
//! - `crane list` prints the model ids, one a line;
//! - `crane show MODEL` describes a model: title, source, coordinates, inputs and parameters,
//!   as text or (`--json`) as one JSON object;
//! - `crane eval MODEL --q ...` prints M, C, G, Ṁ, T, V, B, τ and q̈ at one state as JSON;
//! - `crane linearize MODEL ...` prints A, B and the controllability rank of the linearisation
//!   about an equilibrium (found, deflected if need be) or any state as JSON;
//! - `crane simulate SCENARIO... [--out DIR]` runs scenario files and writes each trajectory
//!   (CSV), summary (JSON) and plots (SVG);
//! - `crane optimize PROBLEM [--out DIR]` solves an optimal-control problem file and writes
//!   the optimal trajectory (CSV), its summary (JSON) and plots (SVG);
//! - `crane sweep SWEEP... [--out DIR] [--shard i/n]` runs a sweep file's runs on all cores and
//!   writes one row per run (CSV and Parquet) and the columns' meanings and statistics (JSON);
//! - `crane view RUN.json... [--out DIR]` writes the page of a run already on disk (the crane in
//!   3D with its plots), from its summary and trajectory;
//! - `crane fmu MODEL --out FILE.fmu` writes a model as an FMI 2.0 FMU (model exchange and
//!   co-simulation) with its C sources and a binary for this platform;
//! - `crane laws` lists the control laws scenarios can name.
//!
//! A bad argument or a result that is not finite goes to stderr with exit status 2; a
//! simulation that ends early exits with 1 after writing what it computed; `--help` and
//! `help` exit 0.

mod args;
mod commands;
mod output;
mod parquet;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "crane",
    version,
    about = "Evaluate, linearise, describe, simulate and optimise the generated Euler–Lagrange crane models",
    long_about = "Evaluate, linearise, describe, simulate and optimise the generated Euler–Lagrange crane models.\n\n\
        Each model obeys M(q) q̈ + C(q, q̇) q̇ + G(q) = B(q) u + Q(q, q̇) − ∂D/∂q̇; its \
        parameters default to the values of its source (see `crane show MODEL`). Results are \
        JSON on stdout; errors go to stderr with exit status 2.",
    after_help = "Value lists are comma-separated and may start with a minus sign: \
        --q -0.1,-0.2,0.3,-0.4"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Print the id of every model, one a line
    List,
    /// Describe a model: title, id, type, source, coordinates, inputs and parameters
    Show(commands::show::Args),
    /// Print M, C, G, Mdot, T, V, B, tau and qdd at one state as JSON
    #[command(long_about = commands::eval::ABOUT)]
    Eval(commands::eval::Args),
    /// Print A, B and the controllability rank of a linearisation as JSON
    #[command(long_about = commands::linearize::ABOUT)]
    Linearize(commands::linearize::Args),
    /// Run scenario files: trajectory as CSV, summary as JSON, plots as SVG
    #[command(long_about = commands::simulate::ABOUT)]
    Simulate(commands::simulate::Args),
    /// Solve an optimal-control problem: trajectory as CSV, summary as JSON, plots as SVG
    #[command(long_about = commands::optimize::ABOUT)]
    Optimize(commands::optimize::Args),
    /// Run sweep files on all cores: one row per run as CSV and Parquet, statistics as JSON
    #[command(long_about = commands::sweep::ABOUT)]
    Sweep(commands::sweep::Args),
    /// Write the page of a run already on disk: the crane in 3D with its plots and claims
    #[command(long_about = commands::view::ABOUT)]
    View(commands::view::Args),
    /// Write a model as an FMI 2.0 FMU (model exchange and co-simulation)
    #[command(long_about = commands::fmu::ABOUT)]
    Fmu(commands::fmu::Args),
    /// List the control laws: name, model, gains and source
    Laws,
}

/// Why a command failed, and the exit status that says so.
#[derive(Debug)]
pub struct Error {
    /// What went wrong, for stderr.
    pub message: String,
    /// 1: a run ended early (its files are written); 2: bad input or an unusable result.
    pub status: u8,
}

impl Error {
    /// Bad input or a result that is not an answer: exit status 2.
    pub fn usage(message: impl Into<String>) -> Self {
        Error {
            message: message.into(),
            status: 2,
        }
    }

    /// An exit status whose reason is already on stderr (a run's own message, a
    /// diagnostic with its file and line): `main` prints nothing more.
    pub fn reported(status: u8) -> Self {
        Error {
            message: String::new(),
            status,
        }
    }
}

impl From<String> for Error {
    fn from(message: String) -> Self {
        Error::usage(message)
    }
}

fn main() -> ExitCode {
    let result = match Cli::parse().command {
        Command::List => commands::list::run(),
        Command::Show(a) => commands::show::run(&a),
        Command::Eval(a) => commands::eval::run(&a),
        Command::Linearize(a) => commands::linearize::run(&a),
        Command::Simulate(a) => commands::simulate::run(&a),
        Command::Optimize(a) => commands::optimize::run(&a),
        Command::Sweep(a) => commands::sweep::run(&a),
        Command::View(a) => commands::view::run(&a),
        Command::Fmu(a) => commands::fmu::run(&a),
        Command::Laws => commands::laws::run(),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            if !error.message.is_empty() {
                eprintln!("error: {}", error.message);
            }
            ExitCode::from(error.status)
        }
    }
}
