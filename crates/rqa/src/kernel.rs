//! Distance kernels: 64 recurrence tests at a time, packed into a `u64` word (bit `t` is entry
//! `t`). Coordinates are read as contiguous slices (structure of arrays), so the per-lane loops
//! vectorise; the norm is a type parameter, so the inner loop has no branch on it.

use crate::{Comparison, Norm, Points};

/// A norm as a compile-time strategy: accumulate one coordinate's differences into the lanes.
pub(crate) trait NormKernel: Copy + Send + Sync {
    /// `acc[t] ⊕= f(a[t] − b[t])` over the 64 lanes.
    fn accumulate(acc: &mut [f64; 64], a: &[f64; 64], b: &[f64; 64]);
    /// The same with `b` broadcast.
    fn accumulate_scalar(acc: &mut [f64; 64], a: &[f64; 64], b: f64);
    /// One lane, for tails.
    fn accumulate_one(acc: f64, diff: f64) -> f64;
    /// Distance from the accumulated value (square root for the Euclidean norm).
    fn finish(acc: f64) -> f64;
    /// The accumulated value of a distance (its square for the Euclidean norm): the inverse of
    /// [`finish`](Self::finish), monotone, so that bounds are compared without square roots.
    fn to_acc(d: f64) -> f64;
}

/// The distance of two points in norm `N` (as the engines accumulate it, dimension by dimension).
pub(crate) fn distance<N: NormKernel>(a: &[f64], b: &[f64]) -> f64 {
    N::finish(
        a.iter()
            .zip(b)
            .fold(0.0, |acc, (x, y)| N::accumulate_one(acc, x - y)),
    )
}

#[derive(Clone, Copy)]
pub(crate) struct Euclid;
#[derive(Clone, Copy)]
pub(crate) struct Sup;
#[derive(Clone, Copy)]
pub(crate) struct Taxi;

impl NormKernel for Euclid {
    #[inline(always)]
    fn accumulate(acc: &mut [f64; 64], a: &[f64; 64], b: &[f64; 64]) {
        for t in 0..64 {
            let d = a[t] - b[t];
            acc[t] += d * d;
        }
    }
    #[inline(always)]
    fn accumulate_scalar(acc: &mut [f64; 64], a: &[f64; 64], b: f64) {
        for t in 0..64 {
            let d = a[t] - b;
            acc[t] += d * d;
        }
    }
    #[inline(always)]
    fn accumulate_one(acc: f64, diff: f64) -> f64 {
        acc + diff * diff
    }
    #[inline(always)]
    fn finish(acc: f64) -> f64 {
        acc.sqrt()
    }
    #[inline(always)]
    fn to_acc(d: f64) -> f64 {
        d * d
    }
}

impl NormKernel for Sup {
    #[inline(always)]
    fn accumulate(acc: &mut [f64; 64], a: &[f64; 64], b: &[f64; 64]) {
        for t in 0..64 {
            acc[t] = acc[t].max((a[t] - b[t]).abs());
        }
    }
    #[inline(always)]
    fn accumulate_scalar(acc: &mut [f64; 64], a: &[f64; 64], b: f64) {
        for t in 0..64 {
            acc[t] = acc[t].max((a[t] - b).abs());
        }
    }
    #[inline(always)]
    fn accumulate_one(acc: f64, diff: f64) -> f64 {
        acc.max(diff.abs())
    }
    #[inline(always)]
    fn finish(acc: f64) -> f64 {
        acc
    }
    #[inline(always)]
    fn to_acc(d: f64) -> f64 {
        d
    }
}

impl NormKernel for Taxi {
    #[inline(always)]
    fn accumulate(acc: &mut [f64; 64], a: &[f64; 64], b: &[f64; 64]) {
        for t in 0..64 {
            acc[t] += (a[t] - b[t]).abs();
        }
    }
    #[inline(always)]
    fn accumulate_scalar(acc: &mut [f64; 64], a: &[f64; 64], b: f64) {
        for t in 0..64 {
            acc[t] += (a[t] - b).abs();
        }
    }
    #[inline(always)]
    fn accumulate_one(acc: f64, diff: f64) -> f64 {
        acc + diff.abs()
    }
    #[inline(always)]
    fn finish(acc: f64) -> f64 {
        acc
    }
    #[inline(always)]
    fn to_acc(d: f64) -> f64 {
        d
    }
}

