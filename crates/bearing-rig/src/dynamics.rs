//! The transmission path of a rig: what lies between the bearing's outer race and the
//! accelerometer's output, as one validated value that a dataset can vary record by record
//! (domain randomisation, issue 22).
//!
//! The outer race sits in a housing of mass `m_h` (kg) on a support of stiffness
//! `k_h = m_h ω_h²` and damping `c_h = 2 ζ_h m_h ω_h` (N/m, N·s/m), `ω_h = 2π f_h`; on it a
//! chain of lightly damped resonances `(m_j, f_j, ζ_j)`, each a mass on a spring and a
//! damper set by its fixed-base natural frequency and damping ratio
//! (`bearing_model::Resonance`); the accelerometer on the last body reads the
//! acceleration along its direction `θ_s` (degrees, 0° = +x = 3:00, 90° = 12:00) times its
//! gain `G` (dimensionless: 1 is the calibrated sensitivity):
//!
//! ```text
//! s(t) = G · (ẍ_n cos θ_s + ÿ_n sin θ_s)        [m/s²]
//! ```
//!
//! The chain's frequencies and damping ratios may be scaled as a whole:
//! `f_j → λ_f f_j`, `ζ_j → λ_ζ ζ_j` ([`RigDynamics::with_resonance_frequency_scale`],
//! [`RigDynamics::with_resonance_damping_scale`]): the same structure, stiffer or softer,
//! more or less damped, as another motor of the same make or another mounting of the
//! sensor would be. With every scale 1 and the gain 1 the rig is the identified one, bit
//! for bit.
//!
//! The chain's links may share principal axes ([`RigDynamics::with_resonance_axis_deg`],
//! [`RigDynamics::with_resonance_frequency_ratio`]): each link keeps `f_j` along the axis
//! at `φ` (degrees from +x) and has `ρ f_j` across it, at the same damping ratio
//! (`bearing_model::Resonance::with_anisotropy`), so that a horizontal force moves the
//! vertical sensor. `ρ = 1` is the isotropic chain.

use bearing_kinematics::check;
use bearing_model::{Housing, Resonance};
use std::ops::Bound::Included;

use crate::Error;

/// A rig's transmission path (module docs): the housing mode, the resonance chain with
/// its scales, the sensor's direction and gain; [`RigDynamics::drive_end`] and
/// `RigDynamics::fan_end` are the CWRU rig's, as identified (`docs/identification.md`).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct RigDynamics {
    housing_mass_kg: f64,
    housing_frequency_hz: f64,
    housing_damping_ratio: f64,
    resonances: Vec<(f64, f64, f64)>,
    resonance_frequency_scale: f64,
    resonance_damping_scale: f64,
    resonance_frequency_ratio: f64,
    resonance_axis_deg: f64,
    sensor_direction_deg: f64,
    sensor_gain: f64,
}

impl Default for RigDynamics {
    fn default() -> Self {
        Self::drive_end()
    }
}

impl RigDynamics {
    /// The drive end of the CWRU rig, as identified: [`crate::HOUSING_MASS_KG`],
    /// [`crate::HOUSING_FREQUENCY_HZ`], [`crate::HOUSING_DAMPING_RATIO`], the chain
    /// [`crate::RESONANCES`] with the principal axes [`crate::RESONANCE_AXIS_DEG`] and
    /// [`crate::RESONANCE_FREQUENCY_RATIO`], the sensor vertical
    /// ([`crate::CwruRig::SENSOR_DIRECTION_DEG`]), gain 1.
    pub fn drive_end() -> Self {
        Self {
            housing_mass_kg: crate::HOUSING_MASS_KG,
            housing_frequency_hz: crate::HOUSING_FREQUENCY_HZ,
            housing_damping_ratio: crate::HOUSING_DAMPING_RATIO,
            resonances: crate::RESONANCES.to_vec(),
            resonance_frequency_scale: 1.0,
            resonance_damping_scale: 1.0,
            resonance_frequency_ratio: crate::RESONANCE_FREQUENCY_RATIO,
            resonance_axis_deg: crate::RESONANCE_AXIS_DEG,
            sensor_direction_deg: crate::CwruRig::SENSOR_DIRECTION_DEG,
            sensor_gain: 1.0,
        }
    }

