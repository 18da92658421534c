//! The largest Lyapunov exponent of a measured series, from how fast neighbouring stretches of
//! its trajectory separate: the divergence curves of Rosenstein, Collins & De Luca (1993) and of
//! Kantz (1994), and the exponent as the slope of their scaling region ([`crate::scaling`]).
//!
//! Both follow pairs of points `(i, j)`, close in phase space and at least a Theiler window
//! apart in time, for `k = 0 … K` steps:
//!
//! - Rosenstein: each reference `i` with its nearest neighbour `j`;
//!   `y(k) = ⟨ln |x_{i+k} − x_{j+k}|⟩` over the references (Rosenstein's Eq. 8).
//! - Kantz: each reference with every neighbour within ε, `U_i`;
//!   `S(k) = ⟨ln (1/|U_i|) Σ_{j ∈ U_i} |x_{i+k} − x_{j+k}|⟩` (Kantz's Eq. 5).
//!
//! On a chaotic attractor both rise as `λ₁ k Δt` before they saturate at the attractor's size.

use crate::boxes::Boxes;
use crate::kernel::{NormKernel, with_norm_kernel};
use crate::scaling::{ScalingFit, ScalingRule, fit_slope_within};
use crate::{Conventions, Norm, Points, Profile, Progress, RqaError, epsilon_for_recurrence_rate};
use roadchaos_parallel::map_init;

/// References per task: fixed, so the sums do not depend on the thread count.
const CHUNK: usize = 64;

/// How the pairs are chosen and followed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DivergenceSettings {
    /// The norm of the distances.
    pub norm: Norm,
    /// Points fewer than `theiler` samples apart in time are not neighbours, `|i − j| <
    /// theiler` (the convention of the Theiler windows of [`Conventions`](crate::Conventions);
    /// a point is never its own neighbour). Rosenstein et al.: more than the mean period
    /// ([`mean_period`]) apart.
    pub theiler: usize,
    /// The pairs are followed for `k = 0 … horizon` steps.
    pub horizon: usize,
}

impl DivergenceSettings {
    /// What a series suggests, in `norm`: a Theiler window past its mean period (the largest
    /// of its coordinates', [`mean_period`]: `⌊T⌋ + 1`, at most `N / 4`), the pairs followed
    /// for ten mean periods (at least 20 steps, at most `N / 2`: half the points remain
    /// references). `None` where every coordinate is constant or fewer than 3 points are
    /// given.
    pub fn for_points(x: &Points, norm: Norm) -> Option<Self> {
        let period = (0..x.dims())
            .filter_map(|d| mean_period(x.coord(d)))
            .fold(None, |m: Option<f64>, t| Some(m.map_or(t, |m| m.max(t))))?;
        let n = x.len();
        Some(Self {
            norm,
            theiler: (period as usize).saturating_add(1).min(n / 4).max(1),
            horizon: ((10.0 * period).ceil() as usize).max(20).min(n / 2),
        })
    }
}

/// Kantz's ε for about `neighbours` neighbours per reference on average: the exact ε at which
/// the recurrence rate outside the Theiler window is `neighbours / N`
/// ([`epsilon_for_recurrence_rate`](crate::epsilon_for_recurrence_rate)). An ε of 0 (that
/// many copies of each point) is refused.
pub fn kantz_epsilon(
    x: &Points,
    settings: &DivergenceSettings,
    neighbours: f64,
    progress: &Progress,
) -> Result<f64, RqaError> {
    let name = "Kantz epsilon (neighbours per reference)";
    if !(neighbours.is_finite() && neighbours > 0.0) {
        return Err(RqaError::BadThreshold {
            name,
            value: neighbours,
        });
    }
    let conv = Conventions {
        theiler_rr: settings.theiler.max(1),
        ..Profile::Paper.conventions()
    };
    let rate = (neighbours / x.len() as f64).min(1.0);
    let eps = epsilon_for_recurrence_rate(x, settings.norm, rate, &conv, progress)?;
    if eps > 0.0 {
        Ok(eps)
    } else {
        Err(RqaError::BadThreshold { name, value: eps })
    }
}

/// A divergence curve: `curve[k]` at `k` steps, and how many references it averages.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Divergence {
    /// `y(k)` (Rosenstein) or `S(k)` (Kantz) for `k = 0 … horizon`, natural logarithms of
    /// distances in the data's units.
    pub curve: Vec<f64>,
    /// The references averaged at each `k` (those with a neighbour and a distance > 0).
    pub references: Vec<usize>,
}

/// A largest Lyapunov exponent read from a divergence curve: its slope per time unit on the
/// scaling region, where the rule finds one.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct LyapunovFromSeries {
    /// λ₁ in 1 / (time unit of `dt`); `None` where the curve has no scaling region.
    pub exponent: Option<f64>,
    /// The line fitted to `curve[k]` against `k dt` (slope = `exponent`).
    pub fit: Option<ScalingFit>,
    /// The sampling interval the time axis has.
    pub dt: f64,
    /// The curve the line was fitted to.
    pub divergence: Divergence,
}

