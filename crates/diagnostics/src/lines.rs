//! Evidence of one line in an (envelope) spectrum: its peak, its local background
//! and its level.
//!
//! For a line expected at `f` (Hz) of a family with fundamental `f₀` (Hz), in an
//! amplitude spectrum `S` with bin spacing `Δf`:
//!
//! * **peak** `A` at `f̂`: the largest bin in the search window ([`PeakSearch`]):
//!   either `f (1 ± slip)` ([`PeakSearch::Slip`]; the bin nearest `f` if none falls
//!   inside) or `±n` bins around the bin nearest `f` ([`PeakSearch::Bins`]);
//! * **background** `B`: the median of `S` over `f ± max(f₀/4, 10 Δf)`
//!   ([`crate::background`]);
//! * **level** `L = 20 log10(A / B)` dB ([`level_db`]), and `snr = A / B`;
//! * **line frequency** between the bins ([`LineEvidence::with_window`],
//!   [`sub_bin_hz`]): at a peak bin `k` that is a local maximum, the interpolated peak
//!   of [`crate::peak`] for the spectrum's window, `(k ± δ) Δf` (Rife–Vincent for the
//!   rectangular window, Grandke for Hann); on a 1 s record a line 30 dB over the
//!   noise is placed within 0.1 % where the bin alone is off by up to `Δf/2`.
//!
//! [`line_evidence`] measures a typed line ([`LineKey`]: `BPFO`, `2×BPFO`, `FTF`,
//! `f_r`, ...) of a [`FaultFrequencies`]; [`line_evidence_at`] any frequency.
//! [`comb_fundamental`] estimates a family's actual fundamental from the comb of its
//! harmonics, as [`crate::diagnosis`] does.
//!
//! ```
//! use diagnostics::background::BackgroundWindow;
//! use diagnostics::frequencies::{FaultFrequencies, Line, LineKey};
//! use diagnostics::lines::{line_evidence, PeakSearch};
//! use diagnostics::spectrum::Spectrum;
//! # fn main() -> Result<(), diagnostics::DiagnosticsError> {
//! // A flat floor of 1 with a line of 10 at 100 Hz (1 Hz bins).
//! let mut values = vec![1.0; 1000];
//! values[100] = 10.0;
//! let s = Spectrum { frequency_step_hz: 1.0, values, noise_bandwidth_bins: 1.0 };
//! let f = FaultFrequencies { shaft: 30.0, ftf: 12.0, bpfo: 100.5, bpfi: 170.0, bsf: 70.0, two_bsf: 140.0 };
//! let e = line_evidence(&s, &f, LineKey::from(Line::Bpfo), PeakSearch::Slip(0.02), &BackgroundWindow::default())?;
//! assert_eq!((e.detected_hz, e.amplitude, e.background), (100.0, 10.0, 1.0));
//! assert!((e.level_db - 20.0).abs() < 1e-12);
//! # Ok(())
//! # }
//! ```

use bearing_kinematics::{check, ParameterError};

use crate::background::{local_median, BackgroundWindow};
use crate::discount::DeterministicLines;
use crate::error::{DiagnosticsError, Result};
use crate::frequencies::{check_slip, BandMetrics, FaultFrequencies, LineKey};
use crate::peak::LineEstimator;
use crate::spectrum::{Spectrum, Window};

/// Where the peak of a line is searched around its expected frequency `f`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum PeakSearch {
    /// The bins within `f (1 ± slip)`, `slip` in `[0, 0.2]`; the bin nearest `f` if
    /// none falls inside (first maximum on ties).
    Slip(f64),
    /// The bins within `±n` of the bin nearest `f` (on ties the nearest bin, then
    /// the lower one).
    Bins(usize),
}

impl PeakSearch {
    /// `±⌈h/2⌉` bins for harmonic `h`: the tolerance of [`crate::diagnosis`], which
    /// grows with the harmonic as a speed error does.
    pub fn for_harmonic(h: usize) -> Self {
        PeakSearch::Bins(harmonic_tolerance_bins(h))
    }
}

