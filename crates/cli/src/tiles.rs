//! Tiles of a grid run (`roadchaos sweep`, `roadchaos escape-map`): what a tile records (the
//! settings that made it, their SHA-256, the SHA-256 and row count of its CSV, a format
//! version), the lock that keeps two processes off one tile, and the merge (`sweep-merge`,
//! `escape-map-merge`), which checks every tile before it writes the merged table. What
//! differs between the runs — the table's columns, how its rows lie on the grid, the plot —
//! is a [`TileKind`].
//!
//! A tile is `tile-IIII-of-NNNN.csv` with its sidecar `tile-IIII-of-NNNN.json`. The CSV is made
//! visible first and the sidecar last, so a sidecar whose digest matches its CSV marks a whole
//! tile; anything else is an unfinished or damaged tile, recomputed by a rerun.

use std::fs;
use std::ops::Range;
use std::path::{Path, PathBuf};

use roadchaos_escape::{Axis, Class, RunLength};
use roadchaos_files::plot::{Axes, class_raster_of_rows, svg_layers};
use roadchaos_files::{
    OutputId, Outputs, Records, SWEEP_COLUMNS, json_text, read_written, sha256_hex,
};
use serde_json::{Value, json};

use crate::error::CliError;

/// The version of the tile format: a tile of another version is never skipped or merged.
pub const FORMAT_VERSION: u64 = 3;

/// What a kind of tiled run puts in its tiles: its name (the command, and the merged files'
/// stem), its table's columns, where its rows lie on the grid, and its merged plot.
pub struct TileKind {
    /// `sweep` or `escape-map`.
    pub name: &'static str,
    /// The table's header.
    pub columns: &'static [&'static str],
    /// What each column holds, for the sidecars.
    pub columns_doc: fn() -> Value,
    /// From a tile's settings: the rows of the tiling (split into tiles) and the table rows
    /// per tiling row; `None` for settings without a valid grid.
    pub grid: fn(&Value) -> Option<(usize, usize)>,
    /// Checks that a tile's table rows (`records`, its tiling rows `rows`) lie on the grid of
    /// `settings` in grid order, cell by cell; an error says which line and why.
    pub check_rows: fn(&Records, Range<usize>, &Value) -> Result<(), String>,
    /// The merged table as an SVG plot.
    pub plot: fn(&str, usize, &Value) -> Result<String, CliError>,
}

/// The tiles of `roadchaos sweep`.
pub const SWEEP: TileKind = TileKind {
    name: "sweep",
    columns: &SWEEP_COLUMNS,
    columns_doc,
    grid: |s| Some((axis_of(s, "omega")?.count, axis_of(s, "a")?.count)),
    check_rows: check_sweep_rows,
    plot: merged_map,
};

/// The settings of a sweep tile (without the tiling, which [`Tile::new`] adds).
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

/// The rows of ω of tile `i` of `n`.
pub fn rows_of_tile(rows: usize, i: usize, n: usize) -> Range<usize> {
    // in u128: rows × (i + 1) cannot overflow, and the quotient is at most rows
    let at = |k: usize| (rows as u128 * k as u128 / n as u128) as usize;
    at(i)..at(i + 1)
}

/// The file of tile `i` of `n`.
pub fn tile_path(out: &Path, i: usize, n: usize) -> PathBuf {
    out.join(format!("tile-{i:04}-of-{n:04}.csv"))
}

fn axis_json(a: &Axis, spacing: &str) -> Value {
    json!({ "from": a.from, "to": a.to, "count": a.count, "spacing": spacing })
}

/// One tile of a grid run: where it goes and the settings that make it.
pub struct Tile {
    out: PathBuf,
    index: usize,
    of: usize,
    kind: &'static TileKind,
    /// Its rows of the tiling.
    pub rows: Range<usize>,
    /// Everything that determines its numbers (and the tiling).
    settings: Value,
}

/// The files of one run of a tile, planned by [`Tile::plan`].
pub struct TileOutputs {
    /// The tile's table.
    pub table: OutputId,
    /// Its sidecar.
    pub sidecar: OutputId,
    /// The map of `--plot`, if given.
    pub plot: Option<OutputId>,
}

