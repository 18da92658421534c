//! JSON sidecars.

use std::path::Path;

use serde_json::Value;

use crate::write_atomic;

/// Writes `value` as pretty-printed JSON with a final newline, atomically.
pub fn write_json(path: &Path, value: &Value) -> Result<(), String> {
    let mut text = serde_json::to_string_pretty(value).map_err(|e| e.to_string())?;
    text.push('\n');
    write_atomic(path, text.as_bytes())
}
