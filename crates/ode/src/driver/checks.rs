//! The checks of an integration's arguments before any work, and of states during it.

use crate::{OdeError, Options, Output, StepControl};

pub(super) fn validate<const N: usize>(
    opts: &Options<N>,
    t0: f64,
    y0: &[f64; N],
    t_end: f64,
    output: Output<'_>,
    adaptive_capable: bool,
    name: &'static str,
) -> Result<(), OdeError> {
    let bad = |what: String, value: f64| Err(OdeError::NonFiniteInitial { what, value });
    if !t0.is_finite() {
        return bad("t0".into(), t0);
    }
    if !t_end.is_finite() {
        return bad("t_end".into(), t_end);
    }
    for (i, &v) in y0.iter().enumerate() {
        if !v.is_finite() {
            return bad(format!("y0[{i}]"), v);
        }
    }
    let positive = |name: &'static str, v: f64| {
        if v.is_finite() && v > 0.0 {
            Ok(())
        } else {
            Err(OdeError::InvalidStep { name, value: v })
        }
    };
    match opts.step_control {
        StepControl::Fixed(h) => positive("fixed step", h)?,
        StepControl::Adaptive => {
            if !adaptive_capable {
                return Err(OdeError::NoErrorEstimate { method: name });
            }
            for i in 0..N {
                let (r, a) = (opts.rtol[i], opts.atol[i]);
                for (tol_name, v) in [("rtol", r), ("atol", a)] {
                    if !v.is_finite() || v < 0.0 {
                        return Err(OdeError::InvalidTolerance {
                            name: tol_name,
                            component: i,
                            value: v,
                        });
                    }
                }
                if r <= 0.0 && a <= 0.0 {
                    return Err(OdeError::InvalidTolerance {
                        name: "atol",
                        component: i,
                        value: a,
                    });
                }
            }
            if let Some(h) = opts.h_initial {
                positive("h_initial", h)?;
            }
            if let Some(h) = opts.h_max {
                positive("h_max", h)?;
            }
        }
    }
    if let Output::Grid { dt } = output
        && (!dt.is_finite() || dt == 0.0 || dt * (t_end - t0) < 0.0)
    {
        return Err(OdeError::InvalidGrid { dt, t0, t_end });
    }
    if let Output::At(times) = output {
        validate_times(times, t0, t_end)?;
    }
    Ok(())
}

/// The times of [`Output::At`]: finite, in `[t0, t_end]`, strictly monotone towards `t_end`.
fn validate_times(times: &[f64], t0: f64, t_end: f64) -> Result<(), OdeError> {
    let dir = if t_end >= t0 { 1.0 } else { -1.0 };
    let mut previous = None;
    for (index, &value) in times.iter().enumerate() {
        let reason = if !value.is_finite() {
            Some("not finite")
        } else if (value - t0) * dir < 0.0 || (value - t_end) * dir > 0.0 {
            Some("outside the interval of integration")
        } else if previous.is_some_and(|p: f64| (value - p) * dir <= 0.0) {
            Some("not strictly after the previous time in the direction of integration")
        } else {
            None
        };
        if let Some(reason) = reason {
            return Err(OdeError::InvalidOutputTime {
                index,
                value,
                reason,
                t0,
                t_end,
            });
        }
        previous = Some(value);
    }
    Ok(())
}

/// Number of fixed steps of size `h` covering `span`: `span / h` rounded when it is a whole
/// number to within `1e-9`, else rounded up (the last step is then shorter).
pub(super) fn fixed_step_count(span: f64, h: f64) -> u64 {
    let n = span / h;
    let rounded = n.round();
    let n = if (n - rounded).abs() <= 1e-9 * rounded.max(1.0) {
        rounded
    } else {
        n.ceil()
    };
    (n as u64).max(1)
}

pub(super) fn all_finite<const N: usize>(y: &[f64; N]) -> bool {
    y.iter().all(|v| v.is_finite())
}
