//! `roadchaos basin --attractors --tile i/n` and `roadchaos basin-merge DIR n`: the basins of
//! every attractor mapped in tiles of rows of initial well coordinates (each tile's cells
//! labelled on its rows' own attractors, `roadchaos_escape::attractor_rows`), then merged by
//! `roadchaos_escape::assemble_basin` into exactly the basins of one run. A tile's table holds
//! its cells, its sidecar the rows' attractors; the merge rebuilds the model from the
//! description the tiles record.

use std::ops::Range;
use std::path::PathBuf;

use roadchaos_escape::{
    AttractorKind, Axis, BasinRow, ExperimentError, Label, Mapping, RowAttractor, assemble_basin,
    attractor_rows,
};
use roadchaos_files::{Cell, Csv, Outputs, Records, json_text, sha256_hex};
use roadchaos_parallel::Progress;
use serde_json::{Value, json};

use super::BasinArgs;
use super::attractors::{BasinFiles, Report, basin_memory, options, results};
use super::measures::Settings;
use crate::error::CliError;
use crate::limits::{check_memory, with_progress_bar};
use crate::models::{ModelArgs, with_model};
use crate::tiles::{Tile, TileKind, read_tiles, tile_count, tile_of, tiles_as_inputs};

/// The columns of a tile's table.
const COLUMNS: [&str; 5] = [
    "row",
    "column",
    "row_attractor",
    "escape_time [time]",
    "settled_after [forcing periods]",
];

/// The tiles of `roadchaos basin --attractors`.
pub const BASIN_TILES: TileKind = TileKind {
    name: "basin",
    columns: &COLUMNS,
    columns_doc: || {
        json!({
            "row": "the cell's row on the grid (its initial well coordinate's index)",
            "column": "the cell's column (its initial rate's index)",
            "row_attractor": "the index of its attractor in its row's list of the sidecar's row_attractors; empty if it escaped",
            "escape_time [time]": "empty unless it escaped (every digit: the merge computes with it)",
            "settled_after [forcing periods]": "periods until the cell repeated, escaped, or max_periods",
        })
    },
    grid: |s| Some((axis_of(&s["y0"])?.count, axis_of(&s["v0"])?.count)),
    check_rows,
    plot: None,
};

/// An axis for a tile's settings.
fn axis_json(a: &Axis) -> Value {
    json!({ "from": a.from, "to": a.to, "count": a.count })
}

/// An axis from a tile's settings.
fn axis_of(v: &Value) -> Option<Axis> {
    Axis::linear(
        v["from"].as_f64()?,
        v["to"].as_f64()?,
        v["count"].as_u64()? as usize,
    )
    .ok()
}

/// Every field of the map's settings, for a tile.
fn mapping_settings(m: &Mapping) -> Value {
    json!({
        "transient": m.transient, "max_periods": m.max_periods, "max_period": m.max_period,
        "confirmations": m.confirmations, "tolerance": m.tolerance, "record": m.record,
        "refine": m.refine,
    })
}

/// The map's settings from a tile's.
fn mapping_of(v: &Value) -> Option<Mapping> {
    let int = |k: &str| v[k].as_u64().and_then(|x| u32::try_from(x).ok());
    Some(Mapping {
        transient: int("transient")?,
        max_periods: int("max_periods")?,
        max_period: int("max_period")?,
        confirmations: int("confirmations")?,
        tolerance: v["tolerance"].as_f64()?,
        record: int("record")?,
        refine: int("refine")?,
    })
}

