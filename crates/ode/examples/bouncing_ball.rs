//! A ball dropped from 10 m that bounces with a coefficient of restitution of 0.8: each impact is
//! a terminal event; the integration restarts from the event state with the velocity reversed.
//! The impact times follow a geometric series that you can check by hand:
//! `t_1 = √(2h/g)`, then each flight lasts `0.8` times the previous one.
//!
//! `cargo run --example bouncing_ball -p roadchaos-ode [-- BOUNCES]`

use roadchaos_ode::{Direction, Discard, Dopri5, Event, Integrator, Options, Output, Termination};

fn main() {
    let bounces: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(6);
    let g: f64 = 9.81;
    let fall = move |_t: f64, s: &[f64; 2], ds: &mut [f64; 2]| {
        ds[0] = s[1];
        ds[1] = -g;
    };
    let ground = [Event::terminal(
        |_t: f64, s: &[f64; 2]| s[0],
        Direction::Falling,
    )];
    let mut integrator = Integrator::new(Dopri5::new(), Options::default().rtol(1e-12).atol(1e-12));
    let (mut t, mut state) = (0.0, [10.0, 0.0]);
    // by hand: first impact at √(2h/g) with speed √(2gh); each rebound leaves at 0.8 times the
    // impact speed and flies for 2 v / g
    let mut expected = (2.0 * 10.0 / g).sqrt();
    let mut speed = (2.0 * g * 10.0f64).sqrt();
    println!(
        "{:>7} {:>14} {:>14} {:>12}",
        "bounce", "t (computed)", "t (by hand)", "speed"
    );
    for k in 1..=bounces {
        let sol = integrator
            .solve_with_events(
                &fall,
                t,
                state,
                t + 100.0,
                Output::None,
                &ground,
                &mut Discard,
            )
            .expect("flight");
        assert_eq!(sol.termination, Termination::Event { index: 0 });
        println!("{k:7} {:14.10} {expected:14.10} {:12.6}", sol.t, -sol.y[1]);
        t = sol.t;
        state = [0.0, -0.8 * sol.y[1]];
        speed *= 0.8;
        expected += 2.0 * speed / g;
    }
}
