//! MATLAB level-5 `.mat` files (MATLAB's `-v6` and `-v7`, compressed or not; SciPy's
//! `savemat`), read by a parser of this module that checks every length against the
//! bytes it has and never panics.
//!
//! What is read and how a key selects it: [`read_mat`].
//!
//! # The container (MathWorks, *MAT-File Format*, "Level 5 MAT-File Format")
//!
//! A 128-byte header (116 bytes of text, an 8-byte subsystem offset, the version `0x0100`
//! and the endian indicator `IM`/`MI`), then data elements. Each element is a tag (data
//! type and byte count, two 32-bit words in the file's byte order) and its data, padded
//! to a multiple of 8 bytes; a tag whose first word has a non-zero upper half is the
//! *small data element* format (byte count in the upper 16 bits, type in the lower, up
//! to 4 bytes of data in the tag's second word). A top-level element is a variable,
//! `miMATRIX` (14), or an `miCOMPRESSED` (15) zlib stream holding one `miMATRIX`. An
//! array is the sub-elements array flags (`miUINT32`: class in the low byte, complex
//! `0x0800`, logical `0x0200`), dimensions (`miINT32`; `miUINT32` is taken too), name
//! (`miINT8`; `miUTF8` is taken too), then by class:
//! the real (and imaginary) part in any numeric data type for numeric classes, the field
//! name length and names then one `miMATRIX` per field for a scalar struct. The real
//! part holds exactly `∏ dimensions` values; each is converted to `f64` by value and
//! then to the array's class (MATLAB stores e.g. a `double` array of small integers as
//! `miUINT8`).
//!
//! # Malformed files
//!
//! Every problem is a [`MatError`] naming what is wrong and at which byte: the header,
//! each element's tag and length, the compressed streams and the arrays' sub-elements
//! are checked, so a truncated, corrupt or garbage file is reported as such, never as a
//! panic. Cell, sparse, character and object arrays and struct arrays of several
//! elements are recognised by their class and not parsed further. Memory is bounded by
//! the input: no length field drives an allocation, a compressed variable inflates to
//! at most its stated size and all of them together to at most
//! [`MAX_INFLATED_BYTES`]; structs nest at most [`MAX_MAT_DEPTH`] levels; a file holds at
//! most [`MAX_MAT_ENTRIES`] variables and fields. Only the selected array (and the
//! scalars beside it) is converted to `f64`.

use std::io::Read;
use std::path::Path;

use super::{FormatError, Record};
use crate::Error;

/// A problem particular to MATLAB files (wrapped in [`FormatError::Mat`]).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum MatError {
    /// Neither a level-5 header, nor a v7.3 (HDF5) nor a v4 file.
    #[error("not a MATLAB .mat file (no `MATLAB 5.0 MAT-file` header)")]
    NotMat,
    /// A MATLAB v7.3 file: an HDF5 container, not read here.
    #[error(
        "MATLAB v7.3 file (an HDF5 container), which this reader does not read; convert it \
         to v7: in MATLAB `S = load('file.mat'); save('file_v7.mat', '-struct', 'S', '-v7')`, \
         or in Python read the arrays with h5py and write them with \
         `scipy.io.savemat('file_v7.mat', arrays)`"
    )]
    Version73,
    /// A MATLAB v4 file: the old container, not read here.
    #[error(
        "MATLAB v4 file, which this reader does not read; save it again as level 5: in \
         MATLAB `save('file_v7.mat', ..., '-v7')`, in Python \
         `scipy.io.savemat('file_v7.mat', scipy.io.loadmat('file.mat'))`"
    )]
    Version4,
    /// The file ends inside its header or inside a variable.
    #[error(
        "truncated .mat file: {what} at byte {offset} needs {needed} bytes, {available} remain"
    )]
    Truncated {
        /// What was being read (`header`, `element tag`, `variable`).
        what: &'static str,
        /// Byte offset of that part.
        offset: usize,
        /// Bytes it needs.
        needed: u64,
        /// Bytes left in the file.
        available: usize,
    },
    /// A top-level element is neither an array (`miMATRIX`) nor a compressed one, or a
    /// compressed one does not hold an array.
    #[error(
        "malformed .mat file: element at byte {offset} has data type {data_type} \
         (expected 14, miMATRIX, or 15, miCOMPRESSED holding an miMATRIX)"
    )]
    Element {
        /// Byte offset of the element's tag.
        offset: usize,
        /// The data type found (15 for a compressed element that holds no array).
        data_type: u32,
    },
    /// A compressed variable does not decompress (truncated or corrupt zlib stream).
    #[error("malformed .mat file: the compressed variable at byte {offset} does not decompress")]
    Decompress {
        /// Byte offset of the element's tag.
        offset: usize,
        /// The zlib error.
        #[source]
        source: std::io::Error,
    },
    /// A compressed variable states more inflated bytes than the reader allows
    /// ([`MAX_INFLATED_BYTES`] for the whole file).
    #[error(
        "the compressed variable at byte {offset} states {claimed} inflated bytes, over \
         the reader's limit ({available} of {MAX_INFLATED_BYTES} left for the file)"
    )]
    TooLarge {
        /// Byte offset of the element's tag.
        offset: usize,
        /// The inflated size its array's tag states.
        claimed: u64,
        /// What is left of [`MAX_INFLATED_BYTES`] after the file's earlier variables.
        available: u64,
    },
    /// A variable's content does not follow the level-5 layout.
    #[error("malformed .mat file: the variable at byte {offset}: {problem}")]
    Malformed {
        /// Byte offset of the variable's (top-level element's) tag in the file.
        offset: usize,
        /// What is wrong in it, and where inside it.
        problem: MatArrayError,
    },
    /// The selected variable is not a numeric array.
    #[error("`{key}` is {found}, not a numeric array")]
    NotNumeric {
        /// The variable or field.
        key: String,
        /// What it is, e.g. `"a character array"`, `"a cell array"`.
        found: &'static str,
    },
    /// The selected array is complex.
    #[error("`{key}` is a complex array; a signal must be real")]
    Complex {
        /// The variable or field.
        key: String,
    },
}

