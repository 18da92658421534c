//! The bad-input corpus of the newer commands' runs (`ride`, `escape-map`, `bifurcation`,
//! `simulate`, `sweep`, `basin`, `rqa`'s surrogates and bands): each case was a panic, an abort,
//! a hang or a silently wrong result before it was refused; each asserts its exit code, its
//! message and that nothing is left behind (docs/reliability.md).

use std::process::{Command, Stdio};

use crate::corpus::{Case, Line, case, line, run_cases, run_lines};

/// A sine of 40 samples, long enough for windows and surrogates.
const SERIES40: &[u8] = b"t,y\n0,0.0000\n1,0.2955\n2,0.5646\n3,0.7833\n4,0.9320\n5,0.9975\n6,0.9738\n7,0.8632\n8,0.6755\n9,0.4274\n10,0.1411\n11,-0.1577\n12,-0.4425\n13,-0.6878\n14,-0.8716\n15,-0.9775\n16,-0.9962\n17,-0.9258\n18,-0.7728\n19,-0.5507\n20,-0.2794\n21,0.0168\n22,0.3115\n23,0.5784\n24,0.7937\n25,0.9380\n26,0.9985\n27,0.9699\n28,0.8546\n29,0.6630\n30,0.4121\n31,0.1245\n32,-0.1743\n33,-0.4575\n34,-0.6999\n35,-0.8797\n36,-0.9809\n37,-0.9946\n38,-0.9193\n39,-0.7620\n";

/// Every case, by class: A panics, B requests too large to hold, C runs too long to finish,
/// D steps and tolerances that give wrong results, K options that do not apply, J messages.
const CASES: &[Case] = &[
    case(
        &[
            "ride",
            "--class",
            "D",
            "--length",
            "200",
            "--waviness",
            "400",
            "--out",
            "{dir}/r",
        ],
        b"",
        2,
        "--waviness: parameter waviness must lie in [0, 10], got 400",
    ),
    case(
        &[
            "ride",
            "--class",
            "D",
            "--length",
            "200",
            "--waviness",
            "300",
            "--out",
            "{dir}/r",
        ],
        b"",
        2,
        "--waviness: parameter waviness must lie in [0, 10], got 300",
    ),
    case(
        &[
            "ride",
            "--class",
            "D",
            "--length",
            "200",
            "--waviness",
            "11",
            "--out",
            "{dir}/r",
        ],
        b"",
        2,
        "--waviness: parameter waviness must lie in [0, 10], got 11",
    ),
    case(
        &[
            "ride",
            "--class",
            "D",
            "--length",
            "200",
            "--waviness",
            "-1",
            "--out",
            "{dir}/r",
        ],
        b"",
        2,
        "--waviness: parameter waviness must lie in [0, 10], got -1",
    ),
    case(
        &[
            "ride",
            "--class",
            "D",
            "--waviness",
            "1e300",
            "--out",
            "{dir}/r",
        ],
        b"",
        2,
        "must lie in [0, 10], got 1e300",
    ),
    case(
        &["escape-map", "--waviness", "1000", "--out", "{dir}/m"],
        b"",
        2,
        "--waviness: parameter waviness must lie in [0, 10], got 1000",
    ),
    case(
        &["ride", "--reference-psd", "5", "--out", "{dir}/r"],
        b"",
        2,
        "--reference-psd: parameter reference_psd must lie in [0, 1], got 5",
    ),
    case(
        &[
            "ride",
            "--class",
            "C",
            "--band",
            "1e-300:2.83",
            "--length",
            "100",
            "--out",
            "{dir}/r",
        ],
        b"",
        2,
        "of the road spectrum is inf",
    ),
    case(
        &[
            "bifurcation",
            "--values",
            "0.01:0.1:100000000",
            "--out",
            "{dir}/d.csv",
        ],
        b"",
        2,
        "100000000 values x 100 strobe points needs about",
    ),
    case(
        &[
            "bifurcation",
            "--values",
            "0.1:0.11:1000",
            "--strobe-points",
            "1000",
            "--transient-periods",
            "0",
            "--max-memory",
            "1",
            "--out",
            "{dir}/d.csv",
        ],
        b"",
        2,
        "over the limit of 1 MB",
    ),
    case(
        &["rqa", "{in}", "--eps", "0.3", "--surrogates", "1000000000"],
        SERIES40,
        2,
        "try fewer --surrogates",
    ),
    case(
        &[
            "rqa",
            "{in}",
            "--eps",
            "0.3",
            "--window",
            "20",
            "--step",
            "10",
            "--confidence",
            "1000000000",
        ],
        SERIES40,
        2,
        "try fewer --confidence draws",
    ),
    case(
        &["basin", "--step", "1e-9", "--out", "{dir}/b.csv"],
        b"",
        2,
        "horizon / step: 2e11 RK4 steps per trajectory, more than 1e10",
    ),
    case(
        &["basin", "--time", "1e300", "--out", "{dir}/b.csv"],
        b"",
        2,
        "RK4 steps per trajectory, more than 1e10",
    ),
    case(
        &["sweep", "--omega", "1e300:2e300:2", "--out", "{dir}/s"],
        b"",
        2,
        "omega and time: ",
    ),
    case(
        &["sweep", "--omega", "1e-300:1e-299:2", "--out", "{dir}/s"],
        b"",
        2,
        "omega and time: ",
    ),
    case(
        &[
            "sweep", "--omega", "1:2:2", "--time", "1e300", "--out", "{dir}/s",
        ],
        b"",
        2,
        "RK4 steps per trajectory",
    ),
    case(
        &[
            "bifurcation",
            "--values",
            "0.01:0.1:5",
            "--steps-per-period",
            "4",
            "--out",
            "{dir}/d.csv",
        ],
        b"",
        2,
        "--steps-per-period 4 at a [forcing amplitude] = 0.01: step",
    ),
    case(
        &[
            "bifurcation",
            "--values",
            "0.01:0.1:5",
            "--steps-per-period",
            "2147483648",
            "--out",
            "{dir}/d.csv",
        ],
        b"",
        2,
        "--steps-per-period 2147483648: at most 1000000",
    ),
    case(
        &[
            "bifurcation",
            "--parameter",
            "omega",
            "--values",
            "0.05:0.1:3",
            "--steps-per-period",
            "60",
            "--out",
            "{dir}/d.csv",
        ],
        b"",
        2,
        "beyond the RK4 stability limit",
    ),
    case(
        &[
            "simulate",
            "--solver",
            "rk4",
            "--step",
            "5",
            "--out",
            "{dir}/s.csv",
        ],
        b"",
        2,
        "beyond the RK4 stability limit",
    ),
    case(
        &[
            "simulate",
            "--solver",
            "rk4",
            "--step",
            "1e-12",
            "--out",
            "{dir}/s.csv",
        ],
        b"",
        2,
        "RK4 steps per trajectory",
    ),
    case(
        &["simulate", "--rtol", "100", "--out", "{dir}/s.csv"],
        b"",
        2,
        "a tolerance must lie in",
    ),
    case(
        &["simulate", "--rtol", "1e-16", "--out", "{dir}/s.csv"],
        b"",
        2,
        "a tolerance must lie in",
    ),
    case(
        &["simulate", "--atol", "1", "--out", "{dir}/s.csv"],
        b"",
        2,
        "a tolerance must lie in",
    ),
    // K: an option that does not apply is an error
    case(
        &[
            "simulate",
            "--model",
            "helmholtz",
            "--steady",
            "--out",
            "{dir}/s.csv",
        ],
        b"",
        2,
        "--steady: the unsprung mass's steady state is the quarter car's",
    ),
    case(
        &["sweep", "--beta", "0.2", "--out", "{dir}/s"],
        b"",
        2,
        "--beta 0.2: the damping of --model helmholtz",
    ),
    case(
        &[
            "basin",
            "--model",
            "helmholtz",
            "--variant",
            "derived",
            "--out",
            "{dir}/b.csv",
        ],
        b"",
        2,
        "--variant: a choice of the quarter car's Eq. 8",
    ),
    case(
        &[
            "rqa",
            "{in}",
            "--columns",
            "1,2",
            "--dim",
            "auto",
            "--eps",
            "0.3",
        ],
        SERIES40,
        2,
        "cannot be used with '--dim",
    ),
    case(
        &[
            "rqa",
            "{in}",
            "--columns",
            "1,2",
            "--delay",
            "3",
            "--eps",
            "0.3",
        ],
        SERIES40,
        2,
        "cannot be used with '--delay",
    ),
    // J: messages that name the right option and read well
    case(
        &[
            "ride", "--class", "C", "--speed", "1e308", "--out", "{dir}/r",
        ],
        b"",
        2,
        "--speed: speed 1e308 m/s: at most 150 m/s",
    ),
    case(
        &["basin", "--y0", "::", "--out", "{dir}/b.csv"],
        b"",
        2,
        "--y0 ::: expected from:to:count (two numbers and a whole count), got \"::\"",
    ),
    case(
        &["sweep", "--omega", "nan:1:2", "--out", "{dir}/s"],
        b"",
        2,
        "--omega nan:1:2: its ends must be finite (from NaN, to 1, count 2)",
    ),
    case(
        &[
            "escape-map",
            "--classes",
            "A",
            "--speed",
            "1:2:18446744073709551615",
            "--out",
            "{dir}/m",
        ],
        b"",
        2,
        "an axis has at most 100000000 points",
    ),
    case(
        &[
            "simulate",
            "--duration",
            "1e6",
            "--dt",
            "100",
            "--rtol",
            "1e-14",
            "--atol",
            "1e-14",
            "--out",
            "{dir}/s.csv",
        ],
        b"",
        1,
        "--rtol 1e-14 --atol 1e-14 over --transient 0 + --duration 1000000: maximum number of steps",
    ),
];