/// What the folder holds of a tile.
enum Existing {
    /// Nothing, or an unfinished or damaged tile: compute it.
    Missing,
    /// A whole tile made with these settings: skip it.
    Whole,
    /// A tile made with other settings: which ones differ.
    OtherSettings(String),
}

impl Tile {
    /// Tile `index` of `of` of a run of `kind` with `settings` (an object, to which the format
    /// version and the tiling are added) over a grid of `rows` tiling rows.
    pub fn new(
        out: &Path,
        index: usize,
        of: usize,
        kind: &'static TileKind,
        rows: usize,
        mut settings: Value,
    ) -> Self {
        settings["format_version"] = json!(FORMAT_VERSION);
        settings["tiles"] = json!(of);
        Self {
            out: out.to_path_buf(),
            index,
            of,
            kind,
            rows: rows_of_tile(rows, index, of),
            settings,
        }
    }

    /// The tile's CSV.
    pub fn csv_path(&self) -> PathBuf {
        tile_path(&self.out, self.index, self.of)
    }

    /// The tile's sidecar.
    pub fn sidecar_path(&self) -> PathBuf {
        self.csv_path().with_extension("json")
    }

    fn lock_path(&self) -> PathBuf {
        self.out
            .join(format!(".tile-{:04}-of-{:04}.lock", self.index, self.of))
    }

    /// The SHA-256 of the settings (serde_json writes object keys sorted: the same settings
    /// give the same text).
    fn settings_sha256(&self) -> String {
        sha256_hex(self.settings.to_string().as_bytes())
    }

    /// The sidecar of this tile with `csv` as its table of `rows` rows.
    pub fn sidecar(&self, csv: &[u8], rows: usize) -> Value {
        json!({
            "generated_by": format!("roadchaos {}", self.kind.name),
            "program": crate::provenance::program(),
            "format_version": FORMAT_VERSION,
            "settings": self.settings,
            "settings_sha256": self.settings_sha256(),
            "tile": { "index": self.index, "of": self.of, "grid_rows": [self.rows.start, self.rows.end] },
            "rows": rows,
            "csv_sha256": sha256_hex(csv),
            "columns": (self.kind.columns_doc)(),
        })
    }

    /// Plans this tile's table and sidecar (`--out`) and the map `plot` (`--plot`) in
    /// `outputs`, before any work, then [claims](Self::claim) the tile: `None` where it is
    /// skipped.
    pub fn plan(
        &self,
        outputs: &mut Outputs,
        plot: Option<&Path>,
        overwrite: bool,
    ) -> Result<Option<(TileOutputs, TileLock)>, CliError> {
        let planned = TileOutputs {
            table: outputs.plan("--out", &self.csv_path())?,
            sidecar: outputs.plan("--out", &self.sidecar_path())?,
            plot: plot.map(|p| outputs.plan("--plot", p)).transpose()?,
        };
        Ok(self.claim(overwrite)?.map(|lock| (planned, lock)))
    }

    /// Takes this tile's lock and decides whether to compute it: `None` (said on stderr) if the
    /// folder holds it whole and made with these settings, the lock if it is missing,
    /// unfinished or damaged (or made with other settings and `overwrite`), a conflict if it
    /// was made with other settings or another process holds it.
    pub fn claim(&self, overwrite: bool) -> Result<Option<TileLock>, CliError> {
        let lock = TileLock::acquire(self)?;
        match self.existing() {
            Existing::Whole => {
                eprintln!(
                    "{} exists with these settings, skipped",
                    self.csv_path().display()
                );
                Ok(None)
            }
            Existing::OtherSettings(diff) if !overwrite => Err(CliError::conflict(format!(
                "{} was made with other settings ({diff}); use another --out, remove the tile, or give --overwrite",
                self.csv_path().display()
            ))),
            _ => Ok(Some(lock)),
        }
    }

