//! Basins with every attractor: each initial state of a grid integrated on the stroboscopic
//! map (one forcing period at a time, batched RK4 in [`LANES`] lanes, lanes refilled as they
//! finish) until it escapes, repeats (a period-k orbit) or runs out of periods (an aperiodic
//! set: an invariant curve or a chaotic attractor, its last strobe points kept); then the end
//! states are grouped into attractors row by row and the rows merged in order
//! (the grouping module), so that the labels depend neither on the thread count nor
//! on a split of the grid into tiles of rows ([`attractor_rows`], [`assemble_basin`]).
//!
//! The labels are ordered by a documented rule: the attractor with the largest basin first,
//! ties by the first grid cell that reached it.

use std::collections::VecDeque;

use roadchaos_ode::rk4_batch;
use roadchaos_parallel::{Progress, map_in_order};

use crate::attractor_lyapunov::characterise;
use crate::attractor_types::{AttractorBasin, AttractorKind, End, Label, Mapping};
use crate::classify::rk4_step;
use crate::error::{check_run, positive};
use crate::grouping::{BasinRow, group_row, merge_rows};
use crate::stability::check_rk4_step;
use crate::strobe_sets::distance;
use crate::{ExperimentError, LANES, Oscillator};

/// The basins of every attractor at forcing `(omega, a)` on the grid `q0 × p0` (each cell
/// started at [`Oscillator::basin_state`]) and where the rest state goes, the map followed as
/// [`Mapping`] says.
///
/// `progress` counts cells (the rest state one more); [`Progress::cancel`] stops the run with
/// [`ExperimentError::Cancelled`].
pub fn attractor_basin<O, const N: usize, const M: usize>(
    osc: &O,
    omega: f64,
    a: f64,
    q0: &[f64],
    p0: &[f64],
    mapping: &Mapping,
    progress: &Progress,
) -> Result<AttractorBasin<N>, ExperimentError>
where
    O: Oscillator<N, M>,
{
    progress.add_total((q0.len() * p0.len() + 1) as u64);
    mapped_basin(osc, (omega, a), q0, p0, mapping, progress)
}

/// [`attractor_basin`] with its cells already counted in `progress`'s total.
pub(crate) fn mapped_basin<O, const N: usize, const M: usize>(
    osc: &O,
    forcing: (f64, f64),
    q0: &[f64],
    p0: &[f64],
    mapping: &Mapping,
    progress: &Progress,
) -> Result<AttractorBasin<N>, ExperimentError>
where
    O: Oscillator<N, M>,
{
    let step = map_step(osc, forcing.0, forcing.1, mapping)?;
    let rows = mapped_rows(osc, forcing, (q0, p0), step, mapping, progress)?;
    assembled(osc, forcing, (q0, p0), rows, step, mapping, progress)
}

/// The rows `q0` of a grid (columns `p0`) mapped as [`attractor_basin`] maps them, each row's
/// cells grouped into the row's own attractors ([`BasinRow`]): a tile of a grid, to be
/// merged with the other rows by [`assemble_basin`], which gives exactly what
/// [`attractor_basin`] gives for the whole grid.
///
/// `progress` counts cells; [`Progress::cancel`] stops the run with
/// [`ExperimentError::Cancelled`].
pub fn attractor_rows<O, const N: usize, const M: usize>(
    osc: &O,
    omega: f64,
    a: f64,
    q0: &[f64],
    p0: &[f64],
    mapping: &Mapping,
    progress: &Progress,
) -> Result<Vec<BasinRow<N>>, ExperimentError>
where
    O: Oscillator<N, M>,
{
    let step = map_step(osc, omega, a, mapping)?;
    progress.add_total((q0.len() * p0.len()) as u64);
    mapped_rows(osc, (omega, a), (q0, p0), step, mapping, progress)
}

