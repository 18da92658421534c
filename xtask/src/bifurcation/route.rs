//! `--extended` item `attractors`: the quarter car at ω = 1.5 told by its attractors — the
//! basins of every attractor at point '1' and just below the escape from rest, every basin's
//! share along a (the erosion profile), and the route from rest to escape: which attractor the
//! state from rest settles on, where that attractor is born (followed down a), what it is
//! (rotation number, Lyapunov spectrum) and where it is lost (followed up a, by bisection),
//! beside the escape threshold from rest.

use std::path::PathBuf;
use std::time::Instant;

use roadchaos_bifurcation::{DiagramSettings, ForcingParameter, attractor_lost, follow};
use roadchaos_chaos::{LyapunovSettings, lyapunov_spectrum, rotation_number};
use roadchaos_escape::{
    AttractorBasin, AttractorKind, FractionsAlong, Label, Mapping, Oscillator, Progress,
    attractor_basin, fractions_along,
};
use roadchaos_files::plot::{Axes, attractor_map_svg};
use roadchaos_files::{
    attractor_label_table, attractor_name, attractor_table, fractions_along_table, track_name,
    tracks_table,
};
use roadchaos_model::{QuarterCarOscillator, Variant, barrier_energy, presets, saddle};
use serde_json::{Value, json};

use crate::bifurcation::boundary::escape_threshold_at;
use crate::context::{Context, quarter_car as car, quarter_car_family};
use crate::error::Result;
use crate::output::{Cell, Csv, write_atomic};

const OMEGA: f64 = 1.5;
/// Between the birth of the attractor the state from rest settles on and the escape from rest.
const NEAR_ESCAPE: f64 = 0.1208;
/// The bisection's tolerance for where the rest state's attractor is lost (forcing amplitude).
const LOSS_TOLERANCE: f64 = 1e-9;
/// DOP853's tolerance for the Lyapunov spectra.
const SPECTRUM_TOLERANCE: f64 = 1e-10;
/// A followed section whose spread in y over its last quarter is below this share of its first
/// quarter's is a transient spiralling onto the resonant orbit, not the invariant set.
const SHRINKING: f64 = 0.5;

/// The item's tables, figures and sidecars (see the module's documentation).
pub fn attractors(ctx: &Context) -> Result<Vec<PathBuf>> {
    let t = Instant::now();
    let osc = QuarterCarOscillator::new(presets::PAPER, Variant::AsPrinted)?;
    let mapping = Mapping {
        max_periods: if ctx.quick { 4000 } else { 20_000 },
        ..Mapping::default()
    };
    // the unforced well's extent: |y| to the saddle, |v| to the barrier's speed
    let (ys, vs) = (
        saddle(presets::PAPER.a3)?,
        (2.0 * barrier_energy(presets::PAPER.a3)?).sqrt(),
    );
    let axis = |half: f64, k: usize| -> Vec<f64> {
        (0..k)
            .map(|i| -half + 2.0 * half * i as f64 / (k - 1) as f64)
            .collect()
    };
    let k = if ctx.quick { 24 } else { 120 };
    let (q0, p0) = (axis(ys, k), axis(vs, k));
    let mut files = Vec::new();
    for (a, name) in [(0.08, "basin_a0p08"), (NEAR_ESCAPE, "basin_a0p1208")] {
        let b = attractor_basin(&osc, OMEGA, a, &q0, &p0, &mapping, &Progress::new())?;
        files.extend(basin_files(ctx, &osc, &b, name, t)?);
    }
    let k = if ctx.quick { 16 } else { 61 };
    let (q0, p0) = (axis(ys, k), axis(vs, k));
    let (coarse, fine) = if ctx.quick {
        ((0.02, 0.02), 1e-4)
    } else {
        ((0.01, 0.004), 2e-5)
    };
    let mut path: Vec<(f64, f64)> = (0..)
        .map(|i| (OMEGA, round10(coarse.0 + coarse.1 * f64::from(i))))
        .take_while(|&(_, a)| a < 0.1199)
        .collect();
    path.extend(
        (0..)
            .map(|i| (OMEGA, round10(0.12 + fine * f64::from(i))))
            .take_while(|&(_, a)| a <= 0.12101),
    );
    let along = fractions_along(
        &osc,
        &path,
        &q0,
        &p0,
        &mapping,
        f64::INFINITY,
        &Progress::new(),
    )?;
    files.extend(along_files(ctx, &osc, &along, &mapping, t)?);
    files.extend(route(ctx, &along, fine, t)?);
    Ok(files)
}

