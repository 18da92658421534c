//! Spectral synthesis: a real periodic signal from its Fourier coefficients, with its first two
//! derivatives, on an equally spaced grid (random signals of a given PSD, as road profiles).

use std::f64::consts::TAU;

use rustfft::FftPlanner;
use rustfft::num_complex::Complex;

use crate::error::{RideError, positive};

/// `x(s) = Σ_k Re(c_k e^{2πi k s / P})` (`c_k = (re, im)`, `k = 0 … c.len() − 1`, period `P`),
/// and `x'(s)`, `x''(s)`, at `s_j = j P / points`, `j < points`: three inverse FFTs, exact at
/// the grid points. `points` must exceed `2 (c.len() − 1)` (the highest component below the
/// grid's Nyquist frequency).
///
/// ```
/// use roadchaos_ride::periodic_synthesis;
/// // 3 cos(2π s / 10 · 2): component k = 2 of period 10
/// let [x, dx, _] = periodic_synthesis(&[(0.0, 0.0), (0.0, 0.0), (3.0, 0.0)], 10.0, 40).unwrap();
/// assert!((x[0] - 3.0).abs() < 1e-12 && dx[0].abs() < 1e-12);
/// assert!((x[5] - 3.0 * (std::f64::consts::TAU * 2.0 * 5.0 / 40.0).cos()).abs() < 1e-12);
/// ```
pub fn periodic_synthesis(
    c: &[(f64, f64)],
    period: f64,
    points: usize,
) -> Result<[Vec<f64>; 3], RideError> {
    let period = positive("period", period)?;
    let min = 2 * c.len().saturating_sub(1) + 1;
    if points < min.max(1) {
        return Err(RideError::TooShort {
            len: points,
            min,
            what: "a grid below whose Nyquist frequency every component lies",
        });
    }
    if let Some(index) = c.iter().position(|z| !(z.0.is_finite() && z.1.is_finite())) {
        return Err(RideError::NonFinite {
            index,
            value: if c[index].0.is_finite() {
                c[index].1
            } else {
                c[index].0
            },
        });
    }
    let ifft = FftPlanner::new().plan_fft_inverse(points);
    let derivative = |p: i32| -> Vec<f64> {
        let mut buf = vec![Complex::new(0.0, 0.0); points];
        for (k, (b, &(re, im))) in buf.iter_mut().zip(c).enumerate() {
            *b = Complex::new(re, im) * Complex::new(0.0, TAU * k as f64 / period).powi(p);
        }
        ifft.process(&mut buf);
        buf.iter().map(|z| z.re).collect()
    };
    Ok([derivative(0), derivative(1), derivative(2)])
}
