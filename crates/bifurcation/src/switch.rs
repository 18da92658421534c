//! Branch switching: onto the branch of twice the period at a period-doubling point, and onto
//! the crossing branch at a branch point (BifurcationKit's `BranchSwitching.jl`).

use faer::Mat;

use crate::BifurcationError;
use crate::branch::{Branch, Kind, Special};
use crate::continuation::continuation_from;
use crate::linear::bordered;
use crate::problem::{Doubling, ZeroProblem};
use crate::settings::Settings;

/// The branch of twice the period that bifurcates at a period-doubling point of `p`: started
/// `h` away from the point along the eigenvector of the multiplier `−1` (carried along the
/// orbit, flipped on its second copy) and continued with `settings`.
pub fn switch_at_period_doubling<P: Doubling>(
    p: &P,
    special: &Special,
    h: f64,
    settings: &Settings,
) -> Result<(P::Doubled, Branch), BifurcationError> {
    if special.kind != Kind::PeriodDoubling {
        return Err(BifurcationError::BadArgument {
            name: "special",
            value: special.point.lambda,
            why: "branch switching onto the doubled period needs a period-doubling point",
        });
    }
    crate::error::positive("h", h)?;
    let q = p.doubled();
    let (x, w) = p.doubled_start(&special.point.x, special.point.lambda)?;
    let guess: Vec<f64> = x.iter().zip(&w).map(|(a, b)| a + h * b).collect();
    let mut tangent = w;
    tangent.push(0.0);
    let branch = continuation_from(&q, &guess, special.point.lambda, &tangent, settings)?;
    Ok((q, branch))
}

/// The other branch through a branch point of `p` (a symmetry-breaking pitchfork or a
/// transcritical point): the null space of `[G_x  G_λ]` is two-dimensional there; the direction
/// in it orthogonal to the branch's tangent starts the new branch, `|h|` away, continued with
/// `settings`. `h > 0` takes the side on which the direction's largest state component is
/// positive, `h < 0` the other.
pub fn switch_at_branch_point<P: ZeroProblem>(
    p: &P,
    special: &Special,
    h: f64,
    settings: &Settings,
) -> Result<Branch, BifurcationError> {
    if special.kind != Kind::BranchPoint {
        return Err(BifurcationError::BadArgument {
            name: "special",
            value: special.point.lambda,
            why: "branch switching at a branch point needs a branch point",
        });
    }
    if !(h.is_finite() && h != 0.0) {
        return Err(BifurcationError::BadArgument {
            name: "h",
            value: h,
            why: "the offset onto the new branch must be finite and non-zero",
        });
    }
    let k = p.unknowns();
    let pt = &special.point;
    let (_, j) = bordered(
        p,
        &pt.x,
        pt.lambda,
        &pt.x,
        &pt.tangent,
        settings.linear_solver,
    )?;
    let j = j.to_dense();
    let a = Mat::<f64>::from_fn(k, k + 1, |r, c| j[(r, c)]);
    let svd = a.svd().map_err(|_| BifurcationError::Singular {
        what: "singular value decomposition",
        lambda: pt.lambda,
    })?;
    let v = svd.V();
    // the two right singular vectors of the smallest singular values span the null space
    let pick = |c: usize| -> Vec<f64> { (0..=k).map(|r| v[(r, c)]).collect() };
    let (v1, v2) = (pick(k), pick(k - 1));
    let t = &pt.tangent;
    let along = |u: &[f64]| u.iter().zip(t).map(|(a, b)| a * b).sum::<f64>().abs();
    let mut u = if along(&v1) < along(&v2) { v1 } else { v2 };
    let c = u.iter().zip(t).map(|(a, b)| a * b).sum::<f64>();
    let tt = t.iter().map(|x| x * x).sum::<f64>();
    u.iter_mut().zip(t).for_each(|(a, b)| *a -= c / tt * b);
    let n = u.iter().map(|x| x * x).sum::<f64>().sqrt();
    // h > 0 moves along the null direction whose largest state component is positive
    let largest = u[..k]
        .iter()
        .copied()
        .max_by(|a, b| a.abs().total_cmp(&b.abs()))
        .unwrap_or(1.0);
    let sign = if largest < 0.0 { -1.0 } else { 1.0 };
    u.iter_mut().for_each(|x| *x *= sign * h.signum() / n);
    let guess: Vec<f64> = pt.x.iter().zip(&u).map(|(x, d)| x + h.abs() * d).collect();
    let lambda = pt.lambda + h.abs() * u[k];
    continuation_from(p, &guess, lambda, &u, settings)
}
