//! What the diagnosis decided about interference and about the band's Gaussianity
//! (steps 4 and 7 of the module docs of [`super`]).

use core::fmt;

use crate::discount::{DeterministicLines, Discount};
use crate::mains::MainsDetection;
use crate::significance::KurtosisTest;
use crate::tonal::BandTones;

use super::Prewhitening;

/// Where the mains frequency whose multiples are discounted came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum MainsSource {
    /// Stated in the settings ([`super::DiagnosisConfig::with_mains_hz`]): an override.
    Stated,
    /// Found in the raw spectrum ([`crate::mains::detect_mains`]).
    Detected,
    /// Neither: no mains multiple is discounted.
    #[default]
    NotFound,
    /// Over shaft orders mains lines are not lines: not sought.
    NotApplicable,
}

impl MainsSource {
    /// `stated`, `detected`, `not_found`, `not_applicable`.
    pub fn name(self) -> &'static str {
        match self {
            MainsSource::Stated => "stated",
            MainsSource::Detected => "detected",
            MainsSource::NotFound => "not_found",
            MainsSource::NotApplicable => "not_applicable",
        }
    }
}

impl fmt::Display for MainsSource {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The interference the diagnosis found in a record and what it did about it.
#[derive(Debug, Clone, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Interference {
    /// The mains frequency whose multiples are discounted in the envelope spectrum,
    /// Hz (`None`: none).
    pub mains_hz: Option<f64>,
    /// Where it came from.
    pub source: MainsSource,
    /// The mains series found in the raw spectrum (sought even when the mains is
    /// stated; `None` if not found or over orders).
    pub detection: Option<MainsDetection>,
    /// Mains multiples found in the envelope spectrum and discounted.
    pub discounted_mains_lines: usize,
    /// Shaft harmonics found in the envelope spectrum and discounted.
    pub discounted_shaft_lines: usize,
    /// DFT bins of the mains' lines taken out of the record before the band was
    /// chosen ([`crate::mains::MainsRemover`]; 0: nothing removed).
    #[cfg_attr(feature = "serde", serde(default))]
    pub removed_mains_bins: usize,
    /// The pre-whitening applied (the setting: never chosen automatically, since
    /// discounting the lines found keeps the faults that pre-whitening loses).
    pub prewhitening: Prewhitening,
    /// The discrete lines of the demodulation band and whether they were taken out
    /// of the record before the demodulation ([`crate::tonal`]).
    #[cfg_attr(feature = "serde", serde(default))]
    pub tonal_band: TonalBand,
}

/// The decision about the demodulation band's discrete lines (step 2 of the module
/// docs of [`super`], [`crate::tonal`]): when the band's kurtosis is not
/// significantly above 3 and the band is tonal, its discrete lines are removed before
/// the demodulation (unless they are a fault frequency's harmonic comb), since the
/// squared envelope spectrum's Gaussian threshold does not hold for their beats.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct TonalBand {
    /// The discrete lines found in the band (`None`: not sought, the band being
    /// impulsive, or in a diagnosis read from JSON written before the field existed).
    pub tones: Option<BandTones>,
    /// `true` if the band-passed signal's kurtosis is significantly above 3 at
    /// `alpha` (its lines are then kept).
    pub impulsive: bool,
    /// The expected number of pairs of the band's lines whose difference falls in a
    /// family's fundamental window ([`crate::tonal::expected_beats`]); the band is
    /// tonal when it is at least 1.
    #[cfg_attr(feature = "serde", serde(default))]
    pub expected_beats: f64,
    /// The fundamental (Hz), within the slip of a fault frequency, of which the band's
    /// lines form a harmonic comb ([`crate::tonal::harmonic_comb`]: a slip-free
    /// fault's own raw comb, kept); `None`: none.
    #[cfg_attr(feature = "serde", serde(default))]
    pub comb_hz: Option<f64>,
    /// `true` if the band was tonal, not impulsive and not a fault's harmonic comb, and
    /// its lines were removed before the demodulation.
    pub removed: bool,
}

impl fmt::Display for TonalBand {
    /// `band: 95 discrete lines (tonal, not impulsive): removed before the
    /// demodulation (502 bins)`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let Some(t) = &self.tones else {
            return if self.impulsive {
                write!(f, "band impulsive: its discrete lines not sought, kept")
            } else {
                write!(f, "band's discrete lines not sought")
            };
        };
        write!(f, "band: {} discrete lines", t.lines)?;
        match (self.expected_beats >= 1.0, self.removed, self.impulsive) {
            (true, true, _) => write!(
                f,
                " (tonal, not impulsive): removed before the demodulation ({} bins)",
                t.bins
            ),
            (true, false, true) => write!(f, " (tonal), kept: the band is impulsive"),
            (true, false, false) if self.comb_hz.is_some() => write!(
                f,
                " (tonal), kept: a harmonic comb of {:.2} Hz, a fault's own",
                self.comb_hz.unwrap_or_default()
            ),
            (true, false, false) => write!(f, " (tonal), kept"),
            (false, _, _) => write!(f, " (not tonal), kept"),
        }
    }
}

