//! The measurement chain: what lies between the simulated sensor acceleration and the
//! record a data-acquisition system stores.
//!
//! For the simulated sensor channel `s_k` (m/s², at `fs` Hz), [`MeasurementChain::apply`]
//! returns
//!
//! ```text
//! y_k = (H * s)_k + b_k + σ g_k
//! ```
//!
//! | term | what | module |
//! |---|---|---|
//! | `H * s` | the sensor's band limit, a causal Butterworth filter (none by default) | [`sensor_band`] |
//! | `b_k` | optionally, a real healthy recording, in m/s², resampled to `fs` (Kahr et al. 2022) | [`background`] |
//! | `σ g_k` | seeded white Gaussian noise, `g_k` standard normal; `σ` from an SNR in dB relative to `RMS(H * s)` or from a density in (m/s²)/√Hz (`σ = ρ √(fs/2)`) | [`noise`] |
//!
//! Every random number comes from the seed ([`MeasurementChain::with_seed`]): the same
//! seed gives a bit-identical record, another seed other noise. The chain is applied
//! after the simulation, so a study that varies only the noise (a detection-rate curve)
//! simulates once and measures many times.
//!
//! ```
//! use bearing_rig::measurement::{MeasurementChain, NoiseLevel, SensorBand};
//! # fn main() -> Result<(), bearing_rig::Error> {
//! let fs = 12_000.0;
//! let s: Vec<f64> = (0..12_000).map(|k| (k as f64 * 0.7).sin()).collect();
//! let chain = MeasurementChain::new()
//!     .with_noise(NoiseLevel::snr_db(0.0)?)
//!     .with_sensor_band(SensorBand::lowpass(5_000.0)?)
//!     .with_seed(7);
//! let a = chain.apply(&s, fs)?;
//! assert_eq!(a.samples, chain.apply(&s, fs)?.samples); // same seed, same record
//! assert!((a.noise_sigma - a.signal_rms).abs() < 1e-12); // 0 dB
//! # Ok(())
//! # }
//! ```

pub mod background;
pub mod noise;
pub mod sensor_band;

pub use background::Background;
pub use noise::{white_gaussian, NoiseLevel};
pub use sensor_band::SensorBand;

use std::sync::Arc;

use crate::Error;

/// Noise, band limit and background between the simulated sensor and the record (module
/// docs). The default is the identity: no band limit, no background, no noise.
#[derive(Debug, Clone, Default)]
pub struct MeasurementChain {
    noise: Option<NoiseLevel>,
    band: Option<SensorBand>,
    background: Option<Arc<Background>>,
    background_offset: f64,
    seed: u64,
}

/// A measured record and the levels that made it.
#[derive(Debug, Clone, PartialEq)]
pub struct Measured {
    /// The record, m/s².
    pub samples: Vec<f64>,
    /// RMS of the band-limited simulated response `H * s`, m/s².
    pub signal_rms: f64,
    /// Standard deviation σ of the added noise, m/s² (0 without noise).
    pub noise_sigma: f64,
}

impl MeasurementChain {
    /// The identity chain (no band limit, no background, no noise), seed 0.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds white Gaussian noise of the given level.
    pub fn with_noise(mut self, level: NoiseLevel) -> Self {
        self.noise = Some(level);
        self
    }

    /// Removes the noise.
    pub fn without_noise(mut self) -> Self {
        self.noise = None;
        self
    }

    /// Sets the sensor's band limit.
    pub fn with_sensor_band(mut self, band: SensorBand) -> Self {
        self.band = Some(band);
        self
    }

    /// Adds the simulated response to a healthy recording.
    pub fn with_background(self, background: Background) -> Self {
        self.with_shared_background(Arc::new(background))
    }

    /// [`MeasurementChain::with_background`] with a shared recording (one copy for many
    /// chains).
    pub fn with_shared_background(mut self, background: Arc<Background>) -> Self {
        self.background = Some(background);
        self
    }

    /// Takes the background from `offset`, a fraction in `[0, 1]` of the room the
    /// recording leaves ([`Background::window_at_rate`]; default 0: its start).
    ///
    /// # Errors
    /// [`Error::Parameter`] (`background_offset`) unless finite and in `[0, 1]`.
    pub fn with_background_offset(mut self, offset: f64) -> Result<Self, Error> {
        self.background_offset = background::check_offset(offset)?;
        Ok(self)
    }

    /// Sets the seed of the noise.
    pub fn with_seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    /// The noise level (`None`: no noise).
    pub fn noise(&self) -> Option<NoiseLevel> {
        self.noise
    }
    /// The sensor band (`None`: not band-limited).
    pub fn sensor_band(&self) -> Option<&SensorBand> {
        self.band.as_ref()
    }
    /// The background recording, if any.
    pub fn background(&self) -> Option<&Background> {
        self.background.as_deref()
    }
    /// The seed of the noise.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The settings as JSON (for a record's metadata).
    pub fn metadata(&self) -> serde_json::Value {
        serde_json::json!({
            "noise": self.noise,
            "sensor_band": self.band,
            "background": self.background.as_ref().map(|b| b.source()),
            "background_offset": self.background_offset,
            "seed": self.seed,
        })
    }

    /// Measures the simulated sensor signal `s` (m/s², `fs` Hz): `y = H*s + b + σ g`.
    ///
    /// # Errors
    /// [`Error::BadSignal`] for an empty `s` or one with NaN or ±∞,
    /// `fs` not finite and positive (`sample_rate_hz`), and the errors of the band
    /// limit, the background and the noise level.
    pub fn apply(&self, s: &[f64], fs: f64) -> Result<Measured, Error> {
        bearing_kinematics::check::positive("sample_rate_hz", fs)?;
        if s.is_empty() || s.iter().any(|v| !v.is_finite()) {
            return Err(Error::BadSignal { samples: s.len() });
        }
        let mut y = match &self.band {
            Some(b) => b.apply(s, fs)?,
            None => s.to_vec(),
        };
        let signal_rms = diagnostics::indicators::rms(&y)?;
        // σ refers to the band-limited simulated response, not to the background
        let noise_sigma = match &self.noise {
            Some(level) => level.sigma(&y, fs)?,
            None => 0.0,
        };
        if let Some(b) = &self.background {
            for (v, bk) in
                y.iter_mut()
                    .zip(b.window_at_rate(fs, self.background_offset, s.len())?)
            {
                *v += bk;
            }
        }
        if self.noise.is_some() {
            for (v, n) in y
                .iter_mut()
                .zip(white_gaussian(s.len(), noise_sigma, self.seed))
            {
                *v += n;
            }
        }
        Ok(Measured {
            samples: y,
            signal_rms,
            noise_sigma,
        })
    }
}
