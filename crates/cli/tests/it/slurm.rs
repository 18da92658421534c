//! A sweep as a Slurm job array on a real (local, one-node) cluster: the scripts a user copies
//! (`scripts/slurm/sweep-array.sh`, `merge.sh`) submitted with `sbatch --array`, a merge job
//! that depends on the array, a failed index resubmitted, and the merged table equal byte for
//! byte to the single-process run. Runs when `ROADCHAOS_SLURM=1` (`.ci/run` sets it after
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

#[test]
fn sweep_tiles_as_a_job_array_merge_to_the_single_process_table() {
    if std::env::var("ROADCHAOS_SLURM").as_deref() != Ok("1") {
        eprintln!(
            "SKIPPED: the Slurm job-array test needs a running cluster and ROADCHAOS_SLURM=1 (scripts/slurm-local.sh start, as .ci/run does)"
        );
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
