//! Exponents and dimensions from a series (Rosenstein, Kantz, Grassberger-Procaccia) on maps and
//! flows whose values are known.

use proptest::prelude::*;
use roadchaos_rqa::{
    CorrelationSettings, Divergence, DivergenceSettings, Norm, Points, Progress, RqaError,
    ScalingRule, fit_slope, grassberger_procaccia, kantz_divergence, kantz_epsilon,
    rosenstein_divergence,
};

/// The x coordinate of the Hénon map (a = 1.4, b = 0.3) after 1000 transient steps.
fn henon(n: usize) -> Vec<f64> {
    let (mut x, mut y) = (0.1, 0.0);
    let mut out = Vec::with_capacity(n);
    for i in 0..n + 1000 {
        (x, y) = (1.0 - 1.4 * x * x + y, 0.3 * x);
        if i >= 1000 {
            out.push(x);
        }
    }
    out
}

/// The logistic map at r = 4.
fn logistic4(n: usize) -> Vec<f64> {
    let mut x: f64 = 0.1234;
    (0..n + 100)
        .map(|_| {
            x = 4.0 * x * (1.0 - x);
            x
        })
        .skip(100)
        .collect()
}

/// The Lorenz system (σ 10, ρ 28, β 8/3) by RK4 at h = 0.005, sampled every `dt`.
fn lorenz(n: usize, dt: f64) -> [Vec<f64>; 3] {
    let f = |s: [f64; 3]| {
        [
            10.0 * (s[1] - s[0]),
            s[0] * (28.0 - s[2]) - s[1],
            s[0] * s[1] - 8.0 / 3.0 * s[2],
        ]
    };
    let h = 0.005;
    let per = (dt / h).round() as usize;
    let mut s = [1.0, 1.0, 20.0];
    let mut out = [Vec::new(), Vec::new(), Vec::new()];
    for i in 0..(n + 1000) * per {
        let k1 = f(s);
        let k2 = f(std::array::from_fn(|d| s[d] + 0.5 * h * k1[d]));
        let k3 = f(std::array::from_fn(|d| s[d] + 0.5 * h * k2[d]));
        let k4 = f(std::array::from_fn(|d| s[d] + h * k3[d]));
        s = std::array::from_fn(|d| s[d] + h / 6.0 * (k1[d] + 2.0 * k2[d] + 2.0 * k3[d] + k4[d]));
        if i % per == per - 1 && i / per >= 1000 {
            for d in 0..3 {
                out[d].push(s[d]);
            }
        }
    }
    out
}

/// The doubling map's orbit from random bits: `x_n = Σ_k b_{n+k} 2^{−k−1}` (53 bits), exact
/// in floating point; its natural measure is uniform, so `λ₁ = K₂ = ln 2` and `D₂ = 1`.
fn doubling(n: usize) -> Vec<f64> {
    let mut s = 0x2545F4914F6CDD1Du64;
    let bits: Vec<f64> = (0..n + 53)
        .map(|_| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 63) as f64
        })
        .collect();
    (0..n)
        .map(|i| {
            (0..53)
                .map(|k| bits[i + k] * 0.5f64.powi(k as i32 + 1))
                .sum()
        })
        .collect()
}

/// The settings a user gets by default.
fn settings_for(x: &[f64]) -> DivergenceSettings {
    let p = Points::delay_embedding(x, 1, 1).unwrap();
    DivergenceSettings::for_points(&p, Norm::Euclidean).unwrap()
}

/// Kantz's default ε: about ten neighbours per reference.
fn ten_neighbours(p: &Points, s: &DivergenceSettings) -> f64 {
    kantz_epsilon(p, s, 10.0, &Progress::new()).unwrap()
}

/// Both exponents of a series: Rosenstein's and Kantz's, by the default rule.
fn exponents(p: &Points, series: &[f64], dt: f64) -> (f64, f64) {
    let s = settings_for(series);
    let rule = ScalingRule::default();
    let r = rosenstein_divergence(p, &s, &Progress::new()).unwrap();
    let k = kantz_divergence(p, ten_neighbours(p, &s), &s, &Progress::new()).unwrap();
    (
        r.exponent(dt, &rule).unwrap().exponent.unwrap(),
        k.exponent(dt, &rule).unwrap().exponent.unwrap(),
    )
}

fn within(value: f64, want: f64, relative: f64) -> bool {
    (value - want).abs() <= relative * want
}

