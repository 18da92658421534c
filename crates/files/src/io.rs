//! Files: atomic writes and numeric tables.

use std::fs;
use std::io::Write as _;
use std::path::{Path, PathBuf};

/// Writes `contents` to `path` atomically: a temporary file in the same folder, synced, then
/// renamed over the target, so readers see the old file or the new one and an interrupted run
/// leaves no half-written file (at most a hidden `.tmp` one).
pub fn write_atomic(path: &Path, contents: &[u8]) -> Result<(), String> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let name = path
        .file_name()
        .ok_or_else(|| format!("not a file path: {}", path.display()))?;
    let tmp: PathBuf = dir.join(format!(
        ".{}.{}.tmp",
        name.to_string_lossy(),
        std::process::id()
    ));
    let result = (|| {
        let mut f = fs::File::create(&tmp)?;
        f.write_all(contents)?;
        f.sync_all()?;
        fs::rename(&tmp, path)
    })();
    result.map_err(|e| {
        let _ = fs::remove_file(&tmp);
        format!("cannot write {}: {e}", path.display())
    })
}

/// A numeric table: optional column names and the columns.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// Names from a header line, if the file had one.
    pub names: Option<Vec<String>>,
    /// The columns, each as long as the table.
    pub columns: Vec<Vec<f64>>,
}

/// Reads a table of numbers: fields separated by commas, semicolons, tabs or spaces; lines
/// starting with `#` and empty lines skipped; a first line with a non-numeric field is a header.
/// Every row must have the same number of fields.
pub fn read_table(text: &str) -> Result<Table, String> {
    let split = |line: &str| -> Vec<String> {
        line.split(|c: char| c == ',' || c == ';' || c.is_whitespace())
            .filter(|f| !f.is_empty())
            .map(str::to_owned)
            .collect()
    };
    let mut names = None;
    let mut columns: Vec<Vec<f64>> = Vec::new();
    let mut width = None;
    for (lineno, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let fields = split(line);
        let parsed: Result<Vec<f64>, _> = fields.iter().map(|f| f.parse::<f64>()).collect();
        match parsed {
            Err(_) if width.is_none() && names.is_none() => {
                width = Some(fields.len());
                columns = vec![Vec::new(); fields.len()];
                names = Some(fields);
            }
            Err(_) => return Err(format!("line {}: not a number in {line:?}", lineno + 1)),
            Ok(values) => {
                let w = *width.get_or_insert_with(|| {
                    columns = vec![Vec::new(); values.len()];
                    values.len()
                });
                if values.len() != w {
                    return Err(format!(
                        "line {}: {} fields, expected {w}",
                        lineno + 1,
                        values.len()
                    ));
                }
                for (c, v) in columns.iter_mut().zip(values) {
                    c.push(v);
                }
            }
        }
    }
    if columns.first().is_none_or(Vec::is_empty) {
        return Err("no data rows".into());
    }
    Ok(Table { names, columns })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tables_with_and_without_header() {
        let t = read_table("# comment\nt, y\n0, 1.5\n1, 2.5\n").unwrap();
        assert_eq!(t.names, Some(vec!["t".to_string(), "y".to_string()]));
        assert_eq!(t.columns, vec![vec![0.0, 1.0], vec![1.5, 2.5]]);
        let t = read_table("1 2\n3 4\n").unwrap();
        assert_eq!(t.names, None);
        assert_eq!(t.columns[1], vec![2.0, 4.0]);
        assert!(read_table("1 2\n3\n").unwrap_err().contains("line 2"));
        assert!(
            read_table("a b\n1 x\n")
                .unwrap_err()
                .contains("not a number")
        );
        assert!(read_table("a b\n").is_err());
    }

    #[test]
    fn atomic_write_replaces_and_leaves_no_temp() {
        let dir = std::env::temp_dir().join(format!("roadchaos-cli-io-{}", std::process::id()));
        let path = dir.join("out.txt");
        write_atomic(&path, b"one").unwrap();
        write_atomic(&path, b"two").unwrap();
        assert_eq!(fs::read_to_string(&path).unwrap(), "two");
        let leftovers = fs::read_dir(&dir)
            .unwrap()
            .filter(|e| {
                e.as_ref()
                    .unwrap()
                    .file_name()
                    .to_string_lossy()
                    .ends_with(".tmp")
            })
            .count();
        assert_eq!(leftovers, 0);
        let _ = fs::remove_dir_all(dir);
    }
}
