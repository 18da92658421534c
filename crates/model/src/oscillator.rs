//! The quarter car as an [`Oscillator`] of `roadchaos-escape`: its experiments (simulation,
//! sweeps of the road's (ω, a), safe basins) run through the generic code.

use roadchaos_escape::{LANES, Oscillator};

use crate::error::ModelError;
use crate::{
    DimensionlessParams, EscapeRule, Harmonic, QuarterCar, QuarterCarBatch, QuarterCarTangentBatch,
    UnsprungResponse, Variant, barrier_energy, potential, saddle,
};

/// The quarter car on a harmonic road `a cos ωτ`, state `[y, v, x2, ẋ2]`, with the well
/// coordinate `y` (the suspension deflection) and its rate `v`, escaping when `|y|` passes
/// twice the saddle ([`EscapeRule`] with [`ESCAPE_FACTOR`](crate::ESCAPE_FACTOR)).
///
/// A basin's initial states put the unsprung mass on its steady state of Eq. 9
/// ([`UnsprungResponse::state_at_zero`]), so it brings no transient of its own.
///
/// ```
/// use roadchaos_escape::{Class, Progress, RunLength, sweep};
/// use roadchaos_model::{QuarterCarOscillator, Variant, presets};
/// let car = QuarterCarOscillator::new(presets::PAPER, Variant::AsPrinted).unwrap();
/// // the paper's point '2' escapes from rest, a tenth of its amplitude does not
/// let points = sweep(&car, &[1.5], &[0.012, 0.12115], 300.0, RunLength::Full, &Progress::new()).unwrap();
/// assert_eq!(points[0].outcome.class(), Class::Periodic);
/// assert_eq!(points[1].outcome.class(), Class::Escaped);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuarterCarOscillator {
    params: DimensionlessParams,
    variant: Variant,
    rule: EscapeRule,
    saddle: f64,
    barrier: f64,
}

impl QuarterCarOscillator {
    /// The quarter car with validated parameters (`A3 < 0`, so that there is a well).
    pub fn new(params: DimensionlessParams, variant: Variant) -> Result<Self, ModelError> {
        params.validate()?;
        Ok(Self {
            params,
            variant,
            rule: EscapeRule::new(params.a3, crate::ESCAPE_FACTOR)?,
            saddle: saddle(params.a3)?,
            barrier: barrier_energy(params.a3)?,
        })
    }

    /// The parameter groups.
    pub fn params(&self) -> &DimensionlessParams {
        &self.params
    }

    /// Which Eq. 8.
    pub fn variant(&self) -> Variant {
        self.variant
    }

    /// The escape rule.
    pub fn escape_rule(&self) -> EscapeRule {
        self.rule
    }
}

impl Oscillator<4, 8> for QuarterCarOscillator {
    type Batch = QuarterCarBatch<LANES>;
    type TangentBatch = QuarterCarTangentBatch<LANES>;
    type Single = QuarterCar<Harmonic>;

    fn batch(&self, omega: f64, a: [f64; LANES]) -> QuarterCarBatch<LANES> {
        QuarterCarBatch {
            params: self.params,
            omega,
            a,
            variant: self.variant,
        }
    }
    fn tangent_batch(&self, omega: f64, a: [f64; LANES]) -> QuarterCarTangentBatch<LANES> {
        QuarterCarTangentBatch(self.batch(omega, a))
    }
    fn single(&self, omega: f64, a: f64) -> QuarterCar<Harmonic> {
        QuarterCar {
            params: self.params,
            road: Harmonic { a, omega },
            variant: self.variant,
        }
    }
    fn component_names(&self) -> [&'static str; 4] {
        [
            "y [a units]",
            "v [a units/tau]",
            "x2 [a units]",
            "dx2/dtau [a units/tau]",
        ]
    }
    #[inline(always)]
    fn escaped(&self, state: &[f64]) -> bool {
        self.rule.escaped(state)
    }
    #[inline(always)]
    fn escape_margin(&self, state: &[f64; 4]) -> f64 {
        self.rule.margin(state)
    }
    fn basin_state(&self, omega: f64, a: f64, q: f64, p: f64) -> [f64; 4] {
        let [x2, w] = UnsprungResponse::new(&self.params, self.variant, omega)
            .map_or([f64::NAN; 2], |r| r.state_at_zero(omega, a));
        [q, p, x2, w]
    }
    fn in_well(&self, q: f64, p: f64) -> bool {
        q.abs() < self.saddle && 0.5 * p * p + potential(q, self.params.a3) < self.barrier
    }
}
