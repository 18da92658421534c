//! The input series of `roadchaos rqa` and `roadchaos invariants`: the file, the columns that
//! form the points or the one column embedded with delay coordinates (`embedding`: given or
//! `auto`), the rows kept and the reader's options, checked before the file is read.

mod embedding;

use std::io::Read as _;
use std::path::{Path, PathBuf};

use clap::{Args, ValueEnum};
use roadchaos_files::{Delimiter, ReadOptions, TableError, read_data};
use roadchaos_rqa::{Norm, Points};
use serde_json::{Value, json};

pub use embedding::{Choice, Series, embed};

use crate::error::{CliError, table_error};

/// Norms on the command line.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum NormArg {
    /// √Σ d².
    Euclidean,
    /// max |d| (supremum; `max` is accepted too).
    #[value(alias = "max")]
    Maximum,
    /// Σ |d| (taxicab).
    Manhattan,
}

impl NormArg {
    /// The library's norm.
    pub fn norm(self) -> Norm {
        match self {
            NormArg::Euclidean => Norm::Euclidean,
            NormArg::Maximum => Norm::Maximum,
            NormArg::Manhattan => Norm::Manhattan,
        }
    }
}

/// Where the points come from.
#[derive(Debug, Args)]
pub struct SeriesArgs {
    /// Input file ("-" reads standard input): a text table (CSV, semicolons, tabs or spaces), a
    /// NumPy .npy array (1-D, or 2-D with one point per row), or either gzip-compressed;
    /// recognised by its bytes, not its name.
    pub input: PathBuf,
    /// Columns (1-based, comma-separated) that form the phase-space points.
    #[arg(long, value_delimiter = ',', conflicts_with = "column")]
    pub columns: Option<Vec<usize>>,
    /// One column (1-based) to embed with time-delay coordinates.
    #[arg(long)]
    pub column: Option<usize>,
    /// Embedding dimension m (with --column), or `auto`: the first dimension with at most 1 %
    /// false nearest neighbours (Kennel et al. 1992) up to 10, searched on the first 4000
    /// samples. The JSON records the fractions.
    #[arg(long, default_value_t = Choice::Value(1), requires = "column", conflicts_with = "columns")]
    pub dim: Choice,
    /// Embedding delay τ in samples (with --column), or `auto`: the first minimum of the auto
    /// mutual information above its noise floor (16 bins, lags up to a tenth of the series, at
    /// most 200), else the first lag where the autocorrelation falls to 1/e (a map's: 1). The
    /// JSON records both curves and the rule that chose.
    #[arg(long, default_value_t = Choice::Value(1), requires = "column", conflicts_with = "columns")]
    pub delay: Choice,
    /// Skip this many data rows (a transient).
    #[arg(long, default_value_t = 0)]
    pub skip: usize,
    /// Use at most this many data rows after --skip.
    #[arg(long)]
    pub limit: Option<usize>,
    /// Field delimiter: comma, semicolon, tab or whitespace (default: detected on the first
    /// line: a tab, else a semicolon, else a comma, else runs of spaces).
    #[arg(long)]
    pub delimiter: Option<Delimiter>,
    /// Numbers are written with a decimal comma (`0,5`); the delimiter is then not a comma.
    #[arg(long)]
    pub decimal_comma: bool,
}

impl SeriesArgs {
    /// The options' own consistency, before the file is read.
    pub fn check(&self) -> Result<(), CliError> {
        if self.decimal_comma && self.delimiter == Some(Delimiter::Comma) {
            return Err(CliError::usage(
                "--decimal-comma with --delimiter comma: the comma cannot be both",
            ));
        }
        let given = |c: Choice| match c {
            Choice::Value(v) => v,
            Choice::Auto => 1,
        };
        let (dim, delay) = (given(self.dim), given(self.delay));
        if self.column.is_some() && (dim == 0 || delay == 0) {
            return Err(CliError::usage(format!(
                "--dim {} --delay {}: both must be >= 1 (or auto)",
                self.dim, self.delay
            )));
        }
        if dim
            .checked_sub(1)
            .and_then(|m| m.checked_mul(delay))
            .is_none()
        {
            return Err(CliError::usage(format!(
                "--dim {} --delay {}: the embedding window (m - 1) tau overflows",
                self.dim, self.delay
            )));
        }
        Ok(())
    }

