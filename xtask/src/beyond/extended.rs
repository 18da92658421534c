//! `cargo xtask reproduce --extended`: beyond the paper — escape statistics, basin erosion, RQA
//! along the escape transient, and the simulated escape boundary beside the Melnikov curves.

use std::path::PathBuf;
use std::time::Instant;

use roadchaos_chaos::{escape_rate, survival};
use roadchaos_escape::{
    Axis, CHAOTIC_K, CHAOTIC_LYAPUNOV, Class, LANES, MAX_STEP, MIN_PERIODS, PERIODIC_LYAPUNOV,
    RunLength, Settling, basin as safe_basin, escape_times, sweep,
};
use roadchaos_files::{basin_table, sweep_table};
use roadchaos_melnikov::{corrected, eq18_as_printed, helmholtz_critical_forcing};
use roadchaos_model::{HelmholtzThompson, QuarterCarOscillator, Variant, presets, saddle};
use roadchaos_rqa::{Engine, Norm, Points, Profile, Settings, line_bootstrap, windowed_rqa};
use serde_json::json;

use crate::context::{Context, Window, simulate_from, sprung_grid};
use crate::error::{Error, Result};
use crate::output::{Cell, Csv};
use crate::plot::{Axes, Series};
use roadchaos_parallel::Progress;

/// Escape-time distribution of point '2' over initial states near the well bottom: survival
/// function and escape rate (the paper's 3844.25 is one draw).
pub fn escape_stats(ctx: &Context) -> Result<Vec<PathBuf>> {
    let t = Instant::now();
    let (k, horizon) = if ctx.quick { (8, 500.0) } else { (32, 5000.0) };
    let ics = sprung_grid(k, 0.05);
    let road = presets::POINT_2;
    let h = 0.005;
    let car = QuarterCarOscillator::new(presets::PAPER, Variant::AsPrinted)?;
    let times = escape_times(&car, road.omega, road.a, &ics, h, horizon, &Progress::new())?;
    let mut csv = Csv::new(&["t [A1 t]", "P(T > t) [1]"]);
    for (tt, p) in survival(&times, horizon) {
        csv.row(&[tt, p]);
    }
    let t_min = 0.1 * horizon;
    let rate = escape_rate(&times, t_min, horizon).ok();
    let escaped = times.iter().flatten().count();
    ctx.write_table("extended", "escape_survival", &csv, t, json!({
        "point": "'2' (a = 0.12115, omega = 1.5), printed Eq. 8", "initial_states": format!("{k}×{k} grid (y0, v0) in [-0.05, 0.05]², x2 = dx2 = 0"),
        "integrator": format!("RK4, h = {h}, batches of {LANES}"), "horizon": horizon, "escaped": escaped, "of": times.len(),
        "escape_rate_tail_from": t_min, "kappa": rate.map(|r| r.kappa), "kappa_95": rate.map(|r| [r.lower, r.upper]),
        "mean_escape_time_1_over_kappa": rate.map(|r| 1.0 / r.kappa), "paper_interval": 3844.25,
    }))
}

