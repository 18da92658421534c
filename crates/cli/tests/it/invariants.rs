//! `roadchaos invariants` end to end: the numbers are the library's, bit for bit; the tables
//! read as pandas reads them; an option of a method that is not run, and every bad value, is
//! refused before anything is written.

use std::path::{Path, PathBuf};

use roadchaos_files::{Delimiter, ReadOptions, read_data};
use roadchaos_rqa::{
    CorrelationSettings, Embedded, InvariantSettings, KantzRadius, Norm, Points, ScalingRule,
    invariants,
};
use serde_json::Value;

use crate::common::{ok, refused, run, s, tmp};
use roadchaos_parallel::Progress;

/// The Hénon map's x as a one-column table; returns the path and the values.
fn henon(dir: &Path, n: usize) -> (PathBuf, Vec<f64>) {
    let (mut x, mut y) = (0.1f64, 0.0f64);
    let mut out = Vec::new();
    for i in 0..n + 500 {
        (x, y) = (1.0 - 1.4 * x * x + y, 0.3 * x);
        if i >= 500 {
            out.push(x);
        }
    }
    let csv: String = std::iter::once("x\n".to_owned())
        .chain(out.iter().map(|v| format!("{v:e}\n")))
        .collect();
    let path = dir.join("henon.csv");
    std::fs::write(&path, csv).unwrap();
    (path, out)
}

fn bits(v: &Value) -> u64 {
    v.as_f64().unwrap().to_bits()
}

#[test]
fn estimates_and_tables_are_the_librarys() {
    let dir = tmp("invariants", "library");
    let (path, x) = henon(&dir, 3000);
    let (curves, sums) = (dir.join("div.csv"), dir.join("c.csv"));
    let out = run(&[
        "invariants",
        s(&path),
        "--column",
        "1",
        "--dim",
        "2",
        "--delay",
        "1",
        "--curves",
        s(&curves),
        "--sums",
        s(&sums),
    ]);
    let j: Value = serde_json::from_str(&ok(&out)).unwrap();
    let p = Points::delay_embedding(&x, 2, 1).unwrap();
    let settings = InvariantSettings {
        norm: Norm::Euclidean,
        dt: 1.0,
        theiler: None,
        horizon: None,
        rosenstein: true,
        kantz: Some(KantzRadius::Neighbours(10.0)),
        correlation: Some((vec![2, 3, 4], CorrelationSettings::default())),
        rule: ScalingRule::default(),
    };
    let embedded = Embedded {
        series: &x,
        delay: 1,
    };
    let lib = invariants(&p, Some(embedded), &settings, &Progress::new()).unwrap();
    let r = lib.rosenstein.as_ref().unwrap();
    assert_eq!(
        bits(&j["rosenstein"]["exponent"]),
        r.exponent.unwrap().to_bits()
    );
    let (eps, k) = lib.kantz.as_ref().unwrap();
    assert_eq!(bits(&j["kantz"]["exponent"]), k.exponent.unwrap().to_bits());
    assert_eq!(bits(&j["kantz"]["epsilon"]), eps.to_bits());
    assert_eq!(j["theiler"], lib.divergence.theiler);
    assert_eq!(j["horizon"], lib.divergence.horizon);
    let c = lib.correlation.as_ref().unwrap();
    for (d, fit) in c.dimension.iter().enumerate() {
        let got = &j["correlation"]["dimensions"][d];
        assert_eq!(got["m"], c.dims[d]);
        assert_eq!(bits(&got["D2"]), fit.unwrap().slope.to_bits());
    }
    for (d, k2) in c.entropy.iter().enumerate() {
        assert_eq!(
            bits(&j["correlation"]["entropy"][d]["K2"]),
            k2.unwrap().to_bits()
        );
    }
    // the curves as a table: one row per step, the library's curve to the text's ten digits
    let opts = ReadOptions {
        delimiter: Some(Delimiter::Comma),
        ..ReadOptions::default()
    };
    let t = read_data(&std::fs::read(&curves).unwrap(), &opts).unwrap();
    assert_eq!(t.columns.len(), 6);
    assert_eq!(t.columns[0].len(), lib.divergence.horizon + 1);
    for (got, want) in t.columns[2].iter().zip(&r.divergence.curve) {
        assert!((got - want).abs() <= 1e-9 * want.abs());
    }
    assert_eq!(t.columns[3][0] as usize, r.divergence.references[0]);
    let t = read_data(&std::fs::read(&sums).unwrap(), &opts).unwrap();
    assert_eq!(t.columns.len(), 1 + c.dims.len());
    assert_eq!(t.columns[0].len(), c.eps.len());
    // λ₁ of Hénon (0.419) within 5 % by both methods, from the command line
    for m in ["rosenstein", "kantz"] {
        let lambda = j[m]["exponent"].as_f64().unwrap();
        assert!((lambda - 0.419).abs() < 0.05 * 0.419, "{m}: {lambda}");
    }
}

