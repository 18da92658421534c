//! `roadchaos rqa`: recurrence quantification analysis of a user's own data — its arguments
//! (`args`, the threshold options' values `rules`; the series and its embedding are `crate::series`), the run (`run`: read → plan → analyse →
//! write), its outputs (`output`, `plot`), and the analyses beside the measures: surrogate tests
//! (`surrogates`), windows' confidence bands (`confidence`), recurrence networks (`network`),
//! split runs (`parts`) and several thresholds in one sweep (`thresholds`).

mod args;
mod confidence;
mod network;
mod output;
mod parts;
mod plot;
mod rules;
mod run;
mod surrogates;
mod thresholds;

pub use args::RqaArgs;
pub use parts::{RqaMergeArgs, merge};
pub use run::run;
