//! Computed stable and unstable manifolds of the reduced forced oscillator, and the splitting
//! distance between them: the numerical check of the Melnikov prediction.

use nalgebra::{Matrix2, Vector2};
use roadchaos_ode::{Discard, Dop853, Integrator, Options, Output, System};

use crate::error::{check_a3, check_omega, finite};
use crate::{Heteroclinic, MelnikovError};

/// The reduced one-degree-of-freedom equation the Melnikov analysis treats,
/// `ÿ + c ẏ + y + A3 y³ = F cos(ω t + phase)`, state `[y, v]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReducedOscillator {
    /// Damping `c` (the paper's `C1`).
    pub damping: f64,
    /// Cubic stiffness `A3 < 0`.
    pub a3: f64,
    /// Forcing amplitude `F = A ω²`.
    pub force: f64,
    /// Forcing frequency ω.
    pub omega: f64,
    /// Forcing phase (`φ − ψ` for the quarter car).
    pub phase: f64,
}

impl System<2> for ReducedOscillator {
    #[inline]
    fn rhs(&self, t: f64, s: &[f64; 2], ds: &mut [f64; 2]) {
        let [y, v] = *s;
        ds[0] = v;
        ds[1] = -self.damping * v - y - self.a3 * y * y * y
            + self.force * (self.omega * t + self.phase).cos();
    }
}

/// The reduced oscillator with its variational equations, state `[y, v, Φ11, Φ21, Φ12, Φ22]`
/// (the fundamental matrix column by column).
struct Variational(ReducedOscillator);

impl System<6> for Variational {
    #[inline]
    fn rhs(&self, t: f64, s: &[f64; 6], ds: &mut [f64; 6]) {
        let mut f = [0.0; 2];
        self.0.rhs(t, &[s[0], s[1]], &mut f);
        ds[0] = f[0];
        ds[1] = f[1];
        let dfdy = -1.0 - 3.0 * self.0.a3 * s[0] * s[0];
        let c = self.0.damping;
        for col in [2, 4] {
            ds[col] = s[col + 1];
            ds[col + 1] = dfdy * s[col] - c * s[col + 1];
        }
    }
}

/// A hyperbolic periodic orbit of the reduced oscillator, seen on the Poincaré section at phase
/// `t0` (mod `T = 2π/ω`): the fixed point, the monodromy eigenvalues and eigenvectors.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SaddleOrbit {
    /// Section time.
    pub t0: f64,
    /// Fixed point `[y, v]` of the period map at `t0`.
    pub point: [f64; 2],
    /// Unstable multiplier (|λ| > 1).
    pub lambda_u: f64,
    /// Stable multiplier (|λ| < 1).
    pub lambda_s: f64,
    /// Unit unstable eigenvector, oriented towards `y = 0` (into the well).
    pub e_u: [f64; 2],
    /// Unit stable eigenvector, oriented towards `y = 0`.
    pub e_s: [f64; 2],
}

/// Tolerances of the manifold integrations (DOP853).
fn opts<const N: usize>() -> Options<N> {
    Options::default().rtol(1e-12).atol(1e-14)
}

impl ReducedOscillator {
    /// Checks the parameters.
    pub fn validate(&self) -> Result<(), MelnikovError> {
        finite("damping", self.damping)?;
        check_a3(self.a3)?;
        finite("force", self.force)?;
        check_omega(self.omega)?;
        finite("phase", self.phase)?;
        Ok(())
    }

    /// Forcing period `2π/ω`.
    pub fn period(&self) -> f64 {
        std::f64::consts::TAU / self.omega
    }

    /// State at `t1` of the trajectory through `s` at `t0`.
    pub fn flow(&self, t0: f64, s: [f64; 2], t1: f64) -> Result<[f64; 2], MelnikovError> {
        Ok(Integrator::new(Dop853::new(), opts())
            .solve(self, t0, s, t1, Output::None, &mut Discard)?
            .y)
    }

    /// Period map and its Jacobian (monodromy) from `t0` to `t0 + T`.
    fn period_map(&self, t0: f64, s: [f64; 2]) -> Result<([f64; 2], Matrix2<f64>), MelnikovError> {
        let z = Integrator::new(Dop853::new(), opts())
            .solve(
                &Variational(*self),
                t0,
                [s[0], s[1], 1.0, 0.0, 0.0, 1.0],
                t0 + self.period(),
                Output::None,
                &mut Discard,
            )?
            .y;
        Ok(([z[0], z[1]], Matrix2::new(z[2], z[4], z[3], z[5])))
    }

