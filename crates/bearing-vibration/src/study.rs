//! The paper's study and the validation on the CWRU records, as functions returning result
//! structs (the examples `paper_reproduction` and `cwru_validation` are thin CLIs over
//! them, and the tests call them directly).
//!
//! # Paper study ([`paper_study`])
//!
//! For each preset (`paper_table_i`, `cwru_6205`) at 1797 rpm, the paper's Table I defect
//! is placed at every angle of [`PaperStudyConfig::sweep_deg`] (default 0°, 10°, …, 350°,
//! which contains the paper's 0°, 90°, 180° and 270°); every run is simulated and the
//! vertical acceleration `ÿ` after [`PaperStudyConfig::settle_s`] is analysed. To make
//! amplitudes comparable across angles, every run of a preset is demodulated in the
//! **same** band, `[4·BPFO, 0.45·f_s]`: its lower edge lies above the third BPFO harmonic
//! (so the band holds the impact response, not the fault lines themselves) and its upper
//! edge below Nyquist. The row of each angle holds peak and RMS of `ÿ` (m/s²), kurtosis
//! (non-excess, 3 for a Gaussian), the kinematic and detected BPFO, and the envelope
//! amplitudes and local signal-to-background ratios of BPFO, 2×BPFO, 3×BPFO, FTF and the
//! shaft line ([`crate::analysis`]).
//!
//! # CWRU validation ([`cwru_validation`])
//!
//! Every `.npz` record of a folder is diagnosed with [`diagnostics::diagnosis::diagnose`]
//! (default settings: kurtogram band, squared envelope spectrum, graded evidence). The
//! fault label, sample rate and speed come from the file name (see [`CwruRecord::parse`]).
//! The result holds one row per record and the confusion table (expected × verdict).
//! [`cwru_positions`] measures the outer-race records at 6:00, 3:00 and 12:00 with the same
//! fixed-band envelope analysis as the paper study, for comparison with the model.

use std::path::{Path, PathBuf};

use diagnostics::diagnosis::{diagnose, Diagnosis, DiagnosisConfig, Grade, Verdict};
use diagnostics::frequencies::{BearingGeometry, FaultFrequencies};

use crate::analysis::EnvelopeAnalysis;
use crate::scenario::{Bearing, DefectSpec, Scenario, ScenarioResult};
use crate::sweep::par_map;
use crate::{io, plot, Error};

/// Settings of [`paper_study`].
#[derive(Debug, Clone)]
pub struct PaperStudyConfig {
    /// Bearings to study (default both presets).
    pub presets: Vec<Bearing>,
    /// Shaft speed, rpm (default 1797, the speed of the paper's BPFO ≈ 107 Hz).
    pub shaft_rpm: f64,
    /// Radial load in N (`None`, the default: each preset's own load).
    pub load_n: Option<f64>,
    /// Simulated time per run, s (default 1.1: 0.1 s settling + 1 s analysed, 1 Hz bins).
    pub duration_s: f64,
    /// Start-up part discarded before the analysis, s (default 0.1).
    pub settle_s: f64,
    /// Output sample rate, Hz (default 20 000).
    pub sample_rate_hz: f64,
    /// Oversampling factor of the simulation (`None`, the default: automatic, 8 at
    /// 20 kHz; see `Scenario::with_oversampling`; `Some(1)` = point sampling, aliases).
    pub oversampling: Option<usize>,
    /// The angles of the table and of Fig. 4/5 (default 0, 90, 180, 270).
    pub table_deg: Vec<f64>,
    /// The angles of the sweep (default 0..=350 step 10).
    pub sweep_deg: Vec<f64>,
}

impl Default for PaperStudyConfig {
    fn default() -> Self {
        Self {
            presets: vec![Bearing::PaperTableI, Bearing::Cwru6205],
            shaft_rpm: 1797.0,
            load_n: None,
            duration_s: 1.1,
            settle_s: 0.1,
            sample_rate_hz: 20_000.0,
            oversampling: None,
            table_deg: vec![0.0, 90.0, 180.0, 270.0],
            sweep_deg: (0..36).map(|k| f64::from(k) * 10.0).collect(),
        }
    }
}

