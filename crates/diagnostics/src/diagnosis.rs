//! Graded bearing diagnosis from one vibration signal.
//!
//! The benchmark method of W. A. Smith and R. B. Randall, "Rolling element bearing
//! diagnostics using the Case Western Reserve University data: A benchmark study",
//! *MSSP* 64–65 (2015) 100–131 — band selection by the fast kurtogram, squared
//! envelope spectrum (SES), search for the fault families — with an explicit,
//! reproducible rule in place of visual inspection:
//!
//! 1. **Band.** [`BandSelection::Kurtogram`]: the fast kurtogram
//!    ([`crate::kurtogram`]) down to `kurtogram_levels`, restricted to bands at
//!    least `min_bandwidth_hz` wide (default `(harmonics + 1) × max(BPFO, BPFI,
//!    BSF)`, so that the demodulated band holds the harmonics searched). If the
//!    chosen band's kurtosis is not significant — not above `significance_z = 4`
//!    standard deviations `2/√L` of the estimate for a Gaussian signal of `L`
//!    samples — or the signal is too short for a kurtogram, the fixed
//!    `fallback_band` is used (default `[fs/8, 3fs/8]`). [`BandSelection::Fixed`]
//!    uses the given band. Edges are kept in `[0.01, 0.99] × fs/2`.
//! 2. **Spectrum.** Order-`filter_order` (default 4) Butterworth band-pass,
//!    zero-phase ([`crate::filter::sosfiltfilt`]), then the squared envelope spectrum
//!    (default; or the envelope spectrum), rectangular window, mean removed.
//! 3. **Evidence per family** (outer: BPFO; inner: BPFI with shaft sidebands;
//!    ball: BSF with FTF sidebands). The fundamental is estimated by a harmonic comb
//!    over `f0 (1 ± slip)` (default slip 2 %): for each candidate bin, the sum over
//!    harmonics `h = 1..=harmonics` (default 3) of the levels (dB, floored at 0) of
//!    the largest line within `±⌈h/2⌉` bins of `h f`; the best candidate is `f̂`.
//!    Each harmonic's **level** is `20 log10(A / B)`, `A` its peak amplitude and `B`
//!    the **median** of the spectrum over `h f0 ± max(f0/4, 10 bins)` (the local
//!    background; the median ignores the few lines in the window). Sidebands
//!    (`±1..=sidebands`, default 1) are measured likewise at `h f̂ ± s Δ (f̂/f0)`.
//!    A line is **detected** if its level is at least `detection_db` (default 10 dB).
//!    For noise the SES amplitude is Rayleigh distributed and a bin exceeds `r`
//!    times the median with probability `2^{−r²}`: 10 dB (`r² = 10`) is a false
//!    alarm rate of 0.1 % per bin.
//! 4. **Shared lines.** Some harmonics of different families nearly coincide
//!    (on a 6205: 2×BPFO = 7.17 f_r and 3×BSF = 7.07 f_r; 3×BPFO = 10.75 f_r and
//!    2×BPFI = 10.83 f_r). A harmonic whose search band overlaps that of a harmonic
//!    of another family whose fundamental is at a higher level is attributed to
//!    that family and not counted (it stays in the evidence, marked `shared_with`).
//! 5. **Grade of each family** (in the spirit of Smith & Randall's categories
//!    "clearly diagnosable", "probably/partially diagnosable", "not diagnosable"),
//!    counting detected, non-shared harmonics:
//!    * [`Grade::Clear`]: the fundamental is at least `clear_db` (default 16 dB,
//!      noise false-alarm rate `2^{−40}`) above the background **and** at least two
//!      harmonics are detected;
//!    * [`Grade::Probable`]: at least two harmonics detected, or the fundamental at
//!      least `clear_db`, or one harmonic with two sidebands detected;
//!    * [`Grade::NotDiagnosable`] otherwise.
//! 6. **Verdict.** The family with the best grade, ties broken by the score (sum of
//!    the levels in dB of its counted harmonics). A `Clear` winner is downgraded to
//!    `Probable` unless it **dominates**: its score is at least twice that of every
//!    other family at `Probable` or better. No family at `Probable` or better gives
//!    [`Verdict::None`] with [`Grade::NotDiagnosable`]: no bearing-fault signature
//!    was found — which cannot, from an envelope spectrum alone, tell a healthy
//!    bearing from an undetectable fault.
//!
//! The rule is deliberately simple: every threshold is a named setting, the
//! detection threshold is set by the noise statistics (not tuned on data), and the
//! evidence behind the verdict is returned in full for a human to check.
//!
//! ```
//! use diagnostics::diagnosis::{diagnose, DiagnosisConfig, Verdict};
//! use diagnostics::frequencies::BearingGeometry;
//! # fn main() -> Result<(), diagnostics::DiagnosticsError> {
//! let (fs, shaft) = (12_000.0, 30.0);
//! let geometry = BearingGeometry::cwru_6205();
//! let bpfo = geometry.fault_frequencies(shaft)?.bpfo;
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
//! # Ok(())
//! # }
//! ```

