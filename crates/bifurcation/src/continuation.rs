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

use faer::c64;

use crate::BifurcationError;
use crate::detect::{Special, locate_between};
pub(crate) use crate::linear::bordered;
use crate::linear::{LinearSolver, jacobian};
use crate::problem::ZeroProblem;

/// Settings of a continuation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// The first step in arclength.
    pub ds: f64,
    /// The smallest step before the continuation gives up.
    pub ds_min: f64,
    /// The largest step.
    pub ds_max: f64,
    /// Points of the branch at most.
    pub max_points: usize,
    /// Newton's tolerance: on the residual and on the update (relative to `1 + |x|`).
    pub tolerance: f64,
    /// Newton iterations per correction at most.
    pub max_iterations: usize,
    /// The branch ends where `λ` leaves `[lambda_min, lambda_max]`.
    pub lambda_min: f64,
    /// See `lambda_min`.
    pub lambda_max: f64,
    /// Special points are located by bisection in arclength to this length.
    pub locate_tolerance: f64,
    /// Whether to detect and locate special points.
    pub detect: bool,
    /// End the branch at its first special point (where the orbit first bifurcates).
    pub stop_at_special: bool,
    /// Dense or sparse LU for the Newton and tangent systems ([`LinearSolver`]).
    pub linear_solver: LinearSolver,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            ds: 1e-2,
            ds_min: 1e-9,
            ds_max: 0.1,
            max_points: 500,
            tolerance: 1e-10,
            max_iterations: 10,
            lambda_min: f64::NEG_INFINITY,
            lambda_max: f64::INFINITY,
            locate_tolerance: 1e-10,
            detect: true,
            stop_at_special: false,
            linear_solver: LinearSolver::Auto,
        }
    }
}

impl Settings {
    fn check(&self) -> Result<(), BifurcationError> {
        use crate::error::positive;
        positive("ds", self.ds)?;
        positive("ds_min", self.ds_min)?;
        positive("ds_max", self.ds_max)?;
        positive("tolerance", self.tolerance)?;
        positive("locate_tolerance", self.locate_tolerance)?;
        if self.ds_min > self.ds || self.ds > self.ds_max {
            return Err(BifurcationError::BadArgument {
                name: "ds",
                value: self.ds,
                why: "must lie in [ds_min, ds_max]",
            });
        }
        if self.max_iterations == 0 {
            return Err(BifurcationError::BadArgument {
                name: "max_iterations",
                value: 0.0,
                why: "Newton needs at least one iteration",
            });
        }
        if self.lambda_min.is_nan()
            || self.lambda_max.is_nan()
            || self.lambda_min >= self.lambda_max
        {
            return Err(BifurcationError::BadArgument {
                name: "lambda_min",
                value: self.lambda_min,
                why: "the parameter range must be lambda_min < lambda_max",
            });
        }
        Ok(())
    }
}

/// One point of a branch.
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    /// The parameter.
    pub lambda: f64,
    /// The solution (shooting: the segments' start states, then the period if autonomous).
    pub x: Vec<f64>,
    /// The multipliers ([`ZeroProblem::multipliers`]).
    pub multipliers: Vec<c64>,
    /// All multipliers inside the unit circle.
    pub stable: bool,
    /// Arclength from the branch's start.
    pub arclength: f64,
    /// The unit tangent `(dx/ds, dλ/ds)` (weighted norm).
    pub tangent: Vec<f64>,
}

impl Point {
    /// The number of multipliers outside the unit circle.
    pub fn unstable_multipliers(&self) -> usize {
        self.multipliers.iter().filter(|m| m.norm() > 1.0).count()
    }

    /// The multiplier of largest modulus (of a complex pair, the one with `im ≥ 0`): the one
    /// that leaves the unit circle first. `None` when there are none.
    pub fn critical_multiplier(&self) -> Option<c64> {
        self.multipliers
            .iter()
            .map(|m| if m.im < 0.0 { m.conj() } else { *m })
            .max_by(|p, q| p.norm().total_cmp(&q.norm()))
    }

    /// The distance (max norm) from `state` to the solution's first `state.len()` unknowns: a
    /// shooting orbit's state at phase 0, or a periodic point of a map.
    pub fn distance(&self, state: &[f64]) -> f64 {
        state
            .iter()
            .zip(&self.x)
            .fold(0.0, |m, (p, q)| m.max((p - q).abs()))
    }

