//! `cargo xtask verify` refuses damaged folders: every kind of damage, each on a fresh copy of
//! a good folder, both as a stray change (the SHA-256 catches it) and as a consistent one (the
//! manifest updated to match, so that the parsers and schema checks must catch it).

use std::path::Path;
use std::process::Command;

use serde_json::Value;

fn xtask() -> Command {
    Command::new(env!("CARGO_BIN_EXE_xtask"))
}

fn copy(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let p = e.unwrap().path();
        let q = to.join(p.file_name().unwrap());
        if p.is_dir() {
            copy(&p, &q);
        } else {
            std::fs::copy(&p, &q).unwrap();
        }
    }
}

/// The manifest entry of `rel` made to match the file's bytes again.
fn reseal(dir: &Path, rel: &str) {
    let path = dir.join("manifest.json");
    let mut m: Value = serde_json::from_slice(&std::fs::read(&path).unwrap()).unwrap();
    let bytes = std::fs::read(dir.join(rel)).unwrap();
    for e in m["files"].as_array_mut().unwrap() {
        if e["file"] == rel {
            e["bytes"] = bytes.len().into();
            e["sha256"] = roadchaos_files::sha256_hex(&bytes).into();
        }
    }
    std::fs::write(&path, serde_json::to_string_pretty(&m).unwrap()).unwrap();
}

fn edit_manifest(dir: &Path, f: impl FnOnce(&mut Value)) {
    let path = dir.join("manifest.json");
    let mut m: Value = serde_json::from_slice(&std::fs::read(&path).unwrap()).unwrap();
    f(&mut m);
    std::fs::write(&path, serde_json::to_string_pretty(&m).unwrap()).unwrap();
}

fn replace(dir: &Path, rel: &str, from: &str, to: &str) {
    let p = dir.join(rel);
    let text = std::fs::read_to_string(&p).unwrap();
    assert!(text.contains(from), "{rel} lacks {from:?}");
    std::fs::write(&p, text.replacen(from, to, 1)).unwrap();
}

const CSV: &str = "fig2/fig2a_potential.csv";
const SIDE: &str = "fig2/fig2a_potential.json";
const SVG: &str = "fig2/fig2a_potential.svg";
const PNG: &str = "fig9/fig9_point1.png";