/// Hénon (λ₁ = 0.419) and the logistic map at r = 4 (λ₁ = ln 2): both methods within 5 %;
/// the doubling map (λ₁ = ln 2) by Rosenstein's. (Kantz's mean distance of a neighbourhood
/// is dominated by the pairs the map's jump at ½ tears apart: 0.742 there.)
#[test]
fn exponents_of_maps() {
    let ln2 = std::f64::consts::LN_2;
    let h = henon(5000);
    let l = logistic4(5000);
    let d = doubling(5000);
    for (name, series, dim, want, smooth) in [
        ("Hénon", &h, 2, 0.419, true),
        ("logistic", &l, 1, ln2, true),
        ("doubling", &d, 1, ln2, false),
    ] {
        let p = Points::delay_embedding(series, dim, 1).unwrap();
        let (r, k) = exponents(&p, series, 1.0);
        assert!(
            within(r, want, 0.05),
            "{name}: Rosenstein λ₁ = {r}, want {want}"
        );
        if smooth {
            assert!(within(k, want, 0.05), "{name}: Kantz λ₁ = {k}, want {want}");
        }
    }
}

/// Lorenz (σ 10, ρ 28, β 8/3; λ₁ = 0.906) from its x coordinate, 2·10⁴ samples 0.01 apart
/// embedded in 3 dimensions with τ = 0.1: Rosenstein within 5 %. (Kantz at ten neighbours per
/// reference gives 0.963, 6 % high: docs/rqa.md.)
#[test]
fn rosenstein_exponent_of_lorenz() {
    let x = &lorenz(20000, 0.01)[0];
    let p = Points::delay_embedding(x, 3, 10).unwrap();
    let s = settings_for(x);
    let r = rosenstein_divergence(&p, &s, &Progress::new()).unwrap();
    let e = r.exponent(0.01, &ScalingRule::default()).unwrap();
    let (lambda, fit) = (e.exponent.unwrap(), e.fit.unwrap());
    assert!(within(lambda, 0.906, 0.05), "λ₁ = {lambda}");
    assert!(fit.r2 > 0.999 && fit.points >= 20, "{fit:?}");
}

/// The curves by brute force: every pair compared, the nearest neighbour the lowest index
/// among equally near ones, the neighbours in ascending order.
fn naive(p: &Points, s: &DivergenceSettings, eps: Option<f64>) -> Divergence {
    let refs = p.len() - s.horizon;
    let dist = |a: usize, b: usize| s.norm.distance(&p.point(a), &p.point(b));
    let mut sums = vec![(0.0, 0usize); s.horizon + 1];
    for i in 0..refs {
        let others = (0..refs).filter(|&j| i.abs_diff(j) >= s.theiler.max(1));
        let mut add = |k: usize, v: f64| {
            if v > 0.0 {
                sums[k].0 += v.ln();
                sums[k].1 += 1;
            }
        };
        match eps {
            None => {
                let mut best: Option<(usize, f64)> = None;
                for j in others {
                    let d = dist(i, j);
                    if d > 0.0 && best.is_none_or(|(_, b)| d < b) {
                        best = Some((j, d));
                    }
                }
                if let Some((j, _)) = best {
                    (0..=s.horizon).for_each(|k| add(k, dist(i + k, j + k)));
                }
            }
            Some(e) => {
                let near: Vec<usize> = others.filter(|&j| dist(i, j) <= e).collect();
                if !near.is_empty() {
                    for k in 0..=s.horizon {
                        let total: f64 = near.iter().map(|&j| dist(i + k, j + k)).sum();
                        add(k, total / near.len() as f64);
                    }
                }
            }
        }
    }
    Divergence {
        curve: sums
            .iter()
            .map(|&(v, n)| if n > 0 { v / n as f64 } else { 0.0 })
            .collect(),
        references: sums.iter().map(|t| t.1).collect(),
    }
}

/// The box-assisted search finds what comparing every pair finds — on a chaotic series, and on
/// points of a coarse grid full of ties and equal distances — in every norm; the sums differ
/// from the brute-force ones only by the order of their additions.
#[test]
fn boxes_find_what_brute_force_finds() {
    let h = henon(1500);
    let grid: Vec<f64> = (0..1500).map(|i| ((i * 7919) % 23) as f64 * 0.5).collect();
    let walk = Points::from_columns(vec![
        grid.clone(),
        (0..1500).map(|i| ((i * 104729) % 17) as f64).collect(),
        (0..1500).map(|i| (i as f64 * 0.01).sin()).collect(),
    ])
    .unwrap();
    let sets = [
        Points::delay_embedding(&h, 2, 1).unwrap(),
        Points::delay_embedding(&grid, 1, 1).unwrap(),
        walk,
    ];
    for p in &sets {
        for norm in [Norm::Euclidean, Norm::Maximum, Norm::Manhattan] {
            let s = DivergenceSettings {
                norm,
                theiler: 3,
                horizon: 12,
            };
            let eps = kantz_epsilon(p, &s, 10.0, &Progress::new()).unwrap_or(0.5);
            for (fast, slow) in [
                (
                    rosenstein_divergence(p, &s, &Progress::new()).unwrap(),
                    naive(p, &s, None),
                ),
                (
                    kantz_divergence(p, eps, &s, &Progress::new()).unwrap(),
                    naive(p, &s, Some(eps)),
                ),
            ] {
                assert_eq!(fast.references, slow.references);
                for (a, b) in fast.curve.iter().zip(&slow.curve) {
                    assert!((a - b).abs() <= 1e-12 * b.abs().max(1.0), "{a} vs {b}");
                }
            }
        }
    }
}