/// `x` rounded to 10 decimals: the path's values as the tables print them.
fn round10(x: f64) -> f64 {
    (x * 1e10).round() / 1e10
}

/// One basin's label table, attractors table (both with a sidecar) and figure.
fn basin_files(
    ctx: &Context,
    osc: &QuarterCarOscillator,
    b: &AttractorBasin<4>,
    name: &str,
    t: Instant,
) -> Result<Vec<PathBuf>> {
    let shares: serde_json::Map<String, Value> = b
        .attractors
        .iter()
        .enumerate()
        .map(|(k, at)| {
            (
                attractor_name(k),
                json!({ "cells": at.cells, "fraction": at.cells as f64 / b.labels.len() as f64,
                    "kind": kind_name(at.kind), "lyapunov": at.lyapunov, "rotation_number": at.rotation }),
            )
        })
        .collect();
    let from_rest = match b.from_rest {
        Label::Attractor(k) => attractor_name(k as usize),
        Label::Escaped(_) => "escaped".to_owned(),
    };
    let details = json!({
        "omega": OMEGA, "a": b.a, "grid": [b.q0.len(), b.p0.len()],
        "initial": "y0 across the unforced well (|y| to the saddle), v0 to the barrier's speed; x2 and dx2 on the unsprung steady state of Eq. 9",
        "mapping": { "max_periods": b.mapping.max_periods, "tolerance": b.mapping.tolerance, "max_period": b.mapping.max_period },
        "attractors": shares,
        "from_rest": from_rest,
        "cli": format!("roadchaos basin --omega {OMEGA} --a {} --y0 {}:{}:{} --v0 {}:{}:{} --max-periods {} --attractors ATT.csv --out LABELS.csv (with every measure)",
            b.a, b.q0[0], b.q0[b.q0.len() - 1], b.q0.len(), b.p0[0], b.p0[b.p0.len() - 1], b.p0.len(), b.mapping.max_periods),
    });
    let mut files = ctx.write_table(
        "attractors",
        name,
        &attractor_label_table(b, "y0", "v0", None),
        t,
        details.clone(),
    )?;
    files.extend(ctx.write_table(
        "attractors",
        &format!("{name}_attractors"),
        &attractor_table(&b.attractors, &osc.component_names()),
        t,
        details,
    )?);
    let title = format!("Basins of every attractor at ω = {OMEGA}, a = {}", b.a);
    let axes = Axes {
        title: &title,
        x: "initial y [units of a]",
        y: "initial v = dy/dτ [units of a]",
        log_x: false,
        log_y: false,
    };
    let svg = ctx.out.join("attractors").join(format!("{name}.svg"));
    write_atomic(&svg, attractor_map_svg(&axes, b)?.as_bytes())?;
    files.push(svg);
    Ok(files)
}

/// A kind's name in the tables.
fn kind_name(kind: AttractorKind) -> String {
    match kind {
        AttractorKind::Periodic(k) => format!("periodic, {k} forcing period(s)"),
        AttractorKind::Aperiodic => "aperiodic".to_owned(),
    }
}

/// The shares along a and the tracks' points, with their births, deaths and the rest state's
/// track at each forcing.
fn along_files(
    ctx: &Context,
    osc: &QuarterCarOscillator,
    f: &FractionsAlong<4>,
    mapping: &Mapping,
    t: Instant,
) -> Result<Vec<PathBuf>> {
    let a = |i: usize| f.forcings[i].1;
    let tracks: serde_json::Map<String, Value> = f
        .tracks
        .iter()
        .enumerate()
        .map(|(k, tr)| {
            (
                track_name(k),
                json!({ "born_at_a": (tr.born > 0).then(|| a(tr.born)), "died_at_a": tr.died.map(a),
                    "largest_fraction": tr.states.iter().flatten().map(|s| s.fraction).fold(0.0, f64::max) }),
            )
        })
        .collect();
    let details = json!({
        "omega": OMEGA, "grid": f.cells, "max_periods": mapping.max_periods,
        "path": "a from 0.01 by 0.004 (quick: 0.02 by 0.02) below 0.12, then from 0.12 by 2e-5 (quick: 1e-4) to 0.121",
        "tracks": tracks,
        "matching": "an attractor continues the track of the previous forcing whose strobe set is nearest (Hausdorff, max norm), nearest pairs first; born_at_a empty for the path's start, died_at_a empty past its end",
        "columns": { "reached_from_rest": "whether the state from rest (all four components 0) goes there" },
    });
    let mut files = ctx.write_table(
        "attractors",
        "shares_along_a",
        &fractions_along_table(f),
        t,
        details.clone(),
    )?;
    files.extend(ctx.write_table(
        "attractors",
        "tracks_along_a",
        &tracks_table(f, &osc.component_names()),
        t,
        details,
    )?);
    Ok(files)
}

