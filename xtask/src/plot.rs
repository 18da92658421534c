//! The reproduction's plots: one spec per kind of table (which columns, how grouped, the axes
//! with Greek and units), drawn by `roadchaos_files::plot` beside the CSV file.

use std::path::Path;

pub use roadchaos_files::plot::{Axes, Series, thin};

use crate::error::{Error, Result};
use crate::output::write_atomic;

/// Writes the plot to `path` (an `.svg` file) atomically ([`roadchaos_files::plot::svg`]).
pub fn plot(path: &Path, axes: &Axes, series: &[Series]) -> Result<()> {
    let svg = roadchaos_files::plot::svg(axes, series)?;
    write_atomic(path, svg.as_bytes()).map_err(Error::from)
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
        prefix: "fig10_measures_vs_eps",
        title: "Table 1's DET and LAM against the threshold ε",
        x: "threshold ε [units of a]",
        y: "fraction [1]",
        log: (true, false),
        series: &[
            (0, 2, "DET, point '1'", false),
            (0, 6, "DET, point '2'", false),
            (0, 3, "LAM, point '1'", false),
            (0, 7, "LAM, point '2'", false),
        ],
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
            (0, 5, "DET 5 % band", false),
            (0, 6, "DET 95 % band", false),
            (0, 7, "LAM 5 % band", false),
            (0, 8, "LAM 95 % band", false),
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
pub fn draw(dir: &Path, name: &str, values: &[Vec<f64>]) -> Result<Option<std::path::PathBuf>> {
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
