//! Windowed RQA: the measures in sliding windows along the series — of its recurrence, of its
//! cross recurrence with a second series, or of their joint recurrence, window by window at the
//! same times.

use crate::{Analysis, Engine, Points, Progress, RqaError, Settings, cross_rqa, joint_rqa, rqa};
use roadchaos_parallel::map_in_order;

/// One window's analysis.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Window {
    /// Index of the window's first point.
    pub start: usize,
    /// The analysis of points `start .. start + len`.
    pub analysis: Analysis,
}

/// RQA of the windows `[s, s + window)` for `s = 0, step, 2 step, …` that fit in the series; the
/// threshold rule is applied in each window (a fixed ε is the same everywhere).
///
/// `progress` counts windows: the total is set before the first starts, and each finished
/// window adds one; [`Progress::cancel`] stops the run with [`RqaError::Cancelled`].
pub fn windowed_rqa(
    x: &Points,
    settings: &Settings,
    window: usize,
    step: usize,
    engine: Engine,
    progress: &Progress,
) -> Result<Vec<Window>, RqaError> {
    windows(x.len(), window, step, progress, |s| {
        rqa(&x.slice(s, window), settings, engine, &Progress::new())
    })
}

/// [`cross_rqa`] of the windows `[s, s + window)` of `x` and of `y` at the same `s` (the times
/// of the shorter series): each window equal to `cross_rqa` of the two slices, a relative
/// threshold resolved in `x`'s window.
pub fn windowed_cross_rqa(
    x: &Points,
    y: &Points,
    settings: &Settings,
    window: usize,
    step: usize,
    engine: Engine,
    progress: &Progress,
) -> Result<Vec<Window>, RqaError> {
    windows(x.len().min(y.len()), window, step, progress, |s| {
        let (a, b) = (x.slice(s, window), y.slice(s, window));
        cross_rqa(&a, &b, settings, engine, &Progress::new())
    })
}

/// [`joint_rqa`] of the windows `[s, s + window)` of two equally long series, `settings` those
/// of `x` and of `y`: each window equal to `joint_rqa` of the two slices, each series' threshold
/// resolved in its own window.
pub fn windowed_joint_rqa(
    x: &Points,
    y: &Points,
    (sx, sy): (&Settings, &Settings),
    window: usize,
    step: usize,
    engine: Engine,
    progress: &Progress,
) -> Result<Vec<Window>, RqaError> {
    if x.len() != y.len() {
        return Err(RqaError::LengthMismatch {
            a: x.len(),
            b: y.len(),
        });
    }
    windows(x.len(), window, step, progress, |s| {
        let (a, b) = (x.slice(s, window), y.slice(s, window));
        joint_rqa(&a, sx, &b, sy, engine, &Progress::new())
    })
}

/// `analyse(s)` for every window start `s` of a series of `n` points, in parallel and in order.
fn windows(
    n: usize,
    window: usize,
    step: usize,
    progress: &Progress,
    analyse: impl Fn(usize) -> Result<Analysis, RqaError> + Sync + Send,
) -> Result<Vec<Window>, RqaError> {
    if window == 0 || step == 0 || window > n {
        return Err(RqaError::BadWindow { window, step, n });
    }
    let starts: Vec<usize> = (0..=n - window).step_by(step).collect();
    progress.add_total(starts.len() as u64);
    let one = |&start: &usize| {
        if progress.is_cancelled() {
            return Err(RqaError::Cancelled);
        }
        let w = analyse(start).map(|analysis| Window { start, analysis });
        progress.advance(1);
        w
    };
    map_in_order(&starts, one).into_iter().collect()
}
