//! Reference problems: the Arenstorf orbit, linear systems against nalgebra's matrix
//! exponential (proptest), backward integration, grid sampling and pinned work counts.

use crate::common;

use common::dist;
use nalgebra::{SMatrix, SVector};
use proptest::prelude::*;
use roadchaos_ode::problems::{Arenstorf, ForcedOscillator, Linear};
use roadchaos_ode::{Discard, Dop853, Dopri5, Integrator, Method, Options, Output, Trajectory};

fn final_state<M: Method<N>, S: roadchaos_ode::System<N>, const N: usize>(
    method: M,
    opts: Options<N>,
    sys: &S,
    t0: f64,
    y0: [f64; N],
    t1: f64,
) -> roadchaos_ode::Solution<N> {
    Integrator::new(method, opts)
        .solve(sys, t0, y0, t1, Output::None, &mut Discard)
        .unwrap()
}

/// After one period the Arenstorf orbit is back at its start (HNW I, Fig. II.0.1).
#[test]
fn arenstorf_orbit_closes() {
    let sys = Arenstorf::HAIRER;
    let (y0, period) = (Arenstorf::Y0, Arenstorf::PERIOD);
    let opts = Options::default().rtol(1e-12).atol(1e-12);
    let sol = final_state(Dop853::new(), opts.clone(), &sys, 0.0, y0, period);
    let err853 = dist(&sol.y, &y0);
    assert!(err853 < 1e-7, "DOP853 misses the start by {err853}");
    let sol5 = final_state(Dopri5::new(), opts, &sys, 0.0, y0, period);
    let err5 = dist(&sol5.y, &y0);
    assert!(err5 < 1e-6, "DOPRI5 misses the start by {err5}");
    // the 8th-order method needs far fewer steps for the same tolerance
    assert!(
        sol.stats.accepted * 3 < sol5.stats.accepted,
        "{:?} vs {:?}",
        sol.stats,
        sol5.stats
    );
}

/// Tightening the tolerance reduces the error (tolerance proportionality, roughly).
#[test]
fn error_follows_tolerance() {
    let sys = ForcedOscillator::STANDARD;
    let y0 = [0.3, -0.2];
    let exact = sys.exact(y0, 20.0);
    for tol in [1e-6, 1e-9] {
        let opts = Options::default().rtol(tol).atol(tol);
        let e5 = dist(
            &final_state(Dopri5::new(), opts.clone(), &sys, 0.0, y0, 20.0).y,
            &exact,
        );
        let e8 = dist(
            &final_state(Dop853::new(), opts, &sys, 0.0, y0, 20.0).y,
            &exact,
        );
        assert!(e5 < 100.0 * tol && e8 < 100.0 * tol, "tol {tol}: {e5} {e8}");
    }
}

/// Integration backwards in time reaches the exact earlier state.
#[test]
fn backward_integration() {
    let sys = ForcedOscillator::STANDARD;
    let y0 = [0.3, -0.2];
    let y5 = sys.exact(y0, 5.0);
    let opts = Options::default().rtol(1e-11).atol(1e-13);
    let mut traj = Trajectory::new();
    let sol = Integrator::new(Dop853::new(), opts)
        .solve(&sys, 5.0, y5, 0.0, Output::Grid { dt: -0.5 }, &mut traj)
        .unwrap();
    assert!(dist(&sol.y, &y0) < 1e-9);
    assert_eq!(traj.len(), 11);
    for (t, y) in traj.t.iter().zip(&traj.y) {
        assert!(dist(y, &sys.exact(y0, *t)) < 1e-9, "t = {t}");
    }
}

