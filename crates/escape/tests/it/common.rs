//! What the escape crate's tests share: grid axes and the twin well they map.

use roadchaos_escape::problems::DuffingTwinWell;

/// `n` evenly spaced values from `from` to `to`, both ends included.
pub fn axis(from: f64, to: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|k| from + (to - from) * k as f64 / (n - 1) as f64)
        .collect()
}

/// The centres of `n` equal cells of `[from, to]`.
pub fn cell_centres(from: f64, to: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|k| from + (to - from) * (k as f64 + 0.5) / n as f64)
        .collect()
}

/// Duffing's twin well `x'' + 0.25 x' − x + x³ = a sin ωt`, both wells kept (escape beyond
/// |x| = 10).
pub const TWIN: DuffingTwinWell = DuffingTwinWell {
    damping: 0.25,
    bound: 10.0,
};
