//! `bifurcation_diagram`: the brute-force stroboscopic diagram of `roadchaos-bifurcation`, up
//! and down the parameter, as `roadchaos bifurcation` (the same checks, table and numbers).

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyDictMethods};
use roadchaos_bifurcation::{DiagramSettings, ForcingParameter, diagram_memory, stroboscopic};
use roadchaos_escape::{Oscillator, check_rk4_step};
use roadchaos_files::{diagram_table, diagram_table_memory};

use crate::bifurcation::Varied;
use crate::errors::TooMuchMemory;
use crate::model::{model, with_sizes};
use crate::options::Options;
use crate::run::{Failure, bad, interruptible};
use crate::tables::table;

/// The settings of one call.
struct Run {
    varied: Varied,
    values: Vec<f64>,
    settings: DiagramSettings,
}

/// The section points (one per forcing period, after a transient) at each parameter value of
/// `values`, swept up from rest and, separately, down: the table of `roadchaos bifurcation`
/// as columns, and `escaped_values` (`{"up": n, "down": n}`: values without rows).
#[pyfunction]
#[pyo3(signature = (values, **options))]
pub(crate) fn bifurcation_diagram<'py>(
    py: Python<'py>,
    values: Vec<f64>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut o = Options::new("bifurcation_diagram", options);
    let m = model(&mut o)?;
    let varied = Varied::read(&mut o)?;
    let settings = DiagramSettings {
        transient_periods: o.or("transient_periods", "an integer >= 0", 200)?,
        strobe_points: o.or("strobe_points", "an integer >= 1", 100)?,
        steps_per_period: o.or("steps_per_period", "an integer >= 1", 256)?,
    };
    let max_bytes: u64 = o.or("max_bytes", "an integer >= 0", 1 << 31)?;
    let threads = o.count("threads")?;
    o.finish()?;
    if values.is_empty() {
        return Err(bad("values", "[]", "at least one parameter value"));
    }
    for &v in &values {
        varied.check("values", v)?;
    }
    let run = Run {
        varied,
        values,
        settings,
    };
    with_sizes!(m, diagram(py, &run, max_bytes, threads))
}

/// The diagram of `run` for `osc`.
fn diagram<'py, O, const N: usize, const M: usize, const A: usize>(
    osc: &O,
    py: Python<'py>,
    run: &Run,
    max_bytes: u64,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyDict>>
where
    O: Oscillator<N, M>,
{
    let s = &run.settings;
    let (lo, hi) = run
        .values
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| {
            (l.min(v), h.max(v))
        });
    for lambda in [lo, hi] {
        let (omega, a) = match run.varied.parameter {
            ForcingParameter::Amplitude { omega } => (omega, lambda),
            ForcingParameter::Frequency { a } => (lambda, a),
        };
        let h = std::f64::consts::TAU / omega / s.steps_per_period.max(1) as f64;
        check_rk4_step(osc, omega, a, h).map_err(|e| {
            bad(
                "steps_per_period",
                s.steps_per_period,
                format!("at {} = {lambda}: {e}", run.varied.column()),
            )
        })?;
    }
    let count = run.values.len();
    let rows = count.saturating_mul(2).saturating_mul(s.strobe_points);
    let bytes =
        diagram_memory::<N>(count, s.strobe_points).saturating_add(diagram_table_memory::<N>(rows));
    if bytes > max_bytes {
        return Err(TooMuchMemory::new_err(format!(
            "{count} values x {} strobe points need about {bytes} bytes, more than max_bytes={max_bytes}",
            s.strobe_points
        )));
    }
    let family = run.varied.family(osc);
    let diagram = interruptible(py, threads, |progress| {
        stroboscopic(
            &family,
            &run.values,
            osc.rest(),
            s,
            &|y| osc.escaped(y),
            progress,
        )
        .map_err(|e| match e {
            roadchaos_bifurcation::BifurcationError::Cancelled => Failure::Cancelled,
            e => Failure::Value(e.to_string()),
        })
    })?;
    let csv = diagram_table(&diagram, run.varied.column(), &osc.component_names());
    let d = table(py, &csv)?;
    let escaped = PyDict::new(py);
    for (name, sweep) in [("up", &diagram.up), ("down", &diagram.down)] {
        escaped.set_item(name, sweep.strobe.iter().filter(|s| s.is_none()).count())?;
    }
    d.set_item("escaped_values", escaped)?;
    Ok(d)
}
