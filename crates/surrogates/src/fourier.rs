//! MultivariateSurrogate through the Fourier transform: phase randomisation, AAFT, IAAFT.

use rustfft::FftPlanner;
use rustfft::num_complex::Complex;

use crate::MultivariateSurrogate;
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

/// `‖|S| − |X|‖₂ / ‖|X|‖₂` over all frequencies and channels.
pub(crate) fn spectral_error(x: &[&[f64]], s: &[Vec<f64>]) -> f64 {
    let (mut norm, mut diff) = (0.0, 0.0);
    for (x, s) in x.iter().zip(s) {
        let (a, b) = (spectrum(x), spectrum(s));
        norm += a.iter().map(|v| v * v).sum::<f64>();
        diff += a
            .iter()
            .zip(&b)
            .map(|(p, q)| (p - q) * (p - q))
            .sum::<f64>();
    }
    let (norm, diff) = (norm.sqrt(), diff.sqrt());
    if norm > 0.0 { diff / norm } else { diff }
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
    let mut specs: Vec<_> = x.iter().map(|c| forward(c)).collect();
    randomise_phases(&mut specs, rng);
    specs.into_iter().map(inverse).collect()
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
    let originals: Vec<Vec<Complex<f64>>> = x.iter().map(|c| forward(c)).collect();
    let values: Vec<Vec<f64>> = x.iter().map(|c| sorted(c)).collect();
    let mut s = shuffle(x, rng);
    let mut ranks: Vec<Vec<usize>> = s.iter().map(|c| order(c)).collect();
    let mut error = spectral_error(x, &s);
    let mut iterations = 0;
    let n = x[0].len();
    while iterations < max_iterations {
        iterations += 1;
        let current: Vec<Vec<Complex<f64>>> = s.iter().map(|c| forward(c)).collect();
        let turn: Vec<Complex<f64>> = (0..n)
            .map(|k| {
                let dot: Complex<f64> = current
                    .iter()
                    .zip(&originals)
                    .map(|(c, o)| c[k] * o[k].conj())
                    .sum();
                let r = dot.norm();
                if r > 0.0 {
                    dot / r
                } else {
                    Complex::new(1.0, 0.0)
                }
            })
            .collect();
        s = originals
            .iter()
            .zip(&values)
            .map(|(o, v)| {
                let spec: Vec<Complex<f64>> = o.iter().zip(&turn).map(|(o, t)| o * t).collect();
                rank_match(v, &inverse(spec))
            })
            .collect();
        let new_ranks: Vec<Vec<usize>> = s.iter().map(|c| order(c)).collect();
        let new_error = spectral_error(x, &s);
        let settled = new_ranks == ranks;
        let small_change = (error - new_error).abs() <= tolerance * error.max(f64::MIN_POSITIVE);
        ranks = new_ranks;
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
