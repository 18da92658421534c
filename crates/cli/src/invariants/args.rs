//! The options of `roadchaos invariants` and the library settings they describe, checked
//! before the input is read: an option of a method that is not run is refused.

use std::path::PathBuf;

use clap::{Args, ValueEnum};
use roadchaos_rqa::{CorrelationSettings, InvariantSettings, KantzRadius, ScalingRule};

use crate::error::CliError;
use crate::series::{NormArg, SeriesArgs};

/// What `invariants` estimates.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Method {
    /// The largest Lyapunov exponent by Rosenstein et al. (1993).
    Rosenstein,
    /// The largest Lyapunov exponent by Kantz (1994).
    Kantz,
    /// The correlation dimension D2 and entropy K2 (Grassberger & Procaccia 1983).
    Correlation,
}

/// The options of `roadchaos invariants` (the manual is on the subcommand in `main.rs`).
#[derive(Debug, Args)]
pub struct InvariantsArgs {
    /// The input and how it becomes points.
    #[command(flatten)]
    pub series: SeriesArgs,
    /// The sampling interval of the series in your time unit: the exponents are per that unit
    /// (1 for a map: per iteration).
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pub dt: f64,
    /// The norm of every distance (as `rqa`'s; Rosenstein et al. and nolds take the Euclidean,
    /// TISEAN the maximum norm, under which K2 is the ratio of the sums in any dimension).
    #[arg(long, value_enum, default_value_t = NormArg::Euclidean)]
    pub norm: NormArg,
    /// What to estimate (comma-separated).
    #[arg(long, value_enum, value_delimiter = ',',
          default_values_t = [Method::Rosenstein, Method::Kantz, Method::Correlation])]
    pub methods: Vec<Method>,
    /// Points fewer than W samples apart are not neighbours (default: the mean period plus
    /// one, from the variance of the series' differences).
    #[arg(long, value_name = "W")]
    pub theiler: Option<usize>,
    /// Steps the pairs are followed (rosenstein, kantz; default: ten mean periods, at least 20).
    #[arg(long, value_name = "K")]
    pub horizon: Option<usize>,
    /// Kantz's neighbourhood radius ε in the data's units.
    #[arg(
        long,
        value_name = "EPS",
        allow_hyphen_values = true,
        conflicts_with = "kantz_neighbours"
    )]
    pub kantz_eps: Option<f64>,
    /// Kantz's ε chosen exactly for about this many neighbours per reference [default: 10].
    #[arg(long, value_name = "K", allow_hyphen_values = true)]
    pub kantz_neighbours: Option<f64>,
    /// The embedding dimensions of the correlation sums (ascending; of the --column's series;
    /// default: --dim and the next two).
    #[arg(long, value_name = "M,...", value_delimiter = ',')]
    pub dims: Option<Vec<usize>>,
    /// Thresholds per decade of ε in the correlation sums [default: 10].
    #[arg(long)]
    pub per_decade: Option<usize>,
    /// Decades of ε below the diameter [default: 5].
    #[arg(long)]
    pub decades: Option<usize>,
    /// A threshold enters D2's scaling region only with at least this many pairs within it
    /// [default: 1000].
    #[arg(long)]
    pub min_pairs: Option<u64>,
    /// Scaling regions: local slopes within a factor 1 + this of each other.
    #[arg(long, default_value_t = 0.1, allow_hyphen_values = true)]
    pub tolerance: f64,
    /// Scaling regions: at least this many points.
    #[arg(long, default_value_t = 5)]
    pub min_points: usize,
    /// Scaling regions end where a curve first reaches this fraction of its rise.
    #[arg(long, default_value_t = 0.9, allow_hyphen_values = true)]
    pub saturation: f64,
    /// Write the JSON summary here instead of standard output ("-" is standard output).
    #[arg(long, short)]
    pub output: Option<PathBuf>,
    /// Write the divergence curves as CSV here (rosenstein, kantz).
    #[arg(long, value_name = "FILE")]
    pub curves: Option<PathBuf>,
    /// Write the correlation sums as CSV here (correlation).
    #[arg(long, value_name = "FILE")]
    pub sums: Option<PathBuf>,
}

