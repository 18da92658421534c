//! The weighting against ISO 2631-1's table and against its own analogue definition; Welch's
//! estimate against known spectra; the comfort numbers against closed forms.

use std::f64::consts::TAU;

use roadchaos_ride::{RideError, Weighting, comfort, periodic_synthesis, welch};

/// ISO 2631-1:1997, Table 3: the `W_k` weighting factors (×1000) at the one-third-octave
/// centre frequencies 0.1 … 80 Hz (band numbers −10 … 19).
const WK_TABLE: [(f64, f64); 30] = [
    (0.1, 31.2),
    (0.125, 48.6),
    (0.16, 79.0),
    (0.2, 121.0),
    (0.25, 182.0),
    (0.315, 263.0),
    (0.4, 352.0),
    (0.5, 418.0),
    (0.63, 459.0),
    (0.8, 477.0),
    (1.0, 482.0),
    (1.25, 484.0),
    (1.6, 494.0),
    (2.0, 531.0),
    (2.5, 631.0),
    (3.15, 804.0),
    (4.0, 967.0),
    (5.0, 1039.0),
    (6.3, 1054.0),
    (8.0, 1036.0),
    (10.0, 988.0),
    (12.5, 902.0),
    (16.0, 768.0),
    (20.0, 636.0),
    (25.0, 513.0),
    (31.5, 405.0),
    (40.0, 314.0),
    (50.0, 246.0),
    (63.0, 186.0),
    (80.0, 132.0),
];

fn db(x: f64) -> f64 {
    20.0 * x.log10()
}

/// The table's factors are the definition's at the nominal frequencies (at the exact centres
/// `10^(n/10)` Hz they differ by up to 0.16 dB, at 0.16 Hz).
#[test]
fn wk_matches_the_standards_table_within_half_a_decibel() {
    let wk = Weighting::wk();
    let mut worst: f64 = 0.0;
    for (f, factor) in WK_TABLE {
        let got = wk.magnitude(f);
        let diff = (db(got) - db(factor / 1000.0)).abs();
        worst = worst.max(diff);
        assert!(diff < 0.5, "{f} Hz: {got} against {}", factor / 1000.0);
    }
    // the table is rounded to three digits: the definition reproduces it far inside 0.5 dB
    assert!(worst < 0.05, "worst {worst} dB");
}

/// The bilinear transform warps frequencies by `(π f / fs)² / 3` (relative): where `W_k` falls
/// steeply (above 12.5 Hz, and −18 dB per octave above 100 Hz) that is up to 0.3 dB at
/// `fs / 10`, and below `fs / 40` under 0.02 dB (measured here: 0.0031, 0.0016, 0.011 and
/// 0.019 dB at the four rates; 0.21, 0.18, 0.27 and 0.84 dB below `fs / 10`).
#[test]
fn bilinear_wk_matches_the_analogue_within_five_hundredths_of_a_decibel_below_fs_over_40() {
    let wk = Weighting::wk();
    for fs in [256.0, 500.0, 1000.0, 4096.0] {
        let d = wk.discretise(fs).unwrap();
        let mut worst: f64 = 0.0;
        let mut f = 0.05;
        while f < fs / 40.0 {
            worst = worst.max((db(d.magnitude(f)) - db(wk.magnitude(f))).abs());
            f *= 1.02;
        }
        assert!(worst < 0.05, "fs {fs} Hz: {worst} dB");
    }
    // the filter's steady response to a sine is the magnitude
    let fs = 500.0;
    let d = wk.discretise(fs).unwrap();
    for f in [0.8, 4.0, 16.0] {
        let n = (60.0 * fs) as usize;
        let x: Vec<f64> = (0..n).map(|i| (TAU * f * i as f64 / fs).sin()).collect();
        let y = d.filter(&x).unwrap();
        let tail = &y[n / 2..];
        let rms = (tail.iter().map(|v| v * v).sum::<f64>() / tail.len() as f64).sqrt();
        assert!(
            (rms * 2f64.sqrt() / d.magnitude(f) - 1.0).abs() < 2e-3,
            "{f} Hz: {} against {}",
            rms * 2f64.sqrt(),
            d.magnitude(f)
        );
    }
}

/// In the frequency domain the weighting is the analogue one at every bin: a sine's steady
/// amplitude is `|W_k(f)|` to 0.1 dB up to `fs / 10` (and beyond).
#[test]
fn frequency_domain_wk_is_the_analogue_one_up_to_fs_over_10() {
    let wk = Weighting::wk();
    let fs = 256.0;
    for f in [0.5, 2.0, 7.0, 12.5, 20.0, 25.6] {
        let n = (40.0 * fs) as usize;
        let x: Vec<f64> = (0..n).map(|i| (TAU * f * i as f64 / fs).sin()).collect();
        let y = wk.weight(&x, fs).unwrap();
        // the middle half: after the start's transient, before the end's
        let mid = &y[n / 4..3 * n / 4];
        let rms = (mid.iter().map(|v| v * v).sum::<f64>() / mid.len() as f64).sqrt();
        let gain = rms * 2f64.sqrt();
        assert!(
            (db(gain) - db(wk.magnitude(f))).abs() < 0.1,
            "{f} Hz: {gain} against {}",
            wk.magnitude(f)
        );
    }
}

