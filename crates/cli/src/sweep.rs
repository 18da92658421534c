//! `roadchaos sweep`: classify the quarter car's long-time behaviour over a grid of road
//! frequencies and amplitudes, tile by tile, resumable, and merge the tiles.

use std::path::{Path, PathBuf};

use clap::{Args, ValueEnum};
use rayon::prelude::*;
use roadchaos_chaos::{
    BatchLyapunovSettings, LyapunovSettings, largest_lyapunov, largest_lyapunov_batch,
    zero_one_test,
};
use roadchaos_model::{
    Harmonic, QuarterCar, QuarterCarBatch, QuarterCarTangentBatch, Variant, escape_event, presets,
    saddle,
};
use roadchaos_ode::{Dop853, Integrator, Options, Output, Termination};

use crate::io::{read_table, write_atomic};

/// Model variants on the command line.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum VariantArg {
    /// Eq. 8 exactly as printed.
    Printed,
    /// Eq. 8 as derived from Eqs 1-2.
    Derived,
}

impl From<VariantArg> for Variant {
    fn from(v: VariantArg) -> Self {
        match v {
            VariantArg::Printed => Variant::AsPrinted,
            VariantArg::Derived => Variant::Derived,
        }
    }
}

/// The options of `roadchaos sweep` (the manual is on the subcommand in `main.rs`).
#[derive(Debug, Clone, Args)]
pub struct SweepArgs {
    /// Output folder (one CSV per tile, then `sweep.csv` from `roadchaos sweep-merge`).
    #[arg(long)]
    pub out: PathBuf,
    /// Frequencies: `from:to:count` (linear).
    #[arg(long, default_value = "0.5:4:200")]
    pub omega: String,
    /// Amplitudes: `from:to:count` (logarithmic).
    #[arg(long, default_value = "1e-4:0.5:200")]
    pub a: String,
    /// Model variant.
    #[arg(long, value_enum, default_value_t = VariantArg::Printed)]
    pub variant: VariantArg,
    /// Integration time per grid point.
    #[arg(long, default_value_t = 1000.0)]
    pub time: f64,
    /// This tile of the grid, `i/n` (0-based): rows of frequencies split into n tiles.
    #[arg(long, default_value = "0/1")]
    pub tile: String,
}

/// A parsed grid axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Axis {
    /// First value.
    pub from: f64,
    /// Last value.
    pub to: f64,
    /// Number of values.
    pub count: usize,
}

impl Axis {
    /// Parses `from:to:count`.
    pub fn parse(s: &str) -> Result<Self, String> {
        let parts: Vec<&str> = s.split(':').collect();
        let bad = || format!("grid axis {s:?}: expected from:to:count");
        if parts.len() != 3 {
            return Err(bad());
        }
        let from: f64 = parts[0].parse().map_err(|_| bad())?;
        let to: f64 = parts[1].parse().map_err(|_| bad())?;
        let count: usize = parts[2].parse().map_err(|_| bad())?;
        if count == 0 || !from.is_finite() || !to.is_finite() {
            return Err(bad());
        }
        Ok(Self { from, to, count })
    }
    /// Value `k`, linear or logarithmic.
    pub fn value(&self, k: usize, log: bool) -> f64 {
        if self.count == 1 {
            return self.from;
        }
        let f = k as f64 / (self.count - 1) as f64;
        if log {
            self.from * (self.to / self.from).powf(f)
        } else {
            self.from + f * (self.to - self.from)
        }
    }
}

/// The long-time behaviour at one grid point. Escape, a bounded class and "undecided" are
/// distinct outcomes, never folded into one label.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Outcome {
    /// Left the well (|y| through 2 y_s) at this time.
    Escaped(f64),
    /// Stayed in the well: the largest Lyapunov exponent and the 0-1 test's K on the
    /// once-per-period samples of y.
    Bounded {
        /// Largest Lyapunov exponent.
        lyapunov: f64,
        /// 0-1 test K.
        k: f64,
    },
    /// The integration failed (step limit or underflow) before a decision.
    Undecided,
}

impl Outcome {
    /// Class code: 0 periodic, 1 quasi-periodic, 2 chaotic, 3 escaped, 4 undecided.
    /// Bounded points: chaotic if λ > 0.01 and K > 0.5; periodic if λ < −1e-3; quasi-periodic
    /// otherwise (λ ≈ 0).
    pub fn class(&self) -> u8 {
        match *self {
            Outcome::Escaped(_) => 3,
            Outcome::Undecided => 4,
            Outcome::Bounded { lyapunov, k } if lyapunov > 0.01 && k > 0.5 => 2,
            Outcome::Bounded { lyapunov, .. } if lyapunov < -1e-3 => 0,
            Outcome::Bounded { .. } => 1,
        }
    }
}

