//! NumPy `.npy` arrays and `.npz` archives (plain and compressed), read and written with
//! `npyz`.
//!
//! Floating dtypes convert exactly to `f64`, integer and bool dtypes by value; the shapes
//! `(n,)`, `(n, 1)` and `(1, n)` are one signal (see [the module docs](super)).

use std::fmt;
use std::fs::File;
use std::io::{BufReader, BufWriter, Cursor, Read, Seek, Write};
use std::path::Path;

use npyz::{DType, TypeChar, WriterBuilder};

use super::{check_columns, FormatError};
use crate::Error;

fn npy_err(e: impl fmt::Display) -> Error {
    FormatError::Npy(e.to_string()).into()
}

/// Reads a 1-D (or `(n,1)` / `(1,n)`) array from any `.npy` byte stream.
///
/// # Errors
/// [`FormatError`] for a malformed header, truncated data, an unsupported dtype or shape,
/// or an empty array.
pub fn read_npy_from<R: Read>(reader: R) -> Result<Vec<f64>, Error> {
    let npy = npyz::NpyFile::new(bounded_header(reader)?).map_err(npy_err)?;
    npy_to_f64(npy)
}

/// The largest header NumPy reads (`numpy.lib.format._MAX_HEADER_SIZE`, 10 000 bytes;
/// NumPy ≥ 1.24 refuses longer ones unless told otherwise).
const MAX_HEADER_BYTES: usize = 10_000;

/// The deepest bracket nesting accepted in a header. A plain dtype's header nests 2 deep
/// (the dict and the shape tuple), a structured one with sub-array fields 4.
const MAX_HEADER_NESTING: usize = 8;

/// Checks the header before `npyz` sees it, and gives back a reader that replays what
/// was read. Two inputs found by the `npy` fuzz target made `npyz` misbehave:
/// - a 12-byte file claiming a 3.6 GB header made it allocate 3.6 GB, so the length in
///   the preamble (magic, version, then the length as `u16` for version 1 or `u32` for
///   versions 2 and 3) must be within NumPy's limit;
/// - a header opening 16 dicts (`{{{{…`) ran its literal parser (`py_literal`, which
///   backtracks exponentially in the nesting) for minutes, so the header's brackets
///   outside quotes may nest at most [`MAX_HEADER_NESTING`] deep.
///
/// Anything that is not a readable preamble is passed through for `npyz` to report.
fn bounded_header<R: Read>(mut reader: R) -> Result<impl Read, Error> {
    // the preamble: magic and version (8 bytes), then 2 (version 1) or 4 length bytes
    let mut preamble = Vec::with_capacity(12);
    reader.by_ref().take(8).read_to_end(&mut preamble)?;
    let length_bytes = match (preamble.get(..6), preamble.get(6)) {
        (Some(b"\x93NUMPY"), Some(1)) if preamble.len() == 8 => 2,
        (Some(b"\x93NUMPY"), Some(2 | 3)) if preamble.len() == 8 => 4,
        _ => 0,
    };
    reader
        .by_ref()
        .take(length_bytes)
        .read_to_end(&mut preamble)?;
    let header_len = match preamble.get(8..) {
        Some(&[a, b]) if length_bytes == 2 => Some(usize::from(u16::from_le_bytes([a, b]))),
        Some(&[a, b, c, d]) if length_bytes == 4 => Some(u32::from_le_bytes([a, b, c, d]) as usize),
        _ => None,
    };
    let mut header = Vec::new();
    if let Some(len) = header_len {
        if len > MAX_HEADER_BYTES {
            return Err(npy_err(format!(
                "header length {len} bytes exceeds NumPy's limit of {MAX_HEADER_BYTES}"
            )));
        }
        reader.by_ref().take(len as u64).read_to_end(&mut header)?;
        let depth = bracket_nesting(&header);
        if depth > MAX_HEADER_NESTING {
            return Err(npy_err(format!(
                "header brackets nest {depth} deep, more than {MAX_HEADER_NESTING}"
            )));
        }
    }
    let replay = Cursor::new(preamble).chain(Cursor::new(header));
    Ok(replay.chain(reader))
}