/// What is wrong inside a variable ([`MatError::Malformed`]). Offsets count from the
/// variable's tag: in the file for an `miMATRIX` variable, in the inflated stream for an
/// `miCOMPRESSED` one.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum MatArrayError {
    /// A part ends beyond its array.
    #[error("{part} at byte {offset} needs {needed} bytes, {available} remain")]
    Truncated {
        /// The part (`array flags`, `dimensions`, `real part`, ...).
        part: &'static str,
        /// Its offset in the variable.
        offset: usize,
        /// Bytes it needs.
        needed: u64,
        /// Bytes left in its array.
        available: usize,
    },
    /// A small data element states more than the 4 bytes it can hold.
    #[error("{part} at byte {offset} is a small data element of {size} bytes (at most 4)")]
    SmallElement {
        /// The part.
        part: &'static str,
        /// Its offset in the variable.
        offset: usize,
        /// The byte count it states.
        size: u32,
    },
    /// A part has a data type it cannot have.
    #[error("{part} at byte {offset} has data type {found} (expected {expected})")]
    DataType {
        /// The part.
        part: &'static str,
        /// Its offset in the variable.
        offset: usize,
        /// The data type found.
        found: u32,
        /// What the format allows there.
        expected: &'static str,
    },
    /// A part's byte count is not a whole number of its values.
    #[error(
        "{part} at byte {offset} holds {bytes} bytes, not a whole number of {size}-byte values"
    )]
    Ragged {
        /// The part.
        part: &'static str,
        /// Its offset in the variable.
        offset: usize,
        /// Its byte count.
        bytes: usize,
        /// The size of one value.
        size: usize,
    },
    /// The array class is not one of MATLAB's (1 to 17).
    #[error("array at byte {offset} has class {class} (expected 1 to 17)")]
    Class {
        /// The array's offset in the variable.
        offset: usize,
        /// The class found.
        class: u32,
    },
    /// Negative dimensions, none, or more elements than a 64-bit count holds.
    #[error("dimensions {dims:?} at byte {offset} (expected at least one, none negative)")]
    Dimensions {
        /// Their offset in the variable.
        offset: usize,
        /// The dimensions found.
        dims: Vec<i32>,
    },
    /// The real or imaginary part does not hold one value per element.
    #[error(
        "{part} at byte {offset} holds {found} values, the dimensions {dims:?} need {expected}"
    )]
    Count {
        /// `real part` or `imaginary part`.
        part: &'static str,
        /// Its offset in the variable.
        offset: usize,
        /// Values found.
        found: u64,
        /// Values the dimensions need.
        expected: u64,
        /// The dimensions.
        dims: Vec<u64>,
    },
    /// The struct's field names are not a whole number of names of the stated length.
    #[error("field names at byte {offset}: {bytes} bytes for names of {length} bytes")]
    FieldNames {
        /// Their offset in the variable.
        offset: usize,
        /// The stated name length.
        length: i64,
        /// The byte count of the names.
        bytes: usize,
    },
    /// Structs nested deeper than [`MAX_MAT_DEPTH`].
    #[error("struct at byte {offset} nested deeper than {MAX_MAT_DEPTH} levels")]
    Depth {
        /// The struct's offset in the variable.
        offset: usize,
    },
    /// More variables and fields than [`MAX_MAT_ENTRIES`], or their paths longer than
    /// [`MAX_MAT_PATH_BYTES`] together.
    #[error(
        "field at byte {offset}: more than {MAX_MAT_ENTRIES} variables and fields or \
         {MAX_MAT_PATH_BYTES} bytes of their names in the file"
    )]
    TooManyEntries {
        /// The field's offset in the variable.
        offset: usize,
    },
}

impl From<MatError> for Error {
    fn from(e: MatError) -> Self {
        FormatError::Mat(e).into()
    }
}

/// How deep structs may nest (a struct's field being level 1). MFPT and Paderborn use
/// 1 to 3 levels; the limit keeps the recursion's stack bounded.
pub const MAX_MAT_DEPTH: usize = 32;

/// The most bytes the compressed variables of one file may inflate to, together (1 GiB).
pub const MAX_INFLATED_BYTES: u64 = 1 << 30;

/// The most variables and struct fields one file may hold.
pub const MAX_MAT_ENTRIES: usize = 1 << 20;

/// The most bytes the paths of a file's variables and fields (`bearing.gs`) may take
/// together (64 MiB).
pub const MAX_MAT_PATH_BYTES: usize = 64 << 20;

/// Reads one signal from a MATLAB level-5 `.mat` file.
///
/// * **Arrays**: numeric arrays of any real class (`double`, `single`, `int8`..`int64`,
///   `uint8`..`uint64`, `logical`) convert to `f64` **by value**, as NumPy integers do
///   (64-bit integers beyond 2^53 round to the nearest `f64`). One signal is a vector:
///   `n×1`, `1×n` (or `1×1`). Complex, character, cell and sparse arrays, and matrices,
///   give typed errors.
/// * **Keys**: a variable by name (`x`), a field of a scalar struct by path (`bearing.gs`,
///   MFPT's layout), or by suffix when one array only matches: `DE` selects CWRU's
///   `X097_DE_time` (names ending `_DE` or `_DE_time`), `gs` selects `bearing.gs` (paths
///   ending `.gs`). Several matches give [`FormatError::AmbiguousKey`] listing them.
///   Without a key: the file's only signal (array of more than one element), or else the
///   unique `DE` match, as for CWRU's `.npz`.
/// * **Metadata** next to the signal: the sample rate from a scalar `sr` or `fs` (any
///   case) in the same struct or at the top level (MFPT's `bearing.sr`); the shaft speed
///   from a scalar `rpm`, or `rate` in Hz times 60 (MFPT's `bearing.rate`), or CWRU's
///   `X097RPM` beside `X097_DE_time`. [`Record::sample_rate_hz`] and [`Record::rpm`] say
///   where each was found.
/// * **Other containers**: MATLAB v7.3 files (HDF5) and v4 files are recognised and
///   rejected with [`MatError::Version73`] / [`MatError::Version4`], which say how to
///   convert them.
/// * **Malformed files** give a [`MatError`] naming what is wrong and its byte offset,
///   never a panic; no length field drives an allocation, and the limits
///   [`MAX_INFLATED_BYTES`], [`MAX_MAT_DEPTH`], [`MAX_MAT_ENTRIES`] and
///   [`MAX_MAT_PATH_BYTES`] bound the memory and the recursion.
///
/// # Errors
/// [`Error::Io`] if the file cannot be read, [`MatError`] for a file that is not a
/// readable level-5 file or whose selection is not a real vector,
/// [`FormatError::MissingKey`], [`FormatError::AmbiguousKey`],
/// [`FormatError::KeyNeeded`], [`FormatError::UnsupportedShape`], [`FormatError::Empty`].
pub fn read_mat(path: impl AsRef<Path>, key: Option<&str>) -> Result<Record, Error> {
    read_mat_bytes(&std::fs::read(path)?, key)
}