use crate::error::{check_positive, check_signal, DiagnosticsError, Result};
use crate::filter::{butter, sosfiltfilt, BandType};
use crate::frequencies::{check_harmonics_slip, BearingGeometry, FaultFrequencies, FaultKind};
use crate::indicators::Indicators;
use crate::kurtogram::{fast_kurtogram, max_level, Kurtogram};
use crate::spectrum::{Spectrum, SpectrumPlanner, Window};

/// How the demodulation band is chosen.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum BandSelection {
    /// Fast kurtogram with the significance test and fallback of the module docs.
    Kurtogram,
    /// A fixed band in Hz.
    Fixed {
        /// Lower edge in Hz.
        low_hz: f64,
        /// Upper edge in Hz.
        high_hz: f64,
    },
}

/// Which envelope is transformed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum EnvelopeKind {
    /// Spectrum of `|a|` (the paper's envelope spectrum).
    Envelope,
    /// Spectrum of `|a|²` (Smith & Randall's squared envelope spectrum).
    Squared,
}

/// Settings of [`diagnose`]; `Default` gives the values in the module docs.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct DiagnosisConfig {
    /// Band selection (default kurtogram).
    pub band: BandSelection,
    /// Deepest kurtogram level (default 6, reduced to what the signal allows).
    pub kurtogram_levels: usize,
    /// Narrowest band the kurtogram may choose, Hz (`None`: automatic).
    pub min_bandwidth_hz: Option<f64>,
    /// Significance of the kurtogram maximum in standard deviations (default 4).
    pub significance_z: f64,
    /// Band used when the kurtogram is not significant (`None`: `[fs/8, 3fs/8]`).
    pub fallback_band: Option<(f64, f64)>,
    /// Butterworth prototype order of the band-pass (default 4).
    pub filter_order: usize,
    /// Envelope spectrum flavour (default squared).
    pub envelope: EnvelopeKind,
    /// Number of harmonics searched (default 3).
    pub harmonics: usize,
    /// Number of sidebands on each side (default 1).
    pub sidebands: usize,
    /// Speed/slip tolerance as a fraction (default 0.02).
    pub slip: f64,
    /// Detection threshold in dB over the local median (default 10).
    pub detection_db: f64,
    /// Level of the fundamental for a clear diagnosis, dB (default 16).
    pub clear_db: f64,
}

impl Default for DiagnosisConfig {
    fn default() -> Self {
        Self {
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
        }
    }
}

