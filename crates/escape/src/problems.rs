//! A reference oscillator with closed-form answers, public so that tests, doctests and benches
//! share it (as `roadchaos_ode::problems` does for the solvers).

use roadchaos_ode::{BatchSystem, Jacobian, System};

use crate::{LANES, Oscillator};

/// The forced linear oscillator `ẍ + c ẋ + x = a cos ωt`, state `[x, ẋ]`, which "escapes" when
/// `|x|` exceeds `bound`. Its answers are known in closed form: every orbit settles on the
/// period-1 response of amplitude `a / √((1 − ω²)² + c² ω²)`, and (for `0 < c < 2`) both
/// Lyapunov and Floquet exponents are `−c/2`. The unforced "well" is the disc
/// `x² + ẋ² < bound²` (energy below `bound²/2`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ForcedLinear {
    /// Damping `c`.
    pub damping: f64,
    /// Escape bound on `|x|`.
    pub bound: f64,
}

impl ForcedLinear {
    /// The steady-state amplitude at `(omega, a)`.
    pub fn response_amplitude(&self, omega: f64, a: f64) -> f64 {
        let d = 1.0 - omega * omega;
        a.abs() / (d * d + (self.damping * omega).powi(2)).sqrt()
    }
}

/// Lanes of [`ForcedLinear`] at one frequency (`cos ωt` shared).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ForcedLinearBatch {
    c: f64,
    omega: f64,
    a: [f64; LANES],
}

/// [`ForcedLinearBatch`] with a tangent vector per lane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ForcedLinearTangentBatch(ForcedLinearBatch);

/// One trajectory of [`ForcedLinear`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ForcedLinearSingle {
    c: f64,
    omega: f64,
    a: f64,
}

impl BatchSystem<2, LANES> for ForcedLinearBatch {
    type AtTime = f64;
    fn at_time(&self, t: f64) -> f64 {
        (self.omega * t).cos()
    }
    fn rhs(&self, cs: &f64, y: &[[f64; LANES]; 2], dy: &mut [[f64; LANES]; 2]) {
        for l in 0..LANES {
            dy[0][l] = y[1][l];
            dy[1][l] = -self.c * y[1][l] - y[0][l] + self.a[l] * cs;
        }
    }
}

impl BatchSystem<4, LANES> for ForcedLinearTangentBatch {
    type AtTime = f64;
    fn at_time(&self, t: f64) -> f64 {
        self.0.at_time(t)
    }
    fn rhs(&self, cs: &f64, z: &[[f64; LANES]; 4], dz: &mut [[f64; LANES]; 4]) {
        let c = self.0.c;
        for l in 0..LANES {
            dz[0][l] = z[1][l];
            dz[1][l] = -c * z[1][l] - z[0][l] + self.0.a[l] * cs;
            dz[2][l] = z[3][l];
            dz[3][l] = -c * z[3][l] - z[2][l];
        }
    }
}

impl System<2> for ForcedLinearSingle {
    fn rhs(&self, t: f64, y: &[f64; 2], dy: &mut [f64; 2]) {
        dy[0] = y[1];
        dy[1] = -self.c * y[1] - y[0] + self.a * (self.omega * t).cos();
    }
}

impl Jacobian<2> for ForcedLinearSingle {
    fn jacobian(&self, _t: f64, _y: &[f64; 2], jac: &mut [[f64; 2]; 2]) {
        *jac = [[0.0, 1.0], [-1.0, -self.c]];
    }
}

impl Oscillator<2, 4> for ForcedLinear {
    type Batch = ForcedLinearBatch;
    type TangentBatch = ForcedLinearTangentBatch;
    type Single = ForcedLinearSingle;
    fn batch(&self, omega: f64, a: [f64; LANES]) -> ForcedLinearBatch {
        ForcedLinearBatch {
            c: self.damping,
            omega,
            a,
        }
    }
    fn tangent_batch(&self, omega: f64, a: [f64; LANES]) -> ForcedLinearTangentBatch {
        ForcedLinearTangentBatch(self.batch(omega, a))
    }
    fn single(&self, omega: f64, a: f64) -> ForcedLinearSingle {
        ForcedLinearSingle {
            c: self.damping,
            omega,
            a,
        }
    }
    fn component_names(&self) -> [&'static str; 2] {
        ["x", "dx/dt"]
    }
    fn escaped(&self, state: &[f64]) -> bool {
        state[0].abs() > self.bound
    }
    fn escape_margin(&self, state: &[f64; 2]) -> f64 {
        state[0] * state[0] - self.bound * self.bound
    }
    fn basin_state(&self, _omega: f64, _a: f64, q: f64, p: f64) -> [f64; 2] {
        [q, p]
    }
    fn in_well(&self, q: f64, p: f64) -> bool {
        q * q + p * p < self.bound * self.bound
    }
}
