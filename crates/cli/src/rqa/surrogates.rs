//! `roadchaos rqa … --surrogates N`: every measure against its distribution over surrogates,
//! with rank p-values and z-scores (the numbers come from `roadchaos_rqa::surrogate_test`).

use std::path::PathBuf;

use clap::{Args, ValueEnum};
use roadchaos_rqa::surrogates::{Kind, QUANTILE_LEVELS, Significance};
use roadchaos_rqa::{
    Engine, Measures, NETWORK_STATISTICS, Points, Progress, Settings, Statistics, SurrogateInput,
    SurrogateMethod, SurrogateTest, network_statistics, surrogate_test_with,
};
use serde_json::{Map, Value, json};

use super::output::{measure_cells, measures_json};
use crate::error::CliError;
use crate::limits::with_progress_bar;
use crate::series::Series;

/// Surrogate kinds on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum KindArg {
    /// A random permutation: keeps the values, destroys all temporal structure.
    Shuffle,
    /// Blocks of --block-len values in random order.
    BlockShuffle,
    /// Random Fourier phases: keeps the power spectrum (a Gaussian linear process).
    Phase,
    /// Amplitude-adjusted Fourier transform: the values, the spectrum approximately.
    Aaft,
    /// Iterated AAFT: the values exactly, the spectrum to --iaaft-tolerance.
    Iaaft,
    /// Twin surrogates: walks through the trajectory's own points that jump between points
    /// with identical neighbourhoods (the same dynamics; any number of columns).
    Twin,
}

impl KindArg {
    /// The label the option takes (`block-shuffle`).
    fn label(self) -> String {
        self.to_possible_value()
            .expect("no variant is skipped")
            .get_name()
            .to_owned()
    }
}

/// The options of a surrogate test (part of `roadchaos rqa`).
#[derive(Debug, Args)]
pub struct SurrogateArgs {
    /// Test every measure against N surrogates of the input: the JSON gains a `surrogates`
    /// section (each measure's surrogate mean, std and quantiles, rank p-values
    /// (k + 1)/(N + 1), one- and two-sided, and the z-score); the CSV becomes one row per
    /// measure. Each surrogate is analysed with the same settings (a relative threshold is
    /// resolved on each one).
    #[arg(long, value_name = "N", group = "seeded",
          conflicts_with_all = ["cross", "joint", "window", "rr_curve", "tile"])]
    pub surrogates: Option<usize>,
    /// How the surrogates are made. Of one column (a one-column input, or --column, embedded
    /// with --dim and --delay after the surrogate is made) or of several (--columns: the
    /// columns kept together, so that their cross-correlations survive); twin surrogates walk
    /// through the points themselves.
    #[arg(long, value_enum, default_value_t = KindArg::Iaaft, requires = "surrogates")]
    pub surrogate_kind: KindArg,
    /// Values per block of --surrogate-kind block-shuffle.
    #[arg(long, value_name = "L", requires = "surrogates")]
    pub block_len: Option<usize>,
    /// IAAFT stops when its spectral error changes by less than this fraction between two
    /// iterations (or when the ranks stop changing).
    #[arg(
        long,
        default_value_t = 1e-8,
        requires = "surrogates",
        allow_hyphen_values = true
    )]
    pub iaaft_tolerance: f64,
    /// IAAFT's most iterations.
    #[arg(long, default_value_t = 1000, requires = "surrogates")]
    pub iaaft_iterations: usize,
    /// Twin surrogates jump only between twins at least this many samples apart.
    #[arg(
        long,
        value_name = "SAMPLES",
        default_value_t = 1,
        requires = "surrogates"
    )]
    pub twin_separation: usize,
    /// The seed of the surrogates (and of --confidence's samples): surrogate i is drawn from a
    /// seed derived from (seed, i), the same on any machine and thread count.
    #[arg(long, default_value_t = 1, requires = "seeded")]
    pub seed: u64,
    /// Write every surrogate's ε and measures here as CSV (one row per surrogate, with its
    /// seed).
    #[arg(long, value_name = "FILE", requires = "surrogates")]
    pub surrogate_values: Option<PathBuf>,
}

/// A test to run: how many surrogates, how they are made, and from which seed.
#[derive(Debug, Clone, Copy)]
pub struct Plan {
    count: usize,
    kind: KindArg,
    method: SurrogateMethod,
    seed: u64,
}

