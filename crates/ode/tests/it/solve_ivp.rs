//! What scipy's `solve_ivp` users expect: output at given times (`t_eval`), the status and
//! message, `nfev`/`njev`, and the events per event function (`t_events`, `y_events`).

use roadchaos_ode::{
    Direction, Discard, Dop853, Dopri5, Event, Integrator, Jacobian, OdeError, Options, Output,
    System, Termination, Trajectory, Variational,
};

fn oscillator(_t: f64, y: &[f64; 2], dy: &mut [f64; 2]) {
    dy[0] = y[1];
    dy[1] = -y[0];
}

/// The bits of a state, for comparisons that must be exact.
fn bits(y: [f64; 2]) -> [u64; 2] {
    y.map(f64::to_bits)
}

fn tight() -> Options<2> {
    Options::default().rtol(1e-12).atol(1e-14)
}

#[test]
fn states_at_given_times_match_the_exact_solution() {
    // Uneven times, one on t0 and one on t_end: cos t and −sin t to the tolerance.
    let times = [0.0, 0.013, 0.5, 1.999, 2.0, 4.25, 7.0, 9.999_999, 10.0];
    let mut traj = Trajectory::new();
    let sol = Integrator::new(Dop853::new(), tight())
        .solve(
            &oscillator,
            0.0,
            [1.0, 0.0],
            10.0,
            Output::At(&times),
            &mut traj,
        )
        .unwrap();
    assert_eq!(traj.t, times);
    for (t, y) in traj.t.iter().zip(&traj.y) {
        assert!((y[0] - t.cos()).abs() < 1e-11, "t = {t}: {}", y[0]);
        assert!((y[1] + t.sin()).abs() < 1e-11, "t = {t}: {}", y[1]);
    }
    assert_eq!(
        bits(traj.y[0]),
        bits([1.0, 0.0]),
        "the initial state itself at t0"
    );
    assert_eq!(
        bits(*traj.y.last().unwrap()),
        bits(sol.y),
        "the final state itself at t_end"
    );
}

#[test]
fn given_times_do_not_change_the_steps() {
    // t_eval is served from the dense output: the same steps as a run with no output at all.
    let times: Vec<f64> = (0..=300).map(|k| 0.033 * f64::from(k)).collect();
    let mut integ = Integrator::new(Dopri5::new(), tight());
    let plain = integ
        .solve(
            &oscillator,
            0.0,
            [1.0, 0.0],
            10.0,
            Output::None,
            &mut Discard,
        )
        .unwrap();
    let at = integ
        .solve(
            &oscillator,
            0.0,
            [1.0, 0.0],
            10.0,
            Output::At(&times),
            &mut Discard,
        )
        .unwrap();
    assert_eq!(plain.stats.accepted, at.stats.accepted);
    assert_eq!(plain.stats.rejected, at.stats.rejected);
    assert_eq!(bits(plain.y), bits(at.y));
}

#[test]
fn given_times_equal_the_grid_bit_for_bit() {
    // Two paths to the same states: Output::Grid computes t0 + k dt itself; Output::At is given
    // the same numbers.
    let dt = 0.37;
    let mut grid = Trajectory::new();
    let mut integ = Integrator::new(Dop853::new(), Options::default().rtol(1e-9));
    integ
        .solve(
            &oscillator,
            0.0,
            [1.0, 0.0],
            10.0,
            Output::Grid { dt },
            &mut grid,
        )
        .unwrap();
    let times: Vec<f64> = (0..grid.len()).map(|k| k as f64 * dt).collect();
    let mut at = Trajectory::new();
    integ
        .solve(
            &oscillator,
            0.0,
            [1.0, 0.0],
            10.0,
            Output::At(&times),
            &mut at,
        )
        .unwrap();
    assert_eq!(grid, at);
}

#[test]
fn given_times_backwards() {
    let times = [3.0, 2.5, 1.0, -0.5];
    let mut traj = Trajectory::new();
    Integrator::new(Dop853::new(), tight())
        .solve(
            &oscillator,
            3.0,
            [3f64.cos(), -3f64.sin()],
            -0.5,
            Output::At(&times),
            &mut traj,
        )
        .unwrap();
    assert_eq!(traj.t, times);
    for (t, y) in traj.t.iter().zip(&traj.y) {
        assert!((y[0] - t.cos()).abs() < 1e-11, "t = {t}");
    }
}

