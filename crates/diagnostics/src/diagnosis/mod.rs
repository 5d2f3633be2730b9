//! Graded bearing diagnosis from one vibration signal.
//!
//! The benchmark method of W. A. Smith and R. B. Randall, "Rolling element bearing
//! diagnostics using the Case Western Reserve University data: A benchmark study",
//! *MSSP* 64–65 (2015) 100–131 — band selection by the fast kurtogram, squared
//! envelope spectrum (SES), search for the fault families — with an explicit,
//! reproducible rule in place of visual inspection:
//!
//! 0. **Pre-whitening** (optional, [`Prewhitening`]; default none): cepstrum
//!    pre-whitening `x_w = Re IFFT(X/|X|)` of the record tapered by a Tukey window
//!    ([`crate::whiten`], [`CEPSTRUM_TAPER_ALPHA`]), or the random part
//!    of the discrete/random separation ([`crate::drs`], defaults for the record),
//!    replaces the signal in the steps below (the indicators stay those of the raw
//!    signal).
//!
//!    Before it, the **working rate** ([`WorkingRate`], module `rate`): the record's
//!    occupied bandwidth `f_occ` ([`crate::occupied`]); a record sampled far above it
//!    is decimated to `fs/q` ([`crate::resample::decimate`], `q` the largest integer
//!    with `f_occ ≤ 0.7 fs/(2q)` and `fs/(2q) ≥ 2 min_bandwidth_hz`), the kurtogram's
//!    levels are counted from `f_occ` rather than `fs/2`, and bands above `f_occ` are
//!    not searched. A full-band record is analysed as it is ([`Diagnosis::working_rate`]
//!    is `None`).
//! 1. **Band** ([`crate::band`]). [`BandSelection::Kurtogram`]: the fast kurtogram
//!    ([`crate::kurtogram`]) down to `kurtogram_levels`, restricted to bands at
//!    least `min_bandwidth_hz` wide (default `(harmonics + 1) × max(BPFO, BPFI,
//!    BSF)`, so that the demodulated band holds the harmonics searched). If the
//!    chosen band's kurtosis is not significant — not above `significance_z = 4`
//!    standard deviations `2/√L` of the estimate for a Gaussian signal of `L`
//!    samples — or the signal is too short for a kurtogram, the fixed
//!    `fallback_band` is used (default `[fs/8, 3fs/8]`). [`BandSelection::Fixed`]
//!    uses the given band. Edges are kept in `[0.01, 0.99] × fs/2`
//!    ([`DiagnosisConfig::kurtogram_rule`]).
//! 2. **Spectrum** ([`crate::demodulation`]). Order-`filter_order` (default 4) Butterworth band-pass,
//!    zero-phase ([`crate::filter::sosfiltfilt`]), then the squared envelope spectrum
//!    (default; or the envelope spectrum), rectangular window, mean removed.
//!
//!    **Tonal band** ([`crate::tonal`], [`TonalBand`]): unless the band-passed
//!    signal's kurtosis is significantly above 3 (the test of step 7), the band's
//!    discrete lines are sought in the DFT of the signal the band-pass takes (a bin
//!    whose tail over its local median is at most `alpha / T`, `T` the band's bins,
//!    and its leakage). If the band holds enough lines that their differences are
//!    expected to fall in a family's fundamental window
//!    ([`crate::tonal::expected_beats`] ≥ 1; tones beat, putting lines at their
//!    differences into the SES, which the Gaussian threshold of step 5 does not
//!    expect) and they are not a
//!    harmonic comb of a fault frequency within the slip
//!    ([`crate::tonal::harmonic_comb`]: a slip-free fault's own raw comb), those bins
//!    are set to their background (phase kept) and the same band is demodulated again.
//!    A bearing fault, second-order cyclostationary with a random carrier (Antoni
//!    2007), has no discrete lines of its own there and is kept.
//!    [`Interference::tonal_band`] reports the lines found and what was decided.
//! 3. **Speed** ([`SpeedSource`], [`DiagnosisSpeed`]). By default the given shaft speed is
//!    refined from the shaft harmonics `k f_r`, `k ≤ 10`, of this spectrum within
//!    ±1 % ([`crate::speed`], a comb fit of lines placed between the bins; if this
//!    spectrum gives no usable estimate, the raw signal's Hann spectrum); the estimate
//!    is used if at least two harmonics stand `detection_db` over their background and
//!    its `2σ` is within `speed_tolerance`, and [`Diagnosis::speed`] reports it. The
//!    fault frequencies below are taken at the speed used.
//! 4. **Deterministic lines** ([`crate::discount`], [`crate::mains`]). The mains
//!    frequency is looked for in the raw (rectangular-window) spectrum of the record:
//!    50 or 60 Hz with at least three significant multiples, the false detection rate
//!    on Gaussian noise at most `alpha` ([`crate::mains::detect_mains`]); a stated
//!    one ([`DiagnosisConfig::with_mains_hz`]) overrides it. [`Diagnosis::interference`]
//!    reports which, and what was done: the mains' lines, when the raw spectrum shows
//!    them, are taken out of the record before steps 1 and 2
//!    ([`crate::mains::MainsRemover`]; not with pre-whitening, which flattens them
//!    already), and whatever of them remains in the envelope
//!    spectrum is discounted (pre-whitening itself stays the setting). Shaft harmonics `k f_r` and
//!    the mains multiples `m f_mains` that
//!    stand `detection_db` above their local median within `Δf + ε·k f` (`ε` =
//!    `speed_tolerance`, default 0.2 %, or 0.1 % for the mains) are found, and their
//!    bins (with their leakage) are masked.
//! 5. **Evidence per family** ([`crate::lines`], [`crate::background`]; outer: BPFO;
//!    inner: BPFI with shaft sidebands; ball: BSF, 2×BSF, ... with FTF sidebands and
//!    the cage line FTF). The fundamental is estimated by a harmonic comb blind to the
//!    masked bins ([`crate::lines::comb_fundamental_masked`]) over `f0 (1 ± slip)`
//!    (default slip 2 %): for each candidate bin, the sum over harmonics
//!    `h = 1..=harmonics` (default 3) of the levels (dB, floored at 0) of the largest
//!    line within `±⌈h/2⌉` bins of `h f`; the best candidate is `f̂`. Each line's
//!    **level** is `20 log10(A / B)`, `A` its peak amplitude and `B` the **median** of
//!    the spectrum over `h f0 ± max(f0/4, 10 bins)` (the local background; the median
//!    ignores the few lines in the window). Sidebands (`±1..=sidebands`, default 1)
//!    are measured likewise at `h f̂ ± s Δ (f̂/f0)`, the cage line at `FTF (f̂/f0)`. A
//!    line is **detected** if its level is at least its **threshold**: the level that
//!    a bin of stationary Gaussian noise exceeds, over the median of a window of as
//!    many bins, with the per-bin probability `p*` that makes the family's
//!    false-alarm rate at most `alpha` (default `10⁻³`, Bonferroni over the comb's
//!    candidates and the bins searched; [`crate::significance`], about 10 dB). Each
//!    family's **p-value** ([`FaultEvidence::p_value`]) is the smallest `alpha` at
//!    which it would be corroborated. A line is **discounted** ([`Discount`]) when a deterministic
//!    line masks it, or when a stronger deterministic line lies in its search window
//!    `nominal (1 ± slip)` (it cannot be told from that line's sidebands).
//! 6. **Shared lines.** Some harmonics of different families nearly coincide
//!    (on a 6205: 2×BPFO = 7.17 f_r and 3×BSF = 7.07 f_r; 3×BPFO = 10.75 f_r and
//!    2×BPFI = 10.83 f_r), and a family with modulation has lines at `m f̂ + s Δ`
//!    (on a 6205, BPFI − 3 f_r = 2.415 f_r lies in the ball's search band). A harmonic
//!    whose search band overlaps that of a harmonic of another family whose principal
//!    line is at a higher level is attributed to that family and not counted (it stays
//!    in the evidence, marked `shared_with`); so is every harmonic of a comb whose
//!    fundamental `f̂` lies at `m f̂' + s Δ'` of another family (`|s| ≤ 3`, within the
//!    search tolerances): its harmonics are that family's lines too. Such an image is
//!    taken only by a family whose modulation is present (at least
//!    [`MODULATION_LINES`] of its sidebands and cage line detected), from a family
//!    that is weaker, or that should show a modulation and does not (an inner race
//!    without shaft sidebands; the outer race, with none to show, keeps its comb
//!    against a weaker family: BPFO = z·FTF lies on every ball lattice): on
//!    a 6205, `2 BSF + 2 FTF` = 5.511 f_r lies at +1.75 % of BPFI, and a ball fault's
//!    cage-rate sidebands, stronger than its 2×BSF carrier when the cage modulates both
//!    the strike heights and the ball's spin, made an unmodulated inner comb.
//! 7. **Corroboration and grade of each family** (in the spirit of Smith & Randall's
//!    categories "clearly diagnosable", "partially diagnosable", "not diagnosable").
//!    A line is **counted** if it is detected, not shared and not discounted; a
//!    sideband only around a counted harmonic. The family's [`Support`]:
//!    [`Support::Harmonics`] (at least two counted harmonics),
//!    [`Support::Modulation`] (one, and at least two counted lines of the modulation
//!    the family must have: shaft sidebands for the inner race, FTF sidebands and the
//!    cage line for the ball), [`Support::LoneLine`] or [`Support::Nothing`]. Its
//!    principal line is the fundamental (ball: the stronger of BSF and 2×BSF).
//!    * [`Grade::Clear`]: the principal line counted at `clear_db` (default 16 dB,
//!      noise false-alarm rate `2^{−40}`) or more **and** at least two counted
//!      harmonics;
//!    * [`Grade::Probable`]: corroborated (harmonics or modulation);
//!    * [`Grade::NotDiagnosable`] otherwise — **a lone line, however strong, never
//!      gives a fault verdict**.
//!
//!    **Cyclostationarity** ([`Cyclostationarity`]): a family probable or better
//!    needs evidence that the band's envelope is not that of stationary Gaussian
//!    noise — its SES comb's p-value at most `alpha`, or the band's kurtosis
//!    significantly above 3 at `alpha` ([`crate::significance::KurtosisTest`],
//!    `var κ ≈ 24 Σρ⁴/n`, Bonferroni over the kurtogram's cells); otherwise it is not
//!    diagnosable. A record whose band is Gaussian and whose lines are all discounted
//!    interference is therefore `none`.
//! 8. **Findings and verdict.** Every family is returned as a [`Finding`], best first
//!    (grade, then score: the sum of the levels in dB of its counted harmonics). The
//!    verdict is the first; but when a race family and the ball family are both
//!    probable or better ([`Coexistence`]), the race is named only if its own comb is
//!    clear, otherwise the ball; and with the ball probable or better, a race comb of
//!    two or more detected lines that are all attributed to the ball is reported as
//!    coexisting ([`Coexistence::race_on_ball_lines`], with the grade it would have
//!    alone) and the ball named. A `Clear` verdict is downgraded to `Probable` unless
//!    it **dominates**: its score is at least [`DOMINANCE`] (2) times that of every
//!    other family at `Probable` or better. No family at `Probable` or better gives
//!    [`Verdict::None`] with [`Grade::NotDiagnosable`]: no bearing-fault signature
//!    was found — which cannot, from an envelope spectrum alone, tell a healthy
//!    bearing from an undetectable fault. [`Diagnosis::explanation`] renders the
//!    verdict from the returned evidence by these steps.
//!
//! The rule is deliberately simple: every threshold is a named setting, the
//! detection threshold is set by the noise statistics (not tuned on data), and the
//! evidence behind the verdict is returned in full for a human to check.
//!
//! ```
//! use bearing_kinematics::catalogue;
//! use diagnostics::diagnosis::{diagnose, DiagnosisConfig, Verdict};
//! # fn main() -> Result<(), diagnostics::DiagnosticsError> {
//! let (fs, shaft) = (12_000.0, 30.0);
//! let geometry = catalogue::lookup("6205-2RS JEM").expect("in the catalogue");
//! let bpfo = geometry.fault_frequencies_hz(shaft)?.bpfo;
//! // Decaying 3 kHz bursts at BPFO plus a little deterministic "noise".
//! let x: Vec<f64> = (0..48_000)
//!     .map(|i| {
//!         let t = i as f64 / fs;
//!         let tau = t % (1.0 / bpfo);
//!         (-600.0 * tau).exp() * (2.0 * std::f64::consts::PI * 3000.0 * tau).sin()
//!             + 0.05 * ((i * 7919 % 1000) as f64 / 500.0 - 1.0)
//!     })
//!     .collect();
//! let d = diagnose(&x, fs, shaft, &geometry, &DiagnosisConfig::default())?;
//! assert_eq!(d.verdict, Verdict::Outer);
//! assert_eq!(d.verdict.to_string(), "outer");
//! # Ok(())
//! # }
//! ```

