//! What a one-step method must provide to the driver, and the shared explicit Runge-Kutta
//! kernels.

use crate::System;

/// Parameters of Hairer's PI step-size controller (HNW I, Sec. II.4; `dopri5.f`, `dop853.f`).
///
/// After a step with scaled error `err`, the new step is `h / fac` with
/// `fac = clamp(err^expo1 / err_old^beta / safety, 1/fac_max, 1/fac_min)` and
/// `expo1 = 1/q - beta * beta_weight`, where `q` is the order used for control.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Controller {
    /// Safety factor (Hairer: 0.9).
    pub safety: f64,
    /// Smallest ratio `h_new / h` (Hairer's `fac1`).
    pub fac_min: f64,
    /// Largest ratio `h_new / h` (Hairer's `fac2`).
    pub fac_max: f64,
    /// Weight of the previous error (PI part, Hairer's `beta`; 0 gives a plain I controller).
    pub beta: f64,
    /// Exponent of the current error, `expo1`.
    pub expo1: f64,
}

/// A one-step method the [`Integrator`](crate::Integrator) can drive.
///
/// The method owns its stage buffers, so a step allocates nothing. Implemented by [`Rk4`](crate::Rk4),
/// [`Dopri5`](crate::Dopri5) and [`Dop853`](crate::Dop853); it is public so that a user can drive
/// another tableau through the same driver, events and outputs.
pub trait Method<const N: usize> {
    /// Short name used in messages.
    const NAME: &'static str;
    /// Classical order of the propagated solution.
    const ORDER: u32;
    /// Order of the dense-output interpolant (its local error is `O(h^(DENSE_ORDER + 1))`).
    const DENSE_ORDER: u32;
    /// Whether [`Method::attempt`] returns a meaningful error estimate (adaptive stepping).
    const HAS_ERROR_ESTIMATE: bool;
    /// Right-hand-side evaluations made by one call to [`Method::attempt`].
    const ATTEMPT_EVALS: u64;
    /// Default step-size controller.
    fn controller(&self) -> Controller;
    /// Attempts a step of size `h` from `(t, y)`, where `f0 = f(t, y)`. Writes the candidate
    /// solution into `y_new` and returns the scaled error norm (`<= 1` means acceptable; 0 for
    /// methods without an estimate). `rtol`, `atol` are per component.
    fn attempt<S: System<N>>(
        &mut self,
        sys: &S,
        t: f64,
        y: &[f64; N],
        f0: &[f64; N],
        h: f64,
        rtol: &[f64; N],
        atol: &[f64; N],
        y_new: &mut [f64; N],
    ) -> f64;
    /// Called once the last attempt is accepted: writes `f(t + h, y_new)` into `f_new` (reused
    /// from the stages where the method is FSAL) and, when `dense`, prepares the interpolant of
    /// the step. Returns the number of right-hand-side evaluations it made.
    fn accept<S: System<N>>(
        &mut self,
        sys: &S,
        t: f64,
        y: &[f64; N],
        y_new: &[f64; N],
        h: f64,
        f_new: &mut [f64; N],
        dense: bool,
    ) -> u64;
    /// Dense output of the last accepted step at `t + theta * h`, `theta` in `[0, 1]`.
    fn interpolate(&self, theta: f64, out: &mut [f64; N]);
}

/// Computes stages `s = s1, s2, …` in order: `ys = y + h Σ_j A[s][j] k[j]`, then
/// `k[s] = f(t + C[s] h, ys)`. Written out per stage with literal indices so that every
/// coefficient is a compile-time constant (a loop over `s` is not unrolled by LLVM, and the
/// zero coefficients would then cost a multiply-add and a branch each).
macro_rules! explicit_stages {
    ($self:ident, $sys:ident, $t:ident, $y:ident, $h:ident; $($s:literal)+) => {
        $(
            $crate::method::stage($y, $h, &$self.k, &A[$s], $s, &mut $self.ys);
            $sys.rhs($t + C[$s] * $h, &$self.ys, &mut $self.k[$s]);
        )+
    };
}
pub(crate) use explicit_stages;

/// `out = y + h * sum_{j < s} row[j] * k[j]`. Zero coefficients are skipped; with a constant
/// `row` and after inlining the test folds away, so the stage costs only its non-zero terms.
#[inline(always)]
pub(crate) fn stage<const N: usize, const S: usize>(
    y: &[f64; N],
    h: f64,
    k: &[[f64; N]; S],
    row: &[f64; S],
    s: usize,
    out: &mut [f64; N],
) {
    for i in 0..N {
        let mut acc = 0.0;
        for j in 0..s {
            if row[j] != 0.0 {
                acc += row[j] * k[j][i];
            }
        }
        out[i] = y[i] + h * acc;
    }
}

/// `sum_{j < s} row[j] * k[j][i]` for one component `i`.
#[inline(always)]
pub(crate) fn combine<const N: usize, const S: usize>(
    k: &[[f64; N]; S],
    row: &[f64; S],
    s: usize,
    i: usize,
) -> f64 {
    let mut acc = 0.0;
    for j in 0..s {
        if row[j] != 0.0 {
            acc += row[j] * k[j][i];
        }
    }
    acc
}

/// Error weight `atol + rtol * max(|y|, |y_new|)` of Hairer's codes.
#[inline(always)]
pub(crate) fn weight(rtol: f64, atol: f64, y: f64, y_new: f64) -> f64 {
    atol + rtol * y.abs().max(y_new.abs())
}

/// The three leading Hermite-type coefficients shared by the interpolants of this crate:
/// `F0 = Δy`, `F1 = h f0 − Δy`, `F2 = 2Δy − h (f0 + f1)`, so that
/// `y(θ) = y0 + θ (F0 + (1−θ) (F1 + θ (F2 + …)))` matches `y` and `f` at both ends.
#[inline(always)]
pub(crate) fn hermite_head<const N: usize>(
    y: &[f64; N],
    y_new: &[f64; N],
    f0: &[f64; N],
    f1: &[f64; N],
    h: f64,
    f: &mut [[f64; N]],
) {
    for i in 0..N {
        let dy = y_new[i] - y[i];
        f[0][i] = dy;
        f[1][i] = h * f0[i] - dy;
        f[2][i] = 2.0 * dy - h * (f0[i] + f1[i]);
    }
}

/// Evaluates `y0 + θ (F0 + (1−θ) (F1 + θ (F2 + (1−θ) (F3 + …))))` (Hairer's `contd5`/`contd8`).
#[inline(always)]
pub(crate) fn horner_alternating<const N: usize>(
    y0: &[f64; N],
    f: &[[f64; N]],
    theta: f64,
    out: &mut [f64; N],
) {
    let t1 = 1.0 - theta;
    for i in 0..N {
        let mut acc = 0.0;
        for (r, fr) in f.iter().enumerate().rev() {
            acc += fr[i];
            acc *= if r % 2 == 0 { theta } else { t1 };
        }
        out[i] = y0[i] + acc;
    }
}
