//! Escape experiments for any periodically forced oscillator with a potential well: the
//! experiments of the Borowiec-Litak paper and beyond, as library calls that return values.
//!
//! A periodically forced oscillator tells the experiments what they need through the [`Oscillator`] trait: its
//! batched state and tangent equations ([`LANES`] lanes of one forcing frequency), one
//! trajectory for adaptive solvers, its escape rule and its well. The quarter car of
//! `roadchaos-model` implements it, and so does any user's oscillator (ship roll, the
//! Helmholtz-Thompson oscillator, a MEMS resonator): `problems::ForcedLinear` is a complete
//! implementation in a hundred lines.
//!
//! - [`simulate`]: one trajectory from an initial state, sampled on a grid ([`Sampling`]),
//!   any [`Solver`], stopped by the escape event ([`Simulation`]); [`simulate_cancellable`]
//!   also by a [`Progress`]'s cancel.
//! - [`classify_row`] (full length), [`classify_row_settling`] (early stopping and lane refill,
//!   [`Settling`]) and [`sweep`] (a whole plane, [`SweepPoint`]s): escape time, largest
//!   Lyapunov exponent, 0-1 test and [`Class`] of the orbit from rest ([`Outcome`]);
//!   [`classify`] is the adaptive point-by-point reference.
//! - [`escape_times`] and [`basin`]: escape times of many initial states, the safe basin on a
//!   grid and its integrity ([`Basin`]); a fixed step beyond RK4's stability limit at rest is
//!   refused.
//! - [`attractor_basin`]: the basins of every attractor at one forcing, found on the
//!   stroboscopic map ([`Mapping`]): each cell's [`Label`] (an [`Attractor`] or escape), how
//!   long it took to settle and where the rest state goes ([`AttractorBasin`]); the same in
//!   tiles of rows, [`attractor_rows`] ([`BasinRow`]s) merged by [`assemble_basin`]; from
//!   random initial states, [`sampled_basin`] ([`RandomStates`], [`SampledBasin`]);
//!   [`final_state_sensitive`]: the cells whose label changes at finer steps (decided by
//!   rounding near a fractal boundary); [`minimal_fatal_shock`]: the smallest kick
//!   that takes a state on one of them into another basin or out of the well ([`FatalShock`]);
//!   [`fractions_along`]: every basin's share along a path of forcings, attractors tracked by
//!   the distance of their strobe sets, with births and deaths ([`FractionsAlong`]).
//! - [`ensemble_escape`]: escape under random excitation — an ensemble of systems (one
//!   realisation of the excitation each) from one state to a horizon ([`EnsembleEscape`]: the
//!   probability of escape with its Wilson interval, [`Proportion`], and the mean time to
//!   escape, [`MeanTime`]).
//! - [`Progress`]: the last argument of [`sweep`], [`escape_times`] and [`basin`], counting
//!   finished points for a progress bar and stopping a run on request
//!   ([`ExperimentError::Cancelled`]).
//! - [`Axis`]: grid axes, linear or logarithmic.
//! - [`problems`]: a reference oscillator with closed-form answers.
//!
//! The crate does no I/O and knows no particular model. Errors are values:
//! [`ExperimentError`].
//!
//! # Example
//! ```
//! use roadchaos_escape::{Class, Progress, RunLength, Settling, sweep};
//! use roadchaos_escape::problems::ForcedLinear;
//! // x'' + 0.2 x' + x = a cos ωt, "escaping" when |x| > 1: the response amplitude at ω = 1
//! // is a / 0.2, so a = 0.1 stays (0.5) and a = 0.5 escapes (2.5)
//! let osc = ForcedLinear { damping: 0.2, bound: 1.0 };
//! let length = RunLength::Settling(Settling::default());
//! let points = sweep(&osc, &[1.0], &[0.1, 0.5], 300.0, length, &Progress::new()).unwrap();
//! assert_eq!(points[0].outcome.class(), Class::Periodic);
//! assert!((points[0].outcome.lyapunov().unwrap() + 0.1).abs() < 1e-6); // −c/2
//! assert_eq!(points[1].outcome.class(), Class::Escaped);
//! ```
#![deny(missing_docs)]

mod along;
mod attractor_lyapunov;
mod attractor_types;
mod attractors;
mod basin;
mod classify;
mod ensemble;
mod error;
mod grid;
mod grouping;
mod oscillator;
mod outcome;
pub mod problems;
mod sampled;
mod sensitivity;
mod settle;
mod shock;
mod simulate;
mod stability;
mod strobe_sets;
mod sweep;

pub use along::{FractionsAlong, Track, TrackState, fractions_along};
pub use attractor_lyapunov::EXPONENT_PERIODS;
pub use attractor_types::{Attractor, AttractorBasin, AttractorKind, Label, Mapping};
pub use attractors::{assemble_basin, attractor_basin, attractor_rows};
pub use basin::{Basin, basin, basin_memory, escape_times};
pub use classify::{MAX_STEP, MIN_PERIODS, classify, classify_row, periods_for, rk4_step};
pub use ensemble::{EnsembleEscape, MeanTime, Proportion, ensemble_escape, ensemble_escape_from};
pub use error::{ExperimentError, MAX_RUN_STEPS};
pub use grid::{Axis, MAX_AXIS_POINTS, Spacing};
pub use grouping::{BasinRow, RowAttractor};
pub use oscillator::{LANES, Oscillator};
pub use outcome::{CHAOTIC_K, CHAOTIC_LYAPUNOV, Class, Outcome, PERIODIC_LYAPUNOV};
pub use roadchaos_parallel::Progress;
pub use sampled::{MAX_SAMPLES, RandomStates, SampledBasin, sampled_basin};
pub use sensitivity::{MAX_CHECK_RUNS, final_state_sensitive, step_sensitive};
pub use settle::{Settling, classify_row_settling};
pub use shock::{FatalShock, ShockSearch, minimal_fatal_shock};
pub use simulate::{
    MAX_TOLERANCE, MIN_RTOL, Sampling, Simulation, Solver, simulate, simulate_cancellable,
};
pub use stability::check_rk4_step;
pub use sweep::{
    RunLength, SETTLING_SEGMENT, SweepPoint, escape_threshold, escape_threshold_from_rest, sweep,
    sweep_memory,
};

/// The README's example, compiled and run as a doctest.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