/// Runs one tile of `roadchaos basin --attractors --tile i/n --out DIR`: skipped if the folder
/// holds it whole and made with these settings, refused if it was made with others (unless
/// `--overwrite`) or another process holds it.
pub fn run(args: &BasinArgs) -> Result<(), CliError> {
    super::refuse_given(
        &[
            (
                "--attractors FILE",
                matches!(args.attractors, Some(Some(_))),
            ),
            ("--plot", args.plot.is_some()),
            ("--check-step", args.check_step),
            ("--check-runs", args.check_runs.is_some()),
            ("--shocks", args.shocks),
            ("--entropy-box", args.entropy_box.is_some()),
            ("--wada-radius", args.wada_radius.is_some()),
            ("--along-a", args.along_a.is_some()),
            ("--along-omega", args.along_omega.is_some()),
            ("--match-distance", args.match_distance.is_some()),
            ("--samples", args.samples.is_some()),
            ("--seed", args.seed.is_some()),
        ],
        "not an option of a --tile run (the merge writes the table, the map and the measures: roadchaos basin-merge DIR n --plot ... --shocks ...; --check-step maps the whole grid again and runs untiled)",
    )?;
    let spec = args.tile.as_deref().expect("the --tile mode");
    let (ya, va, _) = super::grid(args)?;
    let (mapping, _) = options(args, ya.count.min(va.count))?;
    let (i, n) = tile_of(spec)?;
    if n > ya.count {
        return Err(CliError::usage(format!(
            "--tile {spec}: {n} tiles of {} rows of initial well coordinates would leave tiles empty",
            ya.count
        )));
    }
    let model = args.model.build()?;
    let settings = json!({
        "model": args.model.describe(), "omega": args.omega, "a": args.a,
        "y0": axis_json(&ya), "v0": axis_json(&va), "mapping": mapping_settings(&mapping),
    });
    let tile = Tile::new(&args.out, i, n, &BASIN_TILES, ya.count, settings);
    let cells = tile.rows.len() * va.count;
    check_memory(
        &format!("tile {i} of {n} ({cells} cells)"),
        basin_memory(cells, &mapping, false),
        args.max_memory,
    )?;
    let mut outputs = Outputs::new();
    let Some((planned, _lock)) = tile.plan(&mut outputs, None, args.overwrite)? else {
        return Ok(());
    };
    eprintln!(
        "basin --attractors: tile {i} of {n}, {} x {} = {cells} cells",
        tile.rows.len(),
        va.count
    );
    let q0: Vec<f64> = tile.rows.clone().map(|r| ya.value(r)).collect();
    let p0 = va.values();
    let progress = Progress::new();
    let (csv, row_attractors) = with_model!(model, osc => {
        let rows = with_progress_bar("attractors", &progress, || {
            attractor_rows(osc, args.omega, args.a, &q0, &p0, &mapping, &progress)
        })??;
        (tile_table(&rows, tile.rows.start), rows_json(&rows))
    });
    let text = csv.text();
    let mut sidecar = tile.sidecar(text.as_bytes(), csv.rows());
    sidecar["row_attractors_sha256"] = json!(sha256_hex(row_attractors.to_string().as_bytes()));
    sidecar["row_attractors"] = row_attractors;
    outputs.write(planned.table, text.as_bytes())?;
    outputs.write(planned.sidecar, json_text(&sidecar).as_bytes())?;
    outputs.commit()?;
    Ok(())
}

/// A tile's table: each cell of its rows (the first on grid row `first`) in grid order.
fn tile_table<const N: usize>(rows: &[BasinRow<N>], first: usize) -> Csv {
    let mut csv = Csv::new(&COLUMNS);
    for (r, row) in rows.iter().enumerate() {
        for (c, (label, settled)) in row.labels.iter().zip(&row.settled_after).enumerate() {
            let (k, t) = match label {
                Label::Attractor(k) => (Cell::Int(i64::from(*k)), Cell::Missing),
                Label::Escaped(t) => (Cell::Missing, Cell::Exact(*t)),
            };
            csv.cells(&[
                Cell::Int((first + r) as i64),
                Cell::Int(c as i64),
                k,
                t,
                Cell::Int(i64::from(*settled)),
            ]);
        }
    }
    csv
}

/// Each row's attractors, for a tile's sidecar (their numbers read back bit for bit).
fn rows_json<const N: usize>(rows: &[BasinRow<N>]) -> Value {
    let one = |at: &RowAttractor<N>| {
        json!({
            "period": match at.kind {
                AttractorKind::Periodic(k) => json!(k),
                AttractorKind::Aperiodic => Value::Null,
            },
            "cells": at.cells, "first_cell": at.first_cell, "gap": at.gap,
            "first_points": at.first_points,
            "points": at.points.iter().map(|p| p.to_vec()).collect::<Vec<_>>(),
        })
    };
    rows.iter()
        .map(|r| r.attractors.iter().map(one).collect::<Vec<_>>())
        .collect()
}