macro_rules! with {
    ($(#[$m:meta])* $name:ident, $field:ident: $t:ty) => {
        $(#[$m])*
        pub fn $name(mut self, value: $t) -> Self {
            self.$field = value;
            self
        }
    };
}

impl DiagnosisConfig {
    with!(/// Sets the band selection.
        with_band, band: BandSelection);
    with!(/// Sets the deepest kurtogram level.
        with_kurtogram_levels, kurtogram_levels: usize);
    with!(/// Sets the narrowest band the kurtogram may choose (Hz).
        with_min_bandwidth_hz, min_bandwidth_hz: Option<f64>);
    with!(/// Sets the significance (standard deviations) of the kurtogram maximum.
        with_significance_z, significance_z: f64);
    with!(/// Sets the fallback band (Hz).
        with_fallback_band, fallback_band: Option<(f64, f64)>);
    with!(/// Sets the band-pass prototype order.
        with_filter_order, filter_order: usize);
    with!(/// Sets the envelope flavour.
        with_envelope, envelope: EnvelopeKind);
    with!(/// Sets the number of harmonics.
        with_harmonics, harmonics: usize);
    with!(/// Sets the number of sidebands per side.
        with_sidebands, sidebands: usize);
    with!(/// Sets the slip tolerance (fraction).
        with_slip, slip: f64);
    with!(/// Sets the detection threshold (dB).
        with_detection_db, detection_db: f64);
    with!(/// Sets the clear-diagnosis level of the fundamental (dB).
        with_clear_db, clear_db: f64);

    fn validate(&self) -> Result<()> {
        check_harmonics_slip(self.harmonics, self.slip)?;
        for (name, v) in [
            ("significance_z", self.significance_z),
            ("detection_db", self.detection_db),
            ("clear_db", self.clear_db),
        ] {
            if !v.is_finite() {
                return Err(DiagnosticsError::OutOfRange {
                    name,
                    value: v,
                    expected: "finite",
                });
            }
        }
        if let Some(b) = self.min_bandwidth_hz {
            check_positive("min_bandwidth_hz", b)?;
        }
        Ok(())
    }
}

/// Where the demodulation band came from.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum BandSource {
    /// The kurtogram's maximum.
    Kurtogram {
        /// Level of the chosen band.
        level: f64,
        /// Its spectral kurtosis.
        kurtosis: f64,
    },
    /// Given by the caller.
    Fixed,
    /// The fallback band, with the reason.
    Fallback {
        /// Why the kurtogram's choice was not used.
        reason: String,
    },
}

/// The band actually used for demodulation.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SelectedBand {
    /// Lower edge in Hz.
    pub low_hz: f64,
    /// Upper edge in Hz.
    pub high_hz: f64,
    /// Origin of the band.
    pub source: BandSource,
}

/// One harmonic of a fault family in the envelope spectrum.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct HarmonicEvidence {
    /// Harmonic number (1 = fundamental).
    pub order: usize,
    /// Frequency of the peak found, Hz.
    pub frequency_hz: f64,
    /// Peak amplitude (units of the envelope spectrum).
    pub amplitude: f64,
    /// Local median background.
    pub background: f64,
    /// `20 log10(amplitude / background)`.
    pub level_db: f64,
    /// `level_db >= detection_db`.
    pub detected: bool,
    /// Another family with a harmonic in an overlapping search band and a stronger
    /// fundamental: the line is attributed to it and not counted here.
    pub shared_with: Option<FaultKind>,
}

/// One sideband around a harmonic.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SidebandEvidence {
    /// Harmonic it surrounds.
    pub harmonic: usize,
    /// Offset in spacings (−1 = one spacing below).
    pub offset: i32,
    /// Frequency of the peak found, Hz.
    pub frequency_hz: f64,
    /// Peak amplitude.
    pub amplitude: f64,
    /// `20 log10(amplitude / background of the harmonic)`.
    pub level_db: f64,
    /// `level_db >= detection_db`.
    pub detected: bool,
}

/// Evidence for one fault family.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct FaultEvidence {
    /// Fault family.
    pub kind: FaultKind,
    /// Nominal fundamental in Hz (from geometry and shaft speed).
    pub nominal_hz: f64,
    /// Fundamental estimated by the harmonic comb, Hz.
    pub estimated_hz: f64,
    /// Harmonics (those below the top of the spectrum).
    pub harmonics: Vec<HarmonicEvidence>,
    /// Sidebands (inner: shaft; ball: FTF; none for outer).
    pub sidebands: Vec<SidebandEvidence>,
    /// Number of detected harmonics not attributed to another family.
    pub detected_harmonics: usize,
    /// Number of detected sidebands.
    pub detected_sidebands: usize,
    /// Sum of the levels (dB) of the counted detected harmonics.
    pub score_db: f64,
    /// Grade of this family alone.
    pub grade: Grade,
}

