//! `roadchaos sweep`: classify an oscillator's orbit from rest over a grid of forcing
//! frequencies and amplitudes, tile by tile, resumable; `roadchaos sweep-merge`: merge the
//! tiles. Parsing, calls to `roadchaos_escape::sweep` and file writes only.

use std::path::{Path, PathBuf};

use clap::Args;
use roadchaos_escape::{Axis, RunLength, Settling, Spacing, sweep};
use roadchaos_files::{SWEEP_COLUMNS, sweep_table, write_atomic, write_json};
use serde_json::json;

use crate::models::{ModelArgs, with_model};

/// The options of `roadchaos sweep` (the manual is on the subcommand in `main.rs`).
#[derive(Debug, Clone, Args)]
pub struct SweepArgs {
    /// Output folder (one CSV and JSON per tile, then `sweep.csv` from `roadchaos sweep-merge`).
    #[arg(long)]
    pub out: PathBuf,
    /// Frequencies: `from:to:count` (linear).
    #[arg(long, default_value = "0.5:4:200")]
    pub omega: String,
    /// Amplitudes: `from:to:count` (logarithmic).
    #[arg(long, default_value = "1e-4:0.5:200")]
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
}

fn tile_of(s: &str) -> Result<(usize, usize), String> {
    let (i, n) = s
        .split_once('/')
        .ok_or_else(|| format!("--tile {s:?}: expected i/n"))?;
    let (i, n): (usize, usize) = (
        i.parse().map_err(|_| format!("--tile {s:?}"))?,
        n.parse().map_err(|_| format!("--tile {s:?}"))?,
    );
    if n == 0 || i >= n {
        return Err(format!("--tile {s:?}: need 0 <= i < n"));
    }
    Ok((i, n))
}

/// The file of tile `i` of `n`.
pub fn tile_path(out: &Path, i: usize, n: usize) -> PathBuf {
    out.join(format!("tile-{i:04}-of-{n:04}.csv"))
}

fn rows_of_tile(rows: usize, i: usize, n: usize) -> std::ops::Range<usize> {
    (rows * i / n)..(rows * (i + 1) / n)
}

fn header_line() -> String {
    SWEEP_COLUMNS.join(",")
}

/// Whether `text` is a whole tile of `rows` data rows in the sweep format.
fn whole_tile(text: &str, rows: usize) -> bool {
    let mut lines = text.lines();
    let width = SWEEP_COLUMNS.len();
    lines.next() == Some(header_line().as_str())
        && text.ends_with('\n')
        && lines
            .clone()
            .all(|l| l.split(',').count() == width && !l.trim().is_empty())
        && lines.count() == rows
}

/// Runs one tile (skipped if its file exists and is whole: the sweep is resumable).
pub fn run(args: &SweepArgs) -> Result<(), String> {
    let e =
        |name: &'static str| move |x: roadchaos_escape::ExperimentError| format!("--{name}: {x}");
    let wi: Axis = args.omega.parse().map_err(e("omega"))?;
    let ai = args
        .a
        .parse::<Axis>()
        .and_then(|a| a.with_spacing(Spacing::Logarithmic))
        .map_err(e("a"))?;
    if !(wi.from > 0.0 && wi.to > 0.0) {
        return Err(format!("--omega {}: frequencies must be > 0", args.omega));
    }
    if !(args.time.is_finite() && args.time > 0.0) {
        return Err(format!("--time {} must be finite and > 0", args.time));
    }
    let (i, n) = tile_of(&args.tile)?;
    let model = args.model.build()?;
    let path = tile_path(&args.out, i, n);
    let rows = rows_of_tile(wi.count, i, n);
    if let Ok(text) = std::fs::read_to_string(&path)
        && whole_tile(&text, rows.len() * ai.count)
    {
        eprintln!("{} exists, skipped", path.display());
        return Ok(());
    }
    let omegas: Vec<f64> = rows.clone().map(|r| wi.value(r)).collect();
    let amps = ai.values();
    let length = if args.full_length {
        RunLength::Full
    } else {
        RunLength::Settling(Settling {
            tolerance: args.settle_tolerance,
            ..Settling::default()
        })
    };
    let points = with_model!(model, osc => sweep(osc, &omegas, &amps, args.time, length))
        .map_err(|x| x.to_string())?;
    let sidecar = json!({
        "generated_by": "roadchaos sweep",
        "model": args.model.describe(),
        "omega": { "from": wi.from, "to": wi.to, "count": wi.count, "spacing": "linear" },
        "a": { "from": ai.from, "to": ai.to, "count": ai.count, "spacing": "logarithmic" },
        "tile": { "index": i, "of": n, "omega_rows": [rows.start, rows.end] },
        "time": args.time,
        "run_length": match length {
            RunLength::Full => json!("full"),
            RunLength::Settling(s) => json!({ "settling": { "tolerance": s.tolerance, "max_period": s.max_period, "confirmations": s.confirmations, "min_periods": s.min_periods } }),
        },
        "columns": columns_doc(),
    });
    write_json(&path.with_extension("json"), &sidecar)?;
    sweep_table(&points).write(&path)
}