/// One row of the paper study's table.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct AngleRow {
    /// Preset name.
    pub preset: &'static str,
    /// Defect angle, degrees (paper convention, 270° = bottom).
    pub defect_deg: f64,
    /// Peak `|ÿ|`, m/s².
    pub peak_accel: f64,
    /// RMS of `ÿ`, m/s².
    pub rms: f64,
    /// Kurtosis of `ÿ` (non-excess).
    pub kurtosis: f64,
    /// Kinematic BPFO, Hz.
    pub bpfo_expected_hz: f64,
    /// Frequency of the largest envelope line within 1 % of BPFO, Hz.
    pub bpfo_detected_hz: f64,
    /// Envelope amplitude at BPFO, m/s².
    pub bpfo_amplitude: f64,
    /// Envelope amplitude at 2×BPFO, m/s².
    pub bpfo2_amplitude: f64,
    /// Envelope amplitude at 3×BPFO, m/s².
    pub bpfo3_amplitude: f64,
    /// BPFO amplitude over its local background.
    pub bpfo_snr: f64,
    /// 2×BPFO amplitude over its local background.
    pub bpfo2_snr: f64,
    /// 3×BPFO amplitude over its local background.
    pub bpfo3_snr: f64,
    /// Envelope amplitude at FTF, m/s².
    pub ftf_amplitude: f64,
    /// FTF amplitude over its local background.
    pub ftf_snr: f64,
    /// Envelope amplitude at the shaft frequency, m/s².
    pub shaft_amplitude: f64,
    /// Shaft-line amplitude over its local background.
    pub shaft_snr: f64,
    /// Demodulation band, Hz.
    pub band_hz: (f64, f64),
}

impl AngleRow {
    /// The row of one analysed run.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] if the analysis lacks one of the lines BPFO, 2xBPFO,
    /// 3xBPFO, FTF, shaft (i.e. it was run with fewer than 3 harmonics or another family).
    pub fn from_result(r: &ScenarioResult) -> Result<Self, Error> {
        let a = &r.analysis;
        let get = |l: &str| {
            a.line(l).cloned().ok_or_else(|| Error::InvalidParameter {
                name: "analysis",
                value: format!(
                    "lines {:?}",
                    a.lines.iter().map(|x| &x.label).collect::<Vec<_>>()
                ),
                reason: format!(
                    "the paper table needs the {l} line (outer family, >= 3 harmonics)"
                ),
            })
        };
        let (b1, b2, b3) = (get("BPFO")?, get("2xBPFO")?, get("3xBPFO")?);
        let (ftf, shaft) = (get("FTF")?, get("shaft")?);
        Ok(Self {
            preset: r.bearing,
            defect_deg: r
                .defect_deg
                .first()
                .copied()
                .ok_or_else(|| Error::InvalidParameter {
                    name: "defects",
                    value: "none".into(),
                    reason: "the paper table needs a run with a defect".into(),
                })?,
            peak_accel: a.indicators.peak,
            rms: a.indicators.rms,
            kurtosis: a.indicators.kurtosis,
            bpfo_expected_hz: b1.expected_hz,
            bpfo_detected_hz: b1.detected_hz,
            bpfo_amplitude: b1.amplitude,
            bpfo2_amplitude: b2.amplitude,
            bpfo3_amplitude: b3.amplitude,
            bpfo_snr: b1.snr,
            bpfo2_snr: b2.snr,
            bpfo3_snr: b3.snr,
            ftf_amplitude: ftf.amplitude,
            ftf_snr: ftf.snr,
            shaft_amplitude: shaft.amplitude,
            shaft_snr: shaft.snr,
            band_hz: a.band_hz,
        })
    }
}

/// The study of one preset.
#[derive(Debug, Clone)]
pub struct PresetStudy {
    /// Preset name.
    pub preset: &'static str,
    /// Kinematic frequencies at the study's speed, Hz.
    pub frequencies: FaultFrequencies,
    /// Rows at [`PaperStudyConfig::table_deg`].
    pub table: Vec<AngleRow>,
    /// Rows at [`PaperStudyConfig::sweep_deg`].
    pub sweep: Vec<AngleRow>,
    /// Full results (signals and spectra) at the table's angles.
    pub results: Vec<ScenarioResult>,
}

impl PresetStudy {
    /// The table row at `deg`, if studied.
    pub fn row(&self, deg: f64) -> Option<&AngleRow> {
        self.table.iter().find(|r| r.defect_deg == deg)
    }
}

