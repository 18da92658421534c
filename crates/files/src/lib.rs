//! The file formats of the roadchaos shells (`roadchaos` and `cargo xtask`), written once:
//!
//! - [`write_atomic`]: a temporary file in the same folder, then a rename; [`read_table`]: the
//!   numeric tables users hand to `roadchaos rqa`.
//! - [`Csv`] and [`Cell`]: tables with typed cells in one fixed format.
//! - [`sweep_table`], [`basin_table`], [`simulation_table`]: one formatter per kind of row of
//!   the experiments of `roadchaos-escape`.
//! - [`write_json`]: the JSON sidecars; [`recurrence_png`]: recurrence plots.
//!
//! Only the shells depend on this crate; the libraries do no I/O.
#![deny(missing_docs)]

mod csv;
mod io;
mod json;
mod png;
mod tables;

pub use csv::{Cell, Csv};
pub use io::{Table, read_table, write_atomic};
pub use json::write_json;
pub use png::recurrence_png;
pub use tables::{SWEEP_COLUMNS, basin_table, simulation_table, sweep_table};
