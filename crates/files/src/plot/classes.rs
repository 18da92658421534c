//! The rasters of the experiments of `roadchaos-escape`: a sweep's classes over (ω, a), a safe
//! basin over the initial states.

use roadchaos_escape::{Basin, SweepPoint};

use super::{PlotError, RGBColor, Raster};

/// The sweep's classes and their colours, in the order of `Class::code`.
pub const SWEEP_CLASSES: [(&str, RGBColor); 5] = [
    ("periodic", RGBColor(166, 206, 227)),
    ("quasi-periodic", RGBColor(178, 223, 138)),
    ("chaotic", RGBColor(227, 26, 28)),
    ("escaped", RGBColor(90, 90, 90)),
    ("undecided", RGBColor(253, 191, 111)),
];

/// A basin's initial states by when they escape, counted in forcing periods `T = 2π/ω`, and
/// their colours: those that stay to the horizon, then the escapes after ever fewer periods in
/// ever darker oranges. The bands are `[100 T, ∞)`, `[10 T, 100 T)`, `[T, 10 T)`, `[0, T)`.
pub const BASIN_KINDS: [(&str, RGBColor); 5] = [
    ("stays to the horizon", RGBColor(166, 206, 227)),
    (
        "escapes after ≥ 100 forcing periods",
        RGBColor(253, 190, 133),
    ),
    ("escapes in 10-100 periods", RGBColor(253, 141, 60)),
    ("escapes in 1-10 periods", RGBColor(230, 85, 13)),
    ("escapes within 1 period", RGBColor(140, 45, 4)),
];

/// Bands of an escape probability and their colours, from never (light) to always (dark).
pub const ESCAPE_PROBABILITY_BANDS: [(&str, RGBColor); 6] = [
    ("never escapes", RGBColor(166, 206, 227)),
    ("escape probability below 0.25", RGBColor(254, 229, 217)),
    ("0.25 to 0.5", RGBColor(252, 174, 145)),
    ("0.5 to 0.75", RGBColor(251, 106, 74)),
    ("0.75 and above", RGBColor(203, 24, 29)),
    ("always escapes", RGBColor(103, 0, 13)),
];

/// The [`ESCAPE_PROBABILITY_BANDS`] index of `escaped` of `of`.
pub fn escape_probability_band(escaped: u64, of: u64) -> usize {
    if escaped == 0 {
        return 0;
    }
    if escaped >= of {
        return 5;
    }
    let p = escaped as f64 / of as f64;
    if p < 0.25 {
        1
    } else if p < 0.5 {
        2
    } else if p < 0.75 {
        3
    } else {
        4
    }
}

/// An escape map as a raster (x = speed, y = the road's reference PSD) from cells
/// `(reference PSD, speed, escaped, drives)` given PSD-major, as `escape_map_table` writes them;
/// an error if they are not a full grid.
pub fn escape_probability_raster(
    cells: &[(f64, f64, u64, u64)],
) -> Result<Raster<'static>, PlotError> {
    // the raster is x-major: regroup the PSD-major cells speed by speed
    let psds = unique(cells.iter().map(|c| c.0));
    let speeds = unique(cells.iter().map(|c| c.1));
    if psds.len() * speeds.len() != cells.len() {
        return Err(PlotError::NotAGrid {
            points: cells.len(),
            xs: speeds.len(),
            ys: psds.len(),
        });
    }
    let mut points = Vec::with_capacity(cells.len());
    for j in 0..speeds.len() {
        for i in 0..psds.len() {
            let c = cells[i * speeds.len() + j];
            points.push((c.1, c.0, escape_probability_band(c.2, c.3)));
        }
    }
    grid_raster(&points, &ESCAPE_PROBABILITY_BANDS)
}

/// The ISO 8608 classes as y marks of an escape map over G_d(n₀) ([`svg_marked`](super::svg_marked)):
/// "class A" … "class H" at each class's G_d(n₀), m³.
pub fn road_class_marks() -> Vec<(f64, String)> {
    roadchaos_model::RoadClass::ALL
        .iter()
        .map(|c| (c.reference_psd(), format!("class {}", c.label())))
        .collect()
}

/// The [`BASIN_KINDS`] index of an escape time `t` (`None`: stayed) at forcing frequency
/// `omega`.
pub fn basin_kind(t: Option<f64>, omega: f64) -> usize {
    let Some(t) = t else { return 0 };
    let periods = t * omega / std::f64::consts::TAU;
    if periods >= 100.0 {
        1
    } else if periods >= 10.0 {
        2
    } else if periods >= 1.0 {
        3
    } else {
        4
    }
}

/// The grid's values, in order of first appearance.
fn unique(values: impl Iterator<Item = f64>) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::new();
    for v in values {
        if !out.iter().any(|u| u.to_bits() == v.to_bits()) {
            out.push(v);
        }
    }
    out
}

