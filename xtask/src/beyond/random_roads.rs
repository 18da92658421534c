//! `cargo xtask reproduce --extended`, item `random_roads`: the paper's car on ISO 8608 random
//! roads in the physical scales of `PhysicalScales::PAPER_CAR` — one drive, its ride numbers
//! per class and speed, the escape probability over (G_d(n₀), speed), and the harmonic road's
//! escape threshold at the same RMS road velocity.

use std::path::PathBuf;
use std::time::Instant;

use roadchaos_drive::{Drive, EscapeMapCell, PhysicalScales, drive, escape_map};
use roadchaos_escape::{Axis, RunLength, Settling, escape_threshold, sweep};
use roadchaos_files::plot::{escape_probability_raster, road_class_marks, svg_marked};
use roadchaos_files::{drive_table, escape_map_table, road_table};
use roadchaos_model::{IsoRoadSpec, QuarterCarOscillator, RoadClass, Variant, presets};
use serde_json::json;

use crate::context::Context;
use crate::error::Result;
use crate::output::{Cell, Csv, write_atomic};
use crate::plot::{Axes, Series, plot, thin};
use roadchaos_parallel::Progress;

/// The scales every drive of the item uses, for the sidecars.
fn scales_json() -> serde_json::Value {
    let s = PhysicalScales::PAPER_CAR;
    json!({
        "body_frequency [Hz]": s.body_frequency(), "length_unit [m]": s.length_unit,
        "saddle [m]": s.saddle_travel(presets::PAPER.a3).ok(),
        "why": "a passenger car's body frequency (1 Hz) and a length unit that puts the saddle of the paper's well at 10 cm of suspension travel; neither number is in the paper (PhysicalScales::PAPER_CAR)",
        "model": "the paper's parameters, Eq. 8 as derived from Eqs 1-2 (the form that is a physical car), started resting on the road",
        "cli": "roadchaos ride / roadchaos escape-map with their default --body-frequency and --length-unit",
    })
}

/// One drive over a class C road at 20 m/s, its road and response, and the suspension travel
/// along the road against the saddle.
fn one_drive(ctx: &Context, length: f64) -> Result<Vec<PathBuf>> {
    let t = Instant::now();
    let spec = IsoRoadSpec::class(RoadClass::C, length, 1);
    let road = spec.generate()?;
    let d = Drive::paper_car(20.0);
    let r = drive(&road, &d, &Progress::new())?;
    let s = r.summary()?;
    let mut files = ctx.write_table("random_roads", "road_class_c", &road_table(&road), t, json!({
        "road": { "class": "C", "reference_psd [m^3]": spec.reference_psd, "waviness": spec.waviness, "band [cycles/m]": [spec.band.0, spec.band.1], "length [m]": length, "method": "random phase", "seed": spec.seed },
        "cli": format!("roadchaos ride --class C --speed 20 --length {length} --seed 1 --out DIR writes the same road.csv"),
    }))?;
    files.extend(ctx.write_table("random_roads", "drive_class_c", &drive_table(&r), t, json!({
        "speed [m/s]": d.speed, "scales": scales_json(), "sampling_rate [Hz]": d.sampling_rate,
        "solver": { "method": "DOP853", "rtol": d.rtol, "atol": d.atol },
        "ride": {
            "weighted_rms_acceleration [m/s^2]": s.comfort.rms, "vibration_dose_value [m/s^1.75]": s.comfort.vdv,
            "crest_factor [1]": s.comfort.crest_factor, "suspension_travel_rms [m]": s.travel_rms,
            "suspension_travel_peak [m]": s.travel_peak, "relative_tyre_load_rms [1]": s.tyre_load_rms,
            "escape_time [s]": s.escape.map(|e| e.time),
        },
    }))?);
    let ys = 100.0 * PhysicalScales::PAPER_CAR.saddle_travel(presets::PAPER.a3)?;
    let span = (0.0, *r.distance.last().unwrap_or(&0.0));
    let travel: Vec<(f64, f64)> = r
        .distance
        .iter()
        .zip(&r.suspension_travel)
        .map(|(&x, &y)| (x, 100.0 * y))
        .collect();
    let path = ctx.out.join("random_roads").join("drive_class_c.svg");
    plot(
        &path,
        &Axes {
            title: "The paper's car over a class C road at 20 m/s",
            x: "distance [m]",
            y: "suspension travel [cm]",
            log_x: false,
            log_y: false,
        },
        &[
            Series {
                label: "suspension travel",
                points: thin(travel, 4000),
                dots: false,
            },
            Series {
                label: "saddle of the well (+10 cm)",
                points: vec![(span.0, ys), (span.1, ys)],
                dots: false,
            },
            Series {
                label: "saddle of the well (−10 cm)",
                points: vec![(span.0, -ys), (span.1, -ys)],
                dots: false,
            },
        ],
    )?;
    files.push(path);
    Ok(files)
}

