//! `roadchaos rqa`: recurrence quantification analysis of a user's own data.

use std::io::Read as _;
use std::path::PathBuf;

use clap::{Args, ValueEnum};
use roadchaos_files::{Delimiter, Outputs, ReadOptions, json_text, read_table, recurrence_png};
use roadchaos_rqa::{
    Analysis, Border, Comparison, Conventions, Engine, EntropyLines, Norm, Points, Profile,
    Progress, Settings, Threshold, memory_estimate, recurrence_matrix, rqa_with_progress,
};
use serde_json::{Value, json};

use crate::error::{CliError, table_error};
use crate::limits::{check_memory, with_progress};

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
    /// Field delimiter: comma, semicolon, tab or whitespace (default: detected on the first
    /// line: a tab, else a semicolon, else a comma, else runs of spaces).
    #[arg(long)]
    pub delimiter: Option<Delimiter>,
    /// Numbers are written with a decimal comma (`0,5`); the delimiter is then not a comma.
    #[arg(long)]
    pub decimal_comma: bool,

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
    /// Write the result here instead of standard output ("-" is standard output).
    #[arg(long, short)]
    pub output: Option<PathBuf>,
    /// Write the line-length histograms P(l), P(v), P(w) as CSV here.
    #[arg(long)]
    pub histograms: Option<PathBuf>,
    /// Write the recurrence plot as PNG here (needs the N×N matrix).
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Largest side of the PNG in pixels; larger plots are reduced by density (a pixel's grey
    /// level is the fraction of its cells that recur: black all, white none).
    #[arg(long, default_value_t = 2000)]
    pub plot_size: usize,
}

