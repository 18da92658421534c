//! `sweep-merge` and `escape-map-merge`: every tile's sidecar and table checked (format,
//! settings, digests, rows on the grid) before the merged table is written.

use std::fs;
use std::ops::Range;
use std::path::{Path, PathBuf};

use roadchaos_files::{Outputs, json_text, read_written, sha256_hex};
use serde_json::{Value, json};

use super::{FORMAT_VERSION, MAX_TILES, TileKind, differences, rows_of_tile, tile_path};
use crate::error::CliError;

/// A tile's sidecar, checked against its kind and its place in the tiling:
/// `(settings, rows, csv digest, the sidecar)`.
fn read_sidecar(
    kind: &TileKind,
    out: &Path,
    i: usize,
    n: usize,
) -> Result<(Value, usize, String, Value), CliError> {
    let side = tile_path(out, i, n).with_extension("json");
    let what = || format!("tile {i} of {n} ({})", side.display());
    let text = fs::read_to_string(&side)
        .map_err(|e| CliError::input(format!("{}: sidecar missing: {e}", what())))?;
    let v: Value = serde_json::from_str(&text)
        .map_err(|e| CliError::input(format!("{}: sidecar damaged: {e}", what())))?;
    let by = v["generated_by"].as_str().unwrap_or_default();
    if by != format!("roadchaos {}", kind.name) {
        return Err(CliError::input(format!(
            "{}: made by {by:?}, not by roadchaos {}: merge it with `{by}-merge`",
            what(),
            kind.name
        )));
    }
    if v["format_version"].as_u64() != Some(FORMAT_VERSION) {
        return Err(CliError::input(format!(
            "{}: not a tile of format version {FORMAT_VERSION}; rerun the {}",
            what(),
            kind.name
        )));
    }
    let settings = v["settings"].clone();
    let sha = v["settings_sha256"].as_str().unwrap_or_default();
    if sha != sha256_hex(settings.to_string().as_bytes()) {
        return Err(CliError::input(format!(
            "{}: its settings do not match their digest (edited?)",
            what()
        )));
    }
    let expect = (kind.grid)(&settings).map(|(rows, _)| rows_of_tile(rows, i, n));
    let t = &v["tile"];
    let ok = t["index"].as_u64() == Some(i as u64)
        && t["of"].as_u64() == Some(n as u64)
        && settings["tiles"].as_u64() == Some(n as u64)
        && expect.as_ref().is_some_and(|r| {
            t["grid_rows"][0].as_u64() == Some(r.start as u64)
                && t["grid_rows"][1].as_u64() == Some(r.end as u64)
        });
    if !ok {
        return Err(CliError::input(format!(
            "{}: its sidecar is not this tile's",
            what()
        )));
    }
    let rows = v["rows"].as_u64().unwrap_or(u64::MAX) as usize;
    let csv_sha = v["csv_sha256"].as_str().unwrap_or_default().to_owned();
    Ok((settings, rows, csv_sha, v))
}

/// Checks one tile's table: the kind's header, `rows` tiling rows of `per_row` table rows,
/// then the kind's own check of the cells.
fn check_table(
    kind: &TileKind,
    what: &str,
    bytes: &[u8],
    rows: Range<usize>,
    per_row: usize,
    settings: &Value,
) -> Result<(), CliError> {
    let damaged = |why: String| CliError::input(format!("{what} damaged: {why}"));
    let records = read_written(bytes).map_err(|e| damaged(e.to_string()))?;
    let header: Vec<&str> = records
        .header
        .iter()
        .flatten()
        .map(String::as_str)
        .collect();
    if header != kind.columns {
        return Err(damaged(format!(
            "line 1 is not the {} header ({header:?})",
            kind.name
        )));
    }
    let want = rows.len() * per_row;
    if records.rows.len() != want {
        return Err(damaged(format!(
            "{} rows, the tile has {want} ({} x {per_row})",
            records.rows.len(),
            rows.len(),
        )));
    }
    (kind.check_rows)(&records, rows, settings).map_err(damaged)
}

/// The tiles `0..n` of a run, checked: the settings they share, and each tile's table (its
/// lines after the header, in grid order) and sidecar.
pub struct CheckedTiles {
    /// The settings of every tile (the same).
    pub settings: Value,
    /// Each tile's table and sidecar, in tile order.
    pub tiles: Vec<(String, Value)>,
}

/// `n` as a number of tiles for `command`.
pub fn tile_count(command: &str, n: usize) -> Result<(), CliError> {
    if n == 0 || n > MAX_TILES {
        return Err(CliError::usage(format!(
            "{command}: the number of tiles must lie in [1, {MAX_TILES}], got {n}"
        )));
    }
    Ok(())
}

/// Marks the tiles `0..n` in `out` and their sidecars as inputs of `outputs`: no output may
/// replace one.
pub fn tiles_as_inputs(outputs: &mut Outputs, out: &Path, n: usize) {
    for i in 0..n {
        let tile = tile_path(out, i, n);
        outputs.input(&tile);
        outputs.input(&tile.with_extension("json"));
    }
}

