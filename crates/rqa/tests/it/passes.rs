//! The matrix-free passes: RR(ε) in one pass, the exact ε of a target RR, the diameter, the
//! correlation sum and D2, windowed RQA.

use roadchaos_rqa::{
    Comparison, Engine, Norm, Points, Profile, Progress, RqaError, Settings, Threshold,
    correlation_dimension, correlation_sum, cross_rqa, diameter, epsilon_for_recurrence_rate,
    joint_rqa, recurrence_rates, rqa, windowed_cross_rqa, windowed_joint_rqa, windowed_rqa,
};

/// `n` iterates of the logistic map at r = 4 from `x0` (also the other test files' series).
pub(crate) fn logistic(n: usize, x0: f64) -> Vec<f64> {
    let mut x = x0;
    (0..n)
        .map(|_| {
            x = 4.0 * x * (1.0 - x);
            x
        })
        .collect()
}

/// RR(ε) from the one-pass distance histogram equals RR of full analyses, for every profile.
#[test]
fn rr_curve_equals_full_analyses() {
    let p = Points::delay_embedding(&logistic(700, 0.3), 2, 1).unwrap();
    let eps = [0.3, 0.01, 0.05, 0.1, 0.02];
    for profile in Profile::ALL {
        for norm in [Norm::Euclidean, Norm::Maximum, Norm::Manhattan] {
            let conv = profile.conventions();
            let curve = recurrence_rates(&p, norm, &eps, &conv, &Progress::new()).unwrap();
            for (&e, &rr) in eps.iter().zip(&curve) {
                let a = rqa(
                    &p,
                    &Settings {
                        norm,
                        threshold: Threshold::Fixed(e),
                        conventions: conv,
                    },
                    Engine::MatrixFree,
                    &Progress::new(),
                )
                .unwrap();
                assert_eq!(
                    rr.to_bits(),
                    a.measures.rr.to_bits(),
                    "{profile:?} {norm:?} ε = {e}"
                );
            }
        }
    }
}

/// The selected ε is the smallest with RR ≥ target: a sort of all distances agrees, and RR just
/// below it is under the target.
#[test]
fn epsilon_for_target_rr_is_exact() {
    let p = Points::delay_embedding(&logistic(900, 0.17), 3, 2).unwrap();
    let n = p.len();
    for profile in [
        Profile::Paper,
        Profile::Pyunicorn,
        Profile::RecurrenceAnalysisJl,
    ] {
        let conv = profile.conventions();
        for target in [0.005, 0.01, 0.05, 0.2] {
            let eps =
                epsilon_for_recurrence_rate(&p, Norm::Euclidean, target, &conv, &Progress::new())
                    .unwrap();
            let rr = recurrence_rates(
                &p,
                Norm::Euclidean,
                &[eps, eps.next_down()],
                &conv,
                &Progress::new(),
            )
            .unwrap();
            assert!(
                rr[0] >= target,
                "{profile:?} {target}: RR({eps}) = {}",
                rr[0]
            );
            if conv.comparison == Comparison::LessEqual {
                assert!(rr[1] < target, "{profile:?} {target}: not the smallest ε");
            }
            // against a full sort of the pair distances
            let mut d: Vec<f64> = (0..n)
                .flat_map(|i| {
                    let p = &p;
                    ((i + conv.theiler_rr.max(1))..n).map(move |j| {
                        let (a, b) = (p.point(i), p.point(j));
                        a.iter()
                            .zip(&b)
                            .map(|(x, y)| (x - y).powi(2))
                            .sum::<f64>()
                            .sqrt()
                    })
                })
                .collect();
            d.sort_by(f64::total_cmp);
            let cells = if conv.theiler_rr == 0 {
                (n * n) as f64
            } else {
                ((n - 1) * n) as f64
            };
            let loi = if conv.theiler_rr == 0 { n as f64 } else { 0.0 };
            let q = (((target * cells).ceil() - loi) / 2.0).ceil() as usize;
            let want = d[q - 1];
            let got = if conv.comparison == Comparison::Less {
                eps.next_down()
            } else {
                eps
            };
            assert_eq!(got.to_bits(), want.to_bits(), "{profile:?} {target}");
        }
    }
    let s = Settings {
        threshold: Threshold::RecurrenceRate(0.05),
        ..Settings::new(Norm::Euclidean, 1.0, Profile::Paper)
    };
    let a = rqa(&p, &s, Engine::MatrixFree, &Progress::new()).unwrap();
    assert!(
        a.measures.rr >= 0.05 && a.measures.rr < 0.0501,
        "{}",
        a.measures.rr
    );
}