/// The recurrence test on accumulated values: lanes `<= lo` are certainly recurrent, lanes
/// `> hi` certainly not, lanes in between (only at the rounding boundary of `ε²`) are decided on
/// the exact distance.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Test {
    lo: f64,
    hi: f64,
    eps: f64,
    less: bool,
}

impl Test {
    pub(crate) fn new(norm: Norm, eps: f64, cmp: Comparison) -> Self {
        let less = cmp == Comparison::Less;
        match norm {
            Norm::Euclidean => {
                let e2 = eps * eps;
                Test {
                    lo: e2 * (1.0 - 8.0 * f64::EPSILON),
                    hi: e2 * (1.0 + 8.0 * f64::EPSILON),
                    eps,
                    less,
                }
            }
            Norm::Maximum | Norm::Manhattan => {
                let t = if less { eps.next_down() } else { eps };
                Test {
                    lo: t,
                    hi: t,
                    eps,
                    less,
                }
            }
        }
    }

    /// Whether a distance is recurrent.
    #[inline(always)]
    pub(crate) fn exact(&self, d: f64) -> bool {
        if self.less {
            d < self.eps
        } else {
            d <= self.eps
        }
    }

    #[inline(always)]
    fn pack<N: NormKernel>(&self, acc: &[f64; 64]) -> u64 {
        let maybe = mask_le(acc, self.hi);
        if maybe == 0 || self.lo.to_bits() == self.hi.to_bits() {
            return maybe;
        }
        let mut sure = mask_le(acc, self.lo);
        let mut undecided = maybe & !sure;
        while undecided != 0 {
            let t = undecided.trailing_zeros() as usize;
            if self.exact(N::finish(acc[t])) {
                sure |= 1 << t;
            }
            undecided &= undecided - 1;
        }
        sure
    }
}

/// Bit `t` set where `acc[t] <= bound`: the comparisons are made into bytes (a vectorisable
/// loop), then eight bytes at a time are gathered into bits by one multiplication.
#[inline(always)]
fn mask_le(acc: &[f64; 64], bound: f64) -> u64 {
    let mut bytes = [0u8; 64];
    for t in 0..64 {
        bytes[t] = u8::from(acc[t] <= bound);
    }
    let mut mask = 0u64;
    for (g, chunk) in bytes.chunks_exact(8).enumerate() {
        let v = u64::from_le_bytes(chunk.try_into().expect("8 bytes"));
        // bytes 0/1 → bit i of byte i collected into the top byte
        mask |= (v.wrapping_mul(0x0102_0408_1020_4080) >> 56) << (8 * g);
    }
    mask
}

/// Bit `t` set where `a[t] <= b[t]` (as [`mask_le`], with a bound per lane).
#[inline(always)]
fn mask_le_each(a: &[f64; 64], b: &[f64; 64]) -> u64 {
    let mut mask = 0u64;
    for t in 0..64 {
        mask |= u64::from(a[t] <= b[t]) << t;
    }
    mask
}

/// Points per window of [`Balls`].
const WINDOW: usize = 8;

/// Relative safety margin of the ball test, far above its rounding errors (a few ulps).
const MARGIN: f64 = 1e-9;

/// A bounding ball (in the norm of the analysis) of every window of [`WINDOW`] consecutive
/// points, stored by phase (`s mod 8`) so that the windows starting at `s, s + 8, …, s + 504` —
/// the eight 8-lane groups of each of eight consecutive 64-entry words — are contiguous and are
/// tested with the same 64-lane loops as the distances.
///
/// Consecutive points of a trajectory are close in phase space, so a window's ball is small. By
/// the triangle inequality no pair of a group recurs when the centres are farther apart than the
/// two radii plus ε; a word none of whose eight groups can recur is zero without a distance
/// computed. The test keeps a relative margin of 1e-9 on both sides, so it discards only pairs
/// whose distance exceeds ε by far more than rounding: the matrix is exactly the one computed
/// without it.
pub(crate) struct Balls {
    centre: Vec<f64>,
    radius: Vec<f64>,
    /// Windows per phase.
    per_phase: usize,
    dims: usize,
}

