//! Passes over all pair distances without storing them: the phase-space diameter, RR(ε) for many
//! ε at once, and the exact ε of a target recurrence rate by selection.

use crate::kernel::{NormKernel, with_norm_kernel};
use crate::{Comparison, Conventions, Norm, Points, Progress, RqaError};
use roadchaos_parallel::fold_range;

/// Calls `visit(state, distances)` with every distance `|x_i − x_{i+k}|`, `k >= k_min`, in blocks of
/// up to 64 along the diagonals (each unordered pair once), folding per-task states and merging.
/// Once `progress` is cancelled the diagonals left are skipped (the caller then returns
/// [`RqaError::Cancelled`]).
fn pair_pass<S: Send>(
    x: &Points,
    norm: Norm,
    progress: &Progress,
    k_min: usize,
    init: impl Fn() -> S + Sync + Send,
    visit: impl Fn(&mut S, &[f64]) + Sync + Send,
    merge: impl Fn(S, S) -> S + Sync + Send,
) -> S {
    fn run<N: NormKernel, S: Send>(
        x: &Points,
        progress: &Progress,
        k_min: usize,
        init: &(dyn Fn() -> S + Sync + Send),
        visit: &(dyn Fn(&mut S, &[f64]) + Sync + Send),
        merge: &(dyn Fn(S, S) -> S + Sync + Send),
    ) -> S {
        let n = x.len();
        let dims = x.dims();
        let body = |mut st: S, k: usize| {
            if progress.is_cancelled() {
                return st;
            }
            let len = n - k;
            let mut off = 0;
            let mut out = [0.0f64; 64];
            while off < len {
                let cnt = (len - off).min(64);
                if cnt == 64 {
                    let mut acc = [0.0f64; 64];
                    for d in 0..dims {
                        let c = x.coord(d);
                        let a: &[f64; 64] = c[off..off + 64].try_into().expect("64");
                        let b: &[f64; 64] = c[off + k..off + k + 64].try_into().expect("64");
                        N::accumulate(&mut acc, a, b);
                    }
                    for t in 0..64 {
                        out[t] = N::finish(acc[t]);
                    }
                } else {
                    for t in 0..cnt {
                        let mut acc = 0.0;
                        for d in 0..dims {
                            let c = x.coord(d);
                            acc = N::accumulate_one(acc, c[off + t] - c[off + k + t]);
                        }
                        out[t] = N::finish(acc);
                    }
                }
                visit(&mut st, &out[..cnt]);
                off += cnt;
            }
            st
        };
        fold_range(k_min.max(1)..n, init, body, merge)
    }
    with_norm_kernel!(norm, K => run::<K, S>(x, progress, k_min, &init, &visit, &merge))
}

/// The phase-space diameter: the largest distance between two points (0 for one point).
pub fn diameter(x: &Points, norm: Norm) -> f64 {
    // a fresh progress is never cancelled
    diameter_with(x, norm, &Progress::new()).unwrap_or_default()
}

/// [`diameter`] that stops with [`RqaError::Cancelled`] once `progress` is cancelled.
pub(crate) fn diameter_with(x: &Points, norm: Norm, progress: &Progress) -> Result<f64, RqaError> {
    let d = pair_pass(
        x,
        norm,
        progress,
        1,
        || 0.0f64,
        |m, d| *m = d.iter().fold(*m, |a, &b| a.max(b)),
        f64::max,
    );
    progress.unless_cancelled(d, RqaError::Cancelled)
}

/// A Theiler window that leaves no cell of an `N × N` matrix (`w ≥ N`, `w ≥ 1`): no ε reaches
/// any recurrence rate there (the measures of such a matrix are 0 by the 0/0 = 0 convention).
fn check_theiler(name: &'static str, window: usize, n: usize) -> Result<(), RqaError> {
    if window > 0 && window >= n {
        return Err(RqaError::TheilerTooWide { name, window, n });
    }
    Ok(())
}

/// Number of cells with `|i − j| >= w` in an `N × N` matrix: `(N − w)(N − w + 1)` for `w >= 1`.
fn cells_outside(n: usize, w: usize) -> u64 {
    if w == 0 {
        (n as u64) * (n as u64)
    } else if w > n {
        0
    } else {
        let k = (n - w) as u64;
        k * (k + 1)
    }
}

