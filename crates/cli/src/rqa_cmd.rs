//! `roadchaos rqa`: recurrence quantification analysis of a user's own data.

use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Duration;

use clap::{Args, ValueEnum};
use roadchaos_rqa::{
    Analysis, Border, Comparison, Engine, EntropyLines, Norm, Points, Profile, Progress, Settings,
    Threshold, memory_estimate, recurrence_matrix, rqa_with_progress,
};
use serde_json::{Value, json};

use roadchaos_files::{read_table, recurrence_png, write_atomic};

/// Norms on the command line.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum NormArg {
    /// √Σ d².
    Euclidean,
    /// max |d| (supremum; `max` is accepted too).
    #[value(alias = "max")]
    Maximum,
    /// Σ |d| (taxicab).
    Manhattan,
}

/// Profiles on the command line.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum ProfileArg {
    /// Borowiec & Litak, Table 1: ≤, no Theiler window, RR = ΣR/N².
    Paper,
    /// AccRQA: ≤, no Theiler window, the LOI counted as a diagonal line.
    Accrqa,
    /// pyunicorn: <, RR with the LOI, LOI excluded from diagonal lines.
    Pyunicorn,
    /// RecurrenceAnalysis.jl / CRP Toolbox: ≤, Theiler window 1 everywhere.
    Recurrenceanalysis,
    /// PyRQA: ≤, Theiler window 1 on diagonal lines only.
    Pyrqa,
}

/// Engines on the command line.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum EngineArg {
    /// Streams the matrix, O(N) memory (fastest at every size).
    MatrixFree,
    /// Builds the bit-packed N×N matrix (N²/8 bytes).
    Dense,
}

/// Output formats.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum Format {
    /// Every measure, the settings and the counts.
    Json,
    /// One header line and one row of measures.
    Csv,
}

/// The options of `roadchaos rqa` (the manual is on the subcommand in `main.rs`).
#[derive(Debug, Args)]
pub struct RqaArgs {
    /// Input file ("-" reads standard input).
    pub input: PathBuf,
    /// Columns (1-based, comma-separated) that form the phase-space points.
    #[arg(long, value_delimiter = ',', conflicts_with = "column")]
    pub columns: Option<Vec<usize>>,
    /// One column (1-based) to embed with time-delay coordinates.
    #[arg(long)]
    pub column: Option<usize>,
    /// Embedding dimension m (with --column).
    #[arg(long, default_value_t = 1, requires = "column")]
    pub dim: usize,
    /// Embedding delay τ in samples (with --column).
    #[arg(long, default_value_t = 1, requires = "column")]
    pub delay: usize,
    /// Skip this many data rows (a transient).
    #[arg(long, default_value_t = 0)]
    pub skip: usize,
    /// Use at most this many data rows after --skip.
    #[arg(long)]
    pub limit: Option<usize>,

    /// Fixed threshold ε.
    #[arg(long, group = "threshold", allow_hyphen_values = true)]
    pub eps: Option<f64>,
    /// ε as this fraction of the data's standard deviation.
    #[arg(long, group = "threshold", allow_hyphen_values = true)]
    pub eps_std: Option<f64>,
    /// ε as this fraction of the phase-space diameter.
    #[arg(long, group = "threshold", allow_hyphen_values = true)]
    pub eps_diameter: Option<f64>,
    /// ε chosen exactly for this recurrence rate.
    #[arg(long, group = "threshold", allow_hyphen_values = true)]
    pub rr: Option<f64>,
    /// Norm of the distances.
    #[arg(long, value_enum, default_value_t = NormArg::Euclidean)]
    pub norm: NormArg,