/// The basins of the grid `q0 × p0` from all its rows (each `p0.len()` cells, in the order of
/// `q0`) as [`attractor_rows`] gave them at the same forcing and `mapping`: the rows'
/// attractors merged, the rest state mapped, each attractor's λ₁ and rotation number found.
///
/// `progress` counts the rest state; rows of another grid are refused
/// ([`ExperimentError::DoesNotFit`]).
pub fn assemble_basin<O, const N: usize, const M: usize>(
    osc: &O,
    omega: f64,
    a: f64,
    (q0, p0): (&[f64], &[f64]),
    rows: Vec<BasinRow<N>>,
    mapping: &Mapping,
    progress: &Progress,
) -> Result<AttractorBasin<N>, ExperimentError>
where
    O: Oscillator<N, M>,
{
    let fits = rows.len() == q0.len()
        && rows.iter().all(|r| {
            r.labels.len() == p0.len()
                && r.settled_after.len() == p0.len()
                && r.labels.iter().all(|l| match l {
                    Label::Attractor(k) => (*k as usize) < r.attractors.len(),
                    Label::Escaped(t) => t.is_finite(),
                })
                && r.attractors.iter().all(|at| {
                    (1..=at.points.len()).contains(&at.first_points) && at.first_cell < p0.len()
                })
        });
    if !fits {
        return Err(ExperimentError::DoesNotFit {
            name: "rows",
            value: rows.len() as f64,
            why: "one row of p0.len() labels per q0, each label an attractor of its row",
        });
    }
    let step = map_step(osc, omega, a, mapping)?;
    progress.add_total(1);
    assembled(osc, (omega, a), (q0, p0), rows, step, mapping, progress)
}

/// The rows of the grid mapped by the map's RK4 `step` ([`map_step`]) and grouped, their
/// cells already counted in `progress`'s total.
fn mapped_rows<O, const N: usize, const M: usize>(
    osc: &O,
    (omega, a): (f64, f64),
    (q0, p0): (&[f64], &[f64]),
    step: (f64, u64),
    mapping: &Mapping,
    progress: &Progress,
) -> Result<Vec<BasinRow<N>>, ExperimentError>
where
    O: Oscillator<N, M>,
{
    let initial: Vec<[f64; N]> = q0
        .iter()
        .flat_map(|&q| p0.iter().map(move |&p| osc.basin_state(omega, a, q, p)))
        .collect();
    let mut ends = follow_all(osc, omega, a, &initial, step, mapping, progress)?.into_iter();
    Ok(q0
        .iter()
        .map(|_| group_row(ends.by_ref().take(p0.len()).collect(), mapping))
        .collect())
}

/// The grouped rows merged, the rest state mapped by the map's RK4 `step` (its total counted)
/// and the attractors characterised.
pub(crate) fn assembled<O, const N: usize, const M: usize>(
    osc: &O,
    (omega, a): (f64, f64),
    (q0, p0): (&[f64], &[f64]),
    rows: Vec<BasinRow<N>>,
    step: (f64, u64),
    mapping: &Mapping,
    progress: &Progress,
) -> Result<AttractorBasin<N>, ExperimentError>
where
    O: Oscillator<N, M>,
{
    let rest = follow_all(osc, omega, a, &[osc.rest()], step, mapping, progress)?
        .pop()
        .expect("one state, one end");
    let mut basin = merge_rows((omega, a), (q0, p0), rows, rest, mapping);
    let starts: Vec<([f64; N], bool)> = basin
        .attractors
        .iter()
        .map(|at| (at.points[0], at.kind == AttractorKind::Aperiodic))
        .collect();
    let found = characterise(osc, omega, a, &starts, step);
    for (at, (lyapunov, rotation)) in basin.attractors.iter_mut().zip(found) {
        (at.lyapunov, at.rotation) = (lyapunov, rotation);
    }
    Ok(basin)
}

