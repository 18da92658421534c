//! The options of `roadchaos ride` (the manual is on the subcommand in `main.rs`).

use std::path::PathBuf;

use clap::Args;

use crate::roads::{CarArgs, RoadShapeArgs};

/// The most samples or road points `ride` writes (about 2 GB of CSV).
pub const MAX_ROWS: f64 = 2e7;

/// The options of `roadchaos ride` (the manual is on the subcommand in `main.rs`).
#[derive(Debug, Clone, Args)]
pub struct RideArgs {
    /// Output folder: road.csv and response.csv, each with its JSON sidecar.
    #[arg(long)]
    pub out: PathBuf,
    /// The road's ISO 8608 class, A to H (its G_d(n₀), the geometric mean of the class).
    #[arg(
        long,
        required_unless_present = "reference_psd",
        conflicts_with = "reference_psd"
    )]
    pub class: Option<String>,
    /// The road's G_d(n₀), m³ (m² per cycle/m), instead of a class.
    #[arg(long, allow_hyphen_values = true)]
    pub reference_psd: Option<f64>,
    /// The speed, m/s.
    #[arg(long, default_value_t = 20.0, allow_hyphen_values = true)]
    pub speed: f64,
    #[command(flatten)]
    pub road: RoadShapeArgs,
    #[command(flatten)]
    pub car: CarArgs,
    /// Refuse to start if the run would need more memory than this, in MB (default: half of
    /// the memory available).
    #[arg(long)]
    pub max_memory: Option<u64>,
}