/// The fault the spectrum points to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum Verdict {
    /// Outer-race fault.
    Outer,
    /// Inner-race fault.
    Inner,
    /// Rolling-element fault.
    Ball,
    /// No fault signature found.
    None,
}

/// Confidence of a verdict (Smith & Randall's categories).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Grade {
    /// No family reaches the probable level.
    NotDiagnosable,
    /// Indications of the family, but not all the criteria of a clear diagnosis.
    Probable,
    /// The family's fundamental and harmonics stand clearly above the background.
    Clear,
}

/// Result of [`diagnose`].
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Diagnosis {
    /// Fault frequencies in Hz at the given shaft speed.
    pub fault_frequencies: FaultFrequencies,
    /// Demodulation band.
    pub band: SelectedBand,
    /// Indicators of the raw signal.
    pub indicators: Indicators,
    /// Non-excess kurtosis of the band-passed signal.
    pub filtered_kurtosis: f64,
    /// Evidence for outer, inner and ball faults, in this order.
    pub evidence: Vec<FaultEvidence>,
    /// The verdict.
    pub verdict: Verdict,
    /// Its grade.
    pub grade: Grade,
    /// One-line explanation.
    pub summary: String,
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
/// [`DiagnosticsError::EmptyInput`] / [`DiagnosticsError::NonFinite`] for bad
/// samples, [`DiagnosticsError::NotPositive`] for `fs` or `shaft_hz`,
/// [`DiagnosticsError::Degenerate`] for a constant signal,
/// [`DiagnosticsError::InvalidFrequency`] for a fixed band outside `(0, fs/2)`,
/// [`DiagnosticsError::OutOfRange`] / [`DiagnosticsError::InvalidOrder`] for bad
/// settings, and [`DiagnosticsError::TooShort`] if the signal is shorter than the
/// filter's padding.
pub fn diagnose(
    x: &[f64],
    fs: f64,
    shaft_hz: f64,
    geometry: &BearingGeometry,
    config: &DiagnosisConfig,
) -> Result<Diagnosis> {
    check_signal("x", x)?;
    check_positive("fs", fs)?;
    config.validate()?;
    let freqs = geometry.fault_frequencies(shaft_hz)?;
    let indicators = Indicators::compute(x)?;
    let nyq = fs / 2.0;

    let (band, kurtogram) = select_band(x, fs, &freqs, config)?;
    let (lo, hi) = match band.source {
        BandSource::Fixed => (band.low_hz, band.high_hz),
        _ => (band.low_hz.max(0.01 * nyq), band.high_hz.min(0.99 * nyq)),
    };
    let band = SelectedBand {
        low_hz: lo,
        high_hz: hi,
        source: band.source,
    };
    let sos = butter(config.filter_order, BandType::Bandpass(lo, hi), fs)?;
    let y = sosfiltfilt(&sos, x)?;
    let filtered_kurtosis = Indicators::compute(&y).map(|i| i.kurtosis).unwrap_or(0.0);
    let mut planner = SpectrumPlanner::new();
    let spectrum = match config.envelope {
        EnvelopeKind::Envelope => planner.envelope_spectrum(&y, fs, Window::Rectangular)?,
        EnvelopeKind::Squared => planner.squared_envelope_spectrum(&y, fs, Window::Rectangular)?,
    };

    let mut evidence: Vec<FaultEvidence> = FaultKind::ALL
        .iter()
        .map(|&k| family_evidence(&spectrum, k, &freqs, config))
        .collect();
    attribute_shared_lines(&mut evidence, config);
    let (verdict, grade, summary) = decide(&evidence);
    Ok(Diagnosis {
        fault_frequencies: freqs,
        band,
        indicators,
        filtered_kurtosis,
        evidence,
        verdict,
        grade,
        summary,
        spectrum,
        kurtogram,
    })
}

fn select_band(
    x: &[f64],
    fs: f64,
    freqs: &FaultFrequencies,
    config: &DiagnosisConfig,
) -> Result<(SelectedBand, Option<Kurtogram>)> {
    let fallback = |reason: String| -> SelectedBand {
        let (low_hz, high_hz) = config.fallback_band.unwrap_or((fs / 8.0, 3.0 * fs / 8.0));
        SelectedBand {
            low_hz,
            high_hz,
            source: BandSource::Fallback { reason },
        }
    };
    match config.band {
        BandSelection::Fixed { low_hz, high_hz } => Ok((
            SelectedBand {
                low_hz,
                high_hz,
                source: BandSource::Fixed,
            },
            None,
        )),
        BandSelection::Kurtogram => {
            let levels = config.kurtogram_levels.min(max_level(x.len()));
            if levels == 0 {
                return Ok((fallback("signal too short for a kurtogram".into()), None));
            }
            let k = fast_kurtogram(x, fs, levels)?;
            let f_max = freqs.bpfo.max(freqs.bpfi).max(freqs.bsf);
            let min_bw = config
                .min_bandwidth_hz
                .unwrap_or((config.harmonics + 1) as f64 * f_max);
            let band = match k.best_with_min_bandwidth(min_bw) {
                None => fallback(format!("no kurtogram band is {min_bw:.1} Hz wide")),
                Some(b) if !Kurtogram::is_significant(&b, config.significance_z) => {
                    fallback(format!(
                        "kurtogram maximum {:.3} is not significant (threshold {:.3})",
                        b.kurtosis,
                        config.significance_z * 2.0 / (b.samples as f64).sqrt()
                    ))
                }
                Some(b) => SelectedBand {
                    low_hz: b.low_hz,
                    high_hz: b.high_hz,
                    source: BandSource::Kurtogram {
                        level: b.level,
                        kurtosis: b.kurtosis,
                    },
                },
            };
            Ok((band, Some(k)))
        }
    }
}

/// Median of a non-empty slice (copies it).
fn median(v: &[f64]) -> f64 {
    let mut w = v.to_vec();
    let m = w.len() / 2;
    let (_, mid, _) = w.select_nth_unstable_by(m, |a, b| a.total_cmp(b));
    let mid = *mid;
    if w.len() % 2 == 1 {
        mid
    } else {
        let below = w[..m].iter().fold(f64::NEG_INFINITY, |a, &b| a.max(b));
        0.5 * (mid + below)
    }
}

/// Largest value of `s` within `±tol` bins of frequency `f`: (bin, value).
fn peak_near(s: &Spectrum, f: f64, tol: usize) -> (usize, f64) {
    let c = s.nearest_bin(f);
    let lo = c.saturating_sub(tol);
    let hi = (c + tol).min(s.len() - 1);
    let mut best = (c, s.values[c]);
    for k in lo..=hi {
        if s.values[k] > best.1 {
            best = (k, s.values[k]);
        }
    }
    best
}

fn level_db(a: f64, b: f64) -> f64 {
    if b > 0.0 && a > 0.0 {
        20.0 * (a / b).log10()
    } else if a > 0.0 {
        f64::INFINITY.min(300.0)
    } else {
        0.0
    }
}

fn family_evidence(
    s: &Spectrum,
    kind: FaultKind,
    freqs: &FaultFrequencies,
    cfg: &DiagnosisConfig,
) -> FaultEvidence {
    let f0 = kind.fundamental(freqs);
    let df = s.frequency_step_hz;
    let top = s.frequency(s.len() - 1);
    let half = (0.25 * f0).max(10.0 * df);
    // Harmonics whose background window fits in the spectrum.
    let orders: Vec<usize> = (1..=cfg.harmonics)
        .filter(|&h| h as f64 * f0 * (1.0 + cfg.slip) + half <= top)
        .collect();
    let backgrounds: Vec<f64> = orders
        .iter()
        .map(|&h| {
            let r = s.bin_range(h as f64 * f0 - half, h as f64 * f0 + half);
            if r.is_empty() {
                0.0
            } else {
                median(&s.values[r])
            }
        })
        .collect();
    let tol = |h: usize| h.div_ceil(2);
    // Harmonic comb over the slip range.
    let k_lo = (f0 * (1.0 - cfg.slip) / df).ceil() as usize;
    let k_hi = ((f0 * (1.0 + cfg.slip) / df).floor() as usize).max(k_lo);
    let mut estimated_hz = f0;
    let mut best_score = f64::NEG_INFINITY;
    // The range is bounded: a searched harmonic lies below the top of the spectrum.
    let candidates = if orders.is_empty() {
        0
    } else {
        k_hi - k_lo + 1
    };
    for k in (k_lo..).take(candidates) {
        let f = k as f64 * df;
        let score: f64 = orders
            .iter()
            .zip(&backgrounds)
            .map(|(&h, &b)| level_db(peak_near(s, h as f64 * f, tol(h)).1, b).max(0.0))
            .sum();
        if score > best_score {
            best_score = score;
            estimated_hz = f;
        }
    }
    let mut harmonics = Vec::new();
    let mut sidebands = Vec::new();
    let spacing = kind
        .sideband_spacing(freqs)
        .map(|sb| sb * estimated_hz / f0);
    for (&h, &b) in orders.iter().zip(&backgrounds) {
        let (k, a) = peak_near(s, h as f64 * estimated_hz, tol(h));
        let l = level_db(a, b);
        harmonics.push(HarmonicEvidence {
            order: h,
            frequency_hz: s.frequency(k),
            amplitude: a,
            background: b,
            level_db: l,
            detected: l >= cfg.detection_db,
            shared_with: None,
        });
        if let Some(sb) = spacing {
            for o in 1..=cfg.sidebands as i32 {
                for sign in [-1, 1] {
                    let f = h as f64 * estimated_hz + (sign * o) as f64 * sb;
                    if f <= 0.0 || f > top {
                        continue;
                    }
                    let (k, a) = peak_near(s, f, tol(h));
                    let l = level_db(a, b);
                    sidebands.push(SidebandEvidence {
                        harmonic: h,
                        offset: sign * o,
                        frequency_hz: s.frequency(k),
                        amplitude: a,
                        level_db: l,
                        detected: l >= cfg.detection_db,
                    });
                }
            }
        }
    }
    let mut e = FaultEvidence {
        kind,
        nominal_hz: f0,
        estimated_hz,
        harmonics,
        sidebands,
        detected_harmonics: 0,
        detected_sidebands: 0,
        score_db: 0.0,
        grade: Grade::NotDiagnosable,
    };
    grade_family(&mut e, cfg);
    e
}

/// Marks harmonics whose search band overlaps that of a harmonic of another family
/// with a stronger fundamental (e.g. 2×BPFO ≈ 3×BSF and 3×BPFO ≈ 2×BPFI on a 6205),
/// then grades every family.
fn attribute_shared_lines(evidence: &mut [FaultEvidence], cfg: &DiagnosisConfig) {
    let fundamental = |e: &FaultEvidence| {
        e.harmonics
            .first()
            .filter(|h| h.order == 1)
            .map_or(f64::NEG_INFINITY, |h| h.level_db)
    };
    let others: Vec<(FaultKind, f64, f64)> = evidence
        .iter()
        .map(|e| (e.kind, e.nominal_hz, fundamental(e)))
        .collect();
    for e in evidence.iter_mut() {
        let own = fundamental(e);
        for h in &mut e.harmonics {
            let f = h.order as f64 * e.nominal_hz;
            h.shared_with = others
                .iter()
                .filter(|(k, _, level)| *k != e.kind && *level > own)
                .find(|(_, g, _)| {
                    (1..=cfg.harmonics).any(|m| {
                        let fg = m as f64 * g;
                        (f - fg).abs() <= cfg.slip * (f + fg)
                    })
                })
                .map(|(k, _, _)| *k);
        }
        grade_family(e, cfg);
    }
}

/// Counts, scores and grades one family (rule 4 of the module docs).
fn grade_family(e: &mut FaultEvidence, cfg: &DiagnosisConfig) {
    let counted = |h: &&HarmonicEvidence| h.detected && h.shared_with.is_none();
    e.detected_harmonics = e.harmonics.iter().filter(counted).count();
    e.detected_sidebands = e.sidebands.iter().filter(|s| s.detected).count();
    e.score_db = e.harmonics.iter().filter(counted).map(|h| h.level_db).sum();
    let fundamental_db = e
        .harmonics
        .first()
        .filter(|h| h.order == 1)
        .map_or(f64::NEG_INFINITY, |h| h.level_db);
    let n = e.detected_harmonics;
    e.grade = if fundamental_db >= cfg.clear_db && n >= 2 {
        Grade::Clear
    } else if n >= 2 || fundamental_db >= cfg.clear_db || (n >= 1 && e.detected_sidebands >= 2) {
        Grade::Probable
    } else {
        Grade::NotDiagnosable
    };
}

fn decide(evidence: &[FaultEvidence]) -> (Verdict, Grade, String) {
    let mut ranked: Vec<&FaultEvidence> = evidence
        .iter()
        .filter(|e| e.grade > Grade::NotDiagnosable)
        .collect();
    ranked.sort_by(|a, b| {
        b.grade
            .cmp(&a.grade)
            .then(b.score_db.total_cmp(&a.score_db))
    });
    let Some(best) = ranked.first() else {
        return (
            Verdict::None,
            Grade::NotDiagnosable,
            "no fault family reaches the probable level".into(),
        );
    };
    let verdict = match best.kind {
        FaultKind::Outer => Verdict::Outer,
        FaultKind::Inner => Verdict::Inner,
        FaultKind::Ball => Verdict::Ball,
    };
    // Dominance: a clear verdict needs at least twice the score of every rival.
    let rival = evidence
        .iter()
        .filter(|e| e.kind != best.kind && e.grade > Grade::NotDiagnosable)
        .max_by(|a, b| a.score_db.total_cmp(&b.score_db))
        .filter(|r| best.score_db < 2.0 * r.score_db);
    let grade = match rival {
        Some(_) if best.grade == Grade::Clear => Grade::Probable,
        _ => best.grade,
    };
    let mut summary = format!(
        "{:?} fault: {} of {} harmonics detected at {:.2} Hz (nominal {:.2} Hz), score {:.1} dB",
        best.kind,
        best.detected_harmonics,
        best.harmonics.len(),
        best.estimated_hz,
        best.nominal_hz,
        best.score_db
    );
    if let Some(r) = rival {
        summary.push_str(&format!(
            "; {:?} family not dominated (score {:.1} dB)",
            r.kind, r.score_db
        ));
    }
    (verdict, grade, summary)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn median_odd_even() {
        assert_eq!(median(&[3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&[4.0, 1.0, 3.0, 2.0]), 2.5);
    }

    #[test]
    fn rejects_bad_settings() {
        let g = BearingGeometry::cwru_6205();
        let x = vec![0.5; 10];
        assert!(diagnose(&x, 1000.0, 10.0, &g, &DiagnosisConfig::default()).is_err());
        let x: Vec<f64> = (0..5000).map(|i| (i as f64 * 0.1).sin()).collect();
        let c = DiagnosisConfig::default().with_harmonics(0);
        assert!(diagnose(&x, 1000.0, 10.0, &g, &c).is_err());
        let c = DiagnosisConfig::default().with_band(BandSelection::Fixed {
            low_hz: 100.0,
            high_hz: 900.0,
        });
        assert!(matches!(
            diagnose(&x, 1000.0, 10.0, &g, &c),
            Err(DiagnosticsError::InvalidFrequency { .. })
        ));
        assert!(diagnose(&x, 1000.0, f64::NAN, &g, &DiagnosisConfig::default()).is_err());
    }
}
