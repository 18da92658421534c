//! The bad-input corpus: every way found to misuse `roadchaos`, each asserting its exit code
//! (docs/reliability.md), a message that names what is wrong, and that no output file — not
//! even a hidden temporary one or an empty folder — is left behind.

use std::path::{Path, PathBuf};
use std::process::Command;

/// One case: the arguments (`{in}` is the input file, `{dir}` the case's folder), the input
/// file's bytes, the exit code and a part of the message.
pub struct Case {
    args: &'static [&'static str],
    input: &'static [u8],
    code: i32,
    message: &'static str,
}

pub const fn case(
    args: &'static [&'static str],
    input: &'static [u8],
    code: i32,
    message: &'static str,
) -> Case {
    Case {
        args,
        input,
        code,
        message,
    }
}

const SERIES: &[u8] = b"t,y\n0,0.1\n1,0.5\n2,0.3\n3,0.9\n4,0.2\n";
const RQA: &str = "rqa";

/// Every case of the corpus. Exit codes: 2 a wrong argument, 3 a bad input file, 4 an output
/// that cannot be written.
const CASES: &[Case] = &[
    // ---- tables that must not be misread ----
    case(
        &[RQA, "{in}", "--eps", "0.1"],
        b"0,5\n1,25\n0,75\n",
        3,
        "--decimal-comma",
    ),
    case(
        &[RQA, "{in}", "--eps", "0.1"],
        b"y\n0,5\n1,25\n",
        3,
        "--decimal-comma",
    ),
    case(
        &[RQA, "{in}", "--eps", "0.1"],
        b"t;y\n0;0,5\n1;1,5\n",
        3,
        "a decimal comma? give --decimal-comma",
    ),
    case(
        &[RQA, "{in}", "--eps", "0.1"],
        b"t,y\n0,1\n1,NA\n",
        3,
        "line 3, column 2: \"NA\" is a missing value",
    ),
    case(
        &[RQA, "{in}", "--eps", "0.1"],
        b"t,y\n0,1\n1,\n",
        3,
        "line 3, column 2: \"\" is a missing value",
    ),
    case(
        &[RQA, "{in}", "--eps", "0.1"],
        b"y\n1\nnan\n",
        3,
        "line 3, column 1: \"nan\" is a missing value",
    ),
    case(
        &[RQA, "{in}", "--eps", "0.1"],
        b"y\n1\nN/A\n",
        3,
        "missing value",
    ),
    case(
        &[RQA, "{in}", "--eps", "0.1"],
        b"y\n1\ninf\n",
        3,
        "\"inf\" is not a finite number",
    ),
    case(
        &[RQA, "{in}", "--eps", "0.1"],
        b"y\n1\n1e999\n",
        3,
        "\"1e999\" is not a finite number",
    ),
    case(
        &[RQA, "{in}", "--eps", "0.1"],
        b"t,1.5\n2,3\n",
        3,
        "a header row must have no number in it",
    ),
    case(
        &[RQA, "{in}", "--eps", "0.1"],
        b"t,y\n0,1\n1\n",
        3,
        "line 3: 1 fields, the header has 2",
    ),
    case(
        &[RQA, "{in}", "--eps", "0.1"],
        b"1,2\n3,4,5\n",
        3,
        "line 2: 3 fields, the first row has 2",
    ),
    case(
        &[RQA, "{in}", "--eps", "0.1"],
        b"y\n1\n\xff\xfe\n",
        3,
        "line 3, byte 1: not UTF-8",
    ),
    case(
        &[RQA, "{in}", "--eps", "0.1"],
        b"\xff\xfey\x00\n\x001\x00",
        3,
        "UTF-16",
    ),
    case(&[RQA, "{in}", "--eps", "0.1"], b"", 3, "no data rows"),
    case(&[RQA, "{in}", "--eps", "0.1"], b"t,y\n", 3, "no data rows"),
    case(
        &[RQA, "{in}", "--eps", "0.1"],
        b"# only\n# comments\n\n",
        3,
        "no data rows",
    ),
    case(
        &[RQA, "{in}", "--eps", "0.1"],
        b"y\n\"1\n2\n",
        3,
        "line 2: a quoted field does not close",
    ),
    case(
        &[RQA, "{in}", "--eps", "0.1"],
        b"t,y\n0,1\n1,abc\n",
        3,
        "line 3, column 2: \"abc\" is not a number",
    ),
    case(
        &[RQA, "{in}", "--eps", "0.1", "--skip", "10"],
        SERIES,
        2,
        "--skip 10: ",
    ),
    case(
        &[RQA, "{in}", "--eps", "0.1", "--skip", "2"],
        b"y\n1\n2\n3\nx\n",
        3,
        "line 5, column 1",
    ),
    case(
        &[RQA, "{in}", "--eps", "0.1", "--skip", "1"],
        b"# c\ny\r1\r2\r\rNA\r",
        3,
        "line 6, column 1",
    ),
    case(
        &[
            RQA,
            "{in}",
            "--eps",
            "0.1",
            "--skip",
            "18446744073709551615",
            "--limit",
            "18446744073709551615",
        ],
        SERIES,
        2,
        "has no data rows after the first 18446744073709551615",
    ),
    case(
        &[RQA, "{in}", "--eps", "0.1", "--limit", "0"],
        SERIES,
        2,
        "--limit 0: at least one data row is needed",
    ),
    case(
        &[
            RQA,
            "{in}",
            "--eps",
            "0.1",
            "--decimal-comma",
            "--delimiter",
            "comma",
        ],
        SERIES,
        2,
        "the comma cannot be both",
    ),
    case(
        &[RQA, "{in}", "--eps", "0.1", "--delimiter", "pipe"],
        SERIES,
        2,
        "not a delimiter",
    ),
    case(
        &[RQA, "{dir}/absent.csv", "--eps", "0.1"],
        SERIES,
        3,
        "absent.csv",
    ),
    case(&[RQA, "{dir}", "--eps", "0.1"], SERIES, 3, "directory"),
    // ---- arguments of the analysis ----
    case(
        &[
            RQA,
            "{in}",
            "--eps",
            "0.1",
            "--skip",
            "99999999999999999999999",
        ],
        SERIES,
        2,
        "--skip",
    ),
    case(
        &[RQA, "{in}", "--eps", "0.1", "--columns", "0"],
        SERIES,
        2,
        "column 0 does not exist",
    ),
    case(
        &[RQA, "{in}", "--eps", "0.1", "--columns", "2,5"],
        SERIES,
        2,
        "in.csv has 2 columns; columns count from 1",
    ),
    case(
        &[
            RQA,
            "{in}",
            "--eps",
            "0.1",
            "--column",
            "2",
            "--dim",
            "18446744073709551615",
            "--delay",
            "3",
        ],
        SERIES,
        2,
        "(m - 1) tau overflows",
    ),
    case(
        &[
            RQA, "{in}", "--eps", "0.1", "--column", "2", "--dim", "3", "--delay", "1000",
        ],
        SERIES,
        3,
        "too short for embedding dimension 3 and delay 1000",
    ),
    case(
        &[RQA, "{in}", "--eps", "0.1", "--column", "2", "--dim", "0"],
        SERIES,
        2,
        "--dim 0 --delay 1: both must be >= 1",
    ),
    case(
        &[RQA, "{in}", "--eps", "0"],
        SERIES,
        2,
        "--eps 0: must be finite and > 0",
    ),
    case(
        &[RQA, "{in}", "--eps", "-1"],
        SERIES,
        2,
        "--eps -1: must be finite and > 0",
    ),
    case(
        &[RQA, "{in}", "--eps", "nan"],
        SERIES,
        2,
        "--eps NaN: must be finite",
    ),
    case(
        &[RQA, "{in}", "--eps", "inf"],
        SERIES,
        2,
        "--eps inf: must be finite",
    ),
    case(
        &[RQA, "{in}", "--rr", "0"],
        SERIES,
        2,
        "--rr 0: must be in (0, 1]",
    ),
    case(
        &[RQA, "{in}", "--rr", "1.5"],
        SERIES,
        2,
        "--rr 1.5: must be in (0, 1]",
    ),
    case(
        &[RQA, "{in}", "--eps-std", "0.1"],
        b"y\n2\n2\n2\n2\n",
        3,
        "the standard deviation of the data is 0",
    ),
    case(
        &[RQA, "{in}", "--eps-diameter", "0.1"],
        b"y\n-1.7e308\n1.7e308\n0\n",
        3,
        "overflows a double",
    ),
    case(
        &[RQA, "{in}", "--eps", "0.1", "--theiler", "10"],
        SERIES,
        2,
        "leaves no cell of the 5 x 5 matrix",
    ),
    case(
        &[RQA, "{in}", "--eps", "0.1", "--theiler-vertical", "5"],
        SERIES,
        2,
        "vertical lines is 5",
    ),
    case(
        &[RQA, "{in}", "--eps", "0.1", "--lmin", "0"],
        SERIES,
        2,
        "--lmin 0",
    ),
    case(
        &[
            RQA,
            "{in}",
            "--eps",
            "0.1",
            "--plot-size",
            "0",
            "--plot",
            "{dir}/rp.png",
        ],
        SERIES,
        2,
        "--plot-size 0",
    ),
    case(&[RQA, "{in}"], SERIES, 2, "give a threshold"),
    case(
        &[
            RQA,
            "{in}",
            "--eps",
            "0.1",
            "--engine",
            "dense",
            "--max-memory",
            "0",
        ],
        SERIES,
        2,
        "over the limit of 0 MB",
    ),
    // ---- recurrence networks ----
    case(
        &[RQA, "{in}", "--eps", "0.1", "--network-paths"],
        SERIES,
        2,
        "--network",
    ),
    case(
        &[
            RQA,
            "{in}",
            "--eps",
            "0.1",
            "--network",
            "--window",
            "3",
            "--step",
            "1",
        ],
        SERIES,
        2,
        "--window",
    ),
    case(
        &[
            RQA,
            "{in}",
            "--eps",
            "0.1",
            "--network",
            "--network-nodes",
            "{dir}/nodes.csv",
            "--network-nodes",
            "{dir}/again.csv",
        ],
        SERIES,
        2,
        "--network-nodes",
    ),
    case(
        &[
            RQA,
            "{in}",
            "--eps",
            "0.1",
            "--network",
            "--network-nodes",
            "{in}/nodes.csv",
        ],
        SERIES,
        4,
        "--network-nodes",
    ),
    case(
        &[RQA, "{in}", "--eps", "0.1", "--jobs", "0"],
        SERIES,
        2,
        "--jobs 0: must be between 1 and",
    ),
    case(
        &[RQA, "{in}", "--eps", "0.1", "--jobs", "100000"],
        SERIES,
        2,
        "--jobs 100000: must be between 1 and",
    ),
    // ---- outputs, checked before the work ----
    case(
        &[RQA, "{in}", "--eps", "0.1", "--output", "{in}"],
        SERIES,
        4,
        "is an input of this run",
    ),
    case(
        &[
            RQA,
            "{in}",
            "--eps",
            "0.1",
            "--output",
            "{dir}/a.json",
            "--histograms",
            "{dir}/./a.json",
        ],
        SERIES,
        4,
        "is the same file as --output",
    ),
    case(
        &[
            RQA,
            "{in}",
            "--eps",
            "0.1",
            "--output",
            "-",
            "--histograms",
            "-",
        ],
        SERIES,
        4,
        "is the same file as --output -",
    ),
    case(
        &[
            RQA,
            "{in}",
            "--eps",
            "0.1",
            "--output",
            "/proc/roadchaos/a.json",
        ],
        SERIES,
        4,
        "cannot write into",
    ),
    case(
        &[RQA, "{in}", "--eps", "0.1", "--output", "{dir}"],
        SERIES,
        4,
        "is a folder",
    ),
    case(
        &[RQA, "{in}", "--eps", "0.1", "--output", ""],
        SERIES,
        2,
        "a value is required for '--output",
    ),
    case(
        &[
            RQA,
            "{in}",
            "--eps",
            "0.1",
            "--output",
            "{dir}/o.json",
            "--plot",
            "/proc/x.png",
        ],
        SERIES,
        4,
        "--plot /proc/x.png",
    ),
    case(
        &[RQA, "{in}", "--eps", "0.1", "--output", "{in}/x.json"],
        SERIES,
        4,
        "not a folder",
    ),
    // ---- sweep ----
    case(
        &["sweep", "--omega", "-1:2:3", "--out", "{dir}/s"],
        b"",
        2,
        "--omega -1:2:3: frequencies must be > 0",
    ),
    case(
        &["sweep", "--omega", "0:2:3", "--out", "{dir}/s"],
        b"",
        2,
        "frequencies must be > 0",
    ),
    case(
        &["sweep", "--a", "0:0.5:3", "--out", "{dir}/s"],
        b"",
        2,
        "--a 0:0.5:3",
    ),
    case(
        &["sweep", "--a", "-0.1:0.5:3", "--out", "{dir}/s"],
        b"",
        2,
        "--a -0.1:0.5:3",
    ),
    case(
        &["sweep", "--time", "inf", "--out", "{dir}/s"],
        b"",
        2,
        "--time inf: must be finite and > 0",
    ),
    case(
        &["sweep", "--time", "0", "--out", "{dir}/s"],
        b"",
        2,
        "--time 0",
    ),
    case(
        &[
            "sweep", "--omega", "1:2:4", "--tile", "4/4", "--out", "{dir}/s",
        ],
        b"",
        2,
        "expected i/n with 0 <= i < n",
    ),
    case(
        &[
            "sweep", "--omega", "1:2:4", "--tile", "0/5", "--out", "{dir}/s",
        ],
        b"",
        2,
        "would leave tiles empty",
    ),
    case(
        &["sweep", "--tile", "x/y", "--out", "{dir}/s"],
        b"",
        2,
        "--tile \"x/y\"",
    ),
    case(
        &["sweep", "--omega", "1:2:0", "--out", "{dir}/s"],
        b"",
        2,
        "--omega 1:2:0",
    ),
    case(
        &["sweep", "--omega", "1:2", "--out", "{dir}/s"],
        b"",
        2,
        "--omega 1:2",
    ),
    case(
        &["sweep", "--settle-tolerance", "0", "--out", "{dir}/s"],
        b"",
        2,
        "--settle-tolerance 0",
    ),
    case(
        &[
            "sweep",
            "--max-memory",
            "0",
            "--omega",
            "1:2:2000",
            "--a",
            "0.01:0.1:2000",
            "--out",
            "{dir}/s",
        ],
        b"",
        2,
        "over the limit of 0 MB",
    ),
    case(
        &[
            "sweep",
            "--model",
            "helmholtz",
            "--beta",
            "-1",
            "--out",
            "{dir}/s",
        ],
        b"",
        2,
        "--beta -1",
    ),
    case(
        &[
            "sweep",
            "--omega",
            "1:2:2",
            "--a",
            "0.01:0.1:2",
            "--out",
            "/proc/roadchaos-sweep",
        ],
        b"",
        4,
        "cannot write into",
    ),
    case(
        &[
            "sweep",
            "--omega",
            "1:2:2",
            "--a",
            "0.01:0.1:2",
            "--out",
            "{in}",
        ],
        b"x",
        4,
        "not a folder",
    ),
    // ---- basin ----
    case(
        &[
            "basin",
            "--step",
            "2",
            "--time",
            "10",
            "--out",
            "{dir}/b.csv",
        ],
        b"",
        2,
        "beyond the RK4 stability limit 0.9",
    ),
    case(
        &[
            "basin",
            "--step",
            "20",
            "--time",
            "10",
            "--out",
            "{dir}/b.csv",
        ],
        b"",
        2,
        "--step 20 is longer than --time 10",
    ),
    case(
        &["basin", "--y0", "1:2:0", "--out", "{dir}/b.csv"],
        b"",
        2,
        "--y0 1:2:0",
    ),
    case(
        &["basin", "--omega", "0", "--out", "{dir}/b.csv"],
        b"",
        2,
        "--omega 0: must be finite and > 0",
    ),
    case(
        &["basin", "--a", "nan", "--out", "{dir}/b.csv"],
        b"",
        2,
        "--a NaN: must be finite",
    ),
    case(
        &[
            "basin",
            "--y0",
            "5:6:3",
            "--v0",
            "5:6:3",
            "--time",
            "1",
            "--out",
            "{dir}/b.csv",
        ],
        b"",
        2,
        "no point of the 9-point grid",
    ),
    case(
        &["basin", "--out", "/proc/b.csv"],
        b"",
        4,
        "cannot write into",
    ),
    case(
        &[
            "basin",
            "--max-memory",
            "0",
            "--y0",
            "-1:1:5000",
            "--v0",
            "-1:1:5000",
            "--out",
            "{dir}/b.csv",
        ],
        b"",
        2,
        "over the limit of 0 MB",
    ),
    // ---- simulate ----
    case(
        &["simulate", "--duration", "inf", "--out", "{dir}/s.csv"],
        b"",
        2,
        "--duration inf: must be finite and > 0",
    ),
    case(
        &["simulate", "--dt", "0", "--out", "{dir}/s.csv"],
        b"",
        2,
        "--dt 0",
    ),
    case(
        &["simulate", "--initial", "0,0", "--out", "{dir}/s.csv"],
        b"",
        2,
        "the model has 4",
    ),
    case(
        &["simulate", "--initial", "nan,0,0,0", "--out", "{dir}/s.csv"],
        b"",
        2,
        "is not a finite number",
    ),
    case(
        &[
            "simulate",
            "--duration",
            "1e9",
            "--dt",
            "1e-3",
            "--out",
            "{dir}/s.csv",
        ],
        b"",
        2,
        "samples, more than",
    ),
    case(
        &["simulate", "--transient", "-1", "--out", "{dir}/s.csv"],
        b"",
        2,
        "--transient -1",
    ),
    case(
        &["simulate", "--out", ""],
        b"",
        2,
        "a value is required for '--out",
    ),
    case(&["simulate", "--out", "{dir}"], b"", 4, "is a folder"),
    // ---- continue and bifurcation ----
    case(
        &[
            "continue",
            "--from",
            "0.1",
            "--to",
            "0.1",
            "--out",
            "{dir}/b.csv",
        ],
        b"",
        2,
        "--from 0.1 --to 0.1: the range is empty",
    ),
    case(
        &[
            "continue",
            "--from",
            "0.1",
            "--to",
            "inf",
            "--out",
            "{dir}/b.csv",
        ],
        b"",
        2,
        "--to inf: an amplitude must be finite",
    ),
    case(
        &[
            "continue",
            "--parameter",
            "omega",
            "--from",
            "-1",
            "--to",
            "2",
            "--out",
            "{dir}/b.csv",
        ],
        b"",
        2,
        "--from -1: a frequency must be finite and > 0",
    ),
    case(
        &[
            "continue",
            "--omega",
            "0",
            "--from",
            "0",
            "--to",
            "0.1",
            "--out",
            "{dir}/b.csv",
        ],
        b"",
        2,
        "--omega 0: must be finite and > 0",
    ),
    case(
        &[
            "continue",
            "--segments",
            "0",
            "--from",
            "0",
            "--to",
            "0.1",
            "--out",
            "{dir}/b.csv",
        ],
        b"",
        2,
        "--segments 0",
    ),
    case(
        &[
            "continue",
            "--ds",
            "0.1",
            "--ds-max",
            "0.01",
            "--from",
            "0",
            "--to",
            "0.1",
            "--out",
            "{dir}/b.csv",
        ],
        b"",
        2,
        "--ds 0.1 is larger than --ds-max 0.01",
    ),
    case(
        &[
            "continue",
            "--max-points",
            "1",
            "--from",
            "0",
            "--to",
            "0.1",
            "--out",
            "{dir}/b.csv",
        ],
        b"",
        2,
        "--max-points 1",
    ),
    case(
        &[
            "continue",
            "--from",
            "0",
            "--to",
            "0.1",
            "--out",
            "/proc/b.csv",
        ],
        b"",
        4,
        "cannot write into",
    ),
    case(
        &["bifurcation", "--values", "0.1:0.2", "--out", "{dir}/d.csv"],
        b"",
        2,
        "--values 0.1:0.2",
    ),
    case(
        &[
            "bifurcation",
            "--parameter",
            "omega",
            "--values",
            "0:2:3",
            "--out",
            "{dir}/d.csv",
        ],
        b"",
        2,
        "a frequency must be finite and > 0",
    ),
    case(
        &[
            "bifurcation",
            "--values",
            "0.1:0.2:3",
            "--strobe-points",
            "0",
            "--out",
            "{dir}/d.csv",
        ],
        b"",
        2,
        "--strobe-points 0",
    ),
    case(
        &[
            "bifurcation",
            "--values",
            "0.1:0.2:3",
            "--transient-periods",
            "18446744073709551615",
            "--out",
            "{dir}/d.csv",
        ],
        b"",
        2,
        "RK4 steps per value, more than 1e10",
    ),
    case(
        &["bifurcation", "--values", "0.1:0.2:3", "--out", "{dir}"],
        b"",
        4,
        "is a folder",
    ),
    // ---- sweep-merge ----
    case(
        &["sweep-merge", "{dir}", "0"],
        b"",
        2,
        "the number of tiles must lie in [1, 100000], got 0",
    ),
    case(
        &["sweep-merge", "{dir}/none", "2"],
        b"",
        3,
        "tile 0 of 2 missing",
    ),
    case(
        &["sweep-merge", "{dir}", "2"],
        b"",
        3,
        "tile 0 of 2 missing",
    ),
];

