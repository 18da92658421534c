//! Periodic orbits of flows by multiple shooting, their monodromy matrices and Floquet
//! multipliers.
//!
//! An orbit of period `T` is cut into `M` segments of length `h = T/M` starting at the states
//! `y_0 … y_{M−1}` (the unknowns); the equations are `φ(t_m, y_m; h) − y_{m+1} = 0` with
//! `y_M = y_0`. Their Jacobian has the segments' flow Jacobians `Φ_m` (from the variational
//! equations) on the block diagonal and `−I` beside them. A forced orbit's period is a multiple
//! `k` of the forcing period; an autonomous orbit's period `T` is one more unknown, fixed by the
//! Poincaré phase condition `f(y_0*) · (y_0 − y_0*) = 0` against the previous point `y_0*`.
//! The monodromy matrix is `Φ_{M−1} ⋯ Φ_0`; its eigenvalues are the Floquet multipliers.

use faer::sparse::Triplet;
use faer::{Mat, c64};
use roadchaos_ode::{Discard, Dop853, Integrator, Options, Output, System, Variational};

use crate::problem::{Doubling, Stability, ZeroProblem, eigenvalues, null_vector};
use crate::{BifurcationError, Family};

/// Periodic orbits of a [`Family`] by multiple shooting (see the module's documentation). `A`
/// must be `N (N + 1)`, the size of the variational system.
///
/// ```
/// use roadchaos_bifurcation::{Forced, PeriodicOrbits, ZeroProblem, correct};
/// use roadchaos_ode::{Jacobian, System};
/// // x'' + 0.2 x' + x = a cos t: the orbit has amplitude a / 0.2, multipliers e^{−0.1 · 2π ± i…}
/// struct Linear(f64);
/// impl System<2> for Linear {
///     fn rhs(&self, t: f64, y: &[f64; 2], d: &mut [f64; 2]) {
///         d[0] = y[1];
///         d[1] = -0.2 * y[1] - y[0] + self.0 * t.cos();
///     }
/// }
/// impl Jacobian<2> for Linear {
///     fn jacobian(&self, _t: f64, _y: &[f64; 2], j: &mut [[f64; 2]; 2]) {
///         *j = [[0.0, 1.0], [-1.0, -0.2]];
///     }
/// }
/// let family = Forced { system: Linear, period: |_a: f64| std::f64::consts::TAU };
/// let orbits = PeriodicOrbits::<_, 2, 6>::new(&family, 4, 0.1).unwrap();
/// let x = correct(&orbits, &vec![0.0; 8], 0.1, &Default::default()).unwrap();
/// // y(t) = (a / 0.2) sin t: y(0) = 0, y'(0) = a / 0.2
/// assert!(x[0].abs() < 1e-9 && (x[1] - 0.5).abs() < 1e-9);
/// let mu = orbits.multipliers(&x, 0.1).unwrap();
/// assert!(mu.iter().all(|m| (m.norm() - (-0.2 * std::f64::consts::PI).exp()).abs() < 1e-9));
/// ```
#[derive(Debug, Clone, Copy)]
pub struct PeriodicOrbits<F, const N: usize, const A: usize> {
    family: F,
    segments: usize,
    periods: usize,
    autonomous: bool,
    tolerance: f64,
}

impl<F: Family<N>, const N: usize, const A: usize> PeriodicOrbits<F, N, A> {
    /// Orbits of `family` with `segments` shooting segments, one forcing period long (forced) or
    /// of a period of their own (autonomous: as `family.forcing_period(lambda)` says at
    /// `lambda`), integrated by DOP853 to a tolerance of `1e-11`.
    pub fn new(family: F, segments: usize, lambda: f64) -> Result<Self, BifurcationError> {
        const { assert!(A == N * (N + 1), "A must be N (N + 1)") };
        if segments == 0 {
            return Err(BifurcationError::BadArgument {
                name: "segments",
                value: 0.0,
                why: "at least one shooting segment",
            });
        }
        let autonomous = family.forcing_period(lambda).is_none();
        Ok(Self {
            family,
            segments,
            periods: 1,
            autonomous,
            tolerance: 1e-11,
        })
    }

    /// The same orbits spanning `k` forcing periods (subharmonics of order `k`).
    pub fn with_periods(mut self, k: usize) -> Result<Self, BifurcationError> {
        if k == 0 {
            return Err(BifurcationError::BadArgument {
                name: "periods",
                value: 0.0,
                why: "an orbit spans at least one forcing period",
            });
        }
        self.periods = k;
        Ok(self)
    }

