//! One trajectory from an initial state, sampled on a time grid, stopped by the escape event.

use roadchaos_ode::{
    Direction, Dop853, Dopri5, Event, Integrator, Method, Options, Output, Rk4, Termination,
};

use crate::error::{at_most_steps, finite, positive};
use crate::stability::check_rk4_step;
use crate::{ExperimentError, Oscillator, Progress};

/// The integration method of [`simulate`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Solver {
    /// Dormand-Prince 8(5,3), adaptive, with relative and absolute tolerances.
    Dop853 {
        /// Relative tolerance.
        rtol: f64,
        /// Absolute tolerance.
        atol: f64,
    },
    /// Dormand-Prince 5(4), adaptive.
    Dopri5 {
        /// Relative tolerance.
        rtol: f64,
        /// Absolute tolerance.
        atol: f64,
    },
    /// Classical RK4 with a fixed step.
    Rk4 {
        /// The step.
        step: f64,
    },
}

/// The loosest tolerance an adaptive solver accepts: looser ones give trajectories that are
/// not the oscillator's (a spurious escape), relative and absolute alike.
pub const MAX_TOLERANCE: f64 = 1e-2;
/// The tightest relative tolerance: below it the steps are lost in rounding.
pub const MIN_RTOL: f64 = 1e-14;

/// `value` as a tolerance in `[min, MAX_TOLERANCE]`.
fn tolerance(name: &'static str, value: f64, min: f64) -> Result<f64, ExperimentError> {
    positive(name, value)?;
    if (min..=MAX_TOLERANCE).contains(&value) {
        Ok(value)
    } else {
        Err(ExperimentError::DoesNotFit {
            name,
            value,
            why: "a tolerance must lie in [1e-14, 1e-2] (relative) or (0, 1e-2] (absolute)",
        })
    }
}

impl Solver {
    /// The integration options it stands for (tolerances, or the fixed step), checked.
    pub(crate) fn options<const N: usize>(self) -> Result<Options<N>, ExperimentError> {
        Ok(match self {
            Solver::Dop853 { rtol, atol } | Solver::Dopri5 { rtol, atol } => Options::default()
                .rtol(tolerance("rtol", rtol, MIN_RTOL)?)
                .atol(tolerance("atol", atol, f64::MIN_POSITIVE)?),
            Solver::Rk4 { step } => Options::default().fixed_step(positive("step", step)?),
        })
    }

    /// The method's name, as the solvers call themselves (`DOP853`, `DOPRI5`, `RK4`).
    pub fn name(&self) -> &'static str {
        match self {
            Solver::Dop853 { .. } => "DOP853",
            Solver::Dopri5 { .. } => "DOPRI5",
            Solver::Rk4 { .. } => "RK4",
        }
    }
}

/// Which part of a run is recorded: from time 0, the first `discard` time units are left out,
/// then the state is sampled every `dt` (on the grid `k dt`, from the dense output) up to
/// `discard + record`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sampling {
    /// Transient left out (time units).
    pub discard: f64,
    /// Length recorded after it.
    pub record: f64,
    /// Sampling step.
    pub dt: f64,
}

/// A sampled run: the states on the grid inside the window, and whether and when it escaped.
#[derive(Debug, Clone, PartialEq)]
pub struct Simulation<const N: usize> {
    /// `(t, state)` on the sampling grid inside the window, up to the escape if there was one.
    pub samples: Vec<(f64, [f64; N])>,
    /// Escape time (the event located on the dense output), if the run escaped.
    pub escaped_at: Option<f64>,
    /// Accepted steps.
    pub steps: u64,
}

/// Integrates the oscillator at forcing `(omega, a)` from `initial` at time 0 with `solver` and
/// the escape event ([`Oscillator::escape_margin`] rising through 0, terminal), recording the
/// samples of `sampling`.
///
/// ```
/// use roadchaos_escape::{Sampling, Solver, simulate};
/// use roadchaos_escape::problems::ForcedLinear;
/// let osc = ForcedLinear { damping: 0.2, bound: 10.0 };
/// let run = simulate(&osc, 1.0, 0.1, [0.0, 0.0], &Sampling { discard: 10.0, record: 5.0, dt: 0.5 },
///     Solver::Dop853 { rtol: 1e-10, atol: 1e-12 }).unwrap();
/// assert_eq!(run.samples.len(), 11);
/// assert!(run.escaped_at.is_none());
/// ```
pub fn simulate<O, const N: usize, const M: usize>(
    osc: &O,
    omega: f64,
    a: f64,
    initial: [f64; N],
    sampling: &Sampling,
    solver: Solver,
) -> Result<Simulation<N>, ExperimentError>
where
    O: Oscillator<N, M>,
{
    simulate_cancellable(osc, omega, a, initial, sampling, solver, &Progress::new())
}