/// As [`read_mat`], from the bytes of a file.
///
/// # Errors
/// As [`read_mat`], without [`Error::Io`].
pub fn read_mat_bytes(bytes: &[u8], key: Option<&str>) -> Result<Record, Error> {
    let file = parse(bytes)?;
    let (path, array) = select(&file.entries, key)?;
    let mut record = Record::new(to_signal(&file, path, array)?, path);
    if let Some((hz, source)) = sample_rate_of(&file, path) {
        record = record.with_sample_rate_hz(hz, source);
    }
    if let Some((rpm, source)) = rpm_of(&file, path) {
        record = record.with_rpm(rpm, source);
    }
    Ok(record)
}

/// The numeric arrays of a `.mat` file by key: variable names and struct-field paths such
/// as `bearing.gs`, in file order.
///
/// # Errors
/// As [`read_mat`].
pub fn mat_keys(path: impl AsRef<Path>) -> Result<Vec<String>, Error> {
    Ok(parse(&std::fs::read(path)?)?
        .entries
        .into_iter()
        .filter(|(_, e)| matches!(e, Entry::Numeric(_)))
        .map(|(p, _)| p)
        .collect())
}

const HEADER: usize = 128;
const HDF5_SIGNATURE: &[u8] = b"\x89HDF\r\n\x1a\n";

/// Data types (`mi*`) of the level-5 format.
mod mi {
    pub const INT8: u32 = 1;
    pub const UINT8: u32 = 2;
    pub const INT16: u32 = 3;
    pub const UINT16: u32 = 4;
    pub const INT32: u32 = 5;
    pub const UINT32: u32 = 6;
    pub const SINGLE: u32 = 7;
    pub const DOUBLE: u32 = 9;
    pub const INT64: u32 = 12;
    pub const UINT64: u32 = 13;
    pub const MATRIX: u32 = 14;
    pub const COMPRESSED: u32 = 15;
    pub const UTF8: u32 = 16;
}

/// Array classes (`mx*_CLASS`) of the level-5 format.
mod mx {
    pub const CELL: u32 = 1;
    pub const STRUCT: u32 = 2;
    pub const OBJECT: u32 = 3;
    pub const CHAR: u32 = 4;
    pub const SPARSE: u32 = 5;
    pub const DOUBLE: u32 = 6;
    pub const SINGLE: u32 = 7;
    pub const INT8: u32 = 8;
    pub const UINT8: u32 = 9;
    pub const INT16: u32 = 10;
    pub const UINT16: u32 = 11;
    pub const INT32: u32 = 12;
    pub const UINT32: u32 = 13;
    pub const UINT64: u32 = 15;
    pub const FUNCTION: u32 = 16;
    pub const OPAQUE: u32 = 17;
}

/// Array flags: the complex bit.
const COMPLEX_FLAG: u32 = 0x0800;

/// The bytes a parsed file's arrays point into: the file itself, or one inflated
/// compressed variable.
#[derive(Clone, Copy)]
enum Buffer {
    File,
    Inflated(usize),
}

/// A real or complex numeric array: where its real part lies, not yet converted.
struct Array {
    dims: Vec<u64>,
    complex: bool,
    class: u32,
    data_type: u32,
    buffer: Buffer,
    start: usize,
    len: usize,
}

/// What a key can name.
enum Entry {
    Numeric(Array),
    Other(&'static str),
}

/// A parsed file: its variables and fields by path, and the bytes they point into.
struct MatFile<'a> {
    bytes: &'a [u8],
    inflated: Vec<Vec<u8>>,
    order: Order,
    entries: Vec<(String, Entry)>,
}

impl MatFile<'_> {
    /// The real part of `a`, every value converted by value to `f64` through the
    /// array's class.
    fn values(&self, a: &Array) -> Vec<f64> {
        let buffer = match a.buffer {
            Buffer::File => self.bytes,
            Buffer::Inflated(i) => self.inflated.get(i).map_or(&[][..], Vec::as_slice),
        };
        let data = a
            .start
            .checked_add(a.len)
            .and_then(|end| buffer.get(a.start..end))
            .unwrap_or_default();
        self.order
            .values(a.data_type, data)
            .into_iter()
            .map(|v| to_class(a.class, v))
            .collect()
    }
}

/// The file's byte order.
#[derive(Clone, Copy)]
struct Order {
    big: bool,
}

impl Order {
    fn u32(self, b: [u8; 4]) -> u32 {
        if self.big {
            u32::from_be_bytes(b)
        } else {
            u32::from_le_bytes(b)
        }
    }

    /// The 32-bit word at `at` in `bytes`, if it is there.
    fn word(self, bytes: &[u8], at: usize) -> Option<u32> {
        let end = at.checked_add(4)?;
        let b: [u8; 4] = bytes.get(at..end)?.try_into().ok()?;
        Some(self.u32(b))
    }

    /// The values of numeric data of type `data_type`, converted to `f64` by value
    /// (none for a type that is not numeric).
    fn values(self, data_type: u32, data: &[u8]) -> Vec<f64> {
        fn each<const N: usize>(data: &[u8], f: impl Fn([u8; N]) -> f64) -> Vec<f64> {
            data.chunks_exact(N)
                .filter_map(|c| <[u8; N]>::try_from(c).ok())
                .map(f)
                .collect()
        }
        let big = self.big;
        macro_rules! by_value {
            ($t:ty) => {
                each(data, |b| {
                    (if big {
                        <$t>::from_be_bytes(b)
                    } else {
                        <$t>::from_le_bytes(b)
                    }) as f64
                })
            };
        }
        match data_type {
            mi::INT8 => by_value!(i8),
            mi::UINT8 => by_value!(u8),
            mi::INT16 => by_value!(i16),
            mi::UINT16 => by_value!(u16),
            mi::INT32 => by_value!(i32),
            mi::UINT32 => by_value!(u32),
            mi::SINGLE => by_value!(f32),
            mi::DOUBLE => by_value!(f64),
            mi::INT64 => by_value!(i64),
            mi::UINT64 => by_value!(u64),
            _ => Vec::new(),
        }
    }
}

