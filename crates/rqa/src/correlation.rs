//! The correlation sum and what its scaling gives (Grassberger & Procaccia 1983): the
//! correlation dimension `D₂`, the slope of `ln C(ε)` against `ln ε`, and the correlation
//! entropy `K₂` from how `C` falls as the embedding dimension grows,
//! `C_m(ε) / C_{m+1}(ε) → e^{K₂ τ Δt}`.

use crate::distances::diameter_with;
use crate::scaling::{ScalingFit, ScalingRule, fit_line, fit_slope_within};
use crate::{Comparison, Conventions, Norm, Points, Profile, Progress, RqaError, recurrence_rates};

/// The correlation sum `C(ε) = #{(i, j): |i − j| >= w, |x_i − x_j| ≤ ε} / #{(i, j): |i − j| >= w}`
/// for every ε (Grassberger & Procaccia 1983), `w = max(theiler, 1)`: the recurrence rate with
/// the LOI (and the Theiler window) left out.
pub fn correlation_sum(
    x: &Points,
    norm: Norm,
    eps: &[f64],
    theiler: usize,
) -> Result<Vec<f64>, RqaError> {
    correlation_sum_with(x, norm, eps, theiler, &Progress::new())
}

/// [`correlation_sum`] with a [`Progress`].
fn correlation_sum_with(
    x: &Points,
    norm: Norm,
    eps: &[f64],
    theiler: usize,
    progress: &Progress,
) -> Result<Vec<f64>, RqaError> {
    let conv = Conventions {
        comparison: Comparison::LessEqual,
        theiler_rr: theiler.max(1),
        ..Profile::Paper.conventions()
    };
    recurrence_rates(x, norm, eps, &conv, progress)
}

/// Fits `ln C = D2 ln ε + b` over the points with `lo <= ε <= hi` and `C > 0` (a region chosen
/// by hand; [`grassberger_procaccia`] chooses it by a rule). `first` and `last` of the fit are
/// the indices of the first and last point used.
pub fn correlation_dimension(
    eps: &[f64],
    c: &[f64],
    lo: f64,
    hi: f64,
) -> Result<ScalingFit, RqaError> {
    let used: Vec<usize> = (0..eps.len().min(c.len()))
        .filter(|&k| eps[k] >= lo && eps[k] <= hi && c[k] > 0.0 && eps[k] > 0.0)
        .collect();
    if used.len() < 2 {
        return Err(RqaError::BadScalingRegion {
            lo,
            hi,
            points: used.len(),
        });
    }
    let lx: Vec<f64> = used.iter().map(|&k| eps[k].ln()).collect();
    let ly: Vec<f64> = used.iter().map(|&k| c[k].ln()).collect();
    Ok(ScalingFit {
        first: used[0],
        last: used[used.len() - 1],
        ..fit_line(&lx, &ly, 0, used.len() - 1)
    })
}

/// The choices of a Grassberger-Procaccia analysis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CorrelationSettings {
    /// The norm (Grassberger & Procaccia: the maximum norm, under which `K₂` follows from the
    /// ratio of the sums).
    pub norm: Norm,
    /// Pairs fewer than `theiler` samples apart are left out (at least 1: no point with itself).
    pub theiler: usize,
    /// Thresholds per decade of ε, log-spaced down from the diameter.
    pub per_decade: usize,
    /// Decades of ε below the diameter.
    pub decades: usize,
    /// A threshold enters a scaling region only if at least this many pairs are within it
    /// (`ln C` has a relative error of about `1/√pairs`).
    pub min_pairs: u64,
    /// The rule that chooses the scaling region.
    pub rule: ScalingRule,
}

impl CorrelationSettings {
    /// A grid of at least one threshold per decade and one decade, and a valid [`ScalingRule`].
    pub fn check(&self) -> Result<(), RqaError> {
        if self.per_decade == 0 || self.decades == 0 {
            return Err(RqaError::BadGrid {
                per_decade: self.per_decade,
                decades: self.decades,
            });
        }
        self.rule.check()
    }
}

impl Default for CorrelationSettings {
    /// The maximum norm, Theiler window 1, 10 thresholds per decade over 5 decades, at least
    /// 1000 pairs, the default [`ScalingRule`].
    fn default() -> Self {
        Self {
            norm: Norm::Maximum,
            theiler: 1,
            per_decade: 10,
            decades: 5,
            min_pairs: 1000,
            rule: ScalingRule::default(),
        }
    }
}

/// The correlation sums of one series in several embedding dimensions, and `D₂` and `K₂`.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct CorrelationAnalysis {
    /// The thresholds, ascending.
    pub eps: Vec<f64>,
    /// The embedding dimensions `m`.
    pub dims: Vec<usize>,
    /// `sums[d][k]`: `C_m(ε_k)` for `m = dims[d]`.
    pub sums: Vec<Vec<f64>>,
    /// The pairs each sum counts from (`C` = pairs within ε / this).
    pub pairs: u64,
    /// `D₂` in each dimension: the slope on its scaling region (indices into `eps`); `None`
    /// where the rule finds none.
    pub dimension: Vec<Option<ScalingFit>>,
    /// `K₂` between dimensions `dims[d]` and `dims[d + 1]` in 1 / (time unit of `dt`): the
    /// mean of `ln(C_m / C_{m+1}) / ((m' − m) τ Δt)` over the scaling region of `m + 1`; `None`
    /// where that has none; empty for points analysed as they are.
    pub entropy: Vec<Option<f64>>,
}

