//! The CWRU study: every record of a folder diagnosed against the label in its file name,
//! and the outer-race records by clock position compared with the model.

use std::path::{Path, PathBuf};

use diagnostics::diagnosis::{diagnose, Diagnosis, DiagnosisConfig, Verdict};

use crate::batch::{BatchRow, BatchTable};
use crate::report::{DiagnosedRecord, Recording};
use diagnostics::frequencies::{Geometry, Line};

use super::paper::{paper_scenario, AngleRow, PaperStudyConfig};
use crate::analysis::EnvelopeAnalysis;
use crate::scenario::Bearing;
use crate::sweep::par_map;
use crate::{io, Error};

/// A CWRU record and what its file name says about it.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct CwruRecord {
    /// Path of the `.npz` file.
    pub path: PathBuf,
    /// File name.
    pub name: String,
    /// The fault label: `outer` (`_OR_`), `inner` (`_IR_`), `ball` (`_B_`), `none`
    /// (`Normal`).
    pub expected: Verdict,
    /// Sample rate: 12 kHz for `*_DE12`/`*_FE12`/`*_FE`, 48 kHz for `*_DE48` and
    /// `*_Normal`.
    pub sample_rate_hz: f64,
    /// The channel that holds the faulty bearing: `FE` for fan-end records (`*_FE`,
    /// `*_FE12`), else `DE`.
    pub channel: String,
    /// The faulty bearing: `6203-2RS JEM` (fan end) for `FE` records, else
    /// `6205-2RS JEM` (drive end), as catalogue designations.
    pub bearing: String,
    /// Shaft speed from the leading number of the name (e.g. `1797_...` → 1797 rpm).
    pub rpm: f64,
    /// Outer-race fault position, `"6:00"`, `"3:00"` or `"12:00"` (`_OR_at6_` etc.).
    pub position: Option<String>,
}

impl CwruRecord {
    /// Parses a CWRU file name such as `1797_OR_at6_7_DE12.npz` or `1797_Normal.npz`.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] if the name does not follow the pattern.
    pub fn parse(path: &Path) -> Result<Self, Error> {
        let name = path
            .file_name()
            .and_then(|n| n.to_str())
            .unwrap_or_default()
            .to_owned();
        let bad = |why: &str| Error::InvalidParameter {
            name: "record",
            value: name.clone(),
            reason: why.to_owned(),
        };
        let stem = name
            .strip_suffix(".npz")
            .ok_or_else(|| bad("not a .npz file"))?;
        let parts: Vec<&str> = stem.split('_').collect();
        let rpm: f64 = parts
            .first()
            .and_then(|p| p.parse().ok())
            .ok_or_else(|| bad("name must start with the speed in rpm, e.g. 1797_"))?;
        let expected = if parts.contains(&"OR") {
            Verdict::Outer
        } else if parts.contains(&"IR") {
            Verdict::Inner
        } else if parts.contains(&"B") {
            Verdict::Ball
        } else if parts.contains(&"Normal") {
            Verdict::None
        } else {
            return Err(bad("no fault label (OR, IR, B or Normal) in the name"));
        };
        let last = parts.last().copied().unwrap_or_default();
        let fan_end = last.starts_with("FE");
        let sample_rate_hz = if last.ends_with("12") || last == "FE" {
            12_000.0
        } else if last.ends_with("48") || last == "Normal" {
            48_000.0
        } else {
            return Err(bad(
                "cannot tell the sample rate (expected *_DE12, *_DE48, *_FE, *_FE12 or *_Normal)",
            ));
        };
        let position = parts
            .iter()
            .find_map(|p| p.strip_prefix("at"))
            .map(|h| format!("{h}:00"));
        Ok(Self {
            path: path.to_owned(),
            name,
            expected,
            sample_rate_hz,
            channel: if fan_end { "FE" } else { "DE" }.to_owned(),
            bearing: if fan_end { FAN_END } else { DRIVE_END }.to_owned(),
            rpm,
            position,
        })
    }
}