/// More of every class, one command line each: the options of `ride`, `escape-map`,
/// `bifurcation`, `continue`, `simulate`, `basin`, the split RQA and the merges, each value a
/// hostile or careless user gives (NaN, ±inf, 0, 1e±300, huge counts, reversed ranges, `-` or
/// a file where a folder goes, options that do not apply).
const LINES: &[Line] = &[
    line(
        "ride --class D --speed 0 --out {dir}/r",
        2,
        "--speed: speed must be positive and finite, got 0",
    ),
    line(
        "ride --class D --speed -5 --out {dir}/r",
        2,
        "--speed: speed must be positive and finite, got -5",
    ),
    line(
        "ride --class D --speed nan --out {dir}/r",
        2,
        "--speed: speed must be positive and finite, got NaN",
    ),
    line(
        "ride --class D --speed inf --out {dir}/r",
        2,
        "--speed: speed must be positive and finite, got inf",
    ),
    line(
        "ride --class D --speed 1e308 --out {dir}/r",
        2,
        "--speed: speed 1e308 m/s: at most 150 m/s (540 km/h)",
    ),
    line(
        "ride --class D --length 0 --out {dir}/r",
        2,
        "--length: parameter length must be > 0, got 0",
    ),
    line(
        "ride --class D --length -5 --out {dir}/r",
        2,
        "--length: parameter length must be > 0, got -5",
    ),
    line(
        "ride --class D --length nan --out {dir}/r",
        2,
        "--length: parameter length is not finite: NaN",
    ),
    line(
        "ride --class D --length 1e12 --out {dir}/r",
        2,
        "--length: the road needs 22640000000000 grid points, more than",
    ),
    line(
        "ride --class D --band 5:1 --out {dir}/r",
        2,
        "--band: the band 5 to 1 cycles/m holds no component k / L of a road of",
    ),
    line(
        "ride --class D --band 0:1 --out {dir}/r",
        2,
        "--band: parameter n_min must be > 0, got 0",
    ),
    line(
        "ride --class D --band a:b --out {dir}/r",
        2,
        "--band \"a:b\": expected n_min:n_max in cycles/m, e.g. 0.011:2.83",
    ),
    line(
        "ride --class D --band 1 --out {dir}/r",
        2,
        "--band \"1\": expected n_min:n_max in cycles/m, e.g. 0.011:2.83",
    ),
    line(
        "ride --class D --band 1:1 --out {dir}/r",
        2,
        "--band: the band 1 to 1 cycles/m holds no component k / L of a road of",
    ),
    line(
        "ride --class D --band nan:1 --out {dir}/r",
        2,
        "--band: parameter n_min is not finite: NaN",
    ),
    line(
        "ride --class D --sampling-rate 0 --out {dir}/r",
        2,
        "--sampling-rate 0: must be finite and > 0",
    ),
    line(
        "ride --class D --sampling-rate 1e12 --out {dir}/r",
        2,
        "--length 2000 at --speed 20: 1.000e14 samples, more than 2e7; shorten",
    ),
    line(
        "ride --class D --sampling-rate 1 --out {dir}/r",
        2,
        "--sampling-rate: sampling rate 1 Hz: it must exceed 200 Hz (twice the",
    ),
    line(
        "ride --class D --sampling-rate nan --out {dir}/r",
        2,
        "--sampling-rate NaN: must be finite and > 0",
    ),
    line(
        "ride --class D --body-frequency 0 --out {dir}/r",
        2,
        "--body-frequency 0 Hz: must lie in [0.01, 100] Hz",
    ),
    line(
        "ride --class D --body-frequency 1e9 --out {dir}/r",
        2,
        "--body-frequency 1000000000 Hz: must lie in [0.01, 100] Hz",
    ),
    line(
        "ride --class D --body-frequency 1e-300 --out {dir}/r",
        2,
        "--body-frequency 1e-300 Hz: must lie in [0.01, 100] Hz",
    ),
    line(
        "ride --class D --body-frequency nan --out {dir}/r",
        2,
        "--body-frequency NaN Hz: must lie in [0.01, 100] Hz",
    ),
    line(
        "ride --class D --length-unit 0 --out {dir}/r",
        2,
        "--length-unit 0 m: must lie in [0.001, 10] m",
    ),
    line(
        "ride --class D --length-unit nan --out {dir}/r",
        2,
        "--length-unit NaN m: must lie in [0.001, 10] m",
    ),
    line(
        "ride --class D --length-unit 1e300 --out {dir}/r",
        2,
        "--length-unit 1e300 m: must lie in [0.001, 10] m",
    ),
    line(
        "ride --class D --rtol 0 --out {dir}/r",
        2,
        "--rtol 0: must lie in [1e-14, 0.01]",
    ),
    line(
        "ride --class D --rtol 1 --out {dir}/r",
        2,
        "--rtol 1: must lie in [1e-14, 0.01]",
    ),
    line(
        "ride --class D --rtol 1e-300 --out {dir}/r",
        2,
        "--rtol 1e-300: must lie in [1e-14, 0.01]",
    ),
    line(
        "ride --class D --atol -1 --out {dir}/r",
        2,
        "--atol -1: must lie in (0, 0.01]",
    ),
    line(
        "ride --class D --atol 1e300 --out {dir}/r",
        2,
        "--atol 1e300: must lie in (0, 0.01]",
    ),
    line(
        "ride --class D --atol 0 --out {dir}/r",
        2,
        "--atol 0: must lie in (0, 0.01]",
    ),
    line(
        "ride --class D --max-memory 0 --out {dir}/r",
        2,
        "the ride needs about 15 MB, over the limit of 0 MB (--max-memory;",
    ),
    line(
        "ride --class Z --out {dir}/r",
        2,
        "--class: road class \"Z\": ISO 8608 has the classes A to H",
    ),
    line(
        "ride --class D --reference-psd 1e-6 --out {dir}/r",
        2,
        "the argument '--class <CLASS>' cannot be used with '--reference-psd",
    ),
    line(
        "ride --reference-psd 0 --out {dir}/r",
        2,
        "--reference-psd: parameter reference_psd must be > 0, got 0",
    ),
    line(
        "ride --reference-psd nan --out {dir}/r",
        2,
        "--reference-psd: parameter reference_psd is not finite: NaN",
    ),
    line(
        "ride --class D --length 20 --out /dev/null",
        4,
        "--out /dev/null/road.csv: cannot write into /dev/null: not a folder",
    ),
    line(
        "ride --class D --length 20 --out {in}",
        4,
        "cannot write into",
    ),
    line(
        "ride --class D --length 20 --out -",
        2,
        "--out -: names a folder of several files here; standard output takes",
    ),
    line(
        "ride --class D --method filtered-white-noise --band 0.01:100 --length 20 --out {dir}/r",
        2,
        "--sampling-rate: sampling rate 512 Hz: it must exceed 4000 Hz (twice",
    ),
    line(
        "ride --class D --length 20 --jobs 0 --out {dir}/r",
        2,
        "--jobs 0: must be between 1 and 8 (4 x the 2 cores)",
    ),
    line(
        "ride --class D --length 20 --jobs 100000 --out {dir}/r",
        2,
        "--jobs 100000: must be between 1 and 8 (4 x the 2 cores)",
    ),
    line(
        "ride --class D --seed 18446744073709551616 --out {dir}/r",
        2,
        "invalid value '18446744073709551616' for '--seed <SEED>': number too",
    ),
    line(
        "ride --class D --method bogus --out {dir}/r",
        2,
        "invalid value 'bogus' for '--method <METHOD>'",
    ),
    line(
        "escape-map --classes Z --out {dir}/m",
        2,
        "--classes \"Z\": road class \"Z\": ISO 8608 has the classes A to H",
    ),
    line(
        "escape-map --classes A,A --out {dir}/m",
        2,
        "--classes \"A,A\": class A twice",
    ),
    line(
        "escape-map --classes , --out {dir}/m",
        2,
        "--classes \",\": road class \"\": ISO 8608 has the classes A to H",
    ),
    line(
        "escape-map --speed 0:1:0 --out {dir}/m",
        2,
        "--speed 0:1:0: it needs at least one point (from 0, to 1, count 0)",
    ),
    line(
        "escape-map --speed 10:1:3 --out {dir}/m",
        2,
        "--speed 10:1:3: speeds must be > 0 and increase",
    ),
    line(
        "escape-map --speed -10:10:3 --out {dir}/m",
        2,
        "--speed -10:10:3: speeds must be > 0 and increase",
    ),
    line(
        "escape-map --speed 10:1e308:3 --out {dir}/m",
        2,
        "--speed: speed 5e307 m/s: at most 150 m/s (540 km/h)",
    ),
    line(
        "escape-map --seeds 0 --out {dir}/m",
        2,
        "--seeds 0: a cell needs at least one drive",
    ),
    line(
        "escape-map --seeds 1000000000000 --out {dir}/m",
        2,
        "tile 0 of 1: 64000000000000 drives, more than 100000000; split it into",
    ),
    line(
        "escape-map --tile 2/2 --out {dir}/m",
        2,
        "--tile \"2/2\": expected i/n with 0 <= i < n <= 100000",
    ),
    line(
        "escape-map --tile 0/0 --out {dir}/m",
        2,
        "--tile \"0/0\": expected i/n with 0 <= i < n <= 100000",
    ),
    line(
        "escape-map --tile x --out {dir}/m",
        2,
        "--tile \"x\": expected i/n with 0 <= i < n <= 100000",
    ),
    line(
        "escape-map --tile 0/1000000 --out {dir}/m",
        2,
        "--tile \"0/1000000\": expected i/n with 0 <= i < n <= 100000",
    ),
    line(
        "escape-map --plot {dir}/x.png --out {dir}/m",
        2,
        "the file is SVG; name it *.svg (or - for standard output)",
    ),
    line(
        "escape-map --out /dev/null",
        4,
        "--out /dev/null/tile-0000-of-0001.csv: cannot write into /dev/null: not",
    ),
    line(
        "escape-map --out -",
        2,
        "--out -: names a folder of several files here; standard output takes",
    ),
    line("escape-map --out {in}", 4, "cannot write into"),
    line(
        "escape-map --length 0 --out {dir}/m",
        2,
        "--length: parameter length must be > 0, got 0",
    ),
    line(
        "escape-map --reference-psd 1e-6 --classes A --out {dir}/m",
        2,
        "the argument '--reference-psd <REFERENCE_PSD>' cannot be used with",
    ),
    line(
        "escape-map --rtol 1 --out {dir}/m",
        2,
        "--rtol 1: must lie in [1e-14, 0.01]",
    ),
    line(
        "escape-map --body-frequency 1e9 --out {dir}/m",
        2,
        "--body-frequency 1000000000 Hz: must lie in [0.01, 100] Hz",
    ),
    line(
        "escape-map --sampling-rate 1 --out {dir}/m",
        2,
        "--sampling-rate: sampling rate 1 Hz: it must exceed 200 Hz (twice the",
    ),
    line(
        "escape-map --tile 0/2 --plot {dir}/m.svg --out {dir}/m",
        2,
        "--plot with --tile 0/2: a tile holds part of the map; give --plot to",
    ),
    line(
        "escape-map-merge {dir} 0",
        2,
        "escape-map-merge: the number of tiles must lie in [1, 100000], got 0",
    ),
    line(
        "escape-map-merge {dir} 1000000000000",
        2,
        "escape-map-merge: the number of tiles must lie in [1, 100000], got",
    ),
    line(
        "escape-map-merge {dir}/nope 1",
        3,
        "No such file or directory (os error 2)",
    ),
    line(
        "escape-map-merge {dir} 1 --plot {dir}/x.png",
        2,
        "the file is SVG; name it *.svg (or - for standard output)",
    ),
    line(
        "bifurcation --values 0.1:0.2:3 --parameter omega --omega 1.5 --out {dir}/d.csv",
        2,
        "--omega: the frequency is the varied parameter here (--parameter",
    ),
    line(
        "bifurcation --values 0.1:0.2:3 --a 0.1 --out {dir}/d.csv",
        2,
        "--a: the amplitude is the varied parameter here (--parameter a); its",
    ),
    line(
        "bifurcation --values nan:1:3 --out {dir}/d.csv",
        2,
        "--values nan:1:3: its ends must be finite (from NaN, to 1, count 3)",
    ),
    line(
        "bifurcation --values 0.1:inf:3 --out {dir}/d.csv",
        2,
        "--values 0.1:inf:3: its ends must be finite (from 0.1, to inf, count 3)",
    ),
    line(
        "bifurcation --values 0.1:0.2:0 --out {dir}/d.csv",
        2,
        "--values 0.1:0.2:0: it needs at least one point (from 0.1, to 0.2,",
    ),
    line(
        "bifurcation --values 0.1:0.2 --out {dir}/d.csv",
        2,
        "--values 0.1:0.2: expected from:to:count (two numbers and a whole",
    ),
    line(
        "bifurcation --values 0.1:0.2:3 --omega 0 --out {dir}/d.csv",
        2,
        "--omega 0: must be finite and > 0",
    ),
    line(
        "bifurcation --values 0.1:0.2:3 --omega -1 --out {dir}/d.csv",
        2,
        "--omega -1: must be finite and > 0",
    ),
    line(
        "bifurcation --values 0.1:0.2:3 --omega nan --out {dir}/d.csv",
        2,
        "--omega NaN: must be finite and > 0",
    ),
    line(
        "bifurcation --values 0.1:0.2:3 --transient-periods 1000000000000 --out {dir}/d.csv",
        2,
        "--transient-periods, --strobe-points and --steps-per-period:",
    ),
    line(
        "bifurcation --values 0.1:0.2:3 --strobe-points 0 --out {dir}/d.csv",
        2,
        "--strobe-points 0: must be >= 1",
    ),
    line(
        "bifurcation --values 0.1:0.2:3 --steps-per-period 0 --out {dir}/d.csv",
        2,
        "--steps-per-period 0: must be >= 1",
    ),
    line(
        "bifurcation --values 0.1:0.2:3 --steps-per-period 4 --out {dir}/d.csv",
        2,
        "--steps-per-period 4 at a [forcing amplitude] = 0.1: step",
    ),
    line(
        "bifurcation --values 0.1:0.2:3 --beta 0.1 --out {dir}/d.csv",
        2,
        "--beta 0.1: the damping of --model helmholtz; the quarter car's",
    ),
    line(
        "bifurcation --values 0.1:0.2:3 --model helmholtz --variant derived --out {dir}/d.csv",
        2,
        "--variant: a choice of the quarter car's Eq. 8; give --model quarter-car",
    ),
    line(
        "bifurcation --values 0.1:0.2:3 --out {dir}",
        4,
        "is a folder, not a file",
    ),
    line(
        "bifurcation --values 0.1:0.2:3 --out {in}/x.csv",
        4,
        "cannot write into",
    ),
    line(
        "bifurcation --values 0.1:0.2:3 --out {dir}/d.json",
        4,
        "is the same file as its own JSON sidecar (the table's name with .json):",
    ),
    line(
        "bifurcation --parameter omega --values 0:1:3 --out {dir}/d.csv",
        2,
        "--values 0: a frequency must be finite and > 0",
    ),
    line(
        "bifurcation --parameter omega --values 0.5:1:3 --a nan --out {dir}/d.csv",
        2,
        "--a NaN: must be finite",
    ),
    line(
        "continue --from 0.01 --to 0.01 --out {dir}/c.csv",
        2,
        "--from 0.01 --to 0.01: the range is empty",
    ),
    line(
        "continue --from nan --to 0.1 --out {dir}/c.csv",
        2,
        "--from NaN: an amplitude must be finite",
    ),
    line(
        "continue --from 0.01 --to inf --out {dir}/c.csv",
        2,
        "--to inf: an amplitude must be finite",
    ),
    line(
        "continue --from 0.01 --to 0.1 --ds 0 --out {dir}/c.csv",
        2,
        "--ds 0: must be finite and at least 1e-12",
    ),
    line(
        "continue --from 0.01 --to 0.1 --ds 1e-300 --out {dir}/c.csv",
        2,
        "--ds 1e-300: must be finite and at least 1e-12",
    ),
    line(
        "continue --from 0.01 --to 0.1 --ds 0.1 --ds-max 0.01 --out {dir}/c.csv",
        2,
        "--ds 0.1 is larger than --ds-max 0.01",
    ),
    line(
        "continue --from 0.01 --to 0.1 --ds-max nan --out {dir}/c.csv",
        2,
        "--ds-max NaN: must be finite and at least 1e-12",
    ),
    line(
        "continue --from 0.01 --to 0.1 --segments 0 --out {dir}/c.csv",
        2,
        "--segments 0: must be between 1 and 256",
    ),
    line(
        "continue --from 0.01 --to 0.1 --segments 1000000000 --out {dir}/c.csv",
        2,
        "--segments 1000000000: must be between 1 and 256",
    ),
    line(
        "continue --from 0.01 --to 0.1 --max-points 0 --out {dir}/c.csv",
        2,
        "--max-points 0: a branch has at least 2 points",
    ),
    line(
        "continue --from 0.01 --to 0.1 --max-points 1 --out {dir}/c.csv",
        2,
        "--max-points 1: a branch has at least 2 points",
    ),
    line(
        "continue --from 0.01 --to 0.1 --switch bogus --out {dir}/c.csv",
        2,
        "invalid value 'bogus' for '--switch <SWITCH>'",
    ),
    line(
        "continue --from 0.01 --to 0.1 --switch-index 5 --out {dir}/c.csv",
        2,
        "the following required arguments were not provided",
    ),
    line(
        "continue --from 0.01 --to 0.1 --switch-out {dir}/p.csv --out {dir}/c.csv",
        2,
        "the following required arguments were not provided",
    ),
    line(
        "continue --from 0.01 --to 0.1 --switch period-doubling --out {dir}/c.csv",
        2,
        "the following required arguments were not provided",
    ),
    line(
        "continue --from 0.01 --to 0.1 --switch period-doubling --switch-out {dir}/c.csv --out {dir}/c.csv",
        4,
        "is the same file as --out",
    ),
    line(
        "continue --from 0.01 --to 0.1 --switch period-doubling --switch-out {dir}/c.json --out {dir}/c.csv",
        4,
        "is the same file as the sidecar of --out",
    ),
    line(
        "continue --from 0.01 --to 0.1 --switch period-doubling --switch-out - --out -",
        4,
        "--switch-out -: is the same file as --out -",
    ),
    line(
        "continue --from 0.01 --to 0.1 --switch period-doubling --switch-out {dir}/p.csv --switch-index 0 --out {dir}/c.csv",
        2,
        "--switch-index 0: special points are counted from 1",
    ),
    line(
        "continue --from 0.01 --to 0.1 --switch period-doubling --switch-out {dir}/p.csv --switch-offset nan --out {dir}/c.csv",
        2,
        "--switch-offset NaN: must be finite and > 0",
    ),
    line(
        "continue --from 0.01 --to 0.1 --switch period-doubling --switch-out {dir}/p.csv --switch-offset 0 --out {dir}/c.csv",
        2,
        "--switch-offset 0: must be finite and > 0",
    ),
    line(
        "continue --parameter omega --from 0 --to 1 --out {dir}/c.csv",
        2,
        "--from 0: a frequency must be finite and > 0",
    ),
    line(
        "continue --parameter omega --from -1 --to 1 --out {dir}/c.csv",
        2,
        "--from -1: a frequency must be finite and > 0",
    ),
    line(
        "continue --parameter omega --omega 1 --from 1 --to 2 --out {dir}/c.csv",
        2,
        "--omega: the frequency is the varied parameter here (--parameter",
    ),
    line(
        "continue --a 0.1 --from 0.01 --to 0.02 --out {dir}/c.csv",
        2,
        "--a: the amplitude is the varied parameter here (--parameter a); its",
    ),
    line(
        "continue --from 10 --to 20 --out {dir}/new/c.csv",
        1,
        "--from 10: the first guess, one forcing period from rest, failed: step",
    ),
    line(
        "continue --from 0.01 --to 0.03 --omega 1e300 --out {dir}/new/c.csv",
        1,
        "--from 0.01: the first guess, one forcing period from rest, failed:",
    ),
    line(
        "continue --from 0.01 --to 0.1 --out {dir}/new/c.csv --switch branch-point --switch-out {dir}/new/p.csv",
        1,
        "--switch branch-point --switch-index 1: the branch has 0 branch-point",
    ),
    line(
        "continue --from 0.01 --to 0.03 --out {dir}/c.json",
        4,
        "is the same file as its own JSON sidecar (the table's name with .json):",
    ),
    line(
        "continue --from 0.01 --to 0.03 --omega 0 --out {dir}/c.csv",
        2,
        "--omega 0: must be finite and > 0",
    ),
    line(
        "continue --from 0.01 --to 0.03 --beta 0.1 --out {dir}/c.csv",
        2,
        "--beta 0.1: the damping of --model helmholtz; the quarter car's",
    ),
    line(
        "simulate --dt 0 --out {dir}/s.csv",
        2,
        "--dt 0: must be finite and > 0",
    ),
    line(
        "simulate --dt 100 --duration 10 --out {dir}/s.csv",
        2,
        "--dt: dt = 100 does not fit: the sampling step must not exceed the run",
    ),
    line(
        "simulate --transient -5 --out {dir}/s.csv",
        2,
        "--transient -5: must be finite and >= 0",
    ),
    line(
        "simulate --transient inf --out {dir}/s.csv",
        2,
        "--transient inf: must be finite and >= 0",
    ),
    line(
        "simulate --duration 0 --out {dir}/s.csv",
        2,
        "--duration 0: must be finite and > 0",
    ),
    line(
        "simulate --duration 1e300 --out {dir}/s.csv",
        2,
        "--duration 1e300 / --dt 0.00418 is 2.392e302 samples, more than 2e7;",
    ),
    line(
        "simulate --dt 1e-9 --duration 100 --out {dir}/s.csv",
        2,
        "--duration 100 / --dt 1e-9 is 1.000e11 samples, more than 2e7; sample",
    ),
    line(
        "simulate --initial 1,2 --out {dir}/s.csv",
        2,
        "--initial \"1,2\": 2 components, the model has 4 (y [a units], v [a",
    ),
    line(
        "simulate --initial nan,0,0,0 --out {dir}/s.csv",
        2,
        "--initial \"nan,0,0,0\": \"nan\" is not a finite number",
    ),
    line(
        "simulate --initial 1,,2,3 --out {dir}/s.csv",
        2,
        "--initial \"1,,2,3\": \"\" is not a finite number",
    ),
    line(
        "simulate --initial 1e300,0,0,0 --out {dir}/new/s.csv",
        1,
        "--rtol 1e-10 --atol 1e-12 over --transient 0 + --duration 100:",
    ),
    line(
        "simulate --model helmholtz --initial 0.1,0.1,0,0 --out {dir}/s.csv",
        2,
        "--initial \"0.1,0.1,0,0\": 4 components, the model has 2 (x, dx/dt)",
    ),
    line(
        "simulate --solver rk4 --rtol 1e-6 --out {dir}/s.csv",
        2,
        "--rtol/--atol: the tolerances of the adaptive solvers (dop853, dopri5);",
    ),
    line(
        "simulate --solver rk4 --atol 1e-6 --out {dir}/s.csv",
        2,
        "--rtol/--atol: the tolerances of the adaptive solvers (dop853, dopri5);",
    ),
    line(
        "simulate --solver dop853 --step 0.01 --out {dir}/s.csv",
        2,
        "--step: the fixed step of --solver rk4; the adaptive solvers choose",
    ),
    line(
        "simulate --solver dopri5 --step 0.01 --out {dir}/s.csv",
        2,
        "--step: the fixed step of --solver rk4; the adaptive solvers choose",
    ),
    line(
        "simulate --solver rk4 --step 0 --out {dir}/s.csv",
        2,
        "--step 0: must be finite and > 0",
    ),
    line(
        "simulate --solver rk4 --step 1e-300 --out {dir}/s.csv",
        2,
        "--transient 0 + --duration 100 at --step 1e-300: (discard + record) /",
    ),
    line(
        "simulate --rtol 1e-300 --out {dir}/s.csv",
        2,
        "--rtol: rtol = 1e-300 does not fit: a tolerance must lie in [1e-14,",
    ),
    line(
        "simulate --atol 1 --out {dir}/s.csv",
        2,
        "--atol: atol = 1 does not fit: a tolerance must lie in [1e-14, 1e-2]",
    ),
    line(
        "simulate --omega 1e300 --out {dir}/new/s.csv",
        1,
        "--rtol 1e-10 --atol 1e-12 over --transient 0 + --duration 100: step",
    ),
    line(
        "simulate --omega 0 --out {dir}/s.csv",
        2,
        "--omega 0: must be finite and > 0",
    ),
    line(
        "simulate --a nan --out {dir}/s.csv",
        2,
        "--a NaN: must be finite",
    ),
    line("simulate --out {dir}", 4, "is a folder, not a file"),
    line(
        "simulate --out {dir}/s.json",
        4,
        "is the same file as its own JSON sidecar (the table's name with .json):",
    ),
    line(
        "simulate --model helmholtz --steady --out {dir}/s.csv",
        2,
        "--steady: the unsprung mass's steady state is the quarter car's; give",
    ),
    line(
        "simulate --model helmholtz --variant derived --out {dir}/s.csv",
        2,
        "--variant: a choice of the quarter car's Eq. 8; give --model quarter-car",
    ),
    line(
        "simulate --beta 0.1 --out {dir}/s.csv",
        2,
        "--beta 0.1: the damping of --model helmholtz; the quarter car's",
    ),
    line(
        "basin --y0 0:1:0 --out {dir}/b.csv",
        2,
        "--y0 0:1:0: it needs at least one point (from 0, to 1, count 0)",
    ),
    line(
        "basin --y0 -1:1:100000 --v0 -1:1:100000 --out {dir}/b.csv",
        2,
        "a basin of 100000 x 100000 = 10000000000 points needs about 1735688 MB,",
    ),
    line(
        "basin --omega 0 --out {dir}/b.csv",
        2,
        "--omega 0: must be finite and > 0",
    ),
    line(
        "basin --a nan --out {dir}/b.csv",
        2,
        "--a NaN: must be finite",
    ),
    line(
        "basin --a inf --out {dir}/b.csv",
        2,
        "--a inf: must be finite",
    ),
    line(
        "basin --plot {dir}/b.csv --out {dir}/b2.csv",
        2,
        "the file is SVG; name it *.svg (or - for standard output)",
    ),
    line(
        "basin --plot {dir}/b.png --out {dir}/b.csv",
        2,
        "the file is SVG; name it *.svg (or - for standard output)",
    ),
    line(
        "basin --out {dir}/b.svg --plot {dir}/b.svg",
        4,
        "is the same file as --out",
    ),
    line(
        "basin --max-memory 0 --out {dir}/b.csv",
        2,
        "a basin of 64 x 64 = 4096 points needs about 1 MB, over the limit of 0",
    ),
    line(
        "basin --y0 x:y:3 --out {dir}/b.csv",
        2,
        "--y0 x:y:3: expected from:to:count (two numbers and a whole count), got",
    ),
    line(
        "basin --y0 1:2 --out {dir}/b.csv",
        2,
        "--y0 1:2: expected from:to:count (two numbers and a whole count), got",
    ),
    line(
        "basin --y0 1:2:3:4 --out {dir}/b.csv",
        2,
        "--y0 1:2:3:4: expected from:to:count (two numbers and a whole count),",
    ),
    line(
        "basin --y0 1:2:-3 --out {dir}/b.csv",
        2,
        "--y0 1:2:-3: expected from:to:count (two numbers and a whole count),",
    ),
    line(
        "basin --y0 1:2:1.5 --out {dir}/b.csv",
        2,
        "--y0 1:2:1.5: expected from:to:count (two numbers and a whole count),",
    ),
    line(
        "basin --y0 nan:1:3 --out {dir}/b.csv",
        2,
        "--y0 nan:1:3: its ends must be finite (from NaN, to 1, count 3)",
    ),
    line(
        "basin --v0 -1:1:18446744073709551615 --out {dir}/b.csv",
        2,
        "--v0 -1:1:18446744073709551615: an axis has at most 100000000 points",
    ),
    line(
        "basin --time 0 --out {dir}/b.csv",
        2,
        "--time 0: must be finite and > 0",
    ),
    line(
        "basin --time -1 --out {dir}/b.csv",
        2,
        "--time -1: must be finite and > 0",
    ),
    line(
        "basin --step 0 --out {dir}/b.csv",
        2,
        "--step 0: must be finite and > 0",
    ),
    line(
        "basin --step 100 --out {dir}/b.csv",
        2,
        "--step: step 100 is beyond the RK4 stability limit 0.904892 of this",
    ),
    line(
        "basin --step 1 --time 0.5 --out {dir}/b.csv",
        2,
        "--step 1 is longer than --time 0.5: not one step would be taken",
    ),
    line(
        "basin --out {dir}/b.json",
        4,
        "is the same file as its own JSON sidecar (the table's name with .json):",
    ),
    line("basin --out {dir}", 4, "is a folder, not a file"),
    line(
        "sweep --omega 1:2:2 --a 0.01:0.1:2 --out {dir}/s --plot {dir}/s/tile-0000-of-0001.csv",
        4,
        "is the same file as --out",
    ),
    line(
        "sweep --omega 1:2:2 --a 0.01:0.1:2 --out -",
        2,
        "--out -: names a folder of several files here; standard output takes",
    ),
    line(
        "sweep --omega 1:2:2 --a 0.01:0.1:2 --out {dir}/s --tile 0/200000",
        2,
        "--tile \"0/200000\": expected i/n with 0 <= i < n <= 100000",
    ),
    line(
        "sweep-merge {dir} 1000000000000",
        2,
        "sweep-merge: the number of tiles must lie in [1, 100000], got",
    ),
    line(
        "sweep-merge {dir} 2 --plot {dir}/x.png",
        2,
        "the file is SVG; name it *.svg (or - for standard output)",
    ),
    line("sweep-merge {in} 2", 4, "cannot write into"),
    line(
        "rqa {in} --eps 0.3 --tile 0/2 --partial -",
        2,
        "--partial -: names a folder of several files here; standard output",
    ),
    line(
        "rqa {in} --eps 0.3 --tile 0/2 --partial {in}",
        4,
        "cannot write into",
    ),
    line(
        "rqa {in} --eps 0.3 --tile 0/2 --partial /dev/null",
        4,
        "--partial /dev/null/rqa-part-0000-of-0002.part: cannot write into",
    ),
    line(
        "rqa {in} --eps 0.3 --tile 0/2 --partial {dir}/p --plot {dir}/x.png",
        2,
        "the argument '--tile <i/n>' cannot be used with '--plot <PLOT>'",
    ),
    line(
        "rqa {in} --eps 0.3 --tile 0/2 --partial {dir}/p --window 10 --step 5",
        2,
        "the argument '--tile <i/n>' cannot be used with '--window <W>'",
    ),
    line(
        "rqa {in} --eps 0.3 --tile 0/2 --partial {dir}/p --histograms {dir}/h.csv",
        2,
        "the argument '--tile <i/n>' cannot be used with '--histograms",
    ),
    line(
        "rqa {in} --eps 0.3 --tile 0/2 --partial {dir}/p --format csv",
        2,
        "the argument '--tile <i/n>' cannot be used with '--format <FORMAT>'",
    ),
    line(
        "rqa {in} --eps 0.3 --tile 0/2 --partial {dir}/p --output {dir}/o.json",
        2,
        "the argument '--tile <i/n>' cannot be used with '--output <OUTPUT>'",
    ),
    line(
        "rqa {in} --eps 0.3 --tile 0/2 --partial {dir}/p --joint {in}",
        2,
        "the argument '--tile <i/n>' cannot be used with '--joint <FILE2>'",
    ),
    line(
        "rqa {in} --eps 0.3 --tile 0/200000 --partial {dir}/p",
        2,
        "--tile \"0/200000\": expected i/n with 0 <= i < n <= 100000",
    ),
    line(
        "rqa {in} --eps 0.3 --tile 5/2 --partial {dir}/p",
        2,
        "--tile \"5/2\": expected i/n with 0 <= i < n <= 100000",
    ),
    line(
        "rqa {in} --eps 0.3 --tile 1 --partial {dir}/p",
        2,
        "--tile \"1\": expected i/n with 0 <= i < n <= 100000",
    ),
    line(
        "rqa {in} --eps 0.3 --partial {dir}/p",
        2,
        "the following required arguments were not provided",
    ),
    line(
        "rqa {in} --eps 0.3 --resolve-epsilon -",
        2,
        "--resolve-epsilon -: names a folder of several files here; standard",
    ),
    line(
        "rqa {in} --rr 0.1 --resolve-epsilon {in}",
        4,
        "cannot write into",
    ),
    line(
        "rqa {in} --rr 0.1 --resolve-epsilon {dir}/e --format csv",
        2,
        "the argument '--resolve-epsilon <DIR>' cannot be used with '--format",
    ),
    line(
        "rqa {in} --rr 0.1 --resolve-epsilon {dir}/e --tile 0/2",
        2,
        "the argument '--resolve-epsilon <DIR>' cannot be used with '--tile",
    ),
    line(
        "rqa {in} --eps 0.3 --skip 1000",
        2,
        "has no data rows after the first 1000",
    ),
    line(
        "rqa {in} --eps 0.3 --limit 0",
        2,
        "--limit 0: at least one data row is needed",
    ),
    line(
        "rqa-merge {dir}",
        3,
        "no parts (rqa-part-IIII-of-NNNN.part) in this folder",
    ),
    line(
        "rqa-merge {dir}/nope",
        3,
        "No such file or directory (os error 2)",
    ),
    line("rqa-merge {in}", 3, "Not a directory (os error 20)"),
    line(
        "rqa-merge {dir} --format xml",
        2,
        "invalid value 'xml' for '--format <FORMAT>'",
    ),
];

