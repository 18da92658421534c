//! Maps over a grid as filled cells: edges halfway between grid values (geometrically on a log
//! axis), neighbours of one class merged into one rectangle.

use plotters::style::RGBColor;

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
    pub(crate) fn edges(v: &[f64], log: bool) -> Vec<f64> {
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
    pub(crate) fn span(&self, x: bool, log: bool) -> (f64, f64) {
        let e = Self::edges(if x { &self.xs } else { &self.ys }, log);
        (e[0], e[e.len() - 1])
    }

    pub(crate) fn centres(&self) -> Vec<(f64, f64)> {
        self.xs
            .iter()
            .flat_map(|&x| self.ys.iter().map(move |&y| (x, y)))
            .collect()
    }

    /// The cells of one class, neighbours along x merged into one rectangle.
    pub(crate) fn rectangles(
        &self,
        class: usize,
        log_x: bool,
        log_y: bool,
    ) -> Vec<[(f64, f64); 2]> {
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
