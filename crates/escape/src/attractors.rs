//! Basins with every attractor: each initial state of a grid integrated on the stroboscopic
//! map (one forcing period at a time, batched RK4 in [`LANES`] lanes, lanes refilled as they
//! finish) until it escapes, repeats (a period-k orbit) or runs out of periods (an aperiodic
//! set: an invariant curve or a chaotic attractor, its last strobe points kept); then the end
//! states are grouped into attractors in the grid's order, so that the labels do not depend
//! on the thread count.
//!
//! The labels are ordered by a documented rule: the attractor with the largest basin first,
//! ties by the first grid cell that reached it.

use std::collections::VecDeque;

use roadchaos_ode::rk4_batch;
use roadchaos_parallel::{Progress, map_in_order};

use crate::attractor_lyapunov::characterise;
use crate::classify::rk4_step;
use crate::error::{check_run, positive};
use crate::stability::check_rk4_step;
use crate::strobe_sets::{distance, reach, set_distance, spacing, tail};
use crate::{ExperimentError, LANES, Oscillator};

/// How the stroboscopic map is followed and end states are grouped.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mapping {
    /// Forcing periods before repetitions are looked for.
    pub transient: u32,
    /// The most forcing periods a state is followed (then it is an aperiodic set's).
    pub max_periods: u32,
    /// Longest period of an orbit looked for, in forcing periods.
    pub max_period: u32,
    /// Consecutive periods a repetition must hold.
    pub confirmations: u32,
    /// Largest difference (max norm, state units) between strobe points `k` periods apart for
    /// a repetition; two orbits are one attractor where their points meet within 10× this.
    pub tolerance: f64,
    /// Strobe points kept of an aperiodic end state (and at most 4× as many of its attractor).
    pub record: u32,
    /// The RK4 step ([`rk4_step`](crate::rk4_step): the period over the fewest whole steps of at
    /// most 0.025) is divided by this (1 to 16): 2 to 16 for the runs of
    /// [`final_state_sensitive`](crate::final_state_sensitive).
    pub refine: u32,
}

impl Default for Mapping {
    /// Repetitions looked for from the first period, at most 2000 periods, periods up to 8
    /// confirmed for 8 periods to 1e-6; 200 points of an aperiodic set.
    fn default() -> Self {
        Self {
            transient: 0,
            max_periods: 2000,
            max_period: 8,
            confirmations: 8,
            tolerance: 1e-6,
            record: 200,
            refine: 1,
        }
    }
}

/// What an attractor is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AttractorKind {
    /// A periodic orbit of this many forcing periods.
    Periodic(u32),
    /// No repetition within [`Mapping::max_periods`]: an invariant curve or a chaotic set.
    Aperiodic,
}

/// One attractor: its kind and its strobe points (the orbit's `k` points, or a sample of the
/// set).
#[derive(Debug, Clone, PartialEq)]
pub struct Attractor<const N: usize> {
    /// What it is.
    pub kind: AttractorKind,
    /// Its points on the stroboscopic section `t = 0 (mod 2π/ω)`.
    pub points: Vec<[f64; N]>,
    /// How many grid cells reach it.
    pub cells: usize,
    /// Its largest Lyapunov exponent λ₁ (1/time), by the tangent equations along an orbit from
    /// its first point over [`EXPONENT_PERIODS`](crate::EXPONENT_PERIODS) periods (a periodic
    /// orbit's largest Floquet exponent; above [`CHAOTIC_LYAPUNOV`](crate::CHAOTIC_LYAPUNOV) a
    /// chaotic set); `None` where that orbit left the well.
    pub lyapunov: Option<f64>,
    /// For an aperiodic attractor whose λ₁ is below `CHAOTIC_LYAPUNOV` (an invariant curve):
    /// the rotation number of that orbit's strobe points, in turns per forcing period, in
    /// `[0, 1/2]` ([`rotation_number`](roadchaos_chaos::rotation_number)).
    pub rotation: Option<f64>,
}

/// Where one grid cell goes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Label {
    /// To the attractor of this index in [`AttractorBasin::attractors`].
    Attractor(u32),
    /// Out of the well, at this time.
    Escaped(f64),
}

/// The basins of every attractor on a grid of initial `(q, p)` (rows `q0`, columns `p0`).
#[derive(Debug, Clone, PartialEq)]
pub struct AttractorBasin<const N: usize> {
    /// The forcing frequency ω.
    pub omega: f64,
    /// The forcing amplitude a.
    pub a: f64,
    /// How the map was followed.
    pub mapping: Mapping,
    /// The well coordinates of the rows.
    pub q0: Vec<f64>,
    /// The rates of the columns.
    pub p0: Vec<f64>,
    /// Each cell's label, row by row.
    pub labels: Vec<Label>,
    /// The forcing periods each cell took to settle (to repeat, to escape, or the maximum).
    pub settled_after: Vec<u32>,
    /// Where the model's [`rest`](Oscillator::rest) state goes (mapped after the grid: an
    /// attractor that no cell reaches is listed with no cells).
    pub from_rest: Label,
    /// The forcing periods the rest state took to settle.
    pub from_rest_settled_after: u32,
    /// The attractors, largest basin first.
    pub attractors: Vec<Attractor<N>>,
}

impl<const N: usize> AttractorBasin<N> {
    /// Each label as a code: the attractor's index, or the number of attractors for escape.
    pub fn codes(&self) -> Vec<usize> {
        let escaped = self.attractors.len();
        self.labels
            .iter()
            .map(|l| match l {
                Label::Attractor(k) => *k as usize,
                Label::Escaped(_) => escaped,
            })
            .collect()
    }
}

