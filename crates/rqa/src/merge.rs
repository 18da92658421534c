//! The merge of a split analysis, streamed: [`PartMerger`] takes the parts one at a time in
//! band order and keeps `O(N)` state — the histograms, the per-diagonal counts and, for every
//! diagonal and every column, the run that reaches the last band seen — so a merge holds one
//! part in memory at a time, whatever their number.
//!
//! A line's segments arrive in the order of its cells: a diagonal meets the bands left to
//! right, a column of an auto-recurrence matrix meets its own band (rows `[0, c1)`) and then
//! every later band (rows `[c0, c1)`, mirrored). Each segment extends the line's open run or
//! ends it; a run still open after the last part ends at the matrix border. Every count is an
//! integer, so the order in which the runs are recorded does not matter and the merged
//! [`Analysis`] equals the single run's exactly.
//!
//! A part's content is checked against its band before it is used: each segment's stretch is
//! the band's stretch of its line, its runs fit inside it, the column stretches are the band's
//! columns in order, the sums do not overflow, no diagonal gets more recurrences than cells.

use crate::engine::{DiagonalCounts, diagonal_at};
use crate::lines::{Histograms, diagonal_len};
use crate::measures::Measures;
use crate::{
    Analysis, Border, ColumnSegment, Conventions, Norm, Partial, RqaError, Segment, part_columns,
};

/// What every part of one split analysis shares.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Layout {
    parts: usize,
    rows: usize,
    cols: usize,
    symmetric: bool,
    norm: Norm,
    /// ε as its bits: the parts agree on it bit for bit.
    epsilon: u64,
    conventions: Conventions,
}

impl Layout {
    fn of(p: &Partial) -> Self {
        Self {
            parts: p.parts,
            rows: p.rows,
            cols: p.cols,
            symmetric: p.symmetric,
            norm: p.norm,
            epsilon: p.epsilon.to_bits(),
            conventions: p.conventions,
        }
    }
}

/// No run open on a line (a position no run starts at).
const NONE: usize = usize::MAX;

/// Joins the parts of one split analysis ([`partial_rqa`](crate::partial_rqa) or
/// [`partial_cross_rqa`](crate::partial_cross_rqa)), given one at a time in band order
/// `0, 1, …, parts − 1`, into the single run's [`Analysis`], bit for bit, in `O(N)` memory.
///
/// ```
/// use roadchaos_rqa::{Engine, Norm, PartMerger, Points, Profile, Progress, Settings, partial_rqa, rqa};
/// let x: Vec<f64> = (0..700).map(|i| (0.3 * i as f64).sin()).collect();
/// let p = Points::delay_embedding(&x, 2, 3).unwrap();
/// let s = Settings::new(Norm::Euclidean, 0.1, Profile::Paper);
/// let mut merger = PartMerger::new(&partial_rqa(&p, &s, 0, 3).unwrap()).unwrap();
/// for part in 1..3 {
///     merger.add(&partial_rqa(&p, &s, part, 3).unwrap()).unwrap();
/// }
/// assert_eq!(merger.finish().unwrap(), rqa(&p, &s, Engine::MatrixFree, &Progress::new()).unwrap());
/// ```
#[derive(Debug, Clone)]
pub struct PartMerger {
    layout: Layout,
    /// The next part expected.
    next: usize,
    histograms: Histograms,
    counts: Vec<u64>,
    /// Per diagonal (index `k + rows − 1`): the first and one-past-last position of the run
    /// that reaches the end of the last stretch seen (`NONE`: no open run).
    diagonal_runs: Vec<(usize, usize)>,
    /// Per column: the first row of the open run and its colour (`true`: recurrences; first
    /// row `NONE`: no stretch seen yet), and where the last stretch seen ends.
    column_runs: Vec<(usize, bool, usize)>,
}

