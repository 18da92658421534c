//! Basins from random initial states ([`sampled_basin`]): the twin well's two orbits share the
//! sample as they share a fine grid of the same rectangle, within three binomial standard
//! errors; a seed draws the same states every time; bad ranges and counts are refused.

use roadchaos_escape::{
    ExperimentError, Label, Mapping, Progress, RandomStates, attractor_basin, sampled_basin,
};

use crate::common::{TWIN, cell_centres};

#[test]
fn random_states_share_the_basins_as_a_grid_does() {
    let m = Mapping::default();
    let random = RandomStates {
        q: (-1.8, 1.8),
        p: (-1.2, 1.2),
        samples: 800,
        seed: 7,
    };
    let s = sampled_basin(&TWIN, 1.2, 0.12, &random, &m, &Progress::new()).unwrap();
    let g = attractor_basin(
        &TWIN,
        1.2,
        0.12,
        &cell_centres(-1.8, 1.8, 48),
        &cell_centres(-1.2, 1.2, 48),
        &m,
        &Progress::new(),
    )
    .unwrap();
    assert_eq!(s.attractors.len(), 2);
    assert_eq!(g.attractors.len(), 2);
    let n = s.labels.len() as f64;
    for k in 0..2 {
        // the same attractor in both: the one whose points the grid's first point meets
        let same = (0..2)
            .find(|&j| {
                s.attractors[j].points.iter().any(|p| {
                    (p[0] - g.attractors[k].points[0][0]).abs() < 1e-4
                        && (p[1] - g.attractors[k].points[0][1]).abs() < 1e-4
                })
            })
            .expect("the grid's attractor among the sample's");
        let f = s.codes().iter().filter(|&&c| c == same).count() as f64 / n;
        let fg = g.attractors[k].cells as f64 / g.labels.len() as f64;
        let se = (f * (1.0 - f) / n).sqrt();
        assert!(
            (f - fg).abs() < 3.0 * se,
            "attractor {k}: {f} against the grid's {fg} (se {se})"
        );
    }
    assert!(
        s.states
            .iter()
            .all(|&(q, p)| q.abs() <= 1.8 && p.abs() <= 1.2)
    );
    assert!(matches!(s.from_rest, Label::Attractor(_)));
}

#[test]
fn a_seed_draws_the_same_states_and_bad_requests_are_refused() {
    let r = RandomStates {
        q: (-1.0, 1.0),
        p: (0.0, 2.0),
        samples: 5,
        seed: 3,
    };
    assert_eq!(r.draw().unwrap(), r.draw().unwrap());
    assert_ne!(
        r.draw().unwrap(),
        RandomStates { seed: 4, ..r }.draw().unwrap()
    );
    for bad in [
        RandomStates { samples: 0, ..r },
        RandomStates {
            q: (1.0, -1.0),
            ..r
        },
        RandomStates {
            p: (0.0, f64::NAN),
            ..r
        },
    ] {
        let e = sampled_basin(
            &TWIN,
            1.2,
            0.12,
            &bad,
            &Mapping::default(),
            &Progress::new(),
        );
        assert!(
            matches!(e, Err(ExperimentError::DoesNotFit { .. })),
            "{e:?}"
        );
    }
}
