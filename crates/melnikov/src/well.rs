//! The Melnikov curve of any one-degree-of-freedom well `q'' + V'(q) = −c q' + F sin(ω t)`:
//! the separatrix of the potential `V` found numerically (its saddles, the turning point of a
//! homoclinic orbit) and integrated with its Melnikov integrals, the orbit's approach to the
//! saddle in closed form.
//!
//! The Melnikov function along the separatrix `(q(s), v(s))` is
//! `M(t0) = −c ∫ v² ds + F Im(e^{iω t0} ∫ v e^{iωs} ds)`
//! (Guckenheimer & Holmes, *Nonlinear Oscillations*, §4.5), with simple zeros for
//! `F > F_c = c ∫ v² / |∫ v e^{iωs}|`, whatever the forcing's phase.
//!
//! Each leg of the orbit is integrated by DOP853 (rtol 1e-13) from its start — the turning
//! point of a homoclinic orbit, the well's bottom of a heteroclinic one — with the integrals as
//! further states, until it comes within 10⁻⁵ of the orbit's length to its saddle; beyond, the
//! linearised approach `v(s) = v_S e^{−λ|s − S|}`, `λ = √(−V''(q_s))`, gives the rest of each
//! integral in closed form (an error of order 10⁻¹⁰ relative).

use roadchaos_ode::{Direction, Discard, Dop853, Event, Integrator, Options, Output, Termination};

use crate::MelnikovError;
use crate::error::{check_omega, finite};

/// A potential `V(q)` with its first two derivatives.
pub trait Potential {
    /// `V(q)`.
    fn value(&self, q: f64) -> f64;
    /// `V'(q)`: the restoring force is `−V'(q)`.
    fn slope(&self, q: f64) -> f64;
    /// `V''(q)`.
    fn curvature(&self, q: f64) -> f64;
}

/// The separatrix of a well: the orbit at the lower barrier's energy.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Separatrix {
    /// An orbit from the saddle around the well back to it, turning at `turning` (the lower of
    /// two barriers, or the only one).
    Homoclinic {
        /// The saddle (a maximum of `V`).
        saddle: f64,
        /// Where the orbit turns (`V(turning) = V(saddle)`, on the well's other side).
        turning: f64,
    },
    /// Two orbits between saddles of equal height on either side (to 10⁻¹⁰ of the barrier).
    Heteroclinic {
        /// The saddle below the well's bottom.
        left: f64,
        /// The saddle above it.
        right: f64,
    },
}

/// The separatrix of the well of a [`Potential`] around `bottom`, and its Melnikov integrals.
///
/// ```
/// // Duffing's twin well q'' − q + q³ = 0 (V = −q²/2 + q⁴/4): the homoclinic orbit
/// // q = √2 sech s, a_c = 4c cosh(πω/2) / (3√2 πω) (Guckenheimer & Holmes §4.5)
/// use roadchaos_melnikov::{Potential, Separatrix, WellOrbit};
/// struct Duffing;
/// impl Potential for Duffing {
///     fn value(&self, q: f64) -> f64 { -q * q / 2.0 + q.powi(4) / 4.0 }
///     fn slope(&self, q: f64) -> f64 { -q + q.powi(3) }
///     fn curvature(&self, q: f64) -> f64 { -1.0 + 3.0 * q * q }
/// }
/// let orbit = WellOrbit::new(Duffing, 1.0).unwrap();
/// let Separatrix::Homoclinic { saddle, turning } = orbit.separatrix() else { panic!() };
/// assert!(saddle.abs() < 1e-15 && (turning - 2f64.sqrt()).abs() < 1e-14);
/// let (c, w) = (0.25, 1.2);
/// let pi = std::f64::consts::PI;
/// let closed = 4.0 * c * (pi * w / 2.0).cosh() / (3.0 * 2f64.sqrt() * pi * w);
/// assert!((orbit.critical_forcing(c, w).unwrap() - closed).abs() < 1e-9 * closed);
/// ```
#[derive(Debug, Clone)]
pub struct WellOrbit<P> {
    potential: P,
    bottom: f64,
    energy: f64,
    separatrix: Separatrix,
}

/// The integrals of [`WellOrbit::integrals`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MelnikovIntegrals {
    /// `∫ v² ds`.
    pub v_squared: f64,
    /// `∫ v cos(ωs) ds`.
    pub cosine: f64,
    /// `∫ v sin(ωs) ds`.
    pub sine: f64,
}

/// How far out the saddles are looked for, in units of `1 + |bottom|`.
const SPAN: f64 = 1e6;
/// The scan's first step, in the same units, and its growth per step.
const FIRST_STEP: f64 = 1e-6;
const GROWTH: f64 = 1.01;
/// A maximum's curvature is at least this fraction of the bottom's (below, a plateau).
const FLAT: f64 = 1e-12;
/// Where a leg hands over to the linearised approach, as a fraction of its length.
const HANDOVER: f64 = 1e-5;

