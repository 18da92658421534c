//! The hot loops: 64 recurrence tests per pass along a column or in a 64 × 64 square,
//! groups screened by the window balls, compiled for AVX-512 and AVX2 besides the baseline.

use super::balls::{Balls, MARGIN, WINDOW};
use super::norms::{NormKernel, RecurrenceTest, mask_le_each};
use crate::Points;

/// The two point sets of a pairwise source and the window balls of the rows' points.
pub(super) struct PairSides<'a> {
    pub(super) x: &'a Points,
    pub(super) y: &'a Points,
    pub(super) xb: &'a Balls,
    /// The single-precision screen's allowance for rounding ([`single_precision_slack`]), or
    /// `None` where coordinates are too large for it (the AVX-512 kernel's only).
    #[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]
    pub(super) slack: Option<f64>,
}

/// Coordinates up to this magnitude keep every square and sum of the single-precision screen
/// finite.
const SINGLE_PRECISION_RANGE: f64 = 1e15;

/// What rounding the points to single precision can change a distance by, at most (in the
/// units of the points, whatever the norm): `2 u Σ_d M_d`, `u = 2⁻²⁴` and `M_d` the largest
/// `|coordinate d|` of either side (each point moves by at most `u Σ_d M_d` in the Manhattan
/// norm, which bounds the other two), and twice the smallest subnormal per coordinate for
/// those that round below the normal range. `None` beyond [`SINGLE_PRECISION_RANGE`].
pub(super) fn single_precision_slack(x: &Points, y: &Points) -> Option<f64> {
    let mut sum = 0.0;
    for d in 0..x.dims() {
        let m = x
            .coord(d)
            .iter()
            .chain(y.coord(d))
            .fold(0.0f64, |m, v| m.max(v.abs()));
        if m > SINGLE_PRECISION_RANGE {
            return None;
        }
        sum += m;
    }
    // f32::EPSILON = 2u
    let subnormal = f64::from(f32::from_bits(1));
    Some(f64::from(f32::EPSILON) * sum + 2.0 * subnormal * x.dims() as f64)
}

/// The 64 groups of 8 lanes of eight consecutive words of column `j0` from row `i0` on: bit
/// `8w + q` clear when the balls prove that no pair of group `q` of word `w` recurs.
#[inline(always)]
fn groups_needed<N: NormKernel>(s: &PairSides, test: RecurrenceTest, i0: usize, j0: usize) -> u64 {
    let mut acc = [0.0f64; 64];
    for d in 0..s.x.dims() {
        N::accumulate_scalar(&mut acc, s.xb.centres(d, i0), s.y.coord(d)[j0]);
    }
    let rr = s.xb.radii(i0);
    let eps = test.eps * (1.0 + MARGIN);
    let mut reach = [0.0f64; 64];
    let mut dist = [0.0f64; 64];
    for t in 0..64 {
        reach[t] = rr[t] + eps;
    }
    for t in 0..64 {
        dist[t] = acc[t] * (1.0 - MARGIN);
        reach[t] = N::to_acc(reach[t]);
    }
    mask_le_each(&dist, &reach)
}

/// The hot loop of both engines, compiled for AVX2+FMA and AVX-512 besides the baseline and
/// chosen at run time (the `multiversion` crate: safe dispatch on detected CPU features); the
/// generic build of x86-64 has only SSE2, two lanes.
#[multiversion::multiversion(targets(
    "x86_64+avx512f+avx512bw+avx512vl+avx512dq+avx2+fma+popcnt+bmi1+bmi2+lzcnt",
    "x86_64+avx2+fma+popcnt+bmi1+bmi2+lzcnt"
))]
pub(super) fn fill_words<N: NormKernel>(
    s: &PairSides,
    test: RecurrenceTest,
    i0: usize,
    j0: usize,
    len: usize,
    out: &mut [u64],
) {
    let (x, y) = (s.x, s.y);
    let dims = x.dims();
    let mut w = 0;
    while w < out.len() {
        let base = w * 64;
        if len >= base + 64 * WINDOW && dims <= COMPACT_DIMS {
            // WINDOW whole words: screen their groups with the window balls, then compute only
            // the groups that may recur, packed eight at a time into one 64-lane pass
            let mut left = groups_needed::<N>(s, test, i0 + base, j0);
            let words = &mut out[w..w + WINDOW];
            words.fill(0);
            while left != 0 {
                let (slots, n) = take_groups(&mut left);
                let mut acc = [0.0f64; 64];
                for d in 0..dims {
                    let (xc, yc) = (x.coord(d), y.coord(d));
                    let mut a = [0.0f64; 64];
                    for (k, &g) in slots[..n].iter().enumerate() {
                        let r = i0 + base + WINDOW * g;
                        a[WINDOW * k..WINDOW * (k + 1)].copy_from_slice(&xc[r..r + WINDOW]);
                    }
                    N::accumulate_scalar(&mut acc, &a, yc[j0]);
                }
                let bits = test.pack::<N>(&acc);
                for (k, &g) in slots[..n].iter().enumerate() {
                    let group = (bits >> (WINDOW * k)) & ((1u64 << WINDOW) - 1);
                    let cell = WINDOW * g;
                    words[cell / 64] |= group << (cell % 64);
                }
            }
            w += WINDOW;
            continue;
        }
        let cnt = len.saturating_sub(base).min(64);
        out[w] = if cnt == 64 {
            let mut acc = [0.0f64; 64];
            for d in 0..dims {
                let a: &[f64; 64] = x.coord(d)[i0 + base..i0 + base + 64]
                    .try_into()
                    .expect("64 lanes");
                N::accumulate_scalar(&mut acc, a, y.coord(d)[j0]);
            }
            test.pack::<N>(&acc)
        } else {
            let mut bits = 0u64;
            for t in 0..cnt {
                let mut acc = 0.0;
                for d in 0..dims {
                    acc = N::accumulate_one(acc, x.coord(d)[i0 + base + t] - y.coord(d)[j0]);
                }
                bits |= u64::from(test.exact(N::finish(acc))) << t;
            }
            bits
        };
        w += 1;
    }
}

