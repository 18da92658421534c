//! Derivatives: the rules against central differences (Richardson-extrapolated) at random
//! points, and closed forms exactly.

use proptest::prelude::*;
use roadchaos_expr::{Graph, derivative, parse};

/// Expressions over x, y with every function and operator; `kinks` ones have a corner or a
/// jump where x = y or at 0.
const SMOOTH: &[&str] = &[
    "sin(x)*y^3 - exp(-x*y)/(1 + x^2)",
    "tanh(x) + sinh(y)*cosh(x)",
    "sqrt(1 + x^2)*ln(2 + y^2)",
    "(1.5 + x^2)^y",
    "tan(x/3) - cos(y)^-2",
    "(x + y)^2 / (3 + y^2) - 2^x",
    "x^0.5 * 0 + x*1 + 0 + y^1 - -x",
    "pi*x - x/pi",
];
const KINKS: &[&str] = &[
    "abs(x - 0.3)*min(x, y) + max(x^2, y)",
    "if(x < y, x*y, x^3) + if(x >= 0, y, -y)",
];

/// `(f(h) − f(−h))/2h` extrapolated from h and h/2 (error O(h⁴)).
fn central(f: impl Fn(f64) -> f64, h: f64) -> f64 {
    let d = |h: f64| (f(h) - f(-h)) / (2.0 * h);
    (4.0 * d(h / 2.0) - d(h)) / 3.0
}

fn check(text: &str, x: f64, y: f64) {
    let mut g = Graph::new();
    let e = parse(text, &["x", "y"], &mut g).unwrap();
    for var in 0..2u32 {
        let d = derivative(&mut g, e, var);
        let exact = g.eval(d, &[x, y]);
        let at = |h: f64| {
            let mut p = [x, y];
            p[var as usize] += h;
            g.eval(e, &p)
        };
        let approx = central(at, 1e-3);
        let scale = exact.abs().max(1.0);
        assert!(
            (exact - approx).abs() <= 1e-7 * scale,
            "d({text})/d{} at ({x}, {y}): {exact} against {approx}",
            ["x", "y"][var as usize]
        );
    }
}

proptest! {
    #[test]
    fn rules_match_central_differences(x in 0.1f64..1.2, y in -1.0f64..1.0) {
        for text in SMOOTH {
            check(text, x, y);
        }
        // away from the corners and jumps
        if (x - y).abs() > 0.01 && (x - 0.3).abs() > 0.01 && (x * x - y).abs() > 0.01 {
            for text in KINKS {
                check(text, x, y);
            }
        }
    }
}

#[test]
fn closed_forms_exactly() {
    let mut g = Graph::new();
    let x = g.var(0);
    for n in [-3, 2, 5] {
        let p = g.powi(x, n);
        let d = derivative(&mut g, p, 0);
        let v = std::hint::black_box(1.7f64);
        assert_eq!(
            g.eval(d, &[v]).to_bits(),
            (f64::from(n) * v.powi(std::hint::black_box(n - 1))).to_bits()
        );
    }
    let s = parse("sin(x)", &["x"], &mut g).unwrap();
    let d = derivative(&mut g, s, 0);
    assert_eq!(g.eval(d, &[0.4]).to_bits(), 0.4f64.cos().to_bits());
    // d/dx exp(x) is the same node
    let e = parse("exp(x)", &["x"], &mut g).unwrap();
    assert_eq!(derivative(&mut g, e, 0), e);
    // a variable absent from an expression has the derivative 0, a constant node
    let d = derivative(&mut g, s, 1);
    assert_eq!(g.constant(d), Some(0.0));
}

#[test]
fn equal_subexpressions_are_one_node_and_neutral_elements_go() {
    let mut g = Graph::new();
    let a = parse("sin(x) + sin(x)", &["x"], &mut g).unwrap();
    let n = g.nodes().len();
    let b = parse("sin(x)", &["x"], &mut g).unwrap();
    assert_eq!(g.nodes().len(), n, "sin(x) made again");
    assert!(g.depends_on(a, 0) && !g.depends_on(b, 1));
    let one = parse("x*1 + 0", &["x"], &mut g).unwrap();
    assert_eq!(one, g.var(0));
    let folded = parse("2*3 + sin(0)", &[], &mut g).unwrap();
    assert_eq!(g.constant(folded), Some(6.0));
}

#[test]
fn a_copy_with_parameters_as_constants_folds_them() {
    let mut g = Graph::new();
    let e = parse("-beta*v - x + x^2 + 0*beta", &["x", "v", "beta"], &mut g).unwrap();
    let mut h = Graph::new();
    let roots = g.copy_into(&[e], &mut h, &mut |h, v| match v {
        2 => h.num(0.25),
        v => h.var(v),
    });
    for (x, v) in [(0.3, -1.0), (1.5, 2.0)] {
        assert_eq!(
            h.eval(roots[0], &[x, v]).to_bits(),
            g.eval(e, &[x, v, 0.25]).to_bits()
        );
    }
    // -0.25 folded, beta gone
    assert!(!h.depends_on(roots[0], 2));
    assert!(h.nodes().len() < g.nodes().len());
}
