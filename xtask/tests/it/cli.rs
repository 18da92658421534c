//! `cargo xtask` as a user types it: clap's help and errors, the item list aligned.

use std::process::Command;

fn xtask() -> Command {
    Command::new(env!("CARGO_BIN_EXE_xtask"))
}

#[test]
fn reproduce_help_lists_every_option() {
    let o = xtask().args(["reproduce", "--help"]).output().unwrap();
    assert!(o.status.success());
    let text = String::from_utf8(o.stdout).unwrap();
    for flag in [
        "--quick",
        "--extended",
        "--full-length",
        "--out",
        "--only",
        "--jobs",
        "--list",
    ] {
        assert!(text.contains(flag), "{flag} missing from:\n{text}");
    }
    assert!(text.contains("Usage: cargo xtask reproduce"));
}

#[test]
fn the_item_list_is_aligned() {
    let o = xtask().args(["reproduce", "--list"]).output().unwrap();
    assert!(o.status.success());
    let text = String::from_utf8(o.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert!(lines.len() >= 17, "{text}");
    // every description starts in the same column, after the longest name
    let column = |l: &str| {
        let name = l.split_whitespace().next().unwrap();
        name.len() + l[name.len()..].len() - l[name.len()..].trim_start().len()
    };
    let first = column(lines[0]);
    assert!(lines.iter().all(|l| column(l) == first), "{text}");
}

#[test]
fn bad_options_are_usage_errors_naming_them() {
    let o = xtask().args(["reproduce", "--bogus"]).output().unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--bogus"));
    let o = xtask()
        .args(["reproduce", "--jobs", "0", "--out", "/nonexistent/never"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--jobs 0"));
    let o = xtask().arg("verify").output().unwrap();
    assert_eq!(o.status.code(), Some(2), "verify needs its folder");
}
