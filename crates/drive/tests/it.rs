//! The paper's car driven over random roads in physical units: the dimensionless drive against
//! the physical model of the same car, the linear limit of its ride numbers, the escape
//! ensemble against single drives, the road's velocity against its closed form, refusals.

use roadchaos_drive::{Drive, DriveError, GRAVITY, PhysicalScales, Progress, drive, road_escape};
use roadchaos_model::{
    DimensionlessParams, IsoRoadSpec, PhysicalQuarterCar, RoadClass, RoadProfile, linear_rms,
    presets,
};
use roadchaos_ode::{Dop853, Integrator, Options, Output};

/// Two implementations of one car: `drive` integrates the paper's dimensionless Eq. 8 (derived)
/// and converts with the scales; here Eqs 1-2 of `physical_params` are integrated in seconds
/// and metres over the same class C road. Sample by sample the travel, body acceleration and
/// relative tyre load agree to 1e-6 of their RMS (measured: 1.3e-7, 1.3e-7, 2.5e-7). The
/// paper's car is nearly undamped and softening: this is the nonlinear car, not its linear
/// limit.
#[test]
fn the_dimensionless_drive_is_the_physical_car() {
    let d = Drive {
        rtol: 1e-11,
        atol: 1e-13,
        ..Drive::paper_car(15.0)
    };
    let spec = IsoRoadSpec::class(RoadClass::C, 150.0, 3);
    let road = spec.generate().unwrap();
    let r = drive(&road, &d, &Progress::new()).unwrap();
    assert!(r.escape.is_none(), "this road keeps the car in the well");
    let m1 = 250.0;
    let p = d.scales.physical_params(&d.params, m1).unwrap();
    let physical_road = road.clone().at_speed(d.speed).unwrap();
    let car = PhysicalQuarterCar::new(p, physical_road.clone()).unwrap();
    let (h0, dh0) = physical_road.x0_dx0(0.0);
    let mut got: Vec<[f64; 3]> = Vec::new();
    Integrator::new(Dop853::new(), Options::default().rtol(1e-11).atol(1e-14))
        .solve(
            &car,
            0.0,
            [h0, dh0, h0, dh0],
            *r.time.last().unwrap(),
            Output::Grid {
                dt: 1.0 / d.sampling_rate,
            },
            &mut |t: f64, s: &[f64; 4]| {
                let [x1, v1, x2, v2] = *s;
                let y = x1 - x2;
                let (x0, dx0) = physical_road.x0_dx0(t);
                let accel = -(p.c1 * (v1 - v2) + p.alpha1 * y + p.beta1 * y * y * y) / p.m1;
                let tyre = (p.alpha2 * (x0 - x2) + p.c2 * (dx0 - v2)) / ((p.m1 + p.m2) * GRAVITY);
                got.push([y, accel, tyre]);
            },
        )
        .unwrap();
    assert_eq!(got.len(), r.len());
    let rms = |x: &[f64]| (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt();
    for (k, (name, series)) in [
        ("travel", &r.suspension_travel),
        ("body acceleration", &r.body_acceleration),
        ("tyre load", &r.relative_tyre_load),
    ]
    .into_iter()
    .enumerate()
    {
        let scale = rms(series);
        let worst = got
            .iter()
            .zip(series.iter())
            .map(|(g, v)| (g[k] - v).abs())
            .fold(0.0, f64::max);
        assert!(worst < 1e-6 * scale, "{name}: {worst} against RMS {scale}");
    }
    // the road columns are the road's
    let j = r.len() / 2;
    assert!((r.road_height[j] - road.height_and_slope(r.distance[j]).0).abs() < 1e-15);
}

/// The linear limit of the ride numbers: a damped car (`C1 = 0.4`) with a cubic term too small
/// to matter, over 4 km of a class C road at 20 m/s; after the start's transient (10 s, 4e-6
/// of it left) the RMS travel, body acceleration and tyre load are `∫ |H|² G_d` of the physical
/// car to within the 2 % (measured: 0.8 %, 0.6 %, 0.2 %; over 1 km, a 40 s window of a
/// 50 s road, the window's own scatter makes it 6.6 %).
#[test]
fn the_linear_limit_of_a_drive_is_its_frequency_response() {
    let params = DimensionlessParams {
        c1: 0.4,
        a3: -1e-6,
        ..presets::PAPER
    };
    let d = Drive {
        params,
        ..Drive::paper_car(20.0)
    };
    let spec = IsoRoadSpec::class(RoadClass::C, 4000.0, 5);
    let r = drive(&spec.generate().unwrap(), &d, &Progress::new()).unwrap();
    let m1 = 300.0;
    let p = d.scales.physical_params(&params, m1).unwrap();
    let want = linear_rms(&p, &spec, d.speed).unwrap();
    let from = (10.0 * d.sampling_rate) as usize;
    let rms = |x: &[f64]| {
        let x = &x[from..];
        (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
    };
    let static_load = (p.m1 + p.m2) * GRAVITY;
    for (name, got, want) in [
        ("travel", rms(&r.suspension_travel), want.suspension_travel),
        (
            "body acceleration",
            rms(&r.body_acceleration),
            want.body_acceleration,
        ),
        (
            "tyre load",
            rms(&r.relative_tyre_load),
            want.tyre_load / static_load,
        ),
    ] {
        assert!(
            (got / want - 1.0).abs() < 0.02,
            "{name}: {got} against {want}"
        );
    }
    let s = r.summary().unwrap();
    // W_k passes 0.4-2 Hz body motion at 0.5-1 and attenuates above: weighted below unweighted
    assert!(
        s.comfort.rms < s.body_acceleration_rms && s.comfort.rms > 0.3 * s.body_acceleration_rms
    );
    assert!(s.unloaded_fraction == 0.0 && s.tyre_load_min > -1.0);
}

/// `road_escape`'s member `i` is the drive over the road of seed `seed + i`: the same escape,
/// at the same time (both DOP853 at the same tolerances from the same start).
#[test]
fn the_escape_ensemble_is_made_of_single_drives() {
    let d = Drive::paper_car(20.0);
    let spec = IsoRoadSpec {
        reference_psd: 512e-6,
        ..IsoRoadSpec::class(RoadClass::A, 300.0, 40)
    };
    let e = road_escape(&spec, 6, &d).unwrap();
    assert_eq!(e.horizon.to_bits(), 15f64.to_bits());
    let mut escaped = 0;
    for (i, t) in e.times.iter().enumerate() {
        let road = IsoRoadSpec {
            seed: 40 + i as u64,
            ..spec
        }
        .generate()
        .unwrap();
        let r = drive(&road, &d, &Progress::new()).unwrap();
        match (t, r.escape) {
            (None, None) => {}
            (Some(t), Some(x)) => {
                escaped += 1;
                assert!(
                    (t - x.time).abs() < 1e-9,
                    "member {i}: {t} against {}",
                    x.time
                );
                assert!((x.distance - 20.0 * x.time).abs() < 1e-12);
                // the drive's record ends at the escape
                assert!(*r.time.last().unwrap() <= x.time);
                assert!(x.time - r.time.last().unwrap() < 1.0 / d.sampling_rate);
            }
            (t, x) => panic!("member {i}: ensemble {t:?}, drive {x:?}"),
        }
    }
    assert!(escaped > 0 && escaped < 6, "{:?}", e.times);
}

/// The road velocity under a wheel: the RMS of `v h'(s)` over the drawn road's grid equals
/// `v √(∫ (2πn)² G_d)` within 2 % for both waviness exponents tried.
#[test]
fn the_road_velocity_is_its_closed_form() {
    for w in [2.0, 2.5] {
        let spec = IsoRoadSpec {
            waviness: w,
            ..IsoRoadSpec::class(RoadClass::D, 2000.0, 11)
        };
        let road = spec.generate().unwrap();
        let slopes: Vec<f64> = (0..road.heights().len())
            .map(|j| road.height_and_slope(j as f64 * road.step()).1)
            .collect();
        let ms = slopes.iter().map(|v| v * v).sum::<f64>() / slopes.len() as f64;
        let want = spec.velocity_rms(20.0);
        let got = 20.0 * ms.sqrt();
        assert!(
            (got / want - 1.0).abs() < 0.02,
            "w = {w}: {got} against {want}"
        );
    }
    // and the harmonic road: a cos ωτ at ℓ = 0.4 m, Ω = 2π/s has velocity RMS ℓΩaω/√2
    let s = PhysicalScales::PAPER_CAR;
    let v = s.harmonic_road_velocity_rms(0.1, 1.5);
    assert!((v - 0.4 * std::f64::consts::TAU * 0.15 / 2f64.sqrt()).abs() < 1e-15);
}

/// Refusals name the value: a sampling rate that cannot hold the road's highest frequency at
/// the speed (or the W_k band), seeds that overflow, bad scales and speeds.
#[test]
fn bad_drives_are_refused_naming_the_value() {
    let road = IsoRoadSpec::class(RoadClass::B, 100.0, 1)
        .generate()
        .unwrap();
    // 40 m/s over 2.83 cycles/m: 113 Hz, so a rate of at least 226 Hz
    let slow = Drive {
        sampling_rate: 220.0,
        ..Drive::paper_car(40.0)
    };
    let e = drive(&road, &slow, &Progress::new()).unwrap_err();
    assert!(
        matches!(e, DriveError::SamplingRate { rate, min } if rate.to_bits() == 220f64.to_bits() && (min - 226.4).abs() < 1e-9),
        "{e}"
    );
    assert!(e.to_string().contains("220"));
    let e = drive(&road, &Drive::paper_car(0.0), &Progress::new()).unwrap_err();
    assert!(
        matches!(e, DriveError::NotPositive { name: "speed", .. }),
        "{e}"
    );
    let bad_scale = Drive {
        scales: PhysicalScales {
            time_scale: f64::NAN,
            length_unit: 0.4,
        },
        ..Drive::paper_car(20.0)
    };
    assert!(matches!(
        drive(&road, &bad_scale, &Progress::new()),
        Err(DriveError::NotPositive {
            name: "time_scale",
            ..
        })
    ));
    let spec = IsoRoadSpec::class(RoadClass::B, 100.0, u64::MAX - 1);
    let e = road_escape(&spec, 3, &Drive::paper_car(20.0)).unwrap_err();
    assert!(
        matches!(e, DriveError::SeedOverflow { members: 3, .. }),
        "{e}"
    );
    assert!(road_escape(&spec, 2, &Drive::paper_car(20.0)).is_ok());
}

/// A `Progress` counts every sample of a drive and every cell of an escape map; a cancelled one
/// stops both with `Cancelled`.
#[test]
fn progress_counts_samples_and_cells_and_cancel_stops_them() {
    use roadchaos_drive::escape_map;
    let road = IsoRoadSpec::class(RoadClass::B, 100.0, 3)
        .generate()
        .unwrap();
    let d = Drive::paper_car(20.0);
    let p = Progress::new();
    let r = drive(&road, &d, &p).unwrap();
    assert_eq!(p.get(), (r.len() as u64, r.len() as u64));
    let cells = [RoadClass::A, RoadClass::B].map(|c| (IsoRoadSpec::class(c, 50.0, 1), 20.0));
    let p = Progress::new();
    assert_eq!(escape_map(&cells, 2, &d, &p).unwrap().len(), 2);
    // drives, two cells of two
    assert_eq!(p.get(), (4, 4));
    p.cancel();
    assert_eq!(drive(&road, &d, &p).unwrap_err(), DriveError::Cancelled);
    assert_eq!(
        escape_map(&cells, 2, &d, &p).unwrap_err(),
        DriveError::Cancelled
    );
}

/// A cell's drives run in stretches of `CANCEL_EVERY` seeds (Ctrl-C is looked at between them)
/// and give the drives of one `road_escape` of them all, bit for bit; a cancel from another
/// thread stops a long map within a stretch.
#[test]
fn an_escape_map_is_its_cells_ensembles_and_stops_soon_when_cancelled() {
    use roadchaos_drive::{CANCEL_EVERY, escape_map};
    let spec = IsoRoadSpec::class(RoadClass::E, 20.0, 7);
    let d = Drive::paper_car(20.0);
    let members = 2 * CANCEL_EVERY + 5;
    let map = escape_map(&[(spec, 20.0)], members, &d, &Progress::new()).unwrap();
    let whole = road_escape(&spec, members, &d).unwrap();
    assert_eq!(map[0].escape, whole);
    assert_eq!(map[0].escape.times.len(), members);
    let p = Progress::new();
    let cells = [(IsoRoadSpec::class(RoadClass::C, 200.0, 1), 20.0)];
    let r = std::thread::scope(|s| {
        s.spawn(|| {
            std::thread::sleep(std::time::Duration::from_millis(200));
            p.cancel();
        });
        escape_map(&cells, 100_000, &d, &p)
    });
    assert_eq!(r.unwrap_err(), DriveError::Cancelled);
    // it stopped after the stretch it was in, far short of the cell's 100 000 drives
    let (done, total) = p.get();
    assert!(
        total == 100_000 && done < total && done % CANCEL_EVERY as u64 == 0,
        "{done} of {total}"
    );
}