mod config;
mod evidence;
mod explain;
mod grading;
mod interference;
mod orders;
mod rate;
mod speed;
mod verdict;

use bearing_kinematics::check;

pub use config::{DiagnosisConfig, Prewhitening, CEPSTRUM_TAPER_ALPHA, DEFAULT_ALPHA};
pub use evidence::{FaultEvidence, HarmonicEvidence, LineTest, SidebandEvidence};
pub use grading::{Grade, Support, MODULATION_LINES, MODULATION_ORDER};
pub use interference::{Cyclostationarity, Interference, MainsSource, TonalBand};
pub use orders::{diagnose_in_orders, Domain};
pub use rate::{WorkingRate, OCCUPIED_BINS_PER_BAND};
pub use speed::{DiagnosisSpeed, SpeedSource, SpeedSpectrum, SPEED_HARMONICS, SPEED_MIN_LINES};
pub use verdict::{Coexistence, Finding, Verdict, DOMINANCE};
// Defined in their own modules; re-exported because the settings and the result hold them.
pub use crate::band::{BandSelection, BandSource, SelectedBand};
pub use crate::demodulation::EnvelopeKind;
pub use crate::discount::{DeterministicLine, DeterministicLines, Discount};

use crate::band::{select_band, BandChoice};
use crate::demodulation::Demodulated;
use crate::error::{check_signal, Result};
use crate::frequencies::{FaultFrequencies, FaultKind, Geometry};
use crate::indicators::Indicators;
use crate::kurtogram::Kurtogram;
use crate::mains::{detect_mains, MainsDetection, MainsRemover};
use crate::resample::decimate;
use crate::significance::{kurtosis_lags, KurtosisTest};
use crate::spectrum::{Spectrum, SpectrumPlanner, Window};
use crate::tonal::{expected_beats, harmonic_comb, BandTones, COMB_TOLERANCE_BINS};

