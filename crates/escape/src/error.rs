//! The one error type of this crate.

use roadchaos_chaos::ChaosError;
use roadchaos_ode::OdeError;

/// Why an experiment could not be carried out. Every variant names the offending value.
#[non_exhaustive]
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ExperimentError {
    /// The run was stopped by [`Progress::cancel`](crate::Progress::cancel) (from another
    /// thread: Ctrl-C in an interactive session) before it finished.
    #[error("cancelled before the run finished")]
    Cancelled,
    /// A trajectory would take more steps than [`MAX_RUN_STEPS`].
    #[error("{what}: {steps:e} RK4 steps per trajectory, more than {max:e}")]
    TooManySteps {
        /// The arguments that set the count.
        what: &'static str,
        /// The steps one trajectory would take.
        steps: f64,
        /// The most allowed.
        max: f64,
    },
    /// A number that must be finite and positive (a frequency, a step, a horizon) is not.
    #[error("{name} must be finite and > 0, got {value}")]
    NonPositive {
        /// The argument's name (`omega`, `step`, `time`, …).
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A number that must be finite is not.
    #[error("{name} must be finite, got {value}")]
    NonFinite {
        /// The argument's name.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A grid axis has no points, or a logarithmic axis touches or crosses zero.
    #[error("{why} (from {from}, to {to}, count {count})")]
    BadAxis {
        /// What is wrong.
        why: &'static str,
        /// First value.
        from: f64,
        /// Last value.
        to: f64,
        /// Number of points.
        count: usize,
    },
    /// An axis written otherwise than `from:to:count`.
    #[error("expected from:to:count (two numbers and a whole count), got {text:?}")]
    AxisSyntax {
        /// The text given.
        text: String,
    },
    /// A sampling window or a step that does not fit the run.
    #[error("{name} = {value} does not fit: {why}")]
    DoesNotFit {
        /// The argument's name.
        name: &'static str,
        /// The value given.
        value: f64,
        /// What it must satisfy.
        why: &'static str,
    },
    /// A fixed RK4 step beyond the method's linear stability limit for the oscillator at rest.
    #[error(
        "step {step} is beyond the RK4 stability limit {limit:.6} of this oscillator at rest (every orbit would blow up and read as escaping); use a step below it"
    )]
    UnstableStep {
        /// The step given.
        step: f64,
        /// The largest stable step.
        limit: f64,
    },
    /// No point of a basin grid lies inside the unforced potential well.
    #[error("no point of the {points}-point grid lies inside the potential well")]
    NoWellPoint {
        /// Points on the grid.
        points: usize,
    },
    /// The integration failed.
    #[error(transparent)]
    Ode(#[from] OdeError),
    /// A chaos indicator could not be computed.
    #[error(transparent)]
    Chaos(#[from] ChaosError),
}

pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64, ExperimentError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(ExperimentError::NonPositive { name, value })
    }
}

pub(crate) fn finite(name: &'static str, value: f64) -> Result<f64, ExperimentError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ExperimentError::NonFinite { name, value })
    }
}

/// The arguments of a row classification: `omega` and `time` finite and > 0, every amplitude
/// finite.
pub(crate) fn check_row(omega: f64, amps: &[f64], time: f64) -> Result<(), ExperimentError> {
    positive("omega", omega)?;
    positive("time", time)?;
    for &a in amps {
        finite("a", a)?;
    }
    Ok(())
}

/// The most RK4 steps one trajectory of an experiment may take (a sweep's point, a basin's
/// state): about an hour of one core. A run asked for more is refused before it starts.
pub const MAX_RUN_STEPS: f64 = 1e10;

pub(crate) fn at_most_steps(what: &'static str, steps: f64) -> Result<(), ExperimentError> {
    if steps.is_finite() && steps <= MAX_RUN_STEPS {
        Ok(())
    } else {
        Err(ExperimentError::TooManySteps {
            what,
            steps,
            max: MAX_RUN_STEPS,
        })
    }
}

/// The arguments of a fixed-step run at one forcing: `omega`, `step`, `horizon` finite and > 0,
/// `a` finite.
pub(crate) fn check_run(omega: f64, a: f64, h: f64, horizon: f64) -> Result<(), ExperimentError> {
    positive("omega", omega)?;
    finite("a", a)?;
    positive("step", h)?;
    positive("horizon", horizon)?;
    at_most_steps("horizon / step", horizon / h)
}
