//! The linear systems of continuation — Newton's corrections and the tangents — assembled and
//! solved dense (faer's partial-pivoting LU) or sparse (faer's sparse LU of the same matrix).
//!
//! A multiple-shooting Jacobian with `M` segments of an `N`-dimensional orbit is `N·M` square
//! but holds only `M (N² + N)` non-zeros (the segments' flow Jacobians and the `−I` beside
//! them), and the bordered system adds one dense column (`G_λ`) and one dense row (the
//! tangent): a dense LU costs `(N M)³` and its matrix `(N M)²` memory, the sparse one grows
//! about linearly in `M`. [`LinearSolver::Auto`] picks the sparse LU from
//! [`SPARSE_FROM`] unknowns on (the crossover measured in `benches/bifurcation.rs`).

use faer::Mat;
use faer::linalg::solvers::Solve;
use faer::sparse::{SparseColMat, Triplet};

use crate::BifurcationError;
use crate::problem::ZeroProblem;

/// How continuation solves its linear systems.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LinearSolver {
    /// Sparse from [`SPARSE_FROM`] unknowns on, dense below.
    #[default]
    Auto,
    /// Always dense (faer's LU with partial pivoting).
    Dense,
    /// Always sparse (faer's sparse LU with partial pivoting, from the problem's
    /// [`ZeroProblem::evaluate_triplets`]).
    Sparse,
}

/// The number of unknowns from which [`LinearSolver::Auto`] solves sparse.
pub const SPARSE_FROM: usize = 96;

impl LinearSolver {
    fn sparse(self, unknowns: usize) -> bool {
        match self {
            LinearSolver::Auto => unknowns >= SPARSE_FROM,
            LinearSolver::Dense => false,
            LinearSolver::Sparse => true,
        }
    }
}

/// An assembled matrix, dense or sparse.
pub(crate) enum Matrix {
    Dense(Mat<f64>),
    Sparse(SparseColMat<usize, f64>),
}

impl Matrix {
    /// Solves `self z = b`, refusing a singular matrix and a non-finite answer.
    pub(crate) fn solve(
        &self,
        b: &[f64],
        what: &'static str,
        lambda: f64,
    ) -> Result<Vec<f64>, BifurcationError> {
        let singular = BifurcationError::Singular { what, lambda };
        let rhs = Mat::<f64>::from_fn(b.len(), 1, |r, _| b[r]);
        let z = match self {
            Matrix::Dense(a) => a.partial_piv_lu().solve(&rhs),
            Matrix::Sparse(a) => a.sp_lu().map_err(|_| singular.clone())?.solve(&rhs),
        };
        let out: Vec<f64> = (0..b.len()).map(|r| z[(r, 0)]).collect();
        if out.iter().all(|v| v.is_finite()) {
            Ok(out)
        } else {
            Err(singular)
        }
    }

    /// The matrix as a dense one (for decompositions that need it: the SVD at branch points).
    pub(crate) fn to_dense(&self) -> Mat<f64> {
        match self {
            Matrix::Dense(a) => a.clone(),
            Matrix::Sparse(a) => a.to_dense(),
        }
    }
}

fn sparse(
    n: usize,
    entries: &[Triplet<usize, usize, f64>],
    lambda: f64,
) -> Result<Matrix, BifurcationError> {
    SparseColMat::try_new_from_triplets(n, n, entries)
        .map(Matrix::Sparse)
        .map_err(|_| BifurcationError::Singular {
            what: "sparse matrix assembly",
            lambda,
        })
}

/// `G(x, λ)`.
pub(crate) fn residual<P: ZeroProblem>(
    p: &P,
    x: &[f64],
    lambda: f64,
    reference: &[f64],
) -> Result<Vec<f64>, BifurcationError> {
    let mut g = vec![0.0; p.unknowns()];
    p.evaluate(x, lambda, reference, &mut g, None)?;
    Ok(g)
}

/// `G` and its Jacobian `G_x` (Newton at fixed `λ`).
pub(crate) fn jacobian<P: ZeroProblem>(
    p: &P,
    x: &[f64],
    lambda: f64,
    reference: &[f64],
    solver: LinearSolver,
) -> Result<(Vec<f64>, Matrix), BifurcationError> {
    let k = p.unknowns();
    let mut g = vec![0.0; k];
    if solver.sparse(k) {
        let mut entries = Vec::new();
        p.evaluate_triplets(x, lambda, reference, &mut g, &mut entries)?;
        Ok((g, sparse(k, &entries, lambda)?))
    } else {
        let mut j = Mat::<f64>::zeros(k, k);
        p.evaluate(x, lambda, reference, &mut g, Some(&mut j))?;
        Ok((g, Matrix::Dense(j)))
    }
}

/// `G`, and the bordered Jacobian `[G_x  G_λ; row]` (`G_λ` by a central difference).
pub(crate) fn bordered<P: ZeroProblem>(
    p: &P,
    x: &[f64],
    lambda: f64,
    reference: &[f64],
    row: &[f64],
    solver: LinearSolver,
) -> Result<(Vec<f64>, Matrix), BifurcationError> {
    let k = p.unknowns();
    let d = 1e-6 * lambda.abs().max(1.0);
    let (gp, gm) = (
        residual(p, x, lambda + d, reference)?,
        residual(p, x, lambda - d, reference)?,
    );
    let g_lambda = gp.iter().zip(&gm).map(|(a, b)| (a - b) / (2.0 * d));
    let mut g = vec![0.0; k];
    if solver.sparse(k + 1) {
        let mut entries = Vec::new();
        p.evaluate_triplets(x, lambda, reference, &mut g, &mut entries)?;
        entries.extend(
            g_lambda
                .enumerate()
                .filter(|(_, v)| v.abs() > 0.0)
                .map(|(r, v)| Triplet::new(r, k, v)),
        );
        entries.extend(
            row.iter()
                .enumerate()
                .filter(|(_, v)| v.abs() > 0.0)
                .map(|(c, &v)| Triplet::new(k, c, v)),
        );
        return Ok((g, sparse(k + 1, &entries, lambda)?));
    }
    let mut jx = Mat::<f64>::zeros(k, k);
    p.evaluate(x, lambda, reference, &mut g, Some(&mut jx))?;
    let mut j = Mat::<f64>::zeros(k + 1, k + 1);
    for (r, v) in g_lambda.enumerate() {
        for c in 0..k {
            j[(r, c)] = jx[(r, c)];
        }
        j[(r, k)] = v;
    }
    for (c, &v) in row.iter().enumerate() {
        j[(k, c)] = v;
    }
    Ok((g, Matrix::Dense(j)))
}