/// Basin erosion at ω = 1.5: initial states (y0, v0) inside the well, the unsprung mass on its
/// steady state, that have not escaped by the horizon, as a function of a (global and local
/// integrity, integrity factor), and the basin at a = 0.08.
pub fn basin(ctx: &Context) -> Result<Vec<PathBuf>> {
    let (k, horizon, amps): (usize, f64, &[f64]) = if ctx.quick {
        (16, 100.0, &[0.02, 0.08, 0.12115])
    } else {
        (
            64,
            200.0,
            &[0.005, 0.02, 0.05, 0.08, 0.1, 0.12115, 0.15, 0.2],
        )
    };
    let ys = saddle(presets::PAPER.a3)?;
    let axis = |lo: f64, hi: f64| -> Vec<f64> {
        (0..k)
            .map(|i| lo + (hi - lo) * i as f64 / (k - 1) as f64)
            .collect()
    };
    let (y0, v0) = (axis(-1.2 * ys, 1.2 * ys), axis(-0.3, 0.3));
    let mut files = Vec::new();
    let t = Instant::now();
    let mut gim = Csv::new(&["a [forcing amplitude]", "GIM [1]", "LIM [1]", "IF [1]"]);
    let mut well = 0;
    let car = QuarterCarOscillator::new(presets::PAPER, Variant::AsPrinted)?;
    for &a in amps {
        let b = safe_basin(&car, 1.5, a, &y0, &v0, 0.01, horizon, &Progress::new())?;
        well = b.well_points();
        gim.row(&[a, b.gim(), b.lim(), b.integrity_factor()]);
        if (a - 0.08).abs() < 1e-12 {
            files.push(crate::grid_figures::basin_map(
                &ctx.out.join("extended"),
                "basin_a0p08",
                &Axes {
                    title: "Safe basin at ω = 1.5, a = 0.08",
                    x: "initial y [units of a]",
                    y: "initial v = dy/dτ [units of a]",
                    log_x: false,
                    log_y: false,
                },
                &b,
                1.5,
            )?);
            files.extend(ctx.write_table(
                "extended",
                "basin_a0p08",
                &basin_table(&b, "y0", "v0"),
                t,
                json!({ "omega": 1.5, "a": 0.08, "horizon": horizon, "grid": format!("{k}×{k}"), "unsprung_initial": b.initial[0][2..],
                    "columns": { "escape_time [time]": "empty if the state stayed to the horizon", "in_well": "inside the unforced well" } }),
            )?);
        }
    }
    files.extend(ctx.write_table("extended", "integrity", &gim, t, json!({
        "omega": 1.5, "variant": "printed Eq. 8", "horizon": horizon, "integrator": format!("RK4, h = 0.01, batches of {LANES}"),
        "grid": format!("{k}×{k} (y0, v0), x2 and dx2 on the unsprung steady state x2 = A cos(phi - psi) of Eq. 9"), "well_states": well,
        "measure": "global integrity measure: safe states / states of the well (H0 < barrier, |y| < ys)",
        "LIM_IF": "radius of the largest safe disc around the origin (LIM) and anywhere (IF) in the (y0, v0) plane, over the same radii of the unforced well (Soliman & Thompson)",
        "cli": "roadchaos basin --omega 1.5 --a A computes one amplitude",
        "columns": { "GIM [1]": "global integrity measure: the safe fraction of the well", "LIM [1]": "local integrity measure at the origin", "IF [1]": "integrity factor" },
    }))?);
    Ok(files)
}

/// The seed of the windowed RQA's confidence band.
const BAND_SEED: u64 = 1;