impl Divergence {
    /// The exponent: the slope of the curve against time `k dt` on the scaling region `rule`
    /// chooses (none where it finds none), among the steps up to the first without references.
    /// `dt` is the sampling interval (1 for a map).
    pub fn exponent(self, dt: f64, rule: &ScalingRule) -> Result<LyapunovFromSeries, RqaError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(RqaError::BadSamplingInterval { dt });
        }
        let time: Vec<f64> = (0..self.curve.len()).map(|k| k as f64 * dt).collect();
        let counted = self.references.iter().position(|&r| r == 0);
        let end = counted.unwrap_or(self.curve.len());
        let fit = match fit_slope_within(&time, &self.curve, 0..end, rule) {
            Ok(fit) => Some(fit),
            Err(RqaError::NoScalingRegion { .. }) => None,
            Err(e) => return Err(e),
        };
        Ok(LyapunovFromSeries {
            exponent: fit.map(|f| f.slope),
            fit,
            dt,
            divergence: self,
        })
    }
}

/// The mean period of a series in samples, `2π / ω̄`, with `ω̄` its spectrum's root-mean-square
/// angular frequency per sample, from the variances of the series and of its differences:
/// `Var(x_{i+1} − x_i) = 2 Var(x) (1 − cos ω̄)` (exact for a sinusoid; Rice 1944). The Theiler
/// window Rosenstein et al. recommend. `None` for fewer than 3 samples or a constant series.
///
/// ```
/// let x: Vec<f64> = (0..1000).map(|i| (2.0 * std::f64::consts::PI * i as f64 / 25.0).sin()).collect();
/// let t = roadchaos_rqa::mean_period(&x).unwrap();
/// assert!((t - 25.0).abs() < 0.02, "{t}"); // 25.012 from 40 periods
/// ```
pub fn mean_period(x: &[f64]) -> Option<f64> {
    if x.len() < 3 {
        return None;
    }
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    let var = x.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / n;
    let diffs = x.windows(2).map(|w| w[1] - w[0]);
    let dmean = diffs.clone().sum::<f64>() / (n - 1.0);
    let dvar = diffs.map(|d| (d - dmean) * (d - dmean)).sum::<f64>() / (n - 1.0);
    if var.is_nan() || var <= 0.0 {
        return None;
    }
    let cos = (1.0 - dvar / (2.0 * var)).clamp(-1.0, 1.0);
    Some(2.0 * std::f64::consts::PI / cos.acos().max(f64::MIN_POSITIVE))
}

/// Rosenstein et al.'s divergence curve `y(k)` of `x`: each of the first `N − horizon` points
/// with its nearest neighbour among them (at least `theiler` apart in time, at a distance > 0),
/// followed `horizon` steps. Box-assisted search (boxes on the first two coordinates; `O(N²)`
/// at worst, about `O(N log N)` on an attractor), `O(N)` memory, in parallel with the `rayon`
/// feature, the same sums at any thread count.
///
/// `progress` counts references; cancelled, the search stops with [`RqaError::Cancelled`].
pub fn rosenstein_divergence(
    x: &Points,
    settings: &DivergenceSettings,
    progress: &Progress,
) -> Result<Divergence, RqaError> {
    let refs = references(x, settings)?;
    let sums =
        with_norm_kernel!(settings.norm, K => follow::<K>(x, settings, refs, None, progress));
    progress.unless_cancelled(sums, RqaError::Cancelled)
}

/// Kantz's divergence curve `S(k)` of `x`: each of the first `N − horizon` points with all its
/// neighbours within `eps` among them (at least `theiler` apart in time), followed `horizon`
/// steps; a reference without neighbours is left out. Box-assisted search, plus `K` distances
/// per neighbour pair, `O(N)` memory.
///
/// `progress` counts references; cancelled, the search stops with [`RqaError::Cancelled`].
pub fn kantz_divergence(
    x: &Points,
    eps: f64,
    settings: &DivergenceSettings,
    progress: &Progress,
) -> Result<Divergence, RqaError> {
    if !(eps.is_finite() && eps > 0.0) {
        return Err(RqaError::BadThreshold {
            name: "epsilon",
            value: eps,
        });
    }
    let refs = references(x, settings)?;
    let sums =
        with_norm_kernel!(settings.norm, K => follow::<K>(x, settings, refs, Some(eps), progress));
    progress.unless_cancelled(sums, RqaError::Cancelled)
}

/// The number of references, `N − horizon`, checked to leave two of them beyond the window.
fn references(x: &Points, s: &DivergenceSettings) -> Result<usize, RqaError> {
    let needed = s
        .horizon
        .checked_add(s.theiler)
        .and_then(|v| v.checked_add(2))
        .ok_or(RqaError::SeriesTooShortFor {
            n: x.len(),
            needed: usize::MAX,
        })?;
    if x.len() < needed {
        return Err(RqaError::SeriesTooShortFor { n: x.len(), needed });
    }
    Ok(x.len() - s.horizon)
}

/// Per-chunk sums of the curve: `(Σ value, references)` at each `k`.
type Sums = Vec<(f64, usize)>;

