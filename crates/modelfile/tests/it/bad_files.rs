//! Bad model files: each a clear error at the file's line and column, never a panic; random
//! text and random edits of a good file never panic the reader.

use proptest::prelude::*;
use roadchaos_modelfile::{FileOscillator, ModelFile};

const GOOD: &str = r#"name = "Duffing twin well"
rest = [1, 0]
[parameters]
delta = 0.25
[[state]]
name = "x"
rate = "v"
[[state]]
name = "v"
rate = "-delta*v + x - x^3 + a*sin(omega*t)"
[escape]
margin = "-x - 0.5"
[well]
margin = "max(-x, v^2/2 - x^2/2 + x^4/4)"
[melnikov]
potential = "-x^2/2 + x^4/4"
damping = "delta"
"#;

/// `GOOD` with `from` replaced by `to` (once), read: the error's line, column and message.
fn error_of(from: &str, to: &str) -> (usize, usize, String) {
    assert!(GOOD.contains(from), "{from}");
    let text = GOOD.replacen(from, to, 1);
    let e = ModelFile::parse(&text).expect_err(&text);
    (e.line, e.column, e.message)
}

#[test]
fn the_good_file_reads() {
    let file = ModelFile::parse(GOOD).unwrap();
    assert_eq!(file.dimension(), 2);
    assert_eq!(file.parameters(), &[("delta".to_string(), 0.25)]);
    let osc: FileOscillator<2, 4> = FileOscillator::new(&file, &[]).unwrap();
    use roadchaos_escape::Oscillator;
    assert!(osc.in_well(1.0, 0.0) && !osc.in_well(-0.1, 0.0) && osc.escaped(&[-0.6, 0.0]));
    let wrong = FileOscillator::<4, 8>::new(&file, &[]).unwrap_err();
    assert!(wrong.message.contains("2 states, not 4"));
    let unknown = FileOscillator::<2, 4>::new(&file, &[("dleta", 0.1)]).unwrap_err();
    assert!(
        unknown
            .message
            .contains("no parameter \"dleta\" (its parameters: delta)")
    );
}