impl SurrogateArgs {
    /// The test these options ask for (`None` without --surrogates), checked before any input
    /// is read.
    pub fn plan(&self) -> Result<Option<Plan>, CliError> {
        let Some(count) = self.surrogates else {
            return Ok(None);
        };
        if count == 0 {
            return Err(CliError::usage(
                "--surrogates 0: a test needs at least 1 surrogate (199 give p-values down to 0.005)",
            ));
        }
        if self.block_len.is_some() && self.surrogate_kind != KindArg::BlockShuffle {
            return Err(CliError::usage(format!(
                "--block-len is for --surrogate-kind block-shuffle, not {}",
                self.surrogate_kind.label()
            )));
        }
        let kind = match self.surrogate_kind {
            KindArg::Shuffle => Kind::Shuffle,
            KindArg::BlockShuffle => match self.block_len {
                Some(len) if len >= 1 => Kind::BlockShuffle { len },
                Some(len) => {
                    return Err(CliError::usage(format!(
                        "--block-len {len}: a block holds at least 1 value"
                    )));
                }
                None => {
                    return Err(CliError::usage(
                        "--surrogate-kind block-shuffle needs --block-len L",
                    ));
                }
            },
            KindArg::Phase => Kind::PhaseRandomised,
            KindArg::Aaft => Kind::Aaft,
            KindArg::Iaaft => {
                let (tolerance, max_iterations) = (self.iaaft_tolerance, self.iaaft_iterations);
                if !(tolerance.is_finite() && tolerance >= 0.0) || max_iterations == 0 {
                    return Err(CliError::usage(format!(
                        "--iaaft-tolerance {tolerance} --iaaft-iterations {max_iterations}: need a finite tolerance >= 0 and at least 1 iteration"
                    )));
                }
                Kind::Iaaft {
                    tolerance,
                    max_iterations,
                }
            }
            KindArg::Twin => {
                return Ok(Some(self.plan_of(
                    count,
                    SurrogateMethod::Twin {
                        min_separation: self.twin_separation,
                    },
                )));
            }
        };
        Ok(Some(self.plan_of(count, SurrogateMethod::Series(kind))))
    }

    fn plan_of(&self, count: usize, method: SurrogateMethod) -> Plan {
        Plan {
            count,
            kind: self.surrogate_kind,
            method,
            seed: self.seed,
        }
    }
}

/// Runs the test on the series or the points with a progress bar (analyses done of N + 1);
/// with `network_bytes`, the recurrence networks' [`NETWORK_STATISTICS`] too, each network's
/// links limited to that many bytes.
pub fn run(
    plan: &Plan,
    series: Option<&Series>,
    points: &Points,
    settings: &Settings,
    engine: Engine,
    network_bytes: Option<u64>,
) -> Result<SurrogateTest, CliError> {
    // a scalar series is surrogated and then embedded; other points (several columns) get
    // multivariate surrogates of their coordinates, or twin surrogates
    let input = match (plan.method, series) {
        (SurrogateMethod::Series(_), Some(s)) => SurrogateInput::Series {
            x: &s.values,
            dim: s.dim,
            delay: s.delay,
        },
        _ => SurrogateInput::Points(points),
    };
    let network = |p: &Points, s: &Settings| network_statistics(p, s, network_bytes);
    let statistics = network_bytes.map(|_| Statistics {
        names: &NETWORK_STATISTICS,
        of: &network,
    });
    let progress = Progress::new();
    Ok(with_progress_bar("surrogates", &progress, || {
        surrogate_test_with(
            input,
            plan.method,
            plan.count,
            plan.seed,
            settings,
            engine,
            statistics,
            &progress,
        )
    })??)
}