    /// The hyperbolic periodic orbit near the saddle `sign · y_s` (`sign = ±1`) on the section at
    /// `t0`, by Newton's method on `P(x) − x = 0` with the monodromy matrix from the variational
    /// equations.
    pub fn saddle_orbit(&self, sign: f64, t0: f64) -> Result<SaddleOrbit, MelnikovError> {
        self.validate()?;
        let ys = sign.signum() / (-self.a3).sqrt();
        // Initial guess: the saddle plus the linear forced response of
        // δ'' + c δ' + (1 + 3 A3 ys²) δ = F cos(ω t + phase), accurate to O(F²). Starting at the
        // saddle itself would put an O(F) error on the unstable direction, which one period
        // amplifies by λ_u (~370 for the paper's parameters) until the trajectory escapes.
        let (w, c) = (self.omega, self.damping);
        let stiff = 1.0 + 3.0 * self.a3 * ys * ys;
        let (re, im) = (stiff - w * w, c * w);
        let den = re * re + im * im;
        let theta = w * t0 + self.phase;
        // δ = Re[F e^{iθ} / (re + i im)]
        let (cr, ci) = (self.force * re / den, -self.force * im / den);
        let delta = cr * theta.cos() - ci * theta.sin();
        let ddelta = -w * (cr * theta.sin() + ci * theta.cos());
        let mut x = Vector2::new(ys + delta, ddelta);
        let ys = ys.abs();
        let mut residual = f64::INFINITY;
        for it in 0..50 {
            let (px, phi) = self.period_map(t0, [x[0], x[1]])?;
            let r = Vector2::new(px[0], px[1]) - x;
            residual = r.norm();
            if residual < 1e-13 * ys {
                return self.classify(t0, [x[0], x[1]], phi);
            }
            let step =
                (phi - Matrix2::identity())
                    .try_inverse()
                    .ok_or(MelnikovError::NewtonFailed {
                        iterations: it,
                        residual,
                    })?
                    * (-r);
            x += step;
        }
        Err(MelnikovError::NewtonFailed {
            iterations: 50,
            residual,
        })
    }

    fn classify(
        &self,
        t0: f64,
        p: [f64; 2],
        phi: Matrix2<f64>,
    ) -> Result<SaddleOrbit, MelnikovError> {
        let tr = phi.trace();
        let det = phi.determinant();
        let disc = tr * tr - 4.0 * det;
        if disc <= 0.0 {
            return Err(MelnikovError::NotHyperbolic {
                eigenvalues: [f64::NAN, f64::NAN],
            });
        }
        let (l1, l2) = (0.5 * (tr + disc.sqrt()), 0.5 * (tr - disc.sqrt()));
        let (lu, ls) = if l1.abs() >= l2.abs() {
            (l1, l2)
        } else {
            (l2, l1)
        };
        if !(lu.abs() > 1.0 && ls.abs() < 1.0) {
            return Err(MelnikovError::NotHyperbolic {
                eigenvalues: [lu, ls],
            });
        }
        let eig = |l: f64| {
            // (Φ − λ I) e = 0: take the better conditioned of the two rows
            let (a, b, c, d) = (phi[(0, 0)], phi[(0, 1)], phi[(1, 0)], phi[(1, 1)]);
            let e = if b.abs() + (l - a).abs() >= (l - d).abs() + c.abs() {
                Vector2::new(b, l - a)
            } else {
                Vector2::new(l - d, c)
            };
            let e = e.normalize();
            // orient into the well: towards y = 0 from the saddle at p
            let e = if e[0] * p[0] > 0.0 { -e } else { e };
            [e[0], e[1]]
        };
        Ok(SaddleOrbit {
            t0,
            point: p,
            lambda_u: lu,
            lambda_s: ls,
            e_u: eig(lu),
            e_s: eig(ls),
        })
    }

    /// Points of a manifold branch on the section `t0`, grown by iterating a fundamental segment:
    /// `points_per_segment` points `p + s e` with `s` geometric in `[s0, λ s0]` are mapped `k`
    /// times by the period map (forwards for the unstable, backwards for the stable manifold),
    /// `k = 0, …, segments − 1`, in order along the branch. Points that leave `|y| <= bound` are
    /// dropped with everything after them on the branch.
    pub fn manifold(
        &self,
        orbit: &SaddleOrbit,
        unstable: bool,
        s0: f64,
        points_per_segment: usize,
        segments: usize,
        bound: f64,
    ) -> Result<Vec<[f64; 2]>, MelnikovError> {
        let (lambda, e, dir) = if unstable {
            (orbit.lambda_u.abs(), orbit.e_u, 1.0)
        } else {
            (1.0 / orbit.lambda_s.abs(), orbit.e_s, -1.0)
        };
        let n = points_per_segment.max(2);
        let mut current: Vec<[f64; 2]> = (0..n)
            .map(|i| {
                let s = s0 * lambda.powf(i as f64 / (n - 1) as f64);
                [orbit.point[0] + s * e[0], orbit.point[1] + s * e[1]]
            })
            .collect();
        let mut out = Vec::new();
        let t = self.period();
        for _ in 0..segments {
            let mut next = Vec::with_capacity(current.len());
            for &pt in &current {
                if pt[0].abs() > bound {
                    break;
                }
                out.push(pt);
                match self.flow(orbit.t0, pt, orbit.t0 + dir * t) {
                    Ok(q) => next.push(q),
                    Err(_) => break,
                }
            }
            if next.is_empty() {
                break;
            }
            current = next;
        }
        Ok(out)
    }

