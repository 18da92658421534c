//! Random roads of ISO 8608: their spectra against the class's PSD, their variance against its
//! integral, the interpolation between grid points, the road as seen from a moving wheel.

use std::f64::consts::TAU;

use roadchaos_model::{
    IsoRoadSpec, ModelError, PhysicalParams, PhysicalQuarterCar, RoadClass, RoadMethod,
    RoadProfile, frequency_response, linear_rms,
};
use roadchaos_ode::{Dop853, Integrator, Options, Output};
use roadchaos_ride::welch;

/// The `p` quantile of χ² with `nu` degrees of freedom (Wilson-Hilferty, good to < 1 % for
/// `nu` > 30), from the standard normal quantile `z`.
fn chi2_quantile(nu: f64, z: f64) -> f64 {
    let a = 2.0 / (9.0 * nu);
    nu * (1.0 - a + z * a.sqrt()).powi(3)
}

/// Every class, both methods: Welch's estimate of the profile (segments of 1024 points, 45 m)
/// lies inside its 99 % χ² interval around `G_d(n)` in at least 95 % of the bins from 0.2 to
/// 2 cycles/m (below 0.2 the window's kernel bends the estimate of the steep `n⁻²` spectrum).
#[test]
fn welch_estimate_of_every_class_matches_its_psd() {
    for class in RoadClass::ALL {
        for method in [RoadMethod::RandomPhase, RoadMethod::FilteredWhiteNoise] {
            let spec = IsoRoadSpec {
                method,
                ..IsoRoadSpec::class(class, 4000.0, 7)
            };
            let road = spec.generate().unwrap();
            let p = welch(road.heights(), road.step(), 1024).unwrap();
            let nu = p.degrees_of_freedom;
            let (lo, hi) = (
                chi2_quantile(nu, -2.5758) / nu,
                chi2_quantile(nu, 2.5758) / nu,
            );
            let (mut inside, mut bins) = (0, 0);
            for (&n, &d) in p.frequencies.iter().zip(&p.density) {
                if (0.2..=2.0).contains(&n) {
                    bins += 1;
                    let r = d / spec.psd(n);
                    if (lo..=hi).contains(&r) {
                        inside += 1;
                    }
                }
            }
            assert!(
                inside as f64 >= 0.95 * bins as f64,
                "class {} {method:?}: {inside} of {bins} bins inside [{lo:.3}, {hi:.3}]",
                class.label()
            );
        }
    }
}

fn mean_square(x: &[f64]) -> f64 {
    x.iter().map(|h| h * h).sum::<f64>() / x.len() as f64
}

/// Random phases: the heights' mean square is the components' `Σ A_k²/2 = Σ G_d(n_k) Δn`, the
/// PSD's integral to the rectangle rule's error (< 2 % with `k ≥ 44`). Gaussian amplitudes: the
/// same on average over seeds (each road's scatters by about √(3 / k₀) = 26 %).
#[test]
fn the_variance_is_the_psds_integral() {
    let spec = IsoRoadSpec::class(RoadClass::C, 4000.0, 1);
    let want = spec.variance();
    let got = mean_square(spec.generate().unwrap().heights());
    assert!((got / want - 1.0).abs() < 0.02, "{got} against {want}");
    let seeds = 16;
    let mean: f64 = (0..seeds)
        .map(|seed| {
            let s = IsoRoadSpec {
                method: RoadMethod::FilteredWhiteNoise,
                seed,
                ..spec
            };
            mean_square(s.generate().unwrap().heights())
        })
        .sum::<f64>()
        / seeds as f64;
    assert!((mean / want - 1.0).abs() < 0.2, "{mean} against {want}");
    // class D has 4 times the variance of class C, class B a quarter
    let d = IsoRoadSpec::class(RoadClass::D, 4000.0, 1).variance();
    assert!((d / want - 4.0).abs() < 1e-12);
}

/// Between the grid points the quintic Hermite interpolation of the exact heights, slopes and
/// curvatures stays within 1e-5 of the RMS of the road drawn with the same seed on a grid 4
/// times finer (exact at its points), and its slope within 1e-4.
#[test]
fn interpolation_between_grid_points_is_the_road() {
    let spec = IsoRoadSpec {
        band: (0.5, 2.0),
        ..IsoRoadSpec::class(RoadClass::E, 50.0, 3)
    };
    let coarse = spec.generate().unwrap();
    let m = coarse.heights().len();
    let fine = spec.generate_on(4 * m).unwrap();
    let rms = mean_square(fine.heights()).sqrt();
    let (mut worst, mut worst_slope, mut slope_rms) = (0.0f64, 0.0f64, 0.0f64);
    for j in 0..4 * m {
        let s = j as f64 * fine.step();
        let (h, dh) = coarse.height_and_slope(s);
        let (hf, dhf) = fine.height_and_slope(s);
        worst = worst.max((h - hf).abs());
        worst_slope = worst_slope.max((dh - dhf).abs());
        slope_rms += dhf * dhf;
    }
    let slope_rms = (slope_rms / (4 * m) as f64).sqrt();
    assert!(worst < 1e-5 * rms, "{worst} of {rms}");
    assert!(
        worst_slope < 1e-4 * slope_rms,
        "{worst_slope} of {slope_rms}"
    );
    // at the grid points, the grid
    for (j, &h) in coarse.heights().iter().enumerate().step_by(37) {
        let (g, _) = coarse.height_and_slope(j as f64 * coarse.step());
        assert!((g - h).abs() < 1e-15 * rms.max(h.abs()) + 1e-18, "{j}");
    }
    // periodic in the length, at both ends
    let (a, _) = coarse.height_and_slope(1.25);
    let (b, _) = coarse.height_and_slope(1.25 + 50.0);
    let (c, _) = coarse.height_and_slope(1.25 - 100.0);
    assert!((a - b).abs() < 1e-12 * rms && (a - c).abs() < 1e-12 * rms);
}

