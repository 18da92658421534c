//! Early stopping for the classification of a row of the forcing plane: a lane whose
//! stroboscopic samples repeat has settled on a periodic orbit, and its largest Lyapunov
//! exponent is the Floquet exponent of that orbit; freed lanes take the next point of the row.

use std::collections::VecDeque;

use nalgebra::DMatrix;
use roadchaos_chaos::zero_one_test;
use roadchaos_ode::rk4_batch;

use crate::classify::{ZERO_ONE_FREQUENCIES, check_steps, periods_for, rk4_step};
use crate::error::{check_row, positive};
use crate::{ExperimentError, LANES, Oscillator, Outcome};

/// When a lane counts as settled on a periodic orbit (see [`classify_row_settling`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settling {
    /// Largest difference between two stroboscopic samples `k` periods apart, per component,
    /// relative to that component's largest size over the last `max_period + 1` samples, for
    /// them to count as a repetition.
    pub tolerance: f64,
    /// Longest period looked for, in forcing periods.
    pub max_period: u32,
    /// Consecutive forcing periods over which the repetition must hold before the orbit is
    /// looked for (at least `2 k` for period `k`).
    pub confirmations: u32,
    /// Forcing periods integrated before repetitions are looked for.
    pub min_periods: u64,
}

impl Settling {
    /// The early-stopping settings checked: a tolerance finite and > 0, periods looked for
    /// from 1 on.
    pub(crate) fn check(&self) -> Result<(), ExperimentError> {
        positive("tolerance", self.tolerance)?;
        if self.max_period == 0 {
            return Err(ExperimentError::DoesNotFit {
                name: "max_period",
                value: 0.0,
                why: "periods are looked for from 1 forcing period on",
            });
        }
        Ok(())
    }
}

impl Default for Settling {
    /// Tolerance `5e-2`, periods up to 8, 6 confirmations, looking from the 10th period.
    fn default() -> Self {
        Self {
            tolerance: 5e-2,
            max_period: 8,
            confirmations: 6,
            min_periods: 10,
        }
    }
}

/// One lane's point and its accumulators.
struct Lane<const N: usize> {
    /// Index of the point in the row.
    point: usize,
    /// The global period at which the lane started.
    start: u64,
    /// Σ ln |δ| over the periods after the transient.
    sum_log: f64,
    /// The last `max_period + 1` stroboscopic states, newest last.
    strobe: VecDeque<[f64; N]>,
    /// Samples for the 0-1 test (second half).
    samples: Vec<f64>,
    /// The period being confirmed and for how many consecutive periods it has held.
    candidate: Option<(u32, u32)>,
    /// Failed searches for the orbit: each doubles the confirmations needed for the next.
    failures: u32,
}

