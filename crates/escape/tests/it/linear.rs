//! The experiments on the forced linear oscillator, whose answers are closed forms.

use roadchaos_escape::problems::ForcedLinear;
use roadchaos_escape::{
    Class, ExperimentError, Outcome, Progress, RunLength, Settling, basin, classify, classify_row,
    classify_row_settling, escape_threshold_from_rest, escape_times, rk4_step, sweep,
};

const OSC: ForcedLinear = ForcedLinear {
    damping: 0.2,
    bound: 1.0,
};

/// Bounded orbits settle on the period-1 response, whose Floquet exponent is −c/2 exactly (up
/// to RK4's error); the full-length Benettin estimate agrees; the response amplitude decides
/// escape.
#[test]
fn settled_floquet_exponent_is_minus_half_the_damping() {
    let amps = [0.01, 0.05, 0.1, 0.15, 0.3, 0.5];
    for omega in [0.5, 1.0, 2.0] {
        let early = classify_row_settling(&OSC, omega, &amps, 400.0, &Settling::default()).unwrap();
        let full = classify_row(&OSC, omega, &amps, 400.0).unwrap();
        for ((&a, e), f) in amps.iter().zip(&early).zip(&full) {
            // from rest the transient at most doubles the response amplitude
            let stays = OSC.response_amplitude(omega, a) < 0.45 * OSC.bound;
            if stays {
                match *e {
                    Outcome::Periodic {
                        lyapunov,
                        period,
                        settled_at,
                    } => {
                        assert!((lyapunov + 0.1).abs() < 1e-6, "ω {omega} a {a}: {lyapunov}");
                        assert_eq!(period, 1);
                        assert!(settled_at < 400.0);
                    }
                    other => panic!("ω {omega} a {a}: {other:?}"),
                }
                assert!((f.lyapunov().unwrap() + 0.1).abs() < 1e-3, "{f:?}");
            }
            assert_eq!(e.class(), f.class(), "ω {omega} a {a}");
        }
    }
    let adaptive = classify(&OSC, 1.0, 0.1, 400.0).unwrap();
    assert!((adaptive.lyapunov().unwrap() + 0.1).abs() < 1e-3);
}

/// A sweep's result does not depend on how the work is split: one row at a time equals the
/// whole plane.
#[test]
fn sweep_is_the_rows_side_by_side() {
    let amps: Vec<f64> = (0..70).map(|k| 0.01 + 0.01 * k as f64).collect();
    let omegas = [0.7, 1.3];
    let s = Settling::default();
    let plane = sweep(
        &OSC,
        &omegas,
        &amps,
        300.0,
        RunLength::Settling(s),
        &Progress::new(),
    )
    .unwrap();
    let mut k = 0;
    for &w in &omegas {
        let mut row = Vec::new();
        for chunk in amps.chunks(roadchaos_escape::SETTLING_SEGMENT) {
            row.extend(classify_row_settling(&OSC, w, chunk, 300.0, &s).unwrap());
        }
        for o in row {
            assert_eq!(plane[k].outcome, o);
            k += 1;
        }
    }
    assert!(plane.iter().any(|p| p.outcome.class() == Class::Escaped));
}

#[test]
fn bad_arguments_are_errors() {
    assert!(classify_row(&OSC, -1.0, &[0.1], 100.0).is_err());
    assert!(classify_row(&OSC, 1.0, &[0.1], f64::INFINITY).is_err());
    let bad = Settling {
        tolerance: 0.0,
        ..Settling::default()
    };
    assert!(classify_row_settling(&OSC, 1.0, &[0.1], 100.0, &bad).is_err());
    assert!(basin(&OSC, 1.0, 0.1, &[0.0], &[0.0], 1.0, 0.5, &Progress::new()).is_err());
    assert!(basin(&OSC, 1.0, 0.1, &[5.0], &[5.0], 0.01, 10.0, &Progress::new()).is_err());
}

/// A basin step beyond RK4's stability limit at rest is refused with the limit, which is the
/// step where |R(hλ)| crosses 1 for λ = −c/2 ± i√(1 − c²/4); steps just below it run.
#[test]
fn unstable_rk4_steps_are_refused() {
    let osc = ForcedLinear {
        damping: 0.2,
        bound: 1.0,
    };
    let g = [-0.5, 0.0, 0.5];
    let e = basin(&osc, 1.0, 0.1, &g, &g, 3.0, 30.0, &Progress::new()).unwrap_err();
    let roadchaos_escape::ExperimentError::UnstableStep { step, limit } = e else {
        panic!("{e}")
    };
    assert_eq!(step.to_bits(), 3.0f64.to_bits());
    let growth = rk4_growth;
    assert!(
        growth(limit * 0.999) <= 1.0 && growth(limit * 1.001) > 1.0,
        "limit {limit}"
    );
    assert!(basin(&osc, 1.0, 0.1, &g, &g, limit * 0.99, 30.0, &Progress::new()).is_ok());
}

