//! Basin fractions along a path of forcings (`fractions_along`): the forced linear oscillator's
//! one attractor dies exactly where its closed-form response reaches the bound; the twin well's
//! two attractors keep their wells as the forcing grows from zero; shares always add up.

use roadchaos_escape::problems::{DuffingTwinWell, ForcedLinear};
use roadchaos_escape::{FractionsAlong, Mapping, Progress, fractions_along};

use crate::common::axis;

/// Every forcing's shares (its tracks' and the escaped cells') add up to one.
fn shares_add_up<const N: usize>(f: &FractionsAlong<N>) {
    for i in 0..f.forcings.len() {
        let total: f64 = f
            .tracks
            .iter()
            .filter_map(|t| t.states[i].as_ref())
            .map(|s| s.fraction)
            .sum::<f64>()
            + f.escaped[i];
        assert!((total - 1.0).abs() < 1e-12, "at {i}: {total}");
    }
}

/// `x'' + 0.2 x' + x = a cos t` escaping at |x| = 1: its orbit of amplitude a/0.2 is the one
/// attractor while a < 0.2 and none is after (every cell escapes).
#[test]
fn the_linear_orbit_dies_where_its_amplitude_reaches_the_bound() {
    let osc = ForcedLinear {
        damping: 0.2,
        bound: 1.0,
    };
    let path: Vec<(f64, f64)> = (0..8).map(|k| (1.0, 0.1 + 0.03 * f64::from(k))).collect();
    let (q0, p0) = (axis(-0.5, 0.5, 12), axis(-0.5, 0.5, 12));
    let progress = Progress::new();
    let f = fractions_along(
        &osc,
        &path,
        &q0,
        &p0,
        &Mapping::default(),
        f64::INFINITY,
        &progress,
    )
    .unwrap();
    // the whole path's cells and rest states counted from the start, every one done
    assert_eq!(progress.get(), (8 * 145, 8 * 145));
    let dies = path
        .iter()
        .position(|&(w, a)| osc.response_amplitude(w, a) > osc.bound)
        .unwrap();
    assert_eq!(f.tracks.len(), 1, "{:?}", f.tracks);
    assert_eq!((f.tracks[0].born, f.tracks[0].died), (0, Some(dies)));
    // the rest state reaches the orbit while there is one, then escapes
    let rest: Vec<Option<usize>> = (0..8).map(|i| (i < dies).then_some(0)).collect();
    assert_eq!(f.from_rest, rest);
    for (i, &(w, a)) in path.iter().enumerate().take(dies) {
        let s = f.tracks[0].states[i].as_ref().unwrap();
        let r = s.points[0][0].hypot(s.points[0][1] / w);
        assert!(
            (r - osc.response_amplitude(w, a)).abs() < 1e-5,
            "{r} at a = {a}"
        );
    }
    assert!(
        f.escaped[dies..]
            .iter()
            .all(|&e| e.to_bits() == 1f64.to_bits()),
        "{:?}",
        f.escaped
    );
    shares_add_up(&f);
}

/// The twin well from a = 0 (two wells' bottoms, half the mirrored grid each) to a = 0.1 at
/// ω = 1.2: two tracks all the way, each staying in its own well, no births or deaths.
#[test]
fn the_twin_wells_attractors_keep_their_wells() {
    let twin = DuffingTwinWell {
        damping: 0.25,
        bound: 10.0,
    };
    let path: Vec<(f64, f64)> = (0..=4).map(|k| (1.2, 0.025 * f64::from(k))).collect();
    let half = |h: f64| -> Vec<f64> {
        (0..24)
            .map(|k| -h + h * (2 * k + 1) as f64 / 24.0)
            .collect()
    };
    let f = fractions_along(
        &twin,
        &path,
        &half(1.8),
        &half(1.2),
        &Mapping::default(),
        f64::INFINITY,
        &Progress::new(),
    )
    .unwrap();
    assert_eq!(f.tracks.len(), 2, "{:?}", f.tracks);
    for t in &f.tracks {
        assert_eq!((t.born, t.died), (0, None));
        let side = t.states[0].as_ref().unwrap().points[0][0] > 0.0;
        assert!(t.states.iter().all(|s| {
            let s = s.as_ref().unwrap();
            s.points.iter().all(|p| (p[0] > 0.0) == side)
        }));
    }
    let at0: Vec<f64> = f
        .tracks
        .iter()
        .map(|t| t.states[0].as_ref().unwrap().fraction)
        .collect();
    assert_eq!(at0, vec![0.5, 0.5]);
    shares_add_up(&f);
    let near = fractions_along(
        &twin,
        &path,
        &half(1.8),
        &half(1.2),
        &Mapping::default(),
        1e-3,
        &Progress::new(),
    )
    .unwrap();
    assert!(
        near.tracks.len() > 2,
        "a match distance below the orbits' drift breaks the tracks: {:?}",
        near.tracks.len()
    );
}
