//! A drawn record as a run: its rig or its scenario, and its simulated channels.
//!
//! A `cwru_rig` or `cwru_rig_fe` record becomes its [`CwruRig`] (fault, speed, load,
//! slip, transmission path and sensor channel, seeded with the record's seed), a model
//! preset's its [`Scenario`]. Each channel holds `signal.samples()` values after the
//! settling time: `ax`, `ay` in m/s², `DE`, `FE` in g, `sensor` in m/s².

use super::draw::{Record, SensorSettings};
use super::grammar::{Channel, SignalSpec};
use crate::RecordError;
use bearing_rig::{ChannelOptions, CwruRig, RigDynamics};
use bearing_simulation::{Bearing, Scenario};

impl SensorSettings {
    /// The density of the white sensor noise, (m/s²)/√Hz: the one given, the preset's
    /// ([`CwruRig::NOISE_DENSITY_M_S2`]; the fan end's
    /// [`bearing_rig::fan_end::FE_NOISE_DENSITY_M_S2`]) when no noise setting is given,
    /// `None` with `no_noise` or an SNR.
    pub fn noise_density_m_s2(&self) -> Option<f64> {
        match (self.noise_snr_db, self.no_noise) {
            (None, false) => Some(self.noise_density.unwrap_or(self.end.noise_density_m_s2())),
            _ => None,
        }
    }

    /// The transmission path of the record (validated).
    ///
    /// # Errors
    /// [`bearing_rig::Error::Parameter`] naming the field for a value out of range (a
    /// drawn mass ≤ 0, ...).
    pub fn rig_dynamics(&self) -> Result<RigDynamics, bearing_rig::Error> {
        let [m, f, z, fs, zs, ratio, axis, dir, gain] = self.dynamics;
        RigDynamics::for_end(self.end)
            .with_housing_mass_kg(m)?
            .with_housing_frequency_hz(f)?
            .with_housing_damping_ratio(z)?
            .with_resonance_frequency_scale(fs)?
            .with_resonance_damping_scale(zs)?
            .with_resonance_frequency_ratio(ratio)?
            .with_resonance_axis_deg(axis)?
            .with_sensor_direction_deg(dir)?
            .with_sensor_gain(gain)
    }

    /// The options of the sensor channel ([`ChannelOptions`], as the `simulate` tools
    /// build them).
    pub fn channel_options(&self) -> ChannelOptions {
        ChannelOptions::new()
            .with_noise_snr_db(self.noise_snr_db)
            .with_noise_density(self.noise_density)
            .with_no_noise(self.no_noise)
            .with_background(self.background.clone())
            .with_background_offset(self.background_offset)
    }
}

/// `$target` (a [`CwruRig`] or a [`Scenario`], whose setters have the same names) with
/// the physics of the [`Record`] `$record`: speed, load, slip, the seed (set by
/// `$seeded`, the rig's slip seed or the scenario's seed), the balls' wandering spin
/// axis, the roughness, the rotor's forces and the operating clearance (only when the
/// record gives one: otherwise the target keeps its own), in this order; `?` on every
/// setter that validates. The one chain of the two kinds of record.
macro_rules! with_physics {
    ($target:expr, $record:expr, |$t:ident, $seed:ident| $seeded:expr) => {{
        let record: &Record = $record;
        let $t = $target
            .with_shaft_rpm(record.rpm)?
            .with_load_n(record.load_n)?
            .with_slip_percent(record.slip_percent)?;
        let $seed = record.seed;
        let $t = $seeded
            .with_ball_axis_wander_deg(record.ball_axis_wander_deg)?
            .with_roughness_um(record.roughness_um)?
            .with_rotor(
                record
                    .rotor
                    .rotor()
                    .map_err(bearing_simulation::Error::from)?,
            )?;
        match record.diametral_clearance_um {
            Some(um) => $t.with_diametral_clearance_um(um)?,
            None => $t,
        }
    }};
}

