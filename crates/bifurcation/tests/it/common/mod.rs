//! Systems shared by the integration tests.
#![allow(dead_code)]

use roadchaos_bifurcation::MapFamily;
use roadchaos_model::{Harmonic, QuarterCar, Variant, presets};
use roadchaos_ode::{Jacobian, System};

/// The van der Pol oscillator x'' − μ (1 − x²) x' + x = 0 (μ the field).
#[derive(Clone, Copy)]
pub struct VanDerPol(pub f64);
impl System<2> for VanDerPol {
    fn rhs(&self, _t: f64, y: &[f64; 2], d: &mut [f64; 2]) {
        d[0] = y[1];
        d[1] = self.0 * (1.0 - y[0] * y[0]) * y[1] - y[0];
    }
}
impl Jacobian<2> for VanDerPol {
    fn jacobian(&self, _t: f64, y: &[f64; 2], j: &mut [[f64; 2]; 2]) {
        j[0] = [0.0, 1.0];
        j[1] = [
            -2.0 * self.0 * y[0] * y[1] - 1.0,
            self.0 * (1.0 - y[0] * y[0]),
        ];
    }
}

/// The logistic map y ↦ r y (1 − y).
pub struct Logistic;
impl MapFamily<1> for Logistic {
    fn map(&self, y: &[f64; 1], r: f64) -> [f64; 1] {
        [r * y[0] * (1.0 - y[0])]
    }
    fn jacobian(&self, y: &[f64; 1], r: f64) -> [[f64; 1]; 1] {
        [[r * (1.0 - 2.0 * y[0])]]
    }
}

/// The paper's quarter car (Eqs 7-8 as printed) on the road a cos(ω τ).
pub fn car(a: f64, omega: f64) -> QuarterCar<Harmonic> {
    QuarterCar::new(presets::PAPER, Harmonic { a, omega }, Variant::AsPrinted).unwrap()
}