    /// The fan end of the CWRU rig, as identified from its `FE` records
    /// ([`crate::fan_end`]: [`crate::fan_end::FE_HOUSING_MASS_KG`],
    /// [`crate::fan_end::FE_HOUSING_FREQUENCY_HZ`],
    /// [`crate::fan_end::FE_HOUSING_DAMPING_RATIO`], the chain
    /// [`crate::fan_end::FE_RESONANCES`], the sensor vertical
    /// ([`crate::fan_end::FE_SENSOR_DIRECTION_DEG`]), gain 1; its chain isotropic (the fan
    /// end's coupling is not identified).
    pub fn fan_end() -> Self {
        use crate::fan_end as fe;
        Self {
            housing_mass_kg: fe::FE_HOUSING_MASS_KG,
            housing_frequency_hz: fe::FE_HOUSING_FREQUENCY_HZ,
            housing_damping_ratio: fe::FE_HOUSING_DAMPING_RATIO,
            resonances: fe::FE_RESONANCES.to_vec(),
            resonance_frequency_scale: 1.0,
            resonance_damping_scale: 1.0,
            resonance_frequency_ratio: 1.0,
            resonance_axis_deg: 0.0,
            sensor_direction_deg: fe::FE_SENSOR_DIRECTION_DEG,
            sensor_gain: 1.0,
        }
    }

    /// The identified transmission path of `end`: [`RigDynamics::drive_end`] or
    /// [`RigDynamics::fan_end`].
    pub fn for_end(end: crate::fan_end::RigEnd) -> Self {
        match end {
            crate::fan_end::RigEnd::DriveEnd => Self::drive_end(),
            crate::fan_end::RigEnd::FanEnd => Self::fan_end(),
        }
    }

    /// Sets the housing's effective mass, kg (its frequency kept: the support stiffness
    /// follows, `k_h = m_h ω_h²`).
    ///
    /// # Errors
    /// [`Error::Parameter`] (`housing_mass_kg`) unless finite and positive.
    pub fn with_housing_mass_kg(mut self, mass_kg: f64) -> Result<Self, Error> {
        self.housing_mass_kg = check::positive("housing_mass_kg", mass_kg)?;
        Ok(self)
    }

    /// Sets the natural frequency of the housing on its support, Hz.
    ///
    /// # Errors
    /// [`Error::Parameter`] (`housing_frequency_hz`) unless finite and positive.
    pub fn with_housing_frequency_hz(mut self, frequency_hz: f64) -> Result<Self, Error> {
        self.housing_frequency_hz = check::positive("housing_frequency_hz", frequency_hz)?;
        Ok(self)
    }

    /// Sets the damping ratio of the housing mode.
    ///
    /// # Errors
    /// [`Error::Parameter`] (`housing_damping_ratio`) unless finite and in `(0, 1)`.
    pub fn with_housing_damping_ratio(mut self, zeta: f64) -> Result<Self, Error> {
        self.housing_damping_ratio = damping_ratio("housing_damping_ratio", zeta)?;
        Ok(self)
    }

    /// Scales every natural frequency of the resonance chain by `scale` (module docs).
    ///
    /// # Errors
    /// [`Error::Parameter`] (`resonance_frequency_scale`) unless finite and positive.
    pub fn with_resonance_frequency_scale(mut self, scale: f64) -> Result<Self, Error> {
        self.resonance_frequency_scale = check::positive("resonance_frequency_scale", scale)?;
        Ok(self)
    }

