//! Windowed RQA: the measures in sliding windows along the series.

use crate::{Analysis, Engine, Points, Progress, RqaError, Settings, rqa};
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
    if window == 0 || step == 0 || window > x.len() {
        return Err(RqaError::BadWindow {
            window,
            step,
            n: x.len(),
        });
    }
    let starts: Vec<usize> = (0..=x.len() - window).step_by(step).collect();
    progress.add_total(starts.len() as u64);
    let one = |&start: &usize| {
        if progress.is_cancelled() {
            return Err(RqaError::Cancelled);
        }
        let w = rqa(&x.slice(start, window), settings, engine, &Progress::new())
            .map(|analysis| Window { start, analysis });
        progress.advance(1);
        w
    };
    map_in_order(&starts, one).into_iter().collect()
}