/// The scenario of one run of the paper study (preset, speed, load, Table I defect at
/// `deg`, fixed band `[4·BPFO, 0.45·fs]`).
///
/// # Errors
/// [`Error::Model`] / [`Error::InvalidParameter`] for invalid settings.
pub fn paper_scenario(
    bearing: &Bearing,
    cfg: &PaperStudyConfig,
    deg: f64,
) -> Result<Scenario, Error> {
    let mut s = Scenario::new(bearing.clone())?;
    if let Some(w) = cfg.load_n {
        s = s.with_load_n(w)?;
    }
    if let Some(q) = cfg.oversampling {
        s = s.with_oversampling(q)?;
    }
    let s = s
        .with_shaft_rpm(cfg.shaft_rpm)?
        .with_defect(DefectSpec::paper(deg))
        .with_duration_s(cfg.duration_s)?
        .with_settle_s(cfg.settle_s)?
        .with_sample_rate_hz(cfg.sample_rate_hz)?;
    let bpfo = s.frequencies()?.bpfo;
    let analysis = EnvelopeAnalysis::new()
        .with_band(4.0 * bpfo, 0.45 * cfg.sample_rate_hz)?
        .with_harmonics(3)?;
    Ok(s.with_analysis(analysis))
}

/// Runs the paper study (in parallel over angles on the current rayon pool). `progress`
/// receives one line per finished run.
///
/// # Errors
/// The first error of any run.
pub fn paper_study(
    cfg: &PaperStudyConfig,
    progress: &(dyn Fn(&str) + Sync),
) -> Result<Vec<PresetStudy>, Error> {
    let mut out = Vec::new();
    for bearing in &cfg.presets {
        let mut angles: Vec<f64> = cfg.sweep_deg.clone();
        for d in &cfg.table_deg {
            if !angles.contains(d) {
                angles.push(*d);
            }
        }
        let total = angles.len();
        let done = std::sync::atomic::AtomicUsize::new(0);
        let results = par_map(&angles, |&deg| {
            let r = paper_scenario(bearing, cfg, deg).and_then(|s| s.run());
            let k = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
            progress(&format!(
                "[{}] defect at {deg:>5.1}°: run {k}/{total} {}",
                bearing.name(),
                if r.is_ok() { "done" } else { "FAILED" }
            ));
            r
        })
        .into_iter()
        .collect::<Result<Vec<_>, Error>>()?;
        let rows = results
            .iter()
            .map(AngleRow::from_result)
            .collect::<Result<Vec<AngleRow>, Error>>()?;
        let sweep = cfg
            .sweep_deg
            .iter()
            .filter_map(|d| rows.iter().find(|r| r.defect_deg == *d).cloned())
            .collect();
        let table = cfg
            .table_deg
            .iter()
            .filter_map(|d| rows.iter().find(|r| r.defect_deg == *d).cloned())
            .collect();
        let frequencies = paper_scenario(bearing, cfg, 0.0)?.frequencies()?;
        let full = cfg
            .table_deg
            .iter()
            .filter_map(|d| {
                results
                    .iter()
                    .find(|r| r.defect_deg.first() == Some(d))
                    .cloned()
            })
            .collect();
        out.push(PresetStudy {
            preset: bearing.name(),
            frequencies,
            table,
            sweep,
            results: full,
        });
    }
    Ok(out)
}

/// Formats a preset's table as fixed-width text.
pub fn format_table(study: &PresetStudy) -> String {
    let mut s = format!(
        "preset {} — BPFO {:.2} Hz, FTF {:.2} Hz, shaft {:.2} Hz; band {:.0}-{:.0} Hz\n",
        study.preset,
        study.frequencies.bpfo,
        study.frequencies.ftf,
        study.frequencies.shaft,
        study.table.first().map_or(0.0, |r| r.band_hz.0),
        study.table.first().map_or(0.0, |r| r.band_hz.1),
    );
    s.push_str(
        "angle°   peak m/s²    rms m/s²   kurt  BPFO exp  BPFO det    A(BPFO)   A(2xBPFO)   A(3xBPFO)  SNR1  SNR2  SNR3\n",
    );
    for r in &study.table {
        s.push_str(&format!(
            "{:>6.0} {:>11.4e} {:>11.4e} {:>6.2} {:>9.2} {:>9.2} {:>10.3e} {:>11.3e} {:>11.3e} {:>5.1} {:>5.1} {:>5.1}\n",
            r.defect_deg,
            r.peak_accel,
            r.rms,
            r.kurtosis,
            r.bpfo_expected_hz,
            r.bpfo_detected_hz,
            r.bpfo_amplitude,
            r.bpfo2_amplitude,
            r.bpfo3_amplitude,
            r.bpfo_snr,
            r.bpfo2_snr,
            r.bpfo3_snr
        ));
    }
    s
}