/// Windowed RQA along the transient of point '2' that ends in escape (Fig. 7's run), with the
/// confidence band of DET and LAM and each window's p-values against it.
pub fn windowed(ctx: &Context) -> Result<Vec<PathBuf>> {
    let t = Instant::now();
    let run = simulate_from(
        presets::POINT_2,
        Variant::AsPrinted,
        [0.0; 4],
        &Window {
            discard: 0.0,
            record: 2000.0,
        },
    )?;
    let stride = 10; // 0.0418 time units: the raw δt samples lie far inside ε (see Table 1)
    let rows: Vec<&(f64, [f64; 4])> = run.samples.iter().step_by(stride).collect();
    let p = Points::from_columns(vec![
        rows.iter().map(|r| r.1[0]).collect(),
        rows.iter().map(|r| r.1[2]).collect(),
    ])?;
    let (window, step) = if ctx.quick { (400, 400) } else { (500, 100) };
    let settings = Settings::new(Norm::Euclidean, 0.01, Profile::Paper);
    let w = windowed_rqa(
        &p,
        &settings,
        window,
        step,
        Engine::MatrixFree,
        &Progress::new(),
    )?;
    // the confidence band: bootstrap samples of the windows' pooled line lengths
    let draws = if ctx.quick { 199 } else { 999 };
    let band = line_bootstrap(&w, &settings.conventions, draws, BAND_SEED)?;
    let bands = band.bands();
    let quantiles = |name: &str| -> Result<[f64; 5]> {
        bands
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, b)| b.quantiles)
            .ok_or_else(|| format!("no band of {name}"))
            .map_err(Error::from)
    };
    let (det, lam) = (quantiles("DET")?, quantiles("LAM")?);
    let mut csv = Csv::new(&[
        "window_start [A1 t]",
        "RR [1]",
        "DET [1]",
        "LAM [1]",
        "L_ENTR [1]",
        "DET_q0.05 [1]",
        "DET_q0.95 [1]",
        "LAM_q0.05 [1]",
        "LAM_q0.95 [1]",
        "DET_p_two_sided [1]",
        "LAM_p_two_sided [1]",
    ]);
    for x in &w {
        let m = x.analysis.measures;
        let p = band.significance(x);
        let p_of = |name: &str| -> Result<f64> {
            p.iter()
                .find(|(n, _)| *n == name)
                .map(|(_, s)| s.p_two_sided)
                .ok_or_else(|| format!("no p-value of {name}"))
                .map_err(Error::from)
        };
        csv.row(&[
            rows[x.start].0,
            m.rr,
            m.det,
            m.lam,
            m.entr,
            det[1],
            det[3],
            lam[1],
            lam[3],
            p_of("DET")?,
            p_of("LAM")?,
        ]);
    }
    ctx.write_table("extended", "windowed_rqa", &csv, t, json!({
        "series": "point '2', printed Eq. 8, from rest, up to the escape", "escaped_at": run.escaped_at,
        "embedding": "[y, x2]", "epsilon": 0.01, "sample_stride": stride, "window_samples": window, "step_samples": step,
        "confidence": {
            "method": "bootstrap of the line lengths of all windows pooled (Marwan, Schinkel & Kurths 2013): each sample a window's mean number of diagonal, vertical and white lines drawn with replacement; the band is the 5 and 95 % quantiles of the samples' DET and LAM",
            "draws": draws, "seed": BAND_SEED, "lines_per_sample": band.lines,
            "p_two_sided": "each window's rank p-value against the samples, two-sided: a small one says the window leaves what a series without change gives",
        },
    }))
}

/// The simulated chaos and escape boundaries along ω beside the Melnikov curves: every point of
/// an (ω, a) grid classified from rest as `roadchaos sweep` does (escape, or Lyapunov exponent
/// and 0-1 test), and per ω the smallest a that is chaotic or escapes, with its ratio to Eq. 18
/// as printed and to the corrected critical amplitude.
pub fn boundary(ctx: &Context) -> Result<Vec<PathBuf>> {
    let mut files = boundary_of(ctx, Variant::AsPrinted, "")?;
    files.extend(boundary_of(ctx, Variant::Derived, "_derived")?);
    Ok(files)
}

