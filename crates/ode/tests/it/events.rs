//! Event location: accuracy, interior crossings, roots on step ends, events zero at t0, the state
//! returned at a terminal event, and output times around it.

use roadchaos_ode::{
    Direction, Discard, Dop853, Dopri5, Event, Integrator, Options, Output, Rk4, Termination,
    Trajectory,
};

const G: f64 = 9.81;

fn fall(_t: f64, y: &[f64; 2], dy: &mut [f64; 2]) {
    dy[0] = y[1];
    dy[1] = -G;
}

type Height = fn(f64, &[f64; 2]) -> f64;

fn ground() -> [Event<Height>; 1] {
    [Event::terminal(|_t, y| y[0], Direction::Falling)]
}

#[test]
fn terminal_event_time_and_state() {
    let t_hit = (2.0 * 10.0 / G).sqrt();
    for (name, sol, traj) in [
        {
            let mut traj = Trajectory::new();
            let sol = Integrator::new(Dopri5::new(), Options::default().rtol(1e-10))
                .solve_with_events(
                    &fall,
                    0.0,
                    [10.0, 0.0],
                    5.0,
                    Output::Grid { dt: 0.1 },
                    &ground(),
                    &mut traj,
                )
                .unwrap();
            ("DOPRI5", sol, traj)
        },
        {
            let mut traj = Trajectory::new();
            let sol = Integrator::new(Dop853::new(), Options::default().rtol(1e-10))
                .solve_with_events(
                    &fall,
                    0.0,
                    [10.0, 0.0],
                    5.0,
                    Output::Grid { dt: 0.1 },
                    &ground(),
                    &mut traj,
                )
                .unwrap();
            ("DOP853", sol, traj)
        },
    ] {
        assert_eq!(sol.termination, Termination::Event { index: 0 }, "{name}");
        // relative 1e-12 in t (the solution is a quadratic: the interpolants are exact)
        assert!(
            (sol.t - t_hit).abs() <= 1e-12 * t_hit,
            "{name}: t = {}, want {t_hit}",
            sol.t
        );
        // the state returned is the state at the event, not at the step end
        assert!(
            sol.y[0].abs() < 1e-10,
            "{name}: height {} at the event",
            sol.y[0]
        );
        assert!(
            (sol.y[1] + G * t_hit).abs() < 1e-9,
            "{name}: velocity {}",
            sol.y[1]
        );
        assert_eq!(sol.events.len(), 1);
        // grid outputs stop at the event: the last one is the last grid time before it
        let last = *traj.t.last().unwrap();
        assert!(
            last <= sol.t && sol.t - last < 0.1 + 1e-12,
            "{name}: last output {last}"
        );
        assert_eq!(traj.len(), (t_hit / 0.1).floor() as usize + 1, "{name}");
    }
}

/// The zero crossings of a forced oscillator's displacement against a bisection on the exact
/// solution: accuracy of events on a non-trivial dense output.
#[test]
fn recorded_events_match_exact_zeros() {
    use roadchaos_ode::problems::ForcedOscillator;
    let sys = ForcedOscillator::STANDARD;
    let y0 = [1.0, 0.0];
    let events = [Event::recorded(
        |_t: f64, y: &[f64; 2]| y[0],
        Direction::Both,
    )];
    let sol = Integrator::new(Dop853::new(), Options::default().rtol(1e-12).atol(1e-14))
        .solve_with_events(&sys, 0.0, y0, 20.0, Output::None, &events, &mut Discard)
        .unwrap();
    assert!(sol.events.len() >= 5, "{} crossings", sol.events.len());
    for hit in &sol.events {
        // bisection on the closed form around the reported time
        let (mut a, mut b) = (hit.t - 1e-3, hit.t + 1e-3);
        let fa = sys.exact(y0, a)[0];
        assert!(fa * sys.exact(y0, b)[0] < 0.0);
        for _ in 0..200 {
            let m = 0.5 * (a + b);
            if sys.exact(y0, m)[0] * fa > 0.0 {
                a = m;
            } else {
                b = m;
            }
        }
        assert!(
            (hit.t - a).abs() < 1e-10 * a.max(1.0),
            "event at {}, exact {a}",
            hit.t
        );
        assert_eq!(hit.rising, sys.exact(y0, a)[1] > 0.0);
    }
    // crossings alternate in direction
    for w in sol.events.windows(2) {
        assert_ne!(w[0].rising, w[1].rising);
    }
}

/// Two crossings inside one step (SciPy checks only step ends, scipy#9228): with y' = 1 a single
/// step spans [0, 10]; g = (y-1)(y-4) changes sign twice inside it. The interior checks at
/// h/4, h/2, 3h/4 find both; with checks at step ends only, both are missed — the stated limit.
#[test]
fn two_crossings_in_one_step() {
    let line = |_t: f64, _y: &[f64; 1], dy: &mut [f64; 1]| dy[0] = 1.0;
    let events = [Event::recorded(
        |_t: f64, y: &[f64; 1]| (y[0] - 1.0) * (y[0] - 4.0),
        Direction::Both,
    )];
    let opts = Options::default().h_initial(10.0);
    let sol = Integrator::new(Dopri5::new(), opts.clone())
        .solve_with_events(&line, 0.0, [0.0], 10.0, Output::None, &events, &mut Discard)
        .unwrap();
    assert_eq!(sol.stats.accepted, 1, "the test needs a single step");
    let times: Vec<f64> = sol.events.iter().map(|e| e.t).collect();
    assert_eq!(times.len(), 2, "{times:?}");
    assert!(
        (times[0] - 1.0).abs() < 1e-12 && (times[1] - 4.0).abs() < 1e-12,
        "{times:?}"
    );
    assert!(!sol.events[0].rising && sol.events[1].rising);
    let sol = Integrator::new(Dopri5::new(), opts.event_subdivisions(1))
        .solve_with_events(&line, 0.0, [0.0], 10.0, Output::None, &events, &mut Discard)
        .unwrap();
    assert!(sol.events.is_empty());
}