/// `⌈h/2⌉`: the search half-width in bins of harmonic `h` ([`PeakSearch::for_harmonic`]).
pub fn harmonic_tolerance_bins(h: usize) -> usize {
    h.div_ceil(2)
}

/// The largest bin of a search window.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Peak {
    /// Its bin index.
    pub bin: usize,
    /// Its frequency, Hz.
    pub frequency_hz: f64,
    /// Its value (spectrum units).
    pub amplitude: f64,
}

/// Peak, background and level of one line (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct LineEvidence {
    /// Frequency where the line was looked for, Hz.
    pub expected_hz: f64,
    /// Frequency of the peak found, Hz.
    pub detected_hz: f64,
    /// Peak amplitude (spectrum units).
    pub amplitude: f64,
    /// Local median background (spectrum units).
    pub background: f64,
    /// `20 log10(amplitude / background)` ([`level_db`]).
    pub level_db: f64,
    /// The line's frequency between bins, Hz: the interpolated peak of
    /// [`crate::peak::LineEstimator`] at the peak's bin for the spectrum's window
    /// ([`LineEvidence::with_window`]); `detected_hz` until a window is stated, or if
    /// the peak is not a local maximum.
    #[cfg_attr(feature = "serde", serde(default))]
    pub line_hz: f64,
}

impl LineEvidence {
    /// The evidence of a peak found near `expected_hz` against `background`.
    pub fn new(expected_hz: f64, peak: Peak, background: f64) -> Self {
        Self {
            expected_hz,
            detected_hz: peak.frequency_hz,
            amplitude: peak.amplitude,
            background,
            level_db: level_db(peak.amplitude, background),
            line_hz: peak.frequency_hz,
        }
    }

    /// The same evidence with [`LineEvidence::line_hz`] estimated between the bins of
    /// `spectrum` (the one it was read from), computed with `window`.
    pub fn with_window(mut self, spectrum: &Spectrum, window: Window) -> Self {
        let bin = spectrum.nearest_bin(self.detected_hz);
        self.line_hz = sub_bin_hz(&LineEstimator::new(window), spectrum, bin);
        self
    }

    /// `amplitude / background` (infinite for a zero background).
    pub fn snr(&self) -> f64 {
        if self.background > 0.0 {
            self.amplitude / self.background
        } else {
            f64::INFINITY
        }
    }
}

/// Level of `amplitude` over `background` in dB, `20 log10(A/B)`; 300 dB stands for
/// a positive amplitude on a zero background (so that sums of levels stay finite),
/// 0 dB for a zero amplitude.
pub fn level_db(amplitude: f64, background: f64) -> f64 {
    if background > 0.0 && amplitude > 0.0 {
        20.0 * (amplitude / background).log10()
    } else if amplitude > 0.0 {
        300.0
    } else {
        0.0
    }
}

/// The largest bin of `spectrum` in the window `search` around `centre_hz`.
///
/// # Errors
/// [`DiagnosticsError::EmptyInput`] for an empty spectrum;
/// [`DiagnosticsError::Parameter`] for a `slip` outside `[0, 0.2]`, or a `centre_hz`
/// that is not finite and non-negative or whose window lies above the last bin.
pub fn find_peak(spectrum: &Spectrum, centre_hz: f64, search: PeakSearch) -> Result<Peak> {
    if spectrum.is_empty() {
        return Err(DiagnosticsError::EmptyInput { name: "spectrum" });
    }
    check::non_negative("centre_hz", centre_hz)?;
    match search {
        PeakSearch::Slip(slip) => {
            check_slip(slip)?;
            let m =
                BandMetrics::in_band(spectrum, centre_hz * (1.0 - slip), centre_hz * (1.0 + slip))?;
            Ok(Peak {
                bin: spectrum.nearest_bin(m.peak_frequency_hz),
                frequency_hz: m.peak_frequency_hz,
                amplitude: m.peak_amplitude,
            })
        }
        PeakSearch::Bins(n) => {
            let top = spectrum.frequency(spectrum.len() - 1);
            if centre_hz > top + n as f64 * spectrum.frequency_step_hz {
                return Err(ParameterError::new(
                    "centre_hz",
                    centre_hz,
                    "must lie below the spectrum's highest frequency",
                )
                .into());
            }
            Ok(peak_near(spectrum, centre_hz, n))
        }
    }
}

