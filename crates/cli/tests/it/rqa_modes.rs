//! `roadchaos rqa --cross`, `--joint`, `--window --step`, `--rr-curve`, `--rr-tau` and
//! `--skeleton` end to end: each equal to the library call it wraps, bit for bit, and their
//! refusals.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use roadchaos_parallel::Progress;
use roadchaos_rqa::{
    Engine, Norm, Points, Profile, Settings, cross_rqa, joint_rqa, recurrence_rates, rqa,
    skeleton_joint_rqa, skeleton_rqa, windowed_cross_rqa, windowed_joint_rqa, windowed_rqa,
};
use serde_json::Value;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_roadchaos"))
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("roadchaos-rqa-modes-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A two-column table of `n` rows: a sine and a phase-shifted cosine of frequency `f`.
fn table(dir: &Path, name: &str, n: usize, f: f64) -> (PathBuf, Points) {
    let a: Vec<f64> = (0..n).map(|i| (f * i as f64).sin()).collect();
    let b: Vec<f64> = (0..n).map(|i| 0.5 * (f * i as f64 + 0.4).cos()).collect();
    let mut csv = String::from("a,b\n");
    for i in 0..n {
        csv.push_str(&format!("{},{}\n", a[i], b[i]));
    }
    let path = dir.join(name);
    std::fs::write(&path, csv).unwrap();
    (path, Points::from_columns(vec![a, b]).unwrap())
}

fn run(args: &[&str]) -> Output {
    bin().args(args).output().unwrap()
}

fn json(out: &Output) -> Value {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// A real read back from the JSON equals the library's (serde_json's parser may round the last
/// bit; the CSV tests compare bits).
fn same(json: &Value, value: f64) {
    let got = json.as_f64().unwrap();
    assert!(
        (got - value).abs() <= 1e-15 * value.abs(),
        "{got} against {value}"
    );
}

fn settings(eps: f64) -> Settings {
    Settings::new(Norm::Euclidean, eps, Profile::Paper)
}

#[test]
fn cross_and_joint_equal_the_library() {
    let dir = tmp("cj");
    let (x_path, x) = table(&dir, "x.csv", 600, 0.07);
    let (y_path, y) = table(&dir, "y.csv", 450, 0.071);
    let cross = json(&run(&[
        "rqa",
        s(&x_path),
        "--eps",
        "0.08",
        "--cross",
        s(&y_path),
    ]));
    let lib = cross_rqa(
        &x,
        &y,
        &settings(0.08),
        Engine::MatrixFree,
        &Progress::new(),
    )
    .unwrap();
    assert_eq!(cross["recurrence"], "cross");
    assert_eq!(cross["points"], 600);
    assert_eq!(cross["second_points"], 450);
    assert_eq!(cross["recurrences"].as_u64().unwrap(), lib.recurrences);
    assert_eq!(cross["cells"].as_u64().unwrap(), lib.cells);
    same(&cross["measures"]["DET"], lib.measures.det);
    same(&cross["measures"]["TREND"], lib.measures.trend);
    assert_eq!(
        cross["measures"]["Lmax"].as_u64().unwrap() as usize,
        lib.measures.l_max
    );
    assert_eq!(
        cross["measures"]["NMPRT"].as_u64().unwrap(),
        lib.measures.nmprt
    );
    assert_eq!(
        cross["second_input"]["bytes"].as_u64().unwrap(),
        std::fs::metadata(&y_path).unwrap().len()
    );
    // not the auto recurrence of x
    let auto = rqa(&x, &settings(0.08), Engine::MatrixFree, &Progress::new()).unwrap();
    assert_ne!(auto.recurrences, lib.recurrences);

    // TREND with another border: the library's, and recorded
    let wide = json(&run(&[
        "rqa",
        s(&x_path),
        "--eps",
        "0.08",
        "--trend-border",
        "300",
    ]));
    let mut c = settings(0.08);
    c.conventions.trend_border = 300;
    let lib = rqa(&x, &c, Engine::MatrixFree, &Progress::new()).unwrap();
    assert_eq!(wide["settings"]["trend_border"], 300);
    same(&wide["measures"]["TREND"], lib.measures.trend);
    assert_ne!(lib.measures.trend.to_bits(), auto.measures.trend.to_bits());

    // joint recurrence needs equal lengths: the second table's first 600 rows of a 700-row one
    let (z_path, _) = table(&dir, "z.csv", 700, 0.05);
    let joint = json(&run(&[
        "rqa",
        s(&x_path),
        "--rr",
        "0.05",
        "--joint",
        s(&z_path),
        "--limit",
        "600",
    ]));
    let z = {
        let a: Vec<f64> = (0..600).map(|i| (0.05 * i as f64).sin()).collect();
        let b: Vec<f64> = (0..600)
            .map(|i| 0.5 * (0.05 * i as f64 + 0.4).cos())
            .collect();
        Points::from_columns(vec![a, b]).unwrap()
    };
    let rr = Settings {
        threshold: roadchaos_rqa::Threshold::RecurrenceRate(0.05),
        ..settings(1.0)
    };
    let lib = joint_rqa(&x, &rr, &z, &rr, Engine::MatrixFree, &Progress::new()).unwrap();
    assert_eq!(joint["recurrence"], "joint");
    assert_eq!(joint["recurrences"].as_u64().unwrap(), lib.recurrences);
    same(&joint["measures"]["LAM"], lib.measures.lam);
    let ez = roadchaos_rqa::resolve_epsilon(&z, &rr, &Progress::new()).unwrap();
    same(&joint["second_epsilon"], ez);
    // each series at its own RR of 5 %: the joint rate is below both
    assert!(joint["measures"]["RR"].as_f64().unwrap() < 0.05);

    // unequal lengths are refused with both counts named
    let bad = run(&["rqa", s(&x_path), "--eps", "0.08", "--joint", s(&y_path)]);
    assert!(!bad.status.success());
    let msg = String::from_utf8_lossy(&bad.stderr);
    assert!(msg.contains("600") && msg.contains("450"), "{msg}");
}

/// `--window` with `--cross` and `--joint`: each window the library's windowed cross or joint
/// analysis, bit for bit, the second input recorded.
#[test]
fn windows_of_cross_and_joint_recurrence_equal_the_library() {
    let dir = tmp("wcj");
    let (x_path, x) = table(&dir, "x.csv", 500, 0.07);
    let (y_path, y) = table(&dir, "y.csv", 500, 0.09);
    let lib_s = Settings {
        threshold: roadchaos_rqa::Threshold::FractionOfStd(0.1),
        ..settings(1.0)
    };
    let none = Progress::new();
    for flag in ["--cross", "--joint"] {
        let args = [
            "rqa",
            s(&x_path),
            flag,
            s(&y_path),
            "--eps-std",
            "0.1",
            "--window",
            "200",
            "--step",
            "100",
            "--format",
            "csv",
        ];
        let out = run(&args);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let text = String::from_utf8(out.stdout).unwrap();
        let lib = if flag == "--cross" {
            windowed_cross_rqa(&x, &y, &lib_s, 200, 100, Engine::MatrixFree, &none)
        } else {
            windowed_joint_rqa(
                &x,
                &y,
                (&lib_s, &lib_s),
                200,
                100,
                Engine::MatrixFree,
                &none,
            )
        }
        .unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 1 + lib.len());
        assert_eq!(lib.len(), 4);
        for (line, w) in lines[1..].iter().zip(&lib) {
            let cells: Vec<&str> = line.split(',').collect();
            assert_eq!(cells[0], w.start.to_string());
            let bits = |k: usize| cells[k].parse::<f64>().unwrap().to_bits();
            assert_eq!(bits(2), w.analysis.epsilon.to_bits());
            assert_eq!(bits(3), w.analysis.measures.rr.to_bits());
            assert_eq!(bits(4), w.analysis.measures.det.to_bits());
        }
        let j = json(&run(&args[..args.len() - 2]));
        assert_eq!(j["recurrence"], &flag[2..]);
        assert_eq!(j["second_points"], 500);
        assert_eq!(j["windows"].as_array().unwrap().len(), 4);
    }
}

/// `--rr-tau`: the library's τ-recurrence rate, bit for bit: τ ≥ 0 of an auto-recurrence
/// matrix, every diagonal of a cross-recurrence one.
#[test]
fn rr_tau_is_the_librarys() {
    let dir = tmp("rrtau");
    let (x_path, x) = table(&dir, "x.csv", 300, 0.07);
    let (y_path, y) = table(&dir, "y.csv", 200, 0.09);
    let out = dir.join("tau.csv");
    let none = Progress::new();
    for cross in [false, true] {
        let mut args = vec!["rqa", s(&x_path), "--eps", "0.1", "--rr-tau", s(&out)];
        if cross {
            args.extend(["--cross", s(&y_path)]);
        }
        json(&run(&args));
        let lib = if cross {
            cross_rqa(&x, &y, &settings(0.1), Engine::MatrixFree, &none)
        } else {
            rqa(&x, &settings(0.1), Engine::MatrixFree, &none)
        }
        .unwrap();
        let text = std::fs::read_to_string(&out).unwrap();
        let mut lines = text.lines();
        assert_eq!(
            lines.next(),
            Some("tau [samples],RR_tau [1],recurrences,pairs")
        );
        let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
        let first: isize = if cross { -299 } else { 0 };
        assert_eq!(rows.len() as isize, lib.cols as isize - first);
        for (row, tau) in rows.iter().zip(first..) {
            assert_eq!(row[0], tau.to_string());
            let want = lib.tau_recurrence_rate(tau).unwrap();
            let got: f64 = row[1].parse().unwrap();
            assert!((got - want).abs() <= 1e-10 * want.max(1e-300), "τ = {tau}");
            let (c, cells) = lib.diagonal(tau).unwrap();
            assert_eq!(
                (row[2], row[3]),
                (c.to_string().as_str(), cells.to_string().as_str())
            );
        }
    }
}

#[test]
fn windows_and_rr_curve_equal_the_library() {
    let dir = tmp("wr");
    let (x_path, x) = table(&dir, "x.csv", 500, 0.07);
    let out = run(&[
        "rqa",
        s(&x_path),
        "--eps-std",
        "0.1",
        "--window",
        "200",
        "--step",
        "75",
        "--format",
        "csv",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert!(
        lines[0].starts_with("start,end,epsilon,RR,DET,"),
        "{}",
        lines[0]
    );
    let settings = Settings {
        threshold: roadchaos_rqa::Threshold::FractionOfStd(0.1),
        ..settings(1.0)
    };
    let lib = windowed_rqa(&x, &settings, 200, 75, Engine::MatrixFree, &Progress::new()).unwrap();
    // windows at 0, 75, 150, 225, 300 (300 + 200 = 500 fits)
    assert_eq!(lib.len(), 5);
    assert_eq!(lines.len(), 1 + lib.len());
    for (line, w) in lines[1..].iter().zip(&lib) {
        let cells: Vec<&str> = line.split(',').collect();
        assert_eq!(cells[0], w.start.to_string());
        assert_eq!(cells[1], (w.start + 200).to_string());
        assert_eq!(
            cells[2].parse::<f64>().unwrap().to_bits(),
            w.analysis.epsilon.to_bits()
        );
        assert_eq!(
            cells[4].parse::<f64>().unwrap().to_bits(),
            w.analysis.measures.det.to_bits()
        );
        // Lmax as an integer
        assert_eq!(cells[6], w.analysis.measures.l_max.to_string());
    }
    let j = json(&run(&[
        "rqa",
        s(&x_path),
        "--eps",
        "0.1",
        "--window",
        "200",
        "--step",
        "75",
    ]));
    assert_eq!(j["windows"].as_array().unwrap().len(), 5);
    assert_eq!(j["windows"][4]["start"], 300);
    assert_eq!(j["settings"]["threshold"]["kind"], "fixed");

    let eps = [0.02, 0.05, 0.1, 0.3];
    let curve = json(&run(&[
        "rqa",
        s(&x_path),
        "--rr-curve",
        "0.02,0.05,0.1,0.3",
        "--theiler",
        "3",
    ]));
    let mut conventions = Profile::Paper.conventions();
    conventions.theiler_rr = 3;
    conventions.theiler_diagonal = 3;
    conventions.theiler_vertical = 3;
    let lib = recurrence_rates(&x, Norm::Euclidean, &eps, &conventions, &Progress::new()).unwrap();
    let got: Vec<f64> = curve["rr_curve"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["RR"].as_f64().unwrap())
        .collect();
    assert_eq!(got.len(), 4);
    for (g, l) in got.iter().zip(&lib) {
        assert!((g - l).abs() <= 1e-15 * l.abs(), "{g} against {l}");
    }
    assert!(
        got.windows(2).all(|w| w[0] < w[1]),
        "RR grows with ε: {got:?}"
    );
    assert!(curve["settings"].get("threshold").is_none());
    assert_eq!(curve["settings"]["theiler_rr"], 3);
}

#[test]
fn refusals_name_the_values() {
    let dir = tmp("ref");
    let (x_path, _) = table(&dir, "x.csv", 100, 0.07);
    let x = s(&x_path);
    for (args, expect) in [
        (
            vec!["--eps", "0.1", "--window", "1", "--step", "1"],
            "--window 1",
        ),
        (
            vec!["--eps", "0.1", "--window", "10", "--step", "0"],
            "--step 0",
        ),
        (vec!["--eps", "0.1", "--window", "10"], "--step"),
        (vec!["--rr-curve", "0.1,-2"], "--rr-curve -2"),
        (vec!["--rr-curve", "0.1,nan"], "--rr-curve NaN"),
        (vec!["--eps", "0.1", "--rr-curve", "0.1"], "--rr-curve"),
        (vec!["--eps", "0.1", "--cross", x, "--joint", x], "--joint"),
        (
            vec![
                "--eps", "0.1", "--window", "10", "--step", "5", "--plot", "p.png",
            ],
            "--plot",
        ),
        (
            vec![
                "--eps",
                "0.1",
                "--window",
                "10",
                "--step",
                "5",
                "--histograms",
                "h.csv",
            ],
            "--histograms",
        ),
        (
            vec!["--eps", "0.1", "--cross", "/nonexistent/y.csv"],
            "/nonexistent/y.csv",
        ),
        // 100 points, diagonals 0 … 99: a border of 99 leaves one
        (
            vec!["--eps", "0.1", "--trend-border", "99"],
            "--trend-border 99",
        ),
        (
            vec![
                "--eps",
                "0.1",
                "--window",
                "20",
                "--step",
                "5",
                "--trend-border",
                "19",
            ],
            "20 x 20",
        ),
    ] {
        let out = run(&[&["rqa", x][..], &args].concat());
        // a usage error (2), or an input that cannot be read (3)
        let code = if expect.starts_with('/') { 3 } else { 2 };
        assert_eq!(out.status.code(), Some(code), "{args:?}");
        let msg = String::from_utf8_lossy(&out.stderr);
        assert!(msg.contains(expect), "{args:?}: {msg}");
    }
    // both tables from standard input cannot be
    let out = run(&["rqa", "-", "--eps", "0.1", "--cross", "-"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--cross -"));
    // the window larger than the series, named by the library
    let out = run(&["rqa", x, "--eps", "0.1", "--window", "101", "--step", "1"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("101"));
}

/// `--skeleton`: the library's `skeleton_rqa` (with `--joint`, `skeleton_joint_rqa`) of the
/// same points, said in the settings; the plot draws the skeleton; refused where it does not
/// apply.
#[test]
fn skeleton_is_the_librarys() {
    let dir = tmp("skeleton");
    let (x_path, x) = table(&dir, "x.csv", 400, 0.07);
    let out = json(&run(&["rqa", s(&x_path), "--eps", "0.1", "--skeleton"]));
    let lib = skeleton_rqa(&x, &settings(0.1), None, &Progress::new()).unwrap();
    let whole = rqa(&x, &settings(0.1), Engine::MatrixFree, &Progress::new()).unwrap();
    assert_eq!(out["settings"]["skeleton"], true);
    assert_eq!(out["recurrences"].as_u64().unwrap(), lib.recurrences);
    assert!(lib.recurrences < whole.recurrences);
    same(&out["measures"]["DET"], lib.measures.det);
    same(&out["measures"]["L"], lib.measures.l);
    same(&out["measures"]["LAM"], lib.measures.lam);
    let (y_path, y) = table(&dir, "y.csv", 400, 0.071);
    let joint = json(&run(&[
        "rqa",
        s(&x_path),
        "--eps",
        "0.1",
        "--joint",
        s(&y_path),
        "--skeleton",
    ]));
    let s01 = settings(0.1);
    let lib = skeleton_joint_rqa(&x, &s01, &y, &s01, None, &Progress::new()).unwrap();
    assert_eq!(joint["settings"]["skeleton"], true);
    assert_eq!(joint["recurrences"].as_u64().unwrap(), lib.recurrences);
    same(&joint["measures"]["DET"], lib.measures.det);
    same(&joint["measures"]["ENTR"], lib.measures.entr);
    let plain = json(&run(&["rqa", s(&x_path), "--eps", "0.1"]));
    assert!(plain["settings"].get("skeleton").is_none());
    let png = dir.join("skeleton.png");
    json(&run(&[
        "rqa",
        s(&x_path),
        "--eps",
        "0.1",
        "--skeleton",
        "--plot",
        s(&png),
    ]));
    assert!(std::fs::metadata(&png).unwrap().len() > 0);
    for other in [
        ["--cross", s(&x_path)],
        ["--window", "100"],
        ["--surrogates", "5"],
        ["--engine", "dense"],
    ] {
        let mut args = vec!["rqa", s(&x_path), "--eps", "0.1", "--skeleton"];
        args.extend(other);
        let o = run(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(
            String::from_utf8_lossy(&o.stderr).contains("'--skeleton' cannot be used with"),
            "{}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
    // the lines' memory is checked before they are stored: chaos at a wide ε, 3000 points,
    // some 10⁵ lines in the 4 MB allowed beside the two matrices
    let chaos: String = std::iter::successors(Some(0.3f64), |x| Some(4.0 * x * (1.0 - x)))
        .take(3000)
        .map(|x| format!("{x}\n"))
        .collect();
    let chaos_path = dir.join("chaos.csv");
    std::fs::write(&chaos_path, format!("x\n{chaos}")).unwrap();
    let o = run(&[
        "rqa",
        s(&chaos_path),
        "--eps",
        "0.1",
        "--skeleton",
        "--max-memory",
        "4",
    ]);
    assert_eq!(o.status.code(), Some(2), "{o:?}");
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("diagonal lines"),
        "{o:?}"
    );
}
