//! Physical parameters (Eqs 1-2) and the paper's dimensionless groups (Eqs 5-6), with the
//! conversions between them.

use crate::error::{ModelError, finite, non_negative, positive};

/// Physical parameters of the quarter car (Eqs 1-2 of the paper), in any consistent units
/// (SI: kg, N·s/m, N/m, N/m³).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PhysicalParams {
    /// Sprung mass `m1` (body).
    pub m1: f64,
    /// Unsprung mass `m2` (wheel).
    pub m2: f64,
    /// Suspension damping `c1`.
    pub c1: f64,
    /// Tyre damping `c2`.
    pub c2: f64,
    /// Linear suspension stiffness `α1` (> 0).
    pub alpha1: f64,
    /// Tyre stiffness `α2`.
    pub alpha2: f64,
    /// Cubic suspension stiffness `β1` (negative: a softening spring, hence a potential barrier).
    pub beta1: f64,
}

impl PhysicalParams {
    /// Checks that every value is finite, the masses and α1 positive, dampings and α2 not
    /// negative.
    pub fn validate(&self) -> Result<(), ModelError> {
        positive("m1", self.m1)?;
        positive("m2", self.m2)?;
        non_negative("c1", self.c1)?;
        non_negative("c2", self.c2)?;
        positive("alpha1", self.alpha1)?;
        non_negative("alpha2", self.alpha2)?;
        finite("beta1", self.beta1)?;
        Ok(())
    }

    /// The paper's dimensionless groups: `C1 = c1/α1`, `C2 = c2/α1`, `A1 = √(α1/m1)`,
    /// `A2 = α2/α1`, `A3 = β1/α1`, `M = m1/m2`.
    pub fn to_dimensionless(&self) -> Result<DimensionlessParams, ModelError> {
        self.validate()?;
        Ok(DimensionlessParams {
            c1: self.c1 / self.alpha1,
            c2: self.c2 / self.alpha1,
            a1: (self.alpha1 / self.m1).sqrt(),
            a2: self.alpha2 / self.alpha1,
            a3: self.beta1 / self.alpha1,
            m_ratio: self.m1 / self.m2,
        })
    }
}

/// The paper's dimensionless parameter groups (defined after Eq. 6).
///
/// `C1` and `C2` carry units of time and `A1` of inverse time (the paper's naming); the truly
/// dimensionless damping ratios are `C1 A1` and `C2 A1`. With the paper's `A1 = 1` the
/// distinction vanishes. Time in the dimensionless equations is `τ = A1 t`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DimensionlessParams {
    /// `C1 = c1/α1`, suspension damping.
    pub c1: f64,
    /// `C2 = c2/α1`, tyre damping.
    pub c2: f64,
    /// `A1 = √(α1/m1)`, natural frequency of the sprung mass on the linear spring.
    pub a1: f64,
    /// `A2 = α2/α1`, tyre-to-suspension stiffness ratio.
    pub a2: f64,
    /// `A3 = β1/α1`, cubic-to-linear stiffness ratio (negative for escape).
    pub a3: f64,
    /// `M = m1/m2`, sprung-to-unsprung mass ratio.
    pub m_ratio: f64,
}

impl DimensionlessParams {
    /// Checks that every value is finite, `A1 > 0`, `M > 0`, and `C1, C2, A2 >= 0`.
    pub fn validate(&self) -> Result<(), ModelError> {
        non_negative("C1", self.c1)?;
        non_negative("C2", self.c2)?;
        positive("A1", self.a1)?;
        non_negative("A2", self.a2)?;
        finite("A3", self.a3)?;
        positive("M", self.m_ratio)?;
        Ok(())
    }

    /// Physical parameters with sprung mass `m1` (which, with `A1`, fixes the scales:
    /// `α1 = A1² m1`).
    pub fn to_physical(&self, m1: f64) -> Result<PhysicalParams, ModelError> {
        self.validate()?;
        positive("m1", m1)?;
        let alpha1 = self.a1 * self.a1 * m1;
        Ok(PhysicalParams {
            m1,
            m2: m1 / self.m_ratio,
            c1: self.c1 * alpha1,
            c2: self.c2 * alpha1,
            alpha1,
            alpha2: self.a2 * alpha1,
            beta1: self.a3 * alpha1,
        })
    }
}

/// The paper's parameter sets (Sec. 2, Fig. 4).
pub mod presets {
    use super::DimensionlessParams;
    use crate::Harmonic;

    /// The text's parameters: `C1 = 0.001`, `C2 = 0.5`, `A1 = 1`, `A2 = 1`, `A3 = −16`, `M = 5`.
    pub const PAPER: DimensionlessParams = DimensionlessParams {
        c1: 0.001,
        c2: 0.5,
        a1: 1.0,
        a2: 1.0,
        a3: -16.0,
        m_ratio: 5.0,
    };

    /// Fig. 4's caption: the same but `A2 = 1.5` (an inconsistency of the paper; see
    /// `docs/errata.md`).
    pub const FIG4_CAPTION: DimensionlessParams = DimensionlessParams { a2: 1.5, ..PAPER };

    /// Point '1' of Fig. 4: `ω = 1.5`, `a = 0.08`, below the critical curve (regular motion).
    pub const POINT_1: Harmonic = Harmonic {
        a: 0.08,
        omega: 1.5,
    };

    /// Point '2' of Fig. 4 as in its caption: `ω = 1.5`, `a = 0.12115`, above the curve
    /// (transient chaos, then escape).
    pub const POINT_2: Harmonic = Harmonic {
        a: 0.12115,
        omega: 1.5,
    };

    /// Point '2' as rounded in the text of Sec. 2: `a = 0.12`.
    pub const POINT_2_TEXT: Harmonic = Harmonic {
        a: 0.12,
        omega: 1.5,
    };

    /// The paper's sampling interval of the simulated series, `δt = 0.00418`.
    pub const SAMPLING_DT: f64 = 0.00418;
}
