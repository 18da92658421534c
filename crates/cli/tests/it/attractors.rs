//! `basin --attractors` from the Duffing twin well's model file: the label grid, the attractors'
//! table and the measures (fractions, integrity, fatal shocks, entropy); `--check-step`'s
//! sensitive cells; `--along-a`'s shares and tracks along a path of amplitudes.

use crate::model_files::roadchaos;

/// `x'' + 0.25 x' − x + x³ = a sin ωt`, both wells kept.
const TWIN: &str = include_str!("../../../../models/duffing-two-wells.toml");

#[test]
fn basin_attractors_writes_labels_attractors_and_measures() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("twin.toml"), TWIN).unwrap();
    let o = roadchaos(
        d,
        &[
            "basin",
            "--model",
            "twin.toml",
            "--omega",
            "1.2",
            "--a",
            "0.12",
            "--y0",
            "-1.8:1.8:20",
            "--v0",
            "-1.2:1.2:20",
            "--attractors",
            "att.csv",
            "--shocks",
            "--plot",
            "map.svg",
            "--out",
            "lab.csv",
        ],
    );
    let measures: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(measures["attractors"], 2);
    let svg = std::fs::read_to_string(d.join("map.svg")).unwrap();
    for text in [
        "basin of A0 (period 1)",
        "basin of A1 (period 1)",
        "strobe points of A1",
    ] {
        assert!(svg.contains(text), "{text}");
    }
    assert!(!svg.contains("escaped"), "no cell escapes: no legend entry");
    for (k, other) in [("A0", "A1"), ("A1", "A0")] {
        let shock = &measures["minimal_fatal_shock"][k];
        let size = shock["size"].as_f64().unwrap();
        assert!(size > 0.0 && size < 1.8, "{shock}");
        assert_eq!(shock["to"], other);
        let i = &measures["fractions"][k]["integrity"];
        assert_eq!(i["area_share"], measures["fractions"][k]["fraction"]);
        assert!(i["local_radius"].as_f64() <= i["factor_radius"].as_f64());
    }
    assert!(
        measures["wada"]["not_computed"]
            .as_str()
            .unwrap()
            .contains("2 labels"),
        "{}",
        measures["wada"]
    );
    let u = &measures["uncertainty_exponent"];
    assert!(u["not_computed"].is_string() || u["alpha"].is_f64(), "{u}");
    assert!(
        ["A0", "A1"].contains(&measures["from_rest"]["label"].as_str().unwrap())
            && measures["from_rest"]["escape_time"].is_null(),
        "{}",
        measures["from_rest"]
    );
    let f = &measures["fractions"];
    let total: f64 = ["A0", "A1", "escaped"]
        .iter()
        .map(|k| f[k]["fraction"].as_f64().unwrap())
        .sum();
    assert!((total - 1.0).abs() < 1e-12);
    assert!(f["A0"]["fraction"].as_f64() >= f["A1"]["fraction"].as_f64());
    let labels = std::fs::read_to_string(d.join("lab.csv")).unwrap();
    assert_eq!(labels.lines().count(), 401);
    assert!(labels.starts_with("x0 [initial],v0 [initial],label,label_code,escape_time [time],settled_after [forcing periods],step_sensitive\n"));
    assert!(
        labels.lines().nth(1).unwrap().ends_with(','),
        "no check, an empty cell"
    );
    let a0 = labels.lines().filter(|l| l.contains(",A0,0,,")).count() as f64;
    assert!((a0 / 400.0 - f["A0"]["fraction"].as_f64().unwrap()).abs() < 1e-12);
    let table = std::fs::read_to_string(d.join("att.csv")).unwrap();
    assert_eq!(
        table.lines().next().unwrap(),
        "attractor,kind,period [forcing periods],cells,lyapunov [1/time],rotation [turns/period],point,x,v"
    );
    assert_eq!(
        table.lines().count(),
        3,
        "two period-1 orbits, a point each"
    );
    let side: serde_json::Value =
        serde_json::from_slice(&std::fs::read(d.join("lab.json")).unwrap()).unwrap();
    assert_eq!(side["measures"], measures);
    assert!(side["measures"]["basin_entropy"]["S_b"].as_f64().unwrap() > 0.0);
    let o = roadchaos(
        d,
        &[
            "basin",
            "--model",
            "twin.toml",
            "--omega",
            "1.2",
            "--a",
            "0.12",
            "--y0",
            "-1.8:1.8:20",
            "--v0",
            "-1.2:1.2:20",
            "--attractors",
            "att2.csv",
            "--check-step",
            "--check-runs",
            "3",
            "--out",
            "lab2.csv",
        ],
    );
    let checked: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let share = checked["step_sensitive"]["share"].as_f64().unwrap();
    assert!(share < 0.05, "{share}");
    assert_eq!(checked["step_sensitive"]["runs"], 3);
    let labels2 = std::fs::read_to_string(d.join("lab2.csv")).unwrap();
    let marked = labels2
        .lines()
        .skip(1)
        .filter(|l| l.ends_with(",true"))
        .count();
    assert_eq!(
        marked,
        checked["step_sensitive"]["cells"].as_u64().unwrap() as usize
    );
    assert_eq!(
        marked + labels2.lines().filter(|l| l.ends_with(",false")).count(),
        400
    );
}

