//! The integration tests of `xtask`, one binary (one link of the crate and its dependencies
//! instead of one per file): each module is one file of tests.

mod cli;
mod faults;
mod tidy;
mod verify;
