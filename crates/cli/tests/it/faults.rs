//! Fault injection: `roadchaos sweep` killed with SIGKILL at random points (a few fixed seeds)
//! and rerun, and written onto a full disk (a tiny tmpfs, when this process may mount one) and
//! rerun with space: every time the folder ends byte for byte equal to an uninterrupted run's,
//! and a failed run leaves nothing a merge would take.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Duration;

const GRID: [&str; 8] = [
    "--omega",
    "1:2:20",
    "--a",
    "0.01:0.3:64",
    "--time",
    "1500",
    "--tile",
    "0/2",
];

fn sweep(out: &Path, tile: &str) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_roadchaos"));
    let mut args = GRID.to_vec();
    args[7] = tile;
    c.arg("sweep")
        .args(args)
        .arg("--full-length")
        .arg("--out")
        .arg(out);
    c.stdout(Stdio::null()).stderr(Stdio::piped());
    c
}

/// Every file under `dir` (names and bytes), sorted.
fn contents(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    let mut v: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let p = e.unwrap().path();
            let bytes = std::fs::read(&p).unwrap();
            (p.strip_prefix(dir).unwrap().to_path_buf(), bytes)
        })
        .collect();
    v.sort();
    v
}

fn complete(out: &Path) {
    for tile in ["0/2", "1/2"] {
        let o = sweep(out, tile).output().unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    let o = Command::new(env!("CARGO_BIN_EXE_roadchaos"))
        .arg("sweep-merge")
        .arg(out)
        .arg("2")
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

/// A small deterministic generator for the kill times.
fn lcg(seed: u64) -> impl FnMut() -> u64 {
    let mut s = seed;
    move || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        s >> 33
    }
}

#[test]
fn killed_sweeps_resume_to_the_same_bytes() {
    let root = tempfile::tempdir().unwrap();
    let reference = root.path().join("reference");
    complete(&reference);
    let want = contents(&reference);
    for seed in [1u64, 2, 3] {
        let out = root.path().join(format!("killed-{seed}"));
        let mut next = lcg(seed);
        for tile in ["0/2", "1/2"] {
            // kill somewhere between the start and the end of a tile's work (~0.5-1 s)
            let delay = Duration::from_millis(next() % 900);
            let mut child = sweep(&out, tile).spawn().unwrap();
            std::thread::sleep(delay);
            let _ = child.kill();
            let _ = child.wait();
        }
        // whatever the kill left, a merge never takes a partial folder...
        let merged = Command::new(env!("CARGO_BIN_EXE_roadchaos"))
            .arg("sweep-merge")
            .arg(&out)
            .arg("2")
            .output()
            .unwrap();
        let tiles_whole = out.join("tile-0000-of-0002.json").exists()
            && out.join("tile-0001-of-0002.json").exists();
        assert_eq!(
            merged.status.success(),
            tiles_whole,
            "seed {seed}: {merged:?}"
        );
        // ...and the rerun finishes it, byte for byte the uninterrupted run
        complete(&out);
        assert_eq!(contents(&out), want, "seed {seed}");
    }
}

/// A tile killed while its files were staged leaves hidden `.NAME.*.tmp` files: the rerun of
/// that tile (holding its lock) removes them, and the folder ends as an uninterrupted run's.
#[test]
fn staged_files_of_a_killed_tile_are_removed_by_its_rerun() {
    let root = tempfile::tempdir().unwrap();
    let reference = root.path().join("reference");
    complete(&reference);
    let out = root.path().join("killed");
    std::fs::create_dir_all(&out).unwrap();
    let stale = [
        ".tile-0000-of-0002.csv.Xk3a9Q.tmp",
        ".tile-0001-of-0002.json.P0q2rT.tmp",
    ];
    for name in stale {
        std::fs::write(out.join(name), b"half a table").unwrap();
    }
    // a user's own hidden file is not ours to remove
    std::fs::write(out.join(".notes.tmp"), b"mine").unwrap();
    complete(&out);
    let mut got = contents(&out);
    got.retain(|(p, _)| p != Path::new(".notes.tmp"));
    assert_eq!(got, contents(&reference));
    assert!(out.join(".notes.tmp").exists());
}

/// Mounts a tmpfs of `kib` KiB at `dir`; false when this process may not.
fn mount_tmpfs(dir: &Path, kib: u64, remount: bool) -> bool {
    let mut c = Command::new("mount");
    c.args(["-t", "tmpfs", "-o"]);
    c.arg(if remount {
        format!("remount,size={kib}k")
    } else {
        format!("size={kib}k")
    });
    c.arg("tmpfs").arg(dir);
    c.stderr(Stdio::null()).status().is_ok_and(|s| s.success())
}

#[test]
fn a_full_disk_fails_cleanly_and_the_rerun_matches() {
    let root = tempfile::tempdir().unwrap();
    let disk = root.path().join("disk");
    std::fs::create_dir(&disk).unwrap();
    if !mount_tmpfs(&disk, 64, false) {
        println!(
            "skipped: cannot mount a tmpfs here (needs root / CAP_SYS_ADMIN); the writer's failure path is tested in roadchaos-files"
        );
        return;
    }
    struct Unmount<'a>(&'a Path);
    impl Drop for Unmount<'_> {
        fn drop(&mut self) {
            let _ = Command::new("umount").arg(self.0).status();
        }
    }
    let _guard = Unmount(&disk);
    // fill the disk but for a few KiB: the tile's 90 KB CSV cannot fit
    std::fs::write(disk.join("filler"), vec![0u8; 40 * 1024]).unwrap();
    let out = disk.join("sweep");
    let o = sweep(&out, "0/2").output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(4), "{err}");
    assert!(err.contains("No space left on device"), "{err}");
    // nothing left: no tile, no temporary file, no lock, no folder
    assert!(
        !out.exists(),
        "{:?}",
        std::fs::read_dir(&out).map(|d| d.count())
    );
    // with space again, the rerun is the uninterrupted run
    assert!(mount_tmpfs(&disk, 8192, true));
    complete(&out);
    let reference = root.path().join("reference");
    complete(&reference);
    assert_eq!(contents(&out), contents(&reference));
}

