//! Each attractor's λ₁ (and an invariant curve's rotation number): the closed forms of the
//! forced linear oscillator (−c/2) and of the unforced twin well's bottoms (−δ/2, a focus), and
//! a positive exponent for the twin well's chaotic attractor at a = 0.3.

use roadchaos_escape::problems::ForcedLinear;
use roadchaos_escape::{
    AttractorKind, CHAOTIC_LYAPUNOV, Label, Mapping, Progress, attractor_basin,
};

use crate::common::{TWIN, axis};

#[test]
fn periodic_exponents_are_the_closed_forms() {
    let m = Mapping::default();
    let linear = ForcedLinear {
        damping: 0.2,
        bound: 1.0,
    };
    let b = attractor_basin(
        &linear,
        1.0,
        0.1,
        &axis(-0.4, 0.4, 6),
        &axis(-0.4, 0.4, 6),
        &m,
        &Progress::new(),
    )
    .unwrap();
    assert_eq!(b.attractors.len(), 1);
    let l = b.attractors[0].lyapunov.unwrap();
    assert!((l + 0.1).abs() < 1e-3, "{l}");
    // the unforced bottoms (±1, 0): x'' = −δ x' − 2 (x ∓ 1), a focus with real part −δ/2
    let half = |h: f64| -> Vec<f64> {
        (0..12)
            .map(|k| -h + h * (2 * k + 1) as f64 / 12.0)
            .collect()
    };
    let b = attractor_basin(
        &TWIN,
        1.2,
        0.0,
        &half(1.8),
        &half(1.2),
        &m,
        &Progress::new(),
    )
    .unwrap();
    assert_eq!(b.attractors.len(), 2);
    for at in &b.attractors {
        let l = at.lyapunov.unwrap();
        assert!((l + 0.125).abs() < 2e-3, "{l}");
        assert_eq!(
            at.rotation, None,
            "a periodic orbit has no rotation number here"
        );
    }
}

#[test]
fn the_chaotic_twin_well_has_a_positive_exponent() {
    let b = attractor_basin(
        &TWIN,
        1.2,
        0.3,
        &axis(-1.8, 1.8, 8),
        &axis(-1.2, 1.2, 8),
        &Mapping::default(),
        &Progress::new(),
    )
    .unwrap();
    assert_eq!(
        b.attractors.len(),
        1,
        "{:?}",
        b.attractors.iter().map(|a| a.kind).collect::<Vec<_>>()
    );
    let at = &b.attractors[0];
    assert_eq!(at.kind, AttractorKind::Aperiodic);
    let l = at.lyapunov.unwrap();
    assert!(l > CHAOTIC_LYAPUNOV, "{l}");
    assert_eq!(at.rotation, None, "a chaotic set has no rotation number");
}

/// A focus approached at a rotation number near 2/5 repeats every fifth period to the
/// tolerance long before every period: still one period-1 orbit, not a period-5 one.
#[test]
fn a_focus_near_a_resonance_is_its_fixed_point() {
    let damping: f64 = 0.002;
    let free = (1.0 - damping * damping / 4.0).sqrt();
    // the free oscillation turns 2.3953 times per forcing period: 0.3953 off 2/5 by 0.0047
    let omega = free / 2.3953;
    let linear = ForcedLinear {
        damping,
        bound: 1.0,
    };
    let b = attractor_basin(
        &linear,
        omega,
        0.1,
        &axis(-0.4, 0.4, 8),
        &axis(-0.4, 0.4, 8),
        &Mapping::default(),
        &Progress::new(),
    )
    .unwrap();
    let kinds: Vec<AttractorKind> = b.attractors.iter().map(|at| at.kind).collect();
    assert_eq!(kinds, [AttractorKind::Periodic(1)], "{kinds:?}");
    assert_eq!(b.from_rest, Label::Attractor(0));
}
