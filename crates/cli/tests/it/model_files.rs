//! `--model FILE`: the Helmholtz-Thompson model file gives the built-in `--model helmholtz`'s
//! files (sweep and basin byte for byte, the simulation's escape and the continuation's special
//! points), `--set` changes its parameters, the sidecars record the file, tiles of two files
//! do not merge, and bad files and options are refused naming the line and column.

use std::path::Path;
use std::process::{Command, Output};

use crate::corpus::{Case, case, run_cases};

const HT: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../models/helmholtz-thompson.toml"
);

pub(crate) fn roadchaos(dir: &Path, args: &[&str]) -> Output {
    let o = Command::new(env!("CARGO_BIN_EXE_roadchaos"))
        .current_dir(dir)
        .args(args)
        .output()
        .unwrap();
    assert!(o.status.success(), "{args:?}: {o:?}");
    o
}

#[test]
fn the_helmholtz_file_gives_the_built_ins_files() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let grid = [
        "--omega",
        "0.6:0.95:4",
        "--a",
        "0.01:0.12:12",
        "--time",
        "300",
    ];
    for (model, out) in [("helmholtz", "b"), (HT, "f")] {
        roadchaos(
            d,
            &[&["sweep", "--model", model, "--out", out][..], &grid].concat(),
        );
        let basin = ["basin", "--model", model, "--omega", "0.85", "--a", "0.08"];
        let axes = ["--y0", "-0.8:1:16", "--v0", "-0.8:0.8:16"];
        let o = roadchaos(
            d,
            &[&basin[..], &axes, &["--out", &format!("{out}.csv")]].concat(),
        );
        std::fs::write(d.join(format!("{out}.summary")), o.stdout).unwrap();
    }
    let read = |p: &str| std::fs::read(d.join(p)).unwrap();
    assert_eq!(
        read("b/tile-0000-of-0001.csv"),
        read("f/tile-0000-of-0001.csv")
    );
    assert_eq!(read("b.csv"), read("f.csv"));
    let summary = |p: &str| -> serde_json::Value { serde_json::from_slice(&read(p)).unwrap() };
    let (sb, sf) = (summary("b.summary"), summary("f.summary"));
    for measure in ["GIM", "LIM", "IF", "escaped"] {
        assert_eq!(sb[measure], sf[measure], "{measure}");
    }
    let side: serde_json::Value = serde_json::from_slice(&read("f.json")).unwrap();
    let text = std::fs::read_to_string(HT).unwrap();
    assert_eq!(side["model"]["text"], text.as_str());
    assert_eq!(side["model"]["sha256"].as_str().unwrap().len(), 64);
    assert_eq!(side["model"]["parameters"]["beta"], 0.1);
}

const QC: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/quarter-car.toml");

/// The special points `continue` prints on stderr: `(kind, a)`.
fn special_points(o: &Output) -> Vec<(String, f64)> {
    String::from_utf8_lossy(&o.stderr)
        .lines()
        .filter_map(|l| l.split_once(" at "))
        .map(|(k, v)| (k.trim().to_owned(), v.trim().parse().unwrap()))
        .collect()
}

