//! Pseudo-arclength continuation of a [`ZeroProblem`] in its parameter, with adaptive steps.
//!
//! A branch is a curve `X(s) = (x(s), λ(s))` of solutions of `G(x, λ) = 0`, parameterised by
//! its arclength (in the weighted norm `w |x|² + λ²`, [`ZeroProblem::weight`]). From a point
//! `X_j` with unit tangent `t_j` the predictor is `X_j + Δs t_j`; the corrector is Newton's
//! method on `G(X) = 0` together with `t_j · (X − X_pred) = 0` (Keller 1977), whose Jacobian
//! `[G_x  G_λ; t_jᵀ]` stays regular at folds, where `G_x` alone is singular. The new tangent
//! solves `[G_x  G_λ; t_jᵀ] t = (0, 1)` and keeps the branch's orientation. `G_λ` is a central
//! difference. The step grows after easy corrections and shrinks after hard ones; a failed
//! correction halves it, down to `ds_min`.

use std::ops::ControlFlow;

use crate::BifurcationError;
use crate::branch::{Branch, Point};
use crate::detect::locate_between;
use crate::newton::{correct, corrector, dot, first_tangent, normalise, point};
use crate::problem::ZeroProblem;
use crate::settings::Settings;

/// Continues the branch through the solution near `x0` at `lambda0`, starting in the direction
/// in which `λ` has the sign of `direction`: corrected at fixed `λ` first, then followed by
/// pseudo-arclength steps until `max_points`, or until `λ` leaves its range. Special points are
/// detected between consecutive points and located by bisection ([`Branch::special`]).
///
/// Deterministic: the same problem and settings give the same branch. A correction that fails
/// at every step down to `ds_min` ends in [`BifurcationError::StepUnderflow`], which carries
/// the branch up to its last good point.
pub fn continuation<P: ZeroProblem>(
    p: &P,
    x0: &[f64],
    lambda0: f64,
    direction: f64,
    settings: &Settings,
) -> Result<Branch, BifurcationError> {
    continuation_observed(p, x0, lambda0, direction, settings, &|_| {
        ControlFlow::Continue(())
    })
}

/// [`continuation`], calling `observe` with every point as it is added (for a progress bar:
/// the observer may run on another thread than the one that reads what it records). An
/// observer that returns [`ControlFlow::Break`] stops the continuation, which then ends in
/// [`BifurcationError::Cancelled`] (Ctrl-C in an interactive session).
pub fn continuation_observed<P: ZeroProblem>(
    p: &P,
    x0: &[f64],
    lambda0: f64,
    direction: f64,
    settings: &Settings,
    observe: &Observer<'_>,
) -> Result<Branch, BifurcationError> {
    settings.check()?;
    let x = correct(p, x0, lambda0, settings)?;
    let t = first_tangent(p, &x, lambda0, direction, settings.linear_solver)?;
    let mut z = x;
    z.push(lambda0);
    let start = point(p, z, t, 0.0)?;
    follow(p, start, settings, observe)
}

/// Continues a branch from a point that is only near it, `(x, λ)`, moving along `tangent`
/// (`K + 1` entries, the last for `λ`): corrected on the plane through the point orthogonal to
/// the tangent, then followed as [`continuation`] does. The start of a branch switch.
pub fn continuation_from<P: ZeroProblem>(
    p: &P,
    x: &[f64],
    lambda: f64,
    tangent: &[f64],
    settings: &Settings,
) -> Result<Branch, BifurcationError> {
    settings.check()?;
    let k = p.unknowns();
    if x.len() != k || tangent.len() != k + 1 {
        return Err(BifurcationError::BadArgument {
            name: "tangent",
            value: tangent.len() as f64,
            why: "x needs the problem's unknowns and the tangent one entry more",
        });
    }
    let mut t = tangent.to_vec();
    normalise(p.weight(), &mut t);
    let mut z = x.to_vec();
    z.push(lambda);
    let (z, _, t1) = corrector(p, &z, &t, x, settings)?;
    let t1 = if dot(p.weight(), &t1, &t) < 0.0 {
        t1.iter().map(|v| -v).collect()
    } else {
        t1
    };
    let start = point(p, z, t1, 0.0)?;
    follow(p, start, settings, &|_| ControlFlow::Continue(()))
}

/// What [`continuation_observed`] calls with each new point: `Break` stops the continuation.
pub type Observer<'a> = dyn Fn(&Point) -> ControlFlow<()> + Sync + 'a;

fn follow<P: ZeroProblem>(
    p: &P,
    start: Point,
    settings: &Settings,
    observe: &Observer<'_>,
) -> Result<Branch, BifurcationError> {
    if observe(&start).is_break() {
        return Err(BifurcationError::Cancelled);
    }
    let w = p.weight();
    let mut branch = Branch {
        points: vec![start],
        special: Vec::new(),
    };
    let mut ds = settings.ds;
    while branch.points.len() < settings.max_points {
        let last = branch.points.last().expect("a start");
        if !(settings.lambda_min..=settings.lambda_max).contains(&last.lambda) {
            break;
        }
        let mut z0 = last.x.clone();
        z0.push(last.lambda);
        let predicted: Vec<f64> = z0
            .iter()
            .zip(&last.tangent)
            .map(|(a, t)| a + ds * t)
            .collect();
        match corrector(p, &predicted, &last.tangent, &last.x, settings) {
            Ok((z, iterations, t)) => {
                // a corrected point far off the step is a jump to another branch: refuse it
                let d: Vec<f64> = z.iter().zip(&z0).map(|(a, b)| a - b).collect();
                if dot(w, &d, &d).sqrt() > 2.0 * ds {
                    ds *= 0.5;
                } else if let Ok(next) = point(p, z, t, last.arclength + ds) {
                    if settings.detect {
                        let after = branch.points.len() - 1;
                        if let Some(s) =
                            locate_between(p, &branch.points[after], &next, settings, after)?
                        {
                            branch.special.push(s);
                        }
                    }
                    if observe(&next).is_break() {
                        return Err(BifurcationError::Cancelled);
                    }
                    branch.points.push(next);
                    if settings.stop_at_special && !branch.special.is_empty() {
                        break;
                    }
                    if iterations <= 3 {
                        ds = (ds * 1.5).min(settings.ds_max);
                    } else if iterations >= 6 {
                        ds = (ds * 0.7).max(settings.ds_min);
                    }
                    continue;
                } else {
                    // the multipliers could not be computed there (an orbit that blows up)
                    ds *= 0.5;
                }
            }
            Err(
                BifurcationError::Ode(_)
                | BifurcationError::NoConvergence { .. }
                | BifurcationError::Singular { .. },
            ) => ds *= 0.5,
            Err(e) => return Err(e),
        }
        if ds < settings.ds_min {
            let last_lambda = branch.points.last().map_or(f64::NAN, |p| p.lambda);
            return Err(BifurcationError::StepUnderflow {
                ds_min: settings.ds_min,
                points: branch.points.len(),
                last_lambda,
                branch: Box::new(branch),
            });
        }
    }
    Ok(branch)
}
