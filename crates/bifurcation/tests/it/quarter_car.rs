//! The paper's quarter car through the continuation: the resonant orbit at ω = 1.5 is stable
//! from a = 0 until a Neimark-Sacker point just past the escape threshold from rest, and its
//! Floquet exponent equals the one the early-stopping sweep of `roadchaos-escape` finds by its
//! own Newton iteration (two independent implementations).

use std::f64::consts::TAU;

use roadchaos_bifurcation::{
    Forced, Kind, PeriodicOrbits, Settings, ZeroProblem, continuation, correct,
};
use roadchaos_escape::{Outcome, Settling, classify_row_settling};
use roadchaos_model::{Harmonic, QuarterCar, QuarterCarOscillator, Variant, presets};

use crate::common;

fn family() -> Forced<impl Fn(f64) -> QuarterCar<Harmonic> + Sync, impl Fn(f64) -> f64 + Sync> {
    Forced {
        system: |a: f64| common::car(a, 1.5),
        period: |_a: f64| TAU / 1.5,
    }
}

#[test]
fn resonant_orbit_loses_stability_at_a_neimark_sacker_point() {
    let f = family();
    let orbits = PeriodicOrbits::<_, 4, 20>::new(&f, 4, 0.005).unwrap();
    let guess = orbits.guess([0.0; 4], 0.005, None).unwrap();
    let settings = Settings {
        lambda_max: 0.125,
        ds: 0.005,
        ds_max: 0.01,
        ..Settings::default()
    };
    let branch = continuation(&orbits, &guess, 0.005, 1.0, &settings).unwrap();
    let first = &branch.special[0];
    assert_eq!(first.kind, Kind::NeimarkSacker);
    let a = first.point.lambda;
    // past the escape threshold from rest (0.12092) and short of point '2' (0.12115)
    assert!(a > 0.1210 && a < presets::POINT_2.a, "a = {a}");
    let pair: Vec<_> = first
        .point
        .multipliers
        .iter()
        .filter(|m| (m.norm() - 1.0).abs() < 1e-8)
        .collect();
    assert_eq!(pair.len(), 2, "{:?}", first.point.multipliers);
    assert!((pair[0].im + pair[1].im).abs() < 1e-10 && pair[0].im.abs() > 0.5);
    // every point before it is stable, the next one is not
    assert!(branch.points[..=first.after].iter().all(|p| p.stable));
    assert!(!branch.points[first.after + 1].stable);
}

#[test]
fn floquet_exponent_equals_the_settling_sweeps() {
    let a = presets::POINT_1.a;
    let f = family();
    let orbits = PeriodicOrbits::<_, 4, 20>::new(&f, 4, a).unwrap();
    let x = correct(
        &orbits,
        &orbits.guess([0.0; 4], a, None).unwrap(),
        a,
        &Settings::default(),
    )
    .unwrap();
    let mu = orbits.multipliers(&x, a).unwrap();
    let ours = mu.iter().map(|m| m.norm()).fold(0.0, f64::max).ln() / (TAU / 1.5);
    let car = QuarterCarOscillator::new(presets::PAPER, Variant::AsPrinted).unwrap();
    let outcome = classify_row_settling(&car, 1.5, &[a], 1000.0, &Settling::default()).unwrap()[0];
    let Outcome::Periodic { .. } = outcome else {
        panic!("{outcome:?}")
    };
    let theirs = outcome.lyapunov().unwrap();
    // the sweep integrates with RK4 at h ≈ 0.025 (its Floquet exponent carries that error)
    assert!(
        (ours - theirs).abs() < 1e-4 * ours.abs().max(1e-3),
        "{ours} vs {theirs}"
    );
}

/// Two independent computations of point '1''s exponents: the Lyapunov spectrum of the
/// trajectory from rest (`roadchaos-chaos`: QR time averages of the variational equations, the
/// first 1000 time units discarded) and the Floquet exponents of the periodic orbit it settles
/// on (the shooting problem's monodromy matrix). Two complex pairs of multipliers: two equal
/// pairs of exponents, to 1e-4 over 3000 time units (without the transient the start from rest
/// leaves 3.6e-4 over 3000 and 3.7e-3 over 300).
#[test]
fn lyapunov_spectrum_of_point_1_is_its_orbits_floquet_exponents() {
    use roadchaos_chaos::{LyapunovSettings, lyapunov_spectrum};
    let f = family();
    let a = presets::POINT_1.a;
    let orbits = PeriodicOrbits::<_, 4, 20>::new(&f, 4, a).unwrap();
    let guess = orbits.guess([0.0; 4], a, None).unwrap();
    let x = correct(&orbits, &guess, a, &Settings::default()).unwrap();
    let floquet = orbits.floquet_exponents(&x, a).unwrap();
    assert!((floquet[0] - floquet[1]).abs() < 1e-12 && (floquet[2] - floquet[3]).abs() < 1e-12);
    // the multipliers' product is the monodromy's determinant: Σ exponents = the trace −0.506
    approx::assert_relative_eq!(floquet.iter().sum::<f64>(), -0.506, max_relative = 1e-8);
    let s = LyapunovSettings {
        transient: 1000.0,
        duration: 3000.0,
        renormalise_every: 1.0,
        tolerance: 1e-10,
    };
    let spectrum = lyapunov_spectrum::<_, 4, 20>(&common::car(a, 1.5), 0.0, [0.0; 4], &s).unwrap();
    for (l, q) in spectrum.exponents.iter().zip(&floquet) {
        assert!(
            (l - q).abs() < 1e-4,
            "spectrum {:?} against Floquet {floquet:?}",
            spectrum.exponents
        );
    }
}
