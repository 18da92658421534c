//! The quarter car through the generic experiments of `roadchaos-escape`: the same numbers as
//! the quarter-car-only code it replaced (golden files written by that code), the batched
//! classification against the adaptive reference, early stopping against the full-length run,
//! and the basin's escape times against scalar RK4.

use roadchaos_escape::{
    Axis, Class, Outcome, Progress, RunLength, Settling, basin, classify, classify_row,
    escape_times, sweep,
};
use roadchaos_model::{
    EscapeRule, Harmonic, QuarterCar, QuarterCarOscillator, UnsprungResponse, Variant, presets,
};
use roadchaos_ode::{Discard, Integrator, Options, Output, Rk4, Termination};

fn car(variant: Variant) -> QuarterCarOscillator {
    QuarterCarOscillator::new(presets::PAPER, variant).unwrap()
}

/// The golden files' rows (two header lines: a comment and the column names).
fn golden(name: &str) -> Vec<Vec<String>> {
    let path = format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .skip(2)
        .map(|l| l.split(',').map(str::to_owned).collect())
        .collect()
}

fn e10(v: f64) -> String {
    format!("{v:.10e}")
}

/// A 7 × 9 sweep at T = 300 through the generic full-length path equals, digit for digit, what
/// the quarter-car-only `roadchaos sweep` wrote before the redesign (class, escape time −1 for
/// none, λ and K NaN where not computed).
#[test]
fn full_length_sweep_equals_the_code_it_replaced() {
    for (variant, file) in [
        (Variant::AsPrinted, "sweep_printed_7x9_t300.csv"),
        (Variant::Derived, "sweep_derived_7x9_t300.csv"),
    ] {
        let omegas = Axis::linear(0.5, 4.0, 7).unwrap().values();
        let amps = Axis::logarithmic(1e-3, 0.5, 9).unwrap().values();
        let points = sweep(
            &car(variant),
            &omegas,
            &amps,
            300.0,
            RunLength::Full,
            &Progress::new(),
        )
        .unwrap();
        let rows = golden(file);
        assert_eq!(points.len(), rows.len());
        let mut escaped = 0;
        for (p, r) in points.iter().zip(&rows) {
            let o = p.outcome;
            let want = [
                e10(p.omega),
                e10(p.a),
                o.class().code().to_string(),
                e10(o.escape_time().unwrap_or(-1.0)),
                e10(o.lyapunov().unwrap_or(f64::NAN)),
                e10(match o {
                    Outcome::Bounded { k, .. } => k,
                    _ => f64::NAN,
                }),
            ];
            assert_eq!(r[..], want[..], "{variant:?}");
            escaped += usize::from(o.class() == Class::Escaped);
        }
        assert!(escaped > 0 && escaped < rows.len());
    }
}

/// The basin at ω = 1.5, a = 0.05 on a 12 × 10 grid equals the old `roadchaos basin` output.
#[test]
fn basin_equals_the_code_it_replaced() {
    let y0 = Axis::linear(-0.3, 0.3, 12).unwrap().values();
    let v0 = Axis::linear(-0.3, 0.3, 10).unwrap().values();
    let b = basin(
        &car(Variant::AsPrinted),
        1.5,
        0.05,
        &y0,
        &v0,
        0.01,
        100.0,
        &Progress::new(),
    )
    .unwrap();
    let rows = golden("basin_a0.05_12x10_t100.csv");
    assert_eq!(rows.len(), b.escape.len());
    for (k, r) in rows.iter().enumerate() {
        let want = [
            e10(y0[k / 10]),
            e10(v0[k % 10]),
            e10(b.escape[k].unwrap_or(-1.0)),
            u8::from(b.in_well[k]).to_string(),
        ];
        assert_eq!(r[..], want[..]);
    }
    assert!(b.gim() > 0.0 && b.gim() < 1.0, "GIM {}", b.gim());
}

#[test]
fn classes_at_the_extremes() {
    let o = classify(&car(Variant::AsPrinted), 1.5, 0.5, 300.0).unwrap();
    assert!(
        matches!(o, Outcome::Escaped(t) if t > 0.0 && t < 10.0),
        "{o:?}"
    );
    match classify(&car(Variant::Derived), 1.5, 0.001, 1000.0).unwrap() {
        o @ Outcome::Bounded { lyapunov, k } => {
            assert!(lyapunov < 0.0, "λ = {lyapunov}");
            assert!(k < 0.5, "K = {k}");
            assert_eq!(o.class(), Class::Periodic);
        }
        other => panic!("expected bounded, got {other:?}"),
    }
    assert!(classify(&car(Variant::Derived), 0.0, 0.001, 1000.0).is_err());
    assert!(classify_row(&car(Variant::Derived), 1.5, &[f64::NAN], 10.0).is_err());
}

