//! `recurrence_network`: the points of a series as nodes, its recurrences as links, and the
//! network's measures (`roadchaos rqa --network`: the same settings, numbers and names).

use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::{PyAnyMethods, PyDict, PyDictMethods};
use roadchaos_files::{NetworkResult, json_text};

use crate::input::points;
use crate::options::{Options, THRESHOLD, embedding, settings, threads};
use crate::run::{Failure, interruptible};

/// The recurrence network of `x` under the analysis' settings: its scalar measures by the
/// command line's names, and per node `degree`, `local_clustering` and (with `paths=True`)
/// `betweenness`.
#[pyfunction]
#[pyo3(signature = (x, **options))]
pub(crate) fn recurrence_network<'py>(
    py: Python<'py>,
    x: &Bound<'py, PyAny>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut o = Options::new("recurrence_network", options);
    let s = settings(&mut o, THRESHOLD)?;
    let threads = threads(&mut o)?;
    let e = embedding(&mut o)?;
    let paths = o.flag("paths")?;
    let max_bytes: u64 = o.or("max_bytes", "an integer >= 0", 1 << 31)?;
    o.finish()?;
    let p = points("x", x, e)?;
    let r = interruptible(py, threads, |progress| {
        let network = roadchaos_rqa::recurrence_network(&p, &s, Some(max_bytes), progress)
            .map_err(|e| match Failure::from(e) {
                Failure::Memory(m) => Failure::Memory(format!("{m}: max_bytes={max_bytes}")),
                f => f,
            })?;
        Ok(NetworkResult::new(network, paths))
    })?;
    let json = py.import("json")?;
    let d: Bound<'py, PyDict> = json
        .call_method1("loads", (json_text(&r.to_json()),))?
        .cast_into()?;
    let g = r.graph();
    let degrees: Vec<u64> = (0..g.len()).map(|i| g.degree(i) as u64).collect();
    d.set_item("degree", degrees.into_pyarray(py))?;
    d.set_item(
        "local_clustering",
        r.local_clustering().to_vec().into_pyarray(py),
    )?;
    if let Some(b) = r.betweenness() {
        d.set_item("betweenness", b.to_vec().into_pyarray(py))?;
    }
    Ok(d)
}