/// The next (up to) eight groups still to compute: their indices (lowest set bits of `left`,
/// which loses them) and how many; eight groups of [`WINDOW`] lanes fill one 64-lane pass.
#[inline(always)]
fn take_groups(left: &mut u64) -> ([usize; 64 / WINDOW], usize) {
    let mut slots = [0usize; 64 / WINDOW];
    let mut n = 0;
    while *left != 0 && n < slots.len() {
        slots[n] = left.trailing_zeros() as usize;
        *left &= *left - 1;
        n += 1;
    }
    (slots, n)
}

/// Embedding dimensions up to which [`fill_words`] screens and packs groups (the per-dimension
/// buffers live on the stack); higher dimensions compute whole words.
pub(super) const COMPACT_DIMS: usize = 16;

/// A whole 64 × 64 square (rows `i0..i0 + 64`, columns `j0..j0 + 64`) as column words: the eight
/// row windows' balls screen each column point (8 columns × 8 groups per 64-lane pass), then
/// the groups that may recur are computed eight at a time, as in [`fill_words`].
#[inline(always)]
pub(super) fn fill_square<N: NormKernel>(
    s: &PairSides,
    test: RecurrenceTest,
    i0: usize,
    j0: usize,
    out: &mut [u64; 64],
) {
    fill_squares::<N>(
        s,
        std::slice::from_ref(&test),
        i0,
        j0,
        std::slice::from_mut(out),
    );
}

/// [`fill_square`] for several thresholds at once, `tests` in ascending order of ε: the balls
/// screen with the largest, each group that may recur is computed once and tested against
/// every threshold (from the largest down, stopping at the first it fails: the recurrences of
/// a smaller ε are a subset), square `l` of `out` for `tests[l]`.
#[multiversion::multiversion(targets(
    "x86_64+avx512f+avx512bw+avx512vl+avx512dq+avx2+fma+popcnt+bmi1+bmi2+lzcnt",
    "x86_64+avx2+fma+popcnt+bmi1+bmi2+lzcnt"
))]
pub(super) fn fill_squares<N: NormKernel>(
    s: &PairSides,
    tests: &[RecurrenceTest],
    i0: usize,
    j0: usize,
    out: &mut [[u64; 64]],
) {
    let (x, y) = (s.x, s.y);
    let dims = x.dims();
    let largest = tests.len() - 1;
    let eps = tests[largest].eps * (1.0 + MARGIN);
    let radii = s.xb.radii8(i0);
    for square in out.iter_mut() {
        *square = [0; 64];
    }
    for cb in 0..8 {
        // lane 8c + q: row window q against column point j0 + 8 cb + c
        let mut acc = [0.0f64; 64];
        for d in 0..dims {
            let centres = s.xb.centres8(d, i0);
            let yc = &y.coord(d)[j0 + 8 * cb..j0 + 8 * cb + 8];
            let mut a = [0.0f64; 64];
            let mut b = [0.0f64; 64];
            for c in 0..8 {
                a[8 * c..8 * c + 8].copy_from_slice(centres);
                b[8 * c..8 * c + 8].fill(yc[c]);
            }
            N::accumulate(&mut acc, &a, &b);
        }
        let mut dist = [0.0f64; 64];
        let mut reach = [0.0f64; 64];
        for c in 0..8 {
            for q in 0..8 {
                reach[8 * c + q] = N::to_acc(radii[q] + eps);
            }
        }
        for t in 0..64 {
            dist[t] = acc[t] * (1.0 - MARGIN);
        }
        let mut left = mask_le_each(&dist, &reach);
        while left != 0 {
            let (slots, n) = take_groups(&mut left);
            let mut acc = [0.0f64; 64];
            for d in 0..dims {
                let (xc, yc) = (x.coord(d), y.coord(d));
                let mut a = [0.0f64; 64];
                let mut b = [0.0f64; 64];
                for (k, &g) in slots[..n].iter().enumerate() {
                    let (c, q) = (g / 8, g % 8);
                    let r = i0 + 8 * q;
                    a[8 * k..8 * k + 8].copy_from_slice(&xc[r..r + 8]);
                    b[8 * k..8 * k + 8].fill(yc[j0 + 8 * cb + c]);
                }
                N::accumulate(&mut acc, &a, &b);
            }
            // the lanes past the groups taken hold zero distances
            let taken = if n == 8 { !0 } else { (1u64 << (8 * n)) - 1 };
            for l in (0..tests.len()).rev() {
                let bits = tests[l].pack::<N>(&acc) & taken;
                if bits == 0 {
                    break;
                }
                for (k, &g) in slots[..n].iter().enumerate() {
                    let (c, q) = (g / 8, g % 8);
                    out[l][8 * cb + c] |= ((bits >> (8 * k)) & 0xff) << (8 * q);
                }
            }
        }
    }
}
