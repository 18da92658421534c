//! `roadchaos rqa` at several thresholds: every measure at each from one sweep over the pairs
//! (`roadchaos_rqa::rqa_thresholds`), the result as a table or JSON, and the fractions among
//! the measures (RR, DET, LAM) against ε as a figure.

use roadchaos_files::plot::{Axes, Series, svg};
use roadchaos_rqa::{
    Analysis, Points, Progress, Settings, Threshold, cross_rqa_thresholds, rqa_thresholds,
    thresholds_memory_estimate,
};

use super::args::Format;
use super::output::{Inputs, thresholds_csv, thresholds_json};
use crate::error::CliError;
use crate::limits::with_progress_bar;
use roadchaos_files::json_text;

/// Bytes a run of `thresholds` over an `rows × cols` matrix needs: the sweep's trackers and
/// histograms ([`thresholds_memory_estimate`]) and each threshold's analysis (three
/// histograms and the per-diagonal counts) with its part of the output.
pub(super) fn memory(rows: usize, cols: usize, thresholds: usize) -> u64 {
    let workers = rayon::current_num_threads();
    let n = rows.max(cols);
    let per_analysis = 8 * (3 * (n as u64 + 1) + (rows + cols) as u64) + 1024;
    thresholds_memory_estimate(n, thresholds, workers)
        .saturating_add(per_analysis.saturating_mul(thresholds as u64))
}

/// What a run at several thresholds gives: the result's text and, with `plot`, the figure.
pub(super) struct Curves {
    pub body: String,
    pub figure: Option<String>,
}

/// The analyses of `x` (against `y`: cross recurrence) at each of `thresholds`, written in
/// `format`; the figure of the measures against ε where `plot` asks for it.
pub(super) fn run(
    x: &Points,
    y: Option<&Points>,
    settings: &Settings,
    thresholds: &[Threshold],
    (format, plot): (Format, bool),
    inputs: Inputs,
) -> Result<Curves, CliError> {
    let progress = Progress::new();
    let (norm, conv) = (settings.norm, &settings.conventions);
    let analyses = with_progress_bar("RQA, all thresholds", &progress, || match y {
        None => rqa_thresholds(x, norm, conv, thresholds, &progress),
        Some(y) => cross_rqa_thresholds(x, y, norm, conv, thresholds, &progress),
    })??;
    let figure = plot.then(|| figure(&analyses)).transpose()?;
    let body = match format {
        Format::Json => json_text(&thresholds_json(&analyses, thresholds, settings, inputs)),
        Format::Csv => thresholds_csv(&analyses, thresholds),
    };
    Ok(Curves { body, figure })
}

/// RR, DET and LAM against ε, in ascending ε (a log axis where ε spans a decade or more).
fn figure(analyses: &[Analysis]) -> Result<String, CliError> {
    let mut by_eps: Vec<&Analysis> = analyses.iter().collect();
    by_eps.sort_by(|a, b| a.epsilon.total_cmp(&b.epsilon));
    by_eps.dedup_by(|a, b| a.epsilon.total_cmp(&b.epsilon).is_eq());
    let curve = |label, value: fn(&Analysis) -> f64| Series {
        label,
        points: by_eps.iter().map(|a| (a.epsilon, value(a))).collect(),
        dots: by_eps.len() < 3,
    };
    let series = [
        curve("RR", |a| a.measures.rr),
        curve("DET", |a| a.measures.det),
        curve("LAM", |a| a.measures.lam),
    ];
    let (lo, hi) = (by_eps[0].epsilon, by_eps[by_eps.len() - 1].epsilon);
    let axes = Axes {
        title: "RQA measures against the threshold ε",
        x: "threshold ε [units of the data]",
        y: "fraction [1]",
        log_x: lo > 0.0 && hi >= 10.0 * lo,
        log_y: false,
    };
    svg(&axes, &series).map_err(CliError::compute)
}
