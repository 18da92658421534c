//! `cargo xtask reproduce --extended`: beyond the paper — escape statistics, basin erosion, RQA
//! along the escape transient, and the simulated escape boundary beside the Melnikov curves.

use std::path::PathBuf;
use std::time::Instant;

use rayon::prelude::*;
use roadchaos_chaos::{escape_rate, integrity, survival};
use roadchaos_melnikov::{corrected, eq18_as_printed};
use roadchaos_model::{QuarterCarBatch, Variant, barrier_energy, potential, presets, saddle};
use roadchaos_ode::rk4_batch;
use roadchaos_rqa::{Engine, Norm, Points, Profile, Settings, windowed_rqa};
use serde_json::json;

use crate::output::Csv;
use crate::reproduce::{Context, Window, simulate_from};

const LANES: usize = 8;

fn err(e: impl std::fmt::Display) -> String {
    e.to_string()
}

/// Escape times of many initial states `[y0, v0, 0, 0]` at one (ω, a), by the batched RK4 with
/// step `h` up to `horizon` (`None`: still inside).
fn escape_times(
    omega: f64,
    a: f64,
    variant: Variant,
    ics: &[(f64, f64)],
    h: f64,
    horizon: f64,
) -> Result<Vec<Option<f64>>, String> {
    let ys = saddle(presets::PAPER.a3).map_err(err)?;
    let sys = QuarterCarBatch::new(presets::PAPER, omega, [a; LANES], variant).map_err(err)?;
    let steps = (horizon / h).round() as u64;
    let out: Vec<Vec<Option<f64>>> = ics
        .par_chunks(LANES)
        .map(|chunk| {
            let mut y = [[0.0; LANES]; 4];
            for (l, &(y0, v0)) in chunk.iter().enumerate() {
                y[0][l] = y0;
                y[1][l] = v0;
            }
            let o = rk4_batch(&sys, 0.0, &mut y, h, steps, |_, s| s[0].abs() > 2.0 * ys);
            o.stopped_at[..chunk.len()].to_vec()
        })
        .collect();
    Ok(out.into_iter().flatten().collect())
}

