//! SVG plots of the reproduced panels (plotters, SVG backend: no font files needed; text is
//! left to the viewer's sans-serif), sized for a slide: shown at 960 × 640 px with text of at
//! least 16 px, drawn on a four times finer grid.

use std::path::Path;

use plotters::prelude::*;

/// One curve or point set.
pub struct Series<'a> {
    /// Legend label.
    pub label: &'a str,
    /// Points `(x, y)`.
    pub points: Vec<(f64, f64)>,
    /// Draw as points instead of a line.
    pub dots: bool,
}

/// Axes of a plot.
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

/// A map over a grid: each grid point's class, drawn as a filled cell (edges halfway between
/// grid values, geometrically on a log axis).
pub struct Raster<'a> {
    /// The grid's x values, increasing.
    pub xs: Vec<f64>,
    /// The grid's y values, increasing.
    pub ys: Vec<f64>,
    /// The class of each point (an index into `classes`), x-major: `class[ix * ys.len() + iy]`.
    pub class: Vec<Option<usize>>,
    /// Each class's legend label and colour.
    pub classes: &'a [(&'a str, RGBColor)],
}

impl Raster<'_> {
    fn edges(v: &[f64], log: bool) -> Vec<f64> {
        let mid = |a: f64, b: f64| if log { (a * b).sqrt() } else { 0.5 * (a + b) };
        let n = v.len();
        if n == 1 {
            return if log {
                vec![v[0] / 1.1, v[0] * 1.1]
            } else {
                vec![v[0] - 0.5, v[0] + 0.5]
            };
        }
        let mut e = Vec::with_capacity(n + 1);
        // the first and last cells as wide as their neighbours
        e.push(if log {
            v[0] * v[0] / mid(v[0], v[1])
        } else {
            2.0 * v[0] - mid(v[0], v[1])
        });
        e.extend(v.windows(2).map(|w| mid(w[0], w[1])));
        e.push(if log {
            v[n - 1] * v[n - 1] / mid(v[n - 2], v[n - 1])
        } else {
            2.0 * v[n - 1] - mid(v[n - 2], v[n - 1])
        });
        e
    }

    /// The axis range the cells cover.
    fn span(&self, x: bool, log: bool) -> (f64, f64) {
        let e = Self::edges(if x { &self.xs } else { &self.ys }, log);
        (e[0], e[e.len() - 1])
    }

    fn centres(&self) -> Vec<(f64, f64)> {
        self.xs
            .iter()
            .flat_map(|&x| self.ys.iter().map(move |&y| (x, y)))
            .collect()
    }

    /// The cells of one class, neighbours along x merged into one rectangle.
    fn rectangles(&self, class: usize, log_x: bool, log_y: bool) -> Vec<[(f64, f64); 2]> {
        let (ex, ey) = (Self::edges(&self.xs, log_x), Self::edges(&self.ys, log_y));
        let ny = self.ys.len();
        let mut out = Vec::new();
        for iy in 0..ny {
            let mut ix = 0;
            while ix < self.xs.len() {
                if self.class[ix * ny + iy] != Some(class) {
                    ix += 1;
                    continue;
                }
                let start = ix;
                while ix < self.xs.len() && self.class[ix * ny + iy] == Some(class) {
                    ix += 1;
                }
                out.push([(ex[start], ey[iy]), (ex[ix], ey[iy + 1])]);
            }
        }
        out
    }
}

const COLOURS: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(0, 0, 0),
    RGBColor(140, 86, 75),
    RGBColor(127, 127, 127),
];

/// The size a plot is shown at (px).
pub const SIZE: (u32, u32) = (960, 640);
/// The drawing's own coordinates are this many times finer than the shown size (the SVG is
/// scaled down by its `viewBox`), so that curves get quarter-pixel coordinates, not staircases.
pub const FINE: u32 = 4;
/// Text sizes at the shown size (px): title, axis labels, tick labels and legend.
pub const TITLE_PX: f64 = 24.0;
/// See [`TITLE_PX`].
pub const LABEL_PX: f64 = 20.0;
/// See [`TITLE_PX`].
pub const TICK_PX: f64 = 16.0;

