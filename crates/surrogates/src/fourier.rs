//! Surrogates through the Fourier transform: phase randomisation, AAFT, IAAFT.

use rustfft::FftPlanner;
use rustfft::num_complex::Complex;

use crate::Surrogate;
use crate::random::Stream;
use crate::shuffle::shuffle;

/// The discrete Fourier transform of a real series, `X_k = Σ_t x_t e^{−2πikt/N}`.
fn forward(x: &[f64]) -> Vec<Complex<f64>> {
    let mut v: Vec<Complex<f64>> = x.iter().map(|&r| Complex::new(r, 0.0)).collect();
    FftPlanner::new().plan_fft_forward(v.len()).process(&mut v);
    v
}

/// The real part of the inverse transform (`1/N` normalised).
fn inverse(mut v: Vec<Complex<f64>>) -> Vec<f64> {
    let n = v.len();
    FftPlanner::new().plan_fft_inverse(n).process(&mut v);
    v.iter().map(|c| c.re / n as f64).collect()
}

/// The Fourier amplitudes `|X_k|`, `k = 0 … N − 1`, of a real series.
///
/// ```
/// let a = roadchaos_surrogates::spectrum(&[1.0, 0.0, -1.0, 0.0]);
/// assert!((a[1] - 2.0).abs() < 1e-15 && a[0].abs() < 1e-15);
/// ```
pub fn spectrum(x: &[f64]) -> Vec<f64> {
    forward(x).iter().map(|c| c.norm()).collect()
}

/// `‖|S| − |X|‖₂ / ‖|X|‖₂` over all frequencies.
pub(crate) fn spectral_error(x: &[f64], s: &[f64]) -> f64 {
    let (a, b) = (spectrum(x), spectrum(s));
    let norm: f64 = a.iter().map(|v| v * v).sum::<f64>().sqrt();
    let diff: f64 = a
        .iter()
        .zip(&b)
        .map(|(p, q)| (p - q) * (p - q))
        .sum::<f64>()
        .sqrt();
    if norm > 0.0 { diff / norm } else { diff }
}

/// Random phases on the frequencies `1 … ⌈N/2⌉ − 1`, their mirrors conjugate (a real inverse);
/// the mean (k = 0) and the Nyquist term of an even length kept.
fn randomise_phases(spec: &mut [Complex<f64>], rng: &mut Stream) {
    let n = spec.len();
    for k in 1..n.div_ceil(2) {
        let phase = std::f64::consts::TAU * rng.uniform();
        let c = Complex::from_polar(spec[k].norm(), phase);
        spec[k] = c;
        spec[n - k] = c.conj();
    }
}

pub(crate) fn phase_randomised(x: &[f64], rng: &mut Stream) -> Vec<f64> {
    let mut spec = forward(x);
    randomise_phases(&mut spec, rng);
    inverse(spec)
}

/// The order that sorts `v` (ties by position, so deterministic).
fn order(v: &[f64]) -> Vec<usize> {
    let mut idx: Vec<usize> = (0..v.len()).collect();
    idx.sort_by(|&a, &b| v[a].total_cmp(&v[b]).then(a.cmp(&b)));
    idx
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

pub(crate) fn aaft(x: &[f64], rng: &mut Stream) -> Vec<f64> {
    let mut gauss: Vec<f64> = (0..x.len()).map(|_| rng.normal()).collect();
    gauss.sort_by(f64::total_cmp);
    let y = rank_match(&gauss, x);
    let y = phase_randomised(&y, rng);
    rank_match(&sorted(x), &y)
}

pub(crate) fn iaaft(
    x: &[f64],
    tolerance: f64,
    max_iterations: usize,
    rng: &mut Stream,
) -> Surrogate {
    let amplitudes = spectrum(x);
    let values = sorted(x);
    let mut s = shuffle(x, rng);
    let mut ranks = order(&s);
    let mut error = spectral_error(x, &s);
    let mut iterations = 0;
    while iterations < max_iterations {
        iterations += 1;
        // impose the amplitudes, keep the phases
        let spec: Vec<Complex<f64>> = forward(&s)
            .iter()
            .zip(&amplitudes)
            .map(|(c, &a)| {
                let r = c.norm();
                if r > 0.0 {
                    c * (a / r)
                } else {
                    Complex::new(a, 0.0)
                }
            })
            .collect();
        // impose the values, by rank
        s = rank_match(&values, &inverse(spec));
        let new_ranks = order(&s);
        let new_error = spectral_error(x, &s);
        let settled = new_ranks == ranks;
        let small_change = (error - new_error).abs() <= tolerance * error.max(f64::MIN_POSITIVE);
        ranks = new_ranks;
        error = new_error;
        if settled || small_change {
            break;
        }
    }
    Surrogate {
        values: s,
        iterations,
        spectral_error: error,
    }
}
