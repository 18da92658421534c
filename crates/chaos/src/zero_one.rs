//! The Gottwald-Melbourne 0-1 test for chaos.

use crate::ChaosError;

/// The 0-1 test for chaos (Gottwald & Melbourne, SIAM J. Appl. Dyn. Syst. 8, 2009, the
/// "modified mean square displacement" and correlation method): `K ≈ 0` for regular, `K ≈ 1` for
/// chaotic dynamics.
///
/// For each of `n_c` frequencies `c` in `(π/5, 4π/5)` (fixed, evenly spread with a golden-ratio
/// offset so runs are reproducible), the translation variables `p_c(n) = Σ_{j<n} φ_j cos(j c)`,
/// `q_c(n) = Σ_{j<n} φ_j sin(j c)` give the mean square displacement `M_c(n)` for `n ≤ N/10`,
/// from which the oscillatory term `(E φ)² (1 − cos n c)/(1 − cos c)` is removed; `K_c` is the
/// correlation of `n` with it, and `K` the median over `c`.
///
/// **Sampling:** feed one sample per forcing period (or a comparable decorrelation time). An
/// oversampled signal looks locally smooth and gives false positives (a known caveat, e.g. of
/// ChaosTools.jl's `testchaos01`).
///
/// ```
/// let mut x = 0.3;
/// let chaotic: Vec<f64> = (0..2000).map(|_| { x = 4.0 * x * (1.0 - x); x }).collect();
/// assert!(roadchaos_chaos::zero_one_test(&chaotic, 100).unwrap() > 0.9);
/// ```
pub fn zero_one_test(phi: &[f64], n_c: usize) -> Result<f64, ChaosError> {
    let n = phi.len();
    if n < 100 {
        return Err(ChaosError::TooShort { n, needed: 100 });
    }
    if let Some((index, &value)) = phi.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(ChaosError::NonFinite { index, value });
    }
    let mean = phi.iter().sum::<f64>() / n as f64;
    let n_cut = n / 10;
    let golden = 0.5 * (5f64.sqrt() - 1.0);
    let pi = std::f64::consts::PI;
    let mut ks: Vec<f64> = (0..n_c.max(1))
        .map(|k| {
            let frac = (0.5 + k as f64 * golden).fract();
            let c = pi / 5.0 + frac * (3.0 * pi / 5.0);
            let (mut p, mut q) = (Vec::with_capacity(n + 1), Vec::with_capacity(n + 1));
            let (mut ps, mut qs) = (0.0, 0.0);
            p.push(0.0);
            q.push(0.0);
            for (j, &v) in phi.iter().enumerate() {
                let (s, co) = (j as f64 * c).sin_cos();
                ps += v * co;
                qs += v * s;
                p.push(ps);
                q.push(qs);
            }
            let d: Vec<f64> = (1..=n_cut)
                .map(|m| {
                    let len = n - m;
                    let msd = (0..len)
                        .map(|j| (p[j + m] - p[j]).powi(2) + (q[j + m] - q[j]).powi(2))
                        .sum::<f64>()
                        / len as f64;
                    msd - mean * mean * (1.0 - (m as f64 * c).cos()) / (1.0 - c.cos())
                })
                .collect();
            correlation(&(1..=n_cut).map(|m| m as f64).collect::<Vec<_>>(), &d)
        })
        .collect();
    ks.sort_by(f64::total_cmp);
    Ok(ks[ks.len() / 2])
}

fn correlation(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let (mut sxy, mut sxx, mut syy) = (0.0, 0.0, 0.0);
    for (a, b) in x.iter().zip(y) {
        sxy += (a - mx) * (b - my);
        sxx += (a - mx) * (a - mx);
        syy += (b - my) * (b - my);
    }
    if sxx <= 0.0 || syy <= 0.0 {
        0.0
    } else {
        sxy / (sxx * syy).sqrt()
    }
}
