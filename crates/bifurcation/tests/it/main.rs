//! The integration tests of `bifurcation`, one binary (one link of the crate and its dependencies
//! instead of one per file): each module is one file of tests.

mod attractors;
mod common;
mod curves;
mod known;
mod linear;
mod quarter_car;
