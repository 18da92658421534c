//! Curves of bifurcations in two parameters: where, in the plane `(λ, μ)`, a family's orbits
//! fold, double their period or lose stability to a torus — continued as one more zero problem.
//!
//! At a bifurcation of codimension one the solution `x` of `G(x, λ; μ) = 0` satisfies one more
//! equation, a test function of its stability matrix `A` (the monodromy matrix of a forced
//! orbit, `DF^k` of a map; [`Stability`]):
//!
//! - fold and branch point (a multiplier `+1`): `det(A − I) = 0`;
//! - period doubling (a multiplier `−1`): `det(A + I) = 0`;
//! - Neimark-Sacker (a pair `e^{±iθ}`): `det(A ⊙ A − I) = 0`, with `A ⊙ A` the bialternate
//!   product (the second compound matrix), whose eigenvalues are the products `μ_i μ_j`, `i < j`,
//!   of the multipliers (Guckenheimer, Myers & Sturmfels 1997; Kuznetsov, *Elements of Applied
//!   Bifurcation Theory*, §10.2). It also vanishes where two real multipliers have the product
//!   `1` (a neutral saddle): the points' multipliers tell which.
//!
//! The extended problem `(G, g) = 0` in the unknowns `(x, μ)` and the parameter `λ` is a
//! [`ZeroProblem`] ([`Curve`]) and goes through the same pseudo-arclength continuation as a branch
//! ([`curve_continuation`]): a curve is a branch of it. Its Jacobian is `G`'s own in `x`; the
//! column `∂G/∂μ` and the row of `g` are central differences (each of `g`'s costs one stability
//! matrix, so curves are cheapest with few shooting segments). The test functions are
//! polynomials in `A`'s entries, smooth where the multipliers are not (at a 1:1 resonance, say).

use faer::{Mat, c64};

use crate::linear::residual;
use crate::problem::{Stability, ZeroProblem};
use crate::{BifurcationError, Branch, Kind, Settings};

/// A curve of bifurcations of the kind `kind` in the plane `(λ, μ)`: the zero problem in
/// `(x, μ)` (the slice's unknowns, then `μ`), with `λ` as the continuation parameter.
/// `slices(μ)` is the one-parameter problem in `λ` at the second parameter `μ`.
///
/// ```
/// use roadchaos_bifurcation::{Curve, Kind, MapFamily, PeriodicPoints, Settings, curve_continuation};
/// // the Hénon map x' = 1 − a x² + y, y' = b x: its fixed point doubles its period on the
/// // curve a = 3 (1 − b)² / 4
/// struct Henon { b: f64 }
/// impl MapFamily<2> for Henon {
///     fn map(&self, y: &[f64; 2], a: f64) -> [f64; 2] { [1.0 - a * y[0] * y[0] + y[1], self.b * y[0]] }
///     fn jacobian(&self, y: &[f64; 2], a: f64) -> [[f64; 2]; 2] { [[-2.0 * a * y[0], 1.0], [self.b, 0.0]] }
/// }
/// let curve = Curve::new(Kind::PeriodDoubling, |b| PeriodicPoints::new(Henon { b }, 1), 0.3).unwrap();
/// let settings = Settings { lambda_max: 1.0, tolerance: 1e-12, ..Settings::default() };
/// // the fixed point at a = 0.3675, b = 0.3: x = 0.9333.., y = b x
/// let branch = curve_continuation(&curve, &[0.9, 0.27], 0.3675, 0.3, 1.0, &settings).unwrap();
/// for p in &branch.points {
///     let (a, b) = (p.lambda, curve.second_parameter(p));
///     assert!((a - 0.75 * (1.0 - b).powi(2)).abs() < 1e-9);
/// }
/// ```
#[derive(Debug, Clone, Copy)]
pub struct Curve<S> {
    slices: S,
    kind: Kind,
    unknowns: usize,
    weight: f64,
}