/// A cell's end state before the grouping.
#[derive(Debug, Clone)]
pub(crate) enum End<const N: usize> {
    Escaped(f64),
    Orbit(Vec<[f64; N]>),
    Set(Vec<[f64; N]>),
}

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
    (omega, a): (f64, f64),
    q0: &[f64],
    p0: &[f64],
    mapping: &Mapping,
    progress: &Progress,
) -> Result<AttractorBasin<N>, ExperimentError>
where
    O: Oscillator<N, M>,
{
    let (h, steps) = map_step(osc, omega, a, mapping)?;
    let initial: Vec<[f64; N]> = q0
        .iter()
        .flat_map(|&q| p0.iter().map(move |&p| osc.basin_state(omega, a, q, p)))
        .chain(std::iter::once(osc.rest()))
        .collect();
    let ends = follow_all(osc, omega, a, &initial, (h, steps), mapping, progress)?;
    let mut basin = group((omega, a), (q0, p0), ends, mapping);
    let starts: Vec<([f64; N], bool)> = basin
        .attractors
        .iter()
        .map(|at| (at.points[0], at.kind == AttractorKind::Aperiodic))
        .collect();
    let found = characterise(osc, omega, a, &starts, (h, steps));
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

/// The end states grouped into attractors in the grid's order, the rest state's last (it adds
/// an attractor of no cells where no cell reaches its own): an orbit joins an attractor of the
/// same period whose points it meets (both ways) within 10× the tolerance; an aperiodic set
/// joins an aperiodic attractor whose sample holds the set's last 16 points within twice the
/// largest gap between the first set's own neighbouring points. Then the attractors are sorted
/// by basin size.
fn group<const N: usize>(
    (omega, a): (f64, f64),
    (q0, p0): (&[f64], &[f64]),
    mut ends: Vec<(End<N>, u32)>,
    mapping: &Mapping,
) -> AttractorBasin<N> {
    let (rest_end, rest_periods) = ends.pop().expect("the rest state is mapped last");
    let mut found: Vec<Found<N>> = Vec::new();
    // labels by the order of discovery, renumbered once the attractors are sorted
    let mut labels: Vec<Label> = Vec::with_capacity(ends.len());
    let mut settled_after = Vec::with_capacity(ends.len());
    let cells = ends.len();
    for (cell, (end, periods)) in ends.into_iter().enumerate() {
        settled_after.push(periods);
        let label = assign(&mut found, end, cell, mapping);
        if let Label::Attractor(i) = label {
            found[i as usize].0.cells += 1;
        }
        labels.push(label);
    }
    let mut from_rest = assign(&mut found, rest_end, cells, mapping);
    // largest basin first, ties by the first cell that reached it
    let mut order: Vec<usize> = (0..found.len()).collect();
    order.sort_by_key(|&i| (std::cmp::Reverse(found[i].0.cells), found[i].1));
    let mut rank = vec![0u32; found.len()];
    for (r, &i) in order.iter().enumerate() {
        rank[i] = r as u32;
    }
    for l in labels.iter_mut().chain(std::iter::once(&mut from_rest)) {
        if let Label::Attractor(i) = l {
            *i = rank[*i as usize];
        }
    }
    let mut attractors: Vec<Option<Attractor<N>>> = found.into_iter().map(|f| Some(f.0)).collect();
    let attractors = order
        .iter()
        .map(|&i| attractors[i].take().expect("each once"))
        .collect();
    AttractorBasin {
        omega,
        a,
        mapping: *mapping,
        q0: q0.to_vec(),
        p0: p0.to_vec(),
        labels,
        settled_after,
        from_rest,
        from_rest_settled_after: rest_periods,
        attractors,
    }
}

/// An attractor found, the cell that first reached it and, for a set, how near another set's
/// last points must come to its sample to join it.
type Found<const N: usize> = (Attractor<N>, usize, f64);

/// The label of one end state, first reached at `cell`: the attractor it joins, or a new one
/// (its gap for later sets beside it in `found`), or its escape.
fn assign<const N: usize>(
    found: &mut Vec<Found<N>>,
    end: End<N>,
    cell: usize,
    mapping: &Mapping,
) -> Label {
    let (kind, points) = match end {
        End::Escaped(t) => return Label::Escaped(t),
        End::Orbit(points) => (AttractorKind::Periodic(points.len() as u32), points),
        End::Set(points) => (AttractorKind::Aperiodic, points),
    };
    let hit = found.iter().position(|(at, _, gap)| {
        at.kind == kind
            && match kind {
                AttractorKind::Periodic(_) => {
                    set_distance(&points, &at.points) <= 10.0 * mapping.tolerance
                }
                // the set's last points against the attractor's sample
                AttractorKind::Aperiodic => reach(tail(&points), &at.points) <= *gap,
            }
    });
    let index = match hit {
        Some(i) => {
            if kind == AttractorKind::Aperiodic {
                let cap = 4 * mapping.record as usize;
                let at = &mut found[i].0;
                let room = cap.saturating_sub(at.points.len());
                at.points.extend(points.into_iter().take(room));
            }
            i
        }
        None => {
            let gap = match kind {
                AttractorKind::Periodic(_) => 0.0,
                AttractorKind::Aperiodic => 2.0 * spacing(&points) + 10.0 * mapping.tolerance,
            };
            found.push((
                Attractor {
                    kind,
                    points,
                    cells: 0,
                    lyapunov: None,
                    rotation: None,
                },
                cell,
                gap,
            ));
            found.len() - 1
        }
    };
    Label::Attractor(index as u32)
}
