//! Confidence bands of windowed RQA (Marwan, Schinkel & Kurths 2013): the line lengths of all
//! windows pooled, and the measures of many bootstrap samples of a window's number of lines
//! drawn from the pool (feature `surrogates`). Under the hypothesis that nothing changes along
//! the series, a window's measure lies in the samples' distribution; a transition leaves it.

use roadchaos_surrogates::{Significance, resample, seed_of, significance};

use crate::{Conventions, Histograms, Measures, RqaError, Window};
use roadchaos_parallel::map_in_order;

/// The measures that are no statistics of the line lengths, and get no band: RR, DET/RR and
/// TREND (from the recurrences of each diagonal).
const NOT_LINES: [&str; 3] = ["RR", "TREND", "DET/RR"];

/// The bootstrap distribution of the line measures of windowed RQA ([`line_bootstrap`]).
#[derive(Debug, Clone, PartialEq)]
pub struct LineBootstrap {
    /// The seed: sample `i` is drawn from `seed_of(seed, i)`.
    pub seed: u64,
    /// Lines per sample: the mean number of diagonal (the LOI left out), vertical and white lines
    /// of a window, rounded.
    pub lines: [u64; 3],
    /// Whether each sample has the LOI as a diagonal line, as each window has (Theiler window 0).
    pub loi_line: bool,
    /// Each sample's measures (RR, and so DET/RR, and TREND are not resampled: ignore them).
    pub samples: Vec<Measures>,
}

/// The bootstrap distribution of one line measure: the band a window without change falls in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Band {
    /// The samples' mean.
    pub mean: f64,
    /// Their sample standard deviation.
    pub std: f64,
    /// Their quantiles at `QUANTILE_LEVELS` (2.5, 5, 50, 95, 97.5 %).
    pub quantiles: [f64; 5],
}

impl LineBootstrap {
    /// Every line measure's [`Band`], in the order of [`values`](Self::values).
    pub fn bands(&self) -> Vec<(&'static str, Band)> {
        self.values()
            .into_iter()
            .map(|(name, values)| {
                // the summary of the samples (mean, std, quantiles) is a significance's, whatever
                // value is placed among them
                let s = significance(values[0], &values)
                    .expect("samples exist and measures are finite");
                let band = Band {
                    mean: s.mean,
                    std: s.std,
                    quantiles: s.quantiles,
                };
                (name, band)
            })
            .collect()
    }

    /// Every line measure of [`Measures::NAMES`] (all but RR, TREND and DET/RR) with its samples'
    /// values, in that order.
    pub fn values(&self) -> Vec<(&'static str, Vec<f64>)> {
        Measures::NAMES
            .iter()
            .enumerate()
            .filter(|(_, name)| !NOT_LINES.contains(name))
            .map(|(k, &name)| (name, self.samples.iter().map(|m| m.values()[k]).collect()))
            .collect()
    }

    /// Each line measure of one window against the bootstrap distribution: its rank p-values
    /// (a small `p_two_sided`: the window leaves the band), and the distribution's mean, std
    /// and quantiles (the band).
    pub fn significance(&self, window: &Window) -> Vec<(&'static str, Significance)> {
        let observed = window.analysis.measures.values();
        self.values()
            .into_iter()
            .map(|(name, values)| {
                let k = Measures::NAMES
                    .iter()
                    .position(|n| *n == name)
                    .expect("a name of Measures::NAMES");
                let s = significance(observed[k], &values)
                    .expect("samples exist and measures are finite");
                (name, s)
            })
            .collect()
    }
}

/// Bytes [`line_bootstrap`] holds for `draws` samples: each sample's measures, collected and
/// then kept (an estimate for refusing a run before it starts).
pub fn line_bootstrap_memory(draws: usize) -> u64 {
    let per_sample =
        std::mem::size_of::<Result<Measures, RqaError>>() + std::mem::size_of::<Measures>();
    (draws as u64).saturating_mul(per_sample as u64)
}

/// The bootstrap band of the line measures of `windows` (equally long, analysed with
/// `conventions`): the histograms of diagonal, vertical and white lines of all windows pooled,
/// and `draws` samples each of a window's mean number of lines of each kind drawn with
/// replacement from them (the LOI left out of the pool and added to each sample where the
/// windows have it), each sample's measures computed as a window's are.
///
/// ```
/// use roadchaos_rqa::{Engine, Norm, Points, Profile, Progress, Settings, line_bootstrap, windowed_rqa};
/// let mut z = 0.3;
/// let x: Vec<f64> = (0..3000).map(|_| { z = 4.0 * z * (1.0 - z); z }).collect();
/// let p = Points::delay_embedding(&x, 2, 1).unwrap();
/// let s = Settings::new(Norm::Euclidean, 0.05, Profile::Paper);
/// let windows = windowed_rqa(&p, &s, 500, 250, Engine::MatrixFree, &Progress::new()).unwrap();
/// let band = line_bootstrap(&windows, &s.conventions, 200, 1).unwrap();
/// let (name, det) = band.significance(&windows[3])[0];
/// assert_eq!(name, "DET");
/// assert!(det.p_two_sided > 0.01); // a stationary map: no window leaves the band
/// ```
pub fn line_bootstrap(
    windows: &[Window],
    conventions: &Conventions,
    draws: usize,
    seed: u64,
) -> Result<LineBootstrap, RqaError> {
    let Some(first) = windows.first() else {
        return Err(RqaError::NoWindows);
    };
    if draws == 0 {
        return Err(RqaError::NoDraws);
    }
    let len = first.analysis.histograms.diagonal.len();
    let loi_line = first.analysis.histograms.loi_line;
    let mut pool = Histograms::new(len - 1);
    for w in windows {
        let h = &w.analysis.histograms;
        for (pooled, own) in [
            (&mut pool.diagonal, &h.diagonal),
            (&mut pool.vertical, &h.vertical),
            (&mut pool.white, &h.white),
        ] {
            if own.len() != len {
                return Err(RqaError::WindowsDiffer {
                    first: len - 1,
                    other: own.len() - 1,
                });
            }
            for (p, c) in pooled.iter_mut().zip(own) {
                *p += c;
            }
        }
    }
    if loi_line {
        pool.diagonal[len - 1] -= windows.len() as u64;
    }
    let per_window =
        |h: &[u64]| (h.iter().sum::<u64>() as f64 / windows.len() as f64).round() as u64;
    let lines = [
        per_window(&pool.diagonal),
        per_window(&pool.vertical),
        per_window(&pool.white),
    ];
    let indices: Vec<usize> = (0..draws).collect();
    let samples = map_in_order(&indices, |&i| -> Result<Measures, RqaError> {
        let s = seed_of(seed, i);
        let mut h = Histograms::new(len - 1);
        h.diagonal = resample(&pool.diagonal, lines[0], seed_of(s, 0))?;
        h.vertical = resample(&pool.vertical, lines[1], seed_of(s, 1))?;
        h.white = resample(&pool.white, lines[2], seed_of(s, 2))?;
        if loi_line {
            h.diagonal[len - 1] += 1;
            h.loi_line = true;
        }
        // RR and TREND are no line statistics: the window's counts do not enter the line measures
        Ok(Measures::from_histograms(&h, 0, 1, 0.0, conventions))
    });
    Ok(LineBootstrap {
        seed,
        lines,
        loi_line,
        samples: samples.into_iter().collect::<Result<_, _>>()?,
    })
}
