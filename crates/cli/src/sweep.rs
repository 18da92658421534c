//! `roadchaos sweep`: classify an oscillator's orbit from rest over a grid of forcing
//! frequencies and amplitudes, tile by tile, resumable. Parsing, checks, a call to
//! `roadchaos_escape::sweep` and file writes only; what a tile records and how
//! tiles are merged is in [`crate::tiles`].

use std::path::PathBuf;

use clap::Args;
use roadchaos_escape::{Axis, RunLength, Settling, Spacing, sweep};
use roadchaos_files::plot::{Axes, class_raster, svg_layers};
use roadchaos_files::{Outputs, json_text, sweep_table};

use crate::error::CliError;
use crate::limits::{check_memory, with_progress_bar};
use crate::models::{ModelArgs, with_model};
use crate::tiles::{SWEEP, Tile, sweep_settings};
use roadchaos_parallel::Progress;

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

/// `i/n` with `0 <= i < n`.
pub fn tile_of(s: &str) -> Result<(usize, usize), CliError> {
    let bad = || CliError::usage(format!("--tile {s:?}: expected i/n with 0 <= i < n"));
    let (i, n) = s.split_once('/').ok_or_else(bad)?;
    let (i, n): (usize, usize) = (
        i.trim().parse().map_err(|_| bad())?,
        n.trim().parse().map_err(|_| bad())?,
    );
    if n == 0 || i >= n {
        return Err(bad());
    }
    Ok((i, n))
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

/// Bytes a sweep of `points` grid points holds at its peak: the points and the table.
fn sweep_memory(points: usize) -> u64 {
    roadchaos_escape::sweep_memory(points)
        .saturating_add(roadchaos_files::sweep_table_memory(points))
}

/// Runs one tile: skipped if the folder holds it whole and made with these settings,
/// recomputed if it is damaged or unfinished, refused if it was made with other settings
/// (unless `--overwrite`) or another process holds its lock.
pub fn run(args: &SweepArgs) -> Result<(), CliError> {
    let (wi, ai, length) = axes(args)?;
    let (i, n) = tile_of(&args.tile)?;
    if n > wi.count {
        return Err(CliError::usage(format!(
            "--tile {}: {n} tiles of {} rows of omega would leave tiles empty (at most {} tiles)",
            args.tile, wi.count, wi.count
        )));
    }
    let model = args.model.build()?;
    let tile = Tile::new(
        &args.out,
        i,
        n,
        &SWEEP,
        wi.count,
        sweep_settings(&wi, &ai, &args.model.describe(), args.time, length),
    );
    let rows = tile.rows.clone();
    let points_total = rows.len().checked_mul(ai.count).ok_or_else(|| {
        CliError::usage(format!(
            "--omega {} --a {}: the grid's size overflows",
            args.omega, args.a
        ))
    })?;
    check_memory(
        &format!("tile {i} of {n} ({points_total} points)"),
        sweep_memory(points_total),
        args.max_memory,
    )?;
    let mut outputs = Outputs::new();
    let Some((planned, _lock)) = tile.plan(&mut outputs, args.plot.as_deref(), args.overwrite)?
    else {
        return Ok(());
    };
    eprintln!(
        "sweep: tile {i} of {n}, {} x {} = {points_total} points, about {} MB",
        rows.len(),
        ai.count,
        sweep_memory(points_total).div_ceil(1 << 20)
    );
    let omegas: Vec<f64> = rows.clone().map(|r| wi.value(r)).collect();
    let amps = ai.values();
    let progress = Progress::new();
    let points = with_progress_bar(
        "sweep",
        || progress.get(),
        || with_model!(model, osc => sweep(osc, &omegas, &amps, args.time, length, &progress)),
    )?;
    let table = sweep_table(&points);
    let sidecar = tile.sidecar(table.text().as_bytes(), table.rows());
    outputs.write(planned.table, table.text().as_bytes())?;
    outputs.write(planned.sidecar, json_text(&sidecar).as_bytes())?;
    if let Some(id) = planned.plot {
        let title = format!(
            "Classes from rest, tile {i} of {n} ({})",
            args.model.short_name()
        );
        let axes = Axes {
            title: &title,
            x: "forcing frequency ω",
            y: args.model.plot_labels().0,
            log_x: false,
            log_y: true,
        };
        let raster = class_raster(&points).map_err(CliError::compute)?;
        let svg = svg_layers(&axes, Some(&raster), &[]).map_err(CliError::compute)?;
        outputs.write(id, svg.as_bytes())?;
    }
    outputs.commit()?;
    Ok(())
}
