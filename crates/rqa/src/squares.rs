//! The matrix-free engine: every entry of the upper triangle of an auto-recurrence matrix, or of
//! a whole cross-recurrence matrix, is computed once, in 64 × 64 squares, and each square feeds the
//! three kinds of line at once — its columns (for auto-recurrence the upper parts of columns),
//! its rows (auto-recurrence only: by symmetry the lower parts of the mirrored columns, through
//! a 64 × 64 bit transpose) and its 127 diagonal segments (through a skew and a transpose).
//!
//! Lines run across squares, so the run trackers persist (one per column and one per diagonal,
//! `O(N)` memory) and must see their segments in order: a column's segments come from squares
//! `(0, J), …, (J, J)` (upper part and the diagonal square) and then `(J, J + 1), …` (lower part;
//! cross-recurrence: `(0, J), (1, J), …`), a diagonal's alternately from `(I, J)` and
//! `(I, J + 1)` or `(I + 1, J)`. So square `(I, J)` must follow `(I − 1, J)` and `(I, J − 1)`,
//! and nothing else: squares are processed by anti-diagonal wavefronts of super-squares (`S × S`
//! squares, `P + Q = s`, row by row inside one). The super-squares of one wavefront touch disjoint
//! column blocks and disjoint diagonal blocks, so they run in parallel; the locks below are
//! never contended and only make the disjointness checkable by the compiler.
//!
//! A source of several layers (thresholds, [`Source::layers`]) gives each square once for all of
//! them; each layer has its own trackers and histograms, fed in the same order.
//!
//! A part of a split analysis ([`crate::partial`]) sweeps the same squares over one band of
//! columns: of an auto-recurrence matrix the upper triangle's squares of the band (the band's rows
//! mirrored into the columns above it, whose stretches inside the band the part hands on), of a
//! cross-recurrence matrix every row of the band; its trackers keep each stretch's first and
//! last runs open for the merge.

use std::ops::Range;
use std::sync::Mutex;

use crate::columns::{ColumnBlock, PendingLines, Simd};
use crate::kernel::Source;
use crate::lines::{Rules, Tracker, nonzero};
use crate::transpose::Transposer;
use crate::{Border, Conventions};
use roadchaos_parallel::{Progress, for_each_in, worker_count, worker_index};

/// A block of 64 consecutive diagonal trackers with their recurrence counts.
pub(crate) struct TrackerBlock {
    pub(crate) trackers: Vec<Tracker>,
    pub(crate) counts: Vec<u64>,
    /// The runs the block's trackers record.
    pub(crate) rules: Rules,
}

/// Histograms of one worker thread, of one layer.
pub(crate) struct WorkerHistograms {
    pub(crate) diagonal: Vec<u64>,
    pub(crate) vertical: Vec<u64>,
    pub(crate) white: Vec<u64>,
    /// The white histogram of diagonal trackers, which record none.
    pub(crate) unused: Vec<u64>,
}

