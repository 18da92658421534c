//! Lines and fields: the bytes as UTF-8 lines with their numbers, the delimiter detected, a
//! line split into cells.

use super::{Delimiter, TableError};

/// The text of the table as lines `(line number, text)`, comments and blank lines left out.
pub(super) fn lines(bytes: &[u8]) -> Result<Vec<(usize, &str)>, TableError> {
    if bytes.starts_with(&[0xFF, 0xFE]) || bytes.starts_with(&[0xFE, 0xFF]) {
        return Err(TableError::Utf16);
    }
    let bytes = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    let text = std::str::from_utf8(bytes).map_err(|e| {
        let head = &bytes[..e.valid_up_to()];
        let line = 1 + head.iter().filter(|&&b| b == b'\n').count();
        let start = head.iter().rposition(|&b| b == b'\n').map_or(0, |p| p + 1);
        TableError::NotUtf8 {
            line,
            column: e.valid_up_to() - start + 1,
        }
    })?;
    let mut out = Vec::new();
    let mut line = 0;
    let mut rest = text;
    while !rest.is_empty() {
        line += 1;
        let end = rest.find(['\n', '\r']).unwrap_or(rest.len());
        let this = &rest[..end];
        rest = &rest[end..];
        if let Some(r) = rest.strip_prefix("\r\n") {
            rest = r;
        } else if !rest.is_empty() {
            rest = &rest[1..];
        }
        let t = this.trim();
        if !t.is_empty() && !t.starts_with('#') {
            out.push((line, this));
        }
    }
    Ok(out)
}

pub(super) fn detect(first: &str, decimal_comma: bool) -> Delimiter {
    if first.contains('\t') {
        Delimiter::Tab
    } else if first.contains(';') {
        Delimiter::Semicolon
    } else if first.contains(',') && !decimal_comma {
        Delimiter::Comma
    } else {
        Delimiter::Whitespace
    }
}

/// Splits one line into cells (trimmed): a line without quotes at its delimiter, one with
/// quotes by the `csv` crate, which unquotes them.
pub(super) fn split(
    line_no: usize,
    line: &str,
    delimiter: Delimiter,
    reader: &mut csv::ReaderBuilder,
) -> Result<Vec<String>, TableError> {
    if !line.contains('"') {
        return Ok(if delimiter == Delimiter::Whitespace {
            line.split_whitespace().map(str::to_owned).collect()
        } else {
            line.split(delimiter.byte() as char)
                .map(|c| c.trim().to_owned())
                .collect()
        });
    }
    let joined;
    let text = if delimiter == Delimiter::Whitespace {
        joined = line.split_whitespace().collect::<Vec<_>>().join(" ");
        joined.as_str()
    } else {
        line
    };
    if text.bytes().filter(|&b| b == b'"').count() % 2 == 1 {
        return Err(TableError::Syntax {
            line: line_no,
            message: "a quoted field does not close on its line".into(),
        });
    }
    let mut r = reader.from_reader(text.as_bytes());
    let mut record = csv::StringRecord::new();
    match r.read_record(&mut record) {
        Ok(true) => {}
        Ok(false) => return Ok(vec![String::new()]),
        Err(e) => {
            return Err(TableError::Syntax {
                line: line_no,
                message: e.to_string(),
            });
        }
    }
    Ok(record.iter().map(|c| c.trim().to_owned()).collect())
}
