//! The paper's car on random ISO 8608 roads (`roadchaos-drive`): `ride` (one drive, its road,
//! response and ride numbers) and `escape_map` (the escape probability over road roughness and
//! speed), as `roadchaos ride` and `roadchaos escape-map` (the same tables and numbers).

use pyo3::prelude::*;
use pyo3::types::{PyAnyMethods, PyDict, PyDictMethods};
use roadchaos_drive::{Drive, DriveError, PhysicalScales, drive, escape_map as map_escapes};
use roadchaos_files::{drive_table, escape_map_table, json_text, ride_summary, road_table};
use roadchaos_model::{ISO_BAND, IsoRoadSpec, ModelError, RoadClass, RoadMethod, presets};

use crate::errors::TooMuchMemory;
use crate::options::Options;
use crate::run::{Failure, bad, interruptible};
use crate::tables::table;

/// The most drives one `escape_map` call runs (as one tile of `roadchaos escape-map`).
const MAX_DRIVES: u64 = 100_000_000;

/// A road's shape and the car's settings, read from the options shared by both functions:
/// `waviness`, `band`, `method`, `length`, `seed`; `body_frequency`, `length_unit`,
/// `sampling_rate`, `rtol`, `atol`.
struct Setup {
    road: IsoRoadSpec,
    drive: Drive,
}

impl Setup {
    fn read(o: &mut Options<'_>) -> PyResult<Self> {
        let methods = ["random-phase", "filtered-white-noise"];
        let road = IsoRoadSpec {
            reference_psd: 1.0,
            waviness: o.or("waviness", "a number", 2.0)?,
            band: o.or("band", "a pair (n_min, n_max) in cycles/m", ISO_BAND)?,
            method: match o.choice("method", &methods, 0)? {
                0 => RoadMethod::RandomPhase,
                _ => RoadMethod::FilteredWhiteNoise,
            },
            length: o.or("length", "a number (m)", 2000.0)?,
            seed: o.or("seed", "an integer >= 0", 1)?,
        };
        let paper = PhysicalScales::PAPER_CAR;
        let body_frequency: f64 =
            o.or("body_frequency", "a number (Hz)", paper.body_frequency())?;
        let drive = Drive {
            params: presets::PAPER,
            scales: PhysicalScales {
                time_scale: std::f64::consts::TAU * body_frequency,
                length_unit: o.or("length_unit", "a number (m)", paper.length_unit)?,
            },
            speed: 20.0,
            sampling_rate: o.or("sampling_rate", "a number (Hz)", 512.0)?,
            rtol: o.or("rtol", "a number", 1e-8)?,
            atol: o.or("atol", "a number", 1e-10)?,
        };
        Ok(Self { road, drive })
    }

    /// The road at level `reference_psd`, checked.
    fn road_at(&self, reference_psd: f64) -> PyResult<IsoRoadSpec> {
        let road = IsoRoadSpec {
            reference_psd,
            ..self.road
        };
        road.check().map_err(|e| road_refusal(&road, e))?;
        Ok(road)
    }

    /// The drive at `speed`, checked against `road`.
    fn drive_at(&self, speed: f64, road: &IsoRoadSpec) -> PyResult<Drive> {
        let d = Drive {
            speed,
            ..self.drive
        };
        d.check(road).map_err(|e| PyErr::from(refusal(e)))?;
        Ok(d)
    }
}

/// A road's refusal, named by the option that set the value (as `roadchaos ride` names the
/// flag).
fn road_refusal(road: &IsoRoadSpec, e: ModelError) -> PyErr {
    let name = match &e {
        ModelError::NonPositive { name, .. }
        | ModelError::NonFinite { name, .. }
        | ModelError::OutOfRange { name, .. } => match *name {
            "reference_psd" | "waviness" | "length" => name,
            _ => "band",
        },
        ModelError::RoadSpectrum { .. } => "waviness",
        ModelError::RoadBand { .. } => "band",
        _ => "length",
    };
    match name {
        "reference_psd" => bad(name, road.reference_psd, e),
        "waviness" => bad(name, road.waviness, e),
        "band" => bad(name, road.band, e),
        _ => bad(name, road.length, e),
    }
}

/// A drive's failure as the caller sees it: a bad setting, a failed integration, Ctrl-C.
fn refusal(e: DriveError) -> Failure {
    match e {
        DriveError::Cancelled => Failure::Cancelled,
        DriveError::Integration(_) | DriveError::Ride(_) => Failure::Computation(format!(
            "the drive's integration (DOP853 at rtol, atol): {e}"
        )),
        e => Failure::Value(e.to_string()),
    }
}

/// The level of the road: `road_class=` (ISO 8608's A to H) or `reference_psd=` (m³).
fn level(class: Option<String>, psd: Option<f64>) -> PyResult<f64> {
    match (class, psd) {
        (Some(c), None) => c
            .parse::<RoadClass>()
            .map(|c| c.reference_psd())
            .map_err(|e| bad("road_class", c, e)),
        (None, Some(g)) => Ok(g),
        (Some(_), Some(g)) => Err(bad(
            "reference_psd",
            g,
            "give road_class= or reference_psd=, not both",
        )),
        (None, None) => Err(bad(
            "road_class",
            "None",
            "give road_class= or reference_psd=",
        )),
    }
}

