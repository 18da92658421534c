//! The dimensionless car of Eq. 8 driven over a random road in physical units: the scales that
//! give the paper's numbers metres and seconds, one drive's response and its ride numbers
//! (ISO 2631-1 comfort, suspension travel, dynamic tyre load), and the escape statistics of
//! many drives.
//!
//! The paper's car has no physical size: its equations (Eqs 7-8) are written in the time `τ`
//! and in lengths of an unstated unit. Two numbers give it one ([`PhysicalScales`]): the rate
//! `Ω` of the dimensionless time (`τ = Ω t`, 1/s; for the paper's `A1 = 1` it is the body's
//! natural angular frequency `√(α1/m1)`) and the length unit `ℓ` (m). The equations stay
//! exactly the paper's; only the road and the outputs are converted.

use std::f64::consts::{SQRT_2, TAU};

use roadchaos_escape::{EnsembleEscape, Progress, Solver, ensemble_escape_from};
use roadchaos_ode::{Direction, Dop853, Event, Integrator, Options, Output, System, Termination};
use roadchaos_ride::{Comfort, Weighting, comfort};

use roadchaos_model::{
    DimensionlessParams, ESCAPE_FACTOR, EscapeRule, IsoRoad, IsoRoadSpec, PhysicalParams,
    QuarterCar, RoadProfile, Variant,
};

use crate::error::{DriveError, positive};

/// The fastest drive accepted, m/s (540 km/h): beyond it no car drives, and the road's
/// frequencies outrun any sampling rate.
pub const MAX_SPEED: f64 = 150.0;

/// Standard gravity, m/s² (the static tyre load `(m1 + m2) g`).
pub const GRAVITY: f64 = 9.806_65;

/// The upper end of ISO 2631-1's `W_k` band, Hz: a drive is sampled at more than twice it.
pub const WEIGHTING_BAND_LIMIT: f64 = 100.0;

/// The physical scales of the dimensionless car: `τ = Ω t` and lengths in units of `ℓ`.
///
/// With them the paper's parameters are a physical car ([`physical_params`](Self::physical_params)):
/// `α1/m1 = Ω²`, `c1/m1 = C1 A1 Ω`, `α2/m1 = A2 Ω²`, `c2/m1 = C2 A1 Ω`, `m2 = m1/M`,
/// `β1/m1 = A3 Ω²/ℓ²` — Eqs 1-2, whose dimensionless form in `τ` is Eq. 8 as derived
/// ([`Variant::Derived`]), the form every drive integrates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PhysicalScales {
    /// `Ω`, 1/s: the rate of the dimensionless time, `τ = Ω t`.
    pub time_scale: f64,
    /// `ℓ`, m: the unit of the dimensionless lengths `y`, `x2`, `x0`.
    pub length_unit: f64,
}

impl PhysicalScales {
    /// This project's choice for the paper's car on real roads: a body frequency of 1 Hz
    /// (`Ω = 2π /s`, a passenger car's 1–1.5 Hz) and `ℓ = 0.4 m`, which puts the saddle of the
    /// paper's well (`y_s = 1/√16 = 0.25`) at 10 cm of suspension travel, a car's bump-stop
    /// range. Neither number is in the paper.
    pub const PAPER_CAR: Self = Self {
        time_scale: TAU,
        length_unit: 0.4,
    };

    /// Checks both scales: positive and finite.
    pub fn check(&self) -> Result<(), DriveError> {
        positive("time_scale", self.time_scale)?;
        positive("length_unit", self.length_unit)?;
        Ok(())
    }

    /// The body's natural frequency on the linear spring, Hz: `Ω / 2π`.
    pub fn body_frequency(&self) -> f64 {
        self.time_scale / TAU
    }

