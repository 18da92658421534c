//! `roadchaos sweep`, `sweep-merge` and `simulate` as a user runs them: a tiled sweep merged
//! equals the untiled one, reruns skip finished tiles, merges refuse missing tiles, the table
//! has labels and empty cells instead of sentinels, and both models run.

use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_roadchaos"))
}

fn tmp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("roadchaos-sweep-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn sweep(out: &std::path::Path, tile: &str, extra: &[&str]) -> std::process::Output {
    bin()
        .args([
            "sweep",
            "--omega",
            "1:2:4",
            "--a",
            "0.001:0.5:3",
            "--time",
            "200",
            "--tile",
            tile,
        ])
        .args(extra)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap()
}

fn merge(out: &std::path::Path, n: &str) -> std::process::Output {
    bin().arg("sweep-merge").arg(out).arg(n).output().unwrap()
}

#[test]
fn tiled_equals_untiled_and_reruns_resume() {
    let (whole, tiled) = (tmp("whole"), tmp("tiled"));
    assert!(sweep(&whole, "0/1", &[]).status.success());
    assert!(merge(&whole, "1").status.success());
    let one = std::fs::read_to_string(whole.join("sweep.csv")).unwrap();
    for i in 0..3 {
        assert!(sweep(&tiled, &format!("{i}/3"), &[]).status.success());
    }
    assert!(merge(&tiled, "3").status.success());
    let three = std::fs::read_to_string(tiled.join("sweep.csv")).unwrap();
    assert_eq!(one, three);
    assert_eq!(one.lines().count(), 1 + 4 * 3); // header, 4 × 3 points
    let mut lines = one.lines();
    let header = lines.next().unwrap();
    assert!(header.starts_with("omega [rad/time],a [forcing amplitude],class,class_code"));
    for line in lines {
        let f: Vec<&str> = line.split(',').collect();
        let label = f[2];
        let code: u8 = f[3].parse().unwrap();
        assert_eq!(
            [
                "periodic",
                "quasi-periodic",
                "chaotic",
                "escaped",
                "undecided"
            ][usize::from(code)],
            label
        );
        // an escape time exactly where the class is escaped, never a -1
        assert_eq!(f[4].is_empty(), label != "escaped", "{line}");
        assert!(!line.contains("-1.0000000000e0"));
    }
    let sidecar: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(tiled.join("sweep.json")).unwrap()).unwrap();
    assert_eq!(sidecar["settings"]["model"]["model"], "quarter-car");
    // what made it, outside the settings (tiles of one sweep merge across builds' sidecars)
    assert_eq!(sidecar["program"]["name"], "roadchaos");
    assert_eq!(sidecar["program"]["version"], env!("CARGO_PKG_VERSION"));
    assert!(sidecar["settings"].get("program").is_none());
    // a rerun leaves a whole tile alone; a damaged one is recomputed
    let p = tiled.join("tile-0001-of-0003.csv");
    let before = std::fs::metadata(&p).unwrap().modified().unwrap();
    assert!(sweep(&tiled, "1/3", &[]).status.success());
    assert_eq!(std::fs::metadata(&p).unwrap().modified().unwrap(), before);
    std::fs::write(&p, "omega,a\n1,").unwrap();
    assert!(sweep(&tiled, "1/3", &[]).status.success());
    assert!(merge(&tiled, "3").status.success());
    assert_eq!(
        std::fs::read_to_string(tiled.join("sweep.csv")).unwrap(),
        one
    );
    // a missing tile is an error naming it
    std::fs::remove_file(&p).unwrap();
    let e = merge(&tiled, "3");
    assert!(!e.status.success());
    assert!(String::from_utf8_lossy(&e.stderr).contains("tile 1 of 3 missing"));
    // a tile short of a row, or made with other settings, is refused
    assert!(sweep(&tiled, "1/3", &[]).status.success());
    let q = tiled.join("tile-0002-of-0003.csv");
    let whole_text = std::fs::read_to_string(&q).unwrap();
    let short: String = whole_text
        .lines()
        .take(2)
        .map(|l| format!("{l}\n"))
        .collect();
    std::fs::write(&q, short).unwrap();
    let e = merge(&tiled, "3");
    let err = String::from_utf8_lossy(&e.stderr);
    assert!(
        err.contains("tile 2 of 3") && err.contains("damaged"),
        "{e:?}"
    );
    assert_eq!(e.status.code(), Some(3));
    std::fs::write(&q, &whole_text).unwrap();
    assert!(merge(&tiled, "3").status.success());
    // a rerun with other settings into the folder is refused (exit 5) naming the difference,
    // and with --overwrite makes a tile that the merge refuses
    let e = sweep(&tiled, "2/3", &["--full-length"]);
    assert_eq!(e.status.code(), Some(5));
    assert!(
        String::from_utf8_lossy(&e.stderr).contains("run_length: {\"settling\""),
        "{e:?}"
    );
    assert!(
        sweep(&tiled, "2/3", &["--full-length", "--overwrite"])
            .status
            .success()
    );
    let e = merge(&tiled, "3");
    assert!(
        String::from_utf8_lossy(&e.stderr).contains("other settings"),
        "{e:?}"
    );
    let bad = sweep(&tmp("bad"), "3/3", &[]);
    assert!(String::from_utf8_lossy(&bad.stderr).contains("0 <= i < n"));
    let bad = bin()
        .args(["sweep", "--omega", "-1:2:3"])
        .arg("--out")
        .arg(tmp("neg"))
        .output()
        .unwrap();
    assert!(!bad.status.success());
    for d in [whole, tiled] {
        let _ = std::fs::remove_dir_all(d);
    }
}

