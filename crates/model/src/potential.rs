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

/// A terminal event for escape from the potential well: `|y|` rises through `factor · y_s`
/// (state layout `[y, v, x2, ẋ2]` of [`QuarterCar`](crate::QuarterCar)).
///
/// Beyond the saddle the softening spring pushes `y` outwards and the model blows up in finite
/// time, so integration must stop at this event. A `factor` of 2 leaves practically no way
/// back: there the spring force `−(y + A3 y³)` points outwards with magnitude `6 y_s`, over 15
/// times the largest restoring force inside the well (`2 y_s / (3√3)`).
pub fn escape_event(
    a3: f64,
    factor: f64,
) -> Result<Event<impl Fn(f64, &[f64; 4]) -> f64 + Copy + Send + Sync>, ModelError> {
    let ys = saddle(a3)?;
    finite("factor", factor)?;
    if factor <= 1.0 {
        return Err(ModelError::EscapeBound { factor });
    }
    let bound2 = (factor * ys).powi(2);
    Ok(Event::terminal(
        move |_t: f64, s: &[f64; 4]| s[0] * s[0] - bound2,
        Direction::Rising,
    ))
}
