//! Exact RQA split into parts that run anywhere (array tasks of a batch scheduler) and merge
//! into the analysis of one run, bit for bit.
//!
//! Part `p` of `n` holds the columns `[c0, c1)` of the recurrence matrix ([`part_columns`]):
//! of an auto-recurrence matrix the band's cells in the upper triangle (rows `i <= j`), of a
//! cross-recurrence matrix every row of the band, in bands of whole 64-column squares of nearly
//! equal cell counts. The part runs the single-process engine's squares over its cells and tests
//! each once, so the parts together test what the single run tests: the upper triangle of an
//! auto-recurrence matrix, every cell of a cross-recurrence one.
//!
//! Lines cross the bands. A diagonal `k` meets a band in the stretch of its columns
//! `[max(k, c0), c1)`; a column, by symmetry, in the rows `[0, c1)` of the band's own columns
//! and the rows `[c0, c1)` (mirrored) of every column before it (of a cross-recurrence matrix
//! a band's columns are whole). A part records the runs that lie wholly inside a stretch in
//! its histograms and hands on the runs that touch the stretch's ends — the open segments — as
//! [`Segment`]s (diagonal lines) and [`ColumnSegment`]s (vertical and white lines).
//! [`merge_partials`](crate::merge_partials) (a [`PartMerger`](crate::PartMerger), streamed in
//! band order) joins each line's segments in order, applies the border rules to the joined
//! runs, adds the histograms and the per-diagonal counts (mirrored, with the LOI, for
//! auto-recurrence), and computes the measures as a single run does. Every count is an
//! integer, so the merged [`Analysis`](crate::Analysis) equals [`rqa`](crate::rqa)'s
//! (`cross_rqa`'s for two series) exactly.

use crate::engine::diagonal_at;
use crate::kernel::{Source, with_source};
use crate::lines::{Ends, Histograms};
use crate::squares::sweep;
use crate::{Conventions, Norm, Points, RqaError, Settings, resolve_epsilon};
use roadchaos_parallel::Progress;

/// A run of recurrences that touches an end of a part's stretch of one diagonal: the part
/// cannot tell how long the line is, its neighbours hold the rest.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Segment {
    /// The diagonal `k = j − i`, as the index `k + rows − 1`.
    pub diagonal: usize,
    /// The stretch's first position along the diagonal (0 at the matrix border).
    pub start: usize,
    /// The stretch's length.
    pub len: usize,
    /// Recurrences from the stretch's first entry on (`len`: the whole stretch recurs).
    pub head: usize,
    /// Recurrences up to the stretch's last entry (`len` with `head`, or a run apart from it).
    pub tail: usize,
}

/// A part's stretch of one column (rows `start..start + len`) with the runs at its two ends:
/// vertical (black) and white lines cross the bands of an auto-recurrence matrix. At each end
/// one of the two runs is empty; a stretch of one colour has both of its lengths equal to `len`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ColumnSegment {
    /// The column `j`.
    pub column: usize,
    /// The stretch's first row.
    pub start: usize,
    /// The stretch's length.
    pub len: usize,
    /// Non-recurrences from the stretch's first row on.
    pub lead: usize,
    /// Recurrences from the stretch's first row on.
    pub head: usize,
    /// Recurrences up to the stretch's last row.
    pub tail: usize,
    /// Non-recurrences up to the stretch's last row.
    pub trail: usize,
}

/// One part of an exact split RQA: see the module documentation. Only diagonal stretches with
/// an open segment are kept (a stretch whose ends do not recur adds nothing to merge); every
/// column stretch that is not a whole column is (each of its ends is a black or a white run).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Partial {
    /// This part's index, `0 ≤ part < parts`.
    pub part: usize,
    /// The number of parts.
    pub parts: usize,
    /// Rows of the whole matrix.
    pub rows: usize,
    /// Columns of the whole matrix.
    pub cols: usize,
    /// Auto-recurrence (a symmetric matrix with its LOI).
    pub symmetric: bool,
    /// The norm.
    pub norm: Norm,
    /// The threshold, resolved.
    pub epsilon: f64,
    /// The conventions.
    pub conventions: Conventions,
    /// The part's columns, `[first, end)` (empty for some parts of a small auto-recurrence
    /// matrix split into more parts than it has squares per side).
    pub columns: (usize, usize),
    /// Lines wholly inside the part's stretches of their line (the diagonal lines of the upper
    /// triangle only: the merge mirrors them).
    pub histograms: Histograms,
    /// Recurrences per diagonal in the part's cells (index `k + rows − 1`; auto-recurrence:
    /// the upper triangle's counts mirrored, the LOI left to the merge).
    pub diagonal_counts: Vec<u64>,
    /// The open segments of the diagonals, by diagonal.
    pub segments: Vec<Segment>,
    /// The column stretches that are not whole columns, by column.
    pub column_segments: Vec<ColumnSegment>,
}

