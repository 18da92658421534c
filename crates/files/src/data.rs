//! Input data in the forms researchers keep it: text tables, NumPy `.npy` arrays, and either of
//! them gzip-compressed. The form is recognised by the bytes themselves (the gzip magic
//! `1f 8b`, NumPy's magic `\x93NUMPY`), not by the file name, so standard input works too.

use std::io::Read;

use npyz::{DType, NpyFile, TypeChar};

use crate::read::{ReadOptions, Table, TableError, read_table};

/// The gzip magic number (RFC 1952, section 2.3.1).
const GZIP_MAGIC: [u8; 2] = [0x1f, 0x8b];
/// The magic string that opens every `.npy` file (NumPy's format specification, version 1-3).
const NPY_MAGIC: &[u8] = b"\x93NUMPY";
/// Integers beyond ±2^53 have no exact `f64`; they are refused rather than rounded.
const EXACT_INTEGER_LIMIT: u128 = 1 << 53;

/// Reads the numbers of `bytes`: a text table through [`read_table`], a NumPy `.npy` array
/// (1-D: one column; 2-D of shape `(n, k)`: `k` columns, C or Fortran order; float, integer or
/// unsigned dtypes of any size and byte order), or either of them gzip-compressed (several gzip
/// members are read one after the other, as `gzip -d` does).
///
/// [`ReadOptions::skip`] and [`ReadOptions::limit`] count rows of an array as they count data
/// rows of a table; the delimiter and the decimal comma concern text only, and setting them for
/// an array is refused ([`TableError::TextOption`]). An array's [`Table::lines`] are its row
/// numbers counted from 1; its elements must be finite ([`TableError::ArrayNonFinite`] names
/// the first one that is not, by its NumPy index).
///
/// ```
/// use roadchaos_files::{ReadOptions, read_data};
/// // A 1-D little-endian float64 array [0.5, 1.5, 2.5], as numpy.save writes it.
/// let header = "{'descr': '<f8', 'fortran_order': False, 'shape': (3,), }";
/// let mut npy = b"\x93NUMPY\x01\x00".to_vec();
/// let pad = 64 - (10 + header.len() + 1) % 64;
/// let len = (header.len() + pad + 1) as u16;
/// npy.extend(len.to_le_bytes());
/// npy.extend(header.bytes());
/// npy.extend(std::iter::repeat_n(b' ', pad));
/// npy.push(b'\n');
/// for v in [0.5f64, 1.5, 2.5] {
///     npy.extend(v.to_le_bytes());
/// }
/// let table = read_data(&npy, &ReadOptions::default()).unwrap();
/// assert_eq!(table.columns, vec![vec![0.5, 1.5, 2.5]]);
/// assert_eq!(table.lines, vec![1, 2, 3]);
/// ```
pub fn read_data(bytes: &[u8], options: &ReadOptions) -> Result<Table, TableError> {
    if bytes.starts_with(&GZIP_MAGIC) {
        let mut inflated = Vec::new();
        flate2::read::MultiGzDecoder::new(bytes)
            .read_to_end(&mut inflated)
            .map_err(|e| TableError::Gzip {
                message: e.to_string(),
            })?;
        return read_plain(&inflated, options);
    }
    read_plain(bytes, options)
}

fn read_plain(bytes: &[u8], options: &ReadOptions) -> Result<Table, TableError> {
    if bytes.starts_with(NPY_MAGIC) {
        read_npy(bytes, options)
    } else {
        read_table(bytes, options)
    }
}

