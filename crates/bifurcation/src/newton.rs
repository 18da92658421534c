//! Newton's method for the zero problem: at a fixed parameter ([`correct`]) and on the plane
//! through a predicted point orthogonal to the tangent (Keller's pseudo-arclength corrector),
//! with the tangent of the corrected point; the weighted inner product of `(x, λ)` vectors
//! ([`ZeroProblem::weight`]).

use crate::BifurcationError;
use crate::branch::Point;
use crate::linear::{LinearSolver, bordered, jacobian};
use crate::problem::ZeroProblem;
use crate::settings::Settings;

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// The weighted inner product of two `(x, λ)` vectors.
pub(crate) fn dot(w: f64, a: &[f64], b: &[f64]) -> f64 {
    let k = a.len() - 1;
    w * (0..k).map(|i| a[i] * b[i]).sum::<f64>() + a[k] * b[k]
}

pub(crate) fn normalise(w: f64, v: &mut [f64]) {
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
pub(crate) fn first_tangent<P: ZeroProblem>(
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
