//! The rasters of the experiments of `roadchaos-escape`: a sweep's classes over (ω, a), a safe
//! basin over the initial states.

use roadchaos_escape::{Basin, SweepPoint};

use super::{PlotError, RGBColor, Raster};

/// The sweep's classes and their colours, in the order of `Class::code`.
pub const SWEEP_CLASSES: [(&str, RGBColor); 5] = [
    ("periodic", RGBColor(166, 206, 227)),
    ("quasi-periodic", RGBColor(178, 223, 138)),
    ("chaotic", RGBColor(227, 26, 28)),
    ("escaped", RGBColor(90, 90, 90)),
    ("undecided", RGBColor(253, 191, 111)),
];

/// A basin's two kinds of initial state and their colours.
pub const BASIN_KINDS: [(&str, RGBColor); 2] = [
    ("stays to the horizon", RGBColor(166, 206, 227)),
    ("escapes", RGBColor(90, 90, 90)),
];

/// The grid's values, in order of first appearance.
fn unique(values: impl Iterator<Item = f64>) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::new();
    for v in values {
        if !out.iter().any(|u| u.to_bits() == v.to_bits()) {
            out.push(v);
        }
    }
    out
}

/// The classes of a sweep over (ω, a) — points ω-major, as `escape::sweep` returns them — as a
/// raster (x = ω, y = a); an error if the points are not a full grid.
pub fn class_raster(points: &[SweepPoint]) -> Result<Raster<'static>, PlotError> {
    let xs = unique(points.iter().map(|p| p.omega));
    let ys = unique(points.iter().map(|p| p.a));
    let grid = xs.len() * ys.len() == points.len()
        && points.iter().enumerate().all(|(k, p)| {
            p.omega.to_bits() == xs[k / ys.len()].to_bits()
                && p.a.to_bits() == ys[k % ys.len()].to_bits()
        });
    if !grid {
        return Err(PlotError::NotAGrid {
            points: points.len(),
            xs: xs.len(),
            ys: ys.len(),
        });
    }
    Ok(Raster {
        xs,
        ys,
        class: points
            .iter()
            .map(|p| Some(usize::from(p.outcome.class().code())))
            .collect(),
        classes: &SWEEP_CLASSES,
    })
}

/// A safe basin over the initial (well coordinate, rate): the states that stay to the horizon,
/// those that escape.
pub fn basin_raster<const N: usize>(basin: &Basin<N>) -> Raster<'static> {
    Raster {
        xs: basin.q0.clone(),
        ys: basin.p0.clone(),
        class: basin
            .escape
            .iter()
            .map(|t| Some(usize::from(t.is_some())))
            .collect(),
        classes: &BASIN_KINDS,
    }
}