/// Result of [`diagnose`].
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Diagnosis {
    /// Fault frequencies in Hz at the shaft speed used ([`Diagnosis::speed`]); in
    /// orders (cycles per shaft revolution, `shaft` = 1) in [`Domain::Orders`].
    pub fault_frequencies: FaultFrequencies,
    /// The shaft speed: given, estimated from the signal, and the one used
    /// ([`SpeedSource`]); over orders, the record's mean speed.
    pub speed: DiagnosisSpeed,
    /// Time ([`diagnose`]: the spectrum and every line in Hz) or shaft orders
    /// ([`diagnose_in_orders`]).
    #[cfg_attr(feature = "serde", serde(default))]
    pub domain: Domain,
    /// Demodulation band.
    pub band: SelectedBand,
    /// The working rate and the occupied bandwidth, when the record was not analysed
    /// as it is (decimated, or its band search limited to the occupied band;
    /// [`WorkingRate`]); `None` (and absent from the JSON) for a full-band record at
    /// its own rate.
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "Option::is_none")
    )]
    pub working_rate: Option<WorkingRate>,
    /// Indicators of the raw signal.
    pub indicators: Indicators,
    /// Non-excess kurtosis of the band-passed (pre-whitened, if asked) signal.
    pub filtered_kurtosis: f64,
    /// Evidence for outer, inner and ball faults, in this order.
    pub evidence: Vec<FaultEvidence>,
    /// Every family with its grade, best first (grade, then score).
    pub findings: Vec<Finding>,
    /// Race and ball evidence found together, and which one the verdict names.
    pub coexistence: Option<Coexistence>,
    /// The shaft harmonics and mains multiples found in the spectrum and discounted.
    pub deterministic_lines: DeterministicLines,
    /// The mains found (or stated) and what was discounted for interference.
    #[cfg_attr(feature = "serde", serde(default))]
    pub interference: Interference,
    /// The evidence that the band's envelope is not stationary Gaussian noise (the
    /// band kurtosis test, the best SES comb p-value).
    pub cyclostationarity: Cyclostationarity,
    /// The verdict.
    pub verdict: Verdict,
    /// Its grade.
    pub grade: Grade,
    /// One-line explanation ([`Diagnosis::explanation`] gives the full one).
    pub summary: String,
    /// The settings used.
    pub config: DiagnosisConfig,
    /// The (squared) envelope spectrum the evidence was read from (not serialised).
    #[cfg_attr(feature = "serde", serde(skip))]
    pub spectrum: Spectrum,
    /// The kurtogram, when one was computed (not serialised).
    #[cfg_attr(feature = "serde", serde(skip))]
    pub kurtogram: Option<Kurtogram>,
}

