//! Escape-time statistics of transient chaos: the survival function and the escape rate.

use crate::ChaosError;

/// The empirical survival function `P(T > t)` of escape times, with right-censoring: runs that
/// had not escaped by `horizon` are given as `None`. Returns `(t, P(T > t))` at each escape time,
/// in increasing order (Kaplan-Meier with a common censoring time: the fraction not yet escaped).
pub fn survival(times: &[Option<f64>], horizon: f64) -> Vec<(f64, f64)> {
    let n = times.len() as f64;
    let mut escaped: Vec<f64> = times
        .iter()
        .flatten()
        .copied()
        .filter(|&t| t <= horizon)
        .collect();
    escaped.sort_by(f64::total_cmp);
    escaped
        .iter()
        .enumerate()
        .map(|(k, &t)| (t, 1.0 - (k + 1) as f64 / n))
        .collect()
}

/// An exponential escape rate with its 95 % confidence interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EscapeRate {
    /// The rate κ in `P(T > t) ∝ e^{−κ t}` on the tail.
    pub kappa: f64,
    /// Lower end of the 95 % interval.
    pub lower: f64,
    /// Upper end of the 95 % interval.
    pub upper: f64,
    /// Escapes on the tail that entered the estimate.
    pub escapes: usize,
}

/// The escape rate κ of the exponential tail `t > t_min`: the maximum-likelihood estimate for
/// right-censored exponential times, `κ = d / Σ (min(T_i, horizon) − t_min)` over the runs still
/// inside at `t_min` (`d` of them escape before `horizon`), with the interval
/// `κ (1 ± 1.96/√d)` (normal approximation of the Poisson count `d`).
pub fn escape_rate(
    times: &[Option<f64>],
    t_min: f64,
    horizon: f64,
) -> Result<EscapeRate, ChaosError> {
    if !(horizon.is_finite() && horizon > t_min) {
        return Err(ChaosError::NonPositive {
            name: "horizon - t_min",
            value: horizon - t_min,
        });
    }
    let (mut d, mut exposure) = (0usize, 0.0);
    for t in times {
        match t {
            Some(t) if *t <= t_min => {}
            Some(t) if *t <= horizon => {
                d += 1;
                exposure += t - t_min;
            }
            _ => exposure += horizon - t_min,
        }
    }
    if d < 2 {
        return Err(ChaosError::TooFewEscapes { escapes: d, t_min });
    }
    let kappa = d as f64 / exposure;
    let half = 1.96 / (d as f64).sqrt();
    Ok(EscapeRate {
        kappa,
        lower: kappa * (1.0 - half).max(0.0),
        upper: kappa * (1.0 + half),
        escapes: d,
    })
}
