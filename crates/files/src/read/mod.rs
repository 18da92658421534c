//! Reading tables: the one reader of the shells, on the `csv` crate, that never guesses in
//! silence.
//!
//! The rules, in order:
//! 1. The bytes must be UTF-8; a UTF-8 byte-order mark is stripped first (a UTF-16 one is an
//!    error). Line endings `\n`, `\r\n` and a lone `\r` all end a line.
//! 2. Empty lines and lines starting with `#` are skipped (they still count in line numbers).
//! 3. The delimiter is given, or detected on the first line that is read: a tab, else a
//!    semicolon, else a comma (unless decimal commas were declared), else runs of spaces.
//! 4. The first row is a header only when none of its cells is a number.
//! 5. Every row has the width of the first; every data cell is a finite number. A missing-value
//!    token (`NA`, `nan`, an empty cell, …) is an error naming its line and column, never a
//!    dropped row.
//! 6. Comma-separated integers with no header are ambiguous (`0,5` may be the number one half
//!    written with a decimal comma): the reader stops and asks for `--decimal-comma` or an
//!    explicit `--delimiter`.
//!
//! Line and column numbers in errors are the file's own, 1-based, counting skipped rows.

mod cells;
mod error;
mod lines;

use std::fmt;

use cells::{integer_literal, is_missing, looks_numeric, number};
pub use error::TableError;
use lines::{detect, lines, split};

/// How fields are separated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Delimiter {
    /// `,`
    Comma,
    /// `;`
    Semicolon,
    /// A tab.
    Tab,
    /// One or more spaces or tabs.
    Whitespace,
}

impl Delimiter {
    fn byte(self) -> u8 {
        match self {
            Self::Comma => b',',
            Self::Semicolon => b';',
            Self::Tab => b'\t',
            Self::Whitespace => b' ',
        }
    }
}

impl fmt::Display for Delimiter {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::Comma => "comma",
            Self::Semicolon => "semicolon",
            Self::Tab => "tab",
            Self::Whitespace => "whitespace",
        })
    }
}

impl std::str::FromStr for Delimiter {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "," | "comma" => Ok(Self::Comma),
            ";" | "semicolon" => Ok(Self::Semicolon),
            "\t" | "tab" | "\\t" => Ok(Self::Tab),
            " " | "whitespace" | "space" => Ok(Self::Whitespace),
            _ => Err(format!(
                "{s:?} is not a delimiter (comma, semicolon, tab, whitespace)"
            )),
        }
    }
}

/// Options of [`read_table`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ReadOptions {
    /// The delimiter, or `None` to detect it (rule 3).
    pub delimiter: Option<Delimiter>,
    /// Numbers are written with a decimal comma (`0,5`): the delimiter cannot be a comma.
    pub decimal_comma: bool,
    /// Data rows to skip (a transient); they are counted, not converted.
    pub skip: usize,
    /// Data rows to read after the skipped ones (`None`: all); reading stops there.
    pub limit: Option<usize>,
}

/// The rows of a table as text, with their line numbers: what every reader builds on.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Records {
    /// The delimiter used (given or detected).
    pub delimiter: Delimiter,
    /// The header's cells, if the first row had no number.
    pub header: Option<Vec<String>>,
    /// The data rows.
    pub rows: Vec<Record>,
}

/// One row.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Record {
    /// The file's line number, 1-based.
    pub line: usize,
    /// The cells, unquoted.
    pub cells: Vec<String>,
}

/// A numeric table: optional column names and the columns.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// Names from a header line, if the file had one.
    pub names: Option<Vec<String>>,
    /// The columns, each as long as the table.
    pub columns: Vec<Vec<f64>>,
    /// The file's line number of each row.
    pub lines: Vec<usize>,
}

