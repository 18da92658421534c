//! Files: the one CSV format and atomic writer of the shells (`roadchaos-files`), so that a run
//! is byte-for-byte reproducible.

pub use roadchaos_files::{Cell, Csv, write_atomic};
