//! The RQA functions: `rqa`, `cross_rqa`, `joint_rqa`, `windowed_rqa`, `recurrence_rates`,
//! `epsilon_for_recurrence_rate`, `recurrence_matrix`. Each reads its arrays and options with
//! the GIL held, then computes without it ([`interruptible`]), then builds its result.

use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyDictMethods};
use roadchaos_rqa::{
    Analysis, Engine, Measures, Points, Settings, cross_recurrence_matrix, joint_recurrence_matrix,
    memory_estimate, recurrence_matrix as matrix_of,
};

use roadchaos_files::tau_recurrence_table;

use crate::input::points;
use crate::options::{Options, THRESHOLD, embedding, engine, norm, profile, settings, threads};
use crate::run::{Failure, bad, interruptible};
use crate::tables::table;

/// The measures that are counts (longest lines, NMPRT): Python ints, the rest floats.
const COUNTS: [&str; 4] = ["Lmax", "Vmax", "NMPRT", "Wmax"];

/// The options every analysis reads, and its points.
pub(crate) struct Call<'py> {
    pub(crate) options: Options<'py>,
    pub(crate) settings: Settings,
    pub(crate) engine: Engine,
    pub(crate) threads: Option<usize>,
}

pub(crate) fn call<'py>(
    function: &'static str,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Call<'py>> {
    let mut o = Options::new(function, options);
    let settings = settings(&mut o, THRESHOLD)?;
    let engine = engine(&mut o)?;
    let threads = threads(&mut o)?;
    Ok(Call {
        options: o,
        settings,
        engine,
        threads,
    })
}

/// [`call`] with `skeleton=` (and its `max_bytes=`, by default 2³¹): `Some(max_bytes)` for a
/// skeleton, where `engine=` does not apply.
fn skeleton_call<'py>(
    function: &'static str,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<(Call<'py>, Option<Option<u64>>)> {
    let engine_given = match options {
        Some(d) => d.contains("engine")?,
        None => false,
    };
    let mut c = call(function, options)?;
    if !c.options.flag("skeleton")? {
        return Ok((c, None));
    }
    if engine_given {
        let engine = match c.engine {
            Engine::Dense => "dense",
            Engine::MatrixFree => "matrix-free",
        };
        let why = "does not apply with skeleton=True (the skeleton is found on the dense matrix)";
        return Err(bad("engine", engine, why));
    }
    let max_bytes = c.options.or("max_bytes", "an integer >= 0", 1 << 31)?;
    Ok((c, Some(Some(max_bytes))))
}

/// Theiler windows that leave no cell of an `n × n` matrix are refused (as `roadchaos rqa`
/// does), not answered with zeros.
pub(crate) fn check_windows(s: &Settings, n: usize) -> PyResult<()> {
    let c = &s.conventions;
    for (key, w) in [
        ("theiler_rr", c.theiler_rr),
        ("theiler_diagonal", c.theiler_diagonal),
        ("theiler_vertical", c.theiler_vertical),
    ] {
        if w > 0 && w >= n {
            return Err(bad(
                key,
                w,
                format!("it leaves no cell of the {n} x {n} matrix (it must be < N = {n})"),
            ));
        }
    }
    Ok(())
}

/// Every measure by its name ([`Measures::NAMES`]) into `d`.
pub(crate) fn put_measures(d: &Bound<'_, PyDict>, m: &Measures) -> PyResult<()> {
    for (name, value) in Measures::NAMES.iter().zip(m.values()) {
        if COUNTS.contains(name) {
            d.set_item(*name, value as u64)?;
        } else {
            d.set_item(*name, value)?;
        }
    }
    Ok(())
}

