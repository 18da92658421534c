//! The experiments of `roadchaos-escape` on the paper's quarter car or the Helmholtz-Thompson
//! oscillator (`model=`, as `roadchaos simulate|sweep|basin --model`), and the Melnikov
//! critical amplitudes. Tables come back as dicts of 1-D NumPy arrays, one per column ("no
//! value" is NaN in a float column; the Python layer turns a dict into a `pandas.DataFrame`
//! on request).

use numpy::{IntoPyArray, PyArray1};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyDictMethods};
use roadchaos_chaos::{LyapunovSettings, lyapunov_spectrum};
use roadchaos_escape::{
    Oscillator, RunLength, Sampling, Settling, Solver, SweepPoint, simulate_cancellable,
};
use roadchaos_model::{Variant, presets};

use crate::model::{model, positive, with_model, with_sizes};
use crate::options::Options;
use crate::run::{Failure, bad, interruptible};

/// The most samples `simulate` returns (as the command line: about 2 GB of CSV there).
const MAX_SAMPLES: f64 = 2e7;

/// A float column with NaN where the value does not exist.
fn column<'py>(py: Python<'py>, v: impl Iterator<Item = Option<f64>>) -> Bound<'py, PyArray1<f64>> {
    v.map(|x| x.unwrap_or(f64::NAN))
        .collect::<Vec<f64>>()
        .into_pyarray(py)
}

/// One trajectory at forcing `(omega, a)`, sampled every `dt` after `transient` for
/// `duration`, stopped by the escape: `t` and each state component (by the model's names),
/// `escaped_at` (None if it stayed), `steps` (accepted steps) and `initial`.
#[pyfunction]
#[pyo3(signature = (omega, a, **options))]
pub(crate) fn simulate_py<'py>(
    py: Python<'py>,
    omega: f64,
    a: f64,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut o = Options::new("simulate", options);
    let m = model(&mut o)?;
    let initial: Option<Vec<f64>> = o.get("initial", "a sequence of numbers")?;
    let steady = o.flag("steady")?;
    let solver = match o.choice("solver", &["dop853", "dopri5", "rk4"], 0)? {
        0 => Solver::Dop853 {
            rtol: positive(&mut o, "rtol", 1e-10)?,
            atol: positive(&mut o, "atol", 1e-12)?,
        },
        1 => Solver::Dopri5 {
            rtol: positive(&mut o, "rtol", 1e-10)?,
            atol: positive(&mut o, "atol", 1e-12)?,
        },
        _ => Solver::Rk4 {
            step: positive(&mut o, "step", 1e-3)?,
        },
    };
    let dt = positive(&mut o, "dt", 0.00418)?;
    let duration = positive(&mut o, "duration", 100.0)?;
    let transient: f64 = o.or("transient", "a number", 0.0)?;
    let spectrum = o.flag("spectrum")?;
    o.finish()?;
    let rtol = match solver {
        Solver::Dop853 { rtol, .. } | Solver::Dopri5 { rtol, .. } => Some(rtol),
        Solver::Rk4 { .. } => None,
    };
    if spectrum && rtol.is_none() {
        return Err(bad(
            "spectrum",
            true,
            "the variational equations are integrated by DOP853 at rtol; give solver='dop853' or 'dopri5'",
        ));
    }
    if !(omega.is_finite() && omega > 0.0) {
        return Err(bad("omega", omega, "must be finite and > 0"));
    }
    if !a.is_finite() {
        return Err(bad("a", a, "must be finite"));
    }
    if !(transient.is_finite() && transient >= 0.0) {
        return Err(bad("transient", transient, "must be finite and >= 0"));
    }
    if steady && initial.is_some() {
        return Err(bad("steady", true, "give either initial= or steady=True"));
    }
    let samples = (duration / dt).floor() + 1.0;
    if samples > MAX_SAMPLES {
        return Err(bad(
            "duration",
            duration,
            format!(
                "/ dt={dt} is {samples:.3e} samples, more than {MAX_SAMPLES:.0e}; sample less often"
            ),
        ));
    }
    let sampling = Sampling {
        discard: transient,
        record: duration,
        dt,
    };
    with_model!(m, osc => {
        let start = match (&initial, steady) {
            (_, true) => osc.basin_state(omega, a, 0.0, 0.0),
            (None, false) => osc.rest(),
            (Some(v), false) => v.clone().try_into().map_err(|v: Vec<f64>| {
                bad("initial", &v, format!(
                    "{} components, the model has {} ({})",
                    v.len(),
                    osc.rest().len(),
                    osc.component_names().join(", ")
                ))
            })?,
        };
        let run = interruptible(py, None, |progress| {
            simulate_cancellable(osc, omega, a, start, &sampling, solver, progress)
                .map_err(Failure::from)
        })?;
        let d = PyDict::new(py);
        let t: Vec<f64> = run.samples.iter().map(|s| s.0).collect();
        d.set_item("t", t.into_pyarray(py))?;
        for (k, name) in osc.component_names().iter().enumerate() {
            let c: Vec<f64> = run.samples.iter().map(|s| s.1[k]).collect();
            d.set_item(*name, c.into_pyarray(py))?;
        }
        d.set_item("escaped_at", run.escaped_at)?;
        d.set_item("steps", run.steps)?;
        d.set_item("initial", start.to_vec())?;
        Ok::<_, PyErr>((d, start.to_vec(), run.escaped_at.is_none()))
    })
    .and_then(|(d, start, stayed)| {
        if let (true, Some(rtol)) = (spectrum, rtol) {
            let at = Forcing {
                omega,
                a,
                transient,
                duration,
                rtol,
            };
            let s = if stayed {
                Some(with_sizes!(m, spectrum_of(py, &at, &start))?)
            } else {
                None
            };
            d.set_item("lyapunov_spectrum", s)?;
        }
        Ok(d)
    })
}

