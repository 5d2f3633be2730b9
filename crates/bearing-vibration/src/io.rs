//! Reading and writing the signal files people actually have: NumPy `.npy`/`.npz`,
//! WAVE `.wav` and `.csv`.
//!
//! Everything is read into `f64` samples. The conversion rules are:
//!
//! * **NumPy** (`.npy`, `.npz`): floating dtypes (`f4`, `f8`, either byte order) are
//!   converted exactly to `f64`; integer dtypes (`i1`..`i8`, `u1`..`u8`) and `bool` are
//!   converted **by value** (no scaling: the integer `1000` becomes `1000.0`; 64-bit integers
//!   beyond 2^53 are rounded to the nearest `f64`). Accepted shapes are 1-D `(n,)`, and the
//!   single-column/single-row 2-D shapes `(n, 1)` and `(1, n)` (CWRU records are `(n, 1)`).
//!   Other shapes, complex, string, object (pickled) and record dtypes give
//!   [`FormatError`]. Fortran order is accepted for the shapes above (they have one
//!   storage order only).
//! * **WAVE** (`.wav`): integer PCM of `b` bits is scaled to `[-1, 1)` by dividing by
//!   `2^(b-1)` (the usual audio convention: full-scale = 1.0); 32-bit float samples are
//!   taken as they are. One channel is selected by index (0 = left/first).
//! * **CSV** (`.csv`): a column chosen by header name or by zero-based index, optionally a
//!   time column (seconds) from which the sample rate is estimated as
//!   `(n - 1) / (t_last - t_first)`. The first record is a header when at least one of its
//!   fields does not parse as a number. Any non-numeric cell below the header is an error
//!   naming its row and column.
//!
//! Writers produce `.npy` (1-D or 2-D `(n, columns)` C-order float64), `.csv` (a header line
//! such as `time_s,accel_x,accel_y`, then one row per sample, numbers in Rust's shortest
//! round-trip format so that reading back gives bit-identical values) and `.wav` (32-bit
//! IEEE float, one channel per column, with a [`WavNormalization`] choice).
//!
//! Malformed or truncated files return [`FormatError`] (wrapped in [`crate::Error`]),
//! never a panic.
//!
//! ```
//! use bearing_vibration::io;
//! # fn main() -> Result<(), bearing_vibration::Error> {
//! let dir = std::env::temp_dir().join("bv-io-doc");
//! std::fs::create_dir_all(&dir)?;
//! let x: Vec<f64> = (0..100).map(|i| (i as f64 * 0.1).sin()).collect();
//! let path = dir.join("x.npy");
//! io::write_npy(&path, &x)?;
//! assert_eq!(io::read_npy(&path)?, x);
//! # Ok(())
//! # }
//! ```

use std::fmt;
use std::fs::File;
use std::io::{BufReader, BufWriter, Read, Seek, Write};
use std::path::Path;

use npyz::{DType, TypeChar, WriterBuilder};

use crate::Error;