impl PartMerger {
    /// A merge that starts with part 0 (`first`), whose layout every later part must share.
    pub fn new(first: &Partial) -> Result<Self, RqaError> {
        let layout = Layout::of(first);
        let (rows, cols) = (layout.rows, layout.cols);
        if layout.parts == 0 || rows == 0 || cols == 0 || layout.parts > cols {
            return Err(RqaError::BadPart {
                part: first.part,
                parts: layout.parts,
                cols,
            });
        }
        let mut merger = Self {
            layout,
            next: 0,
            histograms: Histograms::new(rows.max(cols)),
            counts: vec![0; rows + cols - 1],
            diagonal_runs: vec![(NONE, NONE); rows + cols - 1],
            column_runs: vec![(NONE, false, 0); if layout.symmetric { cols } else { 0 }],
        };
        merger.add(first)?;
        Ok(merger)
    }

    /// The bytes of a merge's state for a matrix of `rows × cols` (auto-recurrence:
    /// `symmetric`): the histograms, the per-diagonal counts and open runs, the columns' open
    /// runs. The parts, read one at a time, come on top.
    pub fn memory(rows: usize, cols: usize, symmetric: bool) -> u64 {
        let (rows, cols) = (rows as u64, cols as u64);
        let diagonals = (rows + cols).saturating_sub(1);
        let columns = if symmetric { cols } else { 0 };
        3 * 8 * (rows.max(cols) + 1) + diagonals * (8 + 16) + columns * 24
    }

    /// Adds the next part in band order: refused if it is not the next
    /// ([`RqaError::DuplicatePart`] for one seen, [`RqaError::MissingPart`] for one beyond),
    /// belongs to another analysis ([`RqaError::PartsDiffer`]) or is damaged
    /// ([`RqaError::DamagedPart`]). A refused part leaves the merge unusable.
    pub fn add(&mut self, p: &Partial) -> Result<(), RqaError> {
        let l = self.layout;
        if p.part < self.next {
            return Err(RqaError::DuplicatePart { part: p.part });
        }
        if Layout::of(p) != l || p.columns != part_columns(l.cols, l.symmetric, p.part, l.parts) {
            return Err(RqaError::PartsDiffer { part: p.part });
        }
        if p.part > self.next {
            return Err(RqaError::MissingPart {
                part: self.next,
                parts: l.parts,
            });
        }
        self.sum(p)?;
        self.join_diagonals(p)?;
        self.join_columns(p)?;
        self.next += 1;
        Ok(())
    }

    /// The analysis of the whole matrix, once every part was added.
    pub fn finish(mut self) -> Result<Analysis, RqaError> {
        let l = self.layout;
        if self.next < l.parts {
            return Err(RqaError::MissingPart {
                part: self.next,
                parts: l.parts,
            });
        }
        let (rows, cols, conv) = (l.rows, l.cols, l.conventions);
        let h = &mut self.histograms;
        for (idx, &(a, b)) in self.diagonal_runs.iter().enumerate() {
            if a != NONE {
                let (_, _, _, len) = diagonal_at(idx, rows, cols);
                record(&mut h.diagonal, b - a, a == 0 || b == len, conv.border);
            }
        }
        for &(a, black, end) in &self.column_runs {
            if a != NONE {
                record_column(h, &conv, black, end - a, true);
            }
        }
        let mut counts = self.counts;
        if l.symmetric {
            // the upper triangle's diagonal lines, mirrored, then the LOI
            for x in h.diagonal.iter_mut() {
                *x *= 2;
            }
            counts[rows - 1] = rows as u64;
            if conv.theiler_diagonal == 0 {
                if conv.border == Border::Include {
                    h.diagonal[rows] += 1;
                }
                h.loi_line = true;
            }
        }
        let counts = DiagonalCounts { rows, cols, counts };
        let (recurrences, cells) = counts.outside(conv.theiler_rr);
        Ok(Analysis {
            epsilon: f64::from_bits(l.epsilon),
            rows,
            cols,
            recurrences,
            cells,
            measures: Measures::from_histograms(
                &self.histograms,
                recurrences,
                cells,
                counts.trend(&conv),
                &conv,
            ),
            histograms: self.histograms,
            diagonal_recurrences: counts.counts,
        })
    }