/// The columns of part `part` of `parts` of a matrix of `cols` columns: `[c0, c1)`, bands of
/// the engine's 64-column squares of nearly equal cell counts.
///
/// - Cross-recurrence (`symmetric` false): every part holds all rows of its columns, so the
///   bands are as equal as whole squares allow, or as whole columns allow where there are fewer
///   squares than parts.
/// - Auto-recurrence: the band of columns `[c0, c1)` holds the upper triangle's
///   `c1 (c1 + 1) / 2 − c0 (c0 + 1) / 2` cells, so band `p` ends at the square border `t` (in
///   squares, of `T`) whose `t (t + 1)` is nearest to `(p + 1) / parts` of `T (T + 1)` (the bands
///   narrow towards the last column); where there are fewer squares than parts some bands are
///   empty.
pub fn part_columns(cols: usize, symmetric: bool, part: usize, parts: usize) -> (usize, usize) {
    let parts = parts.max(1) as u128;
    let squares = cols.div_ceil(64) as u128;
    let at = |p: usize| {
        let p = p as u128;
        if symmetric {
            // t (t + 1) parts nearest to T (T + 1) p (ties to the lower t), in squares
            let target = squares * (squares + 1) * p;
            let at = |t: u128| t * (t + 1) * parts;
            let mut t = (target / parts).isqrt();
            while at(t + 1) <= target {
                t += 1;
            }
            while at(t) > target {
                t -= 1;
            }
            if target - at(t) > at(t + 1) - target {
                t += 1;
            }
            (64 * t).min(cols as u128) as usize
        } else if parts <= squares {
            (64 * (squares * p / parts)).min(cols as u128) as usize
        } else {
            (cols as u128 * p / parts) as usize
        }
    };
    (at(part), at(part + 1))
}

/// Part `part` of `parts` of [`rqa`](crate::rqa) of `x` (auto-recurrence). A threshold relative
/// to the data, or the exact ε of a recurrence rate, is resolved by every part, the same way;
/// for a `--rr` search (`O(N²)`) resolve it once with [`resolve_epsilon`] and give the parts
/// that fixed ε.
pub fn partial_rqa(
    x: &Points,
    settings: &Settings,
    part: usize,
    parts: usize,
) -> Result<Partial, RqaError> {
    partial_of(x, None, settings, part, parts)
}

/// Part `part` of `parts` of [`cross_rqa`](crate::cross_rqa) of `x` against `y`.
pub fn partial_cross_rqa(
    x: &Points,
    y: &Points,
    settings: &Settings,
    part: usize,
    parts: usize,
) -> Result<Partial, RqaError> {
    crate::analysis::same_dims(x, y)?;
    partial_of(x, Some(y), settings, part, parts)
}

fn partial_of(
    x: &Points,
    y: Option<&Points>,
    settings: &Settings,
    part: usize,
    parts: usize,
) -> Result<Partial, RqaError> {
    crate::analysis::check_conventions(&settings.conventions)?;
    let cols = y.map_or(x.len(), Points::len);
    if parts == 0 || part >= parts || parts > cols {
        return Err(RqaError::BadPart { part, parts, cols });
    }
    let eps = resolve_epsilon(x, settings, &Progress::new())?;
    let c = settings.conventions;
    Ok(with_source(x, y, settings.norm, eps, c.comparison, |src| {
        let columns = part_columns(src.cols(), src.symmetric(), part, parts);
        let (histograms, diagonal_counts, segments, column_segments) = band(src, &c, columns);
        Partial {
            part,
            parts,
            rows: src.rows(),
            cols: src.cols(),
            symmetric: src.symmetric(),
            norm: settings.norm,
            epsilon: eps,
            conventions: c,
            columns,
            histograms,
            diagonal_counts,
            segments,
            column_segments,
        }
    }))
}

/// What a part finds in its band: the histograms of the lines inside its stretches, the
/// per-diagonal counts, the open segments of the diagonals and of the columns.
type Band = (Histograms, Vec<u64>, Vec<Segment>, Vec<ColumnSegment>);

