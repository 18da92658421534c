//! What the trajectory does near the escape at ω = 1.5, resolved to 1e-8 in a (item
//! `bifurcation`): from rest around its escape threshold, and on the attractor followed up a
//! past the Neimark-Sacker point to where it is lost — each value's section classified (a
//! fixed point, a locked cycle, an invariant curve, a chaotic set) with its rotation number and
//! Lyapunov spectrum, beside the rotation number of the unstable orbit's critical multipliers.

use std::f64::consts::TAU;
use std::path::PathBuf;
use std::time::Instant;

use roadchaos_bifurcation::{
    DiagramSettings, ForcingParameter, PeriodicOrbits, Point, Settings, attractor_lost, correct,
    correct_point, follow,
};
use roadchaos_chaos::{LyapunovSettings, lyapunov_spectrum, rotation_number, section_period};
use roadchaos_escape::{Oscillator, escape_times};
use roadchaos_model::{QuarterCarOscillator, Variant, presets};
use serde_json::json;

use crate::bifurcation::boundary::{ON_ORBIT, THRESHOLD_TOLERANCE};
use crate::context::{Context, quarter_car as car, quarter_car_family};
use crate::error::Result;
use crate::output::{Cell, Csv};
use roadchaos_parallel::Progress;

/// The columns of the attractor followed up a.
const ATTRACTOR_COLUMNS: [&str; 14] = [
    "step",
    "path",
    "a [forcing amplitude]",
    "a_minus_last_bounded [forcing amplitude]",
    "attractor",
    "section_period",
    "rotation_number [turns per period]",
    "orbit_rotation_number [turns per period]",
    "orbit_max_abs_multiplier [1]",
    "lambda_1 [1/time]",
    "lambda_2 [1/time]",
    "lambda_3 [1/time]",
    "lambda_4 [1/time]",
    "section_spread_y [a units]",
];

const OMEGA: f64 = 1.5;
/// Cycles of the section up to this period are recognised (locked orbits on the torus).
const MAX_PERIOD: usize = 60;
/// Section points closer than this (max norm, a units) count as the same point of a cycle.
const CYCLE_TOLERANCE: f64 = 1e-7;
/// A largest Lyapunov exponent above this (1/time), and above 4 / T for the spectrum's time T
/// (the finite-time error of an exponent that is 0), is chaotic.
const CHAOTIC_LAMBDA: f64 = 2e-3;
/// How far below the Neimark-Sacker point the attractor is first followed from (forcing
/// amplitude).
const BELOW_NS: f64 = 1e-4;
/// The bisection's tolerance for where the followed attractor is lost (forcing amplitude).
const LOSS_TOLERANCE: f64 = 1e-9;
/// DOP853's tolerance for the Lyapunov spectra of the sections.
const SPECTRUM_TOLERANCE: f64 = 1e-10;
/// The item's attractor tables: `ns` is the Neimark-Sacker point of the branch in a (its a and
/// the orbit's state at phase 0), `rest_threshold` the escape threshold from rest (bisection to
/// [`THRESHOLD_TOLERANCE`]) within `horizon`.
pub fn near_escape(
    ctx: &Context,
    ns: (f64, [f64; 4]),
    rest_threshold: f64,
    horizon: f64,
    t: Instant,
) -> Result<Vec<PathBuf>> {
    let osc = QuarterCarOscillator::new(presets::PAPER, Variant::AsPrinted)?;
    let mut files = escape_from_rest(ctx, &osc, rest_threshold, horizon, t)?;
    files.extend(attractor_followed(ctx, &osc, ns, t)?);
    Ok(files)
}

