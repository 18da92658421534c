//! Writing files: every output of a run planned and checked before the work starts, staged
//! beside its target, and made visible together at the end ([`Outputs`]).
//!
//! - A regular file (or a path that does not exist yet) is replaced atomically: the bytes go to
//!   a temporary file in the target's folder (`tempfile`), are synced, and the temporary file is
//!   renamed over the target (`persist`). Readers see the old file or the new one, never a part.
//! - A symbolic link is followed (up to 40 links) and its target replaced; the link stays a link.
//! - A FIFO, a character or block device, and `-` (standard output) are written through, never
//!   renamed over: `--output /dev/null` and `--output >(gzip > x)` work as they do for `cat`.
//! - No target is touched until [`Outputs::commit`]: a run that fails before it leaves no file
//!   and no folder it created behind (the staged temporary files, hidden `.name.*.tmp` files in
//!   the targets' folders, are removed when the [`Outputs`] is dropped).

mod error;
mod paths;

use std::fs;
use std::io::Write as _;
use std::path::{Path, PathBuf};

pub use error::OutputError;
use paths::{Key, file_key, is_socket, normalise, parent_of, resolve_links};

/// One planned output: its name for messages, where it goes, what is staged for it.
#[derive(Debug)]
struct Planned {
    flag: String,
    shown: PathBuf,
    sink: Sink,
    key: Key,
    staged: Option<Staged>,
}

/// Where an output's bytes go.
#[derive(Debug, Clone)]
enum Sink {
    Stdout,
    /// A FIFO or a device: opened for writing at commit.
    Through(PathBuf),
    /// A regular file, or a new one: a temporary file renamed over it.
    Replace {
        target: PathBuf,
        existed: bool,
        /// Folders to create, outermost first.
        missing: Vec<PathBuf>,
    },
}

#[derive(Debug)]
enum Staged {
    Temp(tempfile::NamedTempFile),
    Bytes(Vec<u8>),
}

/// A handle on a planned output.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct OutputId(usize);

/// The outputs of one run (see the module's documentation).
///
/// ```
/// use roadchaos_files::Outputs;
/// let dir = tempfile::tempdir().unwrap();
/// let mut outputs = Outputs::new();
/// let csv = outputs.plan("--out", &dir.path().join("new/run.csv")).unwrap();
/// let json = outputs.plan("--out", &dir.path().join("new/run.json")).unwrap();
/// // a second output on the same path is refused before any work
/// assert!(outputs.plan("--histograms", &dir.path().join("new/./run.csv")).is_err());
/// outputs.write(csv, b"x\n1\n").unwrap();
/// outputs.write(json, b"{}\n").unwrap();
/// assert!(!dir.path().join("new/run.csv").exists()); // not visible before the commit
/// outputs.commit().unwrap();
/// assert_eq!(std::fs::read(dir.path().join("new/run.csv")).unwrap(), b"x\n1\n");
/// ```
#[derive(Debug, Default)]
pub struct Outputs {
    planned: Vec<Planned>,
    inputs: Vec<Key>,
    created: Vec<PathBuf>,
}

impl Outputs {
    /// No outputs yet.
    pub fn new() -> Self {
        Self::default()
    }

    /// Records an input of the run: no output may be the same file.
    pub fn input(&mut self, path: &Path) {
        if let Some(k) = fs::metadata(path).ok().as_ref().and_then(file_key) {
            self.inputs.push(k);
        }
    }

    /// Plans an output (`-` is standard output), checking now that it can be written: not
    /// empty, not a folder, its folder creatable and writable, not an input, not another output.
    pub fn plan(&mut self, flag: &str, path: &Path) -> Result<OutputId, OutputError> {
        let err_flag = || flag.to_owned();
        if path.as_os_str().is_empty() {
            return Err(OutputError::Empty { flag: err_flag() });
        }
        let (sink, key) = if path.as_os_str() == "-" {
            (Sink::Stdout, Key::Stdout)
        } else {
            let target = resolve_links(flag, path)?;
            match fs::metadata(&target) {
                Ok(m) if m.is_dir() => {
                    return Err(OutputError::IsFolder {
                        flag: err_flag(),
                        path: path.into(),
                    });
                }
                Ok(m) if m.is_file() => {
                    let key = file_key(&m).unwrap_or_else(|| Key::Path(normalise(&target)));
                    self.probe(flag, path, &parent_of(&target))?;
                    (
                        Sink::Replace {
                            target,
                            existed: true,
                            missing: Vec::new(),
                        },
                        key,
                    )
                }
                Ok(m) => {
                    if is_socket(&m) {
                        return Err(OutputError::Unusable {
                            flag: err_flag(),
                            path: path.into(),
                            why: "is a socket".into(),
                        });
                    }
                    let key = file_key(&m).unwrap_or_else(|| Key::Path(normalise(&target)));
                    (Sink::Through(target), key)
                }
                Err(_) => {
                    let mut missing = Vec::new();
                    let mut dir = parent_of(&target);
                    loop {
                        match fs::metadata(&dir) {
                            Ok(m) if m.is_dir() => break,
                            Ok(_) => {
                                return Err(OutputError::NotWritable {
                                    flag: err_flag(),
                                    path: path.into(),
                                    folder: dir,
                                    reason: std::io::Error::other("not a folder"),
                                });
                            }
                            Err(_) => {
                                missing.push(dir.clone());
                                match dir.parent() {
                                    Some(p) if !p.as_os_str().is_empty() => dir = p.into(),
                                    _ => {
                                        dir = PathBuf::from(".");
                                    }
                                }
                            }
                        }
                    }
                    self.probe(flag, path, &dir)?;
                    missing.reverse();
                    let key = Key::Path(normalise(&target));
                    (
                        Sink::Replace {
                            target,
                            existed: false,
                            missing,
                        },
                        key,
                    )
                }
            }
        };
        if self.inputs.contains(&key) {
            return Err(OutputError::SameAsInput {
                flag: err_flag(),
                path: path.into(),
            });
        }
        if let Some(other) = self.planned.iter().find(|p| p.key == key) {
            return Err(OutputError::SameAsOther {
                flag: err_flag(),
                path: path.into(),
                other: format!("{} {}", other.flag, other.shown.display()),
            });
        }
        self.planned.push(Planned {
            flag: flag.into(),
            shown: path.into(),
            sink,
            key,
            staged: None,
        });
        Ok(OutputId(self.planned.len() - 1))
    }

