//! The one error of this crate: where in the model file and what is wrong.

/// A model file that does not describe an oscillator, at a line and column of the file (both
/// from 1; the column in characters).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("line {line}, column {column}: {message}")]
pub struct ModelFileError {
    /// The line, from 1.
    pub line: usize,
    /// The column, from 1.
    pub column: usize,
    /// What is wrong.
    pub message: String,
}

impl ModelFileError {
    /// The error at byte `offset` of the file `text`.
    pub fn at(text: &str, offset: usize, message: impl Into<String>) -> Self {
        let (line, column) = roadchaos_expr::line_column(text, offset);
        Self {
            line,
            column,
            message: message.into(),
        }
    }
}
