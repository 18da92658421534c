//! The options of `roadchaos rqa` and what they mean: the norm, the profile and its
//! conventions, the embedding, the threshold rule, the mode of a run, checked before any input
//! is read (the run itself is in `run.rs`).

use std::path::PathBuf;

use clap::{Args, ValueEnum};
use roadchaos_rqa::{
    Border, Comparison, Conventions, Diagonals, EntropyLines, Points, Profile, Settings, Threshold,
};

use super::network::NetworkArgs;
use super::rules::{Values, check_threshold, parse_values};
use super::surrogates::SurrogateArgs;
use crate::error::CliError;
use crate::series::{Choice, NormArg, Series, SeriesArgs};

/// Profiles on the command line.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum ProfileArg {
    /// Borowiec & Litak, Table 1: ≤, no Theiler window, RR = ΣR/N².
    Paper,
    /// AccRQA: ≤, no Theiler window, the LOI counted as a diagonal line.
    Accrqa,
    /// pyunicorn: <, RR with the LOI, LOI excluded from diagonal lines. (pyunicorn itself
    /// casts its input to float32 and adds 1e-8 to the denominators of its ratios: on sparse
    /// plots its DET, LAM, L, TT differ from these by up to ~5e-9; see docs/rqa.md.)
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

/// How the diagonal lines of a matrix that is not symmetric count (`--diagonals`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum DiagonalsArg {
    /// Every diagonal of both triangles.
    Both,
    /// The upper triangle's, each line twice, the LOI left out (pyunicorn).
    UpperDoubled,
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
    /// The input and how it becomes points.
    #[command(flatten)]
    pub series: SeriesArgs,

    /// Fixed threshold ε. Each threshold option also takes several values, comma-separated or
    /// FROM:TO:COUNT (COUNT evenly spaced, both ends included; the two forms mix): every
    /// measure at each threshold from one sweep over the pairs, one row (CSV) or entry (JSON)
    /// per threshold in the order given, each equal to its separate run; auto and cross
    /// recurrence, the matrix-free engine; --plot FILE.svg draws the measures against ε.
    #[arg(long, group = "threshold", allow_hyphen_values = true, value_name = "EPS[,...]", value_parser = parse_values)]
    pub eps: Option<Values>,
    /// ε as this fraction of the data's standard deviation.
    #[arg(long, group = "threshold", allow_hyphen_values = true, value_name = "F[,...]", value_parser = parse_values)]
    pub eps_std: Option<Values>,
    /// ε as this fraction of the phase-space diameter.
    #[arg(long, group = "threshold", allow_hyphen_values = true, value_name = "F[,...]", value_parser = parse_values)]
    pub eps_diameter: Option<Values>,
    /// ε chosen exactly for this recurrence rate.
    #[arg(long, group = "threshold", allow_hyphen_values = true, value_name = "RR[,...]", value_parser = parse_values)]
    pub rr: Option<Values>,
    /// Instead of one ε, a fixed amount of nearest neighbours (FAN): column j of the matrix
    /// holds the K points nearest to point j, itself among them (each column its own ε, the
    /// distance to its K-th nearest point; with --strict the (K + 1)-th, pyunicorn's
    /// local_recurrence_rate = K / (N - 1)); RR = K/N. The matrix is not symmetric: vertical
    /// lines run down the columns and --diagonals says how its diagonal lines count; the
    /// output's epsilon is the mean of the columns' thresholds. Auto recurrence, the
    /// matrix-free engine.
    #[arg(long, group = "threshold", value_name = "K",
          conflicts_with_all = ["cross", "joint", "window", "tile", "resolve_epsilon", "skeleton", "plot", "histograms"])]
    pub neighbours: Option<usize>,
    /// Instead of one ε, the adaptive neighbourhood size (Xu et al. 2008, as pyunicorn's
    /// adaptive_neighborhood_size): in each of K rounds every point, in order, is linked both
    /// ways to its nearest point it is not linked to yet, so each point gets at least its K
    /// nearest points; the matrix is symmetric, its LOI not recurrent. Auto recurrence.
    #[arg(long, group = "threshold", value_name = "K",
          conflicts_with_all = ["cross", "joint", "window", "tile", "resolve_epsilon", "skeleton", "plot", "histograms"])]
    pub adaptive_neighbours: Option<usize>,
    /// With --neighbours or --adaptive-neighbours: the diagonal lines of both triangles, or of the upper one counted
    /// twice with the LOI left out, as pyunicorn reads every matrix (default: upper-doubled
    /// with --profile pyunicorn, else both).
    #[arg(long, value_enum)]
    pub diagonals: Option<DiagonalsArg>,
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
    /// Outermost diagonals left out of TREND (10 in every profile, as RecurrenceAnalysis.jl's
    /// `border`).
    #[arg(long)]
    pub trend_border: Option<usize>,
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
    /// Skeletonize the recurrence matrix before the measures (Kraemer & Marwan 2019): of every
    /// cluster of touching diagonal lines (tangential motion thickens a line into a band) only
    /// the longest is kept, mirrored; every measure, histogram and the plot are then the
    /// skeleton's. Auto and joint recurrence; the dense matrix (N²/8 bytes, twice), so
    /// --engine does not apply.
    #[arg(long, conflicts_with_all = ["engine", "cross", "window", "rr_curve", "tile", "resolve_epsilon", "surrogates", "network"])]
    pub skeleton: bool,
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
    /// Write the τ-recurrence rate RR_τ (the share of the pairs (i, i + τ) that recur, each
    /// diagonal τ = j − i) as CSV here: τ ≥ 0 of an auto-recurrence matrix, every diagonal of a
    /// cross or joint one.
    #[arg(long, value_name = "FILE")]
    pub rr_tau: Option<PathBuf>,
    /// Write the recurrence plot here (needs the N×N matrix; N×M with --cross, the joint matrix
    /// with --joint): a file ending in .svg gets axes,
    /// a title and ε around the image; any other a bare PNG.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Largest side of the PNG in pixels; larger plots are reduced by density (a pixel's grey
    /// level is the fraction of its cells that recur: black all, white none).
    #[arg(long, default_value_t = 2000)]
    pub plot_size: usize,
    /// Cross recurrence of the input (x, rows i) against this second table (y, columns j), read
    /// with the same options: R_ij = [|x_i − y_j| ≤ ε]. A relative threshold is taken from the
    /// input. Set --theiler 0 unless the two are time-aligned.
    #[arg(long, value_name = "FILE2", conflicts_with_all = ["joint", "rr_curve"])]
    pub cross: Option<PathBuf>,
    /// Joint recurrence of the input and this second table (as long, read with the same
    /// options): R_ij = R^x_ij ∧ R^y_ij, each series with its own ε by the same threshold rule.
    #[arg(long, value_name = "FILE2", conflicts_with_all = ["rr_curve"])]
    pub joint: Option<PathBuf>,
    /// Windowed RQA: every measure in windows of W points, one row (CSV) or entry (JSON) per
    /// window; a relative threshold is resolved in each window. With --cross or --joint, the
    /// windows of both tables at the same times (cross: up to the shorter one's end; the
    /// epsilon written is the input's).
    #[arg(long, value_name = "W", requires = "step", conflicts_with_all = ["rr_curve", "plot", "histograms", "rr_tau"])]
    pub window: Option<usize>,
    /// The step S between the starts of consecutive windows (with --window).
    #[arg(long, value_name = "S", requires = "window")]
    pub step: Option<usize>,
    /// With --window: a confidence band from this many bootstrap samples of the line lengths of
    /// all windows pooled (Marwan et al. 2013; each sample a window's number of lines, drawn
    /// from --seed): the JSON gains a `confidence` section (each line measure's band: mean,
    /// std, quantiles) and each window its two-sided p-values against it (`p_two_sided`; in the
    /// CSV `DET_p_two_sided`, …). A small p-value: the window leaves what a series without
    /// change would give.
    #[arg(long, value_name = "DRAWS", requires = "window", group = "seeded")]
    pub confidence: Option<usize>,
    /// Instead of the measures, the recurrence rate at each of these thresholds, from one pass
    /// over the pairs (comma-separated; the norm, the comparison and the Theiler window of the
    /// RR apply).
    #[arg(long, value_name = "EPS,...", value_delimiter = ',', allow_hyphen_values = true,
          conflicts_with_all = ["threshold", "plot", "histograms", "rr_tau"])]
    pub rr_curve: Option<Vec<f64>>,
    /// Compute only part i of n (0-based: a band of the matrix's columns, n bands of whole
    /// 64-column tiles as equal as they allow) and write it to --partial DIR; `roadchaos
    /// rqa-merge DIR` then prints what the whole run prints, byte for byte. For array tasks on
    /// a cluster (docs/cluster.md). Auto and cross recurrence. Each part resolves the
    /// threshold rule itself, unless --resolve-epsilon DIR resolved it once before.
    #[arg(long, value_name = "i/n", requires = "partial",
          conflicts_with_all = ["joint", "window", "rr_curve", "plot", "histograms", "rr_tau", "output", "format"])]
    pub tile: Option<String>,
    /// The folder for the parts of --tile (created if missing; one rqa-part-IIII-of-NNNN.part
    /// per part).
    #[arg(long, value_name = "DIR", requires = "tile")]
    pub partial: Option<PathBuf>,
    /// Resolve the threshold rule once, write the ε to DIR/rqa-epsilon.json and stop: the
    /// first step of a split analysis (the search for an --rr target passes over all pairs,
    /// about as long as the whole analysis). The parts (--tile i/n --partial DIR, the same
    /// input and options) then compute with this ε instead of each searching again, and
    /// rqa-merge prints the single run's result, byte for byte.
    #[arg(long, value_name = "DIR",
          conflicts_with_all = ["tile", "joint", "window", "rr_curve", "plot", "histograms", "rr_tau", "output", "format"])]
    pub resolve_epsilon: Option<PathBuf>,
    /// A surrogate test of every measure.
    #[command(flatten)]
    pub surrogate: SurrogateArgs,
    /// The recurrence network.
    #[command(flatten)]
    pub network: NetworkArgs,
}

