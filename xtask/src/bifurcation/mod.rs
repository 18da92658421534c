//! `--extended` item `bifurcation`: the transition the paper's title names, through the periodic
//! orbits — the resonant orbit at ω = 1.5 followed in the road amplitude a from a = 0 (where it
//! loses stability, against the escape threshold from rest and both Melnikov curves), the
//! frequency responses at three amplitudes (the softening bend and its folds), the brute-force
//! stroboscopic diagram up and down a with each value's attractor, the first bifurcation over ω
//! (in `boundary.rs`), and the Lyapunov spectra of points '1' and '2'.

pub(crate) mod attractor;
pub(crate) mod boundary;
pub(crate) mod curves;
pub(crate) mod quasi_periodic;
pub(crate) mod route;

use std::path::PathBuf;
use std::time::Instant;

use roadchaos_bifurcation::{
    Branch, Diagram, DiagramSettings, ForcingParameter, Kind, PeriodicOrbits, Settings,
    continuation, correct, stroboscopic,
};
use roadchaos_chaos::{LyapunovSettings, lyapunov_spectrum};
use roadchaos_escape::{Oscillator, escape_times};
use roadchaos_files::diagram_table;
use roadchaos_melnikov::{corrected, eq18_as_printed};
use roadchaos_model::{QuarterCarOscillator, Variant, presets};
use serde_json::{Value, json};

use crate::bifurcation::boundary::THRESHOLD_TOLERANCE;
use crate::context::{
    Context, SHOOTING_SEGMENTS as SEGMENTS, quarter_car as car, quarter_car_family,
};
use crate::error::{Error, Result};
use crate::output::{Cell, Csv};
use roadchaos_parallel::Progress;

const OMEGA: f64 = 1.5;
const VARIANT: Variant = Variant::AsPrinted;
/// A bounded run's spectrum: the time units discarded before the averages, and the averaging
/// time (a complex pair of multipliers makes the QR averages oscillate as 1/time: 3000 gives
/// 4e-5 against the Floquet exponents, where 300 from rest gave 4e-3).
const SPECTRUM_TRANSIENT: f64 = 1000.0;
const SPECTRUM_DURATION: f64 = 3000.0;
/// The time an escaping run's spectrum stops before its escape from rest.
const BEFORE_ESCAPE: f64 = 100.0;
/// DOP853's tolerance for the Lyapunov spectra.
const SPECTRUM_TOLERANCE: f64 = 1e-10;
/// The frequency response: each orbit continued in ω from the first value to the second.
const RESPONSE_OMEGAS: (f64, f64) = (4.0, 0.5);
/// The branch as the files' branch table, with each point's (and special point's) largest |y|.
fn branch_table<F: roadchaos_bifurcation::Family<4>>(
    name: &str,
    orbits: &PeriodicOrbits<F, 4, 20>,
    branch: &Branch,
) -> Result<Csv> {
    let (points, special) = orbits.branch_amplitudes(branch, 0)?;
    Ok(roadchaos_files::branch_table(
        branch,
        name,
        "max_abs_y [a units]",
        &points,
        &special,
    ))
}

/// What the columns of a branch table hold, for the sidecars.
fn branch_columns() -> Value {
    json!({
        "point": "branch for a point of the continuation; fold, period-doubling, neimark-sacker or branch-point for a located special point",
        "max_abs_y [a units]": "largest |y| on the orbit (64 samples per segment of the dense output)",
        "max_abs_multiplier [1]": "largest Floquet multiplier modulus; stable below 1",
        "stability_code": "0 stable, 1 unstable",
        "multiplier_k_re, multiplier_k_im": "the Floquet multipliers",
    })
}

/// The special points of a branch as JSON (kind, parameter, the critical multiplier).
fn specials(branch: &Branch) -> Value {
    let list: Vec<Value> = branch
        .special
        .iter()
        .map(|s| {
            let m = s
                .point
                .multipliers
                .iter()
                .min_by(|x, y| (x.norm() - 1.0).abs().total_cmp(&(y.norm() - 1.0).abs()))
                .copied()
                .unwrap_or_default();
            json!({
                "kind": s.kind.label(), "parameter": s.point.lambda,
                "critical_multiplier": { "re": m.re, "im": m.im, "modulus": m.norm(), "angle_rad": m.im.atan2(m.re) },
            })
        })
        .collect();
    json!(list)
}

/// The smallest a at ω = 1.5 whose orbit from rest escapes within `horizon`.
fn escape_threshold(lo: f64, hi: f64, horizon: f64) -> Result<f64> {
    crate::bifurcation::boundary::escape_threshold_at(OMEGA, lo, hi, horizon)
}

