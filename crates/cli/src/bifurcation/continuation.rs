//! `roadchaos continue`: a branch of periodic orbits in one parameter with its multipliers and special points, and the branches switched to at them; read → plan → continue → write.

use std::path::PathBuf;
use std::sync::atomic::{AtomicU64, Ordering};

use clap::Args;
use roadchaos_bifurcation::{
    Branch, Family, Kind, PeriodicOrbits, Settings, continuation_observed, switch_at_branch_point,
    switch_at_period_doubling,
};
use roadchaos_escape::Oscillator;
use roadchaos_files::{Outputs, branch_table, json_text};
use serde_json::{Value, json};

use super::family::{FamilyArgs, SwitchArg, family, with_family};
use crate::error::CliError;
use crate::limits::with_progress_poll;
use crate::models::Model;

/// The smallest continuation step `--ds` and `--ds-max` may ask for (the step is halved
/// down to `min(1e-9, --ds)` before a continuation gives up).
const MIN_DS: f64 = 1e-12;

/// The options of `roadchaos continue` (the manual is on the subcommand in `main.rs`).
#[derive(Debug, Clone, Args)]
pub struct ContinueArgs {
    #[command(flatten)]
    pub family: FamilyArgs,
    /// Start value of the parameter (the orbit through the state one forcing period after rest
    /// is corrected there).
    #[arg(long, allow_hyphen_values = true)]
    pub from: f64,
    /// End value of the parameter (the branch ends where it leaves [from, to]).
    #[arg(long, allow_hyphen_values = true)]
    pub to: f64,
    /// Shooting segments per forcing period.
    #[arg(long, default_value_t = 4)]
    pub segments: usize,
    /// First continuation step (arclength).
    #[arg(long, default_value_t = 0.005)]
    pub ds: f64,
    /// Largest continuation step.
    #[arg(long, default_value_t = 0.02)]
    pub ds_max: f64,
    /// Points of the branch at most.
    #[arg(long, default_value_t = 2000)]
    pub max_points: usize,
    /// CSV file of the branch; a JSON sidecar (settings, special points) is written beside it.
    #[arg(long)]
    pub out: PathBuf,
    /// Also continue the branch that bifurcates at a special point of this kind (the first
    /// one, or the one --switch-index names), within the same range, into --switch-out.
    #[arg(long, value_enum, requires = "switch_out")]
    pub switch: Option<SwitchArg>,
    /// Which special point of the --switch kind, counted along the branch from 1.
    #[arg(long, default_value_t = 1, requires = "switch")]
    pub switch_index: usize,
    /// How far from the special point the switched branch starts (in state units, along the
    /// direction in which it leaves).
    #[arg(long, default_value_t = 1e-3, requires = "switch")]
    pub switch_offset: f64,
    /// CSV file of the switched branch (with its JSON sidecar).
    #[arg(long, requires = "switch")]
    pub switch_out: Option<PathBuf>,
}

