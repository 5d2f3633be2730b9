//! Discrete lines inside the demodulation band, found and taken out of a record.
//!
//! The significance threshold of the squared envelope spectrum ([`crate::significance`])
//! assumes that the band-passed signal is stationary Gaussian noise, or a
//! second-order cyclostationary bearing signal in it. A band that also holds
//! **discrete lines** (machine tones: shaft and gear harmonics, blade pass, mains,
//! resonances driven by them) breaks that null: two tones at `f_i` and `f_j` inside
//! the band beat, and the squared envelope of the band-passed signal carries a
//! deterministic line at `|f_i − f_j|`. With many tones in the band the differences
//! fall on every frequency, a fault family's harmonics among them, and they stand over
//! the Gaussian threshold although nothing in the record is a bearing modulation (the
//! healthy CWRU record `1797_Normal`, cut to 2 s at 12 kHz: 95 lines in 60–2000 Hz,
//! band kurtosis 3.08, an outer-race comb at p = 5.8·10⁻⁴ on lines at the
//! differences 148/360 Hz, 177.5/390 Hz and others).
//!
//! A localised bearing fault is a *second-order* cyclostationary signal: the random
//! slip of the rolling elements makes its carrier random, so that it has no discrete
//! lines of its own in the raw spectrum at the resonance, only in the (squared)
//! envelope; machine tones are *first-order* cyclostationary, discrete in the raw
//! spectrum (J. Antoni, "Cyclic spectral analysis of rolling-element bearing
//! signals: facts and fictions", *JSV* 304 (2007) 497–529; R. B. Randall and
//! J. Antoni, "Rolling element bearing diagnostics — A tutorial", *MSSP* 25 (2011)
//! 485–520, §3: remove the discrete components before the envelope analysis). The
//! statistical threshold of the SES holds for the random part only (P. Borghesani,
//! P. Pennacchi, R. Ricci, S. Chatterton, "Testing second order cyclostationarity in
//! the squared envelope spectrum of non-white vibration signals", *MSSP* 40 (2013)
//! 38–55, which pre-whitens for that reason). So the diagnosis takes the band's
//! discrete lines out of the record before the demodulation when the band is
//! **tonal** and not impulsive (module docs of [`crate::diagnosis`], step 2).
//!
//! ## The test
//!
//! `X[k]` is the DFT of the whole record (rectangular window, bins `Δf = fs/N`). For a
//! Gaussian record the bins are independent with `|X|²` exponential about the local
//! mean, so a bin stands `r` times over the median of the `w` bins of its background
//! with probability `line_tail(r², w)` ([`crate::significance::line_tail`]). The
//! background of bin `k` is the median of `|X|` over `k ± max(`[`TONE_BACKGROUND_BINS`]`,
//! ⌈`[`TONE_BACKGROUND_HZ`]`/Δf⌉)`. A bin of the band `[f_lo, f_hi]` is a **line bin** if
//! its tail is at most `α / T`, `T` the band's bins (Bonferroni: a Gaussian band has
//! any line bin with probability at most `α`). Each line bin's **leakage** joins it:
//! the adjacent bins that fall away from it and stay over their own background (a
//! tone off the bin grid leaks into its neighbours with the rectangular window). A
//! **line** is a run of such bins. Two lines ([`TONAL_MIN_LINES`]) are the fewest
//! that beat (under the Gaussian null a band has any with probability at most `α`);
//! the band is **tonal** when its `L` lines are enough that their differences are
//! expected to reach a fault family's fundamental window `f₀ (1 ± slip)`:
//! [`expected_beats`] `= 2 L (L − 1) slip f₀ / B ≥ 1` (`B` the band's width).
//!
//! ## A fault's own comb
//!
//! A fault that strikes without slip is first-order cyclostationary too: its raw
//! spectrum in the band is the harmonic comb `h f` of its frequency. [`harmonic_comb`]
//! tests whether the line peaks lie on multiples of a fundamental within the slip of a
//! fault frequency more often than lines placed independently of it would (binomial
//! tail, Bonferroni over the fundamentals tried); such lines are kept. Tones whose
//! *differences* fall on a family, `c_j + m f` with offsets `c_j` unrelated to `f`, are
//! no such comb.
//!
//! ## Removal
//!
//! Every line bin is set to its background's amplitude with its phase kept and the
//! record is transformed back, as [`crate::mains::MainsRemover`] does for the mains: the
//! band's random part is unchanged but for those bins.
//!
//! ```
//! use diagnostics::tonal::BandTones;
//! let (fs, n) = (1000.0, 8000);
//! let mut state = 1u64;
//! let x: Vec<f64> = (0..n)
//!     .map(|i| {
//!         state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
//!         let u = (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
//!         let t = i as f64 / fs;
//!         u + (2.0 * std::f64::consts::PI * 121.0 * t).sin()
//!             + (2.0 * std::f64::consts::PI * 233.0 * t).sin()
//!     })
//!     .collect();
//! let mut cleaned = Vec::new();
//! let tones = BandTones::remove_into(&x, fs, 100.0, 300.0, 1e-3, &mut cleaned)?;
//! assert_eq!(tones.lines, 2);
//! assert!(tones.tonal());
//! # Ok::<(), diagnostics::DiagnosticsError>(())
//! ```

