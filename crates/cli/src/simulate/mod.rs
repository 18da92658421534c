//! `roadchaos simulate`: one trajectory at a chosen forcing and initial state, sampled on a
//! grid, with the escape event. Parsing, a call to `roadchaos_escape::simulate` and file
//! writes only.

mod args;

pub use args::SimulateArgs;
use args::{MAX_SAMPLES, SolverArg};

use roadchaos_escape::{Oscillator, Sampling, Solver, simulate};
use roadchaos_files::{Outputs, json_text, simulation_table};
use serde_json::json;

use crate::error::CliError;
use crate::models::{Model, ModelArg, with_model};
use roadchaos_chaos::{LyapunovSettings, Spectrum, lyapunov_spectrum};
use roadchaos_modelfile::SizedOscillator;

fn initial_state<O: Oscillator<N, M>, const N: usize, const M: usize>(
    osc: &O,
    args: &SimulateArgs,
) -> Result<[f64; N], CliError> {
    if args.steady {
        if args.model.model != ModelArg::QuarterCar {
            return Err(CliError::usage(
                "--steady: the unsprung mass's steady state is the quarter car's; give --initial for this model",
            ));
        }
        return Ok(osc.basin_state(args.omega, args.a, 0.0, 0.0));
    }
    let Some(text) = &args.initial else {
        return Ok(osc.rest());
    };
    let values: Vec<f64> = text
        .split(',')
        .map(|v| {
            v.trim()
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| {
                    CliError::usage(format!("--initial {text:?}: {v:?} is not a finite number"))
                })
        })
        .collect::<Result<_, _>>()?;
    values.try_into().map_err(|v: Vec<f64>| {
        CliError::usage(format!(
            "--initial {text:?}: {} components, the model has {N} ({})",
            v.len(),
            osc.component_names().join(", ")
        ))
    })
}

/// Runs `roadchaos simulate`: checks the arguments and the output paths, integrates, writes
/// the samples and the sidecar.
pub fn run(args: &SimulateArgs) -> Result<(), CliError> {
    if args.solver == SolverArg::Rk4 && (args.rtol.is_some() || args.atol.is_some()) {
        return Err(CliError::usage(
            "--rtol/--atol: the tolerances of the adaptive solvers (dop853, dopri5); --solver rk4 takes --step",
        ));
    }
    if args.solver == SolverArg::Rk4 && args.spectrum {
        return Err(CliError::usage(
            "--spectrum: the variational equations are integrated by DOP853 at --rtol; give --solver dop853 or dopri5",
        ));
    }
    if args.solver != SolverArg::Rk4 && args.step.is_some() {
        return Err(CliError::usage(
            "--step: the fixed step of --solver rk4; the adaptive solvers choose their steps from --rtol and --atol",
        ));
    }
    for (flag, v) in [
        ("--omega", args.omega),
        ("--rtol", args.rtol()),
        ("--atol", args.atol()),
        ("--step", args.step()),
        ("--dt", args.dt),
        ("--duration", args.duration),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(CliError::usage(format!(
                "{flag} {v}: must be finite and > 0"
            )));
        }
    }
    for (flag, v) in [("--a", args.a), ("--transient", args.transient)] {
        if !v.is_finite() || (flag == "--transient" && v < 0.0) {
            return Err(CliError::usage(format!(
                "{flag} {v}: must be finite{}",
                if flag == "--transient" {
                    " and >= 0"
                } else {
                    ""
                }
            )));
        }
    }
    let samples = (args.duration / args.dt).floor() + 1.0;
    if samples > MAX_SAMPLES {
        return Err(CliError::usage(format!(
            "--duration {} / --dt {} is {samples:.3e} samples, more than {MAX_SAMPLES:.0e}; sample less often",
            args.duration, args.dt
        )));
    }
    let solver = match args.solver {
        SolverArg::Dop853 => Solver::Dop853 {
            rtol: args.rtol(),
            atol: args.atol(),
        },
        SolverArg::Dopri5 => Solver::Dopri5 {
            rtol: args.rtol(),
            atol: args.atol(),
        },
        SolverArg::Rk4 => Solver::Rk4 { step: args.step() },
    };
    let sampling = Sampling {
        discard: args.transient,
        record: args.duration,
        dt: args.dt,
    };
    let model = args.model.build()?;
    let mut outputs = Outputs::new();
    let csv_id = outputs.plan("--out", &args.out)?;
    let json_id = outputs.plan_sidecar("--out", &args.out)?;
    let (csv, details) = with_model!(model, osc => {
        let initial = initial_state(osc, args)?;
        let run = simulate(osc, args.omega, args.a, initial, &sampling, solver)
            .map_err(|e| integration_error(e, args))?;
        (simulation_table(&run, "t [time]", &osc.component_names()), json!({
            "initial_state": initial,
            "escaped_at": run.escaped_at,
            "accepted_steps": run.steps,
            "samples": run.samples.len(),
        }))
    });
    let sidecar = json!({
        "generated_by": "roadchaos simulate",
        "program": crate::provenance::program(),
        "model": args.model.describe(),
        "omega": args.omega, "a": args.a,
        "solver": match solver {
            Solver::Rk4 { step } => json!({ "method": solver.name(), "step": step }),
            Solver::Dop853 { rtol, atol } | Solver::Dopri5 { rtol, atol } => {
                json!({ "method": solver.name(), "rtol": rtol, "atol": atol, "output": "dense output on the sampling grid" })
            }
        },
        "sampling": { "transient": args.transient, "duration": args.duration, "dt": args.dt },
        "run": details,
        "lyapunov_spectrum": spectrum_record(&model, args, details["escaped_at"].is_null())?,
    });
    outputs.write(csv_id, csv.text().as_bytes())?;
    if let Some(id) = json_id {
        outputs.write(id, json_text(&sidecar).as_bytes())?;
    }
    outputs.commit()?;
    match details["escaped_at"].as_f64() {
        Some(t) => eprintln!("escaped at t = {t}"),
        None => eprintln!("stayed in the well"),
    }
    Ok(())
}

