//! The CWRU study: every record of a folder diagnosed against the label in its file name,
//! and the outer-race records by clock position compared with the model.

use std::path::{Path, PathBuf};

use diagnostics::diagnosis::{Diagnosis, DiagnosisConfig};
use diagnostics::frequencies::Line;

use super::paper::{paper_scenario, AngleRow, PaperStudyConfig};
use crate::analysis::position_analysis;
use crate::batch::{BatchRow, BatchTable};
use crate::report::labels::{cwru_drive_end, cwru_records, CwruRecord};
use crate::report::{DiagnosedRecord, Recording};
use crate::scenario::Bearing;
use crate::sweep::par_map;
use crate::{io, Error};

/// One record's outcome in [`cwru_validation`].
#[derive(Debug, Clone, serde::Serialize)]
pub struct CwruRow {
    /// The record.
    pub record: CwruRecord,
    /// The diagnosis (spectrum and kurtogram not serialised).
    pub diagnosis: Diagnosis,
    /// Whether the verdict equals the label.
    pub correct: bool,
}

/// Result of [`cwru_validation`].
#[derive(Debug, Clone, serde::Serialize)]
pub struct CwruValidation {
    /// One row per record, sorted by file name.
    pub rows: Vec<CwruRow>,
    /// `confusion[expected][verdict]`, indices in the order of [`VERDICTS`].
    pub confusion: [[usize; 4]; 4],
    /// The batch table of the records ([`crate::batch`]), as `diagnose --table` writes it.
    pub table: BatchTable,
}

pub use crate::batch::VERDICTS;

impl CwruValidation {
    /// Number of records whose verdict matches the label.
    pub fn correct(&self) -> usize {
        self.rows.iter().filter(|r| r.correct).count()
    }
}

/// Diagnoses every record of `dir` ([`Recording::from_cwru`]: the faulty bearing's
/// channel and geometry, `DE`/6205 or, for `*_FE` records, `FE`/6203) with the default
/// [`DiagnosisConfig`] in parallel, and tabulates them ([`crate::batch`]). `progress`
/// receives one line per record.
///
/// # Errors
/// [`Error::Io`] if the folder cannot be read, [`Error::NoCwruRecords`] if it holds no
/// CWRU record, or the first read/diagnosis error.
pub fn cwru_validation(
    dir: &Path,
    progress: &(dyn Fn(&str) + Sync),
) -> Result<CwruValidation, Error> {
    let records = cwru_records(dir)?;
    if records.is_empty() {
        return Err(Error::NoCwruRecords {
            dir: dir.to_path_buf(),
        });
    }
    let config = DiagnosisConfig::default();
    let diagnosed = par_map(&records, |rec| {
        let r = DiagnosedRecord::new(Recording::from_cwru(rec)?, &rec.geometry()?, &config)?;
        let d = r.diagnosis();
        progress(&format!(
            "{}: {} ({})",
            rec.name,
            d.verdict.name(),
            d.grade.name()
        ));
        Ok(r)
    })
    .into_iter()
    .collect::<Result<Vec<DiagnosedRecord>, Error>>()?;
    let table = BatchTable::new(
        records
            .iter()
            .zip(&diagnosed)
            .map(|(rec, r)| BatchRow::new(r, &rec.name, &rec.channel, &rec.bearing))
            .collect(),
    );
    let rows: Vec<CwruRow> = records
        .into_iter()
        .zip(diagnosed)
        .map(|(record, r)| CwruRow {
            correct: r.is_correct() == Some(true),
            record,
            diagnosis: r.diagnosis().clone(),
        })
        .collect();
    let confusion = table.confusion().unwrap_or_default();
    Ok(CwruValidation {
        rows,
        confusion,
        table,
    })
}

/// A measured outer-race record at one clock position, analysed like the paper study.
#[derive(Debug, Clone, serde::Serialize)]
pub struct PositionRow {
    /// File name.
    pub name: String,
    /// Clock position (`6:00`, `3:00`, `12:00`).
    pub position: String,
    /// The same position in the paper's convention (6:00 = 270°, 3:00 = 0°, 12:00 = 90°).
    pub angle_deg: f64,
    /// Peak `|a|` of the drive-end signal, g.
    pub peak_g: f64,
    /// RMS, g.
    pub rms_g: f64,
    /// Kurtosis (non-excess).
    pub kurtosis: f64,
    /// Envelope amplitude at BPFO (largest line within 2 % — the rig's speed drifts), g.
    pub bpfo_amplitude_g: f64,
    /// BPFO amplitude over its local background.
    pub bpfo_snr: f64,
    /// Demodulation band, Hz.
    pub band_hz: (f64, f64),
}

/// Clock position → paper angle: 3:00 = 0°, 12:00 = 90°, 9:00 = 180°, 6:00 = 270°.
pub fn clock_to_paper_deg(position: &str) -> Option<f64> {
    let h: f64 = position.split(':').next()?.parse().ok()?;
    Some((90.0 - (h % 12.0) * 30.0).rem_euclid(360.0))
}

