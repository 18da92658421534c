//! `roadchaos sweep`: classify an oscillator's orbit from rest over a grid of forcing
//! frequencies and amplitudes, tile by tile, resumable. Parsing, checks, a call to
//! `roadchaos_escape::sweep` and file writes only; what a tile records and how
//! tiles are merged is in [`crate::tiles`].

mod args;

pub use args::{SweepArgs, axes};

use roadchaos_escape::{MIN_PERIODS, sweep};
use roadchaos_files::plot::{Axes, class_raster, svg_layers};
use roadchaos_files::{Outputs, json_text, sweep_table};

use crate::error::CliError;
use crate::limits::{check_memory, with_progress_bar};
use crate::models::with_model;
use crate::tiles::{SWEEP, Tile, sweep_settings, tile_of};
use roadchaos_parallel::Progress;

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
    let raised_below = MIN_PERIODS as f64 * std::f64::consts::TAU / args.time;
    if omegas.iter().any(|&w| w < raised_below) {
        eprintln!(
            "sweep: --time {} is shorter than {MIN_PERIODS} forcing periods for omega < {raised_below:.4}; those points run {MIN_PERIODS} periods (the classification needs them)",
            args.time
        );
    }
    let amps = ai.values();
    let progress = Progress::new();
    let points = with_progress_bar(
        "sweep",
        &progress,
        || with_model!(model, osc => sweep(osc, &omegas, &amps, args.time, length, &progress)),
    )??;
    let table = sweep_table(&points);
    let sidecar = tile.sidecar(table.text().as_bytes(), table.rows());
    outputs.write(planned.table, table.text().as_bytes())?;
    outputs.write(planned.sidecar, json_text(&sidecar).as_bytes())?;
    if let Some(id) = planned.plot {
        let title = format!(
            "Classes from rest, tile {i} of {n} ({})",
            args.model.short_name()
        );
        let labels = args.model.plot_labels();
        let axes = Axes {
            title: &title,
            x: "forcing frequency ω",
            y: labels.0,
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
