//! A statistic against its surrogate distribution: rank p-values, z-score, quantiles.

use crate::SurrogateError;

/// The probabilities of [`Significance::quantiles`]: 2.5 %, 5 %, 50 %, 95 %, 97.5 %.
pub const QUANTILE_LEVELS: [f64; 5] = [0.025, 0.05, 0.5, 0.95, 0.975];

/// Where an observed statistic lies in the distribution of the same statistic over `count`
/// surrogates.
///
/// The p-values are rank-based (Theiler et al. 1992; Schreiber & Schmitz 2000, §3): with `k`
/// surrogate values at or above the observed one, `p_greater = (k + 1) / (count + 1)`, the
/// probability under the null hypothesis that a surrogate is at least as large, counting the
/// observation as one draw. Counting ties on the surrogates' side makes the test conservative
/// (`P(p ≤ α) ≤ α`) for statistics that take few values. The smallest p-value `count`
/// surrogates can give is `1 / (count + 1)`: 199 surrogates reach 0.005.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Significance {
    /// The statistic of the original series.
    pub observed: f64,
    /// Surrogates in the distribution.
    pub count: usize,
    /// Mean over the surrogates.
    pub mean: f64,
    /// Sample standard deviation over the surrogates (`count − 1` in the denominator; 0 for a
    /// single surrogate).
    pub std: f64,
    /// The quantiles at [`QUANTILE_LEVELS`], linear between order statistics (NumPy's default
    /// `linear` method, Hyndman & Fan type 7).
    pub quantiles: [f64; 5],
    /// `(#{s ≥ observed} + 1) / (count + 1)`: one-sided, "the series has more of it".
    pub p_greater: f64,
    /// `(#{s ≤ observed} + 1) / (count + 1)`: one-sided, "the series has less of it".
    pub p_less: f64,
    /// `min(1, 2 min(p_greater, p_less))`.
    pub p_two_sided: f64,
    /// `(observed − mean) / std`; `None` where the surrogates all agree (`std = 0`), since the
    /// distance is then not a number of standard deviations.
    pub z: Option<f64>,
}

/// The observed statistic against its surrogate values.
///
/// ```
/// use roadchaos_surrogates::significance;
/// let s = significance(0.9, &[0.1, 0.5, 0.3, 0.9]).unwrap();
/// assert_eq!(s.p_greater, 2.0 / 5.0); // one tie at 0.9, and the observation itself
/// assert_eq!(s.p_less, 5.0 / 5.0);
/// assert_eq!(s.quantiles[2], 0.4); // the median of 0.1, 0.3, 0.5, 0.9
/// ```
pub fn significance(observed: f64, values: &[f64]) -> Result<Significance, SurrogateError> {
    if values.is_empty() {
        return Err(SurrogateError::NoSurrogates);
    }
    if !observed.is_finite() {
        return Err(SurrogateError::NonFiniteStatistic {
            surrogate: None,
            value: observed,
        });
    }
    if let Some((i, &value)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(SurrogateError::NonFiniteStatistic {
            surrogate: Some(i),
            value,
        });
    }
    let n = values.len();
    // shifted by the first value: equal values give their value and std 0 exactly (a plain sum
    // of nine 0.05 is 0.44999…, and a std of 1e-17 would make a z-score of rounding noise)
    let shift = values[0];
    let mean = shift + values.iter().map(|v| v - shift).sum::<f64>() / n as f64;
    let std = if n > 1 {
        (values.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / (n - 1) as f64).sqrt()
    } else {
        0.0
    };
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let quantiles = QUANTILE_LEVELS.map(|p| quantile(&sorted, p));
    let above = values.iter().filter(|&&v| v >= observed).count();
    let below = values.iter().filter(|&&v| v <= observed).count();
    let rank_p = |k: usize| (k + 1) as f64 / (n + 1) as f64;
    let (p_greater, p_less) = (rank_p(above), rank_p(below));
    Ok(Significance {
        observed,
        count: n,
        mean,
        std,
        quantiles,
        p_greater,
        p_less,
        p_two_sided: (2.0 * p_greater.min(p_less)).min(1.0),
        z: (std > 0.0).then(|| (observed - mean) / std),
    })
}

/// Quantile `p` of ascending `sorted` values: `h = (n − 1) p`, linear between the order
/// statistics `⌊h⌋` and `⌊h⌋ + 1`.
fn quantile(sorted: &[f64], p: f64) -> f64 {
    let h = (sorted.len() - 1) as f64 * p;
    let lo = h.floor() as usize;
    let hi = (lo + 1).min(sorted.len() - 1);
    sorted[lo] + (h - lo as f64) * (sorted[hi] - sorted[lo])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_follow_numpys_linear_rule() {
        // numpy.quantile([1, 2, 4, 8, 16], [0.025, 0.05, 0.5, 0.95, 0.975])
        // = [1.1, 1.2, 4.0, 14.4, 15.2]
        let q = QUANTILE_LEVELS.map(|p| quantile(&[1.0, 2.0, 4.0, 8.0, 16.0], p));
        for (got, want) in q.iter().zip([1.1, 1.2, 4.0, 14.4, 15.2]) {
            assert!((got - want).abs() < 1e-12, "{q:?}");
        }
    }
}