/// The batched classification (RK4 with tangents, 8 lanes) agrees with the adaptive reference
/// (DOP853 at 1e-9, variational equations) point by point: the same class, escape within a
/// forcing period where the escape is quick, and the Lyapunov exponents of bounded points within
/// 2e-3 (the RK4 step error and the different renormalisation grids).
#[test]
fn batched_classification_equals_the_adaptive_reference() {
    let amps = [1e-3, 0.01, 0.03, 0.05, 0.08, 0.3, 0.4, 0.5, 0.002];
    for (variant, omega) in [(Variant::AsPrinted, 1.5), (Variant::Derived, 2.5)] {
        let batch = classify_row(&car(variant), omega, &amps, 600.0).unwrap();
        assert_eq!(batch.len(), amps.len());
        let mut bounded = 0;
        for (&a, b) in amps.iter().zip(&batch) {
            let r = classify(&car(variant), omega, a, 600.0).unwrap();
            assert_eq!(
                b.class(),
                r.class(),
                "{variant:?} ω = {omega}, a = {a}: {b:?} vs {r:?}"
            );
            match (*b, r) {
                (Outcome::Escaped(tb), Outcome::Escaped(tr)) if tr < 50.0 => {
                    assert!(
                        (tb - tr).abs() < std::f64::consts::TAU / omega,
                        "{tb} vs {tr}"
                    );
                }
                (Outcome::Bounded { lyapunov: lb, .. }, Outcome::Bounded { lyapunov: lr, .. }) => {
                    assert!((lb - lr).abs() < 2e-3, "a = {a}: λ {lb} vs {lr}");
                    bounded += 1;
                }
                _ => {}
            }
        }
        assert!(
            bounded >= 3,
            "{variant:?}: only {bounded} bounded points compared"
        );
    }
}

/// Early stopping against the full-length run on a 40 × 40 grid of the default plane
/// (T = 1000): the same class on ≥ 99.9 % of the points, most bounded points settled early,
/// and λ within 1e-3 where both are defined — except where the full-length estimate itself has
/// not converged, which a 16 times longer full-length run shows: there it moves to within
/// 3e-4 of the Floquet exponent.
#[test]
fn settling_agrees_with_the_full_length_run() {
    let osc = car(Variant::AsPrinted);
    let omegas = Axis::linear(0.5, 4.0, 40).unwrap().values();
    let amps = Axis::logarithmic(1e-4, 0.5, 40).unwrap().values();
    let full = sweep(
        &osc,
        &omegas,
        &amps,
        1000.0,
        RunLength::Full,
        &Progress::new(),
    )
    .unwrap();
    let early = sweep(
        &osc,
        &omegas,
        &amps,
        1000.0,
        RunLength::Settling(Settling::default()),
        &Progress::new(),
    )
    .unwrap();
    let mut same_class = 0;
    let (mut settled, mut bounded, mut compared, mut unconverged) = (0, 0, 0, 0);
    for (f, e) in full.iter().zip(&early) {
        assert_eq!((f.omega, f.a), (e.omega, e.a));
        same_class += usize::from(f.outcome.class() == e.outcome.class());
        if f.outcome.class() == e.outcome.class() && f.outcome.class() == Class::Escaped {
            let (tf, te) = (
                f.outcome.escape_time().unwrap(),
                e.outcome.escape_time().unwrap(),
            );
            assert!(
                (tf - te).abs() < 1e-6 * tf.max(1.0) || tf > 100.0,
                "escape {tf} vs {te}"
            );
        }
        bounded += usize::from(f.outcome.lyapunov().is_some());
        settled += usize::from(e.outcome.period().is_some());
        if let (Some(lf), Some(le)) = (f.outcome.lyapunov(), e.outcome.lyapunov()) {
            compared += 1;
            if (lf - le).abs() > 1e-3 {
                let long = classify_row(&osc, f.omega, &[f.a], 16_000.0).unwrap()[0];
                let ll = long.lyapunov().unwrap();
                assert!(
                    (ll - le).abs() < 3e-4,
                    "ω = {}, a = {}: λ full {lf}, settled {le}, 16× longer {ll}",
                    f.omega,
                    f.a
                );
                unconverged += 1;
            }
        }
    }
    let n = full.len();
    assert!(
        same_class * 1000 >= 999 * n,
        "{same_class} of {n} classes agree"
    );
    assert!(
        settled * 10 >= 9 * bounded,
        "only {settled} of {bounded} bounded points settled"
    );
    assert!(
        unconverged * 100 <= compared,
        "{unconverged} of {compared} exponents differ"
    );
}