    /// The splitting distance between the unstable manifold of the left saddle orbit and the
    /// stable manifold of the right one, measured on the section `y = 0` at time `t0`:
    /// `d(t0) = v_u − v_s`, where each manifold's first crossing of `y = 0` with `v > 0` is located
    /// by a scan and Brent's method on the fundamental segment.
    ///
    /// First-order Melnikov theory predicts `d(t0) ≈ M(t0) / |f(q0(0))|` with `|f(q0(0))| = v*(0)`
    /// ([`Splitting::predicted`]).
    pub fn splitting(&self, t0: f64) -> Result<Splitting, MelnikovError> {
        let left = self.saddle_orbit(-1.0, t0)?;
        let right = self.saddle_orbit(1.0, t0)?;
        let v_u = self.crossing(&left, true)?;
        let v_s = self.crossing(&right, false)?;
        let orbit = Heteroclinic::quarter_car(self.a3)?;
        let melnikov = crate::QuarterCarMelnikov {
            force: self.force,
            phase: self.phase,
            damping: self.damping,
            omega: self.omega,
            orbit,
        }
        .closed_form(t0);
        Ok(Splitting {
            t0,
            v_unstable: v_u,
            v_stable: v_s,
            distance: v_u - v_s,
            melnikov,
            speed: orbit.v(0.0),
        })
    }

    /// Velocity where a manifold branch first crosses `y = 0` with `v > 0`.
    fn crossing(&self, orbit: &SaddleOrbit, unstable: bool) -> Result<f64, MelnikovError> {
        let (lambda, e, dir) = if unstable {
            (orbit.lambda_u.abs(), orbit.e_u, 1.0)
        } else {
            (1.0 / orbit.lambda_s.abs(), orbit.e_s, -1.0)
        };
        let s0 = 1e-8;
        let t = self.period();
        let image = |s: f64, k: usize| -> Result<[f64; 2], MelnikovError> {
            let start = [orbit.point[0] + s * e[0], orbit.point[1] + s * e[1]];
            self.flow(orbit.t0 - dir * k as f64 * t, start, orbit.t0)
        };
        let samples = 48;
        for k in 1..=20 {
            let mut prev: Option<(f64, [f64; 2])> = None;
            for i in 0..=samples {
                let s = s0 * lambda.powf(i as f64 / samples as f64);
                // a trajectory that leaves the well blows up: that part of the segment is past
                // the crossing we look for
                let Ok(q) = image(s, k) else { break };
                if let Some((sp, qp)) = prev
                    && qp[0] * q[0] <= 0.0
                    && q[1] > 0.0
                    && qp[1] > 0.0
                {
                    // Brent-free bisection in log s: robust, 60 halvings reach 1e-18 relative
                    let (mut a, mut b, mut ya) = (sp.ln(), s.ln(), qp[0]);
                    for _ in 0..60 {
                        let m = 0.5 * (a + b);
                        let qm = image(m.exp(), k)?;
                        if qm[0] * ya > 0.0 {
                            a = m;
                            ya = qm[0];
                        } else {
                            b = m;
                        }
                    }
                    return Ok(image((0.5 * (a + b)).exp(), k)?[1]);
                }
                if q[0].abs() > 4.0 / (-self.a3).sqrt() {
                    break;
                }
                prev = Some((s, q));
            }
        }
        Err(MelnikovError::NoCrossing {
            manifold: if unstable { "unstable" } else { "stable" },
            periods: 20,
        })
    }
}

/// The measured splitting of the manifolds at one section time, with the Melnikov prediction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Splitting {
    /// Section time.
    pub t0: f64,
    /// Velocity of the unstable manifold (left saddle) on `y = 0`.
    pub v_unstable: f64,
    /// Velocity of the stable manifold (right saddle) on `y = 0`.
    pub v_stable: f64,
    /// `v_unstable − v_stable`.
    pub distance: f64,
    /// `M(t0)` in closed form.
    pub melnikov: f64,
    /// `|f(q0(0))| = v*(0)`, the unperturbed speed on the section.
    pub speed: f64,
}

impl Splitting {
    /// The first-order prediction `M(t0) / v*(0)`.
    pub fn predicted(&self) -> f64 {
        self.melnikov / self.speed
    }
}
