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
    /// A parameter outside the range it is accepted in.
    #[error("parameter {name} must lie in [{min}, {max}], got {value}")]
    OutOfRange {
        /// The parameter's name.
        name: &'static str,
        /// The value given.
        value: f64,
        /// The smallest accepted.
        min: f64,
        /// The largest accepted.
        max: f64,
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
    /// A road class that is not one of ISO 8608's letters.
    #[error("road class {label:?}: ISO 8608 has the classes A to H")]
    RoadClass {
        /// The label given.
        label: String,
    },
    /// A band of spatial frequencies that holds no component of a road of this length
    /// (components lie at `k / L`).
    #[error(
        "the band {n_min} to {n_max} cycles/m holds no component k / L of a road of length {length} m (n_min < n_max, and a multiple of 1/L between them)"
    )]
    RoadBand {
        /// The band's lower end, cycles/m.
        n_min: f64,
        /// Its upper end, cycles/m.
        n_max: f64,
        /// The road's length, m.
        length: f64,
    },
    /// A road whose grid would be too large.
    #[error("the road needs {points} grid points, more than {max}: shorten it or lower n_max")]
    RoadTooFine {
        /// The grid points it needs.
        points: f64,
        /// The most allowed.
        max: usize,
    },
    /// A road spectrum whose values overflow over its band.
    #[error("{what} of the road spectrum is {value}: lower G_d(n0), the waviness or widen n_min")]
    RoadSpectrum {
        /// What overflowed.
        what: &'static str,
        /// Its value.
        value: f64,
    },
    /// The synthesis of a road profile failed (a spectrum the checks let through).
    #[error("the road's synthesis failed: {0}")]
    RoadSynthesis(String),
    /// A grid too coarse for a road's highest component, or too large.
    #[error("a road grid of {points} points: it needs at least {min} and at most {max}")]
    RoadGrid {
        /// The points asked for.
        points: usize,
        /// The fewest that resolve the highest component.
        min: usize,
        /// The most allowed.
        max: usize,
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

pub(crate) fn within(
    name: &'static str,
    value: f64,
    min: f64,
    max: f64,
) -> Result<f64, ModelError> {
    finite(name, value)?;
    if (min..=max).contains(&value) {
        Ok(value)
    } else {
        Err(ModelError::OutOfRange {
            name,
            value,
            min,
            max,
        })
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
