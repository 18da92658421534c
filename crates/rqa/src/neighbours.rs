//! Thresholds by neighbours: a fixed amount of nearest neighbours (FAN; pyunicorn's
//! `local_recurrence_rate`, the CRP Toolbox's `fan`, RecurrenceAnalysis.jl's
//! `LocalRecurrenceRate`), each column of the matrix its point's `k` nearest points, and the
//! adaptive neighbourhood size (pyunicorn's `adaptive_neighborhood_size`), `k` rounds of
//! symmetric links to each point's nearest point not linked yet.

use crate::analysis::{check_conventions, from_statistics};
use crate::kernel::{
    Linked, kth_neighbour_distances, nearest_neighbours, with_thresholds_per_column,
};
use crate::statistics::by_squares;
use crate::{Analysis, Comparison, Conventions, Norm, Points, RqaError};
use roadchaos_parallel::Progress;

/// How the diagonal lines of a matrix that is not symmetric are counted.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Diagonals {
    /// Every diagonal of both triangles (and the LOI by the conventions).
    BothTriangles,
    /// The upper triangle's diagonals, each line counted twice, the LOI left out: pyunicorn's
    /// reading of every matrix (its `diagline_dist` runs over one triangle and doubles it),
    /// here the triangle above the LOI of the matrix whose columns hold the neighbours (the
    /// triangle below it in pyunicorn's rows).
    UpperDoubled,
}

/// RQA with a fixed amount of nearest neighbours: column `j` holds the `k` points nearest to
/// `x_j`, itself among them, `R_ij = [|x_i − x_j| ≤ δ_j]` with `δ_j` the distance to its `k`-th
/// nearest point (with [`Comparison::Less`], `< δ_j` with `δ_j` the distance to the `(k + 1)`-th,
/// pyunicorn's form: its `local_recurrence_rate = f` is `k = ⌊f (N − 1)⌋` here). Each column
/// holds exactly `k` recurrences where distances do not tie at `δ_j` (more with `≤`, fewer with
/// `<` where they do); RR is `k / N` then. The matrix is not symmetric: the whole matrix is
/// swept (vertical lines run down the columns, pyunicorn's rows), and its diagonal lines are
/// counted as `diagonals` says. `epsilon` in the result is the mean of the `δ_j`.
///
/// The `δ_j` come from a pass over all pairs (a selection among each point's `N` distances,
/// `O(N)` memory per thread), as long as the analysis.
///
/// ```
/// use roadchaos_rqa::{Diagonals, Norm, Points, Profile, Progress, fan_rqa};
/// let x: Vec<f64> = (0..500).map(|i| (0.1 * i as f64).sin() + 0.01 * (i % 7) as f64).collect();
/// let p = Points::delay_embedding(&x, 2, 5).unwrap();
/// let conv = Profile::Paper.conventions();
/// let a = fan_rqa(&p, Norm::Euclidean, 10, &conv, Diagonals::BothTriangles, &Progress::new()).unwrap();
/// // ten recurrences in each of the 495 columns
/// assert_eq!((a.recurrences, a.measures.rr), (10 * 495, 10.0 / 495.0));
/// ```
///
/// `progress` counts the pairs of both passes; [`Progress::cancel`] stops the run with
/// [`RqaError::Cancelled`].
pub fn fan_rqa(
    x: &Points,
    norm: Norm,
    k: usize,
    conventions: &Conventions,
    diagonals: Diagonals,
    progress: &Progress,
) -> Result<Analysis, RqaError> {
    let n = check_neighbours(x, k, conventions)?;
    let cmp = conventions.comparison;
    let rank = if cmp == Comparison::Less { k + 1 } else { k };
    let deltas = kth_neighbour_distances(x, norm, rank, progress);
    let upper = diagonals == Diagonals::UpperDoubled;
    let mut layers = progress.unless_cancelled(
        with_thresholds_per_column(x, norm, &deltas, cmp, upper, |src| {
            by_squares(src, conventions, progress)
        }),
        RqaError::Cancelled,
    )?;
    let (histograms, counts) = layers.pop().expect("one layer");
    let mean = deltas.iter().sum::<f64>() / n as f64;
    Ok(from_statistics(histograms, counts, mean, conventions))
}

