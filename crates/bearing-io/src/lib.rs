//! Reading and writing the signal files people actually have: NumPy `.npy`/`.npz`,
//! WAVE `.wav`, `.csv`, and (reading only) MATLAB `.mat`.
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
//! * **MATLAB** (`.mat`, level 5: MATLAB's `-v6`/`-v7`, compressed or not): numeric
//!   arrays of any real class by value, a variable, a struct field (`bearing.gs`) or a
//!   unique suffix (`DE` for `X097_DE_time`) chosen by key, with the sample rate and speed
//!   the file states; v7.3 (HDF5) and v4 files get a typed error saying how to convert
//!   them. See [`read_mat`].
//!
//! [`read_signal`] reads one signal from any of these files, choosing the reader by the
//! file's extension and the array, channel or column by one `key` (what the `diagnose`
//! example's `--key` takes).
//!
//! Writers produce `.npy` (1-D or 2-D `(n, columns)` C-order float64), `.npz` (named
//! float64 arrays and texts, [`write_npz`]), `.csv` (a header line
//! such as `time_s,accel_x,accel_y`, then one row per sample, numbers in Rust's shortest
//! round-trip format so that reading back gives bit-identical values) and `.wav` (32-bit
//! IEEE float, one channel per column, with a [`WavNormalization`] choice).
//!
//! Malformed or truncated files return [`FormatError`] (wrapped in [`Error`]), never a
//! panic.
//!
//! ```
//! use bearing_io as io;
//! # fn main() -> Result<(), bearing_io::Error> {
//! let dir = std::env::temp_dir().join("bv-io-doc");
//! std::fs::create_dir_all(&dir)?;
//! let x: Vec<f64> = (0..100).map(|i| (i as f64 * 0.1).sin()).collect();
//! let path = dir.join("x.npy");
//! io::write_npy(&path, &x)?;
//! assert_eq!(io::read_npy(&path)?, x);
//! # Ok(())
//! # }
//! ```

#![forbid(unsafe_code)]
#![deny(missing_docs)]

use std::path::Path;

mod csv;
mod mat;
mod npy;
mod wav;

pub use self::csv::{read_csv, read_csv_from, write_csv, write_csv_to, CsvColumn, CsvSignal};
pub use self::mat::{
    mat_keys, read_mat, read_mat_bytes, MatArrayError, MatError, MAX_INFLATED_BYTES, MAX_MAT_DEPTH,
    MAX_MAT_ENTRIES, MAX_MAT_PATH_BYTES,
};
pub use self::npy::{
    npz_keys, read_npy, read_npy_column, read_npy_from, read_npz, read_npz_from, read_npz_text,
    write_npy, write_npy_columns, write_npy_to, write_npz, write_npz_to, NpzArray,
};
pub use self::wav::{read_wav, read_wav_from, write_wav, WavNormalization, WavSignal};