impl RqaArgs {
    /// The analysis settings these options describe (checked before any input is read).
    pub fn settings(&self) -> Result<Settings, CliError> {
        let threshold = match (self.eps, self.eps_std, self.eps_diameter, self.rr) {
            (Some(e), ..) => Threshold::Fixed(e),
            (_, Some(f), ..) => Threshold::FractionOfStd(f),
            (_, _, Some(f), _) => Threshold::FractionOfDiameter(f),
            (.., Some(r)) => Threshold::RecurrenceRate(r),
            _ => {
                return Err(CliError::usage(
                    "give a threshold: --eps, --eps-std, --eps-diameter or --rr",
                ));
            }
        };
        let (name, value) = match threshold {
            Threshold::Fixed(e) => ("--eps", e),
            Threshold::FractionOfStd(f) => ("--eps-std", f),
            Threshold::FractionOfDiameter(f) => ("--eps-diameter", f),
            Threshold::RecurrenceRate(r) => ("--rr", r),
        };
        let ok = match threshold {
            Threshold::RecurrenceRate(r) => r > 0.0 && r <= 1.0,
            _ => value.is_finite() && value > 0.0,
        };
        if !ok {
            return Err(CliError::usage(format!(
                "{name} {value}: must be {}",
                if name == "--rr" {
                    "in (0, 1]"
                } else {
                    "finite and > 0"
                }
            )));
        }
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
        for (flag, v) in [
            ("--lmin", c.l_min),
            ("--vmin", c.v_min),
            ("--wmin", c.w_min),
        ] {
            if v == 0 {
                return Err(CliError::usage(format!(
                    "{flag} 0: lines are at least 1 long"
                )));
            }
        }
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
        if self.decimal_comma && self.delimiter == Some(Delimiter::Comma) {
            return Err(CliError::usage(
                "--decimal-comma with --delimiter comma: the comma cannot be both",
            ));
        }
        if self.plot_size == 0 {
            return Err(CliError::usage(
                "--plot-size 0: the plot needs at least one pixel",
            ));
        }
        if self.column.is_some() && (self.dim == 0 || self.delay == 0) {
            return Err(CliError::usage(format!(
                "--dim {} --delay {}: both must be >= 1",
                self.dim, self.delay
            )));
        }
        if self
            .dim
            .checked_sub(1)
            .and_then(|m| m.checked_mul(self.delay))
            .is_none()
        {
            return Err(CliError::usage(format!(
                "--dim {} --delay {}: the embedding window (m - 1) tau overflows",
                self.dim, self.delay
            )));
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

    /// The reader's options.
    fn read_options(&self) -> ReadOptions {
        ReadOptions {
            delimiter: self.delimiter,
            decimal_comma: self.decimal_comma,
            skip: self.skip,
            limit: self.limit,
        }
    }

    /// The phase-space points from the input's bytes (`file` names it in messages).
    pub fn points(&self, file: &str, bytes: &[u8]) -> Result<Points, CliError> {
        let table = read_table(bytes, &self.read_options()).map_err(|e| table_error(file, &e))?;
        let width = table.columns.len();
        let pick = |c: usize| -> Result<Vec<f64>, CliError> {
            if c == 0 || c > width {
                return Err(CliError::usage(format!(
                    "column {c} does not exist ({file} has {width} column{}; columns count from 1)",
                    if width == 1 { "" } else { "s" }
                )));
            }
            Ok(table.columns[c - 1].clone())
        };
        let points = match (&self.columns, self.column) {
            (Some(cols), _) => {
                Points::from_columns(cols.iter().map(|&c| pick(c)).collect::<Result<_, _>>()?)
            }
            (None, Some(c)) => Points::delay_embedding(&pick(c)?, self.dim, self.delay),
            (None, None) => Points::from_columns((1..=width).map(pick).collect::<Result<_, _>>()?),
        };
        Ok(points?)
    }
}

/// Theiler windows that leave no cell of the matrix are refused, naming the option.
fn check_windows(args: &RqaArgs, c: &Conventions, n: usize) -> Result<(), CliError> {
    for (name, w) in [
        ("recurrence rate", c.theiler_rr),
        ("diagonal lines", c.theiler_diagonal),
        ("vertical lines", c.theiler_vertical),
    ] {
        if w > 0 && w >= n {
            return Err(CliError::usage(format!(
                "the Theiler window of the {name} is {w}{}: it leaves no cell of the {n} x {n} matrix (it must be < N = {n})",
                if args.theiler == Some(w) {
                    " (--theiler)"
                } else {
                    ""
                }
            )));
        }
    }
    Ok(())
}

/// Runs `roadchaos rqa`: checks the arguments and the output paths, reads the input, refuses
/// a run that would not fit in memory, analyses (with a progress bar on a terminal), and
/// writes every output at the end.
pub fn run(args: &RqaArgs) -> Result<(), CliError> {
    let settings = args.settings()?;
    let stdin = args.input.as_os_str() == "-";
    let file = if stdin {
        "standard input".to_string()
    } else {
        args.input.display().to_string()
    };
    let mut outputs = Outputs::new();
    if !stdin {
        outputs.input(&args.input);
    }
    let result = args
        .output
        .as_ref()
        .map(|p| outputs.plan("--output", p))
        .transpose()?;
    let hist = args
        .histograms
        .as_ref()
        .map(|p| outputs.plan("--histograms", p))
        .transpose()?;
    let plot = args
        .plot
        .as_ref()
        .map(|p| outputs.plan("--plot", p))
        .transpose()?;
    let bytes = if stdin {
        let mut b = Vec::new();
        std::io::stdin()
            .read_to_end(&mut b)
            .map_err(|e| CliError::input(format!("standard input: {e}")))?;
        b
    } else {
        std::fs::read(&args.input).map_err(|e| CliError::input(format!("{file}: {e}")))?
    };
    let points = args.points(&file, &bytes)?;
    let input = json!({
        "path": if stdin { "-".to_string() } else { args.input.display().to_string() },
        "bytes": bytes.len(),
        "sha256": roadchaos_files::sha256_hex(&bytes),
    });
    drop(bytes);
    let n = points.len();
    check_windows(args, &settings.conventions, n)?;
    let engine = match args.engine {
        EngineArg::MatrixFree => Engine::MatrixFree,
        EngineArg::Dense => Engine::Dense,
    };
    let mut need = memory_estimate(n, engine);
    if args.plot.is_some() {
        need += memory_estimate(n, Engine::Dense);
    }
    check_memory(
        &format!(
            "N = {n} with the {engine:?} engine{}",
            if args.plot.is_some() {
                " and a plot"
            } else {
                ""
            }
        ),
        need,
        args.max_memory,
    )
    .map_err(|e| CliError::usage(format!("{e}; use --engine matrix-free and no --plot")))?;
    if n >= LARGE_N {
        eprintln!(
            "rqa: N = {n} points, {:.2e} pairs, about {} MB",
            (n as f64) * (n as f64 - 1.0) / 2.0,
            need.div_ceil(1 << 20)
        );
    }
    let progress = Progress::new();
    let analysis = with_progress(
        "RQA",
        || progress.get(),
        || rqa_with_progress(&points, &settings, engine, &progress),
    )?;
    let body = match args.format {
        Format::Json => json_text(&to_json(&analysis, &settings, n, input)),
        Format::Csv => to_csv(&analysis),
    };
    match result {
        Some(id) => outputs.write(id, body.as_bytes())?,
        None => print!("{body}"),
    }
    if let Some(id) = hist {
        outputs.write(id, histograms_csv(&analysis).as_bytes())?;
    }
    if let Some(id) = plot {
        // ε was resolved once, by the analysis (a --rr search is O(N²)): the plot uses that ε
        // (ε = 0, which only a --rr search gives, is searched again: no fixed ε can be 0)
        let resolved = if analysis.epsilon > 0.0 {
            Settings {
                threshold: Threshold::Fixed(analysis.epsilon),
                ..settings
            }
        } else {
            settings
        };
        let (matrix, _) = recurrence_matrix(&points, &resolved)?;
        let png = recurrence_png(&matrix, args.plot_size).map_err(CliError::compute)?;
        outputs.write(id, &png)?;
    }
    outputs.commit()?;
    Ok(())
}

/// Points from which `rqa` prints its up-front estimate of work and memory.
const LARGE_N: usize = 50_000;

/// One measure's value: a real, or a count (the longest lines), written as an integer.
#[derive(Debug, Clone, Copy, PartialEq)]
enum MeasureValue {
    /// A real number.
    Real(f64),
    /// A whole number of points.
    Count(usize),
}

impl MeasureValue {
    fn json(self) -> Value {
        match self {
            MeasureValue::Real(v) => json!(v),
            MeasureValue::Count(c) => json!(c),
        }
    }

    fn text(self) -> String {
        match self {
            MeasureValue::Real(v) => format!("{v}"),
            MeasureValue::Count(c) => format!("{c}"),
        }
    }
}

/// Measures in a fixed order: `(name, value)`.
fn measure_list(a: &Analysis) -> Vec<(&'static str, MeasureValue)> {
    use MeasureValue::{Count, Real};
    let m = a.measures;
    vec![
        ("RR", Real(m.rr)),
        ("DET", Real(m.det)),
        ("L", Real(m.l)),
        ("Lmax", Count(m.l_max)),
        ("DIV", Real(m.div)),
        ("ENTR", Real(m.entr)),
        ("LAM", Real(m.lam)),
        ("TT", Real(m.tt)),
        ("Vmax", Count(m.v_max)),
        ("VENTR", Real(m.v_entr)),
        ("DET/RR", Real(m.det_over_rr)),
        ("LAM/DET", Real(m.lam_over_det)),
        ("MRT", Real(m.mrt)),
        ("RTE", Real(m.rte)),
        ("Wmax", Count(m.w_max)),
    ]
}

/// A Rust name (`LessEqual`) as the label the options use (`less-equal`).
fn label(debug: impl std::fmt::Debug) -> String {
    let name = format!("{debug:?}");
    let mut out = String::new();
    for (i, ch) in name.chars().enumerate() {
        if ch.is_uppercase() && i > 0 {
            out.push('-');
        }
        out.extend(ch.to_lowercase());
    }
    out
}

/// The threshold as the user gave it, with the ε it resolved to.
fn threshold_json(t: Threshold, epsilon: f64) -> Value {
    match t {
        Threshold::Fixed(e) => json!({ "kind": "fixed", "epsilon": e }),
        Threshold::FractionOfStd(f) => {
            json!({ "kind": "fraction-of-std", "fraction": f, "epsilon": epsilon })
        }
        Threshold::FractionOfDiameter(f) => {
            json!({ "kind": "fraction-of-diameter", "fraction": f, "epsilon": epsilon })
        }
        Threshold::RecurrenceRate(r) => {
            json!({ "kind": "recurrence-rate", "target": r, "epsilon": epsilon })
        }
    }
}

fn to_json(a: &Analysis, s: &Settings, n: usize, input: Value) -> Value {
    let c = s.conventions;
    let measures: serde_json::Map<String, Value> = measure_list(a)
        .into_iter()
        .map(|(k, v)| (k.to_string(), v.json()))
        .collect();
    json!({
        "measures": measures,
        "epsilon": a.epsilon,
        "points": n,
        "recurrences": a.recurrences,
        "cells": a.cells,
        "input": input,
        "program": crate::provenance::program(),
        "settings": {
            "norm": label(s.norm),
            "threshold": threshold_json(s.threshold, a.epsilon),
            "comparison": label(c.comparison),
            "theiler_rr": c.theiler_rr,
            "theiler_diagonal": c.theiler_diagonal,
            "theiler_vertical": c.theiler_vertical,
            "l_min": c.l_min, "v_min": c.v_min, "w_min": c.w_min,
            "entropy": label(c.entropy),
            "border": label(c.border),
            "white_border": label(c.white_border),
            "loi_counted_as_diagonal_line": a.histograms.loi_line,
        },
    })
}

fn to_csv(a: &Analysis) -> String {
    let list = measure_list(a);
    let header: Vec<&str> = std::iter::once("epsilon")
        .chain(list.iter().map(|(k, _)| *k))
        .collect();
    let values: Vec<String> = std::iter::once(format!("{}", a.epsilon))
        .chain(list.iter().map(|(_, v)| v.text()))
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
