//! Envelope analysis of one signal: band-pass → Hilbert envelope → envelope spectrum →
//! evidence of the fault lines, each with its local background.
//!
//! [`EnvelopeAnalysis`] is a configuration of the `diagnostics` building blocks, with no
//! signal processing of its own:
//!
//! 1. the band ([`diagnostics::band::select_band`]): fixed, or the fast kurtogram's band of
//!    largest spectral kurtosis among those at least `2 (h + 1) f₀` wide (so that the
//!    envelope keeps the `h` harmonics of the family's fundamental `f₀`), the overall best
//!    if none is that wide, edges pulled in by 1 % of the band width;
//! 2. the demodulation ([`diagnostics::demodulation::Demodulation`]): zero-phase
//!    Butterworth band-pass (order 4 by default), amplitude spectrum of the envelope with
//!    its mean removed, Hann window, scaled so that a sinusoidal modulation of amplitude
//!    `A` in the envelope shows as a line of height `A`;
//! 3. the lines ([`diagnostics::lines::line_evidence`]): the harmonics `k·f₀` of the
//!    family, then FTF and the shaft line `f_r`; for each the largest bin within
//!    `f (1 ± slip)` (default slip 1 %) and the **median** of the spectrum over
//!    `f ± max(f₀/4, 10 bins)` as its background ([`diagnostics::background`]), and the
//!    line's frequency between the bins (`line_hz`, the interpolated peak of
//!    [`diagnostics::peak`] for the demodulation's window).

use diagnostics::background::BackgroundWindow;
use diagnostics::band::{select_band, BandSelection, EdgeMargin, Fallback, KurtogramRule};
use diagnostics::demodulation::{Demodulation, EnvelopeKind};
use diagnostics::frequencies::{FaultFrequencies, FaultKind, Line, LineKey};
use diagnostics::indicators::Indicators;
use diagnostics::lines::{line_evidence, LineEvidence, PeakSearch};
use diagnostics::spectrum::{Spectrum, SpectrumPlanner, Window};

use crate::Error;
use bearing_kinematics::ParameterError;

/// Settings of the envelope analysis (validated `with_*` setters).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnvelopeAnalysis {
    band: BandSelection,
    kurtogram_levels: usize,
    demodulation: Demodulation,
    harmonics: usize,
    slip: f64,
    family: FaultKind,
}

impl Default for EnvelopeAnalysis {
    fn default() -> Self {
        Self {
            band: BandSelection::Kurtogram,
            kurtogram_levels: 6,
            demodulation: Demodulation::default()
                .with_envelope(EnvelopeKind::Envelope)
                .and_then(|d| d.with_window(Window::Hann))
                .expect("infallible setters"),
            harmonics: 3,
            slip: 0.01,
            family: FaultKind::Outer,
        }
    }
}

/// Result of [`EnvelopeAnalysis::run`].
#[derive(Debug, Clone, PartialEq)]
pub struct EnvelopeResult {
    /// The band-pass actually used, Hz.
    pub band_hz: (f64, f64),
    /// Time-domain indicators of the raw signal (peak, RMS, kurtosis, ...).
    pub indicators: Indicators,
    /// Envelope spectrum (amplitude, Hann window).
    pub spectrum: Spectrum,
    /// Harmonics of the fault family, then FTF and the shaft line, each with its key.
    pub lines: Vec<(LineKey, LineEvidence)>,
}

impl EnvelopeResult {
    /// The evidence of a line (`Line::Bpfo`, `LineKey::new(Line::Bpfo, 2)?`, `Line::Ftf`,
    /// `Line::Shaft`, ...), if the analysis measured it.
    pub fn line(&self, key: impl Into<LineKey>) -> Option<&LineEvidence> {
        let key = key.into();
        self.lines.iter().find(|(k, _)| *k == key).map(|(_, e)| e)
    }
}

fn invalid(name: &'static str, value: f64, rule: &'static str) -> Error {
    ParameterError::new(name, value, rule).into()
}

impl EnvelopeAnalysis {
    /// Defaults: kurtogram band (levels ≤ 6), Butterworth order 4, envelope (not squared)
    /// with a Hann window, 3 harmonics, 1 % slip, outer-race family.
    pub fn new() -> Self {
        Self::default()
    }

    /// Uses the fixed band `[low_hz, high_hz]`.
    ///
    /// # Errors
    /// [`Error::Diagnostics`] unless `0 < low_hz < high_hz` (both finite). The upper
    /// limit `fs/2` is checked by [`EnvelopeAnalysis::run`].
    pub fn with_band(mut self, low_hz: f64, high_hz: f64) -> Result<Self, Error> {
        self.band = BandSelection::fixed(low_hz, high_hz)?;
        Ok(self)
    }

