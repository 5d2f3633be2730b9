//! One table of a batch of diagnosed records, and the confusion table of the labelled
//! ones: what `diagnose --table FILE.csv --table-json FILE.json` writes and what the
//! `cwru_validation` example prints.
//!
//! A [`BatchTable`] holds one [`BatchRow`] per record: its file, the label read from
//! its name (CWRU-style names, [`crate::labels::CwruRecord`]), the channel and bearing
//! analysed, the verdict and grade, the demodulation band and where it came from, and
//! the shaft speed given, estimated from the signal and used
//! ([`diagnostics::diagnosis::DiagnosisSpeed`]). The confusion table counts
//! `confusion[label][verdict]` over the labelled rows, indices in the order of
//! [`VERDICTS`].
//!
//! **CSV** ([`BatchTable::write_csv`]): one row per record, columns [`CSV_COLUMNS`];
//! empty cells for what is not known (no label, no estimate). With labelled rows, the
//! confusion table goes to `<stem>_confusion.csv` beside it (columns `label`, `outer`,
//! `inner`, `ball`, `none`).
//!
//! **JSON** ([`BatchTable::to_json`]): `{"rows": [...], "confusion_order": ["outer",
//! "inner", "ball", "none"], "confusion": [[...]] or null, "correct": n or null,
//! "total": n}`, each row with the keys `file`, `expected`, `channel`, `bearing`,
//! `verdict`, `grade`, `correct`, `band_hz`, `band_source`, `rpm_given`,
//! `rpm_estimated`, `rpm_used`, `summary`.

use std::path::{Path, PathBuf};

use diagnostics::diagnosis::{BandSource, Verdict};

use crate::error::Error;
use crate::record::DiagnosedRecord;

/// Order of the rows and columns of a confusion table.
pub const VERDICTS: [Verdict; 4] = [Verdict::Outer, Verdict::Inner, Verdict::Ball, Verdict::None];

/// The columns of [`BatchTable::write_csv`].
pub const CSV_COLUMNS: [&str; 14] = [
    "file",
    "expected",
    "channel",
    "bearing",
    "verdict",
    "grade",
    "correct",
    "band_low_hz",
    "band_high_hz",
    "band_source",
    "rpm_given",
    "rpm_estimated",
    "rpm_used",
    "summary",
];

fn verdict_index(v: Verdict) -> usize {
    VERDICTS.iter().position(|x| *x == v).unwrap_or(3)
}

/// `confusion[expected][verdict]` of `(expected, verdict)` pairs, indices in the order of
/// [`VERDICTS`].
pub fn confusion_table(pairs: impl IntoIterator<Item = (Verdict, Verdict)>) -> [[usize; 4]; 4] {
    let mut confusion = [[0usize; 4]; 4];
    for (expected, verdict) in pairs {
        confusion[verdict_index(expected)][verdict_index(verdict)] += 1;
    }
    confusion
}

/// `kurtogram`, `fixed` or `fallback`: where a band came from.
fn band_source_name(s: &BandSource) -> &'static str {
    match s {
        BandSource::Kurtogram { .. } => "kurtogram",
        BandSource::Fixed => "fixed",
        BandSource::Fallback { .. } => "fallback",
    }
}

/// One record of a batch (module docs).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct BatchRow {
    /// The record's file as given.
    pub file: String,
    /// The label read from its name, if any.
    pub expected: Option<Verdict>,
    /// The channel analysed (e.g. `DE`, `FE`).
    pub channel: String,
    /// The bearing's name (e.g. `6205-2RS JEM`).
    pub bearing: String,
    /// The verdict.
    pub verdict: Verdict,
    /// Its grade (`clear`, `probable`, `not diagnosable`).
    pub grade: String,
    /// Whether the verdict equals the label (`None` without a label).
    pub correct: Option<bool>,
    /// Demodulation band, Hz.
    pub band_hz: (f64, f64),
    /// Where the band came from: `kurtogram`, `fixed` or `fallback`.
    pub band_source: String,
    /// The speed given, rpm.
    pub rpm_given: f64,
    /// The speed estimated from the signal, rpm (`None`: none used).
    pub rpm_estimated: Option<f64>,
    /// The speed the diagnosis used, rpm.
    pub rpm_used: f64,
    /// The one-line explanation.
    pub summary: String,
}

impl BatchRow {
    /// The row of `record`, read from `file` on `channel`, for a bearing named `bearing`.
    pub fn new(record: &DiagnosedRecord, file: &str, channel: &str, bearing: &str) -> Self {
        let d = record.diagnosis();
        Self {
            file: file.to_owned(),
            expected: record.recording().label(),
            channel: channel.to_owned(),
            bearing: bearing.to_owned(),
            verdict: d.verdict,
            grade: d.grade.name().to_owned(),
            correct: record.is_correct(),
            band_hz: (d.band.low_hz, d.band.high_hz),
            band_source: band_source_name(&d.band.source).to_owned(),
            rpm_given: 60.0 * d.speed.given_shaft_hz,
            rpm_estimated: d.speed.estimated_rpm(),
            rpm_used: d.speed.rpm(),
            summary: d.summary.clone(),
        }
    }

