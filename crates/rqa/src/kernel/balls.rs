//! Bounding balls of windows of consecutive points: the screen that lets the hot loops skip
//! groups of pairs that cannot recur.

use super::NormKernel;
use crate::Points;

/// Points per window of [`Balls`].
pub(super) const WINDOW: usize = 8;

/// Relative safety margin of the ball test, far above its rounding errors (a few ulps).
pub(super) const MARGIN: f64 = 1e-9;

/// A bounding ball (in the norm of the analysis) of every window of [`WINDOW`] consecutive
/// points, stored by phase (`s mod 8`) so that the windows starting at `s, s + 8, …, s + 504` —
/// the eight 8-lane groups of each of eight consecutive 64-entry words — are contiguous and are
/// tested with the same 64-lane loops as the distances.
///
/// Consecutive points of a trajectory are close in phase space, so a window's ball is small. By
/// the triangle inequality no pair of a group recurs when the centres are farther apart than the
/// two radii plus ε; a word none of whose eight groups can recur is zero without a distance
/// computed. The test keeps a relative margin of 1e-9 on both sides, so it discards only pairs
/// whose distance exceeds ε by far more than rounding: the matrix is exactly the one computed
/// without it.
pub(crate) struct Balls {
    centre: Vec<f64>,
    radius: Vec<f64>,
    /// Windows per phase.
    per_phase: usize,
    dims: usize,
}

impl Balls {
    pub(crate) fn new<N: NormKernel>(p: &Points) -> Self {
        let (n, dims) = (p.len(), p.dims());
        let per_phase = n.div_ceil(WINDOW) + 1;
        let mut centre = vec![0.0; WINDOW * dims * per_phase];
        // windows that do not fit are never pruned
        let mut radius = vec![f64::INFINITY; WINDOW * per_phase];
        let mut c = vec![0.0; dims];
        for s in 0..(n + 1).saturating_sub(WINDOW) {
            let (phase, r) = (s % WINDOW, s / WINDOW);
            for (d, cd) in c.iter_mut().enumerate() {
                // the centre of the window's bounding box
                let w = &p.coord(d)[s..s + WINDOW];
                let lo = w.iter().copied().fold(f64::INFINITY, f64::min);
                let hi = w.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                *cd = 0.5 * (lo + hi);
                centre[(phase * dims + d) * per_phase + r] = *cd;
            }
            let mut rad: f64 = 0.0;
            for t in s..s + WINDOW {
                let mut acc = 0.0;
                for (d, cd) in c.iter().enumerate() {
                    acc = N::accumulate_one(acc, p.coord(d)[t] - cd);
                }
                rad = rad.max(N::finish(acc));
            }
            radius[phase * per_phase + r] = rad * (1.0 + MARGIN);
        }
        Self {
            centre,
            radius,
            per_phase,
            dims,
        }
    }

    /// Coordinate `d` of the centres of the 64 windows starting at `s, s + 8, …, s + 504`.
    #[inline(always)]
    pub(super) fn centres(&self, d: usize, s: usize) -> &[f64; 64] {
        let at = ((s % WINDOW) * self.dims + d) * self.per_phase + s / WINDOW;
        self.centre[at..at + 64].try_into().expect("64 windows")
    }

    /// Coordinate `d` of the centres of the 8 windows starting at `s, s + 8, …, s + 56`.
    #[inline(always)]
    pub(super) fn centres8(&self, d: usize, s: usize) -> &[f64; 8] {
        let at = ((s % WINDOW) * self.dims + d) * self.per_phase + s / WINDOW;
        self.centre[at..at + 8].try_into().expect("8 windows")
    }

    /// The radii of the 8 windows starting at `s, s + 8, …, s + 56`.
    #[inline(always)]
    pub(super) fn radii8(&self, s: usize) -> &[f64; 8] {
        let at = (s % WINDOW) * self.per_phase + s / WINDOW;
        self.radius[at..at + 8].try_into().expect("8 windows")
    }

    /// The radii of the same windows.
    #[inline(always)]
    pub(super) fn radii(&self, s: usize) -> &[f64; 64] {
        let at = (s % WINDOW) * self.per_phase + s / WINDOW;
        self.radius[at..at + 64].try_into().expect("64 windows")
    }
}
