//! Seeded additive white Gaussian noise and the two ways of stating its level.
//!
//! The noise is `n_k = σ · g_k`, `g_k` independent standard normal variates of the
//! SplitMix64 stream of [`bearing_model::seed`] started at `seed XOR fnv1a64("measurement_noise")`
//! (Box–Muller, [`bearing_model::seed`]'s one definition), so the same seed gives the same
//! noise to the last bit on any machine. Its level:
//!
//! * [`NoiseLevel::SnrDb`]: `σ = RMS(s) · 10^(−SNR/20)`, `RMS(s) = √(Σ s_k² / n)` the RMS of
//!   the signal it is added to (the simulated response after the sensor's band limit, not
//!   counting a background recording), so `20 log10(RMS(s)/σ) = SNR` dB;
//! * [`NoiseLevel::Density`]: a one-sided power spectral density `ρ²` flat over
//!   `[0, fs/2]`, `ρ` in (m/s²)/√Hz (the unit of the sensor channel per root hertz), so
//!   `σ = ρ · √(fs/2)`: the same `ρ` gives the same noise floor at any sample rate.

use bearing_kinematics::check;

use crate::Error;
use bearing_model::seed::Draws;
use diagnostics::indicators::rms;

/// Name of the noise's random stream (hashed into its seed).
const STREAM: &str = "measurement_noise";

/// The level of the additive noise (module docs).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub enum NoiseLevel {
    /// Signal-to-noise ratio in dB relative to the signal's RMS (any finite value;
    /// negative: the noise is stronger than the signal).
    SnrDb(f64),
    /// One-sided noise density `ρ`, (m/s²)/√Hz, flat up to `fs/2` (≥ 0).
    Density(f64),
}

impl NoiseLevel {
    /// A level given as SNR in dB.
    ///
    /// # Errors
    /// [`Error::Parameter`] (`noise_snr_db`) if not finite.
    pub fn snr_db(db: f64) -> Result<Self, Error> {
        Ok(Self::SnrDb(check::finite("noise_snr_db", db)?))
    }

    /// A level given as a noise density in (m/s²)/√Hz.
    ///
    /// # Errors
    /// [`Error::Parameter`] (`noise_density`) if negative or not finite.
    pub fn density(rho: f64) -> Result<Self, Error> {
        Ok(Self::Density(check::non_negative("noise_density", rho)?))
    }

    /// The noise's standard deviation σ (m/s²) for a signal `s` sampled at `fs` Hz.
    ///
    /// # Errors
    /// [`Error::SnrOfSilence`] when an SNR is asked of a signal
    /// whose RMS is zero (the ratio has no reference).
    pub fn sigma(&self, s: &[f64], fs: f64) -> Result<f64, Error> {
        match *self {
            NoiseLevel::Density(rho) => Ok(rho * (fs / 2.0).sqrt()),
            NoiseLevel::SnrDb(db) => {
                // an empty or non-finite signal has no reference either
                let rms = rms(s).unwrap_or(0.0);
                if rms <= 0.0 {
                    return Err(Error::SnrOfSilence { snr_db: db });
                }
                Ok(rms * 10f64.powf(-db / 20.0))
            }
        }
    }
}

/// `n` samples of white Gaussian noise of standard deviation `sigma` from `seed`.
pub fn white_gaussian(n: usize, sigma: f64, seed: u64) -> Vec<f64> {
    let mut draws = Draws::new(seed, STREAM);
    (0..n).map(|_| sigma * draws.normal()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn snr_sets_the_ratio_of_the_rms_values() {
        let s: Vec<f64> = (0..1000).map(|k| (k as f64 * 0.3).sin()).collect();
        let sigma = NoiseLevel::snr_db(20.0).unwrap().sigma(&s, 1000.0).unwrap();
        assert!((rms(&s).unwrap() / sigma - 10.0).abs() < 1e-12);
        let rho = NoiseLevel::density(0.01).unwrap();
        assert!((rho.sigma(&s, 20_000.0).unwrap() - 0.01 * 100.0).abs() < 1e-12);
    }

    /// Sample mean and variance of 200 000 draws: within 4 standard errors of 0 and 1.
    #[test]
    fn noise_is_standard_normal_times_sigma() {
        let n = 200_000;
        let x = white_gaussian(n, 2.0, 9);
        let mean = x.iter().sum::<f64>() / n as f64;
        let var = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n as f64;
        assert!(mean.abs() < 4.0 * 2.0 / (n as f64).sqrt(), "{mean}");
        // var of the sample variance of a normal: 2σ⁴/n
        assert!(
            (var - 4.0).abs() < 4.0 * (2.0 * 16.0 / n as f64).sqrt(),
            "{var}"
        );
    }
}
