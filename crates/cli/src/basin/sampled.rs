//! `roadchaos basin --attractors FILE --samples N`: the basins of every attractor from random
//! initial states in the rectangle of --y0 and --v0 — each state's label, the attractors'
//! strobe points, the basin fractions with their binomial standard errors. Parsing, a call to
//! `roadchaos_escape::sampled_basin` and file writes only.

use roadchaos_escape::{Oscillator, RandomStates, sampled_basin};
use roadchaos_files::{Outputs, attractor_table, json_text, sampled_label_table};
use roadchaos_parallel::Progress;
use serde_json::json;

use super::BasinArgs;
use super::attractors::{basin_memory, mapping_json, options};
use super::measures::sampled_measures;
use crate::error::CliError;
use crate::limits::{check_memory, with_progress_bar};
use crate::models::with_model;

/// Runs `roadchaos basin --attractors FILE --samples N [--seed S]`.
pub fn run(args: &BasinArgs) -> Result<(), CliError> {
    super::refuse_given(
        &[
            ("--plot", args.plot.is_some()),
            ("--check-step", args.check_step),
            ("--check-runs", args.check_runs.is_some()),
            ("--shocks", args.shocks),
            ("--entropy-box", args.entropy_box.is_some()),
            ("--wada-radius", args.wada_radius.is_some()),
        ],
        "not an option of --samples (random states make no grid for maps, boxes, boundaries or kicks)",
    )?;
    super::check_forcing(args)?;
    let [q, p] = args.sample_ranges()?;
    let (mapping, _) = options(args, 1)?;
    let random = RandomStates {
        q,
        p,
        samples: args.samples.expect("the --samples mode"),
        seed: args.seed.unwrap_or(1),
    };
    random
        .check()
        .map_err(|e| CliError::usage(format!("--samples: {e}")))?;
    let model = args.model.build()?;
    check_memory(
        &format!("the attractors' basins of {} random states", random.samples),
        basin_memory(random.samples, &mapping, false),
        args.max_memory,
    )?;
    let mut outputs = Outputs::new();
    let labels_id = outputs.plan("--out", &args.out)?;
    let sidecar_id = outputs.plan_sidecar("--out", &args.out)?;
    let table = args.attractor_table()?;
    let table_id = outputs.plan("--attractors", table)?;
    eprintln!("basin --attractors: {} random states", random.samples);
    let (qn, pn) = args.model.basin_names();
    let progress = Progress::new();
    let (labels, attractors, measures) = with_model!(model, osc => {
        let s = with_progress_bar("attractors", &progress, || {
            sampled_basin(osc, args.omega, args.a, &random, &mapping, &progress)
        })??;
        (
            sampled_label_table(&s, &qn, &pn),
            attractor_table(&s.attractors, &osc.component_names()),
            sampled_measures(&s)?,
        )
    });
    let sidecar = json!({
        "generated_by": "roadchaos basin --attractors --samples",
        "program": crate::provenance::program(),
        "omega": args.omega, "a": args.a, "model": args.model.describe(),
        "random_states": {
            "samples": random.samples, "seed": random.seed,
            "q_range": [q.0, q.1], "p_range": [p.0, p.1],
            "method": "uniform in the rectangle, ChaCha8 seeded by seed: state i takes draws 2i and 2i + 1 (53 bits each)",
        },
        "mapping": mapping_json(&mapping),
        "attractors_table": table.display().to_string(),
        "measures": measures,
        "columns": {
            "label": "A0, A1, ... (the attractors, largest basin first) or escaped",
            "label_code": "the attractor's index; the number of attractors for escaped",
            "escape_time [time]": "empty unless escaped",
            "settled_after [forcing periods]": "periods until the state repeated, escaped, or max_periods",
        },
    });
    outputs.write(labels_id, labels.text().as_bytes())?;
    outputs.write(table_id, attractors.text().as_bytes())?;
    if let Some(id) = sidecar_id {
        outputs.write(id, json_text(&sidecar).as_bytes())?;
    }
    crate::stdout::print(json_text(&measures).as_bytes())?;
    outputs.commit()?;
    Ok(())
}
