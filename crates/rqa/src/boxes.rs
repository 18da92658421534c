//! Box-assisted neighbour search (Grassberger 1990; Schreiber 1995, TISEAN's method): the
//! points sorted into square boxes of the plane of their first two coordinates (the first only,
//! for one), so that the neighbours within ε of a point, or its nearest one, are looked for in
//! the boxes around it instead of among all points.
//!
//! Every norm of the crate is at least the largest coordinate difference, so a point in a box
//! `r` rings away (Chebyshev distance of the boxes) is at least `(r − 1) × side` away in any
//! norm: the nearest-neighbour search stops once its best distance is below that.

use crate::Points;

/// At most this many boxes along an axis (`2²⁰` boxes in all, 4 MB of offsets).
const MAX_SIDE: usize = 1024;

/// The first `len` points of a [`Points`] sorted into boxes.
pub(crate) struct Boxes {
    /// Boxes along each axis.
    grid: [usize; 2],
    /// The lower corner of box (0, 0).
    origin: [f64; 2],
    /// The side of a box.
    side: f64,
    /// `start[b] .. start[b + 1]`: the entries of `order` in box `b` (row-major).
    start: Vec<usize>,
    /// Point indices, by box, ascending within a box.
    order: Vec<usize>,
}

impl Boxes {
    /// The first `len` points of `x` in boxes of side at least `side` (larger where more than
    /// [`MAX_SIDE`] boxes per axis would be needed), or without `side` of about 4 points each
    /// if the points filled the plane.
    pub(crate) fn new(x: &Points, len: usize, side: Option<f64>) -> Self {
        let axes = x.dims().min(2);
        let mut origin = [0.0; 2];
        let mut span = [0.0f64; 2];
        for a in 0..axes {
            let c = &x.coord(a)[..len];
            let (lo, hi) = c
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| {
                    (l.min(v), h.max(v))
                });
            origin[a] = lo;
            span[a] = hi - lo;
        }
        let widest = span[0].max(span[1]);
        let per_axis = ((len as f64 / 4.0).powf(1.0 / axes as f64)).max(1.0);
        let side = side
            .unwrap_or(widest / per_axis)
            .max(widest / MAX_SIDE as f64)
            .max(f64::MIN_POSITIVE);
        let mut grid = [1usize; 2];
        for a in 0..axes {
            grid[a] = ((span[a] / side) as usize + 1).min(MAX_SIDE);
        }
        let mut boxes = Self {
            grid,
            origin,
            side,
            start: vec![0; grid[0] * grid[1] + 1],
            order: vec![0; len],
        };
        let cell: Vec<usize> = (0..len).map(|i| boxes.index(boxes.cell_of(x, i))).collect();
        for &c in &cell {
            boxes.start[c + 1] += 1;
        }
        for b in 0..grid[0] * grid[1] {
            boxes.start[b + 1] += boxes.start[b];
        }
        let mut next = boxes.start.clone();
        for (i, &c) in cell.iter().enumerate() {
            boxes.order[next[c]] = i;
            next[c] += 1;
        }
        boxes
    }

    /// The side of a box.
    pub(crate) fn side(&self) -> f64 {
        self.side
    }

    /// The box of point `i` of `x` (clamped into the grid).
    pub(crate) fn cell_of(&self, x: &Points, i: usize) -> [usize; 2] {
        let mut cell = [0; 2];
        for (a, c) in cell.iter_mut().enumerate().take(x.dims().min(2)) {
            let t = ((x.coord(a)[i] - self.origin[a]) / self.side).max(0.0) as usize;
            *c = t.min(self.grid[a] - 1);
        }
        cell
    }

    fn index(&self, cell: [usize; 2]) -> usize {
        cell[1] * self.grid[0] + cell[0]
    }

    /// Calls `visit(j)` for every point in the boxes whose Chebyshev distance from `centre` is
    /// exactly `ring` (the box itself for ring 0); false once the ring lies wholly outside the
    /// grid.
    pub(crate) fn ring(
        &self,
        centre: [usize; 2],
        ring: usize,
        mut visit: impl FnMut(usize),
    ) -> bool {
        let r = ring as isize;
        let (cx, cy) = (centre[0] as isize, centre[1] as isize);
        let (gx, gy) = (self.grid[0] as isize, self.grid[1] as isize);
        if cx - r < 0 && cy - r < 0 && cx + r >= gx && cy + r >= gy {
            return false;
        }
        let mut scan = |x: isize, y: isize| {
            if (0..gx).contains(&x) {
                let b = self.index([x as usize, y as usize]);
                for &j in &self.order[self.start[b]..self.start[b + 1]] {
                    visit(j);
                }
            }
        };
        for y in (cy - r).max(0)..=(cy + r).min(gy - 1) {
            if r == 0 || y == cy - r || y == cy + r {
                for x in (cx - r).max(0)..=(cx + r).min(gx - 1) {
                    scan(x, y);
                }
            } else {
                // inside the ring's rows only its two end columns belong to it
                scan(cx - r, y);
                scan(cx + r, y);
            }
        }
        true
    }
}
