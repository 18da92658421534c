//! Passes over all pair distances without storing them: the phase-space diameter, RR(ε) for many
//! ε at once, and the exact ε of a target recurrence rate by selection.

use crate::kernel::{NormKernel, with_norm_kernel};
use crate::parallel::fold_range;
use crate::{Comparison, Conventions, Norm, Points, RqaError};

/// Calls `visit(state, distances)` with every distance `|x_i − x_{i+k}|`, `k >= k_min`, in blocks of
/// up to 64 along the diagonals (each unordered pair once), folding per-task states and merging.
fn pair_pass<S: Send>(
    x: &Points,
    norm: Norm,
    k_min: usize,
    init: impl Fn() -> S + Sync + Send,
    visit: impl Fn(&mut S, &[f64]) + Sync + Send,
    merge: impl Fn(S, S) -> S + Sync + Send,
) -> S {
    fn run<N: NormKernel, S: Send>(
        x: &Points,
        k_min: usize,
        init: &(dyn Fn() -> S + Sync + Send),
        visit: &(dyn Fn(&mut S, &[f64]) + Sync + Send),
        merge: &(dyn Fn(S, S) -> S + Sync + Send),
    ) -> S {
        let n = x.len();
        let dims = x.dims();
        let body = |mut st: S, k: usize| {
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
    with_norm_kernel!(norm, K => run::<K, S>(x, k_min, &init, &visit, &merge))
}

/// The phase-space diameter: the largest distance between two points (0 for one point).
pub fn diameter(x: &Points, norm: Norm) -> f64 {
    pair_pass(
        x,
        norm,
        1,
        || 0.0f64,
        |m, d| *m = d.iter().fold(*m, |a, &b| a.max(b)),
        f64::max,
    )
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
/// use roadchaos_rqa::{Norm, Points, Profile, recurrence_rates};
/// let p = Points::from_columns(vec![vec![0.0, 1.0, 3.0]]).unwrap();
/// let rr = recurrence_rates(&p, Norm::Euclidean, &[0.5, 1.0, 2.5], &Profile::Paper.conventions()).unwrap();
/// // pairs at distance 1, 2, 3; with the LOI: 3/9, 5/9, 7/9
/// assert_eq!(rr, vec![3.0 / 9.0, 5.0 / 9.0, 7.0 / 9.0]);
/// ```
pub fn recurrence_rates(
    x: &Points,
    norm: Norm,
    eps: &[f64],
    conv: &Conventions,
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
/// picks the value. `O(N)` memory plus the bin's contents. If the line of identity alone reaches
/// the target (`w_rr = 0` and `target <= 1/N`), the smallest pair distance is returned.
pub fn epsilon_for_recurrence_rate(
    x: &Points,
    norm: Norm,
    target: f64,
    conv: &Conventions,
) -> Result<f64, RqaError> {
    if !(target > 0.0 && target <= 1.0) {
        return Err(RqaError::BadRecurrenceRate { rr: target });
    }
    let n = x.len();
    let w = conv.theiler_rr;
    let cells = cells_outside(n, w);
    let loi = if w == 0 { n as u64 } else { 0 };
    let needed = (target * cells as f64).ceil() as u64;
    let pairs: u64 = (w.max(1)..n).map(|k| (n - k) as u64).sum();
    let q = needed
        .saturating_sub(loi)
        .div_ceil(2)
        .clamp(1, pairs.max(1));
    let less = conv.comparison == Comparison::Less;
    let finish = |d: f64| {
        if less {
            d.next_up()
        } else {
            d.max(f64::MIN_POSITIVE)
        }
    };
    if pairs == 0 {
        return Ok(f64::MIN_POSITIVE);
    }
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
