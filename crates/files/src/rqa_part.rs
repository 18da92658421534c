//! The part file of a split RQA ([`roadchaos_rqa::Partial`]): compact, versioned and sealed by
//! a digest of its whole content.
//!
//! ```text
//! roadchaos-rqa-part 4\n                     the format and its version
//! {"...": ..., "layout": {...}, "payload": {...}}\n   one line of JSON: the caller's fields,
//!                                            the part's layout, the payload's sizes
//! <payload, deflated>                        the part's numbers (below)
//! <32 bytes>                                 SHA-256 of every byte before it
//! ```
//!
//! The payload is a sequence of unsigned LEB128 varints (signed ones zigzag-encoded): ε as its
//! 64 bits; each histogram as its length and its non-zero entries (gap to the previous index,
//! value); the per-diagonal counts as the range that holds their non-zero entries, each entry
//! the difference from the one before (of an auto-recurrence part only the upper triangle's
//! diagonals, the lower ones being their mirror); the diagonal segments and the column
//! segments, each field the difference from the previous segment's. Neighbouring entries are
//! alike, so the differences are small and deflate well: a part takes a few bytes per open
//! segment instead of the ~85 of JSON text.
//!
//! Reading checks the first line, the digest, every size against the bytes that are there
//! (no allocation beyond what the file can fill) and that every varint ends; what the numbers
//! mean is checked by the merge ([`roadchaos_rqa::PartMerger`]).

use std::io::{BufRead, Read, Write};

use flate2::Compression;
use flate2::read::DeflateDecoder;
use flate2::write::DeflateEncoder;
use roadchaos_rqa::{ColumnSegment, Histograms, Partial, Segment};
use serde_json::{Map, Value, json};
use sha2::{Digest, Sha256};

/// The first line of a part file: the format and its version.
pub const RQA_PART_FORMAT: &str = "roadchaos-rqa-part 4";

/// The longest header line read (the caller's fields are settings and inputs, a few kB).
const MAX_HEADER: u64 = 1 << 20;

/// Why a part file cannot be read.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum PartFileError {
    /// The file does not start with [`RQA_PART_FORMAT`].
    #[error("not a part of roadchaos rqa ({RQA_PART_FORMAT})")]
    NotAPart,
    /// The content does not match the digest it ends with.
    #[error("its content does not match its digest (edited or damaged): compute the part again")]
    Digest,
    /// The file is cut short or its numbers do not decode.
    #[error("damaged: {0}")]
    Damaged(String),
    /// Reading failed.
    #[error("{0}")]
    Io(String),
}

/// The part file of `partial`, with `header` (the caller's fields: settings, inputs, program)
/// on its JSON line beside the part's layout.
pub fn rqa_part_bytes(header: Map<String, Value>, partial: &Partial) -> Vec<u8> {
    let payload = payload(partial);
    let mut deflated = DeflateEncoder::new(Vec::new(), Compression::default());
    deflated
        .write_all(&payload)
        .expect("writing to memory cannot fail");
    let deflated = deflated.finish().expect("writing to memory cannot fail");
    let mut line = header;
    line.insert("layout".into(), layout(partial));
    line.insert(
        "payload".into(),
        json!({ "bytes": payload.len(), "deflated": deflated.len() }),
    );
    let mut out = format!("{RQA_PART_FORMAT}\n{}\n", Value::Object(line)).into_bytes();
    out.extend_from_slice(&deflated);
    let digest = Sha256::digest(&out);
    out.extend_from_slice(&digest);
    out
}

/// The header of a part file (its JSON line), read without the rest: what a folder's parts
/// are, before any is read whole.
/// The header is a JSON object (`Value::Object`).
pub fn read_rqa_part_header(reader: impl BufRead) -> Result<Value, PartFileError> {
    let mut reader = reader.take(RQA_PART_FORMAT.len() as u64 + 1 + MAX_HEADER);
    let mut first = String::new();
    let mut line = String::new();
    let io = |e: std::io::Error| PartFileError::Io(e.to_string());
    reader
        .read_line(&mut first)
        .map_err(|_| PartFileError::NotAPart)?;
    if first != format!("{RQA_PART_FORMAT}\n") {
        return Err(PartFileError::NotAPart);
    }
    reader.read_line(&mut line).map_err(io)?;
    match serde_json::from_str(&line) {
        Ok(Value::Object(map)) if line.ends_with('\n') => Ok(Value::Object(map)),
        _ => Err(PartFileError::Damaged("its header is not readable".into())),
    }
}