impl<P: Potential> WellOrbit<P> {
    /// The separatrix of the well whose bottom is nearest `bottom` (refined by Newton's
    /// method): refused where that is no minimum, or no barrier stands beside it within
    /// 10⁶ (1 + |bottom|), or the lower barrier's energy is not reached on the other side.
    /// A barrier is the first maximum of `V` on its side (where `V'` changes sign, on an
    /// outward scan in steps growing from 10⁻⁶ (1 + |bottom|) by 1 % each), its curvature at
    /// least 10⁻¹² of the bottom's.
    pub fn new(potential: P, bottom: f64) -> Result<Self, MelnikovError> {
        finite("bottom", bottom)?;
        let bottom = newton(|q| potential.slope(q), |q| potential.curvature(q), bottom)
            .ok_or(MelnikovError::NoWell { near: bottom })?;
        if potential.curvature(bottom).is_nan() || potential.curvature(bottom) <= 0.0 {
            return Err(MelnikovError::NoWell { near: bottom });
        }
        let left = saddle(&potential, bottom, -1.0);
        let right = saddle(&potential, bottom, 1.0);
        let height = |q: f64| potential.value(q) - potential.value(bottom);
        let lower = match (left, right) {
            (None, None) => return Err(MelnikovError::NoBarrier { bottom }),
            (Some(l), Some(r)) if (height(l) - height(r)).abs() <= 1e-10 * height(l) => {
                let energy = potential.value(l).max(potential.value(r));
                let separatrix = Separatrix::Heteroclinic { left: l, right: r };
                return Ok(Self {
                    potential,
                    bottom,
                    energy,
                    separatrix,
                });
            }
            (Some(l), Some(r)) => {
                if height(l) < height(r) {
                    l
                } else {
                    r
                }
            }
            (Some(q), None) | (None, Some(q)) => q,
        };
        let energy = potential.value(lower);
        let side = if lower < bottom { 1.0 } else { -1.0 };
        let turning = turning_point(&potential, bottom, side, energy)
            .ok_or(MelnikovError::Unbounded { saddle: lower })?;
        let separatrix = Separatrix::Homoclinic {
            saddle: lower,
            turning,
        };
        Ok(Self {
            potential,
            bottom,
            energy,
            separatrix,
        })
    }

    /// The separatrix.
    pub fn separatrix(&self) -> Separatrix {
        self.separatrix
    }

    /// The well's bottom.
    pub fn bottom(&self) -> f64 {
        self.bottom
    }

    /// The separatrix's energy `V(q_s)` (the barrier).
    pub fn energy(&self) -> f64 {
        self.energy
    }

    /// `∫ v² ds`, `∫ v cos ωs ds` and `∫ v sin ωs ds` along the separatrix (a heteroclinic
    /// one: the upper orbit, `v > 0`), its time `s = 0` at the turning point or the bottom.
    pub fn integrals(&self, omega: f64) -> Result<MelnikovIntegrals, MelnikovError> {
        check_omega(omega)?;
        let (start, ahead, behind) = match self.separatrix {
            Separatrix::Homoclinic { saddle, turning } => ([turning, 0.0], saddle, saddle),
            Separatrix::Heteroclinic { left, right } => {
                let v = (2.0 * (self.energy - self.potential.value(self.bottom))).sqrt();
                ([self.bottom, v], right, left)
            }
        };
        let forward = self.leg(start, ahead, omega, 1.0)?;
        let backward = self.leg(start, behind, omega, -1.0)?;
        Ok(MelnikovIntegrals {
            v_squared: forward[0] + backward[0],
            cosine: forward[1] + backward[1],
            sine: forward[2] + backward[2],
        })
    }

    /// The smallest forcing amplitude `F` of `F sin(ωt + φ)` for which the Melnikov function
    /// with damping `c q'` has simple zeros: `c ∫ v² / |∫ v e^{iωs}|`.
    pub fn critical_forcing(&self, damping: f64, omega: f64) -> Result<f64, MelnikovError> {
        finite("damping", damping)?;
        let i = self.integrals(omega)?;
        Ok(damping * i.v_squared / i.cosine.hypot(i.sine))
    }