/// The frequency of the line at `bin` of `spectrum`, Hz: the interpolated peak of
/// `estimator` ([`LineEstimator::line_at`]) if `bin` is a local maximum with two
/// neighbours, else the bin's frequency.
pub fn sub_bin_hz(estimator: &LineEstimator, spectrum: &Spectrum, bin: usize) -> f64 {
    estimator
        .line_at(spectrum, bin)
        .map_or(spectrum.frequency(bin), |l| l.frequency_hz)
}

/// Largest value within `±tol` bins of the bin nearest `f` (ties: the nearest bin,
/// then the lower); `spectrum` must not be empty.
pub(crate) fn peak_near(s: &Spectrum, f: f64, tol: usize) -> Peak {
    let c = s.nearest_bin(f);
    peak_near_where(s, f, tol, |_| true).unwrap_or(Peak {
        bin: c,
        frequency_hz: s.frequency(c),
        amplitude: s.values[c],
    })
}

/// As [`peak_near`] among the bins that `keep` accepts (`None` if it accepts none of
/// them); `spectrum` must not be empty.
pub(crate) fn peak_near_where(
    s: &Spectrum,
    f: f64,
    tol: usize,
    keep: impl Fn(usize) -> bool,
) -> Option<Peak> {
    let c = s.nearest_bin(f);
    let lo = c.saturating_sub(tol);
    let hi = (c + tol).min(s.len() - 1);
    let mut best = keep(c).then(|| (c, s.values[c]));
    for k in (lo..=hi).filter(|&k| keep(k)) {
        if best.is_none_or(|(_, v)| s.values[k] > v) {
            best = Some((k, s.values[k]));
        }
    }
    best.map(|(bin, amplitude)| Peak {
        bin,
        frequency_hz: s.frequency(bin),
        amplitude,
    })
}

/// Evidence of the line `key` of `freqs` (Hz): the peak found by `search` around
/// `key.frequency(freqs)`, against the median over the `window` of the line's own
/// fundamental (`2×BPFO`: `max(BPFO/4, 10 bins)`).
///
/// # Errors
/// As [`line_evidence_at`].
pub fn line_evidence(
    spectrum: &Spectrum,
    freqs: &FaultFrequencies,
    key: LineKey,
    search: PeakSearch,
    window: &BackgroundWindow,
) -> Result<LineEvidence> {
    line_evidence_at(
        spectrum,
        key.frequency(freqs),
        key.line().frequency(freqs),
        search,
        window,
    )
}

/// Evidence of a line at `expected_hz` of a family with fundamental `fundamental_hz`
/// (module docs).
///
/// # Errors
/// As [`find_peak`], and [`DiagnosticsError::Parameter`] for a non-positive
/// `fundamental_hz`.
pub fn line_evidence_at(
    spectrum: &Spectrum,
    expected_hz: f64,
    fundamental_hz: f64,
    search: PeakSearch,
    window: &BackgroundWindow,
) -> Result<LineEvidence> {
    check::positive("fundamental_hz", fundamental_hz)?;
    let peak = find_peak(spectrum, expected_hz, search)?;
    let half = window.half_width_hz(fundamental_hz, spectrum.frequency_step_hz);
    let background = local_median(spectrum, expected_hz, half);
    Ok(LineEvidence::new(expected_hz, peak, background))
}

