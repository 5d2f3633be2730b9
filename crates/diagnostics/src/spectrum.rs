//! One-sided amplitude spectra, envelope spectra and Welch's power spectral density.
//!
//! # Amplitude spectrum
//!
//! For `N` samples `x[n]` and a window `w[n]`, with `X[k] = Σ w[n] x[n] e^{−2πikn/N}`:
//!
//! ```text
//! A[0]   = |X[0]| / Σw                 (DC, not doubled)
//! A[k]   = 2 |X[k]| / Σw,  0 < k < N/2
//! A[N/2] = |X[N/2]| / Σw               (Nyquist, N even, not doubled)
//! f[k]   = k fs / N,  k = 0 ..= N/2
//! ```
//!
//! Dividing by `Σw = N · (coherent gain)` instead of `N` corrects the window's
//! coherent gain, so a sinusoid `A cos(2π f t)` centred on a bin reads `A` whatever
//! the window (with the rectangular window this is the plain `2|X|/N`). Windows are
//! *periodic* (DFT-even, as `scipy.signal.get_window`): Hann
//! `w = 0.5 − 0.5 cos(2πn/N)`, Hamming `0.54 − 0.46 cos(2πn/N)`, Blackman
//! `0.42 − 0.5 cos(2πn/N) + 0.08 cos(4πn/N)`. The mean is *not* removed.
//! [`Spectrum::noise_bandwidth_bins`] stores the window's equivalent noise bandwidth
//! `N Σw² / (Σw)²` (1 for rectangular, 1.5 for Hann) to turn summed squared
//! amplitudes into power.
//!
//! # Envelope spectra
//!
//! [`SpectrumPlanner::envelope_spectrum`] is the amplitude spectrum of the envelope
//! `|a|` of the (already band-passed) signal and
//! [`SpectrumPlanner::squared_envelope_spectrum`] that of `|a|²` (see
//! [`crate::envelope`]); in both the **mean of the envelope is removed before the
//! FFT**, so that the DC line and its leakage do not mask the fault lines.
//!
//! # Welch PSD
//!
//! [`SpectrumPlanner::welch`] with [`WelchConfig::default`] equals
//! `scipy.signal.welch(x, fs)`: segments of 256 samples (or the whole signal if it
//! is shorter), 50 % overlap, periodic Hann window, each segment's mean removed
//! (`detrend='constant'`), `P[k] = c |X[k]|² / (fs Σw²)` with `c = 2` except at DC
//! and (even `nperseg`) Nyquist, averaged over the `⌊(N − noverlap)/(nperseg −
//! noverlap)⌋` segments. Units: `x` units² / Hz.
//!
//! ```
//! use diagnostics::spectrum::{SpectrumPlanner, Window};
//! # fn main() -> Result<(), diagnostics::DiagnosticsError> {
//! let fs = 1000.0;
//! let x: Vec<f64> = (0..1000)
//!     .map(|i| 3.0 * (2.0 * std::f64::consts::PI * 50.0 * i as f64 / fs).cos())
//!     .collect();
//! let mut planner = SpectrumPlanner::new();
//! let s = planner.amplitude_spectrum(&x, fs, Window::Hann)?;
//! assert_eq!(s.frequency(50), 50.0);
//! assert!((s.values[50] - 3.0).abs() < 1e-9);
//! # Ok(())
//! # }
//! ```

use bearing_kinematics::{check, ParameterError};
use num_complex::Complex64;

use crate::envelope::{magnitude, EnvelopePlanner};
use crate::error::{check_signal, DiagnosticsError, Result};

/// Data window applied before the FFT (periodic form).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Window {
    /// No window (all ones).
    #[default]
    Rectangular,
    /// Periodic Hann window.
    Hann,
    /// Periodic Hamming window.
    Hamming,
    /// Periodic Blackman window.
    Blackman,
}

impl Window {
    /// Value of sample `i` of an `n`-point periodic window.
    pub fn value(self, i: usize, n: usize) -> f64 {
        let c = |m: f64| (2.0 * core::f64::consts::PI * m * i as f64 / n as f64).cos();
        match self {
            Window::Rectangular => 1.0,
            Window::Hann => 0.5 - 0.5 * c(1.0),
            Window::Hamming => 0.54 - 0.46 * c(1.0),
            Window::Blackman => 0.42 - 0.5 * c(1.0) + 0.08 * c(2.0),
        }
    }

    /// The `n` coefficients of the periodic window.
    pub fn coefficients(self, n: usize) -> Vec<f64> {
        (0..n).map(|i| self.value(i, n)).collect()
    }
}

