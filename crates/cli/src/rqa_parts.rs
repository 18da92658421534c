//! `roadchaos rqa … --tile i/n --partial DIR` and `roadchaos rqa-merge DIR`: one exact RQA split
//! into parts (array tasks on a cluster) and merged into the single run's result, byte for byte.
//! The numerics are `roadchaos_rqa::{partial_rqa, partial_cross_rqa, merge_partials}`; this file
//! writes a part with what the merge needs to print the single run's JSON (the settings as
//! given, the inputs with their digests), and checks the parts before merging them.

use std::path::{Path, PathBuf};

use clap::Args;
use roadchaos_files::{Outputs, json_text};
use roadchaos_rqa::{Partial, Points, Settings, merge_partials, partial_cross_rqa, partial_rqa};
use serde_json::{Value, json};

use crate::error::CliError;
use crate::rqa_args::Format;
use crate::rqa_output::{Inputs, to_csv, to_json};

/// What a part file says it is, checked before anything else is read from it.
const FORMAT: &str = "roadchaos-rqa-part 2";

/// The name of part `i` of `n` in its folder.
fn part_name(i: usize, n: usize) -> String {
    format!("rqa-part-{i:04}-of-{n:04}.json")
}

/// Computes part `part` of `parts` of the auto (or, with `y`, cross) recurrence of `x` and
/// writes it to `dir` (created if missing), atomically. `inputs` are the single run's.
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
    let id = outputs.plan("--partial", &path)?;
    let partial = match y {
        Some(y) => partial_cross_rqa(x, y, settings, part, parts)?,
        None => partial_rqa(x, settings, part, parts)?,
    };
    let text = json_text(&json!({
        "format": FORMAT,
        "part": part,
        "parts": parts,
        "program": crate::provenance::program(),
        "settings": settings,
        "inputs": inputs_json(inputs),
        "partial": partial,
    }));
    outputs.write(id, text.as_bytes())?;
    outputs.commit()?;
    Ok(path)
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
    let mut outputs = Outputs::new();
    let result = args
        .output
        .as_ref()
        .map(|p| outputs.plan("--output", p))
        .transpose()?;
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
                    ("settings", &v["settings"], settings),
                    (
                        "inputs (paths, sizes or SHA-256 digests)",
                        &v["inputs"],
                        inputs,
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
        None => print!("{body}"),
    }
    outputs.commit()?;
    Ok(())
}