/// The sidecar's Lyapunov spectrum of the orbit, when `--spectrum` asks for it and the orbit
/// stayed; null otherwise.
fn spectrum_record(
    model: &Model,
    args: &SimulateArgs,
    stayed: bool,
) -> Result<serde_json::Value, CliError> {
    if !args.spectrum {
        return Ok(serde_json::Value::Null);
    }
    if !stayed {
        eprintln!("--spectrum: the orbit escaped; no spectrum");
        return Ok(json!({ "not_computed": "the orbit escaped" }));
    }
    let spectrum = match model {
        Model::QuarterCar(o) => spectrum_of::<_, 4, 8, 20>(o, args),
        Model::Helmholtz(o) => spectrum_of::<_, 2, 4, 6>(o, args),
        Model::File(SizedOscillator::Two(o)) => spectrum_of::<_, 2, 4, 6>(o, args),
        Model::File(SizedOscillator::Three(o)) => spectrum_of::<_, 3, 6, 12>(o, args),
        Model::File(SizedOscillator::Four(o)) => spectrum_of::<_, 4, 8, 20>(o, args),
    }?;
    Ok(json!({
        "exponents": spectrum.exponents,
        "units": "1/time",
        "kaplan_yorke_dimension": spectrum.kaplan_yorke,
        "sum": spectrum.sum(),
        "averaged_over": spectrum.time,
        "method": "Benettin/Shimada-Nagashima: the variational equations by DOP853 (rtol = atol = --rtol), QR re-orthonormalisation once per forcing period",
    }))
}

/// The Lyapunov spectrum (`A = N (N + 1)` variational states) of the orbit `args` sets.
fn spectrum_of<O, const N: usize, const M: usize, const A: usize>(
    osc: &O,
    args: &SimulateArgs,
) -> Result<Spectrum, CliError>
where
    O: Oscillator<N, M>,
{
    let settings = LyapunovSettings::per_forcing_period(
        args.transient,
        args.duration,
        args.omega,
        args.rtol(),
    );
    let initial = initial_state(osc, args)?;
    lyapunov_spectrum::<_, N, A>(&osc.single(args.omega, args.a), 0.0, initial, &settings)
        .map_err(|e| CliError::compute(format!("--spectrum at --rtol {}: {e}", args.rtol())))
}

/// An integration that failed, named by the options that set it: the solver and its
/// tolerances or step, and the time integrated (`--transient`, `--duration`).
fn integration_error(e: roadchaos_escape::ExperimentError, args: &SimulateArgs) -> CliError {
    match e {
        roadchaos_escape::ExperimentError::Ode(_) => {
            let solver = match args.solver {
                SolverArg::Rk4 => format!("--solver rk4 --step {}", args.step()),
                _ => format!("--rtol {} --atol {}", args.rtol(), args.atol()),
            };
            CliError::compute(format!(
                "{solver} over --transient {} + --duration {}: {e}; loosen the tolerances or shorten the run",
                args.transient, args.duration
            ))
        }
        roadchaos_escape::ExperimentError::DoesNotFit { name, .. } => {
            CliError::usage(format!("--{name}: {e}"))
        }
        roadchaos_escape::ExperimentError::TooManySteps { .. } => CliError::usage(format!(
            "--transient {} + --duration {} at --step {}: {e}",
            args.transient,
            args.duration,
            args.step()
        )),
        e => e.into(),
    }
}
