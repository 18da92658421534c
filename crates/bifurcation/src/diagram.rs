//! Brute-force stroboscopic bifurcation diagrams: the companion of continuation, showing what
//! a trajectory actually does.
//!
//! For each parameter value in turn, the state left by the previous value is integrated for a
//! transient and then sampled once per forcing period (the stroboscopic, or Poincaré, section
//! at phase 0). The sweep runs up the parameter values and, separately, down them, so that
//! coexisting attractors and their hysteresis show: at a fold the two sweeps jump at different
//! values. An escaped state (by the caller's rule, or an integration that fails within a period
//! because the state blew up) restarts the next value from the initial state.

use roadchaos_parallel::Progress;

use roadchaos_ode::{Discard, Integrator, Options, Output, Rk4};

use crate::{BifurcationError, Family};

/// The sampling of a diagram.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DiagramSettings {
    /// Forcing periods integrated before sampling, at each parameter value.
    pub transient_periods: usize,
    /// Points sampled (one per forcing period) at each parameter value.
    pub strobe_points: usize,
    /// RK4 steps per forcing period (a whole number, so that samples fall on the section).
    pub steps_per_period: usize,
}

impl Default for DiagramSettings {
    fn default() -> Self {
        Self {
            transient_periods: 200,
            strobe_points: 100,
            steps_per_period: 256,
        }
    }
}

/// One sweep: the parameter values in the order visited and, for each, the section points
/// (`None` where the state escaped).
#[derive(Debug, Clone, PartialEq)]
pub struct Sweep<const N: usize> {
    /// The parameter values, in the order of the sweep.
    pub lambda: Vec<f64>,
    /// The section points at each value, or `None` if the state escaped there.
    pub strobe: Vec<Option<Vec<[f64; N]>>>,
}

/// A diagram: the sweep up the parameter values and the sweep down them.
#[derive(Debug, Clone, PartialEq)]
pub struct Diagram<const N: usize> {
    /// Up the values (in the order given).
    pub up: Sweep<N>,
    /// Down the values (in reverse order).
    pub down: Sweep<N>,
}

fn sweep<F: Family<N>, const N: usize>(
    family: &F,
    lambdas: &[f64],
    initial: [f64; N],
    s: &DiagramSettings,
    escaped: &(dyn Fn(&[f64; N]) -> bool + Sync),
    progress: &Progress,
) -> Result<Sweep<N>, BifurcationError> {
    let mut y = initial;
    let mut strobe = Vec::with_capacity(lambdas.len());
    for &lambda in lambdas {
        if progress.is_cancelled() {
            return Err(BifurcationError::Cancelled);
        }
        let period = family
            .forcing_period(lambda)
            .ok_or(BifurcationError::BadArgument {
                name: "lambda",
                value: lambda,
                why: "a stroboscopic diagram needs a periodically forced family",
            })?;
        crate::error::positive("forcing period", period)?;
        let sys = family.system(lambda);
        let mut integrator = Integrator::new(
            Rk4::new(),
            Options::default().fixed_step(period / s.steps_per_period as f64),
        );
        let mut points = Vec::with_capacity(s.strobe_points);
        let mut out = false;
        for k in 0..s.transient_periods + s.strobe_points {
            let t0 = k as f64 * period;
            // an orbit that escapes may blow up within the period (a softening spring does, in
            // finite time): a failed period counts as an escape
            let end = integrator.solve(&sys, t0, y, t0 + period, Output::None, &mut Discard);
            let Ok(end) = end else {
                out = true;
                break;
            };
            y = end.y;
            if escaped(&y) || y.iter().any(|v| !v.is_finite()) {
                out = true;
                break;
            }
            if k >= s.transient_periods {
                points.push(y);
            }
        }
        progress.advance(1);
        if out {
            strobe.push(None);
            y = initial;
        } else {
            strobe.push(Some(points));
        }
    }
    Ok(Sweep {
        lambda: lambdas.to_vec(),
        strobe,
    })
}

/// The most RK4 steps per forcing period of a diagram (one period is one call of the
/// integrator, whose own limit is ten million steps).
pub const MAX_STEPS_PER_PERIOD: usize = 1_000_000;

/// The most RK4 steps the run at one parameter value may take (transient and strobe periods
/// times the steps per period): about an hour of one core.
pub const MAX_VALUE_STEPS: f64 = 1e10;

/// Bytes a [`Diagram`] of `values` parameter values with `strobe_points` section points of `N`
/// components holds (both sweeps): an estimate for refusing a run before it starts.
pub fn diagram_memory<const N: usize>(values: usize, strobe_points: usize) -> u64 {
    let points = (values as u64).saturating_mul(strobe_points as u64);
    points
        .saturating_mul(2 * 8 * N as u64)
        .saturating_add((values as u64).saturating_mul(2 * 40))
}