#[test]
fn bad_rates_and_samples_are_refused() {
    let wk = Weighting::wk();
    assert!(matches!(
        wk.discretise(200.0),
        Err(RideError::RateTooLow { fs, .. }) if fs.to_bits() == 200f64.to_bits()
    ));
    assert!(matches!(
        wk.discretise(f64::NAN),
        Err(RideError::NotPositive { .. })
    ));
    let d = wk.discretise(500.0).unwrap();
    assert_eq!(
        d.filter(&[0.0, 1.0, f64::INFINITY]),
        Err(RideError::NonFinite {
            index: 2,
            value: f64::INFINITY
        })
    );
    assert!(matches!(
        welch(&[1.0; 10], 0.1, 16),
        Err(RideError::TooShort { .. })
    ));
    assert!(matches!(comfort(&[], 0.1), Err(RideError::TooShort { .. })));
    assert!(matches!(
        wk.weight(&[1.0, f64::NAN], 100.0),
        Err(RideError::NonFinite { index: 1, .. })
    ));
}

/// Uniform numbers from the test's own generator.
fn noise(n: usize, seed: u64) -> Vec<f64> {
    let mut s = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    (0..n)
        .map(|_| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        })
        .collect()
}

#[test]
fn welch_gives_white_noise_a_flat_density_of_twice_its_variance_times_dt() {
    // uniform on [−1/2, 1/2): variance 1/12; one-sided density 2 σ² dt
    let dt = 0.01;
    let x = noise(1 << 18, 3);
    let p = welch(&x, dt, 256).unwrap();
    let want = 2.0 / 12.0 * dt;
    // bin 1 shares the window's main lobe with the removed mean: left out with 0 and Nyquist
    let inner = &p.density[2..p.density.len() - 1];
    let mean = inner.iter().sum::<f64>() / inner.len() as f64;
    assert!((mean / want - 1.0).abs() < 0.01, "{mean} against {want}");
    // each bin scatters as χ² with ν degrees of freedom: relative std √(2/ν)
    let spread =
        (inner.iter().map(|d| (d / want - 1.0).powi(2)).sum::<f64>() / inner.len() as f64).sqrt();
    let expected = (2.0 / p.degrees_of_freedom).sqrt();
    assert!(
        (spread / expected - 1.0).abs() < 0.15,
        "{spread} against {expected}"
    );
    // Parseval: the density integrates to the variance
    let df = p.frequencies[1];
    let total: f64 = p.density.iter().map(|d| d * df).sum();
    assert!((total * 12.0 - 1.0).abs() < 0.01, "{total}");
}

#[test]
fn comfort_of_a_sine_has_its_closed_forms() {
    // A sin(2π t / T0) over 10 whole periods: RMS A/√2, VDV A (3T/8)^(1/4), crest √2
    let (a, dt) = (1.5, 0.001);
    let aw: Vec<f64> = (0..10_000)
        .map(|i| a * (TAU * i as f64 / 1000.0).sin())
        .collect();
    let c = comfort(&aw, dt).unwrap();
    let t: f64 = 10.0;
    assert!((c.rms - a / 2f64.sqrt()).abs() < 1e-12);
    assert!(
        (c.vdv - a * (3.0 * t / 8.0).powf(0.25)).abs() < 1e-9,
        "{}",
        c.vdv
    );
    assert!((c.crest_factor - 2f64.sqrt()).abs() < 1e-12);
    assert!((c.duration - t).abs() < 1e-12);
}

#[test]
fn synthesis_gives_the_signal_and_its_derivatives() {
    // 2 cos(2π 3 s/P + 0.4) − 0.5 sin(2π 7 s/P), P = 12
    let period = 12.0;
    let mut c = vec![(0.0, 0.0); 8];
    c[3] = (2.0 * 0.4f64.cos(), 2.0 * 0.4f64.sin());
    c[7] = (0.0, 0.5);
    let m = 64;
    let [x, dx, ddx] = periodic_synthesis(&c, period, m).unwrap();
    for j in 0..m {
        let s = j as f64 * period / m as f64;
        let (w3, w7) = (TAU * 3.0 / period, TAU * 7.0 / period);
        let want = 2.0 * (w3 * s + 0.4).cos() - 0.5 * (w7 * s).sin();
        let dwant = -2.0 * w3 * (w3 * s + 0.4).sin() - 0.5 * w7 * (w7 * s).cos();
        let ddwant = -2.0 * w3 * w3 * (w3 * s + 0.4).cos() + 0.5 * w7 * w7 * (w7 * s).sin();
        assert!((x[j] - want).abs() < 1e-12, "{j}");
        assert!((dx[j] - dwant).abs() < 1e-11, "{j}");
        assert!((ddx[j] - ddwant).abs() < 1e-10, "{j}");
    }
    // component 7 needs more than 14 points
    assert!(periodic_synthesis(&c, period, 14).is_err());
}
