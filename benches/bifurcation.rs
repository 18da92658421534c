//! Continuation and brute-force diagrams of the quarter car (the targets of the bifurcation
//! issue: a 200-point branch in ≤ 1 s on one core; a 400-value diagram with 100 strobe points
//! each in ≤ 2 s on 2 cores).
//!
//! - `bifurcation/branch`: the frequency response at a = 0.08 from ω = 2.5 down, 200 points of
//!   pseudo-arclength continuation (multiple shooting, DOP853 with the variational equations,
//!   special points located), with 4 and with 8 shooting segments; one thread.
//! - `bifurcation/diagram`: the stroboscopic diagram at ω = 1.5 over 400 values of a in
//!   [0.10, 0.1225], 200 transient periods and 100 strobe points each, up and down (two
//!   threads), at the sweeps' RK4 step (168 steps per period) and at 256.
//!
//! - `bifurcation/linear_solver`: Newton's correction of the orbit at ω = 1.5, a = 0.08 from its
//!   guess with `M` = 8, 16, 32, 128 shooting segments (`4 M` unknowns), dense against sparse
//!   LU (the crossover sets `SPARSE_FROM`).
//!
//! Run: `cargo bench -p roadchaos-benches --bench bifurcation`.

use std::f64::consts::TAU;
use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use roadchaos_bifurcation::{
    DiagramSettings, Forced, LinearSolver, PeriodicOrbits, Progress, Settings, continuation,
    correct, stroboscopic,
};
use roadchaos_model::{Harmonic, QuarterCar, Variant, presets};

fn car(a: f64, omega: f64) -> QuarterCar<Harmonic> {
    QuarterCar::new(presets::PAPER, Harmonic { a, omega }, Variant::AsPrinted).unwrap()
}

fn branch(c: &mut Criterion) {
    let family = Forced {
        system: |omega: f64| car(0.08, omega),
        period: |omega: f64| TAU / omega,
    };
    let mut g = c.benchmark_group("bifurcation/branch");
    g.sample_size(10);
    for segments in [4, 8] {
        let orbits = PeriodicOrbits::<_, 4, 20>::new(&family, segments, 2.5).unwrap();
        let guess = orbits.guess([0.0; 4], 2.5, None).unwrap();
        let settings = Settings {
            lambda_min: 0.5,
            ds: 0.01,
            ds_max: 0.02,
            max_points: 200,
            ..Settings::default()
        };
        g.bench_function(format!("200_points/segments_{segments}"), |b| {
            b.iter(|| {
                let br = continuation(&orbits, black_box(&guess), 2.5, -1.0, &settings).unwrap();
                assert_eq!(br.points.len(), 200);
                br.special.len()
            })
        });
    }
    g.finish();
}

fn linear_solver(c: &mut Criterion) {
    let family = Forced {
        system: |a: f64| car(a, 1.5),
        period: |_a: f64| TAU / 1.5,
    };
    let mut g = c.benchmark_group("bifurcation/linear_solver");
    g.sample_size(10);
    for segments in [8, 16, 32, 128] {
        let orbits = PeriodicOrbits::<_, 4, 20>::new(&family, segments, 0.08).unwrap();
        let guess = orbits.guess([0.0; 4], 0.08, None).unwrap();
        for (name, solver) in [
            ("dense", LinearSolver::Dense),
            ("sparse", LinearSolver::Sparse),
        ] {
            let settings = Settings {
                linear_solver: solver,
                ..Settings::default()
            };
            g.bench_function(format!("correct/segments_{segments}/{name}"), |b| {
                b.iter(|| correct(&orbits, black_box(&guess), 0.08, &settings).unwrap())
            });
        }
    }
    g.finish();
}

fn diagram(c: &mut Criterion) {
    let family = Forced {
        system: |a: f64| car(a, 1.5),
        period: |_a: f64| TAU / 1.5,
    };
    let amps: Vec<f64> = (0..400).map(|i| 0.10 + 0.0225 * i as f64 / 399.0).collect();
    let mut g = c.benchmark_group("bifurcation/diagram");
    g.sample_size(10);
    // 168 steps per period is the sweeps' RK4 step at ω = 1.5 (h = 0.0249 ≤ 0.025); 256 the
    // xtask item's
    for steps in [168, 256] {
        let settings = DiagramSettings {
            transient_periods: 200,
            strobe_points: 100,
            steps_per_period: steps,
        };
        g.bench_function(format!("400_values_100_strobe/steps_{steps}"), |b| {
            b.iter(|| {
                let d = stroboscopic(
                    &family,
                    black_box(&amps),
                    [0.0; 4],
                    &settings,
                    &|y| y[0].abs() > 0.5,
                    &Progress::new(),
                )
                .unwrap();
                d.up.strobe.len() + d.down.strobe.len()
            })
        });
    }
    g.finish();
}

criterion_group!(benches, branch, linear_solver, diagram);
criterion_main!(benches);
