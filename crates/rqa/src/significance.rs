//! Surrogate tests of the RQA measures: the measures of a series against their distribution
//! over surrogates that keep only some of its properties (feature `surrogates`).

use roadchaos_surrogates::{
    Kind, Significance, Twins, multivariate_surrogate, seed_of, significance, surrogate,
};

use crate::kernel::{RecurrenceTest, distance, with_norm_kernel};
use crate::{
    Analysis, Engine, Measures, Points, Progress, RqaError, Settings, Threshold, resolve_epsilon,
    rqa,
};
use roadchaos_parallel::map_in_order;

/// What the surrogates of a test are made from.
#[derive(Debug, Clone, Copy)]
pub enum SurrogateInput<'a> {
    /// A scalar series, embedded with dimension `dim` and delay `delay` (as
    /// [`Points::delay_embedding`]) before the analysis; each surrogate is a new series, embedded
    /// the same way.
    Series {
        /// The samples.
        x: &'a [f64],
        /// Embedding dimension `m`.
        dim: usize,
        /// Delay `τ`, in samples.
        delay: usize,
    },
    /// Phase-space points: a measured multivariate series, whose coordinates a series kind
    /// turns into a multivariate surrogate (the channels kept together, their cross-spectra
    /// kept: [`multivariate_surrogate`]), or any points for twin surrogates. (For a delay
    /// embedding give the [`Series`](Self::Series): its coordinates are one series shifted.)
    Points(&'a Points),
}

/// How the surrogates are made.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SurrogateMethod {
    /// A surrogate of the series (shuffles, Fourier phase randomisation, AAFT, IAAFT): of the
    /// scalar series of a [`SurrogateInput::Series`], of the coordinates of
    /// [`SurrogateInput::Points`].
    Series(Kind),
    /// Twin surrogates of the points (Thiel et al. 2006), twins from the original's recurrence
    /// matrix at its resolved ε, twins closer in time than `min_separation` not used.
    Twin {
        /// The smallest time separation of twins a walk jumps between (1: any other point).
        min_separation: usize,
    },
}

/// One surrogate's analysis.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SurrogateRun {
    /// The seed it was drawn from (`seed_of(seed, i)` for surrogate `i`): the surrogate alone is
    /// made again from it.
    pub seed: u64,
    /// The ε its analysis used (the threshold rule applied to the surrogate).
    pub epsilon: f64,
    /// Its measures.
    pub measures: Measures,
    /// IAAFT iterations (0 for the other kinds).
    pub iterations: usize,
    /// The relative distance of its Fourier amplitudes from the original's (`None` for twin
    /// surrogates, which are no series).
    pub spectral_error: Option<f64>,
    /// Its values of the test's [`Statistics`], in their order (`None`: undefined for it).
    pub statistics: Vec<Option<f64>>,
}

/// Statistics of the points beyond the RQA measures, tested against the surrogates as the
/// measures are ([`surrogate_test_with`]): a recurrence network's transitivity
/// ([`network_statistics`](crate::network_statistics)), a correlation dimension, any function
/// of the points.
#[derive(Clone, Copy)]
pub struct Statistics<'a> {
    /// Their names, one per value `of` returns.
    pub names: &'a [&'a str],
    /// Their values for some points, under settings whose threshold is the ε the points'
    /// analysis resolved (`None` where a value is undefined).
    #[allow(clippy::type_complexity)]
    pub of: &'a (dyn Fn(&Points, &Settings) -> Result<Vec<Option<f64>>, RqaError> + Sync),
}

impl std::fmt::Debug for Statistics<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Statistics")
            .field("names", &self.names)
            .finish()
    }
}

/// A surrogate test: the original's analysis and one analysis per surrogate.
#[derive(Debug, Clone, PartialEq)]
pub struct SurrogateTest {
    /// The analysis of the original.
    pub observed: Analysis,
    /// The surrogates' analyses, in the order of their index.
    pub surrogates: Vec<SurrogateRun>,
    /// For twin surrogates, the points with at least one usable twin.
    pub points_with_twins: Option<usize>,
    /// The names of the test's [`Statistics`] (empty without).
    pub statistic_names: Vec<String>,
    /// Their values for the original.
    pub observed_statistics: Vec<Option<f64>>,
}

impl SurrogateTest {
    /// Every measure ([`Measures::NAMES`]) of the original against its surrogate distribution.
    pub fn significance(&self) -> Vec<(&'static str, Significance)> {
        let observed = self.observed.measures.values();
        Measures::NAMES
            .iter()
            .enumerate()
            .map(|(k, &name)| {
                let values: Vec<f64> = self
                    .surrogates
                    .iter()
                    .map(|s| s.measures.values()[k])
                    .collect();
                let s = significance(observed[k], &values)
                    .expect("a test has surrogates and measures are finite");
                (name, s)
            })
            .collect()
    }

