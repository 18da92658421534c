//! `roadchaos continue` and `roadchaos bifurcation` as a user runs them: the branch and its
//! special points are the library's, the diagram does not depend on the thread count.

use std::f64::consts::TAU;
use std::process::Command;

use roadchaos_bifurcation::{Forced, Kind, PeriodicOrbits, Settings, continuation};
use roadchaos_model::{Harmonic, QuarterCar, Variant, presets};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_roadchaos"))
}

/// The quarter car's resonant orbit at ω = 1.5 in a: the CSV's Neimark-Sacker row is the
/// library's point bit for bit, the sidecar lists it.
#[test]
fn continue_writes_the_librarys_branch() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("branch.csv");
    let o = bin()
        .args([
            "continue",
            "--parameter",
            "a",
            "--omega",
            "1.5",
            "--from",
            "0.005",
            "--to",
            "0.125",
            "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let family = Forced {
        system: |a: f64| {
            QuarterCar::new(
                presets::PAPER,
                Harmonic { a, omega: 1.5 },
                Variant::AsPrinted,
            )
            .unwrap()
        },
        period: |_a: f64| TAU / 1.5,
    };
    let orbits = PeriodicOrbits::<_, 4, 20>::new(&family, 4, 0.005).unwrap();
    let guess = orbits.guess([0.0; 4], 0.005, None).unwrap();
    let settings = Settings {
        ds: 0.005,
        ds_max: 0.02,
        ds_min: 1e-9,
        max_points: 2000,
        lambda_min: 0.005,
        lambda_max: 0.125,
        ..Settings::default()
    };
    let branch = continuation(&orbits, &guess, 0.005, 1.0, &settings).unwrap();
    let ns = branch
        .special
        .iter()
        .find(|s| s.kind == Kind::NeimarkSacker)
        .unwrap();
    let text = std::fs::read_to_string(&out).unwrap();
    let row = text
        .lines()
        .find(|l| l.contains(",neimark-sacker,"))
        .expect("an NS row");
    assert!(
        row.starts_with(&format!("{:.10e},", ns.point.lambda)),
        "{row}"
    );
    // the library's branch ends with the point where it left [from, to]; the CLI leaves it out
    let inside = branch
        .points
        .iter()
        .filter(|p| (0.005..=0.125).contains(&p.lambda))
        .count();
    assert_eq!(inside, branch.points.len() - 1);
    assert_eq!(
        text.lines().filter(|l| l.contains(",branch,")).count(),
        inside
    );
    assert!(text.starts_with("a [forcing amplitude],point,max_abs_y [a units],max_abs_multiplier [1],stability,stability_code,multiplier_1_re [1]"));
    let side: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("branch.json")).unwrap())
            .unwrap();
    assert_eq!(side["special_points"][0]["kind"], "neimark-sacker");
    assert_eq!(
        side["special_points"][0]["parameter"]
            .as_f64()
            .unwrap()
            .to_bits(),
        ns.point.lambda.to_bits()
    );
}

/// The diagram's bytes do not depend on --jobs; every value has its strobe points or escaped.
#[test]
fn bifurcation_diagram_is_deterministic() {
    let dir = tempfile::tempdir().unwrap();
    let run = |jobs: &str, name: &str| {
        let o = bin()
            .args([
                "--jobs",
                jobs,
                "bifurcation",
                "--values",
                "0.11:0.1225:12",
                "--transient-periods",
                "40",
                "--strobe-points",
                "5",
                "--out",
            ])
            .arg(dir.path().join(name))
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        std::fs::read(dir.path().join(name)).unwrap()
    };
    let (one, two) = (run("1", "one.csv"), run("2", "two.csv"));
    assert_eq!(one, two);
    let side: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("one.json")).unwrap())
            .unwrap();
    let escaped = side["escaped_values"]["up"].as_u64().unwrap()
        + side["escaped_values"]["down"].as_u64().unwrap();
    let rows = String::from_utf8(one).unwrap().lines().count() - 1;
    assert_eq!(rows as u64, (24 - escaped) * 5);
}