/// The columns of a 1-D or 2-D `.npy` array.
fn read_npy(bytes: &[u8], options: &ReadOptions) -> Result<Table, TableError> {
    if options.delimiter.is_some() {
        return Err(TableError::TextOption {
            option: "a delimiter",
        });
    }
    if options.decimal_comma {
        return Err(TableError::TextOption {
            option: "the decimal comma",
        });
    }
    let npy = NpyFile::new(bytes).map_err(npy_error)?;
    let shape = npy.shape().to_vec();
    let (rows, width) = match shape[..] {
        [n] => (n, 1),
        [n, k] if k > 0 => (n, k),
        _ => return Err(TableError::ArrayShape { shape }),
    };
    let (rows, width) = (to_usize(rows)?, to_usize(width)?);
    let fortran = matches!(npy.order(), npyz::Order::Fortran);
    let position = |k: usize| {
        let (r, c) = if fortran {
            (k % rows, k / rows)
        } else {
            (k / width, k % width)
        };
        if shape.len() == 1 {
            format!("[{r}]")
        } else {
            format!("[{r}, {c}]")
        }
    };
    let values = array_values(npy, &position)?;
    let first = options.skip.min(rows);
    let last = options
        .limit
        .map_or(rows, |l| first.saturating_add(l).min(rows));
    if first == last {
        return Err(TableError::NoData {
            after: if options.skip > 0 {
                format!(" after skipping {}", options.skip)
            } else {
                String::new()
            },
        });
    }
    let element = |r: usize, c: usize| if fortran { c * rows + r } else { r * width + c };
    let mut columns = vec![Vec::with_capacity(last - first); width];
    for r in first..last {
        for (c, column) in columns.iter_mut().enumerate() {
            let k = element(r, c);
            let v = values[k];
            if !v.is_finite() {
                return Err(TableError::ArrayNonFinite {
                    index: position(k),
                    value: v.to_string(),
                });
            }
            column.push(v);
        }
    }
    Ok(Table {
        names: None,
        columns,
        lines: (first + 1..=last).collect(),
    })
}

fn npy_error(e: std::io::Error) -> TableError {
    TableError::Npy {
        message: e.to_string(),
    }
}

fn to_usize(n: u64) -> Result<usize, TableError> {
    usize::try_from(n).map_err(|_| TableError::Npy {
        message: format!("{n} elements along one axis do not fit in memory"),
    })
}

/// Every element of the array as `f64`, in file order: floats as they are (`f4` widened
/// exactly), integers of up to 32 bits exactly, 64-bit integers when they are exact in `f64`
/// (|v| ≤ 2^53; `position` names the first that is not).
fn array_values(
    npy: NpyFile<&[u8]>,
    position: &dyn Fn(usize) -> String,
) -> Result<Vec<f64>, TableError> {
    let dtype = npy.dtype();
    let DType::Plain(ts) = &dtype else {
        return Err(TableError::ArrayDtype {
            dtype: dtype.descr(),
        });
    };
    match (ts.type_char(), ts.size_field()) {
        (TypeChar::Float, 8) => widened::<f64>(npy),
        (TypeChar::Float, 4) => widened::<f32>(npy),
        (TypeChar::Int, 4) => widened::<i32>(npy),
        (TypeChar::Int, 2) => widened::<i16>(npy),
        (TypeChar::Int, 1) => widened::<i8>(npy),
        (TypeChar::Uint, 4) => widened::<u32>(npy),
        (TypeChar::Uint, 2) => widened::<u16>(npy),
        (TypeChar::Uint, 1) => widened::<u8>(npy),
        (TypeChar::Int, 8) => checked::<i64>(npy, position),
        (TypeChar::Uint, 8) => checked::<u64>(npy, position),
        _ => Err(TableError::ArrayDtype {
            dtype: dtype.descr(),
        }),
    }
}

/// Elements of a type every value of which is an `f64`.
fn widened<T: npyz::Deserialize + Into<f64>>(npy: NpyFile<&[u8]>) -> Result<Vec<f64>, TableError> {
    Ok(npy
        .into_vec::<T>()
        .map_err(npy_error)?
        .into_iter()
        .map(Into::into)
        .collect())
}

