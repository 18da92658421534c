//! The pieces of the `roadchaos` command line: atomic file writes and a reader for numeric tables
//! (reused by xtask), the `rqa`, `sweep` and `basin` subcommands and the batched escape-time
//! computation behind `basin`.
#![deny(missing_docs)]

pub mod basin;
pub mod io;
pub mod rqa_cmd;
pub mod sweep;
