//! The accelerometer's band limit: a causal Butterworth filter of the diagnostics crate.
//!
//! A piezoelectric accelerometer with its conditioning amplifier passes a band
//! `[f_lo, f_hi]` (a high-pass from the charge amplifier, a low-pass from the mounted
//! resonance and the amplifier); [`SensorBand`] models it as an order-`N` Butterworth
//! filter ([`diagnostics::filter::butter`], SciPy's design) run **forwards only**
//! ([`diagnostics::filter::sosfilt`], zero initial state), as an analogue sensor is
//! causal: `|H(f)|² = 1 / (1 + (tan(πf/fs)/tan(πf_hi/fs))^{2N})` for the low-pass, and
//! the band-pass and high-pass alike; −3.01 dB at each edge.

use diagnostics::filter::{butter, sosfilt, BandType};

use crate::Error;

/// Largest accepted order (the band-pass has twice as many poles).
const MAX_SENSOR_ORDER: usize = 8;

/// The sensor's pass band: low and/or high edge in Hz and the Butterworth order.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SensorBand {
    low_hz: Option<f64>,
    high_hz: Option<f64>,
    order: usize,
}

fn edge(name: &'static str, f: f64) -> Result<f64, Error> {
    if f.is_finite() && f > 0.0 {
        Ok(f)
    } else {
        Err(
            bearing_kinematics::ParameterError::new(name, f, "must be a finite frequency > 0 Hz")
                .into(),
        )
    }
}

impl SensorBand {
    /// A low-pass sensor with −3 dB edge `high_hz` (Hz), order 2.
    ///
    /// # Errors
    /// [`Error::Parameter`] (`sensor_high_hz`) unless finite and positive.
    pub fn lowpass(high_hz: f64) -> Result<Self, Error> {
        Ok(Self {
            low_hz: None,
            high_hz: Some(edge("sensor_high_hz", high_hz)?),
            order: 2,
        })
    }

    /// A band-pass sensor between `low_hz` and `high_hz` (Hz), order 2.
    ///
    /// # Errors
    /// [`Error::Parameter`] (`sensor_low_hz`, `sensor_high_hz`) unless both are finite
    /// and positive, [`Error::SensorBandOrder`] unless increasing.
    pub fn bandpass(low_hz: f64, high_hz: f64) -> Result<Self, Error> {
        let lo = edge("sensor_low_hz", low_hz)?;
        let hi = edge("sensor_high_hz", high_hz)?;
        if hi <= lo {
            return Err(Error::SensorBandOrder {
                low_hz: lo,
                high_hz: hi,
            });
        }
        Ok(Self {
            low_hz: Some(lo),
            high_hz: Some(hi),
            order: 2,
        })
    }

    /// Sets the Butterworth order `N` (1..=8).
    ///
    /// # Errors
    /// [`Error::SensorOrder`] outside 1..=8.
    pub fn with_order(mut self, order: usize) -> Result<Self, Error> {
        if order == 0 || order > MAX_SENSOR_ORDER {
            return Err(Error::SensorOrder {
                order,
                max: MAX_SENSOR_ORDER,
            });
        }
        self.order = order;
        Ok(self)
    }

    /// Low edge, Hz (`None`: a low-pass).
    pub fn low_hz(&self) -> Option<f64> {
        self.low_hz
    }
    /// High edge, Hz.
    pub fn high_hz(&self) -> Option<f64> {
        self.high_hz
    }
    /// Butterworth order.
    pub fn order(&self) -> usize {
        self.order
    }

    /// Filters `x` sampled at `fs` Hz (causal, zero initial state).
    ///
    /// # Errors
    /// [`Error::AboveNyquist`] if an edge is not below `fs/2`,
    /// and the filter's own errors for bad samples.
    pub fn apply(&self, x: &[f64], fs: f64) -> Result<Vec<f64>, Error> {
        for (name, f) in [
            ("sensor_low_hz", self.low_hz),
            ("sensor_high_hz", self.high_hz),
        ] {
            if let Some(f) = f.filter(|f| *f >= fs / 2.0) {
                return Err(Error::AboveNyquist {
                    name,
                    frequency_hz: f,
                    nyquist_hz: fs / 2.0,
                });
            }
        }
        let band = match (self.low_hz, self.high_hz) {
            (Some(lo), Some(hi)) => BandType::Bandpass(lo, hi),
            (None, Some(hi)) => BandType::Lowpass(hi),
            (Some(lo), None) => BandType::Highpass(lo),
            (None, None) => return Ok(x.to_vec()),
        };
        let sos = butter(self.order, band, fs)?;
        let mut y = x.to_vec();
        sosfilt(&sos, &mut y, None)?;
        Ok(y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A tone at the −3 dB edge leaves the causal filter with gain 1/√2 (after the
    /// start transient).
    #[test]
    fn gain_at_the_edge_is_minus_3_db() {
        let fs = 12_000.0;
        let f = 3000.0;
        let x: Vec<f64> = (0..24_000)
            .map(|k| (2.0 * std::f64::consts::PI * f * k as f64 / fs).sin())
            .collect();
        let y = SensorBand::lowpass(f).unwrap().apply(&x, fs).unwrap();
        let tail = &y[12_000..];
        let rms = diagnostics::indicators::rms(tail).unwrap();
        assert!((rms - 0.5f64.sqrt() / 2f64.sqrt()).abs() < 1e-3, "{rms}");
    }

    #[test]
    fn bad_edges_and_orders_are_named() {
        let name = |e: Error| e.parameter_name().unwrap_or_else(|| panic!("{e}"));
        assert_eq!(
            name(SensorBand::lowpass(-1.0).unwrap_err()),
            "sensor_high_hz"
        );
        assert_eq!(
            name(SensorBand::bandpass(f64::NAN, 5.0).unwrap_err()),
            "sensor_low_hz"
        );
        assert_eq!(
            name(SensorBand::bandpass(500.0, 100.0).unwrap_err()),
            "sensor_high_hz"
        );
        let b = SensorBand::lowpass(8000.0).unwrap();
        assert_eq!(name(b.with_order(0).unwrap_err()), "sensor_order");
        assert_eq!(
            name(b.apply(&[0.0; 100], 12_000.0).unwrap_err()),
            "sensor_high_hz"
        );
    }
}
