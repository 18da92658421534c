//! Escape of an ensemble against closed forms: members drifting at known speeds escape at known
//! times; Wilson's interval at its textbook values.

use roadchaos_escape::{
    ExperimentError, Proportion, Solver, ensemble_escape, ensemble_escape_from,
};
use roadchaos_ode::System;

/// `x' = c`: from 0, escape at `x = 1` after `1 / c`.
struct Drift(f64);

impl System<1> for Drift {
    fn rhs(&self, _t: f64, _x: &[f64; 1], dx: &mut [f64; 1]) {
        dx[0] = self.0;
    }
}

const SOLVER: Solver = Solver::Dop853 {
    rtol: 1e-10,
    atol: 1e-12,
};

#[test]
fn drifting_members_escape_at_their_times() {
    // c_i = (i + 1) / 20: escape times 20 / (i + 1); by t = 4, the members i >= 4 (16 of 20)
    let e = ensemble_escape(
        20,
        |i| Drift((i + 1) as f64 / 20.0),
        [0.0],
        4.0,
        |x: &[f64; 1]| x[0] - 1.0,
        SOLVER,
    )
    .unwrap();
    for (i, t) in e.times.iter().enumerate() {
        let want = 20.0 / (i + 1) as f64;
        match t {
            Some(t) => assert!((t - want).abs() < 1e-9 && want <= 4.0, "{i}: {t}"),
            None => assert!(want > 4.0, "{i}"),
        }
    }
    let p = e.probability();
    assert_eq!((p.count, p.of), (16, 20));
    assert_eq!(e.probability_by(2.1).count, 11); // 20 / (i + 1) <= 2.1: i >= 9
    // the mean of 20/5 … 20/20 and its interval
    let times: Vec<f64> = (4..20).map(|i| 20.0 / (i + 1) as f64).collect();
    let mean = times.iter().sum::<f64>() / 16.0;
    let m = e.mean_escape_time().unwrap();
    assert!((m.mean - mean).abs() < 1e-9);
    let s = (times.iter().map(|t| (t - mean).powi(2)).sum::<f64>() / 15.0).sqrt();
    // Student's t with 15 degrees of freedom: t₀.₉₇₅ = 2.131 45 (tables)
    assert!((m.upper - m.lower - 2.0 * 2.131_45 * s / 4.0).abs() < 1e-5);
    // the fixed-step solver finds the same times (to its step's interpolation)
    let rk = ensemble_escape(
        20,
        |i| Drift((i + 1) as f64 / 20.0),
        [0.0],
        4.0,
        |x: &[f64; 1]| x[0] - 1.0,
        Solver::Rk4 { step: 0.01 },
    )
    .unwrap();
    assert_eq!(rk.probability().count, 16);
}

#[test]
fn wilson_intervals_have_their_textbook_values() {
    // 5 of 10: [0.2366, 0.7634]; 0 of 200: [0, z²/(n + z²)] = [0, 0.01885]
    let p = Proportion::wilson(5, 10);
    assert!(
        (p.lower - 0.236_593).abs() < 1e-5 && (p.upper - 0.763_407).abs() < 1e-5,
        "{p:?}"
    );
    let p = Proportion::wilson(0, 200);
    let z2 = 1.96f64 * 1.96;
    assert_eq!(p.lower.to_bits(), 0f64.to_bits());
    assert!((p.upper - z2 / (200.0 + z2)).abs() < 1e-12);
    let p = Proportion::wilson(200, 200);
    assert!((p.lower - 200.0 / (200.0 + z2)).abs() < 1e-12 && p.upper <= 1.0);
}

#[test]
fn bad_runs_are_refused() {
    let r = ensemble_escape(
        3,
        |_| Drift(1.0),
        [0.0],
        0.0,
        |x: &[f64; 1]| x[0] - 1.0,
        SOLVER,
    );
    assert!(matches!(
        r,
        Err(ExperimentError::NonPositive {
            name: "horizon",
            ..
        })
    ));
    let r = ensemble_escape(
        3,
        |_| Drift(1.0),
        [f64::NAN],
        1.0,
        |x: &[f64; 1]| x[0] - 1.0,
        SOLVER,
    );
    assert!(matches!(
        r,
        Err(ExperimentError::NonFinite {
            name: "initial state",
            ..
        })
    ));
    let r = ensemble_escape(
        3,
        |_| Drift(1.0),
        [0.0],
        1.0,
        |x: &[f64; 1]| x[0] - 1.0,
        Solver::Rk4 { step: -1.0 },
    );
    assert!(r.is_err());
    // one member's own start not finite
    let r = ensemble_escape_from(
        3,
        |i| (Drift(1.0), [if i == 2 { f64::INFINITY } else { 0.0 }]),
        1.0,
        |x: &[f64; 1]| x[0] - 1.0,
        SOLVER,
    );
    assert!(matches!(
        r,
        Err(ExperimentError::NonFinite {
            name: "initial state",
            ..
        })
    ));
}

/// Members started at their own states: from `x0 = i / 4`, drifting at 1, member `i` reaches
/// 1 after `1 − i / 4`.
#[test]
fn members_start_at_their_own_states() {
    let e = ensemble_escape_from(
        4,
        |i| (Drift(1.0), [i as f64 / 4.0]),
        2.0,
        |x: &[f64; 1]| x[0] - 1.0,
        SOLVER,
    )
    .unwrap();
    for (i, t) in e.times.iter().enumerate() {
        let t = t.expect("every member escapes before 2");
        assert!((t - (1.0 - i as f64 / 4.0)).abs() < 1e-9, "{i}: {t}");
    }
}
