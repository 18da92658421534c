//! `roadchaos rqa`: recurrence quantification analysis of a user's own data.

use roadchaos_files::{NetworkResult, OutputId, Outputs, json_text, tau_recurrence_table};
use roadchaos_rqa::{
    Analysis, Diagonals, Engine, Points, Progress, Settings, Threshold, adaptive_rqa, cross_rqa,
    fan_rqa, joint_rqa, memory_estimate, recurrence_rates, resolve_epsilon, rqa,
    skeleton_joint_rqa, skeleton_rqa, surrogate_test_memory, windowed_cross_rqa,
    windowed_joint_rqa, windowed_rqa,
};
use serde_json::{Value, json};

use super::args::{EngineArg, Format, Mode, RqaArgs, check_trend_border, check_windows};
use super::confidence;
use super::network;
use super::output::{
    Inputs, histograms_csv, rr_curve_csv, rr_curve_json, to_csv, to_json, windows_csv, windows_json,
};
use super::surrogates::{self, Plan};
use crate::error::CliError;
use crate::limits::{check_memory, memory_limit_bytes, with_progress_bar};
use crate::series::{Series, input_json, read_input};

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
        .map(crate::tiles::tile_of)
        .transpose()?;
    let mut outputs = Outputs::new();
    let planned = plan_outputs(args, &mut outputs)?;
    let read = read_inputs(args, &mode)?;
    check_windows(args, &settings.conventions, read.points.len())?;
    let engine = match args.engine {
        EngineArg::MatrixFree if !args.skeleton => Engine::MatrixFree,
        _ => Engine::Dense,
    };
    let need = check_size(args, &mode, &settings, &read, engine)?;
    let job = Job {
        args,
        mode,
        settings,
        engine,
        read,
        // the links may use what the analysis and the measures leave
        room: memory_limit_bytes(args.max_memory).saturating_sub(need),
    };
    if args.resolve_epsilon.is_some() || args.partial.is_some() {
        return split_step(&job, tile);
    }
    let analysed = match (&job.mode, &test) {
        (Mode::Auto, Some(plan)) => {
            auto_with_surrogates(&job, plan, &mut outputs, planned.surrogate_values)?
        }
        (Mode::Auto, None) => auto(&job)?,
        (Mode::Cross(_) | Mode::Joint(_), _) => cross_or_joint(&job)?,
        (Mode::Windows { len, step, .. }, _) => windows(&job, *len, *step)?,
        (Mode::RrCurve(eps), _) => rr_curve(&job, eps)?,
        (Mode::Thresholds { thresholds, .. }, _) => over_thresholds(&job, thresholds)?,
        (
            Mode::Neighbours {
                k,
                adaptive,
                diagonals,
            },
            _,
        ) => neighbours(&job, *k, *adaptive, *diagonals)?,
    };
    match planned.result {
        Some(id) => outputs.write(id, analysed.body.as_bytes())?,
        None => crate::stdout::print(analysed.body.as_bytes())?,
    }
    if let (Some(id), Some(net)) = (planned.network_nodes, &analysed.network) {
        outputs.write(id, net.nodes_csv().as_bytes())?;
    }
    if let (Some(id), Some(a)) = (planned.histograms, &analysed.analysis) {
        outputs.write(id, histograms_csv(a).as_bytes())?;
    }
    if let (Some(id), Some(a)) = (planned.rr_tau, &analysed.analysis) {
        // a matrix that is not symmetric: every diagonal
        let all = job.mode.recurrence() != "auto" || matches!(job.mode, Mode::Neighbours { .. });
        let table = tau_recurrence_table(a, all);
        outputs.write(id, table.text().as_bytes())?;
    }
    if let (Some(id), Some(figure)) = (planned.plot, &analysed.figure) {
        outputs.write(id, figure.as_bytes())?;
    } else if let (Some(id), Some(a)) = (planned.plot, &analysed.analysis) {
        let second = job.read.second.as_ref().map(|(y, _)| y);
        let analysis = (a, analysed.joint_epsilon);
        let (points, settings) = (&job.read.points, job.settings);
        super::plot::write(
            args,
            &job.mode,
            settings,
            points,
            second,
            analysis,
            &mut outputs,
            id,
        )?;
    }
    outputs.commit()?;
    Ok(())
}