/// The orbit from rest around the escape threshold, at 2e-8 spacing.
fn escape_from_rest(
    ctx: &Context,
    osc: &QuarterCarOscillator,
    rest_threshold: f64,
    horizon: f64,
    t: Instant,
) -> Result<Vec<PathBuf>> {
    let (h, _) = roadchaos_escape::rk4_step(OMEGA);
    let half = if ctx.quick { 10 } else { 50 };
    let spacing = 2e-8;
    let values: Vec<f64> = (-half..=half)
        .map(|k| rest_threshold + k as f64 * spacing)
        .collect();
    let mut csv = Csv::new(&["a [forcing amplitude]", "outcome", "escape_time [time]"]);
    let mut outcomes = Vec::with_capacity(values.len());
    for &a in &values {
        let te = escape_times(osc, OMEGA, a, &[osc.rest()], h, horizon, &Progress::new())?[0];
        outcomes.push(te.is_some());
        csv.cells(&[
            Cell::Float(a),
            Cell::Label(if te.is_some() { "escaped" } else { "bounded" }),
            te.into(),
        ]);
    }
    let changes = outcomes.windows(2).filter(|w| w[0] != w[1]).count();
    ctx.write_table(
        "bifurcation",
        "bifurcation_escape_from_rest_omega1p5",
        &csv,
        t,
        json!({
            "method": format!("the orbit from rest at {} values of a spaced {spacing:e} around the escape threshold from rest (bisection to {THRESHOLD_TOLERANCE:e}), batched RK4 at the sweep's step, horizon {horizon}", values.len()),
            "threshold": rest_threshold,
            "spacing": spacing,
            "outcome_changes": changes,
            "columns": { "escape_time [time]": "empty where the orbit stays bounded within the horizon" },
        }),
    )
}