/// The curve: the references in fixed chunks, each chunk's sums added in order.
fn follow<N: NormKernel>(
    x: &Points,
    s: &DivergenceSettings,
    refs: usize,
    eps: Option<f64>,
    progress: &Progress,
) -> Divergence {
    progress.add_total(refs as u64);
    // Kantz: boxes just wider than ε hold every neighbour in the 3 × 3 around a point
    let boxes = Boxes::new(x, refs, eps.map(|e| e * (1.0 + 1e-9)));
    let chunks = refs.div_ceil(CHUNK);
    let parts: Vec<Sums> = map_init(
        chunks,
        || (vec![0.0; s.horizon + 1], Vec::new()),
        |(acc, found), c| {
            let mut sums = vec![(0.0, 0usize); s.horizon + 1];
            if progress.is_cancelled() {
                return sums;
            }
            let range = c * CHUNK..((c + 1) * CHUNK).min(refs);
            for i in range.clone() {
                match eps {
                    None => nearest_pair::<N>(x, s, &boxes, i, &mut sums),
                    Some(e) => neighbourhood::<N>(x, s, &boxes, i, e, (acc, found), &mut sums),
                }
            }
            progress.advance(range.len() as u64);
            sums
        },
    );
    let mut total = vec![(0.0, 0usize); s.horizon + 1];
    for part in parts {
        for (t, p) in total.iter_mut().zip(part) {
            t.0 += p.0;
            t.1 += p.1;
        }
    }
    Divergence {
        curve: total
            .iter()
            .map(|&(v, n)| if n > 0 { v / n as f64 } else { 0.0 })
            .collect(),
        references: total.iter().map(|t| t.1).collect(),
    }
}

/// The nearest neighbour of reference `i` among the references, at least the Theiler window
/// away in time and at a distance > 0 (the lowest index among equally near ones): the boxes
/// ring by ring, until no box farther out can hold a nearer point.
pub(crate) fn nearest<N: NormKernel>(
    x: &Points,
    theiler: usize,
    boxes: &Boxes,
    i: usize,
) -> Option<(usize, f64)> {
    let centre = boxes.cell_of(x, i);
    let mut best: Option<(usize, f64)> = None;
    for ring in 0.. {
        let inside = boxes.ring(centre, ring, |j| {
            if i.abs_diff(j) < theiler.max(1) {
                return;
            }
            let d = pair_distance::<N>(x, i, j);
            if d > 0.0 && best.is_none_or(|(bj, b)| (d, j) < (b, bj)) {
                best = Some((j, d));
            }
        });
        // every point of the rings beyond is at least `ring × side` away
        if !inside || best.is_some_and(|(_, b)| b < ring as f64 * boxes.side()) {
            break;
        }
    }
    best
}

/// Rosenstein's pair: `i` and its nearest neighbour `j`, `ln |x_{i+k} − x_{j+k}|` added at
/// each `k` where it is > 0.
fn nearest_pair<N: NormKernel>(
    x: &Points,
    s: &DivergenceSettings,
    boxes: &Boxes,
    i: usize,
    sums: &mut [(f64, usize)],
) {
    let Some((j, _)) = nearest::<N>(x, s.theiler, boxes, i) else {
        return;
    };
    for (k, sum) in sums.iter_mut().enumerate() {
        let d = pair_distance::<N>(x, i + k, j + k);
        if d > 0.0 {
            sum.0 += d.ln();
            sum.1 += 1;
        }
    }
}

/// Kantz's neighbourhood of `i`: the mean distance of its neighbours' futures at each `k`,
/// whose logarithm is added where it is > 0. The neighbours are added in ascending order.
fn neighbourhood<N: NormKernel>(
    x: &Points,
    s: &DivergenceSettings,
    boxes: &Boxes,
    i: usize,
    eps: f64,
    (acc, found): (&mut [f64], &mut Vec<usize>),
    sums: &mut [(f64, usize)],
) {
    found.clear();
    let centre = boxes.cell_of(x, i);
    for ring in 0..2 {
        boxes.ring(centre, ring, |j| {
            if i.abs_diff(j) >= s.theiler.max(1) && pair_distance::<N>(x, i, j) <= eps {
                found.push(j);
            }
        });
    }
    if found.is_empty() {
        return;
    }
    found.sort_unstable();
    acc.fill(0.0);
    for &j in found.iter() {
        for (k, a) in acc.iter_mut().enumerate() {
            *a += pair_distance::<N>(x, i + k, j + k);
        }
    }
    for (sum, &a) in sums.iter_mut().zip(acc.iter()) {
        let mean = a / found.len() as f64;
        if mean > 0.0 {
            sum.0 += mean.ln();
            sum.1 += 1;
        }
    }
}

/// `|x_a − x_b|` in norm `N`.
pub(crate) fn pair_distance<N: NormKernel>(x: &Points, a: usize, b: usize) -> f64 {
    let mut acc = 0.0;
    for d in 0..x.dims() {
        let c = x.coord(d);
        acc = N::accumulate_one(acc, c[a] - c[b]);
    }
    N::finish(acc)
}
