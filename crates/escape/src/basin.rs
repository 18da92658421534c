//! Safe basins: escape times of many initial states at one forcing, and the basin on a grid of
//! the well coordinate and its rate with its integrity measures.

use roadchaos_chaos::{Integrity, integrity};
use roadchaos_ode::{Jacobian, rk4_batch};

use crate::error::{check_run, unless_cancelled};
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
    let sys = osc.batch(omega, [a; LANES]);
    let steps = (horizon / h).round() as u64;
    let chunks: Vec<&[[f64; N]]> = initial.chunks(LANES).collect();
    progress.add_total(initial.len() as u64);
    let out = map_in_order(&chunks, |chunk| {
        if progress.is_cancelled() {
            return Vec::new();
        }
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
    unless_cancelled(progress, out.into_iter().flatten().collect())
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

/// `|R(z)|` of the classical RK4, `R(z) = 1 + z + z²/2 + z³/6 + z⁴/24`: the growth per step of
/// `y' = λ y` with `z = h λ`.
fn rk4_growth(z: nalgebra::Complex<f64>) -> f64 {
    let r = 1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0)));
    r.norm()
}

/// The largest RK4 step that is linearly stable for every eigenvalue `λ` of the Jacobian at
/// rest (`|R(h λ)| ≤ 1`), by bisection; `f64::INFINITY` if every eigenvalue is 0.
fn rk4_step_limit(eigenvalues: &[nalgebra::Complex<f64>]) -> f64 {
    let stable = |h: f64| {
        eigenvalues
            .iter()
            .all(|&l| rk4_growth(l * h) <= 1.0 + 1e-12)
    };
    let largest = eigenvalues.iter().map(|l| l.norm()).fold(0.0, f64::max);
    if largest == 0.0 {
        return f64::INFINITY;
    }
    // |z| ≤ 2.5 is stable wherever the eigenvalue is not in the right half-plane (the stability
    // region contains that half-disc), and no z with |z| > 2.83 on the left is
    let (mut lo, mut hi) = (0.0, 3.0 / largest);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if stable(mid) { lo = mid } else { hi = mid }
    }
    lo
}

/// Refuses an RK4 step beyond the linear stability limit of the oscillator at rest (where a
/// basin's safe states live): such a step makes every trajectory blow up, which would read as
/// every state escaping. A well with an unstable equilibrium at rest (eigenvalues in the right
/// half-plane) is not checked: no step is stable there, and a small one is still accurate.
fn check_rk4_step<O, const N: usize, const M: usize>(
    osc: &O,
    omega: f64,
    a: f64,
    h: f64,
) -> Result<(), ExperimentError>
where
    O: Oscillator<N, M>,
{
    let mut jac = [[0.0; N]; N];
    osc.single(omega, a).jacobian(0.0, &osc.rest(), &mut jac);
    let j = nalgebra::DMatrix::<f64>::from_fn(N, N, |r, c| jac[r][c]);
    let eigenvalues: Vec<_> = j.complex_eigenvalues().iter().copied().collect();
    if eigenvalues
        .iter()
        .any(|l| l.re > 1e-12 || !l.re.is_finite())
    {
        return Ok(());
    }
    let limit = rk4_step_limit(&eigenvalues);
    if h > limit {
        return Err(ExperimentError::UnstableStep { step: h, limit });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Complex;

    /// The RK4 limits of the textbook: 2.785 on the negative real axis, 2√2 on the imaginary.
    #[test]
    fn rk4_limits_are_the_textbook_ones() {
        let real = rk4_step_limit(&[Complex::new(-1.0, 0.0)]);
        assert!((real - 2.785293563).abs() < 1e-6, "{real}");
        let imag = rk4_step_limit(&[Complex::new(0.0, 1.0), Complex::new(0.0, -1.0)]);
        assert!((imag - 8f64.sqrt()).abs() < 1e-6, "{imag}");
        // the stiffest eigenvalue decides
        let both = rk4_step_limit(&[Complex::new(0.0, 1.0), Complex::new(-100.0, 0.0)]);
        assert!((both - 0.02785293563).abs() < 1e-8, "{both}");
    }
}