/// The outputs a run writes, planned (and checked) before any work.
struct Planned {
    result: Option<OutputId>,
    histograms: Option<OutputId>,
    rr_tau: Option<OutputId>,
    plot: Option<OutputId>,
    surrogate_values: Option<OutputId>,
    network_nodes: Option<OutputId>,
}

/// Plans every output of `args` in `outputs`, the inputs registered first (an output that is
/// also an input is refused).
fn plan_outputs(args: &RqaArgs, outputs: &mut Outputs) -> Result<Planned, CliError> {
    for p in [
        Some(&args.series.input),
        args.cross.as_ref(),
        args.joint.as_ref(),
    ]
    .into_iter()
    .flatten()
    {
        if p.as_os_str() != "-" {
            outputs.input(p);
        }
    }
    let mut plan = |flag: &str, path: Option<&std::path::PathBuf>| {
        path.map(|p| outputs.plan(flag, p)).transpose()
    };
    Ok(Planned {
        result: plan("--output", args.output.as_ref())?,
        histograms: plan("--histograms", args.histograms.as_ref())?,
        rr_tau: plan("--rr-tau", args.rr_tau.as_ref())?,
        plot: plan("--plot", args.plot.as_ref())?,
        surrogate_values: plan(
            "--surrogate-values",
            args.surrogate.surrogate_values.as_ref(),
        )?,
        network_nodes: plan("--network-nodes", args.network.network_nodes.as_ref())?,
    })
}

/// The inputs as read: the first series (its scalar column, if one was embedded), its points,
/// how it was embedded and what a result records of it; the second input's points and record.
struct Read {
    series: Option<Series>,
    points: Points,
    embedding: Option<Value>,
    input: Value,
    second: Option<(Points, Value)>,
}

fn read_inputs(args: &RqaArgs, mode: &Mode) -> Result<Read, CliError> {
    let (bytes, file) = read_input(&args.series.input)?;
    let (series, points, embedding) = args.series.series_and_points(&file, &bytes)?;
    let input = input_json(&args.series.input, &bytes);
    drop(bytes);
    let second = match mode.second() {
        Some(p) => {
            let (bytes, file) = read_input(p)?;
            let y = args.second_points(&file, &bytes, series.as_ref())?;
            Some((y, input_json(p, &bytes)))
        }
        None => None,
    };
    Ok(Read {
        series,
        points,
        embedding,
        input,
        second,
    })
}