/// A row's attractors from a tile's sidecar.
fn attractors_of<const N: usize>(v: &Value) -> Option<Vec<RowAttractor<N>>> {
    let one = |a: &Value| -> Option<RowAttractor<N>> {
        let points = a["points"]
            .as_array()?
            .iter()
            .map(|p| {
                let p = p.as_array().filter(|p| p.len() == N)?;
                let mut x = [0.0; N];
                for (xi, pi) in x.iter_mut().zip(p) {
                    *xi = pi.as_f64()?;
                }
                Some(x)
            })
            .collect::<Option<Vec<_>>>()?;
        Some(RowAttractor {
            kind: match &a["period"] {
                Value::Null => AttractorKind::Aperiodic,
                k => AttractorKind::Periodic(u32::try_from(k.as_u64()?).ok()?),
            },
            points,
            first_points: a["first_points"].as_u64()? as usize,
            cells: a["cells"].as_u64()? as usize,
            first_cell: a["first_cell"].as_u64()? as usize,
            gap: a["gap"].as_f64()?,
        })
    };
    v.as_array()?.iter().map(one).collect()
}

/// A tile's rows: row and column indices of the grid in grid order, an attractor index or an
/// escape time in each, and the periods it took.
fn check_rows(records: &Records, rows: Range<usize>, settings: &Value) -> Result<(), String> {
    let columns = axis_of(&settings["v0"])
        .ok_or("its settings have no valid v0 axis")?
        .count;
    for (k, r) in records.rows.iter().enumerate() {
        let c = &r.cells;
        let line = r.line;
        let at = (rows.start + k / columns, k % columns);
        if c[0] != at.0.to_string() || c[1] != at.1.to_string() {
            return Err(format!(
                "line {line}: not the cell ({}, {}) of the grid",
                at.0, at.1
            ));
        }
        let labelled = c[2].parse::<u32>().is_ok() && c[3].is_empty();
        let escaped = c[2].is_empty() && c[3].parse::<f64>().is_ok_and(f64::is_finite);
        if !(labelled || escaped) || c[4].parse::<u32>().is_err() {
            return Err(format!(
                "line {line}: neither an attractor's index nor an escape time, or no periods"
            ));
        }
    }
    Ok(())
}

/// The tiles' rows: each row's labels and periods from the tables, its attractors from the
/// sidecars (their digests checked).
fn basin_rows<const N: usize>(
    tiles: &[(String, Value)],
    columns: usize,
) -> Result<Vec<BasinRow<N>>, CliError> {
    let mut rows = Vec::new();
    for (i, (body, sidecar)) in tiles.iter().enumerate() {
        let damaged = |why: &str| CliError::input(format!("tile {i}: {why}"));
        let recorded = &sidecar["row_attractors"];
        if sidecar["row_attractors_sha256"].as_str()
            != Some(sha256_hex(recorded.to_string().as_bytes()).as_str())
        {
            return Err(damaged(
                "its row attractors do not match their digest (edited?)",
            ));
        }
        let lists = recorded
            .as_array()
            .ok_or_else(|| damaged("no row attractors"))?;
        let mut lines = body.lines();
        for list in lists {
            let attractors = attractors_of::<N>(list)
                .ok_or_else(|| damaged("a row's attractors are damaged"))?;
            let mut row = BasinRow {
                labels: Vec::new(),
                settled_after: Vec::new(),
                attractors,
            };
            for line in lines.by_ref().take(columns) {
                let c: Vec<&str> = line.split(',').collect();
                row.labels.push(match c[2].parse::<u32>() {
                    Ok(k) => Label::Attractor(k),
                    Err(_) => Label::Escaped(c[3].parse().map_err(|_| damaged("an escape time"))?),
                });
                row.settled_after
                    .push(c[4].parse().map_err(|_| damaged("periods"))?);
            }
            rows.push(row);
        }
        if lines.next().is_some() {
            return Err(damaged("more cells than its rows' attractors say"));
        }
    }
    Ok(rows)
}

