//! `roadchaos rqa --neighbours K` and `--adaptive-neighbours K`: the library's `fan_rqa` and
//! `adaptive_rqa` on the same points, bit for bit (the
//! CSV's numbers read back), pyunicorn's reading of the diagonals by default with its profile,
//! the JSON's record of the rule, and the refusals.

use std::path::{Path, PathBuf};

use roadchaos_parallel::Progress;
use roadchaos_rqa::{Diagonals, Measures, Points, Profile, fan_rqa};
use serde_json::Value;

use super::common::{ok, refused, run, s, tmp};

fn table(dir: &Path, n: usize) -> (PathBuf, Points) {
    let x: Vec<f64> = (0..n)
        .map(|i| (0.2 * i as f64).sin() + 0.3 * (0.037 * i as f64).cos())
        .collect();
    let mut csv = String::from("x\n");
    for v in &x {
        csv.push_str(&format!("{v}\n"));
    }
    let path = dir.join("x.csv");
    std::fs::write(&path, csv).unwrap();
    (path, Points::delay_embedding(&x, 2, 3).unwrap())
}

#[test]
fn neighbours_are_the_library_s() {
    let dir = tmp("rqa-neighbours", "library");
    let (input, p) = table(&dir, 800);
    for (profile, name, strict, diagonals) in [
        (Profile::Paper, "paper", false, Diagonals::BothTriangles),
        (
            Profile::Pyunicorn,
            "pyunicorn",
            true,
            Diagonals::UpperDoubled,
        ),
    ] {
        let mut args = vec![
            "rqa",
            s(&input),
            "--column",
            "1",
            "--dim",
            "2",
            "--delay",
            "3",
        ];
        args.extend(["--neighbours", "25", "--profile", name, "--format", "csv"]);
        if strict {
            args.push("--strict");
        }
        let csv = ok(&run(&args));
        let row: Vec<f64> = csv
            .lines()
            .nth(1)
            .unwrap()
            .split(',')
            .map(|v| v.parse().unwrap())
            .collect();
        let mut c = profile.conventions();
        if strict {
            c.comparison = roadchaos_rqa::Comparison::Less;
        }
        let a = fan_rqa(
            &p,
            roadchaos_rqa::Norm::Euclidean,
            25,
            &c,
            diagonals,
            &Progress::new(),
        )
        .unwrap();
        assert_eq!(row[0].to_bits(), a.epsilon.to_bits());
        assert_eq!(
            row[1..],
            a.measures.values()[..Measures::NAMES.len()],
            "{name}"
        );
        assert_eq!(a.recurrences, 25 * p.len() as u64);
    }
    let both = [
        "--neighbours",
        "25",
        "--profile",
        "pyunicorn",
        "--diagonals",
        "both",
    ];
    let mut args = vec![
        "rqa",
        s(&input),
        "--column",
        "1",
        "--dim",
        "2",
        "--delay",
        "3",
    ];
    args.extend(both);
    let v: Value = serde_json::from_str(&ok(&run(&args))).unwrap();
    let t = &v["settings"]["threshold"];
    assert_eq!(
        (t["kind"].as_str(), t["neighbours"].as_u64()),
        (Some("neighbours"), Some(25))
    );
    assert_eq!(t["diagonals"], "both");
    // the adaptive neighbourhood size
    let mut args = vec![
        "rqa",
        s(&input),
        "--column",
        "1",
        "--dim",
        "2",
        "--delay",
        "3",
    ];
    args.extend([
        "--adaptive-neighbours",
        "6",
        "--profile",
        "pyunicorn",
        "--format",
        "csv",
    ]);
    let csv = ok(&run(&args));
    let row: Vec<f64> = csv
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    let c = Profile::Pyunicorn.conventions();
    let a = roadchaos_rqa::adaptive_rqa(
        &p,
        roadchaos_rqa::Norm::Euclidean,
        6,
        &c,
        Diagonals::UpperDoubled,
        &Progress::new(),
    )
    .unwrap();
    assert_eq!(row[1..], a.measures.values()[..Measures::NAMES.len()]);
    assert!(a.recurrences >= 6 * p.len() as u64);
}

#[test]
fn what_does_not_apply_to_neighbours_is_refused() {
    let dir = tmp("rqa-neighbours", "refused");
    let (input, _) = table(&dir, 200);
    let base = ["rqa", s(&input), "--column", "1", "--neighbours", "5"];
    for (extra, named) in [
        (vec!["--eps", "0.1"], "--eps"),
        (vec!["--cross", s(&input)], "--cross"),
        (vec!["--window", "50", "--step", "10"], "--window"),
        (vec!["--plot", "p.svg"], "--plot"),
        (vec!["--surrogates", "9", "--seed", "1"], "--surrogates"),
        (vec!["--engine", "dense"], "--engine dense"),
    ] {
        let err = refused(&[&base[..], &extra[..]].concat());
        assert!(err.contains(named), "{named}: {err}");
    }
    assert!(
        refused(&["rqa", s(&input), "--column", "1", "--neighbours", "0"])
            .contains("--neighbours 0")
    );
    assert!(
        refused(&["rqa", s(&input), "--column", "1", "--neighbours", "200"])
            .contains("need 1 <= k < 200")
    );
    assert!(
        refused(&[
            "rqa",
            s(&input),
            "--column",
            "1",
            "--eps",
            "0.1",
            "--diagonals",
            "both"
        ])
        .contains("--diagonals")
    );
}
