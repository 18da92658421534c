//! What each surrogate keeps, exactly or to its stated tolerance, and that a seed fixes it.

use roadchaos_surrogates::{
    Kind, SurrogateError, Twins, multivariate_surrogate, significance, spectrum, surrogate,
    surrogates,
};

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
        Err(SurrogateError::NonFinite {
            channel: 0,
            index: 1,
            ..
        })
    ));
    assert_eq!(
        surrogate(&[1.0, -3e100, 2.0], Kind::Shuffle, 0).unwrap_err(),
        SurrogateError::TooLarge {
            channel: 0,
            index: 1,
            value: -3e100
        }
    );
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

#[test]
fn rank_p_values_count_the_observation_and_the_ties() {
    let nine: Vec<f64> = (1..=9).map(f64::from).collect();
    // in the middle: 5 values at or above 5, 5 at or below
    let s = significance(5.0, &nine).unwrap();
    assert_eq!((s.p_greater, s.p_less, s.p_two_sided), (0.6, 0.6, 1.0));
    assert_eq!((s.count, s.mean, s.std), (9, 5.0, 7.5f64.sqrt()));
    assert_eq!(s.z, Some(0.0));
    // numpy.quantile(range(1, 10), [0.025, 0.05, 0.5, 0.95, 0.975]) = [1.2, 1.4, 5, 8.6, 8.8]
    for (got, want) in s.quantiles.iter().zip([1.2, 1.4, 5.0, 8.6, 8.8]) {
        assert!((got - want).abs() < 1e-12, "{:?}", s.quantiles);
    }
    // above every surrogate: the smallest p-value 9 surrogates give
    let s = significance(10.0, &nine).unwrap();
    assert_eq!((s.p_greater, s.p_less, s.p_two_sided), (0.1, 1.0, 0.2));
    assert!((s.z.unwrap() - 5.0 / 7.5f64.sqrt()).abs() < 1e-15);
    // surrogates that all agree: no z-score, and no rounding noise (a plain mean of nine 0.05
    // is 0.049999999999999996, with a "std" of 7e-18)
    let s = significance(1.0, &[0.05; 9]).unwrap();
    assert_eq!((s.mean, s.std, s.z, s.p_greater), (0.05, 0.0, None, 0.1));
}

#[test]
fn rank_p_values_are_uniform_over_exchangeable_orders() {
    // Under the null hypothesis the observation is equally likely to hold any of the n + 1
    // ranks; placing it at each rank in turn gives each p-value k / (n + 1) exactly once.
    let values = [0.3, 0.1, 0.4, 0.15, 0.9];
    let mut p: Vec<f64> = (0..values.len())
        .map(|i| {
            let mut rest = values.to_vec();
            let observed = rest.remove(i);
            significance(observed, &rest).unwrap().p_greater
        })
        .collect();
    p.sort_by(f64::total_cmp);
    assert_eq!(p, [0.2, 0.4, 0.6, 0.8, 1.0]);
}

#[test]
fn bad_statistics_are_refused_by_value() {
    assert_eq!(significance(1.0, &[]), Err(SurrogateError::NoSurrogates));
    assert!(matches!(
        significance(f64::NAN, &[1.0]),
        Err(SurrogateError::NonFiniteStatistic {
            surrogate: None,
            ..
        })
    ));
    assert_eq!(
        significance(1.0, &[1.0, f64::INFINITY]),
        Err(SurrogateError::NonFiniteStatistic {
            surrogate: Some(1),
            value: f64::INFINITY
        })
    );
}

/// A period-3 orbit of 12 points: points 0, 3, 6, 9 are one state, and so on.
fn orbit() -> Twins {
    let x: Vec<f64> = (0..12).map(|i| (i % 3) as f64).collect();
    Twins::find(x.len(), 1, |i, j| (x[i] - x[j]).abs() <= 0.5)
}

