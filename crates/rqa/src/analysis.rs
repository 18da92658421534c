//! The entry points: auto-, cross- and joint-recurrence analyses, recurrence matrices, ε.

use crate::distances::{diameter, epsilon_for_recurrence_rate};
use crate::engine::{DiagonalCounts, Engine, RecurrenceMatrix};
use crate::kernel::{JointSource, Source, with_source};
use crate::{Conventions, Histograms, Measures, Points, RqaError, Settings, Threshold};
use roadchaos_parallel::Progress;

/// The result of one analysis: ε, the counts behind RR, the histograms and every measure.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Analysis {
    /// The threshold used (resolved from the [`Threshold`] rule).
    pub epsilon: f64,
    /// Rows of the recurrence matrix (points of the first series).
    pub rows: usize,
    /// Columns.
    pub cols: usize,
    /// Recurrences outside the RR Theiler window (`C_w`).
    pub recurrences: u64,
    /// Cells outside the RR Theiler window (`A_w`).
    pub cells: u64,
    /// Line histograms.
    pub histograms: Histograms,
    /// The measures.
    pub measures: Measures,
    /// Recurrences on each diagonal `τ = j − i` of the matrix, at index `τ + rows − 1`
    /// (`−rows < τ < cols`; the LOI included): what TREND and the τ-recurrence rate
    /// ([`tau_recurrence_rate`](Self::tau_recurrence_rate)) are read from.
    pub diagonal_recurrences: Vec<u64>,
}

impl Analysis {
    /// The τ-recurrence rate `RR_τ = C_τ / (cells of diagonal τ)`, the fraction of the pairs
    /// `(i, i + τ)` that recur (Marwan et al. 2007, Eq. 41; the diagonal-wise rate TREND is the
    /// slope of), for `−rows < τ < cols`; the Theiler windows do not apply. `None` outside.
    ///
    /// ```
    /// use roadchaos_rqa::{Engine, Norm, Points, Profile, Progress, Settings, rqa};
    /// // period 4: x_i and x_{i+τ} recur exactly when 4 divides τ
    /// let p = Points::from_columns(vec![(0..100).map(|i| (i % 4) as f64).collect()]).unwrap();
    /// let a = rqa(&p, &Settings::new(Norm::Euclidean, 0.1, Profile::Paper), Engine::MatrixFree, &Progress::new()).unwrap();
    /// assert_eq!((a.tau_recurrence_rate(8), a.tau_recurrence_rate(9)), (Some(1.0), Some(0.0)));
    /// ```
    pub fn tau_recurrence_rate(&self, tau: isize) -> Option<f64> {
        let (c, cells) = self.diagonal(tau)?;
        Some(c as f64 / cells as f64)
    }

    /// Diagonal `τ = j − i`: its recurrences and its cells (`None` outside the matrix).
    pub fn diagonal(&self, tau: isize) -> Option<(u64, usize)> {
        let idx = usize::try_from(tau + self.rows as isize - 1).ok()?;
        let c = *self.diagonal_recurrences.get(idx)?;
        Some((c, crate::lines::diagonal_len(tau, self.rows, self.cols)))
    }
}

/// Cross recurrence compares points of two series in one space.
pub(crate) fn same_dims(x: &Points, y: &Points) -> Result<(), RqaError> {
    if x.dims() == y.dims() {
        Ok(())
    } else {
        Err(RqaError::DimensionsDiffer {
            a: x.dims(),
            b: y.dims(),
        })
    }
}

/// Joint recurrence pairs the points of two series one by one.
pub(crate) fn same_len(x: &Points, y: &Points) -> Result<(), RqaError> {
    if x.len() == y.len() {
        Ok(())
    } else {
        Err(RqaError::LengthMismatch {
            a: x.len(),
            b: y.len(),
        })
    }
}

pub(crate) fn check_conventions(c: &Conventions) -> Result<(), RqaError> {
    for (name, value) in [("l_min", c.l_min), ("v_min", c.v_min), ("w_min", c.w_min)] {
        if value == 0 {
            return Err(RqaError::BadMinLength { name, value });
        }
    }
    Ok(())
}

fn positive(name: &'static str, value: f64) -> Result<f64, RqaError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(RqaError::BadThreshold { name, value })
    }
}

fn scaled(
    threshold: &'static str,
    fraction: f64,
    scale: &'static str,
    value: f64,
) -> Result<f64, RqaError> {
    let fraction = positive(threshold, fraction)?;
    if !(value.is_finite() && value > 0.0) {
        return Err(RqaError::DegenerateScale {
            threshold,
            scale,
            value,
            why: if value == 0.0 {
                " (all points are equal); give a fixed epsilon"
            } else {
                " (the data's range overflows a double)"
            },
        });
    }
    Ok(fraction * value)
}

