//! Analytic signal by FFT, envelope and squared envelope.
//!
//! The analytic signal is computed exactly as `scipy.signal.hilbert(x)` (with
//! `N = len(x)`, no padding):
//!
//! ```text
//! X = FFT(x),   a = IFFT(X · h),
//! h[0] = 1;  h[k] = 2 for 1 ≤ k < N/2;  h[N/2] = 1 if N is even;  h[k] = 0 otherwise,
//! ```
//!
//! so that `Re a = x` and `Im a` is the discrete Hilbert transform of `x`. The
//! envelope is `|a|` and the squared envelope `|a|²` (same units as `x`, resp.
//! squared). Because the FFT treats `x` as periodic, the envelope shows an edge
//! effect where the signal's end does not join its beginning.
//!
//! [`EnvelopePlanner`] keeps the FFT plans (realfft for the forward transform of even
//! lengths, rustfft complex transforms otherwise — with a Good–Thomas + Bluestein
//! plan for lengths with one prime factor above 1000) and
//! the work buffers: repeated calls on signals of the same length neither re-plan
//! nor allocate. The `*_into` methods writing into caller buffers are the primary
//! API; `analytic_signal`, `envelope` and `squared_envelope` allocate their result.
//!
//! ```
//! use diagnostics::envelope::EnvelopePlanner;
//! # fn main() -> Result<(), diagnostics::DiagnosticsError> {
//! // AM tone: (1 + 0.5 cos 2π 5 t) cos 2π 200 t, sampled at 2 kHz for 1 s.
//! let fs = 2000.0;
//! let x: Vec<f64> = (0..2000)
//!     .map(|i| {
//!         let t = i as f64 / fs;
//!         (1.0 + 0.5 * (2.0 * std::f64::consts::PI * 5.0 * t).cos())
//!             * (2.0 * std::f64::consts::PI * 200.0 * t).cos()
//!     })
//!     .collect();
//! let mut planner = EnvelopePlanner::new();
//! let mut env = vec![0.0; x.len()];
//! planner.envelope_into(&x, &mut env)?;
//! assert!((env[0] - 1.5).abs() < 1e-9); // 1 + 0.5 at t = 0
//! # Ok(())
//! # }
//! ```

use num_complex::Complex64;

use crate::error::{check_signal, DiagnosticsError, Result};
use crate::fft::Plans;

/// Reusable FFT plans and buffers for the analytic signal (SciPy's `hilbert`).
pub struct EnvelopePlanner {
    plans: Plans,
    input: Vec<f64>,
    half: Vec<Complex64>,
    analytic: Vec<Complex64>,
}

impl Default for EnvelopePlanner {
    fn default() -> Self {
        Self::new()
    }
}

impl core::fmt::Debug for EnvelopePlanner {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("EnvelopePlanner")
            .field("buffer_len", &self.input.len())
            .finish_non_exhaustive()
    }
}

impl EnvelopePlanner {
    /// A planner with no plan yet; plans are made on first use of each length.
    pub fn new() -> Self {
        Self {
            plans: Plans::new(),
            input: Vec::new(),
            half: Vec::new(),
            analytic: Vec::new(),
        }
    }

    /// Writes the analytic signal of `x` into `out` (same length).
    ///
    /// # Errors
    /// [`DiagnosticsError::EmptyInput`], [`DiagnosticsError::NonFinite`] for bad
    /// `x`; [`DiagnosticsError::LengthMismatch`] if `out.len() != x.len()`.
    pub fn analytic_signal_into(&mut self, x: &[f64], out: &mut [Complex64]) -> Result<()> {
        check_signal("x", x)?;
        let n = x.len();
        if out.len() != n {
            return Err(DiagnosticsError::LengthMismatch {
                name: "out",
                len: out.len(),
                expected: n,
            });
        }
        let scale = 1.0 / n as f64;
        let doubled_end = n.div_ceil(2); // bins 1..doubled_end get weight 2
        if n % 2 == 1 {
            // Odd length: no real-FFT saving exists, transform in place in `out`.
            for (o, &v) in out.iter_mut().zip(x) {
                *o = Complex64::new(v, 0.0);
            }
            self.plans.forward_inplace(out);
            out[0] *= scale;
            for o in out[1..doubled_end].iter_mut() {
                *o *= 2.0 * scale;
            }
        } else {
            self.input.clear();
            self.input.extend_from_slice(x);
            self.plans.forward_real(&mut self.input, &mut self.half)?;
            out[0] = self.half[0] * scale;
            for (o, h) in out[1..doubled_end].iter_mut().zip(&self.half[1..]) {
                *o = h * (2.0 * scale);
            }
        }
        for v in out[doubled_end..].iter_mut() {
            *v = Complex64::default();
        }
        if n % 2 == 0 {
            out[n / 2] = self.half[n / 2] * scale;
        }
        self.plans.inverse_inplace(out);
        Ok(())
    }

