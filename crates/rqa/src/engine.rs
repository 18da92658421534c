//! The two engines: a bit-packed dense recurrence matrix (here), and the matrix-free squares
//! (`squares.rs`: of the upper triangle for auto-recurrence, of the whole matrix for
//! cross-recurrence); the streamed column pass of a split part. All produce the same
//! [`Histograms`] and diagonal counts.

use crate::kernel::{BLOCK_WORDS, Source};
use crate::lines::{Histograms, diagonal_len};
use crate::{Border, Conventions, Progress};

/// Which engine computes the line statistics.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Engine {
    /// Build the bit-packed `N × N` matrix (`N²/8` bytes) and read lines from it: the reference,
    /// and what a recurrence plot needs. Lines are read one bit at a time.
    Dense,
    /// Never store the matrix: `O(N)` memory, parallel with the `rayon` feature, 64 tests per
    /// word, pairs that cannot recur skipped (exactly) by bounding balls of 8-point windows.
    /// Each entry computed once (auto-recurrence: those of the upper triangle), in 64 × 64
    /// squares that feed the diagonal, vertical and white lines at once.
    MatrixFree,
}

/// Recurrence counts per diagonal `k = j − i`, indexed by `k + rows − 1`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct DiagonalCounts {
    pub(crate) rows: usize,
    pub(crate) cols: usize,
    pub(crate) counts: Vec<u64>,
}

impl DiagonalCounts {
    /// Length of diagonal `k`.
    pub(crate) fn len_of(&self, k: isize) -> usize {
        diagonal_len(k, self.rows, self.cols)
    }

    /// TREND of these counts ([`trend`](crate::trend)).
    pub(crate) fn trend(&self, c: &Conventions) -> f64 {
        crate::trend(&self.counts, self.rows, self.cols, c)
    }

    /// (recurrences, cells) with `|k| >= w`.
    pub(crate) fn outside(&self, w: usize) -> (u64, u64) {
        let (mut c, mut a) = (0u64, 0u64);
        for (idx, &n) in self.counts.iter().enumerate() {
            let k = idx as isize - (self.rows as isize - 1);
            if k.unsigned_abs() >= w {
                c += n;
                a += self.len_of(k) as u64;
            }
        }
        (c, a)
    }
}

use roadchaos_parallel::for_each_chunk_mut;

/// Diagonal `idx` of a `rows × cols` matrix (`k = j − i = idx − (rows − 1)`): `k`, its first
/// entry `(i0, j0)` and its length.
pub(crate) fn diagonal_at(idx: usize, rows: usize, cols: usize) -> (isize, usize, usize, usize) {
    let k = idx as isize - (rows as isize - 1);
    let (i0, j0) = if k >= 0 {
        (0, k as usize)
    } else {
        ((-k) as usize, 0)
    };
    (k, i0, j0, (rows - i0).min(cols - j0))
}

/// A bit-packed recurrence matrix, column-major: column `j` is `⌈rows/64⌉` words, bit `i % 64` of
/// word `i / 64` is `R_ij`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RecurrenceMatrix {
    rows: usize,
    cols: usize,
    words_per_col: usize,
    bits: Vec<u64>,
}

impl RecurrenceMatrix {
    pub(crate) fn build(src: &dyn Source, progress: &Progress) -> Self {
        let (rows, cols) = (src.rows(), src.cols());
        progress.add_total((rows * cols) as u64);
        let wpc = rows.div_ceil(64);
        let mut bits = vec![0u64; wpc * cols];
        let fill = |(j, col): (usize, &mut [u64])| {
            if progress.is_cancelled() {
                return;
            }
            let mut off = 0;
            while off < rows {
                let blen = (rows - off).min(BLOCK_WORDS * 64);
                let w0 = off / 64;
                src.column(off, j, blen, &mut col[w0..w0 + blen.div_ceil(64)]);
                off += blen;
            }
            progress.advance(rows as u64);
        };
        for_each_chunk_mut(&mut bits, wpc.max(1), fill);
        Self {
            rows,
            cols,
            words_per_col: wpc,
            bits,
        }
    }

    /// A matrix without recurrences.
    pub(crate) fn zeros(rows: usize, cols: usize) -> Self {
        let words_per_col = rows.div_ceil(64);
        Self {
            rows,
            cols,
            words_per_col,
            bits: vec![0; words_per_col * cols],
        }
    }

    /// Sets `R_ij`.
    pub(crate) fn set(&mut self, i: usize, j: usize) {
        self.bits[j * self.words_per_col + i / 64] |= 1 << (i % 64);
    }

    /// Whether the matrix is square and `R_ij = R_ji` everywhere.
    pub fn is_symmetric(&self) -> bool {
        self.rows == self.cols
            && (0..self.cols).all(|j| (0..j).all(|i| self.get(i, j) == self.get(j, i)))
    }

    /// Rows.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Columns.
    pub fn cols(&self) -> usize {
        self.cols
    }

    /// `R_ij`.
    #[inline]
    pub fn get(&self, i: usize, j: usize) -> bool {
        (self.bits[j * self.words_per_col + i / 64] >> (i % 64)) & 1 == 1
    }

    /// Number of recurrent cells.
    pub fn count(&self) -> u64 {
        self.bits.iter().map(|w| u64::from(w.count_ones())).sum()
    }

    /// Reads every line bit by bit (the reference for the matrix-free engine).
    pub(crate) fn statistics(
        &self,
        conv: &Conventions,
        symmetric: bool,
    ) -> (Histograms, DiagonalCounts) {
        let (rows, cols) = (self.rows, self.cols);
        let mut h = Histograms::new(rows.max(cols));
        let mut counts = vec![0u64; rows + cols - 1];
        let record = |hist: &mut Vec<u64>, len: usize, touches: bool, rule: Border| {
            if len > 0 && !(touches && rule == Border::Exclude) {
                hist[len] += 1;
            }
        };
        for (idx, count) in counts.iter_mut().enumerate() {
            let (k, i0, j0, len) = diagonal_at(idx, rows, cols);
            let lines = k.unsigned_abs() >= conv.theiler_diagonal;
            let mut run = 0;
            let mut start = 0;
            for t in 0..len {
                if self.get(i0 + t, j0 + t) {
                    *count += 1;
                    if run == 0 {
                        start = t;
                    }
                    run += 1;
                } else {
                    if lines {
                        record(&mut h.diagonal, run, start == 0, conv.border);
                    }
                    run = 0;
                }
            }
            if lines {
                record(&mut h.diagonal, run, true, conv.border);
            }
        }
        h.loi_line = symmetric && conv.theiler_diagonal == 0;
        let wv = conv.theiler_vertical;
        for j in 0..cols {
            let (mut run, mut start, mut gap, mut gap_start) = (0, 0, 0, 0);
            for i in 0..rows {
                let r = self.get(i, j) && i.abs_diff(j) >= wv;
                if r {
                    record(&mut h.white, gap, gap_start == 0, conv.white_border);
                    gap = 0;
                    if run == 0 {
                        start = i;
                    }
                    run += 1;
                } else {
                    record(&mut h.vertical, run, start == 0, conv.border);
                    run = 0;
                    if gap == 0 {
                        gap_start = i;
                    }
                    gap += 1;
                }
            }
            record(&mut h.vertical, run, true, conv.border);
            record(&mut h.white, gap, true, conv.white_border);
        }
        (h, DiagonalCounts { rows, cols, counts })
    }
}