use bearing_kinematics::check;

use crate::error::{DiagnosticsError, Result};
use crate::significance::line_tail;

/// Tolerance of a comb line ([`harmonic_comb`]), bins: a peak's bin lies within half a
/// bin of its line, and a bin more for the leakage and the fundamental's grid.
pub const COMB_TOLERANCE_BINS: f64 = 1.5;

/// Lines a band needs to be tonal: two tones beat (module docs).
pub const TONAL_MIN_LINES: usize = 2;

/// Least half-width of a bin's background window, bins.
pub const TONE_BACKGROUND_BINS: usize = 25;

/// Least half-width of a bin's background window, Hz (so that a long record's
/// background spans more than the leakage of a strong tone).
pub const TONE_BACKGROUND_HZ: f64 = 5.0;

/// The discrete lines found in a band of a record (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct BandTones {
    /// Lines (runs of line bins and their leakage) in the band.
    pub lines: usize,
    /// Bins of those lines (line bins and their leakage).
    pub bins: usize,
    /// The per-bin tail a line bin needed, `α / T`.
    pub bin_tail_threshold: f64,
}

impl BandTones {
    /// `true` if the band holds at least [`TONAL_MIN_LINES`] lines (enough to beat;
    /// the diagnosis also asks [`expected_beats`] to be at least 1).
    pub fn tonal(&self) -> bool {
        self.lines >= TONAL_MIN_LINES
    }

    /// Finds the discrete lines of the record `x` (`fs` Hz) in the band
    /// `[low_hz, high_hz]` at size `alpha` and writes into `out` the record with their
    /// bins replaced by their background (module docs), whether or not the band is
    /// tonal.
    ///
    /// # Errors
    /// [`DiagnosticsError::EmptyInput`], [`DiagnosticsError::NonFinite`] for bad
    /// samples; [`DiagnosticsError::Parameter`] for `fs` not finite and positive,
    /// `alpha` outside `(0, 1)`; [`DiagnosticsError::InvalidFrequency`] for a band
    /// that is not `0 ≤ low_hz < high_hz`.
    pub fn remove_into(
        x: &[f64],
        fs: f64,
        low_hz: f64,
        high_hz: f64,
        alpha: f64,
        out: &mut Vec<f64>,
    ) -> Result<Self> {
        let mut peaks = Vec::new();
        Self::remove_with_peaks_into(x, fs, low_hz, high_hz, alpha, out, &mut peaks)
    }