/// The bytes [`read_rqa_part`] needs for the part file with this header: the file, its
/// inflated payload and the part decoded from it (its lists of `O(N)` and at most a record per
/// 5 or 7 bytes of payload, of 40 or 56 bytes). A header without sizes gives 0 (the read refuses it).
pub fn rqa_part_memory(header: &Value) -> u64 {
    let get = |v: &Value| v.as_u64().unwrap_or(0);
    let (inflated, deflated) = (
        get(&header["payload"]["bytes"]),
        get(&header["payload"]["deflated"]),
    );
    let (rows, cols) = (
        get(&header["layout"]["rows"]),
        get(&header["layout"]["cols"]),
    );
    let lists = 8u64.saturating_mul(3 * (rows.max(cols) + 1) + rows + cols);
    deflated
        .saturating_add(inflated.saturating_mul(9))
        .saturating_add(lists)
}

/// The header and the part of a part file's bytes.
pub fn read_rqa_part(bytes: &[u8]) -> Result<(Value, Partial), PartFileError> {
    let head = read_rqa_part_header(bytes)?;
    let damaged = |why: &str| PartFileError::Damaged(why.into());
    let Some(sealed) = bytes.len().checked_sub(32) else {
        return Err(damaged("cut short"));
    };
    if Sha256::digest(&bytes[..sealed])[..] != bytes[sealed..] {
        return Err(PartFileError::Digest);
    }
    let start = RQA_PART_FORMAT.len() + 1 + head_len(bytes)?;
    let size = |key: &str| head["payload"][key].as_u64().map(|v| v as usize);
    let (Some(inflated), Some(deflated)) = (size("bytes"), size("deflated")) else {
        return Err(damaged("its payload's sizes are not readable"));
    };
    if start + deflated != sealed {
        return Err(damaged("its payload is not as long as its header says"));
    }
    // deflate expands at most ~1032 : 1; a size beyond that cannot be this payload's
    if inflated / 1032 > deflated + 1 {
        return Err(damaged("its payload's size is impossible"));
    }
    let mut payload = Vec::with_capacity(inflated);
    DeflateDecoder::new(&bytes[start..sealed])
        .take(inflated as u64 + 1)
        .read_to_end(&mut payload)
        .map_err(|e| PartFileError::Damaged(format!("its payload does not inflate: {e}")))?;
    if payload.len() != inflated {
        return Err(damaged("its payload is not as long as its header says"));
    }
    let partial = decode(&head["layout"], &payload)?;
    Ok((head, partial))
}

/// The length of the header line, its newline included.
fn head_len(bytes: &[u8]) -> Result<usize, PartFileError> {
    bytes[RQA_PART_FORMAT.len() + 1..]
        .iter()
        .position(|&b| b == b'\n')
        .map(|at| at + 1)
        .ok_or_else(|| PartFileError::Damaged("cut short".into()))
}

fn layout(p: &Partial) -> Value {
    json!({
        "part": p.part,
        "parts": p.parts,
        "rows": p.rows,
        "cols": p.cols,
        "symmetric": p.symmetric,
        "norm": p.norm,
        "conventions": p.conventions,
        "columns": [p.columns.0, p.columns.1],
    })
}

/// The payload of `p`: see the module documentation.
fn payload(p: &Partial) -> Vec<u8> {
    let mut w = Writer(Vec::new());
    w.0.extend_from_slice(&p.epsilon.to_bits().to_le_bytes());
    for h in [
        &p.histograms.diagonal,
        &p.histograms.vertical,
        &p.histograms.white,
    ] {
        w.put(h.len() as u64);
        let nonzero: Vec<(usize, u64)> = h
            .iter()
            .enumerate()
            .filter(|(_, v)| **v > 0)
            .map(|(i, v)| (i, *v))
            .collect();
        w.put(nonzero.len() as u64);
        let mut at = 0;
        for (i, v) in nonzero {
            w.put((i - at) as u64);
            w.put(v);
            at = i;
        }
    }
    let counts = &p.diagonal_counts;
    let middle = p.rows.saturating_sub(1).min(counts.len());
    let mirrored = p.symmetric
        && p.rows == p.cols
        && (1..=middle).all(|k| counts.get(middle + k) == Some(&counts[middle - k]));
    let from = if mirrored { middle } else { 0 };
    let first = counts[from..]
        .iter()
        .position(|&c| c > 0)
        .map_or(from, |f| f + from);
    let last = counts
        .iter()
        .rposition(|&c| c > 0)
        .map_or(first, |l| l + 1)
        .max(first);
    w.put(counts.len() as u64);
    w.put(u64::from(mirrored));
    w.put(first as u64);
    w.put((last - first) as u64);
    let mut previous = 0i128;
    for &c in &counts[first..last] {
        w.signed(i128::from(c) - previous);
        previous = i128::from(c);
    }
    w.put(p.segments.len() as u64);
    let mut prev = [0i128; 5];
    for s in &p.segments {
        w.deltas(&mut prev, [s.diagonal, s.start, s.len, s.head, s.tail]);
    }
    w.put(p.column_segments.len() as u64);
    let mut prev = [0i128; 7];
    for s in &p.column_segments {
        let fields = [s.column, s.start, s.len, s.lead, s.head, s.tail, s.trail];
        w.deltas(&mut prev, fields);
    }
    w.0
}

