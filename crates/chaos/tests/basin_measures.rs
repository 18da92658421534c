//! Basin fractions and entropy against a second implementation from the definitions (Daza et
//! al., Sci. Rep. 6, 31416, 2016), and the ln 2 criterion on boundaries of known kind.

use std::collections::HashMap;

use proptest::prelude::*;
use roadchaos_chaos::{basin_entropy, basin_fractions};

/// S_b and S_bb from the definitions: each box's labels counted in a map, its entropy by
/// p ln p summed over the labels present.
fn by_definition(codes: &[usize], rows: usize, cols: usize, side: usize) -> (f64, f64, usize) {
    let mut boxes: HashMap<(usize, usize), HashMap<usize, usize>> = HashMap::new();
    for r in 0..(rows / side) * side {
        for c in 0..(cols / side) * side {
            *boxes
                .entry((r / side, c / side))
                .or_default()
                .entry(codes[r * cols + c])
                .or_default() += 1;
        }
    }
    let entropies: Vec<(f64, bool)> = boxes
        .values()
        .map(|m| {
            let n: usize = m.values().sum();
            let s = m
                .values()
                .map(|&k| {
                    let p = k as f64 / n as f64;
                    -p * p.ln()
                })
                .sum::<f64>();
            (s, m.len() > 1)
        })
        .collect();
    let sb = entropies.iter().map(|e| e.0).sum::<f64>() / entropies.len() as f64;
    let on: Vec<f64> = entropies.iter().filter(|e| e.1).map(|e| e.0).collect();
    let sbb = if on.is_empty() {
        0.0
    } else {
        on.iter().sum::<f64>() / on.len() as f64
    };
    (sb, sbb, on.len())
}

proptest! {
    #[test]
    fn entropy_equals_the_definition(
        rows in 2usize..30, cols in 2usize..30, side in 1usize..6, labels in 1usize..5,
        seed in any::<u64>(),
    ) {
        prop_assume!(side <= rows && side <= cols);
        let mut x = seed | 1;
        let codes: Vec<usize> = (0..rows * cols)
            .map(|_| {
                x ^= x << 13;
                x ^= x >> 7;
                x ^= x << 17;
                (x % labels as u64) as usize
            })
            .collect();
        let s = basin_entropy(&codes, rows, cols, side).unwrap();
        let (sb, sbb, nb) = by_definition(&codes, rows, cols, side);
        prop_assert!((s.entropy - sb).abs() < 1e-12);
        prop_assert!((s.boundary_entropy - sbb).abs() < 1e-12);
        prop_assert_eq!(s.boundary_boxes, nb);
        prop_assert_eq!(s.boxes, (rows / side) * (cols / side));
        let f = basin_fractions(&codes, labels).unwrap();
        prop_assert!((f.iter().map(|f| f.fraction).sum::<f64>() - 1.0).abs() < 1e-12);
    }
}

#[test]
fn a_straight_boundary_is_not_fractal_and_a_mixed_one_is() {
    // a line across a 100 × 100 grid: boxes of 5 cut by it are at most ln 2 each
    let (n, side) = (100, 5);
    let line: Vec<usize> = (0..n * n).map(|k| usize::from(k / n > k % n + 3)).collect();
    let s = basin_entropy(&line, n, n, side).unwrap();
    assert!(!s.fractal_boundary() && s.boundary_entropy < std::f64::consts::LN_2);
    assert!(s.boundary_boxes >= n / side && s.boundary_boxes <= 3 * n / side);
    // three labels mixed cell by cell: every box holds all three, S_bb near ln 3
    let mixed: Vec<usize> = (0..n * n).map(|k| (k * 7 + k / n) % 3).collect();
    let s = basin_entropy(&mixed, n, n, side).unwrap();
    assert!(s.fractal_boundary());
    assert!(
        (s.boundary_entropy - 3f64.ln()).abs() < 0.01,
        "{}",
        s.boundary_entropy
    );
    // bad grids are refused
    assert!(basin_entropy(&line, n, n + 1, side).is_err());
    assert!(basin_entropy(&line, n, n, 0).is_err());
    assert!(basin_fractions(&[0, 3], 2).is_err());
}
