//! Heteroclinic orbits of softening-Duffing potentials, in closed form.

use crate::MelnikovError;
use crate::error::{check_a3, finite};

/// The heteroclinic orbits of `ÿ + α y − β y³ = 0` (`α, β > 0`), i.e. of the potential
/// `V(y) = α y²/2 − β y⁴/4` with saddles at `y = ±y_s`, `y_s = √(α/β)`.
///
/// The orbit from `−y_s` to `+y_s` through `y = 0` at `t = 0` is
/// `y*(t) = y_s tanh(√(α/2) t)`, `v*(t) = y_s √(α/2) sech²(√(α/2) t)`; its mirror image
/// (`+y_s → −y_s`) is `(−y*, −v*)`. Its time scale `1/√(α/2)` depends on the linear stiffness only.
///
/// The paper's relative motion `ÿ + y + A3 y³ = 0` is the case `α = 1`, `β = −A3`
/// ([`Heteroclinic::quarter_car`]): time scale `√2` for every `A3`, `y_s = 1/√(−A3)`, peak velocity
/// `y_s/√2`. (The paper prints the time scale `√(2A3)/2` and the peak `√2/2`, which hold only for
/// `A3 = −1`, and then with `|A3|`.)
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Heteroclinic {
    /// Linear stiffness α (> 0).
    pub alpha: f64,
    /// Cubic softening β (> 0).
    pub beta: f64,
}

impl Heteroclinic {
    /// The orbits of `ÿ + α y − β y³ = 0`.
    pub fn new(alpha: f64, beta: f64) -> Result<Self, MelnikovError> {
        for (name, v) in [("alpha", alpha), ("beta", beta)] {
            finite(name, v)?;
            if v <= 0.0 {
                return Err(MelnikovError::NonPositive { name, value: v });
            }
        }
        Ok(Self { alpha, beta })
    }

    /// The paper's relative motion, `ÿ + y + A3 y³ = 0` with `A3 < 0`.
    ///
    /// ```
    /// let orbit = roadchaos_melnikov::Heteroclinic::quarter_car(-16.0).unwrap();
    /// assert_eq!(orbit.saddle(), 0.25);
    /// assert!((orbit.v(0.0) - 0.25 / 2f64.sqrt()).abs() < 1e-15);
    /// ```
    pub fn quarter_car(a3: f64) -> Result<Self, MelnikovError> {
        Self::new(1.0, -check_a3(a3)?)
    }

    /// Saddle position `y_s = √(α/β)`.
    pub fn saddle(&self) -> f64 {
        (self.alpha / self.beta).sqrt()
    }

    /// Rate `κ = √(α/2)` in `tanh(κ t)`; the saddles' eigenvalues are `±√(2α) = ±2κ`.
    pub fn rate(&self) -> f64 {
        (0.5 * self.alpha).sqrt()
    }

    /// `y*(t)` of the orbit from `−y_s` to `+y_s`.
    pub fn y(&self, t: f64) -> f64 {
        self.saddle() * (self.rate() * t).tanh()
    }

    /// `v*(t) = dy*/dt`.
    pub fn v(&self, t: f64) -> f64 {
        let k = self.rate();
        let c = (k * t).cosh();
        if c.is_finite() {
            self.saddle() * k / (c * c)
        } else {
            0.0
        }
    }

    /// `dv*/dt = −2 y_s κ² sech²(κ t) tanh(κ t)`.
    pub fn acceleration(&self, t: f64) -> f64 {
        let k = self.rate();
        let c = (k * t).cosh();
        if c.is_finite() {
            -2.0 * self.saddle() * k * k * (k * t).tanh() / (c * c)
        } else {
            0.0
        }
    }

    /// Energy `H0 = v²/2 + α y²/2 − β y⁴/4` of the saddles and of the orbit: `α²/(4β)`.
    pub fn energy(&self) -> f64 {
        self.alpha * self.alpha / (4.0 * self.beta)
    }

    /// `H0(y, v)`.
    pub fn hamiltonian(&self, y: f64, v: f64) -> f64 {
        0.5 * v * v + 0.5 * self.alpha * y * y - 0.25 * self.beta * y.powi(4)
    }

    /// `∫ v*² dt = (2√2/3) α^{3/2} / β` (the damping integral).
    pub fn v_squared_integral(&self) -> f64 {
        2.0 * std::f64::consts::SQRT_2 / 3.0 * self.alpha.powf(1.5) / self.beta
    }

    /// `∫ v*(t) cos(ω t) dt = π ω √(2/β) / sinh(π ω / √(2α))` (the forcing integral; the sine
    /// transform vanishes because `v*` is even).
    pub fn v_cosine_transform(&self, omega: f64) -> f64 {
        let arg = std::f64::consts::PI * omega / (2.0 * self.alpha).sqrt();
        std::f64::consts::PI * omega * (2.0 / self.beta).sqrt() / arg.sinh()
    }

    /// The paper's printed orbit (after Eq. 12), for the record: `y = −√(1/A3) tanh((t)√(2A3)/2)`
    /// and `v = −(√2/2) / cosh²(t √(2A3)/2)`, evaluated with `|A3|` under the roots (as printed
    /// they are imaginary for `A3 < 0`). Returns `(y, v)`; it solves the equation of motion only
    /// for `A3 = −1`.
    pub fn as_printed(a3: f64, t: f64) -> (f64, f64) {
        let k = a3.abs();
        let s = (2.0 * k).sqrt() / 2.0 * t;
        (
            -(1.0 / k).sqrt() * s.tanh(),
            -(0.5f64).sqrt() / s.cosh().powi(2),
        )
    }
}
