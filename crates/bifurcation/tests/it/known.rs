//! Continuation against closed forms and published values: the Hopf normal form's limit cycle,
//! van der Pol's, a softening Duffing oscillator's folds against harmonic balance and against
//! the jumps of the brute-force diagram, the logistic map's period doublings; determinism,
//! reversibility, typed failures.

use roadchaos_bifurcation::{
    Autonomous, BifurcationError, DiagramSettings, Forced, Kind, MapFamily, PeriodicOrbits,
    PeriodicPoints, Progress, Settings, ZeroProblem, c64, continuation, correct, stroboscopic,
    switch_at_period_doubling,
};
use roadchaos_ode::{Jacobian, System};

use crate::common;
use common::{Logistic, VanDerPol};
use std::f64::consts::{PI, TAU};

/// The Hopf normal form `z' = (μ + iω) z − (1 + i b)|z|² z`: a limit cycle of radius √μ and
/// period 2π/(ω − b μ), with the nontrivial multiplier e^{−2μT}.
#[derive(Clone, Copy)]
struct Hopf {
    mu: f64,
}
const OMEGA: f64 = 1.0;
const B: f64 = 0.5;

impl System<2> for Hopf {
    fn rhs(&self, _t: f64, y: &[f64; 2], d: &mut [f64; 2]) {
        let (x, v) = (y[0], y[1]);
        let r2 = x * x + v * v;
        d[0] = self.mu * x - OMEGA * v - r2 * (x - B * v);
        d[1] = OMEGA * x + self.mu * v - r2 * (v + B * x);
    }
}
impl Jacobian<2> for Hopf {
    fn jacobian(&self, _t: f64, y: &[f64; 2], j: &mut [[f64; 2]; 2]) {
        let (x, v) = (y[0], y[1]);
        let r2 = x * x + v * v;
        j[0][0] = self.mu - r2 - 2.0 * x * (x - B * v);
        j[0][1] = -OMEGA - r2 * (-B) - 2.0 * v * (x - B * v);
        j[1][0] = OMEGA - r2 * B - 2.0 * x * (v + B * x);
        j[1][1] = self.mu - r2 - 2.0 * v * (v + B * x);
    }
}

#[test]
fn hopf_normal_form_cycle_along_its_branch() {
    let family = Autonomous(|mu: f64| Hopf { mu });
    let orbits = PeriodicOrbits::<_, 2, 6>::new(&family, 4, 0.2).unwrap();
    assert!(orbits.is_autonomous());
    let period = |mu: f64| TAU / (OMEGA - B * mu);
    let guess = orbits
        .guess([0.2f64.sqrt() * 1.05, 0.0], 0.2, Some(period(0.2) * 1.02))
        .unwrap();
    let settings = Settings {
        lambda_max: 0.6,
        ds: 0.02,
        ..Settings::default()
    };
    let branch = continuation(&orbits, &guess, 0.2, 1.0, &settings).unwrap();
    assert!(branch.points.len() > 10 && branch.points.last().unwrap().lambda > 0.6);
    assert!(branch.special.is_empty(), "{:?}", branch.special);
    for p in &branch.points {
        let mu = p.lambda;
        let t = orbits.period(&p.x, mu);
        assert!((t - period(mu)).abs() < 1e-8, "μ = {mu}: T = {t}");
        for m in 0..4 {
            let r = p.x[2 * m].hypot(p.x[2 * m + 1]);
            assert!((r - mu.sqrt()).abs() < 1e-8, "μ = {mu}: r = {r}");
        }
        // the trivial multiplier is left out; the other is e^{−2μT}
        assert_eq!(p.multipliers.len(), 1);
        let want = (-2.0 * mu * period(mu)).exp();
        assert!((p.multipliers[0].re - want).abs() < 1e-8 && p.stable);
    }
}

/// van der Pol, x'' − μ (1 − x²) x' + x = 0 at μ = 1: period 6.6632868593, amplitude
/// 2.0086198 (Strogatz; Andersen & Geer 1982), the trivial multiplier 1 to 1e-8.
#[test]
fn van_der_pol_period_amplitude_and_trivial_multiplier() {
    let family = Autonomous(VanDerPol);
    let orbits = PeriodicOrbits::<_, 2, 6>::new(&family, 8, 1.0).unwrap();
    let guess = orbits.guess([2.0, 0.0], 1.0, Some(6.6)).unwrap();
    let x = correct(&orbits, &guess, 1.0, &Settings::default()).unwrap();
    let t = orbits.period(&x, 1.0);
    assert!((t - 6.663286859323).abs() < 1e-8, "T = {t}");
    let amp = orbits.amplitude(&x, 1.0, 0).unwrap();
    assert!((amp - 2.00861986).abs() < 1e-6, "A = {amp}");
    let mono = orbits.monodromy(&x, 1.0).unwrap();
    let mu: Vec<c64> = mono.eigenvalues().unwrap();
    let trivial = mu
        .iter()
        .map(|m| (m - 1.0).norm())
        .fold(f64::INFINITY, f64::min);
    assert!(trivial < 1e-8, "trivial multiplier off 1 by {trivial}");
    // the other multiplier: exp(∮ div f dt) = exp(∮ μ(1 − x²) dt) < 1, stable
    let other = orbits.multipliers(&x, 1.0).unwrap();
    assert!(other.len() == 1 && other[0].norm() < 0.1);
}

