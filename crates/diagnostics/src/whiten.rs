//! Cepstrum pre-whitening: deterministic lines removed, impulses kept.
//!
//! **Cepstrum pre-whitening** (CPW; P. Borghesani, P. Pennacchi, R. B. Randall,
//! N. Sawalhi, R. Ricci, "Application of cepstrum pre-whitening for the diagnosis of
//! bearing faults under variable speed conditions", *MSSP* 36 (2013) 370–384) sets
//! the real cepstrum `c = IFFT(ln|X|)` to zero, i.e. gives every bin unit magnitude
//! and keeps its phase:
//!
//! ```text
//! X = FFT(x)  (N points, no padding),     x_w = Re IFFT( X / |X| ).
//! ```
//!
//! Discrete lines (shaft harmonics, gear mesh, mains) and the resonances' spectral
//! shape are flattened together, while the phase alignment that makes a train of
//! impacts impulsive is kept, so the envelope of `x_w` shows the impacts without a
//! band choice. `x_w` is dimensionless; by Parseval its RMS is `1/√N` when no bin is
//! zeroed.
//!
//! **Lifter variant** ([`WhitenPlanner::lifter_into`]): keep the quefrencies up to
//! `Q = ⌊max_quefrency_s · fs⌋` samples of the real cepstrum, i.e. the smooth
//! spectral envelope (resonances), and remove the rest (the fine structure: lines
//! and their rahmonics):
//!
//! ```text
//! L = ln max(|X|, ε M),   c = IFFT(L),   ĉ[q] = c[q] if min(q, N − q) ≤ Q else 0,
//! S = Re FFT(ĉ),          x_l = Re IFFT( X / |X| · exp(S) ).
//! ```
//!
//! `Q = 0` keeps only `c[0] = mean(L)`: CPW scaled by the geometric mean of `|X|`;
//! `2Q + 1 ≥ N` keeps everything and returns `x` (up to rounding).
//!
//! **Zero bins (the epsilon rule).** A bin with `|X[k]| ≤ ε M`, `M = max_k |X[k]|`,
//! `ε =` [`WHITEN_EPSILON`] `= 1e-12` (−240 dB), carries no usable phase (it is
//! rounding noise, e.g. the DC bin of a zero-mean record or the empty bins of a pure
//! tone): it is set to zero in the output spectrum, not to unit magnitude, and its
//! log-magnitude is taken as `ln(ε M)` in the lifter. An all-zero `x` (`M = 0`) is an
//! error.
//!
//! **Finite records.** A line that is not periodic in the record (a shaft harmonic
//! of a measured signal, almost always) leaks into every bin; where its leakage
//! exceeds the noise, `X/|X|` gives the bins the phase of the jump between the last
//! and the first sample, and `x_w` bursts at both ends. Taper the record first, as
//! [`crate::diagnosis::Prewhitening::Cepstrum`] does ([`crate::spectrum::tukey`]).
//!
//! The FFTs are the crate's complex plans (any length, Good–Thomas + Bluestein for a
//! large prime factor). Golden vectors from NumPy (`tests/data/make_whiten_golden.py`)
//! agree to `1e-12` of the largest output sample.
//!
//! ```
//! use diagnostics::whiten::WhitenPlanner;
//! # fn main() -> Result<(), diagnostics::DiagnosticsError> {
//! // A tone on bin 5 of 64 points: its spectrum has two bins, both set to magnitude 1.
//! let n = 64;
//! let x: Vec<f64> = (0..n)
//!     .map(|i| 3.0 * (2.0 * std::f64::consts::PI * 5.0 * i as f64 / n as f64).cos())
//!     .collect();
//! let xw = WhitenPlanner::new().whiten(&x)?;
//! for (i, v) in xw.iter().enumerate() {
//!     let want = 2.0 / n as f64 * (2.0 * std::f64::consts::PI * 5.0 * i as f64 / n as f64).cos();
//!     assert!((v - want).abs() < 1e-15);
//! }
//! # Ok(())
//! # }
//! ```

use bearing_kinematics::check::{non_negative, positive};
use num_complex::Complex64;

