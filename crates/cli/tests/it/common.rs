//! What the end-to-end tests share: the binary, scratch folders and the checks of an exit.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The `roadchaos` binary under test.
pub(crate) fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_roadchaos"))
}

/// A fresh scratch folder for the test `name` (of the test file `file`).
pub(crate) fn tmp(file: &str, name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("roadchaos-{file}-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// `roadchaos args…`.
pub(crate) fn run(args: &[&str]) -> Output {
    bin().args(args).output().unwrap()
}

/// The standard output of a run that must have succeeded (else its standard error).
pub(crate) fn ok(out: &Output) -> String {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout.clone()).unwrap()
}

/// The standard error of `roadchaos args…`, which must fail.
pub(crate) fn refused(args: &[&str]) -> String {
    let out = run(args);
    assert!(!out.status.success(), "{args:?} was accepted");
    String::from_utf8(out.stderr).unwrap()
}

/// A path as an argument.
pub(crate) fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}