/// An analysis as a dict: every measure by name, `epsilon`, `rows`, `cols`, `recurrences`,
/// `cells`, `histograms` (`diagonal`, `vertical`, `white`: uint64 arrays indexed by line
/// length; `loi_line`: whether `diagonal` counts the LOI as a line of length N), and `RR_tau`
/// (the command line's `--rr-tau` table: every diagonal with `all_diagonals`, else τ ≥ 0).
pub(crate) fn analysis_dict<'py>(
    py: Python<'py>,
    a: Analysis,
    all_diagonals: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item(
        "RR_tau",
        table(py, &tau_recurrence_table(&a, all_diagonals))?,
    )?;
    put_measures(&d, &a.measures)?;
    d.set_item("epsilon", a.epsilon)?;
    d.set_item("rows", a.rows)?;
    d.set_item("cols", a.cols)?;
    d.set_item("recurrences", a.recurrences)?;
    d.set_item("cells", a.cells)?;
    let h = PyDict::new(py);
    h.set_item("loi_line", a.histograms.loi_line)?;
    h.set_item("diagonal", a.histograms.diagonal.into_pyarray(py))?;
    h.set_item("vertical", a.histograms.vertical.into_pyarray(py))?;
    h.set_item("white", a.histograms.white.into_pyarray(py))?;
    d.set_item("histograms", h)?;
    Ok(d)
}

/// Recurrence quantification analysis of one series (auto-recurrence).
#[pyfunction]
#[pyo3(signature = (x, **options))]
pub(crate) fn rqa<'py>(
    py: Python<'py>,
    x: &Bound<'py, PyAny>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let (mut c, skeleton) = skeleton_call("rqa", options)?;
    let e = embedding(&mut c.options)?;
    c.options.finish()?;
    let p = points("x", x, e)?;
    check_windows(&c.settings, p.len())?;
    let a = interruptible(py, c.threads, |progress| {
        match skeleton {
            Some(max) => roadchaos_rqa::skeleton_rqa(&p, &c.settings, max, progress),
            None => roadchaos_rqa::rqa(&p, &c.settings, c.engine, progress),
        }
        .map_err(Failure::from)
    })?;
    analysis_dict(py, a, false)
}

/// Cross-recurrence analysis of `x` (rows) against `y` (columns), embedded alike.
#[pyfunction]
#[pyo3(signature = (x, y, **options))]
pub(crate) fn cross_rqa<'py>(
    py: Python<'py>,
    x: &Bound<'py, PyAny>,
    y: &Bound<'py, PyAny>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut c = call("cross_rqa", options)?;
    let e = embedding(&mut c.options)?;
    c.options.finish()?;
    let (px, py_) = (points("x", x, e)?, points("y", y, e)?);
    check_windows(&c.settings, px.len().min(py_.len()))?;
    let a = interruptible(py, c.threads, |progress| {
        roadchaos_rqa::cross_rqa(&px, &py_, &c.settings, c.engine, progress).map_err(Failure::from)
    })?;
    analysis_dict(py, a, true)
}

/// Joint-recurrence analysis of two equally long series, each with its own ε by the same rule.
#[pyfunction]
#[pyo3(signature = (x, y, **options))]
pub(crate) fn joint_rqa<'py>(
    py: Python<'py>,
    x: &Bound<'py, PyAny>,
    y: &Bound<'py, PyAny>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let (mut c, skeleton) = skeleton_call("joint_rqa", options)?;
    let e = embedding(&mut c.options)?;
    c.options.finish()?;
    let (px, py_) = (points("x", x, e)?, points("y", y, e)?);
    check_windows(&c.settings, px.len())?;
    let s = &c.settings;
    let a = interruptible(py, c.threads, |progress| {
        match skeleton {
            Some(max) => roadchaos_rqa::skeleton_joint_rqa(&px, s, &py_, s, max, progress),
            None => roadchaos_rqa::joint_rqa(&px, s, &py_, s, c.engine, progress),
        }
        .map_err(Failure::from)
    })?;
    analysis_dict(py, a, true)
}

