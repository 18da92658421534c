//! A forced oscillator from a model file, for every experiment of `roadchaos-escape` without
//! writing Rust.
//!
//! A model file is TOML:
//!
//! ```toml
//! name = "Helmholtz-Thompson oscillator"
//! source = "Thompson, Proc. R. Soc. A 421, 195 (1989)"
//!
//! [parameters]          # names and defaults (finite numbers)
//! beta = 0.1
//!
//! [[state]]             # the well coordinate first, then its rate, then any others
//! name = "x"
//! unit = "1"
//! rate = "v"
//!
//! [[state]]
//! name = "v"
//! rate = "-beta*v - x + x^2 + a*sin(omega*t)"
//!
//! [escape]              # escaped exactly where the margin is positive (continuous)
//! margin = "x - 2"
//!
//! [well]                # the unforced well of (q, p) = the first two states: margin < 0
//! margin = "max(x - 1, v^2/2 + x^2/2 - x^3/3 - 1/6)"
//!
//! # rest = [0, 0]       # where a sweep starts (default: zeros)
//!
//! [melnikov]            # optional: q'' + c q' + V'(q) = a F(omega) sin(omega t + phi)
//! potential = "x^2/2 - x^3/3"
//! damping = "beta"
//! # forcing = "1"       # F(omega), the amplitude per unit a (default 1)
//! ```
//!
//! The rates are expressions of the states, the parameters, time `t` and the forcing's
//! frequency `omega` and amplitude `a` (the equations must be `2π/omega`-periodic in `t`), in
//! the language of `roadchaos-expr`.
//!
//! - [`ModelFile::parse`]: the text read and checked, every error a [`ModelFileError`] at the
//!   file's line and column: TOML syntax, unknown fields and names (with the closest one), a
//!   state without a rate, a name taken twice, non-finite defaults, margins of what they may not
//!   read, an escape margin that jumps where an `if` switches, a non-finite rate or Jacobian, an escaped or out-of-well rest state.
//! - [`FileOscillator`]: the oscillator at the defaults with some parameters changed, an
//!   [`Oscillator`](roadchaos_escape::Oscillator): the parameters folded into the equations, the
//!   Jacobian and the tangent equations `δ' = J δ` derived symbolically, all evaluated by tapes
//!   that do only arithmetic, the forcing's terms of time once per call for the eight lanes.
//! - [`FileMelnikov`]: the Melnikov critical curve of the file's optional `[melnikov]`
//!   reduction (`potential` of the well coordinate, `damping`, `forcing` per unit `a`).

mod compile;
mod continuity;
mod error;
mod melnikov;
mod oscillator;
mod spec;

pub use error::ModelFileError;
pub use melnikov::{FileMelnikov, FilePotential};
pub use oscillator::{FileBatch, FileOscillator, FileSingle, FileTangentBatch, SizedOscillator};
pub use spec::{FORCING, MAX_FILE, MAX_STATES, ModelFile, State};
