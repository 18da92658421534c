//! `invariants`: the largest Lyapunov exponent (Rosenstein, Kantz), the correlation dimension
//! and entropy of a series — `roadchaos invariants`: the same defaults, numbers and names (the
//! JSON summary as a dict, the curves and the sums as the CLI's tables).

use pyo3::prelude::*;
use pyo3::types::{PyAnyMethods, PyDict, PyDictMethods};
use roadchaos_files::{correlation_table, divergence_table, invariants_json, json_text};
use roadchaos_rqa::{CorrelationSettings, Embedded, InvariantSettings, KantzRadius, ScalingRule};

use crate::errors::InvalidArgument;
use crate::input::points;
use crate::options::{Options, embedding, norm, threads};
use crate::run::{Failure, bad, interruptible};
use crate::tables::table;

/// The methods by name, in the command line's order.
const METHODS: [&str; 3] = ["rosenstein", "kantz", "correlation"];

/// Every invariant of `x` the options ask for; the dict holds the command line's JSON summary,
/// `curves` (the divergence curves) and `sums` (the correlation sums) as tables.
#[pyfunction]
#[pyo3(signature = (x, **options))]
pub(crate) fn invariants<'py>(
    py: Python<'py>,
    x: &Bound<'py, PyAny>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut o = Options::new("invariants", options);
    let e = embedding(&mut o)?;
    let settings = invariant_settings(&mut o)?;
    let t = threads(&mut o)?;
    o.finish()?;
    let p = points("x", x, e)?;
    // a 1-D series (not rows of points): the correlation sums embed it in each dimension
    let series: Option<Vec<f64>> = x.extract().ok();
    let embedded = series.as_deref().map(|s| Embedded {
        series: s,
        delay: e.delay,
    });
    let found = interruptible(py, t, |progress| {
        roadchaos_rqa::invariants(&p, embedded, &settings, progress).map_err(Failure::from)
    })?;
    let json = py.import("json")?;
    let summary = invariants_json(&found, settings.dt, &settings.rule);
    let d: Bound<'py, PyDict> = json
        .call_method1("loads", (json_text(&summary),))?
        .cast_into()?;
    if let Some(c) = divergence_table(&found, settings.dt) {
        d.set_item("curves", table(py, &c)?)?;
    }
    if let Some(c) = correlation_table(&found) {
        d.set_item("sums", table(py, &c)?)?;
    }
    Ok(d)
}

/// The settings of the options, each of a method that is not run refused.
fn invariant_settings(o: &mut Options<'_>) -> PyResult<InvariantSettings> {
    let all: Vec<String> = METHODS.iter().map(|m| m.to_string()).collect();
    let must_be = "a list of 'rosenstein', 'kantz', 'correlation'";
    let methods: Vec<String> = o.or("methods", must_be, all)?;
    if let Some(m) = methods.iter().find(|m| !METHODS.contains(&m.as_str())) {
        return Err(bad("methods", m.as_str(), format!("must be {must_be}")));
    }
    let on = |m: &str| methods.iter().any(|x| x == m);
    let kantz_eps: Option<f64> = o.get("kantz_eps", "a float > 0")?;
    let kantz_neighbours: Option<f64> = o.get("kantz_neighbours", "a float > 0")?;
    let dims: Option<Vec<usize>> = o.get("dims", "a list of integers >= 1")?;
    let per_decade = o.count("per_decade")?;
    let decades = o.count("decades")?;
    let min_pairs: Option<u64> = o.get("min_pairs", "an integer >= 0")?;
    let horizon = o.count("horizon")?;
    let given = [
        ("kantz_eps", kantz_eps.is_some(), "kantz"),
        ("kantz_neighbours", kantz_neighbours.is_some(), "kantz"),
        ("dims", dims.is_some(), "correlation"),
        ("per_decade", per_decade.is_some(), "correlation"),
        ("decades", decades.is_some(), "correlation"),
        ("min_pairs", min_pairs.is_some(), "correlation"),
    ];
    let refuse = |key: &str, method: &str| {
        InvalidArgument::new_err(format!(
            "{key}: applies to {method}, which methods= leaves out"
        ))
    };
    for (key, set, method) in given {
        if set && !on(method) {
            return Err(refuse(key, method));
        }
    }
    if horizon.is_some() && !on("rosenstein") && !on("kantz") {
        return Err(refuse("horizon", "rosenstein or kantz"));
    }
    if kantz_eps.is_some() && kantz_neighbours.is_some() {
        return Err(bad(
            "kantz_eps, kantz_neighbours",
            "both",
            "give one of them",
        ));
    }
    let defaults = CorrelationSettings::default();
    let correlation = CorrelationSettings {
        per_decade: per_decade.unwrap_or(defaults.per_decade),
        decades: decades.unwrap_or(defaults.decades),
        min_pairs: min_pairs.unwrap_or(defaults.min_pairs),
        ..defaults
    };
    let rule = ScalingRule::default();
    let s = InvariantSettings {
        norm: norm(o, "norm")?,
        dt: o.or("dt", "a float > 0", 1.0)?,
        theiler: o.count("theiler")?,
        horizon,
        rosenstein: on("rosenstein"),
        kantz: on("kantz").then(|| match kantz_eps {
            Some(e) => KantzRadius::Fixed(e),
            None => KantzRadius::Neighbours(kantz_neighbours.unwrap_or(10.0)),
        }),
        correlation: on("correlation").then(|| (dims.unwrap_or_default(), correlation)),
        rule: ScalingRule {
            tolerance: o.or("tolerance", "a float > 0", rule.tolerance)?,
            min_points: o.or("min_points", "an integer >= 3", rule.min_points)?,
            saturation: o.or("saturation", "a float in (0, 1]", rule.saturation)?,
        },
    };
    s.check().map_err(|e| PyErr::from(Failure::from(e)))?;
    Ok(s)
}
