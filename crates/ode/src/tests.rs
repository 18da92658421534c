//! Unit tests of the tableaux: they see the private coefficient tables the steppers use.

use approx::assert_abs_diff_eq;

use crate::{dop853, dopri5};

/// Every stage's node must equal its row sum, c_i = Σ_j a_ij (the condition that makes a method
/// exact for `y' = 1` in a non-autonomous problem; the `ode_solvers` DOP853 violates it at
/// c_12, c_13).
#[test]
fn row_sums_equal_nodes() {
    for (i, row) in dopri5::A.iter().enumerate() {
        assert_abs_diff_eq!(row.iter().sum::<f64>(), dopri5::C[i], epsilon = 1e-15);
    }
    for (i, row) in dop853::A.iter().enumerate() {
        // coefficients up to ~40 in size, printed to ~30 digits: sums are good to a few ulps
        assert_abs_diff_eq!(row.iter().sum::<f64>(), dop853::C[i], epsilon = 2e-14);
    }
}

/// Weights of the propagated and embedded solutions sum to one; error rows sum to zero.
#[test]
fn weights_are_consistent() {
    assert_abs_diff_eq!(dopri5::E.iter().sum::<f64>(), 0.0, epsilon = 1e-16);
    assert_abs_diff_eq!(dop853::BHH.iter().sum::<f64>(), 1.0, epsilon = 1e-15);
    assert_abs_diff_eq!(dop853::E5.iter().sum::<f64>(), 0.0, epsilon = 1e-14);
    // b of DOP853 is row 12 of A, checked against c_12 = 1 above; its sum must be 1 exactly too.
    assert_abs_diff_eq!(dop853::A[12].iter().sum::<f64>(), 1.0, epsilon = 1e-14);
}

/// Nodes lie in [0, 1] and the explicit structure holds (no stage uses itself or later stages).
#[test]
fn tableaux_are_explicit() {
    for (i, row) in dop853::A.iter().enumerate() {
        assert!((0.0..=1.0).contains(&dop853::C[i]));
        assert!(
            row[i..].iter().all(|&a| a == 0.0),
            "row {i} is not explicit"
        );
    }
    for (i, row) in dopri5::A.iter().enumerate() {
        assert!(
            row[i..].iter().all(|&a| a == 0.0),
            "row {i} is not explicit"
        );
    }
}