    /// The physical car of sprung mass `m1` (kg) whose Eqs 1-2 are `p`'s Eq. 8 as derived in
    /// these scales (SI units).
    ///
    /// ```
    /// use roadchaos_drive::PhysicalScales;
    /// use roadchaos_model::presets;
    /// let car = PhysicalScales::PAPER_CAR.physical_params(&presets::PAPER, 250.0).unwrap();
    /// // 1 Hz on the linear spring; the saddle at y_s = √(α1/|β1|) = 0.1 m
    /// assert!(((car.alpha1 / car.m1).sqrt() / std::f64::consts::TAU - 1.0).abs() < 1e-12);
    /// assert!(((car.alpha1 / -car.beta1).sqrt() - 0.1).abs() < 1e-12);
    /// ```
    pub fn physical_params(
        &self,
        p: &DimensionlessParams,
        m1: f64,
    ) -> Result<PhysicalParams, DriveError> {
        self.check()?;
        p.validate()?;
        let m1 = positive("m1", m1)?;
        let (w, l) = (self.time_scale, self.length_unit);
        Ok(PhysicalParams {
            m1,
            m2: m1 / p.m_ratio,
            c1: p.c1 * p.a1 * w * m1,
            c2: p.c2 * p.a1 * w * m1,
            alpha1: w * w * m1,
            alpha2: p.a2 * w * w * m1,
            beta1: p.a3 * w * w * m1 / (l * l),
        })
    }

    /// The suspension travel at the well's saddle, m: `ℓ y_s`, `y_s = 1/√(−A3)` in units of `ℓ`
    /// ([`saddle`](roadchaos_model::saddle)); a drive escapes at twice it.
    ///
    /// ```
    /// use roadchaos_drive::PhysicalScales;
    /// // the paper's A3 = −16: y_s = 0.25 ℓ, 10 cm for ℓ = 0.4 m
    /// assert!((PhysicalScales::PAPER_CAR.saddle_travel(-16.0).unwrap() - 0.1).abs() < 1e-15);
    /// ```
    pub fn saddle_travel(&self, a3: f64) -> Result<f64, DriveError> {
        Ok(self.length_unit * roadchaos_model::saddle(a3)?)
    }

    /// The RMS vertical velocity of the harmonic road `x0 = a cos ωτ` (dimensionless `a`, `ω`),
    /// m/s: `ℓ Ω a ω / √2`.
    pub fn harmonic_road_velocity_rms(&self, a: f64, omega: f64) -> f64 {
        self.length_unit * self.time_scale * a * omega / SQRT_2
    }
}

/// How a car is driven over a road: which car, in which scales, how fast, how finely the
/// response is sampled and how accurately it is integrated (DOP853).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Drive {
    /// The car's parameter groups (integrated as [`Variant::Derived`]).
    pub params: DimensionlessParams,
    /// Its physical scales.
    pub scales: PhysicalScales,
    /// The speed, m/s.
    pub speed: f64,
    /// The rate at which the response is sampled, Hz.
    pub sampling_rate: f64,
    /// DOP853's relative tolerance.
    pub rtol: f64,
    /// DOP853's absolute tolerance (on the dimensionless state).
    pub atol: f64,
}

impl Drive {
    /// The paper's car ([`presets::PAPER`](roadchaos_model::presets::PAPER)) in
    /// [`PhysicalScales::PAPER_CAR`] at `speed` m/s, sampled at 512 Hz, `rtol = 1e-8`,
    /// `atol = 1e-10`.
    pub fn paper_car(speed: f64) -> Self {
        Self {
            params: roadchaos_model::presets::PAPER,
            scales: PhysicalScales::PAPER_CAR,
            speed,
            sampling_rate: 512.0,
            rtol: 1e-8,
            atol: 1e-10,
        }
    }

