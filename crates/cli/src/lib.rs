//! The pieces of the `roadchaos` command line that other tools reuse: atomic file writes and a
//! reader for numeric tables (CSV or whitespace separated).
#![deny(missing_docs)]

pub mod io;
pub mod rqa_cmd;