/// A file-format problem: the file exists and was read, but its content is not what was
/// expected (truncated, wrong magic, unsupported dtype or shape, missing key, non-numeric
/// cell, ...).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum FormatError {
    /// The `.npy` header or data could not be parsed (wrong magic, truncated, ...).
    #[error("malformed .npy data: {0}")]
    Npy(String),
    /// The `.npz` archive could not be opened (not a zip, truncated, ...).
    #[error("malformed .npz archive: {0}")]
    Npz(String),
    /// The requested array is not in the `.npz` archive.
    #[error("key `{key}` not found in .npz archive (available: {available:?})")]
    MissingKey {
        /// The key asked for.
        key: String,
        /// The keys the archive holds.
        available: Vec<String>,
    },
    /// The array's dtype cannot be converted to `f64`.
    #[error("unsupported .npy dtype `{0}` (expected a float, integer or bool dtype)")]
    UnsupportedDtype(String),
    /// The array's shape is not 1-D, `(n, 1)` or `(1, n)`.
    #[error("unsupported array shape {0:?} (expected (n,), (n, 1) or (1, n))")]
    UnsupportedShape(Vec<u64>),
    /// The file holds no samples.
    #[error("the file holds no samples")]
    Empty,
    /// The WAVE data could not be parsed.
    #[error("malformed .wav data: {0}")]
    Wav(String),
    /// The requested WAVE channel does not exist.
    #[error("channel {channel} requested but the .wav file has {channels} channel(s)")]
    MissingChannel {
        /// Channel asked for (zero-based).
        channel: usize,
        /// Number of channels in the file.
        channels: usize,
    },
    /// The CSV data could not be parsed (ragged rows, invalid UTF-8, ...).
    #[error("malformed .csv data: {0}")]
    Csv(String),
    /// The requested CSV column does not exist.
    #[error("column {0} not found in .csv file")]
    MissingColumn(String),
    /// A CSV cell is not a number.
    #[error("non-numeric value `{value}` in .csv row {row}, column {column}")]
    NonNumeric {
        /// One-based line number of the record in the file.
        row: usize,
        /// Zero-based column index.
        column: usize,
        /// The cell's text.
        value: String,
    },
    /// Columns to be written have different lengths.
    #[error("columns have different lengths: {0:?}")]
    RaggedColumns(Vec<usize>),
    /// A value cannot be written in the requested format (e.g. NaN in a normalised WAVE).
    #[error("cannot write: {0}")]
    Unwritable(String),
}

fn npy_err(e: impl fmt::Display) -> Error {
    FormatError::Npy(e.to_string()).into()
}

// ---------------------------------------------------------------------------------------
// NumPy
// ---------------------------------------------------------------------------------------

