//! `embedding`: a series' delay from its mutual information and its dimension by false nearest
//! neighbours, with the curves they were read from — `roadchaos rqa --delay auto --dim auto`
//! (the same [`EmbeddingSearch`] defaults, the same choice).

use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyDictMethods};
use roadchaos_rqa::{DelayRule, EmbeddingSearch};

use crate::options::Options;
use crate::run::{Failure, bad, interruptible};

/// The embedding of the 1-D series `x`: `delay` given or chosen, then `dim` given or chosen at
/// that delay; the dict holds both and, for each choice, its rule and curve.
#[pyfunction]
#[pyo3(signature = (x, **options))]
pub(crate) fn embedding<'py>(
    py: Python<'py>,
    x: Vec<f64>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut o = Options::new("embedding", options);
    let dim = choice(&mut o, "dim")?;
    let delay = choice(&mut o, "delay")?;
    o.finish()?;
    if let Some(v) = x.iter().find(|v| !v.is_finite()) {
        return Err(bad("x", *v, "every value must be finite"));
    }
    let search = EmbeddingSearch::default();
    let d = PyDict::new(py);
    let delay = match delay {
        Some(t) => t,
        None => {
            let c = interruptible(py, None, |_| search.delay(&x).map_err(Failure::from))?;
            d.set_item(
                "delay_rule",
                match c.rule {
                    DelayRule::MutualInformationMinimum => "mutual-information-minimum",
                    DelayRule::AutocorrelationOneOverE => "autocorrelation-1/e",
                },
            )?;
            d.set_item("mutual_information", c.mutual_information.into_pyarray(py))?;
            d.set_item("autocorrelation", c.autocorrelation.into_pyarray(py))?;
            d.set_item("bins", search.bins)?;
            d.set_item("max_lag", search.max_lag_for(x.len()))?;
            c.delay
        }
    };
    let dim = match dim {
        Some(m) => m,
        None => {
            let c = interruptible(py, None, |_| {
                search.dimension(&x, delay).map_err(Failure::from)
            })?;
            d.set_item("false_neighbours", c.false_neighbours.into_pyarray(py))?;
            d.set_item("false_fraction", search.false_fraction)?;
            d.set_item("search_samples", c.samples)?;
            c.dim
        }
    };
    d.set_item("dim", dim)?;
    d.set_item("delay", delay)?;
    Ok(d)
}

/// Option `key`: a whole number >= 1, or `"auto"` (the default) as `None`.
fn choice(o: &mut Options<'_>, key: &'static str) -> PyResult<Option<usize>> {
    let must_be = "an integer >= 1 or 'auto'";
    if let Ok(Some(v)) = o.get::<usize>(key, must_be) {
        if v == 0 {
            return Err(bad(key, 0, "must be >= 1"));
        }
        return Ok(Some(v));
    }
    match o.get::<String>(key, must_be)? {
        None => Ok(None),
        Some(s) if s == "auto" => Ok(None),
        Some(s) => Err(bad(key, s, format!("must be {must_be}"))),
    }
}
