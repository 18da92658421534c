//! Every measure for many thresholds from one sweep over the pairs: each square of the matrix
//! is computed once, each distance tested against every ε, and each threshold's matrix feeds
//! its own run trackers.

use crate::analysis::{check_conventions, from_statistics, resolve_epsilon, same_dims};
use crate::kernel::with_layers;
use crate::squares::MAX_LAYERS;
use crate::statistics::by_squares;
use crate::{Analysis, Conventions, Norm, Points, RqaError, Settings, Threshold};
use roadchaos_parallel::Progress;

/// The analyses of the auto-recurrence of `x` at each of `thresholds`, in their order: each
/// equal bit for bit to [`rqa`](crate::rqa) with the matrix-free engine and those settings,
/// from one sweep over the pairs per 16 distinct thresholds (the matrices of the smaller ε are
/// subsets of the larger's: the distances are computed once and the bounding balls screen with
/// the largest ε). Memory grows with the thresholds of a sweep:
/// [`thresholds_memory_estimate`].
///
/// A [`Threshold`] relative to the data is resolved first (a target recurrence rate by its
/// own exact search, a pass over the pairs each).
///
/// ```
/// use roadchaos_rqa::{Engine, Norm, Points, Profile, Progress, Settings, Threshold, rqa, rqa_thresholds};
/// let x: Vec<f64> = (0..400).map(|i| (0.2 * i as f64).sin()).collect();
/// let p = Points::delay_embedding(&x, 2, 4).unwrap();
/// let conv = Profile::Paper.conventions();
/// let grid: Vec<Threshold> = [0.05, 0.1, 0.2].map(Threshold::Fixed).to_vec();
/// let all = rqa_thresholds(&p, Norm::Euclidean, &conv, &grid, &Progress::new()).unwrap();
/// let one = rqa(&p, &Settings::new(Norm::Euclidean, 0.1, Profile::Paper), Engine::MatrixFree, &Progress::new()).unwrap();
/// assert_eq!(all[1], one);
/// assert!(all[0].measures.rr < all[1].measures.rr && all[1].measures.rr < all[2].measures.rr);
/// ```
///
/// `progress` counts the matrix entries tested, once per sweep; [`Progress::cancel`] stops the
/// run with [`RqaError::Cancelled`].
pub fn rqa_thresholds(
    x: &Points,
    norm: Norm,
    conventions: &Conventions,
    thresholds: &[Threshold],
    progress: &Progress,
) -> Result<Vec<Analysis>, RqaError> {
    over_thresholds(x, None, norm, conventions, thresholds, progress)
}

/// [`rqa_thresholds`] of the cross recurrence of `x` (rows) and `y` (columns): each analysis
/// equal bit for bit to [`cross_rqa`](crate::cross_rqa) with the matrix-free engine; a
/// [`Threshold`] relative to the data is taken from `x`.
pub fn cross_rqa_thresholds(
    x: &Points,
    y: &Points,
    norm: Norm,
    conventions: &Conventions,
    thresholds: &[Threshold],
    progress: &Progress,
) -> Result<Vec<Analysis>, RqaError> {
    same_dims(x, y)?;
    over_thresholds(x, Some(y), norm, conventions, thresholds, progress)
}

/// Bytes of working memory [`rqa_thresholds`] needs for `n` points (rows or columns, the
/// larger) and `thresholds` of them with `workers` threads: per threshold of a sweep (at most
/// 16) each worker's three histograms, the merged ones, the run trackers of every column and
/// diagonal and the per-diagonal counts; an upper bound used to refuse runs before they start.
pub fn thresholds_memory_estimate(n: usize, thresholds: usize, workers: usize) -> u64 {
    let (n, layers) = (n as u64 + 1, thresholds.clamp(1, MAX_LAYERS) as u64);
    let histograms = 3 * 8 * n * (workers.max(1) as u64 + 2);
    // a column's tracker 16 bytes, two diagonals' trackers of 20 bytes and their counts
    let trackers = 16 * n + 2 * (20 + 8) * n;
    layers * (histograms + trackers) + 16 * n
}

fn over_thresholds(
    x: &Points,
    y: Option<&Points>,
    norm: Norm,
    conventions: &Conventions,
    thresholds: &[Threshold],
    progress: &Progress,
) -> Result<Vec<Analysis>, RqaError> {
    check_conventions(conventions)?;
    if thresholds.is_empty() {
        return Err(RqaError::NoThresholds);
    }
    let eps = thresholds
        .iter()
        .map(|&threshold| {
            let settings = Settings {
                norm,
                threshold,
                conventions: *conventions,
            };
            resolve_epsilon(x, &settings, progress)
        })
        .collect::<Result<Vec<f64>, _>>()?;
    // each distinct ε once, ascending, in sweeps of at most MAX_LAYERS
    let mut distinct = eps.clone();
    distinct.sort_by(f64::total_cmp);
    distinct.dedup();
    let mut analyses = Vec::with_capacity(distinct.len());
    for chunk in distinct.chunks(MAX_LAYERS) {
        let layers = with_layers(x, y, norm, chunk, conventions.comparison, |src| {
            by_squares(src, conventions, progress)
        });
        let layers = progress.unless_cancelled(layers, RqaError::Cancelled)?;
        for ((histograms, counts), &e) in layers.into_iter().zip(chunk) {
            analyses.push(from_statistics(histograms, counts, e, conventions));
        }
    }
    Ok(eps
        .iter()
        .map(|e| {
            let at = distinct.partition_point(|d| d < e);
            analyses[at].clone()
        })
        .collect())
}
