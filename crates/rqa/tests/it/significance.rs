//! Surrogate tests of the measures: p-values uniform under the null hypothesis, determinism found
//! in a chaotic flow, twin surrogates against the dense matrix, the same numbers on any number
//! of threads.

use crate::series::{lorenz_x, white_noise};
use roadchaos_rqa::surrogates::{Kind, SurrogateError};
use roadchaos_rqa::surrogates::{seed_of, surrogate};
use roadchaos_rqa::{
    Engine, NETWORK_STATISTICS, Norm, Points, Profile, Progress, RqaError, Settings, Statistics,
    SurrogateInput, SurrogateMethod, SurrogateTest, Threshold, network_statistics,
    recurrence_matrix, recurrence_twins, surrogate_test, surrogate_test_with,
};

fn settings(fraction_of_std: f64) -> Settings {
    Settings {
        threshold: Threshold::FractionOfStd(fraction_of_std),
        ..Settings::new(Norm::Euclidean, 1.0, Profile::RecurrenceAnalysisJl)
    }
}

fn test_of(
    x: &[f64],
    dim: usize,
    delay: usize,
    method: SurrogateMethod,
    count: usize,
) -> SurrogateTest {
    surrogate_test(
        SurrogateInput::Series { x, dim, delay },
        method,
        count,
        7,
        &settings(0.3),
        Engine::MatrixFree,
        &Progress::new(),
    )
    .unwrap()
}

/// The Kolmogorov-Smirnov distance of `p`-values from the discrete uniform law of the ranks of
/// `count + 1` exchangeable values, `P(p ≤ k / (count + 1)) = k / (count + 1)`.
fn ks_distance(p: &[f64], count: usize) -> f64 {
    (1..=count + 1)
        .map(|k| {
            let level = k as f64 / (count + 1) as f64;
            let below = p.iter().filter(|&&v| v <= level + 1e-12).count() as f64 / p.len() as f64;
            (below - level).abs()
        })
        .fold(0.0, f64::max)
}

#[test]
fn p_values_of_white_noise_are_uniform() {
    // Under the null hypothesis (an i.i.d. series against its shuffles, which are exchangeable
    // with it) the rank of the observed DET among the 20 values is uniform, so are the p-values.
    // 2000 series: the KS distance exceeds sqrt(ln(2 / α) / (2 · 2000)) = 0.044 with
    // probability α = 1e-3 for a continuous law (less for this discrete one): the seeds are
    // fixed, so this test fails for a correct implementation with probability < 1e-3 over the
    // choice of seeds. A p-value off by one rank (k / (n + 1)) is 0.05 away, and fails.
    let (series, count) = (2000, 19);
    let mut p_det = Vec::new();
    let mut p_lam = Vec::new();
    for s in 0..series {
        let x = white_noise(200, s);
        let t = test_of(&x, 2, 1, SurrogateMethod::Series(Kind::Shuffle), count);
        let sig = t.significance();
        p_det.push(sig[1].1.p_greater);
        p_lam.push(sig[6].1.p_less);
    }
    let bound = ((2.0f64 / 1e-3).ln() / (2.0 * series as f64)).sqrt();
    for (name, p) in [("DET, p_greater", &p_det), ("LAM, p_less", &p_lam)] {
        let d = ks_distance(p, count);
        assert!(d < bound, "{name}: KS distance {d:.3} >= {bound:.3}");
    }
}

#[test]
fn determinism_of_the_lorenz_flow_is_significant_against_iaaft() {
    // IAAFT surrogates keep the values and the spectrum of the series, a linear Gaussian process
    // seen through a static function; the flow's DET exceeds every one of them.
    let x = lorenz_x(1200);
    let iaaft = Kind::Iaaft {
        tolerance: 1e-8,
        max_iterations: 200,
    };
    let t = test_of(&x, 3, 5, SurrogateMethod::Series(iaaft), 19);
    let sig = t.significance();
    let (name, det) = sig[1];
    assert_eq!(name, "DET");
    assert_eq!(
        det.p_greater.to_bits(),
        (1.0f64 / 20.0).to_bits(),
        "{det:?}"
    );
    assert!(det.z.unwrap() > 3.0, "{det:?}");
    // the surrogates report their IAAFT iterations and keep the spectrum to a few per cent
    assert!(t.surrogates.iter().all(|s| s.iterations >= 1));
    assert!(
        t.surrogates
            .iter()
            .all(|s| s.spectral_error.unwrap() < 0.05),
        "{:?}",
        t.surrogates
            .iter()
            .map(|s| s.spectral_error)
            .collect::<Vec<_>>()
    );
    // the values are kept exactly, so the standard deviation and ε are the original's (up to
    // the order of the summation)
    for s in &t.surrogates {
        assert!((s.epsilon / t.observed.epsilon - 1.0).abs() < 1e-14);
    }
}

