//! The options of `roadchaos escape-map` and their reading into PSD levels and speeds.

use std::path::PathBuf;

use clap::Args;
use roadchaos_escape::{Axis, Spacing};

use crate::error::CliError;
use crate::roads::{CarArgs, RoadShapeArgs, classes_of};

/// The most drives a tile runs (each is one integration over the road).
pub const MAX_DRIVES: u64 = 100_000_000;

/// The options of `roadchaos escape-map` (the manual is on the subcommand in `main.rs`).
#[derive(Debug, Clone, Args)]
pub struct EscapeMapArgs {
    /// Output folder (one CSV and JSON per tile, then `escape-map.csv` from
    /// `roadchaos escape-map-merge`).
    #[arg(long)]
    pub out: PathBuf,
    /// The road classes: a range `A:H` or a list `B,D,F` (sorted by G_d(n₀)).
    #[arg(long, default_value = "A:H", conflicts_with = "reference_psd")]
    pub classes: String,
    /// The roads' G_d(n₀) instead of classes, m³: `from:to:count` (logarithmic).
    #[arg(long, allow_hyphen_values = true)]
    pub reference_psd: Option<String>,
    /// Speeds, m/s: `from:to:count` (linear, increasing).
    #[arg(long, default_value = "5:40:8", allow_hyphen_values = true)]
    pub speed: String,
    /// Drives (roads, seeds seed … seed + drives − 1) per cell.
    #[arg(long, default_value_t = 200)]
    pub seeds: usize,
    #[command(flatten)]
    pub road: RoadShapeArgs,
    #[command(flatten)]
    pub car: CarArgs,
    /// This tile of the map, `i/n` (0-based): its cells, PSD-major, split into n tiles.
    #[arg(long, default_value = "0/1")]
    pub tile: String,
    /// Recompute the tile even if the folder holds one made with other settings.
    #[arg(long)]
    pub overwrite: bool,
    /// Also draw the escape probabilities over (speed, G_d(n₀)) as an SVG map here (a whole
    /// map only: with --tile i/n, n > 1, give it to escape-map-merge).
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
}

/// The map's levels of G_d(n₀), increasing: the classes' or a logarithmic axis.
pub fn levels(args: &EscapeMapArgs) -> Result<(Vec<f64>, &'static str), CliError> {
    match &args.reference_psd {
        Some(text) => {
            let axis = text
                .parse::<Axis>()
                .and_then(|a| a.with_spacing(Spacing::Logarithmic))
                .map_err(|e| CliError::usage(format!("--reference-psd {text}: {e}")))?;
            let values = axis.values();
            if values.windows(2).any(|w| w[0] >= w[1]) {
                return Err(CliError::usage(format!(
                    "--reference-psd {text}: the values must increase"
                )));
            }
            Ok((values, "--reference-psd"))
        }
        None => {
            let mut classes = classes_of(&args.classes)?;
            classes.sort_by_key(|c| *c as usize);
            Ok((
                classes.iter().map(|c| c.reference_psd()).collect(),
                "--classes",
            ))
        }
    }
}

/// The speeds, increasing and positive.
pub fn speeds(args: &EscapeMapArgs) -> Result<Vec<f64>, CliError> {
    let s = &args.speed;
    let axis: Axis = s
        .parse()
        .map_err(|e| CliError::usage(format!("--speed {s}: {e}")))?;
    let values = axis.values();
    if values.iter().any(|v| !(v.is_finite() && *v > 0.0))
        || values.windows(2).any(|w| w[0] >= w[1])
    {
        return Err(CliError::usage(format!(
            "--speed {s}: speeds must be > 0 and increase"
        )));
    }
    Ok(values)
}