/// The paper's output grid: every δt = 0.00418 from the dense output, the count and spacing
/// exact, each sample accurate although steps are much longer than δt.
#[test]
fn grid_sampling_at_paper_interval() {
    let sys = ForcedOscillator::STANDARD;
    let y0 = [0.3, -0.2];
    let dt = 0.00418;
    let t1 = 50.0;
    let mut traj = Trajectory::new();
    let sol = Integrator::new(Dopri5::new(), Options::default().rtol(1e-10).atol(1e-12))
        .solve(&sys, 0.0, y0, t1, Output::Grid { dt }, &mut traj)
        .unwrap();
    assert_eq!(traj.len(), (t1 / dt).floor() as usize + 1);
    assert!(
        sol.stats.accepted * 5 < traj.len() as u64,
        "steps not independent of dt: {} steps for {} samples",
        sol.stats.accepted,
        traj.len()
    );
    for (k, (t, y)) in traj.t.iter().zip(&traj.y).enumerate() {
        assert_eq!(t.to_bits(), (k as f64 * dt).to_bits());
        assert!(dist(y, &sys.exact(y0, *t)) < 1e-8, "t = {t}");
    }
}

/// RHS evaluations per step are exactly what each method promises: DOPRI5 6 per attempt (FSAL),
/// DOP853 11 per attempt plus 1 per accepted step, plus 3 more with dense output; 2 for start-up.
#[test]
fn work_counts_are_pinned() {
    let sys = Arenstorf::HAIRER;
    let opts = Options::default().rtol(1e-8).atol(1e-8);
    let s = final_state(
        Dopri5::new(),
        opts.clone(),
        &sys,
        0.0,
        Arenstorf::Y0,
        Arenstorf::PERIOD,
    )
    .stats;
    assert!(
        s.rejected > 0,
        "the Arenstorf orbit must exercise rejections: {s:?}"
    );
    assert_eq!(s.rhs_evals, 2 + 6 * (s.accepted + s.rejected));
    let s = final_state(
        Dop853::new(),
        opts.clone(),
        &sys,
        0.0,
        Arenstorf::Y0,
        Arenstorf::PERIOD,
    )
    .stats;
    assert_eq!(s.rhs_evals, 2 + 11 * (s.accepted + s.rejected) + s.accepted);
    let s = Integrator::new(Dop853::new(), opts)
        .solve(
            &sys,
            0.0,
            Arenstorf::Y0,
            Arenstorf::PERIOD,
            Output::Grid { dt: 0.1 },
            &mut Discard,
        )
        .unwrap()
        .stats;
    assert_eq!(
        s.rhs_evals,
        2 + 11 * (s.accepted + s.rejected) + 4 * s.accepted
    );
}

fn stable_matrix(entries: &[f64]) -> [[f64; 3]; 3] {
    let mut a = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            a[i][j] = entries[3 * i + j];
        }
    }
    // Gershgorin: shifting by the largest absolute row sum puts every eigenvalue in Re < -0.1
    let shift = a
        .iter()
        .map(|r| r.iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max)
        + 0.1;
    for (i, row) in a.iter_mut().enumerate() {
        row[i] -= shift;
    }
    a
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// y' = A y with a random stable A against exp(A t) y0 from nalgebra.
    #[test]
    fn linear_systems_match_matrix_exponential(
        entries in prop::collection::vec(-2.0f64..2.0, 9),
        y0 in prop::array::uniform3(-1.0f64..1.0),
        t1 in 0.1f64..3.0,
    ) {
        let a = stable_matrix(&entries);
        let m = SMatrix::<f64, 3, 3>::from_fn(|i, j| a[i][j]);
        let exact: [f64; 3] = ((m * t1).exp() * SVector::<f64, 3>::from(y0)).into();
        let sys = Linear { a };
        let opts = Options::default().rtol(1e-10).atol(1e-12);
        let y5 = final_state(Dopri5::new(), opts.clone(), &sys, 0.0, y0, t1).y;
        let y8 = final_state(Dop853::new(), opts, &sys, 0.0, y0, t1).y;
        prop_assert!(dist(&y5, &exact) < 1e-8, "DOPRI5 {:?} vs {:?}", y5, exact);
        prop_assert!(dist(&y8, &exact) < 1e-8, "DOP853 {:?} vs {:?}", y8, exact);
    }
}