/// |R(hλ)| of RK4 for λ = −0.1 ± 0.99499 i, written out in real arithmetic.
fn rk4_growth(h: f64) -> f64 {
    let (re, im) = (-0.1 * h, (1.0f64 - 0.01).sqrt() * h);
    // powers of z = re + i im
    let mul = |(a, b): (f64, f64), (c, d): (f64, f64)| (a * c - b * d, a * d + b * c);
    let z = (re, im);
    let z2 = mul(z, z);
    let z3 = mul(z2, z);
    let z4 = mul(z3, z);
    let r = (
        1.0 + z.0 + z2.0 / 2.0 + z3.0 / 6.0 + z4.0 / 24.0,
        z.1 + z2.1 / 2.0 + z3.1 / 6.0 + z4.1 / 24.0,
    );
    r.0.hypot(r.1)
}

/// The escape threshold from rest by bisection: the orbit of the linear oscillator scales with
/// a, so the threshold is `bound / max |x₁|` of the unit-amplitude orbit on the RK4 grid — it
/// scales with the bound exactly, and the orbit escapes just above it and stays just below.
/// A bracket that does not hold a crossing is refused, naming its end.
#[test]
fn the_escape_threshold_from_rest_is_a_crossing_and_scales_with_the_bound() {
    let (omega, horizon, tol) = (3.0, 50.0, 1e-10);
    let threshold = |bound: f64| {
        let osc = ForcedLinear {
            damping: 0.5,
            bound,
        };
        escape_threshold_from_rest(&osc, omega, (0.1, 100.0), horizon, tol).unwrap()
    };
    let (t1, t3) = (threshold(1.0), threshold(3.0));
    assert!((t3 / t1 - 3.0).abs() < 1e-8, "{t1} {t3}");
    let osc = ForcedLinear {
        damping: 0.5,
        bound: 1.0,
    };
    let (h, _) = rk4_step(omega);
    let escapes = |a: f64| {
        escape_times(&osc, omega, a, &[[0.0; 2]], h, horizon, &Progress::new()).unwrap()[0]
            .is_some()
    };
    assert!(escapes(t1 + tol) && !escapes(t1 - tol));
    // away from resonance and with this damping the orbit from rest overshoots its steady
    // amplitude a / |1 − ω² + i c ω| by less than a factor two
    let steady = osc.response_amplitude(omega, t1);
    assert!(steady < 1.0 && steady > 0.5, "{steady}");
    let refused = escape_threshold_from_rest(&osc, omega, (2.0 * t1, 100.0), horizon, tol);
    assert!(
        matches!(refused, Err(ExperimentError::DoesNotFit { name: "lo", .. })),
        "{refused:?}"
    );
    let refused = escape_threshold_from_rest(&osc, omega, (0.1, 0.5 * t1), horizon, tol);
    assert!(
        matches!(refused, Err(ExperimentError::DoesNotFit { name: "hi", .. })),
        "{refused:?}"
    );
    let refused = escape_threshold_from_rest(&osc, omega, (0.1, 100.0), horizon, 0.0);
    assert!(refused.is_err());
}

/// A `Progress` counts every point of a sweep, a basin and a batch of escape times, and a
/// cancelled one stops each of them with `Cancelled` before any work (no point counted).
#[test]
fn progress_counts_every_point_and_cancel_stops_the_run() {
    let (omegas, amps) = ([0.8, 1.0], [0.1, 0.2, 0.5]);
    let g: Vec<f64> = (0..5).map(|i| -0.5 + 0.25 * i as f64).collect();
    let p = Progress::new();
    sweep(&OSC, &omegas, &amps, 100.0, RunLength::Full, &p).unwrap();
    assert_eq!(p.get(), (6, 6));
    let p = Progress::new();
    basin(&OSC, 1.0, 0.1, &g, &g, 0.05, 20.0, &p).unwrap();
    assert_eq!(p.get(), (25, 25));
    let cancelled = Progress::new();
    cancelled.cancel();
    let length = RunLength::Settling(Settling::default());
    for length in [RunLength::Full, length] {
        let e = sweep(&OSC, &omegas, &amps, 100.0, length, &cancelled).unwrap_err();
        assert_eq!(e, ExperimentError::Cancelled);
    }
    let e = basin(&OSC, 1.0, 0.1, &g, &g, 0.05, 20.0, &cancelled).unwrap_err();
    assert_eq!(e, ExperimentError::Cancelled);
    let e = escape_times(&OSC, 1.0, 0.1, &[[0.0; 2]; 9], 0.05, 20.0, &cancelled).unwrap_err();
    assert_eq!(e, ExperimentError::Cancelled);
    assert_eq!(cancelled.get().0, 0);
}