/// What the attractor followed up a from the periodic orbit just below the Neimark-Sacker point
/// `ns` meets on the way, to where it is lost (by bisection), each value classified.
fn attractor_followed(
    ctx: &Context,
    osc: &QuarterCarOscillator,
    ns: (f64, [f64; 4]),
    t: Instant,
) -> Result<Vec<PathBuf>> {
    let family = quarter_car_family(ForcingParameter::Amplitude { omega: OMEGA });
    let escaped = |y: &[f64; 4]| osc.escaped(y);
    let ds = DiagramSettings {
        transient_periods: if ctx.quick { 100 } else { 500 },
        strobe_points: if ctx.quick { 200 } else { 1000 },
        steps_per_period: 256,
    };
    let (a_ns, y_ns) = ns;
    let start = a_ns - BELOW_NS;
    let orbits = PeriodicOrbits::<_, 4, 20>::new(&family, 1, start)?;
    let y0: [f64; 4] = {
        let x = correct(&orbits, &y_ns, start, &Settings::default())?;
        [x[0], x[1], x[2], x[3]]
    };
    let coarse_step = if ctx.quick { 2e-4 } else { 2e-5 };
    let coarse: Vec<f64> = (0..)
        .map(|i| start + i as f64 * coarse_step)
        .take_while(|&a| a < 0.1235)
        .collect();
    let sweep = follow(&family, &coarse, y0, &ds, &escaped)?;
    let spectrum_time = if ctx.quick { 200.0 } else { 2000.0 };
    let chaotic = CHAOTIC_LAMBDA.max(4.0 / spectrum_time);
    let first_lost = sweep
        .strobe
        .iter()
        .position(|s| s.is_none())
        .ok_or("the attractor followed up a was not lost below a = 0.1235")?;
    if first_lost == 0 {
        return Err("the attractor is lost at the first value".into());
    }
    // the loss by bisection from the last value the sweep kept; the rows: the sweep's values up
    // to there, then the bisection's trials in the order run (a sweep slowing down to `LOSS_TOLERANCE`)
    let lo = first_lost - 1;
    let state = *sweep.strobe[lo]
        .as_ref()
        .and_then(|p| p.last())
        .expect("bounded below the first loss");
    let loss = attractor_lost(
        &family,
        coarse[lo],
        state,
        coarse[first_lost],
        LOSS_TOLERANCE,
        &ds,
        &escaped,
    )?;
    let (a_last, a_lost) = (loss.last_bounded, loss.first_lost);
    let mut values: Vec<(&str, f64)> = coarse[..first_lost].iter().map(|&a| ("sweep", a)).collect();
    values.extend(loss.trials.lambda.iter().map(|&a| ("bisection", a)));
    let strobes: Vec<&Option<Vec<[f64; 4]>>> = sweep.strobe[..first_lost]
        .iter()
        .chain(&loss.trials.strobe)
        .collect();
    let (csv, counts, onset) = attractor_table(
        &orbits,
        y0,
        &values,
        &strobes,
        a_last,
        spectrum_time,
        chaotic,
    )?;
    ctx.write_table(
        "bifurcation",
        "bifurcation_attractor_omega1p5",
        &csv,
        t,
        json!({
            "method": format!("the attractor followed up a from the periodic orbit at a = {start} (the Neimark-Sacker point minus {BELOW_NS:e}), each value started from the last section point of the previous one (RK4, {} steps per period, {} transient periods, {} section points); where it is lost located by bisection to {LOSS_TOLERANCE:e} from the last value the sweep kept, each trial started from the last section point of the highest bounded trial so far (a sweep slowing down towards the loss). Each section: periodic when the orbit corrected at that a is stable and the last section point within {ON_ORBIT:e} of it, else a cycle of period k <= {MAX_PERIOD} (points within {CYCLE_TOLERANCE:e} of the point k later; periodic for k = 1, locked otherwise), else its rotation number about its centroid and the Lyapunov spectrum from its last point over {spectrum_time} time units (DOP853 {SPECTRUM_TOLERANCE:e}; chaotic when lambda_1 > {chaotic:e} (the larger of {CHAOTIC_LAMBDA:e} and 4 / T), an invariant curve otherwise; transient when the state escapes within that time)", ds.steps_per_period, ds.transient_periods, ds.strobe_points),
            "neimark_sacker_a": a_ns,
            "last_bounded_a": a_last,
            "first_lost_a": a_lost,
            "bisection_from_a": coarse[lo],
            "bisection_trials": loss.trials.lambda.len(),
            "counts": counts,
            "invariant_curve_onset": onset,
            "columns": {
                "step": "the order in which the values were run: the sweep up a, then the bisection's trials",
                "path": "sweep for the values of the sweep up a (each from the last section point of the previous one), bisection for the trials that locate the loss (each from the last section point of the highest bounded trial so far)",
                "a_minus_last_bounded [forcing amplitude]": "this a minus the last bounded a of the bisection",
                "section_period": "k of a cycle of the section; empty for a curve or a chaotic set",
                "lambda_k [1/time]": "the Lyapunov spectrum from the last section point, in decreasing order",
                "rotation_number [turns per period]": "the mean advance of the section points around their centroid, in [0, 1/2]; empty for a cycle",
                "orbit_rotation_number [turns per period]": "|arg mu| / 2 pi of the periodic orbit's complex multiplier pair at this a: the rotation number an invariant curve is born with",
            },
        }),
    )
}

