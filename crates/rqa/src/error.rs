//! The one error type of this crate.

/// Why an analysis could not be carried out. Every variant carries the offending value.
#[non_exhaustive]
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RqaError {
    /// The series has no points.
    #[error("empty series")]
    EmptySeries,
    /// The series has more than [`MAX_POINTS`](crate::MAX_POINTS) points.
    #[error("{n} points: a series may have at most {max} (2^32 - 1)", max = u32::MAX)]
    TooManyPoints {
        /// The number of points.
        n: usize,
    },
    /// The run was stopped by [`Progress::cancel`](crate::Progress::cancel) (from another
    /// thread: Ctrl-C in an interactive session) before it finished.
    #[error("cancelled before the analysis finished")]
    Cancelled,
    /// A value of the series is NaN or infinite.
    #[error("non-finite value {value} at point {index}, dimension {dim}")]
    NonFinite {
        /// Point index.
        index: usize,
        /// Dimension index.
        dim: usize,
        /// The value.
        value: f64,
    },
    /// Columns of a multivariate series differ in length.
    #[error("dimension {dim} has {found} points, dimension 0 has {expected}")]
    DimMismatch {
        /// Length of the first column.
        expected: usize,
        /// Length found.
        found: usize,
        /// Which column.
        dim: usize,
    },
    /// The series is too short for the embedding: it needs `(m − 1) τ + 1` samples.
    #[error(
        "series of {n} samples is too short for embedding dimension {m} and delay {tau} (needs {needed})"
    )]
    TooShort {
        /// Samples given.
        n: usize,
        /// Embedding dimension.
        m: usize,
        /// Delay.
        tau: usize,
        /// Samples needed.
        needed: usize,
    },
    /// `(m − 1) τ` does not fit in a `usize`.
    #[error("embedding dimension m = {m} and delay tau = {tau}: (m - 1) tau overflows")]
    EmbeddingOverflow {
        /// Embedding dimension.
        m: usize,
        /// Delay.
        tau: usize,
    },
    /// A Theiler window as wide as the matrix: no cell is left.
    #[error(
        "{name} = {window} leaves no cell of the {n} x {n} recurrence matrix (it must be < {n})"
    )]
    TheilerTooWide {
        /// `theiler_rr`, `theiler_diagonal` or `theiler_vertical`.
        name: &'static str,
        /// The window.
        window: usize,
        /// Points.
        n: usize,
    },
    /// A threshold relative to a scale of the data that is zero or not finite.
    #[error(
        "{threshold}: the {scale} of the data is {value}, so no threshold can be taken relative to it{why}"
    )]
    DegenerateScale {
        /// `fraction of std` or `fraction of diameter`.
        threshold: &'static str,
        /// `standard deviation` or `diameter`.
        scale: &'static str,
        /// The scale.
        value: f64,
        /// Why, or empty.
        why: &'static str,
    },
    /// The embedding dimension or the delay is zero.
    #[error("embedding dimension m = {m} and delay tau = {tau} must be >= 1")]
    BadEmbedding {
        /// Embedding dimension.
        m: usize,
        /// Delay.
        tau: usize,
    },
    /// The threshold ε (or the factor that defines it) is not finite and positive.
    #[error("threshold {name} = {value} must be finite and > 0")]
    BadThreshold {
        /// Which parameter (`epsilon`, `fraction of std`, …).
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A target recurrence rate outside (0, 1].
    #[error("target recurrence rate {rr} must be in (0, 1]")]
    BadRecurrenceRate {
        /// The value given.
        rr: f64,
    },
    /// A minimal line length of zero.
    #[error("{name} = {value} must be >= 1")]
    BadMinLength {
        /// `l_min`, `v_min`, `w_min` or the horizon of a divergence curve.
        name: &'static str,
        /// The value given.
        value: usize,
    },
    /// Two series of a cross- or joint-recurrence analysis do not fit together.
    #[error("series lengths {a} and {b} do not match (joint recurrence needs equal lengths)")]
    LengthMismatch {
        /// First length.
        a: usize,
        /// Second length.
        b: usize,
    },
    /// A part of a split analysis that does not exist: `part ≥ parts`, no parts, or more parts
    /// than columns.
    #[error("part {part} of {parts}: need 0 <= part < parts <= {cols} (the matrix's columns)")]
    BadPart {
        /// The part asked for.
        part: usize,
        /// The number of parts.
        parts: usize,
        /// Columns of the matrix.
        cols: usize,
    },
    /// Parts of a split analysis that belong to different analyses (matrix, norm, ε,
    /// conventions or number of parts differ from the first part's).
    #[error(
        "part {part} belongs to another analysis (its matrix size, norm, epsilon, conventions, number of parts or columns differ)"
    )]
    PartsDiffer {
        /// The part that differs.
        part: usize,
    },
    /// A part whose content cannot be the engine's: lists of the wrong length, more
    /// recurrences on a diagonal than it has cells, or sums beyond 64 bits.
    #[error("part {part} is damaged: {why}")]
    DamagedPart {
        /// The part.
        part: usize,
        /// What is wrong.
        why: &'static str,
    },
    /// A part given twice, or with an index beyond the number of parts.
    #[error("part {part} is given twice or does not exist")]
    DuplicatePart {
        /// The part.
        part: usize,
    },
    /// A part missing from a merge.
    #[error("part {part} of {parts} is missing")]
    MissingPart {
        /// The first missing part.
        part: usize,
        /// The number of parts.
        parts: usize,
    },
    /// Cross recurrence needs the same number of dimensions in both series.
    #[error("series have {a} and {b} dimensions")]
    DimensionsDiffer {
        /// First.
        a: usize,
        /// Second.
        b: usize,
    },
    /// A window of a windowed analysis is empty or longer than the series.
    #[error("window length {window} and step {step} do not fit a series of {n} points")]
    BadWindow {
        /// Window length.
        window: usize,
        /// Step.
        step: usize,
        /// Series length.
        n: usize,
    },
    /// A scaling region of the correlation sum with fewer than two usable points.
    #[error("scaling region [{lo}, {hi}] holds {points} usable points (need 2)")]
    BadScalingRegion {
        /// Lower ε.
        lo: f64,
        /// Upper ε.
        hi: f64,
        /// Points with C(ε) > 0 inside.
        points: usize,
    },
    /// Embedding dimensions that are not ascending and ≥ 1, or none.
    #[error("embedding dimensions {dims:?}: give at least one, each >= 1, in ascending order")]
    BadDimensions {
        /// The dimensions given.
        dims: Vec<usize>,
    },
    /// A grid of thresholds without points.
    #[error("{per_decade} thresholds per decade over {decades} decades: both must be >= 1")]
    BadGrid {
        /// Thresholds per decade.
        per_decade: usize,
        /// Decades.
        decades: usize,
    },
    /// A sampling interval that is not finite and positive.
    #[error("sampling interval dt = {dt} must be finite and > 0")]
    BadSamplingInterval {
        /// The value given.
        dt: f64,
    },
    /// A scaling rule whose tolerance is not finite and positive, that allows regions of
    /// fewer than 3 points, or whose saturation level is outside (0, 1].
    #[error(
        "scaling rule: tolerance {tolerance} must be finite and > 0, min_points {min_points} >= 3 and saturation {saturation} in (0, 1]"
    )]
    BadScalingRule {
        /// The tolerance given.
        tolerance: f64,
        /// The fewest points given.
        min_points: usize,
        /// The saturation level given.
        saturation: f64,
    },
    /// No run of points whose local slopes agree: the curve has no scaling region by the rule.
    #[error(
        "no scaling region: no {min_points} consecutive points of the {points} admissible ones have positive local slopes within a factor 1 + {tolerance} of each other (a longer series, a wider range or a looser tolerance may find one)"
    )]
    NoScalingRegion {
        /// Points the region could be chosen from.
        points: usize,
        /// The fewest points a region holds.
        min_points: usize,
        /// The tolerance of the local slopes.
        tolerance: f64,
    },
    /// A series too short for what was asked of it (lags, dimensions, a Theiler window).
    #[error("a series of {n} samples: this needs at least {needed}")]
    SeriesTooShortFor {
        /// Samples given.
        n: usize,
        /// Samples needed.
        needed: usize,
    },
    /// A series whose values are all equal: no autocorrelation, mutual information or
    /// neighbours.
    #[error("all values of the series are equal: it has no structure to choose an embedding from")]
    ConstantSeries,
    /// Fewer than two bins for the mutual information.
    #[error("{bins} bins: the mutual information needs at least 2")]
    BadBins {
        /// The bins asked for.
        bins: usize,
    },
    /// Neither the mutual information has a minimum nor the autocorrelation falls to 1/e
    /// within the lags searched.
    #[error(
        "no delay found within {max_lag} lags (the mutual information has no minimum and the autocorrelation stays above 1/e): give the delay"
    )]
    NoDelay {
        /// The largest lag searched.
        max_lag: usize,
    },
    /// No dimension up to the largest searched has few enough false nearest neighbours.
    #[error(
        "no dimension up to {max_dim} has at most {threshold} false nearest neighbours (the fewest: {smallest}): the series may be noise, or give the dimension"
    )]
    NoDimension {
        /// The largest dimension searched.
        max_dim: usize,
        /// The smallest fraction found.
        smallest: f64,
        /// The fraction asked for.
        threshold: f64,
    },
    /// A fixed amount of nearest neighbours outside `1 ≤ k < N`.
    #[error("{k} nearest neighbours of each of {n} points: need 1 <= k < {n}")]
    BadNeighbours {
        /// Neighbours asked for.
        k: usize,
        /// Points.
        n: usize,
    },
    /// An analysis over thresholds given none.
    #[error("no thresholds: give at least one")]
    NoThresholds,
    /// A surrogate test asked for no surrogates.
    #[error("a surrogate test needs at least 1 surrogate")]
    NoSurrogates,
    /// A recurrence network whose neighbour lists (and the counting of its triangles) would
    /// not fit the memory allowed.
    #[error(
        "the recurrence network has {links} links: its neighbour lists and triangle count need {bytes} bytes, more than the {max_bytes} allowed (lower the threshold or raise the limit)"
    )]
    NetworkTooLarge {
        /// Links counted in the first pass.
        links: u64,
        /// Bytes the lists need.
        bytes: u64,
        /// Bytes allowed.
        max_bytes: u64,
    },
    /// A skeleton asked of a matrix that is not square and symmetric.
    #[error(
        "a {rows} x {cols} matrix that is not symmetric: the skeleton is defined for auto and joint recurrence"
    )]
    NotSymmetric {
        /// Rows.
        rows: usize,
        /// Columns.
        cols: usize,
    },
    /// More diagonal lines than the skeleton may store.
    #[error(
        "the recurrence matrix has {lines} diagonal lines: finding its skeleton needs {bytes} bytes, more than the {max_bytes} allowed (lower the threshold or raise the limit)"
    )]
    TooManyLines {
        /// Lines counted in the first pass.
        lines: u64,
        /// Bytes they need.
        bytes: u64,
        /// Bytes allowed.
        max_bytes: u64,
    },
    /// A network that could not be built.
    #[error(transparent)]
    Network(#[from] roadchaos_network::NetworkError),
    /// A confidence band of no windows.
    #[cfg(feature = "surrogates")]
    #[error("no windows: a confidence band needs the analyses of at least one window")]
    NoWindows,
    /// A confidence band of no bootstrap samples.
    #[cfg(feature = "surrogates")]
    #[error("a confidence band needs at least 1 bootstrap sample")]
    NoDraws,
    /// Windows of different lengths.
    #[cfg(feature = "surrogates")]
    #[error("windows of {first} and {other} points: a confidence band pools equally long windows")]
    WindowsDiffer {
        /// The first window's length.
        first: usize,
        /// Another window's length.
        other: usize,
    },
    /// Statistics of a surrogate test that return another number of values than they name.
    #[cfg(feature = "surrogates")]
    #[error("the statistics name {names} values but returned {values}")]
    StatisticCount {
        /// Names given.
        names: usize,
        /// Values returned.
        values: usize,
    },
    /// A surrogate that could not be made.
    #[cfg(feature = "surrogates")]
    #[error(transparent)]
    Surrogate(#[from] roadchaos_surrogates::SurrogateError),
}