/// A run that would take more than `MAX_RUN_STEPS` steps is refused before any work — at a
/// frequency so high or so low that the periods or the steps per period overflow an integer,
/// and for a basin's horizon over its step — as is a fixed RK4 step beyond the stability limit
/// at rest in `simulate`, and a tolerance outside [1e-14, 1e-2].
#[test]
fn runs_that_would_fail_late_are_refused_up_front() {
    use roadchaos_escape::{MAX_RUN_STEPS, Sampling, Solver, simulate};
    let too_long = |e: ExperimentError| matches!(e, ExperimentError::TooManySteps { steps, .. } if steps > MAX_RUN_STEPS);
    for omega in [1e300, 1e-300] {
        let e = sweep(
            &OSC,
            &[omega],
            &[0.1],
            100.0,
            RunLength::Full,
            &Progress::new(),
        );
        assert!(too_long(e.unwrap_err()), "omega {omega}");
        let s = RunLength::Settling(Settling::default());
        assert!(too_long(
            sweep(&OSC, &[omega], &[0.1], 100.0, s, &Progress::new()).unwrap_err()
        ));
    }
    let g = [0.0, 0.1];
    assert!(too_long(
        basin(&OSC, 1.0, 0.1, &g, &g, 1e-9, 200.0, &Progress::new()).unwrap_err()
    ));
    let sampling = Sampling {
        discard: 0.0,
        record: 10.0,
        dt: 0.5,
    };
    let run = |solver| simulate(&OSC, 1.0, 0.1, [0.0; 2], &sampling, solver);
    assert!(matches!(
        run(Solver::Rk4 { step: 5.0 }).unwrap_err(),
        ExperimentError::UnstableStep { .. }
    ));
    assert!(too_long(run(Solver::Rk4 { step: 1e-12 }).unwrap_err()));
    assert!(run(Solver::Rk4 { step: 0.01 }).is_ok());
    for (rtol, atol) in [(1.0, 1e-9), (1e-16, 1e-9), (1e-9, 0.5)] {
        let e = run(Solver::Dop853 { rtol, atol }).unwrap_err();
        assert!(
            matches!(e, ExperimentError::DoesNotFit { .. }),
            "{rtol} {atol}: {e}"
        );
    }
    assert!(
        run(Solver::Dop853 {
            rtol: 1e-9,
            atol: 1e-12
        })
        .is_ok()
    );
}

/// `simulate_cancellable` is `simulate` (every sample and the escape time, bit for bit) until
/// its progress is cancelled; cancelled before or during a run it stops with `Cancelled`.
#[test]
fn a_simulation_is_the_same_until_cancelled_and_stops_when_it_is() {
    use roadchaos_escape::{ExperimentError, Sampling, Solver, simulate, simulate_cancellable};
    let solver = Solver::Dop853 {
        rtol: 1e-10,
        atol: 1e-12,
    };
    let escaping = ForcedLinear {
        damping: 0.0,
        bound: 3.0,
    };
    let sampling = Sampling {
        discard: 0.0,
        record: 400.0,
        dt: 0.1,
    };
    for osc in [OSC, escaping] {
        let a = simulate(&osc, 1.0, 0.2, [0.0; 2], &sampling, solver).unwrap();
        let b = simulate_cancellable(
            &osc,
            1.0,
            0.2,
            [0.0; 2],
            &sampling,
            solver,
            &Progress::new(),
        )
        .unwrap();
        assert_eq!(a, b);
    }
    let cancelled = Progress::new();
    cancelled.cancel();
    let r = simulate_cancellable(&OSC, 1.0, 0.1, [0.0; 2], &sampling, solver, &cancelled);
    assert_eq!(r.unwrap_err(), ExperimentError::Cancelled);
    // a run of 10⁸ time units, cancelled from another thread after 50 ms
    let long = Sampling {
        discard: 1e8,
        record: 1.0,
        dt: 0.5,
    };
    let p = Progress::new();
    let r = std::thread::scope(|s| {
        s.spawn(|| {
            std::thread::sleep(std::time::Duration::from_millis(50));
            p.cancel();
        });
        simulate_cancellable(&OSC, 1.0, 0.1, [0.0; 2], &long, solver, &p)
    });
    assert_eq!(r.unwrap_err(), ExperimentError::Cancelled);
}