    /// Named set of conventions.
    #[arg(long, value_enum, default_value_t = ProfileArg::Paper)]
    pub profile: ProfileArg,
    /// Theiler window for RR, diagonal and vertical lines at once (overrides the profile).
    #[arg(long)]
    pub theiler: Option<usize>,
    /// Theiler window of the recurrence rate.
    #[arg(long)]
    pub theiler_rr: Option<usize>,
    /// Theiler window of the diagonal lines.
    #[arg(long)]
    pub theiler_diagonal: Option<usize>,
    /// Theiler window of the vertical lines.
    #[arg(long)]
    pub theiler_vertical: Option<usize>,
    /// Shortest diagonal line counted in DET, L, ENTR.
    #[arg(long)]
    pub lmin: Option<usize>,
    /// Shortest vertical line counted in LAM, TT, V_ENTR.
    #[arg(long)]
    pub vmin: Option<usize>,
    /// Shortest white vertical line counted in the recurrence-time measures.
    #[arg(long)]
    pub wmin: Option<usize>,
    /// Recurrence test d < ε instead of d ≤ ε.
    #[arg(long)]
    pub strict: bool,
    /// Entropies over all lines instead of lines ≥ l_min.
    #[arg(long)]
    pub entropy_all_lines: bool,
    /// Drop black lines that touch the border of the matrix.
    #[arg(long)]
    pub exclude_border_lines: bool,
    /// Drop white lines that touch the border (censored recurrence times).
    #[arg(long)]
    pub exclude_border_white: bool,

    /// Engine.
    #[arg(long, value_enum, default_value_t = EngineArg::MatrixFree)]
    pub engine: EngineArg,
    /// Refuse to start if the run would need more memory than this, in MB (default: half of
    /// the memory available).
    #[arg(long)]
    pub max_memory: Option<u64>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Json)]
    pub format: Format,
    /// Write the result here instead of standard output.
    #[arg(long, short)]
    pub output: Option<PathBuf>,
    /// Write the line-length histograms P(l), P(v), P(w) as CSV here.
    #[arg(long)]
    pub histograms: Option<PathBuf>,
    /// Write the recurrence plot as PNG here (needs the N×N matrix).
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Largest side of the PNG in pixels; larger plots are reduced (a pixel is black if any of
    /// its cells is recurrent).
    #[arg(long, default_value_t = 2000)]
    pub plot_size: usize,
}

impl RqaArgs {
    /// The analysis settings these options describe.
    pub fn settings(&self) -> Result<Settings, String> {
        let threshold = match (self.eps, self.eps_std, self.eps_diameter, self.rr) {
            (Some(e), ..) => Threshold::Fixed(e),
            (_, Some(f), ..) => Threshold::FractionOfStd(f),
            (_, _, Some(f), _) => Threshold::FractionOfDiameter(f),
            (.., Some(r)) => Threshold::RecurrenceRate(r),
            _ => return Err("give a threshold: --eps, --eps-std, --eps-diameter or --rr".into()),
        };
        let profile = match self.profile {
            ProfileArg::Paper => Profile::Paper,
            ProfileArg::Accrqa => Profile::AccRqa,
            ProfileArg::Pyunicorn => Profile::Pyunicorn,
            ProfileArg::Recurrenceanalysis => Profile::RecurrenceAnalysisJl,
            ProfileArg::Pyrqa => Profile::PyRqa,
        };
        let mut c = profile.conventions();
        if let Some(w) = self.theiler {
            c.theiler_rr = w;
            c.theiler_diagonal = w;
            c.theiler_vertical = w;
        }
        c.theiler_rr = self.theiler_rr.unwrap_or(c.theiler_rr);
        c.theiler_diagonal = self.theiler_diagonal.unwrap_or(c.theiler_diagonal);
        c.theiler_vertical = self.theiler_vertical.unwrap_or(c.theiler_vertical);
        c.l_min = self.lmin.unwrap_or(c.l_min);
        c.v_min = self.vmin.unwrap_or(c.v_min);
        c.w_min = self.wmin.unwrap_or(c.w_min);
        if self.strict {
            c.comparison = Comparison::Less;
        }
        if self.entropy_all_lines {
            c.entropy = EntropyLines::All;
        }
        if self.exclude_border_lines {
            c.border = Border::Exclude;
        }
        if self.exclude_border_white {
            c.white_border = Border::Exclude;
        }
        let norm = match self.norm {
            NormArg::Euclidean => Norm::Euclidean,
            NormArg::Maximum => Norm::Maximum,
            NormArg::Manhattan => Norm::Manhattan,
        };
        Ok(Settings {
            norm,
            threshold,
            conventions: c,
        })
    }

