//! Scaling regions: where a curve is a straight line, chosen by one stated rule, and the line
//! fitted there — the slope of `ln C(ε)` against `ln ε` (a correlation dimension) or of a
//! divergence curve against time (a Lyapunov exponent).
//!
//! The rule ([`ScalingRule`]): before the curve first reaches 90 % of its rise (from its lowest
//! to its highest value: past that it saturates), the longest run of consecutive points whose
//! local slopes are all positive and within a factor `1 + tolerance` of each other; a
//! least-squares line through it. A local slope is the central difference over `±h` points,
//! `h = max(1, ⌊n / 100⌋)` for a curve of `n` points (a finely sampled curve's noise would
//! otherwise break its runs). Where a curve bends (a transient, saturation,
//! too few pairs) its local slopes leave the band, so a run ends there. The first of equally
//! long runs is taken.

use std::collections::VecDeque;

use crate::RqaError;

/// How the scaling region is chosen.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ScalingRule {
    /// The local slopes of the region lie within a factor `1 + tolerance` of each other.
    pub tolerance: f64,
    /// The region holds at least this many points (≥ 3).
    pub min_points: usize,
    /// The region ends where the curve first reaches this fraction of its rise (from its
    /// lowest to its highest value; in (0, 1]): past it the curve saturates.
    pub saturation: f64,
}

impl Default for ScalingRule {
    /// Local slopes within 10 % of each other, at least 5 points, before 90 % of the rise.
    fn default() -> Self {
        Self {
            tolerance: 0.1,
            min_points: 5,
            saturation: 0.9,
        }
    }
}

impl ScalingRule {
    /// The tolerance finite and positive, at least 3 points, the saturation in (0, 1].
    pub fn check(&self) -> Result<(), RqaError> {
        if !(self.tolerance.is_finite() && self.tolerance > 0.0)
            || self.min_points < 3
            || !(self.saturation > 0.0 && self.saturation <= 1.0)
        {
            return Err(RqaError::BadScalingRule {
                tolerance: self.tolerance,
                min_points: self.min_points,
                saturation: self.saturation,
            });
        }
        Ok(())
    }
}

/// A least-squares line `y = slope x + intercept` on the scaling region `first ..= last` (indices
/// into the curve).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ScalingFit {
    /// The slope.
    pub slope: f64,
    /// The standard error of the slope (from the residuals, `points − 2` degrees of freedom;
    /// 0 for two points).
    pub slope_error: f64,
    /// The intercept at `x = 0`.
    pub intercept: f64,
    /// Coefficient of determination of the fit.
    pub r2: f64,
    /// The first point of the region (an index into the curve).
    pub first: usize,
    /// The last point of the region (inclusive).
    pub last: usize,
    /// Points used, `last − first + 1`.
    pub points: usize,
}

/// The line through `(x[k], y[k])`, `k ∈ first ..= last`, by least squares.
pub fn fit_line(x: &[f64], y: &[f64], first: usize, last: usize) -> ScalingFit {
    let (xs, ys) = (&x[first..=last], &y[first..=last]);
    let n = xs.len() as f64;
    let mx = xs.iter().sum::<f64>() / n;
    let my = ys.iter().sum::<f64>() / n;
    let sxx: f64 = xs.iter().map(|v| (v - mx).powi(2)).sum();
    let sxy: f64 = xs.iter().zip(ys).map(|(a, b)| (a - mx) * (b - my)).sum();
    let syy: f64 = ys.iter().map(|v| (v - my).powi(2)).sum();
    let slope = sxy / sxx;
    let residual = (syy - slope * sxy).max(0.0);
    ScalingFit {
        slope,
        slope_error: if xs.len() > 2 {
            (residual / (n - 2.0) / sxx).sqrt()
        } else {
            0.0
        },
        intercept: my - slope * mx,
        r2: if syy > 0.0 {
            sxy * sxy / (sxx * syy)
        } else {
            1.0
        },
        first,
        last,
        points: xs.len(),
    }
}

/// The scaling region of the curve `(x[k], y[k])` for `k` in `admissible` (x increasing) by
/// `rule`, and the line fitted there.
pub fn fit_slope_within(
    x: &[f64],
    y: &[f64],
    admissible: std::ops::Range<usize>,
    rule: &ScalingRule,
) -> Result<ScalingFit, RqaError> {
    rule.check()?;
    let (lo, hi) = (admissible.start, admissible.end.min(x.len()).min(y.len()));
    let none = RqaError::NoScalingRegion {
        points: hi.saturating_sub(lo),
        min_points: rule.min_points,
        tolerance: rule.tolerance,
    };
    if hi < lo + rule.min_points {
        return Err(none);
    }
    // the span of a local slope: a hundredth of the curve, so that a finely sampled curve's
    // noise does not break its runs
    let h = ((hi - lo) / 100).max(1);
    // saturation: the curve's first point at 90 % of its rise ends the admissible range
    let (low, high) = y[lo..hi]
        .iter()
        .fold((y[lo], y[lo]), |(a, b), &v| (a.min(v), b.max(v)));
    let level = low + rule.saturation * (high - low);
    let hi = lo
        + y[lo..hi]
            .iter()
            .position(|&v| v >= level)
            .map_or(hi - lo, |p| p + 1);
    if hi < lo + rule.min_points.max(2 * h + 1) {
        return Err(none);
    }
    // local slope of point k (lo + h ≤ k < hi − h) over ±h points; the longest window of them
    // that agrees, by two pointers with the window's minima and maxima in deques: O(n)
    let local = |k: usize| (y[k + h] - y[k - h]) / (x[k + h] - x[k - h]);
    let band = 1.0 + rule.tolerance;
    let (mut mins, mut maxs) = (VecDeque::new(), VecDeque::new());
    let mut best: Option<(usize, usize)> = None;
    let mut start = lo + h;
    for k in lo + h..hi - h {
        let s = local(k);
        if s.is_nan() || s <= 0.0 {
            (start, mins, maxs) = (k + 1, VecDeque::new(), VecDeque::new());
            continue;
        }
        while mins.back().is_some_and(|&(_, v)| v >= s) {
            mins.pop_back();
        }
        while maxs.back().is_some_and(|&(_, v)| v <= s) {
            maxs.pop_back();
        }
        mins.push_back((k, s));
        maxs.push_back((k, s));
        while maxs[0].1 > mins[0].1 * band {
            start += 1;
            for q in [&mut mins, &mut maxs] {
                if q[0].0 < start {
                    q.pop_front();
                }
            }
        }
        // local slopes start ..= k agree: the points start − h ..= k + h lie on the region
        let (first, last) = (start - h, k + h);
        let long = last - first + 1;
        if long >= rule.min_points && best.is_none_or(|(f, l)| long > l - f + 1) {
            best = Some((first, last));
        }
    }
    let (first, last) = best.ok_or(none)?;
    Ok(fit_line(x, y, first, last))
}

/// [`fit_slope_within`] over the whole curve.
pub fn fit_slope(x: &[f64], y: &[f64], rule: &ScalingRule) -> Result<ScalingFit, RqaError> {
    fit_slope_within(x, y, 0..x.len().min(y.len()), rule)
}
