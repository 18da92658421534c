//! Choosing the embedding of a scalar series: the delay from the autocorrelation or the auto
//! mutual information, the dimension by false nearest neighbours (Kennel, Brown & Abarbanel
//! 1992) or by Cao's method (Cao 1997), as the CRP Toolbox, TISEAN and DynamicalSystems.jl offer.

use crate::RqaError;
use roadchaos_parallel::map_in_order;

fn check_series(x: &[f64], needed: usize) -> Result<(), RqaError> {
    if let Some((index, &value)) = x.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(RqaError::NonFinite {
            index,
            dim: 0,
            value,
        });
    }
    if x.len() < needed {
        return Err(RqaError::SeriesTooShortFor { n: x.len(), needed });
    }
    Ok(())
}

/// The smallest and the largest value; a constant series is an error.
fn range(x: &[f64]) -> Result<(f64, f64), RqaError> {
    let (lo, hi) = x
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| {
            (l.min(v), h.max(v))
        });
    if hi <= lo {
        return Err(RqaError::ConstantSeries);
    }
    Ok((lo, hi))
}

fn mean(x: &[f64]) -> f64 {
    x.iter().sum::<f64>() / x.len() as f64
}

/// The autocorrelation `r(τ) = Σ_{t<N−τ} (x_t − x̄)(x_{t+τ} − x̄) / Σ_t (x_t − x̄)²` for
/// `τ = 0 … max_lag` (the biased estimator, the default of statsmodels' `acf` and the CRP
/// Toolbox: `r(0) = 1`, `|r| ≤ 1`). A constant series has no autocorrelation: an error.
///
/// ```
/// let x: Vec<f64> = (0..400).map(|t| (std::f64::consts::TAU * t as f64 / 40.0).sin()).collect();
/// let r = roadchaos_rqa::autocorrelation(&x, 20).unwrap();
/// assert_eq!(r[0], 1.0);
/// assert!(r[10].abs() < 0.02); // a quarter period
/// ```
pub fn autocorrelation(x: &[f64], max_lag: usize) -> Result<Vec<f64>, RqaError> {
    check_series(x, max_lag + 2)?;
    let m = mean(x);
    let d: Vec<f64> = x.iter().map(|v| v - m).collect();
    let var: f64 = d.iter().map(|v| v * v).sum();
    if var <= 0.0 {
        return Err(RqaError::ConstantSeries);
    }
    Ok((0..=max_lag)
        .map(|lag| {
            if lag == 0 {
                return 1.0;
            }
            d.iter().zip(&d[lag..]).map(|(a, b)| a * b).sum::<f64>() / var
        })
        .collect())
}

/// The auto mutual information `I(τ) = Σ_ab p_ab(τ) ln(p_ab(τ) / (p_a p_b))` in nats, for
/// `τ = 0 … max_lag`, of the pairs `(x_t, x_{t+τ})`, `t < N − τ`, on `bins` equal-width bins
/// over the range of the whole series (TISEAN's `mutual`; `p_a`, `p_b` the marginals of the
/// pairs). `I(0)` is the entropy of the binned series. A constant series is an error.
///
/// ```
/// // a staircase over 8 levels: I(0) is the entropy of 8 equal bins
/// let x: Vec<f64> = (0..800).map(|t| (t % 8) as f64).collect();
/// let i = roadchaos_rqa::mutual_information(&x, 3, 8).unwrap();
/// assert!((i[0] - 8f64.ln()).abs() < 1e-12);
/// ```
pub fn mutual_information(x: &[f64], max_lag: usize, bins: usize) -> Result<Vec<f64>, RqaError> {
    check_series(x, max_lag + 2)?;
    if bins < 2 {
        return Err(RqaError::BadBins { bins });
    }
    let (lo, hi) = range(x)?;
    let scale = bins as f64 / (hi - lo);
    let bin: Vec<usize> = x
        .iter()
        .map(|&v| (((v - lo) * scale) as usize).min(bins - 1))
        .collect();
    let lags: Vec<usize> = (0..=max_lag).collect();
    Ok(map_in_order(&lags, |&lag| {
        let pairs = x.len() - lag;
        let mut joint = vec![0u64; bins * bins];
        let (mut pa, mut pb) = (vec![0u64; bins], vec![0u64; bins]);
        for (&a, &b) in bin.iter().zip(&bin[lag..]) {
            joint[a * bins + b] += 1;
            pa[a] += 1;
            pb[b] += 1;
        }
        let n = pairs as f64;
        let mut info = 0.0;
        for a in 0..bins {
            for b in 0..bins {
                let c = joint[a * bins + b];
                if c > 0 {
                    let p = c as f64 / n;
                    info += p * (p * n * n / (pa[a] as f64 * pb[b] as f64)).ln();
                }
            }
        }
        info
    }))
}

