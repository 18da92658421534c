//! The linear stability of the fixed RK4 step at rest, which every fixed-step path checks: a
//! step beyond it makes every trajectory blow up, which would read as every state escaping.

use roadchaos_ode::Jacobian;

use crate::{ExperimentError, Oscillator};

/// `|R(z)|` of the classical RK4, `R(z) = 1 + z + z²/2 + z³/6 + z⁴/24`: the growth per step of
/// `y' = λ y` with `z = h λ`.
fn rk4_growth(z: nalgebra::Complex<f64>) -> f64 {
    let r = 1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0)));
    r.norm()
}

/// The largest RK4 step that is linearly stable for every eigenvalue `λ` of the Jacobian at
/// rest (`|R(h λ)| ≤ 1`), by bisection; `f64::INFINITY` if every eigenvalue is 0.
pub(crate) fn rk4_step_limit(eigenvalues: &[nalgebra::Complex<f64>]) -> f64 {
    let stable = |h: f64| {
        eigenvalues
            .iter()
            .all(|&l| rk4_growth(l * h) <= 1.0 + 1e-12)
    };
    let largest = eigenvalues.iter().map(|l| l.norm()).fold(0.0, f64::max);
    if largest == 0.0 {
        return f64::INFINITY;
    }
    // |z| ≤ 2.5 is stable wherever the eigenvalue is not in the right half-plane (the stability
    // region contains that half-disc), and no z with |z| > 2.83 on the left is
    let (mut lo, mut hi) = (0.0, 3.0 / largest);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if stable(mid) { lo = mid } else { hi = mid }
    }
    lo
}

/// Refuses an RK4 step beyond the linear stability limit of the oscillator at rest (where a
/// basin's safe states live): such a step makes every trajectory blow up, which would read as
/// every state escaping. A well with an unstable equilibrium at rest (eigenvalues in the right
/// half-plane) is not checked: no step is stable there, and a small one is still accurate.
pub fn check_rk4_step<O, const N: usize, const M: usize>(
    osc: &O,
    omega: f64,
    a: f64,
    h: f64,
) -> Result<(), ExperimentError>
where
    O: Oscillator<N, M>,
{
    let mut jac = [[0.0; N]; N];
    osc.single(omega, a).jacobian(0.0, &osc.rest(), &mut jac);
    let j = nalgebra::DMatrix::<f64>::from_fn(N, N, |r, c| jac[r][c]);
    let eigenvalues: Vec<_> = j.complex_eigenvalues().iter().copied().collect();
    if eigenvalues
        .iter()
        .any(|l| l.re > 1e-12 || !l.re.is_finite())
    {
        return Ok(());
    }
    let limit = rk4_step_limit(&eigenvalues);
    if h > limit {
        return Err(ExperimentError::UnstableStep { step: h, limit });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Complex;

    /// The RK4 limits of the textbook: 2.785 on the negative real axis, 2√2 on the imaginary.
    #[test]
    fn rk4_limits_are_the_textbook_ones() {
        let real = rk4_step_limit(&[Complex::new(-1.0, 0.0)]);
        assert!((real - 2.785293563).abs() < 1e-6, "{real}");
        let imag = rk4_step_limit(&[Complex::new(0.0, 1.0), Complex::new(0.0, -1.0)]);
        assert!((imag - 8f64.sqrt()).abs() < 1e-6, "{imag}");
        // the stiffest eigenvalue decides
        let both = rk4_step_limit(&[Complex::new(0.0, 1.0), Complex::new(-100.0, 0.0)]);
        assert!((both - 0.02785293563).abs() < 1e-8, "{both}");
    }
}