#[test]
fn the_quarter_car_file_gives_the_built_ins_files() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let grid = ["--omega", "1:2:6", "--a", "0.01:0.2:10", "--time", "500"];
    let mut continued = Vec::new();
    for (model, out) in [("quarter-car", "b"), (QC, "f")] {
        roadchaos(
            d,
            &[&["sweep", "--model", model, "--out", out][..], &grid].concat(),
        );
        let basin = ["basin", "--model", model, "--omega", "1.5", "--a", "0.08"];
        let axes = ["--y0", "-0.3:0.3:14", "--v0", "-0.3:0.3:14"];
        roadchaos(
            d,
            &[&basin[..], &axes, &["--out", &format!("{out}.csv")]].concat(),
        );
        let run = [
            "--omega",
            "1.5",
            "--a",
            "0.12115",
            "--duration",
            "1000",
            "--dt",
            "1",
        ];
        roadchaos(
            d,
            &[
                &["simulate", "--model", model][..],
                &run,
                &["--out", &format!("{out}s.csv")],
            ]
            .concat(),
        );
        let cont = [
            "continue", "--omega", "1.5", "--from", "0.05", "--to", "0.125",
        ];
        continued.push(special_points(&roadchaos(
            d,
            &[
                &cont[..],
                &["--model", model, "--out", &format!("{out}c.csv")],
            ]
            .concat(),
        )));
    }
    let read = |p: &str| std::fs::read(d.join(p)).unwrap();
    assert_eq!(
        read("b/tile-0000-of-0001.csv"),
        read("f/tile-0000-of-0001.csv")
    );
    assert_eq!(read("b.csv"), read("f.csv"));
    let escape = |p: &str| -> f64 {
        let v: serde_json::Value = serde_json::from_slice(&read(p)).unwrap();
        v["run"]["escaped_at"].as_f64().unwrap()
    };
    let (tb, tf) = (escape("bs.json"), escape("fs.json"));
    assert!((tb - tf).abs() <= 1e-9 * tb, "{tb} {tf}");
    let (pb, pf) = (&continued[0], &continued[1]);
    assert!(
        pb.iter()
            .any(|(k, a)| k == "neimark-sacker" && (a - 0.1211337).abs() < 1e-7),
        "{pb:?}"
    );
    assert_eq!(pb.len(), pf.len());
    for ((kb, vb), (kf, vf)) in pb.iter().zip(pf) {
        assert_eq!(kb, kf);
        assert!((vb - vf).abs() <= 1e-8, "{kb}: {vb} {vf}");
    }
    // and the Melnikov reduction's curve is the built-in corrected one
    let file = curve(d, &["--model", QC, "--omega", "0.8:2.4:5"]);
    let built_in = curve(d, &["--omega", "0.8:2.4:5"]);
    for ((w, f), (_, b)) in file.iter().zip(&built_in) {
        assert!((f - b).abs() < 1e-9 * b, "ω = {w}: {f}, {b}");
    }
}

#[test]
fn set_changes_a_parameter_as_beta_does() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let run = [
        "simulate",
        "--omega",
        "0.85",
        "--a",
        "0.15",
        "--duration",
        "300",
    ];
    roadchaos(
        d,
        &[
            &run[..],
            &["--model", HT, "--set", "beta=0.2", "--out", "f.csv"],
        ]
        .concat(),
    );
    roadchaos(
        d,
        &[
            &run[..],
            &["--model", "helmholtz", "--beta", "0.2", "--out", "b.csv"],
        ]
        .concat(),
    );
    let escape = |p: &str| {
        let v: serde_json::Value =
            serde_json::from_slice(&std::fs::read(d.join(p)).unwrap()).unwrap();
        v["run"]["escaped_at"].as_f64().unwrap()
    };
    let (f, b) = (escape("f.json"), escape("b.json"));
    assert!((f - b).abs() <= 1e-9 * b, "{f} {b}");
    let cont = [
        "continue", "--omega", "0.8", "--from", "0.01", "--to", "0.11",
    ];
    let of = roadchaos(
        d,
        &[&cont[..], &["--model", HT, "--out", "cf.csv"]].concat(),
    );
    let ob = roadchaos(
        d,
        &[&cont[..], &["--model", "helmholtz", "--out", "cb.csv"]].concat(),
    );
    let (pf, pb) = (special_points(&of), special_points(&ob));
    assert_eq!(pf.len(), pb.len());
    assert!(pb.len() >= 3, "{pb:?}");
    for ((kf, vf), (kb, vb)) in pf.iter().zip(&pb) {
        assert_eq!(kf, kb);
        assert!((vf - vb).abs() <= 1e-8, "{kf}: {vf} {vb}");
    }
}

