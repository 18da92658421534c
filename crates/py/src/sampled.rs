//! `sampled_basin`: the basins of every attractor from random initial states, uniform in a
//! rectangle (`roadchaos_escape::sampled_basin`), as `roadchaos basin --attractors --samples`
//! (the same states for the same seed, the same labels and table).

use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyDictMethods};
use roadchaos_escape::{Label, Oscillator, RandomStates};
use roadchaos_files::sampled_label_table;

use crate::attractors::{attractor_dicts, mapping};
use crate::model::{model, with_model};
use crate::options::Options;
use crate::run::{Failure, bad, interruptible};
use crate::tables::table;

/// The basins of every attractor at forcing `(omega, a)` from `samples` random states in
/// `q_range × p_range` (seeded by `seed`): `states` (the command line's label table as
/// columns: each state, its label and code, escape time, periods to settle), `attractors`,
/// `fractions` and `standard_errors` (binomial; escape last), `from_rest`.
#[pyfunction]
#[pyo3(signature = (omega, a, q_range, p_range, samples, **options))]
pub(crate) fn sampled_basin<'py>(
    py: Python<'py>,
    omega: f64,
    a: f64,
    q_range: (f64, f64),
    p_range: (f64, f64),
    samples: usize,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut o = Options::new("sampled_basin", options);
    let m = model(&mut o)?;
    let mapping = mapping(&mut o)?;
    let seed: u64 = o.or("seed", "an integer >= 0", 1)?;
    let threads = o.count("threads")?;
    o.finish()?;
    if !(omega.is_finite() && omega > 0.0) {
        return Err(bad("omega", omega, "must be finite and > 0"));
    }
    if !a.is_finite() {
        return Err(bad("a", a, "must be finite"));
    }
    let random = RandomStates {
        q: q_range,
        p: p_range,
        samples,
        seed,
    };
    random.check().map_err(|e| bad("samples", samples, e))?;
    let d = PyDict::new(py);
    with_model!(m, osc => {
        let s = interruptible(py, threads, |progress| {
            roadchaos_escape::sampled_basin(osc, omega, a, &random, &mapping, progress)
                .map_err(Failure::from)
        })?;
        let (q, p) = names(osc);
        d.set_item("states", table(py, &sampled_label_table(&s, &q, &p))?)?;
        d.set_item("attractors", attractor_dicts(py, &s.attractors, None)?)?;
        let codes = s.codes();
        let f = roadchaos_chaos::basin_fractions(&codes, s.attractors.len() + 1)
            .map_err(|e| bad("samples", samples, e))?;
        d.set_item("fractions", f.iter().map(|f| f.fraction).collect::<Vec<_>>().into_pyarray(py))?;
        d.set_item("standard_errors", f.iter().map(|f| f.standard_error).collect::<Vec<_>>().into_pyarray(py))?;
        d.set_item("from_rest", match s.from_rest {
            Label::Attractor(k) => k as usize,
            Label::Escaped(_) => s.attractors.len(),
        })?;
        d.set_item("from_rest_settled_after", s.from_rest_settled_after)?;
        Ok::<(), PyErr>(())
    })?;
    Ok(d)
}

/// The headers of the two coordinates a basin varies (the well coordinate and its rate, their
/// names without units and a 0: `y0`, `v0`), as the command line's `basin` names them.
fn names<O: Oscillator<N, M>, const N: usize, const M: usize>(osc: &O) -> (String, String) {
    let bare = |k: usize| {
        let n = osc.component_names()[k];
        format!("{}0", n.split(" [").next().unwrap_or(n))
    };
    (bare(0), bare(1))
}