    /// The integration tolerance (relative and absolute) of the segments.
    pub fn tolerance(&self) -> f64 {
        self.tolerance
    }

    /// The same orbits with segments integrated to `tolerance` (relative and absolute).
    pub fn with_tolerance(mut self, tolerance: f64) -> Result<Self, BifurcationError> {
        self.tolerance = crate::error::positive("tolerance", tolerance)?;
        Ok(self)
    }

    /// Shooting segments `M`.
    pub fn segments(&self) -> usize {
        self.segments
    }

    /// Whether the orbits are autonomous (their period an unknown).
    pub fn is_autonomous(&self) -> bool {
        self.autonomous
    }

    /// The period of the orbit `x` at `lambda`.
    pub fn period(&self, x: &[f64], lambda: f64) -> f64 {
        match self.family.forcing_period(lambda) {
            Some(t) if !self.autonomous => t * self.periods as f64,
            _ => x[N * self.segments],
        }
    }

    /// The Floquet exponents `ln |μ_i| / T` of the orbit `x` at `lambda` (its multipliers `μ_i`,
    /// [`ZeroProblem::multipliers`], and period `T`, [`PeriodicOrbits::period`]), largest first:
    /// the Lyapunov spectrum of a trajectory on the orbit (a complex pair of multipliers gives
    /// an equal pair of exponents).
    pub fn floquet_exponents(&self, x: &[f64], lambda: f64) -> Result<Vec<f64>, BifurcationError> {
        let period = self.period(x, lambda);
        let mut exponents: Vec<f64> = self
            .multipliers(x, lambda)?
            .iter()
            .map(|m| m.norm().ln() / period)
            .collect();
        exponents.sort_by(|p, q| q.total_cmp(p));
        Ok(exponents)
    }

    /// The unknowns of the orbit through `y0` at `lambda` (forced), or with period `period`
    /// (autonomous): each segment's start found by integrating from `y0`. A first guess for
    /// [`correct`](crate::correct).
    pub fn guess(
        &self,
        y0: [f64; N],
        lambda: f64,
        period: Option<f64>,
    ) -> Result<Vec<f64>, BifurcationError> {
        let t = match (self.autonomous, period) {
            (true, Some(t)) => crate::error::positive("period", t)?,
            (true, None) => {
                return Err(BifurcationError::BadArgument {
                    name: "period",
                    value: f64::NAN,
                    why: "an autonomous orbit's guess needs its period",
                });
            }
            (false, _) => self.family.forcing_period(lambda).unwrap_or(1.0) * self.periods as f64,
        };
        let sys = self.family.system(lambda);
        let h = t / self.segments as f64;
        let mut x = Vec::with_capacity(self.unknowns());
        let mut y = y0;
        for m in 0..self.segments {
            x.extend_from_slice(&y);
            y = self.flow(&sys, m as f64 * h, y, h)?;
        }
        if self.autonomous {
            x.push(t);
        }
        Ok(x)
    }

    fn integrator<const K: usize>(&self) -> Integrator<Dop853<K>, K> {
        Integrator::new(
            Dop853::new(),
            Options::default()
                .rtol(self.tolerance)
                .atol(self.tolerance)
                .max_steps(1_000_000),
        )
    }

    fn flow(
        &self,
        sys: &F::System,
        t0: f64,
        y: [f64; N],
        h: f64,
    ) -> Result<[f64; N], BifurcationError> {
        Ok(self
            .integrator::<N>()
            .solve(sys, t0, y, t0 + h, Output::None, &mut Discard)?
            .y)
    }

    /// The end of a segment and its flow Jacobian (row-major).
    fn flow_jacobian(
        &self,
        sys: &F::System,
        t0: f64,
        y: [f64; N],
        h: f64,
    ) -> Result<([f64; N], [[f64; N]; N]), BifurcationError> {
        let v = Variational::<F::System, N, A>::new(sys);
        let z = self
            .integrator::<A>()
            .solve(&v, t0, v.start(&y), t0 + h, Output::None, &mut Discard)?
            .y;
        Ok((
            Variational::<F::System, N, A>::state(&z),
            Variational::<F::System, N, A>::matrix(&z),
        ))
    }

    fn segment(x: &[f64], m: usize) -> [f64; N] {
        let mut y = [0.0; N];
        y.copy_from_slice(&x[m * N..(m + 1) * N]);
        y
    }