impl Record {
    /// The `cwru_rig` record as the rig's API builds it: fault and pit width, speed,
    /// load, the slip and the sensor channel (noise or its replacement, background)
    /// seeded with the record's seed, the settling time plus the spec's duration. `None`
    /// for a model preset.
    ///
    /// # Errors
    /// [`RecordError`] for a value the rig rejects (a drawn width ≤ 0, ...), and the
    /// errors of [`ChannelOptions::chain`] (a background that cannot be read).
    pub fn cwru_rig(&self, signal: &SignalSpec) -> Result<Option<CwruRig>, RecordError> {
        let Some(sensor) = &self.sensor else {
            return Ok(None);
        };
        let chain = sensor
            .channel_options()
            .chain(&self.preset, self.seed, signal.sample_rate_hz)?
            .ok_or_else(|| RecordError::NoSensor {
                channel: "sensor",
                preset: self.preset.clone(),
            })?;
        let rig = CwruRig::for_end(sensor.end)
            .with_fault(self.fault)
            .with_duration_s(signal.duration_s())?;
        let rig = with_physics!(rig, self, |r, seed| r.with_slip_seed(seed))
            .with_rolling_elements(self.rolling_elements)?
            .with_dynamics(sensor.rig_dynamics()?)
            .with_contact_patch(sensor.contact_patch)
            .with_chain(chain);
        Ok(Some(rig))
    }

    /// The scenario of this record under the spec's signal settings: the settling time
    /// plus the record's duration, at the spec's sample rate (a `cwru_rig` record: its
    /// rig's scenario, [`Record::cwru_rig`]).
    ///
    /// # Errors
    /// [`RecordError`] for a value the scenario rejects (e.g. a drawn speed ≤ 0).
    pub fn scenario(&self, signal: &SignalSpec) -> Result<Scenario, RecordError> {
        if let Some(rig) = self.cwru_rig(signal)? {
            return Ok(rig.scenario()?);
        }
        let s = Scenario::new(Bearing::from_name(&self.preset)?)?;
        let s = with_physics!(s, self, |s, seed| s.with_seed(seed)?)
            .with_run(signal.run_settings(self.rolling_elements)?);
        match &self.fault {
            Some(f) => Ok(s.with_fault(f)?),
            None => Ok(s),
        }
    }

    /// Simulates the record: one row of `signal.samples()` values per channel, after the
    /// settling time.
    ///
    /// # Errors
    /// As [`Record::scenario`] and [`Scenario::simulate`] (and [`CwruRig::simulate`]).
    pub fn simulate(&self, signal: &SignalSpec) -> Result<Vec<Vec<f64>>, RecordError> {
        let (from, n) = (signal.first_sample(), signal.samples());
        let (sim, de) = match self.cwru_rig(signal)? {
            Some(rig) => {
                // `sensor_g` starts after the rig's settling time, the spec's (validated)
                let r = rig.simulate()?;
                (r.signal, Some(r.sensor_g))
            }
            None => (self.scenario(signal)?.simulate()?, None),
        };
        let cut = |v: &[f64], from: usize| -> Result<Vec<f64>, RecordError> {
            v.get(from..from + n)
                .map(<[f64]>::to_vec)
                .ok_or_else(|| RecordError::ShortRun {
                    record_s: signal.record_s(),
                    samples: v.len(),
                    needed: from + n,
                })
        };
        let no_sensor = |channel: &'static str| RecordError::NoSensor {
            channel,
            preset: self.preset.clone(),
        };
        signal
            .channels
            .iter()
            .map(|c| match c {
                Channel::Ax => cut(&sim.ax, from),
                Channel::Ay => cut(&sim.ay, from),
                // the other end's measured channel of a two-end spec: zeros (validated)
                Channel::De | Channel::Fe
                    if self
                        .sensor
                        .as_ref()
                        .is_some_and(|s| c.rig_end() != Some(s.end)) =>
                {
                    Ok(vec![0.0; n])
                }
                Channel::De | Channel::Fe => de
                    .as_deref()
                    .ok_or_else(|| no_sensor(c.name()))
                    .and_then(|d| cut(d, 0)),
                Channel::Sensor => sim
                    .sensor
                    .as_deref()
                    .ok_or_else(|| no_sensor("sensor"))
                    .and_then(|d| cut(d, from)),
            })
            .collect()
    }
}