    /// Scales every damping ratio of the resonance chain by `scale` (module docs); each
    /// scaled ratio must stay below 1.
    ///
    /// # Errors
    /// [`Error::Parameter`] (`resonance_damping_scale`) unless finite, positive and such
    /// that every scaled ratio stays below 1.
    pub fn with_resonance_damping_scale(mut self, scale: f64) -> Result<Self, Error> {
        let scale = check::positive("resonance_damping_scale", scale)?;
        let largest = self.resonances.iter().map(|r| r.2).fold(0.0, f64::max);
        if largest * scale >= 1.0 {
            return Err(bearing_kinematics::ParameterError::new(
                "resonance_damping_scale",
                scale,
                "must keep every damping ratio of the chain below 1",
            )
            .into());
        }
        self.resonance_damping_scale = scale;
        Ok(self)
    }

    /// Sets the ratio `ρ` of every link's natural frequency across its principal axis to
    /// the one along it (module docs; 1: isotropic links).
    ///
    /// # Errors
    /// [`Error::Parameter`] (`resonance_frequency_ratio`) unless finite and in
    /// `[0.2, 5]`.
    pub fn with_resonance_frequency_ratio(mut self, ratio: f64) -> Result<Self, Error> {
        self.resonance_frequency_ratio = check::in_range(
            "resonance_frequency_ratio",
            ratio,
            (Included(0.2), Included(5.0)),
            "must lie in [0.2, 5]",
        )?;
        Ok(self)
    }

    /// Sets the direction of the links' principal axis, degrees from +x (3:00)
    /// counter-clockwise (module docs).
    ///
    /// # Errors
    /// [`Error::Parameter`] (`resonance_axis_deg`) unless finite.
    pub fn with_resonance_axis_deg(mut self, axis_deg: f64) -> Result<Self, Error> {
        self.resonance_axis_deg = check::finite("resonance_axis_deg", axis_deg)?;
        Ok(self)
    }

    /// Sets the accelerometer's measuring direction, degrees (0° = +x = 3:00, 90° =
    /// 12:00).
    ///
    /// # Errors
    /// [`Error::Parameter`] (`sensor_direction_deg`) unless finite.
    pub fn with_sensor_direction_deg(mut self, direction_deg: f64) -> Result<Self, Error> {
        self.sensor_direction_deg = check::finite("sensor_direction_deg", direction_deg)?;
        Ok(self)
    }

    /// Sets the sensor's gain, the ratio of its actual to its calibrated sensitivity
    /// (module docs; the noise of the acquisition is added after it).
    ///
    /// # Errors
    /// [`Error::Parameter`] (`sensor_gain`) unless finite and positive.
    pub fn with_sensor_gain(mut self, gain: f64) -> Result<Self, Error> {
        self.sensor_gain = check::positive("sensor_gain", gain)?;
        Ok(self)
    }

    /// The housing's effective mass, kg.
    pub fn housing_mass_kg(&self) -> f64 {
        self.housing_mass_kg
    }
    /// The housing mode's natural frequency, Hz.
    pub fn housing_frequency_hz(&self) -> f64 {
        self.housing_frequency_hz
    }
    /// The housing mode's damping ratio.
    pub fn housing_damping_ratio(&self) -> f64 {
        self.housing_damping_ratio
    }
    /// The scale of the chain's natural frequencies.
    pub fn resonance_frequency_scale(&self) -> f64 {
        self.resonance_frequency_scale
    }
    /// The scale of the chain's damping ratios.
    pub fn resonance_damping_scale(&self) -> f64 {
        self.resonance_damping_scale
    }
    /// The ratio `ρ` of the links' natural frequencies across and along their principal
    /// axis (1: isotropic).
    pub fn resonance_frequency_ratio(&self) -> f64 {
        self.resonance_frequency_ratio
    }
    /// The direction of the links' principal axis, degrees from +x.
    pub fn resonance_axis_deg(&self) -> f64 {
        self.resonance_axis_deg
    }
    /// The accelerometer's measuring direction, degrees.
    pub fn sensor_direction_deg(&self) -> f64 {
        self.sensor_direction_deg
    }
    /// The sensor's gain.
    pub fn sensor_gain(&self) -> f64 {
        self.sensor_gain
    }