/// The item: its tables and their sidecars (see the module's documentation).
pub fn bifurcation(ctx: &Context) -> Result<Vec<PathBuf>> {
    let t = Instant::now();
    let mut files = Vec::new();
    let a0 = 0.005;
    let horizon = if ctx.quick { 1000.0 } else { 4000.0 };
    let (branch, threshold) = branch_in_a(ctx, a0, horizon, t, &mut files)?;
    responses(ctx, t, &mut files)?;
    let family_a = quarter_car_family(ForcingParameter::Amplitude { omega: OMEGA });
    let diagram = diagram_in_a(ctx, t, &mut files)?;
    // 3b. what each value's attractor is, beside the branch
    files.extend(crate::bifurcation::boundary::attractors(
        ctx, &family_a, &diagram, t,
    )?);

    // 3c. the trajectory near escape: from rest around its threshold, and the attractor
    //     followed past the Neimark-Sacker point to where it is lost, resolved to 1e-8
    if let Some(ns) = branch
        .special
        .iter()
        .find(|s| s.kind == Kind::NeimarkSacker)
    {
        let y = [ns.point.x[0], ns.point.x[1], ns.point.x[2], ns.point.x[3]];
        files.extend(crate::bifurcation::attractor::near_escape(
            ctx,
            (ns.point.lambda, y),
            threshold,
            horizon,
            t,
        )?);
    }

    // 4. where the resonant orbit first bifurcates, over ω, beside the escape from rest and
    //    both Melnikov curves
    let (boundary, frequencies) =
        crate::bifurcation::boundary::stability_boundary(ctx, a0, horizon, t)?;
    files.extend(boundary);
    // 4b. the curves of those bifurcations in (ω, a), continued from them
    files.extend(crate::bifurcation::curves::curves(ctx, &frequencies, t)?);
    spectra(ctx, t, &mut files)?;
    Ok(files)
}

/// The resonant orbit at ω = 1.5 continued in a from `a0`, beside the escape threshold from
/// rest within `horizon` and both Melnikov curves: the branch and the threshold.
fn branch_in_a(
    ctx: &Context,
    a0: f64,
    horizon: f64,
    t: Instant,
    files: &mut Vec<PathBuf>,
) -> Result<(Branch, f64)> {
    let family_a = quarter_car_family(ForcingParameter::Amplitude { omega: OMEGA });
    let orbits = PeriodicOrbits::<_, 4, 20>::new(&family_a, SEGMENTS, a0)?;
    let guess = orbits.guess([0.0; 4], a0, None)?;
    let settings = Settings {
        lambda_max: 0.125,
        ds: 0.005,
        ds_max: if ctx.quick { 0.02 } else { 0.005 },
        ..Settings::default()
    };
    let branch = continuation(&orbits, &guess, a0, 1.0, &settings)?;
    // the first special point is where the orbit from a = 0 stops being the stable attractor
    let loss = branch
        .special
        .first()
        .map(|s| (s.kind.label(), s.point.lambda));
    let threshold = escape_threshold(0.10, 0.125, horizon)?;
    let p = presets::PAPER;
    let eq18 = eq18_as_printed(&p, OMEGA)?;
    let melnikov = corrected(&p, VARIANT, OMEGA)?;
    let details = json!({
        "model": "quarter car, Eqs 7-8 as printed, the paper's parameters, road a cos(1.5 tau)",
        "method": format!("multiple shooting ({SEGMENTS} segments, DOP853 with the variational equations, tolerance {:e}), pseudo-arclength continuation in a from a = {a0}, special points located by bisection in arclength to {:e}", orbits.tolerance(), settings.locate_tolerance),
        "special_points": specials(&branch),
        "stability_lost": loss.map(|(k, a)| json!({ "kind": k, "a": a })),
        "escape_threshold_from_rest": { "a": threshold, "horizon": horizon, "method": format!("bisection to {THRESHOLD_TOLERANCE:e} on escape of the orbit from rest (batched RK4, the sweep's step)") },
        "point_2_a": presets::POINT_2.a,
        "eq18_as_printed_a": eq18,
        "corrected_melnikov_a": melnikov,
        "columns": branch_columns(),
    });
    files.extend(ctx.write_table(
        "bifurcation",
        "bifurcation_branch_a",
        &branch_table("a [forcing amplitude]", &orbits, &branch)?,
        t,
        details,
    )?);
    Ok((branch, threshold))
}