    /// The row's cells in the order of [`CSV_COLUMNS`].
    fn cells(&self) -> [String; 14] {
        let opt = |v: Option<String>| v.unwrap_or_default();
        [
            self.file.clone(),
            opt(self.expected.map(|v| v.name().to_owned())),
            self.channel.clone(),
            self.bearing.clone(),
            self.verdict.name().to_owned(),
            self.grade.clone(),
            opt(self.correct.map(|c| c.to_string())),
            format!("{:.3}", self.band_hz.0),
            format!("{:.3}", self.band_hz.1),
            self.band_source.clone(),
            self.rpm_given.to_string(),
            opt(self.rpm_estimated.map(|r| format!("{r:.3}"))),
            format!("{:.3}", self.rpm_used),
            self.summary.clone(),
        ]
    }

    fn to_json(&self) -> serde_json::Value {
        serde_json::json!({
            "file": self.file,
            "expected": self.expected.map(|v| v.name()),
            "channel": self.channel,
            "bearing": self.bearing,
            "verdict": self.verdict.name(),
            "grade": self.grade,
            "correct": self.correct,
            "band_hz": [self.band_hz.0, self.band_hz.1],
            "band_source": self.band_source,
            "rpm_given": self.rpm_given,
            "rpm_estimated": self.rpm_estimated,
            "rpm_used": self.rpm_used,
            "summary": self.summary,
        })
    }
}

/// The table of a batch (module docs).
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize)]
pub struct BatchTable {
    /// One row per record, in the order diagnosed.
    pub rows: Vec<BatchRow>,
}

impl BatchTable {
    /// A table of `rows`.
    pub fn new(rows: Vec<BatchRow>) -> Self {
        Self { rows }
    }

    /// `confusion[label][verdict]` over the labelled rows ([`VERDICTS`] order), `None`
    /// if no row is labelled.
    pub fn confusion(&self) -> Option<[[usize; 4]; 4]> {
        let pairs: Vec<(Verdict, Verdict)> = self
            .rows
            .iter()
            .filter_map(|r| Some((r.expected?, r.verdict)))
            .collect();
        (!pairs.is_empty()).then(|| confusion_table(pairs))
    }

    /// Number of labelled rows whose verdict equals the label (`None` if none is
    /// labelled).
    pub fn correct(&self) -> Option<usize> {
        self.confusion().map(|c| (0..4).map(|i| c[i][i]).sum())
    }

    /// The table as JSON (module docs).
    pub fn to_json(&self) -> serde_json::Value {
        serde_json::json!({
            "rows": self.rows.iter().map(BatchRow::to_json).collect::<Vec<_>>(),
            "confusion_order": VERDICTS.iter().map(|v| v.name()).collect::<Vec<_>>(),
            "confusion": self.confusion(),
            "correct": self.correct(),
            "total": self.rows.len(),
        })
    }

    /// Writes [`BatchTable::to_json`] to `path`.
    ///
    /// # Errors
    /// [`Error::Io`] if the file cannot be written.
    pub fn write_json(&self, path: &Path) -> Result<(), Error> {
        std::fs::write(path, serde_json::to_string_pretty(&self.to_json())?)?;
        Ok(())
    }

    /// The path of the confusion table written beside the CSV table `path`:
    /// `<stem>_confusion.csv`.
    pub fn confusion_path(path: &Path) -> PathBuf {
        let stem = path.file_stem().and_then(|s| s.to_str()).unwrap_or("table");
        path.with_file_name(format!("{stem}_confusion.csv"))
    }

    /// Writes the table to `path` as CSV (module docs) and, with labelled rows, the
    /// confusion table to [`BatchTable::confusion_path`]; returns the paths written.
    ///
    /// # Errors
    /// [`Error::Io`] if a file cannot be written.
    pub fn write_csv(&self, path: &Path) -> Result<Vec<PathBuf>, Error> {
        let mut w = csv::Writer::from_path(path).map_err(csv_err)?;
        w.write_record(CSV_COLUMNS).map_err(csv_err)?;
        for r in &self.rows {
            w.write_record(r.cells()).map_err(csv_err)?;
        }
        w.flush()?;
        let mut written = vec![path.to_owned()];
        if let Some(c) = self.confusion() {
            let p = Self::confusion_path(path);
            let mut w = csv::Writer::from_path(&p).map_err(csv_err)?;
            w.write_record(["label", "outer", "inner", "ball", "none"])
                .map_err(csv_err)?;
            for (i, v) in VERDICTS.iter().enumerate() {
                let mut row = vec![v.name().to_owned()];
                row.extend(c[i].iter().map(usize::to_string));
                w.write_record(row).map_err(csv_err)?;
            }
            w.flush()?;
            written.push(p);
        }
        Ok(written)
    }
}

fn csv_err(e: csv::Error) -> Error {
    Error::from(std::io::Error::other(e.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn confusion_counts_label_against_verdict() {
        let c = confusion_table([
            (Verdict::Outer, Verdict::Outer),
            (Verdict::Ball, Verdict::None),
            (Verdict::Ball, Verdict::None),
            (Verdict::Inner, Verdict::Outer),
        ]);
        assert_eq!(c[0], [1, 0, 0, 0]);
        assert_eq!(c[1], [1, 0, 0, 0]);
        assert_eq!(c[2], [0, 0, 0, 2]);
        assert_eq!(c[3], [0, 0, 0, 0]);
        assert_eq!(BatchTable::default().confusion(), None);
        assert_eq!(
            BatchTable::confusion_path(Path::new("out/t.csv")),
            Path::new("out/t_confusion.csv")
        );
    }
}
