//! The tiles of `roadchaos sweep`: a sweep's settings, its rows on the (ω, a) grid, and the
//! merged map.

use std::ops::Range;

use roadchaos_escape::{Axis, RunLength};
use roadchaos_files::plot::{Axes, class_raster_of_rows, svg_layers};
use roadchaos_files::{Records, SWEEP_COLUMNS, read_written};
use serde_json::{Value, json};

use super::TileKind;
use crate::error::CliError;

/// The tiles of `roadchaos sweep`.
pub const SWEEP: TileKind = TileKind {
    name: "sweep",
    columns: &SWEEP_COLUMNS,
    columns_doc: roadchaos_files::sweep_columns_doc,
    grid: |s| Some((axis_of(s, "omega")?.count, axis_of(s, "a")?.count)),
    check_rows: check_sweep_rows,
    plot: Some(merged_map),
};

/// The settings of a sweep tile (without the tiling, which [`Tile::new`](super::Tile::new) adds).
pub fn sweep_settings(
    omega: &Axis,
    a: &Axis,
    model: &Value,
    time: f64,
    length: RunLength,
) -> Value {
    json!({
        "model": model,
        "omega": axis_json(omega, "linear"),
        "a": axis_json(a, "logarithmic"),
        "time": time,
        "run_length": match length {
            RunLength::Full => json!("full"),
            RunLength::Settling(s) => json!({ "settling": {
                "tolerance": s.tolerance, "max_period": s.max_period,
                "confirmations": s.confirmations, "min_periods": s.min_periods,
            } }),
        },
    })
}

fn axis_json(a: &Axis, spacing: &str) -> Value {
    json!({ "from": a.from, "to": a.to, "count": a.count, "spacing": spacing })
}

/// An axis from a sidecar's settings.
fn axis_of(v: &Value, name: &str) -> Option<Axis> {
    let a = &v[name];
    let axis = Axis::linear(
        a["from"].as_f64()?,
        a["to"].as_f64()?,
        a["count"].as_u64()? as usize,
    )
    .ok()?;
    match a["spacing"].as_str()? {
        "linear" => Some(axis),
        "logarithmic" => axis
            .with_spacing(roadchaos_escape::Spacing::Logarithmic)
            .ok(),
        _ => None,
    }
}

/// A sweep tile's rows: ω and a equal to the axes' values in grid order, the other cells an
/// outcome whose class is the row's ([`roadchaos_files::sweep_row_outcome`]).
fn check_sweep_rows(records: &Records, rows: Range<usize>, settings: &Value) -> Result<(), String> {
    let (Some(omega), Some(a)) = (axis_of(settings, "omega"), axis_of(settings, "a")) else {
        return Err("its settings have no valid axes".into());
    };
    let fmt = |v: f64| format!("{v:.10e}");
    for (k, r) in records.rows.iter().enumerate() {
        let (w, amp) = (omega.value(rows.start + k / a.count), a.value(k % a.count));
        let c = &r.cells;
        if c[0] != fmt(w) || c[1] != fmt(amp) {
            return Err(format!(
                "line {}: (omega, a) = ({}, {}) where the grid has ({}, {}): a missing, extra, duplicated or reordered row",
                r.line,
                c[0],
                c[1],
                fmt(w),
                fmt(amp)
            ));
        }
        roadchaos_files::sweep_row_outcome(&c[2..]).map_err(|e| format!("line {}: {e}", r.line))?;
    }
    Ok(())
}

/// The merged sweep's classes as an SVG map (the rows were checked to lie on the grid), its
/// amplitude named as `sweep --plot` names it for the model the tiles' settings record.
fn merged_map(body: &str, n: usize, settings: &Value) -> Result<String, CliError> {
    // the one reader of the tables the shells wrote, not a second splitter
    let records =
        read_written(body.as_bytes()).map_err(|e| CliError::input(format!("sweep.csv: {e}")))?;
    let rows: Vec<(f64, f64, &str)> = records
        .rows
        .iter()
        .map(|r| {
            let number = |k: usize| r.cells.get(k).and_then(|c| c.parse::<f64>().ok());
            match (number(0), number(1), r.cells.get(2)) {
                (Some(w), Some(a), Some(class)) => Ok((w, a, class.as_str())),
                _ => Err(CliError::input(format!(
                    "sweep.csv, line {}: a row without ω, a and class",
                    r.line
                ))),
            }
        })
        .collect::<Result<_, _>>()?;
    let raster = class_raster_of_rows(&rows).map_err(CliError::compute)?;
    let title = format!("Classes from rest, {n} tiles merged");
    let axes = Axes {
        title: &title,
        x: "forcing frequency ω",
        y: crate::models::amplitude_label(settings["model"]["model"].as_str().unwrap_or_default()),
        log_x: false,
        log_y: true,
    };
    svg_layers(&axes, Some(&raster), &[]).map_err(CliError::compute)
}