fn run_continue<O: Oscillator<N, M>, const N: usize, const M: usize, const A: usize>(
    osc: &O,
    args: &ContinueArgs,
) -> Result<(), CliError> {
    let fam = family(osc, &args.family);
    let orbits =
        PeriodicOrbits::<_, N, A>::new(&fam, args.segments, args.from).map_err(CliError::usage)?;
    let settings = Settings {
        ds: args.ds,
        ds_max: args.ds_max,
        ds_min: 1e-9_f64.min(args.ds),
        max_points: args.max_points,
        lambda_min: args.from.min(args.to),
        lambda_max: args.from.max(args.to),
        ..Settings::default()
    };
    let mut outputs = Outputs::new();
    let csv_id = outputs.plan("--out", &args.out)?;
    let json_id = outputs.plan_sidecar("--out", &args.out)?;
    let switch_ids = match &args.switch_out {
        Some(path) => Some((
            outputs.plan("--switch-out", path)?,
            outputs.plan_sidecar("--switch-out", path)?,
        )),
        None => None,
    };
    let guess = orbits.guess(osc.rest(), args.from, None).map_err(|e| {
        CliError::compute(format!(
            "--from {}: the first guess, one forcing period from rest, failed: {e} (DOP853; an orbit that escapes or blows up there has no periodic orbit to continue)",
            args.from
        ))
    })?;
    let direction = (args.to - args.from).signum();
    let span = (args.to - args.from).abs();
    let at = AtomicU64::new(0.0f64.to_bits());
    let branch = with_progress_poll(
        "continue",
        || {
            let l = f64::from_bits(at.load(Ordering::Relaxed));
            (
                (1000.0 * ((l - args.from).abs() / span).min(1.0)) as u64,
                1000,
            )
        },
        || {
            continuation_observed(&orbits, &guess, args.from, direction, &settings, &|p| {
                at.store(p.lambda.to_bits(), Ordering::Relaxed);
                std::ops::ControlFlow::Continue(())
            })
        },
    )?
    .map_err(|e| {
        CliError::compute(format!(
            "the continuation from --from {} (--segments {}, --ds {}, --ds-max {}) failed: {e}",
            args.from, args.segments, args.ds, args.ds_max
        ))
    })?;
    let (branch, ended) = within_range(branch, args);
    let name = osc.component_names()[0];
    let (csv, mut sidecar) = branch_files(&orbits, &branch, args, name)?;
    sidecar["ended"] = json!(ended);
    if !ended.starts_with("passed") {
        eprintln!("continue: {ended}");
    }
    if let (Some(switch), Some((csv_s, json_s))) = (args.switch, switch_ids) {
        let kind = switch.kind();
        let (at, count) = branch.nth_special(kind, args.switch_index);
        let Some(at) = at else {
            return Err(CliError::compute(format!(
                "--switch {} --switch-index {}: the branch has {} {} point(s)",
                kind.label(),
                args.switch_index,
                count,
                kind.label()
            )));
        };
        let (switched, mut side) = match kind {
            Kind::PeriodDoubling => {
                let (doubled, b) =
                    switch_at_period_doubling(&orbits, at, args.switch_offset, &settings)
                        .map_err(|e| switch_failed(args, at.point.lambda, e))?;
                let (csv, mut side) = branch_files(&doubled, &b, args, name)?;
                side["periods"] = json!(2);
                side["segments"] = json!(doubled.segments());
                (csv, side)
            }
            _ => {
                let b = switch_at_branch_point(&orbits, at, args.switch_offset, &settings)
                    .map_err(|e| switch_failed(args, at.point.lambda, e))?;
                branch_files(&orbits, &b, args, name)?
            }
        };
        side["switched_at"] = json!({ "kind": kind.label(), "parameter": at.point.lambda, "index": args.switch_index, "offset": args.switch_offset });
        sidecar["switched_branch"] = json!(args.switch_out);
        outputs.write(csv_s, switched.text().as_bytes())?;
        if let Some(id) = json_s {
            outputs.write(id, json_text(&side).as_bytes())?;
        }
    }
    outputs.write(csv_id, csv.text().as_bytes())?;
    if let Some(id) = json_id {
        outputs.write(id, json_text(&sidecar).as_bytes())?;
    }
    outputs.commit()?;
    for s in &branch.special {
        eprintln!("{:<16} at {}", s.kind.label(), s.point.lambda);
    }
    eprintln!("{} points", branch.points.len());
    Ok(())
}

/// A failed branch switch, naming the options that set it.
fn switch_failed(args: &ContinueArgs, at: f64, e: impl std::fmt::Display) -> CliError {
    CliError::compute(format!(
        "--switch at {} = {at} (--switch-index {}, --switch-offset {}) failed: {e}",
        args.family.column(),
        args.switch_index,
        args.switch_offset
    ))
}

