//! Ride comfort of vibration signals, and their spectra; knows no vehicle.
//!
//! - [`Weighting::wk`]: ISO 2631-1's `W_k` (vertical whole-body vibration) as analogue
//!   second-order [`Section`]s, its [`magnitude`](Weighting::magnitude), and its digital filter
//!   by the pre-warped bilinear transform ([`DigitalWeighting`], [`Weighting::discretise`]).
//! - [`comfort`]: the weighted RMS, the vibration dose value and the crest factor ([`Comfort`]).
//! - [`welch`]: Welch's one-sided power spectral density ([`Psd`]), for any sampling interval
//!   (time or distance), with its equivalent degrees of freedom.
//! - [`periodic_synthesis`]: a real periodic signal and its first two derivatives from Fourier
//!   coefficients on a grid (random signals of a given PSD: the road profiles of
//!   `roadchaos-model`).
//!
//! Errors are values: [`RideError`] names the offending value.
//!
//! # Example
//! ```
//! use roadchaos_ride::{Weighting, comfort};
//! // 1 m/s² at 5 Hz, where W_k passes about 1.04 of it
//! let fs = 500.0;
//! let a: Vec<f64> = (0..20_000).map(|i| (std::f64::consts::TAU * 5.0 * i as f64 / fs).sin()).collect();
//! let wk = Weighting::wk().discretise(fs).unwrap();
//! let aw = wk.filter(&a).unwrap();
//! let c = comfort(&aw[5000..], 1.0 / fs).unwrap(); // after the filter's transient
//! assert!((c.rms / (1.0 / 2f64.sqrt()) - Weighting::wk().magnitude(5.0)).abs() < 2e-3);
//! ```
#![deny(missing_docs)]

mod error;
mod metrics;
mod psd;
mod synthesis;
mod weighting;

pub use error::RideError;
pub use metrics::{Comfort, comfort};
pub use psd::{Psd, welch};
pub use synthesis::periodic_synthesis;
pub use weighting::{DigitalWeighting, Section, Weighting};

/// The README's example, compiled and run as a doctest.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
