//! The one error type of this crate.

/// Why a drive was refused or failed. Every variant carries the offending value.
#[non_exhaustive]
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DriveError {
    /// The run was stopped by [`Progress::cancel`](roadchaos_escape::Progress::cancel) (from
    /// another thread: Ctrl-C in an interactive session) before it finished.
    #[error("cancelled before the run finished")]
    Cancelled,
    /// A setting that must be positive and finite (a speed, a scale, a rate, a tolerance) is
    /// not.
    #[error("{name} must be positive and finite, got {value}")]
    NotPositive {
        /// Its name.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A speed above [`MAX_SPEED`](crate::MAX_SPEED).
    #[error("speed {speed} m/s: at most 150 m/s (540 km/h)")]
    TooFast {
        /// The speed given, m/s.
        speed: f64,
    },
    /// A sampling rate too low for what it must resolve.
    #[error(
        "sampling rate {rate} Hz: it must exceed {min} Hz (twice the highest of the road's frequency at this speed and the W_k band limit, 100 Hz)"
    )]
    SamplingRate {
        /// The rate given, Hz.
        rate: f64,
        /// The lowest rate accepted (exclusive), Hz.
        min: f64,
    },
    /// The seeds `seed … seed + members − 1` of an ensemble do not fit in 64 bits.
    #[error("seeds {seed} + 0 … {members} − 1 overflow 64 bits: choose a smaller seed")]
    SeedOverflow {
        /// The first seed.
        seed: u64,
        /// The members.
        members: usize,
    },
    /// The car's parameters or the road were refused.
    #[error("{0}")]
    Model(#[from] roadchaos_model::ModelError),
    /// An integration failed (a step size underflow, a blow-up).
    #[error("integration failed: {0}")]
    Integration(#[from] roadchaos_ode::OdeError),
    /// The escape ensemble refused its settings.
    #[error("{0}")]
    Experiment(#[from] roadchaos_escape::ExperimentError),
    /// The ride-comfort computation refused its signal.
    #[error("ride comfort: {0}")]
    Ride(#[from] roadchaos_ride::RideError),
}

pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64, DriveError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(DriveError::NotPositive { name, value })
    }
}
