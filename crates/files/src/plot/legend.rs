//! Where the legend goes: a corner free of data, or outside the axes on the right.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::scale::fraction;
use super::{Axes, PlotError, Raster, SIZE, Series, TICK_PX, font, px};

/// Where the legend goes: a corner whose box (45 % of the width, a row per entry high) holds no
/// point of the data; outside the axes, on the right, when every corner holds some (the axes
/// keep the data's ranges).
pub(crate) fn legend_place(
    series: &[Series],
    raster: Option<&Raster>,
    x: (f64, f64),
    y: (f64, f64),
    axes: &Axes,
) -> Placement {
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
    let free = corners.iter().find(|&&(left, top)| count(left, top) == 0);
    match free {
        Some((false, true)) => Placement::Corner(SeriesLabelPosition::UpperRight),
        Some((true, true)) => Placement::Corner(SeriesLabelPosition::UpperLeft),
        Some((false, false)) => Placement::Corner(SeriesLabelPosition::LowerRight),
        Some((true, false)) => Placement::Corner(SeriesLabelPosition::LowerLeft),
        None => Placement::Outside,
    }
}

/// Where the legend goes ([`legend_place`]).
pub(crate) enum Placement {
    /// Inside the axes, in a corner free of data.
    Corner(SeriesLabelPosition),
    /// Outside the axes, on the right of the chart.
    Outside,
}

/// How an entry of the legend is marked.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Mark {
    /// A filled box: a class of the raster.
    Box,
    /// A line: a line series.
    Line,
    /// A dot: a point series.
    Dot,
}

/// One entry of a legend drawn outside the axes.
pub(crate) struct Entry<'a> {
    pub(crate) label: &'a str,
    pub(crate) colour: RGBColor,
    pub(crate) mark: Mark,
}

/// The legend's entries in drawing order: the raster's classes (those it shows), then the
/// labelled series in `colours` by their index.
pub(crate) fn entries<'a>(
    series: &'a [Series],
    raster: Option<&'a Raster>,
    colours: &[RGBColor],
    log: (bool, bool),
) -> Vec<Entry<'a>> {
    let mut out: Vec<Entry> = raster
        .into_iter()
        .flat_map(|r| {
            r.classes
                .iter()
                .enumerate()
                .filter(move |(class, _)| !r.rectangles(*class, log.0, log.1).is_empty())
                .map(|(_, &(label, colour))| Entry {
                    label,
                    colour,
                    mark: Mark::Box,
                })
        })
        .collect();
    for (k, s) in series.iter().enumerate() {
        if !s.label.is_empty() {
            let mark = if s.dots { Mark::Dot } else { Mark::Line };
            out.push(Entry {
                label: s.label,
                colour: colours[k % colours.len()],
                mark,
            });
        }
    }
    out
}

/// The width (shown pixels) a legend of `entries` takes outside the axes: its longest label at
/// the tick size, the marker and the margins.
pub(crate) fn outside_width(entries: &[Entry]) -> u32 {
    let longest = entries
        .iter()
        .map(|e| e.label.chars().count())
        .max()
        .unwrap_or(0);
    let text = (0.58 * TICK_PX * longest as f64).ceil() as u32;
    (text + 56).min(SIZE.0 * 2 / 5)
}

/// Draws `entries` down the top of `area` (the strip on the right of the axes).
pub(crate) fn draw_outside<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[Entry],
) -> Result<(), PlotError> {
    let e = |e: &dyn std::fmt::Display| PlotError::Draw(e.to_string());
    let style = TextStyle::from(("sans-serif", font(TICK_PX)).into_font())
        .pos(Pos::new(HPos::Left, VPos::Center));
    let row = px(28) as i32;
    for (k, entry) in entries.iter().enumerate() {
        let y = px(40) as i32 + k as i32 * row;
        let x = px(8) as i32;
        let colour = entry.colour;
        match entry.mark {
            Mark::Box => area.draw(&Rectangle::new(
                [(x, y - px(7) as i32), (x + px(18) as i32, y + px(7) as i32)],
                colour.filled(),
            )),
            Mark::Line => area.draw(&PathElement::new(
                vec![(x, y), (x + px(20) as i32, y)],
                colour.stroke_width(px(2)),
            )),
            Mark::Dot => area.draw(&Circle::new(
                (x + px(10) as i32, y),
                px(3) as i32,
                colour.filled(),
            )),
        }
        .map_err(|x| e(&x))?;
        area.draw(&Text::new(
            entry.label,
            (x + px(28) as i32, y),
            style.clone(),
        ))
        .map_err(|x| e(&x))?;
    }
    Ok(())
}