    /// The reader's options.
    fn read_options(&self) -> ReadOptions {
        ReadOptions {
            delimiter: self.delimiter,
            decimal_comma: self.decimal_comma,
            skip: self.skip,
            limit: self.limit,
        }
    }

    /// The scalar series behind the points, where there is one (the --column embedded, or a
    /// one-column input taken as it is: `m = 1`, `τ = 1`), the points, and for --column the
    /// record of the embedding (chosen with `auto`).
    pub fn series_and_points(
        &self,
        file: &str,
        bytes: &[u8],
    ) -> Result<(Option<Series>, Points, Option<Value>), CliError> {
        self.embedded(file, bytes, self.dim, self.delay)
    }

    /// [`series_and_points`](Self::series_and_points) with this dimension and delay.
    pub fn embedded(
        &self,
        file: &str,
        bytes: &[u8],
        dim: Choice,
        delay: Choice,
    ) -> Result<(Option<Series>, Points, Option<Value>), CliError> {
        if self.limit == Some(0) {
            return Err(CliError::usage(
                "--limit 0: at least one data row is needed",
            ));
        }
        let table = read_data(bytes, &self.read_options()).map_err(|e| match e {
            TableError::NoData { .. } if self.skip > 0 => CliError::usage(format!(
                "--skip {}: {file} has no data rows after the first {}",
                self.skip, self.skip
            )),
            e => table_error(file, &e),
        })?;
        let width = table.columns.len();
        let pick = |c: usize| -> Result<Vec<f64>, CliError> {
            if c == 0 || c > width {
                return Err(CliError::usage(format!(
                    "column {c} does not exist ({file} has {width} column{}; columns count from 1)",
                    if width == 1 { "" } else { "s" }
                )));
            }
            Ok(table.columns[c - 1].clone())
        };
        let mut record = None;
        let series = match (&self.columns, self.column) {
            (None, Some(c)) => {
                let (series, chosen) = embed(pick(c)?, c, dim, delay)?;
                record = Some(chosen);
                Some(series)
            }
            (None, None) if width == 1 => Some(Series {
                values: pick(1)?,
                dim: 1,
                delay: 1,
            }),
            _ => None,
        };
        let points = match (&self.columns, &series) {
            (Some(cols), _) => {
                Points::from_columns(cols.iter().map(|&c| pick(c)).collect::<Result<_, _>>()?)
            }
            (None, Some(x)) => Points::delay_embedding(&x.values, x.dim, x.delay),
            (None, None) => Points::from_columns((1..=width).map(pick).collect::<Result<_, _>>()?),
        };
        Ok((series, points?, record))
    }
}

/// The bytes of an input (`-`: standard input), and its name for messages.
pub fn read_input(path: &Path) -> Result<(Vec<u8>, String), CliError> {
    if path.as_os_str() == "-" {
        let mut b = Vec::new();
        std::io::stdin()
            .read_to_end(&mut b)
            .map_err(|e| CliError::input(format!("standard input: {e}")))?;
        return Ok((b, "standard input".into()));
    }
    let file = path.display().to_string();
    let b = std::fs::read(path).map_err(|e| CliError::input(format!("{file}: {e}")))?;
    Ok((b, file))
}

/// What a result records of an input: its path, size and SHA-256.
pub fn input_json(path: &Path, bytes: &[u8]) -> Value {
    json!({
        "path": path.display().to_string(),
        "bytes": bytes.len(),
        "sha256": roadchaos_files::sha256_hex(bytes),
    })
}
