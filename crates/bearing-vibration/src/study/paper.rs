//! The paper's study: the Table I defect at every angle of a sweep, each run analysed in
//! one fixed band per preset (see [the module docs](super)).

use diagnostics::frequencies::{FaultFrequencies, Line, LineKey};

use crate::analysis::EnvelopeAnalysis;
use crate::scenario::{Bearing, Scenario, ScenarioResult};
use crate::sweep::par_map;
use crate::Error;
use crate::RunSettings;

/// Settings of [`paper_study`].
#[derive(Debug, Clone)]
pub struct PaperStudyConfig {
    /// Bearings to study (default both presets).
    pub presets: Vec<Bearing>,
    /// Shaft speed, rpm (default 1797, the speed of the paper's BPFO ≈ 107 Hz).
    pub shaft_rpm: f64,
    /// Radial load in N (`None`, the default: each preset's own load).
    pub load_n: Option<f64>,
    /// The runs' settings ([`RunSettings::new`], the default: 1.1 s simulated, of which
    /// 0.1 s settles and 1 s is analysed, 1 Hz bins, at 20 kHz with the automatic
    /// oversampling, 8; `with_oversampling(1)` = point sampling, which aliases).
    pub run: RunSettings,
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
            run: RunSettings::new(),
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
    /// [`Error::MissingLine`] if the analysis lacks one of the lines BPFO, 2×BPFO,
    /// 3×BPFO, FTF, f_r (i.e. it was run with fewer than 3 harmonics or another family).
    pub fn from_result(r: &ScenarioResult) -> Result<Self, Error> {
        let a = &r.analysis;
        let get = |key: LineKey| {
            a.line(key).copied().ok_or_else(|| Error::MissingLine {
                line: key.to_string(),
                present: a.lines.iter().map(|(k, _)| k.to_string()).collect(),
            })
        };
        let bpfo = |h| LineKey::new(Line::Bpfo, h);
        let (b1, b2, b3) = (get(bpfo(1)?)?, get(bpfo(2)?)?, get(bpfo(3)?)?);
        let (ftf, shaft) = (get(Line::Ftf.into())?, get(Line::Shaft.into())?);
        Ok(Self {
            preset: r.bearing,
            defect_deg: r.defect_deg.first().copied().ok_or(Error::NoDefect)?,
            peak_accel: a.indicators.peak,
            rms: a.indicators.rms,
            kurtosis: a.indicators.kurtosis,
            bpfo_expected_hz: b1.expected_hz,
            bpfo_detected_hz: b1.detected_hz,
            bpfo_amplitude: b1.amplitude,
            bpfo2_amplitude: b2.amplitude,
            bpfo3_amplitude: b3.amplitude,
            bpfo_snr: b1.snr(),
            bpfo2_snr: b2.snr(),
            bpfo3_snr: b3.snr(),
            ftf_amplitude: ftf.amplitude,
            ftf_snr: ftf.snr(),
            shaft_amplitude: shaft.amplitude,
            shaft_snr: shaft.snr(),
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
/// [`Error::Simulation`] for invalid settings.
pub fn paper_scenario(
    bearing: &Bearing,
    cfg: &PaperStudyConfig,
    deg: f64,
) -> Result<Scenario, Error> {
    let mut s = Scenario::new(bearing.clone())?;
    if let Some(w) = cfg.load_n {
        s = s.with_load_n(w)?;
    }
    let s = s
        .with_shaft_rpm(cfg.shaft_rpm)?
        .with_paper_defect_deg(deg)?
        .with_run(cfg.run.clone());
    let bpfo = s.frequencies()?.bpfo;
    let analysis = EnvelopeAnalysis::new()
        .with_band(4.0 * bpfo, 0.45 * cfg.run.sample_rate_hz())?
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
            let r = paper_scenario(bearing, cfg, deg).and_then(|s| Ok(s.run()?));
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
        let rows_at = |angles: &[f64]| -> Vec<AngleRow> {
            angles
                .iter()
                .filter_map(|d| rows.iter().find(|r| r.defect_deg == *d).cloned())
                .collect()
        };
        let (sweep, table) = (rows_at(&cfg.sweep_deg), rows_at(&cfg.table_deg));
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
