//! The paper's quarter car at ω = 1.5: the resonant orbit from a = 0 followed in the road
//! amplitude a until it folds or doubles its period, with its Floquet multipliers.
//!
//! `cargo run --release --example quarter_car -p roadchaos-bifurcation [a_max]`

use std::f64::consts::TAU;

use roadchaos_bifurcation::{Forced, PeriodicOrbits, Settings, continuation};
use roadchaos_model::{Harmonic, QuarterCar, Variant, presets};

fn main() {
    if std::env::args().nth(2).as_deref() == Some("response") {
        response();
        return;
    }
    let a_max: f64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(0.125);
    let omega = 1.5;
    let family = Forced {
        system: move |a: f64| {
            QuarterCar::new(presets::PAPER, Harmonic { a, omega }, Variant::AsPrinted)
                .expect("the paper's parameters")
        },
        period: move |_a: f64| TAU / omega,
    };
    let a0 = 0.005;
    let orbits = PeriodicOrbits::<_, 4, 20>::new(&family, 4, a0).expect("segments");
    let guess = orbits.guess([0.0; 4], a0, None).expect("a guess");
    let settings = Settings {
        lambda_max: a_max,
        ds: 0.005,
        ds_max: 0.01,
        max_points: 400,
        ..Settings::default()
    };
    let started = std::time::Instant::now();
    let branch = continuation(&orbits, &guess, a0, 1.0, &settings).expect("a branch");
    println!(
        "{} points in {:.3} s, a from {} to {}",
        branch.points.len(),
        started.elapsed().as_secs_f64(),
        branch.points[0].lambda,
        branch.points.last().map_or(f64::NAN, |p| p.lambda)
    );
    for s in &branch.special {
        let mu: Vec<String> = s
            .point
            .multipliers
            .iter()
            .map(|m| format!("{:.5}{:+.5}i", m.re, m.im))
            .collect();
        println!(
            "{:<16} a = {:.8}  multipliers {}",
            s.kind.label(),
            s.point.lambda,
            mu.join(" ")
        );
    }
    for p in branch
        .points
        .iter()
        .step_by((branch.points.len() / 12).max(1))
    {
        let amp = orbits.amplitude(&p.x, p.lambda, 0).unwrap_or(f64::NAN);
        let max_mu = p.multipliers.iter().map(|m| m.norm()).fold(0.0, f64::max);
        println!(
            "a = {:.6}  max|y| = {:.5}  max|mu| = {:.6}  stable {}",
            p.lambda, amp, max_mu, p.stable
        );
    }
}

/// The frequency response at a = 0.08 (run with `response` as the second argument).
#[allow(dead_code)]
fn response() {
    let a = 0.08;
    let family = Forced {
        system: move |omega: f64| {
            QuarterCar::new(presets::PAPER, Harmonic { a, omega }, Variant::AsPrinted)
                .expect("the paper's parameters")
        },
        period: |omega: f64| TAU / omega,
    };
    let w0 = 2.5;
    let orbits = PeriodicOrbits::<_, 4, 20>::new(&family, 4, w0).expect("segments");
    let guess = orbits.guess([0.0; 4], w0, None).expect("a guess");
    let settings = Settings {
        lambda_min: 0.5,
        ds: 0.01,
        ds_max: 0.02,
        max_points: 3000,
        ..Settings::default()
    };
    let started = std::time::Instant::now();
    let branch = continuation(&orbits, &guess, w0, -1.0, &settings);
    match &branch {
        Ok(b) => {
            println!(
                "{} points in {:.3} s, to ω = {}",
                b.points.len(),
                started.elapsed().as_secs_f64(),
                b.points.last().unwrap().lambda
            );
            for s in &b.special {
                println!("{:<16} ω = {:.8}", s.kind.label(), s.point.lambda);
            }
            for p in b.points.iter().step_by((b.points.len() / 30).max(1)) {
                let amp = orbits.amplitude(&p.x, p.lambda, 0).unwrap_or(f64::NAN);
                println!(
                    "ω = {:.6}  max|y| = {:.5} stable {}",
                    p.lambda, amp, p.stable
                );
            }
        }
        Err(e) => println!("{e}"),
    }
}