impl Diagnosis {
    /// Evidence for one family.
    pub fn evidence_for(&self, kind: FaultKind) -> Option<&FaultEvidence> {
        self.evidence.iter().find(|e| e.kind == kind)
    }
}

/// Diagnoses signal `x` (any acceleration unit) sampled at `fs` Hz, from a
/// bearing of `geometry` on a shaft turning at `shaft_hz`.
///
/// # Errors
/// [`crate::DiagnosticsError::EmptyInput`] / [`crate::DiagnosticsError::NonFinite`] for bad
/// samples, [`crate::DiagnosticsError::Parameter`] for `fs` or `shaft_hz`,
/// [`crate::DiagnosticsError::Degenerate`] for a constant signal,
/// [`crate::DiagnosticsError::InvalidFrequency`] for a fixed band outside `(0, fs/2)`, and
/// [`crate::DiagnosticsError::TooShort`] if the signal is shorter than the filter's padding (or,
/// with [`Prewhitening::Drs`], than one segment and its delay).
/// (The settings are valid by construction.)
pub fn diagnose(
    x: &[f64],
    fs: f64,
    shaft_hz: f64,
    geometry: &Geometry,
    config: &DiagnosisConfig,
) -> Result<Diagnosis> {
    check_signal("x", x)?;
    check::positive("fs", fs)?;
    let given = geometry.fault_frequencies_hz(shaft_hz)?;
    let rate = Front::working_rate(x, fs, &given, config, true)?;
    let decimated = match rate.decimation {
        1 => None,
        q => Some(decimate(x, q)?),
    };
    let (xw, fs) = (decimated.as_deref().unwrap_or(x), rate.working_hz);
    let mut front = Front::compute(x, xw, &rate, &given, config)?;
    let demodulation = config.demodulation();
    // Each planner is dropped before the next step makes its own, so that the later
    // ones reuse its plans (`crate::fft`: one spare set of plans per thread).
    let first = demodulation.apply(
        &mut SpectrumPlanner::new(),
        front.signal(xw),
        fs,
        &front.band,
    )?;
    let demodulated = if front.remove_band_tones(xw, &first.filtered, &given, config)? {
        demodulation.apply(
            &mut SpectrumPlanner::new(),
            front.signal(xw),
            fs,
            &front.band,
        )?
    } else {
        first
    };
    let inputs = speed::SpeedInputs {
        envelope: (&demodulated.spectrum, demodulation.window()),
        signal: (xw, fs),
        given_shaft_hz: shaft_hz,
        detection_db: config.detection_db(),
        tolerance: config.speed_tolerance(),
    };
    let speed = speed::shaft_speed(&inputs, config.speed())?;
    let freqs = geometry.fault_frequencies_hz(speed.shaft_hz)?;
    front.assess(demodulated, freqs, speed, Domain::Time, config)
}

