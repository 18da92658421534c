//! Why a surrogate could not be made.

/// A bad input or setting, named with its value.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SurrogateError {
    /// Fewer than two values: nothing to reorder.
    #[error("a series of {len} values: a surrogate needs at least 2")]
    TooShort {
        /// The series' length.
        len: usize,
    },
    /// A value that is NaN or infinite.
    #[error("value {index} of channel {channel} is {value}: surrogates need finite values")]
    NonFinite {
        /// Its channel (0 for a single series).
        channel: usize,
        /// Its position.
        index: usize,
        /// The value.
        value: f64,
    },
    /// A value so large that the squares of its Fourier coefficients could overflow.
    #[error(
        "value {index} of channel {channel} is {value}: surrogates take values up to 1e100 in magnitude (rescale the series)"
    )]
    TooLarge {
        /// Its channel.
        channel: usize,
        /// Its position.
        index: usize,
        /// The value.
        value: f64,
    },
    /// No channel at all.
    #[error("no channel: a multivariate surrogate needs at least one series")]
    NoChannels,
    /// Channels of different lengths.
    #[error("channel {channel} has {len} values, channel 0 has {first}: channels are equally long")]
    ChannelLengths {
        /// The channel that differs.
        channel: usize,
        /// Its length.
        len: usize,
        /// The first channel's length.
        first: usize,
    },
    /// A block length of 0 or longer than the series.
    #[error("block length {len}: need 1 <= len <= {n} (the series' length)")]
    BadBlock {
        /// The block length given.
        len: usize,
        /// The series' length.
        n: usize,
    },
    /// An IAAFT tolerance that is negative or not finite, or no iterations.
    #[error(
        "IAAFT tolerance {tolerance} and {max_iterations} iterations: need a finite tolerance >= 0 and at least 1 iteration"
    )]
    BadIteration {
        /// The tolerance given.
        tolerance: f64,
        /// The iteration limit given.
        max_iterations: usize,
    },
    /// A histogram to resample that counts nothing.
    #[error("an empty histogram: {size} items cannot be drawn from nothing")]
    EmptyHistogram {
        /// The items asked for.
        size: u64,
    },
    /// A histogram whose total count overflows.
    #[error(
        "a histogram whose counts sum beyond 2^64 (or the address space): it cannot be resampled"
    )]
    HistogramTooLarge,
    /// A significance test with no surrogate values.
    #[error("no surrogate values: a significance test needs at least 1 surrogate")]
    NoSurrogates,
    /// A statistic that is NaN or infinite.
    #[error("{}: a significance test needs finite statistics", match surrogate {
        Some(i) => format!("the statistic of surrogate {i} is {value}"),
        None => format!("the observed statistic is {value}"),
    })]
    NonFiniteStatistic {
        /// Which surrogate's (`None`: the original's).
        surrogate: Option<usize>,
        /// The value.
        value: f64,
    },
}