#[test]
fn diameter_and_relative_thresholds() {
    let p = Points::from_columns(vec![vec![0.0, 3.0, 1.0], vec![0.0, 4.0, 1.0]]).unwrap();
    assert_eq!(diameter(&p, Norm::Euclidean).to_bits(), 5f64.to_bits());
    assert_eq!(diameter(&p, Norm::Maximum).to_bits(), 4f64.to_bits());
    assert_eq!(diameter(&p, Norm::Manhattan).to_bits(), 7f64.to_bits());
    let s = Settings {
        threshold: Threshold::FractionOfDiameter(0.5),
        ..Settings::new(Norm::Euclidean, 1.0, Profile::Paper)
    };
    assert_eq!(
        rqa(&p, &s, Engine::Dense, &Progress::new())
            .unwrap()
            .epsilon
            .to_bits(),
        2.5f64.to_bits()
    );
    // σ of all coordinates pooled: values 0,3,1,0,4,1 → mean 1.5, σ² = 13.5/6
    let s = Settings {
        threshold: Threshold::FractionOfStd(1.0),
        ..s
    };
    let eps = rqa(&p, &s, Engine::Dense, &Progress::new())
        .unwrap()
        .epsilon;
    assert!((eps - (13.5f64 / 6.0).sqrt()).abs() < 1e-15);
    let s = Settings {
        threshold: Threshold::FractionOfStd(-1.0),
        ..s
    };
    assert!(matches!(
        rqa(&p, &s, Engine::Dense, &Progress::new()),
        Err(RqaError::BadThreshold {
            name: "fraction of std",
            ..
        })
    ));
}

/// D2 of points filling a square is 2, of points on a circle 1 (Grassberger-Procaccia scaling).
#[test]
fn correlation_dimension_of_known_sets() {
    let n = 3000;
    // uniform pseudo-random points in the unit square (xorshift, fixed seed)
    let mut s = 0x9E3779B97F4A7C15u64;
    let mut uniform = || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let xs: Vec<f64> = (0..n).map(|_| uniform()).collect();
    let ys: Vec<f64> = (0..n).map(|_| uniform()).collect();
    let square = Points::from_columns(vec![xs, ys]).unwrap();
    let circle = Points::from_columns(vec![
        (0..n).map(|i| (i as f64 * 2.399963).cos()).collect(),
        (0..n).map(|i| (i as f64 * 2.399963).sin()).collect(),
    ])
    .unwrap();
    let eps: Vec<f64> = (0..12).map(|k| 0.01 * 1.3f64.powi(k)).collect();
    for (set, want) in [(&square, 2.0), (&circle, 1.0)] {
        let c = correlation_sum(set, Norm::Maximum, &eps, 1).unwrap();
        let fit = correlation_dimension(&eps, &c, 0.02, 0.1).unwrap();
        assert!(
            (fit.slope - want).abs() < 0.1,
            "D2 = {} (want {want})",
            fit.slope
        );
        assert!(fit.r2 > 0.99);
    }
    assert!(matches!(
        correlation_dimension(&eps, &[0.0; 12], 0.01, 0.1),
        Err(RqaError::BadScalingRegion { points: 0, .. })
    ));
}

