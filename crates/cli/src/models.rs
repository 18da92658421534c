//! `--model` and its parameters: which oscillator a subcommand runs, and the dispatch to the
//! generic experiments.

use clap::{Args, ValueEnum};
use roadchaos_model::{HelmholtzThompson, QuarterCarOscillator, Variant, presets};
use serde_json::{Value, json};

use crate::error::CliError;

/// The oscillators on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ModelArg {
    /// The paper's quarter car (Eqs 7-8, ε = 1), state [y, v, x2, dx2/dτ], road a cos ωτ.
    QuarterCar,
    /// The Helmholtz-Thompson oscillator x'' + β x' + x − x² = a sin ωt, state [x, dx/dt].
    Helmholtz,
}

/// Model variants on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum VariantArg {
    /// Eq. 8 exactly as printed.
    Printed,
    /// Eq. 8 as derived from Eqs 1-2.
    Derived,
}

impl From<VariantArg> for Variant {
    fn from(v: VariantArg) -> Self {
        match v {
            VariantArg::Printed => Variant::AsPrinted,
            VariantArg::Derived => Variant::Derived,
        }
    }
}

/// The options that choose the oscillator, shared by `simulate`, `sweep` and `basin`.
#[derive(Debug, Clone, Args)]
pub struct ModelArgs {
    /// The oscillator.
    #[arg(long, value_enum, default_value_t = ModelArg::QuarterCar)]
    pub model: ModelArg,
    /// Quarter car: which Eq. 8 [default: printed].
    #[arg(long, value_enum)]
    variant: Option<VariantArg>,
    /// Helmholtz-Thompson: the damping β [default: 0.1].
    #[arg(long, allow_hyphen_values = true)]
    beta: Option<f64>,
}

/// A built oscillator, one arm per model.
pub enum Model {
    /// The quarter car with the paper's parameters.
    QuarterCar(QuarterCarOscillator),
    /// The Helmholtz-Thompson oscillator.
    Helmholtz(HelmholtzThompson),
}

impl ModelArgs {
    /// The quarter car's Eq. 8 (`--variant`, the printed one by default).
    fn variant(&self) -> VariantArg {
        self.variant.unwrap_or(VariantArg::Printed)
    }

    /// The Helmholtz-Thompson damping (`--beta`, 0.1 by default).
    fn beta(&self) -> f64 {
        self.beta.unwrap_or(0.1)
    }

    /// Builds the oscillator, refusing bad parameters and an option of the other model.
    pub fn build(&self) -> Result<Model, CliError> {
        match (self.model, self.variant, self.beta) {
            (ModelArg::QuarterCar, _, Some(b)) => {
                return Err(CliError::usage(format!(
                    "--beta {b}: the damping of --model helmholtz; the quarter car's parameters are the paper's"
                )));
            }
            (ModelArg::Helmholtz, Some(_), _) => {
                return Err(CliError::usage(
                    "--variant: a choice of the quarter car's Eq. 8; give --model quarter-car",
                ));
            }
            _ => {}
        }
        match self.model {
            ModelArg::QuarterCar => {
                QuarterCarOscillator::new(presets::PAPER, self.variant().into())
                    .map(Model::QuarterCar)
                    .map_err(CliError::usage)
            }
            ModelArg::Helmholtz => HelmholtzThompson::new(self.beta())
                .map(Model::Helmholtz)
                .map_err(|e| CliError::usage(format!("--beta {}: {e}", self.beta()))),
        }
    }

    /// The model's description for a JSON sidecar.
    pub fn describe(&self) -> Value {
        match self.model {
            ModelArg::QuarterCar => {
                let p = presets::PAPER;
                let variant: Variant = self.variant().into();
                json!({
                    "model": "quarter-car",
                    "equations": "Eqs 7-8 with epsilon = 1, state [y, v, x2, dx2/dtau], time tau = A1 t, road x0 = a cos(omega tau)",
                    "variant": format!("{variant:?}"),
                    "C1": p.c1, "C2": p.c2, "A1": p.a1, "A2": p.a2, "A3": p.a3, "M": p.m_ratio,
                    "escape": "|y| rises through 2 y_s, y_s = 1/sqrt(-A3)",
                    "well": "|y| < y_s and v^2/2 + V(y) < V(y_s)",
                    "time_unit": "tau = A1 t",
                })
            }
            ModelArg::Helmholtz => json!({
                "model": "helmholtz",
                "equations": "x'' + beta x' + x - x^2 = a sin(omega t), state [x, dx/dt]",
                "beta": self.beta(),
                "escape": "x rises through 2 (twice the saddle x_s = 1)",
                "well": "x < 1 and v^2/2 + x^2/2 - x^3/3 < 1/6",
                "time_unit": "t",
            }),
        }
    }

    /// The model in a few words, for a plot's title.
    pub fn short_name(&self) -> String {
        match self.model {
            ModelArg::QuarterCar => match Variant::from(self.variant()) {
                Variant::AsPrinted => "quarter car, Eq. 8 as printed".into(),
                Variant::Derived => "quarter car, Eq. 8 derived".into(),
            },
            ModelArg::Helmholtz => format!("Helmholtz-Thompson, β = {}", self.beta()),
        }
    }

    /// The axis labels of this model's plots: the forcing amplitude, and the basin's two
    /// initial coordinates.
    pub fn plot_labels(&self) -> (&'static str, &'static str, &'static str) {
        match self.model {
            ModelArg::QuarterCar => (
                amplitude_label("quarter-car"),
                "initial y [units of a]",
                "initial v = dy/dτ [units of a]",
            ),
            ModelArg::Helmholtz => (
                amplitude_label("helmholtz"),
                "initial x",
                "initial v = dx/dt",
            ),
        }
    }

    /// The names of the well coordinate and its rate in file headers (`y0`/`v0`, `x0`/`v0`).
    pub fn basin_names(&self) -> (&'static str, &'static str) {
        match self.model {
            ModelArg::QuarterCar => ("y0", "v0"),
            ModelArg::Helmholtz => ("x0", "v0"),
        }
    }
}

/// The forcing amplitude's axis label for a model, by the name its description records
/// (`"model"`: `quarter-car` or `helmholtz`).
pub fn amplitude_label(model: &str) -> &'static str {
    if model == "helmholtz" {
        "forcing amplitude F"
    } else {
        "road amplitude a"
    }
}

/// Runs `$body` with `$osc` bound to the built oscillator, whatever its state size.
macro_rules! with_model {
    ($model:expr, $osc:ident => $body:expr) => {
        match $model {
            $crate::models::Model::QuarterCar(ref $osc) => $body,
            $crate::models::Model::Helmholtz(ref $osc) => $body,
        }
    };
}
pub(crate) use with_model;
