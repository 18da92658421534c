//! Every numeric option of every simulation command driven with hostile values (NaN, ±inf, 0,
//! subnormals, ±1e308, huge integers, axes built of them) through the binary: no panic, no
//! abort, an exit code of docs/reliability.md, and a refusal within a few seconds (a value
//! that is accepted may run longer: it is stopped there, and counted).

use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use proptest::prelude::*;

/// A small, fast run of each command and its options that take numbers (or axes of numbers).
const COMMANDS: &[(&[&str], &[&str])] = &[
    (
        &["simulate", "--duration", "20", "--out", "{dir}/s.csv"],
        &[
            "--omega",
            "--a",
            "--beta",
            "--rtol",
            "--atol",
            "--step",
            "--dt",
            "--transient",
            "--duration",
        ],
    ),
    (
        &[
            "sweep",
            "--omega",
            "1:2:2",
            "--a",
            "0.01:0.1:2",
            "--time",
            "50",
            "--out",
            "{dir}/s",
        ],
        &[
            "--omega",
            "--a",
            "--time",
            "--settle-tolerance",
            "--max-memory",
            "--jobs",
        ],
    ),
    (
        &[
            "basin",
            "--y0",
            "-0.1:0.1:3",
            "--v0",
            "-0.1:0.1:3",
            "--time",
            "5",
            "--out",
            "{dir}/b.csv",
        ],
        &[
            "--omega",
            "--a",
            "--y0",
            "--v0",
            "--time",
            "--step",
            "--max-memory",
        ],
    ),
    (
        &["ride", "--class", "B", "--length", "50", "--out", "{dir}/r"],
        &[
            "--reference-psd",
            "--speed",
            "--waviness",
            "--band",
            "--length",
            "--seed",
            "--body-frequency",
            "--length-unit",
            "--sampling-rate",
            "--rtol",
            "--atol",
            "--max-memory",
        ],
    ),
    (
        &[
            "escape-map",
            "--classes",
            "A",
            "--speed",
            "20:20:1",
            "--seeds",
            "1",
            "--length",
            "50",
            "--out",
            "{dir}/m",
        ],
        &[
            "--reference-psd",
            "--speed",
            "--seeds",
            "--waviness",
            "--band",
            "--length",
            "--seed",
            "--body-frequency",
            "--length-unit",
            "--sampling-rate",
            "--rtol",
            "--atol",
        ],
    ),
    (
        &[
            "bifurcation",
            "--values",
            "0.01:0.02:2",
            "--transient-periods",
            "2",
            "--strobe-points",
            "2",
            "--out",
            "{dir}/d.csv",
        ],
        &[
            "--omega",
            "--a",
            "--values",
            "--transient-periods",
            "--strobe-points",
            "--steps-per-period",
            "--max-memory",
        ],
    ),
    (
        &[
            "continue",
            "--from",
            "0.005",
            "--to",
            "0.02",
            "--max-points",
            "5",
            "--out",
            "{dir}/c.csv",
        ],
        &[
            "--omega",
            "--from",
            "--to",
            "--segments",
            "--ds",
            "--ds-max",
            "--max-points",
        ],
    ),
];

/// How long a run may take before it is taken as accepted and stopped.
const ACCEPTED_AFTER: Duration = Duration::from_secs(4);

fn number() -> impl Strategy<Value = String> {
    prop_oneof![
        any::<f64>().prop_map(|v| v.to_string()),
        any::<f64>().prop_map(|v| format!("{v:e}")),
        any::<i64>().prop_map(|v| v.to_string()),
        any::<u64>().prop_map(|v| v.to_string()),
        prop::sample::select(vec![
            "nan",
            "inf",
            "-inf",
            "0",
            "-0",
            "5e-324",
            "1e308",
            "-1e308",
            "1e-300",
            "1e300",
            "18446744073709551615",
            "4294967296",
            "2147483648",
            "",
            "1:2",
            "0,5",
        ])
        .prop_map(String::from),
    ]
}

fn value() -> impl Strategy<Value = String> {
    prop_oneof![
        3 => number(),
        1 => (number(), number(), number()).prop_map(|(a, b, c)| format!("{a}:{b}:{c}")),
    ]
}

/// Runs `args` (with `{dir}` filled) and returns its exit code, or `None` if it was still
/// running after [`ACCEPTED_AFTER`] and was stopped; panics on a signal of its own.
fn run(args: &[String]) -> Option<i32> {
    let mut child = Command::new(env!("CARGO_BIN_EXE_roadchaos"))
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            let mut err = String::new();
            std::io::Read::read_to_string(child.stderr.as_mut().unwrap(), &mut err).unwrap();
            let code = status.code();
            assert!(
                matches!(code, Some(0..=5)),
                "{args:?}: ended by {status} (a panic, an abort or a signal): {err}"
            );
            assert!(!err.contains("panicked"), "{args:?}: {err}");
            return code;
        }
        if start.elapsed() > ACCEPTED_AFTER {
            child.kill().unwrap();
            child.wait().unwrap();
            return None;
        }
        std::thread::sleep(Duration::from_millis(5));
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(240))]

    #[test]
    fn hostile_option_values_are_run_or_refused_never_crash(
        command in 0..COMMANDS.len(),
        pick in any::<prop::sample::Index>(),
        v in value(),
    ) {
        let dir = tempfile::tempdir().unwrap();
        let (base, options) = COMMANDS[command];
        let flag = options[pick.index(options.len())];
        let fill = |a: &str| a.replace("{dir}", dir.path().to_str().unwrap());
        let mut args: Vec<String> = base.iter().map(|a| fill(a)).collect();
        match args.iter().position(|a| a == flag) {
            Some(at) => args[at + 1] = v.clone(),
            None => args.extend([flag.to_string(), v.clone()]),
        }
        let code = run(&args);
        // a refusal leaves nothing behind
        if matches!(code, Some(1..=5)) {
            let left: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
            prop_assert!(left.is_empty(), "{args:?}: exit {code:?} left {left:?}");
        }
    }
}