/// [`boundary`] for one model variant; file names end in `suffix`.
fn boundary_of(ctx: &Context, variant: Variant, suffix: &str) -> Result<Vec<PathBuf>> {
    let t = Instant::now();
    let (nw, na, time) = if ctx.quick {
        (4, 10, 300.0)
    } else {
        (30, 40, 1000.0)
    };
    let (a_lo, a_hi) = (1e-3_f64, 0.5_f64);
    let omegas: Vec<f64> = (0..nw)
        .map(|i| 0.5 + 3.5 * i as f64 / (nw - 1) as f64)
        .collect();
    let amps: Vec<f64> = (0..na)
        .map(|i| a_lo * (a_hi / a_lo).powf(i as f64 / (na - 1) as f64))
        .collect();
    let car = QuarterCarOscillator::new(presets::PAPER, variant)?;
    let length = if ctx.full_length {
        RunLength::Full
    } else {
        RunLength::Settling(Settling::default())
    };
    let points = sweep(&car, &omegas, &amps, time, length, &Progress::new())?;
    if variant == Variant::AsPrinted {
        // set once per run: the item runs once
        let _ = ctx.classes_from_rest.set(points.clone());
    }
    let map = sweep_table(&points);
    let sidecar = json!({
        "variant": format!("{variant:?}"), "initial_state": "rest", "time": time,
        "grid": format!("{nw} omega in [0.5, 4] × {na} a log-spaced in [{a_lo}, {a_hi}]"),
        "run_length": if ctx.full_length { "full length (--full-length)" } else { "early stopping: settled periodic orbits by Newton on the period map, Floquet exponent (roadchaos_escape::classify_row_settling, default Settling)" },
        "classification": format!("as roadchaos sweep: RK4 with the tangent dynamics, a whole number of steps per forcing period (h <= {MAX_STEP}), {LANES} amplitudes per SIMD batch, stop at escape; bounded points: largest Lyapunov exponent over the second half (tangent renormalised once per period) and the 0-1 test on once-per-period samples of the second half; at least {MIN_PERIODS} periods; chaotic if lambda > {CHAOTIC_LYAPUNOV} and K > {CHAOTIC_K}, periodic if lambda < {PERIODIC_LYAPUNOV:e}, else quasi-periodic"),
    });
    let mut files = ctx.write_table(
        "extended",
        &format!("chaos_map{suffix}"),
        &map,
        t,
        sidecar.clone(),
    )?;
    // the map as a raster, both critical curves on top (where they fall inside it)
    files.push(crate::grid_figures::class_map(
        &ctx.out.join("extended"),
        &format!("chaos_map{suffix}"),
        &Axes {
            title: if suffix.is_empty() {
                "Classes from rest, Eq. 8 as printed"
            } else {
                "Classes from rest, Eq. 8 derived"
            },
            x: "forcing frequency ω",
            y: "road amplitude a",
            log_x: false,
            log_y: true,
        },
        &points,
        &crate::grid_figures::melnikov_overlay(variant, &points)?,
    )?);
    let mut csv = Csv::new(&[
        "omega [rad/time]",
        "a_chaotic_or_escaping [forcing amplitude]",
        "a_escaping [forcing amplitude]",
        "a_chaotic [forcing amplitude]",
        "eta_eq18_as_printed [forcing amplitude]",
        "a_c_corrected [forcing amplitude]",
        "boundary_over_eq18_as_printed [1]",
        "boundary_over_corrected [1]",
    ]);
    let mut above_printed = 0;
    for (i, &w) in omegas.iter().enumerate() {
        let row = &points[i * na..(i + 1) * na];
        let first = |f: &dyn Fn(Class) -> bool| {
            row.iter()
                .position(|p| f(p.outcome.class()))
                .map(|j| amps[j])
        };
        let either = first(&|c| c == Class::Chaotic || c == Class::Escaped);
        let printed = eq18_as_printed(&presets::PAPER, w)?;
        let corr = corrected(&presets::PAPER, variant, w)?;
        above_printed += usize::from(either.is_some_and(|e| e > printed));
        csv.cells(&[
            Cell::Float(w),
            either.into(),
            first(&|c| c == Class::Escaped).into(),
            first(&|c| c == Class::Chaotic).into(),
            Cell::Float(printed),
            Cell::Float(corr),
            either.map(|e| e / printed).into(),
            either.map(|e| e / corr).into(),
        ]);
    }
    let mut details = sidecar;
    details["boundary_above_eq18_printed_at"] =
        json!(format!("{above_printed} of {nw} frequencies"));
    details["note"] = json!(
        "the boundary is the smallest grid amplitude whose orbit from rest is chaotic or escapes; the Melnikov curves bound the onset of a homoclinic tangle (transient chaos, fractal basin boundaries), which precedes both"
    );
    files.extend(ctx.write_table(
        "extended",
        &format!("chaos_boundary{suffix}"),
        &csv,
        t,
        details,
    )?);
    Ok(files)
}

