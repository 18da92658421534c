//! `fan_rqa`: RQA with a fixed amount of nearest neighbours, each column of the matrix its
//! point's `k` nearest points.

use pyo3::prelude::*;
use pyo3::types::PyDict;
use roadchaos_rqa::{Diagonals, Profile};

use crate::analysis::analysis_dict;
use crate::input::points;
use crate::options::{Options, conventions, embedding, norm, profile, threads};
use crate::run::{Failure, bad, interruptible};

/// Every measure of `x` with `neighbours=k` (or pyunicorn's `local_rr=f`, `k = ⌊f (N − 1)⌋`)
/// recurrences per column; `diagonals="upper-doubled"` (pyunicorn's reading, the default with
/// its profile) or `"both"`.
#[pyfunction]
#[pyo3(signature = (x, **options))]
pub(crate) fn fan_rqa<'py>(
    py: Python<'py>,
    x: &Bound<'py, PyAny>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut o = Options::new("fan_rqa", options);
    let e = embedding(&mut o)?;
    let n = norm(&mut o, "norm")?;
    let k: Option<usize> = o.get("neighbours", "an integer >= 1")?;
    let local_rr: Option<f64> = o.get("local_rr", "a number in (0, 1)")?;
    // the profile once more for the default of `diagonals` (conventions reads it too)
    let pyunicorn = {
        let mut again = Options::new("fan_rqa", options);
        profile(&mut again)? == Profile::Pyunicorn
    };
    let c = conventions(&mut o)?;
    let diagonals = match o.choice(
        "diagonals",
        &["both", "upper-doubled"],
        usize::from(pyunicorn),
    )? {
        0 => Diagonals::BothTriangles,
        _ => Diagonals::UpperDoubled,
    };
    let t = threads(&mut o)?;
    o.finish()?;
    let p = points("x", x, e)?;
    let k = match (k, local_rr) {
        (Some(k), None) => k,
        (None, Some(f)) if f > 0.0 && f < 1.0 => (f * (p.len() as f64 - 1.0)).floor() as usize,
        (None, Some(f)) => return Err(bad("local_rr", f, "must be in (0, 1)")),
        _ => {
            return Err(bad(
                "neighbours, local_rr",
                "both or neither",
                "give one of them",
            ));
        }
    };
    let a = interruptible(py, t, |progress| {
        roadchaos_rqa::fan_rqa(&p, n, k, &c, diagonals, progress).map_err(Failure::from)
    })?;
    analysis_dict(py, a, true)
}