/// Escape-time distribution of point '2' over initial states near the well bottom: survival
/// function and escape rate (the paper's 3844.25 is one draw).
pub fn escape_stats(ctx: &Context) -> Result<Vec<PathBuf>, String> {
    let t = Instant::now();
    let (k, horizon) = if ctx.quick { (8, 500.0) } else { (32, 5000.0) };
    let ics: Vec<(f64, f64)> = (0..k)
        .flat_map(|i| {
            (0..k).map(move |j| {
                (
                    -0.05 + 0.1 * i as f64 / (k - 1) as f64,
                    -0.05 + 0.1 * j as f64 / (k - 1) as f64,
                )
            })
        })
        .collect();
    let road = presets::POINT_2;
    let h = 0.005;
    let times = escape_times(road.omega, road.a, Variant::AsPrinted, &ics, h, horizon)?;
    let mut csv = Csv::new(&["t", "P(T > t)"]);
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

/// Basin erosion at ω = 1.5: initial states (y0, v0) inside the well that have not escaped by
/// the horizon, as a function of a (global integrity measure), and the basin at a = 0.08.
pub fn basin(ctx: &Context) -> Result<Vec<PathBuf>, String> {
    let (k, horizon, amps): (usize, f64, &[f64]) = if ctx.quick {
        (16, 100.0, &[0.02, 0.08, 0.12115])
    } else {
        (
            64,
            200.0,
            &[0.005, 0.02, 0.05, 0.08, 0.1, 0.12115, 0.15, 0.2],
        )
    };
    let a3 = presets::PAPER.a3;
    let (ys, eb) = (saddle(a3).map_err(err)?, barrier_energy(a3).map_err(err)?);
    let grid: Vec<(f64, f64)> = (0..k)
        .flat_map(|i| {
            (0..k).map(move |j| {
                (
                    -1.2 * ys + 2.4 * ys * i as f64 / (k - 1) as f64,
                    -0.3 + 0.6 * j as f64 / (k - 1) as f64,
                )
            })
        })
        .collect();
    // the well: energy below the barrier, between the saddles
    let inside: Vec<bool> = grid
        .iter()
        .map(|&(y, v)| y.abs() < ys && 0.5 * v * v + potential(y, a3) < eb)
        .collect();
    let n_inside = inside.iter().filter(|&&b| b).count();
    let mut files = Vec::new();
    let t = Instant::now();
    let mut gim = Csv::new(&[
        "a",
        "GIM (safe fraction of the well)",
        "LIM (local integrity at the origin)",
        "IF (integrity factor)",
    ]);
    let ys_axis: Vec<f64> = (0..k)
        .map(|i| -1.2 * ys + 2.4 * ys * i as f64 / (k - 1) as f64)
        .collect();
    let vs_axis: Vec<f64> = (0..k)
        .map(|j| -0.3 + 0.6 * j as f64 / (k - 1) as f64)
        .collect();
    // the unforced reference: the whole well is safe
    let reference = integrity(&ys_axis, &vs_axis, &inside, (0.0, 0.0)).map_err(err)?;
    for &a in amps {
        let times = escape_times(1.5, a, Variant::AsPrinted, &grid, 0.01, horizon)?;
        let safe_flags: Vec<bool> = times
            .iter()
            .zip(&inside)
            .map(|(t, inn)| *inn && t.is_none())
            .collect();
        let safe = safe_flags.iter().filter(|&&b| b).count();
        let m = integrity(&ys_axis, &vs_axis, &safe_flags, (0.0, 0.0)).map_err(err)?;
        gim.row(&[
            a,
            safe as f64 / n_inside as f64,
            m.local_radius / reference.local_radius,
            m.factor_radius / reference.factor_radius,
        ]);
        if (a - 0.08).abs() < 1e-12 {
            let mut b = Csv::new(&["y0", "v0", "escape time (-1 none)", "inside the well (1)"]);
            for ((&(y, v), t), &inn) in grid.iter().zip(&times).zip(&inside) {
                b.row(&[y, v, t.unwrap_or(-1.0), f64::from(u8::from(inn))]);
            }
            files.extend(ctx.write_table(
                "extended",
                "basin_a0.08",
                &b,
                t,
                json!({ "omega": 1.5, "a": 0.08, "horizon": horizon, "grid": format!("{k}×{k}") }),
            )?);
        }
    }
    files.extend(ctx.write_table("extended", "integrity", &gim, t, json!({
        "omega": 1.5, "variant": "printed Eq. 8", "horizon": horizon, "grid": format!("{k}×{k} (y0, v0), x2 = dx2 = 0"), "well_states": n_inside,
        "measure": "global integrity measure: safe states / states of the well (H0 < barrier, |y| < ys)",
        "LIM_IF": "radius of the largest safe disc around the origin (LIM) and anywhere (IF) in the (y0, v0) plane, over the same radii of the unforced well (Soliman & Thompson)",
    }))?);
    Ok(files)
}

/// Windowed RQA along the transient of point '2' that ends in escape (Fig. 7's run).
pub fn windowed(ctx: &Context) -> Result<Vec<PathBuf>, String> {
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
    let rows: Vec<&(f64, [f64; 4])> = run.rows.iter().step_by(stride).collect();
    let p = Points::from_columns(vec![
        rows.iter().map(|r| r.1[0]).collect(),
        rows.iter().map(|r| r.1[2]).collect(),
    ])
    .map_err(err)?;
    let (window, step) = if ctx.quick { (400, 400) } else { (500, 100) };
    let w = windowed_rqa(
        &p,
        &Settings::new(Norm::Euclidean, 0.01, Profile::Paper),
        window,
        step,
        Engine::MatrixFree,
    )
    .map_err(err)?;
    let mut csv = Csv::new(&["window start tau", "RR", "DET", "LAM", "L_ENTR"]);
    for x in &w {
        let m = x.analysis.measures;
        csv.row(&[rows[x.start].0, m.rr, m.det, m.lam, m.entr]);
    }
    ctx.write_table("extended", "windowed_rqa", &csv, t, json!({
        "series": "point '2', printed Eq. 8, from rest, up to the escape", "escaped_at": run.escaped_at,
        "embedding": "[y, x2]", "epsilon": 0.01, "sample_stride": stride, "window_samples": window, "step_samples": step,
    }))
}

/// The simulated escape boundary along ω (smallest a on a log grid that escapes from rest within
/// the horizon) beside Eq. 18 as printed and the corrected critical amplitude.
pub fn boundary(ctx: &Context) -> Result<Vec<PathBuf>, String> {
    let t = Instant::now();
    let (nw, na, horizon) = if ctx.quick {
        (6, 16, 200.0)
    } else {
        (36, 48, 500.0)
    };
    let amps: Vec<f64> = (0..na)
        .map(|i| 1e-3 * (0.5f64 / 1e-3).powf(i as f64 / (na - 1) as f64))
        .collect();
    let ys = saddle(presets::PAPER.a3).map_err(err)?;
    let mut csv = Csv::new(&[
        "omega",
        "smallest escaping a (simulated; -1 none)",
        "eta Eq18 as printed",
        "a_c corrected",
    ]);
    for i in 0..nw {
        let w = 0.5 + 3.5 * i as f64 / (nw - 1) as f64;
        let mut first = None;
        for chunk in amps.chunks(LANES) {
            let mut a = [chunk[chunk.len() - 1]; LANES];
            a[..chunk.len()].copy_from_slice(chunk);
            let sys =
                QuarterCarBatch::new(presets::PAPER, w, a, Variant::AsPrinted).map_err(err)?;
            let mut y = [[0.0; LANES]; 4];
            let o = rk4_batch(&sys, 0.0, &mut y, 0.01, (horizon / 0.01) as u64, |_, s| {
                s[0].abs() > 2.0 * ys
            });
            if let Some(l) = (0..chunk.len()).find(|&l| o.stopped_at[l].is_some()) {
                first = Some(chunk[l]);
                break;
            }
        }
        csv.row(&[
            w,
            first.unwrap_or(-1.0),
            eq18_as_printed(&presets::PAPER, w).map_err(err)?,
            corrected(&presets::PAPER, Variant::AsPrinted, w).map_err(err)?,
        ]);
    }
    ctx.write_table("extended", "escape_boundary", &csv, t, json!({
        "variant": "printed Eq. 8", "initial_state": "rest", "horizon": horizon, "a_grid": format!("{na} values, log-spaced in [1e-3, 0.5]"),
        "integrator": "RK4, h = 0.01, batches of 8", "note": "escape from rest is a sufficient sign of lost integrity; the Melnikov curves bound the onset of a homoclinic tangle, which precedes it",
    }))
}
