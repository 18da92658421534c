//! Surrogates through the Fourier transform: phase randomisation, AAFT, IAAFT.

use std::sync::Arc;

use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlanner};

use crate::MultivariateSurrogate;
use crate::random::Stream;
use crate::shuffle::shuffle;

/// The transforms of one length, planned once (a plan builds its twiddle tables: planning per
/// call cost more than the transform at N = 4096), with their scratch.
struct Fourier {
    forward: Arc<dyn Fft<f64>>,
    inverse: Arc<dyn Fft<f64>>,
    scratch: Vec<Complex<f64>>,
}

impl Fourier {
    fn new(n: usize) -> Self {
        let mut planner = FftPlanner::new();
        let (forward, inverse) = (planner.plan_fft_forward(n), planner.plan_fft_inverse(n));
        let len = forward
            .get_inplace_scratch_len()
            .max(inverse.get_inplace_scratch_len());
        Self {
            forward,
            inverse,
            scratch: vec![Complex::new(0.0, 0.0); len],
        }
    }

    /// The discrete Fourier transform of a real series, `X_k = Σ_t x_t e^{−2πikt/N}`.
    fn forward(&mut self, x: &[f64]) -> Vec<Complex<f64>> {
        let mut v: Vec<Complex<f64>> = x.iter().map(|&r| Complex::new(r, 0.0)).collect();
        self.forward.process_with_scratch(&mut v, &mut self.scratch);
        v
    }

    /// The real part of the inverse transform (`1/N` normalised).
    fn inverse(&mut self, mut v: Vec<Complex<f64>>) -> Vec<f64> {
        let n = v.len();
        self.inverse.process_with_scratch(&mut v, &mut self.scratch);
        v.iter().map(|c| c.re / n as f64).collect()
    }
}

/// The Fourier amplitudes `|X_k|`, `k = 0 … N − 1`, of a real series.
///
/// ```
/// let a = roadchaos_surrogates::spectrum(&[1.0, 0.0, -1.0, 0.0]);
/// assert!((a[1] - 2.0).abs() < 1e-15 && a[0].abs() < 1e-15);
/// ```
pub fn spectrum(x: &[f64]) -> Vec<f64> {
    Fourier::new(x.len())
        .forward(x)
        .iter()
        .map(|c| c.norm())
        .collect()
}

/// `|c|` as `√(re² + im²)`: `hypot` (what `Complex::norm` calls) guards against overflow at
/// a cost that was 39 % of an IAAFT iteration; the inputs are bounded by [`MAX_MAGNITUDE`]
/// (every coefficient is at most `N` times the largest value), so the squares cannot overflow.
fn abs(c: &Complex<f64>) -> f64 {
    c.norm_sqr().sqrt()
}

/// The largest magnitude of a value the Fourier surrogates accept: `N · 1e100` squared stays
/// far below `f64::MAX` for any length that fits in memory.
pub(crate) const MAX_MAGNITUDE: f64 = 1e100;

/// `‖|S| − |X|‖₂ / ‖|X|‖₂` over all frequencies and channels, from the coefficients.
fn coefficient_error(x: &[Vec<Complex<f64>>], s: &[Vec<Complex<f64>>]) -> f64 {
    let (mut norm, mut diff) = (0.0, 0.0);
    for (x, s) in x.iter().zip(s) {
        for (a, b) in x.iter().zip(s) {
            let (a, b) = (abs(a), abs(b));
            norm += a * a;
            diff += (a - b) * (a - b);
        }
    }
    let (norm, diff) = (norm.sqrt(), diff.sqrt());
    if norm > 0.0 { diff / norm } else { diff }
}

/// `‖|S| − |X|‖₂ / ‖|X|‖₂` over all frequencies and channels.
pub(crate) fn spectral_error(x: &[&[f64]], s: &[Vec<f64>]) -> f64 {
    let mut f = Fourier::new(x[0].len());
    let a: Vec<_> = x.iter().map(|c| f.forward(c)).collect();
    let b: Vec<_> = s.iter().map(|c| f.forward(c)).collect();
    coefficient_error(&a, &b)
}

/// The same random phase `ψ_k` added to the Fourier coefficients of every channel on the
/// frequencies `1 … ⌈N/2⌉ − 1`, their mirrors conjugate (a real inverse); the mean (k = 0) and the
/// Nyquist term of an even length kept. Adding one phase to all channels keeps each channel's
/// amplitudes and every cross-spectrum `X_a X_b*` (Prichard & Theiler 1994).
fn randomise_phases(specs: &mut [Vec<Complex<f64>>], rng: &mut Stream) {
    let n = specs[0].len();
    for k in 1..n.div_ceil(2) {
        let turn = Complex::from_polar(1.0, std::f64::consts::TAU * rng.uniform());
        for spec in specs.iter_mut() {
            let c = spec[k] * turn;
            spec[k] = c;
            spec[n - k] = c.conj();
        }
    }
}