/// The memory the run needs (the largest matrix one analysis holds: N x M for cross
/// recurrence, one window's; the surrogates side by side; a plot's matrix; a network's
/// scratch), refused above `--max-memory`; returns it.
fn check_size(
    args: &RqaArgs,
    mode: &Mode,
    settings: &Settings,
    read: &Read,
    engine: Engine,
) -> Result<u64, CliError> {
    let n = read.points.len();
    let (rows, columns) = match (mode, &read.second) {
        (Mode::Windows { len, .. }, _) => ((*len).min(n), (*len).min(n)),
        (_, Some((y, _))) => (n, y.len()),
        _ => (n, n),
    };
    check_trend_border(args, &settings.conventions, rows.min(columns))?;
    let workers = rayon::current_num_threads();
    // what could be lowered, for the message
    let mut advice = Vec::new();
    let mut need = match args.surrogate.surrogates {
        Some(count) => {
            advice.push("fewer --surrogates");
            surrogate_test_memory(n, read.points.dims(), engine, workers, count)
        }
        // the skeleton: the matrix and its skeleton, and the lines (counted, then refused
        // beyond what the limit leaves)
        None if args.skeleton => 2 * memory_estimate(rows.max(columns), engine),
        None if let Mode::Neighbours {
            k, adaptive: true, ..
        } = mode =>
        {
            advice.push("fewer --adaptive-neighbours");
            memory_estimate(n, engine) + roadchaos_rqa::adaptive_memory_estimate(n, *k)
        }
        None if let Mode::Thresholds { thresholds, .. } = mode => {
            advice.push("fewer thresholds");
            super::thresholds::memory(rows, columns, thresholds.len())
        }
        None => memory_estimate(rows.max(columns), engine),
    };
    if engine == Engine::Dense {
        advice.push("--engine matrix-free");
    }
    // several thresholds draw curves, not the matrix
    if args.plot.is_some() && !matches!(mode, Mode::Thresholds { .. }) {
        advice.push("no --plot");
        need += memory_estimate(rows.max(columns), Engine::Dense);
    }
    if let (Mode::Windows { .. }, Some(draws)) = (mode, args.confidence) {
        advice.push("fewer --confidence draws");
        need = need.saturating_add(roadchaos_rqa::line_bootstrap_memory(draws));
    }
    if args.network.network {
        need += roadchaos_rqa::network::measures_memory(
            n,
            args.network.network_paths,
            rayon::current_num_threads(),
        );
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
    .map_err(|e| match advice.is_empty() {
        true => e,
        false => CliError::usage(format!("{e}; try {}", advice.join(", "))),
    })?;
    if rows.max(columns) >= LARGE_N {
        eprintln!(
            "rqa: N = {rows} x {columns} points, about {} MB",
            need.div_ceil(1 << 20)
        );
    }
    Ok(need)
}

/// What one run analyses, read and checked.
struct Job<'a> {
    args: &'a RqaArgs,
    mode: Mode,
    settings: Settings,
    engine: Engine,
    read: Read,
    /// The memory a recurrence network's links or a skeleton's lines may use (what the
    /// analysis and the measures leave).
    room: u64,
}

impl Job<'_> {
    /// What a result records of the inputs, for a `recurrence` of `auto`, `cross` or `joint`.
    fn inputs(
        &self,
        recurrence: &'static str,
        second: Option<(Value, usize, Option<f64>)>,
    ) -> Inputs {
        Inputs {
            recurrence,
            input: self.read.input.clone(),
            points: self.read.points.len(),
            embedding: self.read.embedding.clone(),
            second,
        }
    }

    /// The recurrence network at the ε the analysis resolved (and its rows per point), if asked.
    fn network_of(&self, epsilon: f64) -> Result<Option<NetworkResult>, CliError> {
        let a = &self.args.network;
        a.network
            .then(|| network::run(a, &self.read.points, &self.settings, epsilon, self.room))
            .transpose()
    }
}

/// A split analysis' first step (`--resolve-epsilon`) or one of its parts (`--partial`).
fn split_step(job: &Job, tile: Option<(usize, usize)>) -> Result<(), CliError> {
    let second = job.read.second.as_ref();
    let y = second.map(|(y, _)| y);
    let second_input = second.map(|(y, input)| (input.clone(), y.len(), None));
    let kind = if y.is_some() { "cross" } else { "auto" };
    let inputs = job.inputs(kind, second_input);
    let (points, settings) = (&job.read.points, &job.settings);
    let path = match (&job.args.resolve_epsilon, tile, &job.args.partial) {
        (Some(dir), ..) => super::parts::write_epsilon(dir, points, settings, &inputs)?,
        (None, Some(tile), Some(dir)) => {
            super::parts::write_part(dir, tile, points, y, settings, &inputs)?
        }
        _ => unreachable!("--partial requires --tile"),
    };
    crate::stdout::print(format!("{}\n", path.display()).as_bytes())
}

/// What an analysis gives the outputs: the result's text, the analysis behind the histograms
/// and the plot where there is one, the network, and a joint analysis' second ε.
struct Analysed {
    body: String,
    analysis: Option<Analysis>,
    network: Option<NetworkResult>,
    joint_epsilon: Option<f64>,
    /// A figure drawn with the analyses (the measures against ε) instead of the plot of one.
    figure: Option<String>,
}

impl Analysed {
    /// A result with its text only.
    fn text(body: String) -> Self {
        Self {
            body,
            analysis: None,
            network: None,
            joint_epsilon: None,
            figure: None,
        }
    }
}

