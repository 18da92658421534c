//! The tables of the experiments, one formatter per kind of row, used by the CLI and xtask
//! alike.

use roadchaos_bifurcation::{Branch, Diagram, Point};
use roadchaos_drive::{DriveResponse, DriveSummary, EscapeMapCell};
#[cfg(doc)]
use roadchaos_escape::EnsembleEscape;
use roadchaos_escape::{Basin, Outcome, Simulation, SweepPoint};
use roadchaos_model::{IsoRoad, RoadClass};
use roadchaos_rqa::Analysis;

use serde_json::{Value, json};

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

/// Bytes a sweep table of `rows` rows holds while it is built: its text (at most 160 bytes a
/// row) and its values ([`SWEEP_COLUMNS`] floats a row).
pub fn sweep_table_memory(rows: usize) -> u64 {
    (rows as u64).saturating_mul(160 + 8 * SWEEP_COLUMNS.len() as u64)
}

/// What each column of [`SWEEP_COLUMNS`] holds, for the sidecars.
pub fn sweep_columns_doc() -> Value {
    json!({
        "class": "periodic, quasi-periodic, chaotic, escaped or undecided: chaotic if lambda > 0.01 and K > 0.5, periodic if lambda < -1e-3, else quasi-periodic",
        "class_code": "0 periodic, 1 quasi-periodic, 2 chaotic, 3 escaped, 4 undecided",
        "escape_time [time]": "time of escape from rest; empty if the orbit stayed",
        "lyapunov [1/time]": "largest Lyapunov exponent (Benettin over the second half, or the Floquet exponent of a settled periodic orbit); empty for escaped or undecided points",
        "zero_one_K [1]": "0-1 test K on once-per-period samples of the second half; empty where not computed (settled periodic orbits, escaped points)",
        "period [forcing periods]": "period of an orbit found settled before the end of the run; empty otherwise",
        "settled_at [time]": "time at which the orbit was found to repeat; empty otherwise",
    })
}

/// The outcome a row of a [`sweep_table`] holds (its cells from the class on), read back and
/// checked: every number finite (a period a whole number ≥ 1, an escape time ≥ 0), the cells
/// that are filled those of one kind of [`Outcome`], and the class label and code the ones
/// that outcome has. What a merge reads of a tile, so that an edited or forged row (a NaN λ,
/// a negative escape time, "chaotic" with λ < 0) is refused.
pub fn sweep_row_outcome(cells: &[String]) -> Result<Outcome, String> {
    let [label, code, escape, lyapunov, k, period, settled] = cells else {
        return Err(format!("{} cells, a sweep row has 9", cells.len() + 2));
    };
    let number = |text: &str, name: &str| -> Result<Option<f64>, String> {
        match text {
            "" => Ok(None),
            t => match t.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(Some(v)),
                _ => Err(format!("{name} {t:?} is not a finite number")),
            },
        }
    };
    let period = match period.as_str() {
        "" => None,
        t => Some(
            t.parse::<u32>()
                .ok()
                .filter(|&p| p >= 1)
                .ok_or_else(|| format!("period {t:?} is not a whole number >= 1"))?,
        ),
    };
    let outcome = match (
        number(escape, "escape_time")?,
        number(lyapunov, "lyapunov")?,
        number(k, "zero_one_K")?,
        period,
        number(settled, "settled_at")?,
    ) {
        (Some(t), None, None, None, None) if t >= 0.0 => Outcome::Escaped(t),
        (None, Some(lyapunov), Some(k), None, None) => Outcome::Bounded { lyapunov, k },
        (None, Some(lyapunov), None, Some(period), Some(settled_at)) if settled_at >= 0.0 => {
            Outcome::Periodic {
                lyapunov,
                period,
                settled_at,
            }
        }
        (None, None, None, None, None) => Outcome::Undecided,
        _ => return Err("its cells are those of no outcome".into()),
    };
    // the table holds 11 significant digits: a value that rounded onto a class threshold
    // keeps the class it had
    let nudged = |v: f64| [v, v * (1.0 + 1e-10), v * (1.0 - 1e-10)];
    let classes: Vec<_> = match outcome {
        Outcome::Bounded { lyapunov, k } => nudged(lyapunov)
            .into_iter()
            .flat_map(|l| nudged(k).map(|k| Outcome::Bounded { lyapunov: l, k }.class()))
            .collect(),
        Outcome::Periodic { lyapunov, .. } => nudged(lyapunov)
            .map(|l| {
                Outcome::Bounded {
                    lyapunov: l,
                    k: 0.0,
                }
                .class()
            })
            .to_vec(),
        o => vec![o.class()],
    };
    let class = outcome.class();
    let written = classes.into_iter().find(|c| *label == c.label());
    if written.is_none_or(|c| *code != c.code().to_string()) {
        return Err(format!(
            "class {label:?} (code {code:?}) where its values give {:?} (code {})",
            class.label(),
            class.code()
        ));
    }
    Ok(outcome)
}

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

