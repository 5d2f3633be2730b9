//! Demodulation of a band: zero-phase Butterworth band-pass, then the (squared)
//! envelope spectrum.
//!
//! For a band `[f_lo, f_hi]` (Hz) from [`crate::band::select_band`]:
//!
//! ```text
//! y = sosfiltfilt(butter(N, [f_lo, f_hi], band-pass, fs), x)        N = filter_order (default 4)
//! a = y + i H{y}                                                    analytic signal
//! e = |a| (envelope) or |a|² (squared envelope, default)
//! S = amplitude spectrum of (e − mean e), window w (default rectangular)
//! ```
//!
//! `S` is in the signal's unit (envelope) or its square (squared envelope), on bins
//! `k fs / N` Hz; scaling in [`crate::spectrum`]. The planner keeps the FFT plans and
//! buffers between calls. [`Demodulation::apply_in_orders`] resamples `e` to the
//! shaft angle first, so that `S` is over shaft orders ([`crate::order`]).
//!
//! ```
//! use diagnostics::band::{BandSource, SelectedBand};
//! use diagnostics::demodulation::{Demodulation, EnvelopeKind};
//! use diagnostics::spectrum::{SpectrumPlanner, Window};
//! # fn main() -> Result<(), diagnostics::DiagnosticsError> {
//! let fs = 12_000.0;
//! // A 3 kHz carrier, amplitude-modulated at 100 Hz.
//! let x: Vec<f64> = (0..12_000)
//!     .map(|i| {
//!         let t = i as f64 / fs;
//!         (1.0 + 0.5 * (2.0 * std::f64::consts::PI * 100.0 * t).cos())
//!             * (2.0 * std::f64::consts::PI * 3000.0 * t).sin()
//!     })
//!     .collect();
//! let band = SelectedBand { low_hz: 2000.0, high_hz: 4000.0, source: BandSource::Fixed };
//! let demod = Demodulation::default()
//!     .with_envelope(EnvelopeKind::Envelope)?
//!     .with_window(Window::Hann)?;
//! let d = demod.apply(&mut SpectrumPlanner::new(), &x, fs, &band)?;
//! assert!((d.spectrum.values[100] - 0.5).abs() < 1e-3); // the modulation, 0.5 at 100 Hz
//! # Ok(())
//! # }
//! ```

use crate::band::SelectedBand;
use crate::error::Result;
use crate::filter::{butter, check_order, sosfiltfilt, BandType};
use crate::order::{OrderPlanner, ShaftAngle};
use crate::spectrum::{Spectrum, SpectrumPlanner, Window};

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

/// Settings of the demodulation (module docs); `Default`: order 4, squared envelope,
/// rectangular window (those of [`crate::diagnosis::diagnose`]).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Demodulation {
    filter_order: usize,
    envelope: EnvelopeKind,
    window: Window,
}

impl Default for Demodulation {
    fn default() -> Self {
        Self {
            filter_order: 4,
            envelope: EnvelopeKind::Squared,
            window: Window::Rectangular,
        }
    }
}

/// Result of [`Demodulation::apply`].
#[derive(Debug, Clone, PartialEq)]
pub struct Demodulated {
    /// The band-passed signal `y`.
    pub filtered: Vec<f64>,
    /// The (squared) envelope spectrum `S`.
    pub spectrum: Spectrum,
}

impl Demodulation {
    /// Settings whose order has been checked ([`check_order`]) by the caller.
    pub(crate) fn from_checked(
        filter_order: usize,
        envelope: EnvelopeKind,
        window: Window,
    ) -> Self {
        debug_assert!(check_order(filter_order).is_ok());
        Self {
            filter_order,
            envelope,
            window,
        }
    }

    /// Sets the Butterworth prototype order of the band-pass.
    ///
    /// # Errors
    /// [`crate::DiagnosticsError::InvalidOrder`] outside `1..=`[`crate::filter::MAX_ORDER`].
    pub fn with_filter_order(mut self, filter_order: usize) -> Result<Self> {
        self.filter_order = check_order(filter_order)?;
        Ok(self)
    }

    /// Sets the envelope flavour. Never fails; returns `Result` so that every setter
    /// chains with `?`.
    pub fn with_envelope(mut self, envelope: EnvelopeKind) -> Result<Self> {
        self.envelope = envelope;
        Ok(self)
    }

    /// Sets the window of the spectrum. Never fails; returns `Result` so that every
    /// setter chains with `?`.
    pub fn with_window(mut self, window: Window) -> Result<Self> {
        self.window = window;
        Ok(self)
    }

    /// The band-pass order.
    pub fn filter_order(&self) -> usize {
        self.filter_order
    }
    /// The envelope flavour.
    pub fn envelope(&self) -> EnvelopeKind {
        self.envelope
    }
    /// The window.
    pub fn window(&self) -> Window {
        self.window
    }

    /// Band-passes `x` (sampled at `fs` Hz) to `band` and returns the filtered signal
    /// and its (squared) envelope spectrum, reusing `planner`'s plans.
    ///
    /// # Errors
    /// Those of [`butter`] (a band outside `(0, fs/2)`, a bad `fs`), of
    /// [`sosfiltfilt`] (bad samples, a signal not longer than the padding) and of the
    /// spectrum.
    pub fn apply(
        &self,
        planner: &mut SpectrumPlanner,
        x: &[f64],
        fs: f64,
        band: &SelectedBand,
    ) -> Result<Demodulated> {
        let filtered = self.band_pass(x, fs, band)?;
        let spectrum = match self.envelope {
            EnvelopeKind::Envelope => planner.envelope_spectrum(&filtered, fs, self.window)?,
            EnvelopeKind::Squared => {
                planner.squared_envelope_spectrum(&filtered, fs, self.window)?
            }
        };
        Ok(Demodulated { filtered, spectrum })
    }

    /// The band-pass of [`Demodulation::apply`] alone: `x` (`fs` Hz) filtered
    /// zero-phase in `band`.
    ///
    /// # Errors
    /// As [`Demodulation::apply`].
    pub fn band_pass(&self, x: &[f64], fs: f64, band: &SelectedBand) -> Result<Vec<f64>> {
        let sos = butter(
            self.filter_order,
            BandType::Bandpass(band.low_hz, band.high_hz),
            fs,
        )?;
        sosfiltfilt(&sos, x)
    }

    /// [`Demodulation::apply`] over shaft orders: `x`, sampled at `angle.fs()` Hz, is
    /// band-passed in time (the resonance is fixed in Hz), its envelope (or squared
    /// envelope) taken in time and resampled to `planner`'s samples per revolution,
    /// and the spectrum's axis is in orders ([`crate::order`]): `frequency_step_hz`
    /// holds the order step, frequencies read as orders.
    ///
    /// # Errors
    /// As [`Demodulation::apply`] and [`OrderPlanner::resample_into`].
    pub fn apply_in_orders(
        &self,
        planner: &mut OrderPlanner,
        x: &[f64],
        angle: &ShaftAngle,
        band: &SelectedBand,
    ) -> Result<Demodulated> {
        let filtered = self.band_pass(x, angle.fs(), band)?;
        let orders = match self.envelope {
            EnvelopeKind::Envelope => {
                planner.envelope_order_spectrum(&filtered, angle, self.window)?
            }
            EnvelopeKind::Squared => {
                planner.squared_envelope_order_spectrum(&filtered, angle, self.window)?
            }
        };
        Ok(Demodulated {
            filtered,
            spectrum: orders.into_spectrum(),
        })
    }
}
