//! The tables of a basin with every attractor: the label grid and the attractors' strobe
//! points; along a path of forcings, every basin's share and the tracked attractors' points.

use roadchaos_escape::{
    Attractor, AttractorBasin, AttractorKind, FractionsAlong, Label, SampledBasin,
};

use crate::{Cell, Csv};

/// An attractor's label in the tables: `A0`, `A1`, … in the basin's order (largest first).
pub fn attractor_name(k: usize) -> String {
    format!("A{k}")
}

/// The columns of a label table: the initial well coordinate and rate (named `q` and `p`),
/// the label, its code, the escape time and the periods to settle, then `extra`.
fn label_header(q: &str, p: &str, extra: &[&str]) -> Csv {
    let (qh, ph) = (format!("{q} [initial]"), format!("{p} [initial]"));
    let mut header = vec![
        qh.as_str(),
        ph.as_str(),
        "label",
        "label_code",
        "escape_time [time]",
        "settled_after [forcing periods]",
    ];
    header.extend_from_slice(extra);
    Csv::new(&header)
}

/// A state's label cells: the label (`A0`, `A1`, … of `names`, or `escaped`), its code (the
/// attractor's index, the number of attractors for escape), the escape time (empty unless
/// escaped) and the periods it took to settle.
fn label_cells<'a>(label: Label, settled: u32, names: &'a [String]) -> [Cell<'a>; 4] {
    let (name, code, time) = match label {
        Label::Attractor(a) => (names[a as usize].as_str(), i64::from(a), Cell::Missing),
        Label::Escaped(t) => ("escaped", names.len() as i64, Cell::Float(t)),
    };
    [
        Cell::Label(name),
        Cell::Int(code),
        time,
        Cell::Int(i64::from(settled)),
    ]
}

/// The label grid: per cell the initial well coordinate and rate, its label cells (the label,
/// its code, the escape time, the periods to settle) and whether its label changed with a
/// finer step (`step_sensitive`: `true`/`false`; empty where `sensitive` was not computed).
pub fn attractor_label_table<const N: usize>(
    b: &AttractorBasin<N>,
    q: &str,
    p: &str,
    sensitive: Option<&[bool]>,
) -> Csv {
    let mut csv = label_header(q, p, &["step_sensitive"]);
    let names: Vec<String> = (0..b.attractors.len()).map(attractor_name).collect();
    let cols = b.p0.len();
    for (k, (label, settled)) in b.labels.iter().zip(&b.settled_after).enumerate() {
        let mut row = vec![Cell::Float(b.q0[k / cols]), Cell::Float(b.p0[k % cols])];
        row.extend(label_cells(*label, *settled, &names));
        row.push(match sensitive {
            Some(s) if s[k] => Cell::Label("true"),
            Some(_) => Cell::Label("false"),
            None => Cell::Missing,
        });
        csv.cells(&row);
    }
    csv
}

/// The labels of random initial states: per state, in draw order, its initial well coordinate
/// and rate and its label cells (the label, its code, the escape time, the periods to settle).
pub fn sampled_label_table<const N: usize>(s: &SampledBasin<N>, q: &str, p: &str) -> Csv {
    let mut csv = label_header(q, p, &[]);
    let names: Vec<String> = (0..s.attractors.len()).map(attractor_name).collect();
    for ((&(q0, p0), label), settled) in s.states.iter().zip(&s.labels).zip(&s.settled_after) {
        let mut row = vec![Cell::Float(q0), Cell::Float(p0)];
        row.extend(label_cells(*label, *settled, &names));
        csv.cells(&row);
    }
    csv
}