/// Driven over at 20 m/s: `x0(t) = h(20 t)`, `dx0/dt = 20 h'(20 t)`, the derivative agreeing with
/// a central difference of `x0`; in the dimensionless time `τ = A1 t` with heights in cm, the
/// same road passes `A1` times slower and 100 times higher.
#[test]
fn a_road_at_speed_is_a_road_profile() {
    let road = IsoRoadSpec::class(RoadClass::D, 1000.0, 5)
        .generate()
        .unwrap()
        .at_speed(20.0)
        .unwrap();
    for t in [0.0, 1.37, 12.5, 49.99] {
        let (x, v) = road.x0_dx0(t);
        let (h, dh) = road.height_and_slope(20.0 * t);
        assert_eq!(x.to_bits(), h.to_bits());
        assert!((v - 20.0 * dh).abs() <= 1e-15 * v.abs());
        let d = 1e-5;
        let fd = (road.x0(t + d) - road.x0(t - d)) / (2.0 * d);
        assert!(
            (fd - v).abs() < 1e-5 * v.abs().max(1e-3),
            "{t}: {fd} against {v}"
        );
    }
    let a1 = 3.0;
    let dimensionless = road.clone().to_dimensionless(a1, 0.01).unwrap();
    let (x, v) = road.x0_dx0(2.0);
    let (xd, vd) = dimensionless.x0_dx0(2.0 * a1);
    assert!((xd - 100.0 * x).abs() < 1e-12 * x.abs().max(1e-6));
    assert!((vd - 100.0 * v / a1).abs() < 1e-12 * v.abs().max(1e-6));
}

#[test]
fn the_same_seed_gives_the_same_road() {
    let spec = IsoRoadSpec::class(RoadClass::B, 300.0, 11);
    let bits = |s: &IsoRoadSpec| -> Vec<u64> {
        s.generate()
            .unwrap()
            .heights()
            .iter()
            .map(|h| h.to_bits())
            .collect()
    };
    assert_eq!(bits(&spec), bits(&spec));
    assert_ne!(bits(&spec), bits(&IsoRoadSpec { seed: 12, ..spec }));
}

#[test]
fn bad_roads_are_refused_naming_the_value() {
    assert_eq!(
        "Z".parse::<RoadClass>(),
        Err(ModelError::RoadClass { label: "Z".into() })
    );
    assert_eq!("d".parse::<RoadClass>(), Ok(RoadClass::D));
    let spec = IsoRoadSpec::class(RoadClass::A, 100.0, 1);
    assert!(matches!(
        IsoRoadSpec { band: (2.0, 1.0), ..spec }.generate(),
        Err(ModelError::RoadBand { n_min, .. }) if n_min.to_bits() == 2f64.to_bits()
    ));
    // 1 m holds no component between 0.2 and 0.5 cycles/m
    assert!(matches!(
        IsoRoadSpec {
            band: (0.2, 0.5),
            length: 1.0,
            ..spec
        }
        .generate(),
        Err(ModelError::RoadBand { .. })
    ));
    assert!(matches!(
        IsoRoadSpec {
            length: -5.0,
            ..spec
        }
        .generate(),
        Err(ModelError::NonPositive { name: "length", .. })
    ));
    assert!(matches!(
        spec.generate_on(10),
        Err(ModelError::RoadGrid { points: 10, .. })
    ));
    let road = spec.generate().unwrap();
    assert!(matches!(
        road.at_speed(0.0),
        Err(ModelError::NonPositive { name: "speed", .. })
    ));
}

/// A passenger car's quarter (the test's own numbers: 250 kg on 16 kN/m and 1 kN·s/m, a 40 kg
/// wheel on a 160 kN/m tyre), with a cubic term too small to matter at centimetre travels.
fn passenger_car() -> PhysicalParams {
    PhysicalParams {
        m1: 250.0,
        m2: 40.0,
        c1: 1000.0,
        c2: 50.0,
        alpha1: 16e3,
        alpha2: 160e3,
        beta1: -1e-3,
    }
}

