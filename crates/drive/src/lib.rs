//! The quarter car of Borowiec & Litak driven over random roads of ISO 8608, in physical
//! units: the experiments of a vehicle engineer on the paper's car.
//!
//! - [`PhysicalScales`]: the paper's car has no physical size; `τ = Ω t` and lengths in units
//!   of `ℓ` give it one (the equations stay the paper's; [`PhysicalScales::PAPER_CAR`]: a 1 Hz
//!   body, `ℓ = 0.4 m`), and [`physical_params`](PhysicalScales::physical_params) is the
//!   physical car they make.
//! - [`drive`]: one drive ([`Drive`]: car, scales, speed, sampling, tolerances) over an
//!   [`IsoRoad`](roadchaos_model::IsoRoad), its sampled [`DriveResponse`] in SI units and its
//!   [`DriveSummary`]: ISO 2631-1 comfort (weighted RMS, VDV, crest factor), suspension travel,
//!   relative dynamic tyre load, the escape.
//! - [`road_escape`]: the escape statistics of many drives over roads of seeds `seed + i`;
//!   [`escape_map`] over road spectra and speeds ([`EscapeMapCell`]).
//!
//! Errors are values: [`DriveError`] names the offending value.
//!
//! # Example
//! ```
//! use roadchaos_drive::{Drive, Progress, drive};
//! use roadchaos_model::{IsoRoadSpec, RoadClass};
//! let road = IsoRoadSpec::class(RoadClass::C, 200.0, 1).generate().unwrap();
//! let r = drive(&road, &Drive::paper_car(20.0), &Progress::new()).unwrap();
//! let s = r.summary().unwrap();
//! // a class C road at 20 m/s: a quarter of a m/s² weighted, within the well
//! assert!(s.comfort.rms > 0.1 && s.comfort.rms < 0.6 && s.escape.is_none());
//! ```
#![deny(missing_docs)]

mod drive;
mod error;
mod escape_map;

pub use drive::{
    Drive, DriveResponse, DriveSummary, GRAVITY, MAX_SPEED, PhysicalScales, RoadEscape,
    WEIGHTING_BAND_LIMIT, drive, road_escape,
};
pub use error::DriveError;
pub use escape_map::{CANCEL_EVERY, EscapeMapCell, escape_map};
pub use roadchaos_escape::Progress;

/// The README's example, compiled and run as a doctest.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
