//! The basins of every attractor (`roadchaos_escape::attractor_basin`, with the minimal fatal
//! shocks and the step-sensitive cells on request) and every basin's share along a path
//! (`fractions_along`), for any `model=`, as `roadchaos basin --attractors`.

use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyDictMethods};

use crate::model::{model, positive, with_model};
use crate::options::Options;
use crate::run::{Failure, bad, interruptible};

/// The stroboscopic map's `max_periods=` (2000) and `tolerance=` (1e-6), as `basin
/// --attractors`.
pub(crate) fn mapping(o: &mut Options<'_>) -> PyResult<roadchaos_escape::Mapping> {
    let defaults = roadchaos_escape::Mapping::default();
    let max_periods: u32 = o.or(
        "max_periods",
        "a whole number of forcing periods",
        defaults.max_periods,
    )?;
    if max_periods == 0 || max_periods > 1_000_000 {
        return Err(bad(
            "max_periods",
            u64::from(max_periods),
            "must lie in (0, 1000000]",
        ));
    }
    Ok(roadchaos_escape::Mapping {
        max_periods,
        tolerance: positive(o, "tolerance", defaults.tolerance)?,
        ..defaults
    })
}

/// The basins of every attractor at forcing `(omega, a)` on the grid `q0 × p0`
/// (`roadchaos_escape::attractor_basin`): each cell's `label` (the attractor's index, the
/// number of attractors where it escapes) as a `len(q0) × len(p0)` array, its `escape_time`
/// (NaN unless it escaped) and `settled_after` (forcing periods), the `attractors` (kind,
/// period, cells, strobe points, λ₁, rotation number), the basin `fractions` with their
/// `standard_errors` (escape last), the basin entropy `S_b`, `S_bb` in boxes of `entropy_box`
/// cells (Daza et al. 2016), the `uncertainty_exponent` α and the Wada test at `wada_radius`
/// cells (`None` where they do not apply), where the rest state goes (`from_rest`); with
/// `check_step` the step-sensitive cells, with `shocks` each attractor's minimal fatal shock.
/// Options as `basin --attractors`: `max_periods`, `tolerance`, `entropy_box`, `wada_radius`,
/// `check_step`, `check_runs`, `shocks`, the model's, `threads`.
#[pyfunction]
#[pyo3(signature = (omega, a, q0, p0, **options))]
pub(crate) fn attractor_basin<'py>(
    py: Python<'py>,
    omega: f64,
    a: f64,
    q0: Vec<f64>,
    p0: Vec<f64>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut o = Options::new("attractor_basin", options);
    let m = model(&mut o)?;
    let mapping = mapping(&mut o)?;
    let (rows, cols) = (q0.len(), p0.len());
    let side = o.count("entropy_box")?.unwrap_or(rows.min(cols).min(5));
    let wada_radius: f64 = o.or("wada_radius", "a distance in cells", 5.0)?;
    if !(wada_radius.is_finite() && wada_radius >= 0.0) {
        return Err(bad(
            "wada_radius",
            wada_radius,
            "must be finite and >= 0 (cells)",
        ));
    }
    let check_step = o.flag("check_step")?;
    let runs = o.count("check_runs")?;
    if runs.is_some() && !check_step {
        return Err(bad(
            "check_runs",
            runs.unwrap_or(0),
            "an option of check_step=True",
        ));
    }
    let runs = runs.unwrap_or(1);
    let max = roadchaos_escape::MAX_CHECK_RUNS as usize;
    if runs == 0 || runs > max {
        return Err(bad(
            "check_runs",
            runs,
            format!("must lie in [1, {max}] (the step divided by 2 to 16)"),
        ));
    }
    let runs = runs as u32;
    let shocks = o.flag("shocks")?;
    let threads = o.count("threads")?;
    o.finish()?;
    let d = PyDict::new(py);
    with_model!(m, osc => {
        let (b, sensitive, shocks) = interruptible(py, threads, |progress| {
            let b = roadchaos_escape::attractor_basin(osc, omega, a, &q0, &p0, &mapping, progress)?;
            let sensitive = match check_step {
                false => None,
                true => Some(roadchaos_escape::final_state_sensitive(osc, &b, runs, progress)?),
            };
            let shocks = match shocks {
                false => None,
                true => Some(fatal_shocks(osc, &b, progress)?),
            };
            Ok::<_, roadchaos_escape::ExperimentError>((b, sensitive, shocks))
        }.map_err(Failure::from))?;
        let grid = |v: Vec<f64>| numpy::ndarray::Array2::from_shape_vec((rows, cols), v).map_err(|e| bad("q0, p0", (rows, cols), e));
        let codes = b.codes();
        let labels: Vec<i64> = codes.iter().map(|&c| c as i64).collect();
        let labels = numpy::ndarray::Array2::from_shape_vec((rows, cols), labels).map_err(|e| bad("q0, p0", (rows, cols), e))?;
        d.set_item("label", labels.into_pyarray(py))?;
        let escape: Vec<f64> = b.labels.iter().map(|l| match l {
            roadchaos_escape::Label::Escaped(t) => *t,
            roadchaos_escape::Label::Attractor(_) => f64::NAN,
        }).collect();
        d.set_item("escape_time", grid(escape)?.into_pyarray(py))?;
        let settled: Vec<f64> = b.settled_after.iter().map(|&s| f64::from(s)).collect();
        d.set_item("settled_after", grid(settled)?.into_pyarray(py))?;
        d.set_item("attractors", attractor_dicts(py, &b.attractors, shocks.as_deref())?)?;
        d.set_item("from_rest", match b.from_rest {
            roadchaos_escape::Label::Attractor(k) => k as usize,
            roadchaos_escape::Label::Escaped(_) => b.attractors.len(),
        })?;
        d.set_item("from_rest_settled_after", b.from_rest_settled_after)?;
        if let Some(sensitive) = sensitive {
            let k = sensitive.iter().filter(|&&x| x).count();
            d.set_item("step_sensitive_share", k as f64 / sensitive.len() as f64)?;
            let grid = numpy::ndarray::Array2::from_shape_vec((rows, cols), sensitive)
                .map_err(|e| bad("q0, p0", (rows, cols), e))?;
            d.set_item("step_sensitive", grid.into_pyarray(py))?;
        }
        let fractions = roadchaos_chaos::basin_fractions(&codes, b.attractors.len() + 1)
            .map_err(|e| bad("q0, p0", (rows, cols), e))?;
        d.set_item("fractions", fractions.iter().map(|f| f.fraction).collect::<Vec<_>>().into_pyarray(py))?;
        d.set_item("standard_errors", fractions.iter().map(|f| f.standard_error).collect::<Vec<_>>().into_pyarray(py))?;
        let s = roadchaos_chaos::basin_entropy(&codes, rows, cols, side)
            .map_err(|e| bad("entropy_box", side, e))?;
        d.set_item("S_b", s.entropy)?;
        d.set_item("S_bb", s.boundary_entropy)?;
        let radii = roadchaos_chaos::uncertainty_radii(rows, cols);
        let u = roadchaos_chaos::uncertainty_exponent(&codes, rows, cols, &radii).ok();
        d.set_item("uncertainty_exponent", u.map(|u| u.alpha))?;
        let w = roadchaos_chaos::wada_merge(&codes, rows, cols, wada_radius).ok();
        d.set_item("wada", w.map(|w| w.wada()))?;
        d.set_item("q0", b.q0.clone().into_pyarray(py))?;
        d.set_item("p0", b.p0.clone().into_pyarray(py))?;
        Ok::<(), PyErr>(())
    })?;
    Ok(d)
}

