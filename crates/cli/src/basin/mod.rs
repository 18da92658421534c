//! `roadchaos basin`: the safe basin at one forcing (ω, a) on a grid of initial well
//! coordinates and rates, and its integrity measures (GIM, LIM, IF). Parsing, a call to
//! `roadchaos_escape::basin` and file writes only.

mod along;
mod args;
mod attractors;
mod measures;
mod sampled;
mod tiles;

pub use args::BasinArgs;
pub use tiles::{BasinMergeArgs, merge};

use roadchaos_escape::{Axis, Oscillator, basin, check_rk4_step};
use roadchaos_files::plot::{Axes, basin_raster, svg_layers};
use roadchaos_files::{Outputs, basin_table, json_text};
use serde_json::json;

use crate::error::CliError;
use crate::limits::{check_memory, with_progress_bar};
use crate::models::with_model;
use roadchaos_parallel::Progress;

/// Bytes a basin of `points` grid points of `osc` holds at its peak: the basin and the table.
fn basin_memory<O: Oscillator<N, M>, const N: usize, const M: usize>(
    _osc: &O,
    points: usize,
) -> u64 {
    roadchaos_escape::basin_memory::<N>(points)
        .saturating_add(roadchaos_files::basin_table_memory(points))
}

/// Refuses the first option of `given` (its flag, whether it was given) that was given, with
/// why it does not apply.
fn refuse_given(given: &[(&str, bool)], why: &str) -> Result<(), CliError> {
    match given.iter().find(|(_, g)| *g) {
        Some((flag, _)) => Err(CliError::usage(format!("{flag}: {why}"))),
        None => Ok(()),
    }
}

/// The forcing checked: ω finite and positive, a finite.
fn check_forcing(args: &BasinArgs) -> Result<(), CliError> {
    if !(args.omega.is_finite() && args.omega > 0.0) {
        return Err(CliError::usage(format!(
            "--omega {}: must be finite and > 0",
            args.omega
        )));
    }
    if !args.a.is_finite() {
        return Err(CliError::usage(format!("--a {}: must be finite", args.a)));
    }
    Ok(())
}

/// The grid's axes and size, and the forcing checked.
fn grid(args: &BasinArgs) -> Result<(Axis, Axis, usize), CliError> {
    let ya: Axis = args
        .y0()
        .parse()
        .map_err(|e| CliError::usage(format!("--y0 {}: {e}", args.y0())))?;
    let va: Axis = args
        .v0()
        .parse()
        .map_err(|e| CliError::usage(format!("--v0 {}: {e}", args.v0())))?;
    check_forcing(args)?;
    let points = ya.count.checked_mul(va.count).ok_or_else(|| {
        CliError::usage(format!(
            "--y0 {} --v0 {}: the grid's size overflows",
            args.y0(),
            args.v0()
        ))
    })?;
    Ok((ya, va, points))
}

/// Runs `roadchaos basin`: checks the arguments and the output paths, integrates the grid
/// (with a progress bar on a terminal), writes the grid CSV and its sidecar, and prints the
/// integrity measures as JSON.
pub fn run(args: &BasinArgs) -> Result<(), CliError> {
    match (&args.tile, args.attractors.is_some(), args.overwrite) {
        (Some(_), true, _) => return tiles::run(args),
        (Some(_), false, _) => {
            return Err(CliError::usage(
                "--tile: an option of --attractors (the basins of every attractor, merged by roadchaos basin-merge)",
            ));
        }
        (None, _, true) => return Err(CliError::usage("--overwrite: an option of --tile")),
        (None, _, false) => {}
    }
    if args.samples.is_some() && (args.along_a.is_some() || args.along_omega.is_some()) {
        return Err(CliError::usage(
            "--samples: not with --along-a or --along-omega (the path maps a grid at each forcing)",
        ));
    }
    if args.attractors.is_some() && (args.along_a.is_some() || args.along_omega.is_some()) {
        return along::run(args);
    }
    if args.match_distance.is_some() {
        return Err(CliError::usage(
            "--match-distance: an option of --along-a and --along-omega".to_owned(),
        ));
    }
    match (
        args.attractors.is_some(),
        args.samples.is_some(),
        args.seed.is_some(),
    ) {
        (true, true, _) => return sampled::run(args),
        (true, false, false) => return attractors::run(args),
        (_, false, true) => return Err(CliError::usage("--seed: an option of --samples")),
        (false, true, _) => {
            return Err(CliError::usage(
                "--samples: an option of --attractors (the basins of every attractor from random states)",
            ));
        }
        (false, false, false) => {}
    }
    refuse_given(
        &[
            ("--max-periods", args.max_periods.is_some()),
            ("--tolerance", args.tolerance.is_some()),
            ("--entropy-box", args.entropy_box.is_some()),
            ("--check-step", args.check_step),
            ("--check-runs", args.check_runs.is_some()),
            ("--wada-radius", args.wada_radius.is_some()),
            ("--shocks", args.shocks),
        ],
        "an option of --attractors (the basins of every attractor)",
    )?;
    safe_basin(args)
}

