//! A whole parameter plane: every `(ω, a)` of two axes classified, spread over the cores.

use crate::classify::check_steps;
use crate::error::check_row;
use crate::{
    ExperimentError, LANES, Oscillator, Outcome, Settling, classify_row, classify_row_settling,
    escape_times, rk4_step,
};
use roadchaos_parallel::{Progress, map_in_order};

/// Bytes the result of a sweep of `points` grid points holds ([`SweepPoint`]s): an estimate for
/// refusing a sweep before it starts.
pub fn sweep_memory(points: usize) -> u64 {
    (points as u64).saturating_mul(std::mem::size_of::<SweepPoint>() as u64)
}

/// How long each point of a sweep is integrated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RunLength {
    /// Every point for the full time ([`classify_row`]): the reference.
    Full,
    /// Each point until its outcome is known ([`classify_row_settling`]).
    Settling(Settling),
}

/// One classified point of the forcing plane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepPoint {
    /// Forcing frequency ω.
    pub omega: f64,
    /// Forcing amplitude a.
    pub a: f64,
    /// What the orbit from rest did.
    pub outcome: Outcome,
}

/// Amplitudes per work unit of a settling sweep: a queue long enough to keep the lanes busy
/// (32 points for each of the [`LANES`]), fixed so that the results do not depend on the
/// number of threads.
pub const SETTLING_SEGMENT: usize = 32 * LANES;

/// Classifies every point of `omegas × amps` (row-major: `omegas` outer) for `time` each
/// (see [`classify_row`] and [`classify_row_settling`]); every argument is checked before any
/// work starts. Work units (a batch of [`LANES`]
/// amplitudes, or a [`SETTLING_SEGMENT`] of them) run in parallel with the `rayon` feature;
/// the result is the same bit for bit on any number of threads.
///
/// `progress` counts grid points, each work unit's as it finishes (the total is
/// `omegas.len() * amps.len()`); [`Progress::cancel`] stops the run before the next unit with
/// [`ExperimentError::Cancelled`].
pub fn sweep<O, const N: usize, const M: usize>(
    osc: &O,
    omegas: &[f64],
    amps: &[f64],
    time: f64,
    length: RunLength,
    progress: &Progress,
) -> Result<Vec<SweepPoint>, ExperimentError>
where
    O: Oscillator<N, M>,
{
    for &w in omegas {
        check_row(w, amps, time)?;
        check_steps(w, time)?;
    }
    if let RunLength::Settling(s) = &length {
        s.check()?;
    }
    let unit = match length {
        RunLength::Full => LANES,
        RunLength::Settling(_) => SETTLING_SEGMENT,
    };
    let tasks: Vec<(f64, &[f64])> = omegas
        .iter()
        .flat_map(|&w| amps.chunks(unit).map(move |c| (w, c)))
        .collect();
    progress.add_total((omegas.len() * amps.len()) as u64);
    let run = |&(w, chunk): &(f64, &[f64])| {
        if progress.is_cancelled() {
            return Ok(Vec::new());
        }
        let outcomes = match length {
            RunLength::Full => classify_row(osc, w, chunk, time),
            RunLength::Settling(s) => classify_row_settling(osc, w, chunk, time, &s),
        };
        progress.advance(chunk.len() as u64);
        outcomes
    };
    let outcomes =
        progress.unless_cancelled(map_in_order(&tasks, run), ExperimentError::Cancelled)?;
    let mut points = Vec::with_capacity(omegas.len() * amps.len());
    for ((w, chunk), outcome) in tasks.iter().zip(outcomes) {
        for (&a, outcome) in chunk.iter().zip(outcome?) {
            points.push(SweepPoint {
                omega: *w,
                a,
                outcome,
            });
        }
    }
    Ok(points)
}

/// The escape threshold from rest along ω: for each frequency's row of `points` (as [`sweep`]
/// returns them: ω-major, `amps` amplitudes per row, increasing), the smallest amplitude whose
/// orbit escapes, `None` where none of the row's does. Escape need not be monotone in `a`
/// (tongues of escape alternate with bounded orbits): this is the first escape up the row.
///
/// ```
/// use roadchaos_escape::{Outcome, SweepPoint, escape_threshold};
/// let p = |omega, a, outcome| SweepPoint { omega, a, outcome };
/// let bounded = Outcome::Bounded { lyapunov: -0.1, k: 0.0 };
/// let points = [
///     p(1.0, 0.1, bounded), p(1.0, 0.2, Outcome::Escaped(5.0)), p(1.0, 0.3, bounded),
///     p(2.0, 0.1, bounded), p(2.0, 0.2, bounded), p(2.0, 0.3, bounded),
/// ];
/// assert_eq!(escape_threshold(&points, 3), vec![(1.0, Some(0.2)), (2.0, None)]);
/// ```
pub fn escape_threshold(points: &[SweepPoint], amps: usize) -> Vec<(f64, Option<f64>)> {
    points
        .chunks(amps.max(1))
        .map(|row| {
            let first = row
                .iter()
                .find(|p| matches!(p.outcome, Outcome::Escaped(_)))
                .map(|p| p.a);
            (row[0].omega, first)
        })
        .collect()
}

/// The smallest amplitude in `[lo, hi]` at frequency `omega` whose orbit from rest
/// ([`Oscillator::rest`]) escapes within `horizon`, by bisection to `tolerance`: each trial one
/// orbit of [`escape_times`] at the sweep's step ([`rk4_step`]). Where escapes alternate with
/// bounded orbits up the amplitude (tongues), this is one crossing inside the bracket, not
/// necessarily the first. Refused unless the orbit stays at `lo` and escapes at `hi`.
///
/// ```
/// use roadchaos_escape::escape_threshold_from_rest;
/// use roadchaos_escape::problems::ForcedLinear;
/// // linear: the orbit from rest scales with a, so the threshold scales with the bound
/// let t = |bound| escape_threshold_from_rest(&ForcedLinear { damping: 0.5, bound }, 3.0, (0.1, 100.0), 50.0, 1e-9).unwrap();
/// assert!((t(2.0) / t(1.0) - 2.0).abs() < 1e-7);
/// ```
pub fn escape_threshold_from_rest<O, const N: usize, const M: usize>(
    osc: &O,
    omega: f64,
    (lo, hi): (f64, f64),
    horizon: f64,
    tolerance: f64,
) -> Result<f64, ExperimentError>
where
    O: Oscillator<N, M>,
{
    crate::error::positive("tolerance", tolerance)?;
    let (h, _) = rk4_step(omega);
    let escapes = |a: f64| -> Result<bool, ExperimentError> {
        Ok(escape_times(osc, omega, a, &[osc.rest()], h, horizon, &Progress::new())?[0].is_some())
    };
    crate::error::finite("lo", lo)?;
    crate::error::finite("hi", hi)?;
    if lo >= hi || escapes(lo)? {
        return Err(ExperimentError::DoesNotFit {
            name: "lo",
            value: lo,
            why: "the bracket's lower end must be below its upper end, with the orbit from rest bounded there",
        });
    }
    if !escapes(hi)? {
        return Err(ExperimentError::DoesNotFit {
            name: "hi",
            value: hi,
            why: "the orbit from rest must escape at the bracket's upper end",
        });
    }
    let (mut lo, mut hi) = (lo, hi);
    while hi - lo > tolerance {
        let mid = 0.5 * (lo + hi);
        if escapes(mid)? {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Ok(0.5 * (lo + hi))
}
