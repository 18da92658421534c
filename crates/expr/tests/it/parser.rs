//! The parser's errors name the line and column and what is wrong; its limits hold; random
//! text never panics it.

use proptest::prelude::*;
use roadchaos_expr::{Graph, MAX_DEPTH, parse};

fn error(text: &str) -> (usize, usize, String) {
    let mut g = Graph::new();
    let e = parse(text, &["x", "v", "delta"], &mut g).unwrap_err();
    (e.line, e.column, e.message)
}

#[test]
fn errors_name_the_place_and_the_fault() {
    let (l, c, _) = error("x +* v");
    assert_eq!((l, c), (1, 4));
    let (l, c, m) = error("x +\n  dleta * v");
    assert_eq!((l, c), (2, 3));
    assert!(
        m.contains("unknown name \"dleta\" (did you mean \"delta\"?)"),
        "{m}"
    );
    assert!(error("sin + x").2.contains("\"sin\" is a function"));
    assert!(error("sinn(x)").2.contains("did you mean \"sin\""));
    assert!(error("min(x)").2.contains("min takes 2 arguments, got 1"));
    assert!(error("if(x, 1, 2)").2.contains("needs a comparison"));
    assert!(error("1e400 * x").2.contains("not a finite number"));
    assert!(error("(x + v").2.contains("expected \")\""));
    assert!(error("x v").2.contains("after the expression"));
    assert!(error("").2.contains("expected a number"));
    assert!(error("x # v").2.contains("unexpected character '#'"));
    assert_eq!(error("ω * x").2, "unknown name \"ω\"");
}

#[test]
fn nesting_and_size_are_bounded() {
    for deep in [
        format!("{}x{}", "(".repeat(10_000), ")".repeat(10_000)),
        format!("{}x", "-".repeat(10_000)),
        format!("{}x{}", "sin(".repeat(10_000), ")".repeat(10_000)),
        format!("x{}", "^x".repeat(10_000)),
    ] {
        let (_, _, m) = error(&deep);
        assert!(
            m.contains(&format!("nested more than {MAX_DEPTH} deep")),
            "{m}"
        );
    }
    let ok = format!(
        "{}x{}",
        "(".repeat(MAX_DEPTH - 1),
        ")".repeat(MAX_DEPTH - 1)
    );
    assert!(parse(&ok, &["x"], &mut Graph::new()).is_ok());
    let big = "x + ".repeat(300_000) + "x";
    assert!(error(&big).2.contains("more than 1048576"));
    // a long flat sum is not deep
    let long = "x + ".repeat(50_000) + "x";
    assert!(parse(&long, &["x"], &mut Graph::new()).is_ok());
}

proptest! {
    #[test]
    fn random_text_never_panics(text in "\\PC{0,60}") {
        let _ = parse(&text, &["x", "v"], &mut Graph::new());
    }

    #[test]
    fn expression_like_text_never_panics(text in "[xv0-9.e+*/^()<>=, -]{0,40}|(sin|if|min|max|pi|x|\\(|\\)|,|<|\\^|-|1e9|\\.5){0,30}") {
        let mut g = Graph::new();
        if let Ok(e) = parse(&text, &["x", "v"], &mut g) {
            let _ = g.eval(e, &[0.5, -0.25]);
        }
    }
}