    /// Chooses the band with the fast kurtogram down to `max_level` (1..=10).
    ///
    /// # Errors
    /// [`Error::Parameter`] outside 1..=10.
    pub fn with_kurtogram(mut self, max_level: usize) -> Result<Self, Error> {
        if !(1..=10).contains(&max_level) {
            return Err(invalid("max_level", max_level as f64, "must be in 1..=10"));
        }
        self.band = BandSelection::Kurtogram;
        self.kurtogram_levels = max_level;
        Ok(self)
    }

    /// Butterworth order of the band-pass (1..=10).
    ///
    /// # Errors
    /// [`Error::Parameter`] outside 1..=10.
    pub fn with_filter_order(mut self, order: usize) -> Result<Self, Error> {
        if !(1..=10).contains(&order) {
            return Err(invalid("filter_order", order as f64, "must be in 1..=10"));
        }
        self.demodulation = self.demodulation.with_filter_order(order)?;
        Ok(self)
    }

    /// Number of harmonics of the family to report (1..=20).
    ///
    /// # Errors
    /// [`Error::Parameter`] outside 1..=20.
    pub fn with_harmonics(mut self, harmonics: usize) -> Result<Self, Error> {
        if !(1..=20).contains(&harmonics) {
            return Err(invalid("harmonics", harmonics as f64, "must be in 1..=20"));
        }
        self.harmonics = harmonics;
        Ok(self)
    }

    /// Relative half-width of the search band around each line (0 < slip ≤ 0.05).
    ///
    /// # Errors
    /// [`Error::Parameter`] outside `(0, 0.05]`.
    pub fn with_slip(mut self, slip: f64) -> Result<Self, Error> {
        if !(slip > 0.0 && slip <= 0.05) {
            return Err(invalid("slip", slip, "must be in (0, 0.05]"));
        }
        self.slip = slip;
        Ok(self)
    }

    /// The fault family whose harmonics are reported (default outer race, BPFO). Never
    /// fails; returns `Result` so that every setter chains with `?`.
    pub fn with_family(mut self, family: FaultKind) -> Result<Self, Error> {
        self.family = family;
        Ok(self)
    }

    /// The band setting.
    pub fn band(&self) -> BandSelection {
        self.band
    }
    /// Deepest kurtogram level (used with [`BandSelection::Kurtogram`]).
    pub fn kurtogram_levels(&self) -> usize {
        self.kurtogram_levels
    }
    /// Band-pass order, envelope flavour and window.
    pub fn demodulation(&self) -> Demodulation {
        self.demodulation
    }
    /// Number of harmonics reported.
    pub fn harmonics(&self) -> usize {
        self.harmonics
    }
    /// Relative half-width of the line search.
    pub fn slip(&self) -> f64 {
        self.slip
    }
    /// The fault family reported.
    pub fn family(&self) -> FaultKind {
        self.family
    }

    /// The keys of the lines [`EnvelopeAnalysis::run`] measures, in its order.
    pub fn line_keys(&self) -> Vec<LineKey> {
        self.family
            .line()
            .harmonics(self.harmonics)
            .chain([LineKey::from(Line::Ftf), LineKey::from(Line::Shaft)])
            .collect()
    }

    /// Analyses `x` sampled at `fs` Hz against the kinematic lines `lines` (module docs).
    ///
    /// # Errors
    /// [`Error::Diagnostics`] for a signal too short for the filter or the kurtogram, a
    /// band outside `(0, fs/2)`, non-finite samples, or a line above the spectrum's range.
    pub fn run(
        &self,
        x: &[f64],
        fs: f64,
        lines: &FaultFrequencies,
    ) -> Result<EnvelopeResult, Error> {
        let indicators = Indicators::compute(x)?;
        let f0 = self.family.fundamental(lines);
        let rule = KurtogramRule::default()
            .with_levels(self.kurtogram_levels)?
            .with_min_bandwidth_hz(Some(2.0 * (self.harmonics as f64 + 1.0) * f0))?
            .with_significance_z(None)?
            .with_fallback(Fallback::KurtogramBest)?
            .with_edge_margin(EdgeMargin::Bandwidth(0.01))?;
        let band = select_band(x, fs, &self.band, &rule)?.band;
        let mut planner = SpectrumPlanner::new();
        let spectrum = self
            .demodulation
            .apply(&mut planner, x, fs, &band)?
            .spectrum;
        let background = BackgroundWindow::default();
        let lines = self
            .line_keys()
            .into_iter()
            .map(|key| {
                let e = line_evidence(
                    &spectrum,
                    lines,
                    key,
                    PeakSearch::Slip(self.slip),
                    &background,
                )?
                .with_window(&spectrum, self.demodulation.window());
                Ok((key, e))
            })
            .collect::<Result<Vec<_>, Error>>()?;
        Ok(EnvelopeResult {
            band_hz: (band.low_hz, band.high_hz),
            indicators,
            spectrum,
            lines,
        })
    }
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
) -> Result<EnvelopeResult, Error> {
    EnvelopeAnalysis::new()
        .with_band(4.0 * f.bpfo, 0.45 * fs)?
        .with_slip(0.02)?
        .run(x, fs, f)
}
