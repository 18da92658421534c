//! The paper's quarter car at ω = 1.5: the resonant orbit from a = 0 followed in the road
//! amplitude a until it loses stability, with its Floquet multipliers; then the frequency
//! response at a = 0.08 with its folds.
//!
//! `cargo run --release --example quarter_car -p roadchaos-bifurcation [a_max]`

use std::f64::consts::TAU;

use roadchaos_bifurcation::{Forced, PeriodicOrbits, Settings, continuation};
use roadchaos_model::{Harmonic, QuarterCar, Variant, presets};

fn car(a: f64, omega: f64) -> QuarterCar<Harmonic> {
    QuarterCar::new(presets::PAPER, Harmonic { a, omega }, Variant::AsPrinted)
        .expect("the paper's parameters")
}

fn main() {
    let a_max: f64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(0.125);
    // the resonant orbit in a at ω = 1.5
    let family = Forced {
        system: |a: f64| car(a, 1.5),
        period: |_a: f64| TAU / 1.5,
    };
    let a0 = 0.005;
    let orbits = PeriodicOrbits::<_, 4, 20>::new(&family, 4, a0).expect("segments");
    let guess = orbits.guess([0.0; 4], a0, None).expect("a guess");
    let settings = Settings {
        lambda_max: a_max,
        ds: 0.005,
        ds_max: 0.01,
        ..Settings::default()
    };
    let branch = continuation(&orbits, &guess, a0, 1.0, &settings).expect("a branch");
    println!("a-branch at ω = 1.5: {} points", branch.points.len());
    for p in branch
        .points
        .iter()
        .step_by((branch.points.len() / 8).max(1))
    {
        let amp = orbits.amplitude(&p.x, p.lambda, 0).unwrap_or(f64::NAN);
        let max_mu = p.multipliers.iter().map(|m| m.norm()).fold(0.0, f64::max);
        println!(
            "  a = {:.6}  max|y| = {amp:.5}  max|μ| = {max_mu:.6}  stable {}",
            p.lambda, p.stable
        );
    }
    for s in &branch.special {
        println!("  {} at a = {:.8}", s.kind.label(), s.point.lambda);
    }
    // the frequency response at a = 0.08, down ω from 2.5
    let family = Forced {
        system: |omega: f64| car(0.08, omega),
        period: |omega: f64| TAU / omega,
    };
    let orbits = PeriodicOrbits::<_, 4, 20>::new(&family, 4, 2.5).expect("segments");
    let guess = orbits.guess([0.0; 4], 2.5, None).expect("a guess");
    let settings = Settings {
        lambda_min: 0.5,
        ds: 0.01,
        ds_max: 0.02,
        max_points: 3000,
        ..Settings::default()
    };
    let response = continuation(&orbits, &guess, 2.5, -1.0, &settings).expect("a branch");
    println!(
        "frequency response at a = 0.08: {} points",
        response.points.len()
    );
    for s in &response.special {
        println!("  {} at ω = {:.6}", s.kind.label(), s.point.lambda);
    }
}
