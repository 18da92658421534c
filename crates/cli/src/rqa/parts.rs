//! `roadchaos rqa … --tile i/n --partial DIR` and `roadchaos rqa-merge DIR`: one exact RQA split
//! into parts (array tasks on a cluster) and merged into the single run's result, byte for byte.
//! The numerics are `roadchaos_rqa::{partial_rqa, partial_cross_rqa, merge_partials}`; this file
//! writes a part with what the merge needs to print the single run's JSON (the settings as
//! given, the inputs with their digests), and checks the parts before merging them.

use std::path::{Path, PathBuf};

use clap::Args;
use roadchaos_files::{Outputs, json_text};
use roadchaos_rqa::{
    Partial, Points, Settings, Threshold, merge_partials, partial_cross_rqa, partial_rqa,
    resolve_epsilon,
};
use serde_json::{Value, json};

use super::args::Format;
use super::output::{Inputs, to_csv, to_json};
use crate::error::CliError;
use roadchaos_parallel::Progress;

/// What a part file says it is, checked before anything else is read from it.
const FORMAT: &str = "roadchaos-rqa-part 3";

/// The name of part `i` of `n` in its folder.
fn part_name(i: usize, n: usize) -> String {
    format!("rqa-part-{i:04}-of-{n:04}.json")
}

/// What an ε file says it is.
const EPSILON_FORMAT: &str = "roadchaos-rqa-epsilon 1";

/// The ε file of a split analysis in its folder.
const EPSILON_NAME: &str = "rqa-epsilon.json";

/// Resolves the threshold rule of `settings` for `x` (the ε of a cross-recurrence is the first
/// series', as the single run's) and writes it to `dir/rqa-epsilon.json` (created if missing),
/// atomically, with the settings and inputs it was resolved for.
pub(crate) fn write_epsilon(
    dir: &Path,
    x: &Points,
    settings: &Settings,
    inputs: &Inputs,
) -> Result<PathBuf, CliError> {
    let path = dir.join(EPSILON_NAME);
    let mut outputs = Outputs::new();
    let id = outputs.plan_in_folder("--resolve-epsilon", dir, EPSILON_NAME)?;
    let epsilon = resolve_epsilon(x, settings, &Progress::new())?;
    eprintln!("rqa: epsilon = {epsilon}");
    let text = json_text(&json!({
        "format": EPSILON_FORMAT,
        "program": crate::provenance::program(),
        "settings": settings,
        "inputs": inputs_json(inputs),
        "epsilon": epsilon,
        "epsilon_sha256": content_digest(&json!(epsilon)),
    }));
    outputs.write(id, text.as_bytes())?;
    outputs.commit()?;
    Ok(path)
}

/// The settings a part computes with: `settings` with the ε of `dir/rqa-epsilon.json` for its
/// threshold rule where that file was written for these settings and inputs (a file written
/// for others is refused), `settings` as given where there is none (the part resolves the
/// rule itself).
fn part_settings(dir: &Path, settings: &Settings, inputs: &Inputs) -> Result<Settings, CliError> {
    let path = dir.join(EPSILON_NAME);
    let file = path.display().to_string();
    let text = match std::fs::read_to_string(&path) {
        Ok(text) => text,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(*settings),
        Err(e) => return Err(CliError::input(format!("{file}: {e}"))),
    };
    let v: Value = serde_json::from_str(&text)
        .map_err(|e| CliError::input(format!("{file}: not an epsilon file: {e}")))?;
    if v["format"] != EPSILON_FORMAT {
        return Err(CliError::input(format!(
            "{file}: not an epsilon file of roadchaos rqa ({EPSILON_FORMAT})"
        )));
    }
    for (what, theirs, mine) in [
        ("settings", v["settings"].clone(), json!(settings)),
        (
            "inputs (sizes or SHA-256 digests)",
            without_paths(&v["inputs"]),
            without_paths(&inputs_json(inputs)),
        ),
    ] {
        if theirs != mine {
            return Err(CliError::conflict(format!(
                "{file} was resolved for other {what} than this part's: remove it, or give the options and input of the --resolve-epsilon run"
            )));
        }
    }
    let epsilon = v["epsilon"]
        .as_f64()
        .filter(|e| e.is_finite() && *e >= 0.0)
        .ok_or_else(|| CliError::input(format!("{file}: its epsilon is not readable")))?;
    if v["epsilon_sha256"].as_str() != Some(content_digest(&v["epsilon"]).as_str()) {
        return Err(CliError::input(format!(
            "{file}: its epsilon does not match its digest (edited or damaged): resolve it again with --resolve-epsilon"
        )));
    }
    if epsilon == 0.0 {
        // the line of identity alone reaches the target: a fixed ε must be positive
        eprintln!("rqa: {file} holds epsilon = 0; this part resolves the threshold rule itself");
        return Ok(*settings);
    }
    eprintln!("rqa: epsilon = {epsilon} from {file}");
    Ok(Settings {
        threshold: Threshold::Fixed(epsilon),
        ..*settings
    })
}