/// The size in bytes of one value of a numeric data type.
fn value_size(data_type: u32) -> Option<usize> {
    match data_type {
        mi::INT8 | mi::UINT8 => Some(1),
        mi::INT16 | mi::UINT16 => Some(2),
        mi::INT32 | mi::UINT32 | mi::SINGLE => Some(4),
        mi::DOUBLE | mi::INT64 | mi::UINT64 => Some(8),
        _ => None,
    }
}

/// A value converted to the array's class, as MATLAB converts stored data to it
/// (float to integer saturates; `double` and the 64-bit classes keep the `f64`).
fn to_class(class: u32, v: f64) -> f64 {
    match class {
        mx::SINGLE => f64::from(v as f32),
        mx::INT8 => f64::from(v as i8),
        mx::UINT8 => f64::from(v as u8),
        mx::INT16 => f64::from(v as i16),
        mx::UINT16 => f64::from(v as u16),
        mx::INT32 => f64::from(v as i32),
        mx::UINT32 => f64::from(v as u32),
        _ => v,
    }
}

/// Checks the container and parses every variable into entries by path.
fn parse(bytes: &[u8]) -> Result<MatFile<'_>, MatError> {
    let order = check_container(bytes)?;
    let end = data_end(bytes, order);
    // the variables, without the subsystem data after them
    let bytes = bytes.get(..end).unwrap_or(bytes);
    let mut file = MatFile {
        bytes,
        inflated: Vec::new(),
        order,
        entries: Vec::new(),
    };
    let mut budget = Budget::default();
    let mut inflated_total = 0u64;
    let mut pos = HEADER;
    while pos < end {
        let available = end - pos;
        let truncated = |what, needed: u64| MatError::Truncated {
            what,
            offset: pos,
            needed,
            available,
        };
        let (Some(data_type), Some(size)) = (order.word(bytes, pos), order.word(bytes, pos + 4))
        else {
            return Err(truncated("element tag", 8));
        };
        let body = (pos + 8)
            .checked_add(size as usize)
            .filter(|&e| e <= end)
            .and_then(|e| bytes.get(pos + 8..e))
            .ok_or_else(|| truncated("variable", 8 + u64::from(size)))?;
        let malformed = |problem| MatError::Malformed {
            offset: pos,
            problem,
        };
        match data_type {
            mi::MATRIX => {
                let matrix = Matrix {
                    bytes: body,
                    pos: 0,
                    base: 8,
                    origin: pos,
                    buffer: Buffer::File,
                    order,
                };
                matrix
                    .read(String::new(), 0, &mut file.entries, &mut budget)
                    .map_err(malformed)?;
                // padded to 8 bytes (a file may end without the padding)
                pos = (pos + 8 + body.len())
                    .checked_next_multiple_of(8)
                    .unwrap_or(end);
            }
            mi::COMPRESSED => {
                let left = MAX_INFLATED_BYTES.saturating_sub(inflated_total);
                let element = inflate(body, order, pos, left)?;
                inflated_total = inflated_total.saturating_add(element.len() as u64);
                let matrix = Matrix {
                    bytes: element.get(8..).unwrap_or_default(),
                    pos: 0,
                    base: 8,
                    origin: 0,
                    buffer: Buffer::Inflated(file.inflated.len()),
                    order,
                };
                matrix
                    .read(String::new(), 0, &mut file.entries, &mut budget)
                    .map_err(malformed)?;
                file.inflated.push(element);
                // compressed elements are not padded
                pos += 8 + body.len();
            }
            other => {
                return Err(MatError::Element {
                    offset: pos,
                    data_type: other,
                })
            }
        }
    }
    Ok(file)
}

/// Where the variables end: the file's end, or the subsystem offset (MATLAB objects'
/// data, not read here) when the header states one.
fn data_end(bytes: &[u8], order: Order) -> usize {
    let Some(subsystem) = bytes
        .get(116..124)
        .and_then(|s| <[u8; 8]>::try_from(s).ok())
    else {
        return bytes.len();
    };
    if subsystem.iter().all(|&b| b == 0 || b == b' ') {
        return bytes.len();
    }
    let offset = if order.big {
        u64::from_be_bytes(subsystem)
    } else {
        u64::from_le_bytes(subsystem)
    };
    usize::try_from(offset)
        .ok()
        .filter(|&o| o >= HEADER)
        .unwrap_or(bytes.len())
        .min(bytes.len())
}

/// The `miMATRIX` element (tag included) of a compressed variable at byte `offset`: the
/// zlib stream must inflate to an `miMATRIX` tag and its whole body (a corrupt stream is
/// [`MatError::Decompress`]); `left` bytes may be inflated. Memory grows with the data
/// actually inflated, never beyond the byte count the tag states nor `left`.
fn inflate(stream: &[u8], order: Order, offset: usize, left: u64) -> Result<Vec<u8>, MatError> {
    let decompress = |source| MatError::Decompress { offset, source };
    let mut z = flate2::read::ZlibDecoder::new(stream);
    let mut tag = [0u8; 8];
    z.read_exact(&mut tag).map_err(decompress)?;
    let (Some(data_type), Some(size)) = (order.word(&tag, 0), order.word(&tag, 4)) else {
        return Err(MatError::Element {
            offset,
            data_type: mi::COMPRESSED,
        });
    };
    if data_type != mi::MATRIX {
        return Err(MatError::Element {
            offset,
            data_type: mi::COMPRESSED,
        });
    }
    let claimed = 8 + u64::from(size);
    if claimed > left {
        return Err(MatError::TooLarge {
            offset,
            claimed,
            available: left,
        });
    }
    let mut element = tag.to_vec();
    (&mut z)
        .take(u64::from(size))
        .read_to_end(&mut element)
        .map_err(decompress)?;
    if (element.len() as u64) < claimed {
        return Err(MatError::Malformed {
            offset,
            problem: MatArrayError::Truncated {
                part: "compressed array",
                offset: 0,
                needed: claimed,
                available: element.len(),
            },
        });
    }
    // The rest of the stream (normally nothing but its checksum) must decompress too;
    // at most what is left of the budget is inflated (into nothing).
    std::io::copy(
        &mut (&mut z).take(left.saturating_sub(claimed)),
        &mut std::io::sink(),
    )
    .map_err(decompress)?;
    Ok(element)
}