/// The first local minimum of a curve over its lags: the smallest `τ ≥ 1` with
/// `c[τ] < c[τ − 1]` and `c[τ] ≤ c[τ + 1]` (`None` if the curve only falls or only rises).
/// Fraser & Swinney's (1986) choice of delay on the mutual information.
pub fn first_minimum(curve: &[f64]) -> Option<usize> {
    (1..curve.len().saturating_sub(1))
        .find(|&t| curve[t] < curve[t - 1] && curve[t] <= curve[t + 1])
}

/// The first lag `τ ≥ 1` at which the curve is at or below `level` (`0` for the first zero of
/// the autocorrelation, `1/e` for its decorrelation time); `None` if it stays above.
pub fn first_at_or_below(curve: &[f64], level: f64) -> Option<usize> {
    (1..curve.len()).find(|&t| curve[t] <= level)
}

/// The settings of the false-nearest-neighbour test (Kennel et al. 1992, both criteria).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FalseNeighbourSettings {
    /// A neighbour is false when the added coordinate moves it `rtol` times its distance apart,
    /// `|x_{i+dτ} − x_{j+dτ}| / R_d > rtol` (Kennel's 10 to 15).
    pub rtol: f64,
    /// … or when the distance in `d + 1` dimensions exceeds `atol` standard deviations of the
    /// series, `R_{d+1} / σ > atol` (Kennel's 2).
    pub atol: f64,
    /// Neighbours closer in time than this (`|i − j| ≤ theiler`) are not considered.
    pub theiler: usize,
}

impl Default for FalseNeighbourSettings {
    /// `rtol = 10`, `atol = 2`, no Theiler window.
    fn default() -> Self {
        Self {
            rtol: 10.0,
            atol: 2.0,
            theiler: 0,
        }
    }
}

/// The points of dimension `d` that also have an `(extra)`-th coordinate: `N − (d − 1 + extra) τ`.
fn usable(n: usize, d: usize, delay: usize, extra: usize) -> usize {
    n.saturating_sub((d - 1 + extra) * delay)
}

/// How distances are taken in a neighbour search.
#[derive(Clone, Copy, PartialEq)]
enum Metric {
    /// `√Σ d²` (false nearest neighbours).
    Euclidean,
    /// `max |d|` (Cao).
    Maximum,
}

/// Neighbour searches among the delay vectors of one series.
struct Neighbours<'a> {
    x: &'a [f64],
    delay: usize,
    theiler: usize,
}

impl Neighbours<'_> {
    /// The nearest neighbour of point `i` among the first `count` points of dimension `d`
    /// (coordinates `x_{i + kτ}`, `k < d`), more than `theiler` apart in time, at a distance > 0
    /// if `positive`: `(j, distance)`.
    fn nearest(
        &self,
        i: usize,
        d: usize,
        count: usize,
        metric: Metric,
        positive: bool,
    ) -> Option<(usize, f64)> {
        let (x, delay) = (self.x, self.delay);
        let mut best: Option<(usize, f64)> = None;
        for j in 0..count {
            if i.abs_diff(j) <= self.theiler {
                continue;
            }
            let mut acc: f64 = 0.0;
            for k in 0..d {
                let diff = x[i + k * delay] - x[j + k * delay];
                acc = match metric {
                    Metric::Maximum => acc.max(diff.abs()),
                    Metric::Euclidean => acc + diff * diff,
                };
            }
            let dist = match metric {
                Metric::Maximum => acc,
                Metric::Euclidean => acc.sqrt(),
            };
            if positive && dist <= 0.0 {
                continue;
            }
            if best.is_none_or(|(_, b)| dist < b) {
                best = Some((j, dist));
            }
        }
        best
    }
}

