//! Why a table could not be read: every variant names the file's line and column.

/// Why a table could not be read. Lines and columns are the file's own, 1-based.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum TableError {
    /// Bytes that are not UTF-8.
    #[error("line {line}, byte {column}: not UTF-8 text (save the file as UTF-8)")]
    NotUtf8 {
        /// Line.
        line: usize,
        /// Byte within the line.
        column: usize,
    },
    /// A UTF-16 byte-order mark.
    #[error("the file is UTF-16 text (it starts with a UTF-16 byte-order mark): save it as UTF-8")]
    Utf16,
    /// A row of another width than the first.
    #[error("line {line}: {found} fields, the {what} has {expected}{hint}")]
    Width {
        /// Line.
        line: usize,
        /// Fields found.
        found: usize,
        /// Fields expected.
        expected: usize,
        /// `header` or `first row`.
        what: &'static str,
        /// A hint, or empty.
        hint: &'static str,
    },
    /// A cell that is a missing-value token.
    #[error(
        "line {line}, column {column}: {value:?} is a missing value; every cell must be a number (fill it or remove the row)"
    )]
    Missing {
        /// Line.
        line: usize,
        /// Column.
        column: usize,
        /// The cell.
        value: String,
    },
    /// A cell that is a non-finite number.
    #[error("line {line}, column {column}: {value:?} is not a finite number")]
    NonFinite {
        /// Line.
        line: usize,
        /// Column.
        column: usize,
        /// The cell.
        value: String,
    },
    /// A cell that is not a number.
    #[error("line {line}, column {column}: {value:?} is not a number{hint}")]
    NotANumber {
        /// Line.
        line: usize,
        /// Column.
        column: usize,
        /// The cell.
        value: String,
        /// A hint, or empty.
        hint: &'static str,
    },
    /// Comma-separated integers: maybe decimal commas.
    #[error(
        "line {line}: {value:?} is ambiguous: comma-separated integers with no header may be numbers with a decimal comma; give --decimal-comma if they are, or --delimiter comma if the columns are integers"
    )]
    DecimalComma {
        /// Line.
        line: usize,
        /// The line's text.
        value: String,
    },
    /// Decimal commas declared with a comma as the delimiter.
    #[error("--decimal-comma cannot be used with the comma as the delimiter")]
    CommaConflict,
    /// A quoted field that spans lines, or quotes that do not close.
    #[error("line {line}: {message}")]
    Syntax {
        /// Line.
        line: usize,
        /// What the CSV parser said.
        message: String,
    },
    /// No data rows (after the skipped ones).
    #[error("no data rows{after}")]
    NoData {
        /// ` after skipping N` or empty.
        after: String,
    },
    /// Gzip-compressed bytes that do not inflate (truncated or damaged).
    #[error("the gzip data is damaged or truncated: {message}")]
    Gzip {
        /// What the decoder said.
        message: String,
    },
    /// A `.npy` file whose header or data cannot be read.
    #[error("not a readable NumPy .npy array: {message}")]
    Npy {
        /// What the reader said.
        message: String,
    },
    /// An array of more than two dimensions, or with no columns.
    #[error(
        "a NumPy array of shape {shape:?}: give a 1-D array (one column) or a 2-D array (n, k) of n points"
    )]
    ArrayShape {
        /// The array's shape.
        shape: Vec<u64>,
    },
    /// An array of a non-numeric dtype (strings, complex numbers, dates, records, objects).
    #[error("a NumPy array of dtype {dtype}: give floats or integers")]
    ArrayDtype {
        /// NumPy's description of the dtype.
        dtype: String,
    },
    /// An element that is NaN or infinite.
    #[error("array element {index} = {value} is not a finite number")]
    ArrayNonFinite {
        /// The element's NumPy index, `[i]` or `[i, j]`, counted from 0.
        index: String,
        /// The value.
        value: String,
    },
    /// A 64-bit integer element beyond ±2^53, which has no exact `f64`.
    #[error("array element {index} = {value} has no exact 64-bit float (|value| > 2^53)")]
    ArrayInexactInteger {
        /// The element's NumPy index, `[i]` or `[i, j]`, counted from 0.
        index: String,
        /// The value.
        value: String,
    },
    /// A text-table option (delimiter, decimal comma) given for a binary array.
    #[error("{option} was given, but the input is a NumPy array, not a text table")]
    TextOption {
        /// The option, in words.
        option: &'static str,
    },
}
