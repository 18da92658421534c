//! The Helmholtz-Thompson oscillator `ẍ + β ẋ + x − x² = F sin ωt`, the classic model of escape
//! from a potential well (Thompson, Proc. R. Soc. A 421, 1989): a second [`Oscillator`] beside
//! the quarter car, with its own Melnikov curve in `roadchaos-melnikov`.

use roadchaos_escape::{LANES, Oscillator};
use roadchaos_ode::{BatchSystem, Jacobian, System};

use crate::error::{ModelError, non_negative};

/// `ẍ + β ẋ + x − x² = F sin ωt`, state `[x, ẋ]`, forcing amplitude `a = F`.
///
/// The potential `V(x) = x²/2 − x³/3` has its well bottom at 0, a saddle (hilltop) at `x = 1`
/// with barrier `V(1) = 1/6`, and falls without bound beyond it: an orbit that passes
/// `x = 2` (twice the saddle, where the outward force `x² − x = 2` is eight times the
/// largest restoring force `1/4` between the well bottom and the saddle) does not come back;
/// that is the escape rule.
///
/// ```
/// use roadchaos_escape::Oscillator;
/// use roadchaos_model::HelmholtzThompson;
/// let ht = HelmholtzThompson::new(0.1).unwrap();
/// assert!(ht.in_well(0.0, 0.0) && !ht.in_well(1.1, 0.0));
/// assert!(ht.escaped(&[2.01, 0.0]) && !ht.escaped(&[1.9, 5.0]));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HelmholtzThompson {
    beta: f64,
}

/// The saddle of the Helmholtz-Thompson potential, `x_s = 1`.
pub const HT_SADDLE: f64 = 1.0;
/// Its barrier energy `V(1) = 1/6`.
pub const HT_BARRIER: f64 = 1.0 / 6.0;
/// Its escape bound, `x = 2 x_s`.
pub const HT_ESCAPE_BOUND: f64 = 2.0;

impl HelmholtzThompson {
    /// The oscillator with damping `β ≥ 0`.
    pub fn new(beta: f64) -> Result<Self, ModelError> {
        Ok(Self {
            beta: non_negative("beta", beta)?,
        })
    }

    /// The damping β.
    pub fn beta(&self) -> f64 {
        self.beta
    }

    /// `V(x) = x²/2 − x³/3`.
    pub fn potential(x: f64) -> f64 {
        x * x * (0.5 - x / 3.0)
    }
}

/// [`LANES`] lanes of [`HelmholtzThompson`] at one frequency (`sin ωt` shared).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HelmholtzBatch {
    beta: f64,
    omega: f64,
    force: [f64; LANES],
}

/// [`HelmholtzBatch`] with a tangent vector per lane, `δ' = J δ`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HelmholtzTangentBatch(HelmholtzBatch);

/// One trajectory of [`HelmholtzThompson`] at `(ω, F)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HelmholtzSingle {
    beta: f64,
    omega: f64,
    force: f64,
}

impl BatchSystem<2, LANES> for HelmholtzBatch {
    type AtTime = f64;
    #[inline(always)]
    fn at_time(&self, t: f64) -> f64 {
        libm::sin(self.omega * t)
    }
    #[inline(always)]
    fn rhs(&self, sn: &f64, y: &[[f64; LANES]; 2], dy: &mut [[f64; LANES]; 2]) {
        for l in 0..LANES {
            let (x, v) = (y[0][l], y[1][l]);
            dy[0][l] = v;
            dy[1][l] = -self.beta * v - x + x * x + self.force[l] * sn;
        }
    }
}

impl BatchSystem<4, LANES> for HelmholtzTangentBatch {
    type AtTime = f64;
    #[inline(always)]
    fn at_time(&self, t: f64) -> f64 {
        self.0.at_time(t)
    }
    #[inline(always)]
    fn rhs(&self, sn: &f64, z: &[[f64; LANES]; 4], dz: &mut [[f64; LANES]; 4]) {
        let b = self.0.beta;
        for l in 0..LANES {
            let (x, v) = (z[0][l], z[1][l]);
            dz[0][l] = v;
            dz[1][l] = -b * v - x + x * x + self.0.force[l] * sn;
            dz[2][l] = z[3][l];
            dz[3][l] = -b * z[3][l] - (1.0 - 2.0 * x) * z[2][l];
        }
    }
}

impl System<2> for HelmholtzSingle {
    #[inline]
    fn rhs(&self, t: f64, y: &[f64; 2], dy: &mut [f64; 2]) {
        let (x, v) = (y[0], y[1]);
        dy[0] = v;
        dy[1] = -self.beta * v - x + x * x + self.force * libm::sin(self.omega * t);
    }
}

impl Jacobian<2> for HelmholtzSingle {
    fn jacobian(&self, _t: f64, y: &[f64; 2], jac: &mut [[f64; 2]; 2]) {
        *jac = [[0.0, 1.0], [-1.0 + 2.0 * y[0], -self.beta]];
    }
}

impl Oscillator<2, 4> for HelmholtzThompson {
    type Batch = HelmholtzBatch;
    type TangentBatch = HelmholtzTangentBatch;
    type Single = HelmholtzSingle;

    fn batch(&self, omega: f64, a: [f64; LANES]) -> HelmholtzBatch {
        HelmholtzBatch {
            beta: self.beta,
            omega,
            force: a,
        }
    }
    fn tangent_batch(&self, omega: f64, a: [f64; LANES]) -> HelmholtzTangentBatch {
        HelmholtzTangentBatch(self.batch(omega, a))
    }
    fn single(&self, omega: f64, a: f64) -> HelmholtzSingle {
        HelmholtzSingle {
            beta: self.beta,
            omega,
            force: a,
        }
    }
    fn component_names(&self) -> [&'static str; 2] {
        ["x", "dx/dt"]
    }
    #[inline(always)]
    fn escaped(&self, state: &[f64]) -> bool {
        state[0] > HT_ESCAPE_BOUND
    }
    #[inline(always)]
    fn escape_margin(&self, state: &[f64; 2]) -> f64 {
        state[0] - HT_ESCAPE_BOUND
    }
    fn basin_state(&self, _omega: f64, _a: f64, q: f64, p: f64) -> [f64; 2] {
        [q, p]
    }
    fn in_well(&self, q: f64, p: f64) -> bool {
        q < HT_SADDLE && 0.5 * p * p + Self::potential(q) < HT_BARRIER
    }
}
