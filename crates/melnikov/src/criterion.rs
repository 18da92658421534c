//! The Melnikov function of the quarter car and its critical amplitude curves: the paper's
//! Eq. 18 exactly as printed, and the corrected derivation.

use roadchaos_model::{DimensionlessParams, Variant};

use crate::error::{check_a3, check_omega};
use crate::quadrature::integrate_real_line;
use crate::{Heteroclinic, MelnikovError, UnsprungResponse};

/// The paper's Eq. 18 exactly as printed:
/// `η(ω) = 2√(−A3)/(3π ω³ M) · √(((A2 M − ω²)² + C2² ω²)/(A2² + C2² ω²)) · sinh(π ω/√(−2 A3))`.
///
/// The text defines `η = a/C1` and Fig. 4's caption plots `a = η C1`, but the curve the figure
/// shows, against which the points `a = 0.08` and `a = 0.12115` are placed, is `η` itself (its
/// value at `ω = 1.5` is 0.1070 for the text's `A2 = 1`). This function returns `η`: the plotted
/// curve. See `docs/melnikov.md`.
///
/// ```
/// use roadchaos_melnikov::eq18_as_printed;
/// use roadchaos_model::presets::PAPER;
/// let eta = eq18_as_printed(&PAPER, 1.5).unwrap();
/// assert!((eta - 0.10699).abs() < 1e-5);
/// ```
pub fn eq18_as_printed(p: &DimensionlessParams, omega: f64) -> Result<f64, MelnikovError> {
    check_omega(omega)?;
    check_a3(p.a3)?;
    p.validate()?;
    let (m, w2) = (p.m_ratio, omega * omega);
    let c2w = p.c2 * p.c2 * w2;
    let ratio = ((p.a2 * m - w2).powi(2) + c2w) / (p.a2 * p.a2 + c2w);
    Ok(
        2.0 * (-p.a3).sqrt() / (3.0 * std::f64::consts::PI * omega.powi(3) * m)
            * ratio.sqrt()
            * (std::f64::consts::PI * omega / (-2.0 * p.a3).sqrt()).sinh(),
    )
}

/// Damping coefficient of `v` in the reduced equation of the variant (`C1`, or `C1 A1`).
fn damping(p: &DimensionlessParams, variant: Variant) -> f64 {
    match variant {
        Variant::AsPrinted => p.c1,
        Variant::Derived => p.c1 * p.a1,
    }
}

/// The Melnikov function of the reduced relative motion
/// `ÿ + c y' + y + A3 y³ = A ω² cos(ω t + φ − ψ)` along the upper heteroclinic orbit
/// (`−y_s → +y_s`, `y = 0` at the orbit's time 0), in closed form:
///
/// `M(t0) = A ω² I_c(ω) cos(ω t0 + φ − ψ) − c I_2`, with `I_c = π ω √(2/|A3|) / sinh(π ω/√2)`
/// and `I_2 = 2√2/(3|A3|)`.
///
/// `A = gain · a` is the unsprung amplitude of [`UnsprungResponse`] and `c` the variant's damping
/// (`C1`; `C1 A1` for `Derived`). The paper's Eq. 17 has an extra overall factor `M`, which does
/// not move the zeros.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuarterCarMelnikov {
    /// Forcing amplitude `A ω²` of the reduced equation.
    pub force: f64,
    /// Phase `φ − ψ` of the forcing.
    pub phase: f64,
    /// Damping coefficient `c`.
    pub damping: f64,
    /// Forcing frequency ω.
    pub omega: f64,
    /// The unperturbed orbit.
    pub orbit: Heteroclinic,
}

impl QuarterCarMelnikov {
    /// The Melnikov function for road amplitude `a` at frequency `omega`.
    pub fn new(
        p: &DimensionlessParams,
        variant: Variant,
        a: f64,
        omega: f64,
    ) -> Result<Self, MelnikovError> {
        crate::error::finite("a", a)?;
        let r = UnsprungResponse::new(p, variant, omega)?;
        Ok(Self {
            force: r.gain * a * omega * omega,
            phase: r.phi - r.psi,
            damping: damping(p, variant),
            omega,
            orbit: Heteroclinic::quarter_car(p.a3)?,
        })
    }

    /// `M(t0)` in closed form.
    pub fn closed_form(&self, t0: f64) -> f64 {
        self.force
            * self.orbit.v_cosine_transform(self.omega)
            * (self.omega * t0 + self.phase).cos()
            - self.damping * self.orbit.v_squared_integral()
    }

    /// `M(t0)` by adaptive Gauss-Kronrod quadrature of `∫ v* g dt` over the real line.
    pub fn quadrature(&self, t0: f64) -> Result<f64, MelnikovError> {
        let orbit = self.orbit;
        melnikov_integral(
            |s| (orbit.y(s), orbit.v(s)),
            |t, _y, v| self.force * (self.omega * t + self.phase).cos() - self.damping * v,
            t0,
            1.0 / orbit.rate(),
        )
    }
}

/// The Melnikov integral `M(t0) = ∫ v(s) g(s + t0, y(s), v(s)) ds` for a planar Hamiltonian
/// system `ẏ = v`, `v̇ = −V'(y) + g(t, y, v)` perturbed in the velocity equation, along any orbit
/// `s ↦ (y(s), v(s))` given as a closure (homoclinic or heteroclinic, so the integrand decays).
///
/// `scale` is the orbit's time scale (where it has come close to the saddles), used to map the
/// real line onto `(−1, 1)`. The result is accurate to about `1e-13` absolute or relative.
pub fn melnikov_integral(
    orbit: impl Fn(f64) -> (f64, f64),
    g: impl Fn(f64, f64, f64) -> f64,
    t0: f64,
    scale: f64,
) -> Result<f64, MelnikovError> {
    integrate_real_line(
        |s| {
            let (y, v) = orbit(s);
            if v == 0.0 { 0.0 } else { v * g(s + t0, y, v) }
        },
        scale,
        1e-15,
        1e-13,
    )
}

