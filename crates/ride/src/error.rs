//! Why a signal or a setting was refused.

/// A bad signal or setting, named with its value.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum RideError {
    /// A sampling rate, duration or frequency that must be positive and finite is not.
    #[error("{name} must be positive and finite, got {value}")]
    NotPositive {
        /// What it is.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A sample that is NaN or infinite.
    #[error("sample {index} is not finite: {value}")]
    NonFinite {
        /// Its index.
        index: usize,
        /// Its value.
        value: f64,
    },
    /// Fewer samples than the computation needs.
    #[error("{len} samples: {what} needs at least {min}")]
    TooShort {
        /// The samples given.
        len: usize,
        /// The least it needs.
        min: usize,
        /// What needs them.
        what: &'static str,
    },
    /// The sampling rate cannot represent the weighting's band (its 100 Hz band limit must lie
    /// below the Nyquist frequency).
    #[error(
        "sampling rate {fs} Hz: the W_k weighting's band limit {limit} Hz needs a rate above {min} Hz"
    )]
    RateTooLow {
        /// The rate given, Hz.
        fs: f64,
        /// The band limit, Hz.
        limit: f64,
        /// The lowest rate accepted, Hz.
        min: f64,
    },
}

pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64, RideError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(RideError::NotPositive { name, value })
    }
}

pub(crate) fn finite_samples(x: &[f64]) -> Result<(), RideError> {
    match x.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(RideError::NonFinite {
            index,
            value: x[index],
        }),
        None => Ok(()),
    }
}
