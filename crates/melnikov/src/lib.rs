//! Melnikov analysis of the Borowiec-Litak quarter car (Sec. 2 of the paper, Eqs 9-18).
//!
//! - [`Heteroclinic`]: the heteroclinic orbits of softening-Duffing potentials in closed form
//!   (the quarter car's relative motion is `α = 1`, `β = −A3`), with their Melnikov integrals.
//! - [`UnsprungResponse`]: the steady-state wheel amplitude `A(ω)` and phase with the suspension
//!   frozen (Eq. 9), for both model variants.
//! - [`QuarterCarMelnikov`]: `M(t0)` in closed form and by quadrature; [`melnikov_integral`] and
//!   [`critical_forcing`] for any orbit given as a closure (Gauss-Kronrod on the real line, see
//!   [`quadrature`]).
//! - Critical curves: [`eq18_as_printed`] (the paper's Eq. 18, as plotted in Fig. 4) and
//!   [`corrected`] (the derivation with the correct orbit), and their [`extrema`].
//! - [`helmholtz_critical_forcing`]: the Melnikov curve of the Helmholtz-Thompson oscillator
//!   (closed form and by quadrature), the second escape oscillator of `roadchaos-escape`.
//! - [`WellOrbit`]: the separatrix of any one-degree-of-freedom [`Potential`] (homoclinic or
//!   heteroclinic, found and integrated numerically) and its critical forcing.
//! - [`ReducedOscillator`]: the forced one-degree-of-freedom equation the analysis treats, its
//!   hyperbolic periodic orbits ([`SaddleOrbit`], by Newton on the period map), their stable and
//!   unstable manifolds, and the measured [`Splitting`] against the Melnikov prediction.
//!
//! # Example
//! ```
//! use roadchaos_melnikov::{corrected, eq18_as_printed};
//! use roadchaos_model::{Variant, presets::PAPER};
//! let printed = eq18_as_printed(&PAPER, 1.5).unwrap();
//! let ours = corrected(&PAPER, Variant::AsPrinted, 1.5).unwrap();
//! // the printed curve lies between the paper's points a = 0.08 and 0.12115 ...
//! assert!(0.08 < printed && printed < 0.12115);
//! // ... the corrected one is about a thousandth of it (1.0e-4): both points lie far above
//! assert!(ours > 0.5e-3 * printed && ours < 1.1e-3 * printed);
//! ```
#![deny(missing_docs)]

mod criterion;
mod error;
mod helmholtz;
mod manifolds;
mod orbit;
pub mod quadrature;
mod well;

pub use criterion::{
    Extremum, QuarterCarMelnikov, corrected, corrected_by_quadrature, critical_forcing,
    eq18_as_printed, extrema, melnikov_integral,
};
pub use error::MelnikovError;
pub use helmholtz::{
    helmholtz_critical_forcing, helmholtz_critical_forcing_by_quadrature, helmholtz_orbit,
};
pub use manifolds::{ReducedOscillator, SaddleOrbit, Splitting};
pub use orbit::Heteroclinic;
/// Re-exported from `roadchaos-model`, where it moved (the basin experiments need it too).
pub use roadchaos_model::UnsprungResponse;
pub use well::{MelnikovIntegrals, Potential, Separatrix, WellOrbit};

/// The README's example, compiled and run as a doctest.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
