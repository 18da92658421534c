//! `roadchaos basin --attractors`: the basins of every attractor at one forcing — the label
//! grid, the attractors' strobe points, the basin fractions and entropy. Parsing, a call to
//! `roadchaos_escape::attractor_basin` and file writes only.

use roadchaos_escape::{
    AttractorBasin, MAX_CHECK_RUNS, Mapping, Oscillator, attractor_basin, final_state_sensitive,
};
use roadchaos_files::plot::{Axes, attractor_map_svg};
use roadchaos_files::{Csv, OutputId, Outputs, attractor_label_table, attractor_table, json_text};
use roadchaos_parallel::Progress;
use serde_json::{Value, json};

use super::BasinArgs;
use super::measures::{Settings, fatal_shocks, measures};
use crate::error::CliError;
use crate::limits::{check_memory, with_progress_bar};
use crate::models::{ModelArgs, with_model};

/// Runs `roadchaos basin --attractors FILE`.
pub fn run(args: &BasinArgs) -> Result<(), CliError> {
    let (ya, va, points) = super::grid(args)?;
    let (mapping, settings) = options(args, ya.count.min(va.count))?;
    let model = args.model.build()?;
    let runs = args.check_runs.unwrap_or(1);
    if args.check_runs.is_some() && !args.check_step {
        return Err(CliError::usage("--check-runs: an option of --check-step"));
    }
    if runs == 0 || runs > MAX_CHECK_RUNS {
        return Err(CliError::usage(format!(
            "--check-runs {runs}: must lie in [1, {MAX_CHECK_RUNS}] (the step divided by 2 to 16)"
        )));
    }
    check_memory(
        &format!(
            "the attractors' basins of {} x {} = {points} cells",
            ya.count, va.count
        ),
        basin_memory(points, &mapping, args.check_step),
        args.max_memory,
    )?;
    let mut outputs = Outputs::new();
    let files = BasinFiles {
        labels: outputs.plan("--out", &args.out)?,
        sidecar: outputs.plan_sidecar("--out", &args.out)?,
        attractors: outputs.plan("--attractors", args.attractor_table()?)?,
        plot: args
            .plot
            .as_ref()
            .map(|p| outputs.plan_svg("--plot", p))
            .transpose()?,
    };
    eprintln!(
        "basin --attractors: {} x {} = {points} cells",
        ya.count, va.count
    );
    let (y0, v0) = (ya.values(), va.values());
    let report = Report {
        model: &args.model,
        settings,
        shocks: args.shocks,
        plot: args.plot.is_some(),
    };
    let progress = Progress::new();
    let written = with_model!(model, osc => {
        let b = with_progress_bar("attractors", &progress, || {
            attractor_basin(osc, args.omega, args.a, &y0, &v0, &mapping, &progress)
        })??;
        let sensitive = match args.check_step {
            false => None,
            true => Some(with_progress_bar("finer steps", &progress, || {
                final_state_sensitive(osc, &b, runs, &progress)
            })??),
        };
        results(osc, &b, &report, sensitive.as_deref().map(|s| (s, runs)), &progress)?
    });
    let mut sidecar = json!({
        "generated_by": "roadchaos basin --attractors",
        "attractors_table": args.attractor_table()?.display().to_string(),
    });
    written.write(
        outputs,
        &files,
        &mut sidecar,
        &report,
        &mapping,
        (ya.count, va.count),
    )
}

/// Bytes the basins of `points` cells hold at their peak: the labels and their tables, about
/// 200 bytes a cell, and at worst every cell's end state an aperiodic set of `record` points
/// of at most 4 components while grouping (twice that with the finer steps' runs).
pub(super) fn basin_memory(points: usize, mapping: &Mapping, check_step: bool) -> u64 {
    (points as u64)
        .saturating_mul(200 + 32 * u64::from(mapping.record))
        .saturating_mul(if check_step { 2 } else { 1 })
}