fn files_under(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            out.push(p.clone());
            out.extend(files_under(&p));
        } else {
            out.push(p);
        }
    }
    out.sort();
    out
}

#[test]
fn every_bad_input_is_refused_with_its_code_and_leaves_nothing() {
    assert!(CASES.len() >= 60, "{} cases", CASES.len());
    run_cases(CASES);
}

/// One case as a command line, split at spaces (`{in}` is the input file, `{dir}` the case's
/// folder), with its exit code and a part of its message.
pub struct Line {
    command: &'static str,
    code: i32,
    message: &'static str,
}

pub const fn line(command: &'static str, code: i32, message: &'static str) -> Line {
    Line {
        command,
        code,
        message,
    }
}

/// Runs every case in a fresh folder: its exit code, a message holding its text, and no file
/// left behind (not even a hidden temporary one or an empty folder).
pub fn run_cases(cases: &[Case]) {
    let failures: Vec<String> = cases
        .iter()
        .enumerate()
        .filter_map(|(k, c)| check(k, c.args, c.input, c.code, c.message))
        .collect();
    report(failures, cases.len());
}

/// [`run_cases`] for cases written as command lines, each with `input` as its input file.
pub fn run_lines(lines: &[Line], input: &[u8]) {
    let failures: Vec<String> = lines
        .iter()
        .enumerate()
        .filter_map(|(k, l)| {
            let args: Vec<&str> = l.command.split(' ').collect();
            check(k, &args, input, l.code, l.message)
        })
        .collect();
    report(failures, lines.len());
}

