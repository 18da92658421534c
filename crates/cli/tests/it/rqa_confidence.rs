//! `roadchaos rqa … --window W --step S --confidence DRAWS` end to end: the band and the
//! windows' p-values are the library's, bit for bit; the refusals name the option.

use roadchaos_rqa::{Engine, Norm, Points, Profile, Settings, line_bootstrap, windowed_rqa};
use serde_json::Value;

use crate::common::{ok, refused, run, s, tmp};
use roadchaos_parallel::Progress;

#[test]
fn band_and_p_values_are_the_librarys() {
    let dir = tmp("rqa-confidence", "library");
    let mut z = 0.3;
    let x: Vec<f64> = (0..2400)
        .map(|i| {
            z = 4.0 * z * (1.0 - z);
            // a change of regime half way: a period-4 orbit
            if i < 1200 { z } else { (i % 4) as f64 / 4.0 }
        })
        .collect();
    let path = dir.join("x.csv");
    std::fs::write(
        &path,
        x.iter().map(|v| format!("{v}\n")).collect::<String>(),
    )
    .unwrap();
    let args = |format: &str| {
        vec![
            "rqa".to_owned(),
            s(&path).to_owned(),
            "--column".into(),
            "1".into(),
            "--dim".into(),
            "2".into(),
            "--delay".into(),
            "1".into(),
            "--eps".into(),
            "0.05".into(),
            "--window".into(),
            "400".into(),
            "--step".into(),
            "200".into(),
            "--confidence".into(),
            "199".into(),
            "--seed".into(),
            "4".into(),
            "--format".into(),
            format.into(),
        ]
    };
    let json_args = args("json");
    let v: Value = serde_json::from_str(&ok(&run(&json_args
        .iter()
        .map(String::as_str)
        .collect::<Vec<_>>())))
    .unwrap();
    let p = Points::delay_embedding(&x, 2, 1).unwrap();
    let settings = Settings::new(Norm::Euclidean, 0.05, Profile::Paper);
    let windows = windowed_rqa(
        &p,
        &settings,
        400,
        200,
        Engine::MatrixFree,
        &Progress::new(),
    )
    .unwrap();
    let band = line_bootstrap(&windows, &settings.conventions, 199, 4).unwrap();
    let c = &v["confidence"];
    assert_eq!(c["draws"].as_u64(), Some(199));
    assert_eq!(c["seed"].as_u64(), Some(4));
    assert_eq!(
        c["lines_per_sample"]["diagonal"].as_u64(),
        Some(band.lines[0])
    );
    for (name, values) in band.values() {
        let mut sorted = values.clone();
        sorted.sort_by(f64::total_cmp);
        let median = sorted[99]; // h = (199 − 1) · 0.5: the 100th value itself
        let q = c["bands"][name]["quantiles"][2].as_f64().unwrap();
        assert_eq!(
            q.to_bits(),
            median.to_bits(),
            "{name}: the median of 199 samples"
        );
    }
    let listed = v["windows"].as_array().unwrap();
    assert_eq!(listed.len(), windows.len());
    let mut outside = 0;
    for (entry, w) in listed.iter().zip(&windows) {
        for (name, s) in band.significance(w) {
            let p = entry["p_two_sided"][name].as_f64().unwrap();
            assert_eq!(
                p.to_bits(),
                s.p_two_sided.to_bits(),
                "{name} at {}",
                w.start
            );
        }
        // windows wholly in one regime leave the pooled band (the one across the change may not)
        let pure = w.start + 400 <= 1200 || w.start >= 1200;
        outside += usize::from(pure && band.significance(w)[0].1.p_two_sided <= 0.01);
    }
    let pure = windows
        .iter()
        .filter(|w| w.start + 400 <= 1200 || w.start >= 1200)
        .count();
    assert_eq!(outside, pure, "both regimes leave the pooled band");

    let csv_args = args("csv");
    let csv = ok(&run(&csv_args
        .iter()
        .map(String::as_str)
        .collect::<Vec<_>>()));
    let mut lines = csv.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = head.iter().position(|h| *h == "DET_p_two_sided").unwrap();
    assert!(!head.contains(&"RR_p_two_sided"), "RR is no line measure");
    for (line, w) in lines.zip(&windows) {
        let cell: f64 = line.split(',').nth(col).unwrap().parse().unwrap();
        assert_eq!(
            cell.to_bits(),
            band.significance(w)[0].1.p_two_sided.to_bits()
        );
    }
}

#[test]
fn refusals_name_the_option() {
    let dir = tmp("rqa-confidence", "refusals");
    let path = dir.join("x.csv");
    std::fs::write(
        &path,
        (0..100)
            .map(|i| format!("{}\n", (i % 7) as f64))
            .collect::<String>(),
    )
    .unwrap();
    let e = refused(&["rqa", s(&path), "--eps", "0.1", "--confidence", "99"]);
    assert!(e.contains("--window"), "{e}");
    let e = refused(&[
        "rqa",
        s(&path),
        "--eps",
        "0.1",
        "--window",
        "50",
        "--step",
        "10",
        "--confidence",
        "0",
    ]);
    assert!(e.contains("--confidence 0"), "{e}");
    let e = refused(&["rqa", s(&path), "--eps", "0.1", "--seed", "3"]);
    assert!(e.contains("--seed"), "{e}");
}