/// The lines, counts and open segments of the columns `[c0, c1)` of `src`: the matrix-free engine
/// over the band (the upper triangle's squares of a symmetric `src`, their rows mirrored; every
/// row otherwise), the runs that touch an end of their stretch kept apart.
fn band(src: &dyn Source, conv: &Conventions, (c0, c1): (usize, usize)) -> Band {
    let (rows, cols) = (src.rows(), src.cols());
    let symmetric = src.symmetric();
    let mut counts = vec![0u64; rows + cols - 1];
    if c0 == c1 {
        return (
            Histograms::new(rows.max(cols)),
            counts,
            Vec::new(),
            Vec::new(),
        );
    }
    let mut swept = sweep(src, conv, &Progress::new(), c0..c1, symmetric, true);
    let h = &mut swept.histograms;
    let mut column_segments = Vec::new();
    for (b, col) in swept.columns.iter_mut().enumerate() {
        for c in 0..64 {
            let j = swept.column_first + 64 * b + c;
            if j >= c1 {
                break;
            }
            // mirrored: the band's rows of a column before it, rows [0, c1) of its own
            let start = if symmetric && j < c0 { c0 } else { 0 };
            let end = if symmetric { c1 } else { rows };
            if start == 0 && end == rows {
                col.finish(c, rows, &mut h.vertical, &mut h.white);
            } else {
                let Ends {
                    lead,
                    head,
                    tail,
                    trail,
                } = col.take_ends(c, end, &mut h.vertical);
                column_segments.push(ColumnSegment {
                    column: j,
                    start,
                    len: end - start,
                    lead,
                    head,
                    tail,
                    trail,
                });
            }
        }
    }
    let mut segments = Vec::new();
    for b in 0..swept.diagonals.len() {
        for c in 0..64 {
            let k = swept.diagonal_of(b, c, c0);
            // auto-recurrence: the upper triangle's diagonals, k >= 1
            let lowest = if symmetric { 1 } else { 1 - rows as isize };
            if k < lowest || k >= cols as isize {
                continue;
            }
            let idx = (k + rows as isize - 1) as usize;
            let diag = &mut swept.diagonals[b];
            counts[idx] = diag.counts[c];
            if symmetric {
                counts[rows - 1 - k as usize] = diag.counts[c];
            }
            // the diagonal's stretch in the band: its columns [a, e)
            let (_, _, j0, len) = diagonal_at(idx, rows, cols);
            let (a, e) = (c0.max(j0), c1.min(j0 + len));
            if a >= e || k.unsigned_abs() < conv.theiler_diagonal {
                continue;
            }
            let stretch = e - a;
            // the inner runs are recorded; the runs at the stretch's ends are taken out
            let h = &mut swept.histograms;
            let Ends { head, tail, .. } =
                diag.trackers[c].take_ends(e, diag.rules, &mut h.diagonal);
            if head > 0 || tail > 0 {
                segments.push(Segment {
                    diagonal: idx,
                    start: a - j0,
                    len: stretch,
                    head,
                    tail,
                });
            }
        }
    }
    let h = swept.histograms;
    (
        Histograms {
            diagonal: h.diagonal,
            vertical: h.vertical,
            white: h.white,
            loi_line: false,
        },
        counts,
        segments,
        column_segments,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parts_are_bands_of_whole_squares() {
        assert_eq!(part_columns(1000, false, 0, 3), (0, 320));
        assert_eq!(part_columns(1000, false, 1, 3), (320, 640));
        assert_eq!(part_columns(1000, false, 2, 3), (640, 1000));
        // fewer squares than parts: the bands are as equal as whole columns allow
        assert_eq!(part_columns(10, false, 0, 3), (0, 3));
        assert_eq!(part_columns(10, false, 2, 3), (6, 10));
    }

    /// The upper triangle's bands: 16 squares, t (t + 1) of 9 · 10 and 13 · 14 nearest to a third
    /// and two thirds of 16 · 17; a single square's matrix in one band and empty ones.
    #[test]
    fn triangle_parts_hold_nearly_equal_cells() {
        assert_eq!(part_columns(1000, true, 0, 3), (0, 576));
        assert_eq!(part_columns(1000, true, 1, 3), (576, 832));
        assert_eq!(part_columns(1000, true, 2, 3), (832, 1000));
        assert_eq!(part_columns(50, true, 0, 3), (0, 0));
        assert_eq!(part_columns(50, true, 1, 3), (0, 50));
        assert_eq!(part_columns(50, true, 2, 3), (50, 50));
        // N = 10⁶ in 32 parts: the cells of each band within 1 % of the mean
        let n = 1_000_000u64;
        let cells = |c: usize| (c as u64) * (c as u64 + 1) / 2;
        for p in 0..32 {
            let (a, b) = part_columns(n as usize, true, p, 32);
            let share = (cells(b) - cells(a)) as f64 / (cells(n as usize) as f64 / 32.0);
            assert!((share - 1.0).abs() < 0.01, "part {p}: {share}");
        }
    }
}