#[test]
fn every_fault_is_named_at_its_place() {
    let cases: &[(&str, &str, (usize, usize), &str)] = &[
        ("rate = \"v\"", "rate = \"v", (7, 10), "string"),
        (
            "x - x^3",
            "x - xx^3",
            (10, 24),
            "unknown name \"xx\" (did you mean \"x\"?)",
        ),
        (
            "-delta*v",
            "-dleta*v",
            (10, 10),
            "unknown name \"dleta\" (did you mean \"delta\"?)",
        ),
        ("rate = \"v\"\n", "", (5, 1), "missing field `rate`"),
        (
            "name = \"v\"",
            "name = \"x\"",
            (9, 8),
            "state name \"x\" is taken",
        ),
        (
            "name = \"v\"",
            "name = \"omega\"",
            (9, 8),
            "is the forcing's",
        ),
        ("name = \"v\"", "name = \"sin\"", (9, 8), "is a function's"),
        ("delta = 0.25", "delta = inf", (4, 9), "not finite"),
        ("delta = 0.25", "delta = nan", (4, 9), "not finite"),
        (
            "rate = \"v\"",
            "rate = \"v/(x - 1)\"",
            (7, 9),
            "the rate of x is NaN at the rest state",
        ),
        (
            "margin = \"-x - 0.5\"",
            "margin = \"x - 0.5\"",
            (12, 11),
            "the escape margin is 0.5 at the rest state",
        ),
        (
            "margin = \"-x - 0.5\"",
            "margin = \"-x - 0.5 + 0.001*sin(t)\"",
            (12, 11),
            "not of t",
        ),
        (
            "rest = [1, 0]",
            "rest = [1, 0, 0]",
            (2, 8),
            "rest has 3 values, the model 2 states",
        ),
        (
            "rest = [1, 0]",
            "rest = [2, 0]",
            (14, 11),
            "the well's margin is",
        ),
        ("[escape]", "[escap]", (11, 2), "unknown field `escap`"),
        (
            "potential = \"-x^2/2 + x^4/4\"",
            "potential = \"-x^2/2 + x^4/4 + v\"",
            (16, 14),
            "the potential is a function of x (the well coordinate), not of v",
        ),
        (
            "potential = \"-x^2/2 + x^4/4\"",
            "potential = \"x^2/2\"",
            (16, 14),
            "the Melnikov criterion needs a separatrix: the potential has no barrier",
        ),
        (
            "damping = \"delta\"",
            "damping = \"delta*x\"",
            (17, 12),
            "the damping is a number of the parameters, not of x",
        ),
        (
            "damping = \"delta\"",
            "damping = \"delta/0\"",
            (17, 12),
            "the damping is inf",
        ),
        (
            "damping = \"delta\"",
            "damping = \"delta\"\nforcing = \"omega*t\"",
            (18, 12),
            "the forcing's amplitude is a function of omega and the parameters, not of t",
        ),
        (
            "damping = \"delta\"",
            "dampng = \"delta\"",
            (17, 1),
            "unknown field `dampng`",
        ),
        (
            "margin = \"-x - 0.5\"",
            "margin = \"if(x < 0.2, 1 - x, -x - 0.5)\"",
            (12, 11),
            "the escape margin is not continuous: it jumps from",
        ),
        (
            "damping = \"delta\"",
            "damping = \"delta\"\n[basin]\nstate = [\"1\"]",
            (19, 9),
            "the basin's state has 1 expressions, the model 0 states after the first two",
        ),
        (
            "name = \"Duffing twin well\"",
            "nme = 1",
            (1, 1),
            "unknown field `nme`",
        ),
    ];
    let mut failures = Vec::new();
    for (from, to, (line, column), message) in cases {
        let (l, c, m) = error_of(from, to);
        if (l, c) != (*line, *column) || !m.contains(message) {
            failures.push(format!("{from:?} -> {to:?}: line {l}, column {c}: {m}"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn size_and_nesting_are_bounded() {
    let deep = format!("rate = \"{}v{}\"", "(".repeat(10_000), ")".repeat(10_000));
    let (l, _, m) = error_of("rate = \"v\"", &deep);
    assert_eq!(l, 7);
    assert!(m.contains("nested more than 200 deep"), "{m}");
    let big = format!("{GOOD}# {}\n", "x".repeat(10 << 20));
    let e = ModelFile::parse(&big).unwrap_err();
    assert!(e.message.contains("more than 1048576"), "{e}");
    let one = GOOD.replacen("[[state]]\nname = \"v\"", "[[stat]]\nname = \"v\"", 1);
    assert!(ModelFile::parse(&one).is_err());
}

proptest! {
    #[test]
    fn random_text_never_panics(text in "\\PC{0,200}") {
        let _ = ModelFile::parse(&text);
    }

    #[test]
    fn random_edits_of_a_good_file_never_panic(at in 0usize..400, cut in 0usize..8, with in "[a-z0-9 =\\[\\]\"().,*+^/-]{0,6}") {
        let mut text: Vec<char> = GOOD.chars().collect();
        let at = at.min(text.len());
        let end = (at + cut).min(text.len());
        text.splice(at..end, with.chars());
        let text: String = text.into_iter().collect();
        if let Ok(file) = ModelFile::parse(&text) {
            let _ = FileOscillator::<2, 4>::new(&file, &[]);
        }
    }
}

#[test]
fn names_are_made_once_however_many_oscillators() {
    use roadchaos_escape::Oscillator;
    let file = ModelFile::parse(GOOD).unwrap();
    let a: FileOscillator<2, 4> = FileOscillator::new(&file, &[]).unwrap();
    let b: FileOscillator<2, 4> = FileOscillator::new(&file, &[("delta", 0.5)]).unwrap();
    assert_eq!(a.component_names(), ["x", "v"]);
    assert!(std::ptr::eq(a.component_names()[0], b.component_names()[0]));
}

#[test]
fn the_basins_start_reads_what_it_may() {
    // a third state: its basin start may read omega, a and the cell's (x, v), not t
    let three = GOOD
        .replace(
            "[escape]",
            "[[state]]\nname = \"z\"\nrate = \"-z\"\n[escape]",
        )
        .replace("rest = [1, 0]", "rest = [1, 0, 0]");
    let with = |start: &str| format!("{three}[basin]\nstate = [\"{start}\"]\n");
    let file = ModelFile::parse(&with("a*cos(omega) + x")).unwrap();
    let osc: FileOscillator<3, 6> = FileOscillator::new(&file, &[]).unwrap();
    use roadchaos_escape::Oscillator;
    let s = osc.basin_state(2.0, 0.5, 1.2, 0.1);
    assert_eq!(s[..2], [1.2, 0.1]);
    assert!((s[2] - (0.5 * 2f64.cos() + 1.2)).abs() < 1e-15);
    let e = ModelFile::parse(&with("sin(t)")).unwrap_err();
    assert!(e.message.contains("not of t"), "{e}");
    let e = ModelFile::parse(&with("z")).unwrap_err();
    assert!(e.message.contains("not of z"), "{e}");
    let e = ModelFile::parse(&with("1/(a - 0)")).unwrap_err();
    assert!(
        e.message
            .contains("the basin's start of z is inf at the rest state"),
        "{e}"
    );
}

#[test]
fn a_continuous_piecewise_margin_reads() {
    // both branches agree where the condition switches (x = -0.5): continuous, accepted
    let piecewise = GOOD.replace(
        "margin = \"-x - 0.5\"",
        "margin = \"if(x < -0.5, (-x - 0.5)^2, -x - 0.5)\"",
    );
    ModelFile::parse(&piecewise).unwrap();
}
