//! Basins with every attractor by random sampling: initial (well coordinate, rate) drawn
//! uniformly from a rectangle by a seeded ChaCha8 stream, each mapped and grouped as a grid's
//! cells are, so that each basin's fraction is a binomial estimate whose standard error
//! `√(f (1 − f) / n)` is exact (Attractors.jl's `basins_fractions` with a sampler).

use rand_chacha::ChaCha8Rng;
use rand_core::{Rng, SeedableRng};
use roadchaos_parallel::Progress;

use crate::attractor_types::{Attractor, Label, Mapping, label_codes};
use crate::attractors::{assembled, follow_all, map_step};
use crate::grouping::group_row;
use crate::{ExperimentError, Oscillator};

/// The most random initial states one call maps.
pub const MAX_SAMPLES: usize = 100_000_000;

/// Where the random initial states are drawn: `samples` states uniform in `q × p` (well
/// coordinate, rate), the stream seeded by `seed`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RandomStates {
    /// The well coordinate's range `(from, to)`.
    pub q: (f64, f64),
    /// The rate's range `(from, to)`.
    pub p: (f64, f64),
    /// How many states.
    pub samples: usize,
    /// The seed of the ChaCha8 stream (state `i` takes the stream's `2i`-th and `2i + 1`-th
    /// draws of 53 bits: the same states on every platform and thread count).
    pub seed: u64,
}

impl RandomStates {
    /// Checks the ranges (finite, `from <= to`) and the count (1 to [`MAX_SAMPLES`]) without
    /// drawing.
    pub fn check(&self) -> Result<(), ExperimentError> {
        for (name, (from, to)) in [("q range", self.q), ("p range", self.p)] {
            if !(from.is_finite() && to.is_finite() && from <= to) {
                return Err(ExperimentError::DoesNotFit {
                    name,
                    value: from,
                    why: "a finite range from <= to",
                });
            }
        }
        if self.samples == 0 || self.samples > MAX_SAMPLES {
            return Err(ExperimentError::DoesNotFit {
                name: "samples",
                value: self.samples as f64,
                why: "1 to 100000000 random states",
            });
        }
        Ok(())
    }

    /// The states `(q, p)` in draw order, once [checked](Self::check).
    pub fn draw(&self) -> Result<Vec<(f64, f64)>, ExperimentError> {
        self.check()?;
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        let mut uniform = move || (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
        let at = |(from, to): (f64, f64), u: f64| from + (to - from) * u;
        Ok((0..self.samples)
            .map(|_| (at(self.q, uniform()), at(self.p, uniform())))
            .collect())
    }
}

/// The basins of every attractor from random initial states: each state's label in draw
/// order, the attractors (largest basin first) and where the rest state goes.
#[derive(Debug, Clone, PartialEq)]
pub struct SampledBasin<const N: usize> {
    /// The forcing frequency ω.
    pub omega: f64,
    /// The forcing amplitude a.
    pub a: f64,
    /// How the map was followed.
    pub mapping: Mapping,
    /// The initial well coordinate and rate of each state, in draw order.
    pub states: Vec<(f64, f64)>,
    /// Each state's label.
    pub labels: Vec<Label>,
    /// The forcing periods each state took to settle.
    pub settled_after: Vec<u32>,
    /// Where the model's rest state goes.
    pub from_rest: Label,
    /// The forcing periods the rest state took to settle.
    pub from_rest_settled_after: u32,
    /// The attractors, largest basin first (ties by the first state that reached them).
    pub attractors: Vec<Attractor<N>>,
}

impl<const N: usize> SampledBasin<N> {
    /// Each label as a code: the attractor's index, or the number of attractors for escape.
    pub fn codes(&self) -> Vec<usize> {
        label_codes(&self.labels, self.attractors.len())
    }
}

/// The basins of every attractor at forcing `(omega, a)` from the random initial states
/// `random` (each started at [`Oscillator::basin_state`]), mapped and grouped as
/// [`attractor_basin`](crate::attractor_basin) maps a grid's cells (the states one row in draw
/// order), the map followed as [`Mapping`] says.
///
/// `progress` counts states (the rest state one more); [`Progress::cancel`] stops the run with
/// [`ExperimentError::Cancelled`].
pub fn sampled_basin<O, const N: usize, const M: usize>(
    osc: &O,
    omega: f64,
    a: f64,
    random: &RandomStates,
    mapping: &Mapping,
    progress: &Progress,
) -> Result<SampledBasin<N>, ExperimentError>
where
    O: Oscillator<N, M>,
{
    let states = random.draw()?;
    let step = map_step(osc, omega, a, mapping)?;
    progress.add_total(states.len() as u64 + 1);
    let initial: Vec<[f64; N]> = states
        .iter()
        .map(|&(q, p)| osc.basin_state(omega, a, q, p))
        .collect();
    let ends = follow_all(osc, omega, a, &initial, step, mapping, progress)?;
    let rates: Vec<f64> = states.iter().map(|s| s.1).collect();
    let row = group_row(ends, mapping);
    let b = assembled(
        osc,
        (omega, a),
        (&[0.0], &rates),
        vec![row],
        step,
        mapping,
        progress,
    )?;
    Ok(SampledBasin {
        omega,
        a,
        mapping: *mapping,
        states,
        labels: b.labels,
        settled_after: b.settled_after,
        from_rest: b.from_rest,
        from_rest_settled_after: b.from_rest_settled_after,
        attractors: b.attractors,
    })
}