/// As [`classify_row`](crate::classify_row), stopping each lane as soon as its outcome is
/// known, with freed lanes refilled from the row's queue of amplitudes:
///
/// - **Escape**: at the step the escape rule fires, as in the full-length run.
/// - **Settled periodic orbit**: once the stroboscopic states (every forcing period `T = 2π/ω`)
///   repeat with period `k ≤ max_period` to `tolerance` (relative to each component's size on
///   the orbit) for `max(confirmations, 2k)` consecutive periods, Newton's method on the
///   `k`-period map, with the monodromy matrix `Φ` over `k T` from `N` tangent lanes
///   `e_1 … e_N`, finds the periodic orbit near the last sample. If it converges within 20 % of
///   the sample (relative to its size) and the orbit is stable (`|μ_max(Φ)| < 1`), the lane has
///   settled: its largest Lyapunov exponent is the Floquet exponent `ln |μ_max(Φ)| / (k T)`, its
///   period the orbit's least period ([`Outcome::Periodic`]; the 0-1 test is not needed). If
///   not, the repetition must be confirmed anew, for twice as many periods, before the next try.
/// - Otherwise the lane runs the full [`periods_for`](crate::periods_for)`(omega, time)` periods
///   and ends as the full-length run does (Benettin average over the second half, 0-1 test).
///
/// A refilled lane starts from rest at a whole number of forcing periods of the batch's clock;
/// since the forcing is `T`-periodic it sees the same forcing as from time 0 (its times are
/// reported from its own start), up to the rounding of the clock.
pub fn classify_row_settling<O, const N: usize, const M: usize>(
    osc: &O,
    omega: f64,
    amps: &[f64],
    time: f64,
    settling: &Settling,
) -> Result<Vec<Outcome>, ExperimentError>
where
    O: Oscillator<N, M>,
{
    check_row(omega, amps, time)?;
    check_steps(omega, time)?;
    settling.check()?;
    let mut outcomes = vec![Outcome::Undecided; amps.len()];
    let mut queue = 0..amps.len();
    let (h, steps) = rk4_step(omega);
    let span = steps as f64 * h;
    let periods = periods_for(omega, time);
    let transient = periods / 2;
    let rest = osc.rest();
    let mut lanes: [Option<Lane<N>>; LANES] = std::array::from_fn(|_| None);
    let mut a = [amps.first().copied().unwrap_or(0.0); LANES];
    let mut z = [[0.0; LANES]; M];
    let start_lane = |l: usize, point: usize, k: u64, z: &mut [[f64; LANES]; M]| {
        for i in 0..M {
            z[i][l] = if i < N { rest[i] } else { 0.0 };
        }
        z[N][l] = 1.0;
        Lane {
            point,
            start: k,
            sum_log: 0.0,
            strobe: VecDeque::with_capacity(settling.max_period as usize + 1),
            samples: Vec::new(),
            candidate: None,
            failures: 0,
        }
    };
    for (l, lane) in lanes.iter_mut().enumerate() {
        if let Some(p) = queue.next() {
            a[l] = amps[p];
            *lane = Some(start_lane(l, p, 0, &mut z));
        }
    }
    let sampled = osc.sampled_component();
    let mut k: u64 = 0;
    while lanes.iter().any(Option::is_some) {
        let sys = osc.tangent_batch(omega, a);
        let t = k as f64 * span;
        let idle: [bool; LANES] = std::array::from_fn(|l| lanes[l].is_none());
        let out = rk4_batch(&sys, t, &mut z, h, steps, |l, s| idle[l] || osc.escaped(s));
        k += 1;
        for l in 0..LANES {
            let Some(lane) = lanes[l].as_mut() else {
                continue;
            };
            let local = k - lane.start;
            let done = if let Some(ts) = out.stopped_at[l] {
                // as in the full-length run, a lane that blew up (non-finite) counts as escaped
                Some(Outcome::Escaped(ts - lane.start as f64 * span))
            } else {
                let norm = (N..M).map(|i| z[i][l] * z[i][l]).sum::<f64>().sqrt();
                if !(norm.is_finite() && norm > 0.0) {
                    Some(Outcome::Undecided)
                } else {
                    if local > transient {
                        lane.sum_log += norm.ln();
                        lane.samples.push(z[sampled][l]);
                    }
                    for row in z.iter_mut().skip(N) {
                        row[l] /= norm;
                    }
                    let mut state = [0.0; N];
                    (0..N).for_each(|i| state[i] = z[i][l]);
                    let found = settled(lane, state, local, settling).and_then(|period| {
                        let orbit = periodic_orbit(osc, omega, a[l], state, period, h, steps);
                        if orbit.is_none() {
                            // not (yet) on a stable orbit: confirm anew before trying again
                            lane.candidate = None;
                            lane.failures += 1;
                        }
                        orbit
                    });
                    found
                        .map(|(lyapunov, period)| Outcome::Periodic {
                            lyapunov,
                            period,
                            settled_at: local as f64 * span,
                        })
                        .or_else(|| {
                            (local == periods).then(|| Outcome::Bounded {
                                lyapunov: lane.sum_log / ((periods - transient) as f64 * span),
                                k: zero_one_test(&lane.samples, ZERO_ONE_FREQUENCIES)
                                    .unwrap_or(f64::NAN),
                            })
                        })
                }
            };
            if let Some(outcome) = done {
                outcomes[lane.point] = outcome;
                lanes[l] = queue.next().map(|p| {
                    a[l] = amps[p];
                    start_lane(l, p, k, &mut z)
                });
            }
        }
    }
    Ok(outcomes)
}