/// Every basin's share along a path of forcings `(omegas[i], amplitudes[i])`
/// (`roadchaos_escape::fractions_along`): per track (attractors matched from one forcing to the
/// next by the distance of their strobe sets, within `match_distance`, any by default) its
/// `born` and `died` index (`None`: there to the end), its `fraction` at each forcing (NaN
/// where it is not there) and `period` (None where aperiodic or absent); the `escaped` share
/// and the track the rest state goes to (`from_rest`).
#[pyfunction]
#[pyo3(signature = (omegas, amplitudes, q0, p0, **options))]
pub(crate) fn fractions_along<'py>(
    py: Python<'py>,
    omegas: Vec<f64>,
    amplitudes: Vec<f64>,
    q0: Vec<f64>,
    p0: Vec<f64>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut o = Options::new("fractions_along", options);
    let m = model(&mut o)?;
    let mapping = mapping(&mut o)?;
    let distance: f64 = o.or("match_distance", "a distance in state units", f64::INFINITY)?;
    let threads = o.count("threads")?;
    o.finish()?;
    if omegas.len() != amplitudes.len() || omegas.is_empty() {
        return Err(bad(
            "omegas, amplitudes",
            (omegas.len(), amplitudes.len()),
            "one forcing each, at least one",
        ));
    }
    let path: Vec<(f64, f64)> = omegas
        .iter()
        .copied()
        .zip(amplitudes.iter().copied())
        .collect();
    let d = PyDict::new(py);
    with_model!(m, osc => {
        let f = interruptible(py, threads, |progress| {
            roadchaos_escape::fractions_along(osc, &path, &q0, &p0, &mapping, distance, progress).map_err(Failure::from)
        })?;
        let tracks = pyo3::types::PyList::empty(py);
        for t in &f.tracks {
            let td = PyDict::new(py);
            td.set_item("born", t.born)?;
            td.set_item("died", t.died)?;
            let fraction: Vec<f64> = t.states.iter().map(|s| s.as_ref().map_or(f64::NAN, |s| s.fraction)).collect();
            td.set_item("fraction", fraction.into_pyarray(py))?;
            let period: Vec<Option<u32>> = t.states.iter().map(|s| match s.as_ref().map(|s| s.kind) {
                Some(roadchaos_escape::AttractorKind::Periodic(n)) => Some(n),
                _ => None,
            }).collect();
            td.set_item("period", period)?;
            tracks.append(td)?;
        }
        d.set_item("tracks", tracks)?;
        d.set_item("from_rest", f.from_rest.clone())?;
        d.set_item("escaped", f.escaped.clone().into_pyarray(py))?;
        d.set_item("omega", omegas.clone().into_pyarray(py))?;
        d.set_item("a", amplitudes.clone().into_pyarray(py))?;
        Ok::<(), PyErr>(())
    })?;
    Ok(d)
}

