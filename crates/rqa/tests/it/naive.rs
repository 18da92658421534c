//! A deliberately naive O(N²)-memory reference, written from the definitions in the docs, against
//! both engines; hand-checked small matrices; proptest over random series and conventions.

use proptest::prelude::*;
use roadchaos_rqa::{
    Border, Comparison, Conventions, Engine, EntropyLines, Norm, Points, Profile, Progress,
    RqaError, Settings, Threshold, cross_rqa, joint_rqa, recurrence_matrix, rqa,
};

fn dist(a: &[f64], b: &[f64], norm: Norm) -> f64 {
    let d = a.iter().zip(b).map(|(x, y)| (x - y).abs());
    match norm {
        Norm::Euclidean => d.map(|v| v * v).sum::<f64>().sqrt(),
        Norm::Maximum => d.fold(0.0, f64::max),
        Norm::Manhattan => d.sum(),
    }
}

struct Naive {
    rr: f64,
    diag: Vec<u64>,
    vert: Vec<u64>,
    white: Vec<u64>,
    /// RecurrenceAnalysis.jl's `trend` (v2), transcribed: its `tau_recurrence` over the largest
    /// square, `_trend` with `a = 1 + theiler`, `b = n − border` (1-based).
    trend: f64,
}

/// RecurrenceAnalysis.jl's TREND of the matrix `m` (the largest square of it).
fn naive_trend(m: &[Vec<bool>], theiler: usize, border: usize) -> f64 {
    let n = m.len().min(m[0].len());
    // rr_τ[d + 1] (1-based) is the recurrence rate of the diagonals ±d
    let mut rr_tau = vec![0.0f64; n];
    for col in 0..n {
        for (r, row) in m.iter().enumerate().take(n) {
            if row[col] {
                let d = r.abs_diff(col);
                rr_tau[d] += if d == 0 { 1.0 } else { 0.5 } / (n - d) as f64;
            }
        }
    }
    let (a, b) = (1 + theiler, n as isize - border as isize);
    if b - (a as isize) + 1 < 2 {
        return 0.0;
    }
    let range = |d: usize| rr_tau[d - 1];
    let b = b as usize;
    let mean = (a..=b).map(range).sum::<f64>() / (b - a + 1) as f64;
    let (mut num, mut den) = (0.0, 0.0);
    for d in a..=b {
        let delta = d as f64 - b as f64 / 2.0;
        num += delta * (range(d) - mean);
        den += delta * delta;
    }
    1000.0 * num / den
}

/// TREND agrees with the reference to rounding (the two sum the rates differently).
fn close(got: f64, want: f64) -> bool {
    (got - want).abs() <= 1e-9 * want.abs().max(1.0)
}

fn runs(cells: &[bool], hist: &mut [u64], white: Option<(&mut [u64], Border)>, border: Border) {
    let n = cells.len();
    let mut i = 0;
    let mut white = white;
    while i < n {
        let v = cells[i];
        let start = i;
        while i < n && cells[i] == v {
            i += 1;
        }
        let touches = start == 0 || i == n;
        if v {
            if !(touches && border == Border::Exclude) {
                hist[i - start] += 1;
            }
        } else if let Some((w, wb)) = white.as_mut()
            && !(touches && *wb == Border::Exclude)
        {
            w[i - start] += 1;
        }
    }
}

