//! What the random-road experiments cost, so that a user can size a drive, an escape map or a
//! cluster job:
//!
//! - `drive/road`: drawing 1 km of a class C road (`IsoRoadSpec::generate`), random phases
//!   against filtered white noise.
//! - `drive/one_drive`: the paper's car over that road at 20 m/s (`drive`: DOP853 at
//!   `rtol = 1e-8`, 512 samples a second, `W_k` weighting) and its `summary`.
//! - `drive/weighting`: `W_k` of the drive's body acceleration (50 s at 512 Hz) in the frequency
//!   domain (`Weighting::weight`, what drives use) against the bilinear filter
//!   (`DigitalWeighting::filter`).
//! - `drive/road_escape`: 16 drives over 300 m of class C at 20 m/s (`road_escape`, on all
//!   cores).
//!
//! Run: `cargo bench -p roadchaos-benches --bench drive`.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use roadchaos_drive::{Drive, Progress, drive, road_escape};
use roadchaos_model::{IsoRoadSpec, RoadClass, RoadMethod};
use roadchaos_ride::Weighting;

const LENGTH: f64 = 1000.0;
const SPEED: f64 = 20.0;

fn road(c: &mut Criterion) {
    let mut g = c.benchmark_group("drive/road");
    for (name, method) in [
        ("random_phase", RoadMethod::RandomPhase),
        ("filtered_white_noise", RoadMethod::FilteredWhiteNoise),
    ] {
        let spec = IsoRoadSpec {
            method,
            ..IsoRoadSpec::class(RoadClass::C, LENGTH, 1)
        };
        g.bench_function(name, |b| b.iter(|| black_box(&spec).generate().unwrap()));
    }
    g.finish();
}

fn one_drive(c: &mut Criterion) {
    let road = IsoRoadSpec::class(RoadClass::C, LENGTH, 1)
        .generate()
        .unwrap();
    let d = Drive::paper_car(SPEED);
    let r = drive(&road, &d, &Progress::new()).unwrap();
    assert!(r.escape.is_none(), "the drive covers the whole road");
    let mut g = c.benchmark_group("drive/one_drive");
    g.sample_size(20);
    g.throughput(Throughput::Elements(r.len() as u64));
    g.bench_function("drive_1km_class_c_20mps", |b| {
        b.iter(|| drive(black_box(&road), &d, &Progress::new()).unwrap().len())
    });
    g.bench_function("summary", |b| b.iter(|| black_box(&r).summary().unwrap()));
    g.finish();

    let fs = r.sampling_rate;
    let x = &r.body_acceleration;
    let wk = Weighting::wk();
    let digital = wk.discretise(fs).unwrap();
    let mut g = c.benchmark_group("drive/weighting");
    g.throughput(Throughput::Elements(x.len() as u64));
    g.bench_function("frequency_domain", |b| {
        b.iter(|| wk.weight(black_box(x), fs).unwrap())
    });
    g.bench_function("bilinear_filter", |b| {
        b.iter(|| digital.filter(black_box(x)).unwrap())
    });
    g.finish();
}

fn escape(c: &mut Criterion) {
    let spec = IsoRoadSpec::class(RoadClass::C, 300.0, 1);
    let d = Drive::paper_car(SPEED);
    let mut g = c.benchmark_group("drive/road_escape");
    g.sample_size(10);
    g.throughput(Throughput::Elements(16));
    g.bench_function("16_drives_300m_class_c", |b| {
        b.iter(|| road_escape(black_box(&spec), 16, &d).unwrap().times.len())
    });
    g.finish();
}

criterion_group!(benches, road, one_drive, escape);
criterion_main!(benches);
