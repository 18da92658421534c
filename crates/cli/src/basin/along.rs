//! `roadchaos basin --attractors FILE --along-a RANGE` (or `--along-omega`): every basin's share
//! along a path of forcings, the attractors tracked from one forcing to the next, births and
//! deaths. Parsing, a call to `roadchaos_escape::fractions_along` and file writes only.

use roadchaos_escape::{Axis, FractionsAlong, Oscillator, fractions_along};
use roadchaos_files::{Outputs, fractions_along_table, json_text, track_name, tracks_table};
use roadchaos_parallel::Progress;
use serde_json::{Value, json};

use super::BasinArgs;
use super::attractors::{mapping_json, options};
use crate::error::CliError;
use crate::limits::{check_memory, with_progress_bar};
use crate::models::with_model;

/// Runs the `--along-a` / `--along-omega` mode of `roadchaos basin --attractors`.
pub fn run(args: &BasinArgs) -> Result<(), CliError> {
    let (ya, va, points) = super::grid(args)?;
    let (mapping, _) = options(args, ya.count.min(va.count))?;
    super::refuse_given(
        &[
            ("--check-step", args.check_step),
            ("--check-runs", args.check_runs.is_some()),
            ("--shocks", args.shocks),
            ("--entropy-box", args.entropy_box.is_some()),
            ("--wada-radius", args.wada_radius.is_some()),
            ("--plot", args.plot.is_some()),
        ],
        "not an option of --along-a or --along-omega (it measures one forcing's grid: run basin --attractors there)",
    )?;
    let (flag, text) = match (&args.along_a, &args.along_omega) {
        (Some(t), None) => ("--along-a", t),
        (None, Some(t)) => ("--along-omega", t),
        _ => unreachable!("clap: exactly one of --along-a and --along-omega"),
    };
    let path: Axis = text
        .parse()
        .map_err(|e| CliError::usage(format!("{flag} {text}: {e}")))?;
    let forcings: Vec<(f64, f64)> = path
        .values()
        .into_iter()
        .map(|v| match flag {
            "--along-a" => (args.omega, v),
            _ => (v, args.a),
        })
        .collect();
    if let Some(&(w, _)) = forcings.iter().find(|(w, _)| w.is_nan() || *w <= 0.0) {
        return Err(CliError::usage(format!(
            "{flag} {text}: omega = {w} must be > 0"
        )));
    }
    let distance = args.match_distance.unwrap_or(f64::INFINITY);
    if distance.is_nan() || distance < 0.0 {
        return Err(CliError::usage(format!(
            "--match-distance {distance}: must be >= 0 (state units; infinite by default)"
        )));
    }
    let model = args.model.build()?;
    // one grid's labels and end states at a time, and each forcing's attractors
    check_memory(
        &format!("{} grids of {points} cells", forcings.len()),
        (points as u64).saturating_mul(200 + 32 * u64::from(mapping.record)),
        args.max_memory,
    )?;
    let mut outputs = Outputs::new();
    let csv_id = outputs.plan("--out", &args.out)?;
    let json_id = outputs.plan_sidecar("--out", &args.out)?;
    let table = args.attractor_table()?;
    let table_id = outputs.plan("--attractors", table)?;
    eprintln!(
        "basin --attractors {flag}: {} forcings of {} x {} = {points} cells",
        forcings.len(),
        ya.count,
        va.count
    );
    let (y0, v0) = (ya.values(), va.values());
    let progress = Progress::new();
    let (fractions, points_table, tracks) = with_model!(model, osc => {
        let f = with_progress_bar("basins along", &progress, || {
            fractions_along(osc, &forcings, &y0, &v0, &mapping, distance, &progress)
        })??;
        (fractions_along_table(&f), tracks_table(&f, &osc.component_names()), tracks_json(&f))
    });
    let sidecar = json!({
        "generated_by": "roadchaos basin --attractors --along",
        "program": crate::provenance::program(),
        "along": flag.trim_start_matches("--along-"), "path": text,
        "omega": args.omega, "a": args.a, "model": args.model.describe(),
        "grid": [ya.count, va.count],
        "mapping": mapping_json(&mapping),
        "matching": {
            "method": "an attractor continues the track of the previous forcing whose strobe set is nearest (the larger one-sided distance, max norm); pairs from the nearest up, each once; a leftover attractor is born, a leftover track dies; a track keeps its name through a change of kind",
            "match_distance": if distance.is_finite() { json!(distance) } else { json!("any") },
        },
        "tracks": tracks,
        "attractors_table": table.display().to_string(),
        "columns": {
            "attractor": "T0, T1, ... (tracks, in the order they are born) or escaped",
            "kind": "periodic or aperiodic; empty for escaped",
            "period [forcing periods]": "empty unless periodic",
            "standard_error [share of cells]": "sqrt(f (1 - f) / cells), the cells as a random sample",
            "reached_from_rest": "whether the model's rest state goes there (mapped as one more cell, not counted in the fractions)",
        },
    });
    outputs.write(csv_id, fractions.text().as_bytes())?;
    outputs.write(table_id, points_table.text().as_bytes())?;
    if let Some(id) = json_id {
        outputs.write(id, json_text(&sidecar).as_bytes())?;
    }
    crate::stdout::print(json_text(&sidecar["tracks"]).as_bytes())?;
    outputs.commit()?;
    Ok(())
}

/// Each track's birth and death, as forcings.
fn tracks_json<const N: usize>(f: &FractionsAlong<N>) -> Value {
    let at = |i: usize| json!({ "omega": f.forcings[i].0, "a": f.forcings[i].1 });
    let tracks: serde_json::Map<String, Value> = f
        .tracks
        .iter()
        .enumerate()
        .map(|(k, t)| {
            let present = t.states.iter().filter(|s| s.is_some()).count();
            (
                track_name(k),
                json!({
                    "born_at": if t.born == 0 { json!("the path's start") } else { at(t.born) },
                    "died_at": t.died.map_or(json!("past the path's end"), at),
                    "forcings_present": present,
                    "largest_fraction": t.states.iter().flatten().map(|s| s.fraction).fold(0.0, f64::max),
                }),
            )
        })
        .collect();
    Value::Object(tracks)
}
