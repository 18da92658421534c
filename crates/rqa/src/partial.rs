//! Exact RQA split into parts that run anywhere (array tasks of a batch scheduler) and merge
//! into the analysis of one run, bit for bit.
//!
//! Part `p` of `n` holds the columns `[c0, c1)` of the recurrence matrix, every row of them
//! ([`part_columns`]: bands of whole 64-column tiles, so of nearly equal cell counts). Vertical
//! and white lines lie in one column: a part finds them whole. A diagonal crosses the bands: a
//! part records the runs that lie wholly inside its stretch of each diagonal in its histograms,
//! and hands on the two runs that touch the stretch's ends — the open segments — as
//! [`Segment`]s. [`merge_partials`] joins each diagonal's segments in column order, applies the
//! border rule to the joined runs, adds the histograms and the per-diagonal counts, and computes
//! the measures as a single run does. Every count is an integer, so the merged [`Analysis`]
//! equals [`rqa`](crate::rqa)'s (`cross_rqa`'s for two series) exactly.
//!
//! A part runs the single-process engine's tiles over its band and tests each of its cells
//! once; the band holds both triangles of an auto-recurrence matrix (a column's lower part is
//! not mirrored from another band), so the parts of an auto-recurrence analysis together test
//! every cell, twice the upper triangle the single run tests. Parts buy nodes, not efficiency.

use crate::engine::{DiagonalCounts, Progress, diagonal_at};
use crate::kernel::{Source, with_source};
use crate::lines::Histograms;
use crate::measures::Measures;
use crate::tiles::sweep;
use crate::{Analysis, Border, Conventions, Norm, Points, RqaError, Settings, resolve_epsilon};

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

/// One part of an exact split RQA: see the module documentation. Only stretches with an open
/// segment are kept (a stretch whose ends do not recur adds nothing to merge).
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
    /// The part's columns, `[first, end)`.
    pub columns: (usize, usize),
    /// Lines wholly inside the part: every vertical and white line of its columns, the diagonal
    /// runs that touch neither end of the part's stretch of their diagonal.
    pub histograms: Histograms,
    /// Recurrences per diagonal in the part's columns (index `k + rows − 1`).
    pub diagonal_counts: Vec<u64>,
    /// The open segments, by diagonal.
    pub segments: Vec<Segment>,
}

