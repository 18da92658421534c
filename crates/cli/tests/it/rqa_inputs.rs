//! `roadchaos rqa` reads NumPy `.npy` arrays and gzip-compressed input, recognised by their
//! bytes (a file name or standard input): the measures equal those of the same numbers in a
//! CSV table, byte for byte, and bad arrays are refused naming the element.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "roadchaos-rqa-inputs-{}-{name}",
        std::process::id()
    ));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn rqa(input: &Path, extra: &[&str], stdin: Option<&[u8]>) -> Output {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_roadchaos"));
    cmd.arg("rqa")
        .arg(input)
        .args(["--eps", "0.2", "--format", "csv"])
        .args(extra)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    let Some(bytes) = stdin else {
        return cmd.output().unwrap();
    };
    let mut child = cmd.stdin(Stdio::piped()).spawn().unwrap();
    child.stdin.take().unwrap().write_all(bytes).unwrap();
    child.wait_with_output().unwrap()
}

fn stdout(out: &Output) -> String {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout.clone()).unwrap()
}

/// NumPy's `.npy` format version 1.0, written from the specification.
fn npy(descr: &str, fortran: bool, shape: &str, data: &[u8]) -> Vec<u8> {
    let header = format!("{{'descr': '{descr}', 'fortran_order': {fortran}, 'shape': {shape}, }}");
    let header = header.replace("true", "True").replace("false", "False");
    let pad = (64 - (10 + header.len() + 1) % 64) % 64;
    let mut out = b"\x93NUMPY\x01\x00".to_vec();
    out.extend(u16::try_from(header.len() + pad + 1).unwrap().to_le_bytes());
    out.extend(header.bytes());
    out.extend(std::iter::repeat_n(b' ', pad));
    out.push(b'\n');
    out.extend(data);
    out
}

fn gzip(bytes: &[u8]) -> Vec<u8> {
    let mut e = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::best());
    e.write_all(bytes).unwrap();
    e.finish().unwrap()
}

fn le(values: impl IntoIterator<Item = f64>) -> Vec<u8> {
    values.into_iter().flat_map(f64::to_le_bytes).collect()
}

#[test]
fn arrays_and_gzip_give_the_measures_of_the_csv() {
    let dir = tmp("same");
    let n = 400;
    let a: Vec<f64> = (0..n).map(|i| (0.07 * i as f64).sin()).collect();
    let b: Vec<f64> = (0..n)
        .map(|i| 0.5 * (0.07 * i as f64 + 0.4).cos())
        .collect();
    // Rust's shortest round-trip formatting: the CSV holds the same doubles as the arrays.
    let mut csv = String::from("a,b\n");
    for i in 0..n {
        csv.push_str(&format!("{},{}\n", a[i], b[i]));
    }
    let write = |name: &str, bytes: &[u8]| {
        let p = dir.join(name);
        std::fs::write(&p, bytes).unwrap();
        p
    };
    let csv_path = write("x.csv", csv.as_bytes());
    let reference = stdout(&rqa(&csv_path, &[], None));
    assert!(reference.lines().count() == 2, "{reference}");
    let c_order = npy(
        "<f8",
        false,
        &format!("({n}, 2)"),
        &le((0..n).flat_map(|i| [a[i], b[i]])),
    );
    let f_order = npy(
        "<f8",
        true,
        &format!("({n}, 2)"),
        &le(a.iter().chain(&b).copied()),
    );
    for (name, bytes) in [
        ("c.npy", c_order.clone()),
        ("f.npy", f_order),
        ("x.csv.gz", gzip(csv.as_bytes())),
        ("c.npy.gz", gzip(&c_order)),
        ("no-extension", c_order.clone()),
    ] {
        let p = write(name, &bytes);
        assert_eq!(stdout(&rqa(&p, &[], None)), reference, "{name}");
    }
    assert_eq!(
        stdout(&rqa(Path::new("-"), &[], Some(&gzip(&c_order)))),
        reference,
        "gzip-compressed .npy on standard input"
    );
    // One column of a 1-D array embedded in time-delay coordinates, as from the CSV.
    let one = write(
        "a.npy",
        &npy("<f8", false, &format!("({n},)"), &le(a.iter().copied())),
    );
    let embed = ["--column", "1", "--dim", "3", "--delay", "4"];
    assert_eq!(
        stdout(&rqa(&one, &embed, None)),
        stdout(&rqa(&csv_path, &embed, None))
    );
    // --skip and --limit count the array's rows as the table's.
    let window = ["--skip", "50", "--limit", "200"];
    assert_eq!(
        stdout(&rqa(&write("c2.npy", &c_order), &window, None)),
        stdout(&rqa(&csv_path, &window, None))
    );
}

#[test]
fn bad_arrays_are_refused_naming_the_element() {
    let dir = tmp("bad");
    let refused = |name: &str, bytes: &[u8], extra: &[&str], expected: &str| {
        let p = dir.join(name);
        std::fs::write(&p, bytes).unwrap();
        let out = rqa(&p, extra, None);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(3), "{name}: {err}");
        assert!(
            err.contains(expected) && err.contains(name),
            "{name}: {err}"
        );
        assert!(out.stdout.is_empty());
    };
    let mut values: Vec<f64> = (0..20).map(f64::from).collect();
    values[13] = f64::NAN;
    refused(
        "nan.npy",
        &npy("<f8", false, "(10, 2)", &le(values)),
        &[],
        "array element [6, 1] = NaN is not a finite number",
    );
    refused(
        "cube.npy",
        &npy("<f8", false, "(2, 2, 2)", &le((0..8).map(f64::from))),
        &[],
        "shape [2, 2, 2]",
    );
    refused(
        "text.npy",
        &npy("<U3", false, "(2,)", &[0; 24]),
        &[],
        "dtype '<U3'",
    );
    refused(
        "tab.npy",
        &npy("<f8", false, "(4,)", &le((0..4).map(f64::from))),
        &["--delimiter", "tab"],
        "the input is a NumPy array, not a text table",
    );
    let whole = gzip(b"x\n1\n2\n3\n");
    refused(
        "cut.csv.gz",
        &whole[..whole.len() - 5],
        &[],
        "gzip data is damaged or truncated",
    );
}

