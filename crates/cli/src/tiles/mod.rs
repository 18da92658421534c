//! Tiles of a grid run (`roadchaos sweep`, `roadchaos escape-map`, `roadchaos basin
//! --attractors`): what a tile records (the settings that made it, their SHA-256, the SHA-256
//! and row count of its CSV, a format version), the lock that keeps two processes off one
//! tile, and the merge (`sweep-merge`, `escape-map-merge`; `basin-merge` checks its tiles here
//! too), which checks every tile before it writes the merged table. What differs between the
//! runs — the table's columns, how its rows lie on the grid, the plot — is a [`TileKind`].
//!
//! A tile is `tile-IIII-of-NNNN.csv` with its sidecar `tile-IIII-of-NNNN.json`. The CSV is made
//! visible first and the sidecar last, so a sidecar whose digest matches its CSV marks a whole
//! tile; anything else is an unfinished or damaged tile, recomputed by a rerun.

use std::fs;
use std::ops::Range;
use std::path::{Path, PathBuf};

use roadchaos_files::{OutputId, Outputs, Records, sha256_hex};
use serde_json::{Value, json};

use crate::error::CliError;

mod lock;
mod merge;
mod sweep;

pub use lock::TileLock;
pub use merge::{merge, read_tiles, tile_count, tiles_as_inputs};
pub use sweep::{SWEEP, sweep_settings};

/// The version of the tile format: a tile of another version is never skipped or merged.
pub const FORMAT_VERSION: u64 = 3;

/// Draws a merged table (its text, the number of tiles, the settings) as an SVG plot.
pub type MergedPlot = fn(&str, usize, &Value) -> Result<String, CliError>;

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
    /// The merged table as an SVG plot (`None` for a kind whose merge draws its own).
    pub plot: Option<MergedPlot>,
}

/// The rows of ω of tile `i` of `n`.
pub fn rows_of_tile(rows: usize, i: usize, n: usize) -> Range<usize> {
    // in u128: rows × (i + 1) cannot overflow, and the quotient is at most rows
    let at = |k: usize| (rows as u128 * k as u128 / n as u128) as usize;
    at(i)..at(i + 1)
}

/// The file name of tile `i` of `n`.
fn tile_name(i: usize, n: usize) -> String {
    format!("tile-{i:04}-of-{n:04}.csv")
}

/// The file of tile `i` of `n`.
pub fn tile_path(out: &Path, i: usize, n: usize) -> PathBuf {
    out.join(tile_name(i, n))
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
    /// skipped. A whole tile asked for a plot is computed again (the same bytes) so that the
    /// plot is drawn.
    pub fn plan(
        &self,
        outputs: &mut Outputs,
        plot: Option<&Path>,
        overwrite: bool,
    ) -> Result<Option<(TileOutputs, TileLock)>, CliError> {
        let planned = TileOutputs {
            table: outputs.plan_in_folder("--out", &self.out, &tile_name(self.index, self.of))?,
            sidecar: outputs.plan("--out", &self.sidecar_path())?,
            plot: plot.map(|p| outputs.plan_svg("--plot", p)).transpose()?,
        };
        Ok(self
            .claim(overwrite, planned.plot.is_some())?
            .map(|lock| (planned, lock)))
    }

    /// Takes this tile's lock and decides whether to compute it: `None` (said on stderr) if the
    /// folder holds it whole and made with these settings (and no plot is asked for), the lock
    /// if it is missing, unfinished or damaged (or made with other settings and `overwrite`),
    /// a conflict if it was made with other settings or another process holds it.
    pub fn claim(&self, overwrite: bool, plot: bool) -> Result<Option<TileLock>, CliError> {
        let lock = TileLock::acquire(self)?;
        match self.existing() {
            Existing::Whole if plot => {
                eprintln!(
                    "{} exists with these settings; computed again for --plot",
                    self.csv_path().display()
                );
                Ok(Some(lock))
            }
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

/// The most tiles a grid is split into (a Slurm array's usual ceiling is far below).
pub const MAX_TILES: usize = 100_000;

/// The tile `i/n` of `--tile` (`0 <= i < n <= MAX_TILES`).
pub fn tile_of(s: &str) -> Result<(usize, usize), CliError> {
    let bad = || {
        CliError::usage(format!(
            "--tile {s:?}: expected i/n with 0 <= i < n <= {MAX_TILES}"
        ))
    };
    let (i, n) = s.split_once('/').ok_or_else(bad)?;
    let (i, n): (usize, usize) = (
        i.trim().parse().map_err(|_| bad())?,
        n.trim().parse().map_err(|_| bad())?,
    );
    if n == 0 || i >= n || n > MAX_TILES {
        return Err(bad());
    }
    Ok((i, n))
}