impl Balls {
    pub(crate) fn new<N: NormKernel>(p: &Points) -> Self {
        let (n, dims) = (p.len(), p.dims());
        let per_phase = n.div_ceil(WINDOW) + 1;
        let mut centre = vec![0.0; WINDOW * dims * per_phase];
        // windows that do not fit are never pruned
        let mut radius = vec![f64::INFINITY; WINDOW * per_phase];
        let mut c = vec![0.0; dims];
        for s in 0..(n + 1).saturating_sub(WINDOW) {
            let (phase, r) = (s % WINDOW, s / WINDOW);
            for (d, cd) in c.iter_mut().enumerate() {
                // the centre of the window's bounding box
                let w = &p.coord(d)[s..s + WINDOW];
                let lo = w.iter().copied().fold(f64::INFINITY, f64::min);
                let hi = w.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                *cd = 0.5 * (lo + hi);
                centre[(phase * dims + d) * per_phase + r] = *cd;
            }
            let mut rad: f64 = 0.0;
            for t in s..s + WINDOW {
                let mut acc = 0.0;
                for (d, cd) in c.iter().enumerate() {
                    acc = N::accumulate_one(acc, p.coord(d)[t] - cd);
                }
                rad = rad.max(N::finish(acc));
            }
            radius[phase * per_phase + r] = rad * (1.0 + MARGIN);
        }
        Self {
            centre,
            radius,
            per_phase,
            dims,
        }
    }

    /// Coordinate `d` of the centres of the 64 windows starting at `s, s + 8, …, s + 504`.
    #[inline(always)]
    fn centres(&self, d: usize, s: usize) -> &[f64; 64] {
        let at = ((s % WINDOW) * self.dims + d) * self.per_phase + s / WINDOW;
        self.centre[at..at + 64].try_into().expect("64 windows")
    }

    /// Coordinate `d` of the centres of the 8 windows starting at `s, s + 8, …, s + 56`.
    #[inline(always)]
    fn centres8(&self, d: usize, s: usize) -> &[f64; 8] {
        let at = ((s % WINDOW) * self.dims + d) * self.per_phase + s / WINDOW;
        self.centre[at..at + 8].try_into().expect("8 windows")
    }

    /// The radii of the 8 windows starting at `s, s + 8, …, s + 56`.
    #[inline(always)]
    fn radii8(&self, s: usize) -> &[f64; 8] {
        let at = (s % WINDOW) * self.per_phase + s / WINDOW;
        self.radius[at..at + 8].try_into().expect("8 windows")
    }

    /// The radii of the same windows.
    #[inline(always)]
    fn radii(&self, s: usize) -> &[f64; 64] {
        let at = (s % WINDOW) * self.per_phase + s / WINDOW;
        self.radius[at..at + 64].try_into().expect("64 windows")
    }
}

/// A recurrence matrix that can be produced 64 entries at a time along a diagonal or a column.
pub(crate) trait Source: Sync {
    /// Rows (points of the first series).
    fn rows(&self) -> usize;
    /// Columns (points of the second series).
    fn cols(&self) -> usize;
    /// Auto-recurrence: symmetric with a recurrent LOI.
    fn symmetric(&self) -> bool;
    /// Bits of entries `(i0 + t, j0 + t)`, `t < len`, into `out` (`⌈len/64⌉` words; bits past
    /// `len` are zero).
    fn diagonal(&self, i0: usize, j0: usize, len: usize, out: &mut [u64]);
    /// Bits of entries `(i0 + t, j)`, `t < len`.
    fn column(&self, i0: usize, j: usize, len: usize, out: &mut [u64]);
    /// A tile of at most 64 × 64 entries as column words: bit `r` of `out[c]` is entry
    /// `(i0 + r, j0 + c)` for `r < rows`, `c < cols` (all other bits and words zero).
    fn tile(&self, i0: usize, j0: usize, rows: usize, cols: usize, out: &mut [u64; 64]);
}

/// `R_ij = [|x_i − y_j| ≤ ε]` for two point sets in the same space (`y = x`: auto-recurrence).
pub(crate) struct Pairwise<'a, N> {
    x: &'a Points,
    y: &'a Points,
    xb: Balls,
    /// The balls of `y`; `None` for auto-recurrence (those of `x`).
    yb: Option<Balls>,
    test: Test,
    auto: bool,
    _norm: N,
}

impl<'a, N: NormKernel> Pairwise<'a, N> {
    pub(crate) fn new(x: &'a Points, y: &'a Points, test: Test, auto: bool, norm: N) -> Self {
        Self {
            x,
            y,
            xb: Balls::new::<N>(x),
            yb: (!auto).then(|| Balls::new::<N>(y)),
            test,
            auto,
            _norm: norm,
        }
    }

    #[inline(always)]
    fn sides(&self) -> Sides<'_> {
        Sides {
            x: self.x,
            y: self.y,
            xb: &self.xb,
            yb: self.yb.as_ref().unwrap_or(&self.xb),
        }
    }

    #[inline(always)]
    fn words(&self, i0: usize, j0: usize, len: usize, out: &mut [u64], column: bool) {
        fill_words::<N>(&self.sides(), self.test, i0, j0, len, out, column);
    }
}