/// The same curves bit for bit with one worker thread and with four.
#[test]
fn divergence_does_not_depend_on_threads() {
    let p = Points::delay_embedding(&henon(3000), 2, 1).unwrap();
    let s = settings_for(p.coord(0));
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| {
            (
                rosenstein_divergence(&p, &s, &Progress::new()).unwrap(),
                kantz_divergence(&p, 0.02, &s, &Progress::new()).unwrap(),
            )
        })
    };
    let (one, four) = (run(1), run(4));
    for (a, b) in [(&one.0, &four.0), (&one.1, &four.1)] {
        let bits = |d: &Divergence| d.curve.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(a), bits(b));
    }
}

/// Hénon (x, m = 2, τ = 1; D₂ ≈ 1.22, Grassberger & Procaccia 1983) and Lorenz (x, m = 4,
/// τ = 0.1; D₂ ≈ 2.05) within 3 %; the doubling map has `D₂ = 1` and `K₂ = ln 2`.
#[test]
fn correlation_dimension_and_entropy() {
    let settings = CorrelationSettings::default();
    let run = |x: &[f64], delay: usize, dims: &[usize], dt: f64| {
        grassberger_procaccia(x, delay, dims, dt, &settings, &Progress::new()).unwrap()
    };
    let h = run(&henon(5000), 1, &[2], 1.0);
    let d2 = h.dimension[0].unwrap().slope;
    assert!(within(d2, 1.22, 0.03), "Hénon D₂ = {d2}");
    let l = run(&lorenz(10000, 0.02)[0], 5, &[4], 0.02);
    let d2 = l.dimension[0].unwrap().slope;
    assert!(within(d2, 2.05, 0.03), "Lorenz D₂ = {d2}");
    let d = run(&doubling(5000), 1, &[1, 2, 3], 1.0);
    for fit in &d.dimension {
        let d2 = fit.unwrap().slope;
        assert!(within(d2, 1.0, 0.03), "doubling map D₂ = {d2}");
    }
    for k2 in &d.entropy {
        let k2 = k2.unwrap();
        assert!(
            within(k2, std::f64::consts::LN_2, 0.05),
            "doubling map K₂ = {k2}"
        );
    }
}

/// The rule finds the straight part of a curve with a transient and a saturation, exactly:
/// a line of slope 0.5 from t = 2 to t = 6, a steeper start and a flat end, cut where the
/// curve reaches 90 % of its rise.
#[test]
fn scaling_rule_finds_the_line() {
    let t: Vec<f64> = (0..=100).map(|k| k as f64 * 0.1).collect();
    let y: Vec<f64> = t
        .iter()
        .map(|&t| {
            if t < 2.0 {
                2.0 * t - 3.0
            } else if t <= 6.0 {
                0.5 * t
            } else {
                3.0
            }
        })
        .collect();
    let fit = fit_slope(&t, &y, &ScalingRule::default()).unwrap();
    assert!((fit.slope - 0.5).abs() < 1e-12, "{fit:?}");
    // from the knee at t = 2 to the saturation cut: 90 % of the rise from −3 to 3, y = 2.4
    assert_eq!((fit.first, fit.last), (20, 48));
    assert!(fit.slope_error < 1e-12 && fit.r2 > 1.0 - 1e-12);
    let flat = vec![1.0; 101];
    assert!(matches!(
        fit_slope(&t, &flat, &ScalingRule::default()),
        Err(RqaError::NoScalingRegion { .. })
    ));
    for bad in [
        ScalingRule {
            tolerance: 0.0,
            ..ScalingRule::default()
        },
        ScalingRule {
            min_points: 2,
            ..ScalingRule::default()
        },
        ScalingRule {
            saturation: 1.5,
            ..ScalingRule::default()
        },
    ] {
        assert!(matches!(
            fit_slope(&t, &y, &bad),
            Err(RqaError::BadScalingRule { .. })
        ));
    }
}