/// The deepest nesting of `{`, `[` and `(` outside quoted strings (closing brackets
/// beyond the opened ones count as depth 0).
fn bracket_nesting(text: &[u8]) -> usize {
    let (mut depth, mut deepest, mut quote) = (0usize, 0usize, None);
    for &c in text {
        match (quote, c) {
            (Some(q), _) if c == q => quote = None,
            (Some(_), _) => {}
            (None, b'\'' | b'"') => quote = Some(c),
            (None, b'{' | b'[' | b'(') => {
                depth += 1;
                deepest = deepest.max(depth);
            }
            (None, b'}' | b']' | b')') => depth = depth.saturating_sub(1),
            _ => {}
        }
    }
    deepest
}

/// Reads a `.npy` file as `f64` samples (see the module docs for the conversion rule).
///
/// # Errors
/// [`Error::Io`] if the file cannot be opened, [`FormatError`] as in [`read_npy_from`].
pub fn read_npy(path: impl AsRef<Path>) -> Result<Vec<f64>, Error> {
    read_npy_from(BufReader::new(File::open(path)?))
}

/// Names of the arrays stored in an `.npz` archive (sorted).
///
/// # Errors
/// [`Error::Io`] if the file cannot be opened, [`FormatError::Npz`] if it is not a zip.
pub fn npz_keys(path: impl AsRef<Path>) -> Result<Vec<String>, Error> {
    let archive = npz_open(BufReader::new(File::open(path)?))?;
    let mut keys: Vec<String> = archive.array_names().map(str::to_owned).collect();
    keys.sort();
    Ok(keys)
}

fn npz_open<R: Read + Seek>(reader: R) -> Result<npyz::npz::NpzArchive<R>, Error> {
    npyz::npz::NpzArchive::new(reader).map_err(|e| FormatError::Npz(e.to_string()).into())
}

/// Reads the array `key` (e.g. `"DE"`) from an `.npz` byte stream.
///
/// # Errors
/// [`FormatError::Npz`] if the stream is not a zip archive, [`FormatError::MissingKey`] if
/// `key` is absent, otherwise as [`read_npy_from`].
pub fn read_npz_from<R: Read + Seek>(reader: R, key: &str) -> Result<Vec<f64>, Error> {
    let mut archive = npz_open(reader)?;
    let available: Vec<String> = archive.array_names().map(str::to_owned).collect();
    let member = npyz::npz::file_name_from_array_name(key);
    // The member is read through `read_npy_from` (not `NpzArchive::by_name`), so that
    // its header length is bounded too.
    let result = match archive.zip_archive().by_name(&member) {
        Ok(file) => read_npy_from(file),
        Err(zip::result::ZipError::FileNotFound) => Err(FormatError::MissingKey {
            key: key.to_owned(),
            available,
        }
        .into()),
        Err(e) => Err(FormatError::Npz(e.to_string()).into()),
    };
    result
}

/// Reads the array `key` from an `.npz` file (CWRU files hold `DE`, `FE` and sometimes `BA`).
///
/// # Errors
/// [`Error::Io`] if the file cannot be opened, otherwise as [`read_npz_from`].
pub fn read_npz(path: impl AsRef<Path>, key: &str) -> Result<Vec<f64>, Error> {
    read_npz_from(BufReader::new(File::open(path)?), key)
}

fn npy_to_f64<R: Read>(npy: npyz::NpyFile<R>) -> Result<Vec<f64>, Error> {
    let shape = npy.shape().to_vec();
    let ok_shape = matches!(shape.as_slice(), [_] | [_, 1] | [1, _]);
    if !ok_shape {
        return Err(FormatError::UnsupportedShape(shape).into());
    }
    npy_values(npy)
}

