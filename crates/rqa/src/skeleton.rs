//! Skeletonized recurrence plots (Kraemer & Marwan 2019, Phys. Lett. A 383, 125977, §3):
//! tangential motion — a trajectory that runs alongside an earlier stretch of itself for a
//! while — thickens diagonal lines into bands of neighbouring lines, which inflates the
//! counts of diagonal lines and biases DET, L and ENTR. The skeleton keeps of every such band
//! its longest line.
//!
//! The rule, on a symmetric matrix (auto or joint recurrence): the diagonal lines of the upper
//! triangle, the LOI included, are placed in the close-returns map (one row per diagonal
//! `k = j − i ≥ 0`, a cell `(i, j)` at position `j`, the later of its two times, which is the
//! row position of Kraemer & Marwan's map of the lower triangle, mirrored). Two lines on
//! neighbouring diagonals touch when a cell of one is beside a cell of the other in that map
//! (their positions at most one apart). A cluster is a maximal set of lines joined by touching;
//! of every cluster the longest line is kept (of equally long ones the one on the farthest
//! diagonal, then the earliest — the order in which Kraemer & Marwan's scan takes them), every
//! other line is removed, and the kept lines are mirrored into the lower triangle. So the LOI,
//! the longest line, takes with it every line that touches it through a chain of neighbours.
//!
//! RecurrenceAnalysis.jl's `skeletonize` removes a cluster by a flood fill whose first step
//! looks only at the cells directly beside the kept line, not at those corner to corner: a
//! line that touches the kept one only at a corner can survive there. Here a cluster is every
//! line connected to it.

use crate::engine::RecurrenceMatrix;
use crate::kernel::{JointSource, with_source};
use crate::{Analysis, Conventions, Points, Progress, RqaError, Settings, resolve_epsilon};

/// A diagonal line of the upper triangle: its first row and length, on the diagonal its list
/// belongs to.
#[derive(Debug, Clone, Copy)]
struct Line {
    start: u32,
    len: u32,
}

/// Bytes per line while the skeleton is found: the line, its cluster's link and size, its
/// cluster's longest line.
pub const SKELETON_BYTES_PER_LINE: u64 = 20;

/// The skeleton of the symmetric recurrence matrix `m`: of every cluster of touching diagonal
/// lines only the longest (see the module documentation), mirrored, as a matrix of the same
/// size.
///
/// The lines are counted first; more than `max_bytes` for them (at
/// [`SKELETON_BYTES_PER_LINE`] each) is refused with [`RqaError::TooManyLines`] before they are
/// stored. A matrix that is not square and symmetric is refused with
/// [`RqaError::NotSymmetric`].
///
/// ```
/// use roadchaos_rqa::{Norm, Points, Profile, Settings, recurrence_matrix, skeletonize};
/// let x: Vec<f64> = (0..300).map(|i| (0.1 * i as f64).sin()).collect();
/// let p = Points::delay_embedding(&x, 2, 15).unwrap();
/// let (m, _) = recurrence_matrix(&p, &Settings::new(Norm::Euclidean, 0.3, Profile::Paper)).unwrap();
/// let s = skeletonize(&m, None).unwrap();
/// assert!(s.count() < m.count());
/// ```
pub fn skeletonize(
    m: &RecurrenceMatrix,
    max_bytes: Option<u64>,
) -> Result<RecurrenceMatrix, RqaError> {
    let n = m.rows();
    if m.cols() != n || !m.is_symmetric() {
        return Err(RqaError::NotSymmetric {
            rows: n,
            cols: m.cols(),
        });
    }
    let (lines, first) = upper_lines(m, max_bytes)?;
    let mut clusters = Clusters::new(lines.len());
    for k in 0..n.saturating_sub(1) {
        let (here, next) = (first[k]..first[k + 1], first[k + 1]..first[k + 2]);
        link(&lines, here, next, &mut clusters);
    }
    // of every cluster its longest line; of equally long ones the farthest diagonal's, then
    // the earliest: the first in the order (longer, farther, earlier)
    const NONE: u32 = u32::MAX;
    let mut best = vec![NONE; lines.len()];
    for k in (0..n).rev() {
        for at in first[k]..first[k + 1] {
            let root = clusters.root(at);
            if best[root] == NONE || lines[at].len > lines[best[root] as usize].len {
                best[root] = at as u32;
            }
        }
    }
    let mut skeleton = RecurrenceMatrix::zeros(n, n);
    for k in 0..n {
        for at in first[k]..first[k + 1] {
            if best[clusters.root(at)] as usize != at {
                continue;
            }
            let Line { start, len } = lines[at];
            for i in start as usize..(start + len) as usize {
                skeleton.set(i, i + k);
                skeleton.set(i + k, i);
            }
        }
    }
    Ok(skeleton)
}

/// Recurrence quantification analysis of the skeleton of `x`'s recurrence matrix
/// ([`skeletonize`]; the dense matrix, `N²/8` bytes twice, and the lines within `max_bytes`):
/// every measure, histogram and count of [`rqa`](crate::rqa), of the skeleton.
///
/// `progress` counts the matrix entries tested; [`Progress::cancel`] stops the run with
/// [`RqaError::Cancelled`].
pub fn skeleton_rqa(
    x: &Points,
    settings: &Settings,
    max_bytes: Option<u64>,
    progress: &Progress,
) -> Result<Analysis, RqaError> {
    crate::analysis::check_conventions(&settings.conventions)?;
    let eps = resolve_epsilon(x, settings, progress)?;
    let c = settings.conventions;
    let m = with_source(x, None, settings.norm, eps, c.comparison, |src| {
        RecurrenceMatrix::build(src, progress)
    });
    analyse(m, eps, &c, max_bytes, progress)
}

