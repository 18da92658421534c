//! What `verify` checks in a plot beyond its being XML: it is drawn for a slide — every text at
//! least 16 px high at the size it is shown at, and inside the canvas (its extent estimated
//! from its length, a conservative 0.6 em per character of a sans-serif) — and it draws data
//! (a curve of more than two points, a marker or a filled cell).

use crate::error::{Error, Result};

/// The smallest text, in px at the shown size.
const MIN_TEXT_PX: f64 = 16.0;
/// A sans-serif character's width, in em (generous: DejaVu Sans averages about 0.55).
const EM_PER_CHAR: f64 = 0.6;

fn number(node: roxmltree::Node, name: &str, rel: &str) -> Result<f64> {
    let v = node.attribute(name).ok_or(format!(
        "{rel}: <{}> without {name}",
        node.tag_name().name()
    ))?;
    v.trim_end_matches("px")
        .parse()
        .map_err(|_| format!("{rel}: {name} = {v:?} is not a number"))
        .map_err(Error::from)
}

/// Checks one parsed SVG (see the module's documentation).
pub fn check(rel: &str, doc: &roxmltree::Document) -> Result<()> {
    let root = doc.root_element();
    let shown = number(root, "width", rel)?;
    let view: Vec<f64> = root
        .attribute("viewBox")
        .ok_or(format!("{rel}: no viewBox"))?
        .split_whitespace()
        .map(|v| v.parse().map_err(|_| format!("{rel}: bad viewBox")))
        .collect::<Result<_, _>>()?;
    let [_, _, width, height] = view[..] else {
        return Err(format!("{rel}: the viewBox needs four numbers").into());
    };
    let scale = shown / width;
    let mut data = 0;
    for node in root.descendants().filter(|n| n.is_element()) {
        match node.tag_name().name() {
            // a curve (axes and ticks are two-point lines), a marker, a raster cell
            "polyline"
                if node
                    .attribute("points")
                    .is_some_and(|p| p.split_whitespace().count() > 2) =>
            {
                data += 1
            }
            // a marker, or the image of a recurrence plot
            "circle" | "image" => data += 1,
            "rect"
                if node
                    .attribute("fill")
                    .is_some_and(|f| f != "#FFFFFF" && f != "none") =>
            {
                data += 1
            }
            "text" => {
                let size = number(node, "font-size", rel)?;
                let words: String = node.text().unwrap_or_default().trim().to_owned();
                if size * scale < MIN_TEXT_PX - 1e-6 {
                    return Err(format!(
                        "{rel}: the text {words:?} is {:.1} px high as shown (at least {MIN_TEXT_PX})",
                        size * scale
                    ).into());
                }
                let (x, y) = (number(node, "x", rel)?, number(node, "y", rel)?);
                let long = EM_PER_CHAR * size * words.chars().count() as f64;
                let (before, after) = match node.attribute("text-anchor") {
                    Some("middle") => (long / 2.0, long / 2.0),
                    Some("end") => (long, 0.0),
                    _ => (0.0, long),
                };
                let transform = node.attribute("transform").unwrap_or_default();
                // a quarter turn: rotate(270) turns "down" to the right, rotate(90) to the left
                let rotated = if transform.contains("rotate(270") {
                    Some(1.0)
                } else if transform.contains("rotate(90") {
                    Some(-1.0)
                } else {
                    None
                };
                // the text runs along x, or along y when rotated a quarter turn
                // across the run: where plotters' `dy` puts the text around its y (hanging,
                // centred, or above), or around its baseline
                let across = match node.attribute("dy") {
                    Some("0.76em") => (0.0, size),
                    Some("0.5ex") => (-size / 2.0, size / 2.0),
                    Some("-0.5ex") => (-size, 0.0),
                    _ => (-size, 0.25 * size),
                };
                let (xs, ys) = match rotated {
                    Some(side) => {
                        let (a, b) = (x + side * across.0, x + side * across.1);
                        (
                            (a.min(b), a.max(b)),
                            (y - after.max(before), y + after.max(before)),
                        )
                    }
                    None => ((x - before, x + after), (y + across.0, y + across.1)),
                };
                let tolerance = 1.0 / scale;
                if xs.0 < -tolerance
                    || xs.1 > width + tolerance
                    || ys.0 < -tolerance
                    || ys.1 > height + tolerance
                {
                    return Err(format!(
                        "{rel}: the text {words:?} does not fit in the canvas (it spans x {:.0}..{:.0}, y {:.0}..{:.0} of {width} x {height})",
                        xs.0, xs.1, ys.0, ys.1
                    ).into());
                }
            }
            _ => {}
        }
    }
    if data == 0 {
        return Err(format!("{rel}: draws no curve and no point").into());
    }
    Ok(())
}