#[test]
fn twins_are_the_identical_columns_of_the_dense_matrix() {
    // two implementations: hashed columns of the streamed test against the bit-packed matrix's
    // columns compared whole
    let x = lorenz_x(400);
    let p = Points::delay_embedding(&x, 3, 5).unwrap();
    let s = Settings::new(Norm::Maximum, 4.0, Profile::Paper);
    let (m, _) = recurrence_matrix(&p, &s).unwrap();
    let n = p.len();
    let column = |j: usize| (0..n).map(|i| m.get(i, j)).collect::<Vec<bool>>();
    let twins = recurrence_twins(&p, &s, 1).unwrap();
    let mut pairs = 0;
    for i in 0..n {
        let want: Vec<usize> = (0..n)
            .filter(|&j| j != i && column(j) == column(i))
            .collect();
        pairs += want.len();
        assert_eq!(twins.twins_of(i), want, "point {i}");
    }
    assert!(pairs > 0, "no twins at all: the test would check nothing");
    // a walk steps from a point (or one of its twins) to its successor, or restarts after the end
    let walk = twins.surrogate(3);
    for w in walk.windows(2) {
        let from: Vec<usize> = std::iter::once(w[0]).chain(twins.twins_of(w[0])).collect();
        assert!(
            from.contains(&(w[1].wrapping_sub(1))) || from.contains(&(n - 1)),
            "{} -> {}",
            w[0],
            w[1]
        );
    }
}

#[test]
fn twin_surrogates_keep_the_points_and_the_dynamics() {
    let x = lorenz_x(800);
    let p = Points::delay_embedding(&x, 3, 5).unwrap();
    let s = settings(0.3);
    let t = surrogate_test(
        SurrogateInput::Points(&p),
        SurrogateMethod::Twin { min_separation: 3 },
        19,
        11,
        &s,
        Engine::MatrixFree,
        &Progress::new(),
    )
    .unwrap();
    assert!(t.points_with_twins.unwrap() > 0);
    // the twin surrogates are trajectories of the same flow: DET stays near the original's
    // (far above the IAAFT surrogates' of the test above), and they are not the original
    let det = t.significance()[1].1;
    assert!(det.mean > 0.9 * det.observed, "{det:?}");
    assert!(
        t.surrogates
            .iter()
            .any(|r| r.measures != t.observed.measures)
    );
}

#[test]
fn the_same_test_on_one_thread_and_on_two() {
    let x = lorenz_x(500);
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| test_of(&x, 2, 4, SurrogateMethod::Series(Kind::Aaft), 9))
    };
    let (one, two) = (run(1), run(2));
    assert_eq!(one, two);
    // and each surrogate is made again from its own seed, alone
    let again =
        roadchaos_rqa::surrogates::surrogate(&x, Kind::Aaft, one.surrogates[4].seed).unwrap();
    let p = Points::delay_embedding(&again.values, 2, 4).unwrap();
    let a = roadchaos_rqa::rqa(&p, &settings(0.3), Engine::Dense, &Progress::new()).unwrap();
    assert_eq!(a.measures, one.surrogates[4].measures);
}

#[test]
fn bad_tests_are_refused_by_value() {
    let x = white_noise(100, 1);
    let input = SurrogateInput::Series {
        x: &x,
        dim: 2,
        delay: 1,
    };
    let run = |input, method, count| {
        surrogate_test(
            input,
            method,
            count,
            1,
            &settings(0.3),
            Engine::MatrixFree,
            &Progress::new(),
        )
    };
    let shuffle = SurrogateMethod::Series(Kind::Shuffle);
    assert_eq!(run(input, shuffle, 0), Err(RqaError::NoSurrogates));
    assert_eq!(
        run(
            input,
            SurrogateMethod::Series(Kind::BlockShuffle { len: 0 }),
            5
        ),
        Err(RqaError::Surrogate(SurrogateError::BadBlock {
            len: 0,
            n: 100
        }))
    );
    let short = [1.0, 2.0];
    assert!(matches!(
        run(
            SurrogateInput::Series {
                x: &short,
                dim: 3,
                delay: 1
            },
            shuffle,
            5
        ),
        Err(RqaError::TooShort { .. })
    ));
}

