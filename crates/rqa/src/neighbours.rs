//! Thresholds by neighbours: a fixed amount of nearest neighbours (FAN; pyunicorn's
//! `local_recurrence_rate`, the CRP Toolbox's `fan`, RecurrenceAnalysis.jl's
//! `LocalRecurrenceRate`), each column of the matrix its point's `k` nearest points.

use crate::analysis::{check_conventions, from_statistics};
use crate::kernel::{kth_neighbour_distances, with_thresholds_per_column};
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
/// assert_eq!(a.recurrences, 10 * 495);
/// assert!(a.measures.det > 0.9);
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
    check_conventions(conventions)?;
    let n = x.len();
    if k == 0 || k >= n {
        return Err(RqaError::BadNeighbours { k, n });
    }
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