    /// As [`BandTones::remove_into`], and writes into `peaks_hz` the frequency of each
    /// line's largest bin, in increasing order.
    ///
    /// # Errors
    /// As [`BandTones::remove_into`].
    pub fn remove_with_peaks_into(
        x: &[f64],
        fs: f64,
        low_hz: f64,
        high_hz: f64,
        alpha: f64,
        out: &mut Vec<f64>,
        peaks_hz: &mut Vec<f64>,
    ) -> Result<Self> {
        peaks_hz.clear();
        crate::error::check_signal("x", x)?;
        check::positive("fs", fs)?;
        check::in_range("alpha", alpha, f64::MIN_POSITIVE..1.0, "must lie in (0, 1)")?;
        if !(low_hz.is_finite() && high_hz.is_finite() && 0.0 <= low_hz && low_hz < high_hz) {
            return Err(DiagnosticsError::InvalidFrequency {
                name: "band",
                value: if low_hz.is_finite() { high_hz } else { low_hz },
                nyquist: 0.5 * fs,
                extra: "; and the low edge must lie below the high edge",
            });
        }
        let n = x.len();
        let df = fs / n as f64;
        let mut plans = crate::fft::Plans::new();
        let half = plans.forward_real(x)?;
        let bins = half.len();
        let magnitudes: Vec<f64> = half.iter().map(|c| c.norm()).collect();
        let lo = ((low_hz / df).ceil() as usize).max(1);
        let hi = ((high_hz / df).floor() as usize).min(bins.saturating_sub(2));
        out.clear();
        if lo > hi {
            out.extend_from_slice(x);
            return Ok(Self::default());
        }
        let total = hi - lo + 1;
        let p = alpha / total as f64;
        let reach = TONE_BACKGROUND_BINS.max((TONE_BACKGROUND_HZ / df).ceil() as usize);
        let mut scratch = Vec::with_capacity(2 * reach + 1);
        let window = |b: usize| (b.saturating_sub(reach).max(1), (b + reach).min(bins - 1));
        let medians: Vec<f64> = (lo..=hi)
            .map(|b| {
                let (a, z) = window(b);
                scratch.clear();
                scratch.extend_from_slice(&magnitudes[a..=z]);
                median_of(&mut scratch)
            })
            .collect();
        let mag = |b: usize| magnitudes[b];
        let med = |b: usize| medians[b - lo];
        let mut line = vec![false; total];
        for b in lo..=hi {
            let (a, z) = window(b);
            let r = mag(b) / med(b);
            line[b - lo] = med(b) > 0.0 && r > 1.0 && line_tail(r * r, z - a + 1) <= p;
        }
        // A line's leakage: the bins next to it that fall away from it and stay over
        // their background.
        let peaks: Vec<usize> = (lo..=hi).filter(|&b| line[b - lo]).collect();
        for &b in &peaks {
            let mut k = b;
            while k > lo && mag(k - 1) < mag(k) && mag(k - 1) > med(k - 1) {
                k -= 1;
                line[k - lo] = true;
            }
            let mut k = b;
            while k < hi && mag(k + 1) < mag(k) && mag(k + 1) > med(k + 1) {
                k += 1;
                line[k - lo] = true;
            }
        }
        let mut replaced: Vec<(usize, f64)> = Vec::new();
        let mut lines = 0;
        let mut top: Option<usize> = None;
        for b in lo..=hi {
            if line[b - lo] {
                if b == lo || !line[b - 1 - lo] {
                    lines += 1;
                    top = Some(b);
                }
                if top.is_some_and(|t| mag(b) > mag(t)) {
                    top = Some(b);
                }
                replaced.push((b, med(b)));
                if b == hi || !line[b + 1 - lo] {
                    if let Some(t) = top.take() {
                        peaks_hz.push(t as f64 * df);
                    }
                }
            }
        }
        if replaced.is_empty() {
            out.extend_from_slice(x);
        } else {
            let half = plans.forward_real(x)?;
            for &(b, median) in &replaced {
                let c = half[b];
                half[b] = c * (median / c.norm());
            }
            let y = plans.inverse_real(n)?;
            out.extend(y.iter().map(|v| v / n as f64));
        }
        Ok(Self {
            lines,
            bins: replaced.len(),
            bin_tail_threshold: p,
        })
    }
}

