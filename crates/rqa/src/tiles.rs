//! The matrix-free engine: every entry of the upper triangle of an auto-recurrence matrix, or of
//! a whole cross-recurrence matrix, is computed once, in 64 × 64 tiles, and each tile feeds the
//! three kinds of line at once — its columns (for auto-recurrence the upper parts of columns),
//! its rows (auto-recurrence only: by symmetry the lower parts of the mirrored columns, through
//! a 64 × 64 bit transpose) and its 127 diagonal segments (through a skew and a transpose).
//!
//! Lines run across tiles, so the run trackers persist (one per column and one per diagonal,
//! `O(N)` memory) and must see their segments in order: a column's segments come from tiles
//! `(0, J), …, (J, J)` (upper part and the diagonal tile) and then `(J, J + 1), …` (lower part;
//! cross-recurrence: `(0, J), (1, J), …`), a diagonal's alternately from `(I, J)` and
//! `(I, J + 1)` or `(I + 1, J)`. So tile `(I, J)` must follow `(I − 1, J)` and `(I, J − 1)`,
//! and nothing else: tiles are processed by anti-diagonal wavefronts of super-tiles (`S × S`
//! tiles, `P + Q = s`, row by row inside one). The super-tiles of one wavefront touch disjoint
//! column blocks and disjoint diagonal blocks, so they run in parallel; the locks below are
//! never contended and only make the disjointness checkable by the compiler.
//!
//! A part of a split analysis ([`crate::partial`]) sweeps the same tiles over one band of
//! columns, every row of them (no mirrored rows: each column of the band is whole), its
//! diagonal trackers keeping each stretch's first and last run open for the merge.

use std::ops::Range;
use std::sync::Mutex;

use crate::engine::{DiagonalCounts, Progress};
use crate::kernel::Source;
use crate::lines::{Histograms, Rules, Tracker};
use crate::parallel::{for_each_in, worker_count, worker_index};
use crate::{Border, Conventions};

/// Transposes a 64 × 64 bit matrix in place: bit `c` of `a[r]` becomes bit `r` of `a[c]`
/// (recursive block swaps, 6 rounds of 32 word pairs).
#[inline(always)]
pub(crate) fn transpose64(a: &mut [u64; 64]) {
    let mut width = 32;
    let mut mask: u64 = 0x0000_0000_FFFF_FFFF;
    while width != 0 {
        let mut k = 0;
        while k < 64 {
            for r in k..k + width {
                // the high `width` bits of a[r] swap with the low ones of a[r + width]
                let t = ((a[r] >> width) ^ a[r + width]) & mask;
                a[r] ^= t << width;
                a[r + width] ^= t;
            }
            k += 2 * width;
        }
        width /= 2;
        mask ^= mask << width;
    }
}

/// A block of 64 consecutive trackers (columns or diagonals) with their recurrence counts.
pub(crate) struct TrackerBlock {
    pub(crate) trackers: Vec<Tracker>,
    pub(crate) counts: Vec<u64>,
    /// Open ends only (a part's band): the recurrences from the first entry of each of the
    /// block's stretches on, while `head_closed` is false.
    pub(crate) head: Vec<usize>,
    /// Open ends only: whether a stretch's first run of recurrences has ended.
    pub(crate) head_closed: Vec<bool>,
}

/// Histograms of one worker thread.
pub(crate) struct WorkerHistograms {
    pub(crate) diagonal: Vec<u64>,
    pub(crate) vertical: Vec<u64>,
    pub(crate) white: Vec<u64>,
    /// The white histogram of diagonal trackers, which record none.
    pub(crate) unused: Vec<u64>,
}

impl WorkerHistograms {
    pub(crate) fn new(n: usize) -> Self {
        Self {
            diagonal: vec![0; n + 1],
            vertical: vec![0; n + 1],
            white: vec![0; n + 1],
            unused: Vec::new(),
        }
    }

    fn add(&mut self, w: &WorkerHistograms) {
        for (a, b) in [
            (&mut self.diagonal, &w.diagonal),
            (&mut self.vertical, &w.vertical),
            (&mut self.white, &w.white),
        ] {
            for (x, y) in a.iter_mut().zip(b) {
                *x += y;
            }
        }
    }
}

/// What [`sweep`] leaves: the trackers, open where their lines reach the swept columns' end,
/// and the histograms of the lines that ended inside.
pub(crate) struct Swept {
    /// Column `first + 64 b + c` in slot `c` of block `b`.
    pub(crate) columns: Vec<TrackerBlock>,
    /// Diagonal `k` in slot `c` of block `b`, `k = 64 b + c − 64 shift + first`.
    pub(crate) diagonals: Vec<TrackerBlock>,
    pub(crate) shift: usize,
    pub(crate) histograms: WorkerHistograms,
}

