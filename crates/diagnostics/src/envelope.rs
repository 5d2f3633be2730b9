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
//! Since `Re a = x` exactly (up to rounding), only `Im a` is transformed:
//! `Im a = IFFT(−i sgn(k) X)`, the inverse of a Hermitian spectrum, so the planner
//! runs one forward and one inverse *real* transform (realfft for even lengths; for
//! odd lengths a prime-factor real transform, see the crate's FFT notes) instead of
//! two complex ones, and returns `x` itself as the real part.
//!
//! [`EnvelopePlanner`] keeps the FFT plans and the work buffers: repeated calls on signals of the same length neither re-plan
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
}

impl Default for EnvelopePlanner {
    fn default() -> Self {
        Self::new()
    }
}

impl core::fmt::Debug for EnvelopePlanner {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("EnvelopePlanner").finish_non_exhaustive()
    }
}

impl EnvelopePlanner {
    /// A planner with no plan yet; plans are made on first use of each length.
    pub fn new() -> Self {
        Self {
            plans: Plans::new(),
        }
    }

    /// The FFT plans, shared with the spectrum planner that owns this one.
    pub(crate) fn plans(&mut self) -> &mut Plans {
        &mut self.plans
    }

    /// Checks `x` and `out_len`, and returns the discrete Hilbert transform of `x`
    /// (`Im a`, in a buffer of the plans).
    ///
    /// `a = IFFT(X h)` splits into `Re a = x` and `Im a = IFFT(−i sgn(k) X)`, the
    /// inverse of a Hermitian spectrum: a forward real transform and an inverse
    /// real transform, half the work of two complex transforms.
    fn hilbert_of(&mut self, x: &[f64], out_len: usize) -> Result<&mut [f64]> {
        check_signal("x", x)?;
        let n = x.len();
        if out_len != n {
            return Err(DiagnosticsError::LengthMismatch {
                name: "out",
                len: out_len,
                expected: n,
            });
        }
        let half = self.plans.forward_real(x)?;
        // −i sgn(k) X[k] / n: zero at DC and (even n) Nyquist, where h = 1.
        let scale = 1.0 / n as f64;
        for c in half.iter_mut() {
            *c = Complex64::new(c.im * scale, -c.re * scale);
        }
        half[0] = Complex64::default();
        if n.is_multiple_of(2) {
            half[n / 2] = Complex64::default();
        }
        self.plans.inverse_real(n)
    }

    /// Writes the analytic signal of `x` into `out` (same length).
    ///
    /// # Errors
    /// [`DiagnosticsError::EmptyInput`], [`DiagnosticsError::NonFinite`] for bad
    /// `x`; [`DiagnosticsError::LengthMismatch`] if `out.len() != x.len()`.
    pub fn analytic_signal_into(&mut self, x: &[f64], out: &mut [Complex64]) -> Result<()> {
        let hilbert = self.hilbert_of(x, out.len())?;
        for ((o, &re), &im) in out.iter_mut().zip(x).zip(hilbert.iter()) {
            *o = Complex64::new(re, im);
        }
        Ok(())
    }

    /// `|a|` or `|a|²` of `x`, in a buffer of the plans.
    pub(crate) fn magnitude(&mut self, x: &[f64], squared: bool) -> Result<&mut [f64]> {
        let a = self.hilbert_of(x, x.len())?;
        for (v, &re) in a.iter_mut().zip(x) {
            let im = *v;
            *v = if squared {
                re * re + im * im
            } else {
                magnitude(re, im)
            };
        }
        Ok(a)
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
        out.copy_from_slice(self.magnitude(x, squared)?);
        Ok(())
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

/// `|re + i im|` as `√(re² + im²)` (within an ulp of `hypot`, and several times
/// faster), falling back on `hypot` where the sum of squares overflows or is not a
/// normal number.
#[inline]
pub(crate) fn magnitude(re: f64, im: f64) -> f64 {
    let s = re * re + im * im;
    if s.is_normal() {
        s.sqrt()
    } else {
        re.hypot(im)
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

    /// The fast magnitude against `hypot`, including where the squares overflow
    /// or underflow.
    #[test]
    fn magnitude_is_hypot() {
        for (re, im) in [
            (3.0, 4.0),
            (-1e-3, 2.5),
            (0.0, 0.0),
            (1e200, 1e200),
            (-3e-170, 4e-170),
            (f64::MIN_POSITIVE, 0.0),
        ] {
            let h = f64::hypot(re, im);
            assert!(
                (magnitude(re, im) - h).abs() <= 2.0 * f64::EPSILON * h,
                "{re} {im}"
            );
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
