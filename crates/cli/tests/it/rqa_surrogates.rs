//! `roadchaos rqa … --surrogates N` end to end: the numbers are the library's surrogate test,
//! bit for bit, on any number of threads; the refusals name the option.

use std::path::{Path, PathBuf};

use roadchaos_rqa::surrogates::{Kind, seed_of};
use roadchaos_rqa::{
    Engine, Measures, Norm, Points, Profile, Progress, Settings, SurrogateInput, SurrogateMethod,
    SurrogateTest, Threshold, surrogate_test,
};
use serde_json::Value;

use crate::common::{bin, ok, refused, run, s};

fn tmp(name: &str) -> PathBuf {
    crate::common::tmp("rqa-surrogates", name)
}

/// A noisy two-tone series (column `x`) and a second column `y`; returns the path and `x`.
fn table(dir: &Path, n: usize) -> (PathBuf, Vec<f64>, Vec<f64>) {
    let mut z = 0.37;
    let (mut x, mut y) = (Vec::new(), Vec::new());
    for i in 0..n {
        z = 3.9 * z * (1.0 - z);
        x.push((0.21 * i as f64).sin() + 0.3 * z);
        y.push((0.13 * i as f64).cos());
    }
    let mut csv = String::from("x,y\n");
    for i in 0..n {
        csv.push_str(&format!("{},{}\n", x[i], y[i]));
    }
    let path = dir.join("xy.csv");
    std::fs::write(&path, csv).unwrap();
    (path, x, y)
}

fn settings() -> Settings {
    Settings {
        threshold: Threshold::FractionOfStd(0.2),
        ..Settings::new(Norm::Euclidean, 1.0, Profile::Paper)
    }
}

fn library(
    input: SurrogateInput<'_>,
    method: SurrogateMethod,
    count: usize,
    seed: u64,
) -> SurrogateTest {
    surrogate_test(
        input,
        method,
        count,
        seed,
        &settings(),
        Engine::MatrixFree,
        &Progress::new(),
    )
    .unwrap()
}

#[test]
fn the_test_is_the_librarys_on_any_number_of_threads() {
    let dir = tmp("lib");
    let (path, x, _) = table(&dir, 400);
    let values = dir.join("values.csv");
    let args = |jobs: &'static str, values: &Path| {
        let mut a = vec!["--jobs", jobs, "rqa", s(&path)];
        a.extend([
            "--column",
            "1",
            "--dim",
            "2",
            "--delay",
            "3",
            "--eps-std",
            "0.2",
            "--surrogates",
            "19",
            "--surrogate-kind",
            "iaaft",
            "--seed",
            "5",
            "--surrogate-values",
        ]);
        a.push(values.to_str().unwrap());
        a.iter().map(|s| s.to_string()).collect::<Vec<_>>()
    };
    let one = ok(&bin().args(args("1", &values)).output().unwrap());
    let values_one = std::fs::read(&values).unwrap();
    let two = ok(&bin().args(args("2", &values)).output().unwrap());
    assert_eq!(one, two, "the JSON differs between 1 and 2 threads");
    assert_eq!(values_one, std::fs::read(&values).unwrap());

    let iaaft = Kind::Iaaft {
        tolerance: 1e-8,
        max_iterations: 1000,
    };
    let lib = library(
        SurrogateInput::Series {
            x: &x,
            dim: 2,
            delay: 3,
        },
        SurrogateMethod::Series(iaaft),
        19,
        5,
    );
    let v: Value = serde_json::from_str(&one).unwrap();
    let sur = &v["surrogates"];
    assert_eq!(sur["kind"], "iaaft");
    assert_eq!(sur["count"], 19);
    for (name, sig) in lib.significance() {
        let m = &sur["measures"][name];
        for (key, want) in [
            ("observed", sig.observed),
            ("mean", sig.mean),
            ("std", sig.std),
            ("p_greater", sig.p_greater),
            ("p_less", sig.p_less),
            ("p_two_sided", sig.p_two_sided),
        ] {
            assert_eq!(
                m[key].as_f64().unwrap().to_bits(),
                want.to_bits(),
                "{name} {key}"
            );
        }
        assert_eq!(
            m["z"].as_f64().map(f64::to_bits),
            sig.z.map(f64::to_bits),
            "{name} z"
        );
        // the observed value is the plain analysis' measure
        assert_eq!(m["observed"], v["measures"][name], "{name}");
    }
    // the values file: one row per surrogate, its seed, its measures
    let text = String::from_utf8(values_one).unwrap();
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(
        &head[..5],
        [
            "surrogate",
            "seed",
            "epsilon",
            "iterations",
            "spectral_error"
        ]
    );
    assert_eq!(&head[5..], Measures::NAMES);
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 19);
    for (i, (row, run)) in rows.iter().zip(&lib.surrogates).enumerate() {
        assert_eq!(row[0], i.to_string());
        assert_eq!(row[1], seed_of(5, i).to_string());
        assert_eq!(row[3], run.iterations.to_string());
        let det: f64 = row[6].parse().unwrap();
        assert_eq!(det.to_bits(), run.measures.det.to_bits());
        assert_eq!(row[8], run.measures.l_max.to_string(), "Lmax is an integer");
    }
}