/// Where and how long `simulate(spectrum=True)` averages the Lyapunov spectrum.
struct Forcing {
    omega: f64,
    a: f64,
    transient: f64,
    duration: f64,
    rtol: f64,
}

/// The Lyapunov spectrum of the orbit from `start` (as `roadchaos simulate --spectrum`): a
/// dict of `exponents` (1/time, largest first), `kaplan_yorke_dimension`, `sum` and
/// `averaged_over` (time).
fn spectrum_of<'py, O, const N: usize, const M: usize, const A: usize>(
    osc: &O,
    py: Python<'py>,
    at: &Forcing,
    start: &[f64],
) -> PyResult<Bound<'py, PyDict>>
where
    O: Oscillator<N, M>,
{
    let settings =
        LyapunovSettings::per_forcing_period(at.transient, at.duration, at.omega, at.rtol);
    let initial: [f64; N] = start
        .try_into()
        .map_err(|_| bad("initial", start.len(), "components of the model's state"))?;
    let single = osc.single(at.omega, at.a);
    let s = interruptible(py, None, |_| {
        lyapunov_spectrum::<_, N, A>(&single, 0.0, initial, &settings)
            .map_err(|e| Failure::Computation(format!("spectrum=True at rtol={}: {e}", at.rtol)))
    })?;
    let d = PyDict::new(py);
    d.set_item("exponents", s.exponents.to_vec())?;
    d.set_item("kaplan_yorke_dimension", s.kaplan_yorke)?;
    d.set_item("sum", s.sum())?;
    d.set_item("averaged_over", s.time)?;
    Ok(d)
}

/// Rows of ω per block of a sweep: signals are handled between blocks (a block's work units
/// are those of the whole sweep, so the result does not depend on it).
const SWEEP_BLOCK_POINTS: usize = 4096;

/// Every `(ω, a)` of `omegas × amplitudes` (ω outer) classified from rest over `time`: a dict
/// of columns `omega`, `a`, `class` (labels), `class_code`, `escape_time`, `lyapunov`,
/// `zero_one_K`, `period`, `settled_at` (NaN where the class has no such value).
#[pyfunction]
#[pyo3(signature = (omegas, amplitudes, **options))]
pub(crate) fn sweep<'py>(
    py: Python<'py>,
    omegas: Vec<f64>,
    amplitudes: Vec<f64>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut o = Options::new("sweep", options);
    let m = model(&mut o)?;
    let time = positive(&mut o, "time", 1000.0)?;
    let full = o.flag("full_length")?;
    let tolerance = positive(&mut o, "settle_tolerance", Settling::default().tolerance)?;
    let threads = o.count("threads")?;
    o.finish()?;
    let length = if full {
        RunLength::Full
    } else {
        RunLength::Settling(Settling {
            tolerance,
            ..Settling::default()
        })
    };
    if omegas.is_empty() || amplitudes.is_empty() {
        return Err(bad(
            "omegas, amplitudes",
            (omegas.len(), amplitudes.len()),
            "both need at least one value",
        ));
    }
    let rows_per_block = (SWEEP_BLOCK_POINTS / amplitudes.len()).max(1);
    let points: Vec<SweepPoint> = with_model!(m, osc => interruptible(py, threads, |progress| {
        let mut all = Vec::with_capacity(omegas.len() * amplitudes.len());
        for block in omegas.chunks(rows_per_block) {
            if progress.is_cancelled() {
                return Err(Failure::Cancelled);
            }
            all.extend(roadchaos_escape::sweep(osc, block, &amplitudes, time, length, progress)?);
        }
        Ok(all)
    }))?;
    let d = PyDict::new(py);
    let f = |g: fn(&SweepPoint) -> Option<f64>| column(py, points.iter().map(g));
    d.set_item("omega", f(|p| Some(p.omega)))?;
    d.set_item("a", f(|p| Some(p.a)))?;
    let labels: Vec<&str> = points.iter().map(|p| p.outcome.class().label()).collect();
    d.set_item("class", labels)?;
    let codes: Vec<u8> = points.iter().map(|p| p.outcome.class().code()).collect();
    d.set_item("class_code", codes.into_pyarray(py))?;
    d.set_item("escape_time", f(|p| p.outcome.escape_time()))?;
    d.set_item("lyapunov", f(|p| p.outcome.lyapunov()))?;
    d.set_item("zero_one_K", f(|p| p.outcome.zero_one_k()))?;
    d.set_item("period", f(|p| p.outcome.period().map(f64::from)))?;
    d.set_item("settled_at", f(|p| p.outcome.settled_at()))?;
    Ok(d)
}

