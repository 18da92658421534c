//! A recurrence matrix with a threshold per column: `R_ij = [|x_i − x_j| ≤ δ_j]` (or `<`), the
//! fixed amount of nearest neighbours (each column's `δ_j` the distance to its `k`-th nearest
//! point), which is not symmetric.

use super::balls::Balls;
use super::loops::{PairSides, fill_words, single_precision_slack};
use super::norms::{NormKernel, RecurrenceTest, distance, with_norm_kernel};
use super::source::Source;
use crate::{Comparison, Norm, Points};
use roadchaos_parallel::Progress;

/// `R_ij = [|x_i − x_j| ≤ δ_j]`, a test per column.
pub(crate) struct PerColumn<'a, N> {
    x: &'a Points,
    xb: Balls,
    slack: Option<f64>,
    tests: Vec<RecurrenceTest>,
    /// Count only the upper triangle's diagonal lines, doubled.
    upper: bool,
    _norm: std::marker::PhantomData<N>,
}

impl<N: NormKernel> Source for PerColumn<'_, N> {
    fn rows(&self) -> usize {
        self.x.len()
    }
    fn cols(&self) -> usize {
        self.x.len()
    }
    fn symmetric(&self) -> bool {
        false
    }
    fn upper_diagonals_only(&self) -> bool {
        self.upper
    }
    fn column(&self, i0: usize, j: usize, len: usize, out: &mut [u64]) {
        let sides = PairSides {
            x: self.x,
            y: self.x,
            xb: &self.xb,
            slack: self.slack,
        };
        fill_words::<N>(&sides, self.tests[j], i0, j, len, out);
    }
    fn square(&self, i0: usize, j0: usize, rows: usize, cols: usize, out: &mut [u64; 64]) {
        *out = [0; 64];
        for (c, word) in out.iter_mut().enumerate().take(cols) {
            self.column(i0, j0 + c, rows, std::slice::from_mut(word));
        }
    }
}

/// Calls `f` with the [`Source`] of `x` whose column `j` tests against `thresholds[j]`
/// (`upper`: its diagonal lines those of the upper triangle, doubled).
pub(crate) fn with_thresholds_per_column<R>(
    x: &Points,
    norm: Norm,
    thresholds: &[f64],
    cmp: Comparison,
    upper: bool,
    f: impl FnOnce(&dyn Source) -> R,
) -> R {
    let tests = thresholds
        .iter()
        .map(|&t| RecurrenceTest::new(norm, t, cmp))
        .collect();
    with_norm_kernel!(norm, K => f(&PerColumn::<K> {
        x,
        xb: Balls::new::<K>(x),
        slack: single_precision_slack(x, x),
        tests,
        upper,
        _norm: std::marker::PhantomData,
    }))
}

/// The distance from point `j` to its `k`-th nearest point (`k >= 1`; the point itself is the
/// first), for every `j`, by selection among all `N` distances (`O(N)` memory per thread);
/// the distances as the engines compute them, so that a test against them is exact. Counts
/// the pairs in `progress` and stops (with zeros) once it is cancelled.
pub(crate) fn kth_neighbour_distances(
    x: &Points,
    norm: Norm,
    k: usize,
    progress: &Progress,
) -> Vec<f64> {
    with_norm_kernel!(norm, K => kth::<K>(x, k, progress))
}

fn kth<N: NormKernel>(x: &Points, k: usize, progress: &Progress) -> Vec<f64> {
    let (n, dims) = (x.len(), x.dims());
    progress.add_total((n as u64) * (n as u64));
    let scratch = || (vec![0.0f64; n], vec![0.0f64; dims], vec![0.0f64; dims]);
    roadchaos_parallel::map_init(n, scratch, |(all, a, b), j| {
        if progress.is_cancelled() {
            return 0.0;
        }
        progress.advance(n as u64);
        for (d, v) in a.iter_mut().enumerate() {
            *v = x.coord(d)[j];
        }
        for (i, slot) in all.iter_mut().enumerate() {
            for (d, v) in b.iter_mut().enumerate() {
                *v = x.coord(d)[i];
            }
            *slot = distance::<N>(b, a);
        }
        *all.select_nth_unstable_by(k - 1, f64::total_cmp).1
    })
}

/// The `depth` nearest points of point `j` (itself left out), nearest first, ties by index,
/// and the distance to the `rank`-th of them (`1 <= rank <= depth`): by selection among all
/// `N` distances, as the engines compute them.
pub(crate) fn nearest_neighbours(
    x: &Points,
    norm: Norm,
    j: usize,
    (depth, rank): (usize, usize),
) -> (Vec<u32>, f64) {
    with_norm_kernel!(norm, K => nearest::<K>(x, j, depth, rank))
}

fn nearest<N: NormKernel>(x: &Points, j: usize, depth: usize, rank: usize) -> (Vec<u32>, f64) {
    let (n, dims) = (x.len(), x.dims());
    let a: Vec<f64> = (0..dims).map(|d| x.coord(d)[j]).collect();
    let mut b = vec![0.0f64; dims];
    let mut all: Vec<(f64, u32)> = (0..n)
        .filter(|&i| i != j)
        .map(|i| {
            for (d, v) in b.iter_mut().enumerate() {
                *v = x.coord(d)[i];
            }
            (distance::<N>(&b, &a), i as u32)
        })
        .collect();
    let order = |p: &(f64, u32), q: &(f64, u32)| p.0.total_cmp(&q.0).then(p.1.cmp(&q.1));
    let take = depth.min(all.len());
    if take < all.len() {
        all.select_nth_unstable_by(take, order);
        all.truncate(take);
    }
    all.sort_unstable_by(order);
    let at = all.get(rank.max(1) - 1).map_or(0.0, |p| p.0);
    (all.into_iter().map(|(_, i)| i).collect(), at)
}
