//! `roadchaos continue` (a branch of periodic orbits in one parameter, its multipliers and
//! special points) and `roadchaos bifurcation` (the brute-force stroboscopic diagram, up and
//! down the parameter). Parsing, checks, calls to `roadchaos-bifurcation` and file writes only.

use std::path::PathBuf;
use std::sync::atomic::{AtomicU64, Ordering};

use clap::{Args, ValueEnum};
use roadchaos_bifurcation::{
    Branch, DiagramSettings, Family, Forced, ForcingParameter, Kind, PeriodicOrbits, Settings,
    continuation_observed, forced_family, stroboscopic, switch_at_branch_point,
    switch_at_period_doubling,
};
use roadchaos_escape::{Axis, Oscillator};
use roadchaos_files::{Outputs, branch_table, diagram_table, json_text};
use serde_json::{Value, json};

use crate::error::CliError;
use crate::limits::with_progress_bar;
use crate::models::{Model, ModelArgs};
use roadchaos_parallel::Progress;

/// The parameter that is varied.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ParameterArg {
    /// The forcing (road) amplitude a, at the fixed --omega.
    A,
    /// The forcing frequency ω, at the fixed --a.
    Omega,
}

/// The special points a branch can be switched at.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SwitchArg {
    /// Onto the orbit of twice the period, born where a multiplier passes −1.
    PeriodDoubling,
    /// Onto the branch that crosses where a multiplier passes +1 without a fold.
    BranchPoint,
}

impl SwitchArg {
    fn kind(self) -> Kind {
        match self {
            SwitchArg::PeriodDoubling => Kind::PeriodDoubling,
            SwitchArg::BranchPoint => Kind::BranchPoint,
        }
    }
}

/// What is varied and what is fixed, shared by both subcommands.
#[derive(Debug, Clone, Args)]
pub struct FamilyArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// The parameter varied.
    #[arg(long, value_enum, default_value_t = ParameterArg::A)]
    pub parameter: ParameterArg,
    /// The forcing frequency when --parameter a.
    #[arg(long, default_value_t = 1.5, allow_hyphen_values = true)]
    pub omega: f64,
    /// The forcing amplitude when --parameter omega.
    #[arg(long, default_value_t = 0.08, allow_hyphen_values = true)]
    pub a: f64,
}

impl FamilyArgs {
    fn check(&self) -> Result<(), CliError> {
        if self.parameter == ParameterArg::A && !(self.omega.is_finite() && self.omega > 0.0) {
            return Err(CliError::usage(format!(
                "--omega {}: must be finite and > 0",
                self.omega
            )));
        }
        if self.parameter == ParameterArg::Omega && !self.a.is_finite() {
            return Err(CliError::usage(format!("--a {}: must be finite", self.a)));
        }
        Ok(())
    }

    /// Checks a value of the varied parameter.
    fn check_value(&self, flag: &str, v: f64) -> Result<(), CliError> {
        let ok = match self.parameter {
            ParameterArg::A => v.is_finite(),
            ParameterArg::Omega => v.is_finite() && v > 0.0,
        };
        if ok {
            Ok(())
        } else {
            Err(CliError::usage(format!(
                "{flag} {v}: {}",
                match self.parameter {
                    ParameterArg::A => "an amplitude must be finite",
                    ParameterArg::Omega => "a frequency must be finite and > 0",
                }
            )))
        }
    }

    fn column(&self) -> &'static str {
        match self.parameter {
            ParameterArg::A => "a [forcing amplitude]",
            ParameterArg::Omega => "omega [rad/time]",
        }
    }

    fn describe(&self) -> Value {
        let mut v = json!({ "model": self.model.describe() });
        match self.parameter {
            ParameterArg::A => {
                v["parameter"] = json!("a");
                v["omega"] = json!(self.omega);
            }
            ParameterArg::Omega => {
                v["parameter"] = json!("omega");
                v["a"] = json!(self.a);
            }
        }
        v
    }
}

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
}

/// Runs `body` with the family of `args` at the model's sizes: `$osc` the oscillator, the
/// family named `$family`, and `N`, `A` as the const generics of the state and the variational
/// system.
macro_rules! with_family {
    ($model:expr, $args:expr, $osc:ident, $family:ident, $run:ident) => {
        match $model {
            Model::QuarterCar(ref $osc) => $run::<_, 4, 8, 20>($osc, $args),
            Model::Helmholtz(ref $osc) => $run::<_, 2, 4, 6>($osc, $args),
        }
    };
}

