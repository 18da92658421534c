//! A user-defined system with its own state size: a chain of five masses joined by springs
//! (state `[x1..x5, v1..v5]`, N = 10), integrated by DOPRI5 with per-component tolerances. Energy
//! is conserved; the example prints its relative drift.
//!
//! `cargo run --example custom_system -p roadchaos-ode`

use roadchaos_ode::{Discard, Dopri5, Integrator, Options, Output, System};

/// Five unit masses between two walls, unit springs.
struct Chain;

impl System<10> for Chain {
    fn rhs(&self, _t: f64, s: &[f64; 10], ds: &mut [f64; 10]) {
        for i in 0..5 {
            let left = if i == 0 { 0.0 } else { s[i - 1] };
            let right = if i == 4 { 0.0 } else { s[i + 1] };
            ds[i] = s[5 + i];
            ds[5 + i] = left - 2.0 * s[i] + right;
        }
    }
}

fn energy(s: &[f64; 10]) -> f64 {
    let kinetic: f64 = s[5..].iter().map(|v| 0.5 * v * v).sum();
    let mut potential = 0.5 * s[0] * s[0] + 0.5 * s[4] * s[4];
    for i in 0..4 {
        potential += 0.5 * (s[i + 1] - s[i]).powi(2);
    }
    kinetic + potential
}

fn main() {
    let mut y0 = [0.0; 10];
    y0[2] = 1.0; // displace the middle mass
    let opts = Options::default().tolerances(
        [1e-10; 10],
        [[1e-12; 5], [1e-10; 5]].concat().try_into().expect("10"),
    );
    let sol = Integrator::new(Dopri5::new(), opts)
        .solve(&Chain, 0.0, y0, 100.0, Output::None, &mut Discard)
        .expect("chain");
    let (e0, e1) = (energy(&y0), energy(&sol.y));
    println!("positions at t = 100: {:?}", &sol.y[..5]);
    println!(
        "energy {e0:.12} -> {e1:.12}, relative drift {:.2e}, {} steps",
        (e1 - e0) / e0,
        sol.stats.accepted
    );
}
