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
        self.plan(flag, &table.with_extension("json")).map(Some)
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
                b.prefix(&prefix).suffix(".tmp");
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

/// Removes the hidden staged copies of `target` (`.NAME.*.tmp` beside it) that a run killed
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
        if staged.starts_with(&prefix) && staged.ends_with(".tmp") {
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
mod tests {
    use super::*;

    fn leftovers(dir: &Path) -> Vec<String> {
        fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect()
    }

    #[test]
    fn replaces_and_leaves_no_temp() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("out.txt");
        write_atomic(&path, b"one").unwrap();
        write_atomic(&path, b"two").unwrap();
        assert_eq!(fs::read_to_string(&path).unwrap(), "two");
        assert_eq!(leftovers(dir.path()), vec!["out.txt".to_string()]);
    }

    #[cfg(unix)]
    #[test]
    fn links_are_followed_and_devices_written_through() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("target.txt");
        fs::write(&target, "old").unwrap();
        fs::set_permissions(&target, fs::Permissions::from_mode(0o640)).unwrap();
        let link = dir.path().join("link.txt");
        std::os::unix::fs::symlink("target.txt", &link).unwrap();
        write_atomic(&link, b"new").unwrap();
        assert!(
            fs::symlink_metadata(&link)
                .unwrap()
                .file_type()
                .is_symlink()
        );
        assert_eq!(fs::read_to_string(&target).unwrap(), "new");
        assert_eq!(
            fs::metadata(&target).unwrap().permissions().mode() & 0o777,
            0o640
        );
        // a dangling link makes its target
        let dangling = dir.path().join("dangling");
        std::os::unix::fs::symlink("made.txt", &dangling).unwrap();
        write_atomic(&dangling, b"x").unwrap();
        assert_eq!(
            fs::read_to_string(dir.path().join("made.txt")).unwrap(),
            "x"
        );
        // a character device is written through, not replaced
        write_atomic(Path::new("/dev/null"), b"discarded").unwrap();
        assert!(!fs::metadata("/dev/null").unwrap().is_file());
        // a FIFO is written through (a reader on the other end gets the bytes) and stays a FIFO
        let fifo = dir.path().join("pipe");
        let made = std::process::Command::new("mkfifo").arg(&fifo).status();
        if made.is_ok_and(|s| s.success()) {
            let reader = {
                let fifo = fifo.clone();
                std::thread::spawn(move || fs::read(fifo).unwrap())
            };
            write_atomic(&fifo, b"through the pipe").unwrap();
            assert_eq!(reader.join().unwrap(), b"through the pipe");
            use std::os::unix::fs::FileTypeExt;
            assert!(fs::symlink_metadata(&fifo).unwrap().file_type().is_fifo());
        }
        // a loop of links is an error
        let (a, b) = (dir.path().join("a"), dir.path().join("b"));
        std::os::unix::fs::symlink(&b, &a).unwrap();
        std::os::unix::fs::symlink(&a, &b).unwrap();
        assert!(
            write_atomic(&a, b"x")
                .unwrap_err()
                .contains("symbolic links")
        );
    }

    #[test]
    fn checks_before_the_work() {
        let dir = tempfile::tempdir().unwrap();
        let input = dir.path().join("in.csv");
        fs::write(&input, "1\n").unwrap();
        let mut o = Outputs::new();
        o.input(&input);
        assert!(matches!(
            o.plan("-o", Path::new("")),
            Err(OutputError::Empty { .. })
        ));
        assert!(matches!(
            o.plan("-o", dir.path()),
            Err(OutputError::IsFolder { .. })
        ));
        assert!(matches!(
            o.plan("-o", &input),
            Err(OutputError::SameAsInput { .. })
        ));
        let file_as_folder = input.join("x.csv");
        assert!(matches!(
            o.plan("-o", &file_as_folder),
            Err(OutputError::NotWritable { .. })
        ));
        #[cfg(target_os = "linux")]
        assert!(matches!(
            o.plan("--out", Path::new("/proc/roadchaos/x.csv")),
            Err(OutputError::NotWritable { .. })
        ));
        o.plan("-o", Path::new("-")).unwrap();
        assert!(matches!(
            o.plan("--plot", Path::new("-")),
            Err(OutputError::SameAsOther { .. })
        ));
        let a = dir.path().join("sub/../a.csv");
        o.plan("-o", &a).unwrap();
        let e = o
            .plan("--histograms", &dir.path().join("a.csv"))
            .unwrap_err();
        assert!(e.to_string().contains("same file as -o"), "{e}");
    }

    /// A failure after the first output was staged leaves nothing: no file, no temporary file,
    /// no folder the run made.
    #[test]
    fn a_failed_run_leaves_nothing() {
        let dir = tempfile::tempdir().unwrap();
        let first = dir.path().join("new/deeper/a.json");
        let second = dir.path().join("b/c.png");
        let mut o = Outputs::new();
        let ia = o.plan("--out", &first).unwrap();
        let ib = o.plan("--plot", &second).unwrap();
        o.write(ia, b"{}").unwrap();
        // the second output's folder turns into a file between the plan and the write
        fs::write(dir.path().join("b"), "in the way").unwrap();
        assert!(matches!(
            o.write(ib, b"png"),
            Err(OutputError::Write { .. })
        ));
        drop(o);
        assert_eq!(leftovers(dir.path()), vec!["b".to_string()]);
    }

    /// A folder another process makes between the plan and the write (array tasks writing their
    /// parts into one new folder) is used, and left in place when this run then fails.
    #[test]
    fn a_folder_made_meanwhile_by_another_process_is_used_and_kept() {
        let dir = tempfile::tempdir().unwrap();
        let parts = dir.path().join("parts");
        let (a, b) = (parts.join("part-0.json"), dir.path().join("x/y.json"));
        let mut o = Outputs::new();
        let ia = o.plan("--partial", &a).unwrap();
        let ib = o.plan("--out", &b).unwrap();
        // the other task was first
        fs::create_dir(&parts).unwrap();
        fs::write(parts.join("part-1.json"), "{}").unwrap();
        o.write(ia, b"{}").unwrap();
        fs::write(dir.path().join("x"), "in the way").unwrap();
        assert!(o.write(ib, b"{}").is_err());
        drop(o);
        assert_eq!(leftovers(&parts), vec!["part-1.json".to_string()]);
        // and a run that succeeds writes into it
        let mut o = Outputs::new();
        let ia = o.plan("--partial", &a).unwrap();
        o.write(ia, b"{}").unwrap();
        o.commit().unwrap();
        let mut names = leftovers(&parts);
        names.sort();
        assert_eq!(
            names,
            vec!["part-0.json".to_string(), "part-1.json".to_string()]
        );
    }
}
