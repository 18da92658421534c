//! JSON sidecars.

use std::path::Path;

use serde_json::Value;

use crate::write_atomic;

/// `value` as pretty-printed JSON with a final newline: the text of every sidecar and result.
/// A negative zero is written as `0.0` (a sign on a zero, such as an entropy of `−0 · ln 1`,
/// means nothing and reads as a negative value to the eye).
pub fn json_text(value: &Value) -> String {
    let mut value = value.clone();
    unsign_zeros(&mut value);
    let mut text = serde_json::to_string_pretty(&value).expect("a JSON value always serialises");
    text.push('\n');
    text
}

/// Replaces every `-0.0` in `value` by `0.0`.
fn unsign_zeros(value: &mut Value) {
    match value {
        Value::Number(n) if n.as_f64().is_some_and(|v| v == 0.0 && v.is_sign_negative()) => {
            *value = Value::from(0.0);
        }
        Value::Array(items) => items.iter_mut().for_each(unsign_zeros),
        Value::Object(map) => map.values_mut().for_each(unsign_zeros),
        _ => {}
    }
}

/// Writes `value` as [`json_text`], atomically.
pub fn write_json(path: &Path, value: &Value) -> Result<(), String> {
    write_atomic(path, json_text(value).as_bytes())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn negative_zeros_are_written_as_zeros() {
        let v =
            serde_json::json!({"entr": -0.0, "nested": [1.5, -0.0, {"x": -0.0}], "n": -3, "z": 0});
        let text = json_text(&v);
        assert!(!text.contains("-0"), "{text}");
        assert!(
            text.contains("\"entr\": 0.0")
                && text.contains("\"n\": -3")
                && text.contains("\"z\": 0")
        );
    }
}