    /// Plans the file `name` in the folder `dir` that an option names (`--out DIR`): standard
    /// output (`-`) cannot take a folder of files.
    pub fn plan_in_folder(
        &mut self,
        flag: &str,
        dir: &Path,
        name: &str,
    ) -> Result<OutputId, OutputError> {
        if dir.as_os_str().is_empty() {
            return Err(OutputError::Empty { flag: flag.into() });
        }
        if dir.as_os_str() == "-" {
            return Err(OutputError::StdoutFolder { flag: flag.into() });
        }
        self.plan(flag, &dir.join(name))
    }

    /// Plans an SVG output: a regular file (or a new one) is named `*.svg`; standard output,
    /// FIFOs and devices take any name.
    pub fn plan_svg(&mut self, flag: &str, path: &Path) -> Result<OutputId, OutputError> {
        let stream = path.as_os_str() == "-"
            || fs::metadata(path).is_ok_and(|m| !m.is_file() && !m.is_dir());
        let svg = path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("svg"));
        // the path's own checks first: an input or another output is named as such
        let id = self.plan(flag, path)?;
        if !(stream || svg) {
            self.planned.pop();
            return Err(OutputError::Extension {
                flag: flag.into(),
                path: path.into(),
                format: "SVG",
                extension: "svg",
            });
        }
        Ok(id)
    }

    /// Plans the JSON sidecar of the table planned at `table` (its path with the extension
    /// `json`), or none where the table is not a regular file: standard output (`-`), a FIFO, a
    /// device (`--out /dev/null` makes no `/dev/null.json`). A sidecar lives beside its table
    /// or nowhere.
    pub fn plan_sidecar(
        &mut self,
        flag: &str,
        table: &Path,
    ) -> Result<Option<OutputId>, OutputError> {
        let regular = table.as_os_str() != "-"
            && fs::metadata(table).map_or(true, |m| m.is_file() || m.is_dir());
        if !regular {
            return Ok(None);
        }
        let sidecar = table.with_extension("json");
        if sidecar == table {
            return Err(OutputError::SameAsOther {
                flag: flag.into(),
                path: table.into(),
                other: "its own JSON sidecar (the table's name with .json): name the table *.csv"
                    .into(),
            });
        }
        self.plan(&format!("the sidecar of {flag}"), &sidecar)
            .map(Some)
    }

    /// Checks that a file can be made in `folder`, by making one and removing it.
    fn probe(&self, flag: &str, path: &Path, folder: &Path) -> Result<(), OutputError> {
        tempfile::Builder::new()
            .prefix(".roadchaos-probe")
            .tempfile_in(folder)
            .map(drop)
            .map_err(|reason| OutputError::NotWritable {
                flag: flag.into(),
                path: path.into(),
                folder: folder.into(),
                reason,
            })
    }

    /// Stages the bytes of a planned output (a temporary file beside a regular target, synced;
    /// kept in memory for standard output, FIFOs and devices). Nothing is visible until
    /// [`commit`](Self::commit).
    pub fn write(&mut self, id: OutputId, bytes: &[u8]) -> Result<(), OutputError> {
        let sink = self.planned[id.0].sink.clone();
        let staged = match sink {
            Sink::Stdout | Sink::Through(_) => Staged::Bytes(bytes.to_vec()),
            Sink::Replace {
                target, missing, ..
            } => {
                let fail = |reason| OutputError::Write {
                    path: target.clone(),
                    reason,
                };
                for dir in &missing {
                    match fs::create_dir(dir) {
                        Ok(()) => self.created.push(dir.clone()),
                        // made meanwhile by another process (the tasks of a job array writing
                        // into one folder): theirs, not ours to remove on failure
                        Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists && dir.is_dir() => {
                        }
                        Err(e) => return Err(fail(e)),
                    }
                }
                let name = target
                    .file_name()
                    .map(|n| n.to_string_lossy().into_owned())
                    .unwrap_or_default();
                let prefix = format!(".{name}.");
                let mut b = tempfile::Builder::new();
                b.prefix(&prefix).rand_bytes(STAGED_RANDOM).suffix(".tmp");
                #[cfg(unix)]
                {
                    use std::os::unix::fs::PermissionsExt;
                    // what File::create gives (0666 less the umask), not tempfile's 0600
                    b.permissions(fs::Permissions::from_mode(0o666));
                }
                let mut f = b.tempfile_in(parent_of(&target)).map_err(fail)?;
                f.write_all(bytes).map_err(fail)?;
                f.as_file().sync_all().map_err(fail)?;
                Staged::Temp(f)
            }
        };
        self.planned[id.0].staged = Some(staged);
        Ok(())
    }

    /// Makes every staged output visible, in the order planned: renames the temporary files
    /// over their targets (keeping an old file's permissions), writes the rest through. A
    /// planned output that was never written is an error of the caller's (a panic in debug
    /// builds), skipped otherwise. If a rename fails, the outputs this commit created are
    /// removed again.
    pub fn commit(mut self) -> Result<(), OutputError> {
        let planned = std::mem::take(&mut self.planned);
        let mut made: Vec<PathBuf> = Vec::new();
        let result = (|| {
            for p in planned {
                debug_assert!(
                    p.staged.is_some(),
                    "{} {} planned, never written",
                    p.flag,
                    p.shown.display()
                );
                let Some(staged) = p.staged else { continue };
                match (p.sink, staged) {
                    (
                        Sink::Replace {
                            target, existed, ..
                        },
                        Staged::Temp(f),
                    ) => {
                        if existed && let Ok(m) = fs::metadata(&target) {
                            let _ = f.as_file().set_permissions(m.permissions());
                        }
                        f.persist(&target).map_err(|e| OutputError::Write {
                            path: target.clone(),
                            reason: e.error,
                        })?;
                        remove_staged_copies(&target);
                        if !existed {
                            made.push(target);
                        }
                    }
                    (Sink::Through(path), Staged::Bytes(b)) => {
                        let fail = |reason| OutputError::Write {
                            path: path.clone(),
                            reason,
                        };
                        let mut f = fs::OpenOptions::new()
                            .write(true)
                            .open(&path)
                            .map_err(fail)?;
                        f.write_all(&b).map_err(fail)?;
                        f.flush().map_err(fail)?;
                    }
                    (Sink::Stdout, Staged::Bytes(b)) => {
                        let fail = |reason| OutputError::Write {
                            path: "standard output".into(),
                            reason,
                        };
                        let mut out = std::io::stdout().lock();
                        out.write_all(&b).map_err(fail)?;
                        out.flush().map_err(fail)?;
                    }
                    _ => unreachable!("staged as the sink requires"),
                }
            }
            Ok(())
        })();
        match result {
            Ok(()) => {
                self.created.clear();
                Ok(())
            }
            Err(e) => {
                for path in made {
                    let _ = fs::remove_file(path);
                }
                Err(e)
            }
        }
    }
}

