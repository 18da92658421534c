//! What each surrogate keeps, exactly or to its stated tolerance, and that a seed fixes it.

use roadchaos_surrogates::{Kind, SurrogateError, spectrum, surrogate, surrogates};

/// A noisy oscillation with a skewed distribution (a logistic map added to a sine): its values
/// are not Gaussian, its spectrum is not flat.
fn series(n: usize) -> Vec<f64> {
    let mut z = 0.3;
    (0..n)
        .map(|i| {
            z = 4.0 * z * (1.0 - z);
            (0.17 * i as f64).sin() + 0.4 * z * z
        })
        .collect()
}

fn sorted(v: &[f64]) -> Vec<u64> {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    s.iter().map(|v| v.to_bits()).collect()
}

const IAAFT: Kind = Kind::Iaaft {
    tolerance: 1e-12,
    max_iterations: 1000,
};

#[test]
fn reorderings_keep_the_values_exactly() {
    let x = series(501);
    for kind in [
        Kind::Shuffle,
        Kind::BlockShuffle { len: 25 },
        Kind::Aaft,
        IAAFT,
    ] {
        let s = surrogate(&x, kind, 11).unwrap();
        assert_eq!(sorted(&s.values), sorted(&x), "{kind:?}");
        assert_ne!(s.values, x, "{kind:?} reordered nothing");
    }
}

#[test]
fn block_shuffles_keep_the_blocks() {
    let x: Vec<f64> = (0..103).map(f64::from).collect();
    let s = surrogate(&x, Kind::BlockShuffle { len: 10 }, 5)
        .unwrap()
        .values;
    // every run of consecutive values in the surrogate is a whole block of the original
    let mut starts: Vec<usize> = Vec::new();
    let mut i = 0;
    while i < s.len() {
        let start = s[i] as usize;
        assert_eq!(start % 10, 0, "a block starts inside one: {s:?}");
        let len = if start == 100 { 3 } else { 10 };
        for (k, v) in s[i..i + len].iter().enumerate() {
            assert_eq!(*v as usize, start + k);
        }
        starts.push(start);
        i += len;
    }
    starts.sort_unstable();
    assert_eq!(starts, (0..11).map(|b| 10 * b).collect::<Vec<_>>());
}

#[test]
fn phase_randomisation_keeps_the_spectrum() {
    for n in [512, 501] {
        let x = series(n);
        let s = surrogate(&x, Kind::PhaseRandomised, 3).unwrap();
        let (a, b) = (spectrum(&x), spectrum(&s.values));
        let top = a.iter().copied().fold(0.0, f64::max);
        for (k, (p, q)) in a.iter().zip(&b).enumerate() {
            assert!((p - q).abs() <= 1e-12 * top, "n = {n}, k = {k}: {p} vs {q}");
        }
        assert!(s.spectral_error < 1e-12, "{}", s.spectral_error);
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
        assert!((mean(&x) - mean(&s.values)).abs() < 1e-12);
        // not the series again
        let d: f64 = x.iter().zip(&s.values).map(|(p, q)| (p - q).abs()).sum();
        assert!(d > 1.0, "{d}");
    }
}

#[test]
fn iaaft_approaches_the_spectrum_and_reports_it() {
    let x = series(1024);
    let shuffled = surrogate(&x, Kind::Shuffle, 9).unwrap();
    let aaft = surrogate(&x, Kind::Aaft, 9).unwrap();
    let iaaft = surrogate(&x, IAAFT, 9).unwrap();
    // the shuffle's spectrum is white; AAFT is close; IAAFT closer still
    assert!(shuffled.spectral_error > 0.5, "{}", shuffled.spectral_error);
    assert!(
        iaaft.spectral_error < aaft.spectral_error,
        "{} vs {}",
        iaaft.spectral_error,
        aaft.spectral_error
    );
    assert!(iaaft.spectral_error < 0.1 * shuffled.spectral_error);
    assert!(
        iaaft.iterations >= 2 && iaaft.iterations < 1000,
        "{}",
        iaaft.iterations
    );
    // the reported error is the error of the values returned
    let (a, b) = (spectrum(&x), spectrum(&iaaft.values));
    let norm: f64 = a.iter().map(|v| v * v).sum::<f64>().sqrt();
    let diff: f64 = a
        .iter()
        .zip(&b)
        .map(|(p, q)| (p - q).powi(2))
        .sum::<f64>()
        .sqrt();
    assert!((diff / norm - iaaft.spectral_error).abs() < 1e-12);
    // one iteration is not yet there
    let one = surrogate(
        &x,
        Kind::Iaaft {
            tolerance: 0.0,
            max_iterations: 1,
        },
        9,
    )
    .unwrap();
    assert_eq!(one.iterations, 1);
    assert!(one.spectral_error > iaaft.spectral_error);
}

#[test]
fn seeds_fix_the_surrogates() {
    let x = series(300);
    for kind in [Kind::Shuffle, Kind::PhaseRandomised, Kind::Aaft, IAAFT] {
        let a = surrogate(&x, kind, 1).unwrap();
        assert_eq!(a, surrogate(&x, kind, 1).unwrap(), "{kind:?}");
        assert_ne!(a.values, surrogate(&x, kind, 2).unwrap().values, "{kind:?}");
    }
    // a set: surrogate i is the same whatever the count
    let five = surrogates(&x, Kind::Shuffle, 5, 7).unwrap();
    let three = surrogates(&x, Kind::Shuffle, 3, 7).unwrap();
    assert_eq!(&five[..3], &three[..]);
    assert_ne!(five[0].values, five[1].values);
}

#[test]
fn shuffles_are_uniform_over_permutations() {
    // all 6 orders of 3 values, 60 000 draws: each within 4 standard deviations of 10 000
    let x = [1.0, 2.0, 3.0];
    let mut counts = std::collections::HashMap::new();
    for s in surrogates(&x, Kind::Shuffle, 60_000, 123).unwrap() {
        *counts.entry(sorted_key(&s.values)).or_insert(0usize) += 1;
    }
    assert_eq!(counts.len(), 6);
    let sd = (60_000.0f64 * (1.0 / 6.0) * (5.0 / 6.0)).sqrt();
    for (k, c) in counts {
        assert!((c as f64 - 10_000.0).abs() < 4.0 * sd, "{k:?}: {c}");
    }
}

fn sorted_key(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn bad_inputs_are_refused_by_value() {
    assert_eq!(
        surrogate(&[1.0], Kind::Shuffle, 0).unwrap_err(),
        SurrogateError::TooShort { len: 1 }
    );
    assert!(matches!(
        surrogate(&[1.0, f64::NAN, 2.0], Kind::Aaft, 0),
        Err(SurrogateError::NonFinite { index: 1, .. })
    ));
    assert_eq!(
        surrogate(&[1.0, 2.0], Kind::BlockShuffle { len: 3 }, 0).unwrap_err(),
        SurrogateError::BadBlock { len: 3, n: 2 }
    );
    assert!(matches!(
        surrogate(
            &[1.0, 2.0],
            Kind::Iaaft {
                tolerance: -1.0,
                max_iterations: 5
            },
            0
        ),
        Err(SurrogateError::BadIteration { .. })
    ));
    assert!(matches!(
        surrogate(
            &[1.0, 2.0],
            Kind::Iaaft {
                tolerance: 0.1,
                max_iterations: 0
            },
            0
        ),
        Err(SurrogateError::BadIteration { .. })
    ));
}
