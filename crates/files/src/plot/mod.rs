//! SVG plots sized for a slide (plotters, SVG backend: no font files needed; text is left to the
//! viewer's sans-serif): shown at [`SIZE`] = 960 × 640 px with text of at least [`TICK_PX`] =
//! 16 px, drawn on a [`FINE`] = four times finer grid so that curves get fractional
//! coordinates, the legend where it covers no data. Everything returns the SVG as text; the
//! shells write it ([`crate::Outputs`], [`crate::write_atomic`]).
//!
//! - [`svg`]: line and point [`Series`] on [`Axes`]; [`svg_layers`]: over a [`Raster`] of
//!   classes (one filled cell per grid point, a legend entry per class); [`svg_marked`]: with
//!   names beside values of the y axis ([`road_class_marks`]: the ISO 8608 classes).
//! - [`class_raster`] (and [`class_raster_of_rows`] from a sweep table) and [`basin_raster`]:
//!   the rasters of `roadchaos-escape`'s sweeps over (ω, a) and safe basins.
//! - [`recurrence_svg`]: a recurrence plot with axes and title, its image reduced by density.
//! - [`tick`] (tick labels, never "-0") and [`thin`] (long series cut to a few thousand
//!   points).

mod attractor_map;
mod chart;
mod classes;
mod legend;
mod raster;
mod recurrence;
mod scale;

pub use attractor_map::{attractor_classes, attractor_map_svg, attractor_points, attractor_raster};
pub use chart::{svg, svg_layers, svg_marked};
pub use classes::{
    BASIN_KINDS, ESCAPE_PROBABILITY_BANDS, SWEEP_CLASSES, basin_kind, basin_raster, class_raster,
    class_raster_of_rows, escape_probability_band, escape_probability_raster, road_class_marks,
};
pub use plotters::style::RGBColor;
pub use raster::Raster;
pub use recurrence::{RECURRENCE_SIZE, recurrence_svg};
pub use scale::{thin, tick};

/// One curve or point set.
#[derive(Debug, Clone, PartialEq)]
pub struct Series<'a> {
    /// Legend label (none when empty).
    pub label: &'a str,
    /// Points `(x, y)`.
    pub points: Vec<(f64, f64)>,
    /// Draw as points instead of a line.
    pub dots: bool,
}

/// Axes of a plot: its title, the axis labels (with their units) and the scales.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Axes<'a> {
    /// Title above the plot.
    pub title: &'a str,
    /// x-axis label.
    pub x: &'a str,
    /// y-axis label.
    pub y: &'a str,
    /// Logarithmic x axis.
    pub log_x: bool,
    /// Logarithmic y axis.
    pub log_y: bool,
}

/// The size a plot is shown at (px).
pub const SIZE: (u32, u32) = (960, 640);
/// The drawing's own coordinates are this many times finer than the shown size (the SVG is
/// scaled down by its `viewBox`), so that curves get quarter-pixel coordinates, not staircases.
pub const FINE: u32 = 4;

/// plotters' font size for a text at least `px` high at the shown size (its SVG backend
/// writes `font-size` = the whole size / 1.24).
pub(crate) fn font(px: f64) -> f64 {
    (px * FINE as f64 * 1.24).ceil()
}

/// A pixel length at the shown size in the drawing's coordinates.
pub(crate) fn px(v: u32) -> u32 {
    v * FINE
}
/// Text sizes at the shown size (px): title, axis labels, tick labels and legend.
pub const TITLE_PX: f64 = 24.0;
/// See [`TITLE_PX`].
pub const LABEL_PX: f64 = 20.0;
/// See [`TITLE_PX`].
pub const TICK_PX: f64 = 16.0;

/// Why a plot could not be made.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum PlotError {
    /// plotters refused to draw.
    #[error("drawing the plot: {0}")]
    Draw(String),
    /// The points of a map do not form a full grid.
    #[error("the {points} points are not a full grid ({xs} x values by {ys} y values)")]
    NotAGrid {
        /// The points given.
        points: usize,
        /// Distinct x values among them.
        xs: usize,
        /// Distinct y values among them.
        ys: usize,
    },
    /// A sweep table names a class there is none of.
    #[error("{0:?} is no class of a sweep ({classes})", classes = SWEEP_CLASSES.map(|c| c.0).join(", "))]
    UnknownClass(String),
}
