//! The basins of every attractor as one map: a light colour per attractor's basin, escape in
//! dark grey, each attractor's strobe points drawn on it as dots in its basin's hue.

use roadchaos_escape::{AttractorBasin, AttractorKind, CHAOTIC_LYAPUNOV, Label};

use super::{Axes, PlotError, RGBColor, Raster, Series, svg_layers};

/// The basins' shades: the light versions of the chart's series colours in their order, so that
/// attractor `k`'s points (series `k`) sit in the hue of its basin; past eight they repeat.
const SHADES: [RGBColor; 8] = [
    RGBColor(166, 206, 227),
    RGBColor(251, 154, 153),
    RGBColor(178, 223, 138),
    RGBColor(202, 178, 214),
    RGBColor(253, 191, 111),
    RGBColor(217, 217, 217),
    RGBColor(222, 196, 180),
    RGBColor(240, 240, 240),
];

/// The escaping states' colour.
const ESCAPED: RGBColor = RGBColor(99, 99, 99);

/// The legend labels and colours of the attractors' basins (`basin of A0 (period 1)`, `… (chaotic)`,
/// `… (invariant curve)` by λ₁), then
/// `escaped` where any cell escapes.
pub fn attractor_classes<const N: usize>(b: &AttractorBasin<N>) -> Vec<(String, RGBColor)> {
    let mut classes: Vec<(String, RGBColor)> = b
        .attractors
        .iter()
        .enumerate()
        .map(|(k, at)| {
            let chaotic = at.lyapunov.is_some_and(|l| l >= CHAOTIC_LYAPUNOV);
            let kind = match (at.kind, chaotic) {
                (AttractorKind::Periodic(n), _) => format!("period {n}"),
                (AttractorKind::Aperiodic, true) => "chaotic".to_owned(),
                (AttractorKind::Aperiodic, false) => "invariant curve".to_owned(),
            };
            (format!("basin of A{k} ({kind})"), SHADES[k % SHADES.len()])
        })
        .collect();
    classes.push(("escaped".to_owned(), ESCAPED));
    classes
}

/// The label grid as a raster of `classes` (from [`attractor_classes`]).
pub fn attractor_raster<'a, const N: usize>(
    b: &AttractorBasin<N>,
    classes: &'a [(&'a str, RGBColor)],
) -> Raster<'a> {
    let escaped = b.attractors.len();
    Raster {
        xs: b.q0.clone(),
        ys: b.p0.clone(),
        class: b
            .labels
            .iter()
            .map(|l| match l {
                Label::Attractor(k) => Some(*k as usize),
                Label::Escaped(_) => Some(escaped),
            })
            .collect(),
        classes,
    }
}

/// Each attractor's strobe points in the grid's plane (its first two components), as dots
/// labelled `names[k]`.
pub fn attractor_points<'a, const N: usize>(
    b: &AttractorBasin<N>,
    names: &'a [String],
) -> Vec<Series<'a>> {
    b.attractors
        .iter()
        .zip(names)
        .map(|(at, name)| Series {
            label: name,
            points: at.points.iter().map(|p| (p[0], p[1])).collect(),
            dots: true,
        })
        .collect()
}

/// The whole map as SVG: every basin in its shade, escape in grey, the attractors' strobe
/// points on it ("strobe points of A0", …), on `axes`.
pub fn attractor_map_svg<const N: usize>(
    axes: &Axes,
    b: &AttractorBasin<N>,
) -> Result<String, PlotError> {
    let classes = attractor_classes(b);
    let borrowed: Vec<(&str, RGBColor)> = classes.iter().map(|(l, c)| (l.as_str(), *c)).collect();
    let names: Vec<String> = (0..b.attractors.len())
        .map(|k| format!("strobe points of A{k}"))
        .collect();
    svg_layers(
        axes,
        Some(&attractor_raster(b, &borrowed)),
        &attractor_points(b, &names),
    )
}
