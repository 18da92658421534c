//! A sweep and an exact RQA as Slurm job arrays on a real (local, one-node) cluster: the scripts
//! a user copies (`scripts/slurm/`) submitted with `sbatch --array`, merge jobs that depend on
//! the arrays, a failed index resubmitted, and the merged results equal byte for byte to the
//! single-process runs. Runs when `ROADCHAOS_SLURM=1` (`.ci/run` sets it after
//! `scripts/slurm-local.sh start` succeeded); otherwise says SKIPPED and why.

use std::path::{Path, PathBuf};
use std::process::Command;

fn scripts() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scripts/slurm")
}

/// `sbatch --parsable --wait …`: the job id, after the job (every task of an array) ended;
/// `None` when a task failed.
fn sbatch(dir: &Path, args: &[&str]) -> Option<String> {
    let out = Command::new("sbatch")
        .args(["--parsable", "--wait", "--chdir"])
        .arg(dir)
        .arg("--output")
        .arg(dir.join("slurm-%A_%a.out"))
        .args(args)
        .env("ROADCHAOS", env!("CARGO_BIN_EXE_roadchaos"))
        .output()
        .expect("sbatch runs");
    let id = String::from_utf8_lossy(&out.stdout).trim().to_string();
    out.status.success().then_some(id)
}

/// Whether the test has a cluster to run on; says SKIPPED when it has not.
fn cluster() -> bool {
    let on = std::env::var("ROADCHAOS_SLURM").as_deref() == Ok("1");
    if !on {
        eprintln!(
            "SKIPPED: the Slurm job-array tests need a running cluster and ROADCHAOS_SLURM=1 (scripts/slurm-local.sh start, as .ci/run does)"
        );
    }
    on
}

