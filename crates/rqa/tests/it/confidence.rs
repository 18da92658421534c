//! The confidence band of windowed RQA: the bootstrap of the pooled line lengths against the
//! delta method's closed form, transitions found and stationary series not, the same numbers
//! on any thread count.

use crate::series::white_noise;
use roadchaos_rqa::{
    Engine, Norm, Points, Profile, Progress, RqaError, Settings, Window, line_bootstrap,
    windowed_rqa,
};

fn logistic(n: usize, z0: f64) -> Vec<f64> {
    let mut z = z0;
    (0..n)
        .map(|_| {
            z = 4.0 * z * (1.0 - z);
            z
        })
        .collect()
}

fn windows_of(x: &[f64], window: usize, step: usize) -> (Vec<Window>, Settings) {
    let p = Points::delay_embedding(x, 2, 1).unwrap();
    let s = Settings::new(Norm::Euclidean, 0.05, Profile::RecurrenceAnalysisJl);
    (
        windowed_rqa(&p, &s, window, step, Engine::MatrixFree, &Progress::new()).unwrap(),
        s,
    )
}

#[test]
fn the_spread_of_det_is_the_delta_methods() {
    // n lines drawn from the pool with probabilities p_l: DET = Σ_{l≥2} l n_l / Σ l n_l has
    // variance ≈ E[l² (1{l≥2} − DET₀)²] / (n E[l]²) (the delta method for a ratio), DET₀ the
    // pool's DET
    let (windows, s) = windows_of(&logistic(4000, 0.3), 500, 250);
    let band = line_bootstrap(&windows, &s.conventions, 3000, 7).unwrap();
    let mut pool = vec![0u64; windows[0].analysis.histograms.diagonal.len()];
    for w in &windows {
        for (p, c) in pool.iter_mut().zip(&w.analysis.histograms.diagonal) {
            *p += c;
        }
    }
    let total = pool.iter().sum::<u64>() as f64;
    let moment = |f: &dyn Fn(f64) -> f64| {
        pool.iter()
            .enumerate()
            .map(|(l, &c)| c as f64 * f(l as f64))
            .sum::<f64>()
            / total
    };
    let mean_len = moment(&|l| l);
    let det0 = moment(&|l| if l >= 2.0 { l } else { 0.0 }) / mean_len;
    let n = band.lines[0] as f64;
    let var = moment(&|l| l * l * ((if l >= 2.0 { 1.0 } else { 0.0 }) - det0).powi(2))
        / (n * mean_len * mean_len);
    let (name, det) = &band.values()[0];
    assert_eq!(*name, "DET");
    let m = det.iter().sum::<f64>() / det.len() as f64;
    let sd = (det.iter().map(|d| (d - m).powi(2)).sum::<f64>() / (det.len() - 1) as f64).sqrt();
    assert!(
        (sd / var.sqrt() - 1.0).abs() < 0.1,
        "bootstrap std {sd}, delta method {}",
        var.sqrt()
    );
    assert!(
        (m - det0).abs() < 4.0 * sd / (det.len() as f64).sqrt() + 0.01 * sd,
        "mean {m} against {det0}"
    );
    assert!(n > 100.0, "{n} lines per window");
}

#[test]
fn a_transition_leaves_the_band_and_stationary_windows_stay() {
    // chaos, then a period-5 orbit with noise: every window of either half leaves the pooled
    // band, while windows of chaos alone lie in their own band
    let mut x = logistic(2500, 0.3);
    let noise = white_noise(2500, 5);
    x.extend((0..2500).map(|i| (i % 5) as f64 / 5.0 + 0.02 * noise[i]));
    let (windows, s) = windows_of(&x, 500, 500);
    let band = line_bootstrap(&windows, &s.conventions, 999, 3).unwrap();
    for w in &windows {
        let (_, det) = band.significance(w)[0];
        assert!(det.p_two_sided <= 0.01, "window at {}: {det:?}", w.start);
    }
    let (windows, s) = windows_of(&logistic(5000, 0.2), 500, 500);
    let band = line_bootstrap(&windows, &s.conventions, 999, 3).unwrap();
    let outside = windows
        .iter()
        .filter(|w| band.significance(w)[0].1.p_two_sided < 0.05)
        .count();
    assert!(
        outside <= 2,
        "{outside} of {} stationary windows outside",
        windows.len()
    );
}

#[test]
fn the_band_is_the_same_on_one_and_two_threads() {
    let (windows, s) = windows_of(&logistic(3000, 0.4), 400, 200);
    let on = |threads| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| line_bootstrap(&windows, &s.conventions, 300, 9).unwrap())
    };
    assert_eq!(on(1), on(2));
}

#[test]
fn bad_bands_are_refused() {
    let (windows, s) = windows_of(&logistic(1000, 0.4), 400, 200);
    assert_eq!(
        line_bootstrap(&[], &s.conventions, 10, 1),
        Err(RqaError::NoWindows)
    );
    assert_eq!(
        line_bootstrap(&windows, &s.conventions, 0, 1),
        Err(RqaError::NoDraws)
    );
    let (other, _) = windows_of(&logistic(1000, 0.4), 300, 200);
    let mixed = [windows[0].clone(), other[0].clone()];
    assert_eq!(
        line_bootstrap(&mixed, &s.conventions, 10, 1),
        Err(RqaError::WindowsDiffer {
            first: 400,
            other: 300
        })
    );
}