/// How many more entries and path bytes a file may hold.
#[derive(Default)]
struct Budget {
    entries: usize,
    path_bytes: usize,
}

impl Budget {
    /// Counts one entry with path `path`, or says the file holds too many.
    fn take(&mut self, path: &str, offset: usize) -> Result<(), MatArrayError> {
        self.entries += 1;
        self.path_bytes = self.path_bytes.saturating_add(path.len());
        if self.entries > MAX_MAT_ENTRIES || self.path_bytes > MAX_MAT_PATH_BYTES {
            return Err(MatArrayError::TooManyEntries { offset });
        }
        Ok(())
    }
}

/// One data element inside an array: its type, its data and where it starts.
struct Element<'a> {
    data_type: u32,
    data: &'a [u8],
    /// Offset of the data in the array's bytes.
    start: usize,
}

/// A reader of one `miMATRIX` element's sub-elements.
struct Matrix<'a> {
    /// The element's data (after its tag).
    bytes: &'a [u8],
    /// The position of the next sub-element in `bytes`.
    pos: usize,
    /// Offset of `bytes` in the variable (from the variable's tag), for errors.
    base: usize,
    /// Offset of the variable's tag in its buffer (the file's position for an
    /// uncompressed variable, 0 for an inflated one).
    origin: usize,
    /// The buffer `bytes` lies in.
    buffer: Buffer,
    order: Order,
}

impl<'a> Matrix<'a> {
    fn remaining(&self) -> &'a [u8] {
        self.bytes.get(self.pos..).unwrap_or_default()
    }

    /// The offset in the variable of the next sub-element.
    fn here(&self) -> usize {
        self.base.saturating_add(self.pos)
    }

    fn truncated(&self, part: &'static str, needed: u64) -> MatArrayError {
        MatArrayError::Truncated {
            part,
            offset: self.here(),
            needed,
            available: self.remaining().len(),
        }
    }

    /// The next sub-element (`part` names it in errors), in the full or the small
    /// data element format; the position moves past its padding.
    fn next(&mut self, part: &'static str) -> Result<Element<'a>, MatArrayError> {
        let rest = self.remaining();
        let (Some(first), Some(second)) = (self.order.word(rest, 0), self.order.word(rest, 4))
        else {
            return Err(self.truncated(part, 8));
        };
        if first >> 16 != 0 {
            // Small data element: byte count and type in one word, the data in the next.
            let size = first >> 16;
            let data = rest.get(4..4 + size as usize).filter(|_| size <= 4).ok_or(
                MatArrayError::SmallElement {
                    part,
                    offset: self.here(),
                    size,
                },
            )?;
            let start = self.pos + 4;
            self.pos += 8;
            return Ok(Element {
                data_type: first & 0xFFFF,
                data,
                start,
            });
        }
        let data = rest
            .get(8..)
            .and_then(|r| r.get(..second as usize))
            .ok_or_else(|| self.truncated(part, 8 + u64::from(second)))?;
        let start = self.pos + 8;
        self.pos = (start + data.len())
            .checked_next_multiple_of(8)
            .unwrap_or(usize::MAX)
            .min(self.bytes.len());
        Ok(Element {
            data_type: first,
            data,
            start,
        })
    }

    /// The next sub-element, which must be of type `data_type`.
    fn expect(
        &mut self,
        part: &'static str,
        data_type: u32,
        expected: &'static str,
    ) -> Result<Element<'a>, MatArrayError> {
        self.expect_one_of(part, [data_type, data_type], expected)
    }

    /// The next sub-element, which must be of one of the types `data_types`.
    fn expect_one_of(
        &mut self,
        part: &'static str,
        data_types: [u32; 2],
        expected: &'static str,
    ) -> Result<Element<'a>, MatArrayError> {
        let offset = self.here();
        let e = self.next(part)?;
        if !data_types.contains(&e.data_type) {
            return Err(MatArrayError::DataType {
                part,
                offset,
                found: e.data_type,
                expected,
            });
        }
        Ok(e)
    }

    /// The 32-bit integers of an `miINT32` sub-element (or `miUINT32`, as some writers
    /// store dimensions; values over `i32::MAX` then read as negative, an error).
    fn int32s(&mut self, part: &'static str) -> Result<Vec<i32>, MatArrayError> {
        let offset = self.here();
        let data = self
            .expect_one_of(part, [mi::INT32, mi::UINT32], "5, miINT32 (or 6, miUINT32)")?
            .data;
        if data.len() % 4 != 0 {
            return Err(MatArrayError::Ragged {
                part,
                offset,
                bytes: data.len(),
                size: 4,
            });
        }
        Ok(data
            .chunks_exact(4)
            .filter_map(|c| <[u8; 4]>::try_from(c).ok())
            .map(|c| self.order.u32(c) as i32)
            .collect())
    }

    /// The array's entries, under `path` (at the top level, `depth` 0, the array's own
    /// name; a struct's field is named by `path`).
    fn read(
        mut self,
        path: String,
        depth: usize,
        out: &mut Vec<(String, Entry)>,
        budget: &mut Budget,
    ) -> Result<(), MatArrayError> {
        let at = self.here();
        if self.bytes.is_empty() {
            // An empty miMATRIX: MATLAB's empty field or cell.
            budget.take(&path, at)?;
            out.push((path, Entry::Other("an object or empty value")));
            return Ok(());
        }
        let flags_at = self.here();
        let flags = self.expect("array flags", mi::UINT32, "6, miUINT32")?.data;
        let flags = match flags.get(..4).and_then(|f| <[u8; 4]>::try_from(f).ok()) {
            Some(f) if flags.len() == 8 => self.order.u32(f),
            _ => {
                return Err(MatArrayError::Ragged {
                    part: "array flags",
                    offset: flags_at,
                    bytes: flags.len(),
                    size: 8,
                })
            }
        };
        let class = flags & 0xFF;
        if !(mx::CELL..=mx::OPAQUE).contains(&class) {
            return Err(MatArrayError::Class { offset: at, class });
        }
        let dims_at = self.here();
        let raw_dims = self.int32s("dimensions")?;
        let bad_dims = || MatArrayError::Dimensions {
            offset: dims_at,
            dims: raw_dims.clone(),
        };
        let dims: Vec<u64> = raw_dims
            .iter()
            .map(|&d| u64::try_from(d).ok())
            .collect::<Option<Vec<u64>>>()
            .filter(|d| !d.is_empty())
            .ok_or_else(bad_dims)?;
        let count = dims
            .iter()
            .try_fold(1u64, |n, &d| n.checked_mul(d))
            .ok_or_else(bad_dims)?;
        let name = self
            .expect_one_of(
                "array name",
                [mi::INT8, mi::UTF8],
                "1, miINT8 (or 16, miUTF8)",
            )?
            .data;
        let path = if depth == 0 {
            String::from_utf8_lossy(name.split(|&b| b == 0).next().unwrap_or_default()).into_owned()
        } else {
            path
        };
        budget.take(&path, at)?;
        let entry = match class {
            mx::STRUCT if count == 1 => return self.fields(&path, depth, out, budget),
            mx::STRUCT => Entry::Other("a struct array"),
            mx::CELL => Entry::Other("a cell array"),
            mx::CHAR => Entry::Other("a character array"),
            mx::SPARSE => Entry::Other("a sparse array"),
            mx::DOUBLE..=mx::UINT64 => {
                let complex = flags & COMPLEX_FLAG != 0;
                let real = self.part("real part", count, &dims)?;
                if complex {
                    self.part("imaginary part", count, &dims)?;
                }
                Entry::Numeric(Array {
                    dims,
                    complex,
                    class,
                    data_type: real.data_type,
                    buffer: self.buffer,
                    start: self
                        .origin
                        .saturating_add(self.base)
                        .saturating_add(real.start),
                    len: real.data.len(),
                })
            }
            mx::OBJECT | mx::FUNCTION | mx::OPAQUE => Entry::Other("an object or empty value"),
            _ => return Err(MatArrayError::Class { offset: at, class }),
        };
        out.push((path, entry));
        Ok(())
    }

    /// The real or imaginary part: `count` numeric values.
    fn part(
        &mut self,
        part: &'static str,
        count: u64,
        dims: &[u64],
    ) -> Result<Element<'a>, MatArrayError> {
        let offset = self.here();
        let e = self.next(part)?;
        let size = value_size(e.data_type).ok_or(MatArrayError::DataType {
            part,
            offset,
            found: e.data_type,
            expected: "a numeric type (1 to 7, 9, 12 or 13)",
        })?;
        if e.data.len() % size != 0 {
            return Err(MatArrayError::Ragged {
                part,
                offset,
                bytes: e.data.len(),
                size,
            });
        }
        let found = (e.data.len() / size) as u64;
        if found != count {
            return Err(MatArrayError::Count {
                part,
                offset,
                found,
                expected: count,
                dims: dims.to_vec(),
            });
        }
        Ok(e)
    }

    /// The fields of a scalar struct at `path`: the field name length, the names, then
    /// one `miMATRIX` per field.
    fn fields(
        mut self,
        path: &str,
        depth: usize,
        out: &mut Vec<(String, Entry)>,
        budget: &mut Budget,
    ) -> Result<(), MatArrayError> {
        if depth >= MAX_MAT_DEPTH {
            return Err(MatArrayError::Depth {
                offset: self.base.saturating_sub(8),
            });
        }
        let length = match self.int32s("field name length")?.as_slice() {
            [n] => i64::from(*n),
            _ => -1,
        };
        let names_at = self.here();
        let names = self.expect("field names", mi::INT8, "1, miINT8")?.data;
        let width = usize::try_from(length)
            .ok()
            .filter(|&w| (w > 0 && names.len() % w == 0) || (w == 0 && names.is_empty()))
            .ok_or(MatArrayError::FieldNames {
                offset: names_at,
                length,
                bytes: names.len(),
            })?;
        for name in names.chunks(width.max(1)) {
            let name = String::from_utf8_lossy(name.split(|&b| b == 0).next().unwrap_or_default());
            let field_at = self.here();
            let field = self.expect("struct field", mi::MATRIX, "14, miMATRIX")?;
            let matrix = Matrix {
                bytes: field.data,
                pos: 0,
                base: self.base.saturating_add(field.start),
                origin: self.origin,
                buffer: self.buffer,
                order: self.order,
            };
            let field_path = format!("{path}.{name}");
            if field_path.len() > MAX_MAT_PATH_BYTES {
                return Err(MatArrayError::TooManyEntries { offset: field_at });
            }
            matrix.read(field_path, depth + 1, out, budget)?;
        }
        Ok(())
    }
}

