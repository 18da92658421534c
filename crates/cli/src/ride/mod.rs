//! `roadchaos ride`: the paper's car driven once over a random ISO 8608 road. Parsing, checks,
//! a call to `roadchaos_model::drive` and file writes only.

mod args;

use args::MAX_ROWS;
pub use args::RideArgs;

use roadchaos_drive::drive;
use roadchaos_files::{
    DRIVE_COLUMNS, Outputs, ROAD_COLUMNS, drive_table, json_text, ride_summary, road_table,
    sha256_hex,
};
use roadchaos_model::RoadClass;
use serde_json::{Value, json};

use crate::error::CliError;
use crate::limits::{check_memory, with_progress_bar};
use crate::roads::{check_car, describe_car, describe_road, drive_error, drive_of, road_spec};
use roadchaos_parallel::Progress;

/// Runs `roadchaos ride`: checks every option and the output paths, draws the road, drives
/// over it, writes both tables and their sidecars and prints the ride numbers as JSON.
pub fn run(args: &RideArgs) -> Result<(), CliError> {
    check_car(&args.car)?;
    let (psd, flag) = match (&args.class, args.reference_psd) {
        (Some(c), _) => (
            c.parse::<RoadClass>()
                .map_err(|e| CliError::usage(format!("--class: {e}")))?
                .reference_psd(),
            "--class",
        ),
        (None, Some(g)) => (g, "--reference-psd"),
        (None, None) => {
            return Err(CliError::usage("give --class or --reference-psd"));
        }
    };
    let spec = road_spec(&args.road, psd, flag)?;
    let d = drive_of(&args.car, args.speed);
    d.check(&spec).map_err(|e| drive_error(e, "--speed"))?;
    let samples = (spec.length / args.speed * args.car.sampling_rate).floor();
    let points = (roadchaos_model::POINTS_PER_WAVELENGTH * spec.band.1 * spec.length).ceil();
    for (what, rows) in [("samples", samples), ("road points", points)] {
        if rows > MAX_ROWS {
            return Err(CliError::usage(format!(
                "--length {} at --speed {}: {rows:.3e} {what}, more than {MAX_ROWS:.0e}; shorten the road",
                spec.length, args.speed
            )));
        }
    }
    // the series, their CSV text, and the road's grid with its text
    check_memory(
        "the ride",
        (samples * (9.0 * 8.0 + 160.0) + points * (3.0 * 8.0 + 40.0)) as u64,
        args.max_memory,
    )?;
    let mut outputs = Outputs::new();
    let road_csv = outputs.plan_in_folder("--out", &args.out, "road.csv")?;
    let road_json = outputs.plan_in_folder("--out", &args.out, "road.json")?;
    let response_csv = outputs.plan_in_folder("--out", &args.out, "response.csv")?;
    let response_json = outputs.plan_in_folder("--out", &args.out, "response.json")?;
    let road = spec
        .generate()
        .map_err(|e| CliError::usage(format!("{flag}: {e}")))?;
    let progress = Progress::new();
    let response = with_progress_bar("ride", &progress, || drive(&road, &d, &progress))?
        .map_err(|e| drive_error(e, "--speed"))?;
    let summary = ride_summary(&response.summary().map_err(CliError::compute)?);
    let (road_table, response_table) = (road_table(&road), drive_table(&response));
    let road_side = json!({
        "generated_by": "roadchaos ride",
        "program": crate::provenance::program(),
        "road": describe_road(&spec),
        "step [m]": road.step(),
        "rows": road_table.rows(),
        "csv_sha256": sha256_hex(road_table.text().as_bytes()),
        "columns": {
            ROAD_COLUMNS[0]: "distance along the road from its start (the profile repeats after its length)",
            ROAD_COLUMNS[1]: "height of the profile at the grid point (exact there; quintic Hermite between points)",
        },
    });
    let columns: serde_json::Map<String, Value> = DRIVE_COLUMNS
        .iter()
        .zip([
            "time from the start, sampled at the sampling rate until the end of the road or the escape",
            "distance driven, speed x time",
            "height of the road under the wheel",
            "vertical velocity of the road under the wheel",
            "x1 - x2, positive in extension",
            "x2, the wheel's vertical displacement",
            "the body's vertical acceleration d2x1/dt2",
            "the body acceleration weighted by ISO 2631-1 W_k (frequency domain, exact at every bin)",
            "(alpha2 (x0 - x2) + c2 (dx0/dt - dx2/dt)) / ((m1 + m2) g): -1 is an unloaded wheel",
        ])
        .map(|(c, d)| (c.to_string(), json!(d)))
        .collect();
    let response_side = json!({
        "generated_by": "roadchaos ride",
        "program": crate::provenance::program(),
        "road": describe_road(&spec),
        "speed [m/s]": args.speed,
        "road_velocity_rms [m/s]": spec.velocity_rms(args.speed),
        "car": describe_car(&args.car),
        "ride": summary,
        "rows": response_table.rows(),
        "csv_sha256": sha256_hex(response_table.text().as_bytes()),
        "columns": columns,
    });
    outputs.write(road_csv, road_table.text().as_bytes())?;
    outputs.write(road_json, json_text(&road_side).as_bytes())?;
    outputs.write(response_csv, response_table.text().as_bytes())?;
    outputs.write(response_json, json_text(&response_side).as_bytes())?;
    crate::stdout::print(json_text(&summary).as_bytes())?;
    outputs.commit()?;
    Ok(())
}