    /// The segments' flow Jacobians `Φ_m` of the orbit `x` at `lambda`.
    fn segment_jacobians(
        &self,
        x: &[f64],
        lambda: f64,
    ) -> Result<Vec<[[f64; N]; N]>, BifurcationError> {
        let sys = self.family.system(lambda);
        let h = self.period(x, lambda) / self.segments as f64;
        (0..self.segments)
            .map(|m| {
                self.flow_jacobian(&sys, m as f64 * h, Self::segment(x, m), h)
                    .map(|(_, j)| j)
            })
            .collect()
    }

    /// The monodromy matrix `Φ_{M−1} ⋯ Φ_0` of the orbit `x` at `lambda` (`N × N`).
    pub fn monodromy(&self, x: &[f64], lambda: f64) -> Result<Mat<f64>, BifurcationError> {
        let mut m = Mat::<f64>::identity(N, N);
        for j in self.segment_jacobians(x, lambda)? {
            let phi = Mat::<f64>::from_fn(N, N, |r, c| j[r][c]);
            m = &phi * &m;
        }
        Ok(m)
    }

    /// The largest `|y_component|` on the orbit `x` at `lambda`, sampled 64 times per segment
    /// on the dense output: the amplitude of a frequency-response curve.
    pub fn amplitude(
        &self,
        x: &[f64],
        lambda: f64,
        component: usize,
    ) -> Result<f64, BifurcationError> {
        let sys = self.family.system(lambda);
        let h = self.period(x, lambda) / self.segments as f64;
        let mut max = 0.0f64;
        for m in 0..self.segments {
            let t0 = m as f64 * h;
            self.integrator::<N>().solve(
                &sys,
                t0,
                Self::segment(x, m),
                t0 + h,
                Output::Grid { dt: h / 64.0 },
                &mut |_, y: &[f64; N]| max = max.max(y[component].abs()),
            )?;
        }
        Ok(max)
    }

    /// [`amplitude`](Self::amplitude) of every point of a branch of these orbits, and of every
    /// special point: `(points, special points)`, in the branch's order.
    pub fn branch_amplitudes(
        &self,
        branch: &crate::Branch,
        component: usize,
    ) -> Result<(Vec<f64>, Vec<f64>), BifurcationError> {
        let amp = |p: &crate::Point| self.amplitude(&p.x, p.lambda, component);
        Ok((
            branch.points.iter().map(amp).collect::<Result<_, _>>()?,
            branch
                .special
                .iter()
                .map(|s| amp(&s.point))
                .collect::<Result<_, _>>()?,
        ))
    }
}

impl<F: Family<N>, const N: usize, const A: usize> PeriodicOrbits<F, N, A> {
    /// `G(x, λ)` into `g`, and, when `put` is given, each entry of the Jacobian to it as
    /// `(row, column, value)` (repeated positions add up: the `−I` of a single segment lands on
    /// its own block).
    fn assemble(
        &self,
        x: &[f64],
        lambda: f64,
        reference: &[f64],
        g: &mut [f64],
        mut put: Option<&mut dyn FnMut(usize, usize, f64)>,
    ) -> Result<(), BifurcationError> {
        let sys = self.family.system(lambda);
        let ms = self.segments;
        let period = self.period(x, lambda);
        if !(period.is_finite() && period > 0.0) {
            return Err(BifurcationError::BadArgument {
                name: "period",
                value: period,
                why: "an orbit's period must be finite and > 0",
            });
        }
        let h = period / ms as f64;
        for m in 0..ms {
            let t0 = m as f64 * h;
            let y = Self::segment(x, m);
            let next = (m + 1) % ms;
            let end = match put.as_deref_mut() {
                Some(put) => {
                    let (end, phi) = self.flow_jacobian(&sys, t0, y, h)?;
                    for r in 0..N {
                        for c in 0..N {
                            put(m * N + r, m * N + c, phi[r][c]);
                        }
                        put(m * N + r, next * N + r, -1.0);
                    }
                    if self.autonomous {
                        let mut f = [0.0; N];
                        sys.rhs(t0 + h, &end, &mut f);
                        for r in 0..N {
                            put(m * N + r, N * ms, f[r] / ms as f64);
                        }
                    }
                    end
                }
                None => self.flow(&sys, t0, y, h)?,
            };
            for r in 0..N {
                g[m * N + r] = end[r] - x[next * N + r];
            }
        }
        if self.autonomous {
            let y_ref = Self::segment(reference, 0);
            let mut f = [0.0; N];
            sys.rhs(0.0, &y_ref, &mut f);
            g[N * ms] = (0..N).map(|r| f[r] * (x[r] - y_ref[r])).sum();
            if let Some(put) = put {
                for r in 0..N {
                    put(N * ms, r, f[r]);
                }
            }
        }
        Ok(())
    }
}

