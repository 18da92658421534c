//! CSV tables built in memory, in one fixed format so that a run is byte-for-byte reproducible
//! and `pandas.read_csv(path)` reads it as it is: a header of column names (units in brackets),
//! floats as `{:.10e}`, integers as integers, categories as labels, missing values as empty
//! cells (never a sentinel number). A table holding a NaN or an infinite float is refused when
//! it is written ([`Csv::write`]): where a value does not exist the cell is empty and a column
//! says why.

use std::fmt::Write as _;
use std::path::Path;

use crate::write_atomic;

/// One cell of a row.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Cell<'a> {
    /// A real number, written as `{:.10e}`; it must be finite for the table to be written
    /// ([`Cell::Missing`] where it does not exist).
    Float(f64),
    /// A real number written in the shortest form that reads back to the same bits (`{:e}`):
    /// for the intermediate files whose numbers a later step computes with (a tile's escape
    /// times); it must be finite too.
    Exact(f64),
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

/// One column of a [`Csv`] typed as `pandas.read_csv` reads it ([`Csv::columns`]).
#[derive(Debug, Clone, PartialEq)]
pub enum Column {
    /// Every cell an integer.
    Int(Vec<i64>),
    /// Numbers with their full precision (not the text's ten decimals), NaN in an empty cell;
    /// a column of integers with an empty cell is one too, as pandas reads it.
    Float(Vec<f64>),
    /// Labels (a category, a name), `None` in an empty cell.
    Label(Vec<Option<String>>),
}

/// A CSV table: the header, then rows.
#[derive(Debug, Clone)]
pub struct Csv {
    text: String,
    header: Vec<String>,
    rows: usize,
    /// The first cell holding a non-finite float: its line in the file (the header is line 1),
    /// its column's name and its value.
    non_finite: Option<(usize, usize, f64)>,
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
            header: header.iter().map(|h| h.to_string()).collect(),
            rows: 0,
            non_finite: None,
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
        assert_eq!(cells.len(), self.header.len(), "CSV row length");
        let mut values = Vec::with_capacity(cells.len());
        for (i, c) in cells.iter().enumerate() {
            if i > 0 {
                self.text.push(',');
            }
            match *c {
                Cell::Float(v) | Cell::Exact(v) => {
                    let _ = match *c {
                        Cell::Exact(_) => write!(self.text, "{v:e}"),
                        _ => write!(self.text, "{v:.10e}"),
                    };
                    if !v.is_finite() && self.non_finite.is_none() {
                        self.non_finite = Some((self.rows + 2, i, v));
                    }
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

    /// The column headers.
    pub fn header(&self) -> &[String] {
        &self.header
    }

    /// The table as columns, each typed as `pandas.read_csv` reads the text (integers, numbers,
    /// labels) but with every number's full precision: the same table in memory as on disk,
    /// for callers that hand tables on without a file (the Python package).
    pub fn columns(&self) -> Vec<Column> {
        let mut tokens: Vec<Vec<&str>> = vec![Vec::with_capacity(self.rows); self.header.len()];
        for line in self.text.lines().skip(1) {
            for (c, token) in line.split(',').enumerate() {
                tokens[c].push(token);
            }
        }
        tokens
            .iter()
            .enumerate()
            .map(|(c, cells)| {
                let given = cells.iter().filter(|t| !t.is_empty());
                if given.clone().all(|t| t.parse::<i64>().is_ok()) {
                    if cells.iter().all(|t| !t.is_empty()) {
                        return Column::Int(cells.iter().map(|t| t.parse().unwrap_or(0)).collect());
                    }
                } else if !given.clone().all(|t| t.parse::<f64>().is_ok()) {
                    return Column::Label(
                        cells
                            .iter()
                            .map(|t| (!t.is_empty()).then(|| (*t).to_owned()))
                            .collect(),
                    );
                }
                Column::Float((0..cells.len()).map(|r| self.values[r][c]).collect())
            })
            .collect()
    }

    /// The table's text.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// The first non-finite float of the table as an error naming the file's line and the
    /// column; `Ok` when every float is finite.
    pub fn check_finite(&self) -> Result<(), String> {
        match self.non_finite {
            None => Ok(()),
            Some((line, column, v)) => Err(format!(
                "line {line}, column {:?}: {v} is not a finite number (where a value does not exist the cell must be empty)",
                self.header[column]
            )),
        }
    }

    /// Writes the table atomically; refused, writing nothing, if a float is not finite
    /// ([`Csv::check_finite`]).
    pub fn write(&self, path: &Path) -> Result<(), String> {
        self.check_finite()
            .map_err(|e| format!("{}: {e}", path.display()))?;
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

    #[test]
    fn columns_are_typed_as_pandas_reads_them_with_full_precision() {
        let mut c = Csv::new(&["x [m]", "n", "class", "k", "t [s]"]);
        let third = 1.0 / 3.0;
        c.cells(&[
            Cell::Float(third),
            Cell::Int(3),
            Cell::Label("periodic"),
            Cell::Int(1),
            Cell::Missing,
        ]);
        c.cells(&[
            Cell::Float(2.0),
            Cell::Int(-4),
            Cell::Missing,
            Cell::Missing,
            Cell::Float(0.5),
        ]);
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        let columns = c.columns();
        assert_eq!(columns[0], Column::Float(vec![third, 2.0]));
        assert_eq!(columns[1], Column::Int(vec![3, -4]));
        assert_eq!(
            columns[2],
            Column::Label(vec![Some("periodic".into()), None])
        );
        // an integer column with an empty cell reads as numbers with NaN, as in pandas
        assert!(matches!(&columns[3], Column::Float(v) if bits(v) == bits(&[1.0, f64::NAN])));
        assert!(matches!(&columns[4], Column::Float(v) if bits(v) == bits(&[f64::NAN, 0.5])));
        assert_eq!(c.header()[2], "class");
    }

    #[test]
    fn a_non_finite_float_is_refused_at_write_time_naming_line_and_column() {
        let dir = std::env::temp_dir().join(format!("roadchaos-csv-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("t.csv");
        let mut c = Csv::new(&["x [m]", "lyapunov [1/time]"]);
        c.row(&[1.0, 2.0]);
        c.cells(&[Cell::Float(1.0), Cell::Missing]);
        assert_eq!(c.check_finite(), Ok(()));
        c.write(&path).unwrap();
        c.row(&[3.0, f64::NAN]);
        c.row(&[f64::INFINITY, 1.0]);
        let err = c.write(&dir.join("u.csv")).unwrap_err();
        assert!(
            err.contains("line 4, column \"lyapunov [1/time]\": NaN"),
            "{err}"
        );
        assert!(!dir.join("u.csv").exists());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