/// The fraction of false nearest neighbours in dimensions `d = 1 … max_dim` at delay `delay`
/// (element `d − 1`), Euclidean distances, brute-force neighbour search (`O(N²)` per
/// dimension, in parallel with the `rayon` feature). The embedding dimension is where the
/// fraction first drops to about zero ([`dimension_by_false_neighbours`]).
///
/// Point `i` of dimension `d` is `(x_i, x_{i+τ}, …, x_{i+(d−1)τ})`; only the `N − dτ` points that
/// have a `(d + 1)`-th coordinate take part. A neighbour at distance 0 is false when the added
/// coordinate separates them at all.
pub fn false_nearest_neighbours(
    x: &[f64],
    delay: usize,
    max_dim: usize,
    settings: &FalseNeighbourSettings,
) -> Result<Vec<f64>, RqaError> {
    check_embedding_search(x, delay, max_dim, 1, settings.theiler)?;
    let sigma = {
        let m = mean(x);
        (x.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / x.len() as f64).sqrt()
    };
    if sigma <= 0.0 {
        return Err(RqaError::ConstantSeries);
    }
    let search = Neighbours {
        x,
        delay,
        theiler: settings.theiler,
    };
    Ok((1..=max_dim)
        .map(|d| {
            let count = usable(x.len(), d, delay, 1);
            let points: Vec<usize> = (0..count).collect();
            let flags = map_in_order(&points, |&i| {
                let (j, r) = search.nearest(i, d, count, Metric::Euclidean, false)?;
                let extra = (x[i + d * delay] - x[j + d * delay]).abs();
                let first = if r > 0.0 {
                    extra / r > settings.rtol
                } else {
                    extra > 0.0
                };
                let second = (r * r + extra * extra).sqrt() / sigma > settings.atol;
                Some(first || second)
            });
            let counted = flags.iter().flatten().count();
            let false_ones = flags.iter().flatten().filter(|&&f| f).count();
            false_ones as f64 / counted.max(1) as f64
        })
        .collect())
}

/// The smallest dimension whose fraction of false nearest neighbours is at most `threshold`
/// (`fractions[d − 1]` for dimension `d`, as [`false_nearest_neighbours`] returns them).
pub fn dimension_by_false_neighbours(fractions: &[f64], threshold: f64) -> Option<usize> {
    fractions
        .iter()
        .position(|&f| f <= threshold)
        .map(|k| k + 1)
}

/// Cao's (1997) statistics for `d = 1 … max_dim`: `E1(d) = E(d + 1) / E(d)`, where `E(d)` is
/// the mean over points of `‖y_i(d + 1) − y_n(d + 1)‖ / ‖y_i(d) − y_n(d)‖` with `n` the nearest
/// neighbour of `i` in dimension `d` (maximum norm, at a distance > 0); `E1` stops changing near
/// 1 from the embedding dimension on. `E2(d) = E*(d + 1) / E*(d)`, `E*(d)` the mean of
/// `|x_{i+dτ} − x_{n+dτ}|`: about 1 for every `d` for random data, not for deterministic data.
#[derive(Debug, Clone, PartialEq)]
pub struct Cao {
    /// `E1(d)`, element `d − 1`.
    pub e1: Vec<f64>,
    /// `E2(d)`, element `d − 1`.
    pub e2: Vec<f64>,
}