impl Swept {
    /// The diagonal `k = j − i` of slot `c` of diagonal block `b`.
    pub(crate) fn diagonal_of(&self, b: usize, c: usize, first: usize) -> isize {
        (64 * b + c) as isize - (64 * self.shift) as isize + first as isize
    }
}

/// The statistics of `src` (see the module documentation): auto-recurrence (symmetric) from the
/// tiles of the upper triangle, cross-recurrence from every tile.
pub(crate) fn tiled(
    src: &dyn Source,
    conv: &Conventions,
    progress: &Progress,
) -> (Histograms, DiagonalCounts) {
    let (rows, cols) = (src.rows(), src.cols());
    let symmetric = src.symmetric();
    let mut swept = sweep(src, conv, progress, 0..cols, symmetric, false);
    // every line ends at the matrix border
    let h = &mut swept.histograms;
    for (b, col) in swept.columns.iter_mut().enumerate() {
        for (c, t) in col.trackers.iter_mut().enumerate() {
            if 64 * b + c < cols {
                t.finish(&mut h.vertical, &mut h.white);
            }
        }
    }
    let mut counts = vec![0u64; rows + cols - 1];
    for b in 0..swept.diagonals.len() {
        for c in 0..64 {
            let k = swept.diagonal_of(b, c, 0);
            let exists = if symmetric {
                k >= 1 && k < cols as isize
            } else {
                k > -(rows as isize) && k < cols as isize
            };
            if exists {
                let diag = &mut swept.diagonals[b];
                counts[(k + rows as isize - 1) as usize] = diag.counts[c];
                if symmetric {
                    counts[(rows as isize - 1 - k) as usize] = diag.counts[c];
                }
                if k.unsigned_abs() >= conv.theiler_diagonal {
                    let h = &mut swept.histograms;
                    diag.trackers[c].finish(&mut h.diagonal, &mut h.unused);
                }
            }
        }
    }
    let mut h = swept.histograms;
    let mut loi_line = false;
    if symmetric {
        counts[rows - 1] = rows as u64;
        // the upper triangle's diagonal lines, mirrored, then the LOI
        for x in h.diagonal.iter_mut() {
            *x *= 2;
        }
        if conv.theiler_diagonal == 0 {
            if conv.border == Border::Include {
                h.diagonal[rows] += 1;
            }
            loi_line = true;
        }
    }
    (
        Histograms {
            diagonal: h.diagonal,
            vertical: h.vertical,
            white: h.white,
            loi_line,
        },
        DiagonalCounts { rows, cols, counts },
    )
}