#[test]
fn damaged_folders_never_verify() {
    let root = tempfile::tempdir().unwrap();
    let good = root.path().join("good");
    let o = xtask()
        .args(["reproduce", "--quick", "--only", "fig2,fig9", "--out"])
        .arg(&good)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(xtask().arg("verify").arg(&good).status().unwrap().success());
    assert!(good.join(CSV).exists() && good.join(SIDE).exists());
    type Damage = (&'static str, Box<dyn Fn(&Path)>, &'static str);
    let damages: Vec<Damage> = vec![
        (
            "truncated table",
            Box::new(|d| {
                let t = std::fs::read(d.join(CSV)).unwrap();
                std::fs::write(d.join(CSV), &t[..t.len() / 2]).unwrap();
            }),
            "bytes, the manifest has",
        ),
        (
            "one byte changed",
            Box::new(|d| replace(d, SVG, "<svg", "<svG")),
            "SHA-256",
        ),
        (
            "a file deleted",
            Box::new(|d| std::fs::remove_file(d.join(PNG)).unwrap()),
            "fig9_point1.png",
        ),
        (
            "no manifest",
            Box::new(|d| std::fs::remove_file(d.join("manifest.json")).unwrap()),
            "manifest.json",
        ),
        (
            "a path out of the folder",
            Box::new(|d| {
                edit_manifest(d, |m| {
                    m["files"][0]["file"] = "../good/REPORT.md".into();
                })
            }),
            "points outside the folder",
        ),
        (
            "an absolute path",
            Box::new(|d| {
                edit_manifest(d, |m| {
                    m["files"][0]["file"] = "/etc/hostname".into();
                })
            }),
            "points outside the folder",
        ),
        (
            "REPORT.md not listed",
            Box::new(|d| {
                edit_manifest(d, |m| {
                    m["files"]
                        .as_array_mut()
                        .unwrap()
                        .retain(|e| e["file"] != "REPORT.md");
                })
            }),
            "does not list REPORT.md",
        ),
        (
            "a file listed twice",
            Box::new(|d| {
                edit_manifest(d, |m| {
                    let first = m["files"][0].clone();
                    m["files"].as_array_mut().unwrap().push(first);
                })
            }),
            "listed twice",
        ),
        (
            "a NaN in a table",
            Box::new(|d| {
                let text = std::fs::read_to_string(d.join(CSV)).unwrap();
                let line = text.lines().nth(1).unwrap().to_owned();
                let first = line.split(',').next().unwrap().to_owned();
                replace(d, CSV, &line, &line.replacen(&first, "NaN", 1));
                reseal(d, CSV);
            }),
            "is not a \"float\"",
        ),
        (
            "a row dropped",
            Box::new(|d| {
                let text = std::fs::read_to_string(d.join(CSV)).unwrap();
                let line = text.lines().nth(2).unwrap().to_owned();
                replace(d, CSV, &format!("{line}\n"), "");
                reseal(d, CSV);
            }),
            "rows, the manifest has",
        ),
        (
            "a header renamed",
            Box::new(|d| {
                let text = std::fs::read_to_string(d.join(CSV)).unwrap();
                let head = text
                    .lines()
                    .next()
                    .unwrap()
                    .split(',')
                    .next()
                    .unwrap()
                    .to_owned();
                replace(d, CSV, &head, "renamed");
                reseal(d, CSV);
            }),
            "header",
        ),
        (
            "an SVG that is not XML",
            Box::new(|d| {
                replace(d, SVG, "</svg>", "");
                reseal(d, SVG);
            }),
            "fig2a_potential.svg",
        ),
        (
            "an SVG whose text is too small for a slide",
            Box::new(|d| {
                replace(
                    d,
                    SVG,
                    "font-size=\"64.51612903225806\"",
                    "font-size=\"40\"",
                );
                reseal(d, SVG);
            }),
            "px high as shown",
        ),
        (
            "an SVG whose title runs off the canvas",
            Box::new(|d| {
                replace(
                    d,
                    SVG,
                    "Fig. 2a: potential V(y)",
                    &"Fig. 2a: potential V(y) ".repeat(4),
                );
                reseal(d, SVG);
            }),
            "does not fit in the canvas",
        ),
        (
            "an SVG that draws no data",
            Box::new(|d| {
                let p = d.join(SVG);
                let text = std::fs::read_to_string(&p).unwrap();
                let kept: Vec<&str> = text
                    .lines()
                    .filter(|l| !l.starts_with("<polyline") || l.matches(',').count() <= 2)
                    .collect();
                std::fs::write(&p, kept.join("\n")).unwrap();
                reseal(d, SVG);
            }),
            "draws no curve and no point",
        ),
        (
            "a PNG cut short",
            Box::new(|d| {
                let b = std::fs::read(d.join(PNG)).unwrap();
                std::fs::write(d.join(PNG), &b[..b.len() - 20]).unwrap();
                reseal(d, PNG);
            }),
            "fig9_point1.png",
        ),
        (
            "a sidecar without provenance",
            Box::new(|d| {
                replace(d, SIDE, "\"generated_by\"", "\"made_by\"");
                reseal(d, SIDE);
            }),
            "generated_by",
        ),
        (
            "a sidecar with another row count",
            Box::new(|d| {
                let v: Value =
                    serde_json::from_slice(&std::fs::read(d.join(SIDE)).unwrap()).unwrap();
                let rows = v["rows"].to_string();
                replace(d, SIDE, &format!("\"rows\": {rows}"), "\"rows\": 1");
                reseal(d, SIDE);
            }),
            "its table has",
        ),
        (
            "a link out of the folder",
            Box::new(|d| {
                std::fs::remove_file(d.join(CSV)).unwrap();
                std::os::unix::fs::symlink("/etc/hostname", d.join(CSV)).unwrap();
                reseal(d, CSV);
            }),
            "a link out of the folder",
        ),
    ];
    for (k, (what, damage, message)) in damages.iter().enumerate() {
        let dir = root.path().join(format!("damaged-{k}"));
        copy(&good, &dir);
        damage(&dir);
        let o = xtask().arg("verify").arg(&dir).output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success(), "{what}: verified");
        assert!(err.contains(message), "{what}: {err}");
    }
}
