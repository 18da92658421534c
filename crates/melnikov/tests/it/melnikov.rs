//! The Melnikov analysis: orbits, closed forms against quadrature, the printed and corrected
//! critical curves, and the computed manifolds against the first-order prediction.

use approx::assert_relative_eq;
use roadchaos_melnikov::quadrature::{integrate, integrate_real_line};
use roadchaos_melnikov::{
    Heteroclinic, MelnikovError, QuarterCarMelnikov, ReducedOscillator, corrected,
    corrected_by_quadrature, critical_forcing, eq18_as_printed, extrema,
};
use roadchaos_model::{DimensionlessParams, Variant, presets};
use roadchaos_ode::{Dop853, Integrator, Options, Output};

/// The closed-form orbit solves ÿ + y + A3 y³ = 0 to 1e-12 on t ∈ [−40, 40], with the saddle
/// energy, for several A3.
#[test]
fn heteroclinic_orbit_solves_the_equation() {
    for a3 in [-1.0, -4.0, -16.0, -100.0] {
        let o = Heteroclinic::quarter_car(a3).unwrap();
        assert_relative_eq!(o.energy(), 1.0 / (4.0 * -a3), max_relative = 1e-15);
        for i in -400..=400 {
            let t = i as f64 * 0.1;
            let (y, v) = (o.y(t), o.v(t));
            assert!(
                (o.acceleration(t) + y + a3 * y.powi(3)).abs() < 1e-12,
                "A3 {a3}, t {t}"
            );
            assert!(
                (o.hamiltonian(y, v) - o.energy()).abs() < 1e-12,
                "A3 {a3}, t {t}"
            );
            // v = dy/dt, by a central difference
            let h = 1e-5;
            assert!(((o.y(t + h) - o.y(t - h)) / (2.0 * h) - v).abs() < 1e-9);
        }
        assert_relative_eq!(o.y(40.0), o.saddle(), max_relative = 1e-12);
    }
}

/// Independent check: DOP853 from the orbit's point at t = 0 follows the closed form (the orbit
/// is unstable, so only over a few time units).
#[test]
fn heteroclinic_orbit_matches_integration() {
    let o = Heteroclinic::quarter_car(-16.0).unwrap();
    let rhs = |_t: f64, s: &[f64; 2], ds: &mut [f64; 2]| {
        ds[0] = s[1];
        ds[1] = -s[0] + 16.0 * s[0].powi(3);
    };
    let mut check = |t: f64, s: &[f64; 2]| {
        assert!(
            (s[0] - o.y(t)).abs() < 1e-9 && (s[1] - o.v(t)).abs() < 1e-9,
            "t {t}"
        );
    };
    Integrator::new(Dop853::new(), Options::default().rtol(1e-13).atol(1e-15))
        .solve(
            &rhs,
            0.0,
            [0.0, o.v(0.0)],
            8.0,
            Output::Grid { dt: 0.5 },
            &mut check,
        )
        .unwrap();
}

/// The printed orbit (time scale √(2A3)/2) solves the equation only for A3 = −1.
#[test]
fn printed_orbit_holds_only_for_unit_a3() {
    let residual = |a3: f64| {
        let h = 1e-4;
        (-30..=30)
            .map(|i| {
                let t = i as f64 * 0.1;
                let y = |t| Heteroclinic::as_printed(a3, t).0;
                let acc = (y(t + h) - 2.0 * y(t) + y(t - h)) / (h * h);
                (acc + y(t) + a3 * y(t).powi(3)).abs()
            })
            .fold(0.0, f64::max)
    };
    assert!(residual(-1.0) < 1e-6, "{}", residual(-1.0));
    assert!(residual(-16.0) > 0.1, "{}", residual(-16.0));
}

