//! Settings of [`super::diagnose`], validated when set.

use bearing_kinematics::check;

use crate::band::{
    check_fallback_band, check_levels, check_min_bandwidth, BandSelection, Fallback, KurtogramRule,
};
use crate::demodulation::{Demodulation, EnvelopeKind};
use crate::discount::{check_mains, check_speed_tolerance};
use crate::drs::{DrsConfig, DrsPlanner};
use crate::error::Result;
use crate::filter::check_order;
use crate::frequencies::{check_harmonics, check_slip, FaultFrequencies, FaultKind};
use crate::spectrum::{tukey, Window};
use crate::whiten::WhitenPlanner;

use super::speed::SpeedSource;

/// Settings of [`super::diagnose`]; `Default` gives the values in the module docs.
///
/// Every setter validates its value and returns [`crate::DiagnosticsError::Parameter`]
/// (or [`crate::DiagnosticsError::InvalidOrder`] for the filter order) naming it, so a
/// configuration is valid by construction; deserialising (feature `serde`) runs the
/// same checks.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(try_from = "Settings", into = "Settings"))]
pub struct DiagnosisConfig(Settings);

/// The fields of a [`DiagnosisConfig`] (serialised as they are).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
struct Settings {
    band: BandSelection,
    kurtogram_levels: usize,
    min_bandwidth_hz: Option<f64>,
    significance_z: f64,
    fallback_band: Option<(f64, f64)>,
    filter_order: usize,
    envelope: EnvelopeKind,
    harmonics: usize,
    sidebands: usize,
    slip: f64,
    detection_db: f64,
    clear_db: f64,
    #[cfg_attr(feature = "serde", serde(default))]
    mains_hz: Option<f64>,
    #[cfg_attr(feature = "serde", serde(default = "default_speed_tolerance"))]
    speed_tolerance: f64,
    #[cfg_attr(feature = "serde", serde(default))]
    speed: SpeedSource,
    #[cfg_attr(feature = "serde", serde(default))]
    prewhitening: Prewhitening,
    #[cfg_attr(feature = "serde", serde(default = "default_alpha"))]
    alpha: f64,
}

/// Pre-whitening of the signal before band selection (step 0 of the module docs of
/// [`super`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Prewhitening {
    /// The signal as it is (the default: on the shared CWRU records pre-whitening did
    /// not improve the verdicts, `docs/diagnostics.md`).
    #[default]
    None,
    /// Cepstrum pre-whitening, `x_w = Re IFFT(X / |X|)` (Borghesani et al. 2013,
    /// [`crate::whiten`]): shaft harmonics and other discrete lines, and the
    /// resonances' spectral shape, flattened before the kurtogram and the band-pass.
    /// The record is first tapered by a Tukey window of [`CEPSTRUM_TAPER_ALPHA`]
    /// ([`crate::spectrum::tukey`]): a line that is not periodic in the record leaks
    /// into every bin, and whitening gives those bins the phase of the jump between
    /// the record's last and first samples, a burst at the record's ends that the
    /// kurtogram would take for the most impulsive band.
    Cepstrum,
    /// Discrete/random separation (Antoni & Randall 2004, [`crate::drs`]) with the
    /// defaults for the record, [`crate::drs::DrsConfig::for_record`]: the random
    /// part `x − d` replaces the signal, so shaft harmonics and other discrete lines
    /// are removed before the kurtogram and the band-pass while the resonances'
    /// spectral shape is kept. JSON `"drs"`.
    Drs,
}