#[test]
fn every_option_of_the_newer_commands_is_checked() {
    assert!(
        LINES.len() + CASES.len() >= 150,
        "{} cases over the newer commands",
        LINES.len() + CASES.len()
    );
    run_lines(LINES, SERIES40);
}

#[test]
fn every_run_that_would_fail_late_is_refused_up_front() {
    run_cases(CASES);
}

/// H: what a command prints goes to a standard output that may be full: the failure is exit 4
/// with a message, never a panic or a silent exit 0, and a run whose summary cannot be printed
/// leaves no files.
#[test]
fn a_full_standard_output_is_an_output_error() {
    let dir = tempfile::tempdir().unwrap();
    let series = dir.path().join("s.csv");
    std::fs::write(&series, SERIES40).unwrap();
    let basin_out = dir.path().join("b.csv");
    let runs: Vec<Vec<std::ffi::OsString>> = vec![
        vec!["--help".into()],
        vec!["--version".into()],
        vec!["completions".into(), "bash".into()],
        vec!["man".into()],
        vec![
            "rqa".into(),
            series.clone().into(),
            "--eps".into(),
            "0.3".into(),
        ],
        vec![
            "basin".into(),
            "--y0".into(),
            "-0.1:0.1:4".into(),
            "--v0".into(),
            "-0.1:0.1:4".into(),
            "--time".into(),
            "5".into(),
            "--out".into(),
            basin_out.clone().into(),
        ],
    ];
    for args in runs {
        let full = std::fs::OpenOptions::new()
            .write(true)
            .open("/dev/full")
            .unwrap();
        let o = Command::new(env!("CARGO_BIN_EXE_roadchaos"))
            .args(&args)
            .stdout(Stdio::from(full))
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(4), "{args:?}: {err}");
        assert!(
            err.contains("standard output: No space left"),
            "{args:?}: {err}"
        );
    }
    assert!(!basin_out.exists() && !basin_out.with_extension("json").exists());
}

