//! `roadchaos ride`, `escape-map` and `escape-map-merge` as a user runs them: the files hold
//! the library's numbers, the same seed gives the same bytes on any thread count, a tiled map
//! merged equals the untiled one, a damaged tile is refused, bad options are refused before any
//! file is made.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use roadchaos_drive::{Drive, drive, escape_map};
use roadchaos_model::{IsoRoadSpec, RoadClass};
use roadchaos_parallel::Progress;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_roadchaos"))
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("roadchaos-ride-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn ride(out: &Path, extra: &[&str]) -> Output {
    bin()
        .args(["ride", "--speed", "20", "--length", "300"])
        .args(extra)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap()
}

fn text(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// The road's heights, the response's rows and the ride numbers printed are the library's.
#[test]
fn ride_writes_the_librarys_road_response_and_numbers() {
    let out = tmp("c");
    let o = ride(&out, &["--class", "C", "--seed", "4"]);
    assert!(o.status.success(), "{}", text(&o));
    let spec = IsoRoadSpec::class(RoadClass::C, 300.0, 4);
    let road = spec.generate().unwrap();
    let r = drive(&road, &Drive::paper_car(20.0), &Progress::new()).unwrap();
    let s = r.summary().unwrap();
    let road_csv = std::fs::read_to_string(out.join("road.csv")).unwrap();
    let mut lines = road_csv.lines();
    assert_eq!(lines.next(), Some("distance [m],height [m]"));
    let heights: Vec<f64> = lines
        .map(|l| l.split(',').nth(1).unwrap().parse().unwrap())
        .collect();
    assert_eq!(heights.len(), road.heights().len());
    for (a, b) in heights.iter().zip(road.heights()) {
        assert!(
            (a - b).abs() <= 1e-10 * b.abs().max(1e-12),
            "{a} against {b}"
        );
    }
    let response = std::fs::read_to_string(out.join("response.csv")).unwrap();
    assert_eq!(response.lines().count(), 1 + r.len());
    assert!(response.starts_with("time [s],distance [m],road height [m],road velocity [m/s],suspension travel [m],wheel displacement [m],body acceleration [m/s^2],weighted body acceleration [m/s^2],relative dynamic tyre load [1]\n"));
    let printed: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let num = |k: &str| printed[k].as_f64().unwrap();
    assert!((num("weighted_rms_acceleration [m/s^2]") / s.comfort.rms - 1.0).abs() < 1e-14);
    assert!((num("suspension_travel_peak [m]") / s.travel_peak - 1.0).abs() < 1e-14);
    assert!((num("relative_tyre_load_rms [1]") / s.tyre_load_rms - 1.0).abs() < 1e-14);
    assert_eq!(printed["escaped"], serde_json::json!(s.escape.is_some()));
    let side: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("response.json")).unwrap()).unwrap();
    assert_eq!(side["ride"], printed);
    assert_eq!(side["road"]["class"], "C");
    assert_eq!(side["car"]["scales"]["saddle [m]"].as_f64(), Some(0.1));
    // the same seed, the same bytes, whatever the thread count
    let again = tmp("c-again");
    let o = bin()
        .args(["--jobs", "1"])
        .args([
            "ride", "--speed", "20", "--length", "300", "--seed", "4", "--class", "C",
        ])
        .arg("--out")
        .arg(&again)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", text(&o));
    for f in ["road.csv", "response.csv"] {
        assert_eq!(
            std::fs::read(out.join(f)).unwrap(),
            std::fs::read(again.join(f)).unwrap(),
            "{f}"
        );
    }
    // another seed, another road
    let other = tmp("c-other");
    assert!(
        ride(&other, &["--class", "C", "--seed", "5"])
            .status
            .success()
    );
    assert_ne!(
        std::fs::read(out.join("road.csv")).unwrap(),
        std::fs::read(other.join("road.csv")).unwrap()
    );
    for d in [out, again, other] {
        let _ = std::fs::remove_dir_all(d);
    }
}

