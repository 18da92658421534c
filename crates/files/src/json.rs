//! JSON sidecars.

use std::path::Path;

use serde_json::Value;

use crate::write_atomic;

/// `value` as pretty-printed JSON with a final newline: the text of every sidecar.
pub fn json_text(value: &Value) -> String {
    let mut text = serde_json::to_string_pretty(value).expect("a JSON value always serialises");
    text.push('\n');
    text
}

/// Writes `value` as [`json_text`], atomically.
pub fn write_json(path: &Path, value: &Value) -> Result<(), String> {
    write_atomic(path, json_text(value).as_bytes())
}