/// Tells a level-5 file from v7.3 (HDF5), v4 and anything else; the byte order of a
/// level-5 file.
fn check_container(bytes: &[u8]) -> Result<Order, MatError> {
    let hdf5_at = |o: usize| bytes.get(o..o + HDF5_SIGNATURE.len()) == Some(HDF5_SIGNATURE);
    if bytes.starts_with(b"MATLAB 7.3") || hdf5_at(0) || hdf5_at(512) {
        return Err(MatError::Version73);
    }
    if !bytes.starts_with(b"MATLAB 5.0 MAT-file") {
        return Err(if looks_like_v4(bytes) {
            MatError::Version4
        } else {
            MatError::NotMat
        });
    }
    let Some(&[v0, v1, e0, e1]) = bytes.get(124..HEADER) else {
        return Err(MatError::Truncated {
            what: "header",
            offset: 0,
            needed: HEADER as u64,
            available: bytes.len(),
        });
    };
    let (version, order) = match [e0, e1] {
        [b'I', b'M'] => (u16::from_le_bytes([v0, v1]), Order { big: false }),
        [b'M', b'I'] => (u16::from_be_bytes([v0, v1]), Order { big: true }),
        _ => return Err(MatError::NotMat),
    };
    match version {
        0x0100 => Ok(order),
        0x0200 => Err(MatError::Version73),
        _ => Err(MatError::NotMat),
    }
}

/// A v4 file starts with five 32-bit integers: the type `MOPT` (M: byte order 0-4, O: 0,
/// P: precision 0-5, T: 0-2), rows, columns, imaginary flag (0/1) and name length.
fn looks_like_v4(bytes: &[u8]) -> bool {
    let Some(head) = bytes.get(..20) else {
        return false;
    };
    let ints: Vec<u32> = head
        .chunks_exact(4)
        .filter_map(|c| <[u8; 4]>::try_from(c).ok())
        .map(|c| u32::from_le_bytes(c).min(u32::from_be_bytes(c)))
        .collect();
    let &[mopt, _rows, _cols, imaginary, name_len] = ints.as_slice() else {
        return false;
    };
    let (m, o, p, t) = (mopt / 1000, mopt / 100 % 10, mopt / 10 % 10, mopt % 10);
    m <= 4 && o == 0 && p <= 5 && t <= 2 && imaginary <= 1 && (1..=64).contains(&name_len)
}

