//! TREND and NMPRT on series whose answer is known: a drift makes recurrences fade away from the
//! LOI, a stationary series has none, a periodic one has one recurrence time.

use roadchaos_rqa::{Engine, Norm, Points, Profile, Progress, Settings, rqa, trend};

use crate::series::white_noise;

fn analyse(x: Vec<f64>, eps: f64, profile: Profile) -> roadchaos_rqa::Measures {
    let p = Points::from_columns(vec![x]).unwrap();
    rqa(
        &p,
        &Settings::new(Norm::Euclidean, eps, profile),
        Engine::MatrixFree,
        &Progress::new(),
    )
    .unwrap()
    .measures
}

/// A ramp with noise: points recur only with their neighbours in time, so the diagonals' rate
/// falls from ~1 near the LOI to 0 within ε / slope; stationary noise gives a TREND two orders
/// of magnitude smaller, in every profile.
#[test]
fn a_drift_has_a_negative_trend_and_noise_none() {
    let n = 2000;
    let noise = white_noise(n, 7);
    let ramp: Vec<f64> = (0..n)
        .map(|i| i as f64 / n as f64 + 0.02 * noise[i])
        .collect();
    for profile in Profile::ALL {
        let drift = analyse(ramp.clone(), 0.1, profile).trend;
        let flat = analyse(white_noise(n, 11), 0.1, profile).trend;
        assert!(drift < -0.1, "{profile:?}: drift TREND {drift}");
        assert!(
            flat.abs() < drift.abs() / 100.0,
            "{profile:?}: noise TREND {flat}"
        );
    }
}

/// A period-7 signal of 210 points, ε below the smallest difference: every column `j` recurs at
/// the rows `i ≡ j (mod 7)`, 30 times, so it has 29 white lines of length 6 between them and
/// one more at the top (the columns `j ≡ 6`) or at the bottom (`j ≡ 0`): NMPRT = 210 · 29 + 2 · 30.
/// The diagonals `k ≡ 0 (mod 7)` are full and the others empty, with no drift: TREND is the
/// closed form of that comb.
#[test]
fn a_periodic_signal_has_one_recurrence_time() {
    let (p, q) = (7usize, 30usize);
    let n = p * q;
    let x: Vec<f64> = (0..n).map(|i| (i % p) as f64).collect();
    let m = analyse(x, 0.5, Profile::Paper);
    assert_eq!(m.nmprt, (n * (q - 1) + 2 * q) as u64);
    // the comb: RR_k = 1 on k ≡ 0 (mod 7), 0 elsewhere, over k = 0 … n − 11
    let end = n - 10;
    let rates: Vec<f64> = (0..end).map(|k| f64::from(k % p == 0)).collect();
    let mean = rates.iter().sum::<f64>() / end as f64;
    let (mut num, mut den) = (0.0, 0.0);
    for (k, r) in rates.iter().enumerate() {
        let delta = (k + 1) as f64 - end as f64 / 2.0;
        num += delta * (r - mean);
        den += delta * delta;
    }
    let want = 1000.0 * num / den;
    assert!((m.trend - want).abs() < 1e-12, "{} against {want}", m.trend);
}

/// The function on counts: the largest square's diagonals of a rectangular matrix are taken
/// whole; too few diagonals give 0.
#[test]
fn trend_of_counts() {
    let c = Profile::RecurrenceAnalysisJl.conventions();
    // 12 × 12: only 12 − 10 − 1 = 1 diagonal k = 1 in the range: 0
    assert_eq!(trend(&[1; 23], 12, 12, &c).to_bits(), 0);
    // every cell recurrent: every RR_k = 1, TREND 0 exactly
    let (rows, cols) = (30usize, 50usize);
    let full: Vec<u64> = (0..rows + cols - 1)
        .map(|idx| {
            let k = idx as isize - (rows as isize - 1);
            if k >= 0 {
                (cols - k as usize).min(rows) as u64
            } else {
                (rows - k.unsigned_abs()).min(cols) as u64
            }
        })
        .collect();
    assert_eq!(trend(&full, rows, cols, &c).to_bits(), 0);
}

/// RR_τ from the diagonal counts: the same on both sides of an auto-recurrence matrix, the same
/// counts from both engines, their sum outside the Theiler window the recurrences, TREND the
/// library's of them; for noise flat at about RR, for a sine 1 at whole periods.
#[test]
fn tau_recurrence_rate_reads_the_diagonals() {
    let mut s = 0x9E3779B97F4A7C15u64;
    let noise: Vec<f64> = (0..1200)
        .map(|_| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        })
        .collect();
    let sine: Vec<f64> = (0..1200)
        .map(|i| (2.0 * std::f64::consts::PI * i as f64 / 50.0).sin())
        .collect();
    let settings = Settings::new(Norm::Euclidean, 0.05, Profile::RecurrenceAnalysisJl);
    for (x, is_noise) in [(noise, true), (sine.clone(), false)] {
        let p = Points::from_columns(vec![x]).unwrap();
        let fast = rqa(&p, &settings, Engine::MatrixFree, &Progress::new()).unwrap();
        if is_noise {
            // at least 600 pairs on each: within 5 binomial deviations (0.012) of RR
            for tau in 1..600 {
                let r = fast.tau_recurrence_rate(tau).unwrap();
                assert!((r - fast.measures.rr).abs() < 0.06, "RR_{tau} = {r}");
            }
        }
        let dense = rqa(&p, &settings, Engine::Dense, &Progress::new()).unwrap();
        assert_eq!(fast.diagonal_recurrences, dense.diagonal_recurrences);
        let n = p.len() as isize;
        assert_eq!(fast.diagonal_recurrences.len(), 2 * p.len() - 1);
        for tau in 0..n {
            assert_eq!(
                fast.tau_recurrence_rate(tau),
                fast.tau_recurrence_rate(-tau)
            );
        }
        assert_eq!(fast.tau_recurrence_rate(0), Some(1.0));
        assert_eq!(
            (fast.tau_recurrence_rate(n), fast.tau_recurrence_rate(-n)),
            (None, None)
        );
        let outside: u64 = (1..2 * p.len() - 1)
            .filter(|&i| i != p.len() - 1)
            .map(|i| fast.diagonal_recurrences[i])
            .sum();
        assert_eq!(outside, fast.recurrences);
        let c = settings.conventions;
        let t = trend(&fast.diagonal_recurrences, p.len(), p.len(), &c);
        assert_eq!(t.to_bits(), fast.measures.trend.to_bits());
    }
    let p = Points::from_columns(vec![sine]).unwrap();
    let a = rqa(&p, &settings, Engine::MatrixFree, &Progress::new()).unwrap();
    for k in 1..20 {
        assert_eq!(a.tau_recurrence_rate(50 * k), Some(1.0));
    }
    // a quarter period on, x and x_{i+τ} lie 0.05 apart only near the sine's two crossings
    assert!(a.tau_recurrence_rate(12).unwrap() < 0.1);
}