/// What one run of `rqa` computes.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Mode {
    /// The measures of the input's recurrence.
    Auto,
    /// The measures of the cross recurrence with a second table.
    Cross(PathBuf),
    /// The measures of the joint recurrence with a second table.
    Joint(PathBuf),
    /// The measures of `of` (auto, cross or joint recurrence) in windows of `len` points,
    /// `step` apart.
    Windows {
        len: usize,
        step: usize,
        of: Box<Mode>,
    },
    /// The recurrence rate at each threshold.
    RrCurve(Vec<f64>),
    /// Every measure with `k` nearest neighbours per column (`adaptive`: the adaptive
    /// neighbourhood size `k`), the diagonals counted as given.
    Neighbours {
        k: usize,
        adaptive: bool,
        diagonals: Diagonals,
    },
    /// Every measure of `of` (auto or cross recurrence) at each of several thresholds.
    Thresholds {
        thresholds: Vec<Threshold>,
        of: Box<Mode>,
    },
}

impl Mode {
    /// The second table's path, for cross and joint recurrence (whole or in windows).
    pub(crate) fn second(&self) -> Option<&PathBuf> {
        match self {
            Mode::Cross(p) | Mode::Joint(p) => Some(p),
            Mode::Windows { of, .. } | Mode::Thresholds { of, .. } => of.second(),
            Mode::Auto | Mode::RrCurve(_) | Mode::Neighbours { .. } => None,
        }
    }

