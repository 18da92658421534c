//! What a path is: its links followed, its absolute normal form, its folder, what makes two
//! paths one file.

use std::fs;
use std::path::{Component, Path, PathBuf};

use super::OutputError;

/// What makes two paths the same file: the device and inode of an existing file, or the
/// normalised absolute path of one still to be made.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(super) enum Key {
    Stdout,
    File(u64, u64),
    Path(PathBuf),
}

#[cfg(unix)]
pub(super) fn file_key(m: &fs::Metadata) -> Option<Key> {
    use std::os::unix::fs::MetadataExt;
    Some(Key::File(m.dev(), m.ino()))
}

#[cfg(not(unix))]
pub(super) fn file_key(_: &fs::Metadata) -> Option<Key> {
    None
}

/// Follows symbolic links from `path` to the path they end at (which may not exist).
pub(super) fn resolve_links(flag: &str, path: &Path) -> Result<PathBuf, OutputError> {
    let mut p = path.to_path_buf();
    for _ in 0..40 {
        match fs::symlink_metadata(&p) {
            Ok(m) if m.file_type().is_symlink() => {
                let link = fs::read_link(&p).map_err(|e| OutputError::Unusable {
                    flag: flag.into(),
                    path: path.into(),
                    why: format!("cannot read the link: {e}"),
                })?;
                p = match p.parent() {
                    Some(dir) if link.is_relative() => dir.join(link),
                    _ => link,
                };
            }
            _ => return Ok(p),
        }
    }
    Err(OutputError::Unusable {
        flag: flag.into(),
        path: path.into(),
        why: "too many levels of symbolic links".into(),
    })
}

/// The absolute, normalised form of a path that may not exist: its deepest existing ancestor
/// canonicalised, the rest appended with `.` and `..` resolved.
pub(super) fn normalise(path: &Path) -> PathBuf {
    let abs = if path.is_absolute() {
        path.to_path_buf()
    } else {
        std::env::current_dir().unwrap_or_default().join(path)
    };
    let mut clean = PathBuf::new();
    for c in abs.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => {
                clean.pop();
            }
            other => clean.push(other),
        }
    }
    let mut base = clean.clone();
    let mut rest = Vec::new();
    while !base.exists() {
        match base.file_name() {
            Some(name) => rest.push(name.to_owned()),
            None => break,
        }
        if !base.pop() {
            break;
        }
    }
    let mut out = fs::canonicalize(&base).unwrap_or(base);
    for name in rest.iter().rev() {
        out.push(name);
    }
    out
}

pub(super) fn parent_of(path: &Path) -> PathBuf {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

#[cfg(unix)]
pub(super) fn is_socket(m: &fs::Metadata) -> bool {
    use std::os::unix::fs::FileTypeExt;
    m.file_type().is_socket()
}

#[cfg(not(unix))]
pub(super) fn is_socket(_: &fs::Metadata) -> bool {
    false
}