#[test]
fn twins_are_the_points_of_one_state() {
    let t = orbit();
    assert_eq!(t.len(), 12);
    assert_eq!(t.twins_of(4), [1, 7, 10]);
    assert_eq!(t.points_with_twins(), 12);
    // twins closer than 4 in time are not used: point 4 keeps 10 only
    let x: Vec<f64> = (0..12).map(|i| (i % 3) as f64).collect();
    let far = Twins::find(12, 4, |i, j| (x[i] - x[j]).abs() <= 0.5);
    assert_eq!(far.twins_of(4), [10]);
    assert_eq!(far.twins_of(0), [6, 9]);
    // no twins where every point is its own state: a walk runs along the trajectory
    let alone = Twins::find(12, 1, |i, j| i == j);
    assert_eq!(alone.points_with_twins(), 0);
    let walk = alone.surrogate(5);
    assert!(walk.windows(2).all(|w| w[1] == w[0] + 1 || w[0] == 11));
}

#[test]
fn twin_walks_choose_uniformly_among_the_twins() {
    // from a point of state 0 the walk goes on from 0, 3, 6 or 9 with probability 1/4 each
    // (unless it restarts after the last point, 11, which is in state 2)
    let t = orbit();
    let mut next = [0usize; 12];
    for walk in t.surrogates(4000, 9) {
        for w in walk.windows(2) {
            if w[0] % 3 == 0 {
                next[w[1]] += 1;
            }
        }
    }
    let total: usize = next.iter().sum();
    for (k, &c) in next.iter().enumerate() {
        if k % 3 == 1 {
            let sd = (total as f64 * 0.25 * 0.75).sqrt();
            assert!((c as f64 - total as f64 / 4.0).abs() < 4.0 * sd, "{next:?}");
        } else {
            assert_eq!(c, 0, "{next:?}");
        }
    }
    // and the walks are fixed by their seed
    assert_eq!(t.surrogates(3, 9), t.surrogates(3, 9));
    assert_ne!(t.surrogate(1), t.surrogate(2));
}

/// Two channels that move together: the series and a lagged, skewed copy plus its own tone.
fn channels(n: usize) -> (Vec<f64>, Vec<f64>) {
    let a = series(n + 3);
    let b: Vec<f64> = (0..n)
        .map(|i| 0.8 * a[i + 3] + 0.2 * a[i + 3].powi(3) + 0.3 * (0.05 * i as f64).cos())
        .collect();
    (a[..n].to_vec(), b)
}

fn correlation(a: &[f64], b: &[f64]) -> f64 {
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let (ma, mb) = (mean(a), mean(b));
    let cov: f64 = a.iter().zip(b).map(|(x, y)| (x - ma) * (y - mb)).sum();
    let var = |v: &[f64], m: f64| v.iter().map(|x| (x - m) * (x - m)).sum::<f64>();
    cov / (var(a, ma) * var(b, mb)).sqrt()
}

