//! `roadchaos melnikov`: the Melnikov critical curve `a_c(ω)` of a model — the quarter car's
//! (corrected, and Eq. 18 as printed), the Helmholtz-Thompson oscillator's (closed form), or a
//! model file's `[melnikov]` reduction (its separatrix integrated numerically). Parsing, the
//! libraries' criteria and file writes only.

use std::path::PathBuf;

use clap::Args;
use roadchaos_escape::Axis;
use roadchaos_files::{Csv, Outputs, json_text};
use roadchaos_melnikov::{Separatrix, corrected, eq18_as_printed, helmholtz_critical_forcing};
use roadchaos_model::presets;
use serde_json::{Value, json};

use crate::error::CliError;
use crate::models::{Criterion, ModelArgs};

/// The most frequencies of one curve.
const MAX_FREQUENCIES: usize = 100_000;

/// The options of `roadchaos melnikov` (the manual is on the subcommand in `main.rs`).
#[derive(Debug, Clone, Args)]
pub struct MelnikovArgs {
    /// Output table (CSV); its JSON sidecar goes beside it.
    #[arg(long)]
    pub out: PathBuf,
    /// Frequencies: `from:to:count` (linear), all > 0.
    #[arg(long, default_value = "0.5:4:200", allow_hyphen_values = true)]
    pub omega: String,
    #[command(flatten)]
    pub model: ModelArgs,
}

/// Runs `roadchaos melnikov`.
pub fn run(args: &MelnikovArgs) -> Result<(), CliError> {
    let axis: Axis = args
        .omega
        .parse()
        .map_err(|e| CliError::usage(format!("--omega {}: {e}", args.omega)))?;
    if !(axis.from > 0.0 && axis.to > 0.0) {
        return Err(CliError::usage(format!(
            "--omega {}: frequencies must be > 0",
            args.omega
        )));
    }
    if axis.count > MAX_FREQUENCIES {
        return Err(CliError::usage(format!(
            "--omega {}: {} frequencies, more than {MAX_FREQUENCIES}",
            args.omega, axis.count
        )));
    }
    let criterion = args.model.criterion()?;
    let mut outputs = Outputs::new();
    let csv_id = outputs.plan("--out", &args.out)?;
    let json_id = outputs.plan_sidecar("--out", &args.out)?;
    let printed = matches!(criterion, Criterion::QuarterCar(_));
    let mut header = vec!["omega [rad/time]", "a_c [forcing amplitude]"];
    if printed {
        header.push("eta_eq18_as_printed [forcing amplitude]");
    }
    let mut csv = Csv::new(&header);
    for omega in axis.values() {
        let fail = |e: roadchaos_melnikov::MelnikovError| {
            CliError::compute(format!("--omega {}: at omega = {omega}: {e}", args.omega))
        };
        let a_c = match &criterion {
            Criterion::QuarterCar(variant) => corrected(&presets::PAPER, *variant, omega),
            Criterion::Helmholtz(beta) => helmholtz_critical_forcing(*beta, omega),
            Criterion::File(m) => m.critical_amplitude(omega),
        }
        .map_err(fail)?;
        if printed {
            csv.row(&[
                omega,
                a_c,
                eq18_as_printed(&presets::PAPER, omega).map_err(fail)?,
            ]);
        } else {
            csv.row(&[omega, a_c]);
        }
    }
    let sidecar = json!({
        "generated_by": "roadchaos melnikov",
        "program": crate::provenance::program(),
        "model": args.model.describe(),
        "omega": { "from": axis.from, "to": axis.to, "count": axis.count },
        "criterion": describe(&criterion),
    });
    outputs.write(csv_id, csv.text().as_bytes())?;
    if let Some(id) = json_id {
        outputs.write(id, json_text(&sidecar).as_bytes())?;
    }
    outputs.commit().map_err(CliError::from)
}

/// How the curve was computed, for the sidecar.
fn describe(c: &Criterion) -> Value {
    match c {
        Criterion::QuarterCar(_) => json!({
            "method": "closed form (docs/melnikov.md): the corrected derivation, a_c = c 2 sinh(pi omega/sqrt 2) / (3 pi sqrt(-A3) omega^3) / gain(omega); eta_eq18_as_printed is the paper's Eq. 18 as plotted in Fig. 4",
        }),
        Criterion::Helmholtz(beta) => json!({
            "method": "closed form: F_c = beta sinh(pi omega) / (5 pi omega^2) (Thompson 1989)",
            "damping": beta,
        }),
        Criterion::File(m) => {
            let orbit = match m.separatrix() {
                Separatrix::Homoclinic { saddle, turning } => {
                    json!({ "kind": "homoclinic", "saddle": saddle, "turning_point": turning })
                }
                Separatrix::Heteroclinic { left, right } => {
                    json!({ "kind": "heteroclinic", "saddles": [left, right] })
                }
            };
            json!({
                "method": "q'' + c q' + V'(q) = a F(omega) sin(omega t + phi): a_c = c int v^2 / (|F(omega)| |int v exp(i omega s) ds|) along the separatrix of V, integrated by DOP853 (rtol 1e-13) to 1e-5 of its length from the saddle, the linearised approach beyond in closed form",
                "damping": m.damping(),
                "separatrix": orbit,
            })
        }
    }
}
