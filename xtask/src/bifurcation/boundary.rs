//! The maps of the item `bifurcation`: where the resonant orbit first bifurcates over ω beside
//! the escape from rest and both Melnikov curves, the escape threshold from rest by bisection,
//! and what each value of a stroboscopic diagram's sweeps settles on, beside the branch.

use std::path::PathBuf;
use std::time::Instant;

use roadchaos_bifurcation::{
    Diagram, Family, ForcingParameter, Kind, PeriodicOrbits, Settings, continuation, correct_point,
};
use roadchaos_escape::escape_threshold_from_rest;
use roadchaos_melnikov::{corrected, eq18_as_printed};
use roadchaos_model::{QuarterCarOscillator, Variant, presets};
use serde_json::json;

use crate::context::{Context, SHOOTING_SEGMENTS as SEGMENTS, quarter_car_family};
use crate::error::Result;
use crate::output::{Cell, Csv};

/// The model variant of the branches, curves and maps of the item (Eq. 8 as printed).
pub const VARIANT: Variant = Variant::AsPrinted;
/// One frequency of the stability boundary: where the resonant orbit first bifurcates (its
/// kind, a, and the orbit's start state there), where the orbit from rest escapes, and both
/// Melnikov curves.
pub struct Frequency {
    /// ω.
    pub omega: f64,
    /// The first special point of the branch in a: kind, a, the orbit's state at phase 0.
    pub first: Option<(Kind, f64, [f64; 4])>,
    /// The escape threshold from rest.
    pub escape: Option<f64>,
    /// Eq. 18 as printed.
    pub eq18: f64,
    /// The corrected Melnikov curve.
    pub corrected: f64,
}

/// At 36 ω ∈ [0.5, 4] (6 with `--quick`): the first special point of the resonant orbit
/// continued in a from `a0`, the escape threshold from rest within `horizon`, and both
/// Melnikov curves; the files and the frequencies.
pub fn stability_boundary(
    ctx: &Context,
    a0: f64,
    horizon: f64,
    t: Instant,
) -> Result<(Vec<PathBuf>, Vec<Frequency>)> {
    let p = presets::PAPER;
    let (w_lo, w_hi) = BOUNDARY_OMEGAS;
    let omegas =
        roadchaos_escape::Axis::linear(w_lo, w_hi, if ctx.quick { 6 } else { 36 })?.values();
    let mut csv = Csv::new(&[
        "omega [rad/time]",
        "first_bifurcation",
        "a_first_bifurcation [forcing amplitude]",
        "a_escape_from_rest [forcing amplitude]",
        "a_eq18_as_printed [forcing amplitude]",
        "a_corrected_melnikov [forcing amplitude]",
    ]);
    let mut failed = Vec::new();
    let mut frequencies = Vec::new();
    for &w in &omegas {
        let fam = quarter_car_family(ForcingParameter::Amplitude { omega: w });
        let orb = PeriodicOrbits::<_, 4, 20>::new(&fam, SEGMENTS, a0)?;
        let first = orb
            .guess([0.0; 4], a0, None)
            .and_then(|g| {
                continuation(
                    &orb,
                    &g,
                    a0,
                    1.0,
                    &Settings {
                        lambda_max: A_MAX,
                        ds: 0.005,
                        ds_max: if ctx.quick { 0.02 } else { 0.01 },
                        max_points: 400,
                        stop_at_special: true,
                        ..Settings::default()
                    },
                )
            })
            .map(|b| {
                b.special.first().map(|s| {
                    let mut y = [0.0; 4];
                    y.copy_from_slice(&s.point.x[..4]);
                    (s.kind, s.point.lambda, y)
                })
            });
        let first = match first {
            Ok(f) => f,
            Err(e) => {
                failed.push(json!({ "omega": w, "error": e.to_string() }));
                None
            }
        };
        let escape = escape_threshold_at(w, THRESHOLD_BRACKET.0, THRESHOLD_BRACKET.1, horizon).ok();
        let f = Frequency {
            omega: w,
            first,
            escape,
            eq18: eq18_as_printed(&p, w)?,
            corrected: corrected(&p, VARIANT, w)?,
        };
        csv.cells(&[
            Cell::Float(w),
            f.first
                .map_or(Cell::Missing, |(k, _, _)| Cell::Label(k.label())),
            f.first.map(|(_, a, _)| a).into(),
            f.escape.into(),
            Cell::Float(f.eq18),
            Cell::Float(f.corrected),
        ]);
        frequencies.push(f);
    }
    let files = ctx.write_table(
        "bifurcation",
        "bifurcation_stability_boundary",
        &csv,
        t,
        json!({
            "method": format!("at each omega the orbit through the state one period after rest at a = {a0}, continued in a up to {A_MAX} until its first special point; the escape threshold from rest by bisection to {THRESHOLD_TOLERANCE:e} (batched RK4, the sweep's step); both Melnikov curves"),
            "horizon": horizon,
            "failed_continuations": failed,
            "columns": {
                "first_bifurcation": format!("fold, period-doubling, neimark-sacker or branch-point; empty if the orbit stays stable up to a = {A_MAX}"),
                "a_escape_from_rest [forcing amplitude]": format!("smallest a whose orbit from rest escapes within the horizon; empty if not bracketed by [{:e}, {}]", THRESHOLD_BRACKET.0, THRESHOLD_BRACKET.1),
            },
        }),
    )?;
    Ok((files, frequencies))
}