impl Interference {
    /// The decision, from the mains found and the lines it discounted.
    pub(super) fn new(
        mains_hz: Option<f64>,
        source: MainsSource,
        detection: Option<MainsDetection>,
        lines: &DeterministicLines,
        prewhitening: Prewhitening,
        removed_mains_bins: usize,
        tonal_band: TonalBand,
    ) -> Self {
        let count = |d: Discount| lines.lines.iter().filter(|l| l.discount == d).count();
        Self {
            mains_hz,
            source,
            detection,
            discounted_mains_lines: count(Discount::Mains),
            discounted_shaft_lines: count(Discount::Shaft),
            removed_mains_bins,
            prewhitening,
            tonal_band,
        }
    }
}

impl fmt::Display for Interference {
    /// `mains 60 Hz detected in the raw spectrum (12 multiples): 3 of its multiples
    /// discounted in the envelope spectrum; 2 shaft harmonics discounted; no
    /// pre-whitening`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let raw = |d: &MainsDetection| format!("{} multiples in the raw spectrum", d.lines.len());
        match (self.mains_hz, self.source) {
            (Some(m), MainsSource::Detected) => write!(
                f,
                "mains {m} Hz detected ({}): {} of its multiples discounted in the envelope spectrum",
                self.detection.as_ref().map_or_else(String::new, raw),
                self.discounted_mains_lines
            )?,
            (Some(m), _) => {
                write!(
                    f,
                    "mains {m} Hz stated: {} of its multiples discounted in the envelope spectrum",
                    self.discounted_mains_lines
                )?;
                if let Some(d) = &self.detection {
                    write!(f, " (detected: {} Hz, {})", d.mains_hz, raw(d))?;
                }
            }
            (None, MainsSource::NotApplicable) => write!(f, "mains not sought over orders")?,
            (None, _) => write!(
                f,
                "no mains series in the raw spectrum: no mains multiple discounted"
            )?,
        }
        if self.removed_mains_bins > 0 {
            write!(
                f,
                "; its lines removed from the record before the band was chosen ({} bins)",
                self.removed_mains_bins
            )?;
        }
        write!(
            f,
            "; {} shaft harmonics discounted; pre-whitening: {}; {}",
            self.discounted_shaft_lines,
            self.prewhitening.name(),
            self.tonal_band
        )
    }
}

/// The evidence that the band's envelope is not that of stationary Gaussian noise
/// (step 7 of the module docs of [`super`]): a fault verdict needs its family's SES
/// comb significant at `alpha` or the band's kurtosis significantly above 3.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Cyclostationarity {
    /// The test of the band's kurtosis ([`crate::significance::KurtosisTest`]).
    pub kurtosis: KurtosisTest,
    /// The smallest p-value of the families' SES combs
    /// ([`super::FaultEvidence::p_value`]).
    pub ses_p_value: f64,
    /// The size of both tests.
    pub alpha: f64,
}

impl Cyclostationarity {
    /// `true` if the band's kurtosis is significantly above 3 at `alpha`.
    pub fn impulsive(&self) -> bool {
        self.kurtosis.significant(self.alpha)
    }

    /// `true` if the family with SES p-value `p_value` may be a fault: its comb is
    /// significant, or the band is impulsive.
    pub fn admits(&self, p_value: f64) -> bool {
        p_value <= self.alpha || self.impulsive()
    }
}

impl fmt::Display for Cyclostationarity {
    /// `band kurtosis 3.02 (z = 0.4, n_eff = 5012, 1 band): p = 0.34 — Gaussian at
    /// alpha = 0.001; best SES comb p = 0.2`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let k = &self.kurtosis;
        write!(
            f,
            "band kurtosis {:.2} (z = {:.1}, n_eff = {:.0}, chosen among {} bands): p = {:.3e} — {} at alpha = {}; best SES comb p = {:.3e}",
            k.kurtosis,
            k.z,
            k.effective_samples,
            k.bands,
            k.p_value,
            if self.impulsive() { "impulsive" } else { "not significantly above 3" },
            self.alpha,
            self.ses_p_value
        )
    }
}
