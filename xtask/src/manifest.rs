//! `manifest.json` and `cargo xtask verify`: every file of a reproduction listed with its size,
//! SHA-256 and, for tables, its rows and columns; `verify` recomputes all of it and parses
//! every file, so that a damaged, truncated, edited or half-rewritten folder never passes.

use std::collections::BTreeMap;
use std::path::{Component, Path};

use crate::error::{Error, Result};
use roadchaos_files::{Records, json_text, read_written, sha256_hex, write_atomic};
use serde_json::{Value, json};

/// The name of the manifest in a reproduction folder.
pub const MANIFEST: &str = "manifest.json";

/// What a table column holds, as the manifest records it.
fn column_kind(cells: &[&str]) -> &'static str {
    let full: Vec<&&str> = cells.iter().filter(|c| !c.is_empty()).collect();
    if full.iter().all(|c| c.parse::<i64>().is_ok()) {
        "int"
    } else if full.iter().all(|c| c.parse::<f64>().is_ok()) {
        "float"
    } else if full.iter().all(|c| **c == "true" || **c == "false") {
        "bool"
    } else {
        "label"
    }
}

/// A CSV's shape: its header, row count, and per column its kind and whether cells are empty.
fn table_shape(rec: &Records) -> Value {
    let header = rec.header.clone().unwrap_or_default();
    let mut columns = Vec::new();
    for (k, name) in header.iter().enumerate() {
        let cells: Vec<&str> = rec.rows.iter().map(|r| r.cells[k].as_str()).collect();
        columns.push(json!({
            "name": name,
            "kind": column_kind(&cells),
            "missing": cells.iter().any(|c| c.is_empty()),
        }));
    }
    json!({ "rows": rec.rows.len(), "columns": columns })
}

/// Writes `dir/manifest.json` listing `files` (`(item, path)`, paths inside `dir`): size,
/// SHA-256, and for CSV files the table's shape. A float column with a non-finite value is
/// refused here (the items never write one; a NaN would be a bug).
pub fn write(dir: &Path, files: &[(String, std::path::PathBuf)]) -> Result<()> {
    let mut list = Vec::new();
    for (item, path) in files {
        let rel = path
            .strip_prefix(dir)
            .map_err(|_| format!("{} is not inside {}", path.display(), dir.display()))?
            .to_string_lossy()
            .into_owned();
        let bytes = std::fs::read(path).map_err(|e| format!("{rel}: {e}"))?;
        let mut entry = json!({
            "item": item,
            "file": rel,
            "bytes": bytes.len(),
            "sha256": sha256_hex(&bytes),
        });
        if rel.ends_with(".csv") {
            let rec = read_written(&bytes).map_err(|e| format!("{rel}: {e}"))?;
            let shape = table_shape(&rec);
            check_cells(&rel, &rec, &shape)?;
            entry["table"] = shape;
        }
        list.push(entry);
    }
    let manifest = json!({ "generated_by": "cargo xtask reproduce", "files": list });
    write_atomic(&dir.join(MANIFEST), json_text(&manifest).as_bytes()).map_err(Error::from)
}

/// Every cell of a table against its column's kind: finite floats, integers, `true`/`false`,
/// labels; empty only where the column may be.
fn check_cells(rel: &str, rec: &Records, shape: &Value) -> Result<()> {
    let cols = shape["columns"]
        .as_array()
        .ok_or(format!("{rel}: no columns"))?;
    let names: Vec<&str> = cols.iter().filter_map(|c| c["name"].as_str()).collect();
    let header: Vec<&str> = rec.header.iter().flatten().map(String::as_str).collect();
    if header != names {
        return Err(format!("{rel}: header {header:?}, the manifest has {names:?}").into());
    }
    if Some(rec.rows.len() as u64) != shape["rows"].as_u64() {
        return Err(format!(
            "{rel}: {} rows, the manifest has {}",
            rec.rows.len(),
            shape["rows"]
        )
        .into());
    }
    for r in &rec.rows {
        for (k, (cell, col)) in r.cells.iter().zip(cols).enumerate() {
            let at = || format!("{rel}: line {}, column {} ({})", r.line, k + 1, names[k]);
            if cell.is_empty() {
                if col["missing"] != json!(true) {
                    return Err(format!(
                        "{}: an empty cell in a column without missing values",
                        at()
                    )
                    .into());
                }
                continue;
            }
            let ok = match col["kind"].as_str() {
                Some("int") => cell.parse::<i64>().is_ok(),
                Some("float") => cell.parse::<f64>().is_ok_and(f64::is_finite),
                Some("bool") => cell == "true" || cell == "false",
                Some("label") => !cell.contains(['"', ',']),
                _ => false,
            };
            if !ok {
                return Err(format!("{}: {cell:?} is not a {}", at(), col["kind"]).into());
            }
        }
    }
    Ok(())
}

/// A manifest path that stays inside the folder: relative, no `..`, not through a link out.
fn inside(dir: &Path, rel: &str) -> Result<std::path::PathBuf> {
    let p = Path::new(rel);
    if rel.is_empty() || p.components().any(|c| !matches!(c, Component::Normal(_))) {
        return Err(format!("{MANIFEST}: {rel:?} points outside the folder").into());
    }
    let path = dir.join(p);
    let (root, real) = (
        std::fs::canonicalize(dir).map_err(|e| format!("{}: {e}", dir.display()))?,
        std::fs::canonicalize(&path).map_err(|e| format!("{rel}: {e}"))?,
    );
    if !real.starts_with(&root) {
        return Err(format!("{rel}: a link out of the folder ({})", real.display()).into());
    }
    Ok(path)
}

