//! The lock that keeps two processes off one tile, and the removal of what an unfinished run
//! staged.

use std::fs;
use std::path::PathBuf;

use super::Tile;
use crate::error::CliError;

/// An exclusive lock on a tile (an OS file lock on a hidden lock file, released when the
/// process ends, however it ends). Dropping it removes the lock file, and the folders that
/// taking the lock created (the output folder and any missing above it) where nothing else was
/// put there.
pub struct TileLock {
    _file: fs::File,
    path: PathBuf,
    /// Innermost first.
    created: Vec<PathBuf>,
}

impl TileLock {
    /// Takes the tile's lock, or says which file another process holds.
    pub fn acquire(tile: &Tile) -> Result<Self, CliError> {
        let path = tile.lock_path();
        let created: Vec<PathBuf> = tile
            .out
            .ancestors()
            .filter(|d| !d.as_os_str().is_empty())
            .take_while(|d| !d.exists())
            .map(PathBuf::from)
            .collect();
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
                for target in [tile.csv_path(), tile.sidecar_path()] {
                    roadchaos_files::remove_staged_copies(&target);
                }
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

impl Drop for TileLock {
    fn drop(&mut self) {
        let _ = fs::remove_file(&self.path);
        for dir in &self.created {
            if fs::remove_dir(dir).is_err() {
                break;
            }
        }
    }
}
