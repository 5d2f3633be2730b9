//! Time-domain condition indicators.
//!
//! With `N` samples, mean `μ` and central moments `m_k = (1/N) Σ (x − μ)^k`
//! (population, i.e. biased, estimates as `scipy.stats` with `bias=True`):
//!
//! ```text
//! RMS          = √((1/N) Σ x²)          (about zero, not about the mean)
//! peak         = max |x|
//! peak-to-peak = max x − min x
//! crest factor = peak / RMS
//! skewness     = m3 / m2^{3/2}
//! kurtosis     = m4 / m2²               (non-excess: 3 for a Gaussian signal)
//! ```
//!
//! Impulsive bearing faults raise the kurtosis and crest factor well above their
//! Gaussian values (3 and about 3–4).
//!
//! ```
//! use diagnostics::indicators::Indicators;
//! # fn main() -> Result<(), diagnostics::DiagnosticsError> {
//! let i = Indicators::compute(&[1.0, -1.0, 1.0, -1.0])?;
//! assert_eq!((i.rms, i.peak, i.crest_factor, i.kurtosis), (1.0, 1.0, 1.0, 1.0));
//! # Ok(())
//! # }
//! ```

use crate::error::{check_signal, DiagnosticsError, Result};

/// All indicators of one signal.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Indicators {
    /// Mean.
    pub mean: f64,
    /// Root mean square (about zero).
    pub rms: f64,
    /// Largest absolute value.
    pub peak: f64,
    /// Maximum minus minimum.
    pub peak_to_peak: f64,
    /// Peak over RMS.
    pub crest_factor: f64,
    /// Skewness `m3 / m2^{3/2}`.
    pub skewness: f64,
    /// Non-excess kurtosis `m4 / m2²` (Gaussian: 3).
    pub kurtosis: f64,
}

impl Indicators {
    /// Computes every indicator in two passes.
    ///
    /// # Errors
    /// [`DiagnosticsError::EmptyInput`], [`DiagnosticsError::NonFinite`], and
    /// [`DiagnosticsError::Degenerate`] for a constant signal (zero variance: the
    /// moment ratios are undefined) or values so large that `x⁴` overflows.
    pub fn compute(x: &[f64]) -> Result<Self> {
        check_signal("x", x)?;
        let n = x.len() as f64;
        let mean = x.iter().sum::<f64>() / n;
        let (mut s2, mut m2, mut m3, mut m4) = (0.0, 0.0, 0.0, 0.0);
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for &v in x {
            s2 += v * v;
            let d = v - mean;
            let d2 = d * d;
            m2 += d2;
            m3 += d2 * d;
            m4 += d2 * d2;
            lo = lo.min(v);
            hi = hi.max(v);
        }
        let (m2, m3, m4) = (m2 / n, m3 / n, m4 / n);
        if m2.partial_cmp(&0.0) != Some(core::cmp::Ordering::Greater) {
            return Err(DiagnosticsError::Degenerate {
                name: "x",
                reason: "constant signal (zero variance)",
            });
        }
        if !(s2.is_finite() && m4.is_finite()) {
            return Err(DiagnosticsError::Degenerate {
                name: "x",
                reason: "moments overflow (values too large)",
            });
        }
        let rms = (s2 / n).sqrt();
        let peak = lo.abs().max(hi.abs());
        Ok(Self {
            mean,
            rms,
            peak,
            peak_to_peak: hi - lo,
            crest_factor: peak / rms,
            skewness: m3 / m2.powf(1.5),
            kurtosis: m4 / (m2 * m2),
        })
    }
}

/// Root mean square `√(Σx²/N)`.
///
/// # Errors
/// [`DiagnosticsError::EmptyInput`], [`DiagnosticsError::NonFinite`].
pub fn rms(x: &[f64]) -> Result<f64> {
    check_signal("x", x)?;
    Ok((x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt())
}

/// Largest absolute value.
///
/// # Errors
/// [`DiagnosticsError::EmptyInput`], [`DiagnosticsError::NonFinite`].
pub fn peak(x: &[f64]) -> Result<f64> {
    check_signal("x", x)?;
    Ok(x.iter().fold(0.0, |m: f64, v| m.max(v.abs())))
}

/// Maximum minus minimum.
///
/// # Errors
/// [`DiagnosticsError::EmptyInput`], [`DiagnosticsError::NonFinite`].
pub fn peak_to_peak(x: &[f64]) -> Result<f64> {
    check_signal("x", x)?;
    let (lo, hi) = x
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| {
            (l.min(v), h.max(v))
        });
    Ok(hi - lo)
}

/// Crest factor `peak / RMS`.
///
/// # Errors
/// As [`Indicators::compute`].
pub fn crest_factor(x: &[f64]) -> Result<f64> {
    Indicators::compute(x).map(|i| i.crest_factor)
}

/// Non-excess kurtosis `m4 / m2²` (3 for a Gaussian).
///
/// # Errors
/// As [`Indicators::compute`].
pub fn kurtosis(x: &[f64]) -> Result<f64> {
    Indicators::compute(x).map(|i| i.kurtosis)
}

/// Skewness `m3 / m2^{3/2}`.
///
/// # Errors
/// As [`Indicators::compute`].
pub fn skewness(x: &[f64]) -> Result<f64> {
    Indicators::compute(x).map(|i| i.skewness)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Closed forms for a sampled sine over whole periods: RMS = A/√2,
    /// crest = √2, kurtosis = 3/2, skewness = 0.
    #[test]
    fn sine_closed_form() {
        let x: Vec<f64> = (0..1000)
            .map(|i| 2.0 * (2.0 * core::f64::consts::PI * i as f64 / 100.0).sin())
            .collect();
        let i = Indicators::compute(&x).unwrap();
        assert!((i.rms - 2.0 / 2f64.sqrt()).abs() < 1e-12);
        assert!((i.crest_factor - 2f64.sqrt()).abs() < 1e-12);
        assert!((i.kurtosis - 1.5).abs() < 1e-12);
        assert!(i.skewness.abs() < 1e-12);
        assert!((i.peak_to_peak - 4.0).abs() < 1e-12);
    }

    /// scipy.stats.skew([0, 0, 0, 1]) = 1.1547005383792515,
    /// scipy.stats.kurtosis([0, 0, 0, 1], fisher=False) = 2.3333333333333335.
    #[test]
    fn matches_scipy_stats() {
        let i = Indicators::compute(&[0.0, 0.0, 0.0, 1.0]).unwrap();
        assert!((i.skewness - 1.1547005383792515).abs() < 1e-14);
        assert!((i.kurtosis - 2.3333333333333335).abs() < 1e-14);
    }

    #[test]
    fn degenerate_inputs() {
        assert!(Indicators::compute(&[]).is_err());
        assert!(Indicators::compute(&[1.0, 1.0]).is_err());
        assert!(kurtosis(&[1.0, f64::NAN]).is_err());
        assert_eq!(rms(&[3.0, 4.0]).unwrap(), (12.5f64).sqrt());
    }
}
