//! The lock that keeps two processes off one tile, and the removal of what an unfinished run
//! staged.

use std::fs;
use std::path::{Path, PathBuf};

use super::Tile;
use crate::error::CliError;

/// An exclusive lock on a tile (an OS file lock on a hidden lock file, released when the
/// process ends, however it ends). Dropping it removes the lock file, and the output folder if
/// taking the lock created it and nothing else was put there.
pub struct TileLock {
    _file: fs::File,
    path: PathBuf,
    created: Option<PathBuf>,
}

impl TileLock {
    /// Takes the tile's lock, or says which file another process holds.
    pub fn acquire(tile: &Tile) -> Result<Self, CliError> {
        let path = tile.lock_path();
        let created = (!tile.out.exists()).then(|| tile.out.clone());
        fs::create_dir_all(&tile.out)
            .map_err(|e| CliError::output(format!("--out {}: {e}", tile.out.display())))?;
        let f = fs::OpenOptions::new()
            .create(true)
            .truncate(false)
            .write(true)
            .open(&path)
            .map_err(|e| CliError::output(format!("{}: {e}", path.display())))?;
        match f.try_lock() {
            Ok(()) => {
                // a holder killed while staging its files left them behind: only a holder of
                // this lock writes them, so they are stale now
                remove_staged(&tile.out, &[tile.csv_path(), tile.sidecar_path()]);
                Ok(Self {
                    _file: f,
                    path,
                    created,
                })
            }
            Err(fs::TryLockError::WouldBlock) => Err(CliError::conflict(format!(
                "tile {} of {} is being computed by another process (it holds {})",
                tile.index,
                tile.of,
                path.display()
            ))),
            Err(fs::TryLockError::Error(e)) => Err(CliError::output(format!(
                "{}: cannot lock: {e}",
                path.display()
            ))),
        }
    }
}

/// Removes the hidden staged copies (`.NAME.*.tmp`, see `roadchaos_files::Outputs`) of
/// `targets` from `dir`.
fn remove_staged(dir: &Path, targets: &[PathBuf]) {
    let Ok(entries) = fs::read_dir(dir) else {
        return;
    };
    let prefixes: Vec<String> = targets
        .iter()
        .filter_map(|t| t.file_name())
        .map(|n| format!(".{}.", n.to_string_lossy()))
        .collect();
    for e in entries.flatten() {
        let name = e.file_name();
        let name = name.to_string_lossy();
        if name.ends_with(".tmp") && prefixes.iter().any(|p| name.starts_with(p.as_str())) {
            let _ = fs::remove_file(e.path());
        }
    }
}

impl Drop for TileLock {
    fn drop(&mut self) {
        let _ = fs::remove_file(&self.path);
        if let Some(dir) = &self.created {
            let _ = fs::remove_dir(dir);
        }
    }
}