/// An error of reading or writing a signal file: the operating system's, or the file's
/// content ([`FormatError`], which is open to new cases). The two cases are closed, so
/// that callers can map them one to one.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Operating-system I/O error (file not found, permission denied, disk full, ...).
    #[error("I/O error: {0}")]
    Io(#[from] std::io::Error),
    /// The content of a file is malformed or unsupported.
    #[error(transparent)]
    Format(#[from] FormatError),
}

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
    /// The requested array is not in the file (`.npz` archive).
    #[error("key `{key}` not found in the file (available: {available:?})")]
    MissingKey {
        /// The key asked for.
        key: String,
        /// The keys the archive holds.
        available: Vec<String>,
    },
    /// A key matches several arrays of the file.
    #[error("key `{key}` matches several arrays: {candidates:?}; give one of them as the key")]
    AmbiguousKey {
        /// The key asked for.
        key: String,
        /// The arrays it matches.
        candidates: Vec<String>,
    },
    /// The file holds several signals and no key chose one.
    #[error("the file holds several signals {candidates:?}; choose one with a key")]
    KeyNeeded {
        /// The signals the file holds.
        candidates: Vec<String>,
    },
    /// A MATLAB `.mat` file problem.
    #[error(transparent)]
    Mat(#[from] MatError),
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
    /// The file's extension is none that [`read_signal`] reads ([`SIGNAL_EXTENSIONS`]).
    #[error("`file` = {}: unknown extension `{extension}` (expected one of {:?})", path.display(), SIGNAL_EXTENSIONS)]
    UnknownExtension {
        /// The file.
        path: std::path::PathBuf,
        /// Its extension, lower case.
        extension: String,
    },
    /// The key must be a column or channel index for this kind of file.
    #[error("`key` = {key}: must be a {what} index (0, 1, ...) for .{extension} files")]
    KeyNotAnIndex {
        /// The key given.
        key: String,
        /// What it indexes (`column`, `channel`).
        what: &'static str,
        /// The file's extension.
        extension: String,
    },
}

/// The common length of equal-length columns to be written.
fn check_columns(columns: &[&[f64]]) -> Result<usize, Error> {
    let lens: Vec<usize> = columns.iter().map(|c| c.len()).collect();
    match lens.first() {
        None => Err(FormatError::Empty.into()),
        Some(&n) if lens.iter().all(|&l| l == n) => Ok(n),
        Some(_) => Err(FormatError::RaggedColumns(lens).into()),
    }
}

/// A value a file states about its signal, and where in the file it was found.
#[derive(Debug, Clone, PartialEq)]
pub struct FileValue {
    value: f64,
    source: String,
}

impl FileValue {
    fn new(value: f64, source: impl Into<String>) -> Self {
        Self {
            value,
            source: source.into(),
        }
    }

    /// The value, in the unit of the accessor that returned it.
    pub fn value(&self) -> f64 {
        self.value
    }

    /// Where it was found, e.g. `"WAVE header"`.
    pub fn source(&self) -> &str {
        &self.source
    }
}

/// One signal read by [`read_signal`], with what the file says about it.
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    samples: Vec<f64>,
    key: String,
    sample_rate_hz: Option<FileValue>,
    rpm: Option<FileValue>,
}

impl Record {
    fn new(samples: Vec<f64>, key: impl Into<String>) -> Self {
        Self {
            samples,
            key: key.into(),
            sample_rate_hz: None,
            rpm: None,
        }
    }

    fn with_sample_rate_hz(mut self, value: f64, source: impl Into<String>) -> Self {
        self.sample_rate_hz = Some(FileValue::new(value, source));
        self
    }

    fn with_rpm(mut self, value: f64, source: impl Into<String>) -> Self {
        self.rpm = Some(FileValue::new(value, source));
        self
    }

    /// The samples, converted to `f64` by the rules of the [module docs](self).
    pub fn samples(&self) -> &[f64] {
        &self.samples
    }

    /// The samples, by value.
    pub fn into_samples(self) -> Vec<f64> {
        self.samples
    }

    /// What was read: the array name (`.npz`, `.mat`), the column or channel, e.g. `"DE"`,
    /// `"X097_DE_time"`, `"bearing.gs"`, `"column 0"`, `"channel 1"`, `"whole array"`.
    pub fn key(&self) -> &str {
        &self.key
    }

    /// The sample rate in Hz, if the file states it (the header of a `.wav`, a `sr` or `fs`
    /// beside the signal in a `.mat`, e.g. MFPT's `bearing.sr`, the `meta` of a simulated
    /// `.npz`).
    pub fn sample_rate_hz(&self) -> Option<&FileValue> {
        self.sample_rate_hz.as_ref()
    }

    /// The shaft speed in rpm, if the file states it (a `.mat`: CWRU's `X097RPM`, MFPT's
    /// `bearing.rate` in Hz × 60; the `meta` of a simulated `.npz`: the mean speed).
    pub fn rpm(&self) -> Option<&FileValue> {
        self.rpm.as_ref()
    }
}

/// Key of the JSON text the `simulate` example and the dataset engine store in their
/// `.npz` records (every parameter of the record).
pub const NPZ_META_KEY: &str = "meta";

