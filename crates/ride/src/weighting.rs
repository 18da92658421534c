//! Frequency weightings of ISO 2631-1 (Annex A) as analogue transfer functions — products of
//! second-order sections in `s` — and their digital filters by the bilinear transform.
//!
//! `W_k` (vertical whole-body vibration, seated, standing, recumbent) is
//! `H_h H_l H_t H_s`: band-limiting high-pass (f₁ = 0.4 Hz) and low-pass (f₂ = 100 Hz), both
//! Butterworth (Q = 1/√2); the acceleration-velocity transition
//! `(1 + s/ω₃) / (1 + s/(Q₄ω₄) + (s/ω₄)²)` (f₃ = f₄ = 12.5 Hz, Q₄ = 0.63); the upward step
//! `(1 + s/(Q₅ω₅) + (s/ω₅)²) / (1 + s/(Q₆ω₆) + (s/ω₆)²) · (ω₅/ω₆)²` (f₅ = 2.37 Hz, Q₅ = 0.91,
//! f₆ = 3.35 Hz, Q₆ = 0.91).

use std::f64::consts::{PI, SQRT_2, TAU};

use rustfft::FftPlanner;
use rustfft::num_complex::Complex;

use crate::error::{RideError, finite_samples, positive};

/// `H(s) = (b₀ + b₁ s + b₂ s²) / (a₀ + a₁ s + a₂ s²)`, `s` in rad/s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    /// `[b₀, b₁, b₂]`.
    pub num: [f64; 3],
    /// `[a₀, a₁, a₂]`.
    pub den: [f64; 3],
    /// The frequency (Hz) at which the bilinear transform is pre-warped to be exact for this
    /// section: its corner or natural frequency.
    pub warp: f64,
}

impl Section {
    fn response(&self, s: (f64, f64)) -> (f64, f64) {
        let poly = |c: &[f64; 3]| {
            // c0 + c1 s + c2 s², s = (re, im)
            let s2 = (s.0 * s.0 - s.1 * s.1, 2.0 * s.0 * s.1);
            (c[0] + c[1] * s.0 + c[2] * s2.0, c[1] * s.1 + c[2] * s2.1)
        };
        let (n, d) = (poly(&self.num), poly(&self.den));
        let dd = d.0 * d.0 + d.1 * d.1;
        ((n.0 * d.0 + n.1 * d.1) / dd, (n.1 * d.0 - n.0 * d.1) / dd)
    }
}

/// An analogue frequency weighting: the product of its sections.
#[derive(Debug, Clone, PartialEq)]
pub struct Weighting {
    /// The sections, applied one after the other.
    pub sections: Vec<Section>,
}

impl Weighting {
    /// `W_k` of ISO 2631-1 (see the module documentation).
    pub fn wk() -> Self {
        let w = |f: f64| TAU * f;
        let (w1, w2, w3, w4, w5, w6) = (w(0.4), w(100.0), w(12.5), w(12.5), w(2.37), w(3.35));
        let (q4, q5, q6) = (0.63, 0.91, 0.91);
        Self {
            sections: vec![
                // s² / (s² + √2 ω₁ s + ω₁²)
                Section {
                    num: [0.0, 0.0, 1.0],
                    den: [w1 * w1, SQRT_2 * w1, 1.0],
                    warp: 0.4,
                },
                // ω₂² / (s² + √2 ω₂ s + ω₂²)
                Section {
                    num: [w2 * w2, 0.0, 0.0],
                    den: [w2 * w2, SQRT_2 * w2, 1.0],
                    warp: 100.0,
                },
                // (ω₄²/ω₃)(s + ω₃) / (s² + (ω₄/Q₄) s + ω₄²)
                Section {
                    num: [w4 * w4, w4 * w4 / w3, 0.0],
                    den: [w4 * w4, w4 / q4, 1.0],
                    warp: 12.5,
                },
                // (s² + (ω₅/Q₅) s + ω₅²) / (s² + (ω₆/Q₆) s + ω₆²)
                Section {
                    num: [w5 * w5, w5 / q5, 1.0],
                    den: [w6 * w6, w6 / q6, 1.0],
                    warp: 3.35,
                },
            ],
        }
    }

    /// `W(i 2π f)` at `f` Hz, as `(re, im)`.
    pub fn response(&self, f: f64) -> (f64, f64) {
        let s = (0.0, TAU * f);
        self.sections.iter().fold((1.0, 0.0), |acc, sec| {
            let (re, im) = sec.response(s);
            (acc.0 * re - acc.1 * im, acc.0 * im + acc.1 * re)
        })
    }

    /// `|W(i 2π f)|` at `f` Hz.
    pub fn magnitude(&self, f: f64) -> f64 {
        let (re, im) = self.response(f);
        re.hypot(im)
    }

