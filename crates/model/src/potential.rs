//! The effective potential of the relative motion (Eq. 12), its saddles and the escape event.

use crate::error::{ModelError, finite};
use roadchaos_ode::{Direction, Event};

/// `V(y) = y²/2 + A3 y⁴/4` (Eq. 12): the potential of the unperturbed relative motion
/// `ÿ + y + A3 y³ = 0`.
#[inline]
pub fn potential(y: f64, a3: f64) -> f64 {
    let y2 = y * y;
    0.5 * y2 + 0.25 * a3 * y2 * y2
}

/// Position of the two saddles (maxima of `V`), `y_s = 1/√(−A3)`, for `A3 < 0`; they are at
/// `±y_s`. (The paper prints `±√(A3⁻¹)`, imaginary for its negative `A3`: see the errata.)
///
/// ```
/// assert_eq!(roadchaos_model::saddle(-16.0).unwrap(), 0.25);
/// assert!(roadchaos_model::saddle(1.0).is_err());
/// ```
pub fn saddle(a3: f64) -> Result<f64, ModelError> {
    finite("A3", a3)?;
    if a3 < 0.0 {
        Ok(1.0 / (-a3).sqrt())
    } else {
        Err(ModelError::NoSaddle { a3 })
    }
}

/// Height of the barrier, `V(±y_s) = 1/(4|A3|)`: the energy of the heteroclinic orbits.
pub fn barrier_energy(a3: f64) -> Result<f64, ModelError> {
    let ys = saddle(a3)?;
    Ok(potential(ys, a3))
}

/// The quarter car's escape rule: `|y|` beyond `factor · y_s`, once for the batched
/// experiments ([`escaped`](Self::escaped)) and the adaptive solvers
/// ([`margin`](Self::margin), [`event`](Self::event)).
///
/// Beyond the saddle the softening spring pushes `y` outwards and the model blows up in finite
/// time, so integration must stop there. A `factor` of 2 (the experiments' choice,
/// [`ESCAPE_FACTOR`]) leaves practically no way back: there the spring force `−(y + A3 y³)`
/// points outwards with magnitude `6 y_s`, over 15 times the largest restoring force inside the
/// well (`2 y_s / (3√3)`).
///
/// ```
/// let rule = roadchaos_model::EscapeRule::new(-16.0, 2.0).unwrap(); // y_s = 0.25
/// assert!(rule.escaped(&[0.51, 0.0, 0.0, 0.0]) && !rule.escaped(&[-0.49, 0.0, 0.0, 0.0]));
/// assert!(rule.margin(&[0.51, 0.0, 0.0, 0.0]) > 0.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EscapeRule {
    bound: f64,
    bound2: f64,
}

/// The escape bound of the experiments, in units of the saddle's distance `y_s`.
pub const ESCAPE_FACTOR: f64 = 2.0;

impl EscapeRule {
    /// Escape beyond `factor · y_s` (`factor > 1`), `y_s = 1/√(−A3)`.
    pub fn new(a3: f64, factor: f64) -> Result<Self, ModelError> {
        let ys = saddle(a3)?;
        finite("factor", factor)?;
        if factor <= 1.0 {
            return Err(ModelError::EscapeBound { factor });
        }
        Ok(Self {
            bound: factor * ys,
            bound2: (factor * ys).powi(2),
        })
    }

    /// `|y| > factor · y_s` (the state's first component is `y`).
    #[inline(always)]
    pub fn escaped(&self, state: &[f64]) -> bool {
        state[0].abs() > self.bound
    }

    /// `y² − (factor · y_s)²`: positive exactly when [`escaped`](Self::escaped) (up to
    /// rounding at the bound), rising through 0 at escape.
    #[inline(always)]
    pub fn margin(&self, state: &[f64; 4]) -> f64 {
        state[0] * state[0] - self.bound2
    }

    /// The terminal event of the rule for the solvers of `roadchaos-ode` (state layout
    /// `[y, v, x2, ẋ2]` of [`QuarterCar`](crate::QuarterCar)).
    pub fn event(self) -> Event<impl Fn(f64, &[f64; 4]) -> f64 + Copy + Send + Sync> {
        Event::terminal(
            move |_t: f64, s: &[f64; 4]| self.margin(s),
            Direction::Rising,
        )
    }
}

/// A terminal event for escape from the potential well: `|y|` rises through `factor · y_s`
/// ([`EscapeRule::event`]).
pub fn escape_event(
    a3: f64,
    factor: f64,
) -> Result<Event<impl Fn(f64, &[f64; 4]) -> f64 + Copy + Send + Sync>, ModelError> {
    Ok(EscapeRule::new(a3, factor)?.event())
}