/// [`simulate`], stopped by [`Progress::cancel`] (from another thread: Ctrl-C) within a step
/// with [`ExperimentError::Cancelled`]; the same trajectory otherwise, bit for bit (the cancel
/// is a second terminal event whose function is −1 until then, which moves no step).
pub fn simulate_cancellable<O, const N: usize, const M: usize>(
    osc: &O,
    omega: f64,
    a: f64,
    initial: [f64; N],
    sampling: &Sampling,
    solver: Solver,
    progress: &Progress,
) -> Result<Simulation<N>, ExperimentError>
where
    O: Oscillator<N, M>,
{
    positive("omega", omega)?;
    finite("a", a)?;
    for v in initial {
        finite("initial state", v)?;
    }
    if !(sampling.discard.is_finite() && sampling.discard >= 0.0) {
        return Err(ExperimentError::DoesNotFit {
            name: "discard",
            value: sampling.discard,
            why: "the transient left out must be finite and >= 0",
        });
    }
    if !(sampling.record.is_finite() && sampling.record >= 0.0) {
        return Err(ExperimentError::DoesNotFit {
            name: "record",
            value: sampling.record,
            why: "the time recorded must be finite and >= 0",
        });
    }
    positive(
        "run length (discard + record)",
        sampling.discard + sampling.record,
    )?;
    positive("dt", sampling.dt)?;
    if sampling.dt > sampling.discard + sampling.record {
        return Err(ExperimentError::DoesNotFit {
            name: "dt",
            value: sampling.dt,
            why: "the sampling step must not exceed the run",
        });
    }
    let options = solver.options()?;
    if let Solver::Rk4 { step } = solver {
        check_rk4_step(osc, omega, a, step)?;
        at_most_steps(
            "(discard + record) / step",
            (sampling.discard + sampling.record) / step,
        )?;
    }
    // a cancel before the start has no crossing to fire on
    if progress.is_cancelled() {
        return Err(ExperimentError::Cancelled);
    }
    let at = (omega, a, initial);
    match solver {
        Solver::Dop853 { .. } => run(osc, at, sampling, Dop853::new(), options, progress),
        Solver::Dopri5 { .. } => run(osc, at, sampling, Dopri5::new(), options, progress),
        Solver::Rk4 { .. } => run(osc, at, sampling, Rk4::new(), options, progress),
    }
}

fn run<O, S, const N: usize, const M: usize>(
    osc: &O,
    (omega, a, initial): (f64, f64, [f64; N]),
    sampling: &Sampling,
    method: S,
    options: Options<N>,
    progress: &Progress,
) -> Result<Simulation<N>, ExperimentError>
where
    O: Oscillator<N, M>,
    S: Method<N>,
{
    let single = osc.single(omega, a);
    // one closure type for both events (no dynamic dispatch per step): the escape margin, and
    // the cancel, −1 until a cancel and +1 after it
    let event = |escape: bool| {
        move |_t: f64, s: &[f64; N]| {
            if escape {
                osc.escape_margin(s)
            } else if progress.is_cancelled() {
                1.0
            } else {
                -1.0
            }
        }
    };
    let events = [
        Event::terminal(event(true), Direction::Rising),
        Event::terminal(event(false), Direction::Rising),
    ];
    let mut samples = Vec::new();
    let discard = sampling.discard;
    let sol = Integrator::new(method, options).solve_with_events(
        &single,
        0.0,
        initial,
        sampling.discard + sampling.record,
        Output::Grid { dt: sampling.dt },
        &events,
        &mut |t: f64, s: &[f64; N]| {
            if t >= discard {
                samples.push((t, *s));
            }
        },
    )?;
    if sol.termination == (Termination::Event { index: 1 }) {
        return Err(ExperimentError::Cancelled);
    }
    Ok(Simulation {
        samples,
        escaped_at: matches!(sol.termination, Termination::Event { index: 0 }).then_some(sol.t),
        steps: sol.stats.accepted,
    })
}