/// Windowed RQA equals RQA of each window, and refuses windows that do not fit.
#[test]
fn windowed_equals_per_window() {
    let p = Points::delay_embedding(&logistic(1200, 0.4), 2, 1).unwrap();
    let s = Settings::new(Norm::Euclidean, 0.05, Profile::Paper);
    let w = windowed_rqa(&p, &s, 400, 250, Engine::MatrixFree, &Progress::new()).unwrap();
    assert_eq!(
        w.iter().map(|x| x.start).collect::<Vec<_>>(),
        vec![0, 250, 500, 750]
    );
    for win in &w {
        let direct = rqa(
            &p.slice(win.start, 400),
            &s,
            Engine::Dense,
            &Progress::new(),
        )
        .unwrap();
        assert_eq!(win.analysis, direct);
    }
    assert_eq!(
        windowed_rqa(&p, &s, 0, 1, Engine::Dense, &Progress::new()),
        Err(RqaError::BadWindow {
            window: 0,
            step: 1,
            n: p.len()
        })
    );
    assert!(windowed_rqa(&p, &s, 5000, 1, Engine::Dense, &Progress::new()).is_err());
}

/// Windowed cross and joint recurrence equal `cross_rqa` and `joint_rqa` of each window's two
/// slices (a relative threshold resolved in each window: x's for cross, each its own for
/// joint); cross windows run to the shorter series' end, joint needs equal lengths.
#[test]
fn windowed_cross_and_joint_equal_per_window() {
    let x = Points::delay_embedding(&logistic(1300, 0.4), 2, 1).unwrap();
    let y = Points::delay_embedding(&logistic(1100, 0.7), 2, 1).unwrap();
    let fixed = Settings::new(Norm::Euclidean, 0.05, Profile::Paper);
    let relative = Settings {
        threshold: Threshold::FractionOfStd(0.1),
        ..Settings::new(Norm::Maximum, 1.0, Profile::RecurrenceAnalysisJl)
    };
    let none = Progress::new();
    for s in [fixed, relative] {
        let w = windowed_cross_rqa(&x, &y, &s, 400, 250, Engine::MatrixFree, &none).unwrap();
        let starts: Vec<usize> = w.iter().map(|w| w.start).collect();
        assert_eq!(starts, vec![0, 250, 500]);
        for win in &w {
            let (a, b) = (x.slice(win.start, 400), y.slice(win.start, 400));
            assert_eq!(
                win.analysis,
                cross_rqa(&a, &b, &s, Engine::Dense, &none).unwrap()
            );
        }
        let y2 = Points::delay_embedding(&logistic(1300, 0.7), 2, 1).unwrap();
        let w =
            windowed_joint_rqa(&x, &y2, (&s, &fixed), 400, 300, Engine::MatrixFree, &none).unwrap();
        assert_eq!(w.len(), 3);
        for win in &w {
            let (a, b) = (x.slice(win.start, 400), y2.slice(win.start, 400));
            let direct = joint_rqa(&a, &s, &b, &fixed, Engine::Dense, &none).unwrap();
            assert_eq!(win.analysis, direct);
        }
    }
    assert_eq!(
        windowed_joint_rqa(&x, &y, (&fixed, &fixed), 400, 300, Engine::Dense, &none),
        Err(RqaError::LengthMismatch {
            a: x.len(),
            b: y.len()
        })
    );
    assert!(matches!(
        windowed_cross_rqa(&x, &y, &fixed, 1200, 1, Engine::Dense, &none),
        Err(RqaError::BadWindow { n: 1099, .. })
    ));
}

/// The logistic map at r = 4 is chaotic: its DET lies clearly below a periodic series' 1.
#[test]
fn chaotic_series_has_lower_det() {
    let chaos = Points::delay_embedding(&logistic(2000, 0.3), 2, 1).unwrap();
    let periodic = Points::delay_embedding(
        &(0..2000).map(|i| (i % 7) as f64 / 7.0).collect::<Vec<_>>(),
        2,
        1,
    )
    .unwrap();
    let s = Settings::new(Norm::Euclidean, 0.02, Profile::RecurrenceAnalysisJl);
    let (a, b) = (
        rqa(&chaos, &s, Engine::MatrixFree, &Progress::new()).unwrap(),
        rqa(&periodic, &s, Engine::MatrixFree, &Progress::new()).unwrap(),
    );
    assert_eq!(b.measures.det.to_bits(), 1f64.to_bits());
    assert!(a.measures.det < 0.9, "{}", a.measures.det);
}

