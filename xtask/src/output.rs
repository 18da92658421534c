//! Files: atomic writes (a temporary file in the same folder, then a rename) and CSV text in a
//! fixed float format, so that a run is byte-for-byte reproducible.

use std::fmt::Write as _;
use std::path::Path;

pub use roadchaos_cli::io::write_atomic;

/// A CSV table built in memory: a header of column names with units, then rows of numbers in
/// `{:.10e}` format.
pub struct Csv {
    text: String,
    columns: usize,
    rows: usize,
    /// The values, kept for plotting.
    pub values: Vec<Vec<f64>>,
}

impl Csv {
    /// A table with these column headers (which must not contain commas).
    #[track_caller]
    pub fn new(header: &[&str]) -> Self {
        assert!(
            header.iter().all(|h| !h.contains(',')),
            "CSV header with a comma: {header:?}"
        );
        let mut text = header.join(",");
        text.push('\n');
        Self {
            text,
            columns: header.len(),
            rows: 0,
            values: Vec::new(),
        }
    }

    /// Appends one row; its length must match the header.
    pub fn row(&mut self, values: &[f64]) {
        assert_eq!(values.len(), self.columns, "CSV row length");
        for (i, v) in values.iter().enumerate() {
            if i > 0 {
                self.text.push(',');
            }
            let _ = write!(self.text, "{v:.10e}");
        }
        self.text.push('\n');
        self.rows += 1;
        self.values.push(values.to_vec());
    }

    /// Number of data rows.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Writes the table atomically.
    pub fn write(&self, path: &Path) -> Result<(), String> {
        write_atomic(path, self.text.as_bytes())
    }
}