    /// Whether `state` has settled onto this solution as onto an attractor: the solution is
    /// stable and `state` lies within `tolerance` of it ([`Point::distance`]). A section point
    /// of a simulation that passes this test is on the periodic orbit, not on an invariant
    /// curve, a locked or a chaotic set near it.
    pub fn attracts(&self, state: &[f64], tolerance: f64) -> bool {
        self.stable && self.distance(state) < tolerance
    }
}

/// A continued branch: its points in order, and the special points found between them.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Branch {
    /// The points, in arclength order.
    pub points: Vec<Point>,
    /// Special points (folds, period doublings, Neimark-Sacker and branch points), each located
    /// between `points[after]` and `points[after + 1]`.
    pub special: Vec<Special>,
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// The weighted inner product of two `(x, λ)` vectors.
pub(crate) fn dot(w: f64, a: &[f64], b: &[f64]) -> f64 {
    let k = a.len() - 1;
    w * (0..k).map(|i| a[i] * b[i]).sum::<f64>() + a[k] * b[k]
}

fn normalise(w: f64, v: &mut [f64]) {
    let n = dot(w, v, v).sqrt();
    v.iter_mut().for_each(|x| *x /= n);
}

/// The solution of `G(x, λ) = 0` at fixed `λ` nearest `x0`, by Newton's method.
pub fn correct<P: ZeroProblem>(
    p: &P,
    x0: &[f64],
    lambda: f64,
    settings: &Settings,
) -> Result<Vec<f64>, BifurcationError> {
    let k = p.unknowns();
    if x0.len() != k {
        return Err(BifurcationError::BadArgument {
            name: "x0",
            value: x0.len() as f64,
            why: "the first guess must have as many entries as the problem has unknowns",
        });
    }
    let reference = x0.to_vec();
    let mut x = x0.to_vec();
    let mut last = f64::INFINITY;
    for _ in 0..settings.max_iterations.max(1) * 2 {
        let (g, j) = jacobian(p, &x, lambda, &reference, settings.linear_solver)?;
        let neg: Vec<f64> = g.iter().map(|v| -v).collect();
        let dx = j.solve(&neg, "Jacobian", lambda)?;
        x.iter_mut().zip(&dx).for_each(|(a, d)| *a += d);
        last = max_abs(&g);
        if max_abs(&dx) <= settings.tolerance * (1.0 + max_abs(&x))
            && last <= settings.tolerance.sqrt()
        {
            return Ok(x);
        }
    }
    Err(BifurcationError::NoConvergence {
        lambda,
        iterations: settings.max_iterations * 2,
        residual: last,
    })
}

/// The solution at fixed `λ` nearest `x0` ([`correct`]) with its multipliers and stability, as
/// a [`Point`] of no branch (arclength 0, no tangent): what a simulation's attractor is checked
/// against ([`Point::attracts`]).
///
/// ```
/// use roadchaos_bifurcation::{MapFamily, PeriodicPoints, correct_point};
/// struct Logistic;
/// impl MapFamily<1> for Logistic {
///     fn map(&self, y: &[f64; 1], r: f64) -> [f64; 1] { [r * y[0] * (1.0 - y[0])] }
///     fn jacobian(&self, y: &[f64; 1], r: f64) -> [[f64; 1]; 1] { [[r * (1.0 - 2.0 * y[0])]] }
/// }
/// let points = PeriodicPoints::new(&Logistic, 1).unwrap();
/// // the fixed point 1 − 1/r attracts at r = 2.5 (multiplier −0.5), not at r = 3.2 (−1.2)
/// let p = correct_point(&points, &[0.5], 2.5, &Default::default()).unwrap();
/// assert!(p.attracts(&[0.6 + 1e-6], 1e-4) && !p.attracts(&[0.61], 1e-4));
/// let q = correct_point(&points, &[0.7], 3.2, &Default::default()).unwrap();
/// assert!(!q.attracts(&[1.0 - 1.0 / 3.2], 1e-4));
/// ```
pub fn correct_point<P: ZeroProblem>(
    p: &P,
    x0: &[f64],
    lambda: f64,
    settings: &Settings,
) -> Result<Point, BifurcationError> {
    let mut z = correct(p, x0, lambda, settings)?;
    z.push(lambda);
    point(p, z, Vec::new(), 0.0)
}