    /// The weighted signal of `x` (sampled at `fs` Hz), in the frequency domain: `x` padded
    /// with as many zeros, transformed, multiplied by the analogue `W(i 2π f)` at every bin
    /// (magnitude and phase), transformed back. Exact at the bins at any frequency, where the
    /// bilinear filter ([`discretise`](Self::discretise)) warps them; the filter's response
    /// to the signal's last samples that outlasts the padding wraps onto its first ones (for
    /// `W_k` it decays within seconds: weigh records longer than that).
    pub fn weight(&self, x: &[f64], fs: f64) -> Result<Vec<f64>, RideError> {
        let fs = positive("sampling rate", fs)?;
        finite_samples(x)?;
        let m = 2 * x.len().max(1);
        let mut buf: Vec<Complex<f64>> = x
            .iter()
            .map(|&v| Complex::new(v, 0.0))
            .chain(std::iter::repeat(Complex::new(0.0, 0.0)))
            .take(m)
            .collect();
        let mut planner = FftPlanner::new();
        planner.plan_fft_forward(m).process(&mut buf);
        for (k, b) in buf.iter_mut().enumerate() {
            // bins above m / 2 are the negative frequencies: W(−iω) = conj W(iω)
            let (re, im) = if k <= m / 2 {
                self.response(k as f64 * fs / m as f64)
            } else {
                let (re, im) = self.response((m - k) as f64 * fs / m as f64);
                (re, -im)
            };
            *b *= Complex::new(re, im);
        }
        planner.plan_fft_inverse(m).process(&mut buf);
        Ok(buf[..x.len()].iter().map(|z| z.re / m as f64).collect())
    }

    /// The digital filter at `fs` Hz: each section by the bilinear transform pre-warped at its
    /// own frequency (so each is exact there). Refuses a rate at which a section's frequency is
    /// not below `fs / 2.5` (pre-warping near the Nyquist frequency distorts the rest of the
    /// band).
    pub fn discretise(&self, fs: f64) -> Result<DigitalWeighting, RideError> {
        let fs = positive("sampling rate", fs)?;
        let top = self.sections.iter().map(|s| s.warp).fold(0.0, f64::max);
        if fs <= 2.5 * top {
            return Err(RideError::RateTooLow {
                fs,
                limit: top,
                min: 2.5 * top,
            });
        }
        let sections = self
            .sections
            .iter()
            .map(|sec| {
                // s = K (1 − z⁻¹)/(1 + z⁻¹), K = ω_p / tan(ω_p / (2 fs))
                let wp = TAU * sec.warp;
                let k = wp / (PI * sec.warp / fs).tan();
                let map = |c: &[f64; 3]| {
                    let (c0, c1, c2) = (c[0], c[1] * k, c[2] * k * k);
                    [c2 + c1 + c0, 2.0 * (c0 - c2), c2 - c1 + c0]
                };
                let (b, a) = (map(&sec.num), map(&sec.den));
                Biquad {
                    b: [b[0] / a[0], b[1] / a[0], b[2] / a[0]],
                    a: [a[1] / a[0], a[2] / a[0]],
                }
            })
            .collect();
        Ok(DigitalWeighting { fs, sections })
    }
}

/// `(b₀ + b₁ z⁻¹ + b₂ z⁻²) / (1 + a₁ z⁻¹ + a₂ z⁻²)`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Biquad {
    b: [f64; 3],
    a: [f64; 2],
}

/// A weighting as a digital filter ([`Weighting::discretise`]): cascaded biquads in transposed
/// direct form II, starting at rest.
#[derive(Debug, Clone, PartialEq)]
pub struct DigitalWeighting {
    fs: f64,
    sections: Vec<Biquad>,
}

impl DigitalWeighting {
    /// The sampling rate, Hz.
    pub fn sampling_rate(&self) -> f64 {
        self.fs
    }

    /// `|W(e^{iωT})|` at `f` Hz.
    pub fn magnitude(&self, f: f64) -> f64 {
        let (c, s) = {
            let t = TAU * f / self.fs;
            (t.cos(), -t.sin())
        };
        // z⁻¹ = (c, s), z⁻² = (c² − s², 2cs)
        let z2 = (c * c - s * s, 2.0 * c * s);
        self.sections
            .iter()
            .map(|q| {
                let n = (
                    q.b[0] + q.b[1] * c + q.b[2] * z2.0,
                    q.b[1] * s + q.b[2] * z2.1,
                );
                let d = (1.0 + q.a[0] * c + q.a[1] * z2.0, q.a[0] * s + q.a[1] * z2.1);
                n.0.hypot(n.1) / d.0.hypot(d.1)
            })
            .product()
    }

    /// The weighted signal of `x` (sampled at the filter's rate; the filter starts at rest).
    pub fn filter(&self, x: &[f64]) -> Result<Vec<f64>, RideError> {
        finite_samples(x)?;
        let mut y = x.to_vec();
        for q in &self.sections {
            let (mut z1, mut z2) = (0.0, 0.0);
            for v in y.iter_mut() {
                let input = *v;
                let out = q.b[0] * input + z1;
                z1 = q.b[1] * input - q.a[0] * out + z2;
                z2 = q.b[2] * input - q.a[1] * out;
                *v = out;
            }
        }
        Ok(y)
    }
}
