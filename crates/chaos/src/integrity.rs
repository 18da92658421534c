//! Integrity measures of a safe basin sampled on a grid (Soliman & Thompson, J. Sound Vib. 135,
//! 1989; Lenci & Rega): how much of the initial-condition plane stays safe, and how deep.

use crate::ChaosError;

/// Integrity of a safe basin given on a rectangular grid of points `(x_i, y_j)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Integrity {
    /// Fraction of the grid points that are safe (the unnormalised global integrity measure).
    pub area_fraction: f64,
    /// Radius of the largest disc around `centre` containing only safe points (0 if the centre
    /// itself is unsafe): the unnormalised local integrity measure.
    pub local_radius: f64,
    /// Radius of the largest disc anywhere containing only safe points: the unnormalised
    /// integrity factor.
    pub factor_radius: f64,
}

/// Measures the safe set `safe[i * ny + j]` at `(xs[i], ys[j])`. A disc's radius is the distance
/// from its centre grid point to the nearest unsafe grid point or to the grid's edge, in the
/// plane's own units (normalise by the same measures of a reference basin, e.g. the unforced
/// one, to get the GIM, LIM and IF of the literature).
pub fn integrity(
    xs: &[f64],
    ys: &[f64],
    safe: &[bool],
    centre: (f64, f64),
) -> Result<Integrity, ChaosError> {
    if safe.len() != xs.len() * ys.len() || safe.is_empty() {
        return Err(ChaosError::GridMismatch {
            expected: xs.len() * ys.len(),
            found: safe.len(),
        });
    }
    let ny = ys.len();
    let at = |i: usize, j: usize| (xs[i], ys[j]);
    let unsafe_pts: Vec<(f64, f64)> = (0..xs.len())
        .flat_map(|i| (0..ny).map(move |j| (i, j)))
        .filter(|&(i, j)| !safe[i * ny + j])
        .map(|(i, j)| at(i, j))
        .collect();
    let (x0, x1) = (xs[0].min(xs[xs.len() - 1]), xs[0].max(xs[xs.len() - 1]));
    let (y0, y1) = (ys[0].min(ys[ny - 1]), ys[0].max(ys[ny - 1]));
    let radius = |p: (f64, f64)| {
        let edge = (p.0 - x0).min(x1 - p.0).min(p.1 - y0).min(y1 - p.1);
        unsafe_pts
            .iter()
            .map(|q| (p.0 - q.0).hypot(p.1 - q.1))
            .fold(edge, f64::min)
    };
    let mut factor = 0.0f64;
    let mut n_safe = 0usize;
    for i in 0..xs.len() {
        for j in 0..ny {
            if safe[i * ny + j] {
                n_safe += 1;
                factor = factor.max(radius(at(i, j)));
            }
        }
    }
    // the grid point nearest to the centre
    let ci = (0..xs.len())
        .min_by(|&a, &b| {
            (xs[a] - centre.0)
                .abs()
                .total_cmp(&(xs[b] - centre.0).abs())
        })
        .unwrap_or(0);
    let cj = (0..ny)
        .min_by(|&a, &b| {
            (ys[a] - centre.1)
                .abs()
                .total_cmp(&(ys[b] - centre.1).abs())
        })
        .unwrap_or(0);
    let local = if safe.get(ci * ny + cj).copied().unwrap_or(false) {
        radius(at(ci, cj))
    } else {
        0.0
    };
    Ok(Integrity {
        area_fraction: n_safe as f64 / safe.len() as f64,
        local_radius: local,
        factor_radius: factor,
    })
}
