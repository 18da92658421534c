//! `roadchaos rqa … --window W --step S --confidence DRAWS`: the confidence band of windowed RQA
//! (the numbers come from `roadchaos_rqa::line_bootstrap`).

use roadchaos_rqa::surrogates::QUANTILE_LEVELS;
use roadchaos_rqa::{Conventions, LineBootstrap, Window, line_bootstrap};
use serde_json::{Map, Value, json};

use crate::error::CliError;

/// The band of `windows` from `draws` bootstrap samples drawn from `seed`.
pub fn run(
    windows: &[Window],
    conventions: &Conventions,
    draws: usize,
    seed: u64,
) -> Result<LineBootstrap, CliError> {
    Ok(line_bootstrap(windows, conventions, draws, seed)?)
}

/// The `confidence` section of the windows' JSON: the method, the samples and every line
/// measure's band (mean, std, quantiles).
pub fn to_json(band: &LineBootstrap, draws: usize) -> Value {
    let bands: Map<String, Value> = band
        .bands()
        .into_iter()
        .map(|(name, b)| {
            (
                name.to_owned(),
                json!({ "mean": b.mean, "std": b.std, "quantiles": b.quantiles }),
            )
        })
        .collect();
    json!({
        "method": "bootstrap of the line lengths of all windows pooled (Marwan et al. 2013): each sample a window's mean number of diagonal, vertical and white lines drawn with replacement",
        "draws": draws,
        "seed": band.seed,
        "lines_per_sample": { "diagonal": band.lines[0], "vertical": band.lines[1], "white": band.lines[2] },
        "loi_line_in_each_sample": band.loi_line,
        "quantile_levels": QUANTILE_LEVELS,
        "bands": bands,
    })
}

/// Each window's two-sided rank p-value of every line measure against the band, as JSON.
pub fn window_json(band: &LineBootstrap, window: &Window) -> Value {
    let p: Map<String, Value> = band
        .significance(window)
        .into_iter()
        .map(|(name, s)| (name.to_owned(), json!(s.p_two_sided)))
        .collect();
    Value::Object(p)
}

/// The CSV columns a band adds to each window's row: `<measure>_p_two_sided`.
pub fn csv_header(band: &LineBootstrap) -> Vec<String> {
    band.values()
        .into_iter()
        .map(|(name, _)| format!("{name}_p_two_sided"))
        .collect()
}

/// A window's cells of [`csv_header`].
pub fn csv_cells(band: &LineBootstrap, window: &Window) -> Vec<String> {
    band.significance(window)
        .into_iter()
        .map(|(_, s)| format!("{}", s.p_two_sided))
        .collect()
}
