//! The two-degree-of-freedom quarter-car model of Borowiec & Litak, *Transition to chaos and
//! escape phenomenon in two degrees of freedom oscillator with a kinematic excitation*.
//!
//! A sprung mass `m1` (the body) rides on a suspension with damping `c1` and a softening cubic
//! spring `α1 y + β1 y³` (β1 < 0) over an unsprung mass `m2` (the wheel), which is excited by the
//! road profile `x0(t)` through the tyre (`c2`, `α2`).
//!
//! - [`PhysicalParams`] and [`PhysicalQuarterCar`]: the physical form, Eqs 1-2, state
//!   `[x1, ẋ1, x2, ẋ2]`.
//! - [`DimensionlessParams`] (`C1, C2, A1, A2, A3, M`) and [`QuarterCar`]: the simulation
//!   equations 7-8 with ε = 1, state `[y, v, x2, ẋ2]`, in two [`Variant`]s — `AsPrinted` (the
//!   paper's Eq. 8) and `Derived` (what Eqs 1-2 actually give; the printed Eq. 8 misses a factor
//!   M on the tyre damping).
//! - [`RoadProfile`] with the paper's [`Harmonic`] corrugation `x0 = a cos ωt`, and random
//!   roads of ISO 8608 ([`IsoRoadSpec`], [`RoadClass`] A–H): [`IsoRoad`], seeded, smooth,
//!   driven over at a speed, in physical or dimensionless time; the linearised car's
//!   [`frequency_response`] from the road to body acceleration, suspension travel and tyre
//!   load, and its [`linear_rms`] on a road of a given PSD.
//! - [`potential`], [`saddle`], [`barrier_energy`] and the terminal [`escape_event`] for the
//!   solvers of `roadchaos-ode`.
//! - [`UnsprungResponse`]: the wheel's steady state with the suspension frozen (Eq. 9).
//! - [`QuarterCarOscillator`]: the quarter car as an `Oscillator` of `roadchaos-escape`, so
//!   that its simulations, sweeps and basins run through the generic experiments; the escape
//!   rule ([`EscapeRule`]) exists once, here.
//! - [`HelmholtzThompson`]: a second escape oscillator, `ẍ + β ẋ + x − x² = F sin ωt`.
//! - [`presets`]: the paper's parameters and its points '1' and '2'.
//!
//! # Example
//! ```
//! use roadchaos_model::{QuarterCar, Variant, escape_event, presets, sprung_mass};
//! use roadchaos_ode::{Dopri5, Integrator, Options, Output, Termination};
//! let car = QuarterCar::new(presets::PAPER, presets::POINT_1, Variant::Derived).unwrap();
//! let escape = [escape_event(presets::PAPER.a3, 2.0).unwrap()];
//! let mut peak: f64 = 0.0;
//! let sol = Integrator::new(Dopri5::new(), Options::default().rtol(1e-9).atol(1e-12))
//!     .solve_with_events(&car, 0.0, [0.0; 4], 200.0, Output::Grid { dt: presets::SAMPLING_DT },
//!         &escape, &mut |_t, s: &[f64; 4]| peak = peak.max(sprung_mass(s).0.abs()))
//!     .unwrap();
//! assert_eq!(sol.termination, Termination::Completed); // point '1' stays in the well
//! assert!(peak > 0.0 && peak < 1.0);
//! ```
#![deny(missing_docs)]

mod dimensionless;
mod error;
mod frequency_response;
mod helmholtz;
mod iso_road;
mod oscillator;
mod params;
mod physical;
mod potential;
mod road;
mod unsprung;

pub use dimensionless::{
    QuarterCar, QuarterCarBatch, QuarterCarTangentBatch, Variant, sprung_mass,
    state_to_dimensionless, state_to_physical,
};
pub use error::ModelError;
pub use frequency_response::{FrequencyResponse, LinearRms, frequency_response, linear_rms};
pub use helmholtz::{
    HT_BARRIER, HT_ESCAPE_BOUND, HT_SADDLE, HelmholtzBatch, HelmholtzSingle, HelmholtzTangentBatch,
    HelmholtzThompson,
};
pub use iso_road::{
    ISO_BAND, IsoRoad, IsoRoadSpec, MAX_POINTS, MAX_REFERENCE_PSD, MAX_WAVINESS,
    POINTS_PER_WAVELENGTH, REFERENCE_WAVENUMBER, RoadClass, RoadMethod,
};
pub use oscillator::QuarterCarOscillator;
pub use params::{DimensionlessParams, PhysicalParams, presets};
pub use physical::PhysicalQuarterCar;
pub use potential::{ESCAPE_FACTOR, EscapeRule, barrier_energy, escape_event, potential, saddle};
pub use road::{Harmonic, RoadProfile};
pub use unsprung::UnsprungResponse;

/// The README's example, compiled and run as a doctest.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
