//! Fault injection for `cargo xtask reproduce`: killed with SIGKILL at random points (fixed
//! seeds) and onto a full disk (a tiny tmpfs, when this process may mount one). An interrupted
//! folder never verifies; the rerun verifies and its tables and figures equal an uninterrupted
//! run's byte for byte (the JSON sidecars differ only in their wall times).

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Duration;

const ITEMS: &str = "fig2,fig3,fig4,fig8,fig9";

fn xtask() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_xtask"));
    c.stdout(Stdio::null()).stderr(Stdio::piped());
    c
}

fn reproduce(out: &Path) -> Command {
    let mut c = xtask();
    c.args(["reproduce", "--quick", "--only", ITEMS, "--out"])
        .arg(out);
    c
}

fn verifies(out: &Path) -> bool {
    xtask().arg("verify").arg(out).status().unwrap().success()
}

/// The tables, figures and the report under `dir`, by relative path (not the sidecars, which
/// record wall times, nor the manifest, which records the sidecars' digests).
fn outputs(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    fn walk(root: &Path, dir: &Path, out: &mut Vec<(PathBuf, Vec<u8>)>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(root, &p, out);
            } else if p.extension().is_none_or(|x| x != "json") {
                out.push((
                    p.strip_prefix(root).unwrap().into(),
                    std::fs::read(&p).unwrap(),
                ));
            }
        }
    }
    let mut v = Vec::new();
    walk(dir, dir, &mut v);
    v.sort();
    v
}

#[test]
fn killed_reproductions_never_verify_and_reruns_match() {
    let root = tempfile::tempdir().unwrap();
    let reference = root.path().join("reference");
    assert!(reproduce(&reference).status().unwrap().success());
    assert!(verifies(&reference));
    let want = outputs(&reference);
    let mut s = 7u64;
    for seed in 0..3 {
        let out = root.path().join(format!("killed-{seed}"));
        // a used folder: a finished run, then a rerun killed part way
        assert!(reproduce(&out).status().unwrap().success());
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let delay = Duration::from_millis((s >> 33) % 400);
        let mut child = reproduce(&out).spawn().unwrap();
        std::thread::sleep(delay);
        let killed = child.try_wait().unwrap().is_none();
        let _ = child.kill();
        let _ = child.wait();
        if killed {
            // the old manifest went first, so the half-rewritten folder cannot verify (unless
            // the run had written its new manifest when it was killed)
            let finished = out.join("manifest.json").exists();
            assert_eq!(
                verifies(&out),
                finished,
                "seed {seed}, killed after {delay:?}"
            );
        }
        assert!(reproduce(&out).status().unwrap().success());
        assert!(verifies(&out), "seed {seed}");
        assert_eq!(outputs(&out), want, "seed {seed}");
    }
}

#[test]
fn a_full_disk_fails_and_the_rerun_verifies() {
    let root = tempfile::tempdir().unwrap();
    let disk = root.path().join("disk");
    std::fs::create_dir(&disk).unwrap();
    let mount = |opts: &str| {
        Command::new("mount")
            .args(["-t", "tmpfs", "-o", opts, "tmpfs"])
            .arg(&disk)
            .stderr(Stdio::null())
            .status()
            .is_ok_and(|s| s.success())
    };
    if !mount("size=256k") {
        println!("skipped: cannot mount a tmpfs here (needs root / CAP_SYS_ADMIN)");
        return;
    }
    struct Unmount<'a>(&'a Path);
    impl Drop for Unmount<'_> {
        fn drop(&mut self) {
            let _ = Command::new("umount").arg(self.0).status();
        }
    }
    let _guard = Unmount(&disk);
    let out = disk.join("results");
    let o = reproduce(&out).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "a 256 KiB disk held the reproduction");
    assert!(err.contains("No space left on device"), "{err}");
    assert!(!verifies(&out));
    assert!(mount("remount,size=65536k"));
    assert!(reproduce(&out).status().unwrap().success());
    assert!(verifies(&out));
    let reference = root.path().join("reference");
    assert!(reproduce(&reference).status().unwrap().success());
    assert_eq!(outputs(&out), outputs(&reference));
}

/// The hidden temporary files a SIGKILL leaves (the writer's `.<name>.<random>.tmp` and its
/// probe files) are removed by the rerun; other hidden files are the user's and stay.
#[test]
fn a_rerun_removes_what_a_killed_run_left() {
    let root = tempfile::tempdir().unwrap();
    let out = root.path().join("out");
    std::fs::create_dir_all(out.join("fig2")).unwrap();
    for planted in [
        "fig2/.fig2a_potential.csv.Ab12Cd.tmp",
        "fig2/.roadchaos-probe9XyZ",
        ".REPORT.html.q1w2e3.tmp",
    ] {
        std::fs::write(out.join(planted), b"half").unwrap();
    }
    std::fs::write(out.join("fig2/.keep"), b"mine").unwrap();
    let o = xtask()
        .args(["reproduce", "--quick", "--only", "fig2", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(verifies(&out));
    let hidden: Vec<String> = ["", "fig2"]
        .iter()
        .flat_map(|d| std::fs::read_dir(out.join(d)).unwrap())
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with('.'))
        .collect();
    assert_eq!(hidden, vec![".keep".to_string()]);
}
