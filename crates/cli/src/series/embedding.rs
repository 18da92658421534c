//! `--column C --dim M --delay T` of `roadchaos rqa`, each given or `auto`: the delay from the
//! mutual information, the dimension by false nearest neighbours (`roadchaos_rqa`'s
//! `choose_delay`, `choose_dimension`), and what was chosen, for the JSON.

use roadchaos_rqa::{DelayRule, EmbeddingSearch};
use serde_json::{Value, json};

use crate::error::CliError;

/// `--dim` or `--delay`: a number, or `auto`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Choice {
    /// Chosen from the series.
    Auto,
    /// Given.
    Value(usize),
}

impl std::str::FromStr for Choice {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        if s.eq_ignore_ascii_case("auto") {
            return Ok(Choice::Auto);
        }
        s.parse()
            .map(Choice::Value)
            .map_err(|_| format!("{s:?}: a whole number, or auto"))
    }
}

impl std::fmt::Display for Choice {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Choice::Auto => write!(f, "auto"),
            Choice::Value(v) => write!(f, "{v}"),
        }
    }
}

/// A scalar series and its embedding.
pub struct Series {
    /// The samples.
    pub values: Vec<f64>,
    /// Embedding dimension.
    pub dim: usize,
    /// Delay, in samples.
    pub delay: usize,
}

/// The embedding of column `column` (1-based) of `values`: the given dimension and delay, or
/// those chosen from the series, and the JSON that records them (and for a choice, the rule
/// and the curves it was read from).
pub fn embed(
    values: Vec<f64>,
    column: usize,
    dim: Choice,
    delay: Choice,
) -> Result<(Series, Value), CliError> {
    let mut record = json!({ "column": column });
    let search = EmbeddingSearch::default();
    let delay = match delay {
        Choice::Value(t) => t,
        Choice::Auto => {
            let (max_lag, bins) = (search.max_lag_for(values.len()), search.bins);
            let c = search.delay(&values)?;
            record["delay_rule"] = json!(match c.rule {
                DelayRule::MutualInformationMinimum => format!(
                    "the first minimum of the mutual information above its noise floor ({bins} bins, lags up to {max_lag})"
                ),
                DelayRule::AutocorrelationOneOverE => format!(
                    "the first lag at which the autocorrelation falls to 1/e (the mutual information has no minimum above its noise floor up to lag {max_lag})"
                ),
            });
            record["mutual_information"] = json!(c.mutual_information);
            record["autocorrelation"] = json!(c.autocorrelation);
            c.delay
        }
    };
    let dim = match dim {
        Choice::Value(m) => m,
        Choice::Auto => {
            let c = search.dimension(&values, delay)?;
            let fnn = search.false_neighbours;
            record["dim_rule"] = json!(format!(
                "the first dimension with at most {} false nearest neighbours (Kennel et al. 1992: rtol {}, atol {}), searched on the first {} samples",
                search.false_fraction, fnn.rtol, fnn.atol, c.samples
            ));
            record["false_neighbours"] = json!(c.false_neighbours);
            c.dim
        }
    };
    record["dim"] = json!(dim);
    record["delay"] = json!(delay);
    Ok((Series { values, dim, delay }, record))
}