/// `rqa INPUT --eps EPS --tile TILE --partial p` in `d`: one part of a split analysis.
fn rqa_part(d: &std::path::Path, input: &str, tile: &str, eps: &str) -> std::process::Output {
    roadchaos(
        d,
        &["rqa", input, "--eps", eps, "--tile", tile, "--partial", "p"],
    )
}

fn roadchaos(dir: &std::path::Path, args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_roadchaos"))
        .current_dir(dir)
        .args(args)
        .output()
        .unwrap()
}

/// F: a merge's output that is one of its inputs (a part, a tile, a tile's sidecar) is refused
/// with exit 4 before anything is written, and the input is unchanged; a merged file written
/// into the parts' folder may be written again.
#[test]
fn merges_refuse_to_overwrite_their_inputs() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("s.csv"), SERIES40).unwrap();
    for tile in ["0/2", "1/2"] {
        let o = rqa_part(d, "s.csv", tile, "0.3");
        assert!(o.status.success(), "{o:?}");
        let o = roadchaos(
            d,
            &[
                "sweep",
                "--omega",
                "1:2:2",
                "--a",
                "0.01:0.1:2",
                "--time",
                "50",
                "--tile",
                tile,
                "--out",
                "s",
            ],
        );
        assert!(o.status.success(), "{o:?}");
    }
    let part = std::fs::read(d.join("p/rqa-part-0000-of-0002.part")).unwrap();
    let tile = std::fs::read(d.join("s/tile-0000-of-0002.csv")).unwrap();
    for (args, what) in [
        (
            vec!["rqa-merge", "p", "--output", "p/rqa-part-0000-of-0002.part"],
            "--output p/rqa-part-0000-of-0002.part: is an input",
        ),
        (
            vec!["sweep-merge", "s", "2", "--plot", "s/tile-0000-of-0002.csv"],
            "--plot s/tile-0000-of-0002.csv: is an input",
        ),
        (
            vec![
                "sweep-merge",
                "s",
                "2",
                "--plot",
                "s/tile-0001-of-0002.json",
            ],
            "is an input",
        ),
    ] {
        let o = roadchaos(d, &args);
        assert_eq!(o.status.code(), Some(4), "{args:?}: {o:?}");
        assert!(
            String::from_utf8_lossy(&o.stderr).contains(what),
            "{args:?}: {o:?}"
        );
    }
    assert_eq!(
        std::fs::read(d.join("p/rqa-part-0000-of-0002.part")).unwrap(),
        part
    );
    assert_eq!(
        std::fs::read(d.join("s/tile-0000-of-0002.csv")).unwrap(),
        tile
    );
    assert!(!d.join("s/sweep.csv").exists());
    for _ in 0..2 {
        let o = roadchaos(d, &["rqa-merge", "p", "--output", "p/merged.json"]);
        assert!(o.status.success(), "{o:?}");
    }
}

