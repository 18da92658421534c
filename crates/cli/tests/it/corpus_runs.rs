//! The bad-input corpus of the newer commands' runs (`ride`, `escape-map`, `bifurcation`,
//! `simulate`, `sweep`, `basin`, `rqa`'s surrogates and bands): each case was a panic, an abort,
//! a hang or a silently wrong result before it was refused; each asserts its exit code, its
//! message and that nothing is left behind (docs/reliability.md).

use std::process::{Command, Stdio};

use crate::corpus::{Case, case, run_cases};

/// A sine of 40 samples, long enough for windows and surrogates.
const SERIES40: &[u8] = b"t,y\n0,0.0000\n1,0.2955\n2,0.5646\n3,0.7833\n4,0.9320\n5,0.9975\n6,0.9738\n7,0.8632\n8,0.6755\n9,0.4274\n10,0.1411\n11,-0.1577\n12,-0.4425\n13,-0.6878\n14,-0.8716\n15,-0.9775\n16,-0.9962\n17,-0.9258\n18,-0.7728\n19,-0.5507\n20,-0.2794\n21,0.0168\n22,0.3115\n23,0.5784\n24,0.7937\n25,0.9380\n26,0.9985\n27,0.9699\n28,0.8546\n29,0.6630\n30,0.4121\n31,0.1245\n32,-0.1743\n33,-0.4575\n34,-0.6999\n35,-0.8797\n36,-0.9809\n37,-0.9946\n38,-0.9193\n39,-0.7620\n";

/// Every case, by class: A panics, B requests too large to hold, C runs too long to finish,
/// D steps and tolerances that give wrong results.
const CASES: &[Case] = &[
    case(
        &[
            "ride",
            "--class",
            "D",
            "--length",
            "200",
            "--waviness",
            "400",
            "--out",
            "{dir}/r",
        ],
        b"",
        2,
        "--waviness: parameter waviness must lie in [0, 10], got 400",
    ),
    case(
        &[
            "ride",
            "--class",
            "D",
            "--length",
            "200",
            "--waviness",
            "300",
            "--out",
            "{dir}/r",
        ],
        b"",
        2,
        "--waviness: parameter waviness must lie in [0, 10], got 300",
    ),
    case(
        &[
            "ride",
            "--class",
            "D",
            "--length",
            "200",
            "--waviness",
            "11",
            "--out",
            "{dir}/r",
        ],
        b"",
        2,
        "--waviness: parameter waviness must lie in [0, 10], got 11",
    ),
    case(
        &[
            "ride",
            "--class",
            "D",
            "--length",
            "200",
            "--waviness",
            "-1",
            "--out",
            "{dir}/r",
        ],
        b"",
        2,
        "--waviness: parameter waviness must lie in [0, 10], got -1",
    ),
    case(
        &[
            "ride",
            "--class",
            "D",
            "--waviness",
            "1e300",
            "--out",
            "{dir}/r",
        ],
        b"",
        2,
        "must lie in [0, 10], got 1e300",
    ),
    case(
        &["escape-map", "--waviness", "1000", "--out", "{dir}/m"],
        b"",
        2,
        "--waviness: parameter waviness must lie in [0, 10], got 1000",
    ),
    case(
        &["ride", "--reference-psd", "5", "--out", "{dir}/r"],
        b"",
        2,
        "--reference-psd: parameter reference_psd must lie in [0, 1], got 5",
    ),
    case(
        &[
            "ride",
            "--class",
            "C",
            "--band",
            "1e-300:2.83",
            "--length",
            "100",
            "--out",
            "{dir}/r",
        ],
        b"",
        2,
        "of the road spectrum is inf",
    ),
    case(
        &[
            "bifurcation",
            "--values",
            "0.01:0.1:100000000",
            "--out",
            "{dir}/d.csv",
        ],
        b"",
        2,
        "100000000 values x 100 strobe points needs about",
    ),
    case(
        &[
            "bifurcation",
            "--values",
            "0.1:0.11:1000",
            "--strobe-points",
            "1000",
            "--transient-periods",
            "0",
            "--max-memory",
            "1",
            "--out",
            "{dir}/d.csv",
        ],
        b"",
        2,
        "over the limit of 1 MB",
    ),
    case(
        &["rqa", "{in}", "--eps", "0.3", "--surrogates", "1000000000"],
        SERIES40,
        2,
        "try fewer --surrogates",
    ),
    case(
        &[
            "rqa",
            "{in}",
            "--eps",
            "0.3",
            "--window",
            "20",
            "--step",
            "10",
            "--confidence",
            "1000000000",
        ],
        SERIES40,
        2,
        "try fewer --confidence draws",
    ),
    case(
        &["basin", "--step", "1e-9", "--out", "{dir}/b.csv"],
        b"",
        2,
        "horizon / step: 2e11 RK4 steps per trajectory, more than 1e10",
    ),
    case(
        &["basin", "--time", "1e300", "--out", "{dir}/b.csv"],
        b"",
        2,
        "RK4 steps per trajectory, more than 1e10",
    ),
    case(
        &["sweep", "--omega", "1e300:2e300:2", "--out", "{dir}/s"],
        b"",
        2,
        "omega and time: ",
    ),
    case(
        &["sweep", "--omega", "1e-300:1e-299:2", "--out", "{dir}/s"],
        b"",
        2,
        "omega and time: ",
    ),
    case(
        &[
            "sweep", "--omega", "1:2:2", "--time", "1e300", "--out", "{dir}/s",
        ],
        b"",
        2,
        "RK4 steps per trajectory",
    ),
    case(
        &[
            "bifurcation",
            "--values",
            "0.01:0.1:5",
            "--steps-per-period",
            "4",
            "--out",
            "{dir}/d.csv",
        ],
        b"",
        2,
        "--steps-per-period 4 at a [forcing amplitude] = 0.01: step",
    ),
    case(
        &[
            "bifurcation",
            "--values",
            "0.01:0.1:5",
            "--steps-per-period",
            "2147483648",
            "--out",
            "{dir}/d.csv",
        ],
        b"",
        2,
        "--steps-per-period 2147483648: at most 1000000",
    ),
    case(
        &[
            "bifurcation",
            "--parameter",
            "omega",
            "--values",
            "0.05:0.1:3",
            "--steps-per-period",
            "60",
            "--out",
            "{dir}/d.csv",
        ],
        b"",
        2,
        "beyond the RK4 stability limit",
    ),
    case(
        &[
            "simulate",
            "--solver",
            "rk4",
            "--step",
            "5",
            "--out",
            "{dir}/s.csv",
        ],
        b"",
        2,
        "beyond the RK4 stability limit",
    ),
    case(
        &[
            "simulate",
            "--solver",
            "rk4",
            "--step",
            "1e-12",
            "--out",
            "{dir}/s.csv",
        ],
        b"",
        2,
        "RK4 steps per trajectory",
    ),
    case(
        &["simulate", "--rtol", "100", "--out", "{dir}/s.csv"],
        b"",
        2,
        "a tolerance must lie in",
    ),
    case(
        &["simulate", "--rtol", "1e-16", "--out", "{dir}/s.csv"],
        b"",
        2,
        "a tolerance must lie in",
    ),
    case(
        &["simulate", "--atol", "1", "--out", "{dir}/s.csv"],
        b"",
        2,
        "a tolerance must lie in",
    ),
];

