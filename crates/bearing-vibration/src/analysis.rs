//! Envelope analysis of one signal: band-pass → Hilbert envelope → envelope spectrum →
//! amplitudes of the fault lines, with a local background for each line.
//!
//! The chain is the paper's (section VI) and uses the `diagnostics` crate for every step:
//! a zero-phase Butterworth band-pass ([`diagnostics::filter::butter`] +
//! [`diagnostics::filter::sosfiltfilt`], order 4 by default), the amplitude spectrum of the
//! envelope with its mean removed ([`diagnostics::spectrum::SpectrumPlanner::envelope_spectrum`],
//! Hann window, amplitude-scaled so that a sinusoidal modulation of amplitude `A` in the
//! envelope shows as a line of height `A`).
//!
//! For every line (the harmonics `k·f₀` of the chosen fault family, plus FTF and the shaft
//! frequency) the analysis reports
//!
//! * `detected_hz`, `amplitude`: the largest bin within `f (1 ± slip)` (default slip 1 %);
//! * `background`: the **median** of the envelope spectrum over `f ± max(f₀/4, 10 bins)`
//!   (`f₀` the family's fundamental; for FTF and shaft lines the line itself) — the same
//!   local background as [`diagnostics::diagnosis`] uses, robust because a median ignores
//!   the few lines inside the window;
//! * `snr = amplitude / background`.
//!
//! The band is either given ([`Band::Fixed`]) or chosen as the band of largest spectral
//! kurtosis by the fast kurtogram ([`Band::Kurtogram`]).

use diagnostics::filter::{butter, sosfiltfilt, BandType};
use diagnostics::frequencies::{FaultFrequencies, FaultKind};
use diagnostics::indicators::Indicators;
use diagnostics::spectrum::{Spectrum, SpectrumPlanner, Window};

use crate::Error;

/// How the band-pass before demodulation is chosen.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub enum Band {
    /// Fixed band `[low_hz, high_hz]`.
    Fixed {
        /// Lower edge, Hz.
        low_hz: f64,
        /// Upper edge, Hz.
        high_hz: f64,
    },
    /// The band of largest spectral kurtosis (fast kurtogram, levels up to `max_level`).
    Kurtogram {
        /// Deepest level of the kurtogram (each level halves the band width).
        max_level: usize,
    },
}

/// Settings of the envelope analysis (validated `with_*` setters).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct EnvelopeAnalysis {
    band: Band,
    filter_order: usize,
    harmonics: usize,
    slip: f64,
    family: FaultKind,
}

impl Default for EnvelopeAnalysis {
    fn default() -> Self {
        Self {
            band: Band::Kurtogram { max_level: 6 },
            filter_order: 4,
            harmonics: 3,
            slip: 0.01,
            family: FaultKind::Outer,
        }
    }
}

/// Amplitude of one line in the envelope spectrum.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct LineAmplitude {
    /// Label: `"BPFO"`, `"2xBPFO"`, ..., `"FTF"`, `"shaft"`.
    pub label: String,
    /// Kinematic frequency, Hz.
    pub expected_hz: f64,
    /// Frequency of the largest bin within `expected (1 ± slip)`, Hz.
    pub detected_hz: f64,
    /// Amplitude of that bin (envelope units = signal units).
    pub amplitude: f64,
    /// Median of the spectrum around the line (see the module docs).
    pub background: f64,
    /// `amplitude / background` (infinite if the background is zero).
    pub snr: f64,
}

/// Result of [`EnvelopeAnalysis::run`].
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct EnvelopeResult {
    /// The band-pass actually used, Hz.
    pub band_hz: (f64, f64),
    /// Time-domain indicators of the raw signal (peak, RMS, kurtosis, ...).
    pub indicators: Indicators,
    /// Envelope spectrum (amplitude, Hann window).
    pub spectrum: Spectrum,
    /// Harmonics of the fault family, then FTF and the shaft line.
    pub lines: Vec<LineAmplitude>,
}

impl EnvelopeResult {
    /// The line with this label (e.g. `"BPFO"`, `"2xBPFO"`, `"FTF"`, `"shaft"`).
    pub fn line(&self, label: &str) -> Option<&LineAmplitude> {
        self.lines.iter().find(|l| l.label == label)
    }
}

fn invalid(name: &'static str, value: impl std::fmt::Display, reason: &str) -> Error {
    Error::InvalidParameter {
        name,
        value: value.to_string(),
        reason: reason.to_owned(),
    }
}

impl EnvelopeAnalysis {
    /// Defaults: kurtogram band (levels ≤ 6), Butterworth order 4, 3 harmonics, 1 % slip,
    /// outer-race family.
    pub fn new() -> Self {
        Self::default()
    }

    /// Uses the fixed band `[low_hz, high_hz]`.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] unless `0 < low_hz < high_hz` (both finite). The upper
    /// limit `fs/2` is checked by [`EnvelopeAnalysis::run`].
    pub fn with_band(mut self, low_hz: f64, high_hz: f64) -> Result<Self, Error> {
        if !(low_hz.is_finite() && high_hz.is_finite() && low_hz > 0.0 && high_hz > low_hz) {
            return Err(invalid(
                "band",
                format!("{low_hz}:{high_hz}"),
                "need 0 < low < high (Hz)",
            ));
        }
        self.band = Band::Fixed { low_hz, high_hz };
        Ok(self)
    }

    /// Chooses the band with the fast kurtogram down to `max_level` (1..=10).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] outside 1..=10.
    pub fn with_kurtogram(mut self, max_level: usize) -> Result<Self, Error> {
        if !(1..=10).contains(&max_level) {
            return Err(invalid("max_level", max_level, "must be in 1..=10"));
        }
        self.band = Band::Kurtogram { max_level };
        Ok(self)
    }