    /// What the folder holds of this tile.
    fn existing(&self) -> Existing {
        let Ok(text) = fs::read_to_string(self.sidecar_path()) else {
            return Existing::Missing;
        };
        let Ok(side) = serde_json::from_str::<Value>(&text) else {
            return Existing::Missing;
        };
        if side["settings_sha256"].as_str() != Some(self.settings_sha256().as_str()) {
            return match side.get("settings") {
                Some(theirs) => Existing::OtherSettings(differences(theirs, &self.settings)),
                None => Existing::OtherSettings("an older tile format".into()),
            };
        }
        match fs::read(self.csv_path()) {
            Ok(csv) if side["csv_sha256"].as_str() == Some(sha256_hex(&csv).as_str()) => {
                Existing::Whole
            }
            _ => Existing::Missing,
        }
    }
}

/// The keys (dotted paths) in which two settings differ, with both values.
fn differences(theirs: &Value, ours: &Value) -> String {
    fn walk(prefix: &str, a: &Value, b: &Value, out: &mut Vec<String>) {
        match (a, b) {
            (Value::Object(x), Value::Object(y)) => {
                let keys: std::collections::BTreeSet<&String> = x.keys().chain(y.keys()).collect();
                for k in keys {
                    let p = if prefix.is_empty() {
                        k.clone()
                    } else {
                        format!("{prefix}.{k}")
                    };
                    walk(
                        &p,
                        x.get(k).unwrap_or(&Value::Null),
                        y.get(k).unwrap_or(&Value::Null),
                        out,
                    );
                }
            }
            _ if a != b => out.push(format!("{prefix}: {a} there, {b} here")),
            _ => {}
        }
    }
    let mut out = Vec::new();
    walk("", theirs, ours, &mut out);
    out.join("; ")
}

/// An exclusive lock on a tile (an OS file lock on a hidden lock file, released when the
/// process ends, however it ends). Dropping it removes the lock file, and the output folder if
/// taking the lock created it and nothing else was put there.
pub struct TileLock {
    _file: fs::File,
    path: PathBuf,
    created: Option<PathBuf>,
}

impl TileLock {
    /// Takes the tile's lock, or says which file another process holds.
    pub fn acquire(tile: &Tile) -> Result<Self, CliError> {
        let path = tile.lock_path();
        let created = (!tile.out.exists()).then(|| tile.out.clone());
        fs::create_dir_all(&tile.out)
            .map_err(|e| CliError::output(format!("--out {}: {e}", tile.out.display())))?;
        let f = fs::OpenOptions::new()
            .create(true)
            .truncate(false)
            .write(true)
            .open(&path)
            .map_err(|e| CliError::output(format!("{}: {e}", path.display())))?;
        match f.try_lock() {
            Ok(()) => {
                // a holder killed while staging its files left them behind: only a holder of
                // this lock writes them, so they are stale now
                remove_staged(&tile.out, &[tile.csv_path(), tile.sidecar_path()]);
                Ok(Self {
                    _file: f,
                    path,
                    created,
                })
            }
            Err(fs::TryLockError::WouldBlock) => Err(CliError::conflict(format!(
                "tile {} of {} is being computed by another process (it holds {})",
                tile.index,
                tile.of,
                path.display()
            ))),
            Err(fs::TryLockError::Error(e)) => Err(CliError::output(format!(
                "{}: cannot lock: {e}",
                path.display()
            ))),
        }
    }
}

/// Removes the hidden staged copies (`.NAME.*.tmp`, see `roadchaos_files::Outputs`) of
/// `targets` from `dir`.
fn remove_staged(dir: &Path, targets: &[PathBuf]) {
    let Ok(entries) = fs::read_dir(dir) else {
        return;
    };
    let prefixes: Vec<String> = targets
        .iter()
        .filter_map(|t| t.file_name())
        .map(|n| format!(".{}.", n.to_string_lossy()))
        .collect();
    for e in entries.flatten() {
        let name = e.file_name();
        let name = name.to_string_lossy();
        if name.ends_with(".tmp") && prefixes.iter().any(|p| name.starts_with(p.as_str())) {
            let _ = fs::remove_file(e.path());
        }
    }
}

impl Drop for TileLock {
    fn drop(&mut self) {
        let _ = fs::remove_file(&self.path);
        if let Some(dir) = &self.created {
            let _ = fs::remove_dir(dir);
        }
    }
}