/// The rows of a table as text (rules 1-4 and the width of rule 5). `header`: `Some(true)`
/// requires a header, `Some(false)` forbids one, `None` applies rule 4. `skip`/`limit` select
/// data rows as in [`ReadOptions`].
pub fn read_records(
    bytes: &[u8],
    options: &ReadOptions,
    header: Option<bool>,
) -> Result<Records, TableError> {
    if options.decimal_comma && options.delimiter == Some(Delimiter::Comma) {
        return Err(TableError::CommaConflict);
    }
    let lines = lines(bytes)?;
    let Some(&(_, first)) = lines.first() else {
        return Err(TableError::NoData {
            after: String::new(),
        });
    };
    let delimiter = options
        .delimiter
        .unwrap_or_else(|| detect(first, options.decimal_comma));
    let mut reader = csv::ReaderBuilder::new();
    reader
        .has_headers(false)
        .flexible(true)
        .delimiter(delimiter.byte())
        .buffer_capacity(1 << 10);
    let mut it = lines.iter();
    let mut head = None;
    let (l0, t0) = *it.next().expect("one line");
    let cells0 = split(l0, t0, delimiter, &mut reader)?;
    let is_header = match header {
        Some(h) => h,
        None => !cells0
            .iter()
            .any(|c| looks_numeric(c, options.decimal_comma)),
    };
    let mut pending = None;
    if is_header {
        head = Some(cells0);
    } else {
        pending = Some(Record {
            line: l0,
            cells: cells0,
        });
    }
    let width = head
        .as_ref()
        .or(pending.as_ref().map(|r| &r.cells))
        .map_or(0, Vec::len);
    let what = if head.is_some() {
        "header"
    } else {
        "first row"
    };
    let mut rows = Vec::new();
    let mut seen = 0usize;
    let mut check = |record: Record, rows: &mut Vec<Record>| -> Result<bool, TableError> {
        if record.cells.len() != width {
            let hint = if delimiter == Delimiter::Comma
                && record.cells.len() > width
                && record.cells.iter().all(|c| integer_literal(c))
            {
                " (numbers with a decimal comma? give --decimal-comma)"
            } else {
                ""
            };
            return Err(TableError::Width {
                line: record.line,
                found: record.cells.len(),
                expected: width,
                what,
                hint,
            });
        }
        seen += 1;
        if seen > options.skip {
            rows.push(record);
        }
        Ok(options.limit.is_some_and(|l| rows.len() >= l))
    };
    let mut done = false;
    if let Some(r) = pending {
        done = check(r, &mut rows)?;
    }
    if !done {
        for &(line, text) in it {
            let cells = split(line, text, delimiter, &mut reader)?;
            if check(Record { line, cells }, &mut rows)? {
                break;
            }
        }
    }
    if head.is_none()
        && delimiter == Delimiter::Comma
        && options.delimiter.is_none()
        && width > 1
        && rows
            .iter()
            .all(|r| r.cells.iter().all(|c| integer_literal(c)))
        && let Some(r) = rows.first()
    {
        return Err(TableError::DecimalComma {
            line: r.line,
            value: r.cells.join(","),
        });
    }
    if rows.is_empty() || options.limit == Some(0) {
        return Err(TableError::NoData {
            after: if options.skip > 0 {
                format!(" after skipping {}", options.skip)
            } else {
                String::new()
            },
        });
    }
    Ok(Records {
        delimiter,
        header: head,
        rows,
    })
}

/// Reads back a table the shells wrote ([`Csv`](crate::Csv)): comma-separated, with a header,
/// cells as text (labels and empty cells kept).
pub fn read_written(bytes: &[u8]) -> Result<Records, TableError> {
    let opts = ReadOptions {
        delimiter: Some(Delimiter::Comma),
        ..ReadOptions::default()
    };
    read_records(bytes, &opts, Some(true))
}