/// The fundamental of a family estimated by a harmonic comb over
/// `nominal_hz (1 ± slip)`.
///
/// `teeth` holds `(h, B_h)`: each harmonic order `h` searched and its background.
/// For each candidate bin frequency `f` in the slip range, the score is
/// `Σ_h max(0, level_db(A_h(f), B_h))`, `A_h(f)` the peak within `±⌈h/2⌉` bins of
/// `h f` ([`PeakSearch::for_harmonic`]); the best candidate (the lowest on ties) is
/// returned, or `nominal_hz` if `teeth` is empty. The caller keeps every tooth below
/// the top of the spectrum.
///
/// # Errors
/// [`DiagnosticsError::EmptyInput`] for an empty spectrum;
/// [`DiagnosticsError::Parameter`] for a non-positive `nominal_hz` or a `slip`
/// outside `[0, 0.2]`.
pub fn comb_fundamental(
    spectrum: &Spectrum,
    nominal_hz: f64,
    slip: f64,
    teeth: &[(usize, f64)],
) -> Result<f64> {
    comb_fundamental_where(spectrum, nominal_hz, slip, teeth, |_| true)
}

/// [`comb_fundamental`] blind to the bins of known deterministic lines: each tooth's
/// peak is the largest bin of its window that `lines` does not mask (0 dB if it masks
/// them all), so the comb cannot lock onto a shaft or mains line
/// ([`crate::discount`]).
///
/// # Errors
/// As [`comb_fundamental`].
pub fn comb_fundamental_masked(
    spectrum: &Spectrum,
    nominal_hz: f64,
    slip: f64,
    teeth: &[(usize, f64)],
    lines: &DeterministicLines,
) -> Result<f64> {
    comb_fundamental_where(spectrum, nominal_hz, slip, teeth, |b| lines.is_free(b))
}

/// The number of candidate bins of the comb of [`comb_fundamental`] over
/// `nominal_hz (1 ± slip)` with bins of `df` Hz: those of `⌈f₀(1 − slip)/Δf⌉ ..=
/// ⌊f₀(1 + slip)/Δf⌋`, at least one (the significance of a family counts them,
/// [`crate::significance`]).
pub fn comb_candidates(nominal_hz: f64, slip: f64, df: f64) -> usize {
    let k_lo = (nominal_hz * (1.0 - slip) / df).ceil() as usize;
    let k_hi = ((nominal_hz * (1.0 + slip) / df).floor() as usize).max(k_lo);
    k_hi - k_lo + 1
}

