//! Invariants of the Rössler benchmark series (m = 3, τ = 6, maximum norm, the defaults a series
//! suggests): Rosenstein's and Kantz's divergence curves (box-assisted neighbour search) and the
//! Grassberger-Procaccia correlation sums in three dimensions (51 thresholds, one pass each).
//! Run: `cargo bench -p roadchaos-benches --bench invariants`.

mod rossler;

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use roadchaos_rqa::{
    CorrelationSettings, DivergenceSettings, Norm, Points, Progress, grassberger_procaccia,
    kantz_divergence, kantz_epsilon, rosenstein_divergence,
};

fn invariants(c: &mut Criterion) {
    let mut g = c.benchmark_group("invariants");
    g.sample_size(10);
    for n in [5_000usize, 20_000, 100_000] {
        let x = rossler::rossler_x(n + 12);
        let p = Points::delay_embedding(&x, 3, 6).unwrap();
        let s = DivergenceSettings::for_points(&p, Norm::Maximum).unwrap();
        let eps = kantz_epsilon(&p, &s, 10.0, &Progress::new()).unwrap();
        g.bench_with_input(BenchmarkId::new("rosenstein", n), &p, |b, p| {
            b.iter(|| black_box(rosenstein_divergence(p, &s, &Progress::new()).unwrap()))
        });
        g.bench_with_input(BenchmarkId::new("kantz", n), &p, |b, p| {
            b.iter(|| black_box(kantz_divergence(p, eps, &s, &Progress::new()).unwrap()))
        });
        if n <= 20_000 {
            let settings = CorrelationSettings::default();
            g.bench_with_input(BenchmarkId::new("correlation_m1_to_3", n), &x, |b, x| {
                b.iter(|| {
                    black_box(
                        grassberger_procaccia(x, 6, &[1, 2, 3], 1.0, &settings, &Progress::new())
                            .unwrap(),
                    )
                })
            });
        }
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().measurement_time(std::time::Duration::from_secs(5));
    targets = invariants
}
criterion_main!(benches);
