//! `roadchaos invariants`: the largest Lyapunov exponent (Rosenstein, Kantz) and the
//! correlation dimension and entropy of a measured series — its options (`args`) and its run:
//! read → check → estimate → write.

mod args;

pub use args::InvariantsArgs;

use roadchaos_files::{Outputs, correlation_table, divergence_table, invariants_json, json_text};
use roadchaos_rqa::{Embedded, Progress, invariants};
use serde_json::json;

use crate::error::CliError;
use crate::limits::with_progress_bar;
use crate::series::{input_json, read_input};

/// Runs `roadchaos invariants`: checks the options and the output paths, reads and embeds the
/// input, estimates (with a progress bar on a terminal) and writes every output at the end.
pub fn run(args: &InvariantsArgs) -> Result<(), CliError> {
    let settings = args.settings()?;
    let mut outputs = Outputs::new();
    if args.series.input.as_os_str() != "-" {
        outputs.input(&args.series.input);
    }
    let stdout = std::path::Path::new("-");
    let result = outputs.plan("--output", args.output.as_deref().unwrap_or(stdout))?;
    let mut plan = |flag: &str, path: Option<&std::path::PathBuf>| {
        path.map(|p| outputs.plan(flag, p)).transpose()
    };
    let curves = plan("--curves", args.curves.as_ref())?;
    let sums = plan("--sums", args.sums.as_ref())?;
    let (bytes, file) = read_input(&args.series.input)?;
    let (series, points, embedding) = args.series.series_and_points(&file, &bytes)?;
    let input = input_json(&args.series.input, &bytes);
    drop(bytes);
    let embedded = series.as_ref().map(|s| Embedded {
        series: &s.values,
        delay: s.delay,
    });
    let progress = Progress::new();
    let found = with_progress_bar("invariants", &progress, || {
        invariants(&points, embedded, &settings, &progress)
    })??;
    let mut summary = json!({
        "program": crate::provenance::program(),
        "input": input,
        "points": points.len(),
        "coordinates": points.dims(),
    });
    if let Some(e) = embedding {
        summary["embedding"] = e;
    }
    let estimates = invariants_json(&found, settings.dt, &settings.rule);
    for (k, v) in estimates.as_object().into_iter().flatten() {
        summary[k] = v.clone();
    }
    let text = json_text(&summary);
    outputs.write(result, text.as_bytes())?;
    if let (Some(id), Some(t)) = (curves, divergence_table(&found, settings.dt)) {
        t.check_finite().map_err(CliError::compute)?;
        outputs.write(id, t.text().as_bytes())?;
    }
    if let (Some(id), Some(t)) = (sums, correlation_table(&found)) {
        t.check_finite().map_err(CliError::compute)?;
        outputs.write(id, t.text().as_bytes())?;
    }
    outputs.commit()?;
    Ok(())
}
