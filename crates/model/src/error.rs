//! The one error type of this crate.

/// Why a parameter set was refused. Every variant carries the offending value.
#[non_exhaustive]
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// A parameter is NaN or infinite.
    #[error("parameter {name} is not finite: {value}")]
    NonFinite {
        /// The parameter's name as in the paper (`m1`, `c1`, `a3`, `omega`, …).
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A parameter that must be positive (a mass, the linear stiffness α1, A1, M) is not.
    #[error("parameter {name} must be > 0, got {value}")]
    NonPositive {
        /// The parameter's name.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A damping coefficient or linear stiffness that must not be negative is.
    #[error("parameter {name} must be >= 0, got {value}")]
    Negative {
        /// The parameter's name.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// The potential has no saddles (no escape barrier) unless the cubic stiffness A3 is negative.
    #[error("A3 = {a3} >= 0: the potential V(y) = y²/2 + A3 y⁴/4 has no saddle")]
    NoSaddle {
        /// The value given.
        a3: f64,
    },
    /// An escape bound must lie beyond the saddle (factor > 1).
    #[error("escape bound factor {factor} must be > 1 (beyond the saddle)")]
    EscapeBound {
        /// The value given.
        factor: f64,
    },
}

pub(crate) fn finite(name: &'static str, value: f64) -> Result<f64, ModelError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ModelError::NonFinite { name, value })
    }
}

pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64, ModelError> {
    finite(name, value)?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(ModelError::NonPositive { name, value })
    }
}

pub(crate) fn non_negative(name: &'static str, value: f64) -> Result<f64, ModelError> {
    finite(name, value)?;
    if value >= 0.0 {
        Ok(value)
    } else {
        Err(ModelError::Negative { name, value })
    }
}