fn check_settings(settings: &DiagramSettings, lambdas: &[f64]) -> Result<(), BifurcationError> {
    if settings.steps_per_period == 0 || settings.strobe_points == 0 {
        return Err(BifurcationError::BadArgument {
            name: "steps_per_period",
            value: settings.steps_per_period as f64,
            why: "a diagram needs steps and strobe points",
        });
    }
    if settings.steps_per_period > MAX_STEPS_PER_PERIOD {
        return Err(BifurcationError::BadArgument {
            name: "steps_per_period",
            value: settings.steps_per_period as f64,
            why: "at most 1000000 RK4 steps per forcing period",
        });
    }
    let periods = settings.transient_periods as f64 + settings.strobe_points as f64;
    if periods * settings.steps_per_period as f64 > MAX_VALUE_STEPS {
        return Err(BifurcationError::BadArgument {
            name: "transient_periods + strobe_points",
            value: periods,
            why: "the run at one value would take more than 1e10 RK4 steps",
        });
    }
    if let Some(&bad) = lambdas.iter().find(|l| !l.is_finite()) {
        return Err(BifurcationError::BadArgument {
            name: "lambda",
            value: bad,
            why: "parameter values must be finite",
        });
    }
    Ok(())
}

/// The attractor followed over `lambdas` in the order given: each value started from the state
/// the previous one left (its last section point), from `initial` at the first value and after
/// an escape. One sweep of [`stroboscopic`].
pub fn follow<F: Family<N>, const N: usize>(
    family: &F,
    lambdas: &[f64],
    initial: [f64; N],
    settings: &DiagramSettings,
    escaped: &(dyn Fn(&[f64; N]) -> bool + Sync),
) -> Result<Sweep<N>, BifurcationError> {
    check_settings(settings, lambdas)?;
    sweep(
        family,
        lambdas,
        initial,
        settings,
        escaped,
        &Progress::new(),
    )
}

/// Where an attractor followed up the parameter is lost ([`attractor_lost`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Loss<const N: usize> {
    /// The last value at which the followed state stayed bounded.
    pub last_bounded: f64,
    /// The first value above it at which it escaped (within the bisection's tolerance).
    pub first_lost: f64,
    /// Every trial in the order run, with its section points (`None` where it escaped): a slow
    /// sweep up the parameter whose steps shrink towards the loss.
    pub trials: Sweep<N>,
}

/// Where the attractor followed up the parameter is lost: the bisection between `lo`, where
/// `state` lies on the attractor (a section point there), and `hi`, where the state from it
/// escapes, down to an interval of `tolerance`. Each trial value starts from the last section
/// point of the highest value found bounded so far (from `state` until one is), as a sweep that
/// slows down towards the loss would; an escaped trial leaves the state as it was. Bounded means
/// the state stays so for the settings' transient and strobe periods: near a crisis, where
/// long-lived transients decide, the answer depends on that time and on the path (and need not
/// be monotone: the bisection finds one crossing). Refuses an `hi` at which the state stays
/// bounded (no loss bracketed).
pub fn attractor_lost<F: Family<N>, const N: usize>(
    family: &F,
    lo: f64,
    state: [f64; N],
    hi: f64,
    tolerance: f64,
    settings: &DiagramSettings,
    escaped: &(dyn Fn(&[f64; N]) -> bool + Sync),
) -> Result<Loss<N>, BifurcationError> {
    check_settings(settings, &[lo, hi])?;
    crate::error::positive("tolerance", tolerance)?;
    let progress = Progress::new();
    let mut trials = Sweep {
        lambda: Vec::new(),
        strobe: Vec::new(),
    };
    let mut trial = |lambda: f64, y: [f64; N]| -> Result<Option<[f64; N]>, BifurcationError> {
        let s = sweep(family, &[lambda], y, settings, escaped, &progress)?;
        let points = s.strobe.into_iter().next().flatten();
        let last = points.as_ref().and_then(|p| p.last().copied());
        trials.lambda.push(lambda);
        trials.strobe.push(points);
        Ok(last)
    };
    if trial(hi, state)?.is_some() {
        return Err(BifurcationError::BadArgument {
            name: "hi",
            value: hi,
            why: "the state from lo's attractor stays bounded there: no loss bracketed",
        });
    }
    let (mut lo, mut hi, mut state) = (lo, hi, state);
    while (hi - lo).abs() > tolerance {
        let mid = 0.5 * (lo + hi);
        match trial(mid, state)? {
            Some(y) => {
                lo = mid;
                state = y;
            }
            None => hi = mid,
        }
    }
    Ok(Loss {
        last_bounded: lo,
        first_lost: hi,
        trials,
    })
}

/// The stroboscopic diagram of `family` over `lambdas`, from `initial`, up and down (on two
/// threads with the `rayon` feature; the same result either way). `escaped` says when a state
/// has left for good.
///
/// `progress` counts parameter values, each one finished by either sweep (the total is
/// `2 · lambdas.len()`, set before the first); [`Progress::cancel`] stops both sweeps before
/// their next value with [`BifurcationError::Cancelled`].
pub fn stroboscopic<F: Family<N>, const N: usize>(
    family: &F,
    lambdas: &[f64],
    initial: [f64; N],
    settings: &DiagramSettings,
    escaped: &(dyn Fn(&[f64; N]) -> bool + Sync),
    progress: &Progress,
) -> Result<Diagram<N>, BifurcationError> {
    check_settings(settings, lambdas)?;
    progress.add_total(2 * lambdas.len() as u64);
    let reversed: Vec<f64> = lambdas.iter().rev().copied().collect();
    let run_up = || sweep(family, lambdas, initial, settings, escaped, progress);
    let run_down = || sweep(family, &reversed, initial, settings, escaped, progress);
    #[cfg(feature = "rayon")]
    let (up, down) = rayon::join(run_up, run_down);
    #[cfg(not(feature = "rayon"))]
    let (up, down) = (run_up(), run_down());
    Ok(Diagram {
        up: up?,
        down: down?,
    })
}