/// z-scoring gives every coordinate zero mean and unit spread, and a constant coordinate stays
/// finite (only centred).
#[test]
fn standardized_points() {
    let p = Points::from_columns(vec![vec![1.0, 2.0, 3.0, 6.0], vec![5.0; 4]]).unwrap();
    let z = p.standardized();
    let c = z.coord(0);
    let mean = c.iter().sum::<f64>() / 4.0;
    let var = c.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / 4.0;
    assert!(
        mean.abs() < 1e-15 && (var - 1.0).abs() < 1e-14,
        "{mean} {var}"
    );
    assert!(z.coord(1).iter().all(|&v| v.to_bits() == 0f64.to_bits()));
}

/// The exact ε for a target RR on series with many ties, against a brute-force scan of the
/// sorted pair distances, for every target the matrix can reach and the ones between: the
/// smallest ε whose RR (computed as `rqa` computes it) reaches the target, ε = 0 when the line
/// of identity alone does; both engines give the same analysis at that ε.
#[test]
fn epsilon_for_target_rr_with_ties_is_the_brute_force_one() {
    let series: [Vec<f64>; 3] = [
        vec![0.0, 1.0, 3.0, 7.0, 15.0],
        (0..40).map(|i| ((i * 7) % 5) as f64).collect(),
        (0..33).map(|i| ((i * i) % 4) as f64 * 0.5).collect(),
    ];
    for x in &series {
        let p = Points::from_columns(vec![x.clone()]).unwrap();
        let n = p.len();
        for profile in [
            Profile::Paper,
            Profile::Pyunicorn,
            Profile::RecurrenceAnalysisJl,
        ] {
            let conv = profile.conventions();
            let w = conv.theiler_rr;
            let less = conv.comparison == Comparison::Less;
            let mut d: Vec<f64> = (0..n)
                .flat_map(|i| ((i + w.max(1))..n).map(move |j| (x[i] - x[j]).abs()))
                .collect();
            d.sort_by(f64::total_cmp);
            let loi = if w == 0 { n as u64 } else { 0 };
            let cells = if w == 0 {
                (n * n) as u64
            } else {
                ((n - w) * (n - w + 1)) as u64
            };
            let rate = |count: u64| count as f64 / cells as f64;
            // recurrent pairs at ε under the profile's comparison
            let pairs_at =
                |eps: f64| d.partition_point(|&v| if less { v < eps } else { v <= eps }) as u64;
            // every reachable RR, and a target just below each
            let reachable = (0..=d.len() as u64).map(|q| rate(loi + 2 * q));
            let mut targets: Vec<f64> = reachable
                .flat_map(|r| [r, r - 0.5 / cells as f64])
                .filter(|&t| t > 0.0 && t <= 1.0)
                .collect();
            targets.dedup();
            // about a hundred of them per series and profile, spread over (0, 1]
            let stride = targets.len().div_ceil(100);
            let targets: Vec<f64> = targets.into_iter().step_by(stride).collect();
            for &target in &targets {
                // brute force: the candidates are 0 and every distance (the next double above
                // them with <), the smallest whose RR reaches the target
                let candidates = std::iter::once(0.0)
                    .chain(d.iter().copied())
                    .map(|v| if less { v.next_up() } else { v });
                let want = candidates
                    .filter(|&e| rate(loi + 2 * pairs_at(e)) >= target)
                    .fold(f64::INFINITY, f64::min);
                let got = epsilon_for_recurrence_rate(
                    &p,
                    Norm::Euclidean,
                    target,
                    &conv,
                    &Progress::new(),
                )
                .unwrap();
                assert_eq!(
                    got.to_bits(),
                    want.to_bits(),
                    "{profile:?} {x:?} target {target}"
                );
                let s = Settings {
                    threshold: Threshold::RecurrenceRate(target),
                    ..Settings::new(Norm::Euclidean, 1.0, profile)
                };
                let dense = rqa(&p, &s, Engine::Dense, &Progress::new()).unwrap();
                let free = rqa(&p, &s, Engine::MatrixFree, &Progress::new()).unwrap();
                assert_eq!(dense, free, "{profile:?} target {target}");
                assert!(dense.measures.rr >= target, "{profile:?} target {target}");
            }
        }
    }
    // the example: 0, 1, 3, 7, 15 at RR 0.28 is ε = 1 (not 2), and 0.2 = 5/25 is ε = 0
    let p = Points::from_columns(vec![series[0].clone()]).unwrap();
    let c = Profile::Paper.conventions();
    let eps = |rr: f64| {
        epsilon_for_recurrence_rate(&p, Norm::Euclidean, rr, &c, &Progress::new()).unwrap()
    };
    assert_eq!(eps(0.28).to_bits(), 1.0f64.to_bits());
    assert_eq!(eps(0.2).to_bits(), 0.0f64.to_bits());
}

