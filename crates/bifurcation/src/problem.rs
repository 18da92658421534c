//! What continuation solves: a zero problem `G(x, λ) = 0` in `K` unknowns, with its Jacobian
//! and the multipliers that decide stability. Periodic orbits of flows ([`PeriodicOrbits`]) and
//! periodic points of maps ([`PeriodicPoints`]) are zero problems.
//!
//! [`PeriodicOrbits`]: crate::PeriodicOrbits
//! [`PeriodicPoints`]: crate::PeriodicPoints

use faer::sparse::Triplet;
use faer::{Mat, c64};

use crate::BifurcationError;

/// `G(x, λ) = 0`: the equations continuation follows in `(x, λ)`.
pub trait ZeroProblem: Sync {
    /// Number of unknowns `K` (and of equations).
    fn unknowns(&self) -> usize;

    /// Writes `G(x, λ)` into `g` and, when `jacobian` is given, `∂G/∂x` into it (`K × K`).
    /// `reference` is the previous solution on the branch (for phase conditions).
    fn evaluate(
        &self,
        x: &[f64],
        lambda: f64,
        reference: &[f64],
        g: &mut [f64],
        jacobian: Option<&mut Mat<f64>>,
    ) -> Result<(), BifurcationError>;

    /// As [`evaluate`](Self::evaluate) with the Jacobian, but pushing its non-zero entries onto
    /// `jacobian` as `(row, column, value)` triplets (repeated positions add up): what the
    /// sparse LU is built from. The default fills the dense Jacobian and keeps its non-zeros;
    /// problems with a sparse structure (multiple shooting) push their blocks directly.
    fn evaluate_triplets(
        &self,
        x: &[f64],
        lambda: f64,
        reference: &[f64],
        g: &mut [f64],
        jacobian: &mut Vec<Triplet<usize, usize, f64>>,
    ) -> Result<(), BifurcationError> {
        let k = self.unknowns();
        let mut j = Mat::<f64>::zeros(k, k);
        self.evaluate(x, lambda, reference, g, Some(&mut j))?;
        for c in 0..k {
            for r in 0..k {
                if j[(r, c)].abs() > 0.0 {
                    jacobian.push(Triplet::new(r, c, j[(r, c)]));
                }
            }
        }
        Ok(())
    }

    /// The multipliers that decide stability at a solution: Floquet multipliers of a periodic
    /// orbit (without the trivial `+1` of an autonomous orbit), eigenvalues of the Jacobian of a
    /// map's `k`-th iterate. Stable when all lie inside the unit circle.
    fn multipliers(&self, x: &[f64], lambda: f64) -> Result<Vec<c64>, BifurcationError>;

    /// The weight of the unknowns `x` against `λ` in the arclength (`1/M` for `M` shooting
    /// segments, so that an orbit counts as one state).
    fn weight(&self) -> f64 {
        1.0
    }
}

/// A zero problem whose solutions can double their period: the problem of twice the period, and
/// the point on it that starts the period-doubled branch.
pub trait Doubling: ZeroProblem {
    /// The problem of the doubled period.
    type Doubled: ZeroProblem;
    /// The problem of twice the period.
    fn doubled(&self) -> Self::Doubled;
    /// A solution `x` of this problem at `λ`, seen as a solution of the doubled problem, and
    /// the direction in which the doubled branch leaves it there: the eigenvector of the
    /// multiplier `−1`, carried along the orbit and flipped on its second copy.
    fn doubled_start(
        &self,
        x: &[f64],
        lambda: f64,
    ) -> Result<(Vec<f64>, Vec<f64>), BifurcationError>;
}

/// A zero problem whose solutions have a stability matrix whose eigenvalues are the
/// multipliers: the monodromy matrix of a forced periodic orbit, `DF^k` of a map's periodic
/// point. What the test functions of bifurcation curves ([`Curve`](crate::Curve)) are made of.
pub trait Stability: ZeroProblem {
    /// The stability matrix (`n × n`, for an `n`-dimensional state) of the solution `x` at
    /// `lambda`.
    fn stability_matrix(&self, x: &[f64], lambda: f64) -> Result<Mat<f64>, BifurcationError>;
}

/// Eigenvalues of a square matrix (row-major `m[r][c]` as a faer matrix).
pub(crate) fn eigenvalues(m: &Mat<f64>, lambda: f64) -> Result<Vec<c64>, BifurcationError> {
    m.eigenvalues().map_err(|_| BifurcationError::Singular {
        what: "eigenvalue problem",
        lambda,
    })
}

/// A unit vector spanning (nearly) the null space of `a`: the right singular vector of its
/// smallest singular value.
pub(crate) fn null_vector(a: &Mat<f64>, lambda: f64) -> Result<Vec<f64>, BifurcationError> {
    let svd = a.svd().map_err(|_| BifurcationError::Singular {
        what: "singular value decomposition",
        lambda,
    })?;
    let v = svd.V();
    let k = a.ncols() - 1;
    Ok((0..a.ncols()).map(|i| v[(i, k)]).collect())
}
