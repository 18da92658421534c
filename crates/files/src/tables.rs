//! The tables of the experiments, one formatter per kind of row, used by the CLI and xtask
//! alike.

use roadchaos_bifurcation::{Branch, Diagram, Point};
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
    "zero_one_K [1]",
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

/// A continued branch as a table: per point the parameter (named `parameter`, with its unit),
/// the orbit's largest `|q|` (`amplitudes`, one per point, named `amplitude`), the largest
/// multiplier modulus, the stability (`stable` / `unstable`, and its code 0 / 1), what the row is (`point`: `branch`
/// for a point of the continuation, or the special point's kind — `fold`, `period-doubling`,
/// `neimark-sacker`, `branch-point` — for a located special point, in arclength order), and the
/// multipliers' real and imaginary parts (as many pairs as the largest count; empty where a
/// row has fewer).
pub fn branch_table(
    branch: &Branch,
    parameter: &str,
    amplitude: &str,
    amplitudes: &[f64],
    special_amplitudes: &[f64],
) -> Csv {
    let width = branch
        .points
        .iter()
        .map(|p| p.multipliers.len())
        .max()
        .unwrap_or(0);
    let mut header: Vec<String> = vec![
        parameter.into(),
        "point".into(),
        amplitude.into(),
        "max_abs_multiplier [1]".into(),
        "stability".into(),
        "stability_code".into(),
    ];
    for k in 1..=width {
        header.push(format!("multiplier_{k}_re [1]"));
        header.push(format!("multiplier_{k}_im [1]"));
    }
    let names: Vec<&str> = header.iter().map(String::as_str).collect();
    let mut csv = Csv::new(&names);
    let row = |csv: &mut Csv, p: &Point, what: &str, amp: f64| {
        let mut cells = vec![
            Cell::Float(p.lambda),
            Cell::Label(what),
            Cell::Float(amp),
            Cell::Float(p.multipliers.iter().map(|m| m.norm()).fold(0.0, f64::max)),
            Cell::Label(if p.stable { "stable" } else { "unstable" }),
            Cell::Int(i64::from(!p.stable)),
        ];
        for k in 0..width {
            match p.multipliers.get(k) {
                Some(m) => cells.extend([Cell::Float(m.re), Cell::Float(m.im)]),
                None => cells.extend([Cell::Missing, Cell::Missing]),
            }
        }
        csv.cells(&cells);
    };
    for (i, p) in branch.points.iter().enumerate() {
        row(&mut csv, p, "branch", amplitudes[i]);
        for (s, &amp) in branch.special.iter().zip(special_amplitudes) {
            if s.after == i {
                row(&mut csv, &s.point, s.kind.label(), amp);
            }
        }
    }
    csv
}

/// A stroboscopic diagram as a table: per section point the sweep (`up` / `down`, and its
/// code 0 / 1), the parameter, the sample's index at that value, and each state component.
/// Values at which the state escaped have no rows (the sidecar counts them).
pub fn diagram_table<const N: usize>(
    diagram: &Diagram<N>,
    parameter: &str,
    components: &[&str; N],
) -> Csv {
    let mut header = vec!["direction", "direction_code", parameter, "sample"];
    header.extend(components.iter().copied());
    let mut csv = Csv::new(&header);
    for (label, code, sweep) in [("up", 0, &diagram.up), ("down", 1, &diagram.down)] {
        for (lambda, strobe) in sweep.lambda.iter().zip(&sweep.strobe) {
            for (k, y) in strobe.iter().flatten().enumerate() {
                let mut cells = vec![
                    Cell::Label(label),
                    Cell::Int(code),
                    Cell::Float(*lambda),
                    Cell::Int(k as i64),
                ];
                cells.extend(y.iter().map(|&v| Cell::Float(v)));
                csv.cells(&cells);
            }
        }
    }
    csv
}