/// Records the stroboscopic `state` of period `local` and returns the candidate period `k`
/// once the samples have repeated with period `k` to the tolerance for `max(confirmations, 2k)`
/// consecutive periods (see [`Settling`]). Differences are relative to each component's
/// largest size over the recorded samples, so small orbits are judged on their own scale.
fn settled<const N: usize>(
    lane: &mut Lane<N>,
    state: [f64; N],
    local: u64,
    s: &Settling,
) -> Option<u32> {
    let cap = s.max_period as usize + 1;
    if lane.strobe.len() == cap {
        lane.strobe.pop_front();
    }
    lane.strobe.push_back(state);
    if local < s.min_periods || lane.strobe.len() < cap {
        return None;
    }
    let mut scale = [f64::MIN_POSITIVE; N];
    for z in &lane.strobe {
        for i in 0..N {
            scale[i] = scale[i].max(z[i].abs());
        }
    }
    let newest = lane.strobe.len() - 1;
    let difference = |k: usize| {
        let old = &lane.strobe[newest - k];
        (0..N)
            .map(|i| (state[i] - old[i]).abs() / scale[i])
            .fold(0.0, f64::max)
    };
    let found = (1..=s.max_period).find(|&k| difference(k as usize) <= s.tolerance);
    lane.candidate = match (found, lane.candidate) {
        (Some(k), Some((c, held))) if k == c => Some((k, held + 1)),
        (found, _) => found.map(|k| (k, 1)),
    };
    match lane.candidate {
        Some((k, held)) if held >= s.confirmations.max(2 * k) << lane.failures.min(8) => Some(k),
        _ => None,
    }
}

/// Newton iterations of [`periodic_orbit`] at most.
const NEWTON_ITERATIONS: usize = 5;

/// How far (relative to the sample's size) the orbit Newton finds may lie from the sample for
/// the lane to count as settled on it: well inside the linear neighbourhood of a stable orbit,
/// and 4 times the default repetition tolerance.
const NEAR: f64 = 0.2;

/// Newton's stopping residual `|P(z) − z| ≤ RESIDUAL (1 + |z|)`: the Floquet exponent needs the
/// monodromy matrix on the orbit to a few digits, not the orbit to rounding.
const RESIDUAL: f64 = 1e-8;

