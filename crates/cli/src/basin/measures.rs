//! The measures of `roadchaos basin --attractors`' label grid for its sidecar: fractions, basin
//! entropy, the uncertainty exponent, the Wada test, integrity and the minimal fatal shock of
//! each attractor; a random sample's fractions. Calls to `roadchaos_chaos` and `roadchaos_escape` only.

use roadchaos_chaos::{
    basin_entropy, basin_fractions, integrity_around, uncertainty_exponent, uncertainty_radii,
    wada_merge,
};
use roadchaos_escape::{
    Attractor, AttractorBasin, AttractorKind, CHAOTIC_LYAPUNOV, Label, Oscillator, Progress,
    SampledBasin, ShockSearch, minimal_fatal_shock,
};
use roadchaos_files::attractor_name;
use serde_json::{Value, json};

use crate::error::CliError;

/// What is measured besides the fractions: the entropy's box and the Wada test's radius, in
/// cells.
pub struct Settings {
    pub entropy_box: usize,
    pub wada_radius: f64,
}

/// The fractions with their standard errors, integrity, basin entropy, uncertainty exponent,
/// Wada test and what the attractors are.
pub fn measures<const N: usize>(
    b: &AttractorBasin<N>,
    settings: &Settings,
) -> Result<Value, CliError> {
    let (rows, columns) = (b.q0.len(), b.p0.len());
    let codes = b.codes();
    let compute = |e: roadchaos_chaos::ChaosError| CliError::compute(e.to_string());
    let fractions = basin_fractions(&codes, b.attractors.len() + 1).map_err(compute)?;
    let entropy = basin_entropy(&codes, rows, columns, settings.entropy_box).map_err(compute)?;
    let mut by_label = serde_json::Map::new();
    for (k, f) in fractions.iter().enumerate() {
        let mut entry = json!({ "fraction": f.fraction, "standard_error": f.standard_error });
        let name = match b.attractors.get(k) {
            Some(at) => {
                describe(&mut entry, at);
                entry["integrity"] = attractor_integrity(b, k)?;
                attractor_name(k)
            }
            None => "escaped".to_owned(),
        };
        by_label.insert(name, entry);
    }
    let radii = uncertainty_radii(rows, columns);
    let uncertainty = match uncertainty_exponent(&codes, rows, columns, &radii) {
        Ok(u) => json!({
            "alpha": u.alpha, "standard_error": u.standard_error,
            "interval_95": [u.interval.0, u.interval.1],
            "boundary_dimension": u.boundary_dimension,
            "radii_cells": u.radii, "uncertain_shares": u.fractions,
            "method": "the share f of cells with a cell of another label within eps cells (Euclidean), ln f against ln eps by least squares over the radii where 0 < f <= 1/2; d = 2 - alpha",
            "reference": "Grebogi, McDonald, Ott & Yorke, Phys. Lett. A 99, 415 (1983)",
        }),
        Err(e) => json!({ "not_computed": e.to_string() }),
    };
    let wada = match wada_merge(&codes, rows, columns, settings.wada_radius) {
        Ok(w) => json!({
            "wada": w.wada(), "radius_cells": w.radius, "hausdorff_cells": w.hausdorff,
            "share_apart": w.apart,
            "labels": w.labels.iter().map(|&k| label_name(b, k)).collect::<Vec<_>>(),
            "method": "each label's basin merged against all the others'; Wada where every merged boundary lies within the radius of every other (share_apart = 0); escape counts as a basin",
            "reference": "Daza, Wagemakers & Sanjuan, Sci. Rep. 8, 9954 (2018)",
        }),
        Err(e) => json!({ "not_computed": e.to_string() }),
    };
    Ok(json!({
        "attractors": b.attractors.len(),
        "fractions": by_label,
        "basin_entropy": {
            "S_b": entropy.entropy, "S_bb": entropy.boundary_entropy,
            "box_side_cells": settings.entropy_box, "boxes": entropy.boxes,
            "boundary_boxes": entropy.boundary_boxes,
            "fractal_boundary_by_ln2_criterion": entropy.fractal_boundary(),
            "reference": "Daza et al., Sci. Rep. 6, 31416 (2016)",
        },
        "uncertainty_exponent": uncertainty,
        "wada": wada,
        "settled_after_periods": {
            "mean": b.settled_after.iter().map(|&p| f64::from(p)).sum::<f64>() / codes.len() as f64,
            "max": b.settled_after.iter().max(),
        },
        "from_rest": from_rest(b.from_rest, b.from_rest_settled_after),
    }))
}

/// An attractor's kind (periodic, a chaotic set or an invariant curve), λ₁ and rotation number
/// in its entry of the fractions.
fn describe<const N: usize>(entry: &mut Value, at: &Attractor<N>) {
    let chaotic = at.lyapunov.is_some_and(|l| l >= CHAOTIC_LYAPUNOV);
    entry["kind"] = json!(match (at.kind, chaotic) {
        (AttractorKind::Periodic(n), _) => format!("periodic, {n} forcing period(s)"),
        (AttractorKind::Aperiodic, true) => "aperiodic: a chaotic set".into(),
        (AttractorKind::Aperiodic, false) => "aperiodic: an invariant curve".into(),
    });
    entry["lyapunov"] = json!(at.lyapunov);
    entry["rotation_number"] = json!(at.rotation);
}