/// The columns of part `part` of `parts` of a matrix of `cols` columns: `[c0, c1)`, bands of
/// the engine's 64-column tiles as equal as whole tiles allow (so of nearly equal cell counts:
/// every part holds all rows of its columns), or as equal as whole columns allow where there
/// are fewer tiles than parts.
pub fn part_columns(cols: usize, part: usize, parts: usize) -> (usize, usize) {
    let parts = parts.max(1) as u128;
    let tiles = cols.div_ceil(64) as u128;
    let at = |p: usize| {
        if parts <= tiles {
            (64 * (tiles * p as u128 / parts)).min(cols as u128) as usize
        } else {
            (cols as u128 * p as u128 / parts) as usize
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
    let eps = resolve_epsilon(x, settings)?;
    let c = settings.conventions;
    Ok(with_source(x, y, settings.norm, eps, c.comparison, |src| {
        let columns = part_columns(src.cols(), part, parts);
        let (histograms, diagonal_counts, segments) = band(src, &c, columns);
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
        }
    }))
}

/// The lines, counts and open segments of the columns `[c0, c1)` of `src`: the tiled engine
/// over the band, every row (no mirrored rows, so each column is whole), the diagonals' runs that
/// touch an end of their stretch kept apart.
fn band(
    src: &dyn Source,
    conv: &Conventions,
    (c0, c1): (usize, usize),
) -> (Histograms, Vec<u64>, Vec<Segment>) {
    let (rows, cols) = (src.rows(), src.cols());
    let mut swept = sweep(src, conv, &Progress::new(), c0..c1, false, true);
    let h = &mut swept.histograms;
    for (b, col) in swept.columns.iter_mut().enumerate() {
        for (c, t) in col.trackers.iter_mut().enumerate() {
            if c0 + 64 * b + c < c1 {
                t.finish(rows, col.rules, &mut h.vertical, &mut h.white);
            }
        }
    }
    let mut counts = vec![0u64; rows + cols - 1];
    let mut segments = Vec::new();
    for b in 0..swept.diagonals.len() {
        for c in 0..64 {
            let k = swept.diagonal_of(b, c, c0);
            if k <= -(rows as isize) || k >= cols as isize {
                continue;
            }
            let idx = (k + rows as isize - 1) as usize;
            let diag = &mut swept.diagonals[b];
            counts[idx] = diag.counts[c];
            // the diagonal's stretch in the band: its columns [a, e)
            let (_, _, j0, len) = diagonal_at(idx, rows, cols);
            let (a, e) = (c0.max(j0), c1.min(j0 + len));
            if a >= e || k.unsigned_abs() < conv.theiler_diagonal {
                continue;
            }
            let stretch = e - a;
            // the inner runs are recorded; the runs at the stretch's ends are taken out
            let h = &mut swept.histograms;
            let (head, tail) = diag.trackers[c].take_ends(e, diag.rules, &mut h.diagonal);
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
    )
}

/// Joins the parts of one split analysis ([`partial_rqa`] or [`partial_cross_rqa`], every
/// index `0..parts` once, with the same matrix and settings) into the [`Analysis`] the single
/// run gives, bit for bit.
pub fn merge_partials(parts: &[Partial]) -> Result<Analysis, RqaError> {
    let Some(first) = parts.first() else {
        return Err(RqaError::MissingPart { part: 0, parts: 0 });
    };
    let n = first.parts;
    let mut seen = vec![false; n];
    for p in parts {
        let same = p.parts == n
            && p.rows == first.rows
            && p.cols == first.cols
            && p.symmetric == first.symmetric
            && p.norm == first.norm
            && p.epsilon.to_bits() == first.epsilon.to_bits()
            && p.conventions == first.conventions
            && p.columns == part_columns(first.cols, p.part, n);
        if !same {
            return Err(RqaError::PartsDiffer { part: p.part });
        }
        if p.part >= n || std::mem::replace(&mut seen[p.part], true) {
            return Err(RqaError::DuplicatePart { part: p.part });
        }
    }
    if let Some(missing) = seen.iter().position(|s| !s) {
        return Err(RqaError::MissingPart {
            part: missing,
            parts: n,
        });
    }
    let (rows, cols, conv) = (first.rows, first.cols, first.conventions);
    let mut h = Histograms::new(rows.max(cols));
    let mut counts = vec![0u64; rows + cols - 1];
    for p in parts {
        for (a, b) in [
            (&mut h.diagonal, &p.histograms.diagonal),
            (&mut h.vertical, &p.histograms.vertical),
            (&mut h.white, &p.histograms.white),
        ] {
            for (x, y) in a.iter_mut().zip(b) {
                *x += y;
            }
        }
        for (x, y) in counts.iter_mut().zip(&p.diagonal_counts) {
            *x += y;
        }
    }
    let mut segments: Vec<&Segment> = parts.iter().flat_map(|p| &p.segments).collect();
    segments.sort_unstable_by_key(|s| (s.diagonal, s.start));
    let record = |hist: &mut Vec<u64>, len: usize, touches: bool| {
        if len > 0 && !(touches && conv.border == Border::Exclude) {
            hist[len] += 1;
        }
    };
    for diagonal in segments.chunk_by(|a, b| a.diagonal == b.diagonal) {
        let (_, _, _, diagonal_len) = diagonal_at(diagonal[0].diagonal, rows, cols);
        // the run being joined: its start and end positions along the diagonal
        let mut run: Option<(usize, usize)> = None;
        for s in diagonal {
            let end = s.start + s.len;
            match run {
                Some((a, b)) if b == s.start && s.head > 0 => {
                    if s.head == s.len {
                        run = Some((a, end));
                        continue;
                    }
                    record(&mut h.diagonal, b + s.head - a, a == 0);
                }
                _ => {
                    if let Some((a, b)) = run {
                        record(&mut h.diagonal, b - a, a == 0 || b == diagonal_len);
                    }
                    if s.head == s.len {
                        run = Some((s.start, end));
                        continue;
                    }
                    if s.head > 0 {
                        record(&mut h.diagonal, s.head, s.start == 0);
                    }
                }
            }
            run = (s.tail > 0).then(|| (end - s.tail, end));
        }
        if let Some((a, b)) = run {
            record(&mut h.diagonal, b - a, a == 0 || b == diagonal_len);
        }
    }
    h.loi_line = first.symmetric && conv.theiler_diagonal == 0;
    let counts = DiagonalCounts { rows, cols, counts };
    let (recurrences, cells) = counts.outside(conv.theiler_rr);
    Ok(Analysis {
        epsilon: first.epsilon,
        rows,
        cols,
        recurrences,
        cells,
        measures: Measures::from_histograms(&h, recurrences, cells, counts.trend(&conv), &conv),
        histograms: h,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parts_are_bands_of_whole_tiles() {
        assert_eq!(part_columns(1000, 0, 3), (0, 320));
        assert_eq!(part_columns(1000, 1, 3), (320, 640));
        assert_eq!(part_columns(1000, 2, 3), (640, 1000));
        // fewer tiles than parts: the bands are as equal as whole columns allow
        assert_eq!(part_columns(10, 0, 3), (0, 3));
        assert_eq!(part_columns(10, 2, 3), (6, 10));
    }
}
