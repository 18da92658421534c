//! `roadchaos sweep --plot` and `basin --plot`: an SVG map beside the table, one filled cell per
//! grid point in the colour of its class, the legend naming exactly the classes present, the
//! plot path checked before the work starts.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use roadchaos_files::plot::{BASIN_KINDS, RGBColor, SWEEP_CLASSES};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_roadchaos"))
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("roadchaos-plots-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn run(args: &[&str], extra: &[&Path]) -> Output {
    let out = bin().args(args).args(extra).output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// The fill colour plotters writes for a class.
fn fill(c: RGBColor) -> String {
    format!("fill=\"#{:02X}{:02X}{:02X}\"", c.0, c.1, c.2)
}

/// The texts of an SVG.
fn texts(svg: &str) -> Vec<String> {
    assert!(svg.starts_with("<svg"));
    svg.split("<text")
        .skip(1)
        .map(|t| {
            let body = &t[t.find('>').unwrap() + 1..];
            body[..body.find("</text>").unwrap()].trim().to_string()
        })
        .collect()
}

#[test]
fn sweep_plot_shows_the_tables_classes() {
    let dir = tmp("sweep");
    let plot = dir.join("map.svg");
    run(
        &[
            "sweep",
            "--omega",
            "1:2:5",
            "--a",
            "0.01:0.2:6",
            "--time",
            "200",
            "--plot",
        ],
        &[&plot, Path::new("--out"), &dir.join("s")],
    );
    let csv = std::fs::read_to_string(dir.join("s/tile-0000-of-0001.csv")).unwrap();
    let classes: BTreeSet<String> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(2).unwrap().to_string())
        .collect();
    assert_eq!(csv.lines().count(), 1 + 5 * 6);
    let svg = std::fs::read_to_string(&plot).unwrap();
    assert!(
        svg.contains("width=\"960\" height=\"640\""),
        "a slide-sized drawing"
    );
    let t = texts(&svg);
    assert!(
        t.iter().any(|s| s.starts_with("Classes from rest")),
        "{t:?}"
    );
    assert!(
        t.iter().any(|s| s == "forcing frequency ω") && t.iter().any(|s| s == "road amplitude a")
    );
    for (label, colour) in SWEEP_CLASSES {
        let present = classes.contains(label);
        assert_eq!(
            t.iter().any(|s| s == label),
            present,
            "legend entry {label}"
        );
        assert_eq!(svg.contains(&fill(colour)), present, "cells of {label}");
    }
}

#[test]
fn basin_plot_and_its_refusal() {
    let dir = tmp("basin");
    let (csv, plot) = (dir.join("b.csv"), dir.join("b.svg"));
    let args = [
        "basin",
        "--omega",
        "1.5",
        "--a",
        "0.08",
        "--y0",
        "-0.3:0.3:12",
        "--v0",
        "-0.3:0.3:12",
        "--time",
        "50",
        "--out",
    ];
    run(&args, &[&csv, Path::new("--plot"), &plot]);
    let table = std::fs::read_to_string(&csv).unwrap();
    // the escape time is the third column, empty where the state stayed; its band in forcing
    // periods T = 2π/1.5, counted here from the table
    let period = std::f64::consts::TAU / 1.5;
    let bands: BTreeSet<usize> = table
        .lines()
        .skip(1)
        .map(|l| match l.split(',').nth(2).unwrap() {
            "" => 0,
            t => match t.parse::<f64>().unwrap() / period {
                n if n >= 100.0 => 1,
                n if n >= 10.0 => 2,
                n if n >= 1.0 => 3,
                _ => 4,
            },
        })
        .collect();
    assert!(bands.contains(&0) && bands.len() >= 3, "{bands:?}");
    let svg = std::fs::read_to_string(&plot).unwrap();
    assert!(
        svg.contains("width=\"960\" height=\"640\""),
        "a slide-sized drawing"
    );
    let t = texts(&svg);
    assert!(
        t.iter()
            .any(|s| s.starts_with("Safe basin at ω = 1.5, a = 0.08")),
        "{t:?}"
    );
    // the legend names exactly the bands the table holds, each drawn in its colour
    for (band, (label, colour)) in BASIN_KINDS.iter().enumerate() {
        assert_eq!(
            t.iter().any(|s| s == label) && svg.contains(&fill(*colour)),
            bands.contains(&band),
            "{label}"
        );
    }

    // a plot under a regular file (the first table): refused before the work, no table left behind
    let csv2 = dir.join("c.csv");
    let out = bin()
        .args(args)
        .arg(&csv2)
        .arg("--plot")
        .arg(csv.join("b.svg"))
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(4),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(String::from_utf8_lossy(&out.stderr).contains("--plot"));
    assert!(!csv2.exists());
}