/// From the unforced twin well (two well bottoms, half the mirrored grid each) to a = 0.05:
/// the two tracks all the way, no births or deaths, every forcing's shares adding up to one.
#[test]
fn basin_along_a_tracks_both_wells() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("twin.toml"), TWIN).unwrap();
    let o = roadchaos(
        d,
        &[
            "basin",
            "--model",
            "twin.toml",
            "--omega",
            "1.2",
            "--y0",
            "-1.65:1.65:12",
            "--v0",
            "-1.1:1.1:12",
            "--attractors",
            "tracks.csv",
            "--along-a",
            "0:0.05:3",
            "--out",
            "shares.csv",
        ],
    );
    let tracks: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    for t in ["T0", "T1"] {
        assert_eq!(tracks[t]["born_at"], "the path's start");
        assert_eq!(tracks[t]["died_at"], "past the path's end");
    }
    assert!(tracks.get("T2").is_none(), "{tracks}");
    let shares = std::fs::read_to_string(d.join("shares.csv")).unwrap();
    let rows: Vec<Vec<&str>> = shares
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert!(shares.starts_with("omega [rad/time],a [forcing amplitude],attractor,kind,period [forcing periods],fraction [share of cells],standard_error [share of cells],reached_from_rest\n"));
    assert_eq!(rows.len(), 9, "three forcings, two tracks and escape each");
    for forcing in rows.chunks(3) {
        let total: f64 = forcing.iter().map(|r| r[5].parse::<f64>().unwrap()).sum();
        assert!((total - 1.0).abs() < 1e-9, "{forcing:?}");
        assert_eq!(forcing[2][2], "escaped");
        // the rest state (1, 0) stays in the right well: one track's, never escape
        let reached: Vec<&str> = forcing.iter().map(|r| r[7]).collect();
        assert_eq!(
            reached.iter().filter(|&&x| x == "true").count(),
            1,
            "{forcing:?}"
        );
        assert_eq!(reached[2], "false");
    }
    assert_eq!(
        (rows[0][5], rows[1][5]),
        ("5.0000000000e-1", "5.0000000000e-1")
    );
    let points = std::fs::read_to_string(d.join("tracks.csv")).unwrap();
    assert!(
        points.starts_with("omega [rad/time],a [forcing amplitude],attractor,kind,point,x,v\n")
    );
    let side: serde_json::Value =
        serde_json::from_slice(&std::fs::read(d.join("shares.json")).unwrap()).unwrap();
    assert_eq!(side["tracks"], tracks);
    assert_eq!(side["along"], "a");
}

#[test]
fn samples_give_binomial_fractions_the_same_for_a_seed() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("twin.toml"), TWIN).unwrap();
    let run = |seed: &str, out: &str| {
        let args = [
            "basin",
            "--model",
            "twin.toml",
            "--omega",
            "1.2",
            "--a",
            "0.12",
            "--y0",
            "-1.8:1.8",
            "--v0",
            "-1.2:1.2",
            "--attractors",
            "att.csv",
            "--samples",
            "300",
            "--seed",
            seed,
            "--out",
            out,
        ];
        let o = roadchaos(d, &args);
        let m: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        (m, std::fs::read(d.join(out)).unwrap())
    };
    let (m, first) = run("5", "a.csv");
    let (_, again) = run("5", "b.csv");
    let (_, other) = run("6", "c.csv");
    assert_eq!(first, again, "a seed draws the same states");
    assert_ne!(first, other);
    assert_eq!(m["samples"], 300);
    let mut total = 0.0;
    for k in ["A0", "A1", "escaped"] {
        let f = m["fractions"][k]["fraction"].as_f64().unwrap();
        let se = m["fractions"][k]["standard_error"].as_f64().unwrap();
        assert!((se - (f * (1.0 - f) / 300.0).sqrt()).abs() < 1e-15, "{k}");
        total += f;
    }
    assert!((total - 1.0).abs() < 1e-12);
    // the two wells share the rectangle about evenly (0.523 and 0.477 on a 1000 x 1000 grid)
    let a0 = m["fractions"]["A0"]["fraction"].as_f64().unwrap();
    assert!((a0 - 0.523).abs() < 3.0 * (0.25f64 / 300.0).sqrt(), "{a0}");
    let text = String::from_utf8(first).unwrap();
    assert_eq!(text.lines().count(), 301);
    assert!(text.starts_with("x0 [initial],v0 [initial],label,label_code,"));
}