/// The softening Duffing oscillator x'' + c x' + x − α x³ = F cos ωt.
#[derive(Clone, Copy)]
struct Duffing {
    omega: f64,
}
const C: f64 = 0.05;
const ALPHA: f64 = 0.1;
const F: f64 = 0.08;
impl System<2> for Duffing {
    fn rhs(&self, t: f64, y: &[f64; 2], d: &mut [f64; 2]) {
        d[0] = y[1];
        d[1] = -C * y[1] - y[0] + ALPHA * y[0].powi(3) + F * (self.omega * t).cos();
    }
}
impl Jacobian<2> for Duffing {
    fn jacobian(&self, _t: f64, y: &[f64; 2], j: &mut [[f64; 2]; 2]) {
        j[0] = [0.0, 1.0];
        j[1] = [-1.0 + 3.0 * ALPHA * y[0] * y[0], -C];
    }
}

#[test]
fn softening_duffing_folds_backbone_and_jumps() {
    let family = Forced {
        system: |omega: f64| Duffing { omega },
        period: |omega: f64| TAU / omega,
    };
    let orbits = PeriodicOrbits::<_, 2, 6>::new(&family, 4, 0.7).unwrap();
    let w0 = 0.7;
    let guess = orbits.guess([F / (1.0 - w0 * w0), 0.0], w0, None).unwrap();
    let settings = Settings {
        lambda_max: 1.3,
        ds: 0.01,
        ds_max: 0.05,
        ..Settings::default()
    };
    let branch = continuation(&orbits, &guess, w0, 1.0, &settings).unwrap();
    let folds: Vec<_> = branch
        .special
        .iter()
        .filter(|s| s.kind == Kind::Fold)
        .collect();
    assert_eq!(
        folds.len(),
        2,
        "{:?}",
        branch
            .special
            .iter()
            .map(|s| (s.kind, s.point.lambda))
            .collect::<Vec<_>>()
    );
    for f in &folds {
        // located: dλ/ds vanishes and a multiplier sits on +1
        let k = orbits.unknowns();
        assert!(
            f.point.tangent[k].abs() < 1e-6,
            "dλ/ds = {}",
            f.point.tangent[k]
        );
        let off = f
            .point
            .multipliers
            .iter()
            .map(|m| (m - 1.0).norm())
            .fold(f64::INFINITY, f64::min);
        assert!(
            off < 1e-5,
            "fold at ω = {}: multiplier off 1 by {off}",
            f.point.lambda
        );
    }
    // the two folds and the located ones agree to 1e-6 with a 100 times finer bisection
    let finer = Settings {
        locate_tolerance: 1e-12,
        ..settings
    };
    let again = continuation(&orbits, &guess, w0, 1.0, &finer).unwrap();
    for (a, b) in folds
        .iter()
        .zip(again.special.iter().filter(|s| s.kind == Kind::Fold))
    {
        assert!((a.point.lambda - b.point.lambda).abs() < 1e-6);
    }
    // the peak of the response lies on the backbone ω² = 1 − (3/4) α A² (harmonic balance; the
    // error is of the order of the damping and of α² A⁴)
    let (mut peak_w, mut peak_a) = (0.0, 0.0);
    for p in &branch.points {
        let a = orbits.amplitude(&p.x, p.lambda, 0).unwrap();
        if a > peak_a {
            (peak_w, peak_a) = (p.lambda, a);
        }
    }
    let backbone = (1.0 - 0.75 * ALPHA * peak_a * peak_a).sqrt();
    assert!(
        (peak_w - backbone).abs() < 0.01,
        "peak at ω = {peak_w}, A = {peak_a}; backbone {backbone}"
    );
    // the brute-force sweeps jump where the folds are, within the grid step
    let step = 0.005;
    let omegas: Vec<f64> = (0..=80).map(|i| 0.75 + step * i as f64).collect();
    let d = stroboscopic(
        &family,
        &omegas,
        [0.0, 0.0],
        &DiagramSettings {
            transient_periods: 400,
            strobe_points: 4,
            steps_per_period: 128,
        },
        &|y| y[0].abs() > 3.0,
        &Progress::new(),
    )
    .unwrap();
    let jump = |s: &roadchaos_bifurcation::Sweep<2>| {
        let amp: Vec<f64> = s
            .strobe
            .iter()
            .map(|p| {
                let pts = p.as_ref().expect("no escape");
                pts.iter().map(|y| y[0].hypot(y[1])).fold(0.0, f64::max)
            })
            .collect();
        let k = (1..amp.len())
            .max_by(|&i, &j| {
                (amp[i] - amp[i - 1])
                    .abs()
                    .total_cmp(&(amp[j] - amp[j - 1]).abs())
            })
            .unwrap();
        (s.lambda[k - 1], s.lambda[k])
    };
    let mut fold_w: Vec<f64> = folds.iter().map(|f| f.point.lambda).collect();
    fold_w.sort_by(f64::total_cmp);
    for (sweep, fold) in [(&d.up, fold_w[1]), (&d.down, fold_w[0])] {
        let (a, b) = jump(sweep);
        let (lo, hi) = (a.min(b), a.max(b));
        assert!(
            lo - 1e-12 <= fold && fold <= hi + 1e-12,
            "jump between {lo} and {hi}, fold at {fold}"
        );
    }
}

