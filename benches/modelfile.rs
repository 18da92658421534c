//! A model file's oscillator against the built-in one it describes (Helmholtz-Thompson,
//! `models/helmholtz-thompson.toml`), side by side:
//!
//! - `modelfile/row_of_8`: the batched classification of one frequency's row of 8 amplitudes
//!   (RK4 with tangents, T = 1000), single-threaded;
//! - `modelfile/simulate`: DOP853 at 1e-10 over 1000 time units with the escape event;
//! - `modelfile/continuation`: the branch in a at ω = 0.8 from a = 0.01 to 0.11 (multiple
//!   shooting with 4 segments, DOP853 with the variational equations, special points located).
//!
//! Run: `cargo bench -p roadchaos-benches --bench modelfile`.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use roadchaos_bifurcation::{
    ForcingParameter, PeriodicOrbits, Settings, continuation, forced_family,
};
use roadchaos_escape::{Oscillator, Sampling, Solver, classify_row, simulate};
use roadchaos_model::HelmholtzThompson;
use roadchaos_modelfile::{FileOscillator, ModelFile};

const AMPS: [f64; 8] = [0.01, 0.02, 0.04, 0.06, 0.08, 0.09, 0.1, 0.11];

fn file_model() -> FileOscillator<2, 4> {
    let text = include_str!("../models/helmholtz-thompson.toml");
    FileOscillator::new(&ModelFile::parse(text).unwrap(), &[]).unwrap()
}

fn row_of_8(c: &mut Criterion) {
    let (built, file) = (HelmholtzThompson::new(0.1).unwrap(), file_model());
    let mut g = c.benchmark_group("modelfile/row_of_8");
    g.throughput(Throughput::Elements(AMPS.len() as u64));
    g.bench_function("built_in", |b| {
        b.iter(|| {
            classify_row(&built, black_box(0.85), &AMPS, 1000.0)
                .unwrap()
                .len()
        })
    });
    g.bench_function("model_file", |b| {
        b.iter(|| {
            classify_row(&file, black_box(0.85), &AMPS, 1000.0)
                .unwrap()
                .len()
        })
    });
    g.finish();
}

fn adaptive(c: &mut Criterion) {
    let (built, file) = (HelmholtzThompson::new(0.1).unwrap(), file_model());
    let sampling = Sampling {
        discard: 0.0,
        record: 1000.0,
        dt: 1.0,
    };
    let solver = Solver::Dop853 {
        rtol: 1e-10,
        atol: 1e-12,
    };
    let mut g = c.benchmark_group("modelfile/simulate");
    g.bench_function("built_in", |b| {
        b.iter(|| {
            simulate(&built, black_box(0.85), 0.06, [0.0; 2], &sampling, solver)
                .unwrap()
                .steps
        })
    });
    g.bench_function("model_file", |b| {
        b.iter(|| {
            simulate(&file, black_box(0.85), 0.06, [0.0; 2], &sampling, solver)
                .unwrap()
                .steps
        })
    });
    g.finish();
}

/// The points of the branch of `osc` in a at ω = 0.8 from 0.01 to 0.11.
fn branch<O: Oscillator<2, 4>>(osc: &O) -> usize {
    let family = forced_family(ForcingParameter::Amplitude { omega: 0.8 }, |omega, a| {
        osc.single(omega, a)
    });
    let orbits = PeriodicOrbits::<_, 2, 6>::new(&family, 4, 0.01).unwrap();
    let guess = orbits.guess(osc.rest(), 0.01, None).unwrap();
    let settings = Settings {
        lambda_min: 0.01,
        lambda_max: 0.11,
        ..Settings::default()
    };
    let b = continuation(&orbits, black_box(&guess), 0.01, 1.0, &settings).unwrap();
    b.points.len() + b.special.len()
}

fn continuation_in_a(c: &mut Criterion) {
    let (built, file) = (HelmholtzThompson::new(0.1).unwrap(), file_model());
    assert_eq!(branch(&built), branch(&file));
    let mut g = c.benchmark_group("modelfile/continuation");
    g.bench_function("built_in", |b| b.iter(|| branch(&built)));
    g.bench_function("model_file", |b| b.iter(|| branch(&file)));
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10).measurement_time(std::time::Duration::from_secs(3));
    targets = row_of_8, adaptive, continuation_in_a
}
criterion_main!(benches);