/// 64-bit integer elements, refused beyond ±2^53 rather than rounded.
fn checked<T: npyz::Deserialize + Into<i128>>(
    npy: NpyFile<&[u8]>,
    position: &dyn Fn(usize) -> String,
) -> Result<Vec<f64>, TableError> {
    npy.into_vec::<T>()
        .map_err(npy_error)?
        .into_iter()
        .enumerate()
        .map(|(k, x)| {
            let x: i128 = x.into();
            if x.unsigned_abs() <= EXACT_INTEGER_LIMIT {
                // exact: |x| ≤ 2^53
                #[allow(clippy::cast_precision_loss)]
                Ok(x as f64)
            } else {
                Err(TableError::ArrayInexactInteger {
                    index: position(k),
                    value: x.to_string(),
                })
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use std::io::Write;

    use super::*;
    use crate::Delimiter;

    /// A version 1.0 `.npy` file written by hand from NumPy's format specification (an
    /// implementation independent of the reader's).
    fn npy(descr: &str, fortran: bool, shape: &[usize], data: &[u8]) -> Vec<u8> {
        let dims: Vec<String> = shape.iter().map(ToString::to_string).collect();
        let shape = match dims.len() {
            1 => format!("({},)", dims[0]),
            _ => format!("({})", dims.join(", ")),
        };
        let order = if fortran { "True" } else { "False" };
        let header =
            format!("{{'descr': '{descr}', 'fortran_order': {order}, 'shape': {shape}, }}");
        let pad = (64 - (10 + header.len() + 1) % 64) % 64;
        let mut out = b"\x93NUMPY\x01\x00".to_vec();
        out.extend(u16::try_from(header.len() + pad + 1).unwrap().to_le_bytes());
        out.extend(header.bytes());
        out.extend(std::iter::repeat_n(b' ', pad));
        out.push(b'\n');
        out.extend(data);
        out
    }

    fn le_f64(values: &[f64]) -> Vec<u8> {
        values.iter().flat_map(|v| v.to_le_bytes()).collect()
    }

    fn gzip(bytes: &[u8]) -> Vec<u8> {
        let mut e = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::default());
        e.write_all(bytes).unwrap();
        e.finish().unwrap()
    }

    fn read(bytes: &[u8]) -> Result<Table, TableError> {
        read_data(bytes, &ReadOptions::default())
    }

    /// Three points of two coordinates: (0.5, -1), (1.5, -2), (2.5, -3).
    fn columns() -> Vec<Vec<f64>> {
        vec![vec![0.5, 1.5, 2.5], vec![-1.0, -2.0, -3.0]]
    }

    #[test]
    fn c_and_fortran_order_and_byte_order_give_the_same_columns() {
        let c = npy(
            "<f8",
            false,
            &[3, 2],
            &le_f64(&[0.5, -1.0, 1.5, -2.0, 2.5, -3.0]),
        );
        let f = npy(
            "<f8",
            true,
            &[3, 2],
            &le_f64(&[0.5, 1.5, 2.5, -1.0, -2.0, -3.0]),
        );
        let be: Vec<u8> = [0.5f64, -1.0, 1.5, -2.0, 2.5, -3.0]
            .iter()
            .flat_map(|v| v.to_be_bytes())
            .collect();
        let be = npy(">f8", false, &[3, 2], &be);
        for bytes in [c, f, be] {
            let t = read(&bytes).unwrap();
            assert_eq!(t.columns, columns());
            assert_eq!(t.lines, vec![1, 2, 3]);
            assert_eq!(t.names, None);
        }
    }

    #[test]
    fn integer_and_single_precision_dtypes_widen_exactly() {
        let f4: Vec<u8> = [0.1f32, 3.0].iter().flat_map(|v| v.to_le_bytes()).collect();
        assert_eq!(
            read(&npy("<f4", false, &[2], &f4)).unwrap().columns,
            vec![vec![f64::from(0.1f32), 3.0]]
        );
        let i2: Vec<u8> = [-7i16, 300].iter().flat_map(|v| v.to_le_bytes()).collect();
        assert_eq!(
            read(&npy("<i2", false, &[2], &i2)).unwrap().columns,
            vec![vec![-7.0, 300.0]]
        );
        assert_eq!(
            read(&npy("|u1", false, &[3], &[0, 1, 255]))
                .unwrap()
                .columns,
            vec![vec![0.0, 1.0, 255.0]]
        );
        let limit = 1i64 << 53;
        let i8: Vec<u8> = [-limit, limit]
            .iter()
            .flat_map(|v| v.to_le_bytes())
            .collect();
        assert_eq!(
            read(&npy("<i8", false, &[2], &i8)).unwrap().columns,
            vec![vec![-9_007_199_254_740_992.0, 9_007_199_254_740_992.0]]
        );
    }

    #[test]
    fn integers_without_an_exact_double_are_refused_by_index() {
        let v: Vec<u8> = [1i64, 2, 3, (1 << 53) + 1]
            .iter()
            .flat_map(|v| v.to_le_bytes())
            .collect();
        assert_eq!(
            read(&npy("<i8", false, &[2, 2], &v)).unwrap_err(),
            TableError::ArrayInexactInteger {
                index: "[1, 1]".into(),
                value: "9007199254740993".into()
            }
        );
        let u: Vec<u8> = [u64::MAX].iter().flat_map(|v| v.to_le_bytes()).collect();
        assert!(matches!(
            read(&npy("<u8", false, &[1], &u)),
            Err(TableError::ArrayInexactInteger { .. })
        ));
    }

    #[test]
    fn non_finite_elements_are_named_by_their_numpy_index() {
        let c = npy(
            "<f8",
            false,
            &[3, 2],
            &le_f64(&[0.5, -1.0, f64::NAN, -2.0, 2.5, -3.0]),
        );
        let e = read(&c).unwrap_err();
        assert_eq!(
            e,
            TableError::ArrayNonFinite {
                index: "[1, 0]".into(),
                value: "NaN".into()
            }
        );
        assert_eq!(
            e.to_string(),
            "array element [1, 0] = NaN is not a finite number"
        );
        // Fortran order: element 4 of the file is [1, 1].
        let f = npy(
            "<f8",
            true,
            &[3, 2],
            &le_f64(&[0.5, 1.5, 2.5, -1.0, f64::INFINITY, -3.0]),
        );
        assert!(matches!(
            read(&f),
            Err(TableError::ArrayNonFinite { index, .. }) if index == "[1, 1]"
        ));
        let one = npy("<f8", false, &[2], &le_f64(&[1.0, f64::NEG_INFINITY]));
        assert!(matches!(
            read(&one),
            Err(TableError::ArrayNonFinite { index, .. }) if index == "[1]"
        ));
    }

    #[test]
    fn shapes_dtypes_and_damage_are_refused() {
        assert_eq!(
            read(&npy("<f8", false, &[1, 1, 2], &le_f64(&[1.0, 2.0]))).unwrap_err(),
            TableError::ArrayShape {
                shape: vec![1, 1, 2]
            }
        );
        assert!(matches!(
            read(&npy("<f8", false, &[2, 0], &[])),
            Err(TableError::ArrayShape { .. })
        ));
        assert!(matches!(
            read(&npy("<f8", false, &[0], &[])),
            Err(TableError::NoData { .. })
        ));
        assert!(matches!(
            read(&npy("<c16", false, &[1], &[0; 16])),
            Err(TableError::ArrayDtype { dtype }) if dtype == "'<c16'"
        ));
        assert!(matches!(
            read(&npy("|S3", false, &[1], b"abc")),
            Err(TableError::ArrayDtype { .. })
        ));
        // one element short
        let short = npy("<f8", false, &[3, 2], &le_f64(&[0.5, -1.0, 1.5, -2.0, 2.5]));
        assert!(matches!(read(&short), Err(TableError::Npy { .. })));
        // a broken header
        assert!(matches!(
            read(b"\x93NUMPY\x01\x00\x10\x00{'descr': '<f8'"),
            Err(TableError::Npy { .. })
        ));
    }

    #[test]
    fn skip_and_limit_count_rows_and_text_options_are_refused() {
        let c = npy(
            "<f8",
            false,
            &[3, 2],
            &le_f64(&[0.5, -1.0, 1.5, -2.0, 2.5, -3.0]),
        );
        let t = read_data(
            &c,
            &ReadOptions {
                skip: 1,
                limit: Some(1),
                ..ReadOptions::default()
            },
        )
        .unwrap();
        assert_eq!(t.columns, vec![vec![1.5], vec![-2.0]]);
        assert_eq!(t.lines, vec![2]);
        let all_skipped = ReadOptions {
            skip: 3,
            ..ReadOptions::default()
        };
        assert_eq!(
            read_data(&c, &all_skipped).unwrap_err().to_string(),
            "no data rows after skipping 3"
        );
        let delimited = ReadOptions {
            delimiter: Some(Delimiter::Tab),
            ..ReadOptions::default()
        };
        assert_eq!(
            read_data(&c, &delimited).unwrap_err(),
            TableError::TextOption {
                option: "a delimiter"
            }
        );
    }

    #[test]
    fn gzip_is_read_through_for_tables_and_arrays() {
        let text = b"x,y\n0.5,-1\n1.5,-2\n2.5,-3\n";
        let plain = read(text).unwrap();
        let zipped = read(&gzip(text)).unwrap();
        assert_eq!(zipped, plain);
        assert_eq!(zipped.columns, columns());
        assert_eq!(
            zipped.lines,
            vec![2, 3, 4],
            "the lines of the inflated text"
        );
        let array = npy(
            "<f8",
            false,
            &[3, 2],
            &le_f64(&[0.5, -1.0, 1.5, -2.0, 2.5, -3.0]),
        );
        assert_eq!(read(&gzip(&array)).unwrap().columns, columns());
        // two members, as `cat a.gz b.gz` makes
        let mut two = gzip(b"x,y\n0.5,-1\n");
        two.extend(gzip(b"1.5,-2\n2.5,-3\n"));
        assert_eq!(read(&two).unwrap(), plain);
        let whole = gzip(text);
        let e = read(&whole[..whole.len() - 6]).unwrap_err();
        assert!(matches!(e, TableError::Gzip { .. }), "{e:?}");
    }
}