pub(crate) fn phase_randomised(x: &[&[f64]], rng: &mut Stream) -> Vec<Vec<f64>> {
    let mut f = Fourier::new(x[0].len());
    let mut specs: Vec<_> = x.iter().map(|c| f.forward(c)).collect();
    randomise_phases(&mut specs, rng);
    specs.into_iter().map(|s| f.inverse(s)).collect()
}

/// The order that sorts `v` (ties by position: a total order, so the unstable sort is
/// deterministic).
fn order(v: &[f64]) -> Vec<usize> {
    // the values beside their positions, sorted in place (no indirect reads while sorting)
    let mut keyed: Vec<(f64, usize)> = v.iter().copied().zip(0..).collect();
    keyed.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    keyed.into_iter().map(|(_, i)| i).collect()
}

/// `sorted` (ascending) placed in the ranks of `target`: the value of rank `r` of `target`'s
/// positions gets the `r`-th smallest of `sorted`.
fn rank_match(sorted: &[f64], target: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; target.len()];
    for (r, i) in order(target).into_iter().enumerate() {
        out[i] = sorted[r];
    }
    out
}

fn sorted(x: &[f64]) -> Vec<f64> {
    let mut s = x.to_vec();
    s.sort_by(f64::total_cmp);
    s
}

/// AAFT per channel: Gaussian values in the channel's ranks (channel by channel), one phase
/// randomisation for all, the channel's values put back in the ranks of the result.
pub(crate) fn aaft(x: &[&[f64]], rng: &mut Stream) -> Vec<Vec<f64>> {
    let gaussian: Vec<Vec<f64>> = x
        .iter()
        .map(|c| {
            let mut g: Vec<f64> = (0..c.len()).map(|_| rng.normal()).collect();
            g.sort_by(f64::total_cmp);
            rank_match(&g, c)
        })
        .collect();
    let refs: Vec<&[f64]> = gaussian.iter().map(Vec::as_slice).collect();
    phase_randomised(&refs, rng)
        .iter()
        .zip(x)
        .map(|(y, c)| rank_match(&sorted(c), y))
        .collect()
}

/// Multivariate IAAFT (Schreiber & Schmitz 2000, Sec. 6.2): from one shuffle of the time
/// indices, alternately impose the amplitudes — each channel's coefficients `X_m(k) e^{iα_k}`,
/// one rotation `α_k = arg Σ_m C_m(k) X_m(k)*` for all channels, the closest to the current
/// coefficients `C_m(k)` that keeps every cross-spectrum (for one channel, the current phases
/// with the original amplitudes) — and the values, channel by channel by rank.
pub(crate) fn iaaft(
    x: &[&[f64]],
    tolerance: f64,
    max_iterations: usize,
    rng: &mut Stream,
) -> MultivariateSurrogate {
    let n = x[0].len();
    let mut f = Fourier::new(n);
    let originals: Vec<Vec<Complex<f64>>> = x.iter().map(|c| f.forward(c)).collect();
    let values: Vec<Vec<f64>> = x.iter().map(|c| sorted(c)).collect();
    let mut s = shuffle(x, rng);
    // the coefficients of the current surrogate: its error, and the next iteration's phases
    let mut current: Vec<Vec<Complex<f64>>> = s.iter().map(|c| f.forward(c)).collect();
    let mut error = coefficient_error(&originals, &current);
    let mut iterations = 0;
    while iterations < max_iterations {
        iterations += 1;
        let turn: Vec<Complex<f64>> = (0..n)
            .map(|k| {
                let dot: Complex<f64> = current
                    .iter()
                    .zip(&originals)
                    .map(|(c, o)| c[k] * o[k].conj())
                    .sum();
                let r = abs(&dot);
                if r > 0.0 {
                    dot / r
                } else {
                    Complex::new(1.0, 0.0)
                }
            })
            .collect();
        let next: Vec<Vec<f64>> = originals
            .iter()
            .zip(&values)
            .map(|(o, v)| {
                let spec: Vec<Complex<f64>> = o.iter().zip(&turn).map(|(o, t)| o * t).collect();
                rank_match(v, &f.inverse(spec))
            })
            .collect();
        // the same values in the same ranks: the ordering has settled
        let settled = next == s;
        s = next;
        current = s.iter().map(|c| f.forward(c)).collect();
        let new_error = coefficient_error(&originals, &current);
        let small_change = (error - new_error).abs() <= tolerance * error.max(f64::MIN_POSITIVE);
        error = new_error;
        if settled || small_change {
            break;
        }
    }
    MultivariateSurrogate {
        channels: s,
        iterations,
        spectral_error: error,
    }
}
