//! `.csv` files: a column chosen by header name or index, an optional time column, and
//! a writer whose numbers read back bit-identical.

use std::fmt;
use std::fs::File;
use std::io::{BufReader, BufWriter, Read, Write};
use std::path::Path;

use super::{check_columns, FormatError};
use crate::Error;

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
