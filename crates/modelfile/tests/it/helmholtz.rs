//! `models/helmholtz-thompson.toml` gives what the built-in `HelmholtzThompson` gives: the
//! escape time of a simulation, the sweep's classes and exponents, the basin's cells.

use roadchaos_escape::{
    Outcome, Progress, RunLength, Sampling, Settling, Solver, basin, simulate, sweep,
};
use roadchaos_model::HelmholtzThompson;
use roadchaos_modelfile::{FileOscillator, ModelFile};

fn file_model(beta: f64) -> FileOscillator<2, 4> {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../models/helmholtz-thompson.toml"
    ))
    .unwrap();
    let file = ModelFile::parse(&text).unwrap();
    FileOscillator::new(&file, &[("beta", beta)]).unwrap()
}

#[test]
fn a_simulation_escapes_when_the_built_in_does() {
    let (built, file) = (HelmholtzThompson::new(0.1).unwrap(), file_model(0.1));
    let sampling = Sampling {
        discard: 0.0,
        record: 400.0,
        dt: 0.5,
    };
    let solver = Solver::Dop853 {
        rtol: 1e-10,
        atol: 1e-12,
    };
    for (omega, a) in [(0.85, 0.11), (0.8, 0.07), (0.9, 0.2)] {
        let b = simulate(&built, omega, a, [0.0, 0.0], &sampling, solver).unwrap();
        let f = simulate(&file, omega, a, [0.0, 0.0], &sampling, solver).unwrap();
        match (b.escaped_at, f.escaped_at) {
            (Some(tb), Some(tf)) => assert!((tb - tf).abs() <= 1e-9 * tb, "{tb} {tf}"),
            (None, None) => {}
            other => panic!("(ω, a) = ({omega}, {a}): {other:?}"),
        }
        assert_eq!(b.samples.len(), f.samples.len());
        for ((_, sb), (_, sf)) in b.samples.iter().zip(&f.samples) {
            assert!((sb[0] - sf[0]).abs() <= 1e-9, "{sb:?} {sf:?}");
        }
    }
}

#[test]
fn a_sweep_has_the_built_ins_classes_and_exponents() {
    let (built, file) = (HelmholtzThompson::new(0.1).unwrap(), file_model(0.1));
    let omegas = [0.6, 0.75, 0.85, 0.95];
    let amps: Vec<f64> = (0..12).map(|k| 0.01 + 0.01 * k as f64).collect();
    for length in [RunLength::Full, RunLength::Settling(Settling::default())] {
        let b = sweep(&built, &omegas, &amps, 300.0, length, &Progress::new()).unwrap();
        let f = sweep(&file, &omegas, &amps, 300.0, length, &Progress::new()).unwrap();
        let mut escaped = 0;
        for (pb, pf) in b.iter().zip(&f) {
            assert_eq!(pb.outcome.class(), pf.outcome.class(), "{pb:?} {pf:?}");
            match (pb.outcome, pf.outcome) {
                (Outcome::Escaped(tb), Outcome::Escaped(tf)) => {
                    escaped += 1;
                    assert!((tb - tf).abs() <= 1e-9 * tb);
                }
                (Outcome::Bounded { lyapunov: lb, .. }, Outcome::Bounded { lyapunov: lf, .. })
                | (
                    Outcome::Periodic { lyapunov: lb, .. },
                    Outcome::Periodic { lyapunov: lf, .. },
                ) => {
                    assert!((lb - lf).abs() <= 1e-9, "{pb:?} {pf:?}");
                }
                (ob, of) => assert_eq!(ob, of),
            }
        }
        assert!(
            escaped > 0 && escaped < b.len(),
            "{escaped} of {} escaped",
            b.len()
        );
    }
}

#[test]
fn a_basin_has_the_built_ins_cells() {
    let (built, file) = (HelmholtzThompson::new(0.1).unwrap(), file_model(0.1));
    let q: Vec<f64> = (0..24).map(|k| -0.8 + 0.08 * k as f64).collect();
    let p: Vec<f64> = (0..20).map(|k| -0.9 + 0.09 * k as f64).collect();
    let b = basin(&built, 0.85, 0.08, &q, &p, 0.01, 100.0, &Progress::new()).unwrap();
    let f = basin(&file, 0.85, 0.08, &q, &p, 0.01, 100.0, &Progress::new()).unwrap();
    assert_eq!(b.in_well, f.in_well);
    assert_eq!(b.escape.len(), f.escape.len());
    for (eb, ef) in b.escape.iter().zip(&f.escape) {
        assert_eq!(eb.is_some(), ef.is_some());
        if let (Some(tb), Some(tf)) = (eb, ef) {
            assert!((tb - tf).abs() <= 1e-9 * tb.max(1.0));
        }
    }
    assert_eq!(b.forced, f.forced);
    assert_eq!(b.unforced, f.unforced);
}

#[test]
fn escape_statistics_and_the_spectrum_are_the_built_ins() {
    use roadchaos_chaos::{LyapunovSettings, lyapunov_spectrum};
    use roadchaos_escape::{Oscillator, ensemble_escape};
    let (built, file) = (HelmholtzThompson::new(0.1).unwrap(), file_model(0.1));
    let solver = Solver::Dop853 {
        rtol: 1e-10,
        atol: 1e-12,
    };
    // an ensemble over amplitudes about the escape threshold at ω = 0.85
    let amplitude = |i: usize| 0.06 + 0.004 * i as f64;
    let b = ensemble_escape(
        16,
        |i| built.single(0.85, amplitude(i)),
        [0.0; 2],
        600.0,
        |y: &[f64; 2]| built.escape_margin(y),
        solver,
    )
    .unwrap();
    let f = ensemble_escape(
        16,
        |i| file.single(0.85, amplitude(i)),
        [0.0; 2],
        600.0,
        |y: &[f64; 2]| file.escape_margin(y),
        solver,
    )
    .unwrap();
    let escaped = b.probability().count;
    assert!(escaped > 0 && escaped < 16, "{escaped} of 16 escape");
    assert_eq!(f.probability().count, escaped);
    for (tb, tf) in b.times.iter().zip(&f.times) {
        match (tb, tf) {
            (Some(tb), Some(tf)) => assert!((tb - tf).abs() <= 1e-9 * tb),
            (None, None) => {}
            other => panic!("{other:?}"),
        }
    }
    let settings = LyapunovSettings {
        transient: 50.0,
        duration: 400.0,
        ..LyapunovSettings::default()
    };
    let sb =
        lyapunov_spectrum::<_, 2, 6>(&built.single(0.85, 0.05), 0.0, [0.0; 2], &settings).unwrap();
    let sf =
        lyapunov_spectrum::<_, 2, 6>(&file.single(0.85, 0.05), 0.0, [0.0; 2], &settings).unwrap();
    for (eb, ef) in sb.exponents.iter().zip(&sf.exponents) {
        assert!((eb - ef).abs() < 1e-9, "{eb} {ef}");
    }
    assert!((sf.sum() + 0.1).abs() < 1e-8);
}
