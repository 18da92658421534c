//! The integration tests of `melnikov`, one binary (one link of the crate and its dependencies
//! instead of one per file): each module is one file of tests.

mod helmholtz;
mod melnikov;
mod well;