/// One drive of the paper's car at `speed` (m/s) over a random road: `road` and `response`
/// (the command line's tables) and `summary` (its ride numbers, SI units).
#[pyfunction]
#[pyo3(signature = (**options))]
pub(crate) fn ride<'py>(
    py: Python<'py>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut o = Options::new("ride", options);
    let g = level(
        o.get("road_class", "a class, 'A' to 'H'")?,
        o.get("reference_psd", "a number (m^3)")?,
    )?;
    let speed: f64 = o.or("speed", "a number (m/s)", 20.0)?;
    let setup = Setup::read(&mut o)?;
    let max_bytes: u64 = o.or("max_bytes", "an integer >= 0", 1 << 31)?;
    o.finish()?;
    let road = setup.road_at(g)?;
    let d = setup.drive_at(speed, &road)?;
    let samples = (road.length / speed * d.sampling_rate).floor();
    let points = (roadchaos_model::POINTS_PER_WAVELENGTH * road.band.1 * road.length).ceil();
    // the series and their tables' text, as the command line counts them
    let bytes = samples * (9.0 * 8.0 + 160.0) + points * (3.0 * 8.0 + 40.0);
    if bytes > max_bytes as f64 {
        return Err(TooMuchMemory::new_err(format!(
            "length={} at speed={speed}: {samples:.3e} samples and {points:.3e} road points need about {bytes:.3e} bytes, more than max_bytes={max_bytes}",
            road.length
        )));
    }
    let drawn = road.generate().map_err(|e| road_refusal(&road, e))?;
    let response = interruptible(py, None, |progress| {
        drive(&drawn, &d, progress).map_err(refusal)
    })?;
    let summary = response
        .summary()
        .map_err(|e| PyErr::from(Failure::Computation(e.to_string())))?;
    let out = PyDict::new(py);
    out.set_item("road", table(py, &road_table(&drawn))?)?;
    out.set_item("response", table(py, &drive_table(&response))?)?;
    let json = py.import("json")?;
    out.set_item(
        "summary",
        json.call_method1("loads", (json_text(&ride_summary(&summary)),))?,
    )?;
    Ok(out)
}

/// The escape probability of `seeds` drives (seeds `seed`, `seed + 1`, …) in every cell of
/// road levels × `speeds`: the table of `roadchaos escape-map` as columns.
#[pyfunction]
#[pyo3(signature = (speeds, **options))]
pub(crate) fn escape_map<'py>(
    py: Python<'py>,
    speeds: Vec<f64>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut o = Options::new("escape_map", options);
    let classes: Option<Vec<String>> = o.get("classes", "a list of classes, 'A' to 'H'")?;
    let psd: Option<Vec<f64>> = o.get("reference_psd", "a list of numbers (m^3)")?;
    let seeds: usize = o.or("seeds", "an integer >= 1", 200)?;
    let setup = Setup::read(&mut o)?;
    let threads = o.count("threads")?;
    o.finish()?;
    let levels = match (classes, psd) {
        (Some(c), None) => {
            let mut k = c
                .iter()
                .map(|c| c.parse::<RoadClass>().map_err(|e| bad("classes", c, e)))
                .collect::<PyResult<Vec<_>>>()?;
            k.sort_by_key(|c| *c as usize);
            if k.windows(2).any(|w| w[0] == w[1]) {
                return Err(bad("classes", c.clone(), "a class twice"));
            }
            k.iter().map(|c| c.reference_psd()).collect()
        }
        (None, Some(g)) => {
            if g.windows(2).any(|w| w[0] >= w[1]) {
                return Err(bad("reference_psd", g, "the values must increase"));
            }
            g
        }
        (Some(_), Some(_)) => {
            return Err(bad(
                "reference_psd",
                "[...]",
                "give classes= or reference_psd=, not both",
            ));
        }
        (None, None) => return Err(bad("classes", "None", "give classes= or reference_psd=")),
    };
    if levels.is_empty() || speeds.is_empty() {
        return Err(bad(
            "speeds",
            speeds.clone(),
            "the map needs at least one level and one speed",
        ));
    }
    if speeds.iter().any(|v| !(v.is_finite() && *v > 0.0))
        || speeds.windows(2).any(|w| w[0] >= w[1])
    {
        return Err(bad(
            "speeds",
            speeds.clone(),
            "speeds must be > 0 and increase",
        ));
    }
    if seeds == 0 {
        return Err(bad("seeds", 0, "a cell needs at least one drive"));
    }
    let mut cells = Vec::with_capacity(levels.len() * speeds.len());
    for &g in &levels {
        let road = setup.road_at(g)?;
        for &v in &speeds {
            setup.drive_at(v, &road)?;
            cells.push((road, v));
        }
    }
    let drives = (cells.len() as u64).saturating_mul(seeds as u64);
    if drives > MAX_DRIVES {
        return Err(bad(
            "seeds",
            seeds,
            format!("{drives} drives, more than {MAX_DRIVES}; split the map"),
        ));
    }
    let d = setup.drive_at(speeds[0], &cells[0].0)?;
    let map = interruptible(py, threads, |progress| {
        map_escapes(&cells, seeds, &d, progress).map_err(refusal)
    })?;
    table(py, &escape_map_table(&map))
}
