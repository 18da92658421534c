//! The right-hand side of `y' = f(t, y)`.

/// A first-order system `y' = f(t, y)` with a state of `N` components.
///
/// The state is a plain `[f64; N]`: it is `Copy`, needs no allocation, and the compiler unrolls
/// the per-component loops of the steppers for small `N` (`N = 4`, say). Callers
/// that work in nalgebra convert with `SVector::from(y)` / `.into()` at no cost.
///
/// Any closure `Fn(f64, &[f64; N], &mut [f64; N])` is a `System`.
///
/// ```
/// use roadchaos_ode::System;
/// let decay = |_t: f64, y: &[f64; 1], dy: &mut [f64; 1]| dy[0] = -y[0];
/// let mut dy = [0.0];
/// decay.rhs(0.0, &[2.0], &mut dy);
/// assert_eq!(dy, [-2.0]);
/// ```
pub trait System<const N: usize> {
    /// Writes `f(t, y)` into `dy`. Called many times per step: it should not allocate.
    fn rhs(&self, t: f64, y: &[f64; N], dy: &mut [f64; N]);

    /// How many Jacobian evaluations one [`System::rhs`] call makes (0 for a plain system; 1 for
    /// [`Variational`](crate::Variational), whose right-hand side is the tangent flow). The
    /// driver reports `rhs_evals × this` as [`Stats::jac_evals`](crate::Stats::jac_evals).
    const JACOBIAN_EVALS_PER_RHS: u64 = 0;
}

impl<F, const N: usize> System<N> for F
where
    F: Fn(f64, &[f64; N], &mut [f64; N]),
{
    #[inline(always)]
    fn rhs(&self, t: f64, y: &[f64; N], dy: &mut [f64; N]) {
        self(t, y, dy)
    }
}

/// A [`System`] that also knows its Jacobian `∂f/∂y` (for variational equations: Lyapunov
/// exponents, monodromy matrices).
pub trait Jacobian<const N: usize>: System<N> {
    /// Writes `∂f_i/∂y_j` at `(t, y)` into `jac[i][j]`.
    fn jacobian(&self, t: f64, y: &[f64; N], jac: &mut [[f64; N]; N]);
}
