//! Grid axes of parameter planes and basins.

use std::str::FromStr;

use crate::ExperimentError;

/// How the values of an [`Axis`] are spaced.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Spacing {
    /// `from + (k / (count − 1)) (to − from)`.
    Linear,
    /// `from · (to / from)^(k / (count − 1))`: both ends of one sign, neither zero.
    Logarithmic,
}

/// `count` values from `from` to `to` (both included), linearly or logarithmically spaced.
///
/// ```
/// use roadchaos_escape::{Axis, Spacing};
/// let a: Axis = "1e-3:1e-1:3".parse().unwrap();
/// let a = a.with_spacing(Spacing::Logarithmic).unwrap();
/// assert!((a.value(1) - 1e-2).abs() < 1e-15);
/// assert_eq!(a.values().len(), 3);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Axis {
    /// First value.
    pub from: f64,
    /// Last value.
    pub to: f64,
    /// Number of values (≥ 1).
    pub count: usize,
    /// Spacing of the values.
    pub spacing: Spacing,
}

/// The most points an axis may have (its values are held in memory).
pub const MAX_AXIS_POINTS: usize = 100_000_000;

impl Axis {
    /// A linear axis, checked: finite ends, at least one point and at most
    /// [`MAX_AXIS_POINTS`].
    pub fn linear(from: f64, to: f64, count: usize) -> Result<Self, ExperimentError> {
        let bad = |why| ExperimentError::BadAxis {
            why,
            from,
            to,
            count,
        };
        if !(from.is_finite() && to.is_finite()) {
            return Err(bad("its ends must be finite"));
        }
        if count == 0 {
            return Err(bad("it needs at least one point"));
        }
        if count > MAX_AXIS_POINTS {
            return Err(bad("an axis has at most 100000000 points"));
        }
        Ok(Self {
            from,
            to,
            count,
            spacing: Spacing::Linear,
        })
    }

    /// A logarithmic axis, checked: finite ends of one sign, neither zero, at least one point.
    pub fn logarithmic(from: f64, to: f64, count: usize) -> Result<Self, ExperimentError> {
        Self::linear(from, to, count)?.with_spacing(Spacing::Logarithmic)
    }

    /// The same ends and count with another spacing; a logarithmic axis needs both ends of one
    /// sign and neither zero.
    pub fn with_spacing(self, spacing: Spacing) -> Result<Self, ExperimentError> {
        if spacing == Spacing::Logarithmic
            && (self.from * self.to).partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater)
        {
            return Err(ExperimentError::BadAxis {
                why: "a logarithmic axis cannot touch or cross zero",
                from: self.from,
                to: self.to,
                count: self.count,
            });
        }
        Ok(Self { spacing, ..self })
    }

    /// Value `k` (`0 ≤ k < count`; a one-point axis is `from`).
    pub fn value(&self, k: usize) -> f64 {
        if self.count == 1 {
            return self.from;
        }
        let f = k as f64 / (self.count - 1) as f64;
        match self.spacing {
            Spacing::Linear => self.from + f * (self.to - self.from),
            Spacing::Logarithmic => self.from * (self.to / self.from).powf(f),
        }
    }

    /// All values in order.
    pub fn values(&self) -> Vec<f64> {
        (0..self.count).map(|k| self.value(k)).collect()
    }
}

/// Parses `from:to:count` as a linear axis.
impl FromStr for Axis {
    type Err = ExperimentError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let parts: Vec<&str> = s.split(':').collect();
        let bad = ExperimentError::AxisSyntax { text: s.into() };
        let [from, to, count] = parts[..] else {
            return Err(bad);
        };
        match (from.parse(), to.parse(), count.parse()) {
            (Ok(from), Ok(to), Ok(count)) => Self::linear(from, to, count),
            _ => Err(bad),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ends_and_spacing() {
        let a = Axis::linear(-1.0, 1.0, 5).unwrap();
        assert_eq!(a.values(), vec![-1.0, -0.5, 0.0, 0.5, 1.0]);
        let l = Axis::logarithmic(1.0, 100.0, 3).unwrap();
        assert!((l.value(1) - 10.0).abs() < 1e-13 && (l.value(2) - 100.0).abs() < 1e-12);
        assert_eq!(Axis::linear(2.0, 3.0, 1).unwrap().values(), vec![2.0]);
    }

    #[test]
    fn bad_axes_are_refused() {
        assert!(Axis::linear(0.0, 1.0, 0).is_err());
        assert!(Axis::linear(f64::NAN, 1.0, 3).is_err());
        let through_zero = Axis::linear(-1.0, 1.0, 3).unwrap();
        assert!(through_zero.with_spacing(Spacing::Logarithmic).is_err());
        let at_zero = Axis::linear(0.0, 1.0, 3).unwrap();
        assert!(at_zero.with_spacing(Spacing::Logarithmic).is_err());
        assert!(
            Axis::logarithmic(-1.0, -0.1, 3).is_ok() && Axis::logarithmic(0.0, 1.0, 3).is_err()
        );
        for s in ["1:2", "a:2:3", "1:2:-3", "1:2:3:4", ""] {
            assert!(s.parse::<Axis>().is_err(), "{s}");
        }
        assert_eq!("1:2:3".parse::<Axis>().unwrap().count, 3);
    }
}
