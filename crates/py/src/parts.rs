//! Split runs of an exact RQA: `rqa_part` computes one part of the matrix (a task of a job
//! array, on any machine) as the bytes of a part file (`roadchaos_files::rqa_part_bytes`: the
//! CLI's compact, sealed format), `merge_rqa_parts` streams every part through one
//! `PartMerger` into what `rqa` or `cross_rqa` returns for the whole, bit for bit.

use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict};
use roadchaos_files::{PartFileError, read_rqa_part, read_rqa_part_header, rqa_part_bytes};
use roadchaos_rqa::{PartMerger, partial_cross_rqa, partial_rqa};
use serde_json::{Map, json};

use crate::analysis::{analysis_dict, call, check_windows};
use crate::input::points;
use crate::options::embedding;
use crate::run::{Failure, bad, interruptible};

/// Who made a part, in its header.
const MADE_BY: &str = "roadchaos Python rqa_part";

/// Part `part` of `parts` of the analysis of `x` (against `y` for a cross-recurrence), as the
/// bytes of a part file that `merge_rqa_parts` reads.
#[pyfunction]
#[pyo3(signature = (x, part, parts, y = None, **options))]
pub(crate) fn rqa_part<'py>(
    py: Python<'py>,
    x: &Bound<'py, PyAny>,
    part: usize,
    parts: usize,
    y: Option<&Bound<'py, PyAny>>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyBytes>> {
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
    let mut header = Map::new();
    header.insert("made_by".into(), json!(MADE_BY));
    Ok(PyBytes::new(py, &rqa_part_bytes(header, &p)))
}

/// The analysis of the whole matrix from the bytes of all its parts (in any order): what
/// `rqa` (or `cross_rqa`) returns. The parts are decoded one at a time, in band order, with
/// the GIL released.
#[pyfunction]
pub(crate) fn merge_rqa_parts<'py>(
    py: Python<'py>,
    parts: Vec<Vec<u8>>,
) -> PyResult<Bound<'py, PyDict>> {
    let damaged = |i: usize, e: PartFileError| Failure::Value(format!("parts=[{i}]: {e}"));
    // band order from the headers' layouts (an unreadable index sorts last, to be refused)
    let mut order = Vec::with_capacity(parts.len());
    for (i, bytes) in parts.iter().enumerate() {
        let head = read_rqa_part_header(&bytes[..]).map_err(|e| damaged(i, e))?;
        order.push((head["layout"]["part"].as_u64().unwrap_or(u64::MAX), i));
    }
    order.sort_unstable();
    let Some(&(_, first)) = order.first() else {
        return Err(bad("parts", "[]", "at least one part"));
    };
    let (a, symmetric) = interruptible(py, None, |_| {
        let read = |i: usize| {
            read_rqa_part(&parts[i])
                .map(|(_, p)| p)
                .map_err(|e| damaged(i, e))
        };
        let first = read(first)?;
        let mut merger = PartMerger::new(&first)?;
        for &(_, i) in &order[1..] {
            merger.add(&read(i)?)?;
        }
        Ok((merger.finish()?, first.symmetric))
    })?;
    analysis_dict(py, a, !symmetric)
}
