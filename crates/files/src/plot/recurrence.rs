//! Recurrence plots with axes: the density-reduced image of [`crate::recurrence_png`] inside a
//! plotters chart (title, the two sample axes with their ticks), as one SVG.

use base64::prelude::{BASE64_STANDARD, Engine as _};
use plotters::prelude::*;
use roadchaos_rqa::RecurrenceMatrix;

use super::scale::tick;
use super::{Axes, LABEL_PX, PlotError, TICK_PX, TITLE_PX, font, px};

/// The size a recurrence plot is shown at (px): square, as the matrix is.
pub const RECURRENCE_SIZE: (u32, u32) = (760, 760);

/// The recurrence plot of `m` as SVG: the image at most `pixels` a side (a pixel covering
/// several cells as dark as the fraction of them that recur, as [`crate::recurrence_png`]),
/// stretched over the chart's plotting area, with `axes`' title and labels (x: the column
/// index j, y: the row index i, row 0 at the bottom; the log flags are ignored).
///
/// ```
/// use roadchaos_files::plot::{Axes, recurrence_svg};
/// use roadchaos_rqa::{Norm, Points, Profile, Settings, recurrence_matrix};
/// let x: Vec<f64> = (0..200).map(|i| (0.2 * i as f64).sin()).collect();
/// let p = Points::delay_embedding(&x, 2, 5).unwrap();
/// let (m, _) = recurrence_matrix(&p, &Settings::new(Norm::Euclidean, 0.1, Profile::Paper)).unwrap();
/// let axes = Axes { title: "A sine (ε = 0.1)", x: "sample j", y: "sample i", log_x: false, log_y: false };
/// let svg = recurrence_svg(&m, 400, &axes).unwrap();
/// assert!(svg.contains("<image") && svg.contains("A sine (ε = 0.1)"));
/// ```
pub fn recurrence_svg(
    m: &RecurrenceMatrix,
    pixels: usize,
    axes: &Axes,
) -> Result<String, PlotError> {
    let png = crate::recurrence_png(m, pixels).map_err(PlotError::Draw)?;
    let e = |e: &dyn std::fmt::Display| PlotError::Draw(e.to_string());
    let (w, h) = (px(RECURRENCE_SIZE.0), px(RECURRENCE_SIZE.1));
    let mut svg = String::new();
    let area;
    {
        let root = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(|x| e(&x))?;
        let (cols, rows) = (m.cols() as f64, m.rows() as f64);
        let mut chart = ChartBuilder::on(&root)
            .caption(axes.title, ("sans-serif", font(TITLE_PX)))
            .margin(px(16))
            // room for the last tick label, centred on the right edge, and under the title
            .margin_right(px(40))
            .margin_top(px(24))
            .x_label_area_size(px(64))
            .y_label_area_size(px(96))
            .build_cartesian_2d(0.0..cols, 0.0..rows)
            .map_err(|x| e(&x))?;
        let formatter = |v: &f64| tick(*v);
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(axes.x)
            .y_desc(axes.y)
            .axis_desc_style(("sans-serif", font(LABEL_PX)))
            .label_style(("sans-serif", font(TICK_PX)))
            .x_label_formatter(&formatter)
            .y_label_formatter(&formatter)
            .x_labels(6)
            .y_labels(6)
            .draw()
            .map_err(|x| e(&x))?;
        area = chart.plotting_area().get_pixel_range();
        root.present().map_err(|x| e(&x))?;
    }
    // the image over the plotting area, its pixels kept square-edged
    let image = format!(
        "<image x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" preserveAspectRatio=\"none\" style=\"image-rendering:pixelated\" href=\"data:image/png;base64,{}\"/>\n",
        area.0.start,
        area.1.start,
        area.0.end - area.0.start,
        area.1.end - area.1.start,
        BASE64_STANDARD.encode(png)
    );
    let end = svg
        .rfind("</svg>")
        .ok_or(PlotError::Draw("no </svg>".into()))?;
    svg.insert_str(end, &image);
    let fine = format!("width=\"{w}\" height=\"{h}\" viewBox");
    let shown = format!(
        "width=\"{}\" height=\"{}\" viewBox",
        RECURRENCE_SIZE.0, RECURRENCE_SIZE.1
    );
    Ok(svg.replacen(&fine, &shown, 1))
}
