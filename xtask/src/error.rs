//! The one error of the task runner: a library's error carried as it is, or a message of ours
//! naming the item, file or value that failed.

use roadchaos_bifurcation::BifurcationError;
use roadchaos_chaos::ChaosError;
use roadchaos_drive::DriveError;
use roadchaos_escape::ExperimentError;
use roadchaos_files::plot::PlotError;
use roadchaos_melnikov::MelnikovError;
use roadchaos_model::ModelError;
use roadchaos_network::NetworkError;
use roadchaos_ode::OdeError;
use roadchaos_rqa::RqaError;

/// Why a task failed.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// An integration failed.
    #[error(transparent)]
    Ode(#[from] OdeError),
    /// A model's parameters were refused.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// The Melnikov analysis failed.
    #[error(transparent)]
    Melnikov(#[from] MelnikovError),
    /// An experiment of `roadchaos-escape` failed.
    #[error(transparent)]
    Experiment(#[from] ExperimentError),
    /// A continuation or a bifurcation diagram failed.
    #[error(transparent)]
    Bifurcation(#[from] BifurcationError),
    /// A Lyapunov exponent, a section or a 0-1 test failed.
    #[error(transparent)]
    Chaos(#[from] ChaosError),
    /// A recurrence analysis failed.
    #[error(transparent)]
    Rqa(#[from] RqaError),
    /// A recurrence network failed.
    #[error(transparent)]
    Network(#[from] NetworkError),
    /// A drive over a random road failed.
    #[error(transparent)]
    Drive(#[from] DriveError),
    /// A plot could not be drawn.
    #[error(transparent)]
    Plot(#[from] PlotError),
    /// A file could not be read.
    #[error(transparent)]
    Io(#[from] std::io::Error),
    /// What failed, in our words (a file that could not be written, a check that did not hold).
    #[error("{0}")]
    Message(String),
}

impl From<String> for Error {
    fn from(message: String) -> Self {
        Error::Message(message)
    }
}

impl From<&str> for Error {
    fn from(message: &str) -> Self {
        Error::Message(message.to_owned())
    }
}

/// The result of a task's step.
pub type Result<T, E = Error> = std::result::Result<T, E>;
