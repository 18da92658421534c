//! The steady-state response of the unsprung mass with the suspension frozen (the paper's Eq. 9).

use crate::error::{ModelError, positive};
use crate::{DimensionlessParams, Variant};

/// Steady-state oscillation `x2 = A cos(ω t + φ − ψ)` of Eq. 8 with `y` (and `v`) frozen, driven
/// by the road `a cos ωt`. Writing Eq. 8 as `ẍ2 + k2 ẋ2 + A2 M x2 = M a (A2 cos ωt − k0 ω sin ωt)`
/// (+ constant terms that only shift `x2` statically, the paper's `x_st`):
///
/// - `AsPrinted`: `k2 = C2`, `k0 = C2`;
/// - `Derived`: `k2 = C2 A1 M`, `k0 = C2 A1`;
///
/// so `A = a M √(A2² + k0² ω²) / √((A2 M − ω²)² + k2² ω²)`, `φ = atan2(k0 ω, A2)` (the phase of
/// the forcing) and `ψ = atan2(k2 ω, A2 M − ω²)` (the lag of the response).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnsprungResponse {
    /// Amplitude per unit road amplitude, `A / a`.
    pub gain: f64,
    /// Forcing phase φ (radians).
    pub phi: f64,
    /// Response lag ψ (radians).
    pub psi: f64,
}

impl UnsprungResponse {
    /// The response at frequency `omega` for the given parameters and variant of Eq. 8.
    pub fn new(p: &DimensionlessParams, variant: Variant, omega: f64) -> Result<Self, ModelError> {
        positive("omega", omega)?;
        p.validate()?;
        let m = p.m_ratio;
        let (k2, k0) = match variant {
            Variant::AsPrinted => (p.c2, p.c2),
            Variant::Derived => (p.c2 * p.a1 * m, p.c2 * p.a1),
        };
        let detune = p.a2 * m - omega * omega;
        let gain = m * (p.a2 * p.a2 + k0 * k0 * omega * omega).sqrt()
            / (detune * detune + k2 * k2 * omega * omega).sqrt();
        Ok(Self {
            gain,
            phi: libm::atan2(k0 * omega, p.a2),
            psi: libm::atan2(k2 * omega, detune),
        })
    }

    /// The steady state `[x2, dx2/dτ]` at `τ = 0` for the road amplitude `a`:
    /// `x2 = A cos(ωτ + φ − ψ)` with `A = gain · a` (the paper's Eq. 9 without the static
    /// part), so that a run started there brings no transient of the unsprung mass.
    pub fn state_at_zero(&self, omega: f64, a: f64) -> [f64; 2] {
        let amp = self.gain * a;
        [
            amp * libm::cos(self.phi - self.psi),
            -amp * omega * libm::sin(self.phi - self.psi),
        ]
    }
}