#[test]
fn rqa_plot_as_svg_has_axes_and_the_image() {
    let dir = tmp("rqa");
    let input = dir.join("sine.csv");
    let mut csv = String::from("x\n");
    for i in 0..500 {
        csv.push_str(&format!("{}\n", (0.2 * i as f64).sin()));
    }
    std::fs::write(&input, csv).unwrap();
    let (svg, png) = (dir.join("rp.svg"), dir.join("rp.png"));
    for plot in [&svg, &png] {
        run(
            &[
                "rqa",
                "--column",
                "1",
                "--dim",
                "2",
                "--delay",
                "5",
                "--eps",
                "0.1",
                "--plot-size",
                "100",
                "--plot",
            ],
            &[plot, Path::new("--output"), &dir.join("out.json"), &input],
        );
    }
    let text = std::fs::read_to_string(&svg).unwrap();
    let t = texts(&text);
    assert!(
        t.iter().any(|s| s == "sine.csv: ε = 1.000e-1, N = 495"),
        "{t:?}"
    );
    assert!(t.iter().any(|s| s == "point i") && t.iter().any(|s| s == "point j"));
    // the image inside is the PNG that --plot rp.png writes, byte for byte
    let b64 = text.split("data:image/png;base64,").nth(1).unwrap();
    let b64 = &b64[..b64.find('"').unwrap()];
    let png_bytes = std::fs::read(&png).unwrap();
    assert!(png_bytes.starts_with(b"\x89PNG"));
    use base64::prelude::{BASE64_STANDARD, Engine as _};
    assert_eq!(BASE64_STANDARD.decode(b64).unwrap(), png_bytes);
    assert!(
        text.contains("width=\"760\" height=\"760\""),
        "a square drawing"
    );
}

/// `--cross` and `--joint` with `--plot`: the N × M (or N × N joint) matrix of the library,
/// drawn as `roadchaos_files::recurrence_png` draws it, byte for byte, and titled by its kind.
#[test]
fn cross_and_joint_plots_are_the_librarys_matrices() {
    use roadchaos_rqa::{
        Norm, Points, Profile, Settings, cross_recurrence_matrix, joint_recurrence_matrix,
    };
    let dir = tmp("cross-plot");
    let series = |name: &str, n: usize, f: f64| {
        let v: Vec<f64> = (0..n).map(|i| (f * i as f64).sin()).collect();
        let mut csv = String::from("x\n");
        for x in &v {
            csv.push_str(&format!("{x}\n"));
        }
        let path = dir.join(name);
        std::fs::write(&path, csv).unwrap();
        (path, Points::from_columns(vec![v]).unwrap())
    };
    let (x_path, x) = series("x.csv", 300, 0.2);
    let (y_path, y) = series("y.csv", 170, 0.21);
    let (z_path, z) = series("z.csv", 300, 0.13);
    let settings = Settings::new(Norm::Euclidean, 0.1, Profile::Paper);
    let plot = |mode: &str, second: &Path, name: &str| {
        let path = dir.join(name);
        run(
            &["rqa", "--eps", "0.1", "--plot-size", "100", mode],
            &[
                second,
                Path::new("--plot"),
                &path,
                Path::new("--output"),
                &dir.join("out.json"),
                &x_path,
            ],
        );
        path
    };
    let png = std::fs::read(plot("--cross", &y_path, "cross.png")).unwrap();
    let (m, _) = cross_recurrence_matrix(&x, &y, &settings).unwrap();
    assert_eq!((m.rows(), m.cols()), (300, 170));
    assert_eq!(png, roadchaos_files::recurrence_png(&m, 100).unwrap());
    let text = std::fs::read_to_string(plot("--cross", &y_path, "cross.svg")).unwrap();
    let t = texts(&text);
    assert!(
        t.iter().any(|s| s == "cross: ε = 1.000e-1, 300 × 170"),
        "{t:?}"
    );
    assert!(t.iter().any(|s| s == "point j of y.csv") && t.iter().any(|s| s == "point i of x.csv"));

    let png = std::fs::read(plot("--joint", &z_path, "joint.png")).unwrap();
    let (j, _) = joint_recurrence_matrix(&x, &settings, &z, &settings).unwrap();
    assert_eq!(png, roadchaos_files::recurrence_png(&j, 100).unwrap());
    // not the auto recurrence plot of the input
    let (auto, _) = roadchaos_rqa::recurrence_matrix(&x, &settings).unwrap();
    assert_ne!(png, roadchaos_files::recurrence_png(&auto, 100).unwrap());
    let t = texts(&std::fs::read_to_string(plot("--joint", &z_path, "joint.svg")).unwrap());
    assert!(
        t.iter()
            .any(|s| s == "joint: ε = 1.000e-1, 1.000e-1, N = 300"),
        "{t:?}"
    );
}

#[test]
fn merged_map_equals_the_untiled_one() {
    let dir = tmp("merge");
    let grid = ["--omega", "1:2:6", "--a", "0.01:0.2:5", "--time", "200"];
    let whole = dir.join("whole.svg");
    run(
        &[&["sweep"][..], &grid, &["--plot"]].concat(),
        &[&whole, Path::new("--out"), &dir.join("w")],
    );
    for tile in ["0/3", "1/3", "2/3"] {
        run(
            &[&["sweep"][..], &grid, &["--tile", tile, "--out"]].concat(),
            &[&dir.join("t")],
        );
    }
    let merged = dir.join("merged.svg");
    run(
        &["sweep-merge"],
        &[&dir.join("t"), Path::new("3"), Path::new("--plot"), &merged],
    );
    let (a, b) = (
        std::fs::read_to_string(&whole).unwrap(),
        std::fs::read_to_string(&merged).unwrap(),
    );
    // the same cells, legend and axes; only the title and the y label differ
    let strip = |s: &str| {
        s.replace(
            "Classes from rest, tile 0 of 1 (quarter car, Eq. 8 as printed)",
            "TITLE",
        )
        .replace("Classes from rest, 3 tiles merged", "TITLE")
        .replace("road amplitude a", "Y")
        .replace("forcing amplitude a", "Y")
    };
    assert_eq!(strip(&a), strip(&b));
    assert!(a.contains(&fill(SWEEP_CLASSES[0].1)));
}