#[test]
fn points_get_multivariate_surrogates() {
    // the coordinates of measured points are channels of one multivariate surrogate: a shuffle
    // moves whole points, so the analysis sees the same points in another order
    let x = lorenz_x(300);
    let y: Vec<f64> = x.iter().map(|v| v * v).collect();
    let p = Points::from_columns(vec![x.clone(), y.clone()]).unwrap();
    let t = surrogate_test(
        SurrogateInput::Points(&p),
        SurrogateMethod::Series(Kind::Shuffle),
        5,
        2,
        &settings(0.3),
        Engine::MatrixFree,
        &Progress::new(),
    )
    .unwrap();
    for run in &t.surrogates {
        let made =
            roadchaos_rqa::surrogates::multivariate_surrogate(&[&x, &y], Kind::Shuffle, run.seed)
                .unwrap();
        for (a, b) in made.channels[0].iter().zip(&made.channels[1]) {
            assert_eq!((a * a).to_bits(), b.to_bits(), "a point was split");
        }
        let q = Points::from_columns(made.channels).unwrap();
        let a = roadchaos_rqa::rqa(&q, &settings(0.3), Engine::Dense, &Progress::new()).unwrap();
        assert_eq!(a.measures, run.measures);
        // the same points in another order: the same recurrences
        assert_eq!(a.recurrences, t.observed.recurrences);
    }
}

#[test]
fn statistics_are_tested_at_each_surrogates_resolved_epsilon() {
    // the network statistics of the original and of each surrogate, at the ε its own analysis
    // resolved from --rr: remade here from the seeds, bit for bit
    let x = lorenz_x(600);
    let s = Settings {
        threshold: Threshold::RecurrenceRate(0.05),
        ..Settings::new(Norm::Maximum, 1.0, Profile::Pyunicorn)
    };
    let seen = std::sync::Mutex::new(Vec::new());
    let network = |p: &Points, resolved: &Settings| {
        seen.lock().unwrap().push(resolved.threshold);
        network_statistics(p, resolved, None)
    };
    let stats = Statistics {
        names: &NETWORK_STATISTICS,
        of: &network,
    };
    let kind = Kind::Iaaft {
        tolerance: 1e-8,
        max_iterations: 200,
    };
    let test = surrogate_test_with(
        SurrogateInput::Series {
            x: &x,
            dim: 3,
            delay: 5,
        },
        SurrogateMethod::Series(kind),
        9,
        3,
        &s,
        Engine::MatrixFree,
        Some(stats),
        &Progress::new(),
    )
    .unwrap();
    assert_eq!(test.statistic_names, NETWORK_STATISTICS.map(String::from));
    let fixed = |eps: f64| Settings {
        threshold: Threshold::Fixed(eps),
        ..s
    };
    let p = Points::delay_embedding(&x, 3, 5).unwrap();
    let bits = |v: &[Option<f64>]| v.iter().map(|x| x.map(f64::to_bits)).collect::<Vec<_>>();
    assert_eq!(
        bits(&test.observed_statistics),
        bits(&network_statistics(&p, &fixed(test.observed.epsilon), None).unwrap())
    );
    for (i, run) in test.surrogates.iter().enumerate() {
        let made = surrogate(&x, kind, seed_of(3, i)).unwrap();
        let q = Points::delay_embedding(&made.values, 3, 5).unwrap();
        let want = network_statistics(&q, &s, None).unwrap();
        assert_eq!(bits(&run.statistics), bits(&want), "surrogate {i}");
    }
    // every call had the resolved ε, none the RR target
    let thresholds = seen.into_inner().unwrap();
    assert_eq!(thresholds.len(), 10);
    assert!(thresholds.iter().all(|t| matches!(t, Threshold::Fixed(_))));
    // the Lorenz flow's network is more transitive than any of its IAAFT surrogates'
    let (name, t) = test.statistic_significance()[0];
    assert_eq!(name, "transitivity");
    let t = t.unwrap();
    assert_eq!(t.count, 9);
    assert!(t.p_greater <= 0.1 && t.z.unwrap() > 3.0, "{t:?}");
}