/// The logistic map's first three period doublings: r = 3, 1 + √6 = 3.449490, 3.544090.
#[test]
fn logistic_cascade_located_to_1e6() {
    let settings = Settings {
        lambda_max: 3.56,
        ..Settings::default()
    };
    let fixed = PeriodicPoints::new(&Logistic, 1).unwrap();
    let branch = continuation(&fixed, &[0.6], 2.5, 1.0, &settings).unwrap();
    let pd1 = branch
        .special
        .iter()
        .find(|s| s.kind == Kind::PeriodDoubling)
        .unwrap();
    assert!((pd1.point.lambda - 3.0).abs() < 1e-6);
    let (two, b2) = switch_at_period_doubling(&fixed, pd1, 1e-3, &settings).unwrap();
    assert_eq!(two.period(), 2);
    let pd2 = b2
        .special
        .iter()
        .find(|s| s.kind == Kind::PeriodDoubling)
        .unwrap();
    assert!((pd2.point.lambda - (1.0 + 6f64.sqrt())).abs() < 1e-6);
    let (four, b4) = switch_at_period_doubling(&two, pd2, 1e-3, &settings).unwrap();
    assert_eq!(four.period(), 4);
    let pd3 = b4
        .special
        .iter()
        .find(|s| s.kind == Kind::PeriodDoubling)
        .unwrap();
    assert!(
        (pd3.point.lambda - 3.544090359551).abs() < 1e-6,
        "{}",
        pd3.point.lambda
    );
    // the multiplier at each located point is −1
    for s in [pd1, pd2, pd3] {
        assert!((s.point.multipliers[0].re + 1.0).abs() < 1e-6);
    }
}

#[test]
fn continuation_is_deterministic_and_reversible() {
    let family = Forced {
        system: |omega: f64| Duffing { omega },
        period: |omega: f64| TAU / omega,
    };
    let orbits = PeriodicOrbits::<_, 2, 6>::new(&family, 2, 0.7).unwrap();
    let guess = orbits.guess([F / (1.0 - 0.49), 0.0], 0.7, None).unwrap();
    let settings = Settings {
        max_points: 12,
        ..Settings::default()
    };
    let a = continuation(&orbits, &guess, 0.7, 1.0, &settings).unwrap();
    let b = continuation(&orbits, &guess, 0.7, 1.0, &settings).unwrap();
    assert_eq!(a, b);
    // back from the end: the branch returns through the start
    let end = a.points.last().unwrap();
    let back = continuation(
        &orbits,
        &end.x,
        end.lambda,
        -1.0,
        &Settings {
            lambda_min: 0.69,
            ..settings
        },
    )
    .unwrap();
    let x0 = correct(&orbits, &back.points.last().unwrap().x, 0.7, &settings).unwrap();
    let start = &a.points[0].x;
    assert!(
        x0.iter().zip(start).all(|(p, q)| (p - q).abs() < 1e-9),
        "{x0:?} vs {start:?}"
    );
}

/// A problem whose equations cannot be solved beyond λ = 1: the continuation ends in a typed
/// error carrying the branch up to its last good point, never a panic.
struct Wall;
impl ZeroProblem for Wall {
    fn unknowns(&self) -> usize {
        1
    }
    fn evaluate(
        &self,
        x: &[f64],
        lambda: f64,
        _r: &[f64],
        g: &mut [f64],
        j: Option<&mut faer::Mat<f64>>,
    ) -> Result<(), BifurcationError> {
        if lambda > 1.0 {
            return Err(BifurcationError::Singular {
                what: "wall",
                lambda,
            });
        }
        g[0] = x[0] - lambda;
        if let Some(j) = j {
            j[(0, 0)] = 1.0;
        }
        Ok(())
    }
    fn multipliers(&self, _x: &[f64], _l: f64) -> Result<Vec<c64>, BifurcationError> {
        Ok(vec![c64::new(0.5, 0.0)])
    }
}

