//! The comfort numbers of ISO 2631-1 (Sec. 6) of a weighted acceleration: RMS, vibration dose
//! value, crest factor.

use crate::error::{RideError, finite_samples, positive};

/// What ISO 2631-1 reports of a frequency-weighted acceleration `a_w(t)` sampled every `dt`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Comfort {
    /// `a_w = (1/T ∫ a_w² dt)^{1/2}`, m/s² (Eq. 1).
    pub rms: f64,
    /// `VDV = (∫ a_w⁴ dt)^{1/4}`, m/s^1.75 (Eq. 5): the fourth power weighs shocks more.
    pub vdv: f64,
    /// `max |a_w| / a_w` (Sec. 6.2.1): above 9 the RMS understates the shocks (0 for a zero signal).
    pub crest_factor: f64,
    /// The duration `T = n dt`, s.
    pub duration: f64,
}

/// [`Comfort`] of `aw` (already weighted, m/s²) sampled every `dt` s, the integrals by the
/// rectangle rule over the `n` samples.
///
/// ```
/// use roadchaos_ride::comfort;
/// // a sine of amplitude 2 m/s² over whole periods: RMS 2/√2, crest factor √2
/// let aw: Vec<f64> = (0..1000).map(|i| 2.0 * (std::f64::consts::TAU * i as f64 / 100.0).sin()).collect();
/// let c = comfort(&aw, 0.01).unwrap();
/// assert!((c.rms - 2f64.sqrt()).abs() < 1e-12);
/// assert!((c.crest_factor - 2f64.sqrt()).abs() < 1e-12);
/// ```
pub fn comfort(aw: &[f64], dt: f64) -> Result<Comfort, RideError> {
    let dt = positive("sampling interval", dt)?;
    finite_samples(aw)?;
    if aw.is_empty() {
        return Err(RideError::TooShort {
            len: 0,
            min: 1,
            what: "a comfort value",
        });
    }
    let duration = aw.len() as f64 * dt;
    let (mut sq, mut fourth, mut peak) = (0.0, 0.0, 0.0f64);
    for &a in aw {
        let a2 = a * a;
        sq += a2;
        fourth += a2 * a2;
        peak = peak.max(a.abs());
    }
    let rms = (sq / aw.len() as f64).sqrt();
    Ok(Comfort {
        rms,
        vdv: (fourth * dt).sqrt().sqrt(),
        crest_factor: if rms > 0.0 { peak / rms } else { 0.0 },
        duration,
    })
}
