//! What a shell user gets besides the subcommands: `--version` with the git revision,
//! completion scripts and a manual page generated from the same definitions, and output that a
//! reader may stop early (`| head`) without an error.

use std::io::Read;
use std::process::{Command, Stdio};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_roadchaos"))
}

const SUBCOMMANDS: [&str; 7] = [
    "rqa",
    "simulate",
    "sweep",
    "basin",
    "continue",
    "bifurcation",
    "sweep-merge",
];

#[test]
fn version_names_the_git_revision() {
    let o = bin().arg("--version").output().unwrap();
    assert!(o.status.success());
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(
        text.starts_with(&format!("roadchaos {} (git ", env!("CARGO_PKG_VERSION"))),
        "{text}"
    );
    // the revision the checkout is at, or "unknown" outside one
    let head = Command::new("git")
        .args(["rev-parse", "--short=12", "HEAD"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_owned());
    let want = head.unwrap_or_else(|| "unknown".into());
    assert!(text.contains(&format!("(git {want})")), "{text} vs {want}");
}

#[test]
fn completions_cover_every_subcommand() {
    for shell in ["bash", "zsh", "fish"] {
        let o = bin().args(["completions", shell]).output().unwrap();
        assert!(o.status.success(), "{shell}");
        let text = String::from_utf8(o.stdout).unwrap();
        for sub in SUBCOMMANDS {
            assert!(text.contains(sub), "{shell} completion lacks {sub}");
        }
        assert!(text.contains("--switch-out"), "{shell}: options too");
    }
    let o = bin().args(["completions", "tcsh"]).output().unwrap();
    assert_eq!(
        o.status.code(),
        Some(2),
        "an unknown shell is a usage error"
    );
}

#[test]
fn the_manual_page_is_roff_with_every_subcommand() {
    let o = bin().arg("man").output().unwrap();
    assert!(o.status.success());
    // roff writes a hyphen as \-
    let text = String::from_utf8(o.stdout).unwrap().replace("\\-", "-");
    assert!(
        text.contains(".TH roadchaos 1"),
        "{}",
        &text[..200.min(text.len())]
    );
    for sub in SUBCOMMANDS {
        assert!(
            text.contains(&format!("roadchaos-{sub}(1)")),
            "the manual lacks {sub}"
        );
        // and each subcommand has its own page, with its options
        let o = bin().args(["man", sub]).output().unwrap();
        assert!(o.status.success(), "man {sub}");
        let page = String::from_utf8(o.stdout).unwrap().replace("\\-", "-");
        assert!(
            page.contains(&format!(".TH roadchaos-{sub} 1")),
            "man {sub}"
        );
        assert!(page.contains("--help"), "man {sub} lists the options");
    }
    let o = bin().args(["man", "nosuch"]).output().unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("no such subcommand (one of rqa,"));
}

#[test]
fn a_reader_that_stops_early_is_not_an_error() {
    let mut child = bin()
        .args(["completions", "bash"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = [0u8; 16];
    child.stdout.take().unwrap().read_exact(&mut first).unwrap();
    // the pipe is closed here, with most of the script unread
    let o = child.wait_with_output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(
        o.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
}
