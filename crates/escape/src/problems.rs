//! Reference oscillators, public so that tests, doctests and benches share them (as
//! `roadchaos_ode::problems` does for the solvers): [`ForcedLinear`] with closed-form answers,
//! [`DuffingTwinWell`] with several attractors.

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

/// Duffing's twin well `ẍ + δ ẋ − x + x³ = a sin ωt`, state `[x, ẋ]`, both wells `x = ±1` kept:
/// it "escapes" only when `|x|` exceeds `bound`. The reference for basins with several
/// attractors (unforced, the two wells' bottoms; forced, an orbit in each well and cross-well
/// motion); its unforced "well" is `|x| < bound`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DuffingTwinWell {
    /// Damping `δ`.
    pub damping: f64,
    /// Escape bound on `|x|`.
    pub bound: f64,
}

/// Lanes of [`DuffingTwinWell`] at one frequency (`sin ωt` shared).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DuffingBatch {
    d: f64,
    omega: f64,
    a: [f64; LANES],
}

/// [`DuffingBatch`] with a tangent vector per lane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DuffingTangentBatch(DuffingBatch);

/// One trajectory of [`DuffingTwinWell`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DuffingSingle {
    d: f64,
    omega: f64,
    a: f64,
}

impl BatchSystem<2, LANES> for DuffingBatch {
    type AtTime = f64;
    #[inline(always)]
    fn at_time(&self, t: f64) -> f64 {
        (self.omega * t).sin()
    }
    #[inline(always)]
    fn rhs(&self, sn: &f64, y: &[[f64; LANES]; 2], dy: &mut [[f64; LANES]; 2]) {
        for l in 0..LANES {
            let x = y[0][l];
            dy[0][l] = y[1][l];
            dy[1][l] = -self.d * y[1][l] + x - x * x * x + self.a[l] * sn;
        }
    }
}

impl BatchSystem<4, LANES> for DuffingTangentBatch {
    type AtTime = f64;
    #[inline(always)]
    fn at_time(&self, t: f64) -> f64 {
        self.0.at_time(t)
    }
    #[inline(always)]
    fn rhs(&self, sn: &f64, z: &[[f64; LANES]; 4], dz: &mut [[f64; LANES]; 4]) {
        let d = self.0.d;
        for l in 0..LANES {
            let x = z[0][l];
            dz[0][l] = z[1][l];
            dz[1][l] = -d * z[1][l] + x - x * x * x + self.0.a[l] * sn;
            dz[2][l] = z[3][l];
            dz[3][l] = -d * z[3][l] + (1.0 - 3.0 * x * x) * z[2][l];
        }
    }
}

impl System<2> for DuffingSingle {
    fn rhs(&self, t: f64, y: &[f64; 2], dy: &mut [f64; 2]) {
        let x = y[0];
        dy[0] = y[1];
        dy[1] = -self.d * y[1] + x - x * x * x + self.a * (self.omega * t).sin();
    }
}

impl Jacobian<2> for DuffingSingle {
    fn jacobian(&self, _t: f64, y: &[f64; 2], jac: &mut [[f64; 2]; 2]) {
        *jac = [[0.0, 1.0], [1.0 - 3.0 * y[0] * y[0], -self.d]];
    }
}

impl Oscillator<2, 4> for DuffingTwinWell {
    type Batch = DuffingBatch;
    type TangentBatch = DuffingTangentBatch;
    type Single = DuffingSingle;
    fn batch(&self, omega: f64, a: [f64; LANES]) -> DuffingBatch {
        DuffingBatch {
            d: self.damping,
            omega,
            a,
        }
    }
    fn tangent_batch(&self, omega: f64, a: [f64; LANES]) -> DuffingTangentBatch {
        DuffingTangentBatch(self.batch(omega, a))
    }
    fn single(&self, omega: f64, a: f64) -> DuffingSingle {
        DuffingSingle {
            d: self.damping,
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
        state[0].abs() - self.bound
    }
    fn rest(&self) -> [f64; 2] {
        [1.0, 0.0]
    }
    fn basin_state(&self, _omega: f64, _a: f64, q: f64, p: f64) -> [f64; 2] {
        [q, p]
    }
    fn in_well(&self, q: f64, _p: f64) -> bool {
        q.abs() < self.bound
    }
}
