//! Windowed RQA: the measures in sliding windows along the series.

use crate::parallel::map_in_order;
use crate::{Analysis, Engine, Points, RqaError, Settings, rqa};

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
pub fn windowed_rqa(
    x: &Points,
    settings: &Settings,
    window: usize,
    step: usize,
    engine: Engine,
) -> Result<Vec<Window>, RqaError> {
    if window == 0 || step == 0 || window > x.len() {
        return Err(RqaError::BadWindow {
            window,
            step,
            n: x.len(),
        });
    }
    let starts: Vec<usize> = (0..=x.len() - window).step_by(step).collect();
    let one = |&start: &usize| {
        rqa(&x.slice(start, window), settings, engine).map(|analysis| Window { start, analysis })
    };
    map_in_order(&starts, one).into_iter().collect()
}