/// The two point sets of a pairwise source and their window balls.
struct Sides<'a> {
    x: &'a Points,
    y: &'a Points,
    xb: &'a Balls,
    yb: &'a Balls,
}

/// The 64 groups of 8 lanes of eight consecutive words starting at rows `i0` and columns `j0`
/// (diagonal) or at column `j0` (column): bit `8w + q` clear when the balls prove that no pair of
/// group `q` of word `w` recurs.
#[inline(always)]
fn groups_needed<N: NormKernel>(s: &Sides, test: Test, i0: usize, j0: usize, column: bool) -> u64 {
    let mut acc = [0.0f64; 64];
    for d in 0..s.x.dims() {
        let cr = s.xb.centres(d, i0);
        if column {
            N::accumulate_scalar(&mut acc, cr, s.y.coord(d)[j0]);
        } else {
            N::accumulate(&mut acc, cr, s.yb.centres(d, j0));
        }
    }
    let rr = s.xb.radii(i0);
    let eps = test.eps * (1.0 + MARGIN);
    let mut reach = [0.0f64; 64];
    let mut dist = [0.0f64; 64];
    if column {
        for t in 0..64 {
            reach[t] = rr[t] + eps;
        }
    } else {
        let rc = s.yb.radii(j0);
        for t in 0..64 {
            reach[t] = (rr[t] + rc[t]) * (1.0 + MARGIN) + eps;
        }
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
fn fill_words<N: NormKernel>(
    s: &Sides,
    test: Test,
    i0: usize,
    j0: usize,
    len: usize,
    out: &mut [u64],
    column: bool,
) {
    let (x, y) = (s.x, s.y);
    let dims = x.dims();
    let mut w = 0;
    while w < out.len() {
        let base = w * 64;
        if len >= base + 64 * WINDOW && dims <= COMPACT_DIMS {
            // WINDOW whole words: screen their groups with the window balls, then compute only
            // the groups that may recur, packed eight at a time into one 64-lane pass
            let jb = if column { j0 } else { j0 + base };
            let mut left = groups_needed::<N>(s, test, i0 + base, jb, column);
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
                    if column {
                        N::accumulate_scalar(&mut acc, &a, yc[j0]);
                    } else {
                        let mut b = [0.0f64; 64];
                        for (k, &g) in slots[..n].iter().enumerate() {
                            let c = jb + WINDOW * g;
                            b[WINDOW * k..WINDOW * (k + 1)].copy_from_slice(&yc[c..c + WINDOW]);
                        }
                        N::accumulate(&mut acc, &a, &b);
                    }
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
                if column {
                    N::accumulate_scalar(&mut acc, a, y.coord(d)[j0]);
                } else {
                    let b: &[f64; 64] = y.coord(d)[j0 + base..j0 + base + 64]
                        .try_into()
                        .expect("64 lanes");
                    N::accumulate(&mut acc, a, b);
                }
            }
            test.pack::<N>(&acc)
        } else {
            let mut bits = 0u64;
            for t in 0..cnt {
                let mut acc = 0.0;
                for d in 0..dims {
                    let b = if column {
                        y.coord(d)[j0]
                    } else {
                        y.coord(d)[j0 + base + t]
                    };
                    acc = N::accumulate_one(acc, x.coord(d)[i0 + base + t] - b);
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
const COMPACT_DIMS: usize = 16;

impl<N: NormKernel> Source for Pairwise<'_, N> {
    fn rows(&self) -> usize {
        self.x.len()
    }
    fn cols(&self) -> usize {
        self.y.len()
    }
    fn symmetric(&self) -> bool {
        self.auto
    }
    #[inline]
    fn diagonal(&self, i0: usize, j0: usize, len: usize, out: &mut [u64]) {
        self.words(i0, j0, len, out, false)
    }
    #[inline]
    fn column(&self, i0: usize, j: usize, len: usize, out: &mut [u64]) {
        self.words(i0, j, len, out, true)
    }
    fn tile(&self, i0: usize, j0: usize, rows: usize, cols: usize, out: &mut [u64; 64]) {
        if rows == 64 && cols == 64 && self.x.dims() <= COMPACT_DIMS {
            fill_tile::<N>(&self.sides(), self.test, i0, j0, out);
        } else {
            *out = [0; 64];
            for (c, word) in out.iter_mut().enumerate().take(cols) {
                self.words(i0, j0 + c, rows, std::slice::from_mut(word), true);
            }
        }
    }
}

/// A whole 64 × 64 tile (rows `i0..i0 + 64`, columns `j0..j0 + 64`) as column words: the eight
/// row windows' balls screen each column point (8 columns × 8 groups per 64-lane pass), then
/// the groups that may recur are computed eight at a time, as in [`fill_words`].
#[multiversion::multiversion(targets(
    "x86_64+avx512f+avx512bw+avx512vl+avx512dq+avx2+fma+popcnt+bmi1+bmi2+lzcnt",
    "x86_64+avx2+fma+popcnt+bmi1+bmi2+lzcnt"
))]
fn fill_tile<N: NormKernel>(s: &Sides, test: Test, i0: usize, j0: usize, out: &mut [u64; 64]) {
    let (x, y) = (s.x, s.y);
    let dims = x.dims();
    let eps = test.eps * (1.0 + MARGIN);
    let radii = s.xb.radii8(i0);
    *out = [0; 64];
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
            let bits = test.pack::<N>(&acc);
            for (k, &g) in slots[..n].iter().enumerate() {
                let (c, q) = (g / 8, g % 8);
                out[8 * cb + c] |= ((bits >> (8 * k)) & 0xff) << (8 * q);
            }
        }
    }
}