/// Computes part `part` of `parts` of the auto (or, with `y`, cross) recurrence of `x` and
/// writes it to `dir` (created if missing), atomically: with the ε of `dir/rqa-epsilon.json`
/// where [`write_epsilon`] left one. `inputs` are the single run's; the part records
/// `settings` as given.
pub(crate) fn write_part(
    dir: &Path,
    (part, parts): (usize, usize),
    x: &Points,
    y: Option<&Points>,
    settings: &Settings,
    inputs: &Inputs,
) -> Result<PathBuf, CliError> {
    let path = dir.join(part_name(part, parts));
    let mut outputs = Outputs::new();
    let id = outputs.plan_in_folder("--partial", dir, &part_name(part, parts))?;
    let with = part_settings(dir, settings, inputs)?;
    refuse_other_analyses(dir, settings, inputs)?;
    let partial = match y {
        Some(y) => partial_cross_rqa(x, y, &with, part, parts)?,
        None => partial_rqa(x, &with, part, parts)?,
    };
    let partial = serde_json::to_value(&partial)
        .map_err(|e| CliError::compute(format!("part {part} of {parts}: {e}")))?;
    let text = json_text(&json!({
        "format": FORMAT,
        "part": part,
        "parts": parts,
        "program": crate::provenance::program(),
        "settings": settings,
        "inputs": inputs_json(inputs),
        "partial_sha256": content_digest(&partial),
        "partial": partial,
    }));
    outputs.write(id, text.as_bytes())?;
    outputs.commit()?;
    Ok(path)
}

/// The SHA-256 of a value's compact JSON text: what a part and an ε file carry of their own
/// content, so that an edit that does not recompute it is caught (the text of a value read
/// back is the text written: keys in order, floats round-tripped).
fn content_digest(v: &Value) -> String {
    roadchaos_files::sha256_hex(v.to_string().as_bytes())
}

/// Refuses (exit 5, as a tile of other settings) a part into a folder that holds parts of
/// another analysis: other settings or other inputs. A rerun of the same part replaces it.
fn refuse_other_analyses(dir: &Path, settings: &Settings, inputs: &Inputs) -> Result<(), CliError> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Ok(());
    };
    let (settings, inputs) = (json!(settings), without_paths(&inputs_json(inputs)));
    for path in entries.filter_map(Result::ok).map(|e| e.path()) {
        let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
        if !(name.starts_with("rqa-part-") && name.ends_with(".json")) {
            continue;
        }
        let Some(v) = std::fs::read_to_string(&path)
            .ok()
            .and_then(|t| serde_json::from_str::<Value>(&t).ok())
        else {
            continue;
        };
        let what = if v["settings"] != settings {
            "other settings"
        } else if without_paths(&v["inputs"]) != inputs {
            "other inputs"
        } else {
            continue;
        };
        return Err(CliError::conflict(format!(
            "{} is a part of an analysis with {what}: use another --partial folder or remove the old parts",
            path.display()
        )));
    }
    Ok(())
}

/// `inputs` without the paths they were read from: the same file named `x.csv` or `./x.csv`,
/// or from another working folder, is the same input (its size and digest say so).
fn without_paths(inputs: &Value) -> Value {
    let mut v = inputs.clone();
    if let Some(input) = v.get_mut("input").and_then(Value::as_object_mut) {
        input.remove("path");
    }
    if let Some(input) = v
        .get_mut("second")
        .and_then(|s| s.get_mut("input"))
        .and_then(Value::as_object_mut)
    {
        input.remove("path");
    }
    v
}

fn inputs_json(i: &Inputs) -> Value {
    json!({
        "recurrence": i.recurrence,
        "input": i.input,
        "points": i.points,
        "embedding": i.embedding,
        "second": i.second.as_ref().map(|(input, points, _)| json!({"input": input, "points": points})),
    })
}

