//! Curves of bifurcations in two parameters against closed forms (the Hénon map's fixed point)
//! and against the one-parameter branches they cross (the quarter car's Neimark-Sacker curve:
//! the point of the curve at each ω equals the point the branch in a at that ω locates by
//! bisection — two independent computations).

use std::f64::consts::TAU;

use roadchaos_bifurcation::{
    BifurcationError, Curve, Forced, Kind, MapFamily, PeriodicOrbits, PeriodicPoints, Settings,
    Stability, continuation, correct, curve_continuation,
};
use roadchaos_model::{Harmonic, QuarterCar};

use crate::common;
use common::car;

/// x' = 1 − a x² + y, y' = b x, in the parameter a at fixed b.
#[derive(Clone, Copy)]
struct Henon {
    b: f64,
}

impl MapFamily<2> for Henon {
    fn map(&self, y: &[f64; 2], a: f64) -> [f64; 2] {
        [1.0 - a * y[0] * y[0] + y[1], self.b * y[0]]
    }
    fn jacobian(&self, y: &[f64; 2], a: f64) -> [[f64; 2]; 2] {
        [[-2.0 * a * y[0], 1.0], [self.b, 0.0]]
    }
}

/// The fixed point's x on its upper branch: a x² + (1 − b) x − 1 = 0.
fn henon_fixed_point(a: f64, b: f64) -> [f64; 2] {
    let x = (-(1.0 - b) + ((1.0 - b).powi(2) + 4.0 * a).sqrt()) / (2.0 * a);
    [x, b * x]
}

fn henon_slices(b: f64) -> Result<PeriodicPoints<Henon, 2>, BifurcationError> {
    PeriodicPoints::new(Henon { b }, 1)
}

fn tight(lambda_min: f64, lambda_max: f64) -> Settings {
    Settings {
        lambda_min,
        lambda_max,
        tolerance: 1e-12,
        ds: 0.02,
        ds_max: 0.05,
        ..Settings::default()
    }
}

#[test]
fn henon_period_doubling_curve_is_a_equal_three_quarters_one_minus_b_squared() {
    let curve = Curve::new(Kind::PeriodDoubling, henon_slices, 0.3).unwrap();
    let (a0, b0) = (0.75 * 0.7f64.powi(2), 0.3);
    let x0 = henon_fixed_point(a0, b0);
    let branch = curve_continuation(&curve, &x0, a0, b0 + 0.01, 1.0, &tight(0.1, 2.0)).unwrap();
    assert!(branch.points.len() > 20, "{}", branch.points.len());
    let last = branch.points.last().unwrap();
    assert!(
        last.lambda > 2.0,
        "the curve reaches a = 2: {}",
        last.lambda
    );
    for p in &branch.points {
        let (a, b) = (p.lambda, curve.second_parameter(p));
        assert!(
            (a - 0.75 * (1.0 - b).powi(2)).abs() < 1e-10,
            "a = {a}, b = {b}"
        );
        // the critical multiplier is −1
        assert!(
            p.multipliers
                .iter()
                .any(|m| (m.re + 1.0).abs() < 1e-9 && m.im.abs() < 1e-9)
        );
    }
}

#[test]
fn henon_fold_curve_is_a_equal_minus_a_quarter_one_minus_b_squared() {
    let curve = Curve::new(Kind::Fold, henon_slices, 0.3).unwrap();
    let (b0, a0) = (0.3, -0.25 * 0.7f64.powi(2));
    // the double root x = −(1 − b) / (2a)
    let x = -(1.0 - b0) / (2.0 * a0);
    let branch = curve_continuation(&curve, &[x, b0 * x], a0, b0, -1.0, &tight(-1.0, 0.0)).unwrap();
    assert!(branch.points.len() > 10);
    for p in &branch.points {
        let (a, b) = (p.lambda, curve.second_parameter(p));
        assert!(
            (a + 0.25 * (1.0 - b).powi(2)).abs() < 1e-10,
            "a = {a}, b = {b}"
        );
    }
}

#[test]
fn henon_neimark_sacker_curve_is_b_equal_minus_one() {
    // area-preserving at b = −1 (det DF = −b): the fixed point's pair sits on the unit circle
    // for −1 < a < 3
    let curve = Curve::new(Kind::NeimarkSacker, henon_slices, -1.0).unwrap();
    let (a0, b0) = (0.5, -0.9);
    let branch = curve_continuation(
        &curve,
        &henon_fixed_point(a0, -1.0),
        a0,
        b0,
        1.0,
        &tight(-0.5, 2.5),
    )
    .unwrap();
    assert!(branch.points.len() > 10);
    for p in &branch.points {
        assert!(
            (curve.second_parameter(p) + 1.0).abs() < 1e-10,
            "{}",
            p.lambda
        );
        assert!(p.multipliers.iter().all(|m| (m.norm() - 1.0).abs() < 1e-9));
    }
}

#[test]
fn autonomous_orbits_have_no_curves() {
    use roadchaos_bifurcation::Autonomous;
    use roadchaos_ode::{Jacobian, System};
    struct Rotation;
    impl System<2> for Rotation {
        fn rhs(&self, _t: f64, y: &[f64; 2], d: &mut [f64; 2]) {
            *d = [-y[1], y[0]];
        }
    }
    impl Jacobian<2> for Rotation {
        fn jacobian(&self, _t: f64, _y: &[f64; 2], j: &mut [[f64; 2]; 2]) {
            *j = [[0.0, -1.0], [1.0, 0.0]];
        }
    }
    let fam = Autonomous(|_l: f64| Rotation);
    let orbits = PeriodicOrbits::<_, 2, 6>::new(fam, 1, 0.0).unwrap();
    let err = orbits.stability_matrix(&[1.0, 0.0, TAU], 0.0).unwrap_err();
    assert!(
        matches!(
            err,
            BifurcationError::BadArgument {
                name: "autonomous",
                ..
            }
        ),
        "{err}"
    );
}

