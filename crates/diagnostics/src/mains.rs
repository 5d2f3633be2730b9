//! The mains frequency, found by itself in the raw spectrum of a record.
//!
//! Electrical interference puts lines at multiples `m f_mains` of the grid frequency
//! (50 or 60 Hz) into the raw spectrum. Where two or more of them lie inside the
//! demodulation band they beat, and the squared envelope spectrum gets lines at
//! their spacings — multiples of `f_mains` — which are interference, not a bearing
//! modulation (the case of issue 23: SES lines at 120, 240, 360 Hz, 1.3 % above a
//! BPFI). The diagnosis therefore looks for the mains series in the raw spectrum
//! and, when it is there, discounts the mains multiples of the envelope spectrum
//! ([`crate::discount`]) without being told.
//!
//! ## The test
//!
//! The raw spectrum is the rectangular-window amplitude spectrum `A[k]` of the whole
//! record ([`crate::spectrum`]), bins `Δf = fs/N`. For a Gaussian record its bins are
//! independent with `A²` exponential about the local mean, so a bin stands `r` times
//! over the median of the `n` bins of its background with probability
//! `line_tail(r², n)` ([`crate::significance::line_tail`]). For each candidate
//! `f_mains ∈ {50, 60}` Hz and each multiple `d = m f_mains ≤ min(`[`MAINS_SEARCH_TOP_HZ`]`,
//! 0.99 fs/2)`, the largest bin within `d ± (Δf + ε d)` (`ε` =
//! [`crate::discount::MAINS_TOLERANCE`], 0.1 %) is the candidate line, compared with
//! the median over `d ± max(f_mains/4, 10 Δf)` ([`crate::background`]); it is
//! **present** if it is a peak (no smaller than its neighbours) and its tail is at most
//!
//! ```text
//! p_line = (6 α)^{1/3} / T,     T = Σ over both candidates and all m of the zone widths (bins)
//! ```
//!
//! A multiple within the tolerances of a shaft harmonic `k f_r` (`Δf + ε_speed k f_r`)
//! cannot be told from it and is not counted. The mains is **detected** at the
//! candidate with the most present multiples if it has at least [`MAINS_MIN_LINES`]
//! (3); ties go to the larger sum of levels. Under Gaussian noise the probability that
//! three or more zones hold a bin over `p_line` is at most `Σ_{i<j<l} w_i w_j w_l
//! p_line³ ≤ T³ p_line³ / 6 = α` (Bonferroni over the triples of zones), so a mains
//! series is invented with probability at most `α`
//! ([`crate::diagnosis::DiagnosisConfig::alpha`]). Three lines rather than two:
//! a periodic fault's own raw comb (`k × BPFI` and its sidebands in the resonance,
//! hundreds of lines) puts two of its lines within `0.1 %` of two mains multiples
//! often enough (a synthetic inner-race record at 97.7 kHz did). For the same reason a
//! candidate must also have more than twice as many present multiples as any of the
//! **decoys** `f_mains (1 + r)`, `r = ±1, ±2, ±3 %` ([`MAINS_DECOYS`]), searched alike:
//! a spectrum dense in other lines gives the decoys as many chance coincidences as the
//! mains (a synthetic inner-race record at 12 kHz showed 4 "multiples" of 50 Hz), a
//! grid gives the decoys none.
//!
//! ## Removal
//!
//! A mains series also draws the kurtogram: the sum of a few harmonically related lines
//! in a narrow band is a periodic waveform, and among the kurtogram's cells some are
//! peaky enough to be chosen (a synthetic Gaussian record with the 60 Hz series at
//! 97.7 kHz had its band chosen at kurtosis 6.9 on such lines, and lost an inner-race
//! fault there). So once the raw spectrum shows the mains, [`MainsRemover::remove_into`] takes its
//! lines out of the record before the band is chosen: in the DFT `X[k]` of the whole
//! record, every bin within `m f_mains ± (Δf + ε m f_mains)`, `m = 1, 2, ...` up to
//! `fs/2`, whose amplitude stands over the median of `|X|` over `± max(f_mains/4,
//! 10 Δf)` with tail at most `α / T'` (`T'` the bins of all those zones: Bonferroni,
//! so that a record without a line there loses no bin with probability `1 − α`) is
//! set to the median's amplitude with its phase kept, and the record is transformed
//! back. The band's noise is unchanged but for those few bins.
//!
//! ```
//! use diagnostics::mains::detect_mains;
//! use diagnostics::spectrum::Spectrum;
//! // 0.1 Hz bins, a flat floor of 1 and lines of 30 at 60, 180 and 300 Hz.
//! let mut values = vec![1.0; 60_000];
//! for m in [1, 3, 5] {
//!     values[600 * m] = 30.0;
//! }
//! let s = Spectrum { frequency_step_hz: 0.1, values, noise_bandwidth_bins: 1.0 };
//! let found = detect_mains(&s, 29.0, 0.002, 1e-3)?.expect("detected");
//! assert_eq!(found.mains_hz, 60.0);
//! assert_eq!(found.lines.len(), 3);
//! # Ok::<(), diagnostics::DiagnosticsError>(())
//! ```