/// All elements in storage order, converted to `f64` by the rule of the module docs.
fn npy_values<R: Read>(npy: npyz::NpyFile<R>) -> Result<Vec<f64>, Error> {
    let ts = match npy.dtype() {
        DType::Plain(ts) => ts,
        other => return Err(FormatError::UnsupportedDtype(other.descr()).into()),
    };
    let dtype_name = ts.to_string();
    macro_rules! conv {
        ($t:ty) => {{
            let v: Vec<$t> = npy.into_vec().map_err(npy_err)?;
            v.into_iter().map(|x| x as f64).collect::<Vec<f64>>()
        }};
    }
    let out = match (ts.type_char(), ts.size_field()) {
        (TypeChar::Float, 8) => conv!(f64),
        (TypeChar::Float, 4) => conv!(f32),
        (TypeChar::Int, 1) => conv!(i8),
        (TypeChar::Int, 2) => conv!(i16),
        (TypeChar::Int, 4) => conv!(i32),
        (TypeChar::Int, 8) => conv!(i64),
        (TypeChar::Uint, 1) => conv!(u8),
        (TypeChar::Uint, 2) => conv!(u16),
        (TypeChar::Uint, 4) => conv!(u32),
        (TypeChar::Uint, 8) => conv!(u64),
        (TypeChar::Bool, 1) => {
            let v: Vec<bool> = npy.into_vec().map_err(npy_err)?;
            v.into_iter().map(|b| if b { 1.0 } else { 0.0 }).collect()
        }
        _ => return Err(FormatError::UnsupportedDtype(dtype_name).into()),
    };
    if out.is_empty() {
        return Err(FormatError::Empty.into());
    }
    Ok(out)
}

/// Writes samples as a 1-D float64 `.npy` array of shape `(n,)` to any writer.
///
/// # Errors
/// [`Error::Io`] if writing fails.
pub fn write_npy_to<W: Write>(writer: W, samples: &[f64]) -> Result<(), Error> {
    let mut w = npyz::WriteOptions::new()
        .default_dtype()
        .shape(&[samples.len() as u64])
        .writer(writer)
        .begin_nd()?;
    w.extend(samples.iter().copied())?;
    w.finish()?;
    Ok(())
}

/// Writes samples as a 1-D float64 `.npy` file (`numpy.load` gives shape `(n,)`).
///
/// # Errors
/// [`Error::Io`] if the file cannot be written.
pub fn write_npy(path: impl AsRef<Path>, samples: &[f64]) -> Result<(), Error> {
    let mut f = BufWriter::new(File::create(path)?);
    write_npy_to(&mut f, samples)?;
    f.flush()?;
    Ok(())
}

/// Writes equal-length columns as a 2-D float64 `.npy` array of shape `(n, columns.len())`
/// in C order, so that `numpy.load(path)[:, j]` is `columns[j]`.
///
/// # Errors
/// [`FormatError::RaggedColumns`] if the columns differ in length, [`Error::Io`] on a write
/// failure.
pub fn write_npy_columns(path: impl AsRef<Path>, columns: &[&[f64]]) -> Result<(), Error> {
    let n = check_columns(columns)?;
    let mut f = BufWriter::new(File::create(path)?);
    {
        let mut w = npyz::WriteOptions::new()
            .default_dtype()
            .shape(&[n as u64, columns.len() as u64])
            .writer(&mut f)
            .begin_nd()?;
        for i in 0..n {
            for c in columns {
                w.push(&c[i])?;
            }
        }
        w.finish()?;
    }
    f.flush()?;
    Ok(())
}

