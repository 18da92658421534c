//! Classifying sweep points: the adaptive reference (`classify`, DOP853 at 1e-9 plus the
//! variational equations, one point at a time) against the batched classification
//! (`classify_row`, RK4 with tangents, 8 amplitudes per SIMD batch), single-threaded, on one
//! frequency's row of 8 amplitudes from periodic to escaping, T = 1000.
//! Run: `cargo bench -p roadchaos-benches --bench sweep`.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use roadchaos_cli::sweep::{classify, classify_row};
use roadchaos_model::Variant;

const AMPS: [f64; 8] = [1e-4, 1e-3, 0.01, 0.03, 0.05, 0.08, 0.12115, 0.3];

fn sweep(c: &mut Criterion) {
    let mut g = c.benchmark_group("sweep/row_of_8");
    g.throughput(Throughput::Elements(AMPS.len() as u64));
    for (name, omega) in [("omega_1.5", 1.5), ("omega_3", 3.0)] {
        g.bench_function(format!("adaptive_reference/{name}"), |b| {
            b.iter(|| {
                AMPS.map(|a| classify(Variant::AsPrinted, black_box(omega), a, 1000.0))
                    .map(|o| o.class())
            })
        });
        g.bench_function(format!("batched/{name}"), |b| {
            b.iter(|| {
                classify_row(Variant::AsPrinted, black_box(omega), &AMPS, 1000.0)
                    .iter()
                    .map(|o| o.class())
                    .collect::<Vec<_>>()
            })
        });
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10).measurement_time(std::time::Duration::from_secs(4));
    targets = sweep
}
criterion_main!(benches);