/// `--switch period-doubling`: the Helmholtz-Thompson oscillator's period-1 orbit at ω = 0.8
/// doubles its period; the switched file is the library's doubled branch (its own period
/// doubling, the cascade's second, bit for bit), started at the first.
#[test]
fn continue_switches_onto_the_period_doubled_branch() {
    use roadchaos_bifurcation::switch_at_period_doubling;
    use roadchaos_escape::Oscillator;
    use roadchaos_model::HelmholtzThompson;
    let dir = tempfile::tempdir().unwrap();
    let (out, switched) = (dir.path().join("p1.csv"), dir.path().join("p2.csv"));
    let o = bin()
        .args([
            "continue",
            "--model",
            "helmholtz",
            "--parameter",
            "a",
            "--omega",
            "0.8",
            "--from",
            "0.01",
            "--to",
            "0.11",
            "--switch",
            "period-doubling",
            "--out",
        ])
        .arg(&out)
        .arg("--switch-out")
        .arg(&switched)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let osc = HelmholtzThompson::new(0.1).unwrap();
    let family = Forced {
        system: |a: f64| osc.single(0.8, a),
        period: |_a: f64| TAU / 0.8,
    };
    let orbits = PeriodicOrbits::<_, 2, 6>::new(&family, 4, 0.01).unwrap();
    let guess = orbits.guess(osc.rest(), 0.01, None).unwrap();
    let settings = Settings {
        ds: 0.005,
        ds_max: 0.02,
        ds_min: 1e-9,
        max_points: 2000,
        lambda_min: 0.01,
        lambda_max: 0.11,
        ..Settings::default()
    };
    let branch = continuation(&orbits, &guess, 0.01, 1.0, &settings).unwrap();
    let pd = branch
        .special
        .iter()
        .find(|s| s.kind == Kind::PeriodDoubling)
        .unwrap();
    let (_, doubled) = switch_at_period_doubling(&orbits, pd, 1e-3, &settings).unwrap();
    let second = doubled
        .special
        .iter()
        .find(|s| s.kind == Kind::PeriodDoubling)
        .expect("the cascade's second period doubling");
    assert!(second.point.lambda > pd.point.lambda);
    let side: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("p2.json")).unwrap())
            .unwrap();
    assert_eq!(side["periods"], 2);
    assert_eq!(side["switched_at"]["kind"], "period-doubling");
    assert_eq!(
        side["switched_at"]["parameter"].as_f64().unwrap().to_bits(),
        pd.point.lambda.to_bits()
    );
    let listed = side["special_points"]
        .as_array()
        .unwrap()
        .iter()
        .find(|s| s["kind"] == "period-doubling")
        .unwrap();
    assert_eq!(
        listed["parameter"].as_f64().unwrap().to_bits(),
        second.point.lambda.to_bits()
    );
    let text = std::fs::read_to_string(&switched).unwrap();
    assert_eq!(
        text.lines().filter(|l| l.contains(",branch,")).count(),
        doubled.points.len()
    );
}

/// A switch the branch cannot make is an error naming what it has, and leaves no file; a
/// switch without its output is a usage error.
#[test]
fn continue_refuses_a_switch_it_cannot_make() {
    let dir = tempfile::tempdir().unwrap();
    let (out, switched) = (dir.path().join("b.csv"), dir.path().join("s.csv"));
    let o = bin()
        .args([
            "continue",
            "--omega",
            "1.5",
            "--from",
            "0.005",
            "--to",
            "0.1",
            "--switch",
            "period-doubling",
            "--out",
        ])
        .arg(&out)
        .arg("--switch-out")
        .arg(&switched)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("the branch has 0 period-doubling point(s)"),
        "{err}"
    );
    assert!(
        std::fs::read_dir(dir.path()).unwrap().next().is_none(),
        "no file left"
    );
    let o = bin()
        .args([
            "continue",
            "--from",
            "0.005",
            "--to",
            "0.1",
            "--switch",
            "branch-point",
            "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--switch-out"));
}
