//! The options of `roadchaos simulate` (the manual is on the subcommand in `main.rs`).

use std::path::PathBuf;

use clap::{Args, ValueEnum};

use crate::models::ModelArgs;

/// The most samples `simulate` writes (about 2 GB of CSV).
pub const MAX_SAMPLES: f64 = 2e7;

impl SimulateArgs {
    /// The adaptive solvers' relative tolerance.
    pub fn rtol(&self) -> f64 {
        self.rtol.unwrap_or(1e-10)
    }

    /// The adaptive solvers' absolute tolerance.
    pub fn atol(&self) -> f64 {
        self.atol.unwrap_or(1e-12)
    }

    /// RK4's step.
    pub fn step(&self) -> f64 {
        self.step.unwrap_or(0.001)
    }
}

/// The solvers on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SolverArg {
    /// Dormand-Prince 8(5,3), adaptive (--rtol, --atol).
    Dop853,
    /// Dormand-Prince 5(4), adaptive (--rtol, --atol).
    Dopri5,
    /// Classical RK4 with the fixed step --step.
    Rk4,
}

/// The options of `roadchaos simulate` (the manual is on the subcommand in `main.rs`).
#[derive(Debug, Clone, Args)]
pub struct SimulateArgs {
    /// Forcing frequency ω.
    #[arg(long, default_value_t = 1.5, allow_hyphen_values = true)]
    pub omega: f64,
    /// Forcing amplitude a.
    #[arg(long, default_value_t = 0.08, allow_hyphen_values = true)]
    pub a: f64,
    #[command(flatten)]
    pub model: ModelArgs,
    /// Initial state, comma-separated (4 components for the quarter car, 2 for
    /// Helmholtz-Thompson); rest by default.
    #[arg(long, allow_hyphen_values = true, conflicts_with = "steady")]
    pub initial: Option<String>,
    /// Quarter car: start with the sprung mass at rest and the unsprung mass on its steady
    /// state of Eq. 9.
    #[arg(long)]
    pub steady: bool,
    /// The solver.
    #[arg(long, value_enum, default_value_t = SolverArg::Dop853)]
    pub solver: SolverArg,
    /// Relative tolerance of the adaptive solvers [default: 1e-10].
    #[arg(long, allow_hyphen_values = true)]
    pub rtol: Option<f64>,
    /// Absolute tolerance of the adaptive solvers [default: 1e-12].
    #[arg(long, allow_hyphen_values = true)]
    pub atol: Option<f64>,
    /// Step of RK4 [default: 0.001].
    #[arg(long, allow_hyphen_values = true)]
    pub step: Option<f64>,
    /// Sampling step of the output.
    #[arg(long, default_value_t = 0.00418, allow_hyphen_values = true)]
    pub dt: f64,
    /// Transient left out before sampling.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub transient: f64,
    /// Time sampled after the transient.
    #[arg(long, default_value_t = 100.0, allow_hyphen_values = true)]
    pub duration: f64,
    /// Also the Lyapunov spectrum of the orbit over the sampled time (after --transient, for
    /// --duration): the variational equations by DOP853 at --rtol, the tangent basis
    /// re-orthonormalised once per forcing period, with the Kaplan-Yorke dimension, in the
    /// sidecar (not for an orbit that escapes).
    #[arg(long)]
    pub spectrum: bool,
    /// CSV file of the samples; a JSON sidecar (settings, escape event) is written beside it.
    #[arg(long)]
    pub out: PathBuf,
}
