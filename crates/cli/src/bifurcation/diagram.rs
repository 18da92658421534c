//! `roadchaos bifurcation`: the brute-force stroboscopic diagram, up and down the parameter; read → plan → integrate → write.

use std::path::PathBuf;

use clap::Args;
use roadchaos_bifurcation::{
    DiagramSettings, MAX_STEPS_PER_PERIOD, MAX_VALUE_STEPS, diagram_memory, stroboscopic,
};
use roadchaos_escape::{Axis, Oscillator, check_rk4_step};
use roadchaos_files::{Outputs, diagram_table, diagram_table_memory, json_text};
use serde_json::json;

use super::family::{FamilyArgs, ParameterArg, family, with_family};
use crate::error::CliError;
use crate::limits::{check_memory, with_progress_bar};
use crate::models::Model;
use roadchaos_parallel::Progress;

/// The options of `roadchaos bifurcation` (the manual is on the subcommand in `main.rs`).
#[derive(Debug, Clone, Args)]
pub struct DiagramArgs {
    #[command(flatten)]
    pub family: FamilyArgs,
    /// Parameter values: `from:to:count` (linear), swept up and then, separately, down.
    #[arg(long, allow_hyphen_values = true)]
    pub values: String,
    /// Forcing periods integrated before sampling, at each value.
    #[arg(long, default_value_t = 200)]
    pub transient_periods: usize,
    /// Section points sampled (one per forcing period) at each value.
    #[arg(long, default_value_t = 100)]
    pub strobe_points: usize,
    /// RK4 steps per forcing period.
    #[arg(long, default_value_t = 256)]
    pub steps_per_period: usize,
    /// CSV file of the section points; a JSON sidecar is written beside it.
    #[arg(long)]
    pub out: PathBuf,
    /// Refuse to start if the run would need more memory than this, in MB (default: half of
    /// the memory available).
    #[arg(long)]
    pub max_memory: Option<u64>,
}

/// Refuses a step per period beyond RK4's stability limit at rest at either end of the values
/// (the largest step is at the smallest frequency): every orbit would blow up and read as
/// escaping.
fn check_step<O: Oscillator<N, M>, const N: usize, const M: usize>(
    osc: &O,
    args: &DiagramArgs,
    axis: &Axis,
) -> Result<(), CliError> {
    for lambda in [axis.from, axis.to] {
        let (omega, a) = match args.family.parameter {
            ParameterArg::A => (args.family.omega(), lambda),
            ParameterArg::Omega => (lambda, args.family.a()),
        };
        let h = std::f64::consts::TAU / omega / args.steps_per_period as f64;
        check_rk4_step(osc, omega, a, h).map_err(|e| {
            CliError::usage(format!(
                "--steps-per-period {} at {} = {lambda}: {e}",
                args.steps_per_period,
                args.family.column()
            ))
        })?;
    }
    Ok(())
}

fn run_diagram<O: Oscillator<N, M>, const N: usize, const M: usize, const A: usize>(
    osc: &O,
    args: &DiagramArgs,
) -> Result<(), CliError> {
    let axis: Axis = args
        .values
        .parse()
        .map_err(|e| CliError::usage(format!("--values {}: {e}", args.values)))?;
    args.family.check_value("--values", axis.from)?;
    args.family.check_value("--values", axis.to)?;
    check_step(osc, args, &axis)?;
    let rows = axis
        .count
        .saturating_mul(2)
        .saturating_mul(args.strobe_points);
    check_memory(
        &format!(
            "{} values x {} strobe points",
            axis.count, args.strobe_points
        ),
        diagram_memory::<N>(axis.count, args.strobe_points)
            .saturating_add(diagram_table_memory::<N>(rows)),
        args.max_memory,
    )?;
    let values = axis.values();
    let fam = family(osc, &args.family);
    let settings = DiagramSettings {
        transient_periods: args.transient_periods,
        strobe_points: args.strobe_points,
        steps_per_period: args.steps_per_period,
    };
    let mut outputs = Outputs::new();
    let csv_id = outputs.plan("--out", &args.out)?;
    let json_id = outputs.plan_sidecar("--out", &args.out)?;
    eprintln!(
        "bifurcation: {} values x 2 sweeps x {} periods",
        values.len(),
        args.transient_periods + args.strobe_points
    );
    let progress = Progress::new();
    let diagram = with_progress_bar("bifurcation", &progress, || {
        stroboscopic(
            &fam,
            &values,
            osc.rest(),
            &settings,
            &|y| osc.escaped(y),
            &progress,
        )
    })?
    .map_err(CliError::compute)?;
    let csv = diagram_table(&diagram, args.family.column(), &osc.component_names());
    let mut sidecar = args.family.describe();
    sidecar["generated_by"] = json!("roadchaos bifurcation");
    sidecar["program"] = crate::provenance::program();
    sidecar["method"] = json!(
        "RK4 with a whole number of steps per forcing period; at each value the state left by the previous value integrated for the transient, then sampled once per period (phase 0); up the values, and separately down them, from rest; an escaped state restarts the next value from rest"
    );
    sidecar["values"] = json!({ "from": axis.from, "to": axis.to, "count": axis.count });
    sidecar["settings"] = json!({ "transient_periods": args.transient_periods, "strobe_points": args.strobe_points, "steps_per_period": args.steps_per_period });
    sidecar["escaped_values"] = json!({
        "up": diagram.up.strobe.iter().filter(|s| s.is_none()).count(),
        "down": diagram.down.strobe.iter().filter(|s| s.is_none()).count(),
    });
    outputs.write(csv_id, csv.text().as_bytes())?;
    if let Some(id) = json_id {
        outputs.write(id, json_text(&sidecar).as_bytes())?;
    }
    outputs.commit()?;
    Ok(())
}

/// Runs `roadchaos bifurcation`.
pub fn run_diagram_cmd(args: &DiagramArgs) -> Result<(), CliError> {
    args.family.check()?;
    for (flag, v) in [
        ("--strobe-points", args.strobe_points),
        ("--steps-per-period", args.steps_per_period),
    ] {
        if v == 0 {
            return Err(CliError::usage(format!("{flag} 0: must be >= 1")));
        }
    }
    if args.steps_per_period > MAX_STEPS_PER_PERIOD {
        return Err(CliError::usage(format!(
            "--steps-per-period {}: at most {MAX_STEPS_PER_PERIOD}",
            args.steps_per_period
        )));
    }
    let work =
        (args.transient_periods as f64 + args.strobe_points as f64) * args.steps_per_period as f64;
    if work > MAX_VALUE_STEPS {
        return Err(CliError::usage(format!(
            "--transient-periods, --strobe-points and --steps-per-period: {work:e} RK4 steps per value, more than {MAX_VALUE_STEPS:e}"
        )));
    }
    let model = args.family.model.build()?;
    with_family!(model, args, osc, family, run_diagram)
}
