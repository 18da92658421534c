//! The one error of the outputs.

use std::path::PathBuf;

/// Why an output cannot be written, naming the option and the path.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum OutputError {
    /// An empty path.
    #[error("{flag}: the path is empty")]
    Empty {
        /// The option (`--output`, `--out`, …).
        flag: String,
    },
    /// Standard output (`-`) where a folder of several files is asked for.
    #[error("{flag} -: names a folder of several files here; standard output takes one file")]
    StdoutFolder {
        /// The option.
        flag: String,
    },
    /// A file name whose extension does not match the format written.
    #[error(
        "{flag} {path}: the file is {format}; name it *.{extension} (or - for standard output)"
    )]
    Extension {
        /// The option.
        flag: String,
        /// The path.
        path: PathBuf,
        /// The format written.
        format: &'static str,
        /// The extension it takes.
        extension: &'static str,
    },
    /// The path is a folder.
    #[error("{flag} {path}: is a folder, not a file")]
    IsFolder {
        /// The option.
        flag: String,
        /// The path.
        path: PathBuf,
    },
    /// A socket, or a link that cannot be resolved.
    #[error("{flag} {path}: {why}")]
    Unusable {
        /// The option.
        flag: String,
        /// The path.
        path: PathBuf,
        /// What is wrong.
        why: String,
    },
    /// The folder cannot take the file.
    #[error("{flag} {path}: cannot write into {folder}: {reason}")]
    NotWritable {
        /// The option.
        flag: String,
        /// The path.
        path: PathBuf,
        /// The folder that was tried.
        folder: PathBuf,
        /// The system's reason.
        reason: std::io::Error,
    },
    /// The output is one of the run's inputs.
    #[error("{flag} {path}: is an input of this run; it would be overwritten")]
    SameAsInput {
        /// The option.
        flag: String,
        /// The path.
        path: PathBuf,
    },
    /// Two outputs of one run are the same file.
    #[error("{flag} {path}: is the same file as {other}")]
    SameAsOther {
        /// The option.
        flag: String,
        /// The path.
        path: PathBuf,
        /// The other option.
        other: String,
    },
    /// Writing failed (a full disk, an I/O error).
    #[error("cannot write {path}: {reason}")]
    Write {
        /// The path.
        path: PathBuf,
        /// The system's reason.
        reason: std::io::Error,
    },
}