use bearing_kinematics::check;

use crate::background::{local_median, BackgroundWindow};
use crate::discount::MAINS_TOLERANCE;
use crate::error::{DiagnosticsError, Result};
use crate::lines::level_db;
use crate::significance::line_tail;
use crate::spectrum::Spectrum;

/// The grid frequencies looked for, Hz.
pub const MAINS_CANDIDATES_HZ: [f64; 2] = [50.0, 60.0];

/// Highest multiple of the mains looked for in the raw spectrum, Hz (rectifier and
/// motor-drive harmonics reach a few kHz).
pub const MAINS_SEARCH_TOP_HZ: f64 = 5_000.0;

/// Present multiples the mains needs to be detected.
pub const MAINS_MIN_LINES: usize = 3;

/// Relative offsets of the decoy fundamentals `f_mains (1 + r)` whose present
/// multiples control for the raw spectrum's density of other lines (module docs).
pub const MAINS_DECOYS: [f64; 6] = [-0.03, -0.02, -0.01, 0.01, 0.02, 0.03];

/// One multiple of the mains present in the raw spectrum.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct MainsLine {
    /// Its multiple `m`.
    pub harmonic: usize,
    /// Frequency of its peak, Hz.
    pub frequency_hz: f64,
    /// Level of its peak over the local median, dB.
    pub level_db: f64,
    /// Probability that a bin of Gaussian noise stands this high
    /// ([`crate::significance::line_tail`]).
    pub tail: f64,
}

/// The mains series found in a raw spectrum (module docs).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct MainsDetection {
    /// The grid frequency, 50 or 60 Hz.
    pub mains_hz: f64,
    /// Its multiples present, in increasing frequency.
    pub lines: Vec<MainsLine>,
    /// The per-line tail a multiple needed, `p_line`.
    pub line_tail_threshold: f64,
}

