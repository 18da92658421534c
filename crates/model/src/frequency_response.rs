//! The linearised quarter car (Eqs 1-2 with `β1 = 0`) in the frequency domain: its response to a
//! road `x0 = e^{iωt}` in body acceleration, suspension travel and dynamic tyre load, and the
//! RMS of each on a random road of a given PSD at a speed.

use std::f64::consts::TAU;

use nalgebra::Complex;

use crate::error::{ModelError, positive};
use crate::{IsoRoadSpec, PhysicalParams};

/// The complex responses of the linear quarter car to a unit road height at one frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrequencyResponse {
    /// The frequency, Hz.
    pub frequency: f64,
    /// Body (sprung-mass) acceleration `ẍ1` per metre of road, 1/s².
    pub body_acceleration: Complex<f64>,
    /// Suspension travel `x1 − x2` per metre of road, 1.
    pub suspension_travel: Complex<f64>,
    /// Dynamic tyre load `c2 (ẋ2 − ẋ0) + α2 (x2 − x0)` per metre of road, N/m (the force the
    /// tyre adds to the static load; positive compresses the road).
    pub tyre_load: Complex<f64>,
}

/// `H(f)` from the road height to each output of the linearised quarter car (the cubic spring
/// left out). With `x = X e^{iωt}`, `ω = 2π f`:
///
/// ```text
/// (α1 + iωc1 − m1ω²) X1 − (α1 + iωc1) X2 = 0
/// −(α1 + iωc1) X1 + (α1 + α2 + iω(c1 + c2) − m2ω²) X2 = α2 + iωc2
/// ```
///
/// ```
/// use roadchaos_model::{PhysicalParams, frequency_response};
/// let p = PhysicalParams { m1: 250.0, m2: 40.0, c1: 1000.0, c2: 0.0, alpha1: 16e3, alpha2: 160e3, beta1: 0.0 };
/// // far below both resonances the car follows the road: travel → 0, body motion → road
/// let h = frequency_response(&p, 0.01).unwrap();
/// assert!(h.suspension_travel.norm() < 1e-3);
/// ```
pub fn frequency_response(
    p: &PhysicalParams,
    frequency: f64,
) -> Result<FrequencyResponse, ModelError> {
    p.validate()?;
    let f = positive("frequency", frequency)?;
    Ok(response(p, f))
}

fn response(p: &PhysicalParams, f: f64) -> FrequencyResponse {
    let w = TAU * f;
    let i = Complex::new(0.0, 1.0);
    let k1 = p.alpha1 + i * w * p.c1;
    let k2 = p.alpha2 + i * w * p.c2;
    let a11 = k1 - p.m1 * w * w;
    let a22 = k1 + k2 - p.m2 * w * w;
    // Cramer's rule on [[a11, −k1], [−k1, a22]] X = [0, k2]
    let det = a11 * a22 - k1 * k1;
    let x1 = k1 * k2 / det;
    let x2 = a11 * k2 / det;
    FrequencyResponse {
        frequency: f,
        body_acceleration: -w * w * x1,
        suspension_travel: x1 - x2,
        tyre_load: k2 * (x2 - 1.0),
    }
}

/// The RMS of each output of the linear quarter car on a random road in its steady state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearRms {
    /// Body acceleration, m/s².
    pub body_acceleration: f64,
    /// Suspension travel, m.
    pub suspension_travel: f64,
    /// Dynamic tyre load, N.
    pub tyre_load: f64,
}

/// Quadrature points per decade of spatial frequency in [`linear_rms`] (resolves resonances of
/// relative width 10⁻³).
const POINTS_PER_DECADE: f64 = 4000.0;

/// `RMS² = ∫ |H(v n)|² G_d(n) dn` over the road's band: the steady-state RMS of each output when
/// the car drives at `speed` (m/s) over a road of the PSD of `road` (the time-frequency PSD is
/// `G_d(f / v) / v`). Composite Simpson's rule in `ln n`.
pub fn linear_rms(
    p: &PhysicalParams,
    road: &IsoRoadSpec,
    speed: f64,
) -> Result<LinearRms, ModelError> {
    p.validate()?;
    let v = positive("speed", speed)?;
    let (a, b) = road.band;
    positive("n_min", a)?;
    positive("n_max", b)?;
    let (la, lb) = (a.ln(), b.ln());
    let intervals = (((lb - la) / std::f64::consts::LN_10 * POINTS_PER_DECADE).ceil() as usize)
        .max(2)
        .next_multiple_of(2);
    let h = (lb - la) / intervals as f64;
    let mut sums = [0.0; 3];
    for j in 0..=intervals {
        let n = (la + j as f64 * h).exp().clamp(a, b);
        let weight = if j == 0 || j == intervals {
            1.0
        } else if j % 2 == 1 {
            4.0
        } else {
            2.0
        };
        let r = response(p, v * n);
        // dn = n d(ln n)
        let g = road.psd(n) * n * weight;
        sums[0] += r.body_acceleration.norm_sqr() * g;
        sums[1] += r.suspension_travel.norm_sqr() * g;
        sums[2] += r.tyre_load.norm_sqr() * g;
    }
    let rms = |s: f64| (s * h / 3.0).sqrt();
    Ok(LinearRms {
        body_acceleration: rms(sums[0]),
        suspension_travel: rms(sums[1]),
        tyre_load: rms(sums[2]),
    })
}