/// Feeds the tiles of the columns `band` of `src` to the trackers: with `mirror` (a symmetric
/// `src`, every column) only the upper triangle's tiles, their rows mirrored into the columns;
/// without it every row of the band. With `open_ends` (a part of a split analysis) the
/// diagonals' stretches inside the band keep their first run of recurrences apart, in
/// [`TrackerBlock::head`], and record their inner runs as lines that touch no border (the
/// merge applies the border rule to the joined runs); without it the trackers apply the
/// conventions' border rule.
pub(crate) fn sweep(
    src: &dyn Source,
    conv: &Conventions,
    progress: &Progress,
    band: Range<usize>,
    mirror: bool,
    open_ends: bool,
) -> Swept {
    let rows = src.rows();
    debug_assert!(rows >= 1 && !band.is_empty(), "points are never empty");
    debug_assert!(!mirror || (band.start == 0 && band.end == rows && src.symmetric()));
    let width = band.len();
    let (row_tiles, col_tiles) = (rows.div_ceil(64), width.div_ceil(64));
    progress.add_total(if mirror {
        (rows as u64) * (rows as u64 + 1) / 2
    } else {
        (rows as u64) * (width as u64)
    });
    let rules_d = Rules {
        black: if open_ends {
            Border::Include
        } else {
            conv.border
        },
        white: None,
    };
    let rules_v = Rules {
        black: conv.border,
        white: Some(conv.white_border),
    };
    let block = |rules: Rules| {
        Mutex::new(TrackerBlock {
            trackers: (0..64).map(|_| Tracker::new(rules)).collect(),
            counts: vec![0; 64],
            head: if open_ends { vec![0; 64] } else { Vec::new() },
            head_closed: if open_ends {
                vec![false; 64]
            } else {
                Vec::new()
            },
        })
    };
    // column blocks by (j − first) / 64; diagonal blocks by (k − first + 64 shift) / 64,
    // k = j − i, where the upper triangle of a symmetric matrix needs no shift (k >= 1) and
    // the lowest diagonal that meets the band, first + 1 − rows, lands in block 0
    let shift = if mirror { 0 } else { row_tiles };
    let columns: Vec<Mutex<TrackerBlock>> = (0..col_tiles).map(|_| block(rules_v)).collect();
    let diagonals: Vec<Mutex<TrackerBlock>> =
        (0..col_tiles + shift).map(|_| block(rules_d)).collect();
    let longest = rows.max(src.cols());
    let workers = worker_count();
    let hists: Vec<Mutex<WorkerHistograms>> = (0..workers)
        .map(|_| Mutex::new(WorkerHistograms::new(longest)))
        .collect();
    let run = TileRun {
        src,
        rows,
        first: band.start,
        end: band.end,
        mirror,
        open_ends,
        shift,
        wd: conv.theiler_diagonal,
        wv: conv.theiler_vertical,
        columns: &columns,
        diagonals: &diagonals,
        hists: &hists,
        progress,
    };
    // wavefronts of super-tiles (S × S tiles, row by row inside): the same order constraints,
    // and the coordinates and trackers of a super-tile stay in cache while it is processed
    let sup = (row_tiles.max(col_tiles) / 32).clamp(1, 16);
    let (super_rows, super_cols) = (row_tiles.div_ceil(sup), col_tiles.div_ceil(sup));
    // below ~2000 × 2000 entries the whole matrix takes about a millisecond: one thread, no joins
    let parallel = row_tiles.max(col_tiles) >= SERIAL_BELOW_TILES;
    for s in 0..super_rows + super_cols - 1 {
        // super-tiles (P, s − P), and P <= s − P for the upper triangle
        let lo = s.saturating_sub(super_cols - 1);
        let hi = if mirror {
            s / 2 + 1
        } else {
            (s + 1).min(super_rows)
        };
        for_each_in(parallel, lo..hi, |p| {
            let q = s - p;
            for bi in p * sup..((p + 1) * sup).min(row_tiles) {
                let first = if mirror { bi.max(q * sup) } else { q * sup };
                for bj in first..((q + 1) * sup).min(col_tiles) {
                    tile(&run, bi, bj);
                }
            }
        });
    }
    let inner = |m: Mutex<TrackerBlock>| m.into_inner().expect("no panics while locked");
    let mut histograms = WorkerHistograms::new(longest);
    for w in hists {
        histograms.add(&w.into_inner().expect("no panics while locked"));
    }
    Swept {
        columns: columns.into_iter().map(inner).collect(),
        diagonals: diagonals.into_iter().map(inner).collect(),
        shift,
        histograms,
    }
}

/// Tiles per side below which [`tiled`] runs on the calling thread only.
const SERIAL_BELOW_TILES: usize = 32;

/// What every tile task shares.
struct TileRun<'a> {
    src: &'a dyn Source,
    rows: usize,
    /// The swept columns, `[first, end)`.
    first: usize,
    end: usize,
    /// Auto-recurrence: only the upper triangle's tiles, the rows mirrored into the columns.
    mirror: bool,
    /// The diagonals' first runs kept apart (see [`sweep`]).
    open_ends: bool,
    /// Diagonal `k` has slot `(k − first + 64 shift) mod 64` of block
    /// `(k − first + 64 shift) / 64`.
    shift: usize,
    wd: usize,
    wv: usize,
    columns: &'a [Mutex<TrackerBlock>],
    diagonals: &'a [Mutex<TrackerBlock>],
    hists: &'a [Mutex<WorkerHistograms>],
    progress: &'a Progress,
}

fn lock(m: &Mutex<TrackerBlock>) -> std::sync::MutexGuard<'_, TrackerBlock> {
    m.lock().expect("no panics while locked")
}

/// Low `len` bits set.
#[inline(always)]
fn low(len: usize) -> u64 {
    if len >= 64 { !0 } else { (1u64 << len) - 1 }
}

/// Tile `(bi, bj)` (`bi <= bj` when mirrored): rows `64 bi…`, columns `first + 64 bj…`. Compiled for AVX-512 and
/// AVX2 with `popcnt`/`bmi` besides the baseline (the run trackers and transposes are inlined
/// here: in the baseline build, counting bits alone is a dozen instructions).
#[multiversion::multiversion(targets(
    "x86_64+avx512f+avx512bw+avx512vl+avx512dq+avx2+fma+popcnt+bmi1+bmi2+lzcnt",
    "x86_64+avx2+fma+popcnt+bmi1+bmi2+lzcnt"
))]
fn tile(run: &TileRun, bi: usize, bj: usize) {
    if run.progress.is_cancelled() {
        return;
    }
    run.tile_body(bi, bj);
}