/// The recurrence rate of an auto-recurrence matrix for every ε in `eps` (any order), in one pass
/// over the pair distances, exactly as [`rqa`](crate::rqa) defines it (its comparison and RR
/// Theiler window from `conv`): `O(N)` memory, `O(N² log K)` time.
///
/// ```
/// use roadchaos_rqa::{Norm, Points, Profile, Progress, recurrence_rates};
/// let p = Points::from_columns(vec![vec![0.0, 1.0, 3.0]]).unwrap();
/// let rr = recurrence_rates(&p, Norm::Euclidean, &[0.5, 1.0, 2.5], &Profile::Paper.conventions(), &Progress::new()).unwrap();
/// // pairs at distance 1, 2, 3; with the LOI: 3/9, 5/9, 7/9
/// assert_eq!(rr, vec![3.0 / 9.0, 5.0 / 9.0, 7.0 / 9.0]);
/// ```
///
/// `progress` counts the pairs compared; [`Progress::cancel`] stops the pass with
/// [`RqaError::Cancelled`].
pub fn recurrence_rates(
    x: &Points,
    norm: Norm,
    eps: &[f64],
    conv: &Conventions,
    progress: &Progress,
) -> Result<Vec<f64>, RqaError> {
    for &e in eps {
        if !(e.is_finite() && e > 0.0) {
            return Err(RqaError::BadThreshold {
                name: "epsilon",
                value: e,
            });
        }
    }
    let mut order: Vec<usize> = (0..eps.len()).collect();
    order.sort_by(|&a, &b| eps[a].total_cmp(&eps[b]));
    let sorted: Vec<f64> = order.iter().map(|&i| eps[i]).collect();
    let k = sorted.len();
    let less = conv.comparison == Comparison::Less;
    let counts = pair_pass(
        x,
        norm,
        progress,
        conv.theiler_rr,
        || vec![0u64; k + 1],
        |c, ds| {
            for &d in ds {
                // first ε for which d is recurrent
                let idx = if less {
                    sorted.partition_point(|&e| e <= d)
                } else {
                    sorted.partition_point(|&e| e < d)
                };
                c[idx] += 1;
            }
        },
        |mut a, b| {
            for (x, y) in a.iter_mut().zip(&b) {
                *x += y;
            }
            a
        },
    );
    let counts = progress.unless_cancelled(counts, RqaError::Cancelled)?;
    let n = x.len();
    let loi = if conv.theiler_rr == 0 { n as u64 } else { 0 };
    let cells = cells_outside(n, conv.theiler_rr) as f64;
    let mut out = vec![0.0; k];
    let mut cum = 0u64;
    for (pos, &orig) in order.iter().enumerate() {
        cum += counts[pos];
        out[orig] = if cells > 0.0 {
            (loi + 2 * cum) as f64 / cells
        } else {
            0.0
        };
    }
    Ok(out)
}

