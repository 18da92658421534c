//! Special points of a branch: detected between two points, located by bisection in arclength,
//! classified by the multiplier that crosses the unit circle; and the switch onto the branch
//! that bifurcates there.
//!
//! - A fold (turning point): `dλ/ds` changes sign (a real multiplier passes `+1`).
//! - Otherwise, the number of multipliers outside the unit circle changes, and the multiplier
//!   nearest the circle at the located point says how: through `−1` a period doubling, through
//!   `+1` (without a turn) a branch point, as a complex pair a Neimark-Sacker point.

use crate::BifurcationError;
use faer::Mat;

use crate::continuation::{
    Branch, Point, Settings, bordered, continuation_from, corrector, dot, point,
};
use crate::problem::{Doubling, ZeroProblem};

/// What happens at a special point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Kind {
    /// A turning point in `λ` (saddle-node of periodic orbits): a multiplier through `+1`.
    Fold,
    /// A multiplier through `−1`: the orbit of twice the period bifurcates.
    PeriodDoubling,
    /// A complex pair of multipliers through the unit circle: an invariant torus bifurcates.
    NeimarkSacker,
    /// A multiplier through `+1` without a turn (a symmetry-breaking pitchfork or a
    /// transcritical point): another branch crosses.
    BranchPoint,
}

impl Kind {
    /// The label written to files: `fold`, `period-doubling`, `neimark-sacker`,
    /// `branch-point`.
    pub fn label(self) -> &'static str {
        match self {
            Kind::Fold => "fold",
            Kind::PeriodDoubling => "period-doubling",
            Kind::NeimarkSacker => "neimark-sacker",
            Kind::BranchPoint => "branch-point",
        }
    }
}

/// A located special point of a branch.
#[derive(Debug, Clone, PartialEq)]
pub struct Special {
    /// What happens there.
    pub kind: Kind,
    /// The point (its multipliers show the crossing one on the unit circle).
    pub point: Point,
    /// It lies between `points[after]` and `points[after + 1]` of its branch.
    pub after: usize,
}

/// The test that separates `a` from `b`, if any.
#[derive(Clone, Copy)]
enum Test {
    Fold,
    Index(usize),
}

/// Detects a special point between consecutive points `a` and `b` and locates it by bisection
/// in arclength from `a` along `a`'s tangent (to `settings.locate_tolerance`).
pub(crate) fn locate_between<P: ZeroProblem>(
    p: &P,
    a: &Point,
    b: &Point,
    settings: &Settings,
    after: usize,
) -> Result<Option<Special>, BifurcationError> {
    let k = p.unknowns();
    let fold = a.tangent[k] * b.tangent[k] < 0.0;
    let test = if fold {
        Test::Fold
    } else if a.unstable_multipliers() != b.unstable_multipliers() {
        Test::Index(a.unstable_multipliers())
    } else {
        return Ok(None);
    };
    let w = p.weight();
    let mut za = a.x.clone();
    za.push(a.lambda);
    let mut zb = b.x.clone();
    zb.push(b.lambda);
    let d: Vec<f64> = zb.iter().zip(&za).map(|(x, y)| x - y).collect();
    let (mut lo, mut hi) = (0.0, dot(w, &a.tangent, &d));
    // whether a located point lies on a's side of the crossing
    let side_a = |q: &Point| match test {
        Test::Fold => q.tangent[k] * a.tangent[k] > 0.0,
        Test::Index(n) => q.unstable_multipliers() == n,
    };
    let mut best: Option<Point> = None;
    for _ in 0..80 {
        if hi - lo <= settings.locate_tolerance {
            break;
        }
        let mid = 0.5 * (lo + hi);
        let predicted: Vec<f64> = za
            .iter()
            .zip(&a.tangent)
            .map(|(z, t)| z + mid * t)
            .collect();
        // a correction that fails inside the step ends the bisection with what it has
        let Ok((z, _, t)) = corrector(p, &predicted, &a.tangent, &a.x, settings) else {
            break;
        };
        let t = if dot(w, &t, &a.tangent) < 0.0 && !matches!(test, Test::Fold) {
            t.iter().map(|v| -v).collect()
        } else {
            t
        };
        let Ok(q) = point(p, z, t, a.arclength + mid) else {
            break;
        };
        if side_a(&q) {
            lo = mid;
        } else {
            hi = mid;
        }
        best = Some(q);
    }
    let Some(located) = best else {
        return Ok(None);
    };
    let kind = match test {
        Test::Fold => Kind::Fold,
        Test::Index(_) => {
            // the multiplier nearest the unit circle decides
            let Some(m) = located
                .multipliers
                .iter()
                .min_by(|x, y| (x.norm() - 1.0).abs().total_cmp(&(y.norm() - 1.0).abs()))
            else {
                return Ok(None);
            };
            let angle = m.im.atan2(m.re).abs();
            if angle < 1e-3 {
                Kind::BranchPoint
            } else if std::f64::consts::PI - angle < 1e-3 {
                Kind::PeriodDoubling
            } else {
                Kind::NeimarkSacker
            }
        }
    };
    Ok(Some(Special {
        kind,
        point: located,
        after,
    }))
}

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
