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
    /// `from:to:count` [default: -0.3:0.3:64]; with --samples the range `from:to`.
    #[arg(long, allow_hyphen_values = true)]
    y0: Option<String>,
    /// Initial rates of the well coordinate: `from:to:count` [default: -0.3:0.3:64]; with
    /// --samples the range `from:to`.
    #[arg(long, allow_hyphen_values = true)]
    v0: Option<String>,
    #[command(flatten)]
    pub model: ModelArgs,
    /// Integration time per initial state [default: 200].
    #[arg(long, allow_hyphen_values = true)]
    pub time: Option<f64>,
    /// RK4 step [default: 0.01].
    #[arg(long, allow_hyphen_values = true)]
    pub step: Option<f64>,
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
    /// slide; with --attractors a colour per attractor's basin, escape in grey, the
    /// attractors' strobe points drawn on it.
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
    /// Label every cell by the attractor it settles on, found on the stroboscopic map (a
    /// periodic orbit, or an aperiodic set), or by its escape; the attractors' strobe points
    /// go to this table, the labels to --out, the basin fractions and entropy to the sidecar
    /// (the map's RK4 step is a whole fraction of the forcing period; --time and --step do
    /// not apply). With --tile, no FILE: the tiles hold the rows' attractors until
    /// `roadchaos basin-merge` writes the table.
    #[arg(long, value_name = "FILE.csv", num_args = 0..=1)]
    pub attractors: Option<Option<PathBuf>>,
    /// With --attractors: map only tile i/n of the grid's rows of initial well coordinates,
    /// for a cluster (e.g. a Slurm array over i); --out is then the tiles' folder, each tile
    /// resumable and locked as the sweep's are, and `roadchaos basin-merge DIR n` writes the
    /// basins, exactly those of one run over the whole grid.
    #[arg(long, value_name = "i/n")]
    pub tile: Option<String>,
    /// With --tile: recompute a tile that the folder holds made with other settings.
    #[arg(long)]
    pub overwrite: bool,
    /// With --attractors: draw this many initial states uniformly from the rectangle of --y0
    /// and --v0 (`from:to` each) instead of a grid: --out gets each state's label, the sidecar
    /// the basin fractions with their binomial standard errors (no grid measures, no --plot).
    #[arg(long)]
    pub samples: Option<usize>,
    /// With --samples: the seed of the states' random stream (ChaCha8) [default: 1].
    #[arg(long)]
    pub seed: Option<u64>,
    /// With --attractors: the most forcing periods a cell is followed [default: 2000].
    #[arg(long)]
    pub max_periods: Option<u32>,
    /// With --attractors: the largest difference of strobe points that counts as a
    /// repetition, in state units [default: 1e-6].
    #[arg(long, allow_hyphen_values = true)]
    pub tolerance: Option<f64>,
    /// With --attractors: map the grid again with half the RK4 step and mark the cells whose
    /// label changes (final-state sensitivity near fractal boundaries); their share goes to
    /// the sidecar (three times the work).
    #[arg(long)]
    pub check_step: bool,
    /// With --check-step: how many more runs, with the step divided by 2, 3, …, 16 (1 to
    /// 15): each finds about half the cells that rounding decides [default: 1].
    #[arg(long)]
    pub check_runs: Option<u32>,
    /// With --attractors: the side of the basin entropy's boxes, in cells [default: 5, or the
    /// grid's shorter side if smaller].
    #[arg(long)]
    pub entropy_box: Option<usize>,
    /// With --attractors: the distance, in cells, within which the Wada test by merging
    /// takes two basins' boundaries for one [default: 5].
    #[arg(long, allow_hyphen_values = true)]
    pub wada_radius: Option<f64>,
    /// With --attractors: also find each attractor's minimal fatal shock, the smallest kick
    /// to the well coordinate and its rate that leaves its basin (rays from its strobe points
    /// and bisection; a set's kicked states run to --max-periods, so this can cost more than
    /// the grid).
    #[arg(long)]
    pub shocks: bool,
    /// With --attractors: every basin's share along a path of amplitudes `from:to:count` at
    /// --omega, the attractors tracked from one amplitude to the next (births, deaths); --out
    /// gets the shares, the --attractors file the tracks' strobe points.
    #[arg(long, allow_hyphen_values = true, conflicts_with_all = ["a", "along_omega"], requires = "attractors")]
    pub along_a: Option<String>,
    /// With --attractors: the same along frequencies `from:to:count` at --a.
    #[arg(
        long,
        allow_hyphen_values = true,
        conflicts_with = "omega",
        requires = "attractors"
    )]
    pub along_omega: Option<String>,
    /// With --along-a or --along-omega: the largest distance of two strobe sets (max norm,
    /// state units) that continues a track [default: any].
    #[arg(long, allow_hyphen_values = true)]
    pub match_distance: Option<f64>,
}

/// The grid's default axis of initial well coordinates and of their rates.
const DEFAULT_AXIS: &str = "-0.3:0.3:64";

impl BasinArgs {
    /// `--y0` as given, or its default.
    pub fn y0(&self) -> &str {
        self.y0.as_deref().unwrap_or(DEFAULT_AXIS)
    }

    /// `--v0` as given, or its default.
    pub fn v0(&self) -> &str {
        self.v0.as_deref().unwrap_or(DEFAULT_AXIS)
    }

    /// The ranges of --y0 and --v0 for --samples: `from:to` each (the default axes' ranges
    /// when not given).
    pub fn sample_ranges(&self) -> Result<[(f64, f64); 2], crate::error::CliError> {
        let range = |flag: &str, given: &Option<String>| {
            let text = given.as_deref().unwrap_or("-0.3:0.3");
            let bad = || {
                crate::error::CliError::usage(format!(
                    "{flag} {text}: with --samples the range from:to (finite, from <= to) the states are drawn from"
                ))
            };
            let (from, to) = text.split_once(':').ok_or_else(bad)?;
            let (from, to): (f64, f64) = (
                from.trim().parse().map_err(|_| bad())?,
                to.trim().parse().map_err(|_| bad())?,
            );
            if !(from.is_finite() && to.is_finite() && from <= to) {
                return Err(bad());
            }
            Ok((from, to))
        };
        Ok([range("--y0", &self.y0)?, range("--v0", &self.v0)?])
    }

    /// The attractors' table of `--attractors FILE.csv`; refused without its file.
    pub fn attractor_table(&self) -> Result<&std::path::Path, crate::error::CliError> {
        match &self.attractors {
            Some(Some(file)) => Ok(file),
            _ => Err(crate::error::CliError::usage(
                "--attractors: give the attractors' table, --attractors FILE.csv (only a --tile run takes none)",
            )),
        }
    }

    /// The integration time per initial state.
    pub fn time(&self) -> f64 {
        self.time.unwrap_or(200.0)
    }

    /// The RK4 step.
    pub fn step(&self) -> f64 {
        self.step.unwrap_or(0.01)
    }
}
