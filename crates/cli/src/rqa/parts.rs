//! `roadchaos rqa … --tile i/n --partial DIR` and `roadchaos rqa-merge DIR`: one exact RQA split
//! into parts (array tasks on a cluster) and merged into the single run's result, byte for byte.
//! The numerics are `roadchaos_rqa::{partial_rqa, partial_cross_rqa, merge_partials}`; this file
//! writes a part with what the merge needs to print the single run's JSON (the settings as
//! given, the inputs with their digests), and checks the parts before merging them.

use std::path::{Path, PathBuf};

use clap::Args;
use roadchaos_files::{
    Outputs, PartFileError, json_text, read_rqa_part, read_rqa_part_header, rqa_part_bytes,
};
use roadchaos_rqa::{
    PartMerger, Points, Settings, Threshold, partial_cross_rqa, partial_rqa, resolve_epsilon,
};
use serde_json::{Map, Value, json};

use super::args::Format;
use super::output::{Inputs, to_csv, to_json};
use crate::error::CliError;
use roadchaos_parallel::Progress;

/// The name of part `i` of `n` in its folder (the format: `roadchaos_files::RQA_PART_FORMAT`).
fn part_name(i: usize, n: usize) -> String {
    format!("rqa-part-{i:04}-of-{n:04}.part")
}

/// Whether a file name is a part's.
fn is_part_name(name: &str) -> bool {
    name.starts_with("rqa-part-") && name.ends_with(".part")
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
    let mut header = Map::new();
    header.insert("part".into(), json!(part));
    header.insert("parts".into(), json!(parts));
    header.insert("program".into(), crate::provenance::program());
    header.insert("settings".into(), json!(settings));
    header.insert("inputs".into(), inputs_json(inputs));
    let bytes = rqa_part_bytes(header, &partial);
    outputs.write(id, &bytes)?;
    outputs.commit()?;
    Ok(path)
}

/// The SHA-256 of a value's compact JSON text: what an ε file carries of its own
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
        if !is_part_name(name) {
            continue;
        }
        let Some(v) = std::fs::File::open(&path)
            .ok()
            .and_then(|f| read_rqa_part_header(std::io::BufReader::new(f)).ok())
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
    /// Refuse to merge if the merge would need more than this many MB (default: half of the
    /// memory available).
    #[arg(long)]
    pub max_memory: Option<u64>,
}

/// A part file's header and where it is.
struct PartHead {
    path: PathBuf,
    file: String,
    head: Value,
}

/// Reads the header of every part in `args.dir`, checks that they belong to one analysis (the
/// same settings and inputs, each file under its part's name) and that the merge fits in
/// memory, then streams the parts in band order through one [`PartMerger`] (one part in
/// memory at a time) and prints what the single run prints.
pub fn merge(args: &RqaMergeArgs) -> Result<(), CliError> {
    let dir = &args.dir;
    let entries =
        std::fs::read_dir(dir).map_err(|e| CliError::input(format!("{}: {e}", dir.display())))?;
    let files: Vec<PathBuf> = entries
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| {
            p.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(is_part_name)
        })
        .collect();
    if files.is_empty() {
        return Err(CliError::input(format!(
            "{}: no parts (rqa-part-IIII-of-NNNN.part) in this folder",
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
    let heads = part_heads(files)?;
    let need = heads
        .iter()
        .map(|h| roadchaos_files::rqa_part_memory(&h.head))
        .max()
        .unwrap_or(0)
        .saturating_add(merger_memory(&heads[0])?);
    crate::limits::check_memory("the merge", need, args.max_memory)?;
    let mut merger: Option<PartMerger> = None;
    for h in &heads {
        let bytes =
            std::fs::read(&h.path).map_err(|e| CliError::input(format!("{}: {e}", h.file)))?;
        let (head, partial) = read_rqa_part(&bytes).map_err(|e| part_error(&h.file, e))?;
        if head != h.head {
            return Err(CliError::input(format!(
                "{}: changed while the parts were merged",
                h.file
            )));
        }
        match &mut merger {
            None => merger = Some(PartMerger::new(&partial)?),
            Some(m) => m.add(&partial)?,
        }
    }
    let analysis = merger.expect("at least one part").finish()?;
    let first = &heads[0];
    let settings: Settings =
        serde_json::from_value(first.head["settings"].clone()).map_err(|e| {
            CliError::input(format!(
                "{}: its settings are not readable: {e}",
                first.file
            ))
        })?;
    let inputs = inputs_of(&first.head["inputs"], &first.file)?;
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

fn part_error(file: &str, e: PartFileError) -> CliError {
    CliError::input(format!("{file}: {e}"))
}

/// The headers of the part files, in band order: each file under its part's name, every
/// part's settings and inputs those of the first.
fn part_heads(files: Vec<PathBuf>) -> Result<Vec<PartHead>, CliError> {
    let mut heads = Vec::with_capacity(files.len());
    for path in files {
        let file = path.display().to_string();
        let reader = std::fs::File::open(&path)
            .map(std::io::BufReader::new)
            .map_err(|e| CliError::input(format!("{file}: {e}")))?;
        let head = read_rqa_part_header(reader).map_err(|e| part_error(&file, e))?;
        let index = |key: &str| head[key].as_u64().map(|v| v as usize);
        let (Some(part), Some(parts)) = (index("part"), index("parts")) else {
            return Err(CliError::input(format!(
                "{file}: its part's index is not readable"
            )));
        };
        let name = part_name(part, parts);
        if path.file_name().and_then(|n| n.to_str()) != Some(name.as_str()) {
            return Err(CliError::input(format!(
                "{file}: holds part {part} of {parts}, which belongs in {name}"
            )));
        }
        if let Some(first) = heads.first() {
            same_analysis(&file, &head, first)?;
        }
        heads.push(PartHead { path, file, head });
    }
    heads.sort_by_key(|h| (h.head["parts"].as_u64(), h.head["part"].as_u64()));
    Ok(heads)
}

/// Refuses a part whose settings or inputs are not those of `first`.
fn same_analysis(file: &str, head: &Value, first: &PartHead) -> Result<(), CliError> {
    for (what, mine, theirs) in [
        (
            "settings",
            head["settings"].clone(),
            first.head["settings"].clone(),
        ),
        (
            "inputs (sizes or SHA-256 digests)",
            without_paths(&head["inputs"]),
            without_paths(&first.head["inputs"]),
        ),
    ] {
        if mine != theirs {
            return Err(CliError::input(format!(
                "{file}: its {what} differ from those of {}: the parts belong to different analyses",
                first.file
            )));
        }
    }
    Ok(())
}

/// The memory of the merge's state for the matrix the first part's layout gives.
fn merger_memory(first: &PartHead) -> Result<u64, CliError> {
    let layout = &first.head["layout"];
    let size = |key: &str| layout[key].as_u64().map(|v| v as usize);
    match (size("rows"), size("cols"), layout["symmetric"].as_bool()) {
        (Some(rows), Some(cols), Some(symmetric)) => Ok(PartMerger::memory(rows, cols, symmetric)),
        _ => Err(CliError::input(format!(
            "{}: its layout is not readable",
            first.file
        ))),
    }
}