/// The map's RK4 step and steps per forcing period, once the forcing and `mapping` are checked.
pub(crate) fn map_step<O, const N: usize, const M: usize>(
    osc: &O,
    omega: f64,
    a: f64,
    mapping: &Mapping,
) -> Result<(f64, u64), ExperimentError>
where
    O: Oscillator<N, M>,
{
    if mapping.refine == 0 || mapping.refine > 16 {
        return Err(ExperimentError::DoesNotFit {
            name: "refine",
            value: f64::from(mapping.refine),
            why: "the step is divided by 1 to 16",
        });
    }
    let (h, steps) = rk4_step(omega);
    let (h, steps) = (
        h / f64::from(mapping.refine),
        steps * u64::from(mapping.refine),
    );
    check_run(omega, a, h, std::f64::consts::TAU / omega)?;
    check_rk4_step(osc, omega, a, h)?;
    positive("tolerance", mapping.tolerance)?;
    if mapping.max_period == 0
        || mapping.max_period > 64
        || mapping.record == 0
        || mapping.record > 10_000
        || mapping.max_periods <= mapping.transient
    {
        return Err(ExperimentError::DoesNotFit {
            name: "mapping",
            value: f64::from(mapping.max_periods),
            why: "orbits of 1 to 64 periods are looked for after the transient and before the maximum, with 1 to 10000 points of a set recorded",
        });
    }
    Ok((h, steps))
}

/// The end states of the states `initial` in their order, chunks of lanes on every thread;
/// `progress` advances by each state (its total is the caller's to add).
pub(crate) fn follow_all<O, const N: usize, const M: usize>(
    osc: &O,
    omega: f64,
    a: f64,
    initial: &[[f64; N]],
    (h, steps): (f64, u64),
    mapping: &Mapping,
    progress: &Progress,
) -> Result<Vec<(End<N>, u32)>, ExperimentError>
where
    O: Oscillator<N, M>,
{
    let chunks: Vec<&[[f64; N]]> = initial.chunks(8 * LANES).collect();
    let ends = map_in_order(&chunks, |chunk| {
        if progress.is_cancelled() {
            return Vec::new();
        }
        let out = follow(osc, omega, a, chunk, h, steps, mapping);
        progress.advance(chunk.len() as u64);
        out
    });
    progress.unless_cancelled(
        ends.into_iter().flatten().collect(),
        ExperimentError::Cancelled,
    )
}

/// One lane's cell and its last strobe points.
struct Lane<const N: usize> {
    cell: usize,
    periods: u32,
    strobe: VecDeque<[f64; N]>,
    held: Vec<u32>,
}

/// The end states of the cells `initial`, by lanes refilled from their queue.
fn follow<O, const N: usize, const M: usize>(
    osc: &O,
    omega: f64,
    a: f64,
    initial: &[[f64; N]],
    h: f64,
    steps: u64,
    mapping: &Mapping,
) -> Vec<(End<N>, u32)>
where
    O: Oscillator<N, M>,
{
    let sys = osc.batch(omega, [a; LANES]);
    let period = std::f64::consts::TAU / omega;
    let keep = (mapping.record as usize).max(mapping.max_period as usize + 1);
    let mut ends: Vec<Option<(End<N>, u32)>> = vec![None; initial.len()];
    let mut y = [[0.0; LANES]; N];
    let mut lanes: [Option<Lane<N>>; LANES] = std::array::from_fn(|_| None);
    let mut next = 0;
    loop {
        for (l, lane) in lanes.iter_mut().enumerate() {
            if lane.is_none() && next < initial.len() {
                for i in 0..N {
                    y[i][l] = initial[next][i];
                }
                *lane = Some(Lane {
                    cell: next,
                    periods: 0,
                    strobe: VecDeque::with_capacity(keep + 1),
                    held: vec![0; mapping.max_period as usize + 1],
                });
                next += 1;
            }
        }
        if lanes.iter().all(Option::is_none) {
            break;
        }
        // one period of the map from t = 0: the forcing is periodic, the map the same each time
        let o = rk4_batch(&sys, 0.0, &mut y, h, steps, |_, s| osc.escaped(s));
        for (l, slot) in lanes.iter_mut().enumerate() {
            let Some(lane) = slot else { continue };
            lane.periods += 1;
            if let Some(t) = o.stopped_at[l] {
                let time = f64::from(lane.periods - 1) * period + t;
                ends[lane.cell] = Some((End::Escaped(time), lane.periods));
                *slot = None;
                continue;
            }
            let s: [f64; N] = std::array::from_fn(|i| y[i][l]);
            if let Some(end) = step_lane(lane, s, mapping, keep) {
                ends[lane.cell] = Some((end, lane.periods));
                *slot = None;
            }
        }
    }
    ends.into_iter()
        .map(|e| e.expect("every cell ends"))
        .collect()
}