#[test]
fn tiles_of_two_model_files_do_not_merge() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let edited = std::fs::read_to_string(HT).unwrap() + "# edited\n";
    std::fs::write(d.join("edited.toml"), edited).unwrap();
    let grid = [
        "sweep",
        "--omega",
        "0.6:0.95:2",
        "--a",
        "0.01:0.12:4",
        "--time",
        "300",
        "--out",
        "s",
    ];
    roadchaos(d, &[&grid[..], &["--model", HT, "--tile", "0/2"]].concat());
    roadchaos(
        d,
        &[&grid[..], &["--model", "edited.toml", "--tile", "1/2"]].concat(),
    );
    let o = Command::new(env!("CARGO_BIN_EXE_roadchaos"))
        .current_dir(d)
        .args(["sweep-merge", "s", "2"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        !o.status.success() && err.contains("other settings than tile 0"),
        "{err}"
    );
    assert!(err.contains("sha256"), "{err}");
}

/// `roadchaos melnikov`'s table: ω and a_c, rows in order.
fn curve(dir: &Path, args: &[&str]) -> Vec<(f64, f64)> {
    let mut full = vec!["melnikov", "--out", "m.csv"];
    full.extend(args);
    roadchaos(dir, &full);
    let text = std::fs::read_to_string(dir.join("m.csv")).unwrap();
    text.lines()
        .skip(1)
        .map(|l| {
            let mut c = l.split(',').map(|v| v.parse::<f64>().unwrap());
            (c.next().unwrap(), c.next().unwrap())
        })
        .collect()
}

#[test]
fn the_melnikov_curves_of_the_gallery_meet_their_closed_forms() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let pi = std::f64::consts::PI;
    let duffing = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../models/duffing-twin-well.toml"
    );
    let rows = curve(
        d,
        &[
            "--model",
            duffing,
            "--set",
            "delta=0.15",
            "--omega",
            "0.3:3:10",
        ],
    );
    assert_eq!(rows.len(), 10);
    for (w, a_c) in rows {
        let closed = 4.0 * 0.15 * (pi * w / 2.0).cosh() / (3.0 * 2f64.sqrt() * pi * w);
        // the table's 11 significant digits
        assert!(
            (a_c - closed).abs() < 1e-10 * closed,
            "ω = {w}: {a_c}, {closed}"
        );
    }
    let side: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("m.json")).unwrap()).unwrap();
    assert_eq!(side["criterion"]["separatrix"]["kind"], "homoclinic");
    assert_eq!(side["model"]["parameters"]["delta"], 0.15);
    // the Helmholtz-Thompson file's numerical curve is the built-in's closed form
    let file = curve(d, &["--model", HT, "--omega", "0.4:1.6:7"]);
    let built_in = curve(d, &["--model", "helmholtz", "--omega", "0.4:1.6:7"]);
    for ((w, f), (_, b)) in file.iter().zip(&built_in) {
        assert!((f - b).abs() < 1e-10 * b, "ω = {w}: {f}, {b}");
    }
}

#[test]
fn the_spectrum_of_the_helmholtz_file_is_the_built_ins() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let spectrum = |model: &str, a: &str| {
        roadchaos(
            d,
            &[
                "simulate",
                "--model",
                model,
                "--omega",
                "0.8",
                "--a",
                a,
                "--transient",
                "100",
                "--duration",
                "300",
                "--dt",
                "1",
                "--spectrum",
                "--out",
                "s.csv",
            ],
        );
        let side: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(d.join("s.json")).unwrap()).unwrap();
        side["lyapunov_spectrum"].clone()
    };
    let (file, built_in) = (spectrum(HT, "0.05"), spectrum("helmholtz", "0.05"));
    assert_eq!(file, built_in);
    // the exponents sum to the Jacobian's trace, −β
    let sum = file["sum"].as_f64().unwrap();
    assert!((sum + 0.1).abs() < 1e-8, "{sum}");
    assert_eq!(file["exponents"].as_array().unwrap().len(), 2);
    assert_eq!(
        spectrum(HT, "0.3")["not_computed"],
        "the orbit escaped",
        "F = 0.3 escapes"
    );
}

const GOOD: &[u8] = b"[parameters]\nbeta = 0.1\n[[state]]\nname = \"x\"\nrate = \"v\"\n[[state]]\nname = \"v\"\nrate = \"-beta*v - x + x^2 + a*sin(omega*t)\"\n[escape]\nmargin = \"x - 2\"\n[well]\nmargin = \"max(x - 1, v^2/2 + x^2/2 - x^3/3 - 1/6)\"\n";