/// Runs one case in a fresh folder: what is wrong with its outcome, if anything.
fn check(k: usize, args: &[&str], input: &[u8], code: i32, message: &str) -> Option<String> {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("in.csv");
    std::fs::write(&path, input).unwrap();
    let before = files_under(dir.path());
    let fill = |a: &str| {
        a.replace("{in}", path.to_str().unwrap())
            .replace("{dir}", dir.path().to_str().unwrap())
    };
    let filled: Vec<String> = args.iter().map(|a| fill(a)).collect();
    let o = Command::new(env!("CARGO_BIN_EXE_roadchaos"))
        .args(&filled)
        .current_dir(dir.path())
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    let after = files_under(dir.path());
    if o.status.code() == Some(code) && err.contains(message) && after == before {
        return None;
    }
    Some(format!(
        "case {k} {args:?}: exit {:?} (want {code}), stderr {err:?} (want {message:?}), new files {:?}",
        o.status.code(),
        after
            .iter()
            .filter(|p| !before.contains(p))
            .collect::<Vec<_>>()
    ))
}

fn report(failures: Vec<String>, cases: usize) {
    assert!(
        failures.is_empty(),
        "{} of {cases} cases:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// A sweep into a folder that holds a tile of other settings stops with exit 5 and names the
/// difference, and two sweeps of one tile at once: the second is refused while the first holds
/// the lock (simulated by holding it here).
#[test]
fn conflicts_exit_5() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s");
    let sweep = |time: &str| {
        Command::new(env!("CARGO_BIN_EXE_roadchaos"))
            .args([
                "sweep",
                "--omega",
                "1:2:2",
                "--a",
                "0.01:0.1:2",
                "--time",
                time,
            ])
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap()
    };
    assert!(sweep("100").status.success());
    let tile = std::fs::read(out.join("tile-0000-of-0001.csv")).unwrap();
    let o = sweep("120");
    assert_eq!(o.status.code(), Some(5));
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("time: 100.0 there, 120.0 here"),
        "{o:?}"
    );
    assert_eq!(
        std::fs::read(out.join("tile-0000-of-0001.csv")).unwrap(),
        tile
    );
    let lock = std::fs::File::create(out.join(".tile-0000-of-0001.lock")).unwrap();
    lock.lock().unwrap();
    let o = sweep("100");
    assert_eq!(o.status.code(), Some(5));
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("being computed by another process"),
        "{o:?}"
    );
}
