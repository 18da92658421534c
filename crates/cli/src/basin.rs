//! `roadchaos basin`: the safe basin at one forcing (ω, a) on a grid of initial well
//! coordinates and rates, and its integrity measures (GIM, LIM, IF). Parsing, a call to
//! `roadchaos_escape::basin` and file writes only.

use std::path::PathBuf;

use clap::Args;
use roadchaos_escape::{Axis, basin};
use roadchaos_files::{basin_table, write_json};
use serde_json::json;

use crate::models::{ModelArgs, with_model};

/// The options of `roadchaos basin` (the manual is on the subcommand in `main.rs`).
#[derive(Debug, Clone, Args)]
pub struct BasinArgs {
    /// Forcing frequency ω.
    #[arg(long, default_value_t = 1.5)]
    pub omega: f64,
    /// Forcing amplitude a.
    #[arg(long, default_value_t = 0.08)]
    pub a: f64,
    /// Initial well coordinates (y0 of the quarter car, x0 of Helmholtz-Thompson):
    /// `from:to:count`.
    #[arg(long, default_value = "-0.3:0.3:64", allow_hyphen_values = true)]
    pub y0: String,
    /// Initial rates of the well coordinate: `from:to:count`.
    #[arg(long, default_value = "-0.3:0.3:64", allow_hyphen_values = true)]
    pub v0: String,
    #[command(flatten)]
    pub model: ModelArgs,
    /// Integration time per initial state.
    #[arg(long, default_value_t = 200.0)]
    pub time: f64,
    /// RK4 step.
    #[arg(long, default_value_t = 0.01)]
    pub step: f64,
    /// CSV file for the grid (initial state, escape time, in the well); a JSON sidecar is
    /// written beside it.
    #[arg(long)]
    pub out: PathBuf,
}

/// Runs `roadchaos basin`: writes the grid CSV and its sidecar, and prints the integrity
/// measures as JSON.
pub fn run(args: &BasinArgs) -> Result<(), String> {
    let ya: Axis = args.y0.parse().map_err(|e| format!("--y0: {e}"))?;
    let va: Axis = args.v0.parse().map_err(|e| format!("--v0: {e}"))?;
    let (y0, v0) = (ya.values(), va.values());
    let model = args.model.build()?;
    let (qn, pn) = args.model.basin_names();
    let (csv, summary) = with_model!(model, osc => {
        let b = basin(osc, args.omega, args.a, &y0, &v0, args.step, args.time)
            .map_err(|e| e.to_string())?;
        let fixed: Vec<f64> = b.initial[0][2..].to_vec();
        (basin_table(&b, qn, pn), json!({
            "omega": args.omega, "a": args.a, "model": args.model.describe(),
            "initial_other_components": fixed,
            "grid": [ya.count, va.count], "horizon": args.time, "step": args.step,
            "integrator": "RK4, fixed step, escape checked after every step",
            "GIM": b.gim(), "LIM": b.lim(), "IF": b.integrity_factor(),
            "escaped": b.escaped_points(), "well_points": b.well_points(),
        }))
    });
    let mut sidecar = summary.clone();
    sidecar["generated_by"] = json!("roadchaos basin");
    sidecar["columns"] = json!({
        "escape_time [time]": "time of escape, resolved to one step; empty if the state stayed to the horizon",
        "in_well": "true if the initial (well coordinate, rate) lies inside the unforced well",
    });
    write_json(&args.out.with_extension("json"), &sidecar)?;
    csv.write(&args.out)?;
    let mut summary = summary;
    summary["file"] = json!(args.out.display().to_string());
    println!(
        "{}",
        serde_json::to_string_pretty(&summary).map_err(|e| e.to_string())?
    );
    Ok(())
}