/// A run cut short by SIGINT or SIGTERM (Ctrl-C, a cluster's time limit) stops at its next work
/// unit, says so and exits 130, leaving nothing: no tile, no lock, no folder it made. A command
/// without work units to stop at (`simulate`) ends at once with 130, as without a handler.
#[test]
fn a_signal_stops_a_run_and_nothing_is_left() {
    for (signal, args) in [
        (
            "-INT",
            &[
                "sweep",
                "--omega",
                "0.5:4:40",
                "--a",
                "0.0001:0.5:40",
                "--time",
                "20000",
                "--full-length",
                "--out",
                "new/s",
            ][..],
        ),
        (
            "-TERM",
            &[
                "basin",
                "--omega",
                "1.5",
                "--a",
                "0.08",
                "--y0",
                "-0.3:0.3:200",
                "--v0",
                "-0.3:0.3:200",
                "--time",
                "20000",
                "--out",
                "new/b.csv",
            ][..],
        ),
    ] {
        let dir = tempfile::tempdir().unwrap();
        let child = std::process::Command::new(env!("CARGO_BIN_EXE_roadchaos"))
            .current_dir(dir.path())
            .args(args)
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        std::thread::sleep(std::time::Duration::from_millis(800));
        let sent = std::process::Command::new("kill")
            .args([signal, &child.id().to_string()])
            .status()
            .unwrap();
        assert!(sent.success());
        let out = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(130), "{args:?}: {err}");
        if args[0] != "simulate" {
            assert!(err.contains("interrupted by a signal"), "{err}");
        }
        let left: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
        assert!(left.is_empty(), "{args:?} left {left:?}");
    }
}