/// plotters' font size for a text at least `px` high at the shown size (its SVG backend
/// writes `font-size` = the whole size / 1.24).
fn font(px: f64) -> f64 {
    (px * FINE as f64 * 1.24).ceil()
}

/// A pixel length at the shown size in the drawing's coordinates.
fn px(v: u32) -> u32 {
    v * FINE
}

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

fn range(values: impl Iterator<Item = f64>, log: bool) -> (f64, f64) {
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
fn fraction(v: f64, (lo, hi): (f64, f64), log: bool) -> f64 {
    if log {
        (v.ln() - lo.ln()) / (hi.ln() - lo.ln())
    } else {
        (v - lo) / (hi - lo)
    }
}

/// The legend's corner and the y range that leaves it clear of the data: the corner whose box
/// (a third of the width, a row per series high) holds the fewest points; if every corner holds
/// some, the y range grows upwards until the top one is empty.
fn legend_place(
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

/// Writes the plot to `path` (an `.svg` file) atomically: shown at [`SIZE`], text at least
/// [`TICK_PX`] high, the legend where it covers no data, point series with their marker in the
/// legend.
pub fn plot(path: &Path, axes: &Axes, series: &[Series]) -> Result<(), String> {
    plot_layers(path, axes, None, series)
}

/// [`plot`] over a filled raster of classes (one cell per grid point, a legend entry per class).
pub fn plot_layers(
    path: &Path,
    axes: &Axes,
    raster: Option<&Raster>,
    series: &[Series],
) -> Result<(), String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (px(SIZE.0), px(SIZE.1))).into_drawing_area();
        let e = |e: &dyn std::fmt::Display| e.to_string();
        root.fill(&WHITE).map_err(|x| e(&x))?;
        let ((x0, x1), (y0, y1)) = match raster {
            // a raster fills the axes edge to edge
            Some(r) => (r.span(true, axes.log_x), r.span(false, axes.log_y)),
            None => (
                range(
                    series.iter().flat_map(|s| s.points.iter().map(|p| p.0)),
                    axes.log_x,
                ),
                range(
                    series.iter().flat_map(|s| s.points.iter().map(|p| p.1)),
                    axes.log_y,
                ),
            ),
        };
        let (position, (y0, y1)) = legend_place(series, raster, (x0, x1), (y0, y1), axes);
        let mut builder = ChartBuilder::on(&root);
        builder
            .caption(axes.title, ("sans-serif", font(TITLE_PX)))
            .margin(px(16))
            .x_label_area_size(px(64))
            .y_label_area_size(px(96));
        let formatter = |v: &f64| tick(*v);
        macro_rules! draw {
            ($chart:expr) => {{
                let mut chart = $chart.map_err(|x| e(&x))?;
                chart
                    .configure_mesh()
                    .x_desc(axes.x)
                    .y_desc(axes.y)
                    .axis_desc_style(("sans-serif", font(LABEL_PX)))
                    .label_style(("sans-serif", font(TICK_PX)))
                    .x_label_formatter(&formatter)
                    .y_label_formatter(&formatter)
                    .x_labels(8)
                    .y_labels(8)
                    .draw()
                    .map_err(|x| e(&x))?;
                if let Some(r) = raster {
                    for (class, &(label, colour)) in r.classes.iter().enumerate() {
                        let cells = r.rectangles(class, axes.log_x, axes.log_y);
                        if cells.is_empty() {
                            continue;
                        }
                        chart
                            .draw_series(
                                cells
                                    .into_iter()
                                    .map(|c| Rectangle::new(c, colour.filled())),
                            )
                            .map_err(|x| e(&x))?
                            .label(label)
                            .legend(move |(x, y)| {
                                Rectangle::new(
                                    [(x, y - px(7) as i32), (x + px(18) as i32, y + px(7) as i32)],
                                    colour.filled(),
                                )
                            });
                    }
                }
                for (k, s) in series.iter().enumerate() {
                    let colour = COLOURS[k % COLOURS.len()];
                    let pts = s
                        .points
                        .iter()
                        .copied()
                        .filter(|p| (!axes.log_x || p.0 > 0.0) && (!axes.log_y || p.1 > 0.0));
                    let marker = px(3) as i32;
                    if s.dots {
                        let anno = chart
                            .draw_series(pts.map(|p| Circle::new(p, marker, colour.filled())))
                            .map_err(|x| e(&x))?;
                        if !s.label.is_empty() {
                            anno.label(s.label).legend(move |(x, y)| {
                                Circle::new((x + px(10) as i32, y), marker, colour.filled())
                            });
                        }
                    } else {
                        let anno = chart
                            .draw_series(LineSeries::new(pts, colour.stroke_width(px(2))))
                            .map_err(|x| e(&x))?;
                        if !s.label.is_empty() {
                            anno.label(s.label).legend(move |(x, y)| {
                                PathElement::new(
                                    vec![(x, y), (x + px(20) as i32, y)],
                                    colour.stroke_width(px(2)),
                                )
                            });
                        }
                    }
                }
                if raster.is_some() || series.iter().any(|s| !s.label.is_empty()) {
                    chart
                        .configure_series_labels()
                        .position(position)
                        .label_font(("sans-serif", font(TICK_PX)))
                        .legend_area_size(px(28))
                        .margin(px(12))
                        .background_style(WHITE.mix(0.9))
                        .border_style(BLACK)
                        .draw()
                        .map_err(|x| e(&x))?;
                }
            }};
        }
        match (axes.log_x, axes.log_y) {
            (false, false) => draw!(builder.build_cartesian_2d(x0..x1, y0..y1)),
            (true, false) => draw!(builder.build_cartesian_2d((x0..x1).log_scale(), y0..y1)),
            (false, true) => draw!(builder.build_cartesian_2d(x0..x1, (y0..y1).log_scale())),
            (true, true) => {
                draw!(builder.build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale()))
            }
        }
        root.present().map_err(|x| e(&x))?;
    }
    // shown at SIZE: the drawing's coordinates stay FINE times finer through the viewBox
    let fine = format!("width=\"{}\" height=\"{}\" viewBox", px(SIZE.0), px(SIZE.1));
    let shown = format!("width=\"{}\" height=\"{}\" viewBox", SIZE.0, SIZE.1);
    let svg = svg.replacen(&fine, &shown, 1);
    crate::output::write_atomic(path, svg.as_bytes())
}