/// Each attractor's minimal fatal shock (`None` where every kick up to half the grid's larger
/// span returns), as `basin --attractors --shocks`.
fn fatal_shocks<O, const N: usize, const M: usize>(
    osc: &O,
    b: &roadchaos_escape::AttractorBasin<N>,
    progress: &roadchaos_escape::Progress,
) -> Result<Vec<Option<roadchaos_escape::FatalShock<N>>>, roadchaos_escape::ExperimentError>
where
    O: roadchaos_escape::Oscillator<N, M>,
{
    let span = |v: &[f64]| (v[v.len() - 1] - v[0]).abs();
    let search = roadchaos_escape::ShockSearch {
        largest: 0.5 * span(&b.q0).max(span(&b.p0)),
        ..roadchaos_escape::ShockSearch::default()
    };
    (0..b.attractors.len())
        .map(|k| roadchaos_escape::minimal_fatal_shock(osc, b, k, &search, progress))
        .collect()
}

/// The attractors as dicts (kind, period, cells, strobe points, λ₁, rotation number, and the
/// minimal fatal shock where `shocks` has them).
pub(crate) fn attractor_dicts<'py, const N: usize>(
    py: Python<'py>,
    found: &[roadchaos_escape::Attractor<N>],
    shocks: Option<&[Option<roadchaos_escape::FatalShock<N>>]>,
) -> PyResult<Bound<'py, pyo3::types::PyList>> {
    let attractors = pyo3::types::PyList::empty(py);
    for at in found {
        let a = PyDict::new(py);
        let (kind, period) = match at.kind {
            roadchaos_escape::AttractorKind::Periodic(n) => ("periodic", Some(n)),
            roadchaos_escape::AttractorKind::Aperiodic => ("aperiodic", None),
        };
        a.set_item("kind", kind)?;
        a.set_item("period", period)?;
        a.set_item("cells", at.cells)?;
        let flat: Vec<f64> = at.points.iter().flatten().copied().collect();
        let points =
            numpy::ndarray::Array2::from_shape_vec((at.points.len(), at.points[0].len()), flat)
                .map_err(|e| bad("points", at.points.len(), e))?;
        a.set_item("points", points.into_pyarray(py))?;
        a.set_item("lyapunov", at.lyapunov)?;
        a.set_item("rotation", at.rotation)?;
        if let Some(shocks) = shocks {
            a.set_item(
                "fatal_shock",
                match &shocks[attractors.len()] {
                    None => None,
                    Some(s) => {
                        let to = match s.to {
                            Some(roadchaos_escape::Label::Attractor(k)) => Some(k as usize),
                            Some(roadchaos_escape::Label::Escaped(_)) => Some(found.len()),
                            None => None,
                        };
                        let shock = PyDict::new(py);
                        shock.set_item("size", s.size)?;
                        shock.set_item("kick", s.kick)?;
                        shock.set_item("from", s.from.to_vec().into_pyarray(py))?;
                        shock.set_item("to", to)?;
                        Some(shock)
                    }
                },
            )?;
        }
        attractors.append(a)?;
    }
    Ok(attractors)
}