    /// The recurrence analysed, as the JSON names it.
    pub(crate) fn recurrence(&self) -> &'static str {
        match self {
            Mode::Cross(_) => "cross",
            Mode::Joint(_) => "joint",
            Mode::Windows { of, .. } | Mode::Thresholds { of, .. } => of.recurrence(),
            Mode::Auto | Mode::RrCurve(_) | Mode::Neighbours { .. } => "auto",
        }
    }
}

impl RqaArgs {
    /// What to compute, checked before any input is read.
    pub(crate) fn mode(&self) -> Result<Mode, CliError> {
        if let Some(eps) = &self.rr_curve {
            if let Some(e) = eps.iter().find(|e| !(e.is_finite() && **e > 0.0)) {
                return Err(CliError::usage(format!(
                    "--rr-curve {e}: every threshold must be finite and > 0"
                )));
            }
            return Ok(Mode::RrCurve(eps.clone()));
        }
        if let Some(k) = self.neighbours {
            return self.neighbours_mode(k, false);
        }
        if let Some(k) = self.adaptive_neighbours {
            return self.neighbours_mode(k, true);
        }
        if self.diagonals.is_some() {
            return Err(CliError::usage("--diagonals applies to --neighbours only"));
        }
        let whole = self.whole_mode()?;
        let thresholds = self.thresholds();
        if thresholds.len() > 1 {
            self.check_thresholds_mode(&whole)?;
            return Ok(Mode::Thresholds {
                thresholds,
                of: Box::new(whole),
            });
        }
        if let (Some(len), Some(step)) = (self.window, self.step) {
            if len < 2 || step == 0 {
                return Err(CliError::usage(format!(
                    "--window {len} --step {step}: a window holds at least 2 points and the step is >= 1"
                )));
            }
            if self.confidence == Some(0) {
                return Err(CliError::usage(
                    "--confidence 0: a band needs at least 1 bootstrap sample (999 resolve p-values to 0.002)",
                ));
            }
            return Ok(Mode::Windows {
                len,
                step,
                of: Box::new(whole),
            });
        }
        Ok(whole)
    }

