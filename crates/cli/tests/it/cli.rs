//! The `roadchaos` binary end to end: a CSV in, the measures out, equal to the library's.

use std::process::Command;

use roadchaos_parallel::Progress;
use roadchaos_rqa::{Engine, Norm, Points, Profile, Settings, rqa};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_roadchaos"))
}

fn tmp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("roadchaos-cli-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn series() -> (Vec<f64>, Vec<f64>) {
    let y: Vec<f64> = (0..800).map(|i| (0.07 * i as f64).sin()).collect();
    let x2: Vec<f64> = (0..800)
        .map(|i| 0.5 * (0.07 * i as f64 + 0.4).cos())
        .collect();
    (y, x2)
}

/// The paper's four Table-1 measures from a CSV with two columns, as JSON, equal to the library.
#[test]
fn table1_measures_from_csv() {
    let dir = tmp("t1");
    let (y, x2) = series();
    let mut csv = String::from("t,y,x2\n");
    for i in 0..y.len() {
        csv.push_str(&format!("{},{},{}\n", i, y[i], x2[i]));
    }
    let input = dir.join("in.csv");
    std::fs::write(&input, csv).unwrap();
    let out = dir.join("out.json");
    let hist = dir.join("hist.csv");
    let plot = dir.join("rp.png");
    let status = bin()
        .args([
            "rqa",
            input.to_str().unwrap(),
            "--columns",
            "2,3",
            "--eps",
            "0.05",
            "--profile",
            "paper",
        ])
        .args([
            "--output",
            out.to_str().unwrap(),
            "--histograms",
            hist.to_str().unwrap(),
            "--plot",
            plot.to_str().unwrap(),
        ])
        .status()
        .unwrap();
    assert!(status.success());
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let p = Points::from_columns(vec![y, x2]).unwrap();
    let a = rqa(
        &p,
        &Settings::new(Norm::Euclidean, 0.05, Profile::Paper),
        Engine::MatrixFree,
        &Progress::new(),
    )
    .unwrap();
    for (name, want) in [
        ("RR", a.measures.rr),
        ("DET", a.measures.det),
        ("LAM", a.measures.lam),
        ("ENTR", a.measures.entr),
    ] {
        let got = v["measures"][name].as_f64().unwrap();
        assert_eq!(got.to_bits(), want.to_bits(), "{name}");
    }
    assert_eq!(v["settings"]["theiler_diagonal"], 0);
    assert!(
        std::fs::read_to_string(&hist)
            .unwrap()
            .starts_with("length,diagonal,vertical,white\n")
    );
    let png = std::fs::read(&plot).unwrap();
    assert_eq!(&png[1..4], b"PNG");
    let _ = std::fs::remove_dir_all(dir);
}