/// Finds the periodic orbit of `period` forcing periods near the stroboscopic sample `state`
/// (at a whole number of forcing periods) by Newton's method on the period map `P`:
/// `(Φ − I) Δ = −(P(z) − z)` with the monodromy matrix `Φ` of `P` (from `N` tangent lanes),
/// until `|P(z) − z| ≤` [`RESIDUAL`]` (1 + |z|)`; a residual that does not shrink ends the
/// search. Returns the largest Floquet exponent `ln |μ_max(Φ)| / (k T)` and the orbit's least
/// period (a divisor of `period`: the samples of a period-1 orbit also repeat every 3 periods)
/// if the orbit lies within [`NEAR`] of `state` (relative to its size) and is stable
/// (`|μ_max| < 1`): then the lane has settled on it. `None` otherwise.
fn periodic_orbit<O, const N: usize, const M: usize>(
    osc: &O,
    omega: f64,
    a: f64,
    state: [f64; N],
    period: u32,
    h: f64,
    steps: u64,
) -> Option<(f64, u32)>
where
    O: Oscillator<N, M>,
{
    debug_assert!(N <= LANES, "one tangent lane per state component");
    let sys = osc.tangent_batch(omega, [a; LANES]);
    let span = steps as f64 * h;
    let size = |x: &[f64; N]| x.iter().fold(f64::MIN_POSITIVE, |m, v| m.max(v.abs()));
    let mut x = state;
    let mut last_residual = f64::INFINITY;
    for _ in 0..NEWTON_ITERATIONS {
        let mut z = [[0.0; LANES]; M];
        for i in 0..N {
            z[i] = [x[i]; LANES];
        }
        for j in 0..N {
            z[N + j][j] = 1.0;
        }
        // period by period, keeping the samples, to find the least period of a converged orbit
        let mut samples = Vec::with_capacity(period as usize);
        for j in 0..u64::from(period) {
            let out = rk4_batch(&sys, j as f64 * span, &mut z, h, steps, |_, s| {
                osc.escaped(s)
            });
            if out.stopped_at[..N].iter().any(Option::is_some) {
                return None;
            }
            samples.push(std::array::from_fn::<f64, N, _>(|i| z[i][0]));
        }
        let phi = DMatrix::from_fn(N, N, |i, j| z[N + i][j]);
        let residual: Vec<f64> = (0..N).map(|i| z[i][0] - x[i]).collect();
        let largest_residual = residual.iter().fold(0.0_f64, |m, r| m.max(r.abs()));
        let tolerance = RESIDUAL * (1.0 + size(&x));
        if largest_residual <= tolerance {
            let moved = (0..N).fold(0.0_f64, |m, i| m.max((x[i] - state[i]).abs()));
            let largest = phi
                .complex_eigenvalues()
                .iter()
                .map(|m| m.norm())
                .fold(0.0, f64::max);
            let least = (1..=period)
                .find(|&d| {
                    period.is_multiple_of(d)
                        && (0..N).all(|i| (samples[d as usize - 1][i] - x[i]).abs() <= tolerance)
                })
                .unwrap_or(period);
            let stable = largest.is_finite() && largest > 0.0 && largest < 1.0;
            return (moved <= NEAR * size(&state) && stable)
                .then(|| (largest.ln() / (f64::from(period) * span), least));
        }
        // Newton converges quadratically near an orbit: a residual that grows means there is none
        if largest_residual >= last_residual {
            return None;
        }
        last_residual = largest_residual;
        let jac = phi - DMatrix::<f64>::identity(N, N);
        let rhs = nalgebra::DVector::from_iterator(N, residual.iter().map(|r| -r));
        let delta = jac.lu().solve(&rhs)?;
        for i in 0..N {
            x[i] += delta[i];
        }
        if !x.iter().all(|v| v.is_finite()) {
            return None;
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::problems::ForcedLinear;

    /// Newton on the 3-period map of the linear oscillator finds its period-1 response: the
    /// least period is 1, and the Floquet exponent over 3 periods is still −c/2.
    #[test]
    fn least_period_of_a_multiple() {
        let osc = ForcedLinear {
            damping: 0.2,
            bound: 10.0,
        };
        let omega = 1.3;
        let (h, steps) = rk4_step(omega);
        // near the response x = R cos(ωt − φ) at t = 0, 5 % off
        let r = osc.response_amplitude(omega, 0.1);
        let phi = (0.2 * omega).atan2(1.0 - omega * omega);
        let near = [1.05 * r * phi.cos(), 0.95 * r * omega * phi.sin()];
        let (lyapunov, least) = periodic_orbit(&osc, omega, 0.1, near, 3, h, steps).unwrap();
        assert_eq!(least, 1);
        assert!((lyapunov + 0.1).abs() < 1e-6, "{lyapunov}");
        // an unstable "orbit" is not settled on: negative damping
        let growing = ForcedLinear {
            damping: -0.2,
            bound: 10.0,
        };
        assert!(periodic_orbit(&growing, omega, 0.1, near, 1, h, steps).is_none());
    }
}