/// The ride numbers of one drive per class and speed (seed 1): ISO 2631-1 comfort, travel,
/// tyre load, and the escape (the numbers of an escaped drive cover it up to the escape).
fn comfort(
    ctx: &Context,
    length: f64,
    classes: &[RoadClass],
    speeds: &[f64],
) -> Result<Vec<PathBuf>> {
    let t = Instant::now();
    let mut csv = Csv::new(&[
        "road class",
        "speed [m/s]",
        "weighted rms acceleration [m/s^2]",
        "vibration dose value [m/s^1.75]",
        "crest factor [1]",
        "suspension travel rms [m]",
        "suspension travel peak [m]",
        "relative tyre load rms [1]",
        "unloaded fraction [1]",
        "duration [s]",
        "escape time [s]",
    ]);
    for &class in classes {
        let road = IsoRoadSpec::class(class, length, 1).generate()?;
        let label = class.label().to_string();
        for &v in speeds {
            let s = drive(&road, &Drive::paper_car(v), &Progress::new())?.summary()?;
            csv.cells(&[
                Cell::Label(&label),
                Cell::Float(v),
                Cell::Float(s.comfort.rms),
                Cell::Float(s.comfort.vdv),
                Cell::Float(s.comfort.crest_factor),
                Cell::Float(s.travel_rms),
                Cell::Float(s.travel_peak),
                Cell::Float(s.tyre_load_rms),
                Cell::Float(s.unloaded_fraction),
                Cell::Float(s.comfort.duration),
                s.escape.map(|e| e.time).into(),
            ]);
        }
    }
    ctx.write_table("random_roads", "comfort", &csv, t, json!({
        "road": { "length [m]": length, "seed": 1, "method": "random phase", "waviness": 2.0, "band [cycles/m]": [0.011, 2.83] },
        "scales": scales_json(),
        "weighting": "ISO 2631-1 W_k (vertical, seated), applied in the frequency domain",
        "note": "an escaped drive's numbers cover it up to its escape (its duration column)",
        "cli": "roadchaos ride --class K --speed V gives one row",
    }))
}

/// The escape probability over (G_d(n₀), speed), and the harmonic road's threshold from rest
/// in the same RMS road velocity.
fn escape(
    ctx: &Context,
    length: f64,
    levels: &[f64],
    speeds: &[f64],
    seeds: usize,
    harmonic: (usize, usize),
) -> Result<Vec<PathBuf>> {
    let t = Instant::now();
    let cells: Vec<(IsoRoadSpec, f64)> = levels
        .iter()
        .flat_map(|&g| {
            speeds.iter().map(move |&v| {
                (
                    IsoRoadSpec {
                        reference_psd: g,
                        ..IsoRoadSpec::class(RoadClass::A, length, 1)
                    },
                    v,
                )
            })
        })
        .collect();
    let map = escape_map(
        &cells,
        seeds,
        &Drive::paper_car(speeds[0]),
        &Progress::new(),
    )?;
    let table = escape_map_table(&map);
    // the harmonic road a cos ωτ from rest, for as long as a 2 km drive at 20 m/s (100 s)
    let scales = PhysicalScales::PAPER_CAR;
    let horizon = 100.0;
    let omegas = Axis::linear(0.3, 4.0, harmonic.0)?.values();
    let amps = Axis::logarithmic(1e-3, 0.5, harmonic.1)?.values();
    let car = QuarterCarOscillator::new(presets::PAPER, Variant::Derived)?;
    let points = sweep(
        &car,
        &omegas,
        &amps,
        horizon * scales.time_scale,
        RunLength::Settling(Settling::default()),
        &Progress::new(),
    )?;
    let mut threshold = Csv::new(&[
        "omega [rad/time]",
        "forcing frequency [Hz]",
        "a_escaping [forcing amplitude]",
        "road velocity rms [m/s]",
    ]);
    let mut lowest: Option<(f64, f64, f64)> = None;
    for (w, a) in escape_threshold(&points, amps.len()) {
        let v = a.map(|a| scales.harmonic_road_velocity_rms(a, w));
        if let (Some(a), Some(v)) = (a, v)
            && lowest.is_none_or(|l| v < l.2)
        {
            lowest = Some((w, a, v));
        }
        threshold.cells(&[
            Cell::Float(w),
            Cell::Float(w * scales.body_frequency()),
            a.into(),
            v.into(),
        ]);
    }
    let mut files = ctx.write_table("random_roads", "escape_map", &table, t, json!({
        "road": { "length [m]": length, "first_seed": 1, "method": "random phase", "waviness": 2.0, "band [cycles/m]": [0.011, 2.83] },
        "reference_psd [m^3]": levels, "speed [m/s]": speeds, "drives": seeds, "scales": scales_json(),
        "seeds": "every cell drives the roads of seeds 1 ... drives (the same phases, scaled to each PSD)",
        "cli": "roadchaos escape-map --reference-psd FROM:TO:COUNT --speed FROM:TO:COUNT --seeds N --length L computes the same table",
    }))?;
    files.extend(ctx.write_table("random_roads", "harmonic_threshold", &threshold, t, json!({
        "road": "the paper's harmonic road x0 = a cos(omega tau), started from rest (the paper's convention)",
        "variant": "Eq. 8 as derived", "horizon [s]": horizon, "horizon [tau]": horizon * scales.time_scale,
        "grid": format!("{} omega in [0.3, 4] x {} a log-spaced in [1e-3, 0.5]", harmonic.0, harmonic.1),
        "road_velocity_rms": "l Omega a omega / sqrt 2 of the first escaping a (PhysicalScales::harmonic_road_velocity_rms)",
        "lowest": lowest.map(|(w, a, v)| json!({ "omega": w, "a": a, "road velocity rms [m/s]": v })),
        "scales": scales_json(),
    }))?);
    files.extend(escape_plots(ctx, &map, speeds, lowest)?);
    Ok(files)
}