/// Scales of the data that no threshold can be relative to, and windows that leave no cell,
/// are errors that say so.
#[test]
fn degenerate_scales_and_windows_are_named() {
    let flat = Points::from_columns(vec![vec![2.0; 10]]).unwrap();
    for t in [
        Threshold::FractionOfStd(0.1),
        Threshold::FractionOfDiameter(0.1),
    ] {
        let s = Settings {
            threshold: t,
            ..Settings::new(Norm::Euclidean, 1.0, Profile::Paper)
        };
        let e = rqa(&flat, &s, Engine::MatrixFree, &Progress::new()).unwrap_err();
        assert!(
            matches!(e, RqaError::DegenerateScale { value, .. } if value == 0.0),
            "{e}"
        );
        assert!(e.to_string().contains("all points are equal"), "{e}");
    }
    let huge = Points::from_columns(vec![vec![-1.7e308, 1.7e308, 0.0]]).unwrap();
    let s = Settings {
        threshold: Threshold::FractionOfDiameter(0.1),
        ..Settings::new(Norm::Euclidean, 1.0, Profile::Paper)
    };
    let e = rqa(&huge, &s, Engine::MatrixFree, &Progress::new()).unwrap_err();
    assert!(e.to_string().contains("overflows"), "{e}");
    let mut c = Profile::Paper.conventions();
    c.theiler_rr = 10;
    let e =
        epsilon_for_recurrence_rate(&flat, Norm::Euclidean, 0.5, &c, &Progress::new()).unwrap_err();
    assert_eq!(
        e,
        RqaError::TheilerTooWide {
            name: "theiler_rr",
            window: 10,
            n: 10
        }
    );
    let e = Points::delay_embedding(&[1.0; 4], usize::MAX, 3).unwrap_err();
    assert_eq!(
        e,
        RqaError::EmbeddingOverflow {
            m: usize::MAX,
            tau: 3
        }
    );
}

