//! Recurrence quantification analysis (RQA) of time series, at sizes far beyond what an `N × N`
//! matrix allows.
//!
//! - Data: [`Points`] (structure of arrays), multivariate or by time-delay embedding (`m`, `τ`).
//! - [`Settings`]: the [`Norm`], the [`Threshold`] rule (fixed ε, fraction of σ or of the
//!   diameter, or the exact ε of a target RR) and the [`Conventions`] — Theiler windows, `l_min`,
//!   `v_min`, `≤` or `<`, entropy and border rules — with named [`Profile`]s reproducing AccRQA,
//!   pyunicorn, RecurrenceAnalysis.jl/CRP, PyRQA, and the textbook `w = 0` definitions.
//! - [`rqa`], [`cross_rqa`], [`joint_rqa`] return an [`Analysis`]: every [`Measures`] value, the
//!   [`Histograms`] `P(l)`, `P(v)`, `P(w)` and each diagonal's recurrences (the τ-recurrence
//!   rate, [`Analysis::tau_recurrence_rate`]). Two [`Engine`]s give identical results: `Dense` (a
//!   bit-packed [`RecurrenceMatrix`], also for plots: [`recurrence_matrix`],
//!   [`cross_recurrence_matrix`], [`joint_recurrence_matrix`]) and `MatrixFree` (each entry of the upper
//!   triangle, or of a cross-recurrence matrix, computed once in 64 × 64 squares that feed
//!   diagonal, vertical and white lines at once; `O(N)` memory; parallel with the
//!   `rayon` feature). [`skeletonize`], [`skeleton_rqa`] and [`skeleton_joint_rqa`]: the
//!   skeleton of a symmetric matrix, of every cluster of touching diagonal lines only the longest (Kraemer & Marwan
//!   2019).
//! - Thresholds by neighbours: [`fan_rqa`], each column the `k` nearest points of its own
//!   (a fixed amount of nearest neighbours; not symmetric, its [`Diagonals`] counted as
//!   pyunicorn does or on both triangles), and [`adaptive_rqa`] (the adaptive neighbourhood
//!   size: `k` rounds of symmetric links to each point's nearest point not linked yet).
//! - Many thresholds: [`rqa_thresholds`] and [`cross_rqa_thresholds`], every measure at each
//!   ε from one sweep over the pairs (each distance computed once), bit for bit the separate
//!   runs.
//! - Without the matrix: [`recurrence_rates`] (RR for many ε in one pass),
//!   [`epsilon_for_recurrence_rate`] (exact selection), [`diameter`], [`correlation_sum`] and
//!   [`correlation_dimension`] (on a region chosen by hand), [`windowed_rqa`] (and of cross
//!   and joint recurrence, [`windowed_cross_rqa`], [`windowed_joint_rqa`]).
//! - Invariants of the attractor from a series: the largest Lyapunov exponent from the
//!   divergence of neighbours ([`rosenstein_divergence`], [`kantz_divergence`],
//!   [`Divergence::exponent`]; box-assisted neighbour search), the correlation dimension `D₂`
//!   and entropy `K₂` ([`grassberger_procaccia`], [`correlation_of_points`]), each read off
//!   its scaling region by one stated rule ([`ScalingRule`], [`fit_slope`]); the defaults a
//!   series suggests ([`DivergenceSettings::for_points`], [`kantz_epsilon`]); all of it at
//!   once: [`invariants`].
//! - Choosing the embedding: [`autocorrelation`] and [`mutual_information`] (delay at
//!   [`first_at_or_below`] a level, or at the [`first_minimum`]), [`false_nearest_neighbours`]
//!   and [`cao`] (dimension by [`dimension_by_false_neighbours`], [`dimension_by_cao`]);
//!   [`choose_delay`] and [`choose_dimension`] apply the customary rules.
//! - Split runs: [`partial_rqa`] and [`partial_cross_rqa`] compute one band of columns of the
//!   matrix ([`part_columns`]; of an auto-recurrence matrix its upper triangle's cells) as a
//!   [`Partial`] with the open ends of its lines ([`Segment`], [`ColumnSegment`]; array tasks on
//!   a cluster); [`merge_partials`] joins them into the single run's [`Analysis`], bit for bit
//!   ([`PartMerger`]: one part at a time in band order, `O(N)` memory).
//! - Recurrence networks: [`recurrence_network`] links recurrent points (from neighbour lists
//!   built column by column, `O(links)` memory, checked against a limit before they are stored)
//!   into a [`network::Graph`] with its clustering, transitivity, assortativity, path lengths and
//!   betweenness; [`transitivity_dimension`] (Donner et al. 2011).
//! - Significance (feature `surrogates`): `surrogate_test` analyses a series and `n` of its
//!   surrogates (shuffles, Fourier, AAFT, IAAFT, twin surrogates from `recurrence_twins`) as a
//!   `SurrogateTest`, with each measure's rank p-values, z-score and quantiles;
//!   `surrogate_test_with` tests further `Statistics` of the points the same way (a network's
//!   transitivity: [`network_statistics`]); `line_bootstrap` gives windowed RQA its confidence
//!   band (Marwan et al. 2013: the pooled line lengths resampled) and each window's p-values.
//! - Every function that passes over the pairs takes a [`Progress`] last: read from another
//!   thread (a progress bar), it can also stop the run ([`Progress::cancel`]:
//!   [`RqaError::Cancelled`]). Pass `&Progress::new()` for neither.
//!
//! Errors are values: [`RqaError`] names the offending input.
//!
//! # Example
//! ```
//! use roadchaos_rqa::{Engine, Norm, Points, Profile, Progress, Settings, rqa};
//! let x: Vec<f64> = (0..500).map(|i| (0.3 * i as f64).sin()).collect();
//! let p = Points::delay_embedding(&x, 2, 3).unwrap();
//! let a = rqa(&p, &Settings::new(Norm::Euclidean, 0.05, Profile::Paper), Engine::MatrixFree, &Progress::new()).unwrap();
//! assert!(a.measures.det > 0.9 && a.measures.rr > 0.0);
//! ```
#![deny(missing_docs)]

