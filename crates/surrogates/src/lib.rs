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
//! [`surrogate`] makes one, from a seed; [`multivariate_surrogate`] one of several channels,
//! kept together (the same reordering, the same random phases: the cross-correlations survive); [`surrogates`] makes `count` with seeds derived from one
//! (surrogate `i` is the same whatever else is made). The generator is ChaCha8 (`rand_chacha`),
//! so the numbers are the same on every machine.
//!
//! [`significance`] places a statistic of the original among the same statistic of its
//! surrogates: rank p-values (one- and two-sided, the `(k + 1) / (n + 1)` rule), the z-score and
//! quantiles, as a [`Significance`]. [`resample`] draws a bootstrap sample of a histogram (for
//! the confidence band of a statistic of a distribution). The crate knows no model and no
//! measure, and does no I/O.
#![deny(missing_docs)]

mod error;
mod fourier;
mod random;
mod resample;
mod shuffle;
mod significance;
mod twin;

pub use error::SurrogateError;
pub use fourier::spectrum;
pub use resample::resample;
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

/// A surrogate of a multivariate series: its channels, and what it cost.
#[derive(Debug, Clone, PartialEq)]
pub struct MultivariateSurrogate {
    /// The surrogate channels, in the order given, each as long as the original.
    pub channels: Vec<Vec<f64>>,
    /// Iterations made (IAAFT; 0 for the other kinds).
    pub iterations: usize,
    /// The relative distance of the Fourier amplitudes from the original's over all channels,
    /// `(Σ_m ‖|S_m| − |X_m|‖₂²)^½ / (Σ_m ‖|X_m|‖₂²)^½`.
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
    let mut m = multivariate_surrogate(&[x], kind, seed)?;
    Ok(Surrogate {
        values: m.channels.swap_remove(0),
        iterations: m.iterations,
        spectral_error: m.spectral_error,
    })
}

/// A surrogate of the multivariate series whose channels (equally long) are `channels`, drawn
/// from `seed`; one channel gives [`surrogate`]'s series, bit for bit.
///
/// The channels are kept together: the shuffles reorder the time indices of all channels alike
/// (each time's vector of values stays whole); phase randomisation and AAFT add the same random
/// phase to every channel's Fourier coefficient, and IAAFT rotates all channels' coefficients by
/// one angle per frequency, so that the cross-spectra (the linear cross-correlations) are kept
/// along with each channel's spectrum (Prichard & Theiler 1994; Schreiber & Schmitz 2000).
///
/// ```
/// use roadchaos_surrogates::{Kind, multivariate_surrogate};
/// let a: Vec<f64> = (0..64).map(|i| (0.3 * i as f64).sin()).collect();
/// let b: Vec<f64> = a.iter().map(|v| 2.0 * v + 1.0).collect();
/// let s = multivariate_surrogate(&[&a, &b], Kind::PhaseRandomised, 3).unwrap();
/// // a linear relation between the channels survives
/// for (p, q) in s.channels[0].iter().zip(&s.channels[1]) {
///     assert!((q - (2.0 * p + 1.0)).abs() < 1e-12);
/// }
/// ```
pub fn multivariate_surrogate(
    channels: &[&[f64]],
    kind: Kind,
    seed: u64,
) -> Result<MultivariateSurrogate, SurrogateError> {
    check(channels, kind)?;
    let mut rng = Stream::new(seed);
    let plain = |made: Vec<Vec<f64>>| MultivariateSurrogate {
        spectral_error: fourier::spectral_error(channels, &made),
        channels: made,
        iterations: 0,
    };
    Ok(match kind {
        Kind::Shuffle => plain(shuffle::shuffle(channels, &mut rng)),
        Kind::BlockShuffle { len } => plain(shuffle::block_shuffle(channels, len, &mut rng)),
        Kind::PhaseRandomised => plain(fourier::phase_randomised(channels, &mut rng)),
        Kind::Aaft => plain(fourier::aaft(channels, &mut rng)),
        Kind::Iaaft {
            tolerance,
            max_iterations,
        } => fourier::iaaft(channels, tolerance, max_iterations, &mut rng),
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

fn check(channels: &[&[f64]], kind: Kind) -> Result<(), SurrogateError> {
    let Some(first) = channels.first() else {
        return Err(SurrogateError::NoChannels);
    };
    let n = first.len();
    if let Some((channel, c)) = channels.iter().enumerate().find(|(_, c)| c.len() != n) {
        return Err(SurrogateError::ChannelLengths {
            channel,
            len: c.len(),
            first: n,
        });
    }
    if n < 2 {
        return Err(SurrogateError::TooShort { len: n });
    }
    for (channel, c) in channels.iter().enumerate() {
        if let Some((index, &value)) = c.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(SurrogateError::NonFinite {
                channel,
                index,
                value,
            });
        }
        let huge = c
            .iter()
            .enumerate()
            .find(|(_, v)| v.abs() > fourier::MAX_MAGNITUDE);
        if let Some((index, &value)) = huge {
            return Err(SurrogateError::TooLarge {
                channel,
                index,
                value,
            });
        }
    }
    match kind {
        Kind::BlockShuffle { len } if len == 0 || len > n => {
            Err(SurrogateError::BadBlock { len, n })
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
