//! Helpers shared by the integration tests.
#![allow(dead_code)]

use roadchaos_ode::{Discard, Integrator, Method, OdeError, Options, Output, Solution, System};

/// Least-squares slope of log(err) against log(h).
pub fn fitted_order(h: &[f64], err: &[f64]) -> f64 {
    let n = h.len() as f64;
    let x: Vec<f64> = h.iter().map(|v| v.ln()).collect();
    let y: Vec<f64> = err.iter().map(|v| v.ln()).collect();
    let mx = x.iter().sum::<f64>() / n;
    let my = y.iter().sum::<f64>() / n;
    let sxy: f64 = x.iter().zip(&y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = x.iter().map(|a| (a - mx) * (a - mx)).sum();
    sxy / sxx
}

/// Final state of a fixed-step run.
pub fn fixed<M: Method<N>, S: System<N>, const N: usize>(
    method: M,
    sys: &S,
    t0: f64,
    y0: [f64; N],
    t1: f64,
    h: f64,
) -> Result<Solution<N>, OdeError> {
    Integrator::new(method, Options::default().fixed_step(h)).solve(
        sys,
        t0,
        y0,
        t1,
        Output::None,
        &mut Discard,
    )
}

/// Max-norm distance.
pub fn dist<const N: usize>(a: &[f64; N], b: &[f64; N]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}
