//! Periodic points of maps: `F^k(y; λ) = y`, the same continuation as periodic orbits of flows.

use faer::{Mat, c64};

use crate::problem::{Doubling, Stability, ZeroProblem, eigenvalues, null_vector};
use crate::{BifurcationError, MapFamily};

/// Points of period `k` of a [`MapFamily`]: `G(y, λ) = F^k(y; λ) − y`, with Jacobian
/// `DF^k − I` by the chain rule; the multipliers are the eigenvalues of `DF^k`.
///
/// ```
/// use roadchaos_bifurcation::{MapFamily, PeriodicPoints, ZeroProblem, correct};
/// // the logistic map: the fixed point 1 − 1/r has the multiplier 2 − r
/// struct Logistic;
/// impl MapFamily<1> for Logistic {
///     fn map(&self, y: &[f64; 1], r: f64) -> [f64; 1] { [r * y[0] * (1.0 - y[0])] }
///     fn jacobian(&self, y: &[f64; 1], r: f64) -> [[f64; 1]; 1] { [[r * (1.0 - 2.0 * y[0])]] }
/// }
/// let points = PeriodicPoints::new(&Logistic, 1).unwrap();
/// let x = correct(&points, &[0.5], 2.5, &Default::default()).unwrap();
/// assert!((x[0] - 0.6).abs() < 1e-12);
/// assert!((points.multipliers(&x, 2.5).unwrap()[0].re + 0.5).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, Copy)]
pub struct PeriodicPoints<F, const N: usize> {
    family: F,
    period: usize,
}

impl<F: MapFamily<N>, const N: usize> PeriodicPoints<F, N> {
    /// Points of period `period` (`≥ 1`) of `family`.
    pub fn new(family: F, period: usize) -> Result<Self, BifurcationError> {
        if period == 0 {
            return Err(BifurcationError::BadArgument {
                name: "period",
                value: 0.0,
                why: "a periodic point has period >= 1",
            });
        }
        Ok(Self { family, period })
    }

    /// The period `k`.
    pub fn period(&self) -> usize {
        self.period
    }

    /// `F^k(y)` and `DF^k(y)`.
    fn iterate(&self, y: &[f64], lambda: f64) -> ([f64; N], Mat<f64>) {
        let mut z = [0.0; N];
        z.copy_from_slice(&y[..N]);
        let mut d = Mat::<f64>::identity(N, N);
        for _ in 0..self.period {
            let j = self.family.jacobian(&z, lambda);
            d = &Mat::<f64>::from_fn(N, N, |r, c| j[r][c]) * &d;
            z = self.family.map(&z, lambda);
        }
        (z, d)
    }
}

impl<F: MapFamily<N>, const N: usize> ZeroProblem for PeriodicPoints<F, N> {
    fn unknowns(&self) -> usize {
        N
    }

    fn evaluate(
        &self,
        x: &[f64],
        lambda: f64,
        _reference: &[f64],
        g: &mut [f64],
        jacobian: Option<&mut Mat<f64>>,
    ) -> Result<(), BifurcationError> {
        let (z, d) = self.iterate(x, lambda);
        for r in 0..N {
            g[r] = z[r] - x[r];
        }
        if let Some(j) = jacobian {
            for r in 0..N {
                for c in 0..N {
                    j[(r, c)] = d[(r, c)] - if r == c { 1.0 } else { 0.0 };
                }
            }
        }
        Ok(())
    }

    fn multipliers(&self, x: &[f64], lambda: f64) -> Result<Vec<c64>, BifurcationError> {
        eigenvalues(&self.iterate(x, lambda).1, lambda)
    }
}

impl<F: MapFamily<N>, const N: usize> Stability for PeriodicPoints<F, N> {
    fn stability_matrix(&self, x: &[f64], lambda: f64) -> Result<Mat<f64>, BifurcationError> {
        Ok(self.iterate(x, lambda).1)
    }
}

impl<F: MapFamily<N> + Clone, const N: usize> Doubling for PeriodicPoints<F, N> {
    type Doubled = Self;

    fn doubled(&self) -> Self {
        Self {
            family: self.family.clone(),
            period: 2 * self.period,
        }
    }

    fn doubled_start(
        &self,
        x: &[f64],
        lambda: f64,
    ) -> Result<(Vec<f64>, Vec<f64>), BifurcationError> {
        let (_, d) = self.iterate(x, lambda);
        let w = null_vector(&(&d + Mat::<f64>::identity(N, N)), lambda)?;
        Ok((x.to_vec(), w))
    }
}