/// Reads a 1-D (or `(n,1)` / `(1,n)`) array from any `.npy` byte stream.
///
/// # Errors
/// [`FormatError`] for a malformed header, truncated data, an unsupported dtype or shape,
/// or an empty array.
pub fn read_npy_from<R: Read>(reader: R) -> Result<Vec<f64>, Error> {
    let npy = npyz::NpyFile::new(reader).map_err(npy_err)?;
    npy_to_f64(npy)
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
    let result = match archive.by_name(key) {
        Ok(Some(npy)) => npy_to_f64(npy),
        Ok(None) => Err(FormatError::MissingKey {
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

fn check_columns(columns: &[&[f64]]) -> Result<usize, Error> {
    let lens: Vec<usize> = columns.iter().map(|c| c.len()).collect();
    match lens.first() {
        None => Err(FormatError::Empty.into()),
        Some(&n) if lens.iter().all(|&l| l == n) => Ok(n),
        Some(_) => Err(FormatError::RaggedColumns(lens).into()),
    }
}

// ---------------------------------------------------------------------------------------
// WAVE
// ---------------------------------------------------------------------------------------

/// Samples of one channel of a WAVE file and the file's sample rate.
#[derive(Debug, Clone, PartialEq)]
pub struct WavSignal {
    /// The selected channel, scaled as described in the module docs.
    pub samples: Vec<f64>,
    /// Sample rate in Hz.
    pub sample_rate_hz: f64,
    /// Number of channels in the file.
    pub channels: usize,
}

fn wav_err(e: hound::Error) -> Error {
    match e {
        hound::Error::IoError(io) if io.kind() != std::io::ErrorKind::UnexpectedEof => {
            Error::Io(io)
        }
        other => FormatError::Wav(other.to_string()).into(),
    }
}

/// Reads channel `channel` (zero-based) from a WAVE byte stream.
///
/// # Errors
/// [`FormatError::Wav`] for malformed or truncated data, [`FormatError::MissingChannel`]
/// if the channel does not exist, [`FormatError::Empty`] if there are no samples.
pub fn read_wav_from<R: Read>(reader: R, channel: usize) -> Result<WavSignal, Error> {
    let reader = hound::WavReader::new(reader).map_err(wav_err)?;
    let spec = reader.spec();
    let channels = spec.channels as usize;
    if channel >= channels {
        return Err(FormatError::MissingChannel { channel, channels }.into());
    }
    let all: Vec<f64> = match spec.sample_format {
        hound::SampleFormat::Float => reader
            .into_samples::<f32>()
            .map(|s| s.map(f64::from))
            .collect::<Result<_, _>>()
            .map_err(wav_err)?,
        hound::SampleFormat::Int => {
            if spec.bits_per_sample == 0 || spec.bits_per_sample > 32 {
                return Err(FormatError::Wav(format!(
                    "unsupported bits per sample {}",
                    spec.bits_per_sample
                ))
                .into());
            }
            let scale = 2f64.powi(i32::from(spec.bits_per_sample) - 1);
            reader
                .into_samples::<i32>()
                .map(|s| s.map(|v| f64::from(v) / scale))
                .collect::<Result<_, _>>()
                .map_err(wav_err)?
        }
    };
    let samples: Vec<f64> = all.into_iter().skip(channel).step_by(channels).collect();
    if samples.is_empty() {
        return Err(FormatError::Empty.into());
    }
    Ok(WavSignal {
        samples,
        sample_rate_hz: f64::from(spec.sample_rate),
        channels,
    })
}

/// Reads channel `channel` (zero-based) of a `.wav` file.
///
/// # Errors
/// [`Error::Io`] if the file cannot be opened, otherwise as [`read_wav_from`].
pub fn read_wav(path: impl AsRef<Path>, channel: usize) -> Result<WavSignal, Error> {
    read_wav_from(BufReader::new(File::open(path)?), channel)
}

/// How samples are scaled when written to a 32-bit float WAVE file.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum WavNormalization {
    /// Write the values as they are (physical units; audio tools may clip beyond ±1).
    None,
    /// Divide every channel by the largest absolute value over all channels, so the
    /// loudest sample is ±1 (relative amplitudes of the channels are kept). This is the
    /// default: it makes the file playable.
    #[default]
    Peak,
    /// Divide by the given positive factor.
    Factor(f64),
}

/// Writes equal-length channels to a 32-bit IEEE-float WAVE file.
///
/// Returns the factor the samples were divided by (1 for [`WavNormalization::None`]), so
/// that physical units can be recovered as `wav_sample * factor`.
///
/// # Errors
/// [`FormatError::RaggedColumns`] for unequal channel lengths, [`FormatError::Unwritable`]
/// for a non-finite sample, a non-positive factor or a sample rate that is not a positive
/// integer below 2^32, [`Error::Io`] on write failure.
pub fn write_wav(
    path: impl AsRef<Path>,
    channels: &[&[f64]],
    sample_rate_hz: f64,
    normalization: WavNormalization,
) -> Result<f64, Error> {
    let n = check_columns(channels)?;
    if channels.len() > usize::from(u16::MAX) {
        return Err(FormatError::Unwritable(format!("{} channels", channels.len())).into());
    }
    if !((1.0..4.294_967e9).contains(&sample_rate_hz) && sample_rate_hz.fract() == 0.0) {
        return Err(FormatError::Unwritable(format!(
            "sample_rate_hz = {sample_rate_hz} (WAVE needs a positive integer rate)"
        ))
        .into());
    }
    if let Some(bad) = channels
        .iter()
        .flat_map(|c| c.iter())
        .find(|v| !v.is_finite())
    {
        return Err(FormatError::Unwritable(format!("non-finite sample {bad}")).into());
    }
    let factor = match normalization {
        WavNormalization::None => 1.0,
        WavNormalization::Peak => {
            let peak = channels
                .iter()
                .flat_map(|c| c.iter())
                .fold(0.0f64, |m, v| m.max(v.abs()));
            if peak > 0.0 {
                peak
            } else {
                1.0
            }
        }
        WavNormalization::Factor(f) => {
            if !(f.is_finite() && f > 0.0) {
                return Err(FormatError::Unwritable(format!(
                    "normalisation factor = {f} (must be finite and > 0)"
                ))
                .into());
            }
            f
        }
    };
    let spec = hound::WavSpec {
        channels: channels.len() as u16,
        sample_rate: sample_rate_hz as u32,
        bits_per_sample: 32,
        sample_format: hound::SampleFormat::Float,
    };
    let mut w = hound::WavWriter::create(path, spec).map_err(wav_err)?;
    for i in 0..n {
        for c in channels {
            w.write_sample((c[i] / factor) as f32).map_err(wav_err)?;
        }
    }
    w.finalize().map_err(wav_err)?;
    Ok(factor)
}

// ---------------------------------------------------------------------------------------
// CSV
// ---------------------------------------------------------------------------------------

/// Selects a CSV column by header name or by zero-based index.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum CsvColumn {
    /// Column with this header name (requires a header line).
    Name(String),
    /// Zero-based column index.
    Index(usize),
}

impl From<&str> for CsvColumn {
    fn from(s: &str) -> Self {
        CsvColumn::Name(s.to_owned())
    }
}

impl From<usize> for CsvColumn {
    fn from(i: usize) -> Self {
        CsvColumn::Index(i)
    }
}

impl fmt::Display for CsvColumn {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CsvColumn::Name(n) => write!(f, "`{n}`"),
            CsvColumn::Index(i) => write!(f, "#{i}"),
        }
    }
}