fn naive(
    xs: &[Vec<f64>],
    ys: &[Vec<f64>],
    eps: f64,
    norm: Norm,
    c: &Conventions,
    auto: bool,
) -> Naive {
    let (r, q) = (xs.len(), ys.len());
    let m: Vec<Vec<bool>> = (0..r)
        .map(|i| {
            (0..q)
                .map(|j| {
                    let d = dist(&xs[i], &ys[j], norm);
                    match c.comparison {
                        Comparison::LessEqual => d <= eps,
                        Comparison::Less => d < eps,
                    }
                })
                .collect()
        })
        .collect();
    let n = r.max(q);
    let (mut rec, mut cells) = (0u64, 0u64);
    for i in 0..r {
        for j in 0..q {
            if i.abs_diff(j) >= c.theiler_rr {
                cells += 1;
                rec += u64::from(m[i][j]);
            }
        }
    }
    let mut diag = vec![0u64; n + 1];
    for k in -(r as isize - 1)..q as isize {
        if k.unsigned_abs() < c.theiler_diagonal {
            continue;
        }
        let cellsk: Vec<bool> = (0..r)
            .filter_map(|i| {
                let j = i as isize + k;
                (j >= 0 && (j as usize) < q).then(|| m[i][j as usize])
            })
            .collect();
        runs(&cellsk, &mut diag, None, c.border);
    }
    let (mut vert, mut white) = (vec![0u64; n + 1], vec![0u64; n + 1]);
    for j in 0..q {
        let col: Vec<bool> = (0..r)
            .map(|i| m[i][j] && i.abs_diff(j) >= c.theiler_vertical)
            .collect();
        runs(
            &col,
            &mut vert,
            Some((&mut white, c.white_border)),
            c.border,
        );
    }
    let _ = auto;
    let trend = naive_trend(&m, c.theiler_diagonal, c.trend_border);
    // the documented convention: a ratio with a zero denominator is 0
    let rr = if cells > 0 {
        rec as f64 / cells as f64
    } else {
        0.0
    };
    Naive {
        rr,
        diag,
        vert,
        white,
        trend,
    }
}

fn rows(p: &Points) -> Vec<Vec<f64>> {
    (0..p.len()).map(|i| p.point(i)).collect()
}

fn check_against_naive(p: &Points, settings: &Settings) {
    let want = naive(
        &rows(p),
        &rows(p),
        match settings.threshold {
            Threshold::Fixed(e) => e,
            _ => unreachable!(),
        },
        settings.norm,
        &settings.conventions,
        true,
    );
    for engine in [Engine::Dense, Engine::MatrixFree] {
        let a = rqa(p, settings, engine, &Progress::new()).unwrap();
        assert_eq!(a.histograms.diagonal, want.diag, "{engine:?} diagonal");
        assert_eq!(a.histograms.vertical, want.vert, "{engine:?} vertical");
        assert_eq!(a.histograms.white, want.white, "{engine:?} white");
        assert_eq!(a.measures.rr.to_bits(), want.rr.to_bits(), "{engine:?} rr");
        assert!(
            close(a.measures.trend, want.trend),
            "{engine:?} TREND {} against {}",
            a.measures.trend,
            want.trend
        );
        let most = want.white.iter().skip(settings.conventions.w_min).max();
        assert_eq!(
            a.measures.nmprt,
            most.copied().unwrap_or(0),
            "{engine:?} NMPRT"
        );
    }
}

fn conventions_strategy() -> impl Strategy<Value = Conventions> {
    (
        any::<bool>(),
        0usize..4,
        0usize..4,
        0usize..4,
        1usize..4,
        1usize..4,
        any::<bool>(),
        any::<bool>(),
        (any::<bool>(), 0usize..15),
    )
        .prop_map(
            |(le, wr, wd, wv, lmin, vmin, ent, b, (wb, tb))| Conventions {
                comparison: if le {
                    Comparison::LessEqual
                } else {
                    Comparison::Less
                },
                theiler_rr: wr,
                theiler_diagonal: wd,
                theiler_vertical: wv,
                l_min: lmin,
                v_min: vmin,
                w_min: 1,
                entropy: if ent {
                    EntropyLines::AtLeastMin
                } else {
                    EntropyLines::All
                },
                border: if b { Border::Include } else { Border::Exclude },
                white_border: if wb { Border::Include } else { Border::Exclude },
                trend_border: tb,
            },
        )
}

