//! The invariants of a series as the shells write them (`roadchaos invariants` and the Python
//! package's `invariants`): a JSON summary of every estimate with its scaling region, the
//! divergence curves and the correlation sums as tables.

use roadchaos_rqa::{Invariants, LyapunovFromSeries, Norm, ScalingFit, ScalingRule};
use serde_json::{Value, json};

use crate::{Cell, Csv};

/// The columns of [`divergence_table`] with both methods.
pub const DIVERGENCE_COLUMNS: [&str; 6] = [
    "step [samples]",
    "time [time]",
    "rosenstein_ln_distance [ln data units]",
    "rosenstein_references",
    "kantz_ln_distance [ln data units]",
    "kantz_references",
];

/// The norm's name as the options spell it.
fn norm_name(n: Norm) -> &'static str {
    match n {
        Norm::Euclidean => "euclidean",
        Norm::Maximum => "maximum",
        Norm::Manhattan => "manhattan",
    }
}

/// The rule as it is applied, in words and numbers.
fn rule_json(r: &ScalingRule) -> Value {
    json!({
        "tolerance": r.tolerance,
        "min_points": r.min_points,
        "saturation": r.saturation,
        "rule": format!(
            "before the curve first reaches {} of its rise, the longest run of at least {} points whose local slopes (central differences) are positive and within a factor {} of each other; least squares there",
            r.saturation, r.min_points, 1.0 + r.tolerance
        ),
    })
}

/// A fit's numbers; `x` maps an index of the curve to its abscissa.
fn fit_json(f: &ScalingFit, x: impl Fn(usize) -> f64, from: &str, to: &str) -> Value {
    json!({
        "slope": f.slope,
        "slope_error": f.slope_error,
        "intercept": f.intercept,
        "r2": f.r2,
        "points": f.points,
        from: x(f.first),
        to: x(f.last),
    })
}

/// One exponent: its value (`null` without a scaling region) and its fit.
fn exponent_json(e: &LyapunovFromSeries) -> Value {
    let mut v = json!({ "exponent": e.exponent });
    if let Some(f) = &e.fit {
        v["fit"] = fit_json(f, |k| k as f64 * e.dt, "from_time", "to_time");
        v["fit"]["first_step"] = json!(f.first);
        v["fit"]["last_step"] = json!(f.last);
    } else {
        v["fit"] = Value::Null;
        v["why"] = json!("the curve has no scaling region by the rule");
    }
    v
}

/// Everything [`Invariants`] holds but its curves, for the JSON summary.
pub fn invariants_json(inv: &Invariants, dt: f64, rule: &ScalingRule) -> Value {
    let d = &inv.divergence;
    let mut v = json!({
        "dt": dt,
        "norm": norm_name(d.norm),
        "theiler": d.theiler,
        "horizon": d.horizon,
        "scaling_rule": rule_json(rule),
    });
    if let Some(r) = &inv.rosenstein {
        v["rosenstein"] = exponent_json(r);
    }
    if let Some((eps, k)) = &inv.kantz {
        v["kantz"] = exponent_json(k);
        v["kantz"]["epsilon"] = json!(eps);
    }
    if let Some(c) = &inv.correlation {
        let dims: Vec<Value> = c
            .dims
            .iter()
            .zip(&c.dimension)
            .map(|(m, f)| match f {
                Some(f) => json!({
                    "m": m,
                    "D2": f.slope,
                    "fit": fit_json(f, |k| c.eps[k], "from_epsilon", "to_epsilon"),
                }),
                None => json!({ "m": m, "D2": null, "why": "no scaling region by the rule" }),
            })
            .collect();
        let entropy: Vec<Value> = c
            .entropy
            .iter()
            .enumerate()
            .map(|(d, k)| json!({ "from_m": c.dims[d], "to_m": c.dims[d + 1], "K2": k }))
            .collect();
        v["correlation"] = json!({
            "pairs": c.pairs,
            "epsilon_from": c.eps.first(),
            "epsilon_to": c.eps.last(),
            "dimensions": dims,
            "entropy": entropy,
        });
    }
    v
}

/// The divergence curves, one row per step: `ln` distances and the references averaged
/// (empty cells where no reference counted, and no columns for a method not run).
pub fn divergence_table(inv: &Invariants, dt: f64) -> Option<Csv> {
    let methods: Vec<(usize, &LyapunovFromSeries)> = [
        inv.rosenstein.as_ref().map(|r| (2, r)),
        inv.kantz.as_ref().map(|k| (4, &k.1)),
    ]
    .into_iter()
    .flatten()
    .collect();
    if methods.is_empty() {
        return None;
    }
    let mut header = vec![DIVERGENCE_COLUMNS[0], DIVERGENCE_COLUMNS[1]];
    for &(c, _) in &methods {
        header.extend([DIVERGENCE_COLUMNS[c], DIVERGENCE_COLUMNS[c + 1]]);
    }
    let mut t = Csv::new(&header);
    for k in 0..=inv.divergence.horizon {
        let mut cells = vec![Cell::Int(k as i64), Cell::Float(k as f64 * dt)];
        for (_, m) in &methods {
            let refs = m.divergence.references[k];
            cells.push(if refs > 0 {
                Cell::Float(m.divergence.curve[k])
            } else {
                Cell::Missing
            });
            cells.push(Cell::Int(refs as i64));
        }
        t.cells(&cells);
    }
    Some(t)
}

/// The correlation sums, one row per ε: `C_m` for each dimension `m` (column `C_m<m> [1]`).
pub fn correlation_table(inv: &Invariants) -> Option<Csv> {
    let c = inv.correlation.as_ref()?;
    let names: Vec<String> = c.dims.iter().map(|m| format!("C_m{m} [1]")).collect();
    let mut header = vec!["epsilon [data units]"];
    header.extend(names.iter().map(String::as_str));
    let mut t = Csv::new(&header);
    for (k, &e) in c.eps.iter().enumerate() {
        let mut row = vec![e];
        row.extend(c.sums.iter().map(|s| s[k]));
        t.row(&row);
    }
    Some(t)
}