    /// Every value of the threshold option given (none for an RR(ε) curve).
    pub(crate) fn thresholds(&self) -> Vec<Threshold> {
        type Rule = fn(f64) -> Threshold;
        let rules: [(&Option<Values>, Rule); 4] = [
            (&self.eps, Threshold::Fixed),
            (&self.eps_std, Threshold::FractionOfStd),
            (&self.eps_diameter, Threshold::FractionOfDiameter),
            (&self.rr, Threshold::RecurrenceRate),
        ];
        rules
            .into_iter()
            .find_map(|(values, rule)| Some(values.as_ref()?.0.iter().map(|&v| rule(v)).collect()))
            .unwrap_or_default()
    }

    /// Several thresholds are analysed in one matrix-free sweep of auto or cross recurrence:
    /// the options that do not apply are refused by name.
    fn check_thresholds_mode(&self, whole: &Mode) -> Result<(), CliError> {
        let refused = [
            ("--joint", matches!(whole, Mode::Joint(_))),
            ("--window", self.window.is_some()),
            ("--tile", self.tile.is_some()),
            ("--resolve-epsilon", self.resolve_epsilon.is_some()),
            ("--skeleton", self.skeleton),
            ("--surrogates", self.surrogate.surrogates.is_some()),
            ("--network", self.network.network),
            ("--histograms", self.histograms.is_some()),
            ("--rr-tau", self.rr_tau.is_some()),
            ("--engine dense", matches!(self.engine, EngineArg::Dense)),
        ];
        if let Some((flag, _)) = refused.iter().find(|(_, given)| *given) {
            return Err(CliError::usage(format!(
                "{flag} does not apply to several thresholds (one matrix-free sweep of auto or cross recurrence); give one threshold"
            )));
        }
        match &self.plot {
            Some(p) if p.extension().is_none_or(|e| e != "svg") => Err(CliError::usage(format!(
                "--plot {}: with several thresholds the plot is the measures against ε, an .svg file",
                p.display()
            ))),
            _ => Ok(()),
        }
    }

    /// A fixed amount of nearest neighbours (`adaptive`: the adaptive neighbourhood size): what
    /// does not apply refused by name.
    fn neighbours_mode(&self, k: usize, adaptive: bool) -> Result<Mode, CliError> {
        let rule = match adaptive {
            true => "--adaptive-neighbours",
            false => "--neighbours",
        };
        let refused = [
            ("--surrogates", self.surrogate.surrogates.is_some()),
            ("--network", self.network.network),
            ("--engine dense", matches!(self.engine, EngineArg::Dense)),
        ];
        if let Some((flag, _)) = refused.iter().find(|(_, given)| *given) {
            return Err(CliError::usage(format!(
                "{flag} does not apply to {rule} (one matrix-free sweep of a matrix by neighbours)"
            )));
        }
        if k == 0 {
            return Err(CliError::usage(format!(
                "{rule} 0: each point needs at least 1 neighbour"
            )));
        }
        let pyunicorn = matches!(self.profile, ProfileArg::Pyunicorn);
        let diagonals = match self.diagonals {
            Some(DiagonalsArg::Both) => Diagonals::BothTriangles,
            Some(DiagonalsArg::UpperDoubled) => Diagonals::UpperDoubled,
            None if pyunicorn => Diagonals::UpperDoubled,
            None => Diagonals::BothTriangles,
        };
        Ok(Mode::Neighbours {
            k,
            adaptive,
            diagonals,
        })
    }

