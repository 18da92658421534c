//! The minimal fatal shock of the Duffing twin well `x'' + δ x' − x + x³ = a sin ωt`, a
//! two-dimensional system whose label grid at phase 0 is its whole stroboscopic plane: the
//! kick found by rays and bisection against the nearest cell of another label, and, unforced,
//! against the energy it must lift the state over the barrier with.

use roadchaos_escape::{
    AttractorBasin, Label, Mapping, Progress, ShockSearch, attractor_basin, minimal_fatal_shock,
};

use crate::common::{TWIN, axis};

/// The distance from the attractor's points to the nearest cell centre of another label.
fn nearest_other_cell(b: &AttractorBasin<2>, k: usize) -> f64 {
    let cols = b.p0.len();
    b.attractors[k]
        .points
        .iter()
        .flat_map(|p| {
            b.labels
                .iter()
                .enumerate()
                .filter(|(_, l)| **l != Label::Attractor(k as u32))
                .map(move |(c, _)| (b.q0[c / cols] - p[0]).hypot(b.p0[c % cols] - p[1]))
        })
        .fold(f64::INFINITY, f64::min)
}

fn check_against_the_grid(omega: f64, a: f64) -> Vec<f64> {
    let (q0, p0) = (axis(-2.0, 2.0, 160), axis(-1.6, 1.6, 128));
    let cell = (q0[1] - q0[0]).hypot(p0[1] - p0[0]);
    let m = Mapping::default();
    let b = attractor_basin(&TWIN, omega, a, &q0, &p0, &m, &Progress::new()).unwrap();
    let search = ShockSearch {
        largest: 1.5,
        ..ShockSearch::default()
    };
    (0..b.attractors.len())
        .map(|k| {
            let s = minimal_fatal_shock(&TWIN, &b, k, &search, &Progress::new())
                .unwrap()
                .expect("a kick of 1.5 leaves every basin here");
            let grid = nearest_other_cell(&b, k);
            // a boundary lies between the nearest other cell and a cell of its own label
            assert!(
                (s.size - grid).abs() <= cell,
                "attractor {k} at ({omega}, {a}): shock {s:?}, grid {grid}, cell {cell}"
            );
            assert_ne!(s.to, Some(Label::Attractor(k as u32)));
            assert!(b.attractors[k].points.contains(&s.from));
            assert!((s.kick.0.hypot(s.kick.1) - s.size).abs() < 1e-12);
            s.size
        })
        .collect()
}

/// Unforced, the two well bottoms (±1, 0): leaving one needs the energy
/// `v²/2 − x²/2 + x⁴/4` lifted from −1/4 over the saddle's 0, damping only takes it away, so
/// the shock is larger than the smallest kick that lifts it there: √2 − 1, outward to the
/// wall's point as high as the saddle.
#[test]
fn unforced_shocks_exceed_the_barrier_and_match_the_grid() {
    let sizes = check_against_the_grid(1.0, 0.0);
    let energy = |x: f64, v: f64| 0.5 * v * v - 0.5 * x * x + 0.25 * x.powi(4);
    let lift = (0..3600)
        .map(|j| {
            let th = std::f64::consts::TAU * f64::from(j) / 3600.0;
            (1..20_000)
                .map(|i| f64::from(i) * 1e-4)
                .find(|r| energy(1.0 + r * th.cos(), r * th.sin()) >= 0.0)
                .unwrap_or(f64::INFINITY)
        })
        .fold(f64::INFINITY, f64::min);
    assert!((lift - (2f64.sqrt() - 1.0)).abs() < 1e-3, "{lift}");
    assert_eq!(sizes.len(), 2);
    assert!(
        (sizes[0] - sizes[1]).abs() < 1e-6,
        "mirrored wells: {sizes:?}"
    );
    assert!(sizes.iter().all(|&s| s > lift), "{sizes:?} against {lift}");
}

/// Forced, with several attractors: every one's shock within a cell of the grid's.
#[test]
fn forced_shocks_match_the_grid() {
    let sizes = check_against_the_grid(1.2, 0.12);
    assert!(sizes.len() >= 2, "{sizes:?}");
}
