//! `roadchaos rqa … --tile i/n --partial DIR` then `roadchaos rqa-merge DIR`: the merged result
//! is the single run's output byte for byte (JSON and CSV, auto and cross, Theiler windows, an
//! RR target), and parts that do not make one analysis are refused, naming the file.

use std::path::{Path, PathBuf};
use std::process::Output;

use crate::common::{bin, ok};

fn tmp(name: &str) -> PathBuf {
    crate::common::tmp("rqa-parts", name)
}

fn run(dir: &Path, args: &[&str]) -> Output {
    bin().current_dir(dir).args(args).output().unwrap()
}

/// A series with stretches of a cycle (long diagonal lines across the parts' borders) and of
/// chaos.
fn write_series(dir: &Path, name: &str, n: usize, x0: f64) {
    let mut x = x0;
    let mut csv = String::from("x\n");
    for i in 0..n {
        x = 4.0 * x * (1.0 - x);
        let v = if (i / 80) % 2 == 0 {
            (i % 9) as f64 / 9.0
        } else {
            x
        };
        csv.push_str(&format!("{v}\n"));
    }
    std::fs::write(dir.join(name), csv).unwrap();
}

#[test]
fn merged_parts_print_the_single_run() {
    let dir = tmp("same");
    write_series(&dir, "x.csv", 700, 0.3);
    write_series(&dir, "y.csv", 450, 0.6);
    let embed = ["--column", "1", "--dim", "2", "--delay", "1"];
    for (name, extra) in [
        ("auto", vec!["--eps", "0.1"]),
        (
            "theiler",
            vec!["--eps", "0.2", "--profile", "accrqa", "--theiler", "3"],
        ),
        ("rr", vec!["--rr", "0.05", "--profile", "pyunicorn"]),
        (
            "cross",
            vec!["--eps", "0.1", "--cross", "y.csv", "--theiler", "0"],
        ),
    ] {
        let base: Vec<&str> = [&["rqa", "x.csv"][..], &embed, &extra].concat();
        for format in ["json", "csv"] {
            let whole = ok(&run(&dir, &[&base[..], &["--format", format]].concat()));
            for parts in [1usize, 3, 8] {
                let folder = format!("parts-{name}-{format}-{parts}");
                // the parts in reverse order, as an array's tasks may finish
                for i in (0..parts).rev() {
                    let tile = format!("{i}/{parts}");
                    let out = ok(&run(
                        &dir,
                        &[&base[..], &["--tile", &tile, "--partial", &folder]].concat(),
                    ));
                    assert!(
                        out.trim_end()
                            .ends_with(&format!("rqa-part-{i:04}-of-{parts:04}.part"))
                    );
                }
                let merged = ok(&run(&dir, &["rqa-merge", &folder, "--format", format]));
                assert_eq!(merged, whole, "{name}, {format}, {parts} parts");
            }
        }
    }
}

/// `--resolve-epsilon DIR` searches the exact ε of an `--rr` target once; the parts compute
/// with it (they say so, and a doctored ε changes their result) and merge into the single
/// `--rr` run; a part with other options is refused and leaves no file.
#[test]
fn an_rr_target_resolved_once_serves_every_part() {
    let dir = tmp("resolved");
    write_series(&dir, "x.csv", 700, 0.3);
    let base = [
        "rqa", "x.csv", "--column", "1", "--dim", "2", "--rr", "0.05",
    ];
    let whole = ok(&run(&dir, &base));
    let resolve = run(&dir, &[&base[..], &["--resolve-epsilon", "f"]].concat());
    assert!(ok(&resolve).trim_end().ends_with("rqa-epsilon.json"));
    let part = |i: usize, folder: &str, extra: &[&str]| {
        let tile = format!("{i}/3");
        run(
            &dir,
            &[&base[..], extra, &["--tile", &tile, "--partial", folder]].concat(),
        )
    };
    for i in 0..3 {
        let out = part(i, "f", &[]);
        ok(&out);
        let err = String::from_utf8_lossy(&out.stderr).to_string();
        assert!(err.contains("rqa-epsilon.json"), "{err}");
    }
    assert_eq!(ok(&run(&dir, &["rqa-merge", "f"])), whole);
    // the parts read the ε and check it against its digest: an edited one is refused
    let text = std::fs::read_to_string(dir.join("f/rqa-epsilon.json")).unwrap();
    let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
    v["epsilon"] = serde_json::json!(0.25);
    std::fs::create_dir_all(dir.join("g")).unwrap();
    std::fs::write(dir.join("g/rqa-epsilon.json"), v.to_string()).unwrap();
    let out = part(0, "g", &[]);
    assert_eq!(out.status.code(), Some(3));
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(
        err.contains("its epsilon does not match its digest"),
        "{err}"
    );
    assert!(!dir.join("g/rqa-part-0000-of-0003.part").exists());
    // other options than the resolving run's
    let out = part(0, "f", &["--profile", "pyunicorn"]);
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(out.status.code(), Some(5), "{err}");
    assert!(err.contains("was resolved for other settings"), "{err}");
    std::fs::remove_file(dir.join("f/rqa-part-0000-of-0003.part")).unwrap();
    let out = part(0, "f", &["--profile", "pyunicorn"]);
    assert_eq!(out.status.code(), Some(5));
    assert!(!dir.join("f/rqa-part-0000-of-0003.part").exists());
}

