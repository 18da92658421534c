//! The Helmholtz-Thompson oscillator through the same code as the quarter car: its Melnikov
//! curve (closed form = quadrature; the orbit is the homoclinic one), its sweep and basin, and
//! escape from rest only above the Melnikov curve.

use roadchaos_escape::{Axis, Class, Progress, RunLength, Settling, basin, sweep};
use roadchaos_melnikov::{
    helmholtz_critical_forcing, helmholtz_critical_forcing_by_quadrature, helmholtz_orbit,
};
use roadchaos_model::{HT_BARRIER, HelmholtzThompson};

#[test]
fn closed_form_equals_quadrature_and_the_orbit_is_homoclinic() {
    for omega in [0.3, 0.8, 1.0, 1.7, 3.0] {
        let c = helmholtz_critical_forcing(0.1, omega).unwrap();
        let q = helmholtz_critical_forcing_by_quadrature(0.1, omega).unwrap();
        assert!((c - q).abs() < 1e-10 * c, "ω = {omega}: {c} vs {q}");
    }
    for s in [-20.0, -3.0, -0.5, 0.0, 0.7, 4.0] {
        let (x, v) = helmholtz_orbit(s);
        let energy = 0.5 * v * v + HelmholtzThompson::potential(x);
        assert!((energy - HT_BARRIER).abs() < 1e-14, "s = {s}: H = {energy}");
        // it solves x'' = x² − x: central difference of v
        let d = 1e-4;
        let acc = (helmholtz_orbit(s + d).1 - helmholtz_orbit(s - d).1) / (2.0 * d);
        assert!((acc - (x * x - x)).abs() < 1e-7, "s = {s}");
    }
    assert!(helmholtz_critical_forcing(0.1, 0.0).is_err());
}

/// Escape from rest needs more forcing than the Melnikov curve, at every frequency of a grid
/// (the tangle precedes escape from the bottom of the well), and the grid does escape: the
/// check is not empty.
#[test]
fn escape_from_rest_lies_above_the_melnikov_curve() {
    let ht = HelmholtzThompson::new(0.1).unwrap();
    let omegas = Axis::linear(0.4, 1.6, 13).unwrap().values();
    let amps = Axis::logarithmic(1e-3, 0.5, 30).unwrap().values();
    let points = sweep(
        &ht,
        &omegas,
        &amps,
        500.0,
        RunLength::Settling(Settling::default()),
        &Progress::new(),
    )
    .unwrap();
    let mut escaped = 0;
    for p in &points {
        if p.outcome.class() == Class::Escaped {
            let fc = helmholtz_critical_forcing(0.1, p.omega).unwrap();
            assert!(
                p.a > fc,
                "ω = {}: escaped at F = {} below F_M = {fc}",
                p.omega,
                p.a
            );
            escaped += 1;
        }
    }
    assert!(escaped > 20, "only {escaped} points escaped");
    // and small forcing stays: periodic with a negative exponent
    let first = points[0].outcome;
    assert_eq!(first.class(), Class::Periodic);
    // the full-length run classes the same plane alike
    let full = sweep(
        &ht,
        &omegas,
        &amps,
        500.0,
        RunLength::Full,
        &Progress::new(),
    )
    .unwrap();
    let same = full
        .iter()
        .zip(&points)
        .filter(|(f, e)| f.outcome.class() == e.outcome.class())
        .count();
    assert!(same * 100 >= 99 * full.len(), "{same} of {}", full.len());
}

/// The unforced basin is the well; strong resonant forcing erodes it.
#[test]
fn basin_of_the_helmholtz_thompson_oscillator() {
    let ht = HelmholtzThompson::new(0.1).unwrap();
    let x0 = Axis::linear(-0.8, 1.2, 25).unwrap().values();
    let v0 = Axis::linear(-0.8, 0.8, 25).unwrap().values();
    let calm = basin(&ht, 0.8, 0.0, &x0, &v0, 0.01, 100.0, &Progress::new()).unwrap();
    assert!((calm.gim() - 1.0).abs() < 1e-15, "GIM {}", calm.gim());
    let forced = basin(&ht, 0.8, 0.08, &x0, &v0, 0.01, 100.0, &Progress::new()).unwrap();
    assert!(
        forced.gim() < 0.9 && forced.gim() > 0.0,
        "GIM {}",
        forced.gim()
    );
}
