//! Series the tests share: white noise from the tests' own generator, the Lorenz flow, the Hénon
//! map.

use roadchaos_ode::{Dop853, Integrator, Options, Output};

/// `n` uniform numbers in [0, 1) from a 64-bit xorshift started at `seed` (the test's own
/// generator: the series do not depend on the crate under test).
pub(crate) fn white_noise(n: usize, seed: u64) -> Vec<f64> {
    let mut s = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    (0..n)
        .map(|_| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        })
        .collect()
}

/// The x-component of the Lorenz system (σ = 10, ρ = 28, β = 8/3), sampled every 0.03 after a
/// transient of 20 time units.
pub(crate) fn lorenz_x(n: usize) -> Vec<f64> {
    let f = |_t: f64, s: &[f64; 3], ds: &mut [f64; 3]| {
        ds[0] = 10.0 * (s[1] - s[0]);
        ds[1] = s[0] * (28.0 - s[2]) - s[1];
        ds[2] = s[0] * s[1] - 8.0 / 3.0 * s[2];
    };
    let (dt, t0) = (0.03, 20.0);
    let mut x = Vec::with_capacity(n);
    Integrator::new(Dop853::new(), Options::default().rtol(1e-10).atol(1e-10))
        .solve(
            &f,
            0.0,
            [1.0, 1.0, 20.0],
            t0 + dt * (n as f64 - 0.5),
            Output::Grid { dt },
            &mut |t: f64, s: &[f64; 3]| {
                if t >= t0 - 1e-9 && x.len() < n {
                    x.push(s[0]);
                }
            },
        )
        .unwrap();
    x
}

/// The x-coordinate of the Hénon map `x' = 1 − 1.4 x² + y`, `y' = 0.3 x` after 100 iterations
/// from (0.1, 0.1): a chaotic attractor of dimension 1.26, embedded in two delay coordinates.
pub(crate) fn henon_x(n: usize) -> Vec<f64> {
    let (mut x, mut y) = (0.1f64, 0.1f64);
    let mut out = Vec::with_capacity(n);
    for k in 0..n + 100 {
        let next = 1.0 - 1.4 * x * x + y;
        y = 0.3 * x;
        x = next;
        if k >= 100 {
            out.push(x);
        }
    }
    out
}
