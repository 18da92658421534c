//! `basin --attractors --tile i/n` and `basin-merge`: tiles of rows merged give the files of one
//! run over the whole grid byte for byte (the quarter car at point '1' with its fatal shocks;
//! the twin well's chaotic set from a model file, rebuilt from the text the tiles record); a
//! rerun skips a whole tile; options of the merge, damaged and missing tiles and tiles of
//! another model are refused.

use std::path::Path;
use std::process::{Command, Output};

use crate::model_files::roadchaos;

/// `x'' + 0.25 x' − x + x³ = a sin ωt`, both wells kept.
const TWIN: &str = include_str!("../../../../models/duffing-two-wells.toml");

fn run(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_roadchaos"))
        .current_dir(dir)
        .args(args)
        .output()
        .unwrap()
}

/// The whole grid's files and the merged tiles' files are the same bytes (and the measures on
/// stdout the same).
fn tiled_equals_whole(d: &Path, grid: &[&str], tiles: usize, merge_options: &[&str]) {
    let whole = roadchaos(
        d,
        &[
            &["basin", "--attractors", "att.csv", "--out", "lab.csv"],
            grid,
            merge_options,
        ]
        .concat(),
    );
    for i in 0..tiles {
        let tile = format!("{i}/{tiles}");
        roadchaos(
            d,
            &[
                &["basin", "--attractors", "--tile", &tile, "--out", "tiles"],
                grid,
            ]
            .concat(),
        );
    }
    let n = tiles.to_string();
    let merged = roadchaos(d, &[&["basin-merge", "tiles", &n], merge_options].concat());
    assert_eq!(whole.stdout, merged.stdout, "the measures");
    for (a, b) in [
        ("lab.csv", "tiles/basin.csv"),
        ("att.csv", "tiles/attractors.csv"),
    ] {
        assert_eq!(
            std::fs::read(d.join(a)).unwrap(),
            std::fs::read(d.join(b)).unwrap(),
            "{b}"
        );
    }
    let side: serde_json::Value =
        serde_json::from_slice(&std::fs::read(d.join("tiles/basin.json")).unwrap()).unwrap();
    assert_eq!(side["generated_by"], "roadchaos basin-merge");
    assert_eq!(side["tiles"], tiles);
}

#[test]
fn quarter_car_tiles_merge_into_the_whole_grid() {
    let dir = tempfile::tempdir().unwrap();
    // 11 % of the cells stay on the resonant orbit, the others escape (their times merged)
    let grid = [
        "--omega",
        "1.5",
        "--a",
        "0.08",
        "--y0",
        "-0.25:0.25:7",
        "--v0",
        "-0.35:0.35:5",
    ];
    tiled_equals_whole(dir.path(), &grid, 3, &["--shocks"]);
}

#[test]
fn model_file_tiles_merge_resume_and_refuse() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("twin.toml"), TWIN).unwrap();
    let grid = [
        "--model",
        "twin.toml",
        "--omega",
        "1.2",
        "--a",
        "0.3",
        "--y0",
        "-1.8:1.8:8",
        "--v0",
        "-1.2:1.2:6",
    ];
    tiled_equals_whole(d, &grid, 2, &[]);
    let side = d.join("tiles/tile-0001-of-0002.json");
    let before = std::fs::read(&side).unwrap();
    let o = roadchaos(
        d,
        &[
            &["basin", "--attractors", "--tile", "1/2", "--out", "tiles"],
            &grid[..],
        ]
        .concat(),
    );
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("skipped"),
        "{o:?}"
    );
    assert_eq!(std::fs::read(&side).unwrap(), before);
    // a tile run takes no option of the merge
    let o = run(
        d,
        &[
            &[
                "basin",
                "--attractors",
                "--tile",
                "0/2",
                "--out",
                "t2",
                "--plot",
                "m.svg",
            ],
            &grid[..],
        ]
        .concat(),
    );
    assert_eq!(o.status.code(), Some(2), "{o:?}");
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("--plot"),
        "{o:?}"
    );
    // a damaged tile: its rows' attractors edited
    let text = String::from_utf8(before.clone()).unwrap();
    let edited = text.replacen("\"cells\": ", "\"cells\": 1", 1);
    assert_ne!(edited, text);
    std::fs::write(&side, edited).unwrap();
    let o = run(d, &["basin-merge", "tiles", "2"]);
    assert_eq!(o.status.code(), Some(3), "{o:?}");
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("digest"),
        "{o:?}"
    );
    // a missing tile
    std::fs::remove_file(&side).unwrap();
    let o = run(d, &["basin-merge", "tiles", "2"]);
    assert_eq!(o.status.code(), Some(3), "{o:?}");
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("tile 1 of 2"),
        "{o:?}"
    );
    // the second tile from another model file: other settings, refused
    std::fs::write(d.join("other.toml"), TWIN.replace("0.25", "0.3")).unwrap();
    let mut other = grid;
    other[1] = "other.toml";
    roadchaos(
        d,
        &[
            &[
                "basin",
                "--attractors",
                "--tile",
                "1/2",
                "--out",
                "tiles",
                "--overwrite",
            ],
            &other[..],
        ]
        .concat(),
    );
    let o = run(d, &["basin-merge", "tiles", "2"]);
    assert_eq!(o.status.code(), Some(3), "{o:?}");
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("other settings than tile 0"),
        "{o:?}"
    );
}