/// The steps before the spectrum: the raw signal's indicators, the pre-whitening and
/// the band (steps 0 and 1 of the module docs).
struct Front {
    /// Sample rate of the analysis (the working rate), Hz.
    fs: f64,
    /// The working rate and the occupied band.
    rate: WorkingRate,
    indicators: Indicators,
    /// The mains series of the raw spectrum, if any.
    mains: Option<MainsDetection>,
    /// DFT bins of the mains' lines taken out of the record.
    removed_mains_bins: usize,
    whitened: Option<Vec<f64>>,
    band: SelectedBand,
    kurtogram: Option<Kurtogram>,
    /// The band's discrete lines and whether they were removed (step 2).
    tonal: TonalBand,
    /// The band-passed signal's kurtosis and its test, when the signal demodulated is
    /// the one they were computed from (no lines removed).
    first_kurtosis: Option<(f64, KurtosisTest)>,
}

impl Front {
    /// The working rate of `x` at `fs` Hz ([`WorkingRate`]), the kurtogram's width
    /// floor from `given`; `decimate: false` keeps the record's rate.
    fn working_rate(
        x: &[f64],
        fs: f64,
        given: &FaultFrequencies,
        config: &DiagnosisConfig,
        decimate: bool,
    ) -> Result<WorkingRate> {
        let rule = config.kurtogram_rule(given)?;
        let mut keep_hz = match config.band() {
            BandSelection::Fixed { high_hz, .. } => high_hz,
            BandSelection::Kurtogram => 0.0,
        };
        if let Some((_, high_hz)) = config.fallback_band() {
            keep_hz = keep_hz.max(high_hz);
        }
        WorkingRate::choose(
            x,
            fs,
            rule.min_bandwidth_hz().unwrap_or(0.0),
            keep_hz,
            rule.levels(),
            decimate,
        )
    }