/// The frequency responses at a = 0.04, 0.08 (point '1') and 0.12115 (point '2'),
/// continued down ω from 4 (quick: 0.08 only).
fn responses(ctx: &Context, t: Instant, files: &mut Vec<PathBuf>) -> Result<()> {
    let response_amps: &[(f64, &str)] = if ctx.quick {
        &[(0.08, "0p08")]
    } else {
        &[(0.04, "0p04"), (0.08, "0p08"), (0.12115, "0p12115")]
    };
    for &(a_fr, tag) in response_amps {
        let family_w = quarter_car_family(ForcingParameter::Frequency { a: a_fr });
        let (w0, w_end) = RESPONSE_OMEGAS;
        let orbits_w = PeriodicOrbits::<_, 4, 20>::new(&family_w, SEGMENTS, w0)?;
        let guess = orbits_w.guess([0.0; 4], w0, None)?;
        let settings_w = Settings {
            lambda_min: w_end,
            ds: 0.01,
            ds_max: if ctx.quick { 0.05 } else { 0.02 },
            max_points: 3000,
            ..Settings::default()
        };
        // a branch that runs into orbits that blow up ends there: keep what was found
        let (response, ended) = match continuation(&orbits_w, &guess, w0, -1.0, &settings_w) {
            Ok(b) => (b, None),
            Err(roadchaos_bifurcation::BifurcationError::StepUnderflow {
                branch,
                last_lambda,
                ..
            }) => (*branch, Some(last_lambda)),
            Err(e) => return Err(e.into()),
        };
        files.extend(ctx.write_table(
            "bifurcation",
            &format!("bifurcation_response_a{tag}"),
            &branch_table("omega [rad/time]", &orbits_w, &response)?,
            t,
            json!({
                "model": format!("quarter car, Eqs 7-8 as printed, the paper's parameters, road {a_fr} cos(omega tau)"),
                "a": a_fr,
                "method": format!("the orbit through the state one forcing period after rest at omega = {w0}, continued down omega to {w_end}"),
                "special_points": specials(&response),
                "ended_early_at_omega": ended,
                "columns": branch_columns(),
            }),
        )?);
    }
    Ok(())
}

/// The brute-force stroboscopic diagram up and down a at ω = 1.5.
fn diagram_in_a(ctx: &Context, t: Instant, files: &mut Vec<PathBuf>) -> Result<Diagram<4>> {
    let family_a = quarter_car_family(ForcingParameter::Amplitude { omega: OMEGA });
    let (count, ds) = if ctx.quick {
        (
            40,
            DiagramSettings {
                transient_periods: 50,
                strobe_points: 10,
                steps_per_period: 256,
            },
        )
    } else {
        (
            400,
            DiagramSettings {
                transient_periods: 200,
                strobe_points: 100,
                steps_per_period: 256,
            },
        )
    };
    let amps: Vec<f64> = (0..count)
        .map(|i| 0.10 + 0.0225 * i as f64 / (count - 1) as f64)
        .collect();
    let osc = QuarterCarOscillator::new(presets::PAPER, VARIANT)?;
    let diagram = stroboscopic(
        &family_a,
        &amps,
        [0.0; 4],
        &ds,
        &|y| osc.escaped(y),
        &Progress::new(),
    )?;
    let escaped = (
        diagram.up.strobe.iter().filter(|s| s.is_none()).count(),
        diagram.down.strobe.iter().filter(|s| s.is_none()).count(),
    );
    let csv = diagram_table(&diagram, "a [forcing amplitude]", &osc.component_names());
    // the largest a the up-sweep survives on its attractor, and the spread of its section there
    // (an invariant curve grows from a Neimark-Sacker point; a fixed point has none)
    let survived: Vec<(f64, f64)> = diagram
        .up
        .lambda
        .iter()
        .zip(&diagram.up.strobe)
        .take_while(|(_, s)| s.is_some())
        .map(|(a, s)| {
            let ys: Vec<f64> = s.iter().flatten().map(|y| y[0]).collect();
            let spread = ys.iter().fold(f64::NEG_INFINITY, |m, &v| m.max(v))
                - ys.iter().fold(f64::INFINITY, |m, &v| m.min(v));
            (*a, spread)
        })
        .collect();
    let up_last = survived.last().copied();
    files.extend(ctx.write_table(
        "bifurcation",
        "bifurcation_diagram_omega1p5",
        &csv,
        t,
        json!({
            "method": "RK4 with a whole number of steps per forcing period; at each a the state left by the previous a integrated for the transient, then sampled once per period (phase 0); up and down the a values; an escaped state restarts the next a from rest",
            "settings": { "values": count, "transient_periods": ds.transient_periods, "strobe_points": ds.strobe_points, "steps_per_period": ds.steps_per_period },
            "escaped_values": { "up": escaped.0, "down": escaped.1 },
            "up_sweep_last_bounded": up_last.map(|(a, spread)| json!({ "a": a, "section_spread_y": spread })),
            "up_sweep_section_spread_y": survived.iter().rev().take(8).rev().map(|(a, s)| json!([a, s])).collect::<Vec<_>>(),
        }),
    )?);
    Ok(diagram)
}

