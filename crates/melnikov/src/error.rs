//! The one error type of this crate.

use roadchaos_model::ModelError;
use roadchaos_ode::OdeError;

/// Why a Melnikov computation could not be carried out. Variants carry the offending values.
#[non_exhaustive]
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MelnikovError {
    /// The quartic potential has saddles only for `A3 < 0`.
    #[error("A3 = {a3} >= 0: no saddles, no heteroclinic orbit")]
    NoSaddle {
        /// The value given.
        a3: f64,
    },
    /// The forcing frequency must be positive.
    #[error("omega = {omega} must be > 0")]
    NonPositiveOmega {
        /// The value given.
        omega: f64,
    },
    /// An input is NaN or infinite.
    #[error("{name} is not finite: {value}")]
    NonFinite {
        /// Which input.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A parameter that must be positive is not.
    #[error("{name} must be > 0, got {value}")]
    NonPositive {
        /// Which input.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// Newton's method for the periodic orbit did not converge.
    #[error(
        "Newton iteration for the periodic orbit did not converge: residual {residual} after {iterations} iterations"
    )]
    NewtonFailed {
        /// Iterations made.
        iterations: usize,
        /// Last residual norm.
        residual: f64,
    },
    /// The periodic orbit is not hyperbolic (no real eigenvalues off the unit circle).
    #[error("the periodic orbit is not a saddle: monodromy eigenvalues {eigenvalues:?}")]
    NotHyperbolic {
        /// The monodromy matrix's eigenvalues (real parts, or NaN for a complex pair).
        eigenvalues: [f64; 2],
    },
    /// A manifold did not reach the section where the splitting is measured.
    #[error("the {manifold} manifold does not cross the section y = 0 within {periods} periods")]
    NoCrossing {
        /// `"stable"` or `"unstable"`.
        manifold: &'static str,
        /// How many forcing periods were tried.
        periods: usize,
    },
    /// The quadrature did not reach its tolerance.
    #[error(
        "quadrature did not converge: error estimate {estimate} after {intervals} subintervals"
    )]
    Quadrature {
        /// Final error estimate.
        estimate: f64,
        /// Subintervals used.
        intervals: usize,
    },
    /// The potential has no minimum near the given bottom.
    #[error(
        "the potential has no minimum near {near} (Newton's method on V' does not settle on a point where V'' > 0)"
    )]
    NoWell {
        /// Where it was looked for.
        near: f64,
    },
    /// The potential has no maximum on either side of the well.
    #[error("the potential has no barrier beside its well at {bottom}: no saddle, no separatrix")]
    NoBarrier {
        /// The well's bottom.
        bottom: f64,
    },
    /// The orbit at the barrier's energy does not come back: the potential stays below it on
    /// the well's other side.
    #[error("the orbit from the saddle {saddle} does not return to it: no homoclinic orbit")]
    Unbounded {
        /// The saddle.
        saddle: f64,
    },
    /// An integration failed.
    #[error(transparent)]
    Ode(#[from] OdeError),
    /// The model parameters were refused.
    #[error(transparent)]
    Model(#[from] ModelError),
}

pub(crate) fn finite(name: &'static str, value: f64) -> Result<f64, MelnikovError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(MelnikovError::NonFinite { name, value })
    }
}

pub(crate) fn check_omega(omega: f64) -> Result<f64, MelnikovError> {
    finite("omega", omega)?;
    if omega > 0.0 {
        Ok(omega)
    } else {
        Err(MelnikovError::NonPositiveOmega { omega })
    }
}

pub(crate) fn check_a3(a3: f64) -> Result<f64, MelnikovError> {
    finite("A3", a3)?;
    if a3 < 0.0 {
        Ok(a3)
    } else {
        Err(MelnikovError::NoSaddle { a3 })
    }
}