/// The ε of `settings` for the auto-recurrence of `x`: positive, except that a target
/// recurrence rate the line of identity alone reaches gives ε = 0 (see
/// [`epsilon_for_recurrence_rate`](crate::epsilon_for_recurrence_rate)).
///
/// `progress` counts the pairs of the search for a target recurrence rate (a pass over all
/// pairs, as long as an analysis); [`Progress::cancel`] stops it with
/// [`RqaError::Cancelled`].
pub fn resolve_epsilon(
    x: &Points,
    settings: &Settings,
    progress: &Progress,
) -> Result<f64, RqaError> {
    let eps = match settings.threshold {
        Threshold::Fixed(e) => e,
        Threshold::FractionOfStd(f) => {
            scaled("fraction of std", f, "standard deviation", x.source_std())?
        }
        Threshold::FractionOfDiameter(f) => {
            positive("fraction of diameter", f)?;
            scaled(
                "fraction of diameter",
                f,
                "diameter",
                diameter(x, settings.norm),
            )?
        }
        Threshold::RecurrenceRate(rr) => {
            return epsilon_for_recurrence_rate(
                x,
                settings.norm,
                rr,
                &settings.conventions,
                progress,
            );
        }
    };
    positive("epsilon", eps)
}

fn finish(
    src: &dyn Source,
    eps: f64,
    conv: &Conventions,
    engine: Engine,
    progress: &Progress,
) -> Analysis {
    let (histograms, counts): (Histograms, DiagonalCounts) = match engine {
        Engine::MatrixFree => {
            let mut layers = crate::statistics::by_squares(src, conv, progress);
            layers.pop().expect("one layer")
        }
        Engine::Dense => RecurrenceMatrix::build(src, progress).statistics(conv, src.symmetric()),
    };
    from_statistics(histograms, counts, eps, conv)
}

/// The analysis of a matrix's lines and per-diagonal counts.
pub(crate) fn from_statistics(
    histograms: Histograms,
    counts: DiagonalCounts,
    eps: f64,
    conv: &Conventions,
) -> Analysis {
    let (recurrences, cells) = counts.outside(conv.theiler_rr);
    Analysis {
        epsilon: eps,
        rows: counts.rows,
        cols: counts.cols,
        recurrences,
        cells,
        measures: Measures::from_histograms(
            &histograms,
            recurrences,
            cells,
            counts.trend(conv),
            conv,
        ),
        histograms,
        diagonal_recurrences: counts.counts,
    }
}

/// Recurrence quantification analysis of one series (auto-recurrence).
///
/// ```
/// use roadchaos_rqa::{Engine, Norm, Points, Profile, Progress, Settings, rqa};
/// // a period-4 signal: every recurrence lies on a full diagonal
/// let x: Vec<f64> = (0..200).map(|i| (i % 4) as f64).collect();
/// let p = Points::from_columns(vec![x]).unwrap();
/// let a = rqa(&p, &Settings::new(Norm::Euclidean, 0.1, Profile::Paper), Engine::MatrixFree, &Progress::new()).unwrap();
/// assert_eq!(a.measures.det, 1.0);
/// assert_eq!(a.measures.l_max, 196); // diagonal k = ±4 (the LOI, 200, is left out)
/// ```
///
/// `progress` counts the matrix entries tested (read it from another thread);
/// [`Progress::cancel`] stops the run with [`RqaError::Cancelled`].
pub fn rqa(
    x: &Points,
    settings: &Settings,
    engine: Engine,
    progress: &Progress,
) -> Result<Analysis, RqaError> {
    check_conventions(&settings.conventions)?;
    let eps = resolve_epsilon(x, settings, progress)?;
    let c = settings.conventions;
    progress.unless_cancelled(
        with_source(x, None, settings.norm, eps, c.comparison, |src| {
            finish(src, eps, &c, engine, progress)
        }),
        RqaError::Cancelled,
    )
}

/// Cross-recurrence analysis `R_ij = [|x_i − y_j| ≤ ε]` of two series in the same space (any
/// lengths). The matrix is not symmetric and the LOI is not special: set the Theiler windows to
/// 0 unless the series are time-aligned. A [`Threshold`] relative to the data is taken from `x`.
///
/// `progress` counts the matrix entries tested (read it from another thread);
/// [`Progress::cancel`] stops the run with [`RqaError::Cancelled`].
pub fn cross_rqa(
    x: &Points,
    y: &Points,
    settings: &Settings,
    engine: Engine,
    progress: &Progress,
) -> Result<Analysis, RqaError> {
    check_conventions(&settings.conventions)?;
    same_dims(x, y)?;
    let eps = resolve_epsilon(x, settings, progress)?;
    let c = settings.conventions;
    progress.unless_cancelled(
        with_source(x, Some(y), settings.norm, eps, c.comparison, |src| {
            finish(src, eps, &c, engine, progress)
        }),
        RqaError::Cancelled,
    )
}