    /// Checks the settings against a road of `road`'s band (before a road is drawn): the car,
    /// the scales, a positive speed, and a sampling rate above twice both the road's highest
    /// frequency `v n_max` and the `W_k` band limit.
    pub fn check(&self, road: &IsoRoadSpec) -> Result<(), DriveError> {
        let n_max = road.band.1;
        self.scales.check()?;
        self.params.validate()?;
        positive("speed", self.speed)?;
        if self.speed > MAX_SPEED {
            return Err(DriveError::TooFast { speed: self.speed });
        }
        let rate = positive("sampling_rate", self.sampling_rate)?;
        let min = 2.0 * (self.speed * n_max).max(WEIGHTING_BAND_LIMIT);
        if rate <= min {
            return Err(DriveError::SamplingRate { rate, min });
        }
        Ok(())
    }

    fn car(&self, road: &IsoRoad) -> Result<QuarterCar<IsoRoad>, DriveError> {
        let road = road
            .clone()
            .at_speed(self.speed)?
            .to_dimensionless(self.scales.time_scale, self.scales.length_unit)?;
        Ok(QuarterCar::new(self.params, road, Variant::Derived)?)
    }

    /// The state at `t = 0`: the car resting on the road as one body, the suspension relaxed
    /// (`y = v = 0`) and the wheel on the road moving with it (`x2 = x0(0)`, `ẋ2 = ẋ0(0)`).
    fn initial(car: &QuarterCar<IsoRoad>) -> [f64; 4] {
        let (x0, dx0) = car.road.x0_dx0(0.0);
        [0.0, 0.0, x0, dx0]
    }

    fn escape_rule(&self) -> Result<EscapeRule, DriveError> {
        Ok(EscapeRule::new(self.params.a3, ESCAPE_FACTOR)?)
    }
}

/// When and where a drive left the well (`|y|` through twice the saddle).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoadEscape {
    /// The time, s.
    pub time: f64,
    /// The distance driven, m.
    pub distance: f64,
}

/// One drive over one length of a road, sampled every `1 / sampling_rate` s from `t = 0` until
/// the end of the road or the escape, in SI units (structure of arrays, one entry per sample).
#[derive(Debug, Clone, PartialEq)]
pub struct DriveResponse {
    /// The sampling rate, Hz.
    pub sampling_rate: f64,
    /// Time, s.
    pub time: Vec<f64>,
    /// Distance driven, m.
    pub distance: Vec<f64>,
    /// Road height under the wheel, m.
    pub road_height: Vec<f64>,
    /// Vertical velocity of the road under the wheel, m/s.
    pub road_velocity: Vec<f64>,
    /// Suspension travel `x1 − x2`, m (positive in extension).
    pub suspension_travel: Vec<f64>,
    /// Wheel displacement `x2`, m.
    pub wheel_displacement: Vec<f64>,
    /// Body acceleration `ẍ1`, m/s².
    pub body_acceleration: Vec<f64>,
    /// The body acceleration weighted by ISO 2631-1's `W_k` (in the frequency domain, exact at
    /// every bin; [`Weighting::weight`]), m/s².
    pub weighted_body_acceleration: Vec<f64>,
    /// The dynamic tyre load over the static one, `(α2 (x0 − x2) + c2 (ẋ0 − ẋ2)) / ((m1 + m2) g)`
    /// (−1: the wheel is unloaded; the linear tyre does not lift off, so below −1 it pulls).
    pub relative_tyre_load: Vec<f64>,
    /// The escape, if the car left the well before the end of the road.
    pub escape: Option<RoadEscape>,
}

/// What a drive scores: ISO 2631-1's comfort numbers, suspension travel, road holding.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriveSummary {
    /// Weighted RMS, VDV and crest factor of the body acceleration (ISO 2631-1).
    pub comfort: Comfort,
    /// RMS of the unweighted body acceleration, m/s².
    pub body_acceleration_rms: f64,
    /// RMS suspension travel, m.
    pub travel_rms: f64,
    /// Largest `|travel|`, m.
    pub travel_peak: f64,
    /// RMS of the relative dynamic tyre load.
    pub tyre_load_rms: f64,
    /// The least relative dynamic tyre load (−1 or below: the wheel unloads).
    pub tyre_load_min: f64,
    /// The share of the samples at which the wheel is unloaded (relative load ≤ −1).
    pub unloaded_fraction: f64,
    /// The escape, if any.
    pub escape: Option<RoadEscape>,
}