    /// The resonance chain `(mass kg, f_n Hz, ζ)` from the housing outwards, scaled.
    pub fn resonances(&self) -> Vec<(f64, f64, f64)> {
        self.resonances
            .iter()
            .map(|&(m, f, z)| {
                (
                    m,
                    f * self.resonance_frequency_scale,
                    z * self.resonance_damping_scale,
                )
            })
            .collect()
    }

    /// The housing of the model: the mode and the scaled chain, the sensor along its
    /// direction (its gain is applied to the sensor signal, [`RigDynamics::sensor_gain`]).
    ///
    /// # Errors
    /// [`Error::Simulation`] (the model's error) if the model rejects a value (validated here, so not in
    /// practice).
    pub fn housing(&self) -> Result<Housing, Error> {
        let w = 2.0 * std::f64::consts::PI * self.housing_frequency_hz;
        let m = self.housing_mass_kg;
        let mut h = Housing::new(m, m * w * w, 2.0 * self.housing_damping_ratio * m * w)?;
        let axis_rad = self.resonance_axis_deg.to_radians();
        for (m, f, z) in self.resonances() {
            let r = Resonance::new(m, f, z)?
                .with_anisotropy(self.resonance_frequency_ratio, axis_rad)?;
            h = h.with_resonance(r)?;
        }
        Ok(h.with_sensor_direction_rad(self.sensor_direction_deg.to_radians())?)
    }
}

/// `zeta` if finite and in `(0, 1)`, else an error naming `name`.
fn damping_ratio(name: &'static str, zeta: f64) -> Result<f64, Error> {
    if zeta.is_finite() && zeta > 0.0 && zeta < 1.0 {
        Ok(zeta)
    } else {
        Err(bearing_kinematics::ParameterError::new(name, zeta, "must be in (0, 1)").into())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scales_move_every_mode_of_the_chain() {
        let d = RigDynamics::drive_end()
            .with_resonance_frequency_scale(1.1)
            .unwrap()
            .with_resonance_damping_scale(2.0)
            .unwrap();
        for (scaled, (m, f, z)) in d.resonances().iter().zip(crate::RESONANCES) {
            assert_eq!(scaled.0, m);
            assert!((scaled.1 - 1.1 * f).abs() < 1e-9 * f);
            assert!((scaled.2 - 2.0 * z).abs() < 1e-15);
        }
    }

    #[test]
    fn bad_values_are_errors_naming_the_parameter() {
        let d = RigDynamics::drive_end;
        let name = |e: Error| e.parameter_name().map(str::to_owned);
        let cases = [
            (
                name(d().with_housing_mass_kg(0.0).unwrap_err()),
                "housing_mass_kg",
            ),
            (
                name(d().with_housing_frequency_hz(f64::NAN).unwrap_err()),
                "housing_frequency_hz",
            ),
            (
                name(d().with_housing_damping_ratio(1.0).unwrap_err()),
                "housing_damping_ratio",
            ),
            (
                name(d().with_resonance_frequency_scale(-1.0).unwrap_err()),
                "resonance_frequency_scale",
            ),
            (
                name(d().with_resonance_damping_scale(40.0).unwrap_err()),
                "resonance_damping_scale",
            ),
            (
                name(d().with_sensor_direction_deg(f64::INFINITY).unwrap_err()),
                "sensor_direction_deg",
            ),
            (name(d().with_sensor_gain(0.0).unwrap_err()), "sensor_gain"),
            (
                name(d().with_resonance_frequency_ratio(0.1).unwrap_err()),
                "resonance_frequency_ratio",
            ),
            (
                name(d().with_resonance_frequency_ratio(f64::NAN).unwrap_err()),
                "resonance_frequency_ratio",
            ),
            (
                name(d().with_resonance_axis_deg(f64::NAN).unwrap_err()),
                "resonance_axis_deg",
            ),
        ];
        for (got, want) in cases {
            assert_eq!(got.as_deref(), Some(want));
        }
    }
}
