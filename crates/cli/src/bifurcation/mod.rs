//! `roadchaos continue` (a branch of periodic orbits in one parameter, its multipliers and
//! special points) and `roadchaos bifurcation` (the brute-force stroboscopic diagram, up and
//! down the parameter). Parsing, checks, calls to `roadchaos-bifurcation` and file writes only.

mod continuation;
mod diagram;
mod family;

pub use continuation::{ContinueArgs, run_continue_cmd};
pub use diagram::{DiagramArgs, run_diagram_cmd};
