//! The physical equations of motion (Eqs 1-2).

use crate::error::ModelError;
use crate::{PhysicalParams, RoadProfile};
use roadchaos_ode::System;

/// The quarter car in physical form, Eqs 1-2 of the paper, state `[x1, ẋ1, x2, ẋ2]` (sprung and
/// unsprung displacements and velocities) in physical time `t`:
///
/// ```text
/// m1 ẍ1 = −c1 (ẋ1 − ẋ2) − α1 (x1 − x2) − β1 (x1 − x2)³
/// m2 ẍ2 = −c2 (ẋ2 − ẋ0) + c1 (ẋ1 − ẋ2) − α2 (x2 − x0) + α1 (x1 − x2) + β1 (x1 − x2)³
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PhysicalQuarterCar<R> {
    /// Physical parameters.
    pub params: PhysicalParams,
    /// The road under the tyre.
    pub road: R,
}

impl<R: RoadProfile> PhysicalQuarterCar<R> {
    /// The model, with validated parameters.
    pub fn new(params: PhysicalParams, road: R) -> Result<Self, ModelError> {
        params.validate()?;
        Ok(Self { params, road })
    }
}

impl<R: RoadProfile> System<4> for PhysicalQuarterCar<R> {
    #[inline]
    fn rhs(&self, t: f64, s: &[f64; 4], ds: &mut [f64; 4]) {
        let p = &self.params;
        let [x1, v1, x2, v2] = *s;
        let y = x1 - x2;
        let ydot = v1 - v2;
        let spring = p.c1 * ydot + p.alpha1 * y + p.beta1 * y * y * y;
        let tyre = p.c2 * (v2 - self.road.dx0(t)) + p.alpha2 * (x2 - self.road.x0(t));
        ds[0] = v1;
        ds[1] = -spring / p.m1;
        ds[2] = v2;
        ds[3] = (spring - tyre) / p.m2;
    }
}
