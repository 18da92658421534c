//! `roadchaos rqa` at several thresholds (`--eps a,b,…`, `FROM:TO:COUNT`, and the relative
//! rules): each row byte for byte the separate run's row, each JSON entry its separate run's
//! measures, cross recurrence, the figure, and the refusals of what does not apply.

use std::path::{Path, PathBuf};

use serde_json::Value;

use super::common::{ok, refused, run, s, tmp};

/// A one-column table of `n` samples of a quasi-periodic signal.
fn table(dir: &Path, name: &str, n: usize, f: f64) -> PathBuf {
    let mut csv = String::from("x\n");
    for i in 0..n {
        let t = i as f64;
        csv.push_str(&format!("{}\n", (f * t).sin() + 0.4 * (0.31 * f * t).cos()));
    }
    let path = dir.join(name);
    std::fs::write(&path, csv).unwrap();
    path
}

fn rqa(input: &Path, extra: &[&str]) -> String {
    let mut args = vec![
        "rqa",
        s(input),
        "--column",
        "1",
        "--dim",
        "2",
        "--delay",
        "3",
    ];
    args.extend_from_slice(extra);
    ok(&run(&args))
}

/// The rows of several thresholds are the single runs' rows, byte for byte, in the order
/// given (a range expanded with both ends, a value repeated).
#[test]
fn every_row_is_its_single_run() {
    let dir = tmp("rqa-thresholds", "rows");
    let x = table(&dir, "x.csv", 900, 0.2);
    for (option, values, each) in [
        (
            "--eps",
            "0.3,0.1:0.2:3,0.1",
            vec!["0.3", "0.1", "0.15", "0.2", "0.1"],
        ),
        ("--eps-std", "0.2,0.05", vec!["0.2", "0.05"]),
        ("--rr", "0.05,0.01", vec!["0.05", "0.01"]),
    ] {
        let all = rqa(
            &x,
            &[option, values, "--format", "csv", "--profile", "pyunicorn"],
        );
        let lines: Vec<&str> = all.lines().collect();
        assert_eq!(lines.len(), each.len() + 1, "{all}");
        for (k, v) in each.iter().enumerate() {
            let one = rqa(
                &x,
                &[option, v, "--format", "csv", "--profile", "pyunicorn"],
            );
            let row = one.lines().nth(1).unwrap();
            match option {
                "--eps" => assert_eq!(lines[k + 1], row, "{option} {v}"),
                // the rule's value first, then the single run's row
                _ => assert_eq!(lines[k + 1], format!("{v},{row}"), "{option} {v}"),
            }
        }
        let lead = lines[0].split(',').next().unwrap();
        let expected = match option {
            "--eps" => "epsilon",
            "--eps-std" => "fraction_of_std",
            _ => "target_rr",
        };
        assert_eq!(lead, expected);
    }
}

/// Cross recurrence in JSON: each entry's threshold, ε, counts and measures are the single
/// run's; the settings once.
#[test]
fn cross_entries_are_their_single_runs() {
    let dir = tmp("rqa-thresholds", "cross");
    let x = table(&dir, "x.csv", 700, 0.2);
    let y = table(&dir, "y.csv", 500, 0.21);
    let extra = ["--cross", s(&y), "--theiler", "0"];
    let all: Value =
        serde_json::from_str(&rqa(&x, &[&extra[..], &["--eps", "0.05,0.2"]].concat())).unwrap();
    assert_eq!(all["recurrence"], "cross");
    let entries = all["thresholds"].as_array().unwrap();
    assert_eq!(entries.len(), 2);
    for (entry, eps) in entries.iter().zip(["0.05", "0.2"]) {
        let one: Value =
            serde_json::from_str(&rqa(&x, &[&extra[..], &["--eps", eps]].concat())).unwrap();
        for key in ["epsilon", "recurrences", "cells", "measures"] {
            assert_eq!(entry[key], one[key], "ε = {eps}: {key}");
        }
        assert_eq!(entry["threshold"], one["settings"]["threshold"]);
    }
    assert!(all["settings"].get("threshold").is_none());
    assert_eq!(all["settings"]["norm"], "euclidean");
}

/// `--plot FILE.svg` draws RR, DET and LAM against ε.
#[test]
fn the_figure_is_drawn() {
    let dir = tmp("rqa-thresholds", "figure");
    let x = table(&dir, "x.csv", 600, 0.2);
    let svg = dir.join("curves.svg");
    rqa(
        &x,
        &[
            "--eps",
            "0.01:0.5:8",
            "--plot",
            s(&svg),
            "--output",
            s(&dir.join("r.json")),
        ],
    );
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.starts_with("<svg") && text.contains("against the threshold"));
    for label in ["RR", "DET", "LAM"] {
        assert!(text.contains(&format!("\n{label}\n")), "{label}");
    }
}

/// What does not apply to several thresholds is refused by name, before any work; bad values
/// name the option.
#[test]
fn what_does_not_apply_is_refused() {
    let dir = tmp("rqa-thresholds", "refused");
    let x = table(&dir, "x.csv", 300, 0.2);
    let y = table(&dir, "y.csv", 300, 0.3);
    let base = ["rqa", s(&x), "--column", "1", "--eps", "0.1,0.2"];
    for (extra, named) in [
        (vec!["--joint", s(&y)], "--joint"),
        (vec!["--window", "100", "--step", "50"], "--window"),
        (vec!["--skeleton"], "--skeleton"),
        (vec!["--histograms", "h.csv"], "--histograms"),
        (vec!["--rr-tau", "t.csv"], "--rr-tau"),
        (vec!["--engine", "dense"], "--engine dense"),
        (vec!["--surrogates", "9", "--seed", "1"], "--surrogates"),
        (vec!["--network"], "--network"),
        (vec!["--plot", "p.png"], "--plot p.png"),
    ] {
        let err = refused(&[&base[..], &extra[..]].concat());
        assert!(err.contains(named), "{named}: {err}");
    }
    for (value, says) in [
        ("0.1,x", "'x' is not a number"),
        ("0.1:0.2:1", "COUNT must be a whole number"),
        ("0.1:0.2", "FROM:TO:COUNT"),
        ("0.1,-1", "--eps -1"),
        ("0.1,nan", "--eps NaN"),
        ("0.1:0.2:100001", "COUNT must be a whole number"),
    ] {
        let err = refused(&["rqa", s(&x), "--column", "1", "--eps", value]);
        assert!(err.contains(says), "{value}: {err}");
    }
    assert!(refused(&["rqa", s(&x), "--column", "1", "--rr", "0.1,1.5"]).contains("--rr 1.5"));
    assert!(!dir.join("h.csv").exists() && !dir.join("p.png").exists());
}
