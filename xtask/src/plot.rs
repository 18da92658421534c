//! SVG plots of the reproduced panels (plotters, SVG backend: no font files needed; text is
//! left to the viewer's sans-serif).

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

/// Writes the plot to `path` (an `.svg` file) atomically.
pub fn plot(path: &Path, axes: &Axes, series: &[Series]) -> Result<(), String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (720, 480)).into_drawing_area();
        let e = |e: &dyn std::fmt::Display| e.to_string();
        root.fill(&WHITE).map_err(|x| e(&x))?;
        let (x0, x1) = range(
            series.iter().flat_map(|s| s.points.iter().map(|p| p.0)),
            axes.log_x,
        );
        let (y0, y1) = range(
            series.iter().flat_map(|s| s.points.iter().map(|p| p.1)),
            axes.log_y,
        );
        let mut builder = ChartBuilder::on(&root);
        builder
            .caption(axes.title, ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(70);
        macro_rules! draw {
            ($chart:expr) => {{
                let mut chart = $chart.map_err(|x| e(&x))?;
                chart
                    .configure_mesh()
                    .x_desc(axes.x)
                    .y_desc(axes.y)
                    .draw()
                    .map_err(|x| e(&x))?;
                for (k, s) in series.iter().enumerate() {
                    let colour = COLOURS[k % COLOURS.len()];
                    let pts = s
                        .points
                        .iter()
                        .copied()
                        .filter(|p| (!axes.log_x || p.0 > 0.0) && (!axes.log_y || p.1 > 0.0));
                    let anno = if s.dots {
                        chart
                            .draw_series(pts.map(|p| Circle::new(p, 2, colour.filled())))
                            .map_err(|x| e(&x))?
                    } else {
                        chart
                            .draw_series(LineSeries::new(pts, colour.stroke_width(1)))
                            .map_err(|x| e(&x))?
                    };
                    anno.label(s.label)
                        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], colour));
                }
                chart
                    .configure_series_labels()
                    .background_style(WHITE.mix(0.8))
                    .border_style(BLACK)
                    .draw()
                    .map_err(|x| e(&x))?;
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
        x: "y",
        y: "V(y)",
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
        y: "v*",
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
        title: "Fig. 2b: orbit as printed vs derived (A3 = -16)",
        x: "y",
        y: "v",
        log: (false, false),
        series: &[(1, 2, "as printed", false), (3, 4, "derived", false)],
        group: None,
    },
    Spec {
        prefix: "fig3_manifolds",
        title: "Fig. 3: manifolds of the reduced equation (section t0 = 0)",
        x: "y",
        y: "v",
        log: (false, false),
        series: &[(2, 3, "", true)],
        group: Some((1, &[(1.0, "unstable"), (0.0, "stable")])),
    },
    Spec {
        prefix: "fig3_splitting",
        title: "Fig. 3: splitting distance on y = 0",
        x: "t0",
        y: "d",
        log: (false, false),
        series: &[
            (0, 1, "measured", true),
            (0, 2, "Melnikov, first order", false),
        ],
        group: None,
    },
    Spec {
        prefix: "fig4a_critical_curves",
        title: "Fig. 4a: critical amplitude",
        x: "omega",
        y: "a",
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
        prefix: "fig4b_zoom",
        title: "Fig. 4b: Eq. 18 as printed near omega = 1.5",
        x: "omega",
        y: "a",
        log: (false, false),
        series: &[(0, 1, "Eq. 18 as printed (A2 = 1)", false)],
        group: None,
    },
    Spec {
        prefix: "fig5_",
        title: "Fig. 5: sprung-mass displacement",
        x: "tau",
        y: "x1",
        log: (false, false),
        series: &[(0, 1, "x1", false)],
        group: None,
    },
    Spec {
        prefix: "fig6_",
        title: "Fig. 6: phase portrait of the sprung mass",
        x: "x1",
        y: "dx1/dtau",
        log: (false, false),
        series: &[(0, 1, "(x1, dx1/dtau)", false)],
        group: None,
    },
    Spec {
        prefix: "fig7_escape_series",
        title: "Fig. 7: transient of point '2' up to escape",
        x: "tau",
        y: "x1",
        log: (false, false),
        series: &[(0, 1, "x1", false)],
        group: None,
    },
    Spec {
        prefix: "fig8_neighbourhood",
        title: "Fig. 8: eps-neighbourhood on the embedded trajectory [y, x2]",
        x: "y",
        y: "x2",
        log: (false, false),
        series: &[(1, 2, "", true)],
        group: Some((
            4,
            &[(0.0, "trajectory"), (1.0, "within eps of the reference")],
        )),
    },
    Spec {
        prefix: "fig10_rr_vs_eps",
        title: "Fig. 10: recurrence rate versus eps",
        x: "eps",
        y: "RR",
        log: (true, true),
        series: &[(0, 1, "point '1'", false), (0, 2, "point '2'", false)],
        group: None,
    },
    Spec {
        prefix: "escape_survival",
        title: "Escape of point '2': survival function",
        x: "t",
        y: "P(T > t)",
        log: (false, true),
        series: &[(0, 1, "P(T > t)", false)],
        group: None,
    },
    Spec {
        prefix: "integrity",
        title: "Basin erosion at omega = 1.5",
        x: "a",
        y: "integrity",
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
        x: "window start tau",
        y: "measure",
        log: (false, false),
        series: &[
            (0, 1, "RR", false),
            (0, 2, "DET", false),
            (0, 3, "LAM", false),
        ],
        group: None,
    },
    Spec {
        prefix: "chaos_map",
        title: "Classes from rest, printed Eq. 8",
        x: "omega",
        y: "a",
        log: (false, true),
        series: &[(0, 1, "", true)],
        group: Some((
            3,
            &[
                (0.0, "periodic"),
                (1.0, "quasi-periodic"),
                (2.0, "chaotic"),
                (3.0, "escaped"),
                (4.0, "undecided"),
            ],
        )),
    },
    Spec {
        prefix: "helmholtz_map",
        title: "Helmholtz-Thompson oscillator: classes from rest (beta = 0.1)",
        x: "omega",
        y: "F",
        log: (false, true),
        series: &[(0, 1, "", true)],
        group: Some((
            3,
            &[
                (0.0, "periodic"),
                (1.0, "quasi-periodic"),
                (2.0, "chaotic"),
                (3.0, "escaped"),
                (4.0, "undecided"),
            ],
        )),
    },
    Spec {
        prefix: "helmholtz_boundary",
        title: "Helmholtz-Thompson: escape from rest and the Melnikov curve",
        x: "omega",
        y: "F",
        log: (false, true),
        series: &[
            (0, 1, "smallest escaping F (simulated)", true),
            (0, 3, "Melnikov F_c", false),
        ],
        group: None,
    },
    Spec {
        prefix: "chaos_boundary",
        title: "Simulated chaos/escape boundary and the Melnikov curves",
        x: "omega",
        y: "a",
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
        y: "max |y| on the orbit [a units]",
        log: (false, false),
        series: &[(0, 2, "orbit,", true)],
        group: Some((5, &[(0.0, " stable"), (1.0, " unstable")])),
    },
    Spec {
        prefix: "bifurcation_response",
        title: "Frequency response of the quarter car (a in the file name)",
        x: "forcing frequency ω",
        y: "max |y| on the orbit [a units]",
        log: (false, false),
        series: &[(0, 2, "orbit,", true)],
        group: Some((5, &[(0.0, " stable"), (1.0, " unstable")])),
    },
    Spec {
        prefix: "bifurcation_diagram",
        title: "Stroboscopic diagram at ω = 1.5, up and down a",
        x: "road amplitude a",
        y: "y at phase 0 [a units]",
        log: (false, false),
        series: &[(2, 4, "sweep", true)],
        group: Some((1, &[(0.0, " up"), (1.0, " down")])),
    },
];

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
            title: spec.title,
            x: spec.x,
            y: spec.y,
            log_x: spec.log.0,
            log_y: spec.log.1,
        },
        &series,
    )?;
    Ok(Some(path))
}