/// The fundamental `f`, searched over the ranges `fundamentals` (Hz), at which the line
/// peaks `peaks_hz` (Hz) form a **harmonic comb** — more of them within
/// `tolerance_hz` of a multiple `h f` than chance allows — with the number of such
/// peaks; `None` if no fundamental is significant at `alpha` (module docs: a
/// slip-free fault's own raw comb).
///
/// The grid steps by `tolerance_hz / h_max`, `h_max` the highest multiple below the
/// largest peak, so that every `f` of a range lies within `tolerance_hz` of a grid
/// point at every multiple. Under the null the peaks lie independently and uniformly:
/// one falls within `tolerance_hz` of a multiple of `f` with probability
/// `p₀ = min(1, 2 tolerance / f)`, the count is taken as binomial `(L, p₀)`, and its
/// upper tail, times the grid's size (Bonferroni), must be at most `alpha`.
pub fn harmonic_comb(
    peaks_hz: &[f64],
    tolerance_hz: f64,
    fundamentals: &[(f64, f64)],
    alpha: f64,
) -> Option<(f64, usize)> {
    let l = peaks_hz.len();
    let top = peaks_hz.iter().copied().fold(0.0, f64::max);
    if l < 3 || !(tolerance_hz > 0.0 && top > 0.0) {
        return None;
    }
    let mut grid = Vec::new();
    for &(a, b) in fundamentals {
        if !(a > 0.0 && b >= a && b.is_finite()) {
            continue;
        }
        let step = tolerance_hz / (top / a).ceil().max(1.0);
        let n = ((b - a) / step).ceil() as usize;
        grid.extend((0..=n).map(|i| a + i as f64 * step));
    }
    let mut best: Option<(f64, usize)> = None;
    for &f in &grid {
        let k = peaks_hz
            .iter()
            .filter(|&&p| {
                let h = (p / f).round().max(1.0);
                (p - h * f).abs() <= tolerance_hz
            })
            .count();
        if best.is_none_or(|(_, b)| k > b) {
            best = Some((f, k));
        }
    }
    let (f, k) = best?;
    let p0 = (2.0 * tolerance_hz / f).min(1.0);
    (grid.len() as f64 * binomial_upper_tail(k, l, p0) <= alpha).then_some((f, k))
}

/// The expected number of pairs among `lines` lines placed at random in a band
/// `band_hz` wide whose difference falls in the fundamental window `f₀ (1 ± slip)` of
/// the most exposed of `fundamentals_hz`: `max 2 L (L − 1) slip f₀ / B` (the
/// difference of two uniform points has density about `2/B` near 0; `L (L − 1)/2`
/// pairs, a window `2 slip f₀` wide). A band is **tonal** when it is at least 1: the
/// tones' beats are then expected on a family's fundamental.
pub fn expected_beats(lines: usize, band_hz: f64, slip: f64, fundamentals_hz: &[f64]) -> f64 {
    if lines < 2 || band_hz.is_nan() || band_hz <= 0.0 {
        return 0.0;
    }
    let l = lines as f64;
    fundamentals_hz
        .iter()
        .map(|&f| 2.0 * l * (l - 1.0) * slip * f / band_hz)
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max)
}

/// `P(K ≥ k)` for `K` binomial `(n, p)`.
fn binomial_upper_tail(k: usize, n: usize, p: f64) -> f64 {
    if k == 0 {
        return 1.0;
    }
    if k > n || p <= 0.0 {
        return 0.0;
    }
    if p >= 1.0 {
        return 1.0;
    }
    // log of the k-th term, then the ratio of successive terms.
    let ln_choose: f64 = (0..k).map(|i| ((n - i) as f64 / (k - i) as f64).ln()).sum();
    let mut term = (ln_choose + k as f64 * p.ln() + (n - k) as f64 * (-p).ln_1p()).exp();
    let mut sum = 0.0;
    for i in k..=n {
        sum += term;
        if i < n {
            term *= (n - i) as f64 / (i + 1) as f64 * p / (1.0 - p);
        }
    }
    sum.min(1.0)
}