/// A signal read from a CSV file.
#[derive(Debug, Clone, PartialEq)]
pub struct CsvSignal {
    /// The selected column.
    pub samples: Vec<f64>,
    /// The time column (seconds), if one was requested.
    pub time_s: Option<Vec<f64>>,
    /// Sample rate estimated from the time column, `(n-1)/(t_last - t_first)`, if available.
    pub sample_rate_hz: Option<f64>,
    /// The header line, if the file has one.
    pub header: Option<Vec<String>>,
}

fn csv_err(e: csv::Error) -> Error {
    FormatError::Csv(e.to_string()).into()
}

/// Reads a column (and optionally a time column) from CSV data.
///
/// # Errors
/// [`FormatError::Csv`] for malformed records, [`FormatError::MissingColumn`],
/// [`FormatError::NonNumeric`] for a cell that is not a number, [`FormatError::Empty`] when
/// there are no data rows.
pub fn read_csv_from<R: Read>(
    reader: R,
    column: &CsvColumn,
    time: Option<&CsvColumn>,
) -> Result<CsvSignal, Error> {
    let mut rdr = csv::ReaderBuilder::new()
        .has_headers(false)
        .trim(csv::Trim::All)
        .comment(Some(b'#'))
        .from_reader(reader);
    let mut records = rdr.records();
    let first = match records.next() {
        None => return Err(FormatError::Empty.into()),
        Some(r) => r.map_err(csv_err)?,
    };
    let is_header = first.iter().any(|f| f.parse::<f64>().is_err());
    let header: Option<Vec<String>> = is_header.then(|| first.iter().map(str::to_owned).collect());
    let width = first.len();
    let resolve = |c: &CsvColumn| -> Result<usize, Error> {
        let idx = match c {
            CsvColumn::Index(i) => Some(*i),
            CsvColumn::Name(n) => header.as_ref().and_then(|h| h.iter().position(|x| x == n)),
        };
        match idx {
            Some(i) if i < width => Ok(i),
            _ => Err(FormatError::MissingColumn(c.to_string()).into()),
        }
    };
    let ci = resolve(column)?;
    let ti = time.map(resolve).transpose()?;
    let mut samples = Vec::new();
    let mut times = ti.map(|_| Vec::new());
    let mut push = |rec: &csv::StringRecord, line: usize| -> Result<(), Error> {
        let parse = |i: usize| -> Result<f64, Error> {
            let cell = rec.get(i).unwrap_or("");
            cell.parse::<f64>().map_err(|_| {
                FormatError::NonNumeric {
                    row: line,
                    column: i,
                    value: cell.to_owned(),
                }
                .into()
            })
        };
        samples.push(parse(ci)?);
        if let (Some(ti), Some(ts)) = (ti, times.as_mut()) {
            ts.push(parse(ti)?);
        }
        Ok(())
    };
    if !is_header {
        push(&first, 1)?;
    }
    for rec in records {
        let rec = rec.map_err(csv_err)?;
        let line = rec.position().map_or(0, |p| p.line() as usize);
        push(&rec, line)?;
    }
    if samples.is_empty() {
        return Err(FormatError::Empty.into());
    }
    let sample_rate_hz = times.as_ref().and_then(|t| {
        let span = t.last()? - t.first()?;
        (t.len() > 1 && span > 0.0).then(|| (t.len() - 1) as f64 / span)
    });
    Ok(CsvSignal {
        samples,
        time_s: times,
        sample_rate_hz,
        header,
    })
}