fn rms(x: &[f64]) -> f64 {
    (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
}

impl DriveResponse {
    /// The number of samples.
    pub fn len(&self) -> usize {
        self.time.len()
    }

    /// `true` when no sample was taken (never for a response of [`drive`]).
    pub fn is_empty(&self) -> bool {
        self.time.is_empty()
    }

    /// The drive's scores over its samples.
    pub fn summary(&self) -> Result<DriveSummary, DriveError> {
        let comfort = comfort(&self.weighted_body_acceleration, 1.0 / self.sampling_rate)?;
        let load = &self.relative_tyre_load;
        Ok(DriveSummary {
            comfort,
            body_acceleration_rms: rms(&self.body_acceleration),
            travel_rms: rms(&self.suspension_travel),
            travel_peak: self
                .suspension_travel
                .iter()
                .fold(0.0, |m, v| f64::max(m, v.abs())),
            tyre_load_rms: rms(load),
            tyre_load_min: load.iter().copied().fold(f64::INFINITY, f64::min),
            unloaded_fraction: load.iter().filter(|&&f| f <= -1.0).count() as f64
                / load.len() as f64,
            escape: self.escape,
        })
    }
}

/// Drives `d`'s car once over the whole length of `road` (from rest on it, [`Drive`]), with
/// the escape as a terminal event, and returns its sampled response.
///
/// ```
/// use roadchaos_drive::{Drive, Progress, drive};
/// use roadchaos_model::{IsoRoadSpec, RoadClass};
/// let road = IsoRoadSpec::class(RoadClass::B, 200.0, 1).generate().unwrap();
/// let r = drive(&road, &Drive::paper_car(20.0), &Progress::new()).unwrap();
/// assert_eq!(r.len(), 5120); // 10 s at 512 Hz
/// let s = r.summary().unwrap();
/// assert!(s.escape.is_none() && s.travel_peak < 0.1); // a class B road stays in the well
/// ```
///
/// `progress` counts samples taken (the total, `⌊L / v · rate⌋`, is set before the first; a
/// car that escapes stops short of it); after [`Progress::cancel`] the drive returns
/// [`DriveError::Cancelled`] once the integration has returned.
pub fn drive(road: &IsoRoad, d: &Drive, progress: &Progress) -> Result<DriveResponse, DriveError> {
    d.check(road.spec())?;
    let car = d.car(road)?;
    let rule = d.escape_rule()?;
    let PhysicalScales {
        time_scale: w,
        length_unit: l,
    } = d.scales;
    let duration = road.spec().length / d.speed;
    let samples = (duration * d.sampling_rate).floor().max(1.0) as usize;
    progress.add_total(samples as u64);
    let dtau = w / d.sampling_rate;
    let end = dtau * (samples - 1) as f64;
    let p = &d.params;
    let static_load = (1.0 + 1.0 / p.m_ratio) * GRAVITY;
    let mut r = DriveResponse {
        sampling_rate: d.sampling_rate,
        time: Vec::with_capacity(samples),
        distance: Vec::with_capacity(samples),
        road_height: Vec::with_capacity(samples),
        road_velocity: Vec::with_capacity(samples),
        suspension_travel: Vec::with_capacity(samples),
        wheel_displacement: Vec::with_capacity(samples),
        body_acceleration: Vec::with_capacity(samples),
        weighted_body_acceleration: Vec::new(),
        relative_tyre_load: Vec::with_capacity(samples),
        escape: None,
    };
    let escape = [Event::terminal(
        |_t: f64, s: &[f64; 4]| rule.margin(s),
        Direction::Rising,
    )];
    let opts = Options::default().rtol(d.rtol).atol(d.atol);
    let initial = Drive::initial(&car);
    let mut ds = [0.0; 4];
    let sol = Integrator::new(Dop853::new(), opts).solve_with_events(
        &car,
        0.0,
        initial,
        end,
        Output::Grid { dt: dtau },
        &escape,
        &mut |tau: f64, s: &[f64; 4]| {
            let t = tau / w;
            let (x0, dx0) = car.road.x0_dx0(tau);
            car.rhs(tau, s, &mut ds);
            let [y, _, x2, dx2] = *s;
            progress.advance(1);
            r.time.push(t);
            r.distance.push(d.speed * t);
            r.road_height.push(l * x0);
            r.road_velocity.push(l * w * dx0);
            r.suspension_travel.push(l * y);
            r.wheel_displacement.push(l * x2);
            // x1'' = y'' + x2'' = v' + w', in τ
            r.body_acceleration.push(l * w * w * (ds[1] + ds[3]));
            let tyre = p.a2 * (x0 - x2) + p.c2 * p.a1 * (dx0 - dx2);
            r.relative_tyre_load.push(l * w * w * tyre / static_load);
        },
    )?;
    if progress.is_cancelled() {
        return Err(DriveError::Cancelled);
    }
    if let Termination::Event { .. } = sol.termination {
        let t = sol.t / w;
        r.escape = Some(RoadEscape {
            time: t,
            distance: d.speed * t,
        });
    }
    r.weighted_body_acceleration = Weighting::wk().weight(&r.body_acceleration, d.sampling_rate)?;
    Ok(r)
}

/// The escape statistics of `members` drives of `d`'s car over roads drawn from `spec` with the
/// seeds `spec.seed + i`, `i = 0 … members − 1` (member `i`'s road is the one
/// `IsoRoadSpec { seed: spec.seed + i, .. }` draws), each over the road's whole length from
/// rest on it. The escape times and the horizon are in seconds; in parallel over members with
/// the `rayon` feature, the same on any number of threads.
///
/// ```
/// use roadchaos_drive::{Drive, road_escape};
/// use roadchaos_model::{IsoRoadSpec, RoadClass};
/// let spec = IsoRoadSpec::class(RoadClass::A, 100.0, 1);
/// let e = road_escape(&spec, 4, &Drive::paper_car(20.0)).unwrap();
/// assert_eq!(e.horizon, 5.0);
/// assert_eq!(e.probability().count, 0); // class A: no escape
/// ```
pub fn road_escape(
    spec: &IsoRoadSpec,
    members: usize,
    d: &Drive,
) -> Result<EnsembleEscape, DriveError> {
    d.check(spec)?;
    check_seeds(spec, members)?;
    // a road's refusals depend on its length, band and grid, never on its seed: checked here,
    // once, for every member
    let first = spec.generate()?;
    d.car(&first)?;
    let rule = d.escape_rule()?;
    let w = d.scales.time_scale;
    let horizon = spec.length / d.speed * w;
    let e = ensemble_escape_from(
        members,
        |i| {
            let road = IsoRoadSpec {
                seed: spec.seed + i as u64,
                ..*spec
            }
            .generate()
            .expect("checked above: a road's refusals do not depend on its seed");
            let car = d
                .car(&road)
                .expect("checked above: the speed and the scales");
            let start = Drive::initial(&car);
            (car, start)
        },
        horizon,
        |s: &[f64; 4]| rule.margin(s),
        Solver::Dop853 {
            rtol: d.rtol,
            atol: d.atol,
        },
    )?;
    Ok(EnsembleEscape {
        times: e.times.iter().map(|t| t.map(|t| t / w)).collect(),
        horizon: spec.length / d.speed,
    })
}

/// Refuses `members` drives from `spec.seed` on whose seeds `seed + i` would pass `u64::MAX`.
pub(crate) fn check_seeds(spec: &IsoRoadSpec, members: usize) -> Result<(), DriveError> {
    match spec.seed.checked_add(members.saturating_sub(1) as u64) {
        Some(_) => Ok(()),
        None => Err(DriveError::SeedOverflow {
            seed: spec.seed,
            members,
        }),
    }
}