/// Median of `v` (reordered), the mean of the middle two for an even length.
fn median_of(v: &mut [f64]) -> f64 {
    let w = v.len();
    let (_, m, _) = v.select_nth_unstable_by(w / 2, f64::total_cmp);
    let m = *m;
    if w % 2 == 1 {
        m
    } else {
        let lower = v[..w / 2].iter().copied().fold(f64::NEG_INFINITY, f64::max);
        0.5 * (lower + m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A comb `h × 100.7 Hz` is found in the window 98–102 Hz; the same number of lines
    /// spaced by 100.7 Hz from an unrelated offset, or spread irregularly, is not.
    #[test]
    fn harmonic_comb_is_told_from_differences() {
        let comb: Vec<f64> = (20..40).map(|h| h as f64 * 100.7).collect();
        let (f, k) = harmonic_comb(&comb, 1.5, &[(98.0, 102.0)], 1e-3).unwrap();
        assert!((f - 100.7).abs() < 0.1 && k == 20, "{f} {k}");
        let shifted: Vec<f64> = comb.iter().map(|p| p + 37.3).collect();
        assert_eq!(harmonic_comb(&shifted, 1.5, &[(98.0, 102.0)], 1e-3), None);
        let irregular: Vec<f64> = (0..20)
            .map(|i| 2000.0 + 97.3 * i as f64 + (i * i) as f64 * 3.1)
            .collect();
        assert_eq!(harmonic_comb(&irregular, 1.5, &[(98.0, 102.0)], 1e-3), None);
        assert_eq!(harmonic_comb(&comb[..2], 1.5, &[(98.0, 102.0)], 1e-3), None);
        assert!((binomial_upper_tail(3, 10, 0.5) - 0.9453125).abs() < 1e-12);
    }

    /// Noise alone is not tonal; two tones make it tonal and are taken out, the rest
    /// of the record kept.
    #[test]
    fn finds_and_removes_tones() {
        let (fs, n) = (2000.0, 20_000);
        let base = crate::test_signals::uniform_noise(n, 11);
        let tone = |f: f64, i: usize| (2.0 * core::f64::consts::PI * f * i as f64 / fs).sin();
        let mut out = Vec::new();
        let t0 = BandTones::remove_into(&base, fs, 100.0, 800.0, 1e-3, &mut out).unwrap();
        assert!(!t0.tonal(), "{t0:?}");
        let x: Vec<f64> = (0..n)
            .map(|i| base[i] + tone(310.0, i) + 0.5 * tone(455.5, i))
            .collect();
        let t = BandTones::remove_into(&x, fs, 100.0, 800.0, 1e-3, &mut out).unwrap();
        assert_eq!(t.lines, 2, "{t:?}");
        let rest: f64 = (0..n).map(|i| (out[i] - base[i]).powi(2)).sum::<f64>() / n as f64;
        let power = base.iter().map(|v| v * v).sum::<f64>() / n as f64;
        assert!(rest < 0.02 * power, "{rest} {power}");
        // a tone outside the band stays
        let y: Vec<f64> = (0..n).map(|i| base[i] + tone(900.0, i)).collect();
        let t1 = BandTones::remove_into(&y, fs, 100.0, 800.0, 1e-3, &mut out).unwrap();
        assert_eq!(t1.lines, 0);
        assert_eq!(out, y);
        assert!(BandTones::remove_into(&y, fs, 800.0, 100.0, 1e-3, &mut out).is_err());
        assert!(BandTones::remove_into(&y, fs, 100.0, 800.0, 0.0, &mut out).is_err());
        assert!(BandTones::remove_into(&[], fs, 100.0, 800.0, 1e-3, &mut out).is_err());
    }
}
