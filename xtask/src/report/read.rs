//! Reading what the items wrote: sidecars as JSON, tables through the one table reader.

use std::path::Path;

use roadchaos_files::read_written;
use serde_json::Value;

/// The JSON a file of the run holds; `None` if it is absent or not JSON.
pub(crate) fn read(dir: &Path, rel: &str) -> Option<Value> {
    serde_json::from_str(&std::fs::read_to_string(dir.join(rel)).ok()?).ok()
}

/// The rows of a CSV file the items wrote as numbers (read by the one table reader, its header
/// skipped; labels and empty cells as NaN); `None` if it is absent or not a table.
pub(crate) fn rows(dir: &Path, rel: &str) -> Option<Vec<Vec<f64>>> {
    let bytes = std::fs::read(dir.join(rel)).ok()?;
    let records = read_written(&bytes).ok()?;
    Some(
        records
            .rows
            .iter()
            .map(|r| {
                r.cells
                    .iter()
                    .map(|v| v.parse().unwrap_or(f64::NAN))
                    .collect()
            })
            .collect(),
    )
}

/// The cells of a CSV file the items wrote, as text (labels kept), its header skipped.
pub(crate) fn cells(dir: &Path, rel: &str) -> Option<Vec<Vec<String>>> {
    let bytes = std::fs::read(dir.join(rel)).ok()?;
    let records = read_written(&bytes).ok()?;
    Some(records.rows.iter().map(|r| r.cells.clone()).collect())
}

/// The relative difference of `ours` from `paper`, in per cent, signed (`—` for a paper value 0).
pub(crate) fn rel(ours: f64, paper: f64) -> String {
    if paper == 0.0 {
        "—".into()
    } else {
        format!("{:+.1} %", 100.0 * (ours - paper) / paper)
    }
}
