//! `roadchaos rqa`: recurrence quantification analysis of a user's own data.

use std::io::Read as _;

use roadchaos_files::plot::{Axes, recurrence_svg};
use roadchaos_files::{Outputs, json_text, recurrence_png};
use roadchaos_rqa::{
    Engine, Progress, Settings, Threshold, cross_recurrence_matrix, cross_rqa_with_progress,
    joint_recurrence_matrix, joint_rqa_with_progress, memory_estimate, recurrence_matrix,
    recurrence_rates, resolve_epsilon, rqa_with_progress, windowed_rqa_with_progress,
};
use serde_json::{Value, json};

use crate::error::CliError;
use crate::limits::{check_memory, memory_limit_bytes, with_progress};
use crate::rqa_args::{EngineArg, Format, Mode, RqaArgs, check_trend_border, check_windows};
use crate::rqa_confidence;
use crate::rqa_network;
use crate::rqa_output::{
    Inputs, histograms_csv, rr_curve_csv, rr_curve_json, to_csv, to_json, windows_csv, windows_json,
};
use crate::rqa_surrogates;

/// The bytes of an input (`-`: standard input), and its name for messages.
fn read_input(path: &std::path::Path) -> Result<(Vec<u8>, String), CliError> {
    if path.as_os_str() == "-" {
        let mut b = Vec::new();
        std::io::stdin()
            .read_to_end(&mut b)
            .map_err(|e| CliError::input(format!("standard input: {e}")))?;
        return Ok((b, "standard input".into()));
    }
    let file = path.display().to_string();
    let b = std::fs::read(path).map_err(|e| CliError::input(format!("{file}: {e}")))?;
    Ok((b, file))
}

/// What a result records of an input: its path, size and SHA-256.
fn input_json(path: &std::path::Path, bytes: &[u8]) -> Value {
    json!({
        "path": path.display().to_string(),
        "bytes": bytes.len(),
        "sha256": roadchaos_files::sha256_hex(bytes),
    })
}

