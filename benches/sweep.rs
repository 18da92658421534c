//! Classifying sweep points. Two questions:
//!
//! - `sweep/row_of_8`: the adaptive reference (`classify`, DOP853 at 1e-9 plus the variational
//!   equations, one point at a time) against the batched classification (`classify_row`, RK4
//!   with tangents, 8 amplitudes per SIMD batch), single-threaded, one frequency's row of 8
//!   amplitudes from periodic to escaping, T = 1000.
//! - `sweep/plane`: a 20 × 50 part of the default (ω, a) plane (ω in [0.5, 4], a log-spaced in
//!   [1e-4, 0.5], T = 1000) through `sweep`, full length against early stopping (settled
//!   periodic orbits, lane refill), on all cores.
//!
//! Run: `cargo bench -p roadchaos-benches --bench sweep`.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use roadchaos_escape::{Axis, Progress, RunLength, Settling, classify, classify_row, sweep};
use roadchaos_model::{QuarterCarOscillator, Variant, presets};

const AMPS: [f64; 8] = [1e-4, 1e-3, 0.01, 0.03, 0.05, 0.08, 0.12115, 0.3];

fn row_of_8(c: &mut Criterion) {
    let car = QuarterCarOscillator::new(presets::PAPER, Variant::AsPrinted).unwrap();
    let mut g = c.benchmark_group("sweep/row_of_8");
    g.throughput(Throughput::Elements(AMPS.len() as u64));
    for (name, omega) in [("omega_1.5", 1.5), ("omega_3", 3.0)] {
        g.bench_function(format!("adaptive_reference/{name}"), |b| {
            b.iter(|| AMPS.map(|a| classify(&car, black_box(omega), a, 1000.0).unwrap().class()))
        });
        g.bench_function(format!("batched/{name}"), |b| {
            b.iter(|| {
                classify_row(&car, black_box(omega), &AMPS, 1000.0)
                    .unwrap()
                    .iter()
                    .map(|o| o.class())
                    .collect::<Vec<_>>()
            })
        });
    }
    g.finish();
}

fn plane(c: &mut Criterion) {
    let car = QuarterCarOscillator::new(presets::PAPER, Variant::AsPrinted).unwrap();
    let omegas = Axis::linear(0.5, 4.0, 20).unwrap().values();
    let amps = Axis::logarithmic(1e-4, 0.5, 50).unwrap().values();
    let mut g = c.benchmark_group("sweep/plane");
    g.throughput(Throughput::Elements((omegas.len() * amps.len()) as u64));
    for (name, length) in [
        ("full_length", RunLength::Full),
        ("settling", RunLength::Settling(Settling::default())),
    ] {
        g.bench_function(name, |b| {
            b.iter(|| {
                sweep(
                    &car,
                    black_box(&omegas),
                    &amps,
                    1000.0,
                    length,
                    &Progress::new(),
                )
                .unwrap()
                .len()
            })
        });
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10).measurement_time(std::time::Duration::from_secs(4));
    targets = row_of_8, plane
}
criterion_main!(benches);