/// [`comb_fundamental`] over the bins that `keep` accepts.
fn comb_fundamental_where(
    spectrum: &Spectrum,
    nominal_hz: f64,
    slip: f64,
    teeth: &[(usize, f64)],
    keep: impl Fn(usize) -> bool + Copy,
) -> Result<f64> {
    if spectrum.is_empty() {
        return Err(DiagnosticsError::EmptyInput { name: "spectrum" });
    }
    let f0 = check::positive("nominal_hz", nominal_hz)?;
    check_slip(slip)?;
    let df = spectrum.frequency_step_hz;
    let k_lo = (f0 * (1.0 - slip) / df).ceil() as usize;
    let candidates = if teeth.is_empty() {
        0
    } else {
        comb_candidates(f0, slip, df)
    };
    let mut estimated_hz = f0;
    let mut best_score = f64::NEG_INFINITY;
    for k in (k_lo..).take(candidates) {
        let f = k as f64 * df;
        let score: f64 = teeth
            .iter()
            .map(|&(h, b)| {
                peak_near_where(spectrum, h as f64 * f, harmonic_tolerance_bins(h), keep)
                    .map_or(0.0, |p| level_db(p.amplitude, b).max(0.0))
            })
            .sum();
        if score > best_score {
            best_score = score;
            estimated_hz = f;
        }
    }
    Ok(estimated_hz)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frequencies::Line;

    /// A deterministic floor: a sawtooth of period 7 bins, values 1..=7 (median 4 in
    /// any window of a whole number of periods).
    fn floor_spectrum(n: usize, df: f64) -> Spectrum {
        Spectrum {
            frequency_step_hz: df,
            values: (0..n).map(|k| (k % 7 + 1) as f64).collect(),
            noise_bandwidth_bins: 1.0,
        }
    }

    #[test]
    fn levels() {
        assert!((level_db(10.0, 1.0) - 20.0).abs() < 1e-12);
        assert!((level_db(1.0, 10.0) + 20.0).abs() < 1e-12);
        assert_eq!(level_db(1.0, 0.0), 300.0);
        assert_eq!(level_db(0.0, 1.0), 0.0);
        let e = LineEvidence::new(
            1.0,
            Peak {
                bin: 1,
                frequency_hz: 1.0,
                amplitude: 3.0,
            },
            0.0,
        );
        assert_eq!(e.snr(), f64::INFINITY);
    }

    /// A line of known height on a floor of known median: the evidence reads the
    /// line's bin and height, the floor's median and their ratio in dB.
    #[test]
    fn known_line_on_known_floor() {
        let df = 0.5;
        let mut s = floor_spectrum(4000, df);
        // BPFO = 107.3 Hz; the line sits in bin 215 (107.5 Hz), 0.19 % above.
        let f = FaultFrequencies {
            shaft: 29.95,
            ftf: 11.93,
            bpfo: 107.3,
            bpfi: 162.2,
            bsf: 70.6,
            two_bsf: 141.2,
        };
        s.values[215] = 400.0;
        s.values[2 * 215] = 40.0;
        let w = BackgroundWindow::default();
        let e = line_evidence(&s, &f, Line::Bpfo.into(), PeakSearch::Slip(0.01), &w).unwrap();
        assert_eq!((e.detected_hz, e.amplitude), (107.5, 400.0));
        // window ±26.8 Hz = bins 161..=268: 108 bins, the line among them; median 4
        assert_eq!(e.background, 4.0);
        assert!((e.level_db - 40.0).abs() < 1e-12);
        assert!((e.snr() - 100.0).abs() < 1e-12);
        let key = LineKey::new(Line::Bpfo, 2).unwrap();
        let e2 = line_evidence(&s, &f, key, PeakSearch::Bins(1), &w).unwrap();
        assert_eq!(
            (e2.expected_hz, e2.detected_hz, e2.amplitude),
            (214.6, 215.0, 40.0)
        );
        assert!((e2.level_db - 20.0).abs() < 1e-12);
        // Too narrow a search misses the line and reads the floor.
        let e3 = line_evidence(&s, &f, key, PeakSearch::Bins(0), &w).unwrap();
        assert!(e3.amplitude < 8.0);
        assert!(line_evidence(&s, &f, Line::Bpfo.into(), PeakSearch::Slip(0.5), &w).is_err());
        assert!(find_peak(&s, 5000.0, PeakSearch::Bins(2)).is_err());
        assert!(find_peak(&s, f64::NAN, PeakSearch::Bins(2)).is_err());
    }

    /// The comb finds a fundamental off its nominal value from three harmonics.
    #[test]
    fn comb_follows_the_harmonics() {
        let mut s = floor_spectrum(2000, 1.0);
        for h in 1..=3 {
            s.values[h * 102] = 100.0;
        }
        let teeth: Vec<(usize, f64)> = (1..=3).map(|h| (h, 4.0)).collect();
        let f = comb_fundamental(&s, 100.0, 0.03, &teeth).unwrap();
        assert_eq!(f, 102.0);
        assert_eq!(comb_fundamental(&s, 100.0, 0.03, &[]).unwrap(), 100.0);
        assert!(comb_fundamental(&s, -1.0, 0.03, &teeth).is_err());
    }
}