/// `R_ij = R^a_ij ∧ R^b_ij`: joint recurrence of two auto-recurrence matrices.
pub(crate) struct JointSource<'a> {
    pub(crate) a: &'a (dyn Source + 'a),
    pub(crate) b: &'a (dyn Source + 'a),
}

impl Source for JointSource<'_> {
    fn rows(&self) -> usize {
        self.a.rows()
    }
    fn cols(&self) -> usize {
        self.a.cols()
    }
    fn symmetric(&self) -> bool {
        self.a.symmetric() && self.b.symmetric()
    }
    fn diagonal(&self, i0: usize, j0: usize, len: usize, out: &mut [u64]) {
        self.a.diagonal(i0, j0, len, out);
        and_blocks(out, len, |off, l, tmp| {
            self.b.diagonal(i0 + off, j0 + off, l, tmp)
        });
    }
    fn column(&self, i0: usize, j: usize, len: usize, out: &mut [u64]) {
        self.a.column(i0, j, len, out);
        and_blocks(out, len, |off, l, tmp| self.b.column(i0 + off, j, l, tmp));
    }
    fn tile(&self, i0: usize, j0: usize, rows: usize, cols: usize, out: &mut [u64; 64]) {
        self.a.tile(i0, j0, rows, cols, out);
        let mut other = [0u64; 64];
        self.b.tile(i0, j0, rows, cols, &mut other);
        for (x, y) in out.iter_mut().zip(&other) {
            *x &= y;
        }
    }
}

/// `out &= b`, with `b` produced block by block by `fill(offset, length, words)`.
fn and_blocks(out: &mut [u64], len: usize, fill: impl Fn(usize, usize, &mut [u64])) {
    let mut tmp = [0u64; BLOCK_WORDS];
    for (chunk, o) in out.chunks_mut(BLOCK_WORDS).enumerate() {
        let off = chunk * BLOCK_WORDS * 64;
        fill(off, (len - off).min(BLOCK_WORDS * 64), &mut tmp[..o.len()]);
        for (x, y) in o.iter_mut().zip(&tmp) {
            *x &= y;
        }
    }
}

/// Words per streamed block (4096 entries): the unit of work of the engines.
pub(crate) const BLOCK_WORDS: usize = 64;

/// Calls `f` with a [`Source`] for auto- (`y = None`) or cross-recurrence of the given norm:
/// the one dynamic dispatch on the norm, outside every loop.
pub(crate) fn with_source<R>(
    x: &Points,
    y: Option<&Points>,
    norm: Norm,
    eps: f64,
    cmp: Comparison,
    f: impl FnOnce(&dyn Source) -> R,
) -> R {
    let test = Test::new(norm, eps, cmp);
    let (yy, auto) = match y {
        Some(y) => (y, false),
        None => (x, true),
    };
    match norm {
        Norm::Euclidean => f(&Pairwise::new(x, yy, test, auto, Euclid)),
        Norm::Maximum => f(&Pairwise::new(x, yy, test, auto, Sup)),
        Norm::Manhattan => f(&Pairwise::new(x, yy, test, auto, Taxi)),
    }
}
