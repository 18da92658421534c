//! Maps over a grid drawn as filled rasters (`roadchaos_files::plot`), written beside their
//! tables: the classes from rest over (ω, a) with the critical curves on top, and the safe basin.

use std::path::{Path, PathBuf};

use roadchaos_escape::{Basin, SweepPoint};
use roadchaos_files::plot::{Axes, Series, basin_raster, class_raster, svg_layers};

use crate::output::write_atomic;

/// The classes of a sweep over (ω, amplitude) — points ω-major, as `escape::sweep` returns
/// them — as a raster, with `overlay` (critical curves) on top, written to `dir/name.svg`.
pub fn class_map(
    dir: &Path,
    name: &str,
    axes: &Axes,
    points: &[SweepPoint],
    overlay: &[Series],
) -> Result<PathBuf, String> {
    let raster = class_raster(points).map_err(|e| format!("{name}: {e}"))?;
    let path = dir.join(format!("{name}.svg"));
    let svg = svg_layers(axes, Some(&raster), overlay).map_err(|e| e.to_string())?;
    write_atomic(&path, svg.as_bytes())?;
    Ok(path)
}

/// A safe basin over the initial (well coordinate, rate), written to `dir/name.svg`.
pub fn basin_map<const N: usize>(
    dir: &Path,
    name: &str,
    axes: &Axes,
    basin: &Basin<N>,
) -> Result<PathBuf, String> {
    let path = dir.join(format!("{name}.svg"));
    let svg = svg_layers(axes, Some(&basin_raster(basin)), &[]).map_err(|e| e.to_string())?;
    write_atomic(&path, svg.as_bytes())?;
    Ok(path)
}