#[test]
fn parts_of_different_analyses_are_refused() {
    let dir = tmp("refused");
    write_series(&dir, "x.csv", 300, 0.3);
    let part = |i: usize, n: usize, folder: &str, eps: &str| {
        run(
            &dir,
            &[
                "rqa",
                "x.csv",
                "--eps",
                eps,
                "--tile",
                &format!("{i}/{n}"),
                "--partial",
                folder,
            ],
        )
    };
    for i in [0, 1, 3] {
        ok(&part(i, 4, "p", "0.1"));
    }
    let refusal = |out: Output, code: i32, text: &str| {
        let err = String::from_utf8_lossy(&out.stderr).to_string();
        assert_eq!(out.status.code(), Some(code), "{err}");
        assert!(err.contains(text), "{err}");
        assert!(out.stdout.is_empty());
    };
    refusal(run(&dir, &["rqa-merge", "p"]), 3, "part 2 of 4 is missing");
    // the merge's memory is checked before a part is read whole
    refusal(
        run(&dir, &["rqa-merge", "p", "--max-memory", "0"]),
        2,
        "the merge needs about 1 MB, over the limit of 0 MB",
    );
    // another ε in the folder
    ok(&part(2, 4, "q", "0.2"));
    std::fs::copy(
        dir.join("q/rqa-part-0002-of-0004.part"),
        dir.join("p/rqa-part-0002-of-0004.part"),
    )
    .unwrap();
    refusal(run(&dir, &["rqa-merge", "p"]), 3, "settings differ");
    std::fs::remove_file(dir.join("p/rqa-part-0002-of-0004.part")).unwrap();
    // the same path with other contents: the digests differ; a part of it into the folder is
    // refused (exit 5, the old parts kept), and one made elsewhere does not merge
    write_series(&dir, "x.csv", 300, 0.31);
    refusal(
        part(2, 4, "p", "0.1"),
        5,
        "a part of an analysis with other inputs",
    );
    assert!(!dir.join("p/rqa-part-0002-of-0004.part").exists());
    ok(&part(2, 4, "r", "0.1"));
    std::fs::copy(
        dir.join("r/rqa-part-0002-of-0004.part"),
        dir.join("p/rqa-part-0002-of-0004.part"),
    )
    .unwrap();
    refusal(
        run(&dir, &["rqa-merge", "p"]),
        3,
        "inputs (sizes or SHA-256 digests) differ",
    );
    std::fs::remove_file(dir.join("p/rqa-part-0002-of-0004.part")).unwrap();
    // a part under another part's name
    write_series(&dir, "x.csv", 300, 0.3);
    ok(&part(2, 4, "p", "0.1"));
    std::fs::copy(
        dir.join("p/rqa-part-0001-of-0004.part"),
        dir.join("p/rqa-part-0003-of-0004.part"),
    )
    .unwrap();
    refusal(
        run(&dir, &["rqa-merge", "p"]),
        3,
        "which belongs in rqa-part-0001-of-0004.part",
    );
    refusal(
        run(&dir, &["rqa-merge", "empty-folder-missing"]),
        3,
        "empty-folder-missing",
    );
    refusal(part(4, 4, "p", "0.1"), 2, "--tile \"4/4\"");
    let out = run(&dir, &["rqa", "x.csv", "--eps", "0.1", "--tile", "0/2"]);
    assert_eq!(out.status.code(), Some(2), "--tile needs --partial");
}
