//! Trajectory-steps per second of fixed-step RK4 on the quarter car: one trajectory through the
//! scalar driver, and batches of 4, 8 and 16 lanes (amplitudes at one frequency) through
//! `rk4_batch`, single-threaded. Run: `cargo bench -p roadchaos-benches --bench batch`.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use roadchaos_model::{Harmonic, QuarterCar, QuarterCarBatch, Variant, presets};
use roadchaos_ode::{Discard, Integrator, Options, Output, Rk4, rk4_batch};

const STEPS: u64 = 10_000;
const H: f64 = 0.01;

fn batch<const L: usize>(c: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>) {
    let a: [f64; L] = std::array::from_fn(|l| 0.01 + 0.1 * l as f64 / L as f64);
    let sys = QuarterCarBatch::new(presets::PAPER, 1.5, a, Variant::Derived).unwrap();
    c.throughput(Throughput::Elements(L as u64 * STEPS));
    c.bench_function(format!("batch_{L}"), |b| {
        b.iter(|| {
            let mut y = [[0.0; L]; 4];
            black_box(rk4_batch(&sys, 0.0, &mut y, H, STEPS, |_, _| false));
            y
        })
    });
}

fn steppers(c: &mut Criterion) {
    let mut g = c.benchmark_group("rk4/quarter_car");
    let car = QuarterCar::new(
        presets::PAPER,
        Harmonic {
            a: 0.08,
            omega: 1.5,
        },
        Variant::Derived,
    )
    .unwrap();
    g.throughput(Throughput::Elements(STEPS));
    g.bench_function("scalar_driver", |b| {
        b.iter(|| {
            Integrator::new(Rk4::new(), Options::default().fixed_step(H))
                .solve(
                    &car,
                    0.0,
                    [0.0; 4],
                    STEPS as f64 * H,
                    Output::None,
                    &mut Discard,
                )
                .unwrap()
                .y
        })
    });
    batch::<4>(&mut g);
    batch::<8>(&mut g);
    batch::<16>(&mut g);
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20).measurement_time(std::time::Duration::from_secs(3));
    targets = steppers
}
criterion_main!(benches);