/// The safe basin's run: escape times on the grid, integrity measures.
fn safe_basin(args: &BasinArgs) -> Result<(), CliError> {
    let (ya, va, points) = grid(args)?;
    for (flag, v) in [("--time", args.time()), ("--step", args.step())] {
        if !(v.is_finite() && v > 0.0) {
            return Err(CliError::usage(format!(
                "{flag} {v}: must be finite and > 0"
            )));
        }
    }
    if args.step() > args.time() {
        return Err(CliError::usage(format!(
            "--step {} is longer than --time {}: not one step would be taken",
            args.step(),
            args.time()
        )));
    }
    let model = args.model.build()?;
    let need = with_model!(model, osc => basin_memory(osc, points));
    check_memory(
        &format!("a basin of {} x {} = {points} points", ya.count, va.count),
        need,
        args.max_memory,
    )?;
    with_model!(model, osc => check_rk4_step(osc, args.omega, args.a, args.step()))
        .map_err(|e| CliError::usage(format!("--step: {e}")))?;
    let mut outputs = Outputs::new();
    let csv_id = outputs.plan("--out", &args.out)?;
    let json_id = outputs.plan_sidecar("--out", &args.out)?;
    let plot_id = args
        .plot
        .as_ref()
        .map(|p| outputs.plan_svg("--plot", p))
        .transpose()?;
    eprintln!(
        "basin: {} x {} = {points} points, about {} MB",
        ya.count,
        va.count,
        need.div_ceil(1 << 20)
    );
    let (y0, v0) = (ya.values(), va.values());
    let (qn, pn) = args.model.basin_names();
    let progress = Progress::new();
    let (_, q_label, p_label) = args.model.plot_labels();
    let title = format!(
        "Safe basin at ω = {}, {} = {} ({})",
        args.omega,
        if qn == "x0" && args.model.model == crate::models::ModelArg::Helmholtz {
            "F"
        } else {
            "a"
        },
        args.a,
        args.model.short_name()
    );
    let axes = Axes {
        title: &title,
        x: &q_label,
        y: &p_label,
        log_x: false,
        log_y: false,
    };
    let (csv, svg, summary) = with_model!(model, osc => {
        let b = with_progress_bar(
            "basin",
            &progress,
            || basin(osc, args.omega, args.a, &y0, &v0, args.step(), args.time(), &progress),
        )??;
        let fixed: Vec<f64> = b.initial[0][2..].to_vec();
        let svg = match plot_id {
            Some(_) => Some(svg_layers(&axes, Some(&basin_raster(&b, args.omega)), &[]).map_err(CliError::compute)?),
            None => None,
        };
        (basin_table(&b, &qn, &pn), svg, json!({
            "omega": args.omega, "a": args.a, "model": args.model.describe(),
            "initial_other_components": fixed,
            "grid": [ya.count, va.count], "horizon": args.time(), "step": args.step(),
            "integrator": "RK4, fixed step, escape checked after every step",
            "GIM": b.gim(), "LIM": b.lim(), "IF": b.integrity_factor(),
            "escaped": b.escaped_points(), "well_points": b.well_points(),
        }))
    });
    let mut sidecar = summary.clone();
    sidecar["generated_by"] = json!("roadchaos basin");
    sidecar["program"] = crate::provenance::program();
    sidecar["columns"] = json!({
        "escape_time [time]": "time of escape, resolved to one step; empty if the state stayed to the horizon",
        "in_well": "true if the initial (well coordinate, rate) lies inside the unforced well",
    });
    outputs.write(csv_id, csv.text().as_bytes())?;
    if let Some(id) = json_id {
        outputs.write(id, json_text(&sidecar).as_bytes())?;
    }
    if let (Some(id), Some(svg)) = (plot_id, svg) {
        outputs.write(id, svg.as_bytes())?;
    }
    let mut summary = summary;
    summary["file"] = json!(args.out.display().to_string());
    crate::stdout::print(json_text(&summary).as_bytes())?;
    outputs.commit()?;
    Ok(())
}
