//! RQA kernels: distances and line statistics, dense vs matrix-free, at N = 10³, 10⁴, 5·10⁴ for
//! m = 2 and 3 (Rössler x-component, τ = 6, ε = 1.2, Euclidean, l_min = 2).
//! Run: `cargo bench -p roadchaos-benches --bench rqa`.

mod rossler;

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use roadchaos_rqa::{Engine, Norm, Points, Profile, Progress, Settings, rqa};

fn engines(c: &mut Criterion) {
    let x = rossler::rossler_x(50_000 + 12);
    let settings = Settings::new(Norm::Euclidean, 1.2, Profile::RecurrenceAnalysisJl);
    for m in [2usize, 3] {
        let mut g = c.benchmark_group(format!("rqa/m{m}"));
        g.sample_size(10);
        for n in [1_000usize, 10_000, 50_000] {
            let p = Points::delay_embedding(&x[..n + (m - 1) * 6], m, 6).unwrap();
            g.throughput(Throughput::Elements((n * n) as u64));
            for (name, engine) in [
                ("dense", Engine::Dense),
                ("matrix_free", Engine::MatrixFree),
            ] {
                if n == 50_000 && name == "dense" {
                    continue; // 312 MB and ~23 s per run: measured once in docs/benchmarks.md instead
                }
                g.bench_with_input(BenchmarkId::new(name, n), &p, |b, p| {
                    b.iter(|| {
                        black_box(
                            rqa(p, &settings, engine, &Progress::new())
                                .unwrap()
                                .measures
                                .det,
                        )
                    })
                });
            }
        }
        g.finish();
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().measurement_time(std::time::Duration::from_secs(5));
    targets = engines
}
criterion_main!(benches);
