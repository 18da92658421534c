//! The integration tests of `model`, one binary (one link of the crate and its dependencies
//! instead of one per file): each module is one file of tests.

mod batch;
mod experiments;
mod iso_road;
mod model;
