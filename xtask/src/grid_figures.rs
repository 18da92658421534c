//! Maps over a grid drawn as filled rasters (`roadchaos_files::plot`), written beside their
//! tables: the classes from rest over (ω, a) with the critical curves on top, and the safe basin.

use std::path::{Path, PathBuf};

use roadchaos_escape::{Basin, SweepPoint};
use roadchaos_files::plot::{Axes, Series, basin_raster, class_raster, svg_layers};
use roadchaos_melnikov::{MelnikovError, corrected, eq18_as_printed};
use roadchaos_model::{Variant, presets};

use crate::error::{Error, Result};
use crate::output::write_atomic;

/// The classes of a sweep over (ω, amplitude) — points ω-major, as `escape::sweep` returns
/// them — as a raster, with `overlay` (critical curves) on top, written to `dir/name.svg`.
pub fn class_map(
    dir: &Path,
    name: &str,
    axes: &Axes,
    points: &[SweepPoint],
    overlay: &[Series],
) -> Result<PathBuf> {
    let raster = class_raster(points).map_err(|e| format!("{name}: {e}"))?;
    let path = dir.join(format!("{name}.svg"));
    let svg = svg_layers(axes, Some(&raster), overlay)?;
    write_atomic(&path, svg.as_bytes())?;
    Ok(path)
}

/// Both critical amplitude curves of the quarter car (Eq. 18 as printed, and the corrected
/// one of `variant`) at 201 frequencies over the ω range of a sweep, cut to the part that falls
/// on its map (its amplitude range with the margin of the outer cells).
pub fn melnikov_overlay(variant: Variant, points: &[SweepPoint]) -> Result<Vec<Series<'static>>> {
    let range = |f: fn(&SweepPoint) -> f64| {
        points
            .iter()
            .map(f)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(v), hi.max(v))
            })
    };
    let (w_lo, w_hi) = range(|p| p.omega);
    let (a_lo, a_hi) = range(|p| p.a);
    let curve = |f: &dyn Fn(f64) -> Result<f64, MelnikovError>| {
        let mut pts = Vec::new();
        for i in 0..=200 {
            let w = w_lo + (w_hi - w_lo) * f64::from(i) / 200.0;
            let a = f(w)?;
            if (0.8 * a_lo..=1.25 * a_hi).contains(&a) {
                pts.push((w, a));
            }
        }
        Ok::<_, Error>(pts)
    };
    Ok(vec![
        Series {
            label: "Eq. 18 as printed",
            points: curve(&|w| eq18_as_printed(&presets::PAPER, w))?,
            dots: false,
        },
        Series {
            label: "corrected a_c",
            points: curve(&|w| corrected(&presets::PAPER, variant, w))?,
            dots: false,
        },
    ])
}

/// A safe basin at forcing frequency `omega` over the initial (well coordinate, rate), its
/// escapes banded by time, written to `dir/name.svg`.
pub fn basin_map<const N: usize>(
    dir: &Path,
    name: &str,
    axes: &Axes,
    basin: &Basin<N>,
    omega: f64,
) -> Result<PathBuf> {
    let path = dir.join(format!("{name}.svg"));
    let svg = svg_layers(axes, Some(&basin_raster(basin, omega)), &[])?;
    write_atomic(&path, svg.as_bytes())?;
    Ok(path)
}