    /// Auto, cross or joint recurrence, as the options ask.
    fn whole_mode(&self) -> Result<Mode, CliError> {
        let stdin = self.series.input.as_os_str() == "-";
        for (flag, second) in [("--cross", &self.cross), ("--joint", &self.joint)] {
            if let Some(p) = second {
                if stdin && p.as_os_str() == "-" {
                    return Err(CliError::usage(format!(
                        "{flag} -: the input is standard input already; give the second table as a file"
                    )));
                }
                return Ok(if flag == "--cross" {
                    Mode::Cross(p.clone())
                } else {
                    Mode::Joint(p.clone())
                });
            }
        }
        Ok(Mode::Auto)
    }

    /// The analysis settings these options describe (checked before any input is read). An
    /// RR(ε) curve has its thresholds in `--rr-curve`, and these settings the first of them.
    pub fn settings(&self) -> Result<Settings, CliError> {
        let curve = self.rr_curve.as_ref().and_then(|e| e.first().copied());
        let thresholds = self.thresholds();
        let threshold = match (thresholds.first(), curve) {
            (Some(&t), _) => t,
            (None, Some(e)) => Threshold::Fixed(e),
            // each column's own ε (the output records the neighbours instead)
            (None, None) if self.neighbours.or(self.adaptive_neighbours).is_some() => {
                Threshold::Fixed(1.0)
            }
            (None, None) => {
                return Err(CliError::usage(
                    "give a threshold: --eps, --eps-std, --eps-diameter or --rr (or the thresholds of an --rr-curve)",
                ));
            }
        };
        for t in thresholds {
            check_threshold(t)?;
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
        c.trend_border = self.trend_border.unwrap_or(c.trend_border);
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
        if self.plot_size == 0 {
            return Err(CliError::usage(
                "--plot-size 0: the plot needs at least one pixel",
            ));
        }
        self.series.check()?;
        Ok(Settings {
            norm: self.norm.norm(),
            threshold,
            conventions: c,
        })
    }

    /// The points of a second table (--cross, --joint), read with the same options and embedded
    /// as the first was (with the dimension and delay `auto` chose for the first).
    pub(crate) fn second_points(
        &self,
        file: &str,
        bytes: &[u8],
        first: Option<&Series>,
    ) -> Result<Points, CliError> {
        let s = &self.series;
        let (dim, delay) = match (s.column, first) {
            (Some(_), Some(f)) => (Choice::Value(f.dim), Choice::Value(f.delay)),
            _ => (s.dim, s.delay),
        };
        Ok(s.embedded(file, bytes, dim, delay)?.1)
    }
}

/// Theiler windows that leave no cell of the matrix are refused, naming the option.
pub(crate) fn check_windows(args: &RqaArgs, c: &Conventions, n: usize) -> Result<(), CliError> {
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

/// A `--trend-border` that leaves TREND fewer than two diagonals of an `n × n` matrix (or
/// window) is refused; the default border gives TREND 0 there, as documented.
pub(crate) fn check_trend_border(
    args: &RqaArgs,
    c: &Conventions,
    n: usize,
) -> Result<(), CliError> {
    if let Some(b) = args.trend_border {
        let first = c.theiler_diagonal;
        if n < b + first + 2 {
            return Err(CliError::usage(format!(
                "--trend-border {b} leaves TREND fewer than two diagonals of the {n} x {n} matrix (diagonals {first} to N - 1 - {b}): use at most {}",
                n.saturating_sub(first + 2)
            )));
        }
    }
    Ok(())
}
