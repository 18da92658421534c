//! Bifurcations of periodic orbits: where a forced or autonomous oscillator's orbits fold,
//! double their period or lose stability, as branches in a parameter — the tools of AUTO-07p,
//! MatCont and BifurcationKit.jl, for any ODE family with a Jacobian and for maps.
//!
//! - [`Family`] (with [`Forced`], [`forced_family`] and [`Autonomous`]) and [`MapFamily`]: what
//!   is varied.
//! - [`ZeroProblem`]: what continuation solves. [`PeriodicOrbits`]: periodic orbits by multiple
//!   shooting with `M` segments (forced: period fixed by the forcing; autonomous: period an
//!   unknown with a phase condition), their monodromy matrices and Floquet multipliers.
//!   [`PeriodicPoints`]: points of period `k` of a map.
//! - [`correct`] (Newton at fixed parameter; [`correct_point`] with its stability, and
//!   [`Point::attracts`]: has a simulation settled on it), [`continuation`] (pseudo-arclength, adaptive
//!   steps, [`Settings`]) and [`continuation_from`]: [`Branch`]es of [`Point`]s, with
//!   [`Special`] points ([`Kind`]: fold, period doubling, Neimark-Sacker, branch point)
//!   detected and located by bisection; [`switch_at_period_doubling`] onto the doubled branch,
//!   [`switch_at_branch_point`] onto the crossing one.
//! - [`Curve`] and [`curve_continuation`] ([`curve_through`]: both ways from a seed): curves
//!   of folds, period doublings and Neimark-Sacker points in two parameters, continued as one
//!   more zero problem whose last equation is a test function of the [`Stability`] matrix.
//! - [`stroboscopic`]: brute-force bifurcation diagrams, up and down the parameter (a
//!   [`Progress`] counts the values and stops the run on request)
//!   ([`Diagram`]); [`follow`] one way, and [`attractor_lost`]: where the attractor followed up
//!   the parameter is lost, by bisection.
//!
//! The linear algebra (dense or sparse LU of the bordered systems, [`LinearSolver`];
//! eigenvalues, SVD) is `faer`'s; the
//! orbits are integrated by `roadchaos-ode` (DOP853 with the variational equations,
//! [`roadchaos_ode::Variational`]). The crate does no I/O and knows no particular model.
//! Errors are values: [`BifurcationError`].
//!
//! # Example
//! ```
//! use roadchaos_bifurcation::{Kind, MapFamily, PeriodicPoints, Settings, continuation, switch_at_period_doubling};
//! // the logistic map: its fixed point doubles its period at r = 3, the 2-cycle at r = 1 + √6
//! struct Logistic;
//! impl MapFamily<1> for Logistic {
//!     fn map(&self, y: &[f64; 1], r: f64) -> [f64; 1] { [r * y[0] * (1.0 - y[0])] }
//!     fn jacobian(&self, y: &[f64; 1], r: f64) -> [[f64; 1]; 1] { [[r * (1.0 - 2.0 * y[0])]] }
//! }
//! let fixed = PeriodicPoints::new(&Logistic, 1).unwrap();
//! let settings = Settings { lambda_max: 3.5, ..Settings::default() };
//! let branch = continuation(&fixed, &[0.6], 2.5, 1.0, &settings).unwrap();
//! let pd = &branch.special[0];
//! assert_eq!(pd.kind, Kind::PeriodDoubling);
//! assert!((pd.point.lambda - 3.0).abs() < 1e-8);
//! let (_, doubled) = switch_at_period_doubling(&fixed, pd, 1e-3, &settings).unwrap();
//! let pd2 = doubled.special.iter().find(|s| s.kind == Kind::PeriodDoubling).unwrap();
//! assert!((pd2.point.lambda - (1.0 + 6f64.sqrt())).abs() < 1e-8);
//! ```
#![deny(missing_docs)]

mod branch;
mod continuation;
mod curves;
mod detect;
mod diagram;
mod error;
mod family;
mod linear;
mod newton;
mod periodic_points;
mod problem;
mod settings;
mod shooting;
mod switch;

pub use branch::{Branch, Kind, Point, Special};
pub use continuation::{Observer, continuation, continuation_from, continuation_observed};
pub use curves::{Curve, CurveStretch, curve_continuation, curve_through};
pub use diagram::{
    Diagram, DiagramSettings, Loss, MAX_STEPS_PER_PERIOD, MAX_VALUE_STEPS, Sweep, attractor_lost,
    diagram_memory, follow, stroboscopic,
};
pub use error::BifurcationError;
pub use family::{Autonomous, Family, Forced, ForcingParameter, MapFamily, forced_family};
pub use linear::{LinearSolver, SPARSE_FROM};
pub use newton::{correct, correct_point};
pub use periodic_points::PeriodicPoints;
pub use problem::{Doubling, Stability, ZeroProblem};
pub use roadchaos_parallel::Progress;
pub use settings::Settings;
pub use shooting::PeriodicOrbits;
pub use switch::{switch_at_branch_point, switch_at_period_doubling};

/// The complex numbers of multipliers (`faer`'s).
pub use faer::c64;

/// The README's example, compiled and run as a doctest.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
