//! The correlation sum and a correlation-dimension estimate from its scaling region
//! (Grassberger & Procaccia: `D2 = log C(ε) / log(ε/ε0) + const` for small ε).

use crate::{Comparison, Conventions, Norm, Points, Profile, Progress, RqaError, recurrence_rates};

/// The correlation sum `C(ε) = #{(i, j): |i − j| >= w, |x_i − x_j| ≤ ε} / #{(i, j): |i − j| >= w}`
/// for every ε (Grassberger & Procaccia 1983), `w = max(theiler, 1)`: the recurrence rate with
/// the LOI (and the Theiler window) left out.
pub fn correlation_sum(
    x: &Points,
    norm: Norm,
    eps: &[f64],
    theiler: usize,
) -> Result<Vec<f64>, RqaError> {
    let conv = Conventions {
        comparison: Comparison::LessEqual,
        theiler_rr: theiler.max(1),
        ..Profile::Paper.conventions()
    };
    recurrence_rates(x, norm, eps, &conv, &Progress::new())
}

/// A least-squares line through `(ln ε, ln C)` on a scaling region.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScalingFit {
    /// The slope: the estimate of `D2`.
    pub slope: f64,
    /// The intercept of `ln C` at `ln ε = 0`.
    pub intercept: f64,
    /// Coefficient of determination of the fit.
    pub r2: f64,
    /// Points used.
    pub points: usize,
}

/// Fits `ln C = D2 ln ε + b` over the points with `lo <= ε <= hi` and `C > 0`.
pub fn correlation_dimension(
    eps: &[f64],
    c: &[f64],
    lo: f64,
    hi: f64,
) -> Result<ScalingFit, RqaError> {
    let pts: Vec<(f64, f64)> = eps
        .iter()
        .zip(c)
        .filter(|&(&e, &cv)| e >= lo && e <= hi && cv > 0.0 && e > 0.0)
        .map(|(&e, &cv)| (e.ln(), cv.ln()))
        .collect();
    if pts.len() < 2 {
        return Err(RqaError::BadScalingRegion {
            lo,
            hi,
            points: pts.len(),
        });
    }
    let n = pts.len() as f64;
    let mx = pts.iter().map(|p| p.0).sum::<f64>() / n;
    let my = pts.iter().map(|p| p.1).sum::<f64>() / n;
    let sxx: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
    let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let syy: f64 = pts.iter().map(|p| (p.1 - my).powi(2)).sum();
    let slope = sxy / sxx;
    Ok(ScalingFit {
        slope,
        intercept: my - slope * mx,
        r2: if syy > 0.0 {
            sxy * sxy / (sxx * syy)
        } else {
            1.0
        },
        points: pts.len(),
    })
}