/// [`Cao`]'s `E1` and `E2` at delay `delay` for `d = 1 … max_dim` (`O(N²)` per dimension).
pub fn cao(x: &[f64], delay: usize, max_dim: usize, theiler: usize) -> Result<Cao, RqaError> {
    check_embedding_search(x, delay, max_dim + 1, 1, theiler)?;
    // a constant series has no neighbour at a distance > 0: E(d) would be 0/0
    range(x)?;
    let search = Neighbours { x, delay, theiler };
    // E(d) and E*(d) for d = 1 … max_dim + 1
    let stats: Vec<(f64, f64)> = (1..=max_dim + 1)
        .map(|d| {
            let count = usable(x.len(), d, delay, 1);
            let points: Vec<usize> = (0..count).collect();
            let terms = map_in_order(&points, |&i| {
                let (j, r) = search.nearest(i, d, count, Metric::Maximum, true)?;
                let extra = (x[i + d * delay] - x[j + d * delay]).abs();
                Some((r.max(extra) / r, extra))
            });
            let used: Vec<(f64, f64)> = terms.into_iter().flatten().collect();
            let n = used.len().max(1) as f64;
            (
                used.iter().map(|t| t.0).sum::<f64>() / n,
                used.iter().map(|t| t.1).sum::<f64>() / n,
            )
        })
        .collect();
    let ratio = |a: f64, b: f64| if b > 0.0 { a / b } else { f64::NAN };
    Ok(Cao {
        e1: stats.windows(2).map(|w| ratio(w[1].0, w[0].0)).collect(),
        e2: stats.windows(2).map(|w| ratio(w[1].1, w[0].1)).collect(),
    })
}

/// The smallest dimension `d` at which Cao's `E1(d)` reaches `level` (0.9 is customary): from
/// there on, one more coordinate no longer separates neighbours.
pub fn dimension_by_cao(e1: &[f64], level: f64) -> Option<usize> {
    e1.iter().position(|&e| e >= level).map(|k| k + 1)
}

/// A neighbour search in up to `max_dim` dimensions needs `max_dim ≥ 1`, `delay ≥ 1` and at
/// least two points beyond the Theiler window in the largest dimension.
fn check_embedding_search(
    x: &[f64],
    delay: usize,
    max_dim: usize,
    extra: usize,
    theiler: usize,
) -> Result<(), RqaError> {
    if max_dim == 0 || delay == 0 {
        return Err(RqaError::BadEmbedding {
            m: max_dim,
            tau: delay,
        });
    }
    let span = (max_dim - 1 + extra)
        .checked_mul(delay)
        .and_then(|s| s.checked_add(theiler + 2))
        .ok_or(RqaError::EmbeddingOverflow {
            m: max_dim,
            tau: delay,
        })?;
    check_series(x, span)
}

/// How [`choose_delay`] chose.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DelayRule {
    /// The first local minimum of the auto mutual information (Fraser & Swinney 1986) that lies
    /// above its noise floor ([`mutual_information_floor`]).
    MutualInformationMinimum,
    /// No such minimum within the lags searched: the first lag at which the autocorrelation
    /// falls to `1/e` (1 for a map whose samples decorrelate at once, such as the logistic map,
    /// whose mutual information falls straight to the floor and then only fluctuates there).
    AutocorrelationOneOverE,
}

/// The level below which a binned mutual information cannot be told from that of independent
/// samples: three times the estimator's bias for them, `(B − 1)² / (2 n)` nats for `B` bins and
/// `n` pairs (Roulston 1999). A minimum at or below it is a fluctuation, not a delay.
pub fn mutual_information_floor(bins: usize, pairs: usize) -> f64 {
    let b = bins.saturating_sub(1) as f64;
    3.0 * b * b / (2.0 * pairs.max(1) as f64)
}

/// A delay chosen from the series, with the curves it was read from.
#[derive(Debug, Clone, PartialEq)]
pub struct DelayChoice {
    /// The delay `τ`, in samples.
    pub delay: usize,
    /// Which curve gave it.
    pub rule: DelayRule,
    /// `I(τ)`, `τ = 0 … max_lag`, nats.
    pub mutual_information: Vec<f64>,
    /// `r(τ)`, `τ = 0 … max_lag`.
    pub autocorrelation: Vec<f64>,
}

/// The delay of `x`: the first minimum of its mutual information on `bins` bins within
/// `τ ≤ max_lag` that lies above the noise floor ([`mutual_information_floor`]), else the first
/// lag where its autocorrelation falls to `1/e`; an error if neither happens within `max_lag`
/// (a series that decorrelates that slowly is undersampled for this search: give a larger
/// `max_lag` or the delay itself).
pub fn choose_delay(x: &[f64], max_lag: usize, bins: usize) -> Result<DelayChoice, RqaError> {
    let mutual = mutual_information(x, max_lag, bins)?;
    let acf = autocorrelation(x, max_lag)?;
    let floor = mutual_information_floor(bins, x.len().saturating_sub(max_lag));
    let significant = first_minimum(&mutual).filter(|&t| mutual[t] > floor);
    let (delay, rule) = match significant {
        Some(t) => (t, DelayRule::MutualInformationMinimum),
        None => (
            first_at_or_below(&acf, (-1.0f64).exp()).ok_or(RqaError::NoDelay { max_lag })?,
            DelayRule::AutocorrelationOneOverE,
        ),
    };
    Ok(DelayChoice {
        delay,
        rule,
        mutual_information: mutual,
        autocorrelation: acf,
    })
}

