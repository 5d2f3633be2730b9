//! The shaft speed a diagnosis uses (step 3 of the module docs of [`super`]): the
//! given one, or the given one refined from the shaft harmonics in the envelope
//! spectrum.
//!
//! With [`SpeedSource::ShaftHarmonics`] the harmonic comb `k f_r`, `k = 1..=`
//! [`SPEED_HARMONICS`], is fitted near the given `f_r` within `f_r (1 ± r)`, `r` =
//! `search_fraction` ([`crate::speed::shaft_speed_from_spectrum`],
//! [`crate::comb::fit_comb`]): each line placed between the bins by the interpolated
//! peak of [`crate::peak`] for the spectrum's window, then the least-squares
//! fundamental `f̂_r = Σ k f_k / Σ k²` (Hz) of the lines standing `detection_db` over
//! their local median, with its standard error `σ̂` (Hz).
//!
//! The estimate is **usable** if at least [`SPEED_MIN_LINES`] harmonics enter the fit
//! (one line alone may be a mains or other line near `f_r`) and it is more precise than
//! the given speed: `2 σ̂ ≤ ε f̂_r`, `ε` the relative uncertainty of the given speed
//! (`speed_tolerance`, default 0.2 %). The second condition rejects a "comb" of
//! unrelated peaks, e.g. side lobes of strong fault lines in a rectangular-window
//! spectrum, whose scatter about `k f̂_r` is a sizeable fraction of a bin.
//!
//! It is read first from the diagnosis's envelope spectrum (no extra transform); if that
//! gives no usable estimate (a band where the shaft does not modulate the resonance),
//! from the Hann amplitude spectrum of the raw signal
//! ([`crate::speed::shaft_speed_from_signal`]; side lobes falling as `1/ν³`). Without a
//! usable estimate the given speed is used and the report says so (`estimate: None`).
//! The fault frequencies, the deterministic lines and every family's search are then
//! taken at the speed used.
//!
//! On the CWRU rig (1797 rpm nominal, a speed that drifts by a few rpm) the estimates
//! lie within 0.2 % of the rpm in the record's name (test `tests/cwru.rs`).

use crate::comb::CombConfig;
use crate::error::Result;
use crate::spectrum::{Spectrum, SpectrumPlanner, Window};
use crate::speed::{
    shaft_speed_from_signal, shaft_speed_from_spectrum, SpeedEstimate, SpeedEvidence,
};
use bearing_kinematics::check;

/// Number of shaft harmonics fitted by [`SpeedSource::ShaftHarmonics`].
pub const SPEED_HARMONICS: usize = 10;

/// Minimum number of harmonics in the fit for an estimate to be used.
pub const SPEED_MIN_LINES: usize = 2;

/// Where the diagnosis takes the shaft speed from.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum SpeedSource {
    /// The speed given to [`super::diagnose`], as it is.
    Given,
    /// The given speed refined from the shaft harmonics of the envelope spectrum,
    /// searched within `given (1 ± search_fraction)` (module docs).
    ShaftHarmonics {
        /// Half-width of the search as a fraction of the given speed, in `(0, 0.2]`.
        search_fraction: f64,
    },
}

impl Default for SpeedSource {
    /// Shaft harmonics within ±1 % of the given speed.
    fn default() -> Self {
        SpeedSource::ShaftHarmonics {
            search_fraction: 0.01,
        }
    }
}

impl SpeedSource {
    /// The validation of the setting: a search fraction in `(0, 0.2]`.
    pub(crate) fn check(&self) -> core::result::Result<(), bearing_kinematics::ParameterError> {
        if let SpeedSource::ShaftHarmonics { search_fraction } = *self {
            check::positive("search_fraction", search_fraction)?;
            check::in_range(
                "search_fraction",
                search_fraction,
                ..=0.2,
                "must lie in (0, 0.2]",
            )?;
        }
        Ok(())
    }
}