mod analysis;
mod boxes;
mod columns;
#[cfg(feature = "surrogates")]
mod confidence;
mod correlation;
mod distances;
mod divergence;
mod embedding;
mod engine;
mod error;
mod invariants;
mod kernel;
mod lines;
mod measures;
mod merge;
mod neighbours;
mod partial;
mod points;
mod recurrence_network;
mod scaling;
mod settings;
#[cfg(feature = "surrogates")]
mod significance;
mod skeleton;
mod squares;
mod statistics;
mod thresholds;
mod transpose;
mod windowed;

pub use analysis::{
    Analysis, cross_recurrence_matrix, cross_rqa, joint_recurrence_matrix, joint_rqa,
    memory_estimate, recurrence_matrix, resolve_epsilon, rqa,
};
#[cfg(feature = "surrogates")]
pub use confidence::{Band, LineBootstrap, line_bootstrap, line_bootstrap_memory};
pub use correlation::{
    CorrelationAnalysis, CorrelationSettings, correlation_dimension, correlation_of_points,
    correlation_sum, grassberger_procaccia,
};
pub use distances::{diameter, epsilon_for_recurrence_rate, recurrence_rates};
pub use divergence::{
    Divergence, DivergenceSettings, LyapunovFromSeries, kantz_divergence, kantz_epsilon,
    mean_period, rosenstein_divergence,
};
pub use embedding::{
    Cao, DelayChoice, DelayRule, DimensionChoice, EmbeddingSearch, FalseNeighbourSettings,
    autocorrelation, cao, choose_delay, choose_dimension, dimension_by_cao,
    dimension_by_false_neighbours, false_nearest_neighbours, first_at_or_below, first_minimum,
    mutual_information, mutual_information_floor,
};
pub use engine::{Engine, RecurrenceMatrix};
pub use error::RqaError;
pub use invariants::{Embedded, InvariantSettings, Invariants, KantzRadius, invariants};
pub use lines::Histograms;
pub use measures::{Measures, trend};
pub use merge::{PartMerger, merge_partials};
pub use neighbours::{Diagonals, adaptive_memory_estimate, adaptive_rqa, fan_rqa};
pub use partial::{ColumnSegment, Partial, Segment, part_columns, partial_cross_rqa, partial_rqa};
pub use points::{MAX_POINTS, Points};
pub use recurrence_network::{
    NETWORK_STATISTICS, RecurrenceNetwork, network_bytes, network_statistics, recurrence_network,
    transitivity_dimension,
};
/// The measures of networks ([`Graph`](network::Graph): clustering, transitivity, paths): the
/// crate `roadchaos-network`, re-exported.
pub use roadchaos_network as network;
pub use roadchaos_parallel::Progress;
/// The surrogate generators and the [`Significance`](surrogates::Significance) of a statistic
/// (feature `surrogates`): the crate `roadchaos-surrogates`, re-exported.
#[cfg(feature = "surrogates")]
pub use roadchaos_surrogates as surrogates;
pub use scaling::{ScalingFit, ScalingRule, fit_line, fit_slope, fit_slope_within};
pub use settings::{
    Border, Comparison, Conventions, EntropyLines, Norm, Profile, Settings, Threshold,
};
#[cfg(feature = "surrogates")]
pub use significance::{
    Statistics, SurrogateInput, SurrogateMethod, SurrogateRun, SurrogateTest, recurrence_twins,
    surrogate_test, surrogate_test_memory, surrogate_test_with,
};
pub use skeleton::{SKELETON_BYTES_PER_LINE, skeleton_joint_rqa, skeleton_rqa, skeletonize};
pub use thresholds::{cross_rqa_thresholds, rqa_thresholds, thresholds_memory_estimate};
pub use windowed::{Window, windowed_cross_rqa, windowed_joint_rqa, windowed_rqa};

/// The README's example, compiled and run as a doctest.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