/// Looks for the mains series in the raw amplitude spectrum `raw` (rectangular
/// window, Hz) of a record from a shaft at `shaft_hz` known to `speed_tolerance`,
/// with false-detection probability at most `alpha` on Gaussian noise (module docs).
/// `None` if neither candidate has [`MAINS_MIN_LINES`] present multiples.
///
/// # Errors
/// [`DiagnosticsError::EmptyInput`] for an empty spectrum;
/// [`DiagnosticsError::Parameter`] for a `shaft_hz` that is not finite and positive,
/// a negative or non-finite `speed_tolerance`, or `alpha` outside `(0, 1)`.
pub fn detect_mains(
    raw: &Spectrum,
    shaft_hz: f64,
    speed_tolerance: f64,
    alpha: f64,
) -> Result<Option<MainsDetection>> {
    if raw.is_empty() {
        return Err(DiagnosticsError::EmptyInput { name: "raw" });
    }
    check::positive("shaft_hz", shaft_hz)?;
    check::in_range(
        "speed_tolerance",
        speed_tolerance,
        0.0..1.0,
        "must lie in [0, 1)",
    )?;
    check::in_range("alpha", alpha, f64::MIN_POSITIVE..1.0, "must lie in (0, 1)")?;
    let df = raw.frequency_step_hz;
    let top = MAINS_SEARCH_TOP_HZ.min(0.99 * raw.frequency(raw.len() - 1));
    let zones = |f: f64| {
        (1..)
            .map(move |m| (m, m as f64 * f))
            .take_while(move |&(_, d)| d <= top)
            .map(move |(m, d)| {
                let tol = df + MAINS_TOLERANCE * d;
                let mut zone = raw.bin_range(d - tol, d + tol);
                if zone.is_empty() {
                    let c = raw.nearest_bin(d);
                    zone = c..(c + 1).min(raw.len());
                }
                (m, d, zone)
            })
    };
    let total: usize = MAINS_CANDIDATES_HZ
        .iter()
        .map(|&f| zones(f).map(|(_, _, z)| z.len()).sum::<usize>())
        .sum();
    if total == 0 {
        return Ok(None);
    }
    let p_line = ((6.0 * alpha).cbrt() / total as f64).min(1.0);
    let shaft_like = |d: f64| {
        let k = (d / shaft_hz).round().max(1.0);
        let f = k * shaft_hz;
        (d - f).abs() <= 2.0 * df + MAINS_TOLERANCE * d + speed_tolerance * f
    };
    let lines_of = |f: f64| -> Vec<MainsLine> {
        let half = BackgroundWindow::default().half_width_hz(f, df);
        let mut lines = Vec::new();
        for (m, d, zone) in zones(f) {
            if shaft_like(d) {
                continue;
            }
            let v = |b: usize| raw.values[b];
            let Some(peak) = zone.clone().max_by(|&a, &b| v(a).total_cmp(&v(b))) else {
                continue;
            };
            let is_peak = (peak == 0 || v(peak - 1) <= v(peak))
                && (peak + 1 >= raw.len() || v(peak + 1) <= v(peak));
            let background = local_median(raw, d, half);
            if !is_peak || background <= 0.0 {
                continue;
            }
            let n = raw.bin_range(d - half, d + half).len();
            let ratio = v(peak) / background;
            let tail = line_tail(ratio * ratio, n);
            if tail <= p_line {
                lines.push(MainsLine {
                    harmonic: m,
                    frequency_hz: raw.frequency(peak),
                    level_db: level_db(v(peak), background),
                    tail,
                });
            }
        }
        lines
    };
    let mut best: Option<MainsDetection> = None;
    for &f in &MAINS_CANDIDATES_HZ {
        let lines = lines_of(f);
        // The line-density control: a raw spectrum rich in other lines (a periodic
        // fault's comb) puts some at mains multiples by chance, and as many at the
        // multiples of the decoys.
        let decoys = MAINS_DECOYS
            .iter()
            .map(|&r| lines_of(f * (1.0 + r)).len())
            .max()
            .unwrap_or(0);
        if lines.len() < (2 * decoys + 1).max(MAINS_MIN_LINES) {
            continue;
        }
        let score = |l: &[MainsLine]| (l.len(), l.iter().map(|x| x.level_db).sum::<f64>());
        let better = best.as_ref().is_none_or(|b| {
            let (n0, s0) = score(&b.lines);
            let (n1, s1) = score(&lines);
            n1 > n0 || (n1 == n0 && s1 > s0)
        });
        if better {
            best = Some(MainsDetection {
                mains_hz: f,
                lines,
                line_tail_threshold: p_line,
            });
        }
    }
    Ok(best)
}

/// Removes the lines of a mains series from records (module docs), keeping its FFT
/// plans and buffers between calls.
pub struct MainsRemover {
    plans: crate::fft::Plans,
    magnitudes: Vec<f64>,
    scratch: Vec<f64>,
}

impl Default for MainsRemover {
    fn default() -> Self {
        Self::new()
    }
}

impl MainsRemover {
    /// A remover with no plans made yet.
    pub fn new() -> Self {
        Self {
            plans: crate::fft::Plans::new(),
            magnitudes: Vec::new(),
            scratch: Vec::new(),
        }
    }

    /// Writes into `out` the record `x` (`fs` Hz) with the lines of the mains
    /// `mains_hz` removed at size `alpha` (module docs), and returns the number of DFT
    /// bins replaced.
    ///
    /// # Errors
    /// [`DiagnosticsError::EmptyInput`], [`DiagnosticsError::NonFinite`] for bad
    /// samples; [`DiagnosticsError::Parameter`] for `fs` or `mains_hz` not finite and
    /// positive, or `alpha` outside `(0, 1)`.
    pub fn remove_into(
        &mut self,
        x: &[f64],
        fs: f64,
        mains_hz: f64,
        alpha: f64,
        out: &mut Vec<f64>,
    ) -> Result<usize> {
        crate::error::check_signal("x", x)?;
        check::positive("fs", fs)?;
        check::positive("mains_hz", mains_hz)?;
        check::in_range("alpha", alpha, f64::MIN_POSITIVE..1.0, "must lie in (0, 1)")?;
        let n = x.len();
        let df = fs / n as f64;
        let half = self.plans.forward_real(x)?;
        let bins = half.len();
        self.magnitudes.clear();
        self.magnitudes.extend(half.iter().map(|c| c.norm()));
        let mag = &self.magnitudes;
        let bin_of = |f: f64| (f / df).round().clamp(0.0, (bins - 1) as f64) as usize;
        let zone = |d: f64| {
            let tol = df + MAINS_TOLERANCE * d;
            let lo = ((d - tol) / df).ceil().max(1.0) as usize;
            let hi = (((d + tol) / df).floor() as usize).min(bins - 1);
            lo..(hi + 1).max(lo)
        };
        let top = 0.5 * fs - mains_hz;
        let multiples = || (1..).map(|m| m as f64 * mains_hz).take_while(|&d| d <= top);
        let total: usize = multiples().map(|d| zone(d).len()).sum();
        if total == 0 {
            return Ok(self.copy_out(x, out));
        }
        let p = alpha / total as f64;
        let reach = BackgroundWindow::default().half_width_hz(mains_hz, df);
        let mut replaced = Vec::new();
        for d in multiples() {
            let (lo, hi) = (bin_of(d - reach).max(1), bin_of(d + reach));
            self.scratch.clear();
            self.scratch.extend_from_slice(&mag[lo..=hi]);
            let w = self.scratch.len();
            self.scratch.sort_by(f64::total_cmp);
            let median = if w % 2 == 1 {
                self.scratch[w / 2]
            } else {
                0.5 * (self.scratch[w / 2 - 1] + self.scratch[w / 2])
            };
            if median <= 0.0 {
                continue;
            }
            for b in zone(d) {
                let r = mag[b] / median;
                if r > 1.0 && line_tail(r * r, w) <= p {
                    replaced.push((b, median));
                }
            }
        }
        let half = self.plans.forward_real(x)?;
        for &(b, median) in &replaced {
            let c = half[b];
            half[b] = c * (median / c.norm());
        }
        let y = self.plans.inverse_real(n)?;
        out.clear();
        out.extend(y.iter().map(|v| v / n as f64));
        Ok(replaced.len())
    }