/// RQA with the adaptive neighbourhood size (Xu, Zhang, Small & Judd 2008, as pyunicorn's
/// `adaptive_neighborhood_size` builds it): in each of `k` rounds every point, in order, is
/// linked both ways to its nearest point it is not linked to yet (its `r`-th nearest on in
/// round `r`, the first `r` being linked already). So each point is linked to at least its `k`
/// nearest points, the matrix is symmetric, and the LOI is not recurrent. Swept whole like
/// [`fan_rqa`] (with [`Diagonals::UpperDoubled`], pyunicorn's reading, the same lines as both
/// triangles but for the LOI). `epsilon` in the result is the mean distance to the `k`-th
/// nearest point.
///
/// Memory: each point's nearest points in order, `4 k` at first (deeper where a round needs
/// them), and its links: [`adaptive_memory_estimate`].
///
/// ```
/// use roadchaos_rqa::{Diagonals, Norm, Points, Profile, Progress, adaptive_rqa};
/// let x: Vec<f64> = (0..400).map(|i| (0.1 * i as f64).sin() + 0.01 * (i % 7) as f64).collect();
/// let p = Points::delay_embedding(&x, 2, 5).unwrap();
/// let conv = Profile::Pyunicorn.conventions();
/// let a = adaptive_rqa(&p, Norm::Euclidean, 5, &conv, Diagonals::UpperDoubled, &Progress::new()).unwrap();
/// assert!(a.recurrences >= 5 * 395 && a.recurrences % 2 == 0);
/// ```
///
/// `progress` counts the pairs of both passes; [`Progress::cancel`] stops the run with
/// [`RqaError::Cancelled`].
pub fn adaptive_rqa(
    x: &Points,
    norm: Norm,
    k: usize,
    conventions: &Conventions,
    diagonals: Diagonals,
    progress: &Progress,
) -> Result<Analysis, RqaError> {
    check_neighbours(x, k, conventions)?;
    let (links, mean) = adaptive_links(x, norm, k, progress);
    progress.unless_cancelled((), RqaError::Cancelled)?;
    let src = Linked {
        rows: &links,
        upper: diagonals == Diagonals::UpperDoubled,
    };
    let mut layers = by_squares(&src, conventions, progress);
    progress.unless_cancelled((), RqaError::Cancelled)?;
    let (histograms, counts) = layers.pop().expect("one layer");
    Ok(from_statistics(histograms, counts, mean, conventions))
}

/// The conventions and `1 ≤ k < N` checked; `N`.
fn check_neighbours(x: &Points, k: usize, conventions: &Conventions) -> Result<usize, RqaError> {
    check_conventions(conventions)?;
    let n = x.len();
    if k == 0 || k >= n {
        return Err(RqaError::BadNeighbours { k, n });
    }
    Ok(n)
}

/// Bytes [`adaptive_rqa`] needs for `n` points and `k` neighbours (besides the sweep's `O(N)`):
/// each point's `4 k` nearest points and about `2 k` links, 4 bytes each.
pub fn adaptive_memory_estimate(n: usize, k: usize) -> u64 {
    (n as u64) * (6 * k as u64 + 8) * 4
}

/// The links of the adaptive neighbourhood size, each point's sorted, and the mean distance
/// to the `k`-th nearest point.
fn adaptive_links(x: &Points, norm: Norm, k: usize, progress: &Progress) -> (Vec<Vec<u32>>, f64) {
    let n = x.len();
    progress.add_total((n as u64) * (n as u64));
    let depth = (4 * k).min(n - 1);
    let mut nearest: Vec<(Vec<u32>, f64)> = roadchaos_parallel::map_init(
        n,
        || (),
        |_, j| {
            if progress.is_cancelled() {
                return (Vec::new(), 0.0);
            }
            progress.advance(n as u64);
            nearest_neighbours(x, norm, j, (depth, k))
        },
    );
    let kth = nearest.iter().map(|(_, d)| d).sum::<f64>() / n as f64;
    let mut links: Vec<Vec<u32>> = vec![Vec::new(); n];
    for round in 0..k {
        if progress.is_cancelled() {
            break;
        }
        for l in 0..n {
            let mut at = round;
            while at < n - 1 {
                if at >= nearest[l].0.len() {
                    let deeper = (2 * nearest[l].0.len()).clamp(at + 1, n - 1);
                    nearest[l] = nearest_neighbours(x, norm, l, (deeper, k));
                }
                let m = nearest[l].0[at];
                if let Err(slot) = links[l].binary_search(&m) {
                    links[l].insert(slot, m);
                    let back = links[m as usize].binary_search(&(l as u32)).unwrap_err();
                    links[m as usize].insert(back, l as u32);
                    break;
                }
                at += 1;
            }
        }
    }
    (links, kth)
}