/// The part of a payload, with the layout of its header.
fn decode(layout: &Value, payload: &[u8]) -> Result<Partial, PartFileError> {
    let bad = || PartFileError::Damaged("its layout is not readable".into());
    let size = |key: &str| layout[key].as_u64().map(|v| v as usize).ok_or_else(bad);
    let columns = match layout["columns"].as_array().map(Vec::as_slice) {
        Some([a, b]) => (
            a.as_u64().ok_or_else(bad)? as usize,
            b.as_u64().ok_or_else(bad)? as usize,
        ),
        _ => return Err(bad()),
    };
    let (rows, cols) = (size("rows")?, size("cols")?);
    if rows == 0 || cols == 0 || rows.max(cols) > roadchaos_rqa::MAX_POINTS {
        return Err(bad());
    }
    let mut r = Reader(payload);
    let epsilon = f64::from_bits(u64::from_le_bytes(r.bytes(8)?.try_into().expect("8 bytes")));
    let mut lists = Vec::new();
    for _ in 0..3 {
        let len = r.size()?;
        if len != rows.max(cols) + 1 {
            return Err(damaged());
        }
        let mut h = vec![0u64; len];
        let mut at = 0usize;
        for _ in 0..r.count(2)? {
            at = at
                .checked_add(r.size()?)
                .filter(|&i| i < len)
                .ok_or_else(damaged)?;
            h[at] = r.get()?;
        }
        lists.push(h);
    }
    let len = r.size()?;
    let mirrored = r.get()? == 1;
    let (first, stored) = (r.size()?, r.size()?);
    if len != rows + cols - 1 {
        return Err(damaged());
    }
    let mut counts = vec![0u64; len];
    let last = first
        .checked_add(stored)
        .filter(|&l| l <= len)
        .ok_or_else(damaged)?;
    let mut value = 0i128;
    for c in &mut counts[first..last] {
        value += r.signed()?;
        *c = u64::try_from(value).map_err(|_| damaged())?;
    }
    let middle = rows - 1;
    if mirrored {
        if first < middle || rows != cols {
            return Err(damaged());
        }
        for k in 1..=middle {
            counts[middle - k] = counts[middle + k];
        }
    }
    let mut prev = [0i128; 5];
    let segments = (0..r.count(5)?)
        .map(|_| {
            let [diagonal, start, len, head, tail] = r.deltas(&mut prev)?;
            Ok(Segment {
                diagonal,
                start,
                len,
                head,
                tail,
            })
        })
        .collect::<Result<_, PartFileError>>()?;
    let mut prev = [0i128; 7];
    let column_segments = (0..r.count(7)?)
        .map(|_| {
            let [column, start, len, lead, head, tail, trail] = r.deltas(&mut prev)?;
            Ok(ColumnSegment {
                column,
                start,
                len,
                lead,
                head,
                tail,
                trail,
            })
        })
        .collect::<Result<_, PartFileError>>()?;
    if !r.0.is_empty() {
        return Err(PartFileError::Damaged(
            "its payload goes on past its last segment".into(),
        ));
    }
    let [diagonal, vertical, white] = <[Vec<u64>; 3]>::try_from(lists).expect("three lists");
    Ok(Partial {
        part: size("part")?,
        parts: size("parts")?,
        rows,
        cols,
        symmetric: layout["symmetric"].as_bool().ok_or_else(bad)?,
        norm: serde_json::from_value(layout["norm"].clone()).map_err(|_| bad())?,
        epsilon,
        conventions: serde_json::from_value(layout["conventions"].clone()).map_err(|_| bad())?,
        columns,
        histograms: Histograms {
            diagonal,
            vertical,
            white,
            loi_line: false,
        },
        diagonal_counts: counts,
        segments,
        column_segments,
    })
}

