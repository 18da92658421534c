//! One-parameter families of systems: what continuation and diagrams vary.

use roadchaos_ode::Jacobian;

/// A family of ODE systems `y' = f(t, y; λ)` in one parameter `λ` (a forcing amplitude, a
/// frequency, a damping): the system at each `λ` with its Jacobian, and its forcing period if it
/// is periodically forced (`None` for an autonomous system, whose periodic orbits have a period
/// of their own).
pub trait Family<const N: usize>: Sync {
    /// The system at one parameter value.
    type System: Jacobian<N> + Sync;
    /// The system at `lambda`.
    fn system(&self, lambda: f64) -> Self::System;
    /// The forcing period at `lambda` (`2π/ω`), or `None` if the system is autonomous.
    fn forcing_period(&self, lambda: f64) -> Option<f64>;
}

/// A borrowed family is a family: problems may own their family or borrow it.
impl<T: Family<N>, const N: usize> Family<N> for &T {
    type System = T::System;
    fn system(&self, lambda: f64) -> T::System {
        (**self).system(lambda)
    }
    fn forcing_period(&self, lambda: f64) -> Option<f64> {
        (**self).forcing_period(lambda)
    }
}

/// A periodically forced family from two closures: the system at `λ`, and the forcing period at
/// `λ` (constant when `λ` is an amplitude, `2π/λ` when it is the frequency).
///
/// ```
/// use roadchaos_bifurcation::{Family, Forced};
/// use roadchaos_ode::{Jacobian, System};
/// // x'' + 0.1 x' + x = a cos 2t, the amplitude a as the parameter
/// struct Linear(f64);
/// impl System<2> for Linear {
///     fn rhs(&self, t: f64, y: &[f64; 2], d: &mut [f64; 2]) {
///         d[0] = y[1];
///         d[1] = -0.1 * y[1] - y[0] + self.0 * (2.0 * t).cos();
///     }
/// }
/// impl Jacobian<2> for Linear {
///     fn jacobian(&self, _t: f64, _y: &[f64; 2], j: &mut [[f64; 2]; 2]) {
///         *j = [[0.0, 1.0], [-1.0, -0.1]];
///     }
/// }
/// let family = Forced { system: Linear, period: |_a: f64| std::f64::consts::PI };
/// assert_eq!(family.forcing_period(0.3), Some(std::f64::consts::PI));
/// ```
#[derive(Debug, Clone, Copy)]
pub struct Forced<F, P> {
    /// `λ ↦` the system.
    pub system: F,
    /// `λ ↦` the forcing period.
    pub period: P,
}

impl<S, F, P, const N: usize> Family<N> for Forced<F, P>
where
    S: Jacobian<N> + Sync,
    F: Fn(f64) -> S + Sync,
    P: Fn(f64) -> f64 + Sync,
{
    type System = S;
    fn system(&self, lambda: f64) -> S {
        (self.system)(lambda)
    }
    fn forcing_period(&self, lambda: f64) -> Option<f64> {
        Some((self.period)(lambda))
    }
}

/// Which forcing parameter a [`forced_family`] varies; the other one is held.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ForcingParameter {
    /// The amplitude `a`, at the frequency `omega`.
    Amplitude {
        /// The forcing frequency held.
        omega: f64,
    },
    /// The frequency `ω`, at the amplitude `a`.
    Frequency {
        /// The forcing amplitude held.
        a: f64,
    },
}

/// The family of a periodically forced system in one forcing parameter: `system(ω, a)` is the
/// system at frequency `ω` and amplitude `a`, its forcing period `2π/ω`.
///
/// ```
/// use roadchaos_bifurcation::{Family, ForcingParameter, forced_family};
/// # use roadchaos_ode::{Jacobian, System};
/// # #[derive(Clone, Copy)] struct Duffing { omega: f64, a: f64 }
/// # impl System<2> for Duffing {
/// #     fn rhs(&self, t: f64, y: &[f64; 2], d: &mut [f64; 2]) {
/// #         d[0] = y[1];
/// #         d[1] = -0.1 * y[1] - y[0] - y[0].powi(3) + self.a * (self.omega * t).cos();
/// #     }
/// # }
/// # impl Jacobian<2> for Duffing {
/// #     fn jacobian(&self, _t: f64, y: &[f64; 2], j: &mut [[f64; 2]; 2]) {
/// #         *j = [[0.0, 1.0], [-1.0 - 3.0 * y[0] * y[0], -0.1]];
/// #     }
/// # }
/// let in_a = forced_family(ForcingParameter::Amplitude { omega: 2.0 }, |omega, a| Duffing { omega, a });
/// assert_eq!(in_a.forcing_period(0.3), Some(std::f64::consts::PI));
/// let in_omega = forced_family(ForcingParameter::Frequency { a: 0.3 }, |omega, a| Duffing { omega, a });
/// assert_eq!(in_omega.forcing_period(4.0), Some(std::f64::consts::FRAC_PI_2));
/// assert_eq!(in_omega.system(4.0).a, 0.3);
/// ```
pub fn forced_family<S, F>(
    parameter: ForcingParameter,
    system: F,
) -> Forced<impl Fn(f64) -> S + Sync, impl Fn(f64) -> f64 + Sync>
where
    F: Fn(f64, f64) -> S + Sync,
{
    use std::f64::consts::TAU;
    Forced {
        system: move |l: f64| match parameter {
            ForcingParameter::Amplitude { omega } => system(omega, l),
            ForcingParameter::Frequency { a } => system(l, a),
        },
        period: move |l: f64| match parameter {
            ForcingParameter::Amplitude { omega } => TAU / omega,
            ForcingParameter::Frequency { .. } => TAU / l,
        },
    }
}

/// An autonomous family from a closure `λ ↦` the system.
#[derive(Debug, Clone, Copy)]
pub struct Autonomous<F>(pub F);

impl<S, F, const N: usize> Family<N> for Autonomous<F>
where
    S: Jacobian<N> + Sync,
    F: Fn(f64) -> S + Sync,
{
    type System = S;
    fn system(&self, lambda: f64) -> S {
        (self.0)(lambda)
    }
    fn forcing_period(&self, _lambda: f64) -> Option<f64> {
        None
    }
}

/// A one-parameter family of maps `y ↦ F(y; λ)` with their Jacobians: fixed points and periodic
/// points of maps go through the same continuation as periodic orbits of flows.
pub trait MapFamily<const N: usize>: Sync {
    /// `F(y; λ)`.
    fn map(&self, y: &[f64; N], lambda: f64) -> [f64; N];
    /// `∂F/∂y` at `(y, λ)`, row-major.
    fn jacobian(&self, y: &[f64; N], lambda: f64) -> [[f64; N]; N];
}

/// A borrowed map family is a map family.
impl<T: MapFamily<N>, const N: usize> MapFamily<N> for &T {
    fn map(&self, y: &[f64; N], lambda: f64) -> [f64; N] {
        (**self).map(y, lambda)
    }
    fn jacobian(&self, y: &[f64; N], lambda: f64) -> [[f64; N]; N] {
        (**self).jacobian(y, lambda)
    }
}