impl<S, P> Curve<S>
where
    S: Fn(f64) -> Result<P, BifurcationError> + Sync,
    P: Stability,
{
    /// The curve of `kind` (fold, period doubling, Neimark-Sacker, or branch point, whose test
    /// is the fold's) of the problems `slices(μ)`; `mu` is any second parameter at which a
    /// slice can be built (it gives the number of unknowns).
    pub fn new(kind: Kind, slices: S, mu: f64) -> Result<Self, BifurcationError> {
        let p = slices(mu)?;
        Ok(Self {
            unknowns: p.unknowns() + 1,
            weight: p.weight(),
            slices,
            kind,
        })
    }

    /// What bifurcates on the curve.
    pub fn kind(&self) -> Kind {
        self.kind
    }

    /// The second parameter `μ` of a point of the curve (the last of its unknowns).
    pub fn second_parameter(&self, point: &crate::Point) -> f64 {
        point.x[self.unknowns - 1]
    }

    /// The test function `g` of the solution `x` of `slice` at `λ` (see the module's
    /// documentation).
    pub fn test(&self, slice: &P, x: &[f64], lambda: f64) -> Result<f64, BifurcationError> {
        let a = slice.stability_matrix(x, lambda)?;
        let n = a.nrows();
        let m = match self.kind {
            Kind::Fold | Kind::BranchPoint => &a - Mat::<f64>::identity(n, n),
            Kind::PeriodDoubling => &a + Mat::<f64>::identity(n, n),
            Kind::NeimarkSacker => {
                let c = bialternate(&a);
                let k = c.nrows();
                c - Mat::<f64>::identity(k, k)
            }
        };
        Ok(if m.nrows() == 0 {
            -1.0
        } else {
            m.determinant()
        })
    }

    /// `G` and `g` at `(x, μ)`.
    fn equations(
        &self,
        z: &[f64],
        lambda: f64,
        reference: &[f64],
    ) -> Result<Vec<f64>, BifurcationError> {
        let k = self.unknowns - 1;
        let slice = (self.slices)(z[k])?;
        let mut g = residual(&slice, &z[..k], lambda, &reference[..k])?;
        g.push(self.test(&slice, &z[..k], lambda)?);
        Ok(g)
    }
}

/// The bialternate product `A ⊙ A` (the second compound matrix): rows and columns indexed by the
/// pairs `p > q`, entries `a_pr a_qs − a_ps a_qr`; its eigenvalues are `μ_i μ_j`, `i < j`.
pub(crate) fn bialternate(a: &Mat<f64>) -> Mat<f64> {
    let n = a.nrows();
    let pairs: Vec<(usize, usize)> = (1..n).flat_map(|p| (0..p).map(move |q| (p, q))).collect();
    Mat::<f64>::from_fn(pairs.len(), pairs.len(), |i, j| {
        let ((p, q), (r, s)) = (pairs[i], pairs[j]);
        a[(p, r)] * a[(q, s)] - a[(p, s)] * a[(q, r)]
    })
}

impl<S, P> ZeroProblem for Curve<S>
where
    S: Fn(f64) -> Result<P, BifurcationError> + Sync,
    P: Stability,
{
    fn unknowns(&self) -> usize {
        self.unknowns
    }

    fn evaluate(
        &self,
        z: &[f64],
        lambda: f64,
        reference: &[f64],
        g: &mut [f64],
        jacobian: Option<&mut Mat<f64>>,
    ) -> Result<(), BifurcationError> {
        let k = self.unknowns - 1;
        let mu = z[k];
        let slice = (self.slices)(mu)?;
        let Some(j) = jacobian else {
            g.copy_from_slice(&self.equations(z, lambda, reference)?);
            return Ok(());
        };
        let mut jx = Mat::<f64>::zeros(k, k);
        slice.evaluate(&z[..k], lambda, &reference[..k], &mut g[..k], Some(&mut jx))?;
        g[k] = self.test(&slice, &z[..k], lambda)?;
        j.fill(0.0);
        for r in 0..k {
            for c in 0..k {
                j[(r, c)] = jx[(r, c)];
            }
        }
        // the column of μ (G and g) and the row of g in x, by central differences
        let d = 1e-6 * mu.abs().max(1.0);
        let mut up = z.to_vec();
        up[k] += d;
        let mut down = z.to_vec();
        down[k] -= d;
        let (gp, gm) = (
            self.equations(&up, lambda, reference)?,
            self.equations(&down, lambda, reference)?,
        );
        for r in 0..=k {
            j[(r, k)] = (gp[r] - gm[r]) / (2.0 * d);
        }
        let mut x = z[..k].to_vec();
        for c in 0..k {
            let h = 1e-6 * x[c].abs().max(1.0);
            let x0 = x[c];
            x[c] = x0 + h;
            let tp = self.test(&slice, &x, lambda)?;
            x[c] = x0 - h;
            let tm = self.test(&slice, &x, lambda)?;
            x[c] = x0;
            j[(k, c)] = (tp - tm) / (2.0 * h);
        }
        Ok(())
    }

    fn multipliers(&self, z: &[f64], lambda: f64) -> Result<Vec<c64>, BifurcationError> {
        let k = self.unknowns - 1;
        (self.slices)(z[k])?.multipliers(&z[..k], lambda)
    }

    fn weight(&self) -> f64 {
        self.weight
    }
}