/// A dimension chosen by false nearest neighbours, with the fractions it was read from.
#[derive(Debug, Clone, PartialEq)]
pub struct DimensionChoice {
    /// The embedding dimension `m`.
    pub dim: usize,
    /// The fraction of false nearest neighbours in dimensions `1 … max_dim` searched.
    pub false_neighbours: Vec<f64>,
    /// The samples the search used (the first ones of the series).
    pub samples: usize,
}

/// The smallest dimension `≤ max_dim` at which at most `threshold` of the nearest neighbours
/// are false ([`false_nearest_neighbours`] at `delay`, on the first `samples` values of `x`: the
/// search is `O(samples²)` per dimension); an error naming the smallest fraction if none is.
pub fn choose_dimension(
    x: &[f64],
    delay: usize,
    max_dim: usize,
    threshold: f64,
    samples: usize,
    settings: &FalseNeighbourSettings,
) -> Result<DimensionChoice, RqaError> {
    let used = &x[..x.len().min(samples)];
    let fractions = false_nearest_neighbours(used, delay, max_dim, settings)?;
    let dim = dimension_by_false_neighbours(&fractions, threshold).ok_or_else(|| {
        RqaError::NoDimension {
            max_dim,
            smallest: fractions.iter().copied().fold(f64::INFINITY, f64::min),
            threshold,
        }
    })?;
    Ok(DimensionChoice {
        dim,
        false_neighbours: fractions,
        samples: used.len(),
    })
}

/// How a series' embedding is chosen when neither its delay nor its dimension is given:
/// [`choose_delay`] on `bins` bins up to [`EmbeddingSearch::max_lag_for`], then
/// [`choose_dimension`] at that delay. The defaults are the command line's `--dim auto --delay
/// auto` and the Python package's `dim="auto"`, so that both choose alike.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EmbeddingSearch {
    /// Bins of the mutual information (16, TISEAN's default).
    pub bins: usize,
    /// The largest lag searched (200; at most a tenth of the series).
    pub max_lag: usize,
    /// The largest dimension searched (10).
    pub max_dim: usize,
    /// The first dimension with at most this fraction of false neighbours is chosen (0.01).
    pub false_fraction: f64,
    /// Neighbours are searched among the first this many samples (4000: `O(n²)` per dimension).
    pub search_samples: usize,
    /// The false-nearest-neighbour test's criteria.
    pub false_neighbours: FalseNeighbourSettings,
}

impl Default for EmbeddingSearch {
    fn default() -> Self {
        Self {
            bins: 16,
            max_lag: 200,
            max_dim: 10,
            false_fraction: 0.01,
            search_samples: 4000,
            false_neighbours: FalseNeighbourSettings::default(),
        }
    }
}

impl EmbeddingSearch {
    /// The largest lag searched in a series of `n` samples: a tenth of it, between 2 and
    /// [`EmbeddingSearch::max_lag`].
    pub fn max_lag_for(&self, n: usize) -> usize {
        (n / 10).clamp(2, self.max_lag.max(2))
    }

    /// [`choose_delay`] of `x` with these settings.
    pub fn delay(&self, x: &[f64]) -> Result<DelayChoice, RqaError> {
        choose_delay(x, self.max_lag_for(x.len()), self.bins)
    }

    /// [`choose_dimension`] of `x` at `delay` with these settings.
    pub fn dimension(&self, x: &[f64], delay: usize) -> Result<DimensionChoice, RqaError> {
        choose_dimension(
            x,
            delay,
            self.max_dim,
            self.false_fraction,
            self.search_samples,
            &self.false_neighbours,
        )
    }
}
