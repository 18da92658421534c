//! Final-state sensitivity (`final_state_sensitive`): near the forced twin well's fractal
//! boundaries (ω = 1.2, a = 0.25, two period-2 attractors) rounding decides many cells; more
//! runs at finer steps mark every cell fewer runs did and more.

use roadchaos_escape::{Mapping, Progress, attractor_basin, final_state_sensitive};

use crate::common::{TWIN, axis};

#[test]
fn more_runs_find_more_sensitive_cells() {
    let (q0, p0) = (axis(-1.8, 1.8, 40), axis(-1.2, 1.2, 40));
    let m = Mapping::default();
    let p = Progress::new();
    let b = attractor_basin(&TWIN, 1.2, 0.25, &q0, &p0, &m, &p).unwrap();
    let one = final_state_sensitive(&TWIN, &b, 1, &p).unwrap();
    let four = final_state_sensitive(&TWIN, &b, 4, &p).unwrap();
    let count = |s: &[bool]| s.iter().filter(|&&x| x).count();
    assert!(
        one.iter().zip(&four).all(|(a, b)| !a || *b),
        "the first run is among the four"
    );
    assert!(
        count(&one) > 0 && count(&four) > count(&one),
        "{} then {}",
        count(&one),
        count(&four)
    );
    // against itself at the same step nothing is sensitive: the runs are at finer steps
    let same = roadchaos_escape::step_sensitive(&b, &b, 1e-4);
    assert_eq!(count(&same), 0);
}

#[test]
fn runs_out_of_range_are_refused() {
    let (q0, p0) = (axis(-1.0, 1.0, 4), axis(-1.0, 1.0, 4));
    let p = Progress::new();
    let b = attractor_basin(&TWIN, 1.2, 0.1, &q0, &p0, &Mapping::default(), &p).unwrap();
    for runs in [0, 16] {
        let e = final_state_sensitive(&TWIN, &b, runs, &p).unwrap_err();
        assert!(e.to_string().contains("runs"), "{e}");
    }
    let finer = Mapping {
        refine: 2,
        ..Mapping::default()
    };
    let c = attractor_basin(&TWIN, 1.2, 0.1, &q0, &p0, &finer, &p).unwrap();
    assert!(
        final_state_sensitive(&TWIN, &c, 1, &p).is_err(),
        "a basin at the whole step only"
    );
}
