//! Drawing record `id` of a spec: its parameters from its grid point and its own seed.
//!
//! Records are numbered group after group; within its group, record `id` is grid point
//! `(id − first id of the group) / repeats` (the last axis fastest), and each
//! distribution's value comes from the record's own stream, seeded by a hash of (master
//! seed, `id`) and the parameter's name ([`crate::seed`]): the record is a pure function
//! of (spec, `id`). The drawn values are a [`Record`] (with [`SensorSettings`] on a rig
//! preset); a field the group does not give takes the preset's value.

#[cfg(doc)]
use super::axes::dynamics_fields;
use super::axes::{
    AXES, CLEARANCE, DEFECT_DEG, DENSITY, DYNAMICS_START, LOAD, N_DYNAMICS, OFFSET, ROTOR_START,
    ROUGHNESS, RPM, SIZE, SLIP, SNR, WANDER,
};
use super::grammar::Spec;
use super::param::Param;
use crate::{DatasetError, RecordError};
use bearing_model::presets::{
    PAPER_SPALL_DEPTH_M, PAPER_SPALL_EDGE_RADIUS_M, PAPER_SPALL_LENGTH_M,
};
use bearing_model::seed::{record_seed, Draws};
use bearing_model::{Fault, Profile, Race, RollingElements};
use bearing_rig::fan_end::RigEnd;
use bearing_rig::{edm_fault, pit_position_deg, preset_slip_percent, RigDynamics};
use bearing_simulation::scenario::RotorForces;

impl Param {
    /// The value at grid index `index` for a record with seed `seed`.
    fn value(&self, index: u64, seed: u64, name: &str) -> f64 {
        match self {
            Param::Fixed(v) => *v,
            Param::Grid(v) => v[index as usize],
            Param::Uniform { low, high } => low + (high - low) * Draws::new(seed, name).uniform(),
            Param::LogUniform { low, high } => {
                (low.ln() + (high.ln() - low.ln()) * Draws::new(seed, name).uniform()).exp()
            }
            Param::Normal { mean, std } => mean + std * Draws::new(seed, name).normal(),
            Param::Choice(v) => {
                let u = Draws::new(seed, name).uniform();
                v[((u * v.len() as f64) as usize).min(v.len() - 1)]
            }
        }
    }
}

/// Width of the `cwru_rig` pits when a group gives no `cwru_size_in`, inches.
const DEFAULT_CWRU_SIZE_IN: f64 = 0.007;

/// Everything the spec says about one record.
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    /// Record id, `0 .. n_records`.
    pub id: u64,
    /// The record's seed ([`crate::seed::record_seed`]).
    pub seed: u64,
    /// Index of its group.
    pub group: usize,
    /// Class label (the group's).
    pub label: String,
    /// Bearing preset.
    pub preset: String,
    /// Shaft speed, rpm.
    pub rpm: f64,
    /// Radial load, N.
    pub load_n: f64,
    /// The defect, if any (on `cwru_rig` the EDM pit of `cwru_size_in`,
    /// [`bearing_rig::edm_fault`]: an `edge_radius` profile of length
    /// `cwru_size_in · 25.4 mm`, depth 0.011 in, edge radius 0).
    pub fault: Option<Fault>,
    /// Random slip, rms percent of the cage speed.
    pub slip_percent: f64,
    /// How the balls are modelled.
    pub rolling_elements: RollingElements,
    /// The rms latitude of a ball pit against the rolling track, degrees.
    pub ball_axis_wander_deg: f64,
    /// The rms roughness of the races and the balls, µm.
    pub roughness_um: f64,
    /// The operating diametral clearance, µm (`None`: the group gives none, the preset's
    /// own: on `cwru_rig` [`bearing_rig::DIAMETRAL_CLEARANCE_UM`], otherwise the
    /// geometry's).
    pub diametral_clearance_um: Option<f64>,
    /// The rotor's forces.
    pub rotor: RotorForces,
    /// The sensor channel of a `cwru_rig` record (`None` for the model presets).
    pub sensor: Option<SensorSettings>,
}

/// The sensor settings of one `cwru_rig` or `cwru_rig_fe` record.
#[derive(Debug, Clone, PartialEq)]
pub struct SensorSettings {
    /// The rig's end: drive end (`cwru_rig`) or fan end (`cwru_rig_fe`).
    pub end: RigEnd,
    /// Width of the EDM pit, inches (also for a healthy record: unused).
    pub cwru_size_in: f64,
    /// Noise at this SNR, dB (`None`: not this way).
    pub noise_snr_db: Option<f64>,
    /// White noise of this density, (m/s²)/√Hz (`None`: not this way).
    pub noise_density: Option<f64>,
    /// No noise.
    pub no_noise: bool,
    /// The background recording, `FILE.npz[:KEY]` (drawn from `backgrounds`).
    pub background: Option<String>,
    /// Where the background starts, a fraction of the recording's room.
    pub background_offset: Option<f64>,
    /// Every pit seen through the finite contact.
    pub contact_patch: bool,
    /// The transmission path's values in [`dynamics_fields`] order: housing mass (kg),
    /// frequency (Hz) and damping ratio, the resonance chain's frequency and damping
    /// scales, its links' frequency ratio across their principal axis and that axis
    /// (degrees), the sensor's direction (degrees) and gain (the preset's where the group
    /// gives none).
    pub dynamics: [f64; N_DYNAMICS],
}

