//! Welch's estimate of a one-sided power spectral density.

use std::f64::consts::TAU;

use rustfft::FftPlanner;
use rustfft::num_complex::Complex;

use crate::error::{RideError, finite_samples, positive};

/// A one-sided PSD on equally spaced frequencies `k · resolution`, `k = 0 … segment / 2`.
#[derive(Debug, Clone, PartialEq)]
pub struct Psd {
    /// The frequencies, in cycles per unit of the sampling interval (Hz for seconds, cycles/m
    /// for metres).
    pub frequencies: Vec<f64>,
    /// The density, in the signal's unit squared per frequency unit.
    pub density: Vec<f64>,
    /// Segments averaged.
    pub segments: usize,
    /// The equivalent degrees of freedom of each estimate (Welch 1967, Hann window, 50 %
    /// overlap: `2K / (1 + 2 ρ²)` with ρ = 0.167 the overlap correlation; `2` for one segment).
    pub degrees_of_freedom: f64,
}

/// Welch's method: segments of `segment` samples overlapping by half, each with its mean removed
/// and a Hann window applied, their periodograms averaged; one-sided, scaled as a density so
/// that `Σ density · resolution` is the variance (`interval`: the sampling interval, s or m).
///
/// ```
/// use roadchaos_ride::welch;
/// // a unit sine at 5 Hz sampled at 100 Hz: its power 1/2 lies near 5 Hz
/// let x: Vec<f64> = (0..4096).map(|i| (std::f64::consts::TAU * 5.0 * i as f64 / 100.0).sin()).collect();
/// let p = welch(&x, 0.01, 512).unwrap();
/// let df = p.frequencies[1];
/// let power: f64 = p.density.iter().map(|d| d * df).sum();
/// assert!((power - 0.5).abs() < 0.01, "{power}");
/// ```
pub fn welch(x: &[f64], interval: f64, segment: usize) -> Result<Psd, RideError> {
    let dt = positive("sampling interval", interval)?;
    finite_samples(x)?;
    if segment < 4 {
        return Err(RideError::TooShort {
            len: segment,
            min: 4,
            what: "a Welch segment",
        });
    }
    if x.len() < segment {
        return Err(RideError::TooShort {
            len: x.len(),
            min: segment,
            what: "one Welch segment",
        });
    }
    let window: Vec<f64> = (0..segment)
        .map(|j| 0.5 - 0.5 * (TAU * j as f64 / segment as f64).cos())
        .collect();
    let power: f64 = window.iter().map(|w| w * w).sum();
    let fft = FftPlanner::new().plan_fft_forward(segment);
    let step = segment / 2;
    let count = (x.len() - segment) / step + 1;
    let bins = segment / 2 + 1;
    let mut density = vec![0.0; bins];
    let mut buf = vec![Complex::new(0.0, 0.0); segment];
    for s in 0..count {
        let part = &x[s * step..s * step + segment];
        let mean = part.iter().sum::<f64>() / segment as f64;
        for ((b, &v), &w) in buf.iter_mut().zip(part).zip(&window) {
            *b = Complex::new((v - mean) * w, 0.0);
        }
        fft.process(&mut buf);
        for (d, b) in density.iter_mut().zip(&buf) {
            *d += b.norm_sqr();
        }
    }
    let scale = dt / (power * count as f64);
    for (k, d) in density.iter_mut().enumerate() {
        // one-sided: every bin but 0 and Nyquist holds the negative frequency's power too
        let twice = k != 0 && !(segment.is_multiple_of(2) && k == segment / 2);
        *d *= scale * if twice { 2.0 } else { 1.0 };
    }
    let resolution = 1.0 / (segment as f64 * dt);
    let rho: f64 = 0.167;
    Ok(Psd {
        frequencies: (0..bins).map(|k| k as f64 * resolution).collect(),
        density,
        segments: count,
        degrees_of_freedom: if count == 1 {
            2.0
        } else {
            2.0 * count as f64 / (1.0 + 2.0 * rho * rho)
        },
    })
}