/// How one CSV file of the reproduction is drawn: columns of its rows, optionally split into
/// series by the value of a group column.
pub struct Spec {
    /// CSV file names starting with this are drawn by this spec.
    pub prefix: &'static str,
    /// Title.
    pub title: &'static str,
    /// Axis labels.
    pub x: &'static str,
    /// y label.
    pub y: &'static str,
    /// Log axes.
    pub log: (bool, bool),
    /// `(x column, y column, label, dots)` per series.
    pub series: &'static [(usize, usize, &'static str, bool)],
    /// Split every series by this column's values `(column, [(value, label suffix)])`.
    pub group: Option<(usize, &'static [(f64, &'static str)])>,
}

/// Every plotted CSV of the reproduction.
pub const SPECS: &[Spec] = &[
    Spec {
        prefix: "fig2a_potential",
        title: "Fig. 2a: potential V(y)",
        x: "relative displacement y",
        y: "potential V(y)",
        log: (false, false),
        series: &[
            (0, 1, "A3 = -4", false),
            (0, 2, "A3 = -9", false),
            (0, 3, "A3 = -16", false),
            (0, 4, "A3 = -25", false),
        ],
        group: None,
    },
    Spec {
        prefix: "fig2b_orbits",
        title: "Fig. 2b: heteroclinic orbits",
        x: "y*",
        y: "v* = dy*/dτ",
        log: (false, false),
        series: &[(3, 4, "A3 =", false)],
        group: Some((
            0,
            &[
                (-4.0, " -4"),
                (-9.0, " -9"),
                (-16.0, " -16"),
                (-25.0, " -25"),
            ],
        )),
    },
    Spec {
        prefix: "fig2b_printed_vs_derived",
        title: "Fig. 2b: orbit as printed vs derived (A₃ = −16)",
        x: "y",
        y: "v = dy/dτ",
        log: (false, false),
        series: &[(1, 2, "as printed", false), (3, 4, "derived", false)],
        group: None,
    },
    Spec {
        prefix: "fig3_manifolds",
        title: "Fig. 3: manifolds of the reduced equation (t₀ = 0)",
        x: "y",
        y: "v = dy/dτ",
        log: (false, false),
        series: &[(3, 4, "", true)],
        group: Some((2, &[(1.0, "unstable"), (0.0, "stable")])),
    },
    Spec {
        prefix: "fig3_splitting",
        title: "Fig. 3: splitting distance on y = 0",
        x: "section phase t₀",
        y: "splitting distance d",
        log: (false, false),
        series: &[
            (0, 1, "measured", true),
            (0, 2, "Melnikov, first order", false),
        ],
        group: None,
    },
    Spec {
        prefix: "fig4a_critical_curves",
        title: "Fig. 4a: critical amplitude a_c(ω)",
        x: "forcing frequency ω",
        y: "critical amplitude a_c",
        log: (false, true),
        series: &[
            (0, 1, "Eq. 18 as printed (A2 = 1)", false),
            (0, 2, "Eq. 18 as printed (A2 = 1.5)", false),
            (0, 3, "corrected (printed Eq. 8)", false),
            (0, 4, "corrected (derived Eq. 8)", false),
        ],
        group: None,
    },
    Spec {
        prefix: "fig5_",
        title: "Fig. 5: sprung-mass displacement",
        x: "time τ = A₁t",
        y: "x₁ [units of a]",
        log: (false, false),
        series: &[(0, 1, "x1", false)],
        group: None,
    },
    Spec {
        prefix: "fig6_",
        title: "Fig. 6: sprung-mass phase portrait",
        x: "x₁ [units of a]",
        y: "dx₁/dτ [units of a]",
        log: (false, false),
        series: &[(0, 1, "(x1, dx1/dtau)", false)],
        group: None,
    },
    Spec {
        prefix: "fig7_escape_series",
        title: "Fig. 7: transient of point '2' up to escape",
        x: "time τ = A₁t",
        y: "x₁ [units of a]",
        log: (false, false),
        series: &[(0, 1, "x1", false)],
        group: None,
    },
    Spec {
        prefix: "fig10_rr_vs_eps",
        title: "Fig. 10: recurrence rate RR(ε)",
        x: "threshold ε",
        y: "recurrence rate RR",
        log: (true, true),
        series: &[(0, 1, "point '1'", false), (0, 2, "point '2'", false)],
        group: None,
    },
    Spec {
        prefix: "escape_survival",
        title: "Escape of point '2': survival function",
        x: "time t (τ units)",
        y: "survival P(T > t)",
        log: (false, true),
        series: &[(0, 1, "P(T > t)", false)],
        group: None,
    },
    Spec {
        prefix: "integrity",
        title: "Basin erosion at ω = 1.5",
        x: "road amplitude a",
        y: "integrity measure",
        log: (true, false),
        series: &[
            (0, 1, "GIM", false),
            (0, 2, "LIM", false),
            (0, 3, "IF", false),
        ],
        group: None,
    },
    Spec {
        prefix: "windowed_rqa",
        title: "Windowed RQA along the escape transient of point '2'",
        x: "window start τ",
        y: "RQA measure",
        log: (false, false),
        series: &[
            (0, 1, "RR", false),
            (0, 2, "DET", false),
            (0, 3, "LAM", false),
        ],
        group: None,
    },
    Spec {
        prefix: "helmholtz_boundary",
        title: "Helmholtz-Thompson: escape from rest and Melnikov",
        x: "forcing frequency ω",
        y: "forcing amplitude F",
        log: (false, true),
        series: &[
            (0, 1, "smallest escaping F (simulated)", true),
            (0, 3, "Melnikov F_c", false),
        ],
        group: None,
    },
    Spec {
        prefix: "chaos_boundary",
        title: "Chaos/escape boundary and the Melnikov curves",
        x: "forcing frequency ω",
        y: "road amplitude a",
        log: (false, true),
        series: &[
            (0, 1, "chaotic or escaping (simulated)", true),
            (0, 2, "escaping (simulated)", true),
            (0, 4, "Eq. 18 as printed", false),
            (0, 5, "corrected a_c", false),
        ],
        group: None,
    },
    Spec {
        prefix: "bifurcation_branch_a",
        title: "The resonant orbit at ω = 1.5 continued in a",
        x: "road amplitude a",
        y: "max |y| on the orbit [units of a]",
        log: (false, false),
        series: &[(0, 2, "orbit,", true)],
        group: Some((5, &[(0.0, " stable"), (1.0, " unstable")])),
    },
    Spec {
        prefix: "bifurcation_response",
        title: "Frequency response of the quarter car",
        x: "forcing frequency ω",
        y: "max |y| on the orbit [units of a]",
        log: (false, false),
        series: &[(0, 2, "orbit,", true)],
        group: Some((5, &[(0.0, " stable"), (1.0, " unstable")])),
    },
    Spec {
        prefix: "bifurcation_diagram",
        title: "Stroboscopic diagram at ω = 1.5, up and down a",
        x: "road amplitude a",
        y: "y at phase 0 [units of a]",
        log: (false, false),
        series: &[(2, 4, "sweep", true)],
        group: Some((1, &[(0.0, " up"), (1.0, " down")])),
    },
];