/// Grid points per SIMD batch of [`classify_row`].
pub const LANES: usize = 8;

/// The fewest forcing periods a classification integrates (more than `time` at low ω), so that
/// the 0-1 test on the second half has the 100 samples it needs.
pub const MIN_PERIODS: u64 = 200;

/// The RK4 step of [`classify_row`]: the largest step ≤ this that divides the forcing period.
pub const MAX_STEP: f64 = 0.025;

/// Classifies the grid points `(omega, a)` for every `a` of `amps` in batches of [`LANES`]: each
/// lane integrates the state and a tangent vector from rest with RK4 (a whole number of steps
/// per forcing period, at most [`MAX_STEP`]) for the whole periods in `time` (at least
/// [`MIN_PERIODS`]), stops at escape
/// (|y| through 2 y_s), renormalises the tangent once per period and accumulates the largest
/// Lyapunov exponent over the second half, and samples y once per period for the 0-1 test on the
/// second half. A batch ends when all its lanes have escaped. The same classes as [`classify`]
/// (the adaptive reference) at a fraction of the cost.
pub fn classify_row(variant: Variant, omega: f64, amps: &[f64], time: f64) -> Vec<Outcome> {
    amps.chunks(LANES)
        .flat_map(|chunk| classify_batch(variant, omega, chunk, time))
        .collect()
}

fn classify_batch(variant: Variant, omega: f64, chunk: &[f64], time: f64) -> Vec<Outcome> {
    let undecided = vec![Outcome::Undecided; chunk.len()];
    if chunk.is_empty() || !(omega.is_finite() && omega > 0.0 && time.is_finite()) {
        return undecided;
    }
    let mut a = [chunk[chunk.len() - 1]; LANES];
    a[..chunk.len()].copy_from_slice(chunk);
    let (Ok(batch), Ok(ys)) = (
        QuarterCarBatch::new(presets::PAPER, omega, a, variant),
        saddle(presets::PAPER.a3),
    ) else {
        return undecided;
    };
    let period = std::f64::consts::TAU / omega;
    let steps = (period / MAX_STEP).ceil() as u64;
    let periods = ((time / period).floor() as u64).max(MIN_PERIODS);
    let settings = BatchLyapunovSettings {
        h: period / steps as f64,
        steps_per_interval: steps,
        transient_intervals: periods / 2,
        intervals: periods,
    };
    let mut z = [[0.0; LANES]; 8];
    z[4] = [1.0; LANES];
    let mut samples: Vec<[f64; LANES]> = Vec::new();
    let Ok(out) = largest_lyapunov_batch::<_, 4, 8, LANES>(
        &QuarterCarTangentBatch(batch),
        0.0,
        &mut z,
        &settings,
        |_, s| s[0].abs() > 2.0 * ys,
        |k, z| {
            if k >= settings.transient_intervals {
                samples.push(z[0]);
            }
        },
    ) else {
        return undecided;
    };
    (0..chunk.len())
        .map(|l| match (out.stopped_at[l], out.exponent[l]) {
            (Some(t), _) => Outcome::Escaped(t),
            (None, Some(lyapunov)) => {
                let series: Vec<f64> = samples.iter().map(|s| s[l]).collect();
                Outcome::Bounded {
                    lyapunov,
                    k: zero_one_test(&series, 50).unwrap_or(f64::NAN),
                }
            }
            (None, None) => Outcome::Undecided,
        })
        .collect()
}

