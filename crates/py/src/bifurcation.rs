//! `roadchaos-bifurcation` from Python: `continuation` (a branch of periodic orbits in the
//! forcing's amplitude or frequency, its Floquet multipliers and special points, and the
//! branch switched to at one of them), as `roadchaos continue`: the same options, checks,
//! table and words.

use std::ops::ControlFlow;

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyDictMethods, PyList};
use roadchaos_bifurcation::{
    Branch, Family, Forced, ForcingParameter, Kind, PeriodicOrbits, Settings,
    continuation_observed, forced_family, switch_at_branch_point, switch_at_period_doubling,
};
use roadchaos_escape::Oscillator;
use roadchaos_files::branch_table;

use crate::model::{model, with_sizes};
use crate::options::Options;
use crate::run::{Failure, bad, interruptible};
use crate::tables::table;

/// The smallest `ds` and `ds_max` (as `roadchaos continue`'s `--ds`).
const MIN_DS: f64 = 1e-12;

/// The varied parameter (`parameter=`) and the fixed one's value (`omega=` or `a=`; the
/// varied one's option is refused, as it does not apply).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Varied {
    pub(crate) parameter: ForcingParameter,
}

impl Varied {
    /// Reads `parameter=`, `omega=`, `a=`.
    pub(crate) fn read(o: &mut Options<'_>) -> PyResult<Self> {
        let amplitude = o.choice("parameter", &["a", "omega"], 0)? == 0;
        let omega: Option<f64> = o.get("omega", "a number")?;
        let a: Option<f64> = o.get("a", "a number")?;
        let parameter = if amplitude {
            if let Some(a) = a {
                return Err(bad(
                    "a",
                    a,
                    "the amplitude is the varied parameter here (parameter='a')",
                ));
            }
            let omega = omega.unwrap_or(1.5);
            if !(omega.is_finite() && omega > 0.0) {
                return Err(bad("omega", omega, "must be finite and > 0"));
            }
            ForcingParameter::Amplitude { omega }
        } else {
            if let Some(omega) = omega {
                return Err(bad(
                    "omega",
                    omega,
                    "the frequency is the varied parameter here (parameter='omega')",
                ));
            }
            let a = a.unwrap_or(0.08);
            if !a.is_finite() {
                return Err(bad("a", a, "must be finite"));
            }
            ForcingParameter::Frequency { a }
        };
        Ok(Self { parameter })
    }

    /// Checks a value of the varied parameter given as `name`.
    pub(crate) fn check(&self, name: &str, v: f64) -> PyResult<f64> {
        match self.parameter {
            ForcingParameter::Amplitude { .. } if !v.is_finite() => {
                Err(bad(name, v, "an amplitude must be finite"))
            }
            ForcingParameter::Frequency { .. } if !(v.is_finite() && v > 0.0) => {
                Err(bad(name, v, "a frequency must be finite and > 0"))
            }
            _ => Ok(v),
        }
    }

    /// The parameter's column header, as the command line's.
    pub(crate) fn column(&self) -> &'static str {
        match self.parameter {
            ForcingParameter::Amplitude { .. } => "a [forcing amplitude]",
            ForcingParameter::Frequency { .. } => "omega [rad/time]",
        }
    }

    /// The family of `osc`'s forced orbits in this parameter.
    pub(crate) fn family<'a, O: Oscillator<N, M>, const N: usize, const M: usize>(
        &self,
        osc: &'a O,
    ) -> Forced<impl Fn(f64) -> O::Single + Sync + 'a, impl Fn(f64) -> f64 + Sync> {
        forced_family(self.parameter, move |omega, a| osc.single(omega, a))
    }
}

/// The settings of one `continuation` call.
struct Run {
    varied: Varied,
    start: f64,
    end: f64,
    segments: usize,
    settings: Settings,
    switch: Option<(Kind, usize, f64)>,
}