/// LEB128 varints into a buffer.
struct Writer(Vec<u8>);

impl Writer {
    fn put(&mut self, v: u64) {
        self.wide(u128::from(v));
    }

    fn wide(&mut self, mut v: u128) {
        while v >= 0x80 {
            self.0.push((v as u8) | 0x80);
            v >>= 7;
        }
        self.0.push(v as u8);
    }

    /// Zigzag: 0, −1, 1, −2, … as 0, 1, 2, 3, … (a difference of two 64-bit values takes 65
    /// bits).
    fn signed(&mut self, v: i128) {
        self.wide(((v << 1) ^ (v >> 127)) as u128);
    }

    /// Each field as its difference from the previous record's.
    fn deltas<const N: usize>(&mut self, prev: &mut [i128; N], fields: [usize; N]) {
        for (p, f) in prev.iter_mut().zip(fields) {
            self.signed(f as i128 - *p);
            *p = f as i128;
        }
    }
}

/// LEB128 varints out of a payload, every read checked against the bytes left.
struct Reader<'a>(&'a [u8]);

/// A payload that does not decode.
fn damaged() -> PartFileError {
    PartFileError::Damaged("its payload does not decode".into())
}

impl Reader<'_> {
    fn bytes(&mut self, n: usize) -> Result<&[u8], PartFileError> {
        if self.0.len() < n {
            return Err(damaged());
        }
        let (head, rest) = self.0.split_at(n);
        self.0 = rest;
        Ok(head)
    }

    fn get(&mut self) -> Result<u64, PartFileError> {
        u64::try_from(self.wide()?).map_err(|_| damaged())
    }

    /// A varint of up to 70 bits (zigzagged differences of 64-bit values take 65).
    fn wide(&mut self) -> Result<u128, PartFileError> {
        let mut v = 0u128;
        for shift in (0..70).step_by(7) {
            let (&b, rest) = self.0.split_first().ok_or_else(damaged)?;
            self.0 = rest;
            v |= u128::from(b & 0x7f) << shift;
            if b & 0x80 == 0 {
                return Ok(v);
            }
        }
        Err(damaged())
    }

    fn size(&mut self) -> Result<usize, PartFileError> {
        usize::try_from(self.get()?).map_err(|_| damaged())
    }

    fn signed(&mut self) -> Result<i128, PartFileError> {
        let v = self.wide()?;
        Ok(((v >> 1) as i128) ^ -((v & 1) as i128))
    }

    /// A count of records of `fields` varints each (a byte each at least).
    fn count(&mut self, fields: usize) -> Result<usize, PartFileError> {
        let n = self.size()?;
        if n > self.0.len() / fields {
            return Err(damaged());
        }
        Ok(n)
    }

    fn deltas<const N: usize>(
        &mut self,
        prev: &mut [i128; N],
    ) -> Result<[usize; N], PartFileError> {
        let mut out = [0usize; N];
        for (p, o) in prev.iter_mut().zip(&mut out) {
            *p += self.signed()?;
            *o = usize::try_from(*p).map_err(|_| damaged())?;
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use roadchaos_rqa::{Norm, Points, Profile, Settings, partial_cross_rqa, partial_rqa};

    fn logistic(n: usize, x0: f64) -> Vec<f64> {
        std::iter::successors(Some(x0), |x| Some(4.0 * x * (1.0 - x)))
            .take(n)
            .collect()
    }

    fn parts(n: usize, eps: f64, parts: usize, cross: bool) -> Vec<Partial> {
        let x = Points::delay_embedding(&logistic(n, 0.3), 2, 1).unwrap();
        let y = Points::delay_embedding(&logistic(n + 40, 0.71), 2, 1).unwrap();
        let s = Settings::new(Norm::Euclidean, eps, Profile::Pyunicorn);
        (0..parts)
            .map(|p| match cross {
                true => partial_cross_rqa(&x, &y, &s, p, parts).unwrap(),
                false => partial_rqa(&x, &s, p, parts).unwrap(),
            })
            .collect()
    }

    fn header() -> Map<String, Value> {
        let mut m = Map::new();
        m.insert("settings".into(), json!({"eps": 0.1}));
        m
    }

    /// Reseals edited bytes with a fresh digest, as a deliberate forger would.
    fn resealed(mut bytes: Vec<u8>) -> Vec<u8> {
        bytes.truncate(bytes.len() - 32);
        let digest = Sha256::digest(&bytes);
        bytes.extend_from_slice(&digest);
        bytes
    }

    #[test]
    fn parts_read_back_as_written() {
        for (eps, cross) in [(0.05, false), (0.3, false), (1e-9, false), (0.1, true)] {
            for p in parts(700, eps, 5, cross) {
                let bytes = rqa_part_bytes(header(), &p);
                let (head, back) = read_rqa_part(&bytes).unwrap();
                assert_eq!(back, p, "ε = {eps}, cross {cross}");
                assert_eq!(head["settings"], json!({"eps": 0.1}));
                assert_eq!(read_rqa_part_header(&bytes[..]).unwrap(), head);
            }
        }
        // any part round-trips, whatever the merge would say of it
        let mut odd = parts(300, 0.1, 3, false).remove(1);
        odd.diagonal_counts[3] = u64::MAX;
        odd.histograms.white[7] = u64::MAX;
        odd.segments[0].tail = usize::MAX;
        let (_, back) = read_rqa_part(&rqa_part_bytes(header(), &odd)).unwrap();
        assert_eq!(back, odd);
    }

    /// A twentieth of the JSON text at most: the segments cost a few bytes each.
    #[test]
    fn parts_are_compact() {
        let split = parts(6000, 0.05, 8, false);
        let json: usize = split
            .iter()
            .map(|p| serde_json::to_vec(p).unwrap().len())
            .sum();
        let compact: usize = split
            .iter()
            .map(|p| rqa_part_bytes(header(), p).len())
            .sum();
        let segments: usize = split
            .iter()
            .map(|p| p.segments.len() + p.column_segments.len())
            .sum();
        assert!(compact * 20 < json, "{compact} bytes against JSON's {json}");
        assert!(
            compact < 6 * segments,
            "{compact} bytes for {segments} segments"
        );
    }

    #[test]
    fn damaged_files_are_refused() {
        let p = &parts(300, 0.1, 3, false)[1];
        let bytes = rqa_part_bytes(header(), p);
        let mut flipped = bytes.clone();
        let at = bytes.len() - 40;
        flipped[at] ^= 1;
        assert_eq!(read_rqa_part(&flipped).unwrap_err(), PartFileError::Digest);
        assert!(read_rqa_part(&bytes[..bytes.len() - 1]).is_err());
        assert!(read_rqa_part(&bytes[..30]).is_err());
        assert_eq!(
            read_rqa_part(b"roadchaos-rqa-part 3\n{}").unwrap_err(),
            PartFileError::NotAPart
        );
        assert_eq!(
            read_rqa_part_header(&b"{\"format\": 1}"[..]).unwrap_err(),
            PartFileError::NotAPart
        );
        // a forged header claiming an impossible payload size
        let text = String::from_utf8_lossy(&bytes).into_owned();
        let forged = text.replacen("\"bytes\":", "\"bytes\":9", 1).into_bytes();
        assert!(matches!(
            read_rqa_part(&resealed(forged)),
            Err(PartFileError::Damaged(_))
        ));
    }

    proptest! {
        /// Edited and resealed bytes never panic: they read as a part or as an error.
        #[test]
        fn edited_parts_never_panic(edits in prop::collection::vec((any::<usize>(), any::<u8>()), 1..8)) {
            let p = &parts(200, 0.1, 2, false)[1];
            let mut bytes = rqa_part_bytes(header(), p);
            let n = bytes.len() - 32;
            for (at, b) in edits {
                bytes[at % n] = b;
            }
            let _ = read_rqa_part(&resealed(bytes));
        }

        /// Edited payloads never panic either (what a forger who deflates again can give).
        #[test]
        fn edited_payloads_never_panic(edits in prop::collection::vec((any::<usize>(), any::<u8>()), 1..8)) {
            let p = &parts(200, 0.1, 2, false)[1];
            let mut bytes = payload(p);
            let n = bytes.len();
            for (at, b) in edits {
                bytes[at % n] = b;
            }
            let _ = decode(&layout(p), &bytes);
        }
    }
}
