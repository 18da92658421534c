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
}

/// `R_ij = [|x_i − y_j| ≤ ε]` for two point sets in the same space (`y = x`: auto-recurrence).
pub(crate) struct Pairwise<'a, N> {
    x: &'a Points,
    y: &'a Points,
    test: Test,
    auto: bool,
    _norm: N,
}

impl<'a, N: NormKernel> Pairwise<'a, N> {
    pub(crate) fn new(x: &'a Points, y: &'a Points, test: Test, auto: bool, norm: N) -> Self {
        Self {
            x,
            y,
            test,
            auto,
            _norm: norm,
        }
    }

    #[inline(always)]
    fn words(&self, i0: usize, j0: usize, len: usize, out: &mut [u64], column: bool) {
        fill_words::<N>(self.x, self.y, self.test, i0, j0, len, out, column);
    }
}

/// The hot loop of both engines, compiled for AVX2+FMA and AVX-512 besides the baseline and
/// chosen at run time (the `multiversion` crate: safe dispatch on detected CPU features); the
/// generic build of x86-64 has only SSE2, two lanes.
#[multiversion::multiversion(targets(
    "x86_64+avx512f+avx512bw+avx512vl+avx512dq+avx2+fma",
    "x86_64+avx2+fma"
))]
fn fill_words<N: NormKernel>(
    x: &Points,
    y: &Points,
    test: Test,
    i0: usize,
    j0: usize,
    len: usize,
    out: &mut [u64],
    column: bool,
) {
    let dims = x.dims();
    for (w, word) in out.iter_mut().enumerate() {
        let base = w * 64;
        let cnt = len.saturating_sub(base).min(64);
        if cnt == 64 {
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
            *word = test.pack::<N>(&acc);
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
            *word = bits;
        }
    }
}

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