#[test]
fn gauss_kronrod_is_exact_for_polynomials_and_converges() {
    // one panel allowed and a tolerance it cannot certify: an error, not a number
    assert!(matches!(
        integrate(|x| x.powi(22), -1.0, 1.0, 1e-300, 1e-300, 1),
        Err(MelnikovError::Quadrature { intervals: 1, .. })
    ));
    let v = integrate(|x| x.powi(22), -1.0, 1.0, 1e-14, 1e-14, 50).unwrap();
    assert_relative_eq!(v, 2.0 / 23.0, max_relative = 1e-14);
    let v = integrate(
        |x: f64| x.sin(),
        0.0,
        std::f64::consts::PI,
        1e-14,
        1e-14,
        100,
    )
    .unwrap();
    assert_relative_eq!(v, 2.0, max_relative = 1e-14);
    // the real line: ∫ sech²(t) = 2, ∫ e^{−t²} = √π
    let v = integrate_real_line(|t: f64| 1.0 / t.cosh().powi(2), 1.0, 1e-15, 1e-13).unwrap();
    assert_relative_eq!(v, 2.0, max_relative = 1e-12);
    let v = integrate_real_line(|t: f64| (-t * t).exp(), 1.0, 1e-15, 1e-13).unwrap();
    assert_relative_eq!(v, std::f64::consts::PI.sqrt(), max_relative = 1e-12);
}

/// Closed form = quadrature to 1e-10 over a grid of ω and t0, both variants.
#[test]
fn melnikov_closed_form_equals_quadrature() {
    for variant in [Variant::AsPrinted, Variant::Derived] {
        for &omega in &[0.3, 1.0, 1.5, 2.2, 3.1, 5.0] {
            let m = QuarterCarMelnikov::new(&presets::PAPER, variant, 0.1, omega).unwrap();
            for k in 0..12 {
                let t0 = k as f64 * 0.7;
                let (a, b) = (m.closed_form(t0), m.quadrature(t0).unwrap());
                assert!(
                    (a - b).abs() < 1e-10 * a.abs().max(1e-3),
                    "ω {omega}, t0 {t0}: {a} vs {b}"
                );
            }
        }
    }
}

/// The softening Duffing oscillator ẍ + cẋ + αx − βx³ = F cos ωt: the textbook
/// F_c = 2cα^{3/2} sinh(πω/√(2α)) / (3πω√β), matched by quadrature along its own orbit.
#[test]
fn duffing_critical_forcing() {
    let closed = |c: f64, alpha: f64, beta: f64, w: f64| {
        2.0 * c * alpha.powf(1.5) * (std::f64::consts::PI * w / (2.0 * alpha).sqrt()).sinh()
            / (3.0 * std::f64::consts::PI * w * beta.sqrt())
    };
    assert!((closed(1.0, 1.0, 1.0, 0.5) - 0.5745).abs() < 5e-5);
    for (alpha, beta) in [(1.0, 1.0), (2.0, 0.5), (0.5, 3.0)] {
        let o = Heteroclinic::new(alpha, beta).unwrap();
        for w in [0.2, 0.5, 1.3, 2.0] {
            let q = critical_forcing(|s| o.v(s), 0.1, w, 1.0 / o.rate()).unwrap();
            assert_relative_eq!(q, closed(0.1, alpha, beta, w), max_relative = 1e-10);
        }
    }
}

/// Eq. 18 as printed: its value at ω = 1.5 lies between the paper's points with the text's
/// A2 = 1, but above both with the caption's A2 = 1.5.
#[test]
fn eq18_as_printed_and_the_two_points() {
    let eta = eq18_as_printed(&presets::PAPER, 1.5).unwrap();
    assert_relative_eq!(eta, 0.10699411590909738, max_relative = 1e-12);
    assert!(presets::POINT_1.a < eta && eta < presets::POINT_2.a);
    let eta15 = eq18_as_printed(&presets::FIG4_CAPTION, 1.5).unwrap();
    assert_relative_eq!(eta15, 0.14837414272430308, max_relative = 1e-12);
    assert!(eta15 > presets::POINT_2.a);
}