/// Analyses the drive-end outer-race records of `dir` that carry a clock position
/// (0.007-in defects only, so that positions are compared at equal size) with the fixed-band envelope
/// analysis of the paper study (`[4·BPFO, 0.45·fs]`, slip 2 %), sorted 6:00, 3:00, 12:00.
///
/// # Errors
/// As [`cwru_validation`].
pub fn cwru_positions(dir: &Path) -> Result<Vec<PositionRow>, Error> {
    let geometry = cwru_drive_end()?;
    let mut rows = Vec::new();
    for rec in cwru_records(dir)? {
        let Some(pos) = rec.position.clone() else {
            continue;
        };
        if !rec.name.contains("_7_") || rec.channel != "DE" {
            continue;
        }
        let x = io::read_npz(&rec.path, "DE")?;
        let f = geometry.fault_frequencies_hz(rec.rpm / 60.0)?;
        let a = position_analysis(&x, rec.sample_rate_hz, &f)?;
        let b = a
            .line(Line::Bpfo)
            .copied()
            .ok_or_else(|| Error::MissingLine {
                line: Line::Bpfo.to_string(),
                present: a.lines.iter().map(|(k, _)| k.to_string()).collect(),
            })?;
        rows.push(PositionRow {
            name: rec.name.clone(),
            angle_deg: clock_to_paper_deg(&pos).ok_or_else(|| Error::ClockPosition {
                position: pos.clone(),
            })?,
            position: pos,
            peak_g: a.indicators.peak,
            rms_g: a.indicators.rms,
            kurtosis: a.indicators.kurtosis,
            bpfo_amplitude_g: b.amplitude,
            bpfo_snr: b.snr(),
            band_hz: a.band_hz,
        });
    }
    let order = |p: &str| match p {
        "6:00" => 0,
        "3:00" => 1,
        "12:00" => 2,
        _ => 3,
    };
    rows.sort_by_key(|r| order(&r.position));
    Ok(rows)
}

/// The model's prediction for the measured positions: the paper-study row of the
/// `cwru_6205` preset (Table I defect, settings of `cfg`) at each of `angles_deg`.
///
/// # Errors
/// As [`super::paper_study`].
pub fn model_positions(cfg: &PaperStudyConfig, angles_deg: &[f64]) -> Result<Vec<AngleRow>, Error> {
    par_map(angles_deg, |&d| {
        let r = paper_scenario(&Bearing::Cwru6205, cfg, d)?.run()?;
        AngleRow::from_result(&r)
    })
    .into_iter()
    .collect()
}

/// The CWRU data folder: `$CWRU_DATA_DIR` if set, else `<workspace>/../shared/data/cwru`.
pub fn default_cwru_dir() -> PathBuf {
    std::env::var_os("CWRU_DATA_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data/cwru"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clock_positions_match_the_paper_convention() {
        // README of the data: 6:00 bottom (load zone) = paper 270°, 3:00 = 0°, 12:00 = 90°.
        assert_eq!(clock_to_paper_deg("6:00"), Some(270.0));
        assert_eq!(clock_to_paper_deg("3:00"), Some(0.0));
        assert_eq!(clock_to_paper_deg("12:00"), Some(90.0));
        assert_eq!(clock_to_paper_deg("9:00"), Some(180.0));
    }

    #[test]
    fn file_names_give_label_rate_speed_position() {
        use crate::report::labels::{DRIVE_END, FAN_END};
        use diagnostics::diagnosis::Verdict;
        let r = CwruRecord::parse(Path::new("x/1797_OR_at3_7_DE12.npz")).unwrap();
        assert_eq!(r.expected, Verdict::Outer);
        assert_eq!(r.sample_rate_hz, 12_000.0);
        assert_eq!(r.rpm, 1797.0);
        assert_eq!(r.position.as_deref(), Some("3:00"));
        let n = CwruRecord::parse(Path::new("1797_Normal.npz")).unwrap();
        assert_eq!((n.expected, n.sample_rate_hz), (Verdict::None, 48_000.0));
        assert_eq!(
            CwruRecord::parse(Path::new("1797_B_21_DE12.npz"))
                .unwrap()
                .expected,
            Verdict::Ball
        );
        let fe = CwruRecord::parse(Path::new("1797_OR_at12_7_FE.npz")).unwrap();
        assert_eq!(
            (fe.channel.as_str(), fe.bearing.as_str(), fe.sample_rate_hz),
            ("FE", FAN_END, 12_000.0)
        );
        assert_eq!(fe.position.as_deref(), Some("12:00"));
        let de = CwruRecord::parse(Path::new("1797_IR_7_DE12.npz")).unwrap();
        assert_eq!(
            (de.channel.as_str(), de.bearing.as_str()),
            ("DE", DRIVE_END)
        );
        assert!(CwruRecord::parse(Path::new("foo.npz")).is_err());
        assert!(CwruRecord::parse(Path::new("1797_IR_7_DE12.mat")).is_err());
    }
}