/// Each lane of the batch escapes when the scalar RK4 (same step, escape event located on
/// its dense output) does: within the step that contains the scalar crossing.
#[test]
fn batched_escape_times_match_scalar_rk4() {
    let (omega, a, h) = (1.5, 0.12115, 0.01);
    let states: Vec<[f64; 4]> = (0..11)
        .map(|k| [-0.2 + 0.04 * k as f64, 0.05, 0.01, 0.0])
        .collect();
    let batch = escape_times(
        &car(Variant::AsPrinted),
        omega,
        a,
        &states,
        h,
        300.0,
        &Progress::new(),
    )
    .unwrap();
    let single =
        QuarterCar::new(presets::PAPER, Harmonic { a, omega }, Variant::AsPrinted).unwrap();
    let event = [EscapeRule::new(presets::PAPER.a3, 2.0).unwrap().event()];
    let mut escaped = 0;
    for (s, b) in states.iter().zip(&batch) {
        let sol = Integrator::new(Rk4::new(), Options::default().fixed_step(h))
            .solve_with_events(&single, 0.0, *s, 300.0, Output::None, &event, &mut Discard)
            .unwrap();
        match (sol.termination, b) {
            (Termination::Event { .. }, Some(tb)) => {
                assert!(
                    sol.t <= *tb + 1e-9 && sol.t > tb - h - 1e-9,
                    "{} vs {tb}",
                    sol.t
                );
                escaped += 1;
            }
            (Termination::Event { .. }, None) => panic!("scalar escaped at {}", sol.t),
            (_, Some(tb)) => panic!("batch escaped at {tb}, scalar not"),
            _ => {}
        }
    }
    assert!(escaped > 0, "no state escaped: the test checks nothing");
}

/// With no road the well is safe (GIM = LIM = IF = 1) and the unsprung steady state is zero;
/// outside the well the states escape.
#[test]
fn unforced_basin_is_the_well() {
    let g: Vec<f64> = (0..12).map(|k| -0.3 + 0.6 * k as f64 / 11.0).collect();
    let b = basin(
        &car(Variant::AsPrinted),
        1.5,
        0.0,
        &g,
        &g,
        0.01,
        50.0,
        &Progress::new(),
    )
    .unwrap();
    assert!(
        b.initial
            .iter()
            .all(|s| s[2].abs() < 1e-300 && s[3].abs() < 1e-300)
    );
    assert!((b.gim() - 1.0).abs() < 1e-15 && (b.lim() - 1.0).abs() < 1e-15);
    assert!(
        b.escape
            .iter()
            .zip(&b.in_well)
            .any(|(t, inn)| !inn && t.is_some())
    );
    assert!(
        basin(
            &car(Variant::AsPrinted),
            1.5,
            0.1,
            &[2.0],
            &[2.0],
            0.01,
            10.0,
            &Progress::new()
        )
        .is_err()
    );
    assert!(
        escape_times(
            &car(Variant::AsPrinted),
            1.5,
            0.1,
            &[[0.0; 4]],
            0.0,
            10.0,
            &Progress::new()
        )
        .is_err()
    );
}

/// The steady state solves the unsprung equation with y frozen: x2'' + k2 x2' + A2 M x2
/// equals the road forcing at τ = 0 (checked by finite differences of the closed form).
#[test]
fn steady_state_solves_the_frozen_unsprung_equation() {
    let (omega, a) = (1.5, 0.1);
    let p = presets::PAPER;
    let r = UnsprungResponse::new(&p, Variant::AsPrinted, omega).unwrap();
    let at = |tau: f64| r.gain * a * (omega * tau + r.phi - r.psi).cos();
    let [x, dx] = r.state_at_zero(omega, a);
    let d = 1e-4;
    assert!((x - at(0.0)).abs() < 1e-15);
    assert!((dx - (at(d) - at(-d)) / (2.0 * d)).abs() < 1e-7);
    let ddx = (at(d) - 2.0 * at(0.0) + at(-d)) / (d * d);
    // printed Eq. 8: k2 = k0 = C2; road x0 = a cos ωτ, dx0 = −aω sin ωτ
    let lhs = ddx + p.c2 * dx + p.a2 * p.m_ratio * x;
    let rhs = p.m_ratio * a * p.a2; // at τ = 0 the sin term vanishes
    assert!((lhs - rhs).abs() < 1e-5, "{lhs} vs {rhs}");
}
