//! `roadchaos escape-map`: the escape probability of the paper's car over road classes (or
//! reference PSDs) and speeds, many roads per cell, tile by tile, resumable. Parsing, checks, a
//! call to `roadchaos_model::escape_map` and file writes only; tiles and their merge are
//! [`crate::tiles`]'s.

mod args;

pub use args::EscapeMapArgs;
use args::{MAX_DRIVES, levels, speeds};

use std::ops::Range;

use roadchaos_drive::escape_map;
use roadchaos_files::plot::{Axes, escape_probability_raster, road_class_marks, svg_marked};
use roadchaos_files::{
    ESCAPE_MAP_COLUMNS, Outputs, Records, escape_map_table, json_text, read_written,
};
use roadchaos_model::{IsoRoadSpec, RoadClass};
use serde_json::{Value, json};

use crate::error::CliError;
use crate::limits::with_progress_bar;
use crate::roads::{check_car, describe_car, drive_error, drive_of, road_spec};
use crate::tiles::{Tile, TileKind, tile_of};
use roadchaos_parallel::Progress;

/// The tiles of `roadchaos escape-map`: one tiling row per cell.
pub const ESCAPE_MAP: TileKind = TileKind {
    name: "escape-map",
    columns: &ESCAPE_MAP_COLUMNS,
    columns_doc: roadchaos_files::escape_map_columns_doc,
    grid: |s| Some((levels_of(s)?.len() * speeds_of(s)?.len(), 1)),
    check_rows,
    plot: Some(merged_plot),
};

fn floats(v: &Value) -> Option<Vec<f64>> {
    v.as_array()?.iter().map(Value::as_f64).collect()
}

fn levels_of(settings: &Value) -> Option<Vec<f64>> {
    floats(&settings["reference_psd [m^3]"])
}

fn speeds_of(settings: &Value) -> Option<Vec<f64>> {
    floats(&settings["speed [m/s]"])
}

/// A tile's rows: the PSD and speed of each cell in order, the class its PSD's, the drives the
/// settings', the escapes at most the drives.
fn check_rows(records: &Records, rows: Range<usize>, settings: &Value) -> Result<(), String> {
    let (Some(levels), Some(speeds)) = (levels_of(settings), speeds_of(settings)) else {
        return Err("its settings have no valid grid".into());
    };
    let drives = settings["drives"].as_u64().unwrap_or(u64::MAX);
    let fmt = |v: f64| format!("{v:.10e}");
    for (r, cell) in records.rows.iter().zip(rows) {
        let (g, v) = (levels[cell / speeds.len()], speeds[cell % speeds.len()]);
        let c = &r.cells;
        if c[1] != fmt(g) || c[2] != fmt(v) {
            return Err(format!(
                "line {}: (G_d(n0), speed) = ({}, {}) where the grid has ({}, {}): a missing, extra, duplicated or reordered row",
                r.line,
                c[1],
                c[2],
                fmt(g),
                fmt(v)
            ));
        }
        let class = RoadClass::containing(g).map(|k| k.label().to_string());
        if class.as_deref().unwrap_or_default() != c[0] {
            return Err(format!("line {}: class {:?} for G_d(n0) {g}", r.line, c[0]));
        }
        let n: Option<u64> = c[4].parse().ok();
        let k: Option<u64> = c[5].parse().ok();
        if n != Some(drives) || k.is_none_or(|k| k > drives) {
            return Err(format!(
                "line {}: {:?} escaped of {:?} drives, the settings have {drives}",
                r.line, c[5], c[4]
            ));
        }
        roadchaos_files::escape_map_row_statistics(c, k.unwrap_or_default(), drives)
            .map_err(|e| format!("line {}: {e}", r.line))?;
    }
    Ok(())
}

/// The escape probabilities of an escape-map table as an SVG map over (speed, G_d(n₀)).
fn probability_svg(table: &str, title: &str) -> Result<String, CliError> {
    let records =
        read_written(table.as_bytes()).map_err(|e| CliError::input(format!("escape map: {e}")))?;
    let cells: Vec<(f64, f64, u64, u64)> = records
        .rows
        .iter()
        .map(|r| {
            let c = &r.cells;
            match (
                c[1].parse::<f64>(),
                c[2].parse::<f64>(),
                c[5].parse::<u64>(),
                c[4].parse::<u64>(),
            ) {
                (Ok(g), Ok(v), Ok(k), Ok(n)) => Ok((g, v, k, n)),
                _ => Err(CliError::input(format!(
                    "escape map, line {}: a row without PSD, speed, escapes and drives",
                    r.line
                ))),
            }
        })
        .collect::<Result<_, _>>()?;
    let raster = escape_probability_raster(&cells).map_err(CliError::compute)?;
    let axes = Axes {
        title,
        x: "speed [m/s]",
        y: "road PSD G_d(n₀) [m³]",
        log_x: false,
        log_y: true,
    };
    let classes = road_class_marks();
    let marks: Vec<(f64, &str)> = classes.iter().map(|(y, l)| (*y, l.as_str())).collect();
    svg_marked(&axes, Some(&raster), &[], &marks).map_err(CliError::compute)
}

