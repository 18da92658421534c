//! Distance kernels behind the engines: 64 recurrence tests at a time, packed into a `u64`
//! word. Coordinates are read as contiguous slices (structure of arrays), so the per-lane loops
//! vectorise; the norm is a type parameter, so the inner loop has no branch on it.
//!
//! - `norms`: [`NormKernel`] and its three norms, [`RecurrenceTest`], and
//!   [`with_norm_kernel!`], the one run-time-to-type dispatch on [`Norm`](crate::Norm).
//! - `balls`: bounding balls of 8-point windows, the exact screen of the hot loops.
//! - `loops`: the hot loops (column words, 64 × 64 squares), multiversioned.
//! - `v4`: the square kernel with explicit AVX-512 vectors and mask registers (x86-64 only),
//!   chosen at run time where the CPU has them.
//! - `source`: the [`Source`] trait (auto, cross and joint recurrence) and [`with_source`].
//! - `local`: a threshold per column (the fixed amount of nearest neighbours), the nearest
//!   neighbours of every point; `linked`: a matrix given by its recurrent pairs.

mod balls;
mod linked;
mod local;
mod loops;
mod norms;
mod source;
#[cfg(target_arch = "x86_64")]
mod v4;

pub(crate) use linked::Linked;
pub(crate) use local::{kth_neighbour_distances, nearest_neighbours, with_thresholds_per_column};
#[cfg(feature = "surrogates")]
pub(crate) use norms::RecurrenceTest;
#[cfg(feature = "surrogates")]
pub(crate) use norms::distance;
pub(crate) use norms::{Euclidean, Manhattan, Maximum, NormKernel, with_norm_kernel};
pub(crate) use source::{BLOCK_WORDS, JointSource, Source, with_layers, with_source};