/// The options of `roadchaos basin-merge`.
#[derive(Debug, Clone, clap::Args)]
pub struct BasinMergeArgs {
    /// The folder of the tiles (the --out of the tiles' runs).
    pub dir: PathBuf,
    /// Number of tiles.
    pub tiles: usize,
    /// Also draw the basins as an SVG map here (a colour per attractor, escape in grey).
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
    /// Also find each attractor's minimal fatal shock (as `basin --attractors --shocks`).
    #[arg(long)]
    pub shocks: bool,
    /// The side of the basin entropy's boxes, in cells [default: 5, or the grid's shorter side
    /// if smaller].
    #[arg(long)]
    pub entropy_box: Option<usize>,
    /// The distance, in cells, within which the Wada test by merging takes two basins'
    /// boundaries for one [default: 5].
    #[arg(long, allow_hyphen_values = true)]
    pub wada_radius: Option<f64>,
}

/// `roadchaos basin-merge DIR n`: checks every tile as `sweep-merge` does, rebuilds the model
/// from their description, assembles the basins and writes `DIR/basin.csv` (the label grid),
/// its sidecar and `DIR/attractors.csv`, as one `basin --attractors` run would.
pub fn merge(args: &BasinMergeArgs) -> Result<(), CliError> {
    let (dir, n) = (&args.dir, args.tiles);
    tile_count("basin-merge", n)?;
    let labels_path = dir.join("basin.csv");
    let mut outputs = Outputs::new();
    tiles_as_inputs(&mut outputs, dir, n);
    let files = BasinFiles {
        labels: outputs.plan("basin-merge", &labels_path)?,
        sidecar: Some(outputs.plan("basin-merge", &labels_path.with_extension("json"))?),
        attractors: outputs.plan("basin-merge", &dir.join("attractors.csv"))?,
        plot: args
            .plot
            .as_ref()
            .map(|p| outputs.plan_svg("--plot", p))
            .transpose()?,
    };
    let checked = read_tiles(&BASIN_TILES, dir, n)?;
    let s = &checked.settings;
    let what = format!("tile 0 of {n} ({})", dir.display());
    let bad = |why: &str| CliError::input(format!("{what}: {why}"));
    let (Some(ya), Some(va)) = (axis_of(&s["y0"]), axis_of(&s["v0"])) else {
        return Err(bad("no valid axes"));
    };
    let mapping = mapping_of(&s["mapping"]).ok_or_else(|| bad("no valid mapping"))?;
    let (omega, a) = (s["omega"].as_f64(), s["a"].as_f64());
    let (Some(omega), Some(a)) = (omega, a) else {
        return Err(bad("no forcing"));
    };
    let model_args = ModelArgs::from_description(&s["model"], &what)?;
    let model = model_args.build()?;
    let shorter = ya.count.min(va.count);
    let settings = Settings {
        entropy_box: args.entropy_box.unwrap_or(shorter.min(5)),
        wada_radius: args.wada_radius.unwrap_or(5.0),
    };
    super::attractors::check_settings(&settings, shorter)?;
    let report = Report {
        model: &model_args,
        settings,
        shocks: args.shocks,
        plot: args.plot.is_some(),
    };
    let (q0, p0) = (ya.values(), va.values());
    let progress = Progress::new();
    let written = with_model!(model, osc => {
        let rows = basin_rows(&checked.tiles, va.count)?;
        let b = with_progress_bar("rest state, exponents", &progress, || {
            assemble_basin(osc, omega, a, (&q0, &p0), rows, &mapping, &progress)
        })?
        .map_err(|e| match e {
            ExperimentError::DoesNotFit { name: "rows", .. } => {
                bad(&format!("its rows do not assemble: {e}"))
            }
            e => CliError::from(e),
        })?;
        results(osc, &b, &report, None, &progress)?
    });
    let mut sidecar = json!({
        "generated_by": "roadchaos basin-merge",
        "attractors_table": dir.join("attractors.csv").display().to_string(),
        "tiles": n,
    });
    written.write(
        outputs,
        &files,
        &mut sidecar,
        &report,
        &mapping,
        (ya.count, va.count),
    )?;
    eprintln!(
        "basin-merge: {n} tiles merged into {}",
        labels_path.display()
    );
    Ok(())
}
