//! Choosing the embedding: the curves in closed form where there is one, the delays and
//! dimensions of systems whose dimension is known, and the refusals.

use roadchaos_rqa::{
    DelayRule, FalseNeighbourSettings, RqaError, autocorrelation, cao, choose_delay,
    choose_dimension, dimension_by_cao, dimension_by_false_neighbours, false_nearest_neighbours,
    first_at_or_below, first_minimum, mutual_information,
};

use crate::series::{henon_x, lorenz_x, white_noise};

fn sine(n: usize, period: f64) -> Vec<f64> {
    (0..n)
        .map(|t| (std::f64::consts::TAU * t as f64 / period).sin())
        .collect()
}

#[test]
fn autocorrelation_is_the_biased_estimator() {
    // x = 1 … 5: deviations −2 … 2, Σ d² = 10; r(1) = (2 + 0 + 0 + 2)/10, r(2) = (0 − 1 + 0)/10
    let r = autocorrelation(&[1.0, 2.0, 3.0, 4.0, 5.0], 2).unwrap();
    assert_eq!(r[0].to_bits(), 1f64.to_bits());
    assert!(
        (r[1] - 0.4).abs() < 1e-15 && (r[2] + 0.1).abs() < 1e-15,
        "{r:?}"
    );
    // a sine: r(τ) = (1 − τ/N) cos(2πτ/P) up to the ends' terms; the first zero a quarter
    // period on
    let (n, p) = (4000, 40.0);
    let r = autocorrelation(&sine(n, p), 30).unwrap();
    for (lag, v) in r.iter().enumerate() {
        let want = (1.0 - lag as f64 / n as f64) * (std::f64::consts::TAU * lag as f64 / p).cos();
        assert!((v - want).abs() < 2e-3, "lag {lag}: {v} vs {want}");
    }
    assert!(matches!(first_at_or_below(&r, 0.0), Some(10 | 11)));
}

/// The auto mutual information written out with a map of pair counts (another code than the
/// crate's bin arrays).
fn mutual_by_map(x: &[f64], lag: usize, bins: usize) -> f64 {
    use std::collections::HashMap;
    let lo = x.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = x.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let bin = |v: f64| (((v - lo) / (hi - lo) * bins as f64) as usize).min(bins - 1);
    let mut joint: HashMap<(usize, usize), f64> = HashMap::new();
    let (mut a, mut b): (HashMap<usize, f64>, HashMap<usize, f64>) = Default::default();
    let n = (x.len() - lag) as f64;
    for t in 0..x.len() - lag {
        let (p, q) = (bin(x[t]), bin(x[t + lag]));
        *joint.entry((p, q)).or_default() += 1.0 / n;
        *a.entry(p).or_default() += 1.0 / n;
        *b.entry(q).or_default() += 1.0 / n;
    }
    joint
        .iter()
        .map(|(&(p, q), &pq)| pq * (pq / (a[&p] * b[&q])).ln())
        .sum()
}

#[test]
fn mutual_information_is_the_binned_definition() {
    // a staircase over 16 levels: every bin equally full, so I(0) = ln 16; each value fixes the
    // next, so I(1) = ln 16 too, but for the one sample of one level the 1599 pairs leave out
    let stairs: Vec<f64> = (0..1600).map(|t| (t % 16) as f64).collect();
    let i = mutual_information(&stairs, 2, 16).unwrap();
    assert!((i[0] - 16f64.ln()).abs() < 1e-12, "{i:?}");
    assert!((i[1] - 16f64.ln()).abs() < 1e-5 && i[1] < i[0], "{i:?}");
    // the logistic map against the map-based code
    let mut z = 0.3;
    let x: Vec<f64> = (0..3000)
        .map(|_| {
            z = 3.9 * z * (1.0 - z);
            z
        })
        .collect();
    let i = mutual_information(&x, 6, 12).unwrap();
    for (lag, v) in i.iter().enumerate() {
        let want = mutual_by_map(&x, lag, 12);
        assert!((v - want).abs() < 1e-12, "lag {lag}: {v} vs {want}");
    }
    // independent samples share almost nothing: the bias (B − 1)² / 2N = 0.0011
    let noise = white_noise(100_000, 3);
    let i = mutual_information(&noise, 3, 16).unwrap();
    assert!(i[1..].iter().all(|&v| v < 0.005), "{i:?}");
}

#[test]
fn the_delay_of_the_lorenz_flow_is_its_mutual_information_minimum() {
    // sampled every 0.03: the first minimum near 0.15 time units, before the autocorrelation's
    // first zero (the customary observation: the mutual information decorrelates sooner)
    let x = lorenz_x(4000);
    let i = mutual_information(&x, 40, 16).unwrap();
    let r = autocorrelation(&x, 40).unwrap();
    let (tau, zero) = (first_minimum(&i).unwrap(), first_at_or_below(&r, 0.0));
    assert!((4..=7).contains(&tau), "{tau}: {i:?}");
    assert!(zero.is_none_or(|z| z > tau), "{zero:?} {tau}");
    assert_eq!(first_minimum(&[3.0, 2.0, 1.0]), None);
    assert_eq!(first_minimum(&[3.0, 2.0, 2.0, 1.0]), Some(1));
}

