//! The sensor channel of one simulated record, as the `simulate` example's flags and the
//! Python `simulate`'s keyword arguments set it (one home for both): which preset has a
//! sensor, the measurement chain built from the noise and background options, and the
//! record in g.
//!
//! The rig presets run with their identified random slip unless a slip is given
//! ([`preset_slip_percent`]). Only the rig presets have a sensor: `cwru_rig`, the drive
//! end (channel `DE`), and `cwru_rig_fe`, the fan end (channel `FE`) ([`RigEnd`]). Their
//! chain is [`RigEnd::default_chain`] (white noise of `1797_Normal`'s RMS in the end's
//! channel: density [`CwruRig::NOISE_DENSITY_M_S2`] or
//! [`crate::fan_end::FE_NOISE_DENSITY_M_S2`] (m/s²)/√Hz) seeded with the record's seed;
//! `noise_snr_db` (σ = RMS(s) · 10^(−SNR/20),
//! dB relative to the simulated sensor signal `s`) or `noise_density` (σ = ρ · √(fs/2),
//! ρ in (m/s²)/√Hz) replace its noise, `no_noise` removes it, `background`
//! (`FILE.npz[:KEY]`, a healthy recording in g) adds a measured background. The record in
//! g is the measured signal (m/s²) divided by [`STANDARD_GRAVITY_M_S2`] (9.80665 m/s²).

use crate::fan_end::RigEnd;
use crate::measurement::{Background, Measured, MeasurementChain, NoiseLevel};
use crate::Error;
use crate::{CwruRig, RigDynamics};
use bearing_kinematics::units::STANDARD_GRAVITY_M_S2;
use bearing_simulation::Scenario;

/// Whether the preset name `preset` is a rig preset, `cwru_rig` or `cwru_rig_fe` (case
/// and `-`/`_` insensitive): a preset with a housing, a sensor and a measurement chain
/// ([`RigEnd::from_preset`] tells which end).
pub fn is_cwru_rig(preset: &str) -> bool {
    RigEnd::from_preset(preset).is_some()
}

/// `scenario` of `preset` with the sensor's measuring direction `direction_deg` (degrees,
/// `None`: the preset's), as the `simulate` example's `--sensor-direction-deg` and the
/// Python `simulate(sensor_direction_deg=…)` set it.
///
/// # Errors
/// [`Error::NeedsSensor`] (`sensor_direction_deg`) for a preset without a sensor
/// (any but `cwru_rig` and `cwru_rig_fe`); the scenario's error for an angle that is not finite.
pub fn with_sensor_direction<I: ode::Integrator>(
    scenario: Scenario<I>,
    preset: &str,
    direction_deg: Option<f64>,
) -> Result<Scenario<I>, Error> {
    let Some(deg) = direction_deg else {
        return Ok(scenario);
    };
    if !is_cwru_rig(preset) {
        return Err(Error::NeedsSensor {
            option: "sensor_direction_deg",
            preset: preset.to_owned(),
        });
    }
    Ok(scenario.with_sensor_direction_deg(deg)?)
}

/// `scenario` of `preset` with its resonance links' principal axes: the ratio `ratio` of
/// each link's natural frequency across its axis to the one along it and the axis'
/// direction `axis_deg` (degrees from +x; `None`: the preset's), as the `simulate`
/// example's `--resonance-frequency-ratio`, `--resonance-axis-deg` and the Python
/// `simulate(resonance_frequency_ratio=…, resonance_axis_deg=…)` set them: the housing
/// becomes the preset's transmission path ([`RigDynamics::for_end`]) with these values
/// (a direction set by `Scenario::with_sensor_direction_deg` is kept).
///
/// # Errors
/// [`Error::NeedsSensor`] (`resonance_frequency_ratio`, `resonance_axis_deg`) for a
/// preset without a housing (any but `cwru_rig` and `cwru_rig_fe`); the errors of
/// [`RigDynamics::with_resonance_frequency_ratio`] and
/// [`RigDynamics::with_resonance_axis_deg`] for a value out of range.
pub fn with_resonance_axes<I: ode::Integrator>(
    scenario: Scenario<I>,
    preset: &str,
    ratio: Option<f64>,
    axis_deg: Option<f64>,
) -> Result<Scenario<I>, Error> {
    let given = [
        ("resonance_frequency_ratio", ratio),
        ("resonance_axis_deg", axis_deg),
    ];
    let Some(option) = given.iter().find(|(_, v)| v.is_some()).map(|(n, _)| *n) else {
        return Ok(scenario);
    };
    let Some(end) = RigEnd::from_preset(preset) else {
        return Err(Error::NeedsSensor {
            option,
            preset: preset.to_owned(),
        });
    };
    let mut d = RigDynamics::for_end(end);
    if let Some(r) = ratio {
        d = d.with_resonance_frequency_ratio(r)?;
    }
    if let Some(a) = axis_deg {
        d = d.with_resonance_axis_deg(a)?;
    }
    Ok(scenario.with_housing(d.housing()?)?)
}