/// The `surrogates` section of the JSON: the test's settings and, per measure, the observed
/// value against the surrogates.
pub fn to_json(plan: &Plan, test: &SurrogateTest, channels: usize) -> Value {
    let observed = measures_json(&test.observed);
    let measures: Map<String, Value> = test
        .significance()
        .into_iter()
        .map(|(name, s)| {
            (
                name.to_owned(),
                json!({
                    "observed": observed[name],
                    "mean": s.mean,
                    "std": s.std,
                    "quantiles": s.quantiles,
                    "p_greater": s.p_greater,
                    "p_less": s.p_less,
                    "p_two_sided": s.p_two_sided,
                    "z": s.z,
                }),
            )
        })
        .collect();
    let mut v = json!({
        "kind": plan.kind.label(),
        "count": plan.count,
        "seed": plan.seed,
        "quantile_levels": QUANTILE_LEVELS,
        "measures": measures,
    });
    if !test.statistic_names.is_empty() {
        let network: Map<String, Value> = test
            .statistic_significance()
            .into_iter()
            .enumerate()
            .map(|(k, (name, s))| {
                let observed = test.observed_statistics[k];
                let defined = test
                    .surrogates
                    .iter()
                    .filter(|r| r.statistics[k].is_some())
                    .count();
                let mut entry = json!({ "observed": observed, "surrogates_defined": defined });
                // none where it is undefined for the original or for every surrogate
                if let Some(s) = s {
                    entry["mean"] = json!(s.mean);
                    entry["std"] = json!(s.std);
                    entry["quantiles"] = json!(s.quantiles);
                    entry["p_greater"] = json!(s.p_greater);
                    entry["p_less"] = json!(s.p_less);
                    entry["p_two_sided"] = json!(s.p_two_sided);
                    entry["z"] = json!(s.z);
                }
                (name.to_owned(), entry)
            })
            .collect();
        v["network"] = Value::Object(network);
    }
    let runs = &test.surrogates;
    match plan.method {
        SurrogateMethod::Series(Kind::BlockShuffle { len }) => v["block_len"] = json!(len),
        SurrogateMethod::Series(Kind::Iaaft {
            tolerance,
            max_iterations,
        }) => {
            v["iaaft_tolerance"] = json!(tolerance);
            v["iaaft_max_iterations"] = json!(max_iterations);
            let iterations = runs.iter().map(|r| r.iterations);
            v["iaaft_iterations_max"] = json!(iterations.clone().max());
            v["iaaft_iterations_mean"] =
                json!(iterations.sum::<usize>() as f64 / runs.len() as f64);
        }
        SurrogateMethod::Twin { min_separation } => {
            v["twin_separation"] = json!(min_separation);
            v["points_with_twins"] = json!(test.points_with_twins);
        }
        SurrogateMethod::Series(_) => {}
    }
    if let SurrogateMethod::Series(_) = plan.method {
        v["channels"] = json!(channels);
        let worst = runs
            .iter()
            .filter_map(|r| r.spectral_error)
            .fold(0.0, f64::max);
        v["spectral_error_max"] = json!(worst);
    }
    v
}

/// The header of the per-measure table.
const SIGNIFICANCE_HEADER: &str =
    "measure,observed,mean,std,q0.025,q0.05,q0.5,q0.95,q0.975,p_greater,p_less,p_two_sided,z";

/// The cells of one row after the observed value: the surrogates' mean, std and quantiles, the
/// p-values and the z-score (an empty cell where the surrogates all agree); all empty without a
/// comparison.
fn significance_cells(s: Option<&Significance>) -> String {
    let Some(s) = s else {
        return ",".repeat(10);
    };
    let q: Vec<String> = s.quantiles.iter().map(|q| format!("{q}")).collect();
    format!(
        "{},{},{},{},{},{},{}",
        s.mean,
        s.std,
        q.join(","),
        s.p_greater,
        s.p_less,
        s.p_two_sided,
        s.z.map_or_else(String::new, |z| format!("{z}"))
    )
}

/// One row per measure, then one per network statistic where they were tested (empty cells
/// where one is undefined): the observed value and its [`significance_cells`].
pub fn to_csv(test: &SurrogateTest) -> String {
    let mut out = format!("{SIGNIFICANCE_HEADER}\n");
    let observed = measure_cells(&test.observed.measures);
    for ((name, s), observed) in test.significance().into_iter().zip(observed) {
        out.push_str(&format!(
            "{name},{observed},{}\n",
            significance_cells(Some(&s))
        ));
    }
    for ((name, s), observed) in test
        .statistic_significance()
        .into_iter()
        .zip(&test.observed_statistics)
    {
        let observed = observed.map_or_else(String::new, |v| format!("{v}"));
        out.push_str(&format!(
            "{name},{observed},{}\n",
            significance_cells(s.as_ref())
        ));
    }
    out
}

/// Every surrogate as a row: its index, seed, ε, the IAAFT iterations and the spectral error
/// where the kind has them, and every measure (the longest lines as integers).
pub fn values_csv(plan: &Plan, test: &SurrogateTest) -> String {
    let iaaft = matches!(plan.method, SurrogateMethod::Series(Kind::Iaaft { .. }));
    let series = matches!(plan.method, SurrogateMethod::Series(_));
    let mut head = vec!["surrogate", "seed", "epsilon"];
    if iaaft {
        head.push("iterations");
    }
    if series {
        head.push("spectral_error");
    }
    head.extend(Measures::NAMES);
    head.extend(test.statistic_names.iter().map(String::as_str));
    let mut out = head.join(",");
    out.push('\n');
    for (i, r) in test.surrogates.iter().enumerate() {
        let mut cells = vec![i.to_string(), r.seed.to_string(), format!("{}", r.epsilon)];
        if iaaft {
            cells.push(r.iterations.to_string());
        }
        if let (true, Some(e)) = (series, r.spectral_error) {
            cells.push(format!("{e}"));
        }
        cells.extend(measure_cells(&r.measures));
        cells.extend(
            r.statistics
                .iter()
                .map(|v| v.map_or_else(String::new, |v| format!("{v}"))),
        );
        out.push_str(&cells.join(","));
        out.push('\n');
    }
    out
}