/// The route from rest to escape along the fine part of the path (from a = 0.12, at spacing
/// `fine`): the attractor the state from rest last settles on, at each forcing where it is there
/// (share, rotation number, spectrum, spread), where it is born and where it is lost, beside the
/// escape threshold from rest.
fn route(ctx: &Context, f: &FractionsAlong<4>, fine: f64, t: Instant) -> Result<Vec<PathBuf>> {
    let a = |i: usize| f.forcings[i].1;
    let last = f
        .from_rest
        .iter()
        .rposition(Option::is_some)
        .ok_or("the state from rest escapes at every forcing of the path")?;
    if last + 1 == f.forcings.len() {
        return Err("the state from rest stays to the path's end (a = 0.121)".into());
    }
    let on = f.from_rest[last].expect("bounded at last");
    let first = (0..=last)
        .rev()
        .take_while(|&i| f.from_rest[i] == Some(on))
        .last()
        .expect("at least last");
    let orbit = f.from_rest[0];
    let family = quarter_car_family(ForcingParameter::Amplitude { omega: OMEGA });
    let osc = QuarterCarOscillator::new(presets::PAPER, Variant::AsPrinted)?;
    let escaped = |y: &[f64; 4]| osc.escaped(y);
    let ds = DiagramSettings {
        transient_periods: if ctx.quick { 100 } else { 500 },
        strobe_points: if ctx.quick { 200 } else { 1000 },
        steps_per_period: 256,
    };
    let spectrum_time = if ctx.quick { 200.0 } else { 4000.0 };
    let track = &f.tracks[on];
    let (table, largest_lambda) = route_table(f, on, orbit, spectrum_time)?;
    // born: followed down a from where the grid first finds it, until its section shrinks
    let birth = if track.born > 0 {
        let start = *track.states[track.born]
            .as_ref()
            .expect("born there")
            .points
            .last()
            .expect("points");
        let down: Vec<f64> = (1..=200)
            .map(|j| round10(a(track.born) - fine * f64::from(j) / 20.0))
            .collect();
        let s = follow(&family, &down, start, &ds, &escaped)?;
        let gone = s
            .strobe
            .iter()
            .position(|p| p.as_deref().is_none_or(shrinking));
        json!({ "first_on_grid_a": a(track.born), "previous_grid_a": a(track.born - 1),
            "followed_down_last_kept_a": gone.map_or(down[down.len() - 1], |g| if g == 0 { a(track.born) } else { down[g - 1] }),
            "followed_down_gone_a": gone.map(|g| down[g]) })
    } else {
        json!({ "first_on_grid_a": a(0), "previous_grid_a": null })
    };
    // lost: followed up a from its last forcing on the path, by bisection
    let loss = match track.died {
        Some(d) => {
            let start = *track.states[d - 1]
                .as_ref()
                .expect("there before")
                .points
                .last()
                .expect("points");
            match attractor_lost(
                &family,
                a(d - 1),
                start,
                a(d),
                LOSS_TOLERANCE,
                &ds,
                &escaped,
            ) {
                Ok(l) => {
                    json!({ "last_bounded_a": l.last_bounded, "first_lost_a": l.first_lost, "trials": l.trials.lambda.len() })
                }
                Err(e) => json!({ "not_found": e.to_string() }),
            }
        }
        None => json!({ "not_found": "the attractor is there to the path's end" }),
    };
    let horizon = if ctx.quick { 1000.0 } else { 4000.0 };
    let threshold = match escape_threshold_at(OMEGA, a(last), a(last + 1), horizon) {
        Ok(x) => json!({ "a": x, "horizon": horizon }),
        Err(e) => json!({ "not_found": e.to_string() }),
    };
    ctx.write_table(
        "attractors",
        "route_to_escape",
        &table,
        t,
        json!({
            "omega": OMEGA,
            "attractor_from_rest": track_name(on),
            "resonant_orbit": orbit.map(track_name),
            "from_rest_reaches_it_from_a": a(first),
            "from_rest_last_bounded_a": a(last), "from_rest_escapes_at_a": a(last + 1),
            "escape_threshold_from_rest": threshold,
            "born": birth, "lost": loss,
            "largest_lambda_1": largest_lambda,
            "spectrum_time": spectrum_time,
            "method": format!("the attractor the state from rest settles on at the last a of the path where it stays (the basins along a, tracks_along_a); at each a where it is there: its share of the grid, the resonant orbit's, its rotation number about its centroid (aperiodic) and its Lyapunov spectrum from its last strobe point over {spectrum_time} time units (DOP853 {SPECTRUM_TOLERANCE:e}). Born: followed down a in steps of {} from where the grid first finds it ({} transient periods, {} section points, RK4 {} steps per period) until its section's spread in y over the last quarter falls below {SHRINKING} of the first quarter's (a spiral onto the resonant orbit). Lost: followed up a from the last forcing where the grid finds it, bisection to {LOSS_TOLERANCE:e}. The escape threshold from rest: bisection between the path's last bounded and first escaping a within the horizon", fine / 20.0, ds.transient_periods, ds.strobe_points, ds.steps_per_period),
            "columns": {
                "rotation_number [turns per period]": "empty for a periodic orbit",
                "lambda_k [1/time]": "the spectrum in decreasing order; empty where the state escaped within the spectrum's time",
            },
        }),
    )
}