/// `record` with the sample rate and the shaft speed of a simulated `.npz` (its
/// [`NPZ_META_KEY`] text: `scenario.sample_rate_hz`, `scenario.shaft_rpm`, the mean
/// speed of a speed profile), when it holds them; unchanged otherwise.
fn with_simulation_meta(record: Record, path: &Path) -> Record {
    let Some(meta) = read_npz_text(path, NPZ_META_KEY)
        .ok()
        .and_then(|t| serde_json::from_str::<serde_json::Value>(&t).ok())
    else {
        return record;
    };
    let scenario = &meta["scenario"];
    let positive = |v: &serde_json::Value| v.as_f64().filter(|x| x.is_finite() && *x > 0.0);
    let source = "meta of the .npz";
    let record = match positive(&scenario["sample_rate_hz"]) {
        Some(fs) => record.with_sample_rate_hz(fs, source),
        None => record,
    };
    match positive(&scenario["shaft_rpm"]) {
        Some(rpm) => record.with_rpm(rpm, source),
        None => record,
    }
}

/// The extensions [`read_signal`] reads (lower case).
pub const SIGNAL_EXTENSIONS: [&str; 5] = ["npz", "npy", "wav", "csv", "mat"];

/// Reads one signal from `path`, the reader chosen by the extension (case-insensitive):
///
/// | extension | `key` | default |
/// |---|---|---|
/// | `.npz` | array name, e.g. `DE`, `FE`, `BA` | `DE` |
/// | `.npy` | column index of a 2-D array | the whole 1-D / `(n, 1)` / `(1, n)` array |
/// | `.wav` | channel index | channel 0 |
/// | `.csv` | column name or index | column 0 |
/// | `.mat` | variable, struct field (`bearing.gs`) or unique suffix (`DE`) | the only signal, else `DE` |
///
/// # Errors
/// [`Error::Io`] if the file cannot be opened, [`FormatError::UnknownExtension`] for an
/// unknown extension, [`FormatError::KeyNotAnIndex`] for a `key` that is not an index where
/// one is needed, otherwise the reader's [`FormatError`].
pub fn read_signal(path: impl AsRef<Path>, key: Option<&str>) -> Result<Record, Error> {
    let path = path.as_ref();
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or_default()
        .to_ascii_lowercase();
    let index = |k: &str, what: &'static str| -> Result<usize, Error> {
        k.parse().map_err(|_| {
            Error::from(FormatError::KeyNotAnIndex {
                key: k.to_owned(),
                what,
                extension: ext.clone(),
            })
        })
    };
    match ext.as_str() {
        "npz" => {
            let k = key.unwrap_or("DE");
            Ok(with_simulation_meta(
                Record::new(read_npz(path, k)?, k),
                path,
            ))
        }
        "npy" => match key {
            None => Ok(Record::new(read_npy(path)?, "whole array")),
            Some(k) => {
                let col = index(k, "column")?;
                Ok(Record::new(
                    read_npy_column(path, col)?,
                    format!("column {col}"),
                ))
            }
        },
        "wav" => {
            let ch = key.map_or(Ok(0), |k| index(k, "channel"))?;
            let w = read_wav(path, ch)?;
            Ok(Record::new(w.samples, format!("channel {ch}"))
                .with_sample_rate_hz(w.sample_rate_hz, "WAVE header"))
        }
        "csv" => {
            let col = match key {
                None => CsvColumn::Index(0),
                Some(k) => k
                    .parse::<usize>()
                    .map(CsvColumn::Index)
                    .unwrap_or_else(|_| CsvColumn::Name(k.to_owned())),
            };
            let samples = read_csv(path, &col, None)?.samples;
            Ok(Record::new(samples, format!("column {col}")))
        }
        "mat" => read_mat(path, key),
        other => Err(FormatError::UnknownExtension {
            path: path.to_owned(),
            extension: other.to_owned(),
        }
        .into()),
    }
}