    /// Steps 0 and 1 for the record `raw` (its indicators) analysed as `x` at the
    /// working rate of `rate`, the kurtogram's width floor from `given`.
    fn compute(
        raw: &[f64],
        x: &[f64],
        rate: &WorkingRate,
        given: &FaultFrequencies,
        config: &DiagnosisConfig,
    ) -> Result<Self> {
        let fs = rate.working_hz;
        let indicators = Indicators::compute(raw)?;
        let raw = SpectrumPlanner::new().amplitude_spectrum(x, fs, Window::Rectangular)?;
        let mains = detect_mains(&raw, given.shaft, config.speed_tolerance(), config.alpha())?;
        let mut whitened = config.prewhitening().apply(x, fs)?;
        // A mains series found or stated is taken out of the record before the band is
        // chosen (pre-whitening, when asked, flattens its lines already).
        let mut removed_mains_bins = 0;
        let found = mains.as_ref().map(|d| d.mains_hz);
        let mains_hz = config.mains_hz().or(found);
        // Only lines that are there: a stated mains the raw spectrum does not show is
        // left in the record (its bins there would be other lines).
        if let (Some(m), true, None) = (mains_hz, mains_hz == found, &whitened) {
            let mut cleaned = Vec::with_capacity(x.len());
            removed_mains_bins =
                MainsRemover::new().remove_into(x, fs, m, config.alpha(), &mut cleaned)?;
            if removed_mains_bins > 0 {
                whitened = Some(cleaned);
            }
        }
        let signal = whitened.as_deref().unwrap_or(x);
        let mut rule = config.kurtogram_rule(given)?;
        if !rate.is_native() {
            rule = rule
                .with_levels(rate.kurtogram_levels)?
                .with_occupied_hz(rate.occupied_limit())?;
        }
        let BandChoice { band, kurtogram } = select_band(signal, fs, &config.band(), &rule)?;
        Ok(Self {
            fs,
            rate: *rate,
            indicators,
            mains,
            removed_mains_bins,
            whitened,
            band,
            kurtogram,
            tonal: TonalBand::default(),
            first_kurtosis: None,
        })
    }