impl Prewhitening {
    /// The label of the CLI, Python and JSON: `none`, `cepstrum`, `drs`.
    pub fn name(self) -> &'static str {
        match self {
            Prewhitening::None => "none",
            Prewhitening::Cepstrum => "cepstrum",
            Prewhitening::Drs => "drs",
        }
    }

    /// The signal that replaces `x` (sampled at `fs` Hz) in the diagnosis: `None`
    /// for [`Prewhitening::None`], else the pre-whitened record of the same length.
    ///
    /// # Errors
    /// Those of [`crate::whiten::WhitenPlanner::whiten_into`] and
    /// [`crate::drs::DrsPlanner::random_part`].
    pub fn apply(self, x: &[f64], fs: f64) -> Result<Option<Vec<f64>>> {
        Ok(match self {
            Prewhitening::None => None,
            Prewhitening::Cepstrum => {
                let mut tapered = tukey(x.len().max(1), CEPSTRUM_TAPER_ALPHA)?;
                tapered.truncate(x.len());
                tapered.iter_mut().zip(x).for_each(|(w, v)| *w *= v);
                Some(WhitenPlanner::new().whiten(&tapered)?)
            }
            Prewhitening::Drs => {
                Some(DrsPlanner::new().random_part(x, &DrsConfig::for_record(fs, x.len())?)?)
            }
        })
    }

    /// The option of a label ([`Prewhitening::name`]), `None` for another text.
    pub fn from_name(name: &str) -> Option<Self> {
        [
            Prewhitening::None,
            Prewhitening::Cepstrum,
            Prewhitening::Drs,
        ]
        .into_iter()
        .find(|p| p.name() == name)
    }
}

/// Taper fraction of the Tukey window applied before cepstrum pre-whitening
/// ([`Prewhitening::Cepstrum`]): a half cosine over 5 % of the record at each end.
/// Without it the whitened CWRU records carry a burst of 6–57 RMS at their ends
/// (2.5 times their largest interior sample, median of the 19 shared records);
/// with it their ends stay below the interior's largest sample (`docs/diagnostics.md`).
pub const CEPSTRUM_TAPER_ALPHA: f64 = 0.1;

/// Default relative uncertainty of the stated shaft speed (0.2 %).
const SPEED_TOLERANCE: f64 = 0.002;

#[cfg(feature = "serde")]
fn default_speed_tolerance() -> f64 {
    SPEED_TOLERANCE
}

/// Default family-wise false-alarm rate of a fault family on Gaussian noise
/// ([`crate::significance`]).
pub const DEFAULT_ALPHA: f64 = 1e-3;

#[cfg(feature = "serde")]
fn default_alpha() -> f64 {
    DEFAULT_ALPHA
}

/// `alpha` if it lies in the open interval `(0, 1)`.
fn check_alpha(alpha: f64) -> Result<f64> {
    Ok(check::in_range(
        "alpha",
        alpha,
        f64::MIN_POSITIVE..1.0,
        "must lie in (0, 1)",
    )?)
}

impl Default for DiagnosisConfig {
    fn default() -> Self {
        Self(Settings {
            band: BandSelection::Kurtogram,
            kurtogram_levels: 6,
            min_bandwidth_hz: None,
            significance_z: 4.0,
            fallback_band: None,
            filter_order: 4,
            envelope: EnvelopeKind::Squared,
            harmonics: 3,
            sidebands: 1,
            slip: 0.02,
            detection_db: 10.0,
            clear_db: 16.0,
            mains_hz: None,
            speed_tolerance: SPEED_TOLERANCE,
            speed: SpeedSource::default(),
            prewhitening: Prewhitening::None,
            alpha: DEFAULT_ALPHA,
        })
    }
}

impl Settings {
    /// Every field's check, then the configuration.
    fn validated(self) -> Result<DiagnosisConfig> {
        self.band.check()?;
        check_levels(self.kurtogram_levels)?;
        check_min_bandwidth(self.min_bandwidth_hz)?;
        check::finite("significance_z", self.significance_z)?;
        self.fallback_band.map(check_fallback_band).transpose()?;
        check_order(self.filter_order)?;
        check_harmonics(self.harmonics)?;
        check_slip(self.slip)?;
        check::finite("detection_db", self.detection_db)?;
        check::finite("clear_db", self.clear_db)?;
        self.mains_hz.map(check_mains).transpose()?;
        check_speed_tolerance(self.speed_tolerance)?;
        self.speed.check()?;
        check_alpha(self.alpha)?;
        Ok(DiagnosisConfig(self))
    }
}

