//! One cell: a missing-value token, a number (decimal point or comma), an integer literal.

/// Missing-value tokens, compared without case.
const MISSING: &[&str] = &[
    "", "na", "n/a", "nan", "-nan", "+nan", "null", "none", "nil", "missing", "?", "-", ".",
];

pub(super) fn is_missing(cell: &str) -> bool {
    MISSING.iter().any(|m| cell.eq_ignore_ascii_case(m))
}

/// A number as the reader accepts it: Rust's float syntax, finite.
pub(super) fn number(cell: &str, decimal_comma: bool) -> Option<f64> {
    let v = if decimal_comma {
        cell.replace(',', ".").parse::<f64>().ok()?
    } else {
        cell.parse::<f64>().ok()?
    };
    v.is_finite().then_some(v)
}

pub(super) fn looks_numeric(cell: &str, decimal_comma: bool) -> bool {
    let c = cell.trim();
    if decimal_comma {
        c.replace(',', ".").parse::<f64>().is_ok()
    } else {
        c.parse::<f64>().is_ok()
    }
}

pub(super) fn integer_literal(cell: &str) -> bool {
    let c = cell.strip_prefix(['-', '+']).unwrap_or(cell);
    !c.is_empty() && c.bytes().all(|b| b.is_ascii_digit())
}
