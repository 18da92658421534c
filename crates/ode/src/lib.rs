//! Explicit Runge-Kutta solvers for `y' = f(t, y)` with a small fixed-size state.
//!
//! - Methods: [`Rk4`] (fixed step), [`Dopri5`] (Dormand-Prince 5(4), FSAL, PI control, 4th-order
//!   dense output) and [`Dop853`] (order 8, 5/3 error estimator, 7th-order dense output), with the
//!   coefficients of Hairer's `dopri5.f` and `dop853.f`.
//! - Driver: [`Integrator`] runs a [`Method`] on a [`System`] under [`Options`] (per-component
//!   tolerances, fixed or adaptive steps, step limit) and streams [`Output`] — every step, or a
//!   fixed grid or given times (scipy's `t_eval`) through the dense output — to an [`Observer`],
//!   so a run of 10^6 samples needs no memory beyond what the observer keeps ([`Trajectory`]
//!   keeps everything, [`Discard`] nothing).
//! - [`Event`]s `g(t, y) = 0` are located on the dense output; a terminal event stops the run
//!   at the event time (escape from a potential well, say).
//! - Failure is a value: [`OdeError`]. [`Stats`] count the work; a [`Solution`] carries what
//!   scipy's `solve_ivp` returns besides the states (status, message, `nfev`, `njev`,
//!   `t_events`, `y_events`).
//! - [`rk4_batch`]: fixed-step RK4 for `L` independent trajectories at once ([`BatchSystem`],
//!   structure of arrays), with early exit of escaped lanes — for sweeps.
//! - [`Variational`]: a system with its fundamental matrix, for monodromy matrices and
//!   Lyapunov spectra.
//! - [`problems`]: reference problems with exact solutions.
//!
//! The crate knows nothing of any particular model. States are `[f64; N]`: see [`System`].
//!
//! # Example
//! ```
//! use roadchaos_ode::{Direction, Discard, Dop853, Event, Integrator, Options, Output, Termination};
//! // A ball falling from 10 m; stop when it hits the ground (height falls through 0).
//! let fall = |_t: f64, y: &[f64; 2], dy: &mut [f64; 2]| {
//!     dy[0] = y[1];
//!     dy[1] = -9.81;
//! };
//! let ground = [Event::terminal(|_t: f64, y: &[f64; 2]| y[0], Direction::Falling)];
//! let mut integrator = Integrator::new(Dop853::new(), Options::default().rtol(1e-10));
//! let sol = integrator
//!     .solve_with_events(&fall, 0.0, [10.0, 0.0], 5.0, Output::None, &ground, &mut Discard)
//!     .unwrap();
//! assert_eq!(sol.termination, Termination::Event { index: 0 });
//! assert!((sol.t - (2.0 * 10.0 / 9.81f64).sqrt()).abs() < 1e-10);
//! assert!(sol.y[0].abs() < 1e-9);
//! ```
#![deny(missing_docs)]

mod batch;
mod dop853;
mod dopri5;
mod driver;
mod error;
mod event;
mod method;
mod observer;
mod options;
pub mod problems;
mod rk4;
mod system;
mod variational;

pub use batch::{BatchOutcome, BatchSystem, Lanes, rk4_batch};
pub use dop853::Dop853;
pub use dopri5::Dopri5;
pub use driver::{Integrator, Solution, Stats, Termination};
pub use error::OdeError;
pub use event::{Direction, Event, EventHit};
pub use method::{Controller, Method};
pub use observer::{Discard, Observer, Trajectory};
pub use options::{Options, Output, StepControl};
pub use rk4::Rk4;
pub use system::{Jacobian, System};
pub use variational::Variational;

#[cfg(test)]
mod tests;

/// The README's example, compiled and run as a doctest.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
