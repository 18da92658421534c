//! Reference problems with known solutions, shared by the tests, the benches and users who want
//! to check a solver of their own.

use crate::System;

/// The forced, damped linear oscillator `x'' + 2 ζ ω0 x' + ω0² x = F cos(ω t)` (state `[x, x']`),
/// non-autonomous and with a closed-form solution: a convergence-order test case in which a
/// wrong node `c_i` shows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ForcedOscillator {
    /// Damping ratio ζ, `0 <= ζ < 1` (underdamped).
    pub zeta: f64,
    /// Natural angular frequency ω0 (> 0).
    pub omega0: f64,
    /// Forcing amplitude F.
    pub force: f64,
    /// Forcing angular frequency ω.
    pub omega: f64,
}

impl ForcedOscillator {
    /// A moderately damped oscillator forced off resonance.
    pub const STANDARD: Self = Self {
        zeta: 0.1,
        omega0: 1.0,
        force: 1.0,
        omega: 1.7,
    };

    /// The exact state at time `t` for the state `y0` at `t = 0`.
    pub fn exact(&self, y0: [f64; 2], t: f64) -> [f64; 2] {
        let Self {
            zeta,
            omega0,
            force,
            omega,
        } = *self;
        let detune = omega0 * omega0 - omega * omega;
        let damp = 2.0 * zeta * omega0 * omega;
        let den = detune * detune + damp * damp;
        // Particular solution a cos ωt + b sin ωt.
        let a = force * detune / den;
        let b = force * damp / den;
        let sigma = zeta * omega0;
        let omega_d = omega0 * (1.0 - zeta * zeta).sqrt();
        let c1 = y0[0] - a;
        let c2 = (y0[1] + sigma * c1 - b * omega) / omega_d;
        let (s, c) = (omega_d * t).sin_cos();
        let decay = (-sigma * t).exp();
        let x = decay * (c1 * c + c2 * s) + a * (omega * t).cos() + b * (omega * t).sin();
        let v = decay * (-sigma * (c1 * c + c2 * s) + omega_d * (-c1 * s + c2 * c))
            - a * omega * (omega * t).sin()
            + b * omega * (omega * t).cos();
        [x, v]
    }
}

impl System<2> for ForcedOscillator {
    #[inline]
    fn rhs(&self, t: f64, y: &[f64; 2], dy: &mut [f64; 2]) {
        dy[0] = y[1];
        dy[1] = self.force * (self.omega * t).cos()
            - 2.0 * self.zeta * self.omega0 * y[1]
            - self.omega0 * self.omega0 * y[0];
    }
}

/// `y' = p t^(p-1)`, whose solution `y(t) = y(0) + t^p` every method of order `>= p` reproduces
/// exactly (to rounding) for any step size: the test that each node `c_i` is right.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Monomial {
    /// The degree `p >= 1`.
    pub degree: i32,
}

impl System<1> for Monomial {
    #[inline]
    fn rhs(&self, t: f64, _y: &[f64; 1], dy: &mut [f64; 1]) {
        dy[0] = f64::from(self.degree) * t.powi(self.degree - 1);
    }
}

/// The Arenstorf orbit of the restricted three-body problem (HNW I, Sec. II.0): a periodic
/// orbit with close approaches, a classic test of step-size control. State `[x, y, x', y']`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Arenstorf {
    /// Mass ratio μ.
    pub mu: f64,
}

impl Arenstorf {
    /// Hairer's parameters: μ = 0.012277471.
    pub const HAIRER: Self = Self { mu: 0.012277471 };
    /// Initial state that lies on the periodic orbit.
    pub const Y0: [f64; 4] = [0.994, 0.0, 0.0, -2.00158510637908252240537862224];
    /// Period of the orbit.
    pub const PERIOD: f64 = 17.0652165601579625588917206249;
}

impl System<4> for Arenstorf {
    #[inline]
    fn rhs(&self, _t: f64, y: &[f64; 4], dy: &mut [f64; 4]) {
        let mu = self.mu;
        let mup = 1.0 - mu;
        let d1 = ((y[0] + mu).powi(2) + y[1] * y[1]).powf(1.5);
        let d2 = ((y[0] - mup).powi(2) + y[1] * y[1]).powf(1.5);
        dy[0] = y[2];
        dy[1] = y[3];
        dy[2] = y[0] + 2.0 * y[3] - mup * (y[0] + mu) / d1 - mu * (y[0] - mup) / d2;
        dy[3] = y[1] - 2.0 * y[2] - mup * y[1] / d1 - mu * y[1] / d2;
    }
}

/// The linear system `y' = A y` (row-major `A`), whose solution is `exp(A t) y0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Linear<const N: usize> {
    /// The matrix, `a[i][j]` in row `i`, column `j`.
    pub a: [[f64; N]; N],
}

impl<const N: usize> System<N> for Linear<N> {
    #[inline]
    fn rhs(&self, _t: f64, y: &[f64; N], dy: &mut [f64; N]) {
        for i in 0..N {
            dy[i] = (0..N).map(|j| self.a[i][j] * y[j]).sum();
        }
    }
}