/// The sidecar of an item's file: the provenance every item writes (its `item` is the folder
/// it lies in), and the row count of its table when it has one.
fn check_sidecar(rel: &str, v: &Value, folder: &str, rows: Option<u64>) -> Result<()> {
    let bad = |why: &str| Err(format!("{rel}: {why}").into());
    if !v.is_object() {
        return bad("not a JSON object");
    }
    if v["generated_by"] != json!("cargo xtask reproduce") {
        return bad("generated_by is not \"cargo xtask reproduce\"");
    }
    if v["item"].as_str() != Some(folder) {
        return bad(&format!("item is {}, its folder is {folder:?}", v["item"]));
    }
    if !v["git_revision"].is_string() || !v["quick"].is_boolean() {
        return bad("git_revision (a string) or quick (a boolean) missing");
    }
    if !v["wall_time_s"].as_f64().is_some_and(|t| t >= 0.0) {
        return bad("wall_time_s is not a time");
    }
    if let (Some(want), Some(got)) = (rows, v.get("rows"))
        && got.as_u64() != Some(want)
    {
        return bad(&format!("rows is {got}, its table has {want}"));
    }
    Ok(())
}

/// Checks a reproduction folder (see the module's documentation): the manifest parses and lists
/// REPORT.md, every path stays inside the folder, every file has the recorded size and
/// SHA-256, every CSV parses with the recorded header, rows and cell kinds (no NaN), every JSON
/// sidecar has the provenance fields and its table's row count, every SVG is an XML document
/// with an `svg` root drawn for a slide (`svg_check`) and every PNG decodes.
pub fn verify(dir: &Path) -> Result<usize> {
    let text = std::fs::read_to_string(dir.join(MANIFEST)).map_err(|e| {
        format!(
            "{}: {e} (an interrupted reproduce leaves none)",
            dir.join(MANIFEST).display()
        )
    })?;
    let manifest: Value = serde_json::from_str(&text).map_err(|e| format!("{MANIFEST}: {e}"))?;
    let files = manifest["files"]
        .as_array()
        .ok_or(format!("{MANIFEST} has no file list"))?;
    if files.is_empty() {
        return Err(format!("{MANIFEST} lists no files").into());
    }
    let mut seen = BTreeMap::new();
    let mut rows_of = BTreeMap::new();
    for entry in files {
        let rel = entry["file"]
            .as_str()
            .ok_or(format!("{MANIFEST}: an entry without a file"))?;
        if seen.insert(rel.to_owned(), entry).is_some() {
            return Err(format!("{MANIFEST}: {rel} listed twice").into());
        }
    }
    if !seen.contains_key("REPORT.md") {
        return Err(format!("{MANIFEST} does not list REPORT.md").into());
    }
    for (rel, entry) in &seen {
        let path = inside(dir, rel)?;
        let bytes = std::fs::read(&path).map_err(|e| format!("{rel}: {e}"))?;
        if Some(bytes.len() as u64) != entry["bytes"].as_u64() {
            return Err(format!(
                "{rel}: {} bytes, the manifest has {}",
                bytes.len(),
                entry["bytes"]
            )
            .into());
        }
        if entry["sha256"].as_str() != Some(sha256_hex(&bytes).as_str()) {
            return Err(
                format!("{rel}: its SHA-256 is not the manifest's (the file changed)").into(),
            );
        }
        match Path::new(rel).extension().and_then(|e| e.to_str()) {
            Some("csv") => {
                let rec = read_written(&bytes).map_err(|e| format!("{rel}: {e}"))?;
                check_cells(rel, &rec, &entry["table"])?;
                rows_of.insert(
                    rel.trim_end_matches(".csv").to_owned(),
                    entry["table"]["rows"].as_u64(),
                );
            }
            Some("svg") => {
                let text = std::str::from_utf8(&bytes).map_err(|_| format!("{rel}: not UTF-8"))?;
                let doc = roxmltree::Document::parse(text).map_err(|e| format!("{rel}: {e}"))?;
                if doc.root_element().tag_name().name() != "svg" {
                    return Err(format!("{rel}: the root element is not <svg>").into());
                }
                crate::svg_check::check(rel, &doc)?;
            }
            Some("png") => {
                let mut reader = png::Decoder::new(std::io::Cursor::new(&bytes))
                    .read_info()
                    .map_err(|e| format!("{rel}: {e}"))?;
                let mut buf = vec![
                    0;
                    reader
                        .output_buffer_size()
                        .ok_or(format!("{rel}: too large"))?
                ];
                reader
                    .next_frame(&mut buf)
                    .map_err(|e| format!("{rel}: {e}"))?;
            }
            Some("md" | "html") => {
                std::str::from_utf8(&bytes).map_err(|_| format!("{rel}: not UTF-8"))?;
            }
            _ => {}
        }
    }
    for rel in seen.keys() {
        if let Some(stem) = rel.strip_suffix(".json") {
            let v: Value = serde_json::from_slice(&std::fs::read(dir.join(rel))?)
                .map_err(|e| format!("{rel}: {e}"))?;
            let folder = rel.split('/').next().unwrap_or_default();
            check_sidecar(rel, &v, folder, rows_of.get(stem).copied().flatten())?;
        }
    }
    Ok(seen.len())
}