/// File format of the data written by [`write_paper_outputs`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DataFormat {
    /// CSV with a header line.
    Csv,
    /// NumPy `.npy` (2-D, one column per quantity; column names in the module docs).
    Npy,
}

/// Writes, for each preset, into `dir`:
///
/// * `signal_<preset>_<deg>.{csv,npy}`: columns `time_s, accel_x, accel_y` (m/s²);
/// * `envelope_spectrum_<preset>_<deg>.{csv,npy}`: columns `frequency_hz, amplitude`
///   (up to 1 kHz);
/// * `sweep_<preset>.csv`: the sweep rows; `table_<preset>.csv`: the table rows;
/// * `fig4_time_<preset>.svg` (vertical response at the table's angles, first 0.1 s after
///   settling), `fig5_envelope_<preset>.svg` (envelope spectra to 400 Hz with FTF, shaft,
///   BPFO, 2× and 3×BPFO marked), `sweep_<preset>.svg` (peak, RMS and BPFO amplitude
///   versus angle, each divided by its maximum over the sweep).
///
/// Returns the paths written.
///
/// # Errors
/// [`Error::Io`] if the folder cannot be created or a file written.
pub fn write_paper_outputs(
    studies: &[PresetStudy],
    dir: &Path,
    format: DataFormat,
) -> Result<Vec<PathBuf>, Error> {
    std::fs::create_dir_all(dir)?;
    let mut written = Vec::new();
    let ext = match format {
        DataFormat::Csv => "csv",
        DataFormat::Npy => "npy",
    };
    let write_cols = |path: &Path, cols: &[(&str, &[f64])]| -> Result<(), Error> {
        match format {
            DataFormat::Csv => io::write_csv(path, cols),
            DataFormat::Npy => {
                let c: Vec<&[f64]> = cols.iter().map(|(_, c)| *c).collect();
                io::write_npy_columns(path, &c)
            }
        }
    };
    for st in studies {
        for r in &st.results {
            let deg = r.defect_deg.first().copied().unwrap_or(0.0);
            let p = dir.join(format!("signal_{}_{deg:03.0}.{ext}", st.preset));
            write_cols(
                &p,
                &[
                    ("time_s", &r.signal.t),
                    ("accel_x", &r.signal.ax),
                    ("accel_y", &r.signal.ay),
                ],
            )?;
            written.push(p);
            let (f, a) = spectrum_up_to(&r.analysis.spectrum, 1000.0);
            let p = dir.join(format!("envelope_spectrum_{}_{deg:03.0}.{ext}", st.preset));
            write_cols(&p, &[("frequency_hz", &f), ("amplitude", &a)])?;
            written.push(p);
        }
        for (name, rows) in [("table", &st.table), ("sweep", &st.sweep)] {
            let col = |f: fn(&AngleRow) -> f64| rows.iter().map(f).collect::<Vec<f64>>();
            let cols = [
                ("defect_deg", col(|r| r.defect_deg)),
                ("peak_accel", col(|r| r.peak_accel)),
                ("rms", col(|r| r.rms)),
                ("kurtosis", col(|r| r.kurtosis)),
                ("bpfo_expected_hz", col(|r| r.bpfo_expected_hz)),
                ("bpfo_detected_hz", col(|r| r.bpfo_detected_hz)),
                ("bpfo_amplitude", col(|r| r.bpfo_amplitude)),
                ("bpfo2_amplitude", col(|r| r.bpfo2_amplitude)),
                ("bpfo3_amplitude", col(|r| r.bpfo3_amplitude)),
                ("bpfo_snr", col(|r| r.bpfo_snr)),
                ("bpfo2_snr", col(|r| r.bpfo2_snr)),
                ("bpfo3_snr", col(|r| r.bpfo3_snr)),
            ];
            let refs: Vec<(&str, &[f64])> = cols.iter().map(|(n, c)| (*n, c.as_slice())).collect();
            let p = dir.join(format!("{name}_{}.csv", st.preset));
            io::write_csv(&p, &refs)?;
            written.push(p);
        }
        for (name, svg) in paper_figures(st)? {
            let p = dir.join(name);
            plot::save_svg(&p, &svg)?;
            written.push(p);
        }
    }
    Ok(written)
}