/// A `Progress` that is read changes nothing (the same analysis as with a fresh one) and ends
/// with `done == total`: the entries of the matrix a cross or joint analysis tests, the windows
/// of a windowed one.
#[test]
fn progress_counts_every_unit_and_changes_nothing() {
    use roadchaos_rqa::{cross_rqa, joint_rqa, windowed_rqa};
    let x = Points::delay_embedding(&logistic(500, 0.3), 2, 1).unwrap();
    let y = Points::delay_embedding(&logistic(420, 0.7), 2, 1).unwrap();
    let z = Points::delay_embedding(&logistic(500, 0.6), 2, 1).unwrap();
    let s = Settings::new(Norm::Euclidean, 0.1, Profile::Paper);
    for engine in [Engine::MatrixFree, Engine::Dense] {
        let p = Progress::new();
        let a = cross_rqa(&x, &y, &s, engine, &p).unwrap();
        assert_eq!(a, cross_rqa(&x, &y, &s, engine, &Progress::new()).unwrap());
        let (done, total) = p.get();
        assert!(total >= 499 * 419, "{engine:?}: {total}");
        assert_eq!(done, total, "{engine:?}");
        let p = Progress::new();
        let a = joint_rqa(&x, &s, &z, &s, engine, &p).unwrap();
        assert_eq!(
            a,
            joint_rqa(&x, &s, &z, &s, engine, &Progress::new()).unwrap()
        );
        let (done, total) = p.get();
        assert!(total > 0, "{engine:?}");
        assert_eq!(done, total, "{engine:?}");
    }
    let p = Progress::new();
    let w = windowed_rqa(&x, &s, 100, 30, Engine::MatrixFree, &p).unwrap();
    assert_eq!(
        w,
        windowed_rqa(&x, &s, 100, 30, Engine::MatrixFree, &Progress::new()).unwrap()
    );
    // starts 0, 30, …, 390: 14 windows of 100 in 499 points
    assert_eq!(w.len(), 14);
    assert_eq!(p.get(), (14, 14));
}

/// The cross matrix is `|x_i − y_j| ≤ ε` cell by cell (the definition, evaluated here), and the
/// joint matrix the cells where both auto-recurrence matrices recur.
#[test]
fn cross_and_joint_matrices_follow_their_definitions() {
    use roadchaos_rqa::{cross_recurrence_matrix, joint_recurrence_matrix, recurrence_matrix};
    let xs = logistic(150, 0.3);
    let ys = logistic(97, 0.8);
    let x = Points::delay_embedding(&xs, 2, 1).unwrap();
    let y = Points::delay_embedding(&ys, 2, 1).unwrap();
    let s = Settings::new(Norm::Euclidean, 0.15, Profile::Paper);
    let (m, eps) = cross_recurrence_matrix(&x, &y, &s).unwrap();
    assert_eq!(eps.to_bits(), 0.15f64.to_bits());
    assert_eq!((m.rows(), m.cols()), (149, 96));
    let mut recurrent = 0;
    for i in 0..149 {
        for j in 0..96 {
            let d = ((xs[i] - ys[j]).powi(2) + (xs[i + 1] - ys[j + 1]).powi(2)).sqrt();
            assert_eq!(m.get(i, j), d <= 0.15, "({i}, {j}): d = {d}");
            recurrent += usize::from(d <= 0.15);
        }
    }
    assert!(recurrent > 100, "a matrix with recurrences: {recurrent}");
    assert!(matches!(
        cross_recurrence_matrix(&x, &Points::delay_embedding(&ys, 3, 1).unwrap(), &s),
        Err(RqaError::DimensionsDiffer { a: 2, b: 3 })
    ));
    let z = Points::delay_embedding(&logistic(150, 0.6), 2, 1).unwrap();
    let sz = Settings::new(Norm::Maximum, 0.3, Profile::Paper);
    let (joint, ex) = joint_recurrence_matrix(&x, &s, &z, &sz).unwrap();
    assert_eq!(ex.to_bits(), 0.15f64.to_bits());
    let (ax, _) = recurrence_matrix(&x, &s).unwrap();
    let (az, _) = recurrence_matrix(&z, &sz).unwrap();
    let mut both = 0;
    for i in 0..149 {
        for j in 0..149 {
            assert_eq!(joint.get(i, j), ax.get(i, j) && az.get(i, j), "({i}, {j})");
            both += usize::from(joint.get(i, j));
        }
    }
    assert!(both > 149, "more than the line of identity: {both}");
    assert!(matches!(
        joint_recurrence_matrix(&x, &s, &y, &s),
        Err(RqaError::LengthMismatch { a: 149, b: 96 })
    ));
}