/// A root that lands exactly on a step end fires once and produces no duplicate output time
/// (scipy#17066, #19418).
#[test]
fn root_on_step_end_fires_once() {
    let line = |_t: f64, _y: &[f64; 1], dy: &mut [f64; 1]| dy[0] = 1.0;
    // non-terminal: exactly one hit at t = 1 although g = 0 at a step end
    let rec = [Event::recorded(
        |_t: f64, y: &[f64; 1]| y[0] - 1.0,
        Direction::Both,
    )];
    let sol = Integrator::new(Rk4::new(), Options::default().fixed_step(0.5))
        .solve_with_events(&line, 0.0, [0.0], 3.0, Output::None, &rec, &mut Discard)
        .unwrap();
    assert_eq!(sol.events.len(), 1, "{:?}", sol.events);
    assert_eq!(sol.events[0].t.to_bits(), 1f64.to_bits());
    assert!(sol.events[0].rising);
    // terminal, with a grid that also has t = 1: the output times are strictly increasing and
    // t = 1 appears once, with the event state
    let term = [Event::terminal(
        |_t: f64, y: &[f64; 1]| y[0] - 1.0,
        Direction::Rising,
    )];
    for output in [Output::Grid { dt: 0.25 }, Output::Steps] {
        let mut traj = Trajectory::new();
        let sol = Integrator::new(Rk4::new(), Options::default().fixed_step(0.5))
            .solve_with_events(&line, 0.0, [0.0], 3.0, output, &term, &mut traj)
            .unwrap();
        assert_eq!(sol.termination, Termination::Event { index: 0 });
        assert!(
            traj.t.windows(2).all(|w| w[0] < w[1]),
            "{output:?}: {:?}",
            traj.t
        );
        assert_eq!(
            traj.t.last().unwrap().to_bits(),
            1f64.to_bits(),
            "{output:?}: {:?}",
            traj.t
        );
        assert_eq!(
            traj.t
                .iter()
                .filter(|t| t.to_bits() == 1f64.to_bits())
                .count(),
            1
        );
    }
}

/// An event already zero at t0 does not fire there; it fires at its first later crossing.
#[test]
fn event_zero_at_start_does_not_fire() {
    let osc = |_t: f64, y: &[f64; 2], dy: &mut [f64; 2]| {
        dy[0] = y[1];
        dy[1] = -y[0];
    };
    // y = sin t: zero at t0 = 0, next zero (falling) at pi
    let events = [Event::recorded(
        |_t: f64, y: &[f64; 2]| y[0],
        Direction::Both,
    )];
    let sol = Integrator::new(Dop853::new(), Options::default().rtol(1e-12).atol(1e-14))
        .solve_with_events(
            &osc,
            0.0,
            [0.0, 1.0],
            7.0,
            Output::None,
            &events,
            &mut Discard,
        )
        .unwrap();
    let times: Vec<f64> = sol.events.iter().map(|e| e.t).collect();
    assert_eq!(times.len(), 2, "{times:?}");
    assert!((times[0] - std::f64::consts::PI).abs() < 1e-10);
    assert!((times[1] - 2.0 * std::f64::consts::PI).abs() < 1e-10);
    assert!(!sol.events[0].rising && sol.events[1].rising);
}

/// Direction filters: only rising crossings of sin t are reported.
#[test]
fn direction_filter() {
    let osc = |_t: f64, y: &[f64; 2], dy: &mut [f64; 2]| {
        dy[0] = y[1];
        dy[1] = -y[0];
    };
    let events = [Event::recorded(
        |_t: f64, y: &[f64; 2]| y[0],
        Direction::Rising,
    )];
    let sol = Integrator::new(Dopri5::new(), Options::default().rtol(1e-10).atol(1e-12))
        .solve_with_events(
            &osc,
            0.0,
            [0.0, 1.0],
            20.0,
            Output::None,
            &events,
            &mut Discard,
        )
        .unwrap();
    let tau = 2.0 * std::f64::consts::PI;
    assert_eq!(sol.events.len(), 3);
    for (k, e) in sol.events.iter().enumerate() {
        assert!(e.rising);
        assert!((e.t - (k + 1) as f64 * tau).abs() < 1e-7, "{}", e.t);
    }
}

/// Events of different closures share one slice as boxed trait objects; the earliest terminal
/// one wins and later ones in the same step are not reported.
#[test]
fn heterogeneous_events_earliest_terminal_wins() {
    let line = |_t: f64, _y: &[f64; 1], dy: &mut [f64; 1]| dy[0] = 1.0;
    type Boxed = Box<dyn Fn(f64, &[f64; 1]) -> f64>;
    let events: Vec<Event<Boxed>> = vec![
        Event::terminal(Box::new(|_t, y: &[f64; 1]| y[0] - 3.0), Direction::Rising),
        Event::recorded(Box::new(|t, _y: &[f64; 1]| t - 0.5), Direction::Rising),
        Event::terminal(Box::new(|_t, y: &[f64; 1]| y[0] - 2.0), Direction::Rising),
    ];
    let sol = Integrator::new(Dopri5::new(), Options::default().h_initial(10.0))
        .solve_with_events(&line, 0.0, [0.0], 10.0, Output::None, &events, &mut Discard)
        .unwrap();
    assert_eq!(sol.termination, Termination::Event { index: 2 });
    let idx: Vec<usize> = sol.events.iter().map(|e| e.index).collect();
    assert_eq!(idx, vec![1, 2]);
    assert!((sol.t - 2.0).abs() < 1e-12);
}
