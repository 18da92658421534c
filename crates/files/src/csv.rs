//! CSV tables built in memory, in one fixed format so that a run is byte-for-byte reproducible
//! and `pandas.read_csv(path)` reads it as it is: a header of column names (units in brackets),
//! floats as `{:.10e}`, integers as integers, categories as labels, missing values as empty
//! cells (never a sentinel number).

use std::fmt::Write as _;
use std::path::Path;

use crate::write_atomic;

/// One cell of a row.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Cell<'a> {
    /// A real number, written as `{:.10e}` (`NaN` and `inf` as pandas reads them).
    Float(f64),
    /// An integer.
    Int(i64),
    /// A category's label (no commas, quotes or line breaks).
    Label(&'a str),
    /// No value (an empty cell, which pandas reads as NaN).
    Missing,
}

impl From<f64> for Cell<'_> {
    fn from(v: f64) -> Self {
        Cell::Float(v)
    }
}

impl From<Option<f64>> for Cell<'_> {
    fn from(v: Option<f64>) -> Self {
        v.map_or(Cell::Missing, Cell::Float)
    }
}

impl<'a> From<&'a str> for Cell<'a> {
    fn from(v: &'a str) -> Self {
        Cell::Label(v)
    }
}

/// A CSV table: the header, then rows.
#[derive(Debug, Clone)]
pub struct Csv {
    text: String,
    columns: usize,
    rows: usize,
    /// The values of every row as numbers (labels and missing cells as NaN), kept for plots.
    pub values: Vec<Vec<f64>>,
}

impl Csv {
    /// A table with these column headers (which must not contain commas or quotes).
    #[track_caller]
    pub fn new(header: &[&str]) -> Self {
        assert!(
            header.iter().all(|h| !h.contains([',', '"', '\n'])),
            "CSV header with a comma or quote: {header:?}"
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

    /// Appends a row of floats; its length must match the header.
    #[track_caller]
    pub fn row(&mut self, values: &[f64]) {
        let cells: Vec<Cell> = values.iter().map(|&v| Cell::Float(v)).collect();
        self.cells(&cells);
    }

    /// Appends a row of typed cells; its length must match the header.
    #[track_caller]
    pub fn cells(&mut self, cells: &[Cell]) {
        assert_eq!(cells.len(), self.columns, "CSV row length");
        let mut values = Vec::with_capacity(cells.len());
        for (i, c) in cells.iter().enumerate() {
            if i > 0 {
                self.text.push(',');
            }
            match *c {
                Cell::Float(v) => {
                    let _ = write!(self.text, "{v:.10e}");
                    values.push(v);
                }
                Cell::Int(v) => {
                    let _ = write!(self.text, "{v}");
                    values.push(v as f64);
                }
                Cell::Label(s) => {
                    assert!(!s.contains([',', '"', '\n']), "CSV label {s:?}");
                    self.text.push_str(s);
                    values.push(f64::NAN);
                }
                Cell::Missing => values.push(f64::NAN),
            }
        }
        self.text.push('\n');
        self.rows += 1;
        self.values.push(values);
    }

    /// Number of data rows.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// The table's text.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// Writes the table atomically.
    pub fn write(&self, path: &Path) -> Result<(), String> {
        write_atomic(path, self.text.as_bytes())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn typed_cells() {
        let mut c = Csv::new(&["x [m]", "n", "class", "t [s]"]);
        c.cells(&[
            Cell::Float(0.5),
            Cell::Int(3),
            Cell::Label("periodic"),
            Cell::Missing,
        ]);
        c.row(&[1.0, 2.0, f64::NAN, f64::INFINITY]);
        assert_eq!(
            c.text(),
            "x [m],n,class,t [s]\n5.0000000000e-1,3,periodic,\n1.0000000000e0,2.0000000000e0,NaN,inf\n"
        );
        assert_eq!(c.rows(), 2);
        assert!(c.values[0][2].is_nan() && c.values[0][1].to_bits() == 3.0f64.to_bits());
    }
}