/// Reads a numeric table (every rule of this module): the columns as `f64`, the names from a
/// header, each row's line number.
///
/// ```
/// use roadchaos_files::{ReadOptions, read_table};
/// let t = read_table(b"\xEF\xBB\xBFt;y\r0;1,5\r1;2,5\r", &ReadOptions {
///     decimal_comma: true,
///     ..ReadOptions::default()
/// })
/// .unwrap();
/// assert_eq!(t.names, Some(vec!["t".into(), "y".into()]));
/// assert_eq!(t.columns, vec![vec![0.0, 1.0], vec![1.5, 2.5]]);
/// assert_eq!(t.lines, vec![2, 3]);
/// let e = read_table(b"y\n0.5\nNA\n", &ReadOptions::default()).unwrap_err();
/// assert_eq!(e.to_string(), "line 3, column 1: \"NA\" is a missing value; every cell must be a number (fill it or remove the row)");
/// ```
pub fn read_table(bytes: &[u8], options: &ReadOptions) -> Result<Table, TableError> {
    let records = read_records(bytes, options, None)?;
    let width = records.rows[0].cells.len();
    let mut columns = vec![Vec::with_capacity(records.rows.len()); width];
    let mut lines = Vec::with_capacity(records.rows.len());
    let comma_in_cells = |c: &str| c.contains(',') && !options.decimal_comma;
    for r in &records.rows {
        for (k, cell) in r.cells.iter().enumerate() {
            let at = |value: &str| (r.line, k + 1, value.to_owned());
            match number(cell, options.decimal_comma) {
                Some(v) => columns[k].push(v),
                None if is_missing(cell) => {
                    let (line, column, value) = at(cell);
                    return Err(TableError::Missing {
                        line,
                        column,
                        value,
                    });
                }
                None if looks_numeric(cell, options.decimal_comma) => {
                    let (line, column, value) = at(cell);
                    return Err(TableError::NonFinite {
                        line,
                        column,
                        value,
                    });
                }
                None => {
                    let (line, column, value) = at(cell);
                    return Err(TableError::NotANumber {
                        line,
                        column,
                        hint: if comma_in_cells(cell) {
                            " (a decimal comma? give --decimal-comma)"
                        } else if records.header.is_none() && r.line == records.rows[0].line {
                            " (a header row must have no number in it)"
                        } else {
                            ""
                        },
                        value,
                    });
                }
            }
        }
        lines.push(r.line);
    }
    Ok(Table {
        names: records.header,
        columns,
        lines,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(text: &str) -> Result<Table, TableError> {
        read_table(text.as_bytes(), &ReadOptions::default())
    }

    #[test]
    fn headers_comments_and_delimiters() {
        let t = read("# comment\nt, y\n0, 1.5\n1, 2.5\n").unwrap();
        assert_eq!(t.names, Some(vec!["t".to_string(), "y".to_string()]));
        assert_eq!(t.columns, vec![vec![0.0, 1.0], vec![1.5, 2.5]]);
        assert_eq!(t.lines, vec![3, 4]);
        let t = read("1 2\n3   4\n").unwrap();
        assert_eq!(t.names, None);
        assert_eq!(t.columns[1], vec![2.0, 4.0]);
        let t = read("a\tb\n1.5\t2\n").unwrap();
        assert_eq!(t.columns, vec![vec![1.5], vec![2.0]]);
        let t = read("\"a\",\"b\"\n\"1.5\",2.25\n").unwrap();
        assert_eq!(t.columns, vec![vec![1.5], vec![2.25]]);
    }

    #[test]
    fn line_endings_and_bom() {
        for text in [
            "t,y\r1,2.5\r3,4.5\r",
            "t,y\r\n1,2.5\r\n3,4.5",
            "\u{feff}t,y\n1,2.5\n3,4.5\n",
        ] {
            let t = read(text).unwrap();
            assert_eq!(t.names.as_ref().unwrap()[0], "t", "{text:?}");
            assert_eq!(t.columns, vec![vec![1.0, 3.0], vec![2.5, 4.5]], "{text:?}");
            assert_eq!(t.lines, vec![2, 3]);
        }
        // a blank line counts: the error is on the file's line 4
        let e = read("t,y\r\n1,2.5\r\n\r\n3\r\n").unwrap_err();
        assert!(
            e.to_string()
                .starts_with("line 4: 1 fields, the header has 2"),
            "{e}"
        );
        assert_eq!(
            read_table(b"\xFF\xFEt\0", &ReadOptions::default()),
            Err(TableError::Utf16)
        );
        assert_eq!(
            read_table(b"t\n1\n2\xC3\x28\n", &ReadOptions::default()),
            Err(TableError::NotUtf8 { line: 3, column: 2 })
        );
    }

    #[test]
    fn never_a_silent_guess() {
        // one column of decimal commas is not two integer columns
        assert!(matches!(
            read("0,5\n1,25\n"),
            Err(TableError::DecimalComma { line: 1, .. })
        ));
        let e = read("y\n0,5\n").unwrap_err();
        assert!(e.to_string().contains("--decimal-comma"), "{e}");
        let opts = ReadOptions {
            decimal_comma: true,
            ..ReadOptions::default()
        };
        let t = read_table(b"0,5\n1,25\n", &opts).unwrap();
        assert_eq!(t.columns, vec![vec![0.5, 1.25]]);
        // integer columns, said explicitly
        let opts = ReadOptions {
            delimiter: Some(Delimiter::Comma),
            ..ReadOptions::default()
        };
        assert_eq!(read_table(b"0,5\n1,25\n", &opts).unwrap().columns.len(), 2);
        // a first row with a number is data, and then its text cell is an error
        let e = read("t,1.5\n2,3\n").unwrap_err();
        assert_eq!(
            e.to_string(),
            "line 1, column 1: \"t\" is not a number (a header row must have no number in it)"
        );
        // missing values are errors with the file's line and column
        for (text, line, column) in [
            ("y,z\n1,2\n3,NA\n", 3, 2),
            ("y,z\n1,\n", 2, 2),
            ("y\n#c\n\nnan\n", 4, 1),
        ] {
            match read(text) {
                Err(TableError::Missing {
                    line: l, column: c, ..
                }) => assert_eq!((l, c), (line, column), "{text:?}"),
                other => panic!("{text:?}: {other:?}"),
            }
        }
        assert!(matches!(
            read("y\ninf\n"),
            Err(TableError::NonFinite { line: 2, .. })
        ));
        assert!(matches!(
            read("y\n1e999\n"),
            Err(TableError::NonFinite { line: 2, .. })
        ));
        assert!(matches!(
            read("y\n\"1\n2\"\n"),
            Err(TableError::Syntax { line: 2, .. })
        ));
        assert!(matches!(read("a b\n"), Err(TableError::NoData { .. })));
    }

    #[test]
    fn skip_and_limit_count_file_lines() {
        let opts = ReadOptions {
            skip: 2,
            limit: Some(2),
            ..ReadOptions::default()
        };
        let t = read_table(b"y\n0\n1\n2\n3\nNA\n", &opts).unwrap();
        assert_eq!(t.columns, vec![vec![2.0, 3.0]]);
        assert_eq!(t.lines, vec![4, 5]);
        let opts = ReadOptions {
            skip: 1,
            ..ReadOptions::default()
        };
        let e = read_table(b"y\n0\n1\nx\n", &opts).unwrap_err();
        assert!(e.to_string().starts_with("line 4, column 1"), "{e}");
        let opts = ReadOptions {
            skip: usize::MAX,
            limit: Some(usize::MAX),
            ..ReadOptions::default()
        };
        assert!(matches!(
            read_table(b"y\n0\n", &opts),
            Err(TableError::NoData { .. })
        ));
    }
}

#[cfg(test)]
mod properties {
    use super::*;
    use proptest::prelude::*;

    fn options() -> impl Strategy<Value = ReadOptions> {
        (
            prop::option::of(prop_oneof![
                Just(Delimiter::Comma),
                Just(Delimiter::Semicolon),
                Just(Delimiter::Tab),
                Just(Delimiter::Whitespace)
            ]),
            any::<bool>(),
            any::<usize>(),
            prop::option::of(any::<usize>()),
        )
            .prop_map(|(delimiter, decimal_comma, skip, limit)| ReadOptions {
                delimiter,
                decimal_comma,
                skip: skip % 8,
                limit: limit.map(|l| if l % 3 == 0 { l } else { l % 8 }),
            })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(2000))]

        /// Random bytes never panic the reader, and what it accepts is a rectangle of finite
        /// numbers with a line number per row, increasing.
        #[test]
        fn random_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..200), opts in options()) {
            if let Ok(t) = read_table(&bytes, &opts) {
                let rows = t.lines.len();
                prop_assert!(rows > 0);
                prop_assert!(t.columns.iter().all(|c| c.len() == rows && c.iter().all(|v| v.is_finite())));
                prop_assert!(t.lines.windows(2).all(|w| w[0] < w[1]));
            }
        }

        /// Table-like text (digits, separators, quotes, line breaks, tokens) never panics it.
        #[test]
        fn table_like_text_never_panics(
            parts in prop::collection::vec(prop_oneof![
                Just("0".to_string()), Just("1.5".to_string()), Just("-2e3".to_string()),
                Just(",".to_string()), Just(";".to_string()), Just("\t".to_string()), Just(" ".to_string()),
                Just("\n".to_string()), Just("\r".to_string()), Just("\r\n".to_string()), Just("\"".to_string()),
                Just("NA".to_string()), Just("nan".to_string()), Just("inf".to_string()), Just("#".to_string()),
                Just("x".to_string()), Just("\u{feff}".to_string()), Just("0,5".to_string()),
            ], 0..60),
            opts in options(),
        ) {
            let text: String = parts.concat();
            let _ = read_table(text.as_bytes(), &opts);
        }
    }
}
