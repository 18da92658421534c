//! The options of `roadchaos basin` (the manual is on the subcommand in `main.rs`).

use std::path::PathBuf;

use clap::Args;

use crate::models::ModelArgs;

/// The options of `roadchaos basin` (the manual is on the subcommand in `main.rs`).
#[derive(Debug, Clone, Args)]
pub struct BasinArgs {
    /// Forcing frequency ω.
    #[arg(long, default_value_t = 1.5, allow_hyphen_values = true)]
    pub omega: f64,
    /// Forcing amplitude a.
    #[arg(long, default_value_t = 0.08, allow_hyphen_values = true)]
    pub a: f64,
    /// Initial well coordinates (y0 of the quarter car, x0 of Helmholtz-Thompson):
    /// `from:to:count`.
    #[arg(long, default_value = "-0.3:0.3:64", allow_hyphen_values = true)]
    pub y0: String,
    /// Initial rates of the well coordinate: `from:to:count`.
    #[arg(long, default_value = "-0.3:0.3:64", allow_hyphen_values = true)]
    pub v0: String,
    #[command(flatten)]
    pub model: ModelArgs,
    /// Integration time per initial state.
    #[arg(long, default_value_t = 200.0, allow_hyphen_values = true)]
    pub time: f64,
    /// RK4 step.
    #[arg(long, default_value_t = 0.01, allow_hyphen_values = true)]
    pub step: f64,
    /// CSV file for the grid (initial state, escape time, in the well); a JSON sidecar is
    /// written beside it.
    #[arg(long)]
    pub out: PathBuf,
    /// Refuse to start if the run would need more memory than this, in MB (default: half of
    /// the memory available).
    #[arg(long)]
    pub max_memory: Option<u64>,
    /// Also draw the basin as an SVG map here (one filled cell per initial state: stays to the
    /// horizon, or escapes after ≥ 100, 10-100, 1-10 or under 1 forcing period), sized for a
    /// slide.
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
}
