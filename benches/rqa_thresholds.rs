//! Every measure for 16 thresholds in one sweep against one threshold and against 16 separate
//! runs: Rössler x-component, m = 3, τ = 6, N = 2·10⁴, Euclidean, RecurrenceAnalysis.jl's
//! conventions, ε = 0.3, 0.45, …, 2.55 (RR from about 0.3 % to 12 %), the single run at
//! ε = 1.2 (the grid's median run) and at the largest. Run: `cargo bench -p roadchaos-benches --bench rqa_thresholds`.

mod rossler;

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use roadchaos_rqa::{
    Engine, Norm, Points, Profile, Progress, Settings, Threshold, rqa, rqa_thresholds,
};

fn thresholds(c: &mut Criterion) {
    let n = 20_000;
    let x = rossler::rossler_x(n + 12);
    let p = Points::delay_embedding(&x, 3, 6).unwrap();
    let profile = Profile::RecurrenceAnalysisJl;
    let conv = profile.conventions();
    let grid: Vec<Threshold> = (0..16)
        .map(|k| Threshold::Fixed(0.3 + 0.15 * k as f64))
        .collect();
    let mut g = c.benchmark_group(format!("rqa_thresholds/n{n}"));
    g.sample_size(10);
    for eps in [1.2, 2.55] {
        g.bench_with_input(BenchmarkId::new("one", format!("eps{eps}")), &p, |b, p| {
            let s = Settings::new(Norm::Euclidean, eps, profile);
            b.iter(|| black_box(rqa(p, &s, Engine::MatrixFree, &Progress::new()).unwrap()))
        });
    }
    g.bench_with_input(BenchmarkId::new("one_pass", 16), &p, |b, p| {
        b.iter(|| {
            black_box(rqa_thresholds(p, Norm::Euclidean, &conv, &grid, &Progress::new()).unwrap())
        })
    });
    g.bench_with_input(BenchmarkId::new("separate", 16), &p, |b, p| {
        b.iter(|| {
            for &threshold in &grid {
                let s = Settings {
                    norm: Norm::Euclidean,
                    threshold,
                    conventions: conv,
                };
                black_box(rqa(p, &s, Engine::MatrixFree, &Progress::new()).unwrap());
            }
        })
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().measurement_time(std::time::Duration::from_secs(5));
    targets = thresholds
}
criterion_main!(benches);
