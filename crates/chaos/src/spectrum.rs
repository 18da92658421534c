//! The whole Lyapunov spectrum by QR re-orthonormalisation (Benettin et al. 1980; Shimada &
//! Nagashima 1979), and the Kaplan-Yorke dimension.

use faer::Mat;
use roadchaos_ode::{Discard, Dop853, Integrator, Jacobian, Options, Output, Variational};

use crate::{ChaosError, LyapunovSettings};

/// The Lyapunov spectrum of a trajectory.
#[derive(Debug, Clone, PartialEq)]
pub struct Spectrum {
    /// The exponents, largest first (1/time).
    pub exponents: Vec<f64>,
    /// The Kaplan-Yorke (Lyapunov) dimension `j + Σ_{i≤j} λ_i / |λ_{j+1}|`, `j` the largest
    /// index whose partial sum is `≥ 0` (0 if `λ_1 < 0`, `N` if every partial sum is `≥ 0`).
    pub kaplan_yorke: f64,
    /// The time over which the exponents were averaged.
    pub time: f64,
}

impl Spectrum {
    /// The sum of the exponents: the mean phase-space contraction rate, the time average of
    /// the Jacobian's trace along the trajectory.
    pub fn sum(&self) -> f64 {
        self.exponents.iter().sum()
    }
}

/// The Kaplan-Yorke dimension of exponents sorted largest first.
pub fn kaplan_yorke(exponents: &[f64]) -> f64 {
    let mut partial = 0.0;
    for (j, &l) in exponents.iter().enumerate() {
        if partial + l < 0.0 {
            return if j == 0 {
                0.0
            } else {
                j as f64 + partial / l.abs()
            };
        }
        partial += l;
    }
    exponents.len() as f64
}

/// The Lyapunov spectrum of the trajectory of `sys` from `(t0, y0)`: the variational equations
/// ([`Variational`], `A = N (N + 1)`) integrated by DOP853 beside the trajectory, the tangent
/// basis re-orthonormalised by a QR factorisation (`faer`) every `renormalise_every`, the
/// exponents the time averages of `ln |R_ii|` after the transient.
///
/// ```
/// use roadchaos_chaos::{LyapunovSettings, lyapunov_spectrum};
/// use roadchaos_ode::{Jacobian, System};
/// // a linear system with eigenvalues 0.5 and −2: exponents 0.5 and −2
/// struct Linear;
/// impl System<2> for Linear {
///     fn rhs(&self, _t: f64, y: &[f64; 2], d: &mut [f64; 2]) { d[0] = 0.5 * y[0] + y[1]; d[1] = -2.0 * y[1]; }
/// }
/// impl Jacobian<2> for Linear {
///     fn jacobian(&self, _t: f64, _y: &[f64; 2], j: &mut [[f64; 2]; 2]) { *j = [[0.5, 1.0], [0.0, -2.0]]; }
/// }
/// let s = LyapunovSettings { transient: 5.0, duration: 40.0, ..LyapunovSettings::default() };
/// let sp = lyapunov_spectrum::<_, 2, 6>(&Linear, 0.0, [1e-3, 1e-3], &s).unwrap();
/// assert!((sp.exponents[0] - 0.5).abs() < 1e-6 && (sp.exponents[1] + 2.0).abs() < 1e-6);
/// ```
pub fn lyapunov_spectrum<S: Jacobian<N>, const N: usize, const A: usize>(
    sys: &S,
    t0: f64,
    y0: [f64; N],
    settings: &LyapunovSettings,
) -> Result<Spectrum, ChaosError> {
    settings.check()?;
    let var = Variational::<S, N, A>::new(sys);
    let mut integrator = Integrator::new(
        Dop853::new(),
        Options::default()
            .rtol(settings.tolerance)
            .atol(settings.tolerance)
            .max_steps(u64::MAX),
    );
    let transient = settings.transient.max(0.0);
    let end = t0 + transient + settings.duration;
    let mut z = var.start(&y0);
    let mut t = t0;
    let mut sums = vec![0.0; N];
    let mut accumulated = 0.0;
    while t < end - 1e-12 {
        let t1 = (t + settings.renormalise_every).min(end);
        z = integrator
            .solve(&var, t, z, t1, Output::None, &mut Discard)?
            .y;
        let phi = Variational::<S, N, A>::matrix(&z);
        let m = Mat::<f64>::from_fn(N, N, |r, c| phi[r][c]);
        let qr = m.qr();
        let (q, r) = (qr.compute_Q(), qr.R());
        let mut columns = [[0.0; N]; N];
        for c in 0..N {
            let d = r[(c, c)];
            let s = if d < 0.0 { -1.0 } else { 1.0 };
            if t >= t0 + transient - 1e-12 {
                sums[c] += d.abs().ln();
            }
            for row in 0..N {
                columns[c][row] = s * q[(row, c)];
            }
        }
        if t >= t0 + transient - 1e-12 {
            accumulated += t1 - t;
        }
        z = var.with_matrix(&Variational::<S, N, A>::state(&z), &columns);
        t = t1;
    }
    let mut exponents: Vec<f64> = sums.iter().map(|s| s / accumulated).collect();
    // the QR columns' order is the exponents' only in the limit: two close exponents (a
    // focus's pair) may come out swapped over a finite time
    exponents.sort_by(|p, q| q.total_cmp(p));
    Ok(Spectrum {
        kaplan_yorke: kaplan_yorke(&exponents),
        exponents,
        time: accumulated,
    })
}