/// What one worker thread keeps: its histograms of every layer and the column feeds' buffers.
struct Worker {
    layers: Vec<WorkerHistograms>,
    pending: PendingLines,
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

/// What [`sweep`] leaves of one layer: the trackers, open where their lines reach the swept
/// columns' end, and the histograms of the lines that ended inside.
pub(crate) struct Swept {
    /// Column `column_first + 64 b + c` in slot `c` of block `b`.
    pub(crate) columns: Vec<ColumnBlock>,
    /// The first column of the column trackers: 0 when mirrored (the band's rows continue the
    /// columns before the band), else the band's first.
    pub(crate) column_first: usize,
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

/// Feeds the squares of the columns `band` of `src` to the trackers: with `mirror` (a symmetric
/// `src`, a band that begins at a square border) only the upper triangle's squares, their rows
/// mirrored into the columns (the band's own, whole above its end, and the stretch inside the
/// band of every column before it); without it every row of the band. With `open_ends` (a part
/// of a split analysis) the diagonals' stretches inside the band, and the columns' stretches
/// that do not span the whole column, keep their first runs apart ([`Rules::keep_head`]) and
/// record their inner runs as lines that touch no border (the merge applies the border rules
/// to the joined runs); without it the trackers apply the conventions' border rules.
///
/// Trackers take positions: a column's are rows `i`, a diagonal's are columns `j`. One layer
/// (the source's last).
pub(crate) fn sweep(
    src: &dyn Source,
    conv: &Conventions,
    progress: &Progress,
    band: Range<usize>,
    mirror: bool,
    open_ends: bool,
) -> Swept {
    debug_assert_eq!(src.layers(), 1, "a part sweeps one threshold");
    let mut swept = sweep_layers(src, conv, progress, band, mirror, open_ends);
    swept.pop().expect("one layer")
}

/// [`sweep`] of every layer of `src` at once: each square produced once for all of them, each
/// layer with its own trackers and histograms.
pub(crate) fn sweep_layers(
    src: &dyn Source,
    conv: &Conventions,
    progress: &Progress,
    band: Range<usize>,
    mirror: bool,
    open_ends: bool,
) -> Vec<Swept> {
    let rows = src.rows();
    let layers = src.layers();
    debug_assert!(rows >= 1 && !band.is_empty(), "points are never empty");
    debug_assert!(!mirror || (band.start.is_multiple_of(64) && src.symmetric()));
    let width = band.len();
    // mirrored: the rows above the band's end, the band's first square column `col_base`
    let col_base = if mirror { band.start / 64 } else { 0 };
    let row_squares = if mirror { band.end } else { rows }.div_ceil(64);
    let col_squares = width.div_ceil(64);
    let triangle = |c: usize| (c as u64) * (c as u64 + 1) / 2;
    progress.add_total(if mirror {
        triangle(band.end) - triangle(band.start)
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
        keep_head: open_ends,
    };
    let rules_v = |whole: bool| Rules {
        black: conv.border,
        white: Some(conv.white_border),
        keep_head: open_ends && !whole,
    };
    let block = |rules: Rules, origin: &dyn Fn(usize) -> usize| {
        let one = || TrackerBlock {
            trackers: (0..64).map(|c| Tracker::new(origin(c))).collect(),
            counts: vec![0; 64],
            rules,
        };
        Mutex::new((0..layers).map(|_| one()).collect::<Vec<_>>())
    };
    // column blocks by (j − column_first) / 64; diagonal blocks by (k − first + 64 shift) / 64,
    // k = j − i, where the upper triangle of a symmetric matrix lands diagonal k in block
    // k / 64 (k >= 1) and the lowest diagonal that meets a band of every row, first + 1 − rows,
    // lands in block 0
    let shift = if mirror { col_base } else { row_squares };
    let column_first = if mirror { 0 } else { band.start };
    let columns: Vec<Mutex<Vec<ColumnBlock>>> = (0..col_base + col_squares)
        .map(|b| {
            // mirrored: a column before the band has the band's rows, the band's own columns
            // every row above the band's end; else the band's columns have every row
            let own = b >= col_base;
            let whole = !mirror || (own && band.end == rows);
            let origin = if own { 0 } else { band.start };
            let one = || ColumnBlock::new(origin, rules_v(whole));
            Mutex::new((0..layers).map(|_| one()).collect())
        })
        .collect();
    // diagonal k's stretch in the band begins at column max(k, first)
    let diagonals: Vec<Mutex<Vec<TrackerBlock>>> = (0..col_squares + shift)
        .map(|b| {
            block(rules_d, &|c| {
                let k = (64 * b + c) as isize - (64 * shift) as isize + band.start as isize;
                k.max(band.start as isize) as usize
            })
        })
        .collect();
    let longest = rows.max(src.cols());
    let workers = worker_count();
    let hists: Vec<Mutex<Worker>> = (0..workers)
        .map(|_| {
            Mutex::new(Worker {
                layers: (0..layers)
                    .map(|_| WorkerHistograms::new(longest))
                    .collect(),
                pending: PendingLines::new(),
            })
        })
        .collect();
    // wavefronts of super-squares (S × S squares, row by row inside): the same order constraints,
    // and the coordinates and trackers of a super-square stay in cache while it is processed
    let sup = (row_squares.max(col_squares) / 32).clamp(1, 32);
    let run = SquareRun {
        src,
        transposer: Transposer::new(),
        simd: Simd::detect(),
        rows,
        sup,
        row_squares,
        col_squares,
        first: band.start,
        end: band.end,
        mirror,
        col_base,
        shift,
        wd: conv.theiler_diagonal,
        upper: src.upper_diagonals_only(),
        wv: conv.theiler_vertical,
        columns: &columns,
        diagonals: &diagonals,
        hists: &hists,
        progress,
    };
    wavefronts(&run);
    let trackers = Trackers {
        columns,
        diagonals,
        workers: hists,
    };
    into_layers(trackers, layers, (column_first, shift), longest)
}

/// A sweep's trackers: per block of 64 columns and per block of 64 diagonals those of every
/// layer, and the workers' histograms.
struct Trackers {
    columns: Vec<Mutex<Vec<ColumnBlock>>>,
    diagonals: Vec<Mutex<Vec<TrackerBlock>>>,
    workers: Vec<Mutex<Worker>>,
}

/// The trackers and the workers' histograms of a sweep, layer by layer.
fn into_layers(
    Trackers {
        columns,
        diagonals,
        workers,
    }: Trackers,
    layers: usize,
    (column_first, shift): (usize, usize),
    longest: usize,
) -> Vec<Swept> {
    fn inner<T>(m: Mutex<T>) -> T {
        m.into_inner().expect("no panics while locked")
    }
    let mut swept: Vec<Swept> = (0..layers)
        .map(|_| Swept {
            columns: Vec::with_capacity(columns.len()),
            column_first,
            diagonals: Vec::with_capacity(diagonals.len()),
            shift,
            histograms: WorkerHistograms::new(longest),
        })
        .collect();
    for w in workers {
        for (s, h) in swept.iter_mut().zip(&inner(w).layers) {
            s.histograms.add(h);
        }
    }
    for block in columns {
        for (s, b) in swept.iter_mut().zip(inner(block)) {
            s.columns.push(b);
        }
    }
    for block in diagonals {
        for (s, b) in swept.iter_mut().zip(inner(block)) {
            s.diagonals.push(b);
        }
    }
    swept
}

/// The super-squares of `run` in wavefronts: super-square `(P, Q)` after `(P − 1, Q)` and
/// `(P, Q − 1)` (the trackers carry runs across squares), the super-squares of one anti-diagonal in
/// parallel; mirrored, only those that hold squares of the upper triangle.
fn wavefronts(run: &SquareRun) {
    let (sup, col_squares) = (run.sup, run.col_squares);
    let (super_rows, super_cols) = (run.row_squares.div_ceil(sup), col_squares.div_ceil(sup));
    // below ~2000 × 2000 entries the whole matrix takes about a millisecond: one thread, no joins
    let parallel = run.row_squares.max(col_squares) >= SERIAL_BELOW_SQUARES;
    for s in 0..super_rows + super_cols - 1 {
        // super-squares (P, s − P); when mirrored, those that hold squares of the upper triangle
        let lo = s.saturating_sub(super_cols - 1);
        let hi = (s + 1).min(super_rows);
        let upper = |p: usize| {
            let last_col = ((s - p + 1) * sup).min(col_squares) - 1;
            !run.mirror || p * sup <= run.col_base + last_col
        };
        for_each_in(parallel, lo..hi, |p| {
            if upper(p) {
                super_square(run, p, s - p);
            }
        });
    }
}

/// Squares per side below which a sweep runs on the calling thread only.
const SERIAL_BELOW_SQUARES: usize = 32;

/// The most layers (thresholds) one sweep carries.
pub(crate) const MAX_LAYERS: usize = 16;

/// Where a square lies: its first row and column, its size, its row and column square.
#[derive(Clone, Copy)]
struct Square {
    i0: usize,
    j0: usize,
    rows: usize,
    cols: usize,
    bi: usize,
    bj: usize,
}

/// What every square task shares.
struct SquareRun<'a> {
    src: &'a dyn Source,
    transposer: Transposer,
    /// The column feeds' vector instructions.
    simd: Simd,
    rows: usize,
    /// Squares per side of a super-square.
    sup: usize,
    /// Squares per column and per row of the swept band.
    row_squares: usize,
    col_squares: usize,
    /// The swept columns, `[first, end)`.
    first: usize,
    end: usize,
    /// Auto-recurrence: only the upper triangle's squares, the rows mirrored into the columns.
    mirror: bool,
    /// Mirrored: the band's first square column (row square `bi` meets the band's square column `bj`
    /// on the matrix's diagonal when `bi == col_base + bj`), and the column block of its first
    /// column.
    col_base: usize,
    /// Diagonal `k` has slot `(k − first + 64 shift) mod 64` of block
    /// `(k − first + 64 shift) / 64`.
    shift: usize,
    wd: usize,
    /// Diagonal lines of the upper triangle only (`k >= 1`).
    upper: bool,
    wv: usize,
    /// Per block, the trackers of every layer.
    columns: &'a [Mutex<Vec<ColumnBlock>>],
    diagonals: &'a [Mutex<Vec<TrackerBlock>>],
    hists: &'a [Mutex<Worker>],
    progress: &'a Progress,
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().expect("no panics while locked")
}

/// Low `len` bits set.
#[inline(always)]
fn low(len: usize) -> u64 {
    if len >= 64 { !0 } else { (1u64 << len) - 1 }
}

/// Super-square `(p, q)` (when mirrored, its squares of the upper triangle): its squares row by row, then its cells counted
/// in the progress at once (and the cancellation checked once: shared counters touched per square
/// would bounce between the cores' caches). Compiled for AVX-512 and AVX2 with `popcnt`/`bmi`
/// besides the baseline (the run trackers and transposes are inlined here: in the baseline
/// build, counting bits alone is a dozen instructions; the AVX-512 build has every feature of
/// `pulp`'s `V4`, so that the AVX-512 transpose inlines into it).
#[multiversion::multiversion(targets(
    "x86_64+avx512f+avx512bw+avx512cd+avx512vl+avx512dq+avx2+fma+popcnt+bmi1+bmi2+lzcnt",
    "x86_64+avx2+fma+popcnt+bmi1+bmi2+lzcnt"
))]
fn super_square(run: &SquareRun, p: usize, q: usize) {
    if run.progress.is_cancelled() {
        return;
    }
    let mut worker = run.hists[worker_index() % run.hists.len()]
        .lock()
        .expect("no panics while locked");
    let mut squares = [[0u64; 64]; MAX_LAYERS];
    let squares = &mut squares[..worker.layers.len()];
    let sup = run.sup;
    let mut cells = 0;
    for bi in p * sup..((p + 1) * sup).min(run.row_squares) {
        let first = if run.mirror {
            (q * sup).max(bi.saturating_sub(run.col_base))
        } else {
            q * sup
        };
        for bj in first..((q + 1) * sup).min(run.col_squares) {
            cells += run.square_body(bi, bj, squares, &mut worker);
        }
    }
    run.progress.advance(cells);
}

