//! The integration tests of `ode`, one binary (one link of the crate and its dependencies
//! instead of one per file): each module is one file of tests.

mod common;
mod convergence;
mod errors;
mod events;
mod reference;
mod solve_ivp;
