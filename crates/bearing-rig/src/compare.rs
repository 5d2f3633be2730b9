//! The same analysis for a simulated and a measured record (`sim_vs_measured`,
//! `docs/validation.md`): one function, [`RecordMetrics::of`], takes a record in g at
//! `fs` and returns every figure the validation compares.
//!
//! * RMS and kurtosis (non-excess) of the record;
//! * the fraction of the power in 2–5 kHz ([`super::identify::band_power_fraction`] of
//!   the Welch PSD) and the fast kurtogram's best band ([`super::identify::summarize`]);
//! * the diagnosis ([`diagnostics::diagnosis::diagnose`], default settings): verdict,
//!   grade, demodulation band; from its squared envelope spectrum the BPFO line's level
//!   over its local median background (`A/B`, linear), and BPFI's with its `± f_r`
//!   sidebands (levels over the same background, dB, and whether each is detected);
//! * the envelope amplitude at BPFO of the fixed-band analysis of the angular-position
//!   study (`bearing_simulation::analysis::position_analysis`), whose ratios between clock positions are
//!   compared;
//! * [`expected_kind`]: the one mapping from a simulated fault's race to the diagnosis'
//!   fault family, the verdict a record of that fault should get.

use bearing_model::Race;
use diagnostics::diagnosis::{DiagnosisConfig, FaultEvidence};
use diagnostics::frequencies::FaultKind;

use super::identify;
use crate::positions::bpfo_line_g;
use crate::Error;
use bearing_report::labels::{cwru_drive_end, diagnose_signal};

/// The diagnosis' fault family for a defect on `race`: the verdict a simulated record of
/// that fault should get (`Verdict::from` it). The one mapping from the model's
/// [`Race`] to the diagnosis' own type, which knows only what a measured signal shows.
pub fn expected_kind(race: Race) -> FaultKind {
    match race {
        Race::Outer => FaultKind::Outer,
        Race::Inner => FaultKind::Inner,
        // a ball (`Race` is non-exhaustive)
        _ => FaultKind::Ball,
    }
}

/// Band whose power fraction is compared, Hz (the 2–5 kHz).
pub const RESONANCE_BAND_HZ: (f64, f64) = (2000.0, 5000.0);

/// Every compared figure of one record (module docs).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct RecordMetrics {
    /// Record name.
    pub name: String,
    /// RMS, g.
    pub rms_g: f64,
    /// Kurtosis (non-excess).
    pub kurtosis: f64,
    /// Fraction of the power in [`RESONANCE_BAND_HZ`].
    pub power_fraction_2_5_khz: f64,
    /// The fast kurtogram's best band `(low, high)`, Hz.
    pub kurtogram_band_hz: (f64, f64),
    /// Verdict of the diagnosis (`outer`, `inner`, `ball`, `none`).
    pub verdict: &'static str,
    /// Its grade.
    pub grade: &'static str,
    /// The diagnosis' demodulation band, Hz.
    pub diagnosis_band_hz: (f64, f64),
    /// BPFO line over its local background in the squared envelope spectrum, `A/B`.
    pub bpfo_over_background: f64,
    /// BPFI line level over its background, dB.
    pub bpfi_level_db: f64,
    /// Levels of the sidebands BPFI − f_r and BPFI + f_r, dB.
    pub bpfi_sideband_db: (f64, f64),
    /// BPFI and both sidebands detected (at the diagnosis' detection threshold).
    pub bpfi_with_sidebands: bool,
    /// Envelope amplitude at BPFO of the position study's fixed-band analysis, g.
    pub position_bpfo_g: f64,
}

fn first_harmonic(e: &FaultEvidence) -> Option<&diagnostics::diagnosis::HarmonicEvidence> {
    e.harmonics.iter().find(|h| h.order == 1)
}

impl RecordMetrics {
    /// Measures record `x` (g) sampled at `fs` Hz from a shaft at `rpm` (6205 geometry).
    ///
    /// # Errors
    /// The diagnosis' and the analyses' errors (too short, non-finite samples).
    pub fn of(name: &str, x: &[f64], fs: f64, rpm: f64) -> Result<Self, Error> {
        Self::of_bearing(name, x, fs, rpm, &cwru_drive_end()?)
    }

    /// [`RecordMetrics::of`] for the bearing `geometry` (its fault frequencies for the
    /// diagnosis and the lines), e.g. the fan end's 6203.
    ///
    /// # Errors
    /// As [`RecordMetrics::of`].
    pub fn of_bearing(
        name: &str,
        x: &[f64],
        fs: f64,
        rpm: f64,
        geometry: &bearing_kinematics::Geometry,
    ) -> Result<Self, Error> {
        let geometry = *geometry;
        let (lo, hi) = RESONANCE_BAND_HZ;
        let s = identify::summarize(x, fs, lo, hi)?;
        let d = diagnose_signal(x, fs, rpm, &geometry, &DiagnosisConfig::default())?;
        let missing = |line: &'static str| Error::MissingLine {
            record: name.to_owned(),
            line,
        };
        let outer = d
            .evidence_for(FaultKind::Outer)
            .ok_or_else(|| missing("BPFO"))?;
        let bpfo = first_harmonic(outer).ok_or_else(|| missing("BPFO"))?;
        let inner = d
            .evidence_for(FaultKind::Inner)
            .ok_or_else(|| missing("BPFI"))?;
        let bpfi = first_harmonic(inner).ok_or_else(|| missing("BPFI"))?;
        let side = |offset: i32| {
            inner
                .sidebands
                .iter()
                .find(|s| s.harmonic == 1 && s.offset == offset)
        };
        let (sl, su) = (side(-1), side(1));
        let f = geometry.fault_frequencies_hz(rpm / 60.0)?;
        let position_bpfo_g =
            bpfo_line_g(x, fs, &f)?.ok_or_else(|| missing("position-study BPFO"))?;
        Ok(Self {
            name: name.to_owned(),
            rms_g: s.rms,
            kurtosis: s.kurtosis,
            power_fraction_2_5_khz: s.band_power_fraction,
            kurtogram_band_hz: (s.kurtogram_best.low_hz, s.kurtogram_best.high_hz),
            verdict: d.verdict.name(),
            grade: d.grade.name(),
            diagnosis_band_hz: (d.band.low_hz, d.band.high_hz),
            bpfo_over_background: bpfo.line.amplitude / bpfo.background,
            bpfi_level_db: bpfi.line.level_db,
            bpfi_sideband_db: (
                sl.map_or(f64::NEG_INFINITY, |s| s.line.level_db),
                su.map_or(f64::NEG_INFINITY, |s| s.line.level_db),
            ),
            bpfi_with_sidebands: bpfi.line.detected
                && sl.is_some_and(|s| s.line.detected)
                && su.is_some_and(|s| s.line.detected),
            position_bpfo_g,
        })
    }
}

/// Whether two bands `(low, high)` overlap.
pub fn bands_overlap(a: (f64, f64), b: (f64, f64)) -> bool {
    a.0 < b.1 && b.0 < a.1
}
