//! The fan end of the CWRU rig: the SKF 6203-2RS JEM in the motor's fan-end housing,
//! recorded at 12 kHz by the fan-end accelerometer (`FE`), at 0 HP and 1797 rpm — the
//! values of the `cwru_rig_fe` preset.
//!
//! Identified as the drive end was (`docs/identification.md`, "The fan end"; every
//! number is printed by `cargo run --release --example identify_rig -- --channel FE`),
//! from `1797_OR_at6_7_FE` (0.007 in outer-race pit at 6:00 in the 6203) against the
//! `FE` channel of `1797_Normal` decimated to 12 kHz:
//!
//! * **Resonances** [`FE_RESONANCES`], **housing mode** [`FE_HOUSING_FREQUENCY_HZ`],
//!   [`FE_HOUSING_DAMPING_RATIO`] (fitted): the three peaks of the faulty record's PSD
//!   over the healthy one's (`identify::resonances`: 3398 Hz, 32.1 dB; 3844 Hz, 27.0 dB;
//!   1102 Hz, 16.7 dB), their damping ratios from the decay of the impacts' ringing
//!   (`identify::decay_damping`: 0.0155, 0.0276, 0.0272). The lowest, 1102 Hz, is the
//!   housing mode (the strongest peak of `1797_OR_at12_7_FE` too; 1195 Hz in
//!   `1797_IR_7_FE`); the other two form the chain, each mass a tenth of the body it
//!   sits on (chosen, as at the drive end: the records fix frequencies and damping, not
//!   masses).
//! * **Housing mass** [`FE_HOUSING_MASS_KG`] (the one level fitted): from the RMS of
//!   `1797_OR_at6_7_FE` with the healthy noise removed, against the noise-free simulated
//!   record of the same pit (`identify_rig --channel FE --housing-level`): the level
//!   scales as `1/m_h`; from the first estimate, 9 kg as at the drive end, 9 × 0.1341 g /
//!   0.4365 g = 2.765 kg, then one more step 2.692 kg, within 0.3 % of the record.
//! * **Noise** [`FE_NOISE_DENSITY_M_S2`] (fitted): white noise with the RMS of
//!   `1797_Normal`'s `FE` channel at 12 kHz.
//! * **Sensor** [`FE_SENSOR_DIRECTION_DEG`] (assumed): vertical, like the drive end —
//!   CWRU's fan-end accelerometer sits at 12:00 on the fan-end housing.
//! * **Load** [`FE_LOAD_N`] (assumed, not measured): the fan-end share of the rotor's
//!   weight at 0 HP (below).
//!
//! **Load.** At 0 HP no torque and no significant coupling force reach the rotor; the
//! coupling, its half of the overhang and the dynamometer side are at the drive end. The
//! fan-end bearing carries the other half of the ≈ 6–7 kg rotor (30–35 N) and the
//! cooling fan on the shaft's fan end (a few hundred grams, ≈ 3 N). Estimate: 35 N,
//! uncertain by ±15 N, 10 N below the drive end's 45 N, which also carries the coupling.

use bearing_model::{Housing, Resonance};
use bearing_simulation::Bearing;

use crate::measurement::{MeasurementChain, NoiseLevel};
use crate::Error;

/// Radial load on the fan-end bearing at 0 HP, N (module docs: an estimate).
pub const FE_LOAD_N: f64 = 35.0;

/// Effective mass of the fan-end housing with the outer race, kg: fitted to the level of
/// `1797_OR_at6_7_FE` (module docs; `docs/identification.md`, "The fan end").
pub const FE_HOUSING_MASS_KG: f64 = 2.69;

/// Natural frequency of the fan-end housing on its support, Hz: the lowest resonance
/// `1797_OR_at6_7_FE` excites over `1797_Normal` FE (1102 Hz, 16.7 dB).
pub const FE_HOUSING_FREQUENCY_HZ: f64 = 1102.0;

/// Damping ratio of the fan-end housing mode: the decay of the 1102 Hz ringing in
/// `1797_OR_at6_7_FE` (0.0272).
pub const FE_HOUSING_DAMPING_RATIO: f64 = 0.0272;

/// The fan end's resonance chain `(mass kg, f_n Hz, ζ)` from the housing outwards:
/// frequencies and damping ratios from `1797_OR_at6_7_FE` against `1797_Normal` FE
/// (`identify_rig --channel FE`: 3398 Hz ζ 0.0155, 3844 Hz ζ 0.0276); masses chosen, each
/// a tenth of the body it sits on.
pub const FE_RESONANCES: [(f64, f64, f64); 2] = [
    (FE_HOUSING_MASS_KG / 10.0, 3398.0, 0.0155),
    (FE_HOUSING_MASS_KG / 100.0, 3844.0, 0.0276),
];

/// Noise density of the fan-end chain, (m/s²)/√Hz: white noise up to 6 kHz with the RMS
/// of `1797_Normal`'s `FE` channel decimated to 12 kHz (0.080 861 g): `ρ = RMS/√(fs/2)`
/// = 1.043 911e-3 g/√Hz ([`crate::identify::noise_density`]).
pub const FE_NOISE_DENSITY_M_S2: f64 = 1.023_727e-2;

/// Measuring direction of the fan-end accelerometer, degrees (90° = 12:00, vertical):
/// assumed from CWRU's description, the sensor at 12:00 on the fan-end housing.
pub const FE_SENSOR_DIRECTION_DEG: f64 = 90.0;