/// Classifies one grid point with the adaptive solver, the reference for [`classify_row`]:
/// integrate from rest with the escape event (DOP853, 1e-9) for `time` (at least
/// [`MIN_PERIODS`] forcing periods), sampling y once per forcing period;
/// if bounded, the Lyapunov exponent over the second half of the time (variational equations,
/// DOP853) and the 0-1 test on the samples.
pub fn classify(variant: Variant, omega: f64, a: f64, time: f64) -> Outcome {
    let Ok(car) = QuarterCar::new(presets::PAPER, Harmonic { a, omega }, variant) else {
        return Outcome::Undecided;
    };
    let Ok(escape) = escape_event(presets::PAPER.a3, 2.0) else {
        return Outcome::Undecided;
    };
    let period = std::f64::consts::TAU / omega;
    let time = time.max(MIN_PERIODS as f64 * period);
    let mut samples = Vec::new();
    let run = Integrator::new(Dop853::new(), Options::default().rtol(1e-9).atol(1e-11))
        .solve_with_events(
            &car,
            0.0,
            [0.0; 4],
            time,
            Output::Grid { dt: period },
            &[escape],
            &mut |_, s: &[f64; 4]| samples.push(s[0]),
        );
    let sol = match run {
        Ok(s) => s,
        Err(_) => return Outcome::Undecided,
    };
    if let Termination::Event { .. } = sol.termination {
        return Outcome::Escaped(sol.t);
    }
    let settings = LyapunovSettings {
        transient: 0.5 * time,
        duration: 0.5 * time,
        renormalise_every: period,
        tolerance: 1e-9,
    };
    let lyapunov =
        match largest_lyapunov::<_, 4, 8>(&car, 0.0, [0.0; 4], [1.0, 0.0, 0.0, 0.0], &settings) {
            Ok((l, _)) => l,
            Err(_) => return Outcome::Undecided,
        };
    let tail = &samples[samples.len() / 2..];
    let k = zero_one_test(tail, 50).unwrap_or(f64::NAN);
    Outcome::Bounded { lyapunov, k }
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

const HEADER: &str = "# class: 0 periodic, 1 quasi-periodic, 2 chaotic, 3 escaped, 4 undecided; escape_time -1: none; lyapunov, K: NaN when not computed\nomega,a,class,escape_time,lyapunov,K";

/// Runs one tile (skipped if its file exists and parses: the sweep is resumable).
pub fn run(args: &SweepArgs) -> Result<(), String> {
    let (wi, ai) = (Axis::parse(&args.omega)?, Axis::parse(&args.a)?);
    if !(args.time.is_finite() && args.time > 0.0) {
        return Err(format!("--time {} must be > 0", args.time));
    }
    let (i, n) = tile_of(&args.tile)?;
    let variant = args.variant.into();
    let path = tile_path(&args.out, i, n);
    if let Ok(text) = std::fs::read_to_string(&path)
        && read_table(&text)
            .is_ok_and(|t| t.columns[0].len() == rows_of_tile(wi.count, i, n).len() * ai.count)
    {
        eprintln!("{} exists, skipped", path.display());
        return Ok(());
    }
    let mut body = String::from(HEADER);
    body.push('\n');
    let amps: Vec<f64> = (0..ai.count).map(|c| ai.value(c, true)).collect();
    let points: Vec<(f64, f64)> = rows_of_tile(wi.count, i, n)
        .flat_map(|r| amps.iter().map(move |&a| (wi.value(r, false), a)))
        .collect();
    // one task per batch of amplitudes at one frequency, spread over the cores
    let tasks: Vec<(f64, &[f64])> = rows_of_tile(wi.count, i, n)
        .flat_map(|r| amps.chunks(LANES).map(move |c| (wi.value(r, false), c)))
        .collect();
    let outcomes: Vec<Outcome> = tasks
        .par_iter()
        .map(|&(w, chunk)| classify_row(variant, w, chunk, args.time))
        .collect::<Vec<_>>()
        .into_iter()
        .flatten()
        .collect();
    for (&(w, a), o) in points.iter().zip(&outcomes) {
        let (te, l, k) = match *o {
            Outcome::Escaped(t) => (t, f64::NAN, f64::NAN),
            Outcome::Bounded { lyapunov, k } => (-1.0, lyapunov, k),
            Outcome::Undecided => (-1.0, f64::NAN, f64::NAN),
        };
        body.push_str(&format!(
            "{w:.10e},{a:.10e},{},{te:.10e},{l:.10e},{k:.10e}\n",
            o.class()
        ));
    }
    write_atomic(&path, body.as_bytes())
}

fn rows_of_tile(rows: usize, i: usize, n: usize) -> std::ops::Range<usize> {
    (rows * i / n)..(rows * (i + 1) / n)
}

/// `roadchaos sweep-merge DIR N`: checks that every tile `0..N` is present exactly once and
/// whole, and writes `sweep.csv` with the rows in grid order.
pub fn merge(out: &Path, n: usize) -> Result<PathBuf, String> {
    let mut body = String::from(HEADER);
    body.push('\n');
    for i in 0..n {
        let p = tile_path(out, i, n);
        let text = std::fs::read_to_string(&p)
            .map_err(|e| format!("tile {i} of {n} missing ({}): {e}", p.display()))?;
        read_table(&text).map_err(|e| format!("tile {i} of {n} damaged: {e}"))?;
        for line in text.lines().skip(2) {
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
    let path = out.join("sweep.csv");
    write_atomic(&path, body.as_bytes())?;
    Ok(path)
}
