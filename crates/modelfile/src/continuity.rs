//! The escape margin must be continuous (the integrators locate its zero as an event): every
//! `if` in it is probed where its condition switches, along segments between states scattered
//! around the rest state, and the margin must take the same value on both sides.

use roadchaos_expr::{Graph, Node, NodeId, children};

/// Where a margin jumps: the state beside the switch and the values on either side.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Jump {
    pub state: Vec<f64>,
    pub below: f64,
    pub above: f64,
}

/// The probe's points per scale and its scales (times `1 + max |rest|`).
const POINTS: usize = 64;
const SCALES: [f64; 3] = [0.1, 1.0, 10.0];

/// The first jump of the margin `margin` of `g` (its variables `t`, `omega`, `a`, then the
/// state) that the probe finds, or `None`: a margin without `if` is continuous by its
/// functions (min, max, abs and the smooth ones).
pub(crate) fn first_jump(g: &Graph, margin: NodeId, rest: &[f64]) -> Option<Jump> {
    let switches = conditions(g, margin);
    if switches.is_empty() {
        return None;
    }
    let n = rest.len();
    let unit = 1.0 + rest.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut seed = 0x9E37_79B9_7F4A_7C15u64;
    let mut uniform = move || {
        // xorshift64*: a fixed sequence, so the check is the same on every run
        seed ^= seed >> 12;
        seed ^= seed << 25;
        seed ^= seed >> 27;
        (seed.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    let vars = |y: &[f64]| [&[0.0, 1.0, 0.0][..], y].concat();
    for scale in SCALES {
        let points: Vec<Vec<f64>> = (0..POINTS)
            .map(|_| (0..n).map(|k| rest[k] + scale * unit * uniform()).collect())
            .collect();
        for pair in points.windows(2) {
            for &(l, r) in &switches {
                let side = |y: &[f64]| {
                    let v = vars(y);
                    g.eval(l, &v) - g.eval(r, &v)
                };
                let (mut lo, mut hi) = (pair[0].clone(), pair[1].clone());
                let (slo, shi) = (side(&lo), side(&hi));
                if !(slo.is_finite() && shi.is_finite()) || (slo < 0.0) == (shi < 0.0) {
                    continue;
                }
                for _ in 0..80 {
                    let mid: Vec<f64> = lo.iter().zip(&hi).map(|(a, b)| 0.5 * (a + b)).collect();
                    if (side(&mid) < 0.0) == (slo < 0.0) {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                let (below, above) = (g.eval(margin, &vars(&lo)), g.eval(margin, &vars(&hi)));
                if (below - above).abs() > 1e-9 * (1.0 + below.abs().max(above.abs())) {
                    return Some(Jump {
                        state: lo,
                        below,
                        above,
                    });
                }
            }
        }
    }
    None
}

/// The two sides `(l, r)` of every `if` that `root` reaches.
fn conditions(g: &Graph, root: NodeId) -> Vec<(NodeId, NodeId)> {
    let mut needed = vec![false; root.index() + 1];
    needed[root.index()] = true;
    let mut found = Vec::new();
    for k in (0..=root.index()).rev() {
        if !needed[k] {
            continue;
        }
        let node = &g.nodes()[k];
        if let Node::Select(_, [l, r, _, _]) = *node {
            found.push((l, r));
        }
        for c in children(node) {
            needed[c.index()] = true;
        }
    }
    found
}
