//! Surrogate time series: copies of a series that keep some of its properties and destroy the
//! rest, for testing whether a nonlinear measure detects more than those properties.
//!
//! - [`Kind::Shuffle`]: a random permutation — the values (their distribution), nothing of the
//!   order.
//! - [`Kind::BlockShuffle`]: blocks of consecutive values in random order — the structure within
//!   blocks.
//! - [`Kind::PhaseRandomised`]: random Fourier phases — the power spectrum exactly (so the
//!   linear autocorrelation), the values of a Gaussian linear process.
//! - [`Kind::Aaft`]: amplitude-adjusted Fourier transform (Theiler et al. 1992) — the values
//!   exactly, the spectrum approximately.
//! - [`Kind::Iaaft`]: iterated AAFT (Schreiber & Schmitz 1996, 2000) — the values exactly, the
//!   spectrum to a tolerance, iterated until the ordering no longer changes; [`Surrogate`]
//!   reports the iterations and the remaining spectral error.
//!
//! - [`Twins`]: twin surrogates (Thiel et al. 2006) of a trajectory in any dimension, from its
//!   recurrence — new walks through the trajectory's own points that keep its attractor.
//!
//! [`surrogate`] makes one, from a seed; [`surrogates`] makes `count` with seeds derived from one
//! (surrogate `i` is the same whatever else is made). The generator is ChaCha8 (`rand_chacha`),
//! so the numbers are the same on every machine.
//!
//! [`significance`] places a statistic of the original among the same statistic of its
//! surrogates: rank p-values (one- and two-sided, the `(k + 1) / (n + 1)` rule), the z-score and
//! quantiles, as a [`Significance`]. The crate knows no model and no measure, and does no I/O.
#![deny(missing_docs)]

mod error;
mod fourier;
mod random;
mod shuffle;
mod significance;
mod twin;

pub use error::SurrogateError;
pub use fourier::spectrum;
pub use significance::{QUANTILE_LEVELS, Significance, significance};
pub use twin::Twins;

use random::Stream;

/// Which surrogate to make.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Kind {
    /// A random permutation of the values.
    Shuffle,
    /// The series cut into blocks of `len` values (the last one shorter), in random order.
    BlockShuffle {
        /// Values per block (≥ 1).
        len: usize,
    },
    /// The Fourier amplitudes kept, the phases drawn uniformly (Hermitian symmetry kept, the mean
    /// and, for an even length, the Nyquist term unchanged).
    PhaseRandomised,
    /// Amplitude-adjusted Fourier transform: Gaussian values in the ranks of the series,
    /// phase-randomised, and the series' values put back in the ranks of the result.
    Aaft,
    /// Iterated AAFT: from a shuffle, alternately impose the series' Fourier amplitudes and its
    /// values (by rank), until the ranks stop changing, the spectral error changes by less than
    /// `tolerance` (relative), or after `max_iterations`.
    Iaaft {
        /// Relative change of the spectral error below which the iteration stops.
        tolerance: f64,
        /// The most iterations.
        max_iterations: usize,
    },
}

/// One surrogate and what it cost.
#[derive(Debug, Clone, PartialEq)]
pub struct Surrogate {
    /// The surrogate series, as long as the original.
    pub values: Vec<f64>,
    /// Iterations made (IAAFT; 0 for the other kinds).
    pub iterations: usize,
    /// The relative distance of its Fourier amplitudes from the original's,
    /// `‖|S| − |X|‖₂ / ‖|X|‖₂` (0 up to rounding for phase randomisation).
    pub spectral_error: f64,
}

/// A surrogate of `x` of the given kind, drawn from `seed`.
///
/// ```
/// use roadchaos_surrogates::{Kind, surrogate};
/// let x = [3.0, 1.0, 4.0, 1.0, 5.0, 9.0, 2.0, 6.0];
/// let s = surrogate(&x, Kind::Shuffle, 42).unwrap();
/// assert_eq!(s.values, surrogate(&x, Kind::Shuffle, 42).unwrap().values);
/// let mut sorted = s.values.clone();
/// sorted.sort_by(f64::total_cmp);
/// assert_eq!(sorted, [1.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 9.0]);
/// ```
pub fn surrogate(x: &[f64], kind: Kind, seed: u64) -> Result<Surrogate, SurrogateError> {
    check(x, kind)?;
    let mut rng = Stream::new(seed);
    let plain = |values: Vec<f64>| Surrogate {
        spectral_error: fourier::spectral_error(x, &values),
        values,
        iterations: 0,
    };
    Ok(match kind {
        Kind::Shuffle => plain(shuffle::shuffle(x, &mut rng)),
        Kind::BlockShuffle { len } => plain(shuffle::block_shuffle(x, len, &mut rng)),
        Kind::PhaseRandomised => plain(fourier::phase_randomised(x, &mut rng)),
        Kind::Aaft => plain(fourier::aaft(x, &mut rng)),
        Kind::Iaaft {
            tolerance,
            max_iterations,
        } => fourier::iaaft(x, tolerance, max_iterations, &mut rng),
    })
}

/// `count` surrogates of `x`, surrogate `i` drawn from [`seed_of`]`(seed, i)`: the same list
/// whatever `count` (its first entries) and wherever it is made.
pub fn surrogates(
    x: &[f64],
    kind: Kind,
    count: usize,
    seed: u64,
) -> Result<Vec<Surrogate>, SurrogateError> {
    (0..count)
        .map(|i| surrogate(x, kind, seed_of(seed, i)))
        .collect()
}

/// The seed of surrogate `i` of a set drawn from `seed` (SplitMix64 of the pair): what
/// [`surrogates`] and [`Twins::surrogates`] use, for making surrogate `i` alone (in parallel, or
/// again).
pub fn seed_of(seed: u64, i: usize) -> u64 {
    random::derive(seed, i as u64)
}

fn check(x: &[f64], kind: Kind) -> Result<(), SurrogateError> {
    if x.len() < 2 {
        return Err(SurrogateError::TooShort { len: x.len() });
    }
    if let Some((index, &value)) = x.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(SurrogateError::NonFinite { index, value });
    }
    match kind {
        Kind::BlockShuffle { len } if len == 0 || len > x.len() => {
            Err(SurrogateError::BadBlock { len, n: x.len() })
        }
        Kind::Iaaft {
            tolerance,
            max_iterations,
        } if !(tolerance.is_finite() && tolerance >= 0.0) || max_iterations == 0 => {
            Err(SurrogateError::BadIteration {
                tolerance,
                max_iterations,
            })
        }
        _ => Ok(()),
    }
}

/// The README's example, compiled and run as a doctest.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