impl TileRun<'_> {
    #[inline(always)]
    fn tile_body(&self, bi: usize, bj: usize) {
        let (i0, j0) = (64 * bi, self.first + 64 * bj);
        let rows = (self.rows - i0).min(64);
        let cols = (self.end - j0).min(64);
        let mut c = [0u64; 64];
        self.src.tile(i0, j0, rows, cols, &mut c);
        let mut hist = self.hists[worker_index() % self.hists.len()]
            .lock()
            .expect("no panics while locked");
        let h = &mut *hist;

        // a tile without recurrences skips both transposes below: every word it feeds is zero
        let empty = c.iter().all(|&w| w == 0);
        // diagonals: skew (rotate column c by c), transpose: word p holds δ = −p in its low
        // 64 − p bits and δ = 64 − p in its high p bits (δ = column − row within the tile)
        let mut skew = [0u64; 64];
        if !empty {
            for (jj, w) in c.iter().enumerate() {
                skew[jj] = w.rotate_right(jj as u32);
            }
            transpose64(&mut skew);
        }
        // k − first + 64 shift = 64 q + δ: δ >= 0 in diagonal block q, δ < 0 in block q − 1
        // (none in the diagonal tile when mirrored, its lower triangle its upper one's mirror)
        let q = bj + self.shift - bi;
        let k_of = |index: usize| index as isize - (64 * self.shift) as isize + self.first as isize;
        {
            let mut here = lock(&self.diagonals[q]);
            let mut below = (q >= 1).then(|| lock(&self.diagonals[q - 1]));
            for d in 0..64 {
                // δ = d >= 0: cells (r, r + d), r < rows, r + d < cols
                if cols <= d || (self.mirror && q == 0 && d == 0) {
                    continue;
                }
                let len = rows.min(cols - d);
                let word = if d == 0 { skew[0] } else { skew[64 - d] >> d } & low(len);
                self.feed_diagonal(&mut here, d, k_of(64 * q + d), word, len, h);
            }
            if let Some(below) = below.as_mut() {
                for p in 1..64 {
                    // δ = −p: cells (p + jj, jj), jj < cols, p + jj < rows
                    if rows <= p {
                        continue;
                    }
                    let len = cols.min(rows - p);
                    let word = skew[p] & low(len);
                    self.feed_diagonal(below, 64 - p, k_of(64 * q - p), word, len, h);
                }
            }
        }

        // columns: Theiler band |i − j| < wv removed for vertical lines
        if self.wv > 0 && i0 < j0 + cols + self.wv && j0 < i0 + rows + self.wv {
            for (jj, w) in c.iter_mut().enumerate().take(cols) {
                let j = j0 + jj;
                let from = (j + 1).saturating_sub(self.wv).max(i0);
                let to = (j + self.wv).min(i0 + rows);
                if from < to {
                    *w &= !(low(to - i0) & !low(from - i0));
                }
            }
        }
        {
            let mut col = lock(&self.columns[bj]);
            for (jj, &w) in c.iter().enumerate().take(cols) {
                col.trackers[jj].feed(w, rows, &mut h.vertical, &mut h.white);
            }
        }
        if self.mirror && bi < bj {
            // rows of this tile continue the mirrored columns i = i0 + r below the diagonal
            if !empty {
                transpose64(&mut c);
            }
            let mut col = lock(&self.columns[bi]);
            for (r, &w) in c.iter().enumerate().take(rows) {
                col.trackers[r].feed(w, cols, &mut h.vertical, &mut h.white);
            }
        }
        // the diagonal tile's lower triangle is the mirror of its upper one
        let cells = if self.mirror && bi == bj {
            rows * (rows + 1) / 2
        } else {
            rows * cols
        };
        self.progress.advance(cells as u64);
    }

    /// One segment of diagonal `k` (slot `slot` of its block).
    #[inline(always)]
    fn feed_diagonal(
        &self,
        block: &mut TrackerBlock,
        slot: usize,
        k: isize,
        word: u64,
        len: usize,
        h: &mut WorkerHistograms,
    ) {
        block.counts[slot] += u64::from(word.count_ones());
        if k.unsigned_abs() < self.wd {
            return;
        }
        let (mut word, mut len) = (word, len);
        if self.open_ends && !block.head_closed[slot] {
            let t = (word.trailing_ones() as usize).min(len);
            block.head[slot] += t;
            if t == len {
                return;
            }
            // t < len <= 64: what follows the head starts with an entry that does not recur
            block.head_closed[slot] = true;
            word >>= t;
            len -= t;
        }
        block.trackers[slot].feed(word, len, &mut h.diagonal, &mut h.unused);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn transpose_moves_bit_c_of_row_r_to_bit_r_of_row_c() {
        let mut s = 0x9E37_79B9_7F4A_7C15u64;
        let mut a = [0u64; 64];
        for w in a.iter_mut() {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            *w = s;
        }
        let mut t = a;
        transpose64(&mut t);
        for r in 0..64 {
            for c in 0..64 {
                assert_eq!((a[r] >> c) & 1, (t[c] >> r) & 1, "r {r} c {c}");
            }
        }
    }
}