    /// The part's histograms and diagonal counts added, each list checked for its length,
    /// every sum for overflow and every diagonal's count for its number of cells.
    fn sum(&mut self, p: &Partial) -> Result<(), RqaError> {
        let damaged = |why| RqaError::DamagedPart { part: p.part, why };
        let (rows, cols) = (self.layout.rows, self.layout.cols);
        // lines are disjoint runs of cells: a histogram covers at most the matrix's cells
        // (the upper triangle's, for the diagonals of an auto-recurrence matrix)
        let cells = rows as u128 * cols as u128;
        let upper = if self.layout.symmetric {
            rows as u128 * (rows as u128 - 1) / 2
        } else {
            cells
        };
        let h = &mut self.histograms;
        for (a, b, most) in [
            (&mut h.diagonal, &p.histograms.diagonal, upper),
            (&mut h.vertical, &p.histograms.vertical, cells),
            (&mut h.white, &p.histograms.white, cells),
        ] {
            if b.len() != a.len() {
                return Err(damaged("a histogram of the wrong length"));
            }
            let mut covered = 0u128;
            for (len, (x, y)) in a.iter_mut().zip(b).enumerate() {
                *x = x
                    .checked_add(*y)
                    .ok_or(damaged("a histogram's sum overflows"))?;
                covered += len as u128 * u128::from(*x);
            }
            if covered > most {
                return Err(damaged(
                    "a histogram's lines cover more cells than the matrix has",
                ));
            }
        }
        if p.diagonal_counts.len() != self.counts.len() {
            return Err(damaged("diagonal counts of the wrong length"));
        }
        for (k, (x, y)) in self.counts.iter_mut().zip(&p.diagonal_counts).enumerate() {
            let cells = diagonal_len(k as isize - rows as isize + 1, rows, cols) as u64;
            match x.checked_add(*y) {
                Some(sum) if sum <= cells => *x = sum,
                _ => return Err(damaged("more recurrences on a diagonal than it has cells")),
            }
        }
        Ok(())
    }

    /// Each open segment of the part's diagonals joined to its diagonal's open run.
    fn join_diagonals(&mut self, p: &Partial) -> Result<(), RqaError> {
        let l = self.layout;
        let (c0, c1) = p.columns;
        let border = l.conventions.border;
        let h = &mut self.histograms.diagonal;
        let mut previous = None;
        for s in &p.segments {
            let &Segment {
                diagonal,
                start,
                len,
                head,
                tail,
            } = s;
            if diagonal >= self.diagonal_runs.len() || previous >= Some(diagonal) {
                return Err(RqaError::DamagedPart {
                    part: p.part,
                    why: "a diagonal segment out of order or beyond the matrix",
                });
            }
            previous = Some(diagonal);
            let (_, _, j0, diagonal_len) = diagonal_at(diagonal, l.rows, l.cols);
            let (a, e) = (c0.max(j0), c1.min(j0 + diagonal_len));
            if a >= e || start != a - j0 || len != e - a || head > len || tail > len {
                return Err(RqaError::DamagedPart {
                    part: p.part,
                    why: "a diagonal segment that is not its band's stretch of the diagonal",
                });
            }
            let end = start + len;
            let run = &mut self.diagonal_runs[diagonal];
            let joined = run.1 == start && head > 0;
            if joined && head == len {
                run.1 = end;
                continue;
            }
            if joined {
                record(h, start + head - run.0, run.0 == 0, border);
            } else {
                if run.0 != NONE {
                    record(
                        h,
                        run.1 - run.0,
                        run.0 == 0 || run.1 == diagonal_len,
                        border,
                    );
                }
                if head == len {
                    *run = (start, end);
                    continue;
                }
                if head > 0 {
                    record(h, head, start == 0, border);
                }
            }
            *run = if tail > 0 {
                (end - tail, end)
            } else {
                (NONE, NONE)
            };
        }
        Ok(())
    }