    /// Every one of the test's [`Statistics`] of the original against its values over the
    /// surrogates where it is defined: `None` where the original's is undefined or no
    /// surrogate's is (the [`Significance::count`] says how many were).
    pub fn statistic_significance(&self) -> Vec<(&str, Option<Significance>)> {
        self.statistic_names
            .iter()
            .enumerate()
            .map(|(k, name)| {
                let values: Vec<f64> = self
                    .surrogates
                    .iter()
                    .filter_map(|s| s.statistics[k])
                    .collect();
                let s = self.observed_statistics[k]
                    .and_then(|observed| significance(observed, &values).ok());
                (name.as_str(), s)
            })
            .collect()
    }
}

/// Bytes a surrogate test of `count` surrogates of `n` points of `dims` dimensions holds at its
/// peak on `workers` threads: the original's analysis and, side by side, one surrogate per
/// thread, each with its own series and analysis ([`memory_estimate`](crate::memory_estimate)
/// each), and every surrogate's result, collected and then kept.
pub fn surrogate_test_memory(
    n: usize,
    dims: usize,
    engine: Engine,
    workers: usize,
    count: usize,
) -> u64 {
    let per_result =
        std::mem::size_of::<Result<SurrogateRun, RqaError>>() + std::mem::size_of::<SurrogateRun>();
    (crate::memory_estimate(n, engine) + 16 * (n as u64) * dims as u64)
        .saturating_mul(workers as u64 + 1)
        .saturating_add((count as u64).saturating_mul(per_result as u64))
}

/// The RQA of `original` and of `count` surrogates of it, surrogate `i` drawn from
/// `seed_of(seed, i)` and analysed with the same `settings` (a relative threshold is resolved
/// on each surrogate, so a [`Threshold::RecurrenceRate`](crate::Threshold::RecurrenceRate)
/// target compares at equal recurrence rate).
///
/// Surrogates run in parallel (feature `rayon`); the result is the same on any number of
/// threads. `progress` counts analyses: `count + 1` in all.
///
/// ```
/// use roadchaos_rqa::surrogates::Kind;
/// use roadchaos_rqa::{Engine, Norm, Profile, Progress, Settings, SurrogateInput, SurrogateMethod, surrogate_test};
/// // a logistic map: deterministic, and white to second order
/// let mut z = 0.4;
/// let x: Vec<f64> = (0..400).map(|_| { z = 4.0 * z * (1.0 - z); z }).collect();
/// let settings = Settings::new(Norm::Euclidean, 0.1, Profile::Paper);
/// let test = surrogate_test(SurrogateInput::Series { x: &x, dim: 2, delay: 1 },
///     SurrogateMethod::Series(Kind::Shuffle), 19, 1, &settings, Engine::MatrixFree, &Progress::new()).unwrap();
/// let (name, det) = test.significance()[1];
/// assert_eq!(name, "DET");
/// assert_eq!(det.p_greater, 1.0 / 20.0); // more determinism than any shuffle
/// ```
pub fn surrogate_test(
    original: SurrogateInput<'_>,
    method: SurrogateMethod,
    count: usize,
    seed: u64,
    settings: &Settings,
    engine: Engine,
    progress: &Progress,
) -> Result<SurrogateTest, RqaError> {
    surrogate_test_with(
        original, method, count, seed, settings, engine, None, progress,
    )
}