#[test]
fn multivariate_surrogates_keep_the_channels_together() {
    let (a, b) = channels(600);
    let x: [&[f64]; 2] = [&a, &b];
    // shuffles move whole time points: the multiset of (a_t, b_t) pairs is kept
    for kind in [Kind::Shuffle, Kind::BlockShuffle { len: 40 }] {
        let s = multivariate_surrogate(&x, kind, 4).unwrap();
        let pairs = |p: &[f64], q: &[f64]| {
            let mut v: Vec<(u64, u64)> = p
                .iter()
                .zip(q)
                .map(|(p, q)| (p.to_bits(), q.to_bits()))
                .collect();
            v.sort_unstable();
            v
        };
        assert_eq!(
            pairs(&s.channels[0], &s.channels[1]),
            pairs(&a, &b),
            "{kind:?}"
        );
    }
    // one random phase for both channels: the spectrum of every linear combination is kept, so
    // the cross-spectrum is (independent phases would keep only each channel's)
    let s = multivariate_surrogate(&x, Kind::PhaseRandomised, 4).unwrap();
    for (wa, wb) in [(1.0, 0.0), (0.0, 1.0), (1.0, 1.0), (1.0, -2.0)] {
        let mix = |p: &[f64], q: &[f64]| -> Vec<f64> {
            p.iter().zip(q).map(|(p, q)| wa * p + wb * q).collect()
        };
        let (want, got) = (
            spectrum(&mix(&a, &b)),
            spectrum(&mix(&s.channels[0], &s.channels[1])),
        );
        let top = want.iter().copied().fold(0.0, f64::max);
        for (p, q) in want.iter().zip(&got) {
            assert!((p - q).abs() <= 1e-11 * top, "{wa} a + {wb} b: {p} vs {q}");
        }
    }
    // IAAFT: each channel's values exactly, the spectra to the reported error, and the
    // correlation between the channels (0.9 here) near the original's
    let s = multivariate_surrogate(&x, IAAFT, 4).unwrap();
    assert_eq!(sorted(&s.channels[0]), sorted(&a));
    assert_eq!(sorted(&s.channels[1]), sorted(&b));
    assert!(s.spectral_error < 0.05, "{}", s.spectral_error);
    let (want, got) = (
        correlation(&a, &b),
        correlation(&s.channels[0], &s.channels[1]),
    );
    assert!(
        want.abs() > 0.5 && (want - got).abs() < 0.05,
        "correlation {want} vs {got}"
    );
    // one channel of a multivariate call is the univariate surrogate
    let one = multivariate_surrogate(&[&a], IAAFT, 4).unwrap();
    let single = surrogate(&a, IAAFT, 4).unwrap();
    assert_eq!(one.channels[0], single.values);
    // refusals
    assert_eq!(
        multivariate_surrogate(&[], Kind::Shuffle, 0),
        Err(SurrogateError::NoChannels)
    );
    assert_eq!(
        multivariate_surrogate(&[&a, &b[..10]], Kind::Shuffle, 0),
        Err(SurrogateError::ChannelLengths {
            channel: 1,
            len: 10,
            first: 600
        })
    );
}

#[test]
fn resampled_histograms_are_multinomial_draws() {
    use roadchaos_surrogates::resample;
    let population = [0u64, 50, 0, 30, 20];
    let total = 100.0;
    let (size, draws) = (400u64, 2000usize);
    let mut sums = [0f64; 5];
    let mut squares = [0f64; 5];
    for i in 0..draws {
        let s = resample(&population, size, i as u64).unwrap();
        assert_eq!(s.iter().sum::<u64>(), size);
        assert_eq!(
            (s[0], s[2]),
            (0, 0),
            "values that do not occur are never drawn"
        );
        for k in 0..5 {
            sums[k] += s[k] as f64;
            squares[k] += (s[k] as f64).powi(2);
        }
    }
    for k in [1, 3, 4] {
        // each count is binomial(size, p): mean size p, variance size p (1 − p)
        let p = population[k] as f64 / total;
        let mean = sums[k] / draws as f64;
        let var = squares[k] / draws as f64 - mean * mean;
        let sd_of_mean = (size as f64 * p * (1.0 - p) / draws as f64).sqrt();
        assert!(
            (mean - size as f64 * p).abs() < 4.0 * sd_of_mean,
            "bin {k}: mean {mean}"
        );
        let want = size as f64 * p * (1.0 - p);
        assert!(
            (var / want - 1.0).abs() < 0.15,
            "bin {k}: variance {var} against {want}"
        );
    }
    assert_eq!(resample(&population, 10, 3), resample(&population, 10, 3));
    assert_ne!(resample(&population, 10, 3), resample(&population, 10, 4));
    assert_eq!(resample(&[0, 0], 0, 1), Ok(vec![0, 0]));
    assert_eq!(
        resample(&[0, 0], 5, 1),
        Err(SurrogateError::EmptyHistogram { size: 5 })
    );
    assert_eq!(
        resample(&[u64::MAX, 1], 5, 1),
        Err(SurrogateError::HistogramTooLarge)
    );
}