/// G: the sidecar of a table written to standard output or to a device goes nowhere: no `-.json`
/// in the working folder, no `null.json` beside `/dev/null`.
#[test]
fn a_sidecar_of_a_stream_goes_nowhere() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let null_json = std::path::Path::new("/dev/null.json");
    let existed = null_json.exists();
    for args in [
        vec!["simulate", "--duration", "5", "--out", "-"],
        vec!["simulate", "--duration", "5", "--out", "/dev/null"],
        vec![
            "basin",
            "--y0",
            "-0.1:0.1:3",
            "--v0",
            "-0.1:0.1:3",
            "--time",
            "5",
            "--out",
            "-",
        ],
        vec![
            "bifurcation",
            "--values",
            "0.01:0.02:2",
            "--transient-periods",
            "2",
            "--strobe-points",
            "2",
            "--out",
            "/dev/null",
        ],
    ] {
        let o = roadchaos(d, &args);
        assert!(o.status.success(), "{args:?}: {o:?}");
    }
    assert!(
        std::fs::read_dir(d).unwrap().next().is_none(),
        "files left in the working folder"
    );
    assert_eq!(null_json.exists(), existed);
}

/// K: a continuation that `--max-points` stops short of `--to` says so in stderr and in its
/// sidecar; one that passes `--to` writes no point beyond it.
#[test]
fn a_continuation_says_why_it_ended_and_stays_within_to() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let o = roadchaos(
        d,
        &[
            "continue",
            "--from",
            "0.005",
            "--to",
            "0.1",
            "--max-points",
            "5",
            "--out",
            "short.csv",
        ],
    );
    assert!(o.status.success(), "{o:?}");
    assert!(
        String::from_utf8_lossy(&o.stderr)
            .contains("stopped by --max-points 5 at a [forcing amplitude] = "),
        "{o:?}"
    );
    let side = std::fs::read_to_string(d.join("short.json")).unwrap();
    assert!(side.contains("short of --to 0.1"), "{side}");
    let o = roadchaos(
        d,
        &[
            "continue",
            "--from",
            "0.005",
            "--to",
            "0.05",
            "--out",
            "whole.csv",
        ],
    );
    assert!(o.status.success(), "{o:?}");
    let side = std::fs::read_to_string(d.join("whole.json")).unwrap();
    assert!(side.contains("passed --to 0.05"), "{side}");
    let table = std::fs::read_to_string(d.join("whole.csv")).unwrap();
    let last: f64 = table
        .lines()
        .last()
        .unwrap()
        .split(',')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!(last <= 0.05 && last > 0.03, "{last}");
}

