//! Safe basins: escape times of many initial states at one forcing, and the basin on a grid of
//! the well coordinate and its rate with its integrity measures.

use roadchaos_chaos::{Integrity, integrity};
use roadchaos_ode::rk4_batch;

use crate::error::check_run;
use crate::stability::check_rk4_step;
use crate::{ExperimentError, LANES, Oscillator};
use roadchaos_parallel::{Progress, map_in_order};

/// Bytes a [`Basin`] of `points` grid points of `N`-component states holds: the states, the
/// escape times and the well flags (an estimate for refusing a run before it starts).
pub fn basin_memory<const N: usize>(points: usize) -> u64 {
    (points as u64).saturating_mul(8 * N as u64 + 16 + 2)
}

/// Escape times of the initial states `initial` at forcing `(omega, a)`, by the batched RK4 (step
/// `h`, [`LANES`] states per batch, batches spread over the cores with the `rayon` feature) up
/// to `horizon`: `Some(t)` when the state escaped ([`Oscillator::escaped`], checked after every
/// step, so `t` is resolved to one step), `None` when it was still in the well. A batch ends as
/// soon as all its lanes have escaped.
///
/// `progress` counts states, each batch's as it finishes (the total is `initial.len()`);
/// [`Progress::cancel`] stops the run before the next batch with
/// [`ExperimentError::Cancelled`].
pub fn escape_times<O, const N: usize, const M: usize>(
    osc: &O,
    omega: f64,
    a: f64,
    initial: &[[f64; N]],
    h: f64,
    horizon: f64,
    progress: &Progress,
) -> Result<Vec<Option<f64>>, ExperimentError>
where
    O: Oscillator<N, M>,
{
    check_run(omega, a, h, horizon)?;
    check_rk4_step(osc, omega, a, h)?;
    let steps = (horizon / h).round() as u64;
    let chunks: Vec<&[[f64; N]]> = initial.chunks(LANES).collect();
    progress.add_total(initial.len() as u64);
    let out = map_in_order(&chunks, |chunk| {
        if progress.is_cancelled() {
            return Vec::new();
        }
        // a batch per chunk: a batch with state of its own (a model file's registers) is
        // then never shared between threads
        let sys = osc.batch(omega, [a; LANES]);
        let mut y = [[0.0; LANES]; N];
        for (l, s) in chunk.iter().enumerate() {
            for i in 0..N {
                y[i][l] = s[i];
            }
        }
        let o = rk4_batch(&sys, 0.0, &mut y, h, steps, |_, s| osc.escaped(s));
        progress.advance(chunk.len() as u64);
        o.stopped_at[..chunk.len()].to_vec()
    });
    progress.unless_cancelled(
        out.into_iter().flatten().collect(),
        ExperimentError::Cancelled,
    )
}

/// A safe basin on a grid of initial well coordinates `q0` (rows) and rates `p0` (columns).
#[derive(Debug, Clone)]
pub struct Basin<const N: usize> {
    /// The `q0` values (grid rows).
    pub q0: Vec<f64>,
    /// The `p0` values (grid columns).
    pub p0: Vec<f64>,
    /// The initial state of point `i * p0.len() + j` ([`Oscillator::basin_state`]).
    pub initial: Vec<[f64; N]>,
    /// Escape time of each point, `None` if still in the well at the horizon.
    pub escape: Vec<Option<f64>>,
    /// Whether each point starts inside the unforced well ([`Oscillator::in_well`]).
    pub in_well: Vec<bool>,
    /// Integrity of the safe set (in the well and not escaped), around the origin.
    pub forced: Integrity,
    /// Integrity of the unforced well on the same grid, the reference for normalising.
    pub unforced: Integrity,
}

impl<const N: usize> Basin<N> {
    /// Global integrity measure: safe points over points of the well.
    pub fn gim(&self) -> f64 {
        let safe = self
            .escape
            .iter()
            .zip(&self.in_well)
            .filter(|(t, inn)| **inn && t.is_none())
            .count();
        safe as f64 / self.well_points().max(1) as f64
    }
    /// Local integrity measure: the largest safe disc around the origin over the unforced one.
    pub fn lim(&self) -> f64 {
        self.forced.local_radius / self.unforced.local_radius
    }
    /// Integrity factor: the largest safe disc anywhere over the unforced one.
    pub fn integrity_factor(&self) -> f64 {
        self.forced.factor_radius / self.unforced.factor_radius
    }
    /// Points of the grid inside the unforced well.
    pub fn well_points(&self) -> usize {
        self.in_well.iter().filter(|&&b| b).count()
    }
    /// Points that escaped before the horizon.
    pub fn escaped_points(&self) -> usize {
        self.escape.iter().flatten().count()
    }
}

/// The safe basin at forcing `(omega, a)` on the grid `q0 × p0`: each point's initial state from
/// [`Oscillator::basin_state`], integrated with the batched RK4 (step `h`) up to `horizon`
/// ([`escape_times`]); the safe set is the points of the unforced well that have not escaped,
/// and its integrity (global, local, factor; Soliman & Thompson) is measured against the
/// unforced well on the same grid.
///
/// `progress` counts grid points, each batch's as it finishes (the total is
/// `q0.len() * p0.len()`); [`Progress::cancel`] stops the run with
/// [`ExperimentError::Cancelled`].
pub fn basin<O, const N: usize, const M: usize>(
    osc: &O,
    omega: f64,
    a: f64,
    q0: &[f64],
    p0: &[f64],
    h: f64,
    horizon: f64,
    progress: &Progress,
) -> Result<Basin<N>, ExperimentError>
where
    O: Oscillator<N, M>,
{
    check_run(omega, a, h, horizon)?;
    check_rk4_step(osc, omega, a, h)?;
    if h > horizon {
        return Err(ExperimentError::DoesNotFit {
            name: "step",
            value: h,
            why: "the step must not exceed the horizon",
        });
    }
    let initial: Vec<[f64; N]> = q0
        .iter()
        .flat_map(|&q| p0.iter().map(move |&p| osc.basin_state(omega, a, q, p)))
        .collect();
    let in_well: Vec<bool> = q0
        .iter()
        .flat_map(|&q| p0.iter().map(move |&p| osc.in_well(q, p)))
        .collect();
    if !in_well.iter().any(|&b| b) {
        return Err(ExperimentError::NoWellPoint {
            points: in_well.len(),
        });
    }
    let escape = escape_times(osc, omega, a, &initial, h, horizon, progress)?;
    let safe: Vec<bool> = escape
        .iter()
        .zip(&in_well)
        .map(|(t, inn)| *inn && t.is_none())
        .collect();
    Ok(Basin {
        forced: integrity(q0, p0, &safe, (0.0, 0.0))?,
        unforced: integrity(q0, p0, &in_well, (0.0, 0.0))?,
        q0: q0.to_vec(),
        p0: p0.to_vec(),
        initial,
        escape,
        in_well,
    })
}