/// The Lyapunov spectra of points '1' and '2' from rest. Point '1' settles on the resonant
/// orbit: its first `SPECTRUM_TRANSIENT` time units are discarded and its spectrum is checked
/// against the orbit's Floquet exponents. Point '2' escapes: its spectrum is that of the
/// transient, up to 100 time units before the escape.
fn spectra(ctx: &Context, t: Instant, files: &mut Vec<PathBuf>) -> Result<()> {
    let osc = QuarterCarOscillator::new(presets::PAPER, VARIANT)?;
    let mut csv = Csv::new(&[
        "point",
        "lambda_1 [1/time]",
        "lambda_2 [1/time]",
        "lambda_3 [1/time]",
        "lambda_4 [1/time]",
        "sum [1/time]",
        "jacobian_trace [1/time]",
        "kaplan_yorke [1]",
        "time [time]",
        "transient [time]",
        "floquet_largest_difference [1/time]",
    ]);
    let longest = if ctx.quick { 300.0 } else { 3000.0 };
    let (h, _) = roadchaos_escape::rk4_step(OMEGA);
    let mut windows = Vec::new();
    let mut floquet = Vec::new();
    for (k, road) in [presets::POINT_1, presets::POINT_2].iter().enumerate() {
        let escape = escape_times(
            &osc,
            road.omega,
            road.a,
            &[osc.rest()],
            h,
            longest + BEFORE_ESCAPE,
            &Progress::new(),
        )?[0];
        let (transient, duration) = match escape {
            Some(te) => (0.0, (te - BEFORE_ESCAPE).min(longest)),
            None => (SPECTRUM_TRANSIENT, SPECTRUM_DURATION),
        };
        windows.push(json!({ "point": k + 1, "escape_from_rest": escape, "transient": transient, "time": duration }));
        let sys = car(road.a, road.omega);
        let s = LyapunovSettings {
            transient,
            duration,
            renormalise_every: 1.0,
            tolerance: SPECTRUM_TOLERANCE,
        };
        let sp = lyapunov_spectrum::<_, 4, 20>(&sys, 0.0, [0.0; 4], &s)?;
        // the orbit a bounded run settles on: corrected from the state one period after rest
        let orbit_exponents = match escape {
            Some(_) => None,
            None => Some(orbit_floquet_exponents(road.a)?),
        };
        let difference = orbit_exponents.as_ref().map(|f| {
            sp.exponents
                .iter()
                .zip(f)
                .fold(0.0f64, |m, (l, q)| m.max((l - q).abs()))
        });
        floquet.push(json!({ "point": k + 1, "floquet_exponents": orbit_exponents }));
        let j = sys.jacobian(0.0, &[0.0; 4]);
        let trace = (0..4).map(|i| j[(i, i)]).sum::<f64>();
        let mut row = vec![Cell::Int(k as i64 + 1)];
        row.extend(sp.exponents.iter().map(|&l| Cell::Float(l)));
        row.extend([
            Cell::Float(sp.sum()),
            Cell::Float(trace),
            Cell::Float(sp.kaplan_yorke),
            Cell::Float(sp.time),
            Cell::Float(transient),
            difference.into(),
        ]);
        csv.cells(&row);
    }
    files.extend(ctx.write_table(
        "bifurcation",
        "bifurcation_spectrum",
        &csv,
        t,
        json!({
            "method": format!("QR re-orthonormalisation of the fundamental matrix every time unit (faer), DOP853 {SPECTRUM_TOLERANCE:e}, from rest: the exponents are time averages over [transient, transient + time]; point '2' up to {BEFORE_ESCAPE} time units before its escape from rest (batched RK4), point '1' after a transient of {SPECTRUM_TRANSIENT}"),
            "windows": windows,
            "floquet": floquet,
            "check": "the sum of the exponents equals the Jacobian's trace, which is constant for this model (linear damping); a run that settles on a periodic orbit has the orbit's Floquet exponents ln|mu|/T (multiple shooting) as its spectrum",
            "columns": {
                "floquet_largest_difference [1/time]": "largest |lambda_i - ln|mu_i|/T| against the Floquet exponents of the periodic orbit the run settles on; empty for a run that escapes",
            },
        }),
    )?);
    Ok(())
}

/// The Floquet exponents of the resonant orbit at ω = 1.5 and amplitude `a`, largest first.
fn orbit_floquet_exponents(a: f64) -> Result<Vec<f64>> {
    let family = quarter_car_family(ForcingParameter::Amplitude { omega: OMEGA });
    let orbits = PeriodicOrbits::<_, 4, 20>::new(&family, SEGMENTS, a)?;
    let guess = orbits.guess([0.0; 4], a, None)?;
    let x = correct(&orbits, &guess, a, &Settings::default())?;
    orbits.floquet_exponents(&x, a).map_err(Error::from)
}
