//! What a sequence of Poincaré-section points is: a cycle of some period (a fixed point, a
//! locked orbit), or not; and, for an invariant curve, its rotation number.

use faer::Mat;

use crate::ChaosError;

fn check<const N: usize>(points: &[[f64; N]], needed: usize) -> Result<(), ChaosError> {
    if points.len() < needed {
        return Err(ChaosError::TooShort {
            n: points.len(),
            needed,
        });
    }
    for (i, p) in points.iter().enumerate() {
        if let Some(v) = p.iter().find(|v| !v.is_finite()) {
            return Err(ChaosError::NonFinite {
                index: i,
                value: *v,
            });
        }
    }
    Ok(())
}

fn distance<const N: usize>(a: &[f64; N], b: &[f64; N]) -> f64 {
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
}

/// The smallest period `k ≤ max_period` of the section points, if they repeat with it: every
/// point within `tolerance` (max norm) of the point `k` later. `Some(1)` is a fixed point of the
/// section (a periodic orbit of the flow with the forcing's period), `Some(k)` a cycle of `k`
/// points (a subharmonic, or an orbit locked on a torus); `None` an invariant curve, a chaotic
/// set, or a transient not yet settled. Needs more than `2 max_period` points.
///
/// ```
/// use roadchaos_chaos::section_period;
/// let cycle: Vec<[f64; 1]> = (0..40).map(|n| [[0.1, 0.5, 0.9][n % 3]]).collect();
/// assert_eq!(section_period(&cycle, 10, 1e-12).unwrap(), Some(3));
/// ```
pub fn section_period<const N: usize>(
    points: &[[f64; N]],
    max_period: usize,
    tolerance: f64,
) -> Result<Option<usize>, ChaosError> {
    check(points, 2 * max_period + 1)?;
    if !(tolerance.is_finite() && tolerance > 0.0) {
        return Err(ChaosError::NonPositive {
            name: "tolerance",
            value: tolerance,
        });
    }
    Ok((1..=max_period).find(|&k| {
        points
            .iter()
            .zip(&points[k..])
            .all(|(a, b)| distance(a, b) <= tolerance)
    }))
}

/// The rotation number of section points on an invariant curve: the mean angle, in turns, by
/// which each point advances on the curve, in `[0, 1/2]` (a rotation by `ρ` and by `1 − ρ` are
/// the same up to orientation). The angles are taken about the points' centroid in the plane of
/// their two principal directions (faer's SVD of the centred points), so the curve must wind
/// once around its centroid in that plane — true of the small, nearly elliptic curves born at a
/// Neimark-Sacker point, whose rotation number starts at `|arg μ| / 2π` of the critical
/// multipliers `μ`. The error is about `1 / n` for `n` points.
///
/// ```
/// use roadchaos_chaos::rotation_number;
/// let rho = 0.3;
/// let pts: Vec<[f64; 2]> = (0..1000)
///     .map(|n| {
///         let t = std::f64::consts::TAU * rho * n as f64;
///         [2.0 * t.cos(), t.sin()]
///     })
///     .collect();
/// assert!((rotation_number(&pts).unwrap() - rho).abs() < 1e-3);
/// ```
pub fn rotation_number<const N: usize>(points: &[[f64; N]]) -> Result<f64, ChaosError> {
    check(points, 3)?;
    if N < 2 {
        return Err(ChaosError::TooShort { n: N, needed: 2 });
    }
    let n = points.len();
    let mut centroid = [0.0; N];
    for p in points {
        for (c, v) in centroid.iter_mut().zip(p) {
            *c += v / n as f64;
        }
    }
    let centred = Mat::<f64>::from_fn(n, N, |r, c| points[r][c] - centroid[c]);
    let svd = centred.thin_svd().map_err(|_| ChaosError::NonPositive {
        name: "section spread",
        value: 0.0,
    })?;
    let v = svd.V();
    let coordinate =
        |r: usize, axis: usize| (0..N).map(|c| centred[(r, c)] * v[(c, axis)]).sum::<f64>();
    let angle = |r: usize| coordinate(r, 1).atan2(coordinate(r, 0));
    let mut total = 0.0;
    let mut previous = angle(0);
    for r in 1..n {
        let a = angle(r);
        let mut d = a - previous;
        // the advance in (−π, π]
        d -= std::f64::consts::TAU * ((d + std::f64::consts::PI) / std::f64::consts::TAU).floor();
        if d <= -std::f64::consts::PI {
            d += std::f64::consts::TAU;
        }
        total += d;
        previous = a;
    }
    Ok((total / (n - 1) as f64 / std::f64::consts::TAU).abs())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A rotation by ρ on an ellipse in a tilted plane of R⁴, seen through a shear: the angles
    /// advance unevenly, the mean advance is ρ.
    fn curve(rho: f64, n: usize) -> Vec<[f64; 4]> {
        (0..n)
            .map(|k| {
                let t = std::f64::consts::TAU * rho * k as f64 + 0.3;
                let (u, v) = (3.0 * t.cos(), t.sin());
                let (u, v) = (u + 0.8 * v, v);
                [1.0 + u, 2.0 + 0.5 * u + v, -0.2 * v, 0.1 * u]
            })
            .collect()
    }

    #[test]
    fn rotation_number_of_a_rotation_seen_through_a_linear_map() {
        for rho in [0.05, 0.1234, 0.3953, 0.49, 0.62, 0.9] {
            let n = 2000;
            let got = rotation_number(&curve(rho, n)).unwrap();
            let want = if rho > 0.5 { 1.0 - rho } else { rho };
            assert!((got - want).abs() < 2.0 / n as f64, "ρ = {rho}: {got}");
        }
    }

    #[test]
    fn periods_of_cycles_and_curves() {
        let cycle: Vec<[f64; 2]> = (0..60)
            .map(|n| [(n % 7) as f64, 0.5 * (n % 7) as f64])
            .collect();
        assert_eq!(section_period(&cycle, 10, 1e-9).unwrap(), Some(7));
        assert_eq!(section_period(&cycle, 6, 1e-9).unwrap(), None);
        let fixed = vec![[0.25, -1.0]; 10];
        assert_eq!(section_period(&fixed, 3, 1e-12).unwrap(), Some(1));
        // an irrational rotation never repeats
        assert_eq!(section_period(&curve(0.1234, 200), 50, 1e-6).unwrap(), None);
        assert!(matches!(
            section_period(&fixed, 5, 1e-9),
            Err(ChaosError::TooShort { n: 10, needed: 11 })
        ));
        let mut bad = fixed.clone();
        bad[4][1] = f64::NAN;
        assert!(matches!(
            section_period(&bad, 2, 1e-9),
            Err(ChaosError::NonFinite { index: 4, .. })
        ));
    }
}
