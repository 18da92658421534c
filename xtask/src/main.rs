//! `cargo xtask`: the project's task runner. `cargo xtask reproduce` regenerates the paper's
//! figures and tables as data files; `cargo xtask help` lists the options.
//!
//! This is the only place where the crates are stitched together into experiments and files:
//! the numerical work is done by library calls.

mod bifurcation_attractor;
mod bifurcation_curves;
mod bifurcation_items;
mod bifurcation_maps;
mod context;
mod extended;
mod manifest;
mod maps;
mod melnikov_items;
mod output;
mod plot;
mod quasi_periodic;
mod report;
mod report_html;
mod reproduce;
mod rqa_items;
mod series_items;
mod svg_check;

use std::path::PathBuf;
use std::process::ExitCode;

const HELP: &str = "\
cargo xtask <command> [options]

Commands:
  reproduce    regenerate the paper's figures and tables as CSV files (with JSON sidecars)
  verify DIR   check DIR against its manifest.json: every file's size and SHA-256, every
               table's header, rows and cells, every sidecar, SVG and PNG
  help         print this text

Options of `reproduce`:
  --quick          reduced sizes (seconds; what CI runs)
  --extended       also the items beyond the paper (escape statistics, basins, windowed RQA,
                   the simulated escape boundary)
  --full-length    classify every sweep point for the whole time (no early stopping)
  --out DIR        where to write (default: results/)
  --only A,B,...   only these items (names as listed by --list)
  --jobs N         worker threads (default: all cores; at most 4 x the cores); the files do
                   not depend on it
  --list           list the items and exit
";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

fn run(args: &[String]) -> Result<(), String> {
    let Some((command, rest)) = args.split_first() else {
        print!("{HELP}");
        return Ok(());
    };
    match command.as_str() {
        "reproduce" => {
            let mut opts = reproduce::Config {
                quick: false,
                full_length: false,
                out: PathBuf::from("results"),
                only: None,
                extended: false,
            };
            let mut it = rest.iter();
            while let Some(arg) = it.next() {
                match arg.as_str() {
                    "--quick" => opts.quick = true,
                    "--extended" => opts.extended = true,
                    "--full-length" => opts.full_length = true,
                    "--out" => {
                        opts.out = PathBuf::from(it.next().ok_or("--out needs a directory")?)
                    }
                    "--only" => {
                        let list = it.next().ok_or("--only needs a comma-separated list")?;
                        opts.only = Some(list.split(',').map(str::to_owned).collect());
                    }
                    "--jobs" => {
                        let cores = std::thread::available_parallelism().map_or(1, |c| c.get());
                        let max = 4 * cores;
                        let n: usize = it
                            .next()
                            .and_then(|v| v.parse().ok())
                            .filter(|&n| n > 0 && n <= max)
                            .ok_or(format!(
                                "--jobs needs a number from 1 to {max} (4 x the {cores} cores)"
                            ))?;
                        rayon::ThreadPoolBuilder::new()
                            .num_threads(n)
                            .build_global()
                            .map_err(|e| format!("--jobs: {e}"))?;
                    }
                    "--list" => {
                        for item in reproduce::ITEMS {
                            println!("{:<8} {}", item.name, item.what);
                        }
                        return Ok(());
                    }
                    other => return Err(format!("unknown option {other:?}\n\n{HELP}")),
                }
            }
            reproduce::run(&opts)
        }
        "verify" => {
            let [dir] = rest else {
                return Err("usage: cargo xtask verify DIR".into());
            };
            reproduce::verify(std::path::Path::new(dir))
        }
        "help" | "--help" | "-h" => {
            print!("{HELP}");
            Ok(())
        }
        other => Err(format!("unknown command {other:?}\n\n{HELP}")),
    }
}