    /// The tonal-band decision of step 2, from `filtered`, the band-passed signal the
    /// band-pass takes (from the record `x` at the working rate), with the fault
    /// frequencies `given` in Hz: unless the band is impulsive, its discrete lines are
    /// sought ([`crate::tonal`]); if the band is tonal and its lines are not a fault
    /// frequency's harmonic comb, they are taken out of that signal. `true` if so (the
    /// caller then demodulates the same band again).
    fn remove_band_tones(
        &mut self,
        x: &[f64],
        filtered: &[f64],
        given: &FaultFrequencies,
        config: &DiagnosisConfig,
    ) -> Result<bool> {
        let kurtosis = Indicators::compute(filtered)
            .map(|i| i.kurtosis)
            .unwrap_or(0.0);
        let test = self.kurtosis_test(filtered, kurtosis);
        let impulsive = test.significant(config.alpha());
        self.first_kurtosis = Some((kurtosis, test));
        if impulsive {
            // An impulsive band is kept as it is: its lines are not sought.
            self.tonal = TonalBand {
                tones: None,
                impulsive,
                expected_beats: 0.0,
                comb_hz: None,
                removed: false,
            };
            return Ok(false);
        }
        let (mut cleaned, mut peaks) = (Vec::new(), Vec::new());
        let signal = self.signal(x);
        let df = self.fs / signal.len() as f64;
        let tones = BandTones::remove_with_peaks_into(
            signal,
            self.fs,
            self.band.low_hz,
            self.band.high_hz,
            config.alpha(),
            &mut cleaned,
            &mut peaks,
        )?;
        // A slip-free fault's own raw comb is a harmonic comb of its frequency: those
        // lines are kept.
        let fundamentals: Vec<(f64, f64)> = [given.bpfo, given.bpfi, given.bsf, given.two_bsf]
            .iter()
            .map(|&f| (f * (1.0 - config.slip()), f * (1.0 + config.slip())))
            .collect();
        // Tonal: enough lines that their differences are expected to fall in a
        // family's fundamental window, `2 L (L − 1) slip f₀ / B ≥ 1` (module docs of
        // `crate::tonal`).
        let expected_beats = expected_beats(
            tones.lines,
            self.band.high_hz - self.band.low_hz,
            config.slip(),
            &[given.bpfo, given.bpfi, given.bsf, given.two_bsf],
        );
        let tonal = tones.tonal() && expected_beats >= 1.0;
        let comb_hz = if tonal {
            harmonic_comb(
                &peaks,
                COMB_TOLERANCE_BINS * df,
                &fundamentals,
                config.alpha(),
            )
            .map(|(f, _)| f)
        } else {
            None
        };
        let removed = tonal && comb_hz.is_none();
        if removed {
            self.whitened = Some(cleaned);
            self.first_kurtosis = None;
        }
        self.tonal = TonalBand {
            tones: Some(tones),
            impulsive,
            expected_beats,
            comb_hz,
            removed,
        };
        Ok(removed)
    }

    /// The signal the band-pass takes: the pre-whitened one, or the record with the
    /// mains' lines removed, if any, else `x`.
    fn signal<'a>(&'a self, x: &'a [f64]) -> &'a [f64] {
        self.whitened.as_deref().unwrap_or(x)
    }

    /// The test of the band-passed signal's kurtosis (step 7 of the module docs):
    /// Bonferroni over the kurtogram's cells when the band is the kurtogram's choice.
    fn kurtosis_test(&self, filtered: &[f64], kurtosis: f64) -> KurtosisTest {
        let bands = match (
            &self.band.source,
            &self.kurtogram,
            self.rate.occupied_limit(),
        ) {
            (BandSource::Kurtogram { .. }, Some(k), None) => k.rows.iter().map(Vec::len).sum(),
            (BandSource::Kurtogram { .. }, Some(k), Some(top)) => k.cells_below(top),
            _ => 1,
        };
        let lags = kurtosis_lags(self.fs, self.band.high_hz - self.band.low_hz);
        KurtosisTest::of(filtered, kurtosis, lags, bands)
    }

