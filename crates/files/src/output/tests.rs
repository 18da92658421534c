//! The writer's own tests: atomic replacement, links, devices, rollback, staged copies.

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

#[test]
fn staged_copies_of_a_name_are_not_those_of_its_sidecar() {
    let dir = tempfile::tempdir().unwrap();
    for name in [".s.AbC12345.tmp", ".s.json.XyZ98765.tmp", ".s.old.tmp"] {
        fs::write(dir.path().join(name), b"x").unwrap();
    }
    remove_staged_copies(&dir.path().join("s"));
    let mut left = leftovers(dir.path());
    left.sort();
    assert_eq!(left, vec![".s.json.XyZ98765.tmp", ".s.old.tmp"]);
    // a table without an extension and its sidecar are written together
    let mut outputs = Outputs::new();
    let table = outputs.plan("--out", &dir.path().join("t")).unwrap();
    let sidecar = outputs
        .plan_sidecar("--out", &dir.path().join("t"))
        .unwrap()
        .unwrap();
    outputs.write(table, b"x\n").unwrap();
    outputs.write(sidecar, b"{}\n").unwrap();
    outputs.commit().unwrap();
    assert_eq!(fs::read(dir.path().join("t.json")).unwrap(), b"{}\n");
}

#[test]
fn folders_svg_names_and_sidecars_are_checked_when_planned() {
    let dir = tempfile::tempdir().unwrap();
    let mut outputs = Outputs::new();
    let err = outputs.plan_in_folder("--out", Path::new("-"), "a.csv");
    assert!(
        matches!(err, Err(OutputError::StdoutFolder { .. })),
        "{err:?}"
    );
    let err = outputs.plan_svg("--plot", &dir.path().join("map.png"));
    assert!(matches!(err, Err(OutputError::Extension { .. })), "{err:?}");
    assert!(
        outputs
            .plan_svg("--plot", &dir.path().join("map.SVG"))
            .is_ok()
    );
    assert!(outputs.plan_svg("--plot", Path::new("/dev/null")).is_ok());
    let err = outputs.plan_sidecar("--out", &dir.path().join("run.json"));
    assert!(
        err.unwrap_err()
            .to_string()
            .contains("its own JSON sidecar")
    );
    outputs
        .plan("--switch-out", &dir.path().join("c.json"))
        .unwrap();
    let err = outputs
        .plan_sidecar("--out", &dir.path().join("c.csv"))
        .unwrap_err();
    assert!(err.to_string().contains("the sidecar of --out"), "{err}");
}