/// A raster from grid points `(x, y, class)` given x-major (every y of the first x, then the
/// next x), drawn with `classes`; an error if they are not a full grid in that order.
fn grid_raster(
    points: &[(f64, f64, usize)],
    classes: &'static [(&'static str, RGBColor)],
) -> Result<Raster<'static>, PlotError> {
    let xs = unique(points.iter().map(|p| p.0));
    let ys = unique(points.iter().map(|p| p.1));
    let grid = xs.len() * ys.len() == points.len()
        && points.iter().enumerate().all(|(k, p)| {
            p.0.to_bits() == xs[k / ys.len()].to_bits()
                && p.1.to_bits() == ys[k % ys.len()].to_bits()
        });
    if !grid {
        return Err(PlotError::NotAGrid {
            points: points.len(),
            xs: xs.len(),
            ys: ys.len(),
        });
    }
    Ok(Raster {
        xs,
        ys,
        class: points.iter().map(|p| Some(p.2)).collect(),
        classes,
    })
}

/// The classes of a sweep over (ω, a) — points ω-major, as `escape::sweep` returns them — as a
/// raster (x = ω, y = a); an error if the points are not a full grid.
pub fn class_raster(points: &[SweepPoint]) -> Result<Raster<'static>, PlotError> {
    let cells: Vec<(f64, f64, usize)> = points
        .iter()
        .map(|p| (p.omega, p.a, usize::from(p.outcome.class().code())))
        .collect();
    grid_raster(&cells, &SWEEP_CLASSES)
}

/// The same raster from a sweep table's rows as `sweep_table` writes them and `sweep-merge`
/// joins them: `(ω, a, class label)`, ω-major; an error names a label that is no class.
pub fn class_raster_of_rows(rows: &[(f64, f64, &str)]) -> Result<Raster<'static>, PlotError> {
    let cells = rows
        .iter()
        .map(|&(w, a, label)| {
            SWEEP_CLASSES
                .iter()
                .position(|(name, _)| *name == label)
                .map(|c| (w, a, c))
                .ok_or_else(|| PlotError::UnknownClass(label.to_string()))
        })
        .collect::<Result<Vec<_>, _>>()?;
    grid_raster(&cells, &SWEEP_CLASSES)
}

/// A safe basin at forcing frequency `omega` over the initial (well coordinate, rate): the
/// states that stay to the horizon, and those that escape banded by how many forcing periods
/// they take ([`BASIN_KINDS`]): the basin and its escape times in one map.
pub fn basin_raster<const N: usize>(basin: &Basin<N>, omega: f64) -> Raster<'static> {
    Raster {
        xs: basin.q0.clone(),
        ys: basin.p0.clone(),
        class: basin
            .escape
            .iter()
            .map(|&t| Some(basin_kind(t, omega)))
            .collect(),
        classes: &BASIN_KINDS,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use roadchaos_escape::Class;

    #[test]
    fn escape_times_fall_in_their_bands() {
        let omega = 2.0;
        let t = std::f64::consts::TAU / omega;
        assert_eq!(basin_kind(None, omega), 0);
        for (periods, kind) in [
            (1e4, 1),
            (100.0, 1),
            (99.9, 2),
            (10.0, 2),
            (9.99, 3),
            (1.0, 3),
            (0.999, 4),
            (0.0, 4),
        ] {
            assert_eq!(basin_kind(Some(periods * t), omega), kind, "{periods} T");
        }
    }

    #[test]
    fn class_colours_follow_the_codes_and_labels() {
        for c in Class::ALL {
            assert_eq!(SWEEP_CLASSES[usize::from(c.code())].0, c.label());
        }
    }

    #[test]
    fn rows_make_the_same_raster_and_refuse_what_is_no_grid() {
        let rows = [
            (1.0, 0.1, "periodic"),
            (1.0, 0.2, "escaped"),
            (2.0, 0.1, "chaotic"),
            (2.0, 0.2, "quasi-periodic"),
        ];
        let r = class_raster_of_rows(&rows).unwrap();
        assert_eq!(
            (r.xs.clone(), r.ys.clone()),
            (vec![1.0, 2.0], vec![0.1, 0.2])
        );
        assert_eq!(r.class, vec![Some(0), Some(3), Some(2), Some(1)]);
        assert_eq!(
            class_raster_of_rows(&rows[..3]).err(),
            Some(PlotError::NotAGrid {
                points: 3,
                xs: 2,
                ys: 2
            })
        );
        // y-major order is not the table's order
        let swapped = [rows[0], rows[2], rows[1], rows[3]];
        assert!(matches!(
            class_raster_of_rows(&swapped),
            Err(PlotError::NotAGrid { .. })
        ));
        let bad = [(1.0, 0.1, "strange")];
        assert_eq!(
            class_raster_of_rows(&bad).err(),
            Some(PlotError::UnknownClass("strange".into()))
        );
    }
}