/// One named member of an `.npz` archive to write ([`write_npz`]).
#[derive(Debug, Clone, Copy)]
pub enum NpzArray<'a> {
    /// A 1-D float64 array, shape `(n,)`.
    F64(&'a [f64]),
    /// A float64 column, shape `(n, 1)`: the layout of the CWRU records' `DE`, `FE` and
    /// `BA` arrays.
    F64Column(&'a [f64]),
    /// A text, stored as NumPy stores a Python `str`: a 0-d array of dtype `<U{n}` (`n`
    /// code points, UTF-32 little-endian); `str(numpy.load(path)[name])` gives it back.
    Text(&'a str),
}

/// Writes the named arrays as a compressed `.npz` archive (deflate) to any seekable
/// writer; `numpy.load` reads it.
///
/// # Errors
/// [`Error::Io`] if writing fails.
pub fn write_npz_to<W: Write + Seek>(
    writer: W,
    arrays: &[(&str, NpzArray<'_>)],
) -> Result<(), Error> {
    let mut npz = npyz::npz::NpzWriter::new(writer);
    let options = npyz::zip::write::FileOptions::default();
    for (name, array) in arrays {
        match array {
            NpzArray::F64(x) | NpzArray::F64Column(x) => {
                let n = x.len() as u64;
                let shape: &[u64] = match array {
                    NpzArray::F64Column(_) => &[n, 1],
                    _ => &[n],
                };
                let mut w = npz
                    .array::<f64>(name, options)?
                    .default_dtype()
                    .shape(shape)
                    .begin_nd()?;
                w.extend(x.iter().copied())?;
                w.finish()?;
            }
            NpzArray::Text(text) => {
                // `<U0` is not a dtype: an empty text is one null code point, as in NumPy
                let n = text.chars().count().max(1);
                let dtype: npyz::TypeStr = format!("<U{n}").parse().map_err(npy_err)?;
                let mut w = npz
                    .array::<str>(name, options)?
                    .dtype(DType::Plain(dtype))
                    .shape(&[])
                    .begin_nd()?;
                w.push(*text)?;
                w.finish()?;
            }
        }
    }
    npz.zip_writer().finish().map_err(std::io::Error::from)?;
    Ok(())
}

/// Writes the named arrays as a compressed `.npz` file (see [`write_npz_to`]), e.g.
/// `simulate --out run.npz`'s `t`, `ax`, `ay`, `shaft_angle` and `meta`.
///
/// # Errors
/// [`Error::Io`] if the file cannot be written.
pub fn write_npz(path: impl AsRef<Path>, arrays: &[(&str, NpzArray<'_>)]) -> Result<(), Error> {
    let mut f = BufWriter::new(File::create(path)?);
    write_npz_to(&mut f, arrays)?;
    f.flush()?;
    Ok(())
}

/// Reads the text member `key` (a `<U` or `|S` array of one element, as [`write_npz`]
/// writes and `numpy.savez(…, key=str)` does) from an `.npz` file.
///
/// # Errors
/// [`Error::Io`] if the file cannot be opened, [`FormatError::Npz`] if it is not a zip,
/// [`FormatError::MissingKey`] if `key` is absent, [`FormatError::UnsupportedShape`] or
/// [`FormatError::Npy`] if the member is not one text.
pub fn read_npz_text(path: impl AsRef<Path>, key: &str) -> Result<String, Error> {
    let mut archive = npz_open(BufReader::new(File::open(path)?))?;
    let available: Vec<String> = archive.array_names().map(str::to_owned).collect();
    let npy = match archive.by_name(key) {
        Ok(Some(npy)) => npy,
        Ok(None) => {
            return Err(FormatError::MissingKey {
                key: key.to_owned(),
                available,
            }
            .into())
        }
        Err(e) => return Err(FormatError::Npz(e.to_string()).into()),
    };
    if npy.shape().iter().product::<u64>() != 1 {
        return Err(FormatError::UnsupportedShape(npy.shape().to_vec()).into());
    }
    let mut texts: Vec<String> = npy.into_vec().map_err(npy_err)?;
    Ok(texts.pop().unwrap_or_default())
}

/// Reads one column of a 2-D `.npy` array (shape `(n, m)`, C or Fortran order, any dtype
/// of the conversion rule) or the whole of a 1-D array (`column` must then be 0).
///
/// # Errors
/// [`FormatError::MissingColumn`] if `column >= m`, otherwise as [`read_npy_from`].
pub fn read_npy_column(path: impl AsRef<Path>, column: usize) -> Result<Vec<f64>, Error> {
    let npy = npyz::NpyFile::new(BufReader::new(File::open(path)?)).map_err(npy_err)?;
    let shape = npy.shape().to_vec();
    let order = npy.order();
    match shape.as_slice() {
        [_] | [_, 1] | [1, _] => {
            if column != 0 {
                return Err(FormatError::MissingColumn(column.to_string()).into());
            }
            npy_to_f64(npy)
        }
        [n, m] => {
            let (n, m) = (*n as usize, *m as usize);
            if column >= m {
                return Err(FormatError::MissingColumn(column.to_string()).into());
            }
            let v = npy_values(npy)?;
            if Some(v.len()) != n.checked_mul(m) {
                return Err(
                    FormatError::Npy(format!("{} elements for shape ({n}, {m})", v.len())).into(),
                );
            }
            Ok(match order {
                npyz::Order::C => (0..n).map(|i| v[i * m + column]).collect(),
                npyz::Order::Fortran => v[column * n..(column + 1) * n].to_vec(),
            })
        }
        _ => Err(FormatError::UnsupportedShape(shape).into()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Cursor;

    fn npy_bytes(x: &[f64]) -> Vec<u8> {
        let mut v = Vec::new();
        write_npy_to(&mut v, x).unwrap();
        v
    }

    /// The members a run writes, read back by this module's readers and by the format of
    /// a NumPy-written archive (`tests/data/text_meta.npz`, from `make_fixtures.py`).
    #[test]
    fn npz_written_arrays_and_text_read_back() {
        let dir = std::env::temp_dir().join("bv-npz-unit");
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("run.npz");
        let (t, ay) = ([0.0, 0.5, 1.0], [1.5, -2.0, 1e-300]);
        let meta =
            r#"{"crate": "bearing-vibration", "faults": ["outer", "ball"], "note": "ünïcode ✓"}"#;
        write_npz(
            &path,
            &[
                ("t", NpzArray::F64(&t)),
                ("ay", NpzArray::F64(&ay)),
                ("meta", NpzArray::Text(meta)),
                ("empty", NpzArray::Text("")),
            ],
        )
        .unwrap();
        assert_eq!(npz_keys(&path).unwrap(), ["ay", "empty", "meta", "t"]);
        assert_eq!(read_npz(&path, "t").unwrap(), t);
        assert_eq!(read_npz(&path, "ay").unwrap(), ay);
        assert_eq!(read_npz_text(&path, "meta").unwrap(), meta);
        assert_eq!(read_npz_text(&path, "empty").unwrap(), "");
        // NumPy's archive of the same members: the same values, the same dtype and shape
        let numpy = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/text_meta.npz");
        assert_eq!(read_npz(numpy, "t").unwrap(), t);
        assert_eq!(read_npz_text(numpy, "meta").unwrap(), meta);
        let header = |p: &Path| {
            let mut a = npyz::npz::NpzArchive::open(p).unwrap();
            let npy = a.by_name("meta").unwrap().unwrap();
            (npy.dtype().descr(), npy.shape().to_vec())
        };
        assert_eq!(header(&path), header(Path::new(numpy)));
        assert!(matches!(
            read_npz_text(&path, "t"),
            Err(Error::Format(FormatError::UnsupportedShape(_)))
        ));
        assert!(matches!(
            read_npz_text(&path, "nope"),
            Err(Error::Format(FormatError::MissingKey { .. }))
        ));
    }

    #[test]
    fn npy_roundtrip_in_memory() {
        let x = [1.5, -2.25, 1e-300, f64::MAX];
        assert_eq!(read_npy_from(Cursor::new(npy_bytes(&x))).unwrap(), x);
    }

    #[test]
    fn npy_wrong_magic_is_error() {
        let mut b = npy_bytes(&[1.0, 2.0]);
        b[1] = b'X';
        assert!(matches!(
            read_npy_from(Cursor::new(b)),
            Err(Error::Format(FormatError::Npy(_)))
        ));
    }

    #[test]
    fn npy_every_truncation_is_error() {
        let b = npy_bytes(&[1.0, 2.0, 3.0]);
        for len in 0..b.len() {
            assert!(read_npy_from(Cursor::new(&b[..len])).is_err(), "len {len}");
        }
    }
}