/// The branch up to `--to` (the continuation's last point, where it left the range, is past
/// it and left out, as are special points past it) and why it ended: it reached `--to`, or
/// `--max-points` stopped it short (said in stderr and the sidecar).
fn within_range(mut branch: Branch, args: &ContinueArgs) -> (Branch, String) {
    if branch.clip_to(args.from.min(args.to), args.from.max(args.to)) {
        return (
            branch,
            format!("passed --to {} (the point beyond it left out)", args.to),
        );
    }
    let last = branch.points.last().map_or(args.from, |p| p.lambda);
    let ended = format!(
        "stopped by --max-points {} at {} = {last}, short of --to {}",
        args.max_points,
        args.family.column(),
        args.to
    );
    (branch, ended)
}

/// A branch's table and sidecar (the settings, its special points, the columns).
fn branch_files<F: Family<N>, const N: usize, const A: usize>(
    orbits: &PeriodicOrbits<F, N, A>,
    branch: &Branch,
    args: &ContinueArgs,
    name: &str,
) -> Result<(roadchaos_files::Csv, Value), CliError> {
    let (points, special) = orbits
        .branch_amplitudes(branch, 0)
        .map_err(CliError::compute)?;
    let amplitude = format!("max_abs_{name}");
    let csv = branch_table(branch, args.family.column(), &amplitude, &points, &special);
    let mut sidecar = args.family.describe();
    sidecar["generated_by"] = json!("roadchaos continue");
    sidecar["program"] = crate::provenance::program();
    sidecar["method"] = json!(format!(
        "multiple shooting ({} segments per forcing period, DOP853 with the variational equations, tolerance 1e-11), pseudo-arclength continuation from {} towards {}, special points located by bisection in arclength to 1e-10",
        args.segments, args.from, args.to
    ));
    sidecar["settings"] =
        json!({ "ds": args.ds, "ds_max": args.ds_max, "max_points": args.max_points });
    sidecar["special_points"] = json!(branch
        .special
        .iter()
        .map(|s| json!({ "kind": s.kind.label(), "parameter": s.point.lambda, "stable": s.point.stable }))
        .collect::<Vec<_>>());
    sidecar["columns"] = json!({
        "point": "branch for a point of the continuation; fold, period-doubling, neimark-sacker or branch-point for a located special point (rows in arclength order)",
        amplitude: format!("largest |{name}| on the orbit (64 samples per segment)"),
        "stability_code": "0 stable (every multiplier inside the unit circle), 1 unstable",
        "multiplier_k_re, multiplier_k_im": "the Floquet multipliers",
    });
    Ok((csv, sidecar))
}

/// Runs `roadchaos continue`.
pub fn run_continue_cmd(args: &ContinueArgs) -> Result<(), CliError> {
    args.family.check()?;
    args.family.check_value("--from", args.from)?;
    args.family.check_value("--to", args.to)?;
    if (args.to - args.from).abs() <= 0.0 {
        return Err(CliError::usage(format!(
            "--from {} --to {}: the range is empty",
            args.from, args.to
        )));
    }
    if args.segments == 0 || args.segments > 256 {
        return Err(CliError::usage(format!(
            "--segments {}: must be between 1 and 256",
            args.segments
        )));
    }
    for (flag, v) in [("--ds", args.ds), ("--ds-max", args.ds_max)] {
        if !(v.is_finite() && v >= MIN_DS) {
            return Err(CliError::usage(format!(
                "{flag} {v}: must be finite and at least {MIN_DS}"
            )));
        }
    }
    if args.ds > args.ds_max {
        return Err(CliError::usage(format!(
            "--ds {} is larger than --ds-max {}",
            args.ds, args.ds_max
        )));
    }
    if args.switch_index == 0 {
        return Err(CliError::usage(
            "--switch-index 0: special points are counted from 1",
        ));
    }
    if !(args.switch_offset.is_finite() && args.switch_offset > 0.0) {
        return Err(CliError::usage(format!(
            "--switch-offset {}: must be finite and > 0",
            args.switch_offset
        )));
    }
    if args.max_points < 2 {
        return Err(CliError::usage(format!(
            "--max-points {}: a branch has at least 2 points",
            args.max_points
        )));
    }
    let model = args.family.model.build()?;
    with_family!(model, args, osc, family, run_continue)
}
