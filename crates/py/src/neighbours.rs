//! `fan_rqa` and `adaptive_rqa`: RQA with thresholds by neighbours — a fixed amount of nearest
//! neighbours per column, or the adaptive neighbourhood size.

use pyo3::prelude::*;
use pyo3::types::PyDict;
use roadchaos_rqa::{Conventions, Diagonals, Norm, Points, Profile};

use crate::analysis::analysis_dict;
use crate::input::points;
use crate::options::{Options, conventions, embedding, norm, profile, threads};
use crate::run::{Failure, bad, interruptible};

/// What both functions read: the points, the norm, `k`, the conventions, the diagonals'
/// reading (pyunicorn's with its profile unless `diagonals=` says otherwise), the threads.
struct Call {
    points: Points,
    norm: Norm,
    k: usize,
    conventions: Conventions,
    diagonals: Diagonals,
    threads: Option<usize>,
}

/// The options of `function`; `local_rr` (pyunicorn's `local_recurrence_rate`,
/// `k = ⌊f (N − 1)⌋`) where `fan` says it applies, else `neighbours` only.
fn call<'py>(
    function: &'static str,
    x: &Bound<'py, PyAny>,
    options: Option<&Bound<'py, PyDict>>,
    fan: bool,
) -> PyResult<Call> {
    let mut o = Options::new(function, options);
    let e = embedding(&mut o)?;
    let n = norm(&mut o, "norm")?;
    let k: Option<usize> = o.get("neighbours", "an integer >= 1")?;
    let local_rr: Option<f64> = if fan {
        o.get("local_rr", "a number in (0, 1)")?
    } else {
        None
    };
    // the profile once more for the default of `diagonals` (conventions reads it too)
    let pyunicorn = profile(&mut Options::new(function, options))? == Profile::Pyunicorn;
    let c = conventions(&mut o)?;
    let names = ["both", "upper-doubled"];
    let diagonals = match o.choice("diagonals", &names, usize::from(pyunicorn))? {
        0 => Diagonals::BothTriangles,
        _ => Diagonals::UpperDoubled,
    };
    let threads = threads(&mut o)?;
    o.finish()?;
    let p = points("x", x, e)?;
    let k = match (k, local_rr) {
        (Some(k), None) => k,
        (None, Some(f)) if f > 0.0 && f < 1.0 => (f * (p.len() as f64 - 1.0)).floor() as usize,
        (None, Some(f)) => return Err(bad("local_rr", f, "must be in (0, 1)")),
        (Some(_), Some(_)) => return Err(bad("neighbours, local_rr", "both", "give one")),
        (None, None) => return Err(bad("neighbours", "None", "give the neighbours per point")),
    };
    Ok(Call {
        points: p,
        norm: n,
        k,
        conventions: c,
        diagonals,
        threads,
    })
}

/// Every measure of `x` with `neighbours=k` (or pyunicorn's `local_rr=f`) recurrences per
/// column; `diagonals="upper-doubled"` (pyunicorn's reading, the default with its profile) or
/// `"both"`.
#[pyfunction]
#[pyo3(signature = (x, **options))]
pub(crate) fn fan_rqa<'py>(
    py: Python<'py>,
    x: &Bound<'py, PyAny>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let c = call("fan_rqa", x, options, true)?;
    let a = interruptible(py, c.threads, |progress| {
        let (p, conv) = (&c.points, &c.conventions);
        roadchaos_rqa::fan_rqa(p, c.norm, c.k, conv, c.diagonals, progress).map_err(Failure::from)
    })?;
    analysis_dict(py, a, true)
}

/// Every measure of `x` with the adaptive neighbourhood size `neighbours=k` (pyunicorn's
/// `adaptive_neighborhood_size`).
#[pyfunction]
#[pyo3(signature = (x, **options))]
pub(crate) fn adaptive_rqa<'py>(
    py: Python<'py>,
    x: &Bound<'py, PyAny>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let c = call("adaptive_rqa", x, options, false)?;
    let a = interruptible(py, c.threads, |progress| {
        let (p, conv) = (&c.points, &c.conventions);
        roadchaos_rqa::adaptive_rqa(p, c.norm, c.k, conv, c.diagonals, progress)
            .map_err(Failure::from)
    })?;
    analysis_dict(py, a, true)
}