#[test]
fn one_method_alone_and_a_fixed_radius() {
    let dir = tmp("invariants", "one");
    let (path, _) = henon(&dir, 2000);
    let out = run(&[
        "invariants",
        s(&path),
        "--column",
        "1",
        "--dim",
        "2",
        "--methods",
        "kantz",
        "--kantz-eps",
        "0.01",
        "--theiler",
        "5",
        "--horizon",
        "15",
        "--dt",
        "0.5",
    ]);
    let j: Value = serde_json::from_str(&ok(&out)).unwrap();
    assert!(j.get("rosenstein").is_none() && j.get("correlation").is_none());
    assert_eq!(j["kantz"]["epsilon"].as_f64(), Some(0.01));
    assert_eq!(
        (j["theiler"].as_u64(), j["horizon"].as_u64()),
        (Some(5), Some(15))
    );
    // per time unit: twice the per-step exponent at dt = 0.5
    let lambda = j["kantz"]["exponent"].as_f64().unwrap();
    assert!((lambda / 2.0 - 0.419).abs() < 0.05 * 0.419, "{lambda}");
}

#[test]
fn options_that_do_not_apply_and_bad_values_are_refused() {
    let dir = tmp("invariants", "refused");
    let (path, _) = henon(&dir, 500);
    let p = s(&path);
    let curves = dir.join("curves.csv");
    for (args, says) in [
        (
            vec!["--methods", "rosenstein", "--kantz-eps", "0.1"],
            "--kantz-eps applies to kantz",
        ),
        (
            vec!["--methods", "kantz", "--dims", "2,3"],
            "--dims applies to correlation",
        ),
        (
            vec!["--methods", "correlation", "--horizon", "5"],
            "--horizon applies to rosenstein or kantz",
        ),
        (
            vec!["--methods", "correlation", "--curves", s(&curves)],
            "--curves applies",
        ),
        (
            vec!["--methods", "rosenstein", "--sums", s(&curves)],
            "--sums applies",
        ),
        (
            vec!["--columns", "1", "--dims", "2"],
            "--dims embeds a scalar series",
        ),
        (vec!["--dt", "0"], "--dt 0"),
        (vec!["--dt", "nan"], "--dt NaN"),
        (vec!["--kantz-eps", "-1"], "--kantz-eps -1"),
        (vec!["--kantz-neighbours", "0"], "--kantz-neighbours 0"),
        (vec!["--column", "1", "--dims", "3,2"], "--dims 3,2"),
        (vec!["--tolerance", "0"], "--tolerance 0"),
        (vec!["--min-points", "2"], "--min-points 2"),
        (vec!["--saturation", "1.5"], "--saturation 1.5"),
        (vec!["--per-decade", "0"], "--per-decade 0"),
        (vec!["--horizon", "0"], "--horizon 0"),
        (vec!["--column", "1", "--horizon", "600"], "a series of"),
    ] {
        let mut all = vec!["invariants", p];
        all.extend(&args);
        let err = refused(&all);
        assert!(err.contains(says), "{args:?}: {err}");
        assert!(!curves.exists(), "{args:?} left {curves:?} behind");
    }
}
