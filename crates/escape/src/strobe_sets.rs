//! The distances of strobe sets (max norm) by which end states are grouped into attractors,
//! matched between runs and tracked along a path.

/// The points of an aperiodic end state compared with an attractor's sample.
const PROBE: usize = 16;

/// The max-norm distance of two states.
pub(crate) fn distance<const N: usize>(a: &[f64; N], b: &[f64; N]) -> f64 {
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
}

/// The Hausdorff distance of two point sets (max norm): the larger one-sided [`reach`].
pub(crate) fn set_distance<const N: usize>(a: &[[f64; N]], b: &[[f64; N]]) -> f64 {
    reach(a, b).max(reach(b, a))
}

/// The last points of an aperiodic end state (at most [`PROBE`]), compared with an
/// attractor's sample.
pub(crate) fn tail<const N: usize>(points: &[[f64; N]]) -> &[[f64; N]] {
    &points[points.len().saturating_sub(PROBE)..]
}

/// The largest distance from a point of `from` to the nearest point of `to`.
pub(crate) fn reach<const N: usize>(from: &[[f64; N]], to: &[[f64; N]]) -> f64 {
    from.iter()
        .map(|p| {
            to.iter()
                .map(|q| distance(p, q))
                .fold(f64::INFINITY, f64::min)
        })
        .fold(0.0, f64::max)
}

/// The largest distance from a point of `points` to its nearest other point (0 for one).
pub(crate) fn spacing<const N: usize>(points: &[[f64; N]]) -> f64 {
    (0..points.len())
        .map(|i| {
            (0..points.len())
                .filter(|&j| j != i)
                .map(|j| distance(&points[i], &points[j]))
                .fold(f64::INFINITY, f64::min)
        })
        .filter(|d| d.is_finite())
        .fold(0.0, f64::max)
}
