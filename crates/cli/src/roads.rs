//! The options that describe a random road (ISO 8608) and how the paper's car is driven over
//! it, shared by `roadchaos ride` and `roadchaos escape-map`, checked into the library's
//! `IsoRoadSpec` and `Drive`.

use clap::{Args, ValueEnum};
use roadchaos_drive::{Drive, DriveError, PhysicalScales};
use roadchaos_escape::{MAX_TOLERANCE, MIN_RTOL};
use roadchaos_model::{ISO_BAND, IsoRoadSpec, ModelError, RoadClass, RoadMethod, presets};
use serde_json::{Value, json};

use crate::error::CliError;

/// How a road is drawn, on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum MethodArg {
    /// A sum of cosines with the PSD's amplitudes and random phases.
    RandomPhase,
    /// Gaussian white noise shaped by the PSD (random amplitudes and phases).
    FilteredWhiteNoise,
}

impl From<MethodArg> for RoadMethod {
    fn from(m: MethodArg) -> Self {
        match m {
            MethodArg::RandomPhase => RoadMethod::RandomPhase,
            MethodArg::FilteredWhiteNoise => RoadMethod::FilteredWhiteNoise,
        }
    }
}

/// The road's spectrum and draw, except its level (`--class` or `--reference-psd`, which
/// `ride` takes once and `escape-map` as a list).
#[derive(Debug, Clone, Args)]
pub struct RoadShapeArgs {
    /// The waviness w of G_d(n) = G_d(n₀) (n/n₀)^(−w), n₀ = 0.1 cycles/m.
    #[arg(long, default_value_t = 2.0, allow_hyphen_values = true)]
    pub waviness: f64,
    /// The band of spatial frequencies, `n_min:n_max` cycles/m (ISO 8608's by default).
    #[arg(long, default_value = "0.011:2.83")]
    pub band: String,
    /// How the profile is drawn.
    #[arg(long, value_enum, default_value_t = MethodArg::RandomPhase)]
    pub method: MethodArg,
    /// The road's length, m (the profile repeats after it).
    #[arg(long, default_value_t = 2000.0, allow_hyphen_values = true)]
    pub length: f64,
    /// The seed of the road (of the first drive's road for escape-map: drive i has seed + i).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
}

/// The car and how it is driven: the paper's car in physical scales.
#[derive(Debug, Clone, Args)]
pub struct CarArgs {
    /// The body's natural frequency on the linear spring, Hz: the time scale of the paper's
    /// dimensionless car (τ = 2π f t).
    #[arg(long, default_value_t = PhysicalScales::PAPER_CAR.body_frequency(), allow_hyphen_values = true)]
    pub body_frequency: f64,
    /// The paper's unit of length, m (the saddle of its well lies at a quarter of it).
    #[arg(long, default_value_t = PhysicalScales::PAPER_CAR.length_unit, allow_hyphen_values = true)]
    pub length_unit: f64,
    /// The rate at which the response is sampled, Hz (above twice the road's highest frequency
    /// at the speed and twice W_k's 100 Hz).
    #[arg(long, default_value_t = 512.0, allow_hyphen_values = true)]
    pub sampling_rate: f64,
    /// DOP853's relative tolerance.
    #[arg(long, default_value_t = 1e-8, allow_hyphen_values = true)]
    pub rtol: f64,
    /// DOP853's absolute tolerance (of the dimensionless state).
    #[arg(long, default_value_t = 1e-10, allow_hyphen_values = true)]
    pub atol: f64,
}

/// A road's shape from the options, with `reference_psd` as its level: refused (naming the
/// flag) unless it draws.
pub fn road_spec(
    shape: &RoadShapeArgs,
    reference_psd: f64,
    level_flag: &str,
) -> Result<IsoRoadSpec, CliError> {
    let bad_band = || {
        CliError::usage(format!(
            "--band {:?}: expected n_min:n_max in cycles/m, e.g. {}:{}",
            shape.band, ISO_BAND.0, ISO_BAND.1
        ))
    };
    let (a, b) = shape.band.split_once(':').ok_or_else(bad_band)?;
    let band: (f64, f64) = (
        a.trim().parse().map_err(|_| bad_band())?,
        b.trim().parse().map_err(|_| bad_band())?,
    );
    let spec = IsoRoadSpec {
        reference_psd,
        waviness: shape.waviness,
        length: shape.length,
        band,
        method: shape.method.into(),
        seed: shape.seed,
    };
    // the spec's own checks, named by the flag that set the value
    spec.check().map_err(|e| {
        let flag = match &e {
            ModelError::NonPositive { name, .. }
            | ModelError::NonFinite { name, .. }
            | ModelError::OutOfRange { name, .. } => match *name {
                "reference_psd" => level_flag,
                "waviness" => "--waviness",
                "length" => "--length",
                _ => "--band",
            },
            ModelError::RoadBand { .. } => "--band",
            ModelError::RoadSpectrum { .. } => "--waviness",
            _ => "--length",
        };
        CliError::usage(format!("{flag}: {e}"))
    })?;
    Ok(spec)
}

/// The scales of `--body-frequency` and `--length-unit`.
fn scales_of(car: &CarArgs) -> PhysicalScales {
    PhysicalScales {
        time_scale: std::f64::consts::TAU * car.body_frequency,
        length_unit: car.length_unit,
    }
}

/// The drive of the paper's car (Eq. 8 as derived) at `speed` from the options.
pub fn drive_of(car: &CarArgs, speed: f64) -> Drive {
    Drive {
        params: presets::PAPER,
        scales: scales_of(car),
        speed,
        sampling_rate: car.sampling_rate,
        rtol: car.rtol,
        atol: car.atol,
    }
}