fn merged_plot(body: &str, n: usize, _settings: &Value) -> Result<String, CliError> {
    probability_svg(
        body,
        &format!("Escape probability on ISO 8608 roads, {n} tiles merged"),
    )
}

/// Runs one tile: skipped if the folder holds it whole and made with these settings,
/// recomputed if it is damaged or unfinished, refused if it was made with other settings
/// (unless `--overwrite`) or another process holds its lock.
pub fn run(args: &EscapeMapArgs) -> Result<(), CliError> {
    check_car(&args.car)?;
    let (levels, level_flag) = levels(args)?;
    let speeds = speeds(args)?;
    if args.seeds == 0 {
        return Err(CliError::usage(
            "--seeds 0: a cell needs at least one drive",
        ));
    }
    let specs: Vec<IsoRoadSpec> = levels
        .iter()
        .map(|&g| road_spec(&args.road, g, level_flag))
        .collect::<Result<_, _>>()?;
    let (i, n) = tile_of(&args.tile)?;
    let count = levels.len() * speeds.len();
    if n > count {
        return Err(CliError::usage(format!(
            "--tile {}: {n} tiles of {count} cells would leave tiles empty (at most {count} tiles)",
            args.tile
        )));
    }
    if args.plot.is_some() && n > 1 {
        return Err(CliError::usage(format!(
            "--plot with --tile {}: a tile holds part of the map; give --plot to `roadchaos escape-map-merge`",
            args.tile
        )));
    }
    let settings = json!({
        "car": describe_car(&args.car),
        "road": {
            "standard": "ISO 8608: G_d(n) = G_d(n0) (n/n0)^(-w), n0 = 0.1 cycles/m",
            "waviness": specs[0].waviness,
            "band [cycles/m]": [specs[0].band.0, specs[0].band.1],
            "length [m]": specs[0].length,
            "method": format!("{:?}", args.road.method),
            "first_seed": args.road.seed,
        },
        "reference_psd [m^3]": levels,
        "speed [m/s]": speeds,
        "drives": args.seeds,
    });
    let tile = Tile::new(&args.out, i, n, &ESCAPE_MAP, count, settings);
    let cells: Vec<(IsoRoadSpec, f64)> = tile
        .rows
        .clone()
        .map(|c| (specs[c / speeds.len()], speeds[c % speeds.len()]))
        .collect();
    let drives = (cells.len() as u64).saturating_mul(args.seeds as u64);
    if drives > MAX_DRIVES {
        return Err(CliError::usage(format!(
            "tile {i} of {n}: {drives} drives, more than {MAX_DRIVES}; split it into more tiles"
        )));
    }
    // every cell's drive settings, checked before any work or file
    for (spec, speed) in &cells {
        drive_of(&args.car, *speed)
            .check(spec)
            .map_err(|e| drive_error(e, "--speed"))?;
    }
    let mut outputs = Outputs::new();
    let Some((planned, _lock)) = tile.plan(&mut outputs, args.plot.as_deref(), args.overwrite)?
    else {
        return Ok(());
    };
    eprintln!(
        "escape-map: tile {i} of {n}, {} cells x {} drives = {drives} drives",
        cells.len(),
        args.seeds
    );
    let progress = Progress::new();
    let drive = drive_of(&args.car, speeds[0]);
    let map = with_progress_bar("escape-map", &progress, || {
        escape_map(&cells, args.seeds, &drive, &progress)
    })?
    .map_err(|e| drive_error(e, "--speed"))?;
    let table = escape_map_table(&map);
    let sidecar = tile.sidecar(table.text().as_bytes(), table.rows());
    outputs.write(planned.table, table.text().as_bytes())?;
    outputs.write(planned.sidecar, json_text(&sidecar).as_bytes())?;
    if let Some(id) = planned.plot {
        let title = format!("Escape probability on ISO 8608 roads, tile {i} of {n}");
        outputs.write(id, probability_svg(table.text(), &title)?.as_bytes())?;
    }
    outputs.commit()?;
    Ok(())
}
