//! Split runs of an exact RQA: `rqa_part` computes one part of the matrix (a task of a job
//! array, on any machine) as text, `merge_rqa_parts` joins every part into what `rqa` or
//! `cross_rqa` returns for the whole, bit for bit (`roadchaos_rqa::partial_rqa`,
//! `merge_partials`).

use pyo3::prelude::*;
use pyo3::types::PyDict;
use roadchaos_rqa::{Partial, merge_partials, partial_cross_rqa, partial_rqa};
use serde_json::{Value, json};

use crate::analysis::{analysis_dict, call, check_windows};
use crate::input::points;
use crate::options::embedding;
use crate::run::{Failure, bad, interruptible};

/// What a part's text says it is, checked before anything else is read from it.
const FORMAT: &str = "roadchaos-python-rqa-part 1";

/// Part `part` of `parts` of the analysis of `x` (against `y` for a cross-recurrence), as a
/// JSON text that `merge_rqa_parts` reads.
#[pyfunction]
#[pyo3(signature = (x, part, parts, y = None, **options))]
pub(crate) fn rqa_part<'py>(
    py: Python<'py>,
    x: &Bound<'py, PyAny>,
    part: usize,
    parts: usize,
    y: Option<&Bound<'py, PyAny>>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<String> {
    let mut c = call("rqa_part", options)?;
    let e = embedding(&mut c.options)?;
    c.options.finish()?;
    if matches!(c.engine, roadchaos_rqa::Engine::Dense) {
        return Err(bad("engine", "dense", "a split run is matrix-free"));
    }
    if parts == 0 {
        return Err(bad("parts", 0, "at least one part"));
    }
    if part >= parts {
        return Err(bad(
            "part",
            part,
            format!("parts are counted 0 to parts - 1 = {}", parts - 1),
        ));
    }
    let px = points("x", x, e)?;
    let py_points = y.map(|y| points("y", y, e)).transpose()?;
    if py_points.is_none() {
        check_windows(&c.settings, px.len())?;
    }
    let settings = c.settings;
    let p = interruptible(py, c.threads, |_| {
        match &py_points {
            None => partial_rqa(&px, &settings, part, parts),
            Some(q) => partial_cross_rqa(&px, q, &settings, part, parts),
        }
        .map_err(Failure::from)
    })?;
    serde_json::to_string(&json!({ "format": FORMAT, "part": p }))
        .map_err(|e| PyErr::from(Failure::Computation(e.to_string())))
}

/// The analysis of the whole matrix from the texts of all its parts (in any order): what
/// `rqa` (or `cross_rqa`) returns.
#[pyfunction]
pub(crate) fn merge_rqa_parts<'py>(
    py: Python<'py>,
    parts: Vec<String>,
) -> PyResult<Bound<'py, PyDict>> {
    let read = parts
        .iter()
        .enumerate()
        .map(|(i, text)| {
            let mut v: Value = serde_json::from_str(text)
                .map_err(|e| bad("parts", format!("[{i}]"), format!("not a part's text: {e}")))?;
            if v["format"] != FORMAT {
                return Err(bad(
                    "parts",
                    format!("[{i}]"),
                    format!("says it is {}, not {FORMAT:?}", v["format"]),
                ));
            }
            serde_json::from_value::<Partial>(v["part"].take())
                .map_err(|e| bad("parts", format!("[{i}]"), format!("a damaged part: {e}")))
        })
        .collect::<PyResult<Vec<Partial>>>()?;
    let symmetric = read.first().is_some_and(|p| p.symmetric);
    let a = interruptible(py, None, |_| merge_partials(&read).map_err(Failure::from))?;
    analysis_dict(py, a, !symmetric)
}