/// The analysis of the points against `plan`'s surrogates.
fn auto_with_surrogates(
    job: &Job,
    plan: &Plan,
    outputs: &mut Outputs,
    surrogate_values: Option<OutputId>,
) -> Result<Analysed, CliError> {
    // the surrogates' networks are built side by side, one per thread, beside the
    // original's
    let threads = rayon::current_num_threads() as u64;
    let network_bytes = job.args.network.network.then(|| job.room / (threads + 1));
    let t = surrogates::run(
        plan,
        job.read.series.as_ref(),
        &job.read.points,
        &job.settings,
        job.engine,
        network_bytes,
    )?;
    let network = job.network_of(t.observed.epsilon)?;
    let body = match job.args.format {
        Format::Json => {
            let mut v = to_json(&t.observed, &job.settings, job.inputs("auto", None));
            if let Some(net) = &network {
                v["network"] = net.to_json();
            }
            let channels = if job.read.series.is_some() {
                1
            } else {
                job.read.points.dims()
            };
            v["surrogates"] = surrogates::to_json(plan, &t, channels);
            json_text(&v)
        }
        Format::Csv => surrogates::to_csv(&t),
    };
    if let Some(id) = surrogate_values {
        outputs.write(id, surrogates::values_csv(plan, &t).as_bytes())?;
    }
    Ok(Analysed {
        analysis: Some(t.observed),
        network,
        ..Analysed::text(body)
    })
}

/// The auto-recurrence analysis (and its network).
fn auto(job: &Job) -> Result<Analysed, CliError> {
    let progress = Progress::new();
    let a = with_progress_bar("RQA", &progress, || match job.args.skeleton {
        true => skeleton_rqa(&job.read.points, &job.settings, Some(job.room), &progress),
        false => rqa(&job.read.points, &job.settings, job.engine, &progress),
    })??;
    let network = job.network_of(a.epsilon)?;
    let body = match (job.args.format, &network) {
        (Format::Json, net) => {
            let mut v = to_json(&a, &job.settings, job.inputs("auto", None));
            if job.args.skeleton {
                v["settings"]["skeleton"] = json!(true);
            }
            if let Some(net) = net {
                v["network"] = net.to_json();
            }
            json_text(&v)
        }
        (Format::Csv, None) => to_csv(&a),
        (Format::Csv, Some(net)) => net.append_to_csv(&to_csv(&a)),
    };
    Ok(Analysed {
        analysis: Some(a),
        network,
        ..Analysed::text(body)
    })
}

/// The cross- or joint-recurrence analysis with the second input.
fn cross_or_joint(job: &Job) -> Result<Analysed, CliError> {
    let (y, second_input) = job.read.second.as_ref().expect("a second table was read");
    let progress = Progress::new();
    let (a, kind, second_epsilon) = if matches!(job.mode, Mode::Cross(_)) {
        let a = with_progress_bar("cross RQA", &progress, || {
            cross_rqa(&job.read.points, y, &job.settings, job.engine, &progress)
        })??;
        (a, "cross", None)
    } else {
        let ey = resolve_epsilon(y, &job.settings, &Progress::new())?;
        let (x, s) = (&job.read.points, &job.settings);
        let a = with_progress_bar("joint RQA", &progress, || match job.args.skeleton {
            true => skeleton_joint_rqa(x, s, y, s, Some(job.room), &progress),
            false => joint_rqa(x, s, y, s, job.engine, &progress),
        })??;
        (a, "joint", Some(ey))
    };
    let body = match job.args.format {
        Format::Json => {
            let second = Some((second_input.clone(), y.len(), second_epsilon));
            let mut v = to_json(&a, &job.settings, job.inputs(kind, second));
            if job.args.skeleton {
                v["settings"]["skeleton"] = json!(true);
            }
            json_text(&v)
        }
        Format::Csv => to_csv(&a),
    };
    Ok(Analysed {
        analysis: Some(a),
        joint_epsilon: second_epsilon,
        ..Analysed::text(body)
    })
}