/// RQA in windows of `window` points, `step` apart (of the cross or joint recurrence with the
/// series of `cross=` or `joint=`): a dict of columns (`start`, `end`, `epsilon`,
/// `recurrences`, `cells` and every measure), one entry per window.
#[pyfunction]
#[pyo3(signature = (x, window, step, **options))]
pub(crate) fn windowed_rqa<'py>(
    py: Python<'py>,
    x: &Bound<'py, PyAny>,
    window: usize,
    step: usize,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut c = call("windowed_rqa", options)?;
    let e = embedding(&mut c.options)?;
    let cross: Option<Bound<'py, PyAny>> = c.options.get("cross", "an array")?;
    let joint: Option<Bound<'py, PyAny>> = c.options.get("joint", "an array")?;
    c.options.finish()?;
    if window < 2 || step == 0 {
        return Err(bad(
            "window, step",
            (window, step),
            "a window holds at least 2 points and the step is >= 1",
        ));
    }
    let p = points("x", x, e)?;
    let second = match (&cross, &joint) {
        (Some(_), Some(_)) => return Err(bad("cross, joint", "both", "give one of them")),
        (Some(y), None) | (None, Some(y)) => Some(points(
            if cross.is_some() { "cross" } else { "joint" },
            y,
            e,
        )?),
        (None, None) => None,
    };
    check_windows(&c.settings, window)?;
    let (s, engine, is_cross) = (&c.settings, c.engine, cross.is_some());
    let windows = interruptible(py, c.threads, |progress| {
        match (&second, is_cross) {
            (Some(y), true) => {
                roadchaos_rqa::windowed_cross_rqa(&p, y, s, window, step, engine, progress)
            }
            (Some(y), false) => {
                roadchaos_rqa::windowed_joint_rqa(&p, y, (s, s), window, step, engine, progress)
            }
            (None, _) => roadchaos_rqa::windowed_rqa(&p, s, window, step, engine, progress),
        }
        .map_err(Failure::from)
    })?;
    let d = PyDict::new(py);
    let column =
        |f: &dyn Fn(&roadchaos_rqa::Window) -> u64| -> Vec<u64> { windows.iter().map(f).collect() };
    d.set_item("start", column(&|w| w.start as u64).into_pyarray(py))?;
    d.set_item(
        "end",
        column(&|w| (w.start + window) as u64).into_pyarray(py),
    )?;
    let eps: Vec<f64> = windows.iter().map(|w| w.analysis.epsilon).collect();
    d.set_item("epsilon", eps.into_pyarray(py))?;
    d.set_item(
        "recurrences",
        column(&|w| w.analysis.recurrences).into_pyarray(py),
    )?;
    d.set_item("cells", column(&|w| w.analysis.cells).into_pyarray(py))?;
    let analyses: Vec<&Analysis> = windows.iter().map(|w| &w.analysis).collect();
    put_measure_columns(py, &d, &analyses)?;
    Ok(d)
}

/// Every measure of `analyses` as a column into `d` (the counts as uint64).
pub(crate) fn put_measure_columns(
    py: Python<'_>,
    d: &Bound<'_, PyDict>,
    analyses: &[&Analysis],
) -> PyResult<()> {
    for (k, name) in Measures::NAMES.iter().enumerate() {
        let values = analyses.iter().map(|a| a.measures.values()[k]);
        if COUNTS.contains(name) {
            let v: Vec<u64> = values.map(|v| v as u64).collect();
            d.set_item(*name, v.into_pyarray(py))?;
        } else {
            let v: Vec<f64> = values.collect();
            d.set_item(*name, v.into_pyarray(py))?;
        }
    }
    Ok(())
}

/// The recurrence rate at each threshold of `eps`, in one pass over the pairs (the norm, the
/// comparison and the Theiler window of the RR apply).
#[pyfunction]
#[pyo3(signature = (x, eps, **options))]
pub(crate) fn recurrence_rates<'py>(
    py: Python<'py>,
    x: &Bound<'py, PyAny>,
    eps: Vec<f64>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let mut o = Options::new("recurrence_rates", options);
    let e = embedding(&mut o)?;
    let n = norm(&mut o, "norm")?;
    let conv = conventions_only(&mut o)?;
    let t = threads(&mut o)?;
    o.finish()?;
    if let Some(bad_eps) = eps.iter().find(|e| !(e.is_finite() && **e > 0.0)) {
        return Err(bad(
            "eps",
            *bad_eps,
            "every threshold must be finite and > 0",
        ));
    }
    let p = points("x", x, e)?;
    let rates = interruptible(py, t, |progress| {
        roadchaos_rqa::recurrence_rates(&p, n, &eps, &conv, progress).map_err(Failure::from)
    })?;
    Ok(rates.into_pyarray(py))
}

/// The conventions of `profile`, `theiler_rr` and `strict` (what RR depends on), without a
/// threshold.
fn conventions_only(o: &mut Options<'_>) -> PyResult<roadchaos_rqa::Conventions> {
    let mut c = profile(o)?.conventions();
    if let Some(w) = o.count("theiler")? {
        c.theiler_rr = w;
    }
    c.theiler_rr = o.count("theiler_rr")?.unwrap_or(c.theiler_rr);
    if o.flag("strict")? {
        c.comparison = roadchaos_rqa::Comparison::Less;
    }
    Ok(c)
}

