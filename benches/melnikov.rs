//! Critical amplitude curves: 10^4 frequencies in closed form, 100 by quadrature, and one
//! splitting-distance measurement on the computed manifolds.
//! Run: `cargo bench -p roadchaos-benches --bench melnikov`.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use roadchaos_melnikov::{ReducedOscillator, corrected, corrected_by_quadrature, eq18_as_printed};
use roadchaos_model::{Variant, presets};

fn curves(c: &mut Criterion) {
    let p = presets::PAPER;
    let mut g = c.benchmark_group("melnikov/critical_curve");
    let grid: Vec<f64> = (1..=10_000).map(|i| 5.0 * i as f64 / 10_000.0).collect();
    g.throughput(Throughput::Elements(grid.len() as u64));
    g.bench_function("eq18_as_printed_1e4", |b| {
        b.iter(|| {
            grid.iter()
                .map(|&w| eq18_as_printed(&p, w).unwrap())
                .sum::<f64>()
        })
    });
    g.bench_function("corrected_closed_form_1e4", |b| {
        b.iter(|| {
            grid.iter()
                .map(|&w| corrected(&p, Variant::Derived, w).unwrap())
                .sum::<f64>()
        })
    });
    let coarse: Vec<f64> = (1..=100).map(|i| 5.0 * i as f64 / 100.0).collect();
    g.throughput(Throughput::Elements(coarse.len() as u64));
    g.bench_function("corrected_quadrature_100", |b| {
        b.iter(|| {
            coarse
                .iter()
                .map(|&w| corrected_by_quadrature(&p, Variant::Derived, w).unwrap())
                .sum::<f64>()
        })
    });
    g.finish();
    let osc = ReducedOscillator {
        damping: 1e-3,
        a3: -16.0,
        force: 2e-3,
        omega: 1.5,
        phase: 0.0,
    };
    c.bench_function("melnikov/splitting_one_phase", |b| {
        b.iter(|| black_box(osc.splitting(black_box(0.3)).unwrap().distance))
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20).measurement_time(std::time::Duration::from_secs(3));
    targets = curves
}
criterion_main!(benches);