fn norm_strategy() -> impl Strategy<Value = Norm> {
    prop_oneof![
        Just(Norm::Euclidean),
        Just(Norm::Maximum),
        Just(Norm::Manhattan)
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// Both engines equal the naive reference: histograms bit for bit, RR exactly, on random
    /// series (lengths across the 64-bit word and 4096-entry block boundaries), norms, ε and
    /// conventions; the measures of the two engines are identical.
    #[test]
    fn engines_equal_naive_reference(
        n in 1usize..300,
        dims in 1usize..4,
        seed in any::<u64>(),
        eps in 0.05f64..1.5,
        norm in norm_strategy(),
        conv in conventions_strategy(),
        quantise in any::<bool>(),
    ) {
        // a random walk, optionally on a coarse grid to produce exact ties at ε
        let mut s = seed | 1;
        let mut next = || { s ^= s << 13; s ^= s >> 7; s ^= s << 17; (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5 };
        let cols: Vec<Vec<f64>> = (0..dims).map(|_| {
            let mut acc = 0.0;
            (0..n).map(|_| { acc += next() * 0.6; if quantise { (acc * 10.0).round() / 10.0 } else { acc } }).collect()
        }).collect();
        let eps = if quantise { (eps * 10.0).round().max(1.0) / 10.0 } else { eps };
        let p = Points::from_columns(cols).unwrap();
        let settings = Settings { norm, threshold: Threshold::Fixed(eps), conventions: conv };
        check_against_naive(&p, &settings);
        let a = rqa(&p, &settings, Engine::Dense, &Progress::new()).unwrap();
        let b = rqa(&p, &settings, Engine::MatrixFree, &Progress::new()).unwrap();
        prop_assert_eq!(a, b);
    }

    /// Cross- and joint-recurrence: both engines equal the naive reference.
    #[test]
    fn cross_and_joint_equal_naive(
        n in 1usize..150, q in 1usize..150, seed in any::<u64>(), eps in 0.1f64..1.0,
    ) {
        let mut s = seed | 1;
        let mut next = || { s ^= s << 13; s ^= s >> 7; s ^= s << 17; (s >> 11) as f64 / (1u64 << 53) as f64 };
        let x = Points::from_columns(vec![(0..n).map(|_| next()).collect()]).unwrap();
        let y = Points::from_columns(vec![(0..q).map(|_| next()).collect()]).unwrap();
        let conv = Conventions { theiler_rr: 0, theiler_diagonal: 0, theiler_vertical: 0, ..Profile::Paper.conventions() };
        let settings = Settings { norm: Norm::Euclidean, threshold: Threshold::Fixed(eps), conventions: conv };
        let want = naive(&rows(&x), &rows(&y), eps, Norm::Euclidean, &conv, false);
        for engine in [Engine::Dense, Engine::MatrixFree] {
            let a = cross_rqa(&x, &y, &settings, engine, &Progress::new()).unwrap();
            prop_assert_eq!(&a.histograms.diagonal, &want.diag);
            prop_assert_eq!(&a.histograms.vertical, &want.vert);
            prop_assert_eq!(a.measures.rr.to_bits(), want.rr.to_bits());
            if n == q {
                prop_assert!(close(a.measures.trend, want.trend), "{} against {}", a.measures.trend, want.trend);
            }
        }
        // a square cross-recurrence matrix: TREND as RecurrenceAnalysis.jl's
        let ys = Points::from_columns(vec![(0..n).map(|i| (i as f64 * 0.05).sin()).collect()]).unwrap();
        let want = naive(&rows(&x), &rows(&ys), eps, Norm::Euclidean, &conv, false);
        for engine in [Engine::Dense, Engine::MatrixFree] {
            let a = cross_rqa(&x, &ys, &settings, engine, &Progress::new()).unwrap();
            prop_assert!(close(a.measures.trend, want.trend), "{:?}: {} against {}", engine, a.measures.trend, want.trend);
        }
        // joint: x with itself shifted, equal lengths
        let y2 = Points::from_columns(vec![(0..n).map(|i| (i as f64 * 0.37).sin()).collect()]).unwrap();
        let sy = Settings { threshold: Threshold::Fixed(0.3), ..settings };
        let a = joint_rqa(&x, &settings, &y2, &sy, Engine::MatrixFree, &Progress::new()).unwrap();
        let b = joint_rqa(&x, &settings, &y2, &sy, Engine::Dense, &Progress::new()).unwrap();
        prop_assert_eq!(&a, &b);
        let (mx, _) = recurrence_matrix(&x, &settings).unwrap();
        let (my, _) = recurrence_matrix(&y2, &sy).unwrap();
        let joint_count = (0..n).flat_map(|i| (0..n).map(move |j| (i, j))).filter(|&(i, j)| mx.get(i, j) && my.get(i, j)).count();
        prop_assert_eq!(a.recurrences, joint_count as u64);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    /// Cross-recurrence of series of any two lengths (across square borders) with any conventions
    /// (Theiler windows on both sides of the LOI, border rules): both engines equal the naive
    /// reference.
    #[test]
    fn cross_with_any_conventions_equals_naive(
        n in 1usize..200, q in 1usize..200, seed in any::<u64>(), eps in 0.05f64..0.6,
        norm in norm_strategy(), conv in conventions_strategy(),
    ) {
        let mut s = seed | 1;
        let mut next = || { s ^= s << 13; s ^= s >> 7; s ^= s << 17; (s >> 11) as f64 / (1u64 << 53) as f64 };
        let x = Points::from_columns(vec![(0..n).map(|_| next()).collect(), (0..n).map(|_| next()).collect()]).unwrap();
        let y = Points::from_columns(vec![(0..q).map(|_| next()).collect(), (0..q).map(|_| next()).collect()]).unwrap();
        let settings = Settings { norm, threshold: Threshold::Fixed(eps), conventions: conv };
        let want = naive(&rows(&x), &rows(&y), eps, norm, &conv, false);
        for engine in [Engine::Dense, Engine::MatrixFree] {
            let a = cross_rqa(&x, &y, &settings, engine, &Progress::new()).unwrap();
            prop_assert_eq!(&a.histograms.diagonal, &want.diag, "{:?} diagonal", engine);
            prop_assert_eq!(&a.histograms.vertical, &want.vert, "{:?} vertical", engine);
            prop_assert_eq!(&a.histograms.white, &want.white, "{:?} white", engine);
            prop_assert_eq!(a.measures.rr.to_bits(), want.rr.to_bits());
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 10, ..ProptestConfig::default() })]

    /// Long random walks (diagonals and columns of more than 512 entries, where the kernel
    /// screens groups of 8 pairs by the bounding balls of 8-point windows and computes only the
    /// groups that may recur): the matrix-free engine still equals the naive reference bit for
    /// bit, for every norm, including exact ties at ε on a coarse grid, auto and cross.
    #[test]
    fn screened_kernel_equals_naive_reference(
        n in 520usize..1400,
        dims in 1usize..4,
        seed in any::<u64>(),
        eps in 0.05f64..1.5,
        norm in norm_strategy(),
        quantise in any::<bool>(),
    ) {
        let mut s = seed | 1;
        let mut next = || { s ^= s << 13; s ^= s >> 7; s ^= s << 17; (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5 };
        let mut walk = |len: usize| -> Vec<Vec<f64>> {
            (0..dims).map(|_| {
                let mut acc = 0.0;
                (0..len).map(|_| { acc += next() * 0.6; if quantise { (acc * 10.0).round() / 10.0 } else { acc } }).collect()
            }).collect()
        };
        let eps = if quantise { (eps * 10.0).round().max(1.0) / 10.0 } else { eps };
        let p = Points::from_columns(walk(n)).unwrap();
        let conv = Profile::Pyunicorn.conventions();
        let settings = Settings { norm, threshold: Threshold::Fixed(eps), conventions: conv };
        check_against_naive(&p, &settings);
        let q = Points::from_columns(walk(n / 2 + 300)).unwrap();
        let want = naive(&rows(&p), &rows(&q), eps, norm, &conv, false);
        let a = cross_rqa(&p, &q, &settings, Engine::MatrixFree, &Progress::new()).unwrap();
        prop_assert_eq!(&a.histograms.diagonal, &want.diag);
        prop_assert_eq!(&a.histograms.vertical, &want.vert);
        prop_assert_eq!(a.measures.rr.to_bits(), want.rr.to_bits());
    }
}

/// Series longer than one streamed block (4096 entries) and not a multiple of 64: both engines
/// equal the naive reference across block borders, for each profile.
#[test]
fn engines_agree_across_block_borders() {
    let n = 4096 + 131;
    let x: Vec<f64> = (0..n)
        .map(|i| (0.05 * i as f64).sin() + 0.3 * (0.0123 * i as f64 * i as f64).sin())
        .collect();
    let p = Points::delay_embedding(&x, 2, 5).unwrap();
    for profile in Profile::ALL {
        check_against_naive(&p, &Settings::new(Norm::Euclidean, 0.08, profile));
    }
}

/// N = 12 000 (188 squares of 64, super-squares of 5 × 5 squares scheduled in parallel wavefronts):
/// the matrix-free engine equals the dense one, histograms and measures, with and without
/// Theiler windows and border exclusion.
#[test]
fn square_engine_equals_dense_at_scale() {
    let n = 12_000;
    let x: Vec<f64> = (0..n + 10)
        .map(|i| {
            (0.031 * i as f64).sin() + 0.5 * (0.0071 * i as f64).cos() * (0.11 * i as f64).sin()
        })
        .collect();
    let p = Points::delay_embedding(&x, 3, 5).unwrap();
    for (profile, norm, eps) in [
        (Profile::RecurrenceAnalysisJl, Norm::Euclidean, 0.05),
        (Profile::Pyunicorn, Norm::Maximum, 0.06),
        (Profile::PyRqa, Norm::Manhattan, 0.08),
    ] {
        let mut settings = Settings::new(norm, eps, profile);
        settings.conventions.border = Border::Exclude;
        let a = rqa(&p, &settings, Engine::Dense, &Progress::new()).unwrap();
        let b = rqa(&p, &settings, Engine::MatrixFree, &Progress::new()).unwrap();
        assert!(a.measures.rr > 0.001, "{profile:?}: RR {}", a.measures.rr);
        assert_eq!(a, b, "{profile:?}");
    }
}

/// A period-p signal sampled exactly: every recurrence is on a full diagonal (k multiple of p),
/// so DET = 1 with w = 0, and the line counts are known.
#[test]
fn periodic_signal_hand_checked() {
    let n = 20;
    let x: Vec<f64> = (0..n).map(|i| (i % 4) as f64).collect();
    let p = Points::from_columns(vec![x]).unwrap();
    let a = rqa(
        &p,
        &Settings::new(Norm::Euclidean, 0.5, Profile::Paper),
        Engine::Dense,
        &Progress::new(),
    )
    .unwrap();
    // recurrent diagonals: k = 0, ±4, ±8, ±12, ±16, lengths 20, 16, 12, 8, 4
    let mut want = vec![0u64; n + 1];
    want[20] = 1;
    for l in [16, 12, 8, 4] {
        want[l] = 2;
    }
    assert_eq!(a.histograms.diagonal, want);
    assert_eq!(a.recurrences, 20 + 2 * (16 + 12 + 8 + 4));
    assert_eq!(a.measures.det.to_bits(), 1f64.to_bits());
    assert_eq!(a.measures.l_max, 16);
    // no two consecutive points recur: every vertical line has length 1, LAM = 0
    assert_eq!(a.measures.lam.to_bits(), 0f64.to_bits());
    assert_eq!(a.measures.v_max, 1);
    // white lines between recurrences in a column have length 3; at the borders shorter
    assert!(a.histograms.white[3] > 0);
    // L over lines >= 2: (20 + 2(16 + 12 + 8 + 4)) / 9
    assert!((a.measures.l - 100.0 / 9.0).abs() < 1e-12);
    // pyunicorn excludes the LOI from the lines: L = 80 / 8
    let b = rqa(
        &p,
        &Settings::new(Norm::Euclidean, 0.5, Profile::Pyunicorn),
        Engine::MatrixFree,
        &Progress::new(),
    )
    .unwrap();
    assert!((b.measures.l - 10.0).abs() < 1e-12);
    assert_eq!(b.histograms.diagonal[20], 0);
}

/// A staircase 0,0,0,1,1,1,…: blocks of recurrences, vertical lines of length 3.
#[test]
fn laminar_blocks_hand_checked() {
    let x: Vec<f64> = (0..12).map(|i| (i / 3) as f64).collect();
    let p = Points::from_columns(vec![x]).unwrap();
    let a = rqa(
        &p,
        &Settings::new(Norm::Maximum, 0.5, Profile::AccRqa),
        Engine::MatrixFree,
        &Progress::new(),
    )
    .unwrap();
    // four 3×3 blocks: 12 columns with one vertical line of length 3
    assert_eq!(a.histograms.vertical[3], 12);
    assert_eq!(a.measures.lam.to_bits(), 1f64.to_bits());
    assert!((a.measures.tt - 3.0).abs() < 1e-15);
    assert!((a.measures.rr - 36.0 / 144.0).abs() < 1e-15);
    // with the RecurrenceAnalysis.jl window the LOI cell is removed from each column:
    // lines of length 2 (at block edges) or two lines of length 1 (block middle)
    let b = rqa(
        &p,
        &Settings::new(Norm::Maximum, 0.5, Profile::RecurrenceAnalysisJl),
        Engine::Dense,
        &Progress::new(),
    )
    .unwrap();
    assert_eq!(b.histograms.vertical[2], 8);
    assert_eq!(b.histograms.vertical[1], 8);
    assert!((b.measures.rr - 24.0 / 132.0).abs() < 1e-15);
}

#[test]
fn bad_input_is_an_error() {
    assert_eq!(Points::from_columns(vec![]), Err(RqaError::EmptySeries));
    assert_eq!(
        Points::from_columns(vec![vec![]]),
        Err(RqaError::EmptySeries)
    );
    assert_eq!(
        Points::from_columns(vec![vec![1.0, 2.0], vec![1.0]]),
        Err(RqaError::DimMismatch {
            expected: 2,
            found: 1,
            dim: 1
        })
    );
    assert!(matches!(
        Points::from_columns(vec![vec![1.0, f64::NAN]]),
        Err(RqaError::NonFinite {
            index: 1,
            dim: 0,
            ..
        })
    ));
    assert_eq!(
        Points::delay_embedding(&[1.0, 2.0], 3, 1),
        Err(RqaError::TooShort {
            n: 2,
            m: 3,
            tau: 1,
            needed: 3
        })
    );
    assert_eq!(
        Points::delay_embedding(&[1.0, 2.0], 0, 1),
        Err(RqaError::BadEmbedding { m: 0, tau: 1 })
    );
    let p = Points::from_columns(vec![vec![0.0, 1.0, 2.0]]).unwrap();
    for eps in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let e = rqa(
            &p,
            &Settings::new(Norm::Euclidean, eps, Profile::Paper),
            Engine::MatrixFree,
            &Progress::new(),
        )
        .unwrap_err();
        assert!(
            matches!(
                e,
                RqaError::BadThreshold {
                    name: "epsilon",
                    ..
                }
            ),
            "{e}"
        );
    }
    let mut s = Settings::new(Norm::Euclidean, 0.5, Profile::Paper);
    s.conventions.l_min = 0;
    assert_eq!(
        rqa(&p, &s, Engine::Dense, &Progress::new()),
        Err(RqaError::BadMinLength {
            name: "l_min",
            value: 0
        })
    );
    let s = Settings {
        threshold: Threshold::RecurrenceRate(1.5),
        ..Settings::new(Norm::Euclidean, 0.5, Profile::Paper)
    };
    assert_eq!(
        rqa(&p, &s, Engine::Dense, &Progress::new()),
        Err(RqaError::BadRecurrenceRate { rr: 1.5 })
    );
    let q = Points::from_columns(vec![vec![0.0; 4]]).unwrap();
    let s = Settings::new(Norm::Euclidean, 0.5, Profile::Paper);
    assert_eq!(
        joint_rqa(&p, &s, &q, &s, Engine::Dense, &Progress::new()),
        Err(RqaError::LengthMismatch { a: 3, b: 4 })
    );
}