    /// Allocating form of [`EnvelopePlanner::analytic_signal_into`].
    ///
    /// # Errors
    /// As [`EnvelopePlanner::analytic_signal_into`].
    pub fn analytic_signal(&mut self, x: &[f64]) -> Result<Vec<Complex64>> {
        let mut out = vec![Complex64::default(); x.len()];
        self.analytic_signal_into(x, &mut out)?;
        Ok(out)
    }

    fn magnitude_into(&mut self, x: &[f64], out: &mut [f64], squared: bool) -> Result<()> {
        if out.len() != x.len() {
            return Err(DiagnosticsError::LengthMismatch {
                name: "out",
                len: out.len(),
                expected: x.len(),
            });
        }
        let mut analytic = core::mem::take(&mut self.analytic);
        analytic.resize(x.len(), Complex64::default());
        let r = self.analytic_signal_into(x, &mut analytic);
        if r.is_ok() {
            for (o, a) in out.iter_mut().zip(&analytic) {
                *o = if squared { a.norm_sqr() } else { a.norm() };
            }
        }
        self.analytic = analytic;
        r
    }

    /// Writes the envelope `|a|` of `x` into `out`.
    ///
    /// # Errors
    /// As [`EnvelopePlanner::analytic_signal_into`].
    pub fn envelope_into(&mut self, x: &[f64], out: &mut [f64]) -> Result<()> {
        self.magnitude_into(x, out, false)
    }

    /// Writes the squared envelope `|a|²` of `x` into `out`.
    ///
    /// # Errors
    /// As [`EnvelopePlanner::analytic_signal_into`].
    pub fn squared_envelope_into(&mut self, x: &[f64], out: &mut [f64]) -> Result<()> {
        self.magnitude_into(x, out, true)
    }

    /// Allocating form of [`EnvelopePlanner::envelope_into`].
    ///
    /// # Errors
    /// As [`EnvelopePlanner::analytic_signal_into`].
    pub fn envelope(&mut self, x: &[f64]) -> Result<Vec<f64>> {
        let mut out = vec![0.0; x.len()];
        self.envelope_into(x, &mut out)?;
        Ok(out)
    }

    /// Allocating form of [`EnvelopePlanner::squared_envelope_into`].
    ///
    /// # Errors
    /// As [`EnvelopePlanner::analytic_signal_into`].
    pub fn squared_envelope(&mut self, x: &[f64]) -> Result<Vec<f64>> {
        let mut out = vec![0.0; x.len()];
        self.squared_envelope_into(x, &mut out)?;
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The Hilbert transform of cos is sin for a tone on an exact bin (textbook).
    #[test]
    fn cosine_to_sine() {
        for n in [64usize, 65] {
            let k = 5.0;
            let x: Vec<f64> = (0..n)
                .map(|i| (2.0 * core::f64::consts::PI * k * i as f64 / n as f64).cos())
                .collect();
            let a = EnvelopePlanner::new().analytic_signal(&x).unwrap();
            for (i, v) in a.iter().enumerate() {
                let s = (2.0 * core::f64::consts::PI * k * i as f64 / n as f64).sin();
                assert!((v.re - x[i]).abs() < 1e-12 && (v.im - s).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn errors_and_tiny_lengths() {
        let mut p = EnvelopePlanner::new();
        assert!(p.envelope(&[]).is_err());
        assert!(p.envelope(&[1.0, f64::NAN]).is_err());
        assert_eq!(p.envelope(&[-2.0]).unwrap(), vec![2.0]);
        let mut out = vec![0.0; 3];
        assert!(p.envelope_into(&[1.0, 2.0], &mut out).is_err());
    }
}