/// Joint-recurrence analysis `R_ij = R^x_ij ∧ R^y_ij` of two equally long series, each with its
/// own norm and threshold; the conventions are those of `sx`. `epsilon` in the result is `x`'s.
///
/// `progress` counts the matrix entries tested (read it from another thread);
/// [`Progress::cancel`] stops the run with [`RqaError::Cancelled`].
pub fn joint_rqa(
    x: &Points,
    sx: &Settings,
    y: &Points,
    sy: &Settings,
    engine: Engine,
    progress: &Progress,
) -> Result<Analysis, RqaError> {
    check_conventions(&sx.conventions)?;
    same_len(x, y)?;
    let (ex, ey) = (
        resolve_epsilon(x, sx, progress)?,
        resolve_epsilon(y, sy, progress)?,
    );
    let c = sx.conventions;
    progress.unless_cancelled(
        with_source(x, None, sx.norm, ex, c.comparison, |a| {
            with_source(y, None, sy.norm, ey, c.comparison, |b| {
                finish(&JointSource { a, b }, ex, &c, engine, progress)
            })
        }),
        RqaError::Cancelled,
    )
}

/// The bit-packed recurrence matrix of `x` (for plots and the recurrent pairs), and its ε.
/// Needs `N²/8` bytes.
pub fn recurrence_matrix(
    x: &Points,
    settings: &Settings,
) -> Result<(RecurrenceMatrix, f64), RqaError> {
    let eps = resolve_epsilon(x, settings, &Progress::new())?;
    Ok((
        with_source(
            x,
            None,
            settings.norm,
            eps,
            settings.conventions.comparison,
            |src| RecurrenceMatrix::build(src, &Progress::new()),
        ),
        eps,
    ))
}

/// The bit-packed cross-recurrence matrix `R_ij = [|x_i − y_j| ≤ ε]` (`x.len()` rows,
/// `y.len()` columns), and its ε: the matrix [`cross_rqa`] analyses. Needs `N M / 8` bytes.
pub fn cross_recurrence_matrix(
    x: &Points,
    y: &Points,
    settings: &Settings,
) -> Result<(RecurrenceMatrix, f64), RqaError> {
    same_dims(x, y)?;
    let eps = resolve_epsilon(x, settings, &Progress::new())?;
    Ok((
        with_source(
            x,
            Some(y),
            settings.norm,
            eps,
            settings.conventions.comparison,
            |src| RecurrenceMatrix::build(src, &Progress::new()),
        ),
        eps,
    ))
}

/// The bit-packed joint-recurrence matrix `R^x_ij ∧ R^y_ij` of two equally long series, and the
/// ε of `x`: the matrix [`joint_rqa`] analyses (the comparison is that of `sx`).
pub fn joint_recurrence_matrix(
    x: &Points,
    sx: &Settings,
    y: &Points,
    sy: &Settings,
) -> Result<(RecurrenceMatrix, f64), RqaError> {
    same_len(x, y)?;
    let (ex, ey) = (
        resolve_epsilon(x, sx, &Progress::new())?,
        resolve_epsilon(y, sy, &Progress::new())?,
    );
    let comparison = sx.conventions.comparison;
    let matrix = with_source(x, None, sx.norm, ex, comparison, |a| {
        with_source(y, None, sy.norm, ey, comparison, |b| {
            RecurrenceMatrix::build(&JointSource { a, b }, &Progress::new())
        })
    });
    Ok((matrix, ex))
}

/// Bytes of working memory an engine needs for `n` points (besides the points themselves): an
/// upper bound over auto- and cross-recurrence, used to refuse runs before they start.
/// Auto-recurrence with the matrix-free engine needs about a third of it (measured: 67 MB peak
/// resident for the whole process at N = 475 000, m = 3, where this gives 190 MB).
pub fn memory_estimate(n: usize, engine: Engine) -> u64 {
    let n = n as u64;
    let hist = 8 * (n + 1);
    match engine {
        Engine::Dense => n * n.div_ceil(64) * 8 + 3 * hist + 16 * n,
        // per task: three histograms; the diagonal counts
        Engine::MatrixFree => 3 * hist * 2 * 8 + 16 * n,
    }
}
