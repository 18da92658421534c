//! The model file crate's tests: the Helmholtz-Thompson file against the built-in model in
//! every experiment, and the bad files.

mod attractors;
mod bad_files;
mod helmholtz;
mod melnikov;