#[test]
fn failures_are_typed_errors_with_the_last_good_point() {
    let e = continuation(&Wall, &[0.0], 0.0, 1.0, &Settings::default()).unwrap_err();
    let BifurcationError::StepUnderflow {
        last_lambda,
        branch,
        points,
        ..
    } = e
    else {
        panic!("{e}")
    };
    assert!(last_lambda <= 1.0 && last_lambda > 0.99, "{last_lambda}");
    assert_eq!(branch.points.len(), points);
    for bad in [
        Settings {
            ds: 0.0,
            ..Settings::default()
        },
        Settings {
            ds: f64::NAN,
            ..Settings::default()
        },
        Settings {
            lambda_min: 2.0,
            lambda_max: 1.0,
            ..Settings::default()
        },
        Settings {
            max_iterations: 0,
            ..Settings::default()
        },
    ] {
        assert!(matches!(
            continuation(&Wall, &[0.0], 0.0, 1.0, &bad),
            Err(BifurcationError::BadArgument { .. })
        ));
    }
    assert!(matches!(
        correct(&Wall, &[0.0, 1.0], 0.0, &Settings::default()),
        Err(BifurcationError::BadArgument { .. })
    ));
    let _ = PI;
}

/// The pitchfork map x ↦ λx − x³: the fixed point 0 has the multiplier λ, through +1 at λ = 1
/// without a turn (a branch point); the branch that crosses there is x² = λ − 1, whose
/// multiplier 3 − 2λ passes −1 at λ = 2 (a period doubling).
struct Pitchfork;
impl MapFamily<1> for Pitchfork {
    fn map(&self, y: &[f64; 1], l: f64) -> [f64; 1] {
        [l * y[0] - y[0].powi(3)]
    }
    fn jacobian(&self, y: &[f64; 1], l: f64) -> [[f64; 1]; 1] {
        [[l - 3.0 * y[0] * y[0]]]
    }
}

#[test]
fn branch_point_located_and_switched() {
    let settings = Settings {
        lambda_max: 2.2,
        ds: 0.05,
        ..Settings::default()
    };
    let fixed = PeriodicPoints::new(&Pitchfork, 1).unwrap();
    let trivial = continuation(&fixed, &[0.0], 0.5, 1.0, &settings).unwrap();
    let bp = trivial
        .special
        .iter()
        .find(|s| s.kind == Kind::BranchPoint)
        .unwrap();
    assert!((bp.point.lambda - 1.0).abs() < 1e-8, "{}", bp.point.lambda);
    for h in [0.01, -0.01] {
        let side = roadchaos_bifurcation::switch_at_branch_point(&fixed, bp, h, &settings).unwrap();
        assert!(side.points.len() > 5);
        for p in &side.points {
            assert!(
                (p.x[0] * p.x[0] - (p.lambda - 1.0)).abs() < 1e-9,
                "x = {}, λ = {}",
                p.x[0],
                p.lambda
            );
            assert!(p.x[0] * h.signum() > 0.0 || p.x[0].abs() < 1e-6);
        }
        let pd = side
            .special
            .iter()
            .find(|s| s.kind == Kind::PeriodDoubling)
            .unwrap();
        assert!((pd.point.lambda - 2.0).abs() < 1e-8);
    }
}

#[test]
fn an_observer_that_breaks_stops_the_continuation_as_cancelled() {
    use std::ops::ControlFlow;
    use std::sync::atomic::{AtomicUsize, Ordering};
    let settings = Settings {
        lambda_max: 3.56,
        ..Settings::default()
    };
    let fixed = PeriodicPoints::new(&Logistic, 1).unwrap();
    let seen = AtomicUsize::new(0);
    let stop_at_third = |_: &roadchaos_bifurcation::Point| {
        if seen.fetch_add(1, Ordering::Relaxed) == 2 {
            ControlFlow::Break(())
        } else {
            ControlFlow::Continue(())
        }
    };
    let r = roadchaos_bifurcation::continuation_observed(
        &fixed,
        &[0.6],
        2.5,
        1.0,
        &settings,
        &stop_at_third,
    );
    assert_eq!(r, Err(BifurcationError::Cancelled));
    assert_eq!(seen.load(Ordering::Relaxed), 3);
    let full = continuation(&fixed, &[0.6], 2.5, 1.0, &settings).unwrap();
    assert!(full.points.len() > 3);
}