/// The safe basin at forcing `(omega, a)`: the escape time of every initial state of the grid
/// `q0 × p0` (RK4 with `step` to `time`; NaN where it stayed) as a `len(q0) × len(p0)` array,
/// the unforced well's mask, and the integrity measures `GIM`, `LIM`, `IF`.
#[pyfunction]
#[pyo3(signature = (omega, a, q0, p0, **options))]
pub(crate) fn basin<'py>(
    py: Python<'py>,
    omega: f64,
    a: f64,
    q0: Vec<f64>,
    p0: Vec<f64>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut o = Options::new("basin", options);
    let m = model(&mut o)?;
    let time = positive(&mut o, "time", 200.0)?;
    let step = positive(&mut o, "step", 0.01)?;
    let threads = o.count("threads")?;
    o.finish()?;
    if step > time {
        return Err(bad(
            "step",
            step,
            format!("is longer than time={time}: not one step would be taken"),
        ));
    }
    let (rows, cols) = (q0.len(), p0.len());
    let d = PyDict::new(py);
    with_model!(m, osc => {
        let b = interruptible(py, threads, |progress| {
            roadchaos_escape::basin(osc, omega, a, &q0, &p0, step, time, progress).map_err(Failure::from)
        })?;
        let escape: Vec<f64> = b.escape.iter().map(|t| t.unwrap_or(f64::NAN)).collect();
        let grid = |v: Vec<f64>| numpy::ndarray::Array2::from_shape_vec((rows, cols), v);
        d.set_item("escape_time", grid(escape).map_err(|e| bad("q0, p0", (rows, cols), e))?.into_pyarray(py))?;
        let well = numpy::ndarray::Array2::from_shape_vec((rows, cols), b.in_well.clone())
            .map_err(|e| bad("q0, p0", (rows, cols), e))?;
        d.set_item("in_well", well.into_pyarray(py))?;
        d.set_item("q0", b.q0.clone().into_pyarray(py))?;
        d.set_item("p0", b.p0.clone().into_pyarray(py))?;
        d.set_item("GIM", b.gim())?;
        d.set_item("LIM", b.lim())?;
        d.set_item("IF", b.integrity_factor())?;
        Ok::<(), PyErr>(())
    })?;
    Ok(d)
}

/// The Melnikov critical forcing amplitude at each ω: `curve="corrected"` (our derivation with
/// the correct heteroclinic orbit, for `variant=`), `"printed"` (the paper's Eq. 18 as it
/// stands, what Fig. 4 plots); `model="helmholtz"` gives the Helmholtz-Thompson curve for
/// `beta=`.
#[pyfunction]
#[pyo3(signature = (omega, **options))]
pub(crate) fn melnikov_critical<'py>(
    py: Python<'py>,
    omega: Vec<f64>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let mut o = Options::new("melnikov.critical", options);
    let which = o.choice("model", &["quarter-car", "helmholtz"], 0)?;
    let curve = o.choice("curve", &["corrected", "printed"], 0)?;
    let variant = match o.choice("variant", &["printed", "derived"], 0)? {
        0 => Variant::AsPrinted,
        _ => Variant::Derived,
    };
    let beta = o.or("beta", "a number", 0.1)?;
    o.finish()?;
    let values = omega
        .iter()
        .map(|&w| {
            match (which, curve) {
                (0, 0) => roadchaos_melnikov::corrected(&presets::PAPER, variant, w),
                (0, _) => roadchaos_melnikov::eq18_as_printed(&presets::PAPER, w),
                _ => roadchaos_melnikov::helmholtz_critical_forcing(beta, w),
            }
            .map_err(|e| PyErr::from(Failure::from(e)))
        })
        .collect::<PyResult<Vec<f64>>>()?;
    Ok(values.into_pyarray(py))
}