impl InvariantsArgs {
    /// The library settings (the correlation dimensions still to be completed from the
    /// embedding), every option checked against the methods it belongs to.
    pub fn settings(&self) -> Result<InvariantSettings, CliError> {
        self.series.check()?;
        self.check_applies()?;
        self.check_values()?;
        let on = |m: Method| self.methods.contains(&m);
        let defaults = CorrelationSettings::default();
        let correlation = CorrelationSettings {
            per_decade: self.per_decade.unwrap_or(defaults.per_decade),
            decades: self.decades.unwrap_or(defaults.decades),
            min_pairs: self.min_pairs.unwrap_or(defaults.min_pairs),
            ..defaults
        };
        Ok(InvariantSettings {
            norm: self.norm.norm(),
            dt: self.dt,
            theiler: self.theiler,
            horizon: self.horizon,
            rosenstein: on(Method::Rosenstein),
            kantz: on(Method::Kantz).then(|| match self.kantz_eps {
                Some(e) => KantzRadius::Fixed(e),
                None => KantzRadius::Neighbours(self.kantz_neighbours.unwrap_or(10.0)),
            }),
            correlation: on(Method::Correlation)
                .then(|| (self.dims.clone().unwrap_or_default(), correlation)),
            rule: ScalingRule {
                tolerance: self.tolerance,
                min_points: self.min_points,
                saturation: self.saturation,
            },
        })
    }

    /// An option of a method that `--methods` leaves out is refused, naming it.
    fn check_applies(&self) -> Result<(), CliError> {
        let on = |m: Method| self.methods.contains(&m);
        let divergence = on(Method::Rosenstein) || on(Method::Kantz);
        let given = |flag: &'static str, set: bool| set.then_some(flag);
        let refuse = |flags: &[Option<&'static str>], method: &str| -> Result<(), CliError> {
            match flags.iter().flatten().next() {
                Some(flag) => Err(CliError::usage(format!(
                    "{flag} applies to {method}, which --methods leaves out"
                ))),
                None => Ok(()),
            }
        };
        if !on(Method::Kantz) {
            let f = [
                given("--kantz-eps", self.kantz_eps.is_some()),
                given("--kantz-neighbours", self.kantz_neighbours.is_some()),
            ];
            refuse(&f, "kantz")?;
        }
        if !on(Method::Correlation) {
            let f = [
                given("--dims", self.dims.is_some()),
                given("--per-decade", self.per_decade.is_some()),
                given("--decades", self.decades.is_some()),
                given("--min-pairs", self.min_pairs.is_some()),
                given("--sums", self.sums.is_some()),
            ];
            refuse(&f, "correlation")?;
        }
        if !divergence {
            let f = [
                given("--horizon", self.horizon.is_some()),
                given("--curves", self.curves.is_some()),
            ];
            refuse(&f, "rosenstein or kantz")?;
        }
        if self.dims.is_some() && self.series.column.is_none() {
            return Err(CliError::usage(
                "--dims embeds a scalar series: give --column (points of --columns are analysed as they are)",
            ));
        }
        Ok(())
    }

    /// Every value in its range.
    fn check_values(&self) -> Result<(), CliError> {
        if !(self.dt.is_finite() && self.dt > 0.0) {
            return Err(CliError::usage(format!(
                "--dt {}: must be finite and > 0",
                self.dt
            )));
        }
        for (flag, v) in [
            ("--kantz-eps", self.kantz_eps),
            ("--kantz-neighbours", self.kantz_neighbours),
        ] {
            if let Some(v) = v.filter(|v| !(v.is_finite() && *v > 0.0)) {
                return Err(CliError::usage(format!(
                    "{flag} {v}: must be finite and > 0"
                )));
            }
        }
        if self.horizon == Some(0) {
            return Err(CliError::usage(
                "--horizon 0: follow the pairs at least one step",
            ));
        }
        if !(self.tolerance.is_finite() && self.tolerance > 0.0) {
            return Err(CliError::usage(format!(
                "--tolerance {}: must be finite and > 0",
                self.tolerance
            )));
        }
        if self.min_points < 3 {
            return Err(CliError::usage(format!(
                "--min-points {}: a line through a region needs at least 3 points",
                self.min_points
            )));
        }
        if !(self.saturation > 0.0 && self.saturation <= 1.0) {
            return Err(CliError::usage(format!(
                "--saturation {}: must be in (0, 1]",
                self.saturation
            )));
        }
        for (flag, v) in [
            ("--per-decade", self.per_decade),
            ("--decades", self.decades),
        ] {
            if v == Some(0) {
                return Err(CliError::usage(format!("{flag} 0: must be >= 1")));
            }
        }
        if let Some(dims) = &self.dims
            && (dims.is_empty() || dims.contains(&0) || dims.windows(2).any(|w| w[0] >= w[1]))
        {
            let list: Vec<String> = dims.iter().map(|d| d.to_string()).collect();
            return Err(CliError::usage(format!(
                "--dims {}: each >= 1, ascending",
                list.join(",")
            )));
        }
        Ok(())
    }
}