/// The curve through the bifurcation at `(λ0, μ0)` with the slice's solution near `x0` there
/// (a located [`Special`](crate::Special) point of a branch in `μ` gives both), continued in
/// the direction in which `λ` has the sign of `direction`. The points' `x` hold the slice's
/// unknowns and then `μ` ([`Curve::second_parameter`]); their multipliers are the orbit's, with
/// the critical one on the unit circle. Special points are not detected on curves (the
/// codimension-two points — cusps, resonances, Bogdanov-Takens — are not classified), so
/// `settings.detect` is ignored.
pub fn curve_continuation<S, P>(
    curve: &Curve<S>,
    x0: &[f64],
    lambda0: f64,
    mu0: f64,
    direction: f64,
    settings: &Settings,
) -> Result<Branch, BifurcationError>
where
    S: Fn(f64) -> Result<P, BifurcationError> + Sync,
    P: Stability,
{
    let mut z = x0.to_vec();
    z.push(mu0);
    let settings = Settings {
        detect: false,
        stop_at_special: false,
        ..*settings
    };
    crate::continuation(curve, &z, lambda0, direction, &settings)
}

/// A curve continued both ways from its seed: its points in continuation order, and why a
/// continuation ended early.
#[derive(Debug, Clone, PartialEq)]
pub struct CurveStretch {
    /// The points, from one end to the other, through the seed.
    pub points: Vec<crate::Point>,
    /// One line per direction that ended before its range did (a step underflow, an error).
    pub notes: Vec<String>,
}

/// The curve through the seed `(λ0, μ0)` (the slice's solution near `x0`), continued both ways
/// in `λ` ([`curve_continuation`]) and cut to its stretch through the seed on which `inside(μ)`
/// holds (empty if the seed itself is outside). A continuation that stops early keeps its points
/// so far and says why in the notes.
pub fn curve_through<S, P>(
    curve: &Curve<S>,
    x0: &[f64],
    lambda0: f64,
    mu0: f64,
    settings: &Settings,
    inside: impl Fn(f64) -> bool,
) -> CurveStretch
where
    S: Fn(f64) -> Result<P, BifurcationError> + Sync,
    P: Stability,
{
    let mut notes = Vec::new();
    let mut points_of = |r: Result<Branch, BifurcationError>| match r {
        Ok(b) => b.points,
        Err(BifurcationError::StepUnderflow { branch, .. }) => {
            notes.push(format!(
                "stopped by step underflow after {} points",
                branch.points.len()
            ));
            branch.points
        }
        Err(e) => {
            notes.push(e.to_string());
            Vec::new()
        }
    };
    let mut down = points_of(curve_continuation(curve, x0, lambda0, mu0, -1.0, settings));
    let up = points_of(curve_continuation(curve, x0, lambda0, mu0, 1.0, settings));
    down.reverse();
    let seed = down.len().saturating_sub(1);
    let skip = usize::from(!down.is_empty());
    let mut points = down;
    points.extend(up.into_iter().skip(skip));
    let ok = |p: &crate::Point| inside(curve.second_parameter(p));
    let points = match points.get(seed) {
        Some(p) if ok(p) => {
            let (mut lo, mut hi) = (seed, seed);
            while lo > 0 && ok(&points[lo - 1]) {
                lo -= 1;
            }
            while hi + 1 < points.len() && ok(&points[hi + 1]) {
                hi += 1;
            }
            points[lo..=hi].to_vec()
        }
        _ => Vec::new(),
    };
    CurveStretch { points, notes }
}

#[cfg(test)]
mod tests {
    use super::bialternate;
    use faer::Mat;

    #[test]
    fn bialternate_eigenvalues_are_the_pairwise_products() {
        // upper triangular: eigenvalues on the diagonal, so the compound's are their products
        let a = Mat::<f64>::from_fn(4, 4, |r, c| match (r, c) {
            (r, c) if r == c => [0.5, -2.0, 3.0, 0.25][r],
            (r, c) if r < c => (r + 2 * c) as f64 * 0.1,
            _ => 0.0,
        });
        let d = [0.5, -2.0, 3.0, 0.25];
        let mut want: Vec<f64> = (0..4)
            .flat_map(|i| ((i + 1)..4).map(move |j| d[i] * d[j]))
            .collect();
        let mut got: Vec<f64> = bialternate(&a)
            .eigenvalues()
            .unwrap()
            .iter()
            .map(|z| z.re)
            .collect();
        want.sort_by(f64::total_cmp);
        got.sort_by(f64::total_cmp);
        for (g, w) in got.iter().zip(&want) {
            assert!((g - w).abs() < 1e-12, "{got:?} vs {want:?}");
        }
        assert_eq!(got.len(), 6);
    }
}
