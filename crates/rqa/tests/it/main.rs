//! The integration tests of `rqa`, one binary (one link of the crate and its dependencies
//! instead of one per file): each module is one file of tests.

mod cancel;
#[cfg(feature = "surrogates")]
mod confidence;
mod embedding;
mod invariants;
mod naive;
mod neighbours;
mod network;
mod partial;
mod passes;
mod serde;
mod series;
#[cfg(feature = "surrogates")]
mod significance;
mod skeleton;
mod thresholds;
mod trend;