/// The Helmholtz-Thompson oscillator `x'' + β x' + x − x² = F sin ωt` (β = 0.1) through the same
/// experiments: every point of an (ω, F) grid classified from rest, and per ω the smallest F that
/// escapes beside the Melnikov curve `F_c = β sinh(πω) / (5πω²)` (Thompson 1989).
pub fn helmholtz(ctx: &Context) -> Result<Vec<PathBuf>> {
    let t = Instant::now();
    let beta = 0.1;
    let (nw, nf, time) = if ctx.quick {
        (6, 12, 300.0)
    } else {
        (36, 60, 1000.0)
    };
    let omegas = Axis::linear(0.4, 1.6, nw)?.values();
    let forces = Axis::logarithmic(1e-3, 0.5, nf)?.values();
    let ht = HelmholtzThompson::new(beta)?;
    let length = if ctx.full_length {
        RunLength::Full
    } else {
        RunLength::Settling(Settling::default())
    };
    let points = sweep(&ht, &omegas, &forces, time, length, &Progress::new())?;
    let model = json!({
        "model": "helmholtz", "equations": "x'' + beta x' + x - x^2 = F sin(omega t)", "beta": beta,
        "escape": "x rises through 2 (twice the saddle x_s = 1)", "initial_state": "rest", "time": time,
        "grid": format!("{nw} omega in [0.4, 1.6] × {nf} F log-spaced in [1e-3, 0.5]"),
    });
    let mut files = ctx.write_table(
        "extended",
        "helmholtz_map",
        &sweep_table(&points),
        t,
        model.clone(),
    )?;
    let melnikov: Vec<(f64, f64)> = (0..=200)
        .map(|i| 0.4 + 1.2 * i as f64 / 200.0)
        .filter_map(|w| {
            helmholtz_critical_forcing(beta, w)
                .ok()
                .filter(|f| (8e-4..=0.625).contains(f))
                .map(|f| (w, f))
        })
        .collect();
    files.push(crate::grid_figures::class_map(
        &ctx.out.join("extended"),
        "helmholtz_map",
        &Axes {
            title: "Helmholtz-Thompson: classes from rest (β = 0.1)",
            x: "forcing frequency ω",
            y: "forcing amplitude F",
            log_x: false,
            log_y: true,
        },
        &points,
        &[Series {
            label: "Melnikov F_c",
            points: melnikov,
            dots: false,
        }],
    )?);
    let mut csv = Csv::new(&[
        "omega [rad/time]",
        "F_escaping [forcing amplitude]",
        "F_chaotic [forcing amplitude]",
        "F_c_melnikov [forcing amplitude]",
        "escape_over_melnikov [1]",
    ]);
    let mut above = 0;
    for (i, &w) in omegas.iter().enumerate() {
        let row = &points[i * nf..(i + 1) * nf];
        let first = |c: Class| row.iter().find(|p| p.outcome.class() == c).map(|p| p.a);
        let escape = first(Class::Escaped);
        let fc = helmholtz_critical_forcing(beta, w)?;
        above += usize::from(escape.is_some_and(|e| e > fc));
        csv.cells(&[
            Cell::Float(w),
            escape.into(),
            first(Class::Chaotic).into(),
            Cell::Float(fc),
            escape.map(|e| e / fc).into(),
        ]);
    }
    let mut details = model;
    details["escape_above_melnikov_at"] = json!(format!("{above} of {nw} frequencies"));
    details["note"] = json!(
        "the Melnikov curve marks the homoclinic tangle (fractal basin boundaries), which precedes escape from the bottom of the well"
    );
    files.extend(ctx.write_table("extended", "helmholtz_boundary", &csv, t, details)?);
    Ok(files)
}
