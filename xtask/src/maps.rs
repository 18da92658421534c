//! Maps over a grid drawn as filled rasters (one cell per grid point, a legend entry per class):
//! the classes from rest over (ω, a) with the critical curves on top, and the safe basin.

use std::path::PathBuf;

use plotters::style::RGBColor;
use roadchaos_escape::{Basin, SweepPoint};

use crate::plot::{Axes, Raster, Series, plot_layers};

/// The sweep's classes, by `Class::code`.
const CLASSES: [(&str, RGBColor); 5] = [
    ("periodic", RGBColor(166, 206, 227)),
    ("quasi-periodic", RGBColor(178, 223, 138)),
    ("chaotic", RGBColor(227, 26, 28)),
    ("escaped", RGBColor(90, 90, 90)),
    ("undecided", RGBColor(253, 191, 111)),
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

/// The classes of a sweep over (ω, amplitude) — points ω-major, as `escape::sweep` returns
/// them — as a raster on a log amplitude axis, with `overlay` (critical curves) on top.
pub fn class_map(
    dir: &std::path::Path,
    name: &str,
    axes: &Axes,
    points: &[SweepPoint],
    overlay: &[Series],
) -> Result<PathBuf, String> {
    let xs = unique(points.iter().map(|p| p.omega));
    let ys = unique(points.iter().map(|p| p.a));
    if xs.len() * ys.len() != points.len() {
        return Err(format!("{name}: the sweep is not a full grid"));
    }
    let raster = Raster {
        xs,
        ys,
        class: points
            .iter()
            .map(|p| Some(usize::from(p.outcome.class().code())))
            .collect(),
        classes: &CLASSES,
    };
    let path = dir.join(format!("{name}.svg"));
    plot_layers(&path, axes, Some(&raster), overlay)?;
    Ok(path)
}

/// A safe basin over the initial (well coordinate, rate): the states that stay to the horizon,
/// those that escape.
pub fn basin_map<const N: usize>(
    dir: &std::path::Path,
    name: &str,
    axes: &Axes,
    basin: &Basin<N>,
) -> Result<PathBuf, String> {
    const KINDS: [(&str, RGBColor); 2] = [
        ("stays to the horizon", RGBColor(166, 206, 227)),
        ("escapes", RGBColor(90, 90, 90)),
    ];
    let raster = Raster {
        xs: basin.q0.clone(),
        ys: basin.p0.clone(),
        class: basin
            .escape
            .iter()
            .map(|t| Some(usize::from(t.is_some())))
            .collect(),
        classes: &KINDS,
    };
    let path = dir.join(format!("{name}.svg"));
    plot_layers(&path, axes, Some(&raster), &[])?;
    Ok(path)
}