    /// Butterworth order of the band-pass (1..=10).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] outside 1..=10.
    pub fn with_filter_order(mut self, order: usize) -> Result<Self, Error> {
        if !(1..=10).contains(&order) {
            return Err(invalid("filter_order", order, "must be in 1..=10"));
        }
        self.filter_order = order;
        Ok(self)
    }

    /// Number of harmonics of the family to report (1..=20).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] outside 1..=20.
    pub fn with_harmonics(mut self, harmonics: usize) -> Result<Self, Error> {
        if !(1..=20).contains(&harmonics) {
            return Err(invalid("harmonics", harmonics, "must be in 1..=20"));
        }
        self.harmonics = harmonics;
        Ok(self)
    }

    /// Relative half-width of the search band around each line (0 < slip ≤ 0.05).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] outside `(0, 0.05]`.
    pub fn with_slip(mut self, slip: f64) -> Result<Self, Error> {
        if !(slip > 0.0 && slip <= 0.05) {
            return Err(invalid("slip", slip, "must be in (0, 0.05]"));
        }
        self.slip = slip;
        Ok(self)
    }

    /// The fault family whose harmonics are reported (default outer race, BPFO).
    pub fn with_family(mut self, family: FaultKind) -> Self {
        self.family = family;
        self
    }

    /// The band setting.
    pub fn band(&self) -> Band {
        self.band
    }

    /// Analyses `x` sampled at `fs` Hz against the kinematic lines `lines`.
    ///
    /// # Errors
    /// [`Error::Diagnostics`] for a signal too short for the filter, a band outside
    /// `(0, fs/2)`, non-finite samples, or a line above the spectrum's range.
    pub fn run(
        &self,
        x: &[f64],
        fs: f64,
        lines: &FaultFrequencies,
    ) -> Result<EnvelopeResult, Error> {
        let indicators = Indicators::compute(x)?;
        let (lo, hi) = match self.band {
            Band::Fixed { low_hz, high_hz } => (low_hz, high_hz),
            Band::Kurtogram { max_level } => {
                let min_bw = 2.0 * (self.harmonics as f64 + 1.0) * self.family.fundamental(lines);
                kurtogram_band(x, fs, max_level, min_bw)?
            }
        };
        let sos = butter(self.filter_order, BandType::Bandpass(lo, hi), fs)?;
        let filtered = sosfiltfilt(&sos, x)?;
        let mut planner = SpectrumPlanner::new();
        let spectrum = planner.envelope_spectrum(&filtered, fs, Window::Hann)?;
        let f0 = self.family.fundamental(lines);
        let name = match self.family {
            FaultKind::Outer => "BPFO",
            FaultKind::Inner => "BPFI",
            FaultKind::Ball => "BSF",
        };
        let mut targets: Vec<(String, f64, f64)> = (1..=self.harmonics)
            .map(|k| {
                let label = if k == 1 {
                    name.to_owned()
                } else {
                    format!("{k}x{name}")
                };
                (label, k as f64 * f0, f0)
            })
            .collect();
        targets.push(("FTF".into(), lines.ftf, lines.ftf));
        targets.push(("shaft".into(), lines.shaft, lines.shaft));
        let lines = targets
            .into_iter()
            .map(|(label, f, fund)| line_amplitude(&spectrum, label, f, fund, self.slip))
            .collect::<Result<Vec<_>, Error>>()?;
        Ok(EnvelopeResult {
            band_hz: (lo, hi),
            indicators,
            spectrum,
            lines,
        })
    }
}

/// Band of largest kurtosis among those at least `min_bandwidth_hz` wide (so that the
/// envelope keeps the harmonics asked for), the overall best if none is that wide. Band
/// edges at 0 or fs/2 are pulled in by 1 % of the band width so that the Butterworth
/// design stays inside `(0, fs/2)`.
fn kurtogram_band(
    x: &[f64],
    fs: f64,
    max_level: usize,
    min_bandwidth_hz: f64,
) -> Result<(f64, f64), Error> {
    let levels = max_level
        .min(diagnostics::kurtogram::max_level(x.len()))
        .max(1);
    let k = diagnostics::kurtogram::fast_kurtogram(x, fs, levels)?;
    let best = k
        .best_with_min_bandwidth(min_bandwidth_hz)
        .unwrap_or(k.best);
    let margin = 0.01 * (best.high_hz - best.low_hz);
    Ok((best.low_hz.max(margin), best.high_hz.min(0.5 * fs - margin)))
}

/// Amplitude, detected frequency and local background of the line nearest `f_hz`, whose
/// family has fundamental `f0_hz` (definitions in the module docs).
///
/// # Errors
/// [`Error::Diagnostics`] if the line lies above the spectrum's last bin.
pub fn line_amplitude(
    spectrum: &Spectrum,
    label: String,
    f_hz: f64,
    f0_hz: f64,
    slip: f64,
) -> Result<LineAmplitude, Error> {
    let m = diagnostics::frequencies::BandMetrics::in_band(
        spectrum,
        f_hz * (1.0 - slip),
        f_hz * (1.0 + slip),
    )?;
    let half = (0.25 * f0_hz).max(10.0 * spectrum.frequency_step_hz);
    let mut bg: Vec<f64> = spectrum
        .bin_range((f_hz - half).max(0.0), f_hz + half)
        .map(|k| spectrum.values[k])
        .collect();
    let background = median(&mut bg);
    Ok(LineAmplitude {
        label,
        expected_hz: f_hz,
        detected_hz: m.peak_frequency_hz,
        amplitude: m.peak_amplitude,
        background,
        snr: if background > 0.0 {
            m.peak_amplitude / background
        } else {
            f64::INFINITY
        },
    })
}

fn median(v: &mut [f64]) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}