/// The x-coordinate of the Hénon map after 100 iterations from (0.1, 0.1).
fn henon_x(n: usize) -> Vec<f64> {
    let (mut x, mut y) = (0.1f64, 0.1f64);
    (0..n + 100)
        .map(|_| {
            let next = 1.0 - 1.4 * x * x + y;
            y = 0.3 * x;
            x = next;
            x
        })
        .skip(100)
        .collect()
}

#[test]
fn dim_and_delay_auto_are_the_librarys_choice_and_recorded() {
    let dir = tmp("auto");
    let x = henon_x(1500);
    let path = dir.join("henon.csv");
    let text: String = x.iter().map(|v| format!("{v}\n")).collect();
    std::fs::write(&path, text).unwrap();
    let json = |extra: &[&str]| -> serde_json::Value {
        let out = Command::new(env!("CARGO_BIN_EXE_roadchaos"))
            .arg("rqa")
            .arg(&path)
            .args(["--eps", "0.2", "--column", "1"])
            .args(extra)
            .output()
            .unwrap();
        serde_json::from_str(&stdout(&out)).unwrap()
    };
    // the delay the library chooses (a map: its mutual information has no minimum above the
    // noise floor, the autocorrelation gives 1), the dimension as given: 1
    let auto_delay = json(&["--delay", "auto"]);
    let e = &auto_delay["embedding"];
    let delay = roadchaos_rqa::choose_delay(&x, 150, 16).unwrap();
    assert_eq!(e["delay"], delay.delay);
    assert_eq!(e["dim"], 1);
    assert!(e.get("dim_rule").is_none());
    let mutual: Vec<f64> = serde_json::from_value(e["mutual_information"].clone()).unwrap();
    assert_eq!(mutual, delay.mutual_information);
    assert!(e["delay_rule"].as_str().unwrap().contains("150"), "{e}");
    // the dimension by false neighbours at delay 1: the Hénon map needs two coordinates
    let auto_dim = json(&["--delay", "1", "--dim", "auto"]);
    let e = &auto_dim["embedding"];
    let dim = roadchaos_rqa::choose_dimension(
        &x,
        1,
        10,
        0.01,
        4000,
        &roadchaos_rqa::FalseNeighbourSettings::default(),
    )
    .unwrap();
    assert_eq!((e["dim"].clone(), dim.dim), (serde_json::json!(2), 2));
    let fractions: Vec<f64> = serde_json::from_value(e["false_neighbours"].clone()).unwrap();
    assert_eq!(fractions, dim.false_neighbours);
    // the measures are those of the same embedding given by hand, which records no rule
    let given = json(&["--dim", "2", "--delay", "1"]);
    assert_eq!(given["measures"], auto_dim["measures"]);
    assert_eq!(
        given["embedding"],
        serde_json::json!({"column": 1, "dim": 2, "delay": 1})
    );
    // refusals: a word that is not auto, and noise, which no dimension up to 10 embeds
    let out = rqa(&path, &["--column", "1", "--dim", "three"], None);
    assert!(String::from_utf8_lossy(&out.stderr).contains("a whole number, or auto"));
    let mut s = 7u64;
    let noise: String = (0..800)
        .map(|_| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            format!("{}\n", (s >> 11) as f64 / (1u64 << 53) as f64)
        })
        .collect();
    let noisy = dir.join("noise.csv");
    std::fs::write(&noisy, noise).unwrap();
    let out = rqa(&noisy, &["--column", "1", "--dim", "auto"], None);
    assert!(!out.status.success());
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("no dimension up to 10"),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn a_second_table_is_embedded_as_the_first() {
    // --cross with auto: the second series takes the first's chosen dimension and delay, so the
    // two live in one space; the second here is noise, which no dimension of its own embeds
    let dir = tmp("auto-cross");
    let mut s = 11u64;
    let y: Vec<f64> = (0..900)
        .map(|_| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            2.0 * ((s >> 11) as f64 / (1u64 << 53) as f64) - 1.0
        })
        .collect();
    let x = henon_x(1200);
    let (px, py) = (dir.join("x.csv"), dir.join("y.csv"));
    for (p, v) in [(&px, &x), (&py, &y)] {
        std::fs::write(p, v.iter().map(|v| format!("{v}\n")).collect::<String>()).unwrap();
    }
    let run = |extra: &[&str]| -> serde_json::Value {
        let out = Command::new(env!("CARGO_BIN_EXE_roadchaos"))
            .arg("rqa")
            .arg(&px)
            .args(["--eps", "0.2", "--column", "1", "--cross"])
            .arg(&py)
            .args(extra)
            .output()
            .unwrap();
        serde_json::from_str(&stdout(&out)).unwrap()
    };
    let auto = run(&["--delay", "1", "--dim", "auto"]);
    let dim = auto["embedding"]["dim"].as_u64().unwrap().to_string();
    let given = run(&["--delay", "1", "--dim", &dim]);
    assert_eq!(auto["measures"], given["measures"]);
    assert_eq!(auto["second_points"], given["second_points"]);
}