/// Reads a column (and optionally a time column) from a `.csv` file.
///
/// # Errors
/// [`Error::Io`] if the file cannot be opened, otherwise as [`read_csv_from`].
pub fn read_csv(
    path: impl AsRef<Path>,
    column: &CsvColumn,
    time: Option<&CsvColumn>,
) -> Result<CsvSignal, Error> {
    read_csv_from(BufReader::new(File::open(path)?), column, time)
}

/// Writes named, equal-length columns as CSV with a header line to any writer.
///
/// # Errors
/// [`FormatError::RaggedColumns`] for unequal lengths, [`Error::Io`] on write failure.
pub fn write_csv_to<W: Write>(writer: W, columns: &[(&str, &[f64])]) -> Result<(), Error> {
    let data: Vec<&[f64]> = columns.iter().map(|(_, c)| *c).collect();
    let n = check_columns(&data)?;
    let mut w = csv::Writer::from_writer(writer);
    w.write_record(columns.iter().map(|(name, _)| *name))
        .map_err(csv_err)?;
    let mut row: Vec<String> = vec![String::new(); columns.len()];
    for i in 0..n {
        for (cell, c) in row.iter_mut().zip(&data) {
            *cell = format!("{:?}", c[i]);
        }
        w.write_record(&row).map_err(csv_err)?;
    }
    w.flush()?;
    Ok(())
}

/// Writes named, equal-length columns as a `.csv` file with a header line, e.g.
/// `time_s,accel_x,accel_y` for a signal or `frequency_hz,amplitude` for a spectrum.
///
/// # Errors
/// As [`write_csv_to`], plus [`Error::Io`] if the file cannot be created.
pub fn write_csv(path: impl AsRef<Path>, columns: &[(&str, &[f64])]) -> Result<(), Error> {
    write_csv_to(BufWriter::new(File::create(path)?), columns)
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

    #[test]
    fn csv_header_detection_and_index() {
        let s = "t,a\n0,1\n0.5,2\n1.0,3\n";
        let sig = read_csv_from(s.as_bytes(), &"a".into(), Some(&0.into())).unwrap();
        assert_eq!(sig.samples, [1.0, 2.0, 3.0]);
        assert_eq!(sig.sample_rate_hz, Some(2.0));
        let sig = read_csv_from("1,2\n3,4\n".as_bytes(), &1.into(), None).unwrap();
        assert_eq!(sig.samples, [2.0, 4.0]);
        assert!(sig.header.is_none());
    }

    #[test]
    fn csv_non_numeric_names_row_and_column() {
        let e = read_csv_from("a,b\n1,2\n3,x\n".as_bytes(), &"b".into(), None).unwrap_err();
        match e {
            Error::Format(FormatError::NonNumeric { row, column, value }) => {
                assert_eq!((row, column, value.as_str()), (3, 1, "x"));
            }
            other => panic!("{other:?}"),
        }
    }
}