impl Drop for Outputs {
    /// Staged temporary files remove themselves; the folders this run created, if still empty,
    /// go too.
    fn drop(&mut self) {
        self.planned.clear();
        for dir in self.created.iter().rev() {
            let _ = fs::remove_dir(dir);
        }
    }
}

/// The random characters of a staged copy's name (`.NAME.XXXXXXXX.tmp`; copies of earlier
/// versions have six).
const STAGED_RANDOM: usize = 8;

/// Removes the hidden staged copies of `target` (`.NAME.XXXXXXXX.tmp` beside it, not those of
/// `NAME.json`) that a run killed
/// while writing left behind. [`Outputs::commit`] calls it once `target` itself is in place, so
/// that a rerun leaves the folder as an uninterrupted run does; a run writing the same file at
/// the same moment loses its staged copy and fails with a write error, never in silence.
pub fn remove_staged_copies(target: &Path) {
    let (Some(name), Ok(entries)) = (target.file_name(), fs::read_dir(parent_of(target))) else {
        return;
    };
    let prefix = format!(".{}.", name.to_string_lossy());
    for e in entries.flatten() {
        let staged = e.file_name();
        let staged = staged.to_string_lossy();
        let copy = staged
            .strip_prefix(&prefix)
            .and_then(|rest| rest.strip_suffix(".tmp"))
            .is_some_and(|random| {
                random.len() >= 6 && random.chars().all(|c| c.is_ascii_alphanumeric())
            });
        if copy {
            let _ = fs::remove_file(e.path());
        }
    }
}

/// Writes one file at once: [`Outputs`] with one output (atomic for regular files, links
/// followed, FIFOs and devices written through).
pub fn write_atomic(path: &Path, contents: &[u8]) -> Result<(), String> {
    let mut o = Outputs::new();
    let id = o.plan("output", path).map_err(|e| e.to_string())?;
    o.write(id, contents).map_err(|e| e.to_string())?;
    o.commit().map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests;
