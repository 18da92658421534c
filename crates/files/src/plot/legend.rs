//! Where the legend goes: the emptiest corner, or room made above the data.

use plotters::prelude::SeriesLabelPosition;

use super::scale::fraction;
use super::{Axes, Raster, Series};

/// The legend's corner and the y range that leaves it clear of the data: the corner whose box
/// (a third of the width, a row per series high) holds the fewest points; if every corner holds
/// some, the y range grows upwards until the top one is empty.
pub(crate) fn legend_place(
    series: &[Series],
    raster: Option<&Raster>,
    x: (f64, f64),
    y: (f64, f64),
    axes: &Axes,
) -> (SeriesLabelPosition, (f64, f64)) {
    let rows = series.iter().filter(|s| !s.label.is_empty()).count()
        + raster.map_or(0, |r| r.classes.len());
    let height = (0.055 * rows as f64 + 0.04).min(0.9);
    let width = 0.45;
    let centres = raster.map(Raster::centres).unwrap_or_default();
    let points: Vec<(f64, f64)> = series
        .iter()
        .flat_map(|s| s.points.iter())
        .chain(&centres)
        .filter(|p| p.0.is_finite() && p.1.is_finite())
        .map(|p| (fraction(p.0, x, axes.log_x), fraction(p.1, y, axes.log_y)))
        .collect();
    let count = |left: bool, top: bool| {
        points
            .iter()
            .filter(|(u, v)| {
                (if left { *u <= width } else { *u >= 1.0 - width })
                    && (if top {
                        *v >= 1.0 - height
                    } else {
                        *v <= height
                    })
            })
            .count()
    };
    let corners = [(false, true), (true, true), (false, false), (true, false)];
    let (left, top, n) = corners
        .iter()
        .map(|&(left, top)| (left, top, count(left, top)))
        .min_by_key(|&(_, _, n)| n)
        .expect("four corners");
    if n == 0 {
        let pos = match (left, top) {
            (false, true) => SeriesLabelPosition::UpperRight,
            (true, true) => SeriesLabelPosition::UpperLeft,
            (false, false) => SeriesLabelPosition::LowerRight,
            (true, false) => SeriesLabelPosition::LowerLeft,
        };
        return (pos, y);
    }
    // room above the data: the data keep the lower 1 − height of the new range
    let grow = 1.0 / (1.0 - height);
    let top = if axes.log_y {
        (y.0.ln() + (y.1.ln() - y.0.ln()) * grow).exp()
    } else {
        y.0 + (y.1 - y.0) * grow
    };
    let left = count(true, true) < count(false, true);
    let pos = if left {
        SeriesLabelPosition::UpperLeft
    } else {
        SeriesLabelPosition::UpperRight
    };
    (pos, (y.0, top))
}