/// The files of the basins with every attractor, planned.
pub(super) struct BasinFiles {
    /// The label grid.
    pub labels: OutputId,
    /// Its sidecar (`None` where the label grid goes to stdout).
    pub sidecar: Option<OutputId>,
    /// The attractors' strobe points.
    pub attractors: OutputId,
    /// The map, with --plot.
    pub plot: Option<OutputId>,
}

/// What is written beside the basins: the model (for names, titles and the sidecar), the
/// measures' settings, whether the minimal fatal shocks are searched and the map drawn.
pub(super) struct Report<'a> {
    pub model: &'a ModelArgs,
    pub settings: Settings,
    pub shocks: bool,
    pub plot: bool,
}

/// The basins' files before they are written.
pub(super) struct Written {
    labels: Csv,
    attractors: Csv,
    measures: Value,
    svg: Option<String>,
    forcing: (f64, f64),
}

/// The label grid, the attractors' table, the measures (with the minimal fatal shocks and the
/// step-sensitive share of `sensitive`'s runs where asked) and the map of `b`.
pub(super) fn results<O, const N: usize, const M: usize>(
    osc: &O,
    b: &AttractorBasin<N>,
    report: &Report,
    sensitive: Option<(&[bool], u32)>,
    progress: &Progress,
) -> Result<Written, CliError>
where
    O: Oscillator<N, M>,
{
    let mut measures = measures(b, &report.settings)?;
    if report.shocks {
        measures["minimal_fatal_shock"] =
            with_progress_bar("shocks", progress, || fatal_shocks(osc, b, progress))??;
    }
    if let Some((s, runs)) = sensitive {
        let k = s.iter().filter(|&&x| x).count();
        measures["step_sensitive"] = json!({
            "cells": k, "share": k as f64 / s.len() as f64,
            "runs": runs,
            "method": format!("the grid mapped {runs} more time(s) with the RK4 step divided by 2 to {}; attractors matched (orbits within 100 x tolerance both ways); a cell is sensitive where its labels do not correspond in any run (each run finds about half the cells that rounding decides)", runs + 1),
        });
    }
    let svg = report.plot.then(|| map_svg(report.model, b)).transpose()?;
    let (qn, pn) = report.model.basin_names();
    Ok(Written {
        labels: attractor_label_table(b, &qn, &pn, sensitive.map(|s| s.0)),
        attractors: attractor_table(&b.attractors, &osc.component_names()),
        measures,
        svg,
        forcing: (b.omega, b.a),
    })
}

impl Written {
    /// Writes the files (the sidecar `sidecar` with the run's settings added), prints the
    /// measures and commits `outputs`.
    pub(super) fn write(
        self,
        mut outputs: Outputs,
        files: &BasinFiles,
        sidecar: &mut Value,
        report: &Report,
        mapping: &Mapping,
        grid: (usize, usize),
    ) -> Result<(), CliError> {
        let (omega, a) = self.forcing;
        for (key, value) in [
            ("program", crate::provenance::program()),
            ("omega", json!(omega)),
            ("a", json!(a)),
            ("model", report.model.describe()),
            ("grid", json!([grid.0, grid.1])),
            ("mapping", mapping_json(mapping)),
            ("measures", self.measures.clone()),
            ("columns", label_columns()),
        ] {
            sidecar[key] = value;
        }
        outputs.write(files.labels, self.labels.text().as_bytes())?;
        outputs.write(files.attractors, self.attractors.text().as_bytes())?;
        if let (Some(id), Some(svg)) = (files.plot, self.svg) {
            outputs.write(id, svg.as_bytes())?;
        }
        if let Some(id) = files.sidecar {
            outputs.write(id, json_text(sidecar).as_bytes())?;
        }
        crate::stdout::print(json_text(&self.measures).as_bytes())?;
        outputs.commit()?;
        Ok(())
    }
}

/// What the label grid's columns hold, for the sidecar.
fn label_columns() -> Value {
    json!({
        "label": "A0, A1, ... (the attractors, largest basin first) or escaped",
        "label_code": "the attractor's index; the number of attractors for escaped",
        "escape_time [time]": "empty unless escaped",
        "settled_after [forcing periods]": "periods until the cell repeated, escaped, or max_periods",
        "step_sensitive": "true where the label changes with a finer RK4 step (--check-step, --check-runs); empty without it",
    })
}