/// [`surrogate_test`] with `statistics` of the points beside the measures, each computed on
/// the original and on every surrogate at the ε its analysis resolved (the same surrogates:
/// surrogate `i` is drawn from `seed_of(seed, i)` either way).
///
/// ```
/// use roadchaos_rqa::surrogates::Kind;
/// use roadchaos_rqa::{Engine, Norm, Profile, Progress, Settings, Statistics, SurrogateInput,
///     SurrogateMethod, network_statistics, surrogate_test_with, NETWORK_STATISTICS};
/// let mut z = 0.4;
/// let x: Vec<f64> = (0..400).map(|_| { z = 4.0 * z * (1.0 - z); z }).collect();
/// let settings = Settings::new(Norm::Euclidean, 0.1, Profile::Pyunicorn);
/// let network = |p: &_, s: &_| network_statistics(p, s, None);
/// let stats = Statistics { names: &NETWORK_STATISTICS, of: &network };
/// let test = surrogate_test_with(SurrogateInput::Series { x: &x, dim: 2, delay: 1 },
///     SurrogateMethod::Series(Kind::Shuffle), 19, 1, &settings, Engine::MatrixFree,
///     Some(stats), &Progress::new()).unwrap();
/// let (name, t) = test.statistic_significance()[0];
/// assert_eq!(name, "transitivity");
/// assert_eq!(t.unwrap().p_greater, 1.0 / 20.0); // the map's network has more triangles
/// ```
pub fn surrogate_test_with(
    original: SurrogateInput<'_>,
    method: SurrogateMethod,
    count: usize,
    seed: u64,
    settings: &Settings,
    engine: Engine,
    statistics: Option<Statistics<'_>>,
    progress: &Progress,
) -> Result<SurrogateTest, RqaError> {
    if count == 0 {
        return Err(RqaError::NoSurrogates);
    }
    let embedded;
    let points = match original {
        SurrogateInput::Series { x, dim, delay } => {
            embedded = Points::delay_embedding(x, dim, delay)?;
            &embedded
        }
        SurrogateInput::Points(p) => p,
    };
    progress.add_total(count as u64 + 1);
    // the statistics at the ε an analysis resolved (ε = 0 comes only from an RR search, which
    // is then repeated: no fixed ε can be 0)
    let statistics_of = |p: &Points, a: &Analysis| -> Result<Vec<Option<f64>>, RqaError> {
        let Some(st) = statistics else {
            return Ok(Vec::new());
        };
        let resolved = if a.epsilon > 0.0 {
            Settings {
                threshold: Threshold::Fixed(a.epsilon),
                ..*settings
            }
        } else {
            *settings
        };
        let values = (st.of)(p, &resolved)?;
        if values.len() != st.names.len() {
            return Err(RqaError::StatisticCount {
                names: st.names.len(),
                values: values.len(),
            });
        }
        Ok(values)
    };
    let observed = rqa(points, settings, engine, &Progress::new())?;
    let observed_statistics = statistics_of(points, &observed)?;
    progress.advance(1);
    let analyse = |p: &Points, seed: u64, iterations: usize, spectral_error: Option<f64>| {
        if progress.is_cancelled() {
            return Err(RqaError::Cancelled);
        }
        let run = rqa(p, settings, engine, &Progress::new()).and_then(|a| {
            Ok(SurrogateRun {
                seed,
                epsilon: a.epsilon,
                statistics: statistics_of(p, &a)?,
                measures: a.measures,
                iterations,
                spectral_error,
            })
        });
        progress.advance(1);
        run
    };
    let seeds: Vec<u64> = (0..count).map(|i| seed_of(seed, i)).collect();
    let (runs, points_with_twins) = match (method, original) {
        (SurrogateMethod::Series(kind), SurrogateInput::Series { x, dim, delay }) => {
            let runs = map_in_order(&seeds, |&s| {
                let made = surrogate(x, kind, s)?;
                let p = Points::delay_embedding(&made.values, dim, delay)?;
                analyse(&p, s, made.iterations, Some(made.spectral_error))
            });
            (runs, None)
        }
        (SurrogateMethod::Series(kind), SurrogateInput::Points(p)) => {
            let coords: Vec<&[f64]> = (0..p.dims()).map(|d| p.coord(d)).collect();
            let runs = map_in_order(&seeds, |&s| {
                let made = multivariate_surrogate(&coords, kind, s)?;
                let q = Points::from_columns(made.channels)?;
                analyse(&q, s, made.iterations, Some(made.spectral_error))
            });
            (runs, None)
        }
        (SurrogateMethod::Twin { min_separation }, _) => {
            // the observed analysis resolved ε already (an exact-RR search is O(N²))
            let twins = twins_at(points, observed.epsilon, settings, min_separation);
            let runs = map_in_order(&seeds, |&s| {
                analyse(&points.select(&twins.surrogate(s)), s, 0, None)
            });
            (runs, Some(twins.points_with_twins()))
        }
    };
    Ok(SurrogateTest {
        observed,
        surrogates: runs.into_iter().collect::<Result<_, _>>()?,
        points_with_twins,
        statistic_names: statistics
            .map(|st| st.names.iter().map(|n| n.to_string()).collect())
            .unwrap_or_default(),
        observed_statistics,
    })
}

/// The twins of `points` in their recurrence matrix at the ε `settings` resolve to, with the
/// engines' own recurrence test (the same matrix, cell for cell).
pub fn recurrence_twins(
    points: &Points,
    settings: &Settings,
    min_separation: usize,
) -> Result<Twins, RqaError> {
    let eps = resolve_epsilon(points, settings, &Progress::new())?;
    Ok(twins_at(points, eps, settings, min_separation))
}

/// [`recurrence_twins`] at a resolved ε.
fn twins_at(points: &Points, eps: f64, settings: &Settings, min_separation: usize) -> Twins {
    let test = RecurrenceTest::new(settings.norm, eps, settings.conventions.comparison);
    let (n, m) = (points.len(), points.dims());
    // points as rows (array of structures): each pair's distance reads two contiguous slices
    let rows: Vec<f64> = (0..n)
        .flat_map(|i| (0..m).map(move |d| points.coord(d)[i]))
        .collect();
    let row = |i: usize| &rows[i * m..(i + 1) * m];
    with_norm_kernel!(settings.norm, K => Twins::find(n, min_separation, |i, j| {
        test.exact(distance::<K>(row(i), row(j)))
    }))
}