/// The random slip (rms percent of the cage speed) of a run of `preset`: `slip` if given,
/// else the preset's default, [`CwruRig::SLIP_PERCENT`] for `cwru_rig` and `cwru_rig_fe`
/// and 0 for the model presets (validated by `Scenario::with_slip_percent`).
pub fn preset_slip_percent(preset: &str, slip: Option<f64>) -> f64 {
    slip.unwrap_or(if is_cwru_rig(preset) {
        CwruRig::SLIP_PERCENT
    } else {
        0.0
    })
}

/// The noise and background options of a sensor channel (module docs); the default is
/// the preset's chain unchanged.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ChannelOptions {
    noise_snr_db: Option<f64>,
    noise_density: Option<f64>,
    no_noise: bool,
    background: Option<String>,
    background_offset: Option<f64>,
}

impl ChannelOptions {
    /// The preset's chain unchanged.
    pub fn new() -> Self {
        Self::default()
    }

    /// Noise at `db` dB SNR relative to the simulated sensor signal's RMS (`None`: the
    /// preset's); validated by [`ChannelOptions::chain`].
    pub fn with_noise_snr_db(mut self, db: Option<f64>) -> Self {
        self.noise_snr_db = db;
        self
    }

    /// White noise of density `rho` (m/s²)/√Hz up to fs/2 (`None`: the preset's);
    /// validated by [`ChannelOptions::chain`].
    pub fn with_noise_density(mut self, rho: Option<f64>) -> Self {
        self.noise_density = rho;
        self
    }

    /// `true`: no noise on the sensor channel.
    pub fn with_no_noise(mut self, no_noise: bool) -> Self {
        self.no_noise = no_noise;
        self
    }

    /// A healthy recording `FILE.npz[:KEY]` in g (key `DE` by default) added to the
    /// sensor channel, see [`Background::read_cwru_spec`]; `None`: none.
    pub fn with_background(mut self, spec: Option<String>) -> Self {
        self.background = spec;
        self
    }

    /// Takes the background from `offset`, a fraction in `[0, 1]` of the room the
    /// recording leaves (`None`: its start); validated by [`ChannelOptions::chain`].
    pub fn with_background_offset(mut self, offset: Option<f64>) -> Self {
        self.background_offset = offset;
        self
    }

    /// The measurement chain of `preset`'s sensor channel at `fs` Hz, its noise drawn from
    /// `seed`: `None` without a sensor (any preset but `cwru_rig` and `cwru_rig_fe`).
    ///
    /// # Errors
    /// [`Error::NeedsSensor`] naming the option (`noise_snr_db`, `noise_density`,
    /// `background`) when it is given for a preset without a sensor,
    /// [`Error::ConflictingOptions`] when two noise options conflict (`noise_density` with `noise_snr_db`, `no_noise` with either);
    /// the errors of [`NoiseLevel::snr_db`], [`NoiseLevel::density`] and
    /// [`Background::read_cwru_spec`] (a missing file is [`Error::Read`]).
    pub fn chain(
        &self,
        preset: &str,
        seed: u64,
        fs: f64,
    ) -> Result<Option<MeasurementChain>, Error> {
        let asked = [
            ("noise_snr_db", self.noise_snr_db.map(|v| v.to_string())),
            ("noise_density", self.noise_density.map(|v| v.to_string())),
            ("background", self.background.clone()),
        ];
        let Some(end) = RigEnd::from_preset(preset) else {
            if let Some((name, _)) = asked.iter().find(|(_, v)| v.is_some()) {
                return Err(Error::NeedsSensor {
                    option: name,
                    preset: preset.to_owned(),
                });
            }
            return Ok(None);
        };
        if let (Some(_), Some(_)) = (self.noise_snr_db, self.noise_density) {
            return Err(Error::ConflictingOptions {
                option: "noise_density",
                other: "noise_snr_db",
            });
        }
        if self.no_noise {
            if let Some((name, _)) = asked[..2].iter().find(|(_, v)| v.is_some()) {
                return Err(Error::ConflictingOptions {
                    option: name,
                    other: "no_noise",
                });
            }
        }
        let mut c = end.default_chain().with_seed(seed);
        if let Some(db) = self.noise_snr_db {
            c = c.with_noise(NoiseLevel::snr_db(db)?);
        }
        if let Some(rho) = self.noise_density {
            c = c.with_noise(NoiseLevel::density(rho)?);
        }
        if self.no_noise {
            c = c.without_noise();
        }
        if let Some(spec) = &self.background {
            c = c.with_background(Background::read_cwru_spec(spec, fs)?);
        }
        if let Some(offset) = self.background_offset {
            c = c.with_background_offset(offset)?;
        }
        Ok(Some(c))
    }
}