/// The smallest a at `omega` in `[lo, hi]` whose orbit from rest escapes within `horizon`
/// (bisection to [`THRESHOLD_TOLERANCE`], [`escape_threshold_from_rest`]).
pub fn escape_threshold_at(omega: f64, lo: f64, hi: f64, horizon: f64) -> Result<f64> {
    let osc = QuarterCarOscillator::new(presets::PAPER, VARIANT)?;
    Ok(escape_threshold_from_rest(
        &osc,
        omega,
        (lo, hi),
        horizon,
        THRESHOLD_TOLERANCE,
    )?)
}

/// The bisection's tolerance for an escape threshold from rest (forcing amplitude).
pub const THRESHOLD_TOLERANCE: f64 = 1e-7;

/// The amplitudes that bracket the escape threshold at each frequency of the boundary.
const THRESHOLD_BRACKET: (f64, f64) = (1e-4, A_MAX);

/// The frequencies of the stability boundary, ω.
pub const BOUNDARY_OMEGAS: (f64, f64) = (0.5, 4.0);

/// The largest forcing amplitude a branch of the boundary is continued to.
pub const A_MAX: f64 = 0.5;

/// Distance (max norm, a units) below which a sweep's last section point lies on the periodic
/// orbit ([`roadchaos_bifurcation::Point::attracts`]).
pub const ON_ORBIT: f64 = 1e-4;

/// What the sweeps' attractors are, value by value, beside the branch: the periodic orbit
/// (the section's last point within [`ON_ORBIT`] of the orbit corrected at that a from it, by
/// shooting with one segment, and the orbit stable), something else (an invariant curve, a
/// locked or a chaotic set: off the orbit, or the orbit unstable), or an escape.
pub fn attractors<F: Family<4>>(
    ctx: &Context,
    family: &F,
    diagram: &Diagram<4>,
    t: Instant,
) -> Result<Vec<PathBuf>> {
    let orbits = PeriodicOrbits::<_, 4, 20>::new(family, 1, 0.1)?;
    let mut csv = Csv::new(&[
        "direction",
        "a [forcing amplitude]",
        "attractor",
        "section_spread_y [a units]",
        "distance_to_orbit [a units]",
        "orbit_max_abs_multiplier [1]",
    ]);
    let mut counts = std::collections::BTreeMap::<String, usize>::new();
    let mut other_range = (f64::INFINITY, f64::NEG_INFINITY);
    for (label, sweep) in [("up", &diagram.up), ("down", &diagram.down)] {
        for (&a, strobe) in sweep.lambda.iter().zip(&sweep.strobe) {
            let Some(points) = strobe else {
                *counts.entry(format!("{label} escaped")).or_default() += 1;
                csv.cells(&[
                    Cell::Label(label),
                    Cell::Float(a),
                    Cell::Label("escaped"),
                    Cell::Missing,
                    Cell::Missing,
                    Cell::Missing,
                ]);
                continue;
            };
            let ys: Vec<f64> = points.iter().map(|y| y[0]).collect();
            let spread = ys.iter().fold(f64::NEG_INFINITY, |m, &v| m.max(v))
                - ys.iter().fold(f64::INFINITY, |m, &v| m.min(v));
            let last = points.last().expect("strobe points");
            let orbit = correct_point(&orbits, last, a, &Settings::default()).ok();
            let distance = orbit.as_ref().map(|x| x.distance(last));
            let mu = orbit
                .as_ref()
                .and_then(|x| x.critical_multiplier().map(|m| m.norm()));
            let on = orbit.as_ref().is_some_and(|x| x.attracts(last, ON_ORBIT));
            let kind = if on { "periodic-orbit" } else { "other" };
            // the last run of values off the orbit on the way up (where the attractor changes)
            if label == "up" {
                if on {
                    other_range = (f64::INFINITY, f64::NEG_INFINITY);
                } else {
                    other_range = (other_range.0.min(a), other_range.1.max(a));
                }
            }
            *counts.entry(format!("{label} {kind}")).or_default() += 1;
            csv.cells(&[
                Cell::Label(label),
                Cell::Float(a),
                Cell::Label(kind),
                Cell::Float(spread),
                distance.into(),
                mu.into(),
            ]);
        }
    }
    ctx.write_table(
        "bifurcation",
        "bifurcation_attractors_omega1p5",
        &csv,
        t,
        json!({
            "method": format!("each value's last section point corrected to a periodic orbit at that a (shooting, one segment, Newton); periodic-orbit when the point lies within {ON_ORBIT:e} of it (max norm) and the orbit is stable, other otherwise (an invariant curve, a locked or a chaotic set), escaped where the sweep escaped"),
            "counts": counts,
            "up_sweep_last_run_off_the_orbit": if other_range.0.is_finite() { json!([other_range.0, other_range.1]) } else { json!(null) },
        }),
    )
}
