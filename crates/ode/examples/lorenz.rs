//! The Lorenz system (σ = 10, ρ = 28, β = 8/3) with DOP853, sampled on a fixed output grid through
//! the dense output. Prints every tenth sample and the work done.
//!
//! `cargo run --example lorenz -p roadchaos-ode [-- T_END]`

use roadchaos_ode::{Dop853, Integrator, Options, Output, Trajectory};

fn main() {
    let t_end: f64 = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(20.0);
    let (sigma, rho, beta) = (10.0, 28.0, 8.0 / 3.0);
    let lorenz = move |_t: f64, s: &[f64; 3], ds: &mut [f64; 3]| {
        ds[0] = sigma * (s[1] - s[0]);
        ds[1] = s[0] * (rho - s[2]) - s[1];
        ds[2] = s[0] * s[1] - beta * s[2];
    };
    let mut samples = Trajectory::new();
    let sol = Integrator::new(Dop853::new(), Options::default().rtol(1e-10).atol(1e-10))
        .solve(
            &lorenz,
            0.0,
            [1.0, 1.0, 1.0],
            t_end,
            Output::Grid { dt: 0.1 },
            &mut samples,
        )
        .expect("Lorenz integration");
    println!("{:>8} {:>12} {:>12} {:>12}", "t", "x", "y", "z");
    for (t, s) in samples.t.iter().zip(&samples.y).step_by(10) {
        println!("{t:8.2} {:12.6} {:12.6} {:12.6}", s[0], s[1], s[2]);
    }
    println!(
        "{} samples, {} accepted steps, {} rejected, {} right-hand-side evaluations",
        samples.len(),
        sol.stats.accepted,
        sol.stats.rejected,
        sol.stats.rhs_evals
    );
}
