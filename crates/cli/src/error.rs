//! What went wrong, as the exit code tells it: every failure of a subcommand is a [`CliError`]
//! of one [`Failure`] kind (docs/reliability.md lists them).

use std::fmt;

use roadchaos_escape::ExperimentError;
use roadchaos_files::{OutputError, TableError};
use roadchaos_rqa::RqaError;

/// The kinds of failure, each with its exit code.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Failure {
    /// The computation itself failed (an integration that did not converge): exit 1.
    Compute = 1,
    /// An argument is wrong (clap's own usage errors exit 2 as well): exit 2.
    Usage = 2,
    /// An input file cannot be read or is not a valid table: exit 3.
    Input = 3,
    /// An output cannot be written, checked before the work or failing while writing: exit 4.
    Output = 4,
    /// The output folder holds results of other settings, or another process is writing the
    /// same tile: exit 5.
    Conflict = 5,
    /// A signal (SIGINT, SIGTERM, SIGHUP) cut the run short; nothing was written: exit 130.
    Interrupted = 130,
}

/// A failure with its message (the message names the option, the value, the file's line).
#[derive(Debug)]
pub struct CliError {
    /// The kind, hence the exit code.
    pub kind: Failure,
    /// What to tell the user.
    pub message: String,
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl CliError {
    fn of(kind: Failure, message: impl fmt::Display) -> Self {
        Self {
            kind,
            message: readable_numbers(&message.to_string()),
        }
    }
    /// A wrong argument.
    pub fn usage(message: impl fmt::Display) -> Self {
        Self::of(Failure::Usage, message)
    }
    /// A bad input file.
    pub fn input(message: impl fmt::Display) -> Self {
        Self::of(Failure::Input, message)
    }
    /// An output that cannot be written.
    pub fn output(message: impl fmt::Display) -> Self {
        Self::of(Failure::Output, message)
    }
    /// Results of other settings, or a tile in use.
    pub fn conflict(message: impl fmt::Display) -> Self {
        Self::of(Failure::Conflict, message)
    }
    /// A failed computation.
    pub fn compute(message: impl fmt::Display) -> Self {
        Self::of(Failure::Compute, message)
    }
    /// A run a signal cut short.
    pub fn interrupted() -> Self {
        Self::of(
            Failure::Interrupted,
            "interrupted by a signal: the run stopped and wrote nothing",
        )
    }
}

impl From<OutputError> for CliError {
    fn from(e: OutputError) -> Self {
        match e {
            OutputError::StdoutFolder { .. } | OutputError::Extension { .. } => Self::usage(e),
            _ => Self::output(e),
        }
    }
}

/// Digits a number written out in full may have before [`readable_numbers`] writes it in
/// exponent notation (`f64`'s `Display` writes `1e300` as 301 digits).
const LONGEST_NUMBER: usize = 24;

/// `message` with every number of more than [`LONGEST_NUMBER`] characters (digits, a sign, a
/// point), or below 10⁻⁵ written out (`0.00000…`), in exponent notation, the shortest that
/// reads back as the same `f64`.
fn readable_numbers(message: &str) -> String {
    let is_part = |c: char| c.is_ascii_digit() || c == '.';
    let mut out = String::with_capacity(message.len());
    let mut rest = message;
    while let Some(start) = rest.find(|c: char| c.is_ascii_digit()) {
        let len = rest[start..]
            .find(|c: char| !is_part(c))
            .unwrap_or(rest.len() - start);
        let token = &rest[start..start + len];
        out.push_str(&rest[..start]);
        match token.parse::<f64>() {
            Ok(v) if len > LONGEST_NUMBER || token.starts_with("0.00000") => {
                out.push_str(&format!("{v:e}"))
            }
            _ => out.push_str(token),
        }
        rest = &rest[start + len..];
    }
    out.push_str(rest);
    out
}

/// An input table's error, prefixed with the file's name.
pub fn table_error(file: &str, e: &TableError) -> CliError {
    CliError::input(format!("{file}: {e}"))
}

impl From<ExperimentError> for CliError {
    fn from(e: ExperimentError) -> Self {
        match e {
            ExperimentError::Ode(_) | ExperimentError::Chaos(_) => Self::compute(e),
            _ => Self::usage(e),
        }
    }
}

impl From<RqaError> for CliError {
    fn from(e: RqaError) -> Self {
        match e {
            RqaError::BadThreshold { .. }
            | RqaError::BadRecurrenceRate { .. }
            | RqaError::BadMinLength { .. }
            | RqaError::BadEmbedding { .. }
            | RqaError::EmbeddingOverflow { .. }
            | RqaError::TheilerTooWide { .. }
            | RqaError::BadWindow { .. }
            | RqaError::BadScalingRegion { .. }
            | RqaError::BadScalingRule { .. }
            | RqaError::BadSamplingInterval { .. }
            | RqaError::BadDimensions { .. }
            | RqaError::BadGrid { .. }
            | RqaError::NetworkTooLarge { .. }
            | RqaError::TooManyLines { .. } => Self::usage(e),
            _ => Self::input(e),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::readable_numbers;

    #[test]
    fn long_numbers_are_written_with_an_exponent_and_others_kept() {
        let huge = format!("waviness {}, got {} and {}", 1e300, -1e-300, 0.25);
        assert_eq!(
            readable_numbers(&huge),
            "waviness 1e300, got -1e-300 and 0.25"
        );
        assert_eq!(readable_numbers("--rtol 0.00000000000001"), "--rtol 1e-14");
        assert_eq!(readable_numbers("0.0001 and 0.00001"), "0.0001 and 0.00001");
        let kept = "line 12, column 3: 18446744073709551615 > 4.5";
        assert_eq!(readable_numbers(kept), kept);
        assert_eq!(
            readable_numbers("tile-0000-of-0002.csv"),
            "tile-0000-of-0002.csv"
        );
    }
}