/// The `n`-point symmetric Tukey (tapered cosine) window with taper fraction
/// `alpha`, SciPy's `scipy.signal.windows.tukey(n, alpha)`: flat in the middle, a
/// half cosine over `⌊alpha (n − 1)/2⌋ + 1` samples at each end,
///
/// ```text
/// w[i] = ½ (1 + cos(π (2i / (alpha (n − 1)) − 1)))             i ≤ alpha (n − 1)/2
/// w[i] = 1                                                     in between
/// w[i] = w[n − 1 − i]                                          at the other end
/// ```
///
/// `alpha = 0` is the rectangular window, `alpha = 1` the symmetric Hann window. A
/// taper makes a record's ends meet smoothly when it is treated as one period of a
/// periodic signal (the DFT's view), so that lines not periodic in the record leak
/// like `1/k³` instead of `1/k` away from their bins (F. J. Harris, *Proc. IEEE* 66
/// (1978) 51, §V.E).
///
/// # Errors
/// [`DiagnosticsError::EmptyInput`] for `n = 0`, [`DiagnosticsError::Parameter`] for
/// `alpha` outside `[0, 1]`.
pub fn tukey(n: usize, alpha: f64) -> Result<Vec<f64>> {
    let alpha = check::in_range("alpha", alpha, 0.0..=1.0, "must be in [0, 1]")?;
    if n == 0 {
        return Err(DiagnosticsError::EmptyInput { name: "n" });
    }
    let m = (n - 1) as f64;
    let width = (alpha * m / 2.0).floor() as usize;
    let rise = |i: usize| {
        if alpha == 0.0 || n == 1 {
            1.0
        } else {
            0.5 * (1.0 + (core::f64::consts::PI * (2.0 * i as f64 / (alpha * m) - 1.0)).cos())
        }
    };
    Ok((0..n)
        .map(|i| {
            let j = i.min(n - 1 - i);
            if j <= width {
                rise(j)
            } else {
                1.0
            }
        })
        .collect())
}

/// A one-sided spectrum on the frequency grid `f[k] = k · frequency_step_hz`.
#[derive(Debug, Clone, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Spectrum {
    /// Bin spacing `fs / nfft` in Hz.
    pub frequency_step_hz: f64,
    /// Values per bin: amplitude (signal units) or PSD (units²/Hz) — see the
    /// function that produced it.
    pub values: Vec<f64>,
    /// Equivalent noise bandwidth of the window in bins, `N Σw²/(Σw)²`.
    pub noise_bandwidth_bins: f64,
}

impl Spectrum {
    /// Frequency of bin `k` in Hz.
    pub fn frequency(&self, k: usize) -> f64 {
        k as f64 * self.frequency_step_hz
    }

    /// All bin frequencies in Hz.
    pub fn frequencies(&self) -> Vec<f64> {
        (0..self.values.len()).map(|k| self.frequency(k)).collect()
    }

    /// Number of bins.
    pub fn len(&self) -> usize {
        self.values.len()
    }

    /// `true` if there is no bin.
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// Index range of the bins with `low_hz ≤ f ≤ high_hz` (possibly empty),
    /// clipped to the spectrum.
    pub fn bin_range(&self, low_hz: f64, high_hz: f64) -> core::ops::Range<usize> {
        if self.values.is_empty()
            || self.frequency_step_hz.is_nan()
            || self.frequency_step_hz <= 0.0
            || low_hz.is_nan()
            || high_hz.is_nan()
        {
            return 0..0;
        }
        let n = self.values.len();
        let lo = (low_hz / self.frequency_step_hz).ceil().max(0.0);
        let hi = (high_hz / self.frequency_step_hz).floor();
        if hi.is_nan() || hi < lo || lo >= n as f64 {
            return 0..0;
        }
        lo as usize..(hi as usize + 1).min(n)
    }

    /// Index of the bin nearest to `f_hz`, clipped to the spectrum.
    pub fn nearest_bin(&self, f_hz: f64) -> usize {
        let k = (f_hz / self.frequency_step_hz).round();
        if k.is_finite() && k > 0.0 {
            (k as usize).min(self.values.len().saturating_sub(1))
        } else {
            0
        }
    }
}

/// Settings of Welch's method; `Default` is SciPy's default.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct WelchConfig {
    /// Segment length (SciPy `nperseg`, default 256); reduced to the signal length
    /// if the signal is shorter, as SciPy does.
    pub segment_len: usize,
    /// Overlap in samples (`None`: half a segment, SciPy's default).
    pub overlap: Option<usize>,
    /// Window (default Hann).
    pub window: Window,
}

impl Default for WelchConfig {
    fn default() -> Self {
        Self {
            segment_len: 256,
            overlap: None,
            window: Window::Hann,
        }
    }
}

impl WelchConfig {
    /// Sets the segment length.
    pub fn with_segment_len(mut self, n: usize) -> Self {
        self.segment_len = n;
        self
    }
    /// Sets the overlap in samples.
    pub fn with_overlap(mut self, n: usize) -> Self {
        self.overlap = Some(n);
        self
    }
    /// Sets the window.
    pub fn with_window(mut self, w: Window) -> Self {
        self.window = w;
        self
    }
}