/// Bad model files (exit 3, the line and column) and options (exit 2), leaving nothing.
const CASES: &[Case] = &[
    case(
        &["simulate", "--model", "{in}", "--out", "{dir}/s.csv"],
        b"[[state]]\nname = \"x\"\nrate = \"v + y\"\n[[state]]\nname = \"v\"\nrate = \"-x\"\n[escape]\nmargin = \"x - 2\"\n[well]\nmargin = \"x - 1\"\n",
        3,
        "line 3, column 13: unknown name \"y\"",
    ),
    case(
        &["sweep", "--model", "{in}", "--out", "{dir}/s"],
        b"[[state]]\nname = \"x\"\n",
        3,
        "missing field `rate`",
    ),
    case(
        &["basin", "--model", "{in}", "--out", "{dir}/b.csv"],
        b"x = ",
        3,
        "line 1, column 5",
    ),
    case(
        &["simulate", "--model", "/dev/zero", "--out", "{dir}/s.csv"],
        b"",
        3,
        "--model /dev/zero: more than a model file's 1048576 bytes",
    ),
    case(
        &["simulate", "--model", "{dir}/none.toml", "--out", "{dir}/s.csv"],
        b"",
        3,
        "none.toml: No such file",
    ),
    case(
        &["simulate", "--model", "{in}", "--set", "btea=0.2", "--out", "{dir}/s.csv"],
        GOOD,
        2,
        "--set: the model has no parameter \"btea\" (its parameters: beta)",
    ),
    case(
        &["simulate", "--model", "{in}", "--set", "beta", "--out", "{dir}/s.csv"],
        GOOD,
        2,
        "--set \"beta\": expected NAME=VALUE",
    ),
    case(
        &["simulate", "--model", "{in}", "--set", "beta=nan", "--out", "{dir}/s.csv"],
        GOOD,
        2,
        "beta = NaN: not finite",
    ),
    case(
        &["simulate", "--model", "{in}", "--beta", "0.2", "--out", "{dir}/s.csv"],
        GOOD,
        2,
        "--beta 0.2: the damping of --model helmholtz",
    ),
    case(
        &["simulate", "--model", "helmholtz", "--set", "beta=0.2", "--out", "{dir}/s.csv"],
        b"",
        2,
        "--set: a model file's parameter",
    ),
    case(
        &["continue", "--model", "{in}", "--from", "0.01", "--to", "0.02", "--out", "{dir}/c.csv"],
        b"[[state]]\nname = \"x\"\nrate = \"v\"\n[[state]]\nname = \"v\"\nrate = \"-x/(x - 0)\"\n[escape]\nmargin = \"x - 2\"\n[well]\nmargin = \"x - 1\"\n",
        3,
        "line 6, column 9: the rate of v is NaN at the rest state",
    ),
    case(
        &["basin", "--attractors", "{dir}/a.csv", "--step", "0.1", "--out", "{dir}/b.csv"],
        b"",
        2,
        "--step: not an option of --attractors",
    ),
    case(
        &["basin", "--attractors", "{dir}/a.csv", "--max-periods", "0", "--out", "{dir}/b.csv"],
        b"",
        2,
        "--max-periods 0: must lie in (0, 1000000]",
    ),
    case(
        &["basin", "--attractors", "{dir}/a.csv", "--tolerance", "nan", "--out", "{dir}/b.csv"],
        b"",
        2,
        "--tolerance NaN: must be finite and > 0",
    ),
    case(
        &["basin", "--attractors", "{dir}/a.csv", "--entropy-box", "100", "--out", "{dir}/b.csv"],
        b"",
        2,
        "--entropy-box 100: must lie in [1, 64]",
    ),
    case(
        &["basin", "--attractors", "{dir}/a.csv", "--wada-radius", "-1", "--out", "{dir}/b.csv"],
        b"",
        2,
        "--wada-radius -1: must be finite and >= 0 (cells)",
    ),
    case(
        &["basin", "--attractors", "{dir}/a.csv", "--along-a", "0:0.1:3", "--a", "0.1", "--out", "{dir}/b.csv"],
        b"",
        2,
        "cannot be used with",
    ),
    case(
        &["basin", "--attractors", "{dir}/a.csv", "--along-a", "0:0.1:3", "--shocks", "--out", "{dir}/b.csv"],
        b"",
        2,
        "--shocks: not an option of --along-a or --along-omega",
    ),
    case(
        &["basin", "--attractors", "{dir}/a.csv", "--along-omega", "0:1:3", "--out", "{dir}/b.csv"],
        b"",
        2,
        "--along-omega 0:1:3: omega = 0 must be > 0",
    ),
    case(
        &["basin", "--match-distance", "0.1", "--out", "{dir}/b.csv"],
        b"",
        2,
        "--match-distance: an option of --along-a and --along-omega",
    ),
    case(
        &["basin", "--shocks", "--out", "{dir}/b.csv"],
        b"",
        2,
        "--shocks: an option of --attractors",
    ),
    case(
        &["basin", "--check-step", "--out", "{dir}/b.csv"],
        b"",
        2,
        "--check-step: an option of --attractors",
    ),
    case(
        &["basin", "--check-runs", "2", "--out", "{dir}/b.csv"],
        b"",
        2,
        "--check-runs: an option of --attractors",
    ),
    case(
        &[
            "basin", "--model", "helmholtz", "--attractors", "{dir}/a.csv", "--check-runs", "2",
            "--out", "{dir}/b.csv",
        ],
        b"",
        2,
        "--check-runs: an option of --check-step",
    ),
    case(
        &[
            "basin", "--model", "helmholtz", "--attractors", "{dir}/a.csv", "--check-step",
            "--check-runs", "16", "--out", "{dir}/b.csv",
        ],
        b"",
        2,
        "--check-runs 16: must lie in [1, 15]",
    ),
    case(
        &["basin", "--tolerance", "1e-6", "--out", "{dir}/b.csv"],
        b"",
        2,
        "--tolerance: an option of --attractors",
    ),
    case(
        &["basin", "--attractors", "{dir}/b.csv", "--out", "{dir}/b.csv"],
        b"",
        4,
        "b.csv",
    ),
    case(
        &["simulate", "--spectrum", "--solver", "rk4", "--out", "{dir}/s.csv"],
        b"",
        2,
        "--spectrum: the variational equations are integrated by DOP853",
    ),
    case(
        &["melnikov", "--model", "{in}", "--out", "{dir}/m.csv"],
        GOOD,
        3,
        "no [melnikov] section",
    ),
    case(
        &["melnikov", "--model", "{in}", "--out", "{dir}/m.csv"],
        b"[[state]]\nname = \"x\"\nrate = \"v\"\n[[state]]\nname = \"v\"\nrate = \"-x\"\n[escape]\nmargin = \"x - 2\"\n[well]\nmargin = \"x - 1\"\n[melnikov]\npotential = \"x^2/2\"\ndamping = \"0.1\"\n",
        3,
        "line 12, column 14: the Melnikov criterion needs a separatrix: the potential has no barrier",
    ),
    case(
        &["melnikov", "--omega", "0:2:10", "--out", "{dir}/m.csv"],
        b"",
        2,
        "--omega 0:2:10: frequencies must be > 0",
    ),
    case(
        &["melnikov", "--omega", "1:2:1000000", "--out", "{dir}/m.csv"],
        b"",
        2,
        "1000000 frequencies, more than 100000",
    ),
    case(
        &["melnikov", "--model", "helmholtz", "--variant", "derived", "--out", "{dir}/m.csv"],
        b"",
        2,
        "--variant: a choice of the quarter car's Eq. 8",
    ),
    case(
        &["melnikov", "--out", "{dir}/m.json"],
        b"",
        4,
        "is the same file as its own JSON sidecar",
    ),
];

#[test]
fn bad_model_files_and_options_are_refused() {
    run_cases(CASES);
}