/// The table of the attractor followed: per value (`path`, a) and its section points (none
/// where it escaped), the periodic orbit there (corrected from the previous value's, from `y0`
/// on), the section's period or rotation number and the Lyapunov spectrum over `spectrum_time`
/// from its last point, classified (`chaotic` the threshold on λ₁); the counts per kind and the
/// first invariant curve.
#[allow(clippy::type_complexity)]
fn attractor_table<F: roadchaos_bifurcation::Family<4>>(
    orbits: &PeriodicOrbits<F, 4, 20>,
    y0: [f64; 4],
    values: &[(&'static str, f64)],
    strobes: &[&Option<Vec<[f64; 4]>>],
    a_last: f64,
    spectrum_time: f64,
    chaotic: f64,
) -> Result<(
    Csv,
    std::collections::BTreeMap<&'static str, usize>,
    Option<serde_json::Value>,
)> {
    let mut csv = Csv::new(&ATTRACTOR_COLUMNS);
    let mut counts = std::collections::BTreeMap::<&str, usize>::new();
    let mut orbit = y0.to_vec();
    let mut onset = None;
    for (step, (&(path, a), strobe)) in values.iter().zip(strobes).enumerate() {
        // the periodic orbit at this a (stable below the Neimark-Sacker point, unstable past it)
        let fixed = correct_point(orbits, &orbit, a, &Settings::default()).ok();
        let critical = fixed.as_ref().and_then(Point::critical_multiplier);
        if let Some(p) = &fixed {
            orbit.clone_from(&p.x);
        }
        let orbit_rotation = critical.map(|m| m.im.atan2(m.re).abs() / TAU);
        let Some(points) = strobe.as_ref() else {
            *counts.entry("escaped").or_default() += 1;
            let mut row = vec![
                Cell::Int(step as i64),
                Cell::Label(path),
                Cell::Float(a),
                Cell::Float(a - a_last),
                Cell::Label("escaped"),
                Cell::Missing,
                Cell::Missing,
                orbit_rotation.into(),
                critical.map(|m| m.norm()).into(),
            ];
            row.extend([Cell::Missing; 5]);
            csv.cells(&row);
            continue;
        };
        let last = *points.last().expect("strobe points");
        // on the periodic orbit: it is stable and the section has come within ON_ORBIT of it
        // (a lightly damped orbit is approached slowly, spiralling)
        let on_orbit = fixed.as_ref().is_some_and(|x| x.attracts(&last, ON_ORBIT));
        let period = if on_orbit {
            Some(1)
        } else {
            section_period(points, MAX_PERIOD, CYCLE_TOLERANCE)?
        };
        let rotation = match period {
            Some(_) => None,
            None => Some(rotation_number(points)?),
        };
        let sp = lyapunov_spectrum::<_, 4, 20>(
            &car(a, OMEGA),
            0.0,
            last,
            &LyapunovSettings {
                transient: 0.0,
                duration: spectrum_time,
                renormalise_every: 1.0,
                tolerance: SPECTRUM_TOLERANCE,
            },
        )
        .ok();
        // a state that escapes within the spectrum's time (DOP853 leaves the sweep's RK4 path
        // on a set this close to its loss) was on a long transient, not on an attractor
        let kind = match (period, &sp) {
            (Some(1), _) => "periodic",
            (Some(_), _) => "locked",
            (None, None) => "transient",
            (None, Some(sp)) if sp.exponents[0] > chaotic => "chaotic",
            (None, Some(_)) => "invariant-curve",
        };
        if kind == "invariant-curve" && onset.is_none() {
            onset = Some(
                json!({ "a": a, "rotation_number": rotation, "orbit_rotation_number": orbit_rotation }),
            );
        }
        *counts.entry(kind).or_default() += 1;
        let ys = points.iter().map(|y| y[0]);
        let spread =
            ys.clone().fold(f64::NEG_INFINITY, f64::max) - ys.fold(f64::INFINITY, f64::min);
        let mut row = vec![
            Cell::Int(step as i64),
            Cell::Label(path),
            Cell::Float(a),
            Cell::Float(a - a_last),
            Cell::Label(kind),
            period.map_or(Cell::Missing, |k| Cell::Int(k as i64)),
            rotation.into(),
            orbit_rotation.into(),
            critical.map(|m| m.norm()).into(),
        ];
        match &sp {
            Some(sp) => {
                let mut l = sp.exponents.clone();
                l.sort_by(|a, b| b.total_cmp(a));
                row.extend(l.into_iter().map(Cell::Float));
            }
            None => row.extend([Cell::Missing; 4]),
        }
        row.push(Cell::Float(spread));
        csv.cells(&row);
    }
    Ok((csv, counts, onset))
}