#[test]
fn given_times_stop_at_a_terminal_event() {
    // x = cos t falls through 0 at π/2: the times after it are not emitted.
    let times = [0.5, 1.0, 1.5, 1.6, 2.0];
    let events = [Event::terminal(
        |_t: f64, y: &[f64; 2]| y[0],
        Direction::Falling,
    )];
    let mut traj = Trajectory::new();
    let sol = Integrator::new(Dop853::new(), tight())
        .solve_with_events(
            &oscillator,
            0.0,
            [1.0, 0.0],
            5.0,
            Output::At(&times),
            &events,
            &mut traj,
        )
        .unwrap();
    assert_eq!(traj.t, [0.5, 1.0, 1.5]);
    assert!((sol.t - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    assert_eq!(sol.termination.status(), 1);
    assert_eq!(sol.termination.message(), "A termination event occurred.");
}

#[test]
fn bad_times_are_refused_by_index() {
    let run = |times: &[f64]| {
        Integrator::new(Dopri5::new(), Options::default())
            .solve(
                &oscillator,
                0.0,
                [1.0, 0.0],
                2.0,
                Output::At(times),
                &mut Discard,
            )
            .unwrap_err()
    };
    let reason = |e: OdeError| match e {
        OdeError::InvalidOutputTime {
            index,
            reason,
            t0,
            t_end,
            ..
        } => {
            assert_eq!((t0, t_end), (0.0, 2.0));
            (index, reason)
        }
        other => panic!("{other:?}"),
    };
    assert_eq!(reason(run(&[0.5, f64::NAN])), (1, "not finite"));
    assert_eq!(
        reason(run(&[0.5, 2.5])),
        (1, "outside the interval of integration")
    );
    assert_eq!(
        reason(run(&[-0.1])),
        (0, "outside the interval of integration")
    );
    let not_after = "not strictly after the previous time in the direction of integration";
    assert_eq!(reason(run(&[0.5, 1.0, 0.7])), (2, not_after));
    assert_eq!(reason(run(&[0.5, 0.5])), (1, not_after));
    let e = run(&[1.0, 0.5]);
    assert!(e.to_string().contains("times[1] = 0.5"), "{e}");
    // An empty slice is a run with no output.
    let sol = Integrator::new(Dopri5::new(), Options::default())
        .solve(
            &oscillator,
            0.0,
            [1.0, 0.0],
            2.0,
            Output::At(&[]),
            &mut Discard,
        )
        .unwrap();
    assert_eq!(sol.termination, Termination::Completed);
}

#[test]
fn events_grouped_per_event_function() {
    // cos t on [0, 10]: x crosses 0 at π/2 + kπ, k = 0, 1, 2; the grouping per event function
    // must agree with the time-ordered list.
    let component: [fn(f64, &[f64; 2]) -> f64; 2] = [|_t, y| y[0], |_t, y| y[1]];
    let events = [
        Event::recorded(component[0], Direction::Both),
        Event::recorded(component[1], Direction::Rising),
    ];
    let sol = Integrator::new(Dop853::new(), tight())
        .solve_with_events(
            &oscillator,
            0.0,
            [1.0, 0.0],
            10.0,
            Output::None,
            &events,
            &mut Discard,
        )
        .unwrap();
    assert_eq!(sol.termination.status(), 0);
    assert_eq!(sol.t_events.len(), 2);
    assert_eq!(sol.y_events.len(), 2);
    let pi = std::f64::consts::PI;
    let zeros: Vec<f64> = (0..3).map(|k| pi / 2.0 + f64::from(k) * pi).collect();
    assert_eq!(sol.t_events[0].len(), zeros.len());
    for (t, z) in sol.t_events[0].iter().zip(&zeros) {
        assert!((t - z).abs() < 1e-11, "{t} vs {z}");
    }
    // y = −sin t rises through 0 where sin t falls through it: t = π and 3π (at 2π it falls).
    assert_eq!(sol.t_events[1].len(), 2);
    for (k, t) in sol.t_events[1].iter().enumerate() {
        let expected = (2 * k + 1) as f64 * pi;
        assert!((t - expected).abs() < 1e-11, "{t} vs {expected}");
        assert!(
            (sol.y_events[1][k][0] + 1.0).abs() < 1e-11,
            "cos = −1 there"
        );
    }
    for i in 0..2 {
        let listed: Vec<(f64, [f64; 2])> = sol
            .events
            .iter()
            .filter(|h| h.index == i)
            .map(|h| (h.t, h.y))
            .collect();
        let grouped: Vec<(f64, [f64; 2])> = sol.t_events[i]
            .iter()
            .copied()
            .zip(sol.y_events[i].iter().copied())
            .collect();
        assert_eq!(listed, grouped);
    }
    assert_eq!(
        sol.termination.message(),
        "The solver successfully reached the end of the integration interval."
    );
}

struct Pendulum;
impl System<2> for Pendulum {
    fn rhs(&self, _t: f64, y: &[f64; 2], dy: &mut [f64; 2]) {
        dy[0] = y[1];
        dy[1] = -y[0].sin();
    }
}
impl Jacobian<2> for Pendulum {
    fn jacobian(&self, _t: f64, y: &[f64; 2], jac: &mut [[f64; 2]; 2]) {
        *jac = [[0.0, 1.0], [-y[0].cos(), 0.0]];
    }
}

#[test]
fn jacobian_evaluations_are_counted() {
    let mut integ = Integrator::new(Dop853::new(), Options::default().rtol(1e-10));
    let plain = integ
        .solve(&Pendulum, 0.0, [0.5, 0.0], 3.0, Output::None, &mut Discard)
        .unwrap();
    assert_eq!(plain.stats.jac_evals, 0);
    assert!(plain.stats.rhs_evals > 0);
    let var = Variational::<_, 2, 6>::new(&Pendulum);
    let mut integ = Integrator::new(Dop853::new(), Options::default().rtol(1e-10));
    let tangent = integ
        .solve(
            &var,
            0.0,
            var.start(&[0.5, 0.0]),
            3.0,
            Output::None,
            &mut Discard,
        )
        .unwrap();
    assert!(tangent.stats.rhs_evals > 0);
    assert_eq!(tangent.stats.jac_evals, tangent.stats.rhs_evals);
}