/// What each column of a sweep table holds, for the sidecars.
pub fn columns_doc() -> serde_json::Value {
    json!({
        "class": "periodic, quasi-periodic, chaotic, escaped or undecided: chaotic if lambda > 0.01 and K > 0.5, periodic if lambda < -1e-3, else quasi-periodic",
        "class_code": "0 periodic, 1 quasi-periodic, 2 chaotic, 3 escaped, 4 undecided",
        "escape_time [time]": "time of escape from rest; empty if the orbit stayed",
        "lyapunov [1/time]": "largest Lyapunov exponent (Benettin over the second half, or the Floquet exponent of a settled periodic orbit); empty for escaped or undecided points",
        "zero_one_K": "0-1 test K on once-per-period samples of the second half; empty where not computed (settled periodic orbits, escaped points)",
        "period [forcing periods]": "period of an orbit found settled before the end of the run; empty otherwise",
        "settled_at [time]": "time at which the orbit was found to repeat; empty otherwise",
    })
}

/// What a tile's sidecar says about the tile itself, and the settings it shares with the other
/// tiles of its sweep (the sidecar without `tile` and `generated_by`).
fn tile_sidecar(path: &Path, i: usize, n: usize) -> Result<(usize, serde_json::Value), String> {
    let side = path.with_extension("json");
    let text = std::fs::read_to_string(&side)
        .map_err(|e| format!("tile {i} of {n}: sidecar {} missing: {e}", side.display()))?;
    let mut v: serde_json::Value = serde_json::from_str(&text)
        .map_err(|e| format!("tile {i} of {n}: sidecar {} damaged: {e}", side.display()))?;
    let tile = v["tile"].clone();
    let rows = match (
        tile["index"].as_u64(),
        tile["of"].as_u64(),
        tile["omega_rows"][0].as_u64(),
        tile["omega_rows"][1].as_u64(),
        v["a"]["count"].as_u64(),
    ) {
        (Some(index), Some(of), Some(r0), Some(r1), Some(count))
            if index == i as u64 && of == n as u64 && r1 >= r0 =>
        {
            usize::try_from((r1 - r0) * count).map_err(|e| e.to_string())?
        }
        _ => {
            return Err(format!(
                "tile {i} of {n}: sidecar {} is not this tile's",
                side.display()
            ));
        }
    };
    if let Some(m) = v.as_object_mut() {
        m.remove("tile");
        m.remove("generated_by");
    }
    Ok((rows, v))
}

/// `roadchaos sweep-merge DIR N`: checks that every tile `0..N` is present exactly once, whole
/// (the row count its sidecar implies) and made with the same settings as tile 0, and writes
/// `sweep.csv` (rows in grid order) and `sweep.json`.
pub fn merge(out: &Path, n: usize) -> Result<PathBuf, String> {
    if n == 0 {
        return Err("sweep-merge: the number of tiles must be >= 1".into());
    }
    let mut body = header_line();
    body.push('\n');
    let mut settings: Option<serde_json::Value> = None;
    for i in 0..n {
        let p = tile_path(out, i, n);
        let text = std::fs::read_to_string(&p)
            .map_err(|e| format!("tile {i} of {n} missing ({}): {e}", p.display()))?;
        let (rows, these) = tile_sidecar(&p, i, n)?;
        if !whole_tile(&text, rows) {
            return Err(format!(
                "tile {i} of {n} damaged: {} is not {rows} rows of the sweep format",
                p.display()
            ));
        }
        match &settings {
            Some(first) if *first != these => {
                return Err(format!(
                    "tile {i} of {n} was made with other settings than tile 0 ({})",
                    p.display()
                ));
            }
            Some(_) => {}
            None => settings = Some(these),
        }
        for line in text.lines().skip(1) {
            body.push_str(line);
            body.push('\n');
        }
    }
    let others = std::fs::read_dir(out)
        .map_err(|e| e.to_string())?
        .filter_map(|e| e.ok())
        .filter(|e| {
            let name = e.file_name().to_string_lossy().to_string();
            name.starts_with("tile-")
                && name.ends_with(".csv")
                && !(0..n).any(|i| {
                    tile_path(out, i, n)
                        .file_name()
                        .is_some_and(|f| f.to_string_lossy() == name)
                })
        })
        .count();
    if others > 0 {
        return Err(format!(
            "{others} tile files of another tiling in {}",
            out.display()
        ));
    }
    let mut sidecar = settings.unwrap_or_default();
    sidecar["generated_by"] = json!("roadchaos sweep-merge");
    sidecar["tiles"] = json!(n);
    write_json(&out.join("sweep.json"), &sidecar)?;
    let path = out.join("sweep.csv");
    write_atomic(&path, body.as_bytes())?;
    Ok(path)
}