/// J: parts of one analysis read as `s.csv` and as `./s.csv` are the same input (its size and
/// digest), and merge to the single run's measures.
#[test]
fn parts_of_one_input_named_two_ways_merge() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("s.csv"), SERIES40).unwrap();
    for (input, tile) in [("s.csv", "0/2"), ("./s.csv", "1/2")] {
        let o = rqa_part(d, input, tile, "0.3");
        assert!(o.status.success(), "{o:?}");
    }
    let merged = roadchaos(d, &["rqa-merge", "p"]);
    assert!(merged.status.success(), "{merged:?}");
    let single = roadchaos(d, &["rqa", "s.csv", "--eps", "0.3"]);
    let measures = |o: &std::process::Output| {
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        v["measures"].clone()
    };
    assert_eq!(measures(&merged), measures(&single));
}

/// I: the rerun contract holds for parts as for tiles: a part into a folder of parts of other
/// settings is refused with exit 5 and the old part kept; a rerun of the same part replaces it;
/// a sweep's whole tile asked again with `--plot` draws the plot (and keeps its bytes).
#[test]
fn reruns_of_parts_and_tiles_keep_the_contract() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("s.csv"), SERIES40).unwrap();
    let part = |eps: &str, tile: &str| rqa_part(d, "s.csv", tile, eps);
    assert!(part("0.3", "0/2").status.success());
    let first = std::fs::read(d.join("p/rqa-part-0000-of-0002.part")).unwrap();
    assert!(part("0.3", "0/2").status.success());
    for tile in ["0/2", "1/2"] {
        let o = part("0.4", tile);
        assert_eq!(o.status.code(), Some(5), "{o:?}");
        assert!(
            String::from_utf8_lossy(&o.stderr)
                .contains("a part of an analysis with other settings"),
            "{o:?}"
        );
    }
    assert!(!d.join("p/rqa-part-0001-of-0002.part").exists());
    let again = std::fs::read(d.join("p/rqa-part-0000-of-0002.part")).unwrap();
    let strip = |b: &[u8]| {
        let (mut head, part) = roadchaos_files::read_rqa_part(b).unwrap();
        head["program"] = serde_json::Value::Null;
        (head, part)
    };
    assert_eq!(strip(&first), strip(&again));
    let sweep = |extra: &[&str]| {
        let mut args = vec![
            "sweep",
            "--omega",
            "1:2:2",
            "--a",
            "0.01:0.1:2",
            "--time",
            "50",
            "--out",
            "s",
        ];
        args.extend(extra);
        roadchaos(d, &args)
    };
    assert!(sweep(&[]).status.success());
    let tile = std::fs::read(d.join("s/tile-0000-of-0001.csv")).unwrap();
    let o = sweep(&["--plot", "map.svg"]);
    assert!(o.status.success(), "{o:?}");
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("computed again for --plot"),
        "{o:?}"
    );
    assert!(
        std::fs::read_to_string(d.join("map.svg"))
            .unwrap()
            .starts_with("<svg")
    );
    assert_eq!(
        std::fs::read(d.join("s/tile-0000-of-0001.csv")).unwrap(),
        tile
    );
}