impl<F: Family<N>, const N: usize, const A: usize> ZeroProblem for PeriodicOrbits<F, N, A> {
    fn unknowns(&self) -> usize {
        N * self.segments + usize::from(self.autonomous)
    }

    fn evaluate(
        &self,
        x: &[f64],
        lambda: f64,
        reference: &[f64],
        g: &mut [f64],
        jacobian: Option<&mut Mat<f64>>,
    ) -> Result<(), BifurcationError> {
        match jacobian {
            Some(j) => {
                j.fill(0.0);
                self.assemble(x, lambda, reference, g, Some(&mut |r, c, v| j[(r, c)] += v))
            }
            None => self.assemble(x, lambda, reference, g, None),
        }
    }

    fn evaluate_triplets(
        &self,
        x: &[f64],
        lambda: f64,
        reference: &[f64],
        g: &mut [f64],
        jacobian: &mut Vec<Triplet<usize, usize, f64>>,
    ) -> Result<(), BifurcationError> {
        jacobian.reserve(self.segments * (N * N + N) + N + 1);
        self.assemble(
            x,
            lambda,
            reference,
            g,
            Some(&mut |r, c, v| jacobian.push(Triplet::new(r, c, v))),
        )
    }

    fn multipliers(&self, x: &[f64], lambda: f64) -> Result<Vec<c64>, BifurcationError> {
        let mut mu = eigenvalues(&self.monodromy(x, lambda)?, lambda)?;
        if self.autonomous && !mu.is_empty() {
            // the trivial multiplier of an autonomous orbit (the flow along it)
            let k = (0..mu.len())
                .min_by(|&a, &b| (mu[a] - 1.0).norm().total_cmp(&(mu[b] - 1.0).norm()))
                .expect("non-empty");
            mu.remove(k);
        }
        Ok(mu)
    }

    fn weight(&self) -> f64 {
        1.0 / self.segments as f64
    }
}

/// The monodromy matrix of a forced orbit. An autonomous orbit's monodromy matrix has the
/// trivial multiplier `+1` at every point, so `det(M − I)` vanishes identically there: its
/// bifurcation curves would need the multiplier deflated, which this crate does not do, and
/// asking is an error.
impl<F: Family<N>, const N: usize, const A: usize> Stability for PeriodicOrbits<F, N, A> {
    fn stability_matrix(&self, x: &[f64], lambda: f64) -> Result<Mat<f64>, BifurcationError> {
        if self.autonomous {
            return Err(BifurcationError::BadArgument {
                name: "autonomous",
                value: lambda,
                why: "bifurcation curves of autonomous orbits (trivial multiplier +1) are not supported",
            });
        }
        self.monodromy(x, lambda)
    }
}

impl<F: Family<N> + Clone, const N: usize, const A: usize> Doubling for PeriodicOrbits<F, N, A> {
    type Doubled = Self;

    fn doubled(&self) -> Self {
        Self {
            family: self.family.clone(),
            segments: 2 * self.segments,
            periods: if self.autonomous {
                self.periods
            } else {
                2 * self.periods
            },
            ..*self
        }
    }

    fn doubled_start(
        &self,
        x: &[f64],
        lambda: f64,
    ) -> Result<(Vec<f64>, Vec<f64>), BifurcationError> {
        let jacobians = self.segment_jacobians(x, lambda)?;
        let mut mono = Mat::<f64>::identity(N, N);
        for j in &jacobians {
            mono = &Mat::<f64>::from_fn(N, N, |r, c| j[r][c]) * &mono;
        }
        // the eigenvector of the multiplier −1: the null vector of M + I
        let w0 = null_vector(&(&mono + Mat::<f64>::identity(N, N)), lambda)?;
        let ms = self.segments;
        let mut start = Vec::with_capacity(2 * N * ms + 1);
        let mut direction = Vec::with_capacity(2 * N * ms + 1);
        for copy in [1.0, -1.0] {
            let mut w = w0.clone();
            for (m, j) in jacobians.iter().enumerate() {
                start.extend_from_slice(&x[m * N..(m + 1) * N]);
                direction.extend(w.iter().map(|v| copy * v));
                w = (0..N)
                    .map(|r| (0..N).map(|c| j[r][c] * w[c]).sum())
                    .collect();
            }
        }
        if self.autonomous {
            start.push(2.0 * x[N * ms]);
            direction.push(0.0);
        }
        let norm = direction.iter().map(|v| v * v).sum::<f64>().sqrt();
        direction.iter_mut().for_each(|v| *v /= norm);
        Ok((start, direction))
    }
}