    /// The phase-space points from the input text.
    pub fn points(&self, text: &str) -> Result<Points, String> {
        let table = read_table(text)?;
        let rows = table.columns[0].len();
        let start = self.skip.min(rows);
        let end = self.limit.map_or(rows, |l| (start + l).min(rows));
        let pick = |c: usize| -> Result<Vec<f64>, String> {
            if c == 0 || c > table.columns.len() {
                return Err(format!(
                    "column {c} does not exist (the file has {})",
                    table.columns.len()
                ));
            }
            Ok(table.columns[c - 1][start..end].to_vec())
        };
        let points = match (&self.columns, self.column) {
            (Some(cols), _) => {
                Points::from_columns(cols.iter().map(|&c| pick(c)).collect::<Result<_, _>>()?)
            }
            (None, Some(c)) => Points::delay_embedding(&pick(c)?, self.dim, self.delay),
            (None, None) => Points::from_columns(
                (1..=table.columns.len())
                    .map(pick)
                    .collect::<Result<_, _>>()?,
            ),
        };
        points.map_err(|e| e.to_string())
    }
}

fn available_memory_mb() -> u64 {
    std::fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("MemAvailable:"))
                .and_then(|l| l.split_whitespace().nth(1))
                .and_then(|kb| kb.parse::<u64>().ok())
        })
        .map_or(4096, |kb| kb / 1024)
}

/// Runs `roadchaos rqa`.
pub fn run(args: &RqaArgs) -> Result<(), String> {
    let text = if args.input.as_os_str() == "-" {
        std::io::read_to_string(std::io::stdin()).map_err(|e| format!("stdin: {e}"))?
    } else {
        std::fs::read_to_string(&args.input)
            .map_err(|e| format!("{}: {e}", args.input.display()))?
    };
    let points = args.points(&text)?;
    let settings = args.settings()?;
    let engine = match args.engine {
        EngineArg::MatrixFree => Engine::MatrixFree,
        EngineArg::Dense => Engine::Dense,
    };
    let n = points.len();
    let limit = args.max_memory.unwrap_or_else(|| available_memory_mb() / 2);
    let mut need = memory_estimate(n, engine);
    if args.plot.is_some() {
        need += memory_estimate(n, Engine::Dense);
    }
    let need_mb = need.div_ceil(1 << 20);
    if need_mb > limit {
        return Err(format!(
            "N = {n} with the {engine:?} engine{} needs about {need_mb} MB, over the limit of {limit} MB \
             (--max-memory); use --engine matrix-free and no --plot, or raise the limit",
            if args.plot.is_some() {
                " and a plot"
            } else {
                ""
            }
        ));
    }
    let progress = Progress::new();
    let analysis = std::thread::scope(|scope| {
        let worker = scope.spawn(|| rqa_with_progress(&points, &settings, engine, &progress));
        if std::io::stderr().is_terminal() {
            let bar = indicatif::ProgressBar::new(1);
            bar.set_style(
                indicatif::ProgressStyle::with_template(
                    "{spinner} RQA {percent:>3}% [{bar:40}] {elapsed} (eta {eta})",
                )
                .expect("template")
                .progress_chars("=> "),
            );
            while !worker.is_finished() {
                let (done, total) = progress.get();
                bar.set_length(total.max(1));
                bar.set_position(done);
                std::thread::sleep(Duration::from_millis(100));
            }
            bar.finish_and_clear();
        }
        worker.join().expect("analysis thread")
    })
    .map_err(|e| e.to_string())?;
    let body = match args.format {
        Format::Json => {
            let mut s = serde_json::to_string_pretty(&to_json(&analysis, &settings, n))
                .map_err(|e| e.to_string())?;
            s.push('\n');
            s
        }
        Format::Csv => to_csv(&analysis),
    };
    match &args.output {
        Some(p) => write_atomic(p, body.as_bytes())?,
        None => print!("{body}"),
    }
    if let Some(p) = &args.histograms {
        write_atomic(p, histograms_csv(&analysis).as_bytes())?;
    }
    if let Some(p) = &args.plot {
        // ε was resolved once, by the analysis (a --rr search is O(N²)): the plot uses that ε
        let resolved = Settings {
            threshold: Threshold::Fixed(analysis.epsilon),
            ..settings
        };
        let (matrix, _) = recurrence_matrix(&points, &resolved).map_err(|e| e.to_string())?;
        write_atomic(p, &recurrence_png(&matrix, args.plot_size)?)?;
    }
    Ok(())
}