fn spectrum_up_to(s: &diagnostics::spectrum::Spectrum, f_max: f64) -> (Vec<f64>, Vec<f64>) {
    let n = s.bin_range(0.0, f_max).end.min(s.len());
    (
        (0..n).map(|k| s.frequency(k)).collect(),
        s.values[..n].to_vec(),
    )
}

/// The SVG figures of one preset: `(file name, svg)` for Fig. 4, Fig. 5 and (if the
/// sweep is not empty) the sweep (see [`write_paper_outputs`]).
///
/// # Errors
/// [`Error::Plot`] if drawing fails.
pub fn paper_figures(st: &PresetStudy) -> Result<Vec<(String, String)>, Error> {
    let f = &st.frequencies;
    let mut time_data = Vec::new();
    let mut spec_data = Vec::new();
    for r in &st.results {
        let fs = r.signal.sample_rate_hz;
        let from = r.analysed_from;
        let to = (from + (0.1 * fs) as usize).min(r.signal.t.len());
        time_data.push((
            r.defect_deg.first().copied().unwrap_or(0.0),
            r.signal.t[from..to].to_vec(),
            r.signal.ay[from..to].to_vec(),
        ));
        let (fr, a) = spectrum_up_to(&r.analysis.spectrum, 400.0);
        spec_data.push((r.defect_deg.first().copied().unwrap_or(0.0), fr, a));
    }
    let time_panels: Vec<plot::Panel<'_>> = time_data
        .iter()
        .map(|(d, t, y)| plot::Panel {
            title: format!("defect at {d:.0}°"),
            x: t,
            y,
            markers: vec![],
        })
        .collect();
    let markers = vec![
        (f.ftf, "FTF".to_owned()),
        (f.shaft, "fs".to_owned()),
        (f.bpfo, "BPFO".to_owned()),
        (2.0 * f.bpfo, "2xBPFO".to_owned()),
        (3.0 * f.bpfo, "3xBPFO".to_owned()),
    ];
    let spec_panels: Vec<plot::Panel<'_>> = spec_data
        .iter()
        .map(|(d, fr, a)| plot::Panel {
            title: format!("defect at {d:.0}°"),
            x: fr,
            y: a,
            markers: markers.clone(),
        })
        .collect();
    let deg: Vec<f64> = st.sweep.iter().map(|r| r.defect_deg).collect();
    let norm = |v: Vec<f64>| {
        let m = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        v.into_iter()
            .map(|x| if m > 0.0 { x / m } else { x })
            .collect::<Vec<f64>>()
    };
    let peak = norm(st.sweep.iter().map(|r| r.peak_accel).collect());
    let rms = norm(st.sweep.iter().map(|r| r.rms).collect());
    let bpfo = norm(st.sweep.iter().map(|r| r.bpfo_amplitude).collect());
    let curves = [
        plot::Curve {
            label: "peak |ÿ| / max".into(),
            x: &deg,
            y: &peak,
        },
        plot::Curve {
            label: "RMS ÿ / max".into(),
            x: &deg,
            y: &rms,
        },
        plot::Curve {
            label: "envelope BPFO amplitude / max".into(),
            x: &deg,
            y: &bpfo,
        },
    ];
    let mut figures = vec![
        (
            format!("fig4_time_{}.svg", st.preset),
            plot::time_panels(
                &format!(
                    "{}: vertical inner-race acceleration (cf. paper Fig. 4)",
                    st.preset
                ),
                "ÿ (m/s²)",
                &time_panels,
            )?,
        ),
        (
            format!("fig5_envelope_{}.svg", st.preset),
            plot::spectrum_panels(
                &format!("{}: envelope spectra (cf. paper Fig. 5)", st.preset),
                "amplitude (m/s²)",
                &spec_panels,
            )?,
        ),
    ];
    if !st.sweep.is_empty() {
        figures.push((
            format!("sweep_{}.svg", st.preset),
            plot::curves(
                &format!(
                    "{}: response versus defect angle (270° = load zone)",
                    st.preset
                ),
                "defect angle (deg)",
                "relative amplitude",
                &curves,
            )?,
        ));
    }
    Ok(figures)
}