    /// One leg's `∫ v²`, `∫ v cos ωs`, `∫ v sin ωs` from `start` (time 0) to the saddle
    /// `target`, in the time direction `sign`, oriented as parts of the integrals over the line.
    fn leg(
        &self,
        start: [f64; 2],
        target: f64,
        omega: f64,
        sign: f64,
    ) -> Result<[f64; 3], MelnikovError> {
        let handover = HANDOVER * (target - start[0]).abs();
        let p = &self.potential;
        let rhs = |s: f64, y: &[f64; 5], dy: &mut [f64; 5]| {
            let (sn, cs) = (omega * s).sin_cos();
            *dy = [y[1], -p.slope(y[0]), y[1] * y[1], y[1] * cs, y[1] * sn];
        };
        let near = [Event::terminal(
            |_s: f64, y: &[f64; 5]| (y[0] - target).abs() - handover,
            Direction::Falling,
        )];
        let lambda = (-p.curvature(target)).sqrt();
        if lambda.is_nan() || lambda == 0.0 {
            return Err(MelnikovError::NoBarrier {
                bottom: self.bottom,
            });
        }
        // the leg's length in time, with room: ln(1/HANDOVER)/λ plus the time across the well
        let horizon = sign * (50.0 / lambda + 1e4 / self.potential.curvature(self.bottom).sqrt());
        let opts = Options::default().rtol(1e-13).atol(1e-15);
        let end = Integrator::new(Dop853::new(), opts).solve_with_events(
            &rhs,
            0.0,
            [start[0], start[1], 0.0, 0.0, 0.0],
            horizon,
            Output::None,
            &near,
            &mut Discard,
        )?;
        if end.termination == Termination::Completed {
            return Err(MelnikovError::Unbounded { saddle: target });
        }
        let (s, y) = (end.t, end.y);
        // v(σ) = v_S e^{−λ|σ − S|} beyond S: ∫ v² = v_S²/(2λ), ∫ v e^{iωσ} = v_S e^{iωS}/(λ ∓ iω)
        let (sn, cs) = (omega * s).sin_cos();
        let den = lambda * lambda + omega * omega;
        let w = sign * omega;
        let tail = [
            y[1] * y[1] / (2.0 * lambda),
            y[1] * (lambda * cs - w * sn) / den,
            y[1] * (lambda * sn + w * cs) / den,
        ];
        Ok([
            sign * y[2] + tail[0],
            sign * y[3] + tail[1],
            sign * y[4] + tail[2],
        ])
    }
}

/// Newton's method on `f` from `x`, to rounding; `None` where it does not settle in 100 steps.
fn newton(f: impl Fn(f64) -> f64, df: impl Fn(f64) -> f64, mut x: f64) -> Option<f64> {
    for _ in 0..100 {
        let step = f(x) / df(x);
        if !step.is_finite() {
            return (f(x) == 0.0).then_some(x);
        }
        x -= step;
        if step.abs() <= 4.0 * f64::EPSILON * x.abs().max(f64::MIN_POSITIVE) {
            return Some(x);
        }
    }
    None
}

/// Bisection of `f` on `[a, b]` (opposite signs) to adjacent floats.
fn bisect(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let fa = f(a);
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if !((a < m && m < b) || (b < m && m < a)) {
            break;
        }
        if (f(m) > 0.0) == (fa > 0.0) {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

/// The points `bottom + side · h` of the outward scan, `h` growing geometrically.
fn scan(bottom: f64, side: f64) -> impl Iterator<Item = f64> {
    let unit = 1.0 + bottom.abs();
    std::iter::successors(Some(FIRST_STEP * unit), |h| Some(h * GROWTH))
        .take_while(move |h| *h <= SPAN * unit)
        .map(move |h| bottom + side * h)
}

/// The first maximum of `V` on the `side` (±1) of the bottom: where the slope turns towards
/// the well, bracketed by the scan and bisected, then polished by Newton's method.
fn saddle(p: &impl Potential, bottom: f64, side: f64) -> Option<f64> {
    let outward = |q: f64| side * p.slope(q);
    let mut last = bottom;
    for q in scan(bottom, side) {
        let s = outward(q);
        if s.is_nan() {
            return None;
        }
        if s <= 0.0 {
            let x = bisect(outward, last, q);
            let polished = newton(|q| p.slope(q), |q| p.curvature(q), x)
                .filter(|y| (y - x).abs() <= 1e-9 * (q - last).abs().max(1e-300));
            let x = polished.unwrap_or(x);
            // a maximum, not where the slope has underflowed on a plateau
            return (-p.curvature(x) > FLAT * p.curvature(bottom)).then_some(x);
        }
        last = q;
    }
    None
}

/// Where `V` first reaches `energy` on the `side` of the bottom.
fn turning_point(p: &impl Potential, bottom: f64, side: f64, energy: f64) -> Option<f64> {
    let above = |q: f64| p.value(q) - energy;
    let mut last = bottom;
    for q in scan(bottom, side) {
        let e = above(q);
        if e.is_nan() {
            return None;
        }
        if e >= 0.0 {
            return Some(bisect(above, last, q));
        }
        if side * p.slope(q) <= 0.0 {
            // a barrier lower than the energy: the orbit would leave over it
            return None;
        }
        last = q;
    }
    None
}