/// The body frequencies, Hz, a drive accepts: a car body's natural frequency is about 1 Hz,
/// and the dimensionless time grows with it (τ = 2π f t).
pub const BODY_FREQUENCY_RANGE: (f64, f64) = (0.01, 100.0);

/// The length units, m, a drive accepts (the paper's is 0.4 m).
pub const LENGTH_UNIT_RANGE: (f64, f64) = (1e-3, 10.0);

/// Checks the car's options (each in its range), naming the flag.
pub fn check_car(car: &CarArgs) -> Result<(), CliError> {
    for (flag, v, (lo, hi), unit) in [
        (
            "--body-frequency",
            car.body_frequency,
            BODY_FREQUENCY_RANGE,
            " Hz",
        ),
        ("--length-unit", car.length_unit, LENGTH_UNIT_RANGE, " m"),
        ("--rtol", car.rtol, (MIN_RTOL, MAX_TOLERANCE), ""),
    ] {
        if !(lo..=hi).contains(&v) {
            return Err(CliError::usage(format!(
                "{flag} {v}{unit}: must lie in [{lo}, {hi}]{unit}"
            )));
        }
    }
    if !(car.atol > 0.0 && car.atol <= MAX_TOLERANCE) {
        return Err(CliError::usage(format!(
            "--atol {}: must lie in (0, {MAX_TOLERANCE}]",
            car.atol
        )));
    }
    if !(car.sampling_rate.is_finite() && car.sampling_rate > 0.0) {
        return Err(CliError::usage(format!(
            "--sampling-rate {}: must be finite and > 0",
            car.sampling_rate
        )));
    }
    Ok(())
}

/// A drive's refusal, named by the flag that set the value; a failed integration is a
/// computation's failure.
pub fn drive_error(e: DriveError, speed_flag: &str) -> CliError {
    match e {
        DriveError::SamplingRate { .. } => CliError::usage(format!("--sampling-rate: {e}")),
        DriveError::NotPositive { name: "speed", .. } | DriveError::TooFast { .. } => {
            CliError::usage(format!("{speed_flag}: {e}"))
        }
        DriveError::SeedOverflow { .. } => CliError::usage(format!("--seed: {e}")),
        DriveError::Integration(_) => CliError::compute(format!(
            "the drive's integration (DOP853 at --rtol, --atol): {e}; it spans --length / {speed_flag} seconds of 2π --body-frequency time units each"
        )),
        DriveError::Ride(_) => CliError::compute(e),
        e => CliError::usage(e),
    }
}

/// The car, its scales and the solver for a sidecar.
pub fn describe_car(car: &CarArgs) -> Value {
    let p = presets::PAPER;
    json!({
        "model": "quarter-car",
        "equations": "Eqs 7-8 with epsilon = 1, Eq. 8 as derived from Eqs 1-2, state [y, v, x2, dx2/dtau]",
        "C1": p.c1, "C2": p.c2, "A1": p.a1, "A2": p.a2, "A3": p.a3, "M": p.m_ratio,
        "scales": {
            "body_frequency [Hz]": car.body_frequency,
            "time": "tau = 2 pi body_frequency t",
            "length_unit [m]": car.length_unit,
            "saddle [m]": scales_of(car).saddle_travel(p.a3).ok(),
        },
        "start": "resting on the road as one body: y = v = 0, x2 = x0(0), dx2/dt = dx0/dt(0)",
        "escape": "|y| rises through 2 y_s, y_s = 1/sqrt(-A3)",
        "solver": { "method": "DOP853", "rtol": car.rtol, "atol": car.atol },
        "sampling_rate [Hz]": car.sampling_rate,
    })
}

/// A road's spectrum for a sidecar.
pub fn describe_road(spec: &IsoRoadSpec) -> Value {
    json!({
        "standard": "ISO 8608: G_d(n) = G_d(n0) (n/n0)^(-w), n0 = 0.1 cycles/m",
        "reference_psd [m^3]": spec.reference_psd,
        "class": RoadClass::containing(spec.reference_psd).map(|c| c.label().to_string()),
        "waviness": spec.waviness,
        "band [cycles/m]": [spec.band.0, spec.band.1],
        "length [m]": spec.length,
        "method": match spec.method {
            RoadMethod::RandomPhase => "random-phase",
            RoadMethod::FilteredWhiteNoise => "filtered-white-noise",
        },
        "seed": spec.seed,
        "height_variance [m^2]": spec.variance(),
    })
}

/// `A:H` (a range of letters) or `A,C,D` (a list): the classes, in order.
pub fn classes_of(s: &str) -> Result<Vec<RoadClass>, CliError> {
    let bad = |why: String| CliError::usage(format!("--classes {s:?}: {why}"));
    let class = |t: &str| {
        t.trim()
            .parse::<RoadClass>()
            .map_err(|e| bad(e.to_string()))
    };
    let classes = if let Some((a, b)) = s.split_once(':') {
        let (a, b) = (class(a)?, class(b)?);
        if (a as usize) > (b as usize) {
            return Err(bad("the first class comes after the last".into()));
        }
        RoadClass::ALL[a as usize..=b as usize].to_vec()
    } else {
        s.split(',').map(class).collect::<Result<Vec<_>, _>>()?
    };
    let mut seen = std::collections::HashSet::new();
    if let Some(c) = classes.iter().find(|c| !seen.insert(**c)) {
        return Err(bad(format!("class {} twice", c.label())));
    }
    Ok(classes)
}
