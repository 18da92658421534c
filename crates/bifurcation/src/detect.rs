//! Special points of a branch: detected between two points, located by bisection in arclength,
//! classified by the multiplier that crosses the unit circle.
//!
//! - A fold (turning point): `dλ/ds` changes sign (a real multiplier passes `+1`).
//! - Otherwise, the number of multipliers outside the unit circle changes, and the multiplier
//!   nearest the circle at the located point says how: through `−1` a period doubling, through
//!   `+1` (without a turn) a branch point, as a complex pair a Neimark-Sacker point.

use crate::BifurcationError;
use crate::branch::{Kind, Point, Special};
use crate::newton::{corrector, dot, point};
use crate::problem::ZeroProblem;
use crate::settings::Settings;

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
