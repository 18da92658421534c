//! The options of `roadchaos sweep` and their reading into axes, run length and tile.

use std::path::PathBuf;

use clap::Args;
use roadchaos_escape::{Axis, RunLength, Settling, Spacing};

use crate::error::CliError;
use crate::models::ModelArgs;

/// The options of `roadchaos sweep` (the manual is on the subcommand in `main.rs`).
#[derive(Debug, Clone, Args)]
pub struct SweepArgs {
    /// Output folder (one CSV and JSON per tile, then `sweep.csv` from `roadchaos sweep-merge`).
    #[arg(long)]
    pub out: PathBuf,
    /// Frequencies: `from:to:count` (linear).
    #[arg(long, default_value = "0.5:4:200", allow_hyphen_values = true)]
    pub omega: String,
    /// Amplitudes: `from:to:count` (logarithmic).
    #[arg(long, default_value = "1e-4:0.5:200", allow_hyphen_values = true)]
    pub a: String,
    #[command(flatten)]
    pub model: ModelArgs,
    /// Integration time per grid point (at least 200 forcing periods are integrated).
    #[arg(long, default_value_t = 1000.0)]
    pub time: f64,
    /// Integrate every point for the whole time, without early stopping (the reference).
    #[arg(long)]
    pub full_length: bool,
    /// Early stopping: the relative tolerance to which once-per-period samples must repeat.
    #[arg(long, default_value_t = Settling::default().tolerance)]
    pub settle_tolerance: f64,
    /// This tile of the grid, `i/n` (0-based): rows of frequencies split into n tiles.
    #[arg(long, default_value = "0/1")]
    pub tile: String,
    /// Recompute the tile even if the folder holds one made with other settings.
    #[arg(long)]
    pub overwrite: bool,
    /// Refuse to start if the run would need more memory than this, in MB (default: half of
    /// the memory available).
    #[arg(long)]
    pub max_memory: Option<u64>,
    /// Also draw the tile's classes over (ω, a) as an SVG map here (one filled cell per grid
    /// point, a class legend; the amplitude on a log axis), sized for a slide.
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
}

/// The axes and the run length, checked: ω > 0 everywhere, a on a logarithmic axis that does
/// not touch 0, a finite positive time, a positive settling tolerance.
pub fn axes(args: &SweepArgs) -> Result<(Axis, Axis, RunLength), CliError> {
    fn e(name: &str, value: &str) -> impl Fn(roadchaos_escape::ExperimentError) -> CliError {
        let flag = format!("--{name} {value}");
        move |x| CliError::usage(format!("{flag}: {x}"))
    }
    let wi: Axis = args.omega.parse().map_err(e("omega", &args.omega))?;
    let ai = args
        .a
        .parse::<Axis>()
        .and_then(|a| a.with_spacing(Spacing::Logarithmic))
        .map_err(e("a", &args.a))?;
    if !(wi.from > 0.0 && wi.to > 0.0) {
        return Err(CliError::usage(format!(
            "--omega {}: frequencies must be > 0",
            args.omega
        )));
    }
    if !(args.time.is_finite() && args.time > 0.0) {
        return Err(CliError::usage(format!(
            "--time {}: must be finite and > 0",
            args.time
        )));
    }
    let length = if args.full_length {
        RunLength::Full
    } else {
        if !(args.settle_tolerance.is_finite() && args.settle_tolerance > 0.0) {
            return Err(CliError::usage(format!(
                "--settle-tolerance {}: must be finite and > 0",
                args.settle_tolerance
            )));
        }
        RunLength::Settling(Settling {
            tolerance: args.settle_tolerance,
            ..Settling::default()
        })
    };
    Ok((wi, ai, length))
}
