//! Every invariant of a series at once, with the defaults the series suggests: the largest
//! Lyapunov exponent by Rosenstein's and Kantz's methods and the correlation dimension and
//! entropy — what `roadchaos invariants` and the Python package's `invariants` compute.

use crate::correlation::{CorrelationAnalysis, CorrelationSettings, check_dimensions};
use crate::divergence::{DivergenceSettings, LyapunovFromSeries};
use crate::{
    Norm, Points, Progress, RqaError, ScalingRule, correlation_of_points, grassberger_procaccia,
    kantz_divergence, kantz_epsilon, rosenstein_divergence,
};

/// How Kantz's neighbourhoods are sized.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum KantzRadius {
    /// This ε, in the data's units.
    Fixed(f64),
    /// The ε of about this many neighbours per reference ([`kantz_epsilon`]).
    Neighbours(f64),
}

/// What to estimate and how; `None` takes what the series suggests
/// ([`DivergenceSettings::for_points`]).
#[derive(Debug, Clone, PartialEq)]
pub struct InvariantSettings {
    /// The norm of every distance.
    pub norm: Norm,
    /// The sampling interval (1 for a map), in the time unit of the exponents.
    pub dt: f64,
    /// The Theiler window, `|i − j| < theiler` apart are no neighbours.
    pub theiler: Option<usize>,
    /// Steps the pairs are followed.
    pub horizon: Option<usize>,
    /// Rosenstein's exponent.
    pub rosenstein: bool,
    /// Kantz's exponent, with this radius.
    pub kantz: Option<KantzRadius>,
    /// The correlation sums in these embedding dimensions (of a scalar series, empty: the
    /// embedding's and the next two; the points as they are otherwise): the grid, the pairs and the Theiler window from `correlation`
    /// (whose norm and window are replaced by the ones above).
    pub correlation: Option<(Vec<usize>, CorrelationSettings)>,
    /// The rule that chooses every scaling region.
    pub rule: ScalingRule,
}

impl InvariantSettings {
    /// Every value in its range, before any work: `dt`, the horizon, Kantz's radius, the
    /// correlation dimensions and grid, the scaling rule.
    pub fn check(&self) -> Result<(), RqaError> {
        if !(self.dt.is_finite() && self.dt > 0.0) {
            return Err(RqaError::BadSamplingInterval { dt: self.dt });
        }
        if self.horizon == Some(0) {
            return Err(RqaError::BadMinLength {
                name: "horizon",
                value: 0,
            });
        }
        let (name, value) = match self.kantz {
            Some(KantzRadius::Fixed(e)) => ("epsilon", e),
            Some(KantzRadius::Neighbours(k)) => ("Kantz epsilon (neighbours per reference)", k),
            None => ("", 1.0),
        };
        if !(value.is_finite() && value > 0.0) {
            return Err(RqaError::BadThreshold { name, value });
        }
        if let Some((dims, c)) = &self.correlation {
            check_dimensions(dims)?;
            c.check()?;
        }
        self.rule.check()
    }
}

/// The invariants of a series and the settings that gave them.
#[derive(Debug, Clone, PartialEq)]
pub struct Invariants {
    /// The divergence settings used (the defaults resolved).
    pub divergence: DivergenceSettings,
    /// Rosenstein's exponent.
    pub rosenstein: Option<LyapunovFromSeries>,
    /// Kantz's exponent and the ε it used.
    pub kantz: Option<(f64, LyapunovFromSeries)>,
    /// The correlation sums, `D₂` and `K₂`.
    pub correlation: Option<CorrelationAnalysis>,
}

/// The scalar series behind delay-embedded points: its samples and the delay.
#[derive(Debug, Clone, Copy)]
pub struct Embedded<'a> {
    /// The samples.
    pub series: &'a [f64],
    /// The delay in samples.
    pub delay: usize,
}

/// The invariants of `points` (delay vectors of `embedded`, if given: then the correlation
/// sums are those of the series embedded in each dimension asked for, with `K₂`; no
/// dimensions asked for: `m` and the next two). The settings are checked first
/// ([`InvariantSettings::check`]). `progress` counts the references and pairs of every pass; cancelled, the run stops with
/// [`RqaError::Cancelled`].
pub fn invariants(
    points: &Points,
    embedded: Option<Embedded>,
    settings: &InvariantSettings,
    progress: &Progress,
) -> Result<Invariants, RqaError> {
    settings.check()?;
    let suggested = DivergenceSettings::for_points(points, settings.norm);
    let theiler = settings
        .theiler
        .or(suggested.map(|s| s.theiler))
        .ok_or(RqaError::ConstantSeries)?;
    let horizon = settings
        .horizon
        .or(suggested.map(|s| s.horizon))
        .ok_or(RqaError::ConstantSeries)?;
    let divergence = DivergenceSettings {
        norm: settings.norm,
        theiler,
        horizon,
    };
    let (dt, rule) = (settings.dt, &settings.rule);
    let rosenstein = settings
        .rosenstein
        .then(|| rosenstein_divergence(points, &divergence, progress)?.exponent(dt, rule))
        .transpose()?;
    let kantz = settings
        .kantz
        .map(|radius| -> Result<_, RqaError> {
            let eps = match radius {
                KantzRadius::Fixed(e) => e,
                KantzRadius::Neighbours(k) => kantz_epsilon(points, &divergence, k, progress)?,
            };
            Ok((
                eps,
                kantz_divergence(points, eps, &divergence, progress)?.exponent(dt, rule)?,
            ))
        })
        .transpose()?;
    let correlation = settings
        .correlation
        .as_ref()
        .map(|(dims, c)| {
            let c = CorrelationSettings {
                norm: settings.norm,
                theiler,
                rule: *rule,
                ..*c
            };
            let m = points.dims();
            let dims = if dims.is_empty() {
                (m..m + 3).collect()
            } else {
                dims.clone()
            };
            match embedded {
                Some(e) => grassberger_procaccia(e.series, e.delay, &dims, dt, &c, progress),
                None => correlation_of_points(points, &c, progress),
            }
        })
        .transpose()?;
    Ok(Invariants {
        divergence,
        rosenstein,
        kantz,
        correlation,
    })
}
