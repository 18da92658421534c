//! The sparse LU against the dense one: the same branches, special points and orbits, for forced
//! and autonomous shooting (whose phase condition adds a dense row and a column) and for maps
//! (the default triplets of a dense Jacobian).

use std::f64::consts::TAU;

use roadchaos_bifurcation::{
    Autonomous, Branch, Forced, Kind, LinearSolver, PeriodicOrbits, PeriodicPoints, SPARSE_FROM,
    Settings, ZeroProblem, continuation,
};

use crate::common;
use common::{Logistic, VanDerPol, car};

fn with(solver: LinearSolver, s: Settings) -> Settings {
    Settings {
        linear_solver: solver,
        ..s
    }
}

/// The branch of `p` from `guess` at `lambda0` (λ increasing), solved dense and sparse.
fn dense_and_sparse<P: ZeroProblem>(
    p: &P,
    guess: &[f64],
    lambda0: f64,
    settings: Settings,
) -> (Branch, Branch) {
    let run = |solver| continuation(p, guess, lambda0, 1.0, &with(solver, settings)).unwrap();
    (run(LinearSolver::Dense), run(LinearSolver::Sparse))
}

fn assert_same(dense: &Branch, sparse: &Branch, tol: f64) {
    assert_eq!(dense.points.len(), sparse.points.len());
    for (d, s) in dense.points.iter().zip(&sparse.points) {
        assert!(
            (d.lambda - s.lambda).abs() < tol,
            "{} vs {}",
            d.lambda,
            s.lambda
        );
        for (a, b) in d.x.iter().zip(&s.x) {
            assert!((a - b).abs() < tol, "{a} vs {b} at {}", d.lambda);
        }
    }
    assert_eq!(dense.special.len(), sparse.special.len());
    for (d, s) in dense.special.iter().zip(&sparse.special) {
        assert_eq!(d.kind, s.kind);
        assert!((d.point.lambda - s.point.lambda).abs() < tol);
    }
}

#[test]
fn quarter_car_branch_is_the_same_dense_and_sparse() {
    let family = Forced {
        system: |a: f64| car(a, 1.5),
        period: |_a: f64| TAU / 1.5,
    };
    // 4 · 32 = 128 unknowns: Auto solves these sparse
    let orbits = PeriodicOrbits::<_, 4, 20>::new(&family, 32, 0.005).unwrap();
    assert!(orbits.unknowns() >= SPARSE_FROM);
    let guess = orbits.guess([0.0; 4], 0.005, None).unwrap();
    let settings = Settings {
        lambda_max: 0.125,
        ds: 0.005,
        ds_max: 0.02,
        ..Settings::default()
    };
    let (dense, sparse) = dense_and_sparse(&orbits, &guess, 0.005, settings);
    let auto = continuation(&orbits, &guess, 0.005, 1.0, &settings).unwrap();
    assert_same(&dense, &sparse, 1e-9);
    assert_eq!(auto, sparse, "Auto is sparse at this size, bit for bit");
    assert_eq!(dense.special[0].kind, Kind::NeimarkSacker);
    assert!((dense.special[0].point.lambda - 0.1211337).abs() < 1e-6);
}

#[test]
fn autonomous_branch_is_the_same_dense_and_sparse() {
    let family = Autonomous(VanDerPol);
    let orbits = PeriodicOrbits::<_, 2, 6>::new(&family, 40, 1.0).unwrap();
    let guess = orbits.guess([2.0, 0.0], 1.0, Some(6.6)).unwrap();
    let settings = Settings {
        lambda_min: 0.5,
        lambda_max: 1.5,
        ds: 0.05,
        ds_max: 0.1,
        max_points: 12,
        ..Settings::default()
    };
    let (dense, sparse) = dense_and_sparse(&orbits, &guess, 1.0, settings);
    assert_same(&dense, &sparse, 1e-9);
    // the van der Pol period at μ = 1
    assert!((orbits.period(&dense.points[0].x, 1.0) - 6.663286859323).abs() < 1e-8);
}

#[test]
fn maps_solve_sparse_from_their_dense_jacobian() {
    let points = PeriodicPoints::new(Logistic, 1).unwrap();
    let settings = Settings {
        lambda_max: 3.2,
        linear_solver: LinearSolver::Sparse,
        ..Settings::default()
    };
    let branch = continuation(&points, &[0.6], 2.5, 1.0, &settings).unwrap();
    let pd = &branch.special[0];
    assert_eq!(pd.kind, Kind::PeriodDoubling);
    assert!((pd.point.lambda - 3.0).abs() < 1e-8);
}
