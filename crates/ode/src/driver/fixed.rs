//! The fixed-step loop: `n = ⌈|t_end − t0| / h⌉` steps (the last one ends at `t_end` exactly),
//! step times `t0 + k h` computed from the start, not accumulated.

use super::checks::{all_finite, fixed_step_count};
use super::run::{Run, Step, Stop, accept_step};
use super::solution::Stats;
use crate::{Method, Observer, OdeError, Options, System};

/// Steps `state = (t, y, f)` from `t0` to `t_end` in steps of `h`; a terminal event's stop, if
/// one fired.
pub(super) fn integrate<M, S, G, O, const N: usize>(
    method: &mut M,
    sys: &S,
    opts: &Options<N>,
    h: f64,
    (t0, t_end): (f64, f64),
    run: &mut Run<'_, G, O, N>,
    stats: &mut Stats,
    state: (&mut f64, &mut [f64; N], &mut [f64; N]),
) -> Result<Option<Stop<N>>, OdeError>
where
    M: Method<N>,
    S: System<N>,
    G: Fn(f64, &[f64; N]) -> f64,
    O: Observer<N> + ?Sized,
{
    let (t, y, f) = state;
    let dir = if t_end >= t0 { 1.0 } else { -1.0 };
    let n = fixed_step_count((t_end - t0).abs(), h);
    if n > opts.max_steps {
        return Err(OdeError::MaxSteps {
            t: t0,
            max_steps: opts.max_steps,
        });
    }
    let mut y_new = [0.0; N];
    for k in 0..n {
        let t_new = if k + 1 == n {
            t_end
        } else {
            t0 + dir * (k + 1) as f64 * h
        };
        let hk = t_new - *t;
        method.attempt(sys, *t, y, f, hk, &opts.rtol, &opts.atol, &mut y_new);
        stats.rhs_evals += M::ATTEMPT_EVALS;
        if !all_finite(&y_new) {
            return Err(OdeError::NonFiniteState { t: *t });
        }
        let step = Step {
            h: hk,
            t_new,
            y_new: &y_new,
        };
        if let Some(stop) = accept_step(method, sys, run, stats, (&mut *t, &mut *y, &mut *f), step)?
        {
            return Ok(Some(stop));
        }
    }
    Ok(None)
}