// ---------------------------------------------------------------------------------------
// CWRU
// ---------------------------------------------------------------------------------------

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
    /// Sample rate: 12 kHz for `*_DE12`/`*_FE12`, 48 kHz for `*_DE48` and `*_Normal`.
    pub sample_rate_hz: f64,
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
        let sample_rate_hz = if last.ends_with("12") {
            12_000.0
        } else if last.ends_with("48") || last == "Normal" {
            48_000.0
        } else {
            return Err(bad(
                "cannot tell the sample rate (expected *_DE12, *_DE48 or *_Normal)",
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

/// Diagnoses a signal with [`diagnostics::diagnosis::diagnose`] at `rpm` for `geometry`.
///
/// # Errors
/// [`Error::Diagnostics`] for bad samples or settings.
pub fn diagnose_signal(
    x: &[f64],
    fs: f64,
    rpm: f64,
    geometry: &BearingGeometry,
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
}

/// Order of the rows and columns of [`CwruValidation::confusion`].
pub const VERDICTS: [Verdict; 4] = [Verdict::Outer, Verdict::Inner, Verdict::Ball, Verdict::None];

fn verdict_index(v: Verdict) -> usize {
    VERDICTS.iter().position(|x| *x == v).unwrap_or(3)
}

/// Lower-case name of a verdict (`outer`, `inner`, `ball`, `none`).
pub fn verdict_name(v: Verdict) -> &'static str {
    match v {
        Verdict::Outer => "outer",
        Verdict::Inner => "inner",
        Verdict::Ball => "ball",
        Verdict::None => "none",
    }
}

/// Snake-case name of a grade (`clear`, `probable`, `not_diagnosable`).
pub fn grade_name(g: Grade) -> &'static str {
    match g {
        Grade::Clear => "clear",
        Grade::Probable => "probable",
        Grade::NotDiagnosable => "not_diagnosable",
    }
}

impl CwruValidation {
    /// Number of records whose verdict matches the label.
    pub fn correct(&self) -> usize {
        self.rows.iter().filter(|r| r.correct).count()
    }

    /// The confusion table and the per-record grades as text.
    pub fn format(&self) -> String {
        let mut s = String::from(
            "record                      expected  verdict  grade            band (Hz)\n",
        );
        for r in &self.rows {
            s.push_str(&format!(
                "{:<27} {:<9} {:<8} {:<16} {:.0}-{:.0}{}\n",
                r.record.name,
                verdict_name(r.record.expected),
                verdict_name(r.diagnosis.verdict),
                grade_name(r.diagnosis.grade),
                r.diagnosis.band.low_hz,
                r.diagnosis.band.high_hz,
                if r.correct { "" } else { "   <-- wrong" }
            ));
        }
        s.push_str(
            "\nconfusion (rows: label, columns: verdict)\n          outer  inner   ball   none\n",
        );
        for (i, v) in VERDICTS.iter().enumerate() {
            s.push_str(&format!("{:<8}", verdict_name(*v)));
            for c in self.confusion[i] {
                s.push_str(&format!(" {c:>6}"));
            }
            s.push('\n');
        }
        s.push_str(&format!(
            "\n{} of {} records diagnosed as labelled\n",
            self.correct(),
            self.rows.len()
        ));
        s
    }
}

/// Diagnoses every record of `dir` (drive-end channel `DE`, CWRU 6205 geometry, default
/// [`DiagnosisConfig`]) in parallel. `progress` receives one line per record.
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
    let geometry = BearingGeometry::cwru_6205();
    let config = DiagnosisConfig::default();
    let rows = par_map(&records, |rec| {
        let x = io::read_npz(&rec.path, "DE")?;
        let d = diagnose_signal(&x, rec.sample_rate_hz, rec.rpm, &geometry, &config)?;
        progress(&format!(
            "{}: {} ({})",
            rec.name,
            verdict_name(d.verdict),
            grade_name(d.grade)
        ));
        Ok(CwruRow {
            correct: d.verdict == rec.expected,
            record: rec.clone(),
            diagnosis: d,
        })
    })
    .into_iter()
    .collect::<Result<Vec<CwruRow>, Error>>()?;
    let mut confusion = [[0usize; 4]; 4];
    for r in &rows {
        confusion[verdict_index(r.record.expected)][verdict_index(r.diagnosis.verdict)] += 1;
    }
    Ok(CwruValidation { rows, confusion })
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

/// Analyses the outer-race records of `dir` that carry a clock position (0.007-in defects
/// only, so that positions are compared at equal size) with the fixed-band envelope
/// analysis of the paper study (`[4·BPFO, 0.45·fs]`, slip 2 %), sorted 6:00, 3:00, 12:00.
///
/// # Errors
/// As [`cwru_validation`].
pub fn cwru_positions(dir: &Path) -> Result<Vec<PositionRow>, Error> {
    let geometry = BearingGeometry::cwru_6205();
    let mut rows = Vec::new();
    for rec in cwru_records(dir)? {
        let Some(pos) = rec.position.clone() else {
            continue;
        };
        if !rec.name.contains("_7_") {
            continue;
        }
        let x = io::read_npz(&rec.path, "DE")?;
        let f = geometry.fault_frequencies(rec.rpm / 60.0)?;
        let a = EnvelopeAnalysis::new()
            .with_band(4.0 * f.bpfo, 0.45 * rec.sample_rate_hz)?
            .with_slip(0.02)?
            .run(&x, rec.sample_rate_hz, &f)?;
        let b = a
            .line("BPFO")
            .cloned()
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
            bpfo_snr: b.snr,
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

/// SVG comparing measured positions with the model: BPFO envelope amplitude and RMS, each
/// divided by its value at 6:00 (270°), versus the position in the paper's convention.
///
/// # Errors
/// [`Error::Plot`] if drawing fails; [`Error::InvalidParameter`] if `measured` has no
/// 6:00 record or the two lists differ in length.
pub fn positions_figure(measured: &[PositionRow], model: &[AngleRow]) -> Result<String, Error> {
    let mut pairs: Vec<(&PositionRow, &AngleRow)> = measured
        .iter()
        .filter_map(|m| {
            model
                .iter()
                .find(|r| r.defect_deg == m.angle_deg)
                .map(|r| (m, r))
        })
        .collect();
    let reference = pairs
        .iter()
        .find(|(m, _)| m.angle_deg == 270.0)
        .copied()
        .ok_or_else(|| Error::InvalidParameter {
            name: "measured",
            value: format!("{} records", measured.len()),
            reason: "needs the 6:00 record and a model row at 270°".into(),
        })?;
    pairs.sort_by(|a, b| a.0.angle_deg.total_cmp(&b.0.angle_deg));
    let x: Vec<f64> = pairs.iter().map(|(m, _)| m.angle_deg).collect();
    let mb: Vec<f64> = pairs
        .iter()
        .map(|(m, _)| m.bpfo_amplitude_g / reference.0.bpfo_amplitude_g)
        .collect();
    let mr: Vec<f64> = pairs
        .iter()
        .map(|(m, _)| m.rms_g / reference.0.rms_g)
        .collect();
    let pb: Vec<f64> = pairs
        .iter()
        .map(|(_, r)| r.bpfo_amplitude / reference.1.bpfo_amplitude)
        .collect();
    let pr: Vec<f64> = pairs.iter().map(|(_, r)| r.rms / reference.1.rms).collect();
    plot::curves(
        "CWRU outer-race 0.007 in records vs model (relative to 6:00 = 270°)",
        "defect position (deg, paper convention: 0 = 3:00, 90 = 12:00, 270 = 6:00)",
        "value / value at 6:00",
        &[
            plot::Curve {
                label: "measured BPFO amplitude".into(),
                x: &x,
                y: &mb,
            },
            plot::Curve {
                label: "model BPFO amplitude".into(),
                x: &x,
                y: &pb,
            },
            plot::Curve {
                label: "measured RMS".into(),
                x: &x,
                y: &mr,
            },
            plot::Curve {
                label: "model RMS".into(),
                x: &x,
                y: &pr,
            },
        ],
    )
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
        assert!(CwruRecord::parse(Path::new("foo.npz")).is_err());
        assert!(CwruRecord::parse(Path::new("1797_IR_7_DE12.mat")).is_err());
    }
}