/// The analysis of windows of `len` points every `step` (and their confidence band).
fn windows(job: &Job, len: usize, step: usize) -> Result<Analysed, CliError> {
    let progress = Progress::new();
    let (x, s, engine) = (&job.read.points, &job.settings, job.engine);
    let second = job.read.second.as_ref();
    let w = with_progress_bar("windows", &progress, || {
        match (job.mode.recurrence(), second) {
            ("cross", Some((y, _))) => windowed_cross_rqa(x, y, s, len, step, engine, &progress),
            ("joint", Some((y, _))) => {
                windowed_joint_rqa(x, y, (s, s), len, step, engine, &progress)
            }
            _ => windowed_rqa(x, s, len, step, engine, &progress),
        }
    })??;
    let band = job
        .args
        .confidence
        .map(|draws| {
            confidence::run(
                &w,
                &job.settings.conventions,
                draws,
                job.args.surrogate.seed,
            )
            .map(|b| (b, draws))
        })
        .transpose()?;
    let band = band.as_ref().map(|(b, d)| (b, *d));
    let body = match job.args.format {
        Format::Json => json_text(&windows_json(
            &w,
            len,
            step,
            &job.settings,
            job.inputs(
                job.mode.recurrence(),
                second.map(|(y, input)| (input.clone(), y.len(), None)),
            ),
            band,
        )),
        Format::Csv => windows_csv(&w, len, band.map(|(b, _)| b)),
    };
    Ok(Analysed::text(body))
}

/// RR(ε) for every ε of `eps`.
fn rr_curve(job: &Job, eps: &[f64]) -> Result<Analysed, CliError> {
    let rr = recurrence_rates(
        &job.read.points,
        job.settings.norm,
        eps,
        &job.settings.conventions,
        &Progress::new(),
    )?;
    let body = match job.args.format {
        Format::Json => json_text(&rr_curve_json(
            eps,
            &rr,
            &job.settings,
            job.inputs("auto", None),
        )),
        Format::Csv => rr_curve_csv(eps, &rr),
    };
    Ok(Analysed::text(body))
}

/// Every measure with `k` nearest neighbours per column (`adaptive`: the adaptive
/// neighbourhood size `k`); the JSON's threshold records the rule.
fn neighbours(
    job: &Job,
    k: usize,
    adaptive: bool,
    diagonals: Diagonals,
) -> Result<Analysed, CliError> {
    let progress = Progress::new();
    let (x, s) = (&job.read.points, &job.settings);
    let a = with_progress_bar("RQA, nearest neighbours", &progress, || match adaptive {
        true => adaptive_rqa(x, s.norm, k, &s.conventions, diagonals, &progress),
        false => fan_rqa(x, s.norm, k, &s.conventions, diagonals, &progress),
    })??;
    let body = match job.args.format {
        Format::Json => {
            let mut v = to_json(&a, s, job.inputs("auto", None));
            let diagonals = match diagonals {
                Diagonals::BothTriangles => "both",
                Diagonals::UpperDoubled => "upper-doubled",
            };
            v["settings"]["threshold"] = json!({
                "kind": if adaptive { "adaptive-neighbours" } else { "neighbours" },
                "neighbours": k,
                "diagonals": diagonals,
                "mean_epsilon": a.epsilon,
            });
            json_text(&v)
        }
        Format::Csv => to_csv(&a),
    };
    Ok(Analysed {
        analysis: Some(a),
        ..Analysed::text(body)
    })
}

/// Every measure at each of `thresholds`, of auto or cross recurrence, in one sweep.
fn over_thresholds(job: &Job, thresholds: &[Threshold]) -> Result<Analysed, CliError> {
    let second = job.read.second.as_ref();
    let inputs = match second {
        Some((y, input)) => job.inputs("cross", Some((input.clone(), y.len(), None))),
        None => job.inputs("auto", None),
    };
    let (x, y) = (&job.read.points, second.map(|(y, _)| y));
    let asked = (job.args.format, job.args.plot.is_some());
    let curves = super::thresholds::run(x, y, &job.settings, thresholds, asked, inputs)?;
    Ok(Analysed {
        figure: curves.figure,
        ..Analysed::text(curves.body)
    })
}

/// Points from which `rqa` prints its up-front estimate of work and memory.
const LARGE_N: usize = 50_000;
