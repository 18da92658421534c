//! Which output times come next: every step, a grid, given times, or none.

use crate::{Observer, Output};

/// Output bookkeeping: for a grid, the index of the next grid point and the last one; for
/// given times, the index of the next one.
pub(super) enum OutputState<'a> {
    None,
    Steps,
    Grid {
        t0: f64,
        dt: f64,
        next: u64,
        last: u64,
        t_end: f64,
    },
    At {
        times: &'a [f64],
        next: usize,
    },
}

impl<'a> OutputState<'a> {
    pub(super) fn new(output: Output<'a>, t0: f64, t_end: f64) -> Self {
        match output {
            Output::At(times) => OutputState::At { times, next: 0 },
            Output::None => OutputState::None,
            Output::Steps => OutputState::Steps,
            Output::Grid { dt } => OutputState::Grid {
                t0,
                dt,
                next: 0,
                last: ((t_end - t0) / dt + 1e-9).floor().max(0.0) as u64,
                t_end,
            },
        }
    }

    /// The next output time of a grid or of given times (`None` when they are done, and for
    /// the other outputs): a grid point `t0 + k dt`, the last one clamped to `t_end`.
    pub(super) fn next_time(&self) -> Option<f64> {
        match *self {
            OutputState::Grid {
                t0,
                dt,
                next,
                last,
                t_end,
            } if next <= last => {
                let tk = t0 + next as f64 * dt;
                Some(if (tk - t_end) * dt.signum() > 0.0 {
                    t_end
                } else {
                    tk
                })
            }
            OutputState::At { times, next } => times.get(next).copied(),
            _ => None,
        }
    }

    /// Moves past the time [`OutputState::next_time`] gave.
    pub(super) fn advance(&mut self) {
        match self {
            OutputState::Grid { next, .. } => *next += 1,
            OutputState::At { next, .. } => *next += 1,
            OutputState::None | OutputState::Steps => {}
        }
    }

    pub(super) fn initial<O: Observer<N> + ?Sized, const N: usize>(
        &mut self,
        t0: f64,
        y0: &[f64; N],
        observer: &mut O,
    ) {
        match self {
            OutputState::None => {}
            OutputState::Steps => observer.observe(t0, y0),
            OutputState::Grid { next, .. } => {
                observer.observe(t0, y0);
                *next = 1;
            }
            OutputState::At { times, next } => {
                if times.first().is_some_and(|t| t.to_bits() == t0.to_bits()) {
                    observer.observe(t0, y0);
                    *next = 1;
                }
            }
        }
    }
}