/// Bad options exit with 2, name the value, and leave no folder behind.
#[test]
fn bad_ride_options_are_refused_before_any_file() {
    for (args, says) in [
        (&["--class", "Q"][..], "road class \"Q\""),
        (&["--reference-psd", "-1"][..], "--reference-psd"),
        (&[][..], "--class"),
        (
            &["--class", "D", "--sampling-rate", "150"][..],
            "--sampling-rate",
        ),
        (&["--class", "D", "--band", "2:1"][..], "--band"),
        (&["--class", "D", "--band", "x"][..], "--band"),
        (
            &["--class", "D", "--body-frequency", "0"][..],
            "--body-frequency 0",
        ),
        (
            &["--class", "D", "--length-unit", "nan"][..],
            "--length-unit NaN",
        ),
        (&["--class", "D", "--waviness", "inf"][..], "--waviness"),
    ] {
        let out = tmp("bad");
        let o = ride(&out, args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", text(&o));
        assert!(text(&o).contains(says), "{args:?}: {}", text(&o));
        assert!(!out.exists(), "{args:?} left {}", out.display());
    }
    let out = tmp("bad-speed");
    let o = bin()
        .args(["ride", "--class", "D", "--speed", "0", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o).contains("--speed"), "{}", text(&o));
    assert!(!out.exists());
}

fn map(out: &Path, tile: &str, extra: &[&str]) -> Output {
    bin()
        .args([
            "escape-map",
            "--classes",
            "B:D",
            "--speed",
            "10:30:3",
            "--seeds",
            "6",
            "--length",
            "300",
            "--tile",
            tile,
        ])
        .args(extra)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap()
}

/// The map's counts are the library's; three tiles merged equal one, byte for byte, on any
/// thread count; the merge draws the map and refuses a damaged tile, another kind's merge
/// refuses its tiles.
#[test]
fn escape_map_tiles_merge_into_the_librarys_map() {
    let (whole, tiled) = (tmp("map-whole"), tmp("map-tiled"));
    let o = map(&whole, "0/1", &[]);
    assert!(o.status.success(), "{}", text(&o));
    let one = std::fs::read_to_string(whole.join("tile-0000-of-0001.csv")).unwrap();
    for i in 0..3 {
        let o = map(&tiled, &format!("{i}/3"), &["--jobs", "1"]);
        assert!(o.status.success(), "{}", text(&o));
    }
    let svg = tiled.join("map.svg");
    let o = bin()
        .arg("escape-map-merge")
        .arg(&tiled)
        .arg("3")
        .arg("--plot")
        .arg(&svg)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", text(&o));
    let three = std::fs::read_to_string(tiled.join("escape-map.csv")).unwrap();
    assert_eq!(one, three);
    assert!(
        std::fs::read_to_string(&svg)
            .unwrap()
            .contains("speed [m/s]")
    );
    // the library's counts, cell by cell
    let cells: Vec<(IsoRoadSpec, f64)> = [RoadClass::B, RoadClass::C, RoadClass::D]
        .into_iter()
        .flat_map(|c| [10.0, 20.0, 30.0].map(|v| (IsoRoadSpec::class(c, 300.0, 1), v)))
        .collect();
    let lib = escape_map(&cells, 6, &Drive::paper_car(10.0), &Progress::new()).unwrap();
    let counts: Vec<String> = one
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(5).unwrap().to_string())
        .collect();
    let want: Vec<String> = lib
        .iter()
        .map(|c| c.escape.probability().count.to_string())
        .collect();
    assert_eq!(counts, want);
    assert!(
        want.iter().any(|c| c != "0") && want.iter().any(|c| c != "6"),
        "{want:?}"
    );
    // a rerun skips the finished tile
    let o = map(&tiled, "1/3", &["--jobs", "2"]);
    assert!(
        o.status.success() && text(&o).contains("skipped"),
        "{}",
        text(&o)
    );
    // sweep-merge refuses an escape map's tiles
    let o = bin()
        .arg("sweep-merge")
        .arg(&tiled)
        .arg("3")
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(3), "{}", text(&o));
    assert!(text(&o).contains("escape-map-merge"), "{}", text(&o));
    // a damaged tile: a count changed, its digest updated so only the cell check sees it
    let t1 = tiled.join("tile-0001-of-0003.csv");
    let body = std::fs::read_to_string(&t1).unwrap();
    let mut lines: Vec<String> = body.lines().map(String::from).collect();
    let mut f: Vec<String> = lines[1].split(',').map(String::from).collect();
    f[5] = "7".into();
    lines[1] = f.join(",");
    let damaged = lines.join("\n") + "\n";
    std::fs::write(&t1, &damaged).unwrap();
    let side = t1.with_extension("json");
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&side).unwrap()).unwrap();
    v["csv_sha256"] = serde_json::json!(roadchaos_files::sha256_hex(damaged.as_bytes()));
    std::fs::write(&side, v.to_string()).unwrap();
    let o = bin()
        .arg("escape-map-merge")
        .arg(&tiled)
        .arg("3")
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(3), "{}", text(&o));
    assert!(
        text(&o).contains("\"7\" escaped of \"6\" drives"),
        "{}",
        text(&o)
    );
    // bad options
    for (args, says) in [
        (&["--seeds", "0"][..], "--seeds 0"),
        (&["--speed", "30:10:3"][..], "--speed"),
        (&["--plot", "x.svg", "--tile", "0/3"][..], "--plot"),
        (&["--classes", "D:B"][..], "--classes"),
        (&["--classes", "B,B"][..], "class B twice"),
    ] {
        let out = tmp("map-bad");
        let o = bin()
            .arg("escape-map")
            .args(args)
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", text(&o));
        assert!(text(&o).contains(says), "{args:?}: {}", text(&o));
        assert!(!out.exists());
    }
    for d in [whole, tiled] {
        let _ = std::fs::remove_dir_all(d);
    }
}