    /// The part's column stretches (every one that is not a whole column, in column order)
    /// joined to their columns' open runs.
    fn join_columns(&mut self, p: &Partial) -> Result<(), RqaError> {
        let l = self.layout;
        let (c0, c1) = p.columns;
        let damaged = RqaError::DamagedPart {
            part: p.part,
            why: "column stretches that are not the band's",
        };
        // the band's column stretches that are not whole: of an auto-recurrence matrix the
        // rows [c0, c1) of every column before the band and the rows [0, c1) of its own
        let expected = if !l.symmetric || c0 == c1 {
            0..0
        } else if c1 == l.rows {
            0..c0
        } else {
            0..c1
        };
        if p.column_segments.len() != expected.len() {
            return Err(damaged);
        }
        let conv = l.conventions;
        for (j, s) in expected.zip(&p.column_segments) {
            let start = if j < c0 { c0 } else { 0 };
            let &ColumnSegment {
                column,
                lead,
                head,
                tail,
                trail,
                ..
            } = s;
            let ends_fit = |black: usize, white: usize| {
                (black == 0) != (white == 0) && black.max(white) <= s.len
            };
            if column != j
                || s.start != start
                || s.len != c1 - start
                || !ends_fit(head, lead)
                || !ends_fit(tail, trail)
            {
                return Err(damaged);
            }
            let (black, len) = if head > 0 {
                (true, head)
            } else {
                (false, lead)
            };
            let run = &mut self.column_runs[j];
            let from = match *run {
                (a, colour, _) if a != NONE && colour == black => a,
                (a, colour, _) if a != NONE => {
                    record_column(&mut self.histograms, &conv, colour, start - a, a == 0);
                    start
                }
                _ => start,
            };
            let end = start + s.len;
            if len == s.len {
                *run = (from, black, end);
                continue;
            }
            record_column(
                &mut self.histograms,
                &conv,
                black,
                start + len - from,
                from == 0,
            );
            *run = if tail > 0 {
                (end - tail, true, end)
            } else {
                (end - trail, false, end)
            };
        }
        Ok(())
    }
}

/// A joined diagonal line of `len` recorded in `hist`, unless it touches the border and the
/// border rule excludes such lines.
fn record(hist: &mut [u64], len: usize, touches: bool, border: Border) {
    if len > 0 && !(touches && border == Border::Exclude) {
        hist[len] += 1;
    }
}

/// A joined vertical (`black`) or white line of `len` recorded in `h` by the conventions'
/// border rules.
fn record_column(h: &mut Histograms, conv: &Conventions, black: bool, len: usize, touches: bool) {
    let (hist, rule) = if black {
        (&mut h.vertical, conv.border)
    } else {
        (&mut h.white, conv.white_border)
    };
    if !(touches && rule == Border::Exclude) {
        hist[len] += 1;
    }
}

/// Joins the parts of one split analysis ([`partial_rqa`](crate::partial_rqa) or
/// [`partial_cross_rqa`](crate::partial_cross_rqa), every index `0..parts` once, with the same
/// matrix and settings, in any order) into the [`Analysis`] the single run gives, bit for bit:
/// a [`PartMerger`] over the parts in band order.
pub fn merge_partials(parts: &[Partial]) -> Result<Analysis, RqaError> {
    let Some(first) = parts.first() else {
        return Err(RqaError::MissingPart { part: 0, parts: 0 });
    };
    let n = first.parts;
    let mut order: Vec<Option<&Partial>> = vec![None; n];
    for p in parts {
        if p.parts != n {
            return Err(RqaError::PartsDiffer { part: p.part });
        }
        match order.get_mut(p.part) {
            Some(slot @ None) => *slot = Some(p),
            _ => return Err(RqaError::DuplicatePart { part: p.part }),
        }
    }
    if let Some(missing) = order.iter().position(Option::is_none) {
        return Err(RqaError::MissingPart {
            part: missing,
            parts: n,
        });
    }
    let mut order = order.into_iter().flatten();
    let mut merger = PartMerger::new(order.next().expect("part 0"))?;
    for p in order {
        merger.add(p)?;
    }
    merger.finish()
}