/// E: a merge takes no damaged or forged part: an edited byte or a cut file (the digest no
/// longer the content's), another format, and a count of 2⁶⁴−1 resealed with a fresh digest
/// (more recurrences on a diagonal than it has cells) are refused with exit 3, nothing printed.
#[test]
fn merges_refuse_damaged_and_forged_parts() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("s.csv"), SERIES40).unwrap();
    for tile in ["0/2", "1/2"] {
        let o = rqa_part(d, "s.csv", tile, "0.3");
        assert!(o.status.success(), "{o:?}");
    }
    let path = d.join("p/rqa-part-0000-of-0002.part");
    let good = std::fs::read(&path).unwrap();
    let refused = |bytes: &[u8], text: &str| {
        std::fs::write(&path, bytes).unwrap();
        let o = roadchaos(d, &["rqa-merge", "p"]);
        assert_eq!(o.status.code(), Some(3), "{o:?}");
        assert!(String::from_utf8_lossy(&o.stderr).contains(text), "{o:?}");
        assert!(o.stdout.is_empty());
    };
    let mut edited = good.clone();
    let at = good.len() - 40;
    edited[at] ^= 0x10;
    refused(&edited, "does not match its digest");
    refused(&good[..good.len() - 1], "does not match its digest");
    refused(b"roadchaos-rqa-part 3\n{}", "not a part of roadchaos rqa");
    // resealed by a forger: the content is checked against the part's band
    let (head, mut partial) = roadchaos_files::read_rqa_part(&good).unwrap();
    partial.diagonal_counts[3] = u64::MAX;
    refused(
        &roadchaos_files::rqa_part_bytes(head.as_object().unwrap().clone(), &partial),
        "part 0 is damaged: more recurrences on a diagonal than it has cells",
    );
    std::fs::write(&path, &good).unwrap();
    assert!(roadchaos(d, &["rqa-merge", "p"]).status.success());
}