#[test]
fn false_neighbours_find_the_dimension_of_known_systems() {
    let s = FalseNeighbourSettings::default();
    // the Hénon map lives in two delay coordinates
    let f = false_nearest_neighbours(&henon_x(2000), 1, 4, &s).unwrap();
    assert!(f[0] > 0.3, "{f:?}");
    assert_eq!(dimension_by_false_neighbours(&f, 0.01), Some(2), "{f:?}");
    // the Lorenz flow in three, at the first minimum of its mutual information
    let x = lorenz_x(3000);
    let delay = first_minimum(&mutual_information(&x, 40, 16).unwrap()).unwrap();
    let f = false_nearest_neighbours(&x, delay, 5, &s).unwrap();
    assert_eq!(
        dimension_by_false_neighbours(&f, 0.01),
        Some(3),
        "delay {delay}: {f:?}"
    );
    // noise fills every dimension: no fraction falls to 1 %
    let f = false_nearest_neighbours(&white_noise(1000, 5), 1, 5, &s).unwrap();
    assert_eq!(dimension_by_false_neighbours(&f, 0.01), None, "{f:?}");
}

#[test]
fn cao_separates_determinism_from_noise() {
    let c = cao(&henon_x(2000), 1, 5, 0).unwrap();
    assert_eq!(dimension_by_cao(&c.e1, 0.9), Some(2), "{c:?}");
    // E2 departs from 1 for deterministic data, stays at 1 for random data
    assert!(c.e2.iter().any(|&e| (e - 1.0).abs() > 0.2), "{c:?}");
    let c = cao(&white_noise(2000, 9), 1, 5, 0).unwrap();
    assert!(c.e2.iter().all(|&e| (e - 1.0).abs() < 0.1), "{c:?}");
}

#[test]
fn bad_series_are_refused_by_value() {
    assert_eq!(
        autocorrelation(&[2.0; 10], 3),
        Err(RqaError::ConstantSeries)
    );
    assert_eq!(
        mutual_information(&[1.0, 2.0, 3.0], 5, 8),
        Err(RqaError::SeriesTooShortFor { n: 3, needed: 7 })
    );
    assert_eq!(
        mutual_information(&[1.0, 2.0, 3.0, 4.0], 1, 1),
        Err(RqaError::BadBins { bins: 1 })
    );
    assert!(matches!(
        false_nearest_neighbours(
            &[1.0, f64::NAN, 2.0, 0.0],
            1,
            1,
            &FalseNeighbourSettings::default()
        ),
        Err(RqaError::NonFinite { index: 1, .. })
    ));
    assert_eq!(cao(&[0.5; 40], 1, 3, 0), Err(RqaError::ConstantSeries));
    assert_eq!(
        cao(&henon_x(50), 0, 3, 0),
        Err(RqaError::BadEmbedding { m: 4, tau: 0 })
    );
    assert!(matches!(
        cao(&henon_x(50), 10, 5, 0),
        Err(RqaError::SeriesTooShortFor { n: 50, .. })
    ));
}

#[test]
fn the_choices_follow_their_rules_and_say_when_they_cannot() {
    let s = FalseNeighbourSettings::default();
    // the Lorenz flow: the mutual information's minimum, then three dimensions at that delay,
    // searched on the first 1500 samples
    let x = lorenz_x(3000);
    let c = choose_delay(&x, 40, 16).unwrap();
    assert_eq!(c.rule, DelayRule::MutualInformationMinimum);
    assert_eq!(Some(c.delay), first_minimum(&c.mutual_information));
    let delay = c.delay;
    let d = choose_dimension(&x, delay, 6, 0.01, 1500, &s).unwrap();
    assert_eq!((d.dim, d.samples), (3, 1500));
    assert_eq!(
        d.false_neighbours,
        false_nearest_neighbours(&x[..1500], delay, 6, &s).unwrap()
    );
    // noise: no dimension, and the error names the fewest false neighbours found
    match choose_dimension(&white_noise(600, 2), 1, 4, 0.01, 600, &s) {
        Err(RqaError::NoDimension {
            max_dim: 4,
            smallest,
            ..
        }) => assert!(smallest > 0.01),
        other => panic!("{other:?}"),
    }
    // a ramp neither has a minimum of its mutual information within 5 lags (its bins are 31
    // samples wide) nor decorrelates
    let ramp: Vec<f64> = (0..500).map(f64::from).collect();
    assert_eq!(
        choose_delay(&ramp, 5, 16),
        Err(RqaError::NoDelay { max_lag: 5 })
    );
    // the logistic map at r = 4: the mutual information falls to the noise floor within a few
    // lags (a bit per step) and then dips by chance (its first minimum lies there, at a lag
    // of no meaning); the autocorrelation is 0 at lag 1: a map's natural delay, 1
    let mut z = 0.3;
    let logistic: Vec<f64> = (0..2000)
        .map(|_| {
            z = 4.0 * z * (1.0 - z);
            z
        })
        .collect();
    let c = choose_delay(&logistic, 200, 16).unwrap();
    assert_eq!((c.delay, c.rule), (1, DelayRule::AutocorrelationOneOverE));
    let floor = roadchaos_rqa::mutual_information_floor(16, 1800);
    let t = first_minimum(&c.mutual_information).expect("a minimum in the fluctuations");
    assert!(
        t > 1 && c.mutual_information[t] <= floor,
        "{t}: {}",
        c.mutual_information[t]
    );
    // an AR(1) process x_t = 0.8 x_{t−1} + e_t: its mutual information only falls, and its
    // autocorrelation 0.8^τ reaches 1/e at τ = 5 (0.8⁴ = 0.41, 0.8⁵ = 0.33): the 1/e rule
    let mut v = 0.0;
    let ar: Vec<f64> = white_noise(100_000, 4)
        .into_iter()
        .map(|e| {
            v = 0.8 * v + e - 0.5;
            v
        })
        .collect();
    let c = choose_delay(&ar, 8, 16).unwrap();
    assert_eq!(
        (c.delay, c.rule),
        (5, DelayRule::AutocorrelationOneOverE),
        "{c:?}"
    );
}
