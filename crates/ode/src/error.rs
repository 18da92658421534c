//! The one error type of this crate.

/// Why an integration could not be carried out. Every variant carries the offending value.
///
/// Integration never panics on bad input or on a solution that blows up: it returns one of these.
#[non_exhaustive]
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum OdeError {
    /// A relative or absolute tolerance is negative or not finite, or both are zero for one
    /// component (the error test would then divide by zero).
    #[error(
        "invalid tolerance: {name}[{component}] = {value} (need finite values >= 0, not both zero)"
    )]
    InvalidTolerance {
        /// `"rtol"` or `"atol"`.
        name: &'static str,
        /// Index of the state component.
        component: usize,
        /// The value given.
        value: f64,
    },
    /// The start time, end time or initial state is not finite.
    #[error("non-finite initial value: {what} = {value}")]
    NonFiniteInitial {
        /// Which input (`"t0"`, `"t_end"`, `"y0[i]"`).
        what: String,
        /// The value given.
        value: f64,
    },
    /// A step size option (fixed step, initial step, maximum step) is not finite and positive.
    #[error("invalid step option: {name} = {value} (need a finite value > 0)")]
    InvalidStep {
        /// Name of the option.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// The spacing of the output grid is zero, not finite, or points away from `t_end`.
    #[error("invalid output grid spacing dt = {dt} for an integration from {t0} to {t_end}")]
    InvalidGrid {
        /// The spacing given.
        dt: f64,
        /// Start of the integration.
        t0: f64,
        /// End of the integration.
        t_end: f64,
    },
    /// A time of [`Output::At`](crate::Output::At) is not finite, lies outside `[t0, t_end]`, or
    /// does not follow the previous one in the direction of integration.
    #[error(
        "invalid output time times[{index}] = {value}: {reason} (integration from {t0} to {t_end})"
    )]
    InvalidOutputTime {
        /// Position in the slice.
        index: usize,
        /// The time given.
        value: f64,
        /// What is wrong with it.
        reason: &'static str,
        /// Start of the integration.
        t0: f64,
        /// End of the integration.
        t_end: f64,
    },
    /// Adaptive stepping was asked of a method without an embedded error estimate (RK4).
    #[error("method {method} has no error estimate: use StepControl::Fixed")]
    NoErrorEstimate {
        /// The method's name.
        method: &'static str,
    },
    /// The step size fell below the resolution of `t` (the solution is singular or blows up
    /// here, or the tolerance is too tight for `f64`).
    #[error("step size underflow at t = {t}: h = {h}")]
    StepUnderflow {
        /// Time at which the step could not be made.
        t: f64,
        /// The step size that was too small.
        h: f64,
    },
    /// The right-hand side returned a non-finite value, or a fixed step produced a non-finite
    /// state.
    #[error("non-finite state or derivative at t = {t}")]
    NonFiniteState {
        /// Time of the last finite state.
        t: f64,
    },
    /// More than `max_steps` steps (accepted plus rejected) were attempted.
    #[error("maximum number of steps ({max_steps}) reached at t = {t}")]
    MaxSteps {
        /// Time reached.
        t: f64,
        /// The limit.
        max_steps: u64,
    },
}