/// Checks that every tile `0..n` of `kind` is present exactly once, whole (its CSV's digest
/// and row count as its sidecar says), made with the same settings as tile 0, every row on its
/// grid point in grid order, and that no tile of another tiling is in the folder.
pub fn read_tiles(kind: &TileKind, out: &Path, n: usize) -> Result<CheckedTiles, CliError> {
    let command = format!("{}-merge", kind.name);
    let mut first: Option<Value> = None;
    let mut tiles = Vec::with_capacity(n);
    for i in 0..n {
        let p = tile_path(out, i, n);
        let what = format!("tile {i} of {n} ({})", p.display());
        let bytes = fs::read(&p).map_err(|e| {
            CliError::input(format!("tile {i} of {n} missing ({}): {e}", p.display()))
        })?;
        let (settings, rows, csv_sha, sidecar) = read_sidecar(kind, out, i, n)?;
        match &first {
            Some(f) if *f != settings => {
                return Err(CliError::input(format!(
                    "{what} was made with other settings than tile 0 ({})",
                    differences(f, &settings)
                )));
            }
            Some(_) => {}
            None => first = Some(settings.clone()),
        }
        if sha256_hex(&bytes) != csv_sha {
            return Err(CliError::input(format!(
                "{what} damaged: its CSV is not the one its sidecar records (SHA-256 differs)"
            )));
        }
        let Some((grid_rows, per_row)) = (kind.grid)(&settings) else {
            return Err(CliError::input(format!(
                "{what}: its sidecar has no valid grid"
            )));
        };
        if n > grid_rows {
            return Err(CliError::usage(format!(
                "{command}: {n} tiles of {grid_rows} grid rows"
            )));
        }
        let range = rows_of_tile(grid_rows, i, n);
        if rows != range.len() * per_row {
            return Err(CliError::input(format!(
                "{what}: its sidecar says {rows} rows, the tile has {}",
                range.len() * per_row
            )));
        }
        check_table(kind, &what, &bytes, range, per_row, &settings)?;
        let text =
            String::from_utf8(bytes).map_err(|_| CliError::input(format!("{what}: not UTF-8")))?;
        let body = text
            .split_once('\n')
            .map_or("", |(_, rest)| rest)
            .to_owned();
        tiles.push((body, sidecar));
    }
    no_other_tiling(out, n)?;
    Ok(CheckedTiles {
        settings: first.unwrap_or_default(),
        tiles,
    })
}

/// Refuses a folder that holds tiles of another tiling than `n`.
fn no_other_tiling(out: &Path, n: usize) -> Result<(), CliError> {
    let others: Vec<String> = fs::read_dir(out)
        .map_err(|e| CliError::input(format!("{}: {e}", out.display())))?
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|name| {
            name.starts_with("tile-")
                && (name.ends_with(".csv") || name.ends_with(".json"))
                && !(0..n).any(|i| {
                    let p = tile_path(out, i, n);
                    let stem = p.file_stem().map(|s| s.to_string_lossy().into_owned());
                    stem.is_some_and(|s| {
                        *name == format!("{s}.csv") || *name == format!("{s}.json")
                    })
                })
        })
        .collect();
    if !others.is_empty() {
        return Err(CliError::input(format!(
            "{}: files of another tiling ({}); move them away before merging {n} tiles",
            out.display(),
            others.join(", ")
        )));
    }
    Ok(())
}

/// `roadchaos sweep-merge DIR N` (and `escape-map-merge`, by `kind`): checks the tiles as
/// [`read_tiles`] says, then writes `NAME.csv` (rows in grid order) and `NAME.json`, and with
/// `plot` the merged table's plot there.
pub fn merge(
    kind: &TileKind,
    out: &Path,
    n: usize,
    plot: Option<&Path>,
) -> Result<PathBuf, CliError> {
    let command = format!("{}-merge", kind.name);
    tile_count(&command, n)?;
    let path = out.join(format!("{}.csv", kind.name));
    let mut outputs = Outputs::new();
    tiles_as_inputs(&mut outputs, out, n);
    let csv_id = outputs.plan(&command, &path)?;
    let json_id = outputs.plan(&command, &path.with_extension("json"))?;
    let plot_id = plot.map(|p| outputs.plan_svg("--plot", p)).transpose()?;
    let draw = match (plot_id, kind.plot) {
        (None, _) => None,
        (Some(id), Some(draw)) => Some((id, draw)),
        (Some(_), None) => {
            return Err(CliError::usage(format!("--plot: {command} draws no map")));
        }
    };
    let checked = read_tiles(kind, out, n)?;
    let mut body = kind.columns.join(",");
    body.push('\n');
    for (lines, _) in &checked.tiles {
        body.push_str(lines);
    }
    let mut sidecar = json!({
        "generated_by": format!("roadchaos {command}"),
        "program": crate::provenance::program(),
        "settings": checked.settings,
        "tiles": n,
        "csv_sha256": sha256_hex(body.as_bytes()),
        "columns": (kind.columns_doc)(),
    });
    sidecar["rows"] = json!(body.lines().count() - 1);
    outputs.write(csv_id, body.as_bytes())?;
    outputs.write(json_id, json_text(&sidecar).as_bytes())?;
    if let Some((id, draw)) = draw {
        let settings = sidecar["settings"].clone();
        outputs.write(id, draw(&body, n, &settings)?.as_bytes())?;
    }
    outputs.commit()?;
    Ok(path)
}