/// Bad arguments are typed errors: a short series, ε ≤ 0, dt ≤ 0, bad dimensions.
#[test]
fn bad_arguments_are_refused() {
    let p = Points::delay_embedding(&henon(100), 2, 1).unwrap();
    let s = DivergenceSettings {
        norm: Norm::Euclidean,
        theiler: 10,
        horizon: 90,
    };
    assert!(matches!(
        rosenstein_divergence(&p, &s, &Progress::new()),
        Err(RqaError::SeriesTooShortFor { needed: 102, .. })
    ));
    let s = DivergenceSettings { horizon: 10, ..s };
    for eps in [0.0, -1.0, f64::NAN] {
        assert!(matches!(
            kantz_divergence(&p, eps, &s, &Progress::new()),
            Err(RqaError::BadThreshold { .. })
        ));
    }
    let d = rosenstein_divergence(&p, &s, &Progress::new()).unwrap();
    assert!(matches!(
        d.exponent(0.0, &ScalingRule::default()),
        Err(RqaError::BadSamplingInterval { .. })
    ));
    let x = henon(500);
    let c = CorrelationSettings::default();
    for dims in [&[][..], &[0], &[3, 2], &[2, 2]] {
        assert!(matches!(
            grassberger_procaccia(&x, 1, dims, 1.0, &c, &Progress::new()),
            Err(RqaError::BadDimensions { .. })
        ));
    }
    assert!(matches!(
        grassberger_procaccia(&x, 1, &[2], f64::INFINITY, &c, &Progress::new()),
        Err(RqaError::BadSamplingInterval { .. })
    ));
}

/// A cancelled progress stops both searches with `Cancelled`.
#[test]
fn divergence_stops_when_cancelled() {
    let p = Points::delay_embedding(&henon(2000), 2, 1).unwrap();
    let s = settings_for(p.coord(0));
    let progress = Progress::new();
    progress.cancel();
    assert!(matches!(
        rosenstein_divergence(&p, &s, &progress),
        Err(RqaError::Cancelled)
    ));
    assert!(matches!(
        kantz_divergence(&p, 0.01, &s, &progress),
        Err(RqaError::Cancelled)
    ));
}

/// The scaling region by brute force: every run of agreeing local slopes (over ±h points) from
/// every start, the longest (the first of equals), before the saturation cut.
fn naive_region(x: &[f64], y: &[f64], rule: &ScalingRule) -> Option<(usize, usize)> {
    let h = (y.len() / 100).max(1);
    let (low, high) = y
        .iter()
        .fold((y[0], y[0]), |(a, b), &v| (a.min(v), b.max(v)));
    let level = low + rule.saturation * (high - low);
    let hi = y
        .iter()
        .position(|&v| v >= level)
        .map_or(y.len(), |p| p + 1);
    let local = |k: usize| (y[k + h] - y[k - h]) / (x[k + h] - x[k - h]);
    let mut best: Option<(usize, usize)> = None;
    for a in h..hi.saturating_sub(h) {
        let mut b = a;
        while b < hi - h {
            let slopes: Vec<f64> = (a..=b).map(local).collect();
            let min = slopes.iter().copied().fold(f64::INFINITY, f64::min);
            let max = slopes.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            if !(min > 0.0 && max <= min * (1.0 + rule.tolerance)) {
                break;
            }
            b += 1;
        }
        let (first, last) = (a - h, b - 1 + h);
        if b > a
            && last - first + 1 >= rule.min_points
            && best.is_none_or(|(f, l)| last - first > l - f)
        {
            best = Some((first, last));
        }
    }
    best
}

proptest! {
    /// The two-pointer search finds the region brute force finds, on random rising curves with
    /// kinks, plateaus and noise.
    #[test]
    fn scaling_region_equals_brute_force(
        steps in proptest::collection::vec((0.0f64..2.0, 1usize..60), 1..8),
        noise in proptest::collection::vec(-0.05f64..0.05, 80),
        tolerance in 0.05f64..0.5,
    ) {
        let mut y = vec![0.0];
        for &(slope, len) in &steps {
            for _ in 0..len {
                let last = *y.last().unwrap();
                y.push(last + slope * (1.0 + noise[y.len() % noise.len()]));
            }
        }
        let x: Vec<f64> = (0..y.len()).map(|k| k as f64 * 0.5).collect();
        let rule = ScalingRule { tolerance, ..ScalingRule::default() };
        let fast = fit_slope(&x, &y, &rule).ok().map(|f| (f.first, f.last));
        prop_assert_eq!(fast, naive_region(&x, &y, &rule));
    }
}
