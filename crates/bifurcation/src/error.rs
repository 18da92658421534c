//! The one error type of this crate.

use roadchaos_ode::OdeError;

/// Why a computation could not be carried out. Every variant names the offending value; a
/// continuation that stops early says where.
#[non_exhaustive]
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BifurcationError {
    /// The run was stopped by [`Progress::cancel`](roadchaos_parallel::Progress::cancel) (from
    /// another thread: Ctrl-C in an interactive session) before it finished.
    #[error("cancelled before the run finished")]
    Cancelled,
    /// An argument out of its range.
    #[error("{name} = {value}: {why}")]
    BadArgument {
        /// The argument.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What it must satisfy.
        why: &'static str,
    },
    /// Newton's method did not converge.
    #[error(
        "Newton's method did not converge at parameter {lambda} after {iterations} iterations (residual {residual:e})"
    )]
    NoConvergence {
        /// The parameter.
        lambda: f64,
        /// Iterations done.
        iterations: usize,
        /// The last residual's norm.
        residual: f64,
    },
    /// A singular linear system (a Jacobian without an inverse, a tangent that cannot be found).
    #[error("singular {what} at parameter {lambda}")]
    Singular {
        /// Which system.
        what: &'static str,
        /// The parameter.
        lambda: f64,
    },
    /// The continuation step fell below its minimum: the branch so far ends at `last_lambda`.
    #[error(
        "continuation stopped: the step fell below {ds_min:e} after {points} points; last good point at parameter {last_lambda}"
    )]
    StepUnderflow {
        /// The minimum step.
        ds_min: f64,
        /// Points computed.
        points: usize,
        /// The parameter of the last good point.
        last_lambda: f64,
        /// The branch up to the last good point.
        branch: Box<crate::Branch>,
    },
    /// The orbit integration failed.
    #[error(transparent)]
    Ode(#[from] OdeError),
}

pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64, BifurcationError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(BifurcationError::BadArgument {
            name,
            value,
            why: "must be finite and > 0",
        })
    }
}
