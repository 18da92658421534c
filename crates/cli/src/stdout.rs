//! The one way a command writes to standard output: whole, flushed, and a failure to write
//! (a full disk behind a redirect, a closed descriptor) is an output error (exit 4), never a
//! panic and never a silent success. A reader that stops early (`| head`: a broken pipe) is not
//! an error: it has what it asked for.

use std::io::Write;

use crate::error::CliError;

/// Writes `bytes` to standard output and flushes it.
pub fn print(bytes: &[u8]) -> Result<(), CliError> {
    let mut out = std::io::stdout().lock();
    match out.write_all(bytes).and_then(|()| out.flush()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
            Err(CliError::output(format!("standard output: {e}")))
        }
        _ => Ok(()),
    }
}
