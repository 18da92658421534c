//! The quarter-car model: physical and dimensionless forms agree, conversions invert, the
//! potential's saddles, the Jacobian, the two Eq. 8 variants, escape, and input validation.

use approx::assert_relative_eq;
use proptest::prelude::*;
use roadchaos_model::{
    DimensionlessParams, Harmonic, ModelError, PhysicalParams, PhysicalQuarterCar, QuarterCar,
    Variant, barrier_energy, escape_event, potential, presets, saddle, state_to_dimensionless,
    state_to_physical,
};
use roadchaos_ode::{
    Discard, Dop853, Integrator, OdeError, Options, Output, System, Termination, Trajectory,
};

/// A physical car whose dimensionless groups are the paper's but with A1 = 2 (so that every
/// time and velocity scale matters): m1 = 250 kg, α1 = A1² m1 = 1000 N/m.
fn physical_paper_car(a1: f64) -> PhysicalParams {
    DimensionlessParams {
        a1,
        ..presets::PAPER
    }
    .to_physical(250.0)
    .unwrap()
}

/// `Derived` in τ = A1 t equals Eqs 1-2 in t, state by state, to 1e-9.
#[test]
fn derived_equals_physical_after_rescaling() {
    let a1 = 2.0;
    let phys = physical_paper_car(a1);
    let dimless = phys.to_dimensionless().unwrap();
    assert_relative_eq!(dimless.a1, a1, max_relative = 1e-15);
    let road_tau = presets::POINT_1;
    let road_t = road_tau.to_physical(a1);
    let car = QuarterCar::new(dimless, road_tau, Variant::Derived).unwrap();
    let pcar = PhysicalQuarterCar::new(phys, road_t).unwrap();
    let s0 = [0.05, -0.02, 0.01, 0.03];
    let p0 = state_to_physical(&s0, a1);
    let opts = Options::default().rtol(1e-13).atol(1e-15);
    let tau_end = 60.0;
    let mut ours = Trajectory::new();
    Integrator::new(Dop853::new(), opts.clone())
        .solve(&car, 0.0, s0, tau_end, Output::Grid { dt: 0.5 }, &mut ours)
        .unwrap();
    let mut theirs = Trajectory::new();
    Integrator::new(Dop853::new(), opts)
        .solve(
            &pcar,
            0.0,
            p0,
            tau_end / a1,
            Output::Grid { dt: 0.5 / a1 },
            &mut theirs,
        )
        .unwrap();
    assert_eq!(ours.len(), theirs.len());
    for (k, (s, p)) in ours.y.iter().zip(&theirs.y).enumerate() {
        let back = state_to_dimensionless(p, a1);
        for i in 0..4 {
            assert!(
                (s[i] - back[i]).abs() < 1e-9,
                "sample {k}, component {i}: {} vs {}",
                s[i],
                back[i]
            );
        }
    }
}

/// The printed Eq. 8 lacks the factor M on the tyre damping: the variants coincide at M = 1,
/// A1 = 1 and differ exactly by (M − 1) C2 ẋ2 in ẍ2 otherwise.
#[test]
fn variants_differ_by_the_missing_factor_m() {
    let s = [0.1, -0.2, 0.03, 0.4];
    let road = presets::POINT_2;
    let rhs = |p: DimensionlessParams, v: Variant| {
        let mut ds = [0.0; 4];
        QuarterCar::new(p, road, v).unwrap().rhs(0.7, &s, &mut ds);
        ds
    };
    let unit_mass = DimensionlessParams {
        m_ratio: 1.0,
        ..presets::PAPER
    };
    let (a, b) = (
        rhs(unit_mass, Variant::AsPrinted),
        rhs(unit_mass, Variant::Derived),
    );
    for i in 0..4 {
        assert_relative_eq!(a[i], b[i], max_relative = 1e-15);
    }
    let p = presets::PAPER;
    let (a, b) = (rhs(p, Variant::AsPrinted), rhs(p, Variant::Derived));
    let expected = -(p.m_ratio - 1.0) * p.c2 * s[3];
    assert_relative_eq!(b[3] - a[3], expected, max_relative = 1e-12);
    assert_relative_eq!(b[1] - a[1], -expected, max_relative = 1e-12);
}

#[test]
fn saddles_and_barrier() {
    let ys = saddle(-16.0).unwrap();
    assert_relative_eq!(ys, 0.25);
    // V'(ys) = ys + A3 ys³ = 0, and V has its maximum there
    assert!((ys - 16.0 * ys.powi(3)).abs() < 1e-15);
    assert!(potential(ys, -16.0) > potential(0.99 * ys, -16.0));
    assert!(potential(ys, -16.0) > potential(1.01 * ys, -16.0));
    assert_relative_eq!(
        barrier_energy(-16.0).unwrap(),
        1.0 / 64.0,
        max_relative = 1e-15
    );
    for a3 in [0.0, 1.0] {
        assert_eq!(saddle(a3), Err(ModelError::NoSaddle { a3 }));
    }
    assert!(matches!(
        saddle(f64::NAN),
        Err(ModelError::NonFinite { .. })
    ));
}

/// Both saddles are equilibria of the full unforced model (x2 = 0 there), in both variants.
#[test]
fn saddles_are_equilibria_of_the_coupled_model() {
    let ys = saddle(presets::PAPER.a3).unwrap();
    let still = Harmonic::new(0.0, 1.5).unwrap();
    for variant in [Variant::AsPrinted, Variant::Derived] {
        let car = QuarterCar::new(presets::PAPER, still, variant).unwrap();
        for s in [[ys, 0.0, 0.0, 0.0], [-ys, 0.0, 0.0, 0.0], [0.0; 4]] {
            let mut ds = [1.0; 4];
            car.rhs(0.3, &s, &mut ds);
            assert!(
                ds.iter().all(|d| d.abs() < 1e-15),
                "{variant:?} {s:?}: {ds:?}"
            );
        }
    }
}

