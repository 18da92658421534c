//! The Melnikov curve of the Helmholtz-Thompson oscillator `ẍ + β ẋ + x − x² = F sin ωt`
//! (`roadchaos_model::HelmholtzThompson`), the classic escape problem beside the quarter car.

use crate::error::{check_omega, finite};
use crate::{MelnikovError, critical_forcing};

/// The homoclinic orbit of the unperturbed `ẍ + x − x² = 0` to the saddle `x = 1`:
/// `x(s) = 1 − (3/2) sech²(s/2)`, reaching `x = −1/2` at `s = 0`, energy `1/6`.
pub fn helmholtz_orbit(s: f64) -> (f64, f64) {
    let c = (0.5 * s).cosh();
    let sech2 = 1.0 / (c * c);
    (1.0 - 1.5 * sech2, 1.5 * sech2 * (0.5 * s).tanh())
}

/// The smallest forcing amplitude `F` for which the Melnikov function of the orbit of
/// [`helmholtz_orbit`] has simple zeros (the homoclinic tangle, hence fractal basin boundaries
/// and the threshold of escape from the safe basin's erosion), in closed form:
///
/// `M(t0) = −β ∫ v² + F ∫ v sin ω(s + t0)`, `∫ v² ds = 6/5`,
/// `|∫ v e^{iωs} ds| = 6π ω² / sinh(πω)`, so `F_c = β sinh(πω) / (5π ω²)`
/// (Thompson, Proc. R. Soc. A 421, 1989).
///
/// ```
/// use roadchaos_melnikov::{helmholtz_critical_forcing, helmholtz_critical_forcing_by_quadrature};
/// let (closed, quad) = (helmholtz_critical_forcing(0.1, 0.8).unwrap(),
///     helmholtz_critical_forcing_by_quadrature(0.1, 0.8).unwrap());
/// assert!((closed - quad).abs() < 1e-10 * closed);
/// assert!((closed - 0.1 * (std::f64::consts::PI * 0.8).sinh() / (5.0 * std::f64::consts::PI * 0.64)).abs() < 1e-15);
/// ```
pub fn helmholtz_critical_forcing(beta: f64, omega: f64) -> Result<f64, MelnikovError> {
    check_omega(omega)?;
    finite("beta", beta)?;
    let pi = std::f64::consts::PI;
    Ok(beta * (pi * omega).sinh() / (5.0 * pi * omega * omega))
}

/// [`helmholtz_critical_forcing`] by quadrature of the orbit's velocity
/// ([`critical_forcing`]), to check the closed form.
pub fn helmholtz_critical_forcing_by_quadrature(
    beta: f64,
    omega: f64,
) -> Result<f64, MelnikovError> {
    finite("beta", beta)?;
    critical_forcing(|s| helmholtz_orbit(s).1, beta, omega, 2.0)
}