use crate::error::{check_signal, DiagnosticsError, Result, OVERFLOW};
use crate::fft::Plans;

/// Relative magnitude below which a bin counts as zero (module docs).
pub const WHITEN_EPSILON: f64 = 1e-12;

/// Reusable FFT plans and buffers for pre-whitening signals of repeated lengths.
pub struct WhitenPlanner {
    plans: Plans,
    spectrum: Vec<Complex64>,
    cepstrum: Vec<Complex64>,
}

impl Default for WhitenPlanner {
    fn default() -> Self {
        Self::new()
    }
}

impl core::fmt::Debug for WhitenPlanner {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("WhitenPlanner")
            .field("buffer_len", &self.spectrum.len())
            .finish_non_exhaustive()
    }
}

impl WhitenPlanner {
    /// A planner with no plan yet.
    pub fn new() -> Self {
        Self {
            plans: Plans::new(),
            spectrum: Vec::new(),
            cepstrum: Vec::new(),
        }
    }

    /// `X = FFT(x)` into `self.spectrum`; returns the zero threshold `ε M`.
    fn transform(&mut self, x: &[f64], out: &[f64]) -> Result<f64> {
        check_signal("x", x)?;
        if out.len() != x.len() {
            return Err(DiagnosticsError::LengthMismatch {
                name: "out",
                len: out.len(),
                expected: x.len(),
            });
        }
        self.spectrum.clear();
        self.spectrum
            .extend(x.iter().map(|&v| Complex64::new(v, 0.0)));
        self.plans.forward_inplace(&mut self.spectrum);
        let max = self.spectrum.iter().fold(0.0f64, |m, c| m.max(c.norm()));
        if max == 0.0 {
            return Err(DiagnosticsError::Degenerate {
                name: "x",
                reason: "all samples are zero: there is no spectrum to whiten",
            });
        }
        if !max.is_finite() {
            return Err(OVERFLOW);
        }
        Ok(WHITEN_EPSILON * max)
    }

