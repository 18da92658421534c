//! The largest Lyapunov exponent by the variational equations with periodic renormalisation
//! (Benettin et al. 1980).

use roadchaos_ode::{Discard, Dop853, Integrator, Jacobian, Options, Output, System};

use crate::ChaosError;

/// A system with its tangent dynamics, `[y, δ]` with `δ' = J(t, y) δ`; `M` must be `2N`
/// (checked at compile time).
struct Tangent<'a, S, const N: usize, const M: usize>(&'a S);

impl<S: Jacobian<N>, const N: usize, const M: usize> System<M> for Tangent<'_, S, N, M> {
    #[inline]
    fn rhs(&self, t: f64, z: &[f64; M], dz: &mut [f64; M]) {
        let y: &[f64; N] = z[..N].try_into().expect("M = 2N");
        let mut f = [0.0; N];
        self.0.rhs(t, y, &mut f);
        let mut j = [[0.0; N]; N];
        self.0.jacobian(t, y, &mut j);
        for i in 0..N {
            dz[i] = f[i];
            dz[N + i] = (0..N).map(|k| j[i][k] * z[N + k]).sum();
        }
    }
}

/// Settings of [`largest_lyapunov`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LyapunovSettings {
    /// Time integrated before the exponent is accumulated (the tangent vector aligns meanwhile).
    pub transient: f64,
    /// Time over which the exponent is averaged.
    pub duration: f64,
    /// Interval between renormalisations of the tangent vector.
    pub renormalise_every: f64,
    /// Tolerance of the DOP853 integration (relative and absolute).
    pub tolerance: f64,
}

impl LyapunovSettings {
    /// The settings of a forced oscillator's exponents: renormalised once per forcing period
    /// `2π / omega` (the stroboscopic map's step), averaged over `duration` after `transient`,
    /// DOP853 at `tolerance`.
    pub fn per_forcing_period(transient: f64, duration: f64, omega: f64, tolerance: f64) -> Self {
        Self {
            transient,
            duration,
            renormalise_every: std::f64::consts::TAU / omega,
            tolerance,
        }
    }

    /// Refuses a duration, interval or tolerance that is not finite and positive.
    pub(crate) fn check(&self) -> Result<(), ChaosError> {
        for (name, v) in [
            ("duration", self.duration),
            ("renormalise_every", self.renormalise_every),
            ("tolerance", self.tolerance),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(ChaosError::NonPositive { name, value: v });
            }
        }
        Ok(())
    }
}

impl Default for LyapunovSettings {
    fn default() -> Self {
        Self {
            transient: 10.0,
            duration: 1000.0,
            renormalise_every: 1.0,
            tolerance: 1e-10,
        }
    }
}

/// The largest Lyapunov exponent `λ = lim (1/T) ln |δ(T)| / |δ(0)|`, integrating the variational
/// equations beside the trajectory (DOP853) and renormalising the tangent vector every
/// `renormalise_every` time units (Benettin, Galgani, Giorgilli & Strelcyn, Meccanica 15, 1980).
/// Returns `(λ, final state)`. `M` must be `2 N`.
///
/// ```
/// use roadchaos_chaos::{LyapunovSettings, largest_lyapunov};
/// use roadchaos_ode::{Jacobian, System};
/// // y' = -y has λ = -1
/// struct Decay;
/// impl System<1> for Decay { fn rhs(&self, _t: f64, y: &[f64; 1], d: &mut [f64; 1]) { d[0] = -y[0]; } }
/// impl Jacobian<1> for Decay { fn jacobian(&self, _t: f64, _y: &[f64; 1], j: &mut [[f64; 1]; 1]) { j[0][0] = -1.0; } }
/// let (l, _) = largest_lyapunov::<_, 1, 2>(&Decay, 0.0, [1.0], [1.0], &LyapunovSettings::default()).unwrap();
/// assert!((l + 1.0).abs() < 1e-8);
/// ```
pub fn largest_lyapunov<S: Jacobian<N>, const N: usize, const M: usize>(
    sys: &S,
    t0: f64,
    y0: [f64; N],
    tangent0: [f64; N],
    settings: &LyapunovSettings,
) -> Result<(f64, [f64; N]), ChaosError> {
    const { assert!(M == 2 * N, "M must be 2 N") };
    settings.check()?;
    let norm0 = tangent0.iter().map(|v| v * v).sum::<f64>().sqrt();
    if norm0 == 0.0 || !norm0.is_finite() {
        return Err(ChaosError::ZeroTangent);
    }
    let mut z = [0.0; M];
    z[..N].copy_from_slice(&y0);
    for i in 0..N {
        z[N + i] = tangent0[i] / norm0;
    }
    let mut integrator = Integrator::new(
        Dop853::new(),
        Options::default()
            .rtol(settings.tolerance)
            .atol(settings.tolerance),
    );
    let tangent = Tangent::<S, N, M>(sys);
    let mut t = t0;
    let mut sum = 0.0;
    let mut accumulated = 0.0;
    let end = t0 + settings.transient.max(0.0) + settings.duration;
    while t < end - 1e-12 {
        let t1 = (t + settings.renormalise_every).min(end);
        z = integrator
            .solve(&tangent, t, z, t1, Output::None, &mut Discard)?
            .y;
        let norm = z[N..].iter().map(|v| v * v).sum::<f64>().sqrt();
        if t >= t0 + settings.transient.max(0.0) - 1e-12 {
            sum += norm.ln();
            accumulated += t1 - t;
        }
        for v in &mut z[N..] {
            *v /= norm;
        }
        t = t1;
    }
    let mut y = [0.0; N];
    y.copy_from_slice(&z[..N]);
    Ok((sum / accumulated, y))
}