/// E: a tile whose CSV was edited and whose sidecar's digest was recomputed to match does not
/// merge: every row is read back with the tables' rules (finite numbers, the cells of one
/// outcome whose class is the row's; an escape probability `escaped / drives` between its
/// bounds), exit 3 naming the tile's line.
#[test]
fn merges_refuse_forged_tiles() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for tile in ["0/2", "1/2"] {
        let o = roadchaos(
            d,
            &[
                "sweep",
                "--omega",
                "1:2:2",
                "--a",
                "0.01:0.1:3",
                "--time",
                "100",
                "--tile",
                tile,
                "--out",
                "s",
            ],
        );
        assert!(o.status.success(), "{o:?}");
        let o = roadchaos(
            d,
            &[
                "escape-map",
                "--classes",
                "A,E",
                "--speed",
                "10:30:2",
                "--seeds",
                "3",
                "--length",
                "50",
                "--tile",
                tile,
                "--out",
                "m",
            ],
        );
        assert!(o.status.success(), "{o:?}");
    }
    // row 2 of tile 0 (line 3), cell k replaced, the sidecar's digest recomputed
    let forge = |folder: &str, k: usize, value: &str| -> Vec<u8> {
        let csv = d.join(folder).join("tile-0000-of-0002.csv");
        let original = std::fs::read(&csv).unwrap();
        let text = String::from_utf8(original.clone()).unwrap();
        let mut lines: Vec<String> = text.lines().map(String::from).collect();
        let mut cells: Vec<String> = lines[2].split(',').map(String::from).collect();
        cells[k] = value.into();
        lines[2] = cells.join(",");
        let forged = lines.join("\n") + "\n";
        std::fs::write(&csv, &forged).unwrap();
        let side = csv.with_extension("json");
        let mut v: serde_json::Value =
            serde_json::from_slice(&std::fs::read(&side).unwrap()).unwrap();
        v["csv_sha256"] = serde_json::json!(roadchaos_files::sha256_hex(forged.as_bytes()));
        std::fs::write(&side, v.to_string()).unwrap();
        original
    };
    let restore = |folder: &str, original: &[u8]| {
        let csv = d.join(folder).join("tile-0000-of-0002.csv");
        std::fs::write(&csv, original).unwrap();
        let side = csv.with_extension("json");
        let mut v: serde_json::Value =
            serde_json::from_slice(&std::fs::read(&side).unwrap()).unwrap();
        v["csv_sha256"] = serde_json::json!(roadchaos_files::sha256_hex(original));
        std::fs::write(&side, v.to_string()).unwrap();
    };
    for (folder, merge, k, value, text) in [
        (
            "s",
            "sweep-merge",
            5,
            "NaN",
            "lyapunov \"NaN\" is not a finite number",
        ),
        (
            "s",
            "sweep-merge",
            4,
            "-5.0e0",
            "its cells are those of no outcome",
        ),
        ("s", "sweep-merge", 2, "chaotic", "class \"chaotic\""),
        (
            "s",
            "sweep-merge",
            3,
            "2",
            "class \"periodic\" (code \"2\")",
        ),
        (
            "m",
            "escape-map-merge",
            6,
            "7.5e-1",
            "escape probability 0.75",
        ),
        (
            "m",
            "escape-map-merge",
            9,
            "inf",
            "is not a finite number >= 0",
        ),
        (
            "m",
            "escape-map-merge",
            3,
            "-1",
            "road velocity rms [m/s] \"-1\"",
        ),
    ] {
        let original = forge(folder, k, value);
        let o = roadchaos(d, &[merge, folder, "2"]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(
            o.status.code(),
            Some(3),
            "{folder} cell {k} = {value}: {err}"
        );
        assert!(
            err.contains("line 3") && err.contains(text),
            "{folder} cell {k} = {value}: {err}"
        );
        restore(folder, &original);
    }
    assert!(roadchaos(d, &["sweep-merge", "s", "2"]).status.success());
    assert!(
        roadchaos(d, &["escape-map-merge", "m", "2"])
            .status
            .success()
    );
}

/// G: the hidden staged copies a run killed while writing left (`.NAME.*.tmp` beside its
/// outputs) are removed by the rerun, which leaves the folder as an uninterrupted run does.
#[test]
fn a_rerun_removes_what_a_killed_run_left() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let ride = || roadchaos(d, &["ride", "--class", "B", "--length", "50", "--out", "r"]);
    assert!(ride().status.success());
    let clean: Vec<_> = std::fs::read_dir(d.join("r"))
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    for stale in [
        ".response.csv.a1b2c3.tmp",
        ".road.csv.x9y8z7.tmp",
        ".road.json.q1w2e3.tmp",
    ] {
        std::fs::write(d.join("r").join(stale), vec![0u8; 4096]).unwrap();
    }
    std::fs::write(d.join("r/.unrelated.tmp"), b"kept").unwrap();
    assert!(ride().status.success());
    let mut after: Vec<_> = std::fs::read_dir(d.join("r"))
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    after.retain(|n| n != ".unrelated.tmp");
    let (mut a, mut c) = (after, clean);
    a.sort();
    c.sort();
    assert_eq!(a, c);
}

/// A table named without an extension gets its sidecar beside it (the staged copy of `s.json`
/// is not taken for a stale copy of `s`), and a sweep whose `--time` is shorter than the
/// classification's 200 forcing periods says that those points run longer.
#[test]
fn a_table_without_extension_and_a_short_sweep_time() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let o = roadchaos(d, &["simulate", "--duration", "1", "--out", "s"]);
    assert!(o.status.success(), "{o:?}");
    assert!(d.join("s").is_file() && d.join("s.json").is_file());
    let o = roadchaos(
        d,
        &[
            "sweep",
            "--omega",
            "1:2:2",
            "--a",
            "0.01:0.1:2",
            "--time",
            "1",
            "--out",
            "w",
        ],
    );
    assert!(o.status.success(), "{o:?}");
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("--time 1 is shorter than 200 forcing periods"),
        "{err}"
    );
}
