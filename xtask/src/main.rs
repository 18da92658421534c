//! `cargo xtask`: the project's task runner. `cargo xtask reproduce` regenerates the paper's
//! figures and tables as data files; `cargo xtask --help` and `cargo xtask reproduce --help`
//! list the options (clap).
//!
//! This is the only place where the crates are stitched together into experiments and files:
//! the numerical work is done by library calls.

mod beyond;
mod bifurcation;
mod context;
mod error;
mod grid_figures;
mod manifest;
mod output;
mod paper;
mod plot;
mod report;
mod reproduce;
mod svg_check;

use std::path::PathBuf;
use std::process::ExitCode;

use crate::error::Result;
use clap::{Args, Parser, Subcommand};

/// cargo xtask: regenerate the paper's figures and tables as data files, and check them.
#[derive(Debug, Parser)]
#[command(name = "cargo xtask", bin_name = "cargo xtask", version, about, long_about = None)]
struct Xtask {
    #[command(subcommand)]
    command: Task,
}

#[derive(Debug, Subcommand)]
enum Task {
    /// Regenerate the paper's figures and tables as CSV files with JSON sidecars, SVG plots,
    /// REPORT.md, REPORT.html and manifest.json.
    Reproduce(ReproduceArgs),
    /// Check DIR against its manifest.json: every file's size and SHA-256, every table's header,
    /// rows and cells, every sidecar, SVG (drawn for a slide) and PNG.
    Verify {
        /// The folder a reproduction wrote.
        dir: PathBuf,
    },
}

#[derive(Debug, Args)]
struct ReproduceArgs {
    /// Reduced sizes (seconds; what CI runs).
    #[arg(long)]
    quick: bool,
    /// Also the items beyond the paper (escape statistics, basins, windowed RQA, the chaos map,
    /// the Helmholtz-Thompson oscillator, bifurcations).
    #[arg(long)]
    extended: bool,
    /// Classify every sweep point for the whole time (no early stopping).
    #[arg(long)]
    full_length: bool,
    /// Where to write.
    #[arg(long, default_value = "results")]
    out: PathBuf,
    /// Only these items (names as --list shows them), comma-separated.
    #[arg(long, value_delimiter = ',')]
    only: Option<Vec<String>>,
    /// Worker threads (default: all cores; at most 4 x the cores); the files do not depend on it.
    #[arg(long)]
    jobs: Option<usize>,
    /// List the items and exit.
    #[arg(long)]
    list: bool,
}

fn main() -> ExitCode {
    let cli = Xtask::parse();
    match run(cli.command) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

fn run(task: Task) -> Result<()> {
    match task {
        Task::Reproduce(a) => {
            if a.list {
                use std::io::Write as _;
                let width = reproduce::ITEMS
                    .iter()
                    .map(|i| i.name.len())
                    .max()
                    .unwrap_or(0);
                let mut out = std::io::stdout().lock();
                for item in reproduce::ITEMS {
                    // a reader that stops early (`| head`) is not an error
                    if writeln!(out, "{:<width$}  {}", item.name, item.what).is_err() {
                        break;
                    }
                }
                return Ok(());
            }
            if let Some(n) = a.jobs {
                let cores = std::thread::available_parallelism().map_or(1, |c| c.get());
                let max = 4 * cores;
                if n == 0 || n > max {
                    return Err(format!(
                        "--jobs {n}: needs a number from 1 to {max} (4 x the {cores} cores)"
                    )
                    .into());
                }
                rayon::ThreadPoolBuilder::new()
                    .num_threads(n)
                    .build_global()
                    .map_err(|e| format!("--jobs: {e}"))?;
            }
            reproduce::run(&reproduce::Config {
                quick: a.quick,
                full_length: a.full_length,
                out: a.out,
                only: a.only,
                extended: a.extended,
            })
        }
        Task::Verify { dir } => reproduce::verify(&dir),
    }
}