#[test]
fn sweep_tiles_as_a_job_array_merge_to_the_single_process_table() {
    if !cluster() {
        return;
    }
    let dir = std::env::temp_dir().join(format!("roadchaos-slurm-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let grid = ["--omega", "1:2:5", "--a", "0.001:0.5:4", "--time", "200"];
    // the single-process reference
    let whole = dir.join("whole");
    let run = |args: &[&str]| {
        let out = Command::new(env!("CARGO_BIN_EXE_roadchaos"))
            .args(args)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    };
    let whole_s = whole.to_str().unwrap();
    run(&[&["sweep", "--out", whole_s, "--tile", "0/1"][..], &grid].concat());
    run(&["sweep-merge", whole_s, "1"]);

    // four tiles as an array, but index 2 left out (as if it had failed), then resubmitted
    let tiled = dir.join("tiled");
    let tiled_s = tiled.to_str().unwrap();
    let array = scripts().join("sweep-array.sh");
    let array_s = array.to_str().unwrap();
    let first = sbatch(
        &dir,
        &[&["--array=0,1,3", array_s, "4", tiled_s][..], &grid].concat(),
    )
    .expect("the array's tasks succeed");
    assert!(!first.is_empty());
    // merging now is refused: tile 2 is missing
    let merge = scripts().join("merge.sh");
    let merge_s = merge.to_str().unwrap();
    assert!(
        sbatch(&dir, &[merge_s, "4", tiled_s]).is_none(),
        "a merge with a tile missing must fail"
    );
    // resubmit the missing index, and merge after it (a dependent job)
    let again = sbatch(
        &dir,
        &[&["--array=2", array_s, "4", tiled_s][..], &grid].concat(),
    )
    .expect("the resubmitted task succeeds");
    let dependency = format!("--dependency=afterok:{again}");
    sbatch(&dir, &[&dependency, merge_s, "4", tiled_s]).expect("the merge succeeds");
    let one = std::fs::read(whole.join("sweep.csv")).unwrap();
    let four = std::fs::read(tiled.join("sweep.csv")).unwrap();
    assert_eq!(one.len(), four.len());
    assert!(
        one == four,
        "the merged table differs from the single-process one"
    );
    assert_eq!(
        String::from_utf8(one).unwrap().lines().count(),
        1 + 5 * 4,
        "a header and one row per grid point"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn rqa_parts_as_a_job_array_merge_to_the_single_process_result() {
    if !cluster() {
        return;
    }
    let dir = rqa_folder("rqa");
    let options = [
        "--column", "2", "--dim", "2", "--delay", "3", "--eps", "0.15",
    ];
    let single = single_rqa(&dir, &options);
    let array = scripts().join("rqa-array.sh");
    let merge = scripts().join("rqa-merge.sh");
    let (array_s, merge_s) = (array.to_str().unwrap(), merge.to_str().unwrap());
    // six parts, part 4 first left out (a failed task), then resubmitted, then the merge
    sbatch(
        &dir,
        &[
            &["--array=0-3,5", array_s, "6", "parts", "series.csv"][..],
            &options,
        ]
        .concat(),
    )
    .expect("the array's tasks succeed");
    assert!(
        sbatch(&dir, &[merge_s, "parts", "early.json"]).is_none(),
        "a merge with a part missing must fail"
    );
    assert!(
        !dir.join("early.json").exists(),
        "a failed merge leaves no result"
    );
    let again = sbatch(
        &dir,
        &[
            &["--array=4", array_s, "6", "parts", "series.csv"][..],
            &options,
        ]
        .concat(),
    )
    .expect("the resubmitted task succeeds");
    let dependency = format!("--dependency=afterok:{again}");
    sbatch(&dir, &[&dependency, merge_s, "parts", "result.json"]).expect("the merge succeeds");
    let merged = std::fs::read(dir.join("result.json")).unwrap();
    assert!(
        merged == single,
        "the merged result differs from the single run:\n{}",
        String::from_utf8_lossy(&merged)
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// A fresh folder with `series.csv`: a sine and a logistic stretch, lines of many lengths
/// across the parts.
fn rqa_folder(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("roadchaos-slurm-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let mut x = 0.3;
    let mut csv = String::from("t,x\n");
    for i in 0..1500 {
        x = 4.0 * x * (1.0 - x);
        let v = if (i / 300) % 2 == 0 {
            (0.21 * i as f64).sin()
        } else {
            x
        };
        csv.push_str(&format!("{i},{v}\n"));
    }
    std::fs::write(dir.join("series.csv"), csv).unwrap();
    dir
}

/// The single-process run's standard output.
fn single_rqa(dir: &Path, options: &[&str]) -> Vec<u8> {
    let single = Command::new(env!("CARGO_BIN_EXE_roadchaos"))
        .current_dir(dir)
        .args([&["rqa", "series.csv"][..], options].concat())
        .output()
        .unwrap();
    assert!(
        single.status.success(),
        "{}",
        String::from_utf8_lossy(&single.stderr)
    );
    single.stdout
}

/// An RR target as docs/cluster.md runs it: a first job resolves the exact ε once
/// (`--resolve-epsilon`), the array's parts compute with it (each says so in its log), and the
/// merge prints the single `--rr` run.
#[test]
fn an_rr_target_resolved_by_a_first_job_serves_the_array() {
    if !cluster() {
        return;
    }
    let dir = rqa_folder("rqa-rr");
    let options = [
        "--column", "2", "--dim", "2", "--delay", "3", "--rr", "0.05",
    ];
    let single = single_rqa(&dir, &options);
    let wrap = format!(
        "--wrap=\"$ROADCHAOS\" rqa series.csv {} --resolve-epsilon parts",
        options.join(" ")
    );
    let first = sbatch(&dir, &[&wrap]).expect("the first job resolves ε");
    let array = scripts().join("rqa-array.sh");
    let dependency = format!("--dependency=afterok:{first}");
    let parts = sbatch(
        &dir,
        &[
            &[
                &dependency,
                "--array=0-3",
                array.to_str().unwrap(),
                "4",
                "parts",
                "series.csv",
            ][..],
            &options,
        ]
        .concat(),
    )
    .expect("the array's tasks succeed");
    for i in 0..4 {
        let log = std::fs::read_to_string(dir.join(format!("slurm-{parts}_{i}.out"))).unwrap();
        assert!(
            log.contains("from parts/rqa-epsilon.json"),
            "task {i}: {log}"
        );
    }
    let merge = scripts().join("rqa-merge.sh");
    sbatch(&dir, &[merge.to_str().unwrap(), "parts", "result.json"]).expect("the merge succeeds");
    let merged = std::fs::read(dir.join("result.json")).unwrap();
    assert!(
        merged == single,
        "the merged result differs from the single run:\n{}",
        String::from_utf8_lossy(&merged)
    );
    let _ = std::fs::remove_dir_all(&dir);
}
