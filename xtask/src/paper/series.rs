//! Figs 5-6: the simulated time series and phase portraits of points '1' and '2'.

use std::path::PathBuf;
use std::time::Instant;

use roadchaos_model::{Harmonic, Variant, presets, sprung_mass};
use serde_json::{Value, json};

use crate::context::{ATOL, Context, POINTS, RTOL, Sampled, VARIANTS, simulate_rest, write_json};
use crate::error::Result;
use crate::output::Csv;

fn sidecar(
    ctx: &Context,
    item: &str,
    road: Harmonic,
    variant: Variant,
    run: &Sampled,
    wall: f64,
    columns: Value,
) -> Value {
    let p = presets::PAPER;
    let w = ctx.window();
    json!({
        "generated_by": "cargo xtask reproduce",
        "item": item,
        "git_revision": ctx.revision,
        "wall_time_s": wall,
        "quick": ctx.quick,
        "model": {
            "equations": "Eqs 7-8 with epsilon = 1, state [y, v, x2, dx2/dtau], time tau = A1 t",
            "variant": format!("{variant:?}"),
            "C1": p.c1, "C2": p.c2, "A1": p.a1, "A2": p.a2, "A3": p.a3, "M": p.m_ratio,
            "road": { "profile": "x0 = a cos(omega tau)", "a": road.a, "omega": road.omega },
        },
        "initial_condition": { "tau0": 0.0, "state": [0.0, 0.0, 0.0, 0.0], "note": "at rest at the well bottom; the paper gives none" },
        "window": { "discarded_transient": w.discard, "recorded": w.record, "sampling_dt": presets::SAMPLING_DT },
        "solver": { "method": "DOP853", "rtol": RTOL, "atol": ATOL, "accepted_steps": run.steps, "output": "dense output on the sampling grid" },
        "escape": { "event": "|y| rises through 2 y_s, y_s = 1/sqrt(-A3)", "escaped_at_tau": run.escaped_at },
        "samples": run.samples.len(),
        "columns": columns,
    })
}

/// Shared body of Figs 5 and 6: one CSV per point and variant with the columns `columns`,
/// filled by `row` from `(τ, state)`.
fn sampled_figure(
    ctx: &Context,
    item: &str,
    header: &[&str],
    columns: Value,
    row: fn(f64, &[f64; 4]) -> Vec<f64>,
) -> Result<Vec<PathBuf>> {
    let mut files = Vec::new();
    for (label, road) in POINTS {
        for (vlabel, variant) in VARIANTS {
            let t = Instant::now();
            let run = simulate_rest(road, variant, &ctx.window())?;
            let mut csv = Csv::new(header);
            for (tau, s) in &run.samples {
                csv.row(&row(*tau, s));
            }
            let base = ctx.out.join(item).join(format!("{item}_{label}_{vlabel}"));
            let csv_path = base.with_extension("csv");
            csv.write(&csv_path)?;
            let json_path = base.with_extension("json");
            write_json(
                &json_path,
                &sidecar(
                    ctx,
                    item,
                    road,
                    variant,
                    &run,
                    t.elapsed().as_secs_f64(),
                    columns.clone(),
                ),
            )?;
            if let Some(te) = run.escaped_at {
                eprintln!(
                    "       {label} {vlabel}: escaped at τ = {te:.2} ({} samples)",
                    csv.rows()
                );
            }
            files.push(csv_path);
            files.push(json_path);
            let name = format!("{item}_{label}_{vlabel}");
            files.extend(crate::plot::draw(&ctx.out.join(item), &name, &csv.values)?);
        }
    }
    Ok(files)
}

pub fn fig5(ctx: &Context) -> Result<Vec<PathBuf>> {
    sampled_figure(
        ctx,
        "fig5",
        &["tau [A1 t]", "x1 [units of a]"],
        json!({ "tau [A1 t]": "dimensionless time", "x1 [units of a]": "sprung-mass displacement x1 = y + x2, in the length unit of the road amplitude a" }),
        |tau, s| vec![tau, sprung_mass(s).0],
    )
}

pub fn fig6(ctx: &Context) -> Result<Vec<PathBuf>> {
    sampled_figure(
        ctx,
        "fig6",
        &["x1 [units of a]", "dx1/dtau [units of a]"],
        json!({ "x1 [units of a]": "sprung-mass displacement", "dx1/dtau [units of a]": "sprung-mass velocity dx1/dtau = v + dx2/dtau" }),
        |_, s| {
            let (x1, v1) = sprung_mass(s);
            vec![x1, v1]
        },
    )
}
