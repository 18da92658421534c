//! Surrogates: IAAFT's cost per iteration (a fixed 50 iterations, univariate and of two
//! channels), and a whole surrogate test of the RQA measures.
//! Run: `cargo bench -p roadchaos-benches --bench surrogates`.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use roadchaos_rqa::surrogates::{Kind, multivariate_surrogate, surrogate};
use roadchaos_rqa::{
    Engine, Norm, Profile, Progress, Settings, SurrogateInput, SurrogateMethod, surrogate_test,
};

/// A logistic map seen through a sine: skewed values, a coloured spectrum.
fn series(n: usize) -> Vec<f64> {
    let mut z = 0.3;
    (0..n)
        .map(|i| {
            z = 4.0 * z * (1.0 - z);
            (0.17 * i as f64).sin() + 0.4 * z * z
        })
        .collect()
}

/// 50 iterations whatever the convergence: the same work in every run.
const FIFTY: Kind = Kind::Iaaft {
    tolerance: 0.0,
    max_iterations: 50,
};

fn iaaft(c: &mut Criterion) {
    let mut g = c.benchmark_group("surrogates/iaaft_50_iterations");
    for n in [4096, 10_000] {
        let x = series(n);
        let y: Vec<f64> = x.iter().rev().copied().collect();
        g.bench_function(format!("one_channel_{n}"), |b| {
            b.iter(|| surrogate(black_box(&x), FIFTY, 1).unwrap())
        });
        g.bench_function(format!("two_channels_{n}"), |b| {
            b.iter(|| multivariate_surrogate(black_box(&[&x, &y]), FIFTY, 1).unwrap())
        });
    }
    g.finish();
}

fn test(c: &mut Criterion) {
    let mut g = c.benchmark_group("surrogates/rqa_test");
    g.sample_size(10);
    let x = series(3000);
    let settings = Settings::new(Norm::Euclidean, 0.1, Profile::Paper);
    for (name, method) in [
        ("19_shuffles_3000", SurrogateMethod::Series(Kind::Shuffle)),
        ("19_twins_3000", SurrogateMethod::Twin { min_separation: 1 }),
    ] {
        g.bench_function(name, |b| {
            b.iter(|| {
                surrogate_test(
                    SurrogateInput::Series {
                        x: &x,
                        dim: 2,
                        delay: 1,
                    },
                    method,
                    19,
                    1,
                    &settings,
                    Engine::MatrixFree,
                    &Progress::new(),
                )
                .unwrap()
            })
        });
    }
    g.finish();
}

criterion_group!(benches, iaaft, test);
criterion_main!(benches);
