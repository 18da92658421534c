//! The options that name a family of periodic orbits (the model, the parameter, the other parameters' values), shared by `roadchaos continue` and `roadchaos bifurcation`.

use clap::{Args, ValueEnum};
use roadchaos_bifurcation::{Forced, ForcingParameter, Kind, forced_family};
use roadchaos_escape::Oscillator;
use serde_json::{Value, json};

use crate::error::CliError;
use crate::models::ModelArgs;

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
    pub fn kind(self) -> Kind {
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
    /// The forcing frequency, fixed when --parameter a [default: 1.5].
    #[arg(long, allow_hyphen_values = true)]
    pub omega: Option<f64>,
    /// The forcing amplitude, fixed when --parameter omega [default: 0.08].
    #[arg(long, allow_hyphen_values = true)]
    pub a: Option<f64>,
}

impl FamilyArgs {
    /// The fixed forcing frequency (`--parameter a`).
    pub fn omega(&self) -> f64 {
        self.omega.unwrap_or(1.5)
    }

    /// The fixed forcing amplitude (`--parameter omega`).
    pub fn a(&self) -> f64 {
        self.a.unwrap_or(0.08)
    }

    /// Checks the fixed parameter; the varied one's option is refused, as it does not apply.
    pub fn check(&self) -> Result<(), CliError> {
        match self.parameter {
            ParameterArg::A => {
                if self.a.is_some() {
                    return Err(CliError::usage(
                        "--a: the amplitude is the varied parameter here (--parameter a); its values are --from/--to or --values",
                    ));
                }
                let omega = self.omega();
                if !(omega.is_finite() && omega > 0.0) {
                    return Err(CliError::usage(format!(
                        "--omega {omega}: must be finite and > 0"
                    )));
                }
            }
            ParameterArg::Omega => {
                if self.omega.is_some() {
                    return Err(CliError::usage(
                        "--omega: the frequency is the varied parameter here (--parameter omega); its values are --from/--to or --values",
                    ));
                }
                if !self.a().is_finite() {
                    return Err(CliError::usage(format!("--a {}: must be finite", self.a())));
                }
            }
        }
        Ok(())
    }

    /// Checks a value of the varied parameter.
    pub fn check_value(&self, flag: &str, v: f64) -> Result<(), CliError> {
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

    pub fn column(&self) -> &'static str {
        match self.parameter {
            ParameterArg::A => "a [forcing amplitude]",
            ParameterArg::Omega => "omega [rad/time]",
        }
    }

    pub fn describe(&self) -> Value {
        let mut v = json!({ "model": self.model.describe() });
        match self.parameter {
            ParameterArg::A => {
                v["parameter"] = json!("a");
                v["omega"] = json!(self.omega());
            }
            ParameterArg::Omega => {
                v["parameter"] = json!("omega");
                v["a"] = json!(self.a());
            }
        }
        v
    }
}

/// Runs `body` with the family of `args` at the model's sizes: `$osc` the oscillator, the
/// family named `$family`, and `N`, `A` as the const generics of the state and the variational
/// system.
macro_rules! with_family {
    ($model:expr, $args:expr, $osc:ident, $family:ident, $run:ident) => {
        match $model {
            Model::QuarterCar(ref $osc) => $run::<_, 4, 8, 20>($osc, $args),
            Model::Helmholtz(ref $osc) => $run::<_, 2, 4, 6>($osc, $args),
            Model::File(roadchaos_modelfile::SizedOscillator::Two(ref $osc)) => {
                $run::<_, 2, 4, 6>($osc, $args)
            }
            Model::File(roadchaos_modelfile::SizedOscillator::Three(ref $osc)) => {
                $run::<_, 3, 6, 12>($osc, $args)
            }
            Model::File(roadchaos_modelfile::SizedOscillator::Four(ref $osc)) => {
                $run::<_, 4, 8, 20>($osc, $args)
            }
        }
    };
}
pub(crate) use with_family;

/// The family of orbits of `osc` in the chosen parameter.
pub fn family<'a, O: Oscillator<N, M>, const N: usize, const M: usize>(
    osc: &'a O,
    f: &FamilyArgs,
) -> Forced<impl Fn(f64) -> O::Single + Sync + 'a, impl Fn(f64) -> f64 + Sync> {
    let parameter = match f.parameter {
        ParameterArg::A => ForcingParameter::Amplitude { omega: f.omega() },
        ParameterArg::Omega => ForcingParameter::Frequency { a: f.a() },
    };
    forced_family(parameter, move |omega, a| osc.single(omega, a))
}