/// The transmission path's values of `d` in [`dynamics_fields`] order.
fn dynamics_values(d: &RigDynamics) -> [f64; N_DYNAMICS] {
    [
        d.housing_mass_kg(),
        d.housing_frequency_hz(),
        d.housing_damping_ratio(),
        d.resonance_frequency_scale(),
        d.resonance_damping_scale(),
        d.resonance_frequency_ratio(),
        d.resonance_axis_deg(),
        d.sensor_direction_deg(),
        d.sensor_gain(),
    ]
}

impl Spec {
    /// Number of records.
    pub fn n_records(&self) -> u64 {
        *self.starts.last().unwrap_or(&0)
    }

    /// Number of shard files: `ceil(n_records / records_per_shard)`.
    pub fn n_shards(&self) -> u64 {
        self.n_records().div_ceil(self.records_per_shard)
    }

    /// The record ids of shard file `shard`.
    pub fn shard_ids(&self, shard: u64) -> std::ops::Range<u64> {
        let start = (shard * self.records_per_shard).min(self.n_records());
        start..(start + self.records_per_shard).min(self.n_records())
    }

    /// Record `id` (a pure function of the spec and `id`; module docs).
    ///
    /// # Errors
    /// [`DatasetError::Invalid`] if `id >= n_records`; [`DatasetError::Record`] for a
    /// drawn defect that its constructor rejects (a width ≤ 0, ...).
    pub fn record(&self, id: u64) -> Result<Record, DatasetError> {
        if id >= self.n_records() {
            return Err(DatasetError::invalid(
                "id",
                id,
                format!("the spec has {} records", self.n_records()),
            ));
        }
        let gi = self.starts.partition_point(|&s| s <= id) - 1;
        let g = &self.groups[gi];
        let seed = record_seed(self.master_seed, id);
        // Grid indices, the last axis fastest.
        let mut point = (id - self.starts[gi]) / g.repeats;
        let mut index = [0u64; AXES.len()];
        for (i, p) in g.params().iter().enumerate().rev() {
            let len = p.as_ref().map_or(1, Param::grid_len);
            index[i] = point % len;
            point /= len;
        }
        let value = |i: usize, default: f64| {
            g.params()[i]
                .as_ref()
                .map_or(default, |p| p.value(index[i], seed, AXES[i]))
        };
        let (rpm0, load0) = self.preset_defaults[gi];
        let sensor = g.rig_end().map(|end| SensorSettings {
            end,
            cwru_size_in: value(SIZE, DEFAULT_CWRU_SIZE_IN),
            noise_snr_db: g.noise_snr_db.as_ref().map(|_| value(SNR, f64::NAN)),
            noise_density: g.noise_density.as_ref().map(|_| value(DENSITY, f64::NAN)),
            no_noise: g.no_noise,
            background: match &g.backgrounds {
                Some(list) => {
                    let u = Draws::new(seed, "backgrounds").uniform();
                    Some(list[((u * list.len() as f64) as usize).min(list.len() - 1)].clone())
                }
                None => g.background.clone(),
            },
            background_offset: g.background_offset.as_ref().map(|_| value(OFFSET, 0.0)),
            contact_patch: g.contact_patch,
            dynamics: {
                let preset = dynamics_values(&RigDynamics::for_end(end));
                std::array::from_fn(|i| value(DYNAMICS_START + i, preset[i]))
            },
        });
        let fault = g
            .fault
            .map(|race| -> Result<Fault, RecordError> {
                Ok(match &sensor {
                    // the rig's EDM pit, at its positions but for an outer-race pit's
                    Some(r) => {
                        let deg = match race {
                            Race::Outer => value(DEFECT_DEG, f64::NAN),
                            _ => pit_position_deg(race),
                        };
                        edm_fault(race, deg, r.cwru_size_in)?
                    }
                    None => Profile::new(
                        g.shape,
                        value(3, PAPER_SPALL_LENGTH_M),
                        value(4, PAPER_SPALL_DEPTH_M),
                        value(5, PAPER_SPALL_EDGE_RADIUS_M),
                    )
                    .and_then(|p| Fault::new(race, value(DEFECT_DEG, f64::NAN), p))
                    .map_err(bearing_simulation::Error::from)?,
                })
            })
            .transpose()
            .map_err(|source| DatasetError::Record { id, source })?;
        Ok(Record {
            id,
            seed,
            group: gi,
            label: g.label.clone(),
            preset: g.preset.clone(),
            rpm: value(RPM, rpm0),
            load_n: value(LOAD, load0),
            fault,
            slip_percent: value(SLIP, preset_slip_percent(&g.preset, None)),
            rolling_elements: g.rolling_elements(),
            ball_axis_wander_deg: value(WANDER, 0.0),
            roughness_um: value(ROUGHNESS, 0.0),
            diametral_clearance_um: g
                .diametral_clearance_um
                .as_ref()
                .map(|_| value(CLEARANCE, f64::NAN)),
            rotor: RotorForces::from_values(std::array::from_fn(|i| {
                value(ROTOR_START + i, RotorForces::DEFAULT.values()[i])
            })),
            sensor,
        })
    }
}