/// Number of elements of an array.
fn len(a: &Array) -> u64 {
    a.dims.iter().product()
}

/// The entry `key` names (see the module docs).
fn select<'e>(
    entries: &'e [(String, Entry)],
    key: Option<&str>,
) -> Result<(&'e str, &'e Array), Error> {
    let numeric = || {
        entries.iter().filter_map(|(p, e)| match e {
            Entry::Numeric(a) => Some((p.as_str(), a)),
            Entry::Other(_) => None,
        })
    };
    let by_suffix = |k: &str| -> Vec<(&'e str, &'e Array)> {
        let ends = [format!("_{k}"), format!("_{k}_time"), format!(".{k}")];
        numeric()
            .filter(|(p, _)| ends.iter().any(|e| p.ends_with(e.as_str())))
            .collect()
    };
    let names = |v: &[(&str, &Array)]| v.iter().map(|(p, _)| (*p).to_owned()).collect();
    let Some(k) = key else {
        let signals: Vec<_> = numeric().filter(|(_, a)| len(a) > 1).collect();
        return match (signals.as_slice(), by_suffix("DE").as_slice()) {
            ([one], _) | (_, [one]) => Ok(*one),
            _ => Err(FormatError::KeyNeeded {
                candidates: names(&signals),
            }
            .into()),
        };
    };
    if let Some((path, entry)) = entries.iter().find(|(p, _)| p == k) {
        return match entry {
            Entry::Numeric(a) => Ok((path.as_str(), a)),
            Entry::Other(found) => Err(MatError::NotNumeric {
                key: k.to_owned(),
                found,
            }
            .into()),
        };
    }
    match by_suffix(k).as_slice() {
        [one] => Ok(*one),
        [] => Err(FormatError::MissingKey {
            key: k.to_owned(),
            available: numeric().map(|(p, _)| p.to_owned()).collect(),
        }
        .into()),
        several => Err(FormatError::AmbiguousKey {
            key: k.to_owned(),
            candidates: names(several),
        }
        .into()),
    }
}

/// The samples of a real vector, converted by value.
fn to_signal(file: &MatFile<'_>, key: &str, a: &Array) -> Result<Vec<f64>, Error> {
    if a.complex {
        return Err(MatError::Complex {
            key: key.to_owned(),
        }
        .into());
    }
    if a.dims.iter().filter(|&&d| d != 1).count() > 1 {
        return Err(FormatError::UnsupportedShape(a.dims.clone()).into());
    }
    let samples = file.values(a);
    if samples.is_empty() {
        return Err(FormatError::Empty.into());
    }
    Ok(samples)
}

/// The value of a real scalar entry.
fn scalar_value(file: &MatFile<'_>, entry: &Entry) -> Option<f64> {
    match entry {
        Entry::Numeric(a) if len(a) == 1 && !a.complex => file.values(a).first().copied(),
        _ => None,
    }
}

/// The real scalar at `path`, if there is one.
fn scalar(file: &MatFile<'_>, path: &str) -> Option<f64> {
    file.entries
        .iter()
        .find_map(|(p, e)| (p == path).then(|| scalar_value(file, e)).flatten())
}

/// The real scalar beside `signal` (same struct, or the top level) whose name is one of
/// `names` (any case), with its path.
fn sibling(file: &MatFile<'_>, signal: &str, names: &[&str]) -> Option<(f64, String)> {
    let parent = signal.rsplit_once('.').map(|(p, _)| p);
    file.entries.iter().find_map(|(p, e)| {
        let (dir, name) = p
            .rsplit_once('.')
            .map_or((None, p.as_str()), |(d, n)| (Some(d), n));
        (dir == parent && names.iter().any(|n| n.eq_ignore_ascii_case(name)))
            .then(|| scalar_value(file, e).map(|v| (v, p.clone())))
            .flatten()
    })
}

/// The sample rate stated beside the signal.
fn sample_rate_of(file: &MatFile<'_>, signal: &str) -> Option<(f64, String)> {
    sibling(file, signal, &["sr", "fs"])
}