/// The fan-end housing (module docs), its mass `mass_kg` and the chain's masses scaled
/// with it (each a tenth of the body below), sensor vertical. [`fan_end_housing`] is
/// this at [`FE_HOUSING_MASS_KG`]; other masses serve the level identification.
///
/// # Errors
/// [`Error::Simulation`] (the model's error, naming `housing_mass_kg`) unless `mass_kg` is finite and positive.
pub fn fan_end_housing_of_mass(mass_kg: f64) -> Result<Housing, Error> {
    let w = 2.0 * std::f64::consts::PI * FE_HOUSING_FREQUENCY_HZ;
    let k = mass_kg * w * w;
    let c = 2.0 * FE_HOUSING_DAMPING_RATIO * mass_kg * w;
    let mut h = Housing::new(mass_kg, k, c)?;
    let scale = mass_kg / FE_HOUSING_MASS_KG;
    for (m, f, z) in FE_RESONANCES {
        h = h.with_resonance(Resonance::new(m * scale, f, z)?)?;
    }
    Ok(h.with_sensor_direction_rad(FE_SENSOR_DIRECTION_DEG.to_radians())?)
}

/// The fan-end housing with its identified values (module docs): the housing of
/// [`crate::RigDynamics::fan_end`], equal to [`fan_end_housing_of_mass`] at
/// [`FE_HOUSING_MASS_KG`].
///
/// # Errors
/// Never in practice (the values are valid).
pub fn fan_end_housing() -> Result<Housing, Error> {
    crate::RigDynamics::fan_end().housing()
}

/// Which bearing of the CWRU rig a record is of: the preset, its bearing, channel, load
/// and noise.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
pub enum RigEnd {
    /// The drive end (`cwru_rig`): the 6205, channel `DE`.
    #[default]
    DriveEnd,
    /// The fan end (`cwru_rig_fe`): the 6203, channel `FE` (module docs).
    FanEnd,
}

impl RigEnd {
    /// Both ends, drive end first.
    pub const ALL: [RigEnd; 2] = [RigEnd::DriveEnd, RigEnd::FanEnd];

    /// The end of a preset name: `cwru_rig` → drive end, `cwru_rig_fe` → fan end (case
    /// and `-`/`_` insensitive); `None` for any other name.
    pub fn from_preset(preset: &str) -> Option<RigEnd> {
        let p = preset.replace('-', "_").to_ascii_lowercase();
        RigEnd::ALL.into_iter().find(|e| e.preset() == p)
    }

    /// The preset name: `cwru_rig` or `cwru_rig_fe`.
    pub fn preset(&self) -> &'static str {
        match self {
            RigEnd::DriveEnd => "cwru_rig",
            RigEnd::FanEnd => "cwru_rig_fe",
        }
    }

    /// The accelerometer's channel, the key of a CWRU file: `DE` or `FE`.
    pub fn channel(&self) -> &'static str {
        match self {
            RigEnd::DriveEnd => "DE",
            RigEnd::FanEnd => "FE",
        }
    }

    /// The bearing: [`Bearing::Cwru6205`] or [`Bearing::Cwru6203`].
    pub fn bearing(&self) -> Bearing {
        match self {
            RigEnd::DriveEnd => Bearing::Cwru6205,
            RigEnd::FanEnd => Bearing::Cwru6203,
        }
    }

    /// The radial load at 0 HP, N: [`crate::RIG_LOAD_N`] or [`FE_LOAD_N`] (estimates).
    pub fn load_n(&self) -> f64 {
        match self {
            RigEnd::DriveEnd => crate::RIG_LOAD_N,
            RigEnd::FanEnd => FE_LOAD_N,
        }
    }

    /// The identified noise density, (m/s²)/√Hz: [`crate::CwruRig::NOISE_DENSITY_M_S2`] or
    /// [`FE_NOISE_DENSITY_M_S2`].
    pub fn noise_density_m_s2(&self) -> f64 {
        match self {
            RigEnd::DriveEnd => crate::CwruRig::NOISE_DENSITY_M_S2,
            RigEnd::FanEnd => FE_NOISE_DENSITY_M_S2,
        }
    }

    /// The default measurement chain: white noise of [`RigEnd::noise_density_m_s2`], no
    /// band limit, no background (the drive end's is [`crate::CwruRig::default_chain`]).
    pub fn default_chain(&self) -> MeasurementChain {
        MeasurementChain::new().with_noise(NoiseLevel::Density(self.noise_density_m_s2()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fan_end_housing_is_its_dynamics_housing_at_the_identified_mass() {
        assert_eq!(
            fan_end_housing().unwrap(),
            fan_end_housing_of_mass(FE_HOUSING_MASS_KG).unwrap()
        );
        assert_ne!(
            fan_end_housing().unwrap(),
            fan_end_housing_of_mass(9.0).unwrap()
        );
    }

    #[test]
    fn each_end_answers_to_its_preset_name_only() {
        for end in RigEnd::ALL {
            assert_eq!(RigEnd::from_preset(end.preset()), Some(end));
            assert_eq!(
                RigEnd::from_preset(&end.preset().to_uppercase().replace('_', "-")),
                Some(end)
            );
        }
        assert_eq!(RigEnd::default(), RigEnd::DriveEnd);
        for other in ["cwru_6205", "cwru_6203", "cwru_rig_de", "rig", ""] {
            assert_eq!(RigEnd::from_preset(other), None, "{other}");
        }
        assert_eq!(RigEnd::FanEnd.bearing().name(), "cwru_6203");
        assert_eq!(RigEnd::DriveEnd.bearing().name(), "cwru_6205");
        assert_eq!(
            RigEnd::DriveEnd.default_chain().metadata(),
            crate::CwruRig::default_chain().metadata()
        );
    }
}