fn inputs_of(v: &Value, file: &str) -> Result<Inputs, CliError> {
    let bad = || CliError::input(format!("{file}: the part's inputs are not readable"));
    let recurrence = match v["recurrence"].as_str() {
        Some("auto") => "auto",
        Some("cross") => "cross",
        _ => return Err(bad()),
    };
    let points = v["points"].as_u64().ok_or_else(bad)? as usize;
    let second = match &v["second"] {
        Value::Null => None,
        s => Some((
            s["input"].clone(),
            s["points"].as_u64().ok_or_else(bad)? as usize,
            None,
        )),
    };
    Ok(Inputs {
        recurrence,
        input: v["input"].clone(),
        points,
        embedding: match &v["embedding"] {
            Value::Null => None,
            e => Some(e.clone()),
        },
        second,
    })
}

/// The options of `roadchaos rqa-merge`.
#[derive(Debug, Args)]
pub struct RqaMergeArgs {
    /// The folder the parts were written to (`--partial DIR`).
    pub dir: PathBuf,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Json)]
    pub format: Format,
    /// Write the result here instead of standard output.
    #[arg(long)]
    pub output: Option<PathBuf>,
}

/// Reads every part in `args.dir`, checks that they are the parts `0..n` of one analysis (the
/// same settings, inputs and digests, each part once), merges them, and prints what the single
/// run prints.
pub fn merge(args: &RqaMergeArgs) -> Result<(), CliError> {
    let dir = &args.dir;
    let entries =
        std::fs::read_dir(dir).map_err(|e| CliError::input(format!("{}: {e}", dir.display())))?;
    let mut files: Vec<PathBuf> = entries
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| {
            p.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| n.starts_with("rqa-part-") && n.ends_with(".json"))
        })
        .collect();
    files.sort();
    if files.is_empty() {
        return Err(CliError::input(format!(
            "{}: no parts (rqa-part-IIII-of-NNNN.json) in this folder",
            dir.display()
        )));
    }
    // the parts and the resolved threshold are inputs: no output may replace one
    let mut outputs = Outputs::new();
    for path in files.iter().chain([&dir.join(EPSILON_NAME)]) {
        outputs.input(path);
    }
    let result = args
        .output
        .as_ref()
        .map(|p| outputs.plan("--output", p))
        .transpose()?;
    let mut first: Option<(String, Value, Value)> = None;
    let mut partials: Vec<Partial> = Vec::with_capacity(files.len());
    for path in &files {
        let file = path.display().to_string();
        let text =
            std::fs::read_to_string(path).map_err(|e| CliError::input(format!("{file}: {e}")))?;
        let v: Value = serde_json::from_str(&text)
            .map_err(|e| CliError::input(format!("{file}: not a part file: {e}")))?;
        if v["format"] != FORMAT {
            return Err(CliError::input(format!(
                "{file}: not a part of roadchaos rqa ({FORMAT})"
            )));
        }
        if v["partial_sha256"].as_str() != Some(content_digest(&v["partial"]).as_str()) {
            return Err(CliError::input(format!(
                "{file}: its content does not match its digest (edited or damaged): compute the part again"
            )));
        }
        let partial: Partial = serde_json::from_value(v["partial"].clone())
            .map_err(|e| CliError::input(format!("{file}: its part is not readable: {e}")))?;
        let name = part_name(partial.part, partial.parts);
        if path.file_name().and_then(|n| n.to_str()) != Some(name.as_str()) {
            return Err(CliError::input(format!(
                "{file}: holds part {} of {}, which belongs in {name}",
                partial.part, partial.parts
            )));
        }
        match &first {
            None => first = Some((file, v["settings"].clone(), v["inputs"].clone())),
            Some((first_file, settings, inputs)) => {
                for (what, mine, theirs) in [
                    ("settings", v["settings"].clone(), settings.clone()),
                    (
                        "inputs (sizes or SHA-256 digests)",
                        without_paths(&v["inputs"]),
                        without_paths(inputs),
                    ),
                ] {
                    if mine != theirs {
                        return Err(CliError::input(format!(
                            "{file}: its {what} differ from those of {first_file}: the parts belong to different analyses"
                        )));
                    }
                }
            }
        }
        partials.push(partial);
    }
    let (file, settings, inputs) = first.expect("at least one part");
    let settings: Settings = serde_json::from_value(settings)
        .map_err(|e| CliError::input(format!("{file}: its settings are not readable: {e}")))?;
    let inputs = inputs_of(&inputs, &file)?;
    let analysis = merge_partials(&partials)?;
    let body = match args.format {
        Format::Json => json_text(&to_json(&analysis, &settings, inputs)),
        Format::Csv => to_csv(&analysis),
    };
    match result {
        Some(id) => outputs.write(id, body.as_bytes())?,
        None => crate::stdout::print(body.as_bytes())?,
    }
    outputs.commit()?;
    Ok(())
}
