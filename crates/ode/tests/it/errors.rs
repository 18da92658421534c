//! Failure is a value: every bad input and every breakdown gives its `OdeError`.

use roadchaos_ode::{Discard, Dop853, Dopri5, Integrator, OdeError, Options, Output, Rk4};

fn decay(_t: f64, y: &[f64; 1], dy: &mut [f64; 1]) {
    dy[0] = -y[0];
}

fn run(opts: Options<1>, y0: f64, t1: f64, output: Output) -> Result<f64, OdeError> {
    Integrator::new(Dopri5::new(), opts)
        .solve(&decay, 0.0, [y0], t1, output, &mut Discard)
        .map(|s| s.y[0])
}

#[test]
fn bad_tolerances() {
    let e = run(Options::default().rtol(-1.0), 1.0, 1.0, Output::None).unwrap_err();
    assert_eq!(
        e,
        OdeError::InvalidTolerance {
            name: "rtol",
            component: 0,
            value: -1.0
        }
    );
    let e = run(Options::default().atol(f64::NAN), 1.0, 1.0, Output::None).unwrap_err();
    assert!(matches!(e, OdeError::InvalidTolerance { name: "atol", .. }));
    let e = run(
        Options::default().rtol(0.0).atol(0.0),
        1.0,
        1.0,
        Output::None,
    )
    .unwrap_err();
    assert!(matches!(e, OdeError::InvalidTolerance { .. }));
}

#[test]
fn non_finite_inputs() {
    let e = run(Options::default(), f64::NAN, 1.0, Output::None).unwrap_err();
    assert!(
        matches!(e, OdeError::NonFiniteInitial { ref what, .. } if what == "y0[0]"),
        "{e}"
    );
    let e = run(Options::default(), 1.0, f64::INFINITY, Output::None).unwrap_err();
    assert!(matches!(e, OdeError::NonFiniteInitial { ref what, .. } if what == "t_end"));
}

#[test]
fn bad_steps_and_grids() {
    let e = run(Options::default().fixed_step(0.0), 1.0, 1.0, Output::None).unwrap_err();
    assert_eq!(
        e,
        OdeError::InvalidStep {
            name: "fixed step",
            value: 0.0
        }
    );
    let e = run(Options::default().h_initial(-1.0), 1.0, 1.0, Output::None).unwrap_err();
    assert_eq!(
        e,
        OdeError::InvalidStep {
            name: "h_initial",
            value: -1.0
        }
    );
    let e = run(Options::default(), 1.0, 1.0, Output::Grid { dt: -0.1 }).unwrap_err();
    assert_eq!(
        e,
        OdeError::InvalidGrid {
            dt: -0.1,
            t0: 0.0,
            t_end: 1.0
        }
    );
    let e = run(Options::default(), 1.0, 1.0, Output::Grid { dt: 0.0 }).unwrap_err();
    assert!(matches!(e, OdeError::InvalidGrid { .. }));
}

#[test]
fn rk4_cannot_adapt() {
    let e = Integrator::new(Rk4::new(), Options::default())
        .solve(&decay, 0.0, [1.0], 1.0, Output::None, &mut Discard)
        .unwrap_err();
    assert_eq!(e, OdeError::NoErrorEstimate { method: "RK4" });
}

/// y' = y² from y(0) = 1 blows up at t = 1: the adaptive solvers stop with a step-size underflow
/// just before it, the fixed-step one with a non-finite state; none hangs or returns NaN.
#[test]
fn blow_up_is_reported() {
    let blow = |_t: f64, y: &[f64; 1], dy: &mut [f64; 1]| dy[0] = y[0] * y[0];
    for e in [
        Integrator::new(Dopri5::new(), Options::default())
            .solve(&blow, 0.0, [1.0], 2.0, Output::None, &mut Discard)
            .unwrap_err(),
        Integrator::new(Dop853::new(), Options::default())
            .solve(&blow, 0.0, [1.0], 2.0, Output::None, &mut Discard)
            .unwrap_err(),
    ] {
        match e {
            OdeError::StepUnderflow { t, h } => {
                assert!(
                    (t - 1.0).abs() < 1e-3 && h.abs() < 1e-10,
                    "t = {t}, h = {h}"
                )
            }
            other => panic!("expected StepUnderflow, got {other}"),
        }
    }
    let e = Integrator::new(Rk4::new(), Options::default().fixed_step(0.01))
        .solve(&blow, 0.0, [1.0], 2.0, Output::None, &mut Discard)
        .unwrap_err();
    assert!(
        matches!(e, OdeError::NonFiniteState { t } if (0.9..1.1).contains(&t)),
        "{e}"
    );
}

#[test]
fn nan_from_the_right_hand_side() {
    let nan = |_t: f64, _y: &[f64; 1], dy: &mut [f64; 1]| dy[0] = f64::NAN;
    let e = Integrator::new(Dopri5::new(), Options::default())
        .solve(&nan, 0.0, [1.0], 1.0, Output::None, &mut Discard)
        .unwrap_err();
    assert_eq!(e, OdeError::NonFiniteState { t: 0.0 });
}

#[test]
fn step_limit() {
    let e = run(
        Options::default().max_steps(3).rtol(1e-12),
        1.0,
        100.0,
        Output::None,
    )
    .unwrap_err();
    assert!(matches!(e, OdeError::MaxSteps { max_steps: 3, .. }), "{e}");
    let e = Integrator::new(
        Rk4::new(),
        Options::default().fixed_step(1e-3).max_steps(10),
    )
    .solve(&decay, 0.0, [1.0], 1.0, Output::None, &mut Discard)
    .unwrap_err();
    assert_eq!(
        e,
        OdeError::MaxSteps {
            t: 0.0,
            max_steps: 10
        }
    );
}

#[test]
fn empty_interval_returns_the_initial_state() {
    let mut seen = Vec::new();
    let sol = Integrator::new(Dopri5::new(), Options::default())
        .solve(
            &decay,
            2.0,
            [1.5],
            2.0,
            Output::Grid { dt: 0.1 },
            &mut |t, y: &[f64; 1]| seen.push((t, y[0])),
        )
        .unwrap();
    assert_eq!(sol.y[0].to_bits(), 1.5f64.to_bits());
    assert_eq!(seen, vec![(2.0, 1.5)]);
}