/// The smallest ε whose recurrence rate (as [`recurrence_rates`] defines it) is at least `target`,
/// found exactly: a histogram pass over the pair distances brackets the rank, a second pass
/// collects the distances in that bin (refining further if the bin is crowded), and selection
/// picks the value. `O(N)` memory plus the bin's contents.
///
/// The rank is exact: `q`, the fewest pairs whose recurrence rate `(LOI + 2q) / cells` (in the
/// floating point in which [`rqa`](crate::rqa) computes RR) reaches the target, so that ε is the
/// `q`-th smallest pair distance (ties included) with `≤`, and the next double above it with
/// `<`. If the line of identity alone reaches the target (`w_rr = 0`, `target ≤ 1/N`), the
/// answer is `ε = 0` with `≤` (and the smallest positive double with `<`, under which `ε = 0`
/// makes nothing recurrent).
///
/// ```
/// use roadchaos_rqa::{Conventions, Norm, Points, Profile, Progress, epsilon_for_recurrence_rate};
/// // pair distances 1, 2, 3, 4, 6, 7, 8, 12, 14, 15; RR(ε = 1) = (5 + 2) / 25 = 0.28
/// let p = Points::from_columns(vec![vec![0.0, 1.0, 3.0, 7.0, 15.0]]).unwrap();
/// let c = Profile::Paper.conventions();
/// assert_eq!(epsilon_for_recurrence_rate(&p, Norm::Euclidean, 0.28, &c, &Progress::new()).unwrap(), 1.0);
/// assert_eq!(epsilon_for_recurrence_rate(&p, Norm::Euclidean, 0.2, &c, &Progress::new()).unwrap(), 0.0);
/// ```
///
/// `progress` counts the pairs compared; [`Progress::cancel`] stops the pass with
/// [`RqaError::Cancelled`].
pub fn epsilon_for_recurrence_rate(
    x: &Points,
    norm: Norm,
    target: f64,
    conv: &Conventions,
    progress: &Progress,
) -> Result<f64, RqaError> {
    if !(target > 0.0 && target <= 1.0) {
        return Err(RqaError::BadRecurrenceRate { rr: target });
    }
    let n = x.len();
    let w = conv.theiler_rr;
    check_theiler("theiler_rr", w, n)?;
    let cells = cells_outside(n, w);
    let loi = if w == 0 { n as u64 } else { 0 };
    let pairs: u64 = (w.max(1)..n).map(|k| (n - k) as u64).sum();
    let rate = |q: u64| (loi + 2 * q) as f64 / cells as f64;
    let less = conv.comparison == Comparison::Less;
    if rate(0) >= target {
        return Ok(if less { 0.0f64.next_up() } else { 0.0 });
    }
    // the smallest q with rate(q) >= target: rate(lo) < target <= rate(hi) (rate(pairs) = 1)
    let (mut lo, mut hi) = (0u64, pairs);
    while hi - lo > 1 {
        let mid = lo + (hi - lo) / 2;
        if rate(mid) >= target {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let q = hi;
    let finish = |d: f64| if less { d.next_up() } else { d };
    // bracket [lo, hi) refined until the rank's bin is small enough to collect
    const BINS: usize = 1 << 14;
    const CAP: u64 = 1 << 22;
    let (mut lo, mut hi) = (
        0.0f64,
        diameter_bound(x, norm) * (1.0 + 1e-12) + f64::MIN_POSITIVE,
    );
    let mut rank = q; // rank within [lo, hi), 1-based
    loop {
        let width = (hi - lo) / BINS as f64;
        let bin_of = |d: f64| (((d - lo) / width) as usize).min(BINS - 1);
        let hist = pair_pass(
            x,
            norm,
            progress,
            w,
            || vec![0u64; BINS],
            |h, ds| {
                for &d in ds {
                    if d >= lo && d < hi {
                        h[bin_of(d)] += 1;
                    }
                }
            },
            |mut a, b| {
                for (x, y) in a.iter_mut().zip(&b) {
                    *x += y;
                }
                a
            },
        );
        let hist = progress.unless_cancelled(hist, RqaError::Cancelled)?;
        let mut cum = 0u64;
        let mut b = 0;
        while b < BINS && cum + hist[b] < rank {
            cum += hist[b];
            b += 1;
        }
        let b = b.min(BINS - 1);
        rank -= cum;
        let (blo, bhi) = (
            lo + b as f64 * width,
            if b == BINS - 1 {
                hi
            } else {
                lo + (b + 1) as f64 * width
            },
        );
        if hist[b] <= CAP || bhi <= blo.next_up() {
            let mut vals = pair_pass(
                x,
                norm,
                progress,
                w,
                Vec::new,
                |v, ds| {
                    v.extend(
                        ds.iter()
                            .copied()
                            .filter(|&d| d >= lo && d < hi && bin_of(d) == b),
                    )
                },
                |mut a, b| {
                    a.extend(b);
                    a
                },
            );
            progress.unless_cancelled((), RqaError::Cancelled)?;
            let r = (rank as usize).clamp(1, vals.len().max(1)) - 1;
            if vals.is_empty() {
                return Ok(finish(blo));
            }
            let (_, v, _) = vals.select_nth_unstable_by(r, f64::total_cmp);
            return Ok(finish(*v));
        }
        lo = blo;
        hi = bhi;
    }
}

/// An upper bound of the diameter from the bounding box, `O(N m)`.
fn diameter_bound(x: &Points, norm: Norm) -> f64 {
    let ranges: Vec<f64> = (0..x.dims())
        .map(|d| {
            let c = x.coord(d);
            let (mn, mx) = c
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                    (a.min(v), b.max(v))
                });
            mx - mn
        })
        .collect();
    match norm {
        Norm::Euclidean => ranges.iter().map(|r| r * r).sum::<f64>().sqrt(),
        Norm::Maximum => ranges.iter().fold(0.0, |a, &b| a.max(b)),
        Norm::Manhattan => ranges.iter().sum(),
    }
}