/// A corrected point on the plane `t · (X − X_pred) = 0`, the number of Newton iterations, and
/// the new tangent (oriented along `t`).
pub(crate) fn corrector<P: ZeroProblem>(
    p: &P,
    predicted: &[f64],
    t: &[f64],
    reference: &[f64],
    settings: &Settings,
) -> Result<(Vec<f64>, usize, Vec<f64>), BifurcationError> {
    let k = p.unknowns();
    let w = p.weight();
    let row: Vec<f64> = (0..=k)
        .map(|i| if i < k { w * t[i] } else { t[k] })
        .collect();
    let mut z = predicted.to_vec();
    for it in 1..=settings.max_iterations {
        let (g, j) = bordered(p, &z[..k], z[k], reference, &row, settings.linear_solver)?;
        let mut rhs: Vec<f64> = g.iter().map(|v| -v).collect();
        rhs.push(-dot(
            w,
            t,
            &z.iter()
                .zip(predicted)
                .map(|(a, b)| a - b)
                .collect::<Vec<_>>(),
        ));
        let dz = j.solve(&rhs, "bordered Jacobian", z[k])?;
        z.iter_mut().zip(&dz).for_each(|(a, d)| *a += d);
        if max_abs(&dz) <= settings.tolerance * (1.0 + max_abs(&z)) {
            let (g, j) = bordered(p, &z[..k], z[k], reference, &row, settings.linear_solver)?;
            if max_abs(&g) > settings.tolerance.sqrt() {
                break;
            }
            let mut e = vec![0.0; k + 1];
            e[k] = 1.0;
            let mut tangent = j.solve(&e, "tangent system", z[k])?;
            normalise(w, &mut tangent);
            return Ok((z, it, tangent));
        }
    }
    Err(BifurcationError::NoConvergence {
        lambda: predicted[k],
        iterations: settings.max_iterations,
        residual: f64::NAN,
    })
}

/// The tangent at a solution, oriented so that `λ` moves in the sign of `direction`.
fn first_tangent<P: ZeroProblem>(
    p: &P,
    x: &[f64],
    lambda: f64,
    direction: f64,
    solver: LinearSolver,
) -> Result<Vec<f64>, BifurcationError> {
    let k = p.unknowns();
    let mut e = vec![0.0; k + 1];
    e[k] = 1.0;
    let (_, j) = bordered(p, x, lambda, x, &e, solver)?;
    let mut t = j.solve(&e, "tangent system", lambda)?;
    normalise(p.weight(), &mut t);
    if t[k] * direction < 0.0 {
        t.iter_mut().for_each(|v| *v = -*v);
    }
    Ok(t)
}

pub(crate) fn point<P: ZeroProblem>(
    p: &P,
    z: Vec<f64>,
    tangent: Vec<f64>,
    arclength: f64,
) -> Result<Point, BifurcationError> {
    let k = p.unknowns();
    let lambda = z[k];
    let x = z[..k].to_vec();
    let multipliers = p.multipliers(&x, lambda)?;
    let stable = multipliers.iter().all(|m| m.norm() < 1.0);
    Ok(Point {
        lambda,
        x,
        multipliers,
        stable,
        arclength,
        tangent,
    })
}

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
    continuation_observed(p, x0, lambda0, direction, settings, &|_| {})
}

/// [`continuation`], calling `observe` with every point as it is added (for a progress bar:
/// the observer may run on another thread than the one that reads what it records).
pub fn continuation_observed<P: ZeroProblem>(
    p: &P,
    x0: &[f64],
    lambda0: f64,
    direction: f64,
    settings: &Settings,
    observe: &(dyn Fn(&Point) + Sync),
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
    follow(p, start, settings, &|_| {})
}

fn follow<P: ZeroProblem>(
    p: &P,
    start: Point,
    settings: &Settings,
    observe: &(dyn Fn(&Point) + Sync),
) -> Result<Branch, BifurcationError> {
    observe(&start);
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
                    observe(&next);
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
