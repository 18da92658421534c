//! The one drawing routine: axes, an optional raster of classes, line and point series, the
//! legend; the SVG scaled to its shown size.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::legend::{Placement, draw_outside, entries, legend_place, outside_width};
use super::scale::{range, tick};
use super::{Axes, LABEL_PX, PlotError, Raster, SIZE, Series, TICK_PX, TITLE_PX, font, px};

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

/// The plot as SVG text: shown at [`SIZE`], text at least [`TICK_PX`] high, the legend where it
/// covers no data, point series with their marker in the legend.
///
/// ```
/// use roadchaos_files::plot::{Axes, Series, svg};
/// let axes = Axes { title: "A parabola", x: "x [m]", y: "y [m²]", log_x: false, log_y: false };
/// let parabola = Series { label: "y = x²", points: (0..50).map(|i| (i as f64, (i * i) as f64)).collect(), dots: false };
/// let text = svg(&axes, &[parabola]).unwrap();
/// assert!(text.starts_with("<svg") && text.contains("A parabola") && text.contains("y = x²"));
/// ```
pub fn svg(axes: &Axes, series: &[Series]) -> Result<String, PlotError> {
    svg_layers(axes, None, series)
}

/// The axes' ranges: a raster's edge to edge, else the series' points' (with a margin).
fn data_span(axes: &Axes, raster: Option<&Raster>, series: &[Series]) -> ((f64, f64), (f64, f64)) {
    match raster {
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
    }
}

/// [`svg`] over a filled raster of classes (one cell per grid point, a legend entry per class).
pub fn svg_layers(
    axes: &Axes,
    raster: Option<&Raster>,
    series: &[Series],
) -> Result<String, PlotError> {
    svg_marked(axes, raster, series, &[])
}

/// [`svg_layers`] with labels right of the axes at given heights `(y, label)`: names for
/// values of the y axis (the ISO 8608 road classes beside G_d(n₀)); those outside the axis'
/// range are left out.
pub fn svg_marked(
    axes: &Axes,
    raster: Option<&Raster>,
    series: &[Series],
    y_marks: &[(f64, &str)],
) -> Result<String, PlotError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (px(SIZE.0), px(SIZE.1))).into_drawing_area();
        let e = |e: &dyn std::fmt::Display| PlotError::Draw(e.to_string());
        root.fill(&WHITE).map_err(|x| e(&x))?;
        let ((x0, x1), (y0, y1)) = data_span(axes, raster, series);
        let legend = entries(series, raster, &COLOURS, (axes.log_x, axes.log_y));
        let placement = legend_place(series, raster, (x0, x1), (y0, y1), axes);
        // a legend that would cover data gets a strip of its own on the right of the axes
        let strip = match placement {
            Placement::Outside if !legend.is_empty() => outside_width(&legend),
            _ => 0,
        };
        let title = ("sans-serif", font(TITLE_PX));
        // with a strip the title spans the canvas, above the axes and the strip
        let below = if strip > 0 {
            root.margin(px(16), 0, 0, 0)
                .titled(axes.title, title)
                .map_err(|x| e(&x))?
        } else {
            root.clone()
        };
        let (plot_area, legend_area) = below.split_horizontally(px(SIZE.0 - strip));
        let mut builder = ChartBuilder::on(&plot_area);
        if strip == 0 {
            builder.caption(axes.title, title);
        }
        builder
            .margin(px(16))
            .margin_right(px(if y_marks.is_empty() { 16 } else { MARKS_PX }))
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
                    draw_raster(&mut chart, r, axes)?;
                }
                draw_lines(&mut chart, series, axes)?;
                draw_marks(&root, &chart, y_marks, (x1, y0, y1))?;
                if let (Placement::Corner(position), false) = (&placement, legend.is_empty()) {
                    chart
                        .configure_series_labels()
                        .position(position.clone())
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
        if strip > 0 {
            draw_outside(&legend_area, &legend)?;
        }
        root.present().map_err(|x| e(&x))?;
    }
    Ok(shown(&svg, raster.is_some()))
}

/// Width of the margin right of the axes that holds the y marks (px).
const MARKS_PX: u32 = 88;

/// The line and point series, each with its legend entry.
fn draw_lines<DB, X, Y>(
    chart: &mut ChartContext<'_, DB, Cartesian2d<X, Y>>,
    series: &[Series],
    axes: &Axes,
) -> Result<(), PlotError>
where
    DB: DrawingBackend,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let e = |x: &dyn std::fmt::Display| PlotError::Draw(x.to_string());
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
    Ok(())
}

/// The labels `marks` right of the axes, each at its value's height (`span`: the axes' right
/// end and y range).
fn draw_marks<DB, X, Y>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    chart: &ChartContext<'_, DB, Cartesian2d<X, Y>>,
    marks: &[(f64, &str)],
    (x1, y0, y1): (f64, f64, f64),
) -> Result<(), PlotError>
where
    DB: DrawingBackend,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let style = ("sans-serif", font(TICK_PX))
        .into_font()
        .color(&BLACK)
        .pos(Pos::new(HPos::Left, VPos::Center));
    for &(y, label) in marks
        .iter()
        .filter(|m| m.0 >= y0.min(y1) && m.0 <= y0.max(y1))
    {
        let (x, y) = chart.backend_coord(&(x1, y));
        root.draw(&Text::new(label, (x + px(8) as i32, y), style.clone()))
            .map_err(|x| PlotError::Draw(x.to_string()))?;
    }
    Ok(())
}

/// The classes of `r` as filled cells, each with its legend entry.
fn draw_raster<DB, X, Y>(
    chart: &mut ChartContext<'_, DB, Cartesian2d<X, Y>>,
    r: &Raster,
    axes: &Axes,
) -> Result<(), PlotError>
where
    DB: DrawingBackend,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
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
            .map_err(|x| PlotError::Draw(x.to_string()))?
            .label(label)
            .legend(move |(x, y)| {
                Rectangle::new(
                    [(x, y - px(7) as i32), (x + px(18) as i32, y + px(7) as i32)],
                    colour.filled(),
                )
            });
    }
    Ok(())
}

/// The SVG as shown: at [`SIZE`], the drawing's coordinates kept [`FINE`](super::FINE) times
/// finer through the viewBox; a raster's cells, which share their edges, drawn with crisp
/// edges so that no anti-aliased seam shows between rows.
fn shown(svg: &str, raster: bool) -> String {
    let fine = format!("width=\"{}\" height=\"{}\" viewBox", px(SIZE.0), px(SIZE.1));
    let shown = format!("width=\"{}\" height=\"{}\" viewBox", SIZE.0, SIZE.1);
    let svg = svg.replacen(&fine, &shown, 1);
    match svg.find('>') {
        Some(end) if raster => format!(
            "{}<style>rect {{ shape-rendering: crispEdges; }}</style>{}",
            &svg[..=end],
            &svg[end + 1..]
        ),
        _ => svg,
    }
}
