//! The end states of a grid's cells grouped into attractors: row by row (each row's cells in
//! column order), then the rows' attractors merged in row order by the same rule, so that a
//! grid mapped in tiles of rows groups exactly as one mapped whole; then the attractors are
//! sorted by basin size.

use crate::attractor_types::{Attractor, AttractorBasin, AttractorKind, End, Label, Mapping};
use crate::strobe_sets::{reach, set_distance, spacing, tail};

/// One attractor as the grouping holds it: found on one row of the grid (or, once the rows
/// are merged, on the whole grid).
#[derive(Debug, Clone, PartialEq)]
pub struct RowAttractor<const N: usize> {
    /// What it is.
    pub kind: AttractorKind,
    /// Its strobe points: the first end state's (an orbit's points, or a set's last points),
    /// then, for a set, the points of the sets that joined it, up to 4 × [`Mapping::record`].
    pub points: Vec<[f64; N]>,
    /// How many of `points` are the first end state's: the points another attractor is
    /// compared by.
    pub first_points: usize,
    /// How many cells reach it.
    pub cells: usize,
    /// The first cell that reached it: its column on a row, its index on the grid once merged.
    pub first_cell: usize,
    /// For a set: how near another set's last points must come to `points` to join it (twice
    /// the largest nearest-neighbour spacing of the first set, plus 10 tolerances); 0 for an
    /// orbit.
    pub gap: f64,
}

/// One row of the grid grouped: each cell's label on the row's own attractors.
#[derive(Debug, Clone, PartialEq)]
pub struct BasinRow<const N: usize> {
    /// Each cell's label, [`Label::Attractor`] indexing [`attractors`](Self::attractors).
    pub labels: Vec<Label>,
    /// The forcing periods each cell took to settle.
    pub settled_after: Vec<u32>,
    /// The row's attractors, in the order the row's cells found them.
    pub attractors: Vec<RowAttractor<N>>,
}

/// An end state as an attractor of one cell (`first_cell` its place), or its escape time.
fn candidate<const N: usize>(
    end: End<N>,
    first_cell: usize,
    mapping: &Mapping,
) -> Result<RowAttractor<N>, f64> {
    let (kind, points, gap) = match end {
        End::Escaped(t) => return Err(t),
        End::Orbit(points) => (AttractorKind::Periodic(points.len() as u32), points, 0.0),
        End::Set(points) => {
            let gap = 2.0 * spacing(&points) + 10.0 * mapping.tolerance;
            (AttractorKind::Aperiodic, points, gap)
        }
    };
    Ok(RowAttractor {
        kind,
        first_points: points.len(),
        points,
        cells: 1,
        first_cell,
        gap,
    })
}

/// Joins `new` to the first attractor of `found` it belongs to, or appends it: an orbit
/// belongs to an attractor of its period whose points it meets both ways within 10× the
/// tolerance; a set to an aperiodic attractor whose points hold the set's last 16 first
/// points within that attractor's gap (its points then extended by the set's, up to
/// 4 × [`Mapping::record`]). Returns the attractor's index.
fn join<const N: usize>(
    found: &mut Vec<RowAttractor<N>>,
    new: RowAttractor<N>,
    mapping: &Mapping,
) -> u32 {
    let probe = &new.points[..new.first_points];
    let hit = found.iter().position(|at| {
        at.kind == new.kind
            && match new.kind {
                AttractorKind::Periodic(_) => {
                    set_distance(probe, &at.points) <= 10.0 * mapping.tolerance
                }
                AttractorKind::Aperiodic => reach(tail(probe), &at.points) <= at.gap,
            }
    });
    let index = match hit {
        Some(i) => {
            let at = &mut found[i];
            at.cells += new.cells;
            if new.kind == AttractorKind::Aperiodic {
                let room = (4 * mapping.record as usize).saturating_sub(at.points.len());
                at.points.extend(new.points.into_iter().take(room));
            }
            i
        }
        None => {
            found.push(new);
            found.len() - 1
        }
    };
    index as u32
}

/// One row's end states (with the periods each took) grouped in column order.
pub(crate) fn group_row<const N: usize>(
    ends: Vec<(End<N>, u32)>,
    mapping: &Mapping,
) -> BasinRow<N> {
    let mut row = BasinRow {
        labels: Vec::with_capacity(ends.len()),
        settled_after: Vec::with_capacity(ends.len()),
        attractors: Vec::new(),
    };
    for (column, (end, periods)) in ends.into_iter().enumerate() {
        row.settled_after.push(periods);
        row.labels.push(match candidate(end, column, mapping) {
            Err(t) => Label::Escaped(t),
            Ok(new) => Label::Attractor(join(&mut row.attractors, new, mapping)),
        });
    }
    row
}

/// The rows merged into the grid's basins (`(q0, p0)` its axes, every row `p0.len()` cells):
/// the rows' attractors joined in row order as [`join`] says, the rest state's end (mapped
/// after the grid) last; then the largest basin first, ties by the first cell that reached it.
/// λ₁ and the rotation number are left to the caller.
pub(crate) fn merge_rows<const N: usize>(
    (omega, a): (f64, f64),
    (q0, p0): (&[f64], &[f64]),
    rows: Vec<BasinRow<N>>,
    (rest_end, rest_periods): (End<N>, u32),
    mapping: &Mapping,
) -> AttractorBasin<N> {
    let cells = q0.len() * p0.len();
    let mut found: Vec<RowAttractor<N>> = Vec::new();
    // labels by the order of discovery, renumbered once the attractors are sorted
    let mut labels = Vec::with_capacity(cells);
    let mut settled_after = Vec::with_capacity(cells);
    for (r, row) in rows.into_iter().enumerate() {
        let global: Vec<u32> = row
            .attractors
            .into_iter()
            .map(|mut at| {
                at.first_cell += r * p0.len();
                join(&mut found, at, mapping)
            })
            .collect();
        labels.extend(row.labels.into_iter().map(|l| match l {
            Label::Attractor(k) => Label::Attractor(global[k as usize]),
            escaped => escaped,
        }));
        settled_after.extend(row.settled_after);
    }
    let mut from_rest = match candidate(rest_end, cells, mapping) {
        Err(t) => Label::Escaped(t),
        Ok(new) => Label::Attractor(join(&mut found, RowAttractor { cells: 0, ..new }, mapping)),
    };
    let mut order: Vec<usize> = (0..found.len()).collect();
    order.sort_by_key(|&i| (std::cmp::Reverse(found[i].cells), found[i].first_cell));
    let mut rank = vec![0u32; found.len()];
    for (r, &i) in order.iter().enumerate() {
        rank[i] = r as u32;
    }
    for l in labels.iter_mut().chain(std::iter::once(&mut from_rest)) {
        if let Label::Attractor(i) = l {
            *i = rank[*i as usize];
        }
    }
    let mut found: Vec<Option<RowAttractor<N>>> = found.into_iter().map(Some).collect();
    let attractors = order
        .iter()
        .map(|&i| {
            let at = found[i].take().expect("each once");
            Attractor {
                kind: at.kind,
                points: at.points,
                cells: at.cells,
                lyapunov: None,
                rotation: None,
            }
        })
        .collect();
    AttractorBasin {
        omega,
        a,
        mapping: *mapping,
        q0: q0.to_vec(),
        p0: p0.to_vec(),
        labels,
        settled_after,
        from_rest,
        from_rest_settled_after: rest_periods,
        attractors,
    }
}