/// Runs `roadchaos rqa`: checks the arguments and the output paths, reads the input (and a
/// second one for cross and joint recurrence), refuses a run that would not fit in memory,
/// analyses (with a progress bar on a terminal), and writes every output at the end.
pub fn run(args: &RqaArgs) -> Result<(), CliError> {
    let mode = args.mode()?;
    let settings = args.settings()?;
    let test = args.surrogate.plan()?;
    let tile = args
        .tile
        .as_deref()
        .map(crate::sweep::tile_of)
        .transpose()?;
    let mut outputs = Outputs::new();
    for p in [Some(&args.input), args.cross.as_ref(), args.joint.as_ref()]
        .into_iter()
        .flatten()
    {
        if p.as_os_str() != "-" {
            outputs.input(p);
        }
    }
    let result = args
        .output
        .as_ref()
        .map(|p| outputs.plan("--output", p))
        .transpose()?;
    let hist = args
        .histograms
        .as_ref()
        .map(|p| outputs.plan("--histograms", p))
        .transpose()?;
    let plot = args
        .plot
        .as_ref()
        .map(|p| outputs.plan("--plot", p))
        .transpose()?;
    let surrogate_values = args
        .surrogate
        .surrogate_values
        .as_ref()
        .map(|p| outputs.plan("--surrogate-values", p))
        .transpose()?;
    let network_nodes = args
        .network
        .network_nodes
        .as_ref()
        .map(|p| outputs.plan("--network-nodes", p))
        .transpose()?;
    let (bytes, file) = read_input(&args.input)?;
    let (series, points, embedding) = args.series_and_points(&file, &bytes)?;
    let input = input_json(&args.input, &bytes);
    drop(bytes);
    let second = match &mode {
        Mode::Cross(p) | Mode::Joint(p) => {
            let (bytes, file) = read_input(p)?;
            let y = args.second_points(&file, &bytes, series.as_ref())?;
            Some((y, input_json(p, &bytes)))
        }
        _ => None,
    };
    let n = points.len();
    check_windows(args, &settings.conventions, n)?;
    let engine = match args.engine {
        EngineArg::MatrixFree => Engine::MatrixFree,
        EngineArg::Dense => Engine::Dense,
    };
    // the largest matrix one analysis holds: N x M for cross recurrence, one window's
    let (rows, columns) = match (&mode, &second) {
        (Mode::Windows { len, .. }, _) => ((*len).min(n), (*len).min(n)),
        (_, Some((y, _))) => (n, y.len()),
        _ => (n, n),
    };
    check_trend_border(args, &settings.conventions, rows.min(columns))?;
    let mut need = memory_estimate(rows.max(columns), engine);
    if test.is_some() {
        // the surrogates are analysed side by side, one per thread, each with its own series
        need = (need + 16 * (n as u64) * points.dims() as u64)
            * (rayon::current_num_threads() as u64 + 1);
    }
    if args.plot.is_some() {
        need += memory_estimate(rows.max(columns), Engine::Dense);
    }
    if args.network.network {
        need += rqa_network::scratch_bytes(n, args.network.network_paths);
    }
    check_memory(
        &format!(
            "N = {rows} x {columns} with the {engine:?} engine{}",
            if args.plot.is_some() {
                " and a plot"
            } else {
                ""
            }
        ),
        need,
        args.max_memory,
    )
    .map_err(|e| CliError::usage(format!("{e}; use --engine matrix-free and no --plot")))?;
    if rows.max(columns) >= LARGE_N {
        eprintln!(
            "rqa: N = {rows} x {columns} points, about {} MB",
            need.div_ceil(1 << 20)
        );
    }
    let inputs = |recurrence, second: Option<(Value, usize, Option<f64>)>| Inputs {
        recurrence,
        input: input.clone(),
        points: n,
        embedding: embedding.clone(),
        second,
    };
    if args.resolve_epsilon.is_some() || args.partial.is_some() {
        // a split analysis: its first step or one of its parts
        let y = second.as_ref().map(|(y, _)| y);
        let second_input = second
            .as_ref()
            .map(|(y, input)| (input.clone(), y.len(), None));
        let kind = if y.is_some() { "cross" } else { "auto" };
        let inputs = inputs(kind, second_input);
        let path = match (&args.resolve_epsilon, tile, &args.partial) {
            (Some(dir), ..) => crate::rqa_parts::write_epsilon(dir, &points, &settings, &inputs)?,
            (None, Some(tile), Some(dir)) => {
                crate::rqa_parts::write_part(dir, tile, &points, y, &settings, &inputs)?
            }
            _ => unreachable!("--partial requires --tile"),
        };
        println!("{}", path.display());
        return Ok(());
    }
    // the links may use what the analysis and the measures leave; the network (at the ε the
    // analysis resolved) and its rows per point
    let network_room = memory_limit_bytes(args.max_memory).saturating_sub(need);
    let network_of = |epsilon: f64| -> Result<_, CliError> {
        args.network
            .network
            .then(|| rqa_network::run(&args.network, &points, &settings, epsilon, network_room))
            .transpose()
    };
    // the analysis behind the histograms and the plot, where there is one (and for a joint
    // analysis the second series' ε)
    let mut joint_epsilon = None;
    let (body, analysis, network) = match &mode {
        Mode::Auto if test.is_some() => {
            let plan = test.as_ref().expect("matched on is_some");
            // the surrogates' networks are built side by side, one per thread, beside the
            // original's
            let threads = rayon::current_num_threads() as u64;
            let network_bytes = args.network.network.then(|| network_room / (threads + 1));
            let t = rqa_surrogates::run(
                plan,
                series.as_ref(),
                &points,
                &settings,
                engine,
                network_bytes,
            )?;
            let network = network_of(t.observed.epsilon)?;
            let body = match args.format {
                Format::Json => {
                    let mut v = to_json(&t.observed, &settings, inputs("auto", None));
                    if let Some(net) = &network {
                        v["network"] = net.to_json();
                    }
                    let channels = if series.is_some() { 1 } else { points.dims() };
                    v["surrogates"] = rqa_surrogates::to_json(plan, &t, channels);
                    json_text(&v)
                }
                Format::Csv => rqa_surrogates::to_csv(&t),
            };
            if let Some(id) = surrogate_values {
                outputs.write(id, rqa_surrogates::values_csv(plan, &t).as_bytes())?;
            }
            (body, Some(t.observed), network)
        }
        Mode::Auto => {
            let progress = Progress::new();
            let a = with_progress(
                "RQA",
                || progress.get(),
                || rqa_with_progress(&points, &settings, engine, &progress),
            )?;
            let network = network_of(a.epsilon)?;
            let body = match (args.format, &network) {
                (Format::Json, None) => json_text(&to_json(&a, &settings, inputs("auto", None))),
                (Format::Json, Some(net)) => {
                    let mut v = to_json(&a, &settings, inputs("auto", None));
                    v["network"] = net.to_json();
                    json_text(&v)
                }
                (Format::Csv, None) => to_csv(&a),
                (Format::Csv, Some(net)) => net.append_to_csv(&to_csv(&a)),
            };
            (body, Some(a), network)
        }
        Mode::Cross(_) | Mode::Joint(_) => {
            let (y, second_input) = second.as_ref().expect("a second table was read");
            let progress = Progress::new();
            let (a, kind, second_epsilon) = if matches!(mode, Mode::Cross(_)) {
                let a = with_progress(
                    "cross RQA",
                    || progress.get(),
                    || cross_rqa_with_progress(&points, y, &settings, engine, &progress),
                )?;
                (a, "cross", None)
            } else {
                let ey = resolve_epsilon(y, &settings)?;
                let a = with_progress(
                    "joint RQA",
                    || progress.get(),
                    || joint_rqa_with_progress(&points, &settings, y, &settings, engine, &progress),
                )?;
                (a, "joint", Some(ey))
            };
            let body = match args.format {
                Format::Json => json_text(&to_json(
                    &a,
                    &settings,
                    inputs(kind, Some((second_input.clone(), y.len(), second_epsilon))),
                )),
                Format::Csv => to_csv(&a),
            };
            joint_epsilon = second_epsilon;
            (body, Some(a), None)
        }
        Mode::Windows { len, step } => {
            let progress = Progress::new();
            let w = with_progress(
                "windows",
                || progress.get(),
                || windowed_rqa_with_progress(&points, &settings, *len, *step, engine, &progress),
            )?;
            let band = args
                .confidence
                .map(|draws| {
                    rqa_confidence::run(&w, &settings.conventions, draws, args.surrogate.seed)
                        .map(|b| (b, draws))
                })
                .transpose()?;
            let band = band.as_ref().map(|(b, d)| (b, *d));
            let body = match args.format {
                Format::Json => json_text(&windows_json(
                    &w,
                    *len,
                    *step,
                    &settings,
                    inputs("auto", None),
                    band,
                )),
                Format::Csv => windows_csv(&w, *len, band.map(|(b, _)| b)),
            };
            (body, None, None)
        }
        Mode::RrCurve(eps) => {
            let rr = recurrence_rates(&points, settings.norm, eps, &settings.conventions)?;
            let body = match args.format {
                Format::Json => {
                    json_text(&rr_curve_json(eps, &rr, &settings, inputs("auto", None)))
                }
                Format::Csv => rr_curve_csv(eps, &rr),
            };
            (body, None, None)
        }
    };
    match result {
        Some(id) => outputs.write(id, body.as_bytes())?,
        None => print!("{body}"),
    }
    if let (Some(id), Some(net)) = (network_nodes, &network) {
        outputs.write(id, net.nodes_csv().as_bytes())?;
    }
    if let (Some(id), Some(a)) = (hist, &analysis) {
        outputs.write(id, histograms_csv(a).as_bytes())?;
    }
    if let (Some(id), Some(a)) = (plot, &analysis) {
        // ε was resolved once, by the analysis (a --rr search is O(N²)): the plot uses that ε
        // (ε = 0, which only a --rr search gives, is searched again: no fixed ε can be 0)
        let resolved = if a.epsilon > 0.0 {
            Settings {
                threshold: Threshold::Fixed(a.epsilon),
                ..settings
            }
        } else {
            settings
        };
        let y = second.as_ref().map(|(y, _)| y);
        let (matrix, epsilon) = match (&mode, y) {
            (Mode::Cross(_), Some(y)) => cross_recurrence_matrix(&points, y, &resolved)?,
            (Mode::Joint(_), Some(y)) => {
                let sy = match joint_epsilon {
                    Some(ey) if ey > 0.0 => Settings {
                        threshold: Threshold::Fixed(ey),
                        ..settings
                    },
                    _ => settings,
                };
                joint_recurrence_matrix(&points, &resolved, y, &sy)?
            }
            _ => recurrence_matrix(&points, &resolved)?,
        };
        let svg = args
            .plot
            .as_ref()
            .is_some_and(|p| p.extension().is_some_and(|e| e.eq_ignore_ascii_case("svg")));
        if svg {
            // names that fit the square canvas: a long file name is cut
            let short = |path: &std::path::Path| -> String {
                let name = path.file_name().map_or_else(
                    || "standard input".into(),
                    |n| n.to_string_lossy().into_owned(),
                );
                if name.chars().count() > 20 {
                    name.chars().take(19).chain(std::iter::once('…')).collect()
                } else {
                    name
                }
            };
            let name = short(&args.input);
            let (title, x, y) = match (&mode, &joint_epsilon) {
                (Mode::Cross(p), _) => (
                    format!(
                        "cross: ε = {epsilon:.3e}, {} × {}",
                        matrix.rows(),
                        matrix.cols()
                    ),
                    format!("point j of {}", short(p)),
                    format!("point i of {name}"),
                ),
                (Mode::Joint(p), ey) => (
                    format!(
                        "joint: ε = {epsilon:.3e}, {:.3e}, N = {n}",
                        ey.unwrap_or(f64::NAN)
                    ),
                    "point j".to_owned(),
                    format!("point i of {name} and {}", short(p)),
                ),
                _ => (
                    format!("{name}: ε = {epsilon:.3e}, N = {n}"),
                    "point j".to_owned(),
                    "point i".to_owned(),
                ),
            };
            let axes = Axes {
                title: &title,
                x: &x,
                y: &y,
                log_x: false,
                log_y: false,
            };
            let text = recurrence_svg(&matrix, args.plot_size, &axes).map_err(CliError::compute)?;
            outputs.write(id, text.as_bytes())?;
        } else {
            let png = recurrence_png(&matrix, args.plot_size).map_err(CliError::compute)?;
            outputs.write(id, &png)?;
        }
    }
    outputs.commit()?;
    Ok(())
}

/// Points from which `rqa` prints its up-front estimate of work and memory.
const LARGE_N: usize = 50_000;
