//! Recurrence networks of the Rössler benchmark series (m = 3, τ = 6, Euclidean, profile
//! pyunicorn): the neighbour lists (two passes over the matrix), the triangles (clustering and
//! transitivity) and the shortest paths (average path length and betweenness).
//! Run: `cargo bench -p roadchaos-benches --bench network`.

mod rossler;

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use roadchaos_rqa::{Norm, Points, Profile, Progress, Settings, recurrence_network};

fn network(c: &mut Criterion) {
    let mut g = c.benchmark_group("network");
    g.sample_size(10);
    // ε = 1.2 (link density 4 %) for the moderate sizes, 0.3 (0.3 %) for the large one
    for (n, eps) in [(2_000usize, 1.2), (20_000, 1.2), (100_000, 0.3)] {
        let x = rossler::rossler_x(n + 12);
        let p = Points::delay_embedding(&x, 3, 6).unwrap();
        let settings = Settings::new(Norm::Euclidean, eps, Profile::Pyunicorn);
        let net = recurrence_network(&p, &settings, None, &Progress::new()).unwrap();
        let id = format!("{n}_eps_{eps}");
        g.bench_with_input(BenchmarkId::new("lists", &id), &p, |b, p| {
            b.iter(|| {
                black_box(
                    recurrence_network(p, &settings, None, &Progress::new())
                        .unwrap()
                        .graph
                        .link_count(),
                )
            })
        });
        g.bench_with_input(
            BenchmarkId::new("triangles", &id),
            &net.graph,
            |b, graph| b.iter(|| black_box(graph.clustering().transitivity)),
        );
        if n <= 2_000 {
            g.bench_with_input(
                BenchmarkId::new("shortest_paths", &id),
                &net.graph,
                |b, graph| b.iter(|| black_box(graph.shortest_paths().diameter)),
            );
        }
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().measurement_time(std::time::Duration::from_secs(5));
    targets = network
}
criterion_main!(benches);