/// The map of every basin with the attractors' strobe points, as SVG.
fn map_svg<const N: usize>(
    model: &ModelArgs,
    b: &roadchaos_escape::AttractorBasin<N>,
) -> Result<String, CliError> {
    let (_, q_label, p_label) = model.plot_labels();
    let title = format!(
        "Basins of every attractor at ω = {}, a = {} ({})",
        b.omega,
        b.a,
        model.short_name()
    );
    let axes = Axes {
        title: &title,
        x: &q_label,
        y: &p_label,
        log_x: false,
        log_y: false,
    };
    attractor_map_svg(&axes, b).map_err(CliError::compute)
}

/// How the map was followed, for a sidecar.
pub(super) fn mapping_json(mapping: &Mapping) -> Value {
    json!({
        "method": "the stroboscopic map t = 0 (mod 2 pi/omega) by RK4 in 8-lane batches; a cell repeats with period k <= 8 when strobe points k periods apart agree to the tolerance for max(8, 2k) periods after the transient, unless the points d apart (d a divisor of k) lie within 1000 x tolerance (a focus still approached: the cell goes on, and such a repetition counts only at max_periods); without repetition by max_periods its last points are an aperiodic set; the model's rest state is mapped as one more cell",
        "transient_periods": mapping.transient, "max_periods": mapping.max_periods,
        "max_period": mapping.max_period, "tolerance": mapping.tolerance,
        "grouping": "row by row in column order, then the rows' attractors in row order by the same rule: an orbit joins an attractor of its period whose points it meets both ways within 10 x tolerance; a set joins an aperiodic attractor whose sample (up to 4 x 200 points) holds the set's last 16 points within twice the largest nearest-neighbour spacing of the attractor's first set; then the largest basin first, ties by the first cell",
    })
}

/// The map's settings and the measures' from the options, checked; `shorter` is the grid's
/// shorter side.
pub(super) fn options(args: &BasinArgs, shorter: usize) -> Result<(Mapping, Settings), CliError> {
    super::refuse_given(
        &[
            ("--time", args.time.is_some()),
            ("--step", args.step.is_some()),
        ],
        "not an option of --attractors (the map's step is a whole fraction of the forcing period, each cell followed until it settles)",
    )?;
    let defaults = Mapping::default();
    let mapping = Mapping {
        max_periods: args.max_periods.unwrap_or(defaults.max_periods),
        tolerance: args.tolerance.unwrap_or(defaults.tolerance),
        ..defaults
    };
    if mapping.max_periods <= mapping.transient || mapping.max_periods > 1_000_000 {
        return Err(CliError::usage(format!(
            "--max-periods {}: must lie in ({}, 1000000]",
            mapping.max_periods, mapping.transient
        )));
    }
    if !(mapping.tolerance.is_finite() && mapping.tolerance > 0.0) {
        return Err(CliError::usage(format!(
            "--tolerance {}: must be finite and > 0",
            mapping.tolerance
        )));
    }
    let settings = Settings {
        entropy_box: args.entropy_box.unwrap_or(shorter.min(5)),
        wada_radius: args.wada_radius.unwrap_or(5.0),
    };
    check_settings(&settings, shorter)?;
    Ok((mapping, settings))
}

/// The measures' settings checked against the grid's shorter side.
pub(super) fn check_settings(settings: &Settings, shorter: usize) -> Result<(), CliError> {
    let side = settings.entropy_box;
    if side == 0 || side > shorter {
        return Err(CliError::usage(format!(
            "--entropy-box {side}: must lie in [1, {shorter}], the grid's shorter side"
        )));
    }
    if !(settings.wada_radius.is_finite() && settings.wada_radius >= 0.0) {
        return Err(CliError::usage(format!(
            "--wada-radius {}: must be finite and >= 0 (cells)",
            settings.wada_radius
        )));
    }
    Ok(())
}