/// Reusable FFT plans and buffers for spectra of signals of repeated lengths.
pub struct SpectrumPlanner {
    envelope: EnvelopePlanner,
    window: (Window, Vec<f64>),
    buf: Vec<f64>,
}

impl Default for SpectrumPlanner {
    fn default() -> Self {
        Self::new()
    }
}

impl core::fmt::Debug for SpectrumPlanner {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("SpectrumPlanner")
            .field("buffer_len", &self.buf.len())
            .finish_non_exhaustive()
    }
}

impl SpectrumPlanner {
    /// A planner with no plan yet.
    pub fn new() -> Self {
        Self {
            envelope: EnvelopePlanner::new(),
            window: (Window::Rectangular, Vec::new()),
            buf: Vec::new(),
        }
    }

    /// The envelope planner used for envelope spectra (for reuse of its plans).
    pub fn envelope_planner(&mut self) -> &mut EnvelopePlanner {
        &mut self.envelope
    }

    fn window(&mut self, w: Window, n: usize) -> &[f64] {
        if self.window.0 != w || self.window.1.len() != n {
            self.window = (w, w.coefficients(n));
        }
        &self.window.1
    }

    /// DFT bins `0..=n/2` of `self.buf` (with the envelope planner's plans).
    fn fft_buf(&mut self) -> Result<&mut [Complex64]> {
        self.envelope.plans().forward_real(&self.buf)
    }

    /// Windowed one-sided amplitude spectrum of `self.buf` (scaling in the module docs).
    fn amplitude_of_buf(&mut self, fs: f64, window: Window) -> Result<Spectrum> {
        let n = self.buf.len();
        let (sum, sum2) = if window == Window::Rectangular {
            (n as f64, n as f64)
        } else {
            self.window(window, n);
            let w = &self.window.1;
            for (x, wi) in self.buf.iter_mut().zip(w) {
                *x *= wi;
            }
            w.iter().fold((0.0, 0.0), |(s, s2), v| (s + v, s2 + v * v))
        };
        let mut values: Vec<f64> = self
            .fft_buf()?
            .iter()
            .map(|c| 2.0 * magnitude(c.re, c.im) / sum)
            .collect();
        values[0] /= 2.0;
        if n.is_multiple_of(2) {
            values[n / 2] /= 2.0;
        }
        Ok(Spectrum {
            frequency_step_hz: fs / n as f64,
            values,
            noise_bandwidth_bins: n as f64 * sum2 / (sum * sum),
        })
    }

    /// One-sided amplitude spectrum of `x` sampled at `fs` Hz (module docs).
    ///
    /// # Errors
    /// [`DiagnosticsError::EmptyInput`], [`DiagnosticsError::NonFinite`],
    /// [`DiagnosticsError::Parameter`] for `fs`, and
    /// [`DiagnosticsError::Degenerate`] for a one-sample Hann/Hamming/Blackman
    /// window (its sum is zero).
    pub fn amplitude_spectrum(&mut self, x: &[f64], fs: f64, window: Window) -> Result<Spectrum> {
        check_signal("x", x)?;
        check::positive("fs", fs)?;
        self.check_window(window, x.len())?;
        self.buf.clear();
        self.buf.extend_from_slice(x);
        self.amplitude_of_buf(fs, window)
    }

    fn check_window(&mut self, window: Window, n: usize) -> Result<()> {
        if window == Window::Rectangular || self.window(window, n).iter().sum::<f64>() > 0.0 {
            Ok(())
        } else {
            Err(DiagnosticsError::Degenerate {
                name: "window",
                reason: "window coefficients sum to zero for this length",
            })
        }
    }

    fn envelope_like(&mut self, x: &[f64], fs: f64, window: Window, sq: bool) -> Result<Spectrum> {
        check_signal("x", x)?;
        check::positive("fs", fs)?;
        self.check_window(window, x.len())?;
        let env = self.envelope.magnitude(x, sq)?;
        let mean = env.iter().sum::<f64>() / env.len() as f64;
        self.buf.clear();
        self.buf.extend(env.iter().map(|v| v - mean));
        self.amplitude_of_buf(fs, window)
    }

    /// Amplitude spectrum of the envelope `|a|` of `x`, mean removed first.
    ///
    /// # Errors
    /// As [`SpectrumPlanner::amplitude_spectrum`].
    pub fn envelope_spectrum(&mut self, x: &[f64], fs: f64, window: Window) -> Result<Spectrum> {
        self.envelope_like(x, fs, window, false)
    }

