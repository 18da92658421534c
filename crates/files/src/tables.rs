//! The tables of the experiments, one formatter per kind of row, used by the CLI and xtask
//! alike.

use roadchaos_escape::{Basin, Simulation, SweepPoint};

use crate::{Cell, Csv};

/// The columns of a sweep table (see [`sweep_table`]).
pub const SWEEP_COLUMNS: [&str; 9] = [
    "omega [rad/time]",
    "a [forcing amplitude]",
    "class",
    "class_code",
    "escape_time [time]",
    "lyapunov [1/time]",
    "zero_one_K",
    "period [forcing periods]",
    "settled_at [time]",
];

/// A sweep as a table: per point ω, a, the class as a label and as its code (0 periodic,
/// 1 quasi-periodic, 2 chaotic, 3 escaped, 4 undecided), the escape time, the largest Lyapunov
/// exponent, the 0-1 test's K, and for an orbit found settled early its period and the time it
/// was found; a value that does not apply is an empty cell.
pub fn sweep_table(points: &[SweepPoint]) -> Csv {
    let mut csv = Csv::new(&SWEEP_COLUMNS);
    for p in points {
        let o = p.outcome;
        let class = o.class();
        csv.cells(&[
            Cell::Float(p.omega),
            Cell::Float(p.a),
            Cell::Label(class.label()),
            Cell::Int(i64::from(class.code())),
            o.escape_time().into(),
            o.lyapunov().into(),
            o.zero_one_k().into(),
            o.period()
                .map_or(Cell::Missing, |k| Cell::Int(i64::from(k))),
            o.settled_at().into(),
        ]);
    }
    csv
}

/// A basin as a table: per grid point the initial well coordinate and rate (named `q` and
/// `p`, e.g. `y0`, `v0`), the escape time (empty if the state stayed to the horizon) and
/// whether it starts in the unforced well (`true` / `false`).
pub fn basin_table<const N: usize>(basin: &Basin<N>, q: &str, p: &str) -> Csv {
    let (qh, ph) = (format!("{q} [initial]"), format!("{p} [initial]"));
    let mut csv = Csv::new(&[&qh, &ph, "escape_time [time]", "in_well"]);
    let cols = basin.p0.len();
    for (k, (t, inn)) in basin.escape.iter().zip(&basin.in_well).enumerate() {
        csv.cells(&[
            Cell::Float(basin.q0[k / cols]),
            Cell::Float(basin.p0[k % cols]),
            (*t).into(),
            Cell::Label(if *inn { "true" } else { "false" }),
        ]);
    }
    csv
}

/// A simulation as a table: the time, then each state component (names with units from the
/// oscillator).
pub fn simulation_table<const N: usize>(run: &Simulation<N>, time: &str, names: &[&str; N]) -> Csv {
    let mut header = vec![time];
    header.extend(names.iter().copied());
    let mut csv = Csv::new(&header);
    let mut row = Vec::with_capacity(N + 1);
    for (t, s) in &run.samples {
        row.clear();
        row.push(*t);
        row.extend_from_slice(s);
        csv.row(&row);
    }
    csv
}