/// The smallest ε whose recurrence rate is at least `rr`, found exactly.
#[pyfunction]
#[pyo3(signature = (x, rr, **options))]
pub(crate) fn epsilon_for_recurrence_rate<'py>(
    py: Python<'py>,
    x: &Bound<'py, PyAny>,
    rr: f64,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<f64> {
    let mut o = Options::new("epsilon_for_recurrence_rate", options);
    let e = embedding(&mut o)?;
    let n = norm(&mut o, "norm")?;
    let conv = conventions_only(&mut o)?;
    let t = threads(&mut o)?;
    o.finish()?;
    if !(rr > 0.0 && rr <= 1.0) {
        return Err(bad("rr", rr, "must be in (0, 1]"));
    }
    let p = points("x", x, e)?;
    interruptible(py, t, |progress| {
        roadchaos_rqa::epsilon_for_recurrence_rate(&p, n, rr, &conv, progress)
            .map_err(Failure::from)
    })
}

/// The recurrence matrix (auto, or cross with `y`; `joint=True`: joint with `y`) as a boolean
/// `rows × cols` array, or with `packed=True` as `numpy.packbits(R, axis=1)` would pack it
/// (uint8, `⌈cols/8⌉` per row, the first column in the high bit); and its ε. Refused above
/// `max_bytes` (default 2³⁰) of matrix.
#[pyfunction]
#[pyo3(signature = (x, y=None, **options))]
pub(crate) fn recurrence_matrix<'py>(
    py: Python<'py>,
    x: &Bound<'py, PyAny>,
    y: Option<&Bound<'py, PyAny>>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<(Bound<'py, PyAny>, f64)> {
    let mut c = call("recurrence_matrix", options)?;
    let e = embedding(&mut c.options)?;
    let packed = c.options.flag("packed")?;
    let joint = c.options.flag("joint")?;
    let max_bytes: u64 = c.options.or("max_bytes", "an integer >= 0", 1 << 30)?;
    c.options.finish()?;
    let px = points("x", x, e)?;
    let py_: Option<Points> = y.map(|y| points("y", y, e)).transpose()?;
    if joint && py_.is_none() {
        return Err(bad(
            "joint",
            true,
            "a joint matrix needs the second series y",
        ));
    }
    let (rows, cols) = (px.len(), py_.as_ref().map_or(px.len(), Points::len));
    let bytes = (rows as u64).saturating_mul(cols as u64) / if packed { 8 } else { 1 };
    if bytes > max_bytes {
        return Err(PyErr::from(Failure::Memory(format!(
            "a {rows} x {cols} recurrence matrix needs {bytes} bytes, more than max_bytes={max_bytes} (raise it, or use rqa(), which never stores the matrix: {} bytes)",
            memory_estimate(rows.max(cols), Engine::MatrixFree)
        ))));
    }
    let s = c.settings;
    let (m, eps) = interruptible(py, c.threads, |_| {
        match (&py_, joint) {
            (None, _) => matrix_of(&px, &s),
            (Some(q), false) => cross_recurrence_matrix(&px, q, &s),
            (Some(q), true) => joint_recurrence_matrix(&px, &s, q, &s),
        }
        .map_err(Failure::from)
    })?;
    let array = if packed {
        let width = cols.div_ceil(8);
        let mut bytes = vec![0u8; rows * width];
        for i in 0..rows {
            for j in 0..cols {
                if m.get(i, j) {
                    bytes[i * width + j / 8] |= 0x80 >> (j % 8);
                }
            }
        }
        numpy::ndarray::Array2::from_shape_vec((rows, width), bytes)
            .expect("rows × width bytes")
            .into_pyarray(py)
            .into_any()
    } else {
        let cells: Vec<bool> = (0..rows)
            .flat_map(|i| (0..cols).map(move |j| (i, j)))
            .map(|(i, j)| m.get(i, j))
            .collect();
        let a: Bound<'py, PyArray2<bool>> =
            numpy::ndarray::Array2::from_shape_vec((rows, cols), cells)
                .expect("rows × cols cells")
                .into_pyarray(py);
        a.into_any()
    };
    Ok((array, eps))
}