impl SquareRun<'_> {
    /// Square `(bi, bj)` (`bi <= col_base + bj` when mirrored): rows `64 bi…`, columns
    /// `first + 64 bj…`, of every layer (`squares`: one buffer per layer). Returns the cells it
    /// counts for the progress.
    #[inline(always)]
    fn square_body(
        &self,
        bi: usize,
        bj: usize,
        squares: &mut [[u64; 64]],
        worker: &mut Worker,
    ) -> u64 {
        let (i0, j0) = (64 * bi, self.first + 64 * bj);
        // the column block of the square's columns
        let cb = self.col_base + bj;
        let rows = (self.rows - i0).min(64);
        let cols = (self.end - j0).min(64);
        let at = Square {
            i0,
            j0,
            rows,
            cols,
            bi,
            bj,
        };
        self.src.squares(i0, j0, rows, cols, squares);
        // a square without recurrences feeds nothing: the trackers see the gap later
        let empty = |c: &[u64; 64]| c.iter().all(|&w| w == 0);
        // the layers' recurrences are nested: the empty ones come first
        let Some(from) = squares.iter().position(|c| !empty(c)) else {
            return self.cells(bi, cb, rows, cols);
        };
        {
            // k − first + 64 shift = 64 q + δ: δ >= 0 in diagonal block q, δ < 0 in block q − 1
            let q = bj + self.shift - bi;
            let mut here = lock(&self.diagonals[q]);
            let mut below = (q >= 1).then(|| lock(&self.diagonals[q - 1]));
            for l in from..squares.len() {
                let below = below.as_mut().map(|b| &mut b[l]);
                self.diagonals_of(&squares[l], &at, &mut here[l], below, &mut worker.layers[l]);
            }
        }
        let mut column = lock(&self.columns[cb]);
        let mut mirrored = (self.mirror && bi < cb).then(|| lock(&self.columns[bi]));
        for l in from..squares.len() {
            let (h, pending) = (&mut worker.layers[l], &mut worker.pending);
            let mirrored = mirrored.as_mut().map(|m| &mut m[l]);
            self.columns_of(&mut squares[l], &at, &mut column[l], mirrored, h, pending);
        }
        self.cells(bi, cb, rows, cols)
    }

    /// The diagonal segments of square `c`: skewed and transposed, the blocks of its
    /// diagonals `here` (`δ >= 0`) and `below` (`δ < 0`) fed.
    #[inline(always)]
    fn diagonals_of(
        &self,
        c: &[u64; 64],
        at: &Square,
        here: &mut TrackerBlock,
        mut below: Option<&mut TrackerBlock>,
        h: &mut WorkerHistograms,
    ) {
        let Square {
            j0,
            rows,
            cols,
            bi,
            bj,
            ..
        } = *at;
        // skew (rotate column c by c), transpose: word p holds δ = −p in its low 64 − p bits
        // and δ = 64 − p in its high p bits (δ = column − row within the square)
        let mut skew = [0u64; 64];
        for (jj, w) in c.iter().enumerate() {
            skew[jj] = w.rotate_right(jj as u32);
        }
        self.transposer.transpose(&mut skew);
        // (none in the diagonal square when mirrored below δ = 0, its lower triangle its upper
        // one's mirror)
        let q = bj + self.shift - bi;
        let k_of = |index: usize| index as isize - (64 * self.shift) as isize + self.first as isize;
        let mut words = nonzero(&skew);
        while words != 0 {
            let p = words.trailing_zeros() as usize;
            words &= words - 1;
            let w = skew[p];
            // δ = d = 64 − p (d = 0 for p = 0) >= 0: cells (r, r + d), r < rows, r + d < cols
            let d = (64 - p) % 64;
            let high = if p == 0 { w } else { w >> d };
            if high != 0 && d < cols && !(self.mirror && q == 0 && d == 0) {
                let word = high & low(rows.min(cols - d));
                self.feed_diagonal(here, d, k_of(64 * q + d), word, j0 + d, h);
            }
            // δ = −p: cells (p + jj, jj), jj < cols, p + jj < rows
            if let Some(below) = below.as_deref_mut()
                && p >= 1
                && p < rows
            {
                let word = w & low(cols.min(rows - p));
                if word != 0 {
                    self.feed_diagonal(below, 64 - p, k_of(64 * q - p), word, j0, h);
                }
            }
        }
    }

    /// The column words of square `c` (the vertical Theiler band cleared in place) to its
    /// columns' block, and, mirrored, its rows to the block of the columns `i0…` below the
    /// diagonal.
    #[inline(always)]
    fn columns_of(
        &self,
        c: &mut [u64; 64],
        at: &Square,
        column: &mut ColumnBlock,
        mirrored: Option<&mut ColumnBlock>,
        h: &mut WorkerHistograms,
        pending: &mut PendingLines,
    ) {
        let Square {
            i0, j0, rows, cols, ..
        } = *at;
        // Theiler band |i − j| < wv removed for vertical lines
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
        let (vertical, white) = (&mut h.vertical, &mut h.white);
        column.feed(c, i0, self.simd, vertical, white, pending);
        if let Some(mirrored) = mirrored {
            // rows of this square continue the mirrored columns i = i0 + r below the diagonal
            self.transposer.transpose(c);
            mirrored.feed(c, j0, self.simd, vertical, white, pending);
        }
    }

    /// The cells of the square of row block `bi` and column block `cb` (`rows × cols` entries)
    /// the analysis counts: the diagonal square's lower triangle is the mirror of its upper one.
    #[inline(always)]
    fn cells(&self, bi: usize, cb: usize, rows: usize, cols: usize) -> u64 {
        (if self.mirror && bi == cb {
            rows * (rows + 1) / 2
        } else {
            rows * cols
        }) as u64
    }

    /// One segment of diagonal `k` (slot `slot` of its block), its first entry in column `at`.
    #[inline(always)]
    fn feed_diagonal(
        &self,
        block: &mut TrackerBlock,
        slot: usize,
        k: isize,
        word: u64,
        at: usize,
        h: &mut WorkerHistograms,
    ) {
        block.counts[slot] += u64::from(word.count_ones());
        if k.unsigned_abs() >= self.wd && !(self.upper && k < 1) {
            block.trackers[slot].feed(word, at, block.rules, &mut h.diagonal, &mut h.unused);
        }
    }
}
