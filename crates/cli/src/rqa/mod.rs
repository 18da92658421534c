//! `roadchaos rqa`: recurrence quantification analysis of a user's own data — its arguments
//! (`args`; the series and its embedding are `crate::series`), the run (`run`: read → plan → analyse →
//! write), its outputs (`output`, `plot`), and the analyses beside the measures: surrogate tests
//! (`surrogates`), windows' confidence bands (`confidence`), recurrence networks (`network`) and
//! split runs (`parts`).

mod args;
mod confidence;
mod network;
mod output;
mod parts;
mod plot;
mod run;
mod surrogates;

pub use args::RqaArgs;
pub use parts::{RqaMergeArgs, merge};
pub use run::run;