/// The escape map as a raster over (speed, PSD), and the probability against the RMS road
/// velocity, one line per speed, beside the harmonic road's threshold (`lowest`: ω, a and its
/// RMS road velocity).
fn escape_plots(
    ctx: &Context,
    map: &[EscapeMapCell],
    speeds: &[f64],
    lowest: Option<(f64, f64, f64)>,
) -> Result<Vec<PathBuf>> {
    let mut files = Vec::new();
    let rows: Vec<(f64, f64, u64, u64)> = map
        .iter()
        .map(|c| {
            let p = c.escape.probability();
            (c.road.reference_psd, c.speed, p.count as u64, p.of as u64)
        })
        .collect();
    let raster = escape_probability_raster(&rows)?;
    let classes = road_class_marks();
    let marks: Vec<(f64, &str)> = classes.iter().map(|(y, l)| (*y, l.as_str())).collect();
    let svg = svg_marked(
        &Axes {
            title: "Escape probability of the paper's car on ISO 8608 roads",
            x: "speed [m/s]",
            y: "road PSD G_d(n₀) [m³]",
            log_x: false,
            log_y: true,
        },
        Some(&raster),
        &[],
        &marks,
    )?;
    let path = ctx.out.join("random_roads").join("escape_map.svg");
    write_atomic(&path, svg.as_bytes())?;
    files.push(path);
    // probability against the RMS road velocity, one line per speed, and the harmonic threshold
    let labels: Vec<String> = speeds.iter().map(|v| format!("{v} m/s")).collect();
    let mut series: Vec<Series> = speeds
        .iter()
        .zip(&labels)
        .map(|(&v, label)| Series {
            label,
            points: map
                .iter()
                .filter(|c| c.speed.to_bits() == v.to_bits())
                .map(|c| (c.road_velocity_rms, c.escape.probability().estimate))
                .collect(),
            dots: true,
        })
        .collect();
    if let Some((_, _, v)) = lowest {
        series.push(Series {
            label: "harmonic road's escape threshold",
            points: vec![(v, 0.0), (v, 1.0)],
            dots: false,
        });
    }
    let path = ctx
        .out
        .join("random_roads")
        .join("escape_vs_road_velocity.svg");
    plot(
        &path,
        &Axes {
            title: "Escape probability against the road's RMS velocity",
            x: "RMS road velocity under the wheel [m/s]",
            y: "escape probability",
            log_x: true,
            log_y: false,
        },
        &series,
    )?;
    files.push(path);
    Ok(files)
}

/// The item: one drive, the ride numbers per class and speed, the escape map with the harmonic
/// threshold.
pub fn random_roads(ctx: &Context) -> Result<Vec<PathBuf>> {
    let levels = |from: f64, to: f64, n: usize| -> Result<Vec<f64>> {
        Ok(Axis::logarithmic(from, to, n)?.values())
    };
    let mut files = Vec::new();
    if ctx.quick {
        files.extend(one_drive(ctx, 300.0)?);
        files.extend(comfort(ctx, 300.0, &[RoadClass::A, RoadClass::C], &[20.0])?);
        files.extend(escape(
            ctx,
            300.0,
            &levels(64e-6, 1024e-6, 3)?,
            &[10.0, 30.0],
            8,
            (6, 12),
        )?);
    } else {
        files.extend(one_drive(ctx, 2000.0)?);
        let classes = [
            RoadClass::A,
            RoadClass::B,
            RoadClass::C,
            RoadClass::D,
            RoadClass::E,
        ];
        files.extend(comfort(ctx, 2000.0, &classes, &[10.0, 20.0, 30.0])?);
        let speeds = Axis::linear(5.0, 40.0, 8)?.values();
        // three levels per class, A to E, none on a boundary between classes (those lie at
        // twice a class's value)
        files.extend(escape(
            ctx,
            2000.0,
            &levels(16e-6, 4096e-6, 13)?,
            &speeds,
            64,
            (38, 40),
        )?);
    }
    Ok(files)
}