    /// Steps 4 to 8 on the demodulated spectrum, with fault frequencies `freqs` in
    /// the spectrum's unit (Hz, or orders in [`Domain::Orders`]).
    fn assess(
        self,
        demodulated: Demodulated,
        freqs: FaultFrequencies,
        speed: DiagnosisSpeed,
        domain: Domain,
        config: &DiagnosisConfig,
    ) -> Result<Diagnosis> {
        let Demodulated { filtered, spectrum } = demodulated;
        let (filtered_kurtosis, kurtosis) = match self.first_kurtosis {
            Some(cached) => cached,
            None => {
                let k = Indicators::compute(&filtered)
                    .map(|i| i.kurtosis)
                    .unwrap_or(0.0);
                (k, self.kurtosis_test(&filtered, k))
            }
        };
        // Mains lines are fixed in Hz: over orders they are not lines.
        let (mains, source) = match (domain, config.mains_hz(), &self.mains) {
            (Domain::Orders { .. }, _, _) => (None, MainsSource::NotApplicable),
            (Domain::Time, Some(m), _) => (Some(m), MainsSource::Stated),
            (Domain::Time, None, Some(d)) => (Some(d.mains_hz), MainsSource::Detected),
            (Domain::Time, None, None) => (None, MainsSource::NotFound),
        };
        let deterministic_lines = DeterministicLines::find(
            &spectrum,
            freqs.shaft,
            mains,
            config.speed_tolerance(),
            config.detection_db(),
            config.search_top_hz(&freqs),
        )?;
        let mut evidence = FaultKind::ALL
            .iter()
            .map(|&k| evidence::family_evidence(&spectrum, k, &freqs, &deterministic_lines, config))
            .collect::<Result<Vec<FaultEvidence>>>()?;
        grading::attribute_shared_lines(&mut evidence, &freqs, spectrum.frequency_step_hz, config);
        let cyclostationarity = Cyclostationarity {
            kurtosis,
            ses_p_value: evidence.iter().map(|e| e.p_value).fold(1.0, f64::min),
            alpha: config.alpha(),
        };
        grading::require_cyclostationarity(&mut evidence, &cyclostationarity);
        let interference = Interference::new(
            mains,
            source,
            match domain {
                Domain::Time => self.mains.clone(),
                Domain::Orders { .. } => None,
            },
            &deterministic_lines,
            config.prewhitening(),
            self.removed_mains_bins,
            self.tonal,
        );
        let verdict::Decision {
            verdict,
            grade,
            findings,
            coexistence,
            summary,
        } = verdict::decide(&evidence, config, domain);
        Ok(Diagnosis {
            fault_frequencies: freqs,
            speed,
            domain,
            band: self.band,
            working_rate: (!self.rate.is_native()).then_some(self.rate),
            indicators: self.indicators,
            filtered_kurtosis,
            evidence,
            findings,
            coexistence,
            deterministic_lines,
            interference,
            cyclostationarity,
            verdict,
            grade,
            summary,
            config: *config,
            spectrum,
            kurtogram: self.kurtogram,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::DiagnosticsError;

    #[test]
    fn rejects_bad_settings() {
        let g = bearing_kinematics::catalogue::lookup("6205").unwrap();
        let x = vec![0.5; 10];
        assert!(diagnose(&x, 1000.0, 10.0, &g, &DiagnosisConfig::default()).is_err());
        let x: Vec<f64> = (0..5000).map(|i| (i as f64 * 0.1).sin()).collect();
        assert!(DiagnosisConfig::default().with_harmonics(0).is_err());
        let c = DiagnosisConfig::default()
            .with_band(BandSelection::Fixed {
                low_hz: 100.0,
                high_hz: 900.0,
            })
            .unwrap();
        assert!(matches!(
            diagnose(&x, 1000.0, 10.0, &g, &c),
            Err(DiagnosticsError::InvalidFrequency { .. })
        ));
        assert!(diagnose(&x, 1000.0, f64::NAN, &g, &DiagnosisConfig::default()).is_err());
    }
}