impl TryFrom<Settings> for DiagnosisConfig {
    type Error = crate::DiagnosticsError;
    fn try_from(s: Settings) -> Result<Self> {
        s.validated()
    }
}

impl From<DiagnosisConfig> for Settings {
    fn from(c: DiagnosisConfig) -> Self {
        c.0
    }
}

/// A getter and a validated setter per field; the setter's `# Errors` is the
/// check of [`Settings::validated`] for that field.
macro_rules! fields {
    ($($(#[$get:meta])* $field:ident: $t:ty, $(#[$set:meta])* $setter:ident;)*) => {
        impl DiagnosisConfig {
            $(
                $(#[$get])*
                pub fn $field(&self) -> $t {
                    self.0.$field
                }
                $(#[$set])*
                pub fn $setter(self, $field: $t) -> Result<Self> {
                    Settings { $field, ..self.0 }.validated()
                }
            )*
        }
    };
}

fields! {
    /// Band selection (default [`BandSelection::Kurtogram`]).
    band: BandSelection,
    /// Sets the band selection.
    ///
    /// # Errors
    /// A fixed band whose edges are not finite with `0 < low_hz < high_hz`.
    with_band;

    /// Deepest kurtogram level (default 6, reduced to what the signal allows).
    kurtogram_levels: usize,
    /// Sets the deepest kurtogram level.
    ///
    /// # Errors
    /// 0 (a fixed band needs no kurtogram).
    with_kurtogram_levels;

    /// Narrowest band the kurtogram may choose, Hz (`None`, the default:
    /// `(harmonics + 1) × max(BPFO, BPFI, BSF)`).
    min_bandwidth_hz: Option<f64>,
    /// Sets the narrowest band the kurtogram may choose, Hz.
    ///
    /// # Errors
    /// A width that is not finite and positive.
    with_min_bandwidth_hz;

    /// Significance of the kurtogram maximum in standard deviations (default 4).
    significance_z: f64,
    /// Sets the significance (standard deviations) of the kurtogram maximum.
    ///
    /// # Errors
    /// A non-finite value.
    with_significance_z;

    /// Band used when the kurtogram's is rejected, Hz (`None`, the default:
    /// `[fs/8, 3fs/8]`).
    fallback_band: Option<(f64, f64)>,
    /// Sets the fallback band, Hz.
    ///
    /// # Errors
    /// Edges that are not finite with `0 <= low < high`.
    with_fallback_band;

    /// Butterworth prototype order of the band-pass (default 4).
    filter_order: usize,
    /// Sets the band-pass prototype order.
    ///
    /// # Errors
    /// [`crate::DiagnosticsError::InvalidOrder`] outside `1..=`[`crate::filter::MAX_ORDER`].
    with_filter_order;

    /// Envelope spectrum flavour (default squared).
    envelope: EnvelopeKind,
    /// Sets the envelope flavour.
    ///
    /// # Errors
    /// Never (every flavour is valid).
    with_envelope;

    /// Number of harmonics searched (default 3).
    harmonics: usize,
    /// Sets the number of harmonics.
    ///
    /// # Errors
    /// 0.
    with_harmonics;

    /// Number of sidebands on each side (default 1).
    sidebands: usize,
    /// Sets the number of sidebands per side.
    ///
    /// # Errors
    /// Never (0 searches no sideband).
    with_sidebands;

    /// Speed/slip tolerance as a fraction (default 0.02).
    slip: f64,
    /// Sets the slip tolerance (fraction).
    ///
    /// # Errors
    /// A value outside `[0, 0.2]`.
    with_slip;

    /// Detection threshold in dB over the local median of the **deterministic** lines
    /// (shaft harmonics, mains multiples; [`crate::discount`]) and of the speed fit
    /// (default 10). Fault lines are detected by the significance test at
    /// [`DiagnosisConfig::alpha`] instead ([`crate::significance`]).
    detection_db: f64,
    /// Sets the detection threshold of deterministic lines (dB).
    ///
    /// # Errors
    /// A non-finite value.
    with_detection_db;

    /// Level of the fundamental for a clear diagnosis, dB (default 16).
    clear_db: f64,
    /// Sets the clear-diagnosis level of the fundamental (dB).
    ///
    /// # Errors
    /// A non-finite value.
    with_clear_db;

    /// Mains frequency whose multiples are discounted, Hz (`None`, the default: not
    /// stated, no mains line is discounted; typically `Some(50.0)` or `Some(60.0)`).
    mains_hz: Option<f64>,
    /// States the mains frequency, Hz ([`crate::discount`]).
    ///
    /// # Errors
    /// A frequency that is not finite and positive.
    with_mains_hz;

    /// Relative uncertainty of the stated shaft speed (default 0.002): shaft harmonics
    /// `k f_r` are discounted within `Δf + speed_tolerance · k f_r` ([`crate::discount`]).
    speed_tolerance: f64,
    /// Sets the relative uncertainty of the shaft speed.
    ///
    /// # Errors
    /// A value outside `[0, 0.05]`.
    with_speed_tolerance;

    /// Where the shaft speed is taken from (default: refined from the shaft harmonics
    /// within ±1 % of the given speed, [`SpeedSource::ShaftHarmonics`]).
    speed: SpeedSource,
    /// Sets where the shaft speed is taken from ([`SpeedSource`]).
    ///
    /// # Errors
    /// A search fraction outside `(0, 0.2]`.
    with_speed;

    /// Pre-whitening before band selection (default [`Prewhitening::None`]).
    prewhitening: Prewhitening,
    /// Sets the pre-whitening.
    ///
    /// # Errors
    /// Never (every choice is valid).
    with_prewhitening;

    /// Family-wise false-alarm rate of each fault family on stationary Gaussian noise
    /// (default `1e-3`): the thresholds of the fault lines are set so that noise
    /// corroborates a family with probability at most `alpha`
    /// ([`crate::significance`]).
    alpha: f64,
    /// Sets the family-wise false-alarm rate.
    ///
    /// # Errors
    /// A value outside the open interval `(0, 1)`.
    with_alpha;
}

impl DiagnosisConfig {
    /// The band-selection rule of [`super::diagnose`] for lines `freqs` (Hz): these
    /// settings, with the automatic minimum bandwidth
    /// `(harmonics + 1) × max(BPFO, BPFI, BSF)` unless one is set.
    ///
    /// # Errors
    /// [`crate::DiagnosticsError::Parameter`] if the automatic width is not positive
    /// (lines that are not).
    pub fn kurtogram_rule(&self, freqs: &FaultFrequencies) -> Result<KurtogramRule> {
        let s = &self.0;
        let f_max = freqs.bpfo.max(freqs.bpfi).max(freqs.bsf);
        let min_bw = s
            .min_bandwidth_hz
            .unwrap_or((s.harmonics + 1) as f64 * f_max);
        let fallback = match s.fallback_band {
            None => Fallback::MiddleHalf,
            Some((low_hz, high_hz)) => Fallback::Band { low_hz, high_hz },
        };
        KurtogramRule::default()
            .with_levels(s.kurtogram_levels)?
            .with_min_bandwidth_hz(Some(min_bw))?
            .with_significance_z(Some(s.significance_z))?
            .with_fallback(fallback)
    }

    /// The highest frequency the fault families look at for lines `freqs` (Hz):
    /// `(harmonics · f0 + sidebands · spacing) · (1 + slip) + f_r` over the families.
    pub fn search_top_hz(&self, freqs: &FaultFrequencies) -> f64 {
        let s = &self.0;
        FaultKind::ALL
            .iter()
            .map(|k| {
                let f0 = k.fundamental(freqs);
                let sb = k.sideband_spacing(freqs).unwrap_or(0.0);
                (s.harmonics as f64 * f0 + s.sidebands as f64 * sb) * (1.0 + s.slip)
            })
            .fold(0.0, f64::max)
            + freqs.shaft
    }

    /// The demodulation of [`super::diagnose`]: these settings' order and envelope,
    /// rectangular window.
    pub fn demodulation(&self) -> Demodulation {
        Demodulation::from_checked(self.0.filter_order, self.0.envelope, Window::Rectangular)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::DiagnosticsError;

    #[test]
    fn setters_validate_and_name_the_parameter() {
        let c = DiagnosisConfig::default();
        let name = |r: Result<DiagnosisConfig>| match r {
            Err(DiagnosticsError::Parameter(p)) => p.name,
            other => panic!("{other:?}"),
        };
        assert_eq!(name(c.with_harmonics(0)), "harmonics");
        assert_eq!(name(c.with_slip(0.3)), "slip");
        assert_eq!(name(c.with_slip(f64::NAN)), "slip");
        assert_eq!(name(c.with_kurtogram_levels(0)), "kurtogram_levels");
        assert_eq!(name(c.with_min_bandwidth_hz(Some(0.0))), "min_bandwidth_hz");
        assert_eq!(name(c.with_significance_z(f64::INFINITY)), "significance_z");
        assert_eq!(name(c.with_fallback_band(Some((5.0, 1.0)))), "high_hz");
        assert_eq!(name(c.with_detection_db(f64::NAN)), "detection_db");
        assert_eq!(name(c.with_clear_db(f64::NAN)), "clear_db");
        for bad in [0.0, 1.0, -0.1, 1.5, f64::NAN, f64::INFINITY] {
            assert_eq!(name(c.with_alpha(bad)), "alpha");
        }
        assert_eq!(c.alpha(), 1e-3);
        assert_eq!(c.with_alpha(0.01).unwrap().alpha(), 0.01);
        assert_eq!(name(c.with_mains_hz(Some(0.0))), "mains_hz");
        assert_eq!(name(c.with_mains_hz(Some(f64::NAN))), "mains_hz");
        assert_eq!(name(c.with_speed_tolerance(0.1)), "speed_tolerance");
        assert_eq!(c.with_mains_hz(Some(60.0)).unwrap().mains_hz(), Some(60.0));
        assert_eq!(c.mains_hz(), None);
        let search = |search_fraction| SpeedSource::ShaftHarmonics { search_fraction };
        assert_eq!(name(c.with_speed(search(0.0))), "search_fraction");
        assert_eq!(name(c.with_speed(search(0.3))), "search_fraction");
        assert_eq!(name(c.with_speed(search(f64::NAN))), "search_fraction");
        assert_eq!(c.speed(), search(0.01));
        assert_eq!(
            c.with_speed(SpeedSource::Given).unwrap().speed(),
            SpeedSource::Given
        );
        assert_eq!(c.prewhitening(), Prewhitening::None);
        for p in [
            Prewhitening::None,
            Prewhitening::Cepstrum,
            Prewhitening::Drs,
        ] {
            assert_eq!(Prewhitening::from_name(p.name()), Some(p));
        }
        assert_eq!(Prewhitening::from_name("whiten"), None);
        let w = c.with_prewhitening(Prewhitening::Cepstrum).unwrap();
        assert_eq!(w.prewhitening(), Prewhitening::Cepstrum);
        assert_eq!(
            name(c.with_band(BandSelection::Fixed {
                low_hz: -1.0,
                high_hz: 5.0
            })),
            "low_hz"
        );
        assert!(matches!(
            c.with_filter_order(0),
            Err(DiagnosticsError::InvalidOrder { order: 0, .. })
        ));
        let c = c.with_harmonics(5).unwrap().with_sidebands(2).unwrap();
        assert_eq!((c.harmonics(), c.sidebands(), c.slip()), (5, 2, 0.02));
        assert_eq!(c.demodulation().filter_order(), 4);
    }
}