/// Measures the simulated sensor signal `sensor_m_s2` (m/s², `fs` Hz) through `chain`:
/// the levels and the record in g (module docs).
///
/// # Errors
/// As [`MeasurementChain::apply`].
pub fn measure_g(
    chain: &MeasurementChain,
    sensor_m_s2: &[f64],
    fs: f64,
) -> Result<(Measured, Vec<f64>), Error> {
    let m = chain.apply(sensor_m_s2, fs)?;
    let g = m
        .samples
        .iter()
        .map(|v| v / STANDARD_GRAVITY_M_S2)
        .collect();
    Ok((m, g))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_the_rig_presets_have_a_sensor() {
        assert!(is_cwru_rig("cwru_rig") && is_cwru_rig("CWRU-rig"));
        assert!(is_cwru_rig("cwru_rig_fe") && is_cwru_rig("CWRU-rig-FE"));
        assert!(!is_cwru_rig("cwru_6205") && !is_cwru_rig("cwru_6203"));
        assert!(!is_cwru_rig("cwru_rig_de") && !is_cwru_rig("cwru_rig_fe2"));
        let fe = ChannelOptions::new()
            .chain("cwru_rig_fe", 4, 12e3)
            .unwrap()
            .unwrap();
        assert_eq!(
            fe.noise(),
            Some(NoiseLevel::Density(crate::fan_end::FE_NOISE_DENSITY_M_S2))
        );
        assert_eq!(fe.seed(), 4);
        assert_eq!(
            preset_slip_percent("cwru_rig_fe", None),
            CwruRig::SLIP_PERCENT
        );
        let none = ChannelOptions::new().chain("cwru_6205", 0, 12e3).unwrap();
        assert!(none.is_none());
        let rig = ChannelOptions::new()
            .chain("cwru_rig", 3, 12e3)
            .unwrap()
            .unwrap();
        assert_eq!(
            rig.noise(),
            Some(NoiseLevel::Density(CwruRig::NOISE_DENSITY_M_S2))
        );
        assert_eq!(rig.seed(), 3);
        let quiet = ChannelOptions::new().with_no_noise(true);
        assert_eq!(
            quiet.chain("cwru_rig", 0, 12e3).unwrap().unwrap().noise(),
            None
        );
    }

    #[test]
    fn bad_options_name_the_option() {
        let o = ChannelOptions::new;
        // the message of the error names it in backticks
        let err =
            |c: ChannelOptions, preset: &str| c.chain(preset, 0, 12e3).unwrap_err().to_string();
        assert!(err(o().with_noise_snr_db(Some(0.0)), "cwru_6205").contains("`noise_snr_db`"));
        assert!(err(o().with_background(Some("x.npz".into())), "paper").contains("`background`"));
        let both = o()
            .with_noise_snr_db(Some(0.0))
            .with_noise_density(Some(1e-3));
        assert!(err(both, "cwru_rig").contains("`noise_density`"));
        let quiet = o().with_noise_density(Some(1e-3)).with_no_noise(true);
        assert!(err(quiet, "cwru_rig").contains("`noise_density`"));
        assert!(err(o().with_noise_density(Some(-1.0)), "cwru_rig").contains("`noise_density`"));
        assert!(err(o().with_noise_snr_db(Some(f64::NAN)), "cwru_rig").contains("`noise_snr_db`"));
    }

    #[test]
    fn record_in_g_is_the_measured_signal_over_standard_gravity() {
        let s: Vec<f64> = (0..256).map(|k| (k as f64 * 0.3).sin()).collect();
        let c = MeasurementChain::new().with_noise(NoiseLevel::snr_db(10.0).unwrap());
        let (m, g) = measure_g(&c, &s, 12e3).unwrap();
        assert_eq!(m, c.apply(&s, 12e3).unwrap());
        for (gi, mi) in g.iter().zip(&m.samples) {
            assert_eq!(*gi, mi / 9.80665);
        }
    }
}