/// The paper: the minimum of the curve lies near ω ≈ 2.2, the unsprung resonance √(A2 M).
/// Eq. 18 as printed has it at 2.267 (√5 = 2.236); no maximum exists in (0.1, 5].
#[test]
fn extrema_of_the_curves() {
    let ex = extrema(|w| eq18_as_printed(&presets::PAPER, w), 0.1, 5.0, 400).unwrap();
    assert_eq!(ex.len(), 1, "{ex:?}");
    assert!(!ex[0].maximum);
    assert!((ex[0].omega - 2.267).abs() < 2e-3, "{ex:?}");
    let ex = extrema(
        |w| corrected(&presets::PAPER, Variant::AsPrinted, w),
        0.1,
        5.0,
        400,
    )
    .unwrap();
    assert_eq!(ex.len(), 1, "{ex:?}");
    assert!((ex[0].omega - 5f64.sqrt()).abs() < 0.1, "{ex:?}");
}

/// The corrected curve: closed form = quadrature; both paper points lie far above it at ω = 1.5,
/// for both variants; read as a = C1 η (the caption's reading), the printed formula happens to
/// fall within 7 % of it there, while the plotted η is a thousand times larger.
#[test]
fn corrected_curve() {
    for variant in [Variant::AsPrinted, Variant::Derived] {
        for w in [0.5, 1.5, 2.2, 4.0] {
            let a = corrected(&presets::PAPER, variant, w).unwrap();
            let b = corrected_by_quadrature(&presets::PAPER, variant, w).unwrap();
            assert_relative_eq!(a, b, max_relative = 1e-10);
        }
        let ac = corrected(&presets::PAPER, variant, 1.5).unwrap();
        assert!(ac < 2e-4 && ac > 5e-5, "{variant:?}: {ac}");
        assert!(presets::POINT_1.a > 100.0 * ac);
    }
    let ac = corrected(&presets::PAPER, Variant::AsPrinted, 1.5).unwrap();
    let eta = eq18_as_printed(&presets::PAPER, 1.5).unwrap();
    assert!(
        (ac / (presets::PAPER.c1 * eta) - 1.0).abs() < 0.07,
        "{}",
        ac / (presets::PAPER.c1 * eta)
    );
    // the closed form of the corrected curve, written out
    let p = presets::PAPER;
    let w: f64 = 1.5;
    let gain = p.m_ratio * (p.a2.powi(2) + p.c2.powi(2) * w * w).sqrt()
        / ((p.a2 * p.m_ratio - w * w).powi(2) + p.c2.powi(2) * w * w).sqrt();
    let want = p.c1 * 2.0 * (std::f64::consts::PI * w / 2f64.sqrt()).sinh()
        / (3.0 * std::f64::consts::PI * (-p.a3).sqrt() * w.powi(3))
        / gain;
    assert_relative_eq!(ac, want, max_relative = 1e-13);
}

/// Liouville: the monodromy determinant of the damped oscillator is e^{−cT}; the fixed point is
/// a fixed point; the multipliers are those of a saddle.
#[test]
fn periodic_orbit_near_each_saddle() {
    let osc = ReducedOscillator {
        damping: 0.01,
        a3: -16.0,
        force: 0.005,
        omega: 1.5,
        phase: 0.3,
    };
    for sign in [-1.0, 1.0] {
        let o = osc.saddle_orbit(sign, 0.4).unwrap();
        let back = osc.flow(0.4, o.point, 0.4 + osc.period()).unwrap();
        assert!((back[0] - o.point[0]).abs() < 1e-11 && (back[1] - o.point[1]).abs() < 1e-11);
        assert_relative_eq!(
            o.lambda_u * o.lambda_s,
            (-0.01 * osc.period()).exp(),
            max_relative = 1e-9
        );
        assert!(o.lambda_u > 100.0 && o.lambda_s.abs() < 0.01);
        assert!((o.point[0] - sign * 0.25).abs() < 0.01);
    }
}

