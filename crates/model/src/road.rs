//! Road profiles `x0(t)`: the kinematic excitation under the tyre.

use crate::error::{ModelError, finite};

/// A road profile: the vertical position `x0(t)` of the road under the tyre and its rate.
///
/// The model is excited through the tyre spring α2 and damper c2, so it needs both `x0` and
/// `dx0/dt`. Harmonic corrugation is the paper's case; a random road can implement this trait.
pub trait RoadProfile {
    /// Road height `x0(t)` (length units of the model).
    fn x0(&self, t: f64) -> f64;
    /// Its time derivative `dx0/dt`.
    fn dx0(&self, t: f64) -> f64;
    /// Both at once, `(x0, dx0/dt)`: what the equations of motion call, once per evaluation.
    /// Override it where the two share work (the harmonic profile computes one `sincos`).
    #[inline]
    fn x0_dx0(&self, t: f64) -> (f64, f64) {
        (self.x0(t), self.dx0(t))
    }
}

/// The paper's harmonic corrugation `x0(t) = a cos(ω t)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Harmonic {
    /// Amplitude `a` (the paper's points: 0.08 and 0.12115).
    pub a: f64,
    /// Angular frequency `ω` (the paper: 1.5, in units of the dimensionless time).
    pub omega: f64,
}

impl Harmonic {
    /// A harmonic profile, checking that both numbers are finite.
    pub fn new(a: f64, omega: f64) -> Result<Self, ModelError> {
        Ok(Self {
            a: finite("a", a)?,
            omega: finite("omega", omega)?,
        })
    }

    /// The same profile in dimensionless time `τ = A1 t`: `ω_τ = ω / A1`.
    pub fn to_dimensionless(self, a1: f64) -> Self {
        Self {
            a: self.a,
            omega: self.omega / a1,
        }
    }

    /// The same profile in physical time `t = τ / A1`: `ω = ω_τ A1`.
    pub fn to_physical(self, a1: f64) -> Self {
        Self {
            a: self.a,
            omega: self.omega * a1,
        }
    }

    /// Forcing period `2π / ω`.
    pub fn period(&self) -> f64 {
        std::f64::consts::TAU / self.omega
    }
}

impl RoadProfile for Harmonic {
    #[inline]
    fn x0(&self, t: f64) -> f64 {
        self.a * libm::cos(self.omega * t)
    }
    #[inline]
    fn dx0(&self, t: f64) -> f64 {
        -self.a * self.omega * libm::sin(self.omega * t)
    }
    /// One shared range reduction for sine and cosine (`libm::sincos`, musl's algorithm, < 1 ulp):
    /// measured 20 % faster than `f64::sin` plus `f64::cos`, and the forcing is evaluated at
    /// every stage of every step.
    #[inline]
    fn x0_dx0(&self, t: f64) -> (f64, f64) {
        let (s, c) = libm::sincos(self.omega * t);
        (self.a * c, -self.a * self.omega * s)
    }
}
