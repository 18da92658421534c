//! `roadchaos escape-map`: the escape probability of the paper's car over road classes (or
//! reference PSDs) and speeds, many roads per cell, tile by tile, resumable. Parsing, checks, a
//! call to `roadchaos_model::escape_map` and file writes only; tiles and their merge are
//! [`crate::tiles`]'s.

use std::ops::Range;
use std::path::PathBuf;

use clap::Args;
use roadchaos_drive::escape_map;
use roadchaos_escape::{Axis, Spacing};
use roadchaos_files::plot::{Axes, escape_probability_raster, road_class_marks, svg_marked};
use roadchaos_files::{
    ESCAPE_MAP_COLUMNS, Outputs, Records, escape_map_table, json_text, read_written,
};
use roadchaos_model::{IsoRoadSpec, RoadClass};
use serde_json::{Value, json};

use crate::error::CliError;
use crate::limits::with_progress_bar;
use crate::roads::{
    CarArgs, RoadShapeArgs, check_car, classes_of, describe_car, drive_error, drive_of, road_spec,
};
use crate::sweep::tile_of;
use crate::tiles::{Tile, TileKind};
use roadchaos_parallel::Progress;

/// The most drives a tile runs (each is one integration over the road).
const MAX_DRIVES: u64 = 100_000_000;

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

/// The tiles of `roadchaos escape-map`: one tiling row per cell.
pub const ESCAPE_MAP: TileKind = TileKind {
    name: "escape-map",
    columns: &ESCAPE_MAP_COLUMNS,
    columns_doc: roadchaos_files::escape_map_columns_doc,
    grid: |s| Some((levels_of(s)?.len() * speeds_of(s)?.len(), 1)),
    check_rows,
    plot: merged_plot,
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

/// The map's levels of G_d(n₀), increasing: the classes' or a logarithmic axis.
fn levels(args: &EscapeMapArgs) -> Result<(Vec<f64>, &'static str), CliError> {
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
fn speeds(args: &EscapeMapArgs) -> Result<Vec<f64>, CliError> {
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
    let map = with_progress_bar(
        "escape-map",
        || progress.get(),
        || escape_map(&cells, args.seeds, &drive, &progress),
    )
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