/// Measures in a fixed order: `(name, value)`.
pub fn measure_list(a: &Analysis) -> Vec<(&'static str, f64)> {
    let m = a.measures;
    vec![
        ("RR", m.rr),
        ("DET", m.det),
        ("L", m.l),
        ("Lmax", m.l_max as f64),
        ("DIV", m.div),
        ("ENTR", m.entr),
        ("LAM", m.lam),
        ("TT", m.tt),
        ("Vmax", m.v_max as f64),
        ("VENTR", m.v_entr),
        ("DET/RR", m.det_over_rr),
        ("LAM/DET", m.lam_over_det),
        ("MRT", m.mrt),
        ("RTE", m.rte),
        ("Wmax", m.w_max as f64),
    ]
}

fn to_json(a: &Analysis, s: &Settings, n: usize) -> Value {
    let c = s.conventions;
    let measures: serde_json::Map<String, Value> = measure_list(a)
        .into_iter()
        .map(|(k, v)| (k.to_string(), json!(v)))
        .collect();
    json!({
        "measures": measures,
        "epsilon": a.epsilon,
        "points": n,
        "recurrences": a.recurrences,
        "cells": a.cells,
        "settings": {
            "norm": format!("{:?}", s.norm),
            "threshold": format!("{:?}", s.threshold),
            "comparison": format!("{:?}", c.comparison),
            "theiler_rr": c.theiler_rr,
            "theiler_diagonal": c.theiler_diagonal,
            "theiler_vertical": c.theiler_vertical,
            "l_min": c.l_min, "v_min": c.v_min, "w_min": c.w_min,
            "entropy": format!("{:?}", c.entropy),
            "border": format!("{:?}", c.border),
            "white_border": format!("{:?}", c.white_border),
            "loi_counted_as_diagonal_line": a.histograms.loi_line,
        },
    })
}

fn to_csv(a: &Analysis) -> String {
    let list = measure_list(a);
    let header: Vec<&str> = std::iter::once("epsilon")
        .chain(list.iter().map(|(k, _)| *k))
        .collect();
    let values: Vec<String> = std::iter::once(a.epsilon)
        .chain(list.iter().map(|(_, v)| *v))
        .map(|v| format!("{v}"))
        .collect();
    format!("{}\n{}\n", header.join(","), values.join(","))
}

/// `length,diagonal,vertical,white` rows for every length with a non-zero count.
pub fn histograms_csv(a: &Analysis) -> String {
    let h = &a.histograms;
    let mut s = String::from("length,diagonal,vertical,white\n");
    for l in 1..h.diagonal.len() {
        let (d, v, w) = (h.diagonal[l], h.vertical[l], h.white[l]);
        if d + v + w > 0 {
            s.push_str(&format!("{l},{d},{v},{w}\n"));
        }
    }
    s
}
