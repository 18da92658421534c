//! A grid mapped in tiles of rows ([`attractor_rows`]) and assembled ([`assemble_basin`]) is
//! the grid mapped whole ([`attractor_basin`]), label for label and point for point: on the
//! twin well's two orbits with escape, and on its chaotic set (aperiodic sets joined across
//! rows).

use roadchaos_escape::problems::DuffingTwinWell;
use roadchaos_escape::{
    AttractorKind, ExperimentError, Label, Mapping, Progress, assemble_basin, attractor_basin,
    attractor_rows,
};

use crate::common::axis;

/// The basins of `osc` on `q0 × p0` from `tiles` tiles of rows, each mapped alone.
fn tiled(
    osc: &DuffingTwinWell,
    (omega, a): (f64, f64),
    (q0, p0): (&[f64], &[f64]),
    m: &Mapping,
    tiles: usize,
) -> roadchaos_escape::AttractorBasin<2> {
    let mut rows = Vec::new();
    for i in 0..tiles {
        let part = &q0[q0.len() * i / tiles..q0.len() * (i + 1) / tiles];
        rows.extend(attractor_rows(osc, omega, a, part, p0, m, &Progress::new()).unwrap());
    }
    assemble_basin(osc, omega, a, (q0, p0), rows, m, &Progress::new()).unwrap()
}

#[test]
fn tiles_of_rows_assemble_into_the_whole_grid() {
    let (q0, p0) = (axis(-1.8, 1.8, 9), axis(-1.2, 1.2, 7));
    let m = Mapping::default();
    let cases = [
        // two orbits, escape beyond |x| = 1.6 from the grid's fast corners
        (
            DuffingTwinWell {
                damping: 0.25,
                bound: 1.6,
            },
            0.12,
        ),
        // one chaotic set over both wells
        (
            DuffingTwinWell {
                damping: 0.25,
                bound: 10.0,
            },
            0.3,
        ),
    ];
    for (osc, a) in cases {
        let whole = attractor_basin(&osc, 1.2, a, &q0, &p0, &m, &Progress::new()).unwrap();
        let kinds: Vec<AttractorKind> = whole.attractors.iter().map(|at| at.kind).collect();
        let escaped = whole
            .labels
            .iter()
            .filter(|l| matches!(l, Label::Escaped(_)))
            .count();
        if a < 0.2 {
            assert_eq!(kinds, [AttractorKind::Periodic(1); 2], "{kinds:?}");
            assert!(escaped > 0);
        } else {
            assert_eq!(kinds, [AttractorKind::Aperiodic], "{kinds:?}");
        }
        for tiles in [1, 2, 4, 9] {
            let t = tiled(&osc, (1.2, a), (&q0, &p0), &m, tiles);
            assert_eq!(t, whole, "a = {a}, {tiles} tiles");
        }
    }
}

#[test]
fn rows_of_another_grid_are_refused() {
    let osc = DuffingTwinWell {
        damping: 0.25,
        bound: 10.0,
    };
    let (q0, p0) = (axis(-1.8, 1.8, 3), axis(-1.2, 1.2, 4));
    let m = Mapping::default();
    let rows = attractor_rows(&osc, 1.2, 0.12, &q0, &p0, &m, &Progress::new()).unwrap();
    let fewer = rows[..2].to_vec();
    let short = axis(-1.2, 1.2, 3);
    for (rows, p0) in [(fewer, &p0), (rows, &short)] {
        let e = assemble_basin(&osc, 1.2, 0.12, (&q0, p0), rows, &m, &Progress::new());
        assert!(
            matches!(e, Err(ExperimentError::DoesNotFit { name: "rows", .. })),
            "{e:?}"
        );
    }
}