#[test]
fn every_run_that_would_fail_late_is_refused_up_front() {
    run_cases(CASES);
}

/// H: what a command prints goes to a standard output that may be full: the failure is exit 4
/// with a message, never a panic or a silent exit 0, and a run whose summary cannot be printed
/// leaves no files.
#[test]
fn a_full_standard_output_is_an_output_error() {
    let dir = tempfile::tempdir().unwrap();
    let series = dir.path().join("s.csv");
    std::fs::write(&series, SERIES40).unwrap();
    let basin_out = dir.path().join("b.csv");
    let runs: Vec<Vec<std::ffi::OsString>> = vec![
        vec!["--help".into()],
        vec!["--version".into()],
        vec!["completions".into(), "bash".into()],
        vec!["man".into()],
        vec![
            "rqa".into(),
            series.clone().into(),
            "--eps".into(),
            "0.3".into(),
        ],
        vec![
            "basin".into(),
            "--y0".into(),
            "-0.1:0.1:4".into(),
            "--v0".into(),
            "-0.1:0.1:4".into(),
            "--time".into(),
            "5".into(),
            "--out".into(),
            basin_out.clone().into(),
        ],
    ];
    for args in runs {
        let full = std::fs::OpenOptions::new()
            .write(true)
            .open("/dev/full")
            .unwrap();
        let o = Command::new(env!("CARGO_BIN_EXE_roadchaos"))
            .args(&args)
            .stdout(Stdio::from(full))
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(4), "{args:?}: {err}");
        assert!(
            err.contains("standard output: No space left"),
            "{args:?}: {err}"
        );
    }
    assert!(!basin_out.exists() && !basin_out.with_extension("json").exists());
}