/// Whether a followed section shrinks: its spread in y over the last quarter below
/// [`SHRINKING`] of its first quarter's.
fn shrinking(points: &[[f64; 4]]) -> bool {
    let spread = |p: &[[f64; 4]]| {
        let ys = p.iter().map(|y| y[0]);
        ys.clone().fold(f64::NEG_INFINITY, f64::max) - ys.fold(f64::INFINITY, f64::min)
    };
    let q = points.len() / 4;
    q == 0 || spread(&points[points.len() - q..]) < SHRINKING * spread(&points[..q])
}

/// The rest state's attractor `on` at each forcing of the path from a = 0.12 where it is
/// there, beside the resonant orbit's share (`orbit`): the table and the largest λ₁ where
/// the state from rest goes there.
fn route_table(
    f: &FractionsAlong<4>,
    on: usize,
    orbit: Option<usize>,
    spectrum_time: f64,
) -> Result<(Csv, f64)> {
    let mut csv = Csv::new(&[
        "a [forcing amplitude]",
        "kind",
        "fraction [share of cells]",
        "resonant_orbit_fraction [share of cells]",
        "reached_from_rest",
        "rotation_number [turns per period]",
        "lambda_1 [1/time]",
        "lambda_2 [1/time]",
        "lambda_3 [1/time]",
        "lambda_4 [1/time]",
        "spread_y [a units]",
    ]);
    let mut largest = f64::NEG_INFINITY;
    for (i, &(omega, a)) in f
        .forcings
        .iter()
        .enumerate()
        .filter(|(_, x)| x.1 >= 0.12 - 1e-12)
    {
        let Some(s) = &f.tracks[on].states[i] else {
            continue;
        };
        let orbit_share = orbit
            .and_then(|o| f.tracks[o].states[i].as_ref())
            .map(|o| o.fraction);
        let rotation = match s.kind {
            AttractorKind::Aperiodic => Some(rotation_number(&s.points)?),
            AttractorKind::Periodic(_) => None,
        };
        let last = *s.points.last().expect("points");
        let settings = LyapunovSettings {
            transient: 0.0,
            duration: spectrum_time,
            renormalise_every: 1.0,
            tolerance: SPECTRUM_TOLERANCE,
        };
        let spectrum = lyapunov_spectrum::<_, 4, 20>(&car(a, omega), 0.0, last, &settings).ok();
        let ys = s.points.iter().map(|p| p[0]);
        let spread =
            ys.clone().fold(f64::NEG_INFINITY, f64::max) - ys.fold(f64::INFINITY, f64::min);
        let mut row = vec![
            Cell::Float(a),
            Cell::Label(match s.kind {
                AttractorKind::Periodic(_) => "periodic",
                AttractorKind::Aperiodic => "aperiodic",
            }),
            Cell::Float(s.fraction),
            orbit_share.into(),
            Cell::Label(if f.from_rest[i] == Some(on) {
                "true"
            } else {
                "false"
            }),
            rotation.into(),
        ];
        match spectrum {
            Some(sp) => {
                let mut l = sp.exponents.clone();
                l.sort_by(|x, y| y.total_cmp(x));
                if f.from_rest[i] == Some(on) {
                    largest = largest.max(l[0]);
                }
                row.extend(l.into_iter().map(Cell::Float));
            }
            None => row.extend([Cell::Missing; 4]),
        }
        row.push(Cell::Float(spread));
        csv.cells(&row);
    }
    Ok((csv, largest))
}