    fn copy_out(&self, x: &[f64], out: &mut Vec<f64>) -> usize {
        out.clear();
        out.extend_from_slice(x);
        0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A flat spectrum of 60 000 bins of 0.1 Hz at 1, with lines of `height` at `bins`.
    fn lines(bins: &[usize], height: f64) -> Spectrum {
        let mut values = vec![1.0; 60_000];
        for &b in bins {
            values[b] = height;
        }
        Spectrum {
            frequency_step_hz: 0.1,
            values,
            noise_bandwidth_bins: 1.0,
        }
    }

    /// A 50 Hz series is told from a 60 Hz one; two lines, or lines on the shaft
    /// harmonics, are no mains.
    #[test]
    fn finds_the_series() {
        let s = lines(&[500, 1000, 1500, 3500], 20.0);
        let d = detect_mains(&s, 29.0, 0.002, 1e-3).unwrap().unwrap();
        assert_eq!(d.mains_hz, 50.0);
        assert_eq!(
            d.lines.iter().map(|l| l.harmonic).collect::<Vec<_>>(),
            [1, 2, 3, 7]
        );
        let s1 = lines(&[600, 1800], 50.0);
        assert!(detect_mains(&s1, 29.0, 0.002, 1e-3).unwrap().is_none());
        // lines at 60, 120 and 180 Hz, but the shaft turns at 30 Hz: not counted
        let s2 = lines(&[600, 1200, 1800], 50.0);
        assert!(detect_mains(&s2, 30.0, 0.002, 1e-3).unwrap().is_none());
        assert!(detect_mains(&s2, 29.0, 0.002, 1e-3).unwrap().is_some());
        assert!(detect_mains(&s2, 29.0, 0.002, 0.0).is_err());
    }

    /// Removal takes a 60 Hz series out of a record and leaves a line elsewhere (and a
    /// record without mains, but for at most a bin or two of noise) as it was.
    #[test]
    fn removes_the_series_only() {
        let (fs, n) = (1000.0, 10_000);
        let base = crate::test_signals::uniform_noise(n, 7);
        let tone = |f: f64, i: usize| (2.0 * core::f64::consts::PI * f * i as f64 / fs).sin();
        let x: Vec<f64> = (0..n)
            .map(|i| base[i] + 2.0 * tone(60.0, i) + tone(180.0, i) + tone(77.0, i))
            .collect();
        let mut r = MainsRemover::new();
        let mut y = Vec::new();
        let k = r.remove_into(&x, fs, 60.0, 1e-3, &mut y).unwrap();
        assert!(k >= 2, "{k}");
        // what is left is the noise and the 77 Hz tone
        let rest: f64 = (0..n)
            .map(|i| (y[i] - base[i] - tone(77.0, i)).powi(2))
            .sum::<f64>()
            / n as f64;
        let noise_power = base.iter().map(|v| v * v).sum::<f64>() / n as f64;
        assert!(rest < 0.01 * noise_power, "{rest} {noise_power}");
        let k0 = r.remove_into(&base, fs, 60.0, 1e-3, &mut y).unwrap();
        assert!(k0 <= 2, "{k0}");
        assert!(r.remove_into(&base, fs, 0.0, 1e-3, &mut y).is_err());
    }
}