    /// Amplitude spectrum of the squared envelope `|a|²` of `x`, mean removed first
    /// (the "squared envelope spectrum" of Randall & Antoni).
    ///
    /// # Errors
    /// As [`SpectrumPlanner::amplitude_spectrum`].
    pub fn squared_envelope_spectrum(
        &mut self,
        x: &[f64],
        fs: f64,
        window: Window,
    ) -> Result<Spectrum> {
        self.envelope_like(x, fs, window, true)
    }

    /// Welch power spectral density (`scipy.signal.welch` defaults with
    /// [`WelchConfig::default`]; module docs).
    ///
    /// # Errors
    /// [`DiagnosticsError::EmptyInput`], [`DiagnosticsError::NonFinite`],
    /// [`DiagnosticsError::Parameter`] for `fs`, a zero segment length or an overlap
    /// not below the segment length.
    pub fn welch(&mut self, x: &[f64], fs: f64, config: &WelchConfig) -> Result<Spectrum> {
        check_signal("x", x)?;
        check::positive("fs", fs)?;
        if config.segment_len == 0 {
            return Err(ParameterError::new("segment_len", 0.0, "must be at least 1").into());
        }
        let nseg = config.segment_len.min(x.len());
        let overlap = config.overlap.unwrap_or(nseg / 2);
        if overlap >= nseg {
            return Err(ParameterError::new(
                "overlap",
                overlap as f64,
                "must be below the segment length",
            )
            .into());
        }
        self.check_window(config.window, nseg)?;
        let w = self.window(config.window, nseg).to_vec();
        let sum2: f64 = w.iter().map(|v| v * v).sum();
        let step = nseg - overlap;
        let count = (x.len() - overlap) / step;
        let mut acc = vec![0.0; nseg / 2 + 1];
        for s in 0..count {
            let seg = &x[s * step..s * step + nseg];
            let mean = seg.iter().sum::<f64>() / nseg as f64;
            self.buf.clear();
            self.buf
                .extend(seg.iter().zip(&w).map(|(v, wi)| (v - mean) * wi));
            for (a, c) in acc.iter_mut().zip(self.fft_buf()?.iter()) {
                *a += c.norm_sqr();
            }
        }
        let scale = 1.0 / (fs * sum2 * count as f64);
        let last = acc.len() - 1;
        for (k, a) in acc.iter_mut().enumerate() {
            let double = k > 0 && !(nseg.is_multiple_of(2) && k == last);
            *a *= if double { 2.0 * scale } else { scale };
        }
        let sum: f64 = w.iter().sum();
        Ok(Spectrum {
            frequency_step_hz: fs / nseg as f64,
            values: acc,
            noise_bandwidth_bins: nseg as f64 * sum2 / (sum * sum),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Parseval (textbook): for white noise the Welch PSD integrates to the variance.
    #[test]
    fn welch_integrates_to_variance() {
        let mut state = 12345u64;
        let x: Vec<f64> = (0..20000)
            .map(|_| {
                state = state.wrapping_mul(6364136223846793005).wrapping_add(1);
                ((state >> 11) as f64 / (1u64 << 53) as f64) - 0.5
            })
            .collect();
        let fs = 100.0;
        let psd = SpectrumPlanner::new()
            .welch(&x, fs, &WelchConfig::default())
            .unwrap();
        let power: f64 = psd.values.iter().sum::<f64>() * psd.frequency_step_hz;
        // Variance of U(-1/2, 1/2) is 1/12; statistical spread ~1 %.
        assert!((power - 1.0 / 12.0).abs() < 0.05 / 12.0, "{power}");
    }

    /// A tone between bins with a rectangular window: DC and Nyquist undoubled.
    #[test]
    fn dc_and_nyquist_not_doubled() {
        let x = [1.0, -1.0, 1.0, -1.0]; // pure Nyquist tone, amplitude 1
        let s = SpectrumPlanner::new()
            .amplitude_spectrum(&x, 4.0, Window::Rectangular)
            .unwrap();
        assert_eq!(s.values, vec![0.0, 0.0, 1.0]);
        let s = SpectrumPlanner::new()
            .amplitude_spectrum(&[2.0; 5], 5.0, Window::Hann)
            .unwrap();
        assert!((s.values[0] - 2.0).abs() < 1e-12);
        assert!((s.noise_bandwidth_bins - 1.5).abs() < 1e-12);
    }

    #[test]
    fn bin_range_clips() {
        let s = Spectrum {
            frequency_step_hz: 1.0,
            values: vec![0.0; 11],
            noise_bandwidth_bins: 1.0,
        };
        assert_eq!(s.bin_range(2.5, 4.0), 3..5);
        assert_eq!(s.bin_range(9.5, 40.0), 10..11);
        assert_eq!(s.bin_range(20.0, 40.0), 0..0);
        assert_eq!(s.bin_range(f64::NAN, 4.0), 0..0);
    }
}
