//! `bifurcation_curve`: a curve of folds, period doublings, Neimark-Sacker or branch points in
//! the forcing plane (ω, a), seeded by the special point a branch in `a` locates at a fixed ω
//! and continued both ways in ω (`roadchaos_bifurcation::curve_through`).

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyDictMethods};
use roadchaos_bifurcation::{
    Curve, ForcingParameter, Kind, PeriodicOrbits, Settings, continuation, curve_through,
    forced_family,
};
use roadchaos_escape::Oscillator;
use roadchaos_files::{Cell, Csv};

use crate::model::{model, with_sizes};
use crate::options::Options;
use crate::run::{Failure, bad, interruptible};
use crate::tables::table;

/// The columns of a curve's table (as `cargo xtask reproduce`'s `bifurcation_curves.csv`).
const COLUMNS: [&str; 4] = [
    "omega [rad/time]",
    "a [forcing amplitude]",
    "critical_multiplier_modulus [1]",
    "critical_multiplier_angle [rad]",
];

/// The settings of one call.
struct Run {
    kind: Kind,
    omega: f64,
    start: f64,
    end: f64,
    index: usize,
    segments: usize,
    omega_range: (f64, f64),
    a_max: f64,
    settings: Settings,
}

/// The curve of `kind` through the `index`-th such point of the branch in `a` from `start`
/// to `end` at `omega`, continued in ω over `omega_range` while `0 < a <= a_max`: `seed`,
/// `curve` (a table of ω, a and the crossing multiplier), `notes`.
#[pyfunction]
#[pyo3(signature = (kind, start, end, omega_range, **options))]
pub(crate) fn bifurcation_curve<'py>(
    py: Python<'py>,
    kind: String,
    start: f64,
    end: f64,
    omega_range: (f64, f64),
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let kinds = [
        ("fold", Kind::Fold),
        ("period-doubling", Kind::PeriodDoubling),
        ("neimark-sacker", Kind::NeimarkSacker),
        ("branch-point", Kind::BranchPoint),
    ];
    let Some(&(_, kind)) = kinds.iter().find(|(n, _)| *n == kind) else {
        return Err(bad(
            "kind",
            kind,
            "must be one of 'fold', 'period-doubling', 'neimark-sacker', 'branch-point'",
        ));
    };
    let mut o = Options::new("bifurcation_curve", options);
    let m = model(&mut o)?;
    let omega: f64 = o.or("omega", "a number", 1.5)?;
    let index: usize = o.or("index", "an integer >= 1", 1)?;
    let segments: usize = o.or("segments", "an integer >= 1", 1)?;
    let a_max: f64 = o.or("a_max", "a number", f64::INFINITY)?;
    let ds: f64 = o.or("ds", "a number", 0.01)?;
    let ds_max: f64 = o.or("ds_max", "a number", 0.05)?;
    let max_points: usize = o.or("max_points", "an integer >= 2", 300)?;
    let threads = o.count("threads")?;
    o.finish()?;
    if !(omega.is_finite() && omega > 0.0) {
        return Err(bad("omega", omega, "must be finite and > 0"));
    }
    for (name, v) in [("start", start), ("end", end)] {
        if !v.is_finite() {
            return Err(bad(name, v, "an amplitude must be finite"));
        }
    }
    let (w0, w1) = omega_range;
    if !(w0.is_finite() && w1.is_finite() && 0.0 < w0 && w0 < w1 && (w0..=w1).contains(&omega)) {
        return Err(bad(
            "omega_range",
            omega_range,
            format!("must be finite, 0 < low < high, and hold omega={omega}"),
        ));
    }
    if index == 0 {
        return Err(bad("index", 0, "special points are counted from 1"));
    }
    if !(1..=256).contains(&segments) {
        return Err(bad("segments", segments, "must be between 1 and 256"));
    }
    if a_max.is_nan() || a_max <= 0.0 {
        return Err(bad("a_max", a_max, "must be > 0"));
    }
    if !(ds.is_finite() && ds > 0.0 && ds <= ds_max && ds_max.is_finite()) {
        return Err(bad(
            "ds",
            ds,
            format!("must be finite, > 0 and <= ds_max={ds_max}"),
        ));
    }
    if max_points < 2 {
        return Err(bad(
            "max_points",
            max_points,
            "a curve has at least 2 points",
        ));
    }
    let run = Run {
        kind,
        omega,
        start,
        end,
        index,
        segments,
        omega_range,
        a_max,
        settings: Settings {
            ds,
            ds_max,
            ds_min: 1e-9_f64.min(ds),
            max_points,
            tolerance: 1e-9,
            ..Settings::default()
        },
    };
    with_sizes!(m, trace(py, &run, threads))
}