/// A branch of periodic orbits from the orbit through the state one forcing period after rest
/// at `start`, continued towards `end`: a dict of `branch` (the table of `roadchaos continue`),
/// `special_points`, `ended`, and `switched` (the branch switched to, or None).
#[pyfunction]
#[pyo3(signature = (start, end, **options))]
pub(crate) fn continuation<'py>(
    py: Python<'py>,
    start: f64,
    end: f64,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut o = Options::new("continuation", options);
    let m = model(&mut o)?;
    let varied = Varied::read(&mut o)?;
    let segments: usize = o.or("segments", "an integer >= 1", 4)?;
    let ds: f64 = o.or("ds", "a number", 0.005)?;
    let ds_max: f64 = o.or("ds_max", "a number", 0.02)?;
    let max_points: usize = o.or("max_points", "an integer >= 2", 2000)?;
    let switch = o.get::<String>("switch", "'period-doubling' or 'branch-point'")?;
    let index: Option<usize> = o.get("switch_index", "an integer >= 1")?;
    let offset: Option<f64> = o.get("switch_offset", "a number")?;
    let threads = o.count("threads")?;
    o.finish()?;
    varied.check("start", start)?;
    varied.check("end", end)?;
    if (end - start).abs() <= 0.0 {
        return Err(bad(
            "end",
            end,
            format!("equals start={start}: the range is empty"),
        ));
    }
    if !(1..=256).contains(&segments) {
        return Err(bad("segments", segments, "must be between 1 and 256"));
    }
    for (name, v) in [("ds", ds), ("ds_max", ds_max)] {
        if !(v.is_finite() && v >= MIN_DS) {
            return Err(bad(
                name,
                v,
                format!("must be finite and at least {MIN_DS}"),
            ));
        }
    }
    if ds > ds_max {
        return Err(bad("ds", ds, format!("is larger than ds_max={ds_max}")));
    }
    if max_points < 2 {
        return Err(bad(
            "max_points",
            max_points,
            "a branch has at least 2 points",
        ));
    }
    let switch = match switch.as_deref() {
        None => {
            if let Some(i) = index {
                return Err(bad("switch_index", i, "an option of switch="));
            }
            if let Some(h) = offset {
                return Err(bad("switch_offset", h, "an option of switch="));
            }
            None
        }
        Some(name) => {
            let kind = match name {
                "period-doubling" => Kind::PeriodDoubling,
                "branch-point" => Kind::BranchPoint,
                _ => {
                    return Err(bad(
                        "switch",
                        name,
                        "must be one of 'period-doubling', 'branch-point'",
                    ));
                }
            };
            let index = index.unwrap_or(1);
            if index == 0 {
                return Err(bad("switch_index", 0, "special points are counted from 1"));
            }
            let offset = offset.unwrap_or(1e-3);
            if !(offset.is_finite() && offset > 0.0) {
                return Err(bad("switch_offset", offset, "must be finite and > 0"));
            }
            Some((kind, index, offset))
        }
    };
    let run = Run {
        varied,
        start,
        end,
        segments,
        settings: Settings {
            ds,
            ds_max,
            ds_min: 1e-9_f64.min(ds),
            max_points,
            lambda_min: start.min(end),
            lambda_max: start.max(end),
            ..Settings::default()
        },
        switch,
    };
    with_sizes!(m, continue_branch(py, &run, threads))
}

/// The continuation of `run` for `osc`.
fn continue_branch<'py, O, const N: usize, const M: usize, const A: usize>(
    osc: &O,
    py: Python<'py>,
    run: &Run,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyDict>>
where
    O: Oscillator<N, M>,
{
    let family = run.varied.family(osc);
    let orbits = PeriodicOrbits::<_, N, A>::new(&family, run.segments, run.start)
        .map_err(|e| bad("segments", run.segments, e))?;
    let name = osc.component_names()[0];
    let found = interruptible(py, threads, |progress| {
        let guess = orbits.guess(osc.rest(), run.start, None).map_err(|e| {
            Failure::Computation(format!(
                "start={}: the first guess, one forcing period from rest, failed: {e} (DOP853; an orbit that escapes or blows up there has no periodic orbit to continue)",
                run.start
            ))
        })?;
        let stop = |_: &roadchaos_bifurcation::Point| {
            if progress.is_cancelled() {
                ControlFlow::Break(())
            } else {
                ControlFlow::Continue(())
            }
        };
        let direction = (run.end - run.start).signum();
        let mut branch =
            continuation_observed(&orbits, &guess, run.start, direction, &run.settings, &stop)
                .map_err(|e| continuation_failed(run, e))?;
        let ended = if branch.clip_to(run.settings.lambda_min, run.settings.lambda_max) {
            format!("passed end={} (the point beyond it left out)", run.end)
        } else {
            let last = branch.points.last().map_or(run.start, |p| p.lambda);
            format!(
                "stopped by max_points={} at {} = {last}, short of end={}",
                run.settings.max_points,
                run.varied.column(),
                run.end
            )
        };
        let main = described(&orbits, &branch, run, name)?;
        let switched = match run.switch {
            None => None,
            Some(s) => Some(switch(&orbits, &branch, run, s, name)?),
        };
        Ok((main, ended, switched))
    })?;
    let ((csv, special), ended, switched) = found;
    let d = PyDict::new(py);
    d.set_item("branch", table(py, &csv)?)?;
    d.set_item("special_points", special_points(py, &special)?)?;
    d.set_item("ended", ended)?;
    match switched {
        None => d.set_item("switched", py.None())?,
        Some(((csv, special), periods, at)) => {
            let s = PyDict::new(py);
            s.set_item("branch", table(py, &csv)?)?;
            s.set_item("special_points", special_points(py, &special)?)?;
            s.set_item("periods", periods)?;
            s.set_item("switched_at", at)?;
            d.set_item("switched", s)?;
        }
    }
    Ok(d)
}