/// A lane's new strobe point `s`: its end state once it repeats or runs out of periods.
fn step_lane<const N: usize>(
    lane: &mut Lane<N>,
    s: [f64; N],
    mapping: &Mapping,
    keep: usize,
) -> Option<End<N>> {
    lane.strobe.push_back(s);
    if lane.strobe.len() > keep {
        lane.strobe.pop_front();
    }
    if lane.periods > mapping.transient {
        let n = lane.strobe.len();
        for k in 1..=mapping.max_period as usize {
            if n <= k {
                break;
            }
            let d = distance(&lane.strobe[n - 1], &lane.strobe[n - 1 - k]);
            lane.held[k] = if d <= mapping.tolerance {
                lane.held[k] + 1
            } else {
                0
            };
            if repeats(lane.held[k], k, mapping) {
                let points: Vec<[f64; N]> = lane.strobe.range(n - k..).copied().collect();
                if !converging_focus(&points, mapping.tolerance) {
                    return Some(End::Orbit(minimal_period(points, mapping.tolerance)));
                }
            }
        }
    }
    if lane.periods >= mapping.max_periods {
        let n = lane.strobe.len();
        // a repetition held but put off as a focus's: the orbit it repeats after all
        let confirmed =
            (1..=mapping.max_period as usize).find(|&k| n > k && repeats(lane.held[k], k, mapping));
        if let Some(k) = confirmed {
            let points: Vec<[f64; N]> = lane.strobe.range(n - k..).copied().collect();
            return Some(End::Orbit(minimal_period(points, mapping.tolerance)));
        }
        let r = (mapping.record as usize).min(n);
        return Some(End::Set(lane.strobe.range(n - r..).copied().collect()));
    }
    None
}

/// Whether a repetition every `k` periods has held for `held` periods in a row: long enough to
/// be an orbit's (`max(confirmations, 2k)`).
fn repeats(held: u32, k: usize, mapping: &Mapping) -> bool {
    held >= mapping.confirmations.max(2 * k as u32)
}

/// How far apart, in tolerances, the points of a genuine period-`k` orbit lie at least for
/// some shift by a divisor of `k`.
const SEPARATION: f64 = 1000.0;

/// Whether the `k` points of a repetition every `k` periods are a focus still being approached
/// (a fixed point or an orbit of a divisor `d` of `k` circled at a rotation number near `j/k`:
/// every `k`-th point repeats to the tolerance before each `d`-th does) rather than a
/// period-`k` orbit: for some `d`, the points `d` apart lie within [`SEPARATION`] tolerances.
fn converging_focus<const N: usize>(points: &[[f64; N]], tolerance: f64) -> bool {
    let k = points.len();
    (1..k).filter(|d| k.is_multiple_of(*d)).any(|d| {
        (0..k).all(|i| distance(&points[i], &points[(i + d) % k]) <= SEPARATION * tolerance)
    })
}

/// The orbit's points cut to its least period: a repetition of `k` found first may be one of
/// a divisor of `k` (a focus approached by half turns repeats every second period before every
/// period).
fn minimal_period<const N: usize>(points: Vec<[f64; N]>, tolerance: f64) -> Vec<[f64; N]> {
    let k = points.len();
    for d in (1..k).filter(|d| k.is_multiple_of(*d)) {
        if (0..k).all(|i| distance(&points[i], &points[(i + d) % k]) <= tolerance) {
            return points[k - d..].to_vec();
        }
    }
    points
}