/// The attractors: one row per strobe point, with the attractor's label, kind (`periodic` or
/// `aperiodic`), period (empty for an aperiodic set), its cells, the point's index and the
/// state (`names`, with units).
pub fn attractor_table<const N: usize>(attractors: &[Attractor<N>], names: &[&str; N]) -> Csv {
    let mut header = vec![
        "attractor",
        "kind",
        "period [forcing periods]",
        "cells",
        "lyapunov [1/time]",
        "rotation [turns/period]",
        "point",
    ];
    header.extend(names.iter().copied());
    let mut csv = Csv::new(&header);
    for (k, at) in attractors.iter().enumerate() {
        let name = attractor_name(k);
        let (kind, period) = kind_cells(at.kind);
        for (i, point) in at.points.iter().enumerate() {
            let mut row = vec![
                Cell::Label(&name),
                Cell::Label(kind),
                period,
                Cell::Int(at.cells as i64),
                at.lyapunov.map_or(Cell::Missing, Cell::Float),
                at.rotation.map_or(Cell::Missing, Cell::Float),
                Cell::Int(i as i64),
            ];
            row.extend(point.iter().map(|v| Cell::Float(*v)));
            csv.cells(&row);
        }
    }
    csv
}

/// A tracked attractor's label along a path of forcings: `T0`, `T1`, … in the order they are
/// born.
pub fn track_name(k: usize) -> String {
    format!("T{k}")
}

/// The kind and period cells of an attractor.
fn kind_cells(kind: AttractorKind) -> (&'static str, Cell<'static>) {
    match kind {
        AttractorKind::Periodic(n) => ("periodic", Cell::Int(i64::from(n))),
        AttractorKind::Aperiodic => ("aperiodic", Cell::Missing),
    }
}

/// Every basin's share along a path of forcings: per forcing one row per attractor there (its
/// track's label, kind, period, share of the cells and its standard error as a random sample
/// of them) and one row for the escaping cells (`escaped`, kind and period empty).
pub fn fractions_along_table<const N: usize>(f: &FractionsAlong<N>) -> Csv {
    let mut csv = Csv::new(&[
        "omega [rad/time]",
        "a [forcing amplitude]",
        "attractor",
        "kind",
        "period [forcing periods]",
        "fraction [share of cells]",
        "standard_error [share of cells]",
        "reached_from_rest",
    ]);
    let names: Vec<String> = (0..f.tracks.len()).map(track_name).collect();
    let flag = |yes: bool| Cell::Label(if yes { "true" } else { "false" });
    let se = |p: f64| (p * (1.0 - p) / f.cells as f64).sqrt();
    for (i, &(omega, a)) in f.forcings.iter().enumerate() {
        for (t, track) in f.tracks.iter().enumerate() {
            if let Some(s) = &track.states[i] {
                let (kind, period) = kind_cells(s.kind);
                csv.cells(&[
                    Cell::Float(omega),
                    Cell::Float(a),
                    Cell::Label(&names[t]),
                    Cell::Label(kind),
                    period,
                    Cell::Float(s.fraction),
                    Cell::Float(se(s.fraction)),
                    flag(f.from_rest[i] == Some(t)),
                ]);
            }
        }
        csv.cells(&[
            Cell::Float(omega),
            Cell::Float(a),
            Cell::Label("escaped"),
            Cell::Missing,
            Cell::Missing,
            Cell::Float(f.escaped[i]),
            Cell::Float(se(f.escaped[i])),
            flag(f.from_rest[i].is_none()),
        ]);
    }
    csv
}

/// The tracked attractors' strobe points along the path: one row per forcing, track and point,
/// with the components named `names`.
pub fn tracks_table<const N: usize>(f: &FractionsAlong<N>, names: &[&str; N]) -> Csv {
    let mut header = vec![
        "omega [rad/time]",
        "a [forcing amplitude]",
        "attractor",
        "kind",
        "point",
    ];
    header.extend(names.iter().copied());
    let mut csv = Csv::new(&header);
    let labels: Vec<String> = (0..f.tracks.len()).map(track_name).collect();
    for (i, &(omega, a)) in f.forcings.iter().enumerate() {
        for (t, track) in f.tracks.iter().enumerate() {
            let Some(s) = &track.states[i] else { continue };
            for (k, point) in s.points.iter().enumerate() {
                let mut row = vec![
                    Cell::Float(omega),
                    Cell::Float(a),
                    Cell::Label(&labels[t]),
                    Cell::Label(kind_cells(s.kind).0),
                    Cell::Int(k as i64),
                ];
                row.extend(point.iter().map(|v| Cell::Float(*v)));
                csv.cells(&row);
            }
        }
    }
    csv
}