/// The records of a folder (every `*.npz` whose name parses), sorted by name.
///
/// # Errors
/// [`Error::Io`] if the folder cannot be read (with its path in the message).
pub fn cwru_records(dir: &Path) -> Result<Vec<CwruRecord>, Error> {
    let entries = std::fs::read_dir(dir).map_err(|e| {
        std::io::Error::new(
            e.kind(),
            format!("cannot read CWRU folder {}: {e}", dir.display()),
        )
    })?;
    let mut out = Vec::new();
    for e in entries {
        let p = e?.path();
        if p.extension().and_then(|x| x.to_str()) == Some("npz") {
            if let Ok(r) = CwruRecord::parse(&p) {
                out.push(r);
            }
        }
    }
    out.sort_by(|a, b| a.name.cmp(&b.name));
    Ok(out)
}

/// The drive-end bearing of the CWRU rig (catalogue designation).
pub const DRIVE_END: &str = "6205-2RS JEM";
/// The fan-end bearing of the CWRU rig (catalogue designation).
pub const FAN_END: &str = "6203-2RS JEM";

/// The drive-end bearing of the CWRU rig, SKF 6205-2RS JEM, from the catalogue.
///
/// # Errors
/// Never in practice (the catalogue entry exists; a test checks it).
pub fn cwru_drive_end() -> Result<Geometry, Error> {
    Ok(bearing_kinematics::catalogue::lookup(DRIVE_END)?)
}

impl CwruRecord {
    /// The geometry of the record's faulty bearing ([`CwruRecord::bearing`]).
    ///
    /// # Errors
    /// Never in practice (both catalogue entries exist).
    pub fn geometry(&self) -> Result<Geometry, Error> {
        Ok(bearing_kinematics::catalogue::lookup(&self.bearing)?)
    }
}

/// Diagnoses a signal with [`diagnostics::diagnosis::diagnose`] at `rpm` for `geometry`.
///
/// # Errors
/// [`Error::Diagnostics`] for bad samples or settings.
pub fn diagnose_signal(
    x: &[f64],
    fs: f64,
    rpm: f64,
    geometry: &Geometry,
    config: &DiagnosisConfig,
) -> Result<Diagnosis, Error> {
    Ok(diagnose(x, fs, rpm / 60.0, geometry, config)?)
}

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
/// [`Error::Io`] if the folder cannot be read, [`Error::InvalidParameter`] if it holds no
/// CWRU record, or the first read/diagnosis error.
pub fn cwru_validation(
    dir: &Path,
    progress: &(dyn Fn(&str) + Sync),
) -> Result<CwruValidation, Error> {
    let records = cwru_records(dir)?;
    if records.is_empty() {
        return Err(Error::InvalidParameter {
            name: "dir",
            value: dir.display().to_string(),
            reason: "holds no CWRU .npz record (e.g. 1797_OR_at6_7_DE12.npz)".into(),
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

/// The fixed-band envelope analysis of the position study: band `[4·BPFO, 0.45·fs]`,
/// lines searched within 2 % (the rig's speed drifts), of record `x` at `fs` Hz with the
/// fault frequencies `f`.
///
/// # Errors
/// As [`EnvelopeAnalysis::run`].
pub fn position_analysis(
    x: &[f64],
    fs: f64,
    f: &diagnostics::frequencies::FaultFrequencies,
) -> Result<crate::analysis::EnvelopeResult, Error> {
    EnvelopeAnalysis::new()
        .with_band(4.0 * f.bpfo, 0.45 * fs)?
        .with_slip(0.02)?
        .run(x, fs, f)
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
            .ok_or_else(|| Error::InvalidParameter {
                name: "analysis",
                value: rec.name.clone(),
                reason: "no BPFO line in the analysis".into(),
            })?;
        rows.push(PositionRow {
            name: rec.name.clone(),
            angle_deg: clock_to_paper_deg(&pos).ok_or_else(|| Error::InvalidParameter {
                name: "position",
                value: pos.clone(),
                reason: "not a clock position h:00".into(),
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
/// As [`paper_study`].
pub fn model_positions(cfg: &PaperStudyConfig, angles_deg: &[f64]) -> Result<Vec<AngleRow>, Error> {
    par_map(angles_deg, |&d| {
        paper_scenario(&Bearing::Cwru6205, cfg, d)?
            .run()
            .and_then(|r| AngleRow::from_result(&r))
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