/// The family of orbits of `osc` in the chosen parameter.
fn family<'a, O: Oscillator<N, M>, const N: usize, const M: usize>(
    osc: &'a O,
    f: &FamilyArgs,
) -> Forced<impl Fn(f64) -> O::Single + Sync + 'a, impl Fn(f64) -> f64 + Sync> {
    let parameter = match f.parameter {
        ParameterArg::A => ForcingParameter::Amplitude { omega: f.omega },
        ParameterArg::Omega => ForcingParameter::Frequency { a: f.a },
    };
    forced_family(parameter, move |omega, a| osc.single(omega, a))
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
    let json_id = outputs.plan("--out", &args.out.with_extension("json"))?;
    let switch_ids = match &args.switch_out {
        Some(path) => Some((
            outputs.plan("--switch-out", path)?,
            outputs.plan("--switch-out", &path.with_extension("json"))?,
        )),
        None => None,
    };
    let guess = orbits
        .guess(osc.rest(), args.from, None)
        .map_err(CliError::compute)?;
    let direction = (args.to - args.from).signum();
    let span = (args.to - args.from).abs();
    let at = AtomicU64::new(0.0f64.to_bits());
    let branch = with_progress_bar(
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
                at.store(p.lambda.to_bits(), Ordering::Relaxed)
            })
        },
    )
    .map_err(CliError::compute)?;
    let name = osc.component_names()[0];
    let (csv, mut sidecar) = branch_files(&orbits, &branch, args, name)?;
    if let (Some(switch), Some((csv_s, json_s))) = (args.switch, switch_ids) {
        let kind = switch.kind();
        let found: Vec<_> = branch.special.iter().filter(|s| s.kind == kind).collect();
        let Some(at) = found.get(args.switch_index - 1) else {
            return Err(CliError::compute(format!(
                "--switch {} --switch-index {}: the branch has {} {} point(s)",
                kind.label(),
                args.switch_index,
                found.len(),
                kind.label()
            )));
        };
        let (switched, mut side) = match kind {
            Kind::PeriodDoubling => {
                let (doubled, b) =
                    switch_at_period_doubling(&orbits, at, args.switch_offset, &settings)
                        .map_err(CliError::compute)?;
                let (csv, mut side) = branch_files(&doubled, &b, args, name)?;
                side["periods"] = json!(2);
                side["segments"] = json!(doubled.segments());
                (csv, side)
            }
            _ => {
                let b = switch_at_branch_point(&orbits, at, args.switch_offset, &settings)
                    .map_err(CliError::compute)?;
                branch_files(&orbits, &b, args, name)?
            }
        };
        side["switched_at"] = json!({ "kind": kind.label(), "parameter": at.point.lambda, "index": args.switch_index, "offset": args.switch_offset });
        sidecar["switched_branch"] = json!(args.switch_out);
        outputs.write(csv_s, switched.text().as_bytes())?;
        outputs.write(json_s, json_text(&side).as_bytes())?;
    }
    outputs.write(csv_id, csv.text().as_bytes())?;
    outputs.write(json_id, json_text(&sidecar).as_bytes())?;
    outputs.commit()?;
    for s in &branch.special {
        eprintln!("{:<16} at {}", s.kind.label(), s.point.lambda);
    }
    eprintln!("{} points", branch.points.len());
    Ok(())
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
        if !(v.is_finite() && v > 0.0) {
            return Err(CliError::usage(format!(
                "{flag} {v}: must be finite and > 0"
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
    let values = axis.values();
    let fam = family(osc, &args.family);
    let settings = DiagramSettings {
        transient_periods: args.transient_periods,
        strobe_points: args.strobe_points,
        steps_per_period: args.steps_per_period,
    };
    let mut outputs = Outputs::new();
    let csv_id = outputs.plan("--out", &args.out)?;
    let json_id = outputs.plan("--out", &args.out.with_extension("json"))?;
    eprintln!(
        "bifurcation: {} values x 2 sweeps x {} periods",
        values.len(),
        args.transient_periods + args.strobe_points
    );
    let progress = Progress::new();
    let diagram = with_progress_bar(
        "bifurcation",
        || progress.get(),
        || {
            stroboscopic(
                &fam,
                &values,
                osc.rest(),
                &settings,
                &|y| osc.escaped(y),
                &progress,
            )
        },
    )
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
    outputs.write(json_id, json_text(&sidecar).as_bytes())?;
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
    let work = (args.transient_periods as u128 + args.strobe_points as u128)
        * args.steps_per_period as u128;
    if work > 1u128 << 40 {
        return Err(CliError::usage(
            "--transient-periods, --strobe-points and --steps-per-period: too many steps per value",
        ));
    }
    let model = args.family.model.build()?;
    with_family!(model, args, osc, family, run_diagram)
}