#[test]
fn the_csv_has_one_row_per_measure() {
    let dir = tmp("csv");
    let (path, x, _) = table(&dir, 300);
    // at an exact recurrence rate every shuffle has the same RR: its z-score is not a number
    let out = ok(&run(&[
        "rqa",
        s(&path),
        "--column",
        "1",
        "--rr",
        "0.05",
        "--surrogates",
        "9",
        "--surrogate-kind",
        "shuffle",
        "--format",
        "csv",
    ]));
    let mut lines = out.lines();
    assert_eq!(
        lines.next().unwrap(),
        "measure,observed,mean,std,q0.025,q0.05,q0.5,q0.95,q0.975,p_greater,p_less,p_two_sided,z"
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    let names: Vec<&str> = rows.iter().map(|r| r[0]).collect();
    assert_eq!(names, Measures::NAMES);
    let settings = Settings {
        threshold: Threshold::RecurrenceRate(0.05),
        ..Settings::new(Norm::Euclidean, 1.0, Profile::Paper)
    };
    let lib = surrogate_test(
        SurrogateInput::Series {
            x: &x,
            dim: 1,
            delay: 1,
        },
        SurrogateMethod::Series(Kind::Shuffle),
        9,
        1,
        &settings,
        Engine::MatrixFree,
        &Progress::new(),
    )
    .unwrap();
    for (row, (_, sig)) in rows.iter().zip(lib.significance()) {
        assert_eq!(row.len(), 13);
        let p: f64 = row[9].parse().unwrap();
        assert_eq!(p.to_bits(), sig.p_greater.to_bits(), "{}", row[0]);
        match sig.z {
            Some(z) => assert_eq!(row[12].parse::<f64>().unwrap().to_bits(), z.to_bits()),
            None => assert_eq!(row[12], "", "{}: an empty cell, no sentinel", row[0]),
        }
    }
    assert_eq!(rows[0][12], "", "RR is the same for every shuffle");
}

#[test]
fn twin_surrogates_take_every_column() {
    let dir = tmp("twin");
    let (path, x, y) = table(&dir, 300);
    let out = ok(&run(&[
        "rqa",
        s(&path),
        "--eps-std",
        "0.2",
        "--surrogates",
        "7",
        "--surrogate-kind",
        "twin",
        "--twin-separation",
        "2",
        "--seed",
        "9",
    ]));
    let v: Value = serde_json::from_str(&out).unwrap();
    let p = Points::from_columns(vec![x, y]).unwrap();
    let lib = library(
        SurrogateInput::Points(&p),
        SurrogateMethod::Twin { min_separation: 2 },
        7,
        9,
    );
    let sur = &v["surrogates"];
    assert_eq!(sur["kind"], "twin");
    assert_eq!(sur["twin_separation"], 2);
    assert_eq!(sur["points_with_twins"], lib.points_with_twins.unwrap());
    let det = lib.significance()[1].1;
    assert_eq!(
        sur["measures"]["DET"]["mean"].as_f64().unwrap().to_bits(),
        det.mean.to_bits()
    );
}

#[test]
fn several_columns_get_multivariate_surrogates() {
    let dir = tmp("multi");
    let (path, x, y) = table(&dir, 300);
    let out = ok(&run(&[
        "rqa",
        s(&path),
        "--eps-std",
        "0.2",
        "--surrogates",
        "5",
        "--surrogate-kind",
        "aaft",
    ]));
    let v: Value = serde_json::from_str(&out).unwrap();
    let p = Points::from_columns(vec![x, y]).unwrap();
    let lib = library(
        SurrogateInput::Points(&p),
        SurrogateMethod::Series(Kind::Aaft),
        5,
        1,
    );
    let sur = &v["surrogates"];
    assert_eq!(sur["channels"], 2);
    for (name, sig) in lib.significance() {
        let got = sur["measures"][name]["mean"].as_f64().unwrap();
        assert_eq!(got.to_bits(), sig.mean.to_bits(), "{name}");
    }
}

#[test]
fn bad_tests_are_refused_before_any_work() {
    let dir = tmp("bad");
    let (path, _, _) = table(&dir, 100);
    let out = dir.join("never.json");
    let base = |extra: &[&str]| -> Vec<String> {
        let mut a = vec!["rqa", s(&path), "--eps", "0.1", "--output", s(&out)];
        a.extend_from_slice(extra);
        a.iter().map(|s| s.to_string()).collect()
    };
    let cases: [(&[&str], &str); 7] = [
        (&["--surrogates", "0"], "--surrogates 0"),
        (
            &["--surrogates", "9", "--iaaft-iterations", "0"],
            "at least 1 iteration",
        ),
        (
            &[
                "--surrogates",
                "9",
                "--column",
                "1",
                "--surrogate-kind",
                "block-shuffle",
            ],
            "needs --block-len",
        ),
        (
            &["--surrogates", "9", "--column", "1", "--block-len", "5"],
            "--block-len is for --surrogate-kind block-shuffle",
        ),
        (
            &[
                "--surrogates",
                "9",
                "--column",
                "1",
                "--iaaft-tolerance",
                "-1",
            ],
            "--iaaft-tolerance -1",
        ),
        (&["--surrogate-kind", "aaft"], "--surrogates"),
        (
            &["--surrogates", "9", "--cross", s(&path)],
            "cannot be used with",
        ),
    ];
    for (extra, want) in cases {
        let args = base(extra);
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let err = refused(&args);
        assert!(err.contains(want), "{extra:?}: {err}");
        assert!(!out.exists(), "{extra:?} left its output behind");
    }
}
