//! Exact RQA split into parts that run anywhere (array tasks of a batch scheduler) and merge
//! into the analysis of one run, bit for bit.
//!
//! Part `p` of `n` holds the columns `[c0, c1)` of the recurrence matrix (the columns cut into
//! `n` bands of equal width, so of equal cell counts). Vertical and white lines lie in one
//! column: a part finds them whole. A diagonal crosses the bands: a part records the runs that
//! lie wholly inside its stretch of each diagonal in its histograms, and hands on the two runs
//! that touch the stretch's ends — the open segments — as [`Segment`]s. [`merge_partials`] joins
//! each diagonal's segments in column order, applies the border rule to the joined runs, adds
//! the histograms and the per-diagonal counts, and computes the measures as a single run does.
//! Every count is an integer, so the merged [`Analysis`] equals [`rqa`](crate::rqa)'s
//! (`cross_rqa`'s for two series) exactly.
//!
//! A part tests each of its cells twice (once along its column, once along its diagonal), as
//! the cross-recurrence engine does: for auto-recurrence the parts together do about four times
//! the work of the tiled single-process engine, which tests each cell of the upper triangle
//! once. Parts buy nodes, not efficiency.

use crate::engine::{DiagonalCounts, Progress, column_lines, diagonal_at};
use crate::kernel::{BLOCK_WORDS, Source, with_source};
use crate::lines::{Histograms, Rules, Tracker};
use crate::measures::Measures;
use crate::parallel::fold_range;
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

/// The columns of part `part` of `parts` of a matrix of `cols` columns: `[c0, c1)`, the bands as
/// equal as whole columns allow.
pub fn part_columns(cols: usize, part: usize, parts: usize) -> (usize, usize) {
    let at = |p: usize| (cols as u128 * p as u128 / parts.max(1) as u128) as usize;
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

/// Diagonals processed together per task (neighbours read overlapping coordinates).
const GROUP: usize = 16;

/// The lines, counts and open segments of the columns `[c0, c1)` of `src`.
fn band(
    src: &dyn Source,
    conv: &Conventions,
    (c0, c1): (usize, usize),
) -> (Histograms, Vec<u64>, Vec<Segment>) {
    let (rows, cols) = (src.rows(), src.cols());
    let max_len = rows.max(cols);
    let n_diag = rows + cols - 1;
    // the diagonals that meet the band: j0 = k (k ≥ 0) or 0, and j runs over [j0, j0 + len)
    let stretch = |idx: usize| -> Option<(usize, usize, usize, usize)> {
        let (_, i0, j0, len) = diagonal_at(idx, rows, cols);
        let (a, b) = (c0.max(j0), c1.min(j0 + len));
        (a < b).then(|| (i0 + (a - j0), a, a - j0, b - a))
    };
    let interior = Rules {
        black: Border::Include,
        white: None,
    };
    type State = (Vec<u64>, Vec<(usize, u64)>, Vec<Segment>);
    let (diagonal, per_k, mut segments) = fold_range(
        0..n_diag.div_ceil(GROUP),
        || -> State { (vec![0; max_len + 1], Vec::new(), Vec::new()) },
        |(mut hist, mut counts, mut segs), g| {
            let mut none: [u64; 0] = [];
            let mut words = Vec::new();
            for idx in g * GROUP..((g + 1) * GROUP).min(n_diag) {
                let Some((i, j, start, len)) = stretch(idx) else {
                    continue;
                };
                let k = idx as isize - (rows as isize - 1);
                words.clear();
                words.resize(len.div_ceil(64), 0);
                for (b, chunk) in words.chunks_mut(BLOCK_WORDS).enumerate() {
                    let off = b * BLOCK_WORDS * 64;
                    src.diagonal(i + off, j + off, (len - off).min(BLOCK_WORDS * 64), chunk);
                }
                counts.push((idx, words.iter().map(|w| u64::from(w.count_ones())).sum()));
                if k.unsigned_abs() < conv.theiler_diagonal {
                    continue;
                }
                let (head, tail) = (leading_ones(&words, len), trailing_ones(&words, len));
                if head > 0 || tail > 0 {
                    segs.push(Segment {
                        diagonal: idx,
                        start,
                        len,
                        head,
                        tail,
                    });
                }
                if head == len {
                    continue;
                }
                // the interior runs: the open ones cleared, what is left cannot touch an end
                clear(&mut words, 0, head);
                clear(&mut words, len - tail, len);
                let mut tracker = Tracker::new(interior);
                for (w, &word) in words.iter().enumerate() {
                    tracker.feed(word, (len - w * 64).min(64), &mut hist, &mut none);
                }
                tracker.finish(&mut hist, &mut none);
            }
            (hist, counts, segs)
        },
        |(mut h1, mut c1, mut s1), (h2, c2, s2)| {
            for (a, b) in h1.iter_mut().zip(&h2) {
                *a += b;
            }
            c1.extend(c2);
            s1.extend(s2);
            (h1, c1, s1)
        },
    );
    segments.sort_unstable_by_key(|s| s.diagonal);
    let mut counts = vec![0u64; n_diag];
    for (idx, c) in per_k {
        counts[idx] = c;
    }
    // whole columns: vertical and white lines, streamed
    let (vertical, white) = column_lines(src, conv, c0..c1, &Progress::new());
    (
        Histograms {
            diagonal,
            vertical,
            white,
            loi_line: false,
        },
        counts,
        segments,
    )
}

/// Clears bits `[a, b)` of a bit string.
fn clear(words: &mut [u64], a: usize, b: usize) {
    for bit in a..b {
        words[bit / 64] &= !(1u64 << (bit % 64));
    }
}

/// Ones from bit 0 on, in a bit string of `len` bits.
fn leading_ones(words: &[u64], len: usize) -> usize {
    let mut n = 0;
    for &w in words {
        let t = w.trailing_ones() as usize;
        n += t;
        if t < 64 {
            break;
        }
    }
    n.min(len)
}

/// Ones up to bit `len − 1`.
fn trailing_ones(words: &[u64], len: usize) -> usize {
    let mut n = 0;
    let mut end = len;
    while end > 0 {
        let w = (end - 1) / 64;
        let used = end - w * 64;
        // the `used` low bits of the word, shifted to the top
        let top = words[w] << (64 - used);
        let t = (top.leading_ones() as usize).min(used);
        n += t;
        if t < used {
            break;
        }
        end -= used;
    }
    n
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
            && p.conventions == first.conventions;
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
    fn leading_and_trailing_ones_across_words() {
        let words = [u64::MAX, 0b0111, 0, 1u64 << 63 | 1u64 << 62];
        assert_eq!(leading_ones(&words, 256), 67);
        assert_eq!(trailing_ones(&words, 256), 2);
        assert_eq!(trailing_ones(&[u64::MAX, 0b11], 66), 66);
        assert_eq!(leading_ones(&[u64::MAX, 0b11], 66), 66);
        // bits past len are zero: a string of 5 ones
        assert_eq!(trailing_ones(&[0b11111], 5), 5);
        assert_eq!(trailing_ones(&[0b10111], 5), 1);
        assert_eq!(leading_ones(&[0b10111], 5), 3);
        assert_eq!(part_columns(10, 0, 3), (0, 3));
        assert_eq!(part_columns(10, 2, 3), (6, 10));
    }
}