/// The Grassberger-Procaccia analysis of the scalar series `x` delay-embedded with `delay` in
/// each dimension of `dims` (ascending, each ≥ 1), sampled every `dt`: the correlation sums on
/// a log-spaced grid of ε (one pass over the pairs per dimension), `D₂` in each dimension and
/// `K₂` between consecutive ones. Every dimension uses the same `N − (m_max − 1) τ` points, so
/// the sums compare.
///
/// `progress` counts pairs; cancelled, the analysis stops with [`RqaError::Cancelled`].
pub fn grassberger_procaccia(
    x: &[f64],
    delay: usize,
    dims: &[usize],
    dt: f64,
    settings: &CorrelationSettings,
    progress: &Progress,
) -> Result<CorrelationAnalysis, RqaError> {
    if !(dt.is_finite() && dt > 0.0) {
        return Err(RqaError::BadSamplingInterval { dt });
    }
    settings.check()?;
    check_dimensions(dims)?;
    let &largest = dims.last().ok_or_else(|| RqaError::BadDimensions {
        dims: dims.to_vec(),
    })?;
    let top = Points::delay_embedding(x, largest, delay)?;
    let count = top.len();
    if count < settings.theiler.max(1) + 2 {
        return Err(RqaError::SeriesTooShortFor {
            n: x.len(),
            needed: (largest - 1) * delay + settings.theiler.max(1) + 2,
        });
    }
    let sets: Vec<Points> = dims
        .iter()
        .map(|&m| Ok(Points::delay_embedding(x, m, delay)?.slice(0, count)))
        .collect::<Result<_, RqaError>>()?;
    analyse(&sets, dims, Some(delay as f64 * dt), settings, progress)
}

/// The Grassberger-Procaccia analysis of points as they are (a multivariate series): their
/// correlation sum and `D₂` (`dims` holds their dimension; no `K₂`).
pub fn correlation_of_points(
    x: &Points,
    settings: &CorrelationSettings,
    progress: &Progress,
) -> Result<CorrelationAnalysis, RqaError> {
    settings.check()?;
    if x.len() < settings.theiler.max(1) + 2 {
        return Err(RqaError::SeriesTooShortFor {
            n: x.len(),
            needed: settings.theiler.max(1) + 2,
        });
    }
    analyse(
        std::slice::from_ref(x),
        &[x.dims()],
        None,
        settings,
        progress,
    )
}

/// Embedding dimensions ascending, each ≥ 1 (an empty list passes: the caller decides what
/// it means).
pub(crate) fn check_dimensions(dims: &[usize]) -> Result<(), RqaError> {
    if dims.contains(&0) || dims.windows(2).any(|w| w[0] >= w[1]) {
        return Err(RqaError::BadDimensions {
            dims: dims.to_vec(),
        });
    }
    Ok(())
}

/// The sums of equally long point sets on one grid of ε down from the last set's diameter, each
/// set's `D₂`, and with `step` (the time one more dimension adds: `τ Δt`) `K₂` between
/// consecutive sets.
fn analyse(
    sets: &[Points],
    dims: &[usize],
    step: Option<f64>,
    settings: &CorrelationSettings,
    progress: &Progress,
) -> Result<CorrelationAnalysis, RqaError> {
    let count = sets[0].len();
    let theiler = settings.theiler.max(1);
    let reach = diameter_with(&sets[sets.len() - 1], settings.norm, progress)?;
    if reach.is_nan() || reach <= 0.0 {
        return Err(RqaError::ConstantSeries);
    }
    let steps = settings.per_decade * settings.decades;
    let eps: Vec<f64> = (0..=steps)
        .rev()
        .map(|k| reach * 10f64.powf(-(k as f64) / settings.per_decade as f64))
        .collect();
    let sums = sets
        .iter()
        .map(|p| correlation_sum_with(p, settings.norm, &eps, theiler, progress))
        .collect::<Result<Vec<_>, _>>()?;
    let k = (count - theiler) as u64;
    let pairs = k * (k + 1) / 2;
    let dimension: Vec<Option<ScalingFit>> = sums
        .iter()
        .map(|c| scaling_of(&eps, c, pairs, settings))
        .collect();
    let entropy = match step {
        None => Vec::new(),
        Some(step) => (1..dims.len())
            .map(|d| {
                let fit = dimension[d]?;
                let span = (dims[d] - dims[d - 1]) as f64 * step;
                let logs: Vec<f64> = (fit.first..=fit.last)
                    .map(|k| (sums[d - 1][k] / sums[d][k]).ln() / span)
                    .collect();
                Some(logs.iter().sum::<f64>() / logs.len() as f64)
            })
            .collect(),
    };
    Ok(CorrelationAnalysis {
        eps,
        dims: dims.to_vec(),
        sums,
        pairs,
        dimension,
        entropy,
    })
}

/// The scaling region of one correlation sum among the thresholds with enough pairs: the
/// slope of `ln C` against `ln ε` (indices into `eps`).
fn scaling_of(
    eps: &[f64],
    c: &[f64],
    pairs: u64,
    settings: &CorrelationSettings,
) -> Option<ScalingFit> {
    let floor = settings.min_pairs as f64 / pairs as f64;
    let start = c.iter().position(|&v| v >= floor && v > 0.0)?;
    let lx: Vec<f64> = eps.iter().map(|e| e.ln()).collect();
    let ly: Vec<f64> = c.iter().map(|v| v.max(f64::MIN_POSITIVE).ln()).collect();
    fit_slope_within(&lx, &ly, start..eps.len(), &settings.rule).ok()
}
