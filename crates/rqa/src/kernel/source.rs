//! Recurrence matrices produced 64 entries at a time: the [`Source`] trait, its pairwise
//! (auto and cross) and joint implementations, and the one dispatch on the norm.

use super::balls::Balls;
use super::loops::{
    COMPACT_DIMS, PairSides, fill_square, fill_squares, fill_words, single_precision_slack,
};
use super::norms::{NormKernel, RecurrenceTest, with_norm_kernel};
use crate::{Comparison, Norm, Points};

/// A recurrence matrix that can be produced 64 entries at a time along a column or as squares.
pub(crate) trait Source: Sync {
    /// Rows (points of the first series).
    fn rows(&self) -> usize;
    /// Columns (points of the second series).
    fn cols(&self) -> usize;
    /// Auto-recurrence: symmetric with a recurrent LOI.
    fn symmetric(&self) -> bool;
    /// Bits of entries `(i0 + t, j)`, `t < len`, into `out` (`⌈len/64⌉` words; bits past
    /// `len` are zero).
    fn column(&self, i0: usize, j: usize, len: usize, out: &mut [u64]);
    /// A square of at most 64 × 64 entries as column words: bit `r` of `out[c]` is entry
    /// `(i0 + r, j0 + c)` for `r < rows`, `c < cols` (all other bits and words zero).
    fn square(&self, i0: usize, j0: usize, rows: usize, cols: usize, out: &mut [u64; 64]);
    /// The matrices the source produces side by side (one per threshold, ascending, each
    /// matrix's recurrences a subset of the next one's); [`Source::column`] and
    /// [`Source::square`] produce the last.
    fn layers(&self) -> usize {
        1
    }
    /// Whether the diagonal lines are counted on the upper triangle only and doubled (as
    /// pyunicorn reads a matrix that is not symmetric); the recurrences of every diagonal
    /// are counted all the same.
    fn upper_diagonals_only(&self) -> bool {
        false
    }
    /// [`Source::square`] of every layer, `out[l]` for layer `l` (`out.len() == layers()`).
    fn squares(&self, i0: usize, j0: usize, rows: usize, cols: usize, out: &mut [[u64; 64]]) {
        self.square(i0, j0, rows, cols, &mut out[0]);
    }
}

/// `R_ij = [|x_i − y_j| ≤ ε]` for two point sets in the same space (`y = x`: auto-recurrence),
/// for one ε or several (the layers).
pub(crate) struct Pairwise<'a, N> {
    x: &'a Points,
    y: &'a Points,
    /// The window balls of the rows' points, which screen the columns' points.
    xb: Balls,
    /// The single-precision screen's allowance for rounding.
    slack: Option<f64>,
    /// The tests of the layers, ascending in ε; the last is the test of the single-layer calls.
    tests: Vec<RecurrenceTest>,
    auto: bool,
    /// AVX-512, where the CPU has it: the square kernel of [`super::v4`].
    #[cfg(target_arch = "x86_64")]
    v4: Option<pulp::x86::V4>,
    _norm: std::marker::PhantomData<N>,
}

impl<'a, N: NormKernel> Pairwise<'a, N> {
    pub(crate) fn new(
        x: &'a Points,
        y: &'a Points,
        tests: Vec<RecurrenceTest>,
        auto: bool,
    ) -> Self {
        debug_assert!(!tests.is_empty() && tests.is_sorted_by(|a, b| a.eps <= b.eps));
        Self {
            x,
            y,
            xb: Balls::new::<N>(x),
            slack: single_precision_slack(x, y),
            tests,
            auto,
            #[cfg(target_arch = "x86_64")]
            v4: pulp::x86::V4::try_new(),
            _norm: std::marker::PhantomData,
        }
    }

    #[inline(always)]
    fn sides(&self) -> PairSides<'_> {
        PairSides {
            x: self.x,
            y: self.y,
            xb: &self.xb,
            slack: self.slack,
        }
    }

    /// The test of the single-layer calls: the largest ε.
    #[inline(always)]
    fn test(&self) -> RecurrenceTest {
        self.tests[self.tests.len() - 1]
    }

    #[inline(always)]
    fn words(&self, test: RecurrenceTest, i0: usize, j: usize, len: usize, out: &mut [u64]) {
        fill_words::<N>(&self.sides(), test, i0, j, len, out);
    }

    /// A square of `test` column by column (at the matrix's edges and in many dimensions).
    fn square_by_columns(
        &self,
        test: RecurrenceTest,
        (i0, j0, rows, cols): (usize, usize, usize, usize),
        out: &mut [u64; 64],
    ) {
        *out = [0; 64];
        for (c, word) in out.iter_mut().enumerate().take(cols) {
            self.words(test, i0, j0 + c, rows, std::slice::from_mut(word));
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
    fn column(&self, i0: usize, j: usize, len: usize, out: &mut [u64]) {
        self.words(self.test(), i0, j, len, out)
    }
    fn square(&self, i0: usize, j0: usize, rows: usize, cols: usize, out: &mut [u64; 64]) {
        let test = self.test();
        if rows == 64 && cols == 64 && self.x.dims() <= COMPACT_DIMS {
            #[cfg(target_arch = "x86_64")]
            if let Some(simd) = self.v4
                && super::v4::fill_square::<N>(simd, &self.sides(), test, i0, j0, out)
            {
                return;
            }
            fill_square::<N>(&self.sides(), test, i0, j0, out);
        } else {
            self.square_by_columns(test, (i0, j0, rows, cols), out);
        }
    }
    fn layers(&self) -> usize {
        self.tests.len()
    }
    /// Several layers: the portable kernel (the AVX-512 one tests one threshold), each
    /// distance computed once.
    fn squares(&self, i0: usize, j0: usize, rows: usize, cols: usize, out: &mut [[u64; 64]]) {
        if self.tests.len() == 1 {
            self.square(i0, j0, rows, cols, &mut out[0]);
        } else if rows == 64 && cols == 64 && self.x.dims() <= COMPACT_DIMS {
            fill_squares::<N>(&self.sides(), &self.tests, i0, j0, out);
        } else {
            for (test, square) in self.tests.iter().zip(out) {
                self.square_by_columns(*test, (i0, j0, rows, cols), square);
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
    fn column(&self, i0: usize, j: usize, len: usize, out: &mut [u64]) {
        self.a.column(i0, j, len, out);
        and_blocks(out, len, |off, l, tmp| self.b.column(i0 + off, j, l, tmp));
    }
    fn square(&self, i0: usize, j0: usize, rows: usize, cols: usize, out: &mut [u64; 64]) {
        self.a.square(i0, j0, rows, cols, out);
        let mut other = [0u64; 64];
        self.b.square(i0, j0, rows, cols, &mut other);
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
    with_layers(x, y, norm, &[eps], cmp, f)
}

/// [`with_source`] for several thresholds, `eps` ascending: a [`Source`] of one layer per ε.
pub(crate) fn with_layers<R>(
    x: &Points,
    y: Option<&Points>,
    norm: Norm,
    eps: &[f64],
    cmp: Comparison,
    f: impl FnOnce(&dyn Source) -> R,
) -> R {
    let tests = eps
        .iter()
        .map(|&e| RecurrenceTest::new(norm, e, cmp))
        .collect();
    let (yy, auto) = match y {
        Some(y) => (y, false),
        None => (x, true),
    };
    with_norm_kernel!(norm, K => f(&Pairwise::<K>::new(x, yy, tests, auto)))
}