/// The smallest amplitude `F` of a forcing `F cos(ω t)` (in the velocity equation) for which the
/// Melnikov function of an orbit with velocity `v(s)` and linear damping `c v` has simple zeros:
/// `F_c = c ∫ v² / |∫ v e^{iωs}|`, both integrals by quadrature.
///
/// ```
/// // Softening Duffing ẍ + c ẋ + x − x³ = F cos ωt: F_c/c = 0.5745 at ω = 0.5.
/// use roadchaos_melnikov::{Heteroclinic, critical_forcing};
/// let orbit = Heteroclinic::new(1.0, 1.0).unwrap();
/// let fc = critical_forcing(|s| orbit.v(s), 1.0, 0.5, 1.0).unwrap();
/// assert!((fc - 0.5745).abs() < 1e-4);
/// ```
pub fn critical_forcing(
    v: impl Fn(f64) -> f64,
    damping: f64,
    omega: f64,
    scale: f64,
) -> Result<f64, MelnikovError> {
    check_omega(omega)?;
    let i2 = integrate_real_line(|s| v(s).powi(2), scale, 1e-16, 1e-13)?;
    let ic = integrate_real_line(|s| v(s) * (omega * s).cos(), scale, 1e-16, 1e-13)?;
    let is = integrate_real_line(|s| v(s) * (omega * s).sin(), scale, 1e-16, 1e-13)?;
    Ok(damping * i2 / ic.hypot(is))
}

/// The corrected critical road amplitude `a_c(ω)`, in the paper's units of `a`: the smallest `a`
/// for which the Melnikov function of the reduced equation has simple zeros,
///
/// `a_c = c · 2 sinh(π ω/√2) / (3π √(−A3) ω³) / gain(ω)`,
///
/// from the correct heteroclinic orbit (time scale `√2` for every `A3`) and the unsprung response
/// `gain = A/a` of the variant ([`UnsprungResponse`]); `c = C1` (`C1 A1` for `Derived`).
pub fn corrected(
    p: &DimensionlessParams,
    variant: Variant,
    omega: f64,
) -> Result<f64, MelnikovError> {
    check_omega(omega)?;
    check_a3(p.a3)?;
    let r = UnsprungResponse::new(p, variant, omega)?;
    let orbit = Heteroclinic::quarter_car(p.a3)?;
    let force_c =
        damping(p, variant) * orbit.v_squared_integral() / orbit.v_cosine_transform(omega);
    Ok(force_c / (omega * omega * r.gain))
}

/// [`corrected`] computed by quadrature instead of the closed-form integrals (the same machinery
/// as [`critical_forcing`]), to check the closed form.
pub fn corrected_by_quadrature(
    p: &DimensionlessParams,
    variant: Variant,
    omega: f64,
) -> Result<f64, MelnikovError> {
    let r = UnsprungResponse::new(p, variant, omega)?;
    let orbit = Heteroclinic::quarter_car(p.a3)?;
    let force_c = critical_forcing(
        |s| orbit.v(s),
        damping(p, variant),
        omega,
        1.0 / orbit.rate(),
    )?;
    Ok(force_c / (omega * omega * r.gain))
}

/// A local extremum of a curve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Extremum {
    /// Where.
    pub omega: f64,
    /// The curve's value there.
    pub value: f64,
    /// `true` for a maximum.
    pub maximum: bool,
}

/// Local extrema of `f` on `[lo, hi]`: a scan on `n` equally spaced points brackets them, then
/// golden-section search refines each to `1e-10` in `ω`.
pub fn extrema(
    f: impl Fn(f64) -> Result<f64, MelnikovError>,
    lo: f64,
    hi: f64,
    n: usize,
) -> Result<Vec<Extremum>, MelnikovError> {
    let n = n.max(3);
    let xs: Vec<f64> = (0..n)
        .map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64)
        .collect();
    let ys = xs.iter().map(|&x| f(x)).collect::<Result<Vec<_>, _>>()?;
    let mut out = Vec::new();
    for i in 1..n - 1 {
        let is_max = ys[i] > ys[i - 1] && ys[i] >= ys[i + 1];
        let is_min = ys[i] < ys[i - 1] && ys[i] <= ys[i + 1];
        if !(is_max || is_min) {
            continue;
        }
        let sign = if is_max { -1.0 } else { 1.0 };
        let (mut a, mut b) = (xs[i - 1], xs[i + 1]);
        let g = 0.5 * (5f64.sqrt() - 1.0);
        let (mut c, mut d) = (b - g * (b - a), a + g * (b - a));
        let (mut fc, mut fd) = (sign * f(c)?, sign * f(d)?);
        while (b - a).abs() > 1e-10 {
            if fc < fd {
                b = d;
                d = c;
                fd = fc;
                c = b - g * (b - a);
                fc = sign * f(c)?;
            } else {
                a = c;
                c = d;
                fc = fd;
                d = a + g * (b - a);
                fd = sign * f(d)?;
            }
        }
        let omega = 0.5 * (a + b);
        out.push(Extremum {
            omega,
            value: f(omega)?,
            maximum: is_max,
        });
    }
    Ok(out)
}