/// A special point as Python sees it: its kind's label, parameter and stability.
type SpecialRow = (&'static str, f64, bool);

/// A branch's table (the command line's) and its special points.
type Described = (roadchaos_files::Csv, Vec<SpecialRow>);

/// The table and special points of `branch`.
fn described<F: Family<N>, const N: usize, const A: usize>(
    orbits: &PeriodicOrbits<F, N, A>,
    branch: &Branch,
    run: &Run,
    name: &str,
) -> Result<Described, Failure> {
    let (points, special) = orbits
        .branch_amplitudes(branch, 0)
        .map_err(|e| Failure::Computation(e.to_string()))?;
    let amplitude = format!("max_abs_{name}");
    let csv = branch_table(branch, run.varied.column(), &amplitude, &points, &special);
    let rows = branch
        .special
        .iter()
        .map(|s| (s.kind.label(), s.point.lambda, s.point.stable))
        .collect();
    Ok((csv, rows))
}

/// Where a branch was switched: the special point's kind and parameter, its index among that
/// kind, the offset.
type SwitchedAt = (&'static str, f64, usize, f64);

/// The branch switched to at the `index`-th special point of `kind`, its number of forcing
/// periods, and where it was switched (kind, parameter, index, offset).
fn switch<F: Family<N> + Clone, const N: usize, const A: usize>(
    orbits: &PeriodicOrbits<F, N, A>,
    branch: &Branch,
    run: &Run,
    (kind, index, offset): (Kind, usize, f64),
    name: &str,
) -> Result<(Described, usize, SwitchedAt), Failure> {
    let (at, count) = branch.nth_special(kind, index);
    let Some(at) = at else {
        return Err(Failure::Computation(format!(
            "switch='{}', switch_index={index}: the branch has {count} {} point(s)",
            kind.label(),
            kind.label()
        )));
    };
    let failed = |e: roadchaos_bifurcation::BifurcationError| {
        Failure::Computation(format!(
            "switch at {} = {} (switch_index={index}, switch_offset={offset}) failed: {e}",
            run.varied.column(),
            at.point.lambda
        ))
    };
    let where_ = (kind.label(), at.point.lambda, index, offset);
    if kind == Kind::PeriodDoubling {
        let (doubled, b) =
            switch_at_period_doubling(orbits, at, offset, &run.settings).map_err(failed)?;
        Ok((described(&doubled, &b, run, name)?, 2, where_))
    } else {
        let b = switch_at_branch_point(orbits, at, offset, &run.settings).map_err(failed)?;
        Ok((described(orbits, &b, run, name)?, 1, where_))
    }
}

/// A failed continuation, naming the options that set it.
fn continuation_failed(run: &Run, e: roadchaos_bifurcation::BifurcationError) -> Failure {
    if e == roadchaos_bifurcation::BifurcationError::Cancelled {
        return Failure::Cancelled;
    }
    Failure::Computation(format!(
        "the continuation from start={} (segments={}, ds={}, ds_max={}) failed: {e}",
        run.start, run.segments, run.settings.ds, run.settings.ds_max
    ))
}

/// The special points as a list of dicts `{"kind", "parameter", "stable"}`.
fn special_points<'py>(py: Python<'py>, rows: &[SpecialRow]) -> PyResult<Bound<'py, PyList>> {
    let list = PyList::empty(py);
    for &(kind, parameter, stable) in rows {
        let d = PyDict::new(py);
        d.set_item("kind", kind)?;
        d.set_item("parameter", parameter)?;
        d.set_item("stable", stable)?;
        list.append(d)?;
    }
    Ok(list)
}