/// The seed and the curve of `run` for `osc`.
fn trace<'py, O, const N: usize, const M: usize, const A: usize>(
    osc: &O,
    py: Python<'py>,
    run: &Run,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyDict>>
where
    O: Oscillator<N, M>,
{
    let in_a = forced_family(ForcingParameter::Amplitude { omega: run.omega }, |w, a| {
        osc.single(w, a)
    });
    let slices = |a: f64| {
        let in_omega = forced_family(ForcingParameter::Frequency { a }, |w, a| osc.single(w, a));
        PeriodicOrbits::<_, N, A>::new(in_omega, run.segments, run.omega)
    };
    let (a0, stretch) = interruptible(py, threads, |_| {
        let orbits = PeriodicOrbits::<_, N, A>::new(&in_a, run.segments, run.start)
            .map_err(|e| Failure::Value(e.to_string()))?;
        let guess = orbits.guess(osc.rest(), run.start, None).map_err(|e| {
            Failure::Computation(format!(
                "start={}: the first guess from rest failed: {e}",
                run.start
            ))
        })?;
        let branch_settings = Settings {
            lambda_min: run.start.min(run.end),
            lambda_max: run.start.max(run.end),
            max_points: 2000,
            ds: 0.005,
            ds_max: 0.02,
            ..Settings::default()
        };
        let direction = (run.end - run.start).signum();
        let branch = continuation(&orbits, &guess, run.start, direction, &branch_settings)
            .map_err(|e| {
                Failure::Computation(format!("the branch in a from start={}: {e}", run.start))
            })?;
        let (seed, count) = branch.nth_special(run.kind, run.index);
        let Some(seed) = seed else {
            return Err(Failure::Computation(format!(
                "index={}: the branch in a at omega={} has {count} {} point(s) between start={} and end={}",
                run.index,
                run.omega,
                run.kind.label(),
                run.start,
                run.end
            )));
        };
        let curve = Curve::new(run.kind, slices, seed.point.lambda)
            .map_err(|e| Failure::Value(e.to_string()))?;
        let settings = Settings {
            lambda_min: run.omega_range.0,
            lambda_max: run.omega_range.1,
            ..run.settings
        };
        let a_max = run.a_max;
        let stretch = curve_through(
            &curve,
            &seed.point.x,
            run.omega,
            seed.point.lambda,
            &settings,
            |a| a > 0.0 && a <= a_max,
        );
        // a continuation ends on the first point past its range: left out, as of a branch
        let (w0, w1) = run.omega_range;
        let rows: Vec<[f64; 4]> = stretch
            .points
            .iter()
            .filter(|p| (w0..=w1).contains(&p.lambda))
            .map(|p| {
                let m = p.crossing_multiplier(run.kind);
                [
                    p.lambda,
                    curve.second_parameter(p),
                    m.map_or(f64::NAN, |m| m.norm()),
                    m.map_or(f64::NAN, |m| m.im.atan2(m.re).abs()),
                ]
            })
            .collect();
        Ok((seed.point.lambda, (rows, stretch.notes)))
    })?;
    let (rows, notes) = stretch;
    let mut csv = Csv::new(&COLUMNS);
    for r in &rows {
        let cells: Vec<Cell> = r
            .iter()
            .map(|&v| {
                if v.is_nan() {
                    Cell::Missing
                } else {
                    Cell::Float(v)
                }
            })
            .collect();
        csv.cells(&cells);
    }
    let d = PyDict::new(py);
    let seed = PyDict::new(py);
    seed.set_item("kind", run.kind.label())?;
    seed.set_item("omega", run.omega)?;
    seed.set_item("a", a0)?;
    d.set_item("seed", seed)?;
    d.set_item("curve", table(py, &csv)?)?;
    d.set_item("notes", notes)?;
    Ok(d)
}
