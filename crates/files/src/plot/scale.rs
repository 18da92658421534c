//! Axis ranges, tick labels and the thinning of long series.

/// A tick label: rounded to 9 decimals of the shortest form, never "-0".
pub fn tick(v: f64) -> String {
    let r = (v * 1e9).round() / 1e9;
    if r.abs() < 1e-300 {
        return "0".into();
    }
    if r.abs() >= 1e5 || r.abs() < 1e-4 {
        return format!("{r:e}");
    }
    format!("{r}")
}

/// Keeps at most `max` points, evenly spaced (plots need no more than a few thousand).
pub fn thin(points: Vec<(f64, f64)>, max: usize) -> Vec<(f64, f64)> {
    if points.len() <= max {
        return points;
    }
    let step = points.len().div_ceil(max);
    points.into_iter().step_by(step).collect()
}

pub(crate) fn range(values: impl Iterator<Item = f64>, log: bool) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite() && (!log || *v > 0.0)) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if log {
        return (lo / 1.2, hi * 1.2);
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        0.5 * lo.abs().max(1.0)
    };
    (lo - pad, hi + pad)
}

/// Where in the axes `v` lies, from 0 (low end) to 1 (high end).
pub(crate) fn fraction(v: f64, (lo, hi): (f64, f64), log: bool) -> f64 {
    if log {
        (v.ln() - lo.ln()) / (hi.ln() - lo.ln())
    } else {
        (v - lo) / (hi - lo)
    }
}
