//! The escape crate's integration tests, one binary.

mod along;
mod attractor_kinds;
mod common;
mod ensemble;
mod linear;
mod sampled;
mod sensitivity;
mod shock;
mod tiles;
