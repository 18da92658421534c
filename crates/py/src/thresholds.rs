//! `rqa_thresholds`: every measure at several thresholds from one sweep over the pairs, of
//! auto or cross recurrence (`cross=`), as a table with one row per threshold.

use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyDictMethods};
use roadchaos_rqa::{Analysis, Threshold, thresholds_memory_estimate};

use crate::analysis::{check_windows, put_measure_columns};
use crate::input::points;
use crate::options::{Options, THRESHOLD, embedding, norm, settings_of, threads, thresholds};
use crate::run::{Failure, interruptible};

/// Every measure of `x` (against `cross=`: cross recurrence) at each threshold of the one
/// rule given as a sequence (`eps=`, `eps_std=`, `eps_diameter=`, `rr=`), in one sweep.
#[pyfunction]
#[pyo3(signature = (x, **options))]
pub(crate) fn rqa_thresholds<'py>(
    py: Python<'py>,
    x: &Bound<'py, PyAny>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut o = Options::new("rqa_thresholds", options);
    let norm = norm(&mut o, "norm")?;
    let rules = thresholds(&mut o, THRESHOLD)?;
    let s = settings_of(&mut o, norm, rules[0])?;
    let e = embedding(&mut o)?;
    let t = threads(&mut o)?;
    let cross: Option<Bound<'py, PyAny>> = o.get("cross", "an array")?;
    let max_bytes: u64 = o.or("max_bytes", "an integer >= 0", 1 << 31)?;
    o.finish()?;
    let p = points("x", x, e)?;
    let y = cross.map(|y| points("cross", &y, e)).transpose()?;
    let cols = y.as_ref().map_or(p.len(), |y| y.len());
    check_windows(&s, p.len().min(cols))?;
    let n = p.len().max(cols);
    let workers = t.unwrap_or_else(rayon::current_num_threads);
    let results = 8 * (3 * (n as u64 + 1) + (p.len() + cols) as u64) * rules.len() as u64;
    let bytes = thresholds_memory_estimate(n, rules.len(), workers).saturating_add(results);
    if bytes > max_bytes {
        return Err(Failure::Memory(format!(
            "{} thresholds over a {} x {cols} matrix need about {bytes} bytes, more than max_bytes={max_bytes}",
            rules.len(),
            p.len()
        ))
        .into());
    }
    let (norm, conv) = (s.norm, &s.conventions);
    let analyses = interruptible(py, t, |progress| {
        match &y {
            None => roadchaos_rqa::rqa_thresholds(&p, norm, conv, &rules, progress),
            Some(y) => roadchaos_rqa::cross_rqa_thresholds(&p, y, norm, conv, &rules, progress),
        }
        .map_err(Failure::from)
    })?;
    table(py, &rules, &analyses)
}

/// The rows as columns: the rule's value where ε is relative to the data (`fraction_of_std`,
/// `fraction_of_diameter`, `target_rr`, as the command line's table), `epsilon`,
/// `recurrences`, `cells` and every measure.
fn table<'py>(
    py: Python<'py>,
    rules: &[Threshold],
    analyses: &[Analysis],
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let lead = match rules[0] {
        Threshold::Fixed(_) => None,
        Threshold::FractionOfStd(_) => Some("fraction_of_std"),
        Threshold::FractionOfDiameter(_) => Some("fraction_of_diameter"),
        Threshold::RecurrenceRate(_) => Some("target_rr"),
    };
    if let Some(name) = lead {
        let values: Vec<f64> = rules
            .iter()
            .map(|r| match *r {
                Threshold::Fixed(v)
                | Threshold::FractionOfStd(v)
                | Threshold::FractionOfDiameter(v)
                | Threshold::RecurrenceRate(v) => v,
            })
            .collect();
        d.set_item(name, values.into_pyarray(py))?;
    }
    let column = |f: &dyn Fn(&Analysis) -> u64| -> Vec<u64> { analyses.iter().map(f).collect() };
    let eps: Vec<f64> = analyses.iter().map(|a| a.epsilon).collect();
    d.set_item("epsilon", eps.into_pyarray(py))?;
    d.set_item("recurrences", column(&|a| a.recurrences).into_pyarray(py))?;
    d.set_item("cells", column(&|a| a.cells).into_pyarray(py))?;
    put_measure_columns(py, &d, &analyses.iter().collect::<Vec<_>>())?;
    Ok(d)
}