/// Where the rest state goes, for the measures.
fn from_rest(label: Label, settled_after: u32) -> Value {
    json!({
        "label": match label {
            Label::Attractor(k) => attractor_name(k as usize),
            Label::Escaped(_) => "escaped".to_owned(),
        },
        "escape_time": match label {
            Label::Escaped(t) => Some(t),
            Label::Attractor(_) => None,
        },
        "settled_after_periods": settled_after,
        "method": "the model's rest state mapped as one more cell, grouped with the others (an attractor only it reaches has no cells)",
    })
}

/// The fractions of a random sample's basins with their binomial standard errors, what the
/// attractors are, and where the rest state goes.
pub fn sampled_measures<const N: usize>(s: &SampledBasin<N>) -> Result<Value, CliError> {
    let codes = s.codes();
    let fractions = basin_fractions(&codes, s.attractors.len() + 1)
        .map_err(|e| CliError::compute(e.to_string()))?;
    let mut by_label = serde_json::Map::new();
    for (k, f) in fractions.iter().enumerate() {
        let mut entry = json!({ "fraction": f.fraction, "standard_error": f.standard_error });
        let name = match s.attractors.get(k) {
            Some(at) => {
                describe(&mut entry, at);
                attractor_name(k)
            }
            None => "escaped".to_owned(),
        };
        by_label.insert(name, entry);
    }
    Ok(json!({
        "attractors": s.attractors.len(),
        "samples": codes.len(),
        "fractions": by_label,
        "standard_error_method": "binomial, sqrt(f (1 - f) / n): the states are a uniform random sample of the rectangle",
        "settled_after_periods": {
            "mean": s.settled_after.iter().map(|&p| f64::from(p)).sum::<f64>() / codes.len() as f64,
            "max": s.settled_after.iter().max(),
        },
        "from_rest": from_rest(s.from_rest, s.from_rest_settled_after),
    }))
}

/// An attractor's name, or "escaped" for the code past the last attractor.
fn label_name<const N: usize>(b: &AttractorBasin<N>, code: usize) -> String {
    if code < b.attractors.len() {
        attractor_name(code)
    } else {
        "escaped".to_owned()
    }
}

/// The integrity of attractor `k`'s basin in the grid's plane (well coordinate and rate), the
/// local measure about its strobe points (the first 8 of a set's).
fn attractor_integrity<const N: usize>(b: &AttractorBasin<N>, k: usize) -> Result<Value, CliError> {
    let at = &b.attractors[k];
    let inside: Vec<bool> = b
        .labels
        .iter()
        .map(|l| *l == Label::Attractor(k as u32))
        .collect();
    let centres: Vec<(f64, f64)> = at.points.iter().take(8).map(|p| (p[0], p[1])).collect();
    let m = integrity_around(&b.q0, &b.p0, &inside, &centres)
        .map_err(|e| CliError::compute(e.to_string()))?;
    Ok(json!({
        "area_share": m.area_fraction,
        "local_radius": m.local_radius,
        "factor_radius": m.factor_radius,
        "method": "local_radius: the largest disc about the attractor's strobe points (the smallest over them) inside its basin; factor_radius: the largest disc anywhere inside it; in the units of the well coordinate and its rate",
    }))
}

/// Each attractor's minimal fatal shock (a kick to the well coordinate and its rate).
pub fn fatal_shocks<O, const N: usize, const M: usize>(
    osc: &O,
    b: &AttractorBasin<N>,
    progress: &Progress,
) -> Result<Value, CliError>
where
    O: Oscillator<N, M>,
{
    let span = |v: &[f64]| (v[v.len() - 1] - v[0]).abs();
    let search = ShockSearch {
        largest: 0.5 * span(&b.q0).max(span(&b.p0)),
        ..ShockSearch::default()
    };
    let mut out = serde_json::Map::new();
    for k in 0..b.attractors.len() {
        let s = minimal_fatal_shock(osc, b, k, &search, progress)?;
        out.insert(
            attractor_name(k),
            match s {
                Some(s) => json!({
                    "size": s.size, "kick": [s.kick.0, s.kick.1], "from": s.from.to_vec(),
                    "to": match s.to {
                        Some(Label::Attractor(j)) => attractor_name(j as usize),
                        Some(Label::Escaped(_)) => "escaped".to_owned(),
                        None => "an attractor the grid did not reach".to_owned(),
                    },
                }),
                None => {
                    json!({ "not_found": format!("every kick up to {} returns", search.largest) })
                }
            },
        );
    }
    out.insert(
        "method".into(),
        json!(format!(
            "kicks to the well coordinate and its rate at each strobe point (8 of a set's), {} directions x {} sizes up to half the grid's larger span ({}), the first that leaves bisected {} times; an upper bound",
            search.directions, search.sizes, search.largest, search.bisections
        )),
    );
    out.insert(
        "reference".into(),
        json!("Halekotte & Feudel, Sci. Rep. 10, 11783 (2020)"),
    );
    Ok(Value::Object(out))
}