/// `--full-length` and early stopping give the same classes on this small grid, and the
/// Helmholtz-Thompson oscillator sweeps through the same command.
#[test]
fn full_length_and_helmholtz() {
    let (a, b, c) = (tmp("settle"), tmp("full"), tmp("ht"));
    assert!(sweep(&a, "0/1", &[]).status.success());
    assert!(sweep(&b, "0/1", &["--full-length"]).status.success());
    let classes = |d: &std::path::Path| -> Vec<String> {
        std::fs::read_to_string(d.join("tile-0000-of-0001.csv"))
            .unwrap()
            .lines()
            .skip(1)
            .map(|l| l.split(',').nth(2).unwrap().to_owned())
            .collect()
    };
    assert_eq!(classes(&a), classes(&b));
    let ht = sweep(&c, "0/1", &["--model", "helmholtz", "--beta", "0.1"]);
    assert!(
        ht.status.success(),
        "{}",
        String::from_utf8_lossy(&ht.stderr)
    );
    let cl = classes(&c);
    assert!(cl.contains(&"periodic".to_string()) && cl.contains(&"escaped".to_string()));
    for d in [a, b, c] {
        let _ = std::fs::remove_dir_all(d);
    }
}

/// `roadchaos simulate`: point '2' escapes (the sidecar says when, and the samples stop there);
/// point '1' does not; a wrong initial state is refused.
#[test]
fn simulate_reports_the_escape() {
    let d = tmp("sim");
    let run = |a: &str, name: &str| {
        bin()
            .args([
                "simulate",
                "--omega",
                "1.5",
                "--a",
                a,
                "--duration",
                "1000",
                "--dt",
                "0.5",
            ])
            .arg("--out")
            .arg(d.join(name))
            .output()
            .unwrap()
    };
    assert!(run("0.5", "p.csv").status.success());
    let side: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("p.json")).unwrap()).unwrap();
    let te = side["run"]["escaped_at"].as_f64().unwrap();
    let text = std::fs::read_to_string(d.join("p.csv")).unwrap();
    let last: f64 = text
        .lines()
        .last()
        .unwrap()
        .split(',')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!(
        last <= te && te < last + 0.5,
        "last sample {last}, escape {te}"
    );
    assert!(text.starts_with("t [time],y [a units]"));
    assert!(run("0.08", "q.csv").status.success());
    let side: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("q.json")).unwrap()).unwrap();
    assert!(side["run"]["escaped_at"].is_null());
    assert_eq!(
        std::fs::read_to_string(d.join("q.csv"))
            .unwrap()
            .lines()
            .count(),
        2002
    );
    let bad = bin()
        .args(["simulate", "--initial", "0,0"])
        .arg("--out")
        .arg(d.join("r.csv"))
        .output()
        .unwrap();
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("the model has 4"));
    let _ = std::fs::remove_dir_all(d);
}
