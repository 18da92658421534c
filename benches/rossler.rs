//! The Rössler benchmark series shared by the RQA benches: the x-component of
//! `ẋ = −y − z, ẏ = x + a y, ż = b + z (x − c)` with a = b = 0.25, c = 4, sampled every 0.05 after
//! a transient of 100 time units, by DOP853 at 1e-10.

use roadchaos_ode::{Dop853, Integrator, Options, Output};

/// `n` samples of the Rössler x-component.
pub fn rossler_x(n: usize) -> Vec<f64> {
    let (a, b, c) = (0.25, 0.25, 4.0);
    let f = move |_t: f64, s: &[f64; 3], ds: &mut [f64; 3]| {
        ds[0] = -s[1] - s[2];
        ds[1] = s[0] + a * s[1];
        ds[2] = b + s[2] * (s[0] - c);
    };
    let dt = 0.05;
    let t0 = 100.0;
    let mut out = Vec::with_capacity(n);
    Integrator::new(Dop853::new(), Options::default().rtol(1e-10).atol(1e-12))
        .solve(
            &f,
            0.0,
            [1.0, 1.0, 0.0],
            t0 + dt * (n as f64 - 0.5),
            Output::Grid { dt },
            &mut |t: f64, s: &[f64; 3]| {
                if t >= t0 - 1e-9 && out.len() < n {
                    out.push(s[0]);
                }
            },
        )
        .expect("Rössler integration");
    assert_eq!(out.len(), n);
    out
}