/// The computed splitting of the manifolds equals the first-order Melnikov prediction
/// d(t0) ≈ M(t0)/|f(q0(0))| to within 1 % of its amplitude, and the discrepancy shrinks like ε
/// (second order) when forcing and damping are halved.
#[test]
fn manifold_splitting_matches_melnikov() {
    let discrepancy = |eps: f64| {
        let osc = ReducedOscillator {
            damping: 0.5 * eps,
            a3: -16.0,
            force: eps,
            omega: 1.5,
            phase: 0.0,
        };
        let (mut worst, mut amp) = (0.0f64, 0.0f64);
        for k in 0..8 {
            let s = osc.splitting(k as f64 * osc.period() / 8.0).unwrap();
            worst = worst.max((s.distance - s.predicted()).abs());
            amp = amp.max(s.predicted().abs());
        }
        worst / amp
    };
    let (d1, d2) = (discrepancy(4e-3), discrepancy(2e-3));
    assert!(d1 < 0.01 && d2 < 0.01, "{d1} {d2}");
    assert!(
        d2 < 0.7 * d1,
        "relative discrepancy {d1} -> {d2} does not shrink with ε"
    );
}

/// The manifold curves for Fig. 3 start at the saddle orbit and stay in the well's box.
#[test]
fn manifold_curves() {
    let osc = ReducedOscillator {
        damping: 0.001,
        a3: -16.0,
        force: 0.003,
        omega: 1.5,
        phase: 0.0,
    };
    let left = osc.saddle_orbit(-1.0, 0.0).unwrap();
    let wu = osc.manifold(&left, true, 1e-6, 100, 4, 0.5).unwrap();
    let right = osc.saddle_orbit(1.0, 0.0).unwrap();
    let ws = osc.manifold(&right, false, 1e-6, 100, 4, 0.5).unwrap();
    assert!(
        wu.len() > 200 && ws.len() > 200,
        "{} {}",
        wu.len(),
        ws.len()
    );
    for p in wu.iter().chain(&ws) {
        assert!(p[0].abs() <= 0.5);
    }
    // both reach the middle of the well, near the unperturbed orbit's peak speed
    let peak = Heteroclinic::quarter_car(-16.0).unwrap().v(0.0);
    for branch in [&wu, &ws] {
        let near = branch
            .iter()
            .filter(|p| p[0].abs() < 0.02)
            .map(|p| p[1])
            .fold(0.0, f64::max);
        assert!((near - peak).abs() < 0.05 * peak, "{near} vs {peak}");
    }
}

#[test]
fn bad_input_is_an_error() {
    let no_saddle = DimensionlessParams {
        a3: 2.0,
        ..presets::PAPER
    };
    assert_eq!(
        eq18_as_printed(&no_saddle, 1.5),
        Err(MelnikovError::NoSaddle { a3: 2.0 })
    );
    assert_eq!(
        corrected(&presets::PAPER, Variant::Derived, 0.0),
        Err(MelnikovError::NonPositiveOmega { omega: 0.0 })
    );
    assert!(matches!(
        Heteroclinic::new(f64::NAN, 1.0),
        Err(MelnikovError::NonFinite { .. })
    ));
    assert!(matches!(
        Heteroclinic::new(1.0, -1.0),
        Err(MelnikovError::NonPositive { name: "beta", .. })
    ));
    let osc = ReducedOscillator {
        damping: 0.0,
        a3: 0.5,
        force: 0.0,
        omega: 1.0,
        phase: 0.0,
    };
    assert_eq!(
        osc.saddle_orbit(1.0, 0.0),
        Err(MelnikovError::NoSaddle { a3: 0.5 })
    );
    assert!(matches!(
        QuarterCarMelnikov::new(&presets::PAPER, Variant::Derived, f64::INFINITY, 1.5),
        Err(MelnikovError::NonFinite { name: "a", .. })
    ));
}