/// [`skeleton_rqa`] of the joint recurrence of `x` and `y` (as
/// [`joint_rqa`](crate::joint_rqa): each with its own norm and threshold, the conventions of
/// `sx`; `epsilon` in the result is `x`'s).
pub fn skeleton_joint_rqa(
    x: &Points,
    sx: &Settings,
    y: &Points,
    sy: &Settings,
    max_bytes: Option<u64>,
    progress: &Progress,
) -> Result<Analysis, RqaError> {
    crate::analysis::check_conventions(&sx.conventions)?;
    crate::analysis::same_len(x, y)?;
    let (ex, ey) = (
        resolve_epsilon(x, sx, progress)?,
        resolve_epsilon(y, sy, progress)?,
    );
    let c = sx.conventions;
    let m = with_source(x, None, sx.norm, ex, c.comparison, |a| {
        with_source(y, None, sy.norm, ey, c.comparison, |b| {
            RecurrenceMatrix::build(&JointSource { a, b }, progress)
        })
    });
    analyse(m, ex, &c, max_bytes, progress)
}

/// The analysis of the skeleton of `m` (built under `progress`, which a cancel leaves
/// unfinished).
fn analyse(
    m: RecurrenceMatrix,
    eps: f64,
    c: &Conventions,
    max_bytes: Option<u64>,
    progress: &Progress,
) -> Result<Analysis, RqaError> {
    if progress.is_cancelled() {
        return Err(RqaError::Cancelled);
    }
    let skeleton = skeletonize(&m, max_bytes)?;
    drop(m);
    let (histograms, counts) = skeleton.statistics(c, true);
    Ok(crate::analysis::from_statistics(histograms, counts, eps, c))
}

/// The diagonal lines of the upper triangle, diagonal by diagonal (`k = 0, 1, …`), each
/// diagonal's by start, and where each diagonal's begin (`first[k]..first[k + 1]`).
fn upper_lines(
    m: &RecurrenceMatrix,
    max_bytes: Option<u64>,
) -> Result<(Vec<Line>, Vec<usize>), RqaError> {
    let n = m.rows();
    let runs = |k: usize, f: &mut dyn FnMut(usize, usize)| {
        let mut start = None;
        for i in 0..n - k {
            match (m.get(i, i + k), start) {
                (true, None) => start = Some(i),
                (false, Some(s)) => {
                    f(s, i - s);
                    start = None;
                }
                _ => {}
            }
        }
        if let Some(s) = start {
            f(s, n - k - s);
        }
    };
    let mut count = 0u64;
    for k in 0..n {
        runs(k, &mut |_, _| count += 1);
    }
    let bytes = count * SKELETON_BYTES_PER_LINE;
    // the lines are indexed by u32
    let max = max_bytes
        .unwrap_or(u64::MAX)
        .min(u64::from(u32::MAX - 1) * SKELETON_BYTES_PER_LINE);
    if bytes > max {
        return Err(RqaError::TooManyLines {
            lines: count,
            bytes,
            max_bytes: max,
        });
    }
    let mut lines = Vec::with_capacity(count as usize);
    let mut first = Vec::with_capacity(n + 2);
    for k in 0..n {
        first.push(lines.len());
        runs(k, &mut |start, len| {
            lines.push(Line {
                start: start as u32,
                len: len as u32,
            })
        });
    }
    first.extend([lines.len(), lines.len()]);
    Ok((lines, first))
}

/// Joins the lines of diagonal `k` (`here`) and of `k + 1` (`next`) that touch: a line on `k`
/// of rows `[a₁, b₁]` has positions `[a₁ + k, b₁ + k]`, one on `k + 1` of rows `[a₂, b₂]` has
/// `[a₂ + k + 1, b₂ + k + 1]`; they touch when these are at most one apart: `a₂ ≤ b₁` and
/// `a₁ ≤ b₂ + 2`. Both lists are sorted and their lines disjoint, so one pass over both finds
/// every touching pair.
fn link(
    lines: &[Line],
    here: std::ops::Range<usize>,
    next: std::ops::Range<usize>,
    clusters: &mut Clusters,
) {
    let end = |l: Line| u64::from(l.start) + u64::from(l.len) - 1;
    let mut from = next.start;
    for a in here {
        let (a1, b1) = (u64::from(lines[a].start), end(lines[a]));
        // lines of k + 1 that end too early for this line end too early for the next ones
        while from < next.end && end(lines[from]) + 2 < a1 {
            from += 1;
        }
        for b in from..next.end {
            if u64::from(lines[b].start) > b1 {
                break;
            }
            clusters.join(a, b);
        }
    }
}

/// Disjoint sets of lines (union by size, path halving).
struct Clusters {
    parent: Vec<u32>,
    size: Vec<u32>,
}

impl Clusters {
    fn new(n: usize) -> Self {
        Self {
            parent: (0..n as u32).collect(),
            size: vec![1; n],
        }
    }

    fn root(&mut self, mut at: usize) -> usize {
        while self.parent[at] as usize != at {
            let grand = self.parent[self.parent[at] as usize];
            self.parent[at] = grand;
            at = grand as usize;
        }
        at
    }

    fn join(&mut self, a: usize, b: usize) {
        let (mut a, mut b) = (self.root(a), self.root(b));
        if a == b {
            return;
        }
        if self.size[a] < self.size[b] {
            std::mem::swap(&mut a, &mut b);
        }
        self.parent[b] = a as u32;
        self.size[a] += self.size[b];
    }
}