/// Point '2' with a large amplitude leaves the well; the escape event stops the run at
/// |y| = 2 y_s, while without it the solution blows up in finite time and the solver reports it.
#[test]
fn escape_event_stops_before_blow_up() {
    let road = Harmonic::new(0.5, 1.5).unwrap();
    let car = QuarterCar::new(presets::PAPER, road, Variant::Derived).unwrap();
    let ys = saddle(presets::PAPER.a3).unwrap();
    let escape = [escape_event(presets::PAPER.a3, 2.0).unwrap()];
    let opts = Options::default().rtol(1e-10).atol(1e-12);
    let sol = Integrator::new(Dop853::new(), opts.clone())
        .solve_with_events(
            &car,
            0.0,
            [0.0; 4],
            100.0,
            Output::None,
            &escape,
            &mut Discard,
        )
        .unwrap();
    assert_eq!(sol.termination, Termination::Event { index: 0 });
    assert_relative_eq!(sol.y[0].abs(), 2.0 * ys, max_relative = 1e-9);
    let err = Integrator::new(Dop853::new(), opts)
        .solve(&car, 0.0, [0.0; 4], 100.0, Output::None, &mut Discard)
        .unwrap_err();
    match err {
        OdeError::StepUnderflow { t, .. } | OdeError::NonFiniteState { t } => {
            assert!(
                t > sol.t && t < sol.t + 10.0,
                "blow-up at {t}, escape at {}",
                sol.t
            )
        }
        other => panic!("expected a blow-up, got {other}"),
    }
    assert_eq!(
        escape_event(-16.0, 1.0).err(),
        Some(ModelError::EscapeBound { factor: 1.0 })
    );
}

#[test]
fn validation_errors_name_the_value() {
    let mut p = physical_paper_car(1.0);
    p.m2 = -1.0;
    assert_eq!(
        p.validate(),
        Err(ModelError::NonPositive {
            name: "m2",
            value: -1.0
        })
    );
    p.m2 = f64::NAN;
    assert!(matches!(
        p.to_dimensionless(),
        Err(ModelError::NonFinite { name: "m2", .. })
    ));
    let d = DimensionlessParams {
        c2: -0.5,
        ..presets::PAPER
    };
    assert_eq!(
        QuarterCar::new(d, presets::POINT_1, Variant::Derived).err(),
        Some(ModelError::Negative {
            name: "C2",
            value: -0.5
        })
    );
    assert!(matches!(
        Harmonic::new(f64::INFINITY, 1.0),
        Err(ModelError::NonFinite { name: "a", .. })
    ));
    assert!(matches!(
        presets::PAPER.to_physical(0.0),
        Err(ModelError::NonPositive { name: "m1", .. })
    ));
}

/// The presets are the paper's numbers.
#[test]
fn presets_are_the_papers() {
    let p = presets::PAPER;
    let got = [p.c1, p.c2, p.a1, p.a2, p.a3, p.m_ratio];
    let want = [0.001, 0.5, 1.0, 1.0, -16.0, 5.0];
    for (g, w) in got.iter().zip(want) {
        assert_relative_eq!(*g, w);
    }
    assert_relative_eq!(presets::FIG4_CAPTION.a2, 1.5);
    assert_relative_eq!(presets::POINT_1.a, 0.08);
    assert_relative_eq!(presets::POINT_2.a, 0.12115);
    assert_relative_eq!(presets::POINT_2_TEXT.a, 0.12);
    assert_relative_eq!(presets::SAMPLING_DT, 0.00418);
}

proptest! {
    /// Physical → dimensionless → physical is the identity.
    #[test]
    fn conversions_invert(
        m1 in 10.0f64..1000.0, m2 in 1.0f64..100.0, c1 in 0.0f64..100.0, c2 in 0.0f64..100.0,
        alpha1 in 1.0f64..1e5, alpha2 in 0.0f64..1e6, beta1 in -1e6f64..0.0,
    ) {
        let p = PhysicalParams { m1, m2, c1, c2, alpha1, alpha2, beta1 };
        let back = p.to_dimensionless().unwrap().to_physical(m1).unwrap();
        for (a, b) in [(p.m2, back.m2), (p.c1, back.c1), (p.c2, back.c2), (p.alpha1, back.alpha1),
                       (p.alpha2, back.alpha2), (p.beta1, back.beta1)] {
            prop_assert!((a - b).abs() <= 1e-12 * a.abs().max(1.0), "{} vs {}", a, b);
        }
    }

    /// The analytic Jacobian equals central finite differences of the right-hand side.
    #[test]
    fn jacobian_matches_finite_differences(
        s in prop::array::uniform4(-0.3f64..0.3), t in 0.0f64..10.0, derived in any::<bool>(),
    ) {
        let variant = if derived { Variant::Derived } else { Variant::AsPrinted };
        let car = QuarterCar::new(presets::PAPER, presets::POINT_2, variant).unwrap();
        let jac = car.jacobian(t, &s);
        let h = 1e-6;
        for j in 0..4 {
            let (mut sp, mut sm) = (s, s);
            sp[j] += h;
            sm[j] -= h;
            let (mut fp, mut fm) = ([0.0; 4], [0.0; 4]);
            car.rhs(t, &sp, &mut fp);
            car.rhs(t, &sm, &mut fm);
            for i in 0..4 {
                let fd = (fp[i] - fm[i]) / (2.0 * h);
                prop_assert!((jac[(i, j)] - fd).abs() < 1e-7 * fd.abs().max(1.0), "({}, {}): {} vs {}", i, j, jac[(i, j)], fd);
            }
        }
    }
}