/// The shaft speed stated beside the signal, in rpm.
fn rpm_of(file: &MatFile<'_>, signal: &str) -> Option<(f64, String)> {
    if let Some(found) = sibling(file, signal, &["rpm"]) {
        return Some(found);
    }
    if let Some((hz, path)) = sibling(file, signal, &["rate"]) {
        return Some((60.0 * hz, format!("{path} (shaft rate in Hz) × 60")));
    }
    // CWRU: X097RPM beside X097_DE_time.
    let prefix = signal.split_once('_').map(|(p, _)| p)?;
    let name = format!("{prefix}RPM");
    scalar(file, &name).map(|v| (v, name))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A little-endian level-5 header.
    fn header() -> Vec<u8> {
        let mut h = b"MATLAB 5.0 MAT-file, written by the unit tests".to_vec();
        h.resize(116, b' ');
        h.extend_from_slice(&[0; 8]);
        h.extend_from_slice(&[0x00, 0x01, b'I', b'M']);
        h
    }

    /// A full-format element, padded.
    fn element(data_type: u32, data: &[u8]) -> Vec<u8> {
        let mut e = data_type.to_le_bytes().to_vec();
        e.extend_from_slice(&(data.len() as u32).to_le_bytes());
        e.extend_from_slice(data);
        e.resize(e.len().next_multiple_of(8), 0);
        e
    }

    /// A double column `name` of `values`, as an `miMATRIX` body.
    fn double_array(name: &str, values: &[f64]) -> Vec<u8> {
        let mut body = element(mi::UINT32, &[mx::DOUBLE as u8, 0, 0, 0, 0, 0, 0, 0]);
        let dims: Vec<u8> = [values.len() as i32, 1]
            .iter()
            .flat_map(|d| d.to_le_bytes())
            .collect();
        body.extend(element(mi::INT32, &dims));
        body.extend(element(mi::INT8, name.as_bytes()));
        let data: Vec<u8> = values.iter().flat_map(|v| v.to_le_bytes()).collect();
        body.extend(element(mi::DOUBLE, &data));
        body
    }

    #[test]
    fn v4_headers_are_recognised() {
        // scipy.io.savemat(format='4') of a 4×1 double `x`: type 0, 4 rows, 1 column,
        // real, name length 2.
        let mut v4 = Vec::new();
        for w in [0u32, 4, 1, 0, 2] {
            v4.extend_from_slice(&w.to_le_bytes());
        }
        assert!(looks_like_v4(&v4));
        assert!(matches!(check_container(&v4), Err(MatError::Version4)));
        assert!(!looks_like_v4(b"MATLAB 5.0 MAT-file, Platform: GLNXA64"));
        assert!(matches!(
            check_container(b"hello world"),
            Err(MatError::NotMat)
        ));
    }

    #[test]
    fn hand_written_array_and_small_elements() {
        let mut file = header();
        file.extend(element(mi::MATRIX, &double_array("sig", &[1.0, 2.5, -3.0])));
        let r = read_mat_bytes(&file, None).unwrap();
        assert_eq!((r.key(), r.samples()), ("sig", &[1.0, 2.5, -3.0][..]));
        // The same in big-endian order with the name as a small data element.
        let mut big = header();
        big[126..128].copy_from_slice(b"MI");
        big[124..126].copy_from_slice(&[0x01, 0x00]);
        let mut body = Vec::new();
        let tag = |t: u32, n: u32| [t.to_be_bytes(), n.to_be_bytes()].concat();
        body.extend(tag(mi::UINT32, 8));
        body.extend([0, 0, 0, mx::INT16 as u8, 0, 0, 0, 0]);
        body.extend(tag(mi::INT32, 8));
        body.extend([0, 0, 0, 2, 0, 0, 0, 1]);
        body.extend(((2u32 << 16) | mi::INT8).to_be_bytes()); // small: 2 bytes
        body.extend(*b"ab\0\0");
        body.extend(((4u32 << 16) | mi::INT16).to_be_bytes());
        body.extend([0xFF, 0xFE, 0x00, 0x07]); // -2, 7
        big.extend(tag(mi::MATRIX, body.len() as u32));
        big.extend(body);
        let r = read_mat_bytes(&big, Some("ab")).unwrap();
        assert_eq!(r.samples(), [-2.0, 7.0]);
        // Dimensions as miUINT32 and the name as miUTF8, as some writers store them
        // (scipy's miuint32_for_miint32.mat, miutf8_array_name.mat).
        let mut body = double_array("y", &[1.0, 2.0]);
        body[16] = mi::UINT32 as u8;
        body[32] = mi::UTF8 as u8;
        let mut file = header();
        file.extend(element(mi::MATRIX, &body));
        assert_eq!(
            read_mat_bytes(&file, Some("y")).unwrap().samples(),
            [1.0, 2.0]
        );
        // ... but a dimension over i32::MAX is an error.
        body[24..28].copy_from_slice(&u32::MAX.to_le_bytes());
        let mut file = header();
        file.extend(element(mi::MATRIX, &body));
        assert!(matches!(
            parse(&file).map(|_| ()),
            Err(MatError::Malformed {
                problem: MatArrayError::Dimensions { offset: 24, .. },
                ..
            })
        ));
    }

    #[test]
    fn bad_layouts_name_the_part_and_its_offset() {
        // A real part of 3 doubles for dimensions 4×1.
        let mut body = double_array("x", &[1.0, 2.0, 3.0]);
        body[24..28].copy_from_slice(&4i32.to_le_bytes());
        let mut file = header();
        file.extend(element(mi::MATRIX, &body));
        match parse(&file).map(|_| ()) {
            Err(MatError::Malformed {
                offset: 128,
                problem:
                    MatArrayError::Count {
                        part: "real part",
                        offset,
                        found: 3,
                        expected: 4,
                        ..
                    },
            }) => assert_eq!(offset, 8 + 16 + 16 + 16),
            other => panic!("{other:?}"),
        }
        // A small data element claiming 9 bytes.
        let mut body = double_array("x", &[1.0]);
        body[0..4].copy_from_slice(&((9u32 << 16) | mi::UINT32).to_le_bytes());
        let mut file = header();
        file.extend(element(mi::MATRIX, &body));
        assert!(matches!(
            parse(&file).map(|_| ()),
            Err(MatError::Malformed {
                problem: MatArrayError::SmallElement {
                    size: 9,
                    offset: 8,
                    ..
                },
                ..
            })
        ));
        // An unknown class.
        let mut body = double_array("x", &[1.0]);
        body[8] = 99;
        let mut file = header();
        file.extend(element(mi::MATRIX, &body));
        assert!(matches!(
            parse(&file).map(|_| ()),
            Err(MatError::Malformed {
                problem: MatArrayError::Class { class: 99, .. },
                ..
            })
        ));
    }

    #[test]
    fn structs_nest_to_a_bounded_depth() {
        /// A scalar struct whose only field `f` is `inner`.
        fn wrap(name: &str, inner: &[u8]) -> Vec<u8> {
            let mut body = element(mi::UINT32, &[mx::STRUCT as u8, 0, 0, 0, 0, 0, 0, 0]);
            body.extend(element(mi::INT32, &[1, 0, 0, 0, 1, 0, 0, 0]));
            body.extend(element(mi::INT8, name.as_bytes()));
            body.extend(element(mi::INT32, &[8, 0, 0, 0]));
            body.extend(element(mi::INT8, b"f\0\0\0\0\0\0\0"));
            body.extend(element(mi::MATRIX, inner));
            body
        }
        let nest = |levels: usize| {
            let mut v = double_array("", &[4.0, 5.0]);
            for _ in 0..levels {
                v = wrap("", &v);
            }
            let mut file = header();
            file.extend(element(mi::MATRIX, &wrap("s", &v)));
            file
        };
        let r = read_mat_bytes(&nest(2), None).unwrap();
        assert_eq!((r.key(), r.samples()), ("s.f.f.f", &[4.0, 5.0][..]));
        assert!(read_mat_bytes(&nest(MAX_MAT_DEPTH - 1), None).is_ok());
        assert!(matches!(
            parse(&nest(MAX_MAT_DEPTH)).map(|_| ()),
            Err(MatError::Malformed {
                problem: MatArrayError::Depth { .. },
                ..
            })
        ));
    }
}