/// The spec's title, completed by what the file name says: the point and the model variant of
/// Figs 5-6, the side of a_c of Fig. 3, the amplitude of a frequency response.
fn title(spec: &Spec, name: &str) -> String {
    let mut t = spec.title.to_string();
    for (tag, text) in [("point1", ", point '1'"), ("point2", ", point '2'")] {
        if name.contains(tag) {
            t.push_str(text);
        }
    }
    // the model variant of a point's run (not the orbit comparison of Fig. 2b)
    if name.contains("point") && name.ends_with("_as_printed") {
        t.push_str(", Eq. 8 as printed");
    } else if name.contains("point") && name.ends_with("_derived") {
        t.push_str(", Eq. 8 derived");
    }
    // the two forcings of Fig. 3, either side of the critical amplitude
    if name.starts_with("fig3_") && name.ends_with("_below") {
        t.push_str(", a below a_c");
    } else if name.starts_with("fig3_") && name.ends_with("_above") {
        t.push_str(", a above a_c");
    }
    if let Some(tag) = name.strip_prefix("bifurcation_response_a") {
        t.push_str(&format!(" at a = {}", tag.replace('p', ".")));
    }
    t
}

/// Draws `csv` if a spec matches `name`; returns the SVG's path.
pub fn draw(
    dir: &Path,
    name: &str,
    values: &[Vec<f64>],
) -> Result<Option<std::path::PathBuf>, String> {
    let Some(spec) = SPECS.iter().find(|s| name.starts_with(s.prefix)) else {
        return Ok(None);
    };
    let mut series = Vec::new();
    for &(xc, yc, label, dots) in spec.series {
        let groups: Vec<(Option<f64>, String)> = match spec.group {
            None => vec![(None, label.to_string())],
            Some((_, list)) => list
                .iter()
                .map(|&(v, s)| (Some(v), format!("{label}{s}")))
                .collect(),
        };
        for (value, lab) in groups {
            let pts: Vec<(f64, f64)> = values
                .iter()
                .filter(|r| match (spec.group, value) {
                    (Some((gc, _)), Some(v)) => (r[gc] - v).abs() < 1e-9,
                    _ => true,
                })
                .map(|r| (r[xc], r[yc]))
                .collect();
            if !pts.is_empty() {
                series.push((lab, thin(pts, 4000), dots));
            }
        }
    }
    let series: Vec<Series> = series
        .iter()
        .map(|(l, p, d)| Series {
            label: l,
            points: p.clone(),
            dots: *d,
        })
        .collect();
    let path = dir.join(format!("{name}.svg"));
    plot(
        &path,
        &Axes {
            title: &title(spec, name),
            x: spec.x,
            y: spec.y,
            log_x: spec.log.0,
            log_y: spec.log.1,
        },
        &series,
    )?;
    Ok(Some(path))
}
