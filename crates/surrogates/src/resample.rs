//! Bootstrap resampling of a histogram (Efron 1979): items drawn with replacement from the
//! population a histogram counts, for the confidence band of a statistic of a distribution (the
//! line lengths of windowed RQA: Marwan et al. 2013).

use crate::SurrogateError;
use crate::random::Stream;

/// A bootstrap sample of the population that `counts` describes (`counts[k]` items of value
/// `k`): `size` items drawn with replacement, as a histogram of the same length (a multinomial
/// draw with probabilities `counts[k] / Σ counts`). The same seed gives the same sample.
///
/// ```
/// use roadchaos_surrogates::resample;
/// let population = [0, 3, 0, 1]; // three items of value 1, one of value 3
/// let sample = resample(&population, 1000, 7).unwrap();
/// assert_eq!(sample.iter().sum::<u64>(), 1000);
/// assert_eq!((sample[0], sample[2]), (0, 0)); // only values that occur
/// assert!(sample[1] > 650 && sample[1] < 850); // about 3/4 of them
/// ```
pub fn resample(counts: &[u64], size: u64, seed: u64) -> Result<Vec<u64>, SurrogateError> {
    let mut cumulative = Vec::with_capacity(counts.len());
    let mut total = 0u64;
    for &c in counts {
        total = total
            .checked_add(c)
            .filter(|&t| usize::try_from(t).is_ok())
            .ok_or(SurrogateError::HistogramTooLarge)?;
        cumulative.push(total);
    }
    let mut sample = vec![0u64; counts.len()];
    if size == 0 {
        return Ok(sample);
    }
    if total == 0 {
        return Err(SurrogateError::EmptyHistogram { size });
    }
    let mut stream = Stream::new(seed);
    for _ in 0..size {
        // item r of the population lies in the first bin whose cumulative count exceeds r
        let r = stream.below(total as usize) as u64;
        sample[cumulative.partition_point(|&c| c <= r)] += 1;
    }
    Ok(sample)
}
