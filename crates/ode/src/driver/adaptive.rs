//! The adaptive loop: an embedded error estimate per step, Hairer's PI step-size controller
//! (`expo1`, `beta`, `facold`, the factors' bounds and the safety factor of the method's
//! [`Controller`](crate::method::Controller)), rejected steps retried smaller, a trial state
//! that overflows retried ten times smaller.

use super::checks::all_finite;
use super::initial_step::hinit;
use super::run::{Run, Step, Stop, accept_step};
use super::solution::Stats;
use crate::{Method, Observer, OdeError, Options, System};

/// Steps `state = (t, y, f)` from `t0` to `t_end` under the error control of `opts`; a terminal
/// event's stop, if one fired.
pub(super) fn integrate<M, S, G, O, const N: usize>(
    method: &mut M,
    sys: &S,
    opts: &Options<N>,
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
    let ctl = method.controller();
    let h_max = opts.h_max.unwrap_or((t_end - t0).abs());
    let mut h = match opts.h_initial {
        Some(h0) => dir * h0.min(h_max),
        None => {
            stats.rhs_evals += 1;
            dir * hinit(sys, t0, y, f, dir, h_max, M::ORDER, opts)
        }
    };
    let (facc1, facc2) = (1.0 / ctl.fac_min, 1.0 / ctl.fac_max);
    // ln of Hairer's `facold` (the previous accepted error, at least 1e-4): the PI factor
    // err^expo1 / facold^beta is then one exp of a difference of logs, not two powf calls.
    let ln_facold_min = 1e-4f64.ln();
    let mut ln_facold = ln_facold_min;
    let mut reject = false;
    let mut steps: u64 = 0;
    let mut y_new = [0.0; N];
    loop {
        if steps >= opts.max_steps {
            return Err(OdeError::MaxSteps {
                t: *t,
                max_steps: opts.max_steps,
            });
        }
        let mut last = false;
        if (*t + 1.01 * h - t_end) * dir >= 0.0 {
            h = t_end - *t;
            last = true;
        }
        if 0.1 * h.abs() <= t.abs() * f64::EPSILON || h == 0.0 {
            return Err(OdeError::StepUnderflow { t: *t, h });
        }
        let err = method.attempt(sys, *t, y, f, h, &opts.rtol, &opts.atol, &mut y_new);
        stats.rhs_evals += M::ATTEMPT_EVALS;
        steps += 1;
        if !err.is_finite() || !all_finite(&y_new) {
            // A trial state that overflowed: shrink hard and retry.
            stats.rejected += 1;
            reject = true;
            h *= 0.1;
            continue;
        }
        let ln_err = err.ln();
        if err > 1.0 {
            h /= facc1.min((ctl.expo1 * ln_err).exp() / ctl.safety);
            reject = true;
            stats.rejected += 1;
            continue;
        }
        let fac =
            ((ctl.expo1 * ln_err - ctl.beta * ln_facold).exp() / ctl.safety).clamp(facc2, facc1);
        let mut h_new = h / fac;
        ln_facold = ln_err.max(ln_facold_min);
        let step = Step {
            h,
            t_new: if last { t_end } else { *t + h },
            y_new: &y_new,
        };
        if let Some(stop) = accept_step(method, sys, run, stats, (&mut *t, &mut *y, &mut *f), step)?
        {
            return Ok(Some(stop));
        }
        if last {
            return Ok(None);
        }
        if h_new.abs() > h_max {
            h_new = dir * h_max;
        }
        if reject {
            h_new = dir * h_new.abs().min(h.abs());
        }
        reject = false;
        h = h_new;
    }
}