/// What each column of a sweep table holds, for the sidecars.
pub fn columns_doc() -> Value {
    json!({
        "class": "periodic, quasi-periodic, chaotic, escaped or undecided: chaotic if lambda > 0.01 and K > 0.5, periodic if lambda < -1e-3, else quasi-periodic",
        "class_code": "0 periodic, 1 quasi-periodic, 2 chaotic, 3 escaped, 4 undecided",
        "escape_time [time]": "time of escape from rest; empty if the orbit stayed",
        "lyapunov [1/time]": "largest Lyapunov exponent (Benettin over the second half, or the Floquet exponent of a settled periodic orbit); empty for escaped or undecided points",
        "zero_one_K [1]": "0-1 test K on once-per-period samples of the second half; empty where not computed (settled periodic orbits, escaped points)",
        "period [forcing periods]": "period of an orbit found settled before the end of the run; empty otherwise",
        "settled_at [time]": "time at which the orbit was found to repeat; empty otherwise",
    })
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

/// A tile's sidecar, checked against its kind and its place in the tiling:
/// `(settings, rows, csv digest)`.
fn read_sidecar(
    kind: &TileKind,
    out: &Path,
    i: usize,
    n: usize,
) -> Result<(Value, usize, String), CliError> {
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
    Ok((settings, rows, csv_sha))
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

/// A sweep tile's rows: ω and a equal to the axes' values in grid order, the class label and
/// code consistent.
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
        let class = Class::ALL.iter().find(|cl| cl.label() == c[2]);
        if class.is_none_or(|cl| c[3] != cl.code().to_string()) {
            return Err(format!(
                "line {}: class {:?} with code {:?}",
                r.line, c[2], c[3]
            ));
        }
    }
    Ok(())
}

/// `roadchaos sweep-merge DIR N` (and `escape-map-merge`, by `kind`): checks that every tile
/// `0..N` is present exactly once, whole (its CSV's digest and row count as its sidecar says),
/// made with the same settings as tile 0, every row on its grid point in grid order; that no
/// tile of another tiling is in the folder; then writes `NAME.csv` (rows in grid order) and
/// `NAME.json`, and with `plot` the merged table's plot there.
pub fn merge(
    kind: &TileKind,
    out: &Path,
    n: usize,
    plot: Option<&Path>,
) -> Result<PathBuf, CliError> {
    let command = format!("{}-merge", kind.name);
    if n == 0 {
        return Err(CliError::usage(format!(
            "{command}: the number of tiles must be >= 1"
        )));
    }
    let path = out.join(format!("{}.csv", kind.name));
    let mut outputs = Outputs::new();
    let csv_id = outputs.plan(&command, &path)?;
    let json_id = outputs.plan(&command, &path.with_extension("json"))?;
    let plot_id = plot.map(|p| outputs.plan("--plot", p)).transpose()?;
    let mut body = kind.columns.join(",");
    body.push('\n');
    let mut first: Option<Value> = None;
    for i in 0..n {
        let p = tile_path(out, i, n);
        let what = format!("tile {i} of {n} ({})", p.display());
        let bytes = fs::read(&p).map_err(|e| {
            CliError::input(format!("tile {i} of {n} missing ({}): {e}", p.display()))
        })?;
        let (settings, rows, csv_sha) = read_sidecar(kind, out, i, n)?;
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
        for line in text.lines().skip(1) {
            body.push_str(line);
            body.push('\n');
        }
    }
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
    let mut sidecar = json!({
        "generated_by": format!("roadchaos {command}"),
        "program": crate::provenance::program(),
        "settings": first.unwrap_or_default(),
        "tiles": n,
        "csv_sha256": sha256_hex(body.as_bytes()),
        "columns": (kind.columns_doc)(),
    });
    sidecar["rows"] = json!(body.lines().count() - 1);
    outputs.write(csv_id, body.as_bytes())?;
    outputs.write(json_id, json_text(&sidecar).as_bytes())?;
    if let Some(id) = plot_id {
        let settings = sidecar["settings"].clone();
        outputs.write(id, (kind.plot)(&body, n, &settings)?.as_bytes())?;
    }
    outputs.commit()?;
    Ok(path)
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
