//! The pieces of the `roadchaos` command line: atomic file writes and a reader for numeric tables
//! (reused by xtask), the `rqa` and `sweep` subcommands.
#![deny(missing_docs)]

pub mod io;
pub mod rqa_cmd;
pub mod sweep;