    /// `out = Re IFFT(Y)` for `Y = self.spectrum` (destroyed).
    fn inverse_into(&mut self, out: &mut [f64]) -> Result<()> {
        self.plans.inverse_inplace(&mut self.spectrum);
        let scale = 1.0 / out.len() as f64;
        for (o, c) in out.iter_mut().zip(&self.spectrum) {
            *o = c.re * scale;
        }
        if out.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(OVERFLOW)
        }
    }

    /// Writes the cepstrum pre-whitened `x`, `Re IFFT(X/|X|)`, into `out`.
    ///
    /// # Errors
    /// [`DiagnosticsError::EmptyInput`] / [`DiagnosticsError::NonFinite`] for bad
    /// `x`, [`DiagnosticsError::LengthMismatch`] if `out.len() != x.len()`,
    /// [`DiagnosticsError::Degenerate`] for an all-zero `x` or one so large that
    /// its spectrum or the output overflows.
    pub fn whiten_into(&mut self, x: &[f64], out: &mut [f64]) -> Result<()> {
        let threshold = self.transform(x, out)?;
        for c in self.spectrum.iter_mut() {
            let m = c.norm();
            *c = if m > threshold {
                *c / m
            } else {
                Complex64::default()
            };
        }
        self.inverse_into(out)
    }

    /// Allocating form of [`WhitenPlanner::whiten_into`].
    ///
    /// # Errors
    /// As [`WhitenPlanner::whiten_into`].
    pub fn whiten(&mut self, x: &[f64]) -> Result<Vec<f64>> {
        let mut out = vec![0.0; x.len()];
        self.whiten_into(x, &mut out)?;
        Ok(out)
    }

    /// Writes the liftered whitening of `x` sampled at `fs` Hz into `out`: the
    /// spectral envelope up to quefrency `max_quefrency_s` (seconds) is kept, the
    /// fine structure removed (module docs).
    ///
    /// # Errors
    /// As [`WhitenPlanner::whiten_into`], and [`DiagnosticsError::Parameter`] for a
    /// non-positive `fs` or a negative or non-finite `max_quefrency_s`.
    pub fn lifter_into(
        &mut self,
        x: &[f64],
        fs: f64,
        max_quefrency_s: f64,
        out: &mut [f64],
    ) -> Result<()> {
        let fs = positive("fs", fs)?;
        let q_max = (non_negative("max_quefrency_s", max_quefrency_s)? * fs).floor() as usize;
        let threshold = self.transform(x, out)?;
        let n = x.len();
        self.cepstrum.clear();
        self.cepstrum.extend(
            self.spectrum
                .iter()
                .map(|c| Complex64::new(c.norm().max(threshold).ln(), 0.0)),
        );
        self.plans.inverse_inplace(&mut self.cepstrum);
        let scale = 1.0 / n as f64;
        for (q, c) in self.cepstrum.iter_mut().enumerate() {
            *c = if q.min(n - q) <= q_max {
                *c * scale
            } else {
                Complex64::default()
            };
        }
        self.plans.forward_inplace(&mut self.cepstrum);
        for (c, s) in self.spectrum.iter_mut().zip(&self.cepstrum) {
            let m = c.norm();
            *c = if m > threshold {
                *c / m * s.re.exp()
            } else {
                Complex64::default()
            };
        }
        self.inverse_into(out)
    }

    /// Allocating form of [`WhitenPlanner::lifter_into`].
    ///
    /// # Errors
    /// As [`WhitenPlanner::lifter_into`].
    pub fn lifter(&mut self, x: &[f64], fs: f64, max_quefrency_s: f64) -> Result<Vec<f64>> {
        let mut out = vec![0.0; x.len()];
        self.lifter_into(x, fs, max_quefrency_s, &mut out)?;
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Closed forms: a constant whitens to `sign/N` (one bin), an impulse is its
    /// own whitening (flat spectrum), a pure tone keeps only its two bins.
    #[test]
    fn closed_forms_and_zero_bins() {
        let mut p = WhitenPlanner::new();
        let y = p.whiten(&[-2.5; 10]).unwrap();
        assert!(y.iter().all(|v| (v + 0.1).abs() < 1e-16), "{y:?}");
        let mut d = vec![0.0; 9];
        d[0] = 4.0;
        let y = p.whiten(&d).unwrap();
        assert!((y[0] - 1.0).abs() < 1e-15 && y[1..].iter().all(|v| v.abs() < 1e-15));
        assert!(matches!(
            p.whiten(&[0.0; 8]),
            Err(DiagnosticsError::Degenerate { name: "x", .. })
        ));
        assert!(p.whiten(&[]).is_err());
        assert!(p.whiten(&[1.0, f64::NAN]).is_err());
        assert!(p.whiten_into(&[1.0, 2.0], &mut [0.0; 3]).is_err());
        let huge = [1e308, 1e308, 1e308, -1e308];
        assert_eq!(p.whiten(&huge), Err(OVERFLOW));
        assert_eq!(p.lifter(&huge, 1.0, 1.0), Err(OVERFLOW));
    }

    /// The lifter's limits: `Q = 0` is CPW times the geometric mean of `|X|`; a
    /// lifter that keeps every quefrency returns `x`.
    #[test]
    fn lifter_limits() {
        let x: Vec<f64> = (0..50)
            .map(|i| ((i * 37 % 11) as f64 - 5.0) + 0.3 * i as f64)
            .collect();
        let mut p = WhitenPlanner::new();
        let y = p.lifter(&x, 1.0, 100.0).unwrap();
        assert!(x.iter().zip(&y).all(|(a, b)| (a - b).abs() < 1e-12));
        let cpw = p.whiten(&x).unwrap();
        let mut spec: Vec<Complex64> = x.iter().map(|&v| Complex64::new(v, 0.0)).collect();
        Plans::new().forward_inplace(&mut spec);
        let gm = (spec.iter().map(|c| c.norm().ln()).sum::<f64>() / 50.0).exp();
        let y = p.lifter(&x, 1.0, 0.0).unwrap();
        assert!(cpw
            .iter()
            .zip(&y)
            .all(|(a, b)| (a * gm - b).abs() < 1e-12 * gm));
        assert!(p.lifter(&x, 0.0, 1.0).is_err());
        assert!(p.lifter(&x, 1.0, -1.0).is_err());
    }
}