/// The spectrum a speed estimate was read from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum SpeedSpectrum {
    /// The diagnosis's (squared) envelope spectrum.
    Envelope,
    /// The Hann amplitude spectrum of the raw signal (when the envelope spectrum gave no
    /// usable estimate).
    Signal,
}

/// The shaft speed of a [`super::Diagnosis`].
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct DiagnosisSpeed {
    /// The speed given to [`super::diagnose`], Hz.
    pub given_shaft_hz: f64,
    /// The speed the diagnosis used, Hz: the estimate's when one is used, else the
    /// given one.
    pub shaft_hz: f64,
    /// The estimate from the signal (`None`: [`SpeedSource::Given`], or no usable
    /// estimate in either spectrum, module docs).
    pub estimate: Option<SpeedEstimate>,
    /// The spectrum the estimate was read from.
    pub spectrum: Option<SpeedSpectrum>,
}

impl DiagnosisSpeed {
    /// The speed used, rpm (`60 shaft_hz`).
    pub fn rpm(&self) -> f64 {
        60.0 * self.shaft_hz
    }

    /// The estimated speed in rpm, if one was used.
    pub fn estimated_rpm(&self) -> Option<f64> {
        self.estimate.as_ref().map(SpeedEstimate::shaft_rpm)
    }
}

/// The settings and inputs of [`shaft_speed`].
pub(super) struct SpeedInputs<'a> {
    /// The envelope spectrum and its window.
    pub envelope: (&'a Spectrum, Window),
    /// The raw signal and its sample rate, Hz.
    pub signal: (&'a [f64], f64),
    /// The given shaft frequency, Hz.
    pub given_shaft_hz: f64,
    /// Level over the background at which a line counts, dB.
    pub detection_db: f64,
    /// Relative uncertainty of the given speed.
    pub tolerance: f64,
}

/// Whether `e` is usable: at least [`SPEED_MIN_LINES`] lines, and a 2σ interval
/// narrower than the given speed's uncertainty, `2 σ̂ ≤ tolerance · f̂_r`.
fn usable(e: &SpeedEstimate, tolerance: f64) -> bool {
    e.comb.harmonics_used >= SPEED_MIN_LINES
        && e.standard_error_hz
            .is_some_and(|se| 2.0 * se <= tolerance * e.shaft_hz)
}

/// The speed by `source` (module docs).
///
/// # Errors
/// [`crate::DiagnosticsError::Parameter`] for an invalid search fraction (excluded by
/// the configuration's checks); a spectrum too short for the comb, or no line, gives no
/// estimate rather than an error.
pub(super) fn shaft_speed(input: &SpeedInputs<'_>, source: SpeedSource) -> Result<DiagnosisSpeed> {
    let given = input.given_shaft_hz;
    let found = match source {
        SpeedSource::Given => None,
        SpeedSource::ShaftHarmonics { search_fraction } => {
            let comb = CombConfig::default()
                .with_search_fraction(search_fraction)?
                .with_harmonics(SPEED_HARMONICS)?
                .with_detection_db(input.detection_db)?;
            let (spectrum, window) = input.envelope;
            let ok = |e: &SpeedEstimate| usable(e, input.tolerance);
            shaft_speed_from_spectrum(
                spectrum,
                window,
                given,
                SpeedEvidence::ShaftHarmonics,
                &comb,
            )
            .ok()
            .filter(ok)
            .map(|e| (e, SpeedSpectrum::Envelope))
            .or_else(|| {
                let (x, fs) = input.signal;
                shaft_speed_from_signal(&mut SpectrumPlanner::new(), x, fs, given, &comb)
                    .ok()
                    .filter(ok)
                    .map(|e| (e, SpeedSpectrum::Signal))
            })
        }
    };
    let (estimate, spectrum) = found.map_or((None, None), |(e, s)| (Some(e), Some(s)));
    Ok(DiagnosisSpeed {
        given_shaft_hz: given,
        shaft_hz: estimate.as_ref().map_or(given, |e| e.shaft_hz),
        estimate,
        spectrum,
    })
}
