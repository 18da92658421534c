//! What a classification finds at one point of the forcing plane: [`Outcome`] and [`Class`].

/// The long-time behaviour of the orbit from rest at one forcing `(ω, a)`. Escape, a bounded
/// class and "undecided" are distinct outcomes, never folded into one label.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Outcome {
    /// Left the well (the model's escape rule) at this time.
    Escaped(f64),
    /// Stayed in the well: the largest Lyapunov exponent and the 0-1 test's `K` on the
    /// once-per-period samples (`NaN` where the test was not run: a settled periodic orbit
    /// needs none).
    Bounded {
        /// Largest Lyapunov exponent (1/time).
        lyapunov: f64,
        /// 0-1 test `K`, or `NaN` when not computed.
        k: f64,
    },
    /// Settled on a periodic orbit of `period` forcing periods, detected before the end of the
    /// run (early stopping): its largest Lyapunov exponent is the Floquet exponent
    /// `ln |μ_max| / (period · 2π/ω)` of the orbit's monodromy matrix.
    Periodic {
        /// Largest Lyapunov exponent (1/time) from the largest Floquet multiplier.
        lyapunov: f64,
        /// Period in forcing periods.
        period: u32,
        /// Time at which the orbit was found to repeat.
        settled_at: f64,
    },
    /// The integration failed (a non-finite state or a rejected setting) before a decision.
    Undecided,
}

/// The class of an [`Outcome`], with a label and an integer code for files.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Class {
    /// Periodic: `λ < −10⁻³`.
    Periodic,
    /// Quasi-periodic: bounded, `λ ≈ 0` (neither periodic nor chaotic).
    QuasiPeriodic,
    /// Chaotic: `λ > 0.01` and `K > 0.5`.
    Chaotic,
    /// Escaped from the well.
    Escaped,
    /// No decision (the integration failed).
    Undecided,
}

impl Class {
    /// Every class in code order.
    pub const ALL: [Class; 5] = [
        Class::Periodic,
        Class::QuasiPeriodic,
        Class::Chaotic,
        Class::Escaped,
        Class::Undecided,
    ];

    /// The label written to files: `periodic`, `quasi-periodic`, `chaotic`, `escaped`,
    /// `undecided`.
    pub fn label(self) -> &'static str {
        match self {
            Class::Periodic => "periodic",
            Class::QuasiPeriodic => "quasi-periodic",
            Class::Chaotic => "chaotic",
            Class::Escaped => "escaped",
            Class::Undecided => "undecided",
        }
    }

    /// The integer code: 0 periodic, 1 quasi-periodic, 2 chaotic, 3 escaped, 4 undecided.
    pub fn code(self) -> u8 {
        self as u8
    }
}

/// The thresholds of [`Outcome::class`].
pub const CHAOTIC_LYAPUNOV: f64 = 0.01;
/// `K` above which a bounded orbit with a positive exponent is chaotic.
pub const CHAOTIC_K: f64 = 0.5;
/// `λ` below which a bounded orbit is periodic.
pub const PERIODIC_LYAPUNOV: f64 = -1e-3;

impl Outcome {
    /// The class: bounded orbits are chaotic if `λ > 0.01` and `K > 0.5`, periodic if
    /// `λ < −10⁻³`, quasi-periodic otherwise (`λ ≈ 0`). A settled periodic orbit is classed by
    /// its Floquet exponent with the same thresholds (`K` does not apply).
    pub fn class(&self) -> Class {
        match *self {
            Outcome::Escaped(_) => Class::Escaped,
            Outcome::Undecided => Class::Undecided,
            Outcome::Bounded { lyapunov, k } if lyapunov > CHAOTIC_LYAPUNOV && k > CHAOTIC_K => {
                Class::Chaotic
            }
            Outcome::Bounded { lyapunov, .. } | Outcome::Periodic { lyapunov, .. }
                if lyapunov < PERIODIC_LYAPUNOV =>
            {
                Class::Periodic
            }
            Outcome::Bounded { .. } | Outcome::Periodic { .. } => Class::QuasiPeriodic,
        }
    }

    /// The escape time, if the orbit escaped.
    pub fn escape_time(&self) -> Option<f64> {
        match *self {
            Outcome::Escaped(t) => Some(t),
            _ => None,
        }
    }

    /// The largest Lyapunov exponent, where computed.
    pub fn lyapunov(&self) -> Option<f64> {
        match *self {
            Outcome::Bounded { lyapunov, .. } | Outcome::Periodic { lyapunov, .. } => {
                Some(lyapunov)
            }
            _ => None,
        }
    }

    /// The 0-1 test's `K`, where computed (and finite).
    pub fn zero_one_k(&self) -> Option<f64> {
        match *self {
            Outcome::Bounded { k, .. } if k.is_finite() => Some(k),
            _ => None,
        }
    }

    /// When a settled periodic orbit was found to repeat.
    pub fn settled_at(&self) -> Option<f64> {
        match *self {
            Outcome::Periodic { settled_at, .. } => Some(settled_at),
            _ => None,
        }
    }

    /// The period in forcing periods of a settled periodic orbit.
    pub fn period(&self) -> Option<u32> {
        match *self {
            Outcome::Periodic { period, .. } => Some(period),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn classes_codes_and_labels() {
        for (i, c) in Class::ALL.iter().enumerate() {
            assert_eq!(usize::from(c.code()), i);
        }
        let b = |lyapunov, k| Outcome::Bounded { lyapunov, k }.class();
        assert_eq!(b(0.05, 0.9), Class::Chaotic);
        assert_eq!(b(0.05, 0.1), Class::QuasiPeriodic);
        assert_eq!(b(-0.01, 0.0), Class::Periodic);
        assert_eq!(b(0.0, f64::NAN), Class::QuasiPeriodic);
        let p = Outcome::Periodic {
            lyapunov: -0.02,
            period: 1,
            settled_at: 10.0,
        };
        assert_eq!(
            (p.class(), p.zero_one_k(), p.period()),
            (Class::Periodic, None, Some(1))
        );
        assert_eq!(p.settled_at(), Some(10.0));
        assert_eq!(Outcome::Escaped(3.0).settled_at(), None);
        assert_eq!(Outcome::Escaped(3.0).class().label(), "escaped");
        assert_eq!(Outcome::Escaped(3.0).escape_time(), Some(3.0));
        assert_eq!(Outcome::Undecided.lyapunov(), None);
    }
}