type CarFamily =
    Forced<Box<dyn Fn(f64) -> QuarterCar<Harmonic> + Sync>, Box<dyn Fn(f64) -> f64 + Sync>>;

/// The orbits in ω at amplitude `a`.
fn in_omega(a: f64) -> Result<PeriodicOrbits<CarFamily, 4, 20>, BifurcationError> {
    let fam: CarFamily = Forced {
        system: Box::new(move |w| car(a, w)),
        period: Box::new(|w| TAU / w),
    };
    PeriodicOrbits::new(fam, 1, 1.5)
}

/// The first special point of the resonant orbit continued in a at `omega` from a = 0.005.
fn first_in_a(omega: f64) -> roadchaos_bifurcation::Special {
    let fam = Forced {
        system: move |a: f64| car(a, omega),
        period: move |_a: f64| TAU / omega,
    };
    let orbits = PeriodicOrbits::<_, 4, 20>::new(fam, 1, 0.005).unwrap();
    let guess = orbits.guess([0.0; 4], 0.005, None).unwrap();
    let settings = Settings {
        lambda_max: 0.2,
        ds: 0.005,
        ds_max: 0.01,
        stop_at_special: true,
        ..Settings::default()
    };
    continuation(&orbits, &guess, 0.005, 1.0, &settings)
        .unwrap()
        .special
        .remove(0)
}

#[test]
fn quarter_car_neimark_sacker_curve_crosses_each_branch_at_its_located_point() {
    let start = first_in_a(1.5);
    assert_eq!(start.kind, Kind::NeimarkSacker);
    let curve = Curve::new(Kind::NeimarkSacker, in_omega, start.point.lambda).unwrap();
    let settings = Settings {
        lambda_min: 1.45,
        lambda_max: 1.6,
        ds: 0.01,
        ds_max: 0.02,
        tolerance: 1e-9,
        ..Settings::default()
    };
    let branch = curve_continuation(
        &curve,
        &start.point.x,
        1.5,
        start.point.lambda,
        1.0,
        &settings,
    )
    .unwrap();
    assert!(branch.points.last().unwrap().lambda > 1.6);
    for p in &branch.points {
        // a complex pair on the unit circle all along
        let on: Vec<_> = p
            .multipliers
            .iter()
            .filter(|m| (m.norm() - 1.0).abs() < 1e-7)
            .collect();
        assert_eq!(on.len(), 2, "ω = {}: {:?}", p.lambda, p.multipliers);
        assert!(on[0].im.abs() > 0.1);
    }
    // at a fixed ω off the start: the curve's a (Newton on the extended system) against the
    // branch in a located by bisection
    let at = branch.points.iter().find(|p| p.lambda > 1.55).unwrap();
    let omega = 1.57;
    let z = correct(
        &curve,
        &at.x,
        omega,
        &Settings {
            tolerance: 1e-9,
            ..Settings::default()
        },
    )
    .unwrap();
    let a_curve = z[z.len() - 1];
    let located = first_in_a(omega);
    assert_eq!(located.kind, Kind::NeimarkSacker);
    assert!(
        (a_curve - located.point.lambda).abs() < 1e-6,
        "curve {a_curve} vs branch {}",
        located.point.lambda
    );
}

/// `curve_through` joins both directions through the seed in continuation order and cuts the
/// curve to where `inside(b)` holds; its points lie on the closed form a = 3 (1 − b)² / 4 with
/// the crossing multiplier on −1.
#[test]
fn curve_through_the_seed_both_ways_cut_to_the_inside() {
    let curve = Curve::new(Kind::PeriodDoubling, henon_slices, 0.3).unwrap();
    let settings = Settings {
        lambda_min: 0.0,
        lambda_max: 1.0,
        tolerance: 1e-12,
        ds: 0.01,
        ds_max: 0.02,
        ..Settings::default()
    };
    let (a0, b0) = (0.75 * 0.49, 0.3);
    let seed = henon_fixed_point(a0, b0);
    let inside = |b: f64| (0.1..=0.5).contains(&b);
    let stretch = roadchaos_bifurcation::curve_through(&curve, &seed, a0, b0, &settings, inside);
    let p = &stretch.points;
    assert!(
        p.len() > 10,
        "{} points, notes {:?}",
        p.len(),
        stretch.notes
    );
    let b: Vec<f64> = p.iter().map(|q| curve.second_parameter(q)).collect();
    assert!(b.iter().all(|&b| inside(b)), "{b:?}");
    // through the seed, in one order: b runs monotonically from one end to the other
    assert!(b.windows(2).all(|w| w[1] < w[0]) || b.windows(2).all(|w| w[1] > w[0]));
    assert!(b.iter().any(|&v| v < 0.2) && b.iter().any(|&v| v > 0.4));
    for q in p {
        let b = curve.second_parameter(q);
        assert!((q.lambda - 0.75 * (1.0 - b).powi(2)).abs() < 1e-9);
        let m = q.crossing_multiplier(Kind::PeriodDoubling).unwrap();
        assert!((m.re + 1.0).abs() < 1e-8 && m.im.abs() < 1e-8, "{m:?}");
    }
    // a seed outside gives nothing
    let none = roadchaos_bifurcation::curve_through(&curve, &seed, a0, b0, &settings, |b| b > 0.9);
    assert!(none.points.is_empty());
}