/// The linear limit: driven at 20 m/s over a class C road of 1000 m (one period of the road is
/// 50 s), the simulated steady-state RMS of body acceleration, suspension travel and tyre load
/// over the second period equal `(∫ |H(v n)|² G_d(n) dn)^{1/2}` to within 0.1 % (the issue asked
/// for 2 %; measured: 1.1e-5, 3.3e-5 and 7.6e-6).
#[test]
fn the_linear_limit_is_the_frequency_response_against_the_psd() {
    let p = passenger_car();
    let (v, length) = (20.0, 1000.0);
    let spec = IsoRoadSpec::class(RoadClass::C, length, 2);
    let road = spec.generate().unwrap().at_speed(v).unwrap();
    let car = PhysicalQuarterCar::new(p, road.clone()).unwrap();
    let period = length / v;
    let dt = 0.002;
    let samples = (period / dt).round() as usize;
    let mut sums = [0.0; 3];
    let mut taken = 0usize;
    Integrator::new(Dop853::new(), Options::default().rtol(1e-9).atol(1e-12))
        .solve(
            &car,
            0.0,
            [0.0; 4],
            2.0 * period - 0.5 * dt,
            Output::Grid { dt },
            &mut |t: f64, s: &[f64; 4]| {
                if t < period - 0.5 * dt {
                    return;
                }
                let [x1, v1, x2, v2] = *s;
                let y = x1 - x2;
                let (x0, dx0) = road.x0_dx0(t);
                let accel = -(p.c1 * (v1 - v2) + p.alpha1 * y + p.beta1 * y * y * y) / p.m1;
                let tyre = p.c2 * (v2 - dx0) + p.alpha2 * (x2 - x0);
                for (acc, v) in sums.iter_mut().zip([accel, y, tyre]) {
                    *acc += v * v;
                }
                taken += 1;
            },
        )
        .unwrap();
    assert_eq!(taken, samples);
    let want = linear_rms(&p, &spec, v).unwrap();
    let got = sums.map(|s| (s / taken as f64).sqrt());
    for (name, g, w) in [
        ("body acceleration", got[0], want.body_acceleration),
        ("suspension travel", got[1], want.suspension_travel),
        ("tyre load", got[2], want.tyre_load),
    ] {
        assert!((g / w - 1.0).abs() < 1e-3, "{name}: {g} against {w}");
    }
    // and the response itself: at 1 Hz the body moves more than the road (resonance near 1.3 Hz)
    let h = frequency_response(&p, 1.0).unwrap();
    assert!(h.body_acceleration.norm() / (TAU * TAU) > 1.0);
}

/// Escape under random excitation: the paper's car (Eq. 8, `Variant::Derived`) given a body
/// frequency of 1 Hz (`A1 = 2π /s`) and a length unit of 0.4 m (its saddle, `y_s = 0.25`, at
/// 10 cm of travel), driven at 20 m/s for 1000 m over the same 16 roads scaled to each
/// `G_d(n₀)`: no class A road (3.8 mm RMS) lifts it out of the well, every class H road
/// (0.49 m RMS) does, and the count grows with `G_d(n₀)`, through a transition between the
/// classes C and D (the paper's suspension is nearly undamped, `C1 = 0.001`).
#[test]
fn escape_on_random_roads_grows_with_the_class() {
    use roadchaos_escape::{Solver, ensemble_escape};
    use roadchaos_model::{ESCAPE_FACTOR, EscapeRule, QuarterCar, Variant, presets};
    let (a1, unit, v, length) = (TAU, 0.4, 20.0, 1000.0);
    let rule = EscapeRule::new(presets::PAPER.a3, ESCAPE_FACTOR).unwrap();
    let horizon = length / v * a1;
    let count_psd = |g: f64| {
        let e = ensemble_escape(
            16,
            |seed| {
                let spec = IsoRoadSpec {
                    reference_psd: g,
                    ..IsoRoadSpec::class(RoadClass::A, length, seed as u64)
                };
                let road = spec
                    .generate()
                    .unwrap()
                    .at_speed(v)
                    .unwrap()
                    .to_dimensionless(a1, unit)
                    .unwrap();
                QuarterCar::new(presets::PAPER, road, Variant::Derived).unwrap()
            },
            [0.0; 4],
            horizon,
            |s: &[f64; 4]| rule.margin(s),
            Solver::Dop853 {
                rtol: 1e-8,
                atol: 1e-10,
            },
        )
        .unwrap();
        e.probability().count
    };
    let count = |class: RoadClass| count_psd(class.reference_psd());
    let counts = [
        count(RoadClass::A),
        count(RoadClass::C),
        count_psd(400e-6),
        count_psd(512e-6),
        count(RoadClass::D),
        count(RoadClass::H),
    ];
    assert_eq!(counts[0], 0, "{counts:?}");
    assert_eq!(counts[5], 16, "{counts:?}");
    assert!(counts.windows(2).all(|w| w[0] <= w[1]), "{counts:?}");
    // the transition lies between the classes C and D (measured: 0, 0, 4, 10, 16, 16)
    assert!(counts[3] > 0 && counts[3] < 16, "{counts:?}");
}