/// Bytes a basin table of `rows` rows holds while it is built: its text (at most 100 bytes a
/// row) and its values (4 floats a row).
pub fn basin_table_memory(rows: usize) -> u64 {
    (rows as u64).saturating_mul(100 + 4 * 8)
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

/// Bytes the [`diagram_table`] of `rows` section points of `N` components holds at most: an
/// estimate for refusing a run before it starts.
pub fn diagram_table_memory<const N: usize>(rows: usize) -> u64 {
    (rows as u64).saturating_mul(80 + 32 * N as u64)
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

/// The ride numbers of a drive in SI units, keyed with their units: what `roadchaos ride`
/// prints and records, and the Python package's `ride()` returns.
pub fn ride_summary(s: &DriveSummary) -> Value {
    json!({
        "weighted_rms_acceleration [m/s^2]": s.comfort.rms,
        "vibration_dose_value [m/s^1.75]": s.comfort.vdv,
        "crest_factor [1]": s.comfort.crest_factor,
        "duration [s]": s.comfort.duration,
        "body_acceleration_rms [m/s^2]": s.body_acceleration_rms,
        "suspension_travel_rms [m]": s.travel_rms,
        "suspension_travel_peak [m]": s.travel_peak,
        "relative_tyre_load_rms [1]": s.tyre_load_rms,
        "relative_tyre_load_min [1]": s.tyre_load_min,
        "unloaded_fraction [1]": s.unloaded_fraction,
        "escaped": s.escape.is_some(),
        "escape_time [s]": s.escape.map(|e| e.time),
        "escape_distance [m]": s.escape.map(|e| e.distance),
    })
}

/// The columns of a road table (see [`road_table`]).
pub const ROAD_COLUMNS: [&str; 2] = ["distance [m]", "height [m]"];

/// A drawn road as a table: its grid points, `distance [m]` and `height [m]`.
pub fn road_table(road: &IsoRoad) -> Csv {
    let mut csv = Csv::new(&ROAD_COLUMNS);
    for (j, h) in road.heights().iter().enumerate() {
        csv.row(&[j as f64 * road.step(), *h]);
    }
    csv
}

/// The columns of a drive's table (see [`drive_table`]).
pub const DRIVE_COLUMNS: [&str; 9] = [
    "time [s]",
    "distance [m]",
    "road height [m]",
    "road velocity [m/s]",
    "suspension travel [m]",
    "wheel displacement [m]",
    "body acceleration [m/s^2]",
    "weighted body acceleration [m/s^2]",
    "relative dynamic tyre load [1]",
];

/// A drive's response as a table, one row per sample ([`DriveResponse`]'s series in the order
/// of [`DRIVE_COLUMNS`]).
pub fn drive_table(r: &DriveResponse) -> Csv {
    let mut csv = Csv::new(&DRIVE_COLUMNS);
    let series = [
        &r.time,
        &r.distance,
        &r.road_height,
        &r.road_velocity,
        &r.suspension_travel,
        &r.wheel_displacement,
        &r.body_acceleration,
        &r.weighted_body_acceleration,
        &r.relative_tyre_load,
    ];
    let mut row = [0.0; 9];
    for k in 0..r.len() {
        for (cell, s) in row.iter_mut().zip(series) {
            *cell = s[k];
        }
        csv.row(&row);
    }
    csv
}

/// The columns of an escape map (see [`escape_map_table`]).
pub const ESCAPE_MAP_COLUMNS: [&str; 13] = [
    "road class",
    "reference PSD [m^3]",
    "speed [m/s]",
    "road velocity rms [m/s]",
    "drives",
    "escaped",
    "escape probability [1]",
    "probability lower 95% [1]",
    "probability upper 95% [1]",
    "mean escape time [s]",
    "mean time lower 95% [s]",
    "mean time upper 95% [s]",
    "mean escape distance [m]",
];

/// The statistics of a row of an [`escape_map_table`] (all its cells) read back, what a merge
/// reads of a tile as it reads a sweep's rows ([`sweep_row_outcome`]): every number finite, the
/// probability `escaped / drives` between its bounds in [0, 1], the times and the distance ≥ 0
/// and empty exactly where fewer than two drives escaped.
pub fn escape_map_row_statistics(c: &[String], escaped: u64, drives: u64) -> Result<(), String> {
    let number = |k: usize| -> Result<Option<f64>, String> {
        match c[k].as_str() {
            "" => Ok(None),
            t => t
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite() && *v >= 0.0)
                .map(Some)
                .ok_or_else(|| {
                    format!(
                        "{} {t:?} is not a finite number >= 0",
                        ESCAPE_MAP_COLUMNS[k]
                    )
                }),
        }
    };
    number(3)?.ok_or("no road velocity")?;
    let (p, lo, hi) = (number(6)?, number(7)?, number(8)?);
    let (Some(p), Some(lo), Some(hi)) = (p, lo, hi) else {
        return Err("an escape probability without its bounds".into());
    };
    let expected = escaped as f64 / drives.max(1) as f64;
    if (p - expected).abs() > 1e-9 || !(lo <= p && p <= hi && hi <= 1.0) {
        return Err(format!(
            "escape probability {p} within [{lo}, {hi}] for {escaped} of {drives} drives"
        ));
    }
    // the mean time, its interval and the distance exist where two or more drives escaped
    for k in [9, 10, 11, 12] {
        if number(k)?.is_some() != (escaped >= 2) {
            return Err(format!(
                "{} {:?} for {escaped} escapes",
                ESCAPE_MAP_COLUMNS[k], c[k]
            ));
        }
    }
    Ok(())
}

/// What each column of [`ESCAPE_MAP_COLUMNS`] holds, for the sidecars.
pub fn escape_map_columns_doc() -> Value {
    json!({
        "road class": "the ISO 8608 class whose range (half to twice its value) holds the reference PSD",
        "reference PSD [m^3]": "G_d(n0) of the roads, n0 = 0.1 cycles/m",
        "speed [m/s]": "the speed of every drive of the cell",
        "road velocity rms [m/s]": "RMS vertical velocity of the road under the wheel, v sqrt(integral of (2 pi n)^2 G_d(n) dn)",
        "drives": "drives of the cell, over the roads of seeds seed ... seed + drives - 1",
        "escaped": "drives that left the well before the end of their road",
        "escape probability [1]": "escaped / drives",
        "probability lower 95% [1]": "Wilson score interval, lower end",
        "probability upper 95% [1]": "Wilson score interval, upper end",
        "mean escape time [s]": "mean time to escape of the drives that escaped (conditional on escape); empty where fewer than 2 did",
        "mean time lower 95% [s]": "mean - t s / sqrt(escaped), t the 97.5% quantile of Student's t with escaped - 1 degrees of freedom, cut at 0; empty where fewer than 2 escaped",
        "mean time upper 95% [s]": "mean + t s / sqrt(escaped), t as for the lower end; empty where fewer than 2 escaped",
        "mean escape distance [m]": "speed x mean escape time; empty where fewer than 2 escaped",
    })
}

/// An escape map as a table, one row per cell: the ISO 8608 class whose range holds the
/// reference PSD (a label), the PSD, the speed, the road's RMS vertical velocity, the drives
/// and the escapes (integers), the escape probability with its 95 % Wilson interval, and the
/// mean time to escape of the drives that escaped, its 95 % interval and the mean distance
/// (empty where fewer than two escaped: [`EnsembleEscape::mean_escape_time`]).
pub fn escape_map_table(cells: &[EscapeMapCell]) -> Csv {
    let mut csv = Csv::new(&ESCAPE_MAP_COLUMNS);
    for c in cells {
        let class = RoadClass::containing(c.road.reference_psd).map(|k| k.label().to_string());
        let p = c.escape.probability();
        let mean = c.escape.mean_escape_time();
        csv.cells(&[
            class.as_deref().map_or(Cell::Missing, Cell::Label),
            Cell::Float(c.road.reference_psd),
            Cell::Float(c.speed),
            Cell::Float(c.road_velocity_rms),
            Cell::Int(p.of as i64),
            Cell::Int(p.count as i64),
            Cell::Float(p.estimate),
            Cell::Float(p.lower),
            Cell::Float(p.upper),
            mean.map_or(Cell::Missing, |m| Cell::Float(m.mean)),
            mean.map_or(Cell::Missing, |m| Cell::Float(m.lower)),
            mean.map_or(Cell::Missing, |m| Cell::Float(m.upper)),
            mean.map_or(Cell::Missing, |m| Cell::Float(m.mean * c.speed)),
        ]);
    }
    csv
}

/// The columns of [`tau_recurrence_table`].
pub const TAU_RECURRENCE_COLUMNS: [&str; 4] =
    ["tau [samples]", "RR_tau [1]", "recurrences", "pairs"];

/// The τ-recurrence rate of an analysis, one row per diagonal `τ = j − i`: its rate, its
/// recurrences and its cells; every diagonal with `all_diagonals` (cross and joint
/// recurrence), else `τ ≥ 0` (an auto-recurrence matrix is symmetric).
pub fn tau_recurrence_table(a: &Analysis, all_diagonals: bool) -> Csv {
    let mut t = Csv::new(&TAU_RECURRENCE_COLUMNS);
    let first = if all_diagonals {
        1 - a.rows as isize
    } else {
        0
    };
    for tau in first..a.cols as isize {
        if let Some((c, cells)) = a.diagonal(tau) {
            t.cells(&[
                Cell::Int(tau as i64),
                Cell::Float(c as f64 / cells as f64),
                Cell::Int(c as i64),
                Cell::Int(cells as i64),
            ]);
        }
    }
    t
}