/// Delay embedding of one column, CSV output, a profile override.
#[test]
fn embedding_and_csv_output() {
    let (y, _) = series();
    let text: String = y.iter().map(|v| format!("{v}\n")).collect();
    let dir = tmp("emb");
    let input = dir.join("x.txt");
    std::fs::write(&input, text).unwrap();
    let out = bin()
        .args([
            "rqa",
            input.to_str().unwrap(),
            "--column",
            "1",
            "--dim",
            "3",
            "--delay",
            "4",
            "--rr",
            "0.05",
        ])
        .args([
            "--profile",
            "recurrenceanalysis",
            "--format",
            "csv",
            "--norm",
            "max",
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let mut lines = text.lines();
    assert!(lines.next().unwrap().starts_with("epsilon,RR,DET"));
    let values: Vec<f64> = lines
        .next()
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    assert!(values[1] >= 0.05 && values[1] < 0.051, "RR {}", values[1]);
    let _ = std::fs::remove_dir_all(dir);
}

/// Clear errors before any work: a memory limit, a missing threshold, a bad column.
#[test]
fn refusals() {
    let dir = tmp("err");
    let input = dir.join("x.txt");
    std::fs::write(
        &input,
        (0..3000)
            .map(|i| format!("{}\n", (i as f64).sin()))
            .collect::<String>(),
    )
    .unwrap();
    let run = |extra: &[&str]| {
        let o = bin()
            .args(["rqa", input.to_str().unwrap()])
            .args(extra)
            .output()
            .unwrap();
        (
            o.status.success(),
            String::from_utf8_lossy(&o.stderr).to_string(),
        )
    };
    let (ok, err) = run(&["--eps", "0.1", "--engine", "dense", "--max-memory", "0"]);
    assert!(!ok && err.contains("over the limit"), "{err}");
    let (ok, err) = run(&[]);
    assert!(!ok && err.contains("give a threshold"), "{err}");
    let (ok, err) = run(&["--eps", "0.1", "--columns", "3"]);
    assert!(!ok && err.contains("column 3 does not exist"), "{err}");
    let (ok, err) = run(&["--eps", "-1"]);
    assert!(
        !ok && err.contains("--eps -1: must be finite and > 0"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn help_reads_like_a_manual() {
    let o = bin().args(["rqa", "--help"]).output().unwrap();
    let text = String::from_utf8(o.stdout).unwrap();
    for needle in ["--profile", "--theiler", "--rr", "--max-memory", "Example"] {
        assert!(text.contains(needle), "{needle} missing from --help");
    }
}

/// `roadchaos basin`: the CSV lists the grid with the library's escape times, and the JSON
/// summary carries the library's integrity measures.
#[test]
fn basin_subcommand_matches_the_library() {
    let dir = tmp("basin");
    let out = dir.join("basin.csv");
    let run = bin()
        .args([
            "basin",
            "--omega",
            "1.5",
            "--a",
            "0.1",
            "--y0",
            "-0.3:0.3:9",
        ])
        .args(["--v0", "-0.2:0.2:7", "--time", "100", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let summary: serde_json::Value = serde_json::from_slice(&run.stdout).unwrap();
    let axis = |s: &str| s.parse::<roadchaos_escape::Axis>().unwrap().values();
    let car = roadchaos_model::QuarterCarOscillator::new(
        roadchaos_model::presets::PAPER,
        roadchaos_model::Variant::AsPrinted,
    )
    .unwrap();
    let b = roadchaos_escape::basin(
        &car,
        1.5,
        0.1,
        &axis("-0.3:0.3:9"),
        &axis("-0.2:0.2:7"),
        0.01,
        100.0,
        &Progress::new(),
    )
    .unwrap();
    assert_eq!(
        summary["GIM"].as_f64().unwrap().to_bits(),
        b.gim().to_bits()
    );
    assert_eq!(
        summary["IF"].as_f64().unwrap().to_bits(),
        b.integrity_factor().to_bits()
    );
    let text = std::fs::read_to_string(&out).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("y0 [initial],v0 [initial],escape_time [time],in_well")
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 9 * 7);
    let mut escaped = 0;
    for ((r, t), inn) in rows.iter().zip(&b.escape).zip(&b.in_well) {
        match t {
            Some(t) => {
                let v: f64 = r[2].parse().unwrap();
                assert!((v - t).abs() <= 1e-9 * t.abs().max(1.0));
                escaped += 1;
            }
            None => assert_eq!(r[2], "", "no sentinel for an orbit that stayed"),
        }
        assert_eq!(r[3], if *inn { "true" } else { "false" });
    }
    assert!(escaped > 0 && escaped < rows.len(), "{escaped} escaped");
    let _ = std::fs::remove_dir_all(dir);
}

/// `--plot` with `--rr` draws the matrix at the ε the analysis resolved: the same image as
/// `--eps` with that ε given directly.
#[test]
fn plot_with_rr_uses_the_resolved_epsilon() {
    let dir = tmp("plot-rr");
    let (y, x2) = series();
    let mut csv = String::from("y,x2\n");
    for (a, b) in y.iter().zip(&x2).take(300) {
        csv.push_str(&format!("{a},{b}\n"));
    }
    let input = dir.join("in.csv");
    std::fs::write(&input, csv).unwrap();
    let run = |threshold: [&str; 2], png: &str| {
        let out = bin()
            .arg("rqa")
            .arg(&input)
            .args(threshold)
            .arg("--plot")
            .arg(dir.join(png))
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        v["epsilon"].as_f64().unwrap()
    };
    let eps = run(["--rr", "0.05"], "rr.png");
    let eps_text = format!("{eps:?}");
    assert_eq!(
        run(["--eps", &eps_text], "eps.png").to_bits(),
        eps.to_bits()
    );
    let (a, b) = (
        std::fs::read(dir.join("rr.png")).unwrap(),
        std::fs::read(dir.join("eps.png")).unwrap(),
    );
    assert!(a.len() > 100);
    assert_eq!(a, b);
    let _ = std::fs::remove_dir_all(dir);
}

/// The JSON says what made it, structured: the input's path and SHA-256, the program's version
/// and git revision, the threshold as the user gave it with the ε it resolved to, labels (not
/// Rust names) for the conventions, counts as integers, no negative zero.
#[test]
fn json_records_input_program_and_settings_structured() {
    let dir = tmp("prov");
    let input = dir.join("one.csv");
    // at ε = 0.5 its only diagonal line outside the line of identity has length 2: ENTR = 0
    let text = "1.0,2.0\n1.5,2.5\n0.3,0.1\n1.2,2.2\n0.9,1.1\n".to_string();
    std::fs::write(&input, &text).unwrap();
    let run = |threshold: &[&str]| -> (String, serde_json::Value) {
        let o = bin()
            .arg("rqa")
            .arg(&input)
            .args(threshold)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let body = String::from_utf8(o.stdout).unwrap();
        let v = serde_json::from_str(&body).unwrap();
        (body, v)
    };
    let (body, v) = run(&["--eps", "0.5"]);
    assert_eq!(v["input"]["path"], input.display().to_string());
    assert_eq!(v["input"]["bytes"], text.len());
    assert_eq!(
        v["input"]["sha256"],
        roadchaos_files::sha256_hex(text.as_bytes())
    );
    assert_eq!(v["program"]["name"], "roadchaos");
    assert_eq!(v["program"]["version"], env!("CARGO_PKG_VERSION"));
    assert!(v["program"]["git_revision"].is_string());
    assert_eq!(v["settings"]["threshold"]["kind"], "fixed");
    assert_eq!(v["settings"]["threshold"]["epsilon"], 0.5);
    assert_eq!(v["settings"]["norm"], "euclidean");
    assert_eq!(v["settings"]["comparison"], "less-equal");
    for count in ["Lmax", "Vmax", "Wmax"] {
        assert!(
            v["measures"][count].is_u64(),
            "{count}: {}",
            v["measures"][count]
        );
    }
    assert_eq!(v["measures"]["ENTR"].as_f64().unwrap().to_bits(), 0);
    assert!(!body.contains("-0.0"), "{body}");
    let (_, v) = run(&["--rr", "0.2"]);
    let t = &v["settings"]["threshold"];
    assert_eq!(t["kind"], "recurrence-rate");
    assert_eq!(t["target"], 0.2);
    assert_eq!(t["epsilon"], v["epsilon"]);
    let _ = std::fs::remove_dir_all(dir);
}
